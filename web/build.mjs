// Builds web/dist: the page bundled with esbuild (three.js from node_modules), the engine worker,
// and the engine files (popcard.js, popcard.wasm, index.mjs) copied from the wasm build.
import { build } from 'esbuild';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
// POPCARD_DIST_DIR builds elsewhere (a private dist for one test run or benchmark).
const dist = path.resolve(process.env.POPCARD_DIST_DIR ?? path.join(here, 'dist'));
const engineDir = process.env.POPCARD_WASM_DIR ?? path.join(here, '..', 'build', 'wasm', 'wasm');

for (const file of ['popcard.js', 'popcard.wasm', 'index.mjs']) {
  if (!fs.existsSync(path.join(engineDir, file))) {
    console.error(`web build: ${file} not found in ${engineDir}; build the wasm module first (scripts/build)`);
    process.exit(2);
  }
}

fs.rmSync(dist, { recursive: true, force: true });
fs.mkdirSync(path.join(dist, 'engine'), { recursive: true });
await build({
  entryPoints: ['main.js', 'engine-worker.js', 'popcard-designer.js', 'embed.js'].map((name) => path.join(here, 'src', name)),
  outdir: dist,
  bundle: true,
  format: 'esm',
  target: 'es2022',
  minify: true,
  sourcemap: true,
  external: ['./engine/*'],
  logLevel: 'warning',
});
for (const file of ['popcard.js', 'popcard.wasm', 'index.mjs', 'index.d.ts'])
  fs.copyFileSync(path.join(engineDir, file), path.join(dist, 'engine', file));
for (const file of ['index.html', 'style.css', 'embed.html']) fs.copyFileSync(path.join(here, file), path.join(dist, file));
for (const dir of ['samples', 'examples']) fs.cpSync(path.join(here, dir), path.join(dist, dir), { recursive: true });
// three.js's Draco decoder, served beside the page for DRACOLoader (model-input.js).
const dracoDir = path.join(here, 'node_modules', 'three', 'examples', 'jsm', 'libs', 'draco');
fs.mkdirSync(path.join(dist, 'draco'));
for (const file of ['draco_decoder.js', 'draco_decoder.wasm', 'draco_wasm_wrapper.js'])
  fs.copyFileSync(path.join(dracoDir, file), path.join(dist, 'draco', file));
console.log(`web build: ${path.relative(process.cwd(), dist) || dist}`);
