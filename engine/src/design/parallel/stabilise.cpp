// Stabilisation (spec 3.10): legs and beams until 1-/2-path propagation proves every patch
// rigid.
//
// Every column is already a monotonic B-F path (slice.cpp), so Step 1 of spec 3.10 holds by
// construction; this file is Step 2 (path stabilisation) and Step 3 (path update: the grid is
// re-split into patches and propagation re-run after every round).
//
// Why a support always helps: take an unstable patch p pinned to the stable set S at J1. A leg
// pins a V patch to F at (0, d), a beam pins an H patch to B at (h, 0); when that pin differs
// from J1, p becomes a 1-path. When it does not (an H hanging from B, a V standing on F), a
// support on a neighbour q of p (pinned at J2 != J1) makes p - q a 2-path. Either way at least
// one patch joins S per support, unless the support's columns destroy another patch's hinges,
// which the round cap bounds.
#include <algorithm>
#include <unordered_map>

#include "design_stages.h"
#include "hinge_graph.h"

namespace popcard::detail {

namespace {

struct Pin {
  int32_t n = 0, m = 0;  // fold line (y, z) = (n, m) * pitch
  bool operator==(const Pin& o) const { return n == o.n && m == o.m; }
  bool operator!=(const Pin& o) const { return !(*this == o); }
};

using FoldGraph = HingeGraph<Pin>;

// Hinges between patches: a pair of patches meets in one line, so one pin per pair; it counts
// when one of its fold runs (a maximal x-run along one row boundary, as planFromGrid draws the
// folds) is at least minFoldCells long.
FoldGraph foldGraph(const Patches& p, int minFoldCells) {
  const GridShape& g = p.shape;
  const auto& labels = p.labels.labels;
  struct Hinge {
    Pin pin;
    int longest = 0;
  };
  std::unordered_map<int64_t, Hinge> hinges;
  const int64_t n = int64_t(p.patches.size());
  for (int j = 1; j < g.rows; ++j) {
    int64_t runKey = -1;
    int run = 0;
    for (int i = 0; i <= g.columns; ++i) {
      int64_t key = -1;
      Pin pin;
      if (i < g.columns) {
        const int32_t a = labels[g.cell(i, j - 1)], b = labels[g.cell(i, j)];
        if (a != b && a >= 0 && b >= 0) {
          const int32_t ka = p.keyOf[size_t(a)], kb = p.keyOf[size_t(b)];
          if (isV(ka) != isV(kb)) {
            const int32_t m = levelOf(isV(ka) ? ka : kb), h = levelOf(isV(ka) ? kb : ka);
            if (foldBoundary(g, m, h) == j) {
              key = std::min(a, b) * n + std::max(a, b);
              pin = {h, m};
            }
          }
        }
      }
      if (key == runKey && key >= 0) {
        ++run;
        continue;
      }
      if (runKey >= 0) {
        Hinge& hg = hinges[runKey];
        hg.longest = std::max(hg.longest, run);
      }
      runKey = key;
      run = 1;
      if (key >= 0) hinges[key].pin = pin;
    }
  }
  FoldGraph graph(p.patches.size());
  // Sorted keys keep the adjacency order, hence the whole design, deterministic.
  std::vector<int64_t> keys;
  for (const auto& [key, hg] : hinges)
    if (hg.longest >= std::max(1, minFoldCells)) keys.push_back(key);
  std::sort(keys.begin(), keys.end());
  for (int64_t key : keys) graph.join(size_t(key / n), size_t(key % n), hinges[key].pin);
  return graph;
}

bool samePin(const Pin& a, const Pin& b) { return a == b; }
// p and q of a 2-path are perpendicular (one V, one H), so its pins are collinear only when
// two coincide, and J1 = J3 would put p and q in one plane.
bool rigidPath(const Pin& j1, const Pin& j2, const Pin& j3) { return j1 != j2 && j3 != j2; }

std::vector<bool> propagate(const FoldGraph& graph) {
  std::vector<bool> rigid(graph.links.size(), false);
  rigid[0] = rigid[1] = true;
  propagatePaths(graph, rigid, samePin, rigidPath);
  return rigid;
}

struct Option {
  int32_t patch = 0;
  bool leg = true;
  int first = 0, last = 0;
  long damage = 0;  // cells whose plane the support changes
};

class Supporter {
 public:
  Supporter(PlaneGrid& grid, const Patches& patches, const SupportSettings& settings)
      : grid_(grid), p_(patches), g_(patches.shape), settings_(settings) {
    boxes_.assign(patches.patches.size(), Box{});
    for (int j = 0; j < g_.rows; ++j)
      for (int i = 0; i < g_.columns; ++i) {
        Box& b = boxes_[size_t(label(i, j))];
        b.c0 = std::min(b.c0, i), b.c1 = std::max(b.c1, i), b.r0 = std::min(b.r0, j), b.r1 = std::max(b.r1, j);
      }
  }

  // The least-damage support on patch q, over windows at the ends of each run of columns that
  // hold q (strips at a patch's x-ends hide best). Windows start and end on column-group
  // boundaries or leave >= w_min of the group, so no support leaves a sliver (see stabilise).
  // Damage -1: q has no room for one.
  Option best(int32_t q, bool leg, const std::vector<bool>& groupStart) const {
    Option out{q, leg, 0, 0, -1};
    const Box& b = boxes_[size_t(q)];
    const int w = settings_.widthCells, minW = g_.minWidthCells;
    const auto groupEnd = [&](int c) {  // last column of c's group
      while (!groupStart[size_t(c) + 1]) ++c;
      return c;
    };
    const auto groupBegin = [&](int c) {
      while (!groupStart[size_t(c)]) --c;
      return c;
    };
    int runStart = -1;
    for (int i = b.c0; i <= b.c1 + 1; ++i) {
      const bool has = i <= b.c1 && span(q, i).first >= 0;
      if (has && runStart < 0) runStart = i;
      if (has || runStart < 0) continue;
      const int a = runStart, z = i - 1;
      runStart = -1;
      int leftEnd = std::min(z, a + w - 1), rightBegin = std::max(a, z - w + 1);
      if (groupEnd(leftEnd) - leftEnd < minW) leftEnd = groupEnd(leftEnd);
      if (rightBegin - groupBegin(rightBegin) < minW) rightBegin = groupBegin(rightBegin);
      // A remainder of the run narrower than w_min would be a sliver: take the whole run.
      if (z - leftEnd < minW) leftEnd = z;
      if (rightBegin - a < minW) rightBegin = a;
      const int windows[2][2] = {{a, leftEnd}, {rightBegin, z}};
      for (const auto& win : windows) {
        long d = 0;
        for (int c = win[0]; c <= win[1]; ++c) d += damage(q, leg, c);
        if (out.damage < 0 || d < out.damage) out.first = win[0], out.last = win[1], out.damage = d;
      }
    }
    return out;
  }

  void apply(const Option& o) {
    const int32_t key = p_.keyOf[size_t(o.patch)];
    for (int c = o.first; c <= o.last; ++c) {
      const auto [top, bottom] = span(o.patch, c);
      if (o.leg) {
        const int floorRow = foldBoundary(g_, levelOf(key), 0);  // boundary u = -d
        for (int j = bottom + 1; j < g_.rows; ++j) grid_.keys[g_.cell(c, j)] = j < floorRow ? key : kFloorKey;
      } else {
        const int backRow = foldBoundary(g_, 0, levelOf(key));  // boundary u = h
        for (int j = 0; j < top; ++j) grid_.keys[g_.cell(c, j)] = j < backRow ? kBackKey : key;
      }
    }
  }

 private:
  struct Box {
    int c0 = 1 << 30, c1 = -1, r0 = 1 << 30, r1 = -1;
  };
  int32_t label(int i, int j) const { return p_.labels.labels[g_.cell(i, j)]; }

  // Rows [top, bottom] of q in column c ({-1, -1} if none): a column's planes are all
  // different, so q's cells there are one run.
  std::pair<int, int> span(int32_t q, int c) const {
    const Box& b = boxes_[size_t(q)];
    int top = -1, bottom = -1;
    for (int j = b.r0; j <= b.r1; ++j)
      if (label(c, j) == q) {
        if (top < 0) top = j;
        bottom = j;
      }
    return {top, bottom};
  }

  long damage(int32_t q, bool leg, int c) const {
    const int32_t key = p_.keyOf[size_t(q)];
    const auto [top, bottom] = span(q, c);
    long d = 0;
    if (leg) {
      const int floorRow = foldBoundary(g_, levelOf(key), 0);
      d += floorRow - bottom - 1;
      for (int j = floorRow; j < g_.rows; ++j) d += grid_.keys[g_.cell(c, j)] != kFloorKey;
    } else {
      const int backRow = foldBoundary(g_, 0, levelOf(key));
      d += top - backRow;
      for (int j = 0; j < backRow; ++j) d += grid_.keys[g_.cell(c, j)] != kBackKey;
    }
    return d;
  }

  PlaneGrid& grid_;
  const Patches& p_;
  const GridShape& g_;
  const SupportSettings& settings_;
  std::vector<Box> boxes_;
};

}  // namespace

std::vector<bool> provenRigid(const Patches& patches, int minFoldCells) {
  return propagate(foldGraph(patches, minFoldCells));
}

StabiliseOutcome stabilise(PlaneGrid& grid, const std::vector<Strip>& strips, const SupportSettings& settings) {
  StabiliseOutcome out;
  const GridShape& g = grid.shape;
  // Column groups whose columns hold the same planes: the strips, split further at every
  // support's sides. Supports cover whole groups or leave >= w_min of one, so every group
  // stays >= w_min wide and no patch piece gets narrower than that.
  std::vector<bool> groupStart(size_t(g.columns) + 1, false);
  for (const Strip& s : strips) groupStart[size_t(s.first)] = true;
  groupStart[size_t(g.columns)] = true;
  for (int round = 0;; ++round) {
    const Patches patches = connectPatches(grid);
    const auto graph = foldGraph(patches, settings.minFoldCells);
    const std::vector<bool> rigid = propagate(graph);
    const bool allRigid = std::all_of(rigid.begin(), rigid.end(), [](bool r) { return r; });
    const auto finish = [&] {
      out.proven = allRigid;
      out.unstableColumn.assign(size_t(g.columns), false);
      for (int j = 0; j < g.rows; ++j)
        for (int i = 0; i < g.columns; ++i)
          if (!rigid[size_t(patches.labels.labels[g.cell(i, j)])]) out.unstableColumn[size_t(i)] = true;
      return out;
    };
    if (allRigid || round >= settings.maxRounds) return finish();
    Supporter supporter(grid, patches, settings);
    // One option per unstable patch hanging from S: support it, or a neighbour (see top).
    std::vector<Option> options;
    for (size_t p = 2; p < graph.links.size(); ++p) {
      if (rigid[p]) continue;
      const std::vector<Pin> anchors = pinsToHeld(graph, p, rigid, samePin, 1);
      if (anchors.empty()) continue;
      Option bestOption{0, true, 0, 0, -1};
      const auto consider = [&](int32_t q) {
        const bool leg = isV(patches.keyOf[size_t(q)]);
        const Option o = supporter.best(q, leg, groupStart);
        if (o.damage >= 0 && (bestOption.damage < 0 || o.damage < bestOption.damage)) bestOption = o;
      };
      const bool isVPatch = isV(patches.keyOf[p]);
      if (isVPatch ? anchors[0].n != 0 : anchors[0].m != 0) consider(int32_t(p));
      for (const auto& e : graph.links[p])
        if (!rigid[e.other] && e.pin != anchors[0]) consider(int32_t(e.other));
      if (bestOption.damage >= 0) options.push_back(bestOption);
    }
    std::stable_sort(options.begin(), options.end(),
                     [](const Option& x, const Option& y) { return x.damage < y.damage; });
    // Several supports per round, on distinct patches and apart by w_min, so a round's
    // supports cannot overwrite each other.
    std::vector<bool> usedColumn(size_t(g.columns), false), usedPatch(patches.patches.size(), false);
    bool applied = false;
    for (const Option& o : options) {
      if (usedPatch[size_t(o.patch)]) continue;
      const int lo = std::max(0, o.first - g.minWidthCells), hi = std::min(g.columns - 1, o.last + g.minWidthCells);
      bool clear = true;
      for (int c = lo; c <= hi; ++c) clear = clear && !usedColumn[size_t(c)];
      if (!clear) continue;
      for (int c = lo; c <= hi; ++c) usedColumn[size_t(c)] = true;
      usedPatch[size_t(o.patch)] = true;
      supporter.apply(o);
      groupStart[size_t(o.first)] = groupStart[size_t(o.last) + 1] = true;
      out.supports.push_back({o.leg, o.first, o.last});
      applied = true;
    }
    if (!applied) return finish();  // nothing left to try
  }
}

}  // namespace popcard::detail
