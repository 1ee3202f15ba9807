// The statistics panel: the match figures that `gliders view` computes from the rcg log
// (GET api/stats, docs/stats.md), shown at the player's current cycle and at the end of the
// game. `statsAt` is the state (pure, tested headless); `StatsPanel` only renders it.

/// Index of the last element <= x in the ascending array `arr`, -1 when there is none.
export function lastAtOrBefore(arr, x) {
  let lo = 0;
  let hi = arr.length - 1;
  let best = -1;
  while (lo <= hi) {
    const mid = (lo + hi) >> 1;
    if (arr[mid] <= x) {
      best = mid;
      lo = mid + 1;
    } else {
      hi = mid - 1;
    }
  }
  return best;
}

const ON_TARGET = new Set(['goal', 'saved']);

/// The figures up to and including `cycle` (Infinity: the whole game). Events count by the
/// cycle they started in (a shot or pass by its kick); possession and stamina come from the
/// timeline samples (every `step` cycles and at the last show), so at the end they equal the
/// whole-game figures exactly.
export function statsAt(stats, cycle) {
  const t = stats.timeline || { cycles: [], possession_l: [], possession_r: [], stamina_l: [], stamina_r: [] };
  const i = lastAtOrBefore(t.cycles, cycle);
  const possL = i >= 0 ? t.possession_l[i] : 0;
  const possR = i >= 0 ? t.possession_r[i] : 0;
  const known = possL + possR;
  const side = (s) => {
    let shots = 0;
    let onTarget = 0;
    for (const e of stats.shots || []) {
      if (e.cycle > cycle || e.side !== s) continue;
      shots += 1;
      if (ON_TARGET.has(e.outcome)) onTarget += 1;
    }
    let passes = 0;
    let completed = 0;
    for (const p of stats.passes || []) {
      if (p.cycle > cycle || p.side !== s) continue;
      passes += 1;
      if (p.completed) completed += 1;
    }
    let tackles = 0;
    let tacklesWon = 0;
    for (const k of stats.tackles || []) {
      if (k.cycle > cycle || k.side !== s) continue;
      tackles += 1;
      if (k.won) tacklesWon += 1;
    }
    const goals = (stats.goals || []).filter((g) => g.cycle <= cycle && g.side === s).length;
    const stamina = i >= 0 ? (s === 'l' ? t.stamina_l[i] : t.stamina_r[i]) : null;
    const poss = s === 'l' ? possL : possR;
    return {
      goals, shots, onTarget, passes, completed, tackles, tacklesWon, stamina,
      possessionCycles: poss,
      possession: known > 0 ? poss / known : null,
    };
  };
  return { cycle: i >= 0 ? t.cycles[i] : 0, l: side('l'), r: side('r') };
}

/// Points of a stamina curve (0..8000 → height..0) over the samples up to `cycle`, for an SVG
/// polyline of `width` × `height`.
export function staminaPoints(stats, key, cycle, width, height) {
  const t = stats.timeline;
  if (!t || !t.cycles.length) return '';
  const last = t.cycles[t.cycles.length - 1] || 1;
  const values = t[key];
  const pts = [];
  for (let k = 0; k < t.cycles.length && t.cycles[k] <= cycle; ++k) {
    const x = (t.cycles[k] / last) * width;
    const y = height - (Math.max(0, Math.min(8000, values[k])) / 8000) * height;
    pts.push(`${x.toFixed(1)},${y.toFixed(1)}`);
  }
  return pts.join(' ');
}

const pct = (v) => (v === null ? '–' : `${Math.round(100 * v)}%`);

/// Renders the panel into `root` (an element with id stats-panel). Hidden until stats arrive.
export class StatsPanel {
  constructor(doc, root) {
    this.doc = doc;
    this.root = root;
    this.stats = null;
    this.shownCycle = null;
    this.end = null;
  }

  /// New figures (null: none for this log, e.g. a replay file, and the panel hides).
  setStats(stats, note = '') {
    this.stats = stats;
    this.shownCycle = null;
    this.end = stats ? statsAt(stats, Infinity) : null;
    if (!this.root) return;
    this.root.hidden = !stats;
    this.root.dataset.ready = stats ? '1' : '0';
    if (!stats) {
      this.root.dataset.note = note;
      return;
    }
    this.root.innerHTML = `
      <div class="stats-head">Statistics <span class="stats-cycle"></span></div>
      <div class="poss-bar" title="possession (last touch, play_on cycles)"><span class="l"></span><span class="r"></span></div>
      <table class="stats-table">
        <thead><tr><th></th><th colspan="2">now</th><th colspan="2">end</th></tr></thead>
        <tbody></tbody>
      </table>
      <svg class="stats-stamina" viewBox="0 0 200 50" preserveAspectRatio="none" aria-label="mean stamina">
        <polyline class="l" points=""/><polyline class="r" points=""/><line class="now" x1="0" y1="0" x2="0" y2="50"/>
      </svg>
      <div class="stats-foot">stamina (team mean, 0–8000)</div>`;
  }

  /// Shows the figures at `cycle`; does nothing when that cycle is on screen already.
  update(cycle) {
    if (!this.stats || !this.root || cycle === this.shownCycle) return;
    this.shownCycle = cycle;
    const now = statsAt(this.stats, cycle);
    const end = this.end;
    const q = (sel) => this.root.querySelector(sel);
    q('.stats-cycle').textContent = `cycle ${cycle}`;
    const pl = now.l.possession;
    q('.poss-bar .l').style.width = `${pl === null ? 50 : 100 * pl}%`;
    q('.poss-bar .r').style.width = `${pl === null ? 50 : 100 * (1 - pl)}%`;
    q('.poss-bar .l').textContent = pct(now.l.possession);
    q('.poss-bar .r').textContent = pct(now.r.possession);
    const rows = [
      ['possession', (s) => pct(s.possession)],
      ['goals', (s) => String(s.goals)],
      ['shots (on target)', (s) => `${s.shots} (${s.onTarget})`],
      ['passes (completed)', (s) => `${s.passes} (${s.completed})`],
      ['tackles (won)', (s) => `${s.tackles} (${s.tacklesWon})`],
      ['stamina', (s) => (s.stamina === null ? '–' : String(Math.round(s.stamina)))],
    ];
    q('tbody').innerHTML = rows
      .map(([name, f]) => `<tr><th>${name}</th><td class="l">${f(now.l)}</td><td class="r">${f(now.r)}</td>`
        + `<td class="l">${f(end.l)}</td><td class="r">${f(end.r)}</td></tr>`)
      .join('');
    q('polyline.l').setAttribute('points', staminaPoints(this.stats, 'stamina_l', cycle, 200, 50));
    q('polyline.r').setAttribute('points', staminaPoints(this.stats, 'stamina_r', cycle, 200, 50));
    const t = this.stats.timeline;
    const last = t && t.cycles.length ? t.cycles[t.cycles.length - 1] : 1;
    const x = Math.min(200, (200 * cycle) / (last || 1)).toFixed(1);
    q('line.now').setAttribute('x1', x);
    q('line.now').setAttribute('x2', x);
    // Published for tests and tools.
    const d = this.root.dataset;
    d.cycle = String(cycle);
    d.possessionL = now.l.possession === null ? '' : now.l.possession.toFixed(4);
    d.shotsL = String(now.l.shots);
    d.shotsR = String(now.r.shots);
    d.passesL = String(now.l.passes);
    d.passesR = String(now.r.passes);
    d.endShotsL = String(end.l.shots);
    d.endShotsR = String(end.r.shots);
  }
}
