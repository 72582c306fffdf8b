// glTF 2.0 input. tinygltf parses the JSON and decodes data URIs; everything it hands back is
// treated as untrusted: the GLB container is validated here before parsing, and every accessor,
// buffer view and index is bounds-checked on read, because tinygltf 2.7 leaves those checks to
// the caller. Reference: the glTF 2.0 specification (Khronos), sections 3.6 (buffers and
// accessors), 3.7 (meshes) and 4.4 (GLB).

#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_INCLUDE_STB_IMAGE
#define TINYGLTF_NO_INCLUDE_STB_IMAGE_WRITE
#define TINYGLTF_IMPLEMENTATION
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wpedantic"
#endif
#include <tiny_gltf.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <limits>
#include <new>
#include <optional>

#include "gltf_schema.h"
#include "image_codec.h"
#include "mesh_builder.h"
#include "popcard/mesh.h"

namespace popcard {
namespace {

constexpr uint32_t kGlbMagic = 0x46546C67;      // "glTF"
constexpr uint32_t kGlbChunkJson = 0x4E4F534A;  // "JSON"
constexpr uint32_t kGlbChunkBin = 0x004E4942;   // "BIN\0"

uint32_t readU32(const uint8_t* p) {
  return uint32_t(p[0]) | (uint32_t(p[1]) << 8) | (uint32_t(p[2]) << 16) | (uint32_t(p[3]) << 24);
}

Status fail(ErrorCode code, std::string message) { return Status(code, std::move(message)); }

// The JSON text of the asset and whether it came from a GLB, after the container checks.
struct Container {
  const char* json = nullptr;
  size_t jsonSize = 0;
  bool isGlb = false;
  bool hasBinChunk = false;
};

Result<Container> readContainer(const uint8_t* bytes, size_t size) {
  if (size >= 4 && readU32(bytes) == kGlbMagic) {
    if (size < 12) return fail(ErrorCode::Truncated, "GLB file ends inside its 12-byte header");
    const uint32_t version = readU32(bytes + 4);
    if (version != 2)
      return fail(ErrorCode::BadVersion,
                  "GLB container version " + std::to_string(version) + " (only glTF 2 is read)");
    const uint32_t declared = readU32(bytes + 8);
    if (declared > size)
      return fail(ErrorCode::Truncated, "GLB header declares " + std::to_string(declared) +
                                            " bytes but the file has " + std::to_string(size));
    if (declared < 20) return fail(ErrorCode::Truncated, "GLB file has no JSON chunk header");
    const uint32_t jsonLength = readU32(bytes + 12);
    if (readU32(bytes + 16) != kGlbChunkJson)
      return fail(ErrorCode::ParseError, "GLB first chunk is not JSON");
    if (uint64_t(jsonLength) + 20 > declared)
      return fail(ErrorCode::Truncated, "GLB JSON chunk of " + std::to_string(jsonLength) +
                                            " bytes runs past the end of the file");
    uint64_t offset = 20 + uint64_t(jsonLength);
    offset = (offset + 3) & ~uint64_t{3};
    bool hasBin = false;
    if (offset + 8 <= declared) {
      const uint32_t binLength = readU32(bytes + offset);
      hasBin = readU32(bytes + offset + 4) == kGlbChunkBin;
      if (hasBin && offset + 8 + binLength > declared)
        return fail(ErrorCode::Truncated, "GLB BIN chunk of " + std::to_string(binLength) +
                                              " bytes runs past the end of the file");
    } else if (offset < declared) {
      return fail(ErrorCode::Truncated, "GLB file ends inside a chunk header");
    }
    return Container{reinterpret_cast<const char*>(bytes + 20), jsonLength, true, hasBin};
  }
  size_t start = 0;
  if (size >= 3 && bytes[0] == 0xEF && bytes[1] == 0xBB && bytes[2] == 0xBF) start = 3;
  while (start < size && std::isspace(bytes[start])) ++start;
  if (start >= size || bytes[start] != '{')
    return fail(ErrorCode::BadMagic,
                "not a glTF file: neither the GLB magic 'glTF' nor a JSON object at the start");
  return Container{reinterpret_cast<const char*>(bytes), size, false, false};
}

// Looks at the raw JSON before tinygltf does, so that version and compression problems get
// their own codes instead of a generic parse failure.
Status preflightJson(const Container& container) {
  const auto doc = nlohmann::json::parse(container.json, container.json + container.jsonSize,
                                         nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded()) {
    // An unterminated document is most often a cut-off download.
    const auto lenient = nlohmann::json::parse(
        std::string(container.json, container.jsonSize) + std::string(64, '}'), nullptr, false);
    return fail(lenient.is_discarded() ? ErrorCode::ParseError : ErrorCode::Truncated,
                lenient.is_discarded() ? "the glTF JSON is not valid JSON"
                                       : "the glTF JSON ends early (truncated file)");
  }
  if (!doc.is_object()) return fail(ErrorCode::ParseError, "the glTF JSON is not an object");
  const auto asset = doc.find("asset");
  if (asset == doc.end() || !asset->is_object())
    return fail(ErrorCode::ParseError, "the glTF JSON has no 'asset' object");
  const auto version = asset->find("version");
  if (version == asset->end() || !version->is_string())
    return fail(ErrorCode::BadVersion, "the glTF 'asset.version' is missing");
  const std::string v = version->get<std::string>();
  if (v.rfind("2.", 0) != 0)
    return fail(ErrorCode::BadVersion, "glTF version '" + v + "' (only glTF 2.x is read)");
  for (const char* key : {"extensionsRequired", "extensionsUsed"}) {
    const auto list = doc.find(key);
    if (list == doc.end() || !list->is_array()) continue;
    for (const auto& ext : *list) {
      if (!ext.is_string()) continue;
      const std::string name = ext.get<std::string>();
      if (name == "KHR_draco_mesh_compression" || name == "EXT_meshopt_compression" ||
          name == "KHR_meshopt_compression")
        return fail(ErrorCode::UnsupportedFeature,
                    "the model uses " + name +
                        "; the engine reads uncompressed geometry only. Open it in the Popcard "
                        "web page, which decompresses it with three.js first");
    }
  }
  return checkGltfSchema(doc);
}

struct ResolverContext {
  const ResourceResolver* resolver;
  std::string lastError;
};

bool fileExists(const std::string&, void* user) {
  return *static_cast<ResolverContext*>(user)->resolver != nullptr;
}
std::string expandPath(const std::string& path, void*) { return path; }
bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                   void* user) {
  auto* context = static_cast<ResolverContext*>(user);
  if (!*context->resolver) return false;
  auto bytes = (*context->resolver)(path);
  if (!bytes.isOk()) {
    context->lastError = bytes.status().message();
    if (err) *err += bytes.status().message();
    return false;
  }
  *out = std::move(bytes).value();
  return true;
}
bool refuseWrite(std::string*, const std::string&, const std::vector<unsigned char>&, void*) {
  return false;
}
// tinygltf hands over an image's encoded bytes here. Those of a buffer-view image point into
// a buffer without a bounds check, so they are not touched: the loader reads them itself
// through viewSpan. Data-URI and external images are kept encoded in image->image and decoded
// when a material uses them.
bool keepEncodedImage(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                      const unsigned char* bytes, int size, void*) {
  if (image->bufferView < 0 && bytes && size > 0) image->image.assign(bytes, bytes + size);
  return true;
}

// === Accessors

size_t componentSize(int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
  }
}

double readComponent(const uint8_t* p, int componentType, bool normalized) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const auto v = static_cast<int8_t>(p[0]);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? p[0] / 255.0 : p[0];
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return readU32(p);
    default: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

// A checked window onto elements of a buffer view.
struct ElementSpan {
  const uint8_t* base = nullptr;
  size_t stride = 0;
};

Result<ElementSpan> viewSpan(const tinygltf::Model& model, int viewIndex, size_t byteOffset,
                             size_t count, size_t elementSize, const std::string& what) {
  if (viewIndex < 0 || size_t(viewIndex) >= model.bufferViews.size())
    return fail(ErrorCode::IndexOutOfRange,
                what + " refers to bufferView " + std::to_string(viewIndex) + " of " +
                    std::to_string(model.bufferViews.size()));
  const auto& view = model.bufferViews[size_t(viewIndex)];
  if (view.buffer < 0 || size_t(view.buffer) >= model.buffers.size())
    return fail(ErrorCode::IndexOutOfRange, "bufferView " + std::to_string(viewIndex) +
                                                " refers to missing buffer " +
                                                std::to_string(view.buffer));
  if (view.extensions.count("EXT_meshopt_compression") ||
      view.extensions.count("KHR_meshopt_compression"))
    return fail(ErrorCode::UnsupportedFeature,
                "bufferView " + std::to_string(viewIndex) +
                    " is meshopt-compressed; open the model in the Popcard web page, which "
                    "decompresses it with three.js first");
  const auto& buffer = model.buffers[size_t(view.buffer)];
  if (buffer.data.empty())
    return fail(ErrorCode::MissingBuffer, "buffer " + std::to_string(view.buffer) +
                                              " has no data (missing BIN chunk or URI)");
  if (view.byteOffset > buffer.data.size() || view.byteLength > buffer.data.size() - view.byteOffset)
    return fail(ErrorCode::IndexOutOfRange, "bufferView " + std::to_string(viewIndex) +
                                                " runs past the end of buffer " +
                                                std::to_string(view.buffer));
  const size_t stride = view.byteStride ? view.byteStride : elementSize;
  if (stride < elementSize)
    return fail(ErrorCode::ParseError, "bufferView " + std::to_string(viewIndex) +
                                           " has a byteStride smaller than its elements");
  if (count > 0) {
    const uint64_t needed = uint64_t(byteOffset) + uint64_t(stride) * (count - 1) + elementSize;
    if (needed > view.byteLength)
      return fail(ErrorCode::IndexOutOfRange,
                  what + " needs " + std::to_string(needed) + " bytes of bufferView " +
                      std::to_string(viewIndex) + " which has " + std::to_string(view.byteLength));
  }
  return ElementSpan{buffer.data.data() + view.byteOffset + byteOffset, stride};
}

size_t componentsOf(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    default: return 0;
  }
}

const char* typeName(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return "SCALAR";
    case TINYGLTF_TYPE_VEC2: return "VEC2";
    case TINYGLTF_TYPE_VEC3: return "VEC3";
    case TINYGLTF_TYPE_VEC4: return "VEC4";
    default: return "another type";
  }
}

// Reads an accessor into doubles, `components` per element, applying sparse substitution.
Result<std::vector<double>> readAccessor(const tinygltf::Model& model, int accessorIndex,
                                         int expectedType, size_t maxCount) {
  const std::string what = "accessor " + std::to_string(accessorIndex);
  if (accessorIndex < 0 || size_t(accessorIndex) >= model.accessors.size())
    return fail(ErrorCode::IndexOutOfRange,
                "a primitive refers to accessor " + std::to_string(accessorIndex) + " of " +
                    std::to_string(model.accessors.size()));
  const auto& accessor = model.accessors[size_t(accessorIndex)];
  if (accessor.type != expectedType)
    return fail(ErrorCode::ParseError,
                what + " has the wrong type for its use (expected " + typeName(expectedType) + ")");
  const size_t compSize = componentSize(accessor.componentType);
  if (compSize == 0)
    return fail(ErrorCode::ParseError, what + " has an unknown componentType " +
                                           std::to_string(accessor.componentType));
  if (accessor.count > maxCount)
    return fail(ErrorCode::TooLarge, what + " has " + std::to_string(accessor.count) +
                                         " elements, over the limit of " + std::to_string(maxCount));
  const size_t components = componentsOf(expectedType);
  const size_t elementSize = compSize * components;
  std::vector<double> values(accessor.count * components, 0.0);
  if (accessor.bufferView >= 0) {
    auto span = viewSpan(model, accessor.bufferView, accessor.byteOffset, accessor.count,
                         elementSize, what);
    if (!span.isOk()) return span.status();
    const ElementSpan s = span.value();
    for (size_t i = 0; i < accessor.count; ++i)
      for (size_t c = 0; c < components; ++c)
        values[i * components + c] = readComponent(s.base + i * s.stride + c * compSize,
                                                   accessor.componentType, accessor.normalized);
  } else if (!accessor.sparse.isSparse) {
    return fail(ErrorCode::MissingBuffer, what + " has neither a bufferView nor sparse data");
  }
  if (accessor.sparse.isSparse) {
    const auto& sparse = accessor.sparse;
    if (sparse.count < 0 || size_t(sparse.count) > accessor.count)
      return fail(ErrorCode::IndexOutOfRange, what + " has more sparse entries than elements");
    const size_t n = size_t(sparse.count);
    const size_t indexSize = componentSize(sparse.indices.componentType);
    if (indexSize == 0 || sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ||
        sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_BYTE ||
        sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_SHORT)
      return fail(ErrorCode::ParseError, what + " has sparse indices of a non-unsigned type");
    if (sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0)
      return fail(ErrorCode::IndexOutOfRange, what + " has a negative sparse byteOffset");
    auto indexSpan = viewSpan(model, sparse.indices.bufferView, size_t(sparse.indices.byteOffset),
                              n, indexSize, what + " sparse indices");
    if (!indexSpan.isOk()) return indexSpan.status();
    auto valueSpan = viewSpan(model, sparse.values.bufferView, size_t(sparse.values.byteOffset), n,
                              elementSize, what + " sparse values");
    if (!valueSpan.isOk()) return valueSpan.status();
    for (size_t k = 0; k < n; ++k) {
      const auto target = static_cast<uint64_t>(readComponent(
          indexSpan.value().base + k * indexSize, sparse.indices.componentType, false));
      if (target >= accessor.count)
        return fail(ErrorCode::IndexOutOfRange, what + " sparse index " + std::to_string(target) +
                                                    " is outside its " +
                                                    std::to_string(accessor.count) + " elements");
      for (size_t c = 0; c < components; ++c)
        values[target * components + c] =
            readComponent(valueSpan.value().base + k * elementSize + c * compSize,
                          accessor.componentType, accessor.normalized);
    }
  }
  return values;
}

// === Scene traversal

using Matrix4 = std::array<double, 16>;  // column-major, as in glTF

Matrix4 identity() { return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}; }

Matrix4 multiply(const Matrix4& a, const Matrix4& b) {
  Matrix4 r{};
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 4; ++row) {
      double sum = 0;
      for (int k = 0; k < 4; ++k) sum += a[size_t(k * 4 + row)] * b[size_t(col * 4 + k)];
      r[size_t(col * 4 + row)] = sum;
    }
  return r;
}

Matrix4 localTransform(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) {
    Matrix4 m;
    for (size_t i = 0; i < 16; ++i) m[i] = node.matrix[i];
    return m;
  }
  Matrix4 t = identity();
  if (node.translation.size() == 3) {
    t[12] = node.translation[0];
    t[13] = node.translation[1];
    t[14] = node.translation[2];
  }
  Matrix4 r = identity();
  if (node.rotation.size() == 4) {
    double x = node.rotation[0], y = node.rotation[1], z = node.rotation[2], w = node.rotation[3];
    const double norm = std::sqrt(x * x + y * y + z * z + w * w);
    if (norm > 0 && std::isfinite(norm)) {
      x /= norm, y /= norm, z /= norm, w /= norm;
      r = {1 - 2 * (y * y + z * z), 2 * (x * y + z * w),     2 * (x * z - y * w),     0,
           2 * (x * y - z * w),     1 - 2 * (x * x + z * z), 2 * (y * z + x * w),     0,
           2 * (x * z + y * w),     2 * (y * z - x * w),     1 - 2 * (x * x + y * y), 0,
           0,                       0,                       0,                       1};
    }
  }
  Matrix4 s = identity();
  if (node.scale.size() == 3) {
    s[0] = node.scale[0];
    s[5] = node.scale[1];
    s[10] = node.scale[2];
  }
  return multiply(t, multiply(r, s));
}

// === Colour (glTF 2.0 section 3.9: materials, textures, samplers; KHR_texture_transform)

TextureWrap wrapOf(int mode) {
  if (mode == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE) return TextureWrap::ClampToEdge;
  if (mode == TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT) return TextureWrap::MirroredRepeat;
  return TextureWrap::Repeat;
}

TextureFilter filterOf(int mode, TextureFilter fallback) {
  switch (mode) {
    case TINYGLTF_TEXTURE_FILTER_NEAREST: return TextureFilter::Nearest;
    case TINYGLTF_TEXTURE_FILTER_LINEAR: return TextureFilter::Linear;
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST:
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR: return TextureFilter::NearestMipmap;
    case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST:
    case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR: return TextureFilter::LinearMipmap;
    default: return fallback;
  }
}

double numberIn(const tinygltf::Value& object, const char* key, size_t index, double fallback) {
  if (!object.IsObject() || !object.Has(key)) return fallback;
  const tinygltf::Value& value = object.Get(key);
  const tinygltf::Value& item = value.IsArray() ? value.Get(int(index)) : value;
  if (!item.IsNumber()) return fallback;
  const double number = item.GetNumberAsDouble();
  return std::isfinite(number) ? number : fallback;
}

// The affine uv map of KHR_texture_transform: uv' = offset + rotation * (scale * uv), as the
// extension's matrix translation * rotation * scale (rotation counter-clockwise in uv).
struct UvTransform {
  double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;  // u' = a u + b v + e, v' = c u + d v + f
  int texCoord = 0;
};

UvTransform uvTransformOf(const tinygltf::TextureInfo& info) {
  UvTransform t;
  t.texCoord = info.texCoord;
  const auto found = info.extensions.find("KHR_texture_transform");
  if (found == info.extensions.end()) return t;
  const tinygltf::Value& x = found->second;
  const double rotation = numberIn(x, "rotation", 0, 0);
  const double sx = numberIn(x, "scale", 0, 1), sy = numberIn(x, "scale", 1, 1);
  const double cs = std::cos(rotation), sn = std::sin(rotation);
  t = {cs * sx, -sn * sy, sn * sx, cs * sy, numberIn(x, "offset", 0, 0), numberIn(x, "offset", 1, 0),
       int(numberIn(x, "texCoord", 0, info.texCoord))};
  return t;
}

class ColourReader {
 public:
  ColourReader(const tinygltf::Model& model, const LoadOptions& options, LoadedMesh& out)
      : model_(model), options_(options), out_(out), textureOf_(model.textures.size(), kNotRead) {}

  // Appends the colour of one part just added (its vertices start at `base`, `vertexCount` of
  // them): its PartColour, and vertex colours and texcoords when it or an earlier part has them.
  Status addPart(const tinygltf::Primitive& primitive, size_t base, size_t vertexCount, const std::string& where) {
    PartColour colour;
    std::optional<std::vector<double>> colours, texcoords;
    size_t colourComponents = 4;
    if (primitive.material >= 0) {
      if (size_t(primitive.material) >= model_.materials.size())
        return fail(ErrorCode::IndexOutOfRange, where + " refers to material " + std::to_string(primitive.material) +
                                                    " of " + std::to_string(model_.materials.size()));
      const auto& pbr = model_.materials[size_t(primitive.material)].pbrMetallicRoughness;
      for (size_t c = 0; c < 4 && c < pbr.baseColorFactor.size(); ++c)
        colour.factor[c] = float(std::clamp(pbr.baseColorFactor[c], 0.0, 1.0));
      if (pbr.baseColorTexture.index >= 0) {
        const UvTransform transform = uvTransformOf(pbr.baseColorTexture);
        const auto set = primitive.attributes.find("TEXCOORD_" + std::to_string(transform.texCoord));
        if (set == primitive.attributes.end()) {
          out_.warnings.push_back(where + " has a base colour texture but no TEXCOORD_" +
                                  std::to_string(transform.texCoord) + "; printed without it");
        } else {
          colour.texture = texture(pbr.baseColorTexture.index, where);
          if (colour.texture >= 0) {
            auto uv = readAccessor(model_, set->second, TINYGLTF_TYPE_VEC2, vertexCount);
            if (!uv.isOk()) return uv.status();
            if (uv.value().size() != 2 * vertexCount)
              return fail(ErrorCode::IndexOutOfRange, where + " TEXCOORD accessor count differs from POSITION's");
            for (size_t v = 0; v < vertexCount; ++v) {
              const double u0 = uv.value()[2 * v], v0 = uv.value()[2 * v + 1];
              uv.value()[2 * v] = transform.a * u0 + transform.b * v0 + transform.e;
              uv.value()[2 * v + 1] = transform.c * u0 + transform.d * v0 + transform.f;
            }
            texcoords = std::move(uv).value();
          }
        }
      }
    }
    const auto colourAttribute = primitive.attributes.find("COLOR_0");
    if (colourAttribute != primitive.attributes.end()) {
      const int accessor = colourAttribute->second;
      const bool rgb = accessor >= 0 && size_t(accessor) < model_.accessors.size() &&
                       model_.accessors[size_t(accessor)].type == TINYGLTF_TYPE_VEC3;
      colourComponents = rgb ? 3 : 4;
      auto values = readAccessor(model_, accessor, rgb ? TINYGLTF_TYPE_VEC3 : TINYGLTF_TYPE_VEC4, vertexCount);
      if (!values.isOk()) return values.status();
      if (values.value().size() != colourComponents * vertexCount)
        return fail(ErrorCode::IndexOutOfRange, where + " COLOR_0 accessor count differs from POSITION's");
      colours = std::move(values).value();
    }
    out_.mesh.partColours.push_back(colour);
    Mesh& mesh = out_.mesh;
    // The first part with vertex colours or texcoords gives every earlier vertex white or 0.
    if (colours && mesh.colours.empty()) mesh.colours.assign(4 * base, 1.0f);
    if (colours || !mesh.colours.empty()) {
      for (size_t v = 0; v < vertexCount; ++v)
        for (size_t c = 0; c < 4; ++c)
          mesh.colours.push_back(!colours ? 1.0f
                                 : c < colourComponents ? float(std::clamp((*colours)[v * colourComponents + c], 0.0, 1.0))
                                                        : 1.0f);
    }
    if (texcoords && mesh.texcoords.empty()) mesh.texcoords.assign(2 * base, 0.0f);
    if (texcoords || !mesh.texcoords.empty()) {
      for (size_t k = 0; k < 2 * vertexCount; ++k) mesh.texcoords.push_back(texcoords ? float((*texcoords)[k]) : 0.0f);
    }
    return Status::ok();
  }

 private:
  static constexpr int32_t kNotRead = -2;

  // The Mesh::textures index of glTF texture `index`, decoding it on first use; -1 (with a
  // warning) when it cannot be had.
  int32_t texture(int index, const std::string& where) {
    if (index < 0 || size_t(index) >= model_.textures.size()) {
      out_.warnings.push_back(where + " names texture " + std::to_string(index) + " of " +
                              std::to_string(model_.textures.size()) + "; printed without it");
      return -1;
    }
    int32_t& known = textureOf_[size_t(index)];
    if (known != kNotRead) return known;
    known = -1;
    const tinygltf::Texture& source = model_.textures[size_t(index)];
    const std::string name = "texture " + std::to_string(index);
    if (source.source < 0 || size_t(source.source) >= model_.images.size()) {
      out_.warnings.push_back(name + " has no image (a KTX2 or WebP extension image is not read); printed without it");
      return known;
    }
    const tinygltf::Image& image = model_.images[size_t(source.source)];
    const std::string imageName = "image " + std::to_string(source.source) + (image.uri.empty() || image.uri.rfind("data:", 0) == 0 ? "" : " (" + image.uri + ")");
    const uint8_t* bytes = image.image.data();
    size_t size = image.image.size();
    if (image.bufferView >= 0) {
      const size_t length = size_t(image.bufferView) < model_.bufferViews.size()
                                ? model_.bufferViews[size_t(image.bufferView)].byteLength : 0;
      auto span = viewSpan(model_, image.bufferView, 0, 1, length, imageName);
      if (!span.isOk()) {
        out_.warnings.push_back(span.status().message() + "; printed without its texture");
        return known;
      }
      bytes = span.value().base;
      size = length;
    }
    if (size == 0) {
      out_.warnings.push_back(imageName + " could not be read (external files need the model's folder); printed without it");
      return known;
    }
    auto decoded = detail::decodePngOrJpeg(bytes, size, options_.maxTextureTexels);
    if (!decoded.isOk()) {
      out_.warnings.push_back(imageName + ": " + decoded.status().message() + "; printed without this texture");
      return known;
    }
    Texture texture;
    texture.width = decoded.value().width;
    texture.height = decoded.value().height;
    texture.rgba = std::move(decoded.value().rgba);
    if (source.sampler >= 0 && size_t(source.sampler) < model_.samplers.size()) {
      const tinygltf::Sampler& sampler = model_.samplers[size_t(source.sampler)];
      texture.wrapS = wrapOf(sampler.wrapS);
      texture.wrapT = wrapOf(sampler.wrapT);
      texture.magFilter = filterOf(sampler.magFilter, TextureFilter::Linear);
      texture.minFilter = filterOf(sampler.minFilter, TextureFilter::LinearMipmap);
    }
    out_.mesh.textures.push_back(std::move(texture));
    known = int32_t(out_.mesh.textures.size() - 1);
    return known;
  }

  const tinygltf::Model& model_;
  const LoadOptions& options_;
  LoadedMesh& out_;
  std::vector<int32_t> textureOf_;
};

class SceneFlattener {
 public:
  SceneFlattener(const tinygltf::Model& model, const LoadOptions& options, LoadedMesh& out)
      : model_(model), options_(options), out_(out), builder_(out.mesh, options), colour_(model, options, out) {}

  Status flattenScene(int sceneIndex) {
    const auto& scene = model_.scenes[size_t(sceneIndex)];
    if (scene.nodes.empty())
      return fail(ErrorCode::NoScene, "scene " + std::to_string(sceneIndex) + " has no nodes");
    std::vector<char> onStack(model_.nodes.size(), 0);
    for (int root : scene.nodes) {
      Status status = visit(root, identity(), onStack, 0);
      if (!status.isOk()) return status;
    }
    return Status::ok();
  }

  size_t degenerateDropped() const { return builder_.degenerateDropped(); }

 private:
  Status visit(int nodeIndex, const Matrix4& parent, std::vector<char>& onStack, int depth) {
    if (nodeIndex < 0 || size_t(nodeIndex) >= model_.nodes.size())
      return fail(ErrorCode::IndexOutOfRange, "the scene refers to node " +
                                                  std::to_string(nodeIndex) + " of " +
                                                  std::to_string(model_.nodes.size()));
    if (onStack[size_t(nodeIndex)] || depth > 1024)
      return fail(ErrorCode::RecursiveNodes,
                  "node " + std::to_string(nodeIndex) + " is its own ancestor (cyclic node graph)");
    onStack[size_t(nodeIndex)] = 1;
    const auto& node = model_.nodes[size_t(nodeIndex)];
    const Matrix4 world = multiply(parent, localTransform(node));
    if (node.mesh >= 0) {
      if (size_t(node.mesh) >= model_.meshes.size())
        return fail(ErrorCode::IndexOutOfRange, "node " + std::to_string(nodeIndex) +
                                                    " refers to mesh " + std::to_string(node.mesh) +
                                                    " of " + std::to_string(model_.meshes.size()));
      const auto& mesh = model_.meshes[size_t(node.mesh)];
      for (size_t p = 0; p < mesh.primitives.size(); ++p) {
        Status status = addPrimitive(mesh.primitives[p], world, node.mesh, p);
        if (!status.isOk()) return status;
      }
    }
    for (int child : node.children) {
      Status status = visit(child, world, onStack, depth + 1);
      if (!status.isOk()) return status;
    }
    onStack[size_t(nodeIndex)] = 0;
    return Status::ok();
  }

  Status addPrimitive(const tinygltf::Primitive& primitive, const Matrix4& world, int meshIndex,
                      size_t primitiveIndex) {
    const std::string where =
        "mesh " + std::to_string(meshIndex) + " primitive " + std::to_string(primitiveIndex);
    if (primitive.extensions.count("KHR_draco_mesh_compression"))
      return fail(ErrorCode::UnsupportedFeature,
                  where + " is Draco-compressed; open the model in the Popcard web page, which "
                          "decompresses it with three.js first");
    const int mode = primitive.mode < 0 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
        mode != TINYGLTF_MODE_TRIANGLE_FAN) {
      out_.warnings.push_back(where + " draws points or lines (mode " + std::to_string(mode) +
                              "); skipped");
      return Status::ok();
    }
    const auto position = primitive.attributes.find("POSITION");
    if (position == primitive.attributes.end()) {
      out_.warnings.push_back(where + " has no POSITION attribute; skipped");
      return Status::ok();
    }
    auto positions = readAccessor(model_, position->second, TINYGLTF_TYPE_VEC3,
                                  options_.maxTriangles * 3);
    if (!positions.isOk()) return positions.status();
    const size_t vertexCount = positions.value().size() / 3;

    std::vector<uint32_t> corners;
    if (primitive.indices >= 0) {
      auto indexValues =
          readAccessor(model_, primitive.indices, TINYGLTF_TYPE_SCALAR, options_.maxTriangles * 3);
      if (!indexValues.isOk()) return indexValues.status();
      const auto& accessor = model_.accessors[size_t(primitive.indices)];
      if (accessor.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ||
          accessor.componentType == TINYGLTF_COMPONENT_TYPE_BYTE ||
          accessor.componentType == TINYGLTF_COMPONENT_TYPE_SHORT || accessor.normalized)
        return fail(ErrorCode::ParseError, where + " has indices of a non-unsigned-integer type");
      corners.reserve(indexValues.value().size());
      for (double v : indexValues.value()) {
        if (v >= double(vertexCount))
          return fail(ErrorCode::IndexOutOfRange,
                      where + " index " + std::to_string(uint64_t(v)) + " is out of range for " +
                          std::to_string(vertexCount) + " vertices");
        corners.push_back(static_cast<uint32_t>(v));
      }
    } else {
      corners.resize(vertexCount);
      for (size_t i = 0; i < vertexCount; ++i) corners[i] = static_cast<uint32_t>(i);
    }

    std::vector<uint32_t> triangles = assembleTriangles(corners, mode);
    const size_t base = out_.mesh.positions.size() / 3;
    Status added = builder_.addPart(positions.value(), world, triangles, where);
    if (!added.isOk()) return added;
    return colour_.addPart(primitive, base, vertexCount, where);
  }

  static std::vector<uint32_t> assembleTriangles(const std::vector<uint32_t>& corners, int mode) {
    std::vector<uint32_t> triangles;
    const size_t n = corners.size();
    if (mode == TINYGLTF_MODE_TRIANGLES) {
      triangles.assign(corners.begin(), corners.begin() + std::ptrdiff_t(n - n % 3));
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      for (size_t i = 2; i < n; ++i) {
        // Every other strip triangle is flipped to keep a consistent winding.
        if (i % 2 == 0)
          triangles.insert(triangles.end(), {corners[i - 2], corners[i - 1], corners[i]});
        else
          triangles.insert(triangles.end(), {corners[i - 1], corners[i - 2], corners[i]});
      }
    } else {
      for (size_t i = 2; i < n; ++i)
        triangles.insert(triangles.end(), {corners[0], corners[i - 1], corners[i]});
    }
    return triangles;
  }

  const tinygltf::Model& model_;
  const LoadOptions& options_;
  LoadedMesh& out_;
  MeshBuilder builder_;
  ColourReader colour_;
};

Result<LoadedMesh> loadGltfUnguarded(const uint8_t* bytes, size_t size,
                                     const LoadOptions& options) {
  if (bytes == nullptr || size == 0) return fail(ErrorCode::BadMagic, "the file is empty");
  if (size > options.maxInputBytes)
    return fail(ErrorCode::TooLarge, "the file has " + std::to_string(size) +
                                         " bytes, over the limit of " +
                                         std::to_string(options.maxInputBytes));
  auto container = readContainer(bytes, size);
  if (!container.isOk()) return container.status();
  Status preflight = preflightJson(container.value());
  if (!preflight.isOk()) return preflight;

  tinygltf::TinyGLTF parser;
  ResolverContext context{&options.resolveResource, {}};
  tinygltf::FsCallbacks fs{&fileExists, &expandPath, &readWholeFile, &refuseWrite, &context};
  parser.SetFsCallbacks(fs);
  parser.SetImageLoader(&keepEncodedImage, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  const bool parsed =
      container.value().isGlb
          ? parser.LoadBinaryFromMemory(&model, &err, &warn, bytes, static_cast<unsigned>(size), "")
          : parser.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(bytes),
                                       static_cast<unsigned>(size), "");
  if (!parsed) {
    while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
    if (container.value().isGlb && !container.value().hasBinChunk &&
        err.find("BIN chunk") != std::string::npos)
      return fail(ErrorCode::MissingBuffer,
                  "the GLB file has no BIN chunk, but a buffer without a URI needs one");
    const bool aboutBuffer = err.find("buffer") != std::string::npos ||
                             err.find("uri") != std::string::npos ||
                             err.find("File not found") != std::string::npos ||
                             !context.lastError.empty();
    if (aboutBuffer)
      return fail(ErrorCode::MissingBuffer,
                  "a buffer could not be read" +
                      (context.lastError.empty() && !options.resolveResource
                           ? std::string(" (external files are not available here; use a .glb or "
                                         "a .gltf with embedded buffers)")
                           : std::string()) +
                      ": " + err);
    return fail(ErrorCode::ParseError, "glTF parse error: " + err);
  }

  LoadedMesh out;
  if (model.scenes.empty())
    return fail(ErrorCode::NoScene, "the file has no scene to draw");
  const int sceneIndex = model.defaultScene >= 0 ? model.defaultScene : 0;
  if (size_t(sceneIndex) >= model.scenes.size())
    return fail(ErrorCode::IndexOutOfRange, "the default scene " + std::to_string(sceneIndex) +
                                                " does not exist");
  SceneFlattener flattener(model, options, out);
  Status status = flattener.flattenScene(sceneIndex);
  if (!status.isOk()) return status;
  out.degenerateTrianglesDropped = flattener.degenerateDropped();
  return finishMesh(std::move(out));
}

}  // namespace

Result<LoadedMesh> loadGltf(const uint8_t* bytes, size_t size, const LoadOptions& options) {
  try {
    return loadGltfUnguarded(bytes, size, options);
  } catch (const std::bad_alloc&) {
    return fail(ErrorCode::TooLarge, "out of memory while reading the model");
  } catch (const std::length_error&) {
    return fail(ErrorCode::TooLarge, "out of memory while reading the model");
  } catch (const std::exception& e) {
    return fail(ErrorCode::ParseError, std::string("glTF parse error: ") + e.what());
  }
}

Result<LoadedMesh> loadGltf(const std::vector<uint8_t>& bytes, const LoadOptions& options) {
  return loadGltf(bytes.data(), bytes.size(), options);
}

}  // namespace popcard
