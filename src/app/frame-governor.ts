/**
 * How many background Web Workers (the Sweep panel's) may hold a case: one fewer while the page
 * draws below LOW_FPS over a window, one more while it draws above HIGH_FPS. Cases take tens of
 * milliseconds, so a worker held back frees its core within a frame or two. It counts its own
 * animation frames, so it depends on no other panel.
 */
export class FrameGovernor {
  static readonly WINDOW_MS = 500;
  static readonly LOW_FPS = 40;
  static readonly HIGH_FPS = 52;
  active: number;
  private frames = 0;
  private windowStart = -1;
  private handle = 0;

  constructor(
    private readonly max: number,
    private readonly onRaise: () => void,
  ) {
    this.active = max;
    this.handle = requestAnimationFrame(this.tick);
  }

  private readonly tick = (now: number): void => {
    this.handle = requestAnimationFrame(this.tick);
    if (this.windowStart < 0) {
      this.windowStart = now;
      return;
    }
    this.frames++;
    const span = now - this.windowStart;
    if (span < FrameGovernor.WINDOW_MS) return;
    const fps = (this.frames * 1000) / span;
    this.frames = 0;
    this.windowStart = now;
    if (fps < FrameGovernor.LOW_FPS && this.active > 1) this.active--;
    else if (fps > FrameGovernor.HIGH_FPS && this.active < this.max) {
      this.active++;
      this.onRaise();
    }
  };

  dispose(): void {
    cancelAnimationFrame(this.handle);
  }
}
