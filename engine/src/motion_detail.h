// Internal helpers of the motion (motion.cpp) that the checks share: 3D vector arithmetic and
// the fold-angle rule of the v-folds spec (section 1) on frames.
#pragma once

#include <cmath>
#include <vector>

#include "popcard/plan.h"

namespace popcard::detail {

inline Point3 add3(Point3 a, Point3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Point3 sub3(Point3 a, Point3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Point3 scale3(Point3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
inline double dot3(Point3 a, Point3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Point3 cross3(Point3 a, Point3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double norm3(Point3 a) { return std::sqrt(dot3(a, a)); }
/// The 3D image of a plan direction (the frame's linear part).
inline Point3 linear(const PlaneFrame& f, PlanPoint d) { return add3(scale3(f.xAxis, d.x), scale3(f.uAxis, d.u)); }

/// Per fold of the plan, whether patchA lies on the left of a -> b in the plan (true), on the
/// right (false); folds whose patches are unknown or not on opposite sides are left out of
/// `known` (false there).
struct FoldSides {
  std::vector<bool> leftIsA, known;
};
FoldSides foldSides(const Plan& plan);

/// The fold angle (degrees, valley positive) of a hinge along plan direction a -> b whose left
/// patch has frame `left` and right patch `right`.
double foldAngleDeg(PlanPoint a, PlanPoint b, const PlaneFrame& left, const PlaneFrame& right);

}  // namespace popcard::detail
