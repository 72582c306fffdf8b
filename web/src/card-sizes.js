// The card the page's size control names: "auto" (the engine picks the preset in which the
// model is largest), a preset of the engine's table (engine/src/card.cpp, cardPresets(); the
// engine resolves the name, so its sizes live in one place), or "custom" with the visitor's own
// size. Lengths in mm, as the engine's options.card takes them.
/** The card designed on when none is chosen: the engine's kDefaultCardPreset (card.h). */
export const DEFAULT_CARD = 'a4';

/** options.card for a size choice and, for "custom", the open card's width and height. */
export function cardOption(size, widthMm, heightMm) {
  if (size !== 'custom') return { preset: size };
  return { widthMm, backHeightMm: heightMm / 2, floorDepthMm: heightMm / 2 };
}
