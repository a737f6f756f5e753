/** The simulator log: what OSK's logback wrote, as messages a UI or the CLI can show. */
export type LogLevel = 'debug' | 'info' | 'warn' | 'error';

export interface LogMessage {
  readonly level: LogLevel;
  readonly text: string;
  /** Model (or kernel part) that wrote it. */
  readonly source?: string;
}

export type LogSink = (m: LogMessage) => void;

export class SimLog {
  private readonly sinks: LogSink[] = [];
  /**
   * Repeated identical warnings (e.g. the JKC index warning every step) are counted, not stored:
   * by source, then text (no key string is built for a warning that repeats every step).
   */
  private readonly counts = new Map<string, Map<string, number>>();

  constructor(private readonly minLevel: LogLevel = 'info') {}

  addSink(sink: LogSink): () => void {
    this.sinks.push(sink);
    return () => {
      const i = this.sinks.indexOf(sink);
      if (i >= 0) this.sinks.splice(i, 1);
    };
  }

  debug(text: string, source?: string): void {
    this.write('debug', text, source);
  }
  info(text: string, source?: string): void {
    this.write('info', text, source);
  }
  warn(text: string, source?: string): void {
    this.write('warn', text, source);
  }
  error(text: string, source?: string): void {
    this.write('error', text, source);
  }

  /**
   * A warning OSK writes on every step (e.g. "Indices out of bounds in JKCParams"): reported the
   * first time only, then counted, so a long run does not flood the log or grow memory.
   */
  warnOnce(text: string, source?: string): void {
    const from = source ?? '';
    let texts = this.counts.get(from);
    if (!texts) this.counts.set(from, (texts = new Map()));
    const n = texts.get(text) ?? 0;
    texts.set(text, n + 1);
    if (n === 0) this.write('warn', `${text} (reported once; repeats are counted)`, source);
  }

  /** The counted warnings as [source NUL text, count] (for a snapshot, so a restored run does not report them again). */
  repeats(): [string, number][] {
    return [...this.counts].flatMap(([from, texts]) => [...texts].map(([text, n]): [string, number] => [`${from}\u0000${text}`, n]));
  }

  restoreRepeats(entries: readonly (readonly [string, number])[]): void {
    this.counts.clear();
    for (const [key, n] of entries) {
      const cut = key.indexOf('\u0000');
      const from = cut < 0 ? '' : key.slice(0, cut);
      let texts = this.counts.get(from);
      if (!texts) this.counts.set(from, (texts = new Map()));
      texts.set(key.slice(cut + 1), n);
    }
  }

  repeatCount(text: string, source?: string): number {
    return this.counts.get(source ?? '')?.get(text) ?? 0;
  }

  private write(level: LogLevel, text: string, source?: string): void {
    if (RANK[level] < RANK[this.minLevel]) return;
    const m: LogMessage = source === undefined ? { level, text } : { level, text, source };
    for (const s of this.sinks) s(m);
  }
}

const RANK: Record<LogLevel, number> = { debug: 0, info: 1, warn: 2, error: 3 };
