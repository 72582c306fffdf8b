// Plan-geometry helpers shared by the checks and the builders (vector arithmetic is in
// geometry.h): oriented rings, segment coverage along a line, and a uniform grid over segments.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "geometry.h"
#include "popcard/plan.h"
#include "popcard/status.h"

namespace popcard::detail {

/// (min, max) by value (std::minmax returns references, which dangle on temporaries).
inline std::pair<size_t, size_t> orderedPair(size_t a, size_t b) { return a < b ? std::pair{a, b} : std::pair{b, a}; }

/// "12.345" (3 decimals): for messages.
inline std::string mm(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f", v);
  return buffer;
}
inline std::string at(PlanPoint p) { return "(" + mm(p.x) + ", " + mm(p.u) + ")"; }

struct Box {
  double x0 = 0, u0 = 0, x1 = 0, u1 = 0;
  static Box of(PlanPoint a, PlanPoint b, double grow) {
    return {std::fmin(a.x, b.x) - grow, std::fmin(a.u, b.u) - grow, std::fmax(a.x, b.x) + grow,
            std::fmax(a.u, b.u) + grow};
  }
  void include(const Box& o) {
    x0 = std::fmin(x0, o.x0), u0 = std::fmin(u0, o.u0);
    x1 = std::fmax(x1, o.x1), u1 = std::fmax(u1, o.u1);
  }
  bool overlaps(const Box& o) const { return x0 <= o.x1 && o.x0 <= x1 && u0 <= o.u1 && o.u0 <= u1; }
  bool contains(PlanPoint p) const { return p.x >= x0 && p.x <= x1 && p.u >= u0 && p.u <= u1; }
};

struct Edge {
  PlanPoint a, b;
};

/// Where each patch id sits in plan.patches, and the indices of the back and the floor.
struct PatchIndex {
  std::map<int32_t, size_t> indexOf;
  size_t back = 0, floor = 0;
};
/// InvalidArgument when two patches share an id or the plan lacks exactly one back and one
/// floor patch: what the motion and the stability tests need before they can hold B and F.
Result<PatchIndex> indexPatches(const Plan& plan);

/// The rings of a polygon oriented so the region lies left of every edge (outer
/// counter-clockwise, holes clockwise), whatever orientation the input used.
std::vector<PlanRing> orientedRings(const PlanPolygon& polygon);

/// Every edge of the rings.
std::vector<Edge> ringEdges(const std::vector<PlanRing>& rings);

/// The point of segment ab nearest to p.
PlanPoint closestOnSegment(PlanPoint p, PlanPoint a, PlanPoint b);
/// Distance from p to segment ab.
double pointSegmentDistance(PlanPoint p, PlanPoint a, PlanPoint b);
/// Its square, without the square root (for inner loops that compare against a limit).
double squaredSegmentDistance(PlanPoint p, PlanPoint a, PlanPoint b);

/// Even-odd containment over the rings, and distance to their nearest edge.
struct Containment {
  bool inside = false;
  double boundaryDistance = 0;
};
Containment contain(const std::vector<PlanRing>& rings, PlanPoint p);

/// The stretch [s0, s1] (mm along a -> b, clamped to the segment) that segment e covers when it
/// lies on the line through a, b within tol; false when it does not lie on it or covers less
/// than tol.
bool collinearCover(PlanPoint a, PlanPoint b, const Edge& e, double tol, double& s0, double& s1);

/// Stretches of [0, lengthMm] longer than tol that no interval covers, sorted.
std::vector<std::pair<double, double>> uncoveredStretches(double lengthMm,
                                                          std::vector<std::pair<double, double>> covers,
                                                          double tol);

/// The cuts as a maker makes them: every piece of their polylines, with collinear pieces that
/// meet or overlap joined into one straight cut (one stroke along a ruler), each a two-point
/// cut, in the order of their first piece. Pieces shorter than 1e-6 mm are left out.
std::vector<Cut> straightCuts(const std::vector<Cut>& cuts);

/// A uniform grid over items with boxes: query returns each item whose box overlaps once.
class BoxGrid {
 public:
  BoxGrid(const Box& bounds, size_t expectedItems);
  void insert(size_t item, const Box& box);
  /// Items whose box overlaps `box`, ascending (deterministic).
  std::vector<size_t> query(const Box& box) const;

 private:
  std::pair<size_t, size_t> cellRange(double lo, double hi, double origin, double size, size_t count) const;
  Box bounds_;
  size_t nx_ = 1, nu_ = 1;
  double cellX_ = 1, cellU_ = 1;
  std::vector<std::vector<size_t>> cells_;
  std::vector<Box> boxes_;
};

}  // namespace popcard::detail
