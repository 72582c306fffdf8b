// Every way a model gets into the page, in Debian's Chromium: the shared models by file input
// and by drop, the sample buttons, ?model=, OBJ / STL / PLY through three.js, a meshopt-
// compressed GLB the engine refuses and three.js decodes; plus the progress bar and the
// cancelling of a run by a newer one.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { nonBackgroundShare, openPage, repoRoot, withServedApp } from './browser.mjs';
import { meshoptGlb } from '../support/meshopt-glb.mjs';

const PAPER = [0xf7, 0xf4, 0xee];
const SHARED = path.join(repoRoot, 'tests', 'data', 'models');
const ASSIMP = '/usr/share/assimp/models';
const app = withServedApp();

async function waitForStatus(page, status, timeout = 60000) {
  await page.waitForFunction((s) => document.body.dataset.status === s, status, { timeout });
}

/** The definition list #id as {term: value}. */
async function listOf(page, id) {
  return page.evaluate((listId) => {
    const out = {};
    for (const dt of document.querySelectorAll(`#${listId} dt`)) out[dt.textContent] = dt.nextElementSibling.textContent;
    return out;
  }, id);
}

async function expectGoodCard(page, name, triangles) {
  await page.waitForFunction((n) => document.getElementById('model-name').textContent === n, name, { timeout: 60000 });
  await waitForStatus(page, 'ready');
  const report = await listOf(page, 'report');
  assert.equal(report.Foldable, 'yes', `${name}: ${JSON.stringify(report)}`);
  assert.equal(report.Stable, 'yes', `${name}: ${JSON.stringify(report)}`);
  if (triangles !== undefined) {
    // The engine counts the triangles it keeps and lists the zero-area ones it dropped.
    const stats = await listOf(page, 'stats');
    const dropped = Number(stats.Dropped?.match(/^(\d+) zero-area/)?.[1] ?? 0);
    assert.equal(Number(stats.Triangles.replace(/,/g, '')) + dropped, triangles, `${name}: ${JSON.stringify(stats)}`);
  }
  await page.waitForTimeout(200);  // a few frames
  const share = await nonBackgroundShare(page, '#card-view', PAPER);
  assert.ok(share > 0.01, `${name}: the card view is blank (${(share * 100).toFixed(2)} %)`);
  return report;
}

async function drop(page, file, name = path.basename(file)) {
  const transfer = await page.evaluateHandle(({ data, fileName }) => {
    const dt = new DataTransfer();
    dt.items.add(new File([new Uint8Array(data)], fileName));
    return dt;
  }, { data: [...fs.readFileSync(file)], fileName: name });
  await page.dispatchEvent('body', 'drop', { dataTransfer: transfer });
}

async function freshPage() {
  const opened = await openPage(app.browser, app.server.url);
  await waitForStatus(opened.page, 'ready');
  return opened;
}

// shared/models/README.md: the sphere's 2304 include 96 zero-area pole triangles.
const SHARED_TRIANGLES = { 'house.glb': 20, 'stairs.glb': 72, 'sphere.glb': 2304, 'torus.glb': 3072, 'bunny.glb': 3674 };

test('every shared model designs to a foldable, stable card by file input and by drop', async () => {
  const { page, errors } = await freshPage();
  for (const [file, triangles] of Object.entries(SHARED_TRIANGLES)) {
    await page.setInputFiles('#file-input', path.join(SHARED, file));
    await expectGoodCard(page, file, triangles);
    // By drop, under another name so that the page visibly switches models.
    await drop(page, path.join(SHARED, file), `dropped-${file}`);
    await expectGoodCard(page, `dropped-${file}`, triangles);
  }
  assert.deepEqual(errors, []);
  await page.close();
});

test('the sample buttons load the built-in samples', async () => {
  const { page, errors } = await freshPage();
  for (const file of ['house.glb', 'stairs.glb', 'sphere.glb', 'torus.glb', 'bunny.glb']) {
    await page.click(`[data-sample="${file}"]`);
    await expectGoodCard(page, `${file} (sample)`, SHARED_TRIANGLES[file]);
  }
  assert.deepEqual(errors, []);
  await page.close();
});

// Triangle counts as the files declare them: OBJ quads split in two, binary STL's header
// count, PLY's face lists (triangulated).
const THREE_FORMATS = [
  ['OBJ/box.obj', 12],
  ['OBJ/WusonOBJ.obj', undefined],
  ['STL/Wuson.stl', 3732],         // binary
  ['STL/Spider_binary.stl', 1368], // binary
  ['STL/Spider_ascii.stl', 1368],  // ASCII, the same spider
  ['PLY/cube_binary.ply', 12],
  ['PLY/Wuson.ply', undefined],
];

test('OBJ, STL and PLY files design to foldable, stable cards', async () => {
  const { page, errors } = await freshPage();
  const results = {};
  for (const [file, triangles] of THREE_FORMATS) {
    await page.setInputFiles('#file-input', path.join(ASSIMP, file));
    results[file] = await expectGoodCard(page, path.basename(file), triangles);
    assert.ok(Number((await listOf(page, 'stats')).Triangles.replace(/,/g, '')) > 0, file);
  }
  // The same spider as ASCII and as binary STL gives the same card.
  assert.deepEqual(results['STL/Spider_ascii.stl'], results['STL/Spider_binary.stl']);
  // The 45-degree debug view works for a mesh the engine got as arrays (the last, Wuson.ply).
  await page.click('#maps-debug summary');
  await page.waitForFunction(() => document.getElementById('maps-debug').dataset.drawn === 'true', null, { timeout: 30000 });
  assert.match(await page.locator('#maps-caption').textContent(), /\d+ surface segments/);
  assert.deepEqual(errors, []);
  await page.close();
});

async function stairsPositionsAndIndices() {
  const web = path.join(repoRoot, 'web');
  const { GLTFLoader } = await import(pathToFileURL(path.join(web, 'node_modules/three/examples/jsm/loaders/GLTFLoader.js')).href);
  const { flattenTriangles } = await import(pathToFileURL(path.join(web, 'src/model-input.js')).href);
  const bytes = fs.readFileSync(path.join(SHARED, 'stairs.glb'));
  const gltf = await new GLTFLoader().parseAsync(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength), '');
  return flattenTriangles(gltf.scene);
}

// The engine alone cannot read `glb`: it names the compression extension it does not support.
async function expectEngineRefuses(glb, extension) {
  const servedDist = process.env.POPCARD_DIST_DIR ?? path.join(repoRoot, 'web', 'dist');
  const { createPopcard } = await import(pathToFileURL(path.join(servedDist, 'engine', 'index.mjs')).href);
  const engine = await createPopcard();
  assert.throws(() => engine.loadGltf(glb), (error) => error.code === 'UnsupportedFeature' && error.message.includes(extension));
  engine.dispose();
}

test('a meshopt-compressed GLB, which the engine refuses, is decoded by three.js and designed', async () => {
  const { positions, indices } = await stairsPositionsAndIndices();
  const glb = meshoptGlb(positions, indices);
  const file = path.join(repoRoot, 'test-output', 'stairs-meshopt.glb');
  fs.writeFileSync(file, glb);
  // The positions really are compressed.
  await expectEngineRefuses(glb, 'EXT_meshopt_compression');

  const { page, errors } = await freshPage();
  await page.setInputFiles('#file-input', path.join(SHARED, 'stairs.glb'));
  const plain = await expectGoodCard(page, 'stairs.glb', 72);
  await page.setInputFiles('#file-input', file);
  const compressed = await expectGoodCard(page, 'stairs-meshopt.glb', 72);
  assert.deepEqual(compressed, plain, 'the decoded mesh gives the same card as the uncompressed file');
  assert.deepEqual(errors, []);
  await page.close();
});

// A .gltf whose one buffer is an external .bin, as a GLB: the same JSON and bytes, one file.
function packIntoGlb(gltfFile) {
  const json = JSON.parse(fs.readFileSync(gltfFile, 'utf8'));
  assert.equal(json.buffers.length, 1);
  const bin = fs.readFileSync(path.join(path.dirname(gltfFile), json.buffers[0].uri));
  json.buffers[0] = { byteLength: bin.byteLength };
  const pad = (bytes, fill) => Buffer.concat([bytes, Buffer.alloc((4 - (bytes.byteLength % 4)) % 4, fill)]);
  const text = pad(Buffer.from(JSON.stringify(json)), 0x20);
  const data = pad(bin, 0);
  const header = Buffer.alloc(12);
  header.writeUInt32LE(0x46546c67, 0);
  header.writeUInt32LE(2, 4);
  header.writeUInt32LE(12 + 8 + text.byteLength + 8 + data.byteLength, 8);
  const chunk = (type, body) => {
    const head = Buffer.alloc(8);
    head.writeUInt32LE(body.byteLength, 0);
    head.writeUInt32LE(type, 4);
    return Buffer.concat([head, body]);
  };
  return Buffer.concat([header, chunk(0x4e4f534a, text), chunk(0x004e4942, data)]);
}

test('a Draco-compressed glTF, which the engine refuses, is decoded by three.js and designed', async () => {
  // Khronos' 2CylinderEngine sample as Draco-compressed by its authors (assimp-testmodels).
  const glb = packIntoGlb(path.join(ASSIMP, 'glTF2/draco/2CylinderEngine.gltf'));
  const file = path.join(repoRoot, 'test-output', '2CylinderEngine-draco.glb');
  fs.writeFileSync(file, glb);
  await expectEngineRefuses(glb, 'KHR_draco_mesh_compression');

  const { page, errors } = await freshPage();
  await page.setInputFiles('#file-input', file);
  await expectGoodCard(page, '2CylinderEngine-draco.glb');
  const triangles = Number((await listOf(page, 'stats')).Triangles.replace(/,/g, ''));
  assert.ok(triangles > 1000, `only ${triangles} triangles decoded`);
  const share = await nonBackgroundShare(page, '#view', PAPER);
  assert.ok(share > 0.01, `the model view is blank (${(share * 100).toFixed(2)} %)`);
  assert.deepEqual(errors, []);
  await page.close();
});

test('?model= loads a same-origin model and refuses another site with a message', async () => {
  const { page, errors } = await openPage(app.browser, `${app.server.url}?model=samples/house.glb`);
  await expectGoodCard(page, 'house.glb', 20);
  assert.deepEqual(errors, []);
  await page.close();

  const foreign = await app.browser.newPage();
  const requests = [];
  foreign.on('request', (request) => requests.push(request.url()));
  const foreignErrors = [];
  foreign.on('pageerror', (error) => foreignErrors.push(String(error)));
  await foreign.goto(`${app.server.url}?model=${encodeURIComponent('https://example.com/model.glb')}`);
  await waitForStatus(foreign, 'error');
  const message = await foreign.locator('#error').textContent();
  assert.match(message, /only opens models from its own site/);
  assert.match(message, /https:\/\/example\.com/);
  assert.ok(!requests.some((url) => url.startsWith('https://example.com')), 'no request went to the other site');
  assert.deepEqual(foreignErrors, []);
  await foreign.close();
});

test('files that cannot be designed get a message per format', async () => {
  const { page, errors } = await freshPage();
  const cases = [
    [{ name: 'broken.stl', mimeType: 'model/stl', buffer: Buffer.from('this is not a model') }, /This STL file could not be read/],
    [path.join(ASSIMP, 'OBJ/testpoints.obj'), /This OBJ file holds no triangles/],
    [path.join(ASSIMP, 'PLY/points.ply'), /This PLY file holds no triangles/],
  ];
  for (const [input, message] of cases) {
    await page.setInputFiles('#file-input', input);
    await waitForStatus(page, 'error');
    const text = await page.locator('#error').textContent();
    assert.match(text, message);
    assert.match(text, /Export it again|Re-export it/);
    // The last good model stays: an option change still designs it.
    await page.click('[data-sample="house.glb"]');
    await waitForStatus(page, 'ready');
  }
  assert.deepEqual(errors, []);
  await page.close();
});

test('the progress bar names the stages, and an option change mid-run cancels that run', async () => {
  const { page, errors } = await freshPage();
  await page.evaluate(() => {
    window.stagesSeen = [];
    new MutationObserver(() => {
      const text = document.getElementById('progress').textContent;
      if (text && window.stagesSeen.at(-1) !== text) window.stagesSeen.push(text);
    }).observe(document.getElementById('progress'), { childList: true, characterData: true, subtree: true });
  });
  // The card at coarse detail, designed without interruption: what the cancelled run must end with.
  await page.selectOption('#pitch', '1');
  await waitForStatus(page, 'ready');
  const coarse = await listOf(page, 'report');
  const stages = await page.evaluate(() => window.stagesSeen);
  for (const words of ['Placing the model on the card…', 'Looking at the model from 45°…', 'Finding the model\'s surfaces…',
    'Adding supports so the card stands up…', 'Checking that the paper is strong enough…'])
    assert.ok(stages.includes(words), `"${words}" not shown; shown: ${JSON.stringify(stages)}`);
  assert.ok(stages.indexOf('Placing the model on the card…') < stages.indexOf('Checking that the paper is strong enough…'));
  assert.equal(await page.locator('#progress-bar').isHidden(), true, 'the bar goes once the card is ready');

  // Normal detail, changed back to coarse while the engine is busy with it.
  await page.selectOption('#pitch', '0.5');
  await page.waitForFunction(() => ['segment', 'slice', 'stabilise'].includes(document.getElementById('progress-bar').dataset.stage),
    null, { timeout: 30000, polling: 10 });
  const fractionAtChange = await page.evaluate(() => document.getElementById('progress-bar').value);
  assert.ok(fractionAtChange > 0 && fractionAtChange < 1, `bar at ${fractionAtChange}`);
  const startedEngines = [];
  page.on('worker', (worker) => startedEngines.push(worker.url()));
  await page.selectOption('#pitch', '1');
  await waitForStatus(page, 'ready');
  assert.ok(startedEngines.some((url) => url.endsWith('/engine-worker.js')),
    'the busy engine was replaced by a fresh one');
  assert.deepEqual(await listOf(page, 'report'), coarse, 'the card shown is the one for the last options');
  assert.equal(await page.locator('#error').isHidden(), true, 'the cancelled run shows no error');
  assert.deepEqual(errors, []);
  await page.close();
});

test('a .gltf chosen with its .bin and texture is read from those files, with no request to the server', async () => {
  const { page, errors } = await freshPage();
  const folder = path.join(ASSIMP, 'glTF2', 'BoxTextured-glTF');
  const asked = [];
  page.on('request', (request) => asked.push(new URL(request.url()).pathname));
  // The .gltf alone: the message names the file it needs.
  await page.setInputFiles('#file-input', path.join(folder, 'BoxTextured.gltf'));
  await page.waitForFunction(() => !document.getElementById('error').hidden, null, { timeout: 30000 });
  assert.match(await page.locator('#error').textContent(), /BoxTextured\.gltf keeps its geometry in BoxTextured0\.bin, which was not chosen with it/);
  // With its .bin and texture: a card.
  await page.setInputFiles('#file-input', ['BoxTextured.gltf', 'BoxTextured0.bin', 'CesiumLogoFlat.png'].map((f) => path.join(folder, f)));
  await expectGoodCard(page, 'BoxTextured.gltf', 12);
  assert.deepEqual(asked.filter((p) => /\.(bin|png)$/.test(p)), [], 'nothing fetched for the model');
  assert.deepEqual(errors, []);
  await page.close();
});
