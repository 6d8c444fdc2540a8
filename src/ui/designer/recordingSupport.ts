import { t } from '../../i18n/catalog';

/** The WebM types the recorder asks for, best first. */
export const RECORDING_TYPES = ['video/webm;codecs=vp9', 'video/webm;codecs=vp8', 'video/webm'];
/** A window that may lack the recording APIs. */
export type RecordingWindow = Window & { readonly MediaRecorder?: typeof MediaRecorder; readonly HTMLCanvasElement?: typeof HTMLCanvasElement };

/** Why this browser cannot record, or null when it can. */
export function recordingUnsupported(win: Window): string | null {
  const { MediaRecorder: Recorder, HTMLCanvasElement: Canvas } = win as RecordingWindow;
  if (typeof Recorder !== 'function') return t('video.noRecorder');
  if (typeof Canvas?.prototype.captureStream !== 'function') return t('video.noCapture');
  if (!RECORDING_TYPES.some((type) => Recorder.isTypeSupported(type))) return t('video.noWebm');
  return null;
}
