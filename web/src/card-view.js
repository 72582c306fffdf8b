// The designed card in 3D at any opening angle. Patches are triangulated once in plan
// coordinates; each frame maps their 90-degree points through the closed-form fold motion of
// spec 1.2, M(x, y, z) = (x, y + z cos t, z sin t), the same formula as the engine's poseAt,
// and updates the position buffers in place.
import * as THREE from 'three';
import { OrbitScene } from './orbit-scene.js';

const MM = 0.001;  // scene units are metres
const FRONT_COLOUR = 0xfbf8f1;  // card stock, printed side
const BACK_COLOUR = 0xd8cfbf;   // the unprinted side, a shade darker so the two read apart
const LINE_COLOURS = { mountain: 0xc0392b, valley: 0x2e6bd1, outline: 0x4a4036 };

function mapFrame(frame, x, u) {
  return [
    frame.origin[0] + x * frame.xAxis[0] + u * frame.uAxis[0],
    frame.origin[1] + x * frame.xAxis[1] + u * frame.uAxis[1],
    frame.origin[2] + x * frame.xAxis[2] + u * frame.uAxis[2],
  ];
}

function ringPoints(flat) {
  const points = [];
  for (let i = 0; i < flat.length; i += 2) points.push(new THREE.Vector2(flat[i], flat[i + 1]));
  return points;
}

/**
 * Positions (mm, 90 degrees) of a patch's triangles and outline segments, and texture
 * coordinates of the triangles on the whole sheet (u = back top at v = 1), so one image of the
 * plan can colour every patch (the overlays).
 */
function patchGeometry(patch, plan) {
  const outer = ringPoints(patch.outer);
  const holes = (patch.holes ?? []).map(ringPoints);
  const triangles = THREE.ShapeUtils.triangulateShape(outer, holes);
  const all = outer.concat(...holes);
  const open = [], uv = [];
  const sheetHeight = plan.backHeightMm + plan.floorDepthMm;
  for (const triangle of triangles)
    for (const index of triangle) {
      open.push(...mapFrame(patch.frame, all[index].x, all[index].y));
      uv.push(all[index].x / plan.widthMm, (all[index].y + plan.floorDepthMm) / sheetHeight);
    }
  const outline = [];
  for (const ring of [outer, ...holes])
    for (let k = 0; k < ring.length; k++) {
      const a = ring[k], b = ring[(k + 1) % ring.length];
      outline.push(...mapFrame(patch.frame, a.x, a.y), ...mapFrame(patch.frame, b.x, b.y));
    }
  return { open: new Float32Array(open), uv: new Float32Array(uv), outline: new Float32Array(outline) };
}

/** Writes M_angle(open) into `target` (both xyz mm arrays), scaled to scene units. */
function foldTo(open, target, angleDeg) {
  const t = (angleDeg * Math.PI) / 180, c = Math.cos(t), s = Math.sin(t);
  for (let i = 0; i < open.length; i += 3) {
    target[i] = open[i] * MM;
    target[i + 1] = (open[i + 1] + open[i + 2] * c) * MM;
    target[i + 2] = open[i + 2] * s * MM;
  }
}

export class CardView {
  #view;
  #group = null;
  #parts = [];  // {open, attribute, geometry}
  #angleDeg = 90;
  #materials = [];
  #surface = null;  // a CanvasTexture of the plan drawn over the paper, or null

  constructor(canvas) {
    this.#view = new OrbitScene(canvas, 0xeee9df,
      { sky: 0xffffff, ground: 0x9a8e7c, hemisphere: 1.6, sun: 1.4, sunPosition: [-0.6, 1.2, 1.5] });
  }

  /** Shows a plan (the engine's design().plan) at the current opening angle. */
  show(plan) {
    if (this.#group) this.#view.scene.remove(this.#group);
    this.#group = new THREE.Group();
    this.#parts = [];
    const front = new THREE.MeshStandardMaterial({ color: FRONT_COLOUR, roughness: 0.9, side: THREE.FrontSide });
    const back = new THREE.MeshStandardMaterial({ color: BACK_COLOUR, roughness: 0.9, side: THREE.BackSide });
    this.#materials = [[front, FRONT_COLOUR], [back, BACK_COLOUR]];
    this.#applySurface();
    const outlineMaterial = new THREE.LineBasicMaterial({ color: LINE_COLOURS.outline });
    for (const patch of plan.patches) {
      const { open, uv, outline } = patchGeometry(patch, plan);
      // Triangles wind counter-clockwise in plan coordinates, so the front face is the side
      // the plan's u x x normal points to; flip the winding when that is not the printed side.
      const geometry = new THREE.BufferGeometry();
      const attribute = new THREE.BufferAttribute(new Float32Array(open.length), 3);
      geometry.setAttribute('position', attribute);
      geometry.setAttribute('uv', new THREE.BufferAttribute(uv, 2));
      const mesh = new THREE.Group();
      mesh.add(new THREE.Mesh(geometry, front), new THREE.Mesh(geometry, back));
      this.#parts.push({ open, attribute, geometry });
      const lines = new THREE.BufferGeometry();
      const lineAttribute = new THREE.BufferAttribute(new Float32Array(outline.length), 3);
      lines.setAttribute('position', lineAttribute);
      this.#parts.push({ open: outline, attribute: lineAttribute, geometry: lines });
      this.#group.add(mesh, new THREE.LineSegments(lines, outlineMaterial));
    }
    for (const fold of plan.folds) {
      const patch = plan.patches.find((p) => p.id === fold.patchA);
      if (!patch) continue;
      const open = new Float32Array([...mapFrame(patch.frame, ...fold.a), ...mapFrame(patch.frame, ...fold.b)]);
      const geometry = new THREE.BufferGeometry();
      const attribute = new THREE.BufferAttribute(new Float32Array(6), 3);
      geometry.setAttribute('position', attribute);
      this.#parts.push({ open, attribute, geometry });
      const material = new THREE.LineBasicMaterial({ color: LINE_COLOURS[fold.kind] ?? LINE_COLOURS.outline });
      this.#group.add(new THREE.LineSegments(geometry, material));
    }
    this.#view.scene.add(this.#group);
    this.setAngle(this.#angleDeg);
    this.#frame(plan);
  }

  /**
   * Paints the paper with an image of the whole flat sheet (x right, u up, edge to edge), e.g.
   * the overlays' plan canvas; null restores plain card stock. Call again after repainting it.
   */
  setSurface(canvas) {
    // A texture's storage keeps the size of its first upload: a resized canvas needs a new one.
    const surface = this.#surface;
    if (surface && surface.image === canvas && surface.userData.size === `${canvas.width}x${canvas.height}`) {
      surface.needsUpdate = true;
    } else {
      surface?.dispose();
      this.#surface = canvas ? new THREE.CanvasTexture(canvas) : null;
      if (this.#surface) {
        this.#surface.colorSpace = THREE.SRGBColorSpace;
        this.#surface.userData.size = `${canvas.width}x${canvas.height}`;
      }
    }
    this.#applySurface();
  }

  #applySurface() {
    for (const [material, colour] of this.#materials) {
      material.map = this.#surface;
      material.color.set(this.#surface ? 0xffffff : colour);
      material.needsUpdate = true;
    }
    this.#view.invalidate();
  }

  /** Opening angle in degrees: 0 closed, 90 standing, 180 flat. */
  setAngle(angleDeg) {
    this.#angleDeg = angleDeg;
    for (const part of this.#parts) {
      foldTo(part.open, part.attribute.array, angleDeg);
      part.attribute.needsUpdate = true;
      part.geometry.computeBoundingSphere();
      if (part.geometry.index === null && part.open.length % 9 === 0) part.geometry.computeVertexNormals();
    }
    this.#view.invalidate();
  }

  // Frames the pop-up structure rather than the whole sheet: a small model on a wide card
  // would otherwise be a speck. The card's edges still show around it.
  #frame(plan) {
    const box = new THREE.Box3();
    for (const patch of plan.patches) {
      if (patch.role !== 'structure') continue;
      for (let i = 0; i < patch.outer.length; i += 2)
        box.expandByPoint(new THREE.Vector3(...mapFrame(patch.frame, patch.outer[i], patch.outer[i + 1])).multiplyScalar(MM));
    }
    const height = Math.max(plan.backHeightMm, plan.floorDepthMm) * MM;
    if (box.isEmpty()) box.set(new THREE.Vector3(0, 0, 0), new THREE.Vector3(plan.widthMm * MM, height, height));
    const distance = Math.max(box.getSize(new THREE.Vector3()).length() * 2.4, height * 1.6);
    this.#view.lookAt(box.getCenter(new THREE.Vector3()), distance, new THREE.Vector3(-0.35, 0.55, 1));
  }
}
