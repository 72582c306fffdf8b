// 45-degree maps by CPU scan conversion straight into plan coordinates (spec 3.2, 4.1).
//
// Every triangle is projected to the plan (x, u = y - z) and rasterised at cell centres; the
// depth key is s = z of the point on the viewing ray (x, u + s, s), solved exactly (in double)
// from the triangle's plane at the cell centre, and the largest s wins (viewer at s = +inf).
// Cost is O(triangles + sum of triangle bounding boxes in cells), no acceleration structure.
//
// Pitch choice (MapOptions::pitchMm): each cell of a 0.1 mm reference render compared with
// the coarse cell containing its centre; "label mismatch" is the share of reference cells
// whose model/base label differs. Release build, default A4 card, auto-fit, one core:
//
//   pitch  cells    render ms  segment ms  mean|ds| nearest  mean|ds| owner  label mismatch
//   2.00    13 205   0.1 - 2.2    0 - 1     0.63 - 0.77 mm    0.032 - 0.047    0.17 - 0.37 %
//   1.00    52 630   0.4 - 2.5    2 - 7     0.23 - 0.42 mm    0.012 - 0.022    0.09 - 0.16 %
//   0.50   210 520   1.3 - 8.3   11 - 27    0.11 - 0.20 mm    0.006 - 0.010    0.04 - 0.08 %
//   0.25   842 080   5 - 19      68 - 115   0.07 - 0.10 mm    0.003 - 0.006    0.02 - 0.05 %
//   (0.10  5 263 000 render ~800 - 1500 ms, nearly all first touch of ~170 MB of buffers)
//
// Ranges are over the five shared models at yaw 20 (house 20 .. bunny 3674 triangles), warm
// best of 5. "nearest": the coarse cell's s, over reference cells showing the model (mostly
// sampling of slopes, ~p/4 per cell). "owner": the coarse cell's own surface (its triangle
// plane, or the base) evaluated at the reference point, over all cells: this isolates cells
// that show the wrong surface, i.e. contour misplacement. A cold call additionally pays the
// first touch of its buffers (~0.25 us per cell in the sandbox measured: ~50 ms at 0.5 mm).
//
// Every error halves with the pitch while cells (and time) grow 4x. Default 0.5 mm: the owner
// error is ~0.01 mm and the mislabelled cells (0.04 - 0.08 %) sit along contours, far below
// the gap G (1.5 mm) and giving 4 cells across the minimum patch width (2 mm); render +
// segment stay interactive (~10 - 35 ms warm). Contour precision beyond the pitch comes from
// the vector contours, which are exact projections of mesh edges.
#include "popcard/maps.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "geometry.h"
#include "numbers.h"

namespace popcard {

namespace {

// s(x, u) on a triangle's plane, relative to its first vertex for accuracy.
struct PlaneS {
  double x0 = 0, u0 = 0, s0 = 0, ax = 0, au = 0;
  double at(double x, double u) const { return s0 + ax * (x - x0) + au * (u - u0); }
};

struct Triangle {
  Point3 p[3];
  Point3 normal;       ///< unit, geometric, as wound
  bool frontFacing;  ///< the winding faces the viewer (N . (0,1,1) > 0), not edge-on
  bool edgeOn;       ///< too steep to cover any area in the view
  PlaneS plane;
};

Triangle makeTriangle(const PlacedMesh& mesh, size_t t) {
  Triangle tri{};
  for (size_t k = 0; k < 3; ++k) {
    const size_t v = mesh.indices[3 * t + k];
    tri.p[k] = {mesh.positions[3 * v], mesh.positions[3 * v + 1], mesh.positions[3 * v + 2]};
  }
  const Point3 n = detail::cross3(detail::sub3(tri.p[1], tri.p[0]), detail::sub3(tri.p[2], tri.p[0]));
  const double length = detail::norm3(n);
  const double towardViewer = n.y + n.z;
  // Below this the plane solve amplifies rounding by > 1e6 and the projected area is ~nothing.
  tri.edgeOn = !(std::fabs(towardViewer) > 1e-6 * length);
  tri.frontFacing = !tri.edgeOn && towardViewer > 0;
  if (length > 0) tri.normal = {n.x / length, n.y / length, n.z / length};
  if (!tri.edgeOn) {
    tri.plane.x0 = tri.p[0].x;
    tri.plane.u0 = tri.p[0].y - tri.p[0].z;
    tri.plane.s0 = tri.p[0].z;
    tri.plane.ax = -n.x / towardViewer;
    tri.plane.au = -n.y / towardViewer;
  }
  return tri;
}

// Edge function of p against a->b in the plan. The endpoints are put in a canonical order so
// that two triangles sharing an edge get exactly opposite values: no cell centre on a shared
// edge falls through both.
double edgeFunction(double ax, double au, double bx, double bu, double px, double pu) {
  const bool swapped = bx < ax || (bx == ax && bu < au);
  if (swapped) {
    std::swap(ax, bx);
    std::swap(au, bu);
  }
  const double e = (bx - ax) * (pu - au) - (bu - au) * (px - ax);
  return swapped ? -e : e;
}

// The cells [first, last] whose centres may fall in [lo, hi] (in pitches), with a one-cell
// margin against rounding (the edge tests decide), clamped in double first so that far-off
// hand-made geometry cannot overflow the int conversion.
std::pair<int, int> cellRange(double lo, double hi, int count) {
  return {int(std::clamp(std::ceil(lo - 0.5) - 1, 0.0, double(count))),
          int(std::clamp(std::floor(hi - 0.5) + 1, -1.0, double(count - 1)))};
}

Status validate(const PlacedMesh& mesh, const Card& card, const MapOptions& options) {
  if (Status s = validateCard(card); !s.isOk()) return s;
  if (!(std::isfinite(options.pitchMm) && options.pitchMm >= 0.05 && options.pitchMm <= 5))
    return Status(ErrorCode::InvalidArgument,
                  "MapOptions.pitchMm = " + std::to_string(options.pitchMm) + " is outside 0.05..5");
  if (!(std::isfinite(options.creaseAngleDeg) && options.creaseAngleDeg >= 0 &&
        options.creaseAngleDeg <= 180))
    return Status(ErrorCode::InvalidArgument, "MapOptions.creaseAngleDeg = " +
                                                  std::to_string(options.creaseAngleDeg) +
                                                  " is outside 0..180");
  const size_t vertices = mesh.positions.size() / 3;
  if (mesh.positions.size() % 3 != 0 || mesh.indices.size() % 3 != 0 ||
      mesh.triangleParts.size() != mesh.indices.size() / 3)
    return Status(ErrorCode::InvalidArgument,
                  "PlacedMesh arrays disagree (positions, indices, triangleParts lengths)");
  for (uint32_t index : mesh.indices) {
    if (index >= vertices)
      return Status(ErrorCode::IndexOutOfRange,
                    "PlacedMesh index " + std::to_string(index) + " >= " + std::to_string(vertices));
  }
  for (double c : mesh.positions) {
    if (!std::isfinite(c)) return Status(ErrorCode::NonFiniteVertex, "PlacedMesh has a non-finite vertex");
  }
  if (mesh.indices.size() / 3 > size_t(INT32_MAX))
    return Status(ErrorCode::TooLarge, "PlacedMesh has more triangles than int32 ids allow");
  return Status::ok();
}

// ---- contours ----------------------------------------------------------------------------

struct PositionKey {
  double c[3];
  bool operator==(const PositionKey& o) const {
    return c[0] == o.c[0] && c[1] == o.c[1] && c[2] == o.c[2];
  }
};
struct PositionHash {
  size_t operator()(const PositionKey& k) const {
    uint64_t h = 1469598103934665603ull;  // FNV-1a over the three coordinates' bits
    for (double v : k.c) {
      const double positiveZero = v + 0.0;  // -0.0 and 0.0 weld together
      uint64_t bits = 0;
      std::memcpy(&bits, &positiveZero, sizeof bits);
      h = (h ^ bits) * 1099511628211ull;
    }
    return size_t(h ^ (h >> 32));
  }
};

// A visible stretch of one mesh edge in the plan; its ends are welded vertex ids when the
// stretch reaches the vertex, and fresh ids where occlusion cuts it.
struct Piece {
  int64_t key[2];
  double point[2][2];  // (x, u) per end
  PlanPolyline::Kind kind;
};

class ContourTracer {
 public:
  ContourTracer(const Maps45& maps, const std::vector<Triangle>& triangles)
      : maps_(maps), triangles_(triangles) {}

  // The surface s the map shows near cell (i, j), extrapolated to the plan point (x, u).
  double shownS(size_t c, double x, double u) const {
    const int32_t t = maps_.triangle[c];
    if (t == Maps45::kBack) return 0;
    if (t == Maps45::kFloor) return -u;
    return triangles_[size_t(t)].plane.at(x, u);
  }

  // Visible when some cell around the point shows a surface at or behind it: the edge's own
  // faces pass exactly, a silhouette has the background beside it, an occluder hides all 3x3.
  bool visible(double x, double u, double s) const {
    const double p = maps_.pitchMm;
    const double fi = std::floor(x / p), fj = std::floor((maps_.uTopMm - u) / p);
    if (!(fi >= 0 && fj >= 0 && fi < maps_.columns && fj < maps_.rows)) return false;
    const int ci = int(fi), cj = int(fj);
    const double tolerance = 0.5 * p;
    for (int j = std::max(0, cj - 1); j <= std::min(maps_.rows - 1, cj + 1); ++j) {
      for (int i = std::max(0, ci - 1); i <= std::min(maps_.columns - 1, ci + 1); ++i) {
        if (shownS(size_t(j) * size_t(maps_.columns) + size_t(i), x, u) <= s + tolerance) return true;
      }
    }
    return false;
  }

  void addEdge(const Point3& a, const Point3& b, int64_t keyA, int64_t keyB, PlanPolyline::Kind kind) {
    const double planLength = std::hypot(b.x - a.x, (b.y - b.z) - (a.y - a.z));
    // Half-pitch steps; the cap (half-pitch steps along the whole grid's outline) only binds for
    // edges reaching far off the card, whose stretches there are invisible anyway.
    const double steps = std::min(std::ceil(planLength / (0.5 * maps_.pitchMm)),
                                  2.0 * (maps_.columns + maps_.rows));
    const int samples = 2 + int(steps);
    int runStart = -1;
    for (int k = 0; k <= samples; ++k) {
      bool seen = false;
      if (k < samples) {
        const double t = double(k) / double(samples - 1);
        const Point3 q = detail::lerp3(a, b, t);
        seen = visible(q.x, q.y - q.z, q.z);
      }
      if (seen && runStart < 0) runStart = k;
      if (!seen && runStart >= 0) {
        if (k - 1 > runStart) emitPiece(a, b, keyA, keyB, runStart, k - 1, samples, kind);
        runStart = -1;
      }
    }
  }

  std::vector<PlanPolyline> chain() {
    std::unordered_map<int64_t, std::vector<size_t>> at;
    auto endKey = [](const Piece& piece, int end) { return piece.key[end] * 2 + int64_t(piece.kind); };
    for (size_t k = 0; k < pieces_.size(); ++k) {
      for (int end = 0; end < 2; ++end) at[endKey(pieces_[k], end)].push_back(k);
    }
    std::vector<bool> used(pieces_.size(), false);
    std::vector<PlanPolyline> lines;
    auto walk = [&](size_t first, int startEnd) {
      PlanPolyline line;
      line.kind = pieces_[first].kind;
      size_t current = first;
      int from = startEnd;
      line.points.push_back(pieces_[current].point[from][0]);
      line.points.push_back(pieces_[current].point[from][1]);
      while (true) {
        used[current] = true;
        const int to = 1 - from;
        line.points.push_back(pieces_[current].point[to][0]);
        line.points.push_back(pieces_[current].point[to][1]);
        const int64_t key = endKey(pieces_[current], to);
        const auto& next = at[key];
        if (next.size() != 2) break;  // an end, or a junction where several lines meet
        const size_t candidate = next[0] == current ? next[1] : next[0];
        if (used[candidate]) break;
        from = endKey(pieces_[candidate], 0) == key ? 0 : 1;
        current = candidate;
      }
      lines.push_back(std::move(line));
    };
    for (size_t k = 0; k < pieces_.size(); ++k) {
      for (int end = 0; end < 2 && !used[k]; ++end) {
        if (at[endKey(pieces_[k], end)].size() != 2) walk(k, end);
      }
    }
    for (size_t k = 0; k < pieces_.size(); ++k) {
      if (!used[k]) walk(k, 0);  // closed loops
    }
    return lines;
  }

  int64_t freshKey() { return --lastFreshKey_; }

 private:
  void emitPiece(const Point3& a, const Point3& b, int64_t keyA, int64_t keyB, int first, int last,
                 int samples, PlanPolyline::Kind kind) {
    Piece piece{};
    piece.kind = kind;
    const int ends[2] = {first, last};
    for (int e = 0; e < 2; ++e) {
      const double t = double(ends[e]) / double(samples - 1);
      const Point3 q = detail::lerp3(a, b, t);
      piece.point[e][0] = q.x;
      piece.point[e][1] = q.y - q.z;
    }
    piece.key[0] = first == 0 ? keyA : freshKey();
    piece.key[1] = last == samples - 1 ? keyB : freshKey();
    pieces_.push_back(piece);
  }

  const Maps45& maps_;
  const std::vector<Triangle>& triangles_;
  std::vector<Piece> pieces_;
  int64_t lastFreshKey_ = 0;  // fresh keys are negative, welded ids are >= 0
};

std::vector<PlanPolyline> traceContours(const PlacedMesh& mesh, const std::vector<Triangle>& triangles,
                                        const Maps45& maps, double creaseAngleDeg) {
  // Weld by exact position: the mesh is a soup per part, and placement keeps shared positions
  // bit-identical (also at clipping cuts).
  std::unordered_map<PositionKey, int64_t, PositionHash> weld;
  std::vector<int64_t> welded(mesh.positions.size() / 3);
  for (size_t v = 0; v < welded.size(); ++v) {
    const PositionKey key{{mesh.positions[3 * v], mesh.positions[3 * v + 1], mesh.positions[3 * v + 2]}};
    welded[v] = weld.emplace(key, int64_t(weld.size())).first->second;
  }
  struct EdgeUse {
    int64_t a, b;
    uint32_t triangle;
    bool operator<(const EdgeUse& o) const {
      return a != o.a ? a < o.a : b != o.b ? b < o.b : triangle < o.triangle;
    }
  };
  std::vector<EdgeUse> uses;
  uses.reserve(mesh.indices.size());
  for (size_t t = 0; t < triangles.size(); ++t) {
    for (size_t k = 0; k < 3; ++k) {
      int64_t a = welded[mesh.indices[3 * t + k]], b = welded[mesh.indices[3 * t + (k + 1) % 3]];
      if (a == b) continue;
      if (b < a) std::swap(a, b);
      uses.push_back({a, b, uint32_t(t)});
    }
  }
  std::sort(uses.begin(), uses.end());

  const double cosCrease = std::cos(creaseAngleDeg * kPi / 180);
  ContourTracer tracer(maps, triangles);
  for (size_t first = 0; first < uses.size();) {
    size_t last = first;
    while (last < uses.size() && uses[last].a == uses[first].a && uses[last].b == uses[first].b) ++last;
    size_t front = 0;
    for (size_t k = first; k < last; ++k) front += triangles[uses[k].triangle].frontFacing ? 1 : 0;
    const size_t count = last - first;
    bool isContour = false;
    PlanPolyline::Kind kind = PlanPolyline::Kind::Silhouette;
    if (front > 0 && front < count) {
      isContour = true;  // front meets back/edge-on; non-manifold fans count here too
    } else if (count == 1 && front == 1) {
      isContour = true;  // open boundary of a visible face
    } else if (count == 2 && front == 2) {
      const Point3& na = triangles[uses[first].triangle].normal;
      const Point3& nb = triangles[uses[first + 1].triangle].normal;
      isContour = detail::dot3(na, nb) < cosCrease;
      kind = PlanPolyline::Kind::Crease;
    }
    if (isContour) {
      // Both ends come from the first using triangle, in welded-id order.
      const Triangle& tri = triangles[uses[first].triangle];
      const size_t t = uses[first].triangle;
      Point3 pa, pb;
      for (size_t k = 0; k < 3; ++k) {
        if (welded[mesh.indices[3 * t + k]] == uses[first].a) pa = tri.p[k];
        if (welded[mesh.indices[3 * t + k]] == uses[first].b) pb = tri.p[k];
      }
      tracer.addEdge(pa, pb, uses[first].a, uses[first].b, kind);
    }
    first = last;
  }
  return tracer.chain();
}

// The front view: a z-buffer along -z over the back, at the plan's cell centres in x and y.
void renderFront(const std::vector<Triangle>& triangles, const Card& card, Maps45& maps) {
  const double pitch = maps.pitchMm;
  maps.frontRows = int(std::ceil(card.backHeightMm / pitch - 1e-9));
  const size_t cells = size_t(maps.columns) * size_t(maps.frontRows);
  maps.frontDepthMm.assign(cells, 0.0f);
  maps.frontNormals.assign(3 * cells, 0.0f);
  for (size_t c = 0; c < cells; ++c) maps.frontNormals[3 * c + 2] = 1;
  std::vector<double> bestZ(cells, 0.0);
  for (const Triangle& tri : triangles) {
    const Point3& n = tri.normal;
    if (!(std::fabs(n.z) > 1e-6)) continue;  // unit normal: edge-on along z, or degenerate
    const Point3* p = tri.p;
    const double xLo = std::min({p[0].x, p[1].x, p[2].x}), xHi = std::max({p[0].x, p[1].x, p[2].x});
    const double yLo = std::min({p[0].y, p[1].y, p[2].y}), yHi = std::max({p[0].y, p[1].y, p[2].y});
    const double area = edgeFunction(p[0].x, p[0].y, p[1].x, p[1].y, p[2].x, p[2].y);
    if (area == 0) continue;
    const double orientation = area > 0 ? 1 : -1, toward = n.z > 0 ? 1 : -1;
    const auto [i0, i1] = cellRange(xLo / pitch, xHi / pitch, maps.columns);
    const auto [k0, k1] = cellRange((maps.uTopMm - yHi) / pitch, (maps.uTopMm - yLo) / pitch, maps.frontRows);
    for (int k = k0; k <= k1; ++k) {
      const double y = maps.uTopMm - (k + 0.5) * pitch;
      for (int i = i0; i <= i1; ++i) {
        const double x = (i + 0.5) * pitch;
        // Barycentric weights times the area: the edge function of the opposite edge.
        double w[3];
        for (int e = 0; e < 3; ++e) {
          const Point3& a = p[(e + 1) % 3];
          const Point3& b = p[(e + 2) % 3];
          w[e] = orientation * edgeFunction(a.x, a.y, b.x, b.y, x, y);
        }
        if (w[0] < 0 || w[1] < 0 || w[2] < 0) continue;
        const double z = (w[0] * p[0].z + w[1] * p[1].z + w[2] * p[2].z) / std::fabs(area);
        const size_t c = size_t(k) * size_t(maps.columns) + size_t(i);
        if (!(z > bestZ[c])) continue;
        bestZ[c] = z;
        maps.frontDepthMm[c] = float(z);
        for (int a = 0; a < 3; ++a) maps.frontNormals[3 * c + size_t(a)] = float(toward * detail::coordinate(n, a));
      }
    }
  }
}

}  // namespace

Status checkMapsFitCard(const Maps45& maps, const Card& card) {
  const double p = maps.pitchMm;
  if (!(p > 0 && std::isfinite(p))) return Status(ErrorCode::InvalidArgument, "Maps45.pitchMm must be positive");
  const double columns = std::ceil(card.widthMm / p), rows = std::ceil((card.backHeightMm + card.floorDepthMm) / p);
  if (maps.columns != int(columns) || maps.rows != int(rows) || maps.uTopMm != card.backHeightMm)
    return Status(ErrorCode::InvalidArgument, "Maps45 (" + std::to_string(maps.columns) + " x " +
                                                  std::to_string(maps.rows) +
                                                  " cells) was not rendered for this card at its pitch");
  const size_t cells = size_t(maps.columns) * size_t(maps.rows);
  if (maps.depthMm.size() != cells || maps.triangle.size() != cells || maps.normals.size() != 3 * cells)
    return Status(ErrorCode::InvalidArgument, "Maps45 arrays disagree with columns x rows");
  const size_t frontCells = size_t(maps.columns) * size_t(maps.frontRows);
  if (maps.frontRows != int(std::ceil(card.backHeightMm / p - 1e-9)) || maps.frontDepthMm.size() != frontCells ||
      maps.frontNormals.size() != 3 * frontCells)
    return Status(ErrorCode::InvalidArgument, "Maps45 front view disagrees with columns x ceil(backHeightMm / pitch)");
  return Status::ok();
}

Status checkModelStandsOut(const Maps45& maps) {
  bool shown = false;
  for (int j = 0; j < maps.rows; ++j) {
    const double base = maps.baseDepthMm(j);
    for (int i = 0; i < maps.columns; ++i) {
      const size_t c = size_t(j) * size_t(maps.columns) + size_t(i);
      if (maps.triangle[c] < 0) continue;
      if (double(maps.depthMm[c]) > base) return Status::ok();
      shown = true;
    }
  }
  if (!shown)
    return Status(ErrorCode::NoTriangles,
                  "the placed model shows nowhere in the 45-degree view (a flat model seen edge-on has no area "
                  "there: turn it)");
  return Status(ErrorCode::NoTriangles,
                "the placed model lies flat against the back or the floor: nothing of it stands out to pop up "
                "(tilt or turn it, or give it depth)");
}

std::optional<int> wholePitches(double mm, double pitchMm) {
  const double n = mm / pitchMm;
  const auto cells = int(std::lround(n));
  if (std::fabs(n - cells) <= 1e-9 * std::fmax(1.0, n)) return cells;
  return std::nullopt;
}

// In double: a 2 m card at 0.05 mm has 3.2e9 cells, whose bytes overflow a 32-bit size_t.
static Status checkMapBytes(const Card& card, const MapOptions& options, double columns, double rows) {
  const double frontRows = std::ceil(card.backHeightMm / options.pitchMm - 1e-9);
  const double bytes = columns * rows * double(kMapBytesPerCell) + columns * frontRows * double(kFrontBytesPerCell);
  if (bytes <= double(options.maxMapBytes)) return Status::ok();
  const auto whole = [](double v) { return std::to_string(static_cast<long long>(std::ceil(v))); };
  return Status(ErrorCode::TooLarge, "MapOptions.pitchMm = " + std::to_string(options.pitchMm) + " on a " +
                                         whole(card.widthMm) + " x " + whole(card.backHeightMm + card.floorDepthMm) +
                                         " mm card gives " + whole(columns * rows) + " cells, whose maps need " +
                                         whole(bytes / 1e6) + " MB, over maxMapBytes (" +
                                         whole(double(options.maxMapBytes) / 1e6) +
                                         " MB): use a coarser pitch or a smaller card");
}

static Result<Maps45> render45Unguarded(const PlacedMesh& mesh, const Card& card, const MapOptions& options) {
  if (Status s = validate(mesh, card, options); !s.isOk()) return s;
  Maps45 maps;
  maps.pitchMm = options.pitchMm;
  maps.uTopMm = card.backHeightMm;
  const double columns = std::ceil(card.widthMm / options.pitchMm);
  const double rows = std::ceil((card.backHeightMm + card.floorDepthMm) / options.pitchMm);
  if (Status s = checkMapBytes(card, options, columns, rows); !s.isOk()) return s;
  maps.columns = int(columns);
  maps.rows = int(rows);
  const size_t cells = size_t(maps.columns) * size_t(maps.rows);

  std::vector<double> cellX(size_t(maps.columns)), cellU(size_t(maps.rows));
  for (int i = 0; i < maps.columns; ++i) cellX[size_t(i)] = maps.cellX(i);
  for (int j = 0; j < maps.rows; ++j) cellU[size_t(j)] = maps.cellU(j);

  const size_t triangleCount = mesh.indices.size() / 3;
  std::vector<Triangle> triangles(triangleCount);
  std::vector<double> bestS(cells, -HUGE_VAL);
  maps.triangle.assign(cells, Maps45::kBack);
  // A face lying on the base by rounding still belongs to the model.
  const double baseTolerance = 1e-9 * std::max(card.widthMm, card.backHeightMm + card.floorDepthMm);
  const double pitch = options.pitchMm;
  for (size_t t = 0; t < triangleCount; ++t) {
    Triangle& tri = triangles[t];
    tri = makeTriangle(mesh, t);
    if (tri.edgeOn) continue;
    double px[3], pu[3];
    for (size_t k = 0; k < 3; ++k) {
      px[k] = tri.p[k].x;
      pu[k] = tri.p[k].y - tri.p[k].z;
    }
    const double area = edgeFunction(px[0], pu[0], px[1], pu[1], px[2], pu[2]);
    if (area == 0) continue;
    const double orientation = area > 0 ? 1 : -1;
    const double xLo = std::min({px[0], px[1], px[2]}), xHi = std::max({px[0], px[1], px[2]});
    const double uLo = std::min({pu[0], pu[1], pu[2]}), uHi = std::max({pu[0], pu[1], pu[2]});
    const auto [i0, i1] = cellRange(xLo / pitch, xHi / pitch, maps.columns);
    const auto [j0, j1] = cellRange((maps.uTopMm - uHi) / pitch, (maps.uTopMm - uLo) / pitch, maps.rows);
    for (int j = j0; j <= j1; ++j) {
      const double u = cellU[size_t(j)];
      const double sBase = std::max(0.0, -u) - baseTolerance;
      for (int i = i0; i <= i1; ++i) {
        const double x = cellX[size_t(i)];
        if (orientation * edgeFunction(px[0], pu[0], px[1], pu[1], x, u) < 0 ||
            orientation * edgeFunction(px[1], pu[1], px[2], pu[2], x, u) < 0 ||
            orientation * edgeFunction(px[2], pu[2], px[0], pu[0], x, u) < 0)
          continue;
        const double s = tri.plane.at(x, u);
        const size_t c = size_t(j) * size_t(maps.columns) + size_t(i);
        if (s < sBase || !(s > bestS[c])) continue;
        bestS[c] = s;
        maps.triangle[c] = int32_t(t);
      }
    }
  }

  maps.depthMm.resize(cells);
  maps.normals.resize(3 * cells);
  maps.part.resize(cells);
  for (int j = 0; j < maps.rows; ++j) {
    const double u = cellU[size_t(j)];
    for (int i = 0; i < maps.columns; ++i) {
      const size_t c = size_t(j) * size_t(maps.columns) + size_t(i);
      const int32_t t = maps.triangle[c];
      Point3 n;
      if (t >= 0) {
        const Triangle& tri = triangles[size_t(t)];
        const double toward = tri.normal.y + tri.normal.z >= 0 ? 1 : -1;
        n = detail::scale3(tri.normal, toward);
        maps.depthMm[c] = float(bestS[c]);
        maps.part[c] = int32_t(mesh.triangleParts[size_t(t)]);
      } else {
        const bool back = u >= 0;
        n = back ? Point3{0, 0, 1} : Point3{0, 1, 0};
        maps.triangle[c] = back ? Maps45::kBack : Maps45::kFloor;
        maps.part[c] = maps.triangle[c];
        maps.depthMm[c] = float(back ? 0.0 : -u);
      }
      maps.normals[3 * c] = float(n.x), maps.normals[3 * c + 1] = float(n.y), maps.normals[3 * c + 2] = float(n.z);
    }
  }
  maps.contours = traceContours(mesh, triangles, maps, options.creaseAngleDeg);
  renderFront(triangles, card, maps);
  return maps;
}

Result<Maps45> render45(const PlacedMesh& mesh, const Card& card, const MapOptions& options) {
  return guarded("the 45-degree maps", [&] { return render45Unguarded(mesh, card, options); });
}

}  // namespace popcard
