// Thin parts widened (issue 27): a paper artist draws a leg, a post or a minaret thinner than
// the narrowest piece that can be cut at that narrowest width instead of leaving it out. The
// strips are at least w_min wide and fit their median profile, so a part narrower than half a
// strip vanishes from the fit; in the maps the fit reads, such a part is drawn w_min wide,
// centred on it, wherever the cells it then covers see only the back or the floor. The metrics
// and the report still measure against the model's own maps.
#include <algorithm>

#include "design_stages.h"

namespace popcard::detail {

namespace {

// Along each row of a columns-wide view, runs of `solid` cells narrower than w with `open` cells
// (and no solid cell right beyond them) on both sides. Of those, the runs of a part thin over a
// length (their cells, 4-connected, span at least 2 w rows: a post, a leg, not the rounded top
// of a silhouette, whose narrow rows are only its first one or two) are widened to w cells,
// centred: cells [from, first) and (last, to] of row j are to copy the run's nearer end.
struct Run {
  int j, first, last, from, to;
};
template <typename Solid, typename Open>
std::vector<Run> thinRuns(int columns, int rows, int w, Solid&& solid, Open&& open) {
  std::vector<Run> runs;
  GridShape view;
  view.columns = columns;
  view.rows = rows;
  std::vector<bool> thin(size_t(columns) * size_t(rows), false);
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns;) {
      if (!solid(i, j)) {
        ++i;
        continue;
      }
      int last = i;
      while (last + 1 < columns && solid(last + 1, j)) ++last;
      const int first = i;
      i = last + 1;
      const int width = last - first + 1;
      if (width >= w) continue;
      const int left = (w - width) / 2, right = w - width - left;
      const int from = first - left, to = last + right;
      if (from < 0 || to >= columns) continue;
      bool free = (from == 0 || !solid(from - 1, j)) && (to + 1 == columns || !solid(to + 1, j));
      for (int k = from; k <= to && free; ++k) free = (k >= first && k <= last) || open(k, j);
      if (!free) continue;
      runs.push_back({j, first, last, from, to});
      for (int k = first; k <= last; ++k) thin[view.cell(k, j)] = true;
    }
  // The row span of each thin run's part.
  std::vector<int32_t> part(thin.size(), -1);
  std::vector<int> top, bottom;
  for (const Run& r : runs) {
    const size_t seed = view.cell(r.first, r.j);
    if (part[seed] >= 0) continue;
    const auto id = int32_t(top.size());
    top.push_back(r.j), bottom.push_back(r.j);
    part[seed] = id;
    floodCells(view, {seed}, [&](size_t n, int, int j) {
      if (!thin[n] || part[n] >= 0) return false;
      part[n] = id;
      top.back() = std::min(top.back(), j), bottom.back() = std::max(bottom.back(), j);
      return true;
    });
  }
  std::vector<Run> kept;
  for (const Run& r : runs) {
    const auto id = size_t(part[view.cell(r.first, r.j)]);
    if (bottom[id] - top[id] + 1 >= 2 * w) kept.push_back(r);
  }
  return kept;
}

template <typename Copy>
void widen(const std::vector<Run>& runs, Copy&& copy) {
  for (const Run& r : runs) {
    for (int k = r.from; k < r.first; ++k) copy(r.first, k, r.j);
    for (int k = r.last + 1; k <= r.to; ++k) copy(r.last, k, r.j);
  }
}

}  // namespace

Widened widenThinParts(const Maps45& maps, const Segmentation& segmentation, int minWidthCells) {
  const int columns = maps.columns;
  const auto cell = [columns](int i, int j) { return size_t(j) * size_t(columns) + size_t(i); };
  const std::vector<Run> runs45 = thinRuns(
      columns, maps.rows, minWidthCells, [&](int i, int j) { return maps.triangle[cell(i, j)] >= 0; },
      [&](int i, int j) { return maps.triangle[cell(i, j)] < 0; });
  // The front view sees the back where its depth is 0.
  const std::vector<Run> runsFront = thinRuns(
      columns, maps.frontRows, minWidthCells, [&](int i, int k) { return maps.frontDepthMm[cell(i, k)] > 0; },
      [&](int i, int k) { return maps.frontDepthMm[cell(i, k)] <= 0; });
  Widened out;
  if (runs45.empty()) return out;  // most models: nothing to copy
  out.maps = maps;
  out.segmentation = segmentation;
  Maps45& m = out.maps;
  // The segments' extents follow, since strips break at them (chooseStrips).
  widen(runs45, [&](int from, int to, int j) {
    const size_t a = cell(from, j), b = cell(to, j);
    m.depthMm[b] = maps.depthMm[a];
    for (int k = 0; k < 3; ++k) m.normals[3 * b + size_t(k)] = maps.normals[3 * a + size_t(k)];
    m.triangle[b] = maps.triangle[a];
    m.part[b] = maps.part[a];
    const int32_t id = segmentation.segmentOfCell[a];
    out.segmentation.segmentOfCell[b] = id;
    Segment& s = out.segmentation.segments[size_t(id)];
    ++s.cellCount, ++out.cells;
    s.minColumn = std::min(s.minColumn, to), s.maxColumn = std::max(s.maxColumn, to);
  });
  widen(runsFront, [&](int from, int to, int k) {
    const size_t a = cell(from, k), b = cell(to, k);
    m.frontDepthMm[b] = maps.frontDepthMm[a];
    for (int n = 0; n < 3; ++n) m.frontNormals[3 * b + size_t(n)] = maps.frontNormals[3 * a + size_t(n)];
  });
  return out;
}

}  // namespace popcard::detail
