// From the log player to the formation editor: "open formation at this ball position". The
// frame's ball and the players of one side go to /formation in that team's frame (a right
// team sees the pitch turned round: x and y change sign), with the file the team played with
// (GET /api/formation-source, from `<log name>.formations.json` next to the log).

/** A field-frame point in the frame of the team playing on `side` ('l' or 'r'). */
export function teamFrame(p, side) {
  return side === 'r' ? { x: -p.x, y: -p.y } : { x: p.x, y: p.y };
}

const num = (v) => String(Math.round(v * 100) / 100);

/** The editor's URL for `frame`, side `side`, formation file {root, path}. */
export function editorUrl(frame, side, file) {
  const ball = teamFrame(frame.ball, side);
  const players = frame.players.filter((p) => p.side === side).sort((a, b) => a.unum - b.unum);
  const q = new URLSearchParams({ root: file.root, path: file.path, ball: `${num(ball.x)},${num(ball.y)}` });
  if (players.length === 11) q.set('actual', players.map((p) => { const t = teamFrame(p, side); return `${num(t.x)},${num(t.y)}`; }).join(';'));
  return `formation?${q.toString()}`;
}

/**
 * Adds a "formation" button to the log player's top bar (and key F): the editor, in a new tab,
 * at the shown frame for the side of the selected player (left when none is selected).
 */
export function installFormationLink(app, doc, win) {
  const bar = doc.getElementById('topbar');
  if (!bar || doc.getElementById('formation-link')) return null;
  const button = doc.createElement('button');
  button.id = 'formation-link';
  button.textContent = 'formation';
  button.title = 'Open the formation editor at this ball position (F): where the formation wanted each player and where each stood';
  const open = async () => {
    if (!app.model) return null;
    const frame = app.model.frame;
    const side = (app.renderer.selected && app.renderer.selected.side) || 'l';
    const replay = app.el.canvas.dataset.replay || '';
    let file = { root: 'team', path: 'normal.conf' };
    try {
      const res = await win.fetch(`api/formation-source?replay=${encodeURIComponent(replay)}&side=${side}`);
      if (res.ok) file = await res.json();
    } catch { /* the team's own files */ }
    const url = editorUrl(frame, side, file);
    win.open(url, '_blank');
    return url;
  };
  button.addEventListener('click', open);
  doc.addEventListener('keydown', (ev) => {
    if ((ev.key === 'F' && ev.shiftKey) && !ev.ctrlKey && !ev.metaKey) { ev.preventDefault(); open(); }
  });
  bar.insertBefore(button, doc.getElementById('help-button'));
  return { button, open };
}
