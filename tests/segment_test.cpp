#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "popcard/segment.h"
#include "support/card_models.h"
#include "support/files.h"

using namespace popcard;

namespace {

size_t cellIndex(const Maps45& maps, int i, int j) { return size_t(j) * size_t(maps.columns) + size_t(i); }

Segmentation segmentOk(const Maps45& maps, const SegmentOptions& options = {}) {
  auto result = segment(maps, options);
  INFO(result.status().message());
  REQUIRE(result.isOk());
  return std::move(result).value();
}

double planDistance(const Maps45& maps, size_t a, size_t b) {
  auto point = [&](size_t c) {
    const int i = int(c % size_t(maps.columns)), j = int(c / size_t(maps.columns));
    const double s = maps.depthMm[c];
    return std::array<double, 3>{maps.cellX(i), maps.cellU(j) + s, s};
  };
  const auto p = point(a), q = point(b);
  return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
}

void requireInvalid(const Status& status, const std::string& name) {
  INFO(status.message());
  CHECK(status.code() == ErrorCode::InvalidArgument);
  CHECK(status.message().find(name) != std::string::npos);
}

// ---- golden maps: per row, runs of equal (depth in micrometres, segment id) -----------------

std::string goldenPath(const std::string& model) { return test::dataPath("../golden/maps_" + model + ".txt"); }

std::string encodeGolden(const Maps45& maps, const Segmentation& seg) {
  std::ostringstream out;
  out << "popcard-golden-maps 1 " << maps.columns << ' ' << maps.rows << ' ' << maps.pitchMm << '\n';
  for (int j = 0; j < maps.rows; ++j) {
    int i = 0;
    while (i < maps.columns) {
      const size_t c = cellIndex(maps, i, j);
      const long depth = std::lround(double(maps.depthMm[c]) * 1000);
      int run = 1;
      while (i + run < maps.columns) {
        const size_t d = cellIndex(maps, i + run, j);
        if (std::lround(double(maps.depthMm[d]) * 1000) != depth || seg.segmentOfCell[d] != seg.segmentOfCell[c]) break;
        ++run;
      }
      out << (i ? " " : "") << run << ':' << depth << ':' << seg.segmentOfCell[c];
      i += run;
    }
    out << '\n';
  }
  return out.str();
}

struct GoldenCell {
  long depthUm;
  int32_t segment;
};

bool decodeGolden(const std::string& text, int& columns, int& rows, std::vector<GoldenCell>& cells) {
  std::istringstream in(text);
  std::string magic;
  int version = 0;
  double pitch = 0;
  if (!(in >> magic >> version >> columns >> rows >> pitch) || magic != "popcard-golden-maps") return false;
  std::string token;
  while (in >> token) {
    long run = 0, depth = 0, segment = 0;
    char colon1 = 0, colon2 = 0;
    std::istringstream t(token);
    if (!(t >> run >> colon1 >> depth >> colon2 >> segment)) return false;
    for (long k = 0; k < run; ++k) cells.push_back({depth, int32_t(segment)});
  }
  return cells.size() == size_t(columns) * size_t(rows);
}

void checkGolden(const std::string& model) {
  MapOptions options;
  options.pitchMm = 1;
  const Maps45 maps = test::renderSharedModel(model + ".glb", options);
  const Segmentation seg = segmentOk(maps);
  const std::string encoded = encodeGolden(maps, seg);
  const char* update = std::getenv("POPCARD_UPDATE_GOLDEN");
  if (update && std::string(update) == "1") {
    std::ofstream(goldenPath(model), std::ios::binary) << encoded;
    WARN("rewrote " << goldenPath(model));
    return;
  }
  const auto bytes = test::readBytes(goldenPath(model));
  INFO("golden " << goldenPath(model) << " (regenerate with scripts/update-golden)");
  REQUIRE(!bytes.empty());
  int columns = 0, rows = 0;
  std::vector<GoldenCell> golden;
  REQUIRE(decodeGolden(std::string(bytes.begin(), bytes.end()), columns, rows, golden));
  REQUIRE(columns == maps.columns);
  REQUIRE(rows == maps.rows);
  // Depth to 0.01 mm (rounding differs between builds only far below that); segment ids exact.
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < columns; ++i) {
      const size_t c = cellIndex(maps, i, j);
      const long depth = std::lround(double(maps.depthMm[c]) * 1000);
      const GoldenCell& g = golden[c];
      if (std::labs(depth - g.depthUm) > 10 || seg.segmentOfCell[c] != g.segment) {
        FAIL("first differing cell (i, j) = (" << i << ", " << j << "): depth " << depth
             << " um vs golden " << g.depthUm << " um, segment " << seg.segmentOfCell[c]
             << " vs golden " << g.segment);
      }
    }
  }
}

}  // namespace

TEST_CASE("house: front wall is Front, front roof slope Slanted at 45 degrees, bases split", "[segment]") {
  const Card card;
  MapOptions options;
  options.pitchMm = 1;
  const test::RenderedModel house = test::renderPlacedSharedModel("house.glb", options.pitchMm);
  const PlacedMesh& mesh = house.mesh;
  const Maps45& maps = house.maps;
  const Segmentation seg = segmentOk(maps);
  const double k = mesh.scale;
  auto segmentAt = [&](double yModel, double zModel) -> const Segment& {
    const double u = k * yModel - k * (zModel - 0.005);
    const int i = int(card.widthMm / 2 / maps.pitchMm), j = int((maps.uTopMm - u) / maps.pitchMm);
    return seg.segments[size_t(seg.segmentOfCell[cellIndex(maps, i, j)])];
  };
  const Segment& wall = segmentAt(0.025, 0.06);
  const Segment& roof = segmentAt(0.065, 0.05);
  CHECK(!wall.isBase);
  CHECK(wall.facing == SurfaceFacing::Front);
  CHECK(wall.angleDeg == Approx(0).margin(1e-6));
  CHECK(!roof.isBase);
  CHECK(roof.facing == SurfaceFacing::Slanted);
  CHECK(roof.angleDeg == Approx(45).margin(1e-3));
  CHECK(roof.id != wall.id);
  // With the house leaning back by 40 degrees the front slope faces nearly up (phi 85).
  PlacementOptions leaning;
  leaning.tiltDeg = -40;
  const PlacedMesh leaned = test::placeSharedModel("house.glb", card, leaning);
  auto leanedMaps = render45(leaned, card, options);
  REQUIRE(leanedMaps.isOk());
  const Segmentation leanedSeg = segmentOk(leanedMaps.value());
  bool up = false;
  for (const Segment& s : leanedSeg.segments) up = up || (!s.isBase && s.facing == SurfaceFacing::Up && s.angleDeg == Approx(85).margin(0.5));
  CHECK(up);

  size_t bases = 0;
  for (const Segment& s : seg.segments) {
    if (!s.isBase) continue;
    ++bases;
    CHECK((s.angleDeg == 0 || s.angleDeg == 90));
    CHECK(s.facing == (s.angleDeg == 0 ? SurfaceFacing::Front : SurfaceFacing::Up));
  }
  CHECK(bases >= 2);
  for (size_t c = 0; c < maps.depthMm.size(); ++c)
    REQUIRE(seg.segments[size_t(seg.segmentOfCell[c])].isBase == (maps.triangle[c] < 0));
}

TEST_CASE("stairs: walking up the middle alternates Front and Up segments", "[segment]") {
  MapOptions options;
  options.pitchMm = 1;
  const Maps45 maps = test::renderSharedModel("stairs.glb", options);
  const Segmentation seg = segmentOk(maps);
  const int i = maps.columns / 2;
  std::vector<SurfaceFacing> walk;
  int32_t last = -1;
  for (int j = maps.rows - 1; j >= 0; --j) {
    const int32_t id = seg.segmentOfCell[cellIndex(maps, i, j)];
    const Segment& s = seg.segments[size_t(id)];
    if (s.isBase || id == last) continue;
    last = id;
    walk.push_back(s.facing);
  }
  REQUIRE(walk.size() == 12);  // six risers and six treads
  for (size_t k = 0; k < walk.size(); ++k) {
    INFO("segment " << k << " from the bottom");
    CHECK(walk[k] == (k % 2 == 0 ? SurfaceFacing::Front : SurfaceFacing::Up));
  }
}

TEST_CASE("sphere: one curved segment bounded by occlusion contours", "[segment]") {
  MapOptions options;
  options.pitchMm = 1;
  const Maps45 maps = test::renderSharedModel("sphere.glb", options);
  SegmentOptions so;
  const Segmentation seg = segmentOk(maps, so);
  REQUIRE(!seg.contours.empty());
  size_t occlusions = 0;
  for (const ContourEdge& e : seg.contours) {
    REQUIRE(seg.segmentOfCell[size_t(e.cellA)] != seg.segmentOfCell[size_t(e.cellB)]);
    const bool jump = planDistance(maps, size_t(e.cellA), size_t(e.cellB)) >= so.positionJumpPitches * maps.pitchMm;
    REQUIRE((e.kind == ContourEdge::Kind::Occlusion) == jump);
    occlusions += jump ? 1 : 0;
  }
  CHECK(occlusions > 100);
  CHECK(!maps.contours.empty());
}

TEST_CASE("small segments merge into a continuous neighbour", "[segment]") {
  MapOptions options;
  options.pitchMm = 1;
  PlacementOptions placement;
  placement.yawDeg = 25;
  const Maps45 maps = test::renderSharedModel("bunny.glb", options, placement);
  SegmentOptions so;
  so.minSegmentAreaMm2 = 9;
  const Segmentation seg = segmentOk(maps, so);
  // Any non-base segment still under A_min has no 3D-continuous non-base neighbour.
  for (const ContourEdge& e : seg.contours) {
    const Segment& a = seg.segments[size_t(seg.segmentOfCell[size_t(e.cellA)])];
    const Segment& b = seg.segments[size_t(seg.segmentOfCell[size_t(e.cellB)])];
    if (a.isBase || b.isBase || e.kind != ContourEdge::Kind::Crease) continue;
    CHECK(double(a.cellCount) >= so.minSegmentAreaMm2);
    CHECK(double(b.cellCount) >= so.minSegmentAreaMm2);
  }
  SegmentOptions none = so;
  none.minSegmentAreaMm2 = 0;
  CHECK(segmentOk(maps, none).segments.size() > seg.segments.size());
}

TEST_CASE("bad segment options and inconsistent maps are rejected", "[segment]") {
  MapOptions options;
  options.pitchMm = 2;
  const Maps45 maps = test::renderSharedModel("house.glb", options);
  auto check = [&](SegmentOptions o, const char* name) { requireInvalid(segment(maps, o).status(), name); };
  SegmentOptions o;
  o.normalAngleDeg = 0;
  check(o, "normalAngleDeg");
  o = {};
  o.positionJumpPitches = std::numeric_limits<double>::quiet_NaN();
  check(o, "positionJumpPitches");
  o = {};
  o.minSegmentAreaMm2 = -1;
  check(o, "minSegmentAreaMm2");
  o = {};
  o.frontAngleDeg = 50;
  check(o, "frontAngleDeg");
  o = {};
  o.upAngleDeg = 30;
  check(o, "upAngleDeg");
  o = {};
  o.sideFacingDeg = 100;
  check(o, "sideFacingDeg");
  Maps45 broken = maps;
  broken.normals.pop_back();
  requireInvalid(segment(broken).status(), "Maps45");
}

TEST_CASE("golden maps: house", "[segment][golden]") { checkGolden("house"); }
TEST_CASE("golden maps: stairs", "[segment][golden]") { checkGolden("stairs"); }
TEST_CASE("golden maps: sphere", "[segment][golden]") { checkGolden("sphere"); }
