// The parallel designer's cards: a Fit says how one candidate card is fitted, and a Fitter
// builds it (fit.cpp) by running the stages of design_stages.h down the fallback ladder and
// measuring the card against the model. designParallel (design.cpp) lists the fits, builds
// them and chooses the card it keeps.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "design_stages.h"
#include "design/vfold/vstage.h"
#include "popcard/design.h"
#include "popcard/fidelity.h"

namespace popcard::detail {

/// Whole cells for a length at a pitch, rounded up, at least one.
inline int cellsFor(double mm, double pitch) { return std::max(1, int(std::ceil(mm / pitch - 1e-9))); }

/// One card the designer may build: its fit's costs and construction, and what else it is
/// built with. A new kind of candidate card is one more Fit in designParallel's list, or a field
/// here that Fitter::build reads.
struct Fit {
  /// The fit's weights: DesignOptions::tuning, or under Auto a second fit's (surface first, or
  /// the coarser strips of the cards fitted to beat the naive one).
  DesignTuning costs;
  Construction construction = Construction::Staircase;  ///< Staircase or Box
  bool sills = false;  ///< openings get sills (addSills)
  /// Also fitted to the maps with thin parts widened (widenThinParts); of the two cards, the
  /// widened one is kept only when it scores less (mismatchScore).
  bool alsoWidened = false;
  bool mirrored = false;  ///< the right half's strips the left's mirror image (mirrorSymmetric maps)
  /// Sliced per segment (segment_slice.cpp): strips at the segments' own slices, each row
  /// fitted to the segment it shows, instead of chooseStrips and the rows' medians.
  bool perSegment = false;
  /// Columns kept plain back and floor, for v-structures (vstage.h); empty: none.
  Reservation reserved;
};

/// The maps and segmentation a card is fitted to (the model's, its thin parts widened), and the
/// model's own, which the report's losses are counted on.
struct FitInputs {
  const Maps45& maps;
  const Segmentation& segmentation;
  const Maps45& modelMaps;
  const Segmentation& modelSegmentation;
  bool mirror = false;  ///< mirror the left half's strips onto the right (mirrorSymmetric maps)
  /// Thin parts of the model that could not be widened (Widened::blocked): reported as dropped
  /// where the card does not show them.
  const std::vector<CellRegion>* blocked = nullptr;
};

/// What the cards of one design share, computed once: the metrics, the model's contours, the
/// maps with thin parts widened, and the guides of both maps. Holds references to the maps,
/// segmentation and card it is made from; build is safe to call from several threads.
class Fitter {
 public:
  /// Validated options: designParallel's checks passed.
  Fitter(const Maps45& maps, const Segmentation& segmentation, const Card& card, const DesignOptions& options);
  Fitter(const Fitter&) = delete;
  Fitter& operator=(const Fitter&) = delete;

  /// The card of `fit`, measured (report.fidelity at metrics()); its stages go to `progress`
  /// with fractions of its own run. Internal if even the box fallback fails the checks; the
  /// strength analysis' errors as they are.
  Result<Design> build(const Fit& fit, const DesignProgress& progress) const;

  /// The report's metrics: the default tolerances at the maps' pitch.
  const FidelityOptions& metrics() const { return metrics_; }
  /// The model's contours at metrics(), which the fit and the metrics of every card read.
  const ModelContours& model() const { return model_; }

 private:
  Result<Design> fitted(const FitInputs& inputs, const Fit& fit, const DesignProgress& progress) const;

  const Maps45& maps_;
  const Segmentation& segmentation_;
  const Card& card_;
  const DesignOptions& options_;
  const FidelityOptions metrics_;
  const ModelContours model_;
  const Widened widened_;
  const bool widen_;
  const FitInputs own_{maps_, segmentation_, maps_, segmentation_, false, &widened_.blocked};
  const FitInputs mirroredOwn_{maps_, segmentation_, maps_, segmentation_, true, &widened_.blocked};
  const FitInputs thick_{widened_.maps, widened_.segmentation, maps_, segmentation_, false, &widened_.blocked};
  const SliceGuides guides_;
  const OpeningGuides openingGuides_;
  const SliceGuides thickGuides_;
  const OpeningGuides thickOpeningGuides_;
};

}  // namespace popcard::detail
