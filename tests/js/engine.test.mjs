// The built wasm module's JS API under node: the same cases as tests/loader_test.cpp, seen
// through the Embind bindings and the facade (catches binding and conversion mistakes).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import os from 'node:os';
import { popcard } from './cli.mjs';

const repoRoot = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const wasmDir = process.env.POPCARD_WASM_DIR ?? path.join(repoRoot, 'build', 'wasm', 'wasm');
const { createPopcard, PopcardError } = await import(pathToFileURL(path.join(wasmDir, 'index.mjs')).href);
const engine = await createPopcard();
const assimp = process.env.POPCARD_ASSIMP_MODELS ?? '/usr/share/assimp/models';

const sharedModels = { 'house.glb': 20, 'stairs.glb': 72, 'sphere.glb': 2304, 'torus.glb': 3072, 'bunny.glb': 3674 };

test('every shared model loads with its triangle count', () => {
  for (const [file, triangles] of Object.entries(sharedModels)) {
    const stats = engine.loadGltf(fs.readFileSync(path.join(repoRoot, 'tests', 'data', 'models', file)));
    assert.equal(stats.triangleCount + stats.degenerateTrianglesDropped, triangles, file);
    assert.equal(stats.boundsMin.length, 3);
    assert.ok(stats.largestExtent > 0.05 && stats.largestExtent < 0.2, file);
  }
});

test('malformed assimp files throw PopcardError with their code', () => {
  const cases = {
    'glTF2/IndexOutOfRange/IndexOutOfRange.gltf': 'MissingBuffer',  // its .bin is external
    'glTF2/wrongTypes/badArray.gltf': 'ParseError',  // schema types are checked first
    'glTF2/SchemaFailures/sceneWrongType.gltf': 'ParseError',
    'glTF2/MissingBin/BoxTextured.gltf': 'MissingBuffer',
    'glTF2/TestNoRootNode/NoScene.gltf': 'NoScene',
    'glTF2/TestNoRootNode/SceneWithoutNodes.gltf': 'NoScene',
    'glTF2/RecursiveNodes/RecursiveNodes.gltf': 'RecursiveNodes',
    'glTF2/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb': 'NonFiniteVertex',
    'glTF2/draco/2CylinderEngine.gltf': 'UnsupportedFeature',
  };
  for (const [file, code] of Object.entries(cases)) {
    const bytes = fs.readFileSync(path.join(assimp, file));
    assert.throws(() => engine.loadGltf(bytes), (error) => {
      assert.ok(error instanceof PopcardError, file);
      assert.equal(error.code, code, `${file}: ${error.message}`);
      assert.ok(error.message.length > 10);
      return true;
    });
  }
});

test('wrongly typed schema properties are named in the message', () => {
  // badNumber keeps its buffer external too; inline a data-URI copy so the schema check is reached.
  const file = path.join(assimp, 'glTF2/wrongTypes/badNumber.gltf');
  const json = JSON.parse(fs.readFileSync(file, 'utf8'));
  for (const buffer of json.buffers) {
    const bin = fs.readFileSync(path.join(path.dirname(file), buffer.uri));
    buffer.uri = `data:application/octet-stream;base64,${bin.toString('base64')}`;
  }
  assert.throws(() => engine.loadGltf(new TextEncoder().encode(JSON.stringify(json))),
    { code: 'ParseError', message: /normalTexture\.scale' must be a number/ });
});

test('the facade validates its arguments', () => {
  assert.throws(() => engine.loadGltf('not bytes'), { code: 'InvalidArgument', message: /bytes must be/ });
  assert.throws(() => engine.loadGltf(new Uint8Array(0)), { code: 'InvalidArgument' });
  assert.throws(() => engine.meshFromArrays([0, 0, 0]), { code: 'InvalidArgument', message: /Float32Array/ });
  assert.throws(() => engine.meshFromArrays(new Float32Array(4)), { message: /multiple of 3/ });
});

test('meshFromArrays builds a mesh and reports bad indices', () => {
  const square = new Float32Array([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0]);
  const stats = engine.meshFromArrays(square, new Uint32Array([0, 1, 2, 0, 2, 3]));
  assert.equal(stats.triangleCount, 2);
  assert.deepEqual(stats.boundsMax, [1, 1, 0]);
  assert.throws(() => engine.meshFromArrays(square, new Uint32Array([0, 1, 9])), { code: 'IndexOutOfRange' });
  const nan = square.slice();
  nan[1] = NaN;
  assert.throws(() => engine.meshFromArrays(nan, new Uint32Array([0, 1, 2])), { code: 'NonFiniteVertex' });
});

test('analyse returns the 45-degree maps and segments of a placed model', () => {
  const bytes = fs.readFileSync(path.join(repoRoot, 'tests', 'data', 'models', 'stairs.glb'));
  const maps = engine.analyse(bytes, { maps: { pitchMm: 1 } });
  assert.equal(maps.pitchMm, 1);
  assert.equal(maps.depthMm.length, maps.columns * maps.rows);
  assert.ok(maps.depthMm instanceof Float32Array && maps.segmentOfCell instanceof Int32Array);
  // By default on the A4 card (277 x 95 + 95 mm); on the card picked for the model, the stairs,
  // about as high as deep as wide, get the tall A4 card (190 x 138 + 138 mm); here at 1 mm pitch.
  assert.equal(maps.columns, 277);
  assert.equal(maps.rows, 190);
  const picked = engine.analyse(bytes, { card: 'auto', maps: { pitchMm: 1 } });
  assert.deepEqual([picked.columns, picked.rows], [190, 276]);
  const facings = new Set(maps.segments.filter((s) => !s.isBase).map((s) => s.facing));
  assert.ok(facings.has('front') && facings.has('up'), `stairs show ${[...facings]}`);
  for (const id of maps.segmentOfCell) assert.ok(id >= 0 && id < maps.segments.length);
  assert.throws(() => engine.analyse(bytes, { maps: { pitchMm: 0 } }), { code: 'InvalidArgument', message: /pitchMm/ });
  assert.throws(() => engine.analyse(bytes, { placement: { yawDeg: Infinity } }), { code: 'InvalidArgument', message: /yawDeg/ });
});

test('design returns a checked plan and the session exports it', () => {
  const bytes = fs.readFileSync(path.join(repoRoot, 'tests', 'data', 'models', 'house.glb'));
  const { report, plan, stats } = engine.design(bytes, { maps: { pitchMm: 1 } });
  assert.equal(stats.triangleCount, 20);
  assert.equal(report.foldable, true);
  assert.equal(report.stable, true);
  assert.equal(plan.patches.length, report.patchCount);
  assert.ok(plan.patches.some((p) => p.role === 'back') && plan.patches.some((p) => p.role === 'floor'));
  for (const fold of plan.folds) assert.equal(fold.a[1], fold.b[1], 'parallel folds run along x');
  const fold = JSON.parse(new TextDecoder().decode(engine.exportFile('fold', { title: 'house.glb' })));
  assert.equal(fold.file_spec, 1.2);
  assert.equal(fold.frame_unit, 'mm');
  assert.equal(fold.file_title, 'house.glb');
  // The placement: 16 numbers, column-major; the house stands at true scale times the fit, its
  // model origin on the floor in the middle of the card's width.
  const matrix = report.placement.modelToCardMm;
  assert.equal(matrix.length, 16);
  assert.deepEqual(fold['popcard:modelToCardMm'], matrix);
  assert.deepEqual([matrix[3], matrix[7], matrix[11], matrix[15]], [0, 0, 0, 1]);
  assert.ok(matrix[0] > 0 && matrix[0] === matrix[5] && matrix[5] === matrix[10], 'an unturned uniform scale');
  assert.ok(fold.edges_assignment.includes('C'));
  assert.equal(fold.vertices_vertices.length, fold.vertices_coords.length);
  const split = JSON.parse(new TextDecoder().decode(engine.exportFile('fold', { foldCuts: 'split' })));
  assert.ok(!split.edges_assignment.includes('C'));
  assert.equal(split.vertices_coords.length, split.file_frames[0].vertices_coords.length);
  assert.throws(() => engine.exportFile('fold', { foldCuts: 'cut' }), { code: 'InvalidArgument', message: /foldCuts must be 'c' or 'split'/ });
  const pdf = new TextDecoder().decode(engine.exportFile('pdf').slice(0, 8));
  assert.match(pdf, /^%PDF-1\./);
  // The default card is sized for A4: on Letter it is refused with the sizes named.
  assert.throws(() => engine.exportFile('pdf', { page: 'letter' }), { code: 'TooLarge', message: /US Letter/ });
  const glb = engine.exportFile('glb', { angleDeg: 45 });
  assert.equal(new TextDecoder().decode(glb.slice(0, 4)), 'glTF');
  assert.throws(() => engine.exportFile('png'), { code: 'InvalidArgument', message: /format must be one of/ });
  assert.throws(() => engine.design(bytes, { design: { minPatchWidthMm: -2 } }), { code: 'InvalidArgument' });
});

test('the report names the construction kept and measures the card against the model', () => {
  const bytes = fs.readFileSync(path.join(repoRoot, 'tests', 'data', 'models', 'assimp', 'duck.glb'));
  // The engine's own score of a card (mismatchScore, design.h): lower is closer to the model.
  const score = (report) => {
    assert.ok(Number.isFinite(report.mismatchScore) && report.mismatchScore >= 0, JSON.stringify(report));
    return report.mismatchScore;
  };
  const scores = {};
  for (const construction of ['stairs', 'boxes']) {
    const { report } = engine.design(bytes, { card: 'a4', maps: { pitchMm: 1 }, design: { construction } });
    assert.equal(report.construction, construction);
    const f = report.fidelity;
    for (const value of Object.values(f)) assert.ok(Number.isFinite(value) && value >= 0, JSON.stringify(f));
    assert.ok(f.surfaceDifferencePercent <= 100 && f.contourDifferenceFrontPercent <= 100, JSON.stringify(f));
    assert.ok(report.featuresShownPercent >= 0 && report.featuresShownPercent <= 100, JSON.stringify(report));
    scores[construction] = score(report);
  }
  // Auto also fits each construction surface first, and keeps the best of the four cards.
  const { report } = engine.design(bytes, { card: 'a4', maps: { pitchMm: 1 } });
  const chosen = score(report);
  assert.ok(chosen <= Math.min(scores.stairs, scores.boxes), JSON.stringify({ chosen, ...scores }));
  const fit = [report.surfaceMissCostMm, report.frontWeight].join();
  assert.ok(['3,2', '12,1'].includes(fit), JSON.stringify(report));
  if (fit === '3,2') {
    assert.equal(report.construction, scores.boxes < scores.stairs ? 'boxes' : 'stairs', JSON.stringify(scores));
  }
  assert.throws(() => engine.design(bytes, { design: { construction: 'domes' } }),
    { code: 'InvalidArgument', message: /design\.construction must be 'auto', 'stairs' or 'boxes'/ });
});

test('the report says whether the card beats the naive one, and the torus gets a sill to', () => {
  const read = (file) => fs.readFileSync(path.join(repoRoot, 'tests', 'data', 'models', file));
  // On the A4 card, where the designer's defaults were chosen (design.h).
  const bunny = engine.design(read('bunny.glb'), { card: 'a4', maps: { pitchMm: 1 } }).report;
  assert.equal(bunny.beatsBaseline, true);
  assert.equal(bunny.stripGapMm, 3);
  assert.ok(!bunny.changes.some((c) => c.kind === 'sill'), JSON.stringify(bunny.changes));
  // No default fit shows the ring's inner bottom through its hole: the extra fits do.
  const torus = engine.design(read('torus.glb'), { card: 'a4', maps: { pitchMm: 1 } }).report;
  assert.equal(torus.beatsBaseline, true);
  assert.equal(torus.stripGapMm, 10);
  const sill = torus.changes.find((c) => c.kind === 'sill');
  assert.ok(sill, JSON.stringify(torus.changes));
  assert.match(sill.reason, /flap folded back from under an opening/);
  assert.ok(sill.xMinMm > 100 && sill.xMaxMm < 180, JSON.stringify(sill));
  const stairsAlone = engine.design(read('torus.glb'), { card: 'a4', maps: { pitchMm: 1 }, design: { construction: 'stairs' } }).report;
  assert.equal(stairsAlone.beatsBaseline, false);
});

test('design.vFolds: auto (the default) lists the v candidates of a triangular block and keeps only checked cards', () => {
  // A tetrahedron in the corner of back and floor (tests/support/slanted_models.h's block): O on
  // the fold, one edge up the back at 40 degrees, one out along the floor at 30 degrees, and the
  // tip where a v-structure's ridge points for those angles; glTF frame (+Y up, +Z front).
  const rad = Math.PI / 180;
  const ea = [Math.cos(40 * rad), Math.sin(40 * rad), 0], eb = [Math.cos(30 * rad), 0, Math.sin(30 * rad)];
  const m = ea.map((v, k) => v + eb[k]);
  const norm = Math.hypot(...m);
  const r = m.map((v, k) => 2 * (m[0] / norm) * (v / norm) - (k === 0 ? 1 : 0));
  const o = [0, 0, 0], a = ea.map((v) => 0.045 * v), b = eb.map((v) => 0.045 * v), t = r.map((v) => 0.045 * v);
  const positions = new Float32Array([...o, ...a, ...t, ...o, ...t, ...b, ...a, ...b, ...t, ...o, ...b, ...a]);
  const indices = new Uint32Array([0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11]);
  const off = engine.designArrays(positions, indices, { maps: { pitchMm: 1 }, design: { vFolds: 'off' } }).report;
  assert.equal(off.vStructureCount, 0);
  assert.deepEqual(off.vCandidates, []);
  // 'auto' is the default: the same report with or without naming it.
  const { report } = engine.designArrays(positions, indices, { maps: { pitchMm: 1 }, design: { vFolds: 'auto' } });
  const byDefault = engine.designArrays(positions, indices, { maps: { pitchMm: 1 } }).report;
  assert.equal(byDefault.vStructureCount, report.vStructureCount);
  assert.deepEqual(byDefault.vCandidates, report.vCandidates);
  assert.equal(report.foldable, true);
  assert.equal(report.stable, true);
  const tried = report.vCandidates.filter((c) => c.reason.startsWith('v-structure at x'));
  assert.equal(tried.length + report.vStructureCount, 1, JSON.stringify(report.vCandidates));
  for (const c of report.vCandidates) {
    assert.equal(c.kind, 'vStructure');
    assert.ok(c.xMaxMm > c.xMinMm, JSON.stringify(c));
  }
  assert.equal(report.changes.filter((c) => c.kind === 'vStructure').length, report.vStructureCount);
  assert.throws(() => engine.designArrays(positions, indices, { design: { vFolds: 'on' } }),
    { code: 'InvalidArgument', message: /design\.vFolds must be 'off' or 'auto'/ });
});

// wasm/option_table.h: every key is checked before any is read, so a misspelt key is refused by
// name instead of leaving its option at the default.
test('an unknown, mistyped, NaN or out-of-range option is refused by name', () => {
  const bytes = fs.readFileSync(path.join(repoRoot, 'tests', 'data', 'models', 'house.glb'));
  const refused = (options, message) =>
    assert.throws(() => engine.design(bytes, options), (error) => {
      assert.ok(error instanceof PopcardError);
      assert.equal(error.code, 'InvalidArgument');
      assert.match(error.message, message);
      return true;
    });
  refused({ design: { gapMM: 2 } }, /^options\.design\.gapMM is not an option \(known: minPatchWidthMm, gapMm, /);
  refused({ desing: {} }, /^options\.desing is not an option \(known: card, placement, maps, design, colour\)/);
  refused({ maps: { pitchMm: '1' } }, /^options\.maps\.pitchMm must be a finite number in 0\.05\.\.5, got '1'/);
  refused({ placement: { yawDeg: NaN } }, /^options\.placement\.yawDeg must be a finite number, got NaN/);
  refused({ colour: { shading: 2 } }, /^options\.colour\.shading must be a finite number in 0\.\.1, got 2/);
  refused({ card: { widthMm: 10 } }, /^options\.card\.widthMm must be a finite number in 20\.\.2000, got 10/);
  refused({ card: ['a4'] }, /^options\.card must be a string or an object, got an array/);
  refused({ design: { construction: 3 } }, /^options\.design\.construction must be 'auto', 'stairs' or 'boxes', got 3/);
  refused('a4', /^options must be an object, got 'a4'/);
  assert.throws(() => engine.analyse(bytes, { maps: { pitch: 1 } }), { code: 'InvalidArgument', message: /options\.maps\.pitch is not an option \(known: pitchMm\)/ });
  engine.design(bytes, { maps: { pitchMm: 1 } });
  assert.throws(() => engine.exportFile('pdf', { paper: 'letter' }), { code: 'InvalidArgument', message: /options\.paper is not an option \(known: title, page, colour, marks, layout, foldCuts, angleDeg\)/ });
  assert.throws(() => engine.exportFile('glb', { angleDeg: 200 }), { code: 'InvalidArgument', message: /options\.angleDeg must be a finite number in 0\.\.180, got 200/ });
  // Undefined is a missing key (a spread of optional fields writes them).
  assert.equal(engine.design(bytes, { maps: { pitchMm: 1 }, design: { gapMm: undefined } }).report.foldable, true);
});

// maps.h maxMapBytes: the maps' bytes are computed from the card and the pitch before anything is
// allocated; the 141 GB a 2 m card at 0.05 mm would need are refused as TooLarge, not tried.
test('a card whose maps the heap cannot hold is TooLarge, before it is allocated', () => {
  const bytes = fs.readFileSync(path.join(repoRoot, 'tests', 'data', 'models', 'house.glb'));
  const huge = { card: { widthMm: 2000, backHeightMm: 2000, floorDepthMm: 2000 }, maps: { pitchMm: 0.05 } };
  assert.throws(() => engine.design(bytes, huge), { code: 'TooLarge', message: /pitchMm .* need 140800 MB, over maxMapBytes/ });
  assert.throws(() => engine.analyse(bytes, huge), { code: 'TooLarge' });
  // The session is usable afterwards: the heap did not grow toward its limit.
  assert.equal(engine.design(bytes, { maps: { pitchMm: 1 } }).report.stable, true);
});

// engine report_json.h is the one serializer: the page's report and the CLI's --report file of
// the same design have the same keys, with the same counts, verdicts and texts (numbers within
// the rounding in which native and wasm maths may differ).
test("the wasm report and the CLI's --report file are the same JSON", () => {
  const file = path.join(repoRoot, 'tests', 'data', 'models', 'torus.glb');
  const reportFile = path.join(fs.mkdtempSync(path.join(os.tmpdir(), 'popcard-report-')), 'torus.json');
  const run = popcard('design', file, '--pitch', '1', '--report', reportFile);
  assert.equal(run.status, 0, run.stderr);
  const cli = JSON.parse(fs.readFileSync(reportFile, 'utf8'));
  const { report } = engine.design(fs.readFileSync(file), { maps: { pitchMm: 1 } });
  const same = (a, b, where) => {
    if (typeof a === 'number' && typeof b === 'number') {
      assert.ok(Math.abs(a - b) <= 1e-9 * Math.max(1, Math.abs(a)), `${where}: ${a} vs ${b}`);
    } else if (typeof a === 'object' && a !== null) {
      assert.deepEqual(Object.keys(b ?? {}), Object.keys(a), where);
      for (const key of Object.keys(a)) same(a[key], b[key], `${where}.${key}`);
    } else {
      assert.equal(b, a, where);
    }
  };
  same(cli, report, 'report');
  assert.ok(report.changes.some((c) => c.kind === 'hole'), 'the torus has its hole, spelt as the page reads it');
  assert.ok(report.stripCount > 0 && report.strength.length > 0 && typeof report.changes[0].segmentId === 'number');
});
