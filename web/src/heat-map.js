// The deflection heat map: a colour scale from "barely bends" to "weak" (the engine's threshold),
// and the engine's per-patch deflection grids (Session.strength) turned into images.

// Teal -> yellow -> orange at the threshold; everything above it is the weak colour. None of
// these is the paper colour or a fold-line colour, so the overlay reads apart from the card.
const STOPS = [
  [0, [32, 150, 140]],
  [0.5, [236, 205, 60]],
  [1, [236, 120, 30]],
];
export const WEAK_COLOUR = [200, 30, 90];

/**
 * The scale is logarithmic over this many decades below the threshold: sags span orders of
 * magnitude (a small card sags microns, a large one millimetres), and a linear scale would
 * paint every sound card one flat colour.
 */
export const DECADES = 3;

/** Position 0..1 on the scale of a sag of valueMm (1 at the threshold, above it weak). */
function scalePosition(valueMm, thresholdMm) {
  if (!(valueMm > 0)) return 0;
  return 1 + Math.log10(valueMm / thresholdMm) / DECADES;
}

/** RGB (0..255) for a deflection of valueMm under a weak threshold of thresholdMm. */
export function deflectionColour(valueMm, thresholdMm) {
  const t = scalePosition(valueMm, thresholdMm);
  if (t > 1) return WEAK_COLOUR;
  const clamped = Math.max(0, t);
  for (let k = 1; k < STOPS.length; k++) {
    const [t1, c1] = STOPS[k];
    if (clamped <= t1) {
      const [t0, c0] = STOPS[k - 1];
      const f = (clamped - t0) / (t1 - t0);
      return c0.map((v, i) => Math.round(v + (c1[i] - v) * f));
    }
  }
  return STOPS[STOPS.length - 1][1];
}

/** The CSS gradient of the scale up to the threshold (at 80 %), then the weak colour. */
export function legendGradient() {
  const stops = STOPS.map(([t, c]) => `rgb(${c.join(',')}) ${(t * 80).toFixed(0)}%`);
  return `linear-gradient(to right, ${stops.join(', ')}, rgb(${WEAK_COLOUR.join(',')}) 80%, rgb(${WEAK_COLOUR.join(',')}) 100%)`;
}

/**
 * One patch's field (signed: coloured by magnitude) as an RGBA image of columns x rows pixels,
 * row 0 at the grid's lowest u (so callers draw it flipped to put u up). Nodes off the patch take the colour of a
 * neighbour on it, so smoothing at the patch edge does not bleed in transparency.
 */
export function fieldImage(patch, thresholdMm) {
  const { columns, rows, deflectionMm } = patch;
  const pixels = new Uint8ClampedArray(columns * rows * 4);
  const filled = new Uint8Array(columns * rows);
  for (let k = 0; k < columns * rows; k++) {
    if (!Number.isFinite(deflectionMm[k])) continue;
    pixels.set([...deflectionColour(Math.abs(deflectionMm[k]), thresholdMm), 255], k * 4);
    filled[k] = 1;
  }
  for (let pass = 0; pass < 2; pass++) {
    const before = filled.slice();
    for (let r = 0; r < rows; r++)
      for (let c = 0; c < columns; c++) {
        const k = r * columns + c;
        if (before[k]) continue;
        const neighbour = [[c - 1, r], [c + 1, r], [c, r - 1], [c, r + 1]]
          .find(([nc, nr]) => nc >= 0 && nr >= 0 && nc < columns && nr < rows && before[nr * columns + nc]);
        if (!neighbour) continue;
        const n = neighbour[1] * columns + neighbour[0];
        pixels.copyWithin(k * 4, n * 4, n * 4 + 4);
        filled[k] = 1;
      }
  }
  return new ImageData(pixels, columns, rows);
}
