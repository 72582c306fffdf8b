// Placing a model on the card: from the model's own frame (glTF: metres, +Y up, front +Z) into
// the card frame of the spec (mm; x along the central fold from 0 to widthMm, y height up the
// back, z depth forward along the floor).
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "popcard/card.h"
#include "popcard/mesh.h"
#include "popcard/status.h"

namespace popcard {

struct PlacementOptions {
  /// Rotation about the vertical axis (right-handed about +Y: 90 turns the model's front, +Z,
  /// to face +X), applied first; any finite value.
  double yawDeg = 0;
  /// Rotation about the fold axis (right-handed about +X: positive leans the model's top toward
  /// the viewer, +Z), after yaw; -90..90.
  double tiltDeg = 0;
  /// Uniform scale from model units to mm (glTF metres: 1000 keeps true size); finite, >= 0.
  /// 0 (default) = auto-fit: the largest scale for which the closed card holds the model
  /// (height + depth <= card.closedLimitMm() for every vertex, spec V5) and its x extent fits
  /// in widthMm, times fitMargin. Explicit offsets are taken into account by the fit.
  double scale = 0;
  double fitMargin = 0.9;   ///< share of the largest fitting size used by auto-fit; 0.1..1
  /// Explicit offsets in mm added after scaling (card = scale * rotated model + offset). By
  /// default (NaN) the model stands on the floor (min y = 0), touches the back (min z = 0) and
  /// its x extent is centred on widthMm / 2. Each is NaN or finite.
  double offsetXMm = std::numeric_limits<double>::quiet_NaN();
  double offsetYMm = std::numeric_limits<double>::quiet_NaN();
  double offsetZMm = std::numeric_limits<double>::quiet_NaN();
};

/// The model in card coordinates (mm), clipped to y >= 0, z >= 0, 0 <= x <= widthMm. Triangles
/// wholly inside keep their shared vertices; clipped ones become fans of fresh vertices (cut
/// points of a shared edge are bit-identical on both sides, so the surface stays watertight).
struct PlacedMesh {
  std::vector<double> positions;       ///< xyz interleaved, mm, card frame
  std::vector<uint32_t> indices;       ///< 3 per triangle
  std::vector<uint32_t> triangleParts; ///< part id per triangle (from Mesh::triangleParts)
  double scale = 0;                    ///< model units -> mm actually used
  /// The placement as one affine map, a 4 x 4 matrix column-major as in glTF: the mesh's
  /// coordinates (the model's scene, in its units) to card mm at 90 degrees, before clipping.
  std::array<double, 16> modelToCardMm{};
  double boundsMinMm[3] = {0, 0, 0};
  double boundsMaxMm[3] = {0, 0, 0};
  size_t clippedTriangles = 0;  ///< input triangles cut (or removed) by back, floor or card sides
  size_t removedTriangles = 0;  ///< of those, the ones with nothing left on the card
};

/// Places `mesh` on `card`. InvalidArgument for a bad card or option (non-finite, out of range;
/// the message names it), for mesh arrays whose lengths disagree, or when explicit offsets leave
/// auto-fit no room; IndexOutOfRange / NonFiniteVertex for a malformed mesh; NoTriangles when
/// the mesh is empty or nothing is left after clipping. Vertices within 1e-9 x card size of a
/// card plane are snapped onto it.
Result<PlacedMesh> placeOnCard(const Mesh& mesh, const Card& card,
                               const PlacementOptions& options = {});

}  // namespace popcard
