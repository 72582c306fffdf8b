// Procedural slanted models in the spirit of the thesis' Figs. 4.16-4.19 (v-folds spec 9.3),
// for the v-stage tests and the bench (scripts/bench --vfolds): triangular blocks (tetrahedra
// in the corner of back and floor) with any angles and headings, a tree of three of them, and a
// house with a gable roof, straight or turned about the vertical.
//
// Engine headers only (no Catch2), so the bench can include it.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "popcard/mesh.h"
#include "popcard/placement.h"

namespace popcard::test {

/// A tetrahedron in card mm: vertex O = (xOMm, 0, 0) on the central fold, one edge on the back
/// at omegaAlphaDeg from the heading (+x for heading 1, -x for -1), one on the floor at
/// omegaBetaDeg, and a tip. With tipShiftMm zero the tip lies where a v-structure's ridge
/// points for those base angles (Theorem V1 at 90 degrees), so a v-structure can show the block
/// exactly; a shift makes the block's angles arbitrary.
struct TriangularBlock {
  double xOMm = 138;
  int heading = 1;
  double omegaAlphaDeg = 60, omegaBetaDeg = 30;
  double sideAMm = 50, sideBMm = 50, ridgeMm = 50;
  double tipShiftMm[3] = {0, 0, 0};
};

namespace slanted_detail {
struct V3 {
  double x, y, z;
};
inline V3 add(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 sub(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 mul(V3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
inline double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }

// Appends triangle (p, q, r) to `mesh`, wound so that its normal points away from `inside`.
inline void triangle(Mesh& mesh, V3 p, V3 q, V3 r, V3 inside) {
  if (dot(cross(sub(q, p), sub(r, p)), sub(p, inside)) < 0) std::swap(q, r);
  for (const V3& v : {p, q, r}) {
    mesh.indices.push_back(uint32_t(mesh.positions.size() / 3));
    mesh.positions.push_back(float(v.x));
    mesh.positions.push_back(float(v.y));
    mesh.positions.push_back(float(v.z));
  }
  mesh.triangleParts.push_back(0);
}
}  // namespace slanted_detail

/// The blocks as one mesh, in card mm (place it with placedAsIs).
inline Mesh triangularBlocksMesh(const std::vector<TriangularBlock>& blocks) {
  using namespace slanted_detail;
  const double kDeg = 3.14159265358979323846 / 180;
  Mesh mesh;
  for (const TriangularBlock& b : blocks) {
    const double s = b.heading < 0 ? -1 : 1;
    const V3 o{b.xOMm, 0, 0};
    const V3 ea{s * std::cos(b.omegaAlphaDeg * kDeg), std::sin(b.omegaAlphaDeg * kDeg), 0};
    const V3 eb{s * std::cos(b.omegaBetaDeg * kDeg), 0, std::sin(b.omegaBetaDeg * kDeg)};
    V3 m = add(ea, eb);
    m = mul(m, 1 / std::sqrt(dot(m, m)));
    const V3 ahead{s, 0, 0};
    const V3 r = sub(mul(m, 2 * dot(ahead, m)), ahead);
    const V3 a = add(o, mul(ea, b.sideAMm)), f = add(o, mul(eb, b.sideBMm));
    const V3 t = add(add(o, mul(r, b.ridgeMm)), V3{b.tipShiftMm[0], b.tipShiftMm[1], b.tipShiftMm[2]});
    const V3 inside = mul(add(add(o, a), add(f, t)), 0.25);
    triangle(mesh, o, a, t, inside);
    triangle(mesh, o, t, f, inside);
    triangle(mesh, a, f, t, inside);
    triangle(mesh, o, f, a, inside);
  }
  return mesh;
}

/// A fan of 2n triangles at O = (xOMm, 0, 0) standing as a v-path of n structures stands at 90
/// degrees (v-folds spec 3.4, Figs. 4.16-4.19's nested blocks): plan rays rho_0 = omegaAlpha,
/// rho_k = rho_(k-1) minus the patch angles alpha_1, beta_1, alpha_2, ... in turn; each level a
/// v-structure on the (virtual) ridge of the level below. Built here from spherical geometry,
/// independently of the engine: level k's ridge is its base direction turned half about the
/// bisector of its side folds (Theorem V1 on a hinge), and the next level's side folds turn from
/// this level's in the planes of its two patches. The angles must meet Prop. 4.1.
/// lastRidgeTurnDeg turns the last (real) ridge towards the next ray, in the plane of the two,
/// after that: the fan then breaks Prop. 4.1 by about that much (q_n+1 narrower, q_n wider),
/// as a model's faces would, for the v-stage to adjust.
struct VPathFan {
  double xOMm = 138;
  int heading = 1;
  double omegaAlphaDeg = 45;
  std::vector<double> alphaDeg{15, 15}, betaDeg{20, 25};
  double radiusMm = 45;
  double lastRidgeTurnDeg = 0;
};

inline Mesh vPathFanMesh(const VPathFan& fan) {
  using namespace slanted_detail;
  const double kDeg = 3.14159265358979323846 / 180;
  const size_t n = fan.alphaDeg.size();
  const double s = fan.heading < 0 ? -1 : 1;
  std::vector<double> rho{fan.omegaAlphaDeg};
  for (size_t k = 0; k < n; ++k) rho.push_back(rho.back() - fan.alphaDeg[k]), rho.push_back(rho.back() - fan.betaDeg[k]);
  const auto unit = [](V3 v) { return mul(v, 1 / std::sqrt(dot(v, v))); };
  // The direction at `angleDeg` from `from` towards `towards`, in their plane.
  const auto turn = [&](V3 from, V3 towards, double angleDeg) {
    const V3 perp = unit(sub(towards, mul(from, dot(from, towards))));
    return add(mul(from, std::cos(angleDeg * kDeg)), mul(perp, std::sin(angleDeg * kDeg)));
  };
  std::vector<V3> d(2 * n + 1);
  d[0] = {s * std::cos(rho[0] * kDeg), std::sin(rho[0] * kDeg), 0};
  d[2 * n] = {s * std::cos(rho[2 * n] * kDeg), 0, -std::sin(rho[2 * n] * kDeg)};
  V3 base{s, 0, 0};
  for (size_t k = 1; k <= n; ++k) {
    const V3 a = d[k - 1], b = d[2 * n + 1 - k];
    const V3 m = unit(add(a, b));
    const V3 ridge = sub(mul(m, 2 * dot(base, m)), base);
    if (k == n) {
      d[n] = ridge;
    } else {
      d[k] = turn(a, ridge, rho[k - 1] - rho[k]);
      d[2 * n - k] = turn(b, ridge, rho[2 * n - k] - rho[2 * n + 1 - k]);
    }
    base = ridge;
  }
  if (fan.lastRidgeTurnDeg != 0) d[n] = turn(d[n], d[n + 1], fan.lastRidgeTurnDeg);
  Mesh mesh;
  const V3 o{fan.xOMm, 0, 0};
  const V3 viewer{0, 1, 1};
  std::vector<V3> rim;
  for (const V3& dir : d) rim.push_back(add(o, mul(dir, fan.radiusMm)));
  // The fan alone, facing the 45-degree viewer: a cap over its rim would stand in front of the
  // mountain-folded levels, which no v-path can carry (spec 5.2.3).
  for (size_t k = 0; k < 2 * n; ++k) triangle(mesh, o, rim[k], rim[k + 1], sub(o, viewer));
  return mesh;
}

/// Placement that keeps a mesh already in card mm as it is.
inline PlacementOptions asIs() {
  PlacementOptions p;
  p.scale = 1;
  p.offsetXMm = p.offsetYMm = p.offsetZMm = 0;
  return p;
}

/// A house in model units (metres, +Y up, front +Z): a body 2 x 1 x 1 with a gable roof 0.6
/// high whose ridge runs along x.
inline Mesh gableHouseMesh() {
  using namespace slanted_detail;
  Mesh mesh;
  const double w = 1, d = 0.5, h = 1, top = 1.6;
  const V3 inside{0, 0.6, 0};
  const V3 c[8] = {{-w, 0, -d}, {w, 0, -d}, {w, 0, d}, {-w, 0, d}, {-w, h, -d}, {w, h, -d}, {w, h, d}, {-w, h, d}};
  const auto quad = [&](V3 p, V3 q, V3 r, V3 s) { triangle(mesh, p, q, r, inside), triangle(mesh, p, r, s, inside); };
  quad(c[0], c[1], c[2], c[3]);  // bottom
  quad(c[3], c[2], c[6], c[7]);  // front
  quad(c[1], c[0], c[4], c[5]);  // back
  const V3 ridgeL{-w, top, 0}, ridgeR{w, top, 0};
  quad(c[7], c[6], ridgeR, ridgeL);  // front slope
  quad(c[5], c[4], ridgeL, ridgeR);  // back slope
  quad(c[0], c[3], c[7], c[4]);      // left wall
  triangle(mesh, c[7], ridgeL, c[4], inside);
  quad(c[2], c[1], c[5], c[6]);  // right wall
  triangle(mesh, c[6], c[5], ridgeR, inside);
  return mesh;
}

struct SlantedModel {
  std::string name;
  Mesh mesh;
  PlacementOptions placement;
};

/// The bench's and tests' slanted models.
inline std::vector<SlantedModel> slantedModels() {
  std::vector<SlantedModel> out;
  // A series of blocks with different angles and headings, two with tips off their v. (Base
  // angles above ~50 degrees turn a face nearly edge-on to the 45-degree view.)
  TriangularBlock b1{30, 1, 35, 30, 40, 40, 40, {0, 0, 0}};
  TriangularBlock b2{125, -1, 30, 40, 35, 35, 38, {0, 0, 0}};
  TriangularBlock b3{150, 1, 40, 35, 35, 35, 35, {0, 2, -2}};
  TriangularBlock b4{265, -1, 25, 45, 38, 38, 40, {1.5, 0, 0}};
  out.push_back({"blocks", triangularBlocksMesh({b1, b2, b3, b4}), asIs()});
  // One heading each way along the fold.
  out.push_back({"block-right", triangularBlocksMesh({{100, 1, 40, 30, 45, 45, 45, {0, 0, 0}}}), asIs()});
  out.push_back({"block-left", triangularBlocksMesh({{177, -1, 40, 30, 45, 45, 45, {0, 0, 0}}}), asIs()});
  // A tree: a tall block in the middle, two smaller ones heading outwards beside it.
  TriangularBlock left{95, -1, 35, 30, 30, 30, 32, {0, 0, 0}};
  TriangularBlock middle{118, 1, 45, 25, 45, 35, 50, {0, 0, 0}};
  TriangularBlock right{190, 1, 35, 30, 30, 30, 32, {0, 0, 0}};
  out.push_back({"tree", triangularBlocksMesh({left, middle, right}), asIs()});
  // Paths of two v-structures at one vertex (spec 9.1's n = 2 angles), either heading.
  out.push_back({"v-path-2", vPathFanMesh({138, 1, 45, {15, 15}, {20, 25}, 45}), asIs()});
  out.push_back({"v-path-2-left", vPathFanMesh({150, -1, 40, {14, 12}, {16, 24}, 50}), asIs()});
  // A fan whose last ridge is turned 10 degrees off Prop. 4.1, leaving q_3 a 4-degree sliver: the
  // path's averaging leaves it below alpha_min, its levels adjusted one by one (spec 5.4) do not.
  out.push_back({"split-levels", vPathFanMesh({138, 1, 45, {15, 14}, {20, 25}, 50, 10}), asIs()});
  PlacementOptions turned;
  turned.yawDeg = 30;
  out.push_back({"house-turned-30", gableHouseMesh(), turned});
  out.push_back({"gable-house", gableHouseMesh(), PlacementOptions{}});
  return out;
}

}  // namespace popcard::test
