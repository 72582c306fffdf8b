// checkFoldability: spec 2.3 (V1-V5), 2.8 (B-F block test) and the plan geometry they rely on.
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <string>

#include "checks_detail.h"
#include "plan_geometry.h"
#include "popcard/checks.h"

namespace popcard {

using detail::at;
using detail::Box;
using detail::BoxGrid;
using detail::Edge;
using detail::mm;

namespace {

bool finite(PlanPoint p) { return std::isfinite(p.x) && std::isfinite(p.u); }
bool finite(Point3 p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }
std::string patchName(int32_t id) { return "patch " + std::to_string(id); }
std::string foldName(int32_t id) { return "fold " + std::to_string(id); }

// A patch or a hole: a piece of the sheet with its rings oriented region-on-the-left.
struct Region {
  int32_t patchId = 0;  // for patches
  size_t holeIndex = 0;  // for holes
  bool isHole = false;
  std::vector<PlanRing> rings;
  std::vector<Edge> edges;
  Box box;
  std::string name() const {
    return isHole ? "hole " + std::to_string(holeIndex) : patchName(patchId);
  }
};

class Checker {
 public:
  Checker(const Plan& plan, const CheckOptions& options)
      : plan_(plan), options_(options), tol_(options.toleranceMm), parallelRules_(!options.allowNonParallel || isParallelPlan()) {}

  FoldabilityReport run() {
    checkReferences();
    buildRegions();
    checkPlanes();
    if (!regions_.empty()) {
      indexEdges();
      checkOverlaps();
      checkCoverage();
      checkFolds();
      checkCuts();
    }
    checkBlock();
    if (options_.allowNonParallel) {
      bool sound = true;
      for (const Violation& v : report_.violations)
        sound = sound && !(v.kind == ViolationKind::BadReference || v.kind == ViolationKind::BadGeometry ||
                           v.kind == ViolationKind::Overlap || v.kind == ViolationKind::Uncovered ||
                           v.kind == ViolationKind::FoldNotOnBoundary || v.kind == ViolationKind::MisplacedFold);
      // The motion stands on the plan geometry: judge it only where that is sound.
      if (sound) detail::checkMotion(plan_, options_, report_);
    }
    return std::move(report_);
  }

 private:
  // Every patch on a V/H plane and every fold along x: the parallel rules apply.
  bool isParallelPlan() const {
    for (const Patch& p : plan_.patches)
      if (!parallelPlaneOf(p.frame, options_.toleranceMm)) return false;
    for (const Fold& f : plan_.folds)
      if (std::fabs(f.b.u - f.a.u) > options_.toleranceMm) return false;
    return true;
  }

  void add(ViolationKind kind, std::vector<int32_t> patches, std::vector<int32_t> folds,
           std::string message) {
    report_.violations.push_back({kind, std::move(patches), std::move(folds), std::move(message)});
  }

  // Ids, roles and fold references; remembers which patches and folds are usable.
  void checkReferences() {
    std::map<int32_t, size_t> seen;
    for (size_t i = 0; i < plan_.patches.size(); ++i) {
      const Patch& p = plan_.patches[i];
      if (!seen.emplace(p.id, i).second)
        add(ViolationKind::BadReference, {p.id}, {}, "two patches have the id " + std::to_string(p.id));
      else
        indexOf_[p.id] = i;
      if (p.role == PatchRole::Back) backs_.push_back(i);
      if (p.role == PatchRole::Floor) floors_.push_back(i);
    }
    if (backs_.size() != 1 || floors_.size() != 1)
      add(ViolationKind::BadReference, {}, {},
          "the plan needs exactly one back and one floor patch; it has " +
              std::to_string(backs_.size()) + " back and " + std::to_string(floors_.size()) +
              " floor patches");
    std::set<int32_t> foldIds;
    for (const Fold& f : plan_.folds) {
      if (!foldIds.insert(f.id).second)
        add(ViolationKind::BadReference, {}, {f.id}, "two folds have the id " + std::to_string(f.id));
      const bool known = indexOf_.count(f.patchA) && indexOf_.count(f.patchB);
      if (!known)
        add(ViolationKind::BadReference, {}, {f.id},
            foldName(f.id) + " joins unknown patch " +
                std::to_string(indexOf_.count(f.patchA) ? f.patchB : f.patchA));
      else if (f.patchA == f.patchB)
        add(ViolationKind::BadReference, {f.patchA}, {f.id},
            foldName(f.id) + " joins " + patchName(f.patchA) + " to itself");
      if (!finite(f.a) || !finite(f.b))
        add(ViolationKind::BadGeometry, {}, {f.id}, foldName(f.id) + " has a non-finite endpoint");
      else if (detail::length(detail::sub(f.b, f.a)) <= tol_)
        add(ViolationKind::BadGeometry, {}, {f.id}, foldName(f.id) + " has no length");
      else if (known && f.patchA != f.patchB)
        usableFolds_.push_back(&f);
    }
  }

  bool ringOk(const PlanRing& ring) const {
    return ring.size() >= 3 && std::all_of(ring.begin(), ring.end(), [](PlanPoint p) { return finite(p); }) &&
           std::fabs(ringAreaMm2(ring)) > tol_ * tol_;
  }

  // Regions of every well-formed patch and hole; patches with broken rings are reported and left
  // out of the geometric tests.
  void buildRegions() {
    sheetRings_ = {plan_.sheet};
    sheetOk_ = ringOk(plan_.sheet);
    if (!sheetOk_) add(ViolationKind::BadGeometry, {}, {}, "the sheet outline is not a ring with area");
    const auto make = [&](const PlanPolygon& polygon, Region region) -> bool {
      if (!ringOk(polygon.outer) || !std::all_of(polygon.holes.begin(), polygon.holes.end(),
                                                 [&](const PlanRing& r) { return ringOk(r); }))
        return false;
      region.rings = detail::orientedRings(polygon);
      region.edges = detail::ringEdges(region.rings);
      region.box = Box::of(region.edges[0].a, region.edges[0].a, 0);
      for (const Edge& e : region.edges) region.box.include(Box::of(e.a, e.b, 0));
      regions_.push_back(std::move(region));
      return true;
    };
    for (const Patch& p : plan_.patches) {
      if (!indexOf_.count(p.id) || indexOf_.at(p.id) != size_t(&p - plan_.patches.data())) continue;
      Region region;
      region.patchId = p.id;
      if (!finite(p.frame.originMm) || !finite(p.frame.xAxis) || !finite(p.frame.uAxis) ||
          !make(p.polygon, region)) {
        add(ViolationKind::BadGeometry, {p.id}, {},
            patchName(p.id) + " has a non-finite frame or a ring with fewer than 3 points or no area");
        continue;
      }
      regionOf_[p.id] = regions_.size() - 1;
    }
    for (size_t h = 0; h < plan_.holes.size(); ++h) {
      Region region;
      region.isHole = true;
      region.holeIndex = h;
      if (!make(plan_.holes[h], region))
        add(ViolationKind::BadGeometry, {}, {}, "hole " + std::to_string(h) + " has a broken ring");
    }
    if (!sheetOk_) return;
    for (const Region& r : regions_)
      for (const Edge& e : r.edges)
        if (!insideSheet(e.a)) {
          add(ViolationKind::BadGeometry, r.isHole ? std::vector<int32_t>{} : std::vector<int32_t>{r.patchId},
              {}, r.name() + " reaches outside the sheet at " + at(e.a));
          break;
        }
  }

  bool insideSheet(PlanPoint p) const {
    const auto c = detail::contain(sheetRings_, p);
    return c.inside || c.boundaryDistance <= tol_;
  }

  // V1 (parallel planes, B and F in place), V2 (quadrant), V5 (page), from each frame.
  void checkPlanes() {
    const double closed = std::fmin(plan_.backHeightMm, plan_.floorDepthMm);
    for (const Patch& p : plan_.patches) {
      if (!regionOf_.count(p.id)) continue;
      const auto plane = parallelPlaneOf(p.frame, tol_);
      if (!parallelRules_) {
        // Any OA: only the wedge at 90 degrees here; the motion checks the rest.
      } else if (!plane) {
        add(ViolationKind::NotParallel, {p.id}, {},
            patchName(p.id) + " is on neither a V plane (z = d) nor an H plane (y = h)");
      } else {
        const char* o = plane->orientation == Orientation::V ? "V" : "H";
        if (plane->offsetMm < -tol_)
          add(ViolationKind::NotParallel, {p.id}, {},
              patchName(p.id) + " (" + o + ") has a negative offset " + mm(plane->offsetMm) + " mm");
        const bool backOk = plane->orientation == Orientation::V && std::fabs(plane->offsetMm) <= tol_;
        const bool floorOk = plane->orientation == Orientation::H && std::fabs(plane->offsetMm) <= tol_;
        if ((p.role == PatchRole::Back && !backOk) || (p.role == PatchRole::Floor && !floorOk))
          add(ViolationKind::NotParallel, {p.id}, {},
              patchName(p.id) + (p.role == PatchRole::Back ? " is the back but not on z = 0"
                                                           : " is the floor but not on y = 0"));
      }
      // The conditions are linear in the plan point, so the worst point is a vertex.
      double worstQuadrant = 0, worstPage = 0;
      PlanPoint quadrantAt, pageAt;
      for (const PlanRing& ring : regions_[regionOf_.at(p.id)].rings)
        for (PlanPoint v : ring) {
          const Point3 q = p.frame.map(v);
          const double below = -std::fmin(q.y, q.z);
          if (below > worstQuadrant) worstQuadrant = below, quadrantAt = v;
          const double over = q.y + q.z - closed;
          if (parallelRules_ && p.role == PatchRole::Structure && over > worstPage) worstPage = over, pageAt = v;
        }
      if (worstQuadrant > tol_)
        add(ViolationKind::OutsideQuadrant, {p.id}, {},
            patchName(p.id) + " reaches " + mm(worstQuadrant) + " mm behind the back or below the floor at plan " +
                at(quadrantAt));
      if (worstPage > tol_)
        add(ViolationKind::OutsidePage, {p.id}, {},
            patchName(p.id) + " exceeds the closed card (height + depth <= " + mm(closed) + " mm) by " +
                mm(worstPage) + " mm at plan " + at(pageAt));
    }
  }

  void indexEdges() {
    Box bounds = regions_[0].box;
    for (const Region& r : regions_) bounds.include(r.box);
    for (size_t r = 0; r < regions_.size(); ++r)
      for (size_t e = 0; e < regions_[r].edges.size(); ++e) edgeRefs_.push_back({r, e});
    edgeGrid_ = std::make_unique<BoxGrid>(bounds, edgeRefs_.size());
    for (size_t k = 0; k < edgeRefs_.size(); ++k) {
      const Edge& e = edge(k);
      edgeGrid_->insert(k, Box::of(e.a, e.b, tol_));
    }
  }
  const Edge& edge(size_t k) const { return regions_[edgeRefs_[k].first].edges[edgeRefs_[k].second]; }

  // Two regions overlap iff, just inside some stretch of one's boundary, a point lies strictly
  // inside the other (any overlap region is bounded by such stretches). Each boundary edge is
  // split where other regions' edges meet it so that every stretch lies wholly on one side.
  void checkOverlaps() {
    const double nudge = 2 * tol_;
    std::set<std::pair<size_t, size_t>> reported;
    for (size_t k = 0; k < edgeRefs_.size(); ++k) {
      const size_t owner = edgeRefs_[k].first;
      const Edge& e = edge(k);
      const PlanPoint d = detail::sub(e.b, e.a);
      const double len = detail::length(d);
      if (len <= 4 * tol_) continue;
      const PlanPoint t{d.x / len, d.u / len};
      std::vector<double> cutsAt{0, len};
      for (size_t other : edgeGrid_->query(Box::of(e.a, e.b, tol_))) {
        if (edgeRefs_[other].first == owner) continue;
        const Edge& f = edge(other);
        for (PlanPoint v : {f.a, f.b})
          if (detail::pointSegmentDistance(v, e.a, e.b) <= tol_) cutsAt.push_back(detail::dot(t, detail::sub(v, e.a)));
        if (const auto s = detail::segmentCrossing(e.a, e.b, f.a, f.b)) cutsAt.push_back(*s * len);
      }
      std::sort(cutsAt.begin(), cutsAt.end());
      for (size_t i = 0; i + 1 < cutsAt.size(); ++i) {
        if (cutsAt[i + 1] - cutsAt[i] <= 4 * tol_) continue;
        const PlanPoint mid = detail::addScaled(e.a, t, (cutsAt[i] + cutsAt[i + 1]) / 2);
        const PlanPoint probe = detail::addScaled(mid, {-t.u, t.x}, nudge);
        for (size_t r = 0; r < regions_.size(); ++r) {
          if (r == owner || (regions_[r].isHole && regions_[owner].isHole)) continue;
          if (!regions_[r].box.contains(probe)) continue;
          const auto key = detail::orderedPair(r, owner);
          if (reported.count(key)) continue;
          const auto c = detail::contain(regions_[r].rings, probe);
          if (c.inside && c.boundaryDistance > tol_) {
            reported.insert(key);
            overlapAt_.push_back({key, probe});
          }
        }
      }
    }
    std::sort(overlapAt_.begin(), overlapAt_.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [pair, probe] : overlapAt_) {
      const Region& a = regions_[pair.first];
      const Region& b = regions_[pair.second];
      std::vector<int32_t> ids;
      for (const Region* r : {&a, &b})
        if (!r->isHole) ids.push_back(r->patchId);
      add(ViolationKind::Overlap, ids, {}, a.name() + " and " + b.name() + " overlap near plan " + at(probe));
    }
  }

  // With no overlaps, patches and holes cover the sheet iff their areas add up to its area.
  void checkCoverage() {
    if (!sheetOk_ || !overlapAt_.empty()) return;
    double covered = 0;
    for (const Region& r : regions_) {
      covered += std::fabs(ringAreaMm2(r.rings[0]));
      for (size_t h = 1; h < r.rings.size(); ++h) covered -= std::fabs(ringAreaMm2(r.rings[h]));
    }
    const double sheet = std::fabs(ringAreaMm2(plan_.sheet));
    double perimeter = 0;
    for (const Edge& e : detail::ringEdges(sheetRings_)) perimeter += detail::length(detail::sub(e.b, e.a));
    if (sheet - covered > tol_ * perimeter)
      add(ViolationKind::Uncovered, {}, {},
          mm(sheet - covered) + " mm^2 of the sheet belong to no patch and no hole");
  }

  // Which side of the directed fold (+1 left, -1 right) the patch lies on, or 0 when its boundary
  // does not cover the whole fold on one side.
  int foldSide(const Fold& f, size_t region) const {
    std::vector<std::pair<double, double>> covers;
    bool left = false, right = false;
    const PlanPoint t = detail::sub(f.b, f.a);
    for (size_t k : edgeGrid_->query(Box::of(f.a, f.b, tol_))) {
      if (edgeRefs_[k].first != region) continue;
      double s0 = 0, s1 = 0;
      if (!detail::collinearCover(f.a, f.b, edge(k), tol_, s0, s1)) continue;
      covers.push_back({s0, s1});
      (detail::dot(t, detail::sub(edge(k).b, edge(k).a)) > 0 ? left : right) = true;
    }
    if (left == right) return 0;
    if (!detail::uncoveredStretches(detail::length(t), covers, tol_).empty()) return 0;
    return left ? 1 : -1;
  }

  void checkFolds() {
    for (const Fold* fp : usableFolds_) {
      const Fold& f = *fp;
      if (!regionOf_.count(f.patchA) || !regionOf_.count(f.patchB)) continue;
      const Patch& pa = plan_.patches[indexOf_.at(f.patchA)];
      const Patch& pb = plan_.patches[indexOf_.at(f.patchB)];
      const std::vector<int32_t> ids{f.patchA, f.patchB};
      const std::string where = foldName(f.id) + " " + at(f.a) + "-" + at(f.b) + " between " +
                                patchName(f.patchA) + " and " + patchName(f.patchB);
      // Parallel OA: every hinge runs along the central fold.
      if (parallelRules_ && std::fabs(f.b.u - f.a.u) > tol_)
        add(ViolationKind::NonParallelFold, ids, {f.id}, where + " is not parallel to the central fold");
      const Point3 na = pa.frame.printedNormal(), nb = pb.frame.printedNormal();
      const double sinAngle = std::hypot(na.y * nb.z - na.z * nb.y, na.z * nb.x - na.x * nb.z,
                                         na.x * nb.y - na.y * nb.x);
      const bool sameOrientation = sinAngle < 1e-6;
      if (sameOrientation && parallelRules_)
        add(ViolationKind::SameOrientationFold, ids, {f.id}, where + " joins two parallel planes");
      // Both patches must put the fold at the same place in 3D (V3: row u0 = h - d).
      const double gap = std::fmax(detail::distance3(pa.frame.map(f.a), pb.frame.map(f.a)),
                                   detail::distance3(pa.frame.map(f.b), pb.frame.map(f.b)));
      if ((!sameOrientation || !parallelRules_) && gap > tol_) {
        std::string detailText;
        const auto qa = parallelPlaneOf(pa.frame, tol_), qb = parallelPlaneOf(pb.frame, tol_);
        if (qa && qb && qa->orientation != qb->orientation) {
          const double h = qa->orientation == Orientation::H ? qa->offsetMm : qb->offsetMm;
          const double d = qa->orientation == Orientation::V ? qa->offsetMm : qb->offsetMm;
          detailText = ": it lies at row u = " + mm(f.a.u) + " but h - d = " + mm(h - d);
        }
        add(ViolationKind::MisplacedFold, ids, {f.id},
            where + " is not where the two planes meet (images " + mm(gap) + " mm apart)" + detailText);
      }
      const int sideA = foldSide(f, regionOf_.at(f.patchA));
      const int sideB = foldSide(f, regionOf_.at(f.patchB));
      if (sideA == 0 || sideB == 0 || sideA == sideB) {
        add(ViolationKind::FoldNotOnBoundary, ids, {f.id},
            where + (sideA == 0 || sideB == 0 ? " is not on the boundary of both patches"
                                              : " has both patches on the same side"));
        continue;
      }
      if (sameOrientation) continue;
      // Valley iff B leaves the fold towards A's printed side (a concave corner seen from the
      // printed side); for parallel OA this is Lemma D2: V above H is a valley.
      const PlanPoint t = detail::sub(f.b, f.a);
      const double tl = detail::length(t);
      const PlanPoint intoB{-t.u / tl * sideB, t.x / tl * sideB};
      const Point3 dirB{pb.frame.xAxis.x * intoB.x + pb.frame.uAxis.x * intoB.u,
                        pb.frame.xAxis.y * intoB.x + pb.frame.uAxis.y * intoB.u,
                        pb.frame.xAxis.z * intoB.x + pb.frame.uAxis.z * intoB.u};
      const bool valley = na.x * dirB.x + na.y * dirB.y + na.z * dirB.z > 0;
      const FoldKind expected = valley ? FoldKind::Valley : FoldKind::Mountain;
      if (f.kind != expected)
        add(ViolationKind::WrongAssignment, ids, {f.id},
            where + " is declared " + (f.kind == FoldKind::Valley ? "valley" : "mountain") +
                " but its arrangement makes it a " + (valley ? "valley" : "mountain"));
    }
  }

  // V4: every stretch of a patch boundary is a fold of that patch, a cut or the sheet edge.
  void checkCuts() {
    std::vector<Edge> lines;
    for (const Cut& c : plan_.cuts)
      for (size_t i = 0; i + 1 < c.points.size(); ++i)
        if (finite(c.points[i]) && finite(c.points[i + 1])) lines.push_back({c.points[i], c.points[i + 1]});
    if (sheetOk_)
      for (const Edge& e : detail::ringEdges(sheetRings_)) lines.push_back(e);
    Box bounds = regions_[0].box;
    for (const Region& r : regions_) bounds.include(r.box);
    BoxGrid lineGrid(bounds, lines.size());
    for (size_t i = 0; i < lines.size(); ++i) lineGrid.insert(i, Box::of(lines[i].a, lines[i].b, tol_));
    std::map<int32_t, std::vector<Edge>> foldsOf;
    for (const Fold* f : usableFolds_) {
      foldsOf[f->patchA].push_back({f->a, f->b});
      foldsOf[f->patchB].push_back({f->a, f->b});
    }
    for (const Region& r : regions_) {
      if (r.isHole) continue;
      double missing = 0;
      size_t pieces = 0;
      std::pair<PlanPoint, PlanPoint> first;
      for (const Edge& e : r.edges) {
        std::vector<std::pair<double, double>> covers;
        double s0 = 0, s1 = 0;
        for (size_t i : lineGrid.query(Box::of(e.a, e.b, tol_)))
          if (detail::collinearCover(e.a, e.b, lines[i], tol_, s0, s1)) covers.push_back({s0, s1});
        for (const Edge& f : foldsOf[r.patchId])
          if (detail::collinearCover(e.a, e.b, f, tol_, s0, s1)) covers.push_back({s0, s1});
        const PlanPoint d = detail::sub(e.b, e.a);
        const double len = detail::length(d);
        for (const auto& [g0, g1] : detail::uncoveredStretches(len, covers, tol_)) {
          if (pieces++ == 0)
            first = {detail::addScaled(e.a, d, g0 / len), detail::addScaled(e.a, d, g1 / len)};
          missing += g1 - g0;
        }
      }
      if (pieces > 0)
        add(ViolationKind::MissingCut, {r.patchId}, {},
            patchName(r.patchId) + " has " + std::to_string(pieces) + " boundary stretch(es), " + mm(missing) +
                " mm, that are neither fold, cut nor sheet edge; the first runs " + at(first.first) + "-" +
                at(first.second));
    }
  }

  // Spec 2.8: p lies on a simple B-F path iff it is in the biconnected block of the fold graph
  // (plus a virtual B-F edge) that holds the B-F edge. Hopcroft-Tarjan, iterative so that long
  // chains cannot overflow the (small, wasm) stack.
  void checkBlock() {
    if (backs_.size() != 1 || floors_.size() != 1) return;
    const size_t n = plan_.patches.size();
    std::set<std::pair<size_t, size_t>> pairs;
    const size_t back = backs_[0], floor = floors_[0];
    pairs.insert(detail::orderedPair(back, floor));
    for (const Fold* f : usableFolds_) pairs.insert(detail::orderedPair(indexOf_.at(f->patchA), indexOf_.at(f->patchB)));
    std::vector<std::pair<size_t, size_t>> edges(pairs.begin(), pairs.end());
    const size_t bfEdge = size_t(std::find(edges.begin(), edges.end(), detail::orderedPair(back, floor)) - edges.begin());
    std::vector<std::vector<std::pair<size_t, size_t>>> adjacent(n);  // (neighbour, edge)
    for (size_t e = 0; e < edges.size(); ++e) {
      adjacent[edges[e].first].push_back({edges[e].second, e});
      adjacent[edges[e].second].push_back({edges[e].first, e});
    }
    constexpr size_t kNone = SIZE_MAX;
    std::vector<size_t> disc(n, kNone), low(n, 0);
    std::vector<bool> inBlock(n, false);
    struct Frame {
      size_t vertex, parentEdge, next;
    };
    std::vector<Frame> stack{{back, kNone, 0}};
    std::vector<size_t> edgeStack;
    size_t time = 0;
    disc[back] = low[back] = time++;
    bool found = false;
    while (!stack.empty() && !found) {
      Frame& frame = stack.back();
      const size_t v = frame.vertex;
      if (frame.next < adjacent[v].size()) {
        const auto [w, e] = adjacent[v][frame.next++];
        if (e == frame.parentEdge) continue;
        if (disc[w] == kNone) {
          edgeStack.push_back(e);
          disc[w] = low[w] = time++;
          stack.push_back({w, e, 0});
        } else if (disc[w] < disc[v]) {
          edgeStack.push_back(e);
          low[v] = std::min(low[v], disc[w]);
        }
        continue;
      }
      const size_t parentEdge = frame.parentEdge;
      stack.pop_back();
      if (stack.empty()) break;
      const size_t u = stack.back().vertex;
      low[u] = std::min(low[u], low[v]);
      if (low[v] < disc[u]) continue;
      // u separates v's subtree: the edges above the tree edge (u, v) form one block.
      std::vector<size_t> block;
      size_t top = kNone;
      while (top != parentEdge) {
        top = edgeStack.back();
        edgeStack.pop_back();
        block.push_back(top);
      }
      if (std::find(block.begin(), block.end(), bfEdge) != block.end()) {
        for (size_t e : block) inBlock[edges[e].first] = inBlock[edges[e].second] = true;
        found = true;
      }
    }
    for (size_t i = 0; i < n; ++i)
      if (!inBlock[i])
        add(ViolationKind::NotOnBackFloorPath, {plan_.patches[i].id}, {},
            patchName(plan_.patches[i].id) + " lies on no path of folds from the back to the floor");
  }

  const Plan& plan_;
  const CheckOptions& options_;
  const double tol_;
  const bool parallelRules_;
  FoldabilityReport report_;
  std::map<int32_t, size_t> indexOf_;   // patch id -> index in plan.patches (first of duplicates)
  std::map<int32_t, size_t> regionOf_;  // patch id -> region, for patches with sound geometry
  std::vector<size_t> backs_, floors_;
  std::vector<const Fold*> usableFolds_;
  bool sheetOk_ = false;
  std::vector<PlanRing> sheetRings_;
  std::vector<Region> regions_;
  std::vector<std::pair<size_t, size_t>> edgeRefs_;  // (region, edge)
  std::unique_ptr<BoxGrid> edgeGrid_;
  std::vector<std::pair<std::pair<size_t, size_t>, PlanPoint>> overlapAt_;
};

}  // namespace

const char* violationKindName(ViolationKind kind) {
  switch (kind) {
    case ViolationKind::BadReference: return "BadReference";
    case ViolationKind::BadGeometry: return "BadGeometry";
    case ViolationKind::NotParallel: return "NotParallel";
    case ViolationKind::OutsideQuadrant: return "OutsideQuadrant";
    case ViolationKind::OutsidePage: return "OutsidePage";
    case ViolationKind::Overlap: return "Overlap";
    case ViolationKind::Uncovered: return "Uncovered";
    case ViolationKind::FoldNotOnBoundary: return "FoldNotOnBoundary";
    case ViolationKind::NonParallelFold: return "NonParallelFold";
    case ViolationKind::SameOrientationFold: return "SameOrientationFold";
    case ViolationKind::MisplacedFold: return "MisplacedFold";
    case ViolationKind::WrongAssignment: return "WrongAssignment";
    case ViolationKind::MissingCut: return "MissingCut";
    case ViolationKind::NotOnBackFloorPath: return "NotOnBackFloorPath";
    case ViolationKind::NoMotion: return "NoMotion";
    case ViolationKind::Collision: return "Collision";
    case ViolationKind::NotFlat: return "NotFlat";
  }
  return "Unknown";
}

size_t FoldabilityReport::count(ViolationKind kind) const {
  return size_t(std::count_if(violations.begin(), violations.end(),
                              [&](const Violation& v) { return v.kind == kind; }));
}

Result<FoldabilityReport> checkFoldability(const Plan& plan, const CheckOptions& options) {
  if (!(options.toleranceMm > 0 && options.toleranceMm <= 10))
    return Status(ErrorCode::InvalidArgument, "toleranceMm must be in (0, 10]");
  if (!(options.minHingeLengthMm >= 0 && options.minHingeLengthMm <= 1000))
    return Status(ErrorCode::InvalidArgument, "minHingeLengthMm must be in [0, 1000]");
  if (Status s = detail::validateAngles(options); !s.isOk()) return s;
  return Checker(plan, options).run();
}

}  // namespace popcard
