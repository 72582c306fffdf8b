// popcard's own FOLD reader and checks as the consumer of the designs of real models: every
// design's FOLD file passes 'popcard check' with the verdict and counts of its design report,
// and copies of real designs broken by hand are rejected, naming what is wrong.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { popcard, repoRoot } from './cli.mjs';
import { worstTriangleRatio } from './bar-hinge.mjs';

const out = fs.mkdtempSync(path.join(os.tmpdir(), 'popcard-consumers-'));
const modelDir = path.join(repoRoot, 'tests', 'data', 'models');
// The shared models (../shared/models, copied here) and the assimp conversions.
const models = ['house', 'stairs', 'sphere', 'torus', 'bunny', 'assimp/duck', 'assimp/teapots', 'assimp/spider'];

/** Designs a model with the CLI's defaults (and `extra` options); its FOLD path, parsed report and summary. */
function design(model, ...extra) {
  const name = model.replace('/', '-');
  const fold = path.join(out, `${name}.fold`), report = path.join(out, `${name}.json`);
  const run = popcard('design', path.join(modelDir, `${model}.glb`), '--fold', fold, '--report', report, ...extra);
  assert.equal(run.status, 0, `design ${model}: ${run.stderr}`);
  return { fold, report: JSON.parse(fs.readFileSync(report, 'utf8')), stdout: run.stdout };
}

/** `popcard check` of a FOLD file: exit status, output, and its "key value" lines as an object. */
function check(fold) {
  const run = popcard('check', fold);
  const fields = Object.fromEntries(run.stdout.split('\n').map((line) => /^(\w+) ?(.*)$/.exec(line)).filter(Boolean)
    .map(([, key, value]) => [key, value]));
  return { ...run, fields };
}

/** Writes a changed copy of a FOLD document and checks it. */
function checkBroken(name, doc) {
  const file = path.join(out, `${name}.fold`);
  fs.writeFileSync(file, JSON.stringify(doc));
  return check(file);
}

const yesNo = (flag) => (flag ? 'yes' : 'no');

for (const model of models) {
  test(`${model}: its FOLD passes popcard check with the design report's verdict and counts`, () => {
    const { fold, report, stdout } = design(model);
    const { status, stdout: checked, stderr, fields } = check(fold);
    assert.equal(status, 0, `check ${model}: ${checked}${stderr}`);
    assert.equal(fields.foldable, 'yes');
    assert.equal(fields.stable, 'yes');
    assert.equal(fields.violations, '0');
    assert.equal(fields.degrees_of_freedom, '0');
    assert.equal(fields.foldable, yesNo(report.foldable));
    assert.equal(fields.stable, yesNo(report.stable));
    assert.match(stdout, new RegExp(`^foldable ${fields.foldable}\nstable ${fields.stable}\n`));
    assert.deepEqual([fields.patches, fields.folds, fields.cuts].map(Number), [report.patchCount, report.foldCount, report.cutCount]);
    // The placement in the report and the FOLD file takes the model's bounds (popcard info) to
    // where the fit puts them: on the floor, against the back, centred on the width of the
    // default card (A4 folded along its long side).
    const matrix = report.placement.modelToCardMm;
    assert.deepEqual(JSON.parse(fs.readFileSync(fold, 'utf8'))['popcard:modelToCardMm'], matrix);
    const info = popcard('info', path.join(modelDir, `${model}.glb`)).stdout;
    const bound = (key) => /^\S+ (\S+) (\S+) (\S+)$/m.exec(info.split('\n').find((l) => l.startsWith(key))).slice(1).map(Number);
    const [lo, hi] = [bound('bounds_min_m'), bound('bounds_max_m')];
    const card = (p, row) => matrix[row] * p[0] + matrix[4 + row] * p[1] + matrix[8 + row] * p[2] + matrix[12 + row];
    // popcard info prints 6 significant digits: 1e-6 of the card.
    assert.ok(Math.abs(card(lo, 1)) < 1e-3, `${model} stands on the floor`);
    assert.ok(Math.abs(card(lo, 2)) < 1e-3, `${model} touches the back`);
    assert.deepEqual([report.placement.cardPreset, report.placement.cardPresetAuto], ['a4', false], model);
    assert.match(stdout, new RegExp(`\ncard a4: ${report.card.widthMm.toFixed(1)} x `));
    assert.ok(Math.abs((card(lo, 0) + card(hi, 0)) / 2 - report.card.widthMm / 2) < 1e-3, `${model} is centred`);
    // The fit takes the model to 90 % of the closed card's bound (or of its width), or to 95 %
    // where that card gets less wrong (designFromMesh): of these models only the spider's does.
    const used = model === 'assimp/spider' ? 95 : 90;
    assert.ok(Math.abs(report.placement.boundUsedPercent - used) < 1e-6, `${model}: ${report.placement.boundUsedPercent}`);
    // The summary prints the report's construction and fidelity.
    assert.match(stdout, new RegExp(`\nconstruction ${report.construction}\n`));
    const f = report.fidelity;
    assert.match(stdout, new RegExp(`fidelity: volume ${f.volumeDifferencePercent.toFixed(1)} %, surface `
      + `${f.surfaceDifferencePercent.toFixed(1)} %, contour front ${f.contourDifferenceFrontPercent.toFixed(1)} %`));
  });
}

/** Asserts vertices_vertices and vertices_edges list each vertex's edges counter-clockwise. */
function assertVertexAdjacency(doc, name) {
  const { vertices_coords: coords, edges_vertices: edges, vertices_vertices: around, vertices_edges: incident } = doc;
  assert.equal(around.length, coords.length, `${name}: vertices_vertices per vertex`);
  assert.equal(incident.length, coords.length, `${name}: vertices_edges per vertex`);
  const degree = new Array(coords.length).fill(0);
  for (const [a, b] of edges) degree[a]++, degree[b]++;
  coords.forEach((p, v) => {
    assert.equal(around[v].length, degree[v], `${name}: vertex ${v} lists every edge`);
    let previous = -1;
    around[v].forEach((n, i) => {
      const [a, b] = edges[incident[v][i]];
      assert.ok((a === v && b === n) || (a === n && b === v), `${name}: vertex ${v}'s edge ${i} joins it to ${n}`);
      const angle = (Math.atan2(coords[n][1] - p[1], coords[n][0] - p[0]) + 2 * Math.PI) % (2 * Math.PI);
      assert.ok(angle >= previous, `${name}: vertex ${v}'s neighbours run counter-clockwise`);
      previous = angle;
    });
  });
}

// The FOLD writer's triangles before the constrained Delaunay triangulation, as measured on the
// shared models' cards (the ear-clipped file of the bunny is tests/data/fold/bunny-ear-clipped.fold).
const earClippedWorstRatio = { house: 80.2, stairs: 160.3, sphere: 1853.0, torus: 2027.5, bunny: 35165.0 };
// What a patch's own outline forces: a strip w wide between two outline edges L long has no
// triangulation less thin than about L / w without vertices on its outline, which it shares with
// its neighbours (the worst triangles left, e.g. the stairs' 1 x 89.5 mm strip, are such strips).
// The designer's strips on these cards (the a4 card, 95 mm a half) are at least 1 mm wide and
// under 100 mm long.
const worstRatioBound = 100;

for (const model of ['house', 'stairs', 'sphere', 'torus', 'bunny']) {
  test(`${model}: FOLD faces are well-shaped triangles, vertices list their edges, split cuts check the same`, () => {
    const { fold } = design(model, '--card', 'a4');
    const doc = JSON.parse(fs.readFileSync(fold, 'utf8'));
    assert.ok(doc.faces_vertices.every((f) => f.length === 3), 'every face is a triangle');
    const worst = worstTriangleRatio(doc.vertices_coords, doc.faces_vertices);
    console.log(`${model}: worst triangle length/width ${worst.toFixed(1)} (ear clipping: ${earClippedWorstRatio[model]})`);
    assert.ok(worst <= worstRatioBound, `${model}: worst triangle ratio ${worst}`);
    assertVertexAdjacency(doc, model);

    const splitFold = path.join(out, `${model}-split.fold`);
    const exported = popcard('export', fold, '--fold', splitFold, '--fold-cuts', 'split');
    assert.equal(exported.status, 0, exported.stderr);
    const split = JSON.parse(fs.readFileSync(splitFold, 'utf8'));
    assert.ok(doc.edges_assignment.includes('C'));
    assert.ok(!split.edges_assignment.includes('C'), 'no C edge once cuts are split');
    assert.equal(split.vertices_coords.length, split.file_frames[0].vertices_coords.length);
    assertVertexAdjacency(split, `${model} (split cuts)`);
    const [withC, withB] = [check(fold), check(splitFold)];
    assert.equal(withB.status, withC.status, withB.stdout);
    assert.equal(withB.stdout, withC.stdout, 'popcard check says the same of both');
  });
}

test('--construction picks stairs or boxes, and refuses anything else', () => {
  const house = path.join(modelDir, 'house.glb');
  for (const construction of ['stairs', 'boxes']) {
    const report = path.join(out, `house-${construction}.json`);
    const run = popcard('design', house, '--pitch', '1', '--construction', construction, '--report', report);
    assert.equal(run.status, 0, run.stderr);
    assert.equal(JSON.parse(fs.readFileSync(report, 'utf8')).construction, construction);
  }
  const bad = popcard('design', house, '--construction', 'domes');
  assert.equal(bad.status, 2);
  assert.match(bad.stderr, /--construction must be auto, stairs or boxes, not 'domes'/);
});

test('a real design with one fold turned from mountain to valley: WrongAssignment', () => {
  const doc = JSON.parse(fs.readFileSync(design('house').fold, 'utf8'));
  const edge = doc.edges_assignment.indexOf('M');
  assert.ok(edge >= 0);
  doc.edges_assignment[edge] = 'V';
  doc.edges_foldAngle[edge] = -doc.edges_foldAngle[edge];
  const { status, stdout, fields } = checkBroken('house-valley', doc);
  assert.equal(status, 1, stdout);
  assert.equal(fields.foldable, 'no');
  assert.match(stdout, /WrongAssignment: fold \d+ .* is declared valley but its arrangement makes it a mountain/);
});

test('a real design with a fold moved 1 mm in the crease pattern: MisplacedFold', () => {
  const doc = JSON.parse(fs.readFileSync(design('house').fold, 'utf8'));
  const points = doc.vertices_coords;
  // The longest mountain fold, with every crease-pattern vertex on its line; the folded form
  // stays where it was. (Moving the valley fold along the top of the house would fold faces
  // over each other, which the reader rejects before any check.)
  const folds = doc.edges_vertices.filter((e, i) => doc.edges_assignment[i] === 'M');
  const span = ([a, b]) => Math.abs(points[a][0] - points[b][0]);
  const longest = folds.reduce((best, e) => (span(e) > span(best) ? e : best));
  const u = points[longest[0]][1];
  const [x0, x1] = [points[longest[0]][0], points[longest[1]][0]].sort((a, b) => a - b);
  for (const p of points) if (p[1] === u && p[0] >= x0 && p[0] <= x1) p[1] = u + 1;
  const { status, stdout, stderr, fields } = checkBroken('house-moved', doc);
  assert.equal(status, 1, stdout + stderr);
  assert.equal(fields.foldable, 'no');
  // The patches on either side no longer fit their planes, so the check may name the moved
  // fold or a fold of a patch it distorted; either way a fold is off its planes' meeting line.
  assert.match(stdout, /MisplacedFold: fold \d+ \([\d.]+, [\d.]+\)-\([\d.]+, [\d.]+\) .* is not where the two planes meet/);
});

test('a real design with the foot of a support leg cut: not stable, the freed patches named', () => {
  const { fold, report } = design('stairs');
  const leg = report.changes.find((c) => c.kind === 'leg');
  assert.ok(leg, 'the stairs design has support legs');
  const doc = JSON.parse(fs.readFileSync(fold, 'utf8'));
  const points = doc.vertices_coords;
  // The leg's folds on the floor half of the sheet (u < 0) become cuts.
  let cut = 0;
  doc.edges_vertices.forEach(([a, b], i) => {
    const onLeg = [a, b].every((v) => points[v][1] < 0 && points[v][0] >= leg.xMinMm && points[v][0] <= leg.xMaxMm);
    if (onLeg && 'MV'.includes(doc.edges_assignment[i])) doc.edges_assignment[i] = 'C', doc.edges_foldAngle[i] = 0, cut++;
  });
  assert.ok(cut > 0);
  const { status, stdout, fields } = checkBroken('stairs-no-leg', doc);
  assert.equal(status, 1, stdout);
  assert.equal(fields.stable, 'no');
  assert.ok(Number(fields.degrees_of_freedom) > 0, stdout);
  assert.match(fields.movable_patches, /^\d+( \d+)*$/);
});

/** `popcard design` of a model with extra options; its parsed report and summary. */
function designWith(model, name, ...options) {
  const report = path.join(out, `${name}.json`);
  const run = popcard('design', path.join(modelDir, `${model}.glb`), '--report', report, ...options);
  assert.equal(run.status, 0, `design ${model}: ${run.stderr}`);
  return { report: JSON.parse(fs.readFileSync(report, 'utf8')), stdout: run.stdout };
}

/** The summary's grade line as the report's grade would print it. */
function gradeLine(grade) {
  const reasons = grade.reasons.map((r) => r.text).join('; ');
  return `grade ${grade.level}${grade.blank ? ', blank' : ''} (likeness ${grade.score})${reasons ? `: ${reasons}` : ''}`;
}

test('the grade: the stairs good, the duck at true size poor on a blank card, in the report and the summary', () => {
  const stairs = designWith('stairs', 'stairs-graded');
  const { grade } = stairs.report;
  assert.equal(grade.level, 'good');
  assert.ok(grade.score >= 70 && grade.score <= 100, `score ${grade.score}`);
  assert.deepEqual(grade.tips, []);
  assert.equal(grade.blank, false);
  assert.ok(stairs.stdout.split('\n').includes(gradeLine(grade)), stairs.stdout);

  // The 1.65 m duck at 1000 mm per metre on the A4 card: a sliver of it on the card, no cuts.
  // (An explicit scale keeps the card picked for the model's shape: the tall A4 card, on which
  // a larger sliver pops up with cuts.)
  const duck = designWith('assimp/duck', 'duck-true-size', '--scale', '1000', '--card', 'a4');
  const blank = duck.report.grade;
  assert.equal(blank.level, 'poor');
  assert.equal(blank.blank, true);
  assert.equal(blank.score, 0);
  assert.equal(blank.reasons[0].code, 'blankCard');
  assert.ok(blank.reasons.some((r) => r.code === 'modelDoesNotFit'), JSON.stringify(blank.reasons));
  for (const note of [...blank.reasons, ...blank.tips]) {
    assert.match(note.code, /^[a-z][A-Za-z]+$/);
    assert.ok(note.text.length > 0);
  }
  assert.ok(blank.tips.some((t) => t.code === 'fitCard'), JSON.stringify(blank.tips));
  assert.match(duck.stdout, /^grade poor, blank \(likeness 0\): The card is blank/m);
  assert.ok(duck.stdout.split('\n').includes(gradeLine(blank)), duck.stdout);
  assert.match(duck.stdout, new RegExp(`^tips: ${blank.tips[0].text.replace(/[()]/g, '\\$&')}`, 'm'));
});
