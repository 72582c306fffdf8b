// Sills: a surface that faces up and shows through an opening, behind the V under that opening
// (the inner bottom of a ring, a window sill seen from above), lies behind the V a descending
// staircase would have to come down from, so no column can show it. The opening already cuts
// those columns, though, and the V below it can give up a flap: an H at that surface's height,
// folded back on the V at its front edge. Alone the flap would swing; a post w_min wide, a V at
// the flap's back edge rising through the opening to the H above it, holds it. Flap and post are
// two patches hinged on three parallel lines to parts the rest of the card holds: a linkage with
// no freedom left. The exact checks confirm it on every card.
#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "design_stages.h"
#include "numbers.h"
#include "popcard/fidelity.h"

namespace popcard::detail {

namespace {

// The designer's own reading of "shows the model": the metrics' tolerances.
constexpr FidelityOptions kMetrics{};

struct Candidate {
  int column = 0;
  int frontLevel = 0;   ///< depth of the V the cell lies on, pitches
  double heightMm = 0;  ///< height at which an H shows the cell exactly
};

// One opening's sill: rows [topRow, hingeRow) of columns [first, last] become the flap, the
// post's columns become its V from postTopRow down to the flap.
struct SillLayout {
  int first = 0, last = 0, topRow = 0, hingeRow = 0;
  int postFirst = 0, postTopRow = 0;
  int32_t flapKey = 0, postKey = 0;
};

}  // namespace

std::vector<Sill> addSills(PlaneGrid& grid, const Maps45& maps, bool centredPost) {
  const GridShape& g = grid.shape;
  const int w = g.minWidthCells;
  const double p = g.pitchMm, tolerance = kMetrics.surfaceToleranceMm;
  const float normalCos = float(std::cos(kMetrics.surfaceNormalDeg * kPi / 180));
  const auto showsWell = [&](int32_t key, int i, int j) {
    const size_t c = g.cell(i, j);
    if (key == kHoleKey || maps.triangle[c] < 0) return false;
    const float facing = maps.normals[3 * c + (isV(key) ? 2 : 1)];
    return facing >= normalCos && std::fabs(cellDepthMm(g, key, j) - double(maps.depthMm[c])) <= tolerance;
  };

  // The openings: 4-connected components of cut-out cells.
  std::vector<bool> seen(grid.keys.size(), false);
  std::vector<std::vector<size_t>> openings;
  for (size_t c = 0; c < grid.keys.size(); ++c) {
    if (grid.keys[c] != kHoleKey || seen[c]) continue;
    seen[c] = true;
    openings.push_back({c});
    floodCells(g, {c}, [&](size_t n, int, int) {
      if (grid.keys[n] != kHoleKey || seen[n]) return false;
      seen[n] = true;
      openings.back().push_back(n);
      return true;
    });
  }

  std::vector<Sill> sills;
  for (const std::vector<size_t>& cells : openings) {
    // The opening's lowest row per column, and the cells facing up on the V under it.
    std::map<int, int> bottom;
    for (const size_t c : cells) {
      const int i = int(c % size_t(g.columns)), j = int(c / size_t(g.columns));
      auto [at, fresh] = bottom.emplace(i, j);
      if (!fresh) at->second = std::max(at->second, j);
    }
    std::vector<Candidate> candidates;
    for (const auto& [i, lowest] : bottom) {
      if (lowest + 1 >= g.rows) continue;
      const int32_t front = grid.keys[g.cell(i, lowest + 1)];
      if (!isV(front) || front == kBackKey) continue;
      for (int j = lowest + 1; j < g.rows && grid.keys[g.cell(i, j)] == front; ++j) {
        const size_t c = g.cell(i, j);
        if (maps.triangle[c] >= 0 && maps.normals[3 * c + 1] >= normalCos)
          candidates.push_back({i, levelOf(front), double(maps.depthMm[c]) + maps.cellU(j)});
      }
    }
    // The flap's plane: the (front V, H height) that shows most of them within the tolerance.
    std::map<std::pair<int, int>, int> votes;
    for (const Candidate& k : candidates)
      for (int level = int(std::ceil((k.heightMm - tolerance) / p)); level * p <= k.heightMm + tolerance; ++level)
        ++votes[{k.frontLevel, level}];
    if (votes.empty()) continue;
    const auto best =
        std::max_element(votes.begin(), votes.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    const auto [frontLevel, flapLevel] = best->first;
    if (best->second < 2 * w * w) continue;  // less than the smallest opening cutHoles makes

    SillLayout sill;
    sill.flapKey = hKey(flapLevel);
    sill.first = g.columns, sill.last = -1;
    for (const Candidate& k : candidates) {
      if (k.frontLevel != frontLevel || std::fabs(flapLevel * p - k.heightMm) > tolerance) continue;
      sill.first = std::min(sill.first, k.column);
      sill.last = std::max(sill.last, k.column);
    }
    // The flap meets its V where that V is flapLevel high: the row boundary at u = flap - front.
    sill.hingeRow = foldBoundary(g, frontLevel, flapLevel);
    // Its back edge: so near the back that the post shows in neither view as an edge against
    // the back it stands before (a post further forward hides more of the opening's outline).
    const int backLevel = std::max(1, int(std::ceil(kMetrics.contourDepthJumpMm / p)) - 1);
    sill.topRow = foldBoundary(g, backLevel, flapLevel);
    if (backLevel >= frontLevel || sill.topRow < 0 || sill.hingeRow <= sill.topRow || sill.hingeRow >= g.rows) continue;
    sill.postKey = vKey(backLevel);
    while (sill.last - sill.first + 1 < w) {  // at least w_min wide, inside the opening's columns
      if (bottom.count(sill.last + 1)) ++sill.last;
      else if (bottom.count(sill.first - 1)) --sill.first;
      else break;
    }
    if (sill.last - sill.first + 1 < w) continue;

    // Each flap column: under the opening, the same V down to the hinge and below it; the
    // flap's rows V or opening, and fit for its plane (V2, V5).
    const int32_t frontKey = vKey(frontLevel);
    bool fits = true;
    for (int i = sill.first; i <= sill.last && fits; ++i) {
      const auto lowest = bottom.find(i);
      fits = lowest != bottom.end() && grid.keys[g.cell(i, sill.hingeRow)] == frontKey;
      for (int j = fits ? lowest->second + 1 : 0; fits && j < sill.hingeRow; ++j)
        fits = grid.keys[g.cell(i, j)] == frontKey;
      for (int j = sill.topRow; fits && j < sill.hingeRow; ++j) {
        const int32_t k = grid.keys[g.cell(i, j)];
        fits = (k == frontKey || k == kHoleKey) && structurePlaneFits(g, false, flapLevel, j);
      }
    }
    if (!fits) continue;

    // The post, at the flap's end where it hides less: a V at the back edge's depth from the
    // flap up to the H above, which it meets where that H is exactly that deep.
    long bestLoss = 0;
    bool placed = false;
    // A mirror-symmetric card's post stands in the flap's middle, where its mirror image is.
    const int middle = (sill.first + sill.last + 1 - w) / 2;
    const std::vector<int> ends = centredPost ? std::vector<int>{middle} : std::vector<int>{sill.first, sill.last - w + 1};
    for (const int postFirst : ends) {
      long loss = 0;
      int32_t top = kHoleKey;
      int topRow = -1;
      bool ok = true;
      for (int i = postFirst; i < postFirst + w && ok; ++i) {
        int j = sill.topRow - 1;
        for (; j >= 0; --j) {
          const int32_t k = grid.keys[g.cell(i, j)];
          const bool becomesPost = k == kHoleKey || (isV(k) && levelOf(k) > backLevel) ||
                                   (!isV(k) && j >= foldBoundary(g, backLevel, levelOf(k)));
          if (!becomesPost) break;
          ok = ok && structurePlaneFits(g, true, backLevel, j);
          loss += long(showsWell(k, i, j)) - long(showsWell(sill.postKey, i, j));
        }
        const int32_t k = j >= 0 ? grid.keys[g.cell(i, j)] : kBackKey;
        ok = ok && !isV(k) && j + 1 == foldBoundary(g, backLevel, levelOf(k)) &&
             (top == kHoleKey || (k == top && j + 1 == topRow));
        top = k;
        topRow = j + 1;
      }
      if (ok && (!placed || loss < bestLoss)) {
        placed = true;
        bestLoss = loss;
        sill.postFirst = postFirst;
        sill.postTopRow = topRow;
      }
    }
    if (!placed) continue;

    // The flap's rows take its plane; in its other columns, the V left between it and the
    // opening is cut out with the opening; the post's columns take the post's plane above it.
    const auto after = [&](int i, int j) {
      if (j >= sill.topRow) return sill.flapKey;
      return i >= sill.postFirst && i < sill.postFirst + w ? sill.postKey : kHoleKey;
    };
    const auto firstRow = [&](int i) {
      if (i >= sill.postFirst && i < sill.postFirst + w) return sill.postTopRow;
      return std::min(sill.topRow, bottom[i] + 1);
    };
    long gained = 0;
    for (int i = sill.first; i <= sill.last; ++i)
      for (int j = firstRow(i); j < sill.hingeRow; ++j)
        gained += long(showsWell(after(i, j), i, j)) - long(showsWell(grid.keys[g.cell(i, j)], i, j));
    if (gained <= 0) continue;

    size_t changed = 0;
    for (int i = sill.first; i <= sill.last; ++i)
      for (int j = firstRow(i); j < sill.hingeRow; ++j) {
        int32_t& k = grid.keys[g.cell(i, j)];
        changed += k != after(i, j);
        k = after(i, j);
      }
    sills.push_back({sill.first, sill.last, sill.postFirst, sill.postFirst + w - 1, flapLevel * p, backLevel * p, changed});
  }
  return sills;
}

}  // namespace popcard::detail
