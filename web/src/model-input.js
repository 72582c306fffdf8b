// Turning a model file into what the engine designs from. glTF goes to the engine as it is (its
// own loader is exact and fast); OBJ, STL, PLY and compressed glTF (Draco, meshopt), which the
// engine does not read, are decoded with three.js's loaders and handed over as world-space
// triangle arrays for designArrays. Every failure is an error value {code, message, advice}
// that says what is wrong and what to try.
import * as THREE from 'three';
import { DRACOLoader } from 'three/addons/loaders/DRACOLoader.js';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { OBJLoader } from 'three/addons/loaders/OBJLoader.js';
import { PLYLoader } from 'three/addons/loaders/PLYLoader.js';
import { STLLoader } from 'three/addons/loaders/STLLoader.js';
import { MeshoptDecoder } from 'three/addons/libs/meshopt_decoder.module.js';

const COMPRESSION_EXTENSIONS = ['KHR_draco_mesh_compression', 'EXT_meshopt_compression', 'KHR_meshopt_compression'];

const FORMAT_NAMES = { gltf: 'glTF', obj: 'OBJ', stl: 'STL', ply: 'PLY' };

// What to try when a file of each format cannot be read.
const REREAD_ADVICE = {
  gltf: 'Re-export it from your 3D program as a .glb file, or without mesh compression.',
  obj: 'Re-export it as OBJ with faces (f lines), or as .glb.',
  stl: 'Export it again as STL (ASCII or binary); if it was downloaded, download it again.',
  ply: 'Export it again as PLY with its faces, or as .glb.',
};

/** The format a file name stands for; anything else is given to the engine's glTF loader. */
export function formatOfName(fileName) {
  const extension = /\.([a-z0-9]+)$/i.exec(fileName)?.[1]?.toLowerCase();
  return ['obj', 'stl', 'ply'].includes(extension) ? extension : 'gltf';
}

/** True for the engine's refusal of Draco or meshopt geometry: three.js must decode it. */
export function needsThreeDecoding(error) {
  return error?.code === 'UnsupportedFeature' &&
    (COMPRESSION_EXTENSIONS.some((name) => error.message?.includes(name)) ||
     /Draco-compressed|meshopt-compressed/.test(error.message ?? ''));
}

// A 1 x 1 transparent PNG for a texture the model names but the visitor did not give.
const BLANK_PNG = 'data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAQAAAC1HAwCAAAAC0lEQVR42mNkYAAAAAYAAjCB0C8AAAAASUVORK5CYII=';

/**
 * A GLTFLoader for models the visitor gives: the files a model refers to come with it (embedded,
 * or chosen with it: modelFromFiles), never from the server, so any other address is a blank
 * texture rather than a request that can only fail.
 */
export function localGltfLoader() {
  const manager = new THREE.LoadingManager();
  manager.setURLModifier((url) => (/^(data|blob):/.test(url) ? url : BLANK_PNG));
  return new GLTFLoader(manager);
}

let gltfLoader = null;
/** A GLTFLoader that also reads Draco (decoder served from draco/ beside the page) and meshopt. */
export function compressedGltfLoader() {
  if (!gltfLoader) {
    const draco = new DRACOLoader();
    draco.setDecoderPath(new URL('draco/', document.baseURI).href);
    gltfLoader = localGltfLoader();
    gltfLoader.setDRACOLoader(draco);
    gltfLoader.setMeshoptDecoder(MeshoptDecoder);
  }
  return gltfLoader;
}

function unreadable(format, detail) {
  return {
    code: 'ParseError',
    message: `This ${FORMAT_NAMES[format]} file could not be read: ${detail}.`,
    advice: REREAD_ADVICE[format],
  };
}

async function parseWithThree(format, buffer) {
  switch (format) {
    case 'obj': return new OBJLoader().parse(new TextDecoder().decode(buffer));
    case 'stl': {
      const geometry = new STLLoader().parse(buffer);
      geometry.deleteAttribute('normal');  // many exporters write zero facet normals; computed below
      return new THREE.Mesh(geometry);
    }
    case 'ply': {
      const geometry = new PLYLoader().parse(buffer);
      // PLYLoader gives an unindexed geometry when the file has no faces: a point cloud.
      if (!geometry.index) geometry.deleteAttribute('position');
      return new THREE.Mesh(geometry);
    }
    default: return (await compressedGltfLoader().parseAsync(buffer, '')).scene;
  }
}

const WHITE = new THREE.Color(1, 1, 1);

// The material of each vertex of a mesh (the group's where the geometry has groups, each vertex
// taking the last group that names it), as the material colour to give its vertices.
function vertexMaterials(mesh) {
  const materials = Array.isArray(mesh.material) ? mesh.material : [mesh.material];
  const { geometry } = mesh, count = geometry.getAttribute('position').count;
  const of = new Array(count).fill(materials[0]);
  if (materials.length > 1)
    for (const group of geometry.groups)
      for (let k = group.start; k < group.start + group.count; k++) {
        const vertex = geometry.index ? geometry.index.getX(k) : k;
        if (vertex < count) of[vertex] = materials[group.materialIndex] ?? materials[0];
      }
  return of;
}

// Whether any mesh carries colour: vertex colours, or a material colour that is not white.
function hasColour(meshes) {
  return meshes.some((mesh) => mesh.geometry.getAttribute('color') ||
    (Array.isArray(mesh.material) ? mesh.material : [mesh.material])
      .some((material) => material?.color && material.color.getHex() !== 0xffffff));
}

/**
 * Every triangle of the meshes under `root`, in world space, as engine arrays; `colours` (linear
 * RGBA per vertex) when the model has vertex or material colours, else empty.
 */
export function flattenTriangles(root) {
  root.updateMatrixWorld(true);
  const meshes = [];
  root.traverse((node) => {
    if (node.isMesh && node.geometry?.getAttribute('position')) meshes.push(node);
  });
  let vertexCount = 0, indexCount = 0;
  for (const { geometry } of meshes) {
    const count = geometry.getAttribute('position').count;
    vertexCount += count;
    indexCount += geometry.index ? geometry.index.count : count - (count % 3);
  }
  const positions = new Float32Array(vertexCount * 3);
  const indices = new Uint32Array(indexCount);
  const colours = new Float32Array(hasColour(meshes) ? vertexCount * 4 : 0);
  const point = new THREE.Vector3(), rgba = [1, 1, 1, 1];
  let vertexBase = 0, indexAt = 0;
  for (const mesh of meshes) {
    const { geometry, matrixWorld } = mesh;
    const position = geometry.getAttribute('position');  // fromBufferAttribute reads quantized and interleaved data too
    const colour = geometry.getAttribute('color');
    const materials = colours.length ? vertexMaterials(mesh) : null;
    for (let i = 0; i < position.count; i++) {
      point.fromBufferAttribute(position, i).applyMatrix4(matrixWorld);
      const at = (vertexBase + i) * 3;
      positions[at] = point.x;
      positions[at + 1] = point.y;
      positions[at + 2] = point.z;
      if (!materials) continue;
      // Linear RGBA, as three.js keeps colours: the vertex colour times its material's.
      const base = materials[i]?.color ?? WHITE;
      rgba[0] = base.r, rgba[1] = base.g, rgba[2] = base.b;
      if (colour) rgba[0] *= colour.getX(i), rgba[1] *= colour.getY(i), rgba[2] *= colour.getZ(i);
      for (let c = 0; c < 3; c++) rgba[c] = Math.min(1, Math.max(0, rgba[c]));
      colours.set(rgba, (vertexBase + i) * 4);
    }
    const { index } = geometry;
    const count = index ? index.count : position.count - (position.count % 3);
    for (let k = 0; k < count; k++) indices[indexAt++] = vertexBase + (index ? index.getX(k) : k);
    vertexBase += position.count;
  }
  return { positions, indices, colours };
}

/**
 * Decodes a file with three.js: {object (for the model view), positions, indices, colours}
 * (textures of Draco or meshopt glTF are not kept, only vertex and material colours). Rejects
 * with {code, message, advice} when the file cannot be read or holds no triangles.
 */
export async function decodeWithThree(format, buffer) {
  let object;
  try {
    object = await parseWithThree(format, buffer);
  } catch (error) {
    throw unreadable(format, error?.message ?? String(error));
  }
  object.traverse((node) => {
    if (node.isMesh && node.geometry.getAttribute('position') && !node.geometry.getAttribute('normal'))
      node.geometry.computeVertexNormals();  // for the model view's shading
  });
  const { positions, indices, colours } = flattenTriangles(object);
  if (indices.length === 0) {
    throw {
      code: 'NoTriangles',
      message: `This ${FORMAT_NAMES[format]} file holds no triangles (only points or lines, or nothing Popcard can read).`,
      advice: REREAD_ADVICE[format],
    };
  }
  return { object, positions, indices, colours };
}

/** The name and bytes of a model at a same-origin URL (?model=); other sites are refused. */
export async function fetchSameOrigin(address) {
  let url;
  try {
    url = new URL(address, document.baseURI);
  } catch {
    throw { code: 'InvalidArgument', message: `"${address}" is not a web address.`, advice: 'Check the ?model= part of the page address.' };
  }
  if (url.origin !== location.origin) {
    throw {
      code: 'CrossOrigin',
      message: `The page only opens models from its own site (${location.origin}), not from ${url.origin}.`,
      advice: 'Download the model and drop it on the page, or choose it with "Choose a model…".',
    };
  }
  const response = await fetch(url).catch((error) => {
    throw { code: 'MissingBuffer', message: `${url.pathname} could not be fetched: ${error.message}.`, advice: 'Check the address and your connection.' };
  });
  if (!response.ok) {
    throw { code: 'MissingBuffer', message: `${url.pathname} was not found (HTTP ${response.status}).`, advice: 'Check the ?model= part of the page address.' };
  }
  return { name: decodeURIComponent(url.pathname.split('/').pop() || 'model'), buffer: await response.arrayBuffer() };
}

const MODEL_EXTENSIONS = ['glb', 'gltf', 'obj', 'stl', 'ply', 'fold'];
const IMAGE_TYPES = { png: 'image/png', jpg: 'image/jpeg', jpeg: 'image/jpeg', webp: 'image/webp', ktx2: 'image/ktx2' };

const extensionOf = (name) => /\.([a-z0-9]+)$/i.exec(name)?.[1]?.toLowerCase() ?? '';
const baseName = (uri) => decodeURIComponent(uri.split(/[?#]/)[0]).split(/[\\/]/).pop();

function base64(bytes) {
  let text = '';
  for (let i = 0; i < bytes.length; i += 0x8000) text += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(text);
}

/**
 * The model among files chosen or dropped together: {name, buffer}. A .gltf gets its external
 * buffers and images (its .bin and textures, chosen with it) embedded as data URIs, so neither
 * the engine nor the model view asks the server for them (localGltfLoader leaves a texture that
 * was not chosen blank).
 * Rejects with {code, message, advice} when no file is a model or a buffer is missing.
 */
export async function modelFromFiles(files) {
  const list = [...files];
  const model = list.find((file) => extensionOf(file.name) === 'gltf') ??
    list.find((file) => MODEL_EXTENSIONS.includes(extensionOf(file.name))) ?? list[0];
  if (!model) throw { code: 'InvalidArgument', message: 'No file was chosen.', advice: 'Choose a model file.' };
  const buffer = await model.arrayBuffer();
  if (extensionOf(model.name) !== 'gltf' || buffer.byteLength === 0) return { name: model.name, buffer };
  let json;
  try {
    json = JSON.parse(new TextDecoder().decode(buffer));
  } catch {
    return { name: model.name, buffer };  // the engine's glTF loader names what is wrong
  }
  const byName = new Map(list.map((file) => [file.name, file]));
  const find = (uri) => byName.get(baseName(uri)) ?? list.find((file) => file.name.toLowerCase() === baseName(uri).toLowerCase());
  const external = (entry) => typeof entry?.uri === 'string' && !entry.uri.startsWith('data:');
  const missing = [];
  for (const entry of json.buffers ?? []) {
    if (!external(entry)) continue;
    const file = find(entry.uri);
    if (!file) missing.push(baseName(entry.uri));
    else entry.uri = `data:application/octet-stream;base64,${base64(new Uint8Array(await file.arrayBuffer()))}`;
  }
  if (missing.length > 0) {
    throw {
      code: 'MissingBuffer',
      message: `${model.name} keeps its geometry in ${missing.join(', ')}, which ${missing.length > 1 ? 'were' : 'was'} not chosen with it.`,
      advice: 'Choose the .gltf together with its .bin and texture files (select them all, or drop them together), or export a single .glb.',
    };
  }
  for (const entry of json.images ?? []) {
    const file = external(entry) && find(entry.uri);
    if (file) entry.uri = `data:${IMAGE_TYPES[extensionOf(file.name)] ?? 'application/octet-stream'};base64,${base64(new Uint8Array(await file.arrayBuffer()))}`;
  }
  return { name: model.name, buffer: new TextEncoder().encode(JSON.stringify(json)).buffer };
}
