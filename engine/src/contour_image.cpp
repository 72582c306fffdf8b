#include "contour_image.h"

#include <cmath>

#include "numbers.h"

namespace popcard::detail {

View model45View(const Maps45& maps) {
  View view(maps.columns, maps.rows);
  for (size_t c = 0; c < view.depth.size(); ++c) {
    const double u = maps.cellU(int(c / size_t(maps.columns)));
    const float* n = &maps.normals[3 * c];
    view.set(c, (u + 2 * double(maps.depthMm[c])) / std::sqrt(2.0), n[0], n[1], n[2]);
  }
  return view;
}

View modelFrontView(const Maps45& maps) {
  View view(maps.columns, maps.frontRows);
  for (size_t c = 0; c < view.depth.size(); ++c)
    view.set(c, maps.frontDepthMm[c], maps.frontNormals[3 * c], maps.frontNormals[3 * c + 1],
             maps.frontNormals[3 * c + 2]);
  return view;
}

std::vector<uint8_t> contourPixels(const View& view, double jumpMm, double creaseDeg) {
  std::vector<uint8_t> contour(view.depth.size(), 0);
  const double creaseCos = std::cos(creaseDeg * kPi / 180);
  auto test = [&](size_t a, size_t b) {
    const double dot = double(view.normals[3 * a]) * view.normals[3 * b] +
                       double(view.normals[3 * a + 1]) * view.normals[3 * b + 1] +
                       double(view.normals[3 * a + 2]) * view.normals[3 * b + 2];
    if (std::fabs(view.depth[a] - view.depth[b]) > jumpMm || dot < creaseCos)
      contour[view.depth[b] > view.depth[a] ? b : a] = 1;
  };
  for (int j = 0; j < view.rows; ++j)
    for (int i = 0; i < view.columns; ++i) {
      if (i + 1 < view.columns) test(view.index(i, j), view.index(i + 1, j));
      if (j + 1 < view.rows) test(view.index(i, j), view.index(i, j + 1));
    }
  return contour;
}

std::vector<std::pair<int, int>> discOffsets(double radius) {
  std::vector<std::pair<int, int>> offsets;
  const int reach = int(std::floor(radius));
  for (int dj = -reach; dj <= reach; ++dj)
    for (int di = -reach; di <= reach; ++di)
      if (di * di + dj * dj <= radius * radius) offsets.emplace_back(di, dj);
  return offsets;
}

ModelContours modelContours(const Maps45& maps, double jumpMm, double creaseDeg) {
  ModelContours out;
  out.view45 = contourPixels(model45View(maps), jumpMm, creaseDeg);
  out.front = contourPixels(modelFrontView(maps), jumpMm, creaseDeg);
  return out;
}

}  // namespace popcard::detail
