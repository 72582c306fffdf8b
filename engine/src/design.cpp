// The designer's driver: designParallel lists the candidate cards (detail::Fit), builds them
// (detail::Fitter::build, design/parallel/fit.cpp: slice -> connect -> stabilise -> plan ->
// exact checks, down the fallback ladder) and keeps one (choose), then runs the v-stage on it;
// no plan that fails checkFoldability or checkStability is ever returned. designFromMesh runs
// the stages before it.
//
// Construction::Auto builds staircase and box cards, each with the default costs and surface
// first, and keeps the card the metrics of fidelity.h score better: on rounded shapes the
// supports a staircase needs cut steps out of its silhouette, and the plain boxes show the
// model better.
#include "popcard/design.h"

#include <algorithm>
#include <cmath>
#include <future>
#include <optional>
#include <string>
#include <utility>

#include "design/parallel/fit.h"
#include "design/score.h"
#include "plan_geometry.h"
#include "design/vfold/vstage.h"
#include "popcard/baseline.h"
#include "popcard/checks.h"
#include "popcard/fidelity.h"
#include "popcard/grade.h"

namespace popcard {

double mismatchScore(const DesignReport& report) {
  const FidelityReport& f = report.fidelity;
  return detail::weightedMismatch(f.volumeDifferencePercent, f, report.featuresShownPercent) +
         detail::kScorePerCut * double(f.cutCount);
}

namespace {

using detail::Fit;
using detail::Fitter;

// The staircase DP's size, rows x states x w_min: at most 100 million steps per strip, the
// default card down to a pitch of about 0.1 mm. Its back pointers, 4 bytes per row and state,
// take a w_min-th of that.
constexpr double kMaxDpSteps = 1e8;

Status invalid(const std::string& message) { return Status(ErrorCode::InvalidArgument, message); }

bool inRange(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

// Shares of the run's time spent before a stage, the mean over the five shared models at the
// default options natively: designFromMesh's, whose designParallel part starts at
// kSegmentedShare.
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
  if (!inRange(o.tuning.stripGapMm, 0.01, 50)) return invalid("DesignTuning.stripGapMm must be in [0.01, 50] mm");
  if (!inRange(o.tuning.bandCostMm2, 0, 1e4)) return invalid("DesignTuning.bandCostMm2 must be in [0, 1e4] mm^2");
  if (!inRange(o.tuning.coherenceCostMm, 0, 100)) return invalid("DesignTuning.coherenceCostMm must be in [0, 100] mm");
  if (!inRange(o.tuning.frontWeight, 0, 100)) return invalid("DesignTuning.frontWeight must be in [0, 100]");
  if (!inRange(o.tuning.surfaceMissCostMm, 0, 100))
    return invalid("DesignTuning.surfaceMissCostMm must be in [0, 100] mm");
  if (!inRange(o.tuning.surfaceFirstMissCostMm, 0, 100))
    return invalid("DesignTuning.surfaceFirstMissCostMm must be in [0, 100] mm");
  if (!inRange(o.tuning.surfaceFirstFrontWeight, 0, 100))
    return invalid("DesignTuning.surfaceFirstFrontWeight must be in [0, 100]");
  if (!inRange(o.tuning.contourCostMm2, 0, 1e4)) return invalid("DesignTuning.contourCostMm2 must be in [0, 1e4] mm^2");
  if (!inRange(o.tuning.cutCostMm2, 0, 1e4)) return invalid("DesignTuning.cutCostMm2 must be in [0, 1e4] mm^2");
  if (o.tuning.beatBaselineStripGapMm != 0 && !inRange(o.tuning.beatBaselineStripGapMm, 0.01, 50))
    return invalid("DesignTuning.beatBaselineStripGapMm must be 0 or in [0.01, 50] mm");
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
                             detail::cellsFor(std::max(o.minPatchWidthMm, o.minFoldLengthMm), p);
  if (double(maps.rows) * stepsPerRow > kMaxDpSteps)
    return Status(ErrorCode::TooLarge, "the pitch " + std::to_string(p) +
                                           " mm is too fine for the designer on this card (over " +
                                           std::to_string(kMaxDpSteps / 1e6) + " million DP steps per strip)");
  return Status::ok();
}

// The bar Auto's cards should clear: the naive card's (baseline.h) surface difference, contour
// differences in both views and cut count, each beaten (DesignTuning::beatBaselineStripGapMm).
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

// Which thread builds a card: the calling one, or natively a second one meanwhile (wasm, which
// has no threads: after the calling thread's cards).
enum class Lane : uint8_t { Calling, Other };

// A card to build, where, and what it tells of its progress.
struct Candidate {
  Fit fit;
  Lane lane = Lane::Calling;
  DesignProgress progress;
};

// The cards of `candidates`, in their order; afterCalling (if any) runs once the calling
// thread's cards are built. No card depends on another.
std::vector<Result<Design>> buildAll(const Fitter& fitter, const std::vector<Candidate>& candidates,
                                     const std::function<void()>& afterCalling = {}) {
  const auto buildLane = [&](Lane lane) {
    std::vector<Result<Design>> made;
    for (const Candidate& c : candidates)
      if (c.lane == lane) made.push_back(fitter.build(c.fit, c.progress));
    return made;
  };
  auto others = std::async(kOtherThread, buildLane, Lane::Other);
  std::vector<Result<Design>> mine = buildLane(Lane::Calling);
  if (afterCalling) afterCalling();
  std::vector<Result<Design>> theirs = others.get();
  std::vector<Result<Design>> cards;
  size_t m = 0, t = 0;
  for (const Candidate& c : candidates) cards.push_back(std::move(c.lane == Lane::Calling ? mine[m++] : theirs[t++]));
  return cards;
}

// Drops the cards that could not be made, with their candidates (in step); the first failure
// when none was made.
Status keepMade(std::vector<Result<Design>>& cards, std::vector<Candidate>& candidates) {
  Status first = Status::ok();
  size_t kept = 0;
  for (size_t k = 0; k < cards.size(); ++k) {
    if (!cards[k].isOk()) {
      if (first.isOk()) first = cards[k].status();
      continue;
    }
    if (kept != k) {
      cards[kept] = std::move(cards[k]);
      candidates[kept] = std::move(candidates[k]);
    }
    ++kept;
  }
  if (kept == 0) return first;
  cards.erase(cards.begin() + std::ptrdiff_t(kept), cards.end());
  candidates.erase(candidates.begin() + std::ptrdiff_t(kept), candidates.end());
  return Status::ok();
}

// The card kept: the closest (mismatchScore), of those that clear the naive card's bar when any
// does; a tie keeps the earlier card.
size_t choose(const std::vector<Result<Design>>& cards) {
  size_t best = 0;
  for (size_t k = 1; k < cards.size(); ++k) {
    const DesignReport& r = cards[k].value().report;
    const DesignReport& b = cards[best].value().report;
    if (r.beatsBaseline != b.beatsBaseline ? r.beatsBaseline : mismatchScore(r) < mismatchScore(b)) best = k;
  }
  return best;
}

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

// designParallel's work; the public entry at the end of the file guards it (status.h guarded).
static Result<Design> designParallelUnguarded(const Maps45& maps, const Segmentation& segmentation, const Card& card,
                                              const DesignOptions& options) {
  if (Status s = validate(maps, segmentation, card, options); !s.isOk()) return s;
  StageReporter reached(options.progress);
  const auto share = [&reached](double from, double to) -> DesignProgress {
    return [&reached, from, to](std::string_view stage, double fraction) { reached(stage, from + (to - from) * fraction); };
  };
  const Fitter fitter(maps, segmentation, card, options);
  const FidelityOptions& metrics = fitter.metrics();
  const detail::ModelContours& model = fitter.model();
  const DesignProgress silent = [](std::string_view, double) {};
  // VFolds::Auto: each v-structure the v-stage finds is tried on the card kept, with the same
  // fit and construction, and stays only if that card passes the checks and scores better.
  const auto withVStructures = [&](Design& kept, const Fit& keptFit) -> Status {
    if (options.vFolds != VFolds::Auto) return Status::ok();
    reached(designStageName(DesignStage::VFolds), 0.97);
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
    // The kept card's fit, on the model's own maps.
    Fit fit = keptFit;
    fit.alsoWidened = fit.mirrored = false;
    std::vector<detail::VStructure> built;
    detail::Reservation reserved;
    reserved.columns.assign(size_t(maps.columns), false);
    reserved.shownDepthMm.assign(maps.depthMm.size(), std::nanf(""));
    for (const detail::VStructure& v : stage.structures) {
      const std::string where = (v.isPath() ? "v-path of " + std::to_string(v.pathAngles.alphaDeg.size()) + " v-structures"
                                             : std::string("v-structure")) +
                                (v.levelsSplit ? " (its levels adjusted one by one, spec 5.4)" : "") +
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
      fit.reserved = trial;
      auto card2 = fitter.build(fit, silent);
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
  // The cards, in the order ties keep them. Staircase or Box alone: that construction's card,
  // also fitted to the thin parts widened. Auto: each construction with the default costs (and
  // widened), staircases, the thesis' construction, before boxes, and each again surface first
  // after its default fit (DesignTuning::surfaceFirstMissCostMm), unless that fit equals the
  // default one.
  const bool autoConstruction = options.construction == Construction::Auto;
  const DesignTuning& tuning = options.tuning;
  DesignTuning surfaceFirst = tuning;
  surfaceFirst.surfaceMissCostMm = tuning.surfaceFirstMissCostMm;
  surfaceFirst.frontWeight = tuning.surfaceFirstFrontWeight;
  const bool refit = autoConstruction && tuning.surfaceFirstMissCostMm > 0 &&
                     (tuning.surfaceFirstMissCostMm != tuning.surfaceMissCostMm ||
                      tuning.surfaceFirstFrontWeight != tuning.frontWeight);
  const auto fit = [](const DesignTuning& costs, Construction construction, bool widened, bool sills = false) {
    Fit f;
    f.costs = costs;
    f.construction = construction;
    f.alsoWidened = widened;
    f.sills = sills;
    return f;
  };
  // Natively two threads make Auto's cards, each one staircase card and one box card, so that
  // they finish together (a staircase fit takes longer): the calling thread the default
  // staircases, then the surface-first boxes; the other the surface-first staircases, then the
  // default boxes, then the per-segment boxes. Without the surface-first fit each makes one
  // default card (and the other the per-segment one). Progress is told
  // on the calling thread: its staircases report their stages, its boxes only that they start.
  const double stairsShare = refit ? kStaircaseShare / 2 : kStaircaseShare;
  const DesignProgress refitStarts = [&reached, stairsShare](std::string_view, double) {
    reached(designStageName(DesignStage::Refit), stairsShare);
  };
  std::vector<Candidate> candidates;
  if (!autoConstruction) {
    candidates.push_back({fit(tuning, options.construction, true), Lane::Calling, share(0, 1)});
  } else {
    candidates.push_back({fit(tuning, Construction::Staircase, true), Lane::Calling, share(0, stairsShare)});
    if (refit) candidates.push_back({fit(surfaceFirst, Construction::Staircase, false), Lane::Other, silent});
    candidates.push_back({fit(tuning, Construction::Box, true), Lane::Other, silent});
    if (refit) candidates.push_back({fit(surfaceFirst, Construction::Box, false), Lane::Calling, refitStarts});
    // The per-segment card (segment_slice.cpp), last, so that a tie keeps a strip-fit card; a
    // mirror-symmetric model's is mirrored from the start, as the card kept would be. Boxes
    // only: on the shared and assimp models the per-segment staircases never won (the bunny's
    // came within 3 points), and without threads (wasm) each took a sixth of the run.
    Fit segmented = fit(tuning, Construction::Box, false);
    segmented.perSegment = true;
    segmented.mirrored = detail::mirrorSymmetric(maps);
    candidates.push_back({segmented, Lane::Other, silent});
  }
  std::vector<Result<Design>> cards = buildAll(fitter, candidates, [&] {
    if (autoConstruction) reached(designStageName(DesignStage::Compare), refit ? 0.5 : kStaircaseShare);
  });
  // A candidate whose every rung fails the checks (a rare combination of widened or per-segment
  // strips) is left out; the design fails only when no card is left.
  if (Status s = keepMade(cards, candidates); !s.isOk()) return s;
  std::optional<NaiveBar> bar;
  if (autoConstruction && tuning.beatBaselineStripGapMm > 0) {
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
      reached(designStageName(DesignStage::Rescue), kRescueShare);
      DesignTuning coarse = tuning;
      coarse.stripGapMm = tuning.beatBaselineStripGapMm;
      const std::vector<Candidate> rescue{{fit(coarse, Construction::Staircase, false, true), Lane::Other, silent},
                                          {fit(coarse, Construction::Box, false, true), Lane::Calling, silent}};
      std::vector<Result<Design>> extra = buildAll(fitter, rescue);
      for (size_t k = 0; k < extra.size(); ++k)
        if (extra[k].isOk()) {
          cards.push_back(std::move(extra[k]));
          candidates.push_back(rescue[k]);
        }
    }
    for (Result<Design>& candidate : cards) candidate.value().report.beatsBaseline = clears(candidate);
  }
  const size_t best = choose(cards);
  Fit keptFit = candidates[best].fit;
  // A model that is its own mirror image gets the card kept, fitted again with its right half
  // the left's mirror image (issue 26), unless that gets more than kMirrorAllowance points more
  // wrong or loses the naive card's bar: the sweep from the left places the right half's cuts
  // and folds unlike the left's, which a visitor sees at once on a symmetric model. The
  // per-segment card of such a model is mirrored already.
  if (autoConstruction && detail::mirrorSymmetric(maps) && !keptFit.mirrored) {
    const DesignReport& b = cards[best].value().report;
    Fit mirrored = keptFit;
    mirrored.mirrored = true;
    mirrored.alsoWidened = false;
    auto symmetric = fitter.build(mirrored, silent);
    DesignReport* r = symmetric.isOk() ? &symmetric.value().report : nullptr;
    if (r) r->beatsBaseline = bar && bar->clearedBy(*r);
    if (r && (r->beatsBaseline || !b.beatsBaseline) && mismatchScore(*r) <= mismatchScore(b) + kMirrorAllowance) {
      cards[best] = std::move(symmetric);
      keptFit = std::move(mirrored);
    }
  }
  if (Status s = withVStructures(cards[best].value(), keptFit); !s.isOk()) return s;
  reached(designStageName(DesignStage::Done), 1);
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

namespace {

// Issue 27, the largest placement the card allows: the auto-fit's second candidate. At 0.95 of
// the closed card's bound and above, the convex corners of boxes and steps over a rounded top
// stand past the bound, which V5 forbids, so rounded models lose their best planes (docs/grade.md,
// "Placement and card"); compact, boxy ones do not. At 0.95 a card is fitted too, with the
// construction and fit of the first, and kept when it gets less wrong.
constexpr double kLargerFitMargin = 0.95;

struct PlacedDesign {
  PlacedMesh placed;
  Maps45 maps;
  Design design;
};

Result<PlacedDesign> designPlaced(const Mesh& mesh, const Card& card, const DesignFromMeshOptions& options,
                                  const PlacementOptions& placement, const DesignOptions& design,
                                  StageReporter& reached) {
  auto placed = placeOnCard(mesh, card, placement);
  if (!placed.isOk()) return placed.status();
  reached(designStageName(DesignStage::Maps), kPlacedShare);
  auto maps = render45(placed.value(), card, options.maps);
  if (!maps.isOk()) return maps.status();
  reached(designStageName(DesignStage::Segment), kMappedShare);
  auto segments = segment(maps.value(), options.segment);
  if (!segments.isOk()) return segments.status();
  auto designed = designParallel(maps.value(), segments.value(), card, design);
  if (!designed.isOk()) return designed.status();
  return PlacedDesign{std::move(placed).value(), std::move(maps).value(), std::move(designed).value()};
}

}  // namespace

static Result<Design> designFromMeshUnguarded(const Mesh& mesh, const Card& given, const DesignFromMeshOptions& options) {
  StageReporter reached(options.progress);
  reached(designStageName(DesignStage::Place), 0);
  auto chosen = chooseCard(mesh, given, options);
  if (!chosen.isOk()) return chosen.status();
  const Card& card = chosen.value().card;
  DesignOptions design = options.design;
  if (options.progress)
    design.progress = [&reached](std::string_view stage, double fraction) {
      reached(stage, kSegmentedShare + (1 - kSegmentedShare) * fraction);
    };
  auto first = designPlaced(mesh, card, options, options.placement, design, reached);
  if (!first.isOk()) return first.status();
  PlacedDesign kept = std::move(first).value();
  // Only Auto's card, on maps that are not their own mirror image (a fit of one construction
  // is not mirrored; Auto's card of such a model is).
  const bool autoFit = options.placement.scale == 0 && options.placement.fitMargin < kLargerFitMargin;
  if (autoFit && options.design.construction == Construction::Auto && !detail::mirrorSymmetric(kept.maps)) {
    const DesignReport& b = kept.design.report;
    PlacementOptions larger = options.placement;
    larger.fitMargin = kLargerFitMargin;
    DesignOptions fit = options.design;
    fit.progress = {};
    fit.construction = b.construction;
    fit.tuning.surfaceMissCostMm = b.surfaceMissCostMm;
    fit.tuning.frontWeight = b.frontWeight;
    fit.tuning.stripGapMm = b.stripGapMm;
    const DesignProgress none;
    StageReporter silent(none);
    auto second = designPlaced(mesh, card, options, larger, fit, silent);
    if (!second.isOk()) return second.status();
    DesignReport& r = second.value().design.report;
    if (options.design.tuning.beatBaselineStripGapMm > 0) {
      auto naive = designBaseline(second.value().maps, card);
      if (!naive.isOk()) return naive.status();
      FidelityOptions metrics;
      metrics.pitchMm = second.value().maps.pitchMm;
      const detail::ModelContours model =
          detail::modelContours(second.value().maps, metrics.contourDepthJumpMm, metrics.contourCreaseDeg);
      auto naiveFidelity = detail::measureFidelity(naive.value(), second.value().maps, card, metrics, model);
      if (!naiveFidelity.isOk()) return naiveFidelity.status();
      r.beatsBaseline = NaiveBar{naiveFidelity.value()}.clearedBy(r);
    }
    if ((r.beatsBaseline || !b.beatsBaseline) && mismatchScore(r) < mismatchScore(b)) kept = std::move(second).value();
  }
  DesignReport& report = kept.design.report;
  const auto& matrix = kept.placed.modelToCardMm;
  report.modelToCardMm.assign(matrix.begin(), matrix.end());
  report.boundUsedPercent = kept.placed.boundUsedPercent;
  report.cardPreset = chosen.value().preset;
  report.cardPresetAuto = options.cardPreset == "auto";
  report.grade = gradeDesign(report, measurePlacementFit(mesh, kept.placed, card));
  return std::move(kept.design);
}

// Allocation failure on a huge card or model is an answer (TooLarge), not an exception.
Result<Design> designParallel(const Maps45& maps, const Segmentation& segmentation, const Card& card,
                              const DesignOptions& options) {
  return guarded("the design", [&] { return designParallelUnguarded(maps, segmentation, card, options); });
}

Result<Design> designFromMesh(const Mesh& mesh, const Card& given, const DesignFromMeshOptions& options) {
  return guarded("the design", [&] { return designFromMeshUnguarded(mesh, given, options); });
}

}  // namespace popcard
