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
  /// in widthMm, times fitMargin (the highest vertex or the widest extent then lies at exactly
  /// fitMargin of the bound). Explicit offsets are taken into account by the fit.
  double scale = 0;
  /// Share of the largest fitting size used by auto-fit; 0.1..1; 1 puts the model's highest
  /// point (or its widest extent) exactly on the closed card's bound. The print needs no margin
  /// here (its 10 mm lie outside the card: CardPreset); the default 0.9 is what the designer
  /// needs. Its boxes and steps stand at the corners of the model's outline, past a rounded
  /// top and front: a box over a sphere needs height + depth = 4 r where the sphere itself
  /// reaches only 3.41 r, and V5 forbids whatever stands past the bound, so near the bound the
  /// cards of rounded models lose their best planes. Measured with designFromMesh on the a4
  /// card at 0.5 mm (docs/grade.md, "Placement and card"): at 0.9 the card of every shared and assimp
  /// model beats designBaseline's; at 0.95, 0.98 and 1 the sphere's and the duck's no longer do
  /// (the sphere's box card shows under 1 % of its surface within tolerance where it showed
  /// 10 %). The exact fit stays one option away.
  double fitMargin = 0.9;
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
  /// How much of the card's bound the placed (clipped) model reaches, percent: the larger of its
  /// largest y + z over card.closedLimitMm() and its x extent over card.widthMm. The auto-fit
  /// makes it 100 * fitMargin (to rounding); an explicit scale may take it past 100, where the
  /// closed card cannot hold the model.
  double boundUsedPercent = 0;
};

/// Places `mesh` on `card`. InvalidArgument for a bad card or option (non-finite, out of range;
/// the message names it), for mesh arrays whose lengths disagree, or when explicit offsets leave
/// auto-fit no room; IndexOutOfRange / NonFiniteVertex for a malformed mesh; NoTriangles when
/// the mesh is empty or nothing is left after clipping. Vertices within 1e-9 x card size of a
/// card plane are snapped onto it.
Result<PlacedMesh> placeOnCard(const Mesh& mesh, const Card& card,
                               const PlacementOptions& options = {});

/// The auto-fit's scale (model units to mm) for `mesh` on `card`: what placeOnCard uses when
/// options.scale is 0 (options.scale itself is ignored). placeOnCard's errors, without
/// clipping's NoTriangles.
Result<double> fitScale(const Mesh& mesh, const Card& card, const PlacementOptions& options = {});

/// A preset chosen for a model, and the auto-fit's scale on it.
struct PresetPick {
  CardPreset preset;
  double scale = 0;
};

/// The card shaped for the model: among the presets (cardPresets()) that print on a sheet of
/// sheetWidthMm x sheetHeightMm (cardFitsSheet, 10 mm margins; default A4), the one on which
/// the auto-fit makes the model largest (largest fitScale, as options place it; options.scale
/// is ignored, so an explicit scale gets the card whose shape suits the model best). Equal
/// fits (to 1e-9 relative) keep the earlier preset. A tall thin model gets "a4-short", a wide
/// flat one "a4". placeOnCard's errors for bad options or a malformed mesh; InvalidArgument
/// when no preset prints on the sheet with room for the model.
Result<PresetPick> largestPreset(const Mesh& mesh, const Paper& paper, const PlacementOptions& options = {},
                                 double sheetWidthMm = 210, double sheetHeightMm = 297);

}  // namespace popcard
