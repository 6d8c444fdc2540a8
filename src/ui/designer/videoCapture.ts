import { cssVariable } from '../theme';
import { placeViews, svgImage } from '../toolbar/exportPng';
import { RECORDING_TYPES, type RecordingWindow } from './recordingSupport';

/** Frames per second of the recording: smooth for a level or an h that changes a few times a second. */
export const FPS = 12;

export interface VideoCapture {
  /** Ends the recording; the WebM file. */
  stop(): Promise<Blob>;
}

/**
 * Records the views into a WebM through MediaRecorder: each frame draws the editor (and the charts, if given)
 * onto a canvas, as Export PNG composes them, and the canvas is streamed. Frames never overlap: the next
 * is drawn when the last is done, at most FPS a second.
 */
export async function startCapture(editor: SVGSVGElement, charts: readonly SVGSVGElement[]): Promise<VideoCapture> {
  const doc = editor.ownerDocument;
  const win = doc.defaultView!;
  const { placements, width, height } = placeViews(editor, charts);
  const canvas = doc.createElement('canvas');
  // Even sizes: VP8 and VP9 encode whole 2 × 2 blocks.
  canvas.width = 2 * Math.ceil(width / 2);
  canvas.height = 2 * Math.ceil(height / 2);
  const context = canvas.getContext('2d');
  if (context === null) throw new Error('this browser cannot draw onto a canvas');

  const draw = async (): Promise<void> => {
    const images = await Promise.all(placements.map((p) => svgImage(p.svg)));
    context.fillStyle = cssVariable(editor, '--paper');
    context.fillRect(0, 0, canvas.width, canvas.height);
    images.forEach((image, i) => {
      const p = placements[i]!;
      if (p.width > 0 && p.height > 0) context.drawImage(image, p.x, p.y, p.width, p.height);
    });
  };
  await draw();

  const Recorder = (win as RecordingWindow).MediaRecorder!;
  const mimeType = RECORDING_TYPES.find((type) => Recorder.isTypeSupported(type))!;
  const recorder = new Recorder(canvas.captureStream(FPS), { mimeType, videoBitsPerSecond: 4_000_000 });
  const chunks: Blob[] = [];
  recorder.addEventListener('dataavailable', (event) => {
    if (event.data.size > 0) chunks.push(event.data);
  });
  recorder.start(1000);

  let running = true;
  let drawing: Promise<void> = Promise.resolve();
  const loop = (): void => {
    if (!running) return;
    const start = performance.now();
    drawing = draw()
      .catch(() => {})
      .then(() => {
        if (running) setTimeout(loop, Math.max(0, 1000 / FPS - (performance.now() - start)));
      });
  };
  loop();

  return {
    async stop() {
      running = false;
      await drawing;
      const stopped = new Promise<void>((resolve) => recorder.addEventListener('stop', () => resolve(), { once: true }));
      if (recorder.state !== 'inactive') recorder.stop();
      await stopped;
      for (const track of (recorder.stream as MediaStream).getTracks()) track.stop();
      return new Blob(chunks, { type: 'video/webm' });
    },
  };
}
