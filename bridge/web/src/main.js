// The twin's page: the Panda (urdf-loader, from the twin's own /panda.urdf) driven live over the
// twin endpoint's WebSocket. Solid: what the twin shows; translucent: the true arm as of the
// newest reading received. What the page applied is exposed as window.twinsync for tests.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import URDFLoader from 'urdf-loader';

const JOINTS = ['panda_joint1', 'panda_joint2', 'panda_joint3', 'panda_joint4', 'panda_joint5', 'panda_joint6', 'panda_joint7'];
const STALE_MS = 250;
const PLOT_S = 10;
const COLOURS = ['#e6194b', '#3cb44b', '#ffe119', '#4363d8', '#f58231', '#911eb4', '#46f0f0'];

const state = {
  connected: false,
  selected: null,
  sessions: [],
  lastPoseMs: 0,
  applied: null,
  history: [],
  errors: [],
  loads: [],
  messages: 0,
};
window.twinsync = state;

// ---- scene
const host = document.getElementById('scene');
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
host.appendChild(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0x1d2026);
const camera = new THREE.PerspectiveCamera(45, 1, 0.01, 50);
camera.up.set(0, 0, 1);
camera.position.set(1.6, -1.3, 1.1);
const controls = new OrbitControls(camera, renderer.domElement);
controls.target.set(0, 0, 0.45);
controls.update();
scene.add(new THREE.HemisphereLight(0xffffff, 0x404050, 2.2));
const sun = new THREE.DirectionalLight(0xffffff, 1.8);
sun.position.set(2, -1, 3);
scene.add(sun);
const grid = new THREE.GridHelper(2, 20, 0x556070, 0x343a44);
grid.rotation.x = Math.PI / 2;
scene.add(grid);

function resize() {
  const w = host.clientWidth, h = host.clientHeight;
  renderer.setSize(w, h, false);
  camera.aspect = w / Math.max(h, 1);
  camera.updateProjectionMatrix();
}
window.addEventListener('resize', resize);
resize();

let twin = null, ghost = null;
function ghostly(robot) {
  robot.traverse((o) => {
    if (o.isMesh) {
      o.material = new THREE.MeshStandardMaterial({ color: 0xff9a3c, transparent: true, opacity: 0.35, depthWrite: false });
    }
  });
}
function freeJoints(robot) {
  // show the twin's prediction as it is, even past a joint limit
  for (const n of JOINTS) robot.joints[n].ignoreLimits = true;
}
fetch('/panda.urdf').then((r) => r.text()).then((text) => {
  const loader = new URDFLoader();
  twin = loader.parse(text);
  ghost = loader.parse(text);
  freeJoints(twin);
  freeJoints(ghost);
  ghostly(ghost);
  ghost.visible = false;
  scene.add(twin, ghost);
  state.robotLoaded = true;
});

// ---- link
const el = (id) => document.getElementById(id);
function connect() {
  const ws = new WebSocket(`ws://${location.host}/ws`);
  ws.onopen = () => { state.connected = true; };
  ws.onclose = () => { state.connected = false; setTimeout(connect, 1000); };
  ws.onmessage = (ev) => {
    state.messages += 1;
    const m = JSON.parse(ev.data);
    if (m.t === 'sessions') onSessions(m.sessions);
    else if (m.t === 'pose') onPose(m);
  };
}
connect();

function onSessions(list) {
  state.sessions = list;
  if (state.selected === null || !list.some((s) => s.session === state.selected)) {
    state.selected = list.length ? list[0].session : null;
  }
  const ul = el('sessions');
  ul.replaceChildren(...list.map((s) => {
    const li = document.createElement('li');
    const load = s.load == null ? '–' : `${(100 * s.load).toFixed(2)} %`;
    li.textContent = `${s.session}  slot ${s.slot ?? '–'}  ${s.samples ?? 0} samples  load ${load}`;
    li.className = s.session === state.selected ? 'sel' : '';
    li.onclick = () => { state.selected = s.session; state.errors = []; state.loads = []; onSessions(state.sessions); };
    return li;
  }));
}

function onPose(m) {
  if (state.selected === null) state.selected = m.session;
  if (m.session !== state.selected) return;
  const now = Date.now();
  state.lastPoseMs = now;
  const t = m.slot / 1000;
  if (m.load != null) state.loads.push([t, m.load]);
  if (m.error) state.errors.push([m.error.slot / 1000, m.error.deg2]);
  trim(state.loads, t);
  trim(state.errors, t);
  if (!twin || !m.shown || m.shown.some((v) => v === null)) return;
  JOINTS.forEach((n, j) => twin.setJointValue(n, m.shown[j]));
  const hasGhost = m.ghost && !m.ghost.some((v) => v === null);
  if (hasGhost) JOINTS.forEach((n, j) => ghost.setJointValue(n, m.ghost[j]));
  ghost.visible = !!hasGhost;
  // what was applied, read back from the model
  const applied = {
    session: m.session,
    slot: m.slot,
    q: JOINTS.map((n) => twin.joints[n].angle),
    ghost_slot: hasGhost ? m.ghost_slot : null,
    ghost: hasGhost ? JOINTS.map((n) => ghost.joints[n].angle) : null,
    sent_unix_ms: m.sent_unix_ms,
    applied_unix_ms: now,
  };
  state.applied = applied;
  state.history.push(applied);
  if (state.history.length > 20000) state.history.splice(0, state.history.length - 20000);
  el('now').textContent = `session ${m.session} · slot ${m.slot} · ${m.samples} samples` +
    (hasGhost ? ` · newest reading ${m.slot - m.ghost_slot} ms old` : '');
}

function trim(series, t) {
  while (series.length && series[0][0] < t - PLOT_S) series.shift();
}

// ---- plots (hand-drawn: two small live charts need no chart library)
function plot(canvas, series, values, logScale) {
  const g = canvas.getContext('2d');
  const W = canvas.width, H = canvas.height, pad = 34;
  g.clearRect(0, 0, W, H);
  g.fillStyle = '#889';
  g.font = '20px sans-serif';
  if (!series.length) { g.fillText('no data yet', pad, H / 2); return; }
  const t1 = series[series.length - 1][0], t0 = t1 - PLOT_S;
  let lo = Infinity, hi = -Infinity;
  for (const [, v] of series) for (const x of values(v)) {
    if (x == null || (logScale && x <= 0)) continue;
    lo = Math.min(lo, x); hi = Math.max(hi, x);
  }
  if (!isFinite(lo)) { g.fillText('no data yet', pad, H / 2); return; }
  const f = logScale ? Math.log10 : (x) => x;
  if (!logScale) lo = 0;
  let a = f(lo), b = f(hi);
  if (b - a < 1e-9) { a -= 0.5; b += 0.5; }
  const X = (t) => pad + ((t - t0) / PLOT_S) * (W - pad - 4);
  const Y = (x) => H - 14 - ((f(x) - a) / (b - a)) * (H - 24);
  g.fillText(logScale ? `1e${b.toFixed(1)}` : hi.toPrecision(2), 2, 20);
  g.fillText(logScale ? `1e${a.toFixed(1)}` : '0', 2, H - 14);
  const n = values(series[0][1]).length;
  for (let j = 0; j < n; j++) {
    g.strokeStyle = COLOURS[j % COLOURS.length];
    g.lineWidth = 2;
    g.beginPath();
    let pen = false;
    for (const [t, v] of series) {
      const x = values(v)[j];
      if (x == null || (logScale && x <= 0)) { pen = false; continue; }
      if (pen) g.lineTo(X(t), Y(x)); else g.moveTo(X(t), Y(x));
      pen = true;
    }
    g.stroke();
  }
}

function frame() {
  requestAnimationFrame(frame);
  const age = Date.now() - state.lastPoseMs;
  const s = el('state');
  if (!state.connected) { s.textContent = 'disconnected, retrying'; s.className = 'down'; }
  else if (!state.lastPoseMs || age > STALE_MS) { s.textContent = state.lastPoseMs ? 'stale' : 'no session'; s.className = 'stale'; }
  else { s.textContent = 'live'; s.className = 'ok'; }
  el('age').textContent = state.lastPoseMs ? `(last pose ${age} ms ago)` : '';
  plot(el('err'), state.errors, (v) => v, true);
  plot(el('load'), state.loads, (v) => [v], false);
  renderer.render(scene, camera);
  state.frames = (state.frames || 0) + 1;
}
requestAnimationFrame(frame);
