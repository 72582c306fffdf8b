// Nothing is lost: option changes can be undone and redone (buttons, Ctrl+Z, Ctrl+Shift+Z,
// Ctrl+Y), and the options and the last model are saved (persistence.js) and restored on load.
// The moves of one slider gesture (a drag, or arrow keys pressed in a row) are one undo step.
import { OptionHistory } from './history.js';
import { clearOptionsError, DEFAULT_OPTIONS, readOptions, validateOptions, watchOptions, writeOptions } from './options-form.js';
import { loadSaved, saveModel, saveOptions } from './persistence.js';

const $ = (id) => document.getElementById(id);
let history = null;
let onOptionsChange = () => {};
// A slider's changes less than this apart belong to one gesture: one undo step.
const GESTURE_GAP_MS = 1500;
let lastSlide = null;  // {id, at} of the last slider change, while its gesture may go on
let sliderHeld = null;  // the slider under a pressed pointer

function updateButtons() {
  $('undo').disabled = !history.canUndo;
  $('redo').disabled = !history.canRedo;
}

function apply(state) {
  if (!state) return;
  lastSlide = null;
  writeOptions(state);
  clearOptionsError();
  saveOptions(state);
  updateButtons();
  onOptionsChange();
}

// Text and number fields keep the browser's own undo of what is being typed.
function isTypingField(element) {
  return element instanceof HTMLInputElement && !['checkbox', 'radio', 'range', 'button'].includes(element.type);
}

/** Calls onChange() after every committed, undone or redone option change. */
export function watchOptionState(onChange) {
  onOptionsChange = onChange;
  history = new OptionHistory(readOptions());
  watchOptions((state, control) => {
    const now = performance.now();
    const slider = control?.type === 'range' ? control.id : null;
    const sameGesture = slider !== null && lastSlide?.id === slider && (sliderHeld === slider || now - lastSlide.at < GESTURE_GAP_MS);
    lastSlide = slider === null ? null : { id: slider, at: now };
    if (!(sameGesture ? history.amend(state) : history.commit(state))) return;
    saveOptions(state);
    updateButtons();
    onOptionsChange();
  });
  for (const slider of $('options-form').querySelectorAll('input[type=range]')) {
    slider.addEventListener('pointerdown', () => { sliderHeld = slider.id; });
    slider.addEventListener('pointerup', () => { sliderHeld = null; });
  }
  $('undo').addEventListener('click', () => apply(history.undo()));
  $('redo').addEventListener('click', () => apply(history.redo()));
  window.addEventListener('keydown', (event) => {
    if (!(event.ctrlKey || event.metaKey) || event.altKey || isTypingField(event.target)) return;
    const key = event.key.toLowerCase();
    if (key === 'z' && !event.shiftKey) apply(history.undo());
    else if ((key === 'z' && event.shiftKey) || key === 'y') apply(history.redo());
    else return;
    event.preventDefault();
  });
  updateButtons();
}

/**
 * Puts back the saved options (before the first design) and resolves to the saved model
 * {name, bytes} to load instead of the sample, or null.
 */
export async function restoreSavedWork() {
  const saved = await loadSaved();
  if (saved?.options && validateOptions({ ...readOptions(), ...saved.options }) === null) {
    writeOptions(saved.options);
    history.reset(readOptions());
    updateButtons();
  }
  return saved?.name && saved.bytes ? { name: saved.name, bytes: saved.bytes } : null;
}

/** Saves a model that loaded and designed well, as the one to restore next time. */
export function rememberModel(name, buffer) {
  return saveModel(name, buffer);
}

const PLACEMENT = ['yawDeg', 'autoScale', 'scale'];

/**
 * A new model starts from the default placement (turn, fit and scale); card size, paper and
 * the other options stay the visitor's. Records the change as one undo step, without designing.
 * Returns whether anything changed.
 */
export function resetPlacement() {
  const state = readOptions();
  const placed = { ...state, ...Object.fromEntries(PLACEMENT.map((key) => [key, DEFAULT_OPTIONS[key]])) };
  if (!history.commit(placed)) return false;
  lastSlide = null;
  writeOptions(placed);
  clearOptionsError();
  saveOptions(placed);
  updateButtons();
  return true;
}

/**
 * Puts the controls back to `state` (the options of the card on show, after the design of other
 * options was cancelled or a new model failed), without designing: an undo of the step that led
 * away from it when there was one.
 */
export function revertOptions(state) {
  lastSlide = null;
  if (!history.revertTo(state)) return;
  writeOptions(state);
  clearOptionsError();
  saveOptions(state);
  updateButtons();
}
