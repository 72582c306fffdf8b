// Regenerates the pictures in docs/images from the built app (web/dist, made by scripts/build):
// for the bunny and house samples, the card in 3D opened to 45 and to 90 degrees, and page 1 of
// the PDF template as poppler's pdftoppm prints it. Usage: node scripts/docs-pictures.mjs
// Review the images before committing them: a changed picture is a changed design.
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { launchBrowser, openPage, repoRoot, startServer } from '../tests/browser/browser.mjs';

const imagesDir = path.join(repoRoot, 'docs', 'images');
const ready = () => document.body.dataset.status === 'ready';

const server = await startServer();
const browser = await launchBrowser();
try {
  const { page, errors } = await openPage(browser, server.url);
  await page.waitForFunction(ready, null, { timeout: 60000 });
  for (const sample of ['bunny', 'house']) {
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
    const [download] = await Promise.all([page.waitForEvent('download'),
      page.click('#downloads button[data-format="pdf"]')]);
    const pdf = path.join(fs.mkdtempSync(path.join(os.tmpdir(), 'popcard-pictures-')), `${sample}.pdf`);
    await download.saveAs(pdf);
    const prefix = path.join(imagesDir, `${sample}-pdf-page`);
    execFileSync('pdftoppm', ['-png', '-r', '60', '-f', '1', '-l', '1', '-singlefile', pdf, prefix]);
    console.log(`wrote ${path.relative(repoRoot, prefix)}.png`);
  }
  if (errors.length > 0) throw new Error(`the page reported errors: ${errors.join('; ')}`);
} finally {
  await browser.close();
  server.stop();
}
