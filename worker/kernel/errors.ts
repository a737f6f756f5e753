/**
 * Errors that users see. Each names where the problem is (file and line, model, variable or
 * command) in its message; no caller needs a stack trace to understand it.
 */
import type { SourcePos } from './config.js';

/** A problem in an input file or in options that stand for one (--set). */
export class OskInputError extends Error {
  override readonly name = 'OskInputError';
  constructor(
    message: string,
    readonly pos?: SourcePos,
  ) {
    super(pos ? `${pos.file}:${pos.line}: ${message}` : message);
  }
}

/** A run that cannot go on: a model step failed or a state became non-finite. */
export class OskRunError extends Error {
  override readonly name = 'OskRunError';
  constructor(
    message: string,
    readonly model?: string,
    readonly variable?: string,
  ) {
    super(message);
  }
}
