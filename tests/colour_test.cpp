// The model's colours on the card: the loader's colour input (glTF base colour, textures with
// their samplers and KHR_texture_transform, vertex colours), the colour map along the
// 45-degree rays, and the exports that print it. The red/blue boxes are made by
// tests/support/make-colour-boxes.mjs; the duck's texture is its own (assimp/README.md).
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "image_codec.h"
#include "popcard/colour_map.h"
#include "popcard/design.h"
#include "popcard/exports.h"
#include "popcard/placement.h"
#include "support/files.h"

using namespace popcard;
using namespace popcard::test;
using nlohmann::json;

namespace {

using Rgb = std::array<uint8_t, 3>;
constexpr Rgb kRed{255, 0, 0}, kBlue{0, 0, 255}, kWhite{255, 255, 255};

LoadedMesh loadDataFile(const std::string& relative) {
  const std::string path = dataPath(relative);
  const auto bytes = readBytes(path);
  INFO("reading " << path);
  REQUIRE(!bytes.empty());
  auto loaded = loadGltf(bytes, withSiblings(path));
  INFO(loaded.status().message());
  REQUIRE(loaded.isOk());
  return std::move(loaded).value();
}

LoadedMesh loadText(const std::string& text) {
  auto loaded = loadGltf(std::vector<uint8_t>(text.begin(), text.end()));
  INFO(loaded.status().message());
  REQUIRE(loaded.isOk());
  return std::move(loaded).value();
}

json boxTextureJson() {
  const auto bytes = readBytes(dataPath("models/colour/box-texture.gltf"));
  REQUIRE(!bytes.empty());
  return json::parse(bytes.begin(), bytes.end());
}

std::string base64(const std::vector<uint8_t>& bytes) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t k = 0; k < bytes.size(); k += 3) {
    uint32_t n = uint32_t(bytes[k]) << 16;
    if (k + 1 < bytes.size()) n |= uint32_t(bytes[k + 1]) << 8;
    if (k + 2 < bytes.size()) n |= bytes[k + 2];
    out += digits[n >> 18 & 63];
    out += digits[n >> 12 & 63];
    out += k + 1 < bytes.size() ? digits[n >> 6 & 63] : '=';
    out += k + 2 < bytes.size() ? digits[n & 63] : '=';
  }
  return out;
}

std::array<double, 16> placement(const Mesh& mesh, const Card& card = {}) {
  auto placed = placeOnCard(mesh, card);
  REQUIRE(placed.isOk());
  return placed.value().modelToCardMm;
}

ColourMap colourMapOf(const Mesh& mesh, const ColourMapOptions& options = {}, const Card& card = {}) {
  auto map = renderColourMap(mesh, placement(mesh, card), card, options);
  INFO(map.status().message());
  REQUIRE(map.isOk());
  return std::move(map).value();
}

// Where the box's dividing plane x = 0 lies on the card, mm.
double boundaryXMm(const Mesh& mesh) { return placement(mesh)[12]; }

}  // namespace

TEST_CASE("the loader reads the boxes' vertex colours and their texture with its sampler", "[colour]") {
  const LoadedMesh vertex = loadDataFile("models/colour/box-vertex-colours.gltf");
  const ColourSources fromVertices = colourSources(vertex.mesh);
  CHECK(fromVertices.vertexColours);
  CHECK_FALSE(fromVertices.texture);
  CHECK_FALSE(fromVertices.factor);
  REQUIRE(vertex.mesh.colours.size() == 4 * (vertex.mesh.positions.size() / 3));
  for (size_t v = 0; v < vertex.mesh.positions.size() / 3; ++v) {
    const bool left = vertex.mesh.positions[3 * v] < 0 || (vertex.mesh.positions[3 * v] == 0 && v < 24);
    CHECK(vertex.mesh.colours[4 * v] == (left ? 1.0f : 0.0f));
    CHECK(vertex.mesh.colours[4 * v + 2] == (left ? 0.0f : 1.0f));
  }

  const LoadedMesh textured = loadDataFile("models/colour/box-texture.gltf");
  CHECK(colourSources(textured.mesh).texture);
  REQUIRE(textured.mesh.textures.size() == 1);
  const Texture& texture = textured.mesh.textures[0];
  CHECK(texture.width == 2);
  CHECK(texture.height == 1);
  CHECK(texture.rgba == std::vector<uint8_t>{255, 0, 0, 255, 0, 0, 255, 255});
  CHECK(texture.magFilter == TextureFilter::Nearest);
  CHECK(texture.minFilter == TextureFilter::Nearest);
  CHECK(texture.wrapS == TextureWrap::ClampToEdge);
  CHECK(texture.wrapT == TextureWrap::ClampToEdge);
  REQUIRE(textured.mesh.texcoords.size() == 2 * (textured.mesh.positions.size() / 3));
  REQUIRE(textured.mesh.partColours.size() == 1);
  CHECK(textured.mesh.partColours[0].texture == 0);
  CHECK(textured.warnings.empty());

  // A plain model stays white: no colour fields at all.
  const LoadedMesh plain = loadDataFile("models/house.glb");
  CHECK_FALSE(colourSources(plain.mesh).any());
  CHECK(plain.mesh.colours.empty());
  CHECK(plain.mesh.texcoords.empty());
}

TEST_CASE("KHR_texture_transform, the texCoord set and the base colour factor reach the mesh", "[colour]") {
  json doc = boxTextureJson();
  const LoadedMesh before = loadText(doc.dump());
  // offset (0.5, 0.25), rotation pi/2, scale (2, 3): u' = 0.5 - 3 v, v' = 0.25 + 2 u.
  doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"] = {
      {"KHR_texture_transform", {{"offset", {0.5, 0.25}}, {"rotation", std::acos(-1.0) / 2}, {"scale", {2.0, 3.0}}}}};
  doc["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"] = {0.5, 1.0, 0.25, 1.0};
  doc["extensionsUsed"] = {"KHR_texture_transform"};
  const LoadedMesh after = loadText(doc.dump());
  REQUIRE(after.mesh.texcoords.size() == before.mesh.texcoords.size());
  for (size_t v = 0; v < before.mesh.texcoords.size() / 2; ++v) {
    const double u = before.mesh.texcoords[2 * v], w = before.mesh.texcoords[2 * v + 1];
    CHECK(after.mesh.texcoords[2 * v] == Approx(0.5 - 3 * w).margin(1e-6));
    CHECK(after.mesh.texcoords[2 * v + 1] == Approx(0.25 + 2 * u).margin(1e-6));
  }
  REQUIRE(after.mesh.partColours.size() == 1);
  CHECK(after.mesh.partColours[0].factor[0] == 0.5f);
  CHECK(after.mesh.partColours[0].factor[2] == 0.25f);
  CHECK(colourSources(after.mesh).factor);

  // A texture naming a set the primitive does not have is left out, with a warning.
  doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}, {"texCoord", 1}};
  const LoadedMesh missing = loadText(doc.dump());
  CHECK(missing.mesh.partColours[0].texture == -1);
  REQUIRE(missing.warnings.size() == 1);
  CHECK_THAT(missing.warnings[0], Catch::Contains("TEXCOORD_1"));
}

TEST_CASE("a JPEG texture decodes; other image types are printed without, the warning naming the type", "[colour]") {
  json doc = boxTextureJson();
  const std::vector<uint8_t> rgb{255, 0, 0, 0, 0, 255};
  doc["images"][0]["uri"] = "data:image/jpeg;base64," + base64(detail::encodeJpeg(rgb.data(), 2, 1, 95));
  const LoadedMesh jpeg = loadText(doc.dump());
  REQUIRE(jpeg.mesh.textures.size() == 1);
  CHECK(jpeg.mesh.textures[0].rgba[0] > 150);  // a red-ish left texel after JPEG's chroma blur
  CHECK(jpeg.warnings.empty());

  // A GIF where the file promises a PNG (exporters do this): the card comes out plain.
  const std::vector<uint8_t> gif{'G', 'I', 'F', '8', '9', 'a', 1, 0, 1, 0, 0x80, 0, 0, 0xff, 0, 0, 0, 0, 0, ',', 0, 0,
                                 0, 0, 1, 0, 1, 0, 0, 2, 2, 0x44, 1, 0, ';'};
  doc["images"][0]["uri"] = "data:image/png;base64," + base64(gif);
  const LoadedMesh unsupported = loadText(doc.dump());
  CHECK(unsupported.mesh.textures.empty());
  CHECK_FALSE(colourSources(unsupported.mesh).texture);
  REQUIRE(unsupported.warnings.size() == 1);
  CHECK_THAT(unsupported.warnings[0], Catch::Contains("image 0") && Catch::Contains("GIF") &&
                                          Catch::Contains("only PNG and JPEG"));
  auto map = renderColourMap(unsupported.mesh, placement(unsupported.mesh), Card{});
  REQUIRE(map.isOk());
  CHECK(map.value().distinctColours == 1);  // all white
}

TEST_CASE("meshFromArrays keeps the page's vertex colours and names a bad colours array", "[colour]") {
  const std::vector<float> triangle{0, 0, 0, 0.1f, 0, 0, 0, 0.1f, 0.05f};
  auto coloured = meshFromArrays(triangle, {}, {}, {1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1});
  REQUIRE(coloured.isOk());
  CHECK(colourSources(coloured.value().mesh).vertexColours);
  auto shortList = meshFromArrays(triangle, {}, {}, {1, 0, 0, 1});
  CHECK(shortList.status().code() == ErrorCode::InvalidArgument);
  CHECK_THAT(shortList.status().message(), Catch::Contains("colours"));
  auto outOfRange = meshFromArrays(triangle, {}, {}, {2, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1});
  CHECK(outOfRange.status().code() == ErrorCode::InvalidArgument);
}

TEST_CASE("the boxes print red left of their middle and blue right of it, within 1 mm", "[colour]") {
  for (const char* file : {"models/colour/box-vertex-colours.gltf", "models/colour/box-texture.gltf"}) {
    INFO(file);
    const Mesh mesh = loadDataFile(file).mesh;
    const ColourMap map = colourMapOf(mesh);
    CHECK(map.pitchMm == 0.1);
    const double xb = boundaryXMm(mesh);
    // Front face (below the central fold) and top face (above it) of the 42.75 mm box.
    for (double u : {-30.0, -10.0, 10.0, 30.0}) {
      INFO("u = " << u);
      for (double d : {1.0, 0.5, 0.15}) {
        INFO("distance from the middle " << d << " mm");
        CHECK(map.at(xb - d, u) == kRed);
        CHECK(map.at(xb + d, u) == kBlue);
      }
    }
    // The background where no part of the box shows, and beyond the image.
    CHECK(map.at(xb - 60, 10) == kWhite);
    CHECK(map.at(5, 90) == kWhite);
    CHECK(map.at(xb, 60) == kWhite);
    CHECK(map.distinctColours == 3);
    CHECK(map.sources.any());
  }
}

TEST_CASE("the colour map's background, shading and pitch options", "[colour]") {
  const Mesh mesh = loadDataFile("models/colour/box-vertex-colours.gltf").mesh;
  ColourMapOptions options;
  options.backgroundRgb = {10, 200, 30};
  options.pitchMm = 0.5;
  const ColourMap coarse = colourMapOf(mesh, options);
  CHECK(coarse.at(5, 90) == Rgb{10, 200, 30});
  CHECK(coarse.at(boundaryXMm(mesh) - 2, 10) == kRed);
  CHECK(coarse.columns * 5 < colourMapOf(mesh).columns + 25);

  // Baked shading darkens the top (facing up) and the front differently; off by default.
  options = {};
  options.shading = 0.6;
  const ColourMap shaded = colourMapOf(mesh, options);
  const double xb = boundaryXMm(mesh);
  const Rgb top = shaded.at(xb - 5, 20), front = shaded.at(xb - 5, -20);
  CHECK(top[0] < 255);
  CHECK(top[0] != front[0]);
  CHECK(top[1] == 0);

  options = {};
  options.pitchMm = 0.01;
  CHECK(renderColourMap(mesh, placement(mesh), Card{}, options).status().code() == ErrorCode::InvalidArgument);
  options = {};
  options.maxPixels = 1000;
  auto tooMany = renderColourMap(mesh, placement(mesh), Card{}, options);
  CHECK(tooMany.status().code() == ErrorCode::InvalidArgument);
  CHECK_THAT(tooMany.status().message(), Catch::Contains("pitchMm") && Catch::Contains("maxPixels"));
  options = {};
  options.shading = 2;
  auto bad = renderColourMap(mesh, placement(mesh), Card{}, options);
  CHECK(bad.status().code() == ErrorCode::InvalidArgument);
  CHECK_THAT(bad.status().message(), Catch::Contains("shading"));
}

TEST_CASE("the duck's texture shows on its card: the mean colour of its pixels is near the texture's", "[colour]") {
  const LoadedMesh duck = loadDataFile("models/assimp/duck-textured.glb");
  REQUIRE(duck.mesh.textures.size() == 1);
  const Texture& texture = duck.mesh.textures[0];
  double textureMean[3] = {0, 0, 0};
  for (size_t k = 0; k < texture.rgba.size(); k += 4)
    for (size_t c = 0; c < 3; ++c) textureMean[c] += texture.rgba[k + c];
  const ColourMap map = colourMapOf(duck.mesh);
  REQUIRE(map.modelPixels > 100000);
  double mapMean[3] = {0, 0, 0};
  size_t shown = 0;
  for (size_t k = 0; k < map.rgb.size(); k += 3) {
    if (map.rgb[k] == 255 && map.rgb[k + 1] == 255 && map.rgb[k + 2] == 255) continue;
    ++shown;
    for (size_t c = 0; c < 3; ++c) mapMean[c] += map.rgb[k + c];
  }
  REQUIRE(shown > map.modelPixels / 2);
  for (size_t c = 0; c < 3; ++c) {
    INFO("channel " << c);
    CHECK(mapMean[c] / double(shown) == Approx(textureMean[c] / double(texture.rgba.size() / 4)).margin(30));
  }
  CHECK(map.distinctColours > 256);  // photographic: the PDF writes it as JPEG
}

TEST_CASE("the PDF, print SVG and GLB carry the colour map; cutting files stay line only", "[colour]") {
  const Mesh mesh = loadDataFile("models/colour/box-texture.gltf").mesh;
  DesignFromMeshOptions options;
  options.design.construction = Construction::Box;
  auto design = designFromMesh(mesh, Card{}, options);
  REQUIRE(design.isOk());
  std::array<double, 16> matrix{};
  std::copy(design.value().report.modelToCardMm.begin(), design.value().report.modelToCardMm.end(), matrix.begin());
  auto map = renderColourMap(mesh, matrix, Card{});
  REQUIRE(map.isOk());
  const Plan& plan = design.value().plan;

  PdfOptions pdf;
  pdf.colour = &map.value();
  pdf.registrationMarks = true;
  auto withColour = exportPdf(plan, pdf);
  REQUIRE(withColour.isOk());
  CHECK_THAT(withColour.value(), Catch::Contains("/Subtype /Image") && Catch::Contains("/FlateDecode") &&
                                     Catch::Contains("/Im1 Do"));
  CHECK(withColour.value().size() < 1'000'000);
  auto plain = exportPdf(plan);
  REQUIRE(plain.isOk());
  CHECK(plain.value().find("/Subtype /Image") == std::string::npos);
  // The image is painted before the first line.
  CHECK(withColour.value().find("/Im1 Do") < withColour.value().find(" RG "));

  auto svg = exportPrintSvg(plan, {10, "box", PageSize::A4, &map.value()});
  REQUIRE(svg.isOk());
  const size_t colourLayer = svg.value().find("id=\"colour\""), cutLayer = svg.value().find("id=\"cut\"");
  REQUIRE(colourLayer != std::string::npos);
  CHECK(colourLayer < cutLayer);
  CHECK_THAT(svg.value(), Catch::Contains("href=\"data:image/png;base64,iVBOR"));

  auto cut = exportCutSvg(plan);
  auto dxf = exportDxf(plan);
  REQUIRE(cut.isOk());
  REQUIRE(dxf.isOk());
  CHECK(cut.value().find("<image") == std::string::npos);

  GltfOptions gltf;
  gltf.colour = &map.value();
  auto glb = exportGlb(plan, gltf);
  REQUIRE(glb.isOk());
  const auto& bytes = glb.value();
  const uint32_t jsonLength = uint32_t(bytes[12]) | uint32_t(bytes[13]) << 8 | uint32_t(bytes[14]) << 16 | uint32_t(bytes[15]) << 24;
  const json doc = json::parse(bytes.begin() + 20, bytes.begin() + 20 + jsonLength);
  CHECK(doc["images"][0]["mimeType"] == "image/png");
  CHECK(doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["index"] == 0);
  CHECK(doc["meshes"][0]["primitives"][0]["attributes"].contains("TEXCOORD_0"));
  CHECK_FALSE(doc["meshes"][0]["primitives"][1]["attributes"].contains("TEXCOORD_0"));

  // A colour map of another card does not belong on this plan.
  Card small;
  small.widthMm = 120;
  small.backHeightMm = 50;
  small.floorDepthMm = 50;
  ColourMap other = colourMapOf(mesh, {}, small);
  other.topUMm = plan.backHeightMm + 20;  // as if rendered for a taller card
  pdf.colour = &other;
  CHECK(exportPdf(plan, pdf).status().code() == ErrorCode::InvalidArgument);
  pdf.colour = nullptr;
  pdf.marginMm = 6;
  CHECK(exportPdf(plan, pdf).status().code() == ErrorCode::InvalidArgument);

  // Print-then-cut: the cutting SVG on the print's page has the print's size.
  CutSvgOptions onPage;
  onPage.printPage = PageSize::A4;
  onPage.printTitle = "box";
  auto page = exportCutSvg(plan, onPage);
  REQUIRE(page.isOk());
  CHECK_THAT(page.value(), Catch::Contains("width=\"297mm\" height=\"210mm\""));
}
