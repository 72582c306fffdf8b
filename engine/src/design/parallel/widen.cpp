// Thin parts widened (issue 27): a paper artist draws a leg, a post or a minaret thinner than
// the narrowest piece that can be cut at that narrowest width instead of leaving it out. The
// strips are at least w_min wide and fit their median profile, so a part narrower than half a
// strip vanishes from the fit; a band of the staircase is at least w_min rows, so a bar or a
// leg lying across the card thinner than that vanishes too. In the maps the fit reads, such a
// part is drawn w_min wide (across a row) or high (across a column), centred on it, wherever the
// cells it then covers see only the back or the floor. The metrics and the report still measure
// against the model's own maps.
#include <algorithm>

#include "design_stages.h"

namespace popcard::detail {

namespace {

// Along each line j of a view `positions` cells long and `lines` lines deep (a row, or a column
// seen transposed), runs of `solid` cells shorter than w. Those of a part thin over a length
// (their cells, 4-connected, span at least 2 w lines: a post, a leg, not the rounded top of a
// silhouette, whose narrow lines are only its first one or two) are widened to w cells,
// centred, when every cell that takes is `open` and no solid cell lies right beyond them: cells
// [from, first) and (last, to] of line j are to copy the run's nearer end. The others are
// blocked: widening them would touch something.
struct Run {
  int j, first, last, from, to;
};
struct Runs {
  std::vector<Run> widened, blocked;
};
template <typename Solid, typename Open>
Runs thinRuns(int positions, int lines, int w, Solid&& solid, Open&& open) {
  GridShape view;
  view.columns = positions;
  view.rows = lines;
  std::vector<Run> runs;
  std::vector<bool> free;
  std::vector<bool> thin(size_t(positions) * size_t(lines), false);
  for (int j = 0; j < lines; ++j)
    for (int i = 0; i < positions;) {
      if (!solid(i, j)) {
        ++i;
        continue;
      }
      int last = i;
      while (last + 1 < positions && solid(last + 1, j)) ++last;
      const int first = i;
      i = last + 1;
      const int width = last - first + 1;
      if (width >= w) continue;
      const int left = (w - width) / 2, right = w - width - left;
      const int from = first - left, to = last + right;
      bool clear = from >= 0 && to < positions && (from == 0 || !solid(from - 1, j)) &&
                   (to + 1 == positions || !solid(to + 1, j));
      for (int k = std::max(from, 0); k <= std::min(to, positions - 1) && clear; ++k)
        clear = (k >= first && k <= last) || open(k, j);
      runs.push_back({j, first, last, from, to});
      free.push_back(clear);
      for (int k = first; k <= last; ++k) thin[view.cell(k, j)] = true;
    }
  // The line span of each thin run's part.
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
  Runs out;
  for (size_t k = 0; k < runs.size(); ++k) {
    const Run& r = runs[k];
    const auto id = size_t(part[view.cell(r.first, r.j)]);
    if (bottom[id] - top[id] + 1 >= 2 * w) (free[k] ? out.widened : out.blocked).push_back(r);
  }
  return out;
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
  const auto model45 = [&](int i, int j) { return maps.triangle[cell(i, j)] >= 0; };
  const auto base45 = [&](int i, int j) { return maps.triangle[cell(i, j)] < 0; };
  // The front view sees the back where its depth is 0.
  const auto modelFront = [&](int i, int k) { return maps.frontDepthMm[cell(i, k)] > 0; };
  const auto backFront = [&](int i, int k) { return maps.frontDepthMm[cell(i, k)] <= 0; };
  const Runs rows45 = thinRuns(columns, maps.rows, minWidthCells, model45, base45);
  const Runs rowsFront = thinRuns(columns, maps.frontRows, minWidthCells, modelFront, backFront);
  // Across columns: the same, with the view transposed (a run's line is its column).
  const auto across = [](auto&& f) { return [f](int j, int i) { return f(i, j); }; };
  const Runs columns45 = thinRuns(maps.rows, columns, minWidthCells, across(model45), across(base45));
  const Runs columnsFront = thinRuns(maps.frontRows, columns, minWidthCells, across(modelFront), across(backFront));
  Widened out;
  // Blocked runs of the 45-degree view, as the columns they span: each run its own region,
  // merged where they overlap, so a part is one region.
  std::vector<CellRegion> blocked;
  for (const Run& r : rows45.blocked) blocked.push_back({r.first, r.last, size_t(r.last - r.first + 1)});
  for (const Run& r : columns45.blocked) blocked.push_back({r.j, r.j, size_t(r.last - r.first + 1)});
  std::sort(blocked.begin(), blocked.end(), [](const CellRegion& a, const CellRegion& b) { return a.first < b.first; });
  for (const CellRegion& b : blocked)
    if (!out.blocked.empty() && b.first <= out.blocked.back().last + 1)
      out.blocked.back().last = std::max(out.blocked.back().last, b.last), out.blocked.back().cells += b.cells;
    else
      out.blocked.push_back(b);
  if (rows45.widened.empty() && columns45.widened.empty()) return out;  // most models: nothing to copy
  out.maps = maps;
  out.segmentation = segmentation;
  Maps45& m = out.maps;
  // The segments' extents follow, since strips break at them (chooseStrips). A cell widened
  // both across its row and its column takes the row's copy, made last.
  const auto copy45 = [&](size_t a, size_t b, int i, int j) {
    m.depthMm[b] = maps.depthMm[a];
    for (int k = 0; k < 3; ++k) m.normals[3 * b + size_t(k)] = maps.normals[3 * a + size_t(k)];
    if (m.triangle[b] < 0) ++out.cells;
    m.triangle[b] = maps.triangle[a];
    m.part[b] = maps.part[a];
    const int32_t id = segmentation.segmentOfCell[a];
    const int32_t was = out.segmentation.segmentOfCell[b];
    if (was != id) --out.segmentation.segments[size_t(was)].cellCount;
    out.segmentation.segmentOfCell[b] = id;
    Segment& s = out.segmentation.segments[size_t(id)];
    if (was != id) ++s.cellCount;
    s.minColumn = std::min(s.minColumn, i), s.maxColumn = std::max(s.maxColumn, i);
    s.minRow = std::min(s.minRow, j), s.maxRow = std::max(s.maxRow, j);
  };
  // Across a column a thin part shows a sliver of each of its faces (a rail's front, then its
  // top), none of them a band the fit can show; drawn w_min high in the plane of its most
  // front-facing cell (a V: that depth; an H: that height), it is one face that can be.
  for (const Run& r : columns45.widened) {
    const int i = r.j;
    int best = r.first;
    for (int k = r.first + 1; k <= r.last; ++k)
      if (maps.normals[3 * cell(i, k) + 2] > maps.normals[3 * cell(i, best) + 2]) best = k;
    const size_t a = cell(i, best);
    const bool facesFront = maps.normals[3 * a + 2] >= maps.normals[3 * a + 1];
    for (int k = r.from; k <= r.to; ++k) {
      if (k == best) continue;
      const size_t b = cell(i, k);
      copy45(a, b, i, k);
      if (!facesFront) m.depthMm[b] = float(double(maps.depthMm[a]) + maps.cellU(best) - maps.cellU(k));
    }
  }
  widen(rows45.widened, [&](int from, int to, int j) { copy45(cell(from, j), cell(to, j), to, j); });
  const auto copyFront = [&](size_t a, size_t b) {
    m.frontDepthMm[b] = maps.frontDepthMm[a];
    for (int n = 0; n < 3; ++n) m.frontNormals[3 * b + size_t(n)] = maps.frontNormals[3 * a + size_t(n)];
  };
  widen(columnsFront.widened, [&](int from, int to, int i) { copyFront(cell(i, from), cell(i, to)); });
  widen(rowsFront.widened, [&](int from, int to, int k) { copyFront(cell(from, k), cell(to, k)); });
  return out;
}

}  // namespace popcard::detail
