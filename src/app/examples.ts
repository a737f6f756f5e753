/**
 * The bundled example inputs: every work/*.xml of the repository, loaded on demand. The default
 * one opens when the page starts.
 */
const sources = import.meta.glob<string>('../../work/*.xml', { query: '?raw', import: 'default' });

export const DEFAULT_EXAMPLE = 'Rocket-Stage-Simulation.xml';

export interface Example {
  readonly name: string;
  load(): Promise<string>;
}

export const examples: readonly Example[] = Object.entries(sources)
  .map(([path, load]) => ({ name: path.slice(path.lastIndexOf('/') + 1), load }))
  .sort((a, b) => (a.name === DEFAULT_EXAMPLE ? -1 : b.name === DEFAULT_EXAMPLE ? 1 : a.name.localeCompare(b.name)));
