// The general layer of checkFoldability (checks.h, allowNonParallel; v-folds spec 3.1, 3.8):
// what the plan's motion must do at the sample angles, the closed card and the flat sheet.
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include "checks_detail.h"
#include "export_graph.h"
#include "motion_detail.h"
#include "numbers.h"
#include "plan_geometry.h"
#include "popcard/motion.h"

namespace popcard::detail {

namespace {

std::string deg(double a) { return mm(a) + " deg"; }
std::string patchName(int32_t id) { return "patch " + std::to_string(id); }

struct Triangle3 {
  std::array<Point3, 3> v;
  size_t patch = 0;
  double lo[3], hi[3];
};

// The triangle moved inwards by insetMm on every side (towards its incentre), so that paper
// touching along a hinge, a cut or at a corner does not count as passing through; false when
// nothing is left.
bool inset(std::array<PlanPoint, 3>& t, double insetMm) {
  const double la = length(sub(t[1], t[2])), lb = length(sub(t[2], t[0])), lc = length(sub(t[0], t[1]));
  const double perimeter = la + lb + lc;
  const double area = std::fabs(cross(sub(t[1], t[0]), sub(t[2], t[0]))) / 2;
  if (!(perimeter > 0)) return false;
  const double r = 2 * area / perimeter;
  if (r <= insetMm) return false;
  const PlanPoint centre{(la * t[0].x + lb * t[1].x + lc * t[2].x) / perimeter,
                         (la * t[0].u + lb * t[1].u + lc * t[2].u) / perimeter};
  const double k = (r - insetMm) / r;
  for (PlanPoint& p : t) p = addScaled(centre, sub(p, centre), k);
  return true;
}

// Whether segment p0-p1 passes strictly through triangle t (not touching its plane only at an
// endpoint).
bool segmentThrough(Point3 p0, Point3 p1, const std::array<Point3, 3>& t, Point3 n) {
  const double s0 = dot3(n, sub3(p0, t[0])), s1 = dot3(n, sub3(p1, t[0]));
  if (!((s0 > 0 && s1 < 0) || (s0 < 0 && s1 > 0))) return false;
  const Point3 x = add3(p0, scale3(sub3(p1, p0), s0 / (s0 - s1)));
  for (int k = 0; k < 3; ++k)
    if (dot3(n, cross3(sub3(t[(k + 1) % 3], t[k]), sub3(x, t[k]))) <= 0) return false;
  return true;
}

// Coplanar triangles: overlap in their plane (strictly), by separating axes on the edge normals.
bool coplanarOverlap(const std::array<Point3, 3>& a, const std::array<Point3, 3>& b, Point3 n) {
  for (const auto* t : {&a, &b})
    for (int k = 0; k < 3; ++k) {
      const Point3 axis = cross3(n, sub3((*t)[(k + 1) % 3], (*t)[k]));
      double lo1 = HUGE_VAL, hi1 = -HUGE_VAL, lo2 = HUGE_VAL, hi2 = -HUGE_VAL;
      for (const Point3& p : a) lo1 = std::min(lo1, dot3(axis, p)), hi1 = std::max(hi1, dot3(axis, p));
      for (const Point3& p : b) lo2 = std::min(lo2, dot3(axis, p)), hi2 = std::max(hi2, dot3(axis, p));
      if (hi1 <= lo2 || hi2 <= lo1) return false;
    }
  return true;
}

bool intersect(const Triangle3& a, const Triangle3& b) {
  const Point3 na = cross3(sub3(a.v[1], a.v[0]), sub3(a.v[2], a.v[0]));
  const Point3 nb = cross3(sub3(b.v[1], b.v[0]), sub3(b.v[2], b.v[0]));
  const double la = norm3(na);
  // Distances of b's corners from a's plane decide the easy cases.
  double smin = HUGE_VAL, smax = -HUGE_VAL;
  for (const Point3& p : b.v) {
    const double s = dot3(na, sub3(p, a.v[0])) / la;
    smin = std::min(smin, s), smax = std::max(smax, s);
  }
  constexpr double kCoplanarMm = 1e-9;
  if (smin > kCoplanarMm || smax < -kCoplanarMm) return false;
  if (std::fabs(smin) <= kCoplanarMm && std::fabs(smax) <= kCoplanarMm) return coplanarOverlap(a.v, b.v, na);
  for (int k = 0; k < 3; ++k) {
    if (segmentThrough(a.v[k], a.v[(k + 1) % 3], b.v, nb)) return true;
    if (segmentThrough(b.v[k], b.v[(k + 1) % 3], a.v, na)) return true;
  }
  return false;
}

class MotionChecker {
 public:
  MotionChecker(const Plan& plan, const CheckOptions& options, FoldabilityReport& report)
      : plan_(plan), options_(options), tol_(options.toleranceMm), report_(report) {}

  void run() {
    auto motion = planMotion(plan_, {tol_});
    if (!motion.isOk()) {
      add(ViolationKind::NoMotion, {}, {}, motion.status().message());
      return;
    }
    std::vector<double> down{0}, up{180};
    for (double a : options_.sampleAnglesDeg) (a < 90 ? down : up).push_back(a);
    std::vector<std::pair<double, PlanPose>> poses;
    for (const auto* angles : {&down, &up}) {
      auto batch = motion.value().posesAt(*angles);
      if (batch.isOk()) {
        for (size_t k = 0; k < angles->size(); ++k) poses.push_back({(*angles)[k], batch.value()[k]});
        continue;
      }
      // Keep what can be reached; report the lock nearest 90 degrees once.
      std::vector<double> sorted = *angles;
      std::sort(sorted.begin(), sorted.end(), [](double a, double b) { return std::fabs(a - 90) < std::fabs(b - 90); });
      bool reported = false;
      for (double a : sorted) {
        auto one = motion.value().poseAt(a);
        if (one.isOk()) {
          poses.push_back({a, one.value()});
        } else if (!reported) {
          add(ViolationKind::NoMotion, {}, {}, one.status().message());
          reported = true;
        }
      }
    }
    std::sort(poses.begin(), poses.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    sides_ = foldSides(plan_);
    // A fold the plan checks found bent the wrong way at 90 degrees is reported once.
    for (const Violation& v : report_.violations)
      if (v.kind == ViolationKind::WrongAssignment)
        for (int32_t id : v.foldIds)
          for (size_t k = 0; k < plan_.folds.size(); ++k)
            if (plan_.folds[k].id == id) wrongFold_.insert(k);
    prepareTriangles();
    for (const auto& [angle, pose] : poses) {
      if (angle > 0 && angle < 180) {
        checkFoldAngles(angle, pose);
        checkCollisions(angle, pose);
      }
      checkWedge(angle, pose);
      if (angle == 0) checkClosed(pose);
      if (angle == 180) checkFlat(pose);
    }
  }

 private:
  void add(ViolationKind kind, std::vector<int32_t> patches, std::vector<int32_t> folds, std::string message) {
    report_.violations.push_back({kind, std::move(patches), std::move(folds), std::move(message)});
  }

  size_t indexOf(int32_t id) const { return size_t(plan_.findPatch(id) - plan_.patches.data()); }

  void checkFoldAngles(double angle, const PlanPose& pose) {
    for (size_t k = 0; k < plan_.folds.size(); ++k) {
      if (!sides_.known[k] || wrongFold_.count(k)) continue;
      const Fold& f = plan_.folds[k];
      const PlaneFrame& fa = pose.patches[indexOf(f.patchA)].frame;
      const PlaneFrame& fb = pose.patches[indexOf(f.patchB)].frame;
      const double rho = sides_.leftIsA[k] ? foldAngleDeg(f.a, f.b, fa, fb) : foldAngleDeg(f.a, f.b, fb, fa);
      // A hinge that does not bend at all is no fold; one bending the other way is wrong.
      const bool ok = f.kind == FoldKind::Valley ? rho > 1e-9 : rho < -1e-9;
      if (ok) continue;
      wrongFold_.insert(k);
      add(ViolationKind::WrongAssignment, {f.patchA, f.patchB}, {f.id},
          "fold " + std::to_string(f.id) + " " + at(f.a) + "-" + at(f.b) + " is declared " +
              (f.kind == FoldKind::Valley ? "valley" : "mountain") + " but its fold angle is " + deg(rho) +
              " with the card open at " + deg(angle));
    }
  }

  // Paper in front of the back (z >= 0) and on the inner side of the floor.
  void checkWedge(double angle, const PlanPose& pose) {
    const double t = angle * kPi / 180, c = std::cos(t), s = std::sin(t);
    for (size_t i = 0; i < plan_.patches.size(); ++i) {
      const Patch& p = plan_.patches[i];
      if (p.role != PatchRole::Structure || outside_.count(p.id)) continue;
      for (PlanPoint v : p.polygon.outer) {
        const Point3 q = pose.patches[i].frame.map(v);
        const double out = std::max(-q.z, -(q.y * s - q.z * c));
        if (out <= tol_) continue;
        outside_.insert(p.id);
        add(ViolationKind::OutsideQuadrant, {p.id}, {},
            patchName(p.id) + " leaves the card by " + mm(out) + " mm at plan " + at(v) + " with the card open at " + deg(angle));
        break;
      }
    }
  }

  void checkClosed(const PlanPose& pose) {
    const double top = std::min(plan_.backHeightMm, plan_.floorDepthMm);
    for (size_t i = 0; i < plan_.patches.size(); ++i) {
      const Patch& p = plan_.patches[i];
      if (p.role != PatchRole::Structure) continue;
      for (PlanPoint v : p.polygon.outer) {
        const Point3 q = pose.patches[i].frame.map(v);
        const double over = std::max({q.y - top, -q.x, q.x - plan_.widthMm});
        if (over <= tol_) continue;
        add(ViolationKind::OutsidePage, {p.id}, {},
            patchName(p.id) + " sticks out of the closed card by " + mm(over) + " mm at plan " + at(v) +
                " (closed at (" + mm(q.x) + ", " + mm(q.y) + ") within width " + mm(plan_.widthMm) + " and height " + mm(top) + ")");
        break;
      }
    }
  }

  void checkFlat(const PlanPose& pose) {
    for (size_t i = 0; i < plan_.patches.size(); ++i) {
      const Patch& p = plan_.patches[i];
      for (PlanPoint v : p.polygon.outer) {
        const Point3 q = pose.patches[i].frame.map(v);
        const double off = distance3(q, {v.x, v.u, 0});
        if (off <= tol_) continue;
        add(ViolationKind::NotFlat, {p.id}, {},
            patchName(p.id) + " is " + mm(off) + " mm from its place in the flat sheet at plan " + at(v) + " with the card open flat");
        break;
      }
    }
  }

  void prepareTriangles() {
    if (!validatePlanForExport(plan_).isOk()) return;
    PlanGraph graph = buildPlanGraph(plan_);
    auto triangles = triangulatePatches(plan_, graph);
    if (!triangles.isOk()) {
      add(ViolationKind::BadGeometry, {}, {}, "the patches cannot be triangulated for the collision test: " + triangles.status().message());
      return;
    }
    for (const Triangle& t : triangles.value()) {
      std::array<PlanPoint, 3> corners{graph.vertices[t.v[0]], graph.vertices[t.v[1]], graph.vertices[t.v[2]]};
      if (!inset(corners, tol_)) continue;
      planTriangles_.push_back({corners, t.patch});
    }
  }

  void checkCollisions(double angle, const PlanPose& pose) {
    std::vector<Triangle3> tris;
    tris.reserve(planTriangles_.size());
    for (const auto& [corners, patch] : planTriangles_) {
      Triangle3 t;
      t.patch = patch;
      for (int k = 0; k < 3; ++k) t.v[size_t(k)] = pose.patches[patch].frame.map(corners[size_t(k)]);
      for (int d = 0; d < 3; ++d) {
        const auto c = [&](int k) { return d == 0 ? t.v[size_t(k)].x : d == 1 ? t.v[size_t(k)].y : t.v[size_t(k)].z; };
        t.lo[d] = std::min({c(0), c(1), c(2)});
        t.hi[d] = std::max({c(0), c(1), c(2)});
      }
      tris.push_back(t);
    }
    std::vector<size_t> order(tris.size());
    for (size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return tris[a].lo[0] < tris[b].lo[0]; });
    for (size_t i = 0; i < order.size(); ++i) {
      const Triangle3& a = tris[order[i]];
      for (size_t j = i + 1; j < order.size() && tris[order[j]].lo[0] <= a.hi[0]; ++j) {
        const Triangle3& b = tris[order[j]];
        if (a.patch == b.patch) continue;
        if (b.lo[1] > a.hi[1] || a.lo[1] > b.hi[1] || b.lo[2] > a.hi[2] || a.lo[2] > b.hi[2]) continue;
        const auto key = orderedPair(a.patch, b.patch);
        if (collided_.count(key) || !intersect(a, b)) continue;
        collided_.insert(key);
        const int32_t ia = plan_.patches[key.first].id, ib = plan_.patches[key.second].id;
        add(ViolationKind::Collision, {ia, ib}, {},
            patchName(ia) + " and " + patchName(ib) + " pass through each other with the card open at " + deg(angle) + " near (" +
                mm(a.v[0].x) + ", " + mm(a.v[0].y) + ", " + mm(a.v[0].z) + ")");
      }
    }
  }

  const Plan& plan_;
  const CheckOptions& options_;
  const double tol_;
  FoldabilityReport& report_;
  FoldSides sides_;
  std::vector<std::pair<std::array<PlanPoint, 3>, size_t>> planTriangles_;
  std::set<size_t> wrongFold_;
  std::set<int32_t> outside_;
  std::set<std::pair<size_t, size_t>> collided_;
};

}  // namespace

Status validateAngles(const CheckOptions& options) {
  for (const auto* list : {&options.sampleAnglesDeg, &options.stabilityAnglesDeg})
    for (double a : *list)
      if (!(a > 0 && a < 180))
        return Status(ErrorCode::InvalidArgument,
                      std::string(list == &options.sampleAnglesDeg ? "sampleAnglesDeg" : "stabilityAnglesDeg") +
                          " must lie in (0, 180), got " + std::to_string(a));
  return Status::ok();
}

void checkMotion(const Plan& plan, const CheckOptions& options, FoldabilityReport& report) {
  MotionChecker(plan, options, report).run();
}

}  // namespace popcard::detail
