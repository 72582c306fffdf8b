// The card sizes offered by name: the open card inside a 10 mm print margin on A4, US Letter,
// or a small card. Lengths in mm, as the engine's options.card takes them.
export const CARD_SIZES = {
  a4: { widthMm: 277, backHeightMm: 95, floorDepthMm: 95 },
  letter: { widthMm: 257, backHeightMm: 97, floorDepthMm: 97 },
  small: { widthMm: 150, backHeightMm: 75, floorDepthMm: 75 },
};
