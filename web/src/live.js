// Live matches: the JSON monitor protocol of rcssserver 20 (what `gliders server
// server::ws_port=P` speaks over WebSocket, and what `gliders view --live HOST:PORT` relays
// from any rcssserver 19 over server-sent events), turned into the player's model. State only:
// no DOM here (live_ui.js draws the controls), so everything runs headless in vitest.
//
// Messages (one JSON object each, its key naming the kind): server_param, player_param,
// player_type, show, msg, team_graphic. Errors are S-expressions: "(error no_more_monitor)".
import { ReplayModel, buildJumpIndex } from './model.js';
import { TeamGraphics } from './team_graphic.js';

/// The monitor's first message: the JSON protocol.
export const DISPINIT = '(dispinit version -1)';

/// Our own framing of `gliders server` (ws_gateway.h): the monitor messages of ~20 ms in one
/// WebSocket message, joined by '\n'. A server that does not know it (rcssserver 20) fails the
/// handshake; the connection then retries without it.
export const BATCH_SUBPROTOCOL = 'gliders.batch.v1';

/// A line of a player's decision stream (docs/debug-format.md, relayed by `gliders view
/// --live-debug DIR`) → a record as decoder.js's readDecisions makes them (plus `t`), or null.
export function decisionFromLine(text) {
  let j;
  try { j = JSON.parse(text); } catch { return null; }
  if (!j || typeof j !== 'object' || !Number.isInteger(j.t) || (j.side !== 'l' && j.side !== 'r')) return null;
  if (!Number.isInteger(j.unum) || j.unum < 1 || j.unum > 11 || typeof j.role !== 'string') return null;
  const num = (v, d = 0) => (v === null ? NaN : typeof v === 'number' ? v : d);
  const state = (s) => ({ tactic: String((s && s.tactic) || ''), x: num(s && s.x), y: num(s && s.y), value: num(s && s.value) });
  const candidate = (c) => ({
    kind: String(c.kind || ''), x: num(c.x), y: num(c.y), rating: num(c.rating),
    receiver: c.receiver | 0, depth: c.depth === undefined ? 1 : c.depth | 0, state: state(c.state),
  });
  const c = j.chosen;
  if (!c || typeof c !== 'object' || typeof c.x !== 'number' || typeof c.y !== 'number') return null;
  return {
    t: j.t, object: j.side === 'l' ? j.unum : 11 + j.unum, side: j.side, unum: j.unum, role: j.role, nodes: j.nodes | 0,
    chosen: candidate(c),
    top: Array.isArray(j.top) ? j.top.filter((x) => x && typeof x === 'object').map(candidate) : [],
    states: Array.isArray(j.states) ? j.states.filter((x) => x && typeof x === 'object').map(state) : [],
  };
}

/// One message of the monitor protocol → { kind, body } (kind 'error' for S-expression text,
/// 'bad' for what does not parse).
export function parseMonitorMessage(text) {
  if (typeof text !== 'string' || !text.length) return { kind: 'bad', body: text };
  if (text[0] !== '{') return { kind: text.startsWith('(error') ? 'error' : 'text', body: text };
  let j;
  try { j = JSON.parse(text); } catch { return { kind: 'bad', body: text }; }
  const keys = j && typeof j === 'object' ? Object.keys(j) : [];
  if (keys.length !== 1) return { kind: 'bad', body: text };
  return { kind: keys[0], body: j[keys[0]] };
}

/// A JSON show → a frame as decoder.js builds them (model.js documents the shape).
export function showToFrame(show) {
  const team = show.team || {};
  const players = (show.players || []).map((p) => ({
    side: p.side, unum: p.unum, type: p.type | 0, state: p.state | 0,
    x: +p.x || 0, y: +p.y || 0, vx: +p.vx || 0, vy: +p.vy || 0, body: +p.body || 0, neck: +p.neck || 0,
    viewWidth: p.vw ?? 90, viewQuality: p.vq || 'h',
    stamina: p.stamina ?? 0, effort: p.effort ?? 0, recovery: p.recovery ?? 0, capacity: p.capacity ?? -1,
    focus: p.fside ? { side: p.fside, unum: p.fnum } : null,
    point: p.px !== undefined ? { x: p.px, y: p.py } : null,
  }));
  return {
    cycle: show.time | 0,
    stoppage: show.stime | 0,
    mode: show.mode || '',
    score: [(team.l && team.l.score) | 0, (team.r && team.r.score) | 0],
    ball: { x: +show.ball?.x || 0, y: +show.ball?.y || 0, vx: +show.ball?.vx || 0, vy: +show.ball?.vy || 0 },
    players,
    // The server's time of the show when it carries one (benchmarks stamp frames this way).
    sentAt: show.sent_at,
  };
}

/// Everything received from one server: parameters, player types, the frames so far (the log
/// is kept while the page is open) and the board messages.
export class LiveGame {
  constructor() {
    this.replay = { teams: { l: '', r: '' }, params: {}, playerTypes: [], frames: [], messages: [], live: true,
      teamGraphics: new TeamGraphics() };
    this.errors = [];
    this.pendingDecisions = []; // decisions whose show has not come yet
    this.decisionCounts = { attached: 0, dropped: 0, bad: 0 };
  }

  get frames() { return this.replay.frames; }

  /// Takes one message; returns its kind ('show' when a frame was appended).
  ingest(text) {
    const m = parseMonitorMessage(text);
    const r = this.replay;
    switch (m.kind) {
      case 'server_param': r.params = { ...m.body }; break;
      case 'player_param': r.playerParams = { ...m.body }; break;
      case 'player_type': if (Number.isInteger(m.body.id)) r.playerTypes[m.body.id] = m.body; break;
      case 'show': {
        const f = showToFrame(m.body);
        const t = m.body.team || {};
        if (t.l && t.l.name) r.teams.l = t.l.name;
        if (t.r && t.r.name) r.teams.r = t.r.name;
        const last = r.frames[r.frames.length - 1];
        // The server sends a show again when (time, stime) did not change: keep one.
        if (last && last.cycle === f.cycle && last.stoppage === f.stoppage) {
          if (last.decisions) f.decisions = last.decisions;
          r.frames[r.frames.length - 1] = f;
        } else {
          r.frames.push(f);
        }
        if (this.pendingDecisions.length) this.attachPending();
        break;
      }
      case 'msg': {
        const text = String(m.body.message ?? '');
        if (text.startsWith('(team_graphic_')) r.teamGraphics.addText(text); // rcssserver relays tiles as board messages
        r.messages.push({ cycle: m.body.time | 0, board: m.body.board | 0, text });
        break;
      }
      case 'team_graphic': r.teamGraphics.add(m.body); break; // gliders view --live's form
      case 'error': this.errors.push(m.body); break;
      default: break;
    }
    return m.kind;
  }

  /// One line of a player's decision stream; it goes to its show (docs/debug-format.md: the
  /// k-th record of a player and cycle to the k-th show of that cycle), or waits for it.
  ingestDecision(text) {
    const d = decisionFromLine(text);
    if (!d) { this.decisionCounts.bad += 1; return false; }
    if (!this.attach(d)) {
      this.pendingDecisions.push(d);
      if (this.pendingDecisions.length > 2000) { this.pendingDecisions.shift(); this.decisionCounts.dropped += 1; }
    }
    return true;
  }

  /// true when placed (or dropped as too old), false when its show may still come.
  attach(d) {
    const frames = this.replay.frames;
    let i = frames.length - 1;
    while (i >= 0 && frames[i].cycle > d.t) --i;
    const same = [];
    for (; i >= 0 && frames[i].cycle === d.t; --i) same.unshift(frames[i]);
    const k = same.filter((f) => f.decisions && f.decisions.some((x) => x.object === d.object)).length;
    if (k < same.length) {
      const f = same[k];
      d.frame = frames.indexOf(f);
      (f.decisions || (f.decisions = [])).push(d);
      this.decisionCounts.attached += 1;
      return true;
    }
    const newest = frames.length ? frames[frames.length - 1].cycle : -1;
    if ((same.length && newest > d.t) || newest > d.t + 50 || (frames.length && d.t < frames[0].cycle)) {
      this.decisionCounts.dropped += 1; // its show is past (or before this page joined)
      return true;
    }
    return false;
  }

  attachPending() {
    this.pendingDecisions = this.pendingDecisions.filter((d) => !this.attach(d));
  }
}

export const LIVE_DECISION_LAG = 20;

/// The model of a live game: a ReplayModel over the growing frame list that follows the newest
/// frame until the user steps back, and returns to it with goLive() (or by playing up to it).
export class LiveModel extends ReplayModel {
  constructor(game) {
    super(game.replay);
    this.game = game;
    this.following = true;
    this.t = this.last;
  }

  /// Called after frames were appended.
  grew() {
    // Mode changes and goals only matter for jumps: rebuild when the newest frame brought one.
    const n = this.frames.length;
    const f = this.frames[n - 1];
    const p = this.frames[n - 2];
    if (!p || f.mode !== p.mode || f.score[0] !== p.score[0] || f.score[1] !== p.score[1]) this.jumps = buildJumpIndex(this.frames);
    if (this.following) {
      this.t = this.last;
      this.emit('tick');
    }
  }

  /// While following, a player's newest decision may not have come yet (players write their
  /// streams through a file buffer): the state then carries each player's latest decision of
  /// the last LIVE_DECISION_LAG frames.
  current() {
    const s = super.current();
    if (!this.following || s.decisions) return s;
    const seen = new Set();
    const decisions = [];
    for (let i = this.last; i >= 0 && i > this.last - LIVE_DECISION_LAG; --i) {
      for (const d of this.frames[i].decisions || []) {
        if (seen.has(d.object)) continue;
        seen.add(d.object);
        decisions.push(d);
      }
    }
    return decisions.length ? { ...s, decisions } : s;
  }

  goLive() {
    this.following = true;
    this.playing = false;
    this.t = this.last;
    this.emit('seek');
  }

  seek(t) {
    super.seek(t);
    this.following = this.index >= this.last && !this.playing;
  }

  step(n) {
    super.step(n);
    this.following = this.index >= this.last;
  }

  play() {
    if (this.following) return; // already at the newest frame
    this.playing = true;
    this.emit('play');
  }

  tick(ms) {
    if (!this.playing || !(ms > 0)) return;
    const nt = this.t + (ms / 100) * this.speed;
    if (nt >= this.last) { // caught up: live again
      this.playing = false;
      this.following = true;
      this.t = this.last;
      this.emit('pause');
      return;
    }
    this.t = nt;
    this.emit('tick');
  }
}

// ------------------------------------------------------------------------- referee

const sideNumber = (side) => (side === 'l' ? 1 : -1);
const sixteenth = (v) => Math.round(v * 16);

/// The monitor commands of rcssserver (monitor.cpp): positions in 1/16 m, sides 1 / -1.
export const referee = Object.freeze({
  kickOff: () => '(dispstart)',
  dropBall: (x, y) => `(dispfoul ${sixteenth(x)} ${sixteenth(y)} 0)`,
  freeKick: (side, x, y) => `(dispfoul ${sixteenth(x)} ${sixteenth(y)} ${sideNumber(side)})`,
  card: (side, unum, colour) => `(dispcard ${sideNumber(side)} ${unum} ${colour === 'red' ? 'red' : 'yellow'})`,
  changeMode: (mode) => `(change_mode ${mode})`,
});

/// Which referee commands the server takes now (and why not, for a disabled button):
/// kick-off only before the kick-off or at a half's end (the server's dispstart does nothing
/// else), no fouls during a penalty shoot-out, play-mode changes only in coach mode.
export function refereePermissions(frame, params = {}) {
  const mode = frame ? frame.mode : '';
  const halfCycles = params.half_time && params.simulator_step ? Math.round((params.half_time * 1000) / params.simulator_step) : 3000;
  const atHalf = frame && frame.cycle > 0 && frame.cycle % halfCycles === 0;
  const kickOff = mode === 'before_kick_off' || mode === 'first_half_over' || (atHalf && mode !== 'time_over');
  const penalties = mode.startsWith('penalty_');
  const over = mode === 'time_over';
  const coach = !!(params.coach || params.coach_w_referee);
  const no = (why) => ({ ok: false, why });
  const yes = { ok: true, why: '' };
  return {
    kickOff: kickOff ? yes : no('only before the kick-off or at the end of a half'),
    dropBall: !frame ? no('no game yet') : penalties ? no('not during penalties') : over ? no('the game is over') : yes,
    freeKick: !frame ? no('no game yet') : penalties ? no('not during penalties') : over ? no('the game is over') : yes,
    card: !frame ? no('no game yet') : over ? no('the game is over') : yes,
    changeMode: coach ? yes : no('the server is not in coach mode (server::coach)'),
  };
}

/// The last refusal among the board messages since `since` (index into messages), or null.
export function refusalSince(messages, since) {
  for (let i = messages.length - 1; i >= since; --i) if (/^\((error|warning) /.test(messages[i].text)) return messages[i].text;
  return null;
}

// ------------------------------------------------------------------------- player types

const TYPE_COLUMNS = Object.freeze([
  ['player_speed_max', 'speed'], ['stamina_inc_max', 'stam+'], ['player_decay', 'decay'],
  ['inertia_moment', 'inertia'], ['dash_power_rate', 'dash'], ['player_size', 'size'],
  ['kickable_margin', 'kick m'], ['kick_rand', 'kick r'], ['extra_stamina', 'extra'],
  ['effort_max', 'eff max'], ['effort_min', 'eff min'],
]);
export { TYPE_COLUMNS };

/// The hetero types in use at `frame`, per team: [{ side, unum, type, values: [...] }] in
/// player order (connected players only), values as TYPE_COLUMNS.
export function playerTypeRows(frame, playerTypes = []) {
  if (!frame) return [];
  const rows = [];
  for (const p of frame.players) {
    if (!p.state) continue;
    const t = playerTypes[p.type] || {};
    rows.push({ side: p.side, unum: p.unum, type: p.type, values: TYPE_COLUMNS.map(([k]) => (t[k] === undefined ? null : t[k])) });
  }
  return rows;
}

// ------------------------------------------------------------------------- connection

/// The view server's tail of our players' decision streams (gliders view --live-debug DIR).
export function decisionEndpoint(location) {
  const base = location ? `${location.protocol}//${location.host}/` : '/';
  return { kind: 'sse', url: `${base}api/live/decisions` };
}

/// ws://host:port/monitor (a server's ws_port) or the view server's relay (/api/live).
export function liveEndpoint(spec, location) {
  const s = String(spec || '').trim();
  if (/^wss?:\/\//.test(s)) return { kind: 'ws', url: s };
  if (/^[\w.-]+:\d+$/.test(s)) return { kind: 'ws', url: `ws://${s}/monitor` };
  // Anything else: the relay of the view server this page came from (gliders view --live).
  const base = location ? `${location.protocol}//${location.host}/` : '/';
  return { kind: 'sse', url: `${base}api/live/events`, post: `${base}api/live/command` };
}

/// One live connection that reconnects by itself (0.5 s, doubling to 5 s). env: { WebSocket,
/// EventSource, fetch, setTimeout, clearTimeout } — injectable for tests.
export class LiveConnection {
  constructor(endpoint, env, handlers) {
    this.endpoint = endpoint;
    this.env = env;
    this.on = handlers; // { message(text), status(state, detail) }
    this.delay = 500;
    this.closed = false;
    this.socket = null;
    this.timer = null;
    this.connects = 0;
    // Ask for our framing until a handshake with it fails (a server without it).
    this.batch = endpoint.kind === 'ws' && endpoint.batch !== false;
  }

  open() {
    if (this.closed) return;
    this.connects += 1;
    this.on.status('connecting', this.endpoint.url);
    if (this.endpoint.kind === 'ws') {
      const asked = this.batch;
      const ws = asked ? new this.env.WebSocket(this.endpoint.url, [BATCH_SUBPROTOCOL]) : new this.env.WebSocket(this.endpoint.url);
      this.socket = ws;
      let opened = false;
      ws.onopen = () => { opened = true; this.delay = 500; ws.send(DISPINIT); this.on.status('open', this.endpoint.url); };
      ws.onmessage = (ev) => {
        const text = typeof ev.data === 'string' ? ev.data : '';
        if (ws.protocol === BATCH_SUBPROTOCOL) for (const part of text.split('\n')) this.on.message(part);
        else this.on.message(text);
      };
      ws.onclose = () => {
        if (asked && !opened) { this.batch = false; this.retryNow = true; } // retry at once, plainly
        this.lost();
      };
      ws.onerror = () => {};
    } else {
      const es = new this.env.EventSource(this.endpoint.url);
      this.socket = es;
      es.onopen = () => { this.delay = 500; this.on.status('open', this.endpoint.url); };
      es.onmessage = (ev) => this.on.message(ev.data);
      es.onerror = () => { es.close(); this.lost(); };
    }
  }

  lost() {
    if (this.closed || !this.socket) return;
    this.socket = null;
    this.on.status('lost', `reconnecting in ${this.retryNow ? 0 : this.delay} ms`);
    const wait = this.retryNow ? 0 : this.delay;
    if (!this.retryNow) this.delay = Math.min(5000, this.delay * 2);
    this.retryNow = false;
    this.timer = this.env.setTimeout(() => { this.timer = null; this.open(); }, wait);
  }

  /// Sends a monitor command; false when not connected.
  send(text) {
    if (!this.socket) return false;
    if (this.endpoint.kind === 'ws') {
      if (this.socket.readyState !== 1) return false;
      this.socket.send(text);
      return true;
    }
    this.env.fetch(this.endpoint.post, { method: 'POST', body: text }).catch(() => {});
    return true;
  }

  close() {
    this.closed = true;
    if (this.timer !== null) this.env.clearTimeout(this.timer);
    if (this.socket) this.socket.close();
    this.socket = null;
  }
}
