import { t } from '../../i18n/catalog';
import { GIFEncoder, applyPalette, quantize } from 'gifenc';
import { MAX_GIF_WIDTH } from '../../core/budgets';

export interface GifFrames {
  /** Adds the canvas as it is now, `since` ms after the last frame (which is shown that long; GIF counts in hundredths). */
  add(source: HTMLCanvasElement, since: number): void;
  /** Shows the last frame `since` ms longer: the canvas has not changed, and a frame like the last adds nothing. */
  hold(since: number): void;
  /** Ends the file, the last frame shown for `since` ms; the GIF, looping forever. */
  finish(since: number): Blob;
  readonly frames: number;
}

/** An animated GIF made of canvas snapshots, each with its own 256-colour palette (gifenc). */
export function gifFrames(doc: Document, width: number, height: number): GifFrames {
  const scale = Math.min(1, MAX_GIF_WIDTH / width);
  const canvas = doc.createElement('canvas');
  canvas.width = Math.max(1, Math.round(width * scale));
  canvas.height = Math.max(1, Math.round(height * scale));
  const context = canvas.getContext('2d', { willReadFrequently: true });
  if (context === null) throw new Error(t('video.noCanvas'));
  const encoder = GIFEncoder();
  let frames = 0;
  // Time owed to the last frame: delays are whole hundredths, so the remainder is carried to the next.
  let carried = 0;
  let pending: { readonly index: Uint8Array; readonly palette: number[][] } | null = null;
  let held = 0;
  const flush = (delay: number) => {
    if (pending === null) return;
    const total = delay + held + carried;
    held = 0;
    const written = Math.max(10, Math.round(total / 10) * 10);
    carried = total - written;
    encoder.writeFrame(pending.index, canvas.width, canvas.height, { palette: pending.palette, delay: written, repeat: 0 });
    frames += 1;
    pending = null;
  };
  return {
    add(source, since) {
      flush(since);
      context.drawImage(source, 0, 0, canvas.width, canvas.height);
      const { data } = context.getImageData(0, 0, canvas.width, canvas.height);
      const palette = quantize(data, 256);
      pending = { index: applyPalette(data, palette), palette };
    },
    hold(since) {
      held += since;
    },
    finish(since) {
      flush(since);
      encoder.finish();
      return new Blob([encoder.bytes() as Uint8Array<ArrayBuffer>], { type: 'image/gif' });
    },
    get frames() {
      return frames;
    },
  };
}
