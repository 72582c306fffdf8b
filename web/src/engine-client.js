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

  /** Ends the engine for good: calls in flight reject with {code: 'Cancelled'}. */
  dispose() {
    this.#worker.terminate();
    this.#rejectAll({ code: 'Cancelled', message: 'the engine run was cancelled' });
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

/**
 * The page's engines: the one that holds the card on show (its strength and its templates) and
 * a fresh one each new design runs on. A design that succeeds takes over; one that is cancelled
 * or fails leaves the card on show and its engine as they were, so its downloads keep working.
 */
export class DesignEngines {
  #workerUrl;
  #shown = null;  // the engine with the card on show
  #spare;         // started ahead, so a design does not wait for the engine to load
  #running = null;

  constructor(workerUrl) {
    this.#workerUrl = workerUrl;
    this.#spare = new EngineClient(workerUrl);
  }

  /** A call to the engine of the card on show (exportFile, strength, analyse). */
  call(method, args, transfer = [], onProgress = undefined) {
    return (this.#shown ?? this.#spare).call(method, args, transfer, onProgress);
  }

  /** True while a design runs. */
  get designing() {
    return this.#running !== null;
  }

  /**
   * Runs `work(engine)` (the calls of one design) on a fresh engine, after cancelling any design
   * still running; once it resolves, that engine holds the card on show.
   */
  async design(work) {
    this.cancel();
    const engine = this.#spare;
    this.#spare = null;
    this.#running = engine;
    try {
      const value = await work(engine);
      if (this.#running !== engine) throw { code: 'Cancelled', message: 'the design was cancelled' };
      this.#running = null;
      this.#shown?.dispose();
      this.#shown = engine;
      return value;
    } catch (error) {
      if (this.#running === engine) {
        this.#running = null;
        engine.dispose();  // a failed run may have left the engine in any state
      }
      throw error;
    } finally {
      this.#spare ??= new EngineClient(this.#workerUrl);
    }
  }

  /** Stops the design in flight (its engine is ended); false when none runs. */
  cancel() {
    const engine = this.#running;
    if (!engine) return false;
    this.#running = null;
    engine.dispose();
    this.#spare ??= new EngineClient(this.#workerUrl);
    return true;
  }
}
