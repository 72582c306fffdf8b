// The naive height-field baseline: one box per column, labelled on the maps' own grid and handed
// to planFromGrid, which derives the folds and cuts exactly.
//
// Row layout of a box with h and d in whole cells and T = backHeight / pitch rows above the
// central fold: H(h) owns plan u in [h - d, h], i.e. rows [T - h, T - h + d); V(d) owns u in
// [-d, h - d], rows [T - h + d, T + d); B is above, F below. Its four pins (B-H, H-V, V-F and
// the card's own B-F) make a two-bar chain between two held bodies, hence rigid.
#include "popcard/baseline.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "popcard/plan_from_grid.h"

namespace popcard {

namespace {

constexpr int32_t kBackId = 0, kFloorId = 1;

}  // namespace

Result<Plan> designBaseline(const Maps45& maps, const Card& card, const BaselineOptions& options) {
  if (Status s = validateCard(card); !s.isOk()) return s;
  if (!(std::isfinite(options.columnWidthMm) && options.columnWidthMm > 0 && options.columnWidthMm <= 50))
    return Status(ErrorCode::InvalidArgument,
                  "BaselineOptions.columnWidthMm = " + std::to_string(options.columnWidthMm) + " is outside (0, 50]");
  const double pitch = maps.pitchMm;
  const size_t cells = size_t(maps.columns) * size_t(maps.rows);
  if (!(std::isfinite(pitch) && pitch > 0) ||
      maps.columns != int(std::ceil(card.widthMm / pitch - 1e-9)) ||
      maps.rows != int(std::ceil((card.backHeightMm + card.floorDepthMm) / pitch - 1e-9)) ||
      maps.depthMm.size() != cells || maps.triangle.size() != cells || maps.uTopMm != card.backHeightMm)
    return Status(ErrorCode::InvalidArgument, "maps do not match the card at their pitch (columns x rows, arrays, uTopMm)");
  const std::optional<int> backRows = wholePitches(card.backHeightMm, pitch);
  if (!backRows)
    return Status(ErrorCode::InvalidArgument, "card.backHeightMm is not a whole number of pitches (" +
                                                  std::to_string(pitch) + " mm): fold rows must lie on cell boundaries");
  const int top = *backRows;
  const int limit = int(std::floor(card.closedLimitMm() / pitch + 1e-9));
  if (limit < 2) return Status(ErrorCode::InvalidArgument, "the card's closed limit is under two pitches: no box fits");
  const int width = std::max(1, int(std::ceil(options.columnWidthMm / pitch - 1e-9)));

  LabelGrid grid;
  grid.columns = maps.columns;
  grid.rows = maps.rows;
  grid.pitchMm = pitch;
  grid.uTopMm = maps.uTopMm;
  grid.labels.assign(cells, kBackId);
  std::vector<GridPatch> patches{{kBackId, PatchRole::Back, {Orientation::V, 0}},
                                 {kFloorId, PatchRole::Floor, {Orientation::H, 0}}};
  for (int i0 = 0; i0 < maps.columns; i0 += width) {
    // The last column takes a remainder narrower than a whole column.
    const int i1 = maps.columns - (i0 + width) < width ? maps.columns : i0 + width;
    double yMax = -1, zMax = -1;
    for (int j = 0; j < maps.rows; ++j)
      for (int i = i0; i < i1; ++i) {
        const size_t c = size_t(j) * size_t(maps.columns) + size_t(i);
        if (maps.triangle[c] < 0) continue;
        yMax = std::fmax(yMax, maps.cellU(j) + maps.depthMm[c]);
        zMax = std::fmax(zMax, double(maps.depthMm[c]));
      }
    int h = 0, d = 0;
    if (yMax >= 0) {
      h = std::clamp(int(std::lround(yMax / pitch)), 1, limit - 1);
      d = std::clamp(int(std::lround(zMax / pitch)), 1, limit - h);
    }
    const int32_t hId = int32_t(patches.size()), vId = hId + 1;
    if (h > 0) {
      patches.push_back({hId, PatchRole::Structure, {Orientation::H, h * pitch}});
      patches.push_back({vId, PatchRole::Structure, {Orientation::V, d * pitch}});
    }
    for (int j = 0; j < maps.rows; ++j) {
      int32_t label = j < top ? kBackId : kFloorId;
      if (h > 0 && j >= top - h && j < top + d) label = j < top - h + d ? hId : vId;
      for (int i = i0; i < i1; ++i) grid.labels[size_t(j) * size_t(maps.columns) + size_t(i)] = label;
    }
    if (i1 == maps.columns) break;
  }
  return planFromGrid(grid, patches);
}

}  // namespace popcard
