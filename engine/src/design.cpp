// designParallel: slice -> connect -> stabilise -> plan -> exact checks, with fallbacks, so
// that no plan that fails checkFoldability or checkStability is ever returned.
//
// Fallback ladder: (1) the full staircases with supports; (2) strips holding a patch that
// propagation could not prove rigid are re-sliced as boxes B - H - V - F; (3) every strip a
// box. A box column is B - H - V - F, a 2-path with three distinct pins, so (3) is stable
// patch by patch, and fusing equal planes across strips only adds rigidity.
//
// Construction::Auto runs the ladder twice, from (1) and from (3), and keeps the card the
// metrics of fidelity.h score better: on rounded shapes the supports a staircase needs cut steps
// out of its silhouette, and the plain boxes show the model better.
#include "popcard/design.h"

#include <algorithm>
#include <cmath>
#include <future>
#include <optional>
#include <string>
#include <utility>

#include "design_stages.h"
#include "plan_geometry.h"
#include "vstage.h"
#include "popcard/baseline.h"
#include "popcard/checks.h"
#include "popcard/fidelity.h"
#include "popcard/grade.h"
#include "popcard/plan_from_grid.h"

namespace popcard {

namespace {

using detail::GridShape;
using detail::PlaneGrid;
using detail::Strip;

// The staircase DP's size, rows x states x w_min: at most 100 million steps per strip, the
// default card down to a pitch of about 0.1 mm. Its back pointers, 4 bytes per row and state,
// take a w_min-th of that.
constexpr double kMaxDpSteps = 1e8;

Status invalid(const std::string& message) { return Status(ErrorCode::InvalidArgument, message); }

bool inRange(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

int cellsFor(double mm, double pitch) { return std::max(1, int(std::ceil(mm / pitch - 1e-9))); }

// Shares of the run's time spent before a stage, the mean over the five shared models at the
// default options natively (0.15-0.37 s each): designParallel's own stages, then
// designFromMesh's, whose designParallel part starts at kSegmentedShare.
constexpr double kSlicedShare = 0.35, kStabilisedShare = 0.7, kCheckedShare = 0.85;
constexpr double kPlacedShare = 0.01, kMappedShare = 0.14, kSegmentedShare = 0.5;

// Passes a stage on only when it lies further on than the last one, so the fallback attempts
// that repeat stages keep the reported fractions growing.
class StageReporter {
 public:
  explicit StageReporter(const DesignProgress& progress) : progress_(progress) {}
  void operator()(std::string_view stage, double fraction) {
    if (!progress_ || fraction <= last_) return;
    last_ = fraction;
    progress_(stage, fraction);
  }

 private:
  const DesignProgress& progress_;
  double last_ = -1;
};

Status validate(const Maps45& maps, const Segmentation& segmentation, const Card& card, const DesignOptions& o) {
  if (Status s = validateCard(card); !s.isOk()) return s;
  if (Status s = checkMapsFitCard(maps, card); !s.isOk()) return s;
  if (Status s = checkModelStandsOut(maps); !s.isOk()) return s;
  const double p = maps.pitchMm;
  if (!inRange(o.minPatchWidthMm, p, 50))
    return invalid("DesignOptions.minPatchWidthMm must be in [pitch, 50] mm");
  if (!inRange(o.gapMm, 0.01, 50)) return invalid("DesignOptions.gapMm must be in [0.01, 50] mm");
  if (!inRange(o.stripGapMm, 0.01, 50)) return invalid("DesignOptions.stripGapMm must be in [0.01, 50] mm");
  if (!inRange(o.bandCostMm2, 0, 1e4)) return invalid("DesignOptions.bandCostMm2 must be in [0, 1e4] mm^2");
  if (!inRange(o.coherenceCostMm, 0, 100)) return invalid("DesignOptions.coherenceCostMm must be in [0, 100] mm");
  if (!inRange(o.frontWeight, 0, 100)) return invalid("DesignOptions.frontWeight must be in [0, 100]");
  if (!inRange(o.surfaceMissCostMm, 0, 100)) return invalid("DesignOptions.surfaceMissCostMm must be in [0, 100] mm");
  if (!inRange(o.surfaceFirstMissCostMm, 0, 100))
    return invalid("DesignOptions.surfaceFirstMissCostMm must be in [0, 100] mm");
  if (!inRange(o.surfaceFirstFrontWeight, 0, 100))
    return invalid("DesignOptions.surfaceFirstFrontWeight must be in [0, 100]");
  if (!inRange(o.contourCostMm2, 0, 1e4)) return invalid("DesignOptions.contourCostMm2 must be in [0, 1e4] mm^2");
  if (!inRange(o.cutCostMm2, 0, 1e4)) return invalid("DesignOptions.cutCostMm2 must be in [0, 1e4] mm^2");
  if (o.beatBaselineStripGapMm != 0 && !inRange(o.beatBaselineStripGapMm, 0.01, 50))
    return invalid("DesignOptions.beatBaselineStripGapMm must be 0 or in [0.01, 50] mm");
  if (!inRange(o.minFoldLengthMm, 0, 50)) return invalid("DesignOptions.minFoldLengthMm must be in [0, 50] mm");
  if (!inRange(o.supportWidthMm, o.minPatchWidthMm, 50))
    return invalid("DesignOptions.supportWidthMm must be in [minPatchWidthMm, 50] mm");
  if (o.maxSupportRounds < 1 || o.maxSupportRounds > 10000)
    return invalid("DesignOptions.maxSupportRounds must be in [1, 10000]");
  if (!inRange(o.strength.pitchMm, 0.25, 20)) return invalid("DesignOptions.strength.pitchMm must be in [0.25, 20] mm");
  if (!inRange(o.strength.weakThresholdMm, 0, 1e6))
    return invalid("DesignOptions.strength.weakThresholdMm must be >= 0 mm");
  if (o.maxCorrectionRounds < 0 || o.maxCorrectionRounds > 1000)
    return invalid("DesignOptions.maxCorrectionRounds must be in [0, 1000]");
  if (o.vFolds != VFolds::Off && o.vFolds != VFolds::Auto) return invalid("DesignOptions.vFolds must be Off or Auto");
  if (o.construction != Construction::Auto && o.construction != Construction::Staircase &&
      o.construction != Construction::Box)
    return invalid("DesignOptions.construction must be Auto, Staircase or Box");
  const size_t cells = size_t(maps.columns) * size_t(maps.rows);
  if (segmentation.segmentOfCell.size() != cells)
    return invalid("Segmentation.segmentOfCell has " + std::to_string(segmentation.segmentOfCell.size()) +
                   " cells, the maps " + std::to_string(cells));
  for (int32_t s : segmentation.segmentOfCell)
    if (s < 0 || size_t(s) >= segmentation.segments.size())
      return invalid("Segmentation.segmentOfCell names a segment that does not exist");
  const double t = card.backHeightMm / p;
  if (std::fabs(t - std::round(t)) > 1e-6)
    return invalid("card.backHeightMm (" + std::to_string(card.backHeightMm) +
                   ") must be a whole number of pitches (" + std::to_string(p) + " mm)");
  // Per row, the staircase DP (slice.cpp) sums each state's new band over w_min rows.
  const double stepsPerRow = 2.0 * (std::floor(card.closedLimitMm() / p) + 1) *
                             cellsFor(std::max(o.minPatchWidthMm, o.minFoldLengthMm), p);
  if (double(maps.rows) * stepsPerRow > kMaxDpSteps)
    return Status(ErrorCode::TooLarge, "the pitch " + std::to_string(p) +
                                           " mm is too fine for the designer on this card (over " +
                                           std::to_string(kMaxDpSteps / 1e6) + " million DP steps per strip)");
  return Status::ok();
}

// A change over the columns [first, last] of a grid of this pitch.
DesignChange changeOverColumns(DesignChange::Kind kind, int first, int last, double pitchMm, std::string reason) {
  DesignChange ch;
  ch.kind = kind;
  ch.xMinMm = first * pitchMm;
  ch.xMaxMm = (last + 1) * pitchMm;
  ch.reason = std::move(reason);
  return ch;
}

void describe(const Plan& plan, const PlaneGrid& grid, const detail::Patches& patches, DesignReport& r) {
  r.patchCount = plan.patches.size();
  r.foldCount = plan.folds.size();
  r.cutCount = plan.cuts.size();
  r.shortestFoldMm = 0;
  for (const Fold& f : plan.folds) {
    const double len = std::hypot(f.b.x - f.a.x, f.b.u - f.a.u);
    r.totalFoldLengthMm += len;
    r.shortestFoldMm = r.shortestFoldMm == 0 ? len : std::min(r.shortestFoldMm, len);
  }
  for (const Cut& c : plan.cuts)
    for (size_t k = 1; k < c.points.size(); ++k)
      r.totalCutLengthMm += std::hypot(c.points[k].x - c.points[k - 1].x, c.points[k].u - c.points[k - 1].u);
  // Narrowest structure patch: the shortest run of one label along a row or a column.
  const GridShape& g = grid.shape;
  const auto& labels = patches.labels.labels;
  int narrowest = 0;
  const auto note = [&](int32_t label, int run) {
    if (label > 1 && run > 0) narrowest = narrowest == 0 ? run : std::min(narrowest, run);
  };
  for (int j = 0; j < g.rows; ++j) {
    int run = 0;
    for (int i = 0; i < g.columns; ++i) {
      run = i > 0 && labels[g.cell(i, j)] == labels[g.cell(i - 1, j)] ? run + 1 : 1;
      if (i + 1 == g.columns || labels[g.cell(i + 1, j)] != labels[g.cell(i, j)]) note(labels[g.cell(i, j)], run);
    }
  }
  for (int i = 0; i < g.columns; ++i) {
    int run = 0;
    for (int j = 0; j < g.rows; ++j) {
      run = j > 0 && labels[g.cell(i, j)] == labels[g.cell(i, j - 1)] ? run + 1 : 1;
      if (j + 1 == g.rows || labels[g.cell(i, j + 1)] != labels[g.cell(i, j)]) note(labels[g.cell(i, j)], run);
    }
  }
  r.narrowestPatchMm = narrowest * g.pitchMm;
}

// Model segments the design shows badly: no cell (Dropped) or under half its cells (Flattened)
// within the gap of the model's depth, each as a change when it has at least featureCells
// cells, else counted in r's specks. Sets r.featuresShownPercent over the segments of at least
// featureCells cells.
// Where shownDepthMm (empty: nowhere) is not NaN, a cell shows that depth instead (the
// v-structures' paper, vstage.h).
void segmentLosses(const Maps45& maps, const Segmentation& seg, const PlaneGrid& grid, double gapMm,
                   size_t featureCells, DesignReport& r, const std::vector<float>& shownDepthMm = {}) {
  const GridShape& g = grid.shape;
  std::vector<size_t> kept(seg.segments.size(), 0);
  for (int j = 0; j < g.rows; ++j)
    for (int i = 0; i < g.columns; ++i) {
      const size_t c = g.cell(i, j);
      // A hole shows the base behind it.
      const double shown = !shownDepthMm.empty() && !std::isnan(shownDepthMm[c]) ? double(shownDepthMm[c])
                           : grid.keys[c] == detail::kHoleKey ? std::max(0.0, (j + 0.5 - g.topRows) * g.pitchMm)
                                                              : detail::cellDepthMm(g, grid.keys[c], j);
      if (std::fabs(shown - double(maps.depthMm[c])) <= gapMm)
        ++kept[size_t(seg.segmentOfCell[c])];
    }
  double shownShares = 0;
  size_t features = 0;
  for (const Segment& s : seg.segments) {
    if (s.isBase || s.cellCount == 0) continue;
    const size_t k = kept[size_t(s.id)];
    const bool shownBadly = 2 * k < s.cellCount;
    if (s.cellCount < featureCells) {
      if (shownBadly) ++r.specksNotShown, r.specksNotShownMm2 += double(s.cellCount) * g.pitchMm * g.pitchMm;
      continue;
    }
    shownShares += double(k) / double(s.cellCount), ++features;
    if (!shownBadly) continue;
    DesignChange ch = changeOverColumns(
        k == 0 ? DesignChange::Kind::Dropped : DesignChange::Kind::Flattened, s.minColumn, s.maxColumn, g.pitchMm,
        std::to_string(k) + " of its " + std::to_string(s.cellCount) + " cells are within " + detail::mm(gapMm) +
            " mm of a patch: a descending staircase cannot show it (overhang, hidden behind a "
            "nearer surface, or finer than the minimum patch width)");
    ch.segmentId = s.id;
    r.changes.push_back(ch);
  }
  r.featuresShownPercent = features > 0 ? 100 * shownShares / double(features) : 100;
}

// Strips cut where reservedColumns (empty: none) starts or stops, so a reserved interval
// takes whole strips.
std::vector<Strip> splitAtReservations(const std::vector<Strip>& strips, const std::vector<bool>& reservedColumns) {
  if (reservedColumns.empty()) return strips;
  std::vector<Strip> out;
  for (const Strip& strip : strips) {
    int first = strip.first;
    for (int i = strip.first + 1; i <= strip.last; ++i)
      if (reservedColumns[size_t(i)] != reservedColumns[size_t(i - 1)]) out.push_back({first, i - 1}), first = i;
    out.push_back({first, strip.last});
  }
  return out;
}

}  // namespace

namespace detail {

Result<Built> buildChecked(const PlaneGrid& grid, const CheckOptions& checks) {
  Built out;
  out.patches = connectPatches(grid);
  Result<Plan> plan = planFromGrid(out.patches.labels, out.patches.patches);
  if (!plan.isOk()) return Status(ErrorCode::Internal, "designer built a bad grid: " + plan.status().message());
  out.plan = std::move(plan).value();
  auto fold = checkFoldability(out.plan, checks);
  if (!fold.isOk()) return fold.status();
  auto stab = checkStability(out.plan, checks);
  if (!stab.isOk()) return stab.status();
  out.valid = fold.value().foldable() && stab.value().stable;
  if (!fold.value().foldable())
    out.why = fold.value().violations.front().message;
  else if (!stab.value().stable)
    out.why = std::to_string(stab.value().degreesOfFreedom) + " degrees of freedom left";
  return out;
}

}  // namespace detail

namespace {

// The maps and segmentation a card is fitted to (the model's, its thin parts widened), and the
// model's own, which the report's losses are counted on.
struct FitInputs {
  const Maps45& maps;
  const Segmentation& segmentation;
  const Maps45& modelMaps;
  const Segmentation& modelSegmentation;
  bool mirror = false;  ///< mirror the left half's strips onto the right (mirrorSymmetric maps)
};

// One construction, start to finish (validated options): its stages go to `reached` with
// fractions of its own run. The strips over any of carryColumns (empty: none) carry floating
// parts (sliceStrips). withSills adds sills (detail::addSills) to the openings. The columns of
// reserved.columns (empty: none) are plain back and floor, for v-structures (vstage.h), whose
// paper shows reserved.shownDepthMm to the report's segment losses.
Result<Design> designConstruction(const FitInputs& inputs, const detail::SliceGuides& guides,
                                  const detail::OpeningGuides& openingGuides, const Card& card, const DesignOptions& options, Construction construction,
                                  bool withSills, const DesignProgress& reached,
                                  const std::vector<bool>& carryColumns = {},
                                  const detail::Reservation& reserved = {}) {
  const Maps45& maps = inputs.maps;
  const Segmentation& segmentation = inputs.segmentation;
  reached("slice", 0);
  const double p = maps.pitchMm;
  GridShape shape;
  shape.columns = maps.columns;
  shape.rows = maps.rows;
  shape.pitchMm = p;
  shape.topRows = int(std::lround(card.backHeightMm / p));
  shape.closedCells = int(std::floor(card.closedLimitMm() / p + 1e-9));
  // A strip narrower than l_min would have folds that are no hinge.
  shape.minWidthCells = cellsFor(std::max(options.minPatchWidthMm, options.minFoldLengthMm), p);

  detail::SliceSettings slice{options.gapMm, options.stripGapMm, options.bandCostMm2, options.coherenceCostMm, options.frontWeight,
                              options.surfaceMissCostMm, options.contourCostMm2, options.cutCostMm2};
  detail::SupportSettings support{cellsFor(options.supportWidthMm, p),
                                  options.minFoldLengthMm > 0 ? cellsFor(options.minFoldLengthMm, p) : 0,
                                  options.maxSupportRounds};
  const bool mirror = inputs.mirror;
  std::vector<Strip> chosen = detail::chooseStrips(maps, segmentation, shape, slice);
  if (mirror) chosen = detail::mirroredStrips(chosen, shape.columns);
  const std::vector<Strip> strips = splitAtReservations(std::move(chosen), reserved.columns);
  const bool boxesChosen = construction == Construction::Box;
  std::vector<bool> box(strips.size(), boxesChosen);
  std::vector<bool> carry;
  if (!carryColumns.empty())
    for (const Strip& strip : strips)
      carry.push_back(std::any_of(carryColumns.begin() + strip.first, carryColumns.begin() + strip.last + 1,
                                  [](bool carried) { return carried; }));
  CheckOptions checks;
  checks.minHingeLengthMm = options.minFoldLengthMm;

  for (int attempt = 0; attempt < 3; ++attempt) {
    PlaneGrid grid = detail::sliceStrips(maps, guides, shape, strips, box, slice, carry);
    // A mirror-symmetric model's right half is its left half mirrored, supports included while
    // they still prove every patch rigid.
    if (mirror) detail::mirrorLeftHalf(grid);
    for (int i = 0; i < int(reserved.columns.size()); ++i)
      if (reserved.columns[size_t(i)])
        for (int j = 0; j < shape.rows; ++j) grid.keys[shape.cell(i, j)] = j < shape.topRows ? detail::kBackKey : detail::kFloorKey;
    reached("stabilise", kSlicedShare);
    detail::StabiliseOutcome outcome = detail::stabilise(grid, strips, support);
    if (mirror && outcome.proven && !outcome.supports.empty()) {
      PlaneGrid mirrored = grid;
      detail::mirrorLeftHalf(mirrored);
      detail::StabiliseOutcome again = detail::stabilise(mirrored, strips, support);
      if (again.proven) {
        grid = std::move(mirrored);
        again.supports.insert(again.supports.begin(), outcome.supports.begin(), outcome.supports.end());
        outcome = std::move(again);
      }
    }
    if (!outcome.proven && attempt < 2) {
      bool more = false;
      for (size_t s = 0; s < strips.size(); ++s)
        for (int c = strips[s].first; c <= strips[s].last && !box[s]; ++c)
          if (attempt == 1 || outcome.unstableColumn[size_t(c)]) box[s] = more = true;
      if (more) continue;
    }
    // Coplanar extensions only take cells of B and F off their folds, and holes keep every fold
    // and patch frame (cutHoles); if the checks disagree all the same, the design is tried
    // without holes, then without extensions, before any fallback.
    const PlaneGrid stabilised = grid;
    reached("checks", kStabilisedShare);
    Result<detail::Built> built = Status(ErrorCode::Internal, "not built");
    std::vector<detail::Hole> holes;
    std::vector<detail::CellRegion> thin, openings;
    for (const bool extend : {true, false}) {
      grid = stabilised;
      if (extend) {
        detail::Extension extension = detail::extendCoplanar(grid, maps, options.gapMm);
        thin = std::move(extension.thin);
        openings = std::move(extension.openings);
        if (extension.joinedCells == 0) continue;
      } else {
        openings.clear();
      }
      const PlaneGrid solid = grid;
      holes = detail::cutHoles(grid, maps, openingGuides, options.gapMm);
      built = detail::buildChecked(grid, checks);
      if (!built.isOk()) return built.status();
      if (!built.value().valid && !holes.empty()) {
        grid = solid;
        holes.clear();
        built = detail::buildChecked(grid, checks);
        if (!built.isOk()) return built.status();
      }
      if (built.value().valid) break;
    }
    if (!built.value().valid) {
      if (attempt < 2) {
        std::fill(box.begin(), box.end(), true);
        attempt = 1;  // next round is the all-box construction
        continue;
      }
      return Status(ErrorCode::Internal, "the box fallback failed the checks: " + built.value().why);
    }
    // Sills only change cells in and under an opening; a card they leave unproven keeps none.
    std::vector<detail::Sill> sills;
    if (withSills && !holes.empty()) {
      PlaneGrid withFlaps = grid;
      std::vector<detail::Sill> added = detail::addSills(withFlaps, maps, mirror);
      if (!added.empty()) {
        auto rebuilt = detail::buildChecked(withFlaps, checks);
        if (!rebuilt.isOk()) return rebuilt.status();
        if (rebuilt.value().valid) {
          grid = std::move(withFlaps);
          built = std::move(rebuilt);
          sills = std::move(added);
        }
      }
    }
    // Thesis 5.2.2: weak patches get supports; the result is analysed again either way.
    reached("strength", kCheckedShare);
    auto analysis = analyseStrength(built.value().plan, card.paper, options.strength);
    if (!analysis.isOk()) return analysis.status();
    StrengthReport strength = std::move(analysis).value();
    const size_t weakBefore = strength.weakCount;
    std::vector<detail::Strengthening> strengthened;
    if (options.weakPatches == WeakPatchMode::Correct && weakBefore > 0) {
      const detail::StrengthenSettings settings{options.strength,        card.paper,         options.correction,
                                                options.maxCorrectionRounds, support.widthCells, checks};
      auto added = detail::strengthen(grid, built.value(), strength, settings);
      if (!added.isOk()) return added.status();
      strengthened = std::move(added).value();
    }
    const detail::Patches& patches = built.value().patches;
    size_t smoothedHoles = 0;
    Plan plan = detail::smoothHoleOutlines(built.value().plan, maps, checks, smoothedHoles);
    // A sill's post and flap sides run on along an opening's sides: one cut each, as the FOLD
    // reader also draws them.
    plan.cuts = detail::straightCuts(plan.cuts);
    if (smoothedHoles > 0) {  // the strength of the plan returned, to the letter
      auto again = analyseStrength(plan, card.paper, options.strength);
      if (!again.isOk()) return again.status();
      strength = std::move(again).value();
    }

    Design design;
    DesignReport& r = design.report;
    r.foldable = true;
    r.stable = true;
    r.stripCount = strips.size();
    describe(plan, grid, patches, r);
    segmentLosses(inputs.modelMaps, inputs.modelSegmentation, grid, options.gapMm, size_t(shape.minWidthCells) * size_t(shape.minWidthCells), r,
                  reserved.shownDepthMm);
    for (const detail::CellRegion& t : thin)
      r.changes.push_back(changeOverColumns(
          DesignChange::Kind::Dropped, t.first, t.last, p,
          std::to_string(t.cells) + " cells in the plane of a patch beside them are thinner than the minimum patch width (" +
              detail::mm(shape.minWidthCells * p) + " mm): the card cannot cut them"));
    for (const detail::Support& s : outcome.supports) {
      r.changes.push_back(changeOverColumns(
          s.leg ? DesignChange::Kind::Leg : DesignChange::Kind::Beam, s.first, s.last, p,
          s.leg ? "a V patch on a chain of more than two patches extended down to the floor"
                : "an H patch on a chain of more than two patches extended back to the back"));
      (s.leg ? r.legCount : r.beamCount) += 1;
    }
    for (const detail::CellRegion& o : openings)
      r.changes.push_back(changeOverColumns(DesignChange::Kind::Hole, o.first, o.last, p,
                                            "cut out: a thin feature joined beside it walls it off, and the model shows "
                                            "the back or floor there (" +
                                                std::to_string(o.cells) + " cells)"));
    r.holeCount += openings.size();
    for (const detail::Hole& h : holes) {
      r.changes.push_back(changeOverColumns(
          DesignChange::Kind::Hole, h.first, h.last, p,
          "cut out: the model shows the back or floor through it (" + std::to_string(h.cells) + " cells)"));
      ++r.holeCount;
    }
    for (const detail::Sill& sill : sills)
      r.changes.push_back(changeOverColumns(
          DesignChange::Kind::Sill, sill.first, sill.last, p,
          "a flap folded back from under an opening, " + detail::mm(sill.heightMm) +
              " mm high, shows the surface seen through it; a post " + detail::mm(sill.backDepthMm) +
              " mm in front of the back, at x " + detail::mm(sill.postFirst * p) + "-" +
              detail::mm((sill.postLast + 1) * p) + " mm, holds it (" + std::to_string(sill.cells) + " cells changed)"));
    for (const detail::Strengthening& st : strengthened) {
      r.changes.push_back(changeOverColumns(DesignChange::Kind::Strengthened, st.first, st.last, p, st.reason));
      ++r.strengthenedCount;
      r.strengthenedCells += st.cells;
    }
    r.weakThresholdMm = strength.thresholdMm;
    r.weakCount = strength.weakCount;
    r.weakBeforeCorrection = weakBefore;
    for (const PatchStrength& ps : strength.patches)
      r.strength.push_back({ps.patchId, ps.standingMaxMm, ps.lyingMaxMm, ps.weak});
    for (size_t s = 0; s < strips.size(); ++s)
      if (box[s] && !boxesChosen) {
        r.changes.push_back(changeOverColumns(
            DesignChange::Kind::Fallback, strips[s].first, strips[s].last, p,
            "its staircase could not be proven rigid within the support rounds; rebuilt as one box"));
        ++r.fallbackStripCount;
      }
    std::stable_sort(r.changes.begin(), r.changes.end(), [](const DesignChange& a, const DesignChange& b) {
      return a.kind != b.kind ? a.kind < b.kind : a.xMinMm < b.xMinMm;
    });
    r.construction = construction;
    r.surfaceMissCostMm = options.surfaceMissCostMm;
    r.frontWeight = options.frontWeight;
    r.stripGapMm = options.stripGapMm;
    design.plan = std::move(plan);
    design.strength = std::move(strength);
    return design;
  }
  return Status(ErrorCode::Internal, "the designer ran out of fallbacks");
}

// What a card gets wrong by the metrics its report carries: the four percent differences, the
// front contour twice (the only measure of the view a standing card is mostly seen from; the
// 45-degree view has three), the share of its features it does not show twice (the metrics
// weigh a feature by its area, so an ear lost costs them next to nothing), plus half a point per
// cut (work for the maker, and a line the eye reads on the card).
double mismatchScore(const DesignReport& r) {
  const FidelityReport& f = r.fidelity;
  return detail::weightedMismatch(f.volumeDifferencePercent, f, r.featuresShownPercent) + detail::kScorePerCut * double(f.cutCount);
}

// The columns of the model segments the report says were dropped whole, of at least
// kCarriedSegmentMm2 in the 45-degree view, that float: in most of their columns the
// 45-degree view sees past the model just below them (a segment hidden behind a nearer
// surface has that surface there). Empty when there are none.
constexpr double kCarriedSegmentMm2 = 16;
std::vector<bool> droppedColumns(const DesignReport& report, const Segmentation& segmentation, const Maps45& maps) {
  std::vector<bool> out;
  for (const DesignChange& change : report.changes) {
    if (change.kind != DesignChange::Kind::Dropped || change.segmentId < 0) continue;
    const Segment& s = segmentation.segments[size_t(change.segmentId)];
    if (double(s.cellCount) * maps.pitchMm * maps.pitchMm < kCarriedSegmentMm2) continue;
    int columns = 0, overAir = 0;
    for (int i = s.minColumn; i <= s.maxColumn; ++i)
      for (int j = s.maxRow; j >= s.minRow; --j)
        if (segmentation.segmentOfCell[size_t(j) * size_t(maps.columns) + size_t(i)] == s.id) {
          ++columns;
          overAir += j + 1 < maps.rows && !maps.hitsModel(i, j + 1);
          break;
        }
    if (2 * overAir <= columns) continue;
    out.resize(size_t(maps.columns), false);
    std::fill(out.begin() + s.minColumn, out.begin() + s.maxColumn + 1, true);
  }
  return out;
}

// The bar Auto's cards should clear: the naive card's (baseline.h) surface difference, contour
// differences in both views and cut count, each beaten (DesignOptions::beatBaselineStripGapMm).
struct NaiveBar {
  FidelityReport naive;

  // A difference both cards get exactly right (0) is no shortfall.
  static bool below(double card, double naiveValue) { return card < naiveValue || (card == 0 && naiveValue == 0); }
  bool othersCleared(const FidelityReport& f) const {
    return below(f.contourDifferenceFrontPercent, naive.contourDifferenceFrontPercent) &&
           below(f.contourDifference45Percent, naive.contourDifference45Percent) && f.cutCount < naive.cutCount;
  }
  bool clearedBy(const DesignReport& r) const {
    return othersCleared(r.fidelity) && below(r.fidelity.surfaceDifferencePercent, naive.surfaceDifferencePercent);
  }
  // Only a sill, in an opening, shows more surface than a staircase per column can: a card short
  // of the bar only by tying the naive card's surface, without an opening, is as good as the
  // extra fits could make it.
  bool mendable(const DesignReport& r) const {
    return !othersCleared(r.fidelity) || r.fidelity.surfaceDifferencePercent > naive.surfaceDifferencePercent ||
           r.holeCount > 0;
  }
};

// The metrics of the report; `model` is modelContours at `metrics`.
Status measure(Design& design, const Maps45& maps, const detail::ModelContours& model, const Card& card,
               const FidelityOptions& metrics) {
  auto fidelity = detail::measureFidelity(design.plan, maps, card, metrics, model);
  if (!fidelity.isOk()) return fidelity.status();
  design.report.fidelity = fidelity.value();
  return Status::ok();
}

// Share of an Auto run spent on the staircase construction when the box one follows it (wasm:
// boxes need no supports and take about 0.75 of a staircase run on the shared models). With
// the surface-first fits, the calling thread's staircase card takes half of it, and its two
// cards (see designParallel) half the run.
constexpr double kStaircaseShare = 0.55;
// Where Auto's two extra cards start when none of the others beats the naive card: they take
// about a third of a run that makes them.
constexpr double kRescueShare = 2.0 / 3;
// How much more wrong (mismatchScore points) a mirror-symmetric card may be than the card it
// replaces: four cuts' worth.
constexpr double kMirrorAllowance = 4 * detail::kScorePerCut;

// No card depends on another: natively half of them are made on a second thread meanwhile;
// without threads (wasm) those are made when their results are asked for.
#ifndef POPCARD_THREADS
#define POPCARD_THREADS 0
#endif
constexpr std::launch kOtherThread = POPCARD_THREADS ? std::launch::async : std::launch::deferred;

}  // namespace

const char* constructionName(Construction construction) {
  switch (construction) {
    case Construction::Auto: return "auto";
    case Construction::Staircase: return "stairs";
    case Construction::Box: return "boxes";
  }
  return "unknown";
}

const char* vFoldsName(VFolds vFolds) { return vFolds == VFolds::Auto ? "auto" : "off"; }

std::optional<VFolds> vFoldsNamed(std::string_view name) {
  for (const VFolds v : {VFolds::Off, VFolds::Auto})
    if (name == vFoldsName(v)) return v;
  return std::nullopt;
}

std::optional<Construction> constructionNamed(std::string_view name) {
  for (const Construction c : {Construction::Auto, Construction::Staircase, Construction::Box})
    if (name == constructionName(c)) return c;
  return std::nullopt;
}

Result<Design> designParallel(const Maps45& maps, const Segmentation& segmentation, const Card& card,
                              const DesignOptions& options) {
  if (Status s = validate(maps, segmentation, card, options); !s.isOk()) return s;
  StageReporter reached(options.progress);
  const auto share = [&reached](double from, double to) -> DesignProgress {
    return [&reached, from, to](std::string_view stage, double fraction) { reached(stage, from + (to - from) * fraction); };
  };
  // The report's metrics: the default tolerances at the maps' pitch. The model's contours at
  // those serve the fit and the metrics of every card built here; where thin parts were
  // widened, the fit reads the widened maps' contours.
  FidelityOptions metrics;
  metrics.pitchMm = maps.pitchMm;
  const detail::ModelContours model = detail::modelContours(maps, metrics.contourDepthJumpMm, metrics.contourCreaseDeg);
  const detail::Widened widened = detail::widenThinParts(
      maps, segmentation, cellsFor(std::max(options.minPatchWidthMm, options.minFoldLengthMm), maps.pitchMm));
  const bool widen = widened.cells > 0;
  const FitInputs own{maps, segmentation, maps, segmentation};
  const FitInputs mirroredOwn{maps, segmentation, maps, segmentation, true};
  const FitInputs thick{widened.maps, widened.segmentation, maps, segmentation};
  const detail::SliceGuides guides = detail::sliceGuides(maps, model);
  const detail::OpeningGuides openingGuides = detail::openingGuides(maps);
  const detail::SliceGuides thickGuides =
      widen ? detail::sliceGuides(widened.maps, detail::modelContours(widened.maps, metrics.contourDepthJumpMm,
                                                                      metrics.contourCreaseDeg))
            : detail::SliceGuides{};
  const detail::OpeningGuides thickOpeningGuides = widen ? detail::openingGuides(widened.maps) : detail::OpeningGuides{};
  const DesignProgress silent = [](std::string_view, double) {};
  const auto fitted = [&](const FitInputs& inputs, const DesignOptions& fit, Construction construction,
                          const DesignProgress& progress, bool withSills,
                          const detail::Reservation& reserved = {}) -> Result<Design> {
    const bool thin = &inputs == &thick;
    const detail::SliceGuides& sliceGuides = thin ? thickGuides : guides;
    const detail::OpeningGuides& holeGuides = thin ? thickOpeningGuides : openingGuides;
    auto design = designConstruction(inputs, sliceGuides, holeGuides, card, fit, construction, withSills, progress, {}, reserved);
    if (!design.isOk()) return design;
    if (Status s = measure(design.value(), maps, model, card, metrics); !s.isOk()) return s;
    // A part the fit dropped whole may float (or jut out of the back): it can stand on a wall
    // down to the floor, which the fit priced too high to build. Its strips are tried again
    // carrying it, and the card that gets less wrong is kept.
    const std::vector<bool> carried = droppedColumns(design.value().report, segmentation, maps);
    if (carried.empty()) return design;
    auto again = designConstruction(inputs, sliceGuides, holeGuides, card, fit, construction, withSills, silent, carried,
                                    reserved);
    if (!again.isOk()) return again.status();
    if (Status s = measure(again.value(), maps, model, card, metrics); !s.isOk()) return s;
    if (mismatchScore(again.value().report) < mismatchScore(design.value().report)) return again;
    return design;
  };
  const auto measured = [&](const DesignOptions& fit, Construction construction, const DesignProgress& progress,
                            bool withSills = false, const detail::Reservation& reserved = {}) {
    return fitted(own, fit, construction, progress, withSills, reserved);
  };
  // Widening thin parts shows them, and costs what the widened cells and their cuts add (the
  // spider's many legs become more paper than spider): the widened fit is one more candidate,
  // kept only when it gets less wrong.
  const auto thicker = [&](Result<Design> design, Construction construction) -> Result<Design> {
    if (!widen || !design.isOk()) return design;
    auto other = fitted(thick, options, construction, silent, false);
    if (!other.isOk()) return other.status();
    if (mismatchScore(other.value().report) < mismatchScore(design.value().report)) return other;
    return design;
  };
  // VFolds::Auto: each v-structure the v-stage finds is tried on the card kept, with the same
  // fit and construction, and stays only if that card passes the checks and scores better.
  const auto withVStructures = [&](Design& kept) -> Status {
    if (options.vFolds != VFolds::Auto) return Status::ok();
    reached("v-folds", 0.97);
    detail::VStageSettings settings;
    settings.gapMm = options.gapMm;
    settings.minPatchWidthMm = options.minPatchWidthMm;
    settings.minFoldLengthMm = options.minFoldLengthMm;
    const detail::VStage stage = detail::findVStructures(maps, segmentation, card, settings);
    DesignReport& report = kept.report;
    const auto note = [&report](int32_t segmentId, double x0, double x1, std::string reason) {
      DesignChange ch;
      ch.kind = DesignChange::Kind::VStructure;
      ch.segmentId = segmentId;
      ch.xMinMm = x0, ch.xMaxMm = x1;
      ch.reason = std::move(reason);
      report.vCandidates.push_back(std::move(ch));
    };
    for (const detail::VRejection& r : stage.rejected) note(r.segmentId, r.xMinMm, r.xMaxMm, "not a v candidate: " + r.reason);
    DesignOptions fit = options;
    fit.surfaceMissCostMm = report.surfaceMissCostMm;
    fit.frontWeight = report.frontWeight;
    fit.stripGapMm = report.stripGapMm;
    std::vector<detail::VStructure> built;
    detail::Reservation reserved;
    reserved.columns.assign(size_t(maps.columns), false);
    reserved.shownDepthMm.assign(maps.depthMm.size(), std::nanf(""));
    for (const detail::VStructure& v : stage.structures) {
      const std::string where = (v.isPath() ? "v-path of " + std::to_string(v.pathAngles.alphaDeg.size()) + " v-structures"
                                             : std::string("v-structure")) +
                                " at x " + detail::mm(v.xOMm) + " mm (base angles " + detail::mm(v.omegaAlphaDeg) +
                                "/" + detail::mm(v.omegaBetaDeg) + " deg, heading " + (v.heading > 0 ? "+x" : "-x") + ")";
      detail::Reservation trial = reserved;
      const int i0 = std::max(0, int(std::floor(v.reservedMinMm / maps.pitchMm)));
      const int i1 = std::min(maps.columns - 1, int(std::ceil(v.reservedMaxMm / maps.pitchMm)) - 1);
      for (int i = i0; i <= i1; ++i) trial.columns[size_t(i)] = true;
      const detail::VView view = detail::viewVStructure(v, maps);
      for (size_t c = 0; c < view.shownDepthMm.size(); ++c)
        if (!std::isnan(view.shownDepthMm[c]) && !(view.shownDepthMm[c] <= trial.shownDepthMm[c]))
          trial.shownDepthMm[c] = view.shownDepthMm[c];
      // Only the rescue cards (beatBaselineStripGapMm) have their own strip gap, and sills.
      auto card2 = measured(fit, report.construction, silent, fit.stripGapMm != options.stripGapMm, trial);
      if (!card2.isOk()) return card2.status();
      Plan plan = card2.value().plan;
      std::string why;
      for (const detail::VStructure& w : built) {
        auto placed = detail::insertFound(plan, w);
        if (!placed.isOk()) why = placed.status().message();
        else plan = std::move(placed).value();
      }
      if (why.empty()) {
        auto placed = detail::insertFound(plan, v);
        if (!placed.isOk()) why = "the parallel card reaches into its interval (" + placed.status().message() + ")";
        else plan = std::move(placed).value();
      }
      CheckOptions checks;
      checks.minHingeLengthMm = options.minFoldLengthMm;
      checks.allowNonParallel = true;
      if (why.empty()) {
        auto fold = checkFoldability(plan, checks);
        if (!fold.isOk()) return fold.status();
        if (!fold.value().foldable())
          why = "the checks reject the card with it: " + fold.value().violations.front().message;
      }
      if (why.empty()) {
        auto stab = checkStability(plan, checks);
        if (!stab.isOk()) why = "the stability test cannot judge it: " + stab.status().message();
        else if (!stab.value().stable) why = std::to_string(stab.value().degreesOfFreedom) + " degrees of freedom left";
      }
      Design candidate = std::move(card2).value();
      candidate.plan = std::move(plan);
      candidate.report.patchCount = candidate.plan.patches.size();
      candidate.report.foldCount = candidate.plan.folds.size();
      candidate.report.cutCount = candidate.plan.cuts.size();
      if (why.empty()) {
        auto fidelity = detail::measureFidelity(candidate.plan, maps, card, metrics, model);
        if (!fidelity.isOk()) why = "its fidelity cannot be measured: " + fidelity.status().message();
        else candidate.report.fidelity = fidelity.value();
      }
      if (why.empty()) {
        auto strength = analyseStrength(candidate.plan, card.paper, options.strength);
        if (!strength.isOk()) why = "its strength cannot be analysed: " + strength.status().message();
        else candidate.strength = std::move(strength).value();
      }
      if (why.empty() && !(mismatchScore(candidate.report) <= mismatchScore(report) - 1))
        why = "the card scores no better with it (" + detail::mm(mismatchScore(candidate.report)) + " against " +
              detail::mm(mismatchScore(report)) + ")";
      if (!why.empty()) {
        note(v.segmentA, v.reservedMinMm, v.reservedMaxMm, where + " not kept: " + why);
        continue;
      }
      // Kept: the card is the candidate, with the structures so far.
      std::vector<DesignChange> candidates = std::move(report.vCandidates);
      const size_t count = report.vStructureCount + 1;
      const double exposed = report.exposedHoleAreaMm2 + view.exposedHoleAreaMm2;
      std::vector<DesignChange> structures;
      for (const DesignChange& ch : report.changes)
        if (ch.kind == DesignChange::Kind::VStructure) structures.push_back(ch);
      kept = std::move(candidate);
      report.vCandidates = std::move(candidates);
      report.vStructureCount = count;
      report.exposedHoleAreaMm2 = exposed;
      DesignChange ch;
      ch.kind = DesignChange::Kind::VStructure;
      ch.segmentId = v.segmentA;
      ch.xMinMm = v.reservedMinMm, ch.xMaxMm = v.reservedMaxMm;
      std::string shown = std::to_string(v.segmentA) + " and " + std::to_string(v.segmentB);
      if (v.isPath()) {
        shown.clear();
        for (int32_t segment : v.pathSegments) shown += (shown.empty() ? "" : ", ") + std::to_string(segment);
      }
      ch.reason = where + ", averaged by at most " + detail::mm(v.largestChangeDeg) + " deg, shows segments " + shown + "; " +
                  detail::mm(view.exposedHoleAreaMm2) + " mm^2 of its cut-out is see-through at 45 deg";
      structures.push_back(ch);
      report.changes.insert(report.changes.end(), structures.begin(), structures.end());
      report.foldable = report.stable = true;
      reserved = std::move(trial);
      built.push_back(v);
    }
    return Status::ok();
  };
  if (options.construction != Construction::Auto) {
    auto one = thicker(measured(options, options.construction, share(0, 1)), options.construction);
    if (!one.isOk()) return one;
    if (Status s = withVStructures(one.value()); !s.isOk()) return s;
    one.value().report.grade = gradeDesign(one.value().report);
    reached("done", 1);
    return one;
  }
  DesignOptions surfaceFirst = options;
  surfaceFirst.surfaceMissCostMm = options.surfaceFirstMissCostMm;
  surfaceFirst.frontWeight = options.surfaceFirstFrontWeight;
  const bool refit = options.surfaceFirstMissCostMm > 0 && (options.surfaceFirstMissCostMm != options.surfaceMissCostMm ||
                                                            options.surfaceFirstFrontWeight != options.frontWeight);
  // Natively two threads make the cards, each one staircase card and one box card, so that
  // they finish together (a staircase fit takes longer): the calling thread the default
  // staircases, then the surface-first boxes; the other the surface-first staircases, then the
  // default boxes (wasm, without threads: after the first two). Without the surface-first fit
  // each makes one default card. Progress is told on the calling thread: its staircases report
  // their stages, its boxes only that they start.
  const double stairsShare = refit ? kStaircaseShare / 2 : kStaircaseShare;
  const DesignProgress refitStarts = [&reached, stairsShare](std::string_view, double) {
    reached("refit", stairsShare);
  };
  auto others = std::async(kOtherThread, [&] {
    std::vector<Result<Design>> made;
    if (refit) made.push_back(measured(surfaceFirst, Construction::Staircase, silent));
    made.push_back(thicker(measured(options, Construction::Box, silent), Construction::Box));
    return made;
  });
  std::vector<Result<Design>> mine;
  mine.push_back(thicker(measured(options, Construction::Staircase, share(0, stairsShare)), Construction::Staircase));
  if (refit) mine.push_back(measured(surfaceFirst, Construction::Box, refitStarts));
  reached("compare", refit ? 0.5 : kStaircaseShare);
  std::vector<Result<Design>> theirs = others.get();
  // In the order ties keep them: staircases, the thesis' construction, before boxes, and the
  // default fit before the surface-first one.
  std::vector<Result<Design>> cards;
  cards.push_back(std::move(mine.front()));
  if (refit) cards.push_back(std::move(theirs.front()));
  cards.push_back(std::move(theirs.back()));
  if (refit) cards.push_back(std::move(mine.back()));
  for (const Result<Design>& candidate : cards)
    if (!candidate.isOk()) return candidate.status();
  const size_t rescueFrom = cards.size();
  std::optional<NaiveBar> bar;
  if (options.beatBaselineStripGapMm > 0) {
    // When no card clears the naive card's bar, two more are fitted with coarser strips (fewer
    // cuts) and sills (more surface).
    auto naive = designBaseline(maps, card);
    if (!naive.isOk()) return naive.status();
    auto naiveFidelity = detail::measureFidelity(naive.value(), maps, card, metrics, model);
    if (!naiveFidelity.isOk()) return naiveFidelity.status();
    bar = NaiveBar{naiveFidelity.value()};
    const auto clears = [&bar](const Result<Design>& candidate) { return bar->clearedBy(candidate.value().report); };
    const auto mendable = [&bar](const Result<Design>& candidate) { return bar->mendable(candidate.value().report); };
    if (std::none_of(cards.begin(), cards.end(), clears) && std::any_of(cards.begin(), cards.end(), mendable)) {
      reached("rescue", kRescueShare);
      DesignOptions coarse = options;
      coarse.stripGapMm = options.beatBaselineStripGapMm;
      auto staircases = std::async(kOtherThread, [&] { return measured(coarse, Construction::Staircase, silent, true); });
      Result<Design> boxes = measured(coarse, Construction::Box, silent, true);
      Result<Design> stairs = staircases.get();
      for (Result<Design>* extra : {&stairs, &boxes}) {
        if (!extra->isOk()) return extra->status();
        cards.push_back(std::move(*extra));
      }
    }
    for (Result<Design>& candidate : cards) candidate.value().report.beatsBaseline = clears(candidate);
  }
  // The closest card, of those that clear the bar when any does.
  size_t best = 0;
  for (size_t k = 1; k < cards.size(); ++k) {
    const DesignReport& r = cards[k].value().report;
    const DesignReport& b = cards[best].value().report;
    if (r.beatsBaseline != b.beatsBaseline ? r.beatsBaseline : mismatchScore(r) < mismatchScore(b)) best = k;
  }
  // A model that is its own mirror image gets the card kept, fitted again with its right half
  // the left's mirror image (issue 26), unless that gets more than kMirrorAllowance points more
  // wrong or loses the naive card's bar: the sweep from the left places the right half's cuts
  // and folds unlike the left's, which a visitor sees at once on a symmetric model.
  if (detail::mirrorSymmetric(maps)) {
    const DesignReport& b = cards[best].value().report;
    DesignOptions fit = options;
    fit.surfaceMissCostMm = b.surfaceMissCostMm;
    fit.frontWeight = b.frontWeight;
    fit.stripGapMm = b.stripGapMm;
    auto symmetric = fitted(mirroredOwn, fit, b.construction, silent, best >= rescueFrom);
    if (!symmetric.isOk()) return symmetric.status();
    DesignReport& r = symmetric.value().report;
    r.beatsBaseline = bar && bar->clearedBy(r);
    if ((r.beatsBaseline || !b.beatsBaseline) && mismatchScore(r) <= mismatchScore(b) + kMirrorAllowance)
      cards[best] = std::move(symmetric);
  }
  if (Status s = withVStructures(cards[best].value()); !s.isOk()) return s;
  reached("done", 1);
  cards[best].value().report.grade = gradeDesign(cards[best].value().report);
  return std::move(cards[best]);
}

Result<CardChoice> chooseCard(const Mesh& mesh, const Card& given, const DesignFromMeshOptions& options) {
  if (options.cardPreset.empty()) return CardChoice{given, {}};
  if (options.cardPreset == "auto") {
    auto pick = largestPreset(mesh, given.paper, options.placement, options.sheetWidthMm, options.sheetHeightMm);
    if (!pick.isOk()) return pick.status();
    return CardChoice{pick.value().preset.on(given.paper), pick.value().preset.name};
  }
  auto preset = cardPreset(options.cardPreset);
  if (!preset.isOk()) return preset.status();
  return CardChoice{preset.value().on(given.paper), preset.value().name};
}

Result<Design> designFromMesh(const Mesh& mesh, const Card& given, const DesignFromMeshOptions& options) {
  StageReporter reached(options.progress);
  reached("place", 0);
  auto chosen = chooseCard(mesh, given, options);
  if (!chosen.isOk()) return chosen.status();
  const Card& card = chosen.value().card;
  auto placed = placeOnCard(mesh, card, options.placement);
  if (!placed.isOk()) return placed.status();
  reached("maps", kPlacedShare);
  auto maps = render45(placed.value(), card, options.maps);
  if (!maps.isOk()) return maps.status();
  reached("segment", kMappedShare);
  auto segments = segment(maps.value(), options.segment);
  if (!segments.isOk()) return segments.status();
  DesignOptions design = options.design;
  if (options.progress)
    design.progress = [&reached](std::string_view stage, double fraction) {
      reached(stage, kSegmentedShare + (1 - kSegmentedShare) * fraction);
    };
  auto designed = designParallel(maps.value(), segments.value(), card, design);
  if (designed.isOk()) {
    DesignReport& report = designed.value().report;
    const auto& matrix = placed.value().modelToCardMm;
    report.modelToCardMm.assign(matrix.begin(), matrix.end());
    report.boundUsedPercent = placed.value().boundUsedPercent;
    report.cardPreset = chosen.value().preset;
    report.cardPresetAuto = options.cardPreset == "auto";
    report.grade = gradeDesign(report, measurePlacementFit(mesh, placed.value(), card));
  }
  return designed;
}

}  // namespace popcard
