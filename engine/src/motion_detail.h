// Internal helpers of the motion (motion.cpp) that the checks share: the fold-angle rule of
// the v-folds spec (section 1) on frames.
#pragma once

#include <cmath>
#include <vector>

#include "geometry.h"
#include "popcard/plan.h"

namespace popcard::detail {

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
