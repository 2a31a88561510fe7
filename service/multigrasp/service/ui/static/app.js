// The multigrasp page: scene + ranked hands in 3D, recent requests, health, outcomes.
//
// Everything it shows comes from the running service: the hands are drawn from GET /gripper
// (the spec's collision boxes per grasp type, in the gripper frame), never from dimensions
// written here; clouds and grasps from POST /grasps and GET /requests/recent.
// three.js, its OrbitControls and fflate come from ./vendor/vendor.js (bundled by `make ui`).
import {
  AmbientLight, ArrowHelper, AxesHelper, Box3, BoxGeometry, BufferAttribute, BufferGeometry, Color,
  DirectionalLight, EdgesGeometry, GridHelper, Group, LineBasicMaterial, LineSegments, Matrix4, Mesh,
  MeshStandardMaterial, OrbitControls, PerspectiveCamera, Points, PointsMaterial, Raycaster, Scene, Vector2,
  Vector3, WebGLRenderer, unzipSync,
} from './vendor/vendor.js';

const ROOT = new URL('..', location.href); // the page is served at <service>/ui/
const KEY_STORE = 'multigrasp.apiKey';
const TYPE_COLOURS = ['#e6194b', '#3cb44b', '#4363d8', '#f58231', '#911eb4', '#42d4f4', '#f032e6', '#bfef45'];
const CAMERA_COLOURS = ['#8ecae6', '#e9edf2', '#cdeac0', '#f1d3e8', '#fbeec1', '#c6def1', '#e2d4c4', '#bcbcbc']; // pale
const POLL_MS = 2000;
const OUTCOMES = {held: {success: true}, dropped: {success: false, cause: 'dropped'},
  missed: {success: false, cause: 'missed'}};

const $ = (id) => document.getElementById(id);
const el = (tag, props = {}, ...children) => {
  const node = Object.assign(document.createElement(tag), props);
  for (const c of children) node.append(c);
  return node;
};
const fmt = (v, digits = 1) => (v === null || v === undefined || Number.isNaN(v) ? '–' : Number(v).toFixed(digits));

const state = {
  key: sessionStorage.getItem(KEY_STORE) || '',
  gripper: null, // GET /gripper
  current: null, // {request_id, outcome_id, grasps, cloud?}
  selected: null, // grasp id
  hiddenTypes: new Set(),
  outcomesEnabled: false,
  files: [],
  polling: null,
  outcomes: {}, // grasp id -> recorded outcome name, for the current request
};

// ------------------------------------------------------------------------------ HTTP
class ApiError extends Error {
  constructor(status, body, what) {
    const err = body && body.error;
    super(err ? `${err.message}${err.field ? ` (field: ${err.field})` : ''}` : `HTTP ${status}`);
    this.status = status;
    this.code = err ? err.code : null;
    this.what = what;
  }
}

async function api(path, options = {}, what = path) {
  const headers = new Headers(options.headers || {});
  if (state.key) headers.set('Authorization', `Bearer ${state.key}`);
  let res;
  try {
    res = await fetch(new URL(path, ROOT), {...options, headers});
  } catch (exc) {
    throw new ApiError(0, {error: {message: `the service does not answer (${exc.message})`}}, what);
  }
  if (!res.ok) {
    let body = null;
    try { body = await res.json(); } catch { /* not JSON */ }
    throw new ApiError(res.status, body, what);
  }
  return res;
}

function banner(kind, text) {
  const b = $('banner');
  if (!text) { b.hidden = true; b.textContent = ''; delete b.dataset.kind; return; }
  b.hidden = false;
  b.dataset.kind = kind;
  b.textContent = text;
}

function keyRefused(err) {
  stopPolling();
  const had = Boolean(state.key);
  $('key-section').hidden = false;
  $('key-status').textContent = 'no valid key';
  setReady(false);
  banner(had ? 'error' : 'info', had
    ? `The service refused this API key (401 ${err.code || 'unauthorized'}). Enter the key the service was `
      + 'started with (MULTIGRASP_API_KEY); nothing is shown until it is accepted.'
    : 'This service needs an API key: enter the key it was started with (MULTIGRASP_API_KEY).');
  $('key-input').focus();
}

function failed(err, doing) {
  if (err instanceof ApiError && err.status === 401) { keyRefused(err); return; }
  banner('error', `${doing}: ${err.message}`);
}

// ------------------------------------------------------------------------------ 3D view
const canvas = $('canvas');
const view = $('view');
const renderer = new WebGLRenderer({canvas, antialias: true, preserveDrawingBuffer: true});
renderer.setPixelRatio(window.devicePixelRatio || 1);
const scene = new Scene();
scene.background = new Color('#10151c');
const camera = new PerspectiveCamera(50, 1, 0.005, 50);
camera.up.set(0, 0, 1); // the robot's world frame: z up
camera.position.set(-0.8, 0, 0.7);
const controls = new OrbitControls(camera, canvas);
controls.target.set(0, 0, 0.05);
scene.add(new AmbientLight('#ffffff', 0.7));
const sun = new DirectionalLight('#ffffff', 1.6);
sun.position.set(-1, -0.5, 2);
scene.add(sun);
const grid = new GridHelper(1, 20, '#3a4452', '#242c36');
grid.rotation.x = Math.PI / 2; // into the xy plane
scene.add(grid);
scene.add(new AxesHelper(0.1));
const content = new Group(); // the cloud and the hands of the current request
scene.add(content);

let renderQueued = false;
function requestRender() {
  if (renderQueued) return;
  renderQueued = true;
  requestAnimationFrame(() => {
    renderQueued = false;
    renderer.render(scene, camera);
  });
}
controls.addEventListener('change', requestRender);

function resize() {
  const w = view.clientWidth, h = view.clientHeight;
  if (!w || !h) return;
  renderer.setSize(w, h, false);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
  requestRender();
}
new ResizeObserver(resize).observe(view);

// Hand templates: per grasp type, one mesh per collision box, in the gripper frame.
let templates = []; // [{boxes: [{geometry, edges, matrix}], offset}]
let materials = []; // per type: {solid, selected, edge, ghost, arrow}

function boxMatrix(rotation, centre) {
  const r = rotation;
  return new Matrix4().set(
    r[0][0], r[0][1], r[0][2], centre[0],
    r[1][0], r[1][1], r[1][2], centre[1],
    r[2][0], r[2][1], r[2][2], centre[2],
    0, 0, 0, 1,
  );
}

function buildTemplates(gripper) {
  templates = gripper.types.map((t) => {
    const b = t.collision_boxes;
    return {
      offset: t.palm_offset,
      boxes: b.centers.map((c, i) => {
        const h = b.half_extents[i];
        const geometry = new BoxGeometry(2 * h[0], 2 * h[1], 2 * h[2]);
        return {geometry, edges: new EdgesGeometry(geometry), matrix: boxMatrix(b.rotations[i], c)};
      }),
    };
  });
  materials = gripper.types.map((t, i) => {
    const colour = new Color(TYPE_COLOURS[i % TYPE_COLOURS.length]);
    return {
      colour,
      solid: new MeshStandardMaterial({color: colour, transparent: true, opacity: 0.3, depthWrite: false, roughness: 0.6}),
      selected: new MeshStandardMaterial({color: colour, emissive: colour, emissiveIntensity: 0.5, roughness: 0.4}),
      edge: new LineBasicMaterial({color: colour.clone().multiplyScalar(0.6)}),
      ghost: new LineBasicMaterial({color: colour, transparent: true, opacity: 0.45}),
    };
  });
}

const rowMajor = (m) => new Matrix4().set(...m.flat());

// A hand at a palm pose: the gripper frame is the palm frame moved forward by the palm offset.
function hand(typeIndex, palmMatrix, ghost) {
  const tpl = templates[typeIndex];
  const mat = materials[typeIndex];
  const group = new Group();
  group.matrixAutoUpdate = false;
  group.matrix.copy(palmMatrix).multiply(new Matrix4().makeTranslation(0, 0, tpl.offset));
  for (const box of tpl.boxes) {
    const parts = ghost ? [new LineSegments(box.edges, mat.ghost)]
      : [new Mesh(box.geometry, mat.solid), new LineSegments(box.edges, mat.edge)];
    for (const part of parts) {
      part.matrixAutoUpdate = false;
      part.matrix.copy(box.matrix);
      group.add(part);
    }
  }
  return group;
}

let drawn = []; // [{grasp, hand, ghost, arrow}]
let cloudPoints = null;

function decodeB64(b64, Type) {
  const bin = atob(b64);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
  return new Type(bytes.buffer);
}

function colourCloud() {
  if (!cloudPoints) return;
  const {positions, cameras, plane} = cloudPoints.userData;
  const n = positions.length / 3;
  const colours = new Float32Array(n * 3);
  const c = new Color();
  if ($('colour-by').value === 'height') {
    const h = new Float32Array(n);
    let lo = Infinity, hi = -Infinity;
    for (let i = 0; i < n; i++) {
      const x = positions[3 * i], y = positions[3 * i + 1], z = positions[3 * i + 2];
      h[i] = plane ? plane[0] * x + plane[1] * y + plane[2] * z + plane[3] : z;
      lo = Math.min(lo, h[i]); hi = Math.max(hi, h[i]);
    }
    const span = hi - lo || 1;
    for (let i = 0; i < n; i++) {
      c.setHSL(0.7 * (1 - (h[i] - lo) / span), 0.85, 0.55); // blue (low) → red (high)
      colours.set([c.r, c.g, c.b], 3 * i);
    }
  } else {
    const palette = CAMERA_COLOURS.map((s) => new Color(s));
    for (let i = 0; i < n; i++) {
      const p = palette[cameras[i] % palette.length];
      colours.set([p.r, p.g, p.b], 3 * i);
    }
  }
  cloudPoints.geometry.setAttribute('color', new BufferAttribute(colours, 3));
  requestRender();
}

function clearContent() {
  for (const child of [...content.children]) {
    content.remove(child);
    if (child === cloudPoints) child.geometry.dispose();
  }
  drawn = [];
  cloudPoints = null;
}

function showScene(entry) {
  clearContent();
  state.current = entry;
  state.selected = null;
  state.outcomes = {};
  const bounds = new Box3();
  const cloud = entry.cloud && entry.cloud.points_b64 ? entry.cloud : null;
  if (cloud) {
    const positions = decodeB64(cloud.points_b64, Float32Array);
    const cameras = decodeB64(cloud.camera_b64, Uint8Array);
    const geometry = new BufferGeometry();
    geometry.setAttribute('position', new BufferAttribute(positions, 3));
    cloudPoints = new Points(geometry, new PointsMaterial({size: 3, sizeAttenuation: false, vertexColors: true}));
    cloudPoints.userData = {positions, cameras, plane: cloud.table_plane};
    content.add(cloudPoints);
    colourCloud();
  }
  for (const g of entry.grasps) {
    const palm = rowMajor(g.pose.matrix);
    const h = hand(g.type_index, palm, false);
    h.userData.grasp = g;
    const ghost = hand(g.type_index, rowMajor(g.pregrasp.matrix), true);
    const from = new Vector3(...g.pregrasp.position);
    const to = new Vector3(...g.contact_point);
    const length = from.distanceTo(to);
    const arrow = new ArrowHelper(to.clone().sub(from).normalize(), from, length,
      materials[g.type_index].colour, Math.min(0.03, length / 3), 0.012);
    content.add(h, ghost, arrow);
    drawn.push({grasp: g, hand: h, ghost, arrow});
  }
  content.updateMatrixWorld(true);
  // frame the scene (the hands only when there is no cloud), seen from the side its cameras saw
  for (const o of cloudPoints ? [cloudPoints] : drawn.map((d) => d.hand)) bounds.expandByObject(o);
  if (!bounds.isEmpty()) frame(bounds, cloud ? cloud.camera_positions : []);
  view.dataset.grippersTotal = String(drawn.length);
  view.dataset.requestId = entry.request_id || '';
  const info = cloud ? `${cloud.points} of ${cloud.points_total} points shown` : 'cloud not available on this worker';
  $('view-info').textContent = `${entry.request_id} · ${info} · ${entry.grasps.length} grasps`;
  fillGraspTable();
  applyVisibility();
  select(null);
  for (const li of $('recent').children) li.classList.toggle('current', li.dataset.requestId === entry.request_id);
}

let home = null;
function frame(bounds, cameras) {
  const centre = bounds.getCenter(new Vector3());
  const radius = Math.max(bounds.getSize(new Vector3()).length() / 2, 0.1);
  const dir = new Vector3(-1, -0.5, 0);
  if (cameras && cameras.length) {
    dir.set(0, 0, 0);
    for (const c of cameras) dir.add(new Vector3(...c).sub(centre).normalize());
  }
  dir.z = 0;
  if (dir.lengthSq() < 1e-6) dir.set(-1, -0.5, 0);
  dir.normalize().add(new Vector3(0, 0, 1.1)).normalize(); // from the cameras' side, from above
  home = {target: centre, position: centre.clone().addScaledVector(dir, 2.8 * radius)};
  resetView();
}
function resetView() {
  if (!home) return;
  controls.target.copy(home.target);
  camera.position.copy(home.position);
  controls.update();
  requestRender();
}

function applyVisibility() {
  const approach = $('show-approach').checked, pregrasp = $('show-pregrasp').checked;
  let visible = 0;
  for (const d of drawn) {
    const on = !state.hiddenTypes.has(d.grasp.type);
    d.hand.visible = on;
    d.arrow.visible = on && approach;
    d.ghost.visible = on && (pregrasp || d.grasp.id === state.selected);
    if (on) visible += 1;
  }
  view.dataset.grippers = String(visible);
  view.dataset.state = state.current ? 'ready' : 'empty';
  for (const tr of $('grasps').tBodies[0].rows) {
    tr.classList.toggle('hidden-type', state.hiddenTypes.has(tr.dataset.type));
  }
  requestRender();
}

// Hover and click on hands.
const raycaster = new Raycaster();
function pick(event) {
  const rect = canvas.getBoundingClientRect();
  const p = new Vector2(((event.clientX - rect.left) / rect.width) * 2 - 1,
    -((event.clientY - rect.top) / rect.height) * 2 + 1);
  raycaster.setFromCamera(p, camera);
  const hands = drawn.filter((d) => d.hand.visible).map((d) => d.hand);
  const hit = raycaster.intersectObjects(hands, true).find((h) => h.object.isMesh);
  if (!hit) return null;
  let o = hit.object;
  while (o && !o.userData.grasp) o = o.parent;
  return o ? o.userData.grasp : null;
}
canvas.addEventListener('pointermove', (event) => {
  const tip = $('tooltip');
  const g = drawn.length ? pick(event) : null;
  if (!g) { tip.hidden = true; return; }
  const rect = view.getBoundingClientRect();
  tip.hidden = false;
  tip.style.left = `${event.clientX - rect.left + 12}px`;
  tip.style.top = `${event.clientY - rect.top + 12}px`;
  tip.textContent = `#${g.id} ${g.type}  p = ${g.probability.toFixed(3)}`;
});
let downAt = null;
canvas.addEventListener('pointerdown', (event) => { downAt = [event.clientX, event.clientY]; });
canvas.addEventListener('pointerup', (event) => {
  if (!downAt || Math.hypot(event.clientX - downAt[0], event.clientY - downAt[1]) > 4) return; // a drag
  const g = pick(event);
  if (g) select(g.id);
});

// ------------------------------------------------------------------------------ panels
function typeControls(gripper) {
  const legend = $('legend'), request = $('opt-types');
  legend.replaceChildren();
  request.replaceChildren(el('div', {className: 'muted', textContent: 'grasp types to consider'}));
  gripper.types.forEach((t, i) => {
    const swatch = () => el('span', {className: 'swatch', style: `background:${TYPE_COLOURS[i % TYPE_COLOURS.length]}`});
    const show = el('input', {type: 'checkbox', checked: true, id: `show-type-${t.name}`});
    show.dataset.type = t.name;
    show.addEventListener('change', () => {
      if (show.checked) state.hiddenTypes.delete(t.name); else state.hiddenTypes.add(t.name);
      applyVisibility();
    });
    legend.append(el('label', {title: `${t.mode} mode, ${t.grip}, palm offset ${t.palm_offset} m`},
      show, swatch(), t.name));
    const ask = el('input', {type: 'checkbox', checked: true, id: `ask-type-${t.name}`});
    ask.dataset.type = t.name;
    request.append(el('label', {}, ask, swatch(), t.name));
  });
}

function fillGraspTable() {
  const body = $('grasps').tBodies[0];
  body.replaceChildren();
  for (const g of state.current.grasps) {
    const tr = el('tr', {},
      el('td', {textContent: g.id}),
      el('td', {}, el('span', {className: 'swatch',
        style: `background:${TYPE_COLOURS[g.type_index % TYPE_COLOURS.length]}`}), g.type),
      el('td', {textContent: g.probability.toFixed(3)}),
      el('td', {className: 'alternatives', textContent: alternatives(g)}),
      el('td', {textContent: g.contact_point.map((v) => v.toFixed(3)).join(', ')}),
      el('td', {className: 'outcome', textContent: state.outcomes[g.id] || ''}));
    tr.dataset.graspId = g.id;
    tr.dataset.type = g.type;
    tr.addEventListener('click', () => select(g.id));
    body.append(tr);
  }
}

// The pose's other feasible types, best first ("pincher .61 · basic_power .40"): what a robot
// that cannot execute the listed type can use at the same pose.
function alternatives(g) {
  return (g.feasible_types || []).filter((t) => t !== g.type)
    .map((t) => `${t} ${g.probabilities[t].toFixed(2)}`).join(' · ');
}

function select(id) {
  state.selected = id;
  for (const d of drawn) {
    const on = d.grasp.id === id;
    for (const part of d.hand.children) {
      if (part.isMesh) part.material = on ? materials[d.grasp.type_index].selected : materials[d.grasp.type_index].solid;
    }
  }
  for (const tr of $('grasps').tBodies[0].rows) tr.classList.toggle('selected', Number(tr.dataset.graspId) === id);
  const box = $('selected');
  const g = state.current && state.current.grasps.find((x) => x.id === id);
  $('outcome-status').textContent = '';
  delete $('outcome-status').dataset.result;
  if (!g) {
    box.className = 'muted';
    box.textContent = 'click a hand or a row';
    $('outcome-buttons').hidden = true;
    applyVisibility();
    return;
  }
  box.className = '';
  // every type's probability at this pose; the infeasible ones marked as such
  const feasible = new Set(g.feasible_types || [g.type]);
  const probs = Object.entries(g.probabilities)
    .map(([t, p]) => `${t} ${p.toFixed(3)}${feasible.has(t) ? '' : ' (infeasible)'}`).join(' · ');
  const tool = g.tool_pose ? g.tool_pose.position : g.pose.position;
  box.replaceChildren(
    el('div', {}, el('b', {textContent: `#${g.id} ${g.type}`}), ` p = ${g.probability.toFixed(3)}`),
    el('div', {className: 'muted probabilities', textContent: probs}),
    el('div', {textContent: `contact ${g.contact_point.map((v) => v.toFixed(3)).join(', ')} m`}),
    el('div', {textContent: `approach ${g.approach.map((v) => v.toFixed(2)).join(', ')}`}),
    el('div', {className: 'tool', textContent: `tool (TCP) ${tool.map((v) => v.toFixed(3)).join(', ')} m`}),
  );
  const reportable = state.outcomesEnabled && Boolean(state.current.outcome_id);
  $('outcome-buttons').hidden = !reportable;
  if (state.outcomesEnabled && !state.current.outcome_id) {
    $('outcome-status').textContent = 'this request has no outcome id (outcome storage was off or full)';
  }
  applyVisibility();
}

async function report(name) {
  const g = state.current && state.current.grasps.find((x) => x.id === state.selected);
  if (!g || !state.current.outcome_id) return;
  const status = $('outcome-status');
  status.textContent = 'recording…';
  try {
    const res = await api(`grasps/${encodeURIComponent(state.current.outcome_id)}/outcomes`, {
      method: 'POST',
      headers: {'Content-Type': 'application/json'},
      body: JSON.stringify({grasp_id: g.id, ...OUTCOMES[name]}),
    }, 'recording the outcome');
    const body = await res.json();
    state.outcomes[g.id] = name;
    fillGraspTable();
    select(g.id); // redraws the row's highlight (and clears the status line)
    status.textContent = body.recorded ? `recorded: #${g.id} ${name}` : `already recorded: #${g.id} ${name}`;
    status.dataset.result = 'recorded';
    pollRates().catch(() => {});
  } catch (err) {
    if (err.status === 401) { keyRefused(err); return; }
    status.textContent = `not recorded: ${err.message}`;
    status.dataset.result = 'error';
  }
}
for (const b of $('outcome-buttons').querySelectorAll('button')) {
  b.addEventListener('click', () => report(b.dataset.outcome));
}

function showHealth(s) {
  $('model-name').textContent = s.model ? `model: ${s.model.name} ${s.model.version}` : 'model: loading…';
  const g = s.grasps;
  const rows = [
    ['model', s.model ? `${s.model.name} ${s.model.version}${s.model_ready ? '' : ' (not ready)'}` : 'loading…'],
    ['config', s.model ? s.model.config : '–'],
    ['/grasps rate', `${fmt(g.rate_per_s, 2)} /s`],
    ['latency p50', `${fmt(g.latency_ms.p50)} ms`],
    ['latency p95', `${fmt(g.latency_ms.p95)} ms`],
    ['/grasps total', fmt(g.total, 0)],
    ['/grasps 4xx', fmt(g.by_class['4xx'], 0)],
    ['/grasps 5xx', fmt(g.by_class['5xx'], 0)],
    ['all routes 4xx / 5xx', `${fmt(s.requests.by_class['4xx'], 0)} / ${fmt(s.requests.by_class['5xx'], 0)}`],
    ['queue depth', fmt(s.queue_depth, 0)],
    ['in flight', fmt(s.in_flight, 0)],
    ['rejected', Object.entries(s.rejected).map(([k, v]) => `${k} ${v}`).join(', ') || '0'],
  ];
  const dl = $('health');
  dl.replaceChildren(...rows.flatMap(([k, v]) => {
    const dd = el('dd', {textContent: v});
    dd.dataset.key = k;
    if ((k === '/grasps 5xx' && g.by_class['5xx'] > 0) || (k === 'model' && !s.model_ready)) dd.className = 'bad';
    return [el('dt', {textContent: k}), dd];
  }));
  $('health-window').textContent = `(rates over the last ${fmt(s.window_s, 0)} s; latency quantiles from the `
    + `/metrics buckets over the ${g.latency_ms.over})`;
  state.outcomesEnabled = s.outcomes_enabled;
  $('rates-section').hidden = !s.outcomes_enabled;
}

let ratesShown = '';
function showRates(summary) {
  const key = JSON.stringify(summary.types);
  if (key === ratesShown) return; // unchanged: keep the rows (and a hover on them)
  ratesShown = key;
  const body = $('rates').tBodies[0];
  const rows = Object.entries(summary.types).map(([t, b]) => el('tr', {},
    el('td', {textContent: t}),
    el('td', {textContent: `${b.succeeded}/${b.executed}`}),
    el('td', {textContent: b.success_rate === null ? '–'
      : `${(100 * b.success_rate).toFixed(0)} % (${(100 * b.ci95[0]).toFixed(0)}–${(100 * b.ci95[1]).toFixed(0)})`})));
  if (!rows.length) rows.push(el('tr', {}, el('td', {colSpan: 3, className: 'muted', textContent: 'no outcomes yet'})));
  body.replaceChildren(...rows);
}

let recentShown = '';
function showRecent(list) {
  const ol = $('recent');
  const current = state.current ? state.current.request_id : null;
  const key = JSON.stringify([current, list.requests.map((r) => r.request_id)]);
  if (key === recentShown) return; // unchanged: keep the list (and a hover or click on it)
  recentShown = key;
  ol.replaceChildren(...list.requests.map((r) => {
    const best = r.grasps[0];
    const when = new Date(r.received_at).toLocaleTimeString();
    const li = el('li', {},
      el('div', {}, el('b', {textContent: when}), ` · ${r.grasps.length} grasps · ${fmt(r.timings_ms.total, 0)} ms`),
      el('div', {className: 'muted small', textContent:
        `${r.counts.points_in ?? '?'} pts · ${r.counts.generated ?? '?'} → ${r.counts.scored ?? '?'} candidates`
        + (best ? ` · best ${best.type} ${best.probability.toFixed(2)}` : '')}));
    li.dataset.requestId = r.request_id;
    li.title = r.request_id;
    if (r.request_id === current) li.className = 'current';
    li.addEventListener('click', () => openRecent(r.request_id, r));
    return li;
  }));
  ol.dataset.count = String(list.requests.length);
}

async function openRecent(requestId, fallback) {
  try {
    const entry = await (await api(`requests/recent/${encodeURIComponent(requestId)}`, {}, 'the request')).json();
    showScene(entry);
  } catch (err) {
    if (err.status === 404 && fallback) { showScene(fallback); return; }
    failed(err, 'opening the request');
  }
}

// ------------------------------------------------------------------------------ polling
async function pollStats() {
  const s = await (await api('stats', {}, 'health')).json();
  showHealth(s);
}
async function pollRecent() {
  showRecent(await (await api('requests/recent', {}, 'recent requests')).json());
}
async function pollRates() {
  if (!state.outcomesEnabled) return;
  showRates(await (await api('outcomes/summary', {}, 'success rates')).json());
}
async function pollAll() {
  try {
    await pollStats();
    await Promise.all([pollRecent(), pollRates()]);
  } catch (err) {
    failed(err, `reading ${err.what || 'the service'}`);
  }
}
function startPolling() {
  stopPolling();
  pollAll();
  state.polling = setInterval(pollAll, POLL_MS);
}
function stopPolling() {
  if (state.polling) clearInterval(state.polling);
  state.polling = null;
}

// ------------------------------------------------------------------------------ requests
function readNpy(bytes) {
  // .npy: magic, version, header length, a Python dict literal, then the raw array
  const view8 = bytes instanceof Uint8Array ? bytes : new Uint8Array(bytes);
  if (view8[0] !== 0x93 || String.fromCharCode(...view8.slice(1, 6)) !== 'NUMPY') throw new Error('not an .npy array');
  const major = view8[6];
  const dv = new DataView(view8.buffer, view8.byteOffset, view8.byteLength);
  const hlen = major === 1 ? dv.getUint16(8, true) : dv.getUint32(8, true);
  const start = major === 1 ? 10 : 12;
  const header = new TextDecoder().decode(view8.slice(start, start + hlen));
  const descr = /'descr':\s*'([^']+)'/.exec(header)[1];
  const fortran = /'fortran_order':\s*True/.test(header);
  const shape = /'shape':\s*\(([^)]*)\)/.exec(header)[1].split(',').filter((s) => s.trim()).map(Number);
  const data = view8.slice(start + hlen); // a copy: aligned for the typed array
  const types = {'<f8': Float64Array, '<f4': Float32Array};
  if (!types[descr]) throw new Error(`dtype ${descr}: expected little-endian float32 or float64`);
  return {values: new types[descr](data.buffer), shape, fortran};
}

function poseFromNpy(bytes, name) {
  const {values, shape, fortran} = readNpy(bytes);
  if (shape.length !== 2 || shape[0] !== 4 || shape[1] !== 4) throw new Error(`${name}: a camera pose must be 4×4`);
  return [0, 1, 2, 3].map((r) => [0, 1, 2, 3].map((c) => values[fortran ? c * 4 + r : r * 4 + c]));
}

function intrinsics() {
  const v = (id) => Number($(id).value);
  return {fx: v('fx'), fy: v('fy'), cx: v('cx'), cy: v('cy')};
}

// Files → the request's clouds and one file part per cloud (POST /grasps, multipart).
async function cloudParts(files) {
  const clouds = [], parts = [];
  for (const file of files) {
    const name = file.name.toLowerCase();
    if (name.endsWith('.npz')) {
      // an archive of points_0.npy, camera_pose_0.npy, …: sent as .npy parts plus poses
      let zip;
      try { zip = unzipSync(new Uint8Array(await file.arrayBuffer())); } catch (exc) {
        throw new Error(`${file.name} is not a readable .npz archive (${exc.message})`);
      }
      const members = Object.keys(zip);
      const indices = members.map((m) => /^points_(\d+)\.npy$/.exec(m)).filter(Boolean).map((m) => Number(m[1]))
        .sort((a, b) => a - b);
      if (!indices.length && zip['points.npy']) indices.push(null);
      if (!indices.length) throw new Error(`${file.name} holds ${members.join(', ')}; expected points_0.npy, …`);
      for (const i of indices) {
        const suffix = i === null ? '' : `_${i}`;
        const pose = zip[`camera_pose${suffix}.npy`];
        clouds.push(pose ? {camera_pose: poseFromNpy(pose, `camera_pose${suffix}`)} : {});
        parts.push(['cloud', new Blob([zip[`points${suffix}.npy`]]), `${file.name}-points${suffix}.npy`]);
      }
    } else if (name.endsWith('.png')) {
      clouds.push({intrinsics: intrinsics()});
      parts.push(['depth', file, file.name]);
    } else if (/\.(ply|pcd|npy)$/.test(name)) {
      clouds.push({});
      parts.push(['cloud', file, file.name]);
    } else {
      throw new Error(`${file.name}: give a .ply, .pcd, .npz, .npy or depth .png file`);
    }
  }
  return {clouds, parts};
}

function requestOptions() {
  const types = [...$('opt-types').querySelectorAll('input:checked')].map((i) => i.dataset.type);
  const out = {
    num_candidates: Number($('opt-k').value),
    top_k: Number($('opt-topk').value),
    max_scored: Number($('opt-maxscored').value),
    table: $('opt-table').value,
    ranking: $('opt-ranking').value,
  };
  if ($('opt-topdown').checked) {
    out.approach = {direction: [0, 0, -1], max_angle_deg: Number($('opt-cone').value)};
  }
  if (state.gripper && types.length !== state.gripper.types.length) out.grasp_types = types;
  return out;
}

async function detect(files) {
  const status = $('detect-status');
  banner(null);
  $('detect').disabled = $('example').disabled = true;
  view.dataset.state = 'loading';
  status.textContent = 'sending…';
  try {
    const {clouds, parts} = await cloudParts(files);
    const form = new FormData();
    form.append('request', new Blob([JSON.stringify({clouds, ...requestOptions()})], {type: 'application/json'}),
      'request.json');
    for (const [field, blob, name] of parts) form.append(field, blob, name);
    const t0 = performance.now();
    const res = await api('grasps', {method: 'POST', body: form}, 'the detection');
    const response = await res.json();
    status.textContent = `${response.grasps.length} grasps in ${fmt(performance.now() - t0, 0)} ms `
      + `(service: ${fmt(response.timings_ms.total, 0)} ms)`;
    for (const w of response.warnings || []) status.textContent += ` · ${w.code}`;
    let entry;
    try {
      entry = await (await api(`requests/recent/${encodeURIComponent(response.request_id)}`, {}, 'the scene')).json();
    } catch (err) {
      if (err.status !== 404) throw err;
      entry = {...response, cloud: null}; // answered by another worker: hands only
    }
    entry.outcome_id = response.outcome_id ?? entry.outcome_id;
    showScene(entry);
    pollRecent().catch(() => {});
  } catch (err) {
    view.dataset.state = state.current ? 'ready' : 'error';
    status.textContent = '';
    if (err instanceof ApiError && err.status === 401) keyRefused(err);
    else banner('error', `The detection failed: ${err.message}`);
  } finally {
    $('detect').disabled = !state.files.length || !state.gripper;
    $('example').disabled = !state.gripper;
  }
}

function chooseFiles(list) {
  state.files = [...list];
  $('files').textContent = state.files.length ? state.files.map((f) => f.name).join(', ') : 'no file chosen';
  $('intrinsics').hidden = !state.files.some((f) => f.name.toLowerCase().endsWith('.png'));
  $('detect').disabled = !state.files.length || !state.gripper;
}

$('file').addEventListener('change', (e) => chooseFiles(e.target.files));
const drop = $('drop');
drop.addEventListener('dragover', (e) => { e.preventDefault(); drop.classList.add('over'); });
drop.addEventListener('dragleave', () => drop.classList.remove('over'));
drop.addEventListener('drop', (e) => {
  e.preventDefault();
  drop.classList.remove('over');
  chooseFiles(e.dataTransfer.files);
});
$('options').addEventListener('submit', (e) => {
  e.preventDefault();
  if (state.files.length) detect(state.files);
});
$('example').addEventListener('click', async () => {
  try {
    const blob = await (await api('ui/example-scene.npz', {}, 'the example scene')).blob();
    chooseFiles([new File([blob], 'example-scene.npz')]);
    await detect(state.files);
  } catch (err) {
    failed(err, 'loading the example scene');
  }
});
$('colour-by').addEventListener('change', colourCloud);
$('show-approach').addEventListener('change', applyVisibility);
$('show-pregrasp').addEventListener('change', applyVisibility);
$('reset-view').addEventListener('click', resetView);

// ------------------------------------------------------------------------------ start
function setReady(ready) {
  $('example').disabled = !ready;
  $('detect').disabled = !ready || !state.files.length;
  document.body.dataset.ready = ready ? 'true' : 'false';
}

async function connect() {
  banner(null);
  try {
    state.gripper = await (await api('gripper', {}, 'the gripper')).json();
  } catch (err) {
    state.gripper = null;
    failed(err, 'Cannot read the gripper from the service');
    return;
  }
  $('key-section').hidden = true;
  $('key-status').textContent = state.key ? 'key accepted' : '';
  $('key-forget').hidden = !state.key;
  buildTemplates(state.gripper);
  typeControls(state.gripper);
  setReady(true);
  startPolling();
}

$('key-form').addEventListener('submit', (e) => {
  e.preventDefault();
  state.key = $('key-input').value.trim();
  sessionStorage.setItem(KEY_STORE, state.key);
  $('key-input').value = '';
  connect();
});
$('key-forget').addEventListener('click', () => {
  sessionStorage.removeItem(KEY_STORE);
  state.key = '';
  $('key-forget').hidden = true;
  keyRefused({code: null});
});

async function boot() {
  setReady(false);
  resize();
  let config;
  try {
    config = await (await fetch(new URL('ui/config', ROOT))).json();
  } catch (exc) {
    banner('error', `The service does not answer (${exc.message})`);
    return;
  }
  if (config.auth_required && !state.key) {
    keyRefused({code: null});
    return;
  }
  await connect();
}
boot();
