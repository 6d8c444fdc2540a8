import { t } from '../../i18n/catalog';
import fixWebmDuration from 'fix-webm-duration';
import { cssVariable } from '../theme';
import { svgImage } from '../toolbar/exportPng';
import { gifFrames, type GifFrames } from './gifFrames';
import { RECORDING_TYPES, type RecordingWindow } from './recordingSupport';
import { videoLayout } from './videoLayout';
import { webmMediaLength } from './webmSpan';
import { MAX_RECORDER_START_MS } from '../../core/budgets';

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

  // A view that has not changed since the last frame keeps its image: decoding an SVG is most of a frame's work.
  const cache = views.map(() => ({ markup: '', image: null as Promise<HTMLImageElement> | null }));
  const imageOf = (svg: SVGSVGElement, i: number): Promise<HTMLImageElement> => {
    const entry = cache[i]!;
    const markup = svg.outerHTML;
    if (entry.image === null || entry.markup !== markup) {
      entry.markup = markup;
      entry.image = svgImage(svg);
      entry.image.catch(() => {
        entry.image = null;
      });
    }
    return entry.image;
  };
  let drawn: { images: readonly Promise<HTMLImageElement>[]; title: string } | null = null;
  /** Draws a frame; whether it differs from the last one. */
  const draw = async (): Promise<boolean> => {
    const pending = views.map(imageOf);
    const title = options.title();
    const changed = drawn === null || drawn.title !== title || pending.some((image, i) => image !== drawn!.images[i]);
    drawn = { images: pending, title };
    const images = await Promise.all(pending);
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
    context.fillText(title, 14, layout.title.height / 2, layout.width - 28);
    return changed;
  };
  await draw();

  const gif: GifFrames | null = options.format === 'webm' ? null : gifFrames(doc, canvas.width, canvas.height);
  const chunks: Blob[] = [];
  let recorder: MediaRecorder | null = null;
  // The WebM's timestamps count from the first frame painted after start(): the files' time zero is that paint.
  let startCalled = options.format === 'gif' ? -Infinity : Infinity;
  let zero: number | null = null;
  let lastFrame = 0;
  let running = true;
  let drawing: Promise<void> = Promise.resolve();
  const loop = (): void => {
    if (!running) return;
    const start = performance.now();
    drawing = draw()
      .then((changed) => {
        const now = performance.now();
        if (!running || now < startCalled) return;
        if (zero === null) {
          zero = now;
          gif?.add(canvas, 0);
        } else if (changed) gif?.add(canvas, now - lastFrame);
        else gif?.hold(now - lastFrame);
        lastFrame = now;
      })
      .catch(() => {})
      .then(() => {
        if (running) setTimeout(loop, Math.max(0, 1000 / FPS - (performance.now() - start)));
      });
  };
  loop();

  if (options.format !== 'gif') {
    const Recorder = (win as RecordingWindow).MediaRecorder!;
    const mimeType = RECORDING_TYPES.find((type) => Recorder.isTypeSupported(type))!;
    const active = new Recorder(canvas.captureStream(FPS), { mimeType, videoBitsPerSecond: 4_000_000 });
    recorder = active;
    active.addEventListener('dataavailable', (event) => {
      if (event.data.size > 0) chunks.push(event.data);
    });
    let late: ReturnType<typeof setTimeout> | undefined;
    const begun = new Promise<void>((resolve, reject) => {
      late = setTimeout(() => reject(new Error(t('video.recorderLate', { seconds: MAX_RECORDER_START_MS / 1000 }))), MAX_RECORDER_START_MS);
      active.addEventListener('start', () => resolve(), { once: true });
      active.addEventListener('error', () => reject(new Error(t('video.recorderError'))), { once: true });
    });
    startCalled = performance.now();
    active.start(1000);
    // A loaded machine can take seconds to start: what is recorded (a sweep's time, Play) begins when it has.
    try {
      await begun;
    } catch (error) {
      running = false;
      if (active.state !== 'inactive') active.stop();
      for (const track of active.stream.getTracks()) track.stop();
      throw error;
    } finally {
      clearTimeout(late);
    }
  }

  return {
    async stop() {
      running = false;
      await drawing;
      const ended = performance.now();
      if (zero === null) {
        zero = ended;
        gif?.add(canvas, 0);
        lastFrame = ended;
      }
      let duration = ended - zero;
      let webm: Blob | undefined;
      if (recorder !== null) {
        const active = recorder;
        const stopped = new Promise<void>((resolve) => active.addEventListener('stop', () => resolve(), { once: true }));
        if (active.state !== 'inactive') active.stop();
        await stopped;
        for (const track of active.stream.getTracks()) track.stop();
        const raw = new Blob(chunks, { type: 'video/webm' });
        // MediaRecorder writes no duration: players then show Infinity and seek badly.
        if (raw.size > 0) duration = webmMediaLength(new Uint8Array(await raw.arrayBuffer()), 1000 / FPS) ?? duration;
        webm = raw.size === 0 ? raw : await fixWebmDuration(raw, duration, { logger: false });
      }
      const gifBlob = gif?.finish(ended - lastFrame);
      return { ...(webm === undefined ? {} : { webm }), ...(gifBlob === undefined ? {} : { gif: gifBlob }), duration };
    },
  };
}
