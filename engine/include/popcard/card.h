// The sheet of card stock a design is cut from, and the paper it is made of.
#pragma once

#include <string>
#include <vector>

#include "popcard/status.h"

namespace popcard {

/// Mechanical properties of a card stock, used by the strength analysis. The defaults are the
/// thesis' 250 g/m^2 card ("cardstock-250").
struct Paper {
  std::string name;              ///< preset key, e.g. "cardstock-250"
  double thicknessMm = 0.30;     ///< caliper, 0.01..5
  double weightGsm = 250;        ///< grammage in g/m^2, 1..5000
  double bendingStiffnessNm = 0.05;  ///< flexural rigidity D in N*m, > 0 and <= 1000
  double poissonRatio = 0.3;     ///< nu, dimensionless, 0 <= nu < 0.5
};

/// The known paper presets, by increasing grammage: "cardstock-160", "-200", "-250" (thesis:
/// 0.30 mm, D = 0.05 N*m, nu = 0.3) and "-300". The others scale D with thickness^3 from the
/// thesis card (see card.cpp); they are estimates, not measurements.
const std::vector<Paper>& paperPresets();

/// The preset with this name, or InvalidArgument listing the known names.
Result<Paper> paperPreset(const std::string& name);

/// A card opened to 90 degrees: the back half stands up (height backHeightMm), the floor half
/// lies forward (depth floorDepthMm), joined at the central fold of length widthMm.
/// Default: an A4 sheet (297 x 210 mm) folded across its long side, inside a 10 mm print margin:
/// 277 mm wide, 95 mm back, 95 mm floor.
struct Card {
  double widthMm = 277;        ///< along the central fold; 20..2000
  double backHeightMm = 95;    ///< 10..2000
  double floorDepthMm = 95;    ///< 10..2000
  Paper paper = {};

  /// The closed card holds every point with height + depth <= this (spec V5).
  double closedLimitMm() const { return backHeightMm < floorDepthMm ? backHeightMm : floorDepthMm; }
};

/// Ok, or InvalidArgument naming the first dimension or paper property outside its range (or
/// non-finite).
Status validateCard(const Card& card);

/// A card size by name: the open card at 90 degrees inside a 10 mm print margin on the sheet
/// it is cut from (as the default Card: A4, 297 x 210 mm, folded along its long side gives
/// 297 - 20 = 277 along the fold and (210 - 20) / 2 = 95 for each half). Back and floor are
/// whole millimetres (rounded down), so that every pitch the page offers (1, 0.5, 0.25 mm)
/// puts the central fold on the grid.
struct CardPreset {
  std::string name;   ///< the key of the CLI's --card and the wasm API's options.card: "a4", ...
  std::string label;  ///< plain English for a visitor: "A4 folded along its long side"
  double widthMm = 0, backHeightMm = 0, floorDepthMm = 0;
  /// The card with these dimensions on `paper`.
  Card on(const Paper& paper) const;
};

/// The presets, the default first: "a4" (A4 folded along its long side, 277 x 95 + 95),
/// "a4-short" (along its short side, 190 x 138 + 138), "a5" (190 x 64 + 64), "a5-short"
/// (128 x 95 + 95), "letter" (US Letter along its long side, 257 x 97 + 97), "letter-short"
/// (195 x 129 + 129), "square" (a card that is square when closed, 129 x 129 + 129: it prints on
/// A4 and on Letter) and "small" (150 x 75 + 75). The CLI, the page, the custom element and the
/// iframe all offer these (the wasm API's cardPresets()).
const std::vector<CardPreset>& cardPresets();

/// The preset the CLI, the wasm API, the page, the element and the iframe design on when none is
/// chosen: "a4". "auto" (the preset in which the model is largest, placement.h largestPreset) is
/// a choice, not the default: the designer's costs are tuned on this card, and on the larger
/// cards auto picks its cards measure further from their models (docs/tuning.md).
inline constexpr const char* kDefaultCardPreset = "a4";

/// The preset with this name, or InvalidArgument listing the known names.
Result<CardPreset> cardPreset(const std::string& name);

/// Whether the open card (widthMm by backHeightMm + floorDepthMm) fits inside a sheet of
/// sheetWidthMm x sheetHeightMm less marginMm on every side, upright or turned: the rule by
/// which the PDF and print SVG place a card on their page (exports.h).
bool cardFitsSheet(const Card& card, double sheetWidthMm, double sheetHeightMm, double marginMm = 10);

}  // namespace popcard
