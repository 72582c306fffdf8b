// A bar-and-hinge relaxation of a FOLD file, the check a physics consumer such as Origami
// Simulator makes (Ghassaei et al., "Fast, Interactive Origami Simulation using GPU
// Computation", 2018): the flat crease pattern is driven towards its edges_foldAngle by stiff
// bars and angular hinges, integrated explicitly, and compared with the file's own folded frame.
// Written for the tests, on the CPU, in plain JavaScript.

/** Origami Simulator's defaults, in its normalised units (the sheet scaled to a bounding
 * sphere of radius 1, node mass 1). */
export const simulatorDefaults = Object.freeze({
  axialStiffness: 20, // EA: a bar's k is EA / L0
  creaseStiffness: 0.7, // a mountain or valley hinge's k is L0 * this
  facetStiffness: 0.7, // a flat triangulation diagonal's k is L0 * this
  dampingRatio: 0.45, // zeta of the bars' c = 2 zeta sqrt(k m)
  timeStepSafety: 0.9, // dt = safety / (2 pi f_max) over the bars
});

const kDegPerRad = 180 / Math.PI;

/** The length over the width of a triangle: its longest side over the triangle's height on that
 * side, (longest side)^2 / (2 area). 1.15 for an equilateral triangle, Infinity for a degenerate
 * one. Corners are [x, y] or [x, y, z] points. */
export function triangleRatio(a, b, c) {
  const [ab, ac, bc] = [sub3(b, a), sub3(c, a), sub3(c, b)];
  const longestSquared = Math.max(dot(ab, ab), dot(ac, ac), dot(bc, bc));
  const doubleArea = Math.hypot(...cross(ab, ac));
  return doubleArea > 0 ? longestSquared / doubleArea : Infinity;
}

/** The largest triangleRatio over a FOLD frame's triangles (vertices_coords, faces_vertices). */
export function worstTriangleRatio(verticesCoords, facesVertices) {
  let worst = 0;
  for (const [a, b, c] of facesVertices) {
    worst = Math.max(worst, triangleRatio(verticesCoords[a], verticesCoords[b], verticesCoords[c]));
  }
  return worst;
}

/**
 * The simulation mesh of a FOLD document whose file_frames[0] is its folded form. Its nodes are
 * the folded frame's vertices, so a crease-pattern vertex on a cut is one node per side of the
 * cut whether or not frame 0 already splits it; the folded faces correspond to frame 0's faces
 * corner by corner, which gives each node its flat position and each edge its frame-0 edge.
 * Throws on a document the mesh cannot be built from (non-triangular or mismatched faces,
 * corners of one node with different flat positions, an edge missing from frame 0, a
 * non-manifold or inconsistently oriented edge, a floor patch that is not where the folded
 * frame has it).
 * @returns {{nodeCount: number, flatMm: Float64Array, foldedMm: Float64Array,
 *   pinned: Uint8Array, bars: {a: Int32Array, b: Int32Array},
 *   hinges: {wing1: Int32Array, wing2: Int32Array, start: Int32Array, end: Int32Array,
 *     targetDeg: Float64Array, isCrease: Uint8Array}, sheetDiagonalMm: number}}
 *   flatMm and foldedMm are xyz per node in the card frame (x along the fold, y up the back,
 *   z out along the floor); the flat sheet lies on the floor plane. pinned marks the floor
 *   patch. A hinge runs from start to end as the face holding wing2 goes round it; isCrease
 *   marks mountain and valley folds, the other hinges being flat triangulation diagonals.
 */
export function buildBarHingeMesh(fold) {
  const folded = fold.file_frames?.[0];
  if (!folded) throw new Error('the FOLD file has no folded frame (file_frames[0])');
  const flatFaces = fold.faces_vertices, foldedFaces = folded.faces_vertices;
  if (flatFaces.length !== foldedFaces.length) {
    throw new Error(`frame 0 has ${flatFaces.length} faces, the folded frame ${foldedFaces.length}`);
  }
  const nodeCount = folded.vertices_coords.length;
  const foldedMm = Float64Array.from(folded.vertices_coords.flat());
  const faces = new Int32Array(3 * foldedFaces.length);
  // At 90 degrees the floor patch maps plan (x, u) to (x, 0, -u): in this placement the floor
  // patch's flat position is its folded position, so pinning it leaves nothing to align.
  const flatMm = new Float64Array(3 * nodeCount).fill(NaN);
  const flatVertexOfNode = new Int32Array(nodeCount).fill(-1);
  foldedFaces.forEach((corners, f) => {
    if (corners.length !== 3 || flatFaces[f].length !== 3) throw new Error(`face ${f} is not a triangle`);
    corners.forEach((node, k) => {
      const [x, u] = fold.vertices_coords[flatFaces[f][k]];
      faces[3 * f + k] = node;
      if (flatVertexOfNode[node] < 0) {
        flatVertexOfNode[node] = flatFaces[f][k];
        flatMm.set([x, 0, -u], 3 * node);
      } else if (Math.abs(flatMm[3 * node] - x) + Math.abs(flatMm[3 * node + 2] + u) > 1e-9) {
        throw new Error(`folded vertex ${node} is the corner of crease-pattern vertices at different places`);
      }
    });
  });
  const unused = flatVertexOfNode.indexOf(-1);
  if (unused >= 0) throw new Error(`folded vertex ${unused} is on no face`);

  const flatEdgeIndex = new Map(fold.edges_vertices.map(([a, b], e) => [pairKey(a, b), e]));
  // Per mesh edge: its frame-0 edge, and the faces on either side as {face, wing node}, first
  // the face that goes round it from its first to its second node.
  const edges = new Map();
  for (let f = 0; f < foldedFaces.length; f++) {
    for (let k = 0; k < 3; k++) {
      const [from, to, wing] = [0, 1, 2].map((i) => faces[3 * f + (k + i) % 3]);
      const key = pairKey(from, to);
      let edge = edges.get(key);
      if (!edge) {
        const flatEdge = flatEdgeIndex.get(pairKey(flatFaces[f][k], flatFaces[f][(k + 1) % 3]));
        if (flatEdge === undefined) throw new Error(`side ${k} of face ${f} is no edge of frame 0`);
        edge = { from, to, flatEdge, sides: [] };
        edges.set(key, edge);
      } else if (edge.sides.length === 2 || edge.from === from) {
        throw new Error(`edge ${from}-${to} is shared by more than two faces or by faces of opposite orientation`);
      }
      edge.sides.push({ face: f, wing });
    }
  }

  const bars = { a: [], b: [] };
  const hinges = { wing1: [], wing2: [], start: [], end: [], targetDeg: [], isCrease: [] };
  const hingeFaces = []; // [face, face, whether the hinge is a flat triangulation diagonal]
  for (const { from, to, flatEdge, sides } of edges.values()) {
    bars.a.push(from), bars.b.push(to);
    if (sides.length < 2) continue;
    const assignment = fold.edges_assignment[flatEdge];
    if ('BC'.includes(assignment)) throw new Error(`${assignment} edge ${flatEdge} has faces on both sides`);
    // The hinge's start-to-end direction is the one its second face (wing2) goes round it.
    hinges.start.push(to), hinges.end.push(from);
    hinges.wing1.push(sides[0].wing), hinges.wing2.push(sides[1].wing);
    hinges.targetDeg.push(fold.edges_foldAngle?.[flatEdge] ?? 0);
    hinges.isCrease.push('MV'.includes(assignment) ? 1 : 0);
    hingeFaces.push([sides[0].face, sides[1].face, assignment === 'F']);
  }

  const pinned = floorPatchNodes(fold, faces, flatVertexOfNode, hingeFaces);
  for (let node = 0; node < nodeCount; node++) {
    if (!pinned[node]) continue;
    const offMm = Math.hypot(...[0, 1, 2].map((i) => flatMm[3 * node + i] - foldedMm[3 * node + i]));
    if (offMm > 1e-6) throw new Error(`floor vertex ${node} is ${offMm} mm from where the folded frame has it`);
  }

  const xs = fold.vertices_coords.map((p) => p[0]), us = fold.vertices_coords.map((p) => p[1]);
  return {
    nodeCount, flatMm, foldedMm, pinned,
    bars: { a: Int32Array.from(bars.a), b: Int32Array.from(bars.b) },
    hinges: {
      wing1: Int32Array.from(hinges.wing1), wing2: Int32Array.from(hinges.wing2),
      start: Int32Array.from(hinges.start), end: Int32Array.from(hinges.end),
      targetDeg: Float64Array.from(hinges.targetDeg), isCrease: Uint8Array.from(hinges.isCrease),
    },
    sheetDiagonalMm: Math.hypot(Math.max(...xs) - Math.min(...xs), Math.max(...us) - Math.min(...us)),
  };
}

/** The nodes of the floor patch: the faces reachable through flat (F) hinges from a face with a
 * corner on the sheet's bottom-left corner (minimal x and minimal y of the crease pattern). The
 * corner is on the floor and on no fold or cut, and a patch's triangles are joined by F edges
 * only, so this is the floor patch whatever the design. Picking nodes whose flat and folded
 * positions coincide instead could also pick a piece that only happens to lie there, and would
 * take for granted what buildBarHingeMesh checks. */
function floorPatchNodes(fold, faces, flatVertexOfNode, hingeFaces) {
  const faceCount = faces.length / 3;
  const xMin = Math.min(...fold.vertices_coords.map((p) => p[0]));
  const uMin = Math.min(...fold.vertices_coords.map((p) => p[1]));
  const isCorner = (node) => {
    const [x, u] = fold.vertices_coords[flatVertexOfNode[node]];
    return x === xMin && u === uMin;
  };
  const neighbours = Array.from({ length: faceCount }, () => []);
  for (const [f, g, isFlat] of hingeFaces) if (isFlat) neighbours[f].push(g), neighbours[g].push(f);
  const reached = new Uint8Array(faceCount);
  const queue = [];
  for (let f = 0; f < faceCount; f++) {
    if ([0, 1, 2].some((k) => isCorner(faces[3 * f + k]))) reached[f] = 1, queue.push(f);
  }
  if (queue.length === 0) throw new Error('no face has the sheet\'s bottom-left corner');
  while (queue.length) {
    for (const g of neighbours[queue.pop()]) if (!reached[g]) reached[g] = 1, queue.push(g);
  }
  const pinned = new Uint8Array(flatVertexOfNode.length);
  for (let f = 0; f < faceCount; f++) if (reached[f]) for (let k = 0; k < 3; k++) pinned[faces[3 * f + k]] = 1;
  return pinned;
}

/** The signed dihedral angle of every hinge of a mesh at the given node positions (xyz per
 * node), in degrees with FOLD's sign: positive is a valley, 0 flat. */
export function hingeAnglesDeg(mesh, positions) {
  const hingeCount = mesh.hinges.start.length;
  const anglesRad = new Float64Array(hingeCount);
  const unloaded = new Float64Array(hingeCount);
  addHingeForces(positions, mesh.hinges, unloaded, unloaded, 0, new Float64Array(positions.length), anglesRad);
  return anglesRad.map((angle) => angle * kDegPerRad);
}

/**
 * Adds every hinge's force -k (theta - target) dtheta/dp to force and leaves theta, the signed
 * dihedral angle in radians, in anglesRad. Hinge h runs from start to end as the face
 * (start, end, wing2) goes round it; the other face is (end, start, wing1).
 */
function addHingeForces(position, { start, end, wing1, wing2 }, stiffness, targetRad, targetFraction, force,
  anglesRad) {
  for (let h = 0; h < start.length; h++) {
    const s = 3 * start[h], e = 3 * end[h], w1 = 3 * wing1[h], w2 = 3 * wing2[h];
    const sx = position[s], sy = position[s + 1], sz = position[s + 2];
    const ex = position[e] - sx, ey = position[e + 1] - sy, ez = position[e + 2] - sz;
    const r1x = position[w1] - sx, r1y = position[w1 + 1] - sy, r1z = position[w1 + 2] - sz;
    const r2x = position[w2] - sx, r2y = position[w2 + 1] - sy, r2z = position[w2 + 2] - sz;
    // The faces' normals r1 x e and e x r2, each of length |e| times its wing's height h.
    const m1x = r1y * ez - r1z * ey, m1y = r1z * ex - r1x * ez, m1z = r1x * ey - r1y * ex;
    const m2x = ey * r2z - ez * r2y, m2y = ez * r2x - ex * r2z, m2z = ex * r2y - ey * r2x;
    const eSquared = ex * ex + ey * ey + ez * ez, eLength = Math.sqrt(eSquared);
    const sine = ((m1y * m2z - m1z * m2y) * ex + (m1z * m2x - m1x * m2z) * ey + (m1x * m2y - m1y * m2x) * ez) / eLength;
    const theta = Math.atan2(sine, m1x * m2x + m1y * m2y + m1z * m2z);
    anglesRad[h] = theta;
    // The exact gradient (Schenk & Guest): unit normal / h = m |e| / |m|^2 at a wing, and at the
    // hinge's ends the wings' terms shared by where the wings project onto the hinge. The 1/h is
    // what makes a sliver's hinge stiffer than the bars' time step can integrate.
    const torque = -stiffness[h] * (theta - targetFraction * targetRad[h]);
    const g1 = torque * eLength / (m1x * m1x + m1y * m1y + m1z * m1z);
    const g2 = torque * eLength / (m2x * m2x + m2y * m2y + m2z * m2z);
    const s1 = (r1x * ex + r1y * ey + r1z * ez) / eSquared, s2 = (r2x * ex + r2y * ey + r2z * ez) / eSquared;
    const f1x = g1 * m1x, f1y = g1 * m1y, f1z = g1 * m1z, f2x = g2 * m2x, f2y = g2 * m2y, f2z = g2 * m2z;
    force[w1] += f1x, force[w1 + 1] += f1y, force[w1 + 2] += f1z;
    force[w2] += f2x, force[w2 + 1] += f2y, force[w2 + 2] += f2z;
    force[s] -= (1 - s1) * f1x + (1 - s2) * f2x;
    force[s + 1] -= (1 - s1) * f1y + (1 - s2) * f2y;
    force[s + 2] -= (1 - s1) * f1z + (1 - s2) * f2z;
    force[e] -= s1 * f1x + s2 * f2x, force[e + 1] -= s1 * f1y + s2 * f2y, force[e + 2] -= s1 * f1z + s2 * f2z;
  }
}

/**
 * Relaxes a FOLD document's crease pattern towards its fold angles as Origami Simulator does
 * and compares the result with the document's folded frame. The sheet is scaled to a bounding
 * sphere of radius 1 as the simulator scales every pattern it loads, so its stiffnesses and time
 * step apply unchanged; distances are reported back in mm. The floor patch is pinned where it
 * lies in both the flat and the folded card. Throws as buildBarHingeMesh does.
 * @param {object} fold the parsed FOLD document
 * @param {object} [options] simulatorDefaults' fields, and, in the normalised units (sheet
 *   radius 1, node mass 1, the simulator's time): rampTime, the time over which the targets
 *   grow from 0 to full (default 5); maxSteps (default 800000); settledSpeed and settledForce,
 *   the largest node speed and net force below which the sheet has come to rest (defaults 1e-5
 *   and 1e-6: the slowest designs seen creep on for about 250 time units, so at 1e-5 they are
 *   still some 0.4 mm from where they stop).
 * @returns {{converged: boolean, diverged: boolean, steps: number, maxDistanceMm: number,
 *   worstBarStrain: number, worstTriangleRatio: number}} converged: came to rest within
 *   maxSteps; diverged: a coordinate became non-finite or a node moved further than the sheet's
 *   diagonal; maxDistanceMm: the largest distance of a node from its folded-frame position;
 *   worstBarStrain: the largest |L - L0| / L0; worstTriangleRatio: the crease pattern's worst
 *   triangleRatio.
 */
export function relaxFold(fold, options = {}) {
  const mesh = buildBarHingeMesh(fold);
  const ratio = worstTriangleRatio(fold.vertices_coords, fold.faces_vertices);
  return { ...relaxMesh(mesh, options), worstTriangleRatio: ratio };
}

function relaxMesh(mesh, options) {
  const { axialStiffness, creaseStiffness, facetStiffness, dampingRatio, timeStepSafety, rampTime, maxSteps,
    settledSpeed, settledForce } = { ...simulatorDefaults, rampTime: 5, maxSteps: 800000, settledSpeed: 1e-5,
    settledForce: 1e-6, ...options };
  const { nodeCount, pinned } = mesh;
  const radiusMm = boundingSphereRadius(mesh.flatMm);
  const rest = mesh.flatMm.map((value) => value / radiusMm);
  const position = rest.slice(), velocity = new Float64Array(3 * nodeCount), force = new Float64Array(3 * nodeCount);

  // As in the simulator, the time step comes from the bars alone, all of them.
  const restLength = Float64Array.from(mesh.bars.a, (a, i) => distance(rest, a, mesh.bars.b[i]));
  const dt = timeStepSafety / (2 * Math.PI * Math.sqrt(axialStiffness / Math.min(...restLength)));
  // Bars and hinges between pinned nodes only exert forces nobody feels.
  const movingBars = [...restLength.keys()].filter((i) => !pinned[mesh.bars.a[i]] || !pinned[mesh.bars.b[i]]);
  const barA = Int32Array.from(movingBars, (i) => mesh.bars.a[i]);
  const barB = Int32Array.from(movingBars, (i) => mesh.bars.b[i]);
  const barLength = Float64Array.from(movingBars, (i) => restLength[i]);
  const barK = barLength.map((length) => axialStiffness / length);
  const barC = barK.map((k) => 2 * dampingRatio * Math.sqrt(k)); // node mass 1
  const hingeNodes = ['start', 'end', 'wing1', 'wing2'];
  const movingHinges = [...mesh.hinges.start.keys()]
    .filter((h) => hingeNodes.some((role) => !pinned[mesh.hinges[role][h]]));
  const hinges = Object.fromEntries(hingeNodes
    .map((role) => [role, Int32Array.from(movingHinges, (h) => mesh.hinges[role][h])]));
  const hingeK = Float64Array.from(movingHinges, (h) => distance(rest, mesh.hinges.start[h], mesh.hinges.end[h])
    * (mesh.hinges.isCrease[h] ? creaseStiffness : facetStiffness));
  const targetRad = Float64Array.from(movingHinges, (h) => mesh.hinges.targetDeg[h] / kDegPerRad);
  const anglesRad = new Float64Array(movingHinges.length);

  const divergedDistanceSquared = (mesh.sheetDiagonalMm / radiusMm) ** 2;
  const rampSteps = Math.ceil(rampTime / dt);
  let steps = 0, converged = false, diverged = false;
  while (steps < maxSteps && !converged && !diverged) {
    steps++;
    const targetFraction = Math.min(1, steps / rampSteps);
    force.fill(0);
    for (let i = 0; i < barA.length; i++) {
      const a = 3 * barA[i], b = 3 * barB[i];
      const dx = position[b] - position[a], dy = position[b + 1] - position[a + 1], dz = position[b + 2] - position[a + 2];
      const length = Math.sqrt(dx * dx + dy * dy + dz * dz);
      const pull = barK[i] * (length - barLength[i]) / length;
      // The simulator damps the whole relative velocity of a bar's ends, not only along the bar.
      const c = barC[i];
      const fx = pull * dx + c * (velocity[b] - velocity[a]);
      const fy = pull * dy + c * (velocity[b + 1] - velocity[a + 1]);
      const fz = pull * dz + c * (velocity[b + 2] - velocity[a + 2]);
      force[a] += fx, force[a + 1] += fy, force[a + 2] += fz;
      force[b] -= fx, force[b + 1] -= fy, force[b + 2] -= fz;
    }
    addHingeForces(position, hinges, hingeK, targetRad, targetFraction, force, anglesRad);
    // Semi-implicit Euler, the simulator's default integration.
    let maxSpeedSquared = 0, maxForceSquared = 0;
    for (let node = 0; node < nodeCount; node++) {
      if (pinned[node]) continue;
      const x = 3 * node, y = x + 1, z = x + 2;
      const vx = velocity[x] += force[x] * dt, vy = velocity[y] += force[y] * dt, vz = velocity[z] += force[z] * dt;
      position[x] += vx * dt, position[y] += vy * dt, position[z] += vz * dt;
      maxSpeedSquared = Math.max(maxSpeedSquared, vx * vx + vy * vy + vz * vz);
      maxForceSquared = Math.max(maxForceSquared, force[x] * force[x] + force[y] * force[y] + force[z] * force[z]);
      const tx = position[x] - rest[x], ty = position[y] - rest[y], tz = position[z] - rest[z];
      if (!(tx * tx + ty * ty + tz * tz <= divergedDistanceSquared)) diverged = true; // so does NaN
    }
    // The force as well as the speed, so that a node at the turning point of a swing is not
    // taken for one at rest.
    converged = targetFraction === 1 && maxSpeedSquared < settledSpeed ** 2 && maxForceSquared < settledForce ** 2;
  }

  let maxDistanceMm = 0, worstBarStrain = 0;
  for (let node = 0; node < nodeCount; node++) {
    const i = 3 * node;
    const offMm = Math.hypot(...[0, 1, 2].map((axis) => position[i + axis] * radiusMm - mesh.foldedMm[i + axis]));
    maxDistanceMm = Math.max(maxDistanceMm, Number.isFinite(offMm) ? offMm : Infinity);
  }
  restLength.forEach((length, i) => {
    const strain = Math.abs(distance(position, mesh.bars.a[i], mesh.bars.b[i]) / length - 1);
    worstBarStrain = Math.max(worstBarStrain, Number.isFinite(strain) ? strain : Infinity);
  });
  return { converged, diverged, steps, maxDistanceMm, worstBarStrain };
}

/** The radius the simulator scales to 1: the largest distance of a node from the centre of
 * the nodes' bounding box. */
function boundingSphereRadius(positions) {
  const low = [Infinity, Infinity, Infinity], high = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < positions.length; i++) {
    low[i % 3] = Math.min(low[i % 3], positions[i]), high[i % 3] = Math.max(high[i % 3], positions[i]);
  }
  const centre = low.map((value, axis) => (value + high[axis]) / 2);
  let radiusSquared = 0;
  for (let i = 0; i < positions.length; i += 3) {
    const squared = [0, 1, 2].reduce((sum, axis) => sum + (positions[i + axis] - centre[axis]) ** 2, 0);
    radiusSquared = Math.max(radiusSquared, squared);
  }
  return Math.sqrt(radiusSquared);
}

function distance(positions, a, b) {
  return Math.hypot(positions[3 * b] - positions[3 * a], positions[3 * b + 1] - positions[3 * a + 1],
    positions[3 * b + 2] - positions[3 * a + 2]);
}

function pairKey(a, b) {
  return a < b ? `${a},${b}` : `${b},${a}`;
}

function sub3(p, q) {
  return [p[0] - q[0], p[1] - q[1], (p[2] ?? 0) - (q[2] ?? 0)];
}

function dot(p, q) {
  return p[0] * q[0] + p[1] * q[1] + p[2] * q[2];
}

function cross(p, q) {
  return [p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], p[0] * q[1] - p[1] * q[0]];
}
