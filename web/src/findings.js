// What the page says about a designed card beyond the verdict: the strength analysis (paper,
// worst sag, weak pieces, the props the designer added), the notes in plain words, and the
// overlay toggles. Pointing at or focusing a note highlights its region on the plan and the card.
import { describeFindings, fillLegend, PlanOverlay } from './overlays.js';

const $ = (id) => document.getElementById(id);
const LAYER_TOGGLES = { heat: 'overlay-heat', changes: 'overlay-changes', weak: 'overlay-weak' };

/** Fills a <dl> with [term, value] rows. */
export function fillList(list, rows) {
  list.replaceChildren(...rows.flatMap(([term, value]) => {
    const dt = document.createElement('dt');
    dt.textContent = term;
    const dd = document.createElement('dd');
    dd.textContent = value;
    return [dt, dd];
  }));
}

export class Findings {
  #engine;
  #cardView;
  #overlay = new PlanOverlay($('plan-canvas'));
  #report = null;
  #strength = null;
  #run = 0;

  constructor(engine, cardView) {
    this.#engine = engine;
    this.#cardView = cardView;
    for (const id of Object.values(LAYER_TOGGLES)) $(id).addEventListener('change', () => this.#applyLayers());
  }

  /** A new design result {report, plan}: shows its notes now and its strength when computed. */
  async show(result) {
    const run = ++this.#run;
    this.#report = result.report;
    this.#strength = null;
    document.body.dataset.strength = 'computing';
    this.#overlay.setDesign(result.plan, result.report);
    this.#applyLayers();
    fillList($('strength-report'), [['Strength', 'checking…']]);
    this.#showFindings();
    let strength;
    try {
      strength = await this.#engine.call('strength', []);
    } catch (error) {
      if (run !== this.#run || error.code === 'Cancelled') return;  // a newer design follows
      fillList($('strength-report'), [['Strength', `not available: ${error.message}`]]);
      document.body.dataset.strength = 'error';
      return;
    }
    if (run !== this.#run) return;
    this.#strength = strength;
    this.#overlay.setStrength(strength);
    this.#showStrength();
    this.#showFindings();
    this.#refresh();
    document.body.dataset.strength = 'ready';
  }

  /**
   * An opened FOLD file {plan, verdict}: no strength analysis or designer's notes, only what the
   * checks found (the verdict lists it in full).
   */
  showFold(result) {
    ++this.#run;
    this.#report = null;
    this.#strength = null;
    this.#overlay.setDesign(null, null);
    this.#refresh();
    document.body.dataset.strength = 'none';
    fillList($('strength-report'), [['Strength', 'not analysed for a FOLD file']]);
    const item = document.createElement('li');
    const count = result.verdict.violations.length;
    item.textContent = count === 0 ? 'The engine\'s checks found nothing wrong with this crease pattern.'
      : `The engine's checks found ${count} problem${count === 1 ? '' : 's'}: see the verdict.`;
    $('findings').replaceChildren(item);
  }

  #layers() {
    return Object.fromEntries(Object.entries(LAYER_TOGGLES).map(([layer, id]) => [layer, $(id).checked]));
  }

  #applyLayers() {
    this.#overlay.setLayers(this.#layers());
    this.#refresh();
  }

  // Shows the plan canvas and paints the card with it while anything is highlighted.
  #refresh() {
    const active = this.#overlay.active;
    $('plan-figure').hidden = !active;
    this.#cardView.setSurface(active ? this.#overlay.canvas : null);
    fillLegend($('overlay-legend'), this.#layers(), this.#strength);
  }

  #showStrength() {
    const { paper, thresholdMm, worstDeflectionMm, patches, weakCount } = this.#strength;
    const report = this.#report;
    fillList($('strength-report'), [
      ['Paper', `${paper.weightGsm} g/m², ${paper.thicknessMm.toFixed(2)} mm`],
      ['Worst sag', `${worstDeflectionMm.toFixed(2)} mm (limit ${thresholdMm.toFixed(1)} mm)`],
      ['Weak pieces', weakCount === 0 ? `none of ${patches.length}` : `${weakCount} of ${patches.length}`],
      ['Props added', report.strengthenedCount === 0 ? 'none needed'
        : `${report.strengthenedCount} (${report.weakBeforeCorrection} weak pieces before)`],
    ]);
  }

  #showFindings() {
    const list = $('findings');
    const findings = describeFindings(this.#report, this.#strength);
    if (findings.length === 0) {
      const item = document.createElement('li');
      item.textContent = 'The card shows the whole model; nothing was changed or left out.';
      list.replaceChildren(item);
      return;
    }
    list.replaceChildren(...findings.map((finding) => {
      const item = document.createElement('li');
      item.className = `finding ${finding.warning ? 'warning' : 'note'}`;
      item.dataset.kind = finding.kind;
      item.tabIndex = 0;
      item.textContent = finding.text;
      item.title = finding.detail;
      for (const [key, value] of Object.entries(finding.region)) item.dataset[key] = String(value);
      const on = () => { this.#overlay.highlight(finding.region); this.#refresh(); };
      const off = () => { this.#overlay.highlight(null); this.#refresh(); };
      item.addEventListener('mouseenter', on);
      item.addEventListener('focus', on);
      item.addEventListener('mouseleave', off);
      item.addEventListener('blur', off);
      return item;
    }));
  }
}
