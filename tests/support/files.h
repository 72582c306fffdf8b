// Test-data access shared by the suites.
#pragma once

#include <catch2/catch.hpp>

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "popcard/mesh.h"

namespace popcard::test {

inline std::string dataPath(const std::string& relative) {
  return std::string(POPCARD_TEST_DATA) + "/" + relative;
}

inline std::string assimpModelPath(const std::string& relative) {
  return std::string(POPCARD_ASSIMP_MODELS) + "/" + relative;
}

/// The whole file; empty when it cannot be read (the caller's REQUIRE then names the path).
inline std::vector<uint8_t> readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// Reads sibling files the way the CLI does, so that .gltf files with .bin buffers load.
inline LoadOptions withSiblings(const std::string& path) {
  LoadOptions options;
  const std::string folder = path.substr(0, path.find_last_of('/') + 1);
  options.resolveResource = [folder](const std::string& uri) -> Result<std::vector<uint8_t>> {
    auto bytes = readBytes(folder + uri);
    if (bytes.empty()) return Status(ErrorCode::MissingBuffer, "no file " + uri);
    return bytes;
  };
  return options;
}

/// A glTF or GLB file and its sibling buffers, loaded; the file must be readable.
inline Result<LoadedMesh> loadFile(const std::string& path) {
  const auto bytes = readBytes(path);
  INFO("reading " << path);
  REQUIRE(!bytes.empty());
  return loadGltf(bytes, withSiblings(path));
}

/// The shared models copied into tests/data/models, with their triangle counts from
/// shared/models/README.md (sphere: 96 of its 2304 are zero-area pole triangles).
struct SharedModel {
  const char* file;
  size_t triangles;
};
inline const std::vector<SharedModel>& sharedModels() {
  static const std::vector<SharedModel> models{{"house.glb", 20},
                                               {"stairs.glb", 72},
                                               {"sphere.glb", 2304},
                                               {"torus.glb", 3072},
                                               {"bunny.glb", 3674}};
  return models;
}

}  // namespace popcard::test
