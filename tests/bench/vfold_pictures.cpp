// popcard_vfold_pictures: pictures of the slanted models (tests/support/slanted_models.h) for
// docs/images, seen from the 45-degree direction turned 25 degrees about the vertical, at 90
// degrees: the model (on a bare card), its vFolds Off and Auto cards, and the v-stage's structures in a
// bare card (their 90-degree frames, vstage.h; white where the see-through cut-outs are). Needs no kinematics: every patch is drawn from its own frame.
// Also writes MODEL-vstructures.fold, that bare card with the structures (exportFold): the
// source of tests/data/fold/vstage-tree.fold. Writes PNG files (RGB, stored deflate blocks: large but needing no library; the ones in
// docs/images were recompressed with zlib level 9). Not a test.
//
// usage: popcard_vfold_pictures OUTDIR MODEL...   (MODEL: a name from slantedModels())
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "popcard/design.h"
#include "popcard/exports.h"
#include "popcard/maps.h"
#include "popcard/plan.h"
#include "popcard/plan_from_grid.h"
#include "popcard/segment.h"
#include "support/slanted_models.h"
#include "design/vfold/vstage.h"

namespace {

using popcard::PlanPoint;
using popcard::Point3;

struct Sheet {
  popcard::PlaneFrame frame;
  popcard::PlanPolygon polygon;
  float colour[3];
};

Point3 sub(Point3 a, Point3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double dot(Point3 a, Point3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Point3 cross(Point3 a, Point3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
Point3 unit(Point3 a) {
  const double n = std::sqrt(dot(a, a));
  return {a.x / n, a.y / n, a.z / n};
}

bool inRing(const popcard::PlanRing& ring, PlanPoint p) {
  bool in = false;
  for (size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++)
    if ((ring[i].u > p.u) != (ring[j].u > p.u) &&
        p.x < (ring[j].x - ring[i].x) * (p.u - ring[i].u) / (ring[j].u - ring[i].u) + ring[i].x)
      in = !in;
  return in;
}

bool inPolygon(const popcard::PlanPolygon& polygon, PlanPoint p) {
  if (!inRing(polygon.outer, p)) return false;
  for (const auto& hole : polygon.holes)
    if (inRing(hole, p)) return false;
  return true;
}

std::vector<Sheet> sheetsOf(const popcard::Plan& plan) {
  std::vector<Sheet> out;
  for (const popcard::Patch& p : plan.patches) {
    const bool parallel = popcard::parallelPlaneOf(p.frame).has_value();
    Sheet s{p.frame, p.polygon, {0.93f, 0.91f, 0.86f}};
    if (p.role != popcard::PatchRole::Structure) s.colour[0] = s.colour[1] = s.colour[2] = 0.8f;
    if (!parallel) s.colour[0] = 0.62f, s.colour[1] = 0.78f, s.colour[2] = 0.95f;
    out.push_back(s);
  }
  return out;
}

// Each triangle of the placed mesh as a sheet of its own.
std::vector<Sheet> sheetsOf(const popcard::PlacedMesh& mesh) {
  std::vector<Sheet> out;
  const auto at = [&](uint32_t k) {
    return Point3{mesh.positions[3 * k], mesh.positions[3 * k + 1], mesh.positions[3 * k + 2]};
  };
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const Point3 a = at(mesh.indices[t]), b = at(mesh.indices[t + 1]), c = at(mesh.indices[t + 2]);
    const Point3 n = cross(sub(b, a), sub(c, a));
    if (dot(n, n) < 1e-18) continue;
    Sheet s;
    s.frame.xAxis = unit(sub(b, a));
    s.frame.uAxis = unit(cross(unit(n), s.frame.xAxis));
    s.frame.originMm = a;
    const auto plan = [&](Point3 q) { return PlanPoint{dot(sub(q, a), s.frame.xAxis), dot(sub(q, a), s.frame.uAxis)}; };
    s.polygon.outer = {plan(a), plan(b), plan(c)};
    s.colour[0] = 0.85f, s.colour[1] = 0.72f, s.colour[2] = 0.55f;
    out.push_back(s);
  }
  return out;
}

uint32_t crc32(const uint8_t* data, size_t n, uint32_t crc = 0) {
  crc = ~crc;
  for (size_t i = 0; i < n; ++i) {
    crc ^= data[i];
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

void put32(std::vector<uint8_t>& out, uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(uint8_t(v >> shift));
}

// PNG (RFC 2083) of 8-bit RGB rows, each prefixed by its filter byte, in a zlib stream of
// stored blocks (RFC 1950/1951).
void writePng(const std::string& file, int width, int height, const std::vector<uint8_t>& raw) {
  std::vector<uint8_t> z{0x78, 0x01};
  for (size_t at = 0; at < raw.size();) {
    const size_t n = std::min<size_t>(65535, raw.size() - at);
    z.push_back(at + n == raw.size() ? 1 : 0);
    z.push_back(uint8_t(n)), z.push_back(uint8_t(n >> 8)), z.push_back(uint8_t(~n)), z.push_back(uint8_t(~n >> 8));
    z.insert(z.end(), raw.begin() + std::ptrdiff_t(at), raw.begin() + std::ptrdiff_t(at + n));
    at += n;
  }
  uint32_t a = 1, b = 0;
  for (uint8_t v : raw) a = (a + v) % 65521, b = (b + a) % 65521;
  put32(z, (b << 16) | a);
  std::vector<uint8_t> png{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  const auto chunk = [&png](const char* type, const std::vector<uint8_t>& data) {
    put32(png, uint32_t(data.size()));
    std::vector<uint8_t> body(type, type + 4);
    body.insert(body.end(), data.begin(), data.end());
    png.insert(png.end(), body.begin(), body.end());
    put32(png, crc32(body.data(), body.size()));
  };
  std::vector<uint8_t> header;
  put32(header, uint32_t(width)), put32(header, uint32_t(height));
  header.insert(header.end(), {8, 2, 0, 0, 0});
  chunk("IHDR", header);
  chunk("IDAT", z);
  chunk("IEND", {});
  std::FILE* out = std::fopen(file.c_str(), "wb");
  if (!out) return;
  std::fwrite(png.data(), 1, png.size(), out);
  std::fclose(out);
  std::printf("wrote %s\n", file.c_str());
}

void render(const std::vector<Sheet>& sheets, const std::string& file) {
  const int width = 900, height = 420;
  const double mmPerPixel = 277.0 / 760;
  const double yaw = 25 * std::acos(-1.0) / 180;
  // The 45-degree view direction (0, -1, -1) turned about the vertical.
  const Point3 forward = unit({-std::sin(yaw), -1, -std::cos(yaw)});
  const Point3 right = unit(cross(forward, {0, 1, 0}));
  const Point3 up = cross(right, forward);
  const Point3 centre{138.5, 20, 30};
  const Point3 light = unit({-0.4, 0.8, 0.6});
  std::vector<float> rgb(size_t(width) * height * 3, 1.0f);
  std::vector<int> id(size_t(width) * height, -1);
  for (int py = 0; py < height; ++py)
    for (int px = 0; px < width; ++px) {
      const double sx = (px - width / 2.0) * mmPerPixel, sy = (height / 2.0 - py) * mmPerPixel;
      const Point3 o{centre.x + sx * right.x + sy * up.x - 500 * forward.x, centre.y + sx * right.y + sy * up.y - 500 * forward.y,
                     centre.z + sx * right.z + sy * up.z - 500 * forward.z};
      double best = 1e300;
      for (size_t k = 0; k < sheets.size(); ++k) {
        const popcard::PlaneFrame& f = sheets[k].frame;
        const Point3 n = f.printedNormal();
        const double along = dot(n, forward);
        if (std::fabs(along) < 1e-9) continue;
        const double t = dot(n, sub(f.originMm, o)) / along;
        if (t <= 0 || t >= best) continue;
        const Point3 hit{o.x + t * forward.x - f.originMm.x, o.y + t * forward.y - f.originMm.y, o.z + t * forward.z - f.originMm.z};
        if (!inPolygon(sheets[k].polygon, {dot(hit, f.xAxis), dot(hit, f.uAxis)})) continue;
        best = t;
        Point3 facing = n;
        if (along > 0) facing = {-n.x, -n.y, -n.z};
        const float shade = float(0.45 + 0.55 * std::max(0.0, dot(facing, light)));
        for (int c = 0; c < 3; ++c) rgb[(size_t(py) * width + px) * 3 + c] = sheets[k].colour[c] * shade;
        id[size_t(py) * width + px] = int(k);
      }
    }
  // Outlines where the visible sheet changes.
  for (int py = 0; py + 1 < height; ++py)
    for (int px = 0; px + 1 < width; ++px) {
      const size_t c = size_t(py) * width + px;
      if (id[c] != id[c + 1] || id[c] != id[c + width])
        for (int k = 0; k < 3; ++k) rgb[c * 3 + k] *= 0.35f;
    }
  std::vector<uint8_t> raw;
  for (int py = 0; py < height; ++py) {
    raw.push_back(0);  // filter: none
    for (int k = 0; k < width * 3; ++k)
      raw.push_back(uint8_t(std::lround(std::clamp(rgb[size_t(py) * width * 3 + size_t(k)], 0.0f, 1.0f) * 255)));
  }
  writePng(file, width, height, raw);
}

popcard::Plan bareCard(const popcard::Card& card, double pitch) {
  popcard::LabelGrid grid;
  grid.pitchMm = pitch;
  grid.columns = int(std::lround(card.widthMm / pitch));
  grid.rows = int(std::lround((card.backHeightMm + card.floorDepthMm) / pitch));
  grid.uTopMm = card.backHeightMm;
  for (int j = 0; j < grid.rows; ++j)
    for (int i = 0; i < grid.columns; ++i) grid.labels.push_back(grid.uTopMm - (j + 0.5) * pitch > 0 ? 0 : 1);
  return popcard::planFromGrid(grid, {{0, popcard::PatchRole::Back, {popcard::Orientation::V, 0}},
                                      {1, popcard::PatchRole::Floor, {popcard::Orientation::H, 0}}})
      .value();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: popcard_vfold_pictures OUTDIR MODEL...\n");
    return 2;
  }
  const std::string dir = argv[1];
  const popcard::Card card;
  for (int a = 2; a < argc; ++a)
    for (const popcard::test::SlantedModel& model : popcard::test::slantedModels()) {
      if (model.name != argv[a]) continue;
      auto placed = popcard::placeOnCard(model.mesh, card, model.placement);
      if (!placed.isOk()) return 1;
      std::vector<Sheet> modelSheets = sheetsOf(placed.value());
      for (const Sheet& base : sheetsOf(bareCard(card, 0.5))) modelSheets.push_back(base);
      render(modelSheets, dir + "/" + model.name + "-model.png");
      popcard::DesignFromMeshOptions options;
      options.placement = model.placement;
      options.design.vFolds = popcard::VFolds::Off;
      auto off = popcard::designFromMesh(model.mesh, card, options);
      if (!off.isOk()) return 1;
      render(sheetsOf(off.value().plan), dir + "/" + model.name + "-card-off.png");
      options.design.vFolds = popcard::VFolds::Auto;
      auto on = popcard::designFromMesh(model.mesh, card, options);
      if (!on.isOk()) return 1;
      render(sheetsOf(on.value().plan), dir + "/" + model.name + "-card-auto.png");
      auto maps = popcard::render45(placed.value(), card);
      auto seg = popcard::segment(maps.value());
      const popcard::detail::VStage stage =
          popcard::detail::findVStructures(maps.value(), seg.value(), card, popcard::detail::VStageSettings{});
      popcard::Plan plan = bareCard(card, maps.value().pitchMm);
      for (const auto& v : stage.structures) plan = popcard::detail::insertFound(plan, v).value();
      render(sheetsOf(plan), dir + "/" + model.name + "-vstructures.png");
      auto fold = popcard::exportFold(plan);
      if (!fold.isOk()) return 1;
      if (std::FILE* out = std::fopen((dir + "/" + model.name + "-vstructures.fold").c_str(), "wb")) {
        std::fwrite(fold.value().data(), 1, fold.value().size(), out);
        std::fclose(out);
      }
      std::printf("%s: %zu v-structures\n", model.name.c_str(), stage.structures.size());
    }
  return 0;
}
