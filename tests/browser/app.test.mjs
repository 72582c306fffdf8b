// The served page in Debian's Chromium: the sample renders, models load by file input and by
// drop, bad files give a readable error and the page keeps working.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { nonBackgroundShare, openPage, outputDir, repoRoot, withServedApp } from './browser.mjs';

const PAPER = [0xf7, 0xf4, 0xee];  // the viewer's background colour
const app = withServedApp();

async function waitForStatus(page, status) {
  await page.waitForFunction((s) => document.body.dataset.status === s, status, { timeout: 30000 });
}

test('the sample model renders with its stats and no console error', async () => {
  const { page, errors } = await openPage(app.browser, app.server.url);
  await waitForStatus(page, 'ready');
  await page.waitForTimeout(300);  // a few frames after the model is added
  assert.match(await page.locator('#model-name').textContent(), /bunny/);
  assert.match(await page.locator('#stats').textContent(), /3,674/);
  const share = await nonBackgroundShare(page, '#view', PAPER);
  assert.ok(share > 0.02, `only ${(share * 100).toFixed(2)} % of the canvas differs from the background`);
  await page.screenshot({ path: path.join(outputDir, 'app-sample.png') });
  assert.deepEqual(errors, []);
  await page.close();
});

test('a model chosen with the file picker replaces the sample', async () => {
  const { page, errors } = await openPage(app.browser, app.server.url);
  await waitForStatus(page, 'ready');
  await page.setInputFiles('#file-input', path.join(repoRoot, 'tests', 'data', 'models', 'torus.glb'));
  await page.waitForFunction(() => document.getElementById('model-name').textContent === 'torus.glb');
  await waitForStatus(page, 'ready');
  assert.match(await page.locator('#stats').textContent(), /3,072/);
  assert.deepEqual(errors, []);
  await page.close();
});

test('a dropped model loads', async () => {
  const { page, errors } = await openPage(app.browser, app.server.url);
  await waitForStatus(page, 'ready');
  const bytes = [...fs.readFileSync(path.join(repoRoot, 'tests', 'data', 'models', 'stairs.glb'))];
  const transfer = await page.evaluateHandle((data) => {
    const dt = new DataTransfer();
    dt.items.add(new File([new Uint8Array(data)], 'stairs.glb', { type: 'model/gltf-binary' }));
    return dt;
  }, bytes);
  await page.dispatchEvent('body', 'drop', { dataTransfer: transfer });
  await page.waitForFunction(() => document.getElementById('model-name').textContent === 'stairs.glb');
  await waitForStatus(page, 'ready');
  assert.match(await page.locator('#stats').textContent(), /72/);
  assert.deepEqual(errors, []);
  await page.close();
});

test('a malformed file shows a readable error and the page still works', async () => {
  const { page, errors } = await openPage(app.browser, app.server.url);
  await waitForStatus(page, 'ready');
  await page.setInputFiles('#file-input', {
    name: 'broken.glb', mimeType: 'model/gltf-binary', buffer: Buffer.from('this is not a model'),
  });
  await waitForStatus(page, 'error');
  const message = await page.locator('#error').textContent();
  assert.match(message, /Could not make a card from broken\.glb/);
  assert.match(message, /not a glTF/);
  await page.setInputFiles('#file-input', path.join(repoRoot, 'tests', 'data', 'models', 'house.glb'));
  await waitForStatus(page, 'ready');
  assert.equal(await page.locator('#error').isHidden(), true);
  assert.deepEqual(errors, []);
  await page.close();
});

// assimp's triangle.stl is one flat triangle: placed on the card it lies against the back or the
// floor, so there is nothing to pop up. The page says so and keeps the card it had.
test('a flat model gets an error that says why, and the previous card stays', async () => {
  const { page, errors } = await openPage(app.browser, app.server.url);
  await waitForStatus(page, 'ready');
  const before = await page.locator('#report').textContent();
  await page.setInputFiles('#file-input', '/usr/share/assimp/models/STL/triangle.stl');
  await waitForStatus(page, 'error');
  const message = await page.locator('#error').textContent();
  assert.match(message, /Could not make a card from triangle\.stl/);
  assert.match(message, /lies flat against the back or the floor/);
  assert.match(message, /turn or tilt a flat one/);
  assert.equal(await page.locator('#report').textContent(), before);
  assert.deepEqual(errors, []);
  await page.close();
});

test('the app is served under a strict Content-Security-Policy and .wasm as application/wasm', async () => {
  const page = await fetch(app.server.url);
  const csp = page.headers.get('content-security-policy');
  assert.match(csp, /script-src 'self' 'wasm-unsafe-eval'/);
  assert.doesNotMatch(csp, /'unsafe-eval'|'unsafe-inline'/);
  const wasm = await fetch(new URL('engine/popcard.wasm', app.server.url));
  assert.equal(wasm.headers.get('content-type'), 'application/wasm');
});

test('the debug view draws the 45-degree segment and depth maps', async () => {
  const { page, errors } = await openPage(app.browser, app.server.url);
  await waitForStatus(page, 'ready');
  await page.click('#maps-debug summary');
  await page.waitForFunction(() => document.getElementById('maps-debug').dataset.drawn === 'true');
  assert.match(await page.locator('#maps-caption').textContent(), /cells at 0\.5 mm, \d+ surface segments/);
  const distinctColours = () => page.evaluate(() => {
    const canvas = document.getElementById('maps-canvas');
    const { data } = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height);
    const colours = new Set();
    for (let i = 0; i < data.length; i += 4) colours.add((data[i] << 16) | (data[i + 1] << 8) | data[i + 2]);
    return colours.size;
  });
  assert.ok(await distinctColours() > 5);
  await page.selectOption('#maps-mode', 'depth');
  assert.ok(await distinctColours() > 20, 'the depth map has a gradient');
  await page.locator('#maps-debug').screenshot({ path: path.join(outputDir, 'maps-debug.png') });
  assert.deepEqual(errors, []);
  await page.close();
});
