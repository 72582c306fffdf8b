// Popcard on other sites: /embed.html in an iframe of a host page on another origin, driven by
// the postMessage protocol, and the <popcard-designer> element on the example page. The host
// pages are served by small servers on their own ports, so every origin check is real.
import { after, test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { nonBackgroundShare, openPage, outputDir, repoRoot, withServedApp } from './browser.mjs';

const cli = process.env.POPCARD_CLI ?? path.join(repoRoot, 'build', 'bin', 'popcard');
const bunnyBytes = fs.readFileSync(path.join(repoRoot, 'tests', 'data', 'models', 'bunny.glb'));
const CARD_BACKGROUND = [0xee, 0xe9, 0xdf];  // the card view's background colour
const SILENCE_MS = 3000;
const app = withServedApp();

// Records every message the host window receives, from before the frame loads.
const HOST_SCRIPT = `window.popcardMessages = [];
window.addEventListener('message', (event) => window.popcardMessages.push({ origin: event.origin, data: event.data }));`;

/**
 * A host site on a port of its own. Its page frames the URL `embedUrlFor(ownOrigin)` returns,
 * under a strict policy of its own (no inline script, no wasm: the frame brings its own);
 * /host.js records messages and /bunny.glb is the model.
 */
async function startHost(embedUrlFor) {
  let origin;
  const server = http.createServer((request, response) => {
    const embedUrl = embedUrlFor(origin);
    const files = {
      '/': ['text/html', `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>host</title>
<link rel="icon" href="data:,"><script src="/host.js"></script></head>
<body><iframe id="popcard" src="${embedUrl}" width="640" height="480" title="Popcard"></iframe></body></html>`],
      '/host.js': ['text/javascript', HOST_SCRIPT],
      '/bunny.glb': ['model/gltf-binary', bunnyBytes],
    };
    const file = files[new URL(request.url, 'http://localhost').pathname];
    if (!file) return response.writeHead(404).end();
    const csp = `default-src 'none'; script-src 'self'; connect-src 'self'; img-src data:; frame-src ${new URL(embedUrl).origin}`;
    response.writeHead(200, { 'Content-Type': file[0], 'Content-Security-Policy': csp }).end(file[1]);
  });
  await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
  origin = `http://localhost:${server.address().port}`;
  return { url: `${origin}/`, origin, close: () => server.close() };
}

// Started by the first test that needs them: node 20 does not wait for withServedApp's
// before hook to finish before it runs another root-level one.
let appOrigin, host, stranger;
async function startHosts() {
  if (host) return;
  appOrigin = new URL(app.server.url).origin;
  host = await startHost((own) => `${appOrigin}/embed.html?allow=${encodeURIComponent(own)}`);
  // A third origin, not in the frame's allow-list.
  stranger = await startHost(() => `${appOrigin}/embed.html?allow=${encodeURIComponent(host.origin)}`);
}
after(() => {
  host?.close();
  stranger?.close();
});

/**
 * The `nth` message the page has received whose data has every field of `match` (an array
 * value means any of its items), once it has arrived.
 */
async function waitForMessage(page, match, nth = 0, timeout = 60000) {
  const handle = await page.waitForFunction(({ match, nth }) => {
    const fits = (data) => Object.entries(match).every(([key, value]) =>
      (Array.isArray(value) ? value.includes(data?.[key]) : data?.[key] === value));
    // A page just opened may not have run /host.js yet: nothing has arrived then.
    return (window.popcardMessages ?? []).filter((message) => fits(message.data))[nth];
  }, { match, nth }, { timeout });
  return handle.jsonValue();
}

async function openHost() {
  await startHosts();
  const opened = await openPage(app.browser, host.url);
  const ready = await waitForMessage(opened.page, { type: 'popcard:ready' });
  return { ...opened, ready };
}

/** Posts a message to the frame from the host page; `model` 'bunny' fetches the bunny's bytes. */
function postToFrame(page, message, targetOrigin = appOrigin) {
  return page.evaluate(async ({ message, targetOrigin }) => {
    const transfer = [];
    if (message.model === 'bunny') {
      message.model = await (await fetch('/bunny.glb')).arrayBuffer();
      transfer.push(message.model);
    } else if (message.model === 'garbage') {
      message.model = new TextEncoder().encode('this is not a model').buffer;
    }
    document.getElementById('popcard').contentWindow.postMessage(message, targetOrigin, transfer);
  }, { message, targetOrigin });
}

test('a host on another origin designs the bunny through postMessage', async () => {
  const { page, errors, ready } = await openHost();
  assert.equal(ready.origin, appOrigin);
  assert.equal(ready.data.version, 1);
  await postToFrame(page, { type: 'popcard:design', id: 'bunny-1', model: 'bunny', name: 'bunny.glb' });
  const result = await waitForMessage(page, { type: 'popcard:result', id: 'bunny-1' });
  assert.equal(result.origin, appOrigin);
  const { report, fold, svg, plan } = result.data;
  assert.equal(report.foldable, true);
  assert.equal(report.stable, true);
  assert.ok(plan.patchCount > 3, `${plan.patchCount} patches`);
  const parsedFold = JSON.parse(fold);
  assert.equal(parsedFold.file_spec, 1.2);
  assert.ok(parsedFold.vertices_coords.length > 10 && parsedFold.edges_assignment.includes('M'));
  const foldFile = path.join(outputDir, 'embed-bunny.fold');
  fs.writeFileSync(foldFile, fold);
  assert.match(execFileSync(cli, ['check', foldFile], { encoding: 'utf8' }), /foldable/i);
  const svgCheck = await page.evaluate((text) => {
    const doc = new DOMParser().parseFromString(text, 'image/svg+xml');
    const root = doc.documentElement;
    return { root: root.localName, error: doc.querySelector('parsererror') !== null, width: root.getAttribute('width'), paths: doc.querySelectorAll('path, line, polyline').length };
  }, svg);
  assert.deepEqual([svgCheck.root, svgCheck.error], ['svg', false]);
  assert.match(svgCheck.width, /mm$/, 'the print SVG is sized in millimetres');
  assert.ok(svgCheck.paths > 10, `${svgCheck.paths} drawn elements`);
  const progress = await page.evaluate(() => window.popcardMessages.filter((m) => m.data.type === 'popcard:progress').map((m) => m.data));
  const stages = [...new Set(progress.map((update) => update.stage))];
  assert.ok(stages.length > 2 && stages.at(-1) === 'export', `the engine's stages, then the exports: ${stages}`);
  for (const update of progress) {
    assert.equal(update.id, 'bunny-1');
    assert.ok(typeof update.stage === 'string' && update.fraction >= 0 && update.fraction <= 1, JSON.stringify(update));
  }
  await page.waitForTimeout(300);
  const share = await nonBackgroundShare(page, '#popcard', CARD_BACKGROUND);
  assert.ok(share > 0.02, `the frame shows the card: ${(share * 100).toFixed(2)} % of it differs from the background`);
  await page.screenshot({ path: path.join(outputDir, 'embed-host.png') });
  assert.deepEqual(errors, []);
  await page.close();
});

test('malformed messages get a popcard:error naming the field, and the frame keeps working', async () => {
  const { page, errors } = await openHost();
  const cases = [
    [{ type: 'popcard:design', id: 1, model: 'not bytes' }, 'InvalidArgument', /model must be an ArrayBuffer/],
    [{ type: 'popcard:paint', id: 2 }, 'InvalidArgument', /type must be 'popcard:design'/],
    [{ type: 'popcard:design', id: 3, model: 'bunny', options: { placement: { yawDeg: 'left' } } }, 'InvalidArgument', /options\.placement\.yawDeg must be a finite number/],
    [{ type: 'popcard:design', id: 4, model: 'bunny', options: { card: 'postcard' } }, 'InvalidArgument', /options\.card: unknown card preset "postcard"; known: a4, a4-short, a5/],
    [{ type: 'popcard:design', id: 5, model: 'bunny', options: { maps: { pitchMm: -1 } } }, 'InvalidArgument', /pitchMm/],
    [{ type: 'popcard:design', id: 6, model: 'garbage', name: 'broken.glb' }, 'BadMagic', /./],
    [{ type: 'popcard:design', id: 7, model: 'bunny', name: 42 }, 'InvalidArgument', /name must be a string/],
    [{ type: 'popcard:design', id: 8, model: 'bunny', options: { design: { vFolds: 'sometimes' } } }, 'InvalidArgument', /options\.design\.vFolds must be 'off' or 'auto'/],
    [{ type: 'popcard:design', id: 9, model: 'bunny', options: { design: { vFoldz: 'auto' } } }, 'InvalidArgument', /options\.design\.vFoldz is not an option/],
  ];
  for (const [message, code, pattern] of cases) {
    await postToFrame(page, message);
    const reply = await waitForMessage(page, { id: message.id, type: ['popcard:error', 'popcard:result'] });
    assert.equal(reply.data.type, 'popcard:error', JSON.stringify(message));
    assert.equal(reply.data.code, code, reply.data.message);
    assert.match(reply.data.message, pattern);
  }
  await postToFrame(page, { type: 'popcard:design', model: 'bunny' });
  const missingId = await waitForMessage(page, { type: 'popcard:error', id: null });
  assert.match(missingId.data.message, /id must be a string or a finite number/);
  await postToFrame(page, 'popcard:design');
  const notAnObject = await waitForMessage(page, { type: 'popcard:error', id: null }, 1);
  assert.match(notAnObject.data.message, /the message must be an object with a type field/);
  await postToFrame(page, { type: 'popcard:design', id: 'small', model: 'bunny', name: 'bunny.glb', options: { card: 'small', placement: { yawDeg: 30 }, design: { vFolds: 'auto' } } });
  const small = await waitForMessage(page, { type: 'popcard:result', id: 'small' });
  assert.equal(small.data.plan.widthMm, 150);
  assert.equal(small.data.report.foldable && small.data.report.stable, true);
  assert.deepEqual(errors, []);
  await page.close();
});

test('a page on an origin outside the allow-list gets no reply', async () => {
  await startHosts();
  const context = await app.browser.newContext();
  const errors = [];
  context.on('page', (opened) => {
    opened.on('console', (message) => { if (message.type() === 'error') errors.push(message.text()); });
    opened.on('pageerror', (error) => errors.push(String(error)));
  });
  const page = await context.newPage();
  await page.goto(`${stranger.origin}/host.js`);  // any page of the stranger's origin
  // The stranger opens the real host, whose frame is live, and writes to that frame directly.
  const [popup] = await Promise.all([
    context.waitForEvent('page'),
    page.evaluate((url) => { window.strangerReplies = []; window.addEventListener('message', (event) => window.strangerReplies.push(event.data)); window.hostWindow = window.open(url); }, host.url),
  ]);
  await waitForMessage(popup, { type: 'popcard:ready' });
  await page.evaluate(() => {
    const frame = window.hostWindow.frames[0];
    frame.postMessage({ type: 'popcard:design', id: 'stranger', model: new Uint8Array([1, 2, 3]).buffer }, '*');
    frame.postMessage({ type: 'popcard:paint', id: 'stranger-bad' }, '*');
  });
  // The same malformed message from the allowed host is answered at once: the frame is listening.
  await postToFrame(popup, { type: 'popcard:paint', id: 'host-bad' });
  await waitForMessage(popup, { type: 'popcard:error', id: 'host-bad' });
  await page.waitForTimeout(SILENCE_MS);
  assert.deepEqual(await page.evaluate(() => window.strangerReplies), []);
  const hostSaw = await popup.evaluate(() => window.popcardMessages.map((m) => m.data.id).filter(Boolean));
  assert.deepEqual(hostSaw, ['host-bad'], 'nothing about the stranger\'s messages reached the host either');
  assert.deepEqual(errors, []);
  await context.close();
});

test('embed.html may be framed only by its allowed origins; other pages only by their own', async () => {
  await startHosts();
  const embed = await fetch(`${appOrigin}/embed.html?allow=${encodeURIComponent('https://cards.example,javascript:alert(1),https://shop.example/path')}`);
  const csp = embed.headers.get('content-security-policy');
  assert.match(csp, /script-src 'self' 'wasm-unsafe-eval'/);
  assert.match(csp, /frame-ancestors 'self' https:\/\/cards\.example$/);
  const index = await fetch(app.server.url);
  assert.match(index.headers.get('content-security-policy'), /frame-ancestors 'self'$/);
  const example = await fetch(`${appOrigin}/examples/designer.html`);
  assert.match(example.headers.get('content-security-policy'), /frame-ancestors 'self'$/);
  assert.doesNotMatch(csp, /'unsafe-inline'|'unsafe-eval'/);
});

test('the <popcard-designer> example renders the card and fires design events', async () => {
  await startHosts();
  const page = await app.browser.newPage({ viewport: { width: 1000, height: 900 } });
  const errors = [];
  page.on('console', (message) => { if (message.type() === 'error') errors.push(message.text()); });
  page.on('pageerror', (error) => errors.push(String(error)));
  await page.addInitScript(() => {
    window.designEvents = [];
    window.violations = [];
    document.addEventListener('design', (event) => window.designEvents.push(event.detail), true);
    document.addEventListener('securitypolicyviolation', (event) => window.violations.push(`${event.violatedDirective} ${event.blockedURI}`));
  });
  await page.goto(`${appOrigin}/examples/designer.html`);
  await page.waitForFunction(() => window.designEvents.length === 1, null, { timeout: 60000 });
  const [first] = await page.evaluate(() => window.designEvents);
  assert.equal(first.name, '../samples/bunny.glb');
  assert.equal(first.report.foldable, true);
  assert.equal(first.report.stable, true);
  assert.equal(first.plan.widthMm, 277);
  // The element says what the page and the CLI say: the engine's grade, then its checks.
  const verdict = await page.locator('popcard-designer .verdict').textContent();
  assert.match(verdict, new RegExp(`^. (Looks like|Partly like|Looks little like) the model: likeness ${first.report.grade.score}/100`));
  assert.match(verdict, /Folds flat and stands up by itself/);
  assert.equal(await page.evaluate(() => document.getElementById('designer').status), 'ready');
  await page.waitForTimeout(300);
  const canvas = 'popcard-designer canvas';
  const share = await nonBackgroundShare(page, canvas, CARD_BACKGROUND);
  assert.ok(share > 0.02, `only ${(share * 100).toFixed(2)} % of the card canvas differs from the background`);
  const standing = await page.locator(canvas).screenshot();
  await page.locator('popcard-designer input[type=range]').fill('170');
  await page.waitForTimeout(200);
  assert.equal(await page.locator('popcard-designer output').textContent(), '170°');
  assert.notDeepEqual(await page.locator(canvas).screenshot(), standing, 'the opening slider moves the card');
  await page.screenshot({ path: path.join(outputDir, 'embed-element.png') });

  await page.selectOption('#card', 'small');
  await page.waitForFunction(() => window.designEvents.length === 2, null, { timeout: 60000 });
  assert.equal((await page.evaluate(() => window.designEvents[1])).plan.widthMm, 150);
  await page.selectOption('#model', '../samples/house.glb');
  await page.waitForFunction(() => window.designEvents.length === 3, null, { timeout: 60000 });
  const house = await page.evaluate(() => window.designEvents[2]);
  assert.deepEqual([house.name, house.plan.widthMm, house.report.foldable], ['../samples/house.glb', 150, true]);

  await page.evaluate(() => document.getElementById('designer').setAttribute('card', 'postcard'));
  await page.waitForFunction(() => document.body.dataset.status === 'error');
  assert.match(await page.locator('#log').textContent(), /InvalidArgument.*unknown card preset "postcard"; known: a4, a4-short/);
  await page.evaluate(() => document.getElementById('designer').setAttribute('src', 'missing.glb'));
  await page.waitForFunction(() => /FetchFailed/.test(document.getElementById('log').textContent));
  assert.match(await page.locator('#log').textContent(), /HTTP 404/);
  assert.deepEqual(await page.evaluate(() => window.violations), []);
  // The failed fetch is the only console error: the browser reports every 404 itself.
  assert.deepEqual(errors.filter((text) => !/404 \(Not Found\)/.test(text)), []);
  await page.close();
});

test('the element works from another path of a host under the policy the README gives', async () => {
  await startHosts();
  const dist = process.env.POPCARD_DIST_DIR ?? path.join(repoRoot, 'web', 'dist');
  const types = { '.js': 'text/javascript', '.mjs': 'text/javascript', '.wasm': 'application/wasm', '.html': 'text/html' };
  const files = {
    '/': ['text/html', `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>shop</title>
<link rel="icon" href="data:,"><script type="module" src="/vendor/popcard/popcard-designer.js"></script>
<script src="/host.js"></script></head>
<body><popcard-designer id="card" src="/models/bunny.glb" card="small"></popcard-designer></body></html>`],
    '/host.js': ['text/javascript', `window.designs = [];
document.addEventListener('design', (event) => window.designs.push(event.detail));
document.addEventListener('error', (event) => window.designs.push(event.detail), true);`],
    '/models/bunny.glb': ['model/gltf-binary', bunnyBytes],
  };
  const csp = "default-src 'none'; script-src 'self' 'wasm-unsafe-eval'; worker-src 'self'; connect-src 'self'; img-src data:";
  const server = http.createServer((request, response) => {
    const pathname = new URL(request.url, 'http://localhost').pathname;
    let file = files[pathname];
    if (!file && pathname.startsWith('/vendor/popcard/')) {
      const onDisk = path.join(dist, pathname.slice('/vendor/popcard/'.length));
      if (onDisk.startsWith(dist) && fs.existsSync(onDisk)) file = [types[path.extname(onDisk)] ?? 'application/octet-stream', fs.readFileSync(onDisk)];
    }
    if (!file) return response.writeHead(404).end();
    response.writeHead(200, { 'Content-Type': file[0], 'Content-Security-Policy': csp }).end(file[1]);
  });
  await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
  try {
    const { page, errors } = await openPage(app.browser, `http://localhost:${server.address().port}/`);
    await page.waitForFunction(() => window.designs.length > 0, null, { timeout: 60000 });
    const [detail] = await page.evaluate(() => window.designs);
    assert.equal(detail.report?.foldable, true, JSON.stringify(detail));
    assert.equal(detail.plan.widthMm, 150);
    await page.waitForTimeout(300);
    assert.ok(await nonBackgroundShare(page, 'popcard-designer canvas', CARD_BACKGROUND) > 0.02);
    assert.deepEqual(errors, []);
    await page.close();
  } finally {
    server.close();
  }
});
