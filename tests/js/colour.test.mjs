// The model's colours as printed: the CLI's PDF rendered by poppler (pdftoppm) and read back at
// known plan points, the duck's texture on its card, the textured card GLB judged by the Khronos
// validator, a model whose texture is an unsupported type, and the same colour image from the
// native CLI and the wasm engine. POPCARD_CLI and POPCARD_WASM_DIR pick the builds.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { createRequire } from 'node:module';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { popcard, repoRoot } from './cli.mjs';
import { decodeOwnPng } from '../support/png.mjs';

const validator = createRequire(path.join(repoRoot, 'web', 'package.json'))('gltf-validator');
const wasmDir = process.env.POPCARD_WASM_DIR ?? path.join(repoRoot, 'build', 'wasm', 'wasm');
const out = fs.mkdtempSync(path.join(os.tmpdir(), 'popcard-colour-'));
const model = (name) => path.join(repoRoot, 'tests', 'data', 'models', name);
const assimp = process.env.POPCARD_ASSIMP_MODELS ?? '/usr/share/assimp/models';
const DPI = 100;
const MM_PER_PT = 25.4 / 72;

/** Designs `file` with the CLI; returns the written files' paths and the parsed report. */
function design(file, prefix, ...extra) {
  const files = { pdf: `${prefix}.pdf`, svg: `${prefix}.svg`, gltf: `${prefix}.glb`, report: `${prefix}.json` };
  const paths = Object.fromEntries(Object.entries(files).map(([k, v]) => [k, path.join(out, v)]));
  const run = popcard('design', file, ...Object.entries(paths).flatMap(([k, p]) => [`--${k}`, p]), ...extra);
  assert.equal(run.status, 0, run.stderr);
  return { paths, run, report: JSON.parse(fs.readFileSync(paths.report, 'utf8')) };
}

/** Page 1 of a PDF as RGB pixels at DPI, with the page's size in mm (pdfinfo). */
function renderPage(pdf) {
  const info = execFileSync('pdfinfo', [pdf], { encoding: 'utf8' });
  const [, w, h] = /Page size:\s+([\d.]+) x ([\d.]+) pts/.exec(info);
  const ppm = execFileSync('pdftoppm', ['-r', String(DPI), '-f', '1', '-l', '1', pdf], { maxBuffer: 64 << 20 });
  // P6 header: magic, width, height, maxval, each followed by one whitespace byte.
  const header = ppm.subarray(0, 32).toString('latin1').split(/\s+/, 4);
  const width = Number(header[1]), height = Number(header[2]);
  const start = header.slice(0, 4).join(' ').length + 1;
  return { widthMm: w * MM_PER_PT, heightMm: h * MM_PER_PT, width, height, rgb: ppm.subarray(start) };
}

/**
 * The pixel at plan point (x, u) of a default card (277 x 95 + 95 mm) on the page: the layout
 * centres the card in the printable area (exports.h), so its plan origin lies at
 * ((W - 277) / 2, (H - 190) / 2 + 95) mm, y up.
 */
function planPixel(page, x, u) {
  const left = (page.widthMm - 277) / 2, fold = (page.heightMm - 190) / 2 + 95;
  const px = Math.floor(((left + x) * DPI) / 25.4), py = Math.floor(((page.heightMm - (fold + u)) * DPI) / 25.4);
  const k = 3 * (py * page.width + px);
  return [page.rgb[k], page.rgb[k + 1], page.rgb[k + 2]];
}

const near = (actual, expected, tolerance, what) =>
  assert.ok(actual.every((c, i) => Math.abs(c - expected[i]) <= tolerance), `${what}: ${actual} is not near ${expected}`);

for (const box of ['box-vertex-colours', 'box-texture']) {
  test(`${box}: the printed PDF is red left of the box's middle and blue right of it, within 1 mm`, () => {
    const { paths, report } = design(model(`colour/${box}.gltf`), box);
    assert.equal(report.colour.used, true);
    assert.equal(report.colour[box === 'box-texture' ? 'texture' : 'vertexColours'], true);
    assert.ok(fs.statSync(paths.pdf).size < 1_000_000, 'a card of few colours stays under 1 MB');
    const page = renderPage(paths.pdf);
    const middle = report.placement.modelToCardMm[12];  // the box's x = 0 on the card
    for (const u of [-30, -10, 10, 30]) {  // the front face below the fold, the top above it
      near(planPixel(page, middle - 1, u), [255, 0, 0], 8, `1 mm left of the middle at u = ${u}`);
      near(planPixel(page, middle + 1, u), [0, 0, 255], 8, `1 mm right of the middle at u = ${u}`);
    }
    near(planPixel(page, middle - 80, 30), [255, 255, 255], 0, 'the back beside the box');
  });
}

test('the duck\'s texture shows on its printed card: the mean colour of its patches is near the texture\'s', () => {
  const { paths, report } = design(model('assimp/duck-textured.glb'), 'duck');
  assert.equal(report.colour.used, true);
  assert.equal(report.colour.texture, true);
  // The texture's mean, from the PNG inside the model.
  const glb = fs.readFileSync(model('assimp/duck-textured.glb'));
  const jsonLength = glb.readUInt32LE(12), gltf = JSON.parse(glb.subarray(20, 20 + jsonLength));
  const view = gltf.bufferViews[gltf.images[0].bufferView], bin = 20 + jsonLength + 8;
  const texture = decodeOwnPng(glb.subarray(bin + view.byteOffset, bin + view.byteOffset + view.byteLength));
  const mean = (rgb, keep) => {
    const sum = [0, 0, 0];
    let n = 0;
    for (let k = 0; k < rgb.length; k += 3) {
      if (!keep(rgb[k], rgb[k + 1], rgb[k + 2])) continue;
      sum[0] += rgb[k], sum[1] += rgb[k + 1], sum[2] += rgb[k + 2], n++;
    }
    return { mean: sum.map((s) => s / n), n };
  };
  const textureMean = mean(texture.rgb, () => true).mean;
  // On the page: the pixels in colour (paper, black lines and grey text left out).
  const page = renderPage(paths.pdf);
  const printed = mean(page.rgb, (r, g, b) => Math.max(r, g, b) - Math.min(r, g, b) > 60);
  assert.ok(printed.n > 10_000, `only ${printed.n} coloured pixels on the page`);
  near(printed.mean.map(Math.round), textureMean.map(Math.round), 35, 'mean colour of the printed duck');
});

test('the textured card GLB passes the Khronos validator and carries its texture', async () => {
  const { paths } = design(model('assimp/duck-textured.glb'), 'duck-glb');
  const bytes = new Uint8Array(fs.readFileSync(paths.gltf));
  const result = await validator.validateBytes(bytes);
  assert.equal(result.issues.numErrors, 0, JSON.stringify(result.issues.messages.filter((m) => m.severity === 0)));
  assert.equal(result.info.imageCount ?? result.info.resources.filter((r) => r.pointer.startsWith('/images')).length, 1);
  const jsonLength = Buffer.from(bytes.buffer).readUInt32LE(12);
  const gltf = JSON.parse(Buffer.from(bytes.buffer, 20, jsonLength).toString('utf8'));
  assert.deepEqual(gltf.materials[0].pbrMetallicRoughness.baseColorTexture, { index: 0 });
  assert.equal(gltf.materials[1].pbrMetallicRoughness.baseColorTexture, undefined, 'the reverse stays card colour');
});

test('a model whose texture is an unsupported type prints a plain card, with a warning naming it', () => {
  // assimp's own conversion of the duck points at its TGA texture, which glTF does not allow.
  const folder = fs.mkdtempSync(path.join(out, 'tga-'));
  fs.copyFileSync(model('assimp/duck.glb'), path.join(folder, 'duck.glb'));
  fs.copyFileSync(path.join(assimp, 'Collada', 'duckCM.tga'), path.join(folder, 'duckCM.tga'));
  const { run, report, paths } = design(path.join(folder, 'duck.glb'), 'duck-tga');
  assert.match(run.stderr, /warning: image 0 \(\.\/duckCM\.tga\): the image is an unknown type; only PNG and JPEG are decoded/);
  assert.equal(report.colour.used, false);
  assert.equal(report.colour.texture, false);
  assert.doesNotMatch(fs.readFileSync(paths.pdf, 'latin1'), /\/Subtype \/Image/);
});

test('the native CLI and the wasm engine make the same colour image', async () => {
  const { createPopcard } = await import(pathToFileURL(path.join(wasmDir, 'index.mjs')).href);
  const engine = await createPopcard();
  const file = model('assimp/duck-textured.glb');
  const { paths } = design(file, 'duck-native');
  const result = engine.design(fs.readFileSync(file), {});
  assert.equal(result.report.colour.used, true);
  assert.equal(result.report.colour.texture, true);
  const map = engine.colourMap();
  assert.equal(map.rgb.length, 3 * map.columns * map.rows);
  const image = (svg) => /href="data:image\/png;base64,([^"]+)"/.exec(svg)[1];
  const wasmSvg = new TextDecoder().decode(engine.exportFile('svg', { title: 'duck-textured.glb' }));
  assert.equal(image(wasmSvg), image(fs.readFileSync(paths.svg, 'utf8')), 'the PNG inside the print SVG differs');
  // Off on request, and none for a model without colour.
  assert.doesNotMatch(new TextDecoder().decode(engine.exportFile('svg', { colour: false })), /<image/);
  engine.design(fs.readFileSync(model('house.glb')), {});
  assert.equal(engine.colourMap(), null);
  engine.dispose();
});

test('print-then-cut: registration marks print at three corners, and the cutting SVG on the print\'s page registers with it', () => {
  const file = model('colour/box-texture.gltf');
  const marked = path.join(out, 'marks.pdf'), plainPdf = path.join(out, 'no-marks.pdf');
  const svg = path.join(out, 'marks.svg'), cut = path.join(out, 'marks-cut.svg');
  let run = popcard('design', file, '--pdf', marked, '--svg', svg, '--cut-svg', cut, '--marks', 'on', '--cut-layout', 'page');
  assert.equal(run.status, 0, run.stderr);
  run = popcard('design', file, '--pdf', plainPdf);
  assert.equal(run.status, 0, run.stderr);
  // The marks lie 1..6 mm outside the 10 mm margin: the square's middle at (6.5, 6.5) mm from the
  // top left corner, the L corners' outer tips 4 mm from the top right and bottom left corners.
  const at = (page, xMm, yFromTopMm) => {
    const k = 3 * (Math.floor((yFromTopMm * DPI) / 25.4) * page.width + Math.floor((xMm * DPI) / 25.4));
    return [page.rgb[k], page.rgb[k + 1], page.rgb[k + 2]];
  };
  const withMarks = renderPage(marked), without = renderPage(plainPdf);
  const W = withMarks.widthMm, H = withMarks.heightMm;
  for (const [x, y, what] of [[6.5, 6.5, 'top left square'], [W - 4.2, 8, 'top right corner'], [8, H - 4.2, 'bottom left corner']]) {
    near(at(withMarks, x, y), [0, 0, 0], 40, `${what} with --marks on`);
    near(at(without, x, y), [255, 255, 255], 0, `${what} without marks`);
  }
  // The cutting SVG is the print's sheet, and its card outline is where the print draws it.
  const cutText = fs.readFileSync(cut, 'utf8'), printText = fs.readFileSync(svg, 'utf8');
  const size = (text) => /<svg[^>]* width="([^"]+)" height="([^"]+)"/.exec(text).slice(1);
  assert.deepEqual(size(cutText), size(printText));
  const outline = [...cutText.matchAll(/<path d="([^"]+)"\/>/g)].at(-1)[1];
  assert.ok(printText.includes(`d="${outline}"`), 'the card outline of the cutting SVG is not where the print has it');
  assert.doesNotMatch(cutText, /<image/);
});
