// Slice positioning (spec 3.4): x-strips, then per strip the least-cost descending staircase.
//
// Why a staircase per strip: along one plan column, a chain B - H1 - V1 - ... - Vn - F whose
// V depths grow and H heights fall is a monotonic B-F path (spec 2.5), and every fold of it is
// consistent (Lemma D2) by construction, so foldability never needs repairing afterwards. The
// DP chooses the fold rows and depths together, which is the "phase" optimisation of spec 3.4:
// slanted or curved surfaces become staircases where a band pays for itself (bandCostMm2),
// occlusion jumps become connector H bands (case (e) of spec 3.7), floating fronts become
// walls down to the floor (case (c)).
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "contour_image.h"
#include "design_stages.h"
#include "numbers.h"
#include "popcard/fidelity.h"

namespace popcard::detail {

namespace {

// Segments smaller than this many minimum-width squares do not force strip boundaries: their
// contours are too short to be worth a cut across the whole strip.
constexpr double kBoundarySegmentSquares = 4;

// Weight of the depth error of a structure plane over a row where the strip sees the base
// past the model: through an opening (cutHoles cuts it out if the model encloses it) or below
// the model, down to the floor. Covering the base there costs little next to dropping the
// model above it to avoid covering it: the arch of a torus, a lintel, or a part that floats or
// juts out of the back, whose only support is a wall down to the floor. At full weight a
// 10 mm slab floating 20 mm above the floor, or jutting 16 mm out of the back, got no patch at
// all; seen from in front, the wall weighs the same.
constexpr double kSeeThroughWeight = 0.25;
// The same below the model in a strip that carries a floating part (sliceStrips' carryStrip):
// at 0.25, slabs 5 mm thick floating 40-80 mm up, or jutting out of the back that high, still
// got no patch; at 0.05 all of them stand on legs.
constexpr double kCarryWeight = 0.05;
// The same where most of the strip's columns see the base through an opening the model
// encloses in the 45-degree view (between a colonnade's columns, a ring's hole): cutHoles cuts
// that out, so the plane there is hardly seen.
constexpr double kEnclosedWeight = 0.05;

// Columns stay in one strip while they differ by more than the gap on at most this many
// minimum widths of rows; a contour crossing the profile obliquely differs on a few rows only.
constexpr int kDifferingWidths = 2;

}  // namespace

std::vector<Strip> chooseStrips(const Maps45& maps, const Segmentation& segmentation, const GridShape& shape,
                                const SliceSettings& settings) {
  const int w = shape.minWidthCells;
  std::vector<bool> boundary(size_t(shape.columns) + 1, false);
  const double minArea = kBoundarySegmentSquares * double(w) * double(w);
  for (const Segment& s : segmentation.segments)
    if (!s.isBase && double(s.cellCount) >= minArea) {
      boundary[size_t(s.minColumn)] = true;
      boundary[size_t(s.maxColumn) + 1] = true;
    }
  const auto differs = [&](int a, int b) {
    int n = 0;
    for (int j = 0; j < shape.rows; ++j)
      if (std::fabs(maps.depthMm[shape.cell(a, j)] - maps.depthMm[shape.cell(b, j)]) > settings.stripGapMm) ++n;
    return n > kDifferingWidths * w;
  };
  std::vector<Strip> strips;
  int start = 0;
  for (int c = 1; c < shape.columns; ++c)
    if (c - start >= w && (boundary[size_t(c)] || differs(c, start))) {
      strips.push_back({start, c - 1});
      start = c;
    }
  strips.push_back({start, shape.columns - 1});
  if (strips.size() > 1 && strips.back().last - strips.back().first + 1 < w) {
    strips[strips.size() - 2].last = strips.back().last;
    strips.pop_back();
  }
  return strips;
}

bool mirrorSymmetric(const Maps45& maps) {
  const size_t columns = size_t(maps.columns);
  size_t model = 0, differing = 0;
  for (size_t j = 0; j < size_t(maps.rows); ++j)
    for (size_t i = 0; i < columns; ++i) {
      const size_t a = j * columns + i, b = j * columns + columns - 1 - i;
      model += maps.triangle[a] >= 0;
      differing += (maps.triangle[a] >= 0) != (maps.triangle[b] >= 0) ||
                   std::fabs(maps.depthMm[a] - maps.depthMm[b]) > 2 * maps.pitchMm;
    }
  return model > 0 && 100 * differing <= model;
}

std::vector<Strip> mirroredStrips(const std::vector<Strip>& strips, int columns) {
  const int centre = (columns - 1) / 2;
  std::vector<Strip> out;
  for (const Strip& s : strips) {
    if (s.last < centre) {
      out.push_back(s);
      continue;
    }
    out.push_back({s.first, columns - 1 - s.first});
    break;
  }
  for (size_t k = out.size() - 1; k-- > 0;) out.push_back({columns - 1 - out[k].last, columns - 1 - out[k].first});
  return out;
}

void mirrorLeftHalf(PlaneGrid& grid) {
  const GridShape& g = grid.shape;
  for (int j = 0; j < g.rows; ++j)
    for (int i = g.columns - g.columns / 2; i < g.columns; ++i) grid.keys[g.cell(i, j)] = grid.keys[g.cell(g.columns - 1 - i, j)];
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The fit aims at the metrics as measured by default: a model cell is shown well by a plane
// within their surface tolerance and angle, and contours are their depth jumps and creases,
// matched within their chamfer radius. Depth along the 45-degree view is (u + 2 s) / sqrt 2,
// so there a step of s crosses the jump at 2 / sqrt 2 of it.
constexpr FidelityOptions kMetrics{};
constexpr double kJump45Mm = kMetrics.contourDepthJumpMm / 1.4142135623730951;
// A row of false contour along a strip boundary costs contourCostMm2 / strip width (a fold's
// false contour spans the whole strip) times these weights, the best of sweeps over the shared
// and assimp models at 1, 0.5 and 0.25 mm. A box has one V for the whole strip: a step in depth
// from its neighbour's V is seen from in front over the box's full height, where a staircase
// can step back to it, so boxes weigh the front view more and the 45-degree view less.
struct SideWeights {
  double view45, front;
};
constexpr SideWeights kStaircaseSides{1, 0.5}, kBoxSides{0.5, 2};

// What the DP fits in one strip, per row j (plan) or front row k.
struct StripProfile {
  int width = 0;                       ///< columns
  std::vector<float> target;           ///< median 45-degree depth, mm
  std::vector<float> seeThrough;       ///< weight of a row that sees past the model, else 1
  std::vector<int> modelCells;         ///< columns showing the model
  /// Sorted depths of the row's model cells whose normal suits a V (facingFront) or an H.
  std::vector<std::vector<float>> facingFront, facingUp;
  std::vector<float> front;            ///< median front depth per front row
  std::vector<float> frontSeeThrough;  ///< weight of a front row that sees past the model, else 1
  std::vector<double> frontAbove;      ///< sum of front[k] for k < index: what rows above a first V hide
  /// Share of the strip's columns with a model contour pixel near row j (45-degree view) or
  /// front row k (front view), within the metrics' chamfer radius.
  std::vector<double> contour45, contourFront;
  /// The strip to the left as designed (empty for the first strip): its s per row and its
  /// front depth per front row; and whether the model has a contour at the boundary there.
  std::vector<double> left45, leftFront;
  std::vector<uint8_t> boundary45, boundaryFront;
  double deepestMm = 0;                ///< largest model depth in the strip
};

int countWithin(const std::vector<float>& sorted, double centre, double radius) {
  return int(std::upper_bound(sorted.begin(), sorted.end(), float(centre + radius)) -
             std::lower_bound(sorted.begin(), sorted.end(), float(centre - radius)));
}

// The DP of one strip. Rows run top to bottom; the state at row j is what that row's cells are:
//   back B (V level 0), floor F, a structure V at level m (depth m * pitch), or a structure H
//   whose level at the row's top edge is m (its cells show depth (m + 0.5) * pitch, and its
//   height is (topRows - j + m) * pitch). A band may end only once it is the minimum width
//   (w rows) wide, so a state stands for a band at least that wide: a new band is entered w rows
//   at once, its cost summed row by row, and lands in its state at its w-th row.
class StaircaseDp {
 public:
  StaircaseDp(const GridShape& shape, bool box, const SliceSettings& settings)
      : g_(shape), box_(box), sides_(box ? kBoxSides : kStaircaseSides), bandRows_(shape.minWidthCells), settings_(settings) {}

  // The cost the DP gives the column `keys` (one key per row), summed as the DP sums it: each
  // row's plane, each fold's cost, a cut cost where the column leaves the left strip's; infinite
  // for a column the DP cannot make by its moves (band widths are not checked).
  double pathCost(const StripProfile& profile, const std::vector<int32_t>& left, const std::vector<int32_t>& keys) {
    start(profile, left);
    double c = 0;
    int st = -1;
    for (int j = 0; j < g_.rows && c != kInf; ++j) {
      prepareRow(j, left);
      const int s = j % bandRows_, to = stateOfKey(j, keys[size_t(j)]);
      if (to < 0) return kInf;
      const double row = to == floorState_ ? floorCosts_[size_t(s)] : rowCost(s, to / levels_, to % levels_);
      if (j == 0) {
        if (to != index(0, 0)) return kInf;
        c = row;
        st = to;
        continue;
      }
      const int mode = st == floorState_ ? 2 : st / levels_, m = st % levels_;
      if (to == st && mode != 1) {
        // the same V, or F
      } else if (mode == 0 && to == floorState_ && m == j - g_.topRows) {
        c = afterVFold(c, j, m);
      } else if (mode == 0 && m != j - g_.topRows && to == index(1, m) && (m == 0 || !box_)) {
        c = afterVFold(c, j, m);
      } else if (mode == 1 && to == index(1, m + 1)) {
        // the same H, one level deeper at this row's top
      } else if (mode == 1 && to == index(0, m + 1)) {
        c = afterHFold(c, j, m);
      } else {
        return kInf;
      }
      c += row;
      if (leftState_[size_t(j - 1)] == st && leftState_[size_t(j)] != to) c += settings_.cutCostMm2;
      st = to;
    }
    return st == floorState_ ? c : kInf;
  }

  // keysOut[j]: the plane key of row j. left[j]: the key of the same row in the strip to the
  // left, or -1. A structure plane much deeper than the strip's deepest model point can only
  // add error, so levels stop a few bands beyond it (this halves the DP on typical models).
  void solve(const StripProfile& profile, const std::vector<int32_t>& left, std::vector<int32_t>& keysOut) {
    start(profile, left);
    const int rows = g_.rows;
    landing_.assign(size_t(bandRows_) * size_t(stateCount_), kInf);
    landingFrom_.assign(size_t(bandRows_) * size_t(stateCount_), 0);
    back_.resize(size_t(rows) * size_t(stateCount_));
    cur_.assign(size_t(stateCount_), kInf);
    next_.assign(size_t(stateCount_), kInf);
    for (int j = 0; j < std::min(bandRows_, rows); ++j) prepareRow(j, left);
    cur_[size_t(index(0, 0))] = vCosts_[0];
    for (int j = 1; j < rows; ++j) {
      if (j + bandRows_ - 1 < rows) prepareRow(j + bandRows_ - 1, left);
      // Bands that entered w - 1 rows ago land first, so that at equal cost a landing band wins
      // over one continuing from above: the choice a DP over run lengths makes.
      slot_ = j % bandRows_;
      double* landing = &landing_[size_t(slot_) * size_t(stateCount_)];
      int32_t* from = &landingFrom_[size_t(slot_) * size_t(stateCount_)];
      for (int st = 0; st < stateCount_; ++st) {
        next_[size_t(st)] = landing[st];
        if (landing[st] != kInf) back_[size_t(j) * size_t(stateCount_) + size_t(st)] = -1 - from[st];
        landing[st] = kInf;
      }
      for (int mode = 0, st = 0; mode < 2; ++mode)
        for (int m = 0; m < levels_; ++m, ++st)
          if (cur_[size_t(st)] != kInf) expand(j, st, mode, m, cur_[size_t(st)]);
      if (cur_[size_t(floorState_)] != kInf) {
        alignedAbove_ = leftState_[size_t(j - 1)] == floorState_;
        relax(j, floorState_, floorState_, floorCosts_[size_t(slot_)], cur_[size_t(floorState_)]);
      }
      std::swap(cur_, next_);
    }
    // The floor state is always reachable: B can fold onto F at the central fold. A back
    // pointer below zero marks a band that landed: its w rows share its plane.
    int st = floorState_;
    keysOut.assign(size_t(rows), kFloorKey);
    for (int j = rows - 1; j >= 0;) {
      const int32_t pointer = j > 0 ? back_[size_t(j) * size_t(stateCount_) + size_t(st)] : 0;
      if (pointer >= 0) {
        keysOut[size_t(j)] = keyOf(j, st);
        st = pointer;
        --j;
        continue;
      }
      const int mode = st / levels_;
      for (int k = 0; k < bandRows_; ++k) keysOut[size_t(j - k)] = keyOf(j - k, index(mode, st % levels_ - mode * k));
      st = -1 - pointer;
      j -= bandRows_;
    }
  }

 private:
  void start(const StripProfile& profile, const std::vector<int32_t>& left) {
    profile_ = &profile;
    levels_ = std::min(g_.closedCells + 1, int(std::ceil(profile.deepestMm / g_.pitchMm)) + 2 * bandRows_ + 2);
    floorState_ = 2 * levels_;
    stateCount_ = floorState_ + 1;
    leftState_.resize(size_t(g_.rows));
    for (int j = 0; j < g_.rows; ++j) leftState_[size_t(j)] = stateOfKey(j, left[size_t(j)]);
    // Row costs run w rows ahead of the DP, for the bands entered at the current row.
    vCosts_.assign(size_t(bandRows_) * size_t(levels_), kInf);
    hCosts_.assign(size_t(bandRows_) * size_t(levels_), kInf);
    floorCosts_.assign(size_t(bandRows_), kInf);
  }
  int index(int mode, int level) const { return mode * levels_ + level; }
  // The cost of plane (mode, m) in the row prepared in slot s (row j is in slot j mod w).
  double rowCost(int s, int mode, int m) const {
    return (mode == 0 ? vCosts_ : hCosts_)[size_t(s) * size_t(levels_) + size_t(m)];
  }

  // The state that gives row j this key (or the floor state); -1 for no key (-1) or a level
  // the DP does not reach.
  int stateOfKey(int j, int32_t key) const {
    if (key == kFloorKey) return floorState_;
    if (key < 0) return -1;
    const int planeLevel = detail::levelOf(key);
    const int m = isV(key) ? planeLevel : planeLevel - (g_.topRows - j);
    if (m < 0 || m >= levels_) return -1;
    return index(isV(key) ? 0 : 1, m);
  }

  int32_t keyOf(int j, int st) const {
    if (st == floorState_) return kFloorKey;
    const int m = st % levels_;
    return st < levels_ ? vKey(m) : hKey(g_.topRows - j + m);
  }

  // Row j's cost of each plane, infinite where the plane is not allowed there: V2 and V5 at
  // every corner of the cell (the conditions are linear, spec 2.3); B and F are exempt from V5
  // and B only lives above the central fold. Tabulated per row so the DP's inner loop is a
  // lookup. A plane pays its depth error against the strip's median, the share of the row's
  // model cells it shows badly (surfaceMissCostMm), and a V its error in the front view, where
  // plan row j at depth level m shows at front row j - m (y = u + d).
  void prepareRow(int j, const std::vector<int32_t>& left) {
    double* vCost = &vCosts_[size_t(j % bandRows_) * size_t(levels_)];
    double* hCost = &hCosts_[size_t(j % bandRows_) * size_t(levels_)];
    const StripProfile& pr = *profile_;
    const double p = g_.pitchMm, tgt = double(pr.target[size_t(j)]), coherence = settings_.coherenceCostMm * p;
    const int t = g_.topRows;
    const int32_t l = left[size_t(j)];
    const double weight = pr.seeThrough[size_t(j)];
    const double missCost = settings_.surfaceMissCostMm * p / double(pr.width);
    const int model = pr.modelCells[size_t(j)];
    const auto& front = pr.facingFront[size_t(j)];
    const auto& up = pr.facingUp[size_t(j)];
    const auto cost = [&](double s, int32_t key, double w) {
      return std::fabs(s - tgt) * p * w + (l >= 0 && l != key ? coherence : 0);
    };
    // A plane further than a contour jump from the strip to its left draws a false vertical
    // contour along this row of the boundary, unless the model has one there.
    const bool hasLeft = !pr.left45.empty();
    const double side = settings_.contourCostMm2 / double(pr.width);
    const auto side45 = [&](double sCell) {
      return hasLeft && !pr.boundary45[size_t(j)] && std::fabs(sCell - pr.left45[size_t(j)]) > kJump45Mm
                 ? sides_.view45 * side
                 : 0.0;
    };
    for (int m = 0; m < levels_; ++m) {
      const bool vOk = m == 0 ? j < t : structurePlaneFits(g_, true, m, j);
      double v = kInf;
      if (vOk) {
        v = cost(m * p, vKey(m), m == 0 ? 1 : weight) +
            missCost * (model - countWithin(front, m * p, kMetrics.surfaceToleranceMm)) + side45(m * p);
        // Through an opening, the hole cut there shows the back in front too (cutHoles);
        // above the card's top (j < m) the model has nothing to show.
        const double shown = j >= m ? double(pr.front[size_t(j - m)]) : 0.0;
        const double frontWeight = j >= m ? std::min(double(pr.frontSeeThrough[size_t(j - m)]), weight) : weight;
        if (m > 0) v += settings_.frontWeight * frontWeight * p * std::fabs(m * p - shown);
        if (m > 0 && j >= m && hasLeft && !pr.boundaryFront[size_t(j - m)] &&
            std::fabs(m * p - pr.leftFront[size_t(j - m)]) > kMetrics.contourDepthJumpMm)
          v += sides_.front * side;
      }
      vCost[m] = v;
      const bool hOk = structurePlaneFits(g_, false, t - j + m, j);
      hCost[m] = hOk ? cost((m + 0.5) * p, hKey(t - j + m), weight) +
                           missCost * (model - countWithin(up, (m + 0.5) * p, kMetrics.surfaceToleranceMm)) +
                           side45((m + 0.5) * p)
                     : kInf;
    }
    const double floorS = (j - t + 0.5) * p;
    floorCosts_[size_t(j % bandRows_)] =
        j >= t ? cost(floorS, kFloorKey, 1) + missCost * (model - countWithin(up, floorS, kMetrics.surfaceToleranceMm))
               : kInf;
  }

  // The front view above a column's first V shows the back: leaving B at row j (to an H of
  // height (t - j) pitch, or to F at the central fold) hides the model above that height.
  double hiddenAbove(int j) const { return settings_.frontWeight * g_.pitchMm * profile_->frontAbove[size_t(j)]; }

  // Moves from state `from` (path cost `cost`) into state `to`, whose plane costs `rowCost` in
  // row j. Row j - 1 matched the strip to the left and row j does not: a cut line starts here.
  void relax(int j, int from, int to, double rowCost, double cost) {
    double c = cost + rowCost;
    if (alignedAbove_ && leftState_[size_t(j)] != to) c += settings_.cutCostMm2;
    if (c < next_[size_t(to)]) {
      next_[size_t(to)] = c;
      back_[size_t(j) * size_t(stateCount_) + size_t(to)] = from;
    }
  }

  // From state `from`, a new band of plane (mode, level m at row j) starting at row j: its w
  // rows are summed one by one, in the order a DP over run lengths adds them, so costs and ties
  // come out the same; it lands at its last row.
  void enter(int j, int from, int mode, int m, double cost) {
    if (bandRows_ == 1) return relax(j, from, index(mode, m), rowCost(slot_, mode, m), cost);
    double c = cost + rowCost(slot_, mode, m);
    if (alignedAbove_ && leftState_[size_t(j)] != index(mode, m)) c += settings_.cutCostMm2;
    const int last = j + bandRows_ - 1;
    if (last >= g_.rows) return;
    for (int r = j + 1, s = slot_; r <= last && c != kInf; ++r) {
      s = s + 1 == bandRows_ ? 0 : s + 1;
      const bool aligned = leftState_[size_t(r - 1)] == index(mode, m);
      m += mode;
      if (m >= levels_) return;
      c += rowCost(s, mode, m);
      if (aligned && leftState_[size_t(r)] != index(mode, m)) c += settings_.cutCostMm2;
    }
    const size_t slot = size_t(slot_ == 0 ? bandRows_ - 1 : slot_ - 1) * size_t(stateCount_) + size_t(index(mode, m));
    if (c < landing_[slot]) {
      landing_[slot] = c;
      landingFrom_[slot] = from;
    }
  }

  // Path cost c plus the fold at the boundary above row j, leaving V level m (to an H, or to F
  // when m == j - topRows: the last V meets the floor at u = -d): a fold is a crease in the
  // 45-degree view, a false one off the model's contours; leaving B hides the model above
  // (hiddenAbove); a new H band pays bandCost, F none. Added in this order, which the designs
  // were tuned with.
  double afterVFold(double c, int j, int m) const {
    if (m != j - g_.topRows) c += settings_.bandCostMm2;
    return c + (m == 0 ? hiddenAbove(j) : 0) + foldCost(j);
  }
  // Likewise leaving an H whose level at row j - 1's top is m, for a V band at level m + 1: its
  // top is a step in the front view too, at front row j - (m + 1).
  double afterHFold(double c, int j, int m) const {
    const int k = j - (m + 1);
    return c + settings_.bandCostMm2 + foldCost(j) +
           settings_.contourCostMm2 * (1 - (k >= 0 ? profile_->contourFront[size_t(k)] : 0.0));
  }
  double foldCost(int j) const { return settings_.contourCostMm2 * (1 - profile_->contour45[size_t(j)]); }

  // A box needs no band counter: its structure H is the one after B and its structure V the
  // one after that H, so it only forbids V -> structure H.
  void expand(int j, int st, int mode, int m, double c) {
    alignedAbove_ = leftState_[size_t(j - 1)] == st;
    if (mode == 0) {
      relax(j, st, st, rowCost(slot_, 0, m), c);
      if (m == j - g_.topRows)
        relax(j, st, floorState_, floorCosts_[size_t(slot_)], afterVFold(c, j, m));
      else if (m == 0 || !box_)
        enter(j, st, 1, m, afterVFold(c, j, m));
      return;
    }
    if (m + 1 >= levels_) return;
    relax(j, st, index(1, m + 1), rowCost(slot_, 1, m + 1), c);
    enter(j, st, 0, m + 1, afterHFold(c, j, m));
  }

  const GridShape& g_;
  const bool box_;
  const SideWeights sides_;
  const int bandRows_;  ///< w: the fewest rows a band spans
  int levels_ = 0, floorState_ = 0, stateCount_ = 0;
  int slot_ = 0;  ///< the slot of the row being solved
  const SliceSettings& settings_;
  /// Per row and state, the state of the row above; -1 - s for a band that landed here from s,
  /// w rows above its first row.
  std::vector<int32_t> back_;
  const StripProfile* profile_ = nullptr;
  std::vector<int> leftState_;  ///< per row, the state of the left strip's key there, or -1
  bool alignedAbove_ = false;   ///< the state being expanded matches it
  std::vector<double> cur_, next_;
  /// Row costs per plane of the last w rows prepared (row j in slot j mod w).
  std::vector<double> vCosts_, hCosts_, floorCosts_;
  /// Per slot (landing row mod w) and state: the cheapest band landing there, and its source.
  std::vector<double> landing_;
  std::vector<int32_t> landingFrom_;
};

// Contour pixels of a columns x rows view, dilated by the metrics' chamfer radius: 1 where a
// contour pixel is near.
std::vector<uint8_t> nearContour(const std::vector<uint8_t>& contour, int columns, int rows) {
  const std::vector<std::pair<int, int>> disc = discOffsets(kMetrics.contourTolerancePixels);
  const auto index = [columns](int i, int j) { return size_t(j) * size_t(columns) + size_t(i); };
  std::vector<uint8_t> near(contour.size(), 0);
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i) {
      if (!contour[index(i, j)]) continue;
      for (const auto& [di, dj] : disc)
        if (i + di >= 0 && j + dj >= 0 && i + di < columns && j + dj < rows) near[index(i + di, j + dj)] = 1;
    }
  return near;
}

// Per row, the share of the strip's columns near a contour.
std::vector<double> contourShare(const std::vector<uint8_t>& near, int columns, int rows, const Strip& strip) {
  std::vector<double> share(size_t(rows), 0.0);
  const double width = strip.last - strip.first + 1;
  for (int j = 0; j < rows; ++j) {
    int n = 0;
    for (int i = strip.first; i <= strip.last; ++i) n += near[size_t(j) * size_t(columns) + size_t(i)];
    share[size_t(j)] = n / width;
  }
  return share;
}

// Front cells that see the back through an opening the model encloses in the front view: not
// linked to the view's border through other cells that see the back.
std::vector<bool> enclosedFrontOpenings(const Maps45& maps) {
  GridShape front;
  front.columns = maps.columns;
  front.rows = maps.frontRows;
  std::vector<bool> open(maps.frontDepthMm.size());
  for (size_t c = 0; c < open.size(); ++c) open[c] = maps.frontDepthMm[c] <= 0;
  const std::vector<bool> outside = reachedFromBorder(front, open);
  for (size_t c = 0; c < open.size(); ++c) open[c] = open[c] && !outside[c];
  return open;
}

// What a strip whose column is `keys` shows its right neighbour: s per row, and its V bands
// tiling the front view.
void shownBeside(const GridShape& shape, int frontRows, const std::vector<int32_t>& keys, std::vector<double>& view45,
                 std::vector<double>& front) {
  view45.assign(size_t(shape.rows), 0.0);
  front.assign(size_t(frontRows), 0.0);
  for (int j = 0; j < shape.rows; ++j) {
    const int32_t key = keys[size_t(j)];
    view45[size_t(j)] = cellDepthMm(shape, key, j);
    const int m = isV(key) ? levelOf(key) : 0;
    if (m > 0 && j >= m && j - m < frontRows) front[size_t(j - m)] = m * shape.pitchMm;
  }
}

StripProfile profileOf(const Maps45& maps, const GridShape& shape, const Strip& strip, const SliceGuides& guides,
                       bool carry) {
  StripProfile pr;
  pr.width = strip.last - strip.first + 1;
  const auto rows = size_t(shape.rows);
  pr.target.resize(rows);
  pr.seeThrough.resize(rows);
  pr.modelCells.assign(rows, 0);
  pr.facingFront.resize(rows);
  pr.facingUp.resize(rows);
  const float cosine = float(std::cos(kMetrics.surfaceNormalDeg * kPi / 180));
  std::vector<float> column;
  int firstModel = shape.rows, lastModel = -1;
  for (int j = 0; j < shape.rows; ++j) {
    column.clear();
    for (int i = strip.first; i <= strip.last; ++i) {
      const size_t c = shape.cell(i, j);
      const float depth = maps.depthMm[c];
      column.push_back(depth);
      if (maps.triangle[c] < 0) continue;
      pr.deepestMm = std::max(pr.deepestMm, double(depth));
      ++pr.modelCells[size_t(j)];
      if (maps.normals[3 * c + 2] >= cosine) pr.facingFront[size_t(j)].push_back(depth);
      if (maps.normals[3 * c + 1] >= cosine) pr.facingUp[size_t(j)].push_back(depth);
    }
    std::sort(pr.facingFront[size_t(j)].begin(), pr.facingFront[size_t(j)].end());
    std::sort(pr.facingUp[size_t(j)].begin(), pr.facingUp[size_t(j)].end());
    if (pr.modelCells[size_t(j)] > 0) firstModel = std::min(firstModel, j), lastModel = j;
    const auto mid = column.begin() + std::ptrdiff_t(column.size() / 2);
    std::nth_element(column.begin(), mid, column.end());
    pr.target[size_t(j)] = *mid;
  }
  const double below = carry ? kCarryWeight : kSeeThroughWeight;
  for (int j = 0; j < shape.rows; ++j) {
    int enclosed = 0;
    for (int i = strip.first; i <= strip.last; ++i) enclosed += guides.enclosed45[shape.cell(i, j)];
    pr.seeThrough[size_t(j)] = float(j > lastModel && lastModel >= 0 ? below
                                     : 2 * enclosed > pr.width ? kEnclosedWeight
                                     : j > firstModel && 2 * pr.modelCells[size_t(j)] < pr.width ? kSeeThroughWeight
                                                                                                 : 1);
  }
  pr.front.resize(size_t(maps.frontRows));
  pr.frontAbove.assign(size_t(maps.frontRows) + 1, 0.0);
  for (int k = 0; k < maps.frontRows; ++k) {
    column.clear();
    for (int i = strip.first; i <= strip.last; ++i)
      column.push_back(maps.frontDepthMm[size_t(k) * size_t(maps.columns) + size_t(i)]);
    const auto mid = column.begin() + std::ptrdiff_t(column.size() / 2);
    std::nth_element(column.begin(), mid, column.end());
    pr.front[size_t(k)] = *mid;
    pr.frontAbove[size_t(k) + 1] = pr.frontAbove[size_t(k)] + double(*mid);
  }
  // Past the model in front: below its lowest row in the strip, or through an enclosed opening
  // in at least half the strip's columns.
  int lowestFront = -1;
  std::vector<int> enclosed(size_t(maps.frontRows), 0);
  for (int k = 0; k < maps.frontRows; ++k)
    for (int i = strip.first; i <= strip.last; ++i) {
      const size_t c = size_t(k) * size_t(maps.columns) + size_t(i);
      if (maps.frontDepthMm[c] > 0) lowestFront = k;
      enclosed[size_t(k)] += guides.enclosedFront[c];
    }
  pr.frontSeeThrough.resize(size_t(maps.frontRows));
  for (int k = 0; k < maps.frontRows; ++k)
    pr.frontSeeThrough[size_t(k)] = float(lowestFront >= 0 && k > lowestFront ? below
                                          : 2 * enclosed[size_t(k)] >= pr.width ? kSeeThroughWeight
                                                                               : 1);
  pr.contour45 = contourShare(guides.nearContour45, maps.columns, maps.rows, strip);
  pr.contourFront = contourShare(guides.nearContourFront, maps.columns, maps.frontRows, strip);
  if (strip.first > 0) {
    pr.boundary45.resize(size_t(maps.rows));
    pr.boundaryFront.resize(size_t(maps.frontRows));
    for (int j = 0; j < maps.rows; ++j)
      pr.boundary45[size_t(j)] = guides.nearContour45[size_t(j) * size_t(maps.columns) + size_t(strip.first)];
    for (int k = 0; k < maps.frontRows; ++k)
      pr.boundaryFront[size_t(k)] = guides.nearContourFront[size_t(k) * size_t(maps.columns) + size_t(strip.first)];
  }
  return pr;
}

}  // namespace

std::vector<bool> enclosedOpenings45(const Maps45& maps) {
  GridShape view;
  view.columns = maps.columns;
  view.rows = maps.rows;
  std::vector<bool> enclosed(maps.triangle.size());
  for (size_t c = 0; c < enclosed.size(); ++c) enclosed[c] = maps.triangle[c] < 0;
  const std::vector<bool> outside = reachedFromBorder(view, enclosed);
  for (size_t c = 0; c < enclosed.size(); ++c) enclosed[c] = enclosed[c] && !outside[c];
  const float up = float(std::cos(kMetrics.surfaceNormalDeg * kPi / 180));
  for (int i = 0; i < maps.columns; ++i)
    for (int j = 1; j < maps.rows; ++j) {
      const size_t c = view.cell(i, j);
      if (maps.triangle[c] >= 0 && maps.normals[3 * c + 1] >= up && enclosed[view.cell(i, j - 1)]) enclosed[c] = true;
    }
  return enclosed;
}

SliceGuides sliceGuides(const Maps45& maps, const ModelContours& model) {
  return {nearContour(model.view45, maps.columns, maps.rows), nearContour(model.front, maps.columns, maps.frontRows),
          enclosedFrontOpenings(maps), enclosedOpenings45(maps)};
}

PlaneGrid sliceStrips(const Maps45& maps, const SliceGuides& guides, const GridShape& shape,
                      const std::vector<Strip>& strips, const std::vector<bool>& boxStrip, const SliceSettings& settings,
                      const std::vector<bool>& carryStrip, const std::vector<std::vector<float>>& targets) {
  PlaneGrid grid;
  grid.shape = shape;
  grid.keys.assign(size_t(shape.columns) * size_t(shape.rows), kFloorKey);
  StaircaseDp open(shape, false, settings), box(shape, true, settings);
  std::vector<int32_t> left(size_t(shape.rows), -1), keys;
  std::vector<double> left45, leftFront;
  for (size_t s = 0; s < strips.size(); ++s) {
    const Strip& strip = strips[s];
    StripProfile profile = profileOf(maps, shape, strip, guides, !carryStrip.empty() && carryStrip[s]);
    profile.left45 = left45;
    profile.leftFront = leftFront;
    if (!targets.empty()) profile.target = targets[s];
    (boxStrip[s] ? box : open).solve(profile, left, keys);
    for (int j = 0; j < shape.rows; ++j)
      for (int i = strip.first; i <= strip.last; ++i) grid.keys[shape.cell(i, j)] = keys[size_t(j)];
    left = keys;
    shownBeside(shape, maps.frontRows, keys, left45, leftFront);
  }
  return grid;
}

double staircaseCost(const Maps45& maps, const SliceGuides& guides, const GridShape& shape, const Strip& strip,
                     bool box, const SliceSettings& settings, const std::vector<int32_t>& leftKeys,
                     const std::vector<int32_t>& keys) {
  StripProfile profile = profileOf(maps, shape, strip, guides, false);
  if (!leftKeys.empty()) shownBeside(shape, maps.frontRows, leftKeys, profile.left45, profile.leftFront);
  const std::vector<int32_t> left = leftKeys.empty() ? std::vector<int32_t>(size_t(shape.rows), -1) : leftKeys;
  return StaircaseDp(shape, box, settings).pathCost(profile, left, keys);
}

}  // namespace popcard::detail
