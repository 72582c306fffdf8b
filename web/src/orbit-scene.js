// A canvas with a lit three.js scene, an orbit camera that follows the canvas size, and a
// render loop that draws when the camera moved or invalidate() was called: what the model
// view and the card view share. Whoever changes the scene calls invalidate().
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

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
