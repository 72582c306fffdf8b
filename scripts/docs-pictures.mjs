// Regenerates the pictures in docs/images from the built app (web/dist, made by scripts/build):
// for the bunny and house samples, the card in 3D opened to 45 and to 90 degrees, and page 1 of
// the PDF template as poppler's pdftoppm prints it; and the duck with its own texture
// (tests/data/models/assimp/duck-textured.glb), its coloured card standing at 90 degrees seen
// from 45 degrees and from the side, and its coloured PDF page. Usage: node scripts/docs-pictures.mjs [NAME...]
// (bunny, house, duck; default all). Review the images before committing them: a changed
// picture is a changed design.
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { launchBrowser, openPage, repoRoot, startServer } from '../tests/browser/browser.mjs';

const imagesDir = path.join(repoRoot, 'docs', 'images');
const ready = () => document.body.dataset.status === 'ready';
const wanted = process.argv.slice(2);
const wants = (name) => wanted.length === 0 || wanted.includes(name);

async function savePdfPage(page, name, dpi) {
  const [download] = await Promise.all([page.waitForEvent('download'),
    page.click('#downloads button[data-format="pdf"]')]);
  const pdf = path.join(fs.mkdtempSync(path.join(os.tmpdir(), 'popcard-pictures-')), `${name}.pdf`);
  await download.saveAs(pdf);
  const prefix = path.join(imagesDir, `${name}-pdf-page`);
  execFileSync('pdftoppm', ['-png', '-r', String(dpi), '-f', '1', '-l', '1', '-singlefile', pdf, prefix]);
  console.log(`wrote ${path.relative(repoRoot, prefix)}.png`);
}

const server = await startServer();
const browser = await launchBrowser();
try {
  const { page, errors } = await openPage(browser, server.url);
  await page.waitForFunction(ready, null, { timeout: 60000 });
  for (const sample of ['bunny', 'house'].filter(wants)) {
    await page.click(`button[data-sample="${sample}.glb"]`);
    await page.waitForFunction((name) => document.getElementById('model-name').textContent.startsWith(name) &&
      document.body.dataset.status === 'ready', `${sample}.glb`, { timeout: 60000 });
    for (const angle of [45, 90]) {
      await page.locator('#angle').fill(String(angle));
      await page.waitForTimeout(300);  // the card view draws on the next frame
      const file = path.join(imagesDir, `${sample}-card-${angle}.png`);
      fs.writeFileSync(file, await page.locator('#card-view').screenshot());
      console.log(`wrote ${path.relative(repoRoot, file)}`);
    }
    await savePdfPage(page, sample, 60);
  }
  if (wants('duck')) {
    await page.setInputFiles('#file-input', path.join(repoRoot, 'tests', 'data', 'models', 'assimp', 'duck-textured.glb'));
    await page.waitForFunction(() => document.getElementById('model-name').textContent === 'duck-textured.glb' &&
      document.body.dataset.status === 'ready', null, { timeout: 90000 });
    await page.click('#view-45');
    await page.locator('#angle').fill('90');
    await page.waitForTimeout(300);
    const file = path.join(imagesDir, 'duck-colour-card-90.png');
    fs.writeFileSync(file, await page.locator('#card-view').screenshot());
    console.log(`wrote ${path.relative(repoRoot, file)}`);
    // And from the first view's direction, off to the side, where it stands out of the card.
    await page.click('#view-45');
    await page.waitForTimeout(300);
    const side = path.join(imagesDir, 'duck-colour-card-side.png');
    fs.writeFileSync(side, await page.locator('#card-view').screenshot());
    console.log(`wrote ${path.relative(repoRoot, side)}`);
    await savePdfPage(page, 'duck-colour', 80);
  }
  if (errors.length > 0) throw new Error(`the page reported errors: ${errors.join('; ')}`);
} finally {
  await browser.close();
  server.stop();
}
