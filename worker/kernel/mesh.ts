/**
 * OSK's boundary-value solver (Mesh.iterationStep): backward passes carry flow demands
 * upstream, forward passes carry pressures and temperatures downstream, repeated until no
 * model asks for another pass.
 */
import { STEP_AGAIN, STEP_OK, type Model } from './model.js';
import type { SimLog } from './log.js';

/** OSK 3.7 quirk: Mesh.maxCount; past it the mesh logs an error and the run goes on. */
export const MAX_MESH_PASSES = 20;

export type MeshItem = Model | Mesh;

export class Mesh {
  /** Passes used by the last iterationStep() (for diagnostics and tests). */
  lastPasses = 0;
  items: MeshItem[] = [];
  /** The item being called; left set only when a call threw, so the failing model can be named. */
  active: MeshItem | null = null;

  constructor(
    readonly name: string,
    readonly level: 'top' | 'sub',
    private readonly log: SimLog,
  ) {}

  /** 0 = converged (or gave up after MAX_MESH_PASSES, as OSK does), 1 = a model failed. */
  iterationStep(): number {
    const items = this.items;
    for (let pass = 0; pass < MAX_MESH_PASSES; pass++) {
      this.lastPasses = pass + 1;
      for (let i = items.length - 1; i >= 0; i--) {
        const item = items[i]!;
        this.active = item;
        // A sub-mesh runs its whole iteration inside the parent's backward pass.
        const r = item instanceof Mesh ? item.iterationStep() : item.backIterStep();
        if (r === 1) {
          this.log.error(`Mesh '${this.name}': backiteration step error in '${item.name}'.`, this.name);
          return this.done(1);
        }
      }
      let converged = true;
      for (const item of items) {
        if (item instanceof Mesh) continue;
        this.active = item;
        const r = item.iterationStep();
        if (r === 1) {
          this.log.error(`Mesh '${this.name}': iteration step error in '${item.name}'.`, this.name);
          return this.done(1);
        }
        if (r === STEP_AGAIN) converged = false;
      }
      if (converged) return this.done(STEP_OK);
    }
    this.log.error(`Maximum number of iterations of mesh '${this.name}' exceeded!`, this.name);
    return this.done(STEP_OK);
  }

  private done(code: number): number {
    this.active = null;
    return code;
  }
}
