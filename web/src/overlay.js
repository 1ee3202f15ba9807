// The decision overlay's model, headless: which traced decisions (replay section 0x41,
// docs/debug-format.md) to draw for a state, as a list of plain drawing items the renderer
// strokes. Nothing here touches a canvas.
//
// What is drawn:
//  * every traced player: an arrow from the player to its chosen target and a marker at the
//    chosen action's desirable state, labelled with the tactic;
//  * in detail (the selected player, or with nobody selected the ball holders): thin lines to
//    the top candidates coloured by rating (green = best of the record, red = worst), the
//    other desirable states on offer (hollow diamonds with the tactic) and a text line
//    "l7 holder: pass→9 open_space r=1.50 (321 nodes)".

export const OVERLAY_COLORS = Object.freeze({
  chosen: '#00e5ff',
  state: '#ff9f1c',
  offer: '#ffffff',
});

/// Rating → colour: lower is better; `best` maps to green, `worst` to red.
export function ratingColor(rating, best, worst) {
  const span = worst - best;
  const f = Number.isFinite(rating) && span > 1e-9 ? Math.min(1, Math.max(0, (rating - best) / span)) : 0;
  return `hsl(${Math.round(120 * (1 - f))},90%,50%)`;
}

const fmt = (v) => (Number.isFinite(v) ? v.toFixed(2) : '?');

/// One line describing a record, e.g. "l7 holder: pass→9 open_space r=1.50 (321 nodes)".
export function describeDecision(d) {
  const who = `${d.side}${d.unum}`;
  const c = d.chosen;
  const to = c.receiver ? `→${c.receiver}` : '';
  const nodes = d.nodes ? ` (${d.nodes} nodes)` : '';
  return `${who} ${d.role}: ${c.kind}${to} ${c.state.tactic} r=${fmt(c.rating)}${nodes}`;
}

function isSelected(d, selected) {
  return !!selected && d.side === selected.side && d.unum === selected.unum;
}

/// The items to draw for `state` (a frame, maybe interpolated, with `decisions` and `players`).
/// options: selected ({side, unum} or null), maxTop (candidates per record, default 5),
/// details ('auto': selected player, else holders; 'all'; 'none').
/// Items: {type:'arrow'|'line', x1, y1, x2, y2, color, width, label?},
///        {type:'marker'|'offer', x, y, color, label}, {type:'text', object, text, color}.
export function decisionOverlay(state, { selected = null, maxTop = 5, details = 'auto' } = {}) {
  const items = [];
  const records = (state && state.decisions) || [];
  const anySelectedRecord = records.some((d) => isSelected(d, selected));
  for (const d of records) {
    if (anySelectedRecord && !isSelected(d, selected)) continue;
    const p = state.players && state.players[d.object - 1];
    // The arrow starts at the drawn (maybe interpolated) player; without one, at the target.
    const from = p && p.state ? { x: p.x, y: p.y } : { x: d.chosen.x, y: d.chosen.y };
    const detailed = details === 'all' || (details === 'auto' && (anySelectedRecord ? true : d.role === 'holder'));
    if (detailed) {
      const top = d.top.slice(0, maxTop);
      const ratings = top.map((c) => c.rating).filter(Number.isFinite);
      const best = ratings.length ? Math.min(...ratings) : 0;
      const worst = ratings.length ? Math.max(...ratings) : 0;
      for (const c of top)
        items.push({ type: 'line', x1: from.x, y1: from.y, x2: c.x, y2: c.y, width: 1,
                     color: ratingColor(c.rating, best, worst), label: `${c.kind} ${fmt(c.rating)}` });
      // The chosen state gets its own marker below; the other states on offer are hollow.
      const cs = d.chosen.state;
      for (const s of d.states) {
        if (d.chosen.kind && s.tactic === cs.tactic && s.x === cs.x && s.y === cs.y) continue;
        items.push({ type: 'offer', x: s.x, y: s.y, color: OVERLAY_COLORS.offer, label: s.tactic });
      }
      items.push({ type: 'text', object: d.object, text: describeDecision(d), color: OVERLAY_COLORS.chosen });
    }
    if (!d.chosen.kind) continue; // the policy traced but chose nothing: no target to point at
    items.push({ type: 'arrow', x1: from.x, y1: from.y, x2: d.chosen.x, y2: d.chosen.y, width: 2, color: OVERLAY_COLORS.chosen });
    items.push({ type: 'marker', x: d.chosen.state.x, y: d.chosen.state.y, color: OVERLAY_COLORS.state, label: d.chosen.state.tactic });
  }
  return items;
}
