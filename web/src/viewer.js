// The three.js view of the loaded model, seen from the front and above.
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { OrbitScene } from './orbit-scene.js';

export class ModelViewer {
  #view;
  #model = null;
  #loader = new GLTFLoader();

  constructor(canvas) {
    this.#view = new OrbitScene(canvas, 0xf7f4ee,
      { sky: 0xfff6e8, ground: 0x6b5a48, hemisphere: 1.1, sun: 1.6, sunPosition: [1, 2, 3] });
  }

  /** Shows a glTF/GLB model given as an ArrayBuffer; resolves once it is in the scene. */
  async show(buffer) {
    const gltf = await this.#loader.parseAsync(buffer, '');
    this.showObject(gltf.scene);
  }

  /** Shows a model already decoded into three.js objects (OBJ, STL, PLY, compressed glTF). */
  showObject(object) {
    if (this.#model) this.#view.scene.remove(this.#model);
    this.#model = object;
    this.#model.traverse((node) => {
      if (node.isMesh && !node.material?.map) {
        node.material = new THREE.MeshStandardMaterial({ color: 0xc98a4b, roughness: 0.75, side: THREE.DoubleSide });
      }
    });
    this.#view.scene.add(this.#model);
    const box = new THREE.Box3().setFromObject(this.#model);
    const size = box.getSize(new THREE.Vector3()).length() || 1;
    // The 45-degree view from the front and above: the view in which the flat plan is drawn.
    this.#view.lookAt(box.getCenter(new THREE.Vector3()), size * 1.8, new THREE.Vector3(0.35, 0.75, 1.0));
  }
}
