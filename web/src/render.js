// Canvas renderer: draws one state of the model (field, players, ball, trail, offside lines,
// decision overlay). It keeps no playback state of its own; the camera is passed in.
import { FIELD, HALF_LENGTH, HALF_WIDTH, rad } from './field.js';
import { STATE, offsideLines } from './model.js';
import { decisionOverlay } from './overlay.js';
import { colorRuns, teamGraphicsFromMessages } from './team_graphic.js';

export const COLORS = Object.freeze({
  outer: '#2f7a2f',
  pitchA: '#3c8f3c',
  pitchB: '#378737',
  line: 'rgba(255,255,255,0.92)',
  goal: '#e8e8e8',
  left: '#ffe21a',      // soccerwindow2's habit: yellow left team, red right team
  leftGoalie: '#33e033',
  right: '#ff2a2a',
  rightGoalie: '#d23cff',
  ball: '#ffffff',
  ballEdge: '#000000',
  trail: 'rgba(255,255,255,0.55)',
  offsideL: 'rgba(255,226,26,0.85)',
  offsideR: 'rgba(255,42,42,0.85)',
  decision: '#00e5ff',
});

export const DEFAULT_OPTIONS = Object.freeze({
  offside: true,
  cones: true,
  trail: true,
  stamina: true,
  numbers: true,
  decision: true,
  kickable: true,
  trailLength: 20,
});

/// Smallest drawn player radius in CSS pixels.
export const PLAYER_MIN_PX = 8;

function teamColor(p) {
  const goalie = (p.state & STATE.GOALIE) !== 0;
  if (p.side === 'l') return goalie ? COLORS.leftGoalie : COLORS.left;
  return goalie ? COLORS.rightGoalie : COLORS.right;
}

/// Stamina fraction → colour from red (empty) through yellow to green (full).
export function staminaColor(frac) {
  const f = Math.max(0, Math.min(1, frac));
  const hue = Math.round(120 * f);
  return `hsl(${hue},85%,48%)`;
}

export class Renderer {
  constructor(canvas, camera) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.camera = camera;
    this.options = { ...DEFAULT_OPTIONS };
    this.selected = null; // {side, unum}
    this.lastBallScreen = null;
    this.teamGraphicCache = new WeakMap(); // replay → { graphics, l: {version, canvas}, r: ... }
    this.drawnTeamGraphics = { l: 0, r: 0 }; // tiles drawn last time (tests, e2e)
  }

  /// Matches the canvas backing store to its CSS size × devicePixelRatio.
  fit(cssWidth, cssHeight, dpr = 1) {
    const w = Math.max(1, Math.round(cssWidth * dpr));
    const h = Math.max(1, Math.round(cssHeight * dpr));
    if (this.canvas.width !== w || this.canvas.height !== h) {
      this.canvas.width = w;
      this.canvas.height = h;
    }
    this.dpr = dpr;
    this.camera.resize(cssWidth, cssHeight);
  }

  /// Draws `state` (a frame, maybe interpolated). `model` gives params, player types, trail.
  draw(state, model) {
    const ctx = this.ctx;
    const cam = this.camera;
    const dpr = this.dpr || 1;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    cam.update(state.ball);
    this.drawField(ctx, cam);
    this.drawTeamGraphics(ctx, cam, model.replay);
    if (this.options.offside) this.drawOffside(ctx, cam, state);
    if (this.options.cones) for (const p of state.players) if (p.state) this.drawCone(ctx, cam, p, model);
    if (this.options.trail) this.drawTrail(ctx, cam, model.trail(this.options.trailLength), state.ball);
    for (const p of state.players) if (p.state) this.drawPointing(ctx, cam, p, state);
    for (const p of state.players) if (p.state) this.drawPlayer(ctx, cam, p, model);
    if (this.options.decision && state.decision) this.drawDecision(ctx, cam, state.decision, state);
    this.overlayItems = this.options.decision && state.decisions ? decisionOverlay(state, { selected: this.selected }) : [];
    if (this.overlayItems.length) this.drawOverlayItems(ctx, cam, this.overlayItems, state);
    this.drawBall(ctx, cam, state.ball, model.params);
  }

  /// The teams' graphics (team_graphic.js) in the top corners: left team left, right team right,
  /// one CSS pixel per picture pixel, at most a quarter of the width.
  drawTeamGraphics(ctx, cam, replay) {
    this.drawnTeamGraphics = { l: 0, r: 0 };
    if (!replay) return;
    let entry = this.teamGraphicCache.get(replay);
    if (!entry) {
      entry = { graphics: replay.teamGraphics || teamGraphicsFromMessages(replay.messages) };
      this.teamGraphicCache.set(replay, entry);
    }
    const g = entry.graphics;
    for (const side of ['l', 'r']) {
      if (!g.count(side)) continue;
      let pic = entry[side];
      if (!pic || pic.version !== g.version) {
        const image = g.image(side);
        pic = { version: g.version, width: image.width, height: image.height, runs: colorRuns(image), canvas: null };
        const doc = this.canvas.ownerDocument;
        const off = doc && doc.createElement ? doc.createElement('canvas') : null;
        const octx = off && off.getContext ? off.getContext('2d') : null;
        if (octx) {
          off.width = image.width;
          off.height = image.height;
          for (const r of pic.runs) { octx.fillStyle = r.color; octx.fillRect(r.x, r.y, r.w, 1); }
          pic.canvas = off;
        }
        entry[side] = pic;
      }
      const k = Math.min(1, (0.25 * cam.width) / pic.width);
      const w = pic.width * k;
      const h = pic.height * k;
      const x = side === 'l' ? 4 : cam.width - 4 - w;
      if (pic.canvas) {
        ctx.imageSmoothingEnabled = false;
        ctx.drawImage(pic.canvas, x, 4, w, h);
      } else {
        for (const r of pic.runs) { ctx.fillStyle = r.color; ctx.fillRect(x + r.x * k, 4 + r.y * k, r.w * k, k); }
      }
      this.drawnTeamGraphics[side] = g.count(side);
    }
  }

  /// Just the pitch: the page before (or without) a log.
  drawEmpty() {
    const dpr = this.dpr || 1;
    this.ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    this.camera.update({ x: 0, y: 0, vx: 0, vy: 0 });
    this.drawField(this.ctx, this.camera);
    this.overlayItems = [];
  }

  drawField(ctx, cam) {
    const s = cam.scale;
    ctx.fillStyle = COLORS.outer;
    ctx.fillRect(0, 0, cam.width, cam.height);
    // Mown stripes across the pitch.
    const stripes = 14;
    const sw = FIELD.length / stripes;
    for (let i = 0; i < stripes; ++i) {
      const a = cam.toScreen(-HALF_LENGTH + i * sw, -HALF_WIDTH);
      const b = cam.toScreen(-HALF_LENGTH + (i + 1) * sw, HALF_WIDTH);
      ctx.fillStyle = i % 2 ? COLORS.pitchA : COLORS.pitchB;
      ctx.fillRect(Math.min(a.x, b.x), Math.min(a.y, b.y), Math.abs(b.x - a.x) + 0.5, Math.abs(b.y - a.y));
    }
    ctx.strokeStyle = COLORS.line;
    ctx.lineWidth = Math.max(1, 0.12 * s);
    const rect = (x0, y0, x1, y1) => {
      const a = cam.toScreen(x0, y0);
      const b = cam.toScreen(x1, y1);
      ctx.strokeRect(Math.min(a.x, b.x), Math.min(a.y, b.y), Math.abs(b.x - a.x), Math.abs(b.y - a.y));
    };
    const line = (x0, y0, x1, y1) => {
      const a = cam.toScreen(x0, y0);
      const b = cam.toScreen(x1, y1);
      ctx.beginPath();
      ctx.moveTo(a.x, a.y);
      ctx.lineTo(b.x, b.y);
      ctx.stroke();
    };
    const arc = (x, y, r, a0, a1) => {
      const c = cam.toScreen(x, y);
      ctx.beginPath();
      // Screen y grows downwards like the field's y, so angles keep their sense (a flip is 180°).
      const off = cam.flip ? Math.PI : 0;
      ctx.arc(c.x, c.y, r * s, a0 + off, a1 + off);
      ctx.stroke();
    };
    rect(-HALF_LENGTH, -HALF_WIDTH, HALF_LENGTH, HALF_WIDTH);
    line(0, -HALF_WIDTH, 0, HALF_WIDTH);
    arc(0, 0, FIELD.centreCircleR, 0, 2 * Math.PI);
    const pa = FIELD.penaltyAreaWidth / 2;
    const ga = FIELD.goalAreaWidth / 2;
    for (const side of [-1, 1]) {
      const gx = side * HALF_LENGTH;
      rect(gx, -pa, gx - side * FIELD.penaltyAreaLength, pa);
      rect(gx, -ga, gx - side * FIELD.goalAreaLength, ga);
      // Penalty arc: the part of the circle around the spot outside the area.
      const spot = gx - side * FIELD.penaltySpot;
      const d = FIELD.penaltyAreaLength - FIELD.penaltySpot;
      const half = Math.acos(d / FIELD.centreCircleR);
      const dir = side > 0 ? Math.PI : 0;
      arc(spot, 0, FIELD.centreCircleR, dir - half, dir + half);
      const c = cam.toScreen(spot, 0);
      ctx.fillStyle = COLORS.line;
      ctx.beginPath();
      ctx.arc(c.x, c.y, Math.max(1.2, 0.2 * s), 0, 2 * Math.PI);
      ctx.fill();
      // Goal: net behind the line, posts.
      const gw = FIELD.goalWidth / 2;
      const a = cam.toScreen(gx, -gw);
      const b = cam.toScreen(gx + side * FIELD.goalDepth, gw);
      ctx.fillStyle = 'rgba(255,255,255,0.18)';
      ctx.fillRect(Math.min(a.x, b.x), Math.min(a.y, b.y), Math.abs(b.x - a.x), Math.abs(b.y - a.y));
      ctx.save();
      ctx.strokeStyle = COLORS.goal;
      ctx.lineWidth = Math.max(1.5, 0.2 * s);
      line(gx, -gw, gx + side * FIELD.goalDepth, -gw);
      line(gx + side * FIELD.goalDepth, -gw, gx + side * FIELD.goalDepth, gw);
      line(gx + side * FIELD.goalDepth, gw, gx, gw);
      ctx.restore();
    }
    // Corner arcs.
    for (const [x, y, a0] of [[-HALF_LENGTH, -HALF_WIDTH, 0], [HALF_LENGTH, -HALF_WIDTH, Math.PI / 2],
      [HALF_LENGTH, HALF_WIDTH, Math.PI], [-HALF_LENGTH, HALF_WIDTH, 1.5 * Math.PI]]) {
      arc(x, y, FIELD.cornerArcR, a0, a0 + Math.PI / 2);
    }
  }

  drawOffside(ctx, cam, state) {
    const lines = offsideLines(state);
    ctx.save();
    ctx.setLineDash([6, 5]);
    ctx.lineWidth = 1.5;
    for (const [x, color] of [[lines.l, COLORS.offsideL], [lines.r, COLORS.offsideR]]) {
      const a = cam.toScreen(x, -HALF_WIDTH);
      const b = cam.toScreen(x, HALF_WIDTH);
      ctx.strokeStyle = color;
      ctx.beginPath();
      ctx.moveTo(a.x, a.y);
      ctx.lineTo(b.x, b.y);
      ctx.stroke();
    }
    ctx.restore();
  }

  playerRadius(p, model) {
    const t = model.replay.playerTypes && model.replay.playerTypes[p.type];
    return (t && t.player_size) || model.params.player_size;
  }

  kickableRadius(p, model) {
    const t = model.replay.playerTypes && model.replay.playerTypes[p.type];
    return this.playerRadius(p, model) + ((t && t.kickable_margin) || model.params.kickable_margin);
  }

  isSelected(p) {
    return this.selected && this.selected.side === p.side && this.selected.unum === p.unum;
  }

  drawCone(ctx, cam, p, model) {
    const s = cam.scale;
    const c = cam.toScreen(p.x, p.y);
    const dir = rad(p.body + p.neck) + (cam.flip ? Math.PI : 0);
    const half = rad((p.viewWidth || 90) / 2);
    const selected = this.isSelected(p);
    const r = (selected ? 40 : 7) * s;
    ctx.save();
    ctx.fillStyle = selected ? 'rgba(255,255,255,0.16)' : 'rgba(255,255,255,0.07)';
    ctx.beginPath();
    ctx.moveTo(c.x, c.y);
    ctx.arc(c.x, c.y, r, dir - half, dir + half);
    ctx.closePath();
    ctx.fill();
    if (selected) {
      // The visible-distance circle: objects within it are seen whatever the direction.
      ctx.strokeStyle = 'rgba(255,255,255,0.4)';
      ctx.beginPath();
      ctx.arc(c.x, c.y, (model.params.visible_distance || 3) * s, 0, 2 * Math.PI);
      ctx.stroke();
    }
    ctx.restore();
  }

  /// A pointing arm (point-to target) for every player; the attention-to target for the
  /// selected one.
  drawPointing(ctx, cam, p, state) {
    const c = cam.toScreen(p.x, p.y);
    ctx.save();
    if (p.point) {
      const t = cam.toScreen(p.point.x, p.point.y);
      ctx.strokeStyle = 'rgba(255,255,255,0.5)';
      ctx.setLineDash([2, 3]);
      ctx.lineWidth = 1;
      ctx.beginPath();
      ctx.moveTo(c.x, c.y);
      ctx.lineTo(t.x, t.y);
      ctx.stroke();
    }
    if (p.focus && this.isSelected(p)) {
      const q = state.players[(p.focus.side === 'r' ? 11 : 0) + p.focus.unum - 1];
      if (q && q.state) {
        const t = cam.toScreen(q.x, q.y);
        ctx.strokeStyle = 'rgba(0,229,255,0.7)';
        ctx.setLineDash([]);
        ctx.lineWidth = 1.2;
        ctx.beginPath();
        ctx.moveTo(c.x, c.y);
        ctx.lineTo(t.x, t.y);
        ctx.stroke();
      }
    }
    ctx.restore();
  }

  drawTrail(ctx, cam, balls, now) {
    if (balls.length < 2) return;
    ctx.save();
    ctx.lineCap = 'round';
    const pts = balls.map((b) => cam.toScreen(b.x, b.y));
    pts.push(cam.toScreen(now.x, now.y));
    for (let i = 1; i < pts.length; ++i) {
      const alpha = (i / pts.length) * 0.7;
      ctx.strokeStyle = `rgba(255,255,255,${alpha.toFixed(3)})`;
      ctx.lineWidth = 1 + (2 * i) / pts.length;
      ctx.beginPath();
      ctx.moveTo(pts[i - 1].x, pts[i - 1].y);
      ctx.lineTo(pts[i].x, pts[i].y);
      ctx.stroke();
    }
    ctx.restore();
  }

  drawPlayer(ctx, cam, p, model) {
    const s = cam.scale;
    const c = cam.toScreen(p.x, p.y);
    const flip = cam.flip ? Math.PI : 0;
    // Drawn larger than life (as every monitor does): at zoom 1 a 0.3 m player is ~2.5 px.
    const body = Math.max(this.playerRadius(p, model) * s, PLAYER_MIN_PX);
    const kick = Math.max(this.kickableRadius(p, model) * s, body + 2);
    const color = teamColor(p);
    const bodyDir = rad(p.body) + flip;
    const headDir = rad(p.body + p.neck) + flip;

    if (this.options.kickable) {
      ctx.strokeStyle = 'rgba(0,0,0,0.35)';
      ctx.lineWidth = 1;
      ctx.beginPath();
      ctx.arc(c.x, c.y, kick, 0, 2 * Math.PI);
      ctx.stroke();
    }
    // Body disc with a darker edge; state marks on the edge.
    ctx.fillStyle = color;
    ctx.beginPath();
    ctx.arc(c.x, c.y, body, 0, 2 * Math.PI);
    ctx.fill();
    let edge = 'rgba(0,0,0,0.85)';
    let edgeWidth = 1.2;
    if (p.state & (STATE.KICK | STATE.CATCH)) { edge = '#ffffff'; edgeWidth = 2.5; }
    if (p.state & STATE.TACKLE) { edge = '#1e90ff'; edgeWidth = 2.5; }
    if (p.state & (STATE.KICK_FAULT | STATE.CATCH_FAULT | STATE.TACKLE_FAULT | STATE.FOUL_CHARGED)) { edge = '#ff00ff'; edgeWidth = 2.5; }
    if (p.state & (STATE.PLAYER_COLLIDE | STATE.BALL_COLLIDE | STATE.POST_COLLIDE)) { edge = '#ff8c00'; edgeWidth = 2; }
    ctx.strokeStyle = edge;
    ctx.lineWidth = edgeWidth;
    ctx.stroke();
    if (this.isSelected(p)) {
      ctx.strokeStyle = '#ffffff';
      ctx.lineWidth = 1.5;
      ctx.beginPath();
      ctx.arc(c.x, c.y, body + 4, 0, 2 * Math.PI);
      ctx.stroke();
    }
    // Body direction: a line from the centre to the edge; neck (head) direction beyond it.
    ctx.strokeStyle = '#000000';
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.moveTo(c.x, c.y);
    ctx.lineTo(c.x + Math.cos(bodyDir) * body, c.y + Math.sin(bodyDir) * body);
    ctx.stroke();
    ctx.strokeStyle = 'rgba(255,255,255,0.9)';
    ctx.lineWidth = 1.2;
    ctx.beginPath();
    ctx.moveTo(c.x + Math.cos(headDir) * body, c.y + Math.sin(headDir) * body);
    ctx.lineTo(c.x + Math.cos(headDir) * (kick + 5), c.y + Math.sin(headDir) * (kick + 5));
    ctx.stroke();

    if (this.options.numbers) {
      // The number beside the player (soccerwindow2's habit), outlined to read on any colour.
      ctx.font = `bold ${Math.max(11, Math.round(body * 0.95))}px system-ui, sans-serif`;
      ctx.textAlign = 'left';
      ctx.textBaseline = 'bottom';
      const tx = c.x + body * 0.75;
      const ty = c.y - body * 0.55;
      ctx.lineWidth = 3;
      ctx.strokeStyle = 'rgba(0,0,0,0.75)';
      ctx.strokeText(String(p.unum), tx, ty);
      ctx.fillStyle = '#ffffff';
      ctx.fillText(String(p.unum), tx, ty);
    }
    if (this.options.stamina && Number.isFinite(p.stamina)) {
      const max = model.params.stamina_max || 8000;
      const w = body * 2;
      const y = c.y + body + 3;
      ctx.fillStyle = 'rgba(0,0,0,0.55)';
      ctx.fillRect(c.x - w / 2 - 1, y - 1, w + 2, 4);
      ctx.fillStyle = staminaColor(p.stamina / max);
      ctx.fillRect(c.x - w / 2, y, (w * Math.max(0, Math.min(1, p.stamina / max))), 2);
    }
    // Cards: a small card at the upper right.
    const red = p.state & STATE.RED_CARD;
    const yellow = p.state & STATE.YELLOW_CARD;
    if (red || yellow) {
      ctx.fillStyle = red ? '#e01010' : '#ffd400';
      ctx.strokeStyle = '#000';
      ctx.lineWidth = 1;
      ctx.fillRect(c.x - body * 1.25 - 5, c.y - body * 1.3, 6, 8);
      ctx.strokeRect(c.x - body * 1.25 - 5, c.y - body * 1.3, 6, 8);
    }
  }

  drawBall(ctx, cam, ball, params) {
    const c = cam.toScreen(ball.x, ball.y);
    const r = Math.max((params.ball_size || 0.085) * cam.scale, 3.5);
    ctx.fillStyle = COLORS.ball;
    ctx.beginPath();
    ctx.arc(c.x, c.y, r, 0, 2 * Math.PI);
    ctx.fill();
    ctx.strokeStyle = COLORS.ballEdge;
    ctx.lineWidth = 1;
    ctx.stroke();
    this.lastBallScreen = c;
  }

  /// Decision overlay (replay section 0x40, docs/replay-format.md §5): points, lines, circles
  /// and texts. A text without a place (kind 5) is shown next to its player, or in the corner
  /// box when it belongs to nobody.
  drawDecision(ctx, cam, records, state) {
    const s = cam.scale;
    ctx.save();
    ctx.font = '11px system-ui, sans-serif';
    ctx.textBaseline = 'middle';
    const boxLines = [];
    const perPlayer = new Map();
    const label = (text, x, y, color) => {
      const w = ctx.measureText(text).width;
      ctx.fillStyle = 'rgba(0,0,0,0.62)';
      ctx.fillRect(x - 3, y - 8, w + 6, 16);
      ctx.fillStyle = color;
      ctx.fillText(text, x, y);
    };
    for (const d of records) {
      const color = d.color || COLORS.decision;
      ctx.strokeStyle = color;
      ctx.fillStyle = color;
      ctx.lineWidth = 1.5;
      if (d.kind === 1) {
        const c = cam.toScreen(d.x, d.y);
        ctx.beginPath();
        ctx.moveTo(c.x - 4, c.y - 4); ctx.lineTo(c.x + 4, c.y + 4);
        ctx.moveTo(c.x + 4, c.y - 4); ctx.lineTo(c.x - 4, c.y + 4);
        ctx.stroke();
      } else if (d.kind === 2) {
        const a = cam.toScreen(d.x, d.y);
        const b = cam.toScreen(d.x2, d.y2);
        ctx.setLineDash([5, 3]);
        ctx.beginPath();
        ctx.moveTo(a.x, a.y);
        ctx.lineTo(b.x, b.y);
        ctx.stroke();
        ctx.setLineDash([]);
        const ang = Math.atan2(b.y - a.y, b.x - a.x);
        ctx.beginPath();
        ctx.moveTo(b.x, b.y);
        ctx.lineTo(b.x - 7 * Math.cos(ang - 0.4), b.y - 7 * Math.sin(ang - 0.4));
        ctx.lineTo(b.x - 7 * Math.cos(ang + 0.4), b.y - 7 * Math.sin(ang + 0.4));
        ctx.closePath();
        ctx.fill();
      } else if (d.kind === 3) {
        const c = cam.toScreen(d.x, d.y);
        ctx.beginPath();
        ctx.arc(c.x, c.y, Math.max(2, d.radius * s), 0, 2 * Math.PI);
        ctx.stroke();
      } else if (d.kind === 4) {
        const c = cam.toScreen(d.x, d.y);
        ctx.textAlign = 'left';
        label(d.text, c.x + 6, c.y, color);
      } else if (d.kind === 5) {
        const p = d.object >= 1 && d.object <= 22 ? state.players[d.object - 1] : null;
        if (p && p.state) {
          if (!perPlayer.has(p)) perPlayer.set(p, []);
          perPlayer.get(p).push(d);
        } else {
          boxLines.push(d);
        }
      }
    }
    ctx.textAlign = 'left';
    for (const [p, lines] of perPlayer) {
      const c = cam.toScreen(p.x, p.y);
      lines.forEach((d, k) => label(d.text, c.x + 12, c.y - 14 - 16 * k, d.color || COLORS.decision));
    }
    boxLines.forEach((d, k) => label(d.text, 10, 16 + 17 * k, d.color || COLORS.decision));
    ctx.restore();
  }

  /// Traced decisions (replay section 0x41): the items of overlay.js. Arrows and candidate
  /// lines from the player, markers at desirable states, one text line per detailed record.
  drawOverlayItems(ctx, cam, items, state) {
    ctx.save();
    ctx.font = '10px system-ui, sans-serif';
    ctx.textBaseline = 'middle';
    ctx.textAlign = 'left';
    const texts = [];
    for (const it of items) {
      ctx.strokeStyle = it.color;
      ctx.fillStyle = it.color;
      ctx.lineWidth = it.width || 1;
      if (it.type === 'line' || it.type === 'arrow') {
        const a = cam.toScreen(it.x1, it.y1);
        const b = cam.toScreen(it.x2, it.y2);
        ctx.globalAlpha = it.type === 'line' ? 0.8 : 1;
        ctx.beginPath();
        ctx.moveTo(a.x, a.y);
        ctx.lineTo(b.x, b.y);
        ctx.stroke();
        if (it.type === 'arrow') {
          const ang = Math.atan2(b.y - a.y, b.x - a.x);
          ctx.beginPath();
          ctx.moveTo(b.x, b.y);
          ctx.lineTo(b.x - 8 * Math.cos(ang - 0.45), b.y - 8 * Math.sin(ang - 0.45));
          ctx.lineTo(b.x - 8 * Math.cos(ang + 0.45), b.y - 8 * Math.sin(ang + 0.45));
          ctx.closePath();
          ctx.fill();
        } else if (it.label) {
          ctx.fillText(it.label, b.x + 3, b.y - 6);
        }
        ctx.globalAlpha = 1;
      } else if (it.type === 'marker' || it.type === 'offer') {
        const c = cam.toScreen(it.x, it.y);
        const r = it.type === 'marker' ? 5 : 3.5;
        ctx.beginPath();
        ctx.moveTo(c.x, c.y - r); ctx.lineTo(c.x + r, c.y); ctx.lineTo(c.x, c.y + r); ctx.lineTo(c.x - r, c.y);
        ctx.closePath();
        if (it.type === 'marker') ctx.fill();
        else ctx.stroke();
        if (it.label) ctx.fillText(it.label, c.x + r + 2, c.y);
      } else if (it.type === 'text') {
        texts.push(it);
      }
    }
    // Detailed records' summaries: in the top-right corner, one line each.
    ctx.font = '11px system-ui, sans-serif';
    texts.forEach((it, k) => {
      const w = ctx.measureText(it.text).width;
      const x = cam.width - w - 14;
      const y = 16 + 17 * k;
      ctx.fillStyle = 'rgba(0,0,0,0.62)';
      ctx.fillRect(x - 3, y - 8, w + 6, 16);
      ctx.fillStyle = it.color;
      ctx.fillText(it.text, x, y);
    });
    ctx.restore();
  }

  /// The player under a screen point, or null (for selection by click).
  pick(state, px, py, model) {
    let best = null;
    let bestD = Infinity;
    for (const p of state.players) {
      if (!p.state) continue;
      const c = this.camera.toScreen(p.x, p.y);
      const d = Math.hypot(c.x - px, c.y - py);
      const r = Math.max(this.playerRadius(p, model) * this.camera.scale, PLAYER_MIN_PX) + 3;
      if (d <= r && d < bestD) { best = p; bestD = d; }
    }
    return best;
  }
}
