// The v-stage (v-folds spec 5.2-5.6, vstage.h): model faces meeting the back and the floor
// become single v-structures on the central fold, or nested paths of them at one vertex.
//
// The spec's step 1 fits lines to segment boundaries in the 45-degree image. For the side
// folds the image is the plan (they lie on the back and the floor), but the ridge's image is
// not its plan line (the 60/30 block's ridge runs at 30 degrees in the plan and at 49 in the
// image), so angles measured in the image would mislead the averaging. The stage reads the
// same lines from the faces' 3D planes instead (the maps give each cell's 3D point): a side
// fold is where a face's plane cuts the back or the floor, and a patch angle is the 3D angle
// between two of its lines, which paper keeps in the plan.
#include "vstage.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <utility>

#include "numbers.h"
#include "popcard/fidelity.h"
#include "plan_geometry.h"

namespace popcard::detail {

namespace {

double rad(double deg) { return deg * kPi / 180; }
double deg(double r) { return r * 180 / kPi; }

using Vec3 = Eigen::Vector3d;
Point3 point(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

double angleBetweenDeg(const Vec3& a, const Vec3& b) {
  return deg(std::atan2(a.cross(b).norm(), a.dot(b)));
}

// The frame mapping plan directions p1, p2 through plan point o to 3D directions q1, q2 through
// o3 (spec 2.2): the rigid map of the plan onto the patch's plane at 90 degrees.
PlaneFrame frameOfTwoHinges(PlanPoint o, const Vec3& o3, PlanPoint p1, const Vec3& q1, PlanPoint p2, const Vec3& q2) {
  const double cosG = p1.x * p2.x + p1.u * p2.u;
  const double cross = p1.x * p2.u - p1.u * p2.x;
  const double sigma = cross < 0 ? -1 : 1, sinG = std::fabs(cross);
  const PlanPoint p1Perp{-p1.u, p1.x};
  const Vec3 q1Perp = sigma * (q2 - cosG * q1) / sinG;
  const Vec3 xAxis = p1.x * q1 + p1Perp.x * q1Perp;
  const Vec3 uAxis = p1.u * q1 + p1Perp.u * q1Perp;
  PlaneFrame f;
  f.xAxis = point(xAxis);
  f.uAxis = point(uAxis);
  f.originMm = point(o3 - o.x * xAxis - o.u * uAxis);
  return f;
}

struct Directions {
  PlanPoint a, b, c;   // plan unit directions of the folds from O
  Vec3 ea, eb, r;      // their 3D directions at 90 degrees
};

Directions directionsOf(const VStructure& v) {
  const double s = v.heading < 0 ? -1 : 1;
  const double wa = rad(v.omegaAlphaDeg), wb = rad(v.omegaBetaDeg), phi = wa - wb;
  Directions d;
  d.a = {s * std::cos(wa), std::sin(wa)};
  d.b = {s * std::cos(wb), -std::sin(wb)};
  d.c = {s * std::cos(phi), std::sin(phi)};
  d.ea = Vec3(s * std::cos(wa), std::sin(wa), 0);  // the back: plan (x, u) -> (x, u, 0)
  d.eb = Vec3(s * std::cos(wb), 0, std::sin(wb));  // the floor at 90: (x, u) -> (x, 0, -u)
  // Theorem V1: the ridge is the heading turned half about the side folds' bisector.
  const Vec3 heading(s, 0, 0);
  const Vec3 m = (d.ea + d.eb).normalized();
  d.r = 2 * heading.dot(m) * m - heading;
  return d;
}

PlanPoint along(PlanPoint o, PlanPoint d, double length) { return {o.x + length * d.x, o.u + length * d.u}; }

PlanRing counterClockwise(PlanRing ring) {
  if (ringAreaMm2(ring) < 0) std::reverse(ring.begin(), ring.end());
  return ring;
}

// Sutherland-Hodgman: the part of a convex ring with sign * u >= 0; points on the axis get
// u = 0 exactly.
PlanRing clipToHalf(const PlanRing& ring, double sign) {
  PlanRing out;
  for (size_t k = 0; k < ring.size(); ++k) {
    const PlanPoint p = ring[k], q = ring[(k + 1) % ring.size()];
    const double sp = sign * p.u, sq = sign * q.u;
    if (sp >= 0) out.push_back(sp == 0 ? PlanPoint{p.x, 0} : p);
    if ((sp > 0 && sq < 0) || (sp < 0 && sq > 0)) out.push_back({p.x + (q.x - p.x) * p.u / (p.u - q.u), 0});
  }
  PlanRing clean;
  for (const PlanPoint& p : out)
    if (clean.empty() || std::hypot(p.x - clean.back().x, p.u - clean.back().u) > 1e-9) clean.push_back(p);
  while (clean.size() > 1 && std::hypot(clean.front().x - clean.back().x, clean.front().u - clean.back().u) <= 1e-9)
    clean.pop_back();
  return clean;
}

constexpr double kOnAxisMm = 1e-9;
// fidelity.h's surface metric: a normal within this of a patch's is shown well.
const double kSurfaceAngleDeg = FidelityOptions{}.surfaceNormalDeg;

// Replaces, in `ring`, the stretch of its edge along the central fold that the notch (a
// counter-clockwise ring on one side of u = 0, with an edge on it) covers by the notch's other
// boundary, so the patch loses the notch. False when no edge of the ring holds that stretch.
bool spliceNotch(PlanRing& ring, const PlanRing& notch) {
  size_t lo = 0, hi = 0;
  for (size_t k = 0; k < notch.size(); ++k) {
    if (std::fabs(notch[k].u) > kOnAxisMm) continue;
    if (std::fabs(notch[lo].u) > kOnAxisMm || notch[k].x < notch[lo].x) lo = k;
    if (std::fabs(notch[hi].u) > kOnAxisMm || notch[k].x > notch[hi].x) hi = k;
  }
  const double xMin = notch[lo].x, xMax = notch[hi].x;
  for (size_t k = 0; k < ring.size(); ++k) {
    const PlanPoint p = ring[k], q = ring[(k + 1) % ring.size()];
    if (std::fabs(p.u) > kOnAxisMm || std::fabs(q.u) > kOnAxisMm) continue;
    const bool rightwards = q.x > p.x;
    const double from = rightwards ? xMin : xMax, to = rightwards ? xMax : xMin;
    if (std::min(p.x, q.x) > xMin + kOnAxisMm || std::max(p.x, q.x) < xMax - kOnAxisMm) continue;
    // Walk the notch clockwise (backwards) from the end the edge reaches first to the other.
    const size_t start = rightwards ? lo : hi, stop = rightwards ? hi : lo;
    PlanRing path{{from, 0}};
    for (size_t i = (start + notch.size() - 1) % notch.size(); i != stop; i = (i + notch.size() - 1) % notch.size())
      if (std::fabs(notch[i].u) > kOnAxisMm) path.push_back(notch[i]);
    path.push_back({to, 0});
    if (std::fabs(path.front().x - p.x) <= kOnAxisMm) path.erase(path.begin());
    if (std::fabs(path.back().x - q.x) <= kOnAxisMm) path.pop_back();
    ring.insert(ring.begin() + std::ptrdiff_t(k + 1), path.begin(), path.end());
    return true;
  }
  return false;
}

// A model segment's cells as 3D points and its best plane.
struct FacePlane {
  Vec3 normal{0, 0, 1};  // unit, towards the 45-degree viewer
  double offset = 0;     // normal . p on the plane
  Vec3 centroid{0, 0, 0};
  double rmsMm = 0;
  size_t cells = 0;
};

Vec3 cellPoint(const Maps45& maps, size_t c) {
  const int i = int(c % size_t(maps.columns)), j = int(c / size_t(maps.columns));
  const double s = maps.depthMm[c];
  return Vec3(maps.cellX(i), maps.cellU(j) + s, s);
}

// Whether neighbouring cells c and n show one surface: their 3D points are within the jump, or
// n's depth is where the plane through c's point with c's normal (or the other way round) puts
// it within a pitch. A face steep along x (most v patches) changes depth by more than the jump
// from one column to the next; segment.cpp's jump alone would cut it into columns.
bool continuous(const Maps45& maps, size_t c, size_t n, double jump2) {
  const Vec3 pc = cellPoint(maps, c), pn = cellPoint(maps, n);
  if ((pc - pn).squaredNorm() < jump2) return true;
  const auto predicts = [&](size_t from, const Vec3& p0, const Vec3& p1) {
    const Vec3 nn(maps.normals[3 * from], maps.normals[3 * from + 1], maps.normals[3 * from + 2]);
    const double along = nn.y() + nn.z();
    if (along < 1e-6) return false;
    // The view ray through p1's pixel meets that plane at this depth.
    const double dx = p1.x() - p0.x(), du = (p1.y() - p1.z()) - (p0.y() - p0.z());
    const double ds = -(nn.x() * dx + nn.y() * du) / along;
    return std::fabs(p1.z() - (p0.z() + ds)) <= maps.pitchMm;
  };
  return predicts(c, pc, pn) || predicts(n, pn, pc);
}

// The model's faces, split by the full normal: segment.cpp joins cells by phi = atan2(N.y, N.z)
// alone, which cannot tell apart faces turned about a non-horizontal axis (the two patches of
// a symmetric v have one phi). Base segments stay whole.
struct Face {
  enum class Base : uint8_t { None, Back, Floor } base = Base::None;
  size_t cells = 0;
  int minColumn = 0, maxColumn = 0;
  int32_t segment = -1;  // the segmentation's segment holding its first cell
};
struct Faces {
  std::vector<int32_t> faceOfCell;
  std::vector<Face> faces;
};

Faces splitFaces(const Maps45& maps, const Segmentation& segmentation) {
  const SegmentOptions defaults;
  const double cosJoin = std::cos(rad(defaults.normalAngleDeg));
  const double jump2 = std::pow(defaults.positionJumpPitches * maps.pitchMm, 2);
  const size_t cells = size_t(maps.columns) * size_t(maps.rows);
  Faces out;
  out.faceOfCell.assign(cells, -1);
  const auto normal = [&](size_t c) { return Vec3(maps.normals[3 * c], maps.normals[3 * c + 1], maps.normals[3 * c + 2]); };
  std::vector<int32_t> baseFace(segmentation.segments.size(), -1);
  for (size_t c = 0; c < cells; ++c) {
    if (out.faceOfCell[c] >= 0) continue;
    const int32_t seg = segmentation.segmentOfCell[c];
    const Segment& g = segmentation.segments[size_t(seg)];
    const int32_t id = g.isBase && baseFace[size_t(seg)] >= 0 ? baseFace[size_t(seg)] : int32_t(out.faces.size());
    if (id == int32_t(out.faces.size())) {
      Face f;
      f.base = !g.isBase ? Face::Base::None : g.facing == SurfaceFacing::Up ? Face::Base::Floor : Face::Base::Back;
      f.segment = seg;
      f.minColumn = maps.columns, f.maxColumn = -1;
      out.faces.push_back(f);
      if (g.isBase) baseFace[size_t(seg)] = id;
    }
    std::vector<size_t> open{c};
    out.faceOfCell[c] = id;
    while (!open.empty()) {
      const size_t k = open.back();
      open.pop_back();
      Face& f = out.faces[size_t(id)];
      ++f.cells;
      const int i = int(k % size_t(maps.columns)), j = int(k / size_t(maps.columns));
      f.minColumn = std::min(f.minColumn, i), f.maxColumn = std::max(f.maxColumn, i);
      const auto step = [&](size_t n) {
        if (out.faceOfCell[n] >= 0) return;
        const int32_t nSeg = segmentation.segmentOfCell[n];
        if (g.isBase ? nSeg != seg : segmentation.segments[size_t(nSeg)].isBase) return;
        if (!g.isBase && (normal(k).dot(normal(n)) < cosJoin || !continuous(maps, k, n, jump2))) return;
        out.faceOfCell[n] = id;
        open.push_back(n);
      };
      if (i > 0) step(k - 1);
      if (i + 1 < maps.columns) step(k + 1);
      if (j > 0) step(k - size_t(maps.columns));
      if (j + 1 < maps.rows) step(k + size_t(maps.columns));
    }
  }
  return out;
}

}  // namespace

VPathAngles averageVPath(const VPathAngles& measured) {
  const double n = double(measured.alphaDeg.size());
  double sumAlpha = 0, sumBeta = 0;
  for (double a : measured.alphaDeg) sumAlpha += a;
  for (double b : measured.betaDeg) sumBeta += b;
  const double dAlpha = (measured.omegaAlphaDeg - sumBeta) / (n + 1);
  const double dBeta = (measured.omegaBetaDeg - sumAlpha) / (n + 1);
  VPathAngles out = measured;
  out.omegaAlphaDeg -= dAlpha;
  out.omegaBetaDeg -= dBeta;
  for (double& b : out.betaDeg) b += dAlpha;
  for (double& a : out.alphaDeg) a += dBeta;
  return out;
}

VPathAngles splitVPathLevels(const VPathAngles& measured) {
  const size_t n = measured.alphaDeg.size();
  // Patch q_j's angle (j from 1, back to floor): alpha_1, beta_1, alpha_2, ...
  const auto patch = [&](const VPathAngles& p, size_t j) -> double {
    return j % 2 == 1 ? p.alphaDeg[(j - 1) / 2] : p.betaDeg[j / 2 - 1];
  };
  // The lower levels' rays as measured, from each base inwards: rho_0..rho_(n-1) from the back,
  // rho_(n+1)..rho_2n from the floor (a measured path need not tile; the last level absorbs it).
  std::vector<double> rho(2 * n + 1, 0);
  rho[0] = measured.omegaAlphaDeg;
  for (size_t k = 1; k < n; ++k) rho[k] = rho[k - 1] - patch(measured, k);
  rho[2 * n] = -measured.omegaBetaDeg;
  for (size_t k = 2 * n - 1; k > n; --k) rho[k] = rho[k + 1] + patch(measured, k + 1);
  double psi = 0;
  for (size_t k = 1; k < n; ++k) psi = rho[k - 1] + rho[2 * n + 1 - k] - psi;
  // The last level, a v-structure on the hinge psi_(n-1): the n = 1 formulas in its own angles.
  VPathAngles level;
  level.omegaAlphaDeg = rho[n - 1] - psi;
  level.omegaBetaDeg = psi - rho[n + 1];
  level.alphaDeg = {patch(measured, n)};
  level.betaDeg = {patch(measured, n + 1)};
  const VPathAngles fixed = averageVPath(level);
  rho[n - 1] = psi + fixed.omegaAlphaDeg;
  rho[n] = rho[n - 1] - fixed.alphaDeg[0];
  rho[n + 1] = psi - fixed.omegaBetaDeg;
  VPathAngles out = measured;
  out.omegaAlphaDeg = rho[0];
  out.omegaBetaDeg = -rho[2 * n];
  for (size_t j = 1; j <= 2 * n; ++j)
    (j % 2 == 1 ? out.alphaDeg[(j - 1) / 2] : out.betaDeg[j / 2 - 1]) = rho[j - 1] - rho[j];
  return out;
}

std::vector<double> vPathRaysDeg(const VPathAngles& path) {
  std::vector<double> rays{path.omegaAlphaDeg};
  for (size_t k = 0; k < path.alphaDeg.size(); ++k) {
    rays.push_back(rays.back() - path.alphaDeg[k]);
    rays.push_back(rays.back() - path.betaDeg[k]);
  }
  return rays;
}

std::vector<double> nestedRidgesDeg(const VPathAngles& path) {
  const std::vector<double> rho = vPathRaysDeg(path);
  const size_t n = path.alphaDeg.size();
  std::vector<double> psi{path.omegaAlphaDeg - path.omegaBetaDeg};
  for (size_t k = 2; k <= n; ++k) psi.push_back(rho[k - 1] + rho[2 * n + 1 - k] - psi.back());
  return psi;
}

VCorners vCorners(const VStructure& v) {
  const Directions d = directionsOf(v);
  const PlanPoint o{v.xOMm, 0};
  return {o, along(o, d.a, v.sideALengthMm), along(o, d.c, v.ridgeLengthMm), along(o, d.b, v.sideBLengthMm)};
}

std::pair<double, double> sweptXRange(const VStructure& v) {
  const Directions d = directionsOf(v);
  const Vec3 o3(v.xOMm, 0, 0);
  double lo = v.xOMm, hi = v.xOMm;
  // A turns about a, fixed on the back; B about b, fixed on the floor, which turns about the x
  // axis and so moves no point along x. A point at distance rho from its axis e stays on a
  // circle whose x spans rho sqrt(1 - e_x^2) either side of its centre.
  const auto sweep = [&](const Vec3& e, const Vec3& q) {
    const Vec3 rel = q - o3;
    const double along = rel.dot(e), rho = (rel - along * e).norm();
    const double centre = v.xOMm + along * e.x(), half = rho * std::sqrt(std::max(0.0, 1 - e.x() * e.x()));
    lo = std::min(lo, centre - half), hi = std::max(hi, centre + half);
  };
  const Vec3 tip = o3 + v.ridgeLengthMm * d.r;
  sweep(d.ea, o3 + v.sideALengthMm * d.ea), sweep(d.ea, tip);
  sweep(d.eb, o3 + v.sideBLengthMm * d.eb), sweep(d.eb, tip);
  return {lo, hi};
}

VFrames vFrames(const VStructure& v) {
  const Directions d = directionsOf(v);
  const PlanPoint o{v.xOMm, 0};
  const Vec3 o3(v.xOMm, 0, 0);
  return {frameOfTwoHinges(o, o3, d.a, d.ea, d.c, d.r), frameOfTwoHinges(o, o3, d.b, d.eb, d.c, d.r)};
}

namespace {

// The plan with the back and the floor notched by `outline` (a convex ring with a vertex on the
// central fold, across it) and the central fold interrupted under it; the ids the new patches
// and folds may take. `plan` must have nothing but B and F over [lo, hi].
struct Carved {
  Plan plan;
  int32_t backId = 0, floorId = 1, nextPatch = 0, nextFold = 0;
};

Result<Carved> carve(const Plan& plan, const PlanRing& outline, double lo, double hi) {
  const auto internal = [](const std::string& m) { return Status(ErrorCode::Internal, "v-structure: " + m); };
  const auto reaches = [lo, hi](const PlanRing& ring) {
    double a = 1e300, b = -1e300;
    for (const PlanPoint& p : ring) a = std::min(a, p.x), b = std::max(b, p.x);
    return !ring.empty() && b > lo && a < hi;
  };
  Carved out{plan};
  bool back = false, floor = false;
  for (const Patch& p : plan.patches) {
    if (p.role == PatchRole::Back) back = true, out.backId = p.id;
    else if (p.role == PatchRole::Floor) floor = true, out.floorId = p.id;
    else if (reaches(p.polygon.outer))
      return internal("patch " + std::to_string(p.id) + " reaches into the interval x " + mm(lo) + "-" + mm(hi) + " mm");
  }
  if (!back || !floor) return internal("the plan has no back or no floor");
  for (const PlanPolygon& h : plan.holes)
    if (reaches(h.outer)) return internal("a hole reaches into the interval x " + mm(lo) + "-" + mm(hi) + " mm");
  const PlanRing upper = clipToHalf(outline, 1), lower = clipToHalf(outline, -1);
  for (const Patch& p : out.plan.patches) out.nextPatch = std::max(out.nextPatch, p.id + 1);
  for (const Fold& f : out.plan.folds) out.nextFold = std::max(out.nextFold, f.id + 1);
  for (Patch& p : out.plan.patches) {
    if (p.role == PatchRole::Structure) continue;
    if (!spliceNotch(p.polygon.outer, p.role == PatchRole::Back ? upper : lower))
      return internal(std::string(p.role == PatchRole::Back ? "the back" : "the floor") +
                      " has no edge on the central fold over x " + mm(lo) + "-" + mm(hi) + " mm");
  }
  // The central fold stops where the structure's paper is.
  double cutFrom = 1e300, cutTo = -1e300;
  for (const PlanPoint& p : upper)
    if (std::fabs(p.u) <= kOnAxisMm) cutFrom = std::min(cutFrom, p.x), cutTo = std::max(cutTo, p.x);
  std::vector<Fold> folds;
  for (const Fold& f : out.plan.folds) {
    const bool central = std::fabs(f.a.u) <= kOnAxisMm && std::fabs(f.b.u) <= kOnAxisMm &&
                         ((f.patchA == out.backId && f.patchB == out.floorId) ||
                          (f.patchA == out.floorId && f.patchB == out.backId));
    const double fLo = std::min(f.a.x, f.b.x), fHi = std::max(f.a.x, f.b.x);
    if (!central || fHi <= cutFrom || fLo >= cutTo) {
      folds.push_back(f);
      continue;
    }
    const bool rightwards = f.b.x > f.a.x;
    for (const auto& [from, to] : {std::pair{fLo, cutFrom}, std::pair{cutTo, fHi}}) {
      if (to - from <= kOnAxisMm) continue;
      Fold piece = f;
      piece.a = {rightwards ? from : to, 0};
      piece.b = {rightwards ? to : from, 0};
      piece.id = out.nextFold++;
      folds.push_back(piece);
    }
  }
  out.plan.folds = std::move(folds);
  return out;
}

}  // namespace

Result<Plan> insertVStructure(const Plan& plan, const VStructure& v) {
  const VCorners k = vCorners(v);
  auto carved = carve(plan, counterClockwise({k.o, k.bEnd, k.cEnd, k.aEnd}), v.reservedMinMm, v.reservedMaxMm);
  if (!carved.isOk()) return carved.status();
  Carved& c = carved.value();
  Plan& out = c.plan;
  const VFrames frames = vFrames(v);
  Patch a, b;
  a.id = c.nextPatch;
  b.id = c.nextPatch + 1;
  a.frame = frames.a;
  b.frame = frames.b;
  a.polygon.outer = counterClockwise({k.o, k.cEnd, k.aEnd});
  b.polygon.outer = counterClockwise({k.o, k.bEnd, k.cEnd});
  out.patches.push_back(a);
  out.patches.push_back(b);
  out.folds.push_back({c.nextFold++, k.o, k.aEnd, c.backId, a.id, FoldKind::Valley});
  out.folds.push_back({c.nextFold++, k.o, k.bEnd, c.floorId, b.id, FoldKind::Valley});
  out.folds.push_back({c.nextFold++, k.o, k.cEnd, a.id, b.id, FoldKind::Mountain});
  out.cuts.push_back({{k.aEnd, k.cEnd, k.bEnd}});
  return std::move(out);
}

namespace {

// A path's plan (spec 3.4, 4.4): its rays, virtual ridges, and patches q_1..q_2n with their
// 90-degree frames (Theorem V3, level by level) and plan polygons; ids and roles unset.
struct PathLayout {
  std::vector<double> rho, psi, angles;  // angles: every ray a boundary at a radius passes, sorted
  PlanPoint o;
  double s = 1;
  std::vector<Patch> patches;

  PlanPoint dir(double angleDeg) const { return {s * std::cos(rad(angleDeg)), std::sin(rad(angleDeg))}; }
  PlanPoint at(double angleDeg, double r) const { return along(o, dir(angleDeg), r); }
  // The boundary at radius r from ray `from` to ray `to` (inclusive), with a vertex at every ray
  // it passes, so neighbours share them.
  std::vector<PlanPoint> arc(double from, double to, double r) const {
    std::vector<PlanPoint> out;
    const double lo = std::min(from, to), hi = std::max(from, to);
    std::vector<double> between{from};
    for (double a : angles)
      if (a > lo + 1e-9 && a < hi - 1e-9) between.push_back(a);
    if (from > to) std::sort(between.begin() + 1, between.end(), std::greater<double>());
    between.push_back(to);
    for (double a : between) out.push_back(at(a, r));
    return out;
  }
};

PathLayout layoutOf(const VPath& path) {
  const size_t n = path.angles.alphaDeg.size();
  PathLayout out;
  out.rho = vPathRaysDeg(path.angles);
  out.psi = nestedRidgesDeg(path.angles);
  out.o = {path.xOMm, 0};
  out.s = path.heading < 0 ? -1 : 1;
  out.angles.assign(out.rho.begin(), out.rho.end());
  out.angles.insert(out.angles.end(), out.psi.begin(), out.psi.end() - 1);
  std::sort(out.angles.begin(), out.angles.end());
  const std::vector<double>& rho = out.rho;
  const std::vector<double>& psi = out.psi;
  // Frames, level by level (Theorem V3): level k stands on level k-1's ridge, its side folds on
  // the rays rho_(k-1) and rho_(2n+1-k) of the patches below.
  const auto linear = [](const PlaneFrame& f, PlanPoint d) {
    return Vec3(f.xAxis.x * d.x + f.uAxis.x * d.u, f.xAxis.y * d.x + f.uAxis.y * d.u, f.xAxis.z * d.x + f.uAxis.z * d.u);
  };
  PlaneFrame below;  // the back
  below.xAxis = {1, 0, 0}, below.uAxis = {0, 1, 0};
  PlaneFrame belowB;  // the floor at 90 degrees: (x, u) -> (x, 0, -u)
  belowB.xAxis = {1, 0, 0}, belowB.uAxis = {0, 0, -1};
  Vec3 base(out.s, 0, 0);
  out.patches.resize(2 * n);
  const Vec3 o3(path.xOMm, 0, 0);
  for (size_t k = 1; k <= n; ++k) {
    const Vec3 ea = linear(below, out.dir(rho[k - 1])), eb = linear(belowB, out.dir(rho[2 * n + 1 - k]));
    const Vec3 m = (ea + eb).normalized();
    const Vec3 ridge = 2 * base.dot(m) * m - base;
    Patch& qa = out.patches[k - 1];
    Patch& qb = out.patches[2 * n - k];
    qa.frame = frameOfTwoHinges(out.o, o3, out.dir(rho[k - 1]), ea, out.dir(psi[k - 1]), ridge);
    qb.frame = frameOfTwoHinges(out.o, o3, out.dir(rho[2 * n + 1 - k]), eb, out.dir(psi[k - 1]), ridge);
    below = qa.frame, belowB = qb.frame, base = ridge;
    // Level k reaches radius r_(n-k+1); levels below n extend in their ring to meet on psi_k.
    const double outer = path.radiiMm[n - k], inner = k < n ? path.radiiMm[n - k - 1] : 0;
    PlanRing ra{out.o}, rb{out.o};
    if (k == n) {
      for (const PlanPoint& p : out.arc(rho[k], rho[k - 1], outer)) ra.push_back(p);
      for (const PlanPoint& p : out.arc(rho[2 * n + 1 - k], rho[2 * n - k], outer)) rb.push_back(p);
    } else {
      for (const PlanPoint& p : out.arc(rho[k], psi[k - 1], inner)) ra.push_back(p);
      for (const PlanPoint& p : out.arc(psi[k - 1], rho[k - 1], outer)) ra.push_back(p);
      for (const PlanPoint& p : out.arc(rho[2 * n + 1 - k], psi[k - 1], outer)) rb.push_back(p);
      for (const PlanPoint& p : out.arc(psi[k - 1], rho[2 * n - k], inner)) rb.push_back(p);
    }
    qa.polygon.outer = counterClockwise(ra);
    qb.polygon.outer = counterClockwise(rb);
  }
  return out;
}

}  // namespace

Result<Plan> insertVPath(const Plan& plan, const VPath& path, double reservedMinMm, double reservedMaxMm) {
  const size_t n = path.angles.alphaDeg.size();
  if (n == 0 || path.angles.betaDeg.size() != n || path.radiiMm.size() != n)
    return Status(ErrorCode::InvalidArgument, "VPath: n patch angles of each kind and n radii");
  const PathLayout layout = layoutOf(path);
  const std::vector<double>& rho = layout.rho;
  const std::vector<double>& psi = layout.psi;
  const PlanPoint o = layout.o;
  const auto at = [&layout](double angleDeg, double r) { return layout.at(angleDeg, r); };
  const double rOut = path.radiiMm.back();
  PlanRing outline{o};
  for (const PlanPoint& p : layout.arc(rho[2 * n], rho[0], rOut)) outline.push_back(p);
  auto carved = carve(plan, counterClockwise(outline), reservedMinMm, reservedMaxMm);
  if (!carved.isOk()) return carved.status();
  Carved& c = carved.value();
  Plan& out = c.plan;
  for (size_t k = 0; k < 2 * n; ++k) {
    Patch q = layout.patches[k];
    q.id = c.nextPatch + int32_t(k);
    q.role = PatchRole::Structure;
    out.patches.push_back(std::move(q));
  }
  const auto id = [&](size_t q) { return c.nextPatch + int32_t(q - 1); };  // q_1 .. q_2n
  // Side folds carry their base's assignment, ridges the other (spec 2.1): level 1's sides are
  // valleys like the central fold.
  const auto sides = [](size_t level) { return level % 2 == 1 ? FoldKind::Valley : FoldKind::Mountain; };
  const auto ridgeOf = [](size_t level) { return level % 2 == 1 ? FoldKind::Mountain : FoldKind::Valley; };
  out.folds.push_back({c.nextFold++, o, at(rho[0], rOut), c.backId, id(1), FoldKind::Valley});
  out.folds.push_back({c.nextFold++, o, at(rho[2 * n], rOut), c.floorId, id(2 * n), FoldKind::Valley});
  for (size_t k = 1; k < n; ++k) {
    const double r = path.radiiMm[n - k - 1];  // where level k+1 ends
    out.folds.push_back({c.nextFold++, o, at(rho[k], r), id(k), id(k + 1), sides(k + 1)});
    out.folds.push_back({c.nextFold++, o, at(rho[2 * n - k], r), id(2 * n + 1 - k), id(2 * n - k), sides(k + 1)});
    // The restored ridge of level k in its ring.
    out.folds.push_back({c.nextFold++, at(psi[k - 1], r), at(psi[k - 1], path.radiiMm[n - k]), id(k), id(2 * n + 1 - k),
                         ridgeOf(k)});
    Cut inner;
    for (const PlanPoint& p : layout.arc(rho[2 * n - k], rho[k], r)) inner.points.push_back(p);
    out.cuts.push_back(inner);
  }
  out.folds.push_back({c.nextFold++, o, at(rho[n], path.radiiMm[0]), id(n), id(n + 1), ridgeOf(n)});
  Cut outer;
  for (const PlanPoint& p : layout.arc(rho[0], rho[2 * n], rOut)) outer.points.push_back(p);
  out.cuts.push_back(outer);
  return std::move(out);
}

VPath pathOf(const VStructure& v) {
  VPath path;
  path.xOMm = v.xOMm;
  path.heading = v.heading;
  path.angles = v.pathAngles;
  path.radiiMm = v.pathRadiiMm;
  return path;
}

Result<Plan> insertFound(const Plan& plan, const VStructure& v) {
  if (v.isPath()) return insertVPath(plan, pathOf(v), v.reservedMinMm, v.reservedMaxMm);
  return insertVStructure(plan, v);
}

VView viewVStructure(const VStructure& v, const Maps45& maps) {
  VView out;
  const size_t cells = size_t(maps.columns) * size_t(maps.rows);
  out.shownDepthMm.assign(cells, std::nanf(""));
  out.shownPatch.assign(cells, -1);
  struct Sheet {
    PlaneFrame frame;
    std::vector<PlanRing> rings;
  };
  std::vector<Sheet> sheets;
  if (v.isPath()) {
    for (const Patch& q : layoutOf(pathOf(v)).patches) sheets.push_back({q.frame, {q.polygon.outer}});
  } else {
    const VFrames frames = vFrames(v);
    const VCorners k = vCorners(v);
    sheets.push_back({frames.a, {{k.o, k.cEnd, k.aEnd}}});
    sheets.push_back({frames.b, {{k.o, k.bEnd, k.cEnd}}});
  }
  for (const Sheet& f : sheets) out.frames.push_back(f.frame);
  // Points on a boundary (a ray through a ridge) count as inside, within rounding.
  const auto inside = [](const Sheet& f, PlanPoint q) {
    const Containment c = contain(f.rings, q);
    return c.inside || c.boundaryDistance <= 1e-9;
  };
  double xLo = v.xOMm, xHi = v.xOMm;
  for (const Sheet& f : sheets)
    for (const PlanPoint& q : f.rings.front()) xLo = std::min(xLo, q.x), xHi = std::max(xHi, q.x);
  const int iLo = std::max(0, int(std::floor((xLo - maps.pitchMm) / maps.pitchMm)));
  const int iHi = std::min(maps.columns - 1, int(std::ceil((xHi + maps.pitchMm) / maps.pitchMm)));
  for (int j = 0; j < maps.rows; ++j)
    for (int i = iLo; i <= iHi; ++i) {
      const double x = maps.cellX(i), u = maps.cellU(j);
      double best = std::nan("");
      int8_t which = -1;
      for (const Sheet& f : sheets) {
        const PlaneFrame& fr = f.frame;
        const Vec3 n(fr.printedNormal().x, fr.printedNormal().y, fr.printedNormal().z);
        const Vec3 o(fr.originMm.x, fr.originMm.y, fr.originMm.z);
        const double along = n.y() + n.z();
        if (std::fabs(along) < 1e-12) continue;
        // The ray (x, u + s, s) meets the patch's plane at this s.
        const double s = (n.dot(o) - n.x() * x - n.y() * u) / along;
        const Vec3 hit = Vec3(x, u + s, s) - o;
        const PlanPoint plan{hit.dot(Vec3(fr.xAxis.x, fr.xAxis.y, fr.xAxis.z)), hit.dot(Vec3(fr.uAxis.x, fr.uAxis.y, fr.uAxis.z))};
        if (inside(f, plan) && !(s <= best)) best = s, which = int8_t(&f - sheets.data());
      }
      if (std::isnan(best)) continue;
      out.shownDepthMm[size_t(j) * size_t(maps.columns) + size_t(i)] = float(best);
      out.shownPatch[size_t(j) * size_t(maps.columns) + size_t(i)] = which;
    }
  // The paper that left the back and the floor: the cells inside the structure's patches.
  size_t exposed = 0;
  for (int j = 0; j < maps.rows; ++j)
    for (int i = iLo; i <= iHi; ++i) {
      const PlanPoint c{maps.cellX(i), maps.cellU(j)};
      const bool paper = std::any_of(sheets.begin(), sheets.end(), [&](const Sheet& f) { return inside(f, c); });
      if (paper && std::isnan(out.shownDepthMm[size_t(j) * size_t(maps.columns) + size_t(i)])) ++exposed;
    }
  out.exposedHoleAreaMm2 = double(exposed) * maps.pitchMm * maps.pitchMm;
  return out;
}

VStage findVStructures(const Maps45& maps, const Segmentation& segmentation, const Card& card,
                       const VStageSettings& settings) {
  VStage stage;
  const double p = maps.pitchMm;
  const Faces faces = splitFaces(maps, segmentation);
  const size_t nSeg = faces.faces.size();
  // Every face's plane.
  std::vector<FacePlane> planes(nSeg);
  std::vector<Vec3> meanNormal(nSeg, Vec3::Zero());
  {
    std::vector<Vec3> sum(nSeg, Vec3::Zero());
    std::vector<Eigen::Matrix3d> outer(nSeg, Eigen::Matrix3d::Zero());
    for (size_t c = 0; c < faces.faceOfCell.size(); ++c) {
      const size_t s = size_t(faces.faceOfCell[c]);
      meanNormal[s] += Vec3(maps.normals[3 * c], maps.normals[3 * c + 1], maps.normals[3 * c + 2]);
      const Vec3 q = cellPoint(maps, c);
      sum[s] += q;
      outer[s] += q * q.transpose();
      ++planes[s].cells;
    }
    for (size_t s = 0; s < nSeg; ++s) {
      FacePlane& f = planes[s];
      if (f.cells < 3) continue;
      f.centroid = sum[s] / double(f.cells);
      const Eigen::Matrix3d cov = outer[s] / double(f.cells) - f.centroid * f.centroid.transpose();
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
      f.normal = eig.eigenvectors().col(0);
      if (f.normal.y() + f.normal.z() < 0) f.normal = -f.normal;
      f.offset = f.normal.dot(f.centroid);
      f.rmsMm = std::sqrt(std::max(0.0, eig.eigenvalues()(0)));
    }
  }
  // Boundaries: crease edges per pair of faces, and each face's cells along each neighbour.
  std::map<std::pair<int32_t, int32_t>, size_t> crease;
  std::map<std::pair<int32_t, int32_t>, std::vector<size_t>> contact;  // (face, neighbour) -> its cells
  const double jump2 = std::pow(SegmentOptions{}.positionJumpPitches * p, 2);
  const auto edge = [&](size_t c, size_t n) {
    const int32_t a = faces.faceOfCell[c], b = faces.faceOfCell[n];
    if (a == b || !continuous(maps, c, n, jump2)) return;
    ++crease[{std::min(a, b), std::max(a, b)}];
    contact[{a, b}].push_back(c);
    contact[{b, a}].push_back(n);
  };
  for (int j = 0; j < maps.rows; ++j)
    for (int i = 0; i < maps.columns; ++i) {
      const size_t c = size_t(j) * size_t(maps.columns) + size_t(i);
      if (i + 1 < maps.columns) edge(c, c + 1);
      if (j + 1 < maps.rows) edge(c, c + size_t(maps.columns));
    }
  const auto isBack = [&](int32_t s) { return faces.faces[size_t(s)].base == Face::Base::Back; };
  const auto isFloor = [&](int32_t s) { return faces.faces[size_t(s)].base == Face::Base::Floor; };
  const size_t minEdges = size_t(std::ceil(std::max(3 * settings.minPatchWidthMm, settings.minFoldLengthMm) / p));
  std::vector<std::vector<std::pair<int32_t, size_t>>> neighbours(nSeg);  // crease neighbours, edge counts
  for (const auto& [pair, count] : crease) {
    neighbours[size_t(pair.first)].push_back({pair.second, count});
    neighbours[size_t(pair.second)].push_back({pair.first, count});
  }
  const auto touches = [&](int32_t s, auto&& kind) {
    size_t edges = 0;
    for (const auto& [n, count] : neighbours[size_t(s)])
      if (kind(n)) edges += count;
    return edges >= minEdges;
  };
  const auto extent = [&](int32_t s) {
    const Face& g = faces.faces[size_t(s)];
    return std::pair{g.minColumn * p, (g.maxColumn + 1) * p};
  };
  std::vector<std::string> why(nSeg);
  std::vector<VStructure> found;
  std::vector<double> foundArea;
  const auto reject = [&](int32_t s, const std::string& reason) {
    if (why[size_t(s)].empty()) why[size_t(s)] = reason;
  };
  std::vector<std::vector<int32_t>> foundFaces;  // per found structure, every face it shows
  const auto small = [&](int32_t s) {
    return double(faces.faces[size_t(s)].cells) * p * p < settings.minPatchWidthMm * settings.minPatchWidthMm;
  };
  // A line of the model at 90 degrees: a point on it and its unit direction.
  struct Line {
    Vec3 point, dir;
  };
  const auto meet = [](const FacePlane& f, const FacePlane& g) {
    const Vec3 d = f.normal.cross(g.normal);
    const Vec3 q = (f.offset * g.normal.cross(d) + g.offset * d.cross(f.normal)) / d.squaredNorm();
    return Line{q, d.normalized()};
  };
  const auto cellsAlong = [&](int32_t s, auto&& kind) {
    std::vector<size_t> out;
    for (const auto& [n, count] : neighbours[size_t(s)])
      if (kind(n)) out.insert(out.end(), contact[{s, n}].begin(), contact[{s, n}].end());
    return out;
  };
  const auto reachAlong = [&](const std::vector<size_t>& cellsOn, const Vec3& o3, const Vec3& dir) {
    double best = 0;
    for (size_t c : cellsOn) best = std::max(best, (cellPoint(maps, c) - o3).dot(dir));
    return best;
  };
  // Spec 3.4, 5.2.2-5.3 for n = 2, 3: a chain back -> s_1 -> ... -> s_2n -> floor of planar faces
  // whose inner ones meet neither base, all its lines (the side folds on the back and the floor
  // and the creases between consecutive faces) through one point O of the central fold. The
  // chain whose angles the averaging changes least is kept; false with the reason otherwise
  // (empty when s1 starts no such chain).
  const auto pathFrom = [&](int32_t s1, std::string& reason) {
    std::vector<std::vector<int32_t>> chains;
    std::vector<int32_t> chain{s1};
    const std::function<void()> grow = [&] {
      for (const auto& [n, count] : neighbours[size_t(chain.back())]) {
        if (faces.faces[size_t(n)].base != Face::Base::None || count < minEdges || small(n) ||
            std::find(chain.begin(), chain.end(), n) != chain.end() || touches(n, isBack))
          continue;
        chain.push_back(n);
        if (touches(n, isFloor)) {
          if (chain.size() >= 4 && chain.size() % 2 == 0) chains.push_back(chain);
        } else if (chain.size() < 6) {
          grow();
        }
        chain.pop_back();
      }
    };
    grow();
    bool have = false;
    VStructure best;
    std::vector<int32_t> bestFaces;
    for (const std::vector<int32_t>& c : chains) {
      const size_t m = c.size(), n = m / 2;
      std::string chainName = "the chain of " + std::to_string(m) + " faces from x " + mm(extent(c.front()).first) + " mm";
      const auto fail = [&](const std::string& because) {
        if (reason.empty()) reason = chainName + " is no v-path: " + because;
      };
      double worstRms = 0;
      for (int32_t f : c) worstRms = std::max(worstRms, planes[size_t(f)].rmsMm);
      if (worstRms > settings.gapMm) {
        fail("its surface is not planar within G (" + mm(worstRms) + " mm rms)");
        continue;
      }
      const FacePlane& first = planes[size_t(c.front())];
      const FacePlane& last = planes[size_t(c.back())];
      Vec3 da(first.normal.y(), -first.normal.x(), 0), db(-last.normal.z(), 0, last.normal.x());
      if (da.norm() < 1e-9 || db.norm() < 1e-9 || std::fabs(first.normal.x()) < 1e-9 || std::fabs(last.normal.x()) < 1e-9) {
        fail("its end faces run along the central fold");
        continue;
      }
      da.normalize(), db.normalize();
      if (da.y() < 0) da = -da;
      if (db.z() < 0) db = -db;
      const double parallel = std::sin(rad(settings.parallelDeg));
      if (da.y() < parallel || db.z() < parallel || (da.x() > 0) != (db.x() > 0)) {
        fail("its folds on the back and the floor run along the central fold or lean opposite ways");
        continue;
      }
      std::vector<Line> lines{{Vec3(first.offset / first.normal.x(), 0, 0), da}};
      bool parallelFaces = false;
      for (size_t k = 0; k + 1 < m; ++k) {
        const FacePlane& f = planes[size_t(c[k])];
        const FacePlane& g = planes[size_t(c[k + 1])];
        if (f.normal.cross(g.normal).norm() < 1e-6) parallelFaces = true;
        else lines.push_back(meet(f, g));
      }
      lines.push_back({Vec3(last.offset / last.normal.x(), 0, 0), db});
      if (parallelFaces) {
        fail("two consecutive faces are parallel");
        continue;
      }
      // O: on the central fold, least squares to every line (spec 5.3).
      double num = 0, den = 0;
      for (const Line& l : lines) {
        const Vec3 a = Vec3::UnitX() - l.dir.x() * l.dir;
        const Vec3 b = l.point - l.point.dot(l.dir) * l.dir;
        num += a.dot(b), den += a.squaredNorm();
      }
      const double xO = num / den;
      const Vec3 o3(xO, 0, 0);
      double apart = 0;
      for (const Line& l : lines) {
        const Vec3 w = o3 - l.point;
        apart = std::max(apart, (w - w.dot(l.dir) * l.dir).norm());
      }
      const double concurrentMm = settings.gapMm + 2 * p;
      if (apart > concurrentMm) {
        fail("its lines do not meet in one point of the central fold (" + mm(apart) + " mm apart, at most " + mm(concurrentMm) +
             "), so they are no v-path at one vertex");
        continue;
      }
      // Every crease pointing away from O, to the cells along it.
      const int heading = da.x() > 0 ? 1 : -1;
      std::vector<Vec3> dirs{da};
      std::vector<double> reach{reachAlong(cellsAlong(c.front(), isBack), o3, da)};
      for (size_t k = 0; k + 1 < m; ++k) {
        std::vector<size_t> along = contact[{c[k], c[k + 1]}];
        along.insert(along.end(), contact[{c[k + 1], c[k]}].begin(), contact[{c[k + 1], c[k]}].end());
        Vec3 mean = Vec3::Zero();
        for (size_t cell : along) mean += cellPoint(maps, cell);
        Vec3 d = lines[k + 1].dir;
        if (!along.empty() && d.dot(mean / double(along.size()) - o3) < 0) d = -d;
        dirs.push_back(d);
        reach.push_back(reachAlong(along, o3, d));
      }
      dirs.push_back(db);
      reach.push_back(reachAlong(cellsAlong(c.back(), isFloor), o3, db));
      VPathAngles measured;
      const Vec3 ahead(heading, 0, 0);
      measured.omegaAlphaDeg = angleBetweenDeg(ahead, da);
      measured.omegaBetaDeg = angleBetweenDeg(ahead, db);
      for (size_t k = 0; k < m; ++k)
        (k % 2 == 0 ? measured.alphaDeg : measured.betaDeg).push_back(angleBetweenDeg(dirs[k], dirs[k + 1]));
      chainName += " (x_O " + mm(xO) + " mm)";
      // Spec 5.3's checks of adjusted angles: empty when they pass, else why; `change` the largest.
      const auto judge = [&](const VPathAngles& adjusted, double& change) -> std::string {
        change = std::max(std::fabs(adjusted.omegaAlphaDeg - measured.omegaAlphaDeg),
                          std::fabs(adjusted.omegaBetaDeg - measured.omegaBetaDeg));
        for (size_t k = 0; k < n; ++k)
          change = std::max({change, std::fabs(adjusted.alphaDeg[k] - measured.alphaDeg[k]),
                             std::fabs(adjusted.betaDeg[k] - measured.betaDeg[k])});
        if (change > settings.maxChangeDeg)
          return "its angles are " + mm(change) + " deg from Prop. 4.1 (at most " + mm(settings.maxChangeDeg) + " allowed)";
        std::vector<double> all{adjusted.omegaAlphaDeg, adjusted.omegaBetaDeg};
        all.insert(all.end(), adjusted.alphaDeg.begin(), adjusted.alphaDeg.end());
        all.insert(all.end(), adjusted.betaDeg.begin(), adjusted.betaDeg.end());
        if (*std::min_element(all.begin(), all.end()) < settings.minAngleDeg || *std::max_element(all.begin(), all.end()) >= 90)
          return "after averaging an angle leaves [" + mm(settings.minAngleDeg) + ", 90) deg";
        // The nested reading (spec 3.4): every virtual ridge strictly inside its level, by alpha_min,
        // and every level's base angles below 90 degrees.
        const std::vector<double> rho = vPathRaysDeg(adjusted), psi = nestedRidgesDeg(adjusted);
        bool nested = true;
        for (size_t k = 1; k < n && nested; ++k)
          nested = psi[k - 1] > rho[2 * n - k] + settings.minAngleDeg && psi[k - 1] < rho[k] - settings.minAngleDeg;
        for (size_t k = 1; k <= n && nested; ++k) {
          const double base = k == 1 ? 0 : psi[k - 2];
          nested = rho[k - 1] - base < 90 && base - rho[2 * n + 1 - k] < 90;
        }
        return nested ? std::string() : "its nested reading has a virtual ridge outside its level (spec 3.4)";
      };
      // Spec 5.3: "reject the path (or split it, 5.4)": where the whole path's averaging fails,
      // its levels adjusted one by one may still pass.
      VPathAngles adjusted = averageVPath(measured);
      double change = 0;
      const std::string averaged = judge(adjusted, change);
      bool levelsSplit = false;
      if (!averaged.empty()) {
        const VPathAngles levels = splitVPathLevels(measured);
        double levelsChange = 0;
        const std::string byLevels = judge(levels, levelsChange);
        if (!byLevels.empty()) {
          fail(averaged + "; read level by level (spec 5.4), " + byLevels);
          continue;
        }
        adjusted = levels, change = levelsChange, levelsSplit = true;
      }
      bool standing = false;
      for (int32_t f : c)
        for (const auto& [nb, count] : neighbours[size_t(f)])
          if (!standing && std::find(c.begin(), c.end(), nb) == c.end() && faces.faces[size_t(nb)].base == Face::Base::None &&
              !small(nb) && planes[size_t(f)].normal.dot(planes[size_t(nb)].centroid) - planes[size_t(f)].offset > settings.gapMm) {
            fail("the surface at x " + mm(extent(nb).first) + "-" + mm(extent(nb).second) +
                 " mm stands on it: no parallel structure can stand on a v patch");
            standing = true;
          }
      if (standing) continue;
      // One radius for the outer level's rays (insertVPath), rings of max(w_min, R/6) inwards.
      const double rOut = std::min(reach.front(), reach.back());
      const double ring = std::max(settings.minPatchWidthMm, rOut / 6);
      const double rInner = rOut - double(n - 1) * ring;
      const double shortest = std::max(settings.minFoldLengthMm, 3 * settings.minPatchWidthMm);
      if (rInner < shortest || *std::min_element(reach.begin() + 1, reach.end() - 1) < shortest) {
        fail("its innermost level would be shorter than " + mm(shortest) + " mm");
        continue;
      }
      // Every point stays at its distance from O (spec 3.6): the ball bounds sheet, closed card and swept range.
      if (xO - rOut < 0 || xO + rOut > card.widthMm || rOut > card.closedLimitMm()) {
        fail("its paper would leave the sheet or the closed card");
        continue;
      }
      if (have && change >= best.largestChangeDeg) continue;
      VStructure v;
      v.xOMm = xO;
      v.heading = heading;
      v.omegaAlphaDeg = adjusted.omegaAlphaDeg;
      v.omegaBetaDeg = adjusted.omegaBetaDeg;
      v.segmentA = faces.faces[size_t(c.front())].segment;
      v.segmentB = faces.faces[size_t(c.back())].segment;
      v.faceA = c.front();
      v.faceB = c.back();
      v.largestChangeDeg = change;
      v.sideALengthMm = v.sideBLengthMm = v.ridgeLengthMm = rOut;
      v.reservedMinMm = std::max(0.0, xO - rOut - settings.minPatchWidthMm);
      v.reservedMaxMm = std::min(card.widthMm, xO + rOut + settings.minPatchWidthMm);
      v.pathAngles = adjusted;
      v.levelsSplit = levelsSplit;
      for (size_t k = 0; k < n; ++k) v.pathRadiiMm.push_back(rOut - double(n - 1 - k) * ring);
      v.pathSegments.clear();
      for (int32_t f : c) v.pathSegments.push_back(faces.faces[size_t(f)].segment);
      best = v;
      have = true;
      bestFaces = c;
    }
    if (!have) {
      for (const std::vector<int32_t>& c : chains)
        for (int32_t f : c) reject(f, reason);
      return false;
    }
    double area = 0;
    for (int32_t f : bestFaces) area += double(faces.faces[size_t(f)].cells);
    found.push_back(best);
    foundArea.push_back(area);
    foundFaces.push_back(bestFaces);
    return true;
  };
  for (size_t sa = 0; sa < nSeg; ++sa) {
    const Face& A = faces.faces[sa];
    if (A.base != Face::Base::None || double(A.cells) * p * p < settings.minPatchWidthMm * settings.minPatchWidthMm) continue;
    const bool backA = touches(int32_t(sa), isBack), floorA = touches(int32_t(sa), isFloor);
    if (!backA && !floorA) {
      reject(int32_t(sa), "it meets neither the back nor the floor along a crease, so no v-structure on the central fold can show it");
      continue;
    }
    if (backA && floorA) {
      reject(int32_t(sa), "it meets both the back and the floor: one patch hinged to both would lock");
      continue;
    }
    if (!backA) continue;  // faces on the floor are found from their partner on the back
    // Its partner: the crease neighbour meeting the floor (and not the back) along the longest boundary.
    int32_t sb = -1;
    size_t shared = 0;
    for (const auto& [n, count] : neighbours[sa]) {
      if (faces.faces[size_t(n)].base != Face::Base::None || count < minEdges || count <= shared) continue;
      if (touches(n, isFloor) && !touches(n, isBack)) sb = n, shared = count;
    }
    if (sb < 0) {
      std::string reason;
      if (!pathFrom(int32_t(sa), reason))
        reject(int32_t(sa), reason.empty() ? "no face next to it meets the floor, and no chain of 4 or 6 faces leads from it to "
                                             "the floor, so it has no partner for a v-structure or a v-path"
                                           : reason);
      continue;
    }
    const FacePlane& fa = planes[sa];
    const FacePlane& fb = planes[size_t(sb)];
    const auto both = [&](const std::string& reason) { reject(int32_t(sa), reason), reject(sb, reason); };
    if (fa.rmsMm > settings.gapMm || fb.rmsMm > settings.gapMm) {
      both("its surface is not one plane within G (" + mm(std::max(fa.rmsMm, fb.rmsMm)) + " mm rms): a v patch is flat");
      continue;
    }
    // Side fold a: face A's plane on the back (z = 0); b: face B's plane on the floor (y = 0).
    Vec3 da(fa.normal.y(), -fa.normal.x(), 0), db(-fb.normal.z(), 0, fb.normal.x());
    if (da.norm() < 1e-9 || db.norm() < 1e-9) {
      both("a face lies in the plane of the back or the floor");
      continue;
    }
    da.normalize(), db.normalize();
    if (da.y() < 0) da = -da;
    if (db.z() < 0) db = -db;
    const double parallel = std::sin(rad(settings.parallelDeg));
    if (da.y() < parallel || db.z() < parallel || std::fabs(da.x()) < 1e-9 || std::fabs(db.x()) < 1e-9) {
      both("its folds on the back and the floor run along the central fold (or straight up it): a parallel structure shows it");
      continue;
    }
    if ((da.x() > 0) != (db.x() > 0)) {
      both("its lines on the back and the floor lean opposite ways along the fold: the faces do not meet in a v");
      continue;
    }
    const int heading = da.x() > 0 ? 1 : -1;
    const Vec3 ahead(heading, 0, 0);
    VPathAngles measured;
    measured.omegaAlphaDeg = angleBetweenDeg(ahead, da);
    measured.omegaBetaDeg = angleBetweenDeg(ahead, db);
    // O: on the central fold, least squares to both side folds (spec 5.3), weighted by how
    // steeply each crosses it.
    const double xa = fa.offset / fa.normal.x(), xb = fb.offset / fb.normal.x();
    const double wa = da.y() * da.y(), wb = db.z() * db.z();
    const double xO = (wa * xa + wb * xb) / (wa + wb);
    Vec3 ridge = fa.normal.cross(fb.normal);
    if (ridge.norm() < 1e-9) {
      both("the two faces are parallel");
      continue;
    }
    ridge.normalize();
    if (ridge.dot(ahead + da + db) < 0) ridge = -ridge;
    measured.alphaDeg = {angleBetweenDeg(da, ridge)};
    measured.betaDeg = {angleBetweenDeg(ridge, db)};
    const VPathAngles adjusted = averageVPath(measured);
    const double change = std::max({std::fabs(adjusted.omegaAlphaDeg - measured.omegaAlphaDeg),
                                    std::fabs(adjusted.omegaBetaDeg - measured.omegaBetaDeg),
                                    std::fabs(adjusted.alphaDeg[0] - measured.alphaDeg[0]),
                                    std::fabs(adjusted.betaDeg[0] - measured.betaDeg[0])});
    const std::string angles = "(base angles " + mm(measured.omegaAlphaDeg) + "/" + mm(measured.omegaBetaDeg) +
                               ", patch angles " + mm(measured.alphaDeg[0]) + "/" + mm(measured.betaDeg[0]) + " deg)";
    if (change > settings.maxChangeDeg) {
      both("its angles " + angles + " are " + mm(change) + " deg from any foldable v-structure (at most " +
           mm(settings.maxChangeDeg) + " allowed)");
      continue;
    }
    const double smallest = std::min({adjusted.omegaAlphaDeg, adjusted.omegaBetaDeg, adjusted.alphaDeg[0], adjusted.betaDeg[0]});
    const double largest = std::max({adjusted.omegaAlphaDeg, adjusted.omegaBetaDeg, adjusted.alphaDeg[0], adjusted.betaDeg[0]});
    if (smallest < settings.minAngleDeg || largest >= 90) {
      both("after averaging its angles " + angles + " leave [" + mm(settings.minAngleDeg) + ", 90) deg");
      continue;
    }
    // Something standing on a face (in front of its plane) would be a structure on a v patch.
    bool standing = false;
    for (const int32_t s : {int32_t(sa), sb}) {
      const FacePlane& f = planes[size_t(s)];
      for (const auto& [n, count] : neighbours[size_t(s)]) {
        if (n == int32_t(sa) || n == sb || faces.faces[size_t(n)].base != Face::Base::None ||
            double(faces.faces[size_t(n)].cells) * p * p < settings.minPatchWidthMm * settings.minPatchWidthMm)
          continue;
        if (f.normal.dot(planes[size_t(n)].centroid) - f.offset > settings.gapMm) {
          both("the surface at x " + mm(extent(n).first) + "-" + mm(extent(n).second) +
               " mm stands on it: no parallel structure can stand on a v patch");
          standing = true;
          break;
        }
      }
      if (standing) break;
    }
    if (standing) continue;
    VStructure v;
    v.xOMm = xO;
    v.heading = heading;
    v.omegaAlphaDeg = adjusted.omegaAlphaDeg;
    v.omegaBetaDeg = adjusted.omegaBetaDeg;
    v.segmentA = faces.faces[sa].segment;
    v.segmentB = faces.faces[size_t(sb)].segment;
    v.faceA = int32_t(sa);
    v.faceB = sb;
    v.largestChangeDeg = change;
    const Directions d = directionsOf(v);
    const Vec3 o3(xO, 0, 0);
    const auto reach = [&](const std::vector<size_t>& cellsOn, const Vec3& dir) {
      double best = 0;
      for (size_t c : cellsOn) best = std::max(best, (cellPoint(maps, c) - o3).dot(dir));
      return best;
    };
    std::vector<size_t> onBack, onFloor, onRidge = contact[{int32_t(sa), sb}];
    for (const auto& [n, count] : neighbours[sa])
      if (isBack(n)) onBack.insert(onBack.end(), contact[{int32_t(sa), n}].begin(), contact[{int32_t(sa), n}].end());
    for (const auto& [n, count] : neighbours[size_t(sb)])
      if (isFloor(n)) onFloor.insert(onFloor.end(), contact[{sb, n}].begin(), contact[{sb, n}].end());
    onRidge.insert(onRidge.end(), contact[{sb, int32_t(sa)}].begin(), contact[{sb, int32_t(sa)}].end());
    v.sideALengthMm = reach(onBack, d.ea);
    v.sideBLengthMm = reach(onFloor, d.eb);
    v.ridgeLengthMm = reach(onRidge, d.r);
    const double shortest = std::max(settings.minFoldLengthMm, 3 * settings.minPatchWidthMm);
    if (std::min({v.sideALengthMm, v.sideBLengthMm, v.ridgeLengthMm}) < shortest) {
      both("its folds would be shorter than " + mm(shortest) + " mm");
      continue;
    }
    // The flat sheet and the closed card (spec 3.7): the ridge tip closes in the back's plane at
    // plan angle omega_alpha + omega_beta.
    const VCorners k = vCorners(v);
    const double closedAngle = rad(v.omegaAlphaDeg + v.omegaBetaDeg);
    const PlanPoint tipClosed{xO + heading * v.ridgeLengthMm * std::cos(closedAngle), v.ridgeLengthMm * std::sin(closedAngle)};
    const PlanPoint bClosed{k.bEnd.x, -k.bEnd.u};
    bool fits = true;
    for (const PlanPoint& q : {k.aEnd, k.bEnd, k.cEnd})
      fits = fits && q.x >= 0 && q.x <= card.widthMm && q.u <= card.backHeightMm && q.u >= -card.floorDepthMm;
    for (const PlanPoint& q : {k.aEnd, bClosed, tipClosed})
      fits = fits && q.x >= 0 && q.x <= card.widthMm && q.u <= card.closedLimitMm();
    if (!fits) {
      both("the structure would leave the sheet or the closed card");
      continue;
    }
    const auto [sweptMin, sweptMax] = sweptXRange(v);
    v.reservedMinMm = std::max(0.0, sweptMin - settings.minPatchWidthMm);
    v.reservedMaxMm = std::min(card.widthMm, sweptMax + settings.minPatchWidthMm);
    found.push_back(v);
    foundArea.push_back(double(A.cells + faces.faces[size_t(sb)].cells));
    foundFaces.push_back({int32_t(sa), sb});
  }
  // Spec 5.2.4: reservations may not overlap; the larger structure keeps its interval.
  std::vector<size_t> order(found.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return foundArea[a] > foundArea[b]; });
  std::vector<size_t> kept;
  for (size_t k : order) {
    const VStructure& v = found[k];
    const VStructure* blocking = nullptr;
    for (const VStructure& other : stage.structures)
      if (v.reservedMinMm < other.reservedMaxMm && other.reservedMinMm < v.reservedMaxMm) blocking = &other;
    if (blocking) {
      const std::string reason = "its interval overlaps the larger v-" + std::string(blocking->isPath() ? "path" : "structure") +
                                 " at x " + mm(blocking->xOMm) + " mm";
      for (int32_t f : foundFaces[k]) reject(f, reason);
      continue;
    }
    stage.structures.push_back(v);
    kept.push_back(k);
  }
  std::sort(stage.structures.begin(), stage.structures.end(),
            [](const VStructure& a, const VStructure& b) { return a.xOMm < b.xOMm; });
  std::vector<bool> used(nSeg, false);
  for (size_t k : kept)
    for (int32_t f : foundFaces[k]) used[size_t(f)] = true;
  const double reportedMm2 = 9 * settings.minPatchWidthMm * settings.minPatchWidthMm;
  for (size_t s = 0; s < nSeg; ++s) {
    const Face& g = faces.faces[s];
    if (g.base != Face::Base::None || used[s] || double(g.cells) * p * p < reportedMm2) continue;
    // Slanted as the surface metric sees it: more than its 20 degrees from both V and H.
    const Vec3 n = meanNormal[s].normalized();
    if (std::max(std::fabs(n.y()), std::fabs(n.z())) > std::cos(rad(kSurfaceAngleDeg))) continue;
    const auto [x0, x1] = extent(int32_t(s));
    // Def. 4.1(4), spec 3.2, 9.3: a v patch's fold lines all pass through its vertex O on the
    // central fold (or, nested, on its base hinge through O), at its patch angle of at least
    // alpha_min. A face no two of whose crease lines meet on the central fold at such an angle
    // (a parallelogram in the plan, as every face of a box turned about the vertical) can be no
    // v patch, whatever its neighbours.
    std::vector<Line> lines;
    for (const auto& [nb, count] : neighbours[s])
      if (count >= minEdges && planes[s].normal.cross(planes[size_t(nb)].normal).norm() > 1e-6)
        lines.push_back(meet(planes[s], planes[size_t(nb)]));
    size_t parallelPairs = 0, pairs = 0;
    double nearestOffFoldMm = 1e300;
    for (size_t a = 0; a < lines.size(); ++a)
      for (size_t b = a + 1; b < lines.size(); ++b) {
        ++pairs;
        const Vec3 &da = lines[a].dir, &db = lines[b].dir;
        const double c = da.dot(db);
        if (deg(std::acos(std::min(1.0, std::fabs(c)))) < settings.minAngleDeg) {
          ++parallelPairs;
          continue;
        }
        // Where they cross (both lie in the face's plane): the closest point of line a to line b.
        const Vec3 w = lines[a].point - lines[b].point;
        const double t = (c * db.dot(w) - da.dot(w)) / (1 - c * c);
        const Vec3 q = lines[a].point + t * da;
        nearestOffFoldMm = std::min(nearestOffFoldMm, std::hypot(q.y(), q.z()));
      }
    const double concurrentMm = settings.gapMm + 2 * p;
    if (pairs > 0 && nearestOffFoldMm > concurrentMm) {
      std::string lineWhy = "no two of its " + std::to_string(lines.size()) + " crease lines meet on the central fold: " +
                            std::to_string(parallelPairs) + " of " + std::to_string(pairs) +
                            " pairs are parallel in the plan (less than alpha_min = " + mm(settings.minAngleDeg) + " deg apart)";
      if (parallelPairs < pairs) lineWhy += ", the others cross at least " + mm(nearestOffFoldMm) + " mm off it";
      lineWhy += "; a v patch's folds all pass through its vertex on the central fold (Def. 4.1(4), spec 3.2, 9.3)";
      if (!why[s].empty()) lineWhy += "; and " + why[s];
      stage.rejected.push_back({g.segment, x0, x1, lineWhy});
      continue;
    }
    const std::string reason = !why[s].empty() ? why[s]
                               : touches(int32_t(s), isFloor)
                                   ? "it meets the floor, but no face next to it meets the back alone to make a v with it"
                                   : "it meets the back, but no face next to it meets the floor alone to make a v with it";
    stage.rejected.push_back({g.segment, x0, x1, reason});
  }
  return stage;
}

}  // namespace popcard::detail

