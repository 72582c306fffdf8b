// The progress of a design run, over the card view: the engine's stage names in plain words,
// the bar, and the box that holds them (with the Cancel button), shown while a run goes on.
const STAGE_WORDS = {
  decode: 'Unpacking the model',
  load: 'Reading the model',
  place: 'Placing the model on the card',
  maps: 'Looking at the model from 45°',
  segment: 'Finding the model\'s surfaces',
  slice: 'Slicing the card into strips',
  stabilise: 'Adding supports so the card stands up',
  checks: 'Checking that the card folds flat and stands up',
  strength: 'Checking that the paper is strong enough',
  refit: 'Fitting the card closer to the model\'s surface',
  compare: 'Trying other ways to build the card and keeping the one most like your model',
  rescue: 'Trying simpler versions of the card, with fewer cuts',
  'v-folds': 'Trying slanted folds for the model\'s slanted faces',
  done: 'Drawing the card',
};

export class DesignProgress {
  #bar;
  #label;
  #box;

  constructor(bar, label, box = null) {
    this.#bar = bar;
    this.#label = label;
    this.#box = box;
  }

  /** Shows a stage ({stage, fraction}); unknown stage names are shown as they are. */
  show({ stage, fraction }) {
    this.#bar.hidden = false;
    if (this.#box) this.#box.hidden = false;
    this.#bar.value = fraction;
    this.#bar.dataset.stage = stage;
    this.#label.textContent = `${STAGE_WORDS[stage] ?? stage}…`;
  }

  hide() {
    this.#bar.hidden = true;
    if (this.#box) this.#box.hidden = true;
    delete this.#bar.dataset.stage;
    this.#label.textContent = '';
  }
}
