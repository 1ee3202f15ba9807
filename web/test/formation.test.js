// The formation editor's logic, headless: the triangulation and interpolation against C++'s
// (`gliders formation FILE --grid`) on every formation file of team/formations and of
// helios-base, and the editor's edits (samples, symmetry, roles, undo/redo, constraints).
import { execFileSync } from 'node:child_process';
import { existsSync, readdirSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { canonicalDelaunay, rint } from '../src/formation/delaunay.js';
import { positions } from '../src/formation/interpolate.js';
import { EditorState, fromDocument, round2, toDocument } from '../src/formation/state.js';

const here = dirname(fileURLToPath(import.meta.url));
const repo = resolve(here, '..', '..');
const BIN = process.env.GLIDERS_BIN || join(repo, 'build', 'release', 'gliders');
const FIXTURES = resolve(process.env.GLIDERS_FIXTURES || join(repo, '..', 'shared', 'fixtures'));
const HELIOS = join(dirname(FIXTURES), 'reference', 'helios-base', 'formations-dt');
const TEAM = join(repo, 'team', 'formations');

const confs = (dir) => (existsSync(dir) ? readdirSync(dir).filter((f) => f.endsWith('.conf')).sort().map((f) => join(dir, f)) : []);
const key = (t) => [...t].sort((a, b) => a - b).join(',');

describe('delaunay', () => {
  it('rounds half to even like rint', () => {
    expect([rint(0.5), rint(1.5), rint(-0.5), rint(2.4), rint(-2.6)]).toEqual([0, 2, 0, 2, -3]);
  });
  it('fans a cocircular cell from the site with the largest x, then y', () => {
    const square = [{ x: 0, y: 0 }, { x: 1, y: 0 }, { x: 0, y: 1 }, { x: 1, y: 1 }];
    const tris = canonicalDelaunay(square);
    expect(tris.length).toBe(2);
    for (const t of tris) expect(t).toContain(3);
    const circle = [];
    for (let x = -5; x <= 5; x += 1) for (let y = -5; y <= 5; y += 1) if (x * x + y * y === 25) circle.push({ x, y });
    const fan = canonicalDelaunay(circle);
    expect(fan.length).toBe(10);
    const apex = circle.findIndex((p) => p.x === 5 && p.y === 0);
    for (const t of fan) expect(t).toContain(apex);
  });
  it('keeps the first of repeated sites and gives positive areas', () => {
    const sites = [{ x: 0, y: 0 }, { x: 10, y: 0 }, { x: 0, y: 10 }, { x: 10, y: 0.0001 }, { x: 10, y: 10.2 }];
    const tris = canonicalDelaunay(sites);
    expect(tris.length).toBe(2);
    for (const t of tris) {
      expect(t).not.toContain(3);
      const [a, b, c] = t.map((i) => sites[i]);
      expect((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)).toBeGreaterThan(0);
    }
    expect(canonicalDelaunay([{ x: 0, y: 0 }, { x: 1, y: 1 }, { x: 2, y: 2 }])).toEqual([]);
  });
});

describe('interpolation', () => {
  const players = (dx) => Array.from({ length: 11 }, (_, u) => ({ x: dx, y: u }));
  const samples = [{ ball: { x: 0, y: 0 }, players: players(0) }, { ball: { x: 10, y: 0 }, players: players(10) },
    { ball: { x: 0, y: 10 }, players: players(0).map((p) => ({ x: p.x, y: p.y + 10 })) }];
  const tris = canonicalDelaunay(samples.map((s) => s.ball));
  it('is exact at the samples and blends inside', () => {
    expect(positions(samples, tris, { x: 10, y: 0 })[4]).toEqual({ x: 10, y: 4 });
    const p = positions(samples, tris, { x: 2, y: 3 })[0];
    expect(p.x).toBeCloseTo(2, 12);
    expect(p.y).toBeCloseTo(3, 12);
  });
  it('moves a ball outside onto the nearest triangle', () => {
    const p = positions(samples, tris, { x: 20, y: -5 })[0];
    expect(p.x).toBeCloseTo(10, 12);
    expect(p.y).toBeCloseTo(0, 12);
  });
});

// C++ and JS on the same files: the same triangles and the same positions on a grid of balls.
describe('the same interpolation as C++ Formation::positions', () => {
  const files = [...confs(TEAM), ...confs(HELIOS)];
  const haveBin = existsSync(BIN);
  if (!haveBin && process.env.CI) throw new Error(`${BIN} is missing: build it before the web tests`);
  it.skipIf(!haveBin)(`every file of team/formations and helios-base (${files.length} files)`, () => {
    expect(confs(TEAM).length).toBeGreaterThan(0);
    let compared = 0;
    let worst = 0;
    for (const file of files) {
      const doc = JSON.parse(execFileSync(BIN, ['formation', file, '--grid'], { maxBuffer: 64 << 20 }).toString());
      const f = fromDocument(doc);
      const triangles = f.method === 'Static' ? [] : canonicalDelaunay(f.samples.map((s) => s.ball));
      expect(triangles.map(key).sort(), file).toEqual(doc.triangles.map(key).sort());
      expect(doc.positions.length).toBeGreaterThan(1000);
      for (const g of doc.positions) {
        const js = positions(f.samples, triangles, { x: g.ball[0], y: g.ball[1] });
        for (let u = 0; u < 11; u += 1) {
          const d = Math.max(Math.abs(js[u].x - g.players[u][0]), Math.abs(js[u].y - g.players[u][1]));
          worst = Math.max(worst, d);
          if (d > 1e-9) throw new Error(`${file}: ball ${g.ball} player ${u + 1}: JS ${js[u].x},${js[u].y} C++ ${g.players[u]}`);
        }
        compared += 1;
      }
    }
    expect(compared).toBeGreaterThan(files.length * 1000);
    expect(worst).toBeLessThan(1e-9);
  }, 120000);
});

function sampleDoc() {
  const roles = Array.from({ length: 11 }, (_, i) => ({ number: i + 1, name: `R${i + 1}`, type: i === 0 ? 'G' : 'DF', side: 'C', pair: 0, symmetry: 0 }));
  roles[1].pair = 3; roles[2].pair = 2; roles[1].symmetry = -1; roles[2].symmetry = 2; roles[1].side = 'L'; roles[2].side = 'R';
  const arrangement = (bx, by) => Array.from({ length: 11 }, (_, u) => [bx / 2 - 20 + u, by / 2 + (u - 5) * 3]);
  const balls = [[-30, -20], [30, -20], [30, 20], [-30, 20], [0, 0]];
  return { format: 'csv', method: 'DelaunayTriangulation', version: null, marker: '', setplay_marker: '', roles,
    samples: balls.map(([x, y]) => ({ ball: [x, y], players: arrangement(x, y) })) };
}

describe('editor state', () => {
  it('selects a sample when the ball is dropped on it and interpolates elsewhere', () => {
    const s = new EditorState(fromDocument(sampleDoc()));
    expect(s.setBall({ x: 29.8, y: -20.1 })).toBe(1);
    expect(s.current[4]).toEqual(s.samples[1].players[4]);
    expect(s.setBall({ x: 5, y: 5 })).toBe(-1);
    expect(s.current).toEqual(s.interpolate({ x: 5, y: 5 }));
  });
  it('adds, inserts, replaces and deletes samples, with undo and redo', () => {
    const s = new EditorState(fromDocument(sampleDoc()));
    s.setBall({ x: 10, y: 5 });
    s.movePlayer(7, { x: 1.234, y: 2.345 });
    expect(s.current[6]).toEqual({ x: 1.23, y: 2.35 });
    expect(s.addSample()).toBe(true);
    expect(s.samples.length).toBe(6);
    expect(s.samples[5].players[6]).toEqual({ x: 1.23, y: 2.35 });
    expect(s.addSample()).toBe(false); // same ball twice
    s.setBall({ x: -10, y: 5 });
    expect(s.insertSample(0)).toBe(true);
    expect(s.samples[0].ball).toEqual({ x: -10, y: 5 });
    s.setBall({ x: 12, y: 12 });
    expect(s.replaceSample(0)).toBe(true);
    expect(s.samples[0].ball).toEqual({ x: 12, y: 12 });
    expect(s.deleteSample(0)).toBe(true);
    expect(s.samples.length).toBe(6);
    expect(s.undo()).toBe(true);
    expect(s.samples[0].ball).toEqual({ x: 12, y: 12 });
    expect(s.undo()).toBe(true);
    expect(s.samples[0].ball).toEqual({ x: -10, y: 5 });
    expect(s.redo()).toBe(true);
    expect(s.samples[0].ball).toEqual({ x: 12, y: 12 });
    while (s.undo());
    expect(s.samples.length).toBe(5);
    expect(toDocument(s.f).samples).toEqual(sampleDoc().samples);
  });
  it('dragging a player of the selected sample changes that sample and the interpolation', () => {
    const s = new EditorState(fromDocument(sampleDoc()));
    s.select(4);
    s.movePlayer(5, { x: -3, y: 4 });
    expect(s.samples[4].players[4]).toEqual({ x: -3, y: 4 });
    expect(s.interpolate({ x: 0, y: 0 })[4]).toEqual({ x: -3, y: 4 });
  });
  it('symmetric mode mirrors pairs on the centre line and the mirrored sample elsewhere', () => {
    const s = new EditorState(fromDocument(sampleDoc()));
    s.symmetric = true;
    s.select(4); // ball (0, 0)
    s.movePlayer(2, { x: -10, y: -6 });
    expect(s.samples[4].players[2]).toEqual({ x: -10, y: 6 });
    s.select(1); // ball (30, -20); its mirror is sample 2 at (30, 20)
    s.movePlayer(2, { x: 5, y: -7 });
    expect(s.samples[2].players[2]).toEqual({ x: 5, y: 7 }); // player 2's mirror is player 3
    expect(s.samples[2].players[5]).toEqual({ x: s.samples[1].players[5].x, y: round2(-s.samples[1].players[5].y) });
    s.setBall({ x: 20, y: -10 });
    s.addSample();
    expect(s.samples.findIndex((p) => p.ball.x === 20 && p.ball.y === 10)).toBeGreaterThan(0);
  });
  it('keeps pairs on both partners and the form\'s symmetry numbers', () => {
    const s = new EditorState(fromDocument(sampleDoc()));
    expect(s.setRole(4, { pair: 5 })).toBe(true);
    expect(s.roles[4].pair).toBe(4);
    expect([s.roles[3].symmetry, s.roles[4].symmetry]).toEqual([-1, 4]);
    expect([s.roles[3].side, s.roles[4].side]).toEqual(['L', 'R']);
    expect(s.setRole(2, { pair: 4 })).toBe(true); // 2 leaves 3, 4 leaves 5
    expect([s.roles[2].pair, s.roles[4].pair, s.roles[1].pair, s.roles[3].pair]).toEqual([0, 0, 4, 2]);
    expect(s.setRole(6, { name: 'two words' })).toBe(false);
    expect(s.setRole(6, { type: 'XX' })).toBe(false);
  });
  it('reports players that would cross inside a triangle', () => {
    const s = new EditorState(fromDocument(sampleDoc()));
    expect(s.violations()).toEqual([]);
    s.select(0);
    const p3 = s.samples[0].players[2];
    // Elsewhere player 2 stands 1 m left and 3 m above player 3; here the other way round:
    // half-way between the samples the two would stand on one spot.
    s.movePlayer(2, { x: p3.x + 1, y: p3.y + 3 });
    const v = s.violations();
    expect(v.some((e) => e.a === 2 && e.b === 3)).toBe(true);
    expect(v.every((e) => s.triangles[e.tri].includes(0))).toBe(true);
    s.undo();
    s.select(0);
    s.movePlayer(2, { x: p3.x + 1, y: p3.y + 2.9 }); // passes beside it: no meeting
    expect(s.violations().some((e) => e.a === 2 && e.b === 3)).toBe(false);
  });
});

describe('from the log player', () => {
  it('sends the frame in the team frame of the chosen side', async () => {
    const { editorUrl, teamFrame } = await import('../src/formation/link.js');
    expect(teamFrame({ x: 3, y: -4 }, 'r')).toEqual({ x: -3, y: 4 });
    const players = [];
    for (const side of ['l', 'r']) for (let u = 11; u >= 1; u -= 1) players.push({ side, unum: u, x: u, y: side === 'l' ? 1 : 2 });
    const url = new URL(editorUrl({ ball: { x: 10.123, y: -5 }, players }, 'r', { root: 'team', path: 'normal.conf' }), 'http://h/');
    expect(url.pathname).toBe('/formation');
    expect(url.searchParams.get('ball')).toBe('-10.12,5');
    expect(url.searchParams.get('actual').split(';')[0]).toBe('-1,-2');
    expect(url.searchParams.get('actual').split(';').length).toBe(11);
    expect(url.searchParams.get('path')).toBe('normal.conf');
  });
});
