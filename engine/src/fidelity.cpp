// Fidelity of a plan against the placed model (spec 5): 45-degree s maps of both, their volume
// and surface differences, and contour pixels of both in the front and 45-degree views matched
// by chamfer distance.
//
// The OA side is not rendered from a mesh: every patch polygon is scan-filled at cell centres
// (even-odd over its rings, half-open spans so a centre on a boundary shared by two patches
// goes to exactly one). In the 45-degree view this is exactly what a render of the standing OA
// shows, because a valid plan has one owner per plan point (spec 1.3, Lemma D1a); in the front
// view a V patch at depth d shows its plan polygon shifted up by d (y = u + d). A plan with any
// other patch is ray cast instead (fidelity_raster.h, v-folds spec 8).
#include "popcard/fidelity.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "contour_image.h"
#include "fidelity_raster.h"
#include "numbers.h"
#include "plan_geometry.h"
#include "popcard/maps.h"

namespace popcard {

namespace {

using detail::contourPixels;
using detail::View;

// Cell centres of a grid: x = (i + 0.5) pitch, v = vTop - (j + 0.5) pitch (v is u or y).
struct Grid {
  int columns = 0, rows = 0;
  double pitch = 0, vTop = 0;
  double centreX(int i) const { return (i + 0.5) * pitch; }
  double centreV(int j) const { return vTop - (j + 0.5) * pitch; }
};

std::string num(double v) { return std::to_string(v); }

Status checkRange(const char* name, double value, double lo, double hi) {
  if (std::isfinite(value) && value >= lo && value <= hi) return Status::ok();
  return Status(ErrorCode::InvalidArgument,
                std::string("FidelityOptions.") + name + " = " + num(value) + " is outside " + num(lo) + ".." + num(hi));
}

Status validateOptions(const Card& card, const FidelityOptions& o) {
  if (Status s = validateCard(card); !s.isOk()) return s;
  for (const Status& s : {checkRange("pitchMm", o.pitchMm, 0.05, 5),
                          checkRange("surfaceToleranceMm", o.surfaceToleranceMm, 0, 100),
                          checkRange("surfaceNormalDeg", o.surfaceNormalDeg, 0, 180),
                          checkRange("contourDepthJumpMm", o.contourDepthJumpMm, 0.01, 100),
                          checkRange("contourCreaseDeg", o.contourCreaseDeg, 0, 180),
                          checkRange("contourTolerancePixels", o.contourTolerancePixels, 0, 20),
                          checkRange("silhouetteDepthMm", o.silhouetteDepthMm, 0, 100)})
    if (!s.isOk()) return s;
  return Status::ok();
}

// Maps given as input: rendered at the options' pitch, for this card.
Status validateMaps(const Maps45& maps, const Card& card, const FidelityOptions& o) {
  if (maps.pitchMm != o.pitchMm)
    return Status(ErrorCode::InvalidArgument, "the maps were rendered at " + num(maps.pitchMm) +
                                                  " mm, not at FidelityOptions.pitchMm (" + num(o.pitchMm) + " mm)");
  if (Status s = checkMapsFitCard(maps, card); !s.isOk()) return s;
  return checkModelStandsOut(maps);
}

Status validate(const Plan& plan, const Card& card, const FidelityOptions& o) {
  if (Status s = validateOptions(card, o); !s.isOk()) return s;
  const double tolerance = o.pitchMm;
  if (!(std::fabs(plan.widthMm - card.widthMm) <= tolerance &&
        std::fabs(plan.backHeightMm - card.backHeightMm) <= tolerance &&
        std::fabs(plan.floorDepthMm - card.floorDepthMm) <= tolerance))
    return Status(ErrorCode::InvalidArgument,
                  "plan sheet " + num(plan.widthMm) + " x " + num(plan.backHeightMm) + " + " + num(plan.floorDepthMm) +
                      " mm differs from the card " + num(card.widthMm) + " x " + num(card.backHeightMm) + " + " +
                      num(card.floorDepthMm) + " mm");
  return Status::ok();
}

// Calls fill(cell index) for every grid cell whose centre lies in the polygon shifted by vShift
// along v (even-odd over all rings; spans are [x0, x1) and edges [v0, v1) so abutting polygons
// share no centre).
template <typename Fill>
void scanFill(const PlanPolygon& polygon, double vShift, const Grid& g, Fill&& fill) {
  double vMin = INFINITY, vMax = -INFINITY;
  for (const PlanPoint& p : polygon.outer) vMin = std::fmin(vMin, p.u + vShift), vMax = std::fmax(vMax, p.u + vShift);
  const int j0 = std::max(0, int(std::floor((g.vTop - vMax) / g.pitch - 0.5)));
  const int j1 = std::min(g.rows - 1, int(std::ceil((g.vTop - vMin) / g.pitch - 0.5)));
  if (j0 > j1) return;
  std::vector<std::vector<double>> crossings(size_t(j1 - j0 + 1));
  auto addRing = [&](const PlanRing& ring) {
    for (size_t k = 0; k < ring.size(); ++k) {
      const PlanPoint a = ring[k], b = ring[(k + 1) % ring.size()];
      const double va = a.u + vShift, vb = b.u + vShift;
      if (va == vb) continue;
      const double lo = std::fmin(va, vb), hi = std::fmax(va, vb);
      const int ja = std::max(j0, int(std::floor((g.vTop - hi) / g.pitch - 0.5)));
      const int jb = std::min(j1, int(std::ceil((g.vTop - lo) / g.pitch - 0.5)));
      for (int j = ja; j <= jb; ++j) {
        const double v = g.centreV(j);
        if (v >= lo && v < hi) crossings[size_t(j - j0)].push_back(a.x + (v - va) * (b.x - a.x) / (vb - va));
      }
    }
  };
  addRing(polygon.outer);
  for (const PlanRing& hole : polygon.holes) addRing(hole);
  for (int j = j0; j <= j1; ++j) {
    std::vector<double>& xs = crossings[size_t(j - j0)];
    std::sort(xs.begin(), xs.end());
    for (size_t k = 0; k + 1 < xs.size(); k += 2) {
      const int i0 = std::max(0, int(std::floor(xs[k] / g.pitch - 0.5)));
      const int i1 = std::min(g.columns - 1, int(std::ceil(xs[k + 1] / g.pitch - 0.5)));
      for (int i = i0; i <= i1; ++i) {
        const double x = g.centreX(i);
        if (x >= xs[k] && x < xs[k + 1]) fill(size_t(j) * size_t(g.columns) + size_t(i));
      }
    }
  }
}

// 100 * (1 - F1) with chamfer matching within radius r pixels.
double contourDifferencePercent(const std::vector<uint8_t>& model, const std::vector<uint8_t>& oa, int columns, int rows,
                                double radius) {
  const std::vector<std::pair<int, int>> offsets = detail::discOffsets(radius);
  auto matched = [&](const std::vector<uint8_t>& from, const std::vector<uint8_t>& to, size_t& total) {
    size_t hits = 0;
    total = 0;
    for (int j = 0; j < rows; ++j)
      for (int i = 0; i < columns; ++i) {
        if (!from[size_t(j) * size_t(columns) + size_t(i)]) continue;
        ++total;
        for (const auto& [di, dj] : offsets) {
          const int a = i + di, b = j + dj;
          if (a >= 0 && b >= 0 && a < columns && b < rows && to[size_t(b) * size_t(columns) + size_t(a)]) {
            ++hits;
            break;
          }
        }
      }
    return hits;
  };
  size_t modelTotal = 0, oaTotal = 0;
  const size_t recalled = matched(model, oa, modelTotal);
  const size_t precise = matched(oa, model, oaTotal);
  if (modelTotal == 0 && oaTotal == 0) return 0;
  if (modelTotal == 0 || oaTotal == 0) return 100;
  const double recall = double(recalled) / double(modelTotal), precision = double(precise) / double(oaTotal);
  const double f1 = recall + precision > 0 ? 2 * recall * precision / (recall + precision) : 0;
  return 100 * (1 - f1);
}

// Intersection over union of two silhouettes, counted cell by cell; 1 when both are empty.
class Overlap {
 public:
  void add(bool model, bool card) {
    both_ += model && card;
    either_ += model || card;
  }
  double agreement() const { return either_ == 0 ? 1.0 : double(both_) / double(either_); }

 private:
  size_t both_ = 0, either_ = 0;
};

// The 45-degree metrics: volume, surface, mean depth error and contours. The OA's image of each
// view lives only while its metric is computed, so a fine grid holds one at a time.
// The OA in the 45-degree view: s and the printed normal per cell. With V/H patches only
// (planes given) a cell shows the patch owning it in the plan, else the base; otherwise the
// patches are ray cast (v-folds spec 8).
Result<detail::OaImage> oaImage45(const Plan& plan, const std::vector<ParallelPlane>* planes, const Maps45& maps) {
  const size_t cells = size_t(maps.columns) * size_t(maps.rows);
  const Grid g45{maps.columns, maps.rows, maps.pitchMm, maps.uTopMm};
  detail::OaImage image{std::vector<double>(cells), std::vector<Point3>(cells)};
  const Point3 vertical{0, 0, 1}, horizontal{0, 1, 0};
  for (int j = 0; j < maps.rows; ++j) {
    const double u = maps.cellU(j);
    for (int i = 0; i < maps.columns; ++i) {
      const size_t c = size_t(j) * size_t(maps.columns) + size_t(i);
      image.depth[c] = maps.baseDepthMm(j);
      image.normal[c] = u > 0 ? vertical : horizontal;
    }
  }
  if (!planes) return detail::rasteriseCard(plan, maps.columns, maps.rows, maps.pitchMm, maps.uTopMm, true, std::move(image));
  for (size_t p = 0; p < plan.patches.size(); ++p) {
    const ParallelPlane plane = (*planes)[p];
    scanFill(plan.patches[p].polygon, 0, g45, [&](size_t c) {
      const bool isV = plane.orientation == Orientation::V;
      image.depth[c] = isV ? plane.offsetMm : plane.offsetMm - maps.cellU(int(c / size_t(maps.columns)));
      image.normal[c] = isV ? vertical : horizontal;
    });
  }
  return image;
}

Status measure45(const detail::OaImage& image, const Maps45& maps, const FidelityOptions& options,
                 const std::vector<uint8_t>& modelContour, FidelityReport& report) {
  const size_t cells = size_t(maps.columns) * size_t(maps.rows);
  const std::vector<double>& sOA = image.depth;

  double volumeDiff = 0, modelVolume = 0, depthErrorSum = 0;
  size_t surfaceMisses = 0;
  const double normalCos = std::cos(options.surfaceNormalDeg * kPi / 180);
  View oa45(maps.columns, maps.rows);
  Overlap silhouette;
  for (size_t c = 0; c < cells; ++c) {
    const int j = int(c / size_t(maps.columns));
    const double u = maps.cellU(j);
    const double sModel = maps.depthMm[c];
    const double base = maps.baseDepthMm(j);
    silhouette.add(std::fabs(sModel - base) > options.silhouetteDepthMm,
                   std::fabs(sOA[c] - base) > options.silhouetteDepthMm);
    const double error = std::fabs(sOA[c] - sModel);
    volumeDiff += error;
    modelVolume += sModel - maps.baseDepthMm(j);
    const float* n = &maps.normals[3 * c];
    if (maps.triangle[c] >= 0) {
      ++report.visibleModelCells;
      depthErrorSum += error;
      const Point3 o = image.normal[c];
      const double cosine = double(n[0]) * o.x + double(n[1]) * o.y + double(n[2]) * o.z;
      if (error > options.surfaceToleranceMm || cosine < normalCos) ++surfaceMisses;
    }
    // Depth toward the viewer along (0, 1, 1) / sqrt 2 of the point (x, u + s, s).
    oa45.set(c, (u + 2 * sOA[c]) / std::sqrt(2.0), image.normal[c].x, image.normal[c].y, image.normal[c].z);
  }
  // validateMaps made sure some model cell stands out of the base; only rounding could undo that.
  if (!(modelVolume > 0))
    return Status(ErrorCode::NoTriangles, "the placed model's 45-degree solid has no volume: nothing of it stands out");
  report.volumeDifferencePercent = 100 * volumeDiff / modelVolume;
  report.surfaceDifferencePercent = 100 * double(surfaceMisses) / double(report.visibleModelCells);
  report.meanDepthErrorMm = depthErrorSum / double(report.visibleModelCells);
  report.silhouetteAgreement45 = silhouette.agreement();
  report.contourDifference45Percent = contourDifferencePercent(
      modelContour, contourPixels(oa45, options.contourDepthJumpMm, options.contourCreaseDeg), maps.columns,
      maps.rows, options.contourTolerancePixels);
  return Status::ok();
}

// The metrics of the front view: contours and silhouettes.
// With V/H patches only (planes given) the front view shows each V patch's polygon shifted up by
// its depth; otherwise every patch is z-buffered (v-folds spec 8).
Status measureFront(const Plan& plan, const std::vector<ParallelPlane>* planes, const Maps45& maps, const Card& card,
                    const FidelityOptions& options, const std::vector<uint8_t>& modelContour, FidelityReport& report) {
  const Grid front{maps.columns, maps.frontRows, options.pitchMm, card.backHeightMm};
  View oaFront(front.columns, front.rows);
  for (size_t c = 0; c < oaFront.depth.size(); ++c) oaFront.set(c, 0, 0, 0, 1);
  if (!planes) {
    const size_t cells = oaFront.depth.size();
    auto image = detail::rasteriseCard(plan, front.columns, front.rows, front.pitch, front.vTop, false,
                                       {std::vector<double>(cells, 0.0), std::vector<Point3>(cells, Point3{0, 0, 1})});
    if (!image.isOk()) return image.status();
    for (size_t c = 0; c < cells; ++c) {
      const Point3 n = image.value().normal[c];
      oaFront.set(c, image.value().depth[c], n.x, n.y, n.z);
    }
  }
  for (size_t p = 0; planes && p < plan.patches.size(); ++p) {
    if ((*planes)[p].orientation != Orientation::V) continue;
    const double d = (*planes)[p].offsetMm;
    scanFill(plan.patches[p].polygon, d, front, [&](size_t c) {
      if (d > oaFront.depth[c]) oaFront.depth[c] = d;
    });
  }
  Overlap silhouette;
  for (size_t c = 0; c < oaFront.depth.size(); ++c)
    silhouette.add(maps.frontDepthMm[c] > options.silhouetteDepthMm, oaFront.depth[c] > options.silhouetteDepthMm);
  report.silhouetteAgreementFront = silhouette.agreement();
  report.contourDifferenceFrontPercent = contourDifferencePercent(
      modelContour, contourPixels(oaFront, options.contourDepthJumpMm, options.contourCreaseDeg), front.columns,
      front.rows, options.contourTolerancePixels);
  return Status::ok();
}

// The metrics of a plan and maps already checked against each other.
Result<FidelityReport> measureChecked(const Plan& plan, const Maps45& maps, const Card& card,
                                      const FidelityOptions& options, const detail::ModelContours& model) {
  std::vector<ParallelPlane> planes;
  for (const Patch& patch : plan.patches) {
    const std::optional<ParallelPlane> plane = parallelPlaneOf(patch.frame);
    if (!plane) break;
    planes.push_back(*plane);
  }
  // Parallel OA reads its images off the plan; any other card is ray cast.
  const std::vector<ParallelPlane>* parallel = planes.size() == plan.patches.size() ? &planes : nullptr;
  FidelityReport report;
  {
    auto image = oaImage45(plan, parallel, maps);
    if (!image.isOk()) return image.status();
    if (Status s = measure45(image.value(), maps, options, model.view45, report); !s.isOk()) return s;
  }
  if (Status s = measureFront(plan, parallel, maps, card, options, model.front, report); !s.isOk()) return s;

  report.patchCount = plan.patches.size();
  report.foldCount = plan.folds.size();
  for (const Fold& f : plan.folds) report.totalFoldLengthMm += std::hypot(f.b.x - f.a.x, f.b.u - f.a.u);
  for (const Cut& cut : plan.cuts)
    for (size_t k = 1; k < cut.points.size(); ++k)
      report.totalCutLengthMm += std::hypot(cut.points[k].x - cut.points[k - 1].x, cut.points[k].u - cut.points[k - 1].u);
  report.cutCount = detail::straightCuts(plan.cuts).size();
  return report;
}

}  // namespace

Result<FidelityReport> measureFidelity(const Plan& plan, const PlacedMesh& placed, const Card& card,
                                       const FidelityOptions& options) {
  if (Status s = validate(plan, card, options); !s.isOk()) return s;
  MapOptions mapOptions;
  mapOptions.pitchMm = options.pitchMm;
  auto rendered = render45(placed, card, mapOptions);
  if (!rendered.isOk()) return rendered.status();
  return measureFidelity(plan, rendered.value(), card, options);
}

Result<FidelityReport> measureFidelity(const Plan& plan, const Maps45& maps, const Card& card,
                                       const FidelityOptions& options) {
  if (Status s = validate(plan, card, options); !s.isOk()) return s;
  if (Status s = validateMaps(maps, card, options); !s.isOk()) return s;
  return measureChecked(plan, maps, card, options,
                        detail::modelContours(maps, options.contourDepthJumpMm, options.contourCreaseDeg));
}

namespace detail {

Result<FidelityReport> measureFidelity(const Plan& plan, const Maps45& maps, const Card& card,
                                       const FidelityOptions& options, const ModelContours& model) {
  if (Status s = validate(plan, card, options); !s.isOk()) return s;
  if (Status s = validateMaps(maps, card, options); !s.isOk()) return s;
  if (model.view45.size() != maps.depthMm.size() || model.front.size() != maps.frontDepthMm.size())
    return Status(ErrorCode::InvalidArgument, "the model's contour images are not on the grids of the maps");
  return measureChecked(plan, maps, card, options, model);
}

}  // namespace detail

// Per column, a DP down the rows over what the row's cell is: a V at depth m pitches (m = 0 is
// the back) or an H at height k pitches (k = 0 is the floor). A fold on the boundary above row
// j (u = (T - j) pitches, T = back height in pitches) joins V(m) to H(T - j + m) and H(k) to
// V(k - T + j), and that is the whole of a descending staircase: such a fold always lands
// lower and further forward than the last one. The value is the most cells shown within the
// surface tolerance and angle, counted as measure45 counts them.
Result<double> bestStaircaseSurfacePercent(const Maps45& maps, const Card& card, const FidelityOptions& options) {
  if (Status s = validateOptions(card, options); !s.isOk()) return s;
  if (Status s = validateMaps(maps, card, options); !s.isOk()) return s;
  const double p = maps.pitchMm;
  const std::optional<int> backRows = wholePitches(card.backHeightMm, p);
  if (!backRows)
    return Status(ErrorCode::InvalidArgument, "card.backHeightMm is not a whole number of pitches (" + num(p) +
                                                  " mm): folds on cell boundaries cannot reach the central fold");
  const int top = *backRows;
  const int levels = maps.rows + 1;  // every depth and height a staircase on the sheet reaches
  const double normalCos = std::cos(options.surfaceNormalDeg * kPi / 180);
  constexpr int kUnreached = -1;
  std::vector<int> cur(2 * size_t(levels)), next(2 * size_t(levels));
  size_t visible = 0, shown = 0;
  for (int i = 0; i < maps.columns; ++i) {
    const auto shows = [&](int j, bool vertical, int level) {
      const size_t c = size_t(j) * size_t(maps.columns) + size_t(i);
      if (maps.triangle[c] < 0) return 0;
      const double s = vertical ? level * p : level * p - maps.cellU(j);
      const double cosine = vertical ? maps.normals[3 * c + 2] : maps.normals[3 * c + 1];
      return std::fabs(s - double(maps.depthMm[c])) <= options.surfaceToleranceMm && cosine >= normalCos ? 1 : 0;
    };
    const auto reach = [&](int state, int value) { next[size_t(state)] = std::max(next[size_t(state)], value); };
    std::fill(cur.begin(), cur.end(), kUnreached);
    cur[0] = shows(0, true, 0);                                           // the back
    if (top < levels) cur[size_t(levels + top)] = shows(0, false, top);  // an H from the top edge
    for (int j = 1; j < maps.rows; ++j) {
      std::fill(next.begin(), next.end(), kUnreached);
      for (int m = 0; m < levels; ++m) {
        if (cur[size_t(m)] == kUnreached) continue;
        reach(m, cur[size_t(m)] + shows(j, true, m));
        const int k = top - j + m;
        if (k >= 0 && k < levels) reach(levels + k, cur[size_t(m)] + shows(j, false, k));
      }
      for (int k = 0; k < levels; ++k) {
        const int value = cur[size_t(levels + k)];
        if (value == kUnreached) continue;
        reach(levels + k, value + shows(j, false, k));
        const int m = k - top + j;
        if (k > 0 && m >= 0 && m < levels) reach(m, value + shows(j, true, m));
      }
      std::swap(cur, next);
    }
    shown += size_t(*std::max_element(cur.begin(), cur.end()));
    for (int j = 0; j < maps.rows; ++j) visible += maps.triangle[size_t(j) * size_t(maps.columns) + size_t(i)] >= 0;
  }
  return 100 * double(visible - shown) / double(visible);
}

}  // namespace popcard
