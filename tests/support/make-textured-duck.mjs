// Makes tests/data/models/assimp/duck-textured.glb: the assimp duck (duck.glb, converted from
// Collada/duck.dae) with its own texture, Collada/duckCM.tga, embedded as a PNG. assimp's
// converter leaves the texture as an external TGA, which glTF 2.0 does not allow and the engine
// does not decode. Run: node tests/support/make-textured-duck.mjs [ASSIMP_MODELS_DIR]
import { readFileSync, writeFileSync } from 'node:fs';
import { encodePng } from './png.mjs';

const here = new URL('../data/models/assimp/', import.meta.url);
const models = process.argv[2] ?? '/usr/share/assimp/models';

// Uncompressed true-colour TGA (image type 2, 24 or 32 bits) to RGB rows, top row first.
function readTga(bytes) {
  const idLength = bytes[0], type = bytes[2], width = bytes.readUInt16LE(12), height = bytes.readUInt16LE(14);
  const bits = bytes[16], topFirst = (bytes[17] & 0x20) !== 0;
  if (type !== 2 || (bits !== 24 && bits !== 32)) throw new Error(`TGA type ${type}/${bits} bits is not handled`);
  const step = bits / 8, rgb = Buffer.alloc(width * height * 3);
  for (let y = 0; y < height; y++) {
    const row = topFirst ? y : height - 1 - y;
    for (let x = 0; x < width; x++) {
      const s = 18 + idLength + (row * width + x) * step, d = (y * width + x) * 3;
      rgb[d] = bytes[s + 2], rgb[d + 1] = bytes[s + 1], rgb[d + 2] = bytes[s];
    }
  }
  return { width, height, rgb };
}

const glb = readFileSync(new URL('duck.glb', here));
const jsonLength = glb.readUInt32LE(12);
const gltf = JSON.parse(glb.subarray(20, 20 + jsonLength).toString('utf8'));
const binStart = 20 + jsonLength + 8;
let bin = glb.subarray(binStart, binStart + glb.readUInt32LE(20 + jsonLength));
const image = encodePng(readTga(readFileSync(`${models}/Collada/duckCM.tga`)));
const offset = bin.length;
bin = Buffer.concat([bin, image, Buffer.alloc((4 - (image.length % 4)) % 4)]);
gltf.bufferViews.push({ buffer: 0, byteOffset: offset, byteLength: image.length });
gltf.images = [{ name: 'duckCM', bufferView: gltf.bufferViews.length - 1, mimeType: 'image/png' }];
gltf.buffers[0].byteLength = bin.length;
// The spec-gloss extension assimp adds is not needed: the metal-rough material names the texture.
for (const material of gltf.materials) delete material.extensions;
gltf.extensionsUsed = gltf.extensionsUsed.filter((name) => name !== 'KHR_materials_pbrSpecularGlossiness');
let text = Buffer.from(JSON.stringify(gltf), 'utf8');
text = Buffer.concat([text, Buffer.alloc((4 - (text.length % 4)) % 4, 0x20)]);
const head = Buffer.alloc(12), jsonHead = Buffer.alloc(8), binHead = Buffer.alloc(8);
head.write('glTF', 0, 'ascii'), head.writeUInt32LE(2, 4), head.writeUInt32LE(12 + 8 + text.length + 8 + bin.length, 8);
jsonHead.writeUInt32LE(text.length, 0), jsonHead.write('JSON', 4, 'ascii');
binHead.writeUInt32LE(bin.length, 0), binHead.write('BIN\0', 4, 'ascii');
writeFileSync(new URL('duck-textured.glb', here), Buffer.concat([head, jsonHead, text, binHead, bin]));
