// The v-stage (engine/src/design/vfold/vstage.h): the averaging and nested reading of v-folds spec 5.3 and
// 3.4 with the spec's numbers, the 90-degree frames of Theorem V1 against spec 2.2's table, the
// ray-cast depth of spec 9.3, plan construction, and candidate detection on procedural slanted
// models (tests/support/slanted_models.h).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <regex>
#include <sstream>

#include "popcard/checks.h"
#include "popcard/exports.h"
#include "popcard/maps.h"
#include "popcard/motion.h"
#include "popcard/placement.h"
#include "popcard/plan_from_grid.h"
#include "popcard/segment.h"
#include "popcard/strength.h"
#include "support/slanted_models.h"
#include "popcard/design.h"
#include "design/vfold/vstage.h"

using namespace popcard;
using detail::VPathAngles;
using detail::VStructure;

namespace {

constexpr double kPi = 3.14159265358979323846;

double sum(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }

Point3 minus(Point3 a, Point3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double norm(Point3 a) { return std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z); }
double dot(Point3 a, Point3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

void requireNear(Point3 a, Point3 b, double tol) {
  INFO("(" << a.x << ", " << a.y << ", " << a.z << ") vs (" << b.x << ", " << b.y << ", " << b.z << ")");
  REQUIRE(norm(minus(a, b)) < tol);
}

VStructure structure(double xO, double omegaAlpha, double omegaBeta, double length, int heading = 1) {
  VStructure v;
  v.xOMm = xO;
  v.heading = heading;
  v.omegaAlphaDeg = omegaAlpha;
  v.omegaBetaDeg = omegaBeta;
  v.sideALengthMm = v.sideBLengthMm = v.ridgeLengthMm = length;
  return v;
}

Point3 onBack(PlanPoint p) { return {p.x, p.u, 0}; }
Point3 onFloor(PlanPoint p) { return {p.x, 0, -p.u}; }

// The bare default card at 0.5 mm: back and floor only.
Plan bareCard() {
  const Card card;
  LabelGrid grid;
  grid.pitchMm = 0.5;
  grid.columns = int(card.widthMm / grid.pitchMm);
  grid.rows = int((card.backHeightMm + card.floorDepthMm) / grid.pitchMm);
  grid.uTopMm = card.backHeightMm;
  for (int j = 0; j < grid.rows; ++j)
    for (int i = 0; i < grid.columns; ++i) grid.labels.push_back(grid.uTopMm - (j + 0.5) * grid.pitchMm > 0 ? 0 : 1);
  auto plan = planFromGrid(grid, {{0, PatchRole::Back, {Orientation::V, 0}}, {1, PatchRole::Floor, {Orientation::H, 0}}});
  REQUIRE(plan.isOk());
  return std::move(plan).value();
}

struct Segmented {
  Maps45 maps;
  Segmentation segmentation;
};
Segmented segmentedModel(const Mesh& mesh, const PlacementOptions& placement) {
  const Card card;
  auto placed = placeOnCard(mesh, card, placement);
  REQUIRE(placed.isOk());
  auto maps = render45(placed.value(), card);
  REQUIRE(maps.isOk());
  auto seg = segment(maps.value());
  REQUIRE(seg.isOk());
  return {std::move(maps).value(), std::move(seg).value()};
}

detail::VStage stageOf(const Mesh& mesh, const PlacementOptions& placement = test::asIs()) {
  const Segmented s = segmentedModel(mesh, placement);
  return detail::findVStructures(s.maps, s.segmentation, Card{}, detail::VStageSettings{});
}

// The procedural slanted model of that name (tests/support/slanted_models.h).
const test::SlantedModel* slantedModelNamed(const std::string& name) {
  static const std::vector<test::SlantedModel> models = test::slantedModels();
  const auto model = std::find_if(models.begin(), models.end(), [&](const test::SlantedModel& m) { return m.name == name; });
  REQUIRE(model != models.end());
  return &*model;
}

// The v-stage's answer on a slanted model, its rejections logged.
detail::VStage stageOfSlanted(const test::SlantedModel* model) {
  detail::VStage stage = stageOf(model->mesh, model->placement);
  for (const detail::VRejection& r : stage.rejected) UNSCOPED_INFO("segment " << r.segmentId << ": " << r.reason);
  return stage;
}

// The general checks on a plan the v-stage built: foldable along the whole motion with no
// violation, and rigid (0 DOF) with back and floor held.
void checkFoldsRigidly(const Plan& plan, const CheckOptions& general) {
  auto fold = checkFoldability(plan, general);
  REQUIRE(fold.isOk());
  for (const Violation& violation : fold.value().violations)
    FAIL_CHECK(violationKindName(violation.kind) << ": " << violation.message);
  auto rigid = checkStability(plan, general);
  REQUIRE(rigid.isOk());
  CHECK(rigid.value().stable);
  CHECK(rigid.value().degreesOfFreedom == 0);
}

}  // namespace

TEST_CASE("v-stage: the corrected averaging meets Prop. 4.1 with the spec's numbers", "[vstage]") {
  SECTION("a single structure (spec 5.3)") {
    const VPathAngles out = detail::averageVPath({62, 27, {31}, {58}});
    CHECK(out.omegaAlphaDeg == Approx(60));
    CHECK(out.betaDeg[0] == Approx(60));
    CHECK(out.omegaBetaDeg == Approx(29));
    CHECK(out.alphaDeg[0] == Approx(29));
    // The ridge runs at omega_alpha - omega_beta from the base fold.
    CHECK(out.omegaAlphaDeg - out.omegaBetaDeg == Approx(31));
  }
  SECTION("a path of two (spec 5.3), and the printed pairing fails it") {
    const VPathAngles in{50, 28, {15, 15}, {20, 25}};
    const VPathAngles out = detail::averageVPath(in);
    CHECK(out.omegaAlphaDeg == Approx(48.3333).epsilon(1e-5));
    CHECK(out.betaDeg[0] == Approx(21.6667).epsilon(1e-5));
    CHECK(out.betaDeg[1] == Approx(26.6667).epsilon(1e-5));
    CHECK(out.omegaBetaDeg == Approx(28.6667).epsilon(1e-5));
    CHECK(out.alphaDeg[0] == Approx(14.3333).epsilon(1e-5));
    CHECK(out.alphaDeg[1] == Approx(14.3333).epsilon(1e-5));
    CHECK(out.omegaAlphaDeg == Approx(sum(out.betaDeg)));
    CHECK(out.omegaBetaDeg == Approx(sum(out.alphaDeg)));
    CHECK(sum(out.alphaDeg) + sum(out.betaDeg) == Approx(out.omegaAlphaDeg + out.omegaBetaDeg));
    // The thesis' pairing: omega_alpha - Delta_beta, alpha_i + Delta_alpha, ...
    const double dAlpha = (in.omegaAlphaDeg - sum(in.betaDeg)) / 3, dBeta = (in.omegaBetaDeg - sum(in.alphaDeg)) / 3;
    const double printedOmegaAlpha = in.omegaAlphaDeg - dBeta, printedSumBeta = sum(in.betaDeg) + 2 * dBeta;
    const double printedOmegaBeta = in.omegaBetaDeg - dAlpha, printedSumAlpha = sum(in.alphaDeg) + 2 * dAlpha;
    CHECK(printedOmegaAlpha == Approx(50.6667).epsilon(1e-5));
    CHECK(printedSumBeta == Approx(43.6667).epsilon(1e-5));
    CHECK(printedOmegaBeta == Approx(26.3333).epsilon(1e-5));
    CHECK(printedSumAlpha == Approx(33.3333).epsilon(1e-5));
    CHECK(std::fabs(printedOmegaAlpha - printedSumBeta) > 5);
  }
}

TEST_CASE("v-stage: the nested reading of a path (spec 3.4, 9.3)", "[vstage]") {
  SECTION("alpha (15, 15), beta (20, 25): Kawasaki holds") {
    const VPathAngles path{45, 30, {15, 15}, {20, 25}};
    const std::vector<double> rays = detail::vPathRaysDeg(path);
    REQUIRE(rays.size() == 5);
    CHECK(rays[0] == Approx(45));
    CHECK(rays[1] == Approx(30));
    CHECK(rays[2] == Approx(10));
    CHECK(rays[3] == Approx(-5));
    CHECK(rays[4] == Approx(-30));
    const std::vector<double> psi = detail::nestedRidgesDeg(path);
    REQUIRE(psi.size() == 2);
    CHECK(psi[0] == Approx(15));
    CHECK(psi[1] == Approx(10));
    CHECK(psi[1] == Approx(rays[2]));
  }
  SECTION("after the n = 2 averaging example") {
    const VPathAngles path = detail::averageVPath({50, 28, {15, 15}, {20, 25}});
    const std::vector<double> rays = detail::vPathRaysDeg(path);
    CHECK(rays[0] == Approx(48.333).margin(1e-3));
    CHECK(rays[1] == Approx(34.0).margin(1e-3));
    CHECK(rays[2] == Approx(12.333).margin(1e-3));
    CHECK(rays[3] == Approx(-2.0).margin(1e-3));
    CHECK(rays[4] == Approx(-28.667).margin(1e-3));
    const std::vector<double> psi = detail::nestedRidgesDeg(path);
    CHECK(psi[0] == Approx(19.667).margin(1e-3));
    CHECK(psi[0] > rays[3]);
    CHECK(psi[0] < rays[1]);
    CHECK(psi[1] == Approx(rays[2]));  // the averaged path meets Kawasaki
  }
}

TEST_CASE("v-stage: a path's levels adjusted one by one, lowest first (spec 5.4)", "[vstage]") {
  SECTION("n = 1 is the corrected averaging") {
    const VPathAngles out = detail::splitVPathLevels({62, 27, {31}, {58}});
    CHECK(out.omegaAlphaDeg == Approx(60));
    CHECK(out.omegaBetaDeg == Approx(29));
    CHECK(out.alphaDeg[0] == Approx(29));
    CHECK(out.betaDeg[0] == Approx(60));
  }
  SECTION("n = 2: level 1 as measured, level 2 by the n = 1 formulas on psi_1") {
    // By hand: q_1..q_4 = 15, 20, 15, 25. Level 1 (q_1, q_4) from the bases: rho_0 = 50,
    // rho_1 = 35, rho_4 = -28, rho_3 = -3, psi_1 = rho_0 + rho_4 = 22. Level 2 (q_2, q_3) on
    // psi_1: base angles 35 - 22 = 13 and 22 + 3 = 25, patch angles 20 and 15; the n = 1
    // formulas give Delta_alpha = (13 - 15) / 2 = -1, Delta_beta = (25 - 20) / 2 = 2.5: base
    // angles 14 / 22.5, patches 22.5 / 14. So rho_1 = 36, rho_2 = 13.5, rho_3 = -0.5.
    const VPathAngles out = detail::splitVPathLevels({50, 28, {15, 15}, {20, 25}});
    CHECK(out.omegaAlphaDeg == Approx(50));
    CHECK(out.omegaBetaDeg == Approx(28));
    CHECK(out.alphaDeg[0] == Approx(14));
    CHECK(out.betaDeg[0] == Approx(22.5));
    CHECK(out.alphaDeg[1] == Approx(14));
    CHECK(out.betaDeg[1] == Approx(27.5));
    CHECK(out.omegaAlphaDeg == Approx(sum(out.betaDeg)));
    CHECK(out.omegaBetaDeg == Approx(sum(out.alphaDeg)));
    const std::vector<double> rays = detail::vPathRaysDeg(out), psi = detail::nestedRidgesDeg(out);
    CHECK(rays[1] == Approx(36));
    CHECK(rays[2] == Approx(13.5));
    CHECK(rays[3] == Approx(-0.5));
    CHECK(psi[0] == Approx(22));  // level 1's ridge, unchanged
    CHECK(psi[1] == Approx(rays[2]));  // Kawasaki
  }
  SECTION("n = 3: levels 1 and 2 keep their ridges, Prop. 4.1 holds") {
    const VPathAngles in{60, 40, {10, 12, 9}, {14, 11, 20}};
    const VPathAngles out = detail::splitVPathLevels(in);
    CHECK(out.omegaAlphaDeg == Approx(sum(out.betaDeg)));
    CHECK(out.omegaBetaDeg == Approx(sum(out.alphaDeg)));
    // q_1 and q_6 (level 1) and the outer rays of level 2 stay as measured.
    CHECK(out.alphaDeg[0] == Approx(10));
    CHECK(out.betaDeg[2] == Approx(20));
    CHECK(out.omegaAlphaDeg == Approx(60));
    CHECK(out.omegaBetaDeg == Approx(40));
    const std::vector<double> rays = detail::vPathRaysDeg(out), psi = detail::nestedRidgesDeg(out);
    CHECK(psi[0] == Approx(20));             // 60 - 40
    CHECK(psi[1] == Approx(50 + -20 - 20));  // rho_1 + rho_5 - psi_1, rho_5 = -40 + 20
    CHECK(psi[2] == Approx(rays[3]));
  }
}

TEST_CASE("v-stage: 90-degree frames of Theorem V1 (spec 2.2's table)", "[vstage]") {
  struct Row {
    double omegaAlpha, omegaBeta;
    Point3 tip;  // O + 40 r at 90 degrees, from O
  };
  const Row rows[] = {{45, 45, {13.333, 26.667, 26.667}},
                      {60, 30, {12.087, 33.022, 19.065}},
                      {20, 50, {22.449, 13.497, 30.230}},
                      {80, 10, {5.841, 38.970, 6.871}}};
  for (const Row& row : rows)
    for (const int heading : {1, -1}) {
      INFO(row.omegaAlpha << "/" << row.omegaBeta << " heading " << heading);
      const VStructure v = structure(100, row.omegaAlpha, row.omegaBeta, 40, heading);
      const detail::VFrames f = detail::vFrames(v);
      const detail::VCorners k = detail::vCorners(v);
      for (const PlaneFrame* frame : {&f.a, &f.b}) {
        CHECK(std::fabs(norm(frame->xAxis) - 1) < 1e-12);
        CHECK(std::fabs(norm(frame->uAxis) - 1) < 1e-12);
        CHECK(std::fabs(dot(frame->xAxis, frame->uAxis)) < 1e-12);
        // The printed side faces the 45-degree viewer, and no v patch is a V or an H (2.2).
        const Point3 n = frame->printedNormal();
        CHECK(n.y + n.z > 0);
        CHECK(std::fabs(n.y) < 0.999);
        CHECK(std::fabs(n.z) < 0.999);
      }
      // Every hinge's two patches put its ends at the same place.
      requireNear(f.a.map(k.o), {100, 0, 0}, 1e-9);
      requireNear(f.b.map(k.o), {100, 0, 0}, 1e-9);
      requireNear(f.a.map(k.aEnd), onBack(k.aEnd), 1e-9);
      requireNear(f.b.map(k.bEnd), onFloor(k.bEnd), 1e-9);
      requireNear(f.a.map(k.cEnd), f.b.map(k.cEnd), 1e-9);
      const Point3 tip = minus(f.a.map(k.cEnd), {100, 0, 0});
      requireNear({heading * tip.x, tip.y, tip.z}, row.tip, 2e-3);
    }
  // The printed normals of the spec: classic A (-2/3, 2/3, -1/3), B (-2/3, -1/3, 2/3).
  const detail::VFrames classic = detail::vFrames(structure(40, 45, 45, 40));
  requireNear(classic.a.printedNormal(), {-2.0 / 3, 2.0 / 3, -1.0 / 3}, 1e-12);
  requireNear(classic.b.printedNormal(), {-2.0 / 3, -1.0 / 3, 2.0 / 3}, 1e-12);
  const detail::VFrames block = detail::vFrames(structure(40, 60, 30, 40));
  requireNear(block.a.printedNormal(), {-0.8255, 0.4766, -0.3022}, 2e-4);
  requireNear(block.b.printedNormal(), {-0.4766, -0.3022, 0.8255}, 2e-4);
}

TEST_CASE("v-stage: the 45-degree ray cast of a slanted patch (spec 9.3) and the exposed hole", "[vstage]") {
  // A grid with a row centre on the central fold, so plan pixel (x_O + 10, 0) is a cell centre.
  Maps45 maps;
  maps.pitchMm = 0.5;
  maps.columns = 554;
  maps.rows = 381;
  maps.uTopMm = 95.25;
  const VStructure v = structure(40.25, 45, 45, 40);
  const detail::VView view = detail::viewVStructure(v, maps);
  const size_t cell = size_t(190) * size_t(maps.columns) + size_t(100);
  REQUIRE(maps.cellX(100) == Approx(50.25));
  REQUIRE(maps.cellU(190) == Approx(0).margin(1e-12));
  // The ridge point (x_O + 10, 20, 20): s = 20, not the plan shortcut's 6.667.
  CHECK(view.shownDepthMm[cell] == Approx(20).margin(1e-4));
  // The image covers about a third of the classic v's plan area (spec 5.6).
  const double area = 2 * 0.5 * 40 * 40 * std::sin(45 * kPi / 180);
  CHECK(view.exposedHoleAreaMm2 / area == Approx(2.0 / 3).margin(0.03));
}

TEST_CASE("v-stage: a structure inserted into the bare card", "[vstage]") {
  const Plan bare = bareCard();
  for (const int heading : {1, -1})
    for (const auto& [omegaAlpha, omegaBeta] : {std::pair{45.0, 45.0}, {60.0, 30.0}, {20.0, 50.0}}) {
      INFO(omegaAlpha << "/" << omegaBeta << " heading " << heading);
      VStructure v = structure(138, omegaAlpha, omegaBeta, 40, heading);
      const auto [lo, hi] = detail::sweptXRange(v);
      v.reservedMinMm = lo - 2, v.reservedMaxMm = hi + 2;
      // Nothing leaves the ball about O, and the paper itself lies inside the swept range.
      CHECK(lo >= 138 - 40 - 1e-9);
      CHECK(hi <= 138 + 40 + 1e-9);
      const detail::VCorners k = detail::vCorners(v);
      for (const PlanPoint& q : {k.aEnd, k.bEnd, k.cEnd}) CHECK((q.x >= lo - 1e-9 && q.x <= hi + 1e-9));
      auto plan = detail::insertVStructure(bare, v);
      INFO(plan.status().message());
      REQUIRE(plan.isOk());
      const Plan& p = plan.value();
      REQUIRE(p.patches.size() == 4);
      double total = 0;
      for (const Patch& patch : p.patches) {
        CHECK(polygonAreaMm2(patch.polygon) > 0);
        total += polygonAreaMm2(patch.polygon);
      }
      CHECK(total == Approx(polygonAreaMm2({bare.sheet, {}})).epsilon(1e-9));
      // Folds: the two pieces of the central fold, then a, b (valley) and the ridge (mountain).
      REQUIRE(p.folds.size() == 5);
      double central = 0;
      for (size_t f = 0; f < 2; ++f) central += std::fabs(p.folds[f].b.x - p.folds[f].a.x);
      CHECK(central < 277 - 1);
      CHECK(p.folds[2].kind == FoldKind::Valley);
      CHECK(p.folds[3].kind == FoldKind::Valley);
      CHECK(p.folds[4].kind == FoldKind::Mountain);
      REQUIRE(p.cuts.size() == 1);
      CHECK(p.cuts[0].points.size() == 3);
      // The plan geometry is sound: the parallel checks object only to what is not parallel.
      auto verdict = checkFoldability(p);
      REQUIRE(verdict.isOk());
      for (const Violation& violation : verdict.value().violations) {
        INFO(violationKindName(violation.kind) << ": " << violation.message);
        CHECK((violation.kind == ViolationKind::NotParallel || violation.kind == ViolationKind::NonParallelFold));
      }
      CHECK(verdict.value().count(ViolationKind::NotParallel) == 2);
      // The general checks (any fold direction): foldable along the whole motion, and rigid.
      CheckOptions general;
      general.allowNonParallel = true;
      checkFoldsRigidly(p, general);
    }
  VStructure inTheWay = structure(10, 60, 30, 40);
  inTheWay.reservedMinMm = 0, inTheWay.reservedMaxMm = 60;
  Plan busy = bare;
  busy.patches.push_back({7, PatchRole::Structure, {}, {{{30, 10}, {40, 10}, {40, 20}, {30, 20}}, {}}});
  const auto refused = detail::insertVStructure(busy, inTheWay);
  REQUIRE(!refused.isOk());
  CHECK(refused.status().message().find("patch 7") != std::string::npos);
}

TEST_CASE("v-stage: triangular blocks become v-structures with their own angles", "[vstage]") {
  SECTION("exact blocks, either heading") {
    for (const int heading : {1, -1}) {
      INFO("heading " << heading);
      test::TriangularBlock block{138, heading, 40, 30, 45, 45, 45, {0, 0, 0}};
      const detail::VStage stage = stageOf(test::triangularBlocksMesh({block}));
      REQUIRE(stage.structures.size() == 1);
      const VStructure& v = stage.structures[0];
      CHECK(v.heading == heading);
      CHECK(v.xOMm == Approx(138).margin(0.5));
      CHECK(v.omegaAlphaDeg == Approx(40).margin(1));
      CHECK(v.omegaBetaDeg == Approx(30).margin(1));
      CHECK(v.largestChangeDeg < 1);
      CHECK(v.sideALengthMm == Approx(45).margin(1.5));
      CHECK(v.sideBLengthMm == Approx(45).margin(1.5));
      CHECK(v.ridgeLengthMm == Approx(45).margin(1.5));
      CHECK(v.reservedMinMm < 138);
      CHECK(v.reservedMaxMm > 138);
    }
  }
  SECTION("a block whose tip is off its v: the averaging moves its angles") {
    test::TriangularBlock block{138, 1, 35, 35, 40, 40, 40, {0, 3, -3}};
    const detail::VStage stage = stageOf(test::triangularBlocksMesh({block}));
    for (const detail::VRejection& r : stage.rejected) UNSCOPED_INFO("segment " << r.segmentId << ": " << r.reason);
    REQUIRE(stage.structures.size() == 1);
    CHECK(stage.structures[0].largestChangeDeg > 1);
    CHECK(stage.structures[0].largestChangeDeg <= 10);
  }
  SECTION("the series of blocks and the tree") {
    for (const test::SlantedModel& model : test::slantedModels()) {
      if (model.name != "blocks" && model.name != "tree") continue;
      INFO(model.name);
      const detail::VStage stage = stageOf(model.mesh, model.placement);
      for (const detail::VRejection& r : stage.rejected) UNSCOPED_INFO("segment " << r.segmentId << ": " << r.reason);
      CHECK(stage.structures.size() >= 2);
      for (size_t k = 1; k < stage.structures.size(); ++k)
        CHECK(stage.structures[k - 1].reservedMaxMm <= stage.structures[k].reservedMinMm);
    }
  }
}

TEST_CASE("v-stage: houses give no v-structure, and the report says why (spec 9.3)", "[vstage]") {
  for (const test::SlantedModel& model : test::slantedModels()) {
    if (model.name != "gable-house" && model.name != "house-turned-30") continue;
    INFO(model.name);
    const detail::VStage stage = stageOf(model.mesh, model.placement);
    CHECK(stage.structures.empty());
    REQUIRE(!stage.rejected.empty());
    for (const detail::VRejection& r : stage.rejected) {
      INFO("segment " << r.segmentId << ": " << r.reason);
      CHECK(!r.reason.empty());
      CHECK(r.xMaxMm > r.xMinMm);
    }
  }
}

namespace {

bool samePlan(const Plan& a, const Plan& b) {
  if (a.patches.size() != b.patches.size() || a.folds.size() != b.folds.size() || a.cuts.size() != b.cuts.size())
    return false;
  for (size_t k = 0; k < a.folds.size(); ++k)
    if (a.folds[k].a.x != b.folds[k].a.x || a.folds[k].a.u != b.folds[k].a.u || a.folds[k].b.x != b.folds[k].b.x ||
        a.folds[k].b.u != b.folds[k].b.u || a.folds[k].kind != b.folds[k].kind)
      return false;
  return true;
}

}  // namespace

TEST_CASE("v-stage: vFolds Auto returns only checked cards, never worse than Off", "[vstage]") {
  const Card card;
  for (const test::SlantedModel& model : test::slantedModels()) {
    INFO(model.name);
    DesignFromMeshOptions options;
    options.placement = model.placement;
    CHECK(options.design.vFolds == VFolds::Auto);  // the default
    options.design.vFolds = VFolds::Off;
    auto off = designFromMesh(model.mesh, card, options);
    REQUIRE(off.isOk());
    options.design.vFolds = VFolds::Auto;
    auto on = designFromMesh(model.mesh, card, options);
    INFO(on.status().message());
    REQUIRE(on.isOk());
    const DesignReport& r = on.value().report;
    CHECK(off.value().report.vCandidates.empty());
    CHECK(r.foldable);
    CHECK(r.stable);
    // The general layer: a card with v-structures is not parallel, and the parallel rules
    // alone refuse it.
    CheckOptions checks;
    checks.minHingeLengthMm = options.design.minFoldLengthMm;
    checks.allowNonParallel = true;
    auto fold = checkFoldability(on.value().plan, checks);
    REQUIRE(fold.isOk());
    CHECK(fold.value().foldable());
    auto stab = checkStability(on.value().plan, checks);
    REQUIRE(stab.isOk());
    CHECK(stab.value().stable);
    CHECK(mismatchScore(r) <= mismatchScore(off.value().report) + 1e-9);
    size_t structures = 0;
    for (const DesignChange& ch : r.changes) structures += ch.kind == DesignChange::Kind::VStructure;
    CHECK(structures == r.vStructureCount);
    // Every region is accounted for: kept, or a note with where and why.
    for (const DesignChange& ch : r.vCandidates) {
      INFO(ch.reason);
      CHECK(ch.kind == DesignChange::Kind::VStructure);
      CHECK(ch.xMaxMm > ch.xMinMm);
      CHECK(!ch.reason.empty());
    }
    if (model.name == "blocks" || model.name == "tree" || model.name.rfind("block-", 0) == 0 ||
        model.name.rfind("v-path", 0) == 0) {
      // Each block is a v candidate; those not kept say why.
      size_t tried = 0;
      for (const DesignChange& ch : r.vCandidates)
        tried += ch.reason.rfind("v-structure at x", 0) == 0 || ch.reason.rfind("v-path of", 0) == 0;
      CHECK(tried + r.vStructureCount >= (model.name == "blocks" ? 4u : model.name == "tree" ? 3u : 1u));
    }
    if (model.name.rfind("v-path", 0) == 0) {
      // The fan of two levels is kept as one v-path (it scores better: the bench's table).
      CHECK(r.vStructureCount == 1);
      size_t paths = 0;
      for (const DesignChange& ch : r.changes)
        paths += ch.kind == DesignChange::Kind::VStructure && ch.reason.rfind("v-path of 2 v-structures", 0) == 0;
      CHECK(paths == 1);
    }
    if (model.name == "gable-house") {
      // Spec 9.3: a ridge along the fold selects nothing, and the card is the Off card.
      CHECK(r.vStructureCount == 0);
      for (const DesignChange& ch : r.vCandidates) CHECK(ch.reason.rfind("not a v candidate", 0) == 0);
      CHECK(samePlan(on.value().plan, off.value().plan));
      CHECK(r.fidelity.surfaceDifferencePercent == off.value().report.fidelity.surfaceDifferencePercent);
    }
  }
}

TEST_CASE("v-stage: the structures and paths found on the slanted models fold side by side, and read back from FOLD", "[vstage]") {
  // Their reserved intervals (the swept x-range of their paper) are disjoint, so the general
  // checks find no collision between neighbours at any sampled angle.
  CheckOptions general;
  general.allowNonParallel = true;
  for (const test::SlantedModel& model : test::slantedModels()) {
    if (model.name != "blocks" && model.name != "tree" && model.name.rfind("v-path", 0) != 0) continue;
    INFO(model.name);
    const detail::VStage stage = stageOf(model.mesh, model.placement);
    REQUIRE(stage.structures.size() >= (model.name.rfind("v-path", 0) == 0 ? 1u : 3u));
    Plan plan = bareCard();
    for (const VStructure& v : stage.structures) {
      auto placed = detail::insertFound(plan, v);
      REQUIRE(placed.isOk());
      plan = std::move(placed).value();
    }
    auto fold = checkFoldability(plan, general);
    REQUIRE(fold.isOk());
    for (const Violation& violation : fold.value().violations)
      FAIL_CHECK(violationKindName(violation.kind) << ": " << violation.message);
    auto rigid = checkStability(plan, general);
    REQUIRE(rigid.isOk());
    CHECK(rigid.value().stable);
    // FOLD out and back: the same verdicts.
    auto json = exportFold(plan);
    REQUIRE(json.isOk());
    auto back = planFromFold(json.value());
    INFO(back.status().message());
    REQUIRE(back.isOk());
    CHECK(back.value().patches.size() == plan.patches.size());
    auto again = checkFoldability(back.value(), general);
    REQUIRE(again.isOk());
    CHECK(again.value().foldable());
    auto stillRigid = checkStability(back.value(), general);
    REQUIRE(stillRigid.isOk());
    CHECK(stillRigid.value().stable);
  }
}

TEST_CASE("v-stage: nested paths stabilised by restored ridges (spec 4.4, 9.1)", "[vstage]") {
  // The three doubly connected v-structures of spec 9.1: levels (50, 40), (25, 30), (15, 12)
  // from O = (30, 0), rays 50, 35, 20, 8, -7, -20, -40, restored ridges at 10 and 5 degrees,
  // radii 34 / 42 / 50.
  detail::VPath path;
  path.xOMm = 30;
  path.angles = {50, 40, {15, 12, 13}, {15, 15, 20}};
  path.radiiMm = {34, 42, 50};
  const std::vector<double> psi = detail::nestedRidgesDeg(path.angles);
  CHECK(psi[0] == Approx(10));
  CHECK(psi[1] == Approx(5));
  CHECK(psi[2] == Approx(8));  // = rho_3: Kawasaki
  CheckOptions general;
  general.allowNonParallel = true;
  for (const int heading : {1, -1}) {
    INFO("heading " << heading);
    path.heading = heading;
    path.xOMm = heading > 0 ? 30 : 247;
    auto plan = detail::insertVPath(bareCard(), path, path.xOMm - 52, path.xOMm + 52);
    INFO(plan.status().message());
    REQUIRE(plan.isOk());
    const Plan& p = plan.value();
    REQUIRE(p.patches.size() == 8);
    checkFoldsRigidly(p, general);
    // Fold angles at 90 degrees: the side folds of levels 1-3, the ridges -+90 (spec 9.1).
    auto pose = poseAt(p, 90);
    REQUIRE(pose.isOk());
    std::vector<double> sideAngles, ridgeAngles;
    for (size_t f = 0; f < p.folds.size(); ++f) {
      if (p.folds[f].patchA < 2 && p.folds[f].patchB < 2) continue;  // the central fold
      auto angle = foldAngleDeg(p, pose.value(), f);
      REQUIRE(angle.isOk());
      const double a = angle.value();
      (std::fabs(std::fabs(a) - 90) < 1e-6 ? ridgeAngles : sideAngles).push_back(a);
    }
    std::sort(sideAngles.begin(), sideAngles.end());
    REQUIRE(sideAngles.size() == 6);
    CHECK(sideAngles[0] == Approx(-96.799).margin(2e-3));
    CHECK(sideAngles[1] == Approx(-96.799).margin(2e-3));
    CHECK(sideAngles[2] == Approx(91.586).margin(2e-3));
    CHECK(sideAngles[3] == Approx(91.586).margin(2e-3));
    CHECK(sideAngles[4] == Approx(109.265).margin(2e-3));
    CHECK(sideAngles[5] == Approx(109.265).margin(2e-3));
    REQUIRE(ridgeAngles.size() == 3);
    // Without the level-2 restored ridge, A2-A3-B3-B2 is a free 4-path: 2 degrees of freedom.
    Plan cut = p;
    for (size_t f = 0; f < cut.folds.size(); ++f) {
      const Fold& fold2 = cut.folds[f];
      const bool ring = std::hypot(fold2.a.x - path.xOMm, fold2.a.u) > 1;  // the restored ridges start off O
      if (ring && std::hypot(fold2.b.x - path.xOMm, fold2.b.u) == Approx(42).margin(1e-9)) {
        cut.cuts.push_back({{fold2.a, fold2.b}});
        cut.folds.erase(cut.folds.begin() + std::ptrdiff_t(f));
        break;
      }
    }
    REQUIRE(cut.folds.size() == p.folds.size() - 1);
    auto loose = checkStability(cut, general);
    REQUIRE(loose.isOk());
    CHECK(!loose.value().stable);
    CHECK(loose.value().degreesOfFreedom == 2);
  }
}

TEST_CASE("v-stage: a fan of two levels becomes a v-path with restored ridges (spec 3.4, 4.4, 5.5)", "[vstage]") {
  CheckOptions general;
  general.allowNonParallel = true;
  struct Expected {
    const char* name;
    double xO;
    int heading;
    std::vector<double> rays;  // the model's plan rays, degrees
  };
  const Expected cases[] = {{"v-path-2", 138, 1, {45, 30, 10, -5, -30}}, {"v-path-2-left", 150, -1, {40, 26, 10, -2, -26}}};
  for (const Expected& e : cases) {
    INFO(e.name);
    const test::SlantedModel* model = slantedModelNamed(e.name);
    const detail::VStage stage = stageOfSlanted(model);
    REQUIRE(stage.structures.size() == 1);
    const VStructure& v = stage.structures[0];
    REQUIRE(v.isPath());
    CHECK(v.pathAngles.alphaDeg.size() == 2);
    CHECK(v.pathSegments.size() == 4);
    CHECK(v.heading == e.heading);
    CHECK(v.xOMm == Approx(e.xO).margin(1));
    // The measured rays, averaged (Prop. 4.1 holds after it), within a degree of the model's.
    const std::vector<double> rays = detail::vPathRaysDeg(v.pathAngles);
    REQUIRE(rays.size() == 5);
    for (size_t k = 0; k < rays.size(); ++k) CHECK(rays[k] == Approx(e.rays[k]).margin(1));
    CHECK(v.pathAngles.omegaAlphaDeg == Approx(sum(v.pathAngles.betaDeg)).margin(1e-9));
    CHECK(v.pathAngles.omegaBetaDeg == Approx(sum(v.pathAngles.alphaDeg)).margin(1e-9));
    const std::vector<double> psi = detail::nestedRidgesDeg(v.pathAngles);
    CHECK(psi[1] == Approx(rays[2]).margin(1e-9));
    CHECK(psi[0] > rays[3]);
    CHECK(psi[0] < rays[1]);
    // Rings of max(w_min, R/6) inwards from the fan's radius (45 and 50 mm).
    REQUIRE(v.pathRadiiMm.size() == 2);
    CHECK(v.pathRadiiMm[1] == Approx(e.heading > 0 ? 45 : 50).margin(2));
    CHECK(v.pathRadiiMm[1] - v.pathRadiiMm[0] == Approx(std::max(2.0, v.pathRadiiMm[1] / 6)).margin(1e-9));
    // On the bare card: foldable along the whole motion and rigid (0 DOF with the restored ridge).
    auto plan = detail::insertFound(bareCard(), v);
    INFO(plan.status().message());
    REQUIRE(plan.isOk());
    REQUIRE(plan.value().patches.size() == 6);
    checkFoldsRigidly(plan.value(), general);
    // Its 45-degree image covers part of its cut-out; the rest is the exposed hole.
    const Segmented s = segmentedModel(model->mesh, model->placement);
    const detail::VView view = detail::viewVStructure(v, s.maps);
    size_t shown = 0;
    for (float depth : view.shownDepthMm) shown += !std::isnan(depth);
    CHECK(shown > 0);
    CHECK(view.exposedHoleAreaMm2 > 0);
  }
}

TEST_CASE("v-stage: a path the averaging would leave a sliver is read level by level (spec 5.3, 5.4)", "[vstage]") {
  // The "split-levels" fan: rays 45, 30, 10, -4, -29 turned at the last ridge by 10 degrees, so
  // the stage measures (3D angles of its faces; the test support's spherical construction)
  // omega 45 / 29, alpha (15, 4), beta (22.27, 25). The path's averaging: Delta_alpha =
  // (45 - 47.27) / 3 = -0.76, Delta_beta = (29 - 19) / 3 = 3.33, so alpha_2 = 4 + 3.33 = 7.33,
  // below alpha_min = 8: rejected until now. Level by level: level 1 (q_1, q_4) from the bases,
  // rho_1 = 30, rho_3 = -4, psi_1 = 45 - 29 = 16; level 2 on psi_1 has base angles 14 / 20 and
  // patches 22.27 / 4: Delta_alpha = (14 - 4) / 2 = 5, Delta_beta = (20 - 22.27) / 2 = -1.13,
  // so base angles 9 / 21.13 and patches 21.13 / 9: rho_1 = 25, rho_2 = 3.87, rho_3 = -5.13,
  // omega 45 / 29 kept, alpha (20, 9), beta (21.13, 23.87), the largest change 5 degrees.
  const test::SlantedModel* model = slantedModelNamed("split-levels");
  const detail::VStage stage = stageOfSlanted(model);
  REQUIRE(stage.structures.size() == 1);
  const VStructure& v = stage.structures[0];
  REQUIRE(v.isPath());
  CHECK(v.levelsSplit);
  CHECK(v.xOMm == Approx(138).margin(1));
  const VPathAngles& a = v.pathAngles;
  // The fan's faces are exact planes: the hand numbers to their rounding.
  CHECK(a.omegaAlphaDeg == Approx(45).margin(0.01));
  CHECK(a.omegaBetaDeg == Approx(29).margin(0.01));
  CHECK(a.alphaDeg[0] == Approx(20).margin(0.01));
  CHECK(a.alphaDeg[1] == Approx(9).margin(0.01));
  CHECK(a.betaDeg[0] == Approx(21.13).margin(0.01));
  CHECK(a.betaDeg[1] == Approx(23.87).margin(0.01));
  CHECK(v.largestChangeDeg == Approx(5).margin(0.01));
  CHECK(a.omegaAlphaDeg == Approx(sum(a.betaDeg)).margin(1e-9));
  CHECK(a.omegaBetaDeg == Approx(sum(a.alphaDeg)).margin(1e-9));
  // The whole path's averaging of the same faces would not do: its q_3 stays below alpha_min.
  const VPathAngles measured{45, 29, {15, 4}, {22.27, 25}};
  CHECK(detail::averageVPath(measured).alphaDeg[1] < 8);
  CHECK(detail::splitVPathLevels(measured).alphaDeg[1] > 8);
  // On the bare card: foldable along the whole motion, 0 DOF with its restored ridge.
  CheckOptions general;
  general.allowNonParallel = true;
  auto plan = detail::insertFound(bareCard(), v);
  INFO(plan.status().message());
  REQUIRE(plan.isOk());
  checkFoldsRigidly(plan.value(), general);
  // The designer's report says the levels were adjusted one by one, kept or not.
  DesignFromMeshOptions options;
  options.placement = model->placement;
  auto on = designFromMesh(model->mesh, Card{}, options);
  REQUIRE(on.isOk());
  const DesignReport& r = on.value().report;
  size_t said = 0;
  for (const auto* list : {&r.changes, &r.vCandidates})
    for (const DesignChange& ch : *list) {
      UNSCOPED_INFO(ch.reason);
      said += ch.reason.find("v-path of 2 v-structures (its levels adjusted one by one, spec 5.4)") != std::string::npos;
    }
  CHECK(said >= 1);
}

TEST_CASE("v-stage: every slanted face of the turned house says why it is no v-structure (spec 9.3)", "[vstage]") {
  const auto models = test::slantedModels();
  const auto house = std::find_if(models.begin(), models.end(), [](const test::SlantedModel& m) { return m.name == "house-turned-30"; });
  REQUIRE(house != models.end());
  const Segmented s = segmentedModel(house->mesh, house->placement);
  const detail::VStage stage = detail::findVStructures(s.maps, s.segmentation, Card{}, detail::VStageSettings{});
  CHECK(stage.structures.empty());
  REQUIRE(!stage.rejected.empty());
  // Each face's lines are parallel (the front wall's top and bottom edges) or cross off the
  // central fold (at the house's corners): no vertex O on the fold, Def. 4.1(4).
  size_t withParallel = 0;
  for (const detail::VRejection& r : stage.rejected) {
    INFO("segment " << r.segmentId << ": " << r.reason);
    CHECK(r.reason.find("no two of its") == 0);
    withParallel += r.reason.find(" 0 of ") == std::string::npos;
  }
  CHECK(withParallel >= 1);
}

TEST_CASE("v-stage: a slanted patch sags under gravity resolved on its plane (spec 6, strength)", "[vstage]") {
  // The classic 45/45 v: A's printed normal (-2/3, 2/3, -1/3), B's (-2/3, -1/3, 2/3) (spec 2.2).
  // Standing (gravity along -y) the load normal to A is 2/3 of the paper's weight and to B 1/3;
  // lying on the back (gravity along -z) 1/3 and 2/3. Each is a plate clamped along its side
  // fold and the ridge, linear in its load: A standing sags twice as much as A lying, B lying
  // twice as much as B standing.
  VStructure v = structure(138, 45, 45, 40);
  const auto [lo, hi] = detail::sweptXRange(v);
  v.reservedMinMm = lo - 2, v.reservedMaxMm = hi + 2;
  auto plan = detail::insertVStructure(bareCard(), v);
  REQUIRE(plan.isOk());
  auto strength = analyseStrength(plan.value(), Paper{}, StrengthOptions{});
  INFO(strength.status().message());
  REQUIRE(strength.isOk());
  const Plan& p = plan.value();
  const PatchStrength* a = nullptr;
  const PatchStrength* b = nullptr;
  for (const PatchStrength& s : strength.value().patches) {
    const auto patch = std::find_if(p.patches.begin(), p.patches.end(), [&](const Patch& q) { return q.id == s.patchId; });
    REQUIRE(patch != p.patches.end());
    (patch->frame.printedNormal().y > 0 ? a : b) = &s;
  }
  REQUIRE(a);
  REQUIRE(b);
  CHECK(a->standingMaxMm > 0);
  CHECK(a->standingMaxMm == Approx(2 * a->lyingMaxMm).epsilon(1e-9));
  CHECK(b->lyingMaxMm == Approx(2 * b->standingMaxMm).epsilon(1e-9));
  // The same triangle lying flat as a floor-parallel (H) patch carries the full weight standing:
  // 3/2 of A's standing sag.
  Plan flat = p;
  for (Patch& q : flat.patches)
    if (q.id == a->patchId) q.frame = parallelFrame({Orientation::H, 10});
  auto flatStrength = analyseStrength(flat, Paper{}, StrengthOptions{});
  REQUIRE(flatStrength.isOk());
  for (const PatchStrength& s : flatStrength.value().patches)
    if (s.patchId == a->patchId) CHECK(s.standingMaxMm * (2.0 / 3) == Approx(a->standingMaxMm).epsilon(1e-9));
}

namespace {

using Polyline = std::vector<PlanPoint>;

double distanceToPolylines(PlanPoint p, const std::vector<Polyline>& lines) {
  double best = 1e300;
  for (const Polyline& line : lines)
    for (size_t k = 0; k + 1 < line.size(); ++k) {
      const PlanPoint a = line[k], b = line[k + 1];
      const double dx = b.x - a.x, du = b.u - a.u, len2 = dx * dx + du * du;
      const double t = len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.u - a.u) * du) / len2, 0.0, 1.0) : 0;
      best = std::min(best, std::hypot(p.x - a.x - t * dx, p.u - a.u - t * du));
    }
  return best;
}

// The polylines of one layer of the cutting SVG, back in plan mm: SVG (m + x, H - (m + F + u)).
std::vector<Polyline> svgLayer(const std::string& svg, const std::string& id, double heightMm, double floorMm) {
  const size_t open = svg.find("<g id=\"" + id + "\"");
  REQUIRE(open != std::string::npos);
  const std::string body = svg.substr(open, svg.find("</g>", open) - open);
  std::vector<Polyline> out;
  const std::regex path("d=\"([^\"]*)\""), point("[ML]([-0-9.]+) ([-0-9.]+)");
  for (auto it = std::sregex_iterator(body.begin(), body.end(), path); it != std::sregex_iterator(); ++it) {
    const std::string d = (*it)[1];
    Polyline line;
    for (auto q = std::sregex_iterator(d.begin(), d.end(), point); q != std::sregex_iterator(); ++q)
      line.push_back({std::stod((*q)[1]) - CutSvgOptions{}.marginMm,
                      heightMm - std::stod((*q)[2]) - CutSvgOptions{}.marginMm - floorMm});
    out.push_back(line);
  }
  return out;
}

// The POLYLINEs of a DXF layer, in plan mm (DXF y = u + floor depth).
std::vector<Polyline> dxfLayer(const std::string& dxf, const std::string& layer, double floorMm) {
  std::istringstream in(dxf);
  std::vector<std::pair<int, std::string>> groups;
  for (std::string code, value; std::getline(in, code) && std::getline(in, value);) groups.push_back({std::stoi(code), value});
  std::vector<Polyline> out;
  bool inside = false;
  for (size_t i = 0; i + 1 < groups.size(); ++i) {
    if (groups[i] == std::pair<int, std::string>{0, "POLYLINE"}) {
      inside = groups[i + 1].second == layer;
      if (inside) out.emplace_back();
    }
    if (inside && groups[i] == std::pair<int, std::string>{0, "VERTEX"}) {
      double x = 0, y = 0;
      for (size_t k = i + 1; k < groups.size() && groups[k].first != 0; ++k) {
        if (groups[k].first == 10) x = std::stod(groups[k].second);
        if (groups[k].first == 20) y = std::stod(groups[k].second);
      }
      out.back().push_back({x, y - floorMm});
    }
    if (groups[i] == std::pair<int, std::string>{0, "SEQEND"}) inside = false;
  }
  return out;
}

}  // namespace

TEST_CASE("v-stage: a v-path's folds print in their own mountain or valley layer (SVG, DXF)", "[vstage]") {
  // The three-level stack of spec 9.1: side folds valley, mountain, valley by level, ridges
  // the other, the restored ridges mountain (level 1) and valley (level 2).
  detail::VPath path;
  path.xOMm = 138;
  path.angles = {50, 40, {15, 12, 13}, {15, 15, 20}};
  path.radiiMm = {34, 42, 50};
  auto built = detail::insertVPath(bareCard(), path, 138 - 52, 138 + 52);
  REQUIRE(built.isOk());
  const Plan& plan = built.value();
  auto svg = exportCutSvg(plan);
  REQUIRE(svg.isOk());
  auto dxf = exportDxf(plan);
  REQUIRE(dxf.isOk());
  const double height = plan.backHeightMm + plan.floorDepthMm + 2 * CutSvgOptions{}.marginMm;
  const std::vector<Polyline> svgMountains = svgLayer(svg.value(), "score-mountain", height, plan.floorDepthMm);
  const std::vector<Polyline> svgValleys = svgLayer(svg.value(), "score-valley", height, plan.floorDepthMm);
  const std::vector<Polyline> dxfMountains = dxfLayer(dxf.value(), "MOUNTAIN", plan.floorDepthMm);
  const std::vector<Polyline> dxfValleys = dxfLayer(dxf.value(), "VALLEY", plan.floorDepthMm);
  size_t mountains = 0, valleys = 0;
  for (const Fold& f : plan.folds) {
    if (std::fabs(f.a.u) < 1e-9 && std::fabs(f.b.u) < 1e-9) continue;  // the central fold's pieces
    const PlanPoint mid{(f.a.x + f.b.x) / 2, (f.a.u + f.b.u) / 2};
    const bool mountain = f.kind == FoldKind::Mountain;
    INFO("fold " << f.id << (mountain ? " M" : " V") << " at (" << mid.x << ", " << mid.u << ")");
    (mountain ? mountains : valleys)++;
    CHECK(distanceToPolylines(mid, mountain ? svgMountains : svgValleys) < 2e-3);
    CHECK(distanceToPolylines(mid, mountain ? svgValleys : svgMountains) > 0.1);
    CHECK(distanceToPolylines(mid, mountain ? dxfMountains : dxfValleys) < 2e-3);
    CHECK(distanceToPolylines(mid, mountain ? dxfValleys : dxfMountains) > 0.1);
  }
  // Level 1's sides (V V), level 2's (M M), level 3's (V V); ridges: restored M, V, last M.
  CHECK(valleys == 5);
  CHECK(mountains == 4);
}

TEST_CASE("v-stage: the v-path of n = 2 (spec 9.1) folds; without its restored ridge it has 2 DOF", "[vstage]") {
  // Rays 45, 30, 10, -5, -30 from O = (30, 0): alpha = (15, 15), beta = (20, 25); Kawasaki holds.
  detail::VPath path;
  path.xOMm = 30;
  path.angles = {45, 30, {15, 15}, {20, 25}};
  path.radiiMm = {36, 45};
  CheckOptions general;
  general.allowNonParallel = true;
  auto plan = detail::insertVPath(bareCard(), path, 0, 77);
  INFO(plan.status().message());
  REQUIRE(plan.isOk());
  checkFoldsRigidly(plan.value(), general);
  // The plain 4-path: the restored ridge (the one fold off the central fold that starts off O) cut.
  Plan loose = plan.value();
  const auto ring = std::find_if(loose.folds.begin(), loose.folds.end(),
                                 [&](const Fold& f) { return std::fabs(f.a.u) > 1 && std::hypot(f.a.x - path.xOMm, f.a.u) > 1; });
  REQUIRE(ring != loose.folds.end());
  loose.cuts.push_back({{ring->a, ring->b}});
  loose.folds.erase(ring);
  auto stillFolds = checkFoldability(loose, general);
  REQUIRE(stillFolds.isOk());
  CHECK(stillFolds.value().foldable());
  auto free = checkStability(loose, general);
  REQUIRE(free.isOk());
  CHECK(!free.value().stable);
  CHECK(free.value().degreesOfFreedom == 2);
}
