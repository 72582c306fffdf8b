// FOLD 1.2 writer and reader (exports.h). The writer emits the planar graph of export_graph.h;
// the reader rebuilds patches, folds, cuts and holes from faces and edge assignments only, so a
// file edited by hand (or written by another tool) is judged by the checks on what it says.
#include <algorithm>
#include <array>
#include <cctype>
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
  try {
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
  } catch (const std::exception& e) {
    return Status(ErrorCode::Internal, std::string("FOLD export failed: ") + e.what());
  }
}

// --- reader ---------------------------------------------------------------------------------

namespace {

using Json = nlohmann::json;

struct ParseFailure {
  std::string message;
};

[[noreturn]] void fail(const std::string& message) { throw ParseFailure{message}; }

const Json& member(const Json& object, const char* key) {
  const auto it = object.find(key);
  if (it == object.end()) fail(std::string("missing \"") + key + "\"");
  return *it;
}

const Json& arrayMember(const Json& object, const char* key) {
  const Json& value = member(object, key);
  if (!value.is_array()) fail(std::string("\"") + key + "\" is not an array");
  return value;
}

double number(const Json& value, const std::string& where) {
  if (!value.is_number()) fail(where + " is not a number");
  const double v = value.get<double>();
  if (!std::isfinite(v)) fail(where + " is not finite");
  return v;
}

size_t index(const Json& value, size_t count, const std::string& where) {
  if (!value.is_number_integer()) fail(where + " is not an integer index");
  const int64_t i = value.get<int64_t>();
  if (i < 0 || uint64_t(i) >= count) fail(where + " = " + std::to_string(i) + " is out of range (" + std::to_string(count) + " vertices)");
  return size_t(i);
}

double unitScale(const Json& frame, double inherited) {
  const auto it = frame.find("frame_unit");
  if (it == frame.end()) return inherited;
  if (!it->is_string()) fail("\"frame_unit\" is not a string");
  const std::string unit = it->get<std::string>();
  const std::map<std::string, double> known{{"mm", 1}, {"unit", 1}, {"cm", 10}, {"m", 1000}, {"in", 25.4}, {"pt", 25.4 / 72}};
  const auto found = known.find(unit);
  if (found == known.end()) fail("frame_unit \"" + unit + "\" is not one of mm, unit, cm, m, in, pt");
  return found->second;
}

std::vector<Point3> readCoords(const Json& frame, double scale, const char* where) {
  std::vector<Point3> out;
  const Json& coords = arrayMember(frame, "vertices_coords");
  for (size_t i = 0; i < coords.size(); ++i) {
    const std::string at = std::string(where) + " vertices_coords[" + std::to_string(i) + "]";
    if (!coords[i].is_array() || coords[i].size() < 2 || coords[i].size() > 3) fail(at + " is not [x, y] or [x, y, z]");
    Point3 p{number(coords[i][0], at), number(coords[i][1], at), coords[i].size() == 3 ? number(coords[i][2], at) : 0};
    out.push_back({p.x * scale, p.y * scale, p.z * scale});
  }
  return out;
}

using Directed = std::pair<size_t, size_t>;

// Chains directed edges (region on the left) into closed rings. At a vertex with several ways
// on, the sharpest right turn keeps the region on the left, so pieces touching at a corner
// become one ring passing the corner twice (the convention of plan_from_grid).
std::vector<std::vector<size_t>> chainRings(const std::vector<PlanPoint>& V, const std::vector<Directed>& edges) {
  constexpr double kTwoPi = 6.283185307179586;
  std::map<size_t, std::vector<size_t>> outgoing;
  for (size_t i = 0; i < edges.size(); ++i) outgoing[edges[i].first].push_back(i);
  std::vector<bool> used(edges.size(), false);
  std::vector<std::vector<size_t>> rings;
  for (size_t start = 0; start < edges.size(); ++start) {
    if (used[start]) continue;
    std::vector<size_t> ring{edges[start].first};
    used[start] = true;
    size_t edge = start;
    while (true) {
      const size_t from = edges[edge].first, at = edges[edge].second;
      const PlanPoint back = sub(V[from], V[at]);
      size_t best = edges.size();
      double bestAngle = 10;
      std::vector<size_t> candidates = outgoing[at];
      for (size_t c : candidates) {
        if (used[c] && c != start) continue;
        const PlanPoint out = sub(V[edges[c].second], V[at]);
        double a = std::atan2(cross(back, out), dot(back, out));
        if (a <= 1e-12) a += kTwoPi;
        if (a < bestAngle) bestAngle = a, best = c;
      }
      if (best == edges.size()) fail("the boundary of some faces is not closed near vertex " + std::to_string(at));
      if (best == start) break;
      used[best] = true;
      ring.push_back(at);
      edge = best;
    }
    rings.push_back(std::move(ring));
  }
  return rings;
}

double ringArea(const std::vector<PlanPoint>& V, const std::vector<size_t>& ring) {
  PlanRing points;
  for (size_t v : ring) points.push_back(V[v]);
  return ringAreaMm2(points);
}

// Drops vertices where the ring goes straight on (the split points of the planar graph).
PlanRing simplified(const std::vector<PlanPoint>& V, const std::vector<size_t>& ring) {
  PlanRing points;
  for (size_t v : ring) points.push_back(V[v]);
  bool changed = true;
  while (changed && points.size() > 3) {
    changed = false;
    for (size_t i = 0; i < points.size() && points.size() > 3; ++i) {
      const PlanPoint a = points[(i + points.size() - 1) % points.size()], b = points[i], c = points[(i + 1) % points.size()];
      const PlanPoint ab = sub(b, a), bc = sub(c, b);
      if (std::fabs(cross(ab, bc)) <= 1e-9 * length(ab) * length(bc) && dot(ab, bc) > 0) {
        points.erase(points.begin() + std::ptrdiff_t(i));
        changed = true;
      }
    }
  }
  return points;
}

// Maximal straight runs of undirected edges: edges meeting head-on at a vertex join.
std::vector<std::pair<PlanPoint, PlanPoint>> straightRuns(const std::vector<PlanPoint>& V, const std::vector<Directed>& edges) {
  detail::UnionFind runs(edges.size());
  std::map<size_t, std::vector<size_t>> at;
  for (size_t i = 0; i < edges.size(); ++i) at[edges[i].first].push_back(i), at[edges[i].second].push_back(i);
  auto away = [&](size_t e, size_t v) {
    const size_t other = edges[e].first == v ? edges[e].second : edges[e].first;
    const PlanPoint d = sub(V[other], V[v]);
    return PlanPoint{d.x / length(d), d.u / length(d)};
  };
  for (const auto& [v, list] : at)
    for (size_t i = 0; i < list.size(); ++i)
      for (size_t j = i + 1; j < list.size(); ++j) {
        const PlanPoint a = away(list[i], v), b = away(list[j], v);
        if (std::fabs(cross(a, b)) <= 1e-9 && dot(a, b) < 0) runs.join(list[i], list[j]);
      }
  std::map<size_t, std::vector<size_t>> members;
  for (size_t i = 0; i < edges.size(); ++i) members[runs.find(i)].push_back(i);
  std::vector<std::pair<size_t, std::pair<PlanPoint, PlanPoint>>> out;  // (first edge, run) for a stable order
  for (const auto& [root, list] : members) {
    const PlanPoint origin = V[edges[list[0]].first];
    const PlanPoint dir = sub(V[edges[list[0]].second], origin);
    double lo = 0, hi = 0;
    PlanPoint a = origin, b = origin;
    for (size_t e : list)
      for (size_t v : {edges[e].first, edges[e].second}) {
        const double t = dot(sub(V[v], origin), dir);
        if (t < lo) lo = t, a = V[v];
        if (t > hi) hi = t, b = V[v];
      }
    out.push_back({list[0], {a, b}});
  }
  std::sort(out.begin(), out.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<std::pair<PlanPoint, PlanPoint>> result;
  for (const auto& entry : out) result.push_back(entry.second);
  return result;
}

// The plan of a FOLD document; `creasePatternOnly` tells that it had no folded form, so its
// patch frames are the flat sheet's.
Plan readPlan(const Json& doc, bool& creasePatternOnly) {
  if (!doc.is_object()) fail("the top level is not a JSON object");
  const double scale = unitScale(doc, 1);
  // Copies of one point (a file whose cuts are split) are one vertex: `canonical` maps each
  // frame-0 index to the first vertex at its point, so the paper on the two sides of a cut meets.
  std::vector<PlanPoint> V;
  std::vector<size_t> canonical, firstAt;
  detail::VertexPool pool;
  for (const Point3& p : readCoords(doc, scale, "frame 0")) {
    V.push_back({p.x, p.y});
    const size_t at = pool.add(V.back());
    if (at == firstAt.size()) firstAt.push_back(V.size() - 1);
    canonical.push_back(firstAt[at]);
  }
  const size_t nv = V.size();
  if (nv < 3) fail("fewer than 3 vertices");

  const Json* foldedFrame = nullptr;
  if (doc.contains("file_frames")) {
    const Json& frames = arrayMember(doc, "file_frames");
    for (const Json& frame : frames) {
      if (!frame.is_object() || !frame.contains("frame_classes") || !frame["frame_classes"].is_array()) continue;
      for (const Json& c : frame["frame_classes"])
        if (c.is_string() && c.get<std::string>() == "foldedForm" && frame.contains("vertices_coords")) foldedFrame = &frame;
      if (foldedFrame) break;
    }
  }
  // Without a folded form the faces stand in the flat sheet (x, y, 0) and the engine finds the
  // card at 90 degrees (planFromFold).
  creasePatternOnly = foldedFrame == nullptr;
  std::vector<Point3> folded;
  if (foldedFrame) {
    folded = readCoords(*foldedFrame, unitScale(*foldedFrame, scale), "foldedForm");
  } else {
    for (const PlanPoint& p : V) folded.push_back({p.x, p.u, 0});
  }
  // Its faces, when it lists them, correspond to frame 0's one by one, corner by corner (cuts
  // give it more vertices); otherwise it shares frame 0's vertex indices.
  const Json* foldedFaces =
      foldedFrame && foldedFrame->contains("faces_vertices") ? &arrayMember(*foldedFrame, "faces_vertices") : nullptr;
  if (!foldedFaces && folded.size() != nv)
    fail("the foldedForm frame has " + std::to_string(folded.size()) + " vertices and no faces_vertices, frame 0 has " + std::to_string(nv));

  const Json& edgesJson = arrayMember(doc, "edges_vertices");
  const Json& assignJson = arrayMember(doc, "edges_assignment");
  if (assignJson.size() != edgesJson.size()) fail("\"edges_assignment\" and \"edges_vertices\" differ in length");
  std::map<Directed, char> assignment;  // by (min, max)
  std::vector<std::pair<Directed, char>> edgeList;
  for (size_t i = 0; i < edgesJson.size(); ++i) {
    const std::string at = "edges_vertices[" + std::to_string(i) + "]";
    if (!edgesJson[i].is_array() || edgesJson[i].size() != 2) fail(at + " is not a pair of vertex indices");
    const size_t a = canonical[index(edgesJson[i][0], nv, at)], b = canonical[index(edgesJson[i][1], nv, at)];
    if (a == b) fail(at + " joins a vertex to itself");
    if (!assignJson[i].is_string() || assignJson[i].get<std::string>().size() != 1)
      fail("edges_assignment[" + std::to_string(i) + "] is not one of \"B\", \"M\", \"V\", \"F\", \"U\", \"C\", \"J\"");
    const char c = char(std::toupper(static_cast<unsigned char>(assignJson[i].get<std::string>()[0])));
    if (std::string("BMVFUCJ").find(c) == std::string::npos)
      fail("edges_assignment[" + std::to_string(i) + "] = \"" + assignJson[i].get<std::string>() + "\" is not a FOLD assignment");
    if (assignment.emplace(detail::orderedPair(a, b), c).second) edgeList.push_back({{a, b}, c});
  }

  const Json& facesJson = arrayMember(doc, "faces_vertices");
  if (facesJson.empty()) fail("\"faces_vertices\" is empty");
  if (foldedFaces && foldedFaces->size() != facesJson.size())
    fail("the foldedForm frame has " + std::to_string(foldedFaces->size()) + " faces, frame 0 has " + std::to_string(facesJson.size()));
  std::vector<std::vector<size_t>> faces;
  std::vector<std::vector<Point3>> corners3;  // the folded position of each face corner
  std::map<Directed, size_t> faceOf;  // directed face side -> face
  for (size_t f = 0; f < facesJson.size(); ++f) {
    const std::string at = "faces_vertices[" + std::to_string(f) + "]";
    if (!facesJson[f].is_array() || facesJson[f].size() < 3) fail(at + " does not list 3 or more vertices");
    std::vector<size_t> face;
    std::vector<Point3> corners;
    for (const Json& v : facesJson[f]) {
      const size_t vertex = index(v, nv, at);
      face.push_back(canonical[vertex]);
      if (!foldedFaces) corners.push_back(folded[vertex]);
    }
    const double area = ringArea(V, face);
    if (std::fabs(area) < 1e-12) fail(at + " has no area");
    if (foldedFaces) {
      const Json& other = (*foldedFaces)[f];
      const std::string where = "foldedForm faces_vertices[" + std::to_string(f) + "]";
      if (!other.is_array() || other.size() != face.size()) fail(where + " does not have the corners of " + at);
      for (const Json& v : other) corners.push_back(folded[index(v, folded.size(), where)]);
    }
    if (area < 0) {  // tolerate clockwise faces
      std::reverse(face.begin(), face.end());
      std::reverse(corners.begin(), corners.end());
    }
    corners3.push_back(std::move(corners));
    for (size_t i = 0; i < face.size(); ++i) {
      const Directed side{face[i], face[(i + 1) % face.size()]};
      if (!faceOf.emplace(side, f).second)
        fail(at + " overlaps face " + std::to_string(faceOf[side]) + " along edge " + std::to_string(side.first) + "-" +
             std::to_string(side.second));
    }
    faces.push_back(std::move(face));
  }

  // A boundary with paper on both sides is a cut (the two B edges of a split cut).
  for (auto& [edge, c] : edgeList)
    if (c == 'B' && faceOf.count(edge) && faceOf.count({edge.second, edge.first})) c = assignment[detail::orderedPair(edge.first, edge.second)] = 'C';

  // Faces joined by F/J edges, or by a shared side with no edge, are one patch.
  detail::UnionFind patches(faces.size());
  for (const auto& [side, f] : faceOf) {
    const auto twin = faceOf.find({side.second, side.first});
    if (twin == faceOf.end()) continue;
    const auto a = assignment.find(detail::orderedPair(side.first, side.second));
    const char c = a == assignment.end() ? 'F' : a->second;
    if (c == 'F' || c == 'J') patches.join(f, twin->second);
  }
  std::vector<size_t> groupOfFace(faces.size());
  std::map<size_t, size_t> groupOfRoot;
  std::vector<std::vector<size_t>> groups;
  for (size_t f = 0; f < faces.size(); ++f) {
    const size_t root = patches.find(f);
    const auto it = groupOfRoot.emplace(root, groups.size());
    if (it.second) groups.emplace_back();
    groupOfFace[f] = it.first->second;
    groups[it.first->second].push_back(f);
  }

  // The sheet: the bounding rectangle of the vertices.
  double minX = V[0].x, maxX = V[0].x, minY = V[0].u, maxY = V[0].u;
  for (const PlanPoint& p : V) minX = std::fmin(minX, p.x), maxX = std::fmax(maxX, p.x), minY = std::fmin(minY, p.u), maxY = std::fmax(maxY, p.u);
  if (std::fabs(minX) > 1e-3) fail("the crease pattern starts at x = " + detail::mm(minX) + " mm; a card starts at x = 0");
  if (!(minY < 0 && maxY > 0)) fail("the crease pattern does not span both sides of the central fold y = 0 (y from " + detail::mm(minY) + " to " + detail::mm(maxY) + " mm)");
  const double tol = 1e-6 * std::fmax(maxX, maxY - minY);
  Plan plan;
  plan.widthMm = maxX;
  plan.backHeightMm = maxY;
  plan.floorDepthMm = -minY;
  plan.sheet = sheetRectangle(plan.widthMm, plan.backHeightMm, plan.floorDepthMm);
  auto onRectangle = [&](size_t a, size_t b) {
    auto near = [&](double v, double w) { return std::fabs(v - w) <= tol; };
    return (near(V[a].x, 0) && near(V[b].x, 0)) || (near(V[a].x, maxX) && near(V[b].x, maxX)) ||
           (near(V[a].u, minY) && near(V[b].u, minY)) || (near(V[a].u, maxY) && near(V[b].u, maxY));
  };

  // Patches: polygon from the group boundary, frame from three spread vertices.
  std::vector<Patch> built(groups.size());
  std::vector<double> areas(groups.size());
  std::vector<bool> touchesTop(groups.size(), false), touchesBottom(groups.size(), false);
  for (size_t g = 0; g < groups.size(); ++g) {
    std::vector<Directed> boundary;
    std::vector<std::pair<PlanPoint, Point3>> samples;  // (plan, folded) per face corner
    for (size_t f : groups[g])
      for (size_t i = 0; i < faces[f].size(); ++i) {
        const Directed side{faces[f][i], faces[f][(i + 1) % faces[f].size()]};
        samples.push_back({V[side.first], corners3[f][i]});
        const auto twin = faceOf.find({side.second, side.first});
        if (twin == faceOf.end() || groupOfFace[twin->second] != g) boundary.push_back(side);
      }
    PlanPolygon polygon;
    size_t outers = 0;
    for (const auto& ring : chainRings(V, boundary)) {
      PlanRing points = simplified(V, ring);
      if (ringAreaMm2(points) > 0) {
        ++outers;
        polygon.outer = std::move(points);
      } else {
        polygon.holes.push_back(std::move(points));
      }
    }
    if (outers != 1) fail("the faces of patch " + std::to_string(g) + " (first face " + std::to_string(groups[g][0]) + ") do not form one connected region");
    for (const Directed& side : boundary) {
      if (V[side.first].u >= maxY - tol && V[side.second].u >= maxY - tol) touchesTop[g] = true;
      if (V[side.first].u <= minY + tol && V[side.second].u <= minY + tol) touchesBottom[g] = true;
    }
    areas[g] = polygonAreaMm2(polygon);
    // An exact affine fit through three spread vertices; no snapping, so that a folded form that
    // bends or stretches a patch shows up in the checks as a non-parallel plane.
    const auto& s0 = samples[0];
    size_t i1 = 0, i2 = 0;
    for (size_t i = 0; i < samples.size(); ++i)
      if (length(sub(samples[i].first, s0.first)) > length(sub(samples[i1].first, s0.first))) i1 = i;
    const PlanPoint q1 = sub(samples[i1].first, s0.first);
    for (size_t i = 0; i < samples.size(); ++i)
      if (std::fabs(cross(q1, sub(samples[i].first, s0.first))) > std::fabs(cross(q1, sub(samples[i2].first, s0.first)))) i2 = i;
    const PlanPoint q2 = sub(samples[i2].first, s0.first);
    const double det = q1.x * q2.u - q2.x * q1.u;
    if (std::fabs(det) < 1e-12) fail("patch " + std::to_string(g) + " has no area");
    auto minus = [](Point3 a, Point3 b) { return Point3{a.x - b.x, a.y - b.y, a.z - b.z}; };
    const Point3 d1 = minus(samples[i1].second, s0.second), d2 = minus(samples[i2].second, s0.second);
    PlaneFrame frame;
    frame.xAxis = {(d1.x * q2.u - d2.x * q1.u) / det, (d1.y * q2.u - d2.y * q1.u) / det, (d1.z * q2.u - d2.z * q1.u) / det};
    frame.uAxis = {(d2.x * q1.x - d1.x * q2.x) / det, (d2.y * q1.x - d1.y * q2.x) / det, (d2.z * q1.x - d1.z * q2.x) / det};
    const PlanPoint o = s0.first;
    const Point3 O = s0.second;
    frame.originMm = {O.x - frame.xAxis.x * o.x - frame.uAxis.x * o.u, O.y - frame.xAxis.y * o.x - frame.uAxis.y * o.u,
                      O.z - frame.xAxis.z * o.x - frame.uAxis.z * o.u};
    built[g].frame = frame;
    built[g].polygon = std::move(polygon);
  }

  // Roles and ids: the largest patch on the top edge is the back, on the bottom edge the floor.
  auto largest = [&](const std::vector<bool>& touches, size_t except) {
    size_t best = groups.size();
    for (size_t g = 0; g < groups.size(); ++g)
      if (touches[g] && g != except && (best == groups.size() || areas[g] > areas[best])) best = g;
    return best;
  };
  const size_t back = largest(touchesTop, groups.size());
  const size_t floor = largest(touchesBottom, back);
  std::vector<int32_t> idOf(groups.size());
  int32_t nextId = 2;
  for (size_t g = 0; g < groups.size(); ++g) {
    built[g].role = g == back ? PatchRole::Back : g == floor ? PatchRole::Floor : PatchRole::Structure;
    idOf[g] = g == back ? 0 : g == floor ? 1 : nextId++;
    built[g].id = idOf[g];
  }
  for (size_t g : {back, floor})
    if (g < groups.size()) plan.patches.push_back(built[g]);
  for (size_t g = 0; g < groups.size(); ++g)
    if (g != back && g != floor) plan.patches.push_back(built[g]);

  // Folds: straight runs of M/V edges between the same two patches; cuts: of C edges and hole
  // outlines.
  std::map<std::tuple<int32_t, int32_t, char>, std::vector<Directed>> foldEdges;
  std::vector<Directed> cutEdges;
  for (const auto& [edge, c] : edgeList) {
    if (c == 'M' || c == 'V') {
      const auto f1 = faceOf.find(edge), f2 = faceOf.find({edge.second, edge.first});
      const auto side = f1 != faceOf.end() ? f1 : f2;
      if (side == faceOf.end()) fail("fold edge " + std::to_string(edge.first) + "-" + std::to_string(edge.second) + " is on no face");
      const int32_t a = idOf[groupOfFace[side->second]];
      const int32_t b = (f1 != faceOf.end() && f2 != faceOf.end()) ? idOf[groupOfFace[f2->second]] : a;
      foldEdges[{std::min(a, b), std::max(a, b), c}].push_back(edge);
    } else if (c == 'C' || (c == 'B' && !onRectangle(edge.first, edge.second))) {
      cutEdges.push_back(edge);
    }
  }
  for (const auto& [key, list] : foldEdges)
    for (const auto& [a, b] : straightRuns(V, list)) {
      Fold fold;
      fold.id = int32_t(plan.folds.size());
      fold.a = a;
      fold.b = b;
      fold.patchA = std::get<0>(key);
      fold.patchB = std::get<1>(key);
      fold.kind = std::get<2>(key) == 'M' ? FoldKind::Mountain : FoldKind::Valley;
      plan.folds.push_back(fold);
    }
  for (const auto& [a, b] : straightRuns(V, cutEdges)) plan.cuts.push_back({{a, b}});

  // Holes: the part of the sheet rectangle no face covers. Its boundary is the reversed outer
  // boundary of the faces plus the rectangle sides (split at their vertices); the parts where
  // paper reaches the sheet edge cancel.
  std::map<Directed, int> hole;
  auto addDirected = [&](Directed d) {
    const auto twin = hole.find({d.second, d.first});
    if (twin != hole.end()) {
      if (--twin->second == 0) hole.erase(twin);
    } else {
      ++hole[d];
    }
  };
  for (const auto& [side, f] : faceOf)
    if (faceOf.find({side.second, side.first}) == faceOf.end()) addDirected({side.second, side.first});
  const PlanPoint corners[4] = {{0, minY}, {maxX, minY}, {maxX, maxY}, {0, maxY}};
  for (int s = 0; s < 4; ++s) {
    const PlanPoint a = corners[s], b = corners[(s + 1) % 4];
    std::vector<std::pair<double, size_t>> on;
    for (size_t v = 0; v < nv; ++v)
      if (canonical[v] == v && detail::pointSegmentDistance(V[v], a, b) <= tol) on.push_back({dot(sub(V[v], a), sub(b, a)), v});
    std::sort(on.begin(), on.end());
    for (size_t i = 0; i + 1 < on.size(); ++i)
      if (on[i + 1].first - on[i].first > tol * length(sub(b, a))) addDirected({on[i].second, on[i + 1].second});
  }
  std::vector<Directed> holeSides;
  for (const auto& [d, count] : hole)
    for (int k = 0; k < count; ++k) holeSides.push_back(d);
  for (const auto& ring : chainRings(V, holeSides)) {
    PlanRing points = simplified(V, ring);
    if (ringAreaMm2(points) > 0) plan.holes.push_back({points, {}});
  }
  return plan;
}

}  // namespace

Result<Plan> planFromFold(const std::string& json) {
  try {
    const Json doc = Json::parse(json, nullptr, false);
    if (doc.is_discarded()) return Status(ErrorCode::ParseError, "FOLD: the text is not valid JSON");
    bool creasePatternOnly = false;
    Plan plan = readPlan(doc, creasePatternOnly);
    if (!creasePatternOnly) return plan;
    auto standing = placeCreasePattern(plan);
    if (!standing.isOk())
      return Status(standing.status().code(), "FOLD: the file has no folded form and " + standing.status().message());
    return standing;
  } catch (const ParseFailure& failure) {
    return Status(ErrorCode::ParseError, "FOLD: " + failure.message);
  } catch (const std::exception& e) {
    return Status(ErrorCode::ParseError, std::string("FOLD: ") + e.what());
  }
}

}  // namespace popcard
