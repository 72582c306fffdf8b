// FOLD 1.2 reader (exports.h): rebuilds patches, folds, cuts and holes from faces and edge
// assignments only, so a file edited by hand (or written by another tool) is judged by the
// checks on what it says. A file without a folded form is placed by placeCreasePattern.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <exception>
#include <map>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "export_graph.h"
#include "plan_geometry.h"
#include "union_find.h"
#include "popcard/exports.h"
#include "popcard/motion.h"

namespace popcard {

using detail::cross;
using detail::dot;
using detail::length;
using detail::sub;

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
  } catch (const std::bad_alloc&) {
    return Status(ErrorCode::TooLarge, "FOLD: the file needs more memory than is available");
  } catch (const std::length_error&) {
    return Status(ErrorCode::TooLarge, "FOLD: the file needs more memory than is available");
  } catch (const std::exception& e) {
    return Status(ErrorCode::ParseError, std::string("FOLD: ") + e.what());
  }
}

}  // namespace popcard
