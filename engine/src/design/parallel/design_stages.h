// Stages of the parallel designer (design.h), each a pure function over a plane grid: slice
// (slice.cpp), connect (connect_patches.cpp), holes (cut_holes.cpp), stabilise (stabilise.cpp)
// and the others below; fit.cpp runs and verifies them (fit.h), design.cpp chooses among the cards.
//
// A plane grid gives every plan cell an exact integer plane key, so equal planes compare
// exactly and fold consistency (Lemma D2, h - d = u0) is integer arithmetic:
//   V at depth d = level * pitch  -> key 2 * level       (B = key 0)
//   H at height h = level * pitch -> key 2 * level + 1   (F = key 1)
// Row boundary k lies at u = (topRows - k) * pitch, so a V level m and an H level n fold at
// boundary k iff n - m == topRows - k.
#pragma once

#include <cstdint>
#include <vector>

#include <string>

#include "contour_image.h"
#include "design/score.h"
#include "popcard/checks.h"
#include "popcard/design.h"
#include "popcard/maps.h"
#include "popcard/plan_from_grid.h"
#include "popcard/segment.h"

namespace popcard::detail {

constexpr int32_t kBackKey = 0;
constexpr int32_t kFloorKey = 1;
constexpr int32_t kHoleKey = -1;  ///< a cell cut out of the sheet (spec 3.5)
/// The cuts an opening takes, each worth kScorePerCut of the card score (cutHoles).
constexpr double kOpeningCuts = 4;
inline int32_t vKey(int32_t level) { return 2 * level; }
inline int32_t hKey(int32_t level) { return 2 * level + 1; }
inline bool isV(int32_t key) { return key % 2 == 0; }
inline int32_t levelOf(int32_t key) { return key / 2; }

struct GridShape {
  int columns = 0, rows = 0;
  double pitchMm = 0;
  int topRows = 0;        ///< uTop / pitch: rows of the back half; the central fold is boundary topRows
  int closedCells = 0;    ///< floor(closed-card limit / pitch): y + z <= closedCells * pitch (V5)
  int minWidthCells = 1;  ///< w_min in cells
  size_t cell(int i, int j) const { return size_t(j) * size_t(columns) + size_t(i); }
};

struct PlaneGrid {
  GridShape shape;
  std::vector<int32_t> keys;  ///< per cell, layout of Maps45; kHoleKey only after cutHoles
};

/// The row boundary at which a V at depth vLevel pitches and an H at height hLevel pitches
/// (B is V level 0, F is H level 0) fold onto each other (Lemma D2: hLevel - vLevel ==
/// topRows - k); it may lie outside the grid.
inline int foldBoundary(const GridShape& g, int vLevel, int hLevel) { return g.topRows - hLevel + vLevel; }

/// Whether plane keys `upper` (the row above boundary k) and `lower` (below it) are a V and an
/// H that fold onto each other at row boundary k; no fold where either is a hole.
inline bool foldsAt(const GridShape& g, int32_t upper, int32_t lower, int k) {
  if (upper == kHoleKey || lower == kHoleKey || isV(upper) == isV(lower)) return false;
  const int32_t v = isV(upper) ? upper : lower, h = isV(upper) ? lower : upper;
  return foldBoundary(g, levelOf(v), levelOf(h)) == k;
}

/// The depth (z, mm) that plane key shows at the centre of a cell of row j.
inline double cellDepthMm(const GridShape& g, int32_t key, int j) {
  const double p = g.pitchMm;
  return isV(key) ? levelOf(key) * p : levelOf(key) * p - (g.topRows - j - 0.5) * p;
}

/// Visits, from the cells `open`, every cell of `g` reachable through 4-neighbours that
/// `enter(cell, i, j)` admits; enter marks what it admits, so each cell is entered once. The
/// cells of `open` themselves are not passed to enter.
template <typename Enter>
void floodCells(const GridShape& g, std::vector<size_t> open, Enter&& enter) {
  while (!open.empty()) {
    const size_t c = open.back();
    open.pop_back();
    const int i = int(c % size_t(g.columns)), j = int(c / size_t(g.columns));
    const auto step = [&](int ni, int nj) {
      const size_t n = g.cell(ni, nj);
      if (enter(n, ni, nj)) open.push_back(n);
    };
    if (i > 0) step(i - 1, j);
    if (i + 1 < g.columns) step(i + 1, j);
    if (j > 0) step(i, j - 1);
    if (j + 1 < g.rows) step(i, j + 1);
  }
}

/// The cells of `g` that `passable` cells link to its border, through 4-neighbours that are
/// passable too: the space around a model, where `passable` says a cell sees past it.
inline std::vector<bool> reachedFromBorder(const GridShape& g, const std::vector<bool>& passable) {
  std::vector<bool> reached(passable.size(), false);
  const auto enter = [&](size_t c) {
    if (!passable[c] || reached[c]) return false;
    reached[c] = true;
    return true;
  };
  const auto from = [&](int i, int j) {
    if (enter(g.cell(i, j))) floodCells(g, {g.cell(i, j)}, [&](size_t n, int, int) { return enter(n); });
  };
  for (int i = 0; i < g.columns; ++i) from(i, 0), from(i, g.rows - 1);
  for (int j = 0; j < g.rows; ++j) from(0, j), from(g.columns - 1, j);
  return reached;
}

/// Whether a structure plane, V at depth `level` pitches or H at height `level` pitches, may own
/// a cell of row j: its corners stay above the floor and in front of the back (V2), and the
/// closed card stays inside its border (V5; the conditions are linear, so the corners suffice).
inline bool structurePlaneFits(const GridShape& g, bool vertical, int level, int j) {
  const int t = g.topRows;
  if (vertical) return level > 0 && level >= j - t + 1 && (t - j) + 2 * level <= g.closedCells;
  return level > 0 && level >= t - j && 2 * level - t + j + 1 <= g.closedCells;
}

/// Cells the report speaks of: their columns [first, last] and how many.
struct CellRegion {
  int first = 0, last = 0;
  size_t cells = 0;
};

/// An x-strip: columns [first, last], sliced as one profile.
struct Strip {
  int first = 0, last = 0;
};

/// DesignOptions::gapMm and the fit's DesignTuning fields of the same names.
struct SliceSettings {
  double gapMm = 0;
  double stripGapMm = 0;
  double bandCostMm2 = 0;
  double coherenceCostMm = 0;
  double frontWeight = 0;
  double surfaceMissCostMm = 0;
  double contourCostMm2 = 0;
  double cutCostMm2 = 0;
};

/// Spec 3.4 (ii): columns grouped greedily into strips at least minWidthCells wide; a strip
/// ends where the next column's depth profile leaves its first column's by more than stripGapMm on
/// more than a few rows, or at a large segment's x-extent (so strip cuts follow contours).
std::vector<Strip> chooseStrips(const Maps45& maps, const Segmentation& segmentation, const GridShape& shape,
                                const SliceSettings& settings);

/// Whether the maps are their own mirror image across the card's centre (column i against
/// columns - 1 - i): the cells where one of the pair shows the model and the other does not,
/// or their depths differ by more than two pitches, are at most 1 % of the model's cells.
bool mirrorSymmetric(const Maps45& maps);

/// Strips made mirror-symmetric: those of `strips` left of the one holding the left centre
/// column, one middle strip from that one's first column to its mirror image, and the left
/// ones mirrored. For a model whose maps are mirrorSymmetric, a sweep from the left alone
/// would place the right half's strips, and so its cuts and folds, unlike the left's.
std::vector<Strip> mirroredStrips(const std::vector<Strip>& strips, int columns);

/// Gives every column right of the centre the keys of its mirror image on the left.
void mirrorLeftHalf(PlaneGrid& grid);

/// What the fit reads of the maps besides their depths and normals. It depends on the maps
/// alone, so a design computes it once for all its slicings.
struct SliceGuides {
  /// The model's contour pixels (45-degree view, front view) dilated by the metrics' chamfer
  /// radius: 1 where a contour pixel is near.
  std::vector<uint8_t> nearContour45, nearContourFront;
  /// Front cells that see the back through an opening the model encloses in the front view.
  std::vector<bool> enclosedFront;
  /// Plan cells from which the 45-degree view sees the back or the floor through an opening the
  /// model encloses in that view (not linked to the card's edge past the model), and the
  /// model cells facing up right below such cells in their column (a step or floor seen
  /// through a colonnade's gaps, a ring's inner bottom), which cutHoles opens down to.
  std::vector<bool> enclosed45;
};
SliceGuides sliceGuides(const Maps45& maps, const ModelContours& model);
/// SliceGuides::enclosed45 of the maps.
std::vector<bool> enclosedOpenings45(const Maps45& maps);

/// Spec 3.4 (i): each strip's median depth profile becomes the least-cost descending staircase
/// (1D DP over rows x depth level x V/H x band length). Besides the 45-degree depth error, a
/// plane pays for the model cells it shows badly (surface metric), a V for its error in the
/// front view, and a fold for lying off the model's contours in either view (contour metrics):
/// the fit is made for what fidelity.h measures. boxStrip[s] limits strip s to at most
/// one H and one V band (a box, always stable). Every column of the result is a monotonic B-F
/// path whose bands are >= minWidthCells rows and obey V2 and V5.
/// `guides` is sliceGuides of the maps and of modelContours at the metrics' default jump and
/// crease. In a strip with carryStrip[s] (empty: none), the rows below the model, in both
/// views, weigh less still: a wall down to the floor there costs next to nothing, so a
/// floating part the fit would drop is carried (cutHoles then opens the wall if that pays).
/// targets (empty: none), per strip and row, replaces the median depth the strip's staircase is
/// fitted to (segmentTargets).
PlaneGrid sliceStrips(const Maps45& maps, const SliceGuides& guides, const GridShape& shape,
                      const std::vector<Strip>& strips, const std::vector<bool>& boxStrip, const SliceSettings& settings,
                      const std::vector<bool>& carryStrip = {},
                      const std::vector<std::vector<float>>& targets = {});

/// Per-segment slicing (segment_slice.cpp, thesis Ch. 3, spec 4.3), the x-slices: every model
/// segment of at least one w_min square is sliced on its own, at its x-extent and wherever its
/// outline (its first or last row in a column) moves by more than max(w_min, stripGapMm) rows or
/// its depth by more than stripGapMm on more than w_min rows, from the strip's first column; the
/// slices of all segments, at least minWidthCells apart, make the strips.
std::vector<Strip> segmentStrips(const Maps45& maps, const Segmentation& segmentation, const GridShape& shape,
                                 const SliceSettings& settings);

/// Per-segment slicing, the profiles: per strip and row, the median depth of the segment most
/// of the row's model cells belong to, where the model shows in at least a third of the strip's
/// columns; else the median over the row (the strip fit's target). For sliceStrips' targets.
std::vector<std::vector<float>> segmentTargets(const Maps45& maps, const Segmentation& segmentation,
                                               const GridShape& shape, const std::vector<Strip>& strips);

/// The cost sliceStrips' staircase DP gives `keys` (a plane key per row) as the column of
/// `strip`, sliced as a box or not, beside a left strip whose column is leftKeys (empty: none,
/// the strip is the first), summed as the DP sums it; infinite for a column the DP's moves
/// cannot make (bands narrower than minWidthCells are not checked). For tests that check the
/// DP against every staircase.
double staircaseCost(const Maps45& maps, const SliceGuides& guides, const GridShape& shape, const Strip& strip,
                     bool box, const SliceSettings& settings, const std::vector<int32_t>& leftKeys,
                     const std::vector<int32_t>& keys);

/// Spec 3.6: patches are the 4-connected components of equal plane keys (B and F are one
/// each, since row 0 is always back and the last row always floor). Ids: B 0, F 1, then in
/// order of first cell.
struct Patches {
  GridShape shape;
  LabelGrid labels;
  std::vector<GridPatch> patches;  ///< index = id
  std::vector<int32_t> keyOf;      ///< plane key per id
};
Patches connectPatches(const PlaneGrid& grid);

/// Thin features a column's staircase cannot reach (extend.cpp): cells of B or F that the plane
/// of a neighbouring structure patch would show within gapMm, at the surface metric's angle,
/// join that patch (the arms of a cross on a roof join the stem's V). Only pieces around each
/// of whose cells a minWidthCells square fits, inside the patch and the piece, and that reach
/// the patch through such cells; the plane must obey V2 and V5 there, and no cell on a fold is
/// taken. What a piece walls off from the rest of B or F is cut out if the model shows the
/// base there, else the piece is refused. Pieces smaller than a 2 w_min square stay as they
/// were; pieces too thin for a w_min square, of at least w_min^2 cells, are listed. The exact
/// checks decide whether the result stands.
struct Extension {
  size_t joinedCells = 0;
  std::vector<CellRegion> thin;
  /// B or F cells a joined piece walled off, where the model shows the base: cut out (kHoleKey).
  std::vector<CellRegion> openings;
};
Extension extendCoplanar(PlaneGrid& grid, const Maps45& maps, double gapMm);

/// Thin parts widened (widen.cpp): along every row of the 45-degree maps and of the front map,
/// a run of model cells narrower than minWidthCells, with only the base (back or floor) around
/// it, of a part that stays that thin over at least 2 minWidthCells rows, is drawn
/// minWidthCells wide, centred on it, each added cell a copy of the run's nearer
/// end (depth, normal, triangle, part, segment), wherever every cell it covers sees the base and
/// the cell beyond each end does too (the widened part touches nothing). The segments' cell
/// counts and column extents grow with their cells. The designer fits and cuts these maps and
/// measures the card against the model's own.
/// The same across every column of both views: a bar or a leg lying across, lower than
/// minWidthCells rows, is drawn minWidthCells rows high; in the 45-degree maps every cell of it
/// then takes the plane of its most front-facing cell (its front's depth, or its top's height),
/// since across a column it shows only slivers of its faces. Runs of such thin parts that cannot
/// be widened without touching another part or the card's edge are `blocked`.
struct Widened {
  Maps45 maps;                ///< empty when no 45-degree cell was added
  Segmentation segmentation;  ///< likewise
  size_t cells = 0;           ///< 45-degree cells added
  /// The 45-degree view's thin runs left as they were, as the columns they span (overlapping
  /// ones merged) and their model cells.
  std::vector<CellRegion> blocked;
};
Widened widenThinParts(const Maps45& maps, const Segmentation& segmentation, int minWidthCells);

/// What cutHoles reads of the maps besides their depths; it depends on the maps alone, so a
/// design computes it once for all its cuttings.
struct OpeningGuides {
  std::vector<int> topModelRow;  ///< per column, the first row showing the model (rows: none)
  /// Cells from which the 45-degree view sees past the model to the card's edge, through
  /// cells that see past it too: the space around the model, under its overhangs included.
  std::vector<bool> pastModelToEdge;
  double modelVolume = 0;  ///< the volume metric's denominator: sum of (s - base) over cells, mm
  /// Model cells facing up that the 45-degree view sees through an opening the model encloses
  /// (a step between a colonnade's columns, a ring's inner bottom): SliceGuides::enclosed45's
  /// model cells.
  std::vector<bool> seenThrough;
};
OpeningGuides openingGuides(const Maps45& maps);

/// Spec 3.5: where the model shows the back or the floor through an opening it encloses (a
/// torus' hole, a window), below the model's top in that column, but a patch covers it more
/// than gapMm in front, the cells are cut out. Only cells at least minWidthCells inside one
/// patch (every cell that near has its label), so folds and the cuts between patches stay as
/// they were and each patch keeps a frame >= w_min wide: rigidity and B-F paths are untouched.
/// A V cell is only cut where the front view sees the back there too. An opening more than
/// half of whose cells the 45-degree view links to the card's edge past the model (under an
/// overhang, in the wall down to the floor that carries it) is cut only if the volume metric it
/// gives back exceeds kOpeningCuts * kScorePerCut points. Not cut either: an opening that would
/// split a patch anyway (a ring-shaped opening), or of fewer cells than two 2 w_min squares.
/// Below an opening cut, the V framing it gives its cells down to its fold onto the H below to
/// that H where the H's plane shows the model there within gapMm in every column of the
/// opening (the step seen between a colonnade's columns), unless the V would fall apart.
/// `guides` is openingGuides of the maps.
using Hole = CellRegion;
std::vector<Hole> cutHoles(PlaneGrid& grid, const Maps45& maps, const OpeningGuides& guides, double gapMm);

/// Sills (sills.cpp, beyond the spec): under an opening of `grid` (after cutHoles), where the V
/// below it has model cells facing up that one H shows within the surface metric's tolerance
/// (the inner bottom of a ring), that V gives up a flap: an H at their height, from its fold on
/// the V back to an edge so near the back (less than the contour metrics' depth jump) that
/// the post holding it shows as no edge in either view; the V left between the flap and the
/// opening is cut out with the opening. The post is a V minWidthCells wide at one end of the
/// flap, at the depth of its back edge, rising through the opening to the H above, which it
/// meets where that H is exactly that deep; of the two ends, the one whose post hides fewer
/// well-shown cells; with centredPost, in the middle of the flap instead (a mirror-symmetric
/// card). A sill is made only where it shows more cells well than it hides, at most one per
/// opening. Only the exact checks can tell whether the card still stands.
struct Sill {
  int first = 0, last = 0;          ///< the flap's columns
  int postFirst = 0, postLast = 0;  ///< the post's columns
  double heightMm = 0;              ///< the flap's height
  double backDepthMm = 0;           ///< depth of the flap's back edge, the post's plane
  size_t cells = 0;                 ///< cells whose plane changed
};
std::vector<Sill> addSills(PlaneGrid& grid, const Maps45& maps, bool centredPost);

/// Spec 3.5, the vector part (smooth_holes.cpp): each hole's cell-staircase outline moves onto
/// the model's vector contours where they run within 0.75 pitch of it, then becomes the polygon
/// of fewest edges within 2 pitches of it (chords between its points, or edges that straddle
/// it with free corners), in the hole's ring, its patch's inner ring and the cuts.
/// A hole whose new outline would come within half a pitch of another edge of its patch keeps
/// its staircase. The result is returned only if it passes both checks; else `plan`
/// unchanged. `smoothed` counts holes.
Plan smoothHoleOutlines(const Plan& plan, const Maps45& maps, const CheckOptions& checks, size_t& smoothed);

/// Spec 3.10: legs and beams until 1-/2-path propagation from {B, F} proves every patch rigid,
/// or maxRounds rounds. Changes grid (sliced from these strips) in place, only ever turning a
/// column into another monotonic staircase, and never leaving a patch piece narrower than
/// minWidthCells.
struct SupportSettings {
  int widthCells = 1;
  int minFoldCells = 0;
  int maxRounds = 400;
};
struct Support {
  bool leg = true;
  int first = 0, last = 0;  ///< columns
};
struct StabiliseOutcome {
  std::vector<Support> supports;
  bool proven = false;               ///< every patch rigid by propagation
  std::vector<bool> unstableColumn;  ///< columns holding a patch not proven rigid
};
StabiliseOutcome stabilise(PlaneGrid& grid, const std::vector<Strip>& strips, const SupportSettings& settings);

/// A grid's plan and the exact checks' verdict on it (fit.cpp).
struct Built {
  Patches patches;
  Plan plan;
  bool valid = false;  ///< passed checkFoldability and checkStability
  std::string why;     ///< the first reason it did not
};
Result<Built> buildChecked(const PlaneGrid& grid, const CheckOptions& checks);

/// Thesis 5.2.2 (strengthen.cpp): while patches of `built` are weak, add the support (a V
/// wall from under an H patch down to the floor, or an H shelf from a V patch back to the
/// back, over a window of columns) with the best deflection relieved per cell changed, keep it
/// only if the plan still passes the checks, and analyse again. On return `grid`, `built` and
/// `strength` describe the final design.
struct StrengthenSettings {
  StrengthOptions strength;
  Paper paper;
  CorrectionStrategy strategy = CorrectionStrategy::MultiRelief;
  int maxRounds = 20;
  int widthCells = 1;  ///< narrowest support window (w_s)
  CheckOptions checks;
};
struct Strengthening {
  bool wall = true;  ///< a V wall down to the floor; else an H shelf back to the back
  int first = 0, last = 0;  ///< columns
  double offsetMm = 0;      ///< the new plane's depth (wall) or height (shelf)
  size_t cells = 0;         ///< cells whose plane changed
  std::string reason;
};
Result<std::vector<Strengthening>> strengthen(PlaneGrid& grid, Built& built, StrengthReport& strength,
                                              const StrengthenSettings& settings);

/// The patches proven rigid by 1-/2-path propagation (spec 2.9), per id of `patches`. Folds
/// shorter than minFoldCells are no hinge.
std::vector<bool> provenRigid(const Patches& patches, int minFoldCells);

}  // namespace popcard::detail
