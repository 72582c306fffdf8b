// Patch generation and connection (spec 3.6-3.9) on a plane grid.
//
// The staircases of neighbouring strips connect wherever they chose the same plane: those
// cells are one piece of paper, so they become one patch (the "merge" of spec 3.8 for equal
// offsets). Splitting by 4-connectivity gives every patch one connected region, as
// planFromGrid requires. Fusing equal planes never breaks a column's B-F path (a column's
// planes are all different, so its path stays simple) and only adds rigidity.
#include <algorithm>
#include <vector>

#include "design_stages.h"
#include "union_find.h"

namespace popcard::detail {

Patches connectPatches(const PlaneGrid& grid) {
  const GridShape& g = grid.shape;
  Patches out;
  out.shape = g;
  out.labels.columns = g.columns;
  out.labels.rows = g.rows;
  out.labels.pitchMm = g.pitchMm;
  out.labels.uTopMm = g.topRows * g.pitchMm;
  out.labels.labels.assign(grid.keys.size(), LabelGrid::kNoPaper);

  // Components over runs of equal keys along the rows, not over cells: the planes change along a
  // row only at strip edges, and every stabilisation round labels the grid again. A run joins
  // the runs of the row above that it touches with the same key; each component's root is its
  // first run in raster order, so patch ids follow the order of first cells.
  struct Run {
    int first, last, row;
    int32_t key;
  };
  std::vector<Run> runs;
  std::vector<size_t> rowStart(size_t(g.rows) + 1);
  for (int j = 0; j < g.rows; ++j) {
    rowStart[size_t(j)] = runs.size();
    for (int i = 0; i < g.columns;) {
      const int32_t key = grid.keys[g.cell(i, j)];
      int last = i;
      while (last + 1 < g.columns && grid.keys[g.cell(last + 1, j)] == key) ++last;
      runs.push_back({i, last, j, key});
      i = last + 1;
    }
  }
  rowStart[size_t(g.rows)] = runs.size();
  UnionFind components(runs.size());
  for (int j = 1; j < g.rows; ++j) {
    size_t above = rowStart[size_t(j) - 1];
    for (size_t r = rowStart[size_t(j)]; r < rowStart[size_t(j) + 1]; ++r) {
      while (runs[above].last < runs[r].first) ++above;
      for (size_t a = above; a < rowStart[size_t(j)] && runs[a].first <= runs[r].last; ++a) {
        if (runs[a].key != runs[r].key || runs[r].key == kHoleKey) continue;
        const size_t ra = components.find(a), rr = components.find(r);
        components.join(std::max(ra, rr), std::min(ra, rr));
      }
    }
  }

  std::vector<int32_t> idOfRoot(runs.size(), LabelGrid::kNoPaper);
  const auto addPatch = [&](size_t run, PatchRole role) {
    const int32_t key = runs[run].key;
    const int32_t id = int32_t(out.patches.size());
    const Orientation o = isV(key) ? Orientation::V : Orientation::H;
    out.patches.push_back({id, role, {o, levelOf(key) * g.pitchMm}});
    out.keyOf.push_back(key);
    idOfRoot[components.find(run)] = id;
  };
  // Row 0 is back and the last row floor in every column (V5 leaves no structure there), so
  // each of B and F is one component.
  addPatch(rowStart[0], PatchRole::Back);
  addPatch(rowStart[size_t(g.rows) - 1], PatchRole::Floor);
  for (size_t r = 0; r < runs.size(); ++r) {
    if (runs[r].key == kHoleKey) continue;
    if (idOfRoot[components.find(r)] == LabelGrid::kNoPaper) addPatch(r, PatchRole::Structure);
    const int32_t id = idOfRoot[components.find(r)];
    for (int i = runs[r].first; i <= runs[r].last; ++i) out.labels.labels[g.cell(i, runs[r].row)] = id;
  }
  return out;
}

}  // namespace popcard::detail
