// The verdict on a design for a visitor: how much the card looks like its model, why, and what
// to try. One place grades every design, so the CLI, the wasm module and everything built on
// it (the page, the custom element, the iframe) say the same thing.
//
// The grade reads the design report (design.h): the checks' verdicts, the counts, the fidelity
// metrics (fidelity.h) and the changes, and, for a design made by designFromMesh, how much of
// the model the placement left on the card (PlacementFit), which the metrics cannot see: they
// compare the card with the model as placed, clipped to the card. The thresholds are below;
// docs/grade.md gives the measurements they were chosen from.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "popcard/card.h"
#include "popcard/mesh.h"
#include "popcard/placement.h"

namespace popcard {

struct DesignReport;

/// How much the card looks like its model, best first.
enum class GradeLevel : uint8_t {
  Good,   ///< likeness >= kGradeGoodScore; foldable, stable, the model wholly on the card
  Fair,   ///< likeness >= kGradeFairScore, or a Good card that loses part of the model, sags or is small
  Poor,   ///< below that, or the card fails a check, or most of the model is off the card, or blank
};

/// "good", "fair", "poor": the names the CLI and the wasm API give the levels.
const char* gradeLevelName(GradeLevel level);

/// One line of the verdict: a stable machine code (lowerCamelCase, listed at gradeDesign) and
/// a plain-English sentence for a visitor, with the numbers that made it fire.
struct GradeNote {
  std::string code;
  std::string text;
};

struct Grade {
  GradeLevel level = GradeLevel::Poor;
  /// Nothing or almost nothing of the model pops up (the "blankCard" reason): a Poor card that
  /// is an error rather than a template; the page offers no downloads for it.
  bool blank = true;
  /// Likeness, a whole number in [0, 100]: 100 minus the design's weighted mismatch (see
  /// gradeDesign), times the share of the model on the card; 0 for a blank card.
  double score = 0;
  /// Why the card is not a perfect likeness: the reasons that set the level first, then the
  /// ones that explain the score; empty for a card with nothing to say against it.
  std::vector<GradeNote> reasons;
  /// What to try, each once, in the order of the reasons that call for it.
  std::vector<GradeNote> tips;
};

/// How much of the model the placement leaves where the closed card holds it.
struct PlacementFit {
  /// The share of the model's surface area (as placed, before clipping) inside the card's
  /// reach: 0 <= x <= widthMm, y >= 0, z >= 0 and y + z <= card.closedLimitMm() (where paper
  /// can stand and still fold flat), percent in [0, 100]; 100 for a mesh without area.
  double onCardPercent = 100;
  /// The size of what is on the card against the card: the larger of its x extent over
  /// card.widthMm and its largest y + z over card.closedLimitMm(), percent in [0, 100]. The
  /// auto-fit makes it fitMargin (90 %).
  double sizePercent = 100;
};

/// The fit of `mesh` as `placed` on `card` (placeOnCard's result for that mesh and card: only
/// its modelToCardMm is read). Each triangle is mapped to card mm and clipped to the card's
/// reach exactly. Non-finite positions, indices out of range and a bad card give the default
/// (a wholly fitting model): placeOnCard refuses those before any design exists.
PlacementFit measurePlacementFit(const Mesh& mesh, const PlacedMesh& placed, const Card& card);

// The thresholds. Percentages are the report's (fidelity.h, DesignReport); each reason fires
// when its number reaches its threshold (>=; for the "at most" ones, <=).

/// Likeness at and above which a card is Good; in (kGradeFairScore, 100].
inline constexpr double kGradeGoodScore = 70;
/// Likeness at and above which a card is Fair rather than Poor; in [0, kGradeGoodScore).
inline constexpr double kGradeFairScore = 40;
/// "blankCard": featuresShownPercent at or below this (almost no part of the model shows), as
/// well as no structure patch (patchCount <= 2) or no cut (cutCount == 0); percent, [0, 100).
inline constexpr double kGradeBlankFeaturesPercent = 5;
/// "modelDoesNotFit" (at best Poor): PlacementFit::onCardPercent at or below this; percent.
inline constexpr double kGradeDoesNotFitOnCardPercent = 50;
/// "modelClipped" (at best Fair): onCardPercent at or below this, above the one before.
inline constexpr double kGradeClippedOnCardPercent = 98;
/// "modelTooSmall" (at best Fair: the metrics, sampled at the design's pitch, see only a few
/// cells of such a model): PlacementFit::sizePercent at or below this, for a model on the card
/// (onCardPercent above kGradeClippedOnCardPercent); percent, [0, 100].
inline constexpr double kGradeSmallSizePercent = 25;
/// "curvedSurfacesStepped": fidelity surfaceDifferencePercent at or above this; percent.
inline constexpr double kGradeSteppedSurfacePercent = 50;
/// "outlineDiffers": fidelity contourDifferenceFrontPercent at or above this; percent.
inline constexpr double kGradeOutlinePercent = 50;
/// "shapeDiffers": fidelity volumeDifferencePercent at or above this; percent (may exceed 100).
inline constexpr double kGradeShapePercent = 50;
/// "partsShownBadly": featuresShownPercent at or below this (above the blank one); percent.
inline constexpr double kGradeFeaturesPercent = 50;
/// "silhouetteDiffers": fidelity silhouetteAgreementFront or silhouetteAgreement45 at or
/// below this (the card fills gaps of the model, or leaves parts of its outline out); [0, 1].
inline constexpr double kGradeSilhouetteAgreement = 0.8;
/// "partsLeftOut": this many Dropped changes or more; >= 1.
inline constexpr size_t kGradeDroppedParts = 1;

/// The grade of a design from its report and, when known, the placement's fit (designFromMesh
/// passes it; a design made from maps alone is graded without it, as if the whole model were on
/// the card at its full size). Deterministic; never fails.
///
/// Likeness = (100 - m) x (1 + a) / 2 x onCardPercent / 100, rounded, where m is the mean
/// mismatch of (min(volume, 100) + surface + 2 x front contour + 45-degree contour + 2 x (100 -
/// featuresShownPercent)) / 7: the weights by which the designer picks the closest card
/// (Construction::Auto), without its price per cut; and a the mean of the two silhouette
/// agreements (fidelity.h), which the mismatch misses: a card that fills the gaps of a
/// colonnade with wall has contours near the model's and a likeness to match, but not its
/// outline. Half the likeness rides on a: with all of it the sphere and the torus, which a
/// visitor calls fair, grade poor (docs/grade.md). A blank card scores 0.
///
/// Reasons, in this order (those up to weakPieces set the level; the others explain the score):
/// - "blankCard": no structure patch, no cut, or featuresShownPercent <= kGradeBlankFeaturesPercent
///   -> Poor, blank, likeness 0 (only the placement reasons are listed with it);
/// - "notFoldable", "notStable": the checks' verdicts -> at best Poor;
/// - "modelDoesNotFit" (onCardPercent <= kGradeDoesNotFitOnCardPercent) -> at best Poor, or
///   "modelClipped" (<= kGradeClippedOnCardPercent) -> at best Fair;
/// - "modelTooSmall" (sizePercent <= kGradeSmallSizePercent, the model on the card) -> at best Fair;
/// - "weakPieces": weakCount > 0 patches bend past the weak threshold -> at best Fair;
/// - "partsLeftOut" (Dropped changes >= kGradeDroppedParts), "partsShownBadly"
///   (featuresShownPercent <= kGradeFeaturesPercent), "curvedSurfacesStepped"
///   (surface >= kGradeSteppedSurfacePercent), "outlineDiffers" (front contour >=
///   kGradeOutlinePercent), "silhouetteDiffers" (either silhouette agreement <=
///   kGradeSilhouetteAgreement), "shapeDiffers" (volume >= kGradeShapePercent).
/// Otherwise the level is Good from kGradeGoodScore, Fair from kGradeFairScore, else Poor.
/// Tips (codes): "fitCard" (let the model fit: it is too large), "largerScale", "largerCard",
/// "turnModel", "finerDetail", "heavierPaper".
Grade gradeDesign(const DesignReport& report, const std::optional<PlacementFit>& fit = std::nullopt);

}  // namespace popcard
