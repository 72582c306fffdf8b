// The OA's images for the fidelity metrics when some patch is on neither a V nor an H plane
// (v-folds spec 8): every patch's triangles at 90 degrees are scan-converted with a depth
// buffer, since the plan is then no longer the 45-degree image.
#pragma once

#include <vector>

#include "popcard/plan.h"
#include "popcard/status.h"

namespace popcard::detail {

/// A grid image of the standing card: per cell (row-major, row 0 at the top) the depth value of
/// the front-most paper and its printed normal.
struct OaImage {
  std::vector<double> depth;
  std::vector<Point3> normal;
};

/// Rasterises the card at 90 degrees on a grid of columns x rows cells of `pitchMm` whose row 0
/// starts at v = vTopMm (cell centres at ((i + 0.5) pitch, vTop - (j + 0.5) pitch)).
/// view45: the 45-degree view, cell (x, u) with value s, the largest s for which (x, u + s, s)
/// is paper (ray along (0, -1, -1)); cells no paper covers keep `base` (depth, normal).
/// Otherwise the front view: cell (x, y) with value z, the paper nearest the viewer on +z.
/// Internal if a patch cannot be triangulated.
Result<OaImage> rasteriseCard(const Plan& plan, int columns, int rows, double pitchMm, double vTopMm, bool view45,
                              OaImage base);

}  // namespace popcard::detail
