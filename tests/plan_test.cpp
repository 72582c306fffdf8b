#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>

#include "popcard/checks.h"
#include "popcard/motion.h"
#include "popcard/plan.h"
#include "support/oa_plans.h"

using namespace popcard;
using namespace popcard::test;

namespace {

constexpr double kPi = 3.14159265358979323846;

double dist(Point3 a, Point3 b) { return std::hypot(a.x - b.x, a.y - b.y, a.z - b.z); }
double dist(PlanPoint a, PlanPoint b) { return std::hypot(a.x - b.x, a.u - b.u); }

const Patch& patchById(const Plan& plan, int32_t id) {
  const Patch* p = plan.findPatch(id);
  REQUIRE(p != nullptr);
  return *p;
}

// A random valid parallel plan on a 100 x 60 x 60 mm card, pitch 5: boxes and two-step
// staircases (some with a leg) side by side, offsets on the grid so every fold is exact.
ArtPlan randomPlan(std::mt19937& rng) {
  constexpr int kColumns = 20, kHalfRows = 12;
  constexpr double kPitch = 5, kTop = 60;
  std::vector<std::string> art(2 * kHalfRows, std::string(kColumns, 'B'));
  for (int j = kHalfRows; j < 2 * kHalfRows; ++j) art[size_t(j)] = std::string(kColumns, 'F');
  std::map<char, GridPatch> legend{{'B', backPatch()}, {'F', floorPatch()}};
  char next = 'a';
  int32_t nextId = 2;
  const auto steps = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  // Fills column i over plan rows u in [uLow, uHigh] (multiples of the pitch) with c.
  const auto fill = [&](int i, double uLow, double uHigh, char c) {
    for (int j = int(std::lround((kTop - uHigh) / kPitch)); j < int(std::lround((kTop - uLow) / kPitch)); ++j)
      art[size_t(j)][size_t(i)] = c;
  };
  for (int column = 1; column + 2 <= kColumns - 1;) {
    const int width = steps(2, 4);
    if (column + width > kColumns - 1) break;
    const bool box = steps(0, 1) == 0;
    if (box) {
      const double h = kPitch * steps(2, 7), d = kPitch * steps(1, 12 - int(h / kPitch) - 1);
      const char roof = next++, front = next++;
      legend[roof] = hPatch(nextId++, h);
      legend[front] = vPatch(nextId++, d);
      for (int i = column; i < column + width; ++i) fill(i, h - d, h, roof), fill(i, -d, h - d, front);
    } else {
      // h1 > h2 > 0, 0 < d1 < d2, h1 + d1 <= 60 and h2 + d2 <= 60.
      const double h2 = kPitch * steps(1, 4), h1 = h2 + kPitch * steps(1, 3);
      const double d1 = kPitch * steps(1, 3), d2 = d1 + kPitch * steps(1, 3);
      const char a = next++, b = next++, c = next++, d = next++;
      legend[a] = hPatch(nextId++, h1);
      legend[b] = vPatch(nextId++, d1);
      legend[c] = hPatch(nextId++, h2);
      legend[d] = vPatch(nextId++, d2);
      const bool leg = steps(0, 1) == 1;
      for (int i = column; i < column + width; ++i) {
        fill(i, h1 - d1, h1, a);
        fill(i, h2 - d1, h1 - d1, b);
        if (leg && i == column) {
          fill(i, -d1, h2 - d1, b);
        } else {
          fill(i, h2 - d2, h2 - d1, c);
          fill(i, -d2, h2 - d2, d);
        }
      }
    }
    column += width + steps(1, 2);
  }
  return artPlan(art, kPitch, kTop, legend);
}

// Spec 4.8 test 7 at one angle: patch lengths kept, both images of every fold coincide, and no
// two patches cross: in the cross-section through each column centre, the patches' segments
// meet at most at endpoints.
void checkPose(const ArtPlan& art, double angleDeg) {
  const Plan& plan = art.plan.value();
  auto pose = poseAt(plan, angleDeg);
  REQUIRE(pose.isOk());
  const auto& patches = pose.value().patches;
  REQUIRE(patches.size() == plan.patches.size());
  std::map<int32_t, const PlaneFrame*> frameOf;
  for (size_t k = 0; k < patches.size(); ++k) {
    const PlanRing& ring = plan.patches[k].polygon.outer;
    const PlaneFrame& frame = patches[k].frame;
    frameOf[patches[k].patchId] = &frame;
    for (size_t i = 0; i < ring.size(); ++i)
      for (size_t j = i + 1; j < ring.size(); ++j)
        REQUIRE(dist(frame.map(ring[i]), frame.map(ring[j])) == Approx(dist(ring[i], ring[j])).margin(1e-9));
    // The rigid motion from 90 degrees agrees with the frame.
    const PlaneFrame open90 = plan.patches[k].frame;
    REQUIRE(dist(patches[k].fromOpen.apply(open90.map(ring[0])), frame.map(ring[0])) < 1e-9);
  }
  for (const Fold& f : plan.folds)
    for (PlanPoint p : {f.a, f.b}) REQUIRE(dist(frameOf.at(f.patchA)->map(p), frameOf.at(f.patchB)->map(p)) < 1e-9);

  const LabelGrid& g = art.grid;
  for (int i = 0; i < g.columns; ++i) {
    const double x = (i + 0.5) * g.pitchMm;
    struct Piece {
      int32_t patch;
      double y0, z0, y1, z1;
    };
    std::vector<Piece> pieces;
    for (int j = 0; j < g.rows;) {
      const int32_t label = g.labels[size_t(j * g.columns + i)];
      int end = j;
      while (end < g.rows && g.labels[size_t(end * g.columns + i)] == label) ++end;
      const Point3 top = frameOf.at(label)->map({x, g.uTopMm - j * g.pitchMm});
      const Point3 bottom = frameOf.at(label)->map({x, g.uTopMm - end * g.pitchMm});
      REQUIRE(top.x == Approx(x));
      pieces.push_back({label, top.y, top.z, bottom.y, bottom.z});
      j = end;
    }
    for (size_t a = 0; a < pieces.size(); ++a)
      for (size_t b = a + 1; b < pieces.size(); ++b) {
        const Piece& p = pieces[a];
        const Piece& q = pieces[b];
        const double dy = p.y1 - p.y0, dz = p.z1 - p.z0, ey = q.y1 - q.y0, ez = q.z1 - q.z0;
        const double denom = dy * ez - dz * ey;
        const double len = std::hypot(dy, dz) * std::hypot(ey, ez);
        INFO("angle " << angleDeg << " column " << i << " patches " << p.patch << ", " << q.patch);
        if (std::fabs(denom) > 1e-9 * len) {
          const double s = ((q.y0 - p.y0) * ez - (q.z0 - p.z0) * ey) / denom;
          const double t = ((q.y0 - p.y0) * dz - (q.z0 - p.z0) * dy) / denom;
          const bool interiorHit = s > 1e-9 && s < 1 - 1e-9 && t > -1e-9 && t < 1 + 1e-9;
          const bool interiorHitQ = t > 1e-9 && t < 1 - 1e-9 && s > -1e-9 && s < 1 + 1e-9;
          REQUIRE_FALSE((interiorHit || interiorHitQ));
        } else {
          // Parallel: they must not share a stretch of the same line.
          const double off = std::fabs((q.y0 - p.y0) * dz - (q.z0 - p.z0) * dy) / std::hypot(dy, dz);
          if (off < 1e-9) {
            const double l2 = dy * dy + dz * dz;
            const double s0 = ((q.y0 - p.y0) * dy + (q.z0 - p.z0) * dz) / l2;
            const double s1 = ((q.y1 - p.y0) * dy + (q.z1 - p.z0) * dz) / l2;
            REQUIRE((std::fmax(s0, s1) <= 1e-9 || std::fmin(s0, s1) >= 1 - 1e-9));
          }
        }
      }
  }
}

}  // namespace

TEST_CASE("parallel frames follow u = y - z and are recognised back", "[plan]") {
  const PlaneFrame v = parallelFrame({Orientation::V, 12});
  const Point3 pv = v.map({3, 5});
  CHECK(pv.x == 3);
  CHECK(pv.y == 17);
  CHECK(pv.z == 12);
  CHECK(pv.y - pv.z == 5);
  const PlaneFrame h = parallelFrame({Orientation::H, 7});
  const Point3 ph = h.map({3, -4});
  CHECK(ph.y == 7);
  CHECK(ph.z == 11);
  CHECK(ph.y - ph.z == -4);
  // Printed sides: the back faces the viewer (+z), the floor faces up (+y).
  CHECK(parallelFrame({Orientation::V, 0}).printedNormal().z == 1);
  CHECK(parallelFrame({Orientation::H, 0}).printedNormal().y == 1);
  const auto back = parallelPlaneOf(v);
  REQUIRE(back);
  CHECK(back->orientation == Orientation::V);
  CHECK(back->offsetMm == 12);
  CHECK(parallelPlaneOf(h)->orientation == Orientation::H);
  PlaneFrame shifted = v;
  shifted.originMm.x = 1;
  CHECK_FALSE(parallelPlaneOf(shifted));
  PlaneFrame tilted = h;
  tilted.uAxis = {0, 0.6, -0.8};
  CHECK_FALSE(parallelPlaneOf(tilted));
}

TEST_CASE("grid extraction of the box: polygons, fold runs, merged cuts", "[plan]") {
  const ArtPlan art = boxPlan();
  REQUIRE(art.plan.isOk());
  const Plan& plan = art.plan.value();
  CHECK(plan.widthMm == 60);
  CHECK(plan.backHeightMm == 40);
  CHECK(plan.floorDepthMm == 40);
  CHECK(ringAreaMm2(plan.sheet) == 60 * 80);
  REQUIRE(plan.patches.size() == 4);
  CHECK(polygonAreaMm2(patchById(plan, 2).polygon) == 30 * 15);
  CHECK(polygonAreaMm2(patchById(plan, 3).polygon) == 30 * 20);
  CHECK(patchById(plan, 2).polygon.outer.size() == 4);
  double total = 0;
  for (const Patch& p : plan.patches) {
    CHECK(ringAreaMm2(p.polygon.outer) > 0);
    CHECK(p.polygon.holes.empty());
    total += polygonAreaMm2(p.polygon);
  }
  CHECK(total == 60 * 80);
  // Back with a notch: 8 corners.
  CHECK(patchById(plan, 0).polygon.outer.size() == 8);
  // Central fold on both sides of the box, and three box folds.
  REQUIRE(plan.folds.size() == 5);
  int central = 0;
  for (const Fold& f : plan.folds) {
    CHECK(f.a.u == f.b.u);
    if (f.a.u == 0) {
      ++central;
      CHECK(f.patchA == 0);
      CHECK(f.patchB == 1);
      CHECK(f.kind == FoldKind::Valley);
      CHECK(f.b.x - f.a.x == 15);
    }
  }
  CHECK(central == 2);
  // The sides of the box: one cut each, from u = 20 down to u = -15.
  REQUIRE(plan.cuts.size() == 2);
  for (const Cut& c : plan.cuts) {
    REQUIRE(c.points.size() == 2);
    CHECK(c.points[0].x == c.points[1].x);
    CHECK(std::fabs(c.points[0].u - c.points[1].u) == 35);
  }
  CHECK(plan.cuts[0].points[0].x == 15);
  CHECK(plan.cuts[1].points[0].x == 45);
}

TEST_CASE("grid extraction: holes, inconsistent rows and bad grids", "[plan]") {
  // A window cut out of the back, and an H patch whose front meets F at an inconsistent row.
  const ArtPlan art = artPlan({"BBBBBBBB", "B..BBBBB", "B..BBBBB", "BBBBBBBB", "BBBBhhhB", "FFFFFFFF",
                               "FFFFFFFF", "FFFFFFFF", "FFFFFFFF", "FFFFFFFF"},
                              5, 25, {{'B', backPatch()}, {'F', floorPatch()}, {'h', hPatch(2, 5)}});
  REQUIRE(art.plan.isOk());
  const Plan& plan = art.plan.value();
  REQUIRE(plan.holes.size() == 1);
  CHECK(polygonAreaMm2(plan.holes[0]) == 100);
  const Patch& back = patchById(plan, 0);
  REQUIRE(back.polygon.holes.size() == 1);
  CHECK(ringAreaMm2(back.polygon.holes[0]) == -100);
  // h = H(5) in rows u in [0, 5]: B above at u = 5 is consistent (5 - 0 = 5): a valley. Its
  // front edge meets F at u = 0, H over H: a cut.
  int hFolds = 0;
  for (const Fold& f : plan.folds)
    if (f.patchA == 2 || f.patchB == 2) {
      ++hFolds;
      CHECK(f.a.u == 5);
      CHECK(f.kind == FoldKind::Valley);
    }
  CHECK(hFolds == 1);
  // Cuts: the window (4 sides, the two horizontal ones and two vertical), the H patch's front
  // edge and its two sides.
  CHECK(plan.cuts.size() == 7);
  const auto report = checkFoldability(plan);
  REQUIRE(report.isOk());
  CHECK(report.value().count(ViolationKind::NotOnBackFloorPath) == 1);
  CHECK(report.value().violations.size() == 1);

  LabelGrid grid = art.grid;
  auto patches = art.patches;
  CHECK(planFromGrid(grid, patches).isOk());
  grid.labels[0] = 9;
  CHECK(planFromGrid(grid, patches).status().code() == ErrorCode::InvalidArgument);
  grid = art.grid;
  grid.labels.pop_back();
  CHECK(planFromGrid(grid, patches).status().code() == ErrorCode::InvalidArgument);
  grid = art.grid;
  grid.uTopMm = 0;
  CHECK(planFromGrid(grid, patches).status().code() == ErrorCode::InvalidArgument);
  // The H patch split in two: not 4-connected.
  grid = art.grid;
  grid.labels[size_t(4 * grid.columns + 5)] = 0;
  CHECK(planFromGrid(grid, patches).status().code() == ErrorCode::InvalidArgument);
  patches.push_back(vPatch(7, 3));
  CHECK(planFromGrid(art.grid, patches).status().code() == ErrorCode::InvalidArgument);
}

TEST_CASE("a patch touching itself at a corner stays one polygon", "[plan]") {
  // p wraps a one-cell hole that meets the back only at the corner (15, 5).
  const ArtPlan art = artPlan({"BBBBBB", "BpppBB", "Bp.pBB", "BppBBB", "FFFFFF", "FFFFFF", "FFFFFF", "FFFFFF"},
                              5, 20, {{'B', backPatch()}, {'F', floorPatch()}, {'p', vPatch(2, 0)}});
  REQUIRE(art.plan.isOk());
  const Plan& plan = art.plan.value();
  CHECK(polygonAreaMm2(patchById(plan, 2).polygon) == 7 * 25);
  REQUIRE(plan.holes.size() == 1);
  CHECK(polygonAreaMm2(plan.holes[0]) == 25);
  const auto report = checkFoldability(plan);
  REQUIRE(report.isOk());
  for (const Violation& v : report.value().violations) INFO(v.message);
  CHECK(report.value().count(ViolationKind::Overlap) == 0);
  CHECK(report.value().count(ViolationKind::Uncovered) == 0);
  CHECK(report.value().count(ViolationKind::MissingCut) == 0);
}

TEST_CASE("poses in closed form: identity at 90, the plan at 180, the back plane at 0", "[plan]") {
  const Plan plan = boxPlan().plan.value();
  const PlanPoint roofPoint{30, 10};   // on the roof: (30, 20, 10) standing
  const PlanPoint frontPoint{30, -5};  // on the wall: (30, 10, 15)
  auto at90 = pointAt(plan, 2, roofPoint, 90);
  REQUIRE(at90.isOk());
  CHECK(at90.value().y == Approx(20));
  CHECK(at90.value().z == Approx(10));
  for (const auto& [id, p] : {std::pair{2, roofPoint}, std::pair{3, frontPoint}}) {
    auto flat = pointAt(plan, id, p, 180);
    REQUIRE(flat.isOk());
    CHECK(flat.value().x == Approx(p.x));
    CHECK(flat.value().y == Approx(p.u));
    CHECK(flat.value().z == Approx(0).margin(1e-12));
    auto closed = pointAt(plan, id, p, 0);
    REQUIRE(closed.isOk());
    CHECK(closed.value().z == Approx(0).margin(1e-12));
    CHECK(closed.value().y <= 40);  // V5: inside the page when closed
  }
  // The floor turns with the angle; the back never moves.
  auto floor45 = pointAt(plan, 1, {10, -20}, 45);
  REQUIRE(floor45.isOk());
  CHECK(floor45.value().y == Approx(20 * std::cos(kPi / 4)));
  CHECK(floor45.value().z == Approx(20 * std::sin(kPi / 4)));
  auto back45 = pointAt(plan, 0, {10, 30}, 45);
  CHECK(back45.value().y == 30);
  CHECK(back45.value().z == 0);

  CHECK(poseAt(plan, -1).status().code() == ErrorCode::InvalidArgument);
  CHECK(poseAt(plan, 181).status().code() == ErrorCode::InvalidArgument);
  CHECK(poseAt(plan, NAN).status().code() == ErrorCode::InvalidArgument);
  CHECK(pointAt(plan, 42, {0, 0}, 90).status().code() == ErrorCode::InvalidArgument);
  Plan tilted = plan;
  tilted.patches[2].frame.uAxis = {0, 0.6, -0.8};
  // A patch off the V/H planes is placed by its hinges (motion.h, a fit), not by its frame.
  auto refitted = poseAt(tilted, 90);
  REQUIRE(refitted.isOk());
  const PlaneFrame& roof = refitted.value().patches[2].frame;
  const PlaneFrame ideal = plan.patches[2].frame;
  CHECK(std::hypot(roof.uAxis.x - ideal.uAxis.x, roof.uAxis.y - ideal.uAxis.y, roof.uAxis.z - ideal.uAxis.z) < 1e-9);
}

TEST_CASE("fold test: random valid plans keep lengths, hinges and no crossings while opening", "[plan]") {
  std::mt19937 rng(20240611);
  for (int round = 0; round < 12; ++round) {
    INFO("round " << round);
    const ArtPlan art = randomPlan(rng);
    REQUIRE(art.plan.isOk());
    const auto report = checkFoldability(art.plan.value());
    REQUIRE(report.isOk());
    for (const Violation& v : report.value().violations) INFO(v.message);
    REQUIRE(report.value().foldable());
    for (double angle : {10.0, 45.0, 90.0, 135.0, 170.0}) checkPose(art, angle);
  }
}

TEST_CASE("extraction and poses are deterministic", "[plan]") {
  const ArtPlan a = staircasePlan(1), b = staircasePlan(1);
  REQUIRE(a.plan.isOk());
  const Plan& p = a.plan.value();
  const Plan& q = b.plan.value();
  REQUIRE(p.folds.size() == q.folds.size());
  for (size_t i = 0; i < p.folds.size(); ++i) {
    CHECK(p.folds[i].a.x == q.folds[i].a.x);
    CHECK(p.folds[i].a.u == q.folds[i].a.u);
    CHECK(p.folds[i].patchA == q.folds[i].patchA);
  }
  REQUIRE(p.cuts.size() == q.cuts.size());
  const auto poseP = poseAt(p, 70), poseQ = poseAt(q, 70);
  for (size_t i = 0; i < p.patches.size(); ++i)
    CHECK(poseP.value().patches[i].frame.originMm.y == poseQ.value().patches[i].frame.originMm.y);
}
