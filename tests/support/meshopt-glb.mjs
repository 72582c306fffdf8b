// A test-fixture writer: a GLB whose positions are compressed with EXT_meshopt_compression.
// Debian ships no meshopt (or Draco) encoder, so this writes the published bitstream itself,
// in its simplest legal form, to give the page a real compressed file to decode:
//   - positions (FLOAT VEC3, stride 12) use the vertex codec, version 0, mode ATTRIBUTES: a
//     0xa0 header byte; blocks of up to 256 vertices (8192 / stride, rounded down to 16); per
//     block and per byte of the vertex, the zigzag-coded byte deltas from the previous vertex
//     (the first vertex for block 0), in groups of 16, each group's 2-bit header code 3 (raw 8
//     bits), header codes packed 4 to a byte; then a 32-byte tail: zeros and the first vertex.
//   - indices stay uncompressed in a plain bufferView (the extension allows mixing).
//   - the compressed bufferView points at a data-less fallback buffer, so the extension is
//     required: a reader that cannot decode it must refuse the file.
// Format: github.com/KhronosGroup/glTF/tree/main/extensions/2.0/Vendor/EXT_meshopt_compression
// (the bitstream is defined in meshoptimizer's src/vertexcodec.cpp).

const VERTEX_HEADER_V0 = 0xa0;
const BLOCK_BYTES = 8192;
const BLOCK_MAX_VERTICES = 256;
const GROUP_SIZE = 16;
const TAIL_MIN_BYTES = 32;

function blockVertexCount(stride) {
  return Math.min(Math.floor(BLOCK_BYTES / stride) & ~(GROUP_SIZE - 1), BLOCK_MAX_VERTICES);
}

/** Vertex codec v0 of `count` vertices of `stride` bytes each (stride % 4 === 0). */
export function encodeVertexStream(bytes, count, stride) {
  const out = [VERTEX_HEADER_V0];
  const first = bytes.subarray(0, stride);
  const previous = Uint8Array.from(first);
  const perBlock = blockVertexCount(stride);
  for (let start = 0; start < count; start += perBlock) {
    const inBlock = Math.min(perBlock, count - start);
    const aligned = Math.ceil(inBlock / GROUP_SIZE) * GROUP_SIZE;
    const groups = aligned / GROUP_SIZE;
    for (let k = 0; k < stride; k++) {
      // Every group is stored raw (header code 3); the padding past inBlock is zero.
      for (let h = 0; h < Math.ceil(groups / 4); h++) out.push(0xff);
      for (let i = 0; i < aligned; i++) {
        if (i >= inBlock) { out.push(0); continue; }
        const value = bytes[(start + i) * stride + k];
        const delta = (value - previous[k]) & 0xff;
        previous[k] = value;
        out.push(delta & 0x80 ? ~(delta << 1) & 0xff : (delta << 1) & 0xff);
      }
    }
  }
  const tail = Math.max(stride, TAIL_MIN_BYTES);
  for (let i = 0; i < tail - stride; i++) out.push(0);
  out.push(...first);
  return Uint8Array.from(out);
}

const align4 = (n) => Math.ceil(n / 4) * 4;

/** A GLB of one triangle mesh: positions (Float32Array xyz), indices (Uint32Array). */
export function meshoptGlb(positions, indices) {
  const count = positions.length / 3;
  const vertexBytes = new Uint8Array(positions.buffer, positions.byteOffset, positions.byteLength);
  const compressed = encodeVertexStream(vertexBytes, count, 12);
  const indexOffset = align4(compressed.byteLength);
  const binLength = align4(indexOffset + indices.byteLength);
  const bin = new Uint8Array(binLength);
  bin.set(compressed, 0);
  bin.set(new Uint8Array(indices.buffer, indices.byteOffset, indices.byteLength), indexOffset);

  const min = [Infinity, Infinity, Infinity], max = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < positions.length; i++) {
    min[i % 3] = Math.min(min[i % 3], positions[i]);
    max[i % 3] = Math.max(max[i % 3], positions[i]);
  }
  const json = {
    asset: { version: '2.0', generator: 'Popcard tests/support/meshopt-glb.mjs' },
    extensionsUsed: ['EXT_meshopt_compression'],
    extensionsRequired: ['EXT_meshopt_compression'],
    scene: 0,
    scenes: [{ nodes: [0] }],
    nodes: [{ mesh: 0 }],
    meshes: [{ primitives: [{ attributes: { POSITION: 0 }, indices: 1, mode: 4 }] }],
    buffers: [
      { byteLength: binLength },
      { byteLength: positions.byteLength, extensions: { EXT_meshopt_compression: { fallback: true } } },
    ],
    bufferViews: [
      {
        buffer: 1, byteOffset: 0, byteLength: positions.byteLength, byteStride: 12, target: 34962,
        extensions: {
          EXT_meshopt_compression: {
            buffer: 0, byteOffset: 0, byteLength: compressed.byteLength, byteStride: 12, count, mode: 'ATTRIBUTES',
          },
        },
      },
      { buffer: 0, byteOffset: indexOffset, byteLength: indices.byteLength, target: 34963 },
    ],
    accessors: [
      { bufferView: 0, componentType: 5126, count, type: 'VEC3', min, max },
      { bufferView: 1, componentType: 5125, count: indices.length, type: 'SCALAR' },
    ],
  };
  const text = new TextEncoder().encode(JSON.stringify(json));
  const jsonLength = align4(text.byteLength);
  const glb = new Uint8Array(12 + 8 + jsonLength + 8 + binLength);
  const view = new DataView(glb.buffer);
  view.setUint32(0, 0x46546c67, true);  // 'glTF'
  view.setUint32(4, 2, true);
  view.setUint32(8, glb.byteLength, true);
  view.setUint32(12, jsonLength, true);
  view.setUint32(16, 0x4e4f534a, true);  // 'JSON'
  glb.fill(0x20, 20, 20 + jsonLength);
  glb.set(text, 20);
  view.setUint32(20 + jsonLength, binLength, true);
  view.setUint32(24 + jsonLength, 0x004e4942, true);  // 'BIN\0'
  glb.set(bin, 28 + jsonLength);
  return glb;
}
