// The formation editor page (formation.html): loads the list and a file from `gliders view`,
// wires pointer, keyboard and buttons to the EditorState, draws on every change, saves with
// PUT /api/formation. URL: ?root=served|team&path=REL[&ball=X,Y][&actual=X,Y;...x11] (the log
// player links here with the ball and the players of a frame, in the team's frame).
import { draw, hitTest, View } from './render.js';
import { EditorState, fromDocument, SIDES, toDocument, TYPES } from './state.js';

const $ = (id) => document.getElementById(id);
const canvas = $('field');
const ctx = canvas.getContext('2d');
const view = new View(canvas.clientWidth || 800, canvas.clientHeight || 600);
let state = null;
let drag = null;
const params = new URLSearchParams(location.search);

function status(text, error = false) {
  $('status').textContent = text;
  $('status').style.color = error ? '#ff6b6b' : '';
}

function parsePoints(text) {
  if (!text) return null;
  const pts = text.split(';').map((s) => s.split(',').map(Number)).map(([x, y]) => ({ x, y }));
  return pts.length === 11 && pts.every((p) => Number.isFinite(p.x) && Number.isFinite(p.y)) ? pts : null;
}

function resize() {
  const r = canvas.getBoundingClientRect();
  const dpr = window.devicePixelRatio || 1;
  canvas.width = Math.round(r.width * dpr);
  canvas.height = Math.round(r.height * dpr);
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  view.resize(r.width, r.height);
  render();
}

function render() {
  if (!state) return;
  const tri = state.currentTriangle();
  const near = tri >= 0 ? state.violations(tri) : [];
  const warnings = new Set(near.flatMap((v) => [v.a, v.b]));
  draw(ctx, view, state, { warnings });
  $('readout').textContent = `ball ${state.ball.x.toFixed(2)}, ${state.ball.y.toFixed(2)} · ${state.samples.length} samples · `
    + `${state.triangles.length} triangles · ${state.selected >= 0 ? `sample ${state.selected}` : 'interpolated'} · ${state.f.format}`;
  const list = $('samples-list');
  list.replaceChildren(...state.samples.map((s, k) => {
    const d = document.createElement('div');
    d.textContent = `${String(k).padStart(3)}  ball ${s.ball.x.toFixed(2).padStart(7)} ${s.ball.y.toFixed(2).padStart(7)}`;
    if (k === state.selected) d.className = 'sel';
    d.onclick = () => state.select(k);
    return d;
  }));
  const sel = list.querySelector('.sel');
  if (sel && sel.scrollIntoView) sel.scrollIntoView({ block: 'nearest' });
  const all = state.violations();
  $('warnings').replaceChildren(...(all.length ? [] : ['no crossing players']),
    ...near.map((v) => { const d = document.createElement('div'); d.textContent = `here: ${v.a} and ${v.b} meet (they cross)`; return d; }),
    ...(all.length ? [`${all.length} crossing pair(s) in all triangles`] : []));
  $('symmetric').checked = state.symmetric;
  $('triangles').checked = state.showTriangles;
  $('save').classList.toggle('dirty', state.dirty);
  $('from-frame').hidden = !state.actual;
  renderRoles();
}

let rolesDrawn = null;
function renderRoles() {
  const key = JSON.stringify(state.roles);
  if (key === rolesDrawn) return; // keep focus while typing
  rolesDrawn = key;
  const body = $('roles').querySelector('tbody');
  body.replaceChildren(...state.roles.map((r) => {
    const tr = document.createElement('tr');
    const cell = (el) => { const td = document.createElement('td'); td.append(el); tr.append(td); return el; };
    cell(document.createTextNode(String(r.number)));
    const name = cell(document.createElement('input'));
    name.value = r.name;
    name.onchange = () => { if (!state.setRole(r.number, { name: name.value })) { name.value = r.name; status('a role name is one word', true); } };
    const select = (options, value, onchange) => {
      const s = cell(document.createElement('select'));
      for (const o of options) { const opt = document.createElement('option'); opt.value = String(o); opt.textContent = String(o || '–'); s.append(opt); }
      s.value = String(value);
      s.onchange = () => onchange(s.value);
      return s;
    };
    select(state.isStatic && r.type === 'Unknown' ? [...TYPES, 'Unknown'] : TYPES, r.type, (v) => state.setRole(r.number, { type: v }));
    select(SIDES, r.side, (v) => state.setRole(r.number, { side: v }));
    select([0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11].filter((n) => n !== r.number), r.pair, (v) => state.setRole(r.number, { pair: Number(v) }));
    return tr;
  }));
}

async function loadList() {
  const res = await fetch('/api/formations');
  const list = await res.json();
  const sel = $('file-select');
  sel.replaceChildren();
  for (const f of list.files) {
    const o = document.createElement('option');
    o.value = `${f.root}:${f.path}`;
    o.textContent = `${f.root === 'team' ? 'team' : 'served'}: ${f.path} (${f.format})`;
    sel.append(o);
  }
  if (!list.files.length) sel.append(new Option('(no formation files)', ''));
  return list;
}

async function open(root, path) {
  const res = await fetch(`/api/formation?root=${encodeURIComponent(root)}&path=${encodeURIComponent(path)}`);
  if (!res.ok) { status(`${path}: ${(await res.text()).trim()}`, true); return; }
  const doc = await res.json();
  state = new EditorState(fromDocument(doc));
  state.onChange(render);
  $('file-select').value = `${root}:${path}`;
  const [bx, by] = (params.get('ball') || '').split(',').map(Number);
  state.actual = parsePoints(params.get('actual'));
  if (params.get('ball') && Number.isFinite(bx) && Number.isFinite(by)) state.setBall({ x: bx, y: by }, { snap: false });
  rolesDrawn = null;
  status(`${path}: ${doc.samples.length} samples`);
  window.formationEditor.state = state;
  render();
}

async function save() {
  if (!state) return;
  const root = state.f.root, path = state.f.path;
  const res = await fetch(`/api/formation?root=${encodeURIComponent(root)}&path=${encodeURIComponent(path)}`, {
    method: 'PUT', headers: { 'Content-Type': 'application/json' }, body: JSON.stringify(toDocument(state.f)),
  });
  if (!res.ok) { status(`not saved: ${(await res.text()).trim()}`, true); return false; }
  state.dirty = false;
  status(`saved ${path} (previous kept as ${path.split('/').pop()}.bak)`);
  render();
  return true;
}

const fieldPoint = (e) => { const r = canvas.getBoundingClientRect(); return view.toField({ x: e.clientX - r.left, y: e.clientY - r.top }); };
canvas.addEventListener('pointerdown', (e) => {
  if (!state) return;
  const r = canvas.getBoundingClientRect();
  const hit = hitTest(state, view, { x: e.clientX - r.left, y: e.clientY - r.top });
  canvas.focus();
  canvas.setPointerCapture(e.pointerId);
  if (hit && hit.kind === 'player') {
    drag = { kind: 'player', unum: hit.unum, started: false };
  } else if (hit && hit.kind === 'sample') {
    state.select(hit.index);
    drag = null;
  } else {
    drag = { kind: 'ball' };
    state.setBall(fieldPoint(e), { snap: false });
  }
});
canvas.addEventListener('pointermove', (e) => {
  if (!state || !drag) return;
  const p = fieldPoint(e);
  if (drag.kind === 'ball') state.setBall(p, { snap: false });
  else {
    // One undo step per drag: the first move records, the others only follow.
    state.movePlayer(drag.unum, p, { record: !drag.started });
    drag.started = true;
  }
});
canvas.addEventListener('pointerup', (e) => {
  if (state && drag && drag.kind === 'ball') state.setBall(fieldPoint(e)); // snaps onto a sample
  drag = null;
});

const actions = {
  add: () => state.addSample() || status(state.isStatic ? 'a static formation has one sample' : 'a sample with this ball exists already', true),
  insert: () => state.insertSample(Math.max(0, state.selected)) || status(state.isStatic ? 'a static formation has one sample' : 'a sample with this ball exists already', true),
  replace: () => state.replaceSample(state.selected) || status('select a sample to replace', true),
  delete: () => state.deleteSample(state.selected) || status('select a sample to delete', true),
  undo: () => state.undo(),
  redo: () => state.redo(),
  'from-frame': () => state.takeActual(),
};
for (const [id, fn] of Object.entries(actions)) $(id).addEventListener('click', () => state && fn());
$('save').addEventListener('click', save);
$('symmetric').addEventListener('change', (e) => { if (state) { state.symmetric = e.target.checked; render(); } });
$('triangles').addEventListener('change', (e) => { if (state) { state.showTriangles = e.target.checked; render(); } });
$('file-select').addEventListener('change', (e) => {
  const [root, ...rest] = e.target.value.split(':');
  if (root) open(root, rest.join(':'));
});

window.addEventListener('keydown', (e) => {
  if (!state || e.target.tagName === 'INPUT' || e.target.tagName === 'SELECT') return;
  const k = e.key;
  const ctrl = e.ctrlKey || e.metaKey;
  let done = true;
  if (ctrl && k.toLowerCase() === 's') save();
  else if (ctrl && k.toLowerCase() === 'z') (e.shiftKey ? state.redo() : state.undo());
  else if (ctrl && k.toLowerCase() === 'y') state.redo();
  else if (ctrl) done = false;
  else if (k === 'a' || k === 'A') actions.add();
  else if (k === 'i' || k === 'I') actions.insert();
  else if (k === 'r' || k === 'R') actions.replace();
  else if (k === 'Delete' || k === 'Backspace') actions.delete();
  else if (k === 'n' || k === 'N') state.next(1);
  else if (k === 'p' || k === 'P') state.next(-1);
  else if (k === 's' || k === 'S') { state.symmetric = !state.symmetric; render(); }
  else if (k === 't' || k === 'T') { state.showTriangles = !state.showTriangles; render(); }
  else if (k === 'f' || k === 'F') state.takeActual();
  else if (k.startsWith('Arrow')) {
    const step = e.shiftKey ? 0.1 : 1;
    const d = { ArrowLeft: [-step, 0], ArrowRight: [step, 0], ArrowUp: [0, -step], ArrowDown: [0, step] }[k];
    state.setBall({ x: state.ball.x + d[0], y: state.ball.y + d[1] }, { snap: false });
  } else done = false;
  if (done) e.preventDefault();
});
window.addEventListener('resize', resize);
window.addEventListener('beforeunload', (e) => { if (state && state.dirty) e.preventDefault(); });

// For the browser test and the console: the state, the view and save().
window.formationEditor = { state: null, view, save, open };

(async () => {
  resize();
  const list = await loadList();
  let root = params.get('root'), path = params.get('path');
  if (!path && list.files.length) [root, path] = [list.files[0].root, list.files[0].path];
  if (path) await open(root || 'team', path);
  resize();
  window.formationEditor.ready = true;
})().catch((err) => status(String(err), true));
