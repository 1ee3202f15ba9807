// @vitest-environment jsdom
// The live mode: the JSON monitor protocol into the model, following the newest frame, the
// referee commands and their permissions, reconnecting, the page controls.
import { beforeEach, describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { App } from '../src/app.js';
import {
  BATCH_SUBPROTOCOL, DISPINIT, LIVE_DECISION_LAG, LiveConnection, LiveGame, LiveModel, liveEndpoint, parseMonitorMessage, playerTypeRows, referee,
  decisionFromLine, refereePermissions, showToFrame,
} from '../src/live.js';
import { LiveUi, mountLive } from '../src/live_ui.js';

function show(time, { mode = 'play_on', ball = { x: 0, y: 0 }, stime, scoreL = 0, types = [] } = {}) {
  const players = [];
  for (const side of ['l', 'r'])
    for (let u = 1; u <= 11; ++u)
      players.push({ side, unum: u, type: types[u - 1] ?? 0, state: 1, x: (side === 'l' ? -1 : 1) * u * 3, y: 5, vx: 0, vy: 0,
        body: 0, neck: 0, vq: 'h', vw: 90, fdist: 0, fdir: 0, stamina: 8000, effort: 1, recovery: 1, capacity: 130600 });
  const s = { time, mode, team: { l: { name: 'A', score: scoreL }, r: { name: 'B', score: 0 } }, ball: { ...ball, vx: 0, vy: 0 }, players };
  if (stime) s.stime = stime;
  return JSON.stringify({ show: s });
}

describe('monitor messages', () => {
  it('parses the kinds and keeps errors apart', () => {
    expect(parseMonitorMessage('{"server_param":{"half_time":300}}')).toEqual({ kind: 'server_param', body: { half_time: 300 } });
    expect(parseMonitorMessage('(error no_more_monitor)').kind).toBe('error');
    expect(parseMonitorMessage('{"show":').kind).toBe('bad');
    expect(parseMonitorMessage('{"a":1,"b":2}').kind).toBe('bad');
  });
  it('turns a show into a player frame', () => {
    const f = showToFrame(JSON.parse(show(7, { mode: 'kick_off_l', ball: { x: 1.5, y: -2 }, scoreL: 2 })).show);
    expect(f.cycle).toBe(7);
    expect(f.mode).toBe('kick_off_l');
    expect(f.score).toEqual([2, 0]);
    expect(f.ball).toMatchObject({ x: 1.5, y: -2 });
    expect(f.players).toHaveLength(22);
    expect(f.players[12]).toMatchObject({ side: 'r', unum: 2, x: 6, viewWidth: 90, focus: null, point: null });
  });
  it('keeps params, types, frames and messages; a repeated show replaces the last', () => {
    const g = new LiveGame();
    g.ingest('{"server_param":{"half_time":300,"coach":false}}');
    g.ingest('{"player_type":{"id":3,"player_speed_max":1.1}}');
    g.ingest(show(1));
    g.ingest(show(2));
    g.ingest(show(2, { ball: { x: 9, y: 0 } }));
    g.ingest(show(2, { stime: 1 }));
    g.ingest('{"msg":{"time":2,"board":1,"message":"(referee foul_l)"}}');
    expect(g.replay.params.half_time).toBe(300);
    expect(g.replay.playerTypes[3].player_speed_max).toBe(1.1);
    expect(g.frames.map((f) => [f.cycle, f.stoppage])).toEqual([[1, 0], [2, 0], [2, 1]]);
    expect(g.frames[1].ball.x).toBe(9);
    expect(g.replay.teams).toEqual({ l: 'A', r: 'B' });
    expect(g.replay.messages[0]).toEqual({ cycle: 2, board: 1, text: '(referee foul_l)' });
  });
});

describe('LiveModel', () => {
  const grow = (g, m, from, to) => { for (let t = from; t <= to; ++t) { g.ingest(show(t)); m.grew(); } };
  it('follows the newest frame, steps back, and returns', () => {
    const g = new LiveGame();
    g.ingest(show(0, { mode: 'before_kick_off' }));
    const m = new LiveModel(g);
    grow(g, m, 1, 30);
    expect(m.following).toBe(true);
    expect(m.frame.cycle).toBe(30);
    m.step(-5);
    expect(m.following).toBe(false);
    expect(m.frame.cycle).toBe(25);
    grow(g, m, 31, 40); // the game goes on; the view stays where the user is
    expect(m.frame.cycle).toBe(25);
    m.goLive();
    expect(m.following).toBe(true);
    expect(m.frame.cycle).toBe(40);
  });
  it('plays from the past and is live again when it catches up', () => {
    const g = new LiveGame();
    g.ingest(show(0));
    const m = new LiveModel(g);
    grow(g, m, 1, 20);
    m.seek(10);
    expect(m.following).toBe(false);
    m.play();
    m.tick(500); // five frames at 1×
    expect(m.frame.cycle).toBe(15);
    m.tick(2000);
    expect(m.following).toBe(true);
    expect(m.frame.cycle).toBe(20);
    expect(m.playing).toBe(false);
  });
  it('indexes goals as they come', () => {
    const g = new LiveGame();
    g.ingest(show(0));
    const m = new LiveModel(g);
    grow(g, m, 1, 5);
    g.ingest(show(6, { mode: 'goal_l', scoreL: 1 }));
    m.grew();
    expect(m.jumps.goals.map((x) => x.index)).toEqual([6]);
  });
});

describe('referee', () => {
  it('builds the monitor commands in 1/16 m', () => {
    expect(referee.kickOff()).toBe('(dispstart)');
    expect(referee.dropBall(10, -5.5)).toBe('(dispfoul 160 -88 0)');
    expect(referee.freeKick('l', 1, 2)).toBe('(dispfoul 16 32 1)');
    expect(referee.freeKick('r', 1, 2)).toBe('(dispfoul 16 32 -1)');
    expect(referee.card('r', 7, 'red')).toBe('(dispcard -1 7 red)');
    expect(referee.card('l', 3, 'yellow')).toBe('(dispcard 1 3 yellow)');
    expect(referee.changeMode('play_on')).toBe('(change_mode play_on)');
  });
  it('allows what the server takes now', () => {
    const p = { half_time: 300, simulator_step: 100 };
    const before = refereePermissions({ mode: 'before_kick_off', cycle: 0 }, p);
    expect(before.kickOff.ok).toBe(true);
    expect(before.changeMode.ok).toBe(false);
    expect(before.changeMode.why).toMatch(/coach/);
    const play = refereePermissions({ mode: 'play_on', cycle: 120 }, p);
    expect(play.kickOff.ok).toBe(false);
    expect(play.dropBall.ok).toBe(true);
    expect(refereePermissions({ mode: 'play_on', cycle: 3000 }, p).kickOff.ok).toBe(true); // half time
    expect(refereePermissions({ mode: 'penalty_setup_l', cycle: 6100 }, p).freeKick.ok).toBe(false);
    expect(refereePermissions({ mode: 'play_on', cycle: 1 }, { ...p, coach: true }).changeMode.ok).toBe(true);
    expect(refereePermissions(null, p).dropBall.ok).toBe(false);
  });
  it('lists the player types in use', () => {
    const f = showToFrame(JSON.parse(show(1, { types: [0, 3] })).show);
    const rows = playerTypeRows(f, [{ id: 0, player_speed_max: 1.05 }, undefined, undefined, { id: 3, player_speed_max: 1.2 }]);
    expect(rows).toHaveLength(22);
    expect(rows[0]).toMatchObject({ side: 'l', unum: 1, type: 0 });
    expect(rows[1].values[0]).toBe(1.2);
    expect(rows[2].values[0]).toBe(1.05);
  });
});

// A WebSocket double: records what is sent, the test delivers messages and closes.
class FakeSocket {
  static all = [];
  constructor(url, protocols) { this.url = url; this.protocols = protocols || []; this.protocol = ''; this.sent = []; this.readyState = 0; FakeSocket.all.push(this); }
  send(t) { this.sent.push(t); }
  close() { this.readyState = 3; }
  accept(protocol = '') { this.protocol = protocol; this.readyState = 1; this.onopen(); }
  deliver(t) { this.onmessage({ data: t }); }
  drop() { this.readyState = 3; this.onclose(); }
}

function timers() {
  const pending = [];
  return {
    setTimeout: (fn, ms) => { pending.push({ fn, ms }); return pending.length; },
    clearTimeout: () => {},
    run: () => { const p = pending.splice(0); for (const t of p) t.fn(); return p.map((t) => t.ms); },
  };
}

describe('LiveConnection', () => {
  beforeEach(() => { FakeSocket.all = []; });
  it('sends dispinit, relays messages and reconnects with a growing delay', () => {
    const t = timers();
    const got = [];
    const states = [];
    const c = new LiveConnection(liveEndpoint('127.0.0.1:7301'), { WebSocket: FakeSocket, ...t },
      { message: (m) => got.push(m), status: (s) => states.push(s) });
    c.open();
    const s1 = FakeSocket.all[0];
    expect(s1.url).toBe('ws://127.0.0.1:7301/monitor');
    s1.accept();
    expect(s1.sent).toEqual([DISPINIT]);
    s1.deliver('{"show":{}}');
    expect(got).toEqual(['{"show":{}}']);
    expect(c.send('(dispstart)')).toBe(true);
    s1.drop();
    expect(states).toEqual(['connecting', 'open', 'lost']);
    expect(c.send('(dispstart)')).toBe(false);
    expect(t.run()).toEqual([500]);
    expect(FakeSocket.all).toHaveLength(2);
    expect(FakeSocket.all[1].protocols).toEqual([BATCH_SUBPROTOCOL]);
    FakeSocket.all[1].drop(); // a handshake that failed with our framing: again at once without it
    expect(t.run()).toEqual([0]);
    expect(FakeSocket.all[2].protocols).toEqual([]);
    FakeSocket.all[2].drop();
    expect(t.run()).toEqual([1000]);
    FakeSocket.all[3].accept();
    FakeSocket.all[3].drop();
    expect(t.run()).toEqual([500]); // a connection that opened resets the delay
    c.close();
    expect(t.run()).toEqual([]);
  });
  it('splits the batched framing into monitor messages', () => {
    const got = [];
    const c = new LiveConnection(liveEndpoint('127.0.0.1:7301'), { WebSocket: FakeSocket, ...timers() },
      { message: (m) => got.push(m), status: () => {} });
    c.open();
    const s = FakeSocket.all[0];
    expect(s.protocols).toEqual([BATCH_SUBPROTOCOL]);
    s.accept(BATCH_SUBPROTOCOL);
    s.deliver('{"show":{"time":1}}\n{"msg":{"time":1,"board":1,"message":"a\\nb"}}');
    expect(got).toEqual(['{"show":{"time":1}}', '{"msg":{"time":1,"board":1,"message":"a\\nb"}}']);
    c.close();
  });
  it('knows the endpoints', () => {
    expect(liveEndpoint('ws://h:1/monitor')).toEqual({ kind: 'ws', url: 'ws://h:1/monitor' });
    expect(liveEndpoint('', { protocol: 'http:', host: '127.0.0.1:8080' })).toEqual({
      kind: 'sse', url: 'http://127.0.0.1:8080/api/live/events', post: 'http://127.0.0.1:8080/api/live/command' });
  });
});

const html = readFileSync(join(dirname(fileURLToPath(import.meta.url)), '..', 'index.html'), 'utf8');
const body = html.slice(html.indexOf('<body>') + 6, html.indexOf('</body>')).replace(/<script[^>]*><\/script>/, '');

function recordingContext() {
  return new Proxy({}, {
    get(target, prop) {
      if (prop in target) return target[prop];
      if (prop === 'measureText') return (t) => ({ width: 6 * String(t).length });
      return () => {};
    },
    set(target, prop, value) { target[prop] = value; return true; },
  });
}

describe('the page in live mode', () => {
  let app;
  let ui;
  let t;
  beforeEach(() => {
    FakeSocket.all = [];
    document.body.innerHTML = body;
    HTMLCanvasElement.prototype.getContext = function () { return this.__ctx || (this.__ctx = recordingContext()); };
    app = new App({ document, window, fetch: async () => new Response('{}'), now: () => 0, raf: () => {} });
    t = timers();
    ui = mountLive(app, { WebSocket: FakeSocket, ...t, location: { search: '?live=127.0.0.1:7302', protocol: 'http:', host: 'x' } });
  });
  it('connects from ?live=, shows the game and follows it', () => {
    const s = FakeSocket.all[0];
    expect(s.url).toBe('ws://127.0.0.1:7302/monitor');
    s.accept();
    s.deliver('{"server_param":{"half_time":300,"simulator_step":100}}');
    s.deliver('{"player_type":{"id":0,"player_speed_max":1.05}}');
    s.deliver(show(0, { mode: 'before_kick_off' }));
    expect(app.model).toBe(ui.model);
    expect(document.getElementById('referee').hidden).toBe(false);
    for (let c = 1; c <= 12; ++c) s.deliver(show(c, { ball: { x: c, y: 0 } }));
    app.frame(16);
    const canvas = document.getElementById('field');
    expect(canvas.dataset.cycle).toBe('12');
    expect(Number(canvas.dataset.ballX)).toBeCloseTo(app.camera.toScreen(12, 0).x, 1);
    expect(document.getElementById('team-l').textContent).toBe('A');
    expect(document.getElementById('player-types').dataset.rows).toBe('22');
    // Step back: the view stays; the live button brings it back.
    document.dispatchEvent(new KeyboardEvent('keydown', { key: 'ArrowLeft', bubbles: true }));
    s.deliver(show(13));
    expect(app.model.frame.cycle).toBe(11);
    expect(document.getElementById('live-return').hidden).toBe(false);
    document.getElementById('live-return').click();
    expect(app.model.frame.cycle).toBe(13);
  });
  it('sends referee commands only where allowed and shows a refusal', () => {
    const s = FakeSocket.all[0];
    s.accept();
    s.deliver('{"server_param":{"half_time":300,"simulator_step":100,"coach":false}}');
    s.deliver(show(5));
    document.getElementById('ref-kickoff').click();
    expect(document.getElementById('referee-result').textContent).toMatch(/not allowed/);
    expect(s.sent).toEqual([DISPINIT]);
    // Drop ball: the next click on the field gives the point.
    document.getElementById('ref-drop').click();
    const at = app.camera.toScreen(10, -5);
    const canvas = document.getElementById('field');
    canvas.dispatchEvent(new MouseEvent('click', { clientX: at.x, clientY: at.y, bubbles: true }));
    expect(s.sent[1]).toMatch(/^\(dispfoul 16\d -8\d 0\)$/);
    // A card for the selected player; the server's refusal is shown.
    app.renderer.selected = { side: 'r', unum: 4 };
    document.getElementById('ref-yellow').click();
    expect(s.sent[2]).toBe('(dispcard -1 4 yellow)');
    s.deliver('{"msg":{"time":5,"board":1,"message":"(error illegal_command_form)"}}');
    expect(document.getElementById('referee-result').textContent).toMatch(/refused: \(error illegal_command_form\)/);
    document.getElementById('ref-change-mode').click();
    expect(document.getElementById('referee-result').textContent).toMatch(/coach mode/);
    expect(s.sent).toHaveLength(3);
  });
  it('hides the referee panel for a replay but lists its player types', () => {
    expect(ui).toBeInstanceOf(LiveUi);
    const g = new LiveGame();
    g.ingest(show(1, { types: [2] }));
    app.show({ ...g.replay, playerTypes: [{ id: 0 }, { id: 1 }, { id: 2, player_speed_max: 1.15 }] }, 'x.rcg');
    expect(document.getElementById('referee').hidden).toBe(true);
    expect(document.getElementById('player-types-table').textContent).toContain('1.15');
  });
});

describe('latency stamps', () => {
  it('records draw time minus the server stamp once per frame', () => {
    FakeSocket.all = [];
    document.body.innerHTML = body;
    HTMLCanvasElement.prototype.getContext = function () { return this.__ctx || (this.__ctx = recordingContext()); };
    const app = new App({ document, window, fetch: async () => new Response('{}'), now: () => 0, raf: () => {} });
    let wall = 1000;
    const ui = new LiveUi(app, { WebSocket: FakeSocket, ...timers(), wallNow: () => wall });
    ui.connect('127.0.0.1:7303');
    FakeSocket.all[0].accept();
    const stamped = (t, at) => show(t).replace(/\}\}$/, `,"sent_at":${at}}}`);
    FakeSocket.all[0].deliver(stamped(1, 990));
    app.frame(0);
    wall = 1030;
    FakeSocket.all[0].deliver(stamped(2, 1012));
    app.frame(16);
    app.frame(32); // the same frame again: not counted twice
    expect(ui.latencies).toEqual([10, 18]);
  });
});

// ------------------------------------------------------------------ live decision overlay
const decisionLine = (t, side, unum, extra = {}) => JSON.stringify({
  t, side, unum, team: 'A', role: 'holder', nodes: 12,
  chosen: { kind: 'pass', x: 10, y: -2, rating: 1.5, receiver: 9, state: { tactic: 'open_space', x: 11, y: -3, value: 0.5 } },
  top: [{ kind: 'dribble', x: 5, y: 0, rating: 2, state: { tactic: 'goal', x: 52.5, y: 0, value: 0 } }],
  states: [{ tactic: 'goal', x: 52.5, y: 0, value: 0 }], ...extra,
});

describe('live decisions', () => {
  it('reads a stream line as the replay decoder does', () => {
    const d = decisionFromLine(decisionLine(7, 'r', 4));
    expect(d).toMatchObject({ t: 7, object: 15, side: 'r', unum: 4, role: 'holder', nodes: 12 });
    expect(d.chosen).toEqual({ kind: 'pass', x: 10, y: -2, rating: 1.5, receiver: 9, depth: 1,
      state: { tactic: 'open_space', x: 11, y: -3, value: 0.5 } });
    expect(d.top[0]).toMatchObject({ kind: 'dribble', receiver: 0, depth: 1 });
    expect(decisionFromLine('{"t":1}')).toBeNull();
    expect(decisionFromLine('not json')).toBeNull();
    expect(decisionFromLine(decisionLine(1, 'x', 4))).toBeNull();
    expect(decisionFromLine(JSON.stringify({ t: 1, side: 'l', unum: 2, role: 'chase', chosen: { kind: 'go' } }))).toBeNull();
  });
  it('attaches to the show of its cycle, early or late, stoppages in order', () => {
    const g = new LiveGame();
    g.ingest(show(1));
    expect(g.ingestDecision(decisionLine(2, 'l', 7))).toBe(true); // before its show: waits
    expect(g.pendingDecisions).toHaveLength(1);
    g.ingest(show(2));
    expect(g.frames[1].decisions.map((d) => d.object)).toEqual([7]);
    g.ingest(show(2, { ball: { x: 3, y: 0 } })); // the same show again keeps its decisions
    expect(g.frames[1].decisions).toHaveLength(1);
    g.ingest(show(2, { stime: 1 }));
    g.ingestDecision(decisionLine(2, 'l', 7)); // the second record of cycle 2: the stoppage show
    expect(g.frames[2].decisions.map((d) => d.object)).toEqual([7]);
    g.ingest(show(3));
    g.ingestDecision(decisionLine(1, 'r', 1)); // late: still placed
    expect(g.frames[0].decisions[0].object).toBe(12);
    g.ingestDecision(decisionLine(2, 'l', 7)); // a third record of cycle 2: no such show
    g.ingestDecision('garbage');
    expect(g.decisionCounts).toEqual({ attached: 3, dropped: 1, bad: 1 });
  });
  it('follows live with each player\'s latest decision, and draws it', () => {
    FakeSocket.all = [];
    document.body.innerHTML = body;
    HTMLCanvasElement.prototype.getContext = function () { return this.__ctx || (this.__ctx = recordingContext()); };
    const app = new App({ document, window, fetch: async () => new Response('{}'), now: () => 0, raf: () => {} });
    const sources = [];
    class FakeEventSource {
      constructor(url) { this.url = url; sources.push(this); }
      close() {}
    }
    const ui = new LiveUi(app, { WebSocket: FakeSocket, EventSource: FakeEventSource, ...timers(),
      location: { search: '', protocol: 'http:', host: 'v:1' } });
    ui.connect('127.0.0.1:7304');
    expect(sources.map((s) => s.url)).toEqual(['http://v:1/api/live/decisions']);
    const s = FakeSocket.all[0];
    s.accept();
    for (let c = 1; c <= 5; ++c) s.deliver(show(c));
    sources[0].onmessage({ data: decisionLine(3, 'l', 2) });
    sources[0].onmessage({ data: decisionLine(4, 'r', 5) });
    // The newest frame (5) has none yet: each player's latest of the last frames.
    const state = ui.model.current();
    expect(state.cycle).toBe(5);
    expect(state.decisions.map((d) => [d.object, d.frame])).toEqual([[16, 3], [2, 2]]);
    app.frame(16);
    expect(document.getElementById('field').dataset.decisions).toBe('2');
    // Stepping back shows the frame's own decisions only.
    ui.model.seek(2);
    expect(ui.model.current().decisions.map((d) => d.object)).toEqual([2]);
    for (let c = 6; c < 6 + LIVE_DECISION_LAG; ++c) s.deliver(show(c));
    ui.goLive();
    expect(ui.model.current().decisions).toBeUndefined(); // too old to stand for the newest frame
  });
});

// ------------------------------------------------------------------ team graphics
const tile = (color) => ['8 8 2 1', `a c ${color}`, '. c None', ...Array.from({ length: 8 }, (_, y) => (y === 0 ? 'aaaaaaaa' : 'a.......'))];

describe('team graphics', () => {
  it('collects tiles from both message forms and draws them in the corners', async () => {
    const { TeamGraphics, parseTeamGraphicText, parseXpm, colorRuns } = await import('../src/team_graphic.js');
    const x = parseXpm(tile('#FF0000'));
    expect(x).toMatchObject({ width: 8, height: 8 });
    expect(x.pixels[0]).toBe('#ff0000');
    expect(x.pixels[9]).toBeNull();
    expect(parseXpm(['8 8 1 1', 'a c #000'])).toBeNull(); // rows missing
    expect(parseXpm(['2 1 1 1', 'a c #000', 'ab'])).toBeNull(); // unknown colour key
    expect(parseXpm(['1 1 1 1', 'a c #FFFF00000000', 'a']).pixels).toEqual(['#ff0000']);
    const text = `(team_graphic_r (1 0 ${tile('#00ff00').map((l) => `"${l}"`).join(' ')}))`;
    expect(parseTeamGraphicText(text)).toMatchObject({ side: 'r', x: 1, y: 0 });
    const g = new LiveGame();
    g.ingest(JSON.stringify({ team_graphic: { side: 'l', x: 0, y: 0, xpm: tile('#ff0000') } }));
    g.ingest(JSON.stringify({ msg: { time: 0, board: 1, message: text } }));
    g.ingest(JSON.stringify({ team_graphic: { side: 'l', x: 40, y: 0, xpm: tile('#ff0000') } })); // outside 32 x 8
    const tg = g.replay.teamGraphics;
    expect([tg.count('l'), tg.count('r'), tg.rejected]).toEqual([1, 1, 1]);
    const img = tg.image('r');
    expect([img.width, img.height]).toEqual([16, 8]); // tile x = 1: the picture from (0, 0)
    expect(img.pixels[8]).toBe('#00ff00');
    expect(img.pixels[0]).toBeNull();
    expect(colorRuns(tg.image('l'))[0]).toEqual({ x: 0, y: 0, w: 8, color: '#ff0000' });
    expect(tg.add({ side: 'l', x: 0, y: 0, xpm: ['4 4 1 1', 'a c #000', 'aaaa', 'aaaa', 'aaaa', 'aaaa'] })).toBe(false);

    document.body.innerHTML = body;
    const contexts = [];
    HTMLCanvasElement.prototype.getContext = function () { if (!this.__ctx) { this.__ctx = recordingCalls(); contexts.push(this.__ctx); } return this.__ctx; };
    const app = new App({ document, window, fetch: async () => new Response('{}'), now: () => 0, raf: () => {} });
    g.ingest(show(1));
    app.show(g.replay, 'live', new LiveModel(g));
    app.frame(0);
    expect(document.getElementById('field').dataset.teamGraphics).toBe('1,1');
    const main = document.getElementById('field').__ctx;
    expect(main.calls.filter((c) => c[0] === 'drawImage')).toHaveLength(2);
    const painted = contexts.filter((c) => c !== main).flatMap((c) => c.calls.filter((k) => k[0] === 'fillRect'));
    expect(painted.length).toBe(2 * 8); // one run per row of each tile (row 0 whole, then one pixel)
    // A replay carries them as board messages.
    const replay = { ...g.replay, teamGraphics: undefined, messages: [{ frame: 0, board: 1, text }] };
    app.show(replay, 'x.rcg');
    app.frame(16);
    expect(document.getElementById('field').dataset.teamGraphics).toBe('0,1');
  });
});

function recordingCalls() {
  const calls = [];
  return new Proxy({}, {
    get(target, prop) {
      if (prop in target) return target[prop];
      if (prop === 'calls') return calls;
      if (prop === 'measureText') return (t) => ({ width: 6 * String(t).length });
      return (...args) => { calls.push([prop, ...args]); };
    },
    set(target, prop, value) { target[prop] = value; return true; },
  });
}
