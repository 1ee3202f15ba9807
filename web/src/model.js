// The player's state, apart from any rendering or DOM: timeline, playback clock, seek, speed,
// interpolation between cycles, jump index (goals, kick-offs, mode changes), offside lines and
// the camera. Everything here runs headless (vitest) and in the browser.
//
// A replay in memory (what decoder.js produces; see docs/replay-format.md for the file):
//   { teams: {l, r}, params: {...}, playerTypes: [{id, player_size, kickable_margin, ...}],
//     frames: [{ cycle, stoppage, mode, score: [l, r], ball: {x, y, vx, vy},
//                players: [22 × {side, unum, type, state, x, y, vx, vy, body, neck,
//                                 viewWidth, viewQuality, stamina, effort, recovery, capacity,
//                                 focus: null | {side, unum}, point: null | {x, y}}],
//                decision?: {...} }] }
import { DEFAULT_PARAMS, FIELD, HALF_LENGTH, HALF_WIDTH, lerpAngle } from './field.js';

/// Player state bits (rcg STATE).
export const STATE = Object.freeze({
  STAND: 0x1, KICK: 0x2, KICK_FAULT: 0x4, GOALIE: 0x8, CATCH: 0x10, CATCH_FAULT: 0x20,
  BALL_TO_PLAYER: 0x40, DISCARD: 0x100, BALL_COLLIDE: 0x400, PLAYER_COLLIDE: 0x800,
  TACKLE: 0x1000, TACKLE_FAULT: 0x2000, BACK_PASS: 0x4000, FREE_KICK_FAULT: 0x8000,
  POST_COLLIDE: 0x10000, FOUL_CHARGED: 0x20000, YELLOW_CARD: 0x40000, RED_CARD: 0x80000,
  ILLEGAL_DEFENSE: 0x100000,
});

/// Milliseconds of one show record at speed 1 (the server's simulator_step).
export const FRAME_MS = 100;
export const SPEEDS = Object.freeze([0.125, 0.25, 0.5, 1, 2, 4, 8, 16, 32]);

// Beyond these per-cycle displacements an object was placed (kick-off, restart, move), not
// moved: the view jumps instead of sliding. Ball speed max is 3 m/cycle, players ~1.2.
const BALL_JUMP = 3.5;
const PLAYER_JUMP = 2.5;

const clamp = (v, lo, hi) => Math.min(hi, Math.max(lo, v));

/// Positions of interest along the timeline, built once per replay.
export function buildJumpIndex(frames) {
  const goals = [];
  const kickOffs = [];
  const modeChanges = [];
  let prevMode = null;
  let prevScore = [0, 0];
  for (let i = 0; i < frames.length; ++i) {
    const f = frames[i];
    if (f.mode !== prevMode) {
      modeChanges.push(i);
      if (f.mode === 'kick_off_l' || f.mode === 'kick_off_r') kickOffs.push(i);
      if (f.mode === 'goal_l' || f.mode === 'goal_r') goals.push({ index: i, side: f.mode.slice(-1) });
    }
    // A score change without a goal_* mode (e.g. penalties) still counts as a goal.
    const s = f.score || [0, 0];
    if ((s[0] !== prevScore[0] || s[1] !== prevScore[1]) && !(f.mode === 'goal_l' || f.mode === 'goal_r')) {
      if (!goals.some((g) => Math.abs(g.index - i) <= 1)) goals.push({ index: i, side: s[0] !== prevScore[0] ? 'l' : 'r' });
    }
    prevMode = f.mode;
    prevScore = s;
  }
  goals.sort((a, b) => a.index - b.index);
  return { goals, kickOffs, modeChanges };
}

/// The offside lines in force for a frame (rcssserver's rule, spec §7.8): the line that the
/// LEFT team's attackers must not pass is the second-largest x of the enabled right players
/// (running maxima start at 0, so it is never behind the halfway line) or the ball, whichever
/// is further; mirrored for the right team. Returns { l: x, r: x }: `l` is the line for left
/// attackers (on the right half), `r` the one for right attackers (on the left half).
export function offsideLines(frame) {
  let r1 = 0, r2 = 0; // largest, second-largest x of right players, floored at 0
  let l1 = 0, l2 = 0; // smallest, second-smallest x of left players, capped at 0
  for (const p of frame.players) {
    if (!p.state) continue;
    if (p.side === 'r') {
      if (p.x > r1) { r2 = r1; r1 = p.x; } else if (p.x > r2) r2 = p.x;
    } else {
      if (p.x < l1) { l2 = l1; l1 = p.x; } else if (p.x < l2) l2 = p.x;
    }
  }
  const bx = frame.ball.x;
  return { l: Math.min(HALF_LENGTH, Math.max(r2, bx)), r: Math.max(-HALF_LENGTH, Math.min(l2, bx)) };
}

function lerp(a, b, f) {
  return a + (b - a) * f;
}

/// The state between frames a and b at fraction f ∈ [0, 1). Objects that jumped snap to b
/// (when f ≥ 0.5) or stay at a; everything discrete comes from a.
export function interpolateFrame(a, b, f) {
  if (!b || f <= 0 || a === b) return a;
  const jumpBall = Math.hypot(b.ball.x - a.ball.x, b.ball.y - a.ball.y) > BALL_JUMP;
  const ball = jumpBall
    ? (f < 0.5 ? a.ball : b.ball)
    : { x: lerp(a.ball.x, b.ball.x, f), y: lerp(a.ball.y, b.ball.y, f), vx: lerp(a.ball.vx, b.ball.vx, f), vy: lerp(a.ball.vy, b.ball.vy, f) };
  const players = a.players.map((pa, i) => {
    const pb = b.players[i];
    if (!pb || !pa.state || !pb.state) return pa;
    if (Math.hypot(pb.x - pa.x, pb.y - pa.y) > PLAYER_JUMP) return f < 0.5 ? pa : pb;
    return {
      ...pa,
      x: lerp(pa.x, pb.x, f),
      y: lerp(pa.y, pb.y, f),
      body: lerpAngle(pa.body, pb.body, f),
      // neck is relative to the body and limited to ±90: plain interpolation never wraps.
      neck: lerp(pa.neck, pb.neck, f),
      stamina: lerp(pa.stamina, pb.stamina, f),
    };
  });
  return { ...a, ball, players, interpolated: f };
}

/// Timeline + playback clock. Position `t` is a fractional frame index.
export class ReplayModel {
  constructor(replay) {
    if (!replay || !Array.isArray(replay.frames) || replay.frames.length === 0) throw new Error('replay has no frames');
    this.replay = replay;
    this.frames = replay.frames;
    this.params = { ...DEFAULT_PARAMS, ...(replay.params || {}) };
    this.jumps = buildJumpIndex(this.frames);
    this.t = 0;
    this.playing = false;
    this.speedIndex = SPEEDS.indexOf(1);
    this.interpolate = true;
    this.goalLead = 50; // frames shown before a goal when jumping to it (5 s)
    this.listeners = new Set();
  }

  get length() { return this.frames.length; }
  get last() { return this.frames.length - 1; }
  get speed() { return SPEEDS[this.speedIndex]; }
  get index() { return Math.floor(this.t + 1e-9); }
  get frame() { return this.frames[this.index]; }

  onChange(fn) { this.listeners.add(fn); return () => this.listeners.delete(fn); }
  emit(what) { for (const fn of this.listeners) fn(what, this); }

  /// The (interpolated) state to draw now.
  current() {
    const i = this.index;
    const f = this.t - i;
    if (!this.interpolate || f < 1e-6 || i >= this.last) return this.frames[Math.min(i, this.last)];
    return interpolateFrame(this.frames[i], this.frames[i + 1], f);
  }

  seek(t) {
    const nt = clamp(Number.isFinite(t) ? t : 0, 0, this.last);
    if (nt === this.t) return;
    this.t = nt;
    this.emit('seek');
  }

  /// Seeks to the first frame with this cycle (and stoppage when given). Returns the index or -1.
  seekCycle(cycle, stoppage = 0) {
    const i = this.indexOfCycle(cycle, stoppage);
    if (i >= 0) this.seek(i);
    return i;
  }

  indexOfCycle(cycle, stoppage = 0) {
    // Frames are in time order: binary search for the first frame at or after `cycle`.
    let lo = 0, hi = this.frames.length;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (this.frames[mid].cycle < cycle) lo = mid + 1; else hi = mid;
    }
    if (lo >= this.frames.length) return -1;
    let i = lo;
    while (i + 1 < this.frames.length && this.frames[i].cycle === cycle && (this.frames[i].stoppage || 0) < stoppage) ++i;
    return i;
  }

  play() {
    if (this.index >= this.last) this.t = 0;
    if (!this.playing) { this.playing = true; this.emit('play'); }
  }
  /// Pauses on a whole frame, so that what is drawn is exactly one show record.
  pause() {
    if (this.playing) {
      this.playing = false;
      this.t = this.index;
      this.emit('pause');
    }
  }
  toggle() { if (this.playing) this.pause(); else this.play(); }

  /// Steps whole frames (pauses playback: stepping is for looking closely).
  step(n) {
    this.pause();
    const base = n > 0 ? Math.floor(this.t + 1e-9) : Math.ceil(this.t - 1e-9);
    this.seek(base + n);
  }

  setSpeedIndex(i) {
    const ni = clamp(i, 0, SPEEDS.length - 1);
    if (ni !== this.speedIndex) { this.speedIndex = ni; this.emit('speed'); }
  }
  faster() { this.setSpeedIndex(this.speedIndex + 1); }
  slower() { this.setSpeedIndex(this.speedIndex - 1); }

  /// Advances the clock by `ms` of wall time. Stops at the end.
  tick(ms) {
    if (!this.playing || !(ms > 0)) return;
    const nt = this.t + (ms / FRAME_MS) * this.speed;
    if (nt >= this.last) {
      this.t = this.last;
      this.playing = false;
      this.emit('seek');
      this.emit('pause');
      return;
    }
    this.t = nt;
    this.emit('tick');
  }

  /// Next/previous entry of a jump list (goals, kickOffs, modeChanges) from the current frame.
  /// Goals jump a little before the goal so the scoring move is seen.
  jump(kind, dir) {
    const list = (this.jumps[kind] || []).map((e) => (typeof e === 'number' ? e : e.index));
    const lead = kind === 'goals' ? this.goalLead : 0;
    const targets = list.map((i) => Math.max(0, i - lead));
    const cur = this.index;
    let target = -1;
    if (dir > 0) target = targets.find((i) => i > cur) ?? -1;
    else for (let k = targets.length - 1; k >= 0; --k) if (targets[k] < cur) { target = targets[k]; break; }
    if (target < 0) return false;
    this.seek(target);
    return true;
  }

  /// The ball positions of the last `n` frames up to now (for the trail), oldest first.
  trail(n) {
    const out = [];
    const end = this.index;
    for (let i = Math.max(0, end - n + 1); i <= end; ++i) out.push(this.frames[i].ball);
    return out;
  }

  /// Score board values at the current frame.
  scoreboard() {
    const f = this.frame;
    const teams = this.replay.teams || {};
    return {
      left: teams.l || 'left',
      right: teams.r || 'right',
      scoreL: f.score ? f.score[0] : 0,
      scoreR: f.score ? f.score[1] : 0,
      cycle: f.cycle,
      stoppage: f.stoppage || 0,
      mode: f.mode || '',
      time: formatGameTime(f.cycle, this.params),
    };
  }
}

/// "mm:ss" of game time for a cycle (100 ms per cycle).
export function formatGameTime(cycle, params = DEFAULT_PARAMS) {
  const step = params.simulator_step || 100;
  const s = Math.floor((cycle * step) / 1000);
  return `${String(Math.floor(s / 60)).padStart(2, '0')}:${String(s % 60).padStart(2, '0')}`;
}

/// World ↔ screen transform. The view shows the whole outer field (pitch + margin) at zoom 1;
/// zoom > 1 magnifies around the centre, which follows the ball when `follow` is on.
export class Camera {
  constructor() {
    this.zoom = 1;
    this.follow = false;
    this.cx = 0;
    this.cy = 0;
    this.width = 800;
    this.height = 520;
    this.flip = false; // mirror so the right team plays left to right
  }

  resize(width, height) { this.width = width; this.height = height; }

  /// Pixels per metre.
  get scale() {
    const w = FIELD.length + 2 * FIELD.margin + 2; // a little air beyond the margin
    const h = FIELD.width + 2 * FIELD.margin + 2;
    return Math.min(this.width / w, this.height / h) * this.zoom;
  }

  setZoom(z) { this.zoom = clamp(z, 1, 12); this.clampCentre(); }
  zoomIn() { this.setZoom(this.zoom * 1.25); }
  zoomOut() { this.setZoom(this.zoom / 1.25); }
  resetZoom() { this.zoom = 1; this.cx = 0; this.cy = 0; }

  /// Moves the centre towards the ball when following (called every frame).
  update(ball) {
    if (this.follow && ball) { this.cx = ball.x; this.cy = ball.y; }
    if (this.zoom === 1 && !this.follow) { this.cx = 0; this.cy = 0; }
    this.clampCentre();
  }

  clampCentre() {
    // Keep the outer field in view: never centre further out than it allows.
    const s = this.scale;
    const hx = Math.max(0, HALF_LENGTH + FIELD.margin - this.width / (2 * s));
    const hy = Math.max(0, HALF_WIDTH + FIELD.margin - this.height / (2 * s));
    this.cx = clamp(this.cx, -hx, hx);
    this.cy = clamp(this.cy, -hy, hy);
  }

  toScreen(x, y) {
    const s = this.scale;
    const sx = this.flip ? -1 : 1;
    return { x: this.width / 2 + sx * (x - this.cx) * s, y: this.height / 2 + sx * (y - this.cy) * s };
  }

  toWorld(px, py) {
    const s = this.scale;
    const sx = this.flip ? -1 : 1;
    return { x: this.cx + sx * (px - this.width / 2) / s, y: this.cy + sx * (py - this.height / 2) / s };
  }
}
