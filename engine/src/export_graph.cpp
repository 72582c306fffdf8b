#include "export_graph.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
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
  return segmentCrossing(p, q, r, s).has_value();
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
// - Interior refinement: a triangle more than kMaxInteriorRatio times longer than wide whose
//   longest side is a diagonal gets that diagonal split at its midpoint (a new vertex inside
//   the patch), then flips again; the split is undone where it does not help. The outline is
//   shared with the neighbouring patches and the drawn lines and is left as the designer made
//   it, so a narrow strip keeps its thin triangles.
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

constexpr double kTextMm = 3.2;
constexpr double kLineMm = 4.6;
constexpr double kSquareMm = 25;
constexpr double kClearMm = 2;    // placed notes keep this far from every line
constexpr double kGapMm = 4;      // between notes
constexpr double kNarrowMm = 92;   // a column that fits beside a model on the card
constexpr double kSlimMm = 62;     // the slimmest, with its diagram below the text
constexpr double kDiagramWMm = 30, kDiagramHMm = 14;

// Helvetica advance widths come in a few sizes; each class takes about its widest member.
double charEm(char c) {
  if (std::strchr("ijl.,:;'!| ", c)) return 0.28;
  if (std::strchr("frtI()-/", c)) return 0.34;
  if (std::strchr("mwMW%", c)) return 0.95;
  if (c >= 'A' && c <= 'Z') return 0.73;
  return 0.56;
}

std::vector<std::string> wrapped(const std::string& text, double widthMm, double sizeMm) {
  std::vector<std::string> lines;
  std::string line, word;
  std::istringstream words(text);
  while (words >> word) {
    const std::string longer = line.empty() ? word : line + " " + word;
    if (!line.empty() && textWidthMm(longer, sizeMm) > widthMm) lines.push_back(line), line = word;
    else line = longer;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

// One note, drawn with its top-left corner at (0, 0) (y up) inside [0, widthMm] x [-heightMm, 0].
struct Note {
  double widthMm = 0, heightMm = 0;
  Drawing drawing;
  bool keepInks = false;  // line samples that must keep their styles on the card too
};

void line(Drawing& d, Ink ink, std::vector<PlanPoint> points) { d.strokes.push_back({ink, {std::move(points), false}}); }

// Copies a note's drawing moved to (left, top); on the card its ink turns to the guides colour.
void place(Drawing& into, const Note& note, double left, double top, bool onCard) {
  for (Stroke s : note.drawing.strokes) {
    for (PlanPoint& p : s.path.points) p = {p.x + left, p.u + top};
    if (onCard && !note.keepInks && s.ink == Ink::Cut) s.ink = Ink::Guide;
    into.strokes.push_back(std::move(s));
  }
  for (Label l : note.drawing.labels) {
    l.xMm += left, l.yMm += top;
    if (onCard) l.ink = Ink::Guide;
    into.labels.push_back(std::move(l));
  }
}

Note textNote(const std::string& text, double sizeMm) {
  Note n;
  n.widthMm = textWidthMm(text, sizeMm), n.heightMm = sizeMm * 1.3;
  n.drawing.labels.push_back({0, -sizeMm, sizeMm, text});
  return n;
}

Note titleNote(std::string title, double maxWidthMm) {
  while (title.size() > 4 && textWidthMm(title, 5) > maxWidthMm) title = title.substr(0, title.size() - 4) + "...";
  return textNote(title, 5);
}

// The check square on its own, so that it can be measured with a ruler, and the print note.
Note squareNote() {
  Note n;
  const double s = kSquareMm;
  n.drawing.strokes.push_back({Ink::Guide, {{{0, -s}, {s, -s}, {s, 0}, {0, 0}}, true}});
  n.drawing.labels.push_back({6.5, -s / 2 - 1.2, kTextMm, "25 mm"});
  const char* text[] = {"Print at 100 % / Actual size", "(turn off 'fit to page').", "The square must measure 25 mm."};
  double y = -5, width = 0;
  for (const char* t : text) {
    n.drawing.labels.push_back({s + 4, y, kTextMm, t});
    width = std::fmax(width, textWidthMm(t, kTextMm));
    y -= kLineMm;
  }
  n.widthMm = s + 4 + width, n.heightMm = s;
  return n;
}

Note legendNote() {
  Note n;
  n.keepInks = true;
  const std::pair<Ink, const char*> legend[] = {{Ink::Cut, "cut (solid)"},
                                                {Ink::Mountain, "mountain fold (dash-dot): folds away from you"},
                                                {Ink::Valley, "valley fold (dashed): folds towards you"}};
  double y = -3, width = 0;
  for (const auto& [ink, text] : legend) {
    line(n.drawing, ink, {{0, y}, {22, y}});
    n.drawing.labels.push_back({25, y - 1.1, kTextMm, text});
    width = std::fmax(width, 25 + textWidthMm(text, kTextMm));
    y -= 7.5;
  }
  n.widthMm = width, n.heightMm = 2 * 7.5 + 5;
  return n;
}

// The diagrams, drawn in a kDiagramWMm x kDiagramHMm box whose top-left corner is at (x, y).
void foldsDiagram(Drawing& d, double x, double y) {
  // Side views seen edge-on, you above: the dashed valley line bends its sides up towards you,
  // the dash-dot mountain line rises towards you.
  line(d, Ink::Valley, {{x + 1, y - 2}, {x + 6.5, y - 9}, {x + 12, y - 2}});
  line(d, Ink::Mountain, {{x + 17, y - 9}, {x + 22.5, y - 2}, {x + 28, y - 9}});
  d.labels.push_back({x + 1.5, y - 13, 2.4, "valley"});
  d.labels.push_back({x + 16.5, y - 13, 2.4, "mountain"});
}

void popUpDiagram(Drawing& d, double x, double y) {
  // The open card from the side: the back standing, the floor lying, a step popped out between.
  line(d, Ink::Guide, {{x + 3, y - 1}, {x + 3, y - 12}, {x + 29, y - 12}});
  line(d, Ink::Guide, {{x + 3, y - 6}, {x + 11, y - 6}, {x + 11, y - 12}});
  d.labels.push_back({x + 4.5, y - 4, 2.4, "back"});
  d.labels.push_back({x + 15, y - 10.5, 2.4, "floor"});
}

void closeDiagram(Drawing& d, double x, double y) {
  // The card nearly shut around the central fold, its halves pressed together.
  line(d, Ink::Guide, {{x + 27, y - 3.5}, {x + 3, y - 7}, {x + 27, y - 10.5}});
  for (const double sign : {1.0, -1.0}) {
    const double tip = y - 7 + sign * 4.2, tail = tip + sign * 3;
    line(d, Ink::Guide, {{x + 21, tail}, {x + 21, tip}});
    line(d, Ink::Guide, {{x + 19.8, tip + sign * 1.2}, {x + 21, tip}, {x + 22.2, tip + sign * 1.2}});
  }
}

struct Step {
  const char* text;
  void (*diagram)(Drawing&, double, double);
};

const Step kSteps[] = {
    {"Print at 100 % on white card stock (160 to 250 gsm); check that the square measures 25 mm.", nullptr},
    {"Score every fold line, dashed and dash-dot, with a blunt stylus or an empty ballpoint pen against a steel "
     "ruler: press a firm groove, do not cut through.",
     nullptr},
    {"Cut every solid line with a craft knife on a cutting mat: the inner openings first, the card outline last. "
     "Never cut a dashed or dash-dot line.",
     nullptr},
    {"Pre-crease each fold, seen from the printed side: valley folds (blue, dashed) bend towards you, their sides "
     "rising; mountain folds (red, dash-dot) bend away from you, their crease rising.",
     foldsDiagram},
    {"Pop it up: printed side up, fold the central fold as a valley while you push the pieces out from behind, "
     "so every fold bends its own way at once. At 90 degrees the BACK stands up and the FLOOR lies on the table.",
     popUpDiagram},
    {"Close it: fold on until the card lies flat with the pop-up folded inside it, and press to set the creases. "
     "Open it to 90 degrees to show it.",
     closeDiagram},
};

Note stepNote(size_t index, double widthMm) {
  const Step& step = kSteps[index];
  Note n;
  n.widthMm = widthMm;
  // The diagram beside the text, or below it in a narrow column.
  const bool below = widthMm < 80;
  const double textW = widthMm - 5 - (step.diagram && !below ? kDiagramWMm + 3 : 0);
  const std::vector<std::string> lines = wrapped(step.text, textW, kTextMm);
  n.drawing.labels.push_back({0, -kTextMm, kTextMm, std::to_string(index + 1) + "."});
  double y = -kTextMm;
  for (const std::string& l : lines) n.drawing.labels.push_back({5, y, kTextMm, l}), y -= kLineMm;
  n.heightMm = double(lines.size() - 1) * kLineMm + kTextMm + 1;
  if (step.diagram && below) {
    step.diagram(n.drawing, 5, -n.heightMm - 1);
    n.heightMm += 1 + kDiagramHMm;
  } else if (step.diagram) {
    step.diagram(n.drawing, widthMm - kDiagramWMm, 0);
    n.heightMm = std::fmax(n.heightMm, kDiagramHMm);
  }
  return n;
}

struct Box {
  double left, bottom, right, top;
};

// The printable area as a 1 mm grid of cells, each marked when ink or a placed note lies in it;
// a summed-area table answers "is this box clear" in constant time.
class Room {
 public:
  Room(const Paper& paper, double marginMm, const Plan& plan, Box card)
      : plan_(plan), card_(card), print_{marginMm, marginMm, paper.widthMm - marginMm, paper.heightMm - marginMm},
        nx_(size_t(std::ceil(paper.widthMm))), ny_(size_t(std::ceil(paper.heightMm))), cells_(nx_ * ny_, 0) {}

  void block(const Drawing& drawing) {
    for (const Stroke& s : drawing.strokes) {
      const std::vector<PlanPoint>& p = s.path.points;
      const size_t n = p.size() + (s.path.closed ? 1 : 0);
      for (size_t i = 1; i < n; ++i) {
        const PlanPoint a = p[i - 1], b = p[i % p.size()];
        const int steps = int(std::ceil(std::hypot(b.x - a.x, b.u - a.u) / 0.25)) + 1;
        for (int k = 0; k <= steps; ++k) mark(a.x + (b.x - a.x) * k / steps, a.u + (b.u - a.u) * k / steps);
      }
    }
    for (const Label& l : drawing.labels)
      block({l.xMm, l.yMm - 0.3 * l.sizeMm, l.xMm + textWidthMm(l.text, l.sizeMm), l.yMm + l.sizeMm});
  }
  void block(Box b) {
    for (size_t j = row(b.bottom); j < row(b.top) + 1 && j < ny_; ++j)
      for (size_t i = column(b.left); i < column(b.right) + 1 && i < nx_; ++i) cells_[j * nx_ + i] = 1;
    dirty_ = true;
  }

  struct Spot {
    Box box;
    bool onCard = false;
    double cost = 0;
  };

  // The clear w x h box inside `within` (and the printable area) whose top-left corner is
  // nearest `anchor` (with `reading`, next after it in reading order), off the card before on
  // it (never on it unless `mayUseCard`); nothing when no box is clear.
  std::optional<Spot> find(double w, double h, PlanPoint anchor, Box within, bool reading, bool mayUseCard = true) {
    if (dirty_) summed();
    const double left = std::fmax(within.left, print_.left), right = std::fmin(within.right, print_.right);
    const double bottom = std::fmax(within.bottom, print_.bottom), top = std::fmin(within.top, print_.top);
    std::optional<Spot> best;
    for (double x = left; x + w <= right + 1e-9; x += 1)
      for (double y = top; y - h >= bottom - 1e-9; y -= 1) {
        const Box b{x, y - h, x + w, y};
        const bool off = b.right + kClearMm <= card_.left || b.left - kClearMm >= card_.right ||
                         b.top + kClearMm <= card_.bottom || b.bottom - kClearMm >= card_.top;
        const double cost = (reading ? readingCost(x, y, anchor) : std::hypot(x - anchor.x, y - anchor.u)) + (off ? 0 : 1e6);
        if (best && cost >= best->cost) continue;
        if (!clear(b)) continue;
        if (!off && (!mayUseCard || !onBackOrFloor(b))) continue;
        best = Spot{b, !off, cost};
      }
    return best;
  }

 private:
  // Down the column from the anchor, or to the right of it further down; else the top of the
  // nearest other place.
  double readingCost(double x, double y, PlanPoint anchor) const {
    if (y <= anchor.u + 0.5 && x >= anchor.x - 0.5) return anchor.u - y + 2 * (x - anchor.x);
    return 1000 + std::fabs(x - anchor.x) + print_.top - y;
  }
  size_t column(double x) const { return size_t(std::clamp(std::floor(x), 0.0, double(nx_ - 1))); }
  size_t row(double y) const { return size_t(std::clamp(std::floor(y), 0.0, double(ny_ - 1))); }
  void mark(double x, double y) {
    if (x >= 0 && y >= 0 && x < double(nx_) && y < double(ny_)) cells_[row(y) * nx_ + column(x)] = 1;
    dirty_ = true;
  }
  void summed() {
    sums_.assign((nx_ + 1) * (ny_ + 1), 0);
    for (size_t j = 0; j < ny_; ++j)
      for (size_t i = 0; i < nx_; ++i)
        sums_[(j + 1) * (nx_ + 1) + i + 1] = cells_[j * nx_ + i] + sums_[j * (nx_ + 1) + i + 1] +
                                             sums_[(j + 1) * (nx_ + 1) + i] - sums_[j * (nx_ + 1) + i];
    dirty_ = false;
  }
  bool clear(Box b) const {
    const size_t i0 = column(b.left - kClearMm), i1 = column(b.right + kClearMm) + 1;
    const size_t j0 = row(b.bottom - kClearMm), j1 = row(b.top + kClearMm) + 1;
    const auto at = [&](size_t i, size_t j) { return sums_[j * (nx_ + 1) + i]; };
    return at(i1, j1) - at(i0, j1) - at(i1, j0) + at(i0, j0) == 0;
  }
  // A box clear of lines inside the card lies on one piece of paper: the one under its centre.
  bool onBackOrFloor(Box b) const {
    if (b.left < card_.left || b.right > card_.right || b.bottom < card_.bottom || b.top > card_.top) return false;
    const PlanPoint c{(b.left + b.right) / 2 - card_.left, (b.bottom + b.top) / 2 - card_.bottom - plan_.floorDepthMm};
    for (const Patch& patch : plan_.patches) {
      if (patch.role == PatchRole::Structure || !inside(patch.polygon.outer, c)) continue;
      return std::none_of(patch.polygon.holes.begin(), patch.polygon.holes.end(),
                          [&](const PlanRing& hole) { return inside(hole, c); });
    }
    return false;
  }
  static bool inside(const PlanRing& ring, PlanPoint p) {
    bool in = false;
    for (size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++)
      if ((ring[i].u > p.u) != (ring[j].u > p.u) &&
          p.x < ring[j].x + (p.u - ring[j].u) * (ring[i].x - ring[j].x) / (ring[i].u - ring[j].u))
        in = !in;
    return in;
  }

  const Plan& plan_;
  Box card_, print_;
  size_t nx_, ny_;
  std::vector<uint8_t> cells_;
  std::vector<int32_t> sums_;
  bool dirty_ = true;
};

struct Layout {
  Sheet sheet;
  size_t onCard = 0;  // notes placed on the card's paper
};

// With `withSteps` false the how-to is left out (and the sheet is not complete).
std::optional<Layout> layoutOn(const Plan& plan, const PlanLines& lines, const Paper& paper, double m,
                               const std::string& title, bool withSteps) {
  const double cardW = plan.widthMm, cardH = plan.backHeightMm + plan.floorDepthMm, slack = 1e-6;
  const double printW = paper.widthMm - 2 * m, printH = paper.heightMm - 2 * m;
  if (cardW > printW + slack || cardH > printH + slack) return std::nullopt;
  const double left = m + (printW - cardW) / 2, bottom = m + (printH - cardH) / 2, fold = bottom + plan.floorDepthMm;
  Layout out;
  out.sheet.paper = paper;
  out.sheet.cardOriginXMm = left;
  out.sheet.cardOriginYMm = fold;
  Drawing& drawing = out.sheet.drawing;
  drawCard(drawing, lines, plan, left, fold, std::fmin(5, left - 1));
  Room room(paper, m, plan, {left, bottom, left + cardW, bottom + cardH});
  room.block(drawing);
  const Box anywhere{0, 0, paper.widthMm, paper.heightMm};
  auto put = [&](const Note& note, PlanPoint anchor, Box within, bool reading, bool mayUseCard = true) -> std::optional<Box> {
    const auto spot = room.find(note.widthMm, note.heightMm, anchor, within, reading, mayUseCard);
    if (!spot) return std::nullopt;
    place(drawing, note, spot->box.left, spot->box.top, spot->onCard);
    room.block(spot->box);
    out.onCard += spot->onCard ? 1 : 0;
    return spot->box;
  };

  // Each half's name beside it, within its height, next to the central fold.
  const std::pair<const char*, Box> halves[] = {{"BACK (stands up)", {0, fold, paper.widthMm, bottom + cardH}},
                                                {"FLOOR (lies on the table)", {0, bottom, paper.widthMm, fold}}};
  for (const auto& [text, half] : halves) {
    const Note note = textNote(text, kTextMm);
    const bool back = half.bottom == fold;
    put(note, {left - note.widthMm - kGapMm, back ? fold + note.heightMm + 3 : fold - 3}, half, false);
  }

  // The notes in reading order from the top of the printable area, each placed after the one before.
  bool complete = true;
  PlanPoint anchor{m, paper.heightMm - m};
  const double column = std::fmin(kColumnMm, printW);
  if (!title.empty()) {
    if (const auto box = put(titleNote(title, printW), anchor, anywhere, true)) anchor = {box->left, box->bottom - 2};
    else complete = false;
  }
  const auto square = put(squareNote(), anchor, anywhere, true);
  complete = complete && square;
  // The legend beside the square when it fits right there, else below it.
  const Note legendN = legendNote();
  PlanPoint legendAnchor = square ? PlanPoint{square->left, square->bottom - kGapMm} : anchor;
  if (square) {
    const PlanPoint beside{square->right + 8, square->top};
    const auto spot = room.find(legendN.widthMm, legendN.heightMm, beside, anywhere, true);
    if (spot && spot->cost < 10) legendAnchor = beside;
  }
  const auto legend = put(legendN, legendAnchor, anywhere, true);
  complete = complete && legend;
  if (legend) anchor = {std::fmin(legend->left, square ? square->left : legend->left), legend->bottom - kGapMm};
  else if (square) anchor = {square->left, square->bottom - kGapMm};
  if (!withSteps) {
    out.sheet.complete = false;
    return out;
  }
  // The steps are read before the card is made, not on it: they go off the card or, where the
  // paper around it is too small, to a page of their own (the print SVG leaves them out).
  if (const auto box = put(textNote("How to make the card", 4), anchor, anywhere, true, false)) anchor = {box->left, box->bottom - 1};
  else complete = false;
  for (size_t i = 0; i < std::size(kSteps); ++i) {
    // The widest column that fits soonest after the note before.
    std::optional<Room::Spot> best;
    Note chosen;
    for (const double width : {column, std::fmin(kNarrowMm, column), std::fmin(kSlimMm, column)}) {
      Note note = stepNote(i, width);
      const auto spot = room.find(note.widthMm, note.heightMm, anchor, anywhere, true, false);
      if (spot && (!best || spot->cost < best->cost)) best = spot, chosen = std::move(note);
    }
    if (!best) {
      complete = false;
      continue;
    }
    place(drawing, chosen, best->box.left, best->box.top, best->onCard);
    room.block(best->box);
    out.onCard += best->onCard ? 1 : 0;
    anchor = {best->box.left, best->box.bottom - 2};
  }
  out.sheet.complete = complete;
  return out;
}

}  // namespace

double textWidthMm(const std::string& text, double sizeMm) {
  double em = 0;
  for (char c : text) em += charEm(c);
  return em * sizeMm;
}

Paper paperOf(PageSize size, bool landscape) {
  if (size == PageSize::Letter) return landscape ? Paper{279.4, 215.9, "US Letter", true} : Paper{215.9, 279.4, "US Letter", false};
  return landscape ? Paper{297, 210, "A4", true} : Paper{210, 297, "A4", false};
}

Result<Sheet> layoutSheet(const Plan& plan, PageSize size, double marginMm, const std::string& title) {
  const PlanLines lines = planLines(buildPlanGraph(plan));
  // Portrait before landscape among equals: every note off the card, then every note placed.
  std::optional<Layout> best;
  auto rank = [](const Layout& l) { return l.sheet.complete ? (l.onCard == 0 ? 2 : 1) : 0; };
  for (const bool landscape : {false, true}) {
    std::optional<Layout> layout = layoutOn(plan, lines, paperOf(size, landscape), marginMm, title, true);
    // Half a how-to is worse than none: without room for every step, the sheet has none.
    if (layout && !layout->sheet.complete) layout = layoutOn(plan, lines, paperOf(size, landscape), marginMm, title, false);
    if (layout && (!best || rank(*layout) > rank(*best))) best = std::move(layout);
  }
  if (!best) {
    const Paper p = paperOf(size, false);
    const double m = marginMm;
    return Status(ErrorCode::TooLarge, "the card, " + formatMm(plan.widthMm) + " x " +
                                           formatMm(plan.backHeightMm + plan.floorDepthMm) + " mm, does not fit the " +
                                           formatMm(p.widthMm - 2 * m) + " x " + formatMm(p.heightMm - 2 * m) +
                                           " mm printable area of " + p.name + " (" + formatMm(m) +
                                           " mm margins) in either orientation; use a smaller card or a larger page");
  }
  return std::move(best->sheet);
}

void drawNotes(Drawing& drawing, double left, double top, double widthMm, const std::string& title) {
  double y = top;
  if (!title.empty()) {
    const Note note = titleNote(title, widthMm);
    place(drawing, note, left, y, false);
    y -= note.heightMm + 2;
  }
  const Note square = squareNote(), legend = legendNote();
  place(drawing, square, left, y, false);
  if (square.widthMm + 8 + legend.widthMm <= widthMm) {
    place(drawing, legend, left + square.widthMm + 8, y, false);
    y -= std::fmax(square.heightMm, legend.heightMm) + kGapMm;
  } else {
    y -= square.heightMm + kGapMm;
    place(drawing, legend, left, y, false);
    y -= legend.heightMm + kGapMm;
  }
  const Note heading = textNote("How to make the card", 4);
  place(drawing, heading, left, y, false);
  y -= heading.heightMm + 1;
  for (size_t i = 0; i < std::size(kSteps); ++i) {
    const Note step = stepNote(i, widthMm);
    place(drawing, step, left, y, false);
    y -= step.heightMm + 2;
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
