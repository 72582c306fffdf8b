// Binary glTF of the standing card (exports.h), written by hand: two chunks and a handful of
// accessors are all it takes, and the engine's glTF library (tinygltf) is only a reader here.
#include <cmath>
#include <cstring>
#include <exception>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "export_colour.h"
#include "export_graph.h"
#include "image_codec.h"
#include "popcard/exports.h"
#include "popcard/motion.h"

namespace popcard {

namespace {

constexpr uint32_t kMagic = 0x46546C67;      // "glTF"
constexpr uint32_t kJsonChunk = 0x4E4F534A;  // "JSON"
constexpr uint32_t kBinChunk = 0x004E4942;   // "BIN\0"
constexpr int kFloat = 5126, kUnsignedInt = 5125, kArrayBuffer = 34962, kElementArrayBuffer = 34963;

void putU32(std::vector<uint8_t>& out, uint32_t v) {
  for (int shift = 0; shift < 32; shift += 8) out.push_back(uint8_t(v >> shift));
}

void putF32(std::vector<uint8_t>& out, float v) {
  uint32_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  putU32(out, bits);
}

// One side of the card: its own vertices (normals differ per side) and triangles.
struct Side {
  std::vector<float> positions, normals, texcoords;
  std::vector<uint32_t> indices;
};

}  // namespace

Result<std::vector<uint8_t>> exportGlb(const Plan& plan, const GltfOptions& options) {
  const Status valid = detail::validatePlanForExport(plan);
  if (!valid.isOk()) return valid;
  for (const double* rgb : {options.frontRgb, options.backRgb})
    for (int i = 0; i < 3; ++i)
      if (!(rgb[i] >= 0 && rgb[i] <= 1)) return Status(ErrorCode::InvalidArgument, "colour channels must be in [0, 1]");
  const ColourMap* colour = options.colour;
  if (colour) {
    const Status fits = detail::validateColourMap(*colour, plan);
    if (!fits.isOk()) return fits;
  }
  const auto pose = poseAt(plan, options.angleDeg);
  if (!pose.isOk()) return pose.status();
  return guarded("the glTF export", [&]() -> Result<std::vector<uint8_t>> {
    detail::PlanGraph graph = detail::buildPlanGraph(plan);
    const auto triangles = detail::triangulatePatches(plan, graph);
    if (!triangles.isOk()) return triangles.status();

    Side front, back;
    std::map<std::pair<size_t, size_t>, uint32_t> vertexOf;  // (patch, plan vertex) -> index
    for (const detail::Triangle& t : triangles.value()) {
      const PlaneFrame& frame = pose.value().patches[t.patch].frame;
      const Point3 n = frame.printedNormal();
      const double len = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
      uint32_t corner[3];
      for (size_t k = 0; k < 3; ++k) {
        const auto inserted = vertexOf.emplace(std::pair{t.patch, t.v[k]}, uint32_t(vertexOf.size()));
        corner[k] = inserted.first->second;
        if (!inserted.second) continue;
        // glTF is in metres; the card frame is mm with +y up and +z towards the viewer, as glTF.
        const Point3 p = frame.map(graph.vertices[t.v[k]]);
        for (Side* side : {&front, &back})
          for (double c : {p.x, p.y, p.z}) side->positions.push_back(float(c / 1000));
        for (double c : {n.x, n.y, n.z}) front.normals.push_back(float(c / len)), back.normals.push_back(float(-c / len));
        if (colour) {
          // The vertex's plan point in the image: u across its columns, v down its rows.
          const PlanPoint q = graph.vertices[t.v[k]];
          front.texcoords.push_back(float((q.x - colour->originXMm) / (colour->columns * colour->pitchMm)));
          front.texcoords.push_back(float((colour->topUMm - q.u) / (colour->rows * colour->pitchMm)));
        }
      }
      front.indices.insert(front.indices.end(), {corner[0], corner[1], corner[2]});
      back.indices.insert(back.indices.end(), {corner[0], corner[2], corner[1]});
    }

    std::vector<uint8_t> bin;
    nlohmann::ordered_json views = nlohmann::ordered_json::array(), accessors = nlohmann::ordered_json::array();
    auto addView = [&](size_t offset, int target) {
      views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bin.size() - offset}, {"target", target}});
      return views.size() - 1;
    };
    auto addVec3 = [&](const std::vector<float>& values, bool bounds) {
      const size_t offset = bin.size();
      for (float v : values) putF32(bin, v);
      nlohmann::ordered_json accessor{{"bufferView", addView(offset, kArrayBuffer)}, {"componentType", kFloat},
                                      {"count", values.size() / 3}, {"type", "VEC3"}};
      if (bounds) {
        float lo[3] = {values[0], values[1], values[2]}, hi[3] = {values[0], values[1], values[2]};
        for (size_t i = 0; i < values.size(); ++i) lo[i % 3] = std::fmin(lo[i % 3], values[i]), hi[i % 3] = std::fmax(hi[i % 3], values[i]);
        accessor["min"] = {lo[0], lo[1], lo[2]};
        accessor["max"] = {hi[0], hi[1], hi[2]};
      }
      accessors.push_back(accessor);
      return accessors.size() - 1;
    };
    auto addIndices = [&](const std::vector<uint32_t>& values) {
      const size_t offset = bin.size();
      for (uint32_t v : values) putU32(bin, v);
      accessors.push_back({{"bufferView", addView(offset, kElementArrayBuffer)}, {"componentType", kUnsignedInt},
                           {"count", values.size()}, {"type", "SCALAR"}});
      return accessors.size() - 1;
    };
    auto addVec2 = [&](const std::vector<float>& values) {
      const size_t offset = bin.size();
      for (float v : values) putF32(bin, v);
      accessors.push_back({{"bufferView", addView(offset, kArrayBuffer)}, {"componentType", kFloat},
                           {"count", values.size() / 2}, {"type", "VEC2"}});
      return accessors.size() - 1;
    };
    nlohmann::ordered_json primitives = nlohmann::ordered_json::array();
    size_t material = 0;
    for (const Side* side : {&front, &back}) {
      const size_t position = addVec3(side->positions, true), normal = addVec3(side->normals, false);
      nlohmann::ordered_json attributes{{"POSITION", position}, {"NORMAL", normal}};
      if (!side->texcoords.empty()) attributes["TEXCOORD_0"] = addVec2(side->texcoords);
      primitives.push_back({{"attributes", attributes}, {"indices", addIndices(side->indices)}, {"material", material++}, {"mode", 4}});
    }
    // The PNG last, padded to 4 bytes, in a view with no target (images are not vertex data).
    std::optional<size_t> imageView;
    if (colour) {
      const size_t offset = bin.size();
      const std::vector<uint8_t> png = detail::encodePng(colour->rgb.data(), colour->columns, colour->rows);
      bin.insert(bin.end(), png.begin(), png.end());
      views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", png.size()}});
      imageView = views.size() - 1;
      while (bin.size() % 4) bin.push_back(0);
    }
    auto materialJson = [](const char* name, const double rgb[3], bool textured) {
      nlohmann::ordered_json pbr{{"baseColorFactor", {rgb[0], rgb[1], rgb[2], 1.0}}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.9}};
      if (textured) {
        pbr["baseColorFactor"] = {1.0, 1.0, 1.0, 1.0};
        pbr["baseColorTexture"] = {{"index", 0}};
      }
      return nlohmann::ordered_json{{"name", name}, {"pbrMetallicRoughness", pbr}};
    };
    // Arrays are built with push_back: a braced list holding one json value is a copy for some
    // compilers and a one-element array for others.
    auto arrayOf = [](nlohmann::ordered_json value) {
      nlohmann::ordered_json array = nlohmann::ordered_json::array();
      array.push_back(std::move(value));
      return array;
    };
    nlohmann::ordered_json gltf;
    gltf["asset"] = {{"version", "2.0"}, {"generator", "popcard"}};
    gltf["scene"] = 0;
    nlohmann::ordered_json scene;
    scene["nodes"] = arrayOf(0);
    gltf["scenes"] = arrayOf(scene);
    nlohmann::ordered_json node;
    node["name"] = "card";
    node["mesh"] = 0;
    gltf["nodes"] = arrayOf(node);
    nlohmann::ordered_json mesh;
    mesh["name"] = "card";
    mesh["primitives"] = primitives;
    gltf["meshes"] = arrayOf(mesh);
    nlohmann::ordered_json materials = arrayOf(materialJson("front", options.frontRgb, colour != nullptr));
    materials.push_back(materialJson("back", options.backRgb, false));
    gltf["materials"] = materials;
    if (imageView) {
      constexpr int kLinear = 9729, kClampToEdge = 33071;
      gltf["images"] = arrayOf({{"name", "colour map"}, {"bufferView", *imageView}, {"mimeType", "image/png"}});
      gltf["samplers"] = arrayOf({{"magFilter", kLinear}, {"minFilter", kLinear}, {"wrapS", kClampToEdge}, {"wrapT", kClampToEdge}});
      gltf["textures"] = arrayOf({{"sampler", 0}, {"source", 0}});
    }
    nlohmann::ordered_json buffer;
    buffer["byteLength"] = bin.size();
    gltf["buffers"] = arrayOf(buffer);
    gltf["bufferViews"] = views;
    gltf["accessors"] = accessors;
    std::string text = gltf.dump();
    while (text.size() % 4) text += ' ';  // the JSON chunk is padded with spaces
    // Every part written so far is a multiple of 4 bytes, so the BIN chunk needs no padding.

    std::vector<uint8_t> glb;
    putU32(glb, kMagic);
    putU32(glb, 2);
    putU32(glb, uint32_t(12 + 8 + text.size() + 8 + bin.size()));
    putU32(glb, uint32_t(text.size()));
    putU32(glb, kJsonChunk);
    glb.insert(glb.end(), text.begin(), text.end());
    putU32(glb, uint32_t(bin.size()));
    putU32(glb, kBinChunk);
    glb.insert(glb.end(), bin.begin(), bin.end());
    return glb;
  });
}

}  // namespace popcard
