// The design report as JSON: the one text the CLI's --report writes and the wasm module hands to
// JS (wasm/convert.h parses it), so both say the same thing with the same spelling.
#pragma once

#include <string>

#include "popcard/colour_map.h"
#include "popcard/design.h"
#include "popcard/mesh.h"
#include "popcard/plan.h"

namespace popcard {

/// What the report's "colour" object says: whether a colour map was printed (map, null when
/// none) and what colour the model has (sources); warning, when not empty, why colours asked
/// for by default could not be made (the card then prints plain).
struct ReportColour {
  const ColourMap* map = nullptr;
  ColourSources sources;
  std::string warning;
};

/// The design report as a JSON object, one key per DesignReport field under the field's own
/// name (numbers in their units as the field names say; counts as integers; doubles with the
/// digits that read back to the same double), plus
///   "card": {widthMm, backHeightMm, floorDepthMm} of `plan` (the sheet designed on),
///   "placement": {modelToCardMm (16 numbers, column-major; [] for a design from maps),
///                 boundUsedPercent, cardPreset (null for a card given by its size), cardPresetAuto},
///   "colour": {used, factor, texture, vertexColours, pitchMm, columns, rows, modelPixels
///              (0 without a map), warning (only when not empty)},
///   "grade": {level, blank, score, reasons: [{code, text}], tips: [{code, text}]},
///   "changes" and "vCandidates": [{kind (changeKindName), xMinMm, xMaxMm, segmentId, reason}],
///   "strength": [{patchId, standingMaxMm, lyingMaxMm, weak}].
/// Texts are UTF-8 as the engine wrote them (control characters escaped). A non-finite number
/// (no design returns one) is written as null. Never throws: on allocation failure the Result
/// is TooLarge.
Result<std::string> designReportJson(const DesignReport& report, const Plan& plan, const ReportColour& colour);

}  // namespace popcard
