#include <algorithm>
#include <cmath>
#include <limits>

#include "mesh_builder.h"
#include "popcard/mesh.h"

namespace popcard {

MeshStats meshStats(const Mesh& mesh) {
  MeshStats stats;
  stats.triangleCount = mesh.indices.size() / 3;
  stats.vertexCount = mesh.positions.size() / 3;
  uint32_t maxPart = 0;
  for (uint32_t part : mesh.triangleParts) maxPart = std::max(maxPart, part);
  stats.partCount = mesh.triangleParts.empty() ? 0 : size_t(maxPart) + 1;
  if (stats.vertexCount == 0) return stats;
  for (int axis = 0; axis < 3; ++axis) {
    stats.boundsMin[size_t(axis)] = std::numeric_limits<double>::infinity();
    stats.boundsMax[size_t(axis)] = -std::numeric_limits<double>::infinity();
  }
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    const size_t axis = i % 3;
    stats.boundsMin[axis] = std::min(stats.boundsMin[axis], double(mesh.positions[i]));
    stats.boundsMax[axis] = std::max(stats.boundsMax[axis], double(mesh.positions[i]));
  }
  for (size_t axis = 0; axis < 3; ++axis)
    stats.largestExtent = std::max(stats.largestExtent, stats.boundsMax[axis] - stats.boundsMin[axis]);
  return stats;
}

Status MeshBuilder::addPart(const std::vector<double>& positions, const std::array<double, 16>& m,
                            const std::vector<uint32_t>& triangles, const std::string& where) {
  const size_t triangleCount = triangles.size() / 3;
  if (mesh_.indices.size() / 3 + triangleCount > options_.maxTriangles)
    return Status(ErrorCode::TooLarge, "the model has more than " +
                                           std::to_string(options_.maxTriangles) +
                                           " triangles (the limit)");
  const size_t vertexCount = positions.size() / 3;
  const size_t base = mesh_.positions.size() / 3;
  if (base + vertexCount > std::numeric_limits<uint32_t>::max())
    return Status(ErrorCode::TooLarge, "the model has more vertices than 32-bit indices can address");
  mesh_.positions.reserve(mesh_.positions.size() + positions.size());
  for (size_t v = 0; v < vertexCount; ++v) {
    const double x = positions[3 * v], y = positions[3 * v + 1], z = positions[3 * v + 2];
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      return Status(ErrorCode::NonFiniteVertex,
                    where + " vertex " + std::to_string(v) + " has a NaN or infinite coordinate");
    for (size_t row = 0; row < 3; ++row) {
      const double world = m[row] * x + m[4 + row] * y + m[8 + row] * z + m[12 + row];
      if (!std::isfinite(world) || std::fabs(world) > double(std::numeric_limits<float>::max()))
        return Status(ErrorCode::NonFiniteVertex, where + " vertex " + std::to_string(v) +
                                                      " is not finite after its node transform");
      mesh_.positions.push_back(static_cast<float>(world));
    }
  }
  for (size_t t = 0; t < triangleCount; ++t) {
    const uint32_t a = triangles[3 * t], b = triangles[3 * t + 1], c = triangles[3 * t + 2];
    const float* pa = &mesh_.positions[3 * (base + a)];
    const float* pb = &mesh_.positions[3 * (base + b)];
    const float* pc = &mesh_.positions[3 * (base + c)];
    double e1[3], e2[3], e3[3];
    for (int k = 0; k < 3; ++k) {
      e1[k] = double(pb[k]) - pa[k];
      e2[k] = double(pc[k]) - pa[k];
      e3[k] = double(pc[k]) - pb[k];
    }
    const double cx = e1[1] * e2[2] - e1[2] * e2[1];
    const double cy = e1[2] * e2[0] - e1[0] * e2[2];
    const double cz = e1[0] * e2[1] - e1[1] * e2[0];
    const double twiceArea = std::sqrt(cx * cx + cy * cy + cz * cz);
    auto len2 = [](const double* e) { return e[0] * e[0] + e[1] * e[1] + e[2] * e[2]; };
    const double longest2 = std::max({len2(e1), len2(e2), len2(e3)});
    // twiceArea / longest = the height over the longest edge.
    if (a == b || b == c || a == c || !(twiceArea > options_.degenerateRatio * longest2)) {
      ++degenerate_;
      continue;
    }
    mesh_.indices.insert(mesh_.indices.end(), {uint32_t(base + a), uint32_t(base + b),
                                               uint32_t(base + c)});
    mesh_.triangleParts.push_back(parts_);
  }
  ++parts_;
  return Status::ok();
}

Result<LoadedMesh> finishMesh(LoadedMesh out) {
  if (out.mesh.indices.empty())
    return Status(ErrorCode::NoTriangles,
                  out.degenerateTrianglesDropped > 0
                      ? "every triangle of the model is degenerate (" +
                            std::to_string(out.degenerateTrianglesDropped) + " dropped)"
                      : std::string("the model has no triangles to build a card from"));
  out.stats = meshStats(out.mesh);
  return out;
}

ColourSources colourSources(const Mesh& mesh) {
  ColourSources sources;
  sources.vertexColours = !mesh.colours.empty();
  for (const PartColour& part : mesh.partColours) {
    if (part.texture >= 0 && size_t(part.texture) < mesh.textures.size()) sources.texture = true;
    for (int c = 0; c < 3; ++c)
      if (part.factor[c] != 1) sources.factor = true;
  }
  return sources;
}

Result<LoadedMesh> meshFromArrays(const std::vector<float>& positions,
                                  const std::vector<uint32_t>& indices,
                                  const LoadOptions& options, const std::vector<float>& colours) {
  if (positions.size() % 3 != 0)
    return Status(ErrorCode::InvalidArgument, "positions length " + std::to_string(positions.size()) +
                                                  " is not a multiple of 3");
  if (indices.size() % 3 != 0)
    return Status(ErrorCode::InvalidArgument,
                  "indices length " + std::to_string(indices.size()) + " is not a multiple of 3");
  const size_t vertexCount = positions.size() / 3;
  if (!colours.empty() && colours.size() != 4 * vertexCount)
    return Status(ErrorCode::InvalidArgument, "colours length " + std::to_string(colours.size()) +
                                                  " is not 4 (RGBA) per vertex for " +
                                                  std::to_string(vertexCount) + " vertices");
  for (float c : colours)
    if (!(c >= 0 && c <= 1))
      return Status(ErrorCode::InvalidArgument, "colours must be finite RGBA values in 0..1");
  std::vector<uint32_t> triangles = indices;
  if (triangles.empty()) {
    if (vertexCount % 3 != 0)
      return Status(ErrorCode::InvalidArgument,
                    "without indices the vertex count must be a multiple of 3");
    triangles.resize(vertexCount);
    for (size_t i = 0; i < vertexCount; ++i) triangles[i] = uint32_t(i);
  }
  if (triangles.size() / 3 > options.maxTriangles)
    return Status(ErrorCode::TooLarge, "the mesh has " + std::to_string(triangles.size() / 3) +
                                           " triangles, over the limit of " +
                                           std::to_string(options.maxTriangles));
  for (size_t i = 0; i < triangles.size(); ++i)
    if (triangles[i] >= vertexCount)
      return Status(ErrorCode::IndexOutOfRange, "index " + std::to_string(i) + " is " +
                                                    std::to_string(triangles[i]) + " but there are " +
                                                    std::to_string(vertexCount) + " vertices");
  std::vector<double> asDouble(positions.begin(), positions.end());
  LoadedMesh out;
  MeshBuilder builder(out.mesh, options);
  Status status = builder.addPart(asDouble, {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1},
                                  triangles, "the mesh");
  if (!status.isOk()) return status;
  out.degenerateTrianglesDropped = builder.degenerateDropped();
  out.mesh.colours = colours;
  return finishMesh(std::move(out));
}

}  // namespace popcard
