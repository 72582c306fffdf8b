#include <catch2/catch.hpp>

#include <cstdint>
#include <vector>

#include "popcard/checks.h"
#include "popcard/design.h"

using namespace popcard;

namespace {

struct Box {
  float x0, x1, y0, y1, z0, z1;  // mm, card frame
};

Mesh boxesMesh(const std::vector<Box>& boxes) {
  std::vector<float> positions;
  std::vector<uint32_t> indices;
  for (const Box& b : boxes) {
    const auto base = uint32_t(positions.size() / 3);
    for (int k = 0; k < 8; ++k) {
      positions.push_back(k & 1 ? b.x1 : b.x0);
      positions.push_back(k & 2 ? b.y1 : b.y0);
      positions.push_back(k & 4 ? b.z1 : b.z0);
    }
    const uint32_t faces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
    for (const auto& f : faces)
      for (int t : {0, 1, 2, 0, 2, 3}) indices.push_back(base + f[t]);
  }
  auto mesh = meshFromArrays(positions, indices);
  REQUIRE(mesh.isOk());
  return std::move(mesh).value().mesh;
}

// A 1200 x 600 x 600 mm card of 160 g/m^2 stock (weak threshold 5 mm x 1200 / 297 = 20.2 mm).
// Boxes against the back give roofs clamped only at the back and at the front wall; a roof
// 550 mm deep sags ~32 mm. Coarse pitches keep the suite fast under sanitizers.
Result<Design> designBoxes(const std::vector<Box>& boxes, WeakPatchMode mode,
                           CorrectionStrategy strategy = CorrectionStrategy::MultiRelief,
                           double stiffnessScale = 1) {
  Card card;
  card.widthMm = 1200;
  card.backHeightMm = card.floorDepthMm = 600;
  card.paper = paperPreset("cardstock-160").value();
  card.paper.bendingStiffnessNm *= stiffnessScale;
  DesignFromMeshOptions o;
  o.placement.scale = 1;  // the boxes are in card mm already
  o.placement.offsetXMm = o.placement.offsetYMm = o.placement.offsetZMm = 0;
  o.maps.pitchMm = 5;
  o.design.minPatchWidthMm = o.design.minFoldLengthMm = 10;
  o.design.supportWidthMm = 30;
  o.design.gapMm = 5;
  o.design.strength.pitchMm = 10;
  o.design.weakPatches = mode;
  o.design.correction = strategy;
  return designFromMesh(boxesMesh(boxes), card, o);
}

const std::vector<Box> kLongRoof = {{420, 780, 0, 40, 0, 550}};

size_t strengthened(const DesignReport& r) {
  size_t n = 0;
  for (const DesignChange& c : r.changes) n += c.kind == DesignChange::Kind::Strengthened;
  return n;
}

void requireChecksPass(const Plan& plan) {
  CheckOptions checks;
  checks.minHingeLengthMm = 10;
  auto fold = checkFoldability(plan, checks);
  REQUIRE(fold.isOk());
  CHECK(fold.value().foldable());
  auto stab = checkStability(plan, checks);
  REQUIRE(stab.isOk());
  CHECK(stab.value().stable);
}

}  // namespace

TEST_CASE("a deep roof is weak, gets a wall under it, and the card still passes both checks", "[correction]") {
  auto design = designBoxes(kLongRoof, WeakPatchMode::Correct);
  REQUIRE(design.isOk());
  const DesignReport& r = design.value().report;
  CHECK(r.weakThresholdMm == Approx(5.0 * 1200 / 297));
  CHECK(r.weakBeforeCorrection == 1);
  CHECK(r.weakCount == 0);
  CHECK(r.strengthenedCount >= 1);
  CHECK(strengthened(r) == r.strengthenedCount);
  CHECK(r.strengthenedCells > 0);
  for (const PatchDeflection& p : r.strength) {
    CHECK_FALSE(p.weak);
    CHECK(p.standingMaxMm < r.weakThresholdMm);
  }
  for (const DesignChange& c : r.changes)
    if (c.kind == DesignChange::Kind::Strengthened) {
      CHECK(c.xMinMm >= 420);  // under the roof
      CHECK(c.xMaxMm <= 780);
      CHECK_FALSE(c.reason.empty());
    }
  CHECK(r.strength.size() + 2 == r.patchCount);
  requireChecksPass(design.value().plan);
}

TEST_CASE("warnOnly leaves the weak roof as designed and reports it", "[correction]") {
  auto design = designBoxes(kLongRoof, WeakPatchMode::WarnOnly);
  REQUIRE(design.isOk());
  const DesignReport& r = design.value().report;
  CHECK(r.weakBeforeCorrection == 1);
  CHECK(r.weakCount == 1);
  CHECK(r.strengthenedCount == 0);
  CHECK(strengthened(r) == 0);
  size_t weak = 0;
  for (const PatchDeflection& p : r.strength)
    if (p.weak) {
      ++weak;
      // A 550 mm roof clamped front and back: ~q L^4 / (384 D) = 31 mm, more at its free sides.
      CHECK(p.standingMaxMm > 25);
      CHECK(p.standingMaxMm < 45);
      CHECK(p.lyingMaxMm == Approx(0).margin(1e-6));
    }
  CHECK(weak == 1);
  requireChecksPass(design.value().plan);
}

TEST_CASE("multi-relief corrects stacked roofs that the thesis' one-at-a-time leaves weak", "[correction]") {
  // A tall block with a deep roof in front of a low, deeper one, on paper 16 times softer (weak
  // spans halve): the upper roof, the wall between them and the lower roof are all weak. Every
  // wall under the upper roof is itself a tall, weak wall over the roof's cells, so the
  // weakest-patch-alone rule sees no gain there and gives up; scoring all weak patches at once
  // accepts it and props the new wall in the next round.
  const std::vector<Box> boxes = {{300, 900, 0, 300, 0, 290}, {300, 900, 0, 40, 0, 560}};
  auto multi = designBoxes(boxes, WeakPatchMode::Correct, CorrectionStrategy::MultiRelief, 1.0 / 16);
  auto single = designBoxes(boxes, WeakPatchMode::Correct, CorrectionStrategy::OneAtATime, 1.0 / 16);
  REQUIRE(multi.isOk());
  REQUIRE(single.isOk());
  const DesignReport &m = multi.value().report, &s = single.value().report;
  CHECK(m.weakBeforeCorrection == 3);
  CHECK(s.weakBeforeCorrection == 3);
  CHECK(m.weakCount == 0);
  CHECK(s.weakCount >= 2);
  WARN("multi-relief: " << m.strengthenedCount << " supports, " << m.strengthenedCells << " cells, "
                        << m.weakCount << " weak left; one-at-a-time: " << s.strengthenedCount << " supports, "
                        << s.strengthenedCells << " cells, " << s.weakCount << " weak left");
  requireChecksPass(multi.value().plan);
  requireChecksPass(single.value().plan);
}
