import { t } from '../../i18n/catalog';
import type { Trace } from '../../state/nonvisual/sonify';
import { setText } from '../draw/domWrites';
import { playTrace, type AudioLike, type Playback } from './audioPlayer';

export const SPEEDS = [0.5, 1, 1.5, 2] as const;

/** The one player of the page: one trace at a time, at the chosen speed and volume; Escape stops it. */
export interface Listener {
  /** Plays the trace the builder makes for the speed now (null: nothing to play, said in the status). */
  play(build: (speed: number) => Trace | null): void;
  stop(): void;
  playing(): boolean;
  /** The speed and volume controls, for the curve's bar. */
  readonly settings: HTMLElement;
  /** Shows and hides them where the bar shares the legend's row (Embed, Present: nonvisual.css); hidden elsewhere. */
  readonly settingsToggle: HTMLButtonElement;
  /** The polite status line: playing, stopped, or why nothing plays. */
  readonly status: HTMLElement;
}

type AudioFactory = () => AudioLike | null;

/** A new AudioContext of this browser, or null where it has none. */
export function browserAudio(win: Window): AudioFactory {
  return () => {
    const Context = (win as unknown as { AudioContext?: new () => AudioContext }).AudioContext;
    return Context === undefined ? null : new Context();
  };
}

export function createListener(doc: Document, audio: AudioFactory): Listener {
  let context: AudioLike | null = null;
  let current: Playback | null = null;
  let timer: ReturnType<typeof setTimeout> | null = null;
  const status = doc.createElement('p');
  status.className = 'visually-hidden';
  status.setAttribute('role', 'status');
  const settings = doc.createElement('div');
  settings.className = 'nonvisual-settings';
  // The names are spans: a small frame or a projector shows the controls without them (nonvisual.css), still named.
  const name = (text: string): HTMLSpanElement => Object.assign(doc.createElement('span'), { className: 'nonvisual-setting-name', textContent: text });
  const speedLabel = doc.createElement('label');
  speedLabel.append(name(t('nonvisual.speed')));
  const speed = doc.createElement('select');
  for (const value of SPEEDS) {
    const option = doc.createElement('option');
    option.value = String(value);
    option.textContent = t('nonvisual.speed.option', { speed: String(value) });
    option.selected = value === 1;
    speed.append(option);
  }
  speed.title = t('nonvisual.speed');
  speedLabel.append(speed);
  const volumeLabel = doc.createElement('label');
  volumeLabel.append(name(t('nonvisual.volume')));
  const volume = doc.createElement('input');
  Object.assign(volume, { type: 'range', min: '0', max: '100', step: '5', value: '60' });
  volume.title = t('nonvisual.volume');
  volumeLabel.append(volume);
  settings.append(speedLabel, volumeLabel);
  settings.id = 'ripplet-listen-settings';
  const settingsToggle = doc.createElement('button');
  Object.assign(settingsToggle, { type: 'button', className: 'nonvisual-button nonvisual-settings-toggle', textContent: '⚙', title: t('nonvisual.settings') });
  settingsToggle.setAttribute('aria-label', t('nonvisual.settings'));
  settingsToggle.setAttribute('aria-controls', settings.id);
  settingsToggle.setAttribute('aria-expanded', 'false');
  settingsToggle.addEventListener('click', () => {
    const open = settingsToggle.getAttribute('aria-expanded') !== 'true';
    settingsToggle.setAttribute('aria-expanded', String(open));
    settings.classList.toggle('nonvisual-settings-open', open);
  });

  const finish = (said: string | null): void => {
    current?.stop();
    current = null;
    if (timer !== null) clearTimeout(timer);
    timer = null;
    if (said !== null) setText(status, said);
  };
  // Captured, wherever the focus is (a point or a dialog stops Escape's bubbling): while a trace plays, Escape stops
  // it and does nothing else; the next Escape deselects or closes as it always does.
  doc.addEventListener('keydown', (event) => {
    if (event.key !== 'Escape' || current === null) return;
    event.preventDefault();
    event.stopPropagation();
    finish(t('nonvisual.audio.stopped'));
  }, true);

  return {
    settings,
    settingsToggle,
    status,
    playing: () => current !== null,
    stop: () => finish(current === null ? null : t('nonvisual.audio.stopped')),
    play(build) {
      finish(null);
      const trace = build(Number(speed.value));
      if (trace === null || trace.duration <= 0) return setText(status, t('nonvisual.audio.nothing'));
      context ??= audio();
      if (context === null) return setText(status, t('nonvisual.audio.unavailable'));
      void (context as Partial<AudioContext>).resume?.();
      current = playTrace(context, trace, Number(volume.value) / 100);
      setText(status, t('nonvisual.audio.playing', { seconds: Math.round(trace.duration * 10) / 10 }));
      timer = setTimeout(() => finish(null), (trace.duration + 0.2) * 1000);
    },
  };
}
