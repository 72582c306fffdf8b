// The opening motion of any plan (motion.h): a kinematic order of closed-form steps, found once,
// and a Gauss-Newton continuation for what the order cannot place.
#include "popcard/motion.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <tuple>

#include "motion_detail.h"
#include "numbers.h"
#include "plan_geometry.h"

namespace popcard {

using detail::add3;
using detail::cross3;
using detail::dot3;
using detail::linear;
using detail::norm3;
using detail::scale3;
using detail::sub3;

namespace {

// Closed forms degenerate at the flat states (a v-structure's side folds become parallel when
// the card closes), so poses within this of 0 or 180 degrees are extrapolated (quadratically,
// from this angle, twice and three times it): the error is third order, ~1e-8 mm.
constexpr double kEdgeDeg = 0.02;
constexpr double kMaxStepDeg = 3;
constexpr double kMinStepDeg = 1e-3;

// A hinge line: the folds of one pair of patches along one line, as one segment.
struct Line {
  size_t a = 0, b = 0;  // patch indices
  PlanPoint p, q;       // the extreme endpoints
  PlanPoint dir;        // unit, p -> q
  std::vector<size_t> folds;
};

struct Step {
  PoseStep kind = PoseStep::Fit;
  size_t p = 0, q = 0;
  std::vector<size_t> lines;  // Fit: lines to placed patches
  size_t l1 = 0, l2 = 0, l3 = 0, k1 = 0, k2 = 0;  // pairs: p-k1, q-k2, p-q
  PlanPoint o;                                    // ConcurrentPair: the common point
  double sign = 1;                                // the branch
};

std::string patchName(const Plan& plan, size_t i) { return "patch " + std::to_string(plan.patches[i].id); }

// The rigid motion of spec 1.2 for a V/H patch, exactly as parallel OA always had it.
PatchPose parallelPose(const Patch& patch, ParallelPlane plane, double angleDeg) {
  const double theta = angleDeg * kPi / 180;
  const double c = std::cos(theta), s = std::sin(theta);
  const auto open = [&](Point3 p) { return Point3{p.x, p.y + p.z * c, p.z * s}; };
  // Use the exact parallel frame so that rounding in a stored frame cannot bend the motion.
  const PlaneFrame open90 = parallelFrame(plane);
  PatchPose pose;
  pose.patchId = patch.id;
  pose.frame = {open(open90.originMm), open(open90.xAxis), open(open90.uAxis)};
  // The motion is translation for V; for H a rotation about x by (theta - 90 deg), sending the
  // floor direction (0,0,1) to (0, cos, sin), plus a translation.
  RigidMotion& motion = pose.fromOpen;
  if (plane.orientation == Orientation::H) {
    motion.rotation[1][1] = s;
    motion.rotation[1][2] = c;
    motion.rotation[2][1] = -c;
    motion.rotation[2][2] = s;
  }
  const Point3 moved = open(open90.originMm);
  const Point3 rotated = motion.apply(open90.originMm);
  motion.translationMm = sub3(moved, rotated);
  return pose;
}

// The frame mapping plan point o to O and plan directions d1, d2 (not parallel) to q1, q2.
PlaneFrame frameFromDirections(PlanPoint o, PlanPoint d1, PlanPoint d2, Point3 O, Point3 q1, Point3 q2) {
  const double det = d1.x * d2.u - d2.x * d1.u;
  // [x u] [d1 d2] = [q1 q2]  =>  [x u] = [q1 q2] [d1 d2]^-1
  const double i00 = d2.u / det, i01 = -d2.x / det, i10 = -d1.u / det, i11 = d1.x / det;
  PlaneFrame f;
  f.xAxis = add3(scale3(q1, i00), scale3(q2, i10));
  f.uAxis = add3(scale3(q1, i01), scale3(q2, i11));
  f.originMm = sub3(O, add3(scale3(f.xAxis, o.x), scale3(f.uAxis, o.u)));
  return f;
}

Eigen::Vector3d eig(Point3 p) { return {p.x, p.y, p.z}; }
Point3 pt(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// A frame rotated by r and moved by t.
PlaneFrame moved(const PlaneFrame& f, const Eigen::Matrix3d& r, const Eigen::Vector3d& t) {
  return {pt(r * eig(f.originMm) + t), pt(r * eig(f.xAxis)), pt(r * eig(f.uAxis))};
}

// The rotation about the central fold that takes the floor from 90 degrees to angleDeg.
Eigen::Matrix3d floorRotation(double angleDeg) {
  const double theta = angleDeg * kPi / 180;
  const double c = std::cos(theta), s = std::sin(theta);
  Eigen::Matrix3d r;
  r << 1, 0, 0, 0, s, c, 0, -c, s;
  return r;
}

// The rigid frame through plan points `plan` closest (least squares) to 3D points `target`.
PlaneFrame kabsch(const std::vector<PlanPoint>& plan, const std::vector<Point3>& target, double& worstMm) {
  Eigen::Vector3d cs = Eigen::Vector3d::Zero(), ct = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < plan.size(); ++i) cs += Eigen::Vector3d(plan[i].x, plan[i].u, 0), ct += eig(target[i]);
  cs /= double(plan.size());
  ct /= double(plan.size());
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < plan.size(); ++i)
    h += (Eigen::Vector3d(plan[i].x, plan[i].u, 0) - cs) * (eig(target[i]) - ct).transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1 : 1;
  const Eigen::Matrix3d r = svd.matrixV() * d * svd.matrixU().transpose();
  const Eigen::Vector3d t = ct - r * cs;
  const PlaneFrame f{pt(t), pt(r.col(0)), pt(r.col(1))};
  worstMm = 0;
  for (size_t i = 0; i < plan.size(); ++i) worstMm = std::max(worstMm, detail::distance3(f.map(plan[i]), target[i]));
  return f;
}

// The rigid motion taking frame `from` to frame `to` (both orthonormal up to rounding).
RigidMotion motionBetween(const PlaneFrame& from, const PlaneFrame& to) {
  Eigen::Matrix3d a, b;
  a.col(0) = eig(from.xAxis), a.col(1) = eig(from.uAxis), a.col(2) = eig(from.printedNormal());
  b.col(0) = eig(to.xAxis), b.col(1) = eig(to.uAxis), b.col(2) = eig(to.printedNormal());
  const Eigen::Matrix3d r = b * a.inverse();
  RigidMotion m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m.rotation[i][j] = r(i, j);
  m.translationMm = pt(eig(to.originMm) - r * eig(from.originMm));
  return m;
}

// The unit direction from o along the line of segment p-q, towards the endpoint farther from o.
PlanPoint rayFrom(PlanPoint o, const Line& l) {
  const PlanPoint far = detail::length(detail::sub(l.p, o)) > detail::length(detail::sub(l.q, o)) ? l.p : l.q;
  const PlanPoint d = detail::sub(far, o);
  const double len = detail::length(d);
  return {d.x / len, d.u / len};
}

}  // namespace

namespace detail {

FoldSides foldSides(const Plan& plan) {
  FoldSides sides;
  sides.leftIsA.assign(plan.folds.size(), false);
  sides.known.assign(plan.folds.size(), false);
  for (size_t k = 0; k < plan.folds.size(); ++k) {
    const Fold& f = plan.folds[k];
    const Patch* a = plan.findPatch(f.patchA);
    const Patch* b = plan.findPatch(f.patchB);
    const PlanPoint t = sub(f.b, f.a);
    const double len = length(t);
    if (!a || !b || a == b || !(len > 0)) continue;
    const PlanPoint mid = addScaled(f.a, t, 0.5);
    const PlanPoint left{-t.u / len, t.x / len};
    // Probe close to the fold, well inside a thin patch but beyond rounding.
    const double d = std::max(1e-6, 1e-4 * len);
    const auto inside = [&](const Patch* p, double side) {
      return contain(orientedRings(p->polygon), addScaled(mid, left, side * d)).inside;
    };
    const bool aLeft = inside(a, 1), bLeft = inside(b, 1), aRight = inside(a, -1), bRight = inside(b, -1);
    if (aLeft && bRight && !aRight && !bLeft) sides.leftIsA[k] = true, sides.known[k] = true;
    if (bLeft && aRight && !aLeft && !bRight) sides.leftIsA[k] = false, sides.known[k] = true;
  }
  return sides;
}

double foldAngleDeg(PlanPoint a, PlanPoint b, const PlaneFrame& left, const PlaneFrame& right) {
  const PlanPoint t = sub(b, a);
  const double len = length(t);
  const Point3 wl = linear(left, {-t.u / len, t.x / len});
  const Point3 wr = linear(right, {t.u / len, -t.x / len});
  return std::atan2(dot3(wr, left.printedNormal()), -dot3(wr, wl)) * 180 / kPi;
}

}  // namespace detail

const char* poseStepName(PoseStep step) {
  switch (step) {
    case PoseStep::Held: return "Held";
    case PoseStep::Parallel: return "Parallel";
    case PoseStep::Fit: return "Fit";
    case PoseStep::ConcurrentPair: return "ConcurrentPair";
    case PoseStep::ParallelPair: return "ParallelPair";
    case PoseStep::Solved: return "Solved";
  }
  return "Unknown";
}

struct PlanMotion::Impl {
  Plan plan;              // frames: the 90-degree configuration
  double tol = 1e-3;
  size_t back = 0, floor = 0;
  bool allParallel = false;  // every patch on a V/H plane: the parallel closed form for all
  std::vector<std::optional<ParallelPlane>> planes;  // Parallel steps
  std::vector<PoseStep> kinds;
  std::vector<Line> lines;
  std::vector<std::vector<size_t>> linesOf;  // per patch
  std::vector<Step> steps;
  std::vector<size_t> solved;  // patches of the continuation, in plan order
  detail::FoldSides sides;

  // Evaluates every step at angleDeg; frames holds the previous solution of the Solved patches
  // on entry. Returns the failure message, empty on success.
  std::string evaluate(double angleDeg, std::vector<PlaneFrame>& frames) const;
  std::string solvePair(const Step& s, double angleDeg, std::vector<PlaneFrame>& frames, double sign) const;
  std::string newton(double angleDeg, std::vector<PlaneFrame>& frames) const;
  // The fold angle, radians, of line l (its first fold with known sides) in `frames`.
  double lineAngle(size_t l, const std::vector<PlaneFrame>& frames) const;
  std::vector<double> multiplier;  // per line of the continuation: tan(rho/2) at 90 degrees, or NaN
  std::vector<size_t> lineFold;      // per line: a fold of it with known sides
  PlanPose poseOf(double angleDeg, const std::vector<PlaneFrame>& frames) const;
  // The pair's branch whose fold angles agree with the declared assignments (crease patterns).
  double signByAssignment(const Step& s, std::vector<PlaneFrame> frames) const;
};

namespace {

// The line of a fold between patches (indices) i and j, merged into an existing collinear one.
void addLine(std::vector<Line>& lines, size_t i, size_t j, const Fold& f, size_t foldIndex, double tol) {
  const PlanPoint t = detail::sub(f.b, f.a);
  const double len = detail::length(t);
  const PlanPoint dir{t.x / len, t.u / len};
  for (Line& l : lines) {
    if (detail::orderedPair(l.a, l.b) != detail::orderedPair(i, j)) continue;
    if (std::fabs(detail::cross(l.dir, dir)) > tol / std::max(len, 1.0)) continue;
    if (std::fabs(detail::cross(l.dir, detail::sub(f.a, l.p))) > tol) continue;
    // Collinear: extend to the extreme endpoints along l.dir.
    const double s0 = 0, s1 = detail::dot(detail::sub(l.q, l.p), l.dir);
    double lo = s0, hi = s1;
    for (PlanPoint e : {f.a, f.b}) {
      const double s = detail::dot(detail::sub(e, l.p), l.dir);
      lo = std::min(lo, s), hi = std::max(hi, s);
    }
    const PlanPoint p = l.p;
    l.p = detail::addScaled(p, l.dir, lo);
    l.q = detail::addScaled(p, l.dir, hi);
    l.folds.push_back(foldIndex);
    return;
  }
  lines.push_back({i, j, f.a, f.b, dir, {foldIndex}});
}

bool sameLine(const Line& l, const Line& m, double tol) {
  const double len = std::max(detail::length(detail::sub(l.q, l.p)), 1.0);
  return std::fabs(detail::cross(l.dir, m.dir)) <= tol / len && std::fabs(detail::cross(l.dir, detail::sub(m.p, l.p))) <= tol &&
         std::fabs(detail::cross(l.dir, detail::sub(m.q, l.p))) <= tol;
}

Result<std::shared_ptr<PlanMotion::Impl>> buildMotion(const Plan& plan, const MotionOptions& options, bool creasePattern) {
  if (!(options.toleranceMm > 0 && options.toleranceMm <= 10))
    return Status(ErrorCode::InvalidArgument, "MotionOptions.toleranceMm must be in (0, 10]");
  auto m = std::make_shared<PlanMotion::Impl>();
  m->plan = plan;
  m->tol = options.toleranceMm;
  const size_t n = plan.patches.size();
  auto index = detail::indexPatches(plan);
  if (!index.isOk()) return index.status();
  const std::map<int32_t, size_t>& indexOf = index.value().indexOf;
  for (const Patch& p : plan.patches)
    for (const Point3& v : {p.frame.originMm, p.frame.xAxis, p.frame.uAxis})
      if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
        return Status(ErrorCode::InvalidArgument, "patch " + std::to_string(p.id) + " has a non-finite frame");
  m->back = index.value().back;
  m->floor = index.value().floor;
  m->kinds.assign(n, PoseStep::Solved);
  m->planes.assign(n, std::nullopt);
  m->sides = detail::foldSides(plan);

  m->linesOf.assign(n, {});
  for (size_t k = 0; k < plan.folds.size(); ++k) {
    const Fold& f = plan.folds[k];
    const auto ia = indexOf.find(f.patchA), ib = indexOf.find(f.patchB);
    if (ia == indexOf.end() || ib == indexOf.end())
      return Status(ErrorCode::InvalidArgument, "fold " + std::to_string(f.id) + " names an unknown patch");
    if (ia->second == ib->second || !(detail::length(detail::sub(f.b, f.a)) > m->tol)) continue;
    if (!std::isfinite(f.a.x + f.a.u + f.b.x + f.b.u)) continue;
    addLine(m->lines, ia->second, ib->second, f, k, m->tol);
  }
  for (size_t l = 0; l < m->lines.size(); ++l) {
    m->linesOf[m->lines[l].a].push_back(l);
    m->linesOf[m->lines[l].b].push_back(l);
  }
  const auto other = [&](size_t l, size_t p) { return m->lines[l].a == p ? m->lines[l].b : m->lines[l].a; };
  const auto alongX = [&](const Line& l) {
    return std::fabs(l.q.u - l.p.u) <= m->tol;
  };

  std::vector<bool> placed(n, false);
  placed[m->back] = placed[m->floor] = true;
  m->kinds[m->back] = m->kinds[m->floor] = PoseStep::Held;
  if (creasePattern) {
    // V/H planes from the fold rows, outwards from B = V(0) along folds parallel to x.
    m->plan.patches[m->back].frame = parallelFrame({Orientation::V, 0});
    m->plan.patches[m->floor].frame = parallelFrame({Orientation::H, 0});
    std::vector<std::optional<ParallelPlane>> plane(n);
    plane[m->back] = ParallelPlane{Orientation::V, 0};
    plane[m->floor] = ParallelPlane{Orientation::H, 0};
    std::vector<size_t> queue{m->back, m->floor};
    for (size_t k = 0; k < queue.size(); ++k) {
      const size_t p = queue[k];
      for (size_t l : m->linesOf[p]) {
        const size_t q = other(l, p);
        if (plane[q] || !alongX(m->lines[l])) continue;
        const double row = m->lines[l].p.u;
        plane[q] = plane[p]->orientation == Orientation::V ? ParallelPlane{Orientation::H, row + plane[p]->offsetMm}
                                                           : ParallelPlane{Orientation::V, plane[p]->offsetMm - row};
        m->plan.patches[q].frame = parallelFrame(*plane[q]);
        queue.push_back(q);
      }
    }
    for (size_t i = 0; i < n; ++i)
      if (plane[i] && !placed[i]) m->planes[i] = plane[i], m->kinds[i] = PoseStep::Parallel, placed[i] = true;
  } else {
    for (size_t i = 0; i < n; ++i) m->planes[i] = parallelPlaneOf(plan.patches[i].frame, m->tol);
    m->allParallel = std::all_of(m->planes.begin(), m->planes.end(), [](const auto& p) { return p.has_value(); });
    if (m->allParallel) {
      for (size_t i = 0; i < n; ++i)
        if (!placed[i]) m->kinds[i] = PoseStep::Parallel, placed[i] = true;
      return m;
    }
    // The parallel part: V/H patches joined to B and F along x through V/H patches.
    std::vector<size_t> queue{m->back, m->floor};
    for (size_t k = 0; k < queue.size(); ++k)
      for (size_t l : m->linesOf[queue[k]]) {
        const size_t q = other(l, queue[k]);
        if (placed[q] || !m->planes[q] || !alongX(m->lines[l])) continue;
        placed[q] = true;
        m->kinds[q] = PoseStep::Parallel;
        queue.push_back(q);
      }
  }

  // Distinct hinge lines of p to placed patches.
  const auto linesToPlaced = [&](size_t p) {
    std::vector<size_t> out;
    for (size_t l : m->linesOf[p]) {
      if (!placed[other(l, p)]) continue;
      if (std::none_of(out.begin(), out.end(), [&](size_t e) { return sameLine(m->lines[e], m->lines[l], m->tol); }))
        out.push_back(l);
    }
    return out;
  };
  for (bool grew = true; grew;) {
    grew = false;
    for (size_t p = 0; p < n && !grew; ++p) {
      if (placed[p]) continue;
      const auto to = linesToPlaced(p);
      if (to.size() < 2) continue;
      Step s;
      s.kind = PoseStep::Fit;
      s.p = p;
      for (size_t l : m->linesOf[p])
        if (placed[other(l, p)]) s.lines.push_back(l);
      m->steps.push_back(s);
      m->kinds[p] = PoseStep::Fit;
      placed[p] = grew = true;
    }
    for (size_t p = 0; p < n && !grew; ++p) {
      if (placed[p]) continue;
      const auto toP = linesToPlaced(p);
      if (toP.size() != 1) continue;
      for (size_t l3 : m->linesOf[p]) {
        const size_t q = other(l3, p);
        if (placed[q] || q < p) continue;
        const auto toQ = linesToPlaced(q);
        if (toQ.size() != 1) continue;
        size_t between = 0;
        for (size_t l : m->linesOf[p])
          if (other(l, p) == q && !sameLine(m->lines[l], m->lines[l3], m->tol)) ++between;
        if (between > 0) continue;  // two lines between p and q: neither step applies
        const Line &a = m->lines[toP[0]], &b = m->lines[toQ[0]], &c = m->lines[l3];
        Step s;
        s.p = p, s.q = q, s.l1 = toP[0], s.l2 = toQ[0], s.l3 = l3;
        s.k1 = other(toP[0], p), s.k2 = other(toQ[0], q);
        const double eps = 1e-9;
        if (std::fabs(detail::cross(a.dir, c.dir)) <= eps && std::fabs(detail::cross(b.dir, c.dir)) <= eps) {
          s.kind = PoseStep::ParallelPair;
        } else {
          const double den = detail::cross(a.dir, c.dir);
          if (std::fabs(den) <= eps) continue;
          const double t = detail::cross(detail::sub(c.p, a.p), c.dir) / den;
          s.o = detail::addScaled(a.p, a.dir, t);
          if (std::fabs(detail::cross(b.dir, detail::sub(s.o, b.p))) > m->tol) continue;
          // The common point must not lie inside a hinge, where the rays would be ill-defined.
          bool inside = false;
          for (const Line* l : {&a, &b, &c})
            inside = inside || detail::pointSegmentDistance(s.o, l->p, l->q) + m->tol <
                                   std::min(detail::length(detail::sub(s.o, l->p)), detail::length(detail::sub(s.o, l->q)));
          if (inside) continue;
          s.kind = PoseStep::ConcurrentPair;
        }
        m->steps.push_back(s);
        m->kinds[p] = m->kinds[q] = s.kind;
        placed[p] = placed[q] = grew = true;
        break;
      }
    }
  }
  for (size_t i = 0; i < n; ++i)
    if (!placed[i]) m->solved.push_back(i);

  // The branches of the 90-degree configuration.
  std::vector<PlaneFrame> frames;
  for (const Patch& p : m->plan.patches) frames.push_back(p.frame);
  for (Step& s : m->steps) {
    if (s.kind == PoseStep::Fit) {
      if (!creasePattern) continue;
      std::vector<PlanPoint> from;
      std::vector<Point3> to;
      for (size_t l : s.lines)
        for (PlanPoint e : {m->lines[l].p, m->lines[l].q}) from.push_back(e), to.push_back(frames[other(l, s.p)].map(e));
      double worst = 0;
      frames[s.p] = kabsch(from, to, worst);
      continue;
    }
    if (creasePattern) {
      s.sign = m->signByAssignment(s, frames);
    } else {
      // The branch whose solution is nearer the stored frames of the pair.
      double best = HUGE_VAL;
      for (double sign : {1.0, -1.0}) {
        std::vector<PlaneFrame> trial = frames;
        if (!m->solvePair(s, 90, trial, sign).empty()) continue;
        const double d = detail::distance3(trial[s.p].map(m->lines[s.l3].q), frames[s.p].map(m->lines[s.l3].q)) +
                         detail::distance3(trial[s.p].map(m->lines[s.l3].p), frames[s.p].map(m->lines[s.l3].p));
        if (d < best) best = d, s.sign = sign;
      }
    }
    m->solvePair(s, 90, frames, s.sign);
  }
  if (creasePattern)
    for (size_t i = 0; i < n; ++i) m->plan.patches[i].frame = frames[i];
  m->multiplier.assign(m->lines.size(), std::nan(""));
  m->lineFold.assign(m->lines.size(), 0);
  for (size_t l = 0; l < m->lines.size(); ++l)
    for (size_t k : m->lines[l].folds)
      if (m->sides.known[k]) {
        m->lineFold[l] = k;
        m->multiplier[l] = std::tan(m->lineAngle(l, frames) / 2);
        break;
      }
  return m;
}

}  // namespace

double PlanMotion::Impl::signByAssignment(const Step& s, std::vector<PlaneFrame> frames) const {
  for (double sign : {1.0, -1.0}) {
    std::vector<PlaneFrame> trial = frames;
    if (!solvePair(s, 90, trial, sign).empty()) continue;
    bool agrees = true;
    for (size_t l : {s.l1, s.l2, s.l3})
      for (size_t k : lines[l].folds) {
        if (!sides.known[k]) continue;
        const Fold& f = plan.folds[k];
        const size_t ia = size_t(plan.findPatch(f.patchA) - plan.patches.data());
        const size_t ib = size_t(plan.findPatch(f.patchB) - plan.patches.data());
        const double rho = sides.leftIsA[k] ? detail::foldAngleDeg(f.a, f.b, trial[ia], trial[ib])
                                            : detail::foldAngleDeg(f.a, f.b, trial[ib], trial[ia]);
        agrees = agrees && (f.kind == FoldKind::Valley ? rho > 0 : rho < 0);
      }
    if (agrees) return sign;
  }
  return 1;
}

std::string PlanMotion::Impl::solvePair(const Step& s, double angleDeg, std::vector<PlaneFrame>& frames, double sign) const {
  const std::string where = " at " + detail::mm(angleDeg) + " deg";
  const Line &l1 = lines[s.l1], &l2 = lines[s.l2], &l3 = lines[s.l3];
  const PlaneFrame &f1 = frames[s.k1], &f2 = frames[s.k2];
  if (s.kind == PoseStep::ConcurrentPair) {
    const Point3 o3 = f1.map(s.o);
    if (detail::distance3(o3, f2.map(s.o)) > tol)
      return patchName(plan, s.p) + " and " + patchName(plan, s.q) + " cannot meet: their hinges' common point is split" + where;
    const PlanPoint d1 = rayFrom(s.o, l1), d2 = rayFrom(s.o, l2), d3 = rayFrom(s.o, l3);
    const Point3 e1 = linear(f1, d1), e2 = linear(f2, d2);
    const double ca = detail::dot(d1, d3), cb = detail::dot(d2, d3);
    const double g = dot3(e1, e2);
    const Point3 normal = cross3(e2, e1);
    const double sinG = norm3(normal);
    if (sinG < 1e-12) return patchName(plan, s.p) + " and " + patchName(plan, s.q) + " have parallel base hinges" + where;
    const double den = 1 - g * g;
    const double P = (ca - g * cb) / den, Q = (cb - g * ca) / den;
    const double s2 = 1 - P * P - Q * Q - 2 * P * Q * g;
    const double reach = std::max({detail::length(detail::sub(l3.p, s.o)), detail::length(detail::sub(l3.q, s.o)), 1.0});
    if (s2 < -(tol / reach) * (tol / reach))
      return patchName(plan, s.p) + " and " + patchName(plan, s.q) + " lock: their ridge cannot reach both hinges" + where;
    const Point3 r = add3(add3(scale3(e1, P), scale3(e2, Q)), scale3(normal, sign * std::sqrt(std::max(0.0, s2)) / sinG));
    frames[s.p] = frameFromDirections(s.o, d1, d3, o3, e1, r);
    frames[s.q] = frameFromDirections(s.o, d2, d3, o3, e2, r);
    return {};
  }
  // ParallelPair: circle intersection in the cross-section normal to the hinges.
  const PlanPoint dir = l1.dir, nrm{-dir.u, dir.x};
  const double off1 = detail::dot(nrm, l1.p), off2 = detail::dot(nrm, l2.p), off3 = detail::dot(nrm, l3.p);
  const double a = std::fabs(off3 - off1), b = std::fabs(off3 - off2);
  const PlanPoint a1 = l1.p, a2 = detail::addScaled(a1, nrm, off2 - off1);
  const PlanPoint np = detail::addScaled({0, 0}, nrm, off3 > off1 ? 1 : -1), nq = detail::addScaled({0, 0}, nrm, off3 > off2 ? 1 : -1);
  const Point3 D = linear(f1, dir);
  const Point3 A1 = f1.map(a1), A2 = f2.map(a2);
  const Point3 delta = sub3(A2, A1);
  if (norm3(cross3(D, linear(f2, dir))) > tol / std::max(detail::length(detail::sub(l2.q, l2.p)), 1.0) ||
      dot3(D, linear(f2, dir)) < 0 || std::fabs(dot3(delta, D)) > tol)
    return patchName(plan, s.p) + " and " + patchName(plan, s.q) + " cannot meet: their base hinges are not parallel" + where;
  const Point3 along = scale3(D, dot3(delta, D));
  const Point3 c = sub3(delta, along);  // from A1 to L2's line, normal to D
  const double d = norm3(c);
  if (d < 1e-12 || d > a + b + tol || d < std::fabs(a - b) - tol)
    return patchName(plan, s.p) + " and " + patchName(plan, s.q) + " lock: their common hinge cannot reach both bases" + where;
  const double x = (a * a - b * b + d * d) / (2 * d);
  const double h = std::sqrt(std::max(0.0, a * a - x * x));
  const Point3 cu = scale3(c, 1 / d), perp = cross3(D, cu);
  const Point3 X = add3(A1, add3(scale3(cu, x), scale3(perp, sign * h)));
  const Point3 wp = scale3(sub3(X, A1), 1 / a), wq = scale3(sub3(X, add3(A1, c)), 1 / b);
  frames[s.p] = frameFromDirections(a1, dir, np, A1, D, wp);
  frames[s.q] = frameFromDirections(a2, dir, nq, A2, D, wq);
  return {};
}

double PlanMotion::Impl::lineAngle(size_t l, const std::vector<PlaneFrame>& frames) const {
  const Fold& f = plan.folds[lineFold[l]];
  const size_t ia = size_t(plan.findPatch(f.patchA) - plan.patches.data());
  const size_t ib = size_t(plan.findPatch(f.patchB) - plan.patches.data());
  const bool aLeft = sides.leftIsA[lineFold[l]];
  return detail::foldAngleDeg(f.a, f.b, frames[aLeft ? ia : ib], frames[aLeft ? ib : ia]) * kPi / 180;
}

std::string PlanMotion::Impl::newton(double angleDeg, std::vector<PlaneFrame>& frames) const {
  if (solved.empty()) return {};
  std::map<size_t, Eigen::Index> column;
  for (size_t k = 0; k < solved.size(); ++k) column[solved[k]] = Eigen::Index(6 * k);
  std::vector<size_t> used, soft;
  for (size_t l = 0; l < lines.size(); ++l)
    if (column.count(lines[l].a) || column.count(lines[l].b)) {
      used.push_back(l);
      if (std::isfinite(multiplier[l])) soft.push_back(l);
    }
  const double scale = std::max({plan.backHeightMm, plan.floorDepthMm, 1.0});
  // Where the patches can still move, the hinges alone do not say where they go; the
  // fold-angle multiplier law (v-folds spec 2.6: tan(rho / 2) / tan(rho_0 / 2) constant, exact for
  // the designs of parallel and isogram structures) is the predictor, a weak pull towards
  // the design's own motion. The second phase then meets the hinges exactly, the minimum-norm
  // correction from there.
  const double halfOpen = std::tan((180 - angleDeg) * kPi / 360);
  const double softWeight = 1e-2 * scale;
  const auto rotate = [&](size_t body, const Eigen::Vector3d& w, const Eigen::Vector3d& t, std::vector<PlaneFrame>& f) {
    const double angle = w.norm();
    const Eigen::Matrix3d rot = angle > 0 ? Eigen::AngleAxisd(angle, w / angle).toRotationMatrix() : Eigen::Matrix3d::Identity();
    f[body] = moved(f[body], rot, t);
  };
  double worst = HUGE_VAL;
  for (int phase = soft.empty() ? 1 : 0; phase < 2; ++phase) {
    const int iterations = phase == 0 ? 8 : 30;
    const Eigen::Index rows = Eigen::Index(6 * used.size() + (phase == 0 ? soft.size() : 0));
    for (int iteration = 0; iteration < iterations; ++iteration) {
      Eigen::MatrixXd j = Eigen::MatrixXd::Zero(std::max<Eigen::Index>(rows, 1), Eigen::Index(6 * solved.size()));
      Eigen::VectorXd r = Eigen::VectorXd::Zero(std::max<Eigen::Index>(rows, 1));
      worst = 0;
      Eigen::Index row = 0;
      for (size_t l : used) {
        for (PlanPoint e : {lines[l].p, lines[l].q}) {
          const Point3 xa = frames[lines[l].a].map(e), xb = frames[lines[l].b].map(e);
          const Point3 res = sub3(xa, xb);
          r.segment<3>(row) = eig(res);
          worst = std::max(worst, norm3(res));
          for (const auto& [body, x, sign] : {std::tuple{lines[l].a, xa, 1.0}, std::tuple{lines[l].b, xb, -1.0}}) {
            const auto c = column.find(body);
            if (c == column.end()) continue;
            // d(x)/d(omega) = -[x]_x, d(x)/d(t) = I
            Eigen::Matrix3d skew;
            skew << 0, -x.z, x.y, x.z, 0, -x.x, -x.y, x.x, 0;
            j.block<3, 3>(row, c->second) = -sign * skew;
            j.block<3, 3>(row, c->second + 3) = sign * Eigen::Matrix3d::Identity();
          }
          row += 3;
        }
      }
      if (phase == 1 && worst <= 1e-10 * scale) return {};
      if (phase == 0)
        for (size_t l : soft) {
          const double rho = lineAngle(l, frames);
          r(row) = softWeight * std::remainder(rho - 2 * std::atan(multiplier[l] * halfOpen), 2 * kPi);
          for (size_t body : {lines[l].a, lines[l].b}) {
            const auto c = column.find(body);
            if (c == column.end()) continue;
            // A fold angle depends on the patches' orientations only: the rotation columns.
            constexpr double h = 1e-7;
            for (int k = 0; k < 3; ++k) {
              std::vector<PlaneFrame> f = frames;
              Eigen::Vector3d w = Eigen::Vector3d::Zero();
              w(k) = h;
              rotate(body, w, Eigen::Vector3d::Zero(), f);
              j(row, c->second + k) += softWeight * (lineAngle(l, f) - rho) / h;
            }
          }
          ++row;
        }
      // The minimum-norm step: where the patches can still move, stay nearest the last solution.
      const Eigen::VectorXd step = j.completeOrthogonalDecomposition().solve(-r);
      for (size_t k = 0; k < solved.size(); ++k)
        rotate(solved[k], step.segment<3>(Eigen::Index(6 * k)), step.segment<3>(Eigen::Index(6 * k + 3)), frames);
    }
  }
  return worst <= tol ? std::string() : "the continuation does not converge (hinges " + detail::mm(worst) + " mm apart)";
}

std::string PlanMotion::Impl::evaluate(double angleDeg, std::vector<PlaneFrame>& frames) const {
  const double a = angleDeg;
  frames[back] = plan.patches[back].frame;
  frames[floor] = moved(plan.patches[floor].frame, floorRotation(a), Eigen::Vector3d::Zero());
  for (size_t i = 0; i < plan.patches.size(); ++i)
    if (kinds[i] == PoseStep::Parallel) frames[i] = parallelPose(plan.patches[i], *planes[i], a).frame;
  for (const Step& s : steps) {
    if (s.kind == PoseStep::Fit) {
      std::vector<PlanPoint> from;
      std::vector<Point3> to;
      for (size_t l : s.lines) {
        const size_t k = lines[l].a == s.p ? lines[l].b : lines[l].a;
        for (PlanPoint e : {lines[l].p, lines[l].q}) from.push_back(e), to.push_back(frames[k].map(e));
      }
      double worst = 0;
      frames[s.p] = kabsch(from, to, worst);
      if (worst > tol)
        return patchName(plan, s.p) + " locks: its hinges are " + detail::mm(worst) + " mm from where they must be at " +
               detail::mm(angleDeg) + " deg";
      continue;
    }
    const std::string failed = solvePair(s, a, frames, s.sign);
    if (!failed.empty()) return failed;
  }
  const std::string failed = newton(a, frames);
  if (!failed.empty()) return patchName(plan, solved[0]) + ": " + failed + " at " + detail::mm(angleDeg) + " deg";
  return {};
}

PlanPose PlanMotion::Impl::poseOf(double angleDeg, const std::vector<PlaneFrame>& frames) const {
  PlanPose pose;
  pose.angleDeg = angleDeg;
  for (size_t i = 0; i < plan.patches.size(); ++i) {
    if (allParallel) {
      pose.patches.push_back(parallelPose(plan.patches[i], *planes[i], angleDeg));
      continue;
    }
    PatchPose p;
    p.patchId = plan.patches[i].id;
    p.frame = frames[i];
    p.fromOpen = motionBetween(plan.patches[i].frame, frames[i]);
    pose.patches.push_back(p);
  }
  return pose;
}

Result<std::vector<PlanPose>> PlanMotion::posesAt(const std::vector<double>& anglesDeg) const {
  for (double a : anglesDeg)
    if (!std::isfinite(a) || a < 0 || a > 180)
      return Status(ErrorCode::InvalidArgument, "opening angle " + std::to_string(a) + " deg is outside [0, 180]");
  const Impl& m = *impl_;
  std::vector<PlanPose> out(anglesDeg.size());
  std::vector<PlaneFrame> start;
  for (const Patch& p : m.plan.patches) start.push_back(p.frame);
  if (m.allParallel) {
    for (size_t k = 0; k < anglesDeg.size(); ++k) out[k] = m.poseOf(anglesDeg[k], start);
    return out;
  }
  // Walk from 90 degrees down through the smaller angles, then up through the larger ones.
  std::vector<size_t> order(anglesDeg.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return anglesDeg[a] < anglesDeg[b]; });
  std::vector<size_t> down, up;
  for (size_t k : order) (anglesDeg[k] < 90 ? down : up).push_back(k);
  std::reverse(down.begin(), down.end());
  for (const std::vector<size_t>* walk : {&down, &up}) {
    std::vector<PlaneFrame> frames = start;
    double at = 90;
    for (size_t k : *walk) {
      const double wanted = anglesDeg[k];
      const double target = std::clamp(wanted, kEdgeDeg, 180 - kEdgeDeg);
      if (m.solved.empty()) {
        const std::string failed = m.evaluate(target, frames);
        if (!failed.empty()) return Status(ErrorCode::SolveFailed, "no configuration: " + failed);
      } else {
        if (at == 90) {
          const std::string failed = m.evaluate(90, frames);
          if (!failed.empty()) return Status(ErrorCode::SolveFailed, "no configuration: " + failed);
        }
        double step = kMaxStepDeg;
        while (at != target) {
          const double next = target < at ? std::max(target, at - step) : std::min(target, at + step);
          std::vector<PlaneFrame> trial = frames;
          const std::string failed = m.evaluate(next, trial);
          if (failed.empty()) {
            frames = std::move(trial);
            at = next;
            step = std::min(kMaxStepDeg, step * 2);
          } else if ((step /= 2) < kMinStepDeg) {
            return Status(ErrorCode::SolveFailed, "no configuration: " + failed);
          }
        }
      }
      if (wanted == target) {
        out[k] = m.poseOf(wanted, frames);
        continue;
      }
      // Extrapolated to the flat state through target and two more angles on the same side
      // (quadratic: ~1e-8 mm).
      const double step = target < 90 ? kEdgeDeg : -kEdgeDeg;
      std::vector<PlaneFrame> f1 = frames, f2;
      std::string failed = m.evaluate(target + step, f1);
      f2 = f1;
      if (failed.empty()) failed = m.evaluate(target + 2 * step, f2);
      if (!failed.empty()) return Status(ErrorCode::SolveFailed, "no configuration: " + failed);
      const double x = (wanted - target) / step;  // nodes at 0, 1, 2
      const double w0 = (x - 1) * (x - 2) / 2, w1 = -x * (x - 2), w2 = x * (x - 1) / 2;
      std::vector<PlaneFrame> edge = frames;
      const auto mix = [&](Point3 a, Point3 b, Point3 c) { return add3(add3(scale3(a, w0), scale3(b, w1)), scale3(c, w2)); };
      for (size_t i = 0; i < edge.size(); ++i)
        edge[i] = {mix(frames[i].originMm, f1[i].originMm, f2[i].originMm), mix(frames[i].xAxis, f1[i].xAxis, f2[i].xAxis),
                   mix(frames[i].uAxis, f1[i].uAxis, f2[i].uAxis)};
      out[k] = m.poseOf(wanted, edge);
    }
  }
  return out;
}

Result<PlanPose> PlanMotion::poseAt(double angleDeg) const {
  auto poses = posesAt({angleDeg});
  if (!poses.isOk()) return poses.status();
  return std::move(poses.value()[0]);
}

const std::vector<PoseStep>& PlanMotion::steps() const { return impl_->kinds; }

bool PlanMotion::isParallel() const {
  return std::all_of(impl_->kinds.begin(), impl_->kinds.end(),
                     [](PoseStep s) { return s == PoseStep::Held || s == PoseStep::Parallel; });
}

Result<PlanMotion> planMotion(const Plan& plan, const MotionOptions& options) {
  auto built = buildMotion(plan, options, false);
  if (!built.isOk()) return built.status();
  return PlanMotion(built.value());
}

Result<PlanPose> poseAt(const Plan& plan, double angleDeg) {
  if (!std::isfinite(angleDeg) || angleDeg < 0 || angleDeg > 180)
    return Status(ErrorCode::InvalidArgument,
                  "opening angle " + std::to_string(angleDeg) + " deg is outside [0, 180]");
  auto motion = planMotion(plan);
  if (!motion.isOk()) return motion.status();
  return motion.value().poseAt(angleDeg);
}

Result<Point3> pointAt(const Plan& plan, int32_t patchId, PlanPoint p, double angleDeg) {
  auto pose = poseAt(plan, angleDeg);
  if (!pose.isOk()) return pose.status();
  for (const PatchPose& patchPose : pose.value().patches)
    if (patchPose.patchId == patchId) return patchPose.frame.map(p);
  return Status(ErrorCode::InvalidArgument, "no patch with id " + std::to_string(patchId));
}

Result<double> foldAngleDeg(const Plan& plan, const PlanPose& pose, size_t foldIndex) {
  if (foldIndex >= plan.folds.size() || pose.patches.size() != plan.patches.size())
    return Status(ErrorCode::InvalidArgument, "fold index " + std::to_string(foldIndex) + " is not a fold of this plan and pose");
  const Fold& f = plan.folds[foldIndex];
  const Patch* a = plan.findPatch(f.patchA);
  const Patch* b = plan.findPatch(f.patchB);
  if (!a || !b || a == b) return Status(ErrorCode::InvalidArgument, "fold " + std::to_string(f.id) + " does not join two patches");
  Plan one;
  one.patches = {*a, *b};
  one.folds = {f};
  const detail::FoldSides sides = detail::foldSides(one);
  if (!sides.known[0])
    return Status(ErrorCode::InvalidArgument, "fold " + std::to_string(f.id) + " does not have its two patches on its two sides");
  const PlaneFrame& fa = pose.patches[size_t(a - plan.patches.data())].frame;
  const PlaneFrame& fb = pose.patches[size_t(b - plan.patches.data())].frame;
  return sides.leftIsA[0] ? detail::foldAngleDeg(f.a, f.b, fa, fb) : detail::foldAngleDeg(f.a, f.b, fb, fa);
}

Result<Plan> placeCreasePattern(const Plan& plan, const MotionOptions& options) {
  auto built = buildMotion(plan, options, true);
  if (!built.isOk()) return built.status();
  const auto& m = *built.value();
  if (!m.solved.empty())
    return Status(ErrorCode::UnsupportedFeature,
                  patchName(plan, m.solved[0]) +
                      " is neither on the parallel part nor placed by a fit or a two-patch structure: only a folded form can say "
                      "where it stands");
  return m.plan;
}

}  // namespace popcard
