// Session.strength through the wasm facade on a real model: the per-patch deflection fields
// the page's heat map draws, their consistency with the maxima and the weak flags, the paper
// preset option, and the errors (nothing designed yet, an unknown paper).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const repoRoot = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const wasmDir = process.env.POPCARD_WASM_DIR ?? path.join(repoRoot, 'build', 'wasm', 'wasm');
const { createPopcard, PopcardError } = await import(pathToFileURL(path.join(wasmDir, 'index.mjs')).href);
const bunny = fs.readFileSync(path.join(repoRoot, 'tests', 'data', 'models', 'bunny.glb'));

// The field is signed (the plate bends either way); the maxima are of its magnitude.
function fieldMaxMagnitude(field) {
  let max = 0;
  for (const value of field) if (Number.isFinite(value)) max = Math.max(max, Math.abs(value));
  return max;
}

test('strength before any design is a named error', async () => {
  const engine = await createPopcard();
  assert.throws(() => engine.strength(), (error) => error instanceof PopcardError &&
    error.code === 'InvalidArgument' && /nothing is designed/.test(error.message));
  engine.dispose();
});

test('the bunny has a deflection field per structure patch that agrees with its maxima', async () => {
  const engine = await createPopcard();
  const { plan, report } = engine.design(bunny, { card: { paper: 'cardstock-250' } });
  const strength = engine.strength();
  const structure = plan.patches.filter((patch) => patch.role === 'structure');
  assert.ok(structure.length > 5, `${structure.length} structure patches`);
  assert.deepEqual(strength.patches.map((p) => p.patchId), structure.map((p) => p.id));
  assert.equal(strength.paper.name, 'cardstock-250');
  assert.equal(strength.paper.weightGsm, 250);
  assert.equal(strength.thresholdMm, report.weakThresholdMm);
  assert.equal(strength.weakCount, report.weakCount);
  let worst = 0, withField = 0;
  for (const patch of strength.patches) {
    assert.ok(patch.deflectionMm instanceof Float32Array);
    assert.equal(patch.deflectionMm.length, patch.columns * patch.rows, `patch ${patch.patchId}`);
    const worse = Math.max(patch.standingMaxMm, patch.lyingMaxMm);
    worst = Math.max(worst, worse);
    assert.equal(patch.weak, patch.unsupported || worse > strength.thresholdMm, `patch ${patch.patchId} weak flag`);
    if (patch.deflectionMm.length === 0) continue;
    withField++;
    const finite = patch.deflectionMm.filter(Number.isFinite);
    assert.ok(finite.length > 0, `patch ${patch.patchId} has nodes on the patch`);
    // The field is the worse pose, stored as float32.
    const max = fieldMaxMagnitude(patch.deflectionMm);
    assert.ok(Math.abs(max - worse) <= 1e-6 * Math.max(1, worse), `patch ${patch.patchId}: field max ${max} vs reported ${worse}`);
    // Grid nodes lie inside the patch's bounding box (within a pitch).
    const xs = patch.originXMm, xe = xs + (patch.columns - 1) * patch.pitchMm;
    const outline = structure.find((p) => p.id === patch.patchId).outer;
    const minX = Math.min(...outline.filter((_, i) => i % 2 === 0)), maxX = Math.max(...outline.filter((_, i) => i % 2 === 0));
    assert.ok(xs >= minX - patch.pitchMm && xe <= maxX + patch.pitchMm, `patch ${patch.patchId} grid x ${xs}..${xe} vs ${minX}..${maxX}`);
  }
  assert.ok(withField > 5, `${withField} patches with a field`);
  assert.ok(worst > 0.001 && worst < strength.thresholdMm, `the bunny's worst sag is ${worst} mm`);
  assert.ok(Math.abs(strength.worstDeflectionMm - worst) < 1e-9);
  assert.equal(strength.weakCount, strength.patches.filter((p) => p.weak).length);
  engine.dispose();
});

test('lighter paper sags more, and an unknown paper is named', async () => {
  const engine = await createPopcard();
  const worstOn = (paper) => {
    engine.design(bunny, { card: { paper } });
    return engine.strength().worstDeflectionMm;
  };
  const light = worstOn('cardstock-160'), heavy = worstOn('cardstock-300');
  assert.ok(light > heavy * 1.5, `160 g/m2: ${light} mm, 300 g/m2: ${heavy} mm`);
  assert.throws(() => engine.design(bunny, { card: { paper: 'tissue' } }),
    { code: 'InvalidArgument', message: /unknown paper preset "tissue"; known: cardstock-160/ });
  assert.throws(() => engine.design(bunny, { card: { paper: 250 } }),
    { code: 'InvalidArgument', message: /options\.card\.paper must be a paper preset name/ });
  engine.dispose();
});
