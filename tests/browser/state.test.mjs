// The page's state and overlays in Debian's Chromium: saved work survives a reload, option
// changes undo and redo (and the card follows), the strength heat map and the change bands
// colour the plan and the 3D card, notes highlight their region, every control is reachable
// by keyboard, the layout fits a 768 px tablet, and the card at 0, 90 and 180 degrees matches
// the reference screenshots.
//
// Reference screenshots: tests/browser/reference/card-house-{0,90,180}.png. After a deliberate
// change to how the card looks, regenerate them with
//   POPCARD_UPDATE_REFERENCE=1 node --test tests/browser/state.test.mjs
// and look at them before committing (see tests/browser/reference/README.md).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { openApp, outputDir, repoRoot, reportRow, waitReady, withServedApp } from './browser.mjs';

const models = path.join(repoRoot, 'tests', 'data', 'models');
const referenceDir = path.join(repoRoot, 'tests', 'browser', 'reference');
const updateReference = process.env.POPCARD_UPDATE_REFERENCE === '1';
const { deflectionColour, WEAK_COLOUR } = await import(path.join(repoRoot, 'web', 'src', 'heat-map.js'));
const { BAND_COLOURS } = await import(path.join(repoRoot, 'web', 'src', 'overlays.js'));
const app = withServedApp();

async function loadModel(page, file) {
  await page.setInputFiles('#file-input', path.join(models, file));
  await page.waitForFunction((name) => document.getElementById('model-name').textContent === name, file, { timeout: 60000 });
  await waitReady(page);
}

// What the page says about the card: its report and its strength numbers.
const cardFacts = (page) => page.evaluate(() =>
  `${document.getElementById('report').textContent} | ${document.getElementById('strength-report').textContent}`);

/** Waits for a re-design after an option change that alters the card; returns the new facts. */
async function nextReport(page, before) {
  await page.waitForFunction((old) => document.body.dataset.status === 'ready' && document.body.dataset.strength === 'ready' &&
    `${document.getElementById('report').textContent} | ${document.getElementById('strength-report').textContent}` !== old,
  before, { timeout: 90000 });
  return cardFacts(page);
}

const optionValues = (page) => page.evaluate(() => Object.fromEntries(
  ['card-size', 'paper', 'yaw', 'min-patch', 'pitch', 'auto-scale', 'v-folds'].map((id) => {
    const control = document.getElementById(id);
    return [id, control.type === 'checkbox' ? control.checked : control.value];
  })));

// The saved record in IndexedDB, read the way any page script could.
const savedWork = (page) => page.evaluate(() => new Promise((resolve, reject) => {
  const request = indexedDB.open('popcard');
  request.onerror = () => reject(request.error);
  request.onsuccess = () => {
    const db = request.result;
    if (!db.objectStoreNames.contains('work')) { db.close(); resolve(null); return; }
    const get = db.transaction('work').objectStore('work').get('last');
    get.onsuccess = () => {
      db.close();
      const record = get.result;
      resolve(record ? { name: record.name, bytes: record.bytes?.byteLength ?? 0, options: record.options ?? null } : null);
    };
  };
}));

/**
 * Colour statistics of a PNG (a screenshot) decoded in the page: for each named class
 * {minSpread, hueMin, hueMax}, the share of pixels whose saturation spread (max - min of RGB)
 * exceeds minSpread and whose hue (degrees) lies in [hueMin, hueMax].
 */
async function hueShares(page, png, classes) {
  return page.evaluate(async ({ bytes, classes }) => {
    const bitmap = await createImageBitmap(new Blob([new Uint8Array(bytes)], { type: 'image/png' }));
    const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
    const context = canvas.getContext('2d');
    context.drawImage(bitmap, 0, 0);
    const { data } = context.getImageData(0, 0, bitmap.width, bitmap.height);
    const counts = Object.fromEntries(Object.keys(classes).map((name) => [name, 0]));
    for (let i = 0; i < data.length; i += 4) {
      const [r, g, b] = [data[i], data[i + 1], data[i + 2]];
      const max = Math.max(r, g, b), spread = max - Math.min(r, g, b);
      if (spread === 0) continue;
      const hue = max === r ? (60 * ((g - b) / spread) + 360) % 360 : max === g ? 60 * ((b - r) / spread) + 120 : 60 * ((r - g) / spread) + 240;
      for (const [name, c] of Object.entries(classes))
        if (spread > c.minSpread && hue >= c.hueMin && hue <= c.hueMax) counts[name]++;
    }
    return Object.fromEntries(Object.entries(counts).map(([name, n]) => [name, n / (data.length / 4)]));
  }, { bytes: [...png], classes });
}

/** Share of the plan canvas's pixels within `tolerance` of any of the given colours. */
function planShare(page, colours, tolerance = 10) {
  return page.evaluate(({ colours, tolerance }) => {
    const canvas = document.getElementById('plan-canvas');
    const { data } = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height);
    let near = 0;
    for (let i = 0; i < data.length; i += 4)
      if (colours.some((c) => Math.abs(data[i] - c[0]) <= tolerance && Math.abs(data[i + 1] - c[1]) <= tolerance &&
        Math.abs(data[i + 2] - c[2]) <= tolerance)) near++;
    return near / (data.length / 4);
  }, { colours, tolerance });
}

test('a reload restores the model and the options', async () => {
  const { page, errors } = await openApp(app);
  await loadModel(page, 'house.glb');
  let report = await cardFacts(page);
  await page.selectOption('#paper', 'cardstock-300');
  report = await nextReport(page, report);
  await page.selectOption('#pitch', '1');
  report = await nextReport(page, report);
  await page.locator('#yaw').fill('30');
  report = await nextReport(page, report);
  await page.selectOption('#v-folds', 'off');
  report = await nextReport(page, report);
  const options = await optionValues(page);
  assert.deepEqual({ paper: options.paper, pitch: options.pitch, yaw: options.yaw, vFolds: options['v-folds'] },
    { paper: 'cardstock-300', pitch: '1', yaw: '30', vFolds: 'off' });
  const strength = await page.locator('#strength-report').textContent();
  assert.match(strength, /300 g\/m²/);
  for (let tries = 0; ; tries++) {
    const saved = await savedWork(page);
    if (saved?.name === 'house.glb' && saved.options?.yawDeg === 30 && saved.options?.vFolds === 'off') {
      assert.equal(saved.bytes, fs.statSync(path.join(models, 'house.glb')).size);
      break;
    }
    assert.ok(tries < 50, `the work was not saved: ${JSON.stringify(saved)}`);
    await page.waitForTimeout(100);
  }
  await page.reload();
  await waitReady(page);
  assert.equal(await page.locator('#model-name').textContent(), 'house.glb');
  assert.deepEqual(await optionValues(page), options);
  assert.equal(await page.locator('#yaw-value').textContent(), '30°');
  assert.equal(await cardFacts(page), report, 'the restored card is the same card');
  assert.match(await page.locator('#stats').textContent(), /Triangles20/);
  assert.deepEqual(errors, []);
  await page.close();
});

test('undo and redo put the options back and the card follows', async () => {
  const { page, errors } = await openApp(app);  // the sample bunny
  assert.equal(await page.locator('#undo').isDisabled(), true);
  const reports = [await cardFacts(page)];
  await page.selectOption('#pitch', '1');
  reports.push(await nextReport(page, reports[0]));
  await page.locator('#min-patch').fill('6');
  await page.locator('#min-patch').press('Tab');
  reports.push(await nextReport(page, reports[1]));
  assert.notEqual(reports[1], reports[2]);
  await page.locator('#card-view').focus();

  await page.keyboard.press('Control+z');
  assert.equal(await nextReport(page, reports[2]), reports[1]);
  assert.deepEqual([await page.inputValue('#pitch'), await page.inputValue('#min-patch')], ['1', '2']);
  await page.keyboard.press('Control+z');
  assert.equal(await nextReport(page, reports[1]), reports[0]);
  assert.equal(await page.inputValue('#pitch'), '0.5');
  assert.equal(await page.locator('#undo').isDisabled(), true);
  await page.keyboard.press('Control+Shift+z');
  assert.equal(await nextReport(page, reports[0]), reports[1]);
  await page.keyboard.press('Control+y');
  assert.equal(await nextReport(page, reports[1]), reports[2]);
  assert.equal(await page.inputValue('#min-patch'), '6');
  assert.equal(await page.locator('#redo').isDisabled(), true);
  await page.click('#undo');
  assert.equal(await nextReport(page, reports[2]), reports[1]);
  await page.click('#redo');
  assert.equal(await nextReport(page, reports[1]), reports[2]);
  // A new change after an undo drops the redo branch.
  await page.click('#undo');
  await nextReport(page, reports[2]);
  await page.selectOption('#paper', 'cardstock-160');
  await nextReport(page, reports[1]);
  assert.match(await page.locator('#strength-report').textContent(), /160 g\/m²/);
  assert.equal(await page.locator('#redo').isDisabled(), true);
  assert.deepEqual(errors, []);
  await page.close();
});

test('the strength heat map colours the plan and the 3D card, with a legend in mm', async () => {
  const { page, errors } = await openApp(app);
  await loadModel(page, 'stairs.glb');
  assert.equal(await page.locator('#plan-figure').isHidden(), true);
  const before = await page.locator('#card-view').screenshot();
  await page.check('#overlay-heat');
  await page.waitForTimeout(300);
  assert.equal(await page.locator('#plan-figure').isVisible(), true);
  const strength = await page.locator('#strength-report').textContent();
  const [, worst, limit] = strength.match(/Worst sag([\d.]+) mm \(limit ([\d.]+) mm\)/).map(Number);
  assert.ok(worst > 0 && worst < limit, strength);
  assert.match(await page.locator('#strength-report').textContent(), /Weak piecesnone of \d+/);
  // The plan: the scale's colours cover the pieces, including the worst piece's own colour.
  const palette = Array.from({ length: 61 }, (_, k) => deflectionColour(limit * 10 ** (-3 + k / 20), limit));
  const heatShare = await planShare(page, palette, 6);
  assert.ok(heatShare > 0.03, `${(heatShare * 100).toFixed(2)} % of the plan in heat-map colours`);
  const worstShare = await planShare(page, [deflectionColour(worst, limit)], 8);
  assert.ok(worstShare > 0.0002, `the worst piece's colour covers ${(worstShare * 100).toFixed(3)} % of the plan`);
  const legend = await page.locator('#overlay-legend').textContent();
  assert.match(legend, new RegExp(`${limit.toFixed(1)} mm it is weak`));
  assert.match(legend, /\d mm/);
  // The 3D card: lit, so compare hues. The scale runs teal (~175°) to orange (~25°); the paper
  // is unsaturated and the fold lines are red (~6°) and blue (~217°).
  const heatHue = { heat: { minSpread: 50, hueMin: 20, hueMax: 185 } };
  const after = await page.locator('#card-view').screenshot();
  fs.writeFileSync(path.join(outputDir, 'state-heat-card.png'), after);
  await page.locator('#plan-figure').screenshot({ path: path.join(outputDir, 'state-heat-plan.png') });
  const [plain, heated] = [await hueShares(page, before, heatHue), await hueShares(page, after, heatHue)];
  assert.ok(plain.heat < 0.002, `${(plain.heat * 100).toFixed(2)} % heat colours before the toggle`);
  assert.ok(heated.heat > 0.02, `${(heated.heat * 100).toFixed(2)} % heat colours on the 3D card`);
  // No piece is weak here, so the weak layer marks nothing (its legend still explains it).
  await page.check('#overlay-weak');
  assert.equal(await planShare(page, [WEAK_COLOUR], 2), 0);
  assert.match(await page.locator('#overlay-legend').textContent(), /weak piece/);
  await page.uncheck('#overlay-weak');
  await page.uncheck('#overlay-heat');
  await page.waitForTimeout(300);
  assert.equal(await page.locator('#plan-figure').isHidden(), true);
  const off = await hueShares(page, await page.locator('#card-view').screenshot(), heatHue);
  assert.ok(off.heat < 0.002, 'the plain card is back');
  assert.deepEqual(errors, []);
  await page.close();
});

test('a large card on light paper lists the props added for strength', async () => {
  const { page, errors } = await openApp(app);
  await loadModel(page, 'stairs.glb');
  const report = await cardFacts(page);
  await page.selectOption('#paper', 'cardstock-160');
  await page.selectOption('#pitch', '1');
  // Steps alone: the surface-first fit that Auto also tries stands on this card without a prop.
  await page.selectOption('#construction', 'stairs');
  await nextReport(page, report);
  await page.selectOption('#card-size', 'custom');
  await page.locator('#card-width').fill('600');
  await page.locator('#card-height').fill('599');
  await page.locator('#card-height').press('Enter');
  assert.match(await page.locator('#options-error').textContent(), /Card height must be a multiple of 2 mm.*e\.g\. 600 mm/);
  assert.equal(await page.getAttribute('#card-height', 'aria-invalid'), 'true');
  await page.locator('#card-height').fill('600');
  const before = await cardFacts(page);
  await page.locator('#card-height').press('Tab');
  await nextReport(page, before);
  assert.equal(await page.locator('#options-error').isHidden(), true);
  const strength = await page.locator('#strength-report').textContent();
  assert.match(strength, /160 g\/m², 0\.19 mm/);
  assert.match(strength, /Props added1 \(1 weak pieces before\)/);
  const prop = page.locator('#findings li[data-kind="strengthened"]');
  assert.equal(await prop.count(), 1);
  assert.match(await prop.textContent(), /A prop was added from \d+ to \d+ mm along the fold/);
  assert.deepEqual(errors, []);
  await page.close();
});

test('the bunny\'s left-out parts show as bands, and a note highlights its region', async () => {
  const { page, errors } = await openApp(app);
  const dropped = page.locator('#findings li[data-kind="dropped"]');
  assert.ok(await dropped.count() >= 1);
  assert.match(await dropped.first().textContent(), /is left out: a pop-up card cannot show it/);
  // Segments smaller than any piece of card are counted in the report, not listed as parts.
  const partsShown = await reportRow(page, 'Parts shown');
  assert.match(partsShown, /^\d+ % of each, on average; [1-9]\d* specks \(\d+ mm²\) too small to show$/);
  const before = await page.locator('#card-view').screenshot();
  await page.check('#overlay-changes');
  await page.waitForTimeout(300);
  // A band over the paper is the band colour at 45 % over the paper colour.
  const paper = [0xfb, 0xf8, 0xf1];
  const band = BAND_COLOURS.dropped.map((c, i) => Math.round(c * 0.45 + paper[i] * 0.55));
  // The plan canvas spans the sheet edge to edge; row 2 is just below the back's top edge.
  const columnColour = (xMm) => page.evaluate((x) => {
    const canvas = document.getElementById('plan-canvas');
    const column = Math.min(canvas.width - 1, Math.round((x / Number(canvas.dataset.widthMm)) * canvas.width));
    const { data } = canvas.getContext('2d').getImageData(column, 2, 1, 1);
    return [data[0], data[1], data[2]];
  }, xMm);
  // A place in the first left-out region that no other band covers (bands over each other
  // darken).
  const range = async (item) => [Number(await item.getAttribute('data-x-min-mm')), Number(await item.getAttribute('data-x-max-mm'))];
  const first = await range(dropped.first());
  const others = [];
  for (const item of await page.locator('#findings li[data-kind="dropped"], #findings li[data-kind="flattened"], #findings li[data-kind="fallback"]').all())
    others.push(await range(item));
  others.splice(others.findIndex(([min, max]) => min === first[0] && max === first[1]), 1);
  let probe = first[0] + 0.5;
  while (others.some(([min, max]) => probe >= min - 0.5 && probe <= max + 0.5)) probe += 0.5;
  assert.ok(probe < first[1], 'a left-out region of its own');
  const inside = await columnColour(probe);
  assert.ok(inside.every((v, i) => Math.abs(v - band[i]) <= 3), `band colour ${inside} vs ${band}`);
  const outside = await columnColour(5);
  assert.deepEqual(outside, paper, 'no band at the card edge');
  const bandShare = await planShare(page, [band], 3);
  assert.ok(bandShare > 0.005, `${(bandShare * 100).toFixed(2)} % of the plan banded`);
  // On the 3D card the bands are violet (hue ~ 260°).
  const violet = { violet: { minSpread: 30, hueMin: 240, hueMax: 290 } };
  const after = await page.locator('#card-view').screenshot();
  fs.writeFileSync(path.join(outputDir, 'state-bands-card.png'), after);
  const shares = [await hueShares(page, before, violet), await hueShares(page, after, violet)];
  assert.ok(shares[0].violet < 0.002 && shares[1].violet > 0.01, `violet ${shares[0].violet} -> ${shares[1].violet}`);
  // Focusing a note highlights its region in yellow; leaving it clears the highlight.
  await page.uncheck('#overlay-changes');
  const highlight = [255, 214, 0].map((c, i) => Math.round(c * 0.5 + paper[i] * 0.5));
  await dropped.first().focus();
  await page.waitForTimeout(100);
  assert.equal(await page.locator('#plan-figure').isVisible(), true);
  const lit = await columnColour(probe);
  assert.ok(lit.every((v, i) => Math.abs(v - highlight[i]) <= 3), `highlight ${lit} vs ${highlight}`);
  await page.locator('#card-view').focus();
  await page.waitForTimeout(100);
  assert.equal(await page.locator('#plan-figure').isHidden(), true);
  // Pointing at the note must be a fresh entry: the earlier clicks can leave the pointer
  // resting where the list has since scrolled the note to.
  await page.mouse.move(0, 0);
  await dropped.first().hover();
  await page.waitForTimeout(100);
  assert.equal(await page.locator('#plan-figure').isVisible(), true);
  assert.deepEqual(errors, []);
  await page.close();
});

test('Tab reaches every control, each labelled and with a visible focus', async () => {
  const { page, errors } = await openApp(app);
  await page.selectOption('#card-size', 'custom');
  await page.waitForFunction(() => document.body.dataset.status === 'ready');
  await page.uncheck('#auto-scale');
  await page.waitForFunction(() => document.body.dataset.status === 'ready' && document.body.dataset.strength === 'ready');
  await page.click('#maps-debug summary');
  const controls = await page.evaluate(() => [...document.querySelectorAll(
    'button, select, input, summary, [tabindex="0"], a[href]')]
    .filter((el) => !el.disabled && el.getClientRects().length > 0 && getComputedStyle(el).visibility !== 'hidden')
    .map((el) => {
      el.dataset.controlKey ||= `${el.tagName}:${el.id || el.textContent.trim().slice(0, 40)}`;
      return el.dataset.controlKey;
    }));
  assert.ok(controls.length > 25, `${controls.length} controls`);
  const unlabelled = await page.evaluate(() => [...document.querySelectorAll('input, select')]
    .filter((el) => el.type !== 'hidden' && el.labels.length === 0 && !el.getAttribute('aria-label')).map((el) => el.id));
  assert.deepEqual(unlabelled, []);
  await page.evaluate(() => document.activeElement?.blur());
  const reached = new Set();
  const invisible = [];
  for (let k = 0; k < controls.length * 2 + 10 && reached.size < controls.length; k++) {
    await page.keyboard.press('Tab');
    const focus = await page.evaluate(() => {
      const el = document.activeElement;
      const shows = (node) => {
        const style = getComputedStyle(node);
        return (style.outlineStyle !== 'none' && parseFloat(style.outlineWidth) > 0) || style.boxShadow !== 'none';
      };
      return { key: el.dataset.controlKey, visible: shows(el) || Boolean(el.closest('label') && shows(el.closest('label'))) };
    });
    if (!focus.key) continue;
    reached.add(focus.key);
    if (!focus.visible) invisible.push(focus.key);
  }
  assert.deepEqual(controls.filter((key) => !reached.has(key)), [], 'controls Tab never reached');
  assert.deepEqual(invisible, [], 'focused without a visible focus indicator');
  assert.deepEqual(errors, []);
  await page.close();
});

test('at 768 x 1024 nothing overflows sideways', async () => {
  const { page, errors } = await openApp(app, { width: 768, height: 1024 });
  await page.check('#overlay-heat');
  await page.check('#overlay-changes');
  await page.selectOption('#card-size', 'custom');
  await page.waitForTimeout(300);
  const width = await page.evaluate(() => document.scrollingElement.scrollWidth);
  assert.ok(width <= 768, `the page is ${width} px wide`);
  const offenders = await page.evaluate(() => [...document.querySelectorAll('body *')]
    .filter((el) => el.getBoundingClientRect().right > 768.5).map((el) => el.id || el.className || el.tagName));
  assert.deepEqual(offenders, []);
  await page.screenshot({ path: path.join(outputDir, 'state-tablet.png'), fullPage: true });
  assert.deepEqual(errors, []);
  await page.close();
});

test('the card at 0, 90 and 180 degrees differs by angle and matches the reference screenshots', async () => {
  const { page, errors } = await openApp(app);
  await loadModel(page, 'house.glb');
  const shots = {};
  for (const angle of [0, 90, 180]) {
    await page.locator('#angle').fill(String(angle));
    await page.waitForTimeout(400);
    shots[angle] = await page.locator('#card-view').screenshot();
    fs.writeFileSync(path.join(outputDir, `state-card-house-${angle}.png`), shots[angle]);
    const reference = path.join(referenceDir, `card-house-${angle}.png`);
    if (updateReference) {
      fs.mkdirSync(referenceDir, { recursive: true });
      fs.writeFileSync(reference, shots[angle]);
    }
    assert.ok(fs.existsSync(reference), `${reference} is missing: see the header of this file`);
    shots[`ref${angle}`] = fs.readFileSync(reference);
  }
  const compare = (a, b) => page.evaluate(async ([first, second]) => {
    const decode = async (bytes) => {
      const bitmap = await createImageBitmap(new Blob([new Uint8Array(bytes)], { type: 'image/png' }));
      const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
      const context = canvas.getContext('2d');
      context.drawImage(bitmap, 0, 0);
      return context.getImageData(0, 0, bitmap.width, bitmap.height);
    };
    const [x, y] = [await decode(first), await decode(second)];
    if (x.width !== y.width || x.height !== y.height) return { sizes: `${x.width}x${x.height} vs ${y.width}x${y.height}` };
    let total = 0, differing = 0;
    for (let i = 0; i < x.data.length; i += 4) {
      const d = Math.abs(x.data[i] - y.data[i]) + Math.abs(x.data[i + 1] - y.data[i + 1]) + Math.abs(x.data[i + 2] - y.data[i + 2]);
      total += d / 3;
      if (d > 48) differing++;
    }
    // Blocks of 8 x 8 pixels by mean colour: pixel noise (the closed card's coincident sheets
    // shade in speckles) averages out, a moved or missing part does not.
    const block = 8, columns = Math.floor(x.width / block), rows = Math.floor(x.height / block);
    let blocksDiffering = 0;
    for (let by = 0; by < rows; by++)
      for (let bx = 0; bx < columns; bx++) {
        let d = 0;
        for (let py = by * block; py < (by + 1) * block; py++)
          for (let px = bx * block; px < (bx + 1) * block; px++) {
            const i = (py * x.width + px) * 4;
            for (let c = 0; c < 3; c++) d += x.data[i + c] - y.data[i + c];
          }
        if (Math.abs(d) / (block * block * 3) > 12) blocksDiffering++;
      }
    return { meanDiff: total / (x.data.length / 4), differingShare: differing / (x.data.length / 4),
      blockShare: blocksDiffering / (columns * rows) };
  }, [[...a], [...b]]);
  for (const [a, b] of [[0, 90], [90, 180], [0, 180]]) {
    const diff = await compare(shots[a], shots[b]);
    console.log(`${a}° against ${b}°: ${JSON.stringify(diff)}`);
    assert.ok(diff.blockShare > 0.05, `${a}° and ${b}° look alike: ${JSON.stringify(diff)}`);
  }
  for (const angle of [0, 90, 180]) {
    const diff = await compare(shots[angle], shots[`ref${angle}`]);
    console.log(`${angle}° against the reference: ${JSON.stringify(diff)}`);
    assert.ok(diff.meanDiff < 2 && diff.blockShare < 0.01, `${angle}° differs from the reference: ${JSON.stringify(diff)}`);
  }
  assert.deepEqual(errors, []);
  await page.close();
});
