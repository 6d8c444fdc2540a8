import { describe, expect, it } from 'vitest';
import { playTrace, type AudioLike } from '../../../../src/ui/nonvisual/audioPlayer';
import type { Trace } from '../../../../src/state/nonvisual/sonify';
import { FakeAudioContext } from './fakeAudio';

const trace: Trace = {
  duration: 2,
  glide: [
    { at: 0, frequency: 220, pan: -1 },
    { at: 1, frequency: 440, pan: 0 },
    { at: 2, frequency: 880, pan: 1 },
  ],
  notes: [{ kind: 'inflection', at: 1, duration: 0.1, frequency: 1320, pan: 0 }],
  noise: [{ at: 0.5, duration: 0.5 }],
};

describe('the audio player', () => {
  it('schedules the glide’s frequencies and pans from the context’s time on, then each note and the noise', () => {
    const context = new FakeAudioContext();
    playTrace(context as unknown as AudioLike, trace, 0.5);
    expect(context.frequencies()).toEqual([220, 440, 880, 1320]);
    expect(context.pans()).toEqual([-1, 0, 1, 0]);
    const glide = context.log.filter((s) => s.param === 'frequency').slice(0, 3).map((s) => s.time - 10);
    // A short lead (0.05 s) keeps the first value out of the past.
    glide.forEach((time, k) => expect(time).toBeCloseTo(0.05 + k, 9));
    expect(context.sources.map((s) => s.type)).toEqual(['sine', 'triangle', 'noise']);
    expect(context.sources[2]!.starts[0]! - 10).toBeCloseTo(0.55, 9);
    const master = context.log.find((s) => s.param === 'gain')!;
    expect(master.value).toBe(0.5);
  });

  it('stops every source when asked', () => {
    const context = new FakeAudioContext();
    const playback = playTrace(context as unknown as AudioLike, trace, 1);
    playback.stop();
    for (const source of context.sources) expect(source.stops).toContain(undefined);
  });

  it('plays without a panner where the context has none', () => {
    const context = new FakeAudioContext() as unknown as Record<string, unknown>;
    context.createStereoPanner = undefined;
    playTrace(context as unknown as AudioLike, trace, 1);
    expect((context as unknown as FakeAudioContext).frequencies()).toEqual([220, 440, 880, 1320]);
  });
});
