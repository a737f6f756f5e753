/**
 * The 3D view (the Celestia stand-in). Scene units are 1000 km. three.js is y-up; the `eci`
 * group turns ECI (z north) into the scene by −90° about x, so ECI x stays x, ECI z becomes y
 * and ECI y becomes −z. The Earth turns about the scene's y (= ECI z) by GMST; its texture is
 * the equirectangular Natural Earth map, lon 0 on the sphere's +x at GMST 0. The stage (tank and
 * nozzle, not to scale) sits at its ECI position, its long axis along body x, turned by the
 * body-to-ECI quaternion.
 */
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { drawEquirectangular } from './earth-map.js';
import { isoStamp } from './download.js';
import { attitudeFromState, gmst, sunDirection } from './orbit-math.js';
import type { Panel, PanelFrame } from './panels.js';
import type { TelemetryStore } from './telemetry-store.js';

const UNIT_M = 1e6;
const EARTH_RADIUS = 6.378137;
/** Least distance between two trail points (scene units): bounds the trail's size. */
const TRAIL_STEP = 0.02;
/**
 * New telemetry moves the stage at most every `placeEvery` ms (the camera follows the mouse
 * every frame). The interval adapts: when the frame after a render came late, it grows; when
 * frames are on time, it shrinks back. A software-rendered WebGL context (no GPU) would
 * otherwise take the page's frame rate down; with a GPU it settles at every other frame.
 */
const PLACE_MS = { min: 33, max: 500 };
const LATE_FRAME_MS = 24;

interface StateColumns {
  readonly pos: readonly number[];
  readonly vel: readonly number[];
  /** w, x, y, z, when the data carries the attitude. */
  readonly quat?: readonly number[];
}

export class View3dPanel implements Panel {
  private readonly renderer: THREE.WebGLRenderer;
  private readonly scene = new THREE.Scene();
  private readonly camera = new THREE.PerspectiveCamera(45, 1.6, 0.05, 2000);
  private readonly controls: OrbitControls;
  private readonly earth: THREE.Mesh;
  private readonly eci = new THREE.Group();
  private readonly stage = makeStage();
  private readonly sun = new THREE.DirectionalLight(0xffffff, 2.2);
  private readonly trail: THREE.Line;
  private trailPositions = new Float32Array(3 * 4096);
  private trailCount = 0;
  private trailRows = 0;
  private readonly note = document.createElement('div');
  private readonly follow: HTMLInputElement;
  private drawnVersion = -1;
  private epoch = -1;
  private needsRender = true;
  private nextPlaceAt = 0;
  private placeEvery = PLACE_MS.min;
  private lastDrawAt = 0;
  private renderedLastFrame = false;
  /** Whether the camera has been put near the stage since the data source (re)started. */
  private placed = false;

  constructor(frame: PanelFrame) {
    this.renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(devicePixelRatio);
    this.renderer.setClearColor(0x05080b);
    const canvas = this.renderer.domElement;
    canvas.dataset['testid'] = 'view3d-canvas';
    canvas.setAttribute('role', 'img');
    canvas.setAttribute('aria-label', '3D view of the Earth and the stage');
    canvas.tabIndex = 0;
    this.note.className = 'overlay-text';
    this.note.dataset['testid'] = 'view3d-time';
    const tools = document.createElement('label');
    tools.className = 'view3d-tools';
    this.follow = document.createElement('input');
    this.follow.type = 'checkbox';
    this.follow.checked = true;
    this.follow.dataset['testid'] = 'view3d-follow';
    tools.append(this.follow, 'Follow the stage');
    frame.body.append(canvas, this.note, tools);

    this.earth = new THREE.Mesh(new THREE.SphereGeometry(EARTH_RADIUS, 96, 64), new THREE.MeshPhongMaterial({ map: earthTexture(), shininess: 8 }));
    this.eci.rotation.x = -Math.PI / 2;
    this.eci.add(this.stage);
    const trailGeometry = new THREE.BufferGeometry();
    trailGeometry.setAttribute('position', new THREE.BufferAttribute(this.trailPositions, 3));
    trailGeometry.setDrawRange(0, 0);
    this.trail = new THREE.Line(trailGeometry, new THREE.LineBasicMaterial({ color: 0xff8a65 }));
    this.trail.frustumCulled = false;
    this.eci.add(this.trail);
    this.scene.add(this.earth, this.eci, this.sun, new THREE.AmbientLight(0xffffff, 0.35), stars());

    this.camera.position.set(14, 8, 18);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.enableDamping = true;
    this.controls.minDistance = 0.3;
    this.controls.maxDistance = 400;
    this.controls.listenToKeyEvents(canvas);
    this.controls.addEventListener('change', () => (this.needsRender = true));
    this.follow.addEventListener('change', () => (this.needsRender = true));
  }

  resize(width: number, height: number): void {
    this.renderer.setSize(Math.max(1, width), Math.max(1, height));
    this.camera.aspect = width / Math.max(1, height);
    this.camera.updateProjectionMatrix();
    this.needsRender = true;
  }

  draw(store: TelemetryStore): void {
    if (store.epoch !== this.epoch) {
      this.epoch = store.epoch;
      this.trailCount = 0;
      this.trailRows = 0;
      this.placed = false;
    }
    const now = performance.now();
    if (this.renderedLastFrame) {
      const late = now - this.lastDrawAt > LATE_FRAME_MS;
      this.placeEvery = late ? Math.min(PLACE_MS.max, this.placeEvery * 1.5) : Math.max(PLACE_MS.min, this.placeEvery * 0.95);
    }
    this.lastDrawAt = now;
    this.renderedLastFrame = false;
    if (store.version !== this.drawnVersion && now >= this.nextPlaceAt) {
      this.drawnVersion = store.version;
      this.nextPlaceAt = now + this.placeEvery;
      this.place(store);
      this.needsRender = true;
    }
    this.controls.update();
    if (!this.needsRender) return;
    this.needsRender = false;
    this.renderedLastFrame = true;
    this.renderer.render(this.scene, this.camera);
  }

  dispose(): void {
    this.controls.dispose();
    this.renderer.dispose();
  }

  private place(store: TelemetryStore): void {
    const cols = stateColumns(store);
    const i = store.length - 1;
    if (!cols || i < 0) {
      this.stage.visible = false;
      this.note.textContent = cols ? 'Waiting for data…' : 'No 22_Structure scPositionX/Y/Z in the data';
      return;
    }
    const timeMs = store.times[i]! * 1000;
    this.earth.rotation.y = gmst(timeMs);
    const s = sunDirection(timeMs);
    this.sun.position.set(s[0] * 100, s[2] * 100, -s[1] * 100);

    const at = (c: readonly number[], row: number) => c.map((k) => store.column(k)[row]!);
    const r = at(cols.pos, i);
    if (!r.every(Number.isFinite)) return;
    const previous = this.stage.getWorldPosition(new THREE.Vector3());
    this.stage.visible = true;
    this.stage.position.set(r[0]! / UNIT_M, r[1]! / UNIT_M, r[2]! / UNIT_M);
    const q = cols.quat ? at(cols.quat, i) : undefined;
    if (q && q.every(Number.isFinite)) this.stage.quaternion.set(q[1]!, q[2]!, q[3]!, q[0]!);
    else {
      const [x, y, z, w] = attitudeFromState(r, at(cols.vel, i));
      this.stage.quaternion.set(x, y, z, w);
    }
    this.extendTrail(store, cols.pos);
    const now = this.stage.getWorldPosition(new THREE.Vector3());
    if (!this.placed) {
      // First sight: behind the stage, looking at it and past it at the Earth.
      this.placed = true;
      const out = now.clone().normalize();
      this.camera.position.copy(now).addScaledVector(out, 9).add(new THREE.Vector3(0, 3, 0));
      this.controls.target.copy(now);
    } else if (this.follow.checked) {
      // Carry the camera with the stage, its offset turned as the stage's direction from the
      // Earth turns: what the user framed (the stage, the Earth behind it) stays framed.
      const turn = new THREE.Quaternion().setFromUnitVectors(previous.clone().normalize(), now.clone().normalize());
      const offset = this.camera.position.clone().sub(this.controls.target).applyQuaternion(turn);
      this.controls.target.copy(now);
      this.camera.position.copy(now).add(offset);
    }
    const alt = (Math.hypot(r[0]!, r[1]!, r[2]!) - EARTH_RADIUS * UNIT_M) / 1000;
    this.note.textContent = `${isoStamp(timeMs)} UTC   step ${store.steps[i]}   |r| − Rₑ ${alt.toFixed(0)} km`;
  }

  private extendTrail(store: TelemetryStore, pos: readonly number[]): void {
    const [cx, cy, cz] = pos.map((k) => store.column(k));
    for (let i = this.trailRows; i < store.length; i++) {
      const x = cx![i]! / UNIT_M;
      const y = cy![i]! / UNIT_M;
      const z = cz![i]! / UNIT_M;
      if (![x, y, z].every(Number.isFinite)) continue;
      const k = 3 * (this.trailCount - 1);
      const far = this.trailCount === 0 || Math.hypot(x - this.trailPositions[k]!, y - this.trailPositions[k + 1]!, z - this.trailPositions[k + 2]!) >= TRAIL_STEP;
      if (!far) continue;
      if (3 * (this.trailCount + 1) > this.trailPositions.length) this.growTrail();
      this.trailPositions.set([x, y, z], 3 * this.trailCount++);
    }
    this.trailRows = store.length;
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

function stateColumns(store: TelemetryStore): StateColumns | undefined {
  const find = (names: readonly string[]) => {
    const idx = names.map((n) => store.findVariable(n));
    return idx.every((i) => i >= 0) ? idx : undefined;
  };
  const pos = find(['scPositionX', 'scPositionY', 'scPositionZ']);
  const vel = find(['scVelocityX', 'scVelocityY', 'scVelocityZ']);
  if (!pos || !vel) return undefined;
  const quat = find(['wQuat', 'xQuat', 'yQuat', 'zQuat']);
  return quat ? { pos, vel, quat } : { pos, vel };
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

function earthTexture(): THREE.CanvasTexture {
  const c = document.createElement('canvas');
  c.width = 2048;
  c.height = 1024;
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
  for (let i = 0; i < n; i++) {
    const v = new THREE.Vector3(rnd(), rnd(), rnd()).normalize().multiplyScalar(900);
    p.set([v.x, v.y, v.z], 3 * i);
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(p, 3));
  return new THREE.Points(g, new THREE.PointsMaterial({ color: 0x8899aa, size: 1.2, sizeAttenuation: false }));
}
