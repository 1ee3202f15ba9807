// @vitest-environment jsdom
// The statistics panel's state (statsAt) against the C++ figures of one real log, and the panel
// in a page. fixtures/stats-json-short.json is `gliders stats --json` of the fixture
// rcg/json-short.rcg.gz (helios-base against itself, rcssserver 19 JSON log; regenerate with
// `build/release/gliders stats --json ../shared/fixtures/rcg/json-short.rcg.gz`).
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { StatsPanel, lastAtOrBefore, staminaPoints, statsAt } from '../src/stats.js';
import { App, API } from '../src/app.js';
import { encodeReplay, syntheticFrames } from './encode.js';

const here = dirname(fileURLToPath(import.meta.url));
const cpp = JSON.parse(readFileSync(join(here, 'fixtures', 'stats-json-short.json'), 'utf8'));

describe('statsAt', () => {
  it('finds the last sample at or before a cycle', () => {
    expect(lastAtOrBefore([10, 20, 30], 5)).toBe(-1);
    expect(lastAtOrBefore([10, 20, 30], 10)).toBe(0);
    expect(lastAtOrBefore([10, 20, 30], 29)).toBe(1);
    expect(lastAtOrBefore([10, 20, 30], Infinity)).toBe(2);
  });

  it('agrees with the C++ figures at the end of the game', () => {
    const end = statsAt(cpp, Infinity);
    for (const s of ['l', 'r']) {
      const c = cpp.sides[s];
      expect(end[s].goals).toBe(c.goals);
      expect(end[s].shots).toBe(c.shots);
      expect(end[s].onTarget).toBe(c.shots_on_target);
      expect(end[s].passes).toBe(c.passes);
      expect(end[s].completed).toBe(c.passes_completed);
      expect(end[s].tackles).toBe(c.tackles);
      expect(end[s].tacklesWon).toBe(c.tackles_won);
      expect(end[s].possessionCycles).toBe(c.possession_cycles);
      expect(end[s].possession).toBeCloseTo(c.possession, 12);
      expect(end[s].stamina).toBeCloseTo(c.stamina_end_mean, 9);
    }
    expect(end.cycle).toBe(cpp.cycles);
  });

  it('grows with the cycle and starts from nothing', () => {
    const start = statsAt(cpp, 0);
    expect(start.l.passes + start.r.passes).toBe(0);
    expect(start.l.possession).toBeNull();
    let before = statsAt(cpp, 0);
    for (let c = 50; c <= cpp.cycles; c += 50) {
      const now = statsAt(cpp, c);
      for (const s of ['l', 'r']) {
        expect(now[s].passes).toBeGreaterThanOrEqual(before[s].passes);
        expect(now[s].possessionCycles).toBeGreaterThanOrEqual(before[s].possessionCycles);
      }
      before = now;
    }
    const mid = statsAt(cpp, 250);
    const passesBy250 = cpp.passes.filter((p) => p.cycle <= 250 && p.side === 'l').length;
    expect(mid.l.passes).toBe(passesBy250);
    expect(mid.l.possession + mid.r.possession).toBeCloseTo(1, 12);
  });

  it('draws the stamina curve up to the cycle', () => {
    const all = staminaPoints(cpp, 'stamina_l', Infinity, 200, 50).split(' ');
    expect(all).toHaveLength(cpp.timeline.cycles.length);
    const half = staminaPoints(cpp, 'stamina_l', 250, 200, 50).split(' ');
    expect(half.length).toBe(cpp.timeline.cycles.filter((c) => c <= 250).length);
    const [x, y] = all[all.length - 1].split(',').map(Number);
    expect(x).toBeCloseTo(200, 5);
    expect(y).toBeGreaterThanOrEqual(0);
    expect(y).toBeLessThanOrEqual(50);
  });
});

describe('StatsPanel', () => {
  it('shows the figures now and at the end, and hides without stats', () => {
    document.body.innerHTML = '<aside id="stats-panel" hidden></aside>';
    const root = document.getElementById('stats-panel');
    const panel = new StatsPanel(document, root);
    panel.setStats(cpp);
    expect(root.hidden).toBe(false);
    panel.update(250);
    const mid = statsAt(cpp, 250);
    expect(root.dataset.cycle).toBe('250');
    expect(root.dataset.passesL).toBe(String(mid.l.passes));
    expect(root.dataset.endShotsL).toBe(String(cpp.sides.l.shots));
    expect(root.querySelectorAll('tbody tr')).toHaveLength(6);
    expect(root.querySelector('.poss-bar .l').textContent).toBe(`${Math.round(100 * mid.l.possession)}%`);
    expect(root.querySelector('polyline.l').getAttribute('points')).not.toBe('');
    panel.setStats(null, 'no statistics');
    expect(root.hidden).toBe(true);
    expect(root.dataset.note).toBe('no statistics');
    panel.update(10); // no stats: nothing to do, no error
  });
});

describe('App with the statistics panel', () => {
  it('fetches the figures beside the replay, follows the cycle, and the box hides the panel', async () => {
    const html = readFileSync(join(here, '..', 'index.html'), 'utf8');
    document.body.innerHTML = html.slice(html.indexOf('<body>') + 6, html.indexOf('</body>')).replace(/<script[^>]*><\/script>/, '');
    // jsdom has no 2D canvas: every drawing call goes nowhere.
    HTMLCanvasElement.prototype.getContext = function () {
      return new Proxy({}, {
        get: (t, k) => (k in t ? t[k] : k === 'measureText' ? () => ({ width: 10 }) : () => {}),
        set: (t, k, v) => { t[k] = v; return true; },
      });
    };
    const frames = syntheticFrames(60, { kickOffs: [0] });
    const bytes = encodeReplay({ frames, teams: { l: 'HELIOS_L', r: 'HELIOS_R' } });
    const requests = [];
    const fetch = async (url) => {
      requests.push(url);
      if (url === API.replay('rcg/a.rcg.gz')) return new Response(bytes, { status: 200 });
      if (url === API.stats('rcg/a.rcg.gz')) return new Response(JSON.stringify(cpp), { status: 200 });
      return new Response('not found', { status: 404 });
    };
    const app = new App({ document, window, fetch, now: () => 0, raf: () => {} });
    expect(await app.load('rcg/a.rcg.gz')).not.toBeNull();
    expect(requests).toContain('api/stats?path=rcg%2Fa.rcg.gz');
    app.frame(0);
    const panel = document.getElementById('stats-panel');
    expect(panel.hidden).toBe(false);
    expect(panel.dataset.cycle).toBe(String(app.model.frame.cycle));
    expect(panel.dataset.endShotsR).toBe(String(cpp.sides.r.shots));
    const box = document.getElementById('opt-stats');
    box.checked = false;
    box.dispatchEvent(new Event('change'));
    expect(panel.classList.contains('off')).toBe(true);
    // A log without figures (a replay file) hides the panel.
    expect(await app.load('b.glr')).toBeNull(); // the stub has no such replay either
    expect(panel.hidden).toBe(true);
  });
});
