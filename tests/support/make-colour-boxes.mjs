// Makes the colour test boxes in tests/data/models/colour: a box 100 mm wide (x -0.05..0.05 m),
// 60 mm high, 60 mm deep, standing on y = 0, whose left half (x < 0) is red and right half blue:
//   box-vertex-colours.gltf  two half boxes in one primitive, COLOR_0 red or blue per vertex
//   box-texture.gltf         one box, u = (x + 0.05) / 0.1, a 2 x 1 PNG (red, blue) with a
//                            NEAREST / CLAMP_TO_EDGE sampler, so the colour turns at x = 0
// glTF JSON with data-URI buffers, so each is one readable file.
// Run: node tests/support/make-colour-boxes.mjs
import { writeFileSync } from 'node:fs';
import { encodePng } from './png.mjs';

const out = new URL('../data/models/colour/', import.meta.url);

// The 6 faces of an axis-aligned box as 24 vertices (4 per face, outward counter-clockwise).
function box(x0, x1, y0, y1, z0, z1) {
  const faces = [
    [[x0, y0, z1], [x1, y0, z1], [x1, y1, z1], [x0, y1, z1]],  // +z front
    [[x1, y0, z0], [x0, y0, z0], [x0, y1, z0], [x1, y1, z0]],  // -z back
    [[x1, y0, z1], [x1, y0, z0], [x1, y1, z0], [x1, y1, z1]],  // +x
    [[x0, y0, z0], [x0, y0, z1], [x0, y1, z1], [x0, y1, z0]],  // -x
    [[x0, y1, z1], [x1, y1, z1], [x1, y1, z0], [x0, y1, z0]],  // +y top
    [[x0, y0, z0], [x1, y0, z0], [x1, y0, z1], [x0, y0, z1]],  // -y bottom
  ];
  const positions = faces.flat();
  const indices = faces.flatMap((_, f) => [0, 1, 2, 0, 2, 3].map((k) => 4 * f + k));
  return { positions, indices };
}

function gltfFile({ positions, indices, colours, texcoords, image }) {
  const parts = [], views = [], accessors = [];
  let length = 0;
  const add = (array, target, type, count, extra = {}) => {
    const bytes = Buffer.from(array.buffer);
    views.push({ buffer: 0, byteOffset: length, byteLength: bytes.length, target });
    parts.push(bytes);
    length += bytes.length;
    accessors.push({ bufferView: views.length - 1, componentType: array instanceof Uint16Array ? 5123 : 5126, count, type, ...extra });
    return accessors.length - 1;
  };
  const flat = new Float32Array(positions.flat());
  const lo = [0, 1, 2].map((a) => Math.min(...positions.map((p) => p[a])));
  const hi = [0, 1, 2].map((a) => Math.max(...positions.map((p) => p[a])));
  const attributes = { POSITION: add(flat, 34962, 'VEC3', positions.length, { min: lo, max: hi }) };
  if (colours) attributes.COLOR_0 = add(new Float32Array(colours.flat()), 34962, 'VEC4', colours.length);
  if (texcoords) attributes.TEXCOORD_0 = add(new Float32Array(texcoords.flat()), 34962, 'VEC2', texcoords.length);
  const index = add(new Uint16Array(indices), 34963, 'SCALAR', indices.length);
  const material = { name: 'box', pbrMetallicRoughness: { metallicFactor: 0, roughnessFactor: 1 } };
  const gltf = {
    asset: { version: '2.0', generator: 'popcard tests/support/make-colour-boxes.mjs' },
    scene: 0, scenes: [{ nodes: [0] }], nodes: [{ mesh: 0 }],
    meshes: [{ primitives: [{ attributes, indices: index, material: 0 }] }],
    materials: [material],
    accessors, bufferViews: views,
    buffers: [{ byteLength: length, uri: `data:application/octet-stream;base64,${Buffer.concat(parts).toString('base64')}` }],
  };
  if (image) {
    material.pbrMetallicRoughness.baseColorTexture = { index: 0 };
    gltf.images = [{ uri: `data:image/png;base64,${image.toString('base64')}` }];
    gltf.samplers = [{ magFilter: 9728, minFilter: 9728, wrapS: 33071, wrapT: 33071 }];
    gltf.textures = [{ source: 0, sampler: 0 }];
  }
  return JSON.stringify(gltf, null, 1) + '\n';
}

const red = [1, 0, 0, 1], blue = [0, 0, 1, 1];
const left = box(-0.05, 0, 0, 0.06, -0.03, 0.03), right = box(0, 0.05, 0, 0.06, -0.03, 0.03);
writeFileSync(new URL('box-vertex-colours.gltf', out), gltfFile({
  positions: [...left.positions, ...right.positions],
  indices: [...left.indices, ...right.indices.map((i) => i + left.positions.length)],
  colours: [...left.positions.map(() => red), ...right.positions.map(() => blue)],
}));

const whole = box(-0.05, 0.05, 0, 0.06, -0.03, 0.03);
writeFileSync(new URL('box-texture.gltf', out), gltfFile({
  ...whole,
  texcoords: whole.positions.map(([x]) => [(x + 0.05) / 0.1, 0.5]),
  image: encodePng({ width: 2, height: 1, rgb: new Uint8Array([255, 0, 0, 0, 0, 255]) }),
}));
