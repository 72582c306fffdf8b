// A design as the visitor lives it: Cancel and Esc stop a long design within a second and the
// card on show stays (with its downloads); a slider gesture is one undo step; a new model starts
// from the default placement and says so; both views turn to the 45-degree view; the Fold
// button says Pause while it plays; the canvases orbit with the arrow keys; the template opens
// large and zooms.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { openApp, repoRoot, waitReady, withServedApp } from './browser.mjs';

const models = path.join(repoRoot, 'tests', 'data', 'models');
const app = withServedApp();

const report = (page) => page.locator('#report').textContent();

// The bunny (the largest shared model) at fine detail on a large custom card: a design of many
// seconds, stopped while the engine is deep in it.
test('Cancel and Esc stop a long design within 1 s, and the card on show stays', async () => {
  const { page, errors } = await openApp(app);
  const before = await report(page);
  await page.selectOption('#pitch', '0.25');
  await page.waitForFunction(() => ['segment', 'slice', 'stabilise', 'checks'].includes(document.getElementById('progress-bar').dataset.stage),
    null, { timeout: 30000, polling: 10 });
  assert.equal(await page.locator('#cancel').isVisible(), true, 'the Cancel button shows');
  const started = Date.now();
  await page.click('#cancel');
  await page.waitForFunction(() => document.body.dataset.status === 'ready' && document.getElementById('design-status').hidden,
    null, { timeout: 1000, polling: 10 });
  const elapsed = Date.now() - started;
  assert.ok(elapsed < 1000, `Cancel took ${elapsed} ms`);
  assert.equal(await report(page), before, 'the card on show stays');
  assert.equal(await page.inputValue('#pitch'), '0.5', 'the options go back to those of the card on show');
  assert.match(await page.locator('#placement-notice').textContent(), /Stopped/);
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#downloads button[data-format="fold"]')]);
  assert.equal(download.suggestedFilename(), 'bunny.fold');

  // Esc stops a new model's design: its name goes back to the card's model.
  await page.selectOption('#pitch', '0.25');
  await page.waitForFunction(() => document.getElementById('progress-bar').dataset.stage === 'segment', null, { timeout: 30000, polling: 10 });
  await page.selectOption('#pitch', '0.5');  // the change commits; the run for it starts
  await waitReady(page);
  await page.selectOption('#pitch', '0.25');
  await waitReady(page);  // a long run, to completion: the card at fine detail
  const fine = await report(page);
  await page.setInputFiles('#file-input', path.join(models, 'torus.glb'));
  await page.waitForFunction(() => document.getElementById('model-name').textContent === 'torus.glb' &&
    document.body.dataset.status === 'designing', null, { timeout: 10000 });
  const escaped = Date.now();
  await page.keyboard.press('Escape');
  await page.waitForFunction(() => document.body.dataset.status === 'ready', null, { timeout: 1000, polling: 10 });
  assert.ok(Date.now() - escaped < 1000);
  assert.equal(await page.locator('#model-name').textContent(), 'bunny.glb (sample)');
  assert.equal(await report(page), fine);
  assert.deepEqual(errors, []);
  await page.close();
});

test('a slider drag, or arrow keys pressed in a row, is one undo step', async () => {
  const { page, errors } = await openApp(app);
  await page.locator('#yaw').scrollIntoViewIfNeeded();
  const box = await page.locator('#yaw').boundingBox();
  const y = box.y + box.height / 2, middle = box.x + box.width / 2;
  await page.mouse.move(middle, y);
  await page.mouse.down();
  for (let k = 1; k <= 10; k++) {
    await page.mouse.move(middle + (box.width / 12) * (k / 10), y);  // to about 30 degrees, in steps
    await page.waitForTimeout(30);
  }
  await page.mouse.up();
  const turned = Number(await page.inputValue('#yaw'));
  assert.ok(turned >= 20, `turned to ${turned}°`);
  await waitReady(page);
  await page.click('#undo');
  assert.equal(await page.inputValue('#yaw'), '0');
  assert.equal(await page.locator('#undo').isDisabled(), true, 'one undo takes the whole drag back');
  await waitReady(page);

  await page.locator('#yaw').focus();
  for (let k = 0; k < 6; k++) await page.keyboard.press('ArrowRight');
  assert.equal(await page.inputValue('#yaw'), '30');
  await waitReady(page);
  await page.click('#undo');
  assert.equal(await page.inputValue('#yaw'), '0');
  assert.equal(await page.locator('#undo').isDisabled(), true, 'one undo takes the six steps back');
  await waitReady(page);
  assert.deepEqual(errors, []);
  await page.close();
});

test('a new model starts from the default placement and says so; card size and paper stay', async () => {
  const { page, errors } = await openApp(app);
  await page.selectOption('#card-size', 'small');
  await waitReady(page);
  await page.selectOption('#paper', 'cardstock-300');
  await waitReady(page);
  await page.locator('#yaw').fill('45');
  await waitReady(page);
  await page.setInputFiles('#file-input', path.join(models, 'house.glb'));
  await page.waitForFunction(() => document.getElementById('model-name').textContent === 'house.glb');
  assert.equal(await page.inputValue('#yaw'), '0');
  assert.match(await page.locator('#placement-notice').textContent(), /turned back to 0°/);
  await waitReady(page);
  assert.equal(await page.inputValue('#card-size'), 'small');
  assert.equal(await page.inputValue('#paper'), 'cardstock-300');
  assert.match(await page.locator('#card-name').textContent(), /house\.glb/);
  await page.click('#undo');  // the reset is one undo step: the turn comes back for the new model
  assert.equal(await page.inputValue('#yaw'), '45');
  await waitReady(page);
  assert.deepEqual(errors, []);
  await page.close();
});

test('the views turn to 45°, the Fold button pauses, the canvases orbit by keyboard, the template zooms', async () => {
  const { page, errors } = await openApp(app);
  await page.waitForTimeout(300);
  const shots = async () => [await page.locator('#view').screenshot(), await page.locator('#card-view').screenshot()];
  const first = await shots();
  await page.click('#view-45');
  await page.waitForTimeout(300);
  const at45 = await shots();
  assert.equal(await page.getAttribute('#view-45', 'aria-pressed'), 'true');
  assert.notDeepEqual(at45[0], first[0], 'the model view moved');
  assert.notDeepEqual(at45[1], first[1], 'the card view moved');

  await page.click('#play');
  assert.match(await page.locator('#play').textContent(), /Pause/);
  await page.click('#play');
  assert.match(await page.locator('#play').textContent(), /Fold/);

  await page.locator('#card-view').focus();
  const beforeKeys = await page.locator('#card-view').screenshot();
  await page.keyboard.press('ArrowLeft');
  await page.keyboard.press('ArrowLeft');
  await page.waitForTimeout(300);
  assert.notDeepEqual(await page.locator('#card-view').screenshot(), beforeKeys, 'the arrow keys orbit');

  assert.equal(await page.locator('#template').isVisible(), true);
  await page.click('#template-open');
  await page.waitForFunction(() => document.getElementById('template-dialog').open);
  const width = () => page.evaluate(() => document.getElementById('template-large').getBoundingClientRect().width);
  const fitted = await width();
  // The bunny's card picked for it is upright (A4 folded along its short side): its template
  // fills the dialog's height.
  const height = await page.evaluate(() => document.getElementById('template-large').getBoundingClientRect().height);
  assert.ok(Math.max(fitted, height) > 600, `the large template is ${fitted} x ${height} px`);
  await page.click('#zoom-in');
  await page.keyboard.press('+');
  assert.ok(await width() > fitted * 1.5, 'zoomed in');
  await page.keyboard.press('Escape');
  assert.equal(await page.evaluate(() => document.getElementById('template-dialog').open), false);
  assert.deepEqual(errors, []);
  await page.close();
});
