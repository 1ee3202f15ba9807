import { describe, expect, it } from 'vitest';
import { gzipSync } from 'node:zlib';
import { decodeBody, decodeReplay, readPrefix, ReplayError } from '../src/decoder.js';
import { encodeReplay, sv, syntheticFrames, uv } from './encode.js';

// The worked example of docs/replay-format.md §7, byte for byte.
const EXAMPLE_HEX = `
4c 7b 22 66 6f 72 6d 61 74 22 3a 22 67 6c 69 64
65 72 73 2d 72 65 70 6c 61 79 22 2c 22 76 65 72
73 69 6f 6e 22 3a 31 2c 22 66 72 61 6d 65 73 22
3a 32 2c 22 74 65 61 6d 73 22 3a 7b 22 6c 22 3a
22 41 22 2c 22 72 22 3a 22 42 22 7d 7d 01 ff 02
02 02 02 ff 05 02 00 04 01 03 03 ff 04 01 00 00
00 10 00 02 00 64 11 00 02 00 31 10 01 03 f1 4c
17 11 01 02 1c 10 12 01 03 aa 02 02 13 01 02 a6
a6 14 01 03 80 7d 07 15 01 03 01 00 09 16 01 03
01 00 00 17 01 04 01 00 e9 02`;
const exampleBody = () => Uint8Array.from(EXAMPLE_HEX.trim().split(/\s+/).map((h) => parseInt(h, 16)));

function fileOf(body, compression = 1) {
  const payload = compression ? gzipSync(body) : body;
  const f = new Uint8Array(8 + payload.length);
  f.set([0x47, 0x4c, 0x52, 0x50, 1, compression, 0, 0]);
  f.set(payload, 8);
  return f;
}

describe('decoder: the worked example of the format document', () => {
  it('has 154 body bytes', () => expect(exampleBody().length).toBe(154));

  it('decodes every value the document lists', async () => {
    const r = await decodeReplay(fileOf(exampleBody()));
    expect(r.teams).toEqual({ l: 'A', r: 'B' });
    expect(r.frames).toHaveLength(2);
    const [f0, f1] = r.frames;
    expect([f0.cycle, f1.cycle]).toEqual([1, 2]);
    expect([f0.stoppage, f1.stoppage]).toEqual([0, 0]);
    expect([f0.mode, f1.mode]).toEqual(['kick_off_l', 'play_on']);
    expect(f0.score).toEqual([0, 0]);
    expect([f0.ball.x, f0.ball.y, f1.ball.x, f1.ball.y]).toEqual([0, 0, 0.5, -0.25]);
    const a = f0.players[0];
    const b = f1.players[0];
    expect([a.x, a.y, b.x, b.y]).toEqual([-49.21, 0.14, -49.33, 0.22]);
    expect([a.body, b.body]).toEqual([149, 150]);
    expect([a.neck, b.neck]).toEqual([-90, -90]);
    expect([a.stamina, b.stamina]).toEqual([8000, 7996]);
    expect([a.state, b.state]).toEqual([9, 9]);
    expect([a.viewWidth, a.viewQuality]).toEqual([180, 'h']);
    expect([a.side, a.unum, a.type]).toEqual(['l', 1, 0]);
    // The 21 players without sections are not connected.
    expect(f0.players.slice(1).every((p) => p.state === 0)).toBe(true);
    expect(f0.players[11]).toMatchObject({ side: 'r', unum: 1 });
  });

  it('reads an uncompressed body too', async () => {
    const r = await decodeReplay(fileOf(exampleBody(), 0));
    expect(r.frames[1].players[0].x).toBe(-49.33);
  });
});

describe('decoder: round trip through an independent encoder', () => {
  const frames = syntheticFrames(40, { goalAt: 20, kickOffs: [0, 25] });
  it('restores positions (cm), angles, stamina, modes, scores and stoppages', async () => {
    const r = await decodeReplay(encodeReplay({ frames, teams: { l: 'Left FC', r: 'Right ∆' } }));
    expect(r.teams.r).toBe('Right ∆');
    expect(r.frames).toHaveLength(40);
    for (let i = 0; i < 40; ++i) {
      const want = frames[i];
      const got = r.frames[i];
      expect(got.cycle).toBe(want.cycle);
      expect(got.ball.x).toBeCloseTo(want.ball.x, 2);
      expect(got.ball.y).toBeCloseTo(want.ball.y, 2);
      expect(got.score).toEqual(want.score);
      for (let k = 0; k < 22; ++k) {
        const p = want.players[k];
        const q = got.players[k];
        if (!p.state) { expect(q.state).toBe(0); continue; }
        expect(Math.abs(q.x - p.x)).toBeLessThanOrEqual(0.005 + 1e-9);
        expect(Math.abs(q.y - p.y)).toBeLessThanOrEqual(0.005 + 1e-9);
        expect(q.body).toBe(Math.round(p.body) === 180 ? -180 : Math.round(p.body));
        expect(q.neck).toBe(p.neck);
        expect(q.stamina).toBe(Math.round(p.stamina));
        expect(q.state).toBe(p.state);
        expect(q.type).toBe(p.type);
      }
    }
    expect(r.frames[20].mode).toBe('goal_l');
    expect(r.frames.slice(20, 25).map((f) => f.stoppage)).toEqual([0, 1, 2, 3, 4]);
    expect(r.frames[25].stoppage).toBe(0);
    expect(r.frames[25].mode).toBe('kick_off_l');
  });

  it('skips unknown sections and reads the decision overlay', async () => {
    const extra = [[0x7f, 255, [1, 2, 3, 4, 5]], [0x90, 3, [0xff, 0xff]]];
    const debug = [
      { frame: 2, object: 1, kind: 2, colour: 0x00ff00, x: 100, y: -200, x2: 500, y2: -250 },
      { frame: 2, object: 255, kind: 5, colour: 0xff0000, text: 'role: CB' },
      { frame: 5, object: 2, kind: 3, colour: 0x0000ff, x: 0, y: 0, r: 150 },
      { frame: 5, object: 2, kind: 4, colour: 0x123456, x: -300, y: 10, text: 'go' },
      { frame: 6, object: 2, kind: 99, colour: 0, raw: [1, 2] }, // unknown kind: reading stops
      { frame: 7, object: 2, kind: 1, colour: 0, x: 1, y: 1 },
    ];
    const r = await decodeReplay(encodeReplay({ frames: syntheticFrames(10), extra, debug }));
    expect(r.frames).toHaveLength(10);
    expect(r.frames[2].decision).toEqual([
      { frame: 2, object: 1, kind: 2, color: '#00ff00', x: 1, y: -2, x2: 5, y2: -2.5 },
      { frame: 2, object: 255, kind: 5, color: '#ff0000', text: 'role: CB' },
    ]);
    expect(r.frames[5].decision.map((d) => d.kind)).toEqual([3, 4]);
    expect(r.frames[5].decision[0].radius).toBe(1.5);
    expect(r.frames[6].decision).toBeUndefined();
    expect(r.frames[7].decision).toBeUndefined();
    expect(r.frames[3].decision).toBeUndefined();
  });

  it('keeps header params and player types', async () => {
    const r = await decodeReplay(encodeReplay({
      frames: syntheticFrames(3), params: { ball_size: 0.1 },
      playerTypes: [{ id: 0, player_size: 0.3 }, { id: 1, player_size: 0.35, kickable_margin: 0.8 }],
    }));
    expect(r.params.ball_size).toBe(0.1);
    expect(r.playerTypes[1].kickable_margin).toBe(0.8);
  });
});

describe('decoder: bad input', () => {
  it('rejects a wrong magic, version or compression', () => {
    expect(() => readPrefix(new Uint8Array([1, 2, 3]))).toThrow(ReplayError);
    expect(() => readPrefix(Uint8Array.from([0x47, 0x4c, 0x52, 0x51, 1, 1, 0, 0]))).toThrow(/magic/);
    expect(() => readPrefix(Uint8Array.from([0x47, 0x4c, 0x52, 0x50, 2, 1, 0, 0]))).toThrow(/version 2/);
    expect(() => readPrefix(Uint8Array.from([0x47, 0x4c, 0x52, 0x50, 1, 7, 0, 0]))).toThrow(/compression/);
  });

  it('rejects a body that is not gzip', async () => {
    const f = Uint8Array.from([0x47, 0x4c, 0x52, 0x50, 1, 1, 0, 0, 1, 2, 3, 4, 5]);
    await expect(decodeReplay(f)).rejects.toThrow(/gzip/);
  });

  it('reports truncation with an offset instead of crashing', () => {
    const body = exampleBody();
    for (const cut of [1, 40, 77, 80, 100, 153]) {
      let err = null;
      try { decodeBody(body.subarray(0, cut)); } catch (e) { err = e; }
      // Cutting right after a whole section would be valid only past CYCLES (then it is a
      // replay with fewer sections); every cut here is inside a section or the header.
      expect(err, `cut at ${cut}`).toBeInstanceOf(ReplayError);
    }
  });

  it('rejects a known section whose payload is too short', () => {
    const b = [];
    const hdr = Buffer.from(JSON.stringify({ frames: 3 }));
    uv(b, hdr.length);
    b.push(...hdr);
    b.push(0x01, 0xff, 2); // CYCLES with 2 bytes for 3 frames
    sv(b, 1); sv(b, 1);
    expect(() => decodeBody(Uint8Array.from(b))).toThrow(/truncated/);
  });

  it('requires a frame count and a CYCLES section', () => {
    const mk = (obj) => {
      const b = [];
      const hdr = Buffer.from(JSON.stringify(obj));
      uv(b, hdr.length);
      b.push(...hdr);
      return Uint8Array.from(b);
    };
    expect(() => decodeBody(mk({ frames: -1 }))).toThrow(/frames/);
    expect(() => decodeBody(mk({ frames: 2 }))).toThrow(/CYCLES/);
    expect(decodeBody(mk({ frames: 0 })).frames).toEqual([]);
  });
});
