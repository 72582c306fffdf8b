#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <random>
#include <string>
#include <utility>

#include "popcard/checks.h"
#include "popcard/design.h"
#include "popcard/motion.h"
#include "design/parallel/design_stages.h"
#include "plan_geometry.h"
#include "popcard/segment.h"
#include "support/card_models.h"
#include "support/files.h"

using namespace popcard;

namespace {

// A coarse pitch keeps the suite fast under sanitizers; the method is pitch-independent.
constexpr double kPitchMm = 1;

// A shared model's 45-degree maps on the card at pitchMm, and their segmentation.
struct Rendered {
  Maps45 maps;
  Segmentation segments;
};
Rendered renderedOk(const std::string& file, double pitchMm = kPitchMm, const Card& card = {},
                    const PlacementOptions& placement = {}) {
  MapOptions mapOptions;
  mapOptions.pitchMm = pitchMm;
  auto maps = render45(test::placeSharedModel(file, card, placement), card, mapOptions);
  REQUIRE(maps.isOk());
  auto segments = segment(maps.value());
  REQUIRE(segments.isOk());
  return {std::move(maps).value(), std::move(segments).value()};
}

// The design of maps already rendered (by renderedOk on `card`), which must succeed.
Design designOk(const Rendered& rendered, const DesignOptions& options = {}, const Card& card = {}) {
  auto design = designParallel(rendered.maps, rendered.segments, card, options);
  INFO(design.status().message());
  REQUIRE(design.isOk());
  return std::move(design).value();
}

Design designOk(const std::string& file, const PlacementOptions& placement = {}, const DesignOptions& options = {},
                const Card& card = {}) {
  INFO(file);
  return designOk(renderedOk(file, kPitchMm, card, placement), options, card);
}

double distance(Point3 a, Point3 b) { return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z)); }

// The exact checks, run here independently of the designer's own verdict.
void requireValid(const Design& d, const DesignOptions& options = {}) {
  CHECK(d.report.foldable);
  CHECK(d.report.stable);
  CheckOptions checks;
  checks.minHingeLengthMm = options.minFoldLengthMm;
  auto fold = checkFoldability(d.plan, checks);
  REQUIRE(fold.isOk());
  for (const Violation& v : fold.value().violations) INFO(violationKindName(v.kind) << ": " << v.message);
  CHECK(fold.value().foldable());
  auto stab = checkStability(d.plan, checks);
  REQUIRE(stab.isOk());
  CHECK(stab.value().stable);
  CHECK(stab.value().degreesOfFreedom == 0);
}

// Folds run along x; at every opening angle each fold's endpoints are one point on both of its
// patches, and every patch moves rigidly (its frame stays orthonormal).
void requireFoldsJoined(const Plan& plan) {
  for (const Fold& f : plan.folds) CHECK(f.a.u == f.b.u);
  for (double angle : {10.0, 45.0, 90.0, 135.0, 170.0}) {
    auto pose = poseAt(plan, angle);
    REQUIRE(pose.isOk());
    for (const PatchPose& pp : pose.value().patches) {
      const Point3 x = pp.frame.xAxis, u = pp.frame.uAxis;
      CHECK(std::fabs(x.x * x.x + x.y * x.y + x.z * x.z - 1) < 1e-9);
      CHECK(std::fabs(u.x * u.x + u.y * u.y + u.z * u.z - 1) < 1e-9);
      CHECK(std::fabs(x.x * u.x + x.y * u.y + x.z * u.z) < 1e-9);
    }
    for (const Fold& f : plan.folds)
      for (PlanPoint end : {f.a, f.b}) {
        auto a = pointAt(plan, f.patchA, end, angle), b = pointAt(plan, f.patchB, end, angle);
        REQUIRE(a.isOk());
        REQUIRE(b.isOk());
        CHECK(distance(a.value(), b.value()) < 1e-6);
      }
  }
}

std::optional<ParallelPlane> planeOf(const Patch& p) { return parallelPlaneOf(p.frame); }

}  // namespace

TEST_CASE("every shared model becomes a foldable, stable design whose folds stay joined", "[design]") {
  for (const auto& model : test::sharedModels()) {
    INFO(model.file);
    const Design d = designOk(model.file);
    requireValid(d);
    requireFoldsJoined(d.plan);
    CHECK(d.report.patchCount == d.plan.patches.size());
    CHECK(d.report.patchCount > 2);
    CHECK(d.report.foldCount == d.plan.folds.size());
    CHECK(d.report.cutCount == d.plan.cuts.size());
    CHECK(d.report.narrowestPatchMm > 0);
    CHECK(d.report.shortestFoldMm > 0);
    CHECK(d.report.totalFoldLengthMm > 0);
  }
}

// The staircase steps down the house's roof. (Under Auto at 1 mm the box card wins instead: one
// roof H and no steps score 202 against 206, mostly by a 45-degree contour difference of 30 %
// against 40 %; at the default 0.5 mm Auto keeps the steps, 211 against 218.)
TEST_CASE("the house keeps its roof and front wall", "[design]") {
  const PlacedMesh placed = test::placeSharedModel("house.glb");
  // The front wall stands on the floor: its depth is the largest z of a vertex at y = 0 (the
  // roof's eaves reach further forward). The roof spans the upper part of the house.
  double frontMm = 0;
  for (size_t v = 0; v < placed.positions.size(); v += 3)
    if (placed.positions[v + 1] < 1e-6) frontMm = std::max(frontMm, placed.positions[v + 2]);
  const double topMm = placed.boundsMaxMm[1];
  REQUIRE(frontMm > 10);
  const auto check = [&](const Design& d) {
    requireValid(d);
    size_t roofHs = 0;
    bool frontWall = false;
    for (const Patch& p : d.plan.patches) {
      if (p.role != PatchRole::Structure) continue;
      const auto plane = planeOf(p);
      REQUIRE(plane);
      const double area = polygonAreaMm2(p.polygon);
      if (plane->orientation == Orientation::H && plane->offsetMm > 0.5 * topMm && area > 100) ++roofHs;
      if (plane->orientation == Orientation::V && std::fabs(plane->offsetMm - frontMm) <= 2 && area > 500)
        frontWall = true;
    }
    CHECK(roofHs >= 2);
    CHECK(frontWall);
  };
  DesignOptions stairs;
  stairs.construction = Construction::Staircase;
  check(designOk("house.glb", {}, stairs));
  auto atDefaultPitch = designFromMesh(test::loadSharedModel("house.glb"), Card{}, {});
  REQUIRE(atDefaultPitch.isOk());
  check(atDefaultPitch.value());
}

// Under Auto the designer keeps whichever of four cards the report's metrics score lowest (the
// sum of the percent differences with the front contour twice, twice the share of features not
// shown, plus half a point per cut): each construction fitted with the default costs and again
// surface first (its own surface-miss cost and front weight). The duck becomes boxes and the
// stairs stay steps. A box card needs no supports.
// The score by which Auto chooses weighs what design.h says: each percent difference once, the
// front contour and the features not shown twice, half a point per cut; a card that shows its
// model exactly without a cut scores 0. Checked on the duck's staircase card, term by term.
TEST_CASE("mismatchScore weighs the metrics as design.h says", "[design]") {
  DesignOptions stairs;
  stairs.construction = Construction::Staircase;
  const DesignReport card = designOk(renderedOk("assimp/duck.glb", 1), stairs).report;
  DesignReport perfect = card;
  perfect.fidelity = FidelityReport{};
  perfect.featuresShownPercent = 100;
  CHECK(mismatchScore(perfect) == 0);
  const auto with = [&perfect](auto change) {
    DesignReport r = perfect;
    change(r);
    return mismatchScore(r);
  };
  CHECK(with([](DesignReport& r) { r.fidelity.volumeDifferencePercent = 10; }) == 10);
  CHECK(with([](DesignReport& r) { r.fidelity.surfaceDifferencePercent = 10; }) == 10);
  CHECK(with([](DesignReport& r) { r.fidelity.contourDifference45Percent = 10; }) == 10);
  CHECK(with([](DesignReport& r) { r.fidelity.contourDifferenceFrontPercent = 10; }) == 20);
  CHECK(with([](DesignReport& r) { r.featuresShownPercent = 90; }) == 20);
  CHECK(with([](DesignReport& r) { r.fidelity.cutCount = 4; }) == 2);
  // The mean depth error and the silhouettes are not part of it.
  CHECK(with([](DesignReport& r) { r.fidelity.meanDepthErrorMm = 5; }) == 0);
  const FidelityReport& f = card.fidelity;
  CHECK(mismatchScore(card) == Approx(f.volumeDifferencePercent + f.surfaceDifferencePercent +
                                      2 * f.contourDifferenceFrontPercent + f.contourDifference45Percent +
                                      2 * (100 - card.featuresShownPercent) + 0.5 * double(f.cutCount)));
  CHECK(mismatchScore(card) > 0);
}

TEST_CASE("Auto keeps the card that gets least wrong", "[design]") {
  const auto score = [](const Design& d) {
    CHECK(d.report.featuresShownPercent >= 0);
    CHECK(d.report.featuresShownPercent <= 100);
    return mismatchScore(d.report);
  };
  const DesignOptions defaults;
  const DesignTuning& tuned = defaults.tuning;
  REQUIRE(tuned.surfaceFirstMissCostMm != tuned.surfaceMissCostMm);
  std::vector<DesignOptions> fits;  // in the order ties are kept
  for (const Construction construction : {Construction::Staircase, Construction::Box})
    for (const bool surfaceFirst : {false, true}) {
      DesignOptions fit;
      fit.construction = construction;
      if (surfaceFirst) {
        fit.tuning.surfaceMissCostMm = tuned.surfaceFirstMissCostMm;
        fit.tuning.frontWeight = tuned.surfaceFirstFrontWeight;
      }
      fits.push_back(fit);
    }
  for (const auto& [file, expected] : {std::pair{"assimp/duck.glb", Construction::Box},
                                       std::pair{"stairs.glb", Construction::Staircase}}) {
    INFO(file);
    const Rendered model = renderedOk(file);  // one render for all six designs
    std::vector<Design> cards;
    size_t best = 0;
    for (const DesignOptions& fit : fits) {
      cards.push_back(designOk(model, fit));
      const Design& card = cards.back();
      requireValid(card);
      CHECK(card.report.construction == fit.construction);
      CHECK(card.report.surfaceMissCostMm == fit.tuning.surfaceMissCostMm);
      CHECK(card.report.frontWeight == fit.tuning.frontWeight);
      if (fit.construction == Construction::Box)
        CHECK(card.report.legCount + card.report.beamCount + card.report.fallbackStripCount == 0);
      if (score(card) < score(cards[best])) best = cards.size() - 1;
    }
    const Design chosen = designOk(model);
    const Design& same = cards[best];
    CHECK(chosen.report.construction == expected);
    requireValid(chosen);
    CHECK(score(chosen) <= score(same));
    // The duck's card is the per-segment one (segment_slice.cpp), which none of the four fits
    // above makes: it scores better than all of them.
    CHECK(chosen.report.segmentSliced == (file == std::string("assimp/duck.glb")));
    if (chosen.report.segmentSliced) continue;
    CHECK(chosen.report.construction == same.report.construction);
    CHECK(chosen.report.surfaceMissCostMm == same.report.surfaceMissCostMm);
    CHECK(chosen.report.frontWeight == same.report.frontWeight);
    CHECK(chosen.report.fidelity.surfaceDifferencePercent == same.report.fidelity.surfaceDifferencePercent);
    CHECK(chosen.plan.patches.size() == same.plan.patches.size());
    CHECK(chosen.report.totalCutLengthMm == same.report.totalCutLengthMm);
    // Without the second fit, Auto chooses between the two default ones.
    DesignOptions once;
    once.tuning.surfaceFirstMissCostMm = 0;
    const Design two = designOk(model, once);
    const Design& better = score(cards[2]) < score(cards[0]) ? cards[2] : cards[0];
    CHECK(two.report.construction == better.report.construction);
    CHECK(two.report.surfaceMissCostMm == tuned.surfaceMissCostMm);
    CHECK(two.report.frontWeight == tuned.frontWeight);
    CHECK(score(chosen) <= score(two));
  }
}

TEST_CASE("the stairs keep several steps", "[design]") {
  const Design d = designOk("stairs.glb");
  requireValid(d);
  size_t vs = 0, hs = 0;
  for (const Patch& p : d.plan.patches) {
    if (p.role != PatchRole::Structure || polygonAreaMm2(p.polygon) < 100) continue;
    (planeOf(p)->orientation == Orientation::V ? vs : hs) += 1;
  }
  CHECK(vs >= 3);
  CHECK(hs >= 3);
}

// A sphere's silhouette cells graze the view, and the segmentation leaves specks of a cell or
// two there. No patch can be smaller than w_min squared, so the report counts such specks
// instead of listing each as a part left out, and lists every larger segment it shows badly.
TEST_CASE("segments smaller than any patch are counted as specks, larger ones listed", "[design]") {
  const Card card;
  const Rendered sphere = renderedOk("sphere.glb");
  const DesignOptions options;
  const Design design = designOk(sphere, options, card);
  const DesignReport& r = design.report;
  const double minWidthMm = std::max(options.minPatchWidthMm, options.minFoldLengthMm);
  const double minAreaMm2 = minWidthMm * minWidthMm;
  const double cellMm2 = kPitchMm * kPitchMm;
  CHECK(r.specksNotShown > 10);
  CHECK(r.specksNotShownMm2 >= cellMm2 * double(r.specksNotShown));
  CHECK(r.specksNotShownMm2 < minAreaMm2 * double(r.specksNotShown));
  size_t listed = 0;
  for (const DesignChange& c : r.changes) {
    if (c.segmentId < 0) continue;
    ++listed;
    INFO("segment " << c.segmentId << ": " << c.reason);
    CHECK(double(sphere.segments.segments[size_t(c.segmentId)].cellCount) * cellMm2 >= minAreaMm2);
  }
  CHECK(listed > 0);  // the body, flattened, at least
}

TEST_CASE("the torus keeps its hole and supports are reported", "[design]") {
  const Design d = designOk("torus.glb");
  requireValid(d);
  CHECK(d.report.holeCount > 0);
  CHECK(!d.plan.holes.empty());
  double holeAreaMm2 = 0;
  for (const PlanPolygon& h : d.plan.holes) holeAreaMm2 += polygonAreaMm2(h);
  CHECK(holeAreaMm2 > 200);  // the torus' opening is ~30 x 20 mm on the default card
  size_t legs = 0, beams = 0, holes = 0;
  for (const DesignChange& c : d.report.changes) {
    legs += c.kind == DesignChange::Kind::Leg;
    beams += c.kind == DesignChange::Kind::Beam;
    holes += c.kind == DesignChange::Kind::Hole;
    CHECK(c.xMinMm < c.xMaxMm);
    CHECK(!c.reason.empty());
  }
  CHECK(legs == d.report.legCount);
  CHECK(beams == d.report.beamCount);
  CHECK(holes == d.report.holeCount);
}

TEST_CASE("the torus' hole outlines follow the model's contours, not the cell grid", "[design]") {
  MapOptions mapOptions;
  mapOptions.pitchMm = kPitchMm;
  const Card card;
  auto maps = render45(test::placeSharedModel("torus.glb", card), card, mapOptions);
  REQUIRE(maps.isOk());
  // The staircase card: its V patch spans the whole opening (the box card's strips cut it in
  // narrow pieces, mostly along strip sides).
  DesignOptions stairs;
  stairs.construction = Construction::Staircase;
  const Design d = designOk("torus.glb", {}, stairs);
  requireValid(d);
  REQUIRE(!d.plan.holes.empty());
  // Distance from a plan point to the nearest vector contour.
  const auto toContour = [&](PlanPoint p) {
    double best = HUGE_VAL;
    for (const PlanPolyline& line : maps.value().contours)
      for (size_t k = 2; k + 1 < line.points.size(); k += 2) {
        const double ax = line.points[k - 2], au = line.points[k - 1], bx = line.points[k], bu = line.points[k + 1];
        const double dx = bx - ax, du = bu - au, len2 = dx * dx + du * du;
        const double t = len2 > 0 ? std::clamp(((p.x - ax) * dx + (p.u - au) * du) / len2, 0.0, 1.0) : 0;
        best = std::min(best, std::hypot(p.x - ax - t * dx, p.u - au - t * du));
      }
    return best;
  };
  // Points every tenth of a pitch along the rings: how far each is from the contours.
  size_t slanted = 0, edges = 0, samples = 0, nearContour = 0;
  double nearest = HUGE_VAL;
  for (const PlanPolygon& hole : d.plan.holes) {
    const PlanRing& ring = hole.outer;
    for (size_t k = 0; k < ring.size(); ++k) {
      const PlanPoint a = ring[k], b = ring[(k + 1) % ring.size()];
      slanted += a.x != b.x && a.u != b.u;
      ++edges;
      const int steps = std::max(1, int(std::hypot(b.x - a.x, b.u - a.u) / (0.1 * kPitchMm)));
      for (int s = 0; s < steps; ++s) {
        const double t = double(s) / steps, distance = toContour({a.x + t * (b.x - a.x), a.u + t * (b.u - a.u)});
        ++samples;
        nearContour += distance <= 2 * kPitchMm;
        nearest = std::min(nearest, distance);
      }
    }
  }
  // A staircase has no slanted edge. Most of the outline keeps within the contour metrics'
  // 2-pixel match radius of the contour (59 % at 1 mm), and its edges cross it. The rest of a
  // ring is where the opening ends in the front view (a V is only cut where the front also
  // sees through), which no 45-degree contour marks; those stretches are simplified to slanted
  // cuts as well.
  CHECK(slanted * 2 > edges);
  CHECK(nearContour * 2 > samples);
  CHECK(nearest < 1e-3);
  // The hole's cuts are its ring's edges, and the cut count is what the report says.
  CHECK(d.report.cutCount == d.plan.cuts.size());
}

namespace {

// Closed boxes {x0, x1, y0, y1, z0, z1} in card mm, as one mesh.
Mesh boxesMesh(const std::vector<std::array<float, 6>>& boxes) {
  std::vector<float> positions;
  std::vector<uint32_t> indices;
  for (const auto& [x0, x1, y0, y1, z0, z1] : boxes) {
    const auto base = uint32_t(positions.size() / 3);
    for (const float z : {z0, z1})
      for (const auto& [x, y] : {std::pair{x0, y0}, std::pair{x1, y0}, std::pair{x1, y1}, std::pair{x0, y1}})
        positions.insert(positions.end(), {x, y, z});
    for (const uint32_t k : {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4, 3, 7, 6, 3, 6, 2, 0, 4, 7, 0, 7, 3, 1, 2, 6, 1, 6, 5})
      indices.push_back(base + k);
  }
  auto mesh = meshFromArrays(positions, indices);
  REQUIRE(mesh.isOk());
  return std::move(mesh).value().mesh;
}

// A house with a cross on its roof: the stem (3 mm wide) stands on the roof, the bar's arms
// float above it; `bar` is the arms' thickness.
Mesh houseWithCross(float bar) {
  return boxesMesh({{110, 170, 0, 30, 0, 20}, {138.5f, 141.5f, 30, 52, 8, 12}, {132, 148, 44 - bar / 2, 44 + bar / 2, 8, 12}});
}

// A fence on the floor, in front of the back: five 3 mm posts 12 mm high and a 3 mm bar on them.
Mesh fence() {
  std::vector<std::array<float, 6>> boxes;
  for (float x = 112; x < 170; x += 12) boxes.push_back({x, x + 3, 0, 12, 22, 25});
  boxes.push_back({112, 163, 12, 15, 22, 25});
  return boxesMesh(boxes);
}

// designFromMesh with the mesh in card mm as it is, at the default pitch.
Design designAsIs(const Mesh& mesh) {
  DesignFromMeshOptions options;
  options.placement.scale = 1;
  options.placement.offsetXMm = options.placement.offsetYMm = options.placement.offsetZMm = 0;
  auto d = designFromMesh(mesh, Card{}, options);
  INFO(d.status().message());
  REQUIRE(d.isOk());
  return std::move(d).value();
}

// Where the standing card (90 degrees) puts plan point p, on the patch that owns it.
std::optional<Point3> shownAt(const Plan& plan, PlanPoint p) {
  for (const Patch& patch : plan.patches) {
    std::vector<PlanRing> rings{patch.polygon.outer};
    rings.insert(rings.end(), patch.polygon.holes.begin(), patch.polygon.holes.end());
    if (!detail::contain(rings, p).inside) continue;
    auto point = pointAt(plan, patch.id, p, 90);
    REQUIRE(point.isOk());
    return point.value();
  }
  return std::nullopt;
}

}  // namespace

// The bunny's ears are what a viewer looks for first, and no metric of fidelity.h weighs them
// apart from the rest of the model: a box card, which shows the ears as blocks far in front of
// them, scores better on all of them at 0.25 mm. Auto's score counts the share of each
// feature shown (DesignReport::featuresShownPercent), so at the default 0.5 mm and at 0.25 mm
// most of the model's 45-degree cells within 12 mm of its top (the ears and the crown of the
// head) are shown by a patch within G (gapMm) of them: 68 % and 74 % on the staircase cards
// Auto keeps, against 37 % and 36 % on the box cards.
TEST_CASE("the bunny's card at 0.5 and 0.25 mm shows its ears", "[design]") {
  for (const double pitch : {0.5, 0.25}) {
    INFO("pitch " << pitch << " mm");
    const Card card;
    const Rendered bunny = renderedOk("bunny.glb", pitch);
    const Design design = designOk(bunny, {}, card);
    const Maps45& m = bunny.maps;
    double top = -HUGE_VAL;
    for (int j = 0; j < m.rows; ++j)
      for (int i = 0; i < m.columns; ++i)
        if (m.triangle[size_t(j) * size_t(m.columns) + size_t(i)] >= 0)
          top = std::max(top, m.cellU(j) + m.depthMm[size_t(j) * size_t(m.columns) + size_t(i)]);
    size_t band = 0, shown = 0;
    for (int j = 0; j < m.rows; ++j)
      for (int i = 0; i < m.columns; ++i) {
        const size_t c = size_t(j) * size_t(m.columns) + size_t(i);
        const double s = m.depthMm[c];
        if (m.triangle[c] < 0 || m.cellU(j) + s < top - 12) continue;
        ++band;
        const std::optional<Point3> point = shownAt(design.plan, {(i + 0.5) * m.pitchMm, m.cellU(j)});
        shown += point && std::fabs(point->z - s) <= DesignOptions{}.gapMm;
      }
    INFO(shown << " of " << band << " cells near the top shown");
    REQUIRE(band > 1000);
    CHECK(shown * 2 > band);
  }
}

// Issue 4: thin features survive when at least the minimum patch width, and are reported when
// not. A descending staircase cannot reach a cross's arms (the roof is behind and below them),
// so they join the stem's V patch, cut free around them. At the default 0.5 mm pitch.
TEST_CASE("a cross on a roof keeps arms of at least w_min and reports thinner ones", "[design]") {
  // The arms' fronts: z = 12, y = 44, so plan u = y - z = 32.
  const PlanPoint leftArm{135, 32}, rightArm{145, 32};
  const Design thick = designAsIs(houseWithCross(3));
  requireValid(thick);
  for (const PlanPoint arm : {leftArm, rightArm}) {
    INFO("arm at x = " << arm.x);
    const std::optional<Point3> shown = shownAt(thick.plan, arm);
    REQUIRE(shown);
    CHECK(std::fabs(shown->y - 44) < 0.01);
    CHECK(std::fabs(shown->z - 12) < 0.01);
  }
  const Design thin = designAsIs(houseWithCross(1));
  requireValid(thin);
  for (const PlanPoint arm : {leftArm, rightArm}) {
    INFO("arm at x = " << arm.x);
    const std::optional<Point3> shown = shownAt(thin.plan, arm);
    REQUIRE(shown);
    CHECK(shown->z < 1);  // the back shows there
    CHECK(std::any_of(thin.report.changes.begin(), thin.report.changes.end(), [&](const DesignChange& c) {
      return c.kind == DesignChange::Kind::Dropped && c.xMinMm <= arm.x && c.xMaxMm >= arm.x &&
             c.reason.find("thinner than the minimum patch width") != std::string::npos;
    }));
  }
}

// A railing: the bar between the posts floats above the floor, and the floor between it and
// the central fold would hang from that fold alone once the bar joins the posts' V; the model
// shows the floor there, so it is cut out.
TEST_CASE("a fence's bar joins its posts and the floor it walls off is cut out", "[design]") {
  const Design d = designAsIs(fence());
  requireValid(d);
  for (const double x : {119.0, 131.0, 143.0, 155.0}) {  // between the posts
    INFO("bar at x = " << x);
    const std::optional<Point3> shown = shownAt(d.plan, {x, 13.5 - 25});  // its front's middle
    REQUIRE(shown);
    CHECK(std::fabs(shown->y - 13.5) < 0.01);
    CHECK(std::fabs(shown->z - 25) < 0.01);
  }
  CHECK(std::count_if(d.report.changes.begin(), d.report.changes.end(), [](const DesignChange& c) {
          return c.kind == DesignChange::Kind::Hole && c.reason.find("walls it off") != std::string::npos;
        }) == 4);
}

// Openings (spec 3.5). A window frame 6 mm thick, 10 mm in front of the back: through it the
// 45-degree view sees the back, enclosed by the frame, so the opening is cut out. A slab as
// thick floating 20 mm above the floor stands on a wall down to the floor; the wall under the
// slab covers what the model leaves open, so its middle is cut out too, leaving legs. Under
// the torus' flanks the walls cover too little to pay for the cuts: its one opening is the
// ring's, which its sill's post splits in two.
TEST_CASE("openings: a frame's and a floating slab's are cut, the torus' flanks' are not", "[design]") {
  const auto holesIn = [](const Design& d) {
    return std::count_if(d.report.changes.begin(), d.report.changes.end(),
                         [](const DesignChange& c) { return c.kind == DesignChange::Kind::Hole; });
  };
  // On a V patch at z = 16, plan u = y - 16.
  const auto onFace = [](const Design& d, double x, double y) {
    const std::optional<Point3> shown = shownAt(d.plan, {x, y - 16});
    return shown && std::fabs(shown->y - y) < 0.01 && std::fabs(shown->z - 16) < 0.01;
  };
  const Design framed = designAsIs(
      boxesMesh({{110, 116, 0, 40, 10, 16}, {144, 150, 0, 40, 10, 16}, {110, 150, 34, 40, 10, 16}, {110, 150, 0, 6, 10, 16}}));
  requireValid(framed);
  CHECK(!shownAt(framed.plan, {130, 20 - 16}));  // the opening's middle
  CHECK(onFace(framed, 113, 20));                // a post
  CHECK(holesIn(framed) == 1);
  const Design slab = designAsIs(boxesMesh({{110, 150, 20, 30, 10, 16}}));
  requireValid(slab);
  CHECK(onFace(slab, 130, 25));                // the slab
  CHECK(!shownAt(slab.plan, {130, 10 - 16}));  // under it
  CHECK(onFace(slab, 111, 10));                // a leg, w_min wide
  CHECK(holesIn(slab) == 1);
  const Design torus = designOk("torus.glb");
  requireValid(torus);
  const PlacedMesh placed = test::placeSharedModel("torus.glb");
  REQUIRE(torus.plan.holes.size() == 2);
  CHECK(holesIn(torus) == 1);
  // The ring's opening spans the middle of the ring's width; the flanks are within 15 mm of
  // its sides.
  for (const PlanPolygon& hole : torus.plan.holes)
    for (const PlanPoint& p : hole.outer) {
      CHECK(p.x > placed.boundsMinMm[0] + 15);
      CHECK(p.x < placed.boundsMaxMm[0] - 15);
    }
}

// Issue 27: a colonnade of six free columns, 5 mm square, on a step under a slab roof. Between
// the columns the 45-degree view sees the back (above the step) and the step's top (below): each
// gap must be open on the card, the back showing through an opening from the roof's underside
// down to the step, and the step's top shown in the gap by the step's own H, not hidden behind a
// wall in the columns' plane.
TEST_CASE("a colonnade shows every gap between its columns open down to the step", "[design]") {
  std::vector<std::array<float, 6>> boxes{{100, 174, 0, 4, 0, 36}, {100, 174, 52, 58, 0, 30}};
  for (float x = 102; x < 170; x += 13) boxes.push_back({x, x + 5, 4, 52, 25, 30});
  const Design d = designAsIs(boxesMesh(boxes));
  requireValid(d);
  const auto near = [](const std::optional<Point3>& p, double y, double z) {
    return p && std::fabs(p->y - y) < 0.6 && std::fabs(p->z - z) < 0.6;
  };
  for (int k = 0; k < 6; ++k) {
    const double column = 104.5 + 13 * k;
    INFO("column at x = " << column);
    CHECK(near(shownAt(d.plan, {column, 0}), 30, 30));  // its front, 30 mm up
    if (k == 5) continue;
    const double gap = column + 6.5;
    INFO("gap at x = " << gap);
    // Through the gap the model shows the back for u in (4, 22) (under the roof, whose front
    // bottom edge is at u = 52 - 30) and the step's top (y = 4, z = 4 - u) below.
    for (double u = 5; u <= 21; u += 2) {
      INFO("u = " << u);
      CHECK(!shownAt(d.plan, {gap, u}));
    }
    for (double u = -20; u <= 2; u += 2) {
      INFO("u = " << u);
      CHECK(near(shownAt(d.plan, {gap, u}), 4, 4 - u));
    }
    CHECK(near(shownAt(d.plan, {gap, 25}), 55, 30));  // the roof's front over the gap
  }
  CHECK(d.report.fidelity.contourDifference45Percent < 5);
  CHECK(d.report.fidelity.contourDifferenceFrontPercent < 5);
}

// Issue 27: a colonnade whose columns stand set back on a thin step, as in a portico: the roof's
// front and the step's lie in one plane in front of the columns, so the card's wall in front of
// each gap runs from the roof down to the floor, and no plane of that wall's column shows the
// step's top seen between the columns. Each gap must open from under the roof down to the step's
// front, not only where the back shows through (u 4..22 mm; the step's top shows at u -26..4).
TEST_CASE("a colonnade set back on a thin step opens each gap down to the step's front", "[design]") {
  std::vector<std::array<float, 6>> boxes{{100, 174, 0, 4, 0, 30}, {100, 174, 52, 58, 0, 30}};
  for (float x = 102; x < 170; x += 13) boxes.push_back({x, x + 5, 4, 52, 12, 17});
  const Design d = designAsIs(boxesMesh(boxes));
  requireValid(d);
  for (int k = 0; k < 5; ++k) {
    const double gap = 102 + 13 * k + 9;  // the middle of the gap after column k
    INFO("gap at x = " << gap);
    for (double u = -22; u <= 18; u += 4) {
      INFO("u = " << u);
      CHECK(!shownAt(d.plan, {gap, u}));
    }
    // The step's front below the opening and the roof's front above it stay.
    const std::optional<Point3> step = shownAt(d.plan, {gap, -28});
    CHECK((step && std::fabs(step->z - 30) < 0.6));
    const std::optional<Point3> roof = shownAt(d.plan, {gap, 25});
    CHECK((roof && std::fabs(roof->z - 30) < 0.6));
  }
}

// Issue 27: a rail lower than the minimum patch width (0.5 mm high, 1 mm deep; 1.5 mm in the
// plan) between two posts, 20 mm over the floor, flush with their fronts: too thin for a
// minimum-width square, the rail could not join the posts' plane and was reported dropped.
// Widened across every column it crosses to w_min (2 mm) in the maps the fit reads, it joins
// the posts' V and the card shows it.
TEST_CASE("a rail lower than the minimum patch width is widened across its columns and kept", "[design]") {
  const Design d = designAsIs(boxesMesh({{120, 124, 0, 30, 10, 14}, {150, 154, 0, 30, 10, 14}, {124, 150, 20, 20.5f, 13, 14}}));
  requireValid(d);
  for (const double x : {128.0, 137.0, 146.0}) {
    INFO("x = " << x);
    const std::optional<Point3> shown = shownAt(d.plan, {x, 20.25 - 14});
    CHECK((shown && std::fabs(shown->z - 14) < 0.6 && std::fabs(shown->y - 20.25) < 0.6));
  }
  CHECK(std::none_of(d.report.changes.begin(), d.report.changes.end(), [](const DesignChange& c) {
    return c.kind == DesignChange::Kind::Dropped && c.xMinMm < 150 && c.xMaxMm > 124;
  }));
}

// Per-segment slicing (segment_slice.cpp, thesis Ch. 3): a beak 3 mm wide and 2 mm high
// jutting 1.5 mm out of a block's front is smaller than the segments at whose edges the strip
// fit slices (4 minimum-width squares), and its columns differ from the block's on too few rows
// for a slice of their own, so chooseStrips runs one strip across it, whose median rows are the
// block's. Per segment, each of its faces holds a minimum-width square, and the strips are
// sliced at its edges; its rows aim at its own depth.
TEST_CASE("per-segment slicing gives a small protrusion strips and targets of its own", "[design]") {
  const Card card;
  PlacementOptions asIs;
  asIs.scale = 1;
  asIs.offsetXMm = asIs.offsetYMm = asIs.offsetZMm = 0;
  auto placed = placeOnCard(boxesMesh({{110, 150, 0, 30, 0, 20}, {128, 131, 14, 16, 20, 21.5f}}), card, asIs);
  REQUIRE(placed.isOk());
  MapOptions mapOptions;  // the designer's default pitch, 0.5 mm
  auto maps = render45(placed.value(), card, mapOptions);
  REQUIRE(maps.isOk());
  auto segments = segment(maps.value());
  REQUIRE(segments.isOk());
  const Maps45& m = maps.value();
  const DesignOptions o;
  detail::GridShape shape;
  shape.columns = m.columns;
  shape.rows = m.rows;
  shape.pitchMm = m.pitchMm;
  shape.topRows = int(std::lround(card.backHeightMm / m.pitchMm));
  shape.closedCells = int(std::floor(card.closedLimitMm() / m.pitchMm + 1e-9));
  shape.minWidthCells = int(std::ceil(o.minPatchWidthMm / m.pitchMm - 1e-9));
  detail::SliceSettings settings;
  settings.gapMm = o.gapMm;
  settings.stripGapMm = o.tuning.stripGapMm;
  const auto slicedAt = [](const std::vector<detail::Strip>& strips, int column) {
    return std::any_of(strips.begin(), strips.end(), [column](const detail::Strip& s) { return s.first == column; });
  };
  const int left = 256, right = 262;  // the beak's columns: x 128..131 mm at 0.5 mm
  const std::vector<detail::Strip> byStrip = detail::chooseStrips(m, segments.value(), shape, settings);
  CHECK(!(slicedAt(byStrip, left) && slicedAt(byStrip, right)));
  const std::vector<detail::Strip> bySegment = detail::segmentStrips(m, segments.value(), shape, settings);
  CHECK(slicedAt(bySegment, left));
  CHECK(slicedAt(bySegment, right));
  // The beak's front (z 21.5) at u = 15 - 21.5: its strip aims there.
  const auto targets = detail::segmentTargets(m, segments.value(), shape, bySegment);
  const auto strip = std::find_if(bySegment.begin(), bySegment.end(), [&](const detail::Strip& s) { return s.first == left; });
  REQUIRE(strip != bySegment.end());
  const int row = int((m.uTopMm - (15 - 21.5)) / m.pitchMm);
  CHECK(std::fabs(targets[size_t(strip - bySegment.begin())][size_t(row)] - 21.5) < 0.01);
}

// Issue 27: posts thinner than the minimum patch width (1 and 0.5 mm square, 30 mm high,
// standing on the floor 14 mm in front of the back) beside a block. Each is drawn w_min (2 mm)
// wide, centred on it to within half a pitch, since it collides with nothing there, and the
// report does not list it as dropped. (Without widening, the 0.5 mm post is left out.)
TEST_CASE("thin posts beside a block are widened to the minimum patch width and kept", "[design]") {
  const Design d = designAsIs(boxesMesh({{110, 130, 0, 20, 0, 20}, {150, 151, 0, 30, 14, 15}, {160, 160.5f, 0, 30, 14, 14.5f}}));
  requireValid(d);
  const auto onPost = [&](double x, double y) {
    const std::optional<Point3> shown = shownAt(d.plan, {x, y - 15});
    return shown && std::fabs(shown->y - y) < 0.6 && std::fabs(shown->z - 15) < 0.6;
  };
  // Per post: its middle, the cells within its widened 2 mm, and beyond them.
  struct Post {
    double middle, from, to;
  };
  for (const Post post : {Post{150.5, 149.5, 151.5}, Post{160.25, 159.5, 161.5}}) {
    INFO("post at x = " << post.middle);
    for (const double y : {3.0, 15.0, 27.0}) {
      INFO("y = " << y);
      CHECK(onPost(post.middle, y));
      CHECK(onPost(post.from + 0.1, y));
      CHECK(onPost(post.to - 0.1, y));
      CHECK(!onPost(post.from - 0.6, y));
      CHECK(!onPost(post.to + 0.6, y));
    }
    CHECK(std::none_of(d.report.changes.begin(), d.report.changes.end(), [&](const DesignChange& c) {
      return c.kind == DesignChange::Kind::Dropped && c.xMinMm < post.to && c.xMaxMm > post.from;
    }));
  }
}

// A slab 5 mm thick floating 50 mm up, beside a box on the floor: the fit alone dropped it (the
// wall down to the floor cost more than leaving it out), so its strips are tried again carrying
// it, and that card scores better. The same slab jutting out of the back 70 mm up.
TEST_CASE("a part floating high over the floor or jutting out of the back is carried", "[design]") {
  const auto onFace = [](const Design& d, double x, double y, double z) {
    const std::optional<Point3> shown = shownAt(d.plan, {x, y - z});
    return shown && std::fabs(shown->y - y) < 0.01 && std::fabs(shown->z - z) < 0.01;
  };
  const Design floating = designAsIs(boxesMesh({{110, 130, 0, 20, 0, 20}, {150, 190, 50, 55, 10, 16}}));
  requireValid(floating);
  CHECK(onFace(floating, 120, 10, 20));    // the box
  CHECK(onFace(floating, 170, 52.5, 16));  // the slab's face
  const Design jutting = designAsIs(boxesMesh({{110, 150, 70, 75, 0, 10}}));
  requireValid(jutting);
  CHECK(onFace(jutting, 130, 72.5, 10));
}

TEST_CASE("the design carries the strength analysis of the plan it returns", "[design]") {
  const Card card;
  const Design d = designOk("torus.glb");
  auto again = analyseStrength(d.plan, card.paper, DesignOptions{}.strength);
  REQUIRE(again.isOk());
  const StrengthReport& kept = d.strength;
  CHECK(kept.thresholdMm == again.value().thresholdMm);
  CHECK(kept.weakCount == again.value().weakCount);
  CHECK(kept.worstDeflectionMm == again.value().worstDeflectionMm);
  REQUIRE(kept.patches.size() == again.value().patches.size());
  REQUIRE(kept.patches.size() == d.report.strength.size());
  for (size_t k = 0; k < kept.patches.size(); ++k) {
    CHECK(kept.patches[k].patchId == again.value().patches[k].patchId);
    // Cells outside the patch are NaN in both fields.
    const auto& a = kept.patches[k].deflectionMm;
    const auto& b = again.value().patches[k].deflectionMm;
    REQUIRE(a.size() == b.size());
    for (size_t c = 0; c < a.size(); ++c) CHECK((a[c] == b[c] || (std::isnan(a[c]) && std::isnan(b[c]))));
    CHECK(kept.patches[k].standingMaxMm == d.report.strength[k].standingMaxMm);
  }
}

// The default fits' cards: there each opening is a hole in one V patch (a sill's opening also
// borders its flap and post, next case).
TEST_CASE("holes in a V patch open only where the front view sees the back too", "[design]") {
  const Card card;
  MapOptions mapOptions;
  mapOptions.pitchMm = kPitchMm;
  DesignOptions defaultFits;
  defaultFits.tuning.beatBaselineStripGapMm = 0;
  const double gapMm = defaultFits.gapMm;
  size_t sampled = 0;
  for (const char* file : {"torus.glb", "assimp/teapots.glb", "assimp/spider.glb"}) {
    INFO(file);
    auto maps = render45(test::placeSharedModel(file, card), card, mapOptions);
    REQUIRE(maps.isOk());
    const Maps45& m = maps.value();
    const Design d = designOk(file, {}, defaultFits);
    requireValid(d);
    for (const Patch& patch : d.plan.patches) {
      const std::optional<ParallelPlane> plane = parallelPlaneOf(patch.frame);
      REQUIRE(plane);
      if (plane->orientation != Orientation::V || patch.polygon.holes.empty()) continue;
      // Cell centres well inside a hole (the outline may move a pitch onto a contour), seen
      // from in front at y = u + d.
      for (int k = 0; k < m.frontRows; ++k)
        for (int i = 0; i < m.columns; ++i) {
          const PlanPoint p{m.cellX(i), m.cellU(k) - plane->offsetMm};
          for (const PlanRing& ring : patch.polygon.holes) {
            const detail::Containment c = detail::contain({ring}, p);
            if (!c.inside || c.boundaryDistance < 1.5 * kPitchMm) continue;
            ++sampled;
            CHECK(m.frontDepthMm[size_t(k) * size_t(m.columns) + size_t(i)] <= gapMm);
          }
        }
    }
  }
  CHECK(sampled > 100);
}

// Through the torus' hole the 45-degree view sees the ring's inner bottom, facing up, behind the
// front V under the hole: no staircase column can come back up to it. The card Auto keeps
// folds a flap of that V back into the opening at the inner bottom's height, held by a post
// near the back, and shows more of the surface than the card without it.
TEST_CASE("a sill shows the torus' inner bottom through its opening", "[design]") {
  const Rendered torus = renderedOk("torus.glb", kPitchMm);
  const Design withSill = designOk(torus);
  requireValid(withSill);
  requireFoldsJoined(withSill.plan);
  const auto sill = std::find_if(withSill.report.changes.begin(), withSill.report.changes.end(),
                                 [](const DesignChange& c) { return c.kind == DesignChange::Kind::Sill; });
  REQUIRE(sill != withSill.report.changes.end());
  INFO(sill->reason);
  CHECK(withSill.report.beatsBaseline);
  DesignOptions noSill;
  noSill.tuning.beatBaselineStripGapMm = 0;
  const Design without = designOk(torus, noSill);
  CHECK(std::none_of(without.report.changes.begin(), without.report.changes.end(),
                     [](const DesignChange& c) { return c.kind == DesignChange::Kind::Sill; }));
  CHECK(!without.report.beatsBaseline);
  // Over the sill's columns, the model cells facing up that the card shows within 1 mm.
  const Maps45& m = torus.maps;
  const auto upFacingShown = [&](const Design& d) {
    size_t n = 0;
    for (int i = 0; i < m.columns; ++i)
      for (int j = 0; j < m.rows; ++j) {
        const size_t c = size_t(j) * size_t(m.columns) + size_t(i);
        if (m.cellX(i) < sill->xMinMm || m.cellX(i) > sill->xMaxMm || !m.hitsModel(i, j) || m.normals[3 * c + 1] < 0.94f)
          continue;
        const std::optional<Point3> shown = shownAt(d.plan, {m.cellX(i), m.cellU(j)});
        n += shown && std::fabs(shown->z - double(m.depthMm[c])) <= 1;
      }
    return n;
  };
  CHECK(upFacingShown(withSill) > upFacingShown(without) + 10);
  CHECK(withSill.report.fidelity.surfaceDifferencePercent < without.report.fidelity.surfaceDifferencePercent - 0.5);
}

TEST_CASE("without support rounds the stairs fall back to boxes and stay valid", "[design]") {
  DesignOptions options;
  options.maxSupportRounds = 1;
  const Design d = designOk("stairs.glb", {}, options);
  requireValid(d, options);
  CHECK(d.report.fallbackStripCount > 0);
  const Design full = designOk("stairs.glb");
  CHECK(full.report.fallbackStripCount == 0);
  CHECK(full.report.legCount + full.report.beamCount > 0);
}

TEST_CASE("seeded random placements of every shared model pass both checks", "[design]") {
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> yaw(-180, 180), margin(0.4, 1.0);
  for (const auto& model : test::sharedModels())
    for (int k = 0; k < 2; ++k) {
      PlacementOptions placement;
      placement.yawDeg = yaw(rng);
      placement.fitMargin = margin(rng);
      INFO(model.file << " yaw " << placement.yawDeg << " margin " << placement.fitMargin);
      requireValid(designOk(model.file, placement));
    }
}

TEST_CASE("cards whose back and floor differ get valid designs", "[design]") {
  for (const Card& card : {Card{200, 120, 60, {}}, Card{160, 50, 110, {}}})
    for (const char* file : {"house.glb", "bunny.glb"}) {
      INFO(file << " on " << card.widthMm << " x " << card.backHeightMm << " x " << card.floorDepthMm);
      const Design d = designOk(file, {}, {}, card);
      requireValid(d);
      CHECK(d.plan.backHeightMm == card.backHeightMm);
      CHECK(d.report.patchCount > 2);
    }
}

TEST_CASE("the same input designs the same plan", "[design]") {
  const Design a = designOk("bunny.glb"), b = designOk("bunny.glb");
  REQUIRE(a.plan.patches.size() == b.plan.patches.size());
  for (size_t k = 0; k < a.plan.patches.size(); ++k) {
    const auto &p = a.plan.patches[k], &q = b.plan.patches[k];
    CHECK(p.id == q.id);
    CHECK(planeOf(p)->offsetMm == planeOf(q)->offsetMm);
    REQUIRE(p.polygon.outer.size() == q.polygon.outer.size());
    for (size_t v = 0; v < p.polygon.outer.size(); ++v) {
      CHECK(p.polygon.outer[v].x == q.polygon.outer[v].x);
      CHECK(p.polygon.outer[v].u == q.polygon.outer[v].u);
    }
  }
  CHECK(a.plan.folds.size() == b.plan.folds.size());
  CHECK(a.plan.cuts.size() == b.plan.cuts.size());
  CHECK(a.report.totalCutLengthMm == b.report.totalCutLengthMm);
}

TEST_CASE("coarse settings and strict hinges still give valid designs", "[design]") {
  DesignOptions coarse;
  coarse.tuning.bandCostMm2 = 200;
  coarse.minPatchWidthMm = 5;
  coarse.supportWidthMm = 6;
  requireValid(designOk("torus.glb", {}, coarse), coarse);
  DesignOptions fine;
  fine.tuning.bandCostMm2 = 0;
  fine.tuning.coherenceCostMm = 0;
  fine.minFoldLengthMm = 4;
  requireValid(designOk("stairs.glb", {}, fine), fine);
}

TEST_CASE("every structure patch spans at least the minimum patch width at any width", "[design]") {
  // The staircase DP enters each band w_min rows at once: one row (where a band lands in the row it
  // starts), an odd count and a wide one, for both constructions.
  for (const char* file : {"bunny.glb", "torus.glb", "stairs.glb"})
    for (const double widthMm : {1.0, 3.0, 5.0})
      for (const Construction construction : {Construction::Staircase, Construction::Box}) {
        DesignOptions options;
        options.construction = construction;
        options.minPatchWidthMm = widthMm;
        options.minFoldLengthMm = std::min(options.minFoldLengthMm, widthMm);
        options.supportWidthMm = std::max(options.supportWidthMm, widthMm);
        INFO(file << " at w_min " << widthMm << " mm, " << constructionName(construction));
        const Design d = designOk(file, {}, options);
        requireValid(d, options);
        CHECK(d.report.narrowestPatchMm >= widthMm);
      }
}

TEST_CASE("designFromMesh runs the whole pipeline", "[design]") {
  DesignFromMeshOptions options;
  options.maps.pitchMm = kPitchMm;
  auto d = designFromMesh(test::loadSharedModel("stairs.glb"), Card{}, options);
  REQUIRE(d.isOk());
  requireValid(d.value());
  Card bad;
  bad.widthMm = -1;
  CHECK(designFromMesh(test::loadSharedModel("stairs.glb"), bad, options).status().code() ==
        ErrorCode::InvalidArgument);
}

// Issue 27, the largest placement the card allows (designFromMesh): the auto-fit also places
// the model at 0.95 of the closed card's bound and keeps that card where it gets less wrong.
// The spider's does (its legs gain more than its body loses); the duck's rounded body loses its
// best planes there (the corners of its boxes would stand past the bound), so it stays at 0.9.
TEST_CASE("the auto-fit keeps the larger placement where its card gets less wrong", "[design]") {
  for (const auto& [file, bound] : {std::pair{"assimp/spider.glb", 95.0}, std::pair{"assimp/duck.glb", 90.0}}) {
    INFO(file);
    auto d = designFromMesh(test::loadSharedModel(file), Card{}, {});
    REQUIRE(d.isOk());
    requireValid(d.value());
    CHECK(std::fabs(d.value().report.boundUsedPercent - bound) < 0.01);
    CHECK(d.value().report.beatsBaseline);
  }
}

// glTF-Asset-Generator's Mesh_PrimitiveMode_04 is one square in the plane z = 0, facing +Z. Placed
// touching the back, it lies in the back's plane; turned 90 degrees, it is seen edge-on; tilted,
// its top leans out and it pops up.
TEST_CASE("a flat model against the back or edge-on is refused, saying so; tilted it becomes a card", "[design]") {
  auto square = test::loadFile(test::assimpModelPath("glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_04.gltf"));
  REQUIRE(square.isOk());
  DesignFromMeshOptions options;
  options.maps.pitchMm = kPitchMm;
  auto flat = designFromMesh(square.value().mesh, Card{}, options);
  REQUIRE_FALSE(flat.isOk());
  CHECK(flat.status().code() == ErrorCode::NoTriangles);
  CHECK_THAT(flat.status().message(), Catch::Matchers::Contains("lies flat against the back"));
  options.placement.yawDeg = 90;
  auto edgeOn = designFromMesh(square.value().mesh, Card{}, options);
  CHECK(edgeOn.status().code() == ErrorCode::NoTriangles);
  CHECK_THAT(edgeOn.status().message(), Catch::Matchers::Contains("seen edge-on"));
  options.placement.yawDeg = 0;
  options.placement.tiltDeg = 30;
  auto tilted = designFromMesh(square.value().mesh, Card{}, options);
  REQUIRE(tilted.isOk());
  requireValid(tilted.value());
  CHECK(tilted.value().plan.patches.size() > 2);
}

TEST_CASE("bad options and mismatched inputs are InvalidArgument", "[design]") {
  const Card card;
  const Rendered house = renderedOk("house.glb");
  const auto expectInvalid = [&](const DesignOptions& o, const Card& c, const char* name) {
    auto r = designParallel(house.maps, house.segments, c, o);
    INFO(r.status().message());
    CHECK(r.status().code() == ErrorCode::InvalidArgument);
    CHECK(r.status().message().find(name) != std::string::npos);
  };
  DesignOptions o;
  o.minPatchWidthMm = 0.5;
  expectInvalid(o, card, "minPatchWidthMm");
  o = {};
  o.gapMm = std::nan("");
  expectInvalid(o, card, "gapMm");
  o = {};
  o.supportWidthMm = 1;
  expectInvalid(o, card, "supportWidthMm");
  o = {};
  o.maxSupportRounds = 0;
  expectInvalid(o, card, "maxSupportRounds");
  o = {};
  o.tuning.cutCostMm2 = -1;
  expectInvalid(o, card, "cutCostMm2");
  o = {};
  o.tuning.surfaceFirstMissCostMm = 101;
  expectInvalid(o, card, "surfaceFirstMissCostMm");
  o = {};
  o.tuning.surfaceFirstFrontWeight = -1;
  expectInvalid(o, card, "surfaceFirstFrontWeight");
  o = {};
  o.construction = static_cast<Construction>(7);
  expectInvalid(o, card, "construction");
  Card other = card;
  other.widthMm = 200;
  expectInvalid({}, other, "Maps45");
  Segmentation broken = house.segments;
  broken.segmentOfCell.pop_back();
  auto r = designParallel(house.maps, broken, card);
  CHECK(r.status().code() == ErrorCode::InvalidArgument);
}

// Issue 26, item 11: a model that is its own mirror image across the card's centre gets a card
// that is too. On the Small card (150 x 75 + 75 mm) at the default pitch, every fold and every
// cut corner of the sphere's plan has a mirror image within 1 mm (a cut's corner, on a cut).
// The torus' is not there yet: its mirrored card (a sill with its post in the middle) needs 31
// cuts to the naive card's 30, so Auto keeps the one-sided card that clears the naive bar.
TEST_CASE("mirror-symmetric models give mirror-symmetric cards", "[design]") {
  Card small;
  small.widthMm = 150;
  small.backHeightMm = small.floorDepthMm = 75;
  for (const char* file : {"sphere.glb"}) {
    INFO(file);
    auto designed = designFromMesh(test::loadSharedModel(file), small);
    REQUIRE(designed.isOk());
    const Plan& plan = designed.value().plan;
    requireValid(designed.value());
    constexpr double kToleranceMm = 1;
    const auto mirrored = [&](double x) { return small.widthMm - x; };
    size_t unmatchedFolds = 0, unmatchedCorners = 0, corners = 0;
    for (const Fold& f : plan.folds) {
      const double lo = std::min(f.a.x, f.b.x), hi = std::max(f.a.x, f.b.x);
      unmatchedFolds += std::none_of(plan.folds.begin(), plan.folds.end(), [&](const Fold& g) {
        return std::fabs(g.a.u - f.a.u) <= kToleranceMm &&
               std::fabs(std::min(g.a.x, g.b.x) - mirrored(hi)) <= kToleranceMm &&
               std::fabs(std::max(g.a.x, g.b.x) - mirrored(lo)) <= kToleranceMm;
      });
    }
    // A cut corner's mirror image lies on a cut: the hole outlines, simplified to the fewest
    // edges within 2 pitches of their cells (smooth_holes.cpp), need not have mirrored corners.
    const auto onCut = [&](PlanPoint p) {
      for (const Cut& c : plan.cuts)
        for (size_t k = 1; k < c.points.size(); ++k) {
          const PlanPoint a = c.points[k - 1], b = c.points[k];
          const double dx = b.x - a.x, du = b.u - a.u, len2 = dx * dx + du * du;
          const double t = len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.u - a.u) * du) / len2, 0.0, 1.0) : 0;
          if (std::hypot(p.x - a.x - t * dx, p.u - a.u - t * du) <= kToleranceMm) return true;
        }
      return false;
    };
    for (const Cut& c : plan.cuts)
      for (const PlanPoint& p : c.points) ++corners, unmatchedCorners += !onCut({mirrored(p.x), p.u});
    INFO(unmatchedFolds << " of " << plan.folds.size() << " folds and " << unmatchedCorners << " of " << corners
                        << " cut corners have no mirror image");
    CHECK(unmatchedFolds == 0);
    CHECK(unmatchedCorners == 0);
  }
}
