#include "popcard/plan.h"

#include <cmath>
#include <string>


namespace popcard {

namespace {

Point3 add(Point3 a, Point3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Point3 scale(Point3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double distance(Point3 a, Point3 b) { return std::hypot(a.x - b.x, a.y - b.y, a.z - b.z); }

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

}  // namespace popcard
