#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "popcard/checks.h"
#include "popcard/exports.h"
#include "popcard/report_json.h"
#include "support/files.h"
#include "support/oa_plans.h"

using namespace popcard;
using namespace popcard::test;
using nlohmann::json;

namespace {

Plan built(const ArtPlan& art) {
  REQUIRE(art.plan.isOk());
  return art.plan.value();
}

// The box of boxPlan with a 10 x 10 mm window cut out of the back.
ArtPlan windowPlan() {
  return artPlan({"BBBBBBBBBBBB", "B..BBBBBBBBB", "B..BBBBBBBBB", "BBBBBBBBBBBB",
                  "BBBrrrrrrBBB", "BBBrrrrrrBBB", "BBBrrrrrrBBB", "BBBffffffBBB",
                  "FFFffffffFFF", "FFFffffffFFF", "FFFffffffFFF", "FFFFFFFFFFFF",
                  "FFFFFFFFFFFF", "FFFFFFFFFFFF", "FFFFFFFFFFFF", "FFFFFFFFFFFF"},
                 5, 40, {{'B', backPatch()}, {'F', floorPatch()}, {'r', hPatch(2, 20)}, {'f', vPatch(3, 15)}});
}

struct Named {
  const char* name;
  ArtPlan art;
};

std::vector<Named> testPlans() {
  return {{"box", boxPlan()},           {"staircase", staircasePlan(0)}, {"staircase-leg", staircasePlan(1)},
          {"staircase-beam", staircasePlan(2)}, {"balcony", balconyPlan()}, {"window", windowPlan()}};
}

json foldJson(const Plan& plan) {
  auto text = exportFold(plan);
  REQUIRE(text.isOk());
  const json doc = json::parse(text.value(), nullptr, false);
  REQUIRE_FALSE(doc.is_discarded());
  return doc;
}

struct Verdict {
  bool foldable = false, stable = false;
  std::map<std::string, size_t> kinds;
  int dof = 0;
  size_t byPaths = 0, movable = 0;
};

Verdict verdictOf(const Plan& plan) {
  auto f = checkFoldability(plan);
  REQUIRE(f.isOk());
  Verdict v;
  v.foldable = f.value().foldable();
  for (const Violation& violation : f.value().violations) ++v.kinds[violationKindName(violation.kind)];
  auto s = checkStability(plan);
  if (s.isOk()) {
    v.stable = s.value().stable;
    v.dof = s.value().degreesOfFreedom;
    v.byPaths = s.value().stableByPaths.size();
    v.movable = s.value().movablePatches.size();
  }
  return v;
}

void checkSameVerdict(const Verdict& read, const Verdict& original) {
  CHECK(read.foldable == original.foldable);
  CHECK(read.kinds == original.kinds);
  CHECK(read.stable == original.stable);
  CHECK(read.dof == original.dof);
  CHECK(read.byPaths == original.byPaths);
  CHECK(read.movable == original.movable);
}

std::string describe(const Plan& plan) {
  auto f = checkFoldability(plan);
  std::string text;
  if (f.isOk())
    for (const Violation& v : f.value().violations) text += std::string(violationKindName(v.kind)) + ": " + v.message + "\n";
  return text;
}

Verdict verdictOfFold(const std::string& text) {
  auto plan = planFromFold(text);
  INFO(plan.status().message());
  REQUIRE(plan.isOk());
  INFO(describe(plan.value()));
  return verdictOf(plan.value());
}

double ringArea(const json& coords, const json& ring) {
  double twice = 0;
  for (size_t i = 0; i < ring.size(); ++i) {
    const json& p = coords[ring[i].get<size_t>()];
    const json& q = coords[ring[(i + 1) % ring.size()].get<size_t>()];
    twice += p[0].get<double>() * q[1].get<double>() - q[0].get<double>() * p[1].get<double>();
  }
  return twice / 2;
}

double segmentDistance(double px, double py, double ax, double ay, double bx, double by) {
  const double dx = bx - ax, dy = by - ay;
  const double t = std::clamp(((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  return std::hypot(px - ax - t * dx, py - ay - t * dy);
}

// The numbers following `key` in an XML attribute, e.g. viewBox="0 0 80 60".
std::vector<double> attributeNumbers(const std::string& text, const std::string& key) {
  const size_t at = text.find(key + "=\"");
  REQUIRE(at != std::string::npos);
  const size_t start = at + key.size() + 2;
  std::istringstream in(text.substr(start, text.find('"', start) - start));
  std::vector<double> out;
  for (double v; in >> v;) out.push_back(v);
  return out;
}

size_t countOf(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// Every coordinate pair of every path d attribute.
std::vector<std::pair<double, double>> pathPoints(const std::string& svg) {
  std::vector<std::pair<double, double>> out;
  for (size_t at = svg.find(" d=\""); at != std::string::npos; at = svg.find(" d=\"", at + 1)) {
    std::string d = svg.substr(at + 4, svg.find('"', at + 4) - at - 4);
    for (char& c : d)
      if (c == 'M' || c == 'L' || c == 'Z') c = ' ';
    std::istringstream in(d);
    for (double x, y; in >> x >> y;) out.push_back({x, y});
  }
  return out;
}

std::string goldenPath(const std::string& name) { return dataPath("../golden/plan_" + name + ".fold"); }

}  // namespace

TEST_CASE("FOLD export: FOLD 1.2 keys, assignments and the 90-degree folded form", "[exports]") {
  const Plan plan = built(boxPlan());
  const json doc = foldJson(plan);
  CHECK(doc["file_spec"] == 1.2);
  CHECK(doc["file_creator"] == "popcard");
  CHECK(doc["frame_unit"] == "mm");
  CHECK(doc["frame_classes"] == json::array({"creasePattern"}));
  const size_t nv = doc["vertices_coords"].size(), ne = doc["edges_vertices"].size();
  REQUIRE(nv > 0);
  CHECK(doc["edges_assignment"].size() == ne);
  CHECK(doc["edges_foldAngle"].size() == ne);
  std::map<std::string, size_t> kinds;
  for (size_t e = 0; e < ne; ++e) {
    const std::string a = doc["edges_assignment"][e];
    ++kinds[a];
    const double angle = doc["edges_foldAngle"][e];
    CHECK(angle == (a == "V" ? 90 : a == "M" ? -90 : 0));
  }
  CHECK(kinds.count("U") == 0);
  // Box folds: valley at u = 20 (30 mm), mountain at 5 (30 mm), valley at -15 (30 mm) and the
  // central fold outside the box (2 x 15 mm); each split where a cut meets it.
  CHECK(kinds["M"] >= 1);
  CHECK(kinds["V"] >= 3);
  CHECK(kinds["C"] >= 4);
  CHECK(kinds["B"] >= 4);
  for (const json& p : doc["vertices_coords"]) {
    CHECK(p.size() == 2);
    CHECK(p[0].get<double>() >= 0);
    CHECK(p[0].get<double>() <= 60);
    CHECK(p[1].get<double>() >= -40);
    CHECK(p[1].get<double>() <= 40);
  }
  REQUIRE(doc["file_frames"].size() == 1);
  const json& folded = doc["file_frames"][0];
  CHECK(folded["frame_classes"] == json::array({"foldedForm"}));
  CHECK(folded["frame_parent"] == 0);
  REQUIRE(folded["faces_vertices"].size() == doc["faces_vertices"].size());
  // At 90 degrees a plan point (x, u) of patch P sits at P.frame.map(x, u); where a cut meets a
  // point, the paper on its two sides stands at different places.
  auto standing = [&](double x, double u) {
    std::set<std::vector<double>> out;
    for (size_t f = 0; f < doc["faces_vertices"].size(); ++f)
      for (size_t k = 0; k < 3; ++k) {
        const json& p = doc["vertices_coords"][doc["faces_vertices"][f][k].get<size_t>()];
        if (p[0] == x && p[1] == u)
          out.insert(folded["vertices_coords"][folded["faces_vertices"][f][k].get<size_t>()].get<std::vector<double>>());
      }
    return out;
  };
  using Points = std::set<std::vector<double>>;
  CHECK(standing(15, 20) == Points{{15, 20, 0}});              // back - roof valley
  CHECK(standing(15, 5) == Points{{15, 5, 0}, {15, 20, 15}});  // roof - wall mountain, cut off the back
  CHECK(standing(15, 0) == Points{{15, 0, 0}, {15, 15, 15}});  // central fold, cut off the wall
  CHECK(standing(45, -15) == Points{{45, 0, 15}});             // wall - floor valley
  CHECK(standing(0, -40) == Points{{0, 0, 40}});
}

TEST_CASE("FOLD export is a proper planar graph whose triangles tile the sheet minus the holes", "[exports]") {
  for (const auto& [name, art] : testPlans()) {
    INFO(name);
    const Plan plan = built(art);
    const json doc = foldJson(plan);
    const json& coords = doc["vertices_coords"];
    const json& edges = doc["edges_vertices"];
    // No vertex lies inside an edge, and no two vertices coincide.
    for (size_t e = 0; e < edges.size(); ++e) {
      const size_t a = edges[e][0], b = edges[e][1];
      for (size_t v = 0; v < coords.size(); ++v) {
        if (v == a || v == b) continue;
        const double d = segmentDistance(coords[v][0], coords[v][1], coords[a][0], coords[a][1], coords[b][0], coords[b][1]);
        if (d < 1e-6) FAIL("vertex " << v << " lies on edge " << e);
      }
    }
    // Faces: counter-clockwise, every side an edge; interior edges have a face on each side,
    // boundary edges one.
    std::map<std::pair<size_t, size_t>, std::string> assignment;
    for (size_t e = 0; e < edges.size(); ++e) {
      const size_t a = edges[e][0], b = edges[e][1];
      assignment[{std::min(a, b), std::max(a, b)}] = doc["edges_assignment"][e];
    }
    std::map<std::pair<size_t, size_t>, int> sides;
    double area = 0;
    for (const json& face : doc["faces_vertices"]) {
      const double a = ringArea(coords, face);
      CHECK(a > 0);
      area += a;
      for (size_t i = 0; i < face.size(); ++i) {
        const size_t p = face[i], q = face[(i + 1) % face.size()];
        CHECK(assignment.count({std::min(p, q), std::max(p, q)}) == 1);
        ++sides[{std::min(p, q), std::max(p, q)}];
      }
    }
    for (const auto& [edge, kind] : assignment) {
      INFO("edge " << edge.first << "-" << edge.second << " " << kind);
      CHECK(sides[edge] == (kind == "B" ? 1 : 2));
    }
    double holes = 0;
    for (const PlanPolygon& h : plan.holes) holes += polygonAreaMm2(h);
    CHECK(area == Approx(plan.widthMm * (plan.backHeightMm + plan.floorDepthMm) - holes));
  }
}

// Length over width of a triangle: its longest side over the height on that side.
double lengthOverWidth(const json& coords, const json& face) {
  double longest = 0;
  for (size_t i = 0; i < 3; ++i) {
    const json& p = coords[face[i].get<size_t>()];
    const json& q = coords[face[(i + 1) % 3].get<size_t>()];
    longest = std::max(longest, std::hypot(q[0].get<double>() - p[0].get<double>(), q[1].get<double>() - p[1].get<double>()));
  }
  return longest * longest / (2 * std::fabs(ringArea(coords, face)));
}

json foldJson(const Plan& plan, FoldCuts cuts) {
  FoldOptions options;
  options.cuts = cuts;
  auto text = exportFold(plan, options);
  REQUIRE(text.isOk());
  return json::parse(text.value());
}

TEST_CASE("FOLD triangles are each patch's constrained Delaunay triangulation", "[exports]") {
  for (const auto& [name, art] : testPlans()) {
    INFO(name);
    const json doc = foldJson(built(art));
    const json& coords = doc["vertices_coords"];
    // The corner facing each side, per directed side of a face.
    std::map<std::pair<size_t, size_t>, size_t> facing;
    for (const json& face : doc["faces_vertices"]) {
      REQUIRE(face.size() == 3);
      for (size_t k = 0; k < 3; ++k) facing[{face[k], face[(k + 1) % 3]}] = face[(k + 2) % 3];
    }
    auto angle = [&](size_t at, size_t a, size_t b) {
      const double ax = coords[a][0].get<double>() - coords[at][0].get<double>(), au = coords[a][1].get<double>() - coords[at][1].get<double>();
      const double bx = coords[b][0].get<double>() - coords[at][0].get<double>(), bu = coords[b][1].get<double>() - coords[at][1].get<double>();
      return std::atan2(std::fabs(ax * bu - au * bx), ax * bx + au * bu);
    };
    // The Delaunay certificate: across every diagonal inside a patch, the two facing angles sum
    // to at most pi, so no flip could raise the smallest angle.
    size_t diagonals = 0;
    for (size_t e = 0; e < doc["edges_vertices"].size(); ++e) {
      if (doc["edges_assignment"][e] != "F") continue;
      const size_t a = doc["edges_vertices"][e][0], b = doc["edges_vertices"][e][1];
      REQUIRE(facing.count({a, b}) == 1);
      REQUIRE(facing.count({b, a}) == 1);
      CHECK(angle(facing[{a, b}], a, b) + angle(facing[{b, a}], a, b) <= 3.14159265358979 + 1e-9);
      ++diagonals;
    }
    CHECK(diagonals > 0);
  }
}

TEST_CASE("FOLD triangles: no sliver across a patch, at most the outline's own thinness", "[exports]") {
  for (const auto& [name, art] : testPlans()) {
    const Plan plan = built(art);
    const json doc = foldJson(plan);
    double worst = 0;
    for (const json& face : doc["faces_vertices"]) worst = std::max(worst, lengthOverWidth(doc["vertices_coords"], face));
    // Ear clipping left up to 52 here (the staircase); the worst now are 10 mm cuts seen from a
    // sheet corner across a 10 mm strip 30 to 60 mm long, which the strip's outline forces.
    INFO(name << ": worst length over width " << worst);
    CHECK(worst <= 12);
  }
}

TEST_CASE("FOLD vertices_vertices and vertices_edges list every neighbour counter-clockwise", "[exports]") {
  for (const FoldCuts cuts : {FoldCuts::Assigned, FoldCuts::Split}) {
    for (const auto& [name, art] : testPlans()) {
      INFO(name << (cuts == FoldCuts::Split ? " (split cuts)" : ""));
      const json doc = foldJson(built(art), cuts);
      const json& coords = doc["vertices_coords"];
      const json& edges = doc["edges_vertices"];
      const json& neighbours = doc["vertices_vertices"];
      const json& incident = doc["vertices_edges"];
      REQUIRE(neighbours.size() == coords.size());
      REQUIRE(incident.size() == coords.size());
      std::vector<std::multiset<size_t>> fromEdges(coords.size());
      for (const json& e : edges) fromEdges[e[0].get<size_t>()].insert(e[1].get<size_t>()), fromEdges[e[1].get<size_t>()].insert(e[0].get<size_t>());
      for (size_t v = 0; v < coords.size(); ++v) {
        REQUIRE(neighbours[v].size() == incident[v].size());
        CHECK(std::multiset<size_t>(neighbours[v].begin(), neighbours[v].end()) == fromEdges[v]);
        double previous = -1;
        for (size_t i = 0; i < neighbours[v].size(); ++i) {
          const size_t n = neighbours[v][i], e = incident[v][i];
          CHECK(std::set<size_t>{edges[e][0], edges[e][1]} == std::set<size_t>{v, n});
          const double dx = coords[n][0].get<double>() - coords[v][0].get<double>();
          const double du = coords[n][1].get<double>() - coords[v][1].get<double>();
          double a = std::atan2(du, dx);
          if (a < 0) a += 2 * 3.14159265358979;
          CHECK(a >= previous);  // counter-clockwise from +x
          previous = a;
        }
      }
    }
  }
}

TEST_CASE("FOLD with split cuts: no C edge, the folded form's vertices, the same plan read back", "[exports]") {
  for (const auto& [name, art] : testPlans()) {
    INFO(name);
    const Plan plan = built(art);
    const json withC = foldJson(plan, FoldCuts::Assigned), split = foldJson(plan, FoldCuts::Split);
    const auto count = [](const json& doc, const char* kind) {
      return size_t(std::count(doc["edges_assignment"].begin(), doc["edges_assignment"].end(), kind));
    };
    CHECK(count(split, "C") == 0);
    // Each C stretch becomes two B edges, one per side of the cut.
    CHECK(count(split, "B") == count(withC, "B") + 2 * count(withC, "C"));
    for (const char* kind : {"M", "V", "F"}) CHECK(count(split, kind) == count(withC, kind));
    CHECK(split["frame_attributes"] == json::array({"2D"}));
    // Frame 0 has the folded form's vertices, so both frames share every index.
    const json& folded = split["file_frames"][0];
    CHECK(split["vertices_coords"].size() == folded["vertices_coords"].size());
    CHECK(split["faces_vertices"] == folded["faces_vertices"]);
    CHECK(split["edges_vertices"] == folded["edges_vertices"]);
    CHECK(withC["faces_vertices"].size() == split["faces_vertices"].size());
    // Copies of a vertex share its coordinates: the same points as the C variant.
    std::set<std::vector<double>> pointsWithC, pointsSplit;
    for (const json& p : withC["vertices_coords"]) pointsWithC.insert(p.get<std::vector<double>>());
    for (const json& p : split["vertices_coords"]) pointsSplit.insert(p.get<std::vector<double>>());
    CHECK(pointsWithC == pointsSplit);
    // Read back, both are the same plan.
    auto a = planFromFold(withC.dump()), b = planFromFold(split.dump());
    REQUIRE(a.isOk());
    INFO(b.status().message());
    REQUIRE(b.isOk());
    CHECK(b.value().patches.size() == a.value().patches.size());
    CHECK(b.value().folds.size() == a.value().folds.size());
    CHECK(b.value().cuts.size() == a.value().cuts.size());
    CHECK(b.value().holes.size() == a.value().holes.size());
    checkSameVerdict(verdictOf(b.value()), verdictOf(a.value()));
  }
}

TEST_CASE("FOLD metadata: creator, title, frame titles and the model-to-card placement", "[exports]") {
  const Plan plan = built(boxPlan());
  FoldOptions options;
  options.title = "house.glb";
  options.modelToCardMm = {1000, 0, 0, 0, 0, 1000, 0, 0, 0, 0, 1000, 0, 138.5, 0, 12, 1};
  const json doc = json::parse(exportFold(plan, options).value());
  CHECK(doc["file_creator"] == "popcard");
  CHECK(doc["file_title"] == "house.glb");
  CHECK(doc["frame_title"] == "crease pattern (flat card, printed side up)");
  CHECK(doc["file_frames"][0]["frame_title"] == "card standing open at 90 degrees");
  CHECK(doc["popcard:modelToCardMm"].get<std::vector<double>>() == options.modelToCardMm);
  CHECK_FALSE(foldJson(plan).contains("popcard:modelToCardMm"));
  CHECK(planFromFold(doc.dump()).isOk());
  for (const std::vector<double>& bad : {std::vector<double>(15, 1.0), std::vector<double>(16, std::nan(""))}) {
    options.modelToCardMm = bad;
    const auto refused = exportFold(plan, options);
    CHECK(refused.status().code() == ErrorCode::InvalidArgument);
    CHECK(refused.status().message().find("modelToCardMm") != std::string::npos);
  }
}

TEST_CASE("FOLD round trip: the checks give the same verdict and counts", "[exports]") {
  for (const auto& [name, art] : testPlans()) {
    INFO(name);
    const Plan plan = built(art);
    auto text = exportFold(plan);
    REQUIRE(text.isOk());
    auto back = planFromFold(text.value());
    INFO(back.status().message());
    REQUIRE(back.isOk());
    CHECK(back.value().patches.size() == plan.patches.size());
    CHECK(back.value().folds.size() == plan.folds.size());
    CHECK(back.value().holes.size() == plan.holes.size());
    CHECK(back.value().widthMm == plan.widthMm);
    CHECK(back.value().backHeightMm == plan.backHeightMm);
    CHECK(back.value().floorDepthMm == plan.floorDepthMm);
    INFO(describe(back.value()));
    checkSameVerdict(verdictOf(back.value()), verdictOf(plan));
  }
  CHECK(verdictOf(built(windowPlan())).foldable);
}

TEST_CASE("hand-broken FOLD files are rejected by the checks", "[exports]") {
  SECTION("wrong mountain/valley") {
    json doc = foldJson(built(boxPlan()));
    for (size_t e = 0; e < doc["edges_assignment"].size(); ++e)
      if (doc["edges_assignment"][e] == "M") {
        doc["edges_assignment"][e] = "V";
        doc["edges_foldAngle"][e] = 90;
      }
    Verdict v = verdictOfFold(doc.dump());
    CHECK_FALSE(v.foldable);
    CHECK(v.kinds["WrongAssignment"] >= 1);
  }
  SECTION("fold moved in the crease pattern") {
    json doc = foldJson(built(boxPlan()));
    // The roof's back fold (u = 20, x 15..45) moves up 5 mm; the folded form stays.
    for (json& p : doc["vertices_coords"])
      if (p[1] == 20 && p[0] >= 15 && p[0] <= 45) p[1] = 25;
    CHECK_FALSE(verdictOfFold(doc.dump()).foldable);
  }
  SECTION("support cut off") {
    json doc = foldJson(built(staircasePlan(1)));
    CHECK(verdictOfFold(doc.dump()).stable);
    // The leg's foot (fold u = -10 over x 10..15) becomes a cut: the staircase is loose again.
    const json& coords = doc["vertices_coords"];
    for (size_t e = 0; e < doc["edges_vertices"].size(); ++e) {
      const json& a = coords[doc["edges_vertices"][e][0].get<size_t>()];
      const json& b = coords[doc["edges_vertices"][e][1].get<size_t>()];
      if (a[1] == -10 && b[1] == -10 && a[0] >= 10 && b[0] <= 15 && b[0] >= 10 && a[0] <= 15) {
        CHECK(doc["edges_assignment"][e] != "C");
        doc["edges_assignment"][e] = "C";
        doc["edges_foldAngle"][e] = 0;
      }
    }
    const Verdict v = verdictOfFold(doc.dump());
    CHECK(v.foldable);
    CHECK_FALSE(v.stable);
    CHECK(v.dof == 2);
  }
}

TEST_CASE("planFromFold: unreadable input is a ParseError naming the problem", "[exports]") {
  const std::string good = exportFold(built(boxPlan())).value();
  auto code = [](const std::string& text) { return planFromFold(text).status(); };
  CHECK(code("not json {").code() == ErrorCode::ParseError);
  CHECK(code("[1, 2]").code() == ErrorCode::ParseError);
  json doc = json::parse(good);
  doc.erase("faces_vertices");
  CHECK(code(doc.dump()).message().find("faces_vertices") != std::string::npos);
  doc = json::parse(good);
  doc["edges_vertices"][0][1] = 100000;
  CHECK(code(doc.dump()).message().find("out of range") != std::string::npos);
  // Without its folded form the box stands up from its creases alone, as the same card.
  doc = json::parse(good);
  doc.erase("file_frames");
  const auto creaseOnly = planFromFold(doc.dump());
  REQUIRE(creaseOnly.isOk());
  const Plan withFrames = planFromFold(good).value();
  REQUIRE(creaseOnly.value().patches.size() == withFrames.patches.size());
  for (size_t i = 0; i < withFrames.patches.size(); ++i) {
    const PlaneFrame &a = creaseOnly.value().patches[i].frame, &b = withFrames.patches[i].frame;
    for (const auto& [p, q] : {std::pair{a.originMm, b.originMm}, {a.xAxis, b.xAxis}, {a.uAxis, b.uAxis}})
      CHECK(std::hypot(p.x - q.x, p.y - q.y, p.z - q.z) < 1e-9);
  }
  doc = json::parse(good);
  doc["edges_assignment"][0] = "Q";
  CHECK(code(doc.dump()).code() == ErrorCode::ParseError);
  doc = json::parse(good);
  doc["frame_unit"] = "furlong";
  CHECK(code(doc.dump()).message().find("furlong") != std::string::npos);
}

TEST_CASE("golden FOLD files of test plans (the CLI tests read them)", "[exports][golden]") {
  const std::pair<const char*, ArtPlan> cases[] = {{"box", boxPlan()}, {"staircase_leg", staircasePlan(1)}, {"staircase", staircasePlan(0)}};
  for (const auto& [name, art] : cases) {
    INFO(name);
    const std::string text = exportFold(built(art)).value();
    if (std::getenv("POPCARD_UPDATE_GOLDEN")) {
      std::ofstream(goldenPath(name), std::ios::binary) << text;
      continue;
    }
    std::ifstream in(goldenPath(name), std::ios::binary);
    REQUIRE(in);
    const std::string golden((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    CHECK(golden == text);
  }
}

TEST_CASE("print SVG: named layers, styles, legend, check square, the card centred on the sheet", "[exports]") {
  const Plan plan = built(boxPlan());
  auto svg = exportPrintSvg(plan, {10, "Box"});
  REQUIRE(svg.isOk());
  const std::string& s = svg.value();
  CHECK(s.rfind("<?xml", 0) == 0);
  for (const char* layer : {"cut", "mountain", "valley", "guides"}) {
    INFO(layer);
    CHECK(s.find(std::string("<g id=\"") + layer + "\" inkscape:groupmode=\"layer\" inkscape:label=\"" + layer + "\"") != std::string::npos);
  }
  CHECK(countOf(s, "<g ") == countOf(s, "</g>"));
  // Cuts solid, valley dashed (two lengths), mountain dash-dot (four).
  const size_t cut = s.find("id=\"cut\""), mountain = s.find("id=\"mountain\""), valley = s.find("id=\"valley\"");
  CHECK(s.substr(cut, s.find('>', cut) - cut).find("dasharray") == std::string::npos);
  CHECK(s.substr(mountain, s.find('>', mountain) - mountain).find("stroke-dasharray=\"4 1.2 0.6 1.2\"") != std::string::npos);
  CHECK(s.substr(valley, s.find('>', valley) - valley).find("stroke-dasharray=\"3 1.5\"") != std::string::npos);
  CHECK(s.find("mountain fold (dash-dot)") != std::string::npos);
  CHECK(s.find("valley fold (dashed)") != std::string::npos);
  CHECK(s.find("Print at 100 % / Actual size") != std::string::npos);
  // The 60 x 80 mm card centred on A4 portrait: x 75..135, y 108.5..188.5 from the top.
  CHECK(s.find("width=\"210mm\" height=\"297mm\" viewBox=\"0 0 210 297\"") != std::string::npos);
  CHECK(s.find("<path d=\"M75 188.5 L135 188.5 L135 108.5 L75 108.5 Z\"/>") != std::string::npos);
  // One check square, 25 mm on a side, on the guides layer.
  const size_t guides = s.find("id=\"guides\"");
  REQUIRE(countOf(s.substr(guides), " Z\"/>") == 1);
  const size_t square = s.find(" Z\"/>", guides);
  const auto corners = pathPoints(s.substr(s.rfind("<path", square), square + 5 - s.rfind("<path", square)));
  REQUIRE(corners.size() == 4);
  CHECK(std::fabs(corners[1].first - corners[0].first) == Approx(25));
  CHECK(std::fabs(corners[2].second - corners[1].second) == Approx(25));
  // Steps in order: score, cut, fold, pop up, close.
  std::vector<size_t> steps;
  for (const char* step : {"Score every fold line", "Cut every solid line", "Pre-crease each fold", "Pop it up", "Close it"})
    steps.push_back(s.find(step));
  CHECK(std::is_sorted(steps.begin(), steps.end()));
  CHECK(steps.front() != std::string::npos);
  CHECK(exportPrintSvg(plan, {-1, ""}).status().code() == ErrorCode::InvalidArgument);
  CHECK(exportPrintSvg(plan, {60, ""}).status().code() == ErrorCode::InvalidArgument);
}

TEST_CASE("print SVG: one A4 or Letter sheet holding the card, the legend and the notes", "[exports]") {
  struct Case {
    const char* name;
    ArtPlan art;
  };
  const Case cases[] = {{"box", boxPlan()},
                        {"staircase", staircasePlan(0)},
                        {"box 138 x 184", boxPlan(2.3)},
                        {"balcony", balconyPlan()},
                        {"flat 240 x 120", artPlan({"BBBB", "FFFF"}, 60, 60, {{'B', backPatch()}, {'F', floorPatch()}})},
                        {"flat 270 x 60", artPlan({"BBBBBBBBB", "FFFFFFFFF"}, 30, 30, {{'B', backPatch()}, {'F', floorPatch()}})}};
  for (const auto& [name, art] : cases)
    for (const PageSize page : {PageSize::A4, PageSize::Letter}) {
      const Plan plan = built(art);
      const bool letter = page == PageSize::Letter;
      INFO(name << (letter ? " on Letter" : " on A4"));
      PrintSvgOptions options;
      options.title = "Sheet test";
      options.page = page;
      auto svg = exportPrintSvg(plan, options);
      if (letter && plan.widthMm > 279.4 - 20) {  // wider than Letter's printable area either way
        CHECK(svg.status().code() == ErrorCode::TooLarge);
        CHECK(svg.status().message().find("270 x 60 mm") != std::string::npos);
        CHECK(svg.status().message().find("195.9 x 259.4 mm printable area of US Letter") != std::string::npos);
        continue;
      }
      REQUIRE(svg.isOk());
      const std::string& s = svg.value();
      // Exactly the paper's size in mm, one way up or the other.
      const char* sides[2] = {letter ? "215.9" : "210", letter ? "279.4" : "297"};
      const bool portrait = s.find(std::string("width=\"") + sides[0] + "mm\" height=\"" + sides[1] + "mm\"") != std::string::npos;
      const bool landscape = s.find(std::string("width=\"") + sides[1] + "mm\" height=\"" + sides[0] + "mm\"") != std::string::npos;
      CHECK(portrait != landscape);
      const double w = attributeNumbers(s, "width")[0], h = attributeNumbers(s, "height")[0];
      CHECK(attributeNumbers(s, "viewBox") == std::vector<double>{0, 0, w, h});
      // Landscape when only that holds the card.
      if (plan.widthMm > (letter ? 215.9 : 210) - 20) CHECK(w > h);
      // Every line, and every text from its start to its end at Helvetica's average advance
      // (about 0.45 em over English text), lies inside the sheet, within the 10 mm margin but
      // for the central-fold ticks.
      for (const auto& [x, y] : pathPoints(s)) {
        CHECK(x >= 4);
        CHECK(x <= w - 4);
        CHECK(y >= 10 - 1e-9);
        CHECK(y <= h - 10 + 1e-9);
      }
      size_t texts = 0;
      for (size_t at = s.find("<text x=\""); at != std::string::npos; at = s.find("<text x=\"", at + 1), ++texts) {
        const std::string element = s.substr(at, s.find("</text>", at) - at);
        const double x = attributeNumbers(element, "x")[0], y = attributeNumbers(element, "y")[0];
        const double size = attributeNumbers(element, "font-size")[0];
        const size_t length = element.size() - element.find('>') - 1;
        CHECK(x >= 10);
        CHECK(x + 0.45 * size * double(length) <= w - 10);
        CHECK(y - size >= 10);
        CHECK(y <= h - 10);
      }
      // The legend, the check square, the half names and the title on this one sheet; the
      // steps too where the paper around the card holds all of them (never some, never on it).
      for (const char* text : {"cut (solid)", "mountain fold (dash-dot)", "valley fold (dashed)", ">25 mm<",
                               ">BACK (stands up)<", ">FLOOR (lies on the table)<", ">Sheet test<"})
        CHECK(s.find(text) != std::string::npos);
      const bool steps = s.find("How to make the card") != std::string::npos;
      CHECK(steps == (s.find("Close it") != std::string::npos));
      CHECK(texts >= (steps ? 20u : 7u));
    }
}

TEST_CASE("cutting SVG: hairline strokes only, exact colours, inside the viewBox, holes first, outline last", "[exports]") {
  const Plan plan = built(windowPlan());
  auto svg = exportCutSvg(plan);
  REQUIRE(svg.isOk());
  const std::string& s = svg.value();
  CHECK(s.find("dasharray") == std::string::npos);
  CHECK(s.find("<text") == std::string::npos);
  CHECK(countOf(s, "fill=\"none\" stroke=\"#ff0000\" stroke-width=\"0.1\"") == 1);
  CHECK(countOf(s, "fill=\"none\" stroke=\"#0000ff\" stroke-width=\"0.1\"") == 2);
  CHECK(countOf(s, "stroke=\"") == 3);
  const auto viewBox = attributeNumbers(s, "viewBox");
  REQUIRE(viewBox.size() == 4);
  CHECK(viewBox[2] == 70);
  CHECK(viewBox[3] == 90);
  CHECK(s.find("width=\"70mm\" height=\"90mm\"") != std::string::npos);
  for (const auto& [x, y] : pathPoints(s)) {
    CHECK(x >= 0);
    CHECK(x <= viewBox[2]);
    CHECK(y >= 0);
    CHECK(y <= viewBox[3]);
  }
  // Score layers before the cut layer; in it the window (closed, 10 x 10 mm at x 5..15 of the
  // card, u 25..35) first and the card outline last.
  const size_t scoreV = s.find("id=\"score-valley\""), scoreM = s.find("id=\"score-mountain\""), cut = s.find("id=\"cut\"");
  CHECK(scoreV < cut);
  CHECK(scoreM < cut);
  const size_t firstCut = s.find("<path d=\"", cut), lastCut = s.rfind("<path d=\"");
  const std::string window = s.substr(firstCut, s.find("/>", firstCut) - firstCut);
  CHECK(window.find(" Z\"") != std::string::npos);
  for (const auto& [x, y] : pathPoints(window)) {
    CHECK((x == 10 || x == 20));
    CHECK((y == 10 || y == 20));
  }
  CHECK(s.substr(lastCut, s.find("/>", lastCut) - lastCut) == "<path d=\"M5 85 L65 85 L65 5 L5 5 Z\"");
  CutSvgOptions same;
  same.scoreColor = same.cutColor;
  CHECK(exportCutSvg(plan, same).status().code() == ErrorCode::InvalidArgument);
  CutSvgOptions bad;
  bad.cutColor = "red";
  CHECK(exportCutSvg(plan, bad).status().code() == ErrorCode::InvalidArgument);
}

TEST_CASE("PDF: xref offsets, page sizes, PrintScaling, text; too large is refused", "[exports]") {
  auto check = [](const std::string& pdf) {
    CHECK(pdf.rfind("%PDF-1.4\n", 0) == 0);
    CHECK(pdf.size() > 6);
    CHECK(pdf.substr(pdf.size() - 6) == "%%EOF\n");
    const size_t startxref = pdf.rfind("startxref\n");
    REQUIRE(startxref != std::string::npos);
    const size_t xref = std::stoul(pdf.substr(startxref + 10));
    REQUIRE(pdf.compare(xref, 5, "xref\n") == 0);
    std::istringstream in(pdf.substr(xref + 5));
    size_t first = 0, count = 0;
    in >> first >> count;
    CHECK(first == 0);
    std::string line;
    std::getline(in, line);
    for (size_t n = 0; n < count; ++n) {
      REQUIRE(std::getline(in, line));
      CHECK(line.size() == 19);  // 20 bytes with the newline, as the format requires
      if (n == 0) continue;
      const size_t offset = std::stoul(line.substr(0, 10));
      INFO("object " << n);
      CHECK(pdf.compare(offset, std::to_string(n).size() + 6, std::to_string(n) + " 0 obj") == 0);
    }
    CHECK(pdf.find("/ViewerPreferences << /PrintScaling /None >>") != std::string::npos);
    CHECK(pdf.find("/BaseFont /Helvetica") != std::string::npos);
    CHECK(pdf.find("(Print at 100 % / Actual size") != std::string::npos);
    CHECK(pdf.find("(25 mm) Tj") != std::string::npos);
    CHECK(pdf.find("(valley fold \\(dashed\\): folds towards you) Tj") != std::string::npos);
    CHECK(pdf.find("[3 1.5] 0 d") != std::string::npos);
  };
  const Plan box = built(boxPlan());
  auto a4 = exportPdf(box);
  REQUIRE(a4.isOk());
  check(a4.value());
  CHECK(a4.value().find("/MediaBox [0 0 595.28 841.89]") != std::string::npos);
  CHECK(a4.value().find("/Count 1") != std::string::npos);
  PdfOptions letter;
  letter.page = PageSize::Letter;
  auto us = exportPdf(box, letter);
  REQUIRE(us.isOk());
  check(us.value());
  CHECK(us.value().find("/MediaBox [0 0 612 792]") != std::string::npos);
  auto full = exportPdf(built(staircasePlan(0, 3.8)));  // 190 x 380 mm: too tall for A4
  CHECK(full.status().code() == ErrorCode::TooLarge);
  CHECK(full.status().message().find("190 x 277") != std::string::npos);
  auto wide = exportPdf(built(boxPlan(4.6)));  // 276 x 368: too large either way
  CHECK(wide.status().code() == ErrorCode::TooLarge);
  auto narrow = exportPdf(built(boxPlan(3.4)));  // 204 x 272 mm: too wide upright, too tall lying
  CHECK(narrow.status().code() == ErrorCode::TooLarge);
  CHECK(a4.value().find("/Count 1") != std::string::npos);
  // 156 x 208 mm: portrait, and not every step finds room on page 1; page 2 holds all the notes.
  auto twoPages = exportPdf(built(boxPlan(2.6)));
  REQUIRE(twoPages.isOk());
  check(twoPages.value());
  CHECK(twoPages.value().find("/MediaBox [0 0 595.28 841.89]") != std::string::npos);
  CHECK(twoPages.value().find("/Count 2") != std::string::npos);
  const std::string last = twoPages.value().substr(twoPages.value().rfind(">>\nstream\n"));
  for (const char* text : {"(25 mm) Tj", "(How to make the card) Tj", "(cut \\(solid\\)) Tj"}) CHECK(last.find(text) != std::string::npos);
  const Plan flat = built(artPlan({"BBBB", "FFFF"}, 60, 60, {{'B', backPatch()}, {'F', floorPatch()}}));  // 240 x 120
  auto landscape = exportPdf(flat);
  REQUIRE(landscape.isOk());
  check(landscape.value());
  CHECK(landscape.value().find("/MediaBox [0 0 841.89 595.28]") != std::string::npos);
  PdfOptions badTitle;
  badTitle.title = "caf\xc3\xa9";
  CHECK(exportPdf(box, badTitle).status().code() == ErrorCode::InvalidArgument);
}

// The content stream of page 1: the first stream after the first /Type /Page object.
std::string firstPageContent(const std::string& pdf) {
  const size_t page = pdf.find("/Type /Page ");
  REQUIRE(page != std::string::npos);
  const size_t start = pdf.find("stream\n", page);
  REQUIRE(start != std::string::npos);
  return pdf.substr(start, pdf.find("endstream", start) - start);
}

TEST_CASE("PDF page 1: the card with its title, check square, legend and BACK / FLOOR labels", "[exports]") {
  const Named cases[] = {{"box", boxPlan()},
                         {"box 156 x 208", boxPlan(2.6)},
                         {"273 x 126, landscape", artPlan({"BBBBBBBBBBBBB", "BBBBrrrrrBBBB", "BBBBfffffBBBB", "FFFFfffffFFFF",
                                                        "FFFFFFFFFFFFF", "FFFFFFFFFFFFF"},
                                                       21, 63, {{'B', backPatch()}, {'F', floorPatch()}, {'r', hPatch(2, 21)}, {'f', vPatch(3, 21)}})}};
  for (const auto& [name, art] : cases) {
    INFO(name);
    const Plan plan = built(art);
    PdfOptions options;
    options.title = "My (model).glb";
    auto pdf = exportPdf(plan, options);
    REQUIRE(pdf.isOk());
    const std::string page1 = firstPageContent(pdf.value());
    for (const char* text : {"(My \\(model\\).glb) Tj", "(25 mm) Tj", "(BACK \\(stands up\\)) Tj",
                             "(FLOOR \\(lies on the table\\)) Tj", "(Print at 100 % / Actual size) Tj",
                             "(valley fold \\(dashed\\): folds towards you) Tj"})
      CHECK(page1.find(text) != std::string::npos);
    // The check square: a closed 25 mm path (x y m, x y l three times, s) in guides grey.
    CHECK(page1.find("0.35 0.35 0.35 RG 0.2 w [] 0 d\n") != std::string::npos);
    bool square = false;
    for (size_t at = page1.find(" m\n"); at != std::string::npos && !square; at = page1.find(" m\n", at + 1)) {
      std::istringstream in(page1.substr(page1.rfind('\n', at) + 1, 200));
      double x[4], y[4];
      std::string op[4], close;
      for (int k = 0; k < 4; ++k) in >> x[k] >> y[k] >> op[k];
      in >> close;
      square = op[0] == "m" && op[1] == "l" && op[3] == "l" && close == "s" && std::fabs(x[1] - x[0]) == Approx(25) &&
               std::fabs(y[2] - y[1]) == Approx(25);
    }
    CHECK(square);
  }
}

TEST_CASE("DXF R12: header units, layers, one polyline per drawn line", "[exports]") {
  const Plan plan = built(windowPlan());
  auto dxf = exportDxf(plan);
  REQUIRE(dxf.isOk());
  std::istringstream in(dxf.value());
  std::vector<std::pair<int, std::string>> groups;
  for (std::string code, value; std::getline(in, code) && std::getline(in, value);) {
    INFO(code);
    REQUIRE_NOTHROW(std::stoi(code));
    groups.push_back({std::stoi(code), value});
  }
  REQUIRE(groups.size() > 10);
  CHECK(groups.back() == std::pair<int, std::string>{0, "EOF"});
  auto after = [&](const std::string& variable) {
    for (size_t i = 0; i + 1 < groups.size(); ++i)
      if (groups[i] == std::pair<int, std::string>{9, variable}) return groups[i + 1];
    return std::pair<int, std::string>{-1, ""};
  };
  CHECK(after("$ACADVER") == std::pair<int, std::string>{1, "AC1009"});
  CHECK(after("$INSUNITS") == std::pair<int, std::string>{70, "4"});
  size_t sections = 0, ends = 0, polylines = 0, seqends = 0;
  std::map<std::string, size_t> layers;
  for (size_t i = 0; i < groups.size(); ++i) {
    if (groups[i] == std::pair<int, std::string>{0, "SECTION"}) ++sections;
    if (groups[i] == std::pair<int, std::string>{0, "ENDSEC"}) ++ends;
    if (groups[i] == std::pair<int, std::string>{0, "SEQEND"}) ++seqends;
    if (groups[i] == std::pair<int, std::string>{0, "POLYLINE"}) {
      ++polylines;
      ++layers[groups[i + 1].second];
    }
  }
  CHECK(sections == 3);
  CHECK(ends == 3);
  CHECK(polylines == seqends);
  CHECK(layers.size() == 3);
  CHECK(layers["MOUNTAIN"] >= 1);
  CHECK(layers["VALLEY"] >= 3);
  CHECK(layers["CUT"] >= 3);
  // Coordinates in mm from the card's lower-left corner.
  for (size_t i = 0; i < groups.size(); ++i) {
    if (groups[i].first == 10) CHECK((std::stod(groups[i].second) >= 0 && std::stod(groups[i].second) <= 60));
    if (groups[i].first == 20) CHECK((std::stod(groups[i].second) >= 0 && std::stod(groups[i].second) <= 80));
  }
}

TEST_CASE("GLB: header, chunks, accessors with bounds, two sides, poses", "[exports]") {
  const Plan plan = built(boxPlan());
  auto u32 = [](const std::vector<uint8_t>& b, size_t at) {
    return uint32_t(b[at]) | uint32_t(b[at + 1]) << 8 | uint32_t(b[at + 2]) << 16 | uint32_t(b[at + 3]) << 24;
  };
  for (double angle : {90.0, 45.0, 180.0, 0.0}) {
    INFO("angle " << angle);
    GltfOptions options;
    options.angleDeg = angle;
    auto glb = exportGlb(plan, options);
    REQUIRE(glb.isOk());
    const std::vector<uint8_t>& b = glb.value();
    REQUIRE(b.size() > 28);
    CHECK(u32(b, 0) == 0x46546C67);
    CHECK(u32(b, 4) == 2);
    CHECK(u32(b, 8) == b.size());
    const uint32_t jsonLength = u32(b, 12);
    CHECK(jsonLength % 4 == 0);
    CHECK(u32(b, 16) == 0x4E4F534A);
    const json gltf = json::parse(std::string(b.begin() + 20, b.begin() + 20 + jsonLength), nullptr, false);
    REQUIRE_FALSE(gltf.is_discarded());
    const size_t bin = 20 + jsonLength;
    const uint32_t binLength = u32(b, bin);
    CHECK(binLength % 4 == 0);
    CHECK(u32(b, bin + 4) == 0x004E4942);
    CHECK(bin + 8 + binLength == b.size());
    CHECK(gltf["buffers"][0]["byteLength"] == binLength);
    CHECK(gltf["asset"]["version"] == "2.0");
    CHECK(gltf["materials"].size() == 2);
    const json& primitives = gltf["meshes"][0]["primitives"];
    REQUIRE(primitives.size() == 2);
    for (size_t side = 0; side < 2; ++side) {
      const json& position = gltf["accessors"][primitives[side]["attributes"]["POSITION"].get<size_t>()];
      CHECK(position["min"].size() == 3);
      CHECK(position["max"].size() == 3);
      CHECK(primitives[side]["material"] == side);
      if (angle == 180) CHECK(position["max"][2].get<double>() == Approx(0).margin(1e-9));
      if (angle == 90) {
        CHECK(position["max"][1].get<double>() == Approx(0.04));
        CHECK(position["max"][2].get<double>() == Approx(0.04));
      }
    }
    for (const json& view : gltf["bufferViews"]) CHECK(view["byteOffset"].get<size_t>() % 4 == 0);
  }
  GltfOptions bad;
  bad.angleDeg = 190;
  CHECK(exportGlb(plan, bad).status().code() == ErrorCode::InvalidArgument);
}

TEST_CASE("exports refuse broken plans with InvalidArgument", "[exports]") {
  Plan plan = built(boxPlan());
  plan.widthMm = -1;
  CHECK(exportFold(plan).status().code() == ErrorCode::InvalidArgument);
  CHECK(exportPdf(plan).status().code() == ErrorCode::InvalidArgument);
  plan = built(boxPlan());
  plan.patches.clear();
  CHECK(exportPrintSvg(plan).status().code() == ErrorCode::InvalidArgument);
  CHECK(exportDxf(plan).status().code() == ErrorCode::InvalidArgument);
  CHECK(exportGlb(plan).status().code() == ErrorCode::InvalidArgument);
}

// report_json.h: the one serializer of the CLI's --report and the wasm report. A hand-made
// report with every change kind, a reason that JSON must escape and a non-finite number.
TEST_CASE("the design report's JSON holds every field, one spelling per change kind, texts escaped", "[exports][report]") {
  DesignReport r;
  r.stripCount = 7;
  r.holeCount = 2;
  r.strengthenedCells = 41;
  r.shortestFoldMm = std::nan("");
  r.cardPreset = "a4";
  using Kind = DesignChange::Kind;
  const std::vector<Kind> kinds{Kind::Dropped, Kind::Flattened, Kind::Leg, Kind::Beam, Kind::Fallback,
                                Kind::Hole, Kind::Strengthened, Kind::Sill, Kind::VStructure};
  for (Kind kind : kinds) r.changes.push_back({kind, 1, 2, int32_t(r.changes.size()), "say \"why\"\n\ttwice"});
  r.vCandidates.push_back({Kind::VStructure, 3, 4, 5, "no better by the score"});
  r.strength.push_back({3, 0.25, 0.5, true});
  ColourMap map;
  map.columns = 10, map.rows = 20, map.pitchMm = 0.1, map.modelPixels = 150;
  const Plan plan = built(boxPlan());
  auto text = designReportJson(r, plan, {&map, {true, false, false}, "too many pixels"});
  REQUIRE(text.isOk());
  const json doc = json::parse(text.value());
  CHECK(doc["stripCount"] == 7);
  CHECK(doc["holeCount"] == 2);
  CHECK(doc["strengthenedCells"] == 41);
  CHECK(doc["shortestFoldMm"].is_null());
  CHECK(doc["placement"]["cardPreset"] == "a4");
  CHECK(doc["placement"]["modelToCardMm"].is_array());
  CHECK(doc["colour"]["used"] == true);
  CHECK(doc["colour"]["modelPixels"] == 150);
  CHECK(doc["colour"]["warning"] == "too many pixels");
  std::set<std::string> names;
  for (size_t k = 0; k < kinds.size(); ++k) {
    const json& c = doc["changes"][k];
    CHECK(c["kind"] == changeKindName(kinds[k]));
    CHECK(c["segmentId"] == int(k));
    CHECK(c["reason"] == "say \"why\"\n\ttwice");
    names.insert(c["kind"].get<std::string>());
  }
  CHECK(names == std::set<std::string>{"dropped", "flattened", "leg", "beam", "fallback", "hole", "strengthened", "sill", "vStructure"});
  CHECK(doc["vCandidates"][0]["kind"] == "vStructure");
  CHECK(doc["strength"][0] == json{{"patchId", 3}, {"standingMaxMm", 0.25}, {"lyingMaxMm", 0.5}, {"weak", true}});
  CHECK(doc["card"] == json{{"widthMm", 60}, {"backHeightMm", 40}, {"floorDepthMm", 40}});
}
