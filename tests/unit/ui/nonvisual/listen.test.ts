import { describe, expect, it } from 'vitest';
import type { AudioLike } from '../../../../src/ui/nonvisual/audioPlayer';
import { createListener } from '../../../../src/ui/nonvisual/listen';
import type { Trace } from '../../../../src/state/nonvisual/sonify';
import { FakeAudioContext } from './fakeAudio';

const trace = (duration: number): Trace => ({ duration, glide: [{ at: 0, frequency: 220, pan: 0 }, { at: duration, frequency: 880, pan: 0 }], notes: [], noise: [] });

describe('the listener', () => {
  it('plays at the chosen speed, and Escape stops it even where a control keeps Escape to itself', () => {
    const listener = createListener(document, () => new FakeAudioContext() as unknown as AudioLike);
    document.body.replaceChildren(listener.settings, listener.status);
    const speed = listener.settings.querySelector('select')!;
    speed.value = '2';
    let asked = 0;
    listener.play((s) => {
      asked = s;
      return trace(4 / s);
    });
    expect(asked).toBe(2);
    expect(listener.playing()).toBe(true);
    expect(listener.status.textContent).toBe('Playing, 2 seconds. Escape stops.');

    const point = document.createElement('button');
    point.addEventListener('keydown', (event) => event.stopPropagation());
    document.body.append(point);
    const escape = new KeyboardEvent('keydown', { key: 'Escape', bubbles: true, cancelable: true });
    point.dispatchEvent(escape);
    expect(listener.playing()).toBe(false);
    expect(escape.defaultPrevented).toBe(true);
    expect(listener.status.textContent).toBe('Stopped.');
  });

  it('says why nothing plays: no curve, or no Web Audio', () => {
    const silent = createListener(document, () => null);
    silent.play(() => null);
    expect(silent.status.textContent).toBe('Nothing to play: there is no curve drawn.');
    silent.play(() => trace(4));
    expect(silent.status.textContent).toBe('This browser has no Web Audio: the trace cannot be played.');
  });
});
