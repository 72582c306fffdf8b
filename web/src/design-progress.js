// The progress bar of a design run: the engine's stage names in plain words.
const STAGE_WORDS = {
  decode: 'Unpacking the model',
  load: 'Reading the model',
  place: 'Placing the model on the card',
  maps: 'Looking at the model from 45°',
  segment: 'Finding the model\'s surfaces',
  slice: 'Slicing the card into strips',
  stabilise: 'Adding supports so the card stands up',
  checks: 'Checking that the card folds flat and stands',
  strength: 'Checking that the paper is strong enough',
  refit: 'Fitting again, closer to the surface',
  compare: 'Finishing the other cards and keeping the closest',
  rescue: 'Fitting two more cards, with fewer cuts',
  done: 'Drawing the card',
};

export class DesignProgress {
  #bar;
  #label;

  constructor(bar, label) {
    this.#bar = bar;
    this.#label = label;
  }

  /** Shows a stage ({stage, fraction}); unknown stage names are shown as they are. */
  show({ stage, fraction }) {
    this.#bar.hidden = false;
    this.#bar.value = fraction;
    this.#bar.dataset.stage = stage;
    this.#label.textContent = `${STAGE_WORDS[stage] ?? stage}…`;
  }

  hide() {
    this.#bar.hidden = true;
    delete this.#bar.dataset.stage;
    this.#label.textContent = '';
  }
}
