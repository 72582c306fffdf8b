// Coplanar extension: features a column's staircase cannot reach join the patch whose plane they
// lie in. A cross on a roof is the case in point: in the columns of its arms, the arm floats
// above the roof, and a descending staircase there would have to step back behind the arm to
// reach the roof again, so slicing drops the arm. In the plan, though, the arm's front is a
// side branch of the stem's V patch: same plane, next to it. Cut free on its other sides, it is
// the same rigid piece of paper as the stem, held by the stem's folds. A fence's bar between its
// posts is the same case, except that the floor between the bar and the central fold would then
// hang from that fold alone: the model shows the floor there, so it is cut out. Pieces only take
// paper from the back and the floor, never a fold: a bar across a facade would take the wall's
// cells and leave the wall below it hanging, so it stays as sliced.
#include <algorithm>
#include <cmath>
#include <vector>

#include "design_stages.h"
#include "numbers.h"
#include "popcard/fidelity.h"

namespace popcard::detail {

namespace {

// The designer's own reading of "shows the model": the metrics' surface angle.
constexpr double kNormalDeg = FidelityOptions{}.surfaceNormalDeg;

}  // namespace

Extension extendCoplanar(PlaneGrid& grid, const Maps45& maps, double gapMm) {
  const GridShape& g = grid.shape;
  const int w = g.minWidthCells;
  const float normalCos = float(std::cos(kNormalDeg * kPi / 180));
  const auto showsWell = [&](int32_t key, int j, size_t c) {
    return std::fabs(cellDepthMm(g, key, j) - double(maps.depthMm[c])) <= gapMm;
  };
  // Whether the cell's plane folds to the cell above or below it: taking the cell would cut that
  // fold, which may be all that holds a patch.
  const auto onFold = [&](int i, int j) {
    const int32_t here = grid.keys[g.cell(i, j)];
    return (j > 0 && foldsAt(g, grid.keys[g.cell(i, j - 1)], here, j)) ||
           (j + 1 < g.rows && foldsAt(g, here, grid.keys[g.cell(i, j + 1)], j + 1));
  };
  // A cell may join `key` where the model shows there a surface of that plane's orientation and
  // depth, and the plane it has now shows the model badly.
  const auto joinable = [&](int32_t key, int i, int j) {
    if (j == 0 || j + 1 == g.rows) return false;  // B's top row and F's bottom row stay theirs
    const size_t c = g.cell(i, j);
    const int32_t now = grid.keys[c];
    if ((now != kBackKey && now != kFloorKey) || maps.triangle[c] < 0 || !structurePlaneFits(g, isV(key), levelOf(key), j) || onFold(i, j))
      return false;
    const float facing = isV(key) ? maps.normals[3 * c + 2] : maps.normals[3 * c + 1];
    return facing >= normalCos && showsWell(key, j, c) && !showsWell(now, j, c);
  };

  const auto structure = [](int32_t key) { return key != kBackKey && key != kFloorKey && key != kHoleKey; };
  std::vector<int32_t> keys;
  for (int32_t key : grid.keys)
    if (structure(key)) keys.push_back(key);
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  std::vector<std::vector<size_t>> cellsOfKey(keys.size());
  for (size_t c = 0; c < grid.keys.size(); ++c)
    if (structure(grid.keys[c]))
      cellsOfKey[size_t(std::lower_bound(keys.begin(), keys.end(), grid.keys[c]) - keys.begin())].push_back(c);

  const std::vector<int32_t> before = grid.keys;
  Extension out;
  std::vector<uint8_t> grown(before.size(), 0), kept(before.size(), 0);
  std::vector<size_t> cells, piece;
  // What a joined piece walls off from the rest of B (or F), from `from` on: paper that would
  // hang from nothing. Where the model shows the base there too (the floor between a railing's
  // bar and the central fold), it is cut out instead, which shows the same; elsewhere the piece
  // is refused.
  std::vector<uint8_t> seen(before.size(), 0);
  const auto walledOff = [&](int32_t base, size_t from) {
    std::fill(seen.begin(), seen.end(), 0);
    seen[from] = 1;
    floodCells(g, {from}, [&](size_t n, int, int) {
      if (seen[n] || grid.keys[n] != base) return false;
      seen[n] = 1;
      return true;
    });
    std::vector<size_t> off;
    for (size_t c = 0; c < grid.keys.size(); ++c)
      if (grid.keys[c] == base && !seen[c]) off.push_back(c);
    return off;
  };
  for (size_t k = 0; k < keys.size(); ++k) {
    const int32_t key = keys[k];
    const std::vector<size_t>& seeds = cellsOfKey[k];
    // Grow from the plane's cells (as sliced) over joinable cells.
    cells.clear();
    floodCells(g, seeds, [&](size_t n, int i, int j) {
      if (grown[n] || !joinable(key, i, j)) return false;
      grown[n] = 1, cells.push_back(n);
      return true;
    });
    if (cells.empty()) continue;
    // Keep only what a w_min square fits around, inside the plane's cells and the grown ones,
    // so no sliver thinner than a patch joins.
    int i0 = g.columns, i1 = -1, j0 = g.rows, j1 = -1;
    for (size_t c : cells) {
      const int i = int(c % size_t(g.columns)), j = int(c / size_t(g.columns));
      i0 = std::min(i0, i), i1 = std::max(i1, i), j0 = std::min(j0, j), j1 = std::max(j1, j);
    }
    const auto inPlane = [&](int i, int j) {
      const size_t c = g.cell(i, j);
      return grown[c] || before[c] == key;
    };
    for (int j = std::max(0, j0 - w + 1); j <= std::min(j1, g.rows - w); ++j)
      for (int i = std::max(0, i0 - w + 1); i <= std::min(i1, g.columns - w); ++i) {
        bool full = true;
        for (int dj = 0; dj < w && full; ++dj)
          for (int di = 0; di < w && full; ++di) full = inPlane(i + di, j + dj);
        if (!full) continue;
        for (int dj = 0; dj < w; ++dj)
          for (int di = 0; di < w; ++di) {
            const size_t c = g.cell(i + di, j + dj);
            if (grown[c]) kept[c] = 1;
          }
      }
    // ... and still reaches the plane's cells through kept cells.
    floodCells(g, seeds, [&](size_t n, int, int) {
      if (kept[n] != 1) return false;
      kept[n] = 2;
      return true;
    });
    // Pieces, each of one kind: kept ones (2) join unless smaller than a square of twice w_min,
    // which would cost their cuts for a few cells of surface, as openings that small stay solid
    // (cutHoles); the rest (0) are too thin, and the report names those of a w_min square or more.
    const size_t minCells = size_t(2 * w) * size_t(2 * w);
    for (size_t seed : cells) {
      const uint8_t kind = kept[seed];
      if (kind > 2) continue;
      piece.assign(1, seed);
      kept[seed] = 3;
      int first = int(seed % size_t(g.columns)), last = first;
      floodCells(g, {seed}, [&](size_t n, int i, int) {
        if (!grown[n] || kept[n] != kind) return false;
        kept[n] = 3, piece.push_back(n);
        first = std::min(first, i), last = std::max(last, i);
        return true;
      });
      if (kind == 2 && piece.size() >= minCells) {
        for (size_t c : piece) grid.keys[c] = key;
        std::vector<size_t> off = walledOff(kBackKey, g.cell(0, 0));
        const std::vector<size_t> offFloor = walledOff(kFloorKey, g.cell(0, g.rows - 1));
        off.insert(off.end(), offFloor.begin(), offFloor.end());
        if (std::any_of(off.begin(), off.end(), [&](size_t c) { return maps.triangle[c] >= 0; })) {
          for (size_t c : piece) grid.keys[c] = before[c];
          continue;
        }
        out.joinedCells += piece.size();
        if (off.empty()) continue;
        CellRegion opening{g.columns, -1, off.size()};
        for (size_t c : off) {
          grid.keys[c] = kHoleKey;
          const int column = int(c % size_t(g.columns));
          opening.first = std::min(opening.first, column), opening.last = std::max(opening.last, column);
        }
        out.openings.push_back(opening);
      } else if (kind != 2 && piece.size() >= size_t(w) * size_t(w)) {
        out.thin.push_back({first, last, piece.size()});
      }
    }
    for (size_t c : cells) grown[c] = kept[c] = 0;
  }
  return out;
}

}  // namespace popcard::detail
