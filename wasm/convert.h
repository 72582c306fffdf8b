// Conversions between JS values and engine structs for the Embind layer. Options objects are
// read field by field: a missing field keeps the engine default, so JS passes only what it sets.
#pragma once

#include <emscripten/val.h>

#include <cctype>
#include <optional>
#include <string>
#include <vector>

#include "popcard/card.h"
#include "popcard/colour_map.h"
#include "popcard/maps.h"
#include "popcard/placement.h"
#include "popcard/segment.h"

namespace popcard::wasm {

using emscripten::val;

/// Sets `target` from `object[name]` when that field is a number.
inline void readNumber(const val& object, const char* name, double& target) {
  if (object.isUndefined() || object.isNull()) return;
  const val field = object[name];
  if (field.typeOf().as<std::string>() == "number") target = field.as<double>();
}

inline val section(const val& options, const char* name) {
  if (options.isUndefined() || options.isNull()) return val::undefined();
  return options[name];
}

/// The card as options.card gives it: a preset name or 'auto' (the string itself, or
/// card.preset), or its size (widthMm, backHeightMm, floorDepthMm; a missing one keeps the
/// default card's); and, from card.paper, its paper preset (paperPresets(); default the thesis'
/// 250 g/m^2 card). Without a size or a preset, kDefaultCardPreset ('a4'). `preset` receives what
/// DesignFromMeshOptions::cardPreset takes: empty for a card given by its size. InvalidArgument
/// for a paper that is not a preset name, an unknown card preset, or a preset with a size.
inline Result<Card> readCard(const val& options, std::string& preset) {
  Card card;
  const val c = section(options, "card");
  preset = kDefaultCardPreset;
  if (c.typeOf().as<std::string>() == "string") {
    preset = c.as<std::string>();
  } else if (!c.isUndefined() && !c.isNull()) {
    const bool sized = !c["widthMm"].isUndefined() || !c["backHeightMm"].isUndefined() || !c["floorDepthMm"].isUndefined();
    if (!c["preset"].isUndefined()) {
      if (c["preset"].typeOf().as<std::string>() != "string")
        return Status(ErrorCode::InvalidArgument, "options.card.preset must be 'auto' or a card preset name such as 'a4'");
      if (sized)
        return Status(ErrorCode::InvalidArgument,
                      "options.card: give a preset or widthMm, backHeightMm and floorDepthMm, not both");
      preset = c["preset"].as<std::string>();
    } else if (sized) {
      preset.clear();
    }
  }
  if (!preset.empty() && preset != "auto") {
    auto known = cardPreset(preset);
    if (!known.isOk()) return Status(ErrorCode::InvalidArgument, "options.card: " + known.status().message());
  }
  if (c.typeOf().as<std::string>() == "string") return card;
  readNumber(c, "widthMm", card.widthMm);
  readNumber(c, "backHeightMm", card.backHeightMm);
  readNumber(c, "floorDepthMm", card.floorDepthMm);
  if (c.isUndefined() || c.isNull() || c["paper"].isUndefined()) return card;
  if (c["paper"].typeOf().as<std::string>() != "string")
    return Status(ErrorCode::InvalidArgument, "options.card.paper must be a paper preset name such as \"cardstock-250\"");
  auto paper = paperPreset(c["paper"].as<std::string>());
  if (!paper.isOk()) return paper.status();
  card.paper = paper.value();
  return card;
}

inline PlacementOptions readPlacement(const val& options) {
  PlacementOptions placement;
  const val p = section(options, "placement");
  readNumber(p, "yawDeg", placement.yawDeg);
  readNumber(p, "tiltDeg", placement.tiltDeg);
  readNumber(p, "scale", placement.scale);
  readNumber(p, "fitMargin", placement.fitMargin);
  return placement;
}

inline MapOptions readMapOptions(const val& options) {
  MapOptions maps;
  readNumber(section(options, "maps"), "pitchMm", maps.pitchMm);
  return maps;
}

/// When to print the model's colours: options.colour.use 'auto' (default: when the model has
/// colour), true or false.
enum class ColourUse : uint8_t { Auto, On, Off };

/// options.colour: {use, pitchMm, shading, background: '#rrggbb'}; InvalidArgument naming the
/// field for a wrong type or a background that is not #rrggbb.
inline Result<ColourMapOptions> readColourOptions(const val& options, ColourUse& use) {
  ColourMapOptions out;
  use = ColourUse::Auto;
  const val c = section(options, "colour");
  if (c.isUndefined() || c.isNull()) return out;
  readNumber(c, "pitchMm", out.pitchMm);
  readNumber(c, "shading", out.shading);
  const val u = c["use"];
  if (u.typeOf().as<std::string>() == "boolean") use = u.as<bool>() ? ColourUse::On : ColourUse::Off;
  else if (!u.isUndefined() && !(u.typeOf().as<std::string>() == "string" && u.as<std::string>() == "auto"))
    return Status(ErrorCode::InvalidArgument, "options.colour.use must be 'auto', true or false");
  const val b = c["background"];
  if (b.isUndefined()) return out;
  const std::string text = b.typeOf().as<std::string>() == "string" ? b.as<std::string>() : "";
  bool hex = text.size() == 7 && text[0] == '#';
  for (size_t k = 1; hex && k < 7; ++k) hex = std::isxdigit(static_cast<unsigned char>(text[k])) != 0;
  if (!hex) return Status(ErrorCode::InvalidArgument, "options.colour.background must be a colour '#rrggbb'");
  for (size_t k = 0; k < 3; ++k) out.backgroundRgb[k] = uint8_t(std::stoul(text.substr(1 + 2 * k, 2), nullptr, 16));
  return out;
}

/// The card presets (cardPresets()): [{name, label, widthMm, backHeightMm, floorDepthMm}].
inline val cardPresetsValue() {
  val list = val::array();
  const auto& presets = cardPresets();
  for (size_t k = 0; k < presets.size(); ++k) {
    val item = val::object();
    item.set("name", presets[k].name);
    item.set("label", presets[k].label);
    item.set("widthMm", presets[k].widthMm);
    item.set("backHeightMm", presets[k].backHeightMm);
    item.set("floorDepthMm", presets[k].floorDepthMm);
    list.set(k, item);
  }
  return list;
}

/// A JS-owned copy of a vector (never a view into the wasm heap, which can move on growth).
template <typename T>
val copyToJs(const std::vector<T>& values) {
  return val(emscripten::typed_memory_view(values.size(), values.data())).call<val>("slice");
}

}  // namespace popcard::wasm

#include "popcard/design.h"
#include "popcard/exports.h"
#include "popcard/grade.h"
#include "popcard/plan.h"
#include "popcard/report_json.h"
#include "popcard/strength.h"

namespace popcard::wasm {

/// design.construction: 'auto' (default), 'stairs' or 'boxes'; design.vFolds: 'auto' (default)
/// or 'off'; InvalidArgument naming the field for another value.
inline Result<DesignFromMeshOptions> readDesignOptions(const val& options) {
  DesignFromMeshOptions out;
  out.placement = readPlacement(options);
  out.maps = readMapOptions(options);
  const val d = section(options, "design");
  readNumber(d, "minPatchWidthMm", out.design.minPatchWidthMm);
  readNumber(d, "gapMm", out.design.gapMm);
  readNumber(d, "minFoldLengthMm", out.design.minFoldLengthMm);
  readNumber(d, "supportWidthMm", out.design.supportWidthMm);
  if (d.isUndefined() || d.isNull()) return out;
  const auto text = [&d](const char* key) -> std::optional<std::string> {
    const val v = d[key];
    if (v.typeOf().as<std::string>() != "string") return std::nullopt;
    return v.as<std::string>();
  };
  if (!d["construction"].isUndefined()) {
    const auto name = text("construction");
    const auto construction = name ? constructionNamed(*name) : std::nullopt;
    if (!construction) return Status(ErrorCode::InvalidArgument, "design.construction must be 'auto', 'stairs' or 'boxes'");
    out.design.construction = *construction;
  }
  if (!d["vFolds"].isUndefined()) {
    const auto name = text("vFolds");
    const auto vFolds = name ? vFoldsNamed(*name) : std::nullopt;
    if (!vFolds) return Status(ErrorCode::InvalidArgument, "design.vFolds must be 'off' or 'auto'");
    out.design.vFolds = *vFolds;
  }
  return out;
}

inline val pointValue(const Point3& p) {
  val out = val::array();
  out.set(0, p.x);
  out.set(1, p.y);
  out.set(2, p.z);
  return out;
}

/// A ring as a flat Float64Array x0, u0, x1, u1, ...
inline val ringValue(const PlanRing& ring) {
  std::vector<double> flat;
  flat.reserve(ring.size() * 2);
  for (const PlanPoint& p : ring) flat.insert(flat.end(), {p.x, p.u});
  return copyToJs(flat);
}

inline const char* roleName(PatchRole role) {
  return role == PatchRole::Back ? "back" : role == PatchRole::Floor ? "floor" : "structure";
}

inline val patchValue(const Patch& patch) {
  val out = val::object();
  out.set("id", patch.id);
  out.set("role", std::string(roleName(patch.role)));
  val frame = val::object();
  frame.set("origin", pointValue(patch.frame.originMm));
  frame.set("xAxis", pointValue(patch.frame.xAxis));
  frame.set("uAxis", pointValue(patch.frame.uAxis));
  out.set("frame", frame);
  out.set("outer", ringValue(patch.polygon.outer));
  val holes = val::array();
  for (size_t k = 0; k < patch.polygon.holes.size(); ++k) holes.set(k, ringValue(patch.polygon.holes[k]));
  out.set("holes", holes);
  return out;
}

inline val foldValue(const Fold& fold) {
  val out = val::object();
  val a = val::array(), b = val::array();
  a.set(0, fold.a.x);
  a.set(1, fold.a.u);
  b.set(0, fold.b.x);
  b.set(1, fold.b.u);
  out.set("a", a);
  out.set("b", b);
  out.set("patchA", fold.patchA);
  out.set("patchB", fold.patchB);
  out.set("kind", std::string(fold.kind == FoldKind::Mountain ? "mountain" : "valley"));
  return out;
}

/// The plan in plan mm: {widthMm, backHeightMm, floorDepthMm, patches, folds, cuts, holes}.
inline val planValue(const Plan& plan) {
  val out = val::object();
  out.set("widthMm", plan.widthMm);
  out.set("backHeightMm", plan.backHeightMm);
  out.set("floorDepthMm", plan.floorDepthMm);
  val patches = val::array(), folds = val::array(), cuts = val::array(), holes = val::array();
  for (size_t k = 0; k < plan.patches.size(); ++k) patches.set(k, patchValue(plan.patches[k]));
  for (size_t k = 0; k < plan.folds.size(); ++k) folds.set(k, foldValue(plan.folds[k]));
  for (size_t k = 0; k < plan.cuts.size(); ++k) cuts.set(k, ringValue(plan.cuts[k].points));
  for (size_t k = 0; k < plan.holes.size(); ++k) holes.set(k, ringValue(plan.holes[k].outer));
  out.set("patches", patches);
  out.set("folds", folds);
  out.set("cuts", cuts);
  out.set("holes", holes);
  return out;
}

inline val paperValue(const Paper& paper) {
  val out = val::object();
  out.set("name", paper.name);
  out.set("thicknessMm", paper.thicknessMm);
  out.set("weightGsm", paper.weightGsm);
  out.set("bendingStiffnessNm", paper.bendingStiffnessNm);
  out.set("poissonRatio", paper.poissonRatio);
  return out;
}

inline val patchStrengthValue(const PatchStrength& patch) {
  val out = val::object();
  out.set("patchId", patch.patchId);
  out.set("standingMaxMm", patch.standingMaxMm);
  out.set("lyingMaxMm", patch.lyingMaxMm);
  out.set("weak", patch.weak);
  out.set("unsupported", patch.unsupported);
  out.set("originXMm", patch.originXMm);
  out.set("originUMm", patch.originUMm);
  out.set("pitchMm", patch.pitchMm);
  out.set("columns", patch.columns);
  out.set("rows", patch.rows);
  out.set("deflectionMm", copyToJs(patch.deflectionMm));
  return out;
}

/// {paper, thresholdMm, weakCount, worstDeflectionMm, patches: [{patchId, standingMaxMm,
/// lyingMaxMm, weak, unsupported, originXMm, originUMm, pitchMm, columns, rows, deflectionMm}]}
inline val strengthValue(const StrengthReport& report, const Paper& paper) {
  val out = val::object();
  out.set("paper", paperValue(paper));
  out.set("thresholdMm", report.thresholdMm);
  out.set("weakCount", double(report.weakCount));
  out.set("worstDeflectionMm", report.worstDeflectionMm);
  val patches = val::array();
  for (size_t k = 0; k < report.patches.size(); ++k) patches.set(k, patchStrengthValue(report.patches[k]));
  out.set("patches", patches);
  return out;
}

/// The design report as report_json.h writes it (the CLI's --report), parsed by JS's own JSON
/// reader: one serializer for both, and one crossing into JS instead of a setter per field.
inline Result<val> reportValue(const Design& design, const ReportColour& colour) {
  auto text = designReportJson(design.report, design.plan, colour);
  if (!text.isOk()) return text.status();
  return val::global("JSON").call<val>("parse", text.value());
}

/// {columns, rows, pitchMm, originXMm, topUMm, background: [r, g, b], rgb: Uint8Array}.
inline val colourMapValue(const ColourMap& map) {
  val out = val::object();
  out.set("columns", map.columns);
  out.set("rows", map.rows);
  out.set("pitchMm", map.pitchMm);
  out.set("originXMm", map.originXMm);
  out.set("topUMm", map.topUMm);
  val background = val::array();
  for (size_t k = 0; k < 3; ++k) background.set(k, map.backgroundRgb[k]);
  out.set("background", background);
  out.set("rgb", copyToJs(map.rgb));
  return out;
}

}  // namespace popcard::wasm
