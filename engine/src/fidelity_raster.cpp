// rasteriseCard (fidelity_raster.h): triangles of the plan's patches, placed by their frames,
// filled at cell centres with a depth buffer.
#include "fidelity_raster.h"

#include <algorithm>
#include <cmath>

#include "export_graph.h"

namespace popcard::detail {

Result<OaImage> rasteriseCard(const Plan& plan, int columns, int rows, double pitchMm, double vTopMm, bool view45,
                              OaImage image) {
  PlanGraph graph = buildPlanGraph(plan);
  auto triangles = triangulatePatches(plan, graph);
  if (!triangles.isOk()) return triangles.status();
  for (const Triangle& t : triangles.value()) {
    const PlaneFrame& frame = plan.patches[t.patch].frame;
    const Point3 normal = frame.printedNormal();
    double X[3], V[3], W[3];  // image coordinates and the buffered value
    for (int k = 0; k < 3; ++k) {
      const Point3 p = frame.map(graph.vertices[t.v[size_t(k)]]);
      X[k] = p.x;
      V[k] = view45 ? p.y - p.z : p.y;
      W[k] = p.z;
    }
    const double area = (X[1] - X[0]) * (V[2] - V[0]) - (X[2] - X[0]) * (V[1] - V[0]);
    if (std::fabs(area) < 1e-12) continue;  // seen edge-on
    const int i0 = std::max(0, int(std::floor(std::min({X[0], X[1], X[2]}) / pitchMm - 0.5)));
    const int i1 = std::min(columns - 1, int(std::ceil(std::max({X[0], X[1], X[2]}) / pitchMm - 0.5)));
    const int j0 = std::max(0, int(std::floor((vTopMm - std::max({V[0], V[1], V[2]})) / pitchMm - 0.5)));
    const int j1 = std::min(rows - 1, int(std::ceil((vTopMm - std::min({V[0], V[1], V[2]})) / pitchMm - 0.5)));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const double x = (i + 0.5) * pitchMm, v = vTopMm - (j + 0.5) * pitchMm;
        // Barycentric weights; a centre on an edge belongs to both sides (the buffer decides).
        const double b0 = ((X[1] - x) * (V[2] - v) - (X[2] - x) * (V[1] - v)) / area;
        const double b1 = ((X[2] - x) * (V[0] - v) - (X[0] - x) * (V[2] - v)) / area;
        const double b2 = 1 - b0 - b1;
        if (b0 < 0 || b1 < 0 || b2 < 0) continue;
        const double w = b0 * W[0] + b1 * W[1] + b2 * W[2];
        const size_t c = size_t(j) * size_t(columns) + size_t(i);
        if (w > image.depth[c]) image.depth[c] = w, image.normal[c] = normal;
      }
  }
  return image;
}

}  // namespace popcard::detail
