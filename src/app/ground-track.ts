/**
 * The ground track (OSK's Figures → Plot position): an equirectangular map, lon −180…180° left to
 * right, lat 90…−90° top to bottom, with the track of the structure's geodetic latitude and
 * longitude (radians in OSK) and the current position. The track is drawn incrementally onto
 * its own layer; a segment that crosses ±180° is drawn twice, shifted by 360°, so it leaves one
 * edge and enters the other instead of streaking across the map.
 */
import { drawEquirectangular } from './earth-map.js';
import type { Panel, PanelFrame } from './panels.js';
import type { TelemetryStore } from './telemetry-store.js';

const DEG = 180 / Math.PI;
const MARGIN = { left: 34, right: 18, top: 8, bottom: 18 };
const TRACK = '#ff5252';
/** New data redraws the map at most this often (30 Hz: smooth, and cheap for the page). */
const REDRAW_MS = 33;

interface Box {
  x: number;
  y: number;
  w: number;
  h: number;
}

export class GroundTrackPanel implements Panel {
  private readonly canvas = document.createElement('canvas');
  private readonly note = document.createElement('div');
  private readonly map = document.createElement('canvas');
  private readonly track = document.createElement('canvas');
  private box: Box = { x: 0, y: 0, w: 0, h: 0 };
  private drawnVersion = -1;
  private drawnRows = 0;
  private nextDrawAt = 0;
  private epoch = -1;

  constructor(frame: PanelFrame) {
    this.canvas.dataset['testid'] = 'ground-track-canvas';
    this.canvas.setAttribute('role', 'img');
    this.canvas.setAttribute('aria-label', 'Ground track over an Earth map');
    this.note.className = 'overlay-text';
    this.note.dataset['testid'] = 'ground-track-position';
    frame.body.append(this.canvas, this.note);
  }

  resize(width: number, height: number): void {
    const dpr = devicePixelRatio;
    for (const c of [this.canvas, this.map, this.track]) {
      c.width = Math.max(1, Math.round(width * dpr));
      c.height = Math.max(1, Math.round(height * dpr));
    }
    this.canvas.style.width = `${width}px`;
    this.canvas.style.height = `${height}px`;
    const w = Math.min(width - MARGIN.left - MARGIN.right, 2 * (height - MARGIN.top - MARGIN.bottom));
    // Centred both ways: the panel is rarely 2:1.
    const y = MARGIN.top + Math.max(0, (height - MARGIN.top - MARGIN.bottom - w / 2) / 2);
    this.box = { x: MARGIN.left + (width - MARGIN.left - MARGIN.right - w) / 2, y, w, h: w / 2 };
    this.drawMap();
    this.drawnVersion = -1;
    this.drawnRows = 0;
  }

  draw(store: TelemetryStore): void {
    if (store.epoch !== this.epoch) {
      this.epoch = store.epoch;
      this.clearTrack();
    }
    const now = performance.now();
    if (store.version === this.drawnVersion || this.box.w <= 0 || (now < this.nextDrawAt && this.drawnVersion >= 0)) return;
    this.drawnVersion = store.version;
    this.nextDrawAt = now + REDRAW_MS;
    const lat = store.findVariable('scPosLat');
    const lon = store.findVariable('scPosLon');
    const ctx = this.canvas.getContext('2d')!;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.drawImage(this.map, 0, 0);
    if (lat < 0 || lon < 0) {
      this.note.textContent = 'No 22_Structure scPosLat/scPosLon in the data';
      return;
    }
    this.extendTrack(store.column(lat), store.column(lon), store.length);
    ctx.drawImage(this.track, 0, 0);
    this.drawCurrent(ctx, store, lat, lon);
  }

  dispose(): void {}

  private clearTrack(): void {
    this.track.getContext('2d')!.clearRect(0, 0, this.track.width, this.track.height);
    this.drawnRows = 0;
  }

  private project(latRad: number, lonRad: number): [number, number] {
    const b = this.box;
    return [b.x + ((lonRad * DEG + 180) / 360) * b.w, b.y + ((90 - latRad * DEG) / 180) * b.h];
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
    const from = Math.max(1, this.drawnRows);
    for (let i = from; i < n; i++) {
      const la0 = lat[i - 1]!;
      const lo0 = lon[i - 1]!;
      const la1 = lat[i]!;
      const lo1 = lon[i]!;
      if (![la0, lo0, la1, lo1].every(Number.isFinite)) continue;
      const [x0, y0] = this.project(la0, lo0);
      const [x1, y1] = this.project(la1, lo1);
      const jump = lo1 - lo0;
      if (Math.abs(jump) <= Math.PI) {
        ctx.moveTo(x0, y0);
        ctx.lineTo(x1, y1);
      } else {
        // Crossing ±180°: continue past one edge and come in from the other.
        const shift = Math.sign(jump) * b.w;
        ctx.moveTo(x0, y0);
        ctx.lineTo(x1 - shift, y1);
        ctx.moveTo(x0 + shift, y0);
        ctx.lineTo(x1, y1);
      }
    }
    ctx.strokeStyle = TRACK;
    ctx.lineWidth = 1.6;
    ctx.lineCap = 'round';
    ctx.stroke();
    ctx.restore();
    this.drawnRows = n;
  }

  private drawCurrent(ctx: CanvasRenderingContext2D, store: TelemetryStore, lat: number, lon: number): void {
    const i = store.length - 1;
    if (i < 0) {
      this.note.textContent = 'Waiting for data…';
      return;
    }
    const la = store.column(lat)[i]!;
    const lo = store.column(lon)[i]!;
    if (!Number.isFinite(la) || !Number.isFinite(lo)) return;
    const [x, y] = this.project(la, lo);
    const dpr = devicePixelRatio;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.beginPath();
    ctx.arc(x, y, 5, 0, 2 * Math.PI);
    ctx.fillStyle = '#ffeb3b';
    ctx.strokeStyle = '#000';
    ctx.lineWidth = 1.5;
    ctx.fill();
    ctx.stroke();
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
