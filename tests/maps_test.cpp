#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>

#include "popcard/design.h"
#include "popcard/maps.h"
#include "support/card_models.h"
#include "support/files.h"

using namespace popcard;

namespace {

using Vec3 = std::array<double, 3>;

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 along(const Vec3& a, const Vec3& d, double t) { return {a[0] + t * d[0], a[1] + t * d[1], a[2] + t * d[2]}; }

Vec3 vertex(const PlacedMesh& m, size_t t, size_t k) {
  const size_t v = m.indices[3 * t + k];
  return {m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]};
}

// Distance from p to triangle abc (closest-point regions, Ericson, Real-Time Collision Detection 5.1.5).
double pointTriangleDistance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  auto dist = [&](const Vec3& q) { const Vec3 d = sub(p, q); return std::sqrt(dot(d, d)); };
  if (d1 <= 0 && d2 <= 0) return dist(a);
  const Vec3 bp = sub(p, b);
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return dist(b);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return dist(along(a, ab, d1 / (d1 - d3)));
  const Vec3 cp = sub(p, c);
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return dist(c);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return dist(along(a, ac, d2 / (d2 - d6)));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return dist(along(b, sub(c, b), (d4 - d3) / ((d4 - d3) + (d5 - d6))));
  const double denom = 1 / (va + vb + vc);
  const Vec3 q = along(along(a, ab, vb * denom), ac, vc * denom);
  return dist(q);
}

// Largest s of any triangle whose plan projection strictly contains (x, u), brute force.
double frontmostS(const PlacedMesh& m, double x, double u) {
  double best = -HUGE_VAL;
  for (size_t t = 0; t < m.indices.size() / 3; ++t) {
    const Vec3 a = vertex(m, t, 0), b = vertex(m, t, 1), c = vertex(m, t, 2);
    const double ax = a[0], au = a[1] - a[2], bx = b[0], bu = b[1] - b[2], cx = c[0], cu = c[1] - c[2];
    const double area = (bx - ax) * (cu - au) - (bu - au) * (cx - ax);
    if (std::fabs(area) < 1e-9) continue;
    const double w0 = ((bx - x) * (cu - u) - (bu - u) * (cx - x)) / area;
    const double w1 = ((cx - x) * (au - u) - (cu - u) * (ax - x)) / area;
    const double w2 = 1 - w0 - w1;
    if (w0 <= 1e-9 || w1 <= 1e-9 || w2 <= 1e-9) continue;
    const double s = w0 * a[2] + w1 * b[2] + w2 * c[2];
    if (s >= std::max(0.0, -u)) best = std::max(best, s);
  }
  return best;
}

// Largest z of any triangle whose front projection (x, y) strictly contains (x, y), brute
// force; 0 (the back) where none does.
double frontmostZ(const PlacedMesh& m, double x, double y) {
  double best = 0;
  for (size_t t = 0; t < m.indices.size() / 3; ++t) {
    const Vec3 a = vertex(m, t, 0), b = vertex(m, t, 1), c = vertex(m, t, 2);
    const double area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    if (std::fabs(area) < 1e-9) continue;
    const double w0 = ((b[0] - x) * (c[1] - y) - (b[1] - y) * (c[0] - x)) / area;
    const double w1 = ((c[0] - x) * (a[1] - y) - (c[1] - y) * (a[0] - x)) / area;
    const double w2 = 1 - w0 - w1;
    if (w0 <= 1e-9 || w1 <= 1e-9 || w2 <= 1e-9) continue;
    best = std::max(best, w0 * a[2] + w1 * b[2] + w2 * c[2]);
  }
  return best;
}

// A shared model placed at yaw 30 and rendered at 1 mm: the input of the brute-force ray tests.
struct Rendered {
  PlacedMesh mesh;
  Maps45 maps;
};
Rendered renderAtYaw30(const char* file) {
  const Card card;
  PlacementOptions placement;
  placement.yawDeg = 30;
  Rendered out{test::placeSharedModel(file, card, placement), {}};
  MapOptions options;
  options.pitchMm = 1;
  auto rendered = render45(out.mesh, card, options);
  REQUIRE(rendered.isOk());
  out.maps = std::move(rendered).value();
  return out;
}

size_t cellIndex(const Maps45& maps, int i, int j) { return size_t(j) * size_t(maps.columns) + size_t(i); }

Status renderStatus(const MapOptions& options, const PlacedMesh& mesh, const Card& card = {}) {
  return render45(mesh, card, options).status();
}

void requireInvalid(const Status& status, const std::string& name) {
  INFO(status.message());
  CHECK(status.code() == ErrorCode::InvalidArgument);
  CHECK(status.message().find(name) != std::string::npos);
}

}  // namespace

TEST_CASE("every covered cell's point lies on its triangle with u = y - z", "[maps]") {
  const Card card;
  const double size = std::max(card.widthMm, card.backHeightMm + card.floorDepthMm);
  std::mt19937 random(45);
  std::uniform_real_distribution<double> yaw(-180, 180);
  MapOptions options;
  options.pitchMm = 1;
  for (const auto& model : test::sharedModels()) {
    for (int trial = 0; trial < 3; ++trial) {
      PlacementOptions placement;
      placement.yawDeg = trial == 0 ? 0 : yaw(random);
      INFO(model.file << " yaw " << placement.yawDeg);
      const PlacedMesh mesh = test::placeSharedModel(model.file, card, placement);
      auto rendered = render45(mesh, card, options);
      REQUIRE(rendered.isOk());
      const Maps45& maps = rendered.value();
      REQUIRE(maps.columns == 277);
      REQUIRE(maps.rows == 190);
      size_t covered = 0;
      double worst = 0;
      for (int j = 0; j < maps.rows; ++j) {
        for (int i = 0; i < maps.columns; ++i) {
          const size_t c = cellIndex(maps, i, j);
          const double s = maps.depthMm[c], u = maps.cellU(j);
          const Vec3 p{maps.cellX(i), u + s, s};
          REQUIRE(std::fabs((p[1] - p[2]) - u) <= 1e-12 * size);
          const double n = std::hypot(maps.normals[3 * c], maps.normals[3 * c + 1], maps.normals[3 * c + 2]);
          REQUIRE(n == Approx(1).epsilon(1e-6));
          const int32_t t = maps.triangle[c];
          if (t < 0) {
            // Base: the back above the fold, the floor below it.
            REQUIRE(t == (u >= 0 ? Maps45::kBack : Maps45::kFloor));
            REQUIRE(s == float(u >= 0 ? 0.0 : -u));
            continue;
          }
          ++covered;
          REQUIRE(maps.part[c] == int32_t(mesh.triangleParts[size_t(t)]));
          // The stored normal faces the viewer.
          REQUIRE(maps.normals[3 * c + 1] + maps.normals[3 * c + 2] > 0);
          const size_t tt = size_t(t);
          worst = std::max(worst, pointTriangleDistance(p, vertex(mesh, tt, 0), vertex(mesh, tt, 1), vertex(mesh, tt, 2)));
        }
      }
      CHECK(covered > 500);
      CHECK(worst <= 1e-6 * size);
    }
  }
}

TEST_CASE("the visible surface is the frontmost one (brute-force rays)", "[maps]") {
  std::mt19937 random(7);
  for (const char* file : {"house.glb", "stairs.glb", "torus.glb", "bunny.glb"}) {
    const auto [mesh, maps] = renderAtYaw30(file);
    std::uniform_int_distribution<int> column(0, maps.columns - 1), row(0, maps.rows - 1);
    for (int sample = 0; sample < 300; ++sample) {
      const int i = column(random), j = row(random);
      const size_t c = cellIndex(maps, i, j);
      const double brute = frontmostS(mesh, maps.cellX(i), maps.cellU(j));
      INFO(file << " cell " << i << "," << j << " stored s " << maps.depthMm[c] << " brute " << brute);
      if (brute > -HUGE_VAL) {
        REQUIRE(maps.triangle[c] >= 0);
        REQUIRE(maps.depthMm[c] >= brute - 1e-4);
      }
    }
  }
}

TEST_CASE("the front view is the model's frontmost z over the back (brute-force rays)", "[maps]") {
  std::mt19937 random(11);
  for (const char* file : {"house.glb", "sphere.glb", "torus.glb", "bunny.glb"}) {
    const auto [mesh, maps] = renderAtYaw30(file);
    REQUIRE(maps.frontRows == 95);
    REQUIRE(maps.frontDepthMm.size() == size_t(maps.columns) * 95);
    std::uniform_int_distribution<int> column(0, maps.columns - 1), row(0, maps.frontRows - 1);
    size_t onModel = 0, above = 0;
    for (int sample = 0; sample < 400; ++sample) {
      const int i = column(random), k = row(random);
      const size_t c = size_t(k) * size_t(maps.columns) + size_t(i);
      // Front row k shares its centre height with plan row k: y = u.
      const double brute = frontmostZ(mesh, maps.cellX(i), maps.cellU(k));
      INFO(file << " front cell " << i << "," << k << " stored z " << maps.frontDepthMm[c] << " brute " << brute);
      REQUIRE(maps.frontDepthMm[c] >= brute - 1e-4);
      // Higher only where the centre lies on an edge, which the strict brute force misses.
      above += maps.frontDepthMm[c] > brute + 1e-4;
      const double n = std::hypot(maps.frontNormals[3 * c], maps.frontNormals[3 * c + 1], maps.frontNormals[3 * c + 2]);
      REQUIRE(n == Approx(1).epsilon(1e-5));
      REQUIRE(maps.frontNormals[3 * c + 2] > 0);  // turned toward the viewer
      onModel += brute > 0;
    }
    CHECK(onModel > 10);
    CHECK(above <= 2);
  }
}

TEST_CASE("geometry behind the back or under the floor is ignored", "[maps]") {
  // Hand-made meshes (placement would have clipped them): a square behind the back and one
  // under the floor.
  PlacedMesh mesh;
  mesh.positions = {10, 10, -5, 50, 10, -5, 50, 50, -5, 10, 50, -5,
                    10, -5, 10, 50, -5, 10, 50, -5, 50, 10, -5, 50};
  mesh.indices = {0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7};
  mesh.triangleParts = {0, 0, 1, 1};
  auto rendered = render45(mesh, Card{}, MapOptions{});
  REQUIRE(rendered.isOk());
  for (int32_t t : rendered.value().triangle) REQUIRE(t < 0);
}

TEST_CASE("the house shows its front wall and front roof slope; the back slope is edge-on", "[maps]") {
  const test::RenderedModel house = test::renderPlacedSharedModel("house.glb", 1);
  const PlacedMesh& mesh = house.mesh;
  const Maps45& maps = house.maps;
  // Model frame: front wall z = 0.06 m, y 0..0.05; roof slope from (y, z) = (0.05, 0.065) to
  // (0.08, 0.035); placement shifts z by -0.005 m (the eave) and scales.
  const double k = mesh.scale;
  auto cellAt = [&](double yModel, double zModel) {
    const double u = k * yModel - k * (zModel - 0.005);
    const int i = int(Card{}.widthMm / 2 / maps.pitchMm);
    const int j = int((maps.uTopMm - u) / maps.pitchMm);
    return cellIndex(maps, i, j);
  };
  const size_t wall = cellAt(0.025, 0.06), roof = cellAt(0.065, 0.05), aboveRidge = cellAt(0.09, 0.035);
  CHECK(maps.depthMm[wall] == Approx(k * 0.055).margin(1e-3));
  CHECK(maps.normals[3 * wall + 2] == Approx(1));
  CHECK(maps.normals[3 * roof + 1] == Approx(std::sqrt(0.5)));
  CHECK(maps.normals[3 * roof + 2] == Approx(std::sqrt(0.5)));
  CHECK(maps.triangle[aboveRidge] == Maps45::kBack);
}

TEST_CASE("contours: the sphere's silhouette is its projected ellipse; stairs have creases", "[maps]") {
  const Card card;
  MapOptions options;
  options.pitchMm = 1;
  const PlacedMesh sphere = test::placeSharedModel("sphere.glb", card);
  auto rendered = render45(sphere, card, options);
  REQUIRE(rendered.isOk());
  const Maps45& maps = rendered.value();
  REQUIRE(!maps.contours.empty());
  const double r = (sphere.boundsMaxMm[0] - sphere.boundsMinMm[0]) / 2;
  const double cx = (sphere.boundsMinMm[0] + sphere.boundsMaxMm[0]) / 2;
  const double cu = (sphere.boundsMinMm[1] + sphere.boundsMaxMm[1]) / 2 -
                    (sphere.boundsMinMm[2] + sphere.boundsMaxMm[2]) / 2;
  double silhouetteLength = 0;
  size_t silhouettes = 0;
  for (const PlanPolyline& line : maps.contours) {
    REQUIRE(line.points.size() >= 4);
    if (line.kind != PlanPolyline::Kind::Silhouette) continue;
    ++silhouettes;
    for (size_t p = 0; p + 1 < line.points.size(); p += 2) {
      const double ex = (line.points[p] - cx) / r, eu = (line.points[p + 1] - cu) / (r * std::sqrt(2.0));
      REQUIRE(std::hypot(ex, eu) == Approx(1).margin(0.03));
      if (p + 3 < line.points.size())
        silhouetteLength += std::hypot(line.points[p + 2] - line.points[p], line.points[p + 3] - line.points[p + 1]);
    }
  }
  // Chained into few polylines whose length is the ellipse perimeter (semi-axes r, r sqrt 2).
  CHECK(silhouettes >= 1);
  CHECK(silhouettes <= 4);
  const double a = r * std::sqrt(2.0), b = r;
  const double perimeter = 3.14159265358979 * (3 * (a + b) - std::sqrt((3 * a + b) * (a + 3 * b)));
  CHECK(silhouetteLength == Approx(perimeter).epsilon(0.05));

  const PlacedMesh stairsMesh = test::placeSharedModel("stairs.glb", card);
  auto stairs = render45(stairsMesh, card, options);
  REQUIRE(stairs.isOk());
  // Every step's nosing (tread meets riser, 90 degrees) is a crease across the whole width, at
  // plan u = tread height - riser depth.
  size_t noses = 0;
  const double width = stairsMesh.boundsMaxMm[0] - stairsMesh.boundsMinMm[0];
  for (const PlanPolyline& line : stairs.value().contours) {
    if (line.kind != PlanPolyline::Kind::Crease) continue;
    const double dx = line.points[line.points.size() - 2] - line.points[0];
    const double du = line.points.back() - line.points[1];
    noses += std::fabs(du) < 1e-9 && std::fabs(std::fabs(dx) - width) < 1e-6 ? 1 : 0;
  }
  CHECK(noses == 6);
}

TEST_CASE("bad map options and inconsistent meshes are rejected", "[maps]") {
  const PlacedMesh mesh = test::placeSharedModel("house.glb");
  MapOptions o;
  o.pitchMm = 0.01;
  requireInvalid(renderStatus(o, mesh), "pitchMm");
  o.pitchMm = std::numeric_limits<double>::quiet_NaN();
  requireInvalid(renderStatus(o, mesh), "pitchMm");
  o = {};
  o.creaseAngleDeg = -1;
  requireInvalid(renderStatus(o, mesh), "creaseAngleDeg");
  o = {};
  o.maxMapBytes = 1000 * kMapBytesPerCell;
  const Status overBudget = renderStatus(o, mesh);
  CHECK(overBudget.code() == ErrorCode::TooLarge);
  CHECK(overBudget.message().find("pitchMm") != std::string::npos);
  Card card;
  card.floorDepthMm = 1;
  requireInvalid(renderStatus({}, mesh, card), "floorDepthMm");
  PlacedMesh broken = mesh;
  broken.triangleParts.pop_back();
  requireInvalid(renderStatus({}, broken), "triangleParts");
  broken = mesh;
  broken.indices[4] = uint32_t(mesh.positions.size());
  CHECK(renderStatus({}, broken).code() == ErrorCode::IndexOutOfRange);
  broken = mesh;
  broken.positions[7] = std::numeric_limits<double>::quiet_NaN();
  CHECK(renderStatus({}, broken).code() == ErrorCode::NonFiniteVertex);
}

// 40000 x 80000 cells: their maps would need 141 GB. Refused from the card and the pitch alone,
// before anything is allocated (the sanitizer build would abort on an allocation that size).
TEST_CASE("maps of a 2 m card at the finest pitch are TooLarge before anything is allocated", "[maps][toolarge]") {
  Card card;
  card.widthMm = card.backHeightMm = card.floorDepthMm = 2000;
  MapOptions o;
  o.pitchMm = 0.05;
  const Status status = renderStatus(o, test::placeSharedModel("house.glb", card), card);
  INFO(status.message());
  CHECK(status.code() == ErrorCode::TooLarge);
  CHECK(status.message().find("pitchMm") != std::string::npos);
  CHECK(status.message().find("need 140800 MB") != std::string::npos);

  DesignFromMeshOptions design;
  design.cardPreset.clear();
  design.maps = o;
  auto designed = designFromMesh(test::loadSharedModel("house.glb"), card, design);
  CHECK(designed.status().code() == ErrorCode::TooLarge);
}
