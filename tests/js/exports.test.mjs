// The engine's exports judged by real consumers: poppler (pdfinfo, pdftotext), the Khronos glTF
// validator, libxml2 (xmllint) and popcard's own FOLD reader, on files the CLI writes.
// POPCARD_CLI picks the popcard binary (default build/bin/popcard).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync, spawnSync } from 'node:child_process';
import { createRequire } from 'node:module';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { popcard, repoRoot } from './cli.mjs';

const requireFromWeb = createRequire(path.join(repoRoot, 'web', 'package.json'));
const validator = requireFromWeb('gltf-validator');
const out = fs.mkdtempSync(path.join(os.tmpdir(), 'popcard-exports-'));
const house = path.join(repoRoot, 'tests', 'data', 'models', 'house.glb');
const golden = (name) => path.join(repoRoot, 'tests', 'golden', `plan_${name}.fold`);

function files(prefix) {
  const names = { pdf: 'card.pdf', svg: 'card.svg', 'cut-svg': 'cut.svg', dxf: 'card.dxf', fold: 'card.fold', gltf: 'card.glb', report: 'report.json' };
  const paths = Object.fromEntries(Object.entries(names).map(([k, v]) => [k, path.join(out, `${prefix}-${v}`)]));
  const args = Object.entries(paths).flatMap(([k, p]) => [`--${k}`, p]);
  return { paths, args };
}

const pageSize = (pdf) => /Page size:\s+(.*)/.exec(execFileSync('pdfinfo', [pdf], { encoding: 'utf8' }))[1].trim();

function hasTool(name) {
  return spawnSync('sh', ['-c', `command -v ${name}`]).status === 0;
}

test('design house.glb on an A4-portrait card: every file is accepted by its consumer', async () => {
  const { paths, args } = files('portrait');
  const run = popcard('design', house, '--width-mm', '150', '--back-mm', '80', '--floor-mm', '80', ...args);
  assert.equal(run.status, 0, run.stderr);
  assert.match(run.stdout, /foldable yes/);

  assert.equal(pageSize(paths.pdf), '595.28 x 841.89 pts (A4)');
  const text = execFileSync('pdftotext', [paths.pdf, '-'], { encoding: 'utf8' });
  for (const phrase of ['cut (solid)', 'mountain fold (dash-dot)', 'valley fold (dashed)', '25 mm', 'Print at 100 % / Actual size',
    'BACK (stands up)', 'FLOOR (lies on the table)', '2. Score every fold line', '3. Cut every solid line',
    'inner openings first', '4. Pre-crease each fold', '6. Close it'])
    assert.ok(text.includes(phrase), `pdftotext lacks "${phrase}"`);

  const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(paths.gltf)));
  assert.equal(report.issues.numErrors, 0, JSON.stringify(report.issues.messages));
  assert.equal(report.issues.numWarnings, 0, JSON.stringify(report.issues.messages));

  const check = popcard('check', paths.fold);
  assert.equal(check.status, 0, check.stdout + check.stderr);
  assert.match(check.stdout, /foldable yes\n/);
  assert.match(check.stdout, /stable yes\n/);

  const fold = JSON.parse(fs.readFileSync(paths.fold, 'utf8'));
  assert.equal(fold.file_spec, 1.2);
  for (const key of ['vertices_coords', 'edges_vertices', 'edges_assignment', 'edges_foldAngle', 'faces_vertices'])
    assert.ok(Array.isArray(fold[key]) && fold[key].length > 0, key);
  assert.deepEqual(fold.file_frames[0].frame_classes, ['foldedForm']);

  const design = JSON.parse(fs.readFileSync(paths.report, 'utf8'));
  assert.equal(design.foldable, true);
  assert.equal(design.stable, true);

  const dxf = fs.readFileSync(paths.dxf, 'utf8');
  assert.match(dxf, /\$ACADVER\n1\nAC1009\n/);
  assert.match(dxf, /\$INSUNITS\n70\n4\n/);

  if (hasTool('xmllint')) execFileSync('xmllint', ['--noout', paths.svg, paths['cut-svg']]);
  const cut = fs.readFileSync(paths['cut-svg'], 'utf8');
  assert.ok(!cut.includes('dasharray') && !cut.includes('<text'));
  assert.match(cut, /width="160mm" height="170mm" viewBox="0 0 160 170"/);
});

test('the a4 card lies on A4 landscape with the notes on page 2, the house\'s own card upright; --page letter', () => {
  const { paths, args } = files('default');
  assert.equal(popcard('design', house, '--card', 'a4', ...args).status, 0);
  assert.equal(pageSize(paths.pdf), '841.89 x 595.28 pts (A4)');
  assert.match(execFileSync('pdfinfo', [paths.pdf], { encoding: 'utf8' }), /Pages:\s+2\n/);
  // By default the house gets the A4 card; --card auto the card in which it is largest that
  // prints on the page: A4 or US Letter folded along its short side, each upright on its sheet.
  assert.match(popcard('design', house).stdout, /\ncard a4: 277\.0 x 95\.0 \+ 95\.0 mm, bound used 90\.0 %\n/);
  const picked = path.join(out, 'picked.pdf'), pickedLetter = path.join(out, 'picked-letter.pdf');
  const a4 = popcard('design', house, '--card', 'auto', '--pdf', picked);
  assert.match(a4.stdout, /\ncard a4-short \(picked for the model\): 190\.0 x 138\.0 \+ 138\.0 mm, bound used 90\.0 %\n/);
  assert.equal(pageSize(picked), '595.28 x 841.89 pts (A4)');
  const us = popcard('design', house, '--card', 'auto', '--page', 'letter', '--pdf', pickedLetter);
  assert.match(us.stdout, /\ncard letter-short \(picked for the model\): 195\.0 x 129\.0 \+ 129\.0 mm/);
  assert.match(pageSize(pickedLetter), /^612 x 792 pts/);
  assert.match(popcard('design', house, '--card', 'a4', '--width-mm', '200').stderr, /not both/);
  assert.match(popcard('design', house, '--card', 'postcard').stderr, /unknown card preset "postcard"; known: a4, a4-short/);
  const letter = path.join(out, 'letter.pdf');
  const run = popcard('design', house, '--width-mm', '150', '--back-mm', '80', '--floor-mm', '80', '--page', 'letter', '--pdf', letter);
  assert.equal(run.status, 0, run.stderr);
  assert.match(pageSize(letter), /^612 x 792 pts/);
});

test('check: verdicts of the golden FOLD files, exit 2 for unreadable input', () => {
  assert.equal(popcard('check', golden('box')).status, 0);
  assert.equal(popcard('check', golden('staircase_leg')).status, 0);
  const loose = popcard('check', golden('staircase'));
  assert.equal(loose.status, 1);
  assert.match(loose.stdout, /stable no\n/);
  const junk = path.join(out, 'junk.fold');
  fs.writeFileSync(junk, '{"file_spec": 1.2');
  const bad = popcard('check', junk);
  assert.equal(bad.status, 2);
  assert.match(bad.stderr, /ParseError/);
});

test('check: hand-made v-fold crease patterns without a folded form get the general checks', async () => {
  const crease = (name) => path.join(repoRoot, 'tests', 'data', 'fold', `v-fold-${name}-crease.fold`);
  // Classic 45/45 v on the central fold: the engine stands it up itself, and it folds and holds.
  const classic = popcard('check', path.join(repoRoot, 'tests', 'data', 'fold', 'v-fold-crease.fold'));
  assert.equal(classic.status, 0, classic.stdout + classic.stderr);
  assert.match(classic.stdout, /^patches 4\nfolds 5\n/);
  assert.match(classic.stdout, /foldable yes\nviolations 0\nstable yes\ndegrees_of_freedom 0\n/);
  // Its ridge turned to 10 degrees: the card locks on the way closed (spec 2.5: at 28.43 degrees).
  const broken = popcard('check', crease('angle-broken'));
  assert.equal(broken.status, 1, broken.stdout + broken.stderr);
  assert.match(broken.stdout, /foldable no\n/);
  assert.match(broken.stdout, /NoMotion: no configuration: patch \d and patch \d lock: .* at 20\.000 deg/);
  // Mountain and valley swapped: no way to stand it up that bends the folds as declared.
  const swapped = popcard('check', crease('swapped'));
  assert.equal(swapped.status, 1, swapped.stdout + swapped.stderr);
  assert.equal((swapped.stdout.match(/WrongAssignment/g) || []).length, 3, swapped.stdout);
  // Written back by export, it has a folded form with the true fold angles (spec 7).
  const exported = path.join(out, 'v-fold.fold');
  const run = popcard('export', path.join(repoRoot, 'tests', 'data', 'fold', 'v-fold-crease.fold'), '--fold', exported);
  assert.equal(run.status, 0, run.stderr);
  const angles = JSON.parse(fs.readFileSync(exported, 'utf8')).edges_foldAngle;
  assert.ok(angles.some((a) => Math.abs(a - 109.4712) < 1e-3), JSON.stringify(angles));
  assert.equal(popcard('check', exported).status, 0);
  // The GLB of the v-fold half open, from the motion of its patches.
  const glb = path.join(out, 'v-fold-45.glb');
  const half = popcard('export', path.join(repoRoot, 'tests', 'data', 'fold', 'v-fold-crease.fold'), '--gltf', glb, '--angle', '45');
  assert.equal(half.status, 0, half.stderr);
  const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(glb)));
  assert.equal(report.issues.numErrors, 0, JSON.stringify(report.issues.messages));
});

test('export: a FOLD file becomes a one-page A4 PDF and a valid GLB at any angle', async () => {
  const pdf = path.join(out, 'box.pdf');
  const glb = path.join(out, 'box.glb');
  assert.equal(popcard('export', golden('box'), '--pdf', pdf, '--gltf', glb, '--angle', '60').status, 0);
  assert.equal(pageSize(pdf), '595.28 x 841.89 pts (A4)');
  assert.match(execFileSync('pdfinfo', [pdf], { encoding: 'utf8' }), /Pages:\s+1\n/);
  const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(glb)));
  assert.equal(report.issues.numErrors, 0, JSON.stringify(report.issues.messages));
});

// tests/data/fold/vstage-*.fold: the v-structures the v-stage finds on the slanted models of
// tests/support/slanted_models.h, in a bare card (written by popcard_vfold_pictures): the tree of
// tetrahedra, the series of blocks, and the fan of two levels (a v-path with a restored ridge).
for (const [name, slantedSides] of [['tree', 6], ['blocks', 8], ['v-path-2', 2]]) {
  test(`v-structures: vstage-${name}.fold checks, and its GLB is valid at 30, 90 and 150 degrees`, async () => {
    const file = path.join(repoRoot, 'tests', 'data', 'fold', `vstage-${name}.fold`);
    const check = popcard('check', file);
    assert.equal(check.status, 0, check.stdout + check.stderr);
    assert.match(check.stdout, /foldable yes\n/);
    assert.match(check.stdout, /stable yes\n/);
    assert.match(check.stdout, /degrees_of_freedom 0\n/);
    // Side folds fold by 2 atan K at 90 degrees, not 90 (spec 2.2, 2.6): none of them is +-90.
    const fold = JSON.parse(fs.readFileSync(file, 'utf8'));
    const slanted = fold.edges_foldAngle.filter((a, k) => fold.edges_assignment[k] === 'V' && Math.abs(Math.abs(a) - 90) > 1);
    assert.ok(slanted.length >= slantedSides, JSON.stringify(fold.edges_foldAngle));
    for (const angle of [30, 90, 150]) {
      const glb = path.join(out, `${name}-${angle}.glb`);
      const exported = popcard('export', file, '--gltf', glb, '--angle', String(angle));
      assert.equal(exported.status, 0, exported.stderr);
      const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(glb)));
      assert.equal(report.issues.numErrors, 0, `${angle}: ${JSON.stringify(report.issues.messages)}`);
    }
  });
}
