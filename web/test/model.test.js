import { describe, expect, it } from 'vitest';
import { Camera, FRAME_MS, ReplayModel, SPEEDS, buildJumpIndex, formatGameTime, interpolateFrame, offsideLines } from '../src/model.js';
import { lerpAngle, normAngle } from '../src/field.js';

const player = (side, unum, x, y, extra = {}) => ({ side, unum, type: 0, state: 1, x, y, body: 0, neck: 0, viewWidth: 120, viewQuality: 'h', stamina: 8000, ...extra });
const absent = (side, unum) => player(side, unum, 0, 0, { state: 0 });

function frame(cycle, { mode = 'play_on', score = [0, 0], ball = { x: 0, y: 0, vx: 0, vy: 0 }, players, stoppage = 0 } = {}) {
  const ps = players || [...Array.from({ length: 11 }, (_, i) => absent('l', i + 1)), ...Array.from({ length: 11 }, (_, i) => absent('r', i + 1))];
  return { cycle, stoppage, mode, score, ball, players: ps };
}

/// A replay: kick-off, play, goal at index 10 (5 stoppage frames), kick-off, play, goal_r at 30.
function game() {
  const frames = [];
  let cycle = 1;
  for (let i = 0; i < 40; ++i) {
    let mode = 'play_on';
    let score = [0, 0];
    if (i === 0) mode = 'kick_off_l';
    if (i >= 10) score = [1, 0];
    if (i >= 10 && i < 15) mode = 'goal_l';
    if (i === 15) mode = 'kick_off_r';
    if (i >= 30) score = [1, 1];
    if (i >= 30 && i < 33) mode = 'goal_r';
    const stoppage = (i > 10 && i < 15) ? i - 10 : (i > 30 && i < 33 ? i - 30 : 0);
    if (i > 0 && stoppage === 0) cycle += 1;
    frames.push(frame(cycle, { mode, score, stoppage, ball: { x: i, y: -i / 2, vx: 1, vy: -0.5 } }));
  }
  return { teams: { l: 'Lions', r: 'Reds' }, frames };
}

describe('angles', () => {
  it('normalises to [-180, 180)', () => {
    expect(normAngle(180)).toBe(-180);
    expect(normAngle(-180)).toBe(-180);
    expect(normAngle(190)).toBe(-170);
    expect(normAngle(-725)).toBe(-5);
  });
  it('interpolates along the shorter arc', () => {
    expect(lerpAngle(170, -170, 0.5)).toBe(-180);
    expect(lerpAngle(-170, 170, 0.25)).toBeCloseTo(-175);
    expect(lerpAngle(10, 50, 0.5)).toBeCloseTo(30);
  });
});

describe('jump index', () => {
  it('finds goals, kick-offs and mode changes', () => {
    const j = buildJumpIndex(game().frames);
    expect(j.goals).toEqual([{ index: 10, side: 'l' }, { index: 30, side: 'r' }]);
    expect(j.kickOffs).toEqual([0, 15]);
    expect(j.modeChanges).toEqual([0, 1, 10, 15, 16, 30, 33]);
  });
  it('counts a score change without a goal mode', () => {
    const frames = game().frames.map((f) => ({ ...f, mode: 'play_on' }));
    const j = buildJumpIndex(frames);
    expect(j.goals.map((g) => g.index)).toEqual([10, 30]);
    expect(j.goals.map((g) => g.side)).toEqual(['l', 'r']);
  });
});

describe('offside lines', () => {
  const base = () => [...Array.from({ length: 11 }, (_, i) => absent('l', i + 1)), ...Array.from({ length: 11 }, (_, i) => absent('r', i + 1))];
  it('uses the second-last defender, the ball, and never the own half', () => {
    const ps = base();
    ps[0] = player('l', 1, -50, 0);
    ps[1] = player('l', 2, -30, 5);
    ps[2] = player('l', 3, -20, 5);
    ps[11] = player('r', 1, 50, 0);
    ps[12] = player('r', 2, 30, 0);
    ps[13] = player('r', 3, 25, 0);
    expect(offsideLines(frame(1, { players: ps, ball: { x: 0, y: 0 } }))).toEqual({ l: 30, r: -30 });
    // Ball beyond the second-last defender moves the line to the ball.
    expect(offsideLines(frame(1, { players: ps, ball: { x: 40, y: 0 } })).l).toBe(40);
    expect(offsideLines(frame(1, { players: ps, ball: { x: -45, y: 0 } })).r).toBe(-45);
  });
  it('floors the line at the halfway line and ignores absent players', () => {
    const ps = base();
    ps[11] = player('r', 1, 50, 0);
    ps[12] = player('r', 2, -10, 0);
    ps[13] = player('r', 3, 44, 0, { state: 0 });
    ps[0] = player('l', 1, -50, 0);
    expect(offsideLines(frame(1, { players: ps, ball: { x: -3, y: 0 } }))).toEqual({ l: 0, r: -3 });
  });
});

describe('interpolation', () => {
  const a = frame(1, { ball: { x: 0, y: 0, vx: 0, vy: 0 }, players: [player('l', 1, 0, 0, { body: 170, neck: -80 }), player('l', 2, 0, 0)] });
  const b = frame(2, { ball: { x: 2, y: -1, vx: 0, vy: 0 }, players: [player('l', 1, 1, 0.5, { body: -170, neck: 80 }), player('l', 2, 10, 0)] });
  it('moves positions linearly and turns along the shorter arc', () => {
    const m = interpolateFrame(a, b, 0.25);
    expect(m.ball.x).toBeCloseTo(0.5);
    expect(m.ball.y).toBeCloseTo(-0.25);
    expect(m.players[0].x).toBeCloseTo(0.25);
    expect(m.players[0].body).toBeCloseTo(175);
    expect(m.players[0].neck).toBeCloseTo(-40);
    expect(m.cycle).toBe(1);
  });
  it('does not slide an object that was placed (jump)', () => {
    expect(interpolateFrame(a, b, 0.4).players[1].x).toBe(0);
    expect(interpolateFrame(a, b, 0.6).players[1].x).toBe(10);
    const far = frame(2, { ball: { x: 30, y: 0 }, players: b.players });
    expect(interpolateFrame(a, far, 0.3).ball.x).toBe(0);
  });
  it('returns the frame itself at f = 0', () => {
    expect(interpolateFrame(a, b, 0)).toBe(a);
  });
});

describe('ReplayModel clock', () => {
  it('refuses an empty replay', () => {
    expect(() => new ReplayModel({ frames: [] })).toThrow();
  });
  it('plays at 10 frames per second times the speed and stops at the end', () => {
    const m = new ReplayModel(game());
    expect(m.speed).toBe(1);
    m.tick(500);
    expect(m.t).toBe(0); // paused: the clock does not run
    m.play();
    m.tick(FRAME_MS * 2.5);
    expect(m.t).toBeCloseTo(2.5);
    expect(m.index).toBe(2);
    m.pause();
    expect(m.t).toBe(2); // paused on a whole frame
    m.play();
    m.tick(FRAME_MS * 0.5);
    m.faster();
    expect(m.speed).toBe(2);
    m.tick(FRAME_MS);
    expect(m.t).toBeCloseTo(4.5);
    m.tick(1e6);
    expect(m.t).toBe(m.last);
    expect(m.playing).toBe(false);
    m.play(); // at the end, play starts again from the beginning
    expect(m.t).toBe(0);
  });
  it('clamps speed, seek and steps', () => {
    const m = new ReplayModel(game());
    for (let k = 0; k < 20; ++k) m.faster();
    expect(m.speed).toBe(SPEEDS[SPEEDS.length - 1]);
    for (let k = 0; k < 20; ++k) m.slower();
    expect(m.speed).toBe(SPEEDS[0]);
    m.seek(-5);
    expect(m.t).toBe(0);
    m.seek(1e9);
    expect(m.t).toBe(39);
    m.seek(NaN);
    expect(m.t).toBe(0);
    m.seek(3.6);
    m.step(1);
    expect(m.t).toBe(4);
    m.seek(3.6);
    m.step(-1);
    expect(m.t).toBe(3);
    m.play();
    m.step(1);
    expect(m.playing).toBe(false);
  });
  it('interpolates the current state between frames', () => {
    const m = new ReplayModel(game());
    m.seek(2.5);
    expect(m.current().ball.x).toBeCloseTo(2.5);
    m.interpolate = false;
    expect(m.current().ball.x).toBe(2);
  });
  it('notifies listeners', () => {
    const m = new ReplayModel(game());
    const seen = [];
    m.onChange((what) => seen.push(what));
    m.seek(3);
    m.play();
    m.tick(10);
    m.pause();
    expect(seen).toEqual(['seek', 'play', 'tick', 'pause']);
  });
});

describe('ReplayModel jumps and lookups', () => {
  it('jumps to goals (a few seconds early), kick-offs and mode changes', () => {
    const m = new ReplayModel(game());
    expect(m.jump('kickOffs', 1)).toBe(true);
    expect(m.index).toBe(15);
    expect(m.jump('kickOffs', 1)).toBe(false);
    expect(m.jump('kickOffs', -1)).toBe(true);
    expect(m.index).toBe(0);
    m.seek(5);
    expect(m.jump('modeChanges', 1)).toBe(true);
    expect(m.index).toBe(10);
    m.goalLead = 3;
    m.seek(0);
    expect(m.jump('goals', 1)).toBe(true);
    expect(m.index).toBe(7);
    expect(m.jump('goals', 1)).toBe(true);
    expect(m.index).toBe(27);
    expect(m.jump('goals', 1)).toBe(false);
    m.seek(39);
    expect(m.jump('goals', -1)).toBe(true);
    expect(m.index).toBe(27);
    expect(m.jump('goals', -1)).toBe(true);
    expect(m.index).toBe(7);
  });
  it('finds frames by cycle and stoppage', () => {
    const m = new ReplayModel(game());
    expect(m.indexOfCycle(1)).toBe(0);
    const goalCycle = m.frames[10].cycle;
    expect(m.indexOfCycle(goalCycle)).toBe(10);
    expect(m.indexOfCycle(goalCycle, 3)).toBe(13);
    expect(m.indexOfCycle(goalCycle + 1)).toBe(15);
    expect(m.indexOfCycle(9999)).toBe(-1);
    expect(m.seekCycle(goalCycle, 2)).toBe(12);
    expect(m.index).toBe(12);
  });
  it('gives the score board and the ball trail', () => {
    const m = new ReplayModel(game());
    m.seek(12);
    expect(m.scoreboard()).toMatchObject({ left: 'Lions', right: 'Reds', scoreL: 1, scoreR: 0, mode: 'goal_l', stoppage: 2 });
    expect(m.trail(3).map((b) => b.x)).toEqual([10, 11, 12]);
    m.seek(1);
    expect(m.trail(5).map((b) => b.x)).toEqual([0, 1]);
  });
  it('formats game time from cycles', () => {
    expect(formatGameTime(0)).toBe('00:00');
    expect(formatGameTime(3000)).toBe('05:00');
    expect(formatGameTime(6000)).toBe('10:00');
    expect(formatGameTime(1234)).toBe('02:03');
  });
});

describe('Camera', () => {
  it('maps the field centre to the canvas centre and back', () => {
    const c = new Camera();
    c.resize(1000, 700);
    expect(c.toScreen(0, 0)).toEqual({ x: 500, y: 350 });
    const p = c.toScreen(52.5, -34);
    expect(p.x).toBeGreaterThan(500);
    expect(p.y).toBeLessThan(350);
    const w = c.toWorld(p.x, p.y);
    expect(w.x).toBeCloseTo(52.5);
    expect(w.y).toBeCloseTo(-34);
  });
  it('keeps the whole outer field visible at zoom 1', () => {
    const c = new Camera();
    c.resize(1000, 700);
    const tl = c.toScreen(-57.5, -39);
    const br = c.toScreen(57.5, 39);
    expect(tl.x).toBeGreaterThanOrEqual(0);
    expect(tl.y).toBeGreaterThanOrEqual(0);
    expect(br.x).toBeLessThanOrEqual(1000);
    expect(br.y).toBeLessThanOrEqual(700);
  });
  it('zooms within bounds and follows the ball without leaving the field', () => {
    const c = new Camera();
    c.resize(1000, 700);
    const s1 = c.scale;
    c.zoomIn();
    expect(c.scale).toBeCloseTo(s1 * 1.25);
    c.setZoom(100);
    expect(c.zoom).toBe(12);
    c.setZoom(0.1);
    expect(c.zoom).toBe(1);
    c.setZoom(4);
    c.follow = true;
    c.update({ x: 10, y: 5 });
    expect(c.toScreen(10, 5)).toEqual({ x: 500, y: 350 });
    c.update({ x: 57, y: 38 }); // at the corner the centre stops so no grey shows
    const br = c.toScreen(57.5, 39);
    expect(br.x).toBeCloseTo(1000);
    expect(br.y).toBeCloseTo(700);
  });
  it('turns the field round when flipped', () => {
    const c = new Camera();
    c.resize(1000, 700);
    const a = c.toScreen(10, 5);
    c.flip = true;
    const b = c.toScreen(10, 5);
    expect(b.x).toBeCloseTo(1000 - a.x);
    expect(b.y).toBeCloseTo(700 - a.y);
    const w = c.toWorld(b.x, b.y);
    expect(w.x).toBeCloseTo(10);
  });
});
