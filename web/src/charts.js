// The statistics charts, drawn with Observable Plot.
import * as Plot from '@observablehq/plot';

const label = (r) => `${r.policy} · ${r.suite}${r.level && r.level !== '-' && !r.suite.includes(r.level) ? ' ' + r.level : ''}${r.environment && r.environment !== 'none' && r.environment !== '-' && !r.suite.includes(r.environment) ? '/' + r.environment : ''}`;

export function successChart(board) {
  const rows = board.filter((r) => r.success_rate != null).map((r) => ({
    label: label(r), rate: 100 * r.success_rate, lo: 100 * r.success_ci95_low, hi: 100 * r.success_ci95_high, policy: r.policy,
  }));
  if (!rows.length) return null;
  return Plot.plot({
    width: 620, height: 40 + 22 * rows.length, marginLeft: 260,
    x: { domain: [0, 100], label: 'success (%)', grid: true },
    y: { label: null, domain: rows.map((r) => r.label) },
    color: { legend: false },
    marks: [
      Plot.barX(rows, { x: 'rate', y: 'label', fill: 'policy', fillOpacity: 0.35 }),
      Plot.ruleY(rows, { x1: 'lo', x2: 'hi', y: 'label', stroke: 'black', strokeWidth: 1.5 }),
      Plot.tickX(rows, { x: 'lo', y: 'label' }), Plot.tickX(rows, { x: 'hi', y: 'label' }),
      Plot.dot(rows, { x: 'rate', y: 'label', fill: 'black', r: 3, title: (r) => `${r.rate.toFixed(1)} % [${r.lo.toFixed(1)}, ${r.hi.toFixed(1)}]` }),
    ],
  });
}

export function distributionChart(episodes, column, axis) {
  const rows = episodes.filter((e) => typeof e[column] === 'number').map((e) => ({ label: `${e.policy} · ${e.suite}`, v: e[column] }));
  if (!rows.length) return null;
  const labels = [...new Set(rows.map((r) => r.label))];
  return Plot.plot({
    width: 620, height: 40 + 26 * labels.length, marginLeft: 260,
    x: { label: axis, grid: true }, y: { label: null, domain: labels },
    marks: [Plot.boxX(rows, { x: 'v', y: 'label' })],
  });
}

export function clearanceHistogram(episodes) {
  const rows = episodes.filter((e) => typeof e.min_clearance_m === 'number').map((e) => ({ policy: e.policy, v: e.min_clearance_m }));
  if (!rows.length) return null;
  return Plot.plot({
    width: 620, height: 260, x: { label: 'minimum clearance (m)' }, y: { label: 'episodes', grid: true },
    color: { legend: true },
    marks: [Plot.rectY(rows, Plot.binX({ y: 'count' }, { x: 'v', fill: 'policy', thresholds: 30, mixBlendMode: 'multiply', fillOpacity: 0.6 })),
      Plot.ruleX([0], { stroke: 'red' }), Plot.ruleY([0])],
  });
}

export function endsChart(episodes) {
  const rows = episodes.filter((e) => e.end_reason).map((e) => ({ label: `${e.policy} · ${e.suite}`, end: e.end_reason }));
  if (!rows.length) return null;
  const labels = [...new Set(rows.map((r) => r.label))];
  return Plot.plot({
    width: 620, height: 60 + 22 * labels.length, marginLeft: 260,
    x: { label: 'episodes', grid: true }, y: { label: null, domain: labels },
    color: { legend: true, domain: ['goal', 'contact', 'out_of_bounds', 'timeout', 'policy_error', 'diverged'],
      range: ['#2ca02c', '#d62728', '#ff7f0e', '#7f7f7f', '#9467bd', '#000000'] },
    marks: [Plot.barX(rows, Plot.groupY({ x: 'count' }, { y: 'label', fill: 'end' }))],
  });
}

// Speed and clearance of one recorded episode over time, the contact marked.
export function timeSeries(ep) {
  const rows = ep.t.map((t, k) => ({ t, speed: ep.speed[k], clearance: ep.clearance[k] }));
  const marks = [
    Plot.lineY(rows, { x: 't', y: 'speed', stroke: '#1f77b4' }),
    Plot.lineY(rows, { x: 't', y: 'clearance', stroke: '#2ca02c' }),
    Plot.ruleY([0]),
    Plot.text([{ t: rows[rows.length - 1].t, v: rows[rows.length - 1].speed, s: 'speed (m/s)' }, { t: rows[rows.length - 1].t, v: rows[rows.length - 1].clearance, s: 'clearance (m)' }],
      { x: 't', y: 'v', text: 's', dx: 4, textAnchor: 'start' }),
  ];
  if (ep.contact) marks.push(Plot.ruleX([ep.contact.t], { stroke: 'red', strokeDasharray: '4 3' }),
    Plot.text([{ t: ep.contact.t }], { x: 't', frameAnchor: 'top', text: () => 'contact', fill: 'red', dx: 4, textAnchor: 'start' }));
  return Plot.plot({ width: 460, height: 260, marginRight: 90, x: { label: 'time (s)' }, y: { label: null, grid: true }, marks });
}
