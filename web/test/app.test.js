// @vitest-environment jsdom
// The page in jsdom: keyboard map, actions, the drop-down, loading, the score board and the
// controls. jsdom has no 2D canvas, so drawing goes to a recording stub.
import { beforeEach, describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { SHORTCUTS, actionForKey, applyAction } from '../src/controls.js';
import { App, API } from '../src/app.js';
import { Camera, ReplayModel } from '../src/model.js';
import { Renderer, staminaColor } from '../src/render.js';
import { encodeReplay, syntheticFrames } from './encode.js';

function recordingContext() {
  const calls = [];
  const ctx = new Proxy({}, {
    get(target, prop) {
      if (prop in target) return target[prop];
      if (prop === 'measureText') return (t) => ({ width: 6 * String(t).length });
      if (prop === 'calls') return calls;
      return (...args) => { calls.push([prop, ...args]); };
    },
    set(target, prop, value) { target[prop] = value; return true; },
  });
  return ctx;
}

const html = readFileSync(join(dirname(fileURLToPath(import.meta.url)), '..', 'index.html'), 'utf8');
const body = html.slice(html.indexOf('<body>') + 6, html.indexOf('</body>')).replace(/<script[^>]*><\/script>/, '');

function key(k, extra = {}) {
  return { key: k, shiftKey: false, ctrlKey: false, altKey: false, metaKey: false, target: { tagName: 'CANVAS' }, ...extra };
}

describe('keyboard map', () => {
  it('maps the documented keys', () => {
    expect(actionForKey(key(' '))).toBe('toggle');
    expect(actionForKey(key('ArrowRight'))).toBe('stepForward');
    expect(actionForKey(key('ArrowLeft'))).toBe('stepBack');
    expect(actionForKey(key('ArrowRight', { shiftKey: true }))).toBe('skipForward');
    expect(actionForKey(key('+'))).toBe('faster');
    expect(actionForKey(key('-'))).toBe('slower');
    expect(actionForKey(key('g'))).toBe('nextGoal');
    expect(actionForKey(key('G', { shiftKey: true }))).toBe('prevGoal');
    expect(actionForKey(key('k'))).toBe('nextKickOff');
    expect(actionForKey(key('?'))).toBe('help');
    expect(actionForKey(key('q'))).toBeNull();
  });
  it('leaves browser shortcuts and form fields alone', () => {
    expect(actionForKey(key('+', { ctrlKey: true }))).toBeNull();
    expect(actionForKey(key('g', { target: { tagName: 'SELECT' } }))).toBeNull();
    expect(actionForKey(key('g', { target: { tagName: 'INPUT', type: 'text' } }))).toBeNull();
    expect(actionForKey(key('ArrowRight', { target: { tagName: 'INPUT', type: 'range' } }))).toBe('stepForward');
  });
  it('has one action per key and a help text for each', () => {
    const keys = SHORTCUTS.flatMap((s) => s.keys);
    expect(new Set(keys).size).toBe(keys.length);
    for (const s of SHORTCUTS) expect(s.help.length).toBeGreaterThan(2);
  });
});

describe('actions', () => {
  const setup = () => {
    const model = new ReplayModel({ teams: { l: 'A', r: 'B' }, frames: syntheticFrames(300, { kickOffs: [0, 200] }).map((f) => ({ ...f, mode: f.mode === 4 ? 'kick_off_l' : 'play_on' })) });
    const camera = new Camera();
    const canvas = { getContext: () => recordingContext(), width: 0, height: 0 };
    const renderer = new Renderer(canvas, camera);
    return { model, camera, renderer };
  };
  it('drives the clock, jumps and view options', () => {
    const ctx = setup();
    const { model, camera, renderer } = ctx;
    applyAction('toggle', ctx);
    expect(model.playing).toBe(true);
    applyAction('stepForward', ctx);
    expect(model.playing).toBe(false);
    expect(model.t).toBe(1);
    applyAction('skipForward', ctx);
    expect(model.t).toBe(101);
    applyAction('skipBack', ctx);
    expect(model.t).toBe(1);
    applyAction('nextKickOff', ctx);
    expect(model.t).toBe(200);
    applyAction('end', ctx);
    expect(model.t).toBe(299);
    applyAction('start', ctx);
    expect(model.t).toBe(0);
    applyAction('faster', ctx);
    expect(model.speed).toBe(2);
    applyAction('zoomIn', ctx);
    expect(camera.zoom).toBeCloseTo(1.25);
    applyAction('follow', ctx);
    expect(camera.follow).toBe(true);
    expect(camera.zoom).toBeGreaterThanOrEqual(2);
    applyAction('resetZoom', ctx);
    expect([camera.zoom, camera.follow]).toEqual([1, false]);
    applyAction('offside', ctx);
    expect(renderer.options.offside).toBe(false);
    applyAction('interpolate', ctx);
    expect(model.interpolate).toBe(false);
    expect(applyAction('nonsense', ctx)).toBe(false);
  });
  it('draws a frame with every layer on', () => {
    const ctx = setup();
    const canvasCtx = ctx.renderer.ctx;
    ctx.renderer.fit(1000, 650, 1);
    const state = { ...ctx.model.current(), decision: [{ kind: 2, x: 0, y: 0, x2: 5, y2: 5, color: '#00ff00' }, { kind: 5, object: 1, text: 'hello' }, { kind: 5, object: 255, text: 'team' }] };
    ctx.renderer.draw(state, ctx.model);
    const texts = canvasCtx.calls.filter((c) => c[0] === 'fillText').map((c) => c[1]);
    expect(texts).toContain('1'); // player numbers
    expect(texts).toContain('hello');
    expect(texts).toContain('team');
    const b = ctx.renderer.lastBallScreen;
    const want = ctx.camera.toScreen(state.ball.x, state.ball.y);
    expect(b).toEqual(want);
  });
});

describe('renderer details', () => {
  const setup = () => {
    const camera = new Camera();
    const ctx = recordingContext();
    const renderer = new Renderer({ getContext: () => ctx, width: 0, height: 0 }, camera);
    renderer.fit(1000, 650, 1);
    const frames = syntheticFrames(5);
    frames[4].players[1].state = 0x1 | 0x40000; // l2: yellow card
    frames[4].players[12].state = 0x1 | 0x80000; // r2: red card
    frames[4].players[2].point = { x: 10, y: 10 };
    const model = new ReplayModel({ teams: { l: 'A', r: 'B' }, frames: frames.map((f) => ({ ...f, mode: 'play_on' })) });
    model.seek(4);
    return { camera, ctx, renderer, model };
  };
  it('draws yellow and red cards', () => {
    const { ctx, renderer, model } = setup();
    const fills = [];
    const proxy = new Proxy(ctx, {
      get(t, prop) { return t[prop]; },
      set(t, prop, v) { if (prop === 'fillStyle') fills.push(v); t[prop] = v; return true; },
    });
    renderer.ctx = proxy;
    renderer.draw(model.current(), model);
    expect(fills).toContain('#ffd400');
    expect(fills).toContain('#e01010');
  });
  it('picks the player under the mouse', () => {
    const { camera, renderer, model } = setup();
    const p = model.frame.players[13]; // r3
    const at = camera.toScreen(p.x, p.y);
    expect(renderer.pick(model.current(), at.x + 2, at.y - 1, model)).toMatchObject({ side: 'r', unum: 3 });
    expect(renderer.pick(model.current(), 2, 2, model)).toBeNull();
  });
  it('colours stamina from red to green', () => {
    expect(staminaColor(0)).toBe('hsl(0,85%,48%)');
    expect(staminaColor(1)).toBe('hsl(120,85%,48%)');
    expect(staminaColor(2)).toBe('hsl(120,85%,48%)');
  });
});

describe('App in a page', () => {
  let app;
  let requests;
  let rafs;
  const frames = syntheticFrames(120, { goalAt: 60, kickOffs: [0, 65] });
  const replayBytes = encodeReplay({ frames, teams: { l: 'HELIOS_L', r: 'HELIOS_R' } });
  const list = { root: 'fixtures', logs: [{ path: 'rcg/a.rcg.gz', kind: 'rcg', bytes: 4096 }, { path: 'b.glr', kind: 'replay', bytes: 10 }] };

  beforeEach(() => {
    document.body.innerHTML = body;
    HTMLCanvasElement.prototype.getContext = function () { return this.__ctx || (this.__ctx = recordingContext()); };
    requests = [];
    rafs = [];
    const fetch = async (url) => {
      requests.push(url);
      if (url === API.list) return new Response(JSON.stringify(list), { status: 200 });
      if (url === API.replay('rcg/a.rcg.gz')) return new Response(replayBytes, { status: 200 });
      return new Response('forbidden: outside', { status: 403 });
    };
    app = new App({ document, window, fetch, now: () => 123, raf: (fn) => rafs.push(fn) });
  });

  it('draws the pitch before a log is chosen', () => {
    app.frame(0);
    const c = document.getElementById('field');
    expect(c.dataset.empty).toBe('1');
    const calls = app.renderer.ctx.calls.map((k) => k[0]);
    expect(calls).toContain('fillRect');
    expect(calls).toContain('arc'); // centre circle, corner arcs
    const n = app.renderer.ctx.calls.length;
    app.frame(16); // nothing changed: nothing drawn again
    expect(app.renderer.ctx.calls.length).toBe(n);
  });

  it('lists the logs in the drop-down', async () => {
    const logs = await app.loadList();
    expect(logs).toHaveLength(2);
    const options = [...document.querySelectorAll('#replay-select option')].map((o) => o.value);
    expect(options).toEqual(['', 'rcg/a.rcg.gz', 'b.glr']);
  });

  it('loads a replay and shows the score board, slider and marks', async () => {
    const model = await app.load('rcg/a.rcg.gz');
    expect(document.getElementById('status').textContent).not.toMatch(/cannot/);
    expect(model).not.toBeNull();
    expect(requests).toContain('api/replay?path=rcg%2Fa.rcg.gz');
    app.frame(0);
    const c = document.getElementById('field');
    expect(c.dataset.ready).toBe('1');
    expect(c.dataset.frame).toBe('0');
    expect(app.firstFrameMs).toBe(123);
    expect(document.getElementById('team-l').textContent).toBe('HELIOS_L');
    expect(document.getElementById('team-r').textContent).toBe('HELIOS_R');
    expect(document.getElementById('score').textContent).toBe('0 : 0');
    expect(document.getElementById('mode').textContent).toBe('kick off l');
    expect(document.getElementById('seek').max).toBe('119');
    expect(document.querySelectorAll('#marks .goal-l')).toHaveLength(1);
    const ballX = Number(c.dataset.ballX);
    const want = app.camera.toScreen(frames[0].ball.x, frames[0].ball.y);
    expect(ballX).toBeCloseTo(want.x, 1);
  });

  it('reacts to keys, buttons and the slider', async () => {
    await app.load('rcg/a.rcg.gz');
    const press = (k, opts = {}) => document.dispatchEvent(new KeyboardEvent('keydown', { key: k, bubbles: true, ...opts }));
    press('ArrowRight');
    expect(app.model.index).toBe(1);
    press('g');
    expect(app.model.index).toBe(10); // goal at 60, 50 frames before
    const seek = document.getElementById('seek');
    seek.value = '62';
    seek.dispatchEvent(new Event('input'));
    expect(app.model.index).toBe(62);
    app.frame(16);
    expect(document.getElementById('score').textContent).toBe('1 : 0');
    expect(document.getElementById('mode').textContent).toBe('goal l');
    expect(document.getElementById('cycle').textContent).toMatch(/\+2$/);
    document.getElementById('play').click();
    expect(app.model.playing).toBe(true);
    app.frame(32);
    expect(document.getElementById('play').textContent).toBe('❚❚');
    for (let k = 1; k <= 10; ++k) app.frame(32 + 100 * k); // one second at 1×: ten frames on
    expect(app.model.index).toBe(72);
    app.frame(32 + 1000 + 60000); // a long pause between animation frames (hidden tab) is capped
    expect(app.model.index).toBeLessThan(76);
    press(' ');
    expect(app.model.playing).toBe(false);
    press('+');
    app.frame(2000);
    expect(document.getElementById('speed').textContent).toBe('2×');
    const help = document.getElementById('help');
    expect(help.hidden).toBe(true);
    press('?');
    expect(help.hidden).toBe(false);
    expect(document.querySelectorAll('#help-table td.key').length).toBe(SHORTCUTS.length);
    press('Escape');
    expect(help.hidden).toBe(true);
    document.getElementById('opt-offside').click();
    expect(app.renderer.options.offside).toBe(false);
  });

  it('shows server errors instead of failing silently', async () => {
    expect(await app.load('../etc/passwd')).toBeNull();
    const status = document.getElementById('status');
    expect(status.textContent).toMatch(/403/);
    expect(status.classList.contains('error')).toBe(true);
  });
});
