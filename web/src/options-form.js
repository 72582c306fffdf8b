// The options panel: reads and writes its controls as one plain state object (what undo, redo
// and the saved work hold), checks it with messages that say what to change, and turns it into
// the engine's options.
import { DEFAULT_CARD, cardOption } from './card-sizes.js';

export const DEFAULT_OPTIONS = {
  size: DEFAULT_CARD, widthMm: 277, heightMm: 190, paper: 'cardstock-250', yawDeg: 0,
  autoScale: true, scale: 1000, minPatchWidthMm: 2, pitchMm: 0.5, construction: 'auto', vFolds: 'auto', colour: true,
};

const ENGINE_SUPPORT_WIDTH_MM = 3;  // DesignOptions.supportWidthMm's default (design.h)
const $ = (id) => document.getElementById(id);

/** The current state of the controls. */
export function readOptions() {
  return {
    size: $('card-size').value,
    widthMm: $('card-width').valueAsNumber,
    heightMm: $('card-height').valueAsNumber,
    paper: $('paper').value,
    yawDeg: Number($('yaw').value),
    autoScale: $('auto-scale').checked,
    scale: $('scale').valueAsNumber,
    minPatchWidthMm: $('min-patch').valueAsNumber,
    pitchMm: Number($('pitch').value),
    construction: $('construction').value,
    vFolds: $('v-folds').value,
    colour: $('colour').checked,
  };
}

function selectValue(id, value, fallback) {
  const known = [...$(id).options].some((option) => option.value === String(value));
  $(id).value = String(known ? value : fallback);
}

/** Sets the controls from a state (saved or from the history); unknown choices keep defaults. */
export function writeOptions(state) {
  const options = { ...DEFAULT_OPTIONS, ...state };
  selectValue('card-size', options.size, DEFAULT_OPTIONS.size);
  selectValue('paper', options.paper, DEFAULT_OPTIONS.paper);
  selectValue('pitch', options.pitchMm, DEFAULT_OPTIONS.pitchMm);
  selectValue('construction', options.construction, DEFAULT_OPTIONS.construction);
  selectValue('v-folds', options.vFolds, DEFAULT_OPTIONS.vFolds);
  $('card-width').value = String(options.widthMm);
  $('card-height').value = String(options.heightMm);
  $('yaw').value = String(options.yawDeg);
  $('auto-scale').checked = options.autoScale;
  $('scale').value = String(options.scale);
  $('min-patch').value = String(options.minPatchWidthMm);
  $('colour').checked = options.colour !== false;
  syncDependents();
}

function syncDependents() {
  $('custom-size').hidden = $('card-size').value !== 'custom';
  $('yaw-value').textContent = `${$('yaw').value}°`;
  $('scale').disabled = $('auto-scale').checked;
}

const isMultiple = (value, step) => Math.abs(value / step - Math.round(value / step)) < 1e-9;

/** The card in the engine's terms: a preset or 'auto', or the open card, back and floor each half the height. */
function cardSize(state) {
  return cardOption(state.size, state.widthMm, state.heightMm);
}

/** What is wrong with a state, in words that say what to enter, or null when it is usable. */
export function validateOptions(state) {
  if (state.size === 'custom') {
    if (!Number.isFinite(state.widthMm) || state.widthMm < 20 || state.widthMm > 2000)
      return 'Card width must be a number from 20 to 2000 mm.';
    if (!Number.isFinite(state.heightMm) || state.heightMm < 20 || state.heightMm > 4000)
      return 'Card height must be a number from 20 to 4000 mm (the back and the floor are half each).';
    if (!isMultiple(state.heightMm / 2, state.pitchMm))
      return `Card height must be a multiple of ${2 * state.pitchMm} mm at this detail, so that the middle fold lies on the grid (e.g. ${2 * state.pitchMm * Math.round(state.heightMm / (2 * state.pitchMm))} mm).`;
  }
  if (!state.autoScale && (!Number.isFinite(state.scale) || state.scale <= 0 || state.scale > 1e6))
    return 'Scale must be a positive number (1000 shows a model made in metres at true size).';
  if (!Number.isFinite(state.minPatchWidthMm) || state.minPatchWidthMm < state.pitchMm || state.minPatchWidthMm > 50)
    return `Smallest piece must be from ${state.pitchMm} mm (the detail) to 50 mm.`;
  return null;
}

/**
 * Whether two states design the same card: they differ at most in whether the colours show,
 * which the engine's design does not depend on (it keeps the colour map either way).
 */
export function sameCard(a, b) {
  return Object.keys(DEFAULT_OPTIONS).every((key) => key === 'colour' || a[key] === b[key]);
}

/** The engine's options (wasm/index.d.ts Options) for a valid state. */
export function engineOptions(state) {
  return {
    card: { ...cardSize(state), paper: state.paper },
    placement: { yawDeg: state.yawDeg, scale: state.autoScale ? 0 : state.scale },
    maps: { pitchMm: state.pitchMm },
    // Legs and beams may not be narrower than the smallest piece; below the engine's default
    // support width (3 mm) that default stands.
    design: {
      minPatchWidthMm: state.minPatchWidthMm,
      supportWidthMm: Math.max(ENGINE_SUPPORT_WIDTH_MM, state.minPatchWidthMm),
      construction: state.construction,
      vFolds: state.vFolds,
    },
  };
}

/**
 * Calls onCommit(state, control) whenever the visitor finishes changing an option (`control` is
 * the one changed, or null) and the result is valid; an invalid one shows its message (and
 * marks the control) instead.
 */
export function watchOptions(onCommit) {
  const message = $('options-error');
  const check = (control) => {
    syncDependents();
    const state = readOptions();
    const problem = validateOptions(state);
    message.hidden = problem === null;
    message.textContent = problem ?? '';
    for (const input of $('options-form').querySelectorAll('input, select')) input.removeAttribute('aria-invalid');
    if (problem) {
      control?.setAttribute('aria-invalid', 'true');
      return;
    }
    onCommit(state, control);
  };
  $('options-form').addEventListener('change', (event) => check(event.target));
  $('yaw').addEventListener('input', syncDependents);
  $('options-form').addEventListener('submit', (event) => {
    event.preventDefault();
    check(null);
  });
}

/** Clears any validation message, e.g. after undo put back a valid state. */
export function clearOptionsError() {
  $('options-error').hidden = true;
  for (const input of $('options-form').querySelectorAll('[aria-invalid]')) input.removeAttribute('aria-invalid');
}
