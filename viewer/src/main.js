// The page of `macromd view`: tabs for particles, fields, thermo and the editor; follows a live
// run by polling the frame index. State for tests and benchmarks is in window.__macromd.
import { getJson, getPacket } from './api.js';
import { ParticleView } from './particles.js';
import { FieldView } from './fields.js';
import { ThermoView } from './thermo.js';
import { ScenarioEditorView } from './editor.js';
import { drawColorbar, fmt } from './colors.js';
import './app.css';

const $ = id => document.getElementById(id);
const state = window.__macromd = { frameIndex: -1, frames: [], ready: false, errors: [], renders: 0, moving: false };

function showError(message) {
  const banner = $('error-banner');
  if (!message) { banner.hidden = true; return; }
  banner.hidden = false;
  banner.textContent = message;
  state.errors.push(message);
}

const params = new URLSearchParams(location.search);
const view = new ParticleView($('gl-canvas'), $('overlay'), { forceCanvas: params.get('renderer') === 'canvas' });
state.view = view;
if (params.get('lod')) view.lod.budget = Math.max(1, Number(params.get('lod')));  // a fixed subset size
state.renderer = view.renderer;
$('renderer-note').textContent = view.rendererNote || `renderer: ${view.renderer === 'webgl' ? 'WebGL point sprites' : 'Canvas 2D'}`;

let meta = null, loading = false, playing = false, colorSpec = null;
let wanted = null;  // the frame the slider asks for while another is loading

function redraw() { view.render(); ++state.renders; state.lastDraw = view.lastDraw; }

// Renders are coalesced into animation frames: a burst of mouse events costs one draw each frame.
let renderQueued = false;
function requestRender() {
  if (renderQueued) return;
  renderQueued = true;
  requestAnimationFrame(() => { renderQueued = false; redraw(); });
}
// The view is moving (camera, scrubbing, playing): draw the level-of-detail subset now and the
// whole set once nothing has moved for `restMs`.
const restMs = 250;
let restTimer = null;
function moved({ now = false } = {}) {
  view.moving = true;
  state.moving = true;
  if (now) redraw(); else requestRender();
  clearTimeout(restTimer);
  restTimer = setTimeout(() => {
    if (playing) return moved();
    view.moving = false;
    state.moving = false;
    requestRender();
  }, restMs);
}

function colorOptions(frame) {
  const sel = $('color-by'), current = sel.value;
  const options = [['species', 'species']];
  if (frame.data.body) options.push(['body', 'body']);
  for (const name of Object.keys(frame.data))
    if (name.startsWith('column:')) options.push([name, name.slice(7)]);
  const key = options.map(o => o[0]).join(',');
  if (sel.dataset.key !== key) {
    sel.dataset.key = key;
    sel.innerHTML = options.map(([v, l]) => `<option value="${v}">${l}</option>`).join('');
    sel.value = options.some(o => o[0] === current) ? current : 'species';
  }
}

function applyColoring() {
  if (!state.frame) return;
  const by = $('color-by').value;
  let range = null;
  if (!$('auto-range').checked) {
    const lo = Number($('range-min').value), hi = Number($('range-max').value);
    if (Number.isFinite(lo) && Number.isFinite(hi) && hi > lo) range = [lo, hi];
  }
  colorSpec = view.setColoring(by, range);
  if (colorSpec.range && $('auto-range').checked) {
    $('range-min').value = Number(colorSpec.range[0].toPrecision(6));
    $('range-max').value = Number(colorSpec.range[1].toPrecision(6));
  }
  drawColorbar($('colorbar'), colorSpec);
  state.colorBy = by;
}

function showPick() {
  const i = view.picked, f = state.frame;
  if (i === null || !f || i >= f.n) { $('pick-info').textContent = 'no particle there'; state.pickedInfo = null; return; }
  const info = { id: f.data.id[i], species: meta.scenario.species[f.data.species[i]].name };
  if (f.data.body) info.body = meta.scenario.bodies[f.data.body[i]].name;
  const p = f.data.position;
  info.position = [p[3 * i], p[3 * i + 1], p[3 * i + 2]].slice(0, meta.scenario.dimension);
  for (const name of Object.keys(f.data)) if (name.startsWith('column:')) info[name.slice(7)] = f.data[name][i];
  state.pickedInfo = info;
  $('pick-info').textContent = Object.entries(info).map(([k, v]) =>
    `${k} = ${Array.isArray(v) ? v.map(fmt).join(', ') : typeof v === 'number' ? fmt(v) : v}`).join('   ');
}

async function loadFrame(k, { interactive = false } = {}) {
  if (k < 0 || k >= state.frames.length) return;
  loading = state.loading = true;
  try {
    const frame = await getPacket(`/api/frame/${k}`);
    frame.walls = state.frames[k] && state.frames[k].walls;
    state.frame = frame;
    state.frameIndex = k;
    view.setFrame(frame);
    colorOptions(frame);
    applyColoring();
    $('particle-count').textContent = `${frame.n.toLocaleString('en-US')} particles`;
    $('particle-count').dataset.n = frame.n;
    $('frame-slider').value = k;
    $('frame-label').textContent = `frame ${k + 1} / ${state.frames.length}, step ${frame.step}, t = ${fmt(frame.time)}`;
    if (view.picked !== null) showPick();
    if (interactive) moved({ now: true }); else redraw();
    showError(null);
  } catch (e) {
    showError(`frame ${k}: ${e.message}`);
  } finally {
    loading = state.loading = false;
    state.loadedFrame = state.frameIndex;
    // A scrub that came while another load (a live poll's) was going on.
    setTimeout(() => { if (wanted !== null && !loading) scrubTo(wanted); }, 0);
  }
}

async function refreshIndex() {
  const index = await getJson('/api/frames');
  const grew = index.frames.length !== state.frames.length;
  state.frames = index.frames;
  state.live = index.live;
  $('live-badge').hidden = !index.live;
  $('frame-slider').max = Math.max(0, index.frames.length - 1);
  if (index.error) showError(index.error);
  if (!index.frames.length) $('frame-label').textContent = index.error ? 'no frames' : 'no frames yet';
  if (grew && !loading && index.frames.length &&
      (state.frameIndex < 0 || ($('follow').checked && index.live)))
    await loadFrame(index.frames.length - 1 === state.frameIndex ? state.frameIndex : (state.frameIndex < 0 ? 0 : index.frames.length - 1));
  return index;
}

async function openRun() {
  const m = await getJson('/api/meta');
  state.mode = m.mode;
  if (!m.run) return false;
  meta = m.run;
  state.meta = meta;
  document.body.classList.toggle('dim3', meta.scenario.dimension === 3);
  $('run-name').textContent = `${meta.scenario.name} (${meta.run}, ${meta.scenario.dimension}D)`;
  view.setScene(meta.scenario);
  if (meta.trajectory.error) showError(meta.trajectory.error);
  state.frameIndex = -1;
  state.frames = [];
  await refreshIndex();
  redraw();
  return true;
}

// Controls.
// Scrubbing: while the slider is dragged, the newest position wins and frames in between that
// are still loading are skipped.
async function scrubTo(k) {
  wanted = k;
  if (loading) return;
  while (wanted !== null) {
    const next = wanted;
    wanted = null;
    await loadFrame(next, { interactive: true });
  }
}
$('frame-slider').addEventListener('input', e => scrubTo(Number(e.target.value)));
$('step-back').addEventListener('click', () => loadFrame(state.frameIndex - 1));
$('step-fwd').addEventListener('click', () => loadFrame(state.frameIndex + 1));
$('play').addEventListener('click', () => {
  playing = !playing;
  state.playing = playing;
  $('play').textContent = playing ? 'Pause' : 'Play';
  const tick = async () => {
    if (!playing) return;
    const next = state.frameIndex + 1 < state.frames.length ? state.frameIndex + 1 : 0;
    await loadFrame(next, { interactive: true });
    setTimeout(tick, 30);
  };
  tick();
});
$('color-by').addEventListener('change', () => { $('auto-range').checked = true; applyColoring(); redraw(); });
$('auto-range').addEventListener('change', () => {
  $('range-min').disabled = $('range-max').disabled = $('auto-range').checked;
  applyColoring(); redraw();
});
for (const id of ['range-min', 'range-max']) $(id).addEventListener('change', () => { applyColoring(); redraw(); });
for (const id of ['slab-on', 'slab-axis', 'slab-center', 'slab-width'])
  $(id).addEventListener('input', () => {
    view.slab = { on: $('slab-on').checked, axis: Number($('slab-axis').value),
      center: Number($('slab-center').value), width: Number($('slab-width').value) };
    moved();
  });
$('reset-view').addEventListener('click', () => { view.resetView(); redraw(); });
$('screenshot').addEventListener('click', () => {
  const a = document.createElement('a');
  a.href = view.screenshot();
  a.download = `macromd-frame-${state.frame ? state.frame.step : 0}.png`;
  a.click();
});

// Mouse: drag pans (rotates in 3D; shift-drag pans there), wheel zooms, click picks.
const canvas = $('gl-canvas');
let drag = null;
canvas.addEventListener('mousedown', e => { drag = { x: e.clientX, y: e.clientY, moved: false, button: e.button, shift: e.shiftKey }; });
window.addEventListener('mousemove', e => {
  if (!drag) return;
  const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
  if (Math.abs(dx) + Math.abs(dy) > 2) drag.moved = true;
  if (!drag.moved) return;
  if (view.dimension === 3 && drag.button === 0 && !drag.shift) view.rotate(dx, dy); else view.pan(dx, dy);
  drag.x = e.clientX; drag.y = e.clientY;
  moved();
});
window.addEventListener('mouseup', e => {
  if (drag && !drag.moved) {
    const r = canvas.getBoundingClientRect();
    view.pick(e.clientX - r.left, e.clientY - r.top);
    showPick();
    redraw();
  }
  drag = null;
});
canvas.addEventListener('wheel', e => {
  e.preventDefault();
  const r = canvas.getBoundingClientRect();
  view.zoom(Math.exp(-e.deltaY * 0.0015), e.clientX - r.left, e.clientY - r.top);
  moved();
}, { passive: false });
canvas.addEventListener('contextmenu', e => e.preventDefault());
window.addEventListener('resize', requestRender);

// Tabs.
const fields = new FieldView({
  canvas: $('field-canvas'), output: $('field-output'), window: $('field-window'), name: $('field-name'),
  arrows: $('field-arrows'), line: $('field-line'), probe: $('field-probe'), profile: $('field-profile'),
  colorbar: $('field-colorbar'), slice: $('field-slice') });
const thermo = new ThermoView({ plot: $('thermo-plot'), columns: $('thermo-columns') });
state.fields = fields;
state.thermo = thermo;
let activeTab = 'particles';
async function showTab(name) {
  activeTab = name;
  for (const b of document.querySelectorAll('#tabs button')) b.classList.toggle('active', b.dataset.tab === name);
  for (const s of document.querySelectorAll('.tab')) s.classList.toggle('active', s.id === 'tab-' + name);
  try {
    if (name === 'fields' && meta) await fields.refresh();
    if (name === 'thermo' && meta) await thermo.refresh();
    if (name === 'particles') redraw();
  } catch (e) { showError(`${name}: ${e.message}`); }
}
state.showTab = showTab;
for (const b of document.querySelectorAll('#tabs button')) b.addEventListener('click', () => showTab(b.dataset.tab));

// Live runs: the frame index, thermo and fields are polled; the server reads only what was added.
async function poll() {
  try {
    if (!meta) { if (state.mode === 'scenario' && state.runStarted) await openRun(); }
    else if (state.live !== false || state.runStarted) {
      const index = await refreshIndex();
      if (index.live || state.runStarted) {
        if (activeTab === 'thermo') await thermo.refresh();
        if (activeTab === 'fields') await fields.refresh();
      }
      if (!index.live && state.runStarted) {
        const status = await getJson('/api/run');
        if (!status.running) state.runStarted = false;
      }
    }
  } catch (e) { showError(e.message); }
  setTimeout(poll, 1500);
}

(async () => {
  try {
    const m = await getJson('/api/meta');
    state.mode = m.mode;
    if (m.editor) {
      const editor = new ScenarioEditorView({
        editor: $('editor'), file: $('editor-file'), saveName: $('save-name'), save: $('save'),
        preview: $('preview-btn'), run: $('run-btn'), runState: $('run-state'), status: $('editor-status'),
        canvas: $('preview-canvas'), bodies: $('preview-bodies') }, () => {
        state.runStarted = true;
        meta = null;
        showTab('particles');
      });
      await editor.open();
      state.editorView = editor;
    } else {
      document.querySelector('#tabs button[data-tab=editor]').hidden = true;
    }
    if (m.run) await openRun();
    else if (m.editor) showTab('editor');
  } catch (e) {
    showError(e.message);
  }
  state.ready = true;
  poll();
})();
