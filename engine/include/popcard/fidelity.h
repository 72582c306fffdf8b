// How faithfully an OA plan reproduces the placed model: the metrics of the benchmark protocol
// (spec 5), measured against the model itself, independently of how the plan was designed.
//
// Both the model and the OA are sampled on one evaluation grid:
// - the 45-degree view on the plan grid (spec 1.3: the plan IS the 45-degree image, stretched
//   by sqrt 2 along u). The model's s comes from render45; the OA's s of a cell is the z of the
//   patch owning its centre (V: d, H: h - u), and the base (back 0, floor -u) where no paper is;
// - the front view, orthographic along -z, on a grid of x in [0, widthMm] by y in
//   [0, backHeightMm]: the model by a z-buffer of its triangles, the OA by its V patches
//   (H patches, like the floor, are seen edge-on and cover nothing), both over the back z = 0.
#pragma once

#include <cstddef>

#include "popcard/card.h"
#include "popcard/maps.h"
#include "popcard/placement.h"
#include "popcard/plan.h"
#include "popcard/status.h"

namespace popcard {

struct FidelityOptions {
  /// Pitch of the evaluation grid in both views, mm per cell; 0.05..5. Default 0.5, the design
  /// default. Use at most the pitch the plan was designed at: a coarser grid cannot see the
  /// plan's steps and contours, and the metrics would flatter it.
  double pitchMm = 0.5;
  /// tau_s: a visible model cell counts as a surface difference when the OA's s differs by more
  /// than this, mm; 0..100. Default 1 (spec 5).
  double surfaceToleranceMm = 1;
  /// ... or when the OA's printed normal at 90 degrees ((0,0,1) on V, (0,1,0) on H) is further than this
  /// from the model's, degrees; 0..180. Default 20 (spec 5).
  double surfaceNormalDeg = 20;
  /// tau_p: neighbouring pixels whose depths along the view differ by more than this make a
  /// contour, mm; 0.01..100. Default 2: a step the eye sees on a card (a slope steeper than
  /// ~76 degrees from the view direction also crosses it at the default pitch).
  double contourDepthJumpMm = 2;
  /// Neighbouring pixels whose normals differ by more than this make a contour, degrees;
  /// 0..180. Default 30 (spec 5).
  double contourCreaseDeg = 30;
  /// r: a contour pixel is matched when one of the other image is within this distance, in
  /// pixels (chamfer tolerance); 0..20. Default 2 (spec 5).
  double contourTolerancePixels = 2;
  /// A cell belongs to a silhouette (FidelityReport::silhouetteAgreementFront, ...45) where the
  /// model, or the card, stands more than this out of the base: front view, z above the back;
  /// 45-degree view, s off the base's; mm, 0..100. Default 1, tau_s: less is a surface lying on
  /// the back or floor, which shows no outline of its own.
  double silhouetteDepthMm = 1;
};

/// The metrics, in percent where named so (0 is a perfect reproduction), plus the plan's size.
struct FidelityReport {
  /// 100 * sum |s_OA - s_model| / sum (s_model - s_base) over every cell of the 45-degree grid:
  /// the 45-degree solids' symmetric difference over the model's solid (spec 5). May exceed 100.
  double volumeDifferencePercent = 0;
  /// Share of visible model cells (45-degree view) where |s_OA - s_model| > surfaceToleranceMm
  /// or the normals differ by more than surfaceNormalDeg, percent.
  double surfaceDifferencePercent = 0;
  /// Mean |s_OA - s_model| over the visible model cells, mm.
  double meanDepthErrorMm = 0;
  /// 100 * (1 - F1) of the OA's contour pixels against the model's, front view and 45-degree
  /// view. Two empty contour images agree (0); one empty against a non-empty one is 100.
  double contourDifferenceFrontPercent = 0;
  double contourDifference45Percent = 0;
  /// Intersection over union of the model's and the card's silhouettes (the cells where each
  /// stands out of the base, FidelityOptions::silhouetteDepthMm), front view and 45-degree
  /// view, in [0, 1]: 1 when they cover the same cells (or both none). A gap between parts that
  /// the card fills (a colonnade cut as a wall with windows), a part it leaves out or a blurred
  /// outline lowers it, whatever the depths inside.
  double silhouetteAgreementFront = 1;
  double silhouetteAgreement45 = 1;
  size_t visibleModelCells = 0;  ///< cells of the 45-degree grid that show the model
  size_t patchCount = 0;         ///< including B and F
  size_t foldCount = 0;          ///< fold segments of the plan
  /// Straight cuts: the segments of the cut polylines, where collinear ones that meet or overlap
  /// count once (one stroke of the knife along a ruler)
  size_t cutCount = 0;
  double totalFoldLengthMm = 0;
  double totalCutLengthMm = 0;
};

/// Measures `plan` against `placed` (the model as placed on `card`, the input the plan was
/// designed from). Deterministic. Time: a render45 at options.pitchMm (with its front view, a
/// z-buffer of the triangles) and a scan fill of every patch polygon (~10-50 ms on the default
/// card at 0.5 mm).
/// InvalidArgument for a bad card or option (the message names it), a plan whose sheet size
/// differs from the card by more than options.pitchMm (a grid plan rounds the card up to whole
/// cells), or an evaluation grid over 50 million cells;
/// Internal if a patch cannot be triangulated (only plans with a patch off the V/H planes are
/// triangulated: their 45-degree and front images are ray cast, v-folds spec 8); NoTriangles as
/// checkModelStandsOut (maps.h) when nothing of the model stands out of the base (there is no
/// volume to compare with); and
/// render45's errors for a malformed PlacedMesh.
Result<FidelityReport> measureFidelity(const Plan& plan, const PlacedMesh& placed, const Card& card,
                                       const FidelityOptions& options = {});

/// The same, against `maps`: render45 of the placed model on `card` at options.pitchMm, as the
/// overload above renders it (a designer that holds the maps saves that render). InvalidArgument
/// as above, and when the maps' grid or arrays do not match the card at options.pitchMm.
Result<FidelityReport> measureFidelity(const Plan& plan, const Maps45& maps, const Card& card,
                                       const FidelityOptions& options = {});

/// The lowest surface difference (percent, as FidelityReport::surfaceDifferencePercent) that
/// any card can reach whose every plan column is one descending staircase, back to floor, with
/// its folds on the cell boundaries of `maps`. Those are the cards designBaseline makes, and
/// designParallel's but for a sill (design.h, DesignChange::Sill), the one way it has past the
/// bound. (In a parallel OA a column without a cut through it is always such a staircase,
/// because the plan is the 45-degree image. Openings that show the base only where the model
/// does not change the number.) Each column gets its best staircase, found by dynamic
/// programming over the rows. The card's closed-size limit and minimum widths are ignored, so
/// the bound may be out of reach, but no such card does better. A design at this number shows
/// the model's surface as well as a staircase per column can.
/// Time: columns x rows x (backHeightMm + floorDepthMm) / pitch steps (~0.14 s on the default
/// card at 0.5 mm). InvalidArgument as for the maps overload of measureFidelity, and when
/// card.backHeightMm is not a whole number of pitches; NoTriangles as checkModelStandsOut (maps.h).
Result<double> bestStaircaseSurfacePercent(const Maps45& maps, const Card& card, const FidelityOptions& options = {});

}  // namespace popcard
