// Nothing is lost: option changes can be undone and redone (buttons, Ctrl+Z, Ctrl+Shift+Z,
// Ctrl+Y), and the options and the last model are saved (persistence.js) and restored on load.
import { OptionHistory } from './history.js';
import { clearOptionsError, readOptions, validateOptions, watchOptions, writeOptions } from './options-form.js';
import { loadSaved, saveModel, saveOptions } from './persistence.js';

const $ = (id) => document.getElementById(id);
let history = null;
let onOptionsChange = () => {};

function updateButtons() {
  $('undo').disabled = !history.canUndo;
  $('redo').disabled = !history.canRedo;
}

function apply(state) {
  if (!state) return;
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
  watchOptions((state) => {
    if (!history.commit(state)) return;
    saveOptions(state);
    updateButtons();
    onOptionsChange();
  });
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
