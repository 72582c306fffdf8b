// A static server for web/dist: correct MIME types (.wasm as application/wasm, which streaming
// compilation requires) and the Content-Security-Policy the app is written to run under.
// Usage: node scripts/serve.mjs [DIR] ; PORT (default 8080) and HOST (default 127.0.0.1).
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseAllowList } from '../web/src/embed-origins.js';

const here = path.dirname(fileURLToPath(import.meta.url));
const root = path.resolve(process.argv[2] ?? path.join(here, '..', 'web', 'dist'));
const port = Number(process.env.PORT ?? 8080);
const host = process.env.HOST ?? '127.0.0.1';

const TYPES = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8', '.css': 'text/css; charset=utf-8',
  '.wasm': 'application/wasm', '.json': 'application/json', '.map': 'application/json',
  '.glb': 'model/gltf-binary', '.gltf': 'model/gltf+json', '.png': 'image/png',
  '.svg': 'image/svg+xml', '.pdf': 'application/pdf', '.ts': 'text/plain; charset=utf-8',
};
// Everything same-origin; WebAssembly compilation is the only code generation allowed (the
// wasm build strips Embind's `new Function` wrappers, see wasm/strip_eval.mjs).
const CSP = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; " +
  "worker-src 'self' blob:; img-src 'self' data: blob:; connect-src 'self' data: blob:; " +
  "style-src 'self'; object-src 'none'; base-uri 'self'";

// Only /embed.html may be framed by other sites, and only by the origins its ?allow= names
// (the origins it answers); every other page may be framed by this origin alone.
function frameAncestors(url) {
  if (url.pathname !== '/embed.html') return "frame-ancestors 'self'";
  return ["frame-ancestors 'self'", ...parseAllowList(url.searchParams.get('allow')).listed].join(' ');
}

const server = http.createServer((request, response) => {
  const url = new URL(request.url, 'http://localhost');
  let file = path.normalize(path.join(root, decodeURIComponent(url.pathname)));
  if (!file.startsWith(root)) {
    response.writeHead(403).end('forbidden');
    return;
  }
  if (fs.existsSync(file) && fs.statSync(file).isDirectory()) file = path.join(file, 'index.html');
  fs.readFile(file, (error, data) => {
    if (error) {
      response.writeHead(404, { 'Content-Type': 'text/plain' }).end('not found');
      return;
    }
    response.writeHead(200, {
      'Content-Type': TYPES[path.extname(file)] ?? 'application/octet-stream',
      'Content-Security-Policy': `${CSP}; ${frameAncestors(url)}`,
      'Cache-Control': 'no-cache',
    });
    response.end(data);
  });
});
server.on('error', (error) => {
  console.error(`serve: ${error.message}`);
  process.exit(2);
});
server.listen(port, host, () => console.log(`Popcard is served at http://localhost:${port}/`));
