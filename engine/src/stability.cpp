// checkStability: spec 2.9 and 4.7. The 3D mechanism of a parallel OA is a planar pin-body
// linkage in the (y, z) cross-section (spec 2.2); B and F are held.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "checks_detail.h"
#include "hinge_graph.h"
#include "plan_geometry.h"
#include "popcard/checks.h"

namespace popcard {

namespace {

struct Pin {
  double y = 0, z = 0;  // mm, cross-section at 90 degrees
};

bool samePin(const Pin& a, const Pin& b, double tol) { return std::hypot(a.y - b.y, a.z - b.z) <= tol; }

void addDistinct(std::vector<Pin>& pins, const Pin& pin, double tol) {
  for (const Pin& p : pins)
    if (samePin(p, pin, tol)) return;
  pins.push_back(pin);
}

// J1, J2, J3 pin a 2-path; it is rigid iff they are not collinear (spec 2.6). Collinear within
// tol: J3 is within tol of the line J1-J2, or two pins coincide.
bool nonCollinear(const Pin& j1, const Pin& j2, const Pin& j3, double tol) {
  const double ay = j1.y - j2.y, az = j1.z - j2.z, by = j3.y - j2.y, bz = j3.z - j2.z;
  const double la = std::hypot(ay, az), lb = std::hypot(by, bz);
  if (la <= tol || lb <= tol) return false;
  return std::fabs(ay * bz - az * by) / std::max(la, lb) > tol;
}

}  // namespace

Result<StabilityReport> checkStability(const Plan& plan, const CheckOptions& options) {
  const double tol = options.toleranceMm;
  if (!(tol > 0 && tol <= 10)) return Status(ErrorCode::InvalidArgument, "toleranceMm must be in (0, 10]");
  if (!(options.minHingeLengthMm >= 0 && options.minHingeLengthMm <= 1000))
    return Status(ErrorCode::InvalidArgument, "minHingeLengthMm must be in [0, 1000]");
  const double scaleMm = std::max(plan.backHeightMm, plan.floorDepthMm);
  if (!(plan.backHeightMm > 0 && plan.floorDepthMm > 0 && std::isfinite(scaleMm)))
    return Status(ErrorCode::InvalidArgument, "the plan's back height and floor depth must be positive");
  if (options.allowNonParallel) return detail::checkRigidity(plan, options);

  const size_t n = plan.patches.size();
  auto index = detail::indexPatches(plan);
  if (!index.isOk()) return index.status();
  const std::map<int32_t, size_t>& indexOf = index.value().indexOf;
  for (const Patch& p : plan.patches)
    if (!parallelPlaneOf(p.frame, tol))
      return Status(ErrorCode::UnsupportedFeature,
                    "patch " + std::to_string(p.id) + " is not on a V or H plane");

  // Distinct pins per pair of patches, from where both patches put each fold.
  std::map<std::pair<size_t, size_t>, std::vector<Pin>> pins;
  for (const Fold& f : plan.folds) {
    const auto ia = indexOf.find(f.patchA), ib = indexOf.find(f.patchB);
    if (ia == indexOf.end() || ib == indexOf.end() || ia->second == ib->second) continue;
    if (detail::length(detail::sub(f.b, f.a)) < std::max(options.minHingeLengthMm, tol)) continue;
    if (std::fabs(f.b.u - f.a.u) > tol) continue;
    const PlaneFrame& fa = plan.patches[ia->second].frame;
    const PlaneFrame& fb = plan.patches[ib->second].frame;
    if (detail::distance3(fa.map(f.a), fb.map(f.a)) > tol || detail::distance3(fa.map(f.b), fb.map(f.b)) > tol)
      continue;
    const Point3 p = fa.map(f.a);
    addDistinct(pins[detail::orderedPair(ia->second, ib->second)], {p.y, p.z}, tol);
  }
  detail::HingeGraph<Pin> graph(n);
  for (const auto& [pair, list] : pins)
    for (const Pin& pin : list) graph.join(pair.first, pair.second, pin);

  StabilityReport report;
  std::vector<bool> held(n, false);
  held[index.value().back] = held[index.value().floor] = true;
  // 1-/2-path propagation (spec 2.9): cheap, and it shrinks the matrix problem.
  const auto same = [tol](const Pin& a, const Pin& b) { return samePin(a, b, tol); };
  const auto rigid = [tol](const Pin& j1, const Pin& j2, const Pin& j3) { return nonCollinear(j1, j2, j3, tol); };
  for (size_t p : detail::propagatePaths(graph, held, same, rigid)) report.stableByPaths.push_back(plan.patches[p].id);

  // Exact test (Theorem D6) on each connected group of the remaining patches: the matrix is
  // block-diagonal by group.
  const detail::FreeGroups groups = detail::freeGroups(graph, held);
  for (size_t g = 0; g < groups.members.size(); ++g) {
    const std::vector<size_t>& members = groups.members[g];
    const std::vector<size_t>& group = groups.groupOf;
    std::map<size_t, Eigen::Index> column;
    for (size_t k = 0; k < members.size(); ++k) column[members[k]] = Eigen::Index(3 * k);

    // v_i(P) = (a_i - w_i z, b_i + w_i y); each pin equates the velocities of its two bodies.
    Eigen::Index rowCount = 0;
    for (const auto& [pair, list] : pins)
      if (group[pair.first] == g || group[pair.second] == g) rowCount += 2 * Eigen::Index(list.size());
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(std::max<Eigen::Index>(rowCount, 1), Eigen::Index(3 * members.size()));
    Eigen::Index row = 0;
    for (const auto& [pair, list] : pins) {
      if (group[pair.first] != g && group[pair.second] != g) continue;
      for (const Pin& pin : list) {
        const double y = pin.y / scaleMm, z = pin.z / scaleMm;
        for (const auto& [body, sign] : {std::pair<size_t, double>{pair.first, 1.0}, {pair.second, -1.0}}) {
          if (held[body]) continue;
          const Eigen::Index c = column.at(body);
          a(row, c) = sign;
          a(row, c + 2) = -sign * z;
          a(row + 1, c + 1) = sign;
          a(row + 1, c + 2) = sign * y;
        }
        row += 2;
      }
    }
    const detail::Mobility free = detail::mobility(a, 3);
    report.degreesOfFreedom += free.degreesOfFreedom;
    for (size_t k : free.moving) report.movablePatches.push_back(plan.patches[members[k]].id);
  }
  std::sort(report.movablePatches.begin(), report.movablePatches.end());
  report.stable = report.movablePatches.empty();
  return report;
}

}  // namespace popcard
