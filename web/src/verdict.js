// The verdict on a designed card, where the visitor sees it first: the engine's grade (how much
// the card looks like its model, why, and what to try) and its checks. The page and the custom
// element both show it from here, from the engine's report alone, so they say what the CLI says.

const HEADLINES = {
  good: 'Looks like the model',
  fair: 'Partly like the model',
  poor: 'Looks little like the model',
};
const BLANK_HEADLINE = 'A blank card: almost nothing of the model pops up';

/**
 * What the report says about the card: {level ('good', 'fair' or 'poor'), blank (almost nothing
 * of the model pops up: an error, not a template), headline, checks (whether it folds and
 * stands), reasons and tips (sentences)}.
 */
export function verdictOf(report) {
  const { level, blank, score, reasons, tips } = report.grade;
  const problems = [];
  if (!report.foldable) problems.push('does not fold flat');
  if (!report.stable) problems.push('does not stand up by itself');
  const checks = problems.length === 0 ? 'Folds flat and stands up by itself.'
    : `Not a working card: it ${problems.join(' and ')}.`;
  const headline = blank ? BLANK_HEADLINE : `${HEADLINES[level]}: likeness ${score}/100`;
  return { level, blank, headline, checks,
    reasons: reasons.map((r) => `${r.text}.`), tips: tips.map((t) => `${t.text}.`) };
}

const SYMBOLS = { good: '✓', fair: '◐', poor: '✗' };

/**
 * Shows the verdict on `report` in `element` (the page's #verdict): the headline and the checks,
 * then the reasons and what to try under "Why, and what to try", open for a poor card;
 * null empties it.
 */
export function renderVerdict(element, report) {
  element.replaceChildren();
  element.className = 'verdict';
  delete element.dataset.verdict;
  if (!report) return;
  const verdict = verdictOf(report);
  element.classList.add(verdict.level);
  element.dataset.verdict = verdict.level;
  if (verdict.blank) element.classList.add('blank');
  const line = (parent, tag, className, text) => {
    const child = document.createElement(tag);
    child.className = className;
    child.textContent = text;
    parent.append(child);
    return child;
  };
  line(element, 'span', 'verdict-headline', `${SYMBOLS[verdict.level]} ${verdict.headline}`);
  line(element, 'span', 'verdict-checks', verdict.checks);
  if (verdict.reasons.length === 0 && verdict.tips.length === 0) return;
  const details = line(element, 'details', 'verdict-details', '');
  details.open = verdict.level === 'poor';
  line(details, 'summary', '', 'Why, and what to try');
  for (const reason of verdict.reasons) line(details, 'p', 'verdict-reason', reason);
  if (verdict.tips.length > 0) line(details, 'p', 'verdict-tips', `Try: ${verdict.tips.join(' ')}`);
}
