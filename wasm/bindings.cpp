// Embind declarations and the conversions between JS values and engine structs. No algorithm
// lives here (scripts/check-layering enforces a size budget): each binding converts its
// arguments, calls one engine function and converts the Result into {ok, value} or
// {ok: false, code, message} for the JS facade (index.mjs), which throws PopcardError.
#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <algorithm>
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "convert.h"
#include "option_table.h"
#include "poses.h"
#include "popcard/colour_map.h"
#include "popcard/maps.h"
#include "popcard/mesh.h"
#include "popcard/placement.h"
#include "popcard/segment.h"

namespace {

using emscripten::val;
using popcard::wasm::copyToJs;

val errorValue(const popcard::Status& status) {
  val out = val::object();
  out.set("ok", false);
  out.set("code", std::string(popcard::errorCodeName(status.code())));
  out.set("message", status.message());
  return out;
}

val okValue(const val& value) {
  val out = val::object();
  out.set("ok", true);
  out.set("value", value);
  return out;
}

// A failed allocation in a conversion or the engine (a huge typed array copied into the heap, a
// huge model) is an answer like any other error (TooLarge), never an exception thrown into JS.
template <typename Body>
val answer(const char* what, Body&& body) {
  auto out = popcard::guarded(what, [&]() -> popcard::Result<val> { return body(); });
  return out.isOk() ? out.value() : errorValue(out.status());
}

val statsValue(const popcard::LoadedMesh& loaded) {
  const auto& stats = loaded.stats;
  val out = val::object();
  out.set("triangleCount", double(stats.triangleCount));
  out.set("vertexCount", double(stats.vertexCount));
  out.set("partCount", double(stats.partCount));
  val boundsMin = val::array(), boundsMax = val::array();
  for (int axis = 0; axis < 3; ++axis) {
    boundsMin.call<void>("push", stats.boundsMin[size_t(axis)]);
    boundsMax.call<void>("push", stats.boundsMax[size_t(axis)]);
  }
  out.set("boundsMin", boundsMin);
  out.set("boundsMax", boundsMax);
  out.set("largestExtent", stats.largestExtent);
  out.set("degenerateTrianglesDropped", double(loaded.degenerateTrianglesDropped));
  val warnings = val::array();
  for (const auto& warning : loaded.warnings) warnings.call<void>("push", warning);
  out.set("warnings", warnings);
  return out;
}

val loadGltfStats(const val& bytes) {
  return answer("the model", [&] {
    const auto data = emscripten::convertJSArrayToNumberVector<uint8_t>(bytes);
    auto loaded = popcard::loadGltf(data);
    if (!loaded.isOk()) return errorValue(loaded.status());
    return okValue(statsValue(loaded.value()));
  });
}

val meshFromArraysStats(const val& positions, const val& indices) {
  return answer("the mesh", [&] {
    auto loaded = popcard::meshFromArrays(emscripten::convertJSArrayToNumberVector<float>(positions),
                                          emscripten::convertJSArrayToNumberVector<uint32_t>(indices));
    if (!loaded.isOk()) return errorValue(loaded.status());
    return okValue(statsValue(loaded.value()));
  });
}

const char* facingName(popcard::SurfaceFacing facing) {
  switch (facing) {
    case popcard::SurfaceFacing::Front: return "front";
    case popcard::SurfaceFacing::Up: return "up";
    case popcard::SurfaceFacing::Slanted: return "slanted";
  }
  return "?";
}

val segmentsValue(const popcard::Segmentation& segmentation) {
  val list = val::array();
  for (size_t k = 0; k < segmentation.segments.size(); ++k) {
    const auto& segment = segmentation.segments[k];
    val item = val::object();
    item.set("facing", std::string(facingName(segment.facing)));
    item.set("angleDeg", segment.angleDeg);
    item.set("cellCount", double(segment.cellCount));
    item.set("isBase", segment.isBase);
    list.set(k, item);
  }
  return list;
}

val analyseMesh(const popcard::Result<popcard::LoadedMesh>& loaded, const val& options);

// The 45-degree maps and segmentation of a model placed on the card (the page's debug view).
val analyseModel(const val& bytes, const val& options) {
  return answer("the analysis", [&] {
    return analyseMesh(popcard::loadGltf(emscripten::convertJSArrayToNumberVector<uint8_t>(bytes)), options);
  });
}

val analyseArrays(const val& positions, const val& indices, const val& options) {
  return answer("the analysis", [&] {
    return analyseMesh(popcard::meshFromArrays(emscripten::convertJSArrayToNumberVector<float>(positions),
                                               emscripten::convertJSArrayToNumberVector<uint32_t>(indices)),
                       options);
  });
}

val analyseMesh(const popcard::Result<popcard::LoadedMesh>& loaded, const val& options) {
  const popcard::Status checked = popcard::wasm::checkOptions(options, popcard::wasm::designOptionTable());
  if (!checked.isOk()) return errorValue(checked);
  if (!loaded.isOk()) return errorValue(loaded.status());
  popcard::DesignFromMeshOptions choice;
  const auto given = popcard::wasm::readCard(options, choice.cardPreset);
  if (!given.isOk()) return errorValue(given.status());
  choice.placement = popcard::wasm::readPlacement(options);
  const auto card = popcard::chooseCard(loaded.value().mesh, given.value(), choice);
  if (!card.isOk()) return errorValue(card.status());
  auto placed = popcard::placeOnCard(loaded.value().mesh, card.value().card, choice.placement);
  if (!placed.isOk()) return errorValue(placed.status());
  auto maps = popcard::render45(placed.value(), card.value().card, popcard::wasm::readMapOptions(options));
  if (!maps.isOk()) return errorValue(maps.status());
  auto segmentation = popcard::segment(maps.value());
  if (!segmentation.isOk()) return errorValue(segmentation.status());
  val out = val::object();
  out.set("stats", statsValue(loaded.value()));
  out.set("scale", placed.value().scale);
  out.set("columns", maps.value().columns);
  out.set("rows", maps.value().rows);
  out.set("pitchMm", maps.value().pitchMm);
  out.set("depthMm", copyToJs(maps.value().depthMm));
  out.set("segmentOfCell", copyToJs(segmentation.value().segmentOfCell));
  out.set("segments", segmentsValue(segmentation.value()));
  return okValue(out);
}

val bytesValue(const std::string& text) {
  return copyToJs(std::vector<uint8_t>(text.begin(), text.end()));
}

// options[name] when it is a boolean, else `fallback`.
bool flag(const val& options, const char* name, bool fallback) {
  if (options.isUndefined() || options.isNull()) return fallback;
  const val field = options[name];
  return field.typeOf().as<std::string>() == "boolean" ? field.as<bool>() : fallback;
}

popcard::Result<std::string> exportText(const popcard::Design& design, const popcard::ColourMap* colour,
                                        const std::string& format, const val& options) {
  const popcard::Plan& plan = design.plan;
  if (!flag(options, "colour", true)) colour = nullptr;
  std::string title;
  if (!options.isUndefined() && options["title"].typeOf().as<std::string>() == "string")
    title = options["title"].as<std::string>();
  const bool letter = !options.isUndefined() && options["page"].typeOf().as<std::string>() == "string" &&
                      options["page"].as<std::string>() == "letter";
  const popcard::PageSize page = letter ? popcard::PageSize::Letter : popcard::PageSize::A4;
  if (format == "svg") return popcard::exportPrintSvg(plan, {10, title, page, colour});
  if (format == "cut-svg") {
    popcard::CutSvgOptions cut;
    if (!options.isUndefined() && options["layout"].typeOf().as<std::string>() == "string" &&
        options["layout"].as<std::string>() == "page")
      cut.printPage = page, cut.printTitle = title;
    return popcard::exportCutSvg(plan, cut);
  }
  if (format == "dxf") return popcard::exportDxf(plan);
  if (format == "fold") {
    popcard::FoldOptions fold;
    fold.title = title;
    fold.modelToCardMm = design.report.modelToCardMm;
    const val cuts = options.isUndefined() ? val::undefined() : options["foldCuts"];
    if (!cuts.isUndefined()) {
      const bool named = cuts.typeOf().as<std::string>() == "string";
      const std::string name = named ? cuts.as<std::string>() : "";
      if (name == "split") fold.cuts = popcard::FoldCuts::Split;
      else if (name != "c")
        return popcard::Status(popcard::ErrorCode::InvalidArgument, "foldCuts must be 'c' or 'split'");
    }
    return popcard::exportFold(plan, fold);
  }
  if (format == "pdf") {
    popcard::PdfOptions pdf;
    pdf.title = title;
    pdf.page = page;
    pdf.colour = colour;
    pdf.registrationMarks = flag(options, "marks", false);
    return popcard::exportPdf(plan, pdf);
  }
  return popcard::Status(popcard::ErrorCode::InvalidArgument,
                         "unknown export format '" + format + "' (pdf, svg, cut-svg, dxf, fold, glb)");
}

// The share of a design run spent reading the model before the engine's own stages start.
constexpr double kLoadShare = 0.02;

// Calls the JS function onProgress(stage, fraction), if one was given; index.mjs wraps it so
// that it never throws into the engine.
class JsProgress {
 public:
  explicit JsProgress(const val& onProgress) : onProgress_(onProgress) {}
  bool wanted() const { return onProgress_.typeOf().as<std::string>() == "function"; }
  void loading() const {
    if (wanted()) onProgress_(std::string(popcard::designStageName(popcard::DesignStage::Load)), 0.0);
  }
  popcard::DesignProgress engineStages() const {
    if (!wanted()) return {};
    return [onProgress = onProgress_](std::string_view stage, double fraction) {
      onProgress(std::string(stage), kLoadShare + (1 - kLoadShare) * fraction);
    };
  }

 private:
  val onProgress_;
};

// Keeps the last design so that exports and re-posing need no second design run.
class Session {
 public:
  val design(const val& bytes, const val& options, const val& onProgress) {
    return answer("the design", [&] {
      const JsProgress progress(onProgress);
      progress.loading();
      auto loaded = popcard::loadGltf(emscripten::convertJSArrayToNumberVector<uint8_t>(bytes));
      if (!loaded.isOk()) return errorValue(loaded.status());
      return designMesh(loaded.value(), options, progress);
    });
  }

  val designArrays(const val& positions, const val& indices, const val& colours, const val& options,
                   const val& onProgress) {
    return answer("the design", [&] {
      const JsProgress progress(onProgress);
      progress.loading();
      auto loaded = popcard::meshFromArrays(emscripten::convertJSArrayToNumberVector<float>(positions),
                                            emscripten::convertJSArrayToNumberVector<uint32_t>(indices), {},
                                            emscripten::convertJSArrayToNumberVector<float>(colours));
      if (!loaded.isOk()) return errorValue(loaded.status());
      return designMesh(loaded.value(), options, progress);
    });
  }

  // Reads a FOLD file (with or without a folded frame) and decides it as `popcard check` does;
  // its plan then stands in for a design (exports, motion), with no report or strength.
  val openFold(const std::string& text, double stepDeg) {
    return answer("the FOLD file", [&] {
      auto plan = popcard::planFromFold(text);
      if (!plan.isOk()) return errorValue(plan.status());
      auto file = popcard::wasm::foldFileValue(plan.value(), stepDeg);
      if (!file.isOk()) return errorValue(file.status());
      colour_.reset();
      design_ = popcard::Design{std::move(plan).value(), {}, {}};
      fromFold_ = true;
      return okValue(file.value());
    });
  }

  // The last design's (or FOLD file's) per-patch poses every stepDeg (wasm/poses.h).
  val motion(double stepDeg) {
    return answer("the motion", [&] {
      if (!design_) return errorValue({popcard::ErrorCode::InvalidArgument, "nothing is designed yet"});
      auto motion = popcard::wasm::motionValue(design_->plan, stepDeg);
      return motion.isOk() ? okValue(motion.value()) : errorValue(motion.status());
    });
  }

  // The engine's poseAt on the last design at one angle, unsampled.
  val poseAt(double angleDeg) {
    return answer("the pose", [&] {
      if (!design_) return errorValue({popcard::ErrorCode::InvalidArgument, "nothing is designed yet"});
      auto pose = popcard::wasm::poseAtValue(design_->plan, angleDeg);
      return pose.isOk() ? okValue(pose.value()) : errorValue(pose.status());
    });
  }

  val exportFile(const std::string& format, const val& options) {
    return answer("the export", [&] {
      if (!design_) return errorValue({popcard::ErrorCode::InvalidArgument, "nothing is designed yet"});
      const popcard::Status checked = popcard::wasm::checkOptions(options, popcard::wasm::exportOptionTable());
      if (!checked.isOk()) return errorValue(checked);
      if (format == "glb") {
        popcard::GltfOptions gltf;
        if (!options.isUndefined()) popcard::wasm::readNumber(options, "angleDeg", gltf.angleDeg);
        if (colour_ && flag(options, "colour", true)) gltf.colour = &*colour_;
        auto glb = popcard::exportGlb(design_->plan, gltf);
        return glb.isOk() ? okValue(copyToJs(glb.value())) : errorValue(glb.status());
      }
      auto text = exportText(*design_, colour_ ? &*colour_ : nullptr, format, options);
      return text.isOk() ? okValue(bytesValue(text.value())) : errorValue(text.status());
    });
  }

  // The deflection fields of the last design on its card's paper (the report has the maxima
  // only); the designer's own analysis, not a second one.
  val strength() {
    if (!design_) return errorValue({popcard::ErrorCode::InvalidArgument, "nothing is designed yet"});
    if (fromFold_) return errorValue({popcard::ErrorCode::InvalidArgument, "a FOLD file has no strength analysis"});
    return okValue(popcard::wasm::strengthValue(design_->strength, paper_));
  }

  // The colour map printed on the last design, or null when it has none (the page's 3D card).
  val colourMap() {
    if (!design_) return errorValue({popcard::ErrorCode::InvalidArgument, "nothing is designed yet"});
    return okValue(colour_ ? popcard::wasm::colourMapValue(*colour_) : val::null());
  }

 private:
  val designMesh(const popcard::LoadedMesh& loaded, const val& options, const JsProgress& progress) {
    design_.reset();
    colour_.reset();
    const popcard::Status checked = popcard::wasm::checkOptions(options, popcard::wasm::designOptionTable());
    if (!checked.isOk()) return errorValue(checked);
    fromFold_ = false;
    std::string preset;
    const auto card = popcard::wasm::readCard(options, preset);
    if (!card.isOk()) return errorValue(card.status());
    auto designOptions = popcard::wasm::readDesignOptions(options);
    if (!designOptions.isOk()) return errorValue(designOptions.status());
    designOptions.value().cardPreset = preset;
    popcard::wasm::ColourUse use;
    const auto colourOptions = popcard::wasm::readColourOptions(options, use);
    if (!colourOptions.isOk()) return errorValue(colourOptions.status());
    designOptions.value().progress = progress.engineStages();
    auto design = popcard::designFromMesh(loaded.mesh, card.value(), designOptions.value());
    if (!design.isOk()) return errorValue(design.status());
    const popcard::ColourSources sources = popcard::colourSources(loaded.mesh);
    std::string colourWarning;
    if (use == popcard::wasm::ColourUse::On || (use == popcard::wasm::ColourUse::Auto && sources.any())) {
      auto colour = popcard::renderColourMap(loaded.mesh, placementMatrix(design.value().report), card.value(),
                                             colourOptions.value());
      // Asked for, a failure is the answer; by default the card is printed plain instead.
      if (!colour.isOk() && use == popcard::wasm::ColourUse::On) return errorValue(colour.status());
      if (colour.isOk()) colour_ = std::move(colour).value();
      else colourWarning = colour.status().message();
    }
    design_ = std::move(design).value();
    paper_ = card.value().paper;
    val out = val::object();
    out.set("stats", statsValue(loaded));
    auto report = popcard::wasm::reportValue(*design_, {colour_ ? &*colour_ : nullptr, sources, colourWarning});
    if (!report.isOk()) return errorValue(report.status());
    out.set("report", report.value());
    out.set("plan", popcard::wasm::planValue(design_->plan));
    return okValue(out);
  }

  static std::array<double, 16> placementMatrix(const popcard::DesignReport& report) {
    std::array<double, 16> matrix{};
    std::copy(report.modelToCardMm.begin(), report.modelToCardMm.end(), matrix.begin());
    return matrix;
  }

  std::optional<popcard::Design> design_;
  std::optional<popcard::ColourMap> colour_;
  popcard::Paper paper_;
  bool fromFold_ = false;  // design_ is a FOLD file's plan (openFold), not a design
};

}  // namespace

EMSCRIPTEN_BINDINGS(popcard) {
  emscripten::class_<Session>("Session")
      .constructor<>()
      .function("design", &Session::design)
      .function("designArrays", &Session::designArrays)
      .function("exportFile", &Session::exportFile)
      .function("strength", &Session::strength)
      .function("colourMap", &Session::colourMap)
      .function("openFold", &Session::openFold)
      .function("motion", &Session::motion)
      .function("poseAt", &Session::poseAt);
  emscripten::function("analyse", &analyseModel);
  emscripten::function("cardPresets", &popcard::wasm::cardPresetsValue);
  emscripten::function("analyseArrays", &analyseArrays);
  emscripten::function("loadGltf", &loadGltfStats);
  emscripten::function("meshFromArrays", &meshFromArraysStats);
}
