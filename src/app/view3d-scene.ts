/**
 * The 3D view's scene and its renderer, run in a Web Worker (view3d-worker.ts) on the panel's
 * canvas transferred as an OffscreenCanvas. Without a GPU, WebGL is drawn by SwiftShader and
 * every new image is read back for the compositor; on the page's main thread that read-back
 * blocked the frame for as long as the render took (hundreds of ms on a loaded 2-core machine).
 * Here it blocks only this worker. The panel (view-3d.ts) owns the camera controls and the
 * telemetry and sends the scene's inputs; this side draws at most once per animation frame,
 * only when they changed, and spaces renders by their own cost so the view never takes more
 * than about a quarter of a core.
 *
 * Scene units are 1000 km; the frames and turns are described in view-3d.ts.
 */
import * as THREE from 'three';
import { drawEquirectangular } from './earth-map.js';

export const EARTH_RADIUS = 6.378137;

/** Offsets into SceneMessage.state (one Float64Array, so a message allocates little). */
export const S = {
  /** Camera position (3) and quaternion (x, y, z, w). */
  camera: 0,
  /** Earth rotation angle about the scene's y (GMST), rad. */
  earth: 7,
  /** Unit vector to the Sun, scene frame. */
  sun: 8,
  /** 1 when the stage is shown. */
  stageVisible: 11,
  /** Stage position (ECI, scene units) and its body-to-ECI quaternion (x, y, z, w). */
  stage: 12,
  length: 19,
} as const;

export type ToView3d =
  | { readonly type: 'init'; readonly canvas: OffscreenCanvas; readonly width: number; readonly height: number; readonly dpr: number }
  | { readonly type: 'resize'; readonly width: number; readonly height: number; readonly dpr: number }
  | SceneMessage;

export interface SceneMessage {
  readonly type: 'scene';
  readonly state: Float64Array;
  /** Trail points (ECI, scene units, x y z …) to append; resetTrail first clears the trail. */
  readonly trail: Float32Array | null;
  readonly resetTrail: boolean;
}

/** Renders spaced by at least this many times their own cost (and 60 Hz at most). */
const COST_FACTOR = 4;
const MIN_GAP_MS = 1000 / 60;
const MAX_GAP_MS = 500;

export class Scene3d {
  private readonly renderer: THREE.WebGLRenderer;
  private readonly scene = new THREE.Scene();
  private readonly camera = new THREE.PerspectiveCamera(45, 1.6, 0.05, 2000);
  private readonly earth: THREE.Mesh;
  private readonly eci = new THREE.Group();
  private readonly stage = makeStage();
  private readonly sun = new THREE.DirectionalLight(0xffffff, 2.2);
  private readonly sunArrow: THREE.ArrowHelper;
  private readonly sunDir = new THREE.Vector3();
  private readonly trail: THREE.Line;
  private trailPositions = new Float32Array(3 * 4096);
  private trailCount = 0;
  private dirty = true;
  private nextAt = 0;
  private readonly pixel = new Uint8Array(4);

  constructor(canvas: OffscreenCanvas, width: number, height: number, dpr: number) {
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true });
    this.renderer.setClearColor(0x05080b);
    this.resize(width, height, dpr);
    this.earth = new THREE.Mesh(new THREE.SphereGeometry(EARTH_RADIUS, 72, 48), new THREE.MeshPhongMaterial({ map: earthTexture(), shininess: 8 }));
    this.eci.rotation.x = -Math.PI / 2;
    this.eci.add(this.stage);
    const trailGeometry = new THREE.BufferGeometry();
    trailGeometry.setAttribute('position', new THREE.BufferAttribute(this.trailPositions, 3));
    trailGeometry.setDrawRange(0, 0);
    this.trail = new THREE.Line(trailGeometry, new THREE.LineBasicMaterial({ color: 0xff8a65 }));
    this.trail.frustumCulled = false;
    this.eci.add(this.trail);
    this.sunArrow = new THREE.ArrowHelper(new THREE.Vector3(1, 0, 0), new THREE.Vector3(), EARTH_RADIUS * 1.9, 0xffd54f, 0.9, 0.45);
    // A dim ambient light, so the night side shows a terminator and is still readable.
    this.scene.add(this.earth, this.eci, this.sun, this.sunArrow, new THREE.AmbientLight(0xffffff, 0.22), stars());
  }

  receive(msg: ToView3d): void {
    if (msg.type === 'resize') this.resize(msg.width, msg.height, msg.dpr);
    else if (msg.type === 'scene') this.apply(msg);
    this.dirty = true;
  }

  /** Renders in an animation frame if something changed and it is time; true while a change still waits. */
  frame(now: number): boolean {
    if (!this.dirty) return false;
    if (now < this.nextAt) return true;
    this.dirty = false;
    const t0 = performance.now();
    this.renderer.render(this.scene, this.camera);
    // Reading one pixel waits for the render to finish: its cost, measured.
    const gl = this.renderer.getContext();
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, this.pixel);
    this.nextAt = t0 + Math.min(MAX_GAP_MS, Math.max(MIN_GAP_MS, COST_FACTOR * (performance.now() - t0)));
    return false;
  }

  private resize(width: number, height: number, dpr: number): void {
    this.renderer.setPixelRatio(dpr);
    this.renderer.setSize(Math.max(1, width), Math.max(1, height), false);
    this.camera.aspect = width / Math.max(1, height);
    this.camera.updateProjectionMatrix();
  }

  private apply(msg: SceneMessage): void {
    const s = msg.state;
    this.camera.position.set(s[S.camera]!, s[S.camera + 1]!, s[S.camera + 2]!);
    this.camera.quaternion.set(s[S.camera + 3]!, s[S.camera + 4]!, s[S.camera + 5]!, s[S.camera + 6]!);
    this.earth.rotation.y = s[S.earth]!;
    this.sunDir.set(s[S.sun]!, s[S.sun + 1]!, s[S.sun + 2]!);
    this.sun.position.copy(this.sunDir).multiplyScalar(100);
    this.sunArrow.setDirection(this.sunDir);
    this.stage.visible = s[S.stageVisible] === 1;
    this.stage.position.set(s[S.stage]!, s[S.stage + 1]!, s[S.stage + 2]!);
    this.stage.quaternion.set(s[S.stage + 3]!, s[S.stage + 4]!, s[S.stage + 5]!, s[S.stage + 6]!);
    if (msg.resetTrail) this.trailCount = 0;
    if (msg.trail) this.extendTrail(msg.trail);
  }

  private extendTrail(points: Float32Array): void {
    while (3 * this.trailCount + points.length > this.trailPositions.length) this.growTrail();
    this.trailPositions.set(points, 3 * this.trailCount);
    this.trailCount += points.length / 3;
    const attr = this.trail.geometry.getAttribute('position') as THREE.BufferAttribute;
    attr.needsUpdate = true;
    this.trail.geometry.setDrawRange(0, this.trailCount);
  }

  private growTrail(): void {
    const bigger = new Float32Array(this.trailPositions.length * 2);
    bigger.set(this.trailPositions);
    this.trailPositions = bigger;
    this.trail.geometry.setAttribute('position', new THREE.BufferAttribute(bigger, 3));
  }
}

/** A stage of two tanks' length, a nozzle at −x; ~300 km long so it shows at orbit scale. */
function makeStage(): THREE.Group {
  const g = new THREE.Group();
  const metal = new THREE.MeshPhongMaterial({ color: 0xd8dee3, shininess: 60 });
  const tank = new THREE.Mesh(new THREE.CylinderGeometry(0.055, 0.055, 0.26, 24).rotateZ(-Math.PI / 2), metal);
  const dome = new THREE.Mesh(new THREE.SphereGeometry(0.055, 24, 12, 0, 2 * Math.PI, 0, Math.PI / 2).rotateZ(-Math.PI / 2).translate(0.13, 0, 0), metal);
  const nozzle = new THREE.Mesh(
    new THREE.ConeGeometry(0.045, 0.1, 24, 1, true).rotateZ(-Math.PI / 2).translate(-0.18, 0, 0),
    new THREE.MeshPhongMaterial({ color: 0x8d6e63, side: THREE.DoubleSide }),
  );
  g.add(tank, dome, nozzle);
  g.visible = false;
  return g;
}

function earthTexture(): THREE.CanvasTexture<OffscreenCanvas> {
  const c = new OffscreenCanvas(2048, 1024);
  drawEquirectangular(c.getContext('2d')!, 0, 0, c.width, c.height, {
    ocean: '#123a5a',
    land: '#3d6b45',
    coast: '#d7e6dc',
    graticule: '#ffffff30',
    lineWidth: 1.4,
  });
  const t = new THREE.CanvasTexture(c);
  t.colorSpace = THREE.SRGBColorSpace;
  return t;
}

/** A fixed star field: a backdrop that makes the camera's motion readable. */
function stars(): THREE.Points {
  const n = 1500;
  const p = new Float32Array(3 * n);
  let seed = 7;
  const rnd = () => ((seed = (seed * 16807) % 2147483647) / 2147483647) * 2 - 1;
  const v = new THREE.Vector3();
  for (let i = 0; i < n; i++) {
    v.set(rnd(), rnd(), rnd()).normalize().multiplyScalar(900);
    p.set([v.x, v.y, v.z], 3 * i);
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(p, 3));
  return new THREE.Points(g, new THREE.PointsMaterial({ color: 0x8899aa, size: 1.2, sizeAttenuation: false }));
}
