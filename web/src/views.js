// Top and side views of one recorded flight, to scale (one metre is the same length on both
// axes), drawn with d3: the obstacles' outlines where they were as the drone passed them (the
// contacted one at the contact), the path coloured by speed, start, goal and contact marked.
import * as d3 from 'd3';
import { speedColor } from './util.js';

function view(ep, axis, width) {
  const a = axis === 'top' ? 'py' : 'pz';
  const xs = ep.px, ys = ep[a];
  const objects = ep.scene ? ep.scene.objects : [];
  // Extent: the flight plus the obstacles near it (a whole forest would shrink the path).
  let x0 = d3.min(xs) - 3, x1 = d3.max(xs) + 3, y0 = d3.min(ys) - 3, y1 = d3.max(ys) + 3;
  if (ep.scene) {
    x0 = Math.min(x0, Math.max(ep.scene.bounds.min[0], -2)); x1 = Math.max(x1, Math.min(ep.scene.bounds.max[0], ep.scene.goal_x + 2));
    const k = axis === 'top' ? 1 : 2;
    y0 = Math.max(Math.min(y0, ep.scene.bounds.min[k]), d3.min(ys) - 12); y1 = Math.min(Math.max(y1, ep.scene.bounds.max[k]), d3.max(ys) + 12);
  }
  const m = { l: 40, r: 10, t: 10, b: 30 };
  const scale = (width - m.l - m.r) / (x1 - x0);
  const height = Math.max(80, Math.min(520, (y1 - y0) * scale)) + m.t + m.b;
  const sx = d3.scaleLinear([x0, x1], [m.l, width - m.r]);
  const sy = d3.scaleLinear([y0, y0 + (height - m.t - m.b) / scale], [height - m.b, m.t]);
  const svg = d3.create('svg').attr('width', width).attr('height', height).attr('class', `view-${axis}`).style('background', '#fbfbfd');
  const clip = `clip-${axis}-${Math.random().toString(36).slice(2)}`;
  svg.append('clipPath').attr('id', clip).append('rect').attr('x', m.l).attr('y', m.t).attr('width', width - m.l - m.r).attr('height', height - m.t - m.b);
  const g = svg.append('g').attr('clip-path', `url(#${clip})`);
  const line = d3.line().x((p) => sx(p[0])).y((p) => sy(p[1]));
  for (const o of objects) {
    const poly = o[axis], centre = o[`${axis}_c`];
    if (!centre && (!poly || poly.length < 3)) continue;
    const hit = ep.contact && o.id === ep.contact.object;
    const shape = centre
      ? g.append('circle').attr('cx', sx(centre[0])).attr('cy', sy(centre[1])).attr('r', o.r * scale)
      : g.append('path').attr('d', line(poly) + 'Z');
    shape
      .attr('fill', hit ? '#ff9896' : o.flat ? '#eef0e8' : o.env ? '#b8b2a6' : o.static ? '#9aa3b0' : '#c5b0d5')
      .attr('stroke', hit ? '#d62728' : '#5a6474').attr('stroke-width', hit ? 1.5 : 0.4).attr('fill-opacity', o.flat ? 0.5 : 0.85)
      .append('title').text(`${o.id}${o.static ? '' : ` (at t = ${o.view_t} s)`}`);
  }
  if (ep.scene) g.append('line').attr('x1', sx(ep.scene.goal_x)).attr('x2', sx(ep.scene.goal_x)).attr('y1', m.t).attr('y2', height - m.b)
    .attr('stroke', '#2ca02c').attr('stroke-dasharray', '5 3');
  const vmax = d3.max(ep.speed) || 1;
  for (let k = 1; k < xs.length; ++k) {
    const c = speedColor(ep.speed[k] / vmax);
    g.append('line').attr('x1', sx(xs[k - 1])).attr('y1', sy(ys[k - 1])).attr('x2', sx(xs[k])).attr('y2', sy(ys[k]))
      .attr('stroke', `rgb(${c})`).attr('stroke-width', 2.2);
  }
  g.append('circle').attr('cx', sx(xs[0])).attr('cy', sy(ys[0])).attr('r', 4).attr('fill', '#333');
  if (ep.contact && ep.contact.point[0] != null) {
    const p = ep.contact.point, q = axis === 'top' ? p[1] : p[2];
    g.append('circle').attr('class', 'contact-marker').attr('cx', sx(p[0])).attr('cy', sy(q)).attr('r', 6)
      .attr('fill', 'none').attr('stroke', '#d62728').attr('stroke-width', 2.5);
  }
  svg.append('g').attr('transform', `translate(0,${height - m.b})`).call(d3.axisBottom(sx).ticks(10)).call((s) => s.append('text').attr('x', width - m.r).attr('y', 26).attr('fill', 'currentColor').attr('text-anchor', 'end').text('x (m)'));
  svg.append('g').attr('transform', `translate(${m.l},0)`).call(d3.axisLeft(sy).ticks(6)).call((s) => s.append('text').attr('x', -m.l + 4).attr('y', m.t + 2).attr('fill', 'currentColor').attr('text-anchor', 'start').text(axis === 'top' ? 'y (m)' : 'z (m)'));
  return svg.node();
}

export const topView = (ep) => view(ep, 'top', 1240);
export const sideView = (ep) => view(ep, 'side', 760);
