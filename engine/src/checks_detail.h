// The general (any-OA) layer of the checks (checks.h, allowNonParallel): the motion checks that
// checkFoldability runs after its plan-geometry checks, and the 3D rigidity test behind
// checkStability.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "popcard/checks.h"

namespace popcard::detail {

/// Adds the violations of the plan's motion (NoMotion, WrongAssignment along the motion,
/// OutsideQuadrant, Collision, OutsidePage when closed, NotFlat) to `report`. For a plan whose
/// plan geometry passed the checks (triangulation needs it).
void checkMotion(const Plan& plan, const CheckOptions& options, FoldabilityReport& report);

/// checkStability with allowNonParallel: the body-and-hinge test (v-folds spec 4.5).
Result<StabilityReport> checkRigidity(const Plan& plan, const CheckOptions& options);

/// What the velocity matrix of one group of patches leaves free (the exact stability tests:
/// Theorem D6 in the cross-section, the body-and-hinge test in 3D). Columns of `a` are
/// `perBody` velocity coordinates per patch of the group, in group order. The rank counts the
/// singular values above 1e-9 of the largest; a patch moves when its rows of the null space
/// have a norm above 1e-7.
struct Mobility {
  int degreesOfFreedom = 0;
  std::vector<size_t> moving;  ///< positions in the group of the patches that can move
};
Mobility mobility(const Eigen::MatrixXd& a, Eigen::Index perBody);

/// InvalidArgument naming the option when a sample or stability angle is not in (0, 180).
Status validateAngles(const CheckOptions& options);

}  // namespace popcard::detail
