// The page's option state without a browser: undo/redo history semantics, the validation
// messages for the options panel, and the engine options it produces, which the real engine
// must accept (a custom size the validator passes designs; one it rejects would not).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const repoRoot = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const web = (file) => pathToFileURL(path.join(repoRoot, 'web', 'src', file)).href;
const { OptionHistory } = await import(web('history.js'));
const { DEFAULT_OPTIONS, engineOptions, validateOptions } = await import(web('options-form.js'));
const wasmDir = process.env.POPCARD_WASM_DIR ?? path.join(repoRoot, 'build', 'wasm', 'wasm');
const { createPopcard } = await import(pathToFileURL(path.join(wasmDir, 'index.mjs')).href);

test('the history undoes and redoes whole states and drops the redo branch on a new change', () => {
  const history = new OptionHistory({ pitchMm: 0.5 });
  assert.equal(history.canUndo, false);
  assert.equal(history.commit({ pitchMm: 0.5 }), false, 'an unchanged state is no step');
  assert.equal(history.commit({ pitchMm: 1 }), true);
  assert.equal(history.commit({ pitchMm: 1, yawDeg: 30 }), true);
  assert.deepEqual(history.undo(), { pitchMm: 1 });
  assert.deepEqual(history.undo(), { pitchMm: 0.5 });
  assert.equal(history.undo(), null);
  assert.deepEqual(history.redo(), { pitchMm: 1 });
  history.commit({ pitchMm: 0.25 });
  assert.equal(history.canRedo, false);
  assert.deepEqual(history.undo(), { pitchMm: 1 });
  const state = history.redo();
  state.pitchMm = 99;  // callers get copies
  assert.deepEqual(history.undo(), { pitchMm: 1 });
});

test('invalid options get messages that say what to enter', () => {
  assert.equal(validateOptions(DEFAULT_OPTIONS), null);
  const custom = { ...DEFAULT_OPTIONS, size: 'custom' };
  assert.match(validateOptions({ ...custom, widthMm: 10 }), /Card width must be a number from 20 to 2000 mm/);
  assert.match(validateOptions({ ...custom, widthMm: NaN }), /Card width/);
  assert.match(validateOptions({ ...custom, heightMm: 5000 }), /Card height must be a number from 20 to 4000 mm/);
  assert.match(validateOptions({ ...custom, heightMm: 191, pitchMm: 1 }), /multiple of 2 mm.*e\.g\. 192 mm/);
  assert.equal(validateOptions({ ...custom, heightMm: 191, pitchMm: 0.25 }), null);
  assert.match(validateOptions({ ...DEFAULT_OPTIONS, autoScale: false, scale: 0 }), /Scale must be a positive number/);
  assert.equal(validateOptions({ ...DEFAULT_OPTIONS, autoScale: true, scale: 0 }), null, 'the scale is unused when fitting');
  assert.match(validateOptions({ ...DEFAULT_OPTIONS, minPatchWidthMm: 0.5, pitchMm: 1 }), /Smallest piece must be from 1 mm/);
});

test('valid options from the panel design in the engine, invalid ones are what the engine refuses', async () => {
  const engine = await createPopcard();
  const house = fs.readFileSync(path.join(repoRoot, 'tests', 'data', 'models', 'house.glb'));
  const design = (state) => engine.design(house, engineOptions(state));
  const wide = { ...DEFAULT_OPTIONS, size: 'custom', widthMm: 200, heightMm: 150, minPatchWidthMm: 6, paper: 'cardstock-300', pitchMm: 1 };
  assert.equal(validateOptions(wide), null);
  const { plan, report } = design(wide);
  assert.deepEqual([plan.widthMm, plan.backHeightMm, plan.floorDepthMm], [200, 75, 75]);
  assert.ok(report.foldable && report.stable);
  assert.equal(engine.strength().paper.name, 'cardstock-300');
  for (const construction of ['stairs', 'boxes'])
    assert.equal(design({ ...wide, construction }).report.construction, construction, 'the panel\'s construction reaches the engine');
  const offGrid = { ...wide, heightMm: 151 };
  assert.notEqual(validateOptions(offGrid), null);
  assert.throws(() => design(offGrid), { code: 'InvalidArgument' });
  engine.dispose();
});
