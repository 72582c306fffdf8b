#include "plan_geometry.h"

#include <algorithm>

namespace popcard::detail {

std::vector<PlanRing> orientedRings(const PlanPolygon& polygon) {
  std::vector<PlanRing> rings;
  rings.push_back(polygon.outer);
  if (ringAreaMm2(rings.back()) < 0) std::reverse(rings.back().begin(), rings.back().end());
  for (const PlanRing& hole : polygon.holes) {
    rings.push_back(hole);
    if (ringAreaMm2(rings.back()) > 0) std::reverse(rings.back().begin(), rings.back().end());
  }
  return rings;
}

std::vector<Edge> ringEdges(const std::vector<PlanRing>& rings) {
  std::vector<Edge> edges;
  for (const PlanRing& ring : rings)
    for (size_t i = 0; i < ring.size(); ++i) edges.push_back({ring[i], ring[(i + 1) % ring.size()]});
  return edges;
}

PlanPoint closestOnSegment(PlanPoint p, PlanPoint a, PlanPoint b) {
  const PlanPoint d = sub(b, a);
  const double l2 = dot(d, d);
  const double t = l2 > 0 ? std::clamp(dot(sub(p, a), d) / l2, 0.0, 1.0) : 0.0;
  return addScaled(a, d, t);
}

double pointSegmentDistance(PlanPoint p, PlanPoint a, PlanPoint b) { return length(sub(p, closestOnSegment(p, a, b))); }

double squaredSegmentDistance(PlanPoint p, PlanPoint a, PlanPoint b) {
  const PlanPoint off = sub(p, closestOnSegment(p, a, b));
  return dot(off, off);
}

Containment contain(const std::vector<PlanRing>& rings, PlanPoint p) {
  Containment c;
  c.boundaryDistance = INFINITY;
  for (const PlanRing& ring : rings) {
    for (size_t i = 0; i < ring.size(); ++i) {
      const PlanPoint a = ring[i], b = ring[(i + 1) % ring.size()];
      if ((a.u > p.u) != (b.u > p.u)) {
        const double x = a.x + (p.u - a.u) * (b.x - a.x) / (b.u - a.u);
        if (x > p.x) c.inside = !c.inside;
      }
      c.boundaryDistance = std::fmin(c.boundaryDistance, pointSegmentDistance(p, a, b));
    }
  }
  return c;
}

bool collinearCover(PlanPoint a, PlanPoint b, const Edge& e, double tol, double& s0, double& s1) {
  const PlanPoint d = sub(b, a);
  const double len = length(d);
  if (len <= 0) return false;
  const PlanPoint t{d.x / len, d.u / len};
  const double offA = cross(t, sub(e.a, a)), offB = cross(t, sub(e.b, a));
  if (std::fabs(offA) > tol || std::fabs(offB) > tol) return false;
  const double pa = dot(t, sub(e.a, a)), pb = dot(t, sub(e.b, a));
  s0 = std::max(0.0, std::min(pa, pb));
  s1 = std::min(len, std::max(pa, pb));
  return s1 - s0 > tol;
}

std::vector<std::pair<double, double>> uncoveredStretches(double lengthMm,
                                                          std::vector<std::pair<double, double>> covers,
                                                          double tol) {
  std::sort(covers.begin(), covers.end());
  std::vector<std::pair<double, double>> gaps;
  double reached = 0;
  for (const auto& [s0, s1] : covers) {
    if (s0 - reached > tol) gaps.push_back({reached, s0});
    reached = std::max(reached, s1);
  }
  if (lengthMm - reached > tol) gaps.push_back({reached, lengthMm});
  return gaps;
}

BoxGrid::BoxGrid(const Box& bounds, size_t expectedItems) : bounds_(bounds) {
  // About one item per cell, at most 256 x 256 cells.
  const size_t side = std::clamp<size_t>(size_t(std::sqrt(double(expectedItems))), 1, 256);
  nx_ = nu_ = side;
  cellX_ = std::fmax((bounds.x1 - bounds.x0) / double(nx_), 1e-9);
  cellU_ = std::fmax((bounds.u1 - bounds.u0) / double(nu_), 1e-9);
  cells_.resize(nx_ * nu_);
}

std::pair<size_t, size_t> BoxGrid::cellRange(double lo, double hi, double origin, double size,
                                             size_t count) const {
  const auto index = [&](double v) {
    const double c = std::floor((v - origin) / size);
    if (!(c > 0)) return size_t{0};
    return std::min(count - 1, size_t(c));
  };
  return {index(lo), index(hi)};
}

void BoxGrid::insert(size_t item, const Box& box) {
  if (boxes_.size() <= item) boxes_.resize(item + 1);
  boxes_[item] = box;
  const auto [i0, i1] = cellRange(box.x0, box.x1, bounds_.x0, cellX_, nx_);
  const auto [j0, j1] = cellRange(box.u0, box.u1, bounds_.u0, cellU_, nu_);
  for (size_t j = j0; j <= j1; ++j)
    for (size_t i = i0; i <= i1; ++i) cells_[j * nx_ + i].push_back(item);
}

std::vector<Cut> straightCuts(const std::vector<Cut>& cuts) {
  constexpr double kSameMm = 1e-6, kSameAngle = 1e-9;
  struct Piece {
    double angle, offset, from, to;  // direction in [-pi/2, pi/2], distance of its line, extent along it
    PlanPoint start, end;            // the points at from and to
    size_t order;
  };
  std::vector<Piece> pieces;
  for (const Cut& cut : cuts)
    for (size_t k = 1; k < cut.points.size(); ++k) {
      PlanPoint a = cut.points[k - 1], b = cut.points[k], d = sub(b, a);
      const double len = length(d);
      if (len < kSameMm) continue;
      d = {d.x / len, d.u / len};
      if (d.x < -kSameAngle || (std::fabs(d.x) <= kSameAngle && d.u < 0)) std::swap(a, b), d = {-d.x, -d.u};
      const double along = dot(a, d);
      pieces.push_back({std::atan2(d.u, d.x), cross(d, a), along, along + len, a, b, pieces.size()});
    }
  std::sort(pieces.begin(), pieces.end(), [&](const Piece& p, const Piece& q) {
    if (std::fabs(p.angle - q.angle) > kSameAngle) return p.angle < q.angle;
    if (std::fabs(p.offset - q.offset) > kSameMm) return p.offset < q.offset;
    return p.from < q.from;
  });
  std::vector<Piece> joined;
  for (const Piece& p : pieces) {
    Piece* last = joined.empty() ? nullptr : &joined.back();
    if (last && std::fabs(p.angle - last->angle) <= kSameAngle && std::fabs(p.offset - last->offset) <= kSameMm &&
        p.from <= last->to + kSameMm) {
      if (p.to > last->to) last->to = p.to, last->end = p.end;
      last->order = std::min(last->order, p.order);
    } else {
      joined.push_back(p);
    }
  }
  std::sort(joined.begin(), joined.end(), [](const Piece& p, const Piece& q) { return p.order < q.order; });
  std::vector<Cut> out;
  for (const Piece& p : joined) out.push_back({{p.start, p.end}});
  return out;
}

std::vector<size_t> BoxGrid::query(const Box& box) const {
  std::vector<size_t> found;
  const auto [i0, i1] = cellRange(box.x0, box.x1, bounds_.x0, cellX_, nx_);
  const auto [j0, j1] = cellRange(box.u0, box.u1, bounds_.u0, cellU_, nu_);
  for (size_t j = j0; j <= j1; ++j)
    for (size_t i = i0; i <= i1; ++i)
      for (size_t item : cells_[j * nx_ + i])
        if (boxes_[item].overlaps(box)) found.push_back(item);
  std::sort(found.begin(), found.end());
  found.erase(std::unique(found.begin(), found.end()), found.end());
  return found;
}

Result<PatchIndex> indexPatches(const Plan& plan) {
  PatchIndex out;
  std::vector<size_t> backs, floors;
  for (size_t i = 0; i < plan.patches.size(); ++i) {
    const Patch& p = plan.patches[i];
    if (!out.indexOf.emplace(p.id, i).second)
      return Status(ErrorCode::InvalidArgument, "two patches have the id " + std::to_string(p.id));
    if (p.role == PatchRole::Back) backs.push_back(i);
    if (p.role == PatchRole::Floor) floors.push_back(i);
  }
  if (backs.size() != 1 || floors.size() != 1)
    return Status(ErrorCode::InvalidArgument, "the plan needs exactly one back and one floor patch");
  out.back = backs[0];
  out.floor = floors[0];
  return out;
}

}  // namespace popcard::detail
