// The designed card in 3D at any opening angle. Patches are triangulated once in plan
// coordinates and placed at 90 degrees; the closed-form fold motion of spec 1.2,
// M(x, y, z) = (x, y + z cos t, z sin t), the same formula as the engine's poseAt, is linear and
// the same for every point, so an angle is one matrix on the whole card: nothing is uploaded
// per frame (rewriting every vertex each frame held the fold animation under 50 fps).
import * as THREE from 'three';
import { DESIGN_DIRECTION, FIRST_DIRECTION, OrbitScene } from './orbit-scene.js';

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

function concatenate(arrays) {
  const out = new Float32Array(arrays.reduce((sum, array) => sum + array.length, 0));
  let offset = 0;
  for (const array of arrays) out.set(array, offset), (offset += array.length);
  return out;
}

/** Scene units from mm; a geometry's positions at 90 degrees, as scene units. */
function positions(openMm) {
  return new THREE.BufferAttribute(openMm.map((v) => v * MM), 3);
}

// sin t is kept off zero: the closed and the flat card would make the matrix singular, and the
// lighting's normal matrix is its inverse transpose. 1e-3 is a tenth of a millimetre per 10 cm.
const MIN_SINE = 1e-3;

export class CardView {
  #view;
  #group = null;
  #angleDeg = 90;
  #materials = [];
  #surface = null;  // a CanvasTexture of the plan drawn over the paper, or null
  #colour = null;   // a CanvasTexture of the model's colours on the printed side, or null
  #framing = null;  // {centre, distance} of the pop-up structure
  #direction = FIRST_DIRECTION;

  constructor(canvas) {
    this.#view = new OrbitScene(canvas, 0xeee9df,
      { sky: 0xffffff, ground: 0x9a8e7c, hemisphere: 1.6, sun: 1.4, sunPosition: [-0.6, 1.2, 1.5] });
  }

  /** Shows a plan (the engine's design().plan) at the current opening angle. */
  show(plan) {
    if (this.#group) this.#view.scene.remove(this.#group);
    this.#group = new THREE.Group();
    this.#group.matrixAutoUpdate = false;  // setAngle sets the fold matrix
    const front = new THREE.MeshLambertMaterial({ color: FRONT_COLOUR, side: THREE.FrontSide });
    const back = new THREE.MeshLambertMaterial({ color: BACK_COLOUR, side: THREE.BackSide });
    this.#materials = [[front, FRONT_COLOUR, true], [back, BACK_COLOUR, false]];
    this.#applySurface();
    // One geometry per material: a software renderer pays per draw call, and a card has
    // hundreds of patches and folds.
    const paper = [], uvs = [], edges = [];
    const creases = { mountain: [], valley: [] };
    for (const patch of plan.patches) {
      const { open, uv, outline } = patchGeometry(patch, plan);
      paper.push(open);
      uvs.push(uv);
      edges.push(outline);
    }
    for (const fold of plan.folds) {
      const patch = plan.patches.find((p) => p.id === fold.patchA);
      if (!patch) continue;
      (creases[fold.kind] ?? edges).push(new Float32Array([...mapFrame(patch.frame, ...fold.a), ...mapFrame(patch.frame, ...fold.b)]));
    }
    const sheet = new THREE.BufferGeometry();
    sheet.setAttribute('position', positions(concatenate(paper)));
    sheet.setAttribute('uv', new THREE.BufferAttribute(concatenate(uvs), 2));
    sheet.computeVertexNormals();
    this.#group.add(new THREE.Mesh(sheet, front), new THREE.Mesh(sheet, back));
    for (const [lines, colour] of [[edges, LINE_COLOURS.outline], [creases.mountain, LINE_COLOURS.mountain],
      [creases.valley, LINE_COLOURS.valley]]) {
      const geometry = new THREE.BufferGeometry();
      geometry.setAttribute('position', positions(concatenate(lines)));
      this.#group.add(new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ color: colour })));
    }
    // The bounds at 90 degrees do not hold at other angles: nothing is culled.
    this.#group.traverse((object) => { object.frustumCulled = false; });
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

  /**
   * Prints the model's colours on the card's printed side: a canvas of the whole flat sheet
   * (colour-surface.js), or null for plain card stock. An overlay (setSurface) shows over it;
   * the reverse stays card colour.
   */
  setColour(canvas) {
    this.#colour?.dispose();
    this.#colour = canvas ? new THREE.CanvasTexture(canvas) : null;
    if (this.#colour) this.#colour.colorSpace = THREE.SRGBColorSpace;
    this.#applySurface();
  }

  #applySurface() {
    for (const [material, colour, printed] of this.#materials) {
      const map = this.#surface ?? (printed ? this.#colour : null);
      material.map = map;
      material.color.set(map ? 0xffffff : colour);
      material.needsUpdate = true;
    }
    this.#view.invalidate();
  }

  /** Opening angle in degrees: 0 closed, 90 standing, 180 flat. */
  setAngle(angleDeg) {
    this.#angleDeg = angleDeg;
    if (this.#group) {
      const t = (angleDeg * Math.PI) / 180;
      const sine = Math.max(Math.sin(t), MIN_SINE);
      // Row by row: x stays, y gains z cos t, z becomes z sin t.
      this.#group.matrix.set(1, 0, 0, 0, 0, 1, Math.cos(t), 0, 0, 0, sine, 0, 0, 0, 0, 1);
      this.#group.matrixWorldNeedsUpdate = true;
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
    this.#framing = { centre: box.getCenter(new THREE.Vector3()), distance };
    this.#view.lookAt(this.#framing.centre, distance, this.#direction);
  }

  /**
   * Looks from the design direction (the front, 45 degrees down, where the plan is the model's
   * image) when `at45`, otherwise from the first view's direction; later cards keep it.
   */
  viewFrom45(at45 = true) {
    this.#direction = at45 ? DESIGN_DIRECTION : FIRST_DIRECTION;
    if (this.#framing) this.#view.lookAt(this.#framing.centre, this.#framing.distance, this.#direction);
  }
}
