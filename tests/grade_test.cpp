#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "popcard/design.h"
#include "popcard/grade.h"
#include "support/card_models.h"
#include "support/files.h"

using namespace popcard;

namespace {

// A coarse pitch keeps the suite fast under sanitizers; docs/grade.md has the grades at 0.5 mm.
constexpr double kPitchMm = 1;

Design designedOk(const Mesh& mesh, const PlacementOptions& placement = {}, double pitchMm = kPitchMm) {
  DesignFromMeshOptions options;
  options.maps.pitchMm = pitchMm;
  options.placement = placement;
  auto design = designFromMesh(mesh, Card{}, options);
  INFO(design.status().message());
  REQUIRE(design.isOk());
  return std::move(design).value();
}

Mesh assimpModel(const std::string& file) {
  auto loaded = test::loadFile(test::dataPath("models/assimp/" + file));
  REQUIRE(loaded.isOk());
  return std::move(loaded).value().mesh;
}

// A ramp as wide as it is deep, rising at 20 degrees toward the back: one slanted face, which a
// card can only show as a few steps.
Mesh ramp() {
  const float h = float(std::tan(20 * 3.14159265358979 / 180));
  const std::vector<float> positions{-0.5f, 0, 0, -0.5f, 0, 1, -0.5f, h, 0, 0.5f, 0, 0, 0.5f, 0, 1, 0.5f, h, 0};
  const std::vector<uint32_t> indices{0, 2, 1, 3, 4, 5, 0, 1, 4, 0, 4, 3, 1, 2, 5, 1, 5, 4, 2, 0, 3, 2, 3, 5};
  auto mesh = meshFromArrays(positions, indices);
  REQUIRE(mesh.isOk());
  return std::move(mesh).value().mesh;
}

bool hasReason(const Grade& grade, const std::string& code) {
  return std::any_of(grade.reasons.begin(), grade.reasons.end(), [&](const GradeNote& r) { return r.code == code; });
}
bool hasTip(const Grade& grade, const std::string& code) {
  return std::any_of(grade.tips.begin(), grade.tips.end(), [&](const GradeNote& t) { return t.code == code; });
}

std::string codes(const Grade& grade) {
  std::string out = gradeLevelName(grade.level) + std::string(" ") + std::to_string(grade.score);
  for (const GradeNote& r : grade.reasons) out += " " + r.code;
  return out;
}

// A card that gets nothing wrong: foldable, stable, with structure and cuts, every metric 0.
DesignReport perfectReport() {
  DesignReport r;
  r.foldable = true;
  r.stable = true;
  r.patchCount = 12;
  r.cutCount = 6;
  r.featuresShownPercent = 100;
  return r;
}

DesignChange dropped() {
  DesignChange change;
  change.kind = DesignChange::Kind::Dropped;
  return change;
}

}  // namespace

TEST_CASE("the stairs grade good, a model scaled past the card poor and blank, a ramp poor", "[grade]") {
  const Design stairs = designedOk(test::loadSharedModel("stairs.glb"));
  INFO(codes(stairs.report.grade));
  CHECK(stairs.report.grade.level == GradeLevel::Good);
  CHECK(stairs.report.grade.score >= kGradeGoodScore);
  CHECK(stairs.report.grade.tips.empty());
  CHECK_FALSE(stairs.report.grade.blank);

  // The 1.65 m duck at true size (1000 mm per metre): a sliver of it on the card, no cuts.
  PlacementOptions trueSize;
  trueSize.scale = 1000;
  const Design duck = designedOk(assimpModel("duck.glb"), trueSize);
  INFO(codes(duck.report.grade));
  CHECK(duck.report.grade.level == GradeLevel::Poor);
  CHECK(duck.report.grade.blank);
  CHECK(duck.report.grade.score == 0);
  CHECK(duck.report.grade.reasons.front().code == "blankCard");
  CHECK(hasReason(duck.report.grade, "modelDoesNotFit"));
  CHECK(hasTip(duck.report.grade, "fitCard"));

  // The stairs at a twentieth of their size (3.5 mm high): nothing but the base.
  PlacementOptions tiny;
  tiny.scale = 50;
  const Design small = designedOk(test::loadSharedModel("stairs.glb"), tiny);
  INFO(codes(small.report.grade));
  CHECK(small.report.grade.level == GradeLevel::Poor);
  CHECK(small.report.grade.blank);
  CHECK(hasReason(small.report.grade, "modelTooSmall"));
  CHECK(hasTip(small.report.grade, "largerScale"));

  // At the default pitch, as the CLI and the page design it (the grade is calibrated there).
  const Design slope = designedOk(ramp(), {}, MapOptions{}.pitchMm);
  INFO(codes(slope.report.grade));
  CHECK(slope.report.grade.level == GradeLevel::Poor);
  CHECK(hasReason(slope.report.grade, "curvedSurfacesStepped"));
  CHECK(hasTip(slope.report.grade, "turnModel"));
}

TEST_CASE("designParallel grades without the placement, designFromMesh with it", "[grade]") {
  const Card card;
  const test::RenderedModel stairs = test::renderPlacedSharedModel("stairs.glb", kPitchMm);
  auto segments = segment(stairs.maps);
  REQUIRE(segments.isOk());
  auto fromMaps = designParallel(stairs.maps, segments.value(), card);
  REQUIRE(fromMaps.isOk());
  const DesignReport& report = fromMaps.value().report;
  CHECK(report.grade.level == gradeDesign(report).level);
  CHECK(report.grade.score == gradeDesign(report).score);
  // The auto-fit leaves the whole model on the card at 90 % of the size that fits.
  const PlacementFit fit = measurePlacementFit(test::loadSharedModel("stairs.glb"), stairs.mesh, card);
  CHECK(fit.onCardPercent == Approx(100));
  CHECK(fit.sizePercent == Approx(90).margin(0.01));
  CHECK(fit.sizePercent == Approx(stairs.mesh.boundUsedPercent));
  const Design whole = designedOk(test::loadSharedModel("stairs.glb"));
  CHECK(whole.report.grade.score == gradeDesign(whole.report, fit).score);
}

TEST_CASE("the placement's fit measures the model's area within the closed card's reach", "[grade]") {
  // A 1 m square facing up at y = 0 (two triangles): at 100 mm per metre, placed at x in
  // [-50, 50] mm, z in [0, 100] mm on a 100 mm wide card whose back and floor are 95 mm:
  // x >= 0 keeps half of it, z <= 95 (y + z within the closed card) 95 % of that half.
  auto square = meshFromArrays({-0.5f, 0, 0, 0.5f, 0, 0, 0.5f, 0, 1, -0.5f, 0, 1}, {0, 1, 2, 0, 2, 3});
  REQUIRE(square.isOk());
  Card card;
  card.widthMm = 100;
  PlacedMesh placed;
  placed.modelToCardMm = {100, 0, 0, 0, 0, 100, 0, 0, 0, 0, 100, 0, 0, 0, 0, 1};
  const PlacementFit fit = measurePlacementFit(square.value().mesh, placed, card);
  CHECK(fit.onCardPercent == Approx(47.5));
  CHECK(fit.sizePercent == Approx(100));  // 50 mm of x, y + z up to 95 mm: the closed card's reach
  placed.modelToCardMm[12] = 50;          // centred on the card: all of x, 95 % of z
  CHECK(measurePlacementFit(square.value().mesh, placed, card).onCardPercent == Approx(95));
  Card bad;
  bad.widthMm = -1;
  CHECK(measurePlacementFit(square.value().mesh, placed, bad).onCardPercent == 100);
}

TEST_CASE("a perfect report is good; each reason fires exactly at its threshold", "[grade]") {
  const Grade perfect = gradeDesign(perfectReport());
  CHECK(perfect.level == GradeLevel::Good);
  CHECK(perfect.score == 100);
  CHECK(perfect.reasons.empty());
  CHECK(perfect.tips.empty());

  // Each metric on its threshold, then just short of it.
  struct Case {
    const char* code;
    void (*set)(DesignReport&, bool at);
  };
  const Case cases[] = {
      {"curvedSurfacesStepped",
       [](DesignReport& r, bool at) { r.fidelity.surfaceDifferencePercent = kGradeSteppedSurfacePercent - (at ? 0 : 0.01); }},
      {"outlineDiffers",
       [](DesignReport& r, bool at) { r.fidelity.contourDifferenceFrontPercent = kGradeOutlinePercent - (at ? 0 : 0.01); }},
      {"shapeDiffers",
       [](DesignReport& r, bool at) { r.fidelity.volumeDifferencePercent = kGradeShapePercent - (at ? 0 : 0.01); }},
      {"partsShownBadly", [](DesignReport& r, bool at) { r.featuresShownPercent = kGradeFeaturesPercent + (at ? 0 : 0.01); }},
      {"silhouetteDiffers",
       [](DesignReport& r, bool at) { r.fidelity.silhouetteAgreement45 = kGradeSilhouetteAgreement + (at ? 0 : 0.01); }},
      {"partsLeftOut", [](DesignReport& r, bool at) { r.changes.assign(kGradeDroppedParts - (at ? 0 : 1), dropped()); }},
      {"weakPieces", [](DesignReport& r, bool at) { r.weakCount = at ? 1 : 0; }},
      {"notFoldable", [](DesignReport& r, bool at) { r.foldable = !at; }},
      {"notStable", [](DesignReport& r, bool at) { r.stable = !at; }},
      {"blankCard", [](DesignReport& r, bool at) { r.featuresShownPercent = kGradeBlankFeaturesPercent + (at ? 0 : 0.01); }},
  };
  for (const Case& c : cases) {
    INFO(c.code);
    DesignReport at = perfectReport(), below = perfectReport();
    c.set(at, true);
    c.set(below, false);
    const Grade fired = gradeDesign(at);
    INFO(codes(fired));
    CHECK(hasReason(fired, c.code));
    // Every reason but a failed check says what to try.
    if (std::string(c.code) != "notFoldable" && std::string(c.code) != "notStable") CHECK_FALSE(fired.tips.empty());
    CHECK_FALSE(hasReason(gradeDesign(below), c.code));
  }

  // The placement's reasons, by PlacementFit.
  const auto fitted = [](double onCard, double size) {
    PlacementFit fit;
    fit.onCardPercent = onCard;
    fit.sizePercent = size;
    return gradeDesign(perfectReport(), fit);
  };
  CHECK(hasReason(fitted(kGradeDoesNotFitOnCardPercent, 90), "modelDoesNotFit"));
  CHECK_FALSE(hasReason(fitted(kGradeDoesNotFitOnCardPercent + 0.01, 90), "modelDoesNotFit"));
  CHECK(hasReason(fitted(kGradeDoesNotFitOnCardPercent + 0.01, 90), "modelClipped"));
  CHECK(hasReason(fitted(kGradeClippedOnCardPercent, 90), "modelClipped"));
  CHECK(fitted(kGradeClippedOnCardPercent + 0.01, 90).reasons.empty());
  CHECK(hasReason(fitted(100, kGradeSmallSizePercent), "modelTooSmall"));
  CHECK(fitted(100, kGradeSmallSizePercent).level == GradeLevel::Fair);
  CHECK_FALSE(hasReason(fitted(100, kGradeSmallSizePercent + 0.01), "modelTooSmall"));
  // No structure or no cut is blank whatever the metrics say.
  DesignReport bare = perfectReport();
  bare.patchCount = 2;
  CHECK(gradeDesign(bare).level == GradeLevel::Poor);
  CHECK(gradeDesign(bare).blank);
  bare = perfectReport();
  bare.cutCount = 0;
  CHECK(gradeDesign(bare).level == GradeLevel::Poor);
  CHECK(gradeDesign(bare).blank);
  CHECK(gradeDesign(bare).score == 0);
  CHECK_FALSE(gradeDesign(perfectReport()).blank);
}

TEST_CASE("the levels follow the likeness score, capped by the checks and the fit", "[grade]") {
  // Likeness 100 - m, m = the weighted mean of seven shares: the front contour counts twice.
  DesignReport front = perfectReport();
  front.fidelity.contourDifferenceFrontPercent = 35;
  CHECK(gradeDesign(front).score == 90);
  const auto scored = [](double likeness) {
    // Volume, surface, 45-degree contour and features together: 7 x (100 - likeness) / 5 each.
    DesignReport r = perfectReport();
    const double share = 7 * (100 - likeness) / 5;
    r.fidelity.volumeDifferencePercent = share;
    r.fidelity.surfaceDifferencePercent = share;
    r.fidelity.contourDifference45Percent = share;
    r.featuresShownPercent = 100 - share;
    return gradeDesign(r);
  };
  CHECK(scored(kGradeGoodScore).level == GradeLevel::Good);
  CHECK(scored(kGradeGoodScore - 1).level == GradeLevel::Fair);
  CHECK(scored(kGradeFairScore).level == GradeLevel::Fair);
  CHECK(scored(kGradeFairScore - 1).level == GradeLevel::Poor);
  CHECK(scored(kGradeFairScore).score == kGradeFairScore);

  DesignReport unstable = perfectReport();
  unstable.stable = false;
  CHECK(gradeDesign(unstable).level == GradeLevel::Poor);
  DesignReport weak = perfectReport();
  weak.weakCount = 2;
  CHECK(gradeDesign(weak).level == GradeLevel::Fair);
  CHECK(hasTip(gradeDesign(weak), "heavierPaper"));
  PlacementFit half;
  half.onCardPercent = 40;
  const Grade offCard = gradeDesign(perfectReport(), half);
  CHECK(offCard.level == GradeLevel::Poor);
  CHECK(offCard.score == 40);  // the metrics' 100, times the share on the card
  CHECK(offCard.reasons.front().code == "modelDoesNotFit");
  CHECK(offCard.reasons.front().text == "The model does not fit the card: 40 % of it is on the card");
  CHECK(std::string(gradeLevelName(GradeLevel::Poor)) == "poor");

  // Half the likeness rides on the silhouettes' mean agreement: a card whose silhouettes agree
  // with the model's on 80 % of what they cover loses a tenth of its score.
  DesignReport filled = perfectReport();
  filled.fidelity.silhouetteAgreementFront = 0.7;
  filled.fidelity.silhouetteAgreement45 = 0.9;
  CHECK(gradeDesign(filled).score == 90);
  CHECK(hasReason(gradeDesign(filled), "silhouetteDiffers"));
}
