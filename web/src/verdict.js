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

// Appends a child element of that tag, class and text, and returns it.
function line(parent, tag, className, text) {
  const child = document.createElement(tag);
  child.className = className;
  child.textContent = text;
  parent.append(child);
  return child;
}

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
  line(element, 'span', 'verdict-headline', `${SYMBOLS[verdict.level]} ${verdict.headline}`);
  line(element, 'span', 'verdict-checks', verdict.checks);
  if (verdict.reasons.length === 0 && verdict.tips.length === 0) return;
  const details = line(element, 'details', 'verdict-details', '');
  details.open = verdict.level === 'poor';
  line(details, 'summary', '', 'Why, and what to try');
  for (const reason of verdict.reasons) line(details, 'p', 'verdict-reason', reason);
  if (verdict.tips.length > 0) line(details, 'p', 'verdict-tips', `Try: ${verdict.tips.join(' ')}`);
}

// What each kind of violation (checks.h) means for whoever folds the card.
const VIOLATION_WORDS = {
  WrongAssignment: 'A fold is marked the wrong way: mountain where the card needs a valley, or the reverse',
  NoMotion: 'The card locks part of the way: its pieces cannot all follow their folds',
  Collision: 'Two pieces pass through each other while the card opens',
  OutsideQuadrant: 'Paper comes out past the back or the floor while the card opens',
  OutsidePage: 'Paper sticks out of the closed card',
  NotFlat: 'The card does not open flat',
  FoldNotOnBoundary: 'A fold does not lie between the two pieces it joins',
  MissingCut: 'Two pieces meet where there is neither a fold nor a cut',
  Overlap: 'Two pieces overlap on the sheet',
  Uncovered: 'Part of the sheet belongs to no piece',
};

/**
 * Shows the engine's verdict on a FOLD file (openFold's verdict) in `element`: whether the
 * card works, which rules decided it, and each problem in words with the engine's own
 * message, which names the folds and pieces (the folds are marked on the card). `range` is the
 * card view's openRange; motionMessage the engine's reason when the plan has no motion at all.
 */
export function renderFoldVerdict(element, verdict, range, motionMessage = '') {
  element.replaceChildren();
  element.className = 'verdict';
  const works = verdict.foldable && verdict.stable;
  element.classList.add(works ? 'good' : 'poor');
  element.dataset.verdict = works ? 'works' : 'refused';
  const problems = [];
  if (!verdict.foldable) problems.push('does not fold');
  if (!verdict.stable) problems.push('does not stand up by itself');
  line(element, 'span', 'verdict-headline', works ? '✓ A working card: it folds flat and stands up by itself'
    : `✗ Not a working card: it ${problems.join(' and ')}`);
  const rules = verdict.parallel ? 'folds parallel to the middle fold' : 'folds in any direction';
  line(element, 'span', 'verdict-checks', `Checked by the engine with the rules for ${rules}.`);
  if (works) return;
  const details = line(element, 'details', 'verdict-details', '');
  details.open = true;
  line(details, 'summary', '', 'What is wrong');
  const flagged = verdict.violations.some((violation) => violation.folds.length > 0);
  if (flagged) line(details, 'p', 'verdict-reason', 'The folds named below are marked in orange on the card.');
  for (const violation of verdict.violations) {
    const item = line(details, 'p', 'verdict-reason violation', `${VIOLATION_WORDS[violation.kind] ?? violation.kind}: ${violation.message}.`);
    item.dataset.kind = violation.kind;
    item.dataset.folds = [...violation.folds].join(' ');
  }
  if (!verdict.stable && verdict.movablePatches.length > 0)
    line(details, 'p', 'verdict-reason', `Pieces that can still move with the card held open: ${[...verdict.movablePatches].join(', ')}.`);
  if (range && (range.fromDeg > 0 || range.toDeg < 180))
    line(details, 'p', 'verdict-reason', `The card view opens it only from ${range.fromDeg}° to ${range.toDeg}°: ${range.lockMessage}.`);
  if (motionMessage) line(details, 'p', 'verdict-reason', `The card view cannot move it: ${motionMessage}.`);
}
