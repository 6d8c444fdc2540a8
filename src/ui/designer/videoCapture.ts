import { t } from '../../i18n/catalog';
import fixWebmDuration from 'fix-webm-duration';
import { cssVariable } from '../theme';
import { svgImage } from '../toolbar/exportPng';
import { gifFrames, type GifFrames } from './gifFrames';
import { RECORDING_TYPES, type RecordingWindow } from './recordingSupport';
import { videoLayout } from './videoLayout';

/** Frames per second of the recording: smooth for a level or an h that changes a few times a second. */
export const FPS = 12;
/** A slide-sized frame: 1280 pixels wide (more when the views are wider on screen). */
const TARGET_WIDTH = 1280;
const TITLE_HEIGHT = 44;

export type VideoFormat = 'webm' | 'gif' | 'both';

export interface Recorded {
  readonly webm?: Blob;
  readonly gif?: Blob;
  /** How long the recording ran, in ms: the WebM's written duration. */
  readonly duration: number;
}

export interface VideoCapture {
  /** Ends the recording; the files. */
  stop(): Promise<Recorded>;
}

/**
 * Records the views into a WebM through MediaRecorder (its duration written in afterwards, which the browser
 * leaves out) and/or an animated GIF: each frame draws a title line with the scheme and its parameters
 * (`title()`, read at every frame, as a sweep changes h), the editor filling the frame below and the charts,
 * if given, tiled beside it (videoLayout). Frames never overlap: the next is drawn when the last is done.
 */
export async function startCapture(editor: SVGSVGElement, charts: readonly SVGSVGElement[], options: { readonly format: VideoFormat; readonly title: () => string }): Promise<VideoCapture> {
  const doc = editor.ownerDocument;
  const win = doc.defaultView!;
  const box = (svg: SVGSVGElement) => svg.getBoundingClientRect();
  const layout = videoLayout(box(editor), charts.map(box), { targetWidth: TARGET_WIDTH, titleHeight: TITLE_HEIGHT });
  const canvas = doc.createElement('canvas');
  canvas.width = layout.width;
  canvas.height = layout.height;
  const context = canvas.getContext('2d');
  if (context === null) throw new Error(t('video.noCanvas'));
  const paper = cssVariable(editor, '--paper');
  const ink = cssVariable(editor, '--ink');
  const rule = cssVariable(editor, '--rule');
  const views = [editor, ...charts];
  const tiles = [layout.editor, ...layout.charts];

  const draw = async (): Promise<void> => {
    const images = await Promise.all(views.map((svg) => svgImage(svg)));
    context.fillStyle = paper;
    context.fillRect(0, 0, canvas.width, canvas.height);
    images.forEach((image, i) => {
      const tile = tiles[i]!;
      if (tile.width > 0 && tile.height > 0) context.drawImage(image, tile.x, tile.y, tile.width, tile.height);
    });
    context.fillStyle = rule;
    context.fillRect(0, layout.title.height - 1, layout.width, 1);
    context.fillStyle = ink;
    context.font = `600 ${Math.round(TITLE_HEIGHT * 0.45)}px sans-serif`;
    context.textBaseline = 'middle';
    context.fillText(options.title(), 14, layout.title.height / 2, layout.width - 28);
  };
  await draw();

  const wantWebm = options.format !== 'gif';
  const gif: GifFrames | null = options.format === 'webm' ? null : gifFrames(doc, canvas.width, canvas.height);
  let recorder: MediaRecorder | null = null;
  const chunks: Blob[] = [];
  if (wantWebm) {
    const Recorder = (win as RecordingWindow).MediaRecorder!;
    const mimeType = RECORDING_TYPES.find((type) => Recorder.isTypeSupported(type))!;
    recorder = new Recorder(canvas.captureStream(FPS), { mimeType, videoBitsPerSecond: 4_000_000 });
    recorder.addEventListener('dataavailable', (event) => {
      if (event.data.size > 0) chunks.push(event.data);
    });
    recorder.start(1000);
  }
  const started = performance.now();
  let lastFrame = started;
  gif?.add(canvas, 0);

  let running = true;
  let drawing: Promise<void> = Promise.resolve();
  const loop = (): void => {
    if (!running) return;
    const start = performance.now();
    drawing = draw()
      .then(() => {
        if (!running || gif === null) return;
        const now = performance.now();
        gif.add(canvas, now - lastFrame);
        lastFrame = now;
      })
      .catch(() => {})
      .then(() => {
        if (running) setTimeout(loop, Math.max(0, 1000 / FPS - (performance.now() - start)));
      });
  };
  setTimeout(loop, 1000 / FPS);

  return {
    async stop() {
      running = false;
      await drawing;
      const ended = performance.now();
      const duration = ended - started;
      let webm: Blob | undefined;
      if (recorder !== null) {
        const stopped = new Promise<void>((resolve) => recorder.addEventListener('stop', () => resolve(), { once: true }));
        if (recorder.state !== 'inactive') recorder.stop();
        await stopped;
        for (const track of (recorder.stream as MediaStream).getTracks()) track.stop();
        const raw = new Blob(chunks, { type: 'video/webm' });
        // MediaRecorder writes no duration: players then show Infinity and seek badly.
        webm = raw.size === 0 ? raw : await fixWebmDuration(raw, duration, { logger: false });
      }
      const gifBlob = gif?.finish(ended - lastFrame);
      return { ...(webm === undefined ? {} : { webm }), ...(gifBlob === undefined ? {} : { gif: gifBlob }), duration };
    },
  };
}
