// checkStability for any OA (checks.h, allowNonParallel; v-folds spec 4.5): the body-and-hinge
// linkage with hinges in any direction, B and F held, at several opening angles.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include "checks_detail.h"
#include "hinge_graph.h"
#include "motion_detail.h"
#include "plan_geometry.h"
#include "popcard/motion.h"

namespace popcard::detail {

namespace {

struct Hinge {
  size_t a = 0, b = 0;  // patch indices
  Point3 p, q;          // 3D endpoints at the angle
};

// The Pluecker coordinates (d; c x d) of a hinge line, c scaled by 1 / scale.
Eigen::Matrix<double, 6, 1> screw(const Hinge& h, double scale) {
  const Point3 d = scale3(sub3(h.q, h.p), 1 / norm3(sub3(h.q, h.p)));
  const Point3 m = cross3(scale3(h.p, 1 / scale), d);
  Eigen::Matrix<double, 6, 1> s;
  s << d.x, d.y, d.z, m.x, m.y, m.z;
  return s;
}

bool sameLine(const Hinge& g, const Hinge& h, double tol) {
  const Point3 d = sub3(g.q, g.p);
  const double len = norm3(d);
  const auto off = [&](Point3 x) { return norm3(cross3(d, sub3(x, g.p))) / len; };
  return off(h.p) <= tol && off(h.q) <= tol;
}

// Three hinge lines whose screws are independent hold a pair of patches (v-folds spec 4.5).
// Parallel lines are the parallel spec's pins: independent iff not coplanar (a pin more than
// tol from the plane of the other two), so the two tests agree on parallel plans.
bool independent(const Hinge& h1, const Hinge& h2, const Hinge& h3, double scale, double tol) {
  const Point3 d = sub3(h1.q, h1.p);
  const double len = norm3(d);
  const Point3 u = scale3(d, 1 / len);
  const auto parallel = [&](const Hinge& h) {
    const Point3 e = sub3(h.q, h.p);
    return norm3(cross3(u, e)) / norm3(e) <= 1e-9;
  };
  if (parallel(h2) && parallel(h3)) {
    const auto section = [&](Point3 x) { return sub3(x, scale3(u, dot3(u, x))); };
    const Point3 j1 = section(h1.p), j2 = section(h2.p), j3 = section(h3.p);
    const Point3 a = sub3(j1, j2), b = sub3(j3, j2);
    const double la = norm3(a), lb = norm3(b);
    if (la <= tol || lb <= tol) return false;
    return norm3(cross3(a, b)) / std::max(la, lb) > tol;
  }
  Eigen::Matrix<double, 6, 3> m;
  m.col(0) = screw(h1, scale), m.col(1) = screw(h2, scale), m.col(2) = screw(h3, scale);
  const Eigen::JacobiSVD<Eigen::Matrix<double, 6, 3>> svd(m);
  return svd.singularValues()(2) > 1e-9 * svd.singularValues()(0);
}

struct Outcome {
  std::vector<int32_t> byPaths, movable;
  int dof = 0;
};

Outcome rigidityAt(const Plan& plan, const std::vector<Hinge>& hinges, size_t back, size_t floor, double scale, double tol) {
  const size_t n = plan.patches.size();
  HingeGraph<size_t> graph(n);  // a pin is the hinge's index
  for (size_t k = 0; k < hinges.size(); ++k) graph.join(hinges[k].a, hinges[k].b, k);
  Outcome out;
  std::vector<bool> held(n, false);
  held[back] = held[floor] = true;
  const auto same = [&](size_t e, size_t k) { return sameLine(hinges[e], hinges[k], tol); };
  const auto rigid = [&](size_t j1, size_t j2, size_t j3) {
    return independent(hinges[j1], hinges[j2], hinges[j3], scale, tol);
  };
  for (size_t p : propagatePaths(graph, held, same, rigid)) out.byPaths.push_back(plan.patches[p].id);
  // The exact test per connected group of what is left.
  const FreeGroups groups = freeGroups(graph, held);
  for (size_t g = 0; g < groups.members.size(); ++g) {
    const std::vector<size_t>& members = groups.members[g];
    const std::vector<size_t>& group = groups.groupOf;
    std::map<size_t, Eigen::Index> column;
    for (size_t k = 0; k < members.size(); ++k) column[members[k]] = Eigen::Index(6 * k);
    std::vector<size_t> used;
    for (size_t k = 0; k < hinges.size(); ++k)
      if (group[hinges[k].a] == g || group[hinges[k].b] == g) used.push_back(k);
    // Velocity of point x of body i: v_i + w_i x x = v_i - [x]_x w_i; each hinge endpoint
    // equates the velocities of its two bodies.
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(std::max<Eigen::Index>(Eigen::Index(6 * used.size()), 1),
                                              Eigen::Index(6 * members.size()));
    Eigen::Index row = 0;
    for (size_t k : used)
      for (Point3 x : {hinges[k].p, hinges[k].q}) {
        const Point3 s = scale3(x, 1 / scale);
        Eigen::Matrix3d skew;
        skew << 0, -s.z, s.y, s.z, 0, -s.x, -s.y, s.x, 0;
        for (const auto& [body, sign] : {std::pair<size_t, double>{hinges[k].a, 1.0}, {hinges[k].b, -1.0}}) {
          if (held[body]) continue;
          const Eigen::Index c = column.at(body);
          a.block<3, 3>(row, c) = sign * Eigen::Matrix3d::Identity();
          a.block<3, 3>(row, c + 3) = -sign * skew;
        }
        row += 3;
      }
    const Mobility free = mobility(a, 6);
    out.dof += free.degreesOfFreedom;
    for (size_t k : free.moving) out.movable.push_back(plan.patches[members[k]].id);
  }
  return out;
}

}  // namespace

Mobility mobility(const Eigen::MatrixXd& a, Eigen::Index perBody) {
  const Eigen::BDCSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeFullV);
  const auto& sigma = svd.singularValues();
  const double sigmaMax = sigma.size() > 0 ? sigma(0) : 0;
  Eigen::Index rank = 0;
  for (Eigen::Index k = 0; k < sigma.size(); ++k)
    if (sigma(k) > 1e-9 * sigmaMax) ++rank;
  const Eigen::MatrixXd null = svd.matrixV().rightCols(a.cols() - rank);
  Mobility out;
  out.degreesOfFreedom = int(null.cols());
  for (Eigen::Index k = 0; k * perBody < a.cols(); ++k)
    if (null.middleRows(k * perBody, perBody).norm() > 1e-7) out.moving.push_back(size_t(k));
  return out;
}

Result<StabilityReport> checkRigidity(const Plan& plan, const CheckOptions& options) {
  if (Status s = validateAngles(options); !s.isOk()) return s;
  const double tol = options.toleranceMm;
  const double scale = std::max(plan.backHeightMm, plan.floorDepthMm);
  auto motion = planMotion(plan, {tol});
  if (!motion.isOk()) return motion.status();
  auto index = detail::indexPatches(plan);
  if (!index.isOk()) return index.status();
  const std::map<int32_t, size_t>& indexOf = index.value().indexOf;
  const size_t back = index.value().back, floor = index.value().floor;
  // Hinges: folds long enough whose two patches agree on where they are at 90 degrees.
  std::vector<std::pair<size_t, size_t>> folds;  // (fold index, patch a, via indexOf)
  for (size_t k = 0; k < plan.folds.size(); ++k) {
    const Fold& f = plan.folds[k];
    const size_t ia = indexOf.at(f.patchA), ib = indexOf.at(f.patchB);
    if (ia == ib || length(sub(f.b, f.a)) < std::max(options.minHingeLengthMm, tol)) continue;
    const PlaneFrame& fa = plan.patches[ia].frame;
    const PlaneFrame& fb = plan.patches[ib].frame;
    if (distance3(fa.map(f.a), fb.map(f.a)) > tol || distance3(fa.map(f.b), fb.map(f.b)) > tol) continue;
    folds.push_back({k, ia});
  }
  std::vector<double> angles = options.stabilityAnglesDeg;
  if (std::find(angles.begin(), angles.end(), 90.0) == angles.end()) angles.push_back(90);
  StabilityReport report;
  std::set<int32_t> movable;
  for (double angle : angles) {
    auto pose = motion.value().poseAt(angle);
    if (!pose.isOk()) continue;  // no configuration there: foldability reports it
    std::vector<Hinge> hinges;
    for (const auto& [k, ia] : folds) {
      const Fold& f = plan.folds[k];
      const PlaneFrame& frame = pose.value().patches[ia].frame;
      hinges.push_back({ia, indexOf.at(f.patchA == plan.patches[ia].id ? f.patchB : f.patchA), frame.map(f.a), frame.map(f.b)});
    }
    const Outcome o = rigidityAt(plan, hinges, back, floor, scale, tol);
    if (angle == 90) report.stableByPaths = o.byPaths;
    report.degreesOfFreedom = std::max(report.degreesOfFreedom, o.dof);
    movable.insert(o.movable.begin(), o.movable.end());
  }
  report.movablePatches.assign(movable.begin(), movable.end());
  report.stable = report.movablePatches.empty();
  return report;
}

}  // namespace popcard::detail
