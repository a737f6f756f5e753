/**
 * The ground track (OSK's Figures → Plot position): an equirectangular map, lon −180…180° left to
 * right, lat 90…−90° top to bottom, with the track of the structure's geodetic latitude and
 * longitude (radians in OSK) and the current position. The track is drawn incrementally onto
 * its own layer; a segment that crosses ±180° is drawn twice, shifted by 360°, so it leaves one
 * edge and enters the other instead of streaking across the map.
 *
 * Two stacked canvases and a marker, so each sample draws only what changed: the map and
 * graticule (drawn on resize), the track (new segments appended) and the current-position
 * marker (an element moved by a transform: no canvas repaint).
 */
import { drawEquirectangular } from './earth-map.js';
import { registerPanel, type FrameSample, type Panel, type PanelFrame } from './panels.js';
import type { TelemetryStore } from './telemetry-store.js';

export const GROUND_TRACK_KIND = 'ground-track';

const DEG = 180 / Math.PI;
const MARGIN = { left: 34, right: 18, top: 8, bottom: 18 };
const TRACK = '#ff5252';

interface Box {
  x: number;
  y: number;
  w: number;
  h: number;
}

export class GroundTrackPanel implements Panel {
  private readonly map = layer('ground-track-map');
  private readonly track = layer('ground-track-canvas');
  private readonly marker = document.createElement('div');
  private readonly note = document.createElement('div');
  private box: Box = { x: 0, y: 0, w: 0, h: 0 };
  private drawnVersion = -1;
  private drawnRows = 0;
  private epoch = -1;
  private readonly xy: [number, number] = [0, 0];
  private readonly xy0: [number, number] = [0, 0];

  constructor(frame: PanelFrame) {
    this.track.setAttribute('role', 'img');
    this.track.setAttribute('aria-label', 'Ground track over an Earth map');
    this.note.className = 'overlay-text';
    this.note.dataset['testid'] = 'ground-track-position';
    this.note.textContent = 'Waiting for data…';
    const stack = document.createElement('div');
    stack.className = 'canvas-stack';
    this.marker.className = 'ground-track-marker';
    this.marker.dataset['testid'] = 'ground-track-marker';
    this.marker.hidden = true;
    stack.append(this.map, this.track, this.marker);
    frame.body.append(stack, this.note);
  }

  resize(width: number, height: number): void {
    const dpr = devicePixelRatio;
    for (const c of [this.map, this.track]) {
      c.width = Math.max(1, Math.round(width * dpr));
      c.height = Math.max(1, Math.round(height * dpr));
      c.style.width = `${width}px`;
      c.style.height = `${height}px`;
    }
    const w = Math.max(0, Math.min(width - MARGIN.left - MARGIN.right, 2 * (height - MARGIN.top - MARGIN.bottom)));
    // Centred both ways: the panel is rarely 2:1.
    const y = MARGIN.top + Math.max(0, (height - MARGIN.top - MARGIN.bottom - w / 2) / 2);
    this.box = { x: MARGIN.left + (width - MARGIN.left - MARGIN.right - w) / 2, y, w, h: w / 2 };
    this.drawMap();
    this.drawnVersion = -1;
    this.drawnRows = 0;
  }

  draw(sample: FrameSample): void {
    const store = sample.store;
    if (store.epoch !== this.epoch) {
      this.epoch = store.epoch;
      this.clearTrack();
    }
    if (sample.version === this.drawnVersion || this.box.w <= 0) return;
    this.drawnVersion = sample.version;
    const lat = store.findVariable('scPosLat');
    const lon = store.findVariable('scPosLon');
    if (sample.row < 0) {
      this.note.textContent = 'Waiting for data…';
      return;
    }
    if (lat < 0 || lon < 0) {
      this.note.textContent = 'No 22_Structure scPosLat/scPosLon in the data';
      return;
    }
    if (sample.row + 1 < this.drawnRows) this.clearTrack();
    this.extendTrack(store.column(lat), store.column(lon), sample.row + 1);
    this.drawCurrent(store, sample.row, lat, lon);
  }

  dispose(): void {}

  private clearTrack(): void {
    this.track.getContext('2d')!.clearRect(0, 0, this.track.width, this.track.height);
    this.drawnRows = 0;
  }

  /** Map position (CSS px) into `out`: no allocation per point. */
  private project(latRad: number, lonRad: number, out: [number, number]): [number, number] {
    const b = this.box;
    out[0] = b.x + ((lonRad * DEG + 180) / 360) * b.w;
    out[1] = b.y + ((90 - latRad * DEG) / 180) * b.h;
    return out;
  }

  private extendTrack(lat: Float64Array, lon: Float64Array, n: number): void {
    const ctx = this.track.getContext('2d')!;
    const dpr = devicePixelRatio;
    const b = this.box;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.save();
    ctx.beginPath();
    ctx.rect(b.x, b.y, b.w, b.h);
    ctx.clip();
    ctx.beginPath();
    // One polyline per batch (separate round-capped segments cost Skia ~10× more to stroke).
    let pen = false;
    const from = Math.max(1, this.drawnRows);
    for (let i = from; i < n; i++) {
      const la0 = lat[i - 1]!;
      const lo0 = lon[i - 1]!;
      const la1 = lat[i]!;
      const lo1 = lon[i]!;
      if (!Number.isFinite(la0 + lo0 + la1 + lo1)) {
        pen = false;
        continue;
      }
      const [x0, y0] = this.project(la0, lo0, this.xy0);
      const [x1, y1] = this.project(la1, lo1, this.xy);
      if (!pen) ctx.moveTo(x0, y0);
      pen = true;
      const jump = lo1 - lo0;
      if (Math.abs(jump) <= Math.PI) ctx.lineTo(x1, y1);
      else {
        // Crossing ±180°: continue past one edge and come in from the other.
        const shift = Math.sign(jump) * b.w;
        ctx.lineTo(x1 - shift, y1);
        ctx.moveTo(x0 + shift, y0);
        ctx.lineTo(x1, y1);
      }
    }
    ctx.strokeStyle = TRACK;
    ctx.lineWidth = 1.6;
    ctx.lineJoin = 'round';
    ctx.stroke();
    ctx.restore();
    this.drawnRows = n;
  }

  private drawCurrent(store: TelemetryStore, i: number, lat: number, lon: number): void {
    const la = store.column(lat)[i]!;
    const lo = store.column(lon)[i]!;
    this.marker.hidden = !Number.isFinite(la) || !Number.isFinite(lo);
    if (this.marker.hidden) return;
    const [x, y] = this.project(la, lo, this.xy);
    this.marker.style.transform = `translate(${x.toFixed(1)}px, ${y.toFixed(1)}px)`;
    const alt = store.findVariable('scPosAlt');
    const altText = alt >= 0 ? `  alt ${(store.column(alt)[i]! / 1000).toFixed(1)} km` : '';
    this.note.textContent = `lat ${(la * DEG).toFixed(3)}°  lon ${(lo * DEG).toFixed(3)}°${altText}`;
  }

  private drawMap(): void {
    const ctx = this.map.getContext('2d')!;
    const dpr = devicePixelRatio;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.fillStyle = '#141b21';
    ctx.fillRect(0, 0, this.map.width, this.map.height);
    const b = this.box;
    if (b.w <= 0) return;
    drawEquirectangular(ctx, b.x, b.y, b.w, b.h, {
      ocean: '#0f2a3d',
      land: '#2c4a36',
      coast: '#8fb3a0',
      graticule: '#ffffff22',
      lineWidth: 0.7,
    });
    ctx.fillStyle = '#9aa8b1';
    ctx.font = '10px monospace';
    ctx.textAlign = 'center';
    ctx.textBaseline = 'top';
    for (let lon = -180; lon <= 180; lon += 60) ctx.fillText(`${lon}°`, b.x + ((lon + 180) / 360) * b.w, b.y + b.h + 3);
    ctx.textAlign = 'right';
    ctx.textBaseline = 'middle';
    for (let lat = -60; lat <= 60; lat += 30) ctx.fillText(`${lat}°`, b.x - 4, b.y + ((90 - lat) / 180) * b.h);
  }
}

function layer(testId: string): HTMLCanvasElement {
  const c = document.createElement('canvas');
  c.dataset['testid'] = testId;
  return c;
}

registerPanel({
  kind: GROUND_TRACK_KIND,
  rank: 1,
  title: 'Ground track (22_Structure lat/lon)',
  menuLabel: 'Ground track',
  size: { cols: 10, rows: 6 },
  openAtStart: true,
  create: (frame) => new GroundTrackPanel(frame),
});
