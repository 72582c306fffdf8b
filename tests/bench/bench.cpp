// popcard_bench: times each pipeline stage on the given models, natively or as wasm under node,
// and prints one tab-separated row per (model, pitch, stage) with the median of several runs
// (the colour rows: pitch is the colour map's pixel; pdf-colour's cells column is its size in bytes).
// scripts/bench runs both builds and joins their tables. Not a test: it asserts nothing.
// With --compare FILE it also writes, per model and pitch, the fidelity metrics (fidelity.h) of
// Popcard's design and of the naive baseline (baseline.h) as TSV rows to FILE; with --placement
// FILE, per model, the card, the bound used, the silhouettes, contours and grade of the CLI's
// design before (a4, fitMargin 0.9) and after (the card picked for the model, the default fit).
//
// With --vfolds FILE it writes instead, per model (the slanted models of
// tests/support/slanted_models.h, then the files given) at the first pitch, the card of
// DesignOptions::vFolds Off against Auto: design time, v-structures kept and found, the
// fidelity metrics, cuts, and the surface difference on the slanted cells (model cells whose
// normal is more than the surface metric's 20 degrees from both V and H: no parallel patch
// shows them) for the card and for the v-stage's structures, were they all kept, and the
// exposed-hole area of the card and of those structures.
//
// usage: popcard_bench [--runs N] [--pitches P,P,...] [--large] [--compare FILE] [--placement FILE] [--vfolds FILE] MODEL.glb...
//   --large adds a generated model of over a million triangles (a bumpy sphere).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "popcard/baseline.h"
#include "popcard/checks.h"
#include "popcard/colour_map.h"
#include "popcard/design.h"
#include "popcard/exports.h"
#include "popcard/fidelity.h"
#include "popcard/maps.h"
#include "popcard/mesh.h"
#include "popcard/placement.h"
#include "popcard/segment.h"
#include "popcard/strength.h"
#include "support/slanted_models.h"
#include "design/vfold/vstage.h"

namespace {

using Clock = std::chrono::steady_clock;

double medianMs(int runs, const std::function<void()>& work) {
  std::vector<double> times;
  for (int run = 0; run < runs; ++run) {
    const auto start = Clock::now();
    work();
    times.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

// A unit sphere with a ripple, about 2 * rings * segments triangles, standing on y = 0.
popcard::Mesh bumpySphere(int rings, int segments) {
  std::vector<float> positions;
  std::vector<uint32_t> indices;
  const double pi = std::acos(-1.0);
  for (int r = 0; r <= rings; ++r) {
    const double theta = pi * r / rings;
    for (int s = 0; s < segments; ++s) {
      const double phi = 2 * pi * s / segments;
      const double radius = 0.05 * (1 + 0.05 * std::sin(12 * theta) * std::cos(9 * phi));
      positions.push_back(float(radius * std::sin(theta) * std::cos(phi)));
      positions.push_back(float(0.055 + radius * std::cos(theta)));
      positions.push_back(float(0.06 + radius * std::sin(theta) * std::sin(phi)));
    }
  }
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const uint32_t a = uint32_t(r * segments + s), b = uint32_t(r * segments + (s + 1) % segments);
      const uint32_t c = a + uint32_t(segments), d = b + uint32_t(segments);
      indices.insert(indices.end(), {a, c, b, b, c, d});
    }
  auto mesh = popcard::meshFromArrays(positions, indices);
  return mesh.isOk() ? std::move(mesh).value().mesh : popcard::Mesh{};
}

void row(const std::string& model, size_t triangles, double pitch, const char* stage, size_t cells,
         double ms) {
  std::printf("%s\t%zu\t%g\t%s\t%zu\t%.3f\n", model.c_str(), triangles, pitch, stage, cells, ms);
  std::fflush(stdout);
}

// One comparison row: which design, its plan size and its fidelity metrics.
void compareRow(std::FILE* out, const std::string& model, double pitch, const char* design,
                const popcard::Result<popcard::FidelityReport>& r) {
  if (!out) return;
  if (!r.isOk()) {
    std::fprintf(out, "%s\t%g\t%s\terror: %s\n", model.c_str(), pitch, design, r.status().message().c_str());
    return;
  }
  const popcard::FidelityReport& f = r.value();
  std::fprintf(out, "%s\t%g\t%s\t%zu\t%zu\t%zu\t%.2f\t%.2f\t%.3f\t%.2f\t%.2f\t%.3f\t%.3f\n", model.c_str(), pitch, design,
               f.cutCount, f.foldCount, f.patchCount, f.volumeDifferencePercent, f.surfaceDifferencePercent,
               f.meanDepthErrorMm, f.contourDifferenceFrontPercent, f.contourDifference45Percent,
               f.silhouetteAgreementFront, f.silhouetteAgreement45);
  std::fflush(out);
}

// One placement row per model and fit: designFromMesh at the default pitch, as the CLI designs
// it, "before" on the old default (the a4 card at fitMargin 0.9) and "after" (the card picked
// for the model, the default fit).
void placementRows(std::FILE* out, const std::string& name, const popcard::Mesh& mesh) {
  if (!out) return;
  for (const bool before : {true, false}) {
    popcard::DesignFromMeshOptions options;
    options.cardPreset = before ? "a4" : "auto";
    if (before) options.placement.fitMargin = 0.9;
    auto design = popcard::designFromMesh(mesh, popcard::Card{}, options);
    if (!design.isOk()) {
      std::fprintf(out, "%s\t%s\terror: %s\n", name.c_str(), before ? "before" : "after", design.status().message().c_str());
      continue;
    }
    const popcard::DesignReport& r = design.value().report;
    const popcard::FidelityReport& f = r.fidelity;
    std::fprintf(out, "%s\t%s\t%s%s\t%.1f\t%.3f\t%.3f\t%.1f\t%.1f\t%zu\t%s\t%.0f\t%s\n", name.c_str(),
                 before ? "before" : "after", r.cardPreset.c_str(), r.cardPresetAuto ? "*" : "", r.boundUsedPercent,
                 f.silhouetteAgreementFront, f.silhouetteAgreement45, f.contourDifferenceFrontPercent,
                 f.contourDifference45Percent, f.cutCount, popcard::gradeLevelName(r.grade.level), r.grade.score,
                 r.foldable && r.stable ? "yes" : "NO");
    std::fflush(out);
  }
}

void benchModel(const std::string& name, const std::vector<uint8_t>* bytes, popcard::Mesh mesh,
                const std::vector<double>& pitches, int runs, std::FILE* compare, std::FILE* placement) {
  if (bytes) {
    const double loadMs = medianMs(runs, [&] { (void)popcard::loadGltf(*bytes); });
    auto loaded = popcard::loadGltf(*bytes);
    if (!loaded.isOk()) {
      std::fprintf(stderr, "%s: %s\n", name.c_str(), loaded.status().message().c_str());
      return;
    }
    mesh = std::move(loaded).value().mesh;
    row(name, mesh.indices.size() / 3, 0, "load", 0, loadMs);
    placementRows(placement, name, mesh);
  }
  const size_t triangles = mesh.indices.size() / 3;
  const popcard::Card card;
  popcard::PlacedMesh placed;
  const double placeMs = medianMs(runs, [&] {
    auto result = popcard::placeOnCard(mesh, card);
    if (result.isOk()) placed = std::move(result).value();
  });
  row(name, triangles, 0, "place", 0, placeMs);
  // The colour map printed under the lines, at the print default (0.1 mm) and coarser; it runs
  // once per design, whatever the plan pitch. "colour-pdf" is the PDF export with it (deflate
  // or JPEG of the image included), less the line-only export, which the design pays anyway.
  for (double colourPitch : {0.1, 0.25}) {
    popcard::ColourMapOptions colourOptions;
    colourOptions.pitchMm = colourPitch;
    popcard::ColourMap colour;
    const double colourMs = medianMs(runs, [&] {
      auto result = popcard::renderColourMap(mesh, placed.modelToCardMm, card, colourOptions);
      if (result.isOk()) colour = std::move(result).value();
    });
    row(name, triangles, colourPitch, "colour", size_t(colour.columns) * size_t(colour.rows), colourMs);
  }
  for (double pitch : pitches) {
    popcard::MapOptions mapOptions;
    mapOptions.pitchMm = pitch;
    popcard::Maps45 maps;
    const double renderMs = medianMs(runs, [&] {
      auto result = popcard::render45(placed, card, mapOptions);
      if (result.isOk()) maps = std::move(result).value();
    });
    const size_t cells = size_t(maps.columns) * size_t(maps.rows);
    row(name, triangles, pitch, "render45", cells, renderMs);
    popcard::Segmentation segmentation;
    const double segmentMs = medianMs(runs, [&] {
      auto result = popcard::segment(maps);
      if (result.isOk()) segmentation = std::move(result).value();
    });
    row(name, triangles, pitch, "segment", cells, segmentMs);
    // designParallel needs whole-pitch back heights; other pitches get no design rows.
    popcard::Result<popcard::Design> design = popcard::Status(popcard::ErrorCode::Internal, "not run");
    const double designMs = medianMs(runs, [&] { design = popcard::designParallel(maps, segmentation, card); });
    if (!design.isOk()) {
      std::fprintf(stderr, "%s at %g mm: %s\n", name.c_str(), pitch, design.status().message().c_str());
      continue;
    }
    row(name, triangles, pitch, "design", cells, designMs);
    // The two constructions Auto fits twice each and keeps the best of, each alone, fitted once.
    for (const auto& [stage, construction] : {std::pair{"stairs", popcard::Construction::Staircase},
                                              std::pair{"boxes", popcard::Construction::Box}}) {
      popcard::DesignOptions one;
      one.construction = construction;
      row(name, triangles, pitch, stage, cells,
          medianMs(runs, [&] { (void)popcard::designParallel(maps, segmentation, card, one); }));
    }
    // Included in design already; timed alone because the page re-runs it for the heat map.
    const double strengthMs = medianMs(runs, [&] {
      (void)popcard::analyseStrength(design.value().plan, card.paper);
    });
    row(name, triangles, pitch, "strength", cells, strengthMs);
    // The checks of the designed card: the parallel rules the designer runs, and the general
    // layer (checks.h allowNonParallel: motion sampled at 23 angles, collisions, 3D rigidity
    // at 60/90/120 degrees) that popcard check runs on any other card.
    popcard::CheckOptions parallel;
    parallel.minHingeLengthMm = popcard::DesignOptions{}.minFoldLengthMm;
    popcard::CheckOptions any = parallel;
    any.allowNonParallel = true;
    const popcard::Plan& plan = design.value().plan;
    row(name, triangles, pitch, "checks", cells, medianMs(runs, [&] {
          (void)popcard::checkFoldability(plan, parallel);
          (void)popcard::checkStability(plan, parallel);
        }));
    row(name, triangles, pitch, "fold-any", cells, medianMs(runs, [&] { (void)popcard::checkFoldability(plan, any); }));
    row(name, triangles, pitch, "rigid-any", cells, medianMs(runs, [&] { (void)popcard::checkStability(plan, any); }));
    // Printing the colours: the PDF with the 0.1 mm colour map against the line-only PDF.
    auto colour = popcard::renderColourMap(mesh, placed.modelToCardMm, card);
    if (colour.isOk()) {
      popcard::PdfOptions withColour;
      withColour.colour = &colour.value();
      const double plainMs = medianMs(runs, [&] { (void)popcard::exportPdf(design.value().plan); });
      const double colourPdfMs = medianMs(runs, [&] { (void)popcard::exportPdf(design.value().plan, withColour); });
      const auto pdf = popcard::exportPdf(design.value().plan, withColour);
      row(name, triangles, pitch, "pdf-lines", 0, plainMs);
      // cells: the PDF's size in bytes
      row(name, triangles, pitch, "pdf-colour", pdf.isOk() ? pdf.value().size() : 0, colourPdfMs);
    }
    popcard::FidelityOptions fidelity;
    fidelity.pitchMm = pitch;  // as fine as the design
    popcard::Result<popcard::FidelityReport> ours = popcard::Status(popcard::ErrorCode::Internal, "not run");
    const double fidelityMs = medianMs(runs, [&] { ours = popcard::measureFidelity(design.value().plan, placed, card, fidelity); });
    row(name, triangles, pitch, "fidelity", cells, fidelityMs);
    popcard::Result<popcard::Plan> naive = popcard::Status(popcard::ErrorCode::Internal, "not run");
    const double baselineMs = medianMs(runs, [&] { naive = popcard::designBaseline(maps, card); });
    row(name, triangles, pitch, "baseline", cells, baselineMs);
    // "+sf": Auto kept the surface-first fit (DesignTuning::surfaceFirstMissCostMm); "+bar":
    // one of the cards fitted to beat the baseline (DesignTuning::beatBaselineStripGapMm).
    const popcard::DesignReport& kept = design.value().report;
    const popcard::DesignTuning defaults;
    const bool firstFit = kept.surfaceMissCostMm == defaults.surfaceMissCostMm && kept.frontWeight == defaults.frontWeight;
    const char* fit = kept.stripGapMm != defaults.stripGapMm ? "+bar" : firstFit ? "" : "+sf";
    const std::string label = std::string("pc-") + popcard::constructionName(kept.construction) + fit;
    compareRow(compare, name, pitch, label.c_str(), ours);
    compareRow(compare, name, pitch, "baseline",
               naive.isOk() ? popcard::measureFidelity(naive.value(), placed, card, fidelity)
                            : popcard::Result<popcard::FidelityReport>(naive.status()));
    // What the surface metric allows at best: the baseline and both constructions are such cards.
    if (compare) {
      const auto bound = popcard::bestStaircaseSurfacePercent(maps, card, fidelity);
      if (bound.isOk())
        std::fprintf(compare, "%s\t%g\tbound\tno card of per-column staircases has surface%% under %.2f\n", name.c_str(),
                     pitch, bound.value());
      else
        std::fprintf(compare, "%s\t%g\tbound\terror: %s\n", name.c_str(), pitch, bound.status().message().c_str());
    }
  }
}

}  // namespace

// Percent of the slanted cells of `maps` that the structures do not show: no structure paper
// within 1 mm of the model's depth there with a normal within 20 degrees of the model's
// (fidelity.h's surface tolerances). 0 when the model has no slanted cell.
double slantedSurfaceDifference(const popcard::Maps45& maps, const std::vector<popcard::detail::VStructure>& structures) {
  const popcard::FidelityOptions tolerances;
  const double cosAngle = std::cos(tolerances.surfaceNormalDeg * std::acos(-1.0) / 180);
  std::vector<popcard::detail::VView> views;
  for (const auto& v : structures) views.push_back(popcard::detail::viewVStructure(v, maps));
  size_t slanted = 0, shown = 0;
  for (size_t c = 0; c < maps.depthMm.size(); ++c) {
    if (maps.triangle[c] < 0) continue;
    const double nx = maps.normals[3 * c], ny = maps.normals[3 * c + 1], nz = maps.normals[3 * c + 2];
    if (std::max(std::fabs(ny), std::fabs(nz)) > cosAngle) continue;
    ++slanted;
    for (size_t k = 0; k < views.size(); ++k) {
      const int8_t patch = views[k].shownPatch[c];
      if (patch < 0 || std::fabs(views[k].shownDepthMm[c] - maps.depthMm[c]) > tolerances.surfaceToleranceMm) continue;
      const popcard::Point3 n = views[k].frames[size_t(patch)].printedNormal();
      if (n.x * nx + n.y * ny + n.z * nz >= cosAngle) {
        ++shown;
        break;
      }
    }
  }
  return slanted ? 100.0 * double(slanted - shown) / double(slanted) : 0;
}

void benchVFolds(const std::string& name, const popcard::Mesh& mesh, const popcard::PlacementOptions& placement,
                 double pitch, int runs, std::FILE* out) {
  const popcard::Card card;
  popcard::DesignFromMeshOptions options;
  options.placement = placement;
  options.maps.pitchMm = pitch;
  auto placed = popcard::placeOnCard(mesh, card, placement);
  if (!placed.isOk()) return;
  auto maps = popcard::render45(placed.value(), card, options.maps);
  if (!maps.isOk()) return;
  auto segments = popcard::segment(maps.value(), options.segment);
  if (!segments.isOk()) return;
  const popcard::detail::VStage stage =
      popcard::detail::findVStructures(maps.value(), segments.value(), card, popcard::detail::VStageSettings{});
  double holeIfV = 0;
  for (const auto& v : stage.structures) holeIfV += popcard::detail::viewVStructure(v, maps.value()).exposedHoleAreaMm2;
  for (const popcard::VFolds mode : {popcard::VFolds::Off, popcard::VFolds::Auto}) {
    options.design.vFolds = mode;
    popcard::Result<popcard::Design> design = popcard::Status(popcard::ErrorCode::Internal, "not run");
    const double ms = medianMs(runs, [&] { design = popcard::designFromMesh(mesh, card, options); });
    if (!design.isOk()) {
      std::fprintf(out, "%s\t%s\t%s\n", name.c_str(), popcard::vFoldsName(mode), design.status().message().c_str());
      continue;
    }
    const popcard::DesignReport& r = design.value().report;
    std::vector<popcard::detail::VStructure> kept;
    for (const auto& v : stage.structures)
      for (const popcard::DesignChange& ch : r.changes)
        if (ch.kind == popcard::DesignChange::Kind::VStructure && ch.xMinMm == v.reservedMinMm) kept.push_back(v);
    const popcard::FidelityReport& f = r.fidelity;
    std::fprintf(out, "%s\t%s\t%.1f\t%zu\t%zu\t%.2f\t%.2f\t%.2f\t%.2f\t%.2f\t%.2f\t%zu\t%.1f\t%.1f\n", name.c_str(),
                 popcard::vFoldsName(mode), ms, r.vStructureCount, stage.structures.size(), f.surfaceDifferencePercent,
                 slantedSurfaceDifference(maps.value(), kept), slantedSurfaceDifference(maps.value(), stage.structures),
                 f.volumeDifferencePercent, f.contourDifferenceFrontPercent, f.contourDifference45Percent, f.cutCount,
                 r.exposedHoleAreaMm2, holeIfV);
  }
}

int main(int argc, char** argv) {
  int runs = 5;
  bool large = false;
  std::vector<double> pitches{1, 0.5, 0.25};
  std::vector<std::string> files;
  std::FILE* compare = nullptr;
  std::FILE* placement = nullptr;
  std::FILE* vfolds = nullptr;
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    if (arg == "--runs" && k + 1 < argc) {
      runs = std::max(1, std::atoi(argv[++k]));
    } else if (arg == "--pitches" && k + 1 < argc) {
      pitches.clear();
      for (char* p = argv[++k]; *p;) {
        pitches.push_back(std::strtod(p, &p));
        if (*p == ',') ++p;
      }
    } else if (arg == "--compare" && k + 1 < argc) {
      compare = std::fopen(argv[++k], "w");
      if (!compare) {
        std::fprintf(stderr, "cannot write %s\n", argv[k]);
        return 1;
      }
      std::fprintf(compare, "model\tpitch_mm\tdesign\tcuts\tfolds\tpatches\tvolume_pct\tsurface_pct\tmean_ds_mm\tcontour_front_pct\tcontour_45_pct\tsilhouette_front\tsilhouette_45\n");
    } else if (arg == "--placement" && k + 1 < argc) {
      placement = std::fopen(argv[++k], "w");
      if (!placement) {
        std::fprintf(stderr, "cannot write %s\n", argv[k]);
        return 1;
      }
      std::fprintf(placement, "model\tfit\tcard\tbound_pct\tsilhouette_front\tsilhouette_45\tcontour_front_pct\tcontour_45_pct\tcuts\tgrade\tlikeness\tchecks\n");
    } else if (arg == "--vfolds" && k + 1 < argc) {
      vfolds = std::fopen(argv[++k], "w");
      if (!vfolds) {
        std::fprintf(stderr, "cannot write %s\n", argv[k]);
        return 1;
      }
    } else if (arg == "--large") {
      large = true;
    } else {
      files.push_back(arg);
    }
  }
  if (vfolds) {
    std::fprintf(vfolds, "model\tvfolds\tdesign_ms\tv_kept\tv_found\tsurface_pct\tslanted_surface_pct\t"
                         "slanted_if_v_pct\tvolume_pct\tcontour_front_pct\tcontour_45_pct\tcuts\texposed_hole_mm2\thole_if_v_mm2\n");
    for (const popcard::test::SlantedModel& model : popcard::test::slantedModels())
      benchVFolds(model.name, model.mesh, model.placement, pitches.front(), runs, vfolds);
    for (const auto& file : files) {
      std::ifstream in(file, std::ios::binary);
      const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      auto loaded = popcard::loadGltf(bytes);
      if (loaded.isOk()) benchVFolds(file.substr(file.find_last_of('/') + 1), loaded.value().mesh, {}, pitches.front(), runs, vfolds);
    }
    std::fclose(vfolds);
    return 0;
  }
  std::printf("model\ttriangles\tpitch_mm\tstage\tcells\tms\n");
  for (const auto& file : files) {
    std::ifstream in(file, std::ios::binary);
    const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string name = file.substr(file.find_last_of('/') + 1);
    benchModel(name, &bytes, {}, pitches, runs, compare, placement);
  }
  if (large) {
    const auto start = Clock::now();
    popcard::Mesh mesh = bumpySphere(750, 720);
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    row("bumpy-sphere", mesh.indices.size() / 3, 0, "generate", 0, ms);
    benchModel("bumpy-sphere", nullptr, std::move(mesh), pitches, std::max(1, runs / 2), compare, nullptr);
  }
  if (compare) std::fclose(compare);
  if (placement) std::fclose(placement);
  return 0;
}
