// Undo and redo over whole option states (plain objects): every committed change is one step,
// except that amend() folds a change into the step before (the moves of one slider gesture).
const same = (a, b) => JSON.stringify(a) === JSON.stringify(b);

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
    if (same(state, this.#present)) return false;
    this.#past.push(this.#present);
    this.#future = [];
    this.#present = structuredClone(state);
    return true;
  }

  /**
   * Replaces the present state instead of adding a step (a slider still moving); the step goes
   * away when the state is back to the one before it. Returns false when nothing changed.
   */
  amend(state) {
    if (!this.canUndo) return this.commit(state);
    if (same(state, this.#present)) return false;
    this.#future = [];
    this.#present = structuredClone(state);
    if (same(this.#present, this.#past.at(-1))) this.#past.pop();
    return true;
  }

  /**
   * Goes back to `state` (the options of the card on show, after its successor was cancelled):
   * an undo when it is the state before the present one, otherwise a new step. False when it is
   * the present state already.
   */
  revertTo(state) {
    if (same(state, this.#present)) return false;
    if (this.canUndo && same(state, this.#past.at(-1))) {
      this.undo();
      return true;
    }
    return this.commit(state);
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
