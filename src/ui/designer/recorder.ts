import { t } from '../../i18n/catalog';
import type { AppState } from '../../state/types';
import { setFlag, setText } from '../draw/domWrites';
import { block, labelledCheckbox, labelledSelect, textButton } from '../dom';
import { schemeName, schemeParamsText } from '../format/scheme';
import { downloadBlob } from '../toolbar/download';
import { designFileStem } from '../toolbar/fileName';
import type { Dispatch } from '../view';
import { recordingUnsupported } from './recordingSupport';
import type { Recorded, VideoCapture, VideoFormat } from './videoCapture';
import { MAX_RECORDING_MS } from '../../core/budgets';

/** A sweep of h is drawn at once, so a recording of it holds it this long. */
export const SWEEP_MS = 4000;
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
  /** When the capture began (it may take a while to start), or null before. */
  start: number | null;
}

/**
 * "Record video": records the editor (and, if ticked, the φ and mask charts) while Play or Sweep h runs, and
 * saves a WebM (its duration written), an animated GIF for slides, or both. With neither running it starts Play and stops after one cycle of the levels; pausing Play,
 * ending the sweep or Stop ends it sooner. A progress bar shows how far it is. It reads the store on a timer,
 * as the recording runs whether or not anything is redrawn.
 */
export function createRecorder(card: HTMLElement, options: RecorderOptions): void {
  const { dispatch, getState } = options;
  const doc = card.ownerDocument;
  const note = block(card, 'video-note', 'p');
  note.textContent = t('video.note');
  const charts = labelledCheckbox(card, t('video.charts'));
  const format = labelledSelect(card, t('video.format'), [
    { value: 'webm', label: t('video.formatWebm') },
    { value: 'gif', label: t('video.formatGif') },
    { value: 'both', label: t('video.formatBoth') },
  ]);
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
    const chosen = format.value as VideoFormat;
    const unsupported = chosen === 'gif' ? null : recordingUnsupported(doc.defaultView ?? window);
    if (unsupported !== null) return void setText(status, unsupported);
    const svgs = [options.views.editor, options.views.phi, options.views.mask].map((view) => view.querySelector('svg'));
    const [editor, phi, mask] = svgs;
    if (!editor || !phi || !mask) return void setText(status, t('video.missingView'));
    const state = getState();
    const { iterations, sweep } = state.teach.lessons;
    let follow: Follow;
    if (iterations.playing) follow = { kind: 'play', startedPlay: false, changes: 0, level: iterations.level };
    else if (sweep !== null) follow = { kind: 'sweep' };
    else follow = { kind: 'play', startedPlay: true, changes: 0, level: 0 };
    // The capture code loads with the first recording.
    const withCharts = charts.checked;
    const title = (): string => {
      const now = getState();
      const vars = { scheme: schemeName(now.design.scheme), params: schemeParamsText(now.design.scheme), level: now.teach.lessons.iterations.level };
      return t(follow.kind === 'play' ? 'video.titleLevel' : 'video.title', vars);
    };
    const capture = import('./videoCapture').then(({ startCapture }) => startCapture(editor, withCharts ? [phi, mask] : [], { format: chosen, title }));
    const current: Recording = { capture, follow, start: null };
    recording = current;
    // What is recorded starts once the capture runs: Play from level 0, and the sweep's time.
    void capture.then(() => {
      if (recording !== current) return;
      current.start = performance.now();
      if (follow.kind === 'play' && follow.startedPlay) {
        dispatch({ type: 'lessons/setLevel', level: 0 });
        dispatch({ type: 'lessons/setPlaying', playing: true });
      } else if (follow.kind === 'play') {
        follow.level = getState().teach.lessons.iterations.level;
      }
    }, () => {});
    show(true);
    progress.value = 0;
    setText(status, t(follow.kind === 'play' ? 'video.recordingPlay' : 'video.recordingSweep'));
    capture.catch((error: unknown) => {
      setText(status, t('video.failed', { error: error instanceof Error ? error.message : String(error) }));
      void finish(false);
    });
    timer = setInterval(tick, TICK_MS);
  }

  /** Follows what is recorded; true when the recording is complete. */
  function done(current: Recording, state: AppState, elapsed: number): boolean {
    if (elapsed >= MAX_RECORDING_MS) return true;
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
    if (recording === null || recording.start === null) return;
    if (done(recording, getState(), performance.now() - recording.start)) void finish();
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
      const recorded = await (await current.capture).stop();
      if (save) saveFiles(recorded);
    } catch (error) {
      if (save) setText(status, t('video.notSaved', { error: error instanceof Error ? error.message : String(error) }));
    } finally {
      show(false);
    }
  }

  function saveFiles(recorded: Recorded): void {
    const files = [recorded.webm && ['webm', recorded.webm], recorded.gif && ['gif', recorded.gif]].filter((file): file is [string, Blob] => !!file);
    if (files.length === 0 || files.some(([, blob]) => blob.size === 0)) return void setText(status, t('video.empty'));
    const stem = designFileStem(getState().design.scheme);
    const names = files.map(([extension, blob]) => {
      const name = `${stem}.${extension}`;
      downloadBlob(doc, blob, name);
      return t('video.file', { name, size: Math.max(1, Math.round(blob.size / 1024)) });
    });
    setText(status, t('video.saved', { files: names.join(', '), seconds: Math.round(recorded.duration / 100) / 10 }));
  }

  // Without MediaRecorder only a GIF can be made: the button waits for that choice.
  const refresh = (): void => {
    const unsupported = format.value === 'gif' ? null : recordingUnsupported(doc.defaultView ?? window);
    if (recording === null) setFlag(record, 'disabled', unsupported !== null);
    if (unsupported !== null) setText(status, unsupported);
    else if (recording === null && status.textContent === recordingUnsupported(doc.defaultView ?? window)) setText(status, '');
  };
  format.addEventListener('change', refresh);
  refresh();
}
