#include "popcard/plan.h"

#include <cmath>
#include <string>

#include "numbers.h"

namespace popcard {

namespace {

Point3 add(Point3 a, Point3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Point3 scale(Point3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double distance(Point3 a, Point3 b) { return std::hypot(a.x - b.x, a.y - b.y, a.z - b.z); }

// The opening motion of spec 1.2, M(x, y, z) = (x, y + z cos, z sin); linear, so it maps a
// frame's origin and axes directly.
struct OpeningMap {
  double c, s;
  Point3 operator()(Point3 p) const { return {p.x, p.y + p.z * c, p.z * s}; }
};

}  // namespace

Point3 PlaneFrame::map(PlanPoint p) const {
  return add(originMm, add(scale(xAxis, p.x), scale(uAxis, p.u)));
}

Point3 PlaneFrame::printedNormal() const {
  return {xAxis.y * uAxis.z - xAxis.z * uAxis.y, xAxis.z * uAxis.x - xAxis.x * uAxis.z,
          xAxis.x * uAxis.y - xAxis.y * uAxis.x};
}

PlaneFrame parallelFrame(ParallelPlane plane) {
  const double o = plane.offsetMm;
  if (plane.orientation == Orientation::V) return {{0, o, o}, {1, 0, 0}, {0, 1, 0}};
  return {{0, o, o}, {1, 0, 0}, {0, 0, -1}};
}

std::optional<ParallelPlane> parallelPlaneOf(const PlaneFrame& frame, double toleranceMm) {
  // Both candidate frames put plan (0,0) at (0, o, o); the u axis tells V from H.
  const double o = frame.originMm.y;
  for (Orientation orientation : {Orientation::V, Orientation::H}) {
    const PlaneFrame ideal = parallelFrame({orientation, o});
    const double axisTolerance = toleranceMm / 1000;
    if (distance(frame.originMm, ideal.originMm) <= toleranceMm &&
        distance(frame.xAxis, ideal.xAxis) <= axisTolerance &&
        distance(frame.uAxis, ideal.uAxis) <= axisTolerance)
      return ParallelPlane{orientation, o};
  }
  return std::nullopt;
}

const Patch* Plan::findPatch(int32_t id) const {
  for (const Patch& patch : patches)
    if (patch.id == id) return &patch;
  return nullptr;
}

PlanRing sheetRectangle(double widthMm, double backHeightMm, double floorDepthMm) {
  return {{0, -floorDepthMm}, {widthMm, -floorDepthMm}, {widthMm, backHeightMm}, {0, backHeightMm}};
}

double ringAreaMm2(const PlanRing& ring) {
  double twice = 0;
  for (size_t i = 0; i < ring.size(); ++i) {
    const PlanPoint& p = ring[i];
    const PlanPoint& q = ring[(i + 1) % ring.size()];
    twice += p.x * q.u - q.x * p.u;
  }
  return twice / 2;
}

double polygonAreaMm2(const PlanPolygon& polygon) {
  double area = std::fabs(ringAreaMm2(polygon.outer));
  for (const PlanRing& hole : polygon.holes) area -= std::fabs(ringAreaMm2(hole));
  return area;
}

Point3 RigidMotion::apply(Point3 p) const {
  return {rotation[0][0] * p.x + rotation[0][1] * p.y + rotation[0][2] * p.z + translationMm.x,
          rotation[1][0] * p.x + rotation[1][1] * p.y + rotation[1][2] * p.z + translationMm.y,
          rotation[2][0] * p.x + rotation[2][1] * p.y + rotation[2][2] * p.z + translationMm.z};
}

Result<PlanPose> poseAt(const Plan& plan, double angleDeg) {
  if (!std::isfinite(angleDeg) || angleDeg < 0 || angleDeg > 180)
    return Status(ErrorCode::InvalidArgument,
                  "opening angle " + std::to_string(angleDeg) + " deg is outside [0, 180]");
  const double theta = angleDeg * kPi / 180;
  const OpeningMap open{std::cos(theta), std::sin(theta)};
  PlanPose pose;
  pose.angleDeg = angleDeg;
  pose.patches.reserve(plan.patches.size());
  for (const Patch& patch : plan.patches) {
    const auto plane = parallelPlaneOf(patch.frame);
    if (!plane)
      return Status(ErrorCode::UnsupportedFeature,
                    "patch " + std::to_string(patch.id) +
                        " is not on a V or H plane; the parallel opening motion is not rigid on it");
    // Use the exact parallel frame so that rounding in a stored frame cannot bend the motion.
    const PlaneFrame open90 = parallelFrame(*plane);
    PatchPose patchPose;
    patchPose.patchId = patch.id;
    patchPose.frame = {open(open90.originMm), open(open90.xAxis), open(open90.uAxis)};
    // The motion is translation for V; for H a rotation about x by (theta - 90 deg), sending the
    // floor direction (0,0,1) to (0, cos, sin), plus a translation.
    RigidMotion& motion = patchPose.fromOpen;
    if (plane->orientation == Orientation::H) {
      // Rotation R with R (0,0,1) = (0, c, s) and R (0,1,0) = (0, s, -c): a proper rotation.
      motion.rotation[1][1] = open.s;
      motion.rotation[1][2] = open.c;
      motion.rotation[2][1] = -open.c;
      motion.rotation[2][2] = open.s;
    }
    // translation = M(origin) - R(origin), since the origin is a point of the patch.
    const Point3 moved = open(open90.originMm);
    const Point3 rotated = motion.apply(open90.originMm);  // translation still zero here
    motion.translationMm = {moved.x - rotated.x, moved.y - rotated.y, moved.z - rotated.z};
    pose.patches.push_back(patchPose);
  }
  return pose;
}

Result<Point3> pointAt(const Plan& plan, int32_t patchId, PlanPoint p, double angleDeg) {
  auto pose = poseAt(plan, angleDeg);
  if (!pose.isOk()) return pose.status();
  for (const PatchPose& patchPose : pose.value().patches)
    if (patchPose.patchId == patchId) return patchPose.frame.map(p);
  return Status(ErrorCode::InvalidArgument, "no patch with id " + std::to_string(patchId));
}

}  // namespace popcard
