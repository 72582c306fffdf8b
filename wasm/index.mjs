// The JS face of the Popcard engine: validates arguments with messages that name them, and turns
// engine errors into PopcardError {code, message}. Works in browsers, workers and node.
import createPopcardModule from './popcard.js';

/** An engine or argument error. `code` is a stable name such as "IndexOutOfRange". */
export class PopcardError extends Error {
  constructor(code, message) {
    super(message);
    this.name = 'PopcardError';
    this.code = code;
  }
}

const isNode = typeof process === 'object' && typeof process.versions?.node === 'string';

function invalid(message) {
  return new PopcardError('InvalidArgument', message);
}

function unwrap(result) {
  if (result.ok) return result.value;
  throw new PopcardError(result.code, result.message);
}

function asBytes(bytes, name) {
  if (bytes instanceof Uint8Array) return bytes;
  if (bytes instanceof ArrayBuffer) return new Uint8Array(bytes);
  if (ArrayBuffer.isView(bytes)) return new Uint8Array(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  throw invalid(`${name} must be a Uint8Array or ArrayBuffer, got ${typeof bytes}`);
}

const EXPORT_FORMATS = ['pdf', 'svg', 'cut-svg', 'dxf', 'fold', 'glb'];

class Popcard {
  #module;
  #session;
  constructor(module) {
    this.#module = module;
    this.#session = new module.Session();
  }

  /** Frees the engine session (the last design); the object is unusable afterwards. */
  dispose() {
    this.#session?.delete();
    this.#session = null;
  }

  /**
   * The card presets, the default first: [{name, label, widthMm, backHeightMm, floorDepthMm}]
   * (the open card inside a 10 mm print margin, mm). options.card takes a name, or 'auto'.
   */
  cardPresets() {
    return this.#module.cardPresets();
  }

  /**
   * Loads a glTF 2.0 model (GLB, or glTF JSON with embedded buffers) and returns its stats:
   * {triangleCount, vertexCount, partCount, boundsMin, boundsMax, largestExtent (metres),
   *  degenerateTrianglesDropped, warnings}. Throws PopcardError on bad input.
   */
  loadGltf(bytes) {
    const data = asBytes(bytes, 'bytes');
    if (data.byteLength === 0) throw invalid('bytes is empty: no model data was given');
    return unwrap(this.#module.loadGltf(data));
  }

  /**
   * Builds a mesh from flat arrays: positions (Float32Array, xyz) and indices (Uint32Array,
   * 3 per triangle; may be empty for consecutive triples). Returns the same stats as loadGltf.
   */
  meshFromArrays(positions, indices = new Uint32Array(0)) {
    if (!(positions instanceof Float32Array))
      throw invalid('positions must be a Float32Array of xyz coordinates');
    if (positions.length % 3 !== 0)
      throw invalid(`positions length ${positions.length} is not a multiple of 3`);
    if (!(indices instanceof Uint32Array)) throw invalid('indices must be a Uint32Array');
    if (indices.length % 3 !== 0)
      throw invalid(`indices length ${indices.length} is not a multiple of 3`);
    return unwrap(this.#module.meshFromArrays(positions, indices));
  }

  /**
   * Places a glTF model on the card and returns its 45-degree maps and segmentation:
   * {stats, scale, columns, rows, pitchMm, depthMm: Float32Array, segmentOfCell: Int32Array,
   *  segments: [{facing, angleDeg, cellCount, isBase}]}. Cell (i, j) is index j * columns + i,
   * row 0 at the top of the back. options: {card: {widthMm, backHeightMm, floorDepthMm},
   * placement: {yawDeg, tiltDeg, scale, fitMargin}, maps: {pitchMm}}; omitted fields keep
   * the engine defaults. The engine checks every key against its option table
   * (wasm/option_table.h): an unknown key, a value of the wrong type, NaN or a number out of
   * its range throws InvalidArgument naming the key.
   */
  analyse(bytes, options = {}) {
    const data = asBytes(bytes, 'bytes');
    if (data.byteLength === 0) throw invalid('bytes is empty: no model data was given');
    return unwrap(this.#module.analyse(data, options));
  }

  /** analyse() for a mesh given as arrays, as designArrays takes them. */
  analyseArrays(positions, indices, options = {}) {
    if (!(positions instanceof Float32Array)) throw invalid('positions must be a Float32Array of xyz coordinates');
    if (!(indices instanceof Uint32Array)) throw invalid('indices must be a Uint32Array');
    return unwrap(this.#module.analyseArrays(positions, indices, options));
  }

  /**
   * Designs a pop-up card from a glTF model: {stats, report, plan}. report holds foldable and
   * stable (the engine's exact checks), counts and lengths, and the changes made; plan holds
   * patches ({id, role, frame: {origin, xAxis, uAxis}, outer: Float64Array of x,u pairs in mm,
   * holes}), folds ({a, b, patchA, patchB, kind}) and cuts. options as for analyse, plus
   * design: {minPatchWidthMm, gapMm, minFoldLengthMm, supportWidthMm, construction: 'auto' |
   * 'stairs' | 'boxes', vFolds: 'auto' (default) | 'off'}, colour: {use: 'auto' (default: when the model has colour) | true | false,
   * pitchMm (0.05..2, default 0.1), shading (0..1, default 0), background ('#rrggbb', default
   * '#ffffff')}. report.colour says whether colours were printed and from what ({used, factor,
   * texture, vertexColours, pitchMm, columns, rows, modelPixels}, and with use 'auto' a warning
   * when the colours could not be made and the card prints plain). The design (and its colour
   * map) is kept for exportFile() and colourMap(). onProgress({stage, fraction}), if
   * given, is called as each stage starts (load, place, maps, segment, slice, stabilise, checks,
   * strength, refit and compare (construction 'auto' only), done) with the share of the run
   * before it, growing from 0 to 1.
   */
  design(bytes, options = {}, onProgress = undefined) {
    const data = asBytes(bytes, 'bytes');
    if (data.byteLength === 0) throw invalid('bytes is empty: no model data was given');
    return withProgress(onProgress, (report) => this.#session.design(data, options, report));
  }

  /**
   * design() for a mesh given as arrays (from three.js loaders: OBJ, STL, PLY, Draco). colours,
   * if given, is a Float32Array of linear RGBA (0..1) per vertex: the loaders' vertex colours,
   * or a material's colour given to each of its vertices.
   */
  designArrays(positions, indices, options = {}, onProgress = undefined, colours = new Float32Array(0)) {
    if (!(positions instanceof Float32Array)) throw invalid('positions must be a Float32Array of xyz coordinates');
    if (!(indices instanceof Uint32Array)) throw invalid('indices must be a Uint32Array');
    if (!(colours instanceof Float32Array)) throw invalid('colours must be a Float32Array of RGBA per vertex');
    if (colours.length !== 0 && colours.length !== (positions.length / 3) * 4)
      throw invalid(`colours length ${colours.length} is not 4 (RGBA) per vertex for ${positions.length / 3} vertices`);
    return withProgress(onProgress, (report) => this.#session.designArrays(positions, indices, colours, options, report));
  }

  /**
   * The colour map printed on the last design, or null when it prints none: {columns, rows,
   * pitchMm, originXMm, topUMm, background: [r, g, b], rgb: Uint8Array (sRGB, 3 per pixel, row
   * 0 at the top)}. Pixel (i, j) covers plan x originXMm + [i, i + 1) pitchMm and u topUMm -
   * [j + 1, j) pitchMm; beyond it the sheet is the background colour.
   */
  colourMap() {
    return unwrap(this.#session.colourMap());
  }

  /**
   * The bending of the last design's structure patches on its card's paper (options.card.paper):
   * {paper, thresholdMm, weakCount, worstDeflectionMm, patches: [{patchId, standingMaxMm,
   * lyingMaxMm, weak, unsupported, originXMm, originUMm, pitchMm, columns, rows, deflectionMm}]}.
   * deflectionMm (Float32Array, mm, the worse pose) holds node (c, r) at r * columns + c, at plan
   * point (originXMm + c * pitchMm, originUMm + r * pitchMm); NaN off the patch.
   */
  strength() {
    return unwrap(this.#session.strength());
  }

  /**
   * Reads a FOLD file (text or bytes; with a folded frame, or a crease pattern only, whose
   * standing card the engine finds) and decides it as `popcard check` does. Returns {plan (as
   * design() gives it), verdict: {parallel, foldable, stable, degreesOfFreedom, movablePatches,
   * violations: [{kind, message, patchIds, folds (indices into plan.folds)}]}, motion (as
   * motion() gives it, every stepDeg; null when the plan has none), motionMessage}. The plan
   * then stands in for the last design: exportFile() and motion() use it; strength() refuses it.
   */
  openFold(text, stepDeg = 2) {
    const source = typeof text === 'string' ? text : new TextDecoder().decode(asBytes(text, 'text'));
    if (source.length === 0) throw invalid('text is empty: no FOLD data was given');
    checkStep(stepDeg);
    return unwrap(this.#session.openFold(source, stepDeg));
  }

  /**
   * The last design's opening motion sampled every stepDeg (dividing 180) from 0 to 180
   * degrees: {anglesDeg, patchIds (plan.patches order), poses: Float32Array, openFromDeg,
   * openToDeg, lockMessage}. poses holds, angle by angle and patch by patch, 12 numbers: the
   * rotation (row-major 3 x 3) and translation (mm) that move the patch from its 90-degree
   * place to that angle (NaN where the plan has no configuration; openFromDeg..openToDeg is
   * the range around 90 degrees that has one, lockMessage the engine's reason otherwise).
   */
  motion(stepDeg = 2) {
    checkStep(stepDeg);
    return unwrap(this.#session.motion(stepDeg));
  }

  /** The engine's poseAt on the last design: Float64Array of 12 numbers per patch, as motion(). */
  poseAt(angleDeg) {
    if (typeof angleDeg !== 'number' || !Number.isFinite(angleDeg)) throw invalid('angleDeg must be a finite number');
    return unwrap(this.#session.poseAt(angleDeg));
  }

  /**
   * A template of the last design as bytes: format 'pdf' ({page: 'a4'|'letter', title, marks:
   * true for print-then-cut registration marks}), 'svg' (print), 'cut-svg' (cutting machines;
   * {layout: 'page'} puts the lines where the print of that page and title has them), 'dxf',
   * 'fold' ({foldCuts: 'c', the default, for C edges, or 'split' for pairs of B edges}) or 'glb'
   * ({angleDeg}). The PDF, print SVG and GLB carry the design's colour map unless {colour: false}.
   */
  exportFile(format, options = {}) {
    if (!EXPORT_FORMATS.includes(format))
      throw invalid(`format must be one of ${EXPORT_FORMATS.join(', ')}, got '${format}'`);
    return unwrap(this.#session.exportFile(format, options));
  }
}

// An exception thrown through the engine's frames would skip its destructors, so the engine gets a
// callback that cannot throw; the first error of onProgress is thrown once the engine is done.
function withProgress(onProgress, run) {
  if (onProgress === undefined) return unwrap(run(undefined));
  if (typeof onProgress !== 'function') throw invalid('onProgress must be a function');
  let failure = null;
  const result = run((stage, fraction) => {
    if (failure) return;
    try {
      onProgress({ stage, fraction });
    } catch (error) {
      failure = { error };
    }
  });
  if (failure) throw failure.error;
  return unwrap(result);
}

function checkStep(stepDeg) {
  if (typeof stepDeg !== 'number' || !(stepDeg > 0) || !Number.isFinite(stepDeg))
    throw invalid(`stepDeg must be a positive number that divides 180, got ${stepDeg}`);
}

/**
 * Instantiates the engine. Options: {wasmBinary?: ArrayBuffer|Uint8Array, wasmUrl?: string}.
 * Under node the popcard.wasm beside this file is read directly (Emscripten 3.1.6 cannot fetch
 * file paths there).
 */
export async function createPopcard(options = {}) {
  const moduleOptions = {};
  if (options.wasmBinary) {
    moduleOptions.wasmBinary = options.wasmBinary;
  } else if (isNode) {
    const fs = await import('node:fs');
    moduleOptions.wasmBinary = fs.readFileSync(new URL('./popcard.wasm', import.meta.url));
  } else if (options.wasmUrl) {
    moduleOptions.locateFile = () => options.wasmUrl;
  }
  return new Popcard(await createPopcardModule(moduleOptions));
}
