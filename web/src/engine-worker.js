// The engine's thread: every Embind call happens here (Embind objects belong to one thread).
import { createPopcard } from './engine/index.mjs';

const enginePromise = createPopcard();

const methods = {
  loadGltf: (engine, [bytes]) => engine.loadGltf(new Uint8Array(bytes)),
  analyse: (engine, [bytes, options]) => engine.analyse(new Uint8Array(bytes), options),
  analyseArrays: (engine, [positions, indices, options]) => engine.analyseArrays(positions, indices, options),
  design: (engine, [bytes, options], onProgress) => engine.design(new Uint8Array(bytes), options, onProgress),
  designArrays: (engine, [positions, indices, options, colours], onProgress) =>
    engine.designArrays(positions, indices, options, onProgress, colours ?? new Float32Array(0)),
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
    self.postMessage({ id, ok: true, value }, value instanceof Uint8Array ? [value.buffer] : []);
  } catch (error) {
    self.postMessage({
      id, ok: false,
      code: error?.code ?? 'Internal',
      message: error?.message ?? String(error),
    });
  }
};
