import { afterEach, describe, expect, it } from 'vitest';
import { createLatencyProbe, type LatencyDetail } from '../../../src/ui/latency';

function setup() {
  let clock = 0;
  const queue: ((time: number) => void)[] = [];
  const probe = createLatencyProbe(() => clock, (callback) => queue.push(callback));
  /** One animation frame at `time`: the probe's callbacks, then (optionally) the app's draw. */
  const frame = (time: number, draw?: () => void) => {
    clock = time;
    const callbacks = queue.splice(0);
    if (draw) {
      probe.frame(time);
      draw();
    }
    callbacks.forEach((callback) => callback(time));
  };
  const measures = () => performance.getEntriesByName('ripplet:input-to-paint') as PerformanceMeasure[];
  return { probe, frame, measures, setClock: (t: number) => (clock = t) };
}

afterEach(() => performance.clearMeasures('ripplet:input-to-paint'));

describe('createLatencyProbe', () => {
  it('ends at the next animation frame after the draw, with 0 frames waited for an input drawn in the first frame', () => {
    const { probe, frame, measures } = setup();
    probe.input(5);
    probe.requested(1);
    frame(16, () => probe.drawn(1));
    expect(measures()).toHaveLength(0);
    frame(33);
    expect(measures().map((m) => [m.startTime, m.duration, (m.detail as LatencyDetail).framesWaited])).toEqual([[5, 28, 0]]);
  });

  it('counts the frames an input waits for its result, also those in which the app draws nothing', () => {
    const { probe, frame, measures } = setup();
    probe.input(5);
    probe.requested(1);
    frame(16);
    frame(33, () => probe.drawn(null));
    frame(50, () => probe.drawn(1));
    frame(66);
    expect(measures().map((m) => (m.detail as LatencyDetail).framesWaited)).toEqual([2]);
  });

  it('covers only the inputs whose request has been drawn', () => {
    const { probe, frame, measures } = setup();
    probe.input(1);
    probe.requested(1);
    probe.input(2);
    probe.requested(2);
    frame(16, () => probe.drawn(1));
    frame(33, () => probe.drawn(2));
    frame(50);
    expect(measures().map((m) => [m.startTime, (m.detail as LatencyDetail).framesWaited])).toEqual([[1, 0], [2, 1]]);
  });
});
