// FOLD 1.2 writer (exports.h): emits the planar graph of export_graph.h with its crease
// pattern, the folded frame at 90 degrees and the cuts. The reader is fold_reader.cpp.
#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <map>
#include <set>
#include <tuple>
#include <utility>

#include <nlohmann/json.hpp>

#include "export_graph.h"
#include "motion_detail.h"
#include "numbers.h"
#include "plan_geometry.h"
#include "union_find.h"
#include "popcard/exports.h"
#include "popcard/motion.h"

namespace popcard {

using detail::cross;
using detail::dot;
using detail::EdgeKind;
using detail::length;
using detail::sub;

namespace {

const char* assignmentOf(EdgeKind kind) {
  switch (kind) {
    case EdgeKind::Boundary: return "B";
    case EdgeKind::Cut: return "C";
    case EdgeKind::Mountain: return "M";
    case EdgeKind::Valley: return "V";
    case EdgeKind::Unassigned: return "U";
    case EdgeKind::Flat: return "F";
  }
  return "U";
}

// The paper's own vertices: a cut separates the paper on its two sides, so one crease-pattern
// vertex can be several vertices of the paper. The corners of the triangles around a vertex
// are one paper vertex only where they are joined across non-cut edges.
struct PaperVertices {
  std::vector<size_t> ofCorner;    // triangle corner 3 t + k -> paper vertex
  std::vector<size_t> graphVertex;  // paper vertex -> crease-pattern (graph) vertex
  std::vector<size_t> patch;        // paper vertex -> the patch of its first corner
};

PaperVertices paperVertices(const std::vector<detail::Triangle>& triangles,
                            const std::map<std::pair<size_t, size_t>, EdgeKind>& kindOf) {
  std::map<std::pair<size_t, size_t>, size_t> sideOf;  // directed side -> corner item 3 t + k
  for (size_t t = 0; t < triangles.size(); ++t)
    for (size_t k = 0; k < 3; ++k) sideOf[{triangles[t].v[k], triangles[t].v[(k + 1) % 3]}] = 3 * t + k;
  detail::UnionFind corners(3 * triangles.size());
  auto next = [](size_t item) { return item - item % 3 + (item % 3 + 1) % 3; };
  for (const auto& [side, item] : sideOf) {
    const auto twin = sideOf.find({side.second, side.first});
    if (twin == sideOf.end() || kindOf.at(detail::orderedPair(side.first, side.second)) == EdgeKind::Cut) continue;
    corners.join(item, next(twin->second));
    corners.join(next(item), twin->second);
  }
  PaperVertices paper;
  std::map<size_t, size_t> vertexOf;  // corner class -> paper vertex
  for (size_t item = 0; item < 3 * triangles.size(); ++item) {
    const auto inserted = vertexOf.emplace(corners.find(item), paper.graphVertex.size());
    if (inserted.second) {
      paper.graphVertex.push_back(triangles[item / 3].v[item % 3]);
      paper.patch.push_back(triangles[item / 3].patch);
    }
    paper.ofCorner.push_back(inserted.first->second);
  }
  return paper;
}

struct FrameEdge {
  size_t a = 0, b = 0;
  EdgeKind kind = EdgeKind::Boundary;
};

// The edges of the paper: one per triangle side, a cut's two sides being two boundary edges.
std::vector<FrameEdge> paperEdges(const PaperVertices& paper, const std::vector<detail::Triangle>& triangles,
                                  const std::map<std::pair<size_t, size_t>, EdgeKind>& kindOf) {
  std::vector<FrameEdge> edges;
  std::set<std::pair<size_t, size_t>> seen;
  for (size_t t = 0; t < triangles.size(); ++t)
    for (size_t k = 0; k < 3; ++k) {
      const auto ends = detail::orderedPair(paper.ofCorner[3 * t + k], paper.ofCorner[3 * t + (k + 1) % 3]);
      if (!seen.insert(ends).second) continue;
      const EdgeKind kind = kindOf.at(detail::orderedPair(triangles[t].v[k], triangles[t].v[(k + 1) % 3]));
      edges.push_back({ends.first, ends.second, kind == EdgeKind::Cut ? EdgeKind::Boundary : kind});
    }
  return edges;
}

double foldAngleOf(EdgeKind kind) { return kind == EdgeKind::Valley ? 90 : kind == EdgeKind::Mountain ? -90 : 0; }

// Every patch on a V/H plane and every fold along x: its folds stand at exactly +-90 degrees.
bool parallelPlan(const Plan& plan) {
  for (const Patch& p : plan.patches)
    if (!parallelPlaneOf(p.frame)) return false;
  for (const Fold& f : plan.folds)
    if (std::fabs(f.b.u - f.a.u) > 1e-3) return false;
  return true;
}

// The fold angles at 90 degrees of the crease-pattern edges (by graph vertex pair), from the
// patch frames on their two sides (v-folds spec 7): the triangle with the directed side a -> b
// is on its left.
std::map<std::pair<size_t, size_t>, double> standingAngles(const Plan& plan, const detail::PlanGraph& graph,
                                                           const std::vector<detail::Triangle>& triangles) {
  std::map<std::pair<size_t, size_t>, size_t> sideOf;
  for (const detail::Triangle& t : triangles)
    for (size_t k = 0; k < 3; ++k) sideOf[{t.v[k], t.v[(k + 1) % 3]}] = t.patch;
  std::map<std::pair<size_t, size_t>, double> out;
  for (const detail::GraphEdge& e : graph.edges) {
    if (e.kind != EdgeKind::Mountain && e.kind != EdgeKind::Valley) continue;
    const auto left = sideOf.find({e.a, e.b}), right = sideOf.find({e.b, e.a});
    if (left == sideOf.end() || right == sideOf.end()) continue;
    out[{e.a, e.b}] = detail::foldAngleDeg(graph.vertices[e.a], graph.vertices[e.b], plan.patches[left->second].frame,
                                           plan.patches[right->second].frame);
  }
  return out;
}

// Per vertex, its edges ordered counter-clockwise around it in the plane, starting from +x.
// Copies of a split vertex make two edges leave in one direction (at the tip of a cut); the one
// with paper on its clockwise side comes first, so the paper lies between consecutive edges.
std::vector<std::vector<size_t>> edgesAroundVertices(const std::vector<PlanPoint>& points, const std::vector<FrameEdge>& edges,
                                                     const std::set<std::pair<size_t, size_t>>& directedSides) {
  constexpr double kTwoPi = 2 * kPi;
  std::vector<std::vector<std::tuple<double, int, size_t>>> around(points.size());
  for (size_t e = 0; e < edges.size(); ++e)
    for (const auto& [from, to] : {std::pair{edges[e].a, edges[e].b}, std::pair{edges[e].b, edges[e].a}}) {
      const PlanPoint d = sub(points[to], points[from]);
      double angle = std::atan2(d.u, d.x);
      if (angle < 0) angle += kTwoPi;
      const int paperCounterClockwise = directedSides.count({from, to}) ? 1 : 0;
      around[from].push_back({angle, paperCounterClockwise, e});
    }
  std::vector<std::vector<size_t>> out(points.size());
  for (size_t v = 0; v < points.size(); ++v) {
    std::sort(around[v].begin(), around[v].end());
    for (const auto& entry : around[v]) out[v].push_back(std::get<2>(entry));
  }
  return out;
}

// angleOf: the fold angle of a frame edge (its index).
template <typename AngleOf>
nlohmann::ordered_json frameJson(const std::vector<std::vector<double>>& coords, const std::vector<FrameEdge>& edges,
                                 const std::vector<std::array<size_t, 3>>& faces, const AngleOf& angleOf) {
  nlohmann::ordered_json frame;
  frame["vertices_coords"] = coords;
  nlohmann::ordered_json ends = nlohmann::ordered_json::array();
  nlohmann::ordered_json assignment = nlohmann::ordered_json::array();
  nlohmann::ordered_json angle = nlohmann::ordered_json::array();
  for (size_t k = 0; k < edges.size(); ++k) {
    const FrameEdge& e = edges[k];
    ends.push_back({e.a, e.b});
    assignment.push_back(assignmentOf(e.kind));
    angle.push_back(angleOf(k));
  }
  frame["edges_vertices"] = std::move(ends);
  frame["edges_assignment"] = std::move(assignment);
  frame["edges_foldAngle"] = std::move(angle);
  frame["faces_vertices"] = faces;
  return frame;
}

// vertices_vertices and vertices_edges of a flat frame.
void addVertexAdjacency(nlohmann::ordered_json& frame, const std::vector<PlanPoint>& points, const std::vector<FrameEdge>& edges,
                        const std::vector<std::array<size_t, 3>>& faces) {
  std::set<std::pair<size_t, size_t>> directedSides;
  for (const auto& f : faces)
    for (size_t k = 0; k < 3; ++k) directedSides.insert({f[k], f[(k + 1) % 3]});
  nlohmann::ordered_json neighbours = nlohmann::ordered_json::array();
  nlohmann::ordered_json incident = nlohmann::ordered_json::array();
  const auto around = edgesAroundVertices(points, edges, directedSides);
  for (size_t v = 0; v < points.size(); ++v) {
    nlohmann::ordered_json vv = nlohmann::ordered_json::array(), ve = nlohmann::ordered_json::array();
    for (size_t e : around[v]) {
      vv.push_back(edges[e].a == v ? edges[e].b : edges[e].a);
      ve.push_back(e);
    }
    neighbours.push_back(std::move(vv));
    incident.push_back(std::move(ve));
  }
  frame["vertices_vertices"] = std::move(neighbours);
  frame["vertices_edges"] = std::move(incident);
}

}  // namespace

Result<std::string> exportFold(const Plan& plan, const FoldOptions& options) {
  const Status valid = detail::validatePlanForExport(plan);
  if (!valid.isOk()) return valid;
  if (!options.modelToCardMm.empty() &&
      (options.modelToCardMm.size() != 16 ||
       !std::all_of(options.modelToCardMm.begin(), options.modelToCardMm.end(), [](double v) { return std::isfinite(v); })))
    return Status(ErrorCode::InvalidArgument, "FoldOptions.modelToCardMm must be empty or 16 finite numbers, got " +
                                                  std::to_string(options.modelToCardMm.size()) + " numbers");
  return guarded("the FOLD export", [&]() -> Result<std::string> {
    detail::PlanGraph graph = detail::buildPlanGraph(plan);
    auto triangulated = detail::triangulatePatches(plan, graph);
    if (!triangulated.isOk()) return triangulated.status();
    const std::vector<detail::Triangle>& triangles = triangulated.value();
    std::map<std::pair<size_t, size_t>, EdgeKind> kindOf;
    for (const detail::GraphEdge& e : graph.edges) kindOf[{e.a, e.b}] = e.kind;

    const PaperVertices paper = paperVertices(triangles, kindOf);
    const std::vector<FrameEdge> foldedEdges = paperEdges(paper, triangles, kindOf);
    std::vector<std::array<size_t, 3>> paperFaces;
    for (size_t t = 0; t < triangles.size(); ++t)
      paperFaces.push_back({paper.ofCorner[3 * t], paper.ofCorner[3 * t + 1], paper.ofCorner[3 * t + 2]});

    // Frame 0: the crease pattern, its vertices the graph's or, with split cuts, the paper's.
    const bool split = options.cuts == FoldCuts::Split;
    std::vector<PlanPoint> flatPoints;
    std::vector<FrameEdge> flatEdges;
    std::vector<std::array<size_t, 3>> flatFaces;
    if (split) {
      for (size_t v : paper.graphVertex) flatPoints.push_back(graph.vertices[v]);
      flatEdges = foldedEdges;
      flatFaces = paperFaces;
    } else {
      flatPoints = graph.vertices;
      for (const detail::GraphEdge& e : graph.edges) flatEdges.push_back({e.a, e.b, e.kind});
      for (const detail::Triangle& t : triangles) flatFaces.push_back(t.v);
    }
    std::vector<std::vector<double>> flatCoords;
    for (const PlanPoint& p : flatPoints) flatCoords.push_back({p.x, p.u});
    std::vector<std::vector<double>> foldedCoords;
    for (size_t v = 0; v < paper.graphVertex.size(); ++v) {
      const Point3 q = plan.patches[paper.patch[v]].frame.map(graph.vertices[paper.graphVertex[v]]);
      foldedCoords.push_back({q.x, q.y, q.z});
    }

    nlohmann::ordered_json fold;
    fold["file_spec"] = 1.2;
    fold["file_creator"] = options.creator;
    if (!options.title.empty()) fold["file_title"] = options.title;
    fold["file_classes"] = {"singleModel"};
    if (!options.modelToCardMm.empty()) fold["popcard:modelToCardMm"] = options.modelToCardMm;
    fold["frame_title"] = "crease pattern (flat card, printed side up)";
    fold["frame_classes"] = {"creasePattern"};
    fold["frame_attributes"] = split ? nlohmann::ordered_json{"2D"} : nlohmann::ordered_json{"2D", "cuts"};
    fold["frame_unit"] = "mm";
    // Parallel OA folds stand at exactly +-90; any other fold at its angle in the frames.
    const bool parallel = parallelPlan(plan);
    const auto standing90 = parallel ? std::map<std::pair<size_t, size_t>, double>{} : standingAngles(plan, graph, triangles);
    const auto angleBetween = [&](size_t a, size_t b, EdgeKind kind) {
      if (parallel || (kind != EdgeKind::Mountain && kind != EdgeKind::Valley)) return foldAngleOf(kind);
      const auto it = standing90.find(detail::orderedPair(a, b));
      return it == standing90.end() ? foldAngleOf(kind) : it->second;
    };
    const auto foldedAngle = [&](size_t k) {
      const FrameEdge& e = foldedEdges[k];
      return angleBetween(paper.graphVertex[e.a], paper.graphVertex[e.b], e.kind);
    };
    const auto flatAngle = [&](size_t k) {
      const FrameEdge& e = flatEdges[k];
      return split ? foldedAngle(k) : angleBetween(e.a, e.b, e.kind);
    };
    fold.update(frameJson(flatCoords, flatEdges, flatFaces, flatAngle));
    addVertexAdjacency(fold, flatPoints, flatEdges, flatFaces);

    nlohmann::ordered_json standing;
    standing["frame_title"] = "card standing open at 90 degrees";
    standing["frame_classes"] = {"foldedForm"};
    standing["frame_attributes"] = {"3D"};
    standing["frame_parent"] = 0;
    standing["frame_inherit"] = false;
    standing["frame_unit"] = "mm";
    standing.update(frameJson(foldedCoords, foldedEdges, paperFaces, foldedAngle));
    nlohmann::ordered_json frames = nlohmann::ordered_json::array();  // not {standing}: that is a copy for some compilers
    frames.push_back(std::move(standing));
    fold["file_frames"] = std::move(frames);
    return fold.dump(1) + "\n";
  });
}

}  // namespace popcard
