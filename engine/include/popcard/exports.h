// File exports of a plan (spec 3.11) and the FOLD reader: one implementation for the CLI and the
// browser. Every function is pure, (const Plan&, const Options&) -> Result<bytes>, and never
// throws.
//
// All exports draw the same lines, derived from one planar graph of the plan: every patch, hole,
// sheet, fold and cut edge is split at every plan vertex lying on it, so each stretch of line
// appears exactly once (no stacked duplicates for cutting machines). A stretch is
//   - a cut when paper lies on both sides and it is on a plan cut and not on a fold,
//   - a mountain or valley fold when it is on a plan fold with paper on both sides,
//   - the sheet outline or a hole outline when paper lies on one side only (both are cut out).
// A stretch between two patches that is neither fold nor cut (a plan checkFoldability reports
// as MissingCut) is written to FOLD as "U" and drawn in no other file.
//
// Common bad input, for every function: InvalidArgument when the card dimensions are not finite
// and positive, the sheet ring has fewer than 3 points, there are no patches, or a coordinate is
// not finite. Options out of their documented range are InvalidArgument naming the option.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "popcard/plan.h"
#include "popcard/status.h"

namespace popcard {

/// FOLD 1.2 (edemaine/fold spec) crease pattern plus the folded form at 90 degrees.
/// How a FOLD file writes the plan's cuts.
enum class FoldCuts : uint8_t {
  /// One "C" edge per cut stretch between the crease-pattern vertices it joins (FOLD 1.2 cuts).
  Assigned,
  /// Cuts already split, for consumers that do not handle "C": each cut stretch is two "B"
  /// edges, and every crease-pattern vertex on a cut is one vertex per side of the cut (the
  /// copies share their coordinates), as in the folded form.
  Split,
};

struct FoldOptions {
  std::string creator = "popcard";  ///< file_creator
  std::string title;                ///< file_title (the model's name); omitted when empty
  FoldCuts cuts = FoldCuts::Assigned;  ///< default Assigned
  /// The model-to-card placement, written as "popcard:modelToCardMm" (16 numbers, column-major
  /// 4 x 4 as in glTF: model scene coordinates to card mm at 90 degrees); omitted when empty.
  /// Must be empty or 16 finite numbers.
  std::vector<double> modelToCardMm;
};

/// The plan as a FOLD 1.2 file, UTF-8 JSON. Frame 0 (frame_classes ["creasePattern"],
/// frame_unit "mm") holds vertices_coords [x, y] in plan mm: x along the central fold
/// (0..widthMm), y = u across it (back half y > 0, floor half y < 0, central fold y = 0).
/// edges_assignment: B sheet and hole outlines, C cuts, M/V folds as seen from the printed side
/// with the card open, F edges that only split a patch into faces, U see above;
/// edges_foldAngle: the fold angle of the card at 90 degrees (FOLD sign convention: valley
/// positive), exactly +90 valley and -90 mountain on a parallel plan (every patch on a V/H plane,
/// every fold along x), from the two patch frames otherwise (v-folds spec 7: 109.4712 on the side
/// folds of the classic v); 0 for other edges.
/// faces_vertices: counter-clockwise triangles tiling each patch (so no face has a hole and every
/// consumer, e.g. Origami Simulator, can mesh them). file_frames[0] (frame_classes
/// ["foldedForm"], frame_parent 0, frame_inherit false) is the card at 90 degrees in mm of the
/// card frame (plan.h): its faces_vertices list the same triangles corner by corner, but a
/// crease-pattern vertex on a cut becomes one folded vertex per side of the cut (cut paper
/// separates), so it has its own vertices_coords [x, y, z], edges (C edges become B) and faces.
/// With FoldCuts::Split frame 0 has those vertices too, so both frames share every index.
/// The triangles are each patch's constrained Delaunay triangulation (the largest smallest angle
/// any triangulation of its vertices has), with a vertex added inside a patch where that makes a
/// triangle more than 4 times longer than wide clearly less thin: bar-and-hinge solvers such as
/// Origami Simulator's stiffen as 1 / width. Frame 0 also has vertices_vertices (the neighbours of each vertex,
/// counter-clockwise from the +x direction) and vertices_edges (the edges to them, in the same
/// order), which consumers need to split cuts.
/// Where a misplaced fold makes two hinged patches disagree, the first patch in plan order wins.
/// Errors: the common ones; InvalidArgument when modelToCardMm is neither empty nor 16 finite
/// numbers; Internal if a patch polygon cannot be triangulated (self-crossing).
Result<std::string> exportFold(const Plan& plan, const FoldOptions& options = {});

/// Reads a FOLD file back into a Plan that checkFoldability and checkStability can judge.
/// Faces joined by F or J edges (or by a shared side with no edge) form one patch; its plane
/// frame is the affine map from its frame-0 coordinates to the coordinates of the first frame in
/// file_frames whose frame_classes contain "foldedForm": corner by corner of its
/// faces_vertices when it has them (same face count and sizes), else vertex by vertex. A file
/// without a folded form (a crease pattern from another origami tool) gets the frames
/// placeCreasePattern (motion.h) finds from its geometry and mountain/valley alone (v-folds spec
/// 2.7, 3.8); UnsupportedFeature (message from placeCreasePattern) when only a folded form could
/// say where a patch stands. The
/// patch with the largest
/// area touching the top sheet edge is the Back, the one touching the bottom edge the Floor;
/// the others are Structure; ids are 0 (Back), 1 (Floor), then 2.. in order of first face.
/// Folds are the maximal straight runs of M/V edges between the same two patches; cuts the
/// maximal straight runs of C edges and of B edges off the sheet rectangle (hole outlines); the
/// sheet is the bounding rectangle of all vertices; holes are what no face covers inside it.
/// Frame-0 vertices at the same point (within 1e-4 mm) are one vertex, and a "B" edge with paper
/// on both sides is a cut, so a file whose cuts are split (FoldCuts::Split) reads as the same
/// plan as one with "C" edges.
/// frame_unit mm (default), cm, m, in or pt is converted to mm.
/// Errors: ParseError with a message naming the key, index or problem for text that is not
/// JSON, a missing or mistyped required key (vertices_coords, edges_vertices, edges_assignment,
/// faces_vertices), an index out of range, a non-finite coordinate, an
/// unknown assignment or unit, a face with fewer than 3 vertices or no area, a patch that is
/// not one connected region, or a sheet whose x does not start at 0 or y does not span 0.
Result<Plan> planFromFold(const std::string& json);

enum class PageSize : uint8_t {
  A4,      ///< 210 x 297 mm (595.28 x 841.89 pt)
  Letter,  ///< 8.5 x 11 in (612 x 792 pt)
};

/// Print SVG: the card at 1:1 for a home printer, on one sheet of paper.
struct PrintSvgOptions {
  double marginMm = 10;          ///< printable-area margin on every side, 5..50 (as PdfOptions)
  std::string title;             ///< printed above the notes; omitted when empty
  PageSize page = PageSize::A4;  ///< the paper the SVG is a sheet of
};

/// An SVG document whose width/height are the paper's in mm, portrait or landscape as the PDF
/// chooses, with a matching viewBox (1 user unit = 1 mm): page 1 of exportPdf's layout, i.e. the
/// card centred in the printable area and on the same sheet the BACK / FLOOR labels, title,
/// 25 mm check square and legend, off the card where there is room, else on the card's empty
/// back and floor paper in the guides colour; then the step-by-step instructions with diagrams
/// when all of them fit off the card (never on it: they would stay printed inside the card), else
/// none (the PDF then gives them a page of their own).
/// Layers (<g> with id and inkscape:label, inkscape:groupmode="layer"): "cut" (solid black: cuts,
/// hole outlines and the card outline), "mountain" (red dash-dot), "valley" (blue dashed),
/// "guides" (central-fold ticks outside the card, the check square, diagrams and all text).
/// Same errors as exportPdf (TooLarge when the card does not fit the printable area either way,
/// naming both sizes; InvalidArgument for marginMm outside [5, 50]), without the ASCII rule:
/// the title is XML-escaped.
Result<std::string> exportPrintSvg(const Plan& plan, const PrintSvgOptions& options = {});

/// SVG for cutting machines and lasers (Cricut, Silhouette Designer, Glowforge, LightBurn).
struct CutSvgOptions {
  double marginMm = 5;             ///< blank border so hairlines stay inside the viewBox, 0..100
  std::string cutColor = "#ff0000";   ///< exact stroke colour of the cut layer, "#rrggbb"
  std::string scoreColor = "#0000ff"; ///< exact stroke colour of both score layers, "#rrggbb"
  double strokeMm = 0.1;           ///< hairline stroke width, mm, (0, 1]
};

/// Strokes only (fill none, no dashes, no text), width/height in mm with a matching viewBox,
/// every path inside it. File order: layers "score-valley", "score-mountain" (scored before the
/// sheet is cut loose), then "cut": hole outlines first, then the other inner cuts, the card
/// outline last, because not every machine sorts inner contours first.
/// The common errors; InvalidArgument for marginMm or strokeMm out of range, a colour that is
/// not "#rrggbb" or equal cut and score colours (the machine would merge the operations).
Result<std::string> exportCutSvg(const Plan& plan, const CutSvgOptions& options = {});

struct PdfOptions {
  PageSize page = PageSize::A4;
  double marginMm = 10;  ///< printable-area margin on every side, 5..50
  std::string title;     ///< printed above the notes and stored as /Title; ASCII, may be empty
};

/// A vector PDF 1.4 printed at 100 %: page 1 is the print SVG's sheet (exportPrintSvg: the card
/// centred, BACK / FLOOR labels, title, 25 mm check square, "print at 100 % / actual size",
/// legend and, where they fit off the card, the steps: score, cut, fold, pop up, close). When a
/// note finds no place on it (the default 277 x 190 mm card leaves no room for the steps on A4)
/// a second page holds all the notes (with its own check square).
/// /ViewerPreferences << /PrintScaling /None >>.
/// Errors: the common ones; TooLarge when the card does not fit the printable area in either
/// orientation (message gives both sizes); InvalidArgument for a title with non-ASCII bytes.
Result<std::string> exportPdf(const Plan& plan, const PdfOptions& options = {});

/// DXF R12 (AC1009) ASCII in mm ($INSUNITS 4), for Silhouette Basic, CAD and lasers.
struct DxfOptions {};

/// Layers CUT (ACI 7, continuous: cuts, hole and card outlines), MOUNTAIN (ACI 1 red, DASHDOT)
/// and VALLEY (ACI 5 blue, DASHED); each maximal chain of lines is one POLYLINE (closed for
/// outlines), coordinates x = plan x, y = plan u + floorDepthMm (so the card starts at 0, 0).
/// Errors: the common ones.
Result<std::string> exportDxf(const Plan& plan, const DxfOptions& options = {});

/// Binary glTF 2.0 of the standing card.
struct GltfOptions {
  double angleDeg = 90;                     ///< opening angle, 0 (closed) .. 180 (flat)
  double frontRgb[3] = {0.96, 0.95, 0.92};  ///< printed side base colour, linear RGB, 0..1
  double backRgb[3] = {0.80, 0.72, 0.60};   ///< back side base colour, linear RGB, 0..1
};

/// A GLB (glTF 2.0, metres, +y up, +z towards the viewer: the card frame scaled by 1/1000) of
/// every patch at opening angle angleDeg through poseAt (motion.h, any plan): one mesh with two primitives, the
/// printed side (material "front", counter-clockwise towards the printed normal) and the back
/// side (material "back", opposite winding and normals), so both sides render with back-face
/// culling. Errors: the common ones; InvalidArgument for an angle outside [0, 180] or a colour
/// channel outside [0, 1]; SolveFailed when the plan has no configuration at that angle (poseAt);
/// Internal as exportFold.
Result<std::vector<uint8_t>> exportGlb(const Plan& plan, const GltfOptions& options = {});

}  // namespace popcard
