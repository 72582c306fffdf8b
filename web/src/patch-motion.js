// The card's opening motion between the engine's samples (wasm motion(): every patch's rigid
// motion from its 90-degree place, every few degrees from 0 to 180). Between two samples each
// patch turns by the spherical interpolation of the two rotations (a patch turns about a fixed
// hinge at a steady rate over a short step, which slerp follows) and moves by the linear
// interpolation of the two translations. Exact at the samples; no engine call per frame.

export const POSE_FLOATS = 12;  // rotation row-major (9), translation mm (3)

// The unit quaternion [x, y, z, w] of a row-major rotation matrix r (9 numbers at offset o),
// by the largest of the four diagonal combinations (Shepperd's method), which keeps it exact.
function quaternionOf(r, o) {
  const m00 = r[o], m01 = r[o + 1], m02 = r[o + 2], m10 = r[o + 3], m11 = r[o + 4], m12 = r[o + 5];
  const m20 = r[o + 6], m21 = r[o + 7], m22 = r[o + 8];
  const trace = m00 + m11 + m22;
  if (trace > 0) {
    const s = 2 * Math.sqrt(trace + 1);
    return [(m21 - m12) / s, (m02 - m20) / s, (m10 - m01) / s, s / 4];
  }
  if (m00 > m11 && m00 > m22) {
    const s = 2 * Math.sqrt(1 + m00 - m11 - m22);
    return [s / 4, (m01 + m10) / s, (m02 + m20) / s, (m21 - m12) / s];
  }
  if (m11 > m22) {
    const s = 2 * Math.sqrt(1 + m11 - m00 - m22);
    return [(m01 + m10) / s, s / 4, (m12 + m21) / s, (m02 - m20) / s];
  }
  const s = 2 * Math.sqrt(1 + m22 - m00 - m11);
  return [(m02 + m20) / s, (m12 + m21) / s, s / 4, (m10 - m01) / s];
}

// Spherical interpolation of unit quaternions a and b at f in [0, 1], the short way round.
function slerp(a, b, f) {
  let dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  const sign = dot < 0 ? -1 : 1;
  dot *= sign;
  let wa = 1 - f, wb = f * sign;
  if (dot < 1 - 1e-9) {
    const angle = Math.acos(dot), sine = Math.sin(angle);
    wa = Math.sin((1 - f) * angle) / sine;
    wb = (Math.sin(f * angle) / sine) * sign;
  }
  const q = [0, 1, 2, 3].map((k) => wa * a[k] + wb * b[k]);
  const norm = Math.hypot(...q);
  return q.map((v) => v / norm);
}

// Writes the row-major rotation of unit quaternion q at out[o..o+8].
function writeRotation([x, y, z, w], out, o) {
  out[o] = 1 - 2 * (y * y + z * z); out[o + 1] = 2 * (x * y - z * w); out[o + 2] = 2 * (x * z + y * w);
  out[o + 3] = 2 * (x * y + z * w); out[o + 4] = 1 - 2 * (x * x + z * z); out[o + 5] = 2 * (y * z - x * w);
  out[o + 6] = 2 * (x * z - y * w); out[o + 7] = 2 * (y * z + x * w); out[o + 8] = 1 - 2 * (x * x + y * y);
}

export class PatchMotion {
  #angles;
  #poses;
  #quaternions;  // per sample and patch
  #patchCount;

  /** motion: the engine's {anglesDeg, patchIds, poses, openFromDeg, openToDeg, lockMessage}. */
  constructor(motion) {
    this.#angles = Array.from(motion.anglesDeg);
    this.#poses = motion.poses;
    this.#patchCount = motion.patchIds.length;
    this.openFromDeg = motion.openFromDeg;
    this.openToDeg = motion.openToDeg;
    this.lockMessage = motion.lockMessage;
    this.#quaternions = this.#angles.map((_, sample) => Array.from({ length: this.#patchCount }, (__, patch) =>
      quaternionOf(this.#poses, (sample * this.#patchCount + patch) * POSE_FLOATS)));
  }

  get patchCount() {
    return this.#patchCount;
  }

  /** The angle the card can show nearest to angleDeg (the motion may stop short of 0 or 180). */
  clamp(angleDeg) {
    return Math.min(this.openToDeg, Math.max(this.openFromDeg, angleDeg));
  }

  /**
   * Every patch's pose at angleDeg (clamped), POSE_FLOATS per patch in plan.patches order,
   * written to `out` (a Float32Array or Float64Array of patchCount * POSE_FLOATS).
   */
  at(angleDeg, out = new Float64Array(this.#patchCount * POSE_FLOATS)) {
    const angle = this.clamp(angleDeg);
    const angles = this.#angles;
    let i = 0;
    while (i + 2 < angles.length && angles[i + 1] <= angle) i++;
    const f = Math.min(1, Math.max(0, (angle - angles[i]) / (angles[i + 1] - angles[i])));
    for (let patch = 0; patch < this.#patchCount; patch++) {
      const a = (i * this.#patchCount + patch) * POSE_FLOATS, b = a + this.#patchCount * POSE_FLOATS;
      const o = patch * POSE_FLOATS;
      // At a sample, its pose as it is (its neighbour may be an angle without a configuration).
      if (f === 0 || f === 1) {
        for (let k = 0; k < POSE_FLOATS; k++) out[o + k] = this.#poses[(f === 0 ? a : b) + k];
        continue;
      }
      writeRotation(slerp(this.#quaternions[i][patch], this.#quaternions[i + 1][patch], f), out, o);
      for (let k = 9; k < 12; k++) out[o + k] = (1 - f) * this.#poses[a + k] + f * this.#poses[b + k];
    }
    return out;
  }
}

/** A motion that stands still at 90 degrees (the identity for every patch), for a plan without one. */
export function standingStill(patchCount) {
  const poses = new Float32Array(2 * patchCount * POSE_FLOATS);
  for (let k = 0; k < 2 * patchCount; k++) poses.set([1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0], k * POSE_FLOATS);
  return { anglesDeg: [90, 90.0001], patchIds: new Int32Array(patchCount), poses, openFromDeg: 90, openToDeg: 90, lockMessage: '' };
}
