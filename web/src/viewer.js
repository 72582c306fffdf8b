// The three.js view of the loaded model, seen from the side the card view shows (and turned as
// the card's placement turns it), so the two views compare at a glance.
import * as THREE from 'three';
import { localGltfLoader } from './model-input.js';
import { DESIGN_DIRECTION, FIRST_DIRECTION, OrbitScene } from './orbit-scene.js';

export class ModelViewer {
  #view;
  #model = null;
  #pivot = null;  // turns the model about its centre, as the placement's turn does
  #turnDeg = 0;
  #distance = 1;
  #direction = FIRST_DIRECTION;
  #loader = localGltfLoader();

  constructor(canvas) {
    this.#view = new OrbitScene(canvas, 0xf7f4ee,
      { sky: 0xfff6e8, ground: 0x6b5a48, hemisphere: 1.1, sun: 1.6, sunPosition: [-1, 2, 3] });
  }

  /** The model on show (a three.js object), or null. */
  get object() {
    return this.#model;
  }

  /** A glTF/GLB model given as an ArrayBuffer, as three.js objects to show. */
  async parse(buffer) {
    return (await this.#loader.parseAsync(buffer, '')).scene;
  }

  /** Shows a glTF/GLB model given as an ArrayBuffer; resolves once it is in the scene. */
  async show(buffer) {
    this.showObject(await this.parse(buffer));
  }

  /** Shows a model already decoded into three.js objects (OBJ, STL, PLY, compressed glTF). */
  showObject(object) {
    if (this.#pivot) this.#view.scene.remove(this.#pivot);
    this.#model = object;
    this.#model.traverse((node) => {
      if (node.isMesh && !node.material?.map && !node.userData.popcardMaterial) {
        node.material = new THREE.MeshStandardMaterial({ color: 0xc98a4b, roughness: 0.75, side: THREE.DoubleSide });
        node.userData.popcardMaterial = true;
      }
    });
    const inner = new THREE.Group();
    inner.add(object);
    const box = new THREE.Box3().setFromObject(inner);
    inner.position.copy(box.getCenter(new THREE.Vector3())).negate();
    this.#pivot = new THREE.Group();
    this.#pivot.add(inner);
    this.#pivot.rotation.y = (this.#turnDeg * Math.PI) / 180;
    this.#view.scene.add(this.#pivot);
    this.#distance = (box.getSize(new THREE.Vector3()).length() || 1) * 1.8;
    this.#view.lookAt(new THREE.Vector3(), this.#distance, this.#direction);
  }

  /** Turns the model about the vertical as the placement does (degrees, right-handed about +Y). */
  setTurn(turnDeg) {
    this.#turnDeg = turnDeg;
    if (this.#pivot) this.#pivot.rotation.y = (turnDeg * Math.PI) / 180;
    this.#view.invalidate();
  }

  /** Looks from the design direction (the front, 45 degrees down) when `at45`, else as at first. */
  viewFrom45(at45 = true) {
    this.#direction = at45 ? DESIGN_DIRECTION : FIRST_DIRECTION;
    this.#view.lookAt(new THREE.Vector3(), this.#distance, this.#direction);
  }
}
