// Test helper: an independent encoder of replay format v1 (docs/replay-format.md), written from
// the document, used to build inputs for the decoder and model tests. Not part of the player.
import { gzipSync } from 'node:zlib';

export function uv(out, v) {
  let x = v;
  do {
    let b = x % 128;
    x = Math.floor(x / 128);
    if (x > 0) b |= 0x80;
    out.push(b);
  } while (x > 0);
}
export function sv(out, s) {
  uv(out, s >= 0 ? 2 * s : -2 * s - 1);
}
const round = (v) => Math.sign(v) * Math.round(Math.abs(v)); // half away from zero
const wrap = (a) => ((((a + 180) % 360) + 360) % 360) - 180;

function section(out, tag, object, payload) {
  out.push(tag, object);
  uv(out, payload.length);
  for (const b of payload) out.push(b);
}

function changeList(values, writeValue, same = (a, b) => JSON.stringify(a) === JSON.stringify(b)) {
  const p = [];
  const entries = [];
  values.forEach((v, i) => {
    if (i === 0 || !same(v, values[i - 1])) entries.push([i, v]);
  });
  uv(p, entries.length);
  let prev = 0;
  for (const [i, v] of entries) {
    uv(p, i - prev);
    prev = i;
    writeValue(p, v);
  }
  return p;
}

function positions(qs) {
  const p = [];
  qs.forEach((q, i) => {
    const pred = i === 0 ? 0 : i === 1 ? qs[0] : 2 * qs[i - 1] - qs[i - 2];
    sv(p, q - pred);
  });
  return p;
}

/// Encodes a model-shaped replay {teams, frames:[{cycle, mode (id), score, ball, players}]}.
/// frames[i].players[k] may be missing (not connected). `debug`: [{frame, object, kind, colour, ...}].
export function encodeReplay({ teams = { l: 'A', r: 'B' }, frames, params, playerTypes, debug = [], extra = [], gzip = true, header = {} }) {
  const n = frames.length;
  const body = [];
  const hdr = JSON.stringify({ format: 'gliders-replay', version: 1, frames: n, teams, ...(params ? { params } : {}), ...(playerTypes ? { player_types: playerTypes } : {}), ...header });
  const hb = Buffer.from(hdr, 'utf8');
  uv(body, hb.length);
  for (const b of hb) body.push(b);
  const cyc = [];
  frames.forEach((f, i) => sv(cyc, f.cycle - (i ? frames[i - 1].cycle : 0)));
  section(body, 0x01, 255, cyc);
  section(body, 0x02, 255, changeList(frames.map((f) => f.mode), (p, v) => p.push(v)));
  section(body, 0x03, 255, changeList(frames.map((f) => f.score || [0, 0]), (p, v) => { uv(p, v[0]); uv(p, v[1]); }));
  for (const [tag, obj, payload] of extra) section(body, tag, obj, payload);
  section(body, 0x10, 0, positions(frames.map((f) => round(f.ball.x * 100))));
  section(body, 0x11, 0, positions(frames.map((f) => round(f.ball.y * 100))));
  for (let o = 1; o <= 22; ++o) {
    const ps = frames.map((f) => f.players[o - 1]);
    if (ps.every((p) => !p || !p.state)) continue;
    const get = (k, d = 0) => ps.map((p) => (p ? p[k] ?? d : d));
    section(body, 0x10, o, positions(get('x').map((v) => round(v * 100))));
    section(body, 0x11, o, positions(get('y').map((v) => round(v * 100))));
    const bodies = get('body').map((v) => wrap(round(v)));
    const bp = [];
    bodies.forEach((b, i) => sv(bp, wrap(b - (i ? bodies[i - 1] : 0))));
    section(body, 0x12, o, bp);
    section(body, 0x13, o, get('neck').map((v) => round(v) & 0xff));
    const st = get('stamina').map(round);
    const sp = [];
    st.forEach((s, i) => sv(sp, s - (i ? st[i - 1] : 0)));
    section(body, 0x14, o, sp);
    section(body, 0x15, o, changeList(get('state'), (p, v) => uv(p, v)));
    section(body, 0x16, o, changeList(get('type'), (p, v) => uv(p, v)));
    section(body, 0x17, o, changeList(get('viewWidth', 90).map((w, i) => round(w) * 2 + ((ps[i] && ps[i].viewQuality === 'l') ? 0 : 1)), (p, v) => uv(p, v)));
  }
  if (debug.length) {
    const p = [];
    uv(p, debug.length);
    let prev = 0;
    for (const d of debug) {
      uv(p, d.frame - prev);
      prev = d.frame;
      p.push(d.object, d.kind);
      uv(p, d.colour);
      if (d.kind === 1) { sv(p, d.x); sv(p, d.y); }
      if (d.kind === 2) { sv(p, d.x); sv(p, d.y); sv(p, d.x2); sv(p, d.y2); }
      if (d.kind === 3) { sv(p, d.x); sv(p, d.y); uv(p, d.r); }
      if (d.kind === 4 || d.kind === 5) {
        if (d.kind === 4) { sv(p, d.x); sv(p, d.y); }
        const t = Buffer.from(d.text, 'utf8');
        uv(p, t.length);
        for (const b of t) p.push(b);
      }
      if (d.raw) for (const b of d.raw) p.push(b);
    }
    section(body, 0x40, 255, p);
  }
  const raw = Uint8Array.from(body);
  const payload = gzip ? gzipSync(raw, { level: 9 }) : raw;
  const file = new Uint8Array(8 + payload.length);
  file.set([0x47, 0x4c, 0x52, 0x50, 1, gzip ? 1 : 0, 0, 0]);
  file.set(payload, 8);
  return file;
}

/// A synthetic game for tests: `n` frames, ball rolling right, left goalie and some players.
export function syntheticFrames(n, { goalAt = -1, kickOffs = [0] } = {}) {
  const frames = [];
  let cycle = 0;
  let scoreL = 0;
  let stopped = 0;
  for (let i = 0; i < n; ++i) {
    let mode = 3; // play_on
    if (kickOffs.includes(i)) mode = 4;
    if (goalAt >= 0 && i >= goalAt && i < goalAt + 5) {
      mode = 14; // goal_l
      if (i === goalAt) scoreL += 1;
      stopped = i > goalAt ? stopped + 1 : 0;
    }
    if (!(goalAt >= 0 && i > goalAt && i < goalAt + 5)) cycle += 1;
    const players = [];
    for (let k = 0; k < 22; ++k) {
      const side = k < 11 ? 'l' : 'r';
      const unum = (k % 11) + 1;
      if (unum > 4) { players.push({ side, unum, type: 0, state: 0, x: 0, y: 0, body: 0, neck: 0, viewWidth: 90, viewQuality: 'h', stamina: 0 }); continue; }
      players.push({
        side, unum, type: unum - 1, state: unum === 1 ? 0x9 : 0x1,
        x: (side === 'l' ? -1 : 1) * (10 * unum) + 0.1 * i, y: -20 + 8 * unum + (side === 'r' ? 3 : 0),
        body: ((i * 7 + unum * 40) % 360) - 180, neck: unum === 2 ? -90 : 30, viewWidth: 120, viewQuality: 'h',
        stamina: 8000 - 3 * i,
      });
    }
    frames.push({ cycle, mode, score: [scoreL, 0], ball: { x: -5 + 0.31 * i, y: 2 - 0.07 * i }, players });
  }
  return frames;
}
