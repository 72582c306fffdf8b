// The 45-degree maps (spec 1.3, 3.2): the placed model rendered by an orthographic camera
// looking along (0,-1,-1)/sqrt(2), sampled straight into plan coordinates (x, u = y - z), so the
// image IS the flat plan. Rendered on the CPU by the engine; no GPU.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "popcard/card.h"
#include "popcard/placement.h"
#include "popcard/status.h"

namespace popcard {

/// Bytes render45 allocates per plan cell: depth (4), normal (12), triangle (4), part (4) and
/// the depth buffer while rendering (8).
inline constexpr size_t kMapBytesPerCell = 32;
/// Bytes per front-view cell: depth (4), normal (12) and its depth buffer (8).
inline constexpr size_t kFrontBytesPerCell = 24;

struct MapOptions {
  /// Plan pitch in mm per cell, along x and along u; finite, 0.05..5. Default 0.5 mm, chosen
  /// from measured fidelity against time (table in maps.cpp): against a 0.1 mm reference it
  /// mislabels 0.04-0.08 % of cells (all along contours), the surface a cell shows is off by
  /// ~0.01 mm on average, and render + segment take ~10-35 ms on the default card; 0.25 mm
  /// halves the errors at 4x the cost. Contours finer than the pitch: see Maps45::contours.
  double pitchMm = 0.5;
  /// Crease threshold for vector contours, degrees 0..180: an edge between two front-facing
  /// triangles whose normals differ by more than this. Default 30.
  double creaseAngleDeg = 30;
  /// The most bytes render45 may allocate for the maps: kMapBytesPerCell per plan cell plus
  /// kFrontBytesPerCell per front-view cell (columns x frontRows), computed from the card and
  /// the pitch before anything is allocated; over it, TooLarge naming pitchMm. Default 1 GiB:
  /// the wasm module's heap is at most 2 GiB and the model and the designer need the rest; the
  /// default card at the finest pitch (0.05 mm) needs 0.93 GB, a 2 m card at 0.05 mm 141 GB.
  size_t maxMapBytes = size_t(1) << 30;
};

/// A polyline in plan coordinates (mm): x along the fold, u = height - depth.
struct PlanPolyline {
  std::vector<double> points;  ///< x,u interleaved
  enum class Kind : uint8_t { Silhouette, Crease } kind = Kind::Silhouette;
};

/// Per-cell 45-degree maps. Cell (i, j) covers x in [i, i+1) * pitchMm and
/// u in (uTop - (j+1) pitch, uTop - j pitch], uTop = card.backHeightMm; row 0 is the top of the
/// back, the central fold u = 0 lies between rows. Index: c = j * columns + i.
struct Maps45 {
  int columns = 0;            ///< nx = ceil(widthMm / pitch)
  int rows = 0;               ///< nu = ceil((backHeightMm + floorDepthMm) / pitch)
  double pitchMm = 0;
  double uTopMm = 0;          ///< u at the top edge of row 0 (= backHeightMm)

  static constexpr int32_t kBack = -1;   ///< triangle id of cells that see the back
  static constexpr int32_t kFloor = -2;  ///< triangle id of cells that see the floor

  std::vector<float> depthMm;     ///< s = z of the visible point (mm); back: 0, floor: -u
  std::vector<float> normals;     ///< xyz per cell, unit; back (0,0,1), floor (0,1,0)
  std::vector<int32_t> triangle;  ///< visible triangle, or kBack / kFloor
  std::vector<int32_t> part;      ///< part id of that triangle, or kBack / kFloor
  /// Silhouette and crease edges of the mesh seen in the 45-degree view, as exact plan
  /// projections (x, y - z) of mesh edges, chained into polylines (closed loops repeat their
  /// first point). Silhouette: an edge between a front-facing and a back-facing or edge-on
  /// triangle (by winding, w.r.t. view direction (0,-1,-1)/sqrt 2), or an open boundary edge of a
  /// front-facing triangle; Crease: an edge between two front-facing triangles whose normals
  /// differ by more than creaseAngleDeg. Vertices are welded by exact position. Edges are
  /// sampled every half pitch and kept where a cell around the sample shows a surface no more
  /// than half a pitch in front of the edge, so occluded stretches are dropped (to within about
  /// a cell of the occluder's outline).
  std::vector<PlanPolyline> contours;

  /// The front view (orthographic along -z, the card open at 90 degrees seen from in front):
  /// frontRows = ceil(backHeightMm / pitch) rows of the same columns, row k covering
  /// y in [uTop - (k+1) pitch, uTop - k pitch), so front row k and plan row k share their
  /// centre height (y = u). Per cell the largest model z at the centre, over the back (0), and
  /// the unit normal there turned toward +z (back: (0,0,1)). Index k * columns + i. The
  /// designer fits its V patches to it (a V at depth d over plan row j shows at front row
  /// j - d / pitch); the fidelity metrics compare front contours with it.
  int frontRows = 0;
  std::vector<float> frontDepthMm;
  std::vector<float> frontNormals;  ///< xyz per front cell

  double cellX(int i) const { return (i + 0.5) * pitchMm; }
  double cellU(int j) const { return uTopMm - (j + 0.5) * pitchMm; }
  /// s of the base at the centre of row j, mm: the back (0) above the central fold, the floor
  /// (-u) below it; what depthMm holds where no model shows.
  double baseDepthMm(int j) const { return cellU(j) < 0 ? -cellU(j) : 0.0; }
  bool hitsModel(int i, int j) const { return triangle[size_t(j) * size_t(columns) + size_t(i)] >= 0; }
};

/// Renders the placed mesh: every triangle, whatever its winding, is scan-converted at cell
/// centres (a centre on a shared edge is covered by at least one of its triangles); the largest
/// s wins (ties: the lower triangle index). The visible point (x, u + s, s) of a covered cell
/// satisfies u = y - z and lies on its triangle within 1e-6 x card size (s is solved in double
/// and stored as float). Triangles seen edge-on (|N . (0,1,1)| < 1e-6 |N| sqrt 2) cover nothing;
/// a hit more than 1e-9 x card size behind the base at its cell (s < max(0, -u)) is ignored.
/// Normals are the geometric triangle normals turned toward the viewer. The front view is
/// rasterised the same way along -z (triangles with |N.z| < 1e-6 |N| cover nothing; a centre on
/// an edge counts as inside). Time is linear in
/// triangles plus the cells of their plan bounding boxes.
/// InvalidArgument for a bad card, pitch, crease angle, or mesh arrays of disagreeing lengths;
/// IndexOutOfRange / NonFiniteVertex for a malformed PlacedMesh; TooLarge for maps over
/// maxMapBytes (before allocating) or an allocation that fails all the same.
Result<Maps45> render45(const PlacedMesh& mesh, const Card& card, const MapOptions& options = {});

/// Ok when `maps` has the shape render45 gives on `card` at maps.pitchMm: a positive finite
/// pitch, columns x rows and the front rows for the card, uTopMm = card.backHeightMm, and every
/// array of that length. InvalidArgument naming what disagrees (each message names Maps45).
/// For stages that take maps as input (the designer, the metrics).
Status checkMapsFitCard(const Maps45& maps, const Card& card);

/// Ok when some cell of `maps` shows the model in front of the back or above the floor, so
/// something can pop up. NoTriangles otherwise, saying which: the model shows nowhere in the
/// 45-degree view (a flat model seen edge-on), or it lies flat against the back or floor (a
/// flat model facing the front is placed touching the back). For stages that take maps as
/// input (the designer, the metrics).
Status checkModelStandsOut(const Maps45& maps);

/// How many pitches `mm` is, when it is a whole number of them within rounding (1e-9 of the
/// count); nullopt otherwise. Plans whose fold rows lie on cell boundaries need
/// card.backHeightMm to be one, so that the central fold does too.
std::optional<int> wholePitches(double mm, double pitchMm);

}  // namespace popcard
