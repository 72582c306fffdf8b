// The engine's colour map (Popcard.colourMap()) as a picture of the whole flat sheet, for the
// 3D card's printed side: the background colour edge to edge, the map's pixels at their plan
// place. The sheet runs x right and u up, the back's top edge at the canvas's top row, as
// CardView's texture coordinates expect.
const MAX_CANVAS_PX = 4096;

/** A canvas of the sheet of `plan` painted with `map`, or null when there is no map. */
export function colourCanvas(plan, map, canvas = document.createElement('canvas')) {
  if (!map) return null;
  const sheetHeight = plan.backHeightMm + plan.floorDepthMm;
  // The map's own resolution where the canvas allows it.
  const scale = Math.min(1 / map.pitchMm, MAX_CANVAS_PX / Math.max(plan.widthMm, sheetHeight));
  canvas.width = Math.round(plan.widthMm * scale);
  canvas.height = Math.round(sheetHeight * scale);
  const context = canvas.getContext('2d');
  const [r, g, b] = map.background;
  context.fillStyle = `rgb(${r} ${g} ${b})`;
  context.fillRect(0, 0, canvas.width, canvas.height);
  const image = new ImageData(map.columns, map.rows);
  for (let k = 0, p = 0; k < map.rgb.length; k += 3, p += 4) {
    image.data[p] = map.rgb[k];
    image.data[p + 1] = map.rgb[k + 1];
    image.data[p + 2] = map.rgb[k + 2];
    image.data[p + 3] = 255;
  }
  const pixels = typeof OffscreenCanvas === 'function' ? new OffscreenCanvas(map.columns, map.rows) : document.createElement('canvas');
  pixels.width = map.columns;
  pixels.height = map.rows;
  pixels.getContext('2d').putImageData(image, 0, 0);
  context.imageSmoothingEnabled = true;
  context.drawImage(pixels, map.originXMm * scale, (plan.backHeightMm - map.topUMm) * scale,
    map.columns * map.pitchMm * scale, map.rows * map.pitchMm * scale);
  canvas.dataset.colour = 'true';
  return canvas;
}
