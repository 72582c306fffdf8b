// The page as a first-time visitor meets it, at common laptop sizes, a tablet and a phone: on
// laptops the views, the fold controls, the verdict and the downloads are on the first screen;
// on the tablet and the phone the first screen says what to do and offers the file picker and
// the samples; nothing is clipped by its panel; a bad file's message shows where the visitor
// looks, and the card on show, its name and its downloads stay. Screenshots of every size go
// to test-output/layout-WxH.png, and the 1280 x 800 one to web/screenshot.png (the README's).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { openPage, outputDir, repoRoot, waitReady, withServedApp } from './browser.mjs';

const SIZES = [[1280, 800], [1366, 768], [1536, 864], [1920, 1080], [768, 1024], [390, 844]];
const DESKTOP_MIN_WIDTH = 1101;  // style.css: from here the views and the side panel sit side by side
const app = withServedApp();

/** The selectors among `selectors` whose box is not wholly inside the viewport (or which are not shown). */
const outsideViewport = (page, selectors) => page.evaluate((list) => list.filter((selector) => {
  const element = document.querySelector(selector);
  if (!element || element.getClientRects().length === 0) return true;
  const box = element.getBoundingClientRect();
  return box.width === 0 || box.height === 0 || box.left < -0.5 || box.top < -0.5 ||
    box.right > innerWidth + 0.5 || box.bottom > innerHeight + 0.5;
}), selectors);

/**
 * Elements cut off by a panel: each shown element's box against every ancestor that clips
 * (overflow other than visible); an ancestor that scrolls clips only what lies outside its
 * scrollable area, one that hides clips whatever lies outside its box. Also every clipping
 * element whose content overflows it.
 */
const clipped = (page) => page.evaluate(() => {
  const problems = [];
  const name = (el) => `${el.tagName.toLowerCase()}${el.id ? `#${el.id}` : ''}${el.classList.length ? `.${[...el.classList].join('.')}` : ''}`;
  const clips = (el) => { const style = getComputedStyle(el); return style.overflowX !== 'visible' || style.overflowY !== 'visible'; };
  const scrolls = (el) => /auto|scroll/.test(getComputedStyle(el).overflowY + getComputedStyle(el).overflowX);
  for (const el of document.querySelectorAll('body *')) {
    if (el.closest('dialog:not([open]), [hidden], option, select, details:not([open]) > :not(summary)') ||
      el.getClientRects().length === 0) continue;
    const box = el.getBoundingClientRect();
    if (box.width === 0 || box.height === 0) continue;
    if (clips(el) && !scrolls(el) && !['CANVAS', 'IMG', 'INPUT', 'SELECT', 'TEXTAREA', 'PROGRESS', 'BUTTON'].includes(el.tagName) &&
      (el.scrollHeight > el.clientHeight + 1 || el.scrollWidth > el.clientWidth + 1))
      problems.push(`${name(el)} hides ${el.scrollWidth}x${el.scrollHeight} of content in ${el.clientWidth}x${el.clientHeight}`);
    for (let up = el.parentElement; up && up !== document.body; up = up.parentElement) {
      if (!clips(up)) continue;
      const frame = up.getBoundingClientRect();
      const left = frame.left - up.scrollLeft, top = frame.top - up.scrollTop;
      const area = scrolls(up)
        ? { left, top, right: left + Math.max(up.scrollWidth, up.clientWidth), bottom: top + Math.max(up.scrollHeight, up.clientHeight) }
        : frame;
      if (box.left < area.left - 1 || box.top < area.top - 1 || box.right > area.right + 1 || box.bottom > area.bottom + 1)
        problems.push(`${name(el)} is cut off by ${name(up)}`);
      break;
    }
  }
  return problems;
});

const FIRST_SCREEN_DESKTOP = ['#view', '#card-view', '#play', '#angle', '#angle-value', '#verdict',
  ...['pdf', 'svg', 'cut-svg', 'dxf', 'fold', 'glb'].map((format) => `#downloads button[data-format="${format}"]`),
  '#model-name', '.file-button'];
const FIRST_SCREEN_NARROW = ['#model-heading', '.start .lead', '.file-button', '[data-sample="bunny.glb"]',
  '[data-sample="torus.glb"]', '#model-name'];

for (const [width, height] of SIZES) {
  const size = `${width}x${height}`;
  test(`${size}: the first screen, nothing clipped, and a bad file's message in sight`, async () => {
    const { page, errors } = await openPage(app.browser, app.server.url, { width, height });
    await waitReady(page);
    await page.waitForTimeout(300);  // a few frames
    const desktop = width >= DESKTOP_MIN_WIDTH;
    assert.equal(await page.evaluate(() => scrollY), 0);
    assert.deepEqual(await outsideViewport(page, desktop ? FIRST_SCREEN_DESKTOP : FIRST_SCREEN_NARROW), [],
      `${size}: not on the first screen`);
    assert.match(await page.locator('#verdict').textContent(), /Folds flat and stands up/);
    assert.equal(await page.locator('#downloads button[data-format="pdf"]').isEnabled(), true);
    assert.deepEqual(await clipped(page), [], `${size}: clipped before the overlays`);
    const shot = await page.screenshot();
    // With the strength map and the simplified parts on, the plan and its colour key show too.
    await page.check('#overlay-heat');
    await page.check('#overlay-changes');
    await page.waitForTimeout(200);
    assert.equal(await page.locator('#plan-figure').isVisible(), true);
    assert.deepEqual(await clipped(page), [], `${size}: clipped with the overlays on`);
    assert.ok(await page.evaluate(() => document.scrollingElement.scrollWidth) <= width, `${size}: the page scrolls sideways`);
    fs.writeFileSync(path.join(outputDir, `layout-${size}.png`), shot);

    // A bad file: the message is in sight, says what is wrong and what to try; the card stays.
    await page.setInputFiles('#file-input', { name: 'broken.glb', mimeType: 'model/gltf-binary', buffer: Buffer.from('this is not a model') });
    await page.waitForFunction(() => document.body.dataset.status === 'error');
    await page.waitForTimeout(100);
    assert.deepEqual(await outsideViewport(page, ['#error']), [], `${size}: the error is out of sight`);
    const message = await page.locator('#error').textContent();
    assert.match(message, /Could not make a card from broken\.glb/);
    assert.match(message, /not a glTF model/);
    assert.match(message, /still the one of bunny\.glb/);
    assert.equal(await page.locator('#model-name').textContent(), 'bunny.glb (sample)');
    assert.match(await page.locator('#card-name').textContent(), /bunny\.glb/);
    assert.equal(await page.locator('#downloads button[data-format="pdf"]').isEnabled(), true);
    assert.deepEqual(await clipped(page), [], `${size}: clipped with the error shown`);
    await page.screenshot({ path: path.join(outputDir, `layout-${size}-error.png`) });
    // The downloads of the card on show still work.
    const [download] = await Promise.all([page.waitForEvent('download'), page.click('#downloads button[data-format="svg"]')]);
    assert.equal(download.suggestedFilename(), 'bunny.svg');
    assert.deepEqual(errors, []);
    if (size === '1280x800') fs.writeFileSync(path.join(repoRoot, 'web', 'screenshot.png'), shot);
    await page.close();
  });
}

test('an empty file is told it is empty, and the card stays', async () => {
  const { page, errors } = await openPage(app.browser, app.server.url);
  await waitReady(page);
  await page.setInputFiles('#file-input', { name: 'empty.glb', mimeType: 'model/gltf-binary', buffer: Buffer.alloc(0) });
  await page.waitForFunction(() => document.body.dataset.status === 'error');
  const message = await page.locator('#error').textContent();
  assert.match(message, /Could not make a card from empty\.glb/);
  assert.match(message, /The file is empty/);
  assert.doesNotMatch(message, /option/i);
  assert.equal(await page.locator('#model-name').textContent(), 'bunny.glb (sample)');
  await page.click('#error button');
  assert.equal(await page.locator('#error').isHidden(), true, 'Dismiss hides the message');
  assert.deepEqual(errors, []);
  await page.close();
});

test('on a phone, a chosen sample brings the card, its progress and Cancel into sight', async () => {
  const { page, errors } = await openPage(app.browser, app.server.url, { width: 390, height: 844 });
  await waitReady(page);
  assert.equal(await page.evaluate(() => scrollY), 0, 'the first screen stays at the top');
  await page.click('[data-sample="torus.glb"]');
  await page.waitForFunction(() => document.getElementById('model-name').textContent === 'torus.glb (sample)');
  assert.ok(await page.evaluate(() => scrollY) > 0, 'the page scrolled to the card');
  await waitReady(page);
  const box = await page.locator('#card-view').boundingBox();
  assert.ok(box.y < 844 && box.y + box.height > 0, `the card view is in sight (${JSON.stringify(box)})`);
  assert.deepEqual(errors, []);
  await page.close();
});
