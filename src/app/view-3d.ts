/**
 * The 3D view (the Celestia stand-in). Scene units are 1000 km. three.js is y-up; the scene's
 * `eci` group turns ECI (z north) into the scene by −90° about x, so ECI x stays x, ECI z becomes
 * y and ECI y becomes −z. The Earth turns about the scene's y (= ECI z) by GMST; its texture is
 * the equirectangular Natural Earth map, lon 0 on the sphere's +x at GMST 0. The stage (tank and
 * nozzle, not to scale) sits at its ECI position, its long axis along body x, turned by the
 * body-to-ECI quaternion (or, for data without it, along the velocity).
 *
 * The scene is drawn in a Web Worker on the transferred canvas (view3d-scene.ts says why); this
 * panel keeps the camera and its controls, the follow logic, the presets and the overlay, and
 * sends the scene's inputs only when they changed: a new telemetry sample or a camera move.
 */
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { earthRotationAngle } from '../../worker/protocol.js';
import { isoStamp } from './download.js';
import { sunDirection } from './orbit-math.js';
import { registerPanel, type FrameSample, type Panel, type PanelFrame } from './panels.js';
import type { TelemetryStore } from './telemetry-store.js';
import { EARTH_RADIUS, S, type SceneMessage, type ToView3d } from './view3d-scene.js';

export const VIEW3D_KIND = 'view3d';

const UNIT_M = 1e6;
/** Least distance between two trail points (scene units): bounds the trail's size. */
const TRAIL_STEP = 0.02;
/** Where the default camera looks from (scene units), and the presets' distances. */
const HOME = new THREE.Vector3(14, 8, 18);
const STAGE_DISTANCE = 1.2;
const BODY_X = new THREE.Vector3(1, 0, 0);

interface StateColumns {
  readonly pos: readonly number[];
  readonly vel: readonly number[];
  /** w, x, y, z, when the data carries the attitude. */
  readonly quat?: readonly number[];
}

export class View3dPanel implements Panel {
  private readonly worker = new Worker(new URL('./view3d-worker.ts', import.meta.url), { type: 'module' });
  private readonly canvas = document.createElement('canvas');
  private readonly camera = new THREE.PerspectiveCamera(45, 1.6, 0.05, 2000);
  private readonly controls: OrbitControls;
  private readonly note = document.createElement('div');
  private readonly follow: HTMLInputElement;
  /** The message sent for every change (the worker gets a copy; nothing new per frame). */
  private readonly msg: { -readonly [K in keyof SceneMessage]: SceneMessage[K] } = { type: 'scene', state: new Float64Array(S.length), trail: null, resetTrail: true };
  private readonly sun: [number, number, number] = [1, 0, 0];
  private trailNew = new Float32Array(3 * 256);
  private trailNewCount = 0;
  private trailCount = 0;
  private trailRows = 0;
  private readonly trailLast = new THREE.Vector3();
  private drawnVersion = -1;
  private epoch = -1;
  private changed = true;
  private stageVisible = false;
  /** Whether the camera has been put near the stage since the data source (re)started. */
  private placed = false;
  /** The stage in the scene's frame (ECI turned to y-up). */
  private readonly stageAt = new THREE.Vector3();
  private readonly previous = new THREE.Vector3();
  private readonly turn = new THREE.Quaternion();
  private readonly attitude = new THREE.Quaternion();
  private readonly offset = new THREE.Vector3();
  private readonly velocity = new THREE.Vector3();

  constructor(frame: PanelFrame) {
    const canvas = this.canvas;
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
    const presets = document.createElement('div');
    presets.className = 'view3d-presets';
    const preset = (label: string, id: string, tip: string, go: () => void) => {
      const b = document.createElement('button');
      b.type = 'button';
      b.textContent = label;
      b.title = tip;
      b.dataset['testid'] = `view3d-${id}`;
      b.addEventListener('click', () => {
        go();
        this.controls.update();
        this.changed = true;
      });
      presets.append(b);
    };
    preset('Earth', 'earth', 'Look at the whole Earth', () => this.lookAtEarth());
    preset('Stage', 'stage', 'Close to the stage', () => this.lookAtStage());
    preset('Fit', 'fit', 'The Earth and the stage together', () => this.fitBoth());
    preset('Reset', 'reset', 'The default view; follow the stage again', () => {
      this.follow.checked = true;
      this.placed = false;
      this.lookAtEarth();
      this.drawnVersion = -1;
    });
    frame.body.append(canvas, this.note, tools, presets);
    const offscreen = canvas.transferControlToOffscreen();
    this.post({ type: 'init', canvas: offscreen, width: 1, height: 1, dpr: devicePixelRatio }, [offscreen]);

    this.camera.position.copy(HOME);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.enableDamping = true;
    this.controls.minDistance = 0.3;
    this.controls.maxDistance = 400;
    this.controls.listenToKeyEvents(canvas);
    this.controls.addEventListener('change', () => (this.changed = true));
  }

  resize(width: number, height: number): void {
    this.canvas.style.width = `${width}px`;
    this.canvas.style.height = `${height}px`;
    this.camera.aspect = width / Math.max(1, height);
    this.camera.updateProjectionMatrix();
    this.post({ type: 'resize', width, height, dpr: devicePixelRatio });
  }

  draw(sample: FrameSample): void {
    const store = sample.store;
    if (store.epoch !== this.epoch) {
      this.epoch = store.epoch;
      this.resetTrail();
      this.placed = false;
    }
    if (sample.version !== this.drawnVersion) {
      this.drawnVersion = sample.version;
      this.place(store, sample.row);
      this.changed = true;
    }
    this.controls.update();
    if (this.changed) this.send();
  }

  dispose(): void {
    this.controls.dispose();
    this.worker.terminate();
  }

  private post(msg: ToView3d, transfer: Transferable[] = []): void {
    this.worker.postMessage(msg, transfer);
  }

  /** The scene's inputs as they are now, and the trail points added since the last send. */
  private send(): void {
    this.changed = false;
    const s = this.msg.state;
    const c = this.camera;
    c.position.toArray(s, S.camera);
    c.quaternion.toArray(s, S.camera + 3);
    s[S.stageVisible] = this.stageVisible ? 1 : 0;
    this.msg.trail = this.trailNewCount > 0 ? this.trailNew.slice(0, 3 * this.trailNewCount) : null;
    this.post(this.msg);
    this.msg.resetTrail = false;
    this.trailNewCount = 0;
  }

  private resetTrail(): void {
    this.trailCount = this.trailRows = this.trailNewCount = 0;
    this.msg.resetTrail = true;
  }

  private lookAtEarth(): void {
    this.follow.checked = false;
    this.controls.target.set(0, 0, 0);
    this.camera.position.copy(HOME);
  }

  private lookAtStage(): void {
    if (!this.stageVisible) return this.lookAtEarth();
    const at = this.stageAt;
    this.offset.copy(at).normalize().multiplyScalar(STAGE_DISTANCE);
    this.offset.y += STAGE_DISTANCE / 3;
    this.controls.target.copy(at);
    this.camera.position.copy(at).add(this.offset);
    this.follow.checked = true;
  }

  /** The Earth and the stage in view: looking at their midpoint from far enough for both. */
  private fitBoth(): void {
    if (!this.stageVisible) return this.lookAtEarth();
    const at = this.stageAt;
    const mid = at.clone().multiplyScalar(0.5);
    const radius = Math.max(EARTH_RADIUS, mid.length() + EARTH_RADIUS) * 1.1;
    const distance = radius / Math.sin(((this.camera.fov / 2) * Math.PI) / 180);
    const side = new THREE.Vector3(0, 1, 0).cross(at).normalize();
    if (side.lengthSq() === 0) side.set(1, 0, 0);
    this.controls.target.copy(mid);
    this.camera.position.copy(mid).addScaledVector(side, distance * 0.8).add(new THREE.Vector3(0, distance * 0.6, 0));
    this.follow.checked = false;
  }

  private place(store: TelemetryStore, i: number): void {
    const cols = stateColumns(store);
    if (i < 0 || !cols) {
      this.stageVisible = false;
      this.note.textContent = i < 0 ? 'Waiting for data…' : 'No 22_Structure scPositionX/Y/Z in the data';
      return;
    }
    const s = this.msg.state;
    const timeMs = store.times[i]! * 1000;
    s[S.earth] = earthRotationAngle(timeMs);
    const sun = sunDirection(timeMs, this.sun);
    // ECI to the scene's frame: (x, y, z) → (x, z, −y).
    s[S.sun] = sun[0];
    s[S.sun + 1] = sun[2];
    s[S.sun + 2] = -sun[1];

    const col = (k: number) => store.column(k)[i]!;
    const [px, py, pz] = cols.pos;
    const rx = col(px!);
    const ry = col(py!);
    const rz = col(pz!);
    if (!Number.isFinite(rx + ry + rz)) return;
    const previous = this.previous.copy(this.stageAt);
    const wasVisible = this.stageVisible;
    this.stageVisible = true;
    s[S.stage] = rx / UNIT_M;
    s[S.stage + 1] = ry / UNIT_M;
    s[S.stage + 2] = rz / UNIT_M;
    this.stageAt.set(rx / UNIT_M, rz / UNIT_M, -ry / UNIT_M);
    const q = cols.quat;
    if (q && Number.isFinite(col(q[0]!) + col(q[1]!) + col(q[2]!) + col(q[3]!))) this.attitude.set(col(q[1]!), col(q[2]!), col(q[3]!), col(q[0]!));
    else {
      // No attitude in the data (a result table): the long axis along the velocity.
      const [vx, vy, vz] = cols.vel;
      this.attitude.setFromUnitVectors(BODY_X, this.velocity.set(col(vx!), col(vy!), col(vz!)).normalize());
    }
    this.attitude.toArray(s, S.stage + 3);
    this.extendTrail(store, cols.pos, i + 1);
    const now = this.stageAt;
    if (!this.placed) {
      // First sight: behind the stage, looking at it and past it at the Earth.
      this.placed = true;
      this.camera.position.copy(now).addScaledVector(this.offset.copy(now).normalize(), 9).add(this.offset.set(0, 3, 0));
      this.controls.target.copy(now);
    } else if (this.follow.checked && wasVisible) {
      // Carry the camera with the stage, its offset turned as the stage's direction from the
      // Earth turns: what the user framed (the stage, the Earth behind it) stays framed.
      this.turn.setFromUnitVectors(previous.normalize(), this.offset.copy(now).normalize());
      this.offset.copy(this.camera.position).sub(this.controls.target).applyQuaternion(this.turn);
      this.controls.target.copy(now);
      this.camera.position.copy(now).add(this.offset);
    }
    const alt = (Math.hypot(rx, ry, rz) - EARTH_RADIUS * UNIT_M) / 1000;
    const step = store.hasSteps ? `   step ${store.steps[i]}` : '';
    this.note.textContent = `${isoStamp(timeMs)} UTC${step}   |r| − Rₑ ${alt.toFixed(0)} km`;
  }

  /** Trail points (ECI, scene units) at least TRAIL_STEP apart, queued for the next send. */
  private extendTrail(store: TelemetryStore, pos: readonly number[], rows: number): void {
    if (rows < this.trailRows) this.resetTrail();
    const cx = store.column(pos[0]!);
    const cy = store.column(pos[1]!);
    const cz = store.column(pos[2]!);
    const last = this.trailLast;
    for (let i = this.trailRows; i < rows; i++) {
      const x = cx[i]! / UNIT_M;
      const y = cy[i]! / UNIT_M;
      const z = cz[i]! / UNIT_M;
      if (!Number.isFinite(x + y + z)) continue;
      if (this.trailCount > 0 && Math.hypot(x - last.x, y - last.y, z - last.z) < TRAIL_STEP) continue;
      if (3 * (this.trailNewCount + 1) > this.trailNew.length) {
        const bigger = new Float32Array(this.trailNew.length * 2);
        bigger.set(this.trailNew);
        this.trailNew = bigger;
      }
      const at = 3 * this.trailNewCount++;
      this.trailNew[at] = x;
      this.trailNew[at + 1] = y;
      this.trailNew[at + 2] = z;
      this.trailCount++;
      last.set(x, y, z);
    }
    this.trailRows = rows;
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

registerPanel({
  kind: VIEW3D_KIND,
  rank: 2,
  title: '3D view (ECI, Earth turning with GMST)',
  menuLabel: '3D view',
  size: { cols: 8, rows: 6 },
  openAtStart: true,
  create: (frame) => new View3dPanel(frame),
});
