// The card score's weights, shared by the designer (mismatchScore, design.h), the hole cutter
// (cutHoles: what an opening's cuts cost) and the grade's likeness (grade.cpp).
#pragma once

#include "popcard/fidelity.h"

namespace popcard::detail {

/// What one cut adds to mismatchScore, in percent points of the fidelity metrics.
constexpr double kScorePerCut = 0.5;

/// How unlike its model a card is, in percent points of the fidelity metrics: volume + surface
/// + 2 x front contour + 45-degree contour + 2 x the parts not shown (the contours and the parts
/// weigh double: they are what a visitor sees first). mismatchScore adds kScorePerCut a cut;
/// the grade's likeness is 100 minus its mean (kMismatchWeights).
inline double weightedMismatch(double volumePercent, const FidelityReport& f, double featuresShownPercent) {
  return volumePercent + f.surfaceDifferencePercent + 2 * f.contourDifferenceFrontPercent + f.contourDifference45Percent +
         2 * (100 - featuresShownPercent);
}
constexpr double kMismatchWeights = 7;

}  // namespace popcard::detail
