// popcard's own FOLD reader and checks as the consumer of the designs of real models: every
// design's FOLD file passes 'popcard check' with the verdict and counts of its design report,
// and copies of real designs broken by hand are rejected, naming what is wrong.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { popcard, repoRoot } from './cli.mjs';

const out = fs.mkdtempSync(path.join(os.tmpdir(), 'popcard-consumers-'));
const modelDir = path.join(repoRoot, 'tests', 'data', 'models');
// The shared models (../shared/models, copied here) and the assimp conversions.
const models = ['house', 'stairs', 'sphere', 'torus', 'bunny', 'assimp/duck', 'assimp/teapots', 'assimp/spider'];

/** Designs a model with the CLI's defaults; its FOLD path, parsed report and summary. */
function design(model) {
  const name = model.replace('/', '-');
  const fold = path.join(out, `${name}.fold`), report = path.join(out, `${name}.json`);
  const run = popcard('design', path.join(modelDir, `${model}.glb`), '--fold', fold, '--report', report);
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
    // The summary prints the report's construction and fidelity.
    assert.match(stdout, new RegExp(`\nconstruction ${report.construction}\n`));
    const f = report.fidelity;
    assert.match(stdout, new RegExp(`fidelity: volume ${f.volumeDifferencePercent.toFixed(1)} %, surface `
      + `${f.surfaceDifferencePercent.toFixed(1)} %, contour front ${f.contourDifferenceFrontPercent.toFixed(1)} %`));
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
  const leg = report.changes.find((c) => c.kind === 'Leg');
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
