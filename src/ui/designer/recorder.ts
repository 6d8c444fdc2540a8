import type { AppState } from '../../state/types';
import { setFlag, setText } from '../draw/domWrites';
import { block, labelledCheckbox, textButton } from '../dom';
import { downloadBlob } from '../toolbar/download';
import { designFileStem } from '../toolbar/fileName';
import type { Dispatch } from '../view';
import { recordingUnsupported } from './recordingSupport';
import { t } from '../../i18n/catalog';
import type { VideoCapture } from './videoCapture';

/** A sweep of h is drawn at once, so a recording of it holds it this long. */
export const SWEEP_MS = 4000;
/** No recording runs longer: a minute of video is plenty for a slide, and memory stays bounded. */
export const MAX_MS = 60_000;
const TICK_MS = 100;

export interface RecorderOptions {
  readonly dispatch: Dispatch;
  readonly getState: () => AppState;
  /** The editor's and the charts' containers, whose SVGs are recorded. */
  readonly views: { readonly editor: HTMLElement; readonly phi: HTMLElement; readonly mask: HTMLElement };
}

/** What a recording follows: the iterations playing (one full cycle), or a sweep of h. */
type Follow = { readonly kind: 'play'; readonly startedPlay: boolean; changes: number; level: number } | { readonly kind: 'sweep' };

interface Recording {
  readonly capture: Promise<VideoCapture>;
  readonly follow: Follow;
  readonly start: number;
}

/**
 * "Record video": records the editor (and, if ticked, the φ and mask charts) while Play or Sweep h runs, and
 * saves a WebM. With neither running it starts Play and stops after one cycle of the levels; pausing Play,
 * ending the sweep or Stop ends it sooner. A progress bar shows how far it is. It reads the store on a timer,
 * as the recording runs whether or not anything is redrawn.
 */
export function createRecorder(card: HTMLElement, options: RecorderOptions): void {
  const { dispatch, getState } = options;
  const doc = card.ownerDocument;
  const note = block(card, 'video-note', 'p');
  note.textContent = t('video.note');
  const charts = labelledCheckbox(card, t('video.charts'));
  const row = block(card, 'video-controls');
  const record = textButton(row, t('video.record'), 'video-record', () => void begin());
  const progress = doc.createElement('progress');
  progress.className = 'video-progress';
  progress.max = 1;
  progress.value = 0;
  progress.setAttribute('aria-label', t('video.progress'));
  progress.hidden = true;
  row.append(progress);
  const stop = textButton(row, t('video.stop'), 'video-stop', () => void finish());
  stop.hidden = true;
  const status = block(card, 'video-status', 'p');
  status.setAttribute('role', 'status');

  let recording: Recording | null = null;
  let timer: ReturnType<typeof setInterval> | null = null;

  const show = (on: boolean): void => {
    setFlag(record, 'disabled', on);
    setFlag(progress, 'hidden', !on);
    setFlag(stop, 'hidden', !on);
  };

  async function begin(): Promise<void> {
    const unsupported = recordingUnsupported(doc.defaultView ?? window);
    if (unsupported !== null) return void setText(status, unsupported);
    const svgs = [options.views.editor, options.views.phi, options.views.mask].map((view) => view.querySelector('svg'));
    const [editor, phi, mask] = svgs;
    if (!editor || !phi || !mask) return void setText(status, t('video.noView'));
    const state = getState();
    const { iterations, sweep } = state.teach.lessons;
    let follow: Follow;
    if (iterations.playing) follow = { kind: 'play', startedPlay: false, changes: 0, level: iterations.level };
    else if (sweep !== null) follow = { kind: 'sweep' };
    else {
      dispatch({ type: 'lessons/setLevel', level: 0 });
      dispatch({ type: 'lessons/setPlaying', playing: true });
      follow = { kind: 'play', startedPlay: true, changes: 0, level: 0 };
    }
    // The capture code loads with the first recording.
    const withCharts = charts.checked;
    const capture = import('./videoCapture').then(({ startCapture }) => startCapture(editor, withCharts ? [phi, mask] : []));
    recording = { capture, follow, start: performance.now() };
    show(true);
    progress.value = 0;
    setText(status, t(follow.kind === 'play' ? 'video.recordingIterations' : 'video.recordingSweep'));
    capture.catch((error: unknown) => {
      setText(status, t('video.failed', { reason: error instanceof Error ? error.message : String(error) }));
      void finish(false);
    });
    timer = setInterval(tick, TICK_MS);
  }

  /** Follows what is recorded; true when the recording is complete. */
  function done(current: Recording, state: AppState, elapsed: number): boolean {
    if (elapsed >= MAX_MS) return true;
    const { follow } = current;
    if (follow.kind === 'sweep') {
      progress.value = Math.min(1, elapsed / SWEEP_MS);
      return state.teach.lessons.sweep === null || elapsed >= SWEEP_MS;
    }
    const { playing, level, last } = state.teach.lessons.iterations;
    if (!playing) return true;
    if (level !== follow.level) {
      follow.level = level;
      follow.changes += 1;
    }
    progress.value = Math.min(1, follow.changes / (last + 1));
    return follow.changes > last;
  }

  function tick(): void {
    if (recording !== null && done(recording, getState(), performance.now() - recording.start)) void finish();
  }

  async function finish(save = true): Promise<void> {
    const current = recording;
    if (current === null) return;
    recording = null;
    if (timer !== null) clearInterval(timer);
    timer = null;
    if (current.follow.kind === 'play' && current.follow.startedPlay && getState().teach.lessons.iterations.playing) {
      dispatch({ type: 'lessons/setPlaying', playing: false });
    }
    progress.value = 1;
    try {
      const blob = await (await current.capture).stop();
      if (!save) return;
      if (blob.size === 0) {
        setText(status, t('video.empty'));
        return;
      }
      const name = `${designFileStem(getState().design.scheme)}.webm`;
      downloadBlob(doc, blob, name);
      setText(status, t('video.saved', { name, kb: Math.max(1, Math.round(blob.size / 1024)) }));
    } catch (error) {
      if (save) setText(status, t('video.notSaved', { reason: error instanceof Error ? error.message : String(error) }));
    } finally {
      show(false);
    }
  }

  const unsupported = recordingUnsupported(doc.defaultView ?? window);
  if (unsupported !== null) {
    setText(status, unsupported);
    record.disabled = true;
  }
}
