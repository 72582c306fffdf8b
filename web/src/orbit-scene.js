// A canvas with a lit three.js scene, an orbit camera that follows the canvas size, and a
// render loop that draws when the camera moved or invalidate() was called: what the model
// view and the card view share. Whoever changes the scene calls invalidate(). The canvas is a
// Tab stop: the arrow keys orbit (Shift for small steps), + and - zoom.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

/**
 * Where the model view and the card view look from at first, the same for both (the card's
 * frame and the model's: x along the fold, y up, z towards the viewer): in front, a little to
 * the left and above.
 */
export const FIRST_DIRECTION = new THREE.Vector3(-0.35, 0.6, 1);
/** The design direction: from the front, 45 degrees down; the flat plan is the model's image. */
export const DESIGN_DIRECTION = new THREE.Vector3(0, 1, 1);

export class OrbitScene {
  scene = new THREE.Scene();
  #renderer;
  #camera = new THREE.PerspectiveCamera(35, 1, 0.001, 100);
  #controls;
  #stale = true;  // the canvas does not show the scene as it is

  /** lights: {sky, ground, hemisphere, sun, sunPosition: [x, y, z]} */
  constructor(canvas, background, lights) {
    this.#renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    this.#renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    this.scene.background = new THREE.Color(background);
    this.scene.add(new THREE.HemisphereLight(lights.sky, lights.ground, lights.hemisphere));
    const sun = new THREE.DirectionalLight(0xffffff, lights.sun);
    sun.position.set(...lights.sunPosition);
    this.scene.add(sun);
    this.#controls = new OrbitControls(this.#camera, canvas);
    this.#controls.enableDamping = true;
    this.#controls.addEventListener('change', () => this.invalidate());
    canvas.addEventListener('keydown', (event) => this.#onKey(event));
    new ResizeObserver(() => this.#resize()).observe(canvas);
    this.#resize();
    // Draw only when something changed: a software-rendered frame costs tens of milliseconds,
    // and two views redrawing an unchanged scene at the display rate starve everything else.
    this.#renderer.setAnimationLoop(() => {
      this.#controls.update();  // fires 'change' while the camera moves or damping settles
      if (!this.#stale) return;
      this.#stale = false;
      this.#renderer.render(this.scene, this.#camera);
    });
  }

  /** Asks for a redraw on the next frame, after the scene has changed. */
  invalidate() {
    this.#stale = true;
  }

  #resize() {
    this.invalidate();
    const canvas = this.#renderer.domElement;
    const width = canvas.clientWidth || 1, height = canvas.clientHeight || 1;
    this.#renderer.setSize(width, height, false);
    this.#camera.aspect = width / height;
    this.#camera.updateProjectionMatrix();
  }

  #onKey(event) {
    if (event.ctrlKey || event.metaKey || event.altKey) return;
    const step = (event.shiftKey ? 2 : 10) * (Math.PI / 180);
    const turns = { ArrowLeft: [-step, 0], ArrowRight: [step, 0], ArrowUp: [0, -step], ArrowDown: [0, step] };
    if (turns[event.key]) this.#orbit(...turns[event.key]);
    else if (event.key === '+' || event.key === '=') this.#zoom(1 / 1.15);
    else if (event.key === '-' || event.key === '_') this.#zoom(1.15);
    else return;
    event.preventDefault();
  }

  // Turns the camera about the target: `azimuth` about the vertical, `polar` towards the top
  // (negative) or the bottom, within the controls' limits.
  #orbit(azimuth, polar) {
    const offset = this.#camera.position.clone().sub(this.#controls.target);
    const spherical = new THREE.Spherical().setFromVector3(offset);
    spherical.theta -= azimuth;
    spherical.phi = Math.min(Math.PI - 0.01, Math.max(0.01, spherical.phi + polar));
    this.#camera.position.copy(this.#controls.target).add(new THREE.Vector3().setFromSpherical(spherical));
    this.#camera.lookAt(this.#controls.target);
    this.#controls.update();
    this.invalidate();
  }

  #zoom(factor) {
    const offset = this.#camera.position.clone().sub(this.#controls.target).multiplyScalar(factor);
    this.#camera.position.copy(this.#controls.target).add(offset);
    this.#controls.update();
    this.invalidate();
  }

  /** Looks at `centre` from `distance` along the (unnormalised) `direction`. */
  lookAt(centre, distance, direction) {
    this.#camera.position.copy(centre).add(direction.clone().normalize().multiplyScalar(distance));
    this.#camera.near = distance / 100;
    this.#camera.far = distance * 100;
    this.#camera.updateProjectionMatrix();
    this.#controls.target.copy(centre);
    this.#controls.update();
    this.invalidate();
  }
}
