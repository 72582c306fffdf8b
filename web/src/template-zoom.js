// The template, large: a dialog over the page where the visitor zooms (buttons, + and -, Ctrl
// and the wheel) and pans (drag, scroll bars, arrow keys) the print SVG.
const $ = (id) => document.getElementById(id);
const MIN_ZOOM = 0.25, MAX_ZOOM = 16, STEP = 1.25;

export class TemplateZoom {
  #dialog = $('template-dialog');
  #scroller = $('template-scroller');
  #image = $('template-large');
  #zoom = 1;  // on the fitted size
  #fitWidth = 0;
  #drag = null;

  constructor() {
    $('zoom-in').addEventListener('click', () => this.#zoomBy(STEP));
    $('zoom-out').addEventListener('click', () => this.#zoomBy(1 / STEP));
    $('zoom-fit').addEventListener('click', () => this.#fit());
    $('template-close').addEventListener('click', () => this.#dialog.close());
    this.#dialog.addEventListener('keydown', (event) => {
      if (event.ctrlKey || event.metaKey || event.altKey) return;
      if (event.key === '+' || event.key === '=') this.#zoomBy(STEP);
      else if (event.key === '-' || event.key === '_') this.#zoomBy(1 / STEP);
      else if (event.key === '0') this.#fit();
      else return;
      event.preventDefault();
    });
    this.#scroller.addEventListener('wheel', (event) => {
      if (!event.ctrlKey) return;
      event.preventDefault();
      this.#zoomBy(event.deltaY < 0 ? STEP : 1 / STEP, event);
    }, { passive: false });
    this.#scroller.addEventListener('pointerdown', (event) => {
      if (event.button !== 0) return;
      this.#drag = { x: event.clientX, y: event.clientY, left: this.#scroller.scrollLeft, top: this.#scroller.scrollTop };
      this.#scroller.setPointerCapture(event.pointerId);
      this.#scroller.classList.add('dragging');
    });
    this.#scroller.addEventListener('pointermove', (event) => {
      if (!this.#drag) return;
      this.#scroller.scrollLeft = this.#drag.left - (event.clientX - this.#drag.x);
      this.#scroller.scrollTop = this.#drag.top - (event.clientY - this.#drag.y);
    });
    const endDrag = () => { this.#drag = null; this.#scroller.classList.remove('dragging'); };
    this.#scroller.addEventListener('pointerup', endDrag);
    this.#scroller.addEventListener('pointercancel', endDrag);
  }

  /** Opens the dialog on the image at `url` (the print SVG), fitted to the window. */
  async open(url, title) {
    $('template-dialog-title').textContent = title;
    if (this.#image.src !== url) {
      this.#image.src = url;
      await this.#image.decode().catch(() => {});
    }
    this.#dialog.showModal();
    this.#fit();
    this.#scroller.focus();
  }

  get isOpen() {
    return this.#dialog.open;
  }

  #fit() {
    const width = this.#image.naturalWidth || 800, height = this.#image.naturalHeight || 600;
    const scale = Math.min((this.#scroller.clientWidth - 16) / width, (this.#scroller.clientHeight - 16) / height);
    this.#fitWidth = Math.max(50, width * scale);
    this.#zoom = 1;
    this.#apply();
  }

  // Zooms about the pointer (a wheel event) or the middle of the view.
  #zoomBy(factor, at = null) {
    const zoom = Math.min(MAX_ZOOM, Math.max(MIN_ZOOM, this.#zoom * factor));
    const box = this.#scroller.getBoundingClientRect();
    const x = at ? at.clientX - box.left : this.#scroller.clientWidth / 2;
    const y = at ? at.clientY - box.top : this.#scroller.clientHeight / 2;
    const ratio = zoom / this.#zoom;
    const left = (this.#scroller.scrollLeft + x) * ratio - x, top = (this.#scroller.scrollTop + y) * ratio - y;
    this.#zoom = zoom;
    this.#apply();
    this.#scroller.scrollLeft = left;
    this.#scroller.scrollTop = top;
  }

  #apply() {
    this.#image.style.width = `${Math.round(this.#fitWidth * this.#zoom)}px`;
    $('zoom-value').textContent = `${Math.round(this.#zoom * 100)} %`;
  }
}
