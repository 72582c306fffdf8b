// Shared by the browser tests: serve web/dist on a free port and drive Debian's Chromium with
// playwright-core (installed in web/node_modules; never downloads a browser).
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import { createRequire } from 'node:module';
import net from 'node:net';
import { after, before } from 'node:test';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

export const repoRoot = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
export const outputDir = path.join(repoRoot, 'test-output');
const requireFromWeb = createRequire(path.join(repoRoot, 'web', 'package.json'));
const { chromium } = requireFromWeb('playwright-core');

async function freePort() {
  return new Promise((resolve, reject) => {
    const probe = net.createServer();
    probe.once('error', reject);
    probe.listen(0, '127.0.0.1', () => {
      const { port } = probe.address();
      probe.close(() => resolve(port));
    });
  });
}

/** Starts scripts/serve.mjs on a free port (web/dist, or POPCARD_DIST_DIR); resolves to {url, stop()}. */
export async function startServer(dir = process.env.POPCARD_DIST_DIR ?? path.join(repoRoot, 'web', 'dist')) {
  const port = await freePort();
  const child = spawn(process.execPath, [path.join(repoRoot, 'scripts', 'serve.mjs'), dir], {
    env: { ...process.env, PORT: String(port) },
    stdio: ['ignore', 'pipe', 'inherit'],
  });
  await new Promise((resolve, reject) => {
    child.once('exit', (code) => reject(new Error(`server exited with ${code}`)));
    child.stdout.on('data', (chunk) => {
      if (String(chunk).includes('served at')) resolve();
    });
  });
  return { url: `http://localhost:${port}/`, stop: () => child.kill() };
}

export async function launchBrowser() {
  return chromium.launch({
    executablePath: process.env.POPCARD_CHROMIUM ?? '/usr/bin/chromium',
    args: ['--headless', '--no-sandbox', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-quic'],
  });
}

/** Opens a page that records console errors and uncaught exceptions into `errors`. */
export async function openPage(browser, url, viewport = { width: 1280, height: 800 }) {
  const page = await browser.newPage({ viewport });
  const errors = [];
  page.on('console', (message) => {
    if (message.type() === 'error') errors.push(message.text());
  });
  page.on('pageerror', (error) => errors.push(String(error)));
  await page.goto(url);
  return { page, errors };
}

/** Resolves once the page has designed its card and analysed its strength. */
export async function waitReady(page) {
  await page.waitForFunction(() => document.body.dataset.status === 'ready' && document.body.dataset.strength === 'ready',
    null, { timeout: 90000 });
}

/** Opens the served app (withServedApp's) at `viewport` and waits for its first card: {page, errors}. */
export async function openApp(app, viewport) {
  const opened = await openPage(app.browser, app.server.url, viewport);
  await waitReady(opened.page);
  return opened;
}

/** The value of the design report's row `term` (the page's #report list), or null. */
export function reportRow(page, term) {
  return page.evaluate((wanted) => {
    for (const dt of document.querySelectorAll('#report dt')) if (dt.textContent === wanted) return dt.nextElementSibling.textContent;
    return null;
  }, term);
}

/** Share of canvas pixels that differ from the given background colour (RGB, 0..255). */
export async function nonBackgroundShare(page, selector, background) {
  const png = await page.locator(selector).screenshot();
  return page.evaluate(async ({ bytes, bg }) => {
    const blob = new Blob([new Uint8Array(bytes)], { type: 'image/png' });
    const bitmap = await createImageBitmap(blob);
    const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
    const context = canvas.getContext('2d');
    context.drawImage(bitmap, 0, 0);
    const { data } = context.getImageData(0, 0, bitmap.width, bitmap.height);
    let differing = 0;
    for (let i = 0; i < data.length; i += 4) {
      const d = Math.abs(data[i] - bg[0]) + Math.abs(data[i + 1] - bg[1]) + Math.abs(data[i + 2] - bg[2]);
      if (d > 24) differing++;
    }
    return differing / (data.length / 4);
  }, { bytes: [...png], bg: background });
}

/** Registers before/after hooks that serve the app and launch Chromium for one test file. */
export function withServedApp() {
  const context = { server: null, browser: null };
  before(async () => {
    fs.mkdirSync(outputDir, { recursive: true });
    context.server = await startServer();
    context.browser = await launchBrowser();
  });
  after(async () => {
    await context.browser?.close();
    context.server?.stop();
  });
  return context;
}
