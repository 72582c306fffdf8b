#include <catch2/catch.hpp>

#include <algorithm>
#include <string>

#include "popcard/checks.h"
#include "popcard/exports.h"
#include "support/files.h"
#include "support/oa_plans.h"

using namespace popcard;
using namespace popcard::test;

namespace {

FoldabilityReport foldability(const Plan& plan) {
  auto report = checkFoldability(plan);
  REQUIRE(report.isOk());
  return report.value();
}

StabilityReport stability(const Plan& plan) {
  auto report = checkStability(plan);
  REQUIRE(report.isOk());
  return report.value();
}

std::string describe(const FoldabilityReport& report) {
  std::string text;
  for (const Violation& v : report.violations) text += std::string(violationKindName(v.kind)) + ": " + v.message + "\n";
  return text;
}

// The violations of one kind, each as its sorted patch ids.
std::vector<std::vector<int32_t>> patchesOf(const FoldabilityReport& report, ViolationKind kind) {
  std::vector<std::vector<int32_t>> out;
  for (const Violation& v : report.violations)
    if (v.kind == kind) {
      auto ids = v.patchIds;
      std::sort(ids.begin(), ids.end());
      out.push_back(ids);
    }
  std::sort(out.begin(), out.end());
  return out;
}

Plan built(const ArtPlan& art) {
  REQUIRE(art.plan.isOk());
  return art.plan.value();
}

Patch& patch(Plan& plan, int32_t id) {
  for (Patch& p : plan.patches)
    if (p.id == id) return p;
  FAIL("no patch " << id);
  return plan.patches[0];
}

}  // namespace

TEST_CASE("box touching back and floor: valley at h, mountain at h-D, valley at -D; 2-path stable", "[checks]") {
  const Plan plan = built(boxPlan());
  const auto report = foldability(plan);
  INFO(describe(report));
  CHECK(report.foldable());
  // Box folds: (row, patches, kind).
  struct Expected {
    double u;
    int32_t a, b;
    FoldKind kind;
  };
  const Expected expected[] = {{20, 0, 2, FoldKind::Valley}, {5, 2, 3, FoldKind::Mountain}, {-15, 3, 1, FoldKind::Valley}};
  for (const Expected& e : expected) {
    INFO("fold at u = " << e.u);
    const auto it = std::find_if(plan.folds.begin(), plan.folds.end(), [&](const Fold& f) {
      return f.a.u == e.u && f.patchA == e.a && f.patchB == e.b;
    });
    REQUIRE(it != plan.folds.end());
    CHECK(it->kind == e.kind);
    CHECK(it->a.x == 15);
    CHECK(it->b.x == 45);
  }
  const auto stable = stability(plan);
  CHECK(stable.stable);
  CHECK(stable.degreesOfFreedom == 0);
  CHECK(stable.movablePatches.empty());
  std::vector<int32_t> byPaths = stable.stableByPaths;
  std::sort(byPaths.begin(), byPaths.end());
  CHECK(byPaths == std::vector<int32_t>{2, 3});
}

TEST_CASE("two-step staircase is a 4-path with 2 DOF; a leg or a beam makes it stable", "[checks]") {
  const Plan bare = built(staircasePlan());
  const auto bareFold = foldability(bare);
  INFO(describe(bareFold));
  CHECK(bareFold.foldable());
  const auto loose = stability(bare);
  CHECK_FALSE(loose.stable);
  CHECK(loose.degreesOfFreedom == 2);
  CHECK(loose.movablePatches == std::vector<int32_t>{2, 3, 4, 5});
  CHECK(loose.stableByPaths.empty());

  for (int support : {1, 2}) {
    INFO("support " << support);
    const Plan supported = built(staircasePlan(support));
    const auto report = foldability(supported);
    INFO(describe(report));
    CHECK(report.foldable());
    const auto stable = stability(supported);
    CHECK(stable.stable);
    CHECK(stable.degreesOfFreedom == 0);
    CHECK(stable.stableByPaths.size() == 4);
  }
}

TEST_CASE("folds shorter than minHingeLengthMm are no hinges", "[checks]") {
  // Dropping the leg's 5 mm fold to the floor leaves the bare 4-path, which only the matrix test
  // can judge: 2 DOF.
  const Plan supported = built(staircasePlan(1));
  CheckOptions options;
  options.minHingeLengthMm = 6;
  const auto weak = checkStability(supported, options);
  REQUIRE(weak.isOk());
  CHECK_FALSE(weak.value().stable);
  CHECK(weak.value().degreesOfFreedom == 2);
  CHECK(weak.value().movablePatches == std::vector<int32_t>{2, 3, 4, 5});
}

TEST_CASE("floating balcony: roof and wall are on no B-F path and can move", "[checks]") {
  const Plan plan = built(balconyPlan());
  const auto report = foldability(plan);
  INFO(describe(report));
  CHECK(patchesOf(report, ViolationKind::NotOnBackFloorPath) == std::vector<std::vector<int32_t>>{{2}, {3}});
  CHECK(report.violations.size() == 2);
  const auto loose = stability(plan);
  CHECK_FALSE(loose.stable);
  CHECK(loose.movablePatches == std::vector<int32_t>{2, 3});
  CHECK(loose.degreesOfFreedom == 2);  // the roof swings about B, the wall about the roof
}

TEST_CASE("misplaced folds: fold row inconsistent with h - d", "[checks]") {
  Plan plan = built(boxPlan());
  patch(plan, 2).frame = parallelFrame({Orientation::H, 22});  // roof 2 mm higher, polygons unchanged
  const auto report = foldability(plan);
  INFO(describe(report));
  CHECK(report.count(ViolationKind::MisplacedFold) == 2);
  for (const Violation& v : report.violations)
    if (v.kind == ViolationKind::MisplacedFold) {
      CHECK(std::find(v.patchIds.begin(), v.patchIds.end(), 2) != v.patchIds.end());
      CHECK(v.foldIds.size() == 1);
      CHECK(v.message.find("h - d") != std::string::npos);
    }
  // Neither misplaced fold is a hinge: roof and wall come loose.
  CHECK_FALSE(stability(plan).stable);
}

TEST_CASE("same-orientation folds (odd cycles) are rejected", "[checks]") {
  Plan plan = built(boxPlan());
  patch(plan, 2).frame = parallelFrame({Orientation::V, 0});  // roof in the back's plane
  const auto report = foldability(plan);
  INFO(describe(report));
  // B/roof is V-V; roof/front is V-V.
  CHECK(patchesOf(report, ViolationKind::SameOrientationFold) == std::vector<std::vector<int32_t>>{{0, 2}, {2, 3}});
}

TEST_CASE("V2 and V5 violations name the patch", "[checks]") {
  SECTION("wall reaching behind the floor") {
    // Front wall V(15) continued down to u = -20, below u = -d.
    const Plan plan = built(artPlan({"BBBBBBBBBBBB", "BBBBBBBBBBBB", "BBBBBBBBBBBB", "BBBBBBBBBBBB",
                                     "BBBrrrrrrBBB", "BBBrrrrrrBBB", "BBBrrrrrrBBB", "BBBffffffBBB",
                                     "FFFffffffFFF", "FFFffffffFFF", "FFFffffffFFF", "FFFffffffFFF",
                                     "FFFFFFFFFFFF", "FFFFFFFFFFFF", "FFFFFFFFFFFF", "FFFFFFFFFFFF"},
                                    5, 40,
                                    {{'B', backPatch()}, {'F', floorPatch()}, {'r', hPatch(2, 20)}, {'f', vPatch(3, 15)}}));
    const auto report = foldability(plan);
    INFO(describe(report));
    CHECK(patchesOf(report, ViolationKind::OutsideQuadrant) == std::vector<std::vector<int32_t>>{{3}});
    CHECK(report.count(ViolationKind::OutsidePage) == 0);
  }
  SECTION("box too tall for the closed card") {
    // Roof H(35) in rows [20, 35], front V(15) in rows [-15, 20]: h + D = 50 > 40.
    const Plan plan = built(artPlan({"BBBBBBBBBBBB", "BBBrrrrrrBBB", "BBBrrrrrrBBB", "BBBrrrrrrBBB",
                                     "BBBffffffBBB", "BBBffffffBBB", "BBBffffffBBB", "BBBffffffBBB",
                                     "FFFffffffFFF", "FFFffffffFFF", "FFFffffffFFF", "FFFFFFFFFFFF",
                                     "FFFFFFFFFFFF", "FFFFFFFFFFFF", "FFFFFFFFFFFF", "FFFFFFFFFFFF"},
                                    5, 40,
                                    {{'B', backPatch()}, {'F', floorPatch()}, {'r', hPatch(2, 35)}, {'f', vPatch(3, 15)}}));
    const auto report = foldability(plan);
    INFO(describe(report));
    CHECK(patchesOf(report, ViolationKind::OutsidePage) == std::vector<std::vector<int32_t>>{{2}, {3}});
    CHECK(report.violations.size() == 2);
    CHECK(stability(plan).stable);  // page overflow does not loosen anything
  }
}

TEST_CASE("hand-edited plans: wrong assignment, missing cut, overlap, gaps, bad folds", "[checks]") {
  const Plan box = built(boxPlan());
  SECTION("flipped mountain/valley") {
    Plan plan = box;
    for (Fold& f : plan.folds)
      if (f.patchA == 2 && f.patchB == 3) f.kind = FoldKind::Valley;
    const auto report = foldability(plan);
    INFO(describe(report));
    CHECK(patchesOf(report, ViolationKind::WrongAssignment) == std::vector<std::vector<int32_t>>{{2, 3}});
    CHECK(report.violations.size() == 1);
  }
  SECTION("a cut left out") {
    Plan plan = box;
    REQUIRE(plan.cuts.size() == 2);
    plan.cuts.pop_back();
    const auto report = foldability(plan);
    INFO(describe(report));
    // The missing cut x = 45 bounds B, roof, front and F.
    CHECK(patchesOf(report, ViolationKind::MissingCut) ==
          std::vector<std::vector<int32_t>>{{0}, {1}, {2}, {3}});
  }
  SECTION("overlapping patches and an uncovered sheet") {
    Plan plan = box;
    for (PlanPoint& p : patch(plan, 2).polygon.outer) p.u -= 2;  // roof slides 2 mm into the wall
    const auto report = foldability(plan);
    INFO(describe(report));
    CHECK(patchesOf(report, ViolationKind::Overlap) == std::vector<std::vector<int32_t>>{{2, 3}});
    Plan gap = box;
    gap.patches.erase(std::find_if(gap.patches.begin(), gap.patches.end(),
                                   [](const Patch& p) { return p.id == 3; }));  // the wall's paper is gone
    const auto gapReport = foldability(gap);
    INFO(describe(gapReport));
    CHECK(gapReport.count(ViolationKind::Uncovered) == 1);
    CHECK(gapReport.count(ViolationKind::BadReference) == 2);  // its two folds
  }
  SECTION("folds off the boundary, slanted, unknown") {
    Plan plan = box;
    plan.folds.push_back({100, {20, 30}, {40, 30}, 0, 2, FoldKind::Valley});  // inside B
    plan.folds.push_back({101, {15, 20}, {45, 21}, 0, 2, FoldKind::Valley});  // slanted
    plan.folds.push_back({102, {15, 20}, {45, 20}, 0, 77, FoldKind::Valley});
    const auto report = foldability(plan);
    INFO(describe(report));
    CHECK(report.count(ViolationKind::FoldNotOnBoundary) == 2);
    CHECK(report.count(ViolationKind::NonParallelFold) == 1);
    CHECK(report.count(ViolationKind::BadReference) == 1);
    for (const Violation& v : report.violations)
      if (v.kind == ViolationKind::NonParallelFold) CHECK(v.foldIds == std::vector<int32_t>{101});
  }
  SECTION("a tilted patch is not parallel") {
    Plan plan = box;
    Patch& roof = patch(plan, 2);
    roof.frame.uAxis = {0, 0.6, -0.8};
    const auto report = foldability(plan);
    INFO(describe(report));
    CHECK(patchesOf(report, ViolationKind::NotParallel) == std::vector<std::vector<int32_t>>{{2}});
    CHECK(checkStability(plan).status().code() == ErrorCode::UnsupportedFeature);
  }
  SECTION("a patch with no fold is on no B-F path and has 3 DOF") {
    // An island cut out of the back and left standing in its own plane.
    Plan plan = built(artPlan({"BBBBBBBBBBBB", "BBBiiBBBBBBB", "BBBiiBBBBBBB", "BBBBBBBBBBBB",
                               "FFFFFFFFFFFF", "FFFFFFFFFFFF", "FFFFFFFFFFFF", "FFFFFFFFFFFF"},
                              5, 20, {{'B', backPatch()}, {'F', floorPatch()}, {'i', vPatch(2, 0)}}));
    const auto report = foldability(plan);
    INFO(describe(report));
    CHECK(patchesOf(report, ViolationKind::NotOnBackFloorPath) == std::vector<std::vector<int32_t>>{{2}});
    const auto loose = stability(plan);
    CHECK(loose.movablePatches == std::vector<int32_t>{2});
    CHECK(loose.degreesOfFreedom == 3);
  }
}

TEST_CASE("checks are deterministic and stability is scale invariant", "[checks]") {
  const Plan plan = built(staircasePlan());
  Plan broken = plan;
  broken.folds.front().kind = FoldKind::Mountain;
  broken.cuts.pop_back();
  const auto first = foldability(broken), second = foldability(broken);
  REQUIRE(first.violations.size() == second.violations.size());
  CHECK(!first.violations.empty());
  for (size_t i = 0; i < first.violations.size(); ++i) CHECK(first.violations[i].message == second.violations[i].message);

  for (double scale : {0.1, 10.0}) {
    INFO("scale " << scale);
    for (int support : {0, 1, 2}) {
      const auto reference = stability(built(staircasePlan(support)));
      const Plan scaled = built(staircasePlan(support, scale));
      CHECK(foldability(scaled).foldable());
      const auto s = stability(scaled);
      CHECK(s.stable == reference.stable);
      CHECK(s.degreesOfFreedom == reference.degreesOfFreedom);
      CHECK(s.movablePatches == reference.movablePatches);
      CHECK(s.stableByPaths == reference.stableByPaths);
    }
  }
}

TEST_CASE("bad options and plans without B and F", "[checks]") {
  const Plan plan = built(boxPlan());
  CheckOptions bad;
  bad.toleranceMm = 0;
  CHECK(checkFoldability(plan, bad).status().code() == ErrorCode::InvalidArgument);
  CHECK(checkStability(plan, bad).status().code() == ErrorCode::InvalidArgument);
  Plan noBack = plan;
  patch(noBack, 0).role = PatchRole::Structure;
  CHECK(checkStability(noBack).status().code() == ErrorCode::InvalidArgument);
  const auto report = foldability(noBack);
  CHECK(report.count(ViolationKind::BadReference) == 1);
  const auto empty = foldability(Plan{});
  CHECK(!empty.foldable());
}

TEST_CASE("checkPlan picks the parallel rules or the general ones as popcard check does", "[checks]") {
  const auto read = [](const std::string& name) {
    const auto bytes = readBytes(dataPath("fold/" + name));
    REQUIRE(!bytes.empty());
    auto plan = planFromFold(std::string(bytes.begin(), bytes.end()));
    REQUIRE(plan.isOk());
    return plan.value();
  };
  const Plan box = built(boxPlan());
  CHECK(isParallelPlan(box));
  const auto parallel = checkPlan(box);
  REQUIRE(parallel.isOk());
  CHECK(parallel.value().parallel);
  CHECK(parallel.value().ok());

  const auto vFold = checkPlan(read("v-fold-crease.fold"));
  REQUIRE(vFold.isOk());
  CHECK(!vFold.value().parallel);
  CHECK(vFold.value().ok());
  // The parallel rules alone would refuse it: its folds are not along x.
  CHECK(!checkFoldability(read("v-fold-crease.fold")).value().foldable());

  const Plan swappedPlan = read("v-fold-swapped-crease.fold");
  const auto swapped = checkPlan(swappedPlan);
  REQUIRE(swapped.isOk());
  CHECK(!swapped.value().ok());
  CHECK(swapped.value().foldability.count(ViolationKind::WrongAssignment) == 3);
  for (const Violation& v : swapped.value().foldability.violations) CHECK(v.foldIds.size() == 1);

  CheckOptions bad;
  bad.toleranceMm = 0;
  CHECK(checkPlan(box, bad).status().code() == ErrorCode::InvalidArgument);
}
