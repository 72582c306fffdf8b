// The overlays: an image of the flat sheet (plan mm, x right, u up) with the deflection heat
// map, bands where the designer simplified the model, weak patches and a highlighted region.
// The same canvas is shown beside the template and painted onto the 3D card (CardView.setSurface).
import { DECADES, deflectionColour, fieldImage, legendGradient, WEAK_COLOUR } from './heat-map.js';

const PAPER = '#fbf8f1';
const UNANALYSED = '#e4dfd4';  // back and floor: held by hand or table, not analysed
const OUTLINE = '#4a4036';
const FOLD_COLOURS = { mountain: '#c0392b', valley: '#2e6bd1' };
/** Bands of the "simplified" layer, by change kind. */
export const BAND_COLOURS = {
  dropped: [120, 60, 200],
  flattened: [40, 110, 220],
  fallback: [110, 110, 110],
};
const HIGHLIGHT = [255, 214, 0];
const MAX_CANVAS_PX = 1600;

const rgb = (c, alpha = 1) => `rgba(${c[0]}, ${c[1]}, ${c[2]}, ${alpha})`;

function tracePolygon(context, patch) {
  context.beginPath();
  for (const ring of [patch.outer, ...(patch.holes ?? [])]) {
    context.moveTo(ring[0], ring[1]);
    for (let i = 2; i < ring.length; i += 2) context.lineTo(ring[i], ring[i + 1]);
    context.closePath();
  }
}

function hatchPattern(context, colour) {
  const tile = new OffscreenCanvas(8, 8);
  const g = tile.getContext('2d');
  g.strokeStyle = rgb(colour);
  g.lineWidth = 2;
  g.beginPath();
  g.moveTo(0, 8);
  g.lineTo(8, 0);
  g.stroke();
  return context.createPattern(tile, 'repeat');
}

/** What each change means for the visitor, in plain words. */
function changeText(change) {
  const where = `from ${change.xMinMm.toFixed(0)} to ${change.xMaxMm.toFixed(0)} mm along the fold`;
  switch (change.kind) {
    case 'dropped': return `A part of the model ${where} is left out: a pop-up card cannot show it (it overhangs, hides behind a nearer part, or is too small).`;
    case 'flattened': return `A part of the model ${where} is shown flatter than it is.`;
    case 'fallback': return `The card ${where} is simplified to one plain box so that it stands up.`;
    case 'leg': return `A support leg was added ${where} so that the card stands.`;
    case 'beam': return `A support shelf was added ${where} so that the card stands.`;
    case 'hole': return `The paper ${where} is cut out where the model has an opening.`;
    case 'strengthened': return `A prop was added ${where} so that a floppy piece does not sag.`;
    case 'sill': return `A flap ${where} folds back into the opening, held by a narrow post, to show the surface seen through it.`;
    default: return `A change ${where}.`;
  }
}

// Changes of one kind whose x-ranges overlap or nearly touch are one place for the visitor
// (the designer reports every small model segment it drops on its own).
const MERGE_GAP_MM = 1;
function mergeChanges(changes) {
  const merged = [];
  const sorted = [...changes].sort((a, b) => a.kind.localeCompare(b.kind) || a.xMinMm - b.xMinMm);
  for (const change of sorted) {
    const last = merged[merged.length - 1];
    if (last && last.kind === change.kind && change.xMinMm <= last.xMaxMm + MERGE_GAP_MM) {
      last.xMaxMm = Math.max(last.xMaxMm, change.xMaxMm);
      last.count++;
    } else {
      merged.push({ ...change, count: 1 });
    }
  }
  return merged;
}

/**
 * The report's warnings and notes: every change, then every weak patch, each with the region
 * it concerns ({xMinMm, xMaxMm} or {patchId}) so the page can highlight it.
 */
export function describeFindings(report, strength) {
  const findings = mergeChanges(report.changes).map((change) => ({
    kind: change.kind,
    warning: ['dropped', 'flattened', 'fallback'].includes(change.kind),
    text: changeText(change) + (change.count > 1 ? ` (${change.count} places)` : ''),
    detail: change.reason,
    region: { xMinMm: change.xMinMm, xMaxMm: change.xMaxMm },
  }));
  for (const patch of strength?.patches ?? []) {
    if (!patch.weak) continue;
    const worst = Math.max(patch.standingMaxMm, patch.lyingMaxMm);
    findings.push({
      kind: 'weak',
      warning: true,
      text: patch.unsupported
        ? `Piece ${patch.patchId} is held by no fold and would fall off.`
        : `Piece ${patch.patchId} is floppy: it sags ${worst.toFixed(1)} mm, more than the ${strength.thresholdMm.toFixed(1)} mm limit. Use thicker paper or a smaller card.`,
      detail: `standing ${patch.standingMaxMm.toFixed(2)} mm, lying ${patch.lyingMaxMm.toFixed(2)} mm`,
      region: { patchId: patch.patchId },
    });
  }
  return findings;
}

export class PlanOverlay {
  #canvas;
  #plan = null;
  #report = null;
  #strength = null;
  #layers = { heat: false, changes: false, weak: false };
  #highlight = null;

  constructor(canvas) {
    this.#canvas = canvas;
  }

  get canvas() { return this.#canvas; }

  /** Whether anything is to be drawn over the plain card. */
  get active() {
    return Boolean(this.#plan) && (this.#layers.heat || this.#layers.changes || this.#layers.weak || this.#highlight !== null);
  }

  /** A new design; strength (Session.strength) may follow later through setStrength. */
  setDesign(plan, report) {
    this.#plan = plan;
    this.#report = report;
    this.#strength = null;
    this.#highlight = null;
    this.paint();
  }

  setStrength(strength) {
    this.#strength = strength;
    this.paint();
  }

  /** layers: {heat, changes, weak}, each a boolean. */
  setLayers(layers) {
    this.#layers = { ...this.#layers, ...layers };
    this.paint();
  }

  /** region: {xMinMm, xMaxMm} or {patchId}, or null. */
  highlight(region) {
    this.#highlight = region;
    this.paint();
  }

  paint() {
    const plan = this.#plan;
    if (!plan) return;
    const sheetHeight = plan.backHeightMm + plan.floorDepthMm;
    const scale = Math.min(4, MAX_CANVAS_PX / Math.max(plan.widthMm, sheetHeight));
    this.#canvas.width = Math.round(plan.widthMm * scale);
    this.#canvas.height = Math.round(sheetHeight * scale);
    const context = this.#canvas.getContext('2d');
    // Plan mm to pixels, u up: the back's top edge is the canvas's top row.
    context.setTransform(scale, 0, 0, -scale, 0, plan.backHeightMm * scale);
    const pixel = 1 / scale;
    context.fillStyle = PAPER;
    context.fillRect(0, -plan.floorDepthMm, plan.widthMm, sheetHeight);
    if (this.#layers.heat) this.#paintHeat(context);
    if (this.#layers.weak) this.#paintWeak(context, pixel);
    if (this.#layers.changes) this.#paintBands(context);
    this.#paintLines(context, pixel);
    if (this.#highlight) this.#paintHighlight(context, pixel);
    this.#canvas.dataset.widthMm = String(plan.widthMm);  // for reading positions back off the image
  }

  #paintHeat(context) {
    const strength = this.#strength;
    for (const patch of this.#plan.patches) {
      if (patch.role === 'structure') continue;
      context.fillStyle = UNANALYSED;
      tracePolygon(context, patch);
      context.fill('evenodd');
    }
    if (!strength) return;
    const patches = new Map(this.#plan.patches.map((patch) => [patch.id, patch]));
    for (const field of strength.patches) {
      const patch = patches.get(field.patchId);
      if (!patch) continue;
      context.save();
      tracePolygon(context, patch);
      context.clip('evenodd');
      if (field.columns > 0 && field.rows > 0) {
        const image = new OffscreenCanvas(field.columns, field.rows);
        image.getContext('2d').putImageData(fieldImage(field, strength.thresholdMm), 0, 0);
        const half = field.pitchMm / 2;
        context.imageSmoothingEnabled = true;
        context.drawImage(image, field.originXMm - half, field.originUMm - half,
          field.columns * field.pitchMm, field.rows * field.pitchMm);
      } else {
        context.fillStyle = rgb(deflectionColour(Math.max(field.standingMaxMm, field.lyingMaxMm), strength.thresholdMm));
        context.fill('evenodd');
      }
      context.restore();
    }
  }

  #paintWeak(context, pixel) {
    const weak = new Set((this.#strength?.patches ?? []).filter((p) => p.weak).map((p) => p.patchId));
    const hatch = hatchPattern(context, WEAK_COLOUR);
    hatch.setTransform(new DOMMatrix([pixel, 0, 0, pixel, 0, 0]));  // tiles in pixels, not mm
    for (const patch of this.#plan.patches) {
      if (!weak.has(patch.id)) continue;
      tracePolygon(context, patch);
      context.fillStyle = hatch;
      context.fill('evenodd');
      context.strokeStyle = rgb(WEAK_COLOUR);
      context.lineWidth = 3 * pixel;
      context.stroke();
    }
  }

  #paintBands(context) {
    const plan = this.#plan;
    // One band per place of the findings list: overlapping changes of a kind would darken
    // where they overlap.
    for (const change of mergeChanges(this.#report.changes)) {
      const colour = BAND_COLOURS[change.kind];
      if (!colour) continue;
      context.fillStyle = rgb(colour, 0.45);
      context.fillRect(change.xMinMm, -plan.floorDepthMm, change.xMaxMm - change.xMinMm, plan.backHeightMm + plan.floorDepthMm);
    }
  }

  #paintLines(context, pixel) {
    context.lineWidth = pixel;
    context.strokeStyle = OUTLINE;
    for (const patch of this.#plan.patches) {
      tracePolygon(context, patch);
      context.stroke();
    }
    context.lineWidth = 1.5 * pixel;
    for (const fold of this.#plan.folds) {
      context.strokeStyle = FOLD_COLOURS[fold.kind] ?? OUTLINE;
      context.beginPath();
      context.moveTo(...fold.a);
      context.lineTo(...fold.b);
      context.stroke();
    }
  }

  #paintHighlight(context, pixel) {
    const plan = this.#plan;
    const region = this.#highlight;
    context.fillStyle = rgb(HIGHLIGHT, 0.5);
    context.strokeStyle = '#111';
    context.lineWidth = 3 * pixel;
    if (region.patchId !== undefined) {
      const patch = plan.patches.find((p) => p.id === region.patchId);
      if (!patch) return;
      tracePolygon(context, patch);
      context.fill('evenodd');
      context.stroke();
      return;
    }
    const width = Math.max(region.xMaxMm - region.xMinMm, 2 * pixel);
    context.fillRect(region.xMinMm, -plan.floorDepthMm, width, plan.backHeightMm + plan.floorDepthMm);
    context.strokeRect(region.xMinMm, -plan.floorDepthMm, width, plan.backHeightMm + plan.floorDepthMm);
  }
}

/** Fills the legend for the layers shown: the heat scale in mm with the threshold, the bands. */
export function fillLegend(element, layers, strength) {
  element.replaceChildren();
  if (layers.heat && strength) {
    const scale = document.createElement('div');
    scale.className = 'legend-scale';
    const bar = document.createElement('div');
    bar.className = 'legend-bar';
    bar.style.backgroundImage = legendGradient();
    const ticks = document.createElement('div');
    ticks.className = 'legend-ticks';
    const limit = strength.thresholdMm;
    for (let decade = 0; decade <= DECADES; decade++) {
      const tick = document.createElement('span');
      const value = limit / 10 ** (DECADES - decade);
      tick.textContent = decade === DECADES ? `${value.toPrecision(2)} mm` : `${value.toPrecision(1)}`;
      tick.style.left = `${(80 * decade) / DECADES}%`;
      ticks.append(tick);
    }
    const caption = document.createElement('p');
    caption.className = 'hint';
    caption.textContent = `How far each piece sags under its own weight, standing or lying (mm, each step ten times more). ` +
      `Over ${limit.toFixed(1)} mm it is weak (red); this card's worst is ${strength.worstDeflectionMm.toPrecision(2)} mm.`;
    scale.append(bar, ticks, caption);
    element.append(scale);
  }
  const swatches = [];
  if (layers.changes)
    swatches.push(['left out', BAND_COLOURS.dropped], ['flattened', BAND_COLOURS.flattened], ['simplified to a box', BAND_COLOURS.fallback]);
  if (layers.weak) swatches.push(['weak piece', WEAK_COLOUR]);
  for (const [text, colour] of swatches) {
    const item = document.createElement('span');
    item.className = 'legend-swatch';
    const chip = document.createElement('i');
    chip.style.backgroundColor = rgb(colour);
    item.append(chip, text);
    element.append(item);
  }
  element.hidden = element.childElementCount === 0;
}
