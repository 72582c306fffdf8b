export type ErrorCode =
  | 'InvalidArgument' | 'BadMagic' | 'BadVersion' | 'Truncated' | 'ParseError' | 'MissingBuffer'
  | 'IndexOutOfRange' | 'NonFiniteVertex' | 'RecursiveNodes' | 'NoScene' | 'NoTriangles'
  | 'TooLarge' | 'UnsupportedFeature' | 'Internal' | 'SolveFailed';

export class PopcardError extends Error {
  readonly code: ErrorCode | string;
}

export interface MeshStats {
  triangleCount: number;
  vertexCount: number;
  partCount: number;
  /** metres (glTF units) */
  boundsMin: [number, number, number];
  boundsMax: [number, number, number];
  largestExtent: number;
  degenerateTrianglesDropped: number;
  warnings: string[];
}

/** Every field is optional; omitted fields keep the engine defaults. Lengths in mm. */
export interface Options {
  /**
   * A card preset's name (cardPresets(); default 'a4'), 'auto' (the preset that prints on A4 in
   * which the model is largest), or an object: a size (a missing length keeps the 'a4'
   * preset's) or a preset, not both, and the paper: a preset name ('cardstock-160', '-200',
   * '-250' (default), '-300')
   */
  card?: string | { preset?: string; widthMm?: number; backHeightMm?: number; floorDepthMm?: number; paper?: string };
  placement?: { yawDeg?: number; tiltDeg?: number; scale?: number; fitMargin?: number };
  maps?: { pitchMm?: number };
  /** construction: 'stairs', 'boxes', or 'auto' (default: both, each also fitted surface first, the card closest to the model kept) */
  design?: {
    minPatchWidthMm?: number;
    gapMm?: number;
    minFoldLengthMm?: number;
    supportWidthMm?: number;
    construction?: 'auto' | 'stairs' | 'boxes';
    /** 'auto' also tries v-structures (non-parallel folds) for slanted faces meeting back and
     *  floor, each kept only when the card passes the checks and scores better (default);
     *  'off': parallel folds only */
    vFolds?: 'off' | 'auto';
  };
  /**
   * the model's colours printed on the card: use 'auto' (default: when the model has colour),
   * true or false; pitchMm the colour image's pixel (0.05..2, default 0.1 = 254 dpi); shading
   * 0..1 bakes light from the normals (default 0); background the sheet where no model shows
   */
  colour?: { use?: 'auto' | boolean; pitchMm?: number; shading?: number; background?: string };
}

/** Whether colours were printed and from what (glTF base colour factor, texture, vertex colours). */
export interface ColourReport {
  used: boolean;
  factor: boolean;
  texture: boolean;
  vertexColours: boolean;
  /** the colour image's pixel, its size, and the pixels showing the model; 0 when not used */
  pitchMm: number;
  columns: number;
  rows: number;
  modelPixels: number;
  /** with colour.use 'auto', why the colours were left off (e.g. too many pixels at that pitch) */
  warning?: string;
}

/** The colour image in plan coordinates: pixel (i, j) covers x originXMm + [i, i+1) pitchMm, u topUMm - [j+1, j) pitchMm. */
export interface ColourMap {
  columns: number;
  rows: number;
  pitchMm: number;
  originXMm: number;
  topUMm: number;
  /** sRGB of the sheet beyond the image */
  background: [number, number, number];
  /** sRGB, 3 bytes per pixel, row 0 at the top */
  rgb: Uint8Array;
}

export interface Maps {
  stats: MeshStats;
  scale: number;
  columns: number;
  rows: number;
  pitchMm: number;
  /** cell (i, j) at j * columns + i, row 0 at the top of the back */
  depthMm: Float32Array;
  segmentOfCell: Int32Array;
  segments: { facing: 'front' | 'up' | 'slanted'; angleDeg: number; cellCount: number; isBase: boolean }[];
}

export interface PlanPatch {
  id: number;
  role: 'back' | 'floor' | 'structure';
  /** plan (x, u) -> 3D at 90 degrees: origin + x * xAxis + u * uAxis, mm */
  frame: { origin: number[]; xAxis: number[]; uAxis: number[] };
  /** x, u pairs in mm */
  outer: Float64Array;
  holes: Float64Array[];
}

export interface Plan {
  widthMm: number;
  backHeightMm: number;
  floorDepthMm: number;
  patches: PlanPatch[];
  folds: { a: [number, number]; b: [number, number]; patchA: number; patchB: number; kind: 'mountain' | 'valley' }[];
  cuts: Float64Array[];
  holes: Float64Array[];
}

/** One line of a grade: a stable code and a sentence for a visitor. */
export interface GradeNote {
  code: string;
  text: string;
}

/**
 * The engine's verdict on how much the card looks like its model (engine grade.h; the CLI's
 * --report JSON has the same object). A card that fails a check is never 'good'.
 */
export interface Grade {
  level: 'good' | 'fair' | 'poor';
  /** nothing or almost nothing of the model pops up: a 'poor' card that is an error, not a template (score 0) */
  blank: boolean;
  /** likeness, a whole number 0..100 (100 minus the weighted fidelity mismatch, times the share of the model on the card) */
  score: number;
  /**
   * why, the reasons that set the level first; codes: 'blankCard', 'notFoldable', 'notStable',
   * 'modelDoesNotFit', 'modelClipped', 'modelTooSmall', 'weakPieces', 'partsLeftOut',
   * 'partsShownBadly', 'curvedSurfacesStepped', 'outlineDiffers', 'shapeDiffers'
   */
  reasons: GradeNote[];
  /** what to try, each once; codes: 'fitCard', 'largerScale', 'largerCard', 'turnModel', 'finerDetail', 'heavierPaper' */
  tips: GradeNote[];
}

export interface DesignReport {
  foldable: boolean;
  stable: boolean;
  patchCount: number;
  foldCount: number;
  cutCount: number;
  totalCutLengthMm: number;
  totalFoldLengthMm: number;
  narrowestPatchMm: number;
  shortestFoldMm: number;
  /** x-strips the card was sliced into */
  stripCount: number;
  legCount: number;
  beamCount: number;
  fallbackStripCount: number;
  holeCount: number;
  /** strength analysis of the returned plan (plate bending of every structure patch) */
  weakThresholdMm: number;
  weakCount: number;
  weakBeforeCorrection: number;
  strengthenedCount: number;
  /** plan cells whose plane the added supports changed */
  strengthenedCells: number;
  /** every structure patch's largest deflection standing and lying, mm (strength() has the fields) */
  strength: { patchId: number; standingMaxMm: number; lyingMaxMm: number; weak: boolean }[];
  /** the sheet designed on, mm */
  card: { widthMm: number; backHeightMm: number; floorDepthMm: number };
  /** mean over the model's segments of at least w_min squared (as below) of the share of their
   *  cells a patch shows within gapMm, percent; each segment counts once (Auto's score uses it) */
  featuresShownPercent: number;
  /** model segments smaller than w_min squared (w_min: the larger of minPatchWidthMm and
   *  minFoldLengthMm) that no patch shows over half their cells (segmentation specks no patch
   *  could be), and their plan area in mm²; they are counted here, not listed in `changes` */
  specksNotShown: number;
  specksNotShownMm2: number;
  /** the construction kept */
  construction: 'stairs' | 'boxes';
  /** the surface-miss cost its fit used, mm: 3 by default, 12 when Auto kept the surface-first fit */
  surfaceMissCostMm: number;
  /** the front weight its fit used: 2 by default, 1 when Auto kept the surface-first fit */
  frontWeight: number;
  /** the strip gap its fit used, mm: 3 by default, 10 when Auto kept a card fitted to beat the naive one */
  stripGapMm: number;
  /** Auto only: the card beats the naive height-field card on surface, both contours and cuts */
  beatsBaseline: boolean;
  /** how unlike its model the card is (mismatchScore, design.h): percent points of the fidelity
   *  metrics, the front contour and the features not shown twice, half a point per cut; 0 is a
   *  perfect card without cuts, lower is better; Auto keeps the card with the least */
  mismatchScore: number;
  /** how much the card looks like its model, why, and what to try */
  grade: Grade;
  /**
   * where the model stands on the card: modelToCardMm is the 4 x 4 matrix (16 numbers,
   * column-major as in glTF) from the model's scene coordinates to card mm at 90 degrees
   * (x along the central fold, y up the back, z out along the floor)
   */
  placement: {
    modelToCardMm: number[];
    /** how much of the closed card's bound (height + depth) or of its width the model reaches, percent */
    boundUsedPercent: number;
    /** the preset the card was designed on, null for a card given by its size */
    cardPreset: string | null;
    /** the preset was picked for the model (options.card 'auto') */
    cardPresetAuto: boolean;
  };
  /** the card against the model (engine fidelity.h): percent differences, 0 = exact */
  fidelity: {
    volumeDifferencePercent: number;
    surfaceDifferencePercent: number;
    meanDepthErrorMm: number;
    contourDifferenceFrontPercent: number;
    /** intersection over union of the model's and the card's silhouettes, 0..1 (1 = same outline) */
    silhouetteAgreementFront: number;
    silhouetteAgreement45: number;
    contourDifference45Percent: number;
  };
  /** what the designer changed or gave up; segmentId is the model segment for 'dropped' and 'flattened', else -1 */
  changes: DesignChange[];
  colour: ColourReport;
  /** design.vFolds 'auto': the v-structures on the card (changes of kind 'vStructure') and the
   *  plan area of their cut-outs that is see-through at 45 degrees, mm² */
  vStructureCount: number;
  exposedHoleAreaMm2: number;
  /** design.vFolds 'auto': slanted regions that did not become v-structures, with why */
  vCandidates: DesignChange[];
}

/** A change of the design report (engine design.h DesignChange; the CLI's --report spells it the same). */
export interface DesignChange {
  kind: 'dropped' | 'flattened' | 'leg' | 'beam' | 'fallback' | 'hole' | 'strengthened' | 'sill' | 'vStructure';
  xMinMm: number;
  xMaxMm: number;
  segmentId: number;
  reason: string;
}

export interface Paper {
  name: string;
  thicknessMm: number;
  weightGsm: number;
  bendingStiffnessNm: number;
  poissonRatio: number;
}

/** One structure patch's bending; the field is the worse of standing and lying, mm. */
export interface PatchStrength {
  patchId: number;
  standingMaxMm: number;
  lyingMaxMm: number;
  weak: boolean;
  /** no fold holds it (always weak) */
  unsupported: boolean;
  /** node (c, r) at plan (originXMm + c * pitchMm, originUMm + r * pitchMm), index r * columns + c */
  originXMm: number;
  originUMm: number;
  pitchMm: number;
  columns: number;
  rows: number;
  /** NaN off the patch */
  deflectionMm: Float32Array;
}

export interface StrengthReport {
  paper: Paper;
  thresholdMm: number;
  weakCount: number;
  worstDeflectionMm: number;
  patches: PatchStrength[];
}

/** A design stage that starts now and the share of the run before it (0..1, growing; 'done' is 1). */
export interface DesignProgress {
  stage: 'load' | 'place' | 'maps' | 'segment' | 'slice' | 'stabilise' | 'checks' | 'strength' | 'refit' | 'compare' | 'done';
  fraction: number;
}

export type ExportFormat = 'pdf' | 'svg' | 'cut-svg' | 'dxf' | 'fold' | 'glb';

/** The opening motion sampled from 0 to 180 degrees (motion(), openFold()). */
export interface Motion {
  anglesDeg: Float64Array;
  /** plan.patches order */
  patchIds: Int32Array;
  /** per angle, per patch: rotation row-major (9) and translation mm (3) from the 90-degree place; NaN where there is no configuration */
  poses: Float32Array;
  /** the sampled range around 90 degrees where the plan has a configuration */
  openFromDeg: number;
  openToDeg: number;
  /** the engine's reason the motion stops short, or '' */
  lockMessage: string;
}

/** checkPlan's verdict on a FOLD file, as `popcard check` gives it. */
export interface FoldVerdict {
  /** the parallel rules decided it; otherwise the general ones */
  parallel: boolean;
  foldable: boolean;
  stable: boolean;
  degreesOfFreedom: number;
  movablePatches: Int32Array;
  /** folds: indices into plan.folds */
  violations: { kind: string; message: string; patchIds: Int32Array; folds: Int32Array }[];
}

export interface CardPreset {
  name: string;
  label: string;
  widthMm: number;
  backHeightMm: number;
  floorDepthMm: number;
}

export interface Popcard {
  /** the card presets options.card names, the default ('a4') first */
  cardPresets(): CardPreset[];
  loadGltf(bytes: Uint8Array | ArrayBuffer): MeshStats;
  meshFromArrays(positions: Float32Array, indices?: Uint32Array): MeshStats;
  analyse(bytes: Uint8Array | ArrayBuffer, options?: Options): Maps;
  analyseArrays(positions: Float32Array, indices: Uint32Array, options?: Options): Maps;
  design(bytes: Uint8Array | ArrayBuffer, options?: Options, onProgress?: (progress: DesignProgress) => void): { stats: MeshStats; report: DesignReport; plan: Plan };
  /** colours: linear RGBA per vertex, 0..1 (OBJ/PLY vertex or material colours) */
  designArrays(positions: Float32Array, indices: Uint32Array, options?: Options, onProgress?: (progress: DesignProgress) => void, colours?: Float32Array): { stats: MeshStats; report: DesignReport; plan: Plan };
  strength(): StrengthReport;
  /** the colour map of the last design, null when it prints none */
  colourMap(): ColourMap | null;
  /** colour: false leaves the colours off the PDF, print SVG and GLB; marks: PDF registration marks; layout: 'page' puts the cutting SVG on the print's page */
  exportFile(format: ExportFormat, options?: { title?: string; page?: 'a4' | 'letter'; angleDeg?: number; foldCuts?: 'c' | 'split'; colour?: boolean; marks?: boolean; layout?: 'card' | 'page' }): Uint8Array;
  /** reads a FOLD file (with or without a folded frame) and decides it; its plan stands in for the last design */
  openFold(text: string | Uint8Array | ArrayBuffer, stepDeg?: number): { plan: Plan; verdict: FoldVerdict; motion: Motion | null; motionMessage: string };
  /** the last design's motion every stepDeg (default 2) */
  motion(stepDeg?: number): Motion;
  /** the engine's poseAt on the last design: 12 numbers per patch as in Motion.poses */
  poseAt(angleDeg: number): Float64Array;
  dispose(): void;
}

export function createPopcard(options?: { wasmBinary?: ArrayBuffer | Uint8Array; wasmUrl?: string }): Promise<Popcard>;
