#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>

#include "popcard/card.h"
#include "popcard/design.h"
#include "popcard/placement.h"
#include "support/card_models.h"
#include "support/files.h"

using namespace popcard;

namespace {

using Vec3 = std::array<double, 3>;

Vec3 vertex(const PlacedMesh& m, size_t v) {
  return {m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]};
}

double surfaceArea(const PlacedMesh& m) {
  double area = 0;
  for (size_t t = 0; t < m.indices.size() / 3; ++t) {
    const Vec3 a = vertex(m, m.indices[3 * t]), b = vertex(m, m.indices[3 * t + 1]),
               c = vertex(m, m.indices[3 * t + 2]);
    const Vec3 ab{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, ac{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const Vec3 n{ab[1] * ac[2] - ab[2] * ac[1], ab[2] * ac[0] - ab[0] * ac[2],
                 ab[0] * ac[1] - ab[1] * ac[0]};
    area += 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  }
  return area;
}

void checkInsideCard(const PlacedMesh& m, const Card& card) {
  for (size_t v = 0; v < m.positions.size() / 3; ++v) {
    const Vec3 p = vertex(m, v);
    REQUIRE(p[0] >= 0);
    REQUIRE(p[0] <= card.widthMm);
    REQUIRE(p[1] >= 0);
    REQUIRE(p[2] >= 0);
  }
}

Status placeStatus(const PlacementOptions& options, const Card& card = {}) {
  static const Mesh house = test::loadSharedModel("house.glb");
  return placeOnCard(house, card, options).status();
}

void requireInvalid(const Status& status, const std::string& name) {
  INFO(status.message());
  CHECK(status.code() == ErrorCode::InvalidArgument);
  CHECK(status.message().find(name) != std::string::npos);
}

}  // namespace

TEST_CASE("paper presets hold the thesis card and scale D with thickness cubed", "[placement]") {
  auto thesis = paperPreset("cardstock-250");
  REQUIRE(thesis.isOk());
  CHECK(thesis.value().weightGsm == 250);
  CHECK(thesis.value().bendingStiffnessNm == Approx(0.05));
  CHECK(thesis.value().poissonRatio == 0.3);
  CHECK(thesis.value().thicknessMm == Approx(0.30));
  for (const char* name : {"cardstock-160", "cardstock-200", "cardstock-300"}) {
    auto paper = paperPreset(name);
    REQUIRE(paper.isOk());
    const double ratio = paper.value().thicknessMm / 0.30;
    CHECK(paper.value().bendingStiffnessNm == Approx(0.05 * ratio * ratio * ratio));
    Card card;
    card.paper = paper.value();
    CHECK(validateCard(card).isOk());
  }
  const auto& presets = paperPresets();
  for (size_t k = 1; k < presets.size(); ++k) {
    CHECK(presets[k].weightGsm > presets[k - 1].weightGsm);
    CHECK(presets[k].bendingStiffnessNm > presets[k - 1].bendingStiffnessNm);
  }
  const auto unknown = paperPreset("vellum");
  requireInvalid(unknown.status(), "cardstock-250");
}

TEST_CASE("validateCard names the first bad dimension", "[placement]") {
  CHECK(validateCard(Card{}).isOk());
  Card card;
  card.widthMm = 10;
  requireInvalid(validateCard(card), "widthMm");
  card = Card{};
  card.backHeightMm = std::numeric_limits<double>::quiet_NaN();
  requireInvalid(validateCard(card), "backHeightMm");
  card = Card{};
  card.floorDepthMm = 5000;
  requireInvalid(validateCard(card), "floorDepthMm");
  card = Card{};
  card.paper.thicknessMm = 0;
  requireInvalid(validateCard(card), "thicknessMm");
  card = Card{};
  card.paper.weightGsm = -1;
  requireInvalid(validateCard(card), "weightGsm");
  card = Card{};
  card.paper.bendingStiffnessNm = 0;
  requireInvalid(validateCard(card), "bendingStiffnessNm");
  card = Card{};
  card.paper.poissonRatio = 0.5;
  requireInvalid(validateCard(card), "poissonRatio");
}

TEST_CASE("auto-fit keeps every vertex inside the closed card, on the floor, centred", "[placement]") {
  std::mt19937 random(20240611);
  std::uniform_real_distribution<double> yaw(-180, 180), tilt(-30, 30);
  Card card;
  card.backHeightMm = 80;  // unequal halves: the limit is the smaller one
  for (const auto& model : test::sharedModels()) {
    const Mesh mesh = test::loadSharedModel(model.file);
    for (int trial = 0; trial < 4; ++trial) {
      PlacementOptions options;
      if (trial > 0) options.yawDeg = yaw(random);
      if (trial > 1) options.tiltDeg = tilt(random);
      if (trial == 3) options.fitMargin = 1;
      INFO(model.file << " yaw " << options.yawDeg << " tilt " << options.tiltDeg);
      auto placed = placeOnCard(mesh, card, options);
      REQUIRE(placed.isOk());
      const PlacedMesh& m = placed.value();
      CHECK(m.clippedTriangles == 0);
      REQUIRE(m.indices.size() == mesh.indices.size());
      // modelToCardMm takes every model corner to its placed point.
      const auto& M = m.modelToCardMm;
      CHECK(M[3] == 0);
      CHECK(M[7] == 0);
      CHECK(M[11] == 0);
      CHECK(M[15] == 1);
      for (size_t k = 0; k < mesh.indices.size(); k += 97) {
        const float* q = &mesh.positions[3 * mesh.indices[k]];
        const Vec3 p = vertex(m, m.indices[k]);
        for (size_t row = 0; row < 3; ++row)
          CHECK(M[row] * q[0] + M[4 + row] * q[1] + M[8 + row] * q[2] + M[12 + row] == Approx(p[row]).margin(1e-9 * card.widthMm));
      }
      const double limit = card.closedLimitMm();
      double worst = 0;
      for (size_t v = 0; v < m.positions.size() / 3; ++v) {
        const Vec3 p = vertex(m, v);
        REQUIRE(p[1] + p[2] <= limit * (1 + 1e-12));
        worst = std::max(worst, p[1] + p[2]);
      }
      CHECK(m.boundsMinMm[1] == Approx(0).margin(1e-9));
      CHECK(m.boundsMinMm[2] == Approx(0).margin(1e-9));
      CHECK((m.boundsMinMm[0] + m.boundsMaxMm[0]) / 2 == Approx(card.widthMm / 2));
      // Largest fit: one of the two constraints is tight at the margin.
      const double widthShare = (m.boundsMaxMm[0] - m.boundsMinMm[0]) / card.widthMm;
      CHECK(std::max(worst / limit, widthShare) == Approx(options.fitMargin));
      CHECK(m.boundUsedPercent == Approx(100 * options.fitMargin));
      checkInsideCard(m, card);
    }
  }
}

TEST_CASE("explicit scale and offsets override the fit; clipping counts what it cuts", "[placement]") {
  const Card card;
  const Mesh house = test::loadSharedModel("house.glb");
  PlacementOptions options;
  options.scale = 1000;   // true size: the house is 90 mm wide, 60 mm deep
  options.offsetXMm = 100;
  options.offsetYMm = 0;
  options.offsetZMm = -30;  // everything with model z < 0.03 m goes behind the back
  auto placed = placeOnCard(house, card, options);
  REQUIRE(placed.isOk());
  const PlacedMesh& m = placed.value();
  CHECK(m.scale == 1000);
  checkInsideCard(m, card);
  // The expected counts, from the input: a triangle is cut when a vertex is behind the back and
  // removed when no vertex is in front of it.
  size_t cut = 0, removed = 0;
  for (size_t t = 0; t < house.indices.size() / 3; ++t) {
    size_t behind = 0, onOrBehind = 0;
    for (size_t k = 0; k < 3; ++k) {
      const double z = 1000 * double(house.positions[3 * house.indices[3 * t + k] + 2]) - 30;
      behind += z < -1e-6 ? 1 : 0;
      onOrBehind += z <= 1e-6 ? 1 : 0;
    }
    cut += behind > 0 ? 1 : 0;
    removed += behind > 0 && onOrBehind == 3 ? 1 : 0;
  }
  CHECK(cut > 0);
  CHECK(m.clippedTriangles == cut);
  CHECK(m.removedTriangles == removed);
  CHECK(m.boundsMinMm[0] == Approx(100 - 45));
  CHECK(m.boundsMaxMm[2] == Approx(65 - 30));
}

TEST_CASE("clipping a triangle at the floor keeps exactly the part above it", "[placement]") {
  // One triangle in the plane z = 0.01 m: apex 0.01 m below the floor, base 0.03 m above.
  auto mesh = meshFromArrays({0.0f, -0.01f, 0.01f, 0.02f, 0.03f, 0.01f, -0.02f, 0.03f, 0.01f}, {});
  REQUIRE(mesh.isOk());
  PlacementOptions options;
  options.scale = 1000;
  options.offsetXMm = 100;
  options.offsetYMm = 0;
  options.offsetZMm = 0;
  auto placed = placeOnCard(mesh.value().mesh, Card{}, options);
  REQUIRE(placed.isOk());
  const PlacedMesh& m = placed.value();
  CHECK(m.clippedTriangles == 1);
  CHECK(m.removedTriangles == 0);
  CHECK(m.indices.size() == 6);  // a trapezoid, fanned into two triangles
  // Full triangle: base 40, height 40 -> 800 mm^2; the cut-off tip (height 10, base 10) 50.
  CHECK(surfaceArea(m) == Approx(750).epsilon(1e-6));
  CHECK(m.boundsMinMm[1] == 0);
}

TEST_CASE("a model larger than the card is cut at both sides", "[placement]") {
  const Card card;
  PlacementOptions options;
  options.scale = 5000;  // 450 mm wide on a 277 mm card
  auto placed = placeOnCard(test::loadSharedModel("house.glb"), card, options);
  REQUIRE(placed.isOk());
  const PlacedMesh& m = placed.value();
  CHECK(m.clippedTriangles > 0);
  CHECK(m.boundsMinMm[0] == 0);
  CHECK(m.boundsMaxMm[0] == card.widthMm);
  checkInsideCard(m, card);
}

TEST_CASE("nothing left on the card is NoTriangles; malformed meshes are rejected", "[placement]") {
  PlacementOptions options;
  options.offsetZMm = -1000;
  CHECK(placeStatus(options).code() == ErrorCode::NoTriangles);
  CHECK(placeOnCard(Mesh{}, Card{}).status().code() == ErrorCode::NoTriangles);
  Mesh bad;
  bad.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  bad.indices = {0, 1, 3};
  CHECK(placeOnCard(bad, Card{}).status().code() == ErrorCode::IndexOutOfRange);
  bad.indices = {0, 1, 2};
  bad.positions[4] = std::numeric_limits<float>::infinity();
  CHECK(placeOnCard(bad, Card{}).status().code() == ErrorCode::NonFiniteVertex);
  bad.positions[4] = 0;
  bad.triangleParts = {0, 0};
  requireInvalid(placeOnCard(bad, Card{}).status(), "triangleParts");
}

TEST_CASE("bad placement options are InvalidArgument naming the option", "[placement]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  PlacementOptions o;
  o.yawDeg = nan;
  requireInvalid(placeStatus(o), "yawDeg");
  o = {};
  o.tiltDeg = 91;
  requireInvalid(placeStatus(o), "tiltDeg");
  o = {};
  o.scale = -1;
  requireInvalid(placeStatus(o), "scale");
  o = {};
  o.fitMargin = 0.05;
  requireInvalid(placeStatus(o), "fitMargin");
  o = {};
  o.offsetXMm = inf;
  requireInvalid(placeStatus(o), "offsetXMm");
  o = {};
  o.offsetYMm = -inf;
  requireInvalid(placeStatus(o), "offsetYMm");
  o = {};
  o.offsetZMm = inf;
  requireInvalid(placeStatus(o), "offsetZMm");
  o = {};
  o.offsetYMm = 60;
  o.offsetZMm = 40;  // 100 mm above the 95 mm closed-card limit: auto-fit has no room
  requireInvalid(placeStatus(o), "offsetYMm");
  Card card;
  card.widthMm = 0;
  requireInvalid(placeStatus({}, card), "widthMm");
  // A mesh that is a single point gives auto-fit nothing to bound the scale by.
  Mesh point;
  point.positions = {0.01f, 0.02f, 0.03f, 0.01f, 0.02f, 0.03f, 0.01f, 0.02f, 0.03f};
  point.indices = {0, 1, 2};
  requireInvalid(placeOnCard(point, Card{}).status(), "scale");
  point.positions.pop_back();
  requireInvalid(placeOnCard(point, Card{}).status(), "multiple of 3");
}

namespace {

// A box of the given size in model units, standing on y = 0 (outward-wound).
Mesh blockMesh(float w, float h, float d) {
  const std::vector<float> p{0, 0, 0, w, 0, 0, w, h, 0, 0, h, 0, 0, 0, d, w, 0, d, w, h, d, 0, h, d};
  const std::vector<uint32_t> idx{0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
                                  3, 7, 6, 3, 6, 2, 0, 4, 7, 0, 7, 3, 1, 2, 6, 1, 6, 5};
  auto mesh = meshFromArrays(p, idx);
  REQUIRE(mesh.isOk());
  return std::move(mesh).value().mesh;
}

// The larger of the highest y + z over the closed limit and the x extent over the width.
double reachShare(const PlacedMesh& m, const Card& card) {
  double reach = 0;
  for (size_t v = 0; v < m.positions.size() / 3; ++v) reach = std::max(reach, m.positions[3 * v + 1] + m.positions[3 * v + 2]);
  return std::max(reach / card.closedLimitMm(), (m.boundsMaxMm[0] - m.boundsMinMm[0]) / card.widthMm);
}

}  // namespace

TEST_CASE("the fit reaches the closed card's bound, or the width, at fitMargin", "[placement]") {
  // A tall thin post (its height binds), a wide flat slab (its width binds), a cube.
  const std::vector<Mesh> models{blockMesh(0.1f, 1, 0.1f), blockMesh(2, 0.1f, 0.2f), blockMesh(1, 1, 1)};
  for (const CardPreset& preset : cardPresets()) {
    const Card card = preset.on(Paper{});
    for (size_t k = 0; k < models.size(); ++k) {
      INFO(preset.name << " model " << k);
      PlacementOptions exact;
      exact.fitMargin = 1;
      auto placed = placeOnCard(models[k], card, exact);
      REQUIRE(placed.isOk());
      CHECK(reachShare(placed.value(), card) >= 0.99);
      CHECK(reachShare(placed.value(), card) <= 1 + 1e-12);
      CHECK(placed.value().boundUsedPercent == Approx(100 * reachShare(placed.value(), card)));
      auto scale = fitScale(models[k], card, exact);
      REQUIRE(scale.isOk());
      CHECK(scale.value() == placed.value().scale);
      // The default leaves the room the designer's boxes and steps need under the bound
      // (placement.h).
      auto byDefault = placeOnCard(models[k], card);
      REQUIRE(byDefault.isOk());
      CHECK(byDefault.value().boundUsedPercent == Approx(90));
    }
  }
  // An explicit scale past the fit reports more than the bound.
  PlacementOptions large;
  large.scale = 200;
  auto over = placeOnCard(blockMesh(0.1f, 1, 0.1f), Card{}, large);
  REQUIRE(over.isOk());
  CHECK(over.value().boundUsedPercent == Approx((200.0 + 20) / 95 * 100));  // its top back corner: y 200, z 20
}

TEST_CASE("card presets: the margins of A4, A5 and Letter, whole millimetres, a4 the default", "[placement]") {
  const auto& presets = cardPresets();
  REQUIRE(presets.size() == 8);
  const Card standard;
  CHECK(presets.front().name == "a4");
  CHECK(presets.front().widthMm == standard.widthMm);
  CHECK(presets.front().backHeightMm == standard.backHeightMm);
  CHECK(presets.front().floorDepthMm == standard.floorDepthMm);
  const auto size = [](const std::string& name) {
    auto preset = cardPreset(name);
    REQUIRE(preset.isOk());
    return std::array<double, 3>{preset.value().widthMm, preset.value().backHeightMm, preset.value().floorDepthMm};
  };
  CHECK(size("a4-short") == std::array<double, 3>{210 - 20, 138, 138});  // (297 - 20) / 2 = 138.5
  CHECK(size("a5") == std::array<double, 3>{210 - 20, 64, 64});
  CHECK(size("a5-short") == std::array<double, 3>{148 - 20, 95, 95});
  CHECK(size("letter-short") == std::array<double, 3>{195, 129, 129});  // 215.9 - 20, (279.4 - 20) / 2
  for (const CardPreset& preset : presets) {
    INFO(preset.name);
    CHECK(validateCard(preset.on(Paper{})).isOk());
    CHECK(preset.backHeightMm == std::floor(preset.backHeightMm));
    CHECK_FALSE(preset.label.empty());
    // Every preset prints on A4 or on Letter; square prints on both.
    CHECK((cardFitsSheet(preset.on(Paper{}), 210, 297) || cardFitsSheet(preset.on(Paper{}), 215.9, 279.4)));
  }
  CHECK(cardFitsSheet(cardPreset("square").value().on(Paper{}), 210, 297));
  CHECK(cardFitsSheet(cardPreset("square").value().on(Paper{}), 215.9, 279.4));
  CHECK_FALSE(cardFitsSheet(cardPreset("letter-short").value().on(Paper{}), 210, 297));
  CHECK_FALSE(cardFitsSheet(cardPreset("a4-short").value().on(Paper{}), 215.9, 279.4));
  auto unknown = cardPreset("postcard");
  CHECK(unknown.status().code() == ErrorCode::InvalidArgument);
  CHECK(unknown.status().message().find("a4-short") != std::string::npos);
}

TEST_CASE("the card shaped for the model: tall models get a tall card, wide ones a wide card", "[placement]") {
  const Mesh tall = blockMesh(0.1f, 1, 0.1f), wide = blockMesh(2, 0.1f, 0.2f);
  const Paper paper;
  auto tallA4 = largestPreset(tall, paper);
  auto wideA4 = largestPreset(wide, paper);
  REQUIRE(tallA4.isOk());
  REQUIRE(wideA4.isOk());
  CHECK(tallA4.value().preset.name == "a4-short");
  CHECK(wideA4.value().preset.name == "a4");
  auto tallLetter = largestPreset(tall, paper, {}, 215.9, 279.4);
  auto wideLetter = largestPreset(wide, paper, {}, 215.9, 279.4);
  REQUIRE(tallLetter.isOk());
  REQUIRE(wideLetter.isOk());
  CHECK(tallLetter.value().preset.name == "letter-short");
  CHECK(wideLetter.value().preset.name == "letter");
  // The pick is the largest fit of every preset that prints on the sheet.
  for (const CardPreset& preset : cardPresets()) {
    if (!cardFitsSheet(preset.on(paper), 210, 297)) continue;
    INFO(preset.name);
    CHECK(fitScale(tall, preset.on(paper)).value() <= tallA4.value().scale);
    CHECK(fitScale(wide, preset.on(paper)).value() <= wideA4.value().scale);
  }
  CHECK(tallA4.value().scale == fitScale(tall, tallA4.value().preset.on(paper)).value());
  // No preset fits a postcard-sized sheet.
  CHECK(largestPreset(tall, paper, {}, 100, 150).status().code() == ErrorCode::InvalidArgument);
}

TEST_CASE("designFromMesh on the card picked for the model: its matrix re-measures the placed mesh", "[placement]") {
  const Mesh bunny = test::loadSharedModel("bunny.glb");
  DesignFromMeshOptions options;
  options.cardPreset = "auto";
  options.maps.pitchMm = 1;
  options.placement.yawDeg = 30;
  auto design = designFromMesh(bunny, Card{}, options);
  INFO(design.status().message());
  REQUIRE(design.isOk());
  const DesignReport& report = design.value().report;
  auto pick = largestPreset(bunny, Paper{}, options.placement);
  REQUIRE(pick.isOk());
  CHECK(report.cardPreset == pick.value().preset.name);
  CHECK(report.cardPresetAuto);
  CHECK(design.value().plan.widthMm == pick.value().preset.widthMm);
  CHECK(design.value().plan.backHeightMm == pick.value().preset.backHeightMm);
  CHECK(report.boundUsedPercent == Approx(90));
  // The report's matrix takes model vertices to where the placement put them on that card.
  const Card card = pick.value().preset.on(Paper{});
  auto placed = placeOnCard(bunny, card, options.placement);
  REQUIRE(placed.isOk());
  REQUIRE(report.modelToCardMm.size() == 16);
  const auto& M = report.modelToCardMm;
  REQUIRE(placed.value().indices.size() == bunny.indices.size());  // nothing clipped: vertex k is model vertex k
  for (size_t k = 0; k < bunny.indices.size(); k += 311) {
    const float* q = &bunny.positions[3 * bunny.indices[k]];
    const Vec3 p = vertex(placed.value(), placed.value().indices[k]);
    for (size_t row = 0; row < 3; ++row)
      CHECK(M[row] * q[0] + M[4 + row] * q[1] + M[8 + row] * q[2] + M[12 + row] == Approx(p[row]).margin(1e-9 * card.widthMm));
  }
  // A named preset is used as named, not picked.
  options.cardPreset = "square";
  auto square = designFromMesh(bunny, Card{}, options);
  REQUIRE(square.isOk());
  CHECK(square.value().report.cardPreset == "square");
  CHECK_FALSE(square.value().report.cardPresetAuto);
  CHECK(square.value().plan.widthMm == 129);
  options.cardPreset = "postcard";
  CHECK(designFromMesh(bunny, Card{}, options).status().code() == ErrorCode::InvalidArgument);
}
