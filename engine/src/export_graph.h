// The planar graph of a plan shared by every export (exports.h): one vertex per distinct plan
// point, every line split at every vertex on it, each stretch labelled once. Also the patch
// triangulation (FOLD faces, glTF triangles) and the maximal drawn paths per layer (SVG, PDF,
// DXF).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "popcard/exports.h"
#include "popcard/plan.h"
#include "popcard/status.h"

namespace popcard::detail {

/// Points closer than this are one vertex, and a vertex closer than this to an edge splits it,
/// mm: far below cutting precision, far above the rounding of snapped designer coordinates.
constexpr double kGraphToleranceMm = 1e-4;

/// Deduplicates points within kGraphToleranceMm through a hash grid of cells a few tolerances
/// wide, so that neighbours straddling a cell border are still found (3 x 3 cells are searched).
class VertexPool {
 public:
  size_t add(PlanPoint p) {
    const auto [cx, cu] = cellOf(p);
    for (int64_t dx = -1; dx <= 1; ++dx)
      for (int64_t du = -1; du <= 1; ++du) {
        const auto it = cells_.find({cx + dx, cu + du});
        if (it == cells_.end()) continue;
        for (size_t k : it->second)
          if (std::hypot(points_[k].x - p.x, points_[k].u - p.u) <= kGraphToleranceMm) return k;
      }
    cells_[{cx, cu}].push_back(points_.size());
    points_.push_back(p);
    return points_.size() - 1;
  }
  const std::vector<PlanPoint>& points() const { return points_; }

 private:
  static constexpr double kCell = 4 * kGraphToleranceMm;
  static std::pair<int64_t, int64_t> cellOf(PlanPoint p) {
    return {int64_t(std::floor(p.x / kCell)), int64_t(std::floor(p.u / kCell))};
  }
  std::map<std::pair<int64_t, int64_t>, std::vector<size_t>> cells_;
  std::vector<PlanPoint> points_;
};

enum class EdgeKind : uint8_t {
  Boundary,    ///< paper on one side: sheet or hole outline (FOLD "B")
  Cut,         ///< a cut between two pieces of paper ("C")
  Mountain,    ///< "M"
  Valley,      ///< "V"
  Unassigned,  ///< between two patches, neither fold nor cut ("U"; a broken plan)
  Flat,        ///< a triangulation diagonal inside one patch ("F")
};

struct GraphEdge {
  size_t a = 0, b = 0;  ///< vertex indices, a < b
  EdgeKind kind = EdgeKind::Boundary;
  bool onSheet = false;  ///< on the sheet outline (not a hole)
};

struct PlanGraph {
  std::vector<PlanPoint> vertices;
  std::vector<GraphEdge> edges;
  /// Per patch, in plan order: its rings as vertex indices, split at every vertex on them; the
  /// outer ring first (counter-clockwise), then the holes (clockwise).
  std::vector<std::vector<std::vector<size_t>>> patchRings;
};

/// The common input checks of exports.h: Ok or InvalidArgument naming the first problem.
Status validatePlanForExport(const Plan& plan);

/// The planar graph of a plan that passed validatePlanForExport. Proper crossings between lines
/// (which no valid plan has) are not split.
PlanGraph buildPlanGraph(const Plan& plan);

struct Triangle {
  std::array<size_t, 3> v{};  ///< counter-clockwise in plan coordinates
  size_t patch = 0;           ///< index into plan.patches
};

/// Counter-clockwise triangles covering every patch exactly, patches in plan order: each patch's
/// constrained Delaunay triangulation (its rings are the constraints; no vertex is left inside
/// an edge), with a vertex added inside the patch (appended to graph.vertices) at the middle of
/// a diagonal that leaves a triangle more than 4 times longer than wide, where that makes the
/// triangles around it clearly less thin. The rings keep their vertices, so a narrow strip keeps
/// its thin triangles. Appends a Flat edge per diagonal to graph.edges. Internal naming the
/// patch when its rings cannot be triangulated.
Result<std::vector<Triangle>> triangulatePatches(const Plan& plan, PlanGraph& graph);

/// A drawn line: maximal chain of graph edges of one layer.
struct LinePath {
  std::vector<PlanPoint> points;
  bool closed = false;  ///< the last point connects back to the first (not repeated)
};

struct PlanLines {
  std::vector<LinePath> innerCuts;  ///< hole outlines (closed) first, then the other cuts
  std::vector<LinePath> outline;    ///< the sheet outline
  std::vector<LinePath> mountains;
  std::vector<LinePath> valleys;
};

PlanLines planLines(const PlanGraph& graph);

/// The printed page content shared by the print SVG and the PDF, in mm with y up.
enum class Ink : uint8_t { Cut, Mountain, Valley, Guide };

struct Stroke {
  Ink ink = Ink::Cut;
  LinePath path;
};

struct Label {
  double xMm = 0, yMm = 0;  ///< start of the baseline
  double sizeMm = 3;        ///< font size (em height)
  std::string text;         ///< ASCII
  Ink ink = Ink::Cut;       ///< colour: Cut black, Guide grey (text printed on the card itself)
};

struct Drawing {
  std::vector<Stroke> strokes;
  std::vector<Label> labels;
};

/// Line style of the printed templates: stroke width and dash pattern (mm, empty = solid), and
/// the colour as RGB 0..1 (cut black, mountain red, valley blue: the origami convention that
/// Origami Simulator also reads).
struct InkStyle {
  double widthMm;
  std::vector<double> dashMm;
  double rgb[3];
};
const InkStyle& inkStyle(Ink ink);

/// Draws the card with plan point (0, 0) at (originX, originY): cuts, folds, the outline last,
/// and central-fold ticks of up to tickMm outside both card ends (none when tickMm <= 0).
void drawCard(Drawing& drawing, const PlanLines& lines, const Plan& plan, double originX, double originY, double tickMm);

/// Estimated width of Helvetica text, mm: per-character classes that never undershoot the
/// font's widths by much, so that placed text keeps clear of the card's lines.
double textWidthMm(const std::string& text, double sizeMm);

/// A sheet of paper, mm, and its name for messages.
struct Paper {
  double widthMm = 0, heightMm = 0;
  const char* name = "";
  bool landscape = false;
};
Paper paperOf(PageSize size, bool landscape);

/// Page 1 of a printed template: the card centred in the printable area (paper minus margins),
/// portrait or landscape, and around it the notes, each placed in the printable area where it
/// keeps 2 mm from every line: BACK / FLOOR labels beside their halves, the title, the 25 mm
/// check square with the print-at-100 % note, the legend, then the numbered steps (with
/// diagrams). Off the card first; where the paper around the card is too small, the labels,
/// title, square and legend go on the card's back or floor paper away from the model, in the
/// guides colour, but the steps never do (they are read before the card is made, and would
/// stay printed inside it): a sheet without them is not complete.
struct Sheet {
  Paper paper;
  Drawing drawing;
  double cardOriginXMm = 0, cardOriginYMm = 0;  ///< where plan point (0, 0) lies on the paper
  bool complete = false;  ///< every note found a place
};

/// The sheet in the first orientation, portrait before landscape, where the card fits and every
/// note is placed, else the first where the card fits. TooLarge naming the card's size and the
/// printable area when it fits neither.
Result<Sheet> layoutSheet(const Plan& plan, PageSize size, double marginMm, const std::string& title);

/// The widest notes column, mm.
constexpr double kColumnMm = 165;

/// The whole notes block as a column at most widthMm wide with its top-left corner at
/// (left, top), for a page of its own.
void drawNotes(Drawing& drawing, double left, double top, double widthMm, const std::string& title);

/// "12.345" with up to 4 decimals and no trailing zeros: coordinates in text formats.
std::string formatMm(double v);

}  // namespace popcard::detail
