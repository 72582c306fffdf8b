// Contour pixels of a sampled view (spec 5), shared by the fidelity metrics, which compare the
// model's with the plan's, and by the designer, which puts folds and steps where the model's
// are.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "popcard/fidelity.h"
#include "popcard/maps.h"

namespace popcard::detail {

/// A sampled view: per pixel the depth toward the viewer (larger is nearer), mm, and the unit
/// normal. Index j * columns + i.
struct View {
  int columns = 0, rows = 0;
  std::vector<double> depth;
  std::vector<float> normals;  ///< xyz per pixel

  View(int c, int r) : columns(c), rows(r), depth(size_t(c) * size_t(r), 0.0), normals(3 * depth.size(), 0.0f) {}
  size_t index(int i, int j) const { return size_t(j) * size_t(columns) + size_t(i); }
  void set(size_t c, double d, double nx, double ny, double nz) {
    depth[c] = d;
    normals[3 * c] = float(nx), normals[3 * c + 1] = float(ny), normals[3 * c + 2] = float(nz);
  }
};

/// The model in the 45-degree view (depth along (0,1,1)/sqrt 2 of (x, u + s, s)), on the plan
/// grid, and in the front view (depth z), on the front grid of Maps45.
View model45View(const Maps45& maps);
View modelFrontView(const Maps45& maps);

/// 1 where a pixel differs from its right or lower neighbour by more than jumpMm in depth or
/// creaseDeg in normal; the nearer of the two carries the contour (it is the visible edge).
std::vector<uint8_t> contourPixels(const View& view, double jumpMm, double creaseDeg);

/// The pixel offsets (di, dj) within `radius` pixels of the origin, origin included: where a
/// contour pixel counts as matched (the chamfer tolerance of the metrics).
std::vector<std::pair<int, int>> discOffsets(double radius);

/// The model's contour pixels in both views of its maps (contourPixels of model45View and of
/// modelFrontView). The designer computes them once and hands them to the slicing and to the
/// metrics of every card it builds from the same maps.
struct ModelContours {
  std::vector<uint8_t> view45;  ///< on the plan grid
  std::vector<uint8_t> front;   ///< on the front grid
};
ModelContours modelContours(const Maps45& maps, double jumpMm, double creaseDeg);

/// measureFidelity against maps, with the model's contours given: `model` must be
/// modelContours(maps, options.contourDepthJumpMm, options.contourCreaseDeg). The same errors
/// as the public overload, and InvalidArgument when `model` is not on the grids of `maps`.
Result<FidelityReport> measureFidelity(const Plan& plan, const Maps45& maps, const Card& card,
                                       const FidelityOptions& options, const ModelContours& model);

}  // namespace popcard::detail
