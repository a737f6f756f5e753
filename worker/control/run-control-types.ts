/**
 * The run loop and the command engine, as seen by their users (the Web Worker, the CLI
 * console, the server). Implemented in runner.ts and commands.ts.
 */
import type { SimState } from '../kernel/simulation-types.js';

/** How fast the run loop steps. */
export type Pacing = 'realtime' | 'fast';

export interface RunnerStatus {
  readonly state: SimState;
  readonly steps: number;
  readonly timeMs: number;
  /** Simulated seconds per wall-clock second over the last second or so. */
  readonly realTimeFactor: number;
  readonly pacing: Pacing;
  /** Set when the run ended on an error (the message names the model and variable). */
  readonly error?: string;
}

/** Drives Simulation.step() between commands; commands are applied only between steps. */
export interface RunControl {
  readonly status: RunnerStatus;
  /** NOT_RUNNING → RUNNING (start() and the stepping loop). */
  run(): void;
  /** RUNNING → PAUSED (OSK's stop and pause: the run is held, resumable). */
  pause(): void;
  /** PAUSED → RUNNING. */
  resume(): void;
  /** Finishes the run: last row, footer, FINISHED; then the simulator ends. */
  shutdown(): void;
  setPacing(p: Pacing): void;
  onStatus(listener: (s: RunnerStatus) => void): () => void;
}

export interface CommandReply {
  /** The reply text, exactly as OSK 3.7 words it (never empty). */
  readonly text: string;
  readonly ok: boolean;
  /** What the host must do after sending the reply. */
  readonly effect?: 'shutdown' | 'disconnect';
}

export interface CommandExecutor {
  execute(line: string): CommandReply;
}
