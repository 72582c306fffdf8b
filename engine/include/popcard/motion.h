// The opening motion of any plan (v-folds spec 2.7): where every patch is at any opening angle,
// derived from the plan alone, and the dihedral angle of every fold along the way.
//
// B is held; F turns about the central fold (plan (x, u) -> (x, -u cos t, -u sin t)). Every
// other patch is placed by one of the steps below, in a kinematic order found once from the
// 90-degree frames:
//  - Parallel: a V/H patch joined to B and F through folds along x between V/H patches gets the
//    closed form of parallel OA, M(x, y, z) = (x, y + z cos t, z sin t) (parallel spec 1.2).
//    A plan made only of such patches moves exactly as it always did.
//  - Fit: a patch with two or more distinct hinge lines to placed patches is the rigid map of
//    those hinge endpoints (least squares, Kabsch).
//  - ConcurrentPair: two patches, each with one hinge line to placed patches and one between
//    them, the three lines through one point: the closed form V2 of the v-folds spec (2.5),
//    which is V1 for a v-structure on the central fold. The branch is the 90-degree design's.
//  - ParallelPair: the same with three parallel lines: circle intersection in the cross-section
//    normal to them (a box on any hinge).
//  - Solved: whatever is left is solved together by Gauss-Newton continuation from the
//    90-degree frames (6 pose unknowns per patch, hinge endpoints coinciding, steps of at most
//    3 degrees, halved on failure), the minimum-norm step where the patches can still move.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "popcard/plan.h"
#include "popcard/status.h"

namespace popcard {

/// How the motion places a patch; see the file comment.
enum class PoseStep : uint8_t { Held, Parallel, Fit, ConcurrentPair, ParallelPair, Solved };

/// The stable name of a step, e.g. "ConcurrentPair".
const char* poseStepName(PoseStep step);

struct MotionOptions {
  /// Hinge endpoints of two patches farther apart than this, mm, mean the patches cannot both
  /// be where their hinges put them: no configuration at that angle. (0, 10]; default 1e-3.
  double toleranceMm = 1e-3;
};

class PlanMotion {
 public:
  /// Every patch at one opening angle angleDeg in [0, 180] (0 closed, 90 standing, 180 flat),
  /// in the order of plan.patches. At 90 degrees the frames are the plan's own where they are
  /// consistent. InvalidArgument for an angle outside [0, 180] or non-finite; SolveFailed naming
  /// the angle and a patch where the plan has no configuration (a patch locks: a fit whose
  /// hinges disagree, a pair whose hinges cannot meet, a continuation that does not converge).
  Result<PlanPose> poseAt(double angleDeg) const;
  /// The poses at several angles (any order; the continuation walks from 90 degrees outwards
  /// once, so this is cheaper than one poseAt per angle). Errors as poseAt, for the first angle
  /// (in walking order) that fails.
  Result<std::vector<PlanPose>> posesAt(const std::vector<double>& anglesDeg) const;
  /// How each patch is placed, in the order of plan.patches.
  const std::vector<PoseStep>& steps() const;
  /// True when every patch is placed by Held or Parallel steps: the plan is parallel OA.
  bool isParallel() const;

  struct Impl;
  explicit PlanMotion(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}

 private:
  std::shared_ptr<const Impl> impl_;
};

/// The motion of a plan. InvalidArgument for bad options, a plan without exactly one Back and one
/// Floor patch, a duplicate patch id, a fold naming an unknown patch, or a non-finite frame.
/// Costs O(patches x hinges) to order; evaluation is closed form except for Solved patches.
Result<PlanMotion> planMotion(const Plan& plan, const MotionOptions& options = {});

/// The pose of every patch at angleDeg through planMotion (spec 2.7). For a plan made only of V/H
/// patches joined along x this is exactly the parallel closed form (parallel spec 1.2). Errors as
/// planMotion and PlanMotion::poseAt.
Result<PlanPose> poseAt(const Plan& plan, double angleDeg);

/// The 3D point at opening angle angleDeg of plan point p on patch patchId. Same errors as
/// poseAt, plus InvalidArgument for an unknown patch id.
Result<Point3> pointAt(const Plan& plan, int32_t patchId, PlanPoint p, double angleDeg);

/// The fold angle of plan.folds[foldIndex] in `pose` (a pose of this plan), degrees, FOLD sign
/// (v-folds spec 1): positive is a valley seen from the printed side, negative a mountain, 0
/// flat, +-180 folded onto itself; the central fold has 180 - angle. Measured at the fold's
/// midpoint from the two patches' frames; the patch whose plan polygon lies left of a -> b is L.
/// InvalidArgument for an index out of range or a fold whose patches are unknown or lie on one
/// side of it.
Result<double> foldAngleDeg(const Plan& plan, const PlanPose& pose, size_t foldIndex);

/// A crease pattern's 90-degree configuration (v-folds spec 2.7, 3.8): `plan` with every
/// patch frame replaced by the frame the engine finds from the plan geometry and the fold
/// assignments alone (the frames it has are ignored). Patches joined to B and F by folds along
/// x get the V/H planes their fold rows imply (V(d) meets H(h) at row u = h - d); the others are
/// placed by the steps above at 90 degrees, each pair on the branch whose three fold angles have
/// the signs the folds' mountain/valley declare (the first branch when neither does, so the
/// checks report it). UnsupportedFeature naming the first patch that only a simultaneous solve
/// could place (the crease pattern does not say which of its configurations is meant); the
/// errors of planMotion otherwise.
Result<Plan> placeCreasePattern(const Plan& plan, const MotionOptions& options = {});

}  // namespace popcard
