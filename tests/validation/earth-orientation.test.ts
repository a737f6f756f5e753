/**
 * Earth orientation under `corrected`: the structure's ECI→ECEF and lat/lon/alt and the gravity
 * model's orientation against astronomy-engine and ERFA/SOFA vectors
 * (tests/validation/data/earth-orientation-erfa.json), and GMST against the IAU 1982 formula's
 * published value (Vallado, Fundamentals of Astrodynamics, Example 3-5). Rows E1–E6. Cost: ~0.3 s.
 */
import { describe, expect, it } from 'vitest';
import { orientationFigures, referenceAgreement } from './checks/orientation.js';

const ARCSEC = Math.PI / 648000;

describe('the references agree with each other', () => {
  const r = referenceAgreement();
  it('E1 IAU 1982 GMST: Vallado Example 3-5 (1992-08-20 12:14 UT1) 152.578787810°, to 1e-6°', () => expect(r.vallado).toBeLessThan(1e-6));
  it('E1 IAU 1982 GMST against ERFA eraGmst82 at six epochs, to 1e-9 rad', () => expect(r.gmstErfa).toBeLessThan(1e-9));
  it('E1 astronomy-engine ECI→ECEF against ERFA (IAU 1976/1980, GAST 1994), within 0.1″', () => expect(r.rotationErfa).toBeLessThan(0.1 * ARCSEC));
  it('E1 the iterative geodetic conversion against ERFA eraGc2gd, to 1e-11 rad and 0.1 mm', () => {
    expect(r.latLon).toBeLessThan(1e-11);
    expect(r.height).toBeLessThan(1e-4);
  });
});

describe("corrected's Earth orientation vs astronomy-engine (2010-03 and 2026-12)", () => {
  const f = orientationFigures();
  it('E2 structure ECEF position within 100 m (Zeile: one-term nutation, ~1.5″ at 7000 km)', () => expect(f.pos).toBeLessThan(100));
  it('E3 structure ECEF velocity within 0.1 m/s', () => expect(f.vel).toBeLessThan(0.1));
  it('E4 structure lat/lon within 1e-9 rad and altitude within 1 cm of its own ECEF (WGS-84)', () => {
    expect(f.lat).toBeLessThan(1e-9);
    expect(f.lon).toBeLessThan(1e-9);
    expect(f.alt).toBeLessThan(0.01);
  });
  it("E5 the gravity link's Earth orientation (what the structure's RK4 stages use) within 0.1″", () => expect(f.grav).toBeLessThan(0.1 * ARCSEC));
});
