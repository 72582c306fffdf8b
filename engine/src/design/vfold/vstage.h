// The v-stage of the designer (v-folds spec 5): slanted model faces that meet the back and the
// floor become v-structures, two patches on the central fold joined by a ridge, each in its own
// plane (never a V or an H), designed from the model and merged into the parallel card.
//
// findVStructures finds single v-structures on the central fold (spec 5.5: n = 1 needs no
// stabilisation; a concurrent pair on B and F is rigid) and paths of n = 2 or 3 structures at
// one vertex (chains of 2n faces from the back to the floor whose lines all meet at one point
// of the central fold, spec 3.4), which it stabilises with restored ridges (spec 4.4). Where
// candidates overlap, the larger keeps its place (spec 5.2.4). A path whose corrected averaging
// fails is read level by level instead (spec 5.4, splitVPathLevels); the split of two paths
// sharing patches into shorter ones is not done: the smaller is reported with the reason.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "popcard/card.h"
#include "popcard/maps.h"
#include "popcard/plan.h"
#include "popcard/segment.h"
#include "popcard/status.h"

namespace popcard::detail {

/// The angles of a v-path of n structures at one vertex (spec 2.1, 3.4): the base angles and
/// the patch angles alpha_i (patches q_1, q_3, ..., next to the back) and beta_i (q_2, q_4, ...),
/// degrees, all plan angles between fold lines at the vertex.
struct VPathAngles {
  double omegaAlphaDeg = 0, omegaBetaDeg = 0;
  std::vector<double> alphaDeg, betaDeg;  ///< n each
};

/// Spec 5.3, the corrected averaging: the least-squares change of the 2n + 2 angles that meets
/// Prop. 4.1 (omega_alpha = sum beta, omega_beta = sum alpha), each angle of a constraint moving
/// by the same amount. Keeps the tiling whatever the input. alphaDeg and betaDeg must have the
/// same, non-zero length.
VPathAngles averageVPath(const VPathAngles& measured);

/// Spec 5.4, a path read as its levels (3.4), each adjusted on its own: level k (patches q_k and
/// q_(2n+1-k)) stands on the virtual ridge psi_(k-1) of the level below, and for k < n that
/// ridge is whatever the level's rays make it, so its own n = 1 equations hold as measured. Lowest
/// level first, then: levels 1..n-1 keep their measured angles (rays from both bases), and the
/// last level, the real v-structure on base psi_(n-1), is adjusted with the n = 1 formulas of
/// averageVPath; that moves the rays rho_(n-1), rho_n, rho_(n+1) but no base below. The result
/// meets Prop. 4.1 (Kawasaki at the vertex) whatever the input; for n = 1 it is averageVPath.
/// Where the plain averaging spreads a mismatch over all 2n + 2 angles, this keeps the lower
/// levels as measured (a larger change, at most on the last level's four angles). Same
/// preconditions as averageVPath.
VPathAngles splitVPathLevels(const VPathAngles& measured);

/// The plan rays rho_0 = omega_alpha > rho_1 > ... > rho_2n = -omega_beta of a path (degrees
/// from the base direction): rho_k = omega_alpha - (sum of the first k patch angles in the
/// order alpha_1, beta_1, alpha_2, ...).
std::vector<double> vPathRaysDeg(const VPathAngles& path);

/// Spec 3.4, the nested reading: the virtual ridges psi_1..psi_n, psi_1 = omega_alpha -
/// omega_beta, psi_k = rho_(k-1) + rho_(2n+1-k) - psi_(k-1). Kawasaki at the vertex holds iff
/// psi_n = rho_n; the stack is a witness of foldability when every psi_k (k < n) lies strictly
/// inside (rho_(2n-k), rho_k).
std::vector<double> nestedRidgesDeg(const VPathAngles& path);

/// One v-structure on the central fold (spec 2.1, 2.2), in plan coordinates of the card: vertex
/// O = (xOMm, 0); side fold a into the back at plan angle omegaAlpha from the heading, side fold
/// b into the floor at -omegaBeta, ridge c at omegaAlpha - omegaBeta (the angle condition).
/// heading +1 builds it towards +x from O, -1 towards -x (mirror image).
struct VStructure {
  double xOMm = 0;
  int heading = 1;
  double omegaAlphaDeg = 45, omegaBetaDeg = 45;
  double sideALengthMm = 0, ridgeLengthMm = 0, sideBLengthMm = 0;
  int32_t segmentA = -1, segmentB = -1;  ///< the segmentation's segments it shows (-1: none)
  int32_t faceA = -1, faceB = -1;        ///< the stage's own faces (split by full normal) it shows
  double largestChangeDeg = 0;           ///< the largest angle change of the averaging
  /// The x-interval it reserves on the card (spec 5.6), plus w_min, within the sheet: where its
  /// paper can go while the card folds, bounded as by sweptXRange (tighter than the ball of
  /// spec 3.6 about O, and as safe).
  double reservedMinMm = 0, reservedMaxMm = 0;
  /// A path of n > 1 structures at O instead (spec 3.4): its averaged angles (pathAngles.alphaDeg
  /// has n entries; empty for a single structure), the radii of its levels (as VPath::radiiMm)
  /// and the segments of its 2n faces in order from the back.
  VPathAngles pathAngles;
  std::vector<double> pathRadiiMm;
  std::vector<int32_t> pathSegments;
  /// Its angles come from splitVPathLevels (the levels adjusted one by one, spec 5.4) because
  /// the corrected averaging of the whole path failed a check; false: averageVPath.
  bool levelsSplit = false;
  bool isPath() const { return pathAngles.alphaDeg.size() > 1; }
};

/// The plan points of a structure: O, the ends of a, c and b.
struct VCorners {
  PlanPoint o, aEnd, cEnd, bEnd;
};
VCorners vCorners(const VStructure& v);

/// The x-range any point of the structure can reach while its patches turn about their side
/// folds by any angle (the floor turns about the x axis, which moves nothing along x): a bound
/// of its paper over the whole motion that needs no kinematics, mm.
std::pair<double, double> sweptXRange(const VStructure& v);

/// The 90-degree frames of its two patches: A (between a and c, hinged to the back) and B
/// (between c and b, hinged to the floor), by Theorem V1 (the half-turn about the bisector of
/// the side folds' 3D directions) and the frame of two hinge directions (spec 2.2).
struct VFrames {
  PlaneFrame a, b;
};
VFrames vFrames(const VStructure& v);

/// Why a model region did not become a v-structure.
struct VRejection {
  int32_t segmentId = -1;
  double xMinMm = 0, xMaxMm = 0;
  std::string reason;
};

struct VStageSettings {
  double gapMm = 1.5;           ///< G: a v patch must be planar within it (rms), spec 5.2.3
  double minPatchWidthMm = 2;   ///< w_min: the reservation margin and the shortest boundary / 3
  double minFoldLengthMm = 2;   ///< l_min: the shortest fold
  double minAngleDeg = 8;       ///< alpha_min, spec 3.3
  double maxChangeDeg = 10;     ///< the largest angle change the averaging may make (5.3)
  double parallelDeg = 5;       ///< a fold line within this of the x axis is parallel (5.2.1)
};

struct VStage {
  std::vector<VStructure> structures;  ///< accepted, by x; reservations pairwise disjoint
  /// Every model segment of at least (3 w_min)^2 not used whose mean normal is more than the
  /// surface metric's 20 degrees from both a V's and an H's (no parallel patch shows it well).
  std::vector<VRejection> rejected;
};

/// Spec 5.2-5.3 on the 45-degree maps: a slanted segment that meets the back along a crease
/// (and not the floor), next to one that meets the floor (and not the back) along a crease,
/// both planar within G, with nothing standing on them, gives a single v-structure: its side
/// folds are where the two faces' planes cut the back and the floor, its patch angles the 3D
/// angles between those lines and the faces' common line, then averaged (5.3). A face on the
/// back without such a partner starts chains of 4 or 6 faces to the floor (inner faces meeting
/// neither base): one whose lines all pass within G + 2 pitches of one point O of the central
/// fold, whose averaged angles stay in [alpha_min, 90) and whose nested reading holds (3.4)
/// becomes a v-path, the one changed least by the averaging when several do; a chain whose
/// averaging (averageVPath) fails these checks is tried once more with its levels adjusted one
/// by one (splitVPathLevels, spec 5.4; VStructure::levelsSplit), under the same checks and the
/// same 10-degree bound on any change. Its levels share
/// the radius R of the shorter side fold, in rings of max(w_min, R/6) (4.4), and it reserves
/// the ball about O (3.6). Candidates whose reservations overlap keep the larger (5.2.4).
/// Every slanted face not used gets a reason. Deterministic.
VStage findVStructures(const Maps45& maps, const Segmentation& segmentation, const Card& card,
                       const VStageSettings& settings);

/// The plan with the structure added: its two patches, the folds a (B|A, valley), b (F|B,
/// valley) and the ridge c (A|B, mountain), the cut a-end -> c-end -> b-end, the back and floor
/// notched and the central fold interrupted where the structure's paper lies. `plan` must have
/// nothing but the back and the floor over the structure's reserved interval (an Internal
/// error names what is there otherwise).
Result<Plan> insertVStructure(const Plan& plan, const VStructure& v);

/// What the parallel designer leaves to v-structures: columns of the maps kept plain back and
/// floor (empty: none), and per cell the depth their paper shows (NaN: none; empty: nowhere).
struct Reservation {
  std::vector<bool> columns;
  std::vector<float> shownDepthMm;
};

/// A v-path of n structures at one vertex O = (xOMm, 0) (spec 3.4), angles after averaging
/// (they must meet Prop. 4.1), stabilised by restored ridges (spec 4.4, 5.5): the innermost
/// level ends at radiiMm[0]; level n - m extends in the ring radiiMm[m - 1]..radiiMm[m] to meet
/// its partner along its virtual ridge psi (a real fold there), the inner levels cut off at
/// radiiMm[m - 1]. Radii increase; the outermost is the side folds' length.
struct VPath {
  double xOMm = 0;
  int heading = 1;
  VPathAngles angles;
  std::vector<double> radiiMm;  ///< n, increasing
};

/// The plan with the path added: patches q_1..q_2n (frames level by level, Theorem V3), side
/// folds with their base's assignment and ridges with the other (spec 2.1), the restored
/// ridges, the cuts at each radius, back and floor notched. Same preconditions and errors as
/// insertVStructure over [reservedMinMm, reservedMaxMm]; InvalidArgument for a malformed path.
Result<Plan> insertVPath(const Plan& plan, const VPath& path, double reservedMinMm, double reservedMaxMm);

/// The path a found structure holds (VStructure::isPath).
VPath pathOf(const VStructure& v);

/// A found structure, single or path, added to the plan over its reserved interval
/// (insertVStructure or insertVPath).
Result<Plan> insertFound(const Plan& plan, const VStructure& v);

/// For the plan cell centres of `maps` that a structure's (or a path's) paper shows in the 45-degree view at
/// 90 degrees (ray cast along (0,-1,-1), spec 8), the depth s it shows there, else NaN; and the
/// exposed-hole area: the plan area of its paper (the cut-out of back and floor) whose 45-degree
/// pixels no patch of it covers, mm^2 (spec 8).
struct VView {
  std::vector<float> shownDepthMm;  ///< per cell of maps; NaN where the structure is not seen
  std::vector<int8_t> shownPatch;   ///< per cell: the index in `frames` of the patch seen, -1 none
  std::vector<PlaneFrame> frames;   ///< its patches' 90-degree frames: A, B; or a path's q_1..q_2n
  double exposedHoleAreaMm2 = 0;
};
VView viewVStructure(const VStructure& v, const Maps45& maps);

}  // namespace popcard::detail
