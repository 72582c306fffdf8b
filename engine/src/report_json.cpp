// The design report's JSON (report_json.h). Keys follow the CLI's historic order, so a report
// reads top to bottom as before: verdicts and counts, the fit, fidelity, card, grade, colour,
// changes, v-structures, placement, strength.

#include <nlohmann/json.hpp>

#include "popcard/grade.h"
#include "popcard/report_json.h"

namespace popcard {

namespace {

using Json = nlohmann::ordered_json;

Json notesJson(const std::vector<GradeNote>& notes) {
  Json out = Json::array();
  for (const GradeNote& note : notes) out.push_back({{"code", note.code}, {"text", note.text}});
  return out;
}

Json changesJson(const std::vector<DesignChange>& changes) {
  Json out = Json::array();
  for (const DesignChange& c : changes)
    out.push_back({{"kind", changeKindName(c.kind)},
                   {"xMinMm", c.xMinMm},
                   {"xMaxMm", c.xMaxMm},
                   {"segmentId", c.segmentId},
                   {"reason", c.reason}});
  return out;
}

Json fidelityJson(const FidelityReport& f) {
  return {{"volumeDifferencePercent", f.volumeDifferencePercent},
          {"surfaceDifferencePercent", f.surfaceDifferencePercent},
          {"meanDepthErrorMm", f.meanDepthErrorMm},
          {"contourDifferenceFrontPercent", f.contourDifferenceFrontPercent},
          {"contourDifference45Percent", f.contourDifference45Percent},
          {"silhouetteAgreementFront", f.silhouetteAgreementFront},
          {"silhouetteAgreement45", f.silhouetteAgreement45}};
}

Json gradeJson(const Grade& grade) {
  return {{"level", gradeLevelName(grade.level)},
          {"blank", grade.blank},
          {"score", grade.score},
          {"reasons", notesJson(grade.reasons)},
          {"tips", notesJson(grade.tips)}};
}

Json colourJson(const ReportColour& colour) {
  const ColourMap* map = colour.map;
  Json out = {{"used", map != nullptr},
              {"factor", colour.sources.factor},
              {"texture", colour.sources.texture},
              {"vertexColours", colour.sources.vertexColours},
              {"pitchMm", map ? map->pitchMm : 0.0},
              {"columns", map ? map->columns : 0},
              {"rows", map ? map->rows : 0},
              {"modelPixels", map ? map->modelPixels : size_t{0}}};
  if (!colour.warning.empty()) out["warning"] = colour.warning;
  return out;
}

Json placementJson(const DesignReport& r) {
  return {{"modelToCardMm", r.modelToCardMm},
          {"boundUsedPercent", r.boundUsedPercent},
          {"cardPreset", r.cardPreset.empty() ? Json(nullptr) : Json(r.cardPreset)},
          {"cardPresetAuto", r.cardPresetAuto}};
}

Json strengthJson(const std::vector<PatchDeflection>& patches) {
  Json out = Json::array();
  for (const PatchDeflection& p : patches)
    out.push_back({{"patchId", p.patchId}, {"standingMaxMm", p.standingMaxMm}, {"lyingMaxMm", p.lyingMaxMm}, {"weak", p.weak}});
  return out;
}

Json reportJson(const DesignReport& r, const Plan& plan, const ReportColour& colour) {
  Json out = {{"foldable", r.foldable},
              {"stable", r.stable},
              {"patchCount", r.patchCount},
              {"foldCount", r.foldCount},
              {"cutCount", r.cutCount},
              {"totalCutLengthMm", r.totalCutLengthMm},
              {"totalFoldLengthMm", r.totalFoldLengthMm},
              {"narrowestPatchMm", r.narrowestPatchMm},
              {"shortestFoldMm", r.shortestFoldMm},
              {"stripCount", r.stripCount},
              {"legCount", r.legCount},
              {"beamCount", r.beamCount},
              {"fallbackStripCount", r.fallbackStripCount},
              {"holeCount", r.holeCount},
              {"featuresShownPercent", r.featuresShownPercent},
              {"specksNotShown", r.specksNotShown},
              {"specksNotShownMm2", r.specksNotShownMm2},
              {"construction", constructionName(r.construction)},
              {"segmentSliced", r.segmentSliced},
              {"surfaceMissCostMm", r.surfaceMissCostMm},
              {"frontWeight", r.frontWeight},
              {"stripGapMm", r.stripGapMm},
              {"beatsBaseline", r.beatsBaseline},
              {"mismatchScore", mismatchScore(r)}};
  out["fidelity"] = fidelityJson(r.fidelity);
  out["card"] = {{"widthMm", plan.widthMm}, {"backHeightMm", plan.backHeightMm}, {"floorDepthMm", plan.floorDepthMm}};
  out["grade"] = gradeJson(r.grade);
  out["colour"] = colourJson(colour);
  out["changes"] = changesJson(r.changes);
  out["vStructureCount"] = r.vStructureCount;
  out["exposedHoleAreaMm2"] = r.exposedHoleAreaMm2;
  out["vCandidates"] = changesJson(r.vCandidates);
  out["placement"] = placementJson(r);
  out["weakThresholdMm"] = r.weakThresholdMm;
  out["weakCount"] = r.weakCount;
  out["weakBeforeCorrection"] = r.weakBeforeCorrection;
  out["strengthenedCount"] = r.strengthenedCount;
  out["strengthenedCells"] = r.strengthenedCells;
  out["strength"] = strengthJson(r.strength);
  return out;
}

}  // namespace

Result<std::string> designReportJson(const DesignReport& report, const Plan& plan, const ReportColour& colour) {
  return guarded("the design report", [&]() -> Result<std::string> {
    // Replace, not throw, on invalid UTF-8: a reason quoting a glTF name is the model's text.
    return reportJson(report, plan, colour).dump(1, ' ', false, Json::error_handler_t::replace) + "\n";
  });
}

}  // namespace popcard
