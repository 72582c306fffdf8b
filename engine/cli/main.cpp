// popcard: the command-line face of the engine. Each command is a function taking its
// arguments; exit status 0 on success, 1 for a negative verdict, 2 for bad input or usage.
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "popcard/card.h"
#include "popcard/checks.h"
#include "popcard/colour_map.h"
#include "popcard/design.h"
#include "popcard/exports.h"
#include "popcard/grade.h"
#include "popcard/mesh.h"
#include "popcard/plate.h"
#include "popcard/report_json.h"

namespace {

constexpr int kExitBadInput = 2;

const char* kUsage =
    "usage: popcard COMMAND [ARGS]\n"
    "\n"
    "commands:\n"
    "  info MODEL   print the size of a glTF/GLB model (triangles, vertices, bounds)\n"
    "  plate WxH    bend a rectangular paper patch under its own weight (plate equation)\n"
    "  check FOLD   read a FOLD crease pattern and check foldability and stability\n"
    "  export FOLD  write PDF, SVG, cutting SVG, DXF, FOLD or GLB files of a FOLD pattern\n"
    "  design MODEL design a pop-up card from a glTF/GLB model and write its files\n"
    "\n"
    "Run 'popcard COMMAND --help' for the options of a command.\n";

const char* kInfoUsage =
    "usage: popcard info MODEL\n"
    "\n"
    "Loads MODEL (.glb, or .gltf with embedded or sibling buffers) as the engine does and prints\n"
    "its triangle and vertex counts and bounds in metres. Exit status 2 if it cannot be read.\n";

popcard::Result<std::vector<uint8_t>> readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return popcard::Status(popcard::ErrorCode::MissingBuffer, "cannot open '" + path + "'");
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string folderOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

bool wantsHelp(const std::vector<std::string>& args) {
  for (const auto& arg : args)
    if (arg == "--help" || arg == "-h") return true;
  return false;
}

int printError(const popcard::Status& status) {
  std::fprintf(stderr, "popcard: error %s: %s\n", popcard::errorCodeName(status.code()),
               status.message().c_str());
  return kExitBadInput;
}

popcard::Result<popcard::LoadedMesh> loadModel(const std::string& path) {
  auto bytes = readFile(path);
  if (!bytes.isOk()) return bytes.status();
  popcard::LoadOptions options;
  const std::string folder = folderOf(path);
  options.resolveResource = [folder](const std::string& uri) {
    if (uri.find("..") != std::string::npos || (!uri.empty() && uri[0] == '/'))
      return popcard::Result<std::vector<uint8_t>>(popcard::Status(
          popcard::ErrorCode::MissingBuffer, "refusing to read '" + uri + "' outside the model folder"));
    return readFile(folder + uri);
  };
  return popcard::loadGltf(bytes.value(), options);
}

int runInfo(const std::vector<std::string>& args) {
  if (wantsHelp(args)) {
    std::fputs(kInfoUsage, stdout);
    return 0;
  }
  if (args.size() != 1) {
    std::fputs(kInfoUsage, stderr);
    return kExitBadInput;
  }
  auto loaded = loadModel(args[0]);
  if (!loaded.isOk()) return printError(loaded.status());
  const auto& stats = loaded.value().stats;
  std::printf("triangles %zu\n", stats.triangleCount);
  std::printf("vertices %zu\n", stats.vertexCount);
  std::printf("parts %zu\n", stats.partCount);
  std::printf("bounds_min_m %.6g %.6g %.6g\n", stats.boundsMin[0], stats.boundsMin[1],
              stats.boundsMin[2]);
  std::printf("bounds_max_m %.6g %.6g %.6g\n", stats.boundsMax[0], stats.boundsMax[1],
              stats.boundsMax[2]);
  std::printf("largest_extent_m %.6g\n", stats.largestExtent);
  std::printf("degenerate_dropped %zu\n", loaded.value().degenerateTrianglesDropped);
  for (const auto& warning : loaded.value().warnings)
    std::fprintf(stderr, "popcard: warning: %s\n", warning.c_str());
  return 0;
}

const char* kPlateUsage =
    "usage: popcard plate WIDTHxHEIGHT --fixed EDGES [--pitch MM] [--paper PRESET]\n"
    "                     [--gsm G] [--stiffness D] [--poisson NU]\n"
    "\n"
    "Bends a flat WIDTH x HEIGHT mm patch (x along the width, y along the height) under its own\n"
    "weight lying flat, by the Kirchhoff-Love plate equation, and prints the largest deflection\n"
    "in mm. EDGES: comma-separated sides held by a fold (clamped), any of left, right, top,\n"
    "bottom; the other sides are cuts (free). --pitch is the grid pitch in mm (default 2).\n"
    "--paper picks a card stock preset (default: the thesis' 250 g/m^2 card, D = 0.05 N*m,\n"
    "nu = 0.3); --gsm (g/m^2), --stiffness (D in N*m) and --poisson override it.\n"
    "Exit status 2 for bad input, or when nothing is fixed.\n";

bool parseNumber(const std::string& text, double& value) {
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return !text.empty() && end == text.c_str() + text.size() && std::isfinite(value);
}

int badPlateArgument(const std::string& message) {
  std::fprintf(stderr, "popcard plate: %s\n\n%s", message.c_str(), kPlateUsage);
  return kExitBadInput;
}

int runPlate(const std::vector<std::string>& args) {
  if (wantsHelp(args)) {
    std::fputs(kPlateUsage, stdout);
    return 0;
  }
  std::string size, fixed, preset;
  std::map<std::string, double> numbers;
  for (size_t k = 0; k < args.size(); ++k) {
    const std::string& arg = args[k];
    if (arg.rfind("--", 0) != 0) {
      if (!size.empty()) return badPlateArgument("unexpected argument '" + arg + "'");
      size = arg;
      continue;
    }
    if (k + 1 >= args.size()) return badPlateArgument(arg + " needs a value");
    const std::string& value = args[++k];
    if (arg == "--fixed") {
      fixed = value;
    } else if (arg == "--paper") {
      preset = value;
    } else if (arg == "--pitch" || arg == "--gsm" || arg == "--stiffness" || arg == "--poisson") {
      if (!parseNumber(value, numbers[arg]))
        return badPlateArgument(arg + " '" + value + "' is not a finite number");
    } else {
      return badPlateArgument("unknown option " + arg);
    }
  }
  const auto x = size.find('x');
  double widthMm = 0, heightMm = 0;
  if (x == std::string::npos || !parseNumber(size.substr(0, x), widthMm) ||
      !parseNumber(size.substr(x + 1), heightMm) || widthMm <= 0 || heightMm <= 0)
    return badPlateArgument("expected the size as WIDTHxHEIGHT in mm, e.g. 100x50, got '" + size + "'");
  std::map<std::string, popcard::PlateEdge> sides{{"left", popcard::PlateEdge::Free},
                                                  {"right", popcard::PlateEdge::Free},
                                                  {"top", popcard::PlateEdge::Free},
                                                  {"bottom", popcard::PlateEdge::Free}};
  for (size_t start = 0; !fixed.empty() && start <= fixed.size();) {
    const size_t comma = std::min(fixed.find(',', start), fixed.size());
    const std::string side = fixed.substr(start, comma - start);
    if (sides.count(side) == 0)
      return badPlateArgument("--fixed: '" + side + "' is not one of left, right, top, bottom");
    sides[side] = popcard::PlateEdge::Fixed;
    start = comma + 1;
  }
  popcard::Paper paper;
  if (!preset.empty()) {
    auto found = popcard::paperPreset(preset);
    if (!found.isOk()) return printError(found.status());
    paper = found.value();
  }
  if (numbers.count("--gsm")) paper.weightGsm = numbers["--gsm"];
  if (numbers.count("--stiffness")) paper.bendingStiffnessNm = numbers["--stiffness"];
  if (numbers.count("--poisson")) paper.poissonRatio = numbers["--poisson"];
  popcard::PlateOptions options = popcard::plateOptionsFor(paper);
  if (numbers.count("--pitch")) options.pitchMm = numbers["--pitch"];
  const auto load = popcard::selfWeightPressurePa(paper, 1.0);
  if (!load.isOk()) return printError(load.status());
  const auto plate = popcard::rectanglePlate(widthMm, heightMm, sides["left"], sides["right"],
                                             sides["bottom"], sides["top"]);
  const auto deflection = popcard::solvePlate(plate, load.value(), options);
  if (!deflection.isOk()) return printError(deflection.status());
  const auto& d = deflection.value();
  const size_t middle = size_t(d.rows / 2) * size_t(d.columns) + size_t(d.columns / 2);
  std::printf("max_deflection_mm %.6g\n", d.maxDeflectionMm);
  std::printf("max_at_mm %.6g %.6g\n", d.maxAtXMm, d.maxAtYMm);
  std::printf("centre_deflection_mm %.6g\n", d.deflectionMm[middle]);
  std::printf("load_pa %.6g\n", load.value());
  std::printf("grid_nodes %d %d\n", d.columns, d.rows);
  std::printf("relative_residual %.3g\n", d.relativeResidual);
  return 0;
}

const char* kCheckUsage =
    "usage: popcard check FILE.fold\n"
    "\n"
    "Reads a FOLD crease pattern, with its 90-degree folded form (as 'popcard export --fold' or\n"
    "'design --fold' write it) or without one (the engine then finds the standing card from the\n"
    "creases and their mountain/valley), and runs the foldability and stability checks: the\n"
    "parallel rules (V1-V5) for a card of V/H patches with folds along the central fold, the\n"
    "general ones for any other card (its motion sampled from 1 to 179 degrees: no lock, folds\n"
    "bending as assigned, no patch through another, inside the card; 3D rigidity). Prints the\n"
    "verdicts and every violation. Exit status 0 when foldable and stable, 1 when not, 2 when the\n"
    "file cannot be read.\n";

std::string textOf(const std::vector<uint8_t>& bytes) { return std::string(bytes.begin(), bytes.end()); }

popcard::Result<popcard::Plan> readFoldFile(const std::string& path) {
  auto bytes = readFile(path);
  if (!bytes.isOk()) return bytes.status();
  return popcard::planFromFold(textOf(bytes.value()));
}

void printChecks(const popcard::Plan& plan, const popcard::PlanVerdict& outcome) {
  std::printf("patches %zu\nfolds %zu\ncuts %zu\nholes %zu\n", plan.patches.size(), plan.folds.size(),
              plan.cuts.size(), plan.holes.size());
  std::printf("foldable %s\n", outcome.foldability.foldable() ? "yes" : "no");
  std::printf("violations %zu\n", outcome.foldability.violations.size());
  for (const auto& v : outcome.foldability.violations)
    std::printf("  %s: %s\n", popcard::violationKindName(v.kind), v.message.c_str());
  std::printf("stable %s\n", outcome.stability.stable ? "yes" : "no");
  std::printf("degrees_of_freedom %d\n", outcome.stability.degreesOfFreedom);
  std::printf("movable_patches");
  for (int32_t id : outcome.stability.movablePatches) std::printf(" %d", int(id));
  std::printf("\n");
}

int runCheck(const std::vector<std::string>& args) {
  if (wantsHelp(args)) {
    std::fputs(kCheckUsage, stdout);
    return 0;
  }
  if (args.size() != 1) {
    std::fputs(kCheckUsage, stderr);
    return kExitBadInput;
  }
  auto plan = readFoldFile(args[0]);
  if (!plan.isOk()) return printError(plan.status());
  auto outcome = popcard::checkPlan(plan.value());
  if (!outcome.isOk()) return printError(outcome.status());
  printChecks(plan.value(), outcome.value());
  return outcome.value().ok() ? 0 : 1;
}

// Output files and export options shared by 'export' and 'design'.
struct ExportRequest {
  std::map<std::string, std::string> files;  // option (--pdf, ...) -> path
  std::string title;  // the input's file name, printed on templates (as the web page does)
  popcard::PdfOptions pdf;
  popcard::GltfOptions gltf;
  popcard::FoldOptions fold;
  bool cutOnPrintPage = false;  // --cut-layout page: the cutting SVG on the print's sheet
  const popcard::ColourMap* colour = nullptr;  // printed under the PDF, print SVG and GLB
};

const char* kExportFileOptions[] = {"--pdf", "--svg", "--cut-svg", "--dxf", "--fold", "--gltf"};

// Parses one export option at args[k] (advancing k past its value); false if it is not one.
// Sets `error` for a bad value.
bool parseExportOption(const std::vector<std::string>& args, size_t& k, ExportRequest& request, std::string& error) {
  const std::string& arg = args[k];
  const bool isFile = std::find(std::begin(kExportFileOptions), std::end(kExportFileOptions), arg) != std::end(kExportFileOptions);
  if (!isFile && arg != "--page" && arg != "--angle" && arg != "--fold-cuts" && arg != "--marks" && arg != "--cut-layout")
    return false;
  if (k + 1 >= args.size()) {
    error = arg + " needs a value";
    return true;
  }
  const std::string& value = args[++k];
  if (isFile) {
    request.files[arg] = value;
  } else if (arg == "--page") {
    if (value == "a4") request.pdf.page = popcard::PageSize::A4;
    else if (value == "letter") request.pdf.page = popcard::PageSize::Letter;
    else error = "--page must be a4 or letter, got '" + value + "'";
  } else if (arg == "--marks") {
    if (value == "on" || value == "off") request.pdf.registrationMarks = value == "on";
    else error = "--marks must be on or off, got '" + value + "'";
  } else if (arg == "--cut-layout") {
    if (value == "card" || value == "page") request.cutOnPrintPage = value == "page";
    else error = "--cut-layout must be card or page, got '" + value + "'";
  } else if (arg == "--fold-cuts") {
    if (value == "c") request.fold.cuts = popcard::FoldCuts::Assigned;
    else if (value == "split") request.fold.cuts = popcard::FoldCuts::Split;
    else error = "--fold-cuts must be c or split, got '" + value + "'";
  } else if (!parseNumber(value, request.gltf.angleDeg)) {
    error = "--angle '" + value + "' is not a finite number";
  }
  return true;
}

popcard::Status writeFile(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
  if (!out) return popcard::Status(popcard::ErrorCode::InvalidArgument, "cannot write '" + path + "'");
  return popcard::Status::ok();
}

// Writes every requested file; the first failure is returned (files before it are written).
popcard::Status writeExports(const popcard::Plan& plan, const ExportRequest& request) {
  for (const auto& [option, path] : request.files) {
    popcard::Result<std::string> bytes = std::string();
    popcard::PdfOptions pdf = request.pdf;
    pdf.title = request.title;
    pdf.colour = request.colour;
    if (option == "--pdf") bytes = popcard::exportPdf(plan, pdf);
    if (option == "--svg") bytes = popcard::exportPrintSvg(plan, {10, request.title, request.pdf.page, request.colour});
    popcard::CutSvgOptions cut;
    if (request.cutOnPrintPage) cut.printPage = request.pdf.page, cut.printTitle = request.title;
    if (option == "--cut-svg") bytes = popcard::exportCutSvg(plan, cut);
    if (option == "--dxf") bytes = popcard::exportDxf(plan);
    popcard::FoldOptions fold = request.fold;
    fold.title = request.title;
    if (option == "--fold") bytes = popcard::exportFold(plan, fold);
    if (option == "--gltf") {
      popcard::GltfOptions gltf = request.gltf;
      gltf.colour = request.colour;
      auto glb = popcard::exportGlb(plan, gltf);
      if (!glb.isOk()) return glb.status();
      bytes = textOf(glb.value());
    }
    if (!bytes.isOk()) return bytes.status();
    const popcard::Status written = writeFile(path, bytes.value());
    if (!written.isOk()) return written;
  }
  return popcard::Status::ok();
}

const char* kExportUsage =
    "usage: popcard export FILE.fold [--pdf F] [--svg F] [--cut-svg F] [--dxf F] [--fold F]\n"
    "                      [--gltf F] [--page a4|letter] [--angle DEG] [--fold-cuts c|split]\n"
    "                      [--marks on|off] [--cut-layout card|page]\n"
    "\n"
    "Reads a FOLD crease pattern (see 'check') and writes the requested files: --pdf a printable\n"
    "template (--page a4, the default, or letter; --marks on adds print-then-cut registration\n"
    "marks at three corners), --svg the print SVG, --cut-svg the SVG for cutting machines (the\n"
    "card alone, or with --cut-layout page on the print's sheet, where the print has it), --dxf\n"
    "DXF R12 in mm, --fold FOLD 1.2 again (cuts as C edges, or with --fold-cuts split as pairs of\n"
    "B edges for tools that do not read C), --gltf a GLB of the card opened to --angle degrees\n"
    "(default 90). Exit status 2 for unreadable input or a failed export.\n";

int runExport(const std::vector<std::string>& args) {
  if (wantsHelp(args)) {
    std::fputs(kExportUsage, stdout);
    return 0;
  }
  std::string input, error;
  ExportRequest request;
  for (size_t k = 0; k < args.size() && error.empty(); ++k) {
    if (parseExportOption(args, k, request, error)) continue;
    if (args[k].rfind("--", 0) == 0 || !input.empty()) error = "unexpected argument '" + args[k] + "'";
    else input = args[k];
  }
  if (error.empty() && input.empty()) error = "no FOLD file given";
  if (!error.empty()) {
    std::fprintf(stderr, "popcard export: %s\n\n%s", error.c_str(), kExportUsage);
    return kExitBadInput;
  }
  auto plan = readFoldFile(input);
  if (!plan.isOk()) return printError(plan.status());
  request.title = input.substr(input.find_last_of('/') + 1);
  const popcard::Status written = writeExports(plan.value(), request);
  return written.isOk() ? 0 : printError(written);
}

const char* kDesignUsage =
    "usage: popcard design MODEL [--pdf F] [--svg F] [--cut-svg F] [--dxf F] [--fold F] [--gltf F]\n"
    "                      [--report F.json] [--yaw DEG] [--scale S] [--fit-margin M]\n"
    "                      [--card auto|PRESET] [--width-mm W] [--back-mm H] [--floor-mm D]\n"
    "                      [--paper PRESET] [--pitch MM] [--min-patch-mm W]\n"
    "                      [--weak correct|warn] [--construction auto|stairs|boxes] [--vfolds off|auto]\n"
    "                      [--angle DEG] [--page a4|letter] [--fold-cuts c|split]\n"
    "                      [--marks on|off] [--cut-layout card|page] [--colour auto|on|off]\n"
    "                      [--colour-pitch MM] [--background #RRGGBB] [--shading K]\n"
    "\n"
    "Turns a glTF/GLB model into a parallel OA pop-up card and writes the requested files (see\n"
    "'export'); --report writes the design report as JSON. The model is turned by --yaw degrees\n"
    "about the vertical and scaled by --scale model units to mm (default: fit the card, the\n"
    "model's height + depth or width at --fit-margin of what the closed card holds, 0.1..1,\n"
    "default 0.9). The card is a preset: --card a4 (A4 folded along its long side, 277 x 95 +\n"
    "95 mm), a4-short (190 x 138 + 138), a5 (190 x 64 + 64), a5-short (128 x 95 + 95), letter\n"
    "(257 x 97 + 97), letter-short (195 x 129 + 129), square (129 x 129 + 129) or small (150 x\n"
    "75 + 75); by default (--card auto) the one that prints on the --page sheet in which the\n"
    "model is largest. Or it is --width-mm along the central fold, --back-mm high and\n"
    "--floor-mm deep (277, 95 and 95 for those not given). Card stock --paper (default\n"
    "cardstock-250). --pitch is the plan grid in mm\n"
    "(default 0.5); --min-patch-mm the narrowest patch band (default 2). Patches that bend more\n"
    "than the weak threshold under their own weight get supports (--weak correct, default) or are\n"
    "only reported (--weak warn). Strips are staircases or boxes, or both are designed, each also\n"
    "fitted surface first, and the card closest to the model is kept (--construction auto,\n"
    "default). --vfolds auto (default) also tries v-structures (non-parallel folds) for slanted\n"
    "faces that meet the back and the floor, keeping each only when the card with it passes the\n"
    "checks and scores better; --vfolds off designs parallel folds only. Prints a summary, with the card's fidelity metrics\n"
    "against the model (percent,\n"
    "0 = exact; the silhouette agreements 0..1, 1 = the same outline), the card used and how\n"
    "much of the closed card's bound the model fills, and its grade: good, fair or poor (\"blank\"\n"
    "when nothing of the model pops up), a likeness score (0..100), the reasons and what to try.\n"
    "The model's colours (glTF base colour, PNG/JPEG textures, vertex colours) are printed under\n"
    "the lines of the PDF and print SVG and on the GLB's printed side: --colour auto (default)\n"
    "when the model has colour, on always (white where it has none), off never. --colour-pitch\n"
    "is the colour image's pixel in mm (default 0.1, 254 dpi), --background the sheet's colour\n"
    "where no model part shows (default #ffffff), --shading 0..1 bakes light from the model's\n"
    "normals into the colours (default 0). The cutting SVG and DXF stay lines only.\n"
    "Exit status 2 for bad input or a failed design or export.\n";

std::optional<std::array<uint8_t, 3>> parseHexColour(const std::string& text) {
  if (text.size() != 7 || text[0] != '#') return std::nullopt;
  std::array<uint8_t, 3> rgb{};
  for (size_t c = 0; c < 3; ++c) {
    const std::string pair = text.substr(1 + 2 * c, 2);
    if (!std::isxdigit(static_cast<unsigned char>(pair[0])) || !std::isxdigit(static_cast<unsigned char>(pair[1])))
      return std::nullopt;
    rgb[c] = uint8_t(std::strtoul(pair.c_str(), nullptr, 16));
  }
  return rgb;
}

// "grade fair (likeness 46): reason; reason" ("grade poor, blank (...)" for a blank card), then
// the tips, for the design summary.
void printGrade(const popcard::Grade& grade) {
  std::printf("grade %s%s (likeness %.0f)", popcard::gradeLevelName(grade.level), grade.blank ? ", blank" : "", grade.score);
  for (size_t i = 0; i < grade.reasons.size(); ++i) std::printf("%s%s", i ? "; " : ": ", grade.reasons[i].text.c_str());
  std::printf("\n");
  if (grade.tips.empty()) return;
  std::printf("tips");
  for (size_t i = 0; i < grade.tips.size(); ++i) std::printf("%s%s", i ? "; " : ": ", grade.tips[i].text.c_str());
  std::printf("\n");
}

int runDesign(const std::vector<std::string>& args) {
  if (wantsHelp(args)) {
    std::fputs(kDesignUsage, stdout);
    return 0;
  }
  std::string model, error, reportPath, paperName, weakMode, cardName, colourMode = "auto", background;
  std::optional<popcard::Construction> construction;
  std::optional<popcard::VFolds> vFolds;
  ExportRequest request;
  std::map<std::string, double> numbers;
  const std::vector<std::string> numeric{"--yaw",     "--scale",   "--fit-margin",   "--width-mm",     "--back-mm",
                                         "--floor-mm", "--pitch",  "--min-patch-mm", "--colour-pitch", "--shading"};
  for (size_t k = 0; k < args.size() && error.empty(); ++k) {
    const std::string& arg = args[k];
    if (parseExportOption(args, k, request, error)) continue;
    if (arg.rfind("--", 0) != 0) {
      if (!model.empty()) error = "unexpected argument '" + arg + "'";
      model = arg;
      continue;
    }
    const bool known = arg == "--report" || arg == "--paper" || arg == "--weak" || arg == "--construction" || arg == "--vfolds" ||
                       arg == "--colour" || arg == "--background" || arg == "--card" ||
                       std::find(numeric.begin(), numeric.end(), arg) != numeric.end();
    if (!known) error = "unknown option " + arg;
    else if (k + 1 >= args.size()) error = arg + " needs a value";
    else if (arg == "--report") reportPath = args[++k];
    else if (arg == "--card") cardName = args[++k];
    else if (arg == "--colour") {
      colourMode = args[++k];
      if (colourMode != "auto" && colourMode != "on" && colourMode != "off")
        error = "--colour must be auto, on or off, not '" + colourMode + "'";
    } else if (arg == "--background") {
      background = args[++k];
      if (!parseHexColour(background)) error = "--background must be #rrggbb, not '" + background + "'";
    }
    else if (arg == "--paper") paperName = args[++k];
    else if (arg == "--weak") {
      weakMode = args[++k];
      if (weakMode != "correct" && weakMode != "warn") error = "--weak must be correct or warn, not '" + weakMode + "'";
    } else if (arg == "--construction") {
      construction = popcard::constructionNamed(args[++k]);
      if (!construction) error = "--construction must be auto, stairs or boxes, not '" + args[k] + "'";
    } else if (arg == "--vfolds") {
      vFolds = popcard::vFoldsNamed(args[++k]);
      if (!vFolds) error = "--vfolds must be off or auto, not '" + args[k] + "'";
    }
    else if (!parseNumber(args[k + 1], numbers[arg])) error = arg + " '" + args[k + 1] + "' is not a finite number";
    else ++k;
  }
  if (error.empty() && model.empty()) error = "no model given";
  const bool dimensions = numbers.count("--width-mm") || numbers.count("--back-mm") || numbers.count("--floor-mm");
  if (error.empty() && dimensions && !cardName.empty())
    error = "give the card as --card or as --width-mm, --back-mm and --floor-mm, not both";
  if (error.empty() && !cardName.empty() && cardName != "auto" && !popcard::cardPreset(cardName).isOk())
    error = "--card: " + popcard::cardPreset(cardName).status().message();
  if (!error.empty()) {
    std::fprintf(stderr, "popcard design: %s\n\n%s", error.c_str(), kDesignUsage);
    return kExitBadInput;
  }
  popcard::Card card;
  if (!paperName.empty()) {
    auto paper = popcard::paperPreset(paperName);
    if (!paper.isOk()) return printError(paper.status());
    card.paper = paper.value();
  }
  if (numbers.count("--width-mm")) card.widthMm = numbers["--width-mm"];
  if (numbers.count("--back-mm")) card.backHeightMm = numbers["--back-mm"];
  if (numbers.count("--floor-mm")) card.floorDepthMm = numbers["--floor-mm"];
  popcard::DesignFromMeshOptions options;
  if (!dimensions) options.cardPreset = cardName.empty() ? popcard::kDefaultCardPreset : cardName;
  if (request.pdf.page == popcard::PageSize::Letter) options.sheetWidthMm = 215.9, options.sheetHeightMm = 279.4;
  if (numbers.count("--yaw")) options.placement.yawDeg = numbers["--yaw"];
  if (numbers.count("--scale")) options.placement.scale = numbers["--scale"];
  if (numbers.count("--fit-margin")) options.placement.fitMargin = numbers["--fit-margin"];
  if (numbers.count("--pitch")) options.maps.pitchMm = numbers["--pitch"];
  if (numbers.count("--min-patch-mm")) options.design.minPatchWidthMm = numbers["--min-patch-mm"];
  if (weakMode == "warn") options.design.weakPatches = popcard::WeakPatchMode::WarnOnly;
  if (construction) options.design.construction = *construction;
  popcard::ColourMapOptions colourOptions;
  if (numbers.count("--colour-pitch")) colourOptions.pitchMm = numbers["--colour-pitch"];
  if (numbers.count("--shading")) colourOptions.shading = numbers["--shading"];
  if (!background.empty()) colourOptions.backgroundRgb = *parseHexColour(background);
  if (vFolds) options.design.vFolds = *vFolds;
  auto loaded = loadModel(model);
  if (!loaded.isOk()) return printError(loaded.status());
  for (const auto& warning : loaded.value().warnings) std::fprintf(stderr, "popcard design: warning: %s\n", warning.c_str());
  auto design = popcard::designFromMesh(loaded.value().mesh, card, options);
  if (!design.isOk()) return printError(design.status());
  const popcard::DesignReport& report = design.value().report;
  std::printf("foldable %s\nstable %s\npatches %zu\nfolds %zu\ncuts %zu\nlegs %zu\nbeams %zu\nfallback_strips %zu\n",
              report.foldable ? "yes" : "no", report.stable ? "yes" : "no", report.patchCount, report.foldCount,
              report.cutCount, report.legCount, report.beamCount, report.fallbackStripCount);
  const popcard::FidelityReport& f = report.fidelity;
  std::printf("construction %s\nfidelity: volume %.1f %%, surface %.1f %%, contour front %.1f %%, contour 45 %.1f %%, "
              "mean depth error %.2f mm, silhouette front %.3f, silhouette 45 %.3f\n",
              popcard::constructionName(report.construction), f.volumeDifferencePercent, f.surfaceDifferencePercent,
              f.contourDifferenceFrontPercent, f.contourDifference45Percent, f.meanDepthErrorMm,
              f.silhouetteAgreementFront, f.silhouetteAgreement45);
  const popcard::Plan& sheet = design.value().plan;
  std::printf("card %s%s: %.1f x %.1f + %.1f mm, bound used %.1f %%\n",
              report.cardPreset.empty() ? "custom" : report.cardPreset.c_str(),
              report.cardPresetAuto ? " (picked for the model)" : "", sheet.widthMm, sheet.backHeightMm,
              sheet.floorDepthMm, report.boundUsedPercent);
  double worst = 0;
  for (const auto& p : report.strength) worst = std::max({worst, p.standingMaxMm, p.lyingMaxMm});
  std::printf("strength: worst %.2f mm, threshold %.2f mm, %zu weak (%zu before correction), %zu supports added\n",
              worst, report.weakThresholdMm, report.weakCount, report.weakBeforeCorrection, report.strengthenedCount);
  if (options.design.vFolds == popcard::VFolds::Auto)
    std::printf("v-structures %zu (exposed hole %.1f mm^2), %zu slanted regions not made v-structures (see --report)\n",
                report.vStructureCount, report.exposedHoleAreaMm2, report.vCandidates.size());
  printGrade(report.grade);
  if (report.weakCount > 0)
    std::fprintf(stderr, "popcard design: warning: %zu patches bend more than %.2f mm under their own weight\n",
                 report.weakCount, report.weakThresholdMm);
  const popcard::ColourSources sources = popcard::colourSources(loaded.value().mesh);
  std::optional<popcard::ColourMap> colour;
  if (colourMode == "on" || (colourMode == "auto" && sources.any())) {
    std::array<double, 16> placement{};
    std::copy(report.modelToCardMm.begin(), report.modelToCardMm.end(), placement.begin());
    auto map = popcard::renderColourMap(loaded.value().mesh, placement, card, colourOptions);
    // Asked for (--colour on), a failure stops; by default the card is printed plain instead.
    if (!map.isOk() && colourMode == "on") return printError(map.status());
    if (map.isOk()) {
      colour = std::move(map).value();
      request.colour = &*colour;
    } else {
      std::fprintf(stderr, "popcard design: warning: the colours are left off: %s\n", map.status().message().c_str());
    }
  }
  std::printf("colour %s", colour ? "yes" : "no");
  const char* separator = " (";
  for (const auto& [used, name] : {std::pair{sources.factor, "factor"}, std::pair{sources.texture, "texture"},
                                   std::pair{sources.vertexColours, "vertex colours"}})
    if (used) std::printf("%s%s", separator, name), separator = ", ";
  std::printf("%s\n", sources.any() ? ")" : "");
  if (!reportPath.empty()) {
    auto json = popcard::designReportJson(report, design.value().plan, {colour ? &*colour : nullptr, sources, {}});
    if (!json.isOk()) return printError(json.status());
    const popcard::Status written = writeFile(reportPath, json.value());
    if (!written.isOk()) return printError(written);
  }
  request.title = model.substr(model.find_last_of('/') + 1);
  request.fold.modelToCardMm = report.modelToCardMm;
  const popcard::Status written = writeExports(design.value().plan, request);
  return written.isOk() ? 0 : printError(written);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    std::fputs(kUsage, stderr);
    return kExitBadInput;
  }
  const std::string command = args[0];
  args.erase(args.begin());
  if (command == "--help" || command == "-h" || command == "help") {
    std::fputs(kUsage, stdout);
    return 0;
  }
  if (command == "info") return runInfo(args);
  if (command == "plate") return runPlate(args);
  if (command == "check") return runCheck(args);
  if (command == "export") return runExport(args);
  if (command == "design") return runDesign(args);
  std::fprintf(stderr, "popcard: unknown command '%s'\n\n%s", command.c_str(), kUsage);
  return kExitBadInput;
}
