// Team graphics: the 8×8 XPM tiles a team's online coach sends before the kick-off
// ((team_graphic (X Y "8 8 NCOLORS CPP" colours… rows…)), tiles at X < 32, Y < 8: at most
// 256 × 64 pixels). The server relays each tile to the monitors as a board message
// "(team_graphic_l (X Y "…" …))" and logs it the same way; `gliders view --live` hands it on as
// {"team_graphic":{side,x,y,xpm}}. State only (no canvas here): the tiles become a grid of CSS
// colours that render.js paints.

export const TILE = 8;
export const MAX_TILES_X = 32;
export const MAX_TILES_Y = 8;

// X11 16-bit-per-channel colours (#RRRRGGGGBBBB) and #RGB → #RRGGBB; names pass through to
// the canvas (CSS knows the common X11 names); "None" is transparent (null).
function cssColor(spec) {
  if (!spec) return null;
  if (/^none$/i.test(spec)) return null;
  const hex = /^#([0-9a-f]+)$/i.exec(spec);
  if (!hex) return spec;
  const h = hex[1];
  if (h.length === 3) return `#${h[0]}${h[0]}${h[1]}${h[1]}${h[2]}${h[2]}`.toLowerCase();
  if (h.length === 6) return `#${h}`.toLowerCase();
  if (h.length === 12) return `#${h.slice(0, 2)}${h.slice(4, 6)}${h.slice(8, 10)}`.toLowerCase();
  return undefined; // not a colour
}

/// XPM lines (header, colours, rows, without quotes) → { width, height, pixels } with pixels a
/// row-major array of CSS colours (null = transparent); null when the lines are no XPM.
export function parseXpm(lines) {
  if (!Array.isArray(lines) || !lines.length) return null;
  const head = String(lines[0]).trim().split(/\s+/).map(Number);
  const [width, height, ncolors, cpp] = head;
  if (head.length < 4 || ![width, height, ncolors, cpp].every((v) => Number.isInteger(v) && v > 0)) return null;
  if (width > 256 || height > 256 || cpp > 4 || lines.length !== 1 + ncolors + height) return null;
  const colors = new Map();
  for (let i = 1; i <= ncolors; ++i) {
    const line = String(lines[i]);
    if (line.length < cpp) return null;
    const key = line.slice(0, cpp);
    const words = line.slice(cpp).trim().split(/\s+/);
    const c = words.indexOf('c');
    const color = cssColor(c >= 0 ? words[c + 1] : words[words.length - 1]);
    if (color === undefined) return null;
    colors.set(key, color);
  }
  const pixels = new Array(width * height);
  for (let y = 0; y < height; ++y) {
    const row = String(lines[1 + ncolors + y]);
    if (row.length !== width * cpp) return null;
    for (let x = 0; x < width; ++x) {
      const key = row.slice(x * cpp, (x + 1) * cpp);
      if (!colors.has(key)) return null;
      pixels[y * width + x] = colors.get(key);
    }
  }
  return { width, height, pixels };
}

/// The board message text "(team_graphic_l (X Y "l1" "l2" …))" → { side, x, y, xpm }, or null.
export function parseTeamGraphicText(text) {
  const m = /^\(team_graphic_([lr]) \(\s*(\d+)\s+(\d+)\s/.exec(String(text || ''));
  if (!m) return null;
  const xpm = [];
  const rest = text.slice(m[0].length);
  const quoted = /"([^"]*)"/g;
  for (let q = quoted.exec(rest); q; q = quoted.exec(rest)) xpm.push(q[1]);
  return { side: m[1], x: Number(m[2]), y: Number(m[3]), xpm };
}

/// The tiles of both teams so far; image(side) assembles them.
export class TeamGraphics {
  constructor() {
    this.tiles = { l: new Map(), r: new Map() };
    this.version = 0; // changes whenever a tile is added (render.js repaints then)
    this.rejected = 0;
  }

  /// One tile ({ side, x, y, xpm }); false (and counted) when it is not a valid 8×8 tile.
  add(tile) {
    const img = tile && (tile.side === 'l' || tile.side === 'r') ? parseXpm(tile.xpm) : null;
    const ok = img && img.width === TILE && img.height === TILE && Number.isInteger(tile.x) && Number.isInteger(tile.y) &&
      tile.x >= 0 && tile.y >= 0 && tile.x < MAX_TILES_X && tile.y < MAX_TILES_Y;
    if (!ok) { this.rejected += 1; return false; }
    this.tiles[tile.side].set(tile.y * MAX_TILES_X + tile.x, { x: tile.x, y: tile.y, pixels: img.pixels });
    this.version += 1;
    return true;
  }

  /// A board message text; true when it was a tile (valid or not).
  addText(text) {
    const t = parseTeamGraphicText(text);
    if (!t) return false;
    this.add(t);
    return true;
  }

  count(side) { return this.tiles[side].size; }

  /// The side's picture: the bounding box of its tiles from (0, 0), row-major CSS colours
  /// (null = transparent); null without tiles.
  image(side) {
    const tiles = this.tiles[side];
    if (!tiles.size) return null;
    let w = 0;
    let h = 0;
    for (const t of tiles.values()) { w = Math.max(w, (t.x + 1) * TILE); h = Math.max(h, (t.y + 1) * TILE); }
    const pixels = new Array(w * h).fill(null);
    for (const t of tiles.values())
      for (let y = 0; y < TILE; ++y)
        for (let x = 0; x < TILE; ++x) pixels[(t.y * TILE + y) * w + t.x * TILE + x] = t.pixels[y * TILE + x];
    return { width: w, height: h, pixels };
  }
}

/// The team graphics among a replay's board messages (decoder.js: { frame, board, text }).
export function teamGraphicsFromMessages(messages = []) {
  const g = new TeamGraphics();
  for (const m of messages) if (m && typeof m.text === 'string' && m.text.startsWith('(team_graphic_')) g.addText(m.text);
  return g;
}

/// Horizontal runs of one colour in a row-major picture: [{ x, y, w, color }] (what the
/// renderer fills; fewer rectangles than pixels).
export function colorRuns(image) {
  const runs = [];
  if (!image) return runs;
  for (let y = 0; y < image.height; ++y) {
    let x = 0;
    while (x < image.width) {
      const c = image.pixels[y * image.width + x];
      let e = x + 1;
      while (e < image.width && image.pixels[y * image.width + e] === c) ++e;
      if (c) runs.push({ x, y, w: e - x, color: c });
      x = e;
    }
  }
  return runs;
}
