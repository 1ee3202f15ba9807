// Draws the editor's state on a 2D canvas: pitch, triangulation, sample balls, the ball, the
// formation's positions and (from a game) where the players stood. The view maps the team
// frame (metres) to canvas pixels; hit tests use the same mapping.
import { FIELD, HALF_LENGTH, HALF_WIDTH } from '../field.js';

export const TYPE_COLOURS = { G: '#f0c419', DF: '#3b82f6', MF: '#22c55e', FW: '#ef4444', Unknown: '#9ca3af' };
export const PLAYER_R = 1.1; // metres, drawn and picked
const MARGIN = 7;

export class View {
  constructor(width, height) { this.resize(width, height); }
  resize(width, height) {
    this.width = width;
    this.height = height;
    this.scale = Math.min(width / (FIELD.length + 2 * MARGIN), height / (FIELD.width + 2 * MARGIN));
  }
  toScreen(p) { return { x: this.width / 2 + p.x * this.scale, y: this.height / 2 + p.y * this.scale }; }
  toField(s) { return { x: (s.x - this.width / 2) / this.scale, y: (s.y - this.height / 2) / this.scale }; }
}

/**
 * What is under a screen point: {kind: 'player', unum} | {kind: 'ball'} | {kind: 'sample', index}
 * | null. Players first (they are what one drags most), then the ball, then sample markers.
 */
export function hitTest(state, view, screen) {
  const p = view.toField(screen);
  const near = (q, r) => (q.x - p.x) ** 2 + (q.y - p.y) ** 2 <= r * r;
  for (let u = 11; u >= 1; u -= 1) if (near(state.current[u - 1], PLAYER_R * 1.2)) return { kind: 'player', unum: u };
  if (near(state.ball, 1.4)) return { kind: 'ball' };
  for (let k = 0; k < state.samples.length; k += 1) if (near(state.samples[k].ball, 0.8)) return { kind: 'sample', index: k };
  return null;
}

function pitch(ctx, view) {
  const s = view.scale;
  ctx.fillStyle = '#2f7d32';
  ctx.fillRect(0, 0, view.width, view.height);
  ctx.strokeStyle = 'rgba(255,255,255,0.8)';
  ctx.lineWidth = Math.max(1, 0.12 * s);
  const tl = view.toScreen({ x: -HALF_LENGTH, y: -HALF_WIDTH });
  ctx.strokeRect(tl.x, tl.y, FIELD.length * s, FIELD.width * s);
  const c = view.toScreen({ x: 0, y: 0 });
  ctx.beginPath();
  ctx.moveTo(c.x, tl.y);
  ctx.lineTo(c.x, tl.y + FIELD.width * s);
  ctx.stroke();
  ctx.beginPath();
  ctx.arc(c.x, c.y, FIELD.centreCircleR * s, 0, 2 * Math.PI);
  ctx.stroke();
  for (const side of [-1, 1]) {
    const x0 = side * HALF_LENGTH;
    for (const [len, w] of [[FIELD.penaltyAreaLength, FIELD.penaltyAreaWidth], [FIELD.goalAreaLength, FIELD.goalAreaWidth]]) {
      const a = view.toScreen({ x: side < 0 ? x0 : x0 - len, y: -w / 2 });
      ctx.strokeRect(a.x, a.y, len * s, w * s);
    }
    const g = view.toScreen({ x: side < 0 ? x0 - FIELD.goalDepth : x0, y: -FIELD.goalWidth / 2 });
    ctx.strokeRect(g.x, g.y, FIELD.goalDepth * s, FIELD.goalWidth * s);
  }
}

function disc(ctx, at, r, fill, stroke, width = 1.5) {
  ctx.beginPath();
  ctx.arc(at.x, at.y, r, 0, 2 * Math.PI);
  if (fill) { ctx.fillStyle = fill; ctx.fill(); }
  if (stroke) { ctx.strokeStyle = stroke; ctx.lineWidth = width; ctx.stroke(); }
}

/** Draws everything; `ui` = {hover, warnings: Set of unums with a constraint warning}. */
export function draw(ctx, view, state, ui = {}) {
  pitch(ctx, view);
  const s = view.scale;
  const current = state.currentTriangle();
  if (state.showTriangles) {
    state.triangles.forEach((t, ti) => {
      const [a, b, c] = t.map((i) => view.toScreen(state.samples[i].ball));
      ctx.beginPath();
      ctx.moveTo(a.x, a.y);
      ctx.lineTo(b.x, b.y);
      ctx.lineTo(c.x, c.y);
      ctx.closePath();
      if (ti === current) { ctx.fillStyle = 'rgba(255,255,255,0.16)'; ctx.fill(); }
      ctx.strokeStyle = ti === current ? 'rgba(255,255,255,0.9)' : 'rgba(255,255,255,0.35)';
      ctx.lineWidth = 1;
      ctx.stroke();
    });
  }
  state.samples.forEach((smp, k) => {
    disc(ctx, view.toScreen(smp.ball), Math.max(2.5, 0.35 * s), k === state.selected ? '#ffd60a' : '#cfd8dc', '#263238', 1);
  });
  // From a game: where each player stood, linked to where the formation wanted it.
  if (state.actual) {
    for (let u = 0; u < 11; u += 1) {
      const want = view.toScreen(state.current[u]);
      const stood = view.toScreen(state.actual[u]);
      ctx.strokeStyle = 'rgba(255,255,255,0.7)';
      ctx.setLineDash([4, 3]);
      ctx.beginPath();
      ctx.moveTo(want.x, want.y);
      ctx.lineTo(stood.x, stood.y);
      ctx.stroke();
      ctx.setLineDash([]);
      disc(ctx, stood, PLAYER_R * s * 0.8, null, '#ffffff', 2);
    }
  }
  for (let u = 1; u <= 11; u += 1) {
    const role = state.roles[u - 1];
    const at = view.toScreen(state.current[u - 1]);
    const warn = ui.warnings && ui.warnings.has(u);
    disc(ctx, at, PLAYER_R * s, TYPE_COLOURS[role.type] || TYPE_COLOURS.Unknown, warn ? '#ff00ff' : '#111', warn ? 3 : 1.5);
    ctx.fillStyle = '#111';
    ctx.font = `bold ${Math.max(9, Math.round(1.2 * s))}px system-ui, sans-serif`;
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    ctx.fillText(String(u), at.x, at.y + 0.5);
  }
  const b = view.toScreen(state.ball);
  disc(ctx, b, Math.max(4, 0.7 * s), '#ffffff', '#000', 2);
}
