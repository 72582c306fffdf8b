// The printed templates seen by real renderers: poppler's pdftoppm rasterises the PDF page and
// Chromium the print SVG, and both must put the card's lines in the same places at true scale;
// the SVG's check square must measure 25 mm in Chromium. POPCARD_CLI picks the popcard binary.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { popcard } from '../js/cli.mjs';
import { launchBrowser, repoRoot } from './browser.mjs';

const out = fs.mkdtempSync(path.join(os.tmpdir(), 'popcard-print-'));
const dpi = 150;
const pxPerMm = dpi / 25.4;
const cssPxPerMm = 96 / 25.4;
// Luma (0..255) below this is ink. The paper is 255, the lines 0 (cut), 25 (valley), 65
// (mountain) and 89 (guide), so a pixel is ink where a line covers about half of it or more.
const inkBelow = 160;

let browser, page;
before(async () => {
  browser = await launchBrowser();
  page = await browser.newPage();
});
after(async () => {
  await browser?.close();
});

/** Designs the model (options after it); returns the paths of its PDF, print SVG and FOLD. */
function design(model, ...options) {
  const name = [model, ...options].join('').replace(/[^\w]+/g, '-');
  const files = Object.fromEntries(['pdf', 'svg', 'fold'].map((format) => [format, path.join(out, `${name}.${format}`)]));
  const run = popcard('design', path.join(repoRoot, 'tests', 'data', 'models', `${model}.glb`), ...options,
    ...Object.entries(files).flatMap(([format, file]) => [`--${format}`, file]));
  assert.equal(run.status, 0, run.stderr);
  return files;
}

/** The card's size in mm: the bounding rectangle of the FOLD crease pattern (x 0..W, u -F..B). */
function cardSizeMm(foldFile) {
  const coords = JSON.parse(fs.readFileSync(foldFile, 'utf8')).vertices_coords;
  const xs = coords.map((p) => p[0]), us = coords.map((p) => p[1]);
  return { width: Math.max(...xs) - Math.min(...xs), height: Math.max(...us) - Math.min(...us) };
}

/** Page 1 of the PDF as pdftoppm renders it at `dpi`: {width, height, ink: 1 per inked pixel}. */
function renderPdfPage(pdf) {
  const pgm = execFileSync('pdftoppm', ['-gray', '-r', String(dpi), '-f', '1', '-l', '1', pdf], { maxBuffer: 1 << 26 });
  // Binary PGM: "P5", width, height, maxval, one whitespace byte, then width * height bytes.
  const header = /^P5\s+(\d+)\s+(\d+)\s+(\d+)\s/.exec(pgm.subarray(0, 64).toString('latin1'));
  assert.ok(header && header[3] === '255', 'pdftoppm -gray writes an 8-bit PGM');
  const [width, height] = [Number(header[1]), Number(header[2])];
  const gray = pgm.subarray(header[0].length);
  assert.equal(gray.length, width * height);
  const ink = new Uint8Array(width * height);
  for (let i = 0; i < ink.length; i++) ink[i] = gray[i] < inkBelow ? 1 : 0;
  return { width, height, ink };
}

/** Shows the print SVG inline in the page, where Chromium lays it out at its mm size. */
async function showSvg(svgFile) {
  const svg = fs.readFileSync(svgFile, 'utf8').replace(/^<\?xml[^>]*>\s*/, '');
  await page.setContent(`<!doctype html><html><body style="margin: 0">${svg}</body></html>`);
}

/**
 * The shown SVG as Chromium draws it as an image at its laid-out size scaled to `dpi`, on white:
 * {width, height, ink}. Drawn at the inline SVG's size (fractional CSS px) rather than the
 * image's naturalWidth, which is rounded to whole pixels.
 */
async function renderShownSvg(svgFile) {
  const svg = fs.readFileSync(svgFile).toString('base64');
  const image = await page.evaluate(async ({ svg, scale, inkBelow }) => {
    const size = document.querySelector('svg').getBoundingClientRect();
    const img = new Image();
    img.src = `data:image/svg+xml;base64,${svg}`;
    await img.decode();
    const width = Math.ceil(size.width * scale), height = Math.ceil(size.height * scale);
    const context = new OffscreenCanvas(width, height).getContext('2d', { willReadFrequently: true });
    context.fillStyle = '#ffffff';
    context.fillRect(0, 0, width, height);
    context.drawImage(img, 0, 0, size.width * scale, size.height * scale);
    const { data } = context.getImageData(0, 0, width, height);
    const inked = [];  // indices only: a few percent of the pixels, cheap to hand to node
    for (let i = 0; i < width * height; i++)
      if (0.299 * data[4 * i] + 0.587 * data[4 * i + 1] + 0.114 * data[4 * i + 2] < inkBelow) inked.push(i);
    return { width, height, inked };
  }, { svg, scale: dpi / 96, inkBelow });
  const ink = new Uint8Array(image.width * image.height);
  for (const i of image.inked) ink[i] = 1;
  return { width: image.width, height: image.height, ink };
}

/** The bounding boxes of the shown SVG's text elements in its user units (mm from the top-left). */
function textBoxesMm() {
  return page.evaluate(() => [...document.querySelectorAll('svg text')].map((text) => {
    const { x, y, width, height } = text.getBBox();
    return { x, y, width, height };
  }));
}

/**
 * The card outline in a render, in pixels: the first and last rows (columns) inked over at least
 * 80 % of the card's width (height). Nothing else on a template is that long: folds are dashed,
 * the notes are narrower than the card.
 */
function outlineBox({ width, height, ink }, card) {
  const rows = new Uint32Array(height), columns = new Uint32Array(width);
  for (let y = 0; y < height; y++)
    for (let x = 0; x < width; x++)
      if (ink[y * width + x]) rows[y]++, columns[x]++;
  const dense = (counts, need) => {
    const hits = [...counts.keys()].filter((i) => counts[i] >= need);
    return [hits[0], hits[hits.length - 1]];
  };
  const [top, bottom] = dense(rows, 0.8 * card.width * pxPerMm);
  const [left, right] = dense(columns, 0.8 * card.height * pxPerMm);
  return { left, top, right, bottom };
}

/** The ink of the box [x0, x0 + w) x [y0, y0 + h) of a render (none outside the image). */
function crop(image, x0, y0, w, h) {
  const mask = new Uint8Array(w * h);
  for (let y = Math.max(0, -y0); y < h && y0 + y < image.height; y++)
    for (let x = Math.max(0, -x0); x < w && x0 + x < image.width; x++) mask[y * w + x] = image.ink[(y0 + y) * image.width + x0 + x];
  return mask;
}

// Squared distance to the nearest zero of f along one line, in place: the lower envelope of
// parabolas (Felzenszwalb and Huttenlocher, "Distance Transforms of Sampled Functions").
function squaredDistanceAlong(f, n, stride, offset, scratch) {
  const { v, z, g } = scratch;
  for (let i = 0; i < n; i++) g[i] = f[offset + i * stride];
  const meet = (q, r) => (g[q] + q * q - (g[r] + r * r)) / (2 * q - 2 * r);
  let k = 0;
  v[0] = 0, z[0] = -Infinity, z[1] = Infinity;
  for (let q = 1; q < n; q++) {
    let s = meet(q, v[k]);
    while (s <= z[k]) s = meet(q, v[--k]);
    k++;
    v[k] = q, z[k] = s, z[k + 1] = Infinity;
  }
  k = 0;
  for (let q = 0; q < n; q++) {
    while (z[k + 1] < q) k++;
    f[offset + q * stride] = (q - v[k]) ** 2 + g[v[k]];
  }
}

/** Euclidean distance in pixels from every pixel of a w x h mask to its nearest inked pixel. */
function distanceToInk(mask, w, h) {
  const far = (w + h) ** 2;
  const f = new Float64Array(mask.length);
  for (let i = 0; i < mask.length; i++) f[i] = mask[i] ? 0 : far;
  const n = Math.max(w, h);
  const scratch = { v: new Int32Array(n), z: new Float64Array(n + 1), g: new Float64Array(n) };
  for (let x = 0; x < w; x++) squaredDistanceAlong(f, h, w, x, scratch);
  for (let y = 0; y < h; y++) squaredDistanceAlong(f, w, 1, y * w, scratch);
  for (let i = 0; i < f.length; i++) f[i] = Math.sqrt(f[i]);
  return f;
}

/** How far (mm) each inked pixel of `from` is from the ink of `to`: count, max, mean, share within 1 mm. */
function inkDistances(from, to, w, h) {
  const distance = distanceToInk(to, w, h);
  let count = 0, max = 0, sum = 0, within = 0;
  for (let i = 0; i < from.length; i++) {
    if (!from[i]) continue;
    const d = distance[i] / pxPerMm;
    count++, max = Math.max(max, d), sum += d, within += d <= 1 ? 1 : 0;
  }
  return { count, maxMm: max, meanMm: sum / count, within1mm: within / count };
}

// The default card filling A4 landscape (the notes on its empty paper), and a small one with
// the notes around it on A4 portrait.
const layouts = [['house'], ['bunny'], ['house', '--width-mm', '150', '--back-mm', '55', '--floor-mm', '55']];
for (const [model, ...options] of layouts) {
  const label = [model, ...options].join(' ');
  test(`${label}: the PDF page (pdftoppm) and the print SVG (Chromium) put the card's lines in the same places`, async () => {
    const files = design(model, ...options);
    const card = cardSizeMm(files.fold);
    await showSvg(files.svg);
    const pdf = renderPdfPage(files.pdf), svg = await renderShownSvg(files.svg);
    const pdfBox = outlineBox(pdf, card), svgBox = outlineBox(svg, card);
    for (const [name, box] of [['PDF', pdfBox], ['SVG', svgBox]]) {
      const size = [(box.right - box.left) / pxPerMm, (box.bottom - box.top) / pxPerMm];
      assert.ok(Math.abs(size[0] - card.width) < 0.5 && Math.abs(size[1] - card.height) < 0.5,
        `${name}: the outline measures ${size.map((v) => v.toFixed(2)).join(' x ')} mm, the card ${card.width} x ${card.height} mm`);
    }
    // The PDF centres the card on its page.
    assert.ok(Math.abs((pdfBox.left + pdfBox.right - pdf.width) / 2) / pxPerMm < 0.5, 'PDF card centred across');
    assert.ok(Math.abs((pdfBox.top + pdfBox.bottom - pdf.height) / 2) / pxPerMm < 0.5, 'PDF card centred down');

    // Both are the same sheet: the same paper size and layout.
    assert.equal(svg.width, pdf.width);
    assert.equal(svg.height, pdf.height);
    // Compared: the card plus 7 mm left and right (the central-fold ticks reach 6 mm out) and
    // 2 mm above and below, placed by each render's outline. Notes may stand on the card's empty
    // paper; their text (set in different fonts by poppler and Chromium) is left out of both.
    for (const box of await textBoxesMm()) {
      for (const image of [pdf, svg]) {
        const [x0, y0] = [Math.floor((box.x - 1) * pxPerMm), Math.floor((box.y - 1) * pxPerMm)];
        const [x1, y1] = [Math.ceil((box.x + box.width + 1) * pxPerMm), Math.ceil((box.y + box.height + 1) * pxPerMm)];
        for (let y = Math.max(0, y0); y < Math.min(image.height, y1); y++)
          image.ink.fill(0, y * image.width + Math.max(0, x0), y * image.width + Math.min(image.width, x1));
      }
    }
    const marginX = Math.round(7 * pxPerMm), marginY = Math.round(2 * pxPerMm);
    const w = pdfBox.right - pdfBox.left + 2 * marginX, h = pdfBox.bottom - pdfBox.top + 2 * marginY;
    const pdfInk = crop(pdf, pdfBox.left - marginX, pdfBox.top - marginY, w, h);
    const svgInk = crop(svg, svgBox.left - marginX, svgBox.top - marginY, w, h);
    const pdfToSvg = inkDistances(pdfInk, svgInk, w, h), svgToPdf = inkDistances(svgInk, pdfInk, w, h);
    console.log(`${label}: PDF ink to SVG ink ${JSON.stringify(pdfToSvg)}; SVG ink to PDF ink ${JSON.stringify(svgToPdf)}`);
    // Not blank (at least an outline's worth of ink), and about as much ink in both.
    assert.ok(pdfToSvg.count > 2 * (card.width + card.height) * pxPerMm * 1.5, `PDF ink pixels ${pdfToSvg.count}`);
    assert.ok(Math.abs(pdfToSvg.count / svgToPdf.count - 1) < 0.2, `ink pixels: PDF ${pdfToSvg.count}, SVG ${svgToPdf.count}`);
    for (const [name, d] of [['PDF to SVG', pdfToSvg], ['SVG to PDF', svgToPdf]]) {
      assert.ok(d.maxMm <= 1, `${name}: ${JSON.stringify(d)}`);
      assert.ok(d.meanMm < 0.15, `${name}: ${JSON.stringify(d)}`);
    }
  });
}

test('the print SVG check square measures 25 mm in Chromium at 96 dpi', async () => {
  const files = design('house');
  await showSvg(files.svg);
  // The square is the one closed guide path, 25 user units (mm) on a side.
  const square = page.locator('#guides > path[d$="Z"]');
  assert.equal(await square.count(), 1);
  const box = await square.evaluate((element) => {
    const { x, y, width, height } = element.getBoundingClientRect();
    return { x, y, width, height };
  });
  const side = 25 * cssPxPerMm;
  console.log(`check square: ${box.width.toFixed(3)} x ${box.height.toFixed(3)} CSS px laid out, 25 mm = ${side.toFixed(3)} px`);
  assert.ok(Math.abs(box.width - side) <= 0.5 && Math.abs(box.height - side) <= 0.5, JSON.stringify(box));

  // As drawn on screen: the distance between the darkness-weighted centres of its left and right
  // (top and bottom) sides in a screenshot, at one device pixel per CSS px.
  // Whole-pixel clip: a fractional one makes the screenshot resample the image.
  const [left, top] = [Math.floor(box.x) - 3, Math.floor(box.y) - 3];
  const clip = { x: left, y: top, width: Math.ceil(box.x + box.width) + 3 - left, height: Math.ceil(box.y + box.height) + 3 - top };
  const png = await page.screenshot({ fullPage: true, clip });
  const drawn = await page.evaluate(async (bytes) => {
    const bitmap = await createImageBitmap(new Blob([new Uint8Array(bytes)], { type: 'image/png' }));
    const context = new OffscreenCanvas(bitmap.width, bitmap.height).getContext('2d', { willReadFrequently: true });
    context.drawImage(bitmap, 0, 0);
    const { data, width, height } = context.getImageData(0, 0, bitmap.width, bitmap.height);
    // Darkness per column summed away from the top and bottom sides, per row away from the
    // left and right; the sides are then within 8 px of the ends, the label is further in.
    const band = 8, column = new Float64Array(width), row = new Float64Array(height);
    for (let y = 0; y < height; y++)
      for (let x = 0; x < width; x++) {
        const darkness = 255 - data[4 * (y * width + x)];
        if (y >= band && y < height - band) column[x] += darkness;
        if (x >= band && x < width - band) row[y] += darkness;
      }
    const centre = (sums, from, to) => {
      let weight = 0, moment = 0;
      for (let i = from; i < to; i++) weight += sums[i], moment += sums[i] * i;
      return moment / weight;
    };
    return { width: centre(column, width - band, width) - centre(column, 0, band),
      height: centre(row, height - band, height) - centre(row, 0, band) };
  }, [...png]);
  console.log(`check square: ${drawn.width.toFixed(3)} x ${drawn.height.toFixed(3)} px between its drawn sides`);
  assert.ok(Math.abs(drawn.width - side) <= 0.5 && Math.abs(drawn.height - side) <= 0.5, JSON.stringify(drawn));
});

test('the print SVG is a sheet of A4 or Letter that Chromium prints on one page of that paper', async () => {
  const cases = [['house'], ['house', '--page', 'letter', '--width-mm', '150', '--back-mm', '55', '--floor-mm', '55'],
    ['bunny', '--width-mm', '180', '--back-mm', '70', '--floor-mm', '70']];
  for (const [model, ...options] of cases) {
    const files = design(model, ...options);
    const svg = fs.readFileSync(files.svg, 'utf8');
    const [, width, height] = /<svg [^>]*width="([\d.]+)mm" height="([\d.]+)mm"/.exec(svg);
    const letter = options.includes('letter');
    const sides = letter ? ['215.9', '279.4'] : ['210', '297'];
    assert.ok([sides.join(), [...sides].reverse().join()].includes([width, height].join()), `${model}: ${width} x ${height} mm`);
    assert.match(svg, new RegExp(`viewBox="0 0 ${width} ${height}"`));
    // The legend and the check square are on this one sheet; the steps only where the paper
    // around the card holds them (the default card leaves 10 mm on A4).
    for (const text of ['cut (solid)', 'valley fold (dashed)', '25 mm', 'BACK (stands up)'])
      assert.ok(svg.includes(text), `${model}: ${text}`);
    assert.equal(svg.includes('How to make the card'), options.length > 0, `${model} ${options.join(' ')}: the steps`);

    const landscape = Number(width) > Number(height);
    await page.setContent(`<!doctype html><html><head><style>@page { size: ${width}mm ${height}mm; margin: 0 }
      html, body { margin: 0 } svg { display: block }</style></head><body>${svg.replace(/^<\?xml[^>]*>\s*/, '')}</body></html>`);
    const printed = path.join(out, `${path.basename(files.svg, '.svg')}-printed.pdf`);
    await page.pdf({ path: printed, format: letter ? 'Letter' : 'A4', landscape, margin: { top: 0, right: 0, bottom: 0, left: 0 },
      printBackground: false });
    const info = execFileSync('pdfinfo', [printed], { encoding: 'utf8' });
    assert.match(info, /^Pages:\s+1$/m, `${model}: ${info}`);
    const [, w, h] = /^Page size:\s+([\d.]+) x ([\d.]+) pts/m.exec(info);
    const expected = (landscape ? [...sides].reverse() : sides).map((mm) => Number(mm) * 72 / 25.4);
    assert.ok(Math.abs(Number(w) - expected[0]) < 1 && Math.abs(Number(h) - expected[1]) < 1, `${model}: ${w} x ${h} pt`);
  }
});
