// The colour map: the model's colours at each point of the flat sheet, for printing on the card.
// The 45-degree view of the open card is its flat plan (maps.h), so the point of the sheet at
// plan (x, u) is seen along the same ray (x, u + s, s) as the model point it stands for: the
// colour map is the model rendered along that ray, in plan coordinates, at print resolution.
// A patch that shows a model point only approximately (within the designer's gap) still takes
// that point's colour, because the sheet point and the model point share the ray.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "popcard/card.h"
#include "popcard/mesh.h"
#include "popcard/status.h"

namespace popcard {

struct ColourMapOptions {
  /// Pixel size in mm along x and u; finite, 0.05..2. Default 0.1 mm (254 dpi, the print
  /// resolution of a home printer's photo mode); coarser is faster (the time is about
  /// proportional to the pixels: 1 / pitch^2).
  double pitchMm = 0.1;
  /// sRGB colour of the sheet where no model part shows (the back and floor around the model).
  /// Default white, the card stock itself.
  std::array<uint8_t, 3> backgroundRgb{255, 255, 255};
  /// Baked shading from the model's smooth normals, 0..1: each colour is multiplied by
  /// 1 - shading x (1 - max(0, n . L)), L a light from above and in front of the card
  /// ((-0.3, 0.8, 0.52) normalised, card frame), so curved parts keep some of their shape in
  /// print. Default 0 (off): the flat colours of the model.
  double shading = 0;
  /// InvalidArgument (naming pitchMm) when the map would have more pixels. Default 40 million
  /// (the whole default card at 0.05 mm has 21 million; a 1 x 2 m card at 0.1 mm has 200).
  size_t maxPixels = 40'000'000;
};

/// An sRGB image in plan coordinates. It covers the model's plan bounding box widened by one
/// pixel on each side (clamped to the sheet), on a grid of pitchMm aligned with the sheet's top
/// left corner (x = 0, u = backHeightMm); everything outside it is the background colour, as is
/// its border, so an image viewer or texture clamped at its edges shows the background beyond.
/// Pixel (i, j) covers x in originXMm + [i, i + 1) pitchMm and u in topUMm - [j + 1, j) pitchMm;
/// row 0 is the top (largest u), as image files run.
struct ColourMap {
  int columns = 0;
  int rows = 0;
  double pitchMm = 0;
  double originXMm = 0;  ///< plan x of the left edge of column 0
  double topUMm = 0;     ///< plan u of the top edge of row 0
  std::vector<uint8_t> rgb;  ///< 3 bytes per pixel, index 3 (j columns + i)
  std::array<uint8_t, 3> backgroundRgb{255, 255, 255};
  ColourSources sources;  ///< what the colours came from (colourSources of the mesh)
  size_t modelPixels = 0;  ///< pixels where the model shows
  size_t distinctColours = 0;  ///< distinct RGB values, counted up to 257 (257: photographic)

  /// The colour at a plan point: the pixel holding it, the background outside the image.
  std::array<uint8_t, 3> at(double xMm, double uMm) const;
};

/// Renders `mesh` (the loader's, in its own units, with its colour fields) through
/// `modelToCardMm` (PlacedMesh::modelToCardMm or DesignReport::modelToCardMm: column-major 4 x 4,
/// a rotation times a uniform scale plus an offset) along the 45-degree view of `card`, at
/// pixel centres. The visible point is the one nearest the viewer (largest depth s = z) that
/// lies on the card's side of the back and the floor (y >= 0, z >= 0), as render45 sees the
/// clipped placed mesh; triangles seen edge-on show nothing. Its colour is the part's
/// baseColorFactor x texture x vertex colour (linear light, interpolated across the triangle;
/// textures bilinear or nearest per the sampler's filter, with a mipmap level for minified
/// textures when the sampler asks for one, and its wrap modes), times the shading, encoded to
/// sRGB; alpha is ignored (a card is opaque). A mesh without colour renders white.
/// InvalidArgument for a bad card or option (named), a matrix that is not 16 finite numbers,
/// mesh arrays whose lengths disagree (colours 4, texcoords 2 per vertex, partColours' textures
/// out of range), or a map over maxPixels; IndexOutOfRange for an index past the vertices.
/// Time: linear in triangles plus the pixels of their plan bounding boxes.
Result<ColourMap> renderColourMap(const Mesh& mesh, const std::array<double, 16>& modelToCardMm, const Card& card,
                                  const ColourMapOptions& options = {});

}  // namespace popcard
