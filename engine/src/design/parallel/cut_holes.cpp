// Holes (spec 3.5): where the model shows the back or the floor through an opening it encloses,
// the covering cells are cut out, and the V framing an opening gives its cells down to the H
// below where that H shows the model there (design_stages.h, cutHoles).
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "design_stages.h"

namespace popcard::detail {

OpeningGuides openingGuides(const Maps45& maps) {
  GridShape g;
  g.columns = maps.columns;
  g.rows = maps.rows;
  OpeningGuides guides;
  guides.topModelRow.assign(size_t(g.columns), g.rows);
  for (int j = g.rows - 1; j >= 0; --j)
    for (int i = 0; i < g.columns; ++i)
      if (maps.triangle[g.cell(i, j)] >= 0) guides.topModelRow[size_t(i)] = j;
  std::vector<bool> pastModel(maps.triangle.size());
  for (size_t c = 0; c < pastModel.size(); ++c) pastModel[c] = maps.triangle[c] < 0;
  guides.pastModelToEdge = reachedFromBorder(g, pastModel);
  guides.seenThrough = enclosedOpenings45(maps);
  for (size_t c = 0; c < pastModel.size(); ++c) guides.seenThrough[c] = guides.seenThrough[c] && !pastModel[c];
  for (int j = 0; j < g.rows; ++j)
    for (int i = 0; i < g.columns; ++i) guides.modelVolume += double(maps.depthMm[g.cell(i, j)]) - maps.baseDepthMm(j);
  return guides;
}

namespace {

// Below an opening, the model often shows a surface facing up (the step or floor seen between a
// colonnade's columns, a ring's inner bottom) that the V framing the opening hides down to its
// fold onto the H below. Where that H's plane shows every one of those cells within gapMm, in
// every column of the opening, the cells join the H: the opening then shows what the model
// shows through it, down to that surface, and the V keeps its folds beside the opening. Undone
// if the V would fall apart.
// Where the V runs on down to the floor instead (a wall that is also the front of a thin step,
// the columns standing back on it), no plane of that column shows the surface: the cells of
// it the V hides by more than gapMm are cut out with the opening, down to minWidthCells rows
// above the floor, so the gap opens down to the step's front.
void openDown(PlaneGrid& grid, const Maps45& maps, const std::vector<size_t>& opening, const std::vector<bool>& seenThrough,
              double gapMm) {
  const GridShape& g = grid.shape;
  std::vector<int> lowest(size_t(g.columns), -1);
  int first = g.columns, last = -1;
  for (size_t c : opening) {
    const int i = int(c % size_t(g.columns)), j = int(c / size_t(g.columns));
    lowest[size_t(i)] = std::max(lowest[size_t(i)], j);
    first = std::min(first, i), last = std::max(last, i);
  }
  std::vector<std::pair<size_t, int32_t>> taken;
  int32_t frame = -1;
  for (int i = first; i <= last; ++i) {
    if (lowest[size_t(i)] < 0 || lowest[size_t(i)] + 1 >= g.rows) return;
    const int top = lowest[size_t(i)] + 1;
    const int32_t v = grid.keys[g.cell(i, top)];
    if (v == kHoleKey || v == kBackKey || !isV(v) || (frame >= 0 && v != frame)) return;
    frame = v;
    int end = top;
    while (end + 1 < g.rows && grid.keys[g.cell(i, end + 1)] == v) ++end;
    if (end + 1 >= g.rows) return;
    const int32_t below = grid.keys[g.cell(i, end + 1)];
    if (!foldsAt(g, v, below, end + 1)) return;
    const auto hidden = [&](int j) {
      const size_t c = g.cell(i, j);
      return seenThrough[c] && std::fabs(cellDepthMm(g, v, j) - double(maps.depthMm[c])) > gapMm;
    };
    if (below == kFloorKey && hidden(top)) {
      for (int j = top; j + g.minWidthCells <= end && hidden(j); ++j) taken.emplace_back(g.cell(i, j), kHoleKey);
      continue;
    }
    for (int j = top; j <= end; ++j) {
      const size_t c = g.cell(i, j);
      if (std::fabs(cellDepthMm(g, below, j) - double(maps.depthMm[c])) > gapMm ||
          (below != kFloorKey && !structurePlaneFits(g, false, levelOf(below), j)))
        return;
      taken.emplace_back(c, below);
    }
  }
  if (taken.empty()) return;
  const Patches before = connectPatches(grid);
  const int32_t frameLabel = before.labels.labels[taken.front().first];
  for (const auto& [c, key] : taken) grid.keys[c] = key;
  const Patches after = connectPatches(grid);
  int32_t piece = -1;
  for (size_t c = 0; c < grid.keys.size(); ++c) {
    if (before.labels.labels[c] != frameLabel || grid.keys[c] != frame) continue;
    const int32_t now = after.labels.labels[c];
    if (piece >= 0 && now != piece) {
      for (const auto& [cell, key] : taken) grid.keys[cell] = frame;
      return;
    }
    piece = now;
  }
}

}  // namespace

std::vector<Hole> cutHoles(PlaneGrid& grid, const Maps45& maps, const OpeningGuides& guides, double gapMm) {
  const GridShape& g = grid.shape;
  const int w = g.minWidthCells;
  const Patches before = connectPatches(grid);
  const auto& label = before.labels.labels;
  const auto inside = [&](int i, int j) {
    const int32_t l = label[g.cell(i, j)];
    if (i < w || j < w || i + w >= g.columns || j + w >= g.rows) return false;
    for (int dj = -w; dj <= w; ++dj)
      for (int di = -w; di <= w; ++di)
        if (label[g.cell(i + di, j + dj)] != l) return false;
    return true;
  };
  // Only below the model's top in the column: above it a patch covers the base only where it
  // climbs to the model (the top H of a roof starts at the back), and cutting that out would
  // leave a frame of rims rather than show an opening.
  const std::vector<int>& topModelRow = guides.topModelRow;
  std::vector<bool> core(grid.keys.size(), false);
  for (int j = 0; j < g.rows; ++j)
    for (int i = 0; i < g.columns; ++i) {
      const size_t c = g.cell(i, j);
      const int32_t key = grid.keys[c];
      // Cells already cut (extendCoplanar frees an arm from the wall around it) are no paper to
      // open, and no patch to attribute an opening to.
      if (key == kBackKey || key == kFloorKey || key == kHoleKey || maps.triangle[c] >= 0 || j < topModelRow[size_t(i)])
        continue;
      // A V cell is seen from in front too, at front row j - level: cut it only where that
      // view also looks through to the back, or the hole would open the model's front.
      if (isV(key) && j >= levelOf(key) &&
          double(maps.frontDepthMm[size_t(j - levelOf(key)) * size_t(g.columns) + size_t(i)]) > gapMm)
        continue;
      if (std::fabs(cellDepthMm(g, key, j) - double(maps.depthMm[c])) > gapMm && inside(i, j)) core[c] = true;
    }
  // Openings as 4-connected regions of core cells.
  std::vector<int32_t> region(grid.keys.size(), -1);
  std::vector<Hole> holes;
  std::vector<std::vector<size_t>> cellsOf;
  for (size_t seed = 0; seed < core.size(); ++seed) {
    if (!core[seed] || region[seed] >= 0) continue;
    const int32_t id = int32_t(holes.size());
    const int column = int(seed % size_t(g.columns));
    holes.push_back({column, column, 0});
    cellsOf.emplace_back(1, seed);
    region[seed] = id;
    floodCells(g, {seed}, [&](size_t n, int i, int) {
      if (!core[n] || region[n] >= 0) return false;
      region[n] = id;
      cellsOf.back().push_back(n);
      holes.back().first = std::min(holes.back().first, i);
      holes.back().last = std::max(holes.back().last, i);
      return true;
    });
    holes.back().cells = cellsOf.back().size();
  }
  const std::vector<bool>& outside = guides.pastModelToEdge;
  std::vector<bool> keep(holes.size());
  for (size_t h = 0; h < holes.size(); ++h) {
    // An opening costs at least three or four cuts. Below two squares of side 2 w_min, what its
    // outline adds to the contours rarely pays for them (over the shared and assimp models at
    // 1, 0.5 and 0.25 mm, one such square instead left the torus' floor slivers and small
    // openings of the bunny and spider cut, with more cuts and no better contours).
    if (holes[h].cells < 2 * size_t(2 * w) * size_t(2 * w)) continue;
    // An opening the model encloses (a torus' hole, a window) shows the model's own outline.
    // One under an overhang mostly gives back the volume the wall down to the floor covers: it
    // is cut only if that pays for its cuts at the price the designer's score puts on them.
    // Contours are not counted. On the shared and assimp models at 1, 0.5 and 0.25 mm most such
    // openings give back 0.02-1.3 points; all cut, the bunny's and spider's scores were 4 and
    // 3 points worse, the torus' 1.4 better (of 261, for 8 more cuts at 0.5 mm). Under a slab
    // 10 mm thick floating 5 mm over the floor the opening gives back 5 points, 72 at 20 mm.
    const size_t open = size_t(std::count_if(cellsOf[h].begin(), cellsOf[h].end(), [&](size_t c) { return outside[c]; }));
    if (2 * open <= cellsOf[h].size()) {
      keep[h] = true;
      continue;
    }
    double covered = 0;
    for (size_t c : cellsOf[h])
      covered += std::fabs(cellDepthMm(g, grid.keys[c], int(c / size_t(g.columns))) - double(maps.depthMm[c]));
    keep[h] = 100 * covered / guides.modelVolume > kOpeningCuts * kScorePerCut;
  }
  if (std::none_of(keep.begin(), keep.end(), [](bool k) { return k; })) return {};  // nothing to undo
  // Cut, then undo every opening inside a patch that the cutting split.
  const std::vector<int32_t> solid = grid.keys;
  for (size_t h = 0; h < holes.size(); ++h)
    if (keep[h])
      for (size_t c : cellsOf[h]) grid.keys[c] = kHoleKey;
  const Patches after = connectPatches(grid);
  std::vector<int32_t> pieceOf(before.patches.size(), -1);
  std::vector<bool> split(before.patches.size(), false);
  for (size_t c = 0; c < label.size(); ++c) {
    const int32_t now = after.labels.labels[c];
    if (now == LabelGrid::kNoPaper) continue;
    int32_t& piece = pieceOf[size_t(label[c])];
    if (piece >= 0 && piece != now) split[size_t(label[c])] = true;
    piece = now;
  }
  std::vector<Hole> made;
  for (size_t h = 0; h < holes.size(); ++h) {
    if (!keep[h]) continue;
    if (split[size_t(label[cellsOf[h].front()])]) {
      for (size_t c : cellsOf[h]) grid.keys[c] = solid[c];
      continue;
    }
    made.push_back(holes[h]);
    openDown(grid, maps, cellsOf[h], guides.seenThrough, gapMm);
  }
  return made;
}

}  // namespace popcard::detail
