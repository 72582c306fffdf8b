// The parallel designer's card builder (fit.h): one construction down the fallback ladder,
// the report of what it changed and gave up, and the card measured against the model.
#include "fit.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "plan_geometry.h"
#include "popcard/checks.h"
#include "popcard/plan_from_grid.h"

namespace popcard::detail {

namespace {

// Shares of a construction's run spent before a stage (the mean over the five shared models at
// the default options natively, 0.15-0.37 s each).
constexpr double kSlicedShare = 0.35, kStabilisedShare = 0.7, kCheckedShare = 0.85;

// A change over the columns [first, last] of a grid of this pitch.
DesignChange changeOverColumns(DesignChange::Kind kind, int first, int last, double pitchMm, std::string reason) {
  DesignChange ch;
  ch.kind = kind;
  ch.xMinMm = first * pitchMm;
  ch.xMaxMm = (last + 1) * pitchMm;
  ch.reason = std::move(reason);
  return ch;
}

void describe(const Plan& plan, const PlaneGrid& grid, const Patches& patches, DesignReport& r) {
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
                           : grid.keys[c] == kHoleKey ? std::max(0.0, (j + 0.5 - g.topRows) * g.pitchMm)
                                                              : cellDepthMm(g, grid.keys[c], j);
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
        std::to_string(k) + " of its " + std::to_string(s.cellCount) + " cells are within " + mm(gapMm) +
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

namespace {

// The fallback ladder, climbed while a rung's card cannot be proven rigid or fails the exact
// checks: the strips as the construction fits them; then the strips holding a patch that
// propagation could not prove rigid re-sliced as boxes B - H - V - F; then every strip a box.
// A box column is a 2-path with three distinct pins, so the last rung is stable patch by patch,
// and fusing equal planes across strips only adds rigidity. A card that fails the checks goes
// straight to the last rung.
enum class Rung : uint8_t { AsFitted, UnprovenStripsBoxed, AllStripsBoxed };
constexpr Rung kLadder[] = {Rung::AsFitted, Rung::UnprovenStripsBoxed, Rung::AllStripsBoxed};
constexpr size_t kRungs = sizeof(kLadder) / sizeof(kLadder[0]);

// On each rung, how the stabilised grid is finished, in the order tried; the first finish that
// passes the checks is kept. Coplanar extensions only take cells of B and F off their folds,
// and holes keep every fold and patch frame (cutHoles), so the first should pass; if the checks
// disagree all the same, the card is tried without holes, then without extensions. A finish
// without holes is tried only when the one with them cut some, and one with extensions only
// when they joined cells.
struct Finish {
  bool extend = false;
  bool holes = false;
};
constexpr Finish kFinishes[] = {{true, true}, {true, false}, {false, true}, {false, false}};

// The grid a climb ends on, its stabilisation and its checked plan, with what the finish changed.
struct Climbed {
  PlaneGrid grid;
  StabiliseOutcome outcome;
  Built built;  ///< valid
  std::vector<Hole> holes;
  std::vector<CellRegion> thin, openings;
};

// What every rung of one construction shares.
struct Ladder {
  const Maps45& maps;
  const SliceGuides& guides;
  const OpeningGuides& openingGuides;
  const GridShape& shape;
  const SliceSettings& slice;
  const SupportSettings& support;
  const CheckOptions& checks;
  const std::vector<Strip>& strips;
  const std::vector<std::vector<float>>& targets;  ///< sliceStrips' targets (empty: the medians)
  const std::vector<bool>& carry;
  const Reservation& reserved;
  bool mirror = false;
  double gapMm = 0;

  // Makes the strips of `rung` boxes (box[s]); whether any strip became one.
  bool boxStrips(Rung rung, const StabiliseOutcome& outcome, std::vector<bool>& box) const {
    bool more = false;
    for (size_t s = 0; s < strips.size(); ++s)
      for (int c = strips[s].first; c <= strips[s].last && !box[s]; ++c)
        if (rung == Rung::AllStripsBoxed || outcome.unstableColumn[size_t(c)]) box[s] = more = true;
    return more;
  }

  // The strips sliced (box[s]: as a box), their reserved columns plain back and floor, and
  // supports added until propagation proves every patch rigid or the rounds run out.
  void sliceAndStabilise(const std::vector<bool>& box, Climbed& out, const DesignProgress& reached) const {
    out.grid = sliceStrips(maps, guides, shape, strips, box, slice, carry, targets);
    // A mirror-symmetric model's right half is its left half mirrored, supports included while
    // they still prove every patch rigid.
    if (mirror) mirrorLeftHalf(out.grid);
    for (int i = 0; i < int(reserved.columns.size()); ++i)
      if (reserved.columns[size_t(i)])
        for (int j = 0; j < shape.rows; ++j)
          out.grid.keys[shape.cell(i, j)] = j < shape.topRows ? kBackKey : kFloorKey;
    reached(designStageName(DesignStage::Stabilise), kSlicedShare);
    out.outcome = stabilise(out.grid, strips, support);
    if (mirror && out.outcome.proven && !out.outcome.supports.empty()) {
      PlaneGrid mirrored = out.grid;
      mirrorLeftHalf(mirrored);
      StabiliseOutcome again = stabilise(mirrored, strips, support);
      if (again.proven) {
        out.grid = std::move(mirrored);
        again.supports.insert(again.supports.begin(), out.outcome.supports.begin(), out.outcome.supports.end());
        out.outcome = std::move(again);
      }
    }
  }

  // The first of kFinishes of out.grid that passes the checks, into out; when none does, out
  // holds the last one tried.
  Status finish(Climbed& out) const {
    const PlaneGrid stabilised = std::move(out.grid);
    PlaneGrid extended = stabilised;
    Extension extension = extendCoplanar(extended, maps, gapMm);
    out.thin = std::move(extension.thin);
    bool cut = false;  // the last finish with holes cut some
    for (const Finish& f : kFinishes) {
      if ((f.extend && extension.joinedCells == 0) || (!f.holes && !cut)) continue;
      out.grid = f.extend ? extended : stabilised;
      out.holes.clear();
      if (f.holes) {
        out.holes = cutHoles(out.grid, maps, openingGuides, gapMm);
        cut = !out.holes.empty();
      }
      auto built = buildChecked(out.grid, checks);
      if (!built.isOk()) return built.status();
      out.built = std::move(built).value();
      out.openings = f.extend ? extension.openings : std::vector<CellRegion>{};
      if (out.built.valid) break;
    }
    return Status::ok();
  }

  // Climbs from the first rung with `box` (the strips the construction makes boxes) to the
  // first card that passes the checks; box ends as the strips that became boxes. Internal when
  // even the last rung fails them (a bug).
  Result<Climbed> climb(std::vector<bool>& box, const DesignProgress& reached) const {
    Climbed out;
    for (size_t rung = 0;;) {
      sliceAndStabilise(box, out, reached);
      const bool last = rung + 1 == kRungs;
      if (!out.outcome.proven && !last && boxStrips(kLadder[rung + 1], out.outcome, box)) {
        ++rung;
        continue;
      }
      reached(designStageName(DesignStage::Checks), kStabilisedShare);
      if (Status s = finish(out); !s.isOk()) return s;
      if (out.built.valid) return out;
      if (last) return Status(ErrorCode::Internal, "the box fallback failed the checks: " + out.built.why);
      boxStrips(Rung::AllStripsBoxed, out.outcome, box);
      rung = kRungs - 1;
    }
  }
};

// One construction, start to finish (validated options, the fit's weights `costs`): its stages
// go to `reached` with fractions of its own run. The strips over any of carryColumns (empty: none) carry floating
// parts (sliceStrips). withSills adds sills (addSills) to the openings. The columns of
// reserved.columns (empty: none) are plain back and floor, for v-structures (vstage.h), whose
// paper shows reserved.shownDepthMm to the report's segment losses. perSegment slices per
// segment (segmentStrips, segmentTargets) instead of chooseStrips and the rows' medians.
Result<Design> designConstruction(const FitInputs& inputs, const SliceGuides& guides,
                                  const OpeningGuides& openingGuides, const Card& card, const DesignOptions& options,
                                  const DesignTuning& costs, Construction construction, bool withSills, bool perSegment,
                                  const DesignProgress& reached, const std::vector<bool>& carryColumns = {},
                                  const Reservation& reserved = {}) {
  const Maps45& maps = inputs.maps;
  const Segmentation& segmentation = inputs.segmentation;
  reached(designStageName(DesignStage::Slice), 0);
  const double p = maps.pitchMm;
  GridShape shape;
  shape.columns = maps.columns;
  shape.rows = maps.rows;
  shape.pitchMm = p;
  shape.topRows = int(std::lround(card.backHeightMm / p));
  shape.closedCells = int(std::floor(card.closedLimitMm() / p + 1e-9));
  // A strip narrower than l_min would have folds that are no hinge.
  shape.minWidthCells = cellsFor(std::max(options.minPatchWidthMm, options.minFoldLengthMm), p);

  SliceSettings slice{options.gapMm,         costs.stripGapMm,     costs.bandCostMm2,
                      costs.coherenceCostMm, costs.frontWeight,    costs.surfaceMissCostMm,
                      costs.contourCostMm2,  costs.cutCostMm2};
  SupportSettings support{cellsFor(options.supportWidthMm, p),
                                  options.minFoldLengthMm > 0 ? cellsFor(options.minFoldLengthMm, p) : 0,
                                  options.maxSupportRounds};
  const bool mirror = inputs.mirror;
  std::vector<Strip> chosen = perSegment ? segmentStrips(maps, segmentation, shape, slice)
                                         : chooseStrips(maps, segmentation, shape, slice);
  if (mirror) chosen = mirroredStrips(chosen, shape.columns);
  const std::vector<Strip> strips = splitAtReservations(std::move(chosen), reserved.columns);
  const std::vector<std::vector<float>> targets =
      perSegment ? segmentTargets(maps, segmentation, shape, strips) : std::vector<std::vector<float>>{};
  const bool boxesChosen = construction == Construction::Box;
  std::vector<bool> carry;
  if (!carryColumns.empty())
    for (const Strip& strip : strips)
      carry.push_back(std::any_of(carryColumns.begin() + strip.first, carryColumns.begin() + strip.last + 1,
                                  [](bool carried) { return carried; }));
  CheckOptions checks;
  checks.minHingeLengthMm = options.minFoldLengthMm;

  std::vector<bool> box(strips.size(), boxesChosen);
  const Ladder ladder{maps,   guides,  openingGuides, shape,  slice,       support, checks,
                      strips, targets, carry,         reserved, mirror, options.gapMm};
  auto climbed = ladder.climb(box, reached);
  if (!climbed.isOk()) return climbed.status();
  PlaneGrid& grid = climbed.value().grid;
  const StabiliseOutcome& outcome = climbed.value().outcome;
  Built& built = climbed.value().built;
  const std::vector<Hole>& holes = climbed.value().holes;
  const std::vector<CellRegion>& thin = climbed.value().thin;
  const std::vector<CellRegion>& openings = climbed.value().openings;
  // Sills only change cells in and under an opening; a card they leave unproven keeps none.
  std::vector<Sill> sills;
  if (withSills && !holes.empty()) {
    PlaneGrid withFlaps = grid;
    std::vector<Sill> added = addSills(withFlaps, maps, mirror);
    if (!added.empty()) {
      auto rebuilt = buildChecked(withFlaps, checks);
      if (!rebuilt.isOk()) return rebuilt.status();
      if (rebuilt.value().valid) {
        grid = std::move(withFlaps);
        built = std::move(rebuilt).value();
        sills = std::move(added);
      }
    }
  }
  // Thesis 5.2.2: weak patches get supports; the result is analysed again either way.
  reached(designStageName(DesignStage::Strength), kCheckedShare);
  auto analysis = analyseStrength(built.plan, card.paper, options.strength);
  if (!analysis.isOk()) return analysis.status();
  StrengthReport strength = std::move(analysis).value();
  const size_t weakBefore = strength.weakCount;
  std::vector<Strengthening> strengthened;
  if (options.weakPatches == WeakPatchMode::Correct && weakBefore > 0) {
    const StrengthenSettings settings{options.strength,        card.paper,         options.correction,
                                              options.maxCorrectionRounds, support.widthCells, checks};
    auto added = strengthen(grid, built, strength, settings);
    if (!added.isOk()) return added.status();
    strengthened = std::move(added).value();
  }
  const Patches& patches = built.patches;
  size_t smoothedHoles = 0;
  Plan plan = smoothHoleOutlines(built.plan, maps, checks, smoothedHoles);
  // A sill's post and flap sides run on along an opening's sides: one cut each, as the FOLD
  // reader also draws them.
  plan.cuts = straightCuts(plan.cuts);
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
  if (inputs.blocked)
    for (const CellRegion& b : *inputs.blocked) {
      // Shown when a patch shows most of the part's columns' model cells within the gap.
      size_t cells = 0, shown = 0;
      for (int i = b.first; i <= b.last; ++i)
        for (int j = 0; j < shape.rows; ++j) {
          const size_t c = shape.cell(i, j);
          if (!inputs.modelMaps.hitsModel(i, j) || grid.keys[c] == kHoleKey) continue;
          ++cells;
          shown += std::fabs(cellDepthMm(shape, grid.keys[c], j) - double(inputs.modelMaps.depthMm[c])) <= options.gapMm;
        }
      if (2 * shown >= cells) continue;
      r.changes.push_back(changeOverColumns(
          DesignChange::Kind::Dropped, b.first, b.last, p,
          "a part thinner than the minimum patch width (" + mm(shape.minWidthCells * p) +
              " mm) that cannot be drawn that wide without touching another part or the card's edge (" +
              std::to_string(b.cells) + " cells)"));
    }
  for (const CellRegion& t : thin)
    r.changes.push_back(changeOverColumns(
        DesignChange::Kind::Dropped, t.first, t.last, p,
        std::to_string(t.cells) + " cells in the plane of a patch beside them are thinner than the minimum patch width (" +
            mm(shape.minWidthCells * p) + " mm): the card cannot cut them"));
  for (const Support& s : outcome.supports) {
    r.changes.push_back(changeOverColumns(
        s.leg ? DesignChange::Kind::Leg : DesignChange::Kind::Beam, s.first, s.last, p,
        s.leg ? "a V patch on a chain of more than two patches extended down to the floor"
              : "an H patch on a chain of more than two patches extended back to the back"));
    (s.leg ? r.legCount : r.beamCount) += 1;
  }
  for (const CellRegion& o : openings)
    r.changes.push_back(changeOverColumns(DesignChange::Kind::Hole, o.first, o.last, p,
                                          "cut out: a thin feature joined beside it walls it off, and the model shows "
                                          "the back or floor there (" +
                                              std::to_string(o.cells) + " cells)"));
  r.holeCount += openings.size();
  for (const Hole& h : holes) {
    r.changes.push_back(changeOverColumns(
        DesignChange::Kind::Hole, h.first, h.last, p,
        "cut out: the model shows the back or floor through it (" + std::to_string(h.cells) + " cells)"));
    ++r.holeCount;
  }
  for (const Sill& sill : sills)
    r.changes.push_back(changeOverColumns(
        DesignChange::Kind::Sill, sill.first, sill.last, p,
        "a flap folded back from under an opening, " + mm(sill.heightMm) +
            " mm high, shows the surface seen through it; a post " + mm(sill.backDepthMm) +
            " mm in front of the back, at x " + mm(sill.postFirst * p) + "-" +
            mm((sill.postLast + 1) * p) + " mm, holds it (" + std::to_string(sill.cells) + " cells changed)"));
  for (const Strengthening& st : strengthened) {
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
  r.segmentSliced = perSegment;
  r.surfaceMissCostMm = costs.surfaceMissCostMm;
  r.frontWeight = costs.frontWeight;
  r.stripGapMm = costs.stripGapMm;
  design.plan = std::move(plan);
  design.strength = std::move(strength);
  return design;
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

// The metrics of the report; `model` is modelContours at `metrics`.
Status measure(Design& design, const Maps45& maps, const ModelContours& model, const Card& card,
               const FidelityOptions& metrics) {
  auto fidelity = measureFidelity(design.plan, maps, card, metrics, model);
  if (!fidelity.isOk()) return fidelity.status();
  design.report.fidelity = fidelity.value();
  return Status::ok();
}

}  // namespace

Fitter::Fitter(const Maps45& maps, const Segmentation& segmentation, const Card& card, const DesignOptions& options)
    : maps_(maps),
      segmentation_(segmentation),
      card_(card),
      options_(options),
      metrics_([&maps] {
        FidelityOptions metrics;
        metrics.pitchMm = maps.pitchMm;
        return metrics;
      }()),
      model_(modelContours(maps, metrics_.contourDepthJumpMm, metrics_.contourCreaseDeg)),
      widened_(widenThinParts(maps, segmentation,
                              cellsFor(std::max(options.minPatchWidthMm, options.minFoldLengthMm), maps.pitchMm))),
      widen_(widened_.cells > 0),
      guides_(sliceGuides(maps, model_)),
      openingGuides_(openingGuides(maps)),
      // Where thin parts were widened, the fit reads the widened maps' contours.
      thickGuides_(widen_ ? sliceGuides(widened_.maps, modelContours(widened_.maps, metrics_.contourDepthJumpMm,
                                                                     metrics_.contourCreaseDeg))
                          : SliceGuides{}),
      thickOpeningGuides_(widen_ ? openingGuides(widened_.maps) : OpeningGuides{}) {}

Result<Design> Fitter::build(const Fit& fit, const DesignProgress& progress) const {
  auto design = fitted(fit.mirrored ? mirroredOwn_ : own_, fit, progress);
  // Widening thin parts shows them, and costs what the widened cells and their cuts add (the
  // spider's many legs become more paper than spider): the widened fit is one more card, kept
  // only when it gets less wrong.
  if (!fit.alsoWidened || !widen_ || !design.isOk()) return design;
  auto other = fitted(thick_, fit, [](std::string_view, double) {});
  if (!other.isOk()) return other.status();
  if (mismatchScore(other.value().report) < mismatchScore(design.value().report)) return other;
  return design;
}

Result<Design> Fitter::fitted(const FitInputs& inputs, const Fit& fit, const DesignProgress& progress) const {
  const bool thin = &inputs == &thick_;
  const SliceGuides& slicing = thin ? thickGuides_ : guides_;
  const OpeningGuides& holeGuides = thin ? thickOpeningGuides_ : openingGuides_;
  auto design = designConstruction(inputs, slicing, holeGuides, card_, options_, fit.costs, fit.construction, fit.sills,
                                   fit.perSegment, progress, {}, fit.reserved);
  if (!design.isOk()) return design;
  if (Status s = measure(design.value(), maps_, model_, card_, metrics_); !s.isOk()) return s;
  // A part the fit dropped whole may float (or jut out of the back): it can stand on a wall
  // down to the floor, which the fit priced too high to build. Its strips are tried again
  // carrying it, and the card that gets less wrong is kept.
  const std::vector<bool> carried = droppedColumns(design.value().report, segmentation_, maps_);
  if (carried.empty()) return design;
  auto again = designConstruction(inputs, slicing, holeGuides, card_, options_, fit.costs, fit.construction, fit.sills,
                                  fit.perSegment, [](std::string_view, double) {}, carried, fit.reserved);
  if (!again.isOk()) return again.status();
  if (Status s = measure(again.value(), maps_, model_, card_, metrics_); !s.isOk()) return s;
  if (mismatchScore(again.value().report) < mismatchScore(design.value().report)) return again;
  return design;
}

}  // namespace popcard::detail
