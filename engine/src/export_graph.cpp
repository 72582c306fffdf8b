#include "export_graph.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <utility>

#include "numbers.h"
#include "plan_geometry.h"

namespace popcard::detail {

namespace {

bool finitePoint(PlanPoint p) { return std::isfinite(p.x) && std::isfinite(p.u); }

bool finiteRing(const PlanRing& ring) { return std::all_of(ring.begin(), ring.end(), finitePoint); }

// What the sources say about one graph edge, before it gets its kind.
struct EdgeFacts {
  bool sheet = false, hole = false, cut = false;
  int fold = -1;  // -1 none, else int(FoldKind)
  size_t patches[2] = {0, 0};
  int patchCount = 0;  // distinct patches with this edge on a ring, capped at 2
};

class GraphBuilder {
 public:
  explicit GraphBuilder(const Plan& plan) : plan_(plan) {}

  PlanGraph build() {
    for (const PlanPoint& p : plan_.sheet) pool_.add(p);
    for (const PlanPolygon& h : plan_.holes) addPolygonPoints(h);
    for (const Patch& p : plan_.patches) addPolygonPoints(p.polygon);
    for (const Fold& f : plan_.folds) pool_.add(f.a), pool_.add(f.b);
    for (const Cut& c : plan_.cuts)
      for (const PlanPoint& p : c.points) pool_.add(p);
    indexVertices();

    PlanGraph graph;
    forRing(plan_.sheet, [&](EdgeFacts& e) { e.sheet = true; });
    for (const PlanPolygon& h : plan_.holes)
      for (const PlanRing& ring : orientedRings(h)) forRing(ring, [&](EdgeFacts& e) { e.hole = true; });
    for (size_t p = 0; p < plan_.patches.size(); ++p) {
      std::vector<std::vector<size_t>> rings;
      for (const PlanRing& ring : orientedRings(plan_.patches[p].polygon)) {
        std::vector<size_t> ids;
        forRing(ring, [&](EdgeFacts& e) { addPatch(e, p); }, &ids);
        if (ids.size() >= 3) rings.push_back(std::move(ids));
      }
      graph.patchRings.push_back(std::move(rings));
    }
    for (const Fold& f : plan_.folds)
      forSegment(pool_.add(f.a), pool_.add(f.b), [&](EdgeFacts& e) { e.fold = int(f.kind); }, nullptr);
    for (const Cut& c : plan_.cuts)
      for (size_t i = 0; i + 1 < c.points.size(); ++i)
        forSegment(pool_.add(c.points[i]), pool_.add(c.points[i + 1]), [&](EdgeFacts& e) { e.cut = true; }, nullptr);

    graph.vertices = pool_.points();
    for (const auto& [key, facts] : facts_) {
      GraphEdge edge;
      edge.a = key.first;
      edge.b = key.second;
      edge.onSheet = facts.sheet;
      edge.kind = kindOf(facts);
      graph.edges.push_back(edge);
    }
    return graph;
  }

 private:
  static EdgeKind kindOf(const EdgeFacts& f) {
    const bool paperBothSides = f.patchCount >= 2;
    if (f.patchCount == 1) return EdgeKind::Boundary;
    if (f.fold >= 0) return f.fold == int(FoldKind::Mountain) ? EdgeKind::Mountain : EdgeKind::Valley;
    if (f.cut) return EdgeKind::Cut;
    return paperBothSides ? EdgeKind::Unassigned : EdgeKind::Boundary;
  }

  static void addPatch(EdgeFacts& e, size_t patch) {
    if (e.patchCount >= 1 && e.patches[0] == patch) return;
    if (e.patchCount >= 2) return;
    e.patches[e.patchCount++] = patch;
  }

  void addPolygonPoints(const PlanPolygon& polygon) {
    for (const PlanPoint& p : polygon.outer) pool_.add(p);
    for (const PlanRing& h : polygon.holes)
      for (const PlanPoint& p : h) pool_.add(p);
  }

  void indexVertices() {
    const auto& points = pool_.points();
    Box bounds = Box::of(points[0], points[0], 1);
    for (const PlanPoint& p : points) bounds.include(Box::of(p, p, 0));
    grid_ = std::make_unique<BoxGrid>(bounds, points.size());
    for (size_t k = 0; k < points.size(); ++k) grid_->insert(k, Box::of(points[k], points[k], 0));
  }

  // Visits the graph edges of a closed ring, appending its split vertex ids (without repeating
  // the first) to `ids` when given.
  template <typename Mark>
  void forRing(const PlanRing& ring, Mark mark, std::vector<size_t>* ids = nullptr) {
    for (size_t i = 0; i < ring.size(); ++i)
      forSegment(pool_.add(ring[i]), pool_.add(ring[(i + 1) % ring.size()]), mark, ids);
    if (ids && ids->size() >= 2 && ids->front() == ids->back()) ids->pop_back();
  }

  // Splits segment a-b at every vertex within tolerance of it and marks each piece.
  template <typename Mark>
  void forSegment(size_t a, size_t b, Mark mark, std::vector<size_t>* ids) {
    if (a == b) return;
    const auto& points = pool_.points();
    const PlanPoint pa = points[a], pb = points[b];
    const PlanPoint d = sub(pb, pa);
    const double len2 = dot(d, d);
    std::vector<std::pair<double, size_t>> inner;
    for (size_t k : grid_->query(Box::of(pa, pb, kGraphToleranceMm))) {
      if (k == a || k == b) continue;
      const double t = dot(sub(points[k], pa), d) / len2;
      if (t > 0 && t < 1 && pointSegmentDistance(points[k], pa, pb) <= kGraphToleranceMm) inner.push_back({t, k});
    }
    std::sort(inner.begin(), inner.end());
    std::vector<size_t> chain{a};
    for (const auto& entry : inner) chain.push_back(entry.second);
    chain.push_back(b);
    for (size_t i = 0; i + 1 < chain.size(); ++i) {
      if (ids && (ids->empty() || ids->back() != chain[i])) ids->push_back(chain[i]);
      mark(facts_[orderedPair(chain[i], chain[i + 1])]);
    }
    if (ids) ids->push_back(b);
  }

  const Plan& plan_;
  VertexPool pool_;
  std::unique_ptr<BoxGrid> grid_;
  std::map<std::pair<size_t, size_t>, EdgeFacts> facts_;
};

// --- triangulation -------------------------------------------------------------------------

double cross3(PlanPoint a, PlanPoint b, PlanPoint c) { return cross(sub(b, a), sub(c, b)); }

// Is direction d (from the node's point) strictly inside the region wedge at a ring node whose
// neighbours are prev and next (region on the left of prev -> node -> next)?
bool insideWedge(PlanPoint prev, PlanPoint node, PlanPoint next, PlanPoint d) {
  constexpr double kTwoPi = 6.283185307179586;
  auto angleFrom = [&](PlanPoint from, PlanPoint to) {
    double a = std::atan2(cross(from, to), dot(from, to));
    return a < 0 ? a + kTwoPi : a;
  };
  const PlanPoint out = sub(next, node), back = sub(prev, node);
  const double wedge = angleFrom(out, back);
  const double dir = angleFrom(out, d);
  return dir > 1e-12 && dir < wedge - 1e-12;
}

bool samePoint(PlanPoint a, PlanPoint b) { return length(sub(a, b)) <= kGraphToleranceMm; }

// Does segment p-q touch segment r-s anywhere except at a shared endpoint?
bool segmentsTouch(PlanPoint p, PlanPoint q, PlanPoint r, PlanPoint s) {
  const bool pr = samePoint(p, r), ps = samePoint(p, s), qr = samePoint(q, r), qs = samePoint(q, s);
  if ((pr || ps) && (qr || qs)) return true;  // the same segment
  if (!pr && !ps && pointSegmentDistance(p, r, s) <= kGraphToleranceMm) return true;
  if (!qr && !qs && pointSegmentDistance(q, r, s) <= kGraphToleranceMm) return true;
  if (!pr && !qr && pointSegmentDistance(r, p, q) <= kGraphToleranceMm) return true;
  if (!ps && !qs && pointSegmentDistance(s, p, q) <= kGraphToleranceMm) return true;
  if (pr || ps || qr || qs) return false;
  const double d1 = cross(sub(q, p), sub(r, p)), d2 = cross(sub(q, p), sub(s, p));
  const double d3 = cross(sub(s, r), sub(p, r)), d4 = cross(sub(s, r), sub(q, r));
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

bool crossesRing(const std::vector<PlanPoint>& V, const std::vector<size_t>& ring, PlanPoint p, PlanPoint q) {
  for (size_t i = 0; i < ring.size(); ++i)
    if (segmentsTouch(p, q, V[ring[i]], V[ring[(i + 1) % ring.size()]])) return true;
  return false;
}

// Joins each hole to the outer ring by a two-way bridge (hole with the largest x first, to the
// nearest visible node), giving one weakly simple ring.
bool bridgeHoles(const std::vector<PlanPoint>& V, std::vector<size_t>& ring, std::vector<std::vector<size_t>> holes) {
  auto maxX = [&](const std::vector<size_t>& h) {
    size_t best = 0;
    for (size_t i = 1; i < h.size(); ++i)
      if (V[h[i]].x > V[h[best]].x) best = i;
    return best;
  };
  std::sort(holes.begin(), holes.end(), [&](const auto& a, const auto& b) { return V[a[maxX(a)]].x > V[b[maxX(b)]].x; });
  for (size_t h = 0; h < holes.size(); ++h) {
    const std::vector<size_t>& hole = holes[h];
    const size_t m = maxX(hole);
    const PlanPoint pm = V[hole[m]];
    const PlanPoint hPrev = V[hole[(m + hole.size() - 1) % hole.size()]], hNext = V[hole[(m + 1) % hole.size()]];
    std::vector<size_t> order(ring.size());
    for (size_t j = 0; j < ring.size(); ++j) order[j] = j;
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
      return length(sub(V[ring[a]], pm)) < length(sub(V[ring[b]], pm));
    });
    bool bridged = false;
    for (size_t j : order) {
      const PlanPoint pj = V[ring[j]];
      const PlanPoint jPrev = V[ring[(j + ring.size() - 1) % ring.size()]], jNext = V[ring[(j + 1) % ring.size()]];
      const bool touching = samePoint(pj, pm);
      if (!touching) {
        if (!insideWedge(hPrev, pm, hNext, sub(pj, pm)) || !insideWedge(jPrev, pj, jNext, sub(pm, pj))) continue;
        bool blocked = crossesRing(V, ring, pm, pj);
        for (size_t k = h; k < holes.size() && !blocked; ++k) blocked = crossesRing(V, holes[k], pm, pj);
        if (blocked) continue;
      } else if (!insideWedge(jPrev, pj, jNext, sub(hNext, pj))) {
        continue;
      }
      std::vector<size_t> merged(ring.begin(), ring.begin() + std::ptrdiff_t(j) + 1);
      for (size_t k = 0; k <= hole.size(); ++k) merged.push_back(hole[(m + k) % hole.size()]);
      merged.insert(merged.end(), ring.begin() + std::ptrdiff_t(j), ring.end());
      ring.clear();
      for (size_t id : merged)
        if (ring.empty() || ring.back() != id) ring.push_back(id);
      while (ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();
      bridged = true;
      break;
    }
    if (!bridged) return false;
  }
  return true;
}

bool inTriangle(PlanPoint p, PlanPoint a, PlanPoint b, PlanPoint c) {
  // Inclusive of the edges: a vertex on the new diagonal must block the ear too.
  const double tol = kGraphToleranceMm;
  auto side = [&](PlanPoint s, PlanPoint e) {
    const double len = length(sub(e, s));
    return cross(sub(e, s), sub(p, s)) / len;
  };
  return side(a, b) >= -tol && side(b, c) >= -tol && side(c, a) >= -tol;
}

bool earClip(const std::vector<PlanPoint>& V, const std::vector<size_t>& ring, size_t patch, std::vector<Triangle>& out) {
  const size_t n = ring.size();
  std::vector<size_t> prev(n), next(n);
  for (size_t i = 0; i < n; ++i) prev[i] = (i + n - 1) % n, next[i] = (i + 1) % n;
  std::vector<bool> alive(n, true);
  size_t remaining = n, cur = 0, stall = 0;
  auto convex = [&](size_t i) {
    const PlanPoint a = V[ring[prev[i]]], b = V[ring[i]], c = V[ring[next[i]]];
    const double la = length(sub(b, a)), lc = length(sub(c, b));
    return la > 0 && lc > 0 && cross3(a, b, c) / (la * lc) > 1e-9;
  };
  auto isEar = [&](size_t i) {
    if (!convex(i)) return false;
    const PlanPoint a = V[ring[prev[i]]], b = V[ring[i]], c = V[ring[next[i]]];
    const Box box{std::fmin(a.x, std::fmin(b.x, c.x)) - kGraphToleranceMm, std::fmin(a.u, std::fmin(b.u, c.u)) - kGraphToleranceMm,
                  std::fmax(a.x, std::fmax(b.x, c.x)) + kGraphToleranceMm, std::fmax(a.u, std::fmax(b.u, c.u)) + kGraphToleranceMm};
    for (size_t k = next[next[i]]; k != prev[i]; k = next[k]) {
      const PlanPoint p = V[ring[k]];
      if (!box.contains(p) || samePoint(p, a) || samePoint(p, b) || samePoint(p, c)) continue;
      if (inTriangle(p, a, b, c)) return false;
    }
    return true;
  };
  while (remaining > 3) {
    if (isEar(cur)) {
      out.push_back({{ring[prev[cur]], ring[cur], ring[next[cur]]}, patch});
      alive[cur] = false;
      next[prev[cur]] = next[cur];
      prev[next[cur]] = prev[cur];
      --remaining;
      cur = prev[cur];
      stall = 0;
      continue;
    }
    cur = next[cur];
    if (++stall > remaining) return false;
  }
  if (convex(cur)) out.push_back({{ring[prev[cur]], ring[cur], ring[next[cur]]}, patch});
  return true;
}

// The angle at `corner` between the directions to a and b, 0..pi.
double angleAt(PlanPoint corner, PlanPoint a, PlanPoint b) {
  const PlanPoint da = sub(a, corner), db = sub(b, corner);
  return std::atan2(std::fabs(cross(da, db)), dot(da, db));
}

// Length over width of triangle abc: its longest side over the height on that side.
double lengthOverWidth(PlanPoint a, PlanPoint b, PlanPoint c) {
  const double longest = std::fmax(length(sub(b, a)), std::fmax(length(sub(c, b)), length(sub(a, c))));
  return longest * longest / std::fabs(cross3(a, b, c));
}

// One patch's triangles [first, end) made into a good triangulation:
// - Lawson flips: a diagonal whose two facing angles sum to more than pi is replaced by the other
//   diagonal of its quadrilateral when that is strictly convex. Any triangulation of a polygon
//   reaches the constrained Delaunay one this way (the ring edges are the constraints), which
//   maximises the smallest angle over all triangulations of the same vertices.
// - Interior refinement: a triangle thinner than kMaxInteriorRatio whose longest side is a
//   diagonal gets that diagonal split at its midpoint (a new vertex inside the patch), then
//   flips again. Thinness across the middle of a patch is never forced by its shape, so only a
//   triangle whose longest side lies on the patch's outline stays thin; the outline is shared
//   with the neighbouring patches and the drawn lines, and is left as the designer made it.
// Ear clipping alone leaves slivers that physics consumers of the FOLD file (bar-and-hinge
// solvers, which stiffen as 1 / width) cannot integrate.
class PatchTriangulation {
 public:
  static constexpr double kMaxInteriorRatio = 4;

  PatchTriangulation(std::vector<PlanPoint>& V, const std::vector<std::vector<size_t>>& rings, std::vector<Triangle>& triangles,
                     size_t first)
      : V_(V), triangles_(triangles), first_(first) {
    for (const auto& ring : rings)
      for (size_t i = 0; i < ring.size(); ++i) constrained_.insert(orderedPair(ring[i], ring[(i + 1) % ring.size()]));
    for (size_t t = first; t < triangles.size(); ++t) {
      index(t);
      for (size_t k = 0; k < 3; ++k) pending_.push_back(side(t, k));
    }
    // Each refinement halves a diagonal; the cap only bounds the work on pathological rings.
    attemptBudget_ = std::min<size_t>(4 * (triangles.size() - first) + 64, 2048);
  }

  void run() {
    flipAll();
    for (size_t attempts = 0; attempts < attemptBudget_; ++attempts) {
      const std::optional<Thin> thin = thinDiagonal();
      if (!thin) break;
      // The split is kept when the triangles around the new vertex, after the flips, are all
      // clearly less thin than the triangle it was for; in a strip between two long outline
      // edges they are not (the outline stays as long, the width halves), and the strip keeps
      // its two triangles.
      const std::vector<Triangle> saved(triangles_.begin() + std::ptrdiff_t(first_), triangles_.end());
      const size_t vertexCount = V_.size();
      const size_t m = split(thin->diagonal);
      flipAll();
      if (worstAround(m) < 0.9 * thin->ratio) continue;
      triangles_.resize(first_);
      triangles_.insert(triangles_.end(), saved.begin(), saved.end());
      V_.resize(vertexCount);
      triangleOf_.clear();
      for (size_t t = first_; t < triangles_.size(); ++t) index(t);
      kept_.insert(thin->diagonal);
    }
  }

 private:
  std::pair<size_t, size_t> side(size_t t, size_t k) const {
    return orderedPair(triangles_[t].v[k], triangles_[t].v[(k + 1) % 3]);
  }
  void index(size_t t) {
    for (size_t k = 0; k < 3; ++k) triangleOf_[{triangles_[t].v[k], triangles_[t].v[(k + 1) % 3]}] = t;
  }
  void unindex(size_t t) {
    for (size_t k = 0; k < 3; ++k) triangleOf_.erase({triangles_[t].v[k], triangles_[t].v[(k + 1) % 3]});
  }
  // Replaces two triangles that share a side; both are unindexed first, since the new ones may
  // take over each other's sides.
  void replace(size_t t1, std::array<size_t, 3> v1, size_t t2, std::array<size_t, 3> v2) {
    unindex(t1);
    unindex(t2);
    triangles_[t1].v = v1;
    triangles_[t2].v = v2;
    index(t1);
    index(t2);
  }
  size_t opposite(size_t t, size_t a, size_t b) const {
    for (size_t v : triangles_[t].v)
      if (v != a && v != b) return v;
    return a;
  }

  void flipAll() {
    // Each flip raises the sorted angle vector strictly, so this ends; the cap only guards
    // against rounding cycling on cocircular points.
    size_t budget = 64 * (triangles_.size() - first_) + 64;
    while (!pending_.empty() && budget-- > 0) {
      const auto [a, b] = pending_.back();
      pending_.pop_back();
      if (constrained_.count({a, b})) continue;
      const auto left = triangleOf_.find({a, b}), right = triangleOf_.find({b, a});
      if (left == triangleOf_.end() || right == triangleOf_.end()) continue;
      const size_t t1 = left->second, t2 = right->second;
      const size_t c = opposite(t1, a, b), d = opposite(t2, b, a);  // c left of a->b, d right
      if (c == d || triangleOf_.count({c, d}) || triangleOf_.count({d, c})) continue;
      const PlanPoint pa = V_[a], pb = V_[b], pc = V_[c], pd = V_[d];
      if (angleAt(pc, pa, pb) + angleAt(pd, pa, pb) <= kPi + 1e-9) continue;
      // Strictly convex quadrilateral a, d, b, c: both new triangles keep an area well above
      // rounding, relative to their size.
      const double scale = dot(sub(pc, pd), sub(pc, pd)) + dot(sub(pa, pb), sub(pa, pb));
      if (cross3(pa, pd, pc) <= 1e-12 * scale || cross3(pd, pb, pc) <= 1e-12 * scale) continue;
      replace(t1, {a, d, c}, t2, {d, b, c});
      for (const auto& outer : {orderedPair(a, d), orderedPair(d, b), orderedPair(b, c), orderedPair(c, a)}) pending_.push_back(outer);
    }
    pending_.clear();
  }

  struct Thin {
    std::pair<size_t, size_t> diagonal;  // its longest side
    double ratio = 0;
  };

  // The thinnest triangle too thin whose longest side is a diagonal long enough to split
  // without making vertices the graph tolerance would merge.
  std::optional<Thin> thinDiagonal() const {
    std::optional<Thin> found;
    double worst = kMaxInteriorRatio;
    for (size_t t = first_; t < triangles_.size(); ++t) {
      const auto& v = triangles_[t].v;
      const double ratio = lengthOverWidth(V_[v[0]], V_[v[1]], V_[v[2]]);
      if (ratio <= worst) continue;
      size_t longest = 0;
      for (size_t k = 1; k < 3; ++k)
        if (length(sub(V_[v[(k + 1) % 3]], V_[v[k]])) > length(sub(V_[v[(longest + 1) % 3]], V_[v[longest]]))) longest = k;
      const auto ends = side(t, longest);
      if (constrained_.count(ends) || kept_.count(ends) || !triangleOf_.count(ends) || !triangleOf_.count({ends.second, ends.first}) ||
          length(sub(V_[ends.first], V_[ends.second])) < 64 * kGraphToleranceMm)
        continue;
      worst = ratio;
      found = Thin{ends, ratio};
    }
    return found;
  }

  double worstAround(size_t vertex) const {
    double worst = 0;
    for (size_t t = first_; t < triangles_.size(); ++t) {
      const auto& v = triangles_[t].v;
      if (v[0] == vertex || v[1] == vertex || v[2] == vertex) worst = std::fmax(worst, lengthOverWidth(V_[v[0]], V_[v[1]], V_[v[2]]));
    }
    return worst;
  }

  // Splits diagonal a-b at its midpoint m: triangles (a, b, c) and (b, a, d) become four.
  size_t split(std::pair<size_t, size_t> diagonal) {
    const auto [a, b] = diagonal;
    const size_t t1 = triangleOf_.at({a, b}), t2 = triangleOf_.at({b, a});
    const size_t c = opposite(t1, a, b), d = opposite(t2, b, a);
    const size_t m = V_.size();
    V_.push_back({(V_[a].x + V_[b].x) / 2, (V_[a].u + V_[b].u) / 2});
    const size_t patch = triangles_[t1].patch;
    replace(t1, {a, m, c}, t2, {b, m, d});
    triangles_.push_back({{m, b, c}, patch});
    index(triangles_.size() - 1);
    triangles_.push_back({{m, a, d}, patch});
    index(triangles_.size() - 1);
    for (const auto& outer : {orderedPair(b, c), orderedPair(c, a), orderedPair(a, d), orderedPair(d, b), orderedPair(m, c), orderedPair(m, d)})
      pending_.push_back(outer);
    return m;
  }

  std::vector<PlanPoint>& V_;
  std::vector<Triangle>& triangles_;
  const size_t first_;
  std::set<std::pair<size_t, size_t>> constrained_;
  std::map<std::pair<size_t, size_t>, size_t> triangleOf_;  // directed side -> triangle
  std::vector<std::pair<size_t, size_t>> pending_;          // sides to test for a flip
  std::set<std::pair<size_t, size_t>> kept_;                // diagonals a split would not help
  size_t attemptBudget_ = 0;
};

}  // namespace

Status validatePlanForExport(const Plan& plan) {
  auto bad = [](const std::string& what) { return Status(ErrorCode::InvalidArgument, what); };
  for (double v : {plan.widthMm, plan.backHeightMm, plan.floorDepthMm})
    if (!std::isfinite(v) || v <= 0)
      return bad("card dimensions must be finite and positive, got width " + mm(plan.widthMm) + ", back " +
                 mm(plan.backHeightMm) + ", floor " + mm(plan.floorDepthMm) + " mm");
  if (plan.sheet.size() < 3 || !finiteRing(plan.sheet)) return bad("the sheet outline needs 3 or more finite points");
  if (plan.patches.empty()) return bad("the plan has no patches");
  for (const Patch& p : plan.patches) {
    if (p.polygon.outer.size() < 3 || !finiteRing(p.polygon.outer) ||
        !std::all_of(p.polygon.holes.begin(), p.polygon.holes.end(), [](const PlanRing& r) { return r.size() >= 3 && finiteRing(r); }))
      return bad("patch " + std::to_string(p.id) + " has a ring with fewer than 3 points or a non-finite point");
  }
  for (size_t h = 0; h < plan.holes.size(); ++h)
    if (plan.holes[h].outer.size() < 3 || !finiteRing(plan.holes[h].outer))
      return bad("hole " + std::to_string(h) + " has a ring with fewer than 3 points or a non-finite point");
  for (const Fold& f : plan.folds)
    if (!finitePoint(f.a) || !finitePoint(f.b)) return bad("fold " + std::to_string(f.id) + " has a non-finite end");
  for (size_t c = 0; c < plan.cuts.size(); ++c)
    if (plan.cuts[c].points.size() < 2 || !std::all_of(plan.cuts[c].points.begin(), plan.cuts[c].points.end(), finitePoint))
      return bad("cut " + std::to_string(c) + " needs 2 or more finite points");
  return Status::ok();
}

PlanGraph buildPlanGraph(const Plan& plan) { return GraphBuilder(plan).build(); }

Result<std::vector<Triangle>> triangulatePatches(const Plan& plan, PlanGraph& graph) {
  std::vector<Triangle> triangles;
  std::map<std::pair<size_t, size_t>, bool> known;
  for (const GraphEdge& e : graph.edges) known[{e.a, e.b}] = true;
  for (size_t p = 0; p < graph.patchRings.size(); ++p) {
    const auto& rings = graph.patchRings[p];
    if (rings.empty()) continue;
    std::vector<size_t> ring = rings[0];
    const std::vector<std::vector<size_t>> holes(rings.begin() + 1, rings.end());
    const size_t first = triangles.size();
    if (!bridgeHoles(graph.vertices, ring, holes) || !earClip(graph.vertices, ring, p, triangles))
      return Status(ErrorCode::Internal, "patch " + std::to_string(plan.patches[p].id) +
                                             " cannot be triangulated; its rings cross or touch themselves");
    PatchTriangulation(graph.vertices, rings, triangles, first).run();
    for (size_t t = first; t < triangles.size(); ++t)
      for (int k = 0; k < 3; ++k) {
        const auto key = orderedPair(triangles[t].v[size_t(k)], triangles[t].v[size_t((k + 1) % 3)]);
        if (known.emplace(key, true).second) graph.edges.push_back({key.first, key.second, EdgeKind::Flat, false});
      }
  }
  return triangles;
}

PlanLines planLines(const PlanGraph& graph) {
  // Chains the edges of one layer into maximal paths: open chains run between vertices whose
  // layer degree is not 2, the rest are closed loops.
  auto chain = [&](const std::vector<const GraphEdge*>& edges) {
    std::map<size_t, std::vector<size_t>> incident;
    for (size_t i = 0; i < edges.size(); ++i) incident[edges[i]->a].push_back(i), incident[edges[i]->b].push_back(i);
    std::vector<bool> used(edges.size(), false);
    std::vector<LinePath> open, closed;
    // Points where the path goes straight on are split points of other lines; drawn paths skip
    // them (cutters handle one long line better than many short ones).
    auto straightened = [](LinePath path) {
      std::vector<PlanPoint> kept;
      const size_t n = path.points.size();
      for (size_t i = 0; i < n; ++i) {
        const bool end = !path.closed && (i == 0 || i + 1 == n);
        const PlanPoint a = path.points[(i + n - 1) % n], b = path.points[i], c = path.points[(i + 1) % n];
        const PlanPoint ab = sub(b, a), bc = sub(c, b);
        if (end || n < 3 || std::fabs(cross(ab, bc)) > 1e-9 * length(ab) * length(bc) || dot(ab, bc) <= 0) kept.push_back(b);
      }
      path.points = std::move(kept);
      return path;
    };
    auto walk = [&](size_t start, size_t edge) {
      LinePath path;
      size_t at = start;
      path.points.push_back(graph.vertices[at]);
      while (true) {
        used[edge] = true;
        at = edges[edge]->a == at ? edges[edge]->b : edges[edge]->a;
        if (at == start) {
          path.closed = true;
          break;
        }
        path.points.push_back(graph.vertices[at]);
        const auto& around = incident[at];
        if (around.size() != 2) break;
        const size_t nextEdge = around[0] == edge ? around[1] : around[0];
        if (used[nextEdge]) break;
        edge = nextEdge;
      }
      return path;
    };
    for (const auto& [vertex, around] : incident)
      if (around.size() != 2)
        for (size_t e : around)
          if (!used[e]) open.push_back(straightened(walk(vertex, e)));
    for (const auto& [vertex, around] : incident)
      for (size_t e : around)
        if (!used[e]) {
          LinePath path = straightened(walk(vertex, e));
          (path.closed ? closed : open).push_back(std::move(path));
        }
    return std::make_pair(std::move(closed), std::move(open));
  };
  std::vector<const GraphEdge*> holeEdges, cutEdges, sheetEdges, mountainEdges, valleyEdges;
  for (const GraphEdge& e : graph.edges) {
    if (e.kind == EdgeKind::Boundary) (e.onSheet ? sheetEdges : holeEdges).push_back(&e);
    if (e.kind == EdgeKind::Cut) cutEdges.push_back(&e);
    if (e.kind == EdgeKind::Mountain) mountainEdges.push_back(&e);
    if (e.kind == EdgeKind::Valley) valleyEdges.push_back(&e);
  }
  PlanLines lines;
  auto append = [](std::vector<LinePath>& to, std::pair<std::vector<LinePath>, std::vector<LinePath>> paths) {
    for (auto& p : paths.first) to.push_back(std::move(p));
    for (auto& p : paths.second) to.push_back(std::move(p));
  };
  append(lines.innerCuts, chain(holeEdges));
  append(lines.innerCuts, chain(cutEdges));
  append(lines.outline, chain(sheetEdges));
  append(lines.mountains, chain(mountainEdges));
  append(lines.valleys, chain(valleyEdges));
  return lines;
}

const InkStyle& inkStyle(Ink ink) {
  static const InkStyle kCut{0.3, {}, {0, 0, 0}};
  static const InkStyle kMountain{0.3, {4, 1.2, 0.6, 1.2}, {0.85, 0, 0}};
  static const InkStyle kValley{0.3, {3, 1.5}, {0, 0, 0.85}};
  static const InkStyle kGuide{0.2, {}, {0.35, 0.35, 0.35}};
  switch (ink) {
    case Ink::Cut: return kCut;
    case Ink::Mountain: return kMountain;
    case Ink::Valley: return kValley;
    case Ink::Guide: return kGuide;
  }
  return kGuide;
}

void drawCard(Drawing& drawing, const PlanLines& lines, const Plan& plan, double originX, double originY, double tickMm) {
  auto add = [&](Ink ink, const std::vector<LinePath>& paths) {
    for (const LinePath& path : paths) {
      Stroke stroke{ink, path};
      for (PlanPoint& p : stroke.path.points) p = {p.x + originX, p.u + originY};
      drawing.strokes.push_back(std::move(stroke));
    }
  };
  add(Ink::Valley, lines.valleys);
  add(Ink::Mountain, lines.mountains);
  add(Ink::Cut, lines.innerCuts);
  add(Ink::Cut, lines.outline);
  if (tickMm <= 0) return;
  // Ticks rather than a line across the card: where a structure crosses u = 0 there is no fold.
  for (const auto& [from, to] : {std::pair{-1 - tickMm, -1.0}, std::pair{plan.widthMm + 1, plan.widthMm + 1 + tickMm}})
    drawing.strokes.push_back({Ink::Guide, {{{originX + from, originY}, {originX + to, originY}}, false}});
}

namespace {

const char* kHowTo[] = {
    "1. Score every fold line with a blunt stylus against a steel ruler.",
    "2. Cut the solid lines with a craft knife: inner openings first, the card outline last.",
    "3. Fold the central fold gently while pushing the pop-up out: valley folds (dashed) bend",
    "   towards you, mountain folds (dash-dot) away from you, seen from the printed side.",
    "4. Close the card flat to set the creases, then open it to 90 degrees to stand it up.",
};
constexpr double kTextMm = 3.2;
constexpr double kLineMm = 4.6;
constexpr double kSquareMm = 25;

}  // namespace

double notesHeightMm(const std::string& title) {
  return (title.empty() ? 0 : 8) + kSquareMm + 6 + 2 * kLineMm + double(std::size(kHowTo)) * kLineMm;
}

void drawNotes(Drawing& drawing, double left, double top, const std::string& title) {
  double y = top;
  if (!title.empty()) {
    drawing.labels.push_back({left, y - 5, 5, title});
    y -= 8;
  }
  // The check square, on its own so that it can be measured with a ruler.
  const double s = kSquareMm;
  drawing.strokes.push_back({Ink::Guide, {{{left, y - s}, {left + s, y - s}, {left + s, y}, {left, y}}, true}});
  drawing.labels.push_back({left + 6.5, y - s / 2 - 1.2, kTextMm, "25 mm"});
  // The legend beside it: a sample of each line style.
  const std::pair<Ink, const char*> legend[] = {{Ink::Cut, "cut (solid)"},
                                                {Ink::Mountain, "mountain fold (dash-dot): folds away from you"},
                                                {Ink::Valley, "valley fold (dashed): folds towards you"}};
  double ly = y - 5;
  for (const auto& [ink, text] : legend) {
    drawing.strokes.push_back({ink, {{{left + s + 8, ly}, {left + s + 30, ly}}, false}});
    drawing.labels.push_back({left + s + 33, ly - 1.1, kTextMm, text});
    ly -= 7.5;
  }
  y -= s + 6;
  drawing.labels.push_back({left, y, kTextMm, "Print at 100 % / Actual size (turn off 'fit to page'); the square must measure 25 mm."});
  y -= 2 * kLineMm;
  for (const char* line : kHowTo) {
    drawing.labels.push_back({left, y, kTextMm, line});
    y -= kLineMm;
  }
}

std::string formatMm(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.4f", std::fabs(v) < 5e-5 ? 0.0 : v);
  std::string s = buffer;
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

}  // namespace popcard::detail
