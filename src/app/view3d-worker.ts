/**
 * The 3D view's renderer thread (view3d-scene.ts): the panel transfers its canvas, then sends
 * resizes and the scene's inputs; an animation frame draws the latest of them.
 */
/// <reference lib="webworker" />
import { Scene3d, type ToView3d } from './view3d-scene.js';

let scene: Scene3d | undefined;
let scheduled = false;

const frame = (now: number) => {
  scheduled = false;
  if (scene?.frame(now)) schedule();
};

function schedule(): void {
  if (scheduled) return;
  scheduled = true;
  requestAnimationFrame(frame);
}

self.onmessage = (e: MessageEvent<ToView3d>) => {
  const msg = e.data;
  if (msg.type === 'init') scene = new Scene3d(msg.canvas, msg.width, msg.height, msg.dpr);
  else scene?.receive(msg);
  schedule();
};
