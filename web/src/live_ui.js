// The live mode's controls on the page: connect (or ?live=…), the live / step-back state, the
// referee panel and the player-type list (replays too). The state is in live.js; this file
// only wires it to the DOM and to the App (app.js) through app.show() and its showListeners.
import {
  LiveConnection, LiveGame, LiveModel, TYPE_COLUMNS, decisionEndpoint, liveEndpoint, playerTypeRows, referee, refereePermissions,
} from './live.js';

const MODES = ['play_on', 'kick_off_l', 'kick_off_r', 'free_kick_l', 'free_kick_r', 'corner_kick_l', 'corner_kick_r',
  'goal_kick_l', 'goal_kick_r', 'drop_ball', 'before_kick_off', 'time_over'];

export class LiveUi {
  /// env: { WebSocket, EventSource, fetch, setTimeout, clearTimeout, location }.
  constructor(app, env) {
    this.app = app;
    this.env = env;
    this.doc = app.doc;
    this.game = null;
    this.model = null;
    this.conn = null;
    this.pending = null; // { label, since } of the last referee command sent
    this.picking = null; // a command waiting for a click on the field
    this.mount();
    app.showListeners.add((model) => this.onShow(model));
    // Show-to-screen latency of stamped shows (gliders server --ws-stamp; bench/live_bench.mjs):
    // the wall time when a frame is first drawn minus the server's "sent_at".
    this.latencies = [];
    if (env.wallNow) {
      const r = app.renderer;
      const draw = r.draw.bind(r);
      r.draw = (state, model) => {
        draw(state, model);
        if (state.sentAt && state.sentAt !== this.lastStamp) {
          this.lastStamp = state.sentAt;
          this.latencies.push(env.wallNow() - state.sentAt);
          if (this.latencies.length > 5000) this.latencies.shift();
        }
      };
    }
  }

  el(tag, attrs = {}, text = '') {
    const e = this.doc.createElement(tag);
    for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
    if (text) e.textContent = text;
    return e;
  }

  mount() {
    const d = this.doc;
    const bar = d.getElementById('topbar');
    const live = this.el('span', { class: 'live', id: 'live' });
    this.url = this.el('input', { id: 'live-url', placeholder: 'host:port or ws://…/monitor', 'aria-label': 'live server', size: '22' });
    this.connectButton = this.el('button', { id: 'live-connect', title: 'watch a running game' }, 'Live');
    this.returnButton = this.el('button', { id: 'live-return', title: 'back to the newest frame (End)', hidden: '' }, '● live');
    this.status = this.el('span', { id: 'live-status', role: 'status' });
    live.append(this.url, this.connectButton, this.returnButton, this.status);
    bar.insertBefore(live, d.getElementById('status'));
    this.connectButton.addEventListener('click', () => this.connect(this.url.value));
    this.returnButton.addEventListener('click', () => this.goLive());

    const footer = d.getElementById('controls');
    const ref = this.el('div', { id: 'referee', class: 'referee', hidden: '' });
    const b = (id, text, title, fn) => {
      const x = this.el('button', { id, title }, text);
      x.addEventListener('click', fn);
      ref.append(x);
      return x;
    };
    this.buttons = {
      kickOff: b('ref-kickoff', 'Kick off', 'start the game or the next half', () => this.command('kickOff')),
      dropBall: b('ref-drop', 'Drop ball…', 'drop the ball at a point: click on the field', () => this.pick('dropBall')),
      freeKickL: b('ref-fk-l', 'Free kick L…', 'free kick for the left team at a point', () => this.pick('freeKick', 'l')),
      freeKickR: b('ref-fk-r', 'Free kick R…', 'free kick for the right team at a point', () => this.pick('freeKick', 'r')),
      yellow: b('ref-yellow', 'Yellow', 'yellow card for the selected player', () => this.card('yellow')),
      red: b('ref-red', 'Red', 'red card for the selected player', () => this.card('red')),
    };
    this.modeSelect = this.el('select', { id: 'ref-mode', 'aria-label': 'play mode' });
    for (const m of MODES) this.modeSelect.append(this.el('option', { value: m }, m.replace(/_/g, ' ')));
    ref.append(this.modeSelect);
    this.buttons.changeMode = b('ref-change-mode', 'Set mode', 'change the play mode (coach mode only)', () => this.command('changeMode', this.modeSelect.value));
    this.result = this.el('span', { id: 'referee-result', role: 'status' });
    ref.append(this.result);
    footer.append(ref);
    this.refPanel = ref;

    this.types = this.el('details', { id: 'player-types', class: 'player-types' });
    this.types.append(this.el('summary', {}, 'player types'));
    this.typesTable = this.el('table', { id: 'player-types-table' });
    this.types.append(this.typesTable);
    footer.append(this.types);

    // A click on the field while a drop ball / free kick waits for its point.
    this.app.el.canvas.addEventListener('click', (ev) => {
      if (!this.picking) return;
      const r = this.app.el.canvas.getBoundingClientRect();
      const p = this.app.camera.toWorld(ev.clientX - r.left, ev.clientY - r.top);
      const { name, side } = this.picking;
      this.picking = null;
      if (name === 'dropBall') this.command('dropBall', p.x, p.y);
      else this.command('freeKick', side, p.x, p.y);
    });
    // End (the last frame, controls.js) is the newest frame: LiveModel.seek follows again.
  }

  /// Connects to `spec` (host:port, ws://…, or '' / 'relay' for the view server's relay).
  connect(spec) {
    if (this.conn) this.conn.close();
    if (this.decisionConn) this.decisionConn.close();
    this.game = new LiveGame();
    this.model = null;
    const endpoint = liveEndpoint(spec, this.env.location);
    this.endpoint = endpoint;
    this.url.value = spec || '';
    this.conn = new LiveConnection(endpoint, this.env, {
      message: (text) => this.onMessage(text),
      status: (state, detail) => this.setStatus(state, detail),
    });
    this.conn.open();
    // Our players' decision streams, when the view server tails them (--live-debug DIR); a
    // view without them answers 404 and the connection retries now and then.
    this.decisionConn = null;
    if (this.env.EventSource) {
      this.decisionConn = new LiveConnection(decisionEndpoint(this.env.location), this.env, {
        message: (text) => this.onDecision(text),
        status: () => {},
      });
      this.decisionConn.open();
    }
    return this.conn;
  }

  onDecision(text) {
    if (!this.game) return false;
    const ok = this.game.ingestDecision(text);
    if (ok) this.app.dirty = true;
    return ok;
  }

  setStatus(state, detail) {
    this.state = state;
    this.doc.body.dataset.live = state;
    this.status.textContent = state === 'open' ? 'live' : state === 'lost' ? `lost: ${detail}` : `${state}…`;
    this.status.classList.toggle('error', state === 'lost');
  }

  onMessage(text) {
    const g = this.game;
    const before = g.frames.length;
    const last = before ? g.frames[before - 1] : null;
    const kind = g.ingest(text);
    if (kind === 'show') {
      const f = g.frames[g.frames.length - 1];
      // A reconnect to a server that started another game: start over.
      if (last && g.frames.length > before && f.cycle < last.cycle && f.cycle === 0 && last.cycle > 0) {
        const fresh = new LiveGame();
        fresh.replay.params = g.replay.params;
        fresh.replay.playerTypes = g.replay.playerTypes;
        fresh.replay.teamGraphics = g.replay.teamGraphics; // sent before the kick-off only
        fresh.ingest(text);
        this.game = fresh;
        this.model = null;
        return this.onFirstShow();
      }
      if (!this.model) return this.onFirstShow();
      this.model.grew();
      if (g.frames.length % 20 === 0) this.renderTypes(this.model); // players connect, types change
      const seek = this.app.el.seek;
      seek.max = String(this.model.last);
      this.app.dirty = true;
      this.app.syncControls();
      this.returnButton.hidden = this.model.following;
    } else if (kind === 'msg' && this.pending) {
      const m = g.replay.messages[g.replay.messages.length - 1];
      if (/^\((error|warning) /.test(m.text)) this.result.textContent = `refused: ${m.text} (${this.pending.label})`;
      else if (/^\(ok /.test(m.text)) this.result.textContent = `${m.text}`;
    } else if (kind === 'error') {
      this.result.textContent = `server: ${g.errors[g.errors.length - 1]}`;
    }
    return kind;
  }

  onFirstShow() {
    this.model = new LiveModel(this.game);
    this.app.show(this.game.replay, `live ${this.endpoint.url}`, this.model);
    this.refPanel.hidden = false;
    this.returnButton.hidden = true;
  }

  onShow(model) {
    if (model !== this.model) {
      this.refPanel.hidden = true;
      this.returnButton.hidden = true;
    }
    this.renderTypes(model);
  }

  goLive() {
    if (!this.model) return;
    this.model.goLive();
    this.returnButton.hidden = true;
    this.app.dirty = true;
    this.app.syncControls();
  }

  /// Sends a referee command when the server takes it now; shows why not otherwise.
  command(name, ...args) {
    if (!this.model || !this.conn) return false;
    const perm = refereePermissions(this.model.frames[this.model.last], this.game.replay.params)[name];
    if (!perm.ok) {
      this.result.textContent = `not allowed: ${perm.why}`;
      return false;
    }
    const text = referee[name](...args);
    if (!this.conn.send(text)) {
      this.result.textContent = 'not connected';
      return false;
    }
    this.pending = { label: text, since: this.game.replay.messages.length };
    this.result.textContent = `sent ${text}`;
    return true;
  }

  pick(name, side) {
    const key = name === 'freeKick' ? 'freeKick' : name;
    const perm = this.model ? refereePermissions(this.model.frames[this.model.last], this.game.replay.params)[key] : { ok: false, why: 'not live' };
    if (!perm.ok) { this.result.textContent = `not allowed: ${perm.why}`; return; }
    this.picking = { name, side };
    this.result.textContent = 'click on the field to choose the point';
  }

  card(colour) {
    const sel = this.app.renderer.selected;
    if (!sel) { this.result.textContent = 'select a player first (click it)'; return false; }
    return this.command('card', sel.side, sel.unum, colour);
  }

  renderTypes(model) {
    const types = (model && model.replay.playerTypes) || [];
    const rows = playerTypeRows(model && model.frame, types);
    const fmt = (v) => (v === null ? '–' : Number.isInteger(v) ? String(v) : Number(v).toFixed(3).replace(/0+$/, '').replace(/\.$/, ''));
    const head = `<tr><th>player</th><th>type</th>${TYPE_COLUMNS.map(([, h]) => `<th>${h}</th>`).join('')}</tr>`;
    const body = rows.map((r) => `<tr class="${r.side}"><td>${r.side}${r.unum}</td><td>${r.type}</td>${r.values.map((v) => `<td>${fmt(v)}</td>`).join('')}</tr>`).join('');
    this.typesTable.innerHTML = head + body;
    this.types.dataset.rows = String(rows.length);
  }
}

/// The page's live mode (main.js): the controls, and ?live=SPEC connects at once.
export function mountLive(app, env) {
  const ui = new LiveUi(app, env);
  const wanted = env.location ? new URLSearchParams(env.location.search).get('live') : null;
  if (wanted !== null) ui.connect(wanted);
  return ui;
}
