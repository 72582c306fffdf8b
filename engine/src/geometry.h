// The engine's geometry core: vector arithmetic on the plan's 2D points (PlanPoint) and on 3D
// points (Point3, plan.h's type: the one 3D vector of every stage that does no linear algebra;
// the solvers convert to Eigen at their edges), and the one segment-crossing predicate.
//
// The sums are written out in x, y, z order on purpose: the maps, the placement and the motion
// were tuned and their goldens recorded with exactly these roundings, which Eigen's unrolled
// reductions need not reproduce.
#pragma once

#include <cmath>
#include <optional>
#include <tuple>

#include "popcard/plan.h"

namespace popcard::detail {

inline PlanPoint sub(PlanPoint a, PlanPoint b) { return {a.x - b.x, a.u - b.u}; }
inline PlanPoint addScaled(PlanPoint a, PlanPoint d, double s) { return {a.x + d.x * s, a.u + d.u * s}; }
inline double dot(PlanPoint a, PlanPoint b) { return a.x * b.x + a.u * b.u; }
inline double cross(PlanPoint a, PlanPoint b) { return a.x * b.u - a.u * b.x; }
inline double length(PlanPoint a) { return std::hypot(a.x, a.u); }

inline Point3 add3(Point3 a, Point3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Point3 sub3(Point3 a, Point3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Point3 scale3(Point3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
/// a + t (b - a), per coordinate.
inline Point3 lerp3(Point3 a, Point3 b, double t) {
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z)};
}
inline double dot3(Point3 a, Point3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Point3 cross3(Point3 a, Point3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double norm3(Point3 a) { return std::sqrt(dot3(a, a)); }
inline double distance3(Point3 a, Point3 b) { return std::hypot(a.x - b.x, a.y - b.y, a.z - b.z); }
/// Coordinate `axis` (0 x, 1 y, 2 z) of p.
inline double& coordinate(Point3& p, int axis) { return axis == 0 ? p.x : axis == 1 ? p.y : p.z; }
inline double coordinate(const Point3& p, int axis) { return axis == 0 ? p.x : axis == 1 ? p.y : p.z; }
/// Lexicographic order (x, then y, then z): a canonical order for the two ends of an edge.
inline bool lexLess(const Point3& a, const Point3& b) { return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z); }

/// Where segment ab crosses segment cd properly: the share of the way from a to b at which it
/// does, or nothing. Properly means each segment's ends lie strictly on opposite sides of the
/// other's line (exact signs of the orientation cross products, no tolerance) and the two
/// directions are not parallel within 1e-12 (|ab x cd| > 1e-12 |ab| |cd|). So touching, an end
/// on the other segment, collinear overlap and near-parallel pieces are never crossings: the
/// callers that must count contact (the triangulation's visibility test, the hole outlines'
/// clearance, the overlap test's cut points) measure it first by point-segment distance with
/// their own tolerance in mm, which is where a tolerance belongs. Before this rule, the hole
/// outlines had it without the parallel test, the triangulation counted an end exactly on the
/// other's line as one side, and the overlap test an end of cd exactly on ab as a crossing; in
/// each case their distance test decides first, and every golden and shared model's design
/// came out byte for byte the same.
inline std::optional<double> segmentCrossing(PlanPoint a, PlanPoint b, PlanPoint c, PlanPoint d) {
  const PlanPoint ab = sub(b, a), cd = sub(d, c);
  const double denom = cross(ab, cd);
  if (!(std::fabs(denom) > 1e-12 * length(ab) * length(cd))) return std::nullopt;
  const double d1 = cross(ab, sub(c, a)), d2 = cross(ab, sub(d, a));
  const double d3 = cross(cd, sub(a, c)), d4 = cross(cd, sub(b, c));
  const auto opposite = [](double p, double q) { return (p > 0 && q < 0) || (p < 0 && q > 0); };
  if (!opposite(d1, d2) || !opposite(d3, d4)) return std::nullopt;
  return cross(sub(c, a), cd) / denom;
}

}  // namespace popcard::detail
