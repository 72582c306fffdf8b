// The engine's thread: every Embind call happens here (Embind objects belong to one thread).
import { createPopcard } from './engine/index.mjs';

const enginePromise = createPopcard();

// The card view's samples of the opening motion: every 2 degrees, 91 poses per patch, which
// its interpolation follows to a few hundredths of a millimetre (tests/js/patch-motion.test.mjs).
const MOTION_STEP_DEG = 2;

// A design's result with its opening motion (the card view's per-patch poses) and how long the
// engine took for it; a plan without a motion stands still at 90 degrees, with the reason.
function withMotion(engine, result) {
  const started = performance.now();
  try {
    result.motion = engine.motion(MOTION_STEP_DEG);
    result.motionMessage = '';
  } catch (error) {
    result.motion = null;
    result.motionMessage = error?.message ?? String(error);
  }
  result.motionMs = performance.now() - started;
  return result;
}

const methods = {
  loadGltf: (engine, [bytes]) => engine.loadGltf(new Uint8Array(bytes)),
  analyse: (engine, [bytes, options]) => engine.analyse(new Uint8Array(bytes), options),
  analyseArrays: (engine, [positions, indices, options]) => engine.analyseArrays(positions, indices, options),
  design: (engine, [bytes, options], onProgress) => withMotion(engine, engine.design(new Uint8Array(bytes), options, onProgress)),
  designArrays: (engine, [positions, indices, options, colours], onProgress) =>
    withMotion(engine, engine.designArrays(positions, indices, options, onProgress, colours ?? new Float32Array(0))),
  openFold: (engine, [bytes]) => engine.openFold(new Uint8Array(bytes), MOTION_STEP_DEG),
  poseAt: (engine, [angleDeg]) => engine.poseAt(angleDeg),
  exportFile: (engine, [format, options]) => engine.exportFile(format, options),
  strength: (engine) => engine.strength(),
  colourMap: (engine) => engine.colourMap(),
};

self.onmessage = async (event) => {
  const { id, method, args } = event.data;
  try {
    const engine = await enginePromise;
    const run = methods[method];
    if (!run) throw { code: 'InvalidArgument', message: `unknown engine method '${method}'` };
    // Stage reports go out while the (synchronous) engine call runs; the page sees them at once.
    const value = run(engine, args, (progress) => self.postMessage({ id, progress }));
    const transfer = value instanceof Uint8Array ? [value.buffer] : value?.motion ? [value.motion.poses.buffer] : [];
    self.postMessage({ id, ok: true, value }, transfer);
  } catch (error) {
    self.postMessage({
      id, ok: false,
      code: error?.code ?? 'Internal',
      message: error?.message ?? String(error),
    });
  }
};
