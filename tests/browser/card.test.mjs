// The designed card in the page: verdict, the fold slider, and the downloads, which must be
// the very files the CLI writes for the same model and options, and valid for real consumers.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { createRequire } from 'node:module';
import fs from 'node:fs';
import path from 'node:path';
import { cli } from '../js/cli.mjs';
import { openPage, outputDir, reportRow, repoRoot, withServedApp } from './browser.mjs';

const validator = createRequire(path.join(repoRoot, 'web', 'package.json'))('gltf-validator');
const house = path.join(repoRoot, 'tests', 'data', 'models', 'house.glb');
const app = withServedApp();

async function openWithModel(file) {
  const opened = await openPage(app.browser, app.server.url);
  await opened.page.waitForFunction(() => document.body.dataset.status === 'ready', null, { timeout: 60000 });
  await opened.page.setInputFiles('#file-input', file);
  await opened.page.waitForFunction((name) => document.getElementById('model-name').textContent === name &&
    document.body.dataset.status === 'ready', path.basename(file), { timeout: 60000 });
  return opened;
}

async function cardPixels(page) {
  await page.waitForTimeout(200);
  return page.locator('#card-view').screenshot();
}

test('the card says foldable and stable and changes as it opens', async () => {
  const { page, errors } = await openWithModel(house);
  assert.match(await page.locator('#verdict').textContent(), /Folds flat and stands up/);
  assert.match(await page.locator('#report').textContent(), /Foldableyes.*Stableyes/s);
  const shots = {};
  for (const angle of [0, 90, 180]) {
    await page.locator('#angle').fill(String(angle));
    assert.equal(await page.locator('#angle-value').textContent(), `${angle}°`);
    shots[angle] = await cardPixels(page);
    fs.writeFileSync(path.join(outputDir, `card-house-${angle}.png`), shots[angle]);
  }
  assert.notDeepEqual(shots[0], shots[90]);
  assert.notDeepEqual(shots[90], shots[180]);
  assert.notDeepEqual(shots[0], shots[180]);
  assert.deepEqual(errors, []);
  await page.close();
});

test('every download is the file the CLI writes, and real tools accept them', async () => {
  const { page, errors } = await openWithModel(house);
  const cliDir = fs.mkdtempSync(path.join(outputDir, 'cli-'));
  const outputs = { pdf: 'house.pdf', svg: 'house.svg', 'cut-svg': 'house-cut.svg', dxf: 'house.dxf', fold: 'house.fold', gltf: 'house.glb' };
  execFileSync(cli, ['design', house, ...Object.entries(outputs).flatMap(([flag, name]) => [`--${flag}`, path.join(cliDir, name)])]);
  for (const format of ['pdf', 'svg', 'cut-svg', 'dxf', 'fold', 'glb']) {
    const [download] = await Promise.all([page.waitForEvent('download'), page.click(`#downloads button[data-format="${format}"]`)]);
    const saved = path.join(outputDir, download.suggestedFilename());
    await download.saveAs(saved);
    const cliFile = path.join(cliDir, outputs[format === 'glb' ? 'gltf' : format]);
    assert.equal(path.basename(saved), path.basename(cliFile), `${format} file name`);
    assert.ok(fs.readFileSync(saved).equals(fs.readFileSync(cliFile)), `${format}: the page and the CLI differ`);
  }
  const info = execFileSync('pdfinfo', [path.join(outputDir, 'house.pdf')], { encoding: 'utf8' });
  assert.match(info, /Page size:\s+(595\.28 x 841\.89|841\.89 x 595\.28) pts \(A4\)/);
  const check = execFileSync(cli, ['check', path.join(outputDir, 'house.fold')], { encoding: 'utf8' });
  assert.match(check, /foldable/i);
  const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(path.join(outputDir, 'house.glb'))));
  assert.equal(report.issues.numErrors, 0, JSON.stringify(report.issues.messages.slice(0, 3)));
  assert.deepEqual(errors, []);
  await page.close();
});

test('the card is built from the construction chosen, and the report says which', async () => {
  const { page, errors } = await openWithModel(path.join(repoRoot, 'tests', 'data', 'models', 'stairs.glb'));
  assert.equal(await reportRow(page, 'Built from'), 'steps', 'the stairs are steps by default');
  assert.match(await page.locator('#report').textContent(), /Differs from the model.*outlines \d+ % from in front/s);
  // The stairs' steps are each a part of the model, and the stepped card shows them nearly whole.
  const partsShown = await reportRow(page, 'Parts shown');
  assert.match(partsShown, /^\d+ % of each, on average$/);
  assert.ok(parseInt(partsShown, 10) >= 80, partsShown);
  await page.selectOption('#construction', 'boxes');
  await page.waitForFunction(() => document.body.dataset.status === 'ready');
  await page.waitForFunction(() => [...document.querySelectorAll('#report dt')].some((dt) => dt.textContent === 'Built from' &&
    dt.nextElementSibling.textContent === 'boxes'));
  assert.match(await page.locator('#verdict').textContent(), /Folds flat/);
  assert.deepEqual(errors, []);
  await page.close();
});

test('an option change re-designs the card', async () => {
  const { page, errors } = await openWithModel(path.join(repoRoot, 'tests', 'data', 'models', 'stairs.glb'));
  const before = await page.locator('#report').textContent();
  await page.selectOption('#pitch', '1');
  await page.waitForFunction(() => document.body.dataset.status === 'ready');
  await page.waitForFunction((old) => document.getElementById('report').textContent !== old, before);
  assert.match(await page.locator('#verdict').textContent(), /Folds flat/);
  assert.deepEqual(errors, []);
  await page.close();
});

test('the verdict grades the card: good for the stairs, poor for a model it cannot show, poor and blank when it does not fit', async () => {
  const stairs = path.join(repoRoot, 'tests', 'data', 'models', 'stairs.glb');
  const { page, errors } = await openWithModel(stairs);
  const verdict = page.locator('#verdict');
  assert.equal(await verdict.getAttribute('data-verdict'), 'good');
  assert.match(await verdict.textContent(), /^✓ Looks like the model: likeness \d+\/100Folds flat and stands up by itself/);
  assert.equal(await page.locator('#downloads button[data-format="pdf"]').isDisabled(), false);
  // Fit off at 5 times true size: half a metre of stairs, of which 4 % is on the card.
  await page.uncheck('#auto-scale');
  await page.waitForFunction(() => document.body.dataset.status === 'ready');
  await page.fill('#scale', '5000');
  await page.locator('#scale').dispatchEvent('change');
  await page.waitForFunction(() => document.getElementById('verdict').classList.contains('blank'), null, { timeout: 60000 });
  assert.equal(await verdict.getAttribute('data-verdict'), 'poor');
  assert.match(await verdict.textContent(), /A blank card.*The model does not fit the card.*Try: /s);
  assert.equal(await page.locator('#verdict details').evaluate((details) => details.open), true, 'the reasons show');
  assert.equal(await page.locator('#downloads button[data-format="pdf"]').isDisabled(), true);
  // The spider turned side-on: its legs are too thin to cut and its body becomes steps.
  await page.setInputFiles('#file-input', path.join(repoRoot, 'tests', 'data', 'models', 'assimp', 'spider.glb'));
  await page.waitForFunction(() => document.getElementById('model-name').textContent === 'spider.glb' &&
    document.body.dataset.status === 'ready', null, { timeout: 60000 });
  await page.locator('#yaw').focus();
  for (let k = 0; k < 18; k++) await page.keyboard.press('ArrowRight');  // 90 degrees
  await page.waitForFunction(() => document.getElementById('verdict').dataset.verdict === 'poor', null, { timeout: 60000 });
  const poor = await verdict.textContent();
  assert.match(poor, /^✗ Looks little like the model: likeness \d+\/100/);
  assert.match(poor, /parts of the model were left out/);
  assert.equal(await page.locator('#verdict details').evaluate((details) => details.open), true, 'the reasons show');
  assert.equal(await page.locator('#downloads button[data-format="pdf"]').isDisabled(), false);
  assert.deepEqual(errors, []);
  await page.close();
});
