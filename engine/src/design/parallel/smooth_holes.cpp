// Hole outlines on the model's contours (spec 3.5): cutHoles removes whole cells, so a hole's
// outline is a staircase of cell edges, off the model's true outline by up to ~0.7 pitch and
// drawn as dozens of tiny cuts. Here every staircase point near a vector contour (Maps45::
// contours, exact projections of mesh edges) moves onto it, and the outline becomes the
// polygon of fewest edges that stays within the contour metrics' match radius of it, its
// corners free to leave the points. Only the hole's own ring changes; it stays clear of every
// other edge of its patch, and the exact checks decide at the end.
#include <algorithm>
#include <cmath>
#include <utility>

#include "design_stages.h"
#include "numbers.h"
#include "plan_geometry.h"
#include "popcard/fidelity.h"

namespace popcard::detail {

namespace {

// Snap radius: a staircase corner lies within sqrt(2)/2 pitch of the curve it steps along.
constexpr double kSnapPitches = 0.75;
// Tolerance of chords between the outline's own points: inside the 2-pixel radius within
// which the contour metrics match (fidelity.h), so the outline still reads as the model's
// contour; it also turns the stairs of outline stretches that follow no contour into straight
// slanted cuts. Against 1.5 pitches it saved the torus' hole 1-2 cuts at 0.25, 0.5 and 1 mm,
// its contour metrics moving by at most 0.6 point.
constexpr double kSimplifyPitches = 1.75;
// The contour metrics' match radius (fidelity.h; their pixels are the design's cells): an
// outline whose corners may leave the points stays within it of them, and they within it of
// the outline.
constexpr double kMatchPitches = FidelityOptions{}.contourTolerancePixels;
// Half-widths of the strips tried for such an outline, as shares of the radius: the widest
// that keeps every corner inside it depends on the curve. On the torus' hole these give
// 6 / 7 / 9 edges at 1 / 0.5 / 0.25 mm against 8 / 10 / 15 chords between its own points.
constexpr double kStripShares[] = {0.95, 0.85, 0.75};
// Points one straddling edge may hold (each step of the search takes the hull of a run): 256
// pitches of outline, more than any curve needs; a ring with a longer straight side, whose
// pieces would meet at no corner, keeps its chords.
constexpr size_t kMaxRunPoints = 512;
// Clearance kept from the patch's other edges; cutHoles leaves at least w_min (>= 1 pitch).
constexpr double kClearancePitches = 0.5;

struct ContourIndex {
  std::vector<Edge> edges;
  BoxGrid grid;

  ContourIndex(const Maps45& maps, const Box& bounds)
      : grid(bounds, [&] {
          size_t n = 0;
          for (const PlanPolyline& line : maps.contours) n += line.points.size() / 2;
          return n;
        }()) {
    for (const PlanPolyline& line : maps.contours)
      for (size_t k = 2; k + 1 < line.points.size(); k += 2) {
        const Edge e{{line.points[k - 2], line.points[k - 1]}, {line.points[k], line.points[k + 1]}};
        grid.insert(edges.size(), Box::of(e.a, e.b, 0));
        edges.push_back(e);
      }
  }

  // The nearest contour point within radius of p, or p itself.
  PlanPoint snap(PlanPoint p, double radius) const {
    PlanPoint best = p;
    double bestDistance = radius;
    for (size_t k : grid.query(Box::of(p, p, radius))) {
      const PlanPoint q = closestOnSegment(p, edges[k].a, edges[k].b);
      const double distance = length(sub(q, p));
      if (distance < bestDistance) bestDistance = distance, best = q;
    }
    return best;
  }
};

// Corners and edge midpoints of a cell-staircase ring, every point a cell edge's length apart.
PlanRing densify(const PlanRing& ring, double pitch) {
  PlanRing out;
  for (size_t k = 0; k < ring.size(); ++k) {
    const PlanPoint a = ring[k], b = ring[(k + 1) % ring.size()];
    const PlanPoint d = sub(b, a);
    const int steps = std::max(1, int(std::lround(length(d) / pitch)));
    out.push_back(a);
    for (int s = 0; s < steps; ++s) out.push_back(addScaled(a, d, (s + 0.5) / steps));
  }
  return out;
}

// For each point i of the ring, how many points ahead the farthest point j lies such that the
// chord i-j passes within tol of every point between (reach[i] >= 1); an open ring's chords
// end at its last point. The directions from i that pass within tol of a point d away form a
// wedge of half-angle asin(tol / d); a chord is good while its direction stays inside every
// wedge met so far, so each start costs one pass (Imai and Iri's construction).
std::vector<size_t> chordReach(const PlanRing& ring, double tol, bool closed = true) {
  const size_t n = ring.size();
  std::vector<size_t> reach(n, 1);
  for (size_t i = 0; i + (closed ? 0 : 1) < n; ++i) {
    const PlanPoint origin = ring[i];
    const PlanPoint base = sub(ring[(i + 1) % n], origin);
    const double baseAngle = std::atan2(base.u, base.x);
    double lo = -kPi, hi = kPi;
    for (size_t step = 1; step < (closed ? n : n - i); ++step) {
      const PlanPoint d = sub(ring[(i + step) % n], origin);
      const double distance = length(d);
      double angle = std::atan2(d.u, d.x) - baseAngle;
      if (angle > kPi) angle -= 2 * kPi;
      if (angle <= -kPi) angle += 2 * kPi;
      if (angle < lo || angle > hi) break;
      reach[i] = step;
      if (distance > tol) {
        const double half = std::asin(tol / distance);
        lo = std::max(lo, angle - half);
        hi = std::min(hi, angle + half);
      }
    }
  }
  return reach;
}

// The ring with the fewest chords that pass within tol of all its points, of the ring's own
// points: from each start, every chord jumps as far as it can (which is optimal for that
// start); of the starts that need the fewest chords, the one whose chords lie closest to the
// points (least squares). Douglas-Peucker, which keeps the farthest point of every chord it
// splits, took a fifth more cuts for the torus' hole at the same tolerance.
PlanRing simplifyRing(const PlanRing& ring, double tol) {
  const size_t n = ring.size();
  const std::vector<size_t> reach = chordReach(ring, tol);
  const auto at = [&](size_t k) { return ring[k % n]; };
  const auto next = [&](size_t start, size_t k) { return std::min(start + n, k + reach[k % n]); };
  size_t bestStart = 0, bestChords = n + 1;
  double bestError = HUGE_VAL;
  for (size_t start = 0; start < n; ++start) {
    size_t chords = 0;
    double error = 0;
    for (size_t k = start; k < start + n && chords <= bestChords; k = next(start, k), ++chords) {
      const size_t end = next(start, k);
      for (size_t m = k + 1; m < end; ++m) {
        const double d = pointSegmentDistance(at(m), at(k), at(end));
        error += d * d;
      }
    }
    if (chords < bestChords || (chords == bestChords && error < bestError))
      bestStart = start, bestChords = chords, bestError = error;
  }
  PlanRing out;
  for (size_t k = bestStart; k < bestStart + n; k = next(bestStart, k)) out.push_back(at(k));
  return out;
}

// The narrowest strip holding `points`: its width and centre line (a point and a unit
// direction). One side of the narrowest strip runs along an edge of the convex hull, so
// rotating calipers over the hull find it.
struct StripFit {
  double width = HUGE_VAL;
  PlanPoint origin, direction;
};

// The convex hull of `points` (sorted in place) into `hull`, counter-clockwise: Andrew's
// monotone chain. Both are the caller's, reused from run to run of the search.
void convexHull(std::vector<PlanPoint>& points, std::vector<PlanPoint>& hull) {
  std::sort(points.begin(), points.end(), [](PlanPoint a, PlanPoint b) { return a.x < b.x || (a.x == b.x && a.u < b.u); });
  if (points.size() < 3) {
    hull = points;
    return;
  }
  hull.resize(2 * points.size());
  size_t k = 0;
  const auto turnsLeft = [&](PlanPoint p) { return cross(sub(hull[k - 1], hull[k - 2]), sub(p, hull[k - 2])) > 0; };
  for (const PlanPoint& p : points) {
    while (k >= 2 && !turnsLeft(p)) --k;
    hull[k++] = p;
  }
  for (size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && !turnsLeft(points[i])) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
}

// `points` is sorted in place; `hull` is scratch.
StripFit narrowestStrip(std::vector<PlanPoint>& points, std::vector<PlanPoint>& hull) {
  convexHull(points, hull);
  const size_t h = hull.size();
  StripFit best;
  if (h < 3) {  // collinear: a strip of no width along them
    const PlanPoint d = h == 2 ? sub(hull[1], hull[0]) : PlanPoint{1, 0};
    return {0, hull.empty() ? PlanPoint{} : hull[0], addScaled({0, 0}, d, 1 / std::fmax(length(d), 1e-12))};
  }
  size_t far = 1;
  for (size_t i = 0; i < h; ++i) {
    const PlanPoint a = hull[i], d = sub(hull[(i + 1) % h], a);
    const double len = std::sqrt(dot(d, d));
    if (len <= 0) continue;
    const auto height = [&](size_t k) { return cross(d, sub(hull[k % h], a)) / len; };
    for (size_t steps = 0; steps < h && height(far + 1) >= height(far); ++steps) far = (far + 1) % h;
    if (height(far) < best.width) {
      best.width = height(far);
      best.direction = addScaled({0, 0}, d, 1 / len);
      best.origin = addScaled(a, {-best.direction.u, best.direction.x}, best.width / 2);
    }
  }
  return best;
}

// For each point i of the closed ring, how many points ahead the farthest point j lies such
// that points i..j fit in a strip 2 halfWidth wide (reach[i] >= 1), up to kMaxRunPoints. A
// strip that holds a run holds every part of it, so the end only moves forward as the start
// does.
std::vector<size_t> stripReach(const PlanRing& ring, double halfWidth) {
  const size_t n = ring.size();
  std::vector<size_t> reach(n, 1);
  std::vector<PlanPoint> run, hull;
  const auto fits = [&](size_t i, size_t j) {
    run.clear();
    for (size_t k = i; k <= j; ++k) run.push_back(ring[k % n]);
    return narrowestStrip(run, hull).width <= 2 * halfWidth;
  };
  size_t j = 1;
  for (size_t i = 0; i < n; ++i) {
    j = std::max(j, i + 1);
    while (j + 1 - i < std::min(n, kMaxRunPoints) && fits(i, j + 1)) ++j;
    reach[i] = j - i;
  }
  return reach;
}

struct Outline {
  PlanRing ring;
  double squaredError = HUGE_VAL;  ///< sum over the points of their squared distance to it
};

// The ring of fewer than maxEdges edges, fewest first, whose corners are free and which lies
// within `limit` of every point while they lie within `limit` of it: each edge runs along the
// centre line of the narrowest strip holding a run of points, a strip at most 2 halfWidth
// wide; neighbouring runs share their end point, and a corner is where their lines meet. Of
// equally short rings, the one closest to the points. Empty ring when there is none.
Outline straddlingOutline(const PlanRing& ring, double halfWidth, double limit, size_t maxEdges) {
  const size_t n = ring.size();
  const std::vector<size_t> reach = stripReach(ring, halfWidth);
  const auto next = [&](size_t start, size_t k) { return std::min(start + n, k + reach[k % n]); };
  // Every closed cover has a run boundary among the first (longest reach + 1) points, and from
  // a boundary the greedy runs are as few as any, so later starts find no fewer.
  const size_t starts = std::min(n, *std::max_element(reach.begin(), reach.end()) + 1);
  std::vector<size_t> runs(starts, 0);  // from each start; n + 1 for maxEdges or more
  for (size_t start = 0; start < starts; ++start) {
    size_t k = start;
    for (; k < start + n && runs[start] < maxEdges; k = next(start, k)) ++runs[start];
    if (k < start + n) runs[start] = n + 1;
  }
  Outline best;
  std::vector<PlanPoint> run, hull;
  for (size_t edges = 3; edges < maxEdges && best.ring.empty(); ++edges)
    for (size_t start = 0; start < starts; ++start) {
      if (runs[start] != edges) continue;
      std::vector<StripFit> lines;
      std::vector<size_t> firsts;  // first point of each run; the next run's first is its last
      for (size_t k = start; k < start + n; k = next(start, k)) {
        run.clear();
        for (size_t m = k; m <= next(start, k); ++m) run.push_back(ring[m % n]);
        lines.push_back(narrowestStrip(run, hull));
        firsts.push_back(k);
      }
      const size_t count = lines.size();
      PlanRing corners;
      for (size_t k = 0; k < count; ++k) {
        const StripFit& a = lines[(k + count - 1) % count];
        const StripFit& b = lines[k];
        const double sine = cross(a.direction, b.direction);
        if (std::fabs(sine) < 1e-9) break;
        corners.push_back(addScaled(b.origin, b.direction, cross(sub(b.origin, a.origin), a.direction) / sine));
      }
      if (corners.size() != count) continue;
      // Each run's points against its own edge and the two beside it, and each corner against
      // the two runs it joins: never nearer than the true distances, so passing is proof.
      const auto runLength = [&](size_t r) { return (r + 1 < count ? firsts[r + 1] : start + n) - firsts[r]; };
      const auto edgeDistance2 = [&](PlanPoint p, size_t e) {
        return squaredSegmentDistance(p, corners[e % count], corners[(e + 1) % count]);
      };
      const double limit2 = limit * limit;
      double error = 0;
      bool within = true;
      for (size_t k = 0; k < count && within; ++k) {
        for (size_t m = firsts[k]; m < firsts[k] + runLength(k) && within; ++m) {
          const PlanPoint p = ring[m % n];
          const double d2 = std::fmin(edgeDistance2(p, k), std::fmin(edgeDistance2(p, k + count - 1), edgeDistance2(p, k + 1)));
          within = d2 <= limit2;
          error += d2;
        }
        const size_t previous = (k + count - 1) % count;
        double nearest2 = HUGE_VAL;
        for (size_t m = firsts[previous], steps = runLength(previous) + runLength(k); steps-- > 0; ++m)
          nearest2 = std::fmin(nearest2, squaredSegmentDistance(corners[k], ring[m % n], ring[(m + 1) % n]));
        within = within && nearest2 <= limit2;
      }
      if (within && error < best.squaredError) best = {std::move(corners), error};
    }
  return best;
}

// The outline with the fewest edges within the match radius of the points. A line through the
// middle of a strip leaves its points within half the strip, but where two lines meet the
// corner may stray a little further, so narrower strips are tried too.
PlanRing fewestEdgeOutline(const PlanRing& points, double pitch) {
  PlanRing ring = simplifyRing(points, kSimplifyPitches * pitch);
  double bestError = HUGE_VAL;  // of the best straddling outline so far
  for (double share : kStripShares) {
    const size_t maxEdges = bestError < HUGE_VAL ? ring.size() + 1 : ring.size();
    Outline straddling = straddlingOutline(points, share * kMatchPitches * pitch, kMatchPitches * pitch, maxEdges);
    if (straddling.ring.empty()) continue;
    if (straddling.ring.size() < ring.size() || straddling.squaredError < bestError)
      ring = std::move(straddling.ring), bestError = straddling.squaredError;
  }
  return ring;
}

double segmentDistance(PlanPoint a, PlanPoint b, PlanPoint c, PlanPoint d) {
  if (segmentCrossing(a, b, c, d)) return 0;
  return std::min({pointSegmentDistance(a, c, d), pointSegmentDistance(b, c, d), pointSegmentDistance(c, a, b),
                   pointSegmentDistance(d, a, b)});
}

bool isSimple(const PlanRing& ring) {
  const size_t n = ring.size();
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // neighbours through the closing edge
      if (segmentDistance(ring[i], ring[(i + 1) % n], ring[j], ring[(j + 1) % n]) < 1e-9) return false;
    }
  return true;
}

bool sameRing(const PlanRing& a, const PlanRing& b) {
  if (a.size() != b.size()) return false;
  for (const PlanPoint& p : a)
    if (std::none_of(b.begin(), b.end(), [&](PlanPoint q) { return q.x == p.x && q.u == p.u; })) return false;
  return true;
}

bool onRing(const PlanRing& ring, PlanPoint p) {
  for (size_t k = 0; k < ring.size(); ++k)
    if (pointSegmentDistance(p, ring[k], ring[(k + 1) % ring.size()]) < 1e-9) return true;
  return false;
}

// The points without those within 1e-6 mm of the one before (snapping can merge neighbours).
PlanRing withoutRepeats(const PlanRing& points) {
  PlanRing distinct;
  for (const PlanPoint& p : points)
    if (distinct.empty() || length(sub(p, distinct.back())) > 1e-6) distinct.push_back(p);
  return distinct;
}

// The smoothed ring for `hole`, or an empty ring when it would not stay clear of the rest of
// its patch (`others`: the patch's outer ring and its other holes).
PlanRing smoothedRing(const PlanRing& hole, const std::vector<PlanRing>& others, const ContourIndex& contours,
                      double pitch) {
  PlanRing points = densify(hole, pitch);
  for (PlanPoint& p : points) p = contours.snap(p, kSnapPitches * pitch);
  PlanRing distinct = withoutRepeats(points);
  while (distinct.size() > 1 && length(sub(distinct.front(), distinct.back())) <= 1e-6) distinct.pop_back();
  if (distinct.size() < 3) return {};
  PlanRing ring = fewestEdgeOutline(distinct, pitch);
  if (ring.size() < 3 || std::fabs(ringAreaMm2(ring)) < pitch * pitch || !isSimple(ring)) return {};
  if ((ringAreaMm2(ring) > 0) != (ringAreaMm2(hole) > 0)) std::reverse(ring.begin(), ring.end());
  for (const PlanRing& other : others)
    for (size_t i = 0; i < ring.size(); ++i)
      for (size_t j = 0; j < other.size(); ++j)
        if (segmentDistance(ring[i], ring[(i + 1) % ring.size()], other[j], other[(j + 1) % other.size()]) <
            kClearancePitches * pitch)
          return {};
  // Clear of every other edge: inside the outer ring iff one point is, and no other hole
  // inside it iff none of their points is.
  if (!others.empty() && !contain({others.front()}, ring.front()).inside) return {};
  for (size_t k = 1; k < others.size(); ++k)
    if (contain({ring}, others[k].front()).inside) return {};
  return ring;
}

// Outlines that run along several patches (a sill's flap and post border its opening): the
// stretches along one patch, between the points where the patch changes, are smoothed like a
// whole ring, with those points held.

constexpr double kOnTolerance = 1e-9;

PlanPoint midpoint(const Edge& e) { return addScaled(e.a, sub(e.b, e.a), 0.5); }

bool onPieces(const std::vector<Edge>& pieces, PlanPoint p) {
  return std::any_of(pieces.begin(), pieces.end(),
                     [&](const Edge& e) { return pointSegmentDistance(p, e.a, e.b) < kOnTolerance; });
}

// The segment a-b in pieces about a pitch long, in order (a staircase edge is whole pitches).
std::vector<Edge> segmentPieces(PlanPoint a, PlanPoint b, double pitch) {
  const PlanPoint d = sub(b, a);
  const int steps = std::max(1, int(std::lround(length(d) / pitch)));
  std::vector<Edge> pieces;
  for (int k = 0; k < steps; ++k) pieces.push_back({addScaled(a, d, double(k) / steps), addScaled(a, d, double(k + 1) / steps)});
  return pieces;
}

std::vector<Edge> ringPieces(const PlanRing& ring, double pitch) {
  std::vector<Edge> pieces;
  for (size_t k = 0; k < ring.size(); ++k) {
    const std::vector<Edge> edge = segmentPieces(ring[k], ring[(k + 1) % ring.size()], pitch);
    pieces.insert(pieces.end(), edge.begin(), edge.end());
  }
  return pieces;
}

// p as a vertex of the ring, splitting the edge it lies on: its index, or SIZE_MAX.
size_t vertexAt(PlanRing& ring, PlanPoint p) {
  for (size_t k = 0; k < ring.size(); ++k)
    if (length(sub(ring[k], p)) < kOnTolerance) return k;
  for (size_t k = 0; k < ring.size(); ++k)
    if (pointSegmentDistance(p, ring[k], ring[(k + 1) % ring.size()]) < kOnTolerance) {
      ring.insert(ring.begin() + std::ptrdiff_t(k + 1), p);
      return k + 1;
    }
  return SIZE_MAX;
}

// The ring with its stretch from s to e along `old` (run either way) replaced by `inner`, the
// points strictly between s and e in order from s; empty when the ring has no such stretch.
PlanRing replaceStretch(PlanRing ring, PlanPoint s, PlanPoint e, const std::vector<Edge>& old,
                        std::vector<PlanPoint> inner) {
  if (vertexAt(ring, s) == SIZE_MAX || vertexAt(ring, e) == SIZE_MAX) return {};
  size_t from = vertexAt(ring, s), to = vertexAt(ring, e);  // found again: inserting e may move s
  const size_t n = ring.size();
  const auto alongFrom = [&](size_t start, size_t end) {
    for (size_t k = start; k != end; k = (k + 1) % n)
      if (!onPieces(old, midpoint({ring[k], ring[(k + 1) % n]}))) return false;
    return true;
  };
  if (!alongFrom(from, to)) {
    std::swap(from, to);
    std::reverse(inner.begin(), inner.end());
    if (!alongFrom(from, to)) return {};
  }
  PlanRing out;
  for (size_t k = to; k != from; k = (k + 1) % n) out.push_back(ring[k]);
  out.push_back(ring[from]);
  out.insert(out.end(), inner.begin(), inner.end());
  return out;
}

// Whether the path keeps clear of every edge of the plan but the stretch it replaces: it
// crosses none, comes within the clearance of none it does not end on, and its chords run
// through no patch but `owner`.
bool pathClear(const Plan& plan, const std::vector<PlanPoint>& path, const std::vector<Edge>& old, size_t owner,
               double pitch) {
  Box near = Box::of(path.front(), path.front(), 2 * pitch);
  for (const PlanPoint& p : path) near.include(Box::of(p, p, 2 * pitch));
  const auto clearOf = [&](const PlanRing& ring) {
    for (size_t k = 0; k < ring.size(); ++k) {
      const PlanPoint a = ring[k], b = ring[(k + 1) % ring.size()];
      if (!near.overlaps(Box::of(a, b, 0))) continue;
      for (const Edge& piece : segmentPieces(a, b, pitch)) {
        if (onPieces(old, midpoint(piece))) continue;
        for (size_t c = 0; c + 1 < path.size(); ++c) {
          const PlanPoint p = path[c], q = path[c + 1];
          if (segmentCrossing(p, q, piece.a, piece.b)) return false;
          const bool ends = length(sub(p, piece.a)) < kOnTolerance || length(sub(p, piece.b)) < kOnTolerance ||
                            length(sub(q, piece.a)) < kOnTolerance || length(sub(q, piece.b)) < kOnTolerance;
          if (!ends && segmentDistance(p, q, piece.a, piece.b) < kClearancePitches * pitch) return false;
        }
      }
    }
    return true;
  };
  for (size_t k = 0; k < plan.patches.size(); ++k) {
    const PlanPolygon& polygon = plan.patches[k].polygon;
    if (!clearOf(polygon.outer) || !std::all_of(polygon.holes.begin(), polygon.holes.end(), clearOf)) return false;
    if (k == owner) continue;
    for (size_t c = 0; c + 1 < path.size(); ++c)
      if (contain(orientedRings(polygon), midpoint({path[c], path[c + 1]})).inside) return false;
  }
  return std::all_of(plan.holes.begin(), plan.holes.end(), [&](const PlanPolygon& h) { return clearOf(h.outer); });
}

// The cuts with every stretch of them along `old` taken out, and the path's chords added.
std::vector<Cut> recut(const std::vector<Cut>& cuts, const std::vector<Edge>& old, const std::vector<PlanPoint>& path,
                       double pitch) {
  std::vector<Cut> out;
  for (const Cut& cut : cuts) {
    if (cut.points.size() != 2) {
      out.push_back(cut);
      continue;
    }
    const std::vector<Edge> pieces = segmentPieces(cut.points[0], cut.points[1], pitch);
    std::vector<bool> kept(pieces.size());
    for (size_t k = 0; k < pieces.size(); ++k) kept[k] = !onPieces(old, midpoint(pieces[k]));
    if (std::all_of(kept.begin(), kept.end(), [](bool k) { return k; })) {
      out.push_back(cut);
      continue;
    }
    for (size_t k = 0; k < pieces.size();) {
      if (!kept[k]) {
        ++k;
        continue;
      }
      size_t end = k;
      while (end < pieces.size() && kept[end]) ++end;
      out.push_back({{pieces[k].a, pieces[end - 1].b}});
      k = end;
    }
  }
  for (size_t k = 0; k + 1 < path.size(); ++k) out.push_back({{path[k], path[k + 1]}});
  return out;
}

// Smooths the stretches of `hole` (a hole of `plan`) that run along one patch each; the count
// of stretches changed.
size_t smoothSharedOutline(Plan& plan, PlanPolygon& hole, const ContourIndex& contours, double pitch) {
  const std::vector<Edge> pieces = ringPieces(hole.outer, pitch);
  const size_t n = pieces.size();
  std::vector<Box> bounds;
  for (const Patch& patch : plan.patches) {
    Box box = Box::of(patch.polygon.outer.front(), patch.polygon.outer.front(), kOnTolerance);
    for (const PlanPoint& p : patch.polygon.outer) box.include(Box::of(p, p, kOnTolerance));
    bounds.push_back(box);
  }
  std::vector<size_t> owner(n, SIZE_MAX);
  for (size_t k = 0; k < n; ++k) {
    const PlanPoint m = midpoint(pieces[k]);
    for (size_t q = 0; q < plan.patches.size() && owner[k] == SIZE_MAX; ++q) {
      if (!bounds[q].contains(m)) continue;
      const PlanPolygon& polygon = plan.patches[q].polygon;
      if (onRing(polygon.outer, m) ||
          std::any_of(polygon.holes.begin(), polygon.holes.end(), [&](const PlanRing& r) { return onRing(r, m); }))
        owner[k] = q;
    }
    if (owner[k] == SIZE_MAX) return 0;
  }
  size_t start = 0;
  while (start < n && owner[start] == owner[(start + n - 1) % n]) ++start;
  if (start == n) return 0;
  size_t changed = 0;
  for (size_t k = 0; k < n;) {
    const size_t first = (start + k) % n;
    std::vector<Edge> old;
    while (k < n && owner[(start + k) % n] == owner[first]) old.push_back(pieces[(start + k++) % n]);
    if (old.size() < 3) continue;
    PlanRing points{old.front().a};
    for (const Edge& e : old) points.push_back(midpoint(e)), points.push_back(e.b);
    for (size_t i = 1; i + 1 < points.size(); ++i) points[i] = contours.snap(points[i], kSnapPitches * pitch);
    PlanRing distinct = withoutRepeats(points);
    if (length(sub(distinct.back(), old.back().b)) > kOnTolerance) distinct.back() = old.back().b;
    const std::vector<size_t> reach = chordReach(distinct, kSimplifyPitches * pitch, false);
    std::vector<PlanPoint> path{distinct.front()};
    for (size_t i = reach[0]; i < distinct.size(); i += reach[i]) {
      path.push_back(distinct[i]);
      if (i + 1 == distinct.size()) break;
    }
    if (path.size() >= 2 * old.size()) continue;  // no fewer cuts
    if (!pathClear(plan, path, old, owner[first], pitch)) continue;
    const std::vector<PlanPoint> inner(path.begin() + 1, path.end() - 1);
    PlanRing newHole = replaceStretch(hole.outer, path.front(), path.back(), old, inner);
    // The ring of the owning patch that runs along the stretch: its outer ring or a hole.
    PlanPolygon& polygon = plan.patches[owner[first]].polygon;
    std::vector<PlanRing*> rings{&polygon.outer};
    for (PlanRing& h : polygon.holes) rings.push_back(&h);
    PlanRing* ring = nullptr;
    PlanRing newRing;
    for (PlanRing* candidate : rings) {
      newRing = replaceStretch(*candidate, path.front(), path.back(), old, inner);
      if (!newRing.empty()) {
        ring = candidate;
        break;
      }
    }
    if (newHole.size() < 3 || !ring || !isSimple(newHole) || !isSimple(newRing)) continue;
    hole.outer = std::move(newHole);
    *ring = std::move(newRing);
    plan.cuts = recut(plan.cuts, old, path, pitch);
    ++changed;
  }
  return changed;
}

}  // namespace

Plan smoothHoleOutlines(const Plan& plan, const Maps45& maps, const CheckOptions& checks, size_t& smoothed) {
  smoothed = 0;
  if (plan.holes.empty() || maps.contours.empty()) return plan;
  const double pitch = maps.pitchMm;
  const ContourIndex contours(maps, Box{0, -plan.floorDepthMm, plan.widthMm, plan.backHeightMm});
  Plan out = plan;
  for (PlanPolygon& hole : out.holes) {
    // The patch whose inner ring this hole is.
    Patch* owner = nullptr;
    size_t inner = 0;
    for (Patch& patch : out.patches)
      for (size_t k = 0; k < patch.polygon.holes.size() && !owner; ++k)
        if (sameRing(patch.polygon.holes[k], hole.outer)) owner = &patch, inner = k;
    if (!owner) {
      smoothed += smoothSharedOutline(out, hole, contours, pitch) > 0;
      continue;
    }
    std::vector<PlanRing> others{owner->polygon.outer};
    for (size_t k = 0; k < owner->polygon.holes.size(); ++k)
      if (k != inner) others.push_back(owner->polygon.holes[k]);
    PlanRing ring = smoothedRing(hole.outer, others, contours, pitch);
    if (ring.empty()) continue;
    const PlanRing original = hole.outer;
    std::vector<Cut> cuts;
    for (const Cut& cut : out.cuts) {
      const bool onHole = std::all_of(cut.points.begin(), cut.points.end(), [&](PlanPoint p) { return onRing(original, p); }) &&
                          cut.points.size() == 2 &&
                          onRing(original, addScaled(cut.points[0], sub(cut.points[1], cut.points[0]), 0.5));
      if (!onHole) cuts.push_back(cut);
    }
    for (size_t k = 0; k < ring.size(); ++k) cuts.push_back({{ring[k], ring[(k + 1) % ring.size()]}});
    out.cuts = std::move(cuts);
    PlanRing reversed(ring.rbegin(), ring.rend());
    const bool sameOrientation = (ringAreaMm2(owner->polygon.holes[inner]) > 0) == (ringAreaMm2(ring) > 0);
    owner->polygon.holes[inner] = sameOrientation ? ring : reversed;
    hole.outer = std::move(ring);
    ++smoothed;
  }
  if (smoothed == 0) return plan;
  auto fold = checkFoldability(out, checks);
  auto stab = checkStability(out, checks);
  if (!fold.isOk() || !stab.isOk() || !fold.value().foldable() || !stab.value().stable) {
    smoothed = 0;
    return plan;
  }
  return out;
}

}  // namespace popcard::detail
