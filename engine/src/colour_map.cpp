// The colour map (colour_map.h) by CPU scan conversion into plan coordinates, in two passes: a
// depth pass that keeps, per pixel, the nearest triangle (the same visibility as render45), and
// a colour pass that shades each pixel once from its triangle. Shading only the visible point
// keeps texture sampling, the costly part, to one sample per pixel.
//
// The 45-degree projection is orthographic and so affine in plan coordinates: barycentric
// weights at a pixel centre interpolate colours and texture coordinates exactly, with no
// perspective correction.
#include "popcard/colour_map.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_set>
#include <utility>

namespace popcard {

namespace {

Status invalid(const std::string& message) { return Status(ErrorCode::InvalidArgument, message); }

// sRGB transfer (IEC 61966-2-1): decoding by table for the 256 byte values, encoding by a table
// of 4096 steps of linear light, far below one 8-bit step anywhere.
struct SrgbTables {
  float toLinear[256];
  uint8_t toSrgb[4097];
  SrgbTables() {
    for (int k = 0; k < 256; ++k) {
      const double c = k / 255.0;
      toLinear[k] = float(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
    }
    for (int k = 0; k <= 4096; ++k) {
      const double l = k / 4096.0;
      const double c = l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1 / 2.4) - 0.055;
      toSrgb[k] = uint8_t(std::lround(std::clamp(c, 0.0, 1.0) * 255));
    }
  }
  uint8_t encode(float linear) const { return toSrgb[int(std::clamp(linear, 0.0f, 1.0f) * 4096.0f + 0.5f)]; }
};

const SrgbTables& srgb() {
  static const SrgbTables tables;
  return tables;
}

// A texture in linear light, with its mipmap levels (box-filtered) built on first need.
class Sampler {
 public:
  explicit Sampler(const Texture& texture) : texture_(texture) {
    Level base{texture.width, texture.height, std::vector<float>(size_t(texture.width) * size_t(texture.height) * 3)};
    const auto& table = srgb().toLinear;
    for (size_t k = 0; k < base.texels.size() / 3; ++k)
      for (size_t c = 0; c < 3; ++c) base.texels[3 * k + c] = table[texture.rgba[4 * k + c]];
    levels_.push_back(std::move(base));
  }

  /// The filter and level for a triangle whose texels per pixel (in area) are `texelsPerPixel`.
  void choose(double texelsPerPixel, bool& linear, int& level) {
    const double lod = texelsPerPixel > 0 ? 0.5 * std::log2(texelsPerPixel) : 0;
    const TextureFilter filter = lod <= 0 ? texture_.magFilter : texture_.minFilter;
    linear = filter == TextureFilter::Linear || filter == TextureFilter::LinearMipmap;
    level = 0;
    if (filter == TextureFilter::NearestMipmap || filter == TextureFilter::LinearMipmap) {
      const int wanted = int(std::lround(std::max(0.0, lod)));
      while (int(levels_.size()) <= wanted && (levels_.back().width > 1 || levels_.back().height > 1)) addLevel();
      level = std::min(wanted, int(levels_.size()) - 1);
    }
  }

  void sample(double u, double v, bool linear, int level, float out[3]) const {
    const Level& l = levels_[size_t(level)];
    const double x = u * l.width, y = v * l.height;
    if (!linear) {
      const float* t = texel(l, int(std::floor(x)), int(std::floor(y)));
      out[0] = t[0], out[1] = t[1], out[2] = t[2];
      return;
    }
    const double fx = std::floor(x - 0.5), fy = std::floor(y - 0.5);
    const float ax = float(x - 0.5 - fx), ay = float(y - 0.5 - fy);
    const int ix = int(fx), iy = int(fy);
    const float *t00 = texel(l, ix, iy), *t10 = texel(l, ix + 1, iy), *t01 = texel(l, ix, iy + 1),
                *t11 = texel(l, ix + 1, iy + 1);
    for (int c = 0; c < 3; ++c) {
      const float top = t00[c] + ax * (t10[c] - t00[c]), bottom = t01[c] + ax * (t11[c] - t01[c]);
      out[c] = top + ay * (bottom - top);
    }
  }

 private:
  struct Level {
    int width, height;
    std::vector<float> texels;  // linear RGB
  };

  static int wrap(int k, int n, TextureWrap mode) {
    switch (mode) {
      case TextureWrap::ClampToEdge: return std::clamp(k, 0, n - 1);
      case TextureWrap::MirroredRepeat: {
        const int period = 2 * n;
        int m = k % period;
        if (m < 0) m += period;
        return m < n ? m : period - 1 - m;
      }
      case TextureWrap::Repeat: break;
    }
    const int m = k % n;
    return m < 0 ? m + n : m;
  }

  const float* texel(const Level& l, int x, int y) const {
    const size_t i = size_t(wrap(x, l.width, texture_.wrapS)), j = size_t(wrap(y, l.height, texture_.wrapT));
    return &l.texels[3 * (j * size_t(l.width) + i)];
  }

  void addLevel() {
    const Level& from = levels_.back();
    Level next{std::max(1, from.width / 2), std::max(1, from.height / 2), {}};
    next.texels.resize(size_t(next.width) * size_t(next.height) * 3);
    for (int y = 0; y < next.height; ++y)
      for (int x = 0; x < next.width; ++x) {
        const int x0 = std::min(2 * x, from.width - 1), x1 = std::min(2 * x + 1, from.width - 1);
        const int y0 = std::min(2 * y, from.height - 1), y1 = std::min(2 * y + 1, from.height - 1);
        for (size_t c = 0; c < 3; ++c) {
          auto at = [&](int i, int j) { return from.texels[3 * (size_t(j) * size_t(from.width) + size_t(i)) + c]; };
          next.texels[3 * (size_t(y) * size_t(next.width) + size_t(x)) + c] = 0.25f * (at(x0, y0) + at(x1, y0) + at(x0, y1) + at(x1, y1));
        }
      }
    levels_.push_back(std::move(next));
  }

  const Texture& texture_;
  std::vector<Level> levels_;
};

// The edge function of the plan edge opposite corner e, with its ends in a canonical order so
// that two triangles sharing an edge get exactly opposite values and a pixel centre on it is
// covered by at least one of them (as render45 does it): no speck of background between them.
struct Edge {
  double ax = 0, au = 0, bx = 0, bu = 0, sign = 1;
  double at(double x, double u) const { return sign * ((bx - ax) * (u - au) - (bu - au) * (x - ax)); }
};

// A triangle in the plan: corners (x, u), its edges, and the depth plane s(x, u).
struct PlanTriangle {
  double x[3], u[3];
  Edge edge[3];
  double s0 = 0, sx = 0, su = 0;  // s = s0 + sx (x - x[0]) + su (u - u[0])
  double area = 0;               // signed, twice the plan area; edge[e] / area is corner e's weight
};

Edge edgeOpposite(const PlanTriangle& t, int e) {
  const int a = (e + 1) % 3, b = (e + 2) % 3;
  Edge edge{t.x[a], t.u[a], t.x[b], t.u[b], 1};
  if (edge.bx < edge.ax || (edge.bx == edge.ax && edge.bu < edge.au)) {
    std::swap(edge.ax, edge.bx);
    std::swap(edge.au, edge.bu);
    edge.sign = -1;
  }
  return edge;
}

Status validate(const Mesh& mesh, const std::array<double, 16>& m, const Card& card, const ColourMapOptions& o) {
  if (Status s = validateCard(card); !s.isOk()) return s;
  if (!(std::isfinite(o.pitchMm) && o.pitchMm >= 0.05 && o.pitchMm <= 2))
    return invalid("ColourMapOptions.pitchMm = " + std::to_string(o.pitchMm) + " is outside 0.05..2");
  if (!(std::isfinite(o.shading) && o.shading >= 0 && o.shading <= 1))
    return invalid("ColourMapOptions.shading = " + std::to_string(o.shading) + " is outside 0..1");
  for (double v : m)
    if (!std::isfinite(v)) return invalid("modelToCardMm must be 16 finite numbers");
  const size_t vertices = mesh.positions.size() / 3;
  if (mesh.positions.size() % 3 != 0 || mesh.indices.size() % 3 != 0 || mesh.triangleParts.size() != mesh.indices.size() / 3)
    return invalid("Mesh arrays disagree (positions, indices, triangleParts lengths)");
  if (!mesh.colours.empty() && mesh.colours.size() != 4 * vertices)
    return invalid("Mesh.colours must be empty or 4 per vertex");
  if (!mesh.texcoords.empty() && mesh.texcoords.size() != 2 * vertices)
    return invalid("Mesh.texcoords must be empty or 2 per vertex");
  for (const PartColour& part : mesh.partColours)
    if (part.texture >= int32_t(mesh.textures.size()) || part.texture < -1)
      return invalid("Mesh.partColours names a texture that does not exist");
  for (const Texture& t : mesh.textures)
    if (t.width <= 0 || t.height <= 0 || t.rgba.size() != 4 * size_t(t.width) * size_t(t.height))
      return invalid("Mesh.textures holds a texture whose size disagrees with its texels");
  for (uint32_t index : mesh.indices)
    if (index >= vertices)
      return Status(ErrorCode::IndexOutOfRange, "Mesh index " + std::to_string(index) + " >= " + std::to_string(vertices));
  return Status::ok();
}

// Per-vertex normals in the card frame, area-weighted over the triangles sharing each vertex.
std::vector<float> smoothNormals(const Mesh& mesh, const std::vector<double>& card) {
  std::vector<double> sum(card.size(), 0.0);
  for (size_t t = 0; t < mesh.indices.size() / 3; ++t) {
    const size_t a = mesh.indices[3 * t], b = mesh.indices[3 * t + 1], c = mesh.indices[3 * t + 2];
    double e1[3], e2[3];
    for (size_t k = 0; k < 3; ++k) e1[k] = card[3 * b + k] - card[3 * a + k], e2[k] = card[3 * c + k] - card[3 * a + k];
    const double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
    // Turned toward the viewer, as the side the 45-degree view sees.
    const double toward = n[1] + n[2] >= 0 ? 1 : -1;
    for (size_t v : {a, b, c})
      for (size_t k = 0; k < 3; ++k) sum[3 * v + k] += toward * n[k];
  }
  std::vector<float> out(sum.size(), 0.0f);
  for (size_t v = 0; v < sum.size() / 3; ++v) {
    const double len = std::sqrt(sum[3 * v] * sum[3 * v] + sum[3 * v + 1] * sum[3 * v + 1] + sum[3 * v + 2] * sum[3 * v + 2]);
    if (len > 0)
      for (size_t k = 0; k < 3; ++k) out[3 * v + k] = float(sum[3 * v + k] / len);
  }
  return out;
}

size_t countDistinct(const std::vector<uint8_t>& rgb, size_t cap) {
  std::unordered_set<uint32_t> seen;
  uint32_t last = 0xffffffff;  // no colour: runs of one colour are looked up once
  for (size_t k = 0; k + 2 < rgb.size() && seen.size() < cap; k += 3) {
    const uint32_t colour = uint32_t(rgb[k]) << 16 | uint32_t(rgb[k + 1]) << 8 | rgb[k + 2];
    if (colour != last) seen.insert(colour), last = colour;
  }
  return seen.size();
}

}  // namespace

std::array<uint8_t, 3> ColourMap::at(double xMm, double uMm) const {
  const double fi = std::floor((xMm - originXMm) / pitchMm), fj = std::floor((topUMm - uMm) / pitchMm);
  if (!(fi >= 0 && fj >= 0 && fi < columns && fj < rows)) return backgroundRgb;
  const size_t k = 3 * (size_t(fj) * size_t(columns) + size_t(fi));
  return {rgb[k], rgb[k + 1], rgb[k + 2]};
}

Result<ColourMap> renderColourMap(const Mesh& mesh, const std::array<double, 16>& m, const Card& card,
                                  const ColourMapOptions& options) {
  if (Status s = validate(mesh, m, card, options); !s.isOk()) return s;
  const double p = options.pitchMm;
  const size_t vertexCount = mesh.positions.size() / 3;
  std::vector<double> cardPositions(3 * vertexCount);
  double xLo = HUGE_VAL, xHi = -HUGE_VAL, uLo = HUGE_VAL, uHi = -HUGE_VAL;
  for (size_t v = 0; v < vertexCount; ++v) {
    const double x = mesh.positions[3 * v], y = mesh.positions[3 * v + 1], z = mesh.positions[3 * v + 2];
    for (size_t r = 0; r < 3; ++r) cardPositions[3 * v + r] = m[r] * x + m[4 + r] * y + m[8 + r] * z + m[12 + r];
    const double px = cardPositions[3 * v], pu = cardPositions[3 * v + 1] - cardPositions[3 * v + 2];
    xLo = std::min(xLo, px), xHi = std::max(xHi, px), uLo = std::min(uLo, pu), uHi = std::max(uHi, pu);
  }
  for (double c : cardPositions)
    if (!std::isfinite(c)) return Status(ErrorCode::NonFiniteVertex, "a vertex is not finite after modelToCardMm");

  ColourMap map;
  map.pitchMm = p;
  map.backgroundRgb = options.backgroundRgb;
  map.sources = colourSources(mesh);
  // The grid of the whole sheet, then the model's box on it with a background pixel around.
  const double sheetColumns = std::ceil(card.widthMm / p - 1e-9);
  const double sheetRows = std::ceil((card.backHeightMm + card.floorDepthMm) / p - 1e-9);
  // Clamped in double first: a model far off the card must not overflow the int conversion.
  auto cell = [](double v, double count) { return int(std::clamp(v, 0.0, count)); };
  const int i0 = vertexCount ? cell(std::floor(xLo / p) - 1, sheetColumns) : 0;
  const int i1 = vertexCount ? cell(std::ceil(xHi / p) + 1, sheetColumns) : 0;
  const int j0 = vertexCount ? cell(std::floor((card.backHeightMm - uHi) / p) - 1, sheetRows) : 0;
  const int j1 = vertexCount ? cell(std::ceil((card.backHeightMm - uLo) / p) + 1, sheetRows) : 0;
  map.columns = std::max(0, i1 - i0);
  map.rows = std::max(0, j1 - j0);
  if (size_t(map.columns) * size_t(map.rows) > options.maxPixels)
    return invalid("ColourMapOptions.pitchMm = " + std::to_string(p) + " gives the model's colours " +
                   std::to_string(size_t(map.columns) * size_t(map.rows)) + " pixels on this card, over maxPixels = " +
                   std::to_string(options.maxPixels) + " (use a coarser colour pitch)");
  map.originXMm = i0 * p;
  map.topUMm = card.backHeightMm - j0 * p;
  const size_t pixels = size_t(map.columns) * size_t(map.rows);
  map.rgb.resize(3 * pixels);
  for (size_t k = 0; k < pixels; ++k)
    for (size_t c = 0; c < 3; ++c) map.rgb[3 * k + c] = options.backgroundRgb[c];
  if (pixels == 0) return map;

  // Pass 1: the nearest triangle per pixel centre.
  const size_t triangleCount = mesh.indices.size() / 3;
  std::vector<PlanTriangle> triangles(triangleCount);
  std::vector<float> bestS(pixels, -HUGE_VALF);
  std::vector<int32_t> owner(pixels, -1);
  const double baseTolerance = 1e-9 * std::max(card.widthMm, card.backHeightMm + card.floorDepthMm);
  for (size_t t = 0; t < triangleCount; ++t) {
    PlanTriangle& tri = triangles[t];
    double pt[3][3];
    for (size_t k = 0; k < 3; ++k) {
      const size_t v = mesh.indices[3 * t + k];
      for (size_t a = 0; a < 3; ++a) pt[k][a] = cardPositions[3 * v + a];
      tri.x[k] = pt[k][0];
      tri.u[k] = pt[k][1] - pt[k][2];
    }
    double e1[3], e2[3];
    for (size_t a = 0; a < 3; ++a) e1[a] = pt[1][a] - pt[0][a], e2[a] = pt[2][a] - pt[0][a];
    const double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    const double toward = n[1] + n[2];
    if (!(std::fabs(toward) > 1e-6 * length)) continue;  // edge-on, as render45
    tri.area = (tri.x[1] - tri.x[0]) * (tri.u[2] - tri.u[0]) - (tri.u[1] - tri.u[0]) * (tri.x[2] - tri.x[0]);
    if (tri.area == 0) continue;
    for (int e = 0; e < 3; ++e) tri.edge[e] = edgeOpposite(tri, e);
    tri.s0 = pt[0][2];
    tri.sx = -n[0] / toward;
    tri.su = -n[1] / toward;
    const double txLo = std::min({tri.x[0], tri.x[1], tri.x[2]}), txHi = std::max({tri.x[0], tri.x[1], tri.x[2]});
    const double tuLo = std::min({tri.u[0], tri.u[1], tri.u[2]}), tuHi = std::max({tri.u[0], tri.u[1], tri.u[2]});
    const int a0 = std::max(0, int(std::ceil((txLo - map.originXMm) / p - 0.5))),
              a1 = std::min(map.columns - 1, int(std::floor((txHi - map.originXMm) / p - 0.5)));
    const int b0 = std::max(0, int(std::ceil((map.topUMm - tuHi) / p - 0.5))),
              b1 = std::min(map.rows - 1, int(std::floor((map.topUMm - tuLo) / p - 0.5)));
    const double orientation = tri.area > 0 ? 1 : -1;
    for (int j = b0; j <= b1; ++j) {
      const double u = map.topUMm - (j + 0.5) * p;
      const double sBase = std::max(0.0, -u) - baseTolerance;
      for (int i = a0; i <= a1; ++i) {
        const double x = map.originXMm + (i + 0.5) * p;
        if (orientation * tri.edge[0].at(x, u) < 0 || orientation * tri.edge[1].at(x, u) < 0 ||
            orientation * tri.edge[2].at(x, u) < 0)
          continue;
        const double s = tri.s0 + tri.sx * (x - tri.x[0]) + tri.su * (u - tri.u[0]);
        const size_t c = size_t(j) * size_t(map.columns) + size_t(i);
        if (s < sBase || !(float(s) > bestS[c])) continue;
        bestS[c] = float(s);
        owner[c] = int32_t(t);
      }
    }
  }

  // Pass 2: each shown pixel's colour from its triangle.
  const bool hasVertexColours = !mesh.colours.empty(), hasTexcoords = !mesh.texcoords.empty();
  std::vector<Sampler> samplers;
  samplers.reserve(mesh.textures.size());
  for (const Texture& texture : mesh.textures) samplers.emplace_back(texture);
  std::vector<float> normals;
  if (options.shading > 0) normals = smoothNormals(mesh, cardPositions);
  const double lightLength = std::sqrt(0.3 * 0.3 + 0.8 * 0.8 + 0.52 * 0.52);
  const float light[3] = {float(-0.3 / lightLength), float(0.8 / lightLength), float(0.52 / lightLength)};
  const float shading = float(options.shading);
  const SrgbTables& tables = srgb();
  // Filter choices per triangle, made when its first pixel is shaded.
  std::vector<int8_t> levelOf(triangleCount, -1);
  std::vector<uint8_t> linearOf(triangleCount, 0);
  for (int j = 0; j < map.rows; ++j) {
    const double u = map.topUMm - (j + 0.5) * p;
    for (int i = 0; i < map.columns; ++i) {
      const size_t c = size_t(j) * size_t(map.columns) + size_t(i);
      const int32_t t = owner[c];
      if (t < 0) continue;
      ++map.modelPixels;
      const PlanTriangle& tri = triangles[size_t(t)];
      const double x = map.originXMm + (i + 0.5) * p;
      float w[3];
      for (int e = 0; e < 3; ++e) w[e] = float(tri.edge[e].at(x, u) / tri.area);
      size_t corner[3];
      for (size_t k = 0; k < 3; ++k) corner[k] = mesh.indices[3 * size_t(t) + k];
      const uint32_t part = mesh.triangleParts[size_t(t)];
      const PartColour white;
      const PartColour& colour = part < mesh.partColours.size() ? mesh.partColours[part] : white;
      float rgb[3] = {colour.factor[0], colour.factor[1], colour.factor[2]};
      if (hasVertexColours)
        for (size_t k = 0; k < 3; ++k)
          rgb[k] *= w[0] * mesh.colours[4 * corner[0] + k] + w[1] * mesh.colours[4 * corner[1] + k] + w[2] * mesh.colours[4 * corner[2] + k];
      if (colour.texture >= 0 && hasTexcoords) {
        const float tu = w[0] * mesh.texcoords[2 * corner[0]] + w[1] * mesh.texcoords[2 * corner[1]] + w[2] * mesh.texcoords[2 * corner[2]];
        const float tv = w[0] * mesh.texcoords[2 * corner[0] + 1] + w[1] * mesh.texcoords[2 * corner[1] + 1] + w[2] * mesh.texcoords[2 * corner[2] + 1];
        Sampler& sampler = samplers[size_t(colour.texture)];
        if (levelOf[size_t(t)] < 0) {
          const Texture& texture = mesh.textures[size_t(colour.texture)];
          const float* uv[3] = {&mesh.texcoords[2 * corner[0]], &mesh.texcoords[2 * corner[1]], &mesh.texcoords[2 * corner[2]]};
          const double uvArea = std::fabs(double(uv[1][0] - uv[0][0]) * (uv[2][1] - uv[0][1]) - double(uv[1][1] - uv[0][1]) * (uv[2][0] - uv[0][0]));
          const double texels = uvArea * texture.width * texture.height, planPixels = std::fabs(tri.area) / (p * p);
          bool linear = false;
          int level = 0;
          sampler.choose(planPixels > 0 ? texels / planPixels : 0, linear, level);
          levelOf[size_t(t)] = int8_t(std::min(level, 127));
          linearOf[size_t(t)] = linear ? 1 : 0;
        }
        float texel[3];
        sampler.sample(tu, tv, linearOf[size_t(t)] != 0, levelOf[size_t(t)], texel);
        for (size_t k = 0; k < 3; ++k) rgb[k] *= texel[k];
      }
      if (shading > 0) {
        float n[3], len2 = 0;
        for (size_t k = 0; k < 3; ++k) {
          n[k] = w[0] * normals[3 * corner[0] + k] + w[1] * normals[3 * corner[1] + k] + w[2] * normals[3 * corner[2] + k];
          len2 += n[k] * n[k];
        }
        const float lambert = len2 > 0 ? std::max(0.0f, (n[0] * light[0] + n[1] * light[1] + n[2] * light[2]) / std::sqrt(len2)) : 1.0f;
        for (float& channel : rgb) channel *= 1 - shading * (1 - lambert);
      }
      for (size_t k = 0; k < 3; ++k) map.rgb[3 * c + k] = tables.encode(rgb[k]);
    }
  }
  map.distinctColours = countDistinct(map.rgb, 257);
  return map;
}

}  // namespace popcard
