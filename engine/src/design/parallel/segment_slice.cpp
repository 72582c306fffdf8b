// Per-segment slicing (thesis Ch. 3, spec 3.4 and 4.3): the x-slices are placed per surface
// segment, where that segment's own profile or outline changes, and each strip's staircase is
// fitted, row by row, to the segment it shows there rather than to the median over all the
// strip's cells.
//
// Why: the strip fit (slice.cpp) takes one median per row over the whole strip, back and floor
// included, and splits strips only where whole columns differ or at large segments' edges. A
// part that covers less than half of a strip's columns in a row (a beak beside a head, an ear's
// rounded top, a leg) pulls that median to the base and vanishes, and a strip that straddles two
// segments gets a profile that is neither. Here a strip ends where some segment's outline (its first or last row in the
// column) or its depth profile moves by more than the gap, so strips follow the segments, and a
// row that shows the model in at least a third of its columns aims at the median of the
// segment most of those cells belong to. The staircase DP, connection (cut_holes.cpp, connect_patches.cpp),
// stabilisation and the exact checks are the strip fit's: only what the DP aims at changes, so
// every column stays a monotonic B-F path.
#include <algorithm>
#include <cmath>

#include "design_stages.h"

namespace popcard::detail {

namespace {

// A segment forces slices only when it holds at least this many minimum-width squares; smaller
// ones are specks the report counts, not features a cut is worth.
constexpr double kSlicedSegmentSquares = 1;

// A row aims at its segment when the model shows in at least this share of the strip's columns;
// below it the row is mostly base, and covering it would add more false surface than it shows.
constexpr double kSegmentRowShare = 1.0 / 3;

// Per column of a segment: its first and last row there (-1 if none), and its depth per row.
struct SegmentColumn {
  int top = -1, bottom = -1;
};

}  // namespace

std::vector<Strip> segmentStrips(const Maps45& maps, const Segmentation& segmentation, const GridShape& shape,
                                 const SliceSettings& settings) {
  const int w = shape.minWidthCells;
  std::vector<bool> boundary(size_t(shape.columns) + 1, false);
  const double minCells = kSlicedSegmentSquares * double(w) * double(w);
  const double pitch = shape.pitchMm;
  // Rows of a segment's outline may move by this much before a slice is due: the gap, seen in
  // the plan, and never less than one band.
  const int outlineRows = std::max(w, int(std::ceil(settings.stripGapMm / pitch)));
  for (const Segment& s : segmentation.segments) {
    if (s.isBase || double(s.cellCount) < minCells) continue;
    boundary[size_t(s.minColumn)] = true;
    boundary[size_t(s.maxColumn) + 1] = true;
    const auto columnOf = [&](int i) {
      SegmentColumn c;
      for (int j = s.minRow; j <= s.maxRow; ++j)
        if (segmentation.segmentOfCell[shape.cell(i, j)] == s.id) {
          if (c.top < 0) c.top = j;
          c.bottom = j;
        }
      return c;
    };
    // Within the segment, a slice where its outline or its depth leaves the current strip's
    // first column's (spec 3.4 (ii), per segment: the offset jump between strips stays under the
    // gap, and the strip keeps the segment's contour to within a band).
    int start = s.minColumn;
    SegmentColumn first = columnOf(start);
    for (int i = s.minColumn + 1; i <= s.maxColumn; ++i) {
      const SegmentColumn c = columnOf(i);
      bool moved = c.top < 0 || first.top < 0 || std::abs(c.top - first.top) > outlineRows ||
                   std::abs(c.bottom - first.bottom) > outlineRows;
      if (!moved) {
        int differing = 0;
        for (int j = std::max(c.top, first.top); j <= std::min(c.bottom, first.bottom); ++j) {
          const size_t a = shape.cell(i, j), b = shape.cell(start, j);
          if (segmentation.segmentOfCell[a] == s.id && segmentation.segmentOfCell[b] == s.id &&
              std::fabs(maps.depthMm[a] - maps.depthMm[b]) > settings.stripGapMm)
            ++differing;
        }
        moved = differing > w;
      }
      if (moved && i - start >= w) {
        boundary[size_t(i)] = true;
        start = i;
        first = c;
      }
    }
  }
  std::vector<Strip> strips;
  int start = 0;
  for (int c = 1; c < shape.columns; ++c)
    if (c - start >= w && boundary[size_t(c)]) {
      strips.push_back({start, c - 1});
      start = c;
    }
  strips.push_back({start, shape.columns - 1});
  if (strips.size() > 1 && strips.back().last - strips.back().first + 1 < w) {
    strips[strips.size() - 2].last = strips.back().last;
    strips.pop_back();
  }
  return strips;
}

std::vector<std::vector<float>> segmentTargets(const Maps45& maps, const Segmentation& segmentation,
                                               const GridShape& shape, const std::vector<Strip>& strips) {
  std::vector<std::vector<float>> targets(strips.size(), std::vector<float>(size_t(shape.rows)));
  std::vector<float> depths;
  std::vector<std::pair<int32_t, float>> model;
  for (size_t s = 0; s < strips.size(); ++s) {
    const Strip& strip = strips[s];
    const int width = strip.last - strip.first + 1;
    for (int j = 0; j < shape.rows; ++j) {
      depths.clear();
      model.clear();
      for (int i = strip.first; i <= strip.last; ++i) {
        const size_t c = shape.cell(i, j);
        depths.push_back(maps.depthMm[c]);
        if (maps.triangle[c] >= 0) model.emplace_back(segmentation.segmentOfCell[c], maps.depthMm[c]);
      }
      if (double(model.size()) >= kSegmentRowShare * width) {
        // The segment most of the row's model cells belong to (ties: the lower id), and the
        // median of its depths there.
        std::sort(model.begin(), model.end());
        int32_t best = model.front().first;
        size_t bestCount = 0;
        for (size_t a = 0; a < model.size();) {
          size_t b = a;
          while (b < model.size() && model[b].first == model[a].first) ++b;
          if (b - a > bestCount) best = model[a].first, bestCount = b - a;
          a = b;
        }
        depths.clear();
        for (const auto& [id, depth] : model)
          if (id == best) depths.push_back(depth);
      }
      const auto mid = depths.begin() + std::ptrdiff_t(depths.size() / 2);
      std::nth_element(depths.begin(), mid, depths.end());
      targets[s][size_t(j)] = *mid;
    }
  }
  return targets;
}

}  // namespace popcard::detail
