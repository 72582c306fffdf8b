// The page: loads the built-in sample, then any model the visitor picks or drops; the engine
// (in a worker) designs the card, the views show the model, the card at any opening angle and
// the flat template, and the templates download from the same engine. A new design runs on a
// fresh engine: the card on show, its name and its downloads stay usable until it succeeds,
// and a design that fails or is cancelled (Cancel, Esc) leaves them as they were.
import { CardView } from './card-view.js';
import { colourCanvas } from './colour-surface.js';
import { DesignProgress } from './design-progress.js';
import { DesignEngines } from './engine-client.js';
import { fillList, Findings } from './findings.js';
import { drawMaps } from './maps-view.js';
import { decodeWithThree, fetchSameOrigin, formatOfName, modelFromFiles, needsThreeDecoding } from './model-input.js';
import { engineOptions, readOptions, sameCard } from './options-form.js';
import { TemplateZoom } from './template-zoom.js';
import { renderFoldVerdict, renderVerdict } from './verdict.js';
import { ModelViewer } from './viewer.js';
import { rememberModel, resetPlacement, restoreSavedWork, revertOptions, watchOptionState } from './work-state.js';

const FIRST_SAMPLE = 'bunny.glb';
const MAX_FILE_BYTES = 512 * 1024 * 1024;
const FILE_TYPES = {
  pdf: ['application/pdf', '.pdf'], svg: ['image/svg+xml', '.svg'], 'cut-svg': ['image/svg+xml', '-cut.svg'],
  dxf: ['application/dxf', '.dxf'], fold: ['application/json', '.fold'], glb: ['model/gltf-binary', '.glb'],
};

const $ = (id) => document.getElementById(id);
const engine = new DesignEngines(new URL('./engine-worker.js', import.meta.url));
const viewer = new ModelViewer($('view'));
const cardView = new CardView($('card-view'));
const progress = new DesignProgress($('progress-bar'), $('progress'), $('design-status'));
const findings = new Findings(engine, cardView);
const templateZoom = new TemplateZoom();
// What the card view shows, for tests and the curious: the patch poses on show, the outline as
// it stands (mm), and the engine's own poseAt on the card on show (wasm poseAt, unsampled).
Object.assign($('card-view'), {
  patchPoses: () => cardView.patchPoses(),
  pointsMm: () => cardView.pointsMm(),
  enginePoseAt: (angleDeg) => engine.call('poseAt', [angleDeg]).then((pose) => Array.from(pose)),
});

// A model: {name, buffer, mesh: three.js-decoded {object, positions, indices} or null, object:
// what the model view shows}.
let currentModel = null;  // the model being designed, or the one on show
let shownModel = null;    // the model whose card is on show
let shownOptions = null;  // the options its card was designed with
let currentMaps = null;
let templateUrl = null;
let shownColour = null;   // {plan, map}: the colour map of the card on show (null map: none)
let shownReport = null;
let designRun = 0;
let loadRun = 0;

// What to tell a visitor for each engine error code: what is wrong and what to try.
const ADVICE = {
  BadMagic: 'This is not a glTF model. Choose a .glb, .gltf, .obj, .stl or .ply file.',
  BadVersion: 'This glTF file is from an old version of the format. Re-export it as glTF 2.0.',
  Truncated: 'The file is incomplete, perhaps an interrupted download. Download or export it again.',
  ParseError: 'The file is damaged or not valid glTF. Re-export it from your 3D program.',
  MissingBuffer: 'The model keeps its geometry in a separate file. Export it as a single .glb file.',
  IndexOutOfRange: 'The model refers to data that is not in the file. Re-export it from your 3D program.',
  NonFiniteVertex: 'The model contains broken coordinates (NaN or infinity). Repair or re-export it.',
  RecursiveNodes: 'The model\'s node hierarchy loops back on itself. Re-export it.',
  NoScene: 'The file holds no scene to show. Check that the export included your objects.',
  NoTriangles: 'Nothing of the model can stand out of the card: it has no surfaces (only points or lines), or it is ' +
    'flat and lies against the back or is seen edge-on. Choose a solid model, or turn or tilt a flat one.',
  TooLarge: 'The model is too large. Simplify it (fewer triangles) and try again.',
  UnsupportedFeature: 'The model uses a feature Popcard cannot read yet.',
  InvalidArgument: 'An option is out of range. Reset the options and try again.',
};

// The same for a FOLD file (a crease pattern from Popcard or another origami program).
const FOLD_ADVICE = {
  ParseError: 'This is not a FOLD file Popcard can read: it needs vertices_coords, edges_vertices, ' +
    'edges_assignment and faces_vertices. Save it again from your origami program.',
  UnsupportedFeature: 'Popcard could not work out from the creases alone how the card stands. Save the file ' +
    'with its folded form (a frame of class "foldedForm"), as Popcard\'s own FOLD files have.',
};

/**
 * Shows what went wrong with `fileName` over the card view, where the visitor is looking, and
 * says which card is still on show; `failed` says what could not be done with it.
 */
function showError(fileName, error, failed = 'make a card from') {
  if (error?.code === 'Cancelled') return;  // a newer run replaced this one
  const box = $('error');
  box.hidden = false;
  box.replaceChildren();
  const title = document.createElement('strong');
  title.textContent = `Could not ${failed} ${fileName}`;
  const what = document.createElement('p');
  what.textContent = error.message ?? String(error);
  const advice = document.createElement('p');
  advice.textContent = error.advice ?? ADVICE[error.code] ?? 'Try another file.';
  box.append(title, what, advice);
  if (shownModel) {
    const kept = document.createElement('p');
    kept.className = 'kept';
    kept.textContent = `The card on show is still the one of ${shownModel.name}; its downloads work.`;
    box.append(kept);
  }
  const dismiss = document.createElement('button');
  dismiss.type = 'button';
  dismiss.textContent = 'Dismiss';
  dismiss.addEventListener('click', () => { box.hidden = true; $('card-view').focus(); });
  box.append(dismiss);
  progress.hide();
  document.body.dataset.status = 'error';
  // The card may be out of sight (a phone, or the views scrolled): bring the message to the visitor.
  box.closest('.card-panel').scrollIntoView({ block: 'nearest' });
  box.scrollIntoView({ block: 'nearest' });
}

function hideError() {
  $('error').hidden = true;
}

/** A short notice under the model's name (e.g. that the placement went back to the defaults). */
function showNotice(text) {
  $('placement-notice').hidden = !text;
  $('placement-notice').textContent = text ?? '';
}

function showStats(stats) {
  const size = stats.boundsMax.map((max, axis) => max - stats.boundsMin[axis]);
  const rows = [
    ['Triangles', stats.triangleCount.toLocaleString('en')],
    ['Vertices', stats.vertexCount.toLocaleString('en')],
    ['Parts', String(stats.partCount)],
    ['Size (m)', size.map((v) => v.toPrecision(3)).join(' × ')],
  ];
  if (stats.degenerateTrianglesDropped > 0)
    rows.push(['Dropped', `${stats.degenerateTrianglesDropped} zero-area triangles`]);
  fillList($('stats'), rows);
}

// A hand-crafting estimate: a craft knife covers about 8 mm of cut per second with care, and
// each fold takes about 5 s to score and crease.
function craftMinutes(report) {
  return Math.max(1, Math.round((report.totalCutLengthMm / 8 + report.foldCount * 5) / 60));
}

// The engine's fidelity metrics (0 % = exact). They are strict: a surface cell counts as
// different when it is more than 1 mm off, an outline pixel when it is more than 2 pixels off.
function differences(fidelity) {
  const percent = (value) => `${value.toFixed(0)} %`;
  return `outlines ${percent(fidelity.contourDifferenceFrontPercent)} from in front, `
    + `${percent(fidelity.contourDifference45Percent)} at 45°; surface ${percent(fidelity.surfaceDifferencePercent)}`;
}

// Intersection over union of the silhouettes (1 = the same outline), as a percentage.
function silhouettes(fidelity) {
  const percent = (value) => `${(100 * value).toFixed(0)} %`;
  return `${percent(fidelity.silhouetteAgreementFront)} from in front, ${percent(fidelity.silhouetteAgreement45)} at 45°`;
}

// Which card, whether the engine picked it, and how much of what the closed card holds the
// model fills. A preset's option text names its size.
function cardUsed(report, plan) {
  const { cardPreset, cardPresetAuto, boundUsedPercent } = report.placement;
  const option = cardPreset === null ? null : $('card-size').querySelector(`option[value="${cardPreset}"]`);
  const card = option?.textContent ?? `${cardPreset ?? 'custom'} (${plan.widthMm} × ${plan.backHeightMm} + ${plan.floorDepthMm} mm)`;
  return `${card}${cardPresetAuto ? ', best for the model' : ''}; the model fills ${boundUsedPercent.toFixed(0)} % of what the closed card holds`;
}

// Specks are segments smaller than the narrowest piece of card: the report counts them apart
// from the parts it lists as left out.
function partsShown(report) {
  const shown = `${report.featuresShownPercent.toFixed(0)} % of each, on average`;
  if (report.specksNotShown === 0) return shown;
  return `${shown}; ${report.specksNotShown} specks (${report.specksNotShownMm2.toFixed(0)} mm²) too small to show`;
}

// What the printed side carries: the model's colours and where they come from, or why not.
function colourSummary(colour) {
  const sources = [['texture', 'its texture'], ['factor', 'its base colour'], ['vertexColours', 'its vertex colours']]
    .filter(([key]) => colour?.[key]).map(([, name]) => name);
  if (!colour?.used) return colour?.warning ? `left off: ${colour.warning}` : 'none in the model (plain card)';
  return showsColour() ? `printed, from ${sources.join(' and ') || 'the model'}` : 'off (plain card)';
}

// How many v-structures (slanted pieces on folds at an angle to the middle fold) the card has.
function slantedFolds(report) {
  if ((shownOptions ?? readOptions()).vFolds !== 'auto') return 'off';
  const count = report.vStructureCount ?? 0;
  return count === 0 ? 'none helped this model' : `${count} v-shaped ${count === 1 ? 'piece' : 'pieces'} for slanted faces`;
}

function showReport(report, plan) {
  shownReport = report;
  renderVerdict($('verdict'), report);
  const supports = report.legCount + report.beamCount;
  fillList($('report'), [
    ['Foldable', report.foldable ? 'yes' : 'no'],
    ['Stable', report.stable ? 'yes' : 'no'],
    ['Cuts', `${report.cutCount} (${(report.totalCutLengthMm / 10).toFixed(0)} cm)`],
    ['Folds', `${report.foldCount} (${(report.totalFoldLengthMm / 10).toFixed(0)} cm)`],
    ['Pieces', String(report.patchCount)],
    ['Supports added', String(supports)],
    ['Built from', report.construction === 'boxes' ? 'boxes' : 'steps'],
    ['Slanted folds', slantedFolds(report)],
    ['Card', cardUsed(report, plan)],
    ['Differs from the model', differences(report.fidelity)],
    ['Silhouette agreement', silhouettes(report.fidelity)],
    ['Parts shown', partsShown(report)],
    ['By hand', `about ${craftMinutes(report)} min to cut and fold`],
    ['Colours', colourSummary(report.colour)],
  ]);
}

/** Whether the card on show prints its model's colours (the toggle, and a map to print). */
function showsColour() {
  return Boolean(shownColour?.map) && (shownOptions ?? readOptions()).colour !== false;
}

/** The colour toggle changed only: the card stays, its colours show or go, without designing. */
async function applyColourToggle(state) {
  shownOptions = state;
  cardView.setColour(showsColour() ? colourCanvas(shownColour.plan, shownColour.map) : null);
  showReport(shownReport);
  await showTemplate();
}

function currentOptions() {
  return engineOptions(readOptions());
}

// Templates carry the model's file name, as the CLI's do, so both give the same files: the
// model of the card on show, which a design in progress does not change.
function templateTitle() {
  return shownModel.name.replace(/ \(sample\)$/, '');
}

// The print SVG as it prints; a card larger than the paper has none (the PDF and print SVG
// refuse it, naming the sizes), so the preview shows its cutting SVG, at full size, instead.
async function templateSvg() {
  try {
    $('template-heading').textContent = 'Template (as it prints)';
    return await engine.call('exportFile', ['svg', { title: templateTitle(), colour: showsColour() }]);
  } catch (error) {
    if (error?.code !== 'TooLarge') throw error;
    $('template-heading').textContent = 'Template (larger than the paper: the cutting lines)';
    return engine.call('exportFile', ['cut-svg']);
  }
}

async function showTemplate() {
  const svg = await templateSvg();
  if (templateUrl) URL.revokeObjectURL(templateUrl);
  templateUrl = URL.createObjectURL(new Blob([svg], { type: 'image/svg+xml' }));
  $('template').src = templateUrl;
  $('template').hidden = false;
  $('template-placeholder').hidden = true;
  $('template-open').disabled = false;
}

function setDownloadsEnabled(enabled) {
  for (const button of $('downloads').querySelectorAll('button')) button.disabled = !enabled;
}

// glTF goes to the engine as it is; what the engine cannot read (Draco, meshopt) is decoded
// with three.js once and designed from arrays, like OBJ, STL and PLY.
async function designModel(engine, model, options, run) {
  const onProgress = (report) => { if (run === designRun) progress.show(report); };
  if (!model.mesh) {
    try {
      return await engine.call('design', [model.buffer.slice(0), options], [], onProgress);
    } catch (error) {
      if (!needsThreeDecoding(error)) throw error;
    }
    onProgress({ stage: 'decode', fraction: 0 });
    model.mesh = await decodeWithThree('gltf', model.buffer);
    // A newer run started while three.js decoded: its design must stay the engine's last one.
    if (run !== designRun) throw { code: 'Cancelled', message: 'a newer run replaced this one' };
  }
  return engine.call('designArrays', [model.mesh.positions, model.mesh.indices, options, model.mesh.colours], [], onProgress);
}

/**
 * Designs the current model with the current options on a fresh engine; a newer run cancels
 * older ones (the engine cannot stop part-way, so its worker is ended). True when this run's
 * card is shown.
 */
async function design() {
  const run = ++designRun;
  const model = currentModel;
  const state = readOptions();
  document.body.dataset.status = 'designing';
  hideError();
  progress.show({ stage: 'load', fraction: 0 });
  try {
    const result = await engine.design((fresh) => designModel(fresh, model, engineOptions(state), run));
    if (run !== designRun) return false;
    shownModel = model;
    shownOptions = state;
    cardView.show(result.plan, result.motion);
    setAngle(Number(angle.value));
    shownColour = { plan: result.plan, map: await engine.call('colourMap', []) };
    if (run !== designRun) return false;
    cardView.setColour(showsColour() ? colourCanvas(result.plan, shownColour.map) : null);
    showReport(result.report, result.plan);
    $('card-name').textContent = `Card of ${model.name}`;
    findings.show(result);
    showStats(result.stats);
    await showTemplate();
    if (run !== designRun) return false;
    // A blank card is an error, not a template: there is nothing to cut out.
    setDownloadsEnabled(!result.report.grade.blank);
    progress.hide();
    document.body.dataset.status = 'ready';
    return true;
  } catch (error) {
    if (run === designRun) showError(model.name, error);
    return false;
  }
}

/** Shows `model` in the model view and names it (the card may still be another model's). */
function presentModel(model) {
  $('model-name').textContent = model.name;
  if (model.object && viewer.object !== model.object) viewer.showObject(model.object);
}

/** Back to the model and options of the card on show, after a new design failed or was cancelled. */
function backToShownCard() {
  if (shownModel && currentModel !== shownModel) {
    currentModel = shownModel;
    currentMaps = null;
    presentModel(shownModel);
  }
  if (shownOptions) revertOptions(shownOptions);
  viewer.setTurn(Number($('yaw').value));
}

/** Stops the design in flight (Cancel, Esc); the card on show stays. False when none runs. */
function cancelDesign() {
  if (document.body.dataset.status !== 'designing') return false;
  designRun++;  // whatever the stopped run still resolves to is ignored
  loadRun++;    // and a model still being read is dropped
  engine.cancel();
  progress.hide();
  const stopped = currentModel;
  backToShownCard();
  document.body.dataset.status = shownModel ? 'ready' : 'cancelled';
  showNotice(shownModel
    ? `Stopped${stopped !== shownModel ? ` designing ${stopped.name}` : ''}: the card on show is still the one of ${shownModel.name}.`
    : 'Stopped. Choose a model or a sample to design a card.');
  return true;
}

/**
 * Loads a model: its name shows at once, and its card replaces the one on show when designed.
 * `restored` (the saved work) keeps the saved placement; any other new model starts from the
 * default placement. `chosen`: the visitor just picked it (file, drop, sample button).
 */
async function loadModel(fileName, buffer, { restored = false, chosen = false } = {}) {
  if (buffer.byteLength === 0) {
    showError(fileName, { code: 'Empty', message: 'The file is empty (0 bytes).',
      advice: 'Choose the model file itself; if it was downloaded or exported, do that again.' });
    return;
  }
  if (buffer.byteLength > MAX_FILE_BYTES) {
    showError(fileName, { code: 'TooLarge', message: `The file has ${(buffer.byteLength / 2 ** 20).toFixed(0)} MiB; the limit is 512 MiB.` });
    return;
  }
  if (/\.fold$/i.test(fileName)) {
    await loadFold(fileName, buffer);
    return;
  }
  const loading = ++loadRun;
  $('model-name').textContent = fileName;
  showNotice(null);
  hideError();
  const format = formatOfName(fileName);
  let mesh = null;
  if (format !== 'gltf') {
    document.body.dataset.status = 'designing';
    progress.show({ stage: 'decode', fraction: 0 });
    try {
      mesh = await decodeWithThree(format, buffer);
    } catch (error) {
      if (loading !== loadRun) return;
      if (shownModel) $('model-name').textContent = shownModel.name;
      showError(fileName, error);
      return;
    }
    if (loading !== loadRun) return;  // a newer model came while this one was read
  }
  const model = { name: fileName, buffer, mesh, object: mesh?.object ?? null };
  currentModel = model;
  currentMaps = null;
  // Stacked (tablet, phone), the card panel is below the model choice: bring its progress and
  // Cancel into sight. Side by side (style.css, from 1101 px) both are on the first screen.
  if (chosen && !matchMedia('(min-width: 1101px)').matches) $('card-view').scrollIntoView({ block: 'center' });
  if (!restored && resetPlacement())
    showNotice('New model: turned back to 0° and fitted to the card. Card size and paper stay as you set them.');
  viewer.setTurn(Number($('yaw').value));
  // The model view shows the new model while its card is designed (glTF is parsed alongside).
  if (model.object) presentModel(model);
  else viewer.parse(buffer.slice(0)).then((object) => {
    model.object = object;
    if (currentModel === model) presentModel(model);
  }, () => {});  // the engine's error says what is wrong with the file
  const designed = await design();
  if (currentModel !== model) return;  // a newer model replaced this one, or it was cancelled
  if (!designed) {
    if (document.body.dataset.status === 'error') {
      backToShownCard();  // keep the last good model (and its placement) for option changes
      showNotice(null);
    }
    return;
  }
  rememberModel(fileName, buffer);
  if (!model.object) {
    model.object = await viewer.parse(buffer.slice(0)).catch(() => null);
    if (model.object && currentModel === model) presentModel(model);
  }
  if ($('maps-debug').open) await showMaps();
}

// The folds the checks name, as indices into plan.folds.
function flaggedFolds(verdict) {
  return [...new Set(verdict.violations.flatMap((violation) => [...violation.folds]))];
}

function showFoldReport(result) {
  const { plan, verdict } = result;
  const range = cardView.openRange;
  fillList($('report'), [
    ['Foldable', verdict.foldable ? 'yes' : 'no'],
    ['Stable', verdict.stable ? 'yes' : `no (${verdict.degreesOfFreedom} ways to move)`],
    ['Checked with', verdict.parallel ? 'the rules for folds parallel to the middle fold' : 'the rules for folds in any direction'],
    ['Opens', range && (range.fromDeg > 0 || range.toDeg < 180) ? `only from ${range.fromDeg}° to ${range.toDeg}°` : 'from closed to flat'],
    ['Pieces', String(plan.patches.length)],
    ['Folds', String(plan.folds.length)],
    ['Cuts', String(plan.cuts.length)],
    ['Card', `${plan.widthMm.toFixed(0)} × ${plan.backHeightMm.toFixed(0)} + ${plan.floorDepthMm.toFixed(0)} mm`],
  ]);
  fillList($('stats'), []);
}

/**
 * Opens a FOLD file: the engine reads it (with or without its folded form), decides it with the
 * checks `popcard check` runs, and its card shows, moving as the engine's motion says, with the
 * folds the checks name marked. A file that cannot be read leaves the card on show as it was.
 */
async function loadFold(fileName, buffer) {
  const run = ++designRun;
  loadRun++;
  document.body.dataset.status = 'designing';
  hideError();
  showNotice(null);
  progress.show({ stage: 'load', fraction: 0 });
  try {
    const result = await engine.design((fresh) => fresh.call('openFold', [buffer.slice(0)]));
    if (run !== designRun) return;
    currentModel = shownModel = { name: fileName, buffer, mesh: null, object: null, fold: true };
    shownOptions = readOptions();
    shownColour = null;
    shownReport = null;
    currentMaps = null;
    $('model-name').textContent = fileName;
    cardView.show(result.plan, result.motion, { flaggedFolds: flaggedFolds(result.verdict), wholeSheet: true });
    cardView.setColour(null);
    setAngle(Number(angle.value));
    renderFoldVerdict($('verdict'), result.verdict, cardView.openRange, result.motionMessage);
    showFoldReport(result);
    $('card-name').textContent = `Card of the crease pattern ${fileName}`;
    findings.showFold(result);
    // The model view shows the card itself standing: a FOLD file has no other model. A card
    // the engine cannot stand at 90 degrees leaves that view as it was; the verdict says why.
    const standing = await engine.call('exportFile', ['glb', { angleDeg: 90 }])
      .then((glb) => viewer.parse(glb.buffer)).catch(() => null);
    if (run !== designRun) return;
    if (standing) viewer.showObject(standing);
    await showTemplate();
    if (run !== designRun) return;
    setDownloadsEnabled(true);
    progress.hide();
    document.body.dataset.status = 'ready';
    rememberModel(fileName, buffer);
  } catch (error) {
    if (run !== designRun) return;
    showError(fileName, { ...error, advice: error.advice ?? FOLD_ADVICE[error.code] }, 'open');
  }
}

async function showMaps() {
  if (!currentModel || currentModel.fold) return;
  if (!currentMaps) {
    const { mesh } = currentModel;
    currentMaps = mesh
      ? await engine.call('analyseArrays', [mesh.positions, mesh.indices, currentOptions()])
      : await engine.call('analyse', [currentModel.buffer.slice(0), currentOptions()]);
  }
  drawMaps($('maps-canvas'), currentMaps, $('maps-mode').value);
  const structure = currentMaps.segments.filter((segment) => !segment.isBase).length;
  $('maps-caption').textContent = `${currentMaps.columns} × ${currentMaps.rows} cells at ` +
    `${currentMaps.pitchMm} mm, ${structure} surface segments`;
  $('maps-debug').dataset.drawn = 'true';
}

async function download(format) {
  const [type, suffix] = FILE_TYPES[format];
  const page = $('card-size').value.startsWith('letter') ? 'letter' : 'a4';
  const bytes = await engine.call('exportFile', [format, { title: templateTitle(), page, colour: showsColour() }]);
  const link = document.createElement('a');
  link.href = URL.createObjectURL(new Blob([bytes], { type }));
  link.download = templateTitle().replace(/\.(glb|gltf|obj|stl|ply|fold)$/i, '') + suffix;
  link.click();
  setTimeout(() => URL.revokeObjectURL(link.href), 10000);
}

// === Controls

const angle = $('angle');
function setAngle(value) {
  angle.value = String(value);
  cardView.setAngle(Number(value));
  // A card that locks on the way shows the angle where it stops.
  const range = cardView.openRange;
  const shown = range ? Math.min(range.toDeg, Math.max(range.fromDeg, value)) : value;
  $('angle-value').textContent = shown === value ? `${Math.round(value)}°` : `${Math.round(shown)}° (stops)`;
}
angle.addEventListener('input', () => setAngle(Number(angle.value)));

let playing = null;
function showPlaying(on) {
  $('play').textContent = on ? '❚❚ Pause' : '▶ Fold';
  $('play').setAttribute('aria-label', on ? 'Pause the folding animation' : 'Play the folding animation');
}
$('play').addEventListener('click', () => {
  if (playing) {
    cancelAnimationFrame(playing);
    playing = null;
    showPlaying(false);
    return;
  }
  // Closed -> open -> flat -> open -> closed over 6 s, then stop at 90; from a pause it goes on
  // where it stopped.
  const angleNow = Number(angle.value);
  const start = performance.now() - (angleNow === 90 ? 0 : (angleNow / 180 / 2) * 6000);
  const step = (now) => {
    const t = ((now - start) / 6000) % 1;
    setAngle(180 * (1 - Math.abs(1 - 2 * t)));
    if (now - start < 6000) playing = requestAnimationFrame(step);
    else { playing = null; setAngle(90); showPlaying(false); }
  };
  playing = requestAnimationFrame(step);
  showPlaying(true);
});

$('view-45').addEventListener('click', () => {
  const at45 = $('view-45').getAttribute('aria-pressed') !== 'true';
  $('view-45').setAttribute('aria-pressed', String(at45));
  viewer.viewFrom45(at45);
  cardView.viewFrom45(at45);
});
$('view-45').setAttribute('aria-pressed', 'false');
$('yaw').addEventListener('input', () => viewer.setTurn(Number($('yaw').value)));

$('cancel').addEventListener('click', () => cancelDesign());
window.addEventListener('keydown', (event) => {
  if (event.key !== 'Escape' || templateZoom.isOpen) return;
  if (cancelDesign()) event.preventDefault();
});

const openTemplate = () => { if (templateUrl) templateZoom.open(templateUrl, `Template of ${templateTitle()}`); };
$('template-open').addEventListener('click', openTemplate);
$('template').addEventListener('click', openTemplate);

watchOptionState(() => {
  const state = readOptions();
  if (currentModel && currentModel === shownModel && shownOptions && sameCard(state, shownOptions) &&
      document.body.dataset.status === 'ready') {
    applyColourToggle(state).catch((error) => showError(shownModel.name, error, 'export'));
    return;
  }
  currentMaps = null;
  showNotice(null);
  viewer.setTurn(Number($('yaw').value));
  if (currentModel?.fold) {
    showNotice('The options design cards from 3D models; a FOLD file shows as it is. Choose a model to use them.');
    return;
  }
  if (currentModel) design();
});
$('downloads').addEventListener('click', (event) => {
  const format = event.target.closest('button')?.dataset.format;
  if (format) download(format).catch((error) => showError(shownModel?.name ?? 'the card', error, 'export'));
});

// Several files may come together: a .gltf with its .bin and textures.
async function loadFiles(files) {
  if (!files || files.length === 0) return;
  let model;
  try {
    model = await modelFromFiles(files);
  } catch (error) {
    showError(files[0].name, error);
    return;
  }
  await loadModel(model.name, model.buffer, { chosen: true });
}

$('file-input').addEventListener('change', async () => {
  const files = [...($('file-input').files ?? [])];
  $('file-input').value = '';
  await loadFiles(files);
});

let dragDepth = 0;
window.addEventListener('dragenter', (event) => {
  event.preventDefault();
  dragDepth++;
  $('drop-hint').hidden = false;
});
window.addEventListener('dragleave', () => {
  dragDepth = Math.max(0, dragDepth - 1);
  if (dragDepth === 0) $('drop-hint').hidden = true;
});
window.addEventListener('dragover', (event) => event.preventDefault());
window.addEventListener('drop', async (event) => {
  event.preventDefault();
  dragDepth = 0;
  $('drop-hint').hidden = true;
  await loadFiles([...(event.dataTransfer?.files ?? [])]);
});

$('maps-debug').addEventListener('toggle', () => {
  if ($('maps-debug').open) showMaps().catch((error) => showError(currentModel?.name ?? 'the model', error));
});
$('maps-mode').addEventListener('change', () => showMaps());

function loadSample(file, { chosen = false } = {}) {
  return fetch(`samples/${file}`)
    .then((response) => {
      if (!response.ok) throw { code: 'MissingBuffer', message: `the sample is missing (${response.status})` };
      return response.arrayBuffer();
    })
    .then((buffer) => loadModel(`${file} (sample)`, buffer, { chosen }))
    .catch((error) => showError(`the sample ${file}`, error));
}
for (const button of document.querySelectorAll('[data-sample]'))
  button.addEventListener('click', () => loadSample(button.dataset.sample, { chosen: true }));

// ?model=URL (same site only) comes first, then the saved work, then the first sample.
const requestedModel = new URLSearchParams(location.search).get('model');
const savedModel = await restoreSavedWork();  // the options now; the model instead of the sample
if (requestedModel) {
  fetchSameOrigin(requestedModel)
    .then(({ name, buffer }) => loadModel(name, buffer))
    .catch((error) => showError(requestedModel, error));
} else if (savedModel) loadModel(savedModel.name, savedModel.bytes, { restored: true });
else loadSample(FIRST_SAMPLE);
