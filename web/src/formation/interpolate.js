// Formation::positions of src/agent/formation.cpp, step for step in the same double
// arithmetic: the first triangle holding the ball (boundary included), or the nearest point
// of the nearest triangle for a ball outside them, then the barycentric blend of the
// triangle's three samples with the weights clamped into the triangle.

const cross = (ax, ay, bx, by) => ax * by - ay * bx;

/** Triangle::contains: no two of the edge tests of opposite sign. */
export function triangleContains(a, b, c, p) {
  const d1 = cross(b.x - a.x, b.y - a.y, p.x - a.x, p.y - a.y);
  const d2 = cross(c.x - b.x, c.y - b.y, p.x - b.x, p.y - b.y);
  const d3 = cross(a.x - c.x, a.y - c.y, p.x - c.x, p.y - c.y);
  const neg = d1 < 0 || d2 < 0 || d3 < 0;
  const pos = d1 > 0 || d2 > 0 || d3 > 0;
  return !(neg && pos);
}

/** Segment::nearest_point. */
function nearestOnSegment(a, b, p) {
  const dx = b.x - a.x, dy = b.y - a.y;
  const l2 = dx * dx + dy * dy;
  let t = l2 === 0 ? 0 : ((p.x - a.x) * dx + (p.y - a.y) * dy) / l2;
  t = Math.min(Math.max(t, 0), 1);
  if (t === 0) return a;
  if (t === 1) return b;
  return { x: a.x + dx * t, y: a.y + dy * t };
}

const dist2 = (a, b) => { const dx = a.x - b.x, dy = a.y - b.y; return dx * dx + dy * dy; };

/** nearest_on_triangle of formation.cpp. */
function nearestOnTriangle(p, a, b, c) {
  const s1 = cross(b.x - a.x, b.y - a.y, p.x - a.x, p.y - a.y);
  const s2 = cross(c.x - b.x, c.y - b.y, p.x - b.x, p.y - b.y);
  const s3 = cross(a.x - c.x, a.y - c.y, p.x - c.x, p.y - c.y);
  if ((s1 >= 0 && s2 >= 0 && s3 >= 0) || (s1 <= 0 && s2 <= 0 && s3 <= 0)) return p;
  let best = nearestOnSegment(a, b, p);
  for (const q of [nearestOnSegment(b, c, p), nearestOnSegment(c, a, p)]) if (dist2(q, p) < dist2(best, p)) best = q;
  return best;
}

/**
 * Where the triangle of the ball is and with which weights: {tri, weights: [wa, wb, wc], point}
 * (tri -1 for static / nearest-sample formations, then `sample` names the sample used).
 */
export function locate(samples, triangles, ballIn) {
  let ball = ballIn;
  if (!Number.isFinite(ball.x) || !Number.isFinite(ball.y)) ball = { x: 0, y: 0 };
  if (samples.length === 1) return { tri: -1, sample: 0, point: ball };
  if (triangles.length === 0) {
    let best = 0;
    for (let k = 1; k < samples.length; k += 1) if (dist2(samples[k].ball, ball) < dist2(samples[best].ball, ball)) best = k;
    return { tri: -1, sample: best, point: ball };
  }
  const site = (i) => samples[i].ball;
  let tri = -1;
  for (let k = 0; k < triangles.length; k += 1) {
    const t = triangles[k];
    if (triangleContains(site(t[0]), site(t[1]), site(t[2]), ball)) { tri = k; break; }
  }
  let p = ball;
  if (tri < 0) {
    let best = Infinity;
    for (let k = 0; k < triangles.length; k += 1) {
      const t = triangles[k];
      const q = nearestOnTriangle(ball, site(t[0]), site(t[1]), site(t[2]));
      const d = dist2(q, ball);
      if (d < best) { best = d; tri = k; p = q; }
    }
  }
  const [ia, ib, ic] = triangles[tri];
  const a = site(ia), b = site(ib), c = site(ic);
  const area = cross(b.x - a.x, b.y - a.y, c.x - a.x, c.y - a.y);
  let wa = cross(b.x - p.x, b.y - p.y, c.x - p.x, c.y - p.y) / area;
  let wb = cross(c.x - p.x, c.y - p.y, a.x - p.x, a.y - p.y) / area;
  wa = Math.min(Math.max(wa, 0), 1);
  wb = Math.min(Math.max(wb, 0), 1 - wa);
  const wc = 1 - wa - wb;
  return { tri, weights: [wa, wb, wc], point: p };
}

/** The eleven positions [{x, y}] for the ball; samples are {ball: {x, y}, players: [{x, y} x11]}. */
export function positions(samples, triangles, ball) {
  const where = locate(samples, triangles, ball);
  if (where.tri < 0) return samples[where.sample].players.map((q) => ({ x: q.x, y: q.y }));
  const [ia, ib, ic] = triangles[where.tri];
  const [wa, wb, wc] = where.weights;
  const A = samples[ia].players, B = samples[ib].players, C = samples[ic].players;
  const out = [];
  for (let u = 0; u < 11; u += 1) {
    // Vec2 arithmetic of the C++: A*wa + B*wb, then + C*wc, per coordinate.
    out.push({ x: A[u].x * wa + B[u].x * wb + C[u].x * wc, y: A[u].y * wa + B[u].y * wb + C[u].y * wc });
  }
  return out;
}
