// The options every JS entry point accepts, in one table: each key with its type and range. An
// options object is checked against its table before any field is read, so an unknown key, a
// string where a number is due, NaN or a number out of range is refused with InvalidArgument
// naming the key, instead of being ignored (the readers in convert.h keep the engine default
// for a missing field, and would silently do the same for a misspelt one).
//
// The ranges are the engine's documented ones (the header named beside each row); the engine
// checks them again, with the bounds that depend on other options (a patch at least one
// pitch wide, a support at least as wide as a patch).
#pragma once

#include <emscripten/val.h>

#include <cmath>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "popcard/status.h"

namespace popcard::wasm {

enum class OptionType : uint8_t {
  Number,           ///< a finite JS number in [min, max]
  String,           ///< a JS string; its value is checked by the reader (preset names, enums)
  Boolean,          ///< a JS boolean
  StringOrBoolean,  ///< colour.use: 'auto', true or false
  Section,          ///< a plain object whose keys are the rows "<this path>.<key>"
  StringOrSection,  ///< card: a preset name, or an object as a Section
};

struct OptionKey {
  std::string_view path;  ///< dotted, from the options object: "design.gapMm"
  OptionType type;
  double min = -std::numeric_limits<double>::infinity();  ///< Number only
  double max = std::numeric_limits<double>::infinity();   ///< Number only
  std::string_view wanted;  ///< String and StringOrBoolean: what the message asks for
};

inline constexpr double kAny = std::numeric_limits<double>::infinity();

inline OptionKey numberKey(std::string_view path, double min, double max) { return {path, OptionType::Number, min, max, {}}; }
inline OptionKey textKey(std::string_view path, std::string_view wanted, OptionType type = OptionType::String) {
  return {path, type, -kAny, kAny, wanted};
}
inline OptionKey sectionKey(std::string_view path, OptionType type = OptionType::Section) { return {path, type, -kAny, kAny, {}}; }

/// design(), designArrays(), analyse() and analyseArrays(): the options object.
inline const std::vector<OptionKey>& designOptionTable() {
  static const std::vector<OptionKey> table{
      sectionKey("card", OptionType::StringOrSection),  // card.h, convert.h readCard
      textKey("card.preset", "'auto' or a card preset name such as 'a4'"),
      numberKey("card.widthMm", 20, 2000),
      numberKey("card.backHeightMm", 10, 2000),
      numberKey("card.floorDepthMm", 10, 2000),
      textKey("card.paper", "a paper preset name such as 'cardstock-250'"),
      sectionKey("placement"),  // placement.h
      numberKey("placement.yawDeg", -kAny, kAny),
      numberKey("placement.tiltDeg", -90, 90),
      numberKey("placement.scale", 0, kAny),
      numberKey("placement.fitMargin", 0.1, 1),
      sectionKey("maps"),  // maps.h
      numberKey("maps.pitchMm", 0.05, 5),
      sectionKey("design"),  // design.h DesignOptions
      numberKey("design.minPatchWidthMm", 0.05, 50),
      numberKey("design.gapMm", 0.01, 50),
      numberKey("design.minFoldLengthMm", 0, 50),
      numberKey("design.supportWidthMm", 0.05, 50),
      textKey("design.construction", "'auto', 'stairs' or 'boxes'"),
      textKey("design.vFolds", "'off' or 'auto'"),
      sectionKey("colour"),  // colour_map.h
      textKey("colour.use", "'auto', true or false", OptionType::StringOrBoolean),
      numberKey("colour.pitchMm", 0.05, 2),
      numberKey("colour.shading", 0, 1),
      textKey("colour.background", "a colour '#rrggbb'"),
  };
  return table;
}

/// exportFile(format, options): one table for every format (the page sends the same options
/// to each); a key a format does not use is ignored by that format.
inline const std::vector<OptionKey>& exportOptionTable() {
  static const std::vector<OptionKey> table{
      textKey("title", "a string"),
      textKey("page", "'a4' or 'letter'"),
      {"colour", OptionType::Boolean, -kAny, kAny, {}},  // print the colour map (default true)
      {"marks", OptionType::Boolean, -kAny, kAny, {}},   // pdf: registration marks
      textKey("layout", "'page'"),                       // cut-svg
      textKey("foldCuts", "'c' or 'split'"),              // fold
      numberKey("angleDeg", 0, 180),                      // glb: exports.h GltfOptions
  };
  return table;
}

namespace detail {

inline std::string typeOf(const emscripten::val& v) { return v.typeOf().as<std::string>(); }

inline bool plainObject(const emscripten::val& v) {
  return typeOf(v) == "object" && !v.isNull() && !emscripten::val::global("Array").call<bool>("isArray", v);
}

// What a refused value was, for the message: numbers and strings as JS prints them.
inline std::string shown(const emscripten::val& v) {
  const std::string type = typeOf(v);
  if (type == "string") return "'" + v.as<std::string>() + "'";
  if (type == "object" && !v.isNull()) return plainObject(v) ? "an object" : "an array";
  return emscripten::val::global("String")(v).as<std::string>();
}

inline std::string rangeText(const OptionKey& key) {
  const auto number = [](double x) { return emscripten::val::global("String")(x).as<std::string>(); };
  if (std::isinf(key.min) && std::isinf(key.max)) return "";
  if (std::isinf(key.max)) return " >= " + number(key.min);
  return " in " + number(key.min) + ".." + number(key.max);
}

inline const OptionKey* find(const std::vector<OptionKey>& table, std::string_view path) {
  for (const OptionKey& key : table)
    if (key.path == path) return &key;
  return nullptr;
}

// The keys the table accepts under `prefix` (a section's path and a dot, or "" at the top).
inline std::string known(const std::vector<OptionKey>& table, std::string_view prefix) {
  std::string out;
  for (const OptionKey& key : table) {
    if (key.path.substr(0, prefix.size()) != prefix) continue;
    const std::string_view rest = key.path.substr(prefix.size());
    if (rest.find('.') != std::string_view::npos) continue;
    out += (out.empty() ? "" : ", ") + std::string(rest);
  }
  return out;
}

inline Status checkObject(const emscripten::val& object, const std::vector<OptionKey>& table, const std::string& prefix);

inline Status checkValue(const emscripten::val& value, const OptionKey& key, const std::vector<OptionKey>& table) {
  const std::string name = "options." + std::string(key.path);
  const std::string type = typeOf(value);
  const auto refuse = [&](const std::string& wanted) {
    return Status(ErrorCode::InvalidArgument, name + " must be " + wanted + ", got " + shown(value));
  };
  switch (key.type) {
    case OptionType::Number:
      if (type != "number" || !std::isfinite(value.as<double>()) || value.as<double>() < key.min ||
          value.as<double>() > key.max)
        return refuse("a finite number" + rangeText(key));
      return Status::ok();
    case OptionType::String: return type == "string" ? Status::ok() : refuse(std::string(key.wanted));
    case OptionType::Boolean: return type == "boolean" ? Status::ok() : refuse("true or false");
    case OptionType::StringOrBoolean:
      return type == "string" || type == "boolean" ? Status::ok() : refuse(std::string(key.wanted));
    case OptionType::StringOrSection:
      if (type == "string") return Status::ok();
      if (!plainObject(value)) return refuse("a string or an object");
      return checkObject(value, table, std::string(key.path) + ".");
    case OptionType::Section:
      if (!plainObject(value)) return refuse("an object");
      return checkObject(value, table, std::string(key.path) + ".");
  }
  return Status::ok();
}

// An undefined field is as good as a missing one (JS spreads write them).
inline Status checkObject(const emscripten::val& object, const std::vector<OptionKey>& table, const std::string& prefix) {
  const emscripten::val keys = emscripten::val::global("Object").call<emscripten::val>("keys", object);
  const size_t count = keys["length"].as<size_t>();
  for (size_t k = 0; k < count; ++k) {
    const std::string field = keys[k].as<std::string>();
    const emscripten::val value = object[field];
    if (value.isUndefined()) continue;
    const OptionKey* key = find(table, prefix + field);
    if (!key)
      return Status(ErrorCode::InvalidArgument, "options." + prefix + field + " is not an option (known: " +
                                                    known(table, prefix) + ")");
    Status status = checkValue(value, *key, table);
    if (!status.isOk()) return status;
  }
  return Status::ok();
}

}  // namespace detail

/// Ok when `options` is undefined, null or a plain object every key of which `table` accepts
/// with a value of its type and range; else InvalidArgument naming the first key that is not.
inline Status checkOptions(const emscripten::val& options, const std::vector<OptionKey>& table) {
  if (options.isUndefined() || options.isNull()) return Status::ok();
  if (!detail::plainObject(options))
    return Status(ErrorCode::InvalidArgument, "options must be an object, got " + detail::shown(options));
  return detail::checkObject(options, table, "");
}

}  // namespace popcard::wasm
