// The host side of the example: the page changes the element's attributes and listens to its
// events; it never talks to the engine itself.
const designer = document.getElementById('designer');
const log = document.getElementById('log');

document.getElementById('model').addEventListener('change', (event) => designer.setAttribute('src', event.target.value));
document.getElementById('card').addEventListener('change', (event) => designer.setAttribute('card', event.target.value));

designer.addEventListener('design', (event) => {
  const { name, report, plan } = event.detail;
  log.textContent = `${name}: ${report.foldable ? 'foldable' : 'not foldable'}, ${report.stable ? 'stable' : 'not stable'}; ` +
    `${plan.patchCount} pieces on a ${plan.widthMm} mm card.`;
  document.body.dataset.status = 'ready';
});
designer.addEventListener('error', (event) => {
  log.textContent = `Popcard could not design the model (${event.detail.code}): ${event.detail.message}`;
  document.body.dataset.status = 'error';
});
