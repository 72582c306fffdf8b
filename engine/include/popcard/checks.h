// Exact checks of a parallel OA plan: foldability (spec 2.3 V1-V5 and the back-floor block test
// of 2.8) and stability (the 1-/2-path propagation and rigidity null-space test of 2.9, 4.7);
// with CheckOptions::allowNonParallel, of any plan (v-folds spec 3.8, 4.5): a general layer on
// the plan's motion (motion.h) and the 3D body-and-hinge rigidity test, the parallel rules on
// top for parallel plans.
//
// Both take any Plan, including one read back from a file: they trust nothing but the declared
// patch planes and the plan geometry. Fold rows, pins and mountain/valley are re-derived from
// them, so a plan whose folds, cuts or assignments disagree with its planes is reported.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "popcard/plan.h"
#include "popcard/status.h"

namespace popcard {

struct CheckOptions {
  /// Geometric tolerance, mm: two points closer than this coincide (fold rows, fold endpoints,
  /// boundary coverage, quadrant and page limits). (0, 10]; default 1e-3. The designer passes
  /// its own consistency tolerance (spec 3.0 eps = pitch / 2) when its plans are snapped to a
  /// grid.
  double toleranceMm = 1e-3;
  /// Folds shorter than this act as no hinge in the stability test (spec 2.9 l_min, a physical
  /// caveat); 0 (default) keeps every fold. 0..1000.
  double minHingeLengthMm = 0;
  /// false (default): parallel OA only, the rules of the parallel spec (a patch off the V/H
  /// planes is NotParallel, a fold off the x direction NonParallelFold); the designer's mode.
  /// true: any OA (v-folds spec 3.1, 3.8). The plan-geometry checks as before, then the general
  /// layer on the plan's motion (motion.h): it exists at every sample angle (NoMotion), every
  /// fold bends the way its mountain/valley says at every sample (WrongAssignment), all paper
  /// stays in the card's wedge (OutsideQuadrant), no two patches pass through each other
  /// (Collision), the closed card lies flat inside the sheet's width and below min(H_B, H_F)
  /// (OutsidePage) and the open card is the flat sheet (NotFlat). A parallel plan (every patch
  /// on a V/H plane, every fold along x) also gets all parallel rules; other plans skip the
  /// parallel-only ones (NotParallel, NonParallelFold, SameOrientationFold, the 90-degree page
  /// rule). checkStability becomes the 3D body-and-hinge rigidity test.
  bool allowNonParallel = false;
  /// Opening angles, degrees in (0, 180), where the general layer samples the motion (with 0 and
  /// 180 for the closed and flat states). Default 1, 2, 5, 10, 20, ..., 170, 175, 178, 179: dense
  /// near the ends, where a structure locks or passes through its base first (v-folds spec 3.6).
  std::vector<double> sampleAnglesDeg = {1,  2,  5,  10, 20,  30,  40,  50,  60,  70,  80,  90,
                                         100, 110, 120, 130, 140, 150, 160, 170, 175, 178, 179};
  /// Angles at which the 3D rigidity test (allowNonParallel) holds B and F; a plan is stable
  /// when it is rigid at all of them. Default 60, 90, 120 (v-folds spec 4.5). Each in (0, 180).
  std::vector<double> stabilityAnglesDeg = {60, 90, 120};
};

enum class ViolationKind : uint8_t {
  BadReference,         ///< duplicate or unknown patch id, fold on one patch, not one B and one F
  BadGeometry,          ///< non-finite value, ring with < 3 points or no area, outside the sheet
  NotParallel,          ///< V1: a patch plane is neither V nor H, an offset < 0, B/F misplaced
  OutsideQuadrant,      ///< V2: some paper maps to y < 0 or z < 0
  OutsidePage,          ///< V5: structure paper with y + z > min(H_B, H_F)
  Overlap,              ///< two patches, or a patch and a hole, share plan area
  Uncovered,            ///< part of the sheet is in no patch and no hole
  FoldNotOnBoundary,    ///< a fold is not on the boundary of both patches, or both lie on one side
  NonParallelFold,      ///< a fold not parallel to the central fold (parallel OA)
  SameOrientationFold,  ///< a fold between two parallel planes (V-V or H-H)
  MisplacedFold,        ///< V3: the two patches' images of the fold differ (row != h - d)
  WrongAssignment,      ///< the declared mountain/valley disagrees with the arrangement (Lemma D2)
  MissingCut,           ///< V4: a patch boundary that is neither fold, cut nor sheet edge
  NotOnBackFloorPath,   ///< the patch is on no simple B-F path (outside the B-F block)
  NoMotion,             ///< general layer: at some opening angle the plan has no configuration
  Collision,            ///< general layer: two patches pass through each other at some angle
  NotFlat,              ///< general layer: the card opened to 180 degrees is not the flat sheet
};

/// The stable name of a kind, e.g. "MisplacedFold".
const char* violationKindName(ViolationKind kind);

struct Violation {
  ViolationKind kind = ViolationKind::BadGeometry;
  std::vector<int32_t> patchIds;  ///< patches involved (may be empty)
  std::vector<int32_t> foldIds;   ///< folds involved (may be empty)
  std::string message;            ///< readable, names ids and positions in mm
};

struct FoldabilityReport {
  std::vector<Violation> violations;  ///< every violation found, in a deterministic order
  bool foldable() const { return violations.empty(); }
  /// How many violations have this kind.
  size_t count(ViolationKind kind) const;
};

/// Checks V1-V5 and that every patch lies on a B-F path (the block of the fold graph plus a
/// virtual B-F edge, Hopcroft-Tarjan). Also checks the plan geometry that the conditions stand
/// on: ids, polygons inside the sheet, no overlaps, sheet fully covered by patches and holes,
/// each fold on the common boundary of its two patches where both planes put it, its declared
/// mountain/valley, and cuts on every other boundary. Never fails: bad input is reported as
/// violations. InvalidArgument only for options out of range.
/// Cost: O(n^2) in the number of polygon edges for the overlap test (pairs pruned by bounding
/// boxes).
Result<FoldabilityReport> checkFoldability(const Plan& plan, const CheckOptions& options = {});

struct StabilityReport {
  /// No patch can move with B and F held (null space of the rigidity matrix is {0}).
  bool stable = false;
  /// Patches proven rigid by 1-/2-path propagation from {B, F}, in the order they were found.
  std::vector<int32_t> stableByPaths;
  /// Every patch that can still move, sorted by id. A patch with no hinge at all is movable.
  std::vector<int32_t> movablePatches;
  /// Dimension of the null space: independent motions left with B and F held.
  int degreesOfFreedom = 0;
};

/// Stability with B and F held. With options.allowNonParallel, for any plan: the 3D
/// body-and-hinge test (v-folds spec 4.5): every fold whose two patches put it at the same place
/// at 90 degrees (within toleranceMm) and that is at least minHingeLengthMm long is a hinge in
/// its own direction; a patch is a twist (6 unknowns, coordinates normalised by
/// max(H_B, H_F)); each hinge makes the relative velocity of its patches vanish at both
/// endpoints. Propagation first (a patch with two distinct hinge lines to rigid patches is
/// rigid; so is a pair whose three hinge lines are independent screws), then per connected
/// group of the rest the null space of that matrix by SVD (BDCSVD; singular values below
/// 1e-9 sigma_max are zero, as in the parallel test), at every options.stabilityAnglesDeg (the
/// poses of motion.h; an angle without a configuration is skipped, 90 never is).
/// degreesOfFreedom is the largest null space found, movablePatches every patch that moves at
/// any of the angles. On a parallel plan it gives the parallel test's verdicts (out-of-plane
/// motions are locked by every hinge). InvalidArgument for bad options or as below; no
/// UnsupportedFeature.
/// Without allowNonParallel: stability of a parallel plan (spec 2.9): 1-/2-path propagation, then the
/// exact pin-body rigidity test (coordinates normalised by max(H_B, H_F), singular values below
/// 1e-9 * sigma_max are zero) on what is left. Hinges are derived from geometry: a fold is a pin
/// when it runs along x and both patches' images of it coincide within toleranceMm; other folds
/// (reported by checkFoldability) are ignored. Several folds between the same pair at one
/// position are one pin. The result holds at every opening angle in (0, 180) (spec 2.9).
/// InvalidArgument for bad options, a plan without exactly one Back and one Floor patch, or
/// non-positive card dimensions; UnsupportedFeature when a patch is not on a V or H plane.
Result<StabilityReport> checkStability(const Plan& plan, const CheckOptions& options = {});

/// True when every patch is on a V/H plane (parallelPlaneOf) and every fold runs along x,
/// both within toleranceMm: a plan of parallel OA, which the parallel rules decide.
bool isParallelPlan(const Plan& plan, double toleranceMm = 1e-3);

/// Both verdicts on a plan of unknown kind, e.g. one read from a FOLD file.
struct PlanVerdict {
  /// isParallelPlan at toleranceMm: the parallel rules were applied; otherwise the general
  /// layer (allowNonParallel).
  bool parallel = false;
  FoldabilityReport foldability;
  /// Not stable (all defaults) when stability cannot be computed, e.g. a plan without one Back
  /// and one Floor, which foldability reports.
  StabilityReport stability;
  bool ok() const { return foldability.foldable() && stability.stable; }
};

/// Decides any plan as `popcard check` does: checkFoldability and checkStability with
/// allowNonParallel set exactly when the plan is not parallel OA (options.allowNonParallel is
/// ignored). InvalidArgument for options out of range.
Result<PlanVerdict> checkPlan(const Plan& plan, CheckOptions options = {});

}  // namespace popcard
