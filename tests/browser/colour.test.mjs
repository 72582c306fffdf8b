// The model's colours in the page: the 3D card and the template show the duck's texture, the
// toggle takes them off without designing again, the downloads are the CLI's files with and
// without colour, and <popcard-designer> takes the same colour option (unknown keys refused).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { cli } from '../js/cli.mjs';
import { openPage, outputDir, repoRoot, withServedApp } from './browser.mjs';

const duck = path.join(repoRoot, 'tests', 'data', 'models', 'assimp', 'duck-textured.glb');
const app = withServedApp();

/** Share of the element's screenshot pixels in the duck's yellow and orange. */
async function duckColourShare(page, selector) {
  await page.waitForTimeout(300);
  const png = await page.locator(selector).screenshot();
  return page.evaluate(async (bytes) => {
    const bitmap = await createImageBitmap(new Blob([new Uint8Array(bytes)], { type: 'image/png' }));
    const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
    const context = canvas.getContext('2d');
    context.drawImage(bitmap, 0, 0);
    const { data } = context.getImageData(0, 0, bitmap.width, bitmap.height);
    let yellow = 0;
    for (let i = 0; i < data.length; i += 4)
      if (data[i] > 150 && data[i + 1] > 90 && data[i + 2] < 90 && data[i] - data[i + 2] > 110) yellow++;
    return yellow / (data.length / 4);
  }, [...png]);
}

const templateText = (page) => page.evaluate(async () => (await fetch(document.getElementById('template').src)).text());

async function download(page, format) {
  const [file] = await Promise.all([page.waitForEvent('download'), page.click(`#downloads button[data-format="${format}"]`)]);
  const saved = path.join(outputDir, `colour-${Date.now()}-${file.suggestedFilename()}`);
  await file.saveAs(saved);
  return fs.readFileSync(saved);
}

test('the duck\'s card shows its colours in 3D and on the template; the toggle takes them off and back', async () => {
  const { page, errors } = await openPage(app.browser, app.server.url);
  await page.waitForFunction(() => document.body.dataset.status === 'ready', null, { timeout: 90000 });
  await page.setInputFiles('#file-input', duck);
  await page.waitForFunction(() => document.getElementById('model-name').textContent === 'duck-textured.glb' &&
    document.body.dataset.status === 'ready', null, { timeout: 90000 });
  await page.click('#view-45');
  const coloured = await duckColourShare(page, '#card-view');
  assert.ok(coloured > 0.01, `${(coloured * 100).toFixed(2)} % of the 3D card is duck yellow`);
  await page.locator('#card-view').screenshot({ path: path.join(outputDir, 'card-duck-colour.png') });
  assert.match(await templateText(page), /<g id="colour"[^>]*>\s*<image [^>]*href="data:image\/png;base64,/);

  const cliDir = fs.mkdtempSync(path.join(outputDir, 'colour-cli-'));
  const cliPdf = (name, ...args) => {
    execFileSync(cli, ['design', duck, '--pdf', path.join(cliDir, name), ...args]);
    return fs.readFileSync(path.join(cliDir, name));
  };
  assert.ok((await download(page, 'pdf')).equals(cliPdf('colour.pdf')), 'the coloured PDF is the CLI\'s');

  // Off: the same card (no new design), plain card stock, a template without the image.
  let designs = 0;
  await page.exposeFunction('countDesign', () => { designs++; });
  await page.evaluate(() => new MutationObserver(() => {
    if (document.body.dataset.status === 'designing') window.countDesign();
  }).observe(document.body, { attributes: true, attributeFilter: ['data-status'] }));
  await page.click('#colour');
  await page.waitForFunction(async () => !(await (await fetch(document.getElementById('template').src)).text()).includes('<image'));
  const plain = await duckColourShare(page, '#card-view');
  assert.ok(plain < coloured / 20, `with colour off ${(plain * 100).toFixed(2)} % is still yellow`);
  assert.ok((await download(page, 'pdf')).equals(cliPdf('plain.pdf', '--colour', 'off')), 'the plain PDF is the CLI\'s --colour off');
  await page.click('#colour');
  await page.waitForFunction(async () => (await (await fetch(document.getElementById('template').src)).text()).includes('<image'));
  assert.ok(await duckColourShare(page, '#card-view') > coloured / 2, 'the colours are back');
  assert.equal(designs, 0, 'the toggle does not design the card again');
  assert.deepEqual(errors, []);
  await page.close();
});

// An ASCII PLY of the red/blue boxes of tests/data/models/colour (the left half red, the right
// blue), with per-vertex colours as PLY files carry them.
function colouredBoxesPly() {
  const vertices = [], faces = [];
  for (const [x0, x1, rgb] of [[-0.05, 0, '255 0 0'], [0, 0.05, '0 0 255']]) {
    const base = vertices.length;
    for (const z of [-0.03, 0.03]) for (const y of [0, 0.06]) for (const x of [x0, x1]) vertices.push(`${x} ${y} ${z} ${rgb}`);
    // Corner k = x + 2 y + 4 z; each face as two outward triangles.
    for (const [a, b, c, d] of [[4, 5, 7, 6], [1, 0, 2, 3], [5, 1, 3, 7], [0, 4, 6, 2], [6, 7, 3, 2], [0, 1, 5, 4]])
      faces.push(`3 ${base + a} ${base + b} ${base + c}`, `3 ${base + a} ${base + c} ${base + d}`);
  }
  return ['ply', 'format ascii 1.0', `element vertex ${vertices.length}`, 'property float x', 'property float y',
    'property float z', 'property uchar red', 'property uchar green', 'property uchar blue',
    `element face ${faces.length}`, 'property list uchar int vertex_indices', 'end_header', ...vertices, ...faces, ''].join('\n');
}

test('a PLY with vertex colours keeps them through the page\'s loader: red and blue on the card', async () => {
  const { page, errors } = await openPage(app.browser, app.server.url);
  await page.waitForFunction(() => document.body.dataset.status === 'ready', null, { timeout: 90000 });
  await page.setInputFiles('#file-input', { name: 'boxes.ply', mimeType: 'application/octet-stream', buffer: Buffer.from(colouredBoxesPly()) });
  await page.waitForFunction(() => document.getElementById('model-name').textContent === 'boxes.ply' &&
    document.body.dataset.status === 'ready', null, { timeout: 90000 });
  const row = await page.evaluate(() => [...document.querySelectorAll('#report dt')].find((dt) => dt.textContent === 'Colours')?.nextElementSibling.textContent);
  assert.equal(row, 'printed, from its vertex colours');
  await page.click('#view-45');
  await page.waitForTimeout(300);
  const png = await page.locator('#card-view').screenshot();
  const shares = await page.evaluate(async (bytes) => {
    const bitmap = await createImageBitmap(new Blob([new Uint8Array(bytes)], { type: 'image/png' }));
    const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
    const context = canvas.getContext('2d');
    context.drawImage(bitmap, 0, 0);
    const { data } = context.getImageData(0, 0, bitmap.width, bitmap.height);
    let red = 0, blue = 0;
    for (let i = 0; i < data.length; i += 4) {
      if (data[i] > 120 && data[i + 1] < 60 && data[i + 2] < 60) red++;
      if (data[i + 2] > 120 && data[i] < 60 && data[i + 1] < 60) blue++;
    }
    return { red: red / (data.length / 4), blue: blue / (data.length / 4) };
  }, [...png]);
  assert.ok(shares.red > 0.01 && shares.blue > 0.01, `red ${shares.red}, blue ${shares.blue} of the 3D card`);
  assert.match(await templateText(page), /<image /);
  assert.deepEqual(errors, []);
  await page.close();
});

test('<popcard-designer> takes options.colour, refusing unknown keys and bad values by name', async () => {
  const { page, errors } = await openPage(app.browser, app.server.url);
  await page.waitForFunction(() => document.body.dataset.status === 'ready', null, { timeout: 90000 });
  const outcome = await page.evaluate(async (bytes) => {
    await import('./popcard-designer.js');
    const element = document.createElement('popcard-designer');
    document.body.append(element);
    const model = () => new Uint8Array(bytes).buffer;
    const used = async (options) => (await element.designModel(model(), { name: 'duck', options })).report.colour;
    const refused = (options) => element.designModel(model(), { options }).then(() => null, (error) => error);
    return {
      auto: await used({}),
      off: await used({ colour: { use: false } }),
      unknown: await refused({ colour: { bogus: 1 } }),
      badUse: await refused({ colour: { use: 'yes' } }),
      badBackground: await refused({ colour: { background: 'red' } }),
    };
  }, [...fs.readFileSync(duck)]);
  assert.equal(outcome.auto.used, true);
  assert.equal(outcome.auto.texture, true);
  assert.equal(outcome.off.used, false);
  assert.equal(outcome.unknown.code, 'InvalidArgument');
  assert.match(outcome.unknown.message, /options\.colour\.bogus is not an option/);
  assert.match(outcome.badUse.message, /options\.colour\.use must be 'auto', true or false/);
  assert.match(outcome.badBackground.message, /options\.colour\.background must be a colour/);
  // The element reports the refusals as error events too; the page itself logged nothing else.
  assert.deepEqual(errors, []);
  await page.close();
});
