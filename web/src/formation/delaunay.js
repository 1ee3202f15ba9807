// Delaunay triangulation of formation sample balls, the same triangles as C++'s
// canonical_delaunay_triangles (include/gliders/core/voronoi.h), so that the editor shows the
// interpolation the team computes:
//   * sites are snapped to a 1 mm grid (rint, ties to even), and decided on exactly there
//     (double arithmetic with an error bound, BigInt where the bound is not met);
//   * a site that repeats an earlier one after snapping is left out (the first one counts);
//   * the triangles of sites on one common circle are a fan from the site with the largest x,
//     then the largest y;
//   * every triangle has positive signed area, (b - a) x (c - a) > 0 in the field frame.
// Bowyer-Watson with a far super triangle: its corners lie beyond every circumcircle that
// points on a 1 mm grid within 2^30 mm can have, so they never change the real triangles.

export const SCALE = 1000; // grid steps per metre (kVoronoiDefaultScale)
const MAX_COORD = 1073741824; // 2^30

/** C's rint: round to nearest, ties to even. */
export function rint(v) {
  const f = Math.floor(v);
  const d = v - f;
  if (d < 0.5) return f;
  if (d > 0.5) return f + 1;
  return f % 2 === 0 ? f : f + 1;
}

const EPS = 2 ** -52;

/** Sign of (b - a) x (c - a) on integer coordinates, exactly. */
function orientSign(ax, ay, bx, by, cx, cy) {
  const l = (bx - ax) * (cy - ay);
  const r = (by - ay) * (cx - ax);
  const det = l - r;
  const bound = 4 * EPS * (Math.abs(l) + Math.abs(r));
  if (det > bound) return 1;
  if (det < -bound) return -1;
  const L = (BigInt(bx) - BigInt(ax)) * (BigInt(cy) - BigInt(ay));
  const R = (BigInt(by) - BigInt(ay)) * (BigInt(cx) - BigInt(ax));
  return L > R ? 1 : L < R ? -1 : 0;
}

/**
 * Sign of the in-circle determinant of d against the triangle (a, b, c) of positive orientation
 * (field frame): > 0 when d is strictly inside the circumcircle, 0 on it.
 */
function inCircleSign(ax, ay, bx, by, cx, cy, dx, dy) {
  const adx = ax - dx, ady = ay - dy, bdx = bx - dx, bdy = by - dy, cdx = cx - dx, cdy = cy - dy;
  const al = adx * adx + ady * ady, bl = bdx * bdx + bdy * bdy, cl = cdx * cdx + cdy * cdy;
  const t1 = adx * (bdy * cl - bl * cdy);
  const t2 = ady * (bdx * cl - bl * cdx);
  const t3 = al * (bdx * cdy - bdy * cdx);
  const det = t1 - t2 + t3;
  const perm = Math.abs(adx) * (Math.abs(bdy * cl) + Math.abs(bl * cdy))
    + Math.abs(ady) * (Math.abs(bdx * cl) + Math.abs(bl * cdx))
    + al * (Math.abs(bdx * cdy) + Math.abs(bdy * cdx));
  const bound = 64 * EPS * perm;
  let s;
  if (det > bound) s = 1;
  else if (det < -bound) s = -1;
  else {
    const B = BigInt;
    const Adx = B(ax) - B(dx), Ady = B(ay) - B(dy), Bdx = B(bx) - B(dx), Bdy = B(by) - B(dy);
    const Cdx = B(cx) - B(dx), Cdy = B(cy) - B(dy);
    const Al = Adx * Adx + Ady * Ady, Bl = Bdx * Bdx + Bdy * Bdy, Cl = Cdx * Cdx + Cdy * Cdy;
    const D = Adx * (Bdy * Cl - Bl * Cdy) - Ady * (Bdx * Cl - Bl * Cdx) + Al * (Bdx * Cdy - Bdy * Cdx);
    s = D > 0n ? 1 : D < 0n ? -1 : 0;
  }
  // The determinant's sign convention: positive = inside for counter-clockwise triangles in a
  // y-up frame, which is (b - a) x (c - a) > 0 here as well (the formula only sees numbers).
  return s;
}

/**
 * Triangles (arrays of three site indices) of the sites [{x, y}] (metres).
 * Returns [] for fewer than three usable sites or all of them on one line.
 */
export function canonicalDelaunay(sites) {
  const n = sites.length;
  const X = new Array(n).fill(0);
  const Y = new Array(n).fill(0);
  const used = [];
  const seen = new Map();
  for (let i = 0; i < n; i += 1) {
    const x = rint(sites[i].x * SCALE);
    const y = rint(sites[i].y * SCALE);
    if (!Number.isFinite(x) || !Number.isFinite(y) || Math.abs(x) >= MAX_COORD || Math.abs(y) >= MAX_COORD) continue;
    X[i] = x;
    Y[i] = y;
    const key = `${x},${y}`;
    if (seen.has(key)) continue;
    seen.set(key, i);
    used.push(i);
  }
  if (used.length < 3) return [];

  // Super triangle far outside everything (indices n, n+1, n+2), positively oriented.
  const M = 2 ** 60;
  X.push(-M, M, 0);
  Y.push(-M, -M, M);
  const s0 = n, s1 = n + 1, s2 = n + 2;
  if (orientSign(X[s0], Y[s0], X[s1], Y[s1], X[s2], Y[s2]) <= 0) { Y[s0] = M; Y[s1] = M; Y[s2] = -M; }
  let tris = [[s0, s1, s2]];

  for (const p of used) {
    const bad = [];
    const good = [];
    for (const t of tris) {
      if (inCircleSign(X[t[0]], Y[t[0]], X[t[1]], Y[t[1]], X[t[2]], Y[t[2]], X[p], Y[p]) > 0) bad.push(t);
      else good.push(t);
    }
    // The cavity's boundary: edges of exactly one bad triangle, kept in that triangle's turn.
    const count = new Map();
    for (const t of bad) for (let k = 0; k < 3; k += 1) {
      const a = t[k], b = t[(k + 1) % 3];
      const key = a < b ? `${a},${b}` : `${b},${a}`;
      count.set(key, (count.get(key) || 0) + 1);
    }
    for (const t of bad) for (let k = 0; k < 3; k += 1) {
      const a = t[k], b = t[(k + 1) % 3];
      const key = a < b ? `${a},${b}` : `${b},${a}`;
      if (count.get(key) !== 1) continue;
      if (orientSign(X[a], Y[a], X[b], Y[b], X[p], Y[p]) > 0) good.push([a, b, p]);
    }
    tris = good;
  }
  tris = tris.filter((t) => t[0] < n && t[1] < n && t[2] < n);
  return canonicalFans(tris, X, Y);
}

/** Replaces each cell of cocircular triangles by the fan from its largest-x, largest-y site. */
function canonicalFans(tris, X, Y) {
  const parent = tris.map((_, i) => i);
  const root = (i) => { while (parent[i] !== i) { parent[i] = parent[parent[i]]; i = parent[i]; } return i; };
  const byEdge = new Map();
  tris.forEach((t, ti) => {
    for (let k = 0; k < 3; k += 1) {
      const a = t[k], b = t[(k + 1) % 3];
      const key = a < b ? `${a},${b}` : `${b},${a}`;
      if (!byEdge.has(key)) byEdge.set(key, []);
      byEdge.get(key).push(ti);
    }
  });
  for (const [key, list] of byEdge) {
    if (list.length !== 2) continue;
    const [a, b] = key.split(',').map(Number);
    const t1 = tris[list[0]];
    const d = tris[list[1]].find((v) => v !== a && v !== b);
    if (inCircleSign(X[t1[0]], Y[t1[0]], X[t1[1]], Y[t1[1]], X[t1[2]], Y[t1[2]], X[d], Y[d]) === 0) {
      parent[root(list[0])] = root(list[1]);
    }
  }
  const cells = new Map();
  tris.forEach((t, ti) => {
    const r = root(ti);
    if (!cells.has(r)) cells.set(r, []);
    cells.get(r).push(ti);
  });
  const out = [];
  for (const cell of cells.values()) {
    if (cell.length === 1) { out.push(tris[cell[0]]); continue; }
    const verts = [...new Set(cell.flatMap((ti) => tris[ti]))];
    let apex = verts[0];
    for (const v of verts) if (X[v] > X[apex] || (X[v] === X[apex] && Y[v] > Y[apex])) apex = v;
    const ring = verts.filter((v) => v !== apex);
    ring.sort((p, q) => -orientSign(X[apex], Y[apex], X[p], Y[p], X[q], Y[q]));
    for (let k = 0; k + 1 < ring.length; k += 1) out.push([apex, ring[k], ring[k + 1]]);
  }
  return out;
}
