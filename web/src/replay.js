// The 3D replay (three.js): the environment mesh (GLB), the obstacles moving as recorded, one
// or more drones (central box and rotor discs) with their attitude, the flown paths coloured by
// speed, and the first contact highlighted from its recorded time on. Play, pause, scrub,
// playback speed, follow camera. World frame as in dodgebench: x toward the goal, z up.
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { el, speedColor, formatNumber } from './util.js';

function base64ToBuffer(b64) {
  const bin = atob(b64);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; ++i) bytes[i] = bin.charCodeAt(i);
  return bytes.buffer;
}

// Index k and fraction f with t between ts[k] and ts[k + 1].
function locate(ts, t) {
  if (t <= ts[0]) return [0, 0];
  const n = ts.length;
  if (t >= ts[n - 1]) return [n - 1, 0];
  let lo = 0, hi = n - 1;
  while (hi - lo > 1) { const mid = (lo + hi) >> 1; if (ts[mid] <= t) lo = mid; else hi = mid; }
  return [lo, (t - ts[lo]) / (ts[lo + 1] - ts[lo])];
}

const tmpQa = new THREE.Quaternion(), tmpQb = new THREE.Quaternion();

function shapeMesh(shape, material) {
  let geo;
  const axisZ = (g) => g.rotateX(Math.PI / 2);  // three's cylinders and capsules run along y
  switch (shape.type) {
    case 'sphere': geo = new THREE.SphereGeometry(shape.radius, 20, 14); break;
    case 'box': geo = new THREE.BoxGeometry(...shape.size); break;
    case 'capsule': geo = axisZ(new THREE.CapsuleGeometry(shape.radius, shape.length, 6, 16)); break;
    case 'cylinder': geo = axisZ(new THREE.CylinderGeometry(shape.radius, shape.radius, shape.length, 24)); break;
    case 'mesh': {
      geo = new THREE.BufferGeometry();
      geo.setAttribute('position', new THREE.Float32BufferAttribute(shape.vertices.flat(), 3));
      geo.setIndex(shape.triangles.flat());
      geo.computeVertexNormals();
      break;
    }
    default: return null;
  }
  return new THREE.Mesh(geo, material);
}

function droneModel(body, color) {
  const g = new THREE.Group();
  const mat = new THREE.MeshStandardMaterial({ color, roughness: 0.5 });
  g.add(new THREE.Mesh(new THREE.BoxGeometry(...body.box), mat));
  const disc = new THREE.CylinderGeometry(body.propeller_radius, body.propeller_radius, Math.max(body.propeller_thickness, 0.004), 24).rotateX(Math.PI / 2);
  const discMat = new THREE.MeshStandardMaterial({ color, transparent: true, opacity: 0.55 });
  for (const [x, y] of body.rotors) {
    const m = new THREE.Mesh(disc, discMat);
    m.position.set(x, y, body.propeller_z);
    g.add(m);
    // An arm from the centre to each rotor, so the attitude reads at a glance.
    const arm = new THREE.Mesh(new THREE.BoxGeometry(Math.hypot(x, y), 0.01, 0.01), mat);
    arm.position.set(x / 2, y / 2, 0);
    arm.rotation.z = Math.atan2(y, x);
    g.add(arm);
  }
  // The nose (body +x), in white.
  const nose = new THREE.Mesh(new THREE.SphereGeometry(0.02, 8, 6), new THREE.MeshStandardMaterial({ color: 0xffffff }));
  nose.position.set(body.box[0] / 2 + 0.02, 0, 0);
  g.add(nose);
  return g;
}

export class Replay {
  constructor(host, tracks) {
    this.host = host;
    this.tracks = tracks;
    this.time = 0;
    this.playing = false;
    this.rate = 1;
    this.follow = true;
    this.duration = Math.max(...tracks.map((tr) => tr.ep.t[tr.ep.t.length - 1]));
    const lead = tracks[0].ep;
    this.contactTime = lead.contact ? lead.contact.t : null;

    host.replaceChildren();
    this.canvas = el('canvas', { id: 'replay-canvas' });
    const play = el('button', { id: 'replay-play' }, 'Play');
    const slider = el('input', { id: 'replay-time', type: 'range', min: '0', max: String(this.duration), step: '0.001', value: '0' });
    const clock = el('span', { id: 'replay-clock' }, '');
    const speed = el('select', { id: 'replay-rate' });
    for (const r of [0.1, 0.25, 0.5, 1, 2, 4]) { const o = el('option', { value: String(r) }, `${r}x`); if (r === 1) o.selected = true; speed.append(o); }
    const follow = el('input', { id: 'replay-follow', type: 'checkbox' });
    follow.checked = true;
    const toContact = el('button', { id: 'replay-to-contact' }, 'Go to contact');
    toContact.disabled = this.contactTime == null;
    host.append(this.canvas, el('div', { class: 'controls' }, play, slider, clock, el('label', {}, 'speed ', speed),
      el('label', {}, follow, ' follow camera'), toContact));
    play.addEventListener('click', () => this.setPlaying(!this.playing));
    slider.addEventListener('input', () => { this.setTime(Number(slider.value)); });
    speed.addEventListener('change', () => { this.rate = Number(speed.value); });
    follow.addEventListener('change', () => { this.follow = follow.checked; });
    toContact.addEventListener('click', () => { this.setPlaying(false); this.setTime(this.contactTime); });
    this.ui = { play, slider, clock };

    const renderer = new THREE.WebGLRenderer({ canvas: this.canvas, antialias: true, preserveDrawingBuffer: true });
    renderer.setPixelRatio(1);
    this.renderer = renderer;
    const scene = new THREE.Scene();
    scene.background = new THREE.Color(0xdfe6ee);
    this.scene = scene;
    THREE.Object3D.DEFAULT_UP.set(0, 0, 1);
    const camera = new THREE.PerspectiveCamera(50, 2, 0.05, 2000);
    camera.up.set(0, 0, 1);
    this.camera = camera;
    this.controls = new OrbitControls(camera, this.canvas);
    scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.4);
    sun.position.set(-20, -30, 50);
    scene.add(sun);
    this.buildWorld(lead);
    this.drones = tracks.map((tr) => this.buildTrack(tr));
    const p0 = this.dronePosition(0);
    camera.position.set(p0.x - 3, p0.y - 1.8, p0.z + 1.5);
    this.controls.target.copy(p0);
    this.resize();
    this.onResize = () => this.resize();
    window.addEventListener('resize', this.onResize);
    this.setTime(0);
    this.last = null;
    const loop = (now) => {
      this.frame = requestAnimationFrame(loop);
      if (this.playing && this.last != null) {
        const t = Math.min(this.duration, this.time + this.rate * (now - this.last) / 1000);
        this.setTime(t);
        if (t >= this.duration) this.setPlaying(false);
      }
      this.last = now;
      this.controls.update();
      renderer.render(scene, camera);
    };
    this.frame = requestAnimationFrame(loop);
  }

  buildWorld(ep) {
    const scene = this.scene;
    this.objects = [];
    this.contactMesh = null;
    if (!ep.scene) return;
    const s = ep.scene;
    // Ground grid and the goal plane.
    const grid = new THREE.GridHelper(Math.max(s.bounds.max[0] - s.bounds.min[0], s.bounds.max[1] - s.bounds.min[1]), 40, 0x8899aa, 0xb8c4d0);
    grid.rotation.x = Math.PI / 2;
    grid.position.set((s.bounds.min[0] + s.bounds.max[0]) / 2, (s.bounds.min[1] + s.bounds.max[1]) / 2, 0);
    scene.add(grid);
    const goal = new THREE.Mesh(new THREE.PlaneGeometry(s.bounds.max[1] - s.bounds.min[1], s.bounds.max[2] - s.bounds.min[2]),
      new THREE.MeshBasicMaterial({ color: 0x2ca02c, transparent: true, opacity: 0.12, side: THREE.DoubleSide, depthWrite: false }));
    goal.rotation.y = Math.PI / 2;
    goal.position.set(s.goal_x, (s.bounds.min[1] + s.bounds.max[1]) / 2, (s.bounds.min[2] + s.bounds.max[2]) / 2);
    scene.add(goal);
    if (s.environment && s.environment.glb && window.DODGE_ENV && window.DODGE_ENV[s.environment.glb]) {
      const holder = new THREE.Group();
      if (s.environment.y_up) holder.rotation.x = Math.PI / 2;  // glTF is +y up, our world +z
      holder.scale.setScalar(s.environment.scale);
      scene.add(holder);
      new GLTFLoader().parse(base64ToBuffer(window.DODGE_ENV[s.environment.glb]), '', (gltf) => holder.add(gltf.scene),
        (err) => console.warn(`environment mesh: ${err}`));
    }
    const contactId = ep.contact ? ep.contact.object : null;
    for (const o of s.objects) {
      if (!o.shape) continue;  // an environment node drawn by the GLB
      // See-through obstacles: in a dense field the drone is behind one most of the time.
      const material = new THREE.MeshStandardMaterial({
        color: o.env ? 0xa89f91 : o.static ? 0x8d96a3 : 0x9b7fc0, roughness: 0.8, transparent: !o.env, opacity: o.env ? 1 : 0.45,
        depthWrite: !!o.env,
      });
      const mesh = shapeMesh(o.shape, material);
      if (!mesh) continue;
      const holder = new THREE.Group();
      holder.add(mesh);
      scene.add(holder);
      const entry = { o, holder, material };
      if (o.id === contactId) this.contactMesh = entry;
      this.objects.push(entry);
      if (o.static) { holder.position.set(...o.p); holder.quaternion.set(o.q[1], o.q[2], o.q[3], o.q[0]); }
    }
    if (ep.contact && ep.contact.point[0] != null) {
      // Drawn over everything: the contact point is inside the obstacle's outline by definition.
      const marker = new THREE.Mesh(new THREE.SphereGeometry(0.12, 16, 12), new THREE.MeshBasicMaterial({ color: 0xff0000, depthTest: false }));
      marker.renderOrder = 10;
      marker.position.set(...ep.contact.point);
      marker.visible = false;
      scene.add(marker);
      this.contactMarker = marker;
    }
  }

  buildTrack(tr) {
    const ep = tr.ep;
    const n = ep.t.length;
    const pos = new Float32Array(3 * n), col = new Float32Array(3 * n);
    const vmax = Math.max(...ep.speed, 1e-6);
    for (let k = 0; k < n; ++k) {
      pos.set([ep.px[k], ep.py[k], ep.pz[k]], 3 * k);
      const c = speedColor(ep.speed[k] / vmax);
      col.set([c[0] / 255, c[1] / 255, c[2] / 255], 3 * k);
    }
    const geo = new THREE.BufferGeometry();
    geo.setAttribute('position', new THREE.BufferAttribute(pos, 3));
    geo.setAttribute('color', new THREE.BufferAttribute(col, 3));
    this.scene.add(new THREE.Line(geo, new THREE.LineBasicMaterial({ vertexColors: true })));
    const model = droneModel(ep.body, tr.color);
    // The drones are drawn over the obstacles too, so that each stays in sight.
    model.traverse((m) => { if (m.material) { m.material.depthTest = false; m.material.transparent = true; m.renderOrder = 5; } });
    this.scene.add(model);
    return { ep, model };
  }

  dronePosition(index = 0) {
    const { ep } = this.drones ? this.drones[index] : { ep: this.tracks[index].ep };
    const [k, f] = locate(ep.t, this.time);
    const j = Math.min(k + 1, ep.t.length - 1);
    const lerp = (a) => a[k] + f * (a[j] - a[k]);
    return new THREE.Vector3(lerp(ep.px), lerp(ep.py), lerp(ep.pz));
  }

  contactVisible() { return !!(this.contactMarker && this.contactMarker.visible); }

  setPlaying(on) {
    if (on && this.time >= this.duration) this.setTime(0);
    this.playing = on;
    this.ui.play.textContent = on ? 'Pause' : 'Play';
  }

  setTime(t) {
    this.time = Math.max(0, Math.min(this.duration, t));
    for (const d of this.drones) {
      const ep = d.ep;
      const [k, f] = locate(ep.t, this.time);
      const j = Math.min(k + 1, ep.t.length - 1);
      const lerp = (a) => a[k] + f * (a[j] - a[k]);
      d.model.position.set(lerp(ep.px), lerp(ep.py), lerp(ep.pz));
      tmpQa.set(ep.qx[k], ep.qy[k], ep.qz[k], ep.qw[k]);
      tmpQb.set(ep.qx[j], ep.qy[j], ep.qz[j], ep.qw[j]);
      d.model.quaternion.slerpQuaternions(tmpQa, tmpQb, f);  // held at its last pose after the end
    }
    const lead = this.drones[0].ep;
    const ot = lead.scene ? lead.scene.obstacle_t : lead.t;
    const [k, f] = locate(ot, this.time);
    const j = Math.min(k + 1, ot.length - 1);
    for (const { o, holder } of this.objects) {
      if (o.static) continue;
      const p = o.p;
      holder.position.set(p[3 * k] + f * (p[3 * j] - p[3 * k]), p[3 * k + 1] + f * (p[3 * j + 1] - p[3 * k + 1]), p[3 * k + 2] + f * (p[3 * j + 2] - p[3 * k + 2]));
      if (o.q_series) {
        const q = o.q_series;
        tmpQa.set(q[4 * k + 1], q[4 * k + 2], q[4 * k + 3], q[4 * k]);
        tmpQb.set(q[4 * j + 1], q[4 * j + 2], q[4 * j + 3], q[4 * j]);
        holder.quaternion.slerpQuaternions(tmpQa, tmpQb, f);
      } else {
        holder.quaternion.set(o.q[1], o.q[2], o.q[3], o.q[0]);
      }
      if (o.present) holder.visible = o.present[k] === 1;
    }
    const hit = this.contactTime != null && this.time >= this.contactTime;
    if (this.contactMarker) this.contactMarker.visible = hit;
    if (this.contactMesh) {
      this.contactMesh.material.color.set(hit ? 0xff3030 : this.contactMesh.o.static ? 0x8d96a3 : 0x9b7fc0);
      this.contactMesh.material.emissive.set(hit ? 0x550000 : 0x000000);
    }
    if (this.follow) {
      const p = this.dronePosition(0);
      const delta = p.clone().sub(this.controls.target);
      this.controls.target.copy(p);
      this.camera.position.add(delta);
    }
    this.ui.slider.value = String(this.time);
    this.ui.clock.textContent = `t = ${formatNumber(this.time, 2)} s / ${formatNumber(this.duration, 2)} s` + (hit ? ' · CONTACT' : '');
    this.host.dataset.time = String(this.time);
    this.host.dataset.contactVisible = hit ? '1' : '0';
  }

  resize() {
    const w = this.canvas.clientWidth || 800, h = this.canvas.clientHeight || 520;
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
  }

  dispose() {
    cancelAnimationFrame(this.frame);
    window.removeEventListener('resize', this.onResize);
    this.controls.dispose();
    this.renderer.dispose();
  }
}
