// Decoder of the Gliders compact replay format, version 1 (docs/replay-format.md) into the
// in-memory replay of model.js. Runs in browsers and in node ≥ 18 (DecompressionStream).

export const MAGIC = 'GLRP';
export const VERSION = 1;

const TAG = Object.freeze({
  CYCLES: 0x01, PLAYMODES: 0x02, SCORES: 0x03, MESSAGES: 0x04,
  X: 0x10, Y: 0x11, BODY: 0x12, NECK: 0x13, STAMINA: 0x14, STATE: 0x15, TYPE: 0x16,
  VIEW: 0x17, POINT: 0x18, FOCUS: 0x19, DEBUG: 0x40, DECISIONS: 0x41,
});

/// Play-mode names by id (spec §7.1), used when the header has no `playmodes`.
export const PLAYMODE_NAMES = Object.freeze([
  '', 'before_kick_off', 'time_over', 'play_on', 'kick_off_l', 'kick_off_r', 'kick_in_l',
  'kick_in_r', 'free_kick_l', 'free_kick_r', 'corner_kick_l', 'corner_kick_r', 'goal_kick_l',
  'goal_kick_r', 'goal_l', 'goal_r', 'drop_ball', 'offside_l', 'offside_r', 'penalty_kick_l',
  'penalty_kick_r', 'first_half_over', 'pause', 'human_judge', 'foul_charge_l', 'foul_charge_r',
  'foul_push_l', 'foul_push_r', 'foul_multiple_attack_l', 'foul_multiple_attack_r',
  'foul_ballout_l', 'foul_ballout_r', 'back_pass_l', 'back_pass_r', 'free_kick_fault_l',
  'free_kick_fault_r', 'catch_fault_l', 'catch_fault_r', 'indirect_free_kick_l',
  'indirect_free_kick_r', 'penalty_setup_l', 'penalty_setup_r', 'penalty_ready_l',
  'penalty_ready_r', 'penalty_taken_l', 'penalty_taken_r', 'penalty_miss_l', 'penalty_miss_r',
  'penalty_score_l', 'penalty_score_r', 'illegal_defense_l', 'illegal_defense_r',
]);

export class ReplayError extends Error {
  constructor(message, offset) {
    super(offset === undefined ? message : `${message} (byte ${offset})`);
    this.name = 'ReplayError';
    this.offset = offset;
  }
}

/// Reads bytes [start, end) of `buf` with bounds checks.
class Reader {
  constructor(buf, start = 0, end = buf.length, what = 'body') {
    this.buf = buf;
    this.p = start;
    this.end = end;
    this.what = what;
  }
  get left() { return this.end - this.p; }
  u8() {
    if (this.p >= this.end) throw new ReplayError(`${this.what}: truncated`, this.p);
    return this.buf[this.p++];
  }
  uv() {
    let v = 0;
    let shift = 0;
    for (let k = 0; k < 5; ++k) {
      const b = this.u8();
      v += (b & 0x7f) * 2 ** shift;
      if (!(b & 0x80)) return v;
      shift += 7;
    }
    throw new ReplayError(`${this.what}: varint longer than 5 bytes`, this.p);
  }
  sv() {
    const u = this.uv();
    return u % 2 ? -(u + 1) / 2 : u / 2;
  }
  bytes(n) {
    if (n > this.left) throw new ReplayError(`${this.what}: truncated (needs ${n} bytes)`, this.p);
    const out = this.buf.subarray(this.p, this.p + n);
    this.p += n;
    return out;
  }
  string() {
    return utf8.decode(this.bytes(this.uv()));
  }
}

const utf8 = new TextDecoder('utf-8');

/// One show record. `players` (22 entries, l1..l11 then r1..r11) is built on first access.
class Frame {
  constructor(index, playersOf, fields) {
    Object.assign(this, fields);
    Object.defineProperty(this, 'lazy', { value: { index, playersOf, players: null }, enumerable: false });
  }
  get players() {
    const l = this.lazy;
    if (!l.players) l.players = l.playersOf(l.index);
    return l.players;
  }
}

const wrap = (a) => ((((a + 180) % 360) + 360) % 360) - 180;

/// Decompresses one gzip member (browsers and node: only web streams are used).
export async function gunzip(bytes) {
  if (typeof DecompressionStream === 'undefined') throw new ReplayError('this browser has no DecompressionStream');
  const input = new ReadableStream({
    start(controller) {
      controller.enqueue(bytes);
      controller.close();
    },
  });
  const reader = input.pipeThrough(new DecompressionStream('gzip')).getReader();
  const chunks = [];
  let total = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    chunks.push(value);
    total += value.length;
  }
  const out = new Uint8Array(total);
  let at = 0;
  for (const c of chunks) { out.set(c, at); at += c.length; }
  return out;
}

/// Checks the 8-byte prefix; returns {compression}.
export function readPrefix(u8) {
  if (u8.length < 8) throw new ReplayError('not a replay: shorter than its 8-byte prefix', 0);
  const magic = String.fromCharCode(u8[0], u8[1], u8[2], u8[3]);
  if (magic !== MAGIC) throw new ReplayError(`not a replay: magic is not ${MAGIC}`, 0);
  if (u8[4] !== VERSION) throw new ReplayError(`replay version ${u8[4]} is not supported (only ${VERSION})`, 4);
  if (u8[5] !== 0 && u8[5] !== 1) throw new ReplayError(`unknown compression ${u8[5]}`, 5);
  return { compression: u8[5] };
}

/// Decodes a whole file (ArrayBuffer or Uint8Array).
export async function decodeReplay(data) {
  const u8 = data instanceof Uint8Array ? data : new Uint8Array(data);
  const { compression } = readPrefix(u8);
  let body = u8.subarray(8);
  if (compression === 1) {
    try {
      body = await gunzip(body);
    } catch (e) {
      throw new ReplayError(`gzip body cannot be decompressed: ${e.message}`, 8);
    }
  }
  return decodeBody(body);
}

// Change lists: [{frame, value}] in frame order; `readValue` reads one value.
function readChangeList(r, n, readValue) {
  const count = r.uv();
  const out = [];
  let frame = 0;
  for (let k = 0; k < count; ++k) {
    const delta = r.uv();
    if (k > 0 && delta === 0 && !readValue.allowSame) throw new ReplayError(`${r.what}: frame_delta 0 after the first entry`, r.p);
    frame += delta;
    out.push({ frame, value: readValue(r) });
  }
  return out;
}

// Expands a change list into a per-frame array.
function expand(list, n, dflt, ArrayType = null) {
  const out = ArrayType ? new ArrayType(n) : new Array(n);
  let value = dflt;
  let k = 0;
  for (let i = 0; i < n; ++i) {
    while (k < list.length && list[k].frame <= i) value = list[k++].value;
    out[i] = value;
  }
  return out;
}

function readPositions(r, n) {
  const q = new Int32Array(n);
  for (let i = 0; i < n; ++i) {
    const pred = i === 0 ? 0 : i === 1 ? q[0] : 2 * q[i - 1] - q[i - 2];
    q[i] = pred + r.sv();
  }
  return q;
}

function readDebug(r) {
  const count = r.uv();
  const out = [];
  let frame = 0;
  for (let k = 0; k < count; ++k) {
    frame += r.uv();
    const object = r.u8();
    const kind = r.u8();
    const colour = r.uv();
    const rec = { frame, object, kind, color: `#${colour.toString(16).padStart(6, '0').slice(-6)}` };
    if (kind === 1) { rec.x = r.sv() / 100; rec.y = r.sv() / 100; }
    else if (kind === 2) { rec.x = r.sv() / 100; rec.y = r.sv() / 100; rec.x2 = r.sv() / 100; rec.y2 = r.sv() / 100; }
    else if (kind === 3) { rec.x = r.sv() / 100; rec.y = r.sv() / 100; rec.radius = r.uv() / 100; }
    else if (kind === 4) { rec.x = r.sv() / 100; rec.y = r.sv() / 100; rec.text = r.string(); }
    else if (kind === 5) { rec.text = r.string(); }
    else break; // unknown kind: the rest of this section cannot be read (§5)
    out.push(rec);
  }
  return out;
}

/// Section 0x41 (docs/replay-format.md §5.1): traced decisions, metres and plain ratings.
export function readDecisions(r) {
  const names = [];
  const count = (what) => {
    const c = r.uv();
    if (c > r.left) throw new ReplayError(`${r.what}: ${what} count ${c} larger than the section`, r.p);
    return c;
  };
  const nn = count('name');
  for (let i = 0; i < nn; ++i) names.push(r.string());
  const name = () => {
    const k = r.uv();
    if (k >= names.length) throw new ReplayError(`${r.what}: name index ${k} outside the table`, r.p);
    return names[k];
  };
  const state = () => ({ tactic: name(), x: r.sv() / 100, y: r.sv() / 100, value: r.sv() / 1000 });
  const candidate = () => {
    const c = { kind: name(), x: r.sv() / 100, y: r.sv() / 100, rating: r.sv() / 1000 };
    c.receiver = r.uv();
    c.depth = r.uv();
    c.state = state();
    return c;
  };
  const out = [];
  const n = count('record');
  let frame = 0;
  for (let k = 0; k < n; ++k) {
    frame += r.uv();
    const object = r.u8();
    const d = { frame, object, side: object <= 11 ? 'l' : 'r', unum: object <= 11 ? object : object - 11 };
    d.role = name();
    d.nodes = r.uv();
    d.chosen = candidate();
    d.top = [];
    for (let i = count('top'); i > 0; --i) d.top.push(candidate());
    d.states = [];
    for (let i = count('state'); i > 0; --i) d.states.push(state());
    out.push(d);
  }
  return out;
}

/// Decodes the (decompressed) body into the replay model of model.js.
export function decodeBody(body) {
  const top = new Reader(body, 0, body.length, 'header');
  const headerLen = top.uv();
  let header;
  try {
    header = JSON.parse(utf8.decode(top.bytes(headerLen)));
  } catch (e) {
    if (e instanceof ReplayError) throw e;
    throw new ReplayError(`header is not JSON: ${e.message}`, top.p);
  }
  if (!header || typeof header !== 'object') throw new ReplayError('header is not a JSON object', 0);
  const n = header.frames;
  if (!Number.isInteger(n) || n < 0) throw new ReplayError('header has no valid "frames" count', 0);
  const modeNames = Array.isArray(header.playmodes) && header.playmodes.length ? header.playmodes : PLAYMODE_NAMES;

  const obj = Array.from({ length: 23 }, () => ({}));
  let cycles = null;
  let playmodes = [];
  let scores = [];
  let messages = [];
  let debug = [];
  let decisions = [];

  while (top.left > 0) {
    const start = top.p;
    const tag = top.u8();
    const object = top.u8();
    const len = top.uv();
    const r = new Reader(body, top.p, top.p, `section ${tag.toString(16).padStart(2, '0')}/${object}`);
    r.end = top.p + len;
    if (r.end > body.length) throw new ReplayError(`${r.what}: length ${len} runs past the end`, start);
    top.p = r.end;
    const perObject = tag >= 0x10 && tag <= 0x19;
    if (perObject && (object > 22 || (object === 0 && tag !== TAG.X && tag !== TAG.Y))) continue; // not ours to read
    switch (tag) {
      case TAG.CYCLES: {
        cycles = new Int32Array(n);
        let c = 0;
        for (let i = 0; i < n; ++i) { c += r.sv(); cycles[i] = c; }
        break;
      }
      case TAG.PLAYMODES: playmodes = readChangeList(r, n, (rr) => rr.u8()); break;
      case TAG.SCORES: scores = readChangeList(r, n, (rr) => [rr.uv(), rr.uv()]); break;
      case TAG.MESSAGES: {
        const readMsg = (rr) => ({ board: rr.uv(), text: rr.string() });
        readMsg.allowSame = true;
        messages = readChangeList(r, n, readMsg).map((e) => ({ frame: e.frame, ...e.value }));
        break;
      }
      case TAG.X: obj[object].x = readPositions(r, n); break;
      case TAG.Y: obj[object].y = readPositions(r, n); break;
      case TAG.BODY: {
        const b = new Int16Array(n);
        let v = 0;
        for (let i = 0; i < n; ++i) { v = wrap(v + r.sv()); b[i] = v; }
        obj[object].body = b;
        break;
      }
      case TAG.NECK: obj[object].neck = new Int8Array(r.bytes(n).slice().buffer); break;
      case TAG.STAMINA: {
        const s = new Int32Array(n);
        let v = 0;
        for (let i = 0; i < n; ++i) { v += r.sv(); s[i] = v; }
        obj[object].stamina = s;
        break;
      }
      case TAG.STATE: obj[object].state = expand(readChangeList(r, n, (rr) => rr.uv()), n, 0, Float64Array); break;
      case TAG.TYPE: obj[object].type = expand(readChangeList(r, n, (rr) => rr.uv()), n, 0, Int32Array); break;
      case TAG.VIEW: obj[object].view = expand(readChangeList(r, n, (rr) => rr.uv()), n, 0, Int32Array); break;
      case TAG.POINT: obj[object].point = expand(readChangeList(r, n, (rr) => {
        const flag = rr.u8();
        return flag === 1 ? { x: rr.sv() / 100, y: rr.sv() / 100 } : null;
      }), n, null); break;
      case TAG.FOCUS: obj[object].focus = expand(readChangeList(r, n, (rr) => rr.uv()), n, 0, Int32Array); break;
      case TAG.DEBUG: debug = readDebug(r); break;
      case TAG.DECISIONS: decisions = readDecisions(r); break;
      default: break; // unknown section: skipped (§6)
    }
  }
  if (n > 0 && !cycles) throw new ReplayError('replay has no CYCLES section', 0);

  const modeIds = expand(playmodes, n, 0, Int32Array);
  const scoreList = expand(scores, n, [0, 0]);
  const zeros = new Int32Array(n);
  const frames = new Array(n);
  const slots = [];
  for (let o = 1; o <= 22; ++o) {
    const d = obj[o];
    slots.push({
      side: o <= 11 ? 'l' : 'r', unum: o <= 11 ? o : o - 11,
      x: d.x || zeros, y: d.y || zeros, body: d.body || zeros, neck: d.neck || zeros,
      stamina: d.stamina || zeros, state: d.state || zeros, type: d.type || zeros, view: d.view || zeros,
      point: d.point || null, focus: d.focus || zeros,
    });
  }
  const ball = obj[0];
  const bx = ball.x || zeros;
  const by = ball.y || zeros;
  const decisionsByFrame = new Map();
  for (const d of decisions) {
    if (!decisionsByFrame.has(d.frame)) decisionsByFrame.set(d.frame, []);
    decisionsByFrame.get(d.frame).push(d);
  }
  const debugByFrame = new Map();
  for (const rec of debug) {
    if (!debugByFrame.has(rec.frame)) debugByFrame.set(rec.frame, []);
    debugByFrame.get(rec.frame).push(rec);
  }
  // Frames are built at once, their 22 players only when first asked for: a full match has
  // ~150 000 player states and the page draws only the few frames it visits.
  const playersOf = (i) => {
    const players = new Array(22);
    for (let k = 0; k < 22; ++k) {
      const s = slots[k];
      const view = s.view[i];
      const focus = s.focus[i];
      players[k] = {
        side: s.side, unum: s.unum, type: s.type[i], state: s.state[i],
        x: s.x[i] / 100, y: s.y[i] / 100, body: s.body[i], neck: s.neck[i],
        viewWidth: view >> 1, viewQuality: view & 1 ? 'h' : 'l',
        stamina: s.stamina[i],
        focus: focus ? { side: focus <= 11 ? 'l' : 'r', unum: focus <= 11 ? focus : focus - 11 } : null,
        point: s.point ? s.point[i] : null,
      };
    }
    return players;
  };
  let stoppage = 0;
  for (let i = 0; i < n; ++i) {
    if (i > 0) stoppage = cycles[i] === cycles[i - 1] ? stoppage + 1 : 0;
    // Ball velocity is not stored; the displacement to the next frame stands in for it.
    const vx = i + 1 < n ? (bx[i + 1] - bx[i]) / 100 : 0;
    const vy = i + 1 < n ? (by[i + 1] - by[i]) / 100 : 0;
    const frame = new Frame(i, playersOf, {
      cycle: cycles[i], stoppage, mode: modeNames[modeIds[i]] ?? String(modeIds[i]), modeId: modeIds[i],
      score: scoreList[i], ball: { x: bx[i] / 100, y: by[i] / 100, vx, vy },
    });
    const dbg = debugByFrame.get(i);
    if (dbg) frame.decision = dbg;
    const dec = decisionsByFrame.get(i);
    if (dec) frame.decisions = dec;
    frames[i] = frame;
  }
  const playerTypes = [];
  if (Array.isArray(header.player_types)) for (const t of header.player_types) if (t && Number.isInteger(t.id)) playerTypes[t.id] = t;
  return {
    header,
    teams: { l: (header.teams && header.teams.l) || '', r: (header.teams && header.teams.r) || '' },
    finalScore: header.final_score || null,
    params: header.params || {},
    playerTypes,
    messages,
    frames,
    hasDecisions: decisions.length > 0,
  };
}
