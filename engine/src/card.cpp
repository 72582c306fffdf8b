#include "popcard/card.h"

#include <cmath>

namespace popcard {

namespace {

// Flexural rigidity grows with the cube of the caliper (D = E t^3 / (12 (1 - nu^2))). The only
// measured anchor is the thesis' 250 g/m^2 card (D = 0.05 N*m, nu = 0.3, ~0.30 mm); the other
// presets keep its effective modulus and density (~830 kg/m^3, so t = grammage / 830) and scale
// D by (t / 0.30 mm)^3. They are plausible stand-ins, not measurements.
Paper scaledFromThesis(const char* name, double weightGsm) {
  constexpr double kThesisThicknessMm = 0.30;
  constexpr double kThesisStiffnessNm = 0.05;
  constexpr double kDensityGsmPerMm = 250.0 / kThesisThicknessMm;
  Paper paper;
  paper.name = name;
  paper.weightGsm = weightGsm;
  paper.thicknessMm = std::round(weightGsm / kDensityGsmPerMm * 100.0) / 100.0;
  const double ratio = paper.thicknessMm / kThesisThicknessMm;
  paper.bendingStiffnessNm = kThesisStiffnessNm * ratio * ratio * ratio;
  paper.poissonRatio = 0.3;
  return paper;
}

bool inRange(double value, double low, double high) {
  return std::isfinite(value) && value >= low && value <= high;
}

Status outOfRange(const char* field, double value, const char* range) {
  return Status(ErrorCode::InvalidArgument,
                std::string(field) + " = " + std::to_string(value) + " is outside " + range);
}

}  // namespace

const std::vector<Paper>& paperPresets() {
  static const std::vector<Paper> presets{
      scaledFromThesis("cardstock-160", 160),  // 0.19 mm, D ~ 0.0127 N*m
      scaledFromThesis("cardstock-200", 200),  // 0.24 mm, D ~ 0.0256 N*m
      scaledFromThesis("cardstock-250", 250),  // 0.30 mm, D = 0.05 N*m (thesis)
      scaledFromThesis("cardstock-300", 300),  // 0.36 mm, D ~ 0.0864 N*m
  };
  return presets;
}

Result<Paper> paperPreset(const std::string& name) {
  std::string known;
  for (const Paper& paper : paperPresets()) {
    if (paper.name == name) return paper;
    known += (known.empty() ? "" : ", ") + paper.name;
  }
  return Status(ErrorCode::InvalidArgument,
                "unknown paper preset \"" + name + "\"; known: " + known);
}

Card CardPreset::on(const Paper& paper) const {
  Card card;
  card.widthMm = widthMm;
  card.backHeightMm = backHeightMm;
  card.floorDepthMm = floorDepthMm;
  card.paper = paper;
  return card;
}

// Sheets less a 10 mm margin on every side; each half the height rounded down to whole mm.
// A4 297 x 210, A5 210 x 148, US Letter 279.4 x 215.9 mm. The Letter card along its long side
// has been 257 x 97 + 97 since before the table (a wider margin than 10 mm along the fold);
// it stays, so that saved pages and host pages that name it get the same card.
const std::vector<CardPreset>& cardPresets() {
  static const std::vector<CardPreset> presets{
      {"a4", "A4 folded along its long side", 277, 95, 95},
      {"a4-short", "A4 folded along its short side", 190, 138, 138},
      {"a5", "A5 folded along its long side", 190, 64, 64},
      {"a5-short", "A5 folded along its short side", 128, 95, 95},
      {"letter", "US Letter folded along its long side", 257, 97, 97},
      {"letter-short", "US Letter folded along its short side", 195, 129, 129},
      {"square", "Square when closed", 129, 129, 129},
      {"small", "Small", 150, 75, 75},
  };
  return presets;
}

Result<CardPreset> cardPreset(const std::string& name) {
  std::string known;
  for (const CardPreset& preset : cardPresets()) {
    if (preset.name == name) return preset;
    known += (known.empty() ? "" : ", ") + preset.name;
  }
  return Status(ErrorCode::InvalidArgument, "unknown card preset \"" + name + "\"; known: " + known);
}

bool cardFitsSheet(const Card& card, double sheetWidthMm, double sheetHeightMm, double marginMm) {
  const double w = card.widthMm, h = card.backHeightMm + card.floorDepthMm;
  const double roomW = sheetWidthMm - 2 * marginMm, roomH = sheetHeightMm - 2 * marginMm;
  return (w <= roomW && h <= roomH) || (w <= roomH && h <= roomW);
}

Status validateCard(const Card& card) {
  if (!inRange(card.widthMm, 20, 2000)) return outOfRange("widthMm", card.widthMm, "20..2000");
  if (!inRange(card.backHeightMm, 10, 2000))
    return outOfRange("backHeightMm", card.backHeightMm, "10..2000");
  if (!inRange(card.floorDepthMm, 10, 2000))
    return outOfRange("floorDepthMm", card.floorDepthMm, "10..2000");
  const Paper& paper = card.paper;
  if (!inRange(paper.thicknessMm, 0.01, 5))
    return outOfRange("paper.thicknessMm", paper.thicknessMm, "0.01..5");
  if (!inRange(paper.weightGsm, 1, 5000))
    return outOfRange("paper.weightGsm", paper.weightGsm, "1..5000");
  if (!(inRange(paper.bendingStiffnessNm, 0, 1e3) && paper.bendingStiffnessNm > 0))
    return outOfRange("paper.bendingStiffnessNm", paper.bendingStiffnessNm, "(0, 1000]");
  if (!(inRange(paper.poissonRatio, 0, 0.5) && paper.poissonRatio < 0.5))
    return outOfRange("paper.poissonRatio", paper.poissonRatio, "[0, 0.5)");
  return Status::ok();
}

}  // namespace popcard
