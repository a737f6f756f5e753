/**
 * OSK's boundary-value solver (Mesh.iterationStep): backward passes carry flow demands
 * upstream, forward passes carry pressures and temperatures downstream, repeated until no
 * model asks for another pass.
 */
import { STEP_AGAIN, STEP_OK, type Model } from './model.js';
import type { SimLog } from './log.js';
import type { MeshConfig, MeshItemConfig } from './config.js';
import { OskInputError } from './errors.js';

/** OSK 3.7 behaviour, kept in both profiles: Mesh.maxCount; past it the mesh logs an error and the run goes on. */
export const MAX_MESH_PASSES = 20;

export type MeshItem = Model | Mesh;

export class Mesh {
  /** Passes used by the last iterationStep() (for diagnostics and tests). */
  lastPasses = 0;
  private _items: readonly MeshItem[] = [];
  /** items[i] as a sub mesh, or null for a model: tested once here, not by instanceof twice a pass. */
  private subMeshes: readonly (Mesh | null)[] = [];
  /** The item being called; left set only when a call threw, so the failing model can be named. */
  active: MeshItem | null = null;

  constructor(
    readonly name: string,
    readonly level: 'top' | 'sub',
    private readonly log: SimLog,
  ) {}

  get items(): readonly MeshItem[] {
    return this._items;
  }

  set items(items: readonly MeshItem[]) {
    this._items = items;
    this.subMeshes = items.map((it) => (it instanceof Mesh ? it : null));
  }

  /** 0 = converged (or gave up after MAX_MESH_PASSES, as OSK does), 1 = a model failed. */
  iterationStep(): number {
    const items = this._items;
    const subMeshes = this.subMeshes;
    for (let pass = 0; pass < MAX_MESH_PASSES; pass++) {
      this.lastPasses = pass + 1;
      for (let i = items.length - 1; i >= 0; i--) {
        const item = items[i]!;
        const sub = subMeshes[i];
        this.active = item;
        // A sub-mesh runs its whole iteration inside the parent's backward pass.
        const r = sub ? sub.iterationStep() : (item as Model).backIterStep();
        if (r === 1) {
          this.log.error(`Mesh '${this.name}': backiteration step error in '${item.name}'.`, this.name);
          return this.done(1);
        }
      }
      let converged = true;
      for (let i = 0; i < items.length; i++) {
        if (subMeshes[i]) continue;
        const item = items[i] as Model;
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

/**
 * Phase 5 of the build: resolves the <meshes> section into Mesh objects and checks the graph,
 * so that no iteration can recurse forever or skip part of the system: no mesh contains itself
 * (directly or through others), every item is in exactly one place, a top-level mesh exists
 * whenever meshes do, and every sub mesh sits inside one. Returns the top-level meshes.
 */
export function linkMeshes(configs: readonly MeshConfig[], modelNamed: (name: string) => Model | undefined, log: SimLog): Mesh[] {
  const byName = new Map(configs.map((mc) => [mc.name, mc]));
  for (const mc of configs) {
    for (const it of mc.items) {
      const found = it.kind === 'mesh' ? byName.has(it.name) : modelNamed(it.name) !== undefined;
      if (!found) throw new OskInputError(`mesh "${mc.name}": unknown ${it.kind} "${it.name}"`, it.pos);
    }
  }
  checkNoCycle(configs, byName);
  const parent = new Map<string, Holder>();
  for (const mc of configs) {
    for (const it of mc.items) {
      const key = `${it.kind}:${it.name}`;
      const first = parent.get(key);
      if (first) {
        const where = first.mesh === mc ? `twice in mesh "${mc.name}"` : `in meshes "${first.mesh.name}" and "${mc.name}"`;
        throw new OskInputError(`${it.kind} "${it.name}" is ${where} (line ${first.item.pos.line}); each may be iterated in one place only`, it.pos);
      }
      parent.set(key, { mesh: mc, item: it });
    }
  }
  checkNesting(configs, parent);
  const tops = configs.filter((mc) => mc.level === 'top');
  if (configs.length > 0 && tops.length === 0) {
    const names = configs.map((mc) => `"${mc.name}"`).join(', ');
    throw new OskInputError(`no mesh has level="top" (meshes ${names}); nothing would be iterated`, configs[0]!.pos);
  }
  for (const mc of configs) {
    const holder = parent.get(`mesh:${mc.name}`);
    if (mc.level === 'top' && holder) {
      throw new OskInputError(`mesh "${mc.name}" has level="top" but is inside mesh "${holder.mesh.name}"; make it level="sub"`, holder.item.pos);
    }
    if (mc.level === 'sub' && !holder) {
      throw new OskInputError(`mesh "${mc.name}" has level="sub" but no mesh contains it, so it would never be iterated`, mc.pos);
    }
  }
  const meshes = new Map<string, Mesh>();
  for (const mc of configs) meshes.set(mc.name, new Mesh(mc.name, mc.level, log));
  for (const mc of configs) {
    meshes.get(mc.name)!.items = mc.items.map((it): MeshItem => (it.kind === 'mesh' ? meshes.get(it.name)! : modelNamed(it.name)!));
  }
  return tops.map((mc) => meshes.get(mc.name)!);
}

/** Mesh iteration recurses into sub meshes; deeper nesting than this is refused, not a stack overflow. */
export const MAX_MESH_DEPTH = 64;

interface Holder {
  readonly mesh: MeshConfig;
  readonly item: MeshItemConfig;
}

/** The mesh holding each item ("model:NAME" / "mesh:NAME"). */
type Holders = ReadonlyMap<string, Holder>;

/** Depth-first search over "contains" (with its own stack: a long chain cannot overflow the call stack). */
function checkNoCycle(configs: readonly MeshConfig[], byName: ReadonlyMap<string, MeshConfig>): void {
  const state = new Map<string, 'open' | 'done'>();
  for (const root of configs) {
    if (state.has(root.name)) continue;
    const stack = [{ mesh: root, next: 0 }];
    state.set(root.name, 'open');
    while (stack.length > 0) {
      const frame = stack[stack.length - 1]!;
      const it = frame.mesh.items[frame.next++];
      if (!it) {
        state.set(frame.mesh.name, 'done');
        stack.pop();
      } else if (it.kind === 'mesh' && state.get(it.name) === 'open') {
        const cycle = [...stack.slice(stack.findIndex((f) => f.mesh.name === it.name)).map((f) => f.mesh.name), it.name];
        const shown = cycle.map((n) => `"${n}"`);
        if (shown.length > 8) shown.splice(4, shown.length - 6, `… ${shown.length - 6} more …`);
        const what = cycle.length === 2 ? `mesh "${it.name}" contains itself` : `meshes contain each other (${shown.join(' contains ')})`;
        throw new OskInputError(`${what}: the iteration would never end`, it.pos);
      } else if (it.kind === 'mesh' && !state.has(it.name)) {
        state.set(it.name, 'open');
        stack.push({ mesh: byName.get(it.name)!, next: 0 });
      }
    }
  }
}

/** Without cycles and with one holder per mesh, walking up the holders ends at an outermost mesh. */
function checkNesting(configs: readonly MeshConfig[], holders: Holders): void {
  for (const mc of configs) {
    let depth = 1;
    for (let up = holders.get(`mesh:${mc.name}`); up; up = holders.get(`mesh:${up.mesh.name}`)) {
      if (++depth > MAX_MESH_DEPTH) throw new OskInputError(`mesh "${mc.name}" is nested more than ${MAX_MESH_DEPTH} meshes deep`, mc.pos);
    }
  }
}
