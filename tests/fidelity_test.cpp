#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "contour_image.h"
#include "popcard/baseline.h"
#include "popcard/checks.h"
#include "popcard/design.h"
#include "popcard/fidelity.h"
#include "popcard/plan_from_grid.h"
#include "popcard/segment.h"
#include "support/card_models.h"
#include "support/files.h"

using namespace popcard;

namespace {

// A closed box [x0, x1] x [0, height] x [0, depth] in card mm, standing on the floor against the
// back, outward-wound.
Mesh boxMesh(float x0, float x1, float height, float depth) {
  const std::vector<float> p{x0, 0, 0,     x1, 0, 0,     x1, height, 0,     x0, height, 0,
                             x0, 0, depth, x1, 0, depth, x1, height, depth, x0, height, depth};
  const std::vector<uint32_t> idx{0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
                                  3, 7, 6, 3, 6, 2, 0, 4, 7, 0, 7, 3, 1, 2, 6, 1, 6, 5};
  auto mesh = meshFromArrays(p, idx);
  REQUIRE(mesh.isOk());
  return std::move(mesh).value().mesh;
}

PlacedMesh placeAsIs(const Mesh& mesh, const Card& card) {
  PlacementOptions placement;
  placement.scale = 1;
  placement.offsetXMm = placement.offsetYMm = placement.offsetZMm = 0;
  auto placed = placeOnCard(mesh, card, placement);
  REQUIRE(placed.isOk());
  return std::move(placed).value();
}

// The plan of one box B - H(h) - V(d) - F over x in [x0, x1] on the default card at 0.5 mm;
// the bare card when x0 >= x1.
Plan boxPlan(double x0, double x1, double h, double d) {
  const Card card;
  const double pitch = 0.5;
  LabelGrid grid;
  grid.columns = int(card.widthMm / pitch);
  grid.rows = int((card.backHeightMm + card.floorDepthMm) / pitch);
  grid.pitchMm = pitch;
  grid.uTopMm = card.backHeightMm;
  for (int j = 0; j < grid.rows; ++j)
    for (int i = 0; i < grid.columns; ++i) {
      const double x = (i + 0.5) * pitch, u = grid.uTopMm - (j + 0.5) * pitch;
      int32_t label = u > 0 ? 0 : 1;
      if (x > x0 && x < x1 && u < h && u > -d) label = u > h - d ? 2 : 3;
      grid.labels.push_back(label);
    }
  std::vector<GridPatch> patches{{0, PatchRole::Back, {Orientation::V, 0}}, {1, PatchRole::Floor, {Orientation::H, 0}}};
  if (x0 < x1) {
    patches.push_back({2, PatchRole::Structure, {Orientation::H, h}});
    patches.push_back({3, PatchRole::Structure, {Orientation::V, d}});
  }
  auto plan = planFromGrid(grid, patches);
  REQUIRE(plan.isOk());
  return std::move(plan).value();
}

FidelityReport measureOk(const Plan& plan, const PlacedMesh& placed, const Card& card = {}) {
  auto report = measureFidelity(plan, placed, card);
  INFO(report.status().message());
  REQUIRE(report.isOk());
  return report.value();
}

// The designer's hinge rule, so the baseline is held to the same stability standard.
void requireFoldableAndStable(const Plan& plan) {
  CheckOptions checks;
  checks.minHingeLengthMm = DesignOptions{}.minFoldLengthMm;
  auto fold = checkFoldability(plan, checks);
  REQUIRE(fold.isOk());
  for (const Violation& v : fold.value().violations) INFO(violationKindName(v.kind) << ": " << v.message);
  CHECK(fold.value().foldable());
  auto stab = checkStability(plan, checks);
  REQUIRE(stab.isOk());
  CHECK(stab.value().stable);
}

Plan baselineOf(const PlacedMesh& placed, const Card& card = {}) {
  auto maps = render45(placed, card);
  REQUIRE(maps.isOk());
  auto plan = designBaseline(maps.value(), card);
  INFO(plan.status().message());
  REQUIRE(plan.isOk());
  return std::move(plan).value();
}

}  // namespace

TEST_CASE("a box designed exactly reproduces the box", "[fidelity]") {
  const Card card;
  const PlacedMesh placed = placeAsIs(boxMesh(100, 160, 30, 20), card);
  const FidelityReport r = measureOk(boxPlan(100, 160, 30, 20), placed);
  CHECK(r.visibleModelCells == size_t(120 * 100));  // 60 mm wide, 30 + 20 mm of plan rows
  CHECK(r.volumeDifferencePercent < 0.01);
  CHECK(r.surfaceDifferencePercent < 0.01);
  CHECK(r.meanDepthErrorMm < 1e-4);
  CHECK(r.contourDifferenceFrontPercent < 5);
  CHECK(r.contourDifference45Percent < 5);
  CHECK(r.patchCount == 4);
  CHECK(r.foldCount == 5);  // B-H, H-V, V-F and the central fold either side of the box
  CHECK(r.cutCount == 2);   // each side of H and V is one straight line
  CHECK(r.totalFoldLengthMm == Approx(3 * 60 + 277 - 60));
}

// A colonnade: a roof over x in [100, 160], y in [25, 30], on `columns` posts 4 mm wide spread
// evenly under it, all 20 mm deep; the back shows between the posts.
Mesh colonnadeMesh(int columns) {
  std::vector<float> p;
  std::vector<uint32_t> idx;
  const auto box = [&](float x0, float x1, float y0, float y1) {
    const auto base = uint32_t(p.size() / 3);
    for (int k = 0; k < 8; ++k) p.insert(p.end(), {k & 1 ? x1 : x0, k & 2 ? y1 : y0, k & 4 ? 20.0f : 0.0f});
    const uint32_t faces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
    for (const auto& f : faces)
      for (int t : {0, 1, 2, 0, 2, 3}) idx.push_back(base + f[t]);
  };
  box(100, 160, 25, 30);
  for (int c = 0; c < columns; ++c) {
    const float x = 100 + float(c) * (60 - 4) / float(columns - 1);
    box(x, x + 4, 0, 25);
  }
  auto mesh = meshFromArrays(p, idx);
  REQUIRE(mesh.isOk());
  return std::move(mesh).value().mesh;
}

TEST_CASE("silhouette agreement: a box's card matches it, a card that fills a colonnade's gaps does not", "[fidelity]") {
  const Card card;
  const FidelityReport box = measureOk(boxPlan(100, 160, 30, 20), placeAsIs(boxMesh(100, 160, 30, 20), card));
  CHECK(box.silhouetteAgreementFront > 0.98);
  CHECK(box.silhouetteAgreement45 > 0.98);
  // The same solid card against seven free posts under a roof: the gaps between the posts, which
  // the card fills with wall, are 52 % of what either covers in front (36 of 60 mm below the roof).
  const FidelityReport filled = measureOk(boxPlan(100, 160, 30, 20), placeAsIs(colonnadeMesh(7), card));
  INFO("front " << filled.silhouetteAgreementFront << ", 45 " << filled.silhouetteAgreement45);
  CHECK(filled.silhouetteAgreementFront < 0.6);
  CHECK(filled.silhouetteAgreement45 < 0.8);
  CHECK(filled.silhouetteAgreement45 < box.silhouetteAgreement45 - 0.15);
  CHECK(filled.silhouetteAgreementFront < box.silhouetteAgreementFront - 0.3);
  // No card at all covers nothing the model covers.
  const FidelityReport bare = measureOk(boxPlan(0, 0, 30, 20), placeAsIs(colonnadeMesh(7), card));
  CHECK(bare.silhouetteAgreementFront == 0);
  CHECK(bare.silhouetteAgreement45 == 0);
}

TEST_CASE("the designer's card of a colonnade keeps its silhouette better than a solid wall does", "[fidelity]") {
  const Card card;
  const Mesh colonnade = colonnadeMesh(7);
  const PlacedMesh placed = placeAsIs(colonnade, card);
  auto maps = render45(placed, card);
  REQUIRE(maps.isOk());
  auto segments = segment(maps.value());
  REQUIRE(segments.isOk());
  auto design = designParallel(maps.value(), segments.value(), card);
  REQUIRE(design.isOk());
  const FidelityReport& designed = design.value().report.fidelity;
  const FidelityReport wall = measureOk(boxPlan(100, 160, 30, 20), placed);
  INFO("designed front " << designed.silhouetteAgreementFront << ", 45 " << designed.silhouetteAgreement45
                         << "; wall " << wall.silhouetteAgreementFront << ", " << wall.silhouetteAgreement45
                         << "; grade " << design.value().report.grade.score);
  CHECK(designed.silhouetteAgreementFront > wall.silhouetteAgreementFront);
  // The grade sees the difference: the wall's report, with every other number the designer's,
  // scores lower.
  DesignReport asWall = design.value().report;
  asWall.fidelity.silhouetteAgreementFront = wall.silhouetteAgreementFront;
  asWall.fidelity.silhouetteAgreement45 = wall.silhouetteAgreement45;
  CHECK(gradeDesign(asWall).score < design.value().report.grade.score - 10);
}

// A straight cut is one stroke, however the plan draws it: split into collinear pieces that
// meet or overlap it counts once; a piece off its line, or a gap in it, is one more cut.
TEST_CASE("collinear cut pieces count as one straight cut", "[fidelity]") {
  const Card card;
  const PlacedMesh placed = placeAsIs(boxMesh(100, 160, 30, 20), card);
  const Plan whole = boxPlan(100, 160, 30, 20);
  REQUIRE(whole.cuts.size() == 2);
  const Cut side = whole.cuts.front();
  REQUIRE(side.points.size() == 2);
  const PlanPoint a = side.points[0], b = side.points[1];
  const PlanPoint third{a.x + (b.x - a.x) / 3, a.u + (b.u - a.u) / 3}, half{(a.x + b.x) / 2, (a.u + b.u) / 2};
  Plan split = whole;
  split.cuts.front() = {{a, third, half}};  // one polyline of two collinear pieces
  split.cuts.push_back({{b, half}});        // and one more, drawn the other way
  split.cuts.push_back({{third, b}});       // overlapping both
  CHECK(measureOk(split, placed).cutCount == 2);
  CHECK(measureOk(split, placed).totalCutLengthMm > measureOk(whole, placed).totalCutLengthMm);
  Plan gap = whole;
  gap.cuts.front() = {{a, third}};
  gap.cuts.push_back({{half, b}});
  CHECK(measureOk(gap, placed).cutCount == 3);
  Plan bent = whole;
  bent.cuts.front() = {{a, {half.x + 0.5, half.u}, b}};
  CHECK(measureOk(bent, placed).cutCount == 3);
}

TEST_CASE("a wrong plan shows large differences, growing with the error", "[fidelity]") {
  const Card card;
  const PlacedMesh placed = placeAsIs(boxMesh(100, 160, 30, 20), card);
  const FidelityReport close = measureOk(boxPlan(100, 160, 30, 19.5), placed);
  const FidelityReport wrong = measureOk(boxPlan(40, 90, 50, 8), placed);
  CHECK(wrong.volumeDifferencePercent > 100);
  CHECK(wrong.surfaceDifferencePercent > 90);
  CHECK(wrong.meanDepthErrorMm > 8);
  CHECK(wrong.contourDifferenceFrontPercent > 50);
  CHECK(wrong.contourDifference45Percent > 50);
  CHECK(close.volumeDifferencePercent > 1);
  CHECK(close.surfaceDifferencePercent < 5);  // only the rows where V and H moved
  CHECK(close.volumeDifferencePercent < wrong.volumeDifferencePercent);
  CHECK(close.surfaceDifferencePercent < wrong.surfaceDifferencePercent);
  CHECK(close.contourDifference45Percent < wrong.contourDifference45Percent);
  // The bare card (no structure) misses the whole box.
  const FidelityReport none = measureOk(boxPlan(0, 0, 0, 0), placed);
  CHECK(none.volumeDifferencePercent == Approx(100));
  CHECK(none.surfaceDifferencePercent == Approx(100));
}

TEST_CASE("the baseline is foldable and stable on every shared and assimp model", "[fidelity]") {
  const Card card;
  std::vector<std::string> paths;
  for (const auto& model : test::sharedModels()) paths.push_back(test::dataPath(std::string("models/") + model.file));
  for (const char* file : {"duck.glb", "spider.glb", "teapots.glb"}) paths.push_back(test::dataPath(std::string("models/assimp/") + file));
  for (const std::string& path : paths) {
    INFO(path);
    auto loaded = loadGltf(test::readBytes(path));
    REQUIRE(loaded.isOk());
    auto placed = placeOnCard(loaded.value().mesh, card);
    REQUIRE(placed.isOk());
    const Plan plan = baselineOf(placed.value());
    CHECK(plan.patches.size() > 2);
    requireFoldableAndStable(plan);
    // A box per column overshoots sparse models (the spider's legs) far beyond their volume.
    CHECK(measureOk(plan, placed.value()).visibleModelCells > 0);
  }
}

namespace {

struct Comparison {
  FidelityReport ours, naive;
  FidelityReport reported;  ///< what the design's own report says of it
  bool beatsBaseline = false;  ///< what the design's report says of the comparison
  bool sill = false;           ///< the design has a sill (DesignChange::Sill)
};

// Popcard's design (designFromMesh, default options) and the baseline of the placement it kept,
// both measured at the design pitch; computed once per model, as two cases use them.
Comparison compareOnSharedModel(const std::string& file) {
  static std::map<std::string, Comparison> done;
  if (const auto it = done.find(file); it != done.end()) return it->second;
  const Card card;
  const Mesh mesh = test::loadSharedModel(file);
  auto design = designFromMesh(mesh, card);
  REQUIRE(design.isOk());
  const DesignReport& report = design.value().report;
  // The placement the design kept: the auto-fit at 0.9 or at 0.95 of the bound (designFromMesh).
  PlacementOptions kept;
  kept.fitMargin = std::round(report.boundUsedPercent) / 100;
  auto placed = placeOnCard(mesh, card, kept);
  REQUIRE(placed.isOk());
  const bool sill = std::any_of(report.changes.begin(), report.changes.end(),
                                [](const DesignChange& change) { return change.kind == DesignChange::Kind::Sill; });
  return done[file] = {measureOk(design.value().plan, placed.value()), measureOk(baselineOf(placed.value()), placed.value()),
                       report.fidelity, report.beatsBaseline, sill};
}

}  // namespace

// Issue 4 asks Popcard to beat the baseline on the contour and surface metrics with fewer cuts
// on every shared and assimp model; it does, at the default pitch, and the report says so.
// Volume, which the issue does not ask for, is beaten everywhere. The design's report carries
// the same metrics as measureFidelity gives.
TEST_CASE("Popcard against the baseline on every shared and assimp model", "[fidelity]") {
  for (const char* file : {"bunny.glb", "house.glb", "stairs.glb", "assimp/teapots.glb", "assimp/duck.glb", "sphere.glb",
                           "torus.glb", "assimp/spider.glb"}) {
    INFO(file);
    const Comparison c = compareOnSharedModel(file);
    CHECK(c.reported.volumeDifferencePercent == c.ours.volumeDifferencePercent);
    CHECK(c.reported.surfaceDifferencePercent == c.ours.surfaceDifferencePercent);
    CHECK(c.reported.meanDepthErrorMm == c.ours.meanDepthErrorMm);
    CHECK(c.reported.contourDifferenceFrontPercent == c.ours.contourDifferenceFrontPercent);
    CHECK(c.reported.contourDifference45Percent == c.ours.contourDifference45Percent);
    CHECK(c.reported.cutCount == c.ours.cutCount);
    CHECK(c.ours.volumeDifferencePercent < c.naive.volumeDifferencePercent);
    CHECK(c.ours.cutCount < c.naive.cutCount);
    CHECK(c.ours.surfaceDifferencePercent < c.naive.surfaceDifferencePercent);
    CHECK(c.ours.contourDifferenceFrontPercent < c.naive.contourDifferenceFrontPercent);
    CHECK(c.ours.contourDifference45Percent < c.naive.contourDifference45Percent);
    CHECK(c.beatsBaseline);
  }
}

// The torus' hole is most of its card's cuts at fine pitches, where the outline's chords get
// short. Its edges straddle the curve (smooth_holes.cpp), and no default fit shows the ring's
// inner bottom through the hole (no card of per-column staircases can: next case), so Auto
// fits coarser strips with a sill. At every pitch the card cuts fewer lines than the
// baseline's 38-39, and its surface and contours beat the baseline's.
TEST_CASE("the torus beats the baseline at 1, 0.5 and 0.25 mm", "[fidelity]") {
  const Card card;
  const Mesh mesh = test::loadSharedModel("torus.glb");
  auto placed = placeOnCard(mesh, card);
  REQUIRE(placed.isOk());
  for (double pitch : {1.0, 0.5, 0.25}) {
    INFO("pitch " << pitch << " mm");
    MapOptions mapOptions;
    mapOptions.pitchMm = pitch;
    auto maps = render45(placed.value(), card, mapOptions);
    REQUIRE(maps.isOk());
    auto segments = segment(maps.value());
    REQUIRE(segments.isOk());
    auto design = designParallel(maps.value(), segments.value(), card);
    REQUIRE(design.isOk());
    REQUIRE(design.value().report.holeCount > 0);
    auto baseline = designBaseline(maps.value(), card);
    REQUIRE(baseline.isOk());
    FidelityOptions options;
    options.pitchMm = pitch;
    auto ours = measureFidelity(design.value().plan, maps.value(), card, options);
    auto naive = measureFidelity(baseline.value(), maps.value(), card, options);
    REQUIRE(ours.isOk());
    REQUIRE(naive.isOk());
    CHECK(ours.value().cutCount < naive.value().cutCount);
    CHECK(ours.value().surfaceDifferencePercent < naive.value().surfaceDifferencePercent);
    CHECK(ours.value().contourDifferenceFrontPercent < naive.value().contourDifferenceFrontPercent);
    CHECK(ours.value().contourDifference45Percent < naive.value().contourDifference45Percent);
    CHECK(design.value().report.beatsBaseline);
    CHECK(design.value().report.stripGapMm == DesignTuning{}.beatBaselineStripGapMm);
  }
}

// The best surface any card of per-column staircases can reach is a bound: Popcard's designs
// without a sill and the baseline, both such cards, never beat it, and a box model reaches 0.
// On the torus the baseline reaches it, so no card of this kind beats the baseline's surface
// there; Popcard's card does with a sill, which shows the ring's inner bottom through the hole
// from behind the front V.
TEST_CASE("no card of per-column staircases shows more surface than the bound", "[fidelity]") {
  const Card card;
  auto box = render45(placeAsIs(boxMesh(100, 160, 30, 20), card), card);
  REQUIRE(box.isOk());
  auto exact = bestStaircaseSurfacePercent(box.value(), card);
  REQUIRE(exact.isOk());
  CHECK(exact.value() == 0);
  for (const char* file : {"bunny.glb", "torus.glb", "sphere.glb", "assimp/spider.glb"}) {
    INFO(file);
    const Mesh mesh = test::loadSharedModel(file);
    auto placed = placeOnCard(mesh, card);
    REQUIRE(placed.isOk());
    auto maps = render45(placed.value(), card);
    REQUIRE(maps.isOk());
    auto bound = bestStaircaseSurfacePercent(maps.value(), card);
    REQUIRE(bound.isOk());
    const Comparison c = compareOnSharedModel(file);
    CHECK(bound.value() > 0);
    CHECK(c.sill == (std::string(file) == "torus.glb"));
    CHECK((c.sill ? c.ours.surfaceDifferencePercent < bound.value() : bound.value() <= c.ours.surfaceDifferencePercent));
    CHECK(bound.value() <= c.naive.surfaceDifferencePercent);
    if (std::string(file) == "torus.glb") CHECK(bound.value() == c.naive.surfaceDifferencePercent);
  }
  FidelityOptions finer;
  finer.pitchMm = 0.25;
  CHECK_THAT(bestStaircaseSurfacePercent(box.value(), card, finer).status().message(),
             Catch::Matchers::Contains("FidelityOptions.pitchMm"));
  Maps45 shortDepths = box.value();
  shortDepths.depthMm.pop_back();
  CHECK(bestStaircaseSurfacePercent(shortDepths, card).status().code() == ErrorCode::InvalidArgument);
  FidelityOptions offGrid;
  offGrid.pitchMm = 0.3;  // 95 mm is no whole number of 0.3 mm rows
  MapOptions mapsOffGrid;
  mapsOffGrid.pitchMm = 0.3;
  auto coarse = render45(placeAsIs(boxMesh(100, 160, 30, 20), card), card, mapsOffGrid);
  REQUIRE(coarse.isOk());
  CHECK_THAT(bestStaircaseSurfacePercent(coarse.value(), card, offGrid).status().message(),
             Catch::Matchers::Contains("backHeightMm"));
  Maps45 empty = box.value();
  std::fill(empty.triangle.begin(), empty.triangle.end(), Maps45::kBack);
  CHECK(bestStaircaseSurfacePercent(empty, card).status().code() == ErrorCode::NoTriangles);
}

// Each term of the staircase fit (slice.cpp) is there for a metric; switched off, the design
// gets worse on it: the bunny's front view without the front term, its 45-degree contours
// (folds off the model's contours) without the contour term, the duck's cut count without the
// cut term, and the sphere's surface (curved, so the orientation of each band matters) without
// the miss term. (Without the front term the 45-degree contour is better: the two views pull
// the roofs apart, and the default weighs them together.)
TEST_CASE("the fit's front, contour, cut and surface terms each pay off", "[fidelity]") {
  const Card card;
  const auto measured = [&](const char* file, const DesignOptions& design) {
    const Mesh mesh = test::loadSharedModel(file);
    auto placed = placeOnCard(mesh, card);
    REQUIRE(placed.isOk());
    DesignFromMeshOptions options;
    options.design = design;
    options.design.construction = Construction::Staircase;  // the fit's terms, not the choice
    auto d = designFromMesh(mesh, card, options);
    REQUIRE(d.isOk());
    return measureOk(d.value().plan, placed.value());
  };
  const FidelityReport bunny = measured("bunny.glb", {}), sphere = measured("sphere.glb", {});
  DesignOptions noFront, noContour, noCut, noSurface;
  noFront.tuning.frontWeight = 0;
  noContour.tuning.contourCostMm2 = 0;
  noCut.tuning.cutCostMm2 = 0;
  noSurface.tuning.surfaceMissCostMm = 0;
  CHECK(bunny.contourDifferenceFrontPercent + 5 < measured("bunny.glb", noFront).contourDifferenceFrontPercent);
  CHECK(bunny.contourDifference45Percent + 3 < measured("bunny.glb", noContour).contourDifference45Percent);
  CHECK(measured("assimp/duck.glb", {}).cutCount + 2 < measured("assimp/duck.glb", noCut).cutCount);
  CHECK(sphere.surfaceDifferencePercent + 2 < measured("sphere.glb", noSurface).surfaceDifferencePercent);
}

TEST_CASE("bad inputs to the metrics and the baseline are errors", "[fidelity]") {
  const Card card;
  const PlacedMesh placed = placeAsIs(boxMesh(100, 160, 30, 20), card);
  const Plan plan = boxPlan(100, 160, 30, 20);
  for (auto change : std::vector<void (*)(FidelityOptions&)>{
           [](FidelityOptions& o) { o.pitchMm = 0; }, [](FidelityOptions& o) { o.pitchMm = 6; },
           [](FidelityOptions& o) { o.surfaceToleranceMm = -1; }, [](FidelityOptions& o) { o.surfaceNormalDeg = 181; },
           [](FidelityOptions& o) { o.contourDepthJumpMm = 0; }, [](FidelityOptions& o) { o.contourCreaseDeg = -1; },
           [](FidelityOptions& o) { o.contourTolerancePixels = 21; }}) {
    FidelityOptions options;
    change(options);
    CHECK(measureFidelity(plan, placed, card, options).status().code() == ErrorCode::InvalidArgument);
  }
  Card other;
  other.widthMm = 200;
  CHECK(measureFidelity(plan, placed, other).status().code() == ErrorCode::InvalidArgument);
  Plan tilted = plan;
  tilted.patches[2].frame.uAxis = {0, 0.6, 0.8};
  // A patch off the V/H planes is ray cast (v-folds spec 8): measured, and not as the box is.
  const auto tiltedReport = measureFidelity(tilted, placed, card);
  REQUIRE(tiltedReport.isOk());
  CHECK(tiltedReport.value().volumeDifferencePercent != measureFidelity(plan, placed, card).value().volumeDifferencePercent);
  PlacedMesh broken = placed;
  broken.indices[0] = 1000;
  CHECK(measureFidelity(plan, broken, card).status().code() == ErrorCode::IndexOutOfRange);

  auto maps = render45(placed, card);
  REQUIRE(maps.isOk());
  // Against maps: the same numbers as against the mesh, and maps of another pitch or with
  // arrays cut short are refused, naming the pitch.
  CHECK(measureFidelity(plan, maps.value(), card).value().surfaceDifferencePercent ==
        measureOk(plan, placed).surfaceDifferencePercent);
  FidelityOptions finer;
  finer.pitchMm = 0.25;
  CHECK_THAT(measureFidelity(plan, maps.value(), card, finer).status().message(),
             Catch::Matchers::Contains("FidelityOptions.pitchMm"));
  Maps45 shortFront = maps.value();
  shortFront.frontNormals.pop_back();
  CHECK(measureFidelity(plan, shortFront, card).status().code() == ErrorCode::InvalidArgument);
  // With the model's contours given (the designer's path): the same numbers, and contours of
  // another grid refused.
  const FidelityOptions metrics;
  const detail::ModelContours contours =
      detail::modelContours(maps.value(), metrics.contourDepthJumpMm, metrics.contourCreaseDeg);
  auto given = detail::measureFidelity(plan, maps.value(), card, metrics, contours);
  REQUIRE(given.isOk());
  CHECK(given.value().contourDifference45Percent == measureOk(plan, placed).contourDifference45Percent);
  CHECK(given.value().contourDifferenceFrontPercent == measureOk(plan, placed).contourDifferenceFrontPercent);
  detail::ModelContours shortContours = contours;
  shortContours.front.pop_back();
  CHECK(detail::measureFidelity(plan, maps.value(), card, metrics, shortContours).status().code() ==
        ErrorCode::InvalidArgument);
  BaselineOptions narrow;
  narrow.columnWidthMm = 0;
  CHECK(designBaseline(maps.value(), card, narrow).status().code() == ErrorCode::InvalidArgument);
  CHECK(designBaseline(maps.value(), other).status().code() == ErrorCode::InvalidArgument);
  MapOptions offGrid;
  offGrid.pitchMm = 0.3;  // 95 mm is no whole number of 0.3 mm rows
  auto coarse = render45(placed, card, offGrid);
  REQUIRE(coarse.isOk());
  CHECK(designBaseline(coarse.value(), card).status().code() == ErrorCode::InvalidArgument);
}
