// The facade's stage reports (design/designArrays onProgress) under node, through the real
// wasm module: every stage once, in order, fractions growing to 1; a throwing callback
// neither corrupts the engine nor is lost.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const repoRoot = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const wasmDir = process.env.POPCARD_WASM_DIR ?? path.join(repoRoot, 'build', 'wasm', 'wasm');
const { createPopcard } = await import(pathToFileURL(path.join(wasmDir, 'index.mjs')).href);
const engine = await createPopcard();
const model = (file) => fs.readFileSync(path.join(repoRoot, 'tests', 'data', 'models', file));
const STAGES = ['load', 'place', 'maps', 'segment', 'slice', 'stabilise', 'checks', 'strength', 'refit', 'compare', 'v-folds', 'done'];
// On the A4 card, where every card of the house beats the naive one (no 'rescue' stage).
const coarse = { card: 'a4', maps: { pitchMm: 1 } };

function assertInOrder(reports) {
  assert.deepEqual(reports.map((r) => r.stage), STAGES);
  assert.equal(reports[0].fraction, 0);
  assert.equal(reports.at(-1).fraction, 1);
  for (let k = 1; k < reports.length; k++)
    assert.ok(reports[k].fraction > reports[k - 1].fraction, JSON.stringify(reports));
}

test('design reports every stage in order with growing fractions', () => {
  const reports = [];
  const result = engine.design(model('bunny.glb'), coarse, (progress) => reports.push(progress));
  assert.ok(result.report.foldable && result.report.stable);
  assertInOrder(reports);
});

test('designArrays reports the same stages', () => {
  // A closed 10 cm box of 12 triangles.
  const positions = new Float32Array([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1].map((v) => v * 0.1));
  const indices = new Uint32Array([0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4, 1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4, 3, 4, 7]);
  const reports = [];
  const result = engine.designArrays(positions, indices, coarse, (progress) => reports.push(progress));
  assert.equal(result.stats.triangleCount, 12);
  assertInOrder(reports);
});

test('a failing design stops reporting at the failing stage', () => {
  const reports = [];
  assert.throws(() => engine.design(new Uint8Array([1, 2, 3, 4]), {}, (progress) => reports.push(progress)),
    (error) => error.code === 'BadMagic');
  assert.deepEqual(reports.map((r) => r.stage), ['load']);
});

test('a throwing callback is thrown after the run and the engine keeps working', () => {
  const failure = new Error('the page broke');
  let calls = 0;
  assert.throws(() => engine.design(model('house.glb'), coarse, () => { calls++; throw failure; }), (error) => error === failure);
  assert.equal(calls, 1, 'after the first failure the callback is not called again');
  const reports = [];
  const again = engine.design(model('house.glb'), coarse, (progress) => reports.push(progress));
  assert.ok(again.report.foldable);
  assertInOrder(reports);
  assert.ok(engine.exportFile('svg').byteLength > 1000, 'the session kept the new design');
});

test('onProgress must be a function', () => {
  assert.throws(() => engine.design(model('house.glb'), {}, 'yes'), (error) => error.code === 'InvalidArgument' && /onProgress/.test(error.message));
});
