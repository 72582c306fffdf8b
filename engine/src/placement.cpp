#include "popcard/placement.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "geometry.h"
#include "numbers.h"

namespace popcard {

namespace {

using detail::coordinate;

Status badOption(const char* name, double value, const char* range) {
  return Status(ErrorCode::InvalidArgument,
                std::string("PlacementOptions.") + name + " = " + std::to_string(value) +
                    " is outside " + range);
}

Status validateOptions(const PlacementOptions& o) {
  if (!std::isfinite(o.yawDeg)) return badOption("yawDeg", o.yawDeg, "the finite numbers");
  if (!(std::isfinite(o.tiltDeg) && o.tiltDeg >= -90 && o.tiltDeg <= 90))
    return badOption("tiltDeg", o.tiltDeg, "-90..90");
  if (!(std::isfinite(o.scale) && o.scale >= 0))
    return badOption("scale", o.scale, "0 (auto-fit) or a positive finite number");
  if (!(std::isfinite(o.fitMargin) && o.fitMargin >= 0.1 && o.fitMargin <= 1))
    return badOption("fitMargin", o.fitMargin, "0.1..1");
  // NaN means "default placement"; only infinities are wrong.
  if (std::isinf(o.offsetXMm)) return badOption("offsetXMm", o.offsetXMm, "finite or NaN");
  if (std::isinf(o.offsetYMm)) return badOption("offsetYMm", o.offsetYMm, "finite or NaN");
  if (std::isinf(o.offsetZMm)) return badOption("offsetZMm", o.offsetZMm, "finite or NaN");
  return Status::ok();
}

// One clipping half-space: coordinate `axis` times `sign` >= `bound` (e.g. y >= 0, -x >= -W).
struct Plane {
  int axis;
  double sign;
  double bound;
  double distance(const Point3& p) const { return sign * coordinate(p, axis) - bound; }
};

// Where segment a-b crosses the plane. The endpoints are put in a canonical order first, so the
// two triangles sharing an edge get bit-identical cut points and stay watertight.
Point3 crossing(const Plane& plane, Point3 a, Point3 b) {
  if (detail::lexLess(b, a)) std::swap(a, b);
  const double da = plane.distance(a);
  const double db = plane.distance(b);
  const double t = da / (da - db);
  Point3 p = detail::lerp3(a, b, t);
  // Land exactly on the plane so later stages see y >= 0 etc. without rounding residue.
  coordinate(p, plane.axis) = plane.bound * plane.sign;
  return p;
}

// Sutherland-Hodgman of a convex polygon against one plane; points within `tolerance` outside
// count as inside and are snapped onto the plane, which avoids slivers from rounding noise.
std::vector<Point3> clipPolygon(const std::vector<Point3>& polygon, const Plane& plane,
                              double tolerance) {
  std::vector<Point3> out;
  const size_t n = polygon.size();
  for (size_t k = 0; k < n; ++k) {
    const Point3& a = polygon[k];
    const Point3& b = polygon[(k + 1) % n];
    const double da = plane.distance(a);
    const double db = plane.distance(b);
    if (da >= -tolerance) {
      Point3 kept = a;
      if (da < 0) coordinate(kept, plane.axis) = plane.bound * plane.sign;
      out.push_back(kept);
    }
    // A point inside only by the tolerance is already on the plane: no separate crossing.
    const bool strictlyAcross = (da > 0 && db < -tolerance) || (da < -tolerance && db > 0);
    if (strictlyAcross) out.push_back(crossing(plane, a, b));
  }
  return out;
}

// Fan triangles of zero area (collinear polygon vertices on a clipping plane) carry nothing.
bool hasArea(const Point3& a, const Point3& b, const Point3& c) {
  using detail::dot3, detail::sub3;
  const Point3 ab = sub3(b, a), ac = sub3(c, a), bc = sub3(c, b), n = detail::cross3(ab, ac);
  const double longest = std::max({dot3(ab, ab), dot3(ac, ac), dot3(bc, bc)});
  return dot3(n, n) > 1e-24 * longest * longest;
}


// The mesh checked and turned (yaw, then tilt), in model units, with the bounds of the
// vertices its triangles use.
struct Turned {
  std::vector<Point3> points;
  Point3 lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  double cy = 1, sy = 0, ct = 1, st = 0;  // cos and sin of yaw and tilt
};

Result<Turned> turn(const Mesh& mesh, const PlacementOptions& options) {
  if (Status s = validateOptions(options); !s.isOk()) return s;
  const size_t vertexCount = mesh.positions.size() / 3;
  if (mesh.positions.size() % 3 != 0 || mesh.indices.size() % 3 != 0)
    return Status(ErrorCode::InvalidArgument, "mesh positions/indices length is not a multiple of 3");
  const size_t triangleCount = mesh.indices.size() / 3;
  if (triangleCount == 0) return Status(ErrorCode::NoTriangles, "the mesh has no triangles");
  if (!mesh.triangleParts.empty() && mesh.triangleParts.size() != triangleCount)
    return Status(ErrorCode::InvalidArgument, "mesh.triangleParts must be empty or 1 per triangle");
  for (size_t k = 0; k < mesh.indices.size(); ++k) {
    if (mesh.indices[k] >= vertexCount)
      return Status(ErrorCode::IndexOutOfRange, "index " + std::to_string(k) + " = " +
                                                    std::to_string(mesh.indices[k]) +
                                                    " >= vertex count " + std::to_string(vertexCount));
  }
  // Rotate in double: yaw about +Y (right-handed), then tilt about +X; model units kept.
  Turned t;
  const double yaw = options.yawDeg * kPi / 180, tilt = options.tiltDeg * kPi / 180;
  t.cy = std::cos(yaw), t.sy = std::sin(yaw), t.ct = std::cos(tilt), t.st = std::sin(tilt);
  t.points.resize(vertexCount);
  for (size_t v = 0; v < vertexCount; ++v) {
    const double x = mesh.positions[3 * v], y = mesh.positions[3 * v + 1],
                 z = mesh.positions[3 * v + 2];
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      return Status(ErrorCode::NonFiniteVertex, "vertex " + std::to_string(v) + " is not finite");
    const double x1 = t.cy * x + t.sy * z, z1 = -t.sy * x + t.cy * z;
    t.points[v] = {x1, t.ct * y - t.st * z1, t.st * y + t.ct * z1};
  }
  // Bounds over vertices that triangles use: stray unreferenced vertices must not move the fit.
  for (uint32_t index : mesh.indices) {
    for (int a = 0; a < 3; ++a) {
      coordinate(t.lo, a) = std::min(coordinate(t.lo, a), coordinate(t.points[index], a));
      coordinate(t.hi, a) = std::max(coordinate(t.hi, a), coordinate(t.points[index], a));
    }
  }
  return t;
}

// The auto-fit's scale: the largest for which the closed card holds every vertex and the x
// extent fits the width, times fitMargin. With the default anchoring y + z = scale * a + c per
// vertex, where a is measured from the anchored minima and c holds the explicit offsets; so
// V5 bounds the scale linearly, and the largest scale puts the worst vertex exactly on it.
Result<double> autoScale(const Turned& t, const std::vector<uint32_t>& indices, const Card& card,
                         const PlacementOptions& options) {
  const bool autoY = std::isnan(options.offsetYMm), autoZ = std::isnan(options.offsetZMm);
  const double limit = card.closedLimitMm() - (autoY ? 0 : options.offsetYMm) -
                       (autoZ ? 0 : options.offsetZMm);
  if (limit <= 0)
    return Status(ErrorCode::InvalidArgument,
                  "PlacementOptions.offsetYMm + offsetZMm leave no room under the closed-card "
                  "limit for auto-fit");
  double worstA = 0;
  for (uint32_t index : indices) {
    const Point3& p = t.points[index];
    worstA = std::max(worstA, (p.y - (autoY ? t.lo.y : 0)) + (p.z - (autoZ ? t.lo.z : 0)));
  }
  double largest = HUGE_VAL;
  if (worstA > 0) largest = limit / worstA;
  if (t.hi.x > t.lo.x) largest = std::min(largest, card.widthMm / (t.hi.x - t.lo.x));
  if (!std::isfinite(largest))
    return Status(ErrorCode::InvalidArgument,
                  "auto-fit: the model has no extent that bounds PlacementOptions.scale");
  return largest * options.fitMargin;
}

}  // namespace

Result<double> fitScale(const Mesh& mesh, const Card& card, const PlacementOptions& options) {
  if (Status s = validateCard(card); !s.isOk()) return s;
  auto turned = turn(mesh, options);
  if (!turned.isOk()) return turned.status();
  return autoScale(turned.value(), mesh.indices, card, options);
}

Result<PresetPick> largestPreset(const Mesh& mesh, const Paper& paper, const PlacementOptions& options,
                                 double sheetWidthMm, double sheetHeightMm) {
  PlacementOptions fit = options;
  fit.scale = 0;
  auto turned = turn(mesh, fit);
  if (!turned.isOk()) return turned.status();
  std::optional<PresetPick> best;
  for (const CardPreset& preset : cardPresets()) {
    const Card card = preset.on(paper);
    if (Status s = validateCard(card); !s.isOk()) return s;
    if (!cardFitsSheet(card, sheetWidthMm, sheetHeightMm)) continue;
    auto scale = autoScale(turned.value(), mesh.indices, card, fit);
    // Explicit offsets may leave a small card no room at all: that card is not a candidate.
    if (!scale.isOk()) continue;
    // Equal fits (within rounding) keep the earlier preset: the table's order is the tie-break.
    if (!best || scale.value() > best->scale * (1 + 1e-9)) best = PresetPick{preset, scale.value()};
  }
  if (!best)
    return Status(ErrorCode::InvalidArgument, "no card preset prints on a " + std::to_string(sheetWidthMm) + " x " +
                                                  std::to_string(sheetHeightMm) + " mm sheet with room for the model");
  return *best;
}

Result<PlacedMesh> placeOnCard(const Mesh& mesh, const Card& card,
                               const PlacementOptions& options) {
  if (Status s = validateCard(card); !s.isOk()) return s;
  auto turnedResult = turn(mesh, options);
  if (!turnedResult.isOk()) return turnedResult.status();
  const Turned& turned = turnedResult.value();
  const std::vector<Point3>& rotated = turned.points;
  const Point3& lo = turned.lo;
  const Point3& hi = turned.hi;
  const double cy = turned.cy, sy = turned.sy, ct = turned.ct, st = turned.st;
  const size_t vertexCount = rotated.size();
  const size_t triangleCount = mesh.indices.size() / 3;

  const bool autoX = std::isnan(options.offsetXMm), autoY = std::isnan(options.offsetYMm),
             autoZ = std::isnan(options.offsetZMm);
  double scale = options.scale;
  if (scale == 0) {
    auto fitted = autoScale(turned, mesh.indices, card, options);
    if (!fitted.isOk()) return fitted.status();
    scale = fitted.value();
  }
  const Point3 offset{autoX ? card.widthMm / 2 - scale * (lo.x + hi.x) / 2 : options.offsetXMm,
                      autoY ? -scale * lo.y : options.offsetYMm,
                      autoZ ? -scale * lo.z : options.offsetZMm};

  PlacedMesh placed;
  placed.scale = scale;
  // Rows of scale * tilt * yaw, then the offset column; stored column by column.
  const double rows[3][4] = {{scale * cy, 0, scale * sy, offset.x},
                             {scale * st * sy, scale * ct, -scale * st * cy, offset.y},
                             {-scale * ct * sy, scale * st, scale * ct * cy, offset.z}};
  for (size_t column = 0; column < 4; ++column) {
    for (size_t row = 0; row < 3; ++row) placed.modelToCardMm[4 * column + row] = rows[row][column] + 0.0;  // no -0
    placed.modelToCardMm[4 * column + 3] = column == 3 ? 1 : 0;
  }
  std::vector<uint32_t> newIndex(vertexCount, UINT32_MAX);
  const double tolerance = 1e-9 * std::max(card.widthMm, card.backHeightMm + card.floorDepthMm);
  // Rounding noise just outside a card plane (a base face at y = 0 after a tilt) is snapped onto
  // it, so such faces are not counted as clipped and no sliver is cut off them.
  auto snap = [tolerance](double value, double bound) {
    return std::fabs(value - bound) < tolerance ? bound : value;
  };
  auto cardPoint = [&](uint32_t v) {
    const Point3& p = rotated[v];
    return Point3{snap(snap(scale * p.x + offset.x, 0), card.widthMm), snap(scale * p.y + offset.y, 0),
                  snap(scale * p.z + offset.z, 0)};
  };
  auto emit = [&](const Point3& p) {
    placed.positions.insert(placed.positions.end(), {p.x, p.y, p.z});
    return uint32_t(placed.positions.size() / 3 - 1);
  };

  const std::array<Plane, 4> planes{Plane{1, 1, 0}, Plane{2, 1, 0}, Plane{0, 1, 0},
                                    Plane{0, -1, -card.widthMm}};
  for (size_t t = 0; t < triangleCount; ++t) {
    const uint32_t part = mesh.triangleParts.empty() ? 0 : mesh.triangleParts[t];
    const uint32_t* tri = &mesh.indices[3 * t];
    std::vector<Point3> polygon{cardPoint(tri[0]), cardPoint(tri[1]), cardPoint(tri[2])};
    bool inside = true;
    for (const Plane& plane : planes) {
      for (const Point3& p : polygon) inside = inside && plane.distance(p) >= 0;
    }
    if (inside) {
      for (size_t k = 0; k < 3; ++k) {
        if (newIndex[tri[k]] == UINT32_MAX) newIndex[tri[k]] = emit(polygon[k]);
        placed.indices.push_back(newIndex[tri[k]]);
      }
      placed.triangleParts.push_back(part);
      continue;
    }
    ++placed.clippedTriangles;
    for (const Plane& plane : planes) {
      if (polygon.size() >= 3) polygon = clipPolygon(polygon, plane, tolerance);
    }
    bool keptAny = false;
    for (size_t k = 1; k + 1 < polygon.size(); ++k) {
      if (!hasArea(polygon[0], polygon[k], polygon[k + 1])) continue;
      for (const Point3* p : {&polygon[0], &polygon[k], &polygon[k + 1]}) placed.indices.push_back(emit(*p));
      placed.triangleParts.push_back(part);
      keptAny = true;
    }
    if (!keptAny) ++placed.removedTriangles;
  }
  if (placed.indices.empty())
    return Status(ErrorCode::NoTriangles, "nothing of the model is left on the card after clipping");

  for (size_t a = 0; a < 3; ++a) {
    placed.boundsMinMm[a] = HUGE_VAL;
    placed.boundsMaxMm[a] = -HUGE_VAL;
  }
  for (size_t v = 0; v < placed.positions.size() / 3; ++v) {
    for (size_t a = 0; a < 3; ++a) {
      placed.boundsMinMm[a] = std::min(placed.boundsMinMm[a], placed.positions[3 * v + a]);
      placed.boundsMaxMm[a] = std::max(placed.boundsMaxMm[a], placed.positions[3 * v + a]);
    }
  }
  // The share of the closed-card bound the placed model reaches: its largest y + z against
  // the limit, or its x extent against the width, whichever binds.
  double reach = 0;
  for (size_t v = 0; v < placed.positions.size() / 3; ++v)
    reach = std::max(reach, placed.positions[3 * v + 1] + placed.positions[3 * v + 2]);
  placed.boundUsedPercent = 100 * std::max(reach / card.closedLimitMm(),
                                           (placed.boundsMaxMm[0] - placed.boundsMinMm[0]) / card.widthMm);
  return placed;
}

}  // namespace popcard
