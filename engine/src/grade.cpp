// The grade of a design (grade.h); the thresholds and docs/grade.md say how they were chosen.
#include "popcard/grade.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "design/score.h"
#include "popcard/design.h"

namespace popcard {

namespace {

using Point = std::array<double, 3>;

// A half-space a . p + b >= 0 of the card's reach.
struct HalfSpace {
  Point a;
  double b;
  double distance(const Point& p) const { return a[0] * p[0] + a[1] * p[1] + a[2] * p[2] + b; }
};

std::vector<Point> clip(const std::vector<Point>& polygon, const HalfSpace& h) {
  std::vector<Point> out;
  for (size_t k = 0; k < polygon.size(); ++k) {
    const Point& p = polygon[k];
    const Point& q = polygon[(k + 1) % polygon.size()];
    const double dp = h.distance(p), dq = h.distance(q);
    if (dp >= 0) out.push_back(p);
    if ((dp >= 0) != (dq >= 0)) {
      const double t = dp / (dp - dq);
      out.push_back({p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]), p[2] + t * (q[2] - p[2])});
    }
  }
  return out;
}

// Area of a planar polygon in 3D: half the length of the sum of its edges' cross products.
double area(const std::vector<Point>& polygon) {
  Point sum{0, 0, 0};
  for (size_t k = 0; k < polygon.size(); ++k) {
    const Point& p = polygon[k];
    const Point& q = polygon[(k + 1) % polygon.size()];
    sum[0] += p[1] * q[2] - p[2] * q[1];
    sum[1] += p[2] * q[0] - p[0] * q[2];
    sum[2] += p[0] * q[1] - p[1] * q[0];
  }
  return 0.5 * std::sqrt(sum[0] * sum[0] + sum[1] * sum[1] + sum[2] * sum[2]);
}

// A whole percent, except that a share that is neither none nor all never reads as either.
std::string percent(double value) {
  if (value > 0 && value < 0.5) return "under 1 %";
  if (value > 99.5 && value < 100) return "over 99 %";
  char text[32];
  std::snprintf(text, sizeof text, "%.0f %%", value);
  return text;
}

// The reasons and tips as they are found; each tip is kept once, where it is first called for.
class Verdict {
 public:
  void reason(const char* code, std::string text) { grade_.reasons.push_back({code, std::move(text)}); }
  void tip(const char* code) {
    for (const GradeNote& t : grade_.tips)
      if (t.code == code) return;
    grade_.tips.push_back({code, tipText(code)});
  }
  void atBest(GradeLevel level) { worst_ = std::max(worst_, level); }
  Grade finish(double score, bool blank = false) {
    grade_.score = score;
    grade_.blank = blank;
    const GradeLevel byScore = score >= kGradeGoodScore   ? GradeLevel::Good
                               : score >= kGradeFairScore ? GradeLevel::Fair
                                                          : GradeLevel::Poor;
    grade_.level = std::max(byScore, worst_);
    return std::move(grade_);
  }

 private:
  static std::string tipText(const std::string& code) {
    if (code == "fitCard") return "Use a smaller scale, or let the model fit the card (automatic scale)";
    if (code == "largerScale") return "Use a larger scale, or let the model fit the card (automatic scale)";
    if (code == "largerCard") return "Use a larger card";
    if (code == "turnModel") return "Turn the model so that its large flat faces face the front or the top";
    if (code == "finerDetail") return "Use finer detail (a smaller pitch and minimum patch width)";
    return "Use heavier card stock";  // heavierPaper
  }
  Grade grade_;
  GradeLevel worst_ = GradeLevel::Good;
};

// The placement's reasons and their tips.
void placementReasons(const PlacementFit& fit, Verdict& verdict) {
  const double off = 100 - fit.onCardPercent;
  if (fit.onCardPercent <= kGradeDoesNotFitOnCardPercent) {
    verdict.reason("modelDoesNotFit", "The model does not fit the card: " +
                                          (fit.onCardPercent > 0 ? percent(fit.onCardPercent) + " of it is" : "none of it is") +
                                          " on the card");
    verdict.atBest(GradeLevel::Poor);
  } else if (fit.onCardPercent <= kGradeClippedOnCardPercent) {
    verdict.reason("modelClipped", percent(off) + " of the model is off the card and left out");
    verdict.atBest(GradeLevel::Fair);
  }
  if (fit.onCardPercent <= kGradeClippedOnCardPercent) {
    verdict.tip("fitCard");
    verdict.tip("largerCard");
  } else if (fit.sizePercent <= kGradeSmallSizePercent) {
    verdict.reason("modelTooSmall", "The model is small on the card (it fills " + percent(fit.sizePercent) +
                                        " of it): its details are finer than the card can cut");
    verdict.atBest(GradeLevel::Fair);
    verdict.tip("largerScale");
  }
}

// The blank card's sentence; empty when the card is not blank.
std::string blankText(const DesignReport& r) {
  if (r.patchCount <= 2) return "The card is blank: nothing of the model pops up";
  if (r.cutCount == 0) return "The card is blank: it has no cuts, so nothing of the model's shape pops up";
  if (r.featuresShownPercent <= 0) return "The card is nearly blank: none of the model's parts show";
  if (r.featuresShownPercent <= kGradeBlankFeaturesPercent)
    return "The card is nearly blank: " + percent(r.featuresShownPercent) + " of the model's parts show";
  return {};
}

}  // namespace

const char* gradeLevelName(GradeLevel level) {
  switch (level) {
    case GradeLevel::Good: return "good";
    case GradeLevel::Fair: return "fair";
    case GradeLevel::Poor: return "poor";
  }
  return "unknown";
}

PlacementFit measurePlacementFit(const Mesh& mesh, const PlacedMesh& placed, const Card& card) {
  PlacementFit fit;
  if (!validateCard(card).isOk()) return fit;
  const size_t vertices = mesh.positions.size() / 3;
  const auto& m = placed.modelToCardMm;
  const auto toCard = [&](uint32_t v) {
    const double x = mesh.positions[3 * v], y = mesh.positions[3 * v + 1], z = mesh.positions[3 * v + 2];
    return Point{m[0] * x + m[4] * y + m[8] * z + m[12], m[1] * x + m[5] * y + m[9] * z + m[13],
                 m[2] * x + m[6] * y + m[10] * z + m[14]};
  };
  const double limit = card.closedLimitMm();
  const std::array<HalfSpace, 5> reach{HalfSpace{{1, 0, 0}, 0}, HalfSpace{{-1, 0, 0}, card.widthMm},
                                       HalfSpace{{0, 1, 0}, 0}, HalfSpace{{0, 0, 1}, 0},
                                       HalfSpace{{0, -1, -1}, limit}};
  double total = 0, kept = 0, xMin = HUGE_VAL, xMax = -HUGE_VAL, reachMax = 0;
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    if (mesh.indices[t] >= vertices || mesh.indices[t + 1] >= vertices || mesh.indices[t + 2] >= vertices) return {};
    std::vector<Point> polygon{toCard(mesh.indices[t]), toCard(mesh.indices[t + 1]), toCard(mesh.indices[t + 2])};
    total += area(polygon);
    for (const HalfSpace& h : reach)
      if (polygon.size() >= 3) polygon = clip(polygon, h);
    if (polygon.size() < 3) continue;
    kept += area(polygon);
    for (const Point& p : polygon) {
      xMin = std::min(xMin, p[0]);
      xMax = std::max(xMax, p[0]);
      reachMax = std::max(reachMax, p[1] + p[2]);
    }
  }
  if (!std::isfinite(total) || !std::isfinite(kept)) return {};
  if (total > 0) fit.onCardPercent = std::min(100.0, 100 * kept / total);
  fit.sizePercent = kept > 0 ? std::min(100.0, 100 * std::max((xMax - xMin) / card.widthMm, reachMax / limit)) : 0;
  return fit;
}

Grade gradeDesign(const DesignReport& r, const std::optional<PlacementFit>& fit) {
  Verdict verdict;
  const std::string blank = blankText(r);
  if (!blank.empty()) {
    verdict.reason("blankCard", blank);
    verdict.atBest(GradeLevel::Poor);
    if (fit) placementReasons(*fit, verdict);
    // A model wholly on the card and of a fair size shows nothing from where it faces.
    if (!fit || (fit->onCardPercent > kGradeClippedOnCardPercent && fit->sizePercent > kGradeSmallSizePercent))
      verdict.tip("turnModel");
    return verdict.finish(0, true);
  }
  if (!r.foldable) {
    verdict.reason("notFoldable", "The card does not fold flat");
    verdict.atBest(GradeLevel::Poor);
  }
  if (!r.stable) {
    verdict.reason("notStable", "The card does not stand up by itself");
    verdict.atBest(GradeLevel::Poor);
  }
  if (fit) placementReasons(*fit, verdict);
  if (r.weakCount > 0) {
    verdict.reason("weakPieces", std::to_string(r.weakCount) +
                                     (r.weakCount == 1 ? " piece bends under its own weight" : " pieces bend under their own weight"));
    verdict.atBest(GradeLevel::Fair);
    verdict.tip("heavierPaper");
  }
  const FidelityReport& f = r.fidelity;
  const size_t dropped = size_t(std::count_if(r.changes.begin(), r.changes.end(), [](const DesignChange& c) {
    return c.kind == DesignChange::Kind::Dropped;
  }));
  if (dropped >= kGradeDroppedParts) {
    verdict.reason("partsLeftOut", std::to_string(dropped) + (dropped == 1 ? " part of the model was" : " parts of the model were") +
                                       " left out (too thin to cut, hidden or overhanging)");
    verdict.tip("finerDetail");
    verdict.tip("largerCard");
  }
  if (r.featuresShownPercent <= kGradeFeaturesPercent) {
    verdict.reason("partsShownBadly", "Only " + percent(r.featuresShownPercent) + " of the model's parts show on the card");
    verdict.tip("turnModel");
    verdict.tip("finerDetail");
  }
  if (f.surfaceDifferencePercent >= kGradeSteppedSurfacePercent) {
    verdict.reason("curvedSurfacesStepped", "The model's curved and slanted surfaces become flat steps (" +
                                                percent(f.surfaceDifferencePercent) + " of its surface differs)");
    verdict.tip("turnModel");
  }
  if (f.contourDifferenceFrontPercent >= kGradeOutlinePercent) {
    verdict.reason("outlineDiffers", "Seen from the front, the card's outlines differ from the model's (" +
                                         percent(f.contourDifferenceFrontPercent) + ")");
    verdict.tip("turnModel");
  }
  const double silhouette = std::min(f.silhouetteAgreementFront, f.silhouetteAgreement45);
  if (silhouette <= kGradeSilhouetteAgreement) {
    const bool front = f.silhouetteAgreementFront <= f.silhouetteAgreement45;
    verdict.reason("silhouetteDiffers", std::string("Seen ") + (front ? "from the front" : "from 45 degrees") +
                                            ", the card's silhouette covers " + percent(100 * silhouette) +
                                            " of what it and the model cover together (gaps filled or parts left out)");
    verdict.tip("finerDetail");
  }
  if (f.volumeDifferencePercent >= kGradeShapePercent) {
    verdict.reason("shapeDiffers", "The card's shape differs from the model's by " +
                                       percent(f.volumeDifferencePercent) + " of its volume");
    verdict.tip("turnModel");
  }
  // The volume term is capped: a card can add more paper than the model has volume.
  const double mismatch =
      detail::weightedMismatch(std::min(f.volumeDifferencePercent, 100.0), f, r.featuresShownPercent) / detail::kMismatchWeights;
  const double onCard = fit ? fit->onCardPercent : 100;
  // Half the likeness rides on the silhouettes: the calibration of docs/grade.md.
  const double agreement = (f.silhouetteAgreementFront + f.silhouetteAgreement45) / 2;
  const double score = std::round(std::clamp((100 - mismatch) * (1 + agreement) / 2 * onCard / 100, 0.0, 100.0));
  return verdict.finish(std::isfinite(score) ? score : 0);
}

}  // namespace popcard
