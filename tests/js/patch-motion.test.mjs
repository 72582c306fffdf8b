// The card's motion through the wasm module: motion() samples the engine's poses, the page's
// interpolation (web/src/patch-motion.js) follows the engine's own poseAt between the samples,
// closed and flat cards lie in the plane of the sheet, and openFold() reads and decides the
// hand-made crease patterns of tests/data/fold as `popcard check` does.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const repoRoot = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const wasmDir = process.env.POPCARD_WASM_DIR ?? path.join(repoRoot, 'build', 'wasm', 'wasm');
const { createPopcard, PopcardError } = await import(pathToFileURL(path.join(wasmDir, 'index.mjs')).href);
const { PatchMotion, POSE_FLOATS } = await import(pathToFileURL(path.join(repoRoot, 'web', 'src', 'patch-motion.js')).href);
const engine = await createPopcard();
const foldDir = path.join(repoRoot, 'tests', 'data', 'fold');

// The OBJ of tests/data/models/slanted (v and f lines only, as it is written).
function readObj(file) {
  const positions = [], indices = [];
  for (const line of fs.readFileSync(file, 'utf8').split('\n')) {
    const [kind, ...rest] = line.trim().split(/\s+/);
    if (kind === 'v') positions.push(...rest.map(Number));
    if (kind === 'f') indices.push(...rest.map((v) => Number(v) - 1));
  }
  return { positions: new Float32Array(positions), indices: new Uint32Array(indices) };
}

// The 90-degree 3D corners of every patch's outer ring, mm, with the patch's index.
function corners(plan) {
  const out = [];
  for (const [k, patch] of plan.patches.entries()) {
    const { origin, xAxis, uAxis } = patch.frame;
    for (let i = 0; i < patch.outer.length; i += 2) {
      const [x, u] = [patch.outer[i], patch.outer[i + 1]];
      out.push({ k, p: [0, 1, 2].map((a) => origin[a] + x * xAxis[a] + u * uAxis[a]) });
    }
  }
  return out;
}

// Where pose (12 numbers per patch) puts each corner.
function moved(points, pose) {
  return points.map(({ k, p }) => [0, 1, 2].map((row) =>
    pose[k * POSE_FLOATS + 3 * row] * p[0] + pose[k * POSE_FLOATS + 3 * row + 1] * p[1] + pose[k * POSE_FLOATS + 3 * row + 2] * p[2] +
    pose[k * POSE_FLOATS + 9 + row]));
}

function farthestMm(a, b) {
  let worst = 0;
  for (let i = 0; i < a.length; i++) worst = Math.max(worst, Math.hypot(...[0, 1, 2].map((axis) => a[i][axis] - b[i][axis])));
  return worst;
}

// The page's interpolated poses against the engine's poseAt: exact (float32) at the samples,
// within toleranceMm of every patch corner between them; flat closed and open.
function checkMotion(plan, motion, toleranceMm, label) {
  const interpolation = new PatchMotion(motion);
  const points = corners(plan);
  for (const angle of [0, 30, 90, 150, 180]) {
    const page = interpolation.at(angle), exact = engine.poseAt(angle);
    for (let k = 0; k < exact.length; k++) assert.ok(Math.abs(page[k] - exact[k]) < 1e-4, `${label} at ${angle}°: number ${k}`);
  }
  let worst = 0;
  for (const angle of [1, 7, 37, 89, 91, 133, 177, 179]) worst = Math.max(worst, farthestMm(moved(points, interpolation.at(angle)), moved(points, engine.poseAt(angle))));
  assert.ok(worst < toleranceMm, `${label}: interpolated corners ${worst} mm from poseAt's`);
  for (const angle of [0, 180]) {
    const depth = Math.max(...moved(points, engine.poseAt(angle)).map((p) => Math.abs(p[2])));
    assert.ok(depth < 1e-3, `${label} at ${angle}°: paper ${depth} mm off the sheet's plane`);
  }
  // Half way the card stands: its corners are not all where they are at 90 degrees.
  assert.ok(farthestMm(moved(points, interpolation.at(45)), moved(points, interpolation.at(90))) > 10, `${label} does not move`);
  return worst;
}

test('a parallel card: the sampled motion follows poseAt and closes and opens flat', () => {
  const result = engine.design(fs.readFileSync(path.join(repoRoot, 'tests', 'data', 'models', 'house.glb')));
  const motion = engine.motion(2);
  assert.equal(motion.anglesDeg.length, 91);
  assert.deepEqual([...motion.patchIds], result.plan.patches.map((p) => p.id));
  assert.equal(motion.poses.length, 91 * result.plan.patches.length * POSE_FLOATS);
  assert.equal(motion.openFromDeg, 0);
  assert.equal(motion.openToDeg, 180);
  const worst = checkMotion(result.plan, motion, 0.05, 'house');
  console.log(`house: interpolation within ${worst.toFixed(4)} mm of poseAt`);
});

test('the tree of tetrahedra with v-folds: the sampled motion follows poseAt from 0 to 180 degrees', () => {
  const tree = readObj(path.join(repoRoot, 'tests', 'data', 'models', 'slanted', 'tree.obj'));
  const result = engine.designArrays(tree.positions, tree.indices, { placement: { scale: 1 }, design: { vFolds: 'auto' } });
  assert.ok(result.report.vStructureCount >= 1, `no v-structure kept (${result.report.vStructureCount})`);
  assert.ok(result.report.foldable && result.report.stable);
  const started = performance.now();
  const motion = engine.motion(2);
  const ms = performance.now() - started;
  assert.equal(motion.openFromDeg, 0);
  assert.equal(motion.openToDeg, 180);
  const worst = checkMotion(result.plan, motion, 0.2, 'tree');
  console.log(`tree: ${result.report.vStructureCount} v-structures, ${result.plan.patches.length} patches, motion in ` +
    `${ms.toFixed(1)} ms (${motion.poses.byteLength} bytes), interpolation within ${worst.toFixed(4)} mm of poseAt`);
});

test('openFold decides the hand-made crease patterns as popcard check does', () => {
  const good = engine.openFold(fs.readFileSync(path.join(foldDir, 'v-fold-crease.fold')));
  assert.equal(good.verdict.parallel, false);
  assert.equal(good.verdict.foldable, true);
  assert.equal(good.verdict.stable, true);
  assert.equal(good.verdict.violations.length, 0);
  assert.equal(good.plan.patches.length, 4);
  assert.equal(good.plan.folds.length, 5);
  checkMotion(good.plan, good.motion, 0.2, 'v-fold');

  // Mountain and valley swapped: refused, naming the three folds of the v (not the central fold).
  const swapped = engine.openFold(fs.readFileSync(path.join(foldDir, 'v-fold-swapped-crease.fold'), 'utf8'));
  assert.equal(swapped.verdict.foldable, false);
  const wrong = swapped.verdict.violations.filter((v) => v.kind === 'WrongAssignment');
  assert.equal(wrong.length, 3);
  const named = [...new Set(wrong.flatMap((v) => [...v.folds]))].sort();
  assert.equal(named.length, 3);
  for (const k of named) {
    const fold = swapped.plan.folds[k];
    assert.ok(!(fold.a[1] === 0 && fold.b[1] === 0 && Math.abs(fold.a[0] - fold.b[0]) > 100), `fold ${k} is the central fold`);
    assert.ok(wrong.some((v) => v.message.includes(`(${fold.a[0].toFixed(3)}, ${fold.a[1].toFixed(3)})`)), `fold ${k} is not named`);
  }

  // Its angle condition broken: it locks on the way, and the motion says where.
  const broken = engine.openFold(fs.readFileSync(path.join(foldDir, 'v-fold-angle-broken-crease.fold')));
  assert.equal(broken.verdict.foldable, false);
  assert.ok(broken.verdict.violations.some((v) => v.kind === 'NoMotion'));
  assert.ok(broken.motion.openFromDeg > 20 && broken.motion.openFromDeg < 40, `opens from ${broken.motion.openFromDeg}`);
  assert.match(broken.motion.lockMessage, /lock/);
  assert.ok(Number.isNaN(broken.motion.poses[0]), 'a pose where the plan has none');
});

test('an opened FOLD file exports like a design, and its own FOLD export reads back with the same verdict', () => {
  const opened = engine.openFold(fs.readFileSync(path.join(foldDir, 'v-fold-crease.fold')));
  for (const format of ['pdf', 'svg', 'cut-svg', 'dxf', 'glb']) assert.ok(engine.exportFile(format).length > 500, format);
  assert.throws(() => engine.strength(), (error) => error.code === 'InvalidArgument' && /FOLD file/.test(error.message));
  const again = engine.openFold(engine.exportFile('fold'));
  assert.deepEqual(again.verdict, opened.verdict);
  assert.equal(again.plan.patches.length, opened.plan.patches.length);
  assert.equal(again.plan.folds.length, opened.plan.folds.length);
});

test('a damaged FOLD file is a ParseError, and the design before it stays', () => {
  engine.design(fs.readFileSync(path.join(repoRoot, 'tests', 'data', 'models', 'house.glb')));
  const before = engine.poseAt(30);
  assert.throws(() => engine.openFold('{"vertices_coords": [[0, 0]], "edges_vertices": 3}'),
    (error) => error instanceof PopcardError && error.code === 'ParseError');
  assert.throws(() => engine.openFold('not json'), (error) => error instanceof PopcardError && error.code === 'ParseError');
  assert.deepEqual([...engine.poseAt(30)], [...before]);
  assert.throws(() => engine.motion(7), (error) => error.code === 'InvalidArgument');
});
