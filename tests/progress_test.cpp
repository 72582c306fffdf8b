// Stage progress of designFromMesh and designParallel: every stage arrives once, in pipeline
// order, with growing fractions in [0, 1]; a failing run stops at the failing stage.
#include <catch2/catch.hpp>

#include <string>
#include <utility>
#include <vector>

#include "popcard/design.h"
#include "support/card_models.h"
#include "support/files.h"

using namespace popcard;

namespace {

using Reports = std::vector<std::pair<std::string, double>>;

DesignProgress recordInto(Reports& reports) {
  return [&reports](std::string_view stage, double fraction) { reports.emplace_back(std::string(stage), fraction); };
}

std::vector<std::string> stagesOf(const Reports& reports) {
  std::vector<std::string> stages;
  for (const auto& [stage, fraction] : reports) stages.push_back(stage);
  return stages;
}

void requireGrowingFractions(const Reports& reports) {
  REQUIRE(!reports.empty());
  CHECK(reports.front().second >= 0);
  CHECK(reports.back().second == 1);
  for (size_t k = 1; k < reports.size(); ++k) {
    INFO(reports[k - 1].first << " at " << reports[k - 1].second << ", then " << reports[k].first << " at "
                              << reports[k].second);
    CHECK(reports[k].second > reports[k - 1].second);
  }
}

}  // namespace

TEST_CASE("designFromMesh reports every stage in order with growing fractions", "[progress]") {
  const std::vector<std::string> expected{"place",  "maps",     "segment", "slice", "stabilise",
                                          "checks", "strength", "refit",   "compare", "v-folds", "done"};
  for (const auto& model : test::sharedModels()) {
    INFO(model.file);
    Reports reports;
    DesignFromMeshOptions options;
    options.maps.pitchMm = 1;
    options.progress = recordInto(reports);
    auto design = designFromMesh(test::loadSharedModel(model.file), Card{}, options);
    REQUIRE(design.isOk());
    // Only on the torus does no card of the default fits beat the naive card.
    std::vector<std::string> stages = expected;
    if (std::string(model.file) == "torus.glb") stages.insert(stages.end() - 2, "rescue");
    CHECK(stagesOf(reports) == stages);
    requireGrowingFractions(reports);
  }
}

TEST_CASE("designParallel reports its own stages from 0 to 1", "[progress]") {
  MapOptions mapOptions;
  mapOptions.pitchMm = 1;
  auto maps = render45(test::placeSharedModel("bunny.glb"), Card{}, mapOptions);
  REQUIRE(maps.isOk());
  auto segments = segment(maps.value());
  REQUIRE(segments.isOk());
  Reports reports;
  DesignOptions options;
  options.progress = recordInto(reports);
  REQUIRE(designParallel(maps.value(), segments.value(), Card{}, options).isOk());
  // "v-folds": VFolds::Auto, the default, tries v-structures on the card kept.
  const std::vector<std::string> twoFits{"slice", "stabilise", "checks", "strength", "refit", "compare", "v-folds", "done"};
  CHECK(stagesOf(reports) == twoFits);
  CHECK(reports.front().second == 0);
  requireGrowingFractions(reports);
  // A second fit that differs in its front weight alone is still made.
  reports.clear();
  options.tuning.surfaceFirstMissCostMm = options.tuning.surfaceMissCostMm;
  REQUIRE(designParallel(maps.value(), segments.value(), Card{}, options).isOk());
  CHECK(stagesOf(reports) == twoFits);
  // With a second fit equal to the first, or none, there is nothing to refit.
  const std::vector<std::string> oneFit{"slice", "stabilise", "checks", "strength", "compare", "v-folds", "done"};
  reports.clear();
  options.tuning.surfaceFirstFrontWeight = options.tuning.frontWeight;
  REQUIRE(designParallel(maps.value(), segments.value(), Card{}, options).isOk());
  CHECK(stagesOf(reports) == oneFit);
  reports.clear();
  options.tuning.surfaceFirstMissCostMm = 0;
  options.tuning.surfaceFirstFrontWeight = DesignTuning{}.surfaceFirstFrontWeight;
  REQUIRE(designParallel(maps.value(), segments.value(), Card{}, options).isOk());
  CHECK(stagesOf(reports) == oneFit);
  requireGrowingFractions(reports);
  // One construction alone has nothing to compare.
  for (const Construction construction : {Construction::Staircase, Construction::Box}) {
    reports.clear();
    options.construction = construction;
    REQUIRE(designParallel(maps.value(), segments.value(), Card{}, options).isOk());
    CHECK(stagesOf(reports) == std::vector<std::string>{"slice", "stabilise", "checks", "strength", "v-folds", "done"});
    requireGrowingFractions(reports);
  }
}

TEST_CASE("a failing run reports no stage after the one that failed", "[progress]") {
  Reports reports;
  DesignFromMeshOptions options;
  options.progress = recordInto(reports);
  Card card;
  card.widthMm = -1;  // placeOnCard refuses the card
  auto design = designFromMesh(test::loadSharedModel("house.glb"), card, options);
  REQUIRE(design.status().code() == ErrorCode::InvalidArgument);
  CHECK(stagesOf(reports) == std::vector<std::string>{"place"});
}

TEST_CASE("without a progress callback the design is the same", "[progress]") {
  DesignFromMeshOptions quiet;
  quiet.maps.pitchMm = 1;
  DesignFromMeshOptions reported = quiet;
  Reports reports;
  reported.progress = recordInto(reports);
  const Mesh mesh = test::loadSharedModel("stairs.glb");
  auto a = designFromMesh(mesh, Card{}, quiet);
  auto b = designFromMesh(mesh, Card{}, reported);
  REQUIRE(a.isOk());
  REQUIRE(b.isOk());
  CHECK(a.value().report.patchCount == b.value().report.patchCount);
  CHECK(a.value().report.totalCutLengthMm == b.value().report.totalCutLengthMm);
  CHECK(a.value().plan.patches.size() == b.value().plan.patches.size());
}
