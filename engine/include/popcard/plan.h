// The OA plan: the flat sheet as output data (spec 2.1, 3.11), and the pose types of its motion
// while the card opens (motion.h).
//
// Plan coordinates are mm: x along the central fold (0..widthMm), u = height - depth, so the back
// half is u > 0, the floor half u < 0 and the central fold u = 0 (spec 1.3). 3D coordinates are
// the card frame at 90 degrees, mm: x along the fold, y height up the back, z depth out along
// the floor.
//
// The types do not assume parallel OA: a patch's plane is a general frame and a fold is a
// segment in any direction, so non-parallel (v-fold) designs fit the same data. Parallel OA is
// the special case of V frames (plane z = d) and H frames (plane y = h) with folds along x; the
// helpers below build and recognise it, and only the parallel checks and builders rely on it.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "popcard/status.h"

namespace popcard {

/// A point of the flat plan, mm.
struct PlanPoint {
  double x = 0;  ///< along the central fold
  double u = 0;  ///< height minus depth
};

/// A point or direction in 3D, mm (card frame).
struct Point3 {
  double x = 0, y = 0, z = 0;
};

/// A closed ring of plan points; the last point connects back to the first (not repeated).
using PlanRing = std::vector<PlanPoint>;

/// A plan region: one outer ring with holes. Outer rings run counter-clockwise (positive area)
/// and holes clockwise, so the region is on the left of every directed edge.
struct PlanPolygon {
  PlanRing outer;
  std::vector<PlanRing> holes;
};

/// Where a patch's paper lies: the rigid map from plan coordinates to 3D,
/// P(x, u) = originMm + x * xAxis + u * uAxis, with xAxis and uAxis orthonormal.
/// The printed side of the paper faces xAxis x uAxis (the back's printed side faces +z).
struct PlaneFrame {
  Point3 originMm;            ///< 3D image of plan point (0, 0)
  Point3 xAxis{1, 0, 0};      ///< 3D image of the plan direction +x (unit)
  Point3 uAxis{0, 1, 0};      ///< 3D image of the plan direction +u (unit)

  Point3 map(PlanPoint p) const;     ///< 3D image of a plan point
  Point3 printedNormal() const;      ///< unit normal on the printed side
};

/// The two plane families of parallel OA (spec 1.1).
enum class Orientation : uint8_t {
  V,  ///< vertical, plane z = d, parallel to the back; offset = depth d
  H,  ///< horizontal, plane y = h, parallel to the floor; offset = height h
};

/// A parallel OA plane: orientation and offset (mm, >= 0 for a valid plan).
struct ParallelPlane {
  Orientation orientation = Orientation::V;
  double offsetMm = 0;
};

/// The frame of a parallel plane at 90 degrees, consistent with u = y - z (spec 1.3.3):
/// V(d) maps (x, u) to (x, u + d, d); H(h) maps (x, u) to (x, h, h - u).
PlaneFrame parallelFrame(ParallelPlane plane);

/// The parallel plane a frame is, when it is one within toleranceMm (origin within toleranceMm,
/// axes within toleranceMm / 1000 per mm, so a 1000 mm sheet stays within toleranceMm); nullopt
/// for any other frame, including a V/H plane whose plan embedding is not the one of spec 1.3
/// (e.g. shifted along x). Default 1e-3 mm, the checks' default tolerance.
std::optional<ParallelPlane> parallelPlaneOf(const PlaneFrame& frame, double toleranceMm = 1e-3);

enum class PatchRole : uint8_t {
  Back,       ///< B: the back half of the card (V, depth 0)
  Floor,      ///< F: the floor half (H, height 0)
  Structure,  ///< everything that pops up
};

/// A rigid piece of paper: a connected region of the sheet bounded by folds, cuts and the sheet
/// edge.
struct Patch {
  int32_t id = 0;  ///< unique within the plan; folds refer to patches by it
  PatchRole role = PatchRole::Structure;
  PlaneFrame frame;     ///< its plane at 90 degrees
  PlanPolygon polygon;  ///< its plan region, mm
};

/// Fold direction as seen from the printed side when the card stands open.
enum class FoldKind : uint8_t { Mountain, Valley };

/// A fold line: a straight plan segment on the common boundary of two patches.
struct Fold {
  int32_t id = 0;
  PlanPoint a, b;  ///< endpoints, mm; any direction
  int32_t patchA = 0, patchB = 0;  ///< the two patch ids (order carries no meaning)
  FoldKind kind = FoldKind::Valley;
};

/// A cut line: a plan polyline (two or more points), mm.
struct Cut {
  std::vector<PlanPoint> points;
};

/// The whole flat design. Every part of the sheet belongs to exactly one patch or hole.
struct Plan {
  double widthMm = 0;       ///< card width along the fold
  double backHeightMm = 0;  ///< H_B: the sheet spans u in [-floorDepthMm, backHeightMm]
  double floorDepthMm = 0;  ///< H_F
  PlanRing sheet;           ///< sheet outline, counter-clockwise (the rectangle for a card)
  std::vector<Patch> patches;
  std::vector<Fold> folds;
  std::vector<Cut> cuts;
  std::vector<PlanPolygon> holes;  ///< paper removed from the sheet

  /// The patch with this id, or nullptr.
  const Patch* findPatch(int32_t id) const;
};

/// The sheet rectangle [0, widthMm] x [-floorDepthMm, backHeightMm], counter-clockwise.
PlanRing sheetRectangle(double widthMm, double backHeightMm, double floorDepthMm);

/// Signed area of a ring, mm^2: positive counter-clockwise.
double ringAreaMm2(const PlanRing& ring);
/// Area of a polygon, mm^2: |outer| minus |holes|.
double polygonAreaMm2(const PlanPolygon& polygon);

/// A rigid motion of 3D space: p -> rotation * p + translationMm (rotation row-major).
struct RigidMotion {
  double rotation[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  Point3 translationMm;
  Point3 apply(Point3 p) const;
};

/// One patch at an opening angle.
struct PatchPose {
  int32_t patchId = 0;
  PlaneFrame frame;      ///< plan coordinates -> 3D at this angle
  RigidMotion fromOpen;  ///< moves the patch from its 90-degree place to this angle
};

/// Every patch at one opening angle, in the order of plan.patches.
struct PlanPose {
  double angleDeg = 90;
  std::vector<PatchPose> patches;
};

// poseAt, pointAt and the motion of any plan are in motion.h.


}  // namespace popcard
