// The formation editor's state, apart from any drawing (tested headless in web/test/):
// the formation (roles, samples, triangulation), the ball and the eleven positions shown, the
// selected sample, symmetric mode, undo/redo, and the edits of fedit2: drag the ball, drag a
// player, add / insert / replace / delete a sample, edit a role. Coordinates are the team
// frame of the formation files (our goal at x = -52.5), metres.
import { canonicalDelaunay } from './delaunay.js';
import { locate, positions } from './interpolate.js';

export const TYPES = ['G', 'DF', 'MF', 'FW'];
export const SIDES = ['C', 'L', 'R'];
const SNAP = 0.5; // metres: a ball dropped this close to a sample's ball selects the sample
const UNDO_LIMIT = 200;

/** librcsc keeps positions to 0.01 m (FormationData::round_xy); so does the editor. */
export const round2 = (v) => {
  const r = Math.round(v * 100) / 100;
  return r === 0 ? 0 : r;
};
const pt = (p) => ({ x: p.x, y: p.y });
const clonePlayers = (ps) => ps.map(pt);
const cloneSample = (s) => ({ ball: pt(s.ball), players: clonePlayers(s.players) });

/** The server's document (GET /api/formation) as editor data. */
export function fromDocument(doc) {
  return {
    root: doc.root, path: doc.path, format: doc.format, method: doc.method, version: doc.version ?? null,
    marker: doc.marker ?? '', setplay_marker: doc.setplay_marker ?? '',
    roles: doc.roles.map((r) => ({ number: r.number, name: r.name, type: r.type, side: r.side, pair: r.pair, symmetry: r.symmetry })),
    samples: doc.samples.map((s) => ({ ball: { x: s.ball[0], y: s.ball[1] }, players: s.players.map((p) => ({ x: p[0], y: p[1] })) })),
  };
}

/** Editor data as the server's document (PUT /api/formation). */
export function toDocument(f) {
  return {
    format: f.format, method: f.method, version: f.version, marker: f.marker, setplay_marker: f.setplay_marker,
    roles: f.roles.map((r) => ({ ...r })),
    samples: f.samples.map((s) => ({ ball: [s.ball.x, s.ball.y], players: s.players.map((p) => [p.x, p.y]) })),
  };
}

/**
 * The symmetry number a form stores for a pair: JSON keeps the partner both ways; CSV and v2
 * mark the lower number of a pair as the original (-1) and the other names it.
 */
export function symmetryFor(format, number, pair) {
  if (!pair) return 0;
  if (format === 'json') return pair;
  return number < pair ? -1 : pair;
}

export class EditorState {
  constructor(formation) {
    this.f = formation;
    this.symmetric = false;
    this.showTriangles = true;
    this.undoStack = [];
    this.redoStack = [];
    this.dirty = false;
    this.listeners = new Set();
    this.actual = null; // [{x, y} x11]: where the players stood in a game (from the log player)
    this.retriangulate();
    this.selected = -1;
    this.ball = this.f.samples.length ? pt(this.f.samples[0].ball) : { x: 0, y: 0 };
    this.current = [];
    this.setBall(this.ball);
  }

  get isStatic() { return this.f.method === 'Static'; }
  get samples() { return this.f.samples; }
  get roles() { return this.f.roles; }

  onChange(fn) { this.listeners.add(fn); return () => this.listeners.delete(fn); }
  emit() { for (const fn of this.listeners) fn(this); }

  retriangulate() {
    this.triangles = this.isStatic ? [] : canonicalDelaunay(this.f.samples.map((s) => s.ball));
  }

  /** What the team computes for a ball (Formation::positions). */
  interpolate(ball) { return positions(this.f.samples, this.triangles, ball); }
  /** The triangle holding (or nearest to) the current ball, -1 when none. */
  currentTriangle() { return this.f.samples.length ? locate(this.f.samples, this.triangles, this.ball).tri : -1; }

  pairOf(unum) { return this.f.roles[unum - 1].pair || 0; }

  // ------------------------------------------------------------------ undo / redo
  snapshot() { return JSON.stringify({ samples: this.f.samples, roles: this.f.roles, selected: this.selected }); }
  restore(snap) {
    const s = JSON.parse(snap);
    this.f.samples = s.samples;
    this.f.roles = s.roles;
    this.retriangulate();
    this.selected = s.selected < this.f.samples.length ? s.selected : -1;
    if (this.selected >= 0) {
      this.ball = pt(this.f.samples[this.selected].ball);
      this.current = clonePlayers(this.f.samples[this.selected].players);
    } else this.current = this.interpolate(this.ball);
  }
  /** Runs an edit as one undo step. */
  edit(fn) {
    const before = this.snapshot();
    const ok = fn();
    if (ok === false) return false;
    this.undoStack.push(before);
    if (this.undoStack.length > UNDO_LIMIT) this.undoStack.shift();
    this.redoStack = [];
    this.dirty = true;
    this.emit();
    return true;
  }
  undo() {
    if (!this.undoStack.length) return false;
    this.redoStack.push(this.snapshot());
    this.restore(this.undoStack.pop());
    this.dirty = true;
    this.emit();
    return true;
  }
  redo() {
    if (!this.redoStack.length) return false;
    this.undoStack.push(this.snapshot());
    this.restore(this.redoStack.pop());
    this.dirty = true;
    this.emit();
    return true;
  }

  // ------------------------------------------------------------------ ball and selection
  /** Moves the ball: the positions become the interpolation there; on a sample, that sample. */
  setBall(p, { snap = true } = {}) {
    const ball = { x: round2(p.x), y: round2(p.y) };
    let hit = -1;
    if (snap && !this.isStatic) {
      let best = SNAP * SNAP;
      this.f.samples.forEach((s, k) => {
        const d = (s.ball.x - ball.x) ** 2 + (s.ball.y - ball.y) ** 2;
        if (d <= best) { best = d; hit = k; }
      });
    }
    if (this.isStatic) { this.ball = ball; return this.select(0, false); }
    if (hit >= 0) return this.select(hit);
    this.selected = -1;
    this.ball = ball;
    this.current = this.interpolate(ball);
    this.emit();
    return -1;
  }
  /** Selects sample k: the ball goes to its ball, the positions are its own. */
  select(k, moveBall = true) {
    if (k < 0 || k >= this.f.samples.length) return -1;
    this.selected = k;
    if (moveBall) this.ball = pt(this.f.samples[k].ball);
    this.current = clonePlayers(this.f.samples[k].players);
    this.emit();
    return k;
  }
  next(step = 1) {
    const n = this.f.samples.length;
    if (!n) return -1;
    return this.select(((this.selected < 0 ? (step > 0 ? -1 : 0) : this.selected) + step + n) % n);
  }

  // ------------------------------------------------------------------ edits
  /** Index of the sample whose ball mirrors `ball` in y (itself for a ball on y = 0), or -1. */
  mirrorOf(ball) {
    return this.f.samples.findIndex((s) => s.ball.x === ball.x && s.ball.y === round2(-ball.y));
  }
  /** The mirror image of an arrangement: pairs swap, every y changes sign. */
  mirrored(players) {
    const out = players.map(pt);
    for (let u = 1; u <= 11; u += 1) {
      const p = this.pairOf(u);
      const src = players[(p || u) - 1];
      out[u - 1] = { x: src.x, y: round2(-src.y) };
    }
    return out;
  }
  /** In symmetric mode, the mirrored sample follows an edit of sample k (when it exists). */
  mirrorSample(k) {
    if (!this.symmetric || k < 0) return;
    const s = this.f.samples[k];
    const m = this.mirrorOf(s.ball);
    if (m < 0 || m === k) return;
    this.f.samples[m].players = this.mirrored(s.players);
  }

  /** Drags player `unum` to p: edits the selected sample (or the unsaved arrangement). */
  movePlayer(unum, p, { record = true } = {}) {
    const apply = () => {
      const q = { x: round2(p.x), y: round2(p.y) };
      this.current[unum - 1] = q;
      if (this.symmetric) {
        // On the centre line the pair mirrors itself; a centre role stays on y = 0.
        if (Math.abs(this.ball.y) < 1e-9) {
          const pair = this.pairOf(unum);
          if (pair) this.current[pair - 1] = { x: q.x, y: round2(-q.y) };
          else this.current[unum - 1] = { x: q.x, y: 0 };
        }
      }
      if (this.selected >= 0) {
        this.f.samples[this.selected].players = clonePlayers(this.current);
        this.mirrorSample(this.selected);
        this.retriangulate();
      }
      return true;
    };
    if (!record) { apply(); this.dirty = true; this.emit(); return true; }
    return this.edit(apply);
  }

  duplicateBall(ball, except = -1) {
    return this.f.samples.findIndex((s, k) => k !== except && s.ball.x === ball.x && s.ball.y === ball.y);
  }

  /** Appends the current ball and positions as a new sample (and its mirror in symmetric mode). */
  addSample() { return this.insertSample(this.f.samples.length); }
  /** Inserts the current ball and positions as sample `index`. */
  insertSample(index) {
    if (this.isStatic) return false;
    const ball = pt(this.ball);
    if (this.duplicateBall(ball) >= 0) return false; // one sample per ball position
    const at = Math.max(0, Math.min(index, this.f.samples.length));
    return this.edit(() => {
      this.f.samples.splice(at, 0, { ball, players: clonePlayers(this.current) });
      let sel = at;
      if (this.symmetric && Math.abs(ball.y) > 1e-9 && this.mirrorOf(ball) < 0) {
        this.f.samples.splice(at + 1, 0, { ball: { x: ball.x, y: round2(-ball.y) }, players: this.mirrored(this.current) });
      }
      this.retriangulate();
      this.selected = sel;
      return true;
    });
  }
  /** Replaces sample `index` by the current ball and positions. */
  replaceSample(index) {
    if (index < 0 || index >= this.f.samples.length) return false;
    const ball = this.isStatic ? pt(this.f.samples[index].ball) : pt(this.ball);
    if (this.duplicateBall(ball, index) >= 0) return false;
    return this.edit(() => {
      this.f.samples[index] = { ball, players: clonePlayers(this.current) };
      this.mirrorSample(index);
      this.retriangulate();
      this.selected = index;
      return true;
    });
  }
  /** Deletes sample `index` (a formation keeps at least one). */
  deleteSample(index) {
    if (index < 0 || index >= this.f.samples.length || this.f.samples.length <= 1) return false;
    return this.edit(() => {
      this.f.samples.splice(index, 1);
      this.retriangulate();
      this.selected = -1;
      this.current = this.interpolate(this.ball);
      return true;
    });
  }
  /** The game's players as the current arrangement (from the log player's frame). */
  takeActual() {
    if (!this.actual) return false;
    this.selected = -1;
    this.current = clonePlayers(this.actual).map((p) => ({ x: round2(p.x), y: round2(p.y) }));
    this.emit();
    return true;
  }

  /** Changes role `unum`: {name, type, side, pair}; a pair is set on both partners. */
  setRole(unum, change) {
    const r = this.f.roles[unum - 1];
    if (change.name !== undefined && !/^[^\s,"]+$/.test(change.name)) return false;
    if (change.type !== undefined && !TYPES.includes(change.type) && !(this.isStatic && change.type === 'Unknown')) return false;
    if (change.side !== undefined && !SIDES.includes(change.side)) return false;
    if (change.pair !== undefined && (change.pair < 0 || change.pair > 11 || change.pair === unum)) return false;
    return this.edit(() => {
      if (change.name !== undefined) r.name = change.name;
      if (change.type !== undefined) r.type = change.type;
      if (change.side !== undefined) r.side = change.side;
      if (change.pair !== undefined) {
        const old = r.pair;
        if (old) this.f.roles[old - 1].pair = 0;
        if (change.pair) {
          const other = this.f.roles[change.pair - 1];
          if (other.pair && other.pair !== unum) this.f.roles[other.pair - 1].pair = 0;
          other.pair = unum;
        }
        r.pair = change.pair;
        for (const role of this.f.roles) {
          role.symmetry = symmetryFor(this.f.format, role.number, role.pair);
          if (!role.pair) role.side = 'C';
          else role.side = role.number < role.pair ? 'L' : 'R';
        }
      }
      return true;
    });
  }

  // ------------------------------------------------------------------ constraints
  /**
   * Pairs of players whose interpolated positions meet somewhere inside a triangle: the blend
   * of the triangle's three samples is affine in the weights, so players a and b stand on
   * the same spot for some ball in it exactly when the origin lies in the triangle of their
   * three offsets p_a - p_b; on either side of that ball they have passed each other. The
   * goalie is left out. [{tri, a, b}]
   */
  violations(triangleIndex = null) {
    const out = [];
    const list = triangleIndex === null ? this.triangles.map((_, i) => i) : [triangleIndex];
    const cross = (o, p, q) => (p.x - o.x) * (q.y - o.y) - (p.y - o.y) * (q.x - o.x);
    const zero = { x: 0, y: 0 };
    for (const ti of list) {
      const t = this.triangles[ti];
      if (!t) continue;
      const S = t.map((i) => this.f.samples[i].players);
      for (let a = 1; a < 11; a += 1) {
        for (let b = a + 1; b < 11; b += 1) {
          const [d0, d1, d2] = S.map((ps) => ({ x: ps[a].x - ps[b].x, y: ps[a].y - ps[b].y }));
          const c1 = cross(d0, d1, zero), c2 = cross(d1, d2, zero), c3 = cross(d2, d0, zero);
          const inside = (c1 >= 0 && c2 >= 0 && c3 >= 0) || (c1 <= 0 && c2 <= 0 && c3 <= 0);
          if (!inside) continue;
          if (c1 === 0 && c2 === 0 && c3 === 0) {
            // the offsets lie on one line: the origin must be between two of them
            const between = (p, q) => Math.min(p.x, q.x) <= 0 && Math.max(p.x, q.x) >= 0 && Math.min(p.y, q.y) <= 0 && Math.max(p.y, q.y) >= 0;
            if (!(between(d0, d1) || between(d1, d2) || between(d0, d2))) continue;
          }
          out.push({ tri: ti, a: a + 1, b: b + 1 });
        }
      }
    }
    return out;
  }
}
