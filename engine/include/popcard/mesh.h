// Triangle meshes in, with everything a user may drop: glTF 2.0 (.gltf with data URIs, .glb),
// or flat arrays that the web page decoded from OBJ/STL/PLY/Draco/meshopt with three.js.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "popcard/status.h"

namespace popcard {

/// How a texture is sampled (glTF sampler): wrap per axis and the filters.
enum class TextureWrap : uint8_t { Repeat, ClampToEdge, MirroredRepeat };
enum class TextureFilter : uint8_t {
  Nearest,
  Linear,
  /// The minification filters with mipmaps: the level nearest the pixel's footprint, sampled
  /// nearest or bilinear (the *_MIPMAP_LINEAR filters are read as their _NEAREST level choice).
  NearestMipmap,
  LinearMipmap,
};

/// A decoded base-colour texture: RGBA8, sRGB-encoded as glTF stores it, row 0 at v = 0.
struct Texture {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;  ///< 4 bytes per texel, width x height
  TextureWrap wrapS = TextureWrap::Repeat, wrapT = TextureWrap::Repeat;
  TextureFilter magFilter = TextureFilter::Linear;  ///< glTF default when the sampler names none
  TextureFilter minFilter = TextureFilter::LinearMipmap;
};

/// The base colour of one part (glTF pbrMetallicRoughness): linear RGBA factor times the
/// texture (when texture >= 0, sampled at the part's texcoords) times the vertex colours.
struct PartColour {
  float factor[4] = {1, 1, 1, 1};  ///< baseColorFactor, linear, 0..1
  int32_t texture = -1;            ///< index into Mesh::textures, or -1
};

/// A world-space triangle soup in the glTF frame: metres, +Y up, the model's front towards +Z.
/// The colour fields are optional: a mesh without them is white.
struct Mesh {
  std::vector<float> positions;        ///< xyz interleaved: vertex i is positions[3i..3i+2]
  std::vector<uint32_t> indices;       ///< 3 per triangle, each < positions.size()/3
  std::vector<uint32_t> triangleParts; ///< per triangle: the part (primitive instance) it came from
  /// RGBA per vertex, linear 0..1 (glTF COLOR_0); empty when no part has vertex colours (parts
  /// without them are white where another part has them).
  std::vector<float> colours;
  /// uv per vertex (TEXCOORD_0, or the set the texture names, with KHR_texture_transform
  /// already applied); empty when no part is textured.
  std::vector<float> texcoords;
  /// Per part (indexed by triangleParts); empty or shorter: the missing parts are white.
  std::vector<PartColour> partColours;
  std::vector<Texture> textures;
};

/// Where a mesh's colour comes from; all false for a plain (white) mesh.
struct ColourSources {
  bool factor = false;         ///< some part's baseColorFactor is not white
  bool texture = false;        ///< some part is textured
  bool vertexColours = false;  ///< the mesh has vertex colours
  bool any() const { return factor || texture || vertexColours; }
};

/// What colour the mesh carries, by looking at its colour fields.
ColourSources colourSources(const Mesh& mesh);

/// Size facts about a mesh, in the mesh's own units (metres for glTF).
struct MeshStats {
  size_t triangleCount = 0;
  size_t vertexCount = 0;
  size_t partCount = 0;
  std::array<double, 3> boundsMin{};  ///< component-wise minimum of all vertices
  std::array<double, 3> boundsMax{};  ///< component-wise maximum of all vertices
  double largestExtent = 0;           ///< max over axes of boundsMax - boundsMin
};

/// Reads a resource a .gltf refers to by relative URI (e.g. "model.bin"); returns its bytes, or a
/// Status when it cannot be read. The native CLI reads sibling files; the browser passes none.
using ResourceResolver = std::function<Result<std::vector<uint8_t>>(const std::string& uri)>;

/// Limits and hooks for loading. Every limit fails with ErrorCode::TooLarge when exceeded.
struct LoadOptions {
  size_t maxInputBytes = size_t{512} << 20;  ///< largest accepted file; default 512 MiB
  size_t maxTriangles = 5'000'000;           ///< most triangles after flattening; default 5 million
  /// Relative longest-edge ratio below which a triangle counts as degenerate and is dropped:
  /// a triangle whose height is under this fraction of its longest edge. Default 1e-9.
  double degenerateRatio = 1e-9;
  /// Resolves external buffer URIs. Empty (default): an external buffer is ErrorCode::MissingBuffer.
  /// It also reads external images; one that cannot be read is left out with a warning.
  ResourceResolver resolveResource;
  /// Largest decoded texture, in texels (width x height); larger ones are left out with a
  /// warning. Default 16 million (64 MB of RGBA).
  size_t maxTextureTexels = size_t{16} << 20;
};

/// A mesh together with what loading it dropped or noticed.
struct LoadedMesh {
  Mesh mesh;
  MeshStats stats;
  size_t degenerateTrianglesDropped = 0;
  std::vector<std::string> warnings;  ///< e.g. skipped point or line primitives
};

/// Computes the stats of any mesh (bounds are zero for an empty mesh).
MeshStats meshStats(const Mesh& mesh);

/// Loads a glTF 2.0 asset from memory: GLB (with or without a BIN chunk) or JSON glTF whose
/// buffers are data URIs (or external, through options.resolveResource). Flattens every node of
/// the default scene (scene 0 when none is marked) with its TRS or matrix transform into one
/// world-space mesh. TRIANGLES, TRIANGLE_STRIP and TRIANGLE_FAN primitives are read, indexed or
/// not, with any accessor component type (normalized integers dequantised, as for
/// KHR_mesh_quantization), sparse accessors and byte strides. Points and lines are skipped with
/// a warning; animations are ignored. Colour (Mesh::colours, texcoords, partColours, textures):
/// each primitive's material baseColorFactor and baseColorTexture (its texCoord set, its
/// sampler's wrap and filters, KHR_texture_transform) and COLOR_0 (VEC3 or VEC4, float or
/// normalized unsigned byte or short). PNG and JPEG images are decoded (embedded, in a buffer
/// view, or external through options.resolveResource); any other image type (the first bytes
/// name it: KTX2, WebP, TGA, GIF, BMP ...), an image that cannot be read or decoded, or one over
/// maxTextureTexels leaves that texture out with a warning naming the image and the format,
/// and the part keeps its factor and vertex colours: the card is printed without the texture.
///
/// Bad input never crashes: it returns BadMagic, BadVersion, Truncated, ParseError,
/// MissingBuffer, IndexOutOfRange, NonFiniteVertex, RecursiveNodes, NoScene, NoTriangles,
/// TooLarge or UnsupportedFeature (Draco and meshopt compression: the web page decodes those
/// with three.js and calls meshFromArrays), each with a message naming the offending element.
Result<LoadedMesh> loadGltf(const uint8_t* bytes, size_t size, const LoadOptions& options = {});
Result<LoadedMesh> loadGltf(const std::vector<uint8_t>& bytes, const LoadOptions& options = {});

/// Builds a mesh from flat arrays (xyz positions, 3 indices per triangle; empty indices means
/// consecutive vertex triples). Same checks as loadGltf: IndexOutOfRange, NonFiniteVertex,
/// NoTriangles, TooLarge, InvalidArgument when a length is not a multiple of 3.
/// `colours` (optional) are per-vertex RGBA, linear 0..1, as three.js loaders give OBJ, PLY
/// and material colours (the page bakes a material's colour into its vertices): empty, or 4
/// per vertex; InvalidArgument naming `colours` for another length or a value outside 0..1 or
/// not finite.
Result<LoadedMesh> meshFromArrays(const std::vector<float>& positions,
                                  const std::vector<uint32_t>& indices,
                                  const LoadOptions& options = {},
                                  const std::vector<float>& colours = {});

}  // namespace popcard
