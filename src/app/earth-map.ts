/**
 * Natural Earth land (1:50m, world-atlas, bundled at build time: nothing is fetched at run
 * time) as longitude/latitude in degrees, and its drawing on an equirectangular canvas — the
 * ground-track background and the texture of the 3D Earth.
 */
import { feature, mesh } from 'topojson-client';
import type { Topology, GeometryCollection } from 'topojson-specification';
import land50m from 'world-atlas/land-50m.json';

type Ring = readonly (readonly number[])[];

const topology = land50m as unknown as Topology<{ land: GeometryCollection }>;

/**
 * A ring or line whose longitudes are made continuous (world-atlas rings that cross ±180° jump
 * by 360°; unwrapped, they run past the edge), with the extra copies it needs: a ring that runs
 * past +180° is drawn again shifted by −360°, and vice versa, so each side of the map gets its
 * part once the drawing is clipped to the map.
 */
interface Path {
  readonly points: readonly (readonly number[])[];
  readonly shifts: readonly number[];
}

function unwrap(ring: Ring): Path {
  const points: number[][] = [];
  let offset = 0;
  let min = Infinity;
  let max = -Infinity;
  ring.forEach((p, i) => {
    const prev = ring[i - 1];
    if (prev) {
      const jump = p[0]! - prev[0]!;
      if (jump > 180) offset -= 360;
      else if (jump < -180) offset += 360;
    }
    const lon = p[0]! + offset;
    min = Math.min(min, lon);
    max = Math.max(max, lon);
    points.push([lon, p[1]!]);
  });
  return { points, shifts: [0, ...(max > 180 ? [-360] : []), ...(min < -180 ? [360] : [])] };
}

const topologyLand = feature(topology, topology.objects.land);

/** Land polygons (outer rings and holes, in one even-odd fill). */
const landRings: readonly Path[] = topologyLand.features.flatMap((f) => {
  const g = f.geometry;
  const polygons = g.type === 'MultiPolygon' ? g.coordinates : g.type === 'Polygon' ? [g.coordinates] : [];
  return polygons.flat().map(unwrap);
});

/**
 * Coastlines: the polygon outlines without the edges along the south pole and the
 * antimeridian where Antarctica's polygon closes (they are not coast).
 */
const coastlines: readonly Path[] = (() => {
  const lines: Ring[] = [];
  for (const line of mesh(topology, topology.objects.land).coordinates) {
    let run: number[][] = [];
    for (let i = 0; i < line.length; i++) {
      const p = line[i]!;
      const q = line[i - 1];
      if (q && isCut(q, p)) {
        if (run.length > 1) lines.push(run);
        run = [];
      }
      run.push(p);
    }
    if (run.length > 1) lines.push(run);
  }
  return lines.map(unwrap);
})();

function isCut(a: readonly number[], b: readonly number[]): boolean {
  const meridian = Math.abs(a[0]!) > 179.99 && Math.abs(b[0]!) > 179.99;
  const pole = a[1]! < -89.9 && b[1]! < -89.9;
  return meridian || pole;
}

export interface MapStyle {
  readonly ocean: string;
  readonly land: string;
  readonly coast: string;
  readonly graticule?: string;
  readonly lineWidth: number;
}

/** Draws the whole Earth into the rectangle (x, y, w, h): lon −180…180, lat 90…−90. */
export function drawEquirectangular(
  ctx: CanvasRenderingContext2D | OffscreenCanvasRenderingContext2D,
  x: number,
  y: number,
  w: number,
  h: number,
  style: MapStyle,
): void {
  const px = (lon: number) => x + ((lon + 180) / 360) * w;
  const py = (lat: number) => y + ((90 - lat) / 180) * h;
  ctx.save();
  ctx.beginPath();
  ctx.rect(x, y, w, h);
  ctx.clip();
  ctx.fillStyle = style.ocean;
  ctx.fillRect(x, y, w, h);
  ctx.beginPath();
  trace(ctx, landRings, px, py, true);
  ctx.fillStyle = style.land;
  ctx.fill('evenodd');
  if (style.graticule) {
    ctx.beginPath();
    for (let lon = -180; lon <= 180; lon += 30) {
      ctx.moveTo(px(lon), y);
      ctx.lineTo(px(lon), y + h);
    }
    for (let lat = -60; lat <= 60; lat += 30) {
      ctx.moveTo(x, py(lat));
      ctx.lineTo(x + w, py(lat));
    }
    ctx.strokeStyle = style.graticule;
    ctx.lineWidth = 1;
    ctx.stroke();
  }
  ctx.beginPath();
  trace(ctx, coastlines, px, py, false);
  ctx.strokeStyle = style.coast;
  ctx.lineWidth = style.lineWidth;
  ctx.stroke();
  ctx.restore();
}

function trace(ctx: CanvasRenderingContext2D | OffscreenCanvasRenderingContext2D, paths: readonly Path[], px: (lon: number) => number, py: (lat: number) => number, close: boolean): void {
  for (const { points, shifts } of paths) {
    for (const shift of shifts) {
      points.forEach((p, i) => (i === 0 ? ctx.moveTo(px(p[0]! + shift), py(p[1]!)) : ctx.lineTo(px(p[0]! + shift), py(p[1]!))));
      if (close) ctx.closePath();
    }
  }
}
