// Surface segmentation of the 45-degree maps (spec 3.3, 4.2).
//
// Order of work: region growing over non-side-facing model cells and over each base; then the
// side-facing cells (which have no meaningful phi) join the neighbouring segment closest in 3D;
// then segments under A_min merge into their most similar 3D-continuous neighbour, in passes
// until none can merge; then classification and contour labelling.
#include "popcard/segment.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <numeric>
#include <string>
#include <vector>

#include "numbers.h"
#include "union_find.h"

namespace popcard {

namespace {

constexpr int32_t kNone = -1;

enum class CellKind : uint8_t { Back, Floor, Side, Model };

Status badOption(const char* name, double value, const char* range) {
  return Status(ErrorCode::InvalidArgument, std::string("SegmentOptions.") + name + " = " +
                                                std::to_string(value) + " is outside " + range);
}

bool inRange(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

Status validate(const Maps45& maps, const SegmentOptions& o) {
  if (!inRange(o.normalAngleDeg, 0.1, 90)) return badOption("normalAngleDeg", o.normalAngleDeg, "0.1..90");
  if (!inRange(o.positionJumpPitches, 1, 100))
    return badOption("positionJumpPitches", o.positionJumpPitches, "1..100");
  if (!inRange(o.minSegmentAreaMm2, 0, 1e6))
    return badOption("minSegmentAreaMm2", o.minSegmentAreaMm2, "0..1e6");
  if (!inRange(o.frontAngleDeg, 0, 45)) return badOption("frontAngleDeg", o.frontAngleDeg, "0..45");
  if (!inRange(o.upAngleDeg, 45, 90)) return badOption("upAngleDeg", o.upAngleDeg, "45..90");
  if (!inRange(o.sideFacingDeg, 0, 90)) return badOption("sideFacingDeg", o.sideFacingDeg, "0..90");
  const size_t cells = size_t(std::max(maps.columns, 0)) * size_t(std::max(maps.rows, 0));
  if (maps.columns <= 0 || maps.rows <= 0 || !(std::isfinite(maps.pitchMm) && maps.pitchMm > 0) ||
      maps.depthMm.size() != cells || maps.normals.size() != 3 * cells ||
      maps.triangle.size() != cells || maps.part.size() != cells)
    return Status(ErrorCode::InvalidArgument,
                  "Maps45 is inconsistent (grid size, pitch or per-cell array lengths)");
  return Status::ok();
}

class Segmenter {
 public:
  Segmenter(const Maps45& maps, const SegmentOptions& options)
      : maps_(maps), options_(options), cells_(maps.depthMm.size()),
        tauP2_(options.positionJumpPitches * maps.pitchMm * options.positionJumpPitches * maps.pitchMm) {
    phi_.resize(cells_);
    kind_.resize(cells_);
    const double sideCos = std::cos(options.sideFacingDeg * kPi / 180);
    for (size_t c = 0; c < cells_; ++c) {
      const double nx = maps.normals[3 * c], ny = maps.normals[3 * c + 1], nz = maps.normals[3 * c + 2];
      phi_[c] = std::clamp(std::atan2(ny, nz) * 180 / kPi, 0.0, 90.0);
      if (maps.triangle[c] == Maps45::kBack) kind_[c] = CellKind::Back;
      else if (maps.triangle[c] == Maps45::kFloor) kind_[c] = CellKind::Floor;
      else kind_[c] = std::fabs(nx) > sideCos ? CellKind::Side : CellKind::Model;
    }
  }

  Segmentation run() {
    label_.assign(cells_, kNone);
    growAll([&](size_t a, size_t b) { return joins(a, b); },
            [&](size_t c) { return kind_[c] != CellKind::Side; });
    absorbSideCells();
    growAll([&](size_t a, size_t b) { return kind_[b] == CellKind::Side && continuous(a, b); },
            [&](size_t c) { return kind_[c] == CellKind::Side; });
    mergeSmallSegments();
    return finish();
  }

 private:
  // Squared 3D distance between the points two 4-neighbour cells show, (x, u + s, s), from
  // their depths alone: storing the points cost more in memory traffic than this arithmetic.
  // Squared, since only comparisons are needed.
  double neighbourSquaredDistance(size_t a, size_t b) const {
    const double ds = double(maps_.depthMm[b]) - double(maps_.depthMm[a]);
    const double p = maps_.pitchMm;
    const bool sameRow = maps_.columns > 1 && (b == a + 1 || a == b + 1);
    if (sameRow) return p * p + 2 * ds * ds;  // x differs by p
    const double dy = (b > a ? -p : p) + ds;                  // next row down: u drops by p
    return dy * dy + ds * ds;
  }
  bool continuous(size_t a, size_t b) const { return neighbourSquaredDistance(a, b) < tauP2_; }
  bool isBase(size_t c) const { return kind_[c] == CellKind::Back || kind_[c] == CellKind::Floor; }

  bool joins(size_t a, size_t b) const {
    if (kind_[a] != kind_[b]) return false;
    if (isBase(a)) return true;  // one segment per connected piece of back or floor
    if (kind_[a] == CellKind::Side) return false;
    if (options_.samePartOnly && maps_.part[a] != maps_.part[b]) return false;
    return std::fabs(phi_[a] - phi_[b]) < options_.normalAngleDeg && continuous(a, b);
  }

  template <typename F>
  void forNeighbours(size_t c, F&& f) const {
    const size_t j = c / size_t(maps_.columns), i = c - j * size_t(maps_.columns);
    if (i > 0) f(c - 1);
    if (i + 1 < size_t(maps_.columns)) f(c + 1);
    if (j > 0) f(c - size_t(maps_.columns));
    if (j + 1 < size_t(maps_.rows)) f(c + size_t(maps_.columns));
  }

  // Each pair of 4-neighbours once, as (left or upper cell, right or lower cell).
  template <typename F>
  void forNeighbourPairs(F&& f) const {
    const size_t columns = size_t(maps_.columns), rows = size_t(maps_.rows);
    for (size_t j = 0, c = 0; j < rows; ++j) {
      for (size_t i = 0; i < columns; ++i, ++c) {
        if (i + 1 < columns) f(c, c + 1);
        if (j + 1 < rows) f(c, c + columns);
      }
    }
  }

  // Flood fill from every unlabelled seed cell; `join` is tested on each (inside, outside) pair.
  template <typename Join, typename Seed>
  void growAll(Join&& join, Seed&& seed) {
    std::vector<size_t> stack;
    for (size_t start = 0; start < cells_; ++start) {
      if (label_[start] != kNone || !seed(start)) continue;
      const int32_t id = nextLabel_++;
      label_[start] = id;
      stack.push_back(start);
      while (!stack.empty()) {
        const size_t c = stack.back();
        stack.pop_back();
        forNeighbours(c, [&](size_t n) {
          if (label_[n] == kNone && join(c, n)) {
            label_[n] = id;
            stack.push_back(n);
          }
        });
      }
    }
  }

  // Breadth-first from the model segments into side-facing cells, each taking the labelled
  // model neighbour nearest in 3D; cells reachable only through the base stay for later.
  void absorbSideCells() {
    std::deque<size_t> queue;
    auto labelledModel = [&](size_t n) { return label_[n] != kNone && !isBase(n); };
    for (size_t c = 0; c < cells_; ++c) {
      if (kind_[c] != CellKind::Side) continue;
      bool touches = false;
      forNeighbours(c, [&](size_t n) { touches = touches || labelledModel(n); });
      if (touches) queue.push_back(c);
    }
    while (!queue.empty()) {
      const size_t c = queue.front();
      queue.pop_front();
      if (label_[c] != kNone) continue;
      double best = HUGE_VAL;
      forNeighbours(c, [&](size_t n) {
        if (labelledModel(n) && neighbourSquaredDistance(c, n) < best) {
          best = neighbourSquaredDistance(c, n);
          label_[c] = label_[n];
        }
      });
      forNeighbours(c, [&](size_t n) {
        if (kind_[n] == CellKind::Side && label_[n] == kNone) queue.push_back(n);
      });
    }
  }

  // Median phi per label (all cells have the same area, so the area-weighted median is plain).
  // The cells' phi are bucketed by label in one array (a counting sort) to avoid a vector per
  // label: this runs once per merge pass.
  std::vector<double> medianPhi(const std::vector<int32_t>& labels, int32_t count) const {
    std::vector<size_t> start(size_t(count) + 1, 0);
    for (size_t c = 0; c < cells_; ++c) ++start[size_t(labels[c]) + 1];
    std::partial_sum(start.begin(), start.end(), start.begin());
    std::vector<double>& bucketed = phiScratch_;  // reused: fresh pages cost more than the sort
    bucketed.resize(cells_);
    std::vector<size_t> fill(start.begin(), start.end() - 1);
    for (size_t c = 0; c < cells_; ++c) bucketed[fill[size_t(labels[c])]++] = phi_[c];
    std::vector<double> median(static_cast<size_t>(count), 0);
    for (size_t k = 0; k < median.size(); ++k) {
      const auto first = bucketed.begin() + std::ptrdiff_t(start[k]);
      const auto last = bucketed.begin() + std::ptrdiff_t(start[k + 1]);
      if (first == last) continue;
      const auto middle = first + (last - first) / 2;
      std::nth_element(first, middle, last);
      median[k] = *middle;
    }
    return median;
  }

  void mergeSmallSegments() {
    const double cellArea = maps_.pitchMm * maps_.pitchMm;
    // Each pass merges every small segment into its best neighbour of the previous pass; a few
    // passes settle chains of small pieces. Stops when nothing merges.
    for (int pass = 0; pass < 16; ++pass) {
      std::vector<size_t> count(size_t(nextLabel_), 0);
      std::vector<bool> base(size_t(nextLabel_), false);
      for (size_t c = 0; c < cells_; ++c) {
        ++count[size_t(label_[c])];
        base[size_t(label_[c])] = isBase(c);
      }
      const std::vector<double> phi = medianPhi(label_, nextLabel_);
      auto small = [&](int32_t s) { return !base[size_t(s)] && double(count[size_t(s)]) * cellArea < options_.minSegmentAreaMm2; };
      std::vector<double> bestDiff(size_t(nextLabel_), HUGE_VAL);
      std::vector<int32_t> target(size_t(nextLabel_), kNone);
      auto consider = [&](int32_t from, int32_t to) {
        if (!small(from) || base[size_t(to)]) return;
        const double diff = std::fabs(phi[size_t(from)] - phi[size_t(to)]);
        if (diff < bestDiff[size_t(from)] || (diff == bestDiff[size_t(from)] && to < target[size_t(from)])) {
          bestDiff[size_t(from)] = diff;
          target[size_t(from)] = to;
        }
      };
      forNeighbourPairs([&](size_t c, size_t n) {
        if (label_[n] == label_[c] || !continuous(c, n)) return;
        consider(label_[c], label_[n]);
        consider(label_[n], label_[c]);
      });
      detail::UnionFind sets(static_cast<size_t>(nextLabel_));
      bool merged = false;
      for (int32_t s = 0; s < nextLabel_; ++s) {
        if (target[size_t(s)] == kNone || sets.find(size_t(s)) == sets.find(size_t(target[size_t(s)]))) continue;
        sets.join(size_t(s), size_t(target[size_t(s)]));
        merged = true;
      }
      if (!merged) return;
      for (size_t c = 0; c < cells_; ++c) label_[c] = int32_t(sets.find(size_t(label_[c])));
    }
  }

  Segmentation finish() const {
    Segmentation out;
    out.segmentOfCell.assign(cells_, kNone);
    std::vector<int32_t> compact(size_t(nextLabel_), kNone);
    for (size_t c = 0; c < cells_; ++c) {
      int32_t& id = compact[size_t(label_[c])];
      if (id == kNone) {
        id = int32_t(out.segments.size());
        Segment segment;
        segment.id = id;
        segment.isBase = isBase(c);
        segment.minColumn = segment.maxColumn = int(c % size_t(maps_.columns));
        segment.minRow = segment.maxRow = int(c / size_t(maps_.columns));
        out.segments.push_back(segment);
      }
      out.segmentOfCell[c] = id;
      Segment& segment = out.segments[size_t(id)];
      ++segment.cellCount;
      const int i = int(c % size_t(maps_.columns)), j = int(c / size_t(maps_.columns));
      segment.minColumn = std::min(segment.minColumn, i);
      segment.maxColumn = std::max(segment.maxColumn, i);
      segment.minRow = std::min(segment.minRow, j);
      segment.maxRow = std::max(segment.maxRow, j);
    }
    const std::vector<double> phi = medianPhi(out.segmentOfCell, int32_t(out.segments.size()));
    for (Segment& segment : out.segments) {
      segment.angleDeg = phi[size_t(segment.id)];
      segment.facing = segment.angleDeg < options_.frontAngleDeg ? SurfaceFacing::Front
                       : segment.angleDeg > options_.upAngleDeg  ? SurfaceFacing::Up
                                                                 : SurfaceFacing::Slanted;
    }
    forNeighbourPairs([&](size_t c, size_t n) {
      if (out.segmentOfCell[n] == out.segmentOfCell[c]) return;
      out.contours.push_back({int32_t(c), int32_t(n),
                              continuous(c, n) ? ContourEdge::Kind::Crease : ContourEdge::Kind::Occlusion});
    });
    return out;
  }

  const Maps45& maps_;
  const SegmentOptions& options_;
  size_t cells_;
  double tauP2_;
  std::vector<double> phi_;
  std::vector<CellKind> kind_;
  std::vector<int32_t> label_;
  mutable std::vector<double> phiScratch_;
  int32_t nextLabel_ = 0;
};

}  // namespace

Result<Segmentation> segment(const Maps45& maps, const SegmentOptions& options) {
  if (Status s = validate(maps, options); !s.isOk()) return s;
  if (maps.depthMm.size() > size_t(INT32_MAX))
    return Status(ErrorCode::TooLarge, "Maps45 has more cells than int32 cell ids allow");
  return Segmenter(maps, options).run();
}

}  // namespace popcard
