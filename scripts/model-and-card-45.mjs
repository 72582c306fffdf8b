// Renders a model and its card side by side, both seen from the 45-degree direction an OA card is
// designed for (orthographic, looking along (0, -1, -1)), into one PNG: the model placed on the
// card as the design report's placement.modelToCardMm puts it, in front of the back and floor,
// and the card's GLB export standing at 90 degrees (its cut-outs show what lies behind the card,
// drawn dark). Used for the before/after pictures of issue 27 in docs/images.
//   node scripts/model-and-card-45.mjs MODEL.glb REPORT.json CARD.glb OUT.png
// with REPORT.json and CARD.glb from `popcard design MODEL.glb --report R.json --gltf C.glb`.
// The card is the default one (277 x 95 + 95 mm); for another, set CARD_MM=width,back,floor.
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { launchBrowser, repoRoot } from '../tests/browser/browser.mjs';

const [modelFile, reportFile, cardFile, out] = process.argv.slice(2);
if (!out) {
  console.error('usage: node scripts/model-and-card-45.mjs MODEL.glb REPORT.json CARD.glb OUT.png');
  process.exit(2);
}
const [widthMm, backMm, floorMm] = (process.env.CARD_MM ?? '277,95,95').split(',').map(Number);
const matrix = JSON.parse(fs.readFileSync(reportFile, 'utf8')).placement.modelToCardMm;

const page = `<!doctype html><html><body style="margin:0">
<script type="importmap">{"imports":{"three":"/three/build/three.module.js","three/addons/":"/three/examples/jsm/"}}</script>
<script type="module">
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
const W = 900, H = 520;
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setSize(2 * W, H);
renderer.setScissorTest(true);
document.body.appendChild(renderer.domElement);
const loader = new GLTFLoader();
const load = (url) => new Promise((resolve, reject) => loader.load(url, resolve, undefined, reject));
const [model, card] = await Promise.all([load('/model.glb'), load('/card.glb')]);
const material = (color) => new THREE.MeshStandardMaterial({ color, side: THREE.DoubleSide, flatShading: true });
// Light from the front, a little from above: V patches (facing the viewer) bright, H ones darker.
function scene(gltf, root, color) {
  const s = new THREE.Scene();
  s.background = new THREE.Color(0x404850);
  s.add(new THREE.AmbientLight(0xffffff, 0.35));
  const light = new THREE.DirectionalLight(0xffffff, 0.9);
  light.position.set(-0.35, 0.3, 1);
  s.add(light);
  gltf.scene.traverse((o) => { if (o.isMesh) o.material = material(color); });
  root.add(gltf.scene);
  s.add(root);
  return s;
}
const placed = new THREE.Group();
placed.matrixAutoUpdate = false;
placed.matrix.fromArray(${JSON.stringify(matrix)});
const modelScene = scene(model, placed, 0xc8a878);
const paper = material(0xf2ede0);
const back = new THREE.Mesh(new THREE.PlaneGeometry(${widthMm}, ${backMm}), paper);
back.position.set(${widthMm / 2}, ${backMm / 2}, -0.01);
const floor = new THREE.Mesh(new THREE.PlaneGeometry(${widthMm}, ${floorMm}), paper);
floor.rotation.x = -Math.PI / 2;
floor.position.set(${widthMm / 2}, -0.01, ${floorMm / 2});
modelScene.add(back, floor);
const inMm = new THREE.Group();
inMm.scale.setScalar(1000);  // the card's GLB is in metres
const cardScene = scene(card, inMm, 0xf2ede0);
// Framed on the model: its centre, and its extent along x and along the view's up direction.
placed.updateMatrixWorld(true);
const box = new THREE.Box3().setFromObject(placed);
const centre = box.getCenter(new THREE.Vector3()), size = box.getSize(new THREE.Vector3());
const u = centre.y - centre.z;
const half = 0.62 * Math.max(size.x * H / W, (size.y + size.z) / Math.SQRT2) + 3;
const camera = new THREE.OrthographicCamera(-half * W / H, half * W / H, half, -half, -2000, 2000);
camera.position.set(centre.x, u + 500, 500);
camera.lookAt(centre.x, u, 0);
for (const [k, s] of [[0, modelScene], [1, cardScene]]) {
  renderer.setViewport(k * W, 0, W, H);
  renderer.setScissor(k * W, 0, W, H);
  renderer.render(s, camera);
}
document.body.dataset.done = '1';
</script></body></html>`;

const files = { '/model.glb': modelFile, '/card.glb': cardFile };
const server = http.createServer((request, response) => {
  const url = request.url.split('?')[0];
  const file = files[url] ?? (url.startsWith('/three/') ? path.join(repoRoot, 'web', 'node_modules', url) : null);
  if (url === '/') {
    response.writeHead(200, { 'content-type': 'text/html' });
    response.end(page);
  } else if (file && fs.existsSync(file)) {
    response.writeHead(200, { 'content-type': file.endsWith('.js') ? 'text/javascript' : 'application/octet-stream' });
    response.end(fs.readFileSync(file));
  } else {
    response.writeHead(404);
    response.end();
  }
});
await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
const browser = await launchBrowser();
try {
  const tab = await browser.newPage({ viewport: { width: 1800, height: 520 } });
  const errors = [];
  tab.on('pageerror', (error) => errors.push(String(error)));
  await tab.goto(`http://127.0.0.1:${server.address().port}/`);
  await tab.waitForFunction(() => document.body.dataset.done === '1', null, { timeout: 60000 });
  if (errors.length > 0) throw new Error(errors.join('; '));
  await tab.screenshot({ path: out });
  console.log(`wrote ${out}`);
} finally {
  await browser.close();
  server.close();
}
