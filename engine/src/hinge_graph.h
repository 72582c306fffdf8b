// The hinge graph of a linkage of rigid patches, and the two steps every stability test takes on
// it (spec 2.9): 1-/2-path propagation from the held patches, which proves most patches rigid
// cheaply, and the connected groups of the patches it leaves, which the exact tests solve one
// by one (groups meet only through held patches, whose velocity is zero). The designer's grid
// test (stabilise.cpp: a pin is an integer fold line), the parallel check (stability.cpp: a
// point of the cross-section) and the 3D rigidity test (rigidity.cpp: a hinge line) share them;
// each says what a pin is, when two pins are the same, and when three pin a 2-path rigidly.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace popcard::detail {

/// Patches (by index) joined by hinges; Pin says where a hinge is. links[p] lists p's hinges
/// in the order they were joined, each with the patch at its other side.
template <typename Pin>
struct HingeGraph {
  struct Link {
    size_t other = 0;
    Pin pin;
  };
  std::vector<std::vector<Link>> links;

  explicit HingeGraph(size_t patches) : links(patches) {}
  void join(size_t a, size_t b, const Pin& pin) {
    links[a].push_back({b, pin});
    links[b].push_back({a, pin});
  }
};

/// The distinct pins (by same(a, b)) by which patch p hangs from held patches, in link order,
/// at most `most` of them.
template <typename Pin, typename Same>
std::vector<Pin> pinsToHeld(const HingeGraph<Pin>& graph, size_t p, const std::vector<bool>& held, Same&& same,
                            size_t most = SIZE_MAX) {
  std::vector<Pin> found;
  for (const auto& link : graph.links[p]) {
    if (found.size() >= most) break;
    if (!held[link.other]) continue;
    bool known = false;
    for (const Pin& f : found) known = known || same(f, link.pin);
    if (!known) found.push_back(link.pin);
  }
  return found;
}

/// 1-/2-path propagation (spec 2.9): sweeps the patches in index order until nothing changes.
/// A patch pinned to held patches by two distinct pins (a 1-path) is held; a patch p pinned by
/// J1 and a neighbour q not held, joined to p by J2 and pinned to held patches by J3, are both
/// held when rigid(J1, J2, J3) (a 2-path). `held` holds B and F on entry and every patch proven
/// on return; the result lists the patches proven, in the order they were (p before q).
template <typename Pin, typename Same, typename Rigid>
std::vector<size_t> propagatePaths(const HingeGraph<Pin>& graph, std::vector<bool>& held, Same&& same, Rigid&& rigid) {
  std::vector<size_t> proven;
  for (bool grew = true; grew;) {
    grew = false;
    for (size_t p = 0; p < graph.links.size(); ++p) {
      if (held[p]) continue;
      const std::vector<Pin> toP = pinsToHeld(graph, p, held, same);
      if (toP.size() >= 2) {
        held[p] = grew = true;
        proven.push_back(p);
        continue;
      }
      if (toP.empty()) continue;
      for (const auto& link : graph.links[p]) {
        const size_t q = link.other;
        if (held[q]) continue;
        bool found = false;
        for (const Pin& j3 : pinsToHeld(graph, q, held, same)) found = found || rigid(toP.front(), link.pin, j3);
        if (!found) continue;
        held[p] = held[q] = grew = true;
        proven.push_back(p);
        proven.push_back(q);
        break;
      }
    }
  }
  return proven;
}

/// The connected groups of the patches not held, through hinges between them: members[k] is
/// group k's patches, ascending, groups in the order of their first patch; groupOf[p] is p's
/// group, SIZE_MAX for a held patch.
struct FreeGroups {
  std::vector<size_t> groupOf;
  std::vector<std::vector<size_t>> members;
};
template <typename Pin>
FreeGroups freeGroups(const HingeGraph<Pin>& graph, const std::vector<bool>& held) {
  FreeGroups out;
  out.groupOf.assign(graph.links.size(), SIZE_MAX);
  for (size_t start = 0; start < graph.links.size(); ++start) {
    if (held[start] || out.groupOf[start] != SIZE_MAX) continue;
    const size_t k = out.members.size();
    std::vector<size_t> members{start};
    out.groupOf[start] = k;
    for (size_t m = 0; m < members.size(); ++m)
      for (const auto& link : graph.links[members[m]])
        if (!held[link.other] && out.groupOf[link.other] == SIZE_MAX) {
          out.groupOf[link.other] = k;
          members.push_back(link.other);
        }
    std::sort(members.begin(), members.end());
    out.members.push_back(std::move(members));
  }
  return out;
}

}  // namespace popcard::detail
