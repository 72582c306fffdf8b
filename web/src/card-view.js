// The designed card in 3D at any opening angle. Patches are triangulated once in plan
// coordinates and placed at 90 degrees; every vertex carries its patch's index, and the
// vertex shader moves it by its patch's rigid pose at the current angle, read from a small
// float texture (one row of three texels per patch). The poses are the engine's motion
// (motion.h, sampled by the worker, interpolated in patch-motion.js), the same for parallel
// and non-parallel cards; a frame uploads patches x 48 bytes and nothing else (rewriting every
// vertex each frame held the fold animation under 50 fps).
import * as THREE from 'three';
import { DESIGN_DIRECTION, FIRST_DIRECTION, OrbitScene } from './orbit-scene.js';
import { PatchMotion, POSE_FLOATS, standingStill } from './patch-motion.js';

const MM = 0.001;  // scene units are metres
const FRONT_COLOUR = 0xfbf8f1;  // card stock, printed side
const BACK_COLOUR = 0xd8cfbf;   // the unprinted side, a shade darker so the two read apart
const LINE_COLOURS = { mountain: 0xc0392b, valley: 0x2e6bd1, outline: 0x4a4036 };
const FLAGGED_COLOUR = 0xff8a00;  // folds the checks name, on both sides of the crease
const FLAGGED_WIDTH_MM = 1.5;
const FLAGGED_LIFT_MM = 0.3;      // off the paper, on both faces, so the paper does not hide it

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
function patchGeometry(patch, plan, index) {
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
  return {
    open: new Float32Array(open), uv: new Float32Array(uv), outline: new Float32Array(outline),
    index: new Float32Array(open.length / 3).fill(index), outlineIndex: new Float32Array(outline.length / 3).fill(index),
  };
}

// Whether plan point (x, u) is inside a ring (flat x, u pairs), by the crossing count.
function insideRing(flat, x, u) {
  let inside = false;
  for (let i = 0, j = flat.length - 2; i < flat.length; j = i, i += 2) {
    const [xi, ui, xj, uj] = [flat[i], flat[i + 1], flat[j], flat[j + 1]];
    if ((ui > u) !== (uj > u) && x < xi + ((u - ui) * (xj - xi)) / (uj - ui)) inside = !inside;
  }
  return inside;
}

// A fold the checks flag, drawn as a band FLAGGED_WIDTH_MM wide on each of its two patches
// (on the side where the patch's paper is), lifted off both faces: {open, index} as for patches.
function flaggedBands(fold, plan, indexOf) {
  const [ax, au] = fold.a, [bx, bu] = fold.b;
  const length = Math.hypot(bx - ax, bu - au);
  if (length === 0) return null;
  const open = [], index = [];
  for (const id of [fold.patchA, fold.patchB]) {
    const patch = plan.patches[indexOf.get(id)];
    if (!patch) continue;
    let nx = -(bu - au) / length, nu = (bx - ax) / length;
    if (!insideRing(patch.outer, (ax + bx) / 2 + nx * 0.05, (au + bu) / 2 + nu * 0.05)) nx = -nx, nu = -nu;
    const w = FLAGGED_WIDTH_MM;
    const corners = [[ax, au], [bx, bu], [bx + nx * w, bu + nu * w], [ax, au], [bx + nx * w, bu + nu * w], [ax + nx * w, au + nu * w]];
    const f = patch.frame;
    const normal = new THREE.Vector3(...f.xAxis).cross(new THREE.Vector3(...f.uAxis));
    for (const side of [1, -1])
      for (const [x, u] of side > 0 ? corners : corners.slice().reverse()) {
        const p = mapFrame(f, x, u);
        open.push(p[0] + side * FLAGGED_LIFT_MM * normal.x, p[1] + side * FLAGGED_LIFT_MM * normal.y, p[2] + side * FLAGGED_LIFT_MM * normal.z);
        index.push(indexOf.get(id));
      }
  }
  return { open: new Float32Array(open), index: new Float32Array(index) };
}

// Makes a material place each vertex by its patch's pose (the texture's row patchIndex:
// texels (R0, t.x), (R1, t.y), (R2, t.z), metres) before anything else sees the position.
function posedByPatch(material, poses) {
  material.onBeforeCompile = (shader) => {
    shader.uniforms.patchPoses = { value: poses };
    shader.vertexShader = `uniform highp sampler2D patchPoses;
attribute float patchIndex;
mat4 patchPose() {
  int row = int(patchIndex + 0.5);
  vec4 r0 = texelFetch(patchPoses, ivec2(0, row), 0);
  vec4 r1 = texelFetch(patchPoses, ivec2(1, row), 0);
  vec4 r2 = texelFetch(patchPoses, ivec2(2, row), 0);
  return mat4(r0.x, r1.x, r2.x, 0.0, r0.y, r1.y, r2.y, 0.0, r0.z, r1.z, r2.z, 0.0, r0.w, r1.w, r2.w, 1.0);
}
${shader.vertexShader}`
      .replace('void main() {', 'void main() {\nmat4 pose = patchPose();')
      .replace('#include <beginnormal_vertex>', '#include <beginnormal_vertex>\nobjectNormal = mat3(pose) * objectNormal;')
      .replace('#include <begin_vertex>', '#include <begin_vertex>\ntransformed = (pose * vec4(transformed, 1.0)).xyz;');
  };
  material.customProgramCacheKey = () => 'posed-by-patch';
  return material;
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

// The closed and the flat card are shown a hair open (sin t = 1e-3, a tenth of a millimetre
// per 10 cm): every sheet in one plane would shade in speckles, and this keeps their order.
const EDGE_DEG = (Math.asin(1e-3) * 180) / Math.PI;

function posedGeometry(openMm, index) {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', positions(openMm));
  geometry.setAttribute('patchIndex', new THREE.BufferAttribute(index, 1));
  return geometry;
}

export class CardView {
  #view;
  #group = null;
  #angleDeg = 90;
  #materials = [];
  #surface = null;  // a CanvasTexture of the plan drawn over the paper, or null
  #colour = null;   // a CanvasTexture of the model's colours on the printed side, or null
  #framing = null;  // {centre, distance} of the pop-up structure
  #direction = FIRST_DIRECTION;
  #motion = null;   // PatchMotion of the plan on show
  #poses = null;    // DataTexture: 3 texels per patch, one row each
  #pose = null;     // Float64Array: the poses at #angleDeg, mm (POSE_FLOATS per patch)
  #outline = null;  // {open: Float32Array mm at 90 degrees, index}: for pointsMm()

  constructor(canvas) {
    this.#view = new OrbitScene(canvas, 0xeee9df,
      { sky: 0xffffff, ground: 0x9a8e7c, hemisphere: 1.6, sun: 1.4, sunPosition: [-0.6, 1.2, 1.5] });
  }

  /**
   * Shows a plan (the engine's design().plan) at the current opening angle, moving as `motion`
   * (the engine's motion() of that plan; null: it stands still at 90 degrees). `flaggedFolds`:
   * indices into plan.folds to mark (the folds a check names). `wholeSheet` frames the whole
   * card rather than what pops up (a crease pattern, where every fold matters).
   */
  show(plan, motion, { flaggedFolds = [], wholeSheet = false } = {}) {
    if (this.#group) this.#view.scene.remove(this.#group);
    this.#poses?.dispose();
    this.#motion = new PatchMotion(motion ?? standingStill(plan.patches.length));
    const count = Math.max(1, plan.patches.length);
    this.#poses = new THREE.DataTexture(new Float32Array(count * 12), 3, count, THREE.RGBAFormat, THREE.FloatType);
    this.#poses.magFilter = this.#poses.minFilter = THREE.NearestFilter;
    this.#pose = new Float64Array(plan.patches.length * POSE_FLOATS);
    this.#group = new THREE.Group();
    const front = posedByPatch(new THREE.MeshLambertMaterial({ color: FRONT_COLOUR, side: THREE.FrontSide }), this.#poses);
    const back = posedByPatch(new THREE.MeshLambertMaterial({ color: BACK_COLOUR, side: THREE.BackSide }), this.#poses);
    this.#materials = [[front, FRONT_COLOUR, true], [back, BACK_COLOUR, false]];
    this.#applySurface();
    // One geometry per material: a software renderer pays per draw call, and a card has
    // hundreds of patches and folds.
    const paper = [], uvs = [], paperIndex = [], edges = [], edgeIndex = [];
    const creases = { mountain: [[], []], valley: [[], []] };
    const indexOf = new Map(plan.patches.map((patch, k) => [patch.id, k]));
    for (const [k, patch] of plan.patches.entries()) {
      const { open, uv, outline, index, outlineIndex } = patchGeometry(patch, plan, k);
      paper.push(open);
      uvs.push(uv);
      paperIndex.push(index);
      edges.push(outline);
      edgeIndex.push(outlineIndex);
    }
    for (const fold of plan.folds) {
      const k = indexOf.get(fold.patchA);
      if (k === undefined) continue;
      const frame = plan.patches[k].frame;
      const [lines, index] = creases[fold.kind] ?? [edges, edgeIndex];
      lines.push(new Float32Array([...mapFrame(frame, ...fold.a), ...mapFrame(frame, ...fold.b)]));
      index.push(new Float32Array([k, k]));
    }
    const sheet = posedGeometry(concatenate(paper), concatenate(paperIndex));
    sheet.setAttribute('uv', new THREE.BufferAttribute(concatenate(uvs), 2));
    sheet.computeVertexNormals();
    this.#group.add(new THREE.Mesh(sheet, front), new THREE.Mesh(sheet, back));
    this.#outline = { open: concatenate(edges), index: concatenate(edgeIndex) };
    for (const [[lines, index], colour] of [[[edges, edgeIndex], LINE_COLOURS.outline],
      [creases.mountain, LINE_COLOURS.mountain], [creases.valley, LINE_COLOURS.valley]]) {
      const material = posedByPatch(new THREE.LineBasicMaterial({ color: colour }), this.#poses);
      this.#group.add(new THREE.LineSegments(posedGeometry(concatenate(lines), concatenate(index)), material));
    }
    const bands = flaggedFolds.map((k) => plan.folds[k] && flaggedBands(plan.folds[k], plan, indexOf)).filter(Boolean);
    if (bands.length > 0) {
      const material = posedByPatch(new THREE.MeshBasicMaterial({ color: FLAGGED_COLOUR, side: THREE.DoubleSide }), this.#poses);
      const geometry = posedGeometry(concatenate(bands.map((b) => b.open)), concatenate(bands.map((b) => b.index)));
      this.#group.add(new THREE.Mesh(geometry, material));
    }
    // The bounds at 90 degrees do not hold at other angles: nothing is culled.
    this.#group.traverse((object) => { object.frustumCulled = false; });
    this.#view.scene.add(this.#group);
    this.setAngle(this.#angleDeg);
    this.#frame(plan, wholeSheet);
  }

  /** The range of opening angles the card on show has a configuration in, and why not beyond. */
  get openRange() {
    const motion = this.#motion;
    return motion ? { fromDeg: motion.openFromDeg, toDeg: motion.openToDeg, lockMessage: motion.lockMessage } : null;
  }

  /** Every patch's pose on show (POSE_FLOATS per patch, plan.patches order, mm), for checks. */
  patchPoses() {
    return this.#pose ? Array.from(this.#pose) : [];
  }

  /** The outline vertices as they are on show, mm (x, y, z each), for checks. */
  pointsMm() {
    const { open, index } = this.#outline ?? { open: [], index: [] };
    const out = [];
    for (let v = 0; v < index.length; v++) {
      const o = index[v] * POSE_FLOATS, p = this.#pose;
      const [x, y, z] = [open[3 * v], open[3 * v + 1], open[3 * v + 2]];
      for (let row = 0; row < 3; row++)
        out.push(p[o + 3 * row] * x + p[o + 3 * row + 1] * y + p[o + 3 * row + 2] * z + p[o + 9 + row]);
    }
    return out;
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

  /**
   * Opening angle in degrees: 0 closed, 90 standing, 180 flat; a card whose motion stops short
   * (openRange) shows the nearest angle it reaches.
   */
  setAngle(angleDeg) {
    this.#angleDeg = angleDeg;
    if (this.#group) {
      this.#motion.at(Math.min(180 - EDGE_DEG, Math.max(EDGE_DEG, angleDeg)), this.#pose);
      const texels = this.#poses.image.data;
      for (let k = 0; k < this.#pose.length / POSE_FLOATS; k++)
        for (let row = 0; row < 3; row++) {
          const o = k * POSE_FLOATS, t = (k * 3 + row) * 4;
          texels[t] = this.#pose[o + 3 * row];
          texels[t + 1] = this.#pose[o + 3 * row + 1];
          texels[t + 2] = this.#pose[o + 3 * row + 2];
          texels[t + 3] = this.#pose[o + 9 + row] * MM;
        }
      this.#poses.needsUpdate = true;
    }
    this.#view.invalidate();
  }

  // Frames the pop-up structure rather than the whole sheet: a small model on a wide card
  // would otherwise be a speck. The card's edges still show around it.
  #frame(plan, wholeSheet) {
    const box = new THREE.Box3();
    for (const patch of plan.patches) {
      if (patch.role !== 'structure' || wholeSheet) continue;
      for (let i = 0; i < patch.outer.length; i += 2)
        box.expandByPoint(new THREE.Vector3(...mapFrame(patch.frame, patch.outer[i], patch.outer[i + 1])).multiplyScalar(MM));
    }
    const height = Math.max(plan.backHeightMm, plan.floorDepthMm) * MM;
    if (box.isEmpty()) box.set(new THREE.Vector3(0, 0, 0), new THREE.Vector3(plan.widthMm * MM, height, height));
    // The whole sheet fills the view; a pop-up structure keeps the card's edges around it.
    const distance = Math.max(box.getSize(new THREE.Vector3()).length() * (wholeSheet ? 1.4 : 2.4), height * 1.6);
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
