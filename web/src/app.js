// The page: wires the DOM controls, the model and the renderer, loads the list of logs and
// the replays from the view server (`gliders view`).
import { decodeReplay } from './decoder.js';
import { Camera, ReplayModel } from './model.js';
import { Renderer } from './render.js';
import { SHORTCUTS, actionForKey, applyAction } from './controls.js';
import { StatsPanel } from './stats.js';

/// Server API paths (src/view/server.cpp).
export const API = Object.freeze({
  list: 'api/list',
  replay: (path) => `api/replay?path=${encodeURIComponent(path)}`,
  stats: (path) => `api/stats?path=${encodeURIComponent(path)}`,
});

export class App {
  /// env: { document, window, fetch, now, raf } — injectable for tests.
  constructor(env) {
    this.env = env;
    const doc = env.document;
    this.doc = doc;
    const $ = (id) => doc.getElementById(id);
    this.el = {
      select: $('replay-select'), status: $('status'), canvas: $('field'), stage: $('stage'),
      teamL: $('team-l'), teamR: $('team-r'), score: $('score'), clock: $('clock'), cycle: $('cycle'), mode: $('mode'),
      play: $('play'), stepBack: $('step-back'), stepFwd: $('step-fwd'), slower: $('slower'), faster: $('faster'),
      speed: $('speed'), seek: $('seek'), marks: $('marks'), help: $('help'), helpTable: $('help-table'),
      helpButton: $('help-button'), helpClose: $('help-close'),
      prevGoal: $('prev-goal'), nextGoal: $('next-goal'), prevKickOff: $('prev-kickoff'), nextKickOff: $('next-kickoff'),
      optOffside: $('opt-offside'), optCones: $('opt-cones'), optTrail: $('opt-trail'), optDecision: $('opt-decision'), optFollow: $('opt-follow'),
    };
    this.camera = new Camera();
    this.renderer = new Renderer(this.el.canvas, this.camera);
    this.model = null;
    this.dirty = true;
    this.lastTs = null;
    this.loadSeq = 0;
    this.firstFrameMs = null;
    // The statistics panel (stats.js), when the page has its element.
    this.statsPanel = new StatsPanel(doc, $('stats-panel'));
    this.showListeners = new Set(); // called with the new model after show() (live_ui.js)
    this.buildHelp();
    this.bind();
  }

  /// Fetches the match statistics of `path` for the panel; a log without them hides it.
  async loadStats(path, seq) {
    let stats = null;
    let note = '';
    try {
      const res = await this.env.fetch(API.stats(path));
      if (res.ok) stats = await res.json();
      else note = (await res.text()).trim();
    } catch (err) {
      note = err.message;
    }
    if (seq !== this.loadSeq) return;
    this.statsPanel.setStats(stats, note);
    if (this.model) this.statsPanel.update(this.model.frame.cycle);
  }

  get ui() {
    return { toggleHelp: () => this.toggleHelp(), closeHelp: () => this.toggleHelp(false) };
  }

  act(action) {
    if (!this.model) return false;
    const ok = applyAction(action, { model: this.model, camera: this.camera, renderer: this.renderer, ui: this.ui });
    this.dirty = true;
    this.syncControls();
    return ok;
  }

  buildHelp() {
    // Two shortcuts per row, so the table fits on the field without scrolling.
    const cells = SHORTCUTS.map((s) => `<td class="key">${s.label}</td><td>${s.help}</td>`);
    const rows = [];
    const half = Math.ceil(cells.length / 2);
    for (let i = 0; i < half; ++i) rows.push(`<tr>${cells[i]}${cells[i + half] || ''}</tr>`);
    this.el.helpTable.innerHTML = rows.join('');
  }

  toggleHelp(show) {
    const h = this.el.help;
    h.hidden = show === undefined ? !h.hidden : !show;
  }

  bind() {
    const e = this.el;
    const click = (el, action) => el && el.addEventListener('click', () => { this.act(action); e.canvas.focus(); });
    click(e.play, 'toggle');
    click(e.stepBack, 'stepBack');
    click(e.stepFwd, 'stepForward');
    click(e.slower, 'slower');
    click(e.faster, 'faster');
    click(e.prevGoal, 'prevGoal');
    click(e.nextGoal, 'nextGoal');
    click(e.prevKickOff, 'prevKickOff');
    click(e.nextKickOff, 'nextKickOff');
    e.helpButton.addEventListener('click', () => this.toggleHelp());
    e.helpClose.addEventListener('click', () => this.toggleHelp(false));
    e.seek.addEventListener('input', () => {
      if (!this.model) return;
      this.model.seek(Number(e.seek.value));
      this.dirty = true;
      this.syncControls();
    });
    const opt = (el, name) => el.addEventListener('change', () => { this.renderer.options[name] = el.checked; this.dirty = true; });
    opt(e.optOffside, 'offside');
    opt(e.optCones, 'cones');
    opt(e.optTrail, 'trail');
    opt(e.optDecision, 'decision');
    e.optFollow.addEventListener('change', () => { if (e.optFollow.checked !== this.camera.follow) this.act('follow'); });
    // The statistics panel can be put away (it covers a corner of the field).
    const optStats = this.doc.getElementById('opt-stats');
    if (optStats && this.statsPanel.root) {
      optStats.addEventListener('change', () => { this.statsPanel.root.classList.toggle('off', !optStats.checked); });
    }
    e.select.addEventListener('change', () => { if (e.select.value) this.load(e.select.value); });
    this.doc.addEventListener('keydown', (ev) => {
      const action = actionForKey(ev);
      if (!action) return;
      if (action === 'help' || action === 'closeHelp') {
        ev.preventDefault();
        if (action === 'help') this.toggleHelp(); else this.toggleHelp(false);
        if (this.model) this.act(action === 'closeHelp' ? 'closeHelp' : 'view');
        return;
      }
      if (!this.model) return;
      ev.preventDefault();
      this.act(action);
    });
    e.canvas.addEventListener('click', (ev) => {
      if (!this.model) return;
      const r = e.canvas.getBoundingClientRect();
      const p = this.renderer.pick(this.model.current(), ev.clientX - r.left, ev.clientY - r.top, this.model);
      this.renderer.selected = p ? { side: p.side, unum: p.unum } : null;
      this.dirty = true;
    });
    e.canvas.addEventListener('wheel', (ev) => {
      ev.preventDefault();
      this.act(ev.deltaY < 0 ? 'zoomIn' : 'zoomOut');
    }, { passive: false });
  }

  setStatus(text, error = false) {
    this.el.status.textContent = text;
    this.el.status.classList.toggle('error', error);
  }

  async fetchOk(url) {
    const res = await this.env.fetch(url);
    if (!res.ok) {
      let body = '';
      try { body = (await res.text()).trim(); } catch { /* no body */ }
      throw new Error(`${res.status} ${body || res.statusText || ''}`.trim());
    }
    return res;
  }

  /// Fills the drop-down from GET /api/list. Returns the entries.
  async loadList() {
    const sel = this.el.select;
    try {
      const res = await this.fetchOk(API.list);
      const data = await res.json();
      const logs = Array.isArray(data.logs) ? data.logs : [];
      sel.innerHTML = '';
      const none = this.doc.createElement('option');
      none.value = '';
      none.textContent = logs.length ? `— ${logs.length} logs in ${data.root || 'the directory'} —` : '(no replays or logs found)';
      sel.appendChild(none);
      for (const e of logs) {
        const o = this.doc.createElement('option');
        o.value = e.path;
        const kb = e.bytes ? ` (${Math.max(1, Math.round(e.bytes / 1024))} KB)` : '';
        o.textContent = `${e.path}${e.kind === 'rcg' ? '' : ' ★'}${kb}`;
        sel.appendChild(o);
      }
      if (this.model) sel.value = this.el.canvas.dataset.replay || '';
      else this.setStatus(logs.length ? 'choose a log' : 'nothing to play');
      return logs;
    } catch (err) {
      this.setStatus(`cannot list logs: ${err.message}`, true);
      return [];
    }
  }

  /// Loads and shows a replay (rcg logs are converted by the server). Returns the model.
  async load(path) {
    const seq = ++this.loadSeq;
    this.setStatus(`loading ${path}…`);
    this.el.canvas.dataset.ready = '0';
    try {
      const t0 = this.env.now();
      this.statsPanel.setStats(null);
      const statsLoad = this.loadStats(path, seq); // beside the replay, not before it
      const res = await this.fetchOk(API.replay(path));
      const bytes = await res.arrayBuffer();
      const t1 = this.env.now();
      const replay = await decodeReplay(bytes);
      const t2 = this.env.now();
      if (seq !== this.loadSeq) return null; // a newer load started meanwhile
      this.show(replay, path);
      if (this.doc.activeElement === this.el.select) this.el.canvas.focus(); // keys work at once
      // How long the last load took (ms): server (+ conversion) and transfer, decoding.
      this.loadTimings = { fetch: t1 - t0, decode: t2 - t1, bytes: bytes.byteLength };
      this.setStatus(`${path} — ${replay.frames.length} frames`);
      await statsLoad;
      return this.model;
    } catch (err) {
      if (seq === this.loadSeq) {
        this.setStatus(`cannot load ${path}: ${err.message}`, true);
        this.el.canvas.dataset.error = err.message;
      }
      return null;
    }
  }

  /// `model`: a ready model of `replay` (live.js's LiveModel); by default a ReplayModel.
  show(replay, path = '', model = null) {
    if (this.model) this.model.pause();
    this.model = model || new ReplayModel(replay);
    this.model.onChange(() => { this.dirty = true; });
    this.el.select.value = path;
    this.el.seek.max = String(this.model.last);
    this.el.seek.value = '0';
    this.el.canvas.dataset.replay = path;
    this.el.canvas.dataset.frames = String(this.model.length);
    delete this.el.canvas.dataset.error;
    this.renderer.selected = null;
    this.buildMarks();
    this.dirty = true;
    this.syncControls();
    for (const fn of this.showListeners) fn(this.model);
  }

  buildMarks() {
    const m = this.model;
    const marks = this.el.marks;
    marks.innerHTML = '';
    const put = (i, cls, title) => {
      const s = this.doc.createElement('span');
      s.className = cls;
      s.style.left = `${(100 * i) / Math.max(1, m.last)}%`;
      s.title = title;
      marks.appendChild(s);
    };
    for (const i of m.jumps.kickOffs) put(i, 'kickoff', `kick-off, cycle ${m.frames[i].cycle}`);
    for (const g of m.jumps.goals) put(g.index, `goal-${g.side}`, `goal ${g.side === 'l' ? m.replay.teams.l : m.replay.teams.r}, cycle ${m.frames[g.index].cycle}`);
  }

  /// Updates score board, slider and buttons from the model.
  syncControls() {
    const m = this.model;
    if (!m) return;
    const e = this.el;
    const sb = m.scoreboard();
    e.teamL.textContent = sb.left;
    e.teamR.textContent = sb.right;
    e.score.textContent = `${sb.scoreL} : ${sb.scoreR}`;
    e.clock.textContent = sb.time;
    e.cycle.textContent = sb.stoppage ? `${sb.cycle} +${sb.stoppage}` : String(sb.cycle);
    e.mode.textContent = sb.mode.replace(/_/g, ' ');
    e.mode.classList.toggle('stopped', sb.mode !== 'play_on');
    e.mode.classList.toggle('goal', sb.mode.startsWith('goal_') && !sb.mode.startsWith('goal_kick'));
    if (Number(e.seek.value) !== m.index) e.seek.value = String(m.index);
    e.play.textContent = m.playing ? '❚❚' : '▶';
    e.speed.textContent = `${m.speed}×`;
    e.optOffside.checked = this.renderer.options.offside;
    e.optCones.checked = this.renderer.options.cones;
    e.optTrail.checked = this.renderer.options.trail;
    e.optDecision.checked = this.renderer.options.decision;
    e.optFollow.checked = this.camera.follow;
    this.statsPanel.update(m.frame.cycle);
  }

  /// One animation frame: advance the clock, draw when something changed.
  frame(ts) {
    if (this.lastTs !== null && this.model) this.model.tick(Math.min(250, ts - this.lastTs));
    this.lastTs = ts;
    if (!this.model) {
      if (!this.dirty) return;
      this.dirty = false;
      this.resize();
      this.renderer.drawEmpty(); // the pitch, until a log is chosen
      this.el.canvas.dataset.empty = '1';
      return;
    }
    delete this.el.canvas.dataset.empty;
    const playing = this.model.playing;
    if (!this.dirty && !playing) return;
    this.dirty = false;
    this.resize();
    const state = this.model.current();
    this.renderer.draw(state, this.model);
    const c = this.el.canvas;
    const b = this.renderer.lastBallScreen;
    // Published for tests and tools: what is on screen now.
    c.dataset.frame = String(this.model.index);
    c.dataset.cycle = String(this.model.frame.cycle);
    c.dataset.ballX = b.x.toFixed(2);
    c.dataset.ballY = b.y.toFixed(2);
    c.dataset.scale = this.camera.scale.toFixed(5);
    c.dataset.playing = playing ? '1' : '0';
    // The decision overlay (overlay.js): how many traced decisions are drawn, and the first text.
    const items = this.renderer.overlayItems || [];
    c.dataset.decisions = String(items.filter((it) => it.type === 'arrow').length);
    const firstText = items.find((it) => it.type === 'text');
    c.dataset.decisionText = firstText ? firstText.text : '';
    // Team graphics (team_graphic.js): tiles drawn per side.
    c.dataset.teamGraphics = `${this.renderer.drawnTeamGraphics.l},${this.renderer.drawnTeamGraphics.r}`;
    if (c.dataset.ready !== '1') {
      c.dataset.ready = '1';
      if (this.firstFrameMs === null) this.firstFrameMs = this.env.now();
    }
    this.syncControls();
  }

  resize() {
    const stage = this.el.stage;
    const w = stage.clientWidth || 800;
    const h = stage.clientHeight || 520;
    this.renderer.fit(w, h, (this.env.window && this.env.window.devicePixelRatio) || 1);
  }

  start() {
    const loop = (ts) => {
      this.frame(ts);
      this.env.raf(loop);
    };
    this.env.raf(loop);
    if (this.env.window) this.env.window.addEventListener('resize', () => { this.dirty = true; });
  }
}
