#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "popcard/mesh.h"
#include "support/files.h"

using namespace popcard;
using popcard::test::assimpModelPath;
using popcard::test::dataPath;
using popcard::test::loadFile;
using popcard::test::readBytes;
using popcard::test::withSiblings;


TEST_CASE("every shared model loads with its triangle count", "[loader]") {
  for (const auto& model : test::sharedModels()) {
    INFO(model.file);
    auto loaded = loadFile(dataPath(std::string("models/") + model.file));
    REQUIRE(loaded.isOk());
    const auto& value = loaded.value();
    CHECK(value.stats.triangleCount + value.degenerateTrianglesDropped == model.triangles);
    CHECK(value.mesh.triangleParts.size() == value.stats.triangleCount);
    // The README: about 0.1 m across, standing on or above y = 0.
    CHECK(value.stats.largestExtent > 0.05);
    CHECK(value.stats.largestExtent < 0.2);
    CHECK(value.stats.boundsMin[1] >= -1e-6);
  }
}

TEST_CASE("malformed assimp test files give their own error codes", "[loader]") {
  struct Case {
    const char* file;
    ErrorCode code;
  };
  const Case cases[] = {
      {"glTF2/IndexOutOfRange/IndexOutOfRange.gltf", ErrorCode::IndexOutOfRange},
      {"glTF2/IndexOutOfRange/AllIndicesOutOfRange.gltf", ErrorCode::IndexOutOfRange},
      {"glTF2/wrongTypes/badArray.gltf", ErrorCode::ParseError},
      {"glTF2/wrongTypes/badExtension.gltf", ErrorCode::ParseError},
      {"glTF2/wrongTypes/badNumber.gltf", ErrorCode::ParseError},
      {"glTF2/wrongTypes/badObject.gltf", ErrorCode::ParseError},
      {"glTF2/wrongTypes/badString.gltf", ErrorCode::ParseError},
      {"glTF2/wrongTypes/badUint.gltf", ErrorCode::ParseError},
      {"glTF2/SchemaFailures/sceneWrongType.gltf", ErrorCode::ParseError},
      {"glTF2/MissingBin/BoxTextured.gltf", ErrorCode::MissingBuffer},
      {"glTF2/TestNoRootNode/NoScene.gltf", ErrorCode::NoScene},
      {"glTF2/TestNoRootNode/SceneWithoutNodes.gltf", ErrorCode::NoScene},
      {"glTF2/RecursiveNodes/RecursiveNodes.gltf", ErrorCode::RecursiveNodes},
      {"glTF2/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", ErrorCode::NonFiniteVertex},
      {"glTF2/draco/2CylinderEngine.gltf", ErrorCode::UnsupportedFeature},
  };
  for (const auto& c : cases) {
    INFO(c.file);
    auto loaded = loadFile(assimpModelPath(c.file));
    REQUIRE_FALSE(loaded.isOk());
    CHECK(errorCodeName(loaded.status().code()) == std::string(errorCodeName(c.code)));
    CHECK_FALSE(loaded.status().message().empty());
  }
}

TEST_CASE("an external buffer without a resolver is a MissingBuffer error", "[loader]") {
  const auto bytes = readBytes(assimpModelPath("glTF2/BoxTextured-glTF/BoxTextured.gltf"));
  REQUIRE(!bytes.empty());
  auto loaded = loadGltf(bytes);
  REQUIRE_FALSE(loaded.isOk());
  CHECK(loaded.status().code() == ErrorCode::MissingBuffer);
  auto withResolver = loadGltf(bytes, withSiblings(assimpModelPath("glTF2/BoxTextured-glTF/BoxTextured.gltf")));
  REQUIRE(withResolver.isOk());
  CHECK(withResolver.value().stats.triangleCount == 12);
}

TEST_CASE("GLB container damage is named", "[loader]") {
  auto bytes = readBytes(dataPath("models/house.glb"));
  REQUIRE(bytes.size() > 40);
  SECTION("bad magic") {
    bytes[0] = 'x';
    CHECK(loadGltf(bytes).status().code() == ErrorCode::BadMagic);
  }
  SECTION("bad version") {
    bytes[4] = 1;
    CHECK(loadGltf(bytes).status().code() == ErrorCode::BadVersion);
  }
  SECTION("truncated") {
    bytes.resize(bytes.size() - 8);
    CHECK(loadGltf(bytes).status().code() == ErrorCode::Truncated);
  }
  SECTION("too large for the configured limit") {
    LoadOptions options;
    options.maxInputBytes = 100;
    CHECK(loadGltf(bytes, options).status().code() == ErrorCode::TooLarge);
  }
  SECTION("empty input") { CHECK(loadGltf(std::vector<uint8_t>{}).status().code() == ErrorCode::BadMagic); }
}

TEST_CASE("every prefix of a shared model is an error or a mesh, never a crash", "[loader]") {
  const auto bytes = readBytes(dataPath("models/house.glb"));
  REQUIRE(!bytes.empty());
  for (size_t length = 0; length < bytes.size(); ++length) {
    auto loaded = loadGltf(bytes.data(), length);
    INFO("prefix of " << length << " bytes");
    CHECK_FALSE(loaded.isOk());
  }
}

TEST_CASE("meshFromArrays checks its input", "[loader]") {
  const std::vector<float> square{0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  SECTION("a valid quad") {
    auto mesh = meshFromArrays(square, {0, 1, 2, 0, 2, 3});
    REQUIRE(mesh.isOk());
    CHECK(mesh.value().stats.triangleCount == 2);
    CHECK(mesh.value().stats.largestExtent == Approx(1.0));
  }
  SECTION("index out of range") {
    CHECK(meshFromArrays(square, {0, 1, 4}).status().code() == ErrorCode::IndexOutOfRange);
  }
  SECTION("NaN coordinate") {
    auto bad = square;
    bad[4] = std::numeric_limits<float>::quiet_NaN();
    CHECK(meshFromArrays(bad, {0, 1, 2}).status().code() == ErrorCode::NonFiniteVertex);
  }
  SECTION("only degenerate triangles") {
    auto result = meshFromArrays(square, {0, 0, 1, 1, 2, 2});
    CHECK(result.status().code() == ErrorCode::NoTriangles);
  }
  SECTION("ragged arrays") {
    CHECK(meshFromArrays({0, 0}, {}).status().code() == ErrorCode::InvalidArgument);
  }
}
