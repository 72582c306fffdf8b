// The motion of any plan (motion.h) and the general layer of the checks (checks.h,
// allowNonParallel) on hand-made v-fold plans, with the numbers of the v-folds spec (2.2, 9).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "popcard/checks.h"
#include "popcard/design.h"
#include "fidelity_raster.h"
#include "popcard/exports.h"
#include "popcard/fidelity.h"
#include "popcard/maps.h"
#include "popcard/motion.h"
#include "support/card_models.h"
#include "support/oa_plans.h"

using namespace popcard;
using namespace popcard::test;

namespace {

constexpr double kPi = 3.14159265358979323846;
double rad(double deg) { return deg * kPi / 180; }

// Plans drawn around a vertex O: rays at plan angles (degrees from +x), chords between the rays
// at given radii ("polar" structures of v-folds spec 9.1). Every chord at radius r passes
// through the points of the rays listed for r, so that neighbouring patches share vertices.
struct Fan {
  PlanPoint o;
  std::map<double, std::vector<double>> rays;  // radius -> the ray angles that have a vertex on it
  PlanPoint at(double deg, double r) const { return {o.x + r * std::cos(rad(deg)), o.u + r * std::sin(rad(deg))}; }
  // The chord points at radius r from angle a (excluded) to b (included).
  void arc(PlanRing& ring, double r, double a, double b) const {
    std::vector<double> between;
    for (double g : rays.at(r))
      if ((g - a) * (g - b) < 0) between.push_back(g);
    std::sort(between.begin(), between.end());
    if (b < a) std::reverse(between.begin(), between.end());
    for (double g : between) ring.push_back(at(g, r));
    ring.push_back(at(b, r));
  }
};

// A path of polar points: {angle, radius}; radius 0 is O; consecutive points on one radius are
// joined along the chords.
PlanRing ring(const Fan& fan, const std::vector<std::pair<double, double>>& corners) {
  PlanRing out;
  for (size_t k = 0; k < corners.size(); ++k) {
    const auto [a, r] = corners[k];
    if (k > 0 && r > 0 && corners[k - 1].second == r) {
      fan.arc(out, r, corners[k - 1].first, a);
      continue;
    }
    out.push_back(r == 0 ? fan.o : fan.at(a, r));
  }
  return out;
}

// A W x H card whose structure (around O, inside radius outer, between the rays top and
// bottom) is cut out of back and floor; the central fold runs on either side.
Plan fanCard(const Fan& fan, double top, double bottom, double outer, double widthMm = 120, double heightMm = 80) {
  Plan plan;
  plan.widthMm = widthMm;
  plan.backHeightMm = plan.floorDepthMm = heightMm;
  plan.sheet = sheetRectangle(widthMm, heightMm, heightMm);
  const PlanPoint tip = fan.at(0, outer);
  Patch back{0, PatchRole::Back, {}, {}};
  back.polygon.outer = {{0, 0}, fan.o};
  back.polygon.outer.push_back(fan.at(top, outer));
  fan.arc(back.polygon.outer, outer, top, 0);
  for (PlanPoint p : std::vector<PlanPoint>{{widthMm, 0}, {widthMm, heightMm}, {0, heightMm}}) back.polygon.outer.push_back(p);
  Patch floor{1, PatchRole::Floor, {}, {}};
  floor.polygon.outer = {{0, -heightMm}, {widthMm, -heightMm}, {widthMm, 0}, tip};
  fan.arc(floor.polygon.outer, outer, 0, bottom);
  floor.polygon.outer.push_back(fan.o);
  floor.polygon.outer.push_back({0, 0});
  plan.patches = {back, floor};
  plan.folds.push_back({0, {0, 0}, fan.o, 0, 1, FoldKind::Valley});
  plan.folds.push_back({1, tip, {widthMm, 0}, 0, 1, FoldKind::Valley});
  PlanRing rim{fan.at(top, outer)};
  fan.arc(rim, outer, top, bottom);
  for (size_t k = 0; k + 1 < rim.size(); ++k) plan.cuts.push_back({{rim[k], rim[k + 1]}});
  return plan;
}

void addPatch(Plan& plan, int32_t id, PlanRing outer) {
  plan.patches.push_back({id, PatchRole::Structure, {}, {std::move(outer), {}}});
}
void addFold(Plan& plan, PlanPoint a, PlanPoint b, int32_t p, int32_t q, FoldKind kind) {
  plan.folds.push_back({int32_t(plan.folds.size()), a, b, p, q, kind});
}
void addCut(Plan& plan, const Fan& fan, double r, double a, double b) {
  PlanRing line{fan.at(a, r)};
  fan.arc(line, r, a, b);
  for (size_t k = 0; k + 1 < line.size(); ++k) plan.cuts.push_back({{line[k], line[k + 1]}});
}

// A single v-structure on the central fold at O = (40, 0): side folds at omegaA and -omegaB, the
// ridge at ridgeDeg, patches A (2, on the back) and B (3, on the floor) out to radius 40.
Plan singleV(double omegaA, double omegaB, double ridgeDeg, FoldKind sides = FoldKind::Valley,
             FoldKind ridge = FoldKind::Mountain) {
  Fan fan{{40, 0}, {{40, {omegaA, ridgeDeg, 0, -omegaB}}}};
  Plan plan = fanCard(fan, omegaA, -omegaB, 40);
  addPatch(plan, 2, ring(fan, {{0, 0}, {ridgeDeg, 40}, {omegaA, 40}}));
  addPatch(plan, 3, ring(fan, {{0, 0}, {-omegaB, 40}, {ridgeDeg, 40}}));
  addFold(plan, fan.o, fan.at(omegaA, 40), 0, 2, sides);
  addFold(plan, fan.o, fan.at(-omegaB, 40), 1, 3, sides);
  addFold(plan, fan.o, fan.at(ridgeDeg, 40), 2, 3, ridge);
  return plan;
}

// Spec 9.1: three nested v-structures at O = (30, 0), levels (50, 40), (25, 30), (15, 12),
// rays 50, 35, 20, 8, -7, -20, -40, restored ridges at 10 (level 1, M) and 5 deg (level 2, V),
// radii 34 / 42 / 50. Patches q1..q6 are ids 2..7. Without the level-2 ridge it is cut.
Plan threeLevels(bool levelTwoRidge) {
  Fan fan{{30, 0}, {{34, {20, 8, 5, -7}}, {42, {35, 10, 5, -20}}, {50, {50, 10, 0, -40}}}};
  Plan plan = fanCard(fan, 50, -40, 50);
  addPatch(plan, 2, ring(fan, {{0, 0}, {35, 42}, {10, 42}, {10, 50}, {50, 50}}));
  addPatch(plan, 3, ring(fan, {{0, 0}, {20, 34}, {5, 34}, {5, 42}, {35, 42}}));
  addPatch(plan, 4, ring(fan, {{0, 0}, {8, 34}, {20, 34}}));
  addPatch(plan, 5, ring(fan, {{0, 0}, {-7, 34}, {8, 34}}));
  addPatch(plan, 6, ring(fan, {{0, 0}, {-20, 42}, {5, 42}, {5, 34}, {-7, 34}}));
  addPatch(plan, 7, ring(fan, {{0, 0}, {-40, 50}, {10, 50}, {10, 42}, {-20, 42}}));
  const PlanPoint o = fan.o;
  addFold(plan, o, fan.at(50, 50), 0, 2, FoldKind::Valley);
  addFold(plan, o, fan.at(-40, 50), 1, 7, FoldKind::Valley);
  addFold(plan, fan.at(10, 42), fan.at(10, 50), 2, 7, FoldKind::Mountain);
  addFold(plan, o, fan.at(35, 42), 2, 3, FoldKind::Mountain);
  addFold(plan, o, fan.at(-20, 42), 7, 6, FoldKind::Mountain);
  if (levelTwoRidge)
    addFold(plan, fan.at(5, 34), fan.at(5, 42), 3, 6, FoldKind::Valley);
  else
    plan.cuts.push_back({{fan.at(5, 34), fan.at(5, 42)}});
  addFold(plan, o, fan.at(20, 34), 3, 4, FoldKind::Valley);
  addFold(plan, o, fan.at(-7, 34), 6, 5, FoldKind::Valley);
  addFold(plan, o, fan.at(8, 34), 4, 5, FoldKind::Mountain);
  addCut(plan, fan, 42, 35, -20);
  addCut(plan, fan, 34, 20, -7);
  return plan;
}

Plan placed(const Plan& creasePattern) {
  auto plan = placeCreasePattern(creasePattern);
  INFO(plan.status().message());
  REQUIRE(plan.isOk());
  return plan.value();
}

CheckOptions general() {
  CheckOptions options;
  options.allowNonParallel = true;
  return options;
}

std::string describe(const FoldabilityReport& report) {
  std::string text;
  for (const Violation& v : report.violations) text += std::string(violationKindName(v.kind)) + ": " + v.message + "\n";
  return text;
}

FoldabilityReport foldability(const Plan& plan, const CheckOptions& options = general()) {
  auto report = checkFoldability(plan, options);
  REQUIRE(report.isOk());
  return report.value();
}

StabilityReport stability(const Plan& plan, const CheckOptions& options = general()) {
  auto report = checkStability(plan, options);
  INFO(report.status().message());
  REQUIRE(report.isOk());
  return report.value();
}

double foldAngle(const Plan& plan, const PlanPose& pose, size_t fold) {
  auto angle = foldAngleDeg(plan, pose, fold);
  REQUIRE(angle.isOk());
  return angle.value();
}

PlanPose pose(const Plan& plan, double angleDeg) {
  auto motion = planMotion(plan);
  REQUIRE(motion.isOk());
  auto p = motion.value().poseAt(angleDeg);
  INFO(p.status().message());
  REQUIRE(p.isOk());
  return p.value();
}

double distance(Point3 a, Point3 b) { return std::hypot(a.x - b.x, a.y - b.y, a.z - b.z); }
double dot(Point3 a, Point3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

}  // namespace

TEST_CASE("the four v-structures of spec 2.2 in closed form at every angle", "[motion]") {
  struct Row {
    double omegaA, omegaB, K, rho90;
    Point3 ridge90;
  };
  const Row rows[] = {{45, 45, 1.41421, 109.471, {1.0 / 3, 2.0 / 3, 2.0 / 3}},
                      {60, 30, 1.36603, 107.588, {0.3022, 0.8255, 0.4766}},
                      {20, 50, 1.17918, 99.401, {0.5612, 0.3374, 0.7558}},
                      {80, 10, 1.15846, 98.397, {0.1460, 0.9742, 0.1718}}};
  for (const Row& row : rows) {
    INFO(row.omegaA << " / " << row.omegaB);
    const Plan plan = placed(singleV(row.omegaA, row.omegaB, row.omegaA - row.omegaB));
    auto motion = planMotion(plan);
    REQUIRE(motion.isOk());
    CHECK(motion.value().steps()[2] == PoseStep::ConcurrentPair);
    const double K = std::cos(rad(row.omegaA - row.omegaB) / 2) / std::cos(rad(row.omegaA + row.omegaB) / 2);
    CHECK(K == Approx(row.K).epsilon(1e-5));
    // The ridge at 90 degrees: the direction from O of A's image of the ridge's far end.
    const Point3 o3{40, 0, 0};
    const Point3 tip = plan.patches[2].frame.map(plan.folds[4].b);
    const Point3 r{(tip.x - o3.x) / 40, (tip.y - o3.y) / 40, (tip.z - o3.z) / 40};
    CHECK(r.x == Approx(row.ridge90.x).margin(1e-4));
    CHECK(r.y == Approx(row.ridge90.y).margin(1e-4));
    CHECK(r.z == Approx(row.ridge90.z).margin(1e-4));
    for (double theta : {2.0, 10.0, 30.0, 60.0, 90.0, 120.0, 150.0, 178.0}) {
      INFO("theta " << theta);
      const PlanPose p = pose(plan, theta);
      for (const PatchPose& pp : p.patches) {
        CHECK(dot(pp.frame.xAxis, pp.frame.xAxis) == Approx(1).margin(1e-12));
        CHECK(dot(pp.frame.uAxis, pp.frame.uAxis) == Approx(1).margin(1e-12));
        CHECK(dot(pp.frame.xAxis, pp.frame.uAxis) == Approx(0).margin(1e-12));
      }
      // Both patches of every fold put its endpoints at the same place.
      for (const Fold& f : plan.folds) {
        const auto& fa = p.patches[size_t(f.patchA)].frame;
        const auto& fb = p.patches[size_t(f.patchB)].frame;
        CHECK(distance(fa.map(f.a), fb.map(f.a)) < 1e-9);
        CHECK(distance(fa.map(f.b), fb.map(f.b)) < 1e-9);
      }
      const double sides = 2 * std::atan(K * std::tan(rad(180 - theta) / 2)) * 180 / kPi;
      CHECK(foldAngle(plan, p, 0) == Approx(180 - theta).margin(1e-9));  // the central fold
      CHECK(foldAngle(plan, p, 2) == Approx(sides).margin(1e-9));
      CHECK(foldAngle(plan, p, 3) == Approx(sides).margin(1e-9));
      CHECK(foldAngle(plan, p, 4) == Approx(-(180 - theta)).margin(1e-9));
      if (theta == 90) CHECK(sides == Approx(row.rho90).margin(1e-3));
    }
    // Flat at 180: every frame is the plan's identity.
    const PlanPose flat = pose(plan, 180);
    for (size_t i = 0; i < plan.patches.size(); ++i)
      for (PlanPoint v : plan.patches[i].polygon.outer) CHECK(distance(flat.patches[i].frame.map(v), {v.x, v.u, 0}) < 1e-7);
    CHECK(foldability(plan).foldable());
    CHECK(stability(plan).stable);
  }
  // Closed, the ridge tips of the classic v and of the 60/30 block lie at (x_O, 40, 0).
  for (const auto& [a, b] : {std::pair{45.0, 45.0}, std::pair{60.0, 30.0}}) {
    const Plan plan = placed(singleV(a, b, a - b));
    const Point3 tip = pose(plan, 0).patches[2].frame.map(plan.folds[4].b);
    CHECK(distance(tip, {40, 40, 0}) < 1e-5);
  }
  // Spec 9.2: the 60/30 block at 60 / 90 / 120 degrees.
  const Plan block = placed(singleV(60, 30, 30));
  CHECK(foldAngle(block, pose(block, 60), 2) == Approx(134.177).margin(1e-3));
  CHECK(foldAngle(block, pose(block, 120), 2) == Approx(76.524).margin(1e-3));
}

TEST_CASE("a single v-fold is foldable and stable; broken angles or swapped folds are refused", "[motion]") {
  const Plan classic = placed(singleV(45, 45, 0));
  const auto ok = foldability(classic);
  INFO(describe(ok));
  CHECK(ok.foldable());
  const auto rigid = stability(classic);
  CHECK(rigid.stable);
  CHECK(rigid.degreesOfFreedom == 0);
  // The parallel rules alone refuse it: its patches are on no V or H plane.
  CHECK(foldability(classic, CheckOptions{}).count(ViolationKind::NotParallel) == 2);

  SECTION("the angle condition broken: the ridge at 10 degrees locks the card at 28.43 degrees") {
    const Plan broken = placed(singleV(45, 45, 10));
    auto motion = planMotion(broken);
    REQUIRE(motion.isOk());
    CHECK(motion.value().poseAt(28.5).isOk());
    const auto locked = motion.value().poseAt(28.4);
    CHECK(locked.status().code() == ErrorCode::SolveFailed);
    const auto report = foldability(broken);
    INFO(describe(report));
    CHECK(!report.foldable());
    CHECK(report.count(ViolationKind::NoMotion) == 1);
  }
  SECTION("the kite: sides 60 / -30 with the ridge on the central fold drives a patch through its base") {
    const auto report = foldability(placed(singleV(60, 30, 0)));
    INFO(describe(report));
    CHECK(!report.foldable());
  }
  SECTION("mountain and valley swapped") {
    Plan swapped = singleV(45, 45, 0, FoldKind::Mountain, FoldKind::Valley);
    // With the real card's frames every fold bends against its declared direction ...
    for (size_t k = 0; k < swapped.patches.size(); ++k) swapped.patches[k].frame = classic.patches[k].frame;
    const auto report = foldability(swapped);
    INFO(describe(report));
    CHECK(report.count(ViolationKind::WrongAssignment) == 3);
    // ... and read as a crease pattern no branch bends them the declared way: for 45/45 the
    // other one is the flat sheet (spec 2.4), for 60/30 it bends one side fold each way.
    for (double omegaA : {45.0, 60.0}) {
      const auto mirrored = foldability(placed(singleV(omegaA, 90 - omegaA, 2 * omegaA - 90, FoldKind::Mountain, FoldKind::Valley)));
      INFO(describe(mirrored));
      CHECK(mirrored.count(ViolationKind::WrongAssignment) == 3);
    }
  }
}

TEST_CASE("three doubly connected v-structures are rigid; without one connection four patches move", "[motion]") {
  const Plan stack = placed(threeLevels(true));
  auto motion = planMotion(stack);
  REQUIRE(motion.value().steps() ==
          std::vector<PoseStep>{PoseStep::Held, PoseStep::Held, PoseStep::ConcurrentPair, PoseStep::ConcurrentPair,
                                PoseStep::ConcurrentPair, PoseStep::ConcurrentPair, PoseStep::ConcurrentPair,
                                PoseStep::ConcurrentPair});
  // Spec 9.1: side folds of levels 1-3 and the ridges at 90 and 60 degrees.
  const auto angles = [&](double theta) {
    const PlanPose p = pose(stack, theta);
    std::vector<double> out;
    for (size_t k = 0; k < stack.folds.size(); ++k) out.push_back(foldAngle(stack, p, k));
    return out;
  };
  const auto at90 = angles(90), at60 = angles(60);
  // folds: 0, 1 central; 2 B|q1, 3 F|q6, 4 ridge 1, 5 q1|q2, 6 q6|q5, 7 ridge 2, 8 q2|q3, 9 q5|q4, 10 ridge 3
  CHECK(at90[2] == Approx(109.265).margin(1e-3));
  CHECK(at90[3] == Approx(109.265).margin(1e-3));
  CHECK(at90[5] == Approx(-96.799).margin(1e-3));
  CHECK(at90[6] == Approx(-96.799).margin(1e-3));
  CHECK(at90[8] == Approx(91.586).margin(1e-3));
  CHECK(at90[9] == Approx(91.586).margin(1e-3));
  CHECK(at90[4] == Approx(-90).margin(1e-9));
  CHECK(at90[7] == Approx(90).margin(1e-9));
  CHECK(at90[10] == Approx(-90).margin(1e-9));
  CHECK(at60[2] == Approx(135.432).margin(1e-3));
  CHECK(at60[5] == Approx(-125.720).margin(1e-3));
  CHECK(at60[8] == Approx(121.364).margin(1e-3));
  const auto report = foldability(stack);
  INFO(describe(report));
  CHECK(report.foldable());
  const auto rigid = stability(stack);
  CHECK(rigid.stable);
  CHECK(rigid.degreesOfFreedom == 0);

  // The level-2 ridge cut: the 90-degree frames are the same card's, the order needs the
  // continuation, and A2-A3-B3-B2 (q2..q5) is a free 4-path.
  Plan loose = threeLevels(false);
  for (size_t k = 0; k < loose.patches.size(); ++k) loose.patches[k].frame = stack.patches[k].frame;
  auto looseMotion = planMotion(loose);
  REQUIRE(looseMotion.isOk());
  CHECK(looseMotion.value().steps()[3] == PoseStep::Solved);
  CHECK(placeCreasePattern(threeLevels(false)).status().code() == ErrorCode::UnsupportedFeature);
  const auto free = stability(loose);
  CHECK(!free.stable);
  CHECK(free.degreesOfFreedom == 2);
  CHECK(free.movablePatches == std::vector<int32_t>{3, 4, 5, 6});
  const auto looseReport = foldability(loose);
  INFO(describe(looseReport));
  CHECK(looseReport.count(ViolationKind::NoMotion) == 0);
}

TEST_CASE("the 3D rigidity test agrees with the parallel test on parallel plans", "[motion]") {
  std::vector<std::pair<std::string, Plan>> plans;
  for (int support : {0, 1, 2}) {
    auto art = staircasePlan(support);
    REQUIRE(art.plan.isOk());
    plans.push_back({"staircase " + std::to_string(support), art.plan.value()});
  }
  for (auto art : {boxPlan(), balconyPlan(), boxPlan(3)}) {
    REQUIRE(art.plan.isOk());
    plans.push_back({"art plan", art.plan.value()});
  }
  for (const std::string model : {"bunny.glb", "house.glb", "sphere.glb", "stairs.glb", "torus.glb"}) {
    auto design = designFromMesh(loadSharedModel(model), popcard::Card{});
    INFO(model << ": " << design.status().message());
    REQUIRE(design.isOk());
    plans.push_back({model, design.value().plan});
  }
  for (const auto& [name, plan] : plans) {
    INFO(name);
    CheckOptions parallel, any = general();
    parallel.minHingeLengthMm = any.minHingeLengthMm = DesignOptions{}.minFoldLengthMm;
    const auto a = stability(plan, parallel), b = stability(plan, any);
    CHECK(a.stable == b.stable);
    CHECK(a.degreesOfFreedom == b.degreesOfFreedom);
    CHECK(a.movablePatches == b.movablePatches);
    const auto fa = foldability(plan, parallel), fb = foldability(plan, any);
    INFO(describe(fb));
    CHECK(fa.foldable() == fb.foldable());
    // The general layer adds nothing to what the parallel rules find on a parallel plan.
    for (const Violation& v : fb.violations)
      CHECK((v.kind != ViolationKind::NoMotion && v.kind != ViolationKind::Collision && v.kind != ViolationKind::NotFlat));
  }
}

TEST_CASE("FOLD files of v-fold plans: true fold angles out, the same verdicts back in", "[motion]") {
  const Plan stack = placed(threeLevels(true));
  auto text = exportFold(stack);
  REQUIRE(text.isOk());
  // The side folds of the three levels at their angles at 90 degrees (spec 7, 9.1).
  for (const char* angle : {"109.26", "-96.79", "91.58"}) CHECK(text.value().find(angle) != std::string::npos);
  auto back = planFromFold(text.value());
  REQUIRE(back.isOk());
  const auto report = foldability(back.value());
  INFO(describe(report));
  CHECK(report.foldable());
  CHECK(stability(back.value()).stable);

  // The crease pattern alone (frame 0, no folded form) stands up as the same card.
  std::string creaseOnly = text.value();
  const size_t frames = creaseOnly.find(",\n \"file_frames\"");
  REQUIRE(frames != std::string::npos);
  creaseOnly = creaseOnly.substr(0, frames) + "\n}\n";
  auto fromCrease = planFromFold(creaseOnly);
  INFO(fromCrease.status().message());
  REQUIRE(fromCrease.isOk());
  CHECK(foldability(fromCrease.value()).foldable());
  CHECK(stability(fromCrease.value()).stable);
  // Its patches stand where the designed card's do.
  for (const Patch& p : fromCrease.value().patches) {
    const Point3 c = p.frame.map(p.polygon.outer[1]);
    double nearest = HUGE_VAL;
    for (const Patch& q : stack.patches)
      for (PlanPoint v : q.polygon.outer)
        if (std::hypot(v.x - p.polygon.outer[1].x, v.u - p.polygon.outer[1].u) < 1e-6) nearest = std::min(nearest, distance(q.frame.map(v), c));
    CHECK(nearest < 1e-6);
  }
}

TEST_CASE("fidelity of a slanted patch: the 45-degree ray hits the ridge, not the plan's owner", "[motion]") {
  const Plan classic = placed(singleV(45, 45, 0));
  // Spec 9.3: at 90 degrees the ridge point O + t r has y - z = 0, so the ray through plan pixel
  // (x_O + 10, 0) hits it at t = 30, (x_O + 10, 20, 20): s = 20 mm, where the plan's owner of that
  // cell (the ridge point at t = 10) would say 6.667 mm.
  const double pitch = 0.5;
  const int columns = 240, rows = 320;
  const size_t cells = size_t(columns) * size_t(rows);
  auto image = detail::rasteriseCard(classic, columns, rows, pitch, 80, true,
                                     {std::vector<double>(cells, -1.0), std::vector<Point3>(cells, Point3{})});
  REQUIRE(image.isOk());
  // Column of x = 50.25, rows of u = +-0.25 on either side of the ridge.
  for (int j : {159, 160}) {
    const size_t c = size_t(j) * size_t(columns) + 100;
    CHECK(image.value().depth[c] == Approx(20).margin(0.3));
    const Point3 n = image.value().normal[c];
    CHECK(n.y + n.z > 0);  // the printed side faces the 45-degree viewer
  }
  // Far from the structure the back (s = 0) and the floor (s = -u) show.
  CHECK(image.value().depth[size_t(40) * size_t(columns) + 10] == Approx(0).margin(1e-9));
  CHECK(image.value().depth[size_t(300) * size_t(columns) + 10] == Approx(300.5 * pitch - 80).margin(1e-9));

  // The metrics accept the card now (they refused every patch off the V/H planes).
  popcard::Card card;
  card.widthMm = 120;
  card.backHeightMm = card.floorDepthMm = 80;
  FidelityOptions options;
  const auto report = measureFidelity(classic, placeSharedModel("house.glb", card), card, options);
  INFO(report.status().message());
  REQUIRE(report.isOk());
  CHECK(std::isfinite(report.value().volumeDifferencePercent));
  CHECK(report.value().patchCount == 4);
}

// Spec 9.1: a 70/40 v at x_O = 70 (ridge at 30 deg, 40 mm) beside a box (roof H(30), front
// V(12)) at x = x0..x1. The v's ridge closes behind its vertex (at x_O - 13.68 mm).
Plan vBesideBox(double x0, double x1) {
  Fan fan{{70, 0}, {{40, {70, 30, 0, -40}}}};
  Plan plan = fanCard(fan, 70, -40, 40);
  PlanRing& back = plan.patches[0].polygon.outer;
  back.insert(back.begin() + 1, {{x0, 0}, {x0, 30}, {x1, 30}, {x1, 0}});
  PlanRing& floor = plan.patches[1].polygon.outer;
  floor.insert(floor.end() - 1, {{x1, 0}, {x1, -12}, {x0, -12}, {x0, 0}});
  plan.folds[0] = {0, {0, 0}, {x0, 0}, 0, 1, FoldKind::Valley};
  addFold(plan, {x1, 0}, fan.o, 0, 1, FoldKind::Valley);
  addPatch(plan, 2, ring(fan, {{0, 0}, {30, 40}, {70, 40}}));
  addPatch(plan, 3, ring(fan, {{0, 0}, {-40, 40}, {30, 40}}));
  addFold(plan, fan.o, fan.at(70, 40), 0, 2, FoldKind::Valley);
  addFold(plan, fan.o, fan.at(-40, 40), 1, 3, FoldKind::Valley);
  addFold(plan, fan.o, fan.at(30, 40), 2, 3, FoldKind::Mountain);
  addPatch(plan, 4, {{x0, 18}, {x1, 18}, {x1, 30}, {x0, 30}});   // roof H(30)
  addPatch(plan, 5, {{x0, -12}, {x1, -12}, {x1, 18}, {x0, 18}});  // front V(12)
  addFold(plan, {x0, 30}, {x1, 30}, 0, 4, FoldKind::Valley);
  addFold(plan, {x0, 18}, {x1, 18}, 4, 5, FoldKind::Mountain);
  addFold(plan, {x0, -12}, {x1, -12}, 5, 1, FoldKind::Valley);
  for (double x : {x0, x1}) plan.cuts.push_back({{{x, -12}, {x, 30}}});
  return plan;
}

TEST_CASE("a v-structure closing into its neighbour collides; moved clear, it folds", "[motion]") {
  const Plan clash = placed(vBesideBox(56, 66));
  auto motion = planMotion(clash);
  REQUIRE(motion.isOk());
  CHECK(motion.value().steps() == std::vector<PoseStep>{PoseStep::Held, PoseStep::Held, PoseStep::ConcurrentPair,
                                                        PoseStep::ConcurrentPair, PoseStep::Parallel, PoseStep::Parallel});
  const auto report = foldability(clash);
  INFO(describe(report));
  CHECK(!report.foldable());
  REQUIRE(report.count(ViolationKind::Collision) > 0);
  for (const Violation& v : report.violations) {
    if (v.kind != ViolationKind::Collision) continue;
    // A v patch meets a box patch, from about 70 degrees down (spec 9.1).
    CHECK((v.patchIds[0] == 2 || v.patchIds[0] == 3 || v.patchIds[1] == 2 || v.patchIds[1] == 3));
    CHECK((v.patchIds[0] >= 4 || v.patchIds[1] >= 4));
  }
  CHECK(report.violations.size() == report.count(ViolationKind::Collision));
  // The first sample of a collision, walking down from 90, is at 70 or below.
  CheckOptions above = general();
  above.sampleAnglesDeg = {80, 90, 100, 120, 150, 170};
  CHECK(foldability(clash, above).count(ViolationKind::Collision) == 0);
  above.sampleAnglesDeg = {60};
  CHECK(foldability(clash, above).count(ViolationKind::Collision) > 0);

  const Plan clear = placed(vBesideBox(40, 50));
  const auto fine = foldability(clear);
  INFO(describe(fine));
  CHECK(fine.foldable());
  CHECK(stability(clear).stable);
}
