// The page's speed in headless Chromium: navigation to the first designed sample card, an
// option change (the model's yaw) to the re-designed card, and the frame rate of the card view
// at rest and while the fold animation plays. Headless Chromium renders WebGL with SwiftShader
// on the CPU, so the frame rates are a floor, far below a real GPU's.
//   node scripts/bench-browser.mjs [--runs N]   (serves web/dist, or POPCARD_DIST_DIR)
import fs from 'node:fs';
import path from 'node:path';
import { launchBrowser, outputDir, repoRoot, startServer } from '../tests/browser/browser.mjs';

const runsFlag = process.argv.indexOf('--runs');
const runs = runsFlag > 0 ? Number(process.argv[runsFlag + 1]) : 3;
if (!Number.isInteger(runs) || runs < 1) {
  console.error('usage: node scripts/bench-browser.mjs [--runs N]  (N a positive integer)');
  process.exit(2);
}
const dist = process.env.POPCARD_DIST_DIR ?? path.join(repoRoot, 'web', 'dist');
if (!fs.existsSync(path.join(dist, 'index.html'))) {
  console.error(`bench-browser: ${dist}/index.html not found; build the page first (node web/build.mjs)`);
  process.exit(2);
}
const ANIMATION_MS = 4000;   // inside the play button's 6 s animation
const REST_MS = 2000;
const STATUS_TIMEOUT_MS = 120000;

// Stamps the moment body[data-status] turns 'ready' (performance.now(), from navigation start),
// so the time does not include the polling of the bench itself.
function recordReadyTimes() {
  window.benchReadyTimes = [];
  new MutationObserver(() => {
    if (document.body?.dataset.status === 'ready') window.benchReadyTimes.push(performance.now());
  }).observe(document, { subtree: true, attributes: true, attributeFilter: ['data-status'] });
}

// Main-thread time per frame, from the DevTools counters: what the page itself costs a frame,
// as distinct from the frame rate the (software) compositor allows.
async function mainThreadMs(cdp) {
  const { metrics } = await cdp.send('Performance.getMetrics');
  const value = (name) => metrics.find((metric) => metric.name === name).value * 1000;
  return { script: value('ScriptDuration'), task: value('TaskDuration') };
}

/** rAF timestamps over `durationMs`: {fps, medianMs, p95Ms, scriptMs, taskMs} (the last two per frame). */
async function frameTimes(page, cdp, durationMs) {
  const before = await mainThreadMs(cdp);
  const frames = await page.evaluate((duration) => new Promise((resolve) => {
    const stamps = [];
    const step = (now) => {
      stamps.push(now);
      if (now - stamps[0] < duration) requestAnimationFrame(step);
      else {
        const gaps = stamps.slice(1).map((t, i) => t - stamps[i]).sort((a, b) => a - b);
        resolve({
          fps: (gaps.length * 1000) / (stamps.at(-1) - stamps[0]),
          medianMs: gaps[Math.floor(gaps.length / 2)],
          p95Ms: gaps[Math.min(gaps.length - 1, Math.floor(gaps.length * 0.95))],
          count: gaps.length,
        });
      }
    };
    requestAnimationFrame(step);
  }), durationMs);
  const after = await mainThreadMs(cdp);
  return { ...frames, scriptMs: (after.script - before.script) / frames.count, taskMs: (after.task - before.task) / frames.count };
}

const median = (values) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];
const spread = (values) => `${median(values).toFixed(0)} ms [${Math.min(...values).toFixed(0)}..${Math.max(...values).toFixed(0)}]`;
const server = await startServer(dist);
const browser = await launchBrowser();
const rows = [];
let renderer = 'unknown';
try {
  const navigations = [];
  for (let run = 0; run < runs; run++) {
    const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });  // a cold cache each time
    const page = await context.newPage();
    await page.addInitScript(recordReadyTimes);
    await page.goto(server.url);
    await page.waitForFunction(() => window.benchReadyTimes.length > 0, null, { timeout: STATUS_TIMEOUT_MS });
    navigations.push(await page.evaluate(() => window.benchReadyTimes[0]));
    await context.close();
  }
  rows.push(['navigation to the designed sample card (bunny)', spread(navigations)]);

  const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  const page = await context.newPage();
  await page.addInitScript(recordReadyTimes);
  await page.goto(server.url);
  await page.waitForFunction(() => window.benchReadyTimes.length > 0, null, { timeout: STATUS_TIMEOUT_MS });
  renderer = await page.evaluate(() => {
    const gl = document.createElement('canvas').getContext('webgl2');
    const info = gl?.getExtension('WEBGL_debug_renderer_info');
    return info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : (gl?.getParameter(gl.RENDERER) ?? 'no WebGL');
  });
  const changes = [];
  for (let run = 0; run < runs; run++) {
    const yaw = String(30 * (run + 1));
    changes.push(await page.evaluate(({ yaw, timeout }) => new Promise((resolve, reject) => {
      const input = document.getElementById('yaw');
      const before = window.benchReadyTimes.length;
      const start = performance.now();
      const timer = setTimeout(() => reject(new Error(`no new design within ${timeout} ms after yaw ${yaw}`)), timeout);
      new MutationObserver((_, observer) => {
        if (window.benchReadyTimes.length > before) {
          clearTimeout(timer);
          observer.disconnect();
          resolve(window.benchReadyTimes[before] - start);
        }
      }).observe(document.body, { attributes: true, attributeFilter: ['data-status'] });
      input.value = yaw;
      input.dispatchEvent(new Event('input', { bubbles: true }));
      input.dispatchEvent(new Event('change', { bubbles: true }));
    }), { yaw, timeout: STATUS_TIMEOUT_MS }));
  }
  rows.push(['yaw change to the re-designed card (bunny)', spread(changes)]);

  const cdp = await context.newCDPSession(page);
  await cdp.send('Performance.enable');
  const rest = await frameTimes(page, cdp, REST_MS);
  await page.click('#play');
  const folding = await frameTimes(page, cdp, ANIMATION_MS);
  for (const [label, frames] of [['card view at rest (bunny)', rest], ['card view, fold animation playing (bunny)', folding]]) {
    rows.push([`${label}: frame rate`, `${frames.fps.toFixed(1)} fps`]);
    rows.push([`${label}: median / p95 frame`, `${frames.medianMs.toFixed(1)} / ${frames.p95Ms.toFixed(1)} ms`]);
    rows.push([`${label}: main thread (script) per frame`, `${frames.taskMs.toFixed(1)} (${frames.scriptMs.toFixed(1)}) ms`]);
  }
  await context.close();
} finally {
  await browser.close();
  server.stop();
}

const lines = [`Browser (headless Chromium, WebGL: ${renderer}; ${runs} runs, median [min..max])`];
lines.push(`${'measure'.padEnd(58)} ${'value'.padStart(22)}`);
for (const [label, value] of rows) lines.push(`${label.padEnd(58)} ${value.padStart(22)}`);
fs.mkdirSync(outputDir, { recursive: true });
fs.writeFileSync(path.join(outputDir, 'bench-browser.txt'), `${lines.join('\n')}\n`);
console.log(lines.join('\n'));
