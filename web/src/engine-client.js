// Promise API over the engine worker: the page never runs the engine on its own thread.
// An engine call is synchronous inside the worker, so the only way to stop one is to end the
// worker: cancel() does that and starts a fresh one.
export class EngineClient {
  #workerUrl;
  #worker;
  #nextId = 1;
  #pending = new Map();

  constructor(workerUrl) {
    this.#workerUrl = workerUrl;
    this.#start();
  }

  #start() {
    const worker = new Worker(this.#workerUrl, { type: 'module' });
    worker.onmessage = (event) => this.#settle(event.data);
    worker.onerror = (event) => {
      if (worker !== this.#worker) return;
      this.#rejectAll({ code: 'Internal', message: `the engine failed to start: ${event.message}` });
    };
    this.#worker = worker;
  }

  #rejectAll(error) {
    for (const { reject } of this.#pending.values()) reject(error);
    this.#pending.clear();
  }

  /** True while any call has not been answered yet. */
  get busy() {
    return this.#pending.size > 0;
  }

  /**
   * Stops every call in flight: they reject with {code: 'Cancelled'}, and later calls go to a
   * new engine (with no design kept from before).
   */
  cancel() {
    if (!this.busy) return;
    this.#worker.terminate();
    this.#rejectAll({ code: 'Cancelled', message: 'the engine run was cancelled by a newer one' });
    this.#start();
  }

  #settle(reply) {
    const pending = this.#pending.get(reply.id);
    if (!pending) return;
    if (reply.progress) {
      pending.onProgress?.(reply.progress);
      return;
    }
    this.#pending.delete(reply.id);
    if (reply.ok) pending.resolve(reply.value);
    else pending.reject({ code: reply.code, message: reply.message });
  }

  /**
   * Sends a request; `transfer` lists ArrayBuffers handed over to the worker. onProgress, if
   * given, receives the design stages as {stage, fraction} while the call runs.
   */
  call(method, args, transfer = [], onProgress = undefined) {
    const id = this.#nextId++;
    return new Promise((resolve, reject) => {
      this.#pending.set(id, { resolve, reject, onProgress });
      this.#worker.postMessage({ id, method, args }, transfer);
    });
  }
}
