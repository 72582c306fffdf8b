// Undo and redo over whole option states (plain objects): every committed change is one step.
export class OptionHistory {
  #past = [];
  #future = [];
  #present;

  constructor(initial) {
    this.#present = structuredClone(initial);
  }

  get canUndo() { return this.#past.length > 0; }
  get canRedo() { return this.#future.length > 0; }

  /** Starts over from `state` (a new model or restored work): nothing to undo. */
  reset(state) {
    this.#past = [];
    this.#future = [];
    this.#present = structuredClone(state);
  }

  /** Records a new state; returns false (and records nothing) when it equals the present one. */
  commit(state) {
    if (JSON.stringify(state) === JSON.stringify(this.#present)) return false;
    this.#past.push(this.#present);
    this.#future = [];
    this.#present = structuredClone(state);
    return true;
  }

  /** The state before the present one (which becomes redoable), or null. */
  undo() {
    if (!this.canUndo) return null;
    this.#future.push(this.#present);
    this.#present = this.#past.pop();
    return structuredClone(this.#present);
  }

  redo() {
    if (!this.canRedo) return null;
    this.#past.push(this.#present);
    this.#present = this.#future.pop();
    return structuredClone(this.#present);
  }
}
