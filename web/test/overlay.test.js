// The decision overlay, headless: section 0x41 decoded onto frames, and which items the
// overlay model draws for a frame (arrows, state markers, candidates coloured by rating).
import { describe, expect, it } from 'vitest';
import { decodeReplay } from '../src/decoder.js';
import { Camera, ReplayModel } from '../src/model.js';
import { Renderer } from '../src/render.js';
import { decisionOverlay, describeDecision, ratingColor } from '../src/overlay.js';
import { encodeReplay, sv, syntheticFrames, uv } from './encode.js';

/// Section 0x41 written from docs/replay-format.md §5.1 (names in first-use order).
export function encodeDecisions(records) {
  const names = [];
  const idx = (n) => { let k = names.indexOf(n); if (k < 0) { names.push(n); k = names.length - 1; } return k; };
  const recs = [];
  const state = (s) => { uv(recs, idx(s.tactic)); sv(recs, Math.round(s.x * 100)); sv(recs, Math.round(s.y * 100)); sv(recs, Math.round((s.value || 0) * 1000)); };
  const cand = (c) => {
    uv(recs, idx(c.kind)); sv(recs, Math.round(c.x * 100)); sv(recs, Math.round(c.y * 100)); sv(recs, Math.round(c.rating * 1000));
    uv(recs, c.receiver || 0); uv(recs, c.depth ?? 1); state(c.state);
  };
  let prev = 0;
  for (const d of records) {
    uv(recs, d.frame - prev);
    prev = d.frame;
    recs.push(d.object);
    uv(recs, idx(d.role));
    uv(recs, d.nodes || 0);
    cand(d.chosen);
    uv(recs, d.top.length);
    d.top.forEach(cand);
    uv(recs, d.states.length);
    d.states.forEach(state);
  }
  const p = [];
  uv(p, names.length);
  for (const n of names) { const b = Buffer.from(n, 'utf8'); uv(p, b.length); for (const x of b) p.push(x); }
  uv(p, records.length);
  return p.concat(recs);
}

const goal = { tactic: 'goal', x: 52.5, y: 0, value: 0 };
const open = { tactic: 'open_space', x: 20, y: -5, value: 0.75 };
function holder(frame, object = 2) {
  const pass = { kind: 'pass', x: 18, y: -4, rating: 1.5, receiver: 3, depth: 1, state: open };
  const dribble = { kind: 'dribble', x: 5, y: 0, rating: 4.5, receiver: 0, depth: 2, state: goal };
  return { frame, object, role: 'holder', nodes: 321, chosen: pass, top: [pass, dribble], states: [open, goal] };
}
function position(frame, object) {
  const home = { tactic: 'home', x: -10, y: 10, value: 0 };
  return { frame, object, role: 'position', nodes: 0, chosen: { kind: 'home', x: -10, y: 10, rating: 0.25, receiver: 0, depth: 1, state: home }, top: [], states: [home] };
}

async function replayWith(records) {
  return decodeReplay(encodeReplay({ frames: syntheticFrames(10), extra: [[0x41, 255, encodeDecisions(records)]] }));
}

describe('decoder: section 0x41', () => {
  it('puts the decisions on their frames with sides, metres and ratings', async () => {
    const r = await replayWith([holder(2), position(2, 14), position(5, 3)]);
    expect(r.hasDecisions).toBe(true);
    expect(r.frames[2].decisions.map((d) => [d.side, d.unum, d.role])).toEqual([['l', 2, 'holder'], ['r', 3, 'position']]);
    const d = r.frames[2].decisions[0];
    expect(d.nodes).toBe(321);
    expect(d.chosen).toEqual({ kind: 'pass', x: 18, y: -4, rating: 1.5, receiver: 3, depth: 1, state: open });
    expect(d.top[1].depth).toBe(2);
    expect(d.states.map((s) => s.tactic)).toEqual(['open_space', 'goal']);
    expect(r.frames[5].decisions).toHaveLength(1);
    expect(r.frames[3].decisions).toBeUndefined();
  });

  it('a replay without the section has no decisions', async () => {
    const r = await decodeReplay(encodeReplay({ frames: syntheticFrames(4) }));
    expect(r.hasDecisions).toBe(false);
    expect(r.frames.every((f) => f.decisions === undefined)).toBe(true);
  });

  it('rejects a name index outside the table and a count beyond the section', async () => {
    const p = [];
    uv(p, 0); // no names
    uv(p, 1); // one record
    uv(p, 0); p.push(1); uv(p, 5); // role index 5: not in the table
    await expect(decodeReplay(encodeReplay({ frames: syntheticFrames(3), extra: [[0x41, 255, p]] }))).rejects.toThrow(/name index 5/);
    const q = [];
    uv(q, 0);
    uv(q, 1000); // 1000 records in a 3-byte section
    await expect(decodeReplay(encodeReplay({ frames: syntheticFrames(3), extra: [[0x41, 255, q]] }))).rejects.toThrow(/record count 1000/);
  });
});

describe('overlay model', () => {
  it('draws every chosen target, and the holder in detail', async () => {
    const r = await replayWith([holder(2), position(2, 14)]);
    const items = decisionOverlay(r.frames[2]);
    const arrows = items.filter((it) => it.type === 'arrow');
    expect(arrows).toHaveLength(2);
    const p2 = r.frames[2].players[1];
    expect(arrows[0]).toMatchObject({ x1: p2.x, y1: p2.y, x2: 18, y2: -4 });
    expect(items.filter((it) => it.type === 'marker').map((it) => it.label)).toEqual(['open_space', 'home']);
    // Holder in detail: two candidate lines, green for the best and red for the worst.
    const lines = items.filter((it) => it.type === 'line');
    expect(lines.map((l) => l.label)).toEqual(['pass 1.50', 'dribble 4.50']);
    expect(lines[0].color).toBe(ratingColor(0, 0, 1));
    expect(lines[1].color).toBe(ratingColor(1, 0, 1));
    // The chosen state (open_space) has its marker; the other state on offer is hollow.
    expect(items.filter((it) => it.type === 'offer').map((it) => it.label)).toEqual(['goal']);
    expect(items.filter((it) => it.type === 'text').map((it) => it.text)).toEqual(['l2 holder: pass→3 open_space r=1.50 (321 nodes)']);
  });

  it('with a player selected shows only that player, in detail', async () => {
    const r = await replayWith([holder(2), position(2, 14)]);
    const items = decisionOverlay(r.frames[2], { selected: { side: 'r', unum: 3 } });
    expect(items.filter((it) => it.type === 'arrow')).toHaveLength(1);
    expect(items.find((it) => it.type === 'text').text).toBe(describeDecision(r.frames[2].decisions[1]));
    expect(items.filter((it) => it.type === 'offer')).toEqual([]); // its only state is the chosen one
    // Selecting a player without a record shows everybody as before.
    expect(decisionOverlay(r.frames[2], { selected: { side: 'l', unum: 9 } })).toEqual(decisionOverlay(r.frames[2]));
  });

  it('frames without decisions draw nothing; maxTop limits the candidates', async () => {
    const r = await replayWith([holder(2)]);
    expect(decisionOverlay(r.frames[1])).toEqual([]);
    expect(decisionOverlay(null)).toEqual([]);
    expect(decisionOverlay(r.frames[2], { maxTop: 1 }).filter((it) => it.type === 'line')).toHaveLength(1);
    expect(decisionOverlay(r.frames[2], { details: 'none' }).filter((it) => it.type === 'line')).toHaveLength(0);
  });

  it('a record without a chosen action draws no arrow', async () => {
    const empty = holder(2);
    empty.chosen = { ...empty.chosen, kind: '' };
    const r = await replayWith([empty]);
    const items = decisionOverlay(r.frames[2]);
    expect(items.filter((it) => it.type === 'arrow' || it.type === 'marker')).toEqual([]);
    expect(items.filter((it) => it.type === 'line')).toHaveLength(2);
  });

  it('rating colours run from green (best) to red (worst)', () => {
    expect(ratingColor(1, 1, 5)).toBe('hsl(120,90%,50%)');
    expect(ratingColor(5, 1, 5)).toBe('hsl(0,90%,50%)');
    expect(ratingColor(3, 1, 5)).toBe('hsl(60,90%,50%)');
    expect(ratingColor(NaN, 1, 5)).toBe('hsl(120,90%,50%)');
    expect(ratingColor(2, 2, 2)).toBe('hsl(120,90%,50%)');
  });

  it('the model passes decisions through interpolation and the renderer strokes them', async () => {
    const r = await replayWith([holder(2)]);
    const model = new ReplayModel(r);
    model.seek(2);
    const state = model.current();
    expect(state.decisions).toHaveLength(1);
    const calls = [];
    const ctx = new Proxy({}, {
      get(t, prop) {
        if (prop in t) return t[prop];
        if (prop === 'measureText') return (s) => ({ width: 6 * String(s).length });
        return (...args) => { calls.push([prop, ...args]); };
      },
      set(t, prop, v) { t[prop] = v; return true; },
    });
    const canvas = { width: 0, height: 0, getContext: () => ctx };
    const renderer = new Renderer(canvas, new Camera());
    renderer.fit(800, 520, 1);
    renderer.draw(state, model);
    expect(renderer.overlayItems.filter((it) => it.type === 'arrow')).toHaveLength(1);
    expect(calls.some((c) => c[0] === 'fillText' && String(c[1]).startsWith('l2 holder'))).toBe(true);
    renderer.options.decision = false;
    renderer.draw(state, model);
    expect(renderer.overlayItems).toEqual([]);
  });
});
