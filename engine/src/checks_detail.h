// The general (any-OA) layer of the checks (checks.h, allowNonParallel): the motion checks that
// checkFoldability runs after its plan-geometry checks, and the 3D rigidity test behind
// checkStability.
#pragma once

#include "popcard/checks.h"

namespace popcard::detail {

/// Adds the violations of the plan's motion (NoMotion, WrongAssignment along the motion,
/// OutsideQuadrant, Collision, OutsidePage when closed, NotFlat) to `report`. For a plan whose
/// plan geometry passed the checks (triangulation needs it).
void checkMotion(const Plan& plan, const CheckOptions& options, FoldabilityReport& report);

/// checkStability with allowNonParallel: the body-and-hinge test (v-folds spec 4.5).
Result<StabilityReport> checkRigidity(const Plan& plan, const CheckOptions& options);

/// InvalidArgument naming the option when a sample or stability angle is not in (0, 180).
Status validateAngles(const CheckOptions& options);

}  // namespace popcard::detail
