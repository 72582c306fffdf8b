// The parallel designer's stages (design_stages.h) on tiny hand-made grids, each result worked
// out by hand in the case's comment, and the staircase DP of sliceStrips against every
// staircase of small random strips.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "contour_image.h"
#include "design/parallel/design_stages.h"
#include "plan_geometry.h"
#include "popcard/fidelity.h"

using namespace popcard;
using namespace popcard::detail;

namespace {

constexpr int32_t B = kBackKey, F = kFloorKey;
int32_t V(int level) { return vKey(level); }
int32_t H(int level) { return hKey(level); }

// Maps of a grid showing only the base: rows [0, topRows) the back (s = 0), the rest the floor
// (s = -u), at pitch 1 mm; the front view all back.
Maps45 baseMaps(int columns, int rows, int topRows) {
  Maps45 m;
  m.columns = columns, m.rows = rows, m.pitchMm = 1, m.uTopMm = topRows;
  const size_t cells = size_t(columns) * size_t(rows);
  m.depthMm.resize(cells), m.normals.resize(3 * cells), m.triangle.resize(cells), m.part.resize(cells);
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i) {
      const size_t c = size_t(j) * size_t(columns) + size_t(i);
      const bool back = j < topRows;
      m.depthMm[c] = float(m.baseDepthMm(j));
      m.triangle[c] = m.part[c] = back ? Maps45::kBack : Maps45::kFloor;
      m.normals[3 * c] = 0, m.normals[3 * c + 1] = back ? 0.0f : 1.0f, m.normals[3 * c + 2] = back ? 1.0f : 0.0f;
    }
  m.frontRows = topRows;
  m.frontDepthMm.assign(size_t(columns) * size_t(topRows), 0.0f);
  m.frontNormals.assign(3 * m.frontDepthMm.size(), 0.0f);
  for (size_t c = 0; c < m.frontDepthMm.size(); ++c) m.frontNormals[3 * c + 2] = 1;
  return m;
}

// Cell (i, j) shows the model at depth s with normal (0, ny, nz).
void showModel(Maps45& m, int i, int j, double s, float ny, float nz) {
  const size_t c = size_t(j) * size_t(m.columns) + size_t(i);
  m.depthMm[c] = float(s);
  m.triangle[c] = m.part[c] = 0;
  m.normals[3 * c] = 0, m.normals[3 * c + 1] = ny, m.normals[3 * c + 2] = nz;
}

GridShape shapeOf(const Maps45& m, int topRows, int closedCells, int minWidthCells) {
  GridShape g;
  g.columns = m.columns, g.rows = m.rows, g.pitchMm = m.pitchMm, g.topRows = topRows;
  g.closedCells = closedCells, g.minWidthCells = minWidthCells;
  return g;
}

SliceGuides guidesOf(const Maps45& m) {
  const FidelityOptions metrics;
  return sliceGuides(m, modelContours(m, metrics.contourDepthJumpMm, metrics.contourCreaseDeg));
}

// A grid whose every column has the keys of `column` (top to bottom).
PlaneGrid uniformGrid(const GridShape& g, const std::vector<int32_t>& column) {
  PlaneGrid grid;
  grid.shape = g;
  grid.keys.resize(size_t(g.columns) * size_t(g.rows));
  for (int j = 0; j < g.rows; ++j)
    for (int i = 0; i < g.columns; ++i) grid.keys[g.cell(i, j)] = column[size_t(j)];
  return grid;
}

std::vector<int32_t> columnOf(const PlaneGrid& grid, int i) {
  std::vector<int32_t> out;
  for (int j = 0; j < grid.shape.rows; ++j) out.push_back(grid.keys[grid.shape.cell(i, j)]);
  return out;
}

// The test's own reading of a descending staircase column (spec 2.5, 3.4): row 0 is B and the
// last row F; B lives above the central fold, F below it; consecutive rows keep their plane or
// fold a V (B: level 0) onto an H (F: level 0) at their boundary k exactly where Lemma D2 puts
// it (h - d = u, h - m == topRows - k in pitches); every structure plane fits V2 and V5 on its
// rows and spans at least minWidthCells rows; a box has no structure V followed by a structure H.
bool isStaircase(const GridShape& g, const std::vector<int32_t>& keys, bool box) {
  const int rows = g.rows;
  if (keys.front() != B || keys.back() != F) return false;
  int bandStart = 0;
  for (int j = 0; j < rows; ++j) {
    const int32_t k = keys[size_t(j)];
    if ((k == B && j >= g.topRows) || (k == F && j < g.topRows)) return false;
    if (k != B && k != F && !structurePlaneFits(g, isV(k), levelOf(k), j)) return false;
    if (j == 0 || k == keys[size_t(j) - 1]) continue;
    const int32_t above = keys[size_t(j) - 1];
    if (!foldsAt(g, above, k, j)) return false;
    if (above != B && j - bandStart < g.minWidthCells) return false;
    if (box && isV(above) && above != B && k != F) return false;
    bandStart = j;
  }
  return true;
}

// Every column `isStaircase` accepts, from the planes a row can hold: B, F, V and H levels up
// to `levels`; grown row by row, each prefix kept only while it can still be one.
std::vector<std::vector<int32_t>> everyStaircase(const GridShape& g, int levels, bool box) {
  std::vector<int32_t> planes{B, F};
  for (int l = 1; l <= levels; ++l) planes.push_back(V(l)), planes.push_back(H(l));
  std::vector<std::vector<int32_t>> out;
  std::vector<int32_t> keys;
  std::function<void(int)> grow = [&](int j) {
    if (j == g.rows) {
      if (isStaircase(g, keys, box)) out.push_back(keys);
      return;
    }
    for (int32_t k : planes) {
      if (j == 0 && k != B) continue;
      if (j > 0 && k != keys.back() && !foldsAt(g, keys.back(), k, j)) continue;
      keys.push_back(k);
      grow(j + 1);
      keys.pop_back();
    }
  };
  grow(0);
  return out;
}

}  // namespace

TEST_CASE("sliceStrips fits a box on the floor against the back with B, its top H, its front V and F", "[stages]") {
  // A box 3 mm high and 2 mm deep, pitch 1, 4 rows above the central fold (u = 4 - j - 0.5 at
  // row j's centre). Its top (y = 3) shows where u = 3 - z is in (1, 3): rows 1 and 2 at
  // s = 0.5, 1.5; its front (z = 2) where u = y - 2 is in (-2, 1): rows 3, 4, 5 at s = 2. Row
  // 0 sees the back, rows 6 and 7 the floor (s = 2.5, 3.5). The staircase B, H at height 3
  // (boundary 1: 3 - 0 == 4 - 1), V at depth 2 (boundary 3: 3 - 2 == 4 - 3), F (boundary 6:
  // 0 - 2 == 4 - 6) shows every row exactly, so with only depth errors and a small band cost
  // it is the least cost: any other column misses some row by at least 0.5 mm.
  Maps45 maps = baseMaps(2, 8, 4);
  for (int i = 0; i < 2; ++i) {
    showModel(maps, i, 1, 0.5, 1, 0);
    showModel(maps, i, 2, 1.5, 1, 0);
    for (int j = 3; j <= 5; ++j) showModel(maps, i, j, 2, 0, 1);
    for (int k = 1; k < 4; ++k) maps.frontDepthMm[size_t(k) * 2 + size_t(i)] = 2;
  }
  const GridShape g = shapeOf(maps, 4, 8, 1);
  SliceSettings settings;
  settings.bandCostMm2 = 0.1;
  const PlaneGrid grid = sliceStrips(maps, guidesOf(maps), g, {{0, 1}}, {false}, settings);
  const std::vector<int32_t> expected{B, H(3), H(3), V(2), V(2), V(2), F, F};
  CHECK(columnOf(grid, 0) == expected);
  CHECK(columnOf(grid, 1) == expected);
}

TEST_CASE("stabilise props a staircase of four patches that propagation cannot prove with one beam", "[stages]") {
  // 4 columns, 8 rows, topRows 4, pitch 1, w_min 1. Every column is B (row 0), H3 (row 1), V1
  // (row 2), H2 (row 3), V2 (rows 4-5), F (rows 6-7); folds at boundaries 1..4 and 6 (n - m ==
  // 4 - k). Pins (n, m): B-H3 (3, 0), H3-V1 (3, 1), V1-H2 (2, 1), H2-V2 (2, 2), V2-F (0, 2).
  // Propagation proves nothing: H3 hangs from B and V2 stands on F by one pin each, and their
  // neighbours V1, H2 touch neither. Round 0 considers for H3 a leg under V1 (3 cells a column:
  // rows 3, 4 to V1 and row 5 to F, as V1 meets F at boundary 5) and for V2 a beam from H2 back
  // to B (2 cells: row 2 to H2, row 1 to B, as H2 meets B at boundary 2); windows of one column
  // at either end of the run, the left first. The cheaper, the beam at column 0, goes first and
  // blocks columns 0-1 for the leg. Round 1: H2 now hangs from B at (2, 0) in column 0 and V2
  // from F at (0, 2): a 2-path; then V1 (pinned to H2 at (2, 1)) and H3 (to B at (3, 0)) are one.
  const Maps45 maps = baseMaps(4, 8, 4);
  PlaneGrid grid = uniformGrid(shapeOf(maps, 4, 10, 1), {B, H(3), V(1), H(2), V(2), V(2), F, F});
  const PlaneGrid before = grid;
  const std::vector<bool> sliced = provenRigid(connectPatches(grid), 0);
  CHECK(std::count(sliced.begin(), sliced.end(), true) == 2);  // B and F only
  const StabiliseOutcome out = stabilise(grid, {{0, 3}}, SupportSettings{1, 0, 400});
  REQUIRE(out.supports.size() == 1);
  CHECK_FALSE(out.supports[0].leg);
  CHECK(out.supports[0].first == 0);
  CHECK(out.supports[0].last == 0);
  CHECK(out.proven);
  CHECK(columnOf(grid, 0) == std::vector<int32_t>{B, B, H(2), H(2), V(2), V(2), F, F});
  for (int i = 1; i < 4; ++i) CHECK(columnOf(grid, i) == columnOf(before, i));
  const std::vector<bool> rigid = provenRigid(connectPatches(grid), 0);
  CHECK(std::all_of(rigid.begin(), rigid.end(), [](bool r) { return r; }));
}

TEST_CASE("extendCoplanar joins the arm beside a V to it, and only a piece of at least a 2 w_min square", "[stages]") {
  // 6 columns, 8 rows, topRows 4, w_min 1. Columns 0-2 are B, H3, V1 x3, F x3 (the stem's V at
  // depth 1 mm on rows 2-4); columns 3-5 are B on rows 0-3, F below. The model shows a face
  // toward the viewer at depth 1 mm on cells (3..4, 1..2): the V1 plane shows them exactly, B
  // (depth 0) misses them by 1 mm > gap 0.5. None is on a fold (the B-F fold of those columns
  // is at boundary 4, below row 3), V1 fits V2 and V5 there ((4 - j) + 2 <= 10), a 2 x 2 square
  // covers them and (3, 2) touches the stem at (2, 2): the 4 cells join V1, the rest of B stays
  // linked to its top row, nothing is cut. With the arm one row high (2 cells) it stays as it
  // was: smaller than a 2 w_min square.
  Maps45 maps = baseMaps(6, 8, 4);
  const GridShape g = shapeOf(maps, 4, 10, 1);
  PlaneGrid grid = uniformGrid(g, {B, B, B, B, F, F, F, F});
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 8; ++j) grid.keys[g.cell(i, j)] = std::vector<int32_t>{B, H(3), V(1), V(1), V(1), F, F, F}[size_t(j)];
  PlaneGrid small = grid;
  for (int i = 3; i <= 4; ++i) showModel(maps, i, 2, 1, 0, 1);
  const Extension none = extendCoplanar(small, maps, 0.5);
  CHECK(none.joinedCells == 0);
  CHECK(small.keys == grid.keys);
  for (int i = 3; i <= 4; ++i) showModel(maps, i, 1, 1, 0, 1);
  const PlaneGrid before = grid;
  const Extension out = extendCoplanar(grid, maps, 0.5);
  CHECK(out.joinedCells == 4);
  CHECK(out.openings.empty());
  CHECK(out.thin.empty());
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 6; ++i) {
      const bool arm = (i == 3 || i == 4) && (j == 1 || j == 2);
      INFO("cell " << i << ", " << j);
      CHECK(grid.keys[g.cell(i, j)] == (arm ? V(1) : before.keys[g.cell(i, j)]));
    }
}

TEST_CASE("the staircase DP finds a least-cost staircase of every small strip (brute force)", "[stages]") {
  // Strips of 6 to 10 rows and one or two columns, two strips side by side (the second pays the
  // cut costs against the first), at pitch 1, the closed card 8 to 12 pitches deep: random model
  // cells (depths 0 to 6 mm, facing front, up or halfway), random cost weights, w_min 1 or 2,
  // box or not. Every staircase of each strip is enumerated and costed with the DP's own cost
  // (staircaseCost); the DP's column must be one of them and cost no more than the cheapest.
  // The DP searches levels (V depth, or an H's depth at a row's top edge) below
  // min(closedCells + 1, ceil(deepest model depth / pitch) + 2 w_min + 2), as slice.cpp says:
  // the staircases beyond that are left out here too.
  std::mt19937 rng(20261222);
  std::uniform_real_distribution<double> unit(0, 1);
  int checked = 0;
  size_t staircases = 0, most = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int rows = 6 + int(rng() % 5), topRows = 3 + int(rng() % 3), width = 1 + int(rng() % 2);
    Maps45 maps = baseMaps(2 * width, rows, topRows);
    for (int j = 0; j < rows; ++j)
      for (int i = 0; i < 2 * width; ++i) {
        if (unit(rng) < 0.4) continue;
        const double facing = unit(rng);
        const float ny = facing < 0.4 ? 0.0f : facing < 0.8 ? 1.0f : 0.7071f;
        const float nz = facing < 0.4 ? 1.0f : facing < 0.8 ? 0.0f : 0.7071f;
        showModel(maps, i, j, 6 * unit(rng), ny, nz);
      }
    for (float& d : maps.frontDepthMm) d = unit(rng) < 0.5 ? 0.0f : float(6 * unit(rng));
    const GridShape g = shapeOf(maps, topRows, 8 + int(rng() % 5), 1 + int(rng() % 2));
    SliceSettings s;
    s.gapMm = 0.5, s.stripGapMm = 1;
    s.bandCostMm2 = 4 * unit(rng), s.coherenceCostMm = unit(rng), s.frontWeight = unit(rng);
    s.surfaceMissCostMm = 2 * unit(rng), s.contourCostMm2 = 3 * unit(rng), s.cutCostMm2 = 3 * unit(rng);
    const std::vector<Strip> strips{{0, width - 1}, {width, 2 * width - 1}};
    const std::vector<bool> box{unit(rng) < 0.3, unit(rng) < 0.3};
    const SliceGuides guides = guidesOf(maps);
    const PlaneGrid grid = sliceStrips(maps, guides, g, strips, box, s);
    std::vector<int32_t> left;
    for (size_t k = 0; k < strips.size(); ++k) {
      const std::vector<int32_t> dp = columnOf(grid, strips[k].first);
      INFO("trial " << trial << ", strip " << k << ", rows " << rows << ", topRows " << topRows << ", w_min "
                    << g.minWidthCells << (box[k] ? ", box" : ""));
      CHECK(isStaircase(g, dp, box[k]));
      double least = INFINITY;
      float deepest = 0;
      for (int j = 0; j < rows; ++j)
        for (int i = strips[k].first; i <= strips[k].last; ++i)
          if (maps.hitsModel(i, j)) deepest = std::max(deepest, maps.depthMm[g.cell(i, j)]);
      const int levels = std::min(g.closedCells + 1, int(std::ceil(deepest)) + 2 * g.minWidthCells + 2);
      std::vector<std::vector<int32_t>> all;
      for (auto& keys : everyStaircase(g, g.closedCells, box[k])) {
        bool searched = true;
        for (int j = 0; j < rows; ++j) {
          const int32_t key = keys[size_t(j)];
          if (key != F) searched = searched && (isV(key) ? levelOf(key) : levelOf(key) - (topRows - j)) < levels;
        }
        if (searched) all.push_back(std::move(keys));
      }
      for (const auto& keys : all) least = std::min(least, staircaseCost(maps, guides, g, strips[k], box[k], s, left, keys));
      const double dpCost = staircaseCost(maps, guides, g, strips[k], box[k], s, left, dp);
      INFO("DP " << dpCost << ", least of " << all.size() << " staircases " << least);
      REQUIRE(std::isfinite(least));
      CHECK(dpCost <= least + 1e-9 * (1 + least));
      staircases += all.size(), most = std::max(most, all.size());
      ++checked;
      left = dp;
    }
  }
  CHECK(checked == 800);
  INFO(staircases << " staircases, at most " << most << " in a strip");
  CHECK(staircases > 8 * 800);  // the strips have real choices
  CHECK(most >= 50);
}

TEST_CASE("cutHoles cuts a window of 8 cells out of a wall, and leaves one of 6 solid", "[stages]") {
  // 8 columns, 10 rows, topRows 7, w_min 1. Every column is B (row 0), H6 (row 1), V1 (rows
  // 2-7), F (rows 8-9): folds at boundaries 1 (6 - 0 == 7 - 1), 2 (6 - 1 == 7 - 2) and 8. The
  // model is a wall at depth 1 mm on rows 2-7 under its top (row 1), with a window on rows 4-5,
  // columns 2-5, through which both views see the back. Those 8 cells are at least w_min inside
  // V1 (rows 3-6 and columns 1-6 are all V1), below the model's top, 1 mm > gap 0.5 off the
  // model, and the window is enclosed by the model (no path past it to the card's edge): one
  // opening of 8 = 2 (2 w_min)^2 cells, cut (kHoleKey). Nothing opens below it: F shows the
  // wall's rows 6-7 at s = -0.5, 0.5, not within the gap of 1. A window of columns 2-4 (6
  // cells) is below two 2 w_min squares and stays solid.
  const auto wall = [](int lastWindowColumn) {
    Maps45 maps = baseMaps(8, 10, 7);
    for (int i = 0; i < 8; ++i) {
      showModel(maps, i, 1, 0.5, 1, 0);
      for (int j = 2; j <= 7; ++j) {
        const bool window = i >= 2 && i <= lastWindowColumn && (j == 4 || j == 5);
        if (!window) showModel(maps, i, j, 1, 0, 1);
      }
      for (int k = 1; k <= 6; ++k) {
        const bool window = i >= 2 && i <= lastWindowColumn && (k == 3 || k == 4);
        maps.frontDepthMm[size_t(k) * 8 + size_t(i)] = window ? 0.0f : 1.0f;
      }
    }
    return maps;
  };
  const std::vector<int32_t> column{B, H(6), V(1), V(1), V(1), V(1), V(1), V(1), F, F};
  {
    const Maps45 maps = wall(5);
    const GridShape g = shapeOf(maps, 7, 10, 1);
    PlaneGrid grid = uniformGrid(g, column);
    const std::vector<Hole> holes = cutHoles(grid, maps, openingGuides(maps), 0.5);
    REQUIRE(holes.size() == 1);
    CHECK(holes[0].first == 2);
    CHECK(holes[0].last == 5);
    CHECK(holes[0].cells == 8);
    for (int j = 0; j < 10; ++j)
      for (int i = 0; i < 8; ++i) {
        const bool window = i >= 2 && i <= 5 && (j == 4 || j == 5);
        INFO("cell " << i << ", " << j);
        CHECK(grid.keys[g.cell(i, j)] == (window ? kHoleKey : column[size_t(j)]));
      }
  }
  const Maps45 maps = wall(4);
  PlaneGrid grid = uniformGrid(shapeOf(maps, 7, 10, 1), column);
  const PlaneGrid before = grid;
  CHECK(cutHoles(grid, maps, openingGuides(maps), 0.5).empty());
  CHECK(grid.keys == before.keys);
}

TEST_CASE("addSills folds a flap out of the V under an opening, held by a post to the H above", "[stages]") {
  // 6 columns, 11 rows, topRows 6, w_min 1, pitch 1: every column B (row 0), H5 (rows 1-3: the
  // ring's top, shown exactly: s = j - 0.5), V3 (rows 4-8: its front wall at depth 3), F (rows
  // 9-10), with an opening cut on rows 4-5 of columns 1-4 (both views see the back there). Under
  // it, row 6 shows a surface facing up at depth 3, height 3 - 0.5 = 2.5 mm (the ring's inner
  // bottom), which V3 cannot show. An H within the surface tolerance (1 mm) of 2.5 mm is level
  // 2 or 3; level 2 comes first. The flap H2 folds onto V3 at boundary 7 (2 - 3 == 6 - 7) and
  // its back edge is at depth 1 (the contour jump, 2 mm, less a pitch), boundary 5: rows 5-6 of
  // columns 1-4. The post V1, at the flap's first column (both ends hide the same 2 cells of
  // H5), rises from row 4 to boundary 2, where H5 is 1 deep (5 - 1 == 6 - 2). The flap shows 4
  // cells V3 did not, the post hides 2 of H5: kept, 11 cells changed.
  Maps45 maps = baseMaps(6, 11, 6);
  const auto opening = [](int i, int j) { return i >= 1 && i <= 4 && (j == 4 || j == 5); };
  for (int i = 0; i < 6; ++i) {
    for (int j = 1; j <= 3; ++j) showModel(maps, i, j, j - 0.5, 1, 0);
    for (int j = 4; j <= 8; ++j)
      if (!opening(i, j)) showModel(maps, i, j, 3, 0, 1);
    if (i >= 1 && i <= 4) showModel(maps, i, 6, 3, 1, 0);
  }
  const GridShape g = shapeOf(maps, 6, 12, 1);
  PlaneGrid grid = uniformGrid(g, {B, H(5), H(5), H(5), V(3), V(3), V(3), V(3), V(3), F, F});
  for (int i = 1; i <= 4; ++i)
    for (int j = 4; j <= 5; ++j) grid.keys[g.cell(i, j)] = kHoleKey;
  const PlaneGrid before = grid;
  const std::vector<Sill> sills = addSills(grid, maps, false);
  REQUIRE(sills.size() == 1);
  const Sill& s = sills[0];
  CHECK(s.first == 1);
  CHECK(s.last == 4);
  CHECK(s.postFirst == 1);
  CHECK(s.postLast == 1);
  CHECK(s.heightMm == 2);
  CHECK(s.backDepthMm == 1);
  CHECK(s.cells == 11);
  const int32_t O = kHoleKey;
  CHECK(columnOf(grid, 1) == std::vector<int32_t>{B, H(5), V(1), V(1), V(1), H(2), H(2), V(3), V(3), F, F});
  for (int i = 2; i <= 4; ++i)
    CHECK(columnOf(grid, i) == std::vector<int32_t>{B, H(5), H(5), H(5), O, H(2), H(2), V(3), V(3), F, F});
  CHECK(columnOf(grid, 0) == columnOf(before, 0));
  CHECK(columnOf(grid, 5) == columnOf(before, 5));
}

TEST_CASE("smoothHoleOutlines moves a window's outline onto the model's contour half a pitch off it", "[stages]") {
  // A wall like the cutHoles case's, larger: 14 columns, 24 rows, topRows 12, pitch 1; every
  // column B (row 0), H11 (row 1), V1 (rows 2-12), F (rows 13-23: the closed card, 12 mm, holds
  // H11 1 mm deep). The window cut is columns 3-10, rows 4-10: plan x in [3, 11], u in [1, 8]
  // (u = 12 - j at row j's top edge). The model's outline of it, a rectangle 0.5 mm inside
  // (x in [3.5, 10.5], u in [1.5, 7.5]), runs within 0.75 pitch of every staircase point, so
  // they all move onto it. The fewest edges that stay within two pitches of them are 4 (no
  // triangle comes within 2 mm of all four corners of a 7 x 6 rectangle); chords between the
  // moved points within 1.75 pitches of them may cut two corners, as here, by up to a pitch:
  // 4 corners on the rectangle, every point of it within 2 mm of the new ring. It stays 2.5 mm
  // and more from the V's outer edges, and the card still passes both checks: one hole smoothed.
  Maps45 maps = baseMaps(14, 24, 12);
  const auto window = [](int i, int j) { return i >= 3 && i <= 10 && j >= 4 && j <= 10; };
  for (int i = 0; i < 14; ++i) {
    showModel(maps, i, 1, 0.5, 1, 0);
    for (int j = 2; j <= 12; ++j)
      if (!window(i, j)) showModel(maps, i, j, 1, 0, 1);
  }
  PlanPolyline outline;
  outline.points = {3.5, 1.5, 10.5, 1.5, 10.5, 7.5, 3.5, 7.5, 3.5, 1.5};
  maps.contours = {outline};
  const GridShape g = shapeOf(maps, 12, 24, 1);
  std::vector<int32_t> column(24, F);
  column[0] = B, column[1] = H(11);
  for (int j = 2; j <= 12; ++j) column[size_t(j)] = V(1);
  PlaneGrid grid = uniformGrid(g, column);
  for (int i = 0; i < 14; ++i)
    for (int j = 0; j < 24; ++j)
      if (window(i, j)) grid.keys[g.cell(i, j)] = kHoleKey;
  auto built = buildChecked(grid, CheckOptions{});
  REQUIRE(built.isOk());
  INFO(built.value().why);
  REQUIRE(built.value().valid);
  size_t smoothed = 0;
  const Plan plan = smoothHoleOutlines(built.value().plan, maps, CheckOptions{}, smoothed);
  CHECK(smoothed == 1);
  REQUIRE(plan.holes.size() == 1);
  const PlanRing& ring = plan.holes[0].outer;
  CHECK(ring.size() == 4);
  const auto onRectangle = [](PlanPoint p) {
    const bool side = std::fabs(p.x - 3.5) < 1e-9 || std::fabs(p.x - 10.5) < 1e-9;
    const bool edge = std::fabs(p.u - 1.5) < 1e-9 || std::fabs(p.u - 7.5) < 1e-9;
    return (side && p.u > 1.5 - 1e-9 && p.u < 7.5 + 1e-9) || (edge && p.x > 3.5 - 1e-9 && p.x < 10.5 + 1e-9);
  };
  for (const PlanPoint& p : ring) {
    INFO("corner " << p.x << ", " << p.u);
    CHECK(onRectangle(p));
  }
  for (double t = 0; t <= 26; t += 0.5) {  // around the rectangle's perimeter of 26 mm
    const PlanPoint p = t <= 7 ? PlanPoint{3.5 + t, 1.5} : t <= 13 ? PlanPoint{10.5, 1.5 + (t - 7)}
                      : t <= 20 ? PlanPoint{10.5 - (t - 13), 7.5} : PlanPoint{3.5, 7.5 - (t - 20)};
    double nearest = INFINITY;
    for (size_t k = 0; k < ring.size(); ++k)
      nearest = std::min(nearest, pointSegmentDistance(p, ring[k], ring[(k + 1) % ring.size()]));
    INFO("contour point " << p.x << ", " << p.u);
    CHECK(nearest <= 2.0);
  }
}
