// The card view moved by the engine's per-patch poses in Debian's Chromium: the page opens the
// hand-made v-fold crease patterns of tests/data/fold (no folded frame), shows and animates
// them and gives the engine's verdict, marking and naming the folds a check refuses; a bad
// FOLD file leaves the card on show; and with "Slanted folds" on, the tree of tetrahedra's card
// has v-structures whose poses on show are the engine's poseAt.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { openApp, outputDir, repoRoot, reportRow, waitReady, withServedApp } from './browser.mjs';

const foldDir = path.join(repoRoot, 'tests', 'data', 'fold');
const app = withServedApp();

/** Opens a FOLD file through "Choose a model…" and waits until its card is on show. */
async function openFold(page, file) {
  await page.setInputFiles('#file-input', file);
  const name = path.basename(file);
  await page.waitForFunction((wanted) => document.getElementById('model-name').textContent === wanted &&
    document.body.dataset.status === 'ready', name, { timeout: 60000 });
}

async function showAngle(page, angleDeg) {
  await page.locator('#angle').fill(String(angleDeg));
  await page.waitForTimeout(400);
}

// Share of pixels that differ (by more than 48 in R + G + B) between two screenshots.
function changedShare(page, a, b) {
  return page.evaluate(async ([first, second]) => {
    const decode = async (bytes) => {
      const bitmap = await createImageBitmap(new Blob([new Uint8Array(bytes)], { type: 'image/png' }));
      const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
      const context = canvas.getContext('2d');
      context.drawImage(bitmap, 0, 0);
      return context.getImageData(0, 0, bitmap.width, bitmap.height).data;
    };
    const [x, y] = [await decode(first), await decode(second)];
    let differing = 0;
    for (let i = 0; i < x.length; i += 4)
      if (Math.abs(x[i] - y[i]) + Math.abs(x[i + 1] - y[i + 1]) + Math.abs(x[i + 2] - y[i + 2]) > 48) differing++;
    return differing / (x.length / 4);
  }, [[...a], [...b]]);
}

// Share of pixels near the flagged folds' orange (card-view.js FLAGGED_COLOUR, 0xff8a00).
function orangeShare(page, png) {
  return page.evaluate(async (bytes) => {
    const bitmap = await createImageBitmap(new Blob([new Uint8Array(bytes)], { type: 'image/png' }));
    const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
    const context = canvas.getContext('2d');
    context.drawImage(bitmap, 0, 0);
    const { data } = context.getImageData(0, 0, bitmap.width, bitmap.height);
    let orange = 0;
    for (let i = 0; i < data.length; i += 4)
      if (Math.abs(data[i] - 255) + Math.abs(data[i + 1] - 138) + Math.abs(data[i + 2]) < 60) orange++;
    return orange / (data.length / 4);
  }, [...png]);
}

/** The largest |z| (mm) of the card's outline as it is on show: 0 when it lies in the sheet's plane. */
const depthOnShow = (page) => page.evaluate(() => {
  const points = document.getElementById('card-view').pointsMm();
  let worst = 0;
  for (let i = 2; i < points.length; i += 3) worst = Math.max(worst, Math.abs(points[i]));
  return worst;
});

test('the page opens a v-fold crease pattern, animates it from the engine\'s poses and says it works', async () => {
  const { page, errors } = await openApp(app);
  await openFold(page, path.join(foldDir, 'v-fold-crease.fold'));
  const verdict = page.locator('#verdict');
  assert.equal(await verdict.getAttribute('data-verdict'), 'works');
  assert.match(await verdict.textContent(), /A working card: it folds flat and stands up by itself/);
  assert.match(await verdict.textContent(), /rules for folds in any direction/);
  assert.equal(await reportRow(page, 'Opens'), 'from closed to flat');
  assert.equal(await reportRow(page, 'Pieces'), '4');
  const shots = {};
  for (const angle of [30, 90, 150]) {
    await showAngle(page, angle);
    shots[angle] = await page.locator('#card-view').screenshot();
    fs.writeFileSync(path.join(outputDir, `motion-v-fold-${angle}.png`), shots[angle]);
  }
  const moved = await changedShare(page, shots[30], shots[150]);
  assert.ok(moved > 0.01, `30° and 150° look the same (${(moved * 100).toFixed(2)} % of pixels differ)`);
  await page.screenshot({ path: path.join(outputDir, 'motion-v-fold-page.png') });
  // Closed and open flat: the whole outline in the sheet's plane (the view keeps sin t = 1e-3,
  // a tenth of a millimetre per 10 cm, between the sheets).
  for (const angle of [0, 180]) {
    await showAngle(page, angle);
    const depth = await depthOnShow(page);
    assert.ok(depth < 0.2, `at ${angle}° the card is ${depth} mm off flat`);
  }
  await showAngle(page, 45);
  assert.ok(await depthOnShow(page) > 20, 'at 45° the card stands');
  // It is the saved work now: a reload opens it again.
  await page.waitForTimeout(500);
  await page.reload();
  await page.waitForFunction(() => document.getElementById('model-name').textContent === 'v-fold-crease.fold' &&
    document.body.dataset.status === 'ready', null, { timeout: 60000 });
  assert.equal(await page.locator('#verdict').getAttribute('data-verdict'), 'works');
  assert.deepEqual(errors, []);
  await page.close();
});

test('a crease pattern with mountain and valley swapped is refused, its folds marked and named', async () => {
  const { page, errors } = await openApp(app);
  await openFold(page, path.join(foldDir, 'v-fold-swapped-crease.fold'));
  const verdict = page.locator('#verdict');
  assert.equal(await verdict.getAttribute('data-verdict'), 'refused');
  const text = await verdict.textContent();
  assert.match(text, /Not a working card: it does not fold/);
  assert.match(text, /marked the wrong way/);
  for (const fold of ['fold 2 \\(40\\.000, 0\\.000\\)-\\(68\\.284, 28\\.284\\)', 'fold 3', 'fold 4'])
    assert.match(text, new RegExp(`${fold}.*declared`), `${fold} is not named`);
  const flagged = await page.locator('.violation[data-kind="WrongAssignment"]').evaluateAll((items) => items.map((i) => i.dataset.folds));
  assert.equal(flagged.length, 3);
  await showAngle(page, 90);
  const png = await page.locator('#card-view').screenshot();
  fs.writeFileSync(path.join(outputDir, 'motion-v-fold-swapped.png'), png);
  const orange = await orangeShare(page, png);
  assert.ok(orange > 0.0005, `the refused folds are not marked on the card (${(orange * 100).toFixed(3)} % orange)`);
  assert.deepEqual(errors, []);
  await page.close();
});

test('a v-fold that locks opens only as far as the engine\'s motion goes, and says why', async () => {
  const { page, errors } = await openApp(app);
  await openFold(page, path.join(foldDir, 'v-fold-angle-broken-crease.fold'));
  assert.equal(await page.locator('#verdict').getAttribute('data-verdict'), 'refused');
  assert.match(await page.locator('#verdict').textContent(), /locks part of the way/);
  assert.match(await reportRow(page, 'Opens'), /^only from (2[0-9]|3[0-9])° to 180°$/);
  await showAngle(page, 5);
  assert.match(await page.locator('#angle-value').textContent(), /\(stops\)/);
  assert.deepEqual(errors, []);
  await page.close();
});

test('a damaged FOLD file gets a clear message and the card on show stays', async () => {
  const { page, errors } = await openApp(app);
  const card = await page.locator('#card-name').textContent();
  const verdict = await page.locator('#verdict').textContent();
  const bad = path.join(outputDir, 'damaged.fold');
  fs.writeFileSync(bad, '{"file_spec": 1.2, "vertices_coords": [[0, 0], [1, 0]], "edges_vertices": "none"}');
  await page.setInputFiles('#file-input', bad);
  await page.locator('#error').waitFor({ state: 'visible', timeout: 30000 });
  const message = await page.locator('#error').textContent();
  assert.match(message, /Could not open damaged\.fold/);
  assert.match(message, /not a FOLD file Popcard can read/);
  assert.match(message, /The card on show is still the one of bunny\.glb/);
  assert.equal(await page.locator('#card-name').textContent(), card);
  assert.equal(await page.locator('#verdict').textContent(), verdict);
  assert.equal(await page.locator('#model-name').textContent(), 'bunny.glb (sample)');
  assert.deepEqual(errors, []);
  await page.close();
});

test('with slanted folds on (the default), the tree of tetrahedra\'s card has v-structures moving as the engine\'s poseAt', async () => {
  const { page, errors } = await openApp(app);
  assert.equal(await page.locator('#v-folds').inputValue(), 'auto');
  await page.selectOption('#v-folds', 'off');
  await page.setInputFiles('#file-input', path.join(repoRoot, 'tests', 'data', 'models', 'slanted', 'tree.obj'));
  await page.waitForFunction(() => document.getElementById('model-name').textContent === 'tree.obj', null, { timeout: 60000 });
  await waitReady(page);
  assert.equal(await reportRow(page, 'Slanted folds'), 'off');
  const before = await page.locator('#report').textContent();
  await page.selectOption('#v-folds', 'auto');
  await page.waitForFunction((old) => document.body.dataset.status === 'ready' && document.body.dataset.strength === 'ready' &&
    document.getElementById('report').textContent !== old, before, { timeout: 90000 });
  assert.match(await reportRow(page, 'Slanted folds'), /^[1-9]\d* v-shaped pieces? for slanted faces$/);
  assert.equal(await reportRow(page, 'Foldable'), 'yes');
  assert.equal(await reportRow(page, 'Stable'), 'yes');
  await page.locator('#view-45').click();
  for (const angle of [30, 37, 90, 150]) {
    await showAngle(page, angle);
    const [shown, exact] = await page.evaluate(async (a) => {
      const view = document.getElementById('card-view');
      return [view.patchPoses(), await view.enginePoseAt(a)];
    }, angle);
    assert.equal(shown.length, exact.length);
    let rotation = 0, translation = 0;
    for (let k = 0; k < exact.length; k++) {
      const d = Math.abs(shown[k] - exact[k]);
      if (k % 12 < 9) rotation = Math.max(rotation, d);
      else translation = Math.max(translation, d);
    }
    assert.ok(rotation < 2e-3 && translation < 0.2, `at ${angle}°: rotation ${rotation}, translation ${translation} mm from poseAt`);
    if (angle !== 37) fs.writeFileSync(path.join(outputDir, `motion-tree-vfolds-${angle}.png`), await page.locator('#card-view').screenshot());
  }
  await page.screenshot({ path: path.join(outputDir, 'motion-tree-vfolds-page.png') });
  assert.deepEqual(errors, []);
  await page.close();
});
