// <popcard-designer src="model.glb" card="auto|a4|a4-short|...">: the card designer as a custom
// element for other pages. It designs the model in its own engine worker and shows the card in
// 3D with an opening slider and the engine's verdict; `design` and `error` events tell the
// host page the outcome. The worker and the wasm are found relative to this module's URL, so
// the element works from whatever path the host serves it.
import { CardView } from './card-view.js';
import { DEFAULT_CARD } from './card-sizes.js';
import { colourCanvas } from './colour-surface.js';
import { EngineClient } from './engine-client.js';
import { renderVerdict } from './verdict.js';

// The option fields the engine reads, by section; anything else is named as an error rather
// than silently ignored (the engine skips unknown fields). Fields are finite numbers unless
// FIELD_RULES says otherwise.
const OPTION_FIELDS = {
  card: ['widthMm', 'backHeightMm', 'floorDepthMm'],
  placement: ['yawDeg', 'tiltDeg', 'scale', 'fitMargin'],
  maps: ['pitchMm'],
  design: ['minPatchWidthMm', 'gapMm', 'minFoldLengthMm', 'supportWidthMm', 'vFolds'],
  colour: ['use', 'pitchMm', 'shading', 'background'],
};

// Fields that are not plain numbers: a check and what to say when it fails.
const FIELD_RULES = {
  'colour.use': [(v) => v === 'auto' || typeof v === 'boolean', "'auto', true or false"],
  'colour.background': [(v) => typeof v === 'string' && /^#[0-9a-fA-F]{6}$/.test(v), "a colour '#rrggbb'"],
  'design.vFolds': [(v) => v === 'off' || v === 'auto', "'off' or 'auto' (slanted folds where they help)"],
};

function invalid(message) {
  return { code: 'InvalidArgument', message };
}

// A card preset's name or 'auto'; the engine knows the presets and refuses an unknown name,
// listing the known ones (cardPresets() of the engine).
function checkCardName(name, where) {
  if (typeof name !== 'string' || !/^[a-z0-9-]+$/.test(name))
    throw invalid(`${where} must be 'auto' or a card preset's name such as 'a4', got '${name}'`);
  return name;
}

/**
 * Checks design options and returns them as the engine takes them: the sections of
 * OPTION_FIELDS with finite numbers (colour.use 'auto', true or false; colour.background
 * '#rrggbb'), where `card` may also be a preset's name ('a4', ...) or 'auto'.
 * Throws {code: 'InvalidArgument', message} naming the first bad field.
 */
export function engineOptions(options) {
  if (options === undefined) return {};
  if (typeof options !== 'object' || options === null || Array.isArray(options))
    throw invalid('options must be an object');
  const result = {};
  for (const [section, value] of Object.entries(options)) {
    if (!Object.hasOwn(OPTION_FIELDS, section))
      throw invalid(`options.${section} is not an option (expected ${Object.keys(OPTION_FIELDS).join(', ')})`);
    if (section === 'card' && typeof value === 'string') {
      result.card = checkCardName(value, 'options.card');
      continue;
    }
    if (typeof value !== 'object' || value === null || Array.isArray(value))
      throw invalid(`options.${section} must be an object`);
    result[section] = {};
    for (const [field, number] of Object.entries(value)) {
      if (!OPTION_FIELDS[section].includes(field))
        throw invalid(`options.${section}.${field} is not an option (expected ${OPTION_FIELDS[section].join(', ')})`);
      const rule = FIELD_RULES[`${section}.${field}`];
      if (rule) {
        if (!rule[0](number)) throw invalid(`options.${section}.${field} must be ${rule[1]}, got ${JSON.stringify(number)}`);
      } else if (typeof number !== 'number' || !Number.isFinite(number))
        throw invalid(`options.${section}.${field} must be a finite number, got ${typeof number === 'number' ? number : typeof number}`);
      result[section][field] = number;
    }
  }
  return result;
}

/** What a host page needs to know about a plan without walking it. */
function planSummary(plan) {
  return {
    widthMm: plan.widthMm, backHeightMm: plan.backHeightMm, floorDepthMm: plan.floorDepthMm,
    patchCount: plan.patches.length, foldCount: plan.folds.length, cutCount: plan.cuts.length,
  };
}

// The style-src 'self' policy the element is meant to run under forbids <style> elements, so
// the shadow styles are a constructed stylesheet.
const styles = new CSSStyleSheet();
styles.replaceSync(`
  :host { display: flex; flex-direction: column; height: 420px; min-height: 240px;
          font: 14px/1.4 system-ui, sans-serif; color: #2b2620; background: #eee9df;
          border-radius: 6px; overflow: hidden; }
  :host([hidden]) { display: none; }
  .stage { position: relative; flex: 1; min-height: 0; }
  canvas { display: block; width: 100%; height: 100%; outline: none; }
  .status { position: absolute; inset: auto 0 0 0; margin: 0; padding: 6px 10px;
            background: rgb(238 233 223 / 0.85); }
  .status:empty { display: none; }
  .status.error { color: #9b2016; }
  .bar { display: flex; align-items: center; gap: 8px; padding: 6px 10px; background: #f7f4ee;
         flex-wrap: wrap; }
  .bar input { flex: 1; min-width: 80px; }
  output { min-width: 3.5em; font-variant-numeric: tabular-nums; }
  .verdict { margin: 0; flex-basis: 100%; display: flex; flex-direction: column; }
  .verdict-headline { font-weight: 600; }
  .verdict.good .verdict-headline { color: #1f6b35; }
  .verdict.fair .verdict-headline { color: #8a5300; }
  .verdict.poor .verdict-headline { color: #9b2016; }
`);

const TEMPLATE = `
  <div class="stage">
    <canvas part="card" tabindex="0" aria-label="The pop-up card: drag to orbit, scroll to zoom"></canvas>
    <p class="status" role="status" aria-live="polite"></p>
  </div>
  <div class="bar" part="controls">
    <label for="opening">Opening</label>
    <input id="opening" type="range" min="0" max="180" step="1" value="90" aria-describedby="opening-value">
    <output id="opening-value" for="opening">90°</output>
    <p class="verdict" part="verdict" aria-live="polite"></p>
  </div>`;

export class PopcardDesigner extends HTMLElement {
  static observedAttributes = ['src', 'card'];

  #engine = null;
  #cardView = null;
  #model = null;        // {name, bytes, options}: what the card attribute re-designs
  #queue = Promise.resolve();
  #attributeRun = 0;    // newer src/card changes supersede older ones still waiting
  #status = 'idle';
  #report = null;

  constructor() {
    super();
    const root = this.attachShadow({ mode: 'open' });
    root.adoptedStyleSheets = [styles];
    root.innerHTML = TEMPLATE;
    const opening = root.getElementById('opening');
    opening.addEventListener('input', () => {
      root.getElementById('opening-value').textContent = `${opening.value}°`;
      this.#cardView?.setAngle(Number(opening.value));
    });
  }

  /** 'idle', 'designing', 'ready' or 'error'. */
  get status() { return this.#status; }

  /** The engine's report of the card on show (foldable, stable, counts), or null. */
  get report() { return this.#report; }

  connectedCallback() {
    if (!this.#cardView) {
      this.#cardView = new CardView(this.shadowRoot.querySelector('canvas'));
      this.#cardView.setAngle(Number(this.shadowRoot.getElementById('opening').value));
    }
    if (this.hasAttribute('src') && this.#attributeRun === 0) this.#designFromAttributes(true);
  }

  attributeChangedCallback(name, oldValue, newValue) {
    if (!this.isConnected || oldValue === newValue) return;
    if (name === 'src' || this.#model || this.hasAttribute('src')) this.#designFromAttributes(name === 'src');
  }

  /**
   * Designs a model given as GLB/glTF bytes and shows it. options: the engine's design options
   * (card may be 'auto' or a preset's name; without it the card attribute decides); exports:
   * formats ('svg', 'fold', ...) to export from this very design, with exportOptions; onProgress
   * receives {stage, fraction}. Resolves to {report, plan, stats, files: {format: Uint8Array}};
   * rejects with {code, message}. Requests run in order, each with its exports.
   */
  designModel(bytes, { name = 'model', options, exports = [], exportOptions = {}, onProgress } = {}) {
    return this.#enqueue(async () => {
      let model;
      try {
        if (!(bytes instanceof ArrayBuffer)) throw invalid('bytes must be an ArrayBuffer');
        model = { name, bytes, options: engineOptions(options) };
      } catch (error) {
        throw this.#fail(error, name);
      }
      return this.#design(model, onProgress, exports, exportOptions);
    });
  }

  /** A template of the card on show, as exportFile of the engine (Uint8Array). */
  exportFile(format, options = {}) {
    return this.#enqueue(() => this.#engineClient().call('exportFile', [format, options]));
  }

  #engineClient() {
    this.#engine ??= new EngineClient(new URL('./engine-worker.js', import.meta.url));
    return this.#engine;
  }

  // Runs tasks one after another: exportFile works on the engine's last design, so nothing may
  // run between a design and its exports.
  #enqueue(task) {
    const result = this.#queue.then(task);
    this.#queue = result.catch(() => {});
    return result;
  }

  #designFromAttributes(reload = false) {
    const run = ++this.#attributeRun;
    this.#enqueue(async () => {
      if (run !== this.#attributeRun) return;
      let model = this.#model;
      if (reload || !model) {
        const src = this.getAttribute('src');
        this.#setStatus('designing', 'Loading the model…');
        try {
          model = { name: src, bytes: await fetchModel(src), options: {} };
        } catch (error) {
          throw this.#fail(error, src);
        }
        if (run !== this.#attributeRun) return;
      }
      await this.#design(model);
    }).catch(() => {});  // already reported as an error event
  }

  // Designs `model` and shows it; only a model that designs becomes the one the card
  // attribute re-designs, as the page keeps the last good model.
  async #design(model, onProgress, exports = [], exportOptions = {}) {
    try {
      const cardName = this.getAttribute('card') ?? DEFAULT_CARD;
      const options = { card: checkCardName(cardName, 'the card attribute'), ...model.options };
      this.#setStatus('designing', 'Designing the card…');
      const engine = this.#engineClient();
      const bytes = model.bytes.slice(0);
      const progress = (update) => {
        onProgress?.(update);
        this.dispatchEvent(new CustomEvent('progress', { detail: update }));
      };
      const result = await engine.call('design', [bytes, options], [bytes], progress);
      const files = {};
      for (const [index, format] of exports.entries()) {
        progress({ stage: 'export', fraction: index / exports.length });
        files[format] = await engine.call('exportFile', [format, exportOptions]);
      }
      if (exports.length > 0) progress({ stage: 'export', fraction: 1 });
      this.#cardView.show(result.plan, result.motion);
      this.#cardView.setColour(colourCanvas(result.plan, await engine.call('colourMap', [])));
      this.#showVerdict(result.report);
      this.#report = result.report;
      this.#model = model;
      this.#setStatus('ready', '');
      const detail = { name: model.name, report: result.report, plan: planSummary(result.plan), stats: result.stats };
      this.dispatchEvent(new CustomEvent('design', { detail, bubbles: true }));
      return { ...detail, files };
    } catch (error) {
      throw this.#fail(error, model.name);
    }
  }

  /** Shows a failure and fires the error event; returns it as {code, message}. */
  #fail(failure, modelName) {
    const error = { code: failure?.code ?? 'Internal', message: failure?.message ?? String(failure) };
    this.#setStatus('error', `Could not design ${modelName}: ${error.message}`);
    this.dispatchEvent(new CustomEvent('error', { detail: error, bubbles: true }));
    return error;
  }

  #setStatus(status, text) {
    this.#status = status;
    const line = this.shadowRoot.querySelector('.status');
    line.textContent = text;
    line.classList.toggle('error', status === 'error');
  }

  #showVerdict(report) {
    renderVerdict(this.shadowRoot.querySelector('.verdict'), report);
  }
}

async function fetchModel(src) {
  let response;
  try {
    response = await fetch(new URL(src, document.baseURI));
  } catch (failure) {
    throw { code: 'FetchFailed', message: `could not fetch ${src}: ${failure.message}` };
  }
  if (!response.ok) throw { code: 'FetchFailed', message: `could not fetch ${src}: HTTP ${response.status}` };
  return response.arrayBuffer();
}

if (!customElements.get('popcard-designer')) customElements.define('popcard-designer', PopcardDesigner);
