// What the print exports share about a colour map (exports.h): the check that it belongs on the
// plan's sheet, and where it lies.
#pragma once

#include <cmath>
#include <string>

#include "popcard/colour_map.h"
#include "popcard/plan.h"
#include "popcard/status.h"

namespace popcard::detail {

/// Ok when `map` has pixels that match its size and lies on the plan's sheet (within a pixel);
/// InvalidArgument naming the problem otherwise.
inline Status validateColourMap(const ColourMap& map, const Plan& plan) {
  if (map.columns <= 0 || map.rows <= 0 || !(map.pitchMm > 0) || !std::isfinite(map.pitchMm) ||
      map.rgb.size() != 3 * size_t(map.columns) * size_t(map.rows))
    return Status(ErrorCode::InvalidArgument, "the colour map is empty or its pixels disagree with its size");
  const double p = map.pitchMm, right = map.originXMm + map.columns * p, bottom = map.topUMm - map.rows * p;
  if (!(map.originXMm >= -p && right <= plan.widthMm + p && map.topUMm <= plan.backHeightMm + p &&
        bottom >= -plan.floorDepthMm - p))
    return Status(ErrorCode::InvalidArgument, "the colour map does not lie on the plan's sheet (rendered for another card?)");
  return Status::ok();
}

}  // namespace popcard::detail
