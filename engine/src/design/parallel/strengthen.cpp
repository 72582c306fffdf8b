// Weak-patch correction (thesis 5.2.2): connect a weak patch to a strong one by a new support,
// choosing the support of least visual change per deflection relieved.
//
// In a staircase design every patch is folded along its top and its bottom in every column it
// covers (each column is a B-F path), so a patch is weak because its span in u between those
// folds is long (deflection grows with the fourth power of the span). What relieves it is a new
// fold across that span: under an H patch a V wall at a depth inside the patch, running down to
// the floor (a leg of a new plane), or behind a V patch an H shelf at a height inside it,
// running back to the back (a beam of a new plane). Either replaces, in a window of columns,
// the column below the new fold (wall) or above it (shelf) by a box path to F or B, so each
// column stays a monotonic B-F path; V2, V3 and V5 hold by construction (the new plane meets
// the weak patch where the patch already was). The exact checks still decide: a support whose
// plan fails them is not kept.
//
// Strategies: MultiRelief scores every candidate by the weak deflection it relieves over all
// weak patches (a wall under a roof also removes the weak steps in front of it in its window),
// OneAtATime (the thesis) by what it relieves on the weakest patch alone. Both divide by the
// cells changed.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <tuple>

#include "design_stages.h"

namespace popcard::detail {

namespace {

// The checks are the expensive part of a round: this many best candidates are tried.
constexpr int kChecksPerRound = 6;

struct Band {
  int32_t key = 0;
  int top = 0, bottom = 0;  // rows, inclusive
};

std::vector<Band> bandsOf(const PlaneGrid& grid, int c) {
  const GridShape& g = grid.shape;
  std::vector<Band> bands;
  for (int j = 0; j < g.rows; ++j) {
    const int32_t key = grid.keys[g.cell(c, j)];
    if (bands.empty() || bands.back().key != key) bands.push_back({key, j, j});
    else bands.back().bottom = j;
  }
  return bands;
}

bool isStructureH(int32_t key) { return key > kFloorKey && !isV(key); }
bool isStructureV(int32_t key) { return key > kFloorKey && isV(key); }

// A patch held by no fold can fall off: it counts as a whole threshold over.
double excessOf(const PatchStrength& s, double threshold) {
  if (s.unsupported) return threshold;
  return std::max(0.0, std::max(s.standingMaxMm, s.lyingMaxMm) - threshold);
}

struct Candidate {
  bool wall = true;
  int first = 0, last = 0;
  int32_t level = 0;    // the new plane's level: V depth (wall) or H height (shelf), in pitches
  int32_t target = 0;   // the weak patch it was made for (its band is preferred)
  bool operator<(const Candidate& o) const {
    return std::tie(wall, first, last, level, target) < std::tie(o.wall, o.first, o.last, o.level, o.target);
  }
};

// Puts the candidate's support into grid: the number of cells changed, or 0 when some column of
// its window has no band it can split without leaving a band narrower than minW.
size_t applyCandidate(PlaneGrid& grid, const Candidate& cand, const LabelGrid& labels) {
  const GridShape& g = grid.shape;
  const int minW = g.minWidthCells;
  size_t changed = 0;
  for (int c = cand.first; c <= cand.last; ++c) {
    const std::vector<Band> bands = bandsOf(grid, c);
    int chosen = -1, split = 0;
    for (size_t b = 0; b < bands.size(); ++b) {
      const Band& band = bands[b];
      int k = 0;
      bool ok = false;
      if (cand.wall && isStructureH(band.key)) {
        const int n = levelOf(band.key), m = cand.level;
        k = foldBoundary(g, m, n);
        ok = n >= minW && band.top + minW <= k && k <= band.bottom && foldBoundary(g, m, 0) < g.rows;
      } else if (!cand.wall && isStructureV(band.key)) {
        const int m = levelOf(band.key), n = cand.level;
        k = foldBoundary(g, m, n);
        ok = m >= minW && band.top < k && k + minW <= band.bottom + 1 && foldBoundary(g, 0, n) >= 1;
      }
      if (!ok) continue;
      // The target's band if it has one here; else the split that changes least: the lowest
      // band for a wall (it rewrites below), the highest for a shelf (it rewrites above).
      const bool isTarget = labels.labels[g.cell(c, band.top)] == cand.target;
      if (isTarget || cand.wall || chosen < 0) chosen = int(b), split = k;
      if (isTarget) break;
    }
    if (chosen < 0) return 0;
    const auto set = [&](int j, int32_t key) {
      int32_t& cell = grid.keys[g.cell(c, j)];
      changed += cell != key;
      cell = key;
    };
    if (cand.wall) {
      const int floorRow = foldBoundary(g, cand.level, 0);
      for (int j = split; j < g.rows; ++j) set(j, j < floorRow ? vKey(cand.level) : kFloorKey);
    } else {
      const int backRow = foldBoundary(g, 0, cand.level);
      for (int j = 0; j < split; ++j) set(j, j < backRow ? kBackKey : hKey(cand.level));
    }
  }
  return changed;
}

struct Extent {
  int c0 = 1 << 30, c1 = -1;
  std::vector<int> top, bottom;  // per column, -1 where the patch is absent
};

std::vector<Extent> extentsOf(const Patches& p) {
  const GridShape& g = p.shape;
  std::vector<Extent> out(p.patches.size());
  for (Extent& e : out) e.top.assign(size_t(g.columns), -1), e.bottom.assign(size_t(g.columns), -1);
  for (int j = 0; j < g.rows; ++j)
    for (int i = 0; i < g.columns; ++i) {
      const int32_t l = p.labels.labels[g.cell(i, j)];
      if (l < 0) continue;
      Extent& e = out[size_t(l)];
      e.c0 = std::min(e.c0, i), e.c1 = std::max(e.c1, i);
      if (e.top[size_t(i)] < 0) e.top[size_t(i)] = j;
      e.bottom[size_t(i)] = j;
    }
  return out;
}

// Windows at the weak patch's worst column and at spaced positions along it, from one support
// width to its whole x-extent (and, for MultiRelief, across the neighbouring weak patches).
// Windows that would leave less than w_min of the patch at an end take that end too.
void candidatesFor(int32_t q, const PatchStrength& s, const Patches& p, const std::vector<Extent>& ext,
                   const std::vector<int32_t>& weak, bool multi, int widthCells, std::set<Candidate>& out) {
  const GridShape& g = p.shape;
  const Extent& e = ext[size_t(q)];
  const int32_t key = p.keyOf[size_t(q)];
  const bool wall = !isV(key);
  const int minW = g.minWidthCells;
  int worst = (e.c0 + e.c1) / 2;
  float worstValue = -1;
  for (size_t k = 0; k < s.deflectionMm.size(); ++k)
    if (s.deflectionMm[k] > worstValue) {
      worstValue = s.deflectionMm[k];
      const double x = s.originXMm + double(int(k % size_t(s.columns))) * s.pitchMm;
      worst = std::clamp(int(std::floor(x / g.pitchMm)), e.c0, e.c1);
    }
  const int extent = e.c1 - e.c0 + 1;
  // A few positions and widths: each candidate costs a plate analysis.
  const int centres[] = {worst, e.c0 + extent / 4, e.c0 + extent / 2, e.c0 + 3 * extent / 4};
  const int widths[] = {widthCells, std::max(widthCells, extent / 4)};
  const auto levelAt = [&](int c, int32_t& level) {
    const int top = e.top[size_t(c)], bottom = e.bottom[size_t(c)];
    if (top < 0) return false;
    // The new fold halves the patch's span here, which divides its bending by up to 16.
    const int k = std::max(top + (bottom + 1 - top) / 2, wall ? top + minW : top + 1);
    // The level that folds onto the patch's plane at boundary k.
    level = wall ? k - foldBoundary(g, 0, levelOf(key)) : foldBoundary(g, levelOf(key), 0) - k;
    return level >= 1;
  };
  const auto add = [&](int first, int last, int centre) {
    first = std::max(first, e.c0), last = std::min(last, e.c1);
    if (first - e.c0 < minW) first = e.c0;
    if (e.c1 - last < minW) last = e.c1;
    Candidate cand{wall, first, last, 0, q};
    if (levelAt(std::clamp(centre, first, last), cand.level)) out.insert(cand);
  };
  for (int centre : centres)
    for (int w : widths) add(centre - w / 2, centre - w / 2 + w - 1, centre);
  add(e.c0, e.c1, e.c0 + extent / 2);
  if (!multi) return;
  // Across the side of a neighbouring weak patch: one support under both.
  for (int32_t r : weak) {
    const Extent& o = ext[size_t(r)];
    if (r == q || isV(p.keyOf[size_t(r)]) != isV(key)) continue;
    for (const auto& [side, inside] : {std::pair<int, int>{o.c0, e.c1}, std::pair<int, int>{o.c1 + 1, e.c0}}) {
      if (std::abs(side - inside) > 1) continue;
      Candidate cand{wall, std::max(0, side - widthCells / 2), std::min(g.columns - 1, side - widthCells / 2 + widthCells - 1), 0, q};
      if (levelAt(std::clamp(inside, e.c0, e.c1), cand.level)) out.insert(cand);
    }
  }
}

struct Scored {
  Candidate cand;
  double relief = 0;  // mm of weak deflection removed
  size_t cells = 0;
  double worstAfter = 0;  // the target's excess left
};

class Evaluator {
 public:
  Evaluator(const PlaneGrid& grid, const Patches& patches, const StrengthReport& report, const StrengthenSettings& s)
      : grid_(grid), patches_(patches), report_(report), settings_(s) {
    excess_.assign(patches.patches.size(), 0.0);
    for (const PatchStrength& ps : report.patches)
      if (ps.patchId >= 0 && size_t(ps.patchId) < excess_.size())
        excess_[size_t(ps.patchId)] = excessOf(ps, report.thresholdMm);
    options_ = s.strength;
    options_.weakThresholdMm = report.thresholdMm;
  }

  // The candidate's relief, measured only on the patches its window can change: the closure of
  // old and new patches sharing cells with the window's columns and their neighbours.
  Result<Scored> score(const Candidate& cand, bool allWeak) const {
    Scored out{cand, 0, 0, 0};
    PlaneGrid trial = grid_;
    out.cells = applyCandidate(trial, cand, patches_.labels);
    if (out.cells == 0) return out;
    const Patches next = connectPatches(trial);
    Result<Plan> plan = planFromGrid(next.labels, next.patches);
    if (!plan.isOk()) return out;
    const GridShape& g = grid_.shape;
    const auto& before = patches_.labels.labels;
    const auto& after = next.labels.labels;
    std::vector<bool> oldIn(patches_.patches.size(), false), newIn(next.patches.size(), false);
    for (int j = 0; j < g.rows; ++j)
      for (int i = std::max(0, cand.first - 1); i <= std::min(g.columns - 1, cand.last + 1); ++i) {
        const int32_t l = before[g.cell(i, j)];
        if (l >= 0) oldIn[size_t(l)] = true;
      }
    for (bool grown = true; grown;) {
      grown = false;
      for (size_t c = 0; c < before.size(); ++c) {
        const int32_t a = before[c], b = after[c];
        if (a >= 0 && oldIn[size_t(a)] && b >= 0 && !newIn[size_t(b)]) newIn[size_t(b)] = grown = true;
        if (b >= 0 && newIn[size_t(b)] && a >= 0 && !oldIn[size_t(a)]) oldIn[size_t(a)] = grown = true;
      }
    }
    Plan local = std::move(plan).value();
    std::vector<Patch> kept;
    for (Patch& patch : local.patches)
      if (patch.role == PatchRole::Structure && newIn[size_t(patch.id)]) kept.push_back(std::move(patch));
    local.patches = std::move(kept);
    auto analysis = analyseStrength(local, settings_.paper, options_);
    if (!analysis.isOk()) return analysis.status();
    std::vector<double> excessNew(next.patches.size(), 0.0);
    for (const PatchStrength& ps : analysis.value().patches)
      excessNew[size_t(ps.patchId)] = excessOf(ps, report_.thresholdMm);
    if (allWeak) {
      for (size_t l = 2; l < oldIn.size(); ++l)
        if (oldIn[l]) out.relief += excess_[l];
      for (size_t l = 2; l < newIn.size(); ++l)
        if (newIn[l]) out.relief -= excessNew[l];
    }
    for (size_t c = 0; c < before.size(); ++c)
      if (before[c] == cand.target && after[c] >= 0) out.worstAfter = std::max(out.worstAfter, excessNew[size_t(after[c])]);
    if (!allWeak) out.relief = excess_[size_t(cand.target)] - out.worstAfter;
    return out;
  }

 private:
  const PlaneGrid& grid_;
  const Patches& patches_;
  const StrengthReport& report_;
  const StrengthenSettings& settings_;
  StrengthOptions options_;
  std::vector<double> excess_;
};

std::string describeSupport(const Candidate& c, double pitch, int32_t target, double before, double relief,
                            size_t cells) {
  char text[320];
  std::snprintf(text, sizeof text,
                c.wall ? "patch %d bent %.2f mm: a V wall at depth %.1f mm from under it down to the floor "
                         "relieves %.2f mm of weak deflection, changing %zu cells"
                       : "patch %d bent %.2f mm: an H shelf at height %.1f mm from it back to the back "
                         "relieves %.2f mm of weak deflection, changing %zu cells",
                int(target), before, c.level * pitch, relief, cells);
  return text;
}

}  // namespace

Result<std::vector<Strengthening>> strengthen(PlaneGrid& grid, Built& built, StrengthReport& strength,
                                              const StrengthenSettings& settings) {
  std::vector<Strengthening> added;
  const bool multi = settings.strategy == CorrectionStrategy::MultiRelief;
  std::set<int32_t> givenUp;  // OneAtATime: weak patches no support relieves, in this plan
  for (int round = 0; round < settings.maxRounds; ++round) {
    const Patches& patches = built.patches;
    std::vector<int32_t> weak;
    std::map<int32_t, const PatchStrength*> byId;
    for (const PatchStrength& ps : strength.patches) {
      byId[ps.patchId] = &ps;
      if (excessOf(ps, strength.thresholdMm) > 0) weak.push_back(ps.patchId);
    }
    std::vector<int32_t> targets;
    for (int32_t q : weak)
      if (!givenUp.count(q)) targets.push_back(q);
    if (targets.empty()) break;
    if (!multi) {  // the weakest first
      const auto worse = [&](int32_t a, int32_t b) {
        return excessOf(*byId[a], strength.thresholdMm) < excessOf(*byId[b], strength.thresholdMm);
      };
      targets = {*std::max_element(targets.begin(), targets.end(), worse)};
    }
    const std::vector<Extent> ext = extentsOf(patches);
    std::set<Candidate> candidates;
    for (int32_t q : targets)
      candidatesFor(q, *byId[q], patches, ext, weak, multi, settings.widthCells, candidates);
    const Evaluator evaluator(grid, patches, strength, settings);
    std::vector<Scored> scored;
    for (const Candidate& c : candidates) {
      auto s = evaluator.score(c, multi);
      if (!s.isOk()) return s.status();
      if (s.value().relief > 1e-6 * strength.thresholdMm) scored.push_back(s.value());
    }
    // Best relief per changed cell; ties to the fewer cells, then the candidate order.
    std::stable_sort(scored.begin(), scored.end(), [](const Scored& a, const Scored& b) {
      const double ra = a.relief / double(a.cells), rb = b.relief / double(b.cells);
      return ra != rb ? ra > rb : a.cells < b.cells;
    });
    bool accepted = false;
    for (size_t k = 0; k < scored.size() && k < size_t(kChecksPerRound) && !accepted; ++k) {
      const Scored& s = scored[k];
      PlaneGrid trial = grid;
      applyCandidate(trial, s.cand, patches.labels);
      auto next = buildChecked(trial, settings.checks);
      if (!next.isOk()) return next.status();
      if (!next.value().valid) continue;
      auto report = analyseStrength(next.value().plan, settings.paper, settings.strength);
      if (!report.isOk()) return report.status();
      const double bent = std::max(byId[s.cand.target]->standingMaxMm, byId[s.cand.target]->lyingMaxMm);
      const double pitch = grid.shape.pitchMm;
      Strengthening st{s.cand.wall, s.cand.first, s.cand.last, s.cand.level * pitch, s.cells,
                       describeSupport(s.cand, pitch, s.cand.target, bent, s.relief, s.cells)};
      added.push_back(std::move(st));
      grid = std::move(trial);
      built = std::move(next).value();
      strength = std::move(report).value();
      givenUp.clear();
      accepted = true;
    }
    if (accepted) continue;
    if (multi) break;
    givenUp.insert(targets.front());
  }
  return added;
}

}  // namespace popcard::detail
