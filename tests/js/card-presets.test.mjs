// The card presets live in the engine (cardPresets()); the page's size control offers them by
// name, with "Best for the model" first (not the default: the A4 card is), and the engine picks
// the preset for a model.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const repoRoot = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const wasmDir = process.env.POPCARD_WASM_DIR ?? path.join(repoRoot, 'build', 'wasm', 'wasm');
const { createPopcard } = await import(pathToFileURL(path.join(wasmDir, 'index.mjs')).href);
const engine = await createPopcard();

// A box w x h x d (metres) on the floor, as positions and indices.
function block(w, h, d) {
  const positions = new Float32Array([0, 0, 0, w, 0, 0, w, h, 0, 0, h, 0, 0, 0, d, w, 0, d, w, h, d, 0, h, d]);
  const indices = new Uint32Array([0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
    3, 7, 6, 3, 6, 2, 0, 4, 7, 0, 7, 3, 1, 2, 6, 1, 6, 5]);
  return [positions, indices];
}

test("the page's size control offers 'Best for the model', then every engine preset as the engine names it", () => {
  const html = fs.readFileSync(path.join(repoRoot, 'web', 'index.html'), 'utf8');
  const select = html.slice(html.indexOf('<select id="card-size"'), html.indexOf('</select>', html.indexOf('<select id="card-size"')));
  const options = [...select.matchAll(/<option value="([^"]+)"[^>]*>([^<]+)<\/option>/g)].map((m) => [m[1], m[2]]);
  assert.deepEqual(options[0], ['auto', 'Best for the model']);
  assert.match(select, /<option value="a4" selected>/);
  assert.equal(options.at(-1)[0], 'custom');
  const presets = engine.cardPresets();
  assert.equal(presets[0].name, 'a4');
  assert.deepEqual(options.slice(1, -1).map(([value]) => value), presets.map((p) => p.name));
  for (const [[, text], preset] of options.slice(1, -1).map((option, k) => [option, presets[k]])) {
    assert.equal(text, `${preset.label} (${preset.widthMm} × ${preset.backHeightMm} + ${preset.floorDepthMm} mm)`);
  }
});

test("by default the engine designs on the A4 card; 'auto' picks the preset in which the model is largest, and says so", () => {
  const pitch = { maps: { pitchMm: 1 } };
  const plain = engine.designArrays(...block(0.02, 0.2, 0.02), pitch);
  assert.deepEqual([plain.report.placement.cardPreset, plain.report.placement.cardPresetAuto, plain.plan.widthMm], ['a4', false, 277]);
  const tall = engine.designArrays(...block(0.02, 0.2, 0.02), { ...pitch, card: 'auto' });
  assert.equal(tall.report.placement.cardPreset, 'a4-short');
  assert.equal(tall.report.placement.cardPresetAuto, true);
  assert.equal(tall.plan.widthMm, 190);
  assert.ok(Math.abs(tall.report.placement.boundUsedPercent - 90) < 1e-6, JSON.stringify(tall.report.placement));
  const wide = engine.designArrays(...block(0.4, 0.02, 0.04), { ...pitch, card: 'auto' });
  assert.deepEqual([wide.report.placement.cardPreset, wide.report.placement.cardPresetAuto], ['a4', true]);
  assert.equal(wide.plan.widthMm, 277);
  // A preset by name, as a string or as card.preset with a paper; a size is a custom card.
  const named = engine.designArrays(...block(0.02, 0.2, 0.02), { ...pitch, card: 'square' });
  assert.deepEqual([named.report.placement.cardPreset, named.report.placement.cardPresetAuto, named.plan.widthMm], ['square', false, 129]);
  const withPaper = engine.designArrays(...block(0.02, 0.2, 0.02), { ...pitch, card: { preset: 'a5-short', paper: 'cardstock-300' } });
  assert.equal(withPaper.plan.widthMm, 128);
  const custom = engine.designArrays(...block(0.02, 0.2, 0.02), { ...pitch, card: { widthMm: 200, backHeightMm: 80, floorDepthMm: 80 } });
  assert.deepEqual([custom.report.placement.cardPreset, custom.report.placement.cardPresetAuto, custom.plan.widthMm], [null, false, 200]);
  assert.throws(() => engine.designArrays(...block(0.02, 0.2, 0.02), { card: 'postcard' }),
    { code: 'InvalidArgument', message: /unknown card preset "postcard"; known: a4, a4-short/ });
  assert.throws(() => engine.designArrays(...block(0.02, 0.2, 0.02), { card: { preset: 'a4', widthMm: 200 } }),
    { code: 'InvalidArgument', message: /a preset or widthMm/ });
});

test('the report carries the silhouette agreements beside the contour differences', () => {
  const { report } = engine.designArrays(...block(0.1, 0.05, 0.04), { maps: { pitchMm: 1 } });
  for (const key of ['silhouetteAgreementFront', 'silhouetteAgreement45']) {
    assert.ok(report.fidelity[key] > 0.9 && report.fidelity[key] <= 1, `${key} ${report.fidelity[key]}`);
  }
});
