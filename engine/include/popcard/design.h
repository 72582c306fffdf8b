// The parallel OA designer (spec 3.4-3.10): segmented 45-degree maps in, a plan out that has
// passed the exact foldability and stability checks (checks.h).
//
// Method (a height-field reading of spec 3.4-3.10, in engine/src/design/parallel/): the card is
// cut into x-strips of similar depth profile; each strip's median profile is approximated by the best
// descending staircase B - H - V - ... - V - F (a 1D dynamic programme over fold rows and
// depths, so every column is a monotonic B-F path by construction); equal planes of
// neighbouring strips are one patch; long chains get legs (a V extended down to the floor) or
// beams (an H extended back to the back) until 1-/2-path propagation proves every patch rigid;
// features no column's staircase reaches but that lie in the plane of a patch beside them (the
// arms of a cross on a roof, a fence's bar between its posts) join that patch, cut free around
// them, when at least minPatchWidthMm thick (thinner ones are reported as Dropped); parts
// narrower (along a row) or lower (along a column) than minPatchWidthMm with only the back or
// floor beside them are drawn that wide, centred on them, in a second fit of the default
// staircase and box cards, kept when it gets less wrong (so a thin post is kept, not dropped;
// one that cannot be widened without touching another part is reported as Dropped); a part
// that floats or juts out of the back stands on a wall down to the floor; openings through
// which the model shows the back or floor are cut out where that leaves every fold in place
// (under an overhang, in such a wall, only where the volume they give back pays for their
// cuts), and open down to a surface facing up that the H below them shows (a colonnade's step). Strips that still fail fall back to boxes B - H - V - F (always stable).
// By default the designer also builds the card from boxes alone, fits both constructions a
// second time with the surface metric first, the boxes once more sliced per surface segment
// (thesis Ch. 3: strips sliced where a segment's outline or depth moves, each row fitted to the
// segment it shows; DesignReport::segmentSliced), measures the five cards against the model
// (fidelity.h) and keeps the one that gets least wrong (DesignOptions::construction).
// Whatever happens, a returned Design has passed checkFoldability and checkStability.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "popcard/card.h"
#include "popcard/fidelity.h"
#include "popcard/grade.h"
#include "popcard/maps.h"
#include "popcard/mesh.h"
#include "popcard/placement.h"
#include "popcard/plan.h"
#include "popcard/segment.h"
#include "popcard/status.h"
#include "popcard/strength.h"

namespace popcard {

/// What the designer does with patches the strength analysis finds weak (strength.h).
enum class WeakPatchMode : uint8_t {
  Correct,   ///< add supports until nothing is weak or no support helps (thesis 5.2.2)
  WarnOnly,  ///< leave the design as it is; the report still lists the weak patches
};

/// How supports for weak patches are chosen, round by round.
enum class CorrectionStrategy : uint8_t {
  /// Each round adds the support with the most deflection relieved over all weak patches per
  /// cell of the sheet it changes, so one support may relieve several weak patches.
  MultiRelief,
  /// The thesis' method: each round takes the weakest patch alone and adds the support that
  /// relieves it most per cell changed. Kept for comparison: it gives up on a patch whose every
  /// support is itself weak over the patch's cells (a tall wall under a deep roof), which
  /// MultiRelief accepts and props in the next round (tests/correction_test.cpp).
  OneAtATime,
};

/// How the strips are built.
enum class Construction : uint8_t {
  /// Both below, each also fitted surface first (DesignTuning::surfaceFirstMissCostMm), and
  /// each card measured against the model (fidelity.h at the maps' pitch); the card kept is
  /// the one with the smallest sum of its volume, surface and 45-degree contour differences,
  /// twice its front contour difference and twice the share of its features it does not show
  /// (100 - DesignReport::featuresShownPercent; percent), and half a point per cut; a tie keeps
  /// the staircases, then the default fit. A card that beats the naive one of baseline.h is
  /// kept before any that does not (DesignTuning::beatBaselineStripGapMm). Boxes win on
  /// rounded blobs (the sphere, the duck, the torus), where staircases need supports that cut
  /// steps out of the silhouette; staircases win on slopes and steps (the stairs, the house's
  /// roof, the bunny).
  Auto,
  /// Each strip the least-cost staircase, with legs and beams until rigid (thesis Ch. 3).
  Staircase,
  /// Each strip one box B - H - V - F: rigid as it stands, so it needs no supports.
  Box,
};

/// "auto", "stairs" or "boxes": the names of the CLI's --construction and the wasm API's
/// design.construction.
const char* constructionName(Construction construction);
/// The construction of that name; nullopt for any other text.
std::optional<Construction> constructionNamed(std::string_view name);

/// Whether the designer tries v-structures (thesis Ch. 4, v-folds spec 5): two patches on the
/// central fold joined by a ridge at an angle to it, each in its own slanted plane, for model
/// faces that meet the back and the floor and that no V or H patch shows.
enum class VFolds : uint8_t {
  Off,  ///< parallel OA only
  /// The default. The v-stage finds single v-structures and paths of 2 or 3 at one vertex
  /// from the segmented maps (faces meeting the back and the floor along creases, planar
  /// within gapMm, their lines through one point of the central fold, angles averaged to meet
  /// Prop. 4.1 within 10 degrees, each at least 8 degrees; paths stabilised by restored
  /// ridges); each one reserves the x-interval its paper can sweep while the card folds, where
  /// the parallel card keeps plain back and floor. One at a time, the card with it is kept only
  /// when it passes the general checks (checks.h with allowNonParallel: foldable along the
  /// whole motion, and rigid) and its score (Construction::Auto's) improves by at least 1
  /// point, so no card is worse by the score than the Off card; a model without such faces
  /// gets exactly the Off card. The report says, for each slanted region, why it did or did
  /// not become one (DesignReport::vCandidates).
  Auto,
};
/// "off" or "auto": the names of the CLI's --vfolds and the wasm API's design.vFolds.
const char* vFoldsName(VFolds vFolds);
/// The mode of that name; nullopt for any other text.
std::optional<VFolds> vFoldsNamed(std::string_view name);

/// Told when a stage of a design starts: its name (designStageName) and the share of a typical
/// run's time spent before it, in [0, 1]. Within one run the fractions only grow; the last call
/// is ("done", 1). Called on the designing thread; it must not throw.
using DesignProgress = std::function<void(std::string_view stage, double fraction)>;

/// The stages a design run tells, in run order: Load (reading the model: the wasm layer's, before
/// designFromMesh), designFromMesh's Place, Maps and Segment, then designParallel's Slice,
/// Stabilise, Checks and Strength per construction, Refit and Compare (Construction::Auto),
/// Rescue (Auto when no card beats the naive one), VFolds (VFolds::Auto) and Done.
enum class DesignStage : uint8_t { Load, Place, Maps, Segment, Slice, Stabilise, Checks, Strength, Refit, Compare, Rescue, VFolds, Done };

/// The name DesignProgress gives a stage: "load", "place", "maps", "segment", "slice",
/// "stabilise", "checks", "strength", "refit", "compare", "rescue", "v-folds", "done".
const char* designStageName(DesignStage stage);

/// Tuning, not a user's choice: the staircase fit's cost weights and the strip gaps of the
/// designer's fits, chosen by sweeps over the bench's models (docs/tuning.md has the sweeps and
/// tallies; scripts/bench prints the comparison with designBaseline). Neither the CLI nor the
/// wasm API sets them; tests and the bench vary them. The ranges are what designParallel
/// accepts (InvalidArgument naming the field otherwise).
struct DesignTuning {
  /// Neighbouring columns join one x-strip while their 45-degree depth profiles differ by at
  /// most this (except along a few rows at contours), mm, 0.01..50. Narrower strips follow the
  /// model closer but draw more cuts and false contours. Default 3.
  double stripGapMm = 3;
  /// lambda_n: what one more patch band must save in a strip's profile error (sum over rows of
  /// |depth error| x row length), mm^2; 0..1e4. Larger gives coarser staircases. Default 15.
  double bandCostMm2 = 15;
  /// Per mm of row, the cost of giving a cell a different plane than the same row of the strip
  /// to its left, mm; 0..100. It lines neighbouring strips' steps up, so they fuse into wide
  /// patches instead of ragged ones. Default 0.5.
  double coherenceCostMm = 0.5;
  /// Weight of the front view in the staircase fit: each V cell also pays this times its depth
  /// error against the model seen from in front (Maps45::frontDepthMm), and the rows above a
  /// column's first V pay the model depth they hide; 0..100. 0 fits the 45-degree view alone;
  /// higher keeps silhouettes and steps where the card is seen from in front. Default 2.
  double frontWeight = 2;
  /// What a model cell shown by a plane of the wrong orientation (normal more than 20 degrees
  /// off) or more than 1 mm off in depth costs the staircase fit, mm of depth error; 0..100.
  /// It makes near-vertical surfaces V and near-horizontal ones H (fidelity.h's surface
  /// metric uses the same 1 mm and 20 degrees). Default 3.
  double surfaceMissCostMm = 3;
  /// Under Construction::Auto, each construction is also fitted a second time, with this
  /// surfaceMissCostMm and surfaceFirstFrontWeight: a fit that puts the 45-degree surface before
  /// the front view. One plane then sits on the strip's most-shown depth where the other costs
  /// would pull it a millimetre off and hide a band of surface; mm, 0..100. 0 fits each
  /// construction once, in half the time, as does a second fit equal to the first. Default 12.
  /// Staircase and Box alone ignore it.
  double surfaceFirstMissCostMm = 12;
  /// The frontWeight of that second fit; 0..100. Default 1, half the first fit's: the second
  /// card then trades some of the front view for the surface, where the first keeps both.
  double surfaceFirstFrontWeight = 1;
  /// What a fold costs the staircase fit where the model has no contour near it (a fold is a
  /// crease seen at 45 degrees, and a V's top a step seen from in front), in the units of
  /// bandCostMm2; 0..1e4. Higher puts folds on the model's own edges. The same cost, per strip
  /// width, is paid per row where a plane stands off the strip to its left by more than a
  /// contour jump (a vertical contour in either view) away from the model's contours. Default 6.
  double contourCostMm2 = 6;
  /// What one more cut costs the staircase fit, in the units of bandCostMm2; 0..1e4. It is paid
  /// where a run of rows starts in which a strip's planes differ from the strip to its left
  /// (each such run is one cut line). Higher lines neighbouring strips up over longer runs, so
  /// the card has fewer, longer cuts. Default 3.
  double cutCostMm2 = 3;
  /// Under Construction::Auto, the bar every card should clear is designBaseline's naive card
  /// (baseline.h) on the same maps: a lower surface difference, lower contour differences in
  /// both views (fidelity.h; a 0 for both cards also counts) and fewer cuts. When none of the
  /// cards clears it, two more are fitted, one per construction, with default costs, this
  /// stripGapMm (coarser strips: fewer cuts) and sills (DesignChange::Sill: more of the surface
  /// seen through an opening), and the card kept is the closest of those that clear the bar, or
  /// of all when none does. They are not fitted when each card falls short only by tying the
  /// naive card's surface and has no opening (no sill could break the tie). mm, 0 or 0.01..50;
  /// 0 never fits them, and keeps the closest card as if none cleared the bar. Default 10.
  /// Staircase and Box alone ignore it.
  double beatBaselineStripGapMm = 10;
};

/// What a user chooses for a design (the CLI's and the wasm API's design options, and the
/// engine's own switches), with the designer's tuning apart.
struct DesignOptions {
  /// w_min: the smallest extent of a patch band along u and of a strip along x, mm; at least
  /// one pitch, at most 50. Default 2 (spec 3.0). Rounded up to whole cells.
  double minPatchWidthMm = 2;
  /// G: a patch more than this in front of the back or floor that the model shows through an
  /// opening is cut out there (openings smaller than two squares of side twice the larger of
  /// minPatchWidthMm and minFoldLengthMm stay solid); a model cell counts as shown when a patch
  /// is within this of it (DesignChange::Dropped/Flattened). mm, 0.01..50. Default 1.5 (spec 3.0).
  double gapMm = 1.5;
  /// l_min: folds shorter than this are no hinge for stability, mm; 0..50. Default 2 (spec
  /// 3.0). The report's stability verdict uses the same rule.
  double minFoldLengthMm = 2;
  /// w_s: width of a leg or beam strip, mm; at least minPatchWidthMm, at most 50. Default 3.
  double supportWidthMm = 3;
  /// Cap on support rounds (each adds legs or beams, then re-proves stability) before strips
  /// that are still unstable fall back to boxes; 1..10000. Default 400.
  int maxSupportRounds = 400;
  /// The strength analysis of the result (pitch, weak threshold). The paper is the card's.
  StrengthOptions strength;
  /// Correct (default) weak patches, or only report them (WarnOnly).
  WeakPatchMode weakPatches = WeakPatchMode::Correct;
  /// How corrections are chosen; default MultiRelief.
  CorrectionStrategy correction = CorrectionStrategy::MultiRelief;
  /// Cap on correction rounds (one support each, then the checks and the analysis again);
  /// 0..1000, default 20. 0 behaves like WarnOnly.
  int maxCorrectionRounds = 20;
  /// Staircases, boxes, or both, each fitted twice, and keep the best card (Auto, default).
  Construction construction = Construction::Auto;
  /// Non-parallel folds: Auto (default) or Off (see VFolds).
  VFolds vFolds = VFolds::Auto;
  /// The fit's weights (DesignTuning): tuned defaults, not a user's choice.
  DesignTuning tuning;
  /// Stage reports of designParallel: "slice", "stabilise", "checks", "strength" (of the
  /// staircase construction's default fit, under Auto), "refit" (Auto with a surface-first
  /// fit: the cards are fitted again, surface first), "compare" (Auto only: the last cards are
  /// being finished, then all are compared), "rescue" (Auto, when no card beats the naive one:
  /// see beatBaselineStripGapMm), "v-folds" (vFolds Auto: the v-stage and the cards with its
  /// structures), with fractions of designParallel's own run, on the calling
  /// thread. Empty (default): no reports.
  DesignProgress progress;
};

/// What the designer changed or gave up, with where (plan x-range, mm) and why.
struct DesignChange {
  enum class Kind : uint8_t {
    /// A model segment of at least w_min squared (w_min: the larger of minPatchWidthMm and
    /// minFoldLengthMm, the narrowest strip) that no patch shows within the gap
    /// (hidden, overhang, too thin; smaller ones are DesignReport::specksNotShown), or a piece
    /// in the plane of a patch beside it that is thinner than minPatchWidthMm (segmentId -1)
    Dropped,
    Flattened,  ///< as Dropped, a model segment only partly shown within the gap (approximated by a neighbour)
    Leg,        ///< a V patch extended down to the floor to make it rigid
    Beam,       ///< an H patch extended back to the back to make it rigid
    Fallback,   ///< a staircase strip rebuilt as a box B - H - V - F because it could not be stabilised
    Hole,       ///< paper cut out where the model shows the back or floor through an opening
    /// A weak patch propped: a new V wall from under an H patch down to the floor, or a new H
    /// shelf from a V patch back to the back, across the x-range (thesis 5.2.2)
    Strengthened,
    /// A flap of the V under an opening folded back into it as an H, to show a surface facing
    /// up that the opening shows behind that V (a ring's inner bottom), held by a post: a V
    /// strip w_min wide rising from the flap's back edge through the opening to the H above
    Sill,
    /// A v-structure (VFolds::Auto): two slanted patches on the central fold from x_O along
    /// the x-range, which is the interval it reserves; the reason gives its angles and faces.
    /// In DesignReport::vCandidates: a model region that did not become one, and why.
    VStructure,
  };
  Kind kind = Kind::Dropped;
  double xMinMm = 0, xMaxMm = 0;
  int32_t segmentId = -1;  ///< the segment, for Dropped and Flattened; else -1
  std::string reason;
};

/// The name of a change kind in the design report (report_json.h) and the page: "dropped",
/// "flattened", "leg", "beam", "fallback", "hole", "strengthened", "sill", "vStructure".
const char* changeKindName(DesignChange::Kind kind);

/// The bending of one structure patch of the returned plan (see PatchStrength).
struct PatchDeflection {
  int32_t patchId = 0;
  double standingMaxMm = 0;  ///< largest deflection standing on the floor, mm
  double lyingMaxMm = 0;     ///< largest deflection lying on the back, mm
  bool weak = false;         ///< either exceeds weakThresholdMm (or no fold holds it)
};

/// Facts about a design. foldable and stable are the verdicts of checkFoldability and
/// checkStability (minHingeLengthMm = options.minFoldLengthMm) on the returned plan, so a
/// returned Design always has both true.
struct DesignReport {
  bool foldable = false;
  bool stable = false;
  size_t patchCount = 0;  ///< including B and F
  size_t foldCount = 0;   ///< maximal fold segments, the central fold runs included
  size_t cutCount = 0;    ///< maximal straight cut segments
  double totalCutLengthMm = 0;
  double totalFoldLengthMm = 0;
  /// Smallest extent of any structure patch: over its cells' row runs (along x) and column runs
  /// (along u), the shortest, mm. 0 when there is no structure.
  double narrowestPatchMm = 0;
  double shortestFoldMm = 0;  ///< shortest fold segment, mm
  size_t stripCount = 0;      ///< x-strips the card was sliced into
  size_t legCount = 0, beamCount = 0, fallbackStripCount = 0, holeCount = 0;
  std::vector<DesignChange> changes;  ///< in plan order of their kind, then x
  /// Strength of the returned plan (analyseStrength with options.strength and card.paper),
  /// after any corrections: every structure patch in plan order.
  std::vector<PatchDeflection> strength;
  double weakThresholdMm = 0;  ///< the threshold used, mm
  size_t weakCount = 0;        ///< weak patches left in the returned plan
  size_t weakBeforeCorrection = 0;  ///< weak patches of the design before any correction
  size_t strengthenedCount = 0;     ///< supports added for strength (Strengthened changes)
  size_t strengthenedCells = 0;     ///< plan cells whose plane those supports changed
  /// Mean over the model's segments of at least w_min squared (45-degree view; see Dropped) of
  /// the share of their cells that a patch shows within gapMm, percent; 100 when there is no
  /// such segment. Each segment counts once, so a small feature (a bunny's ear) weighs as much
  /// as a large surface, which no metric of fidelity.h does.
  double featuresShownPercent = 100;
  /// Model segments smaller than w_min squared (45-degree view; see Dropped) that no patch shows
  /// within gapMm over half their cells: specks of the segmentation (cells grazing a
  /// silhouette, a noisy mesh) that no patch could be, counted here instead of one change each.
  /// specksNotShownMm2 is their area in the plan, mm^2.
  size_t specksNotShown = 0;
  double specksNotShownMm2 = 0;
  Construction construction = Construction::Staircase;  ///< the one kept (never Auto)
  /// Whether its strips and their profiles are per surface segment (Auto's per-segment boxes:
  /// thesis Ch. 3 slice positioning, segment_slice.cpp) rather than chooseStrips' medians.
  bool segmentSliced = false;
  /// The DesignTuning::surfaceMissCostMm and frontWeight its fit used: under Auto,
  /// surfaceFirstMissCostMm and surfaceFirstFrontWeight when the surface-first card was kept.
  double surfaceMissCostMm = 0;
  double frontWeight = 0;
  /// The DesignTuning::stripGapMm its fit used: beatBaselineStripGapMm when Auto kept one of
  /// the cards fitted to clear the naive card's bar.
  double stripGapMm = 0;
  /// Under Auto with beatBaselineStripGapMm > 0: the card clears its bar, with a lower surface
  /// difference, lower contour differences in both views (or 0 for both cards) and fewer cuts
  /// than designBaseline's card on the same maps. False otherwise, and always for Staircase or
  /// Box alone.
  bool beatsBaseline = false;
  /// VFolds::Auto: the v-structures on the card (DesignChange::VStructure entries in changes),
  /// and the exposed-hole area: the plan area of their paper (cut out of back and floor)
  /// whose 45-degree pixels none of their patches covers, mm^2 (see-through at 45 degrees).
  size_t vStructureCount = 0;
  double exposedHoleAreaMm2 = 0;
  /// VFolds::Auto: the slanted model regions (normal more than 20 degrees from V and H) that
  /// did not become v-structures, each a DesignChange::VStructure with its x-range, segment
  /// and why (not a v candidate, rejected by the checks, or no better by the score). Empty
  /// with VFolds::Off.
  std::vector<DesignChange> vCandidates;
  /// designFromMesh's placement of the model (PlacedMesh::modelToCardMm: 16 numbers, 4 x 4
  /// column-major, model scene units to card mm at 90 degrees), so that anyone can measure the
  /// card against its model; empty for a design made from maps.
  std::vector<double> modelToCardMm;
  /// designFromMesh's PlacedMesh::boundUsedPercent: how much of the closed card's bound (or of
  /// its width, where that binds) the placed model reaches, percent; 0 for a design from maps.
  double boundUsedPercent = 0;
  /// The preset the card was designed on (CardPreset::name), empty for a card given by its
  /// dimensions; cardPresetAuto when designFromMesh picked it (DesignFromMeshOptions::cardPreset
  /// "auto").
  std::string cardPreset;
  bool cardPresetAuto = false;
  /// The spec-5 metrics of the returned plan against the model as the maps show it
  /// (measureFidelity on the maps, at their pitch and the default tolerances).
  FidelityReport fidelity;
  /// The verdict for a visitor (gradeDesign of this report): by designFromMesh with the
  /// placement's fit (measurePlacementFit), by designParallel without it.
  Grade grade;
};

struct Design {
  Plan plan;
  DesignReport report;
  /// The full strength analysis of `plan` (options.strength, card.paper) that report.strength
  /// summarises, deflection fields included, so a viewer needs no second analysis.
  StrengthReport strength;
};

/// How unlike its model a card is, by the metrics its report carries, in percent points: the
/// fidelity report's volume, surface and 45-degree contour differences, twice its front contour
/// difference (the only measure of the view a standing card is mostly seen from), twice the
/// share of the model's features the card does not show (100 - featuresShownPercent: the
/// metrics weigh a feature by its area, so a lost ear costs them next to nothing), plus half a
/// point per cut (fidelity.cutCount: work for the maker, and a line the eye reads). 0 for a card
/// that shows its model exactly without a cut; no upper bound (the volume difference may exceed
/// 100). Lower is better: Construction::Auto keeps the card with the least, VFolds::Auto keeps
/// a v-structure only when it lowers it by at least 1, and the grade's likeness is 100 minus its
/// mean without the cuts (grade.h).
double mismatchScore(const DesignReport& report);

/// Designs a parallel OA from maps and their segmentation (render45, segment) for `card`.
/// Deterministic. InvalidArgument for a bad card or option (the message names it), for maps or
/// a segmentation whose sizes disagree with each other or with the card (columns x rows for
/// card.widthMm, backHeightMm + floorDepthMm at maps.pitchMm), or when card.backHeightMm is
/// not a whole number of pitches (fold rows lie on cell boundaries, the central fold too).
/// TooLarge when rows x (2 x closed-limit / pitch x w_min / pitch) exceeds 100 million (the
/// staircase DP's steps per strip; its memory is 4 bytes per row and state, twice under Auto
/// natively, where the staircase and box fits run on two threads: the default card is fine
/// down to a pitch of ~0.1 mm).
/// Internal if even the box fallback fails the checks (a bug: no invalid plan is returned).
/// The strength analysis' errors (bad StrengthOptions: InvalidArgument; a patch over
/// strength.maxNodesPerPatch plate nodes: TooLarge) are returned as they are.
/// Weak patches (WeakPatchMode::Correct) get supports until none is weak, no candidate
/// relieves any, or maxCorrectionRounds; a support whose plan fails either check is not kept.
/// Time: about rows x that state count per strip, plus the checks and a fidelity measure, per
/// construction and fit; for the bunny at the default 0.5 mm pitch natively ~70 ms (staircases)
/// and ~50 ms (boxes). Auto fits each construction twice (the surface-first fit: see
/// surfaceFirstMissCostMm) and the boxes once more per segment: the native build makes the
/// per-segment card and two of the four others on a second thread (~130 ms in all before the
/// per-segment card), the wasm build, which has no threads, all five one after the other (~280
/// ms before it). Auto also designs and measures the naive card, and when no card beats it fits
/// two more (beatBaselineStripGapMm).
Result<Design> designParallel(const Maps45& maps, const Segmentation& segmentation, const Card& card,
                              const DesignOptions& options = {});

/// Every stage's options for designFromMesh.
struct DesignFromMeshOptions {
  /// Which card: empty (default) designs on the card passed as it is; a preset's name
  /// (cardPresets()) designs on that preset; "auto" on largestPreset's pick for the model among
  /// the presets that print on a sheet of sheetWidthMm x sheetHeightMm. Either keeps the
  /// passed card's paper. An unknown name is InvalidArgument listing the known ones.
  std::string cardPreset;
  double sheetWidthMm = 210;   ///< the sheet "auto" picks for, mm: A4 by default (Letter 215.9)
  double sheetHeightMm = 297;  ///< (Letter 279.4)
  PlacementOptions placement;
  MapOptions maps;
  SegmentOptions segment;
  DesignOptions design;
  /// Stage reports of the whole run: "place", "maps" (the 45-degree maps), "segment", then
  /// designParallel's stages with fractions scaled into the rest of the run, then ("done", 1)
  /// on success. It replaces design.progress. Empty (default): no reports.
  DesignProgress progress;
};

/// The card designFromMesh designs on, as options.cardPreset chooses it, and that preset's
/// name (empty for the card as given).
struct CardChoice {
  Card card;
  std::string preset;
};
/// InvalidArgument for an unknown preset or when "auto" finds none (largestPreset); the
/// placement's errors for a malformed mesh under "auto".
Result<CardChoice> chooseCard(const Mesh& mesh, const Card& given, const DesignFromMeshOptions& options);

/// (the card: chooseCard) -> placeOnCard -> render45 -> segment -> designParallel,
/// returning the first failing stage's Status. With the auto-fit (placement.scale 0) at a
/// fitMargin under 0.95 and Construction::Auto, on a model whose maps are not their own mirror
/// image, the model is also placed at fitMargin 0.95 and fitted with the construction and fit
/// of the card kept; that card is kept instead when it scores better by the designer's measure
/// and loses no naive card's bar the first cleared (report.boundUsedPercent says which). At
/// 0.95 the rounded models (sphere, torus, duck, teapots) get more wrong, the boxy and thin
/// ones (stairs, bunny, spider) less: docs/grade.md.
Result<Design> designFromMesh(const Mesh& mesh, const Card& card, const DesignFromMeshOptions& options = {});

}  // namespace popcard
