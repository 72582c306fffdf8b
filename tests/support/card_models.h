// Shared models loaded and placed on a card, for the placement, maps and segment suites.
#pragma once

#include <catch2/catch.hpp>

#include <string>

#include "popcard/maps.h"
#include "popcard/mesh.h"
#include "popcard/placement.h"
#include "support/files.h"

namespace popcard::test {

inline Mesh loadSharedModel(const std::string& file) {
  const std::string path = dataPath("models/" + file);
  const auto bytes = readBytes(path);
  INFO("reading " << path);
  REQUIRE(!bytes.empty());
  auto loaded = loadGltf(bytes);
  REQUIRE(loaded.isOk());
  return std::move(loaded).value().mesh;
}

inline PlacedMesh placeSharedModel(const std::string& file, const Card& card = {},
                                   const PlacementOptions& options = {}) {
  auto placed = placeOnCard(loadSharedModel(file), card, options);
  INFO(file << ": " << placed.status().message());
  REQUIRE(placed.isOk());
  return std::move(placed).value();
}

inline Maps45 renderSharedModel(const std::string& file, const MapOptions& mapOptions,
                                const PlacementOptions& placement = {}) {
  const Card card;
  auto maps = render45(placeSharedModel(file, card, placement), card, mapOptions);
  INFO(file << ": " << maps.status().message());
  REQUIRE(maps.isOk());
  return std::move(maps).value();
}

/// A shared model placed on the default card and rendered at `pitchMm`, both kept.
struct RenderedModel {
  PlacedMesh mesh;
  Maps45 maps;
};
inline RenderedModel renderPlacedSharedModel(const std::string& file, double pitchMm) {
  const Card card;
  RenderedModel out{placeSharedModel(file, card), {}};
  MapOptions options;
  options.pitchMm = pitchMm;
  auto maps = render45(out.mesh, card, options);
  INFO(file << ": " << maps.status().message());
  REQUIRE(maps.isOk());
  out.maps = std::move(maps).value();
  return out;
}

}  // namespace popcard::test
