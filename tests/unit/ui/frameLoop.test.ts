import { afterEach, describe, expect, it, vi } from 'vitest';
import { defaultDesign, initialState } from '../../../src/state/defaults';
import { createStore } from '../../../src/state/store';
import { planFrame } from '../../../src/state/planFrame';
import type { AppState } from '../../../src/state/types';
import { createFrameLoop, FIRST_FRAME_MS } from '../../../src/ui/frameLoop';
import type { IdleTime } from '../../../src/ui/idle';
import type { LatencyProbe } from '../../../src/ui/latency';
import { createFramePredictor } from '../../../src/ui/predictedFrame';
import type { View } from '../../../src/ui/view';
import type { ComputeClient, FrameParams } from '../../../src/worker/client';
import { createLocalCompute, type LocalCompute } from '../../../src/worker/localCompute';
import type { FrameResult } from '../../../src/worker/protocol';

const nothing: LatencyProbe = { input() {}, requested() {}, frame() {}, drawn() {} };
const flushMicrotasks = () => new Promise<void>((resolve) => setTimeout(resolve, 0));

afterEach(() => {
  vi.restoreAllMocks();
});

function setup(options: { fits?: boolean; initial?: AppState; panelCost?: number } = {}) {
  // A panel that takes options.panelCost ms to draw, on a clock that moves only when it draws.
  let now = 1000;
  if (options.panelCost !== undefined) vi.spyOn(performance, 'now').mockImplementation(() => now);
  const store = createStore(options.initial ?? initialState());
  const frames: ((time: number) => void)[] = [];
  const idle: ((idle: IdleTime) => void)[] = [];
  const sent: FrameParams[] = [];
  const log: string[] = [];
  let nextId = 1;
  const client: ComputeClient = {
    request: (params) => (sent.push(params), nextId++),
    supersede: () => nextId++,
    recycle() {},
    crash() {},
    dispose() {},
  };
  const real = createLocalCompute();
  const local: LocalCompute = {
    rate: () => null,
    warm: (params) => (log.push('warm'), real.warm(params)),
    compute: (params, id) => (log.push('compute'), real.compute(params, id)),
    learn() {},
    recycle: () => true,
  };
  const drawn: (FrameResult | null)[] = [];
  const view: View = { render: (_, frame) => (log.push('view'), drawn.push(frame)) };
  const panel: View = {
    render: () => {
      log.push('panel');
      now += options.panelCost ?? 0;
    },
  };
  const loop = createFrameLoop({
    store, client, local, views: [view], panels: [panel], view: () => ({ pixelsPerUnit: 300 }), latency: nothing,
    predictor: createFramePredictor(),
    plan: (state, view, rate) => {
      const plan = planFrame(state, view, rate);
      return plan && { ...plan, where: options.fits === false ? 'worker' : 'local' };
    },
    requestAnimationFrame: (callback) => frames.push(callback), whenIdle: (callback) => idle.push(callback),
  });
  const runFrame = (time = 16) => frames.splice(0).forEach((callback) => callback(time));
  const runIdle = (timeRemaining = 50, didTimeout = false) => idle.splice(0).forEach((callback) => callback({ timeRemaining: () => timeRemaining, didTimeout }));
  return { store, sent, log, drawn, frames, runFrame, runIdle, loop };
}

const moveH = (h: number) => ({ type: 'design/setParam', name: 'h', value: h } as const);

describe('createFrameLoop', () => {
  it('computes a small frame in the animation frame that draws it, before the views, with the state asked for', async () => {
    const { store, log, drawn, runFrame, sent } = setup();
    store.dispatch(moveH(0.25));
    await flushMicrotasks();
    expect(log).toEqual([]);
    runFrame();
    expect(log).toEqual(['compute', 'view']);
    expect(sent).toEqual([]);
    const frame = drawn[0]!;
    expect(frame.scheme).toEqual({ ...defaultDesign.scheme, h: 0.25 });
    expect(store.getState().frame.result).toBe(frame);
    expect(store.getState().frame.request?.id).toBe(frame.id);
  });

  it('sends a large frame to the worker right after the dispatch, without waiting for the animation frame', async () => {
    const { store, sent, frames, log } = setup({ fits: false });
    store.dispatch(moveH(0.75));
    expect(sent).toHaveLength(0);
    await flushMicrotasks();
    expect(sent).toHaveLength(1);
    expect(sent[0]!.scheme).toEqual({ ...defaultDesign.scheme, h: 0.75 });
    expect(frames).toHaveLength(1);
    expect(log).toEqual([]);
  });

  it('draws the panels when idle, after the views, and not again for an unchanged state', async () => {
    const { store, log, runFrame, runIdle } = setup();
    store.dispatch(moveH(0.25));
    runFrame();
    expect(log).toEqual(['compute', 'view']);
    runIdle();
    expect(log).toEqual(['compute', 'view', 'panel']);
    runFrame(32);
    runIdle();
    expect(log.filter((entry) => entry === 'panel')).toHaveLength(1);
  });

  it('keeps a panel for an idle period with the time it took to draw last, and draws it anyway once overdue', async () => {
    const { store, log, runFrame, runIdle } = setup({ panelCost: 6 });
    const panels = () => log.filter((entry) => entry === 'panel').length;
    store.dispatch(moveH(0.25));
    runFrame();
    runIdle();
    expect(panels()).toBe(1);
    store.dispatch(moveH(0.3));
    runFrame(32);
    // It took about 6 ms: 3 ms before the next frame is too little, 10 ms is enough.
    runIdle(3);
    expect(panels()).toBe(1);
    runIdle(10);
    expect(panels()).toBe(2);
    store.dispatch(moveH(0.35));
    runFrame(48);
    runIdle(1, true);
    expect(panels()).toBe(3);
  });

  it('asks for nothing when the state needs the frame it has', async () => {
    const { store, log, runFrame } = setup();
    store.dispatch(moveH(0.25));
    runFrame();
    store.dispatch({ type: 'selection/select', index: 1 });
    await flushMicrotasks();
    runFrame(32);
    expect(log.filter((entry) => entry === 'compute')).toHaveLength(1);
    expect(log.filter((entry) => entry === 'view')).toHaveLength(2);
  });

  it('prepare() computes the frame at once, outside an animation frame, and the next frame only draws it', async () => {
    const { store, log, drawn, runFrame, loop, frames } = setup();
    store.dispatch(moveH(0.25));
    await flushMicrotasks();
    loop.prepare();
    expect(log).toEqual(['compute']);
    expect(store.getState().frame.result?.scheme).toEqual({ ...defaultDesign.scheme, h: 0.25 });
    expect(frames).toHaveLength(1);
    runFrame();
    expect(log).toEqual(['compute', 'view']);
    expect(drawn[0]).toBe(store.getState().frame.result);
  });

  it("warm() computes nothing of a frame that is the worker's, and only the scheme's part of a local one", async () => {
    const worker = setup({ fits: false });
    worker.store.dispatch(moveH(0.25));
    await flushMicrotasks();
    expect(worker.loop.warm()).toBe(false);
    expect(worker.log).toEqual([]);
    const { store, log, loop } = setup();
    store.dispatch(moveH(0.25));
    await flushMicrotasks();
    // The mask's properties, then φ: one part per call.
    expect(loop.warm()).toBe(true);
    expect(loop.warm()).toBe(false);
    expect(log).toEqual(['warm', 'warm']);
    expect(store.getState().frame.request).toBeNull();
    loop.prepare();
    expect(log).toEqual(['warm', 'warm', 'compute']);
    expect(store.getState().frame.result?.scheme).toEqual({ ...defaultDesign.scheme, h: 0.25 });
  });

  it("prepare() leaves a frame that is the worker's to the worker", async () => {
    const { store, log, sent, loop } = setup({ fits: false });
    store.dispatch(moveH(0.25));
    await flushMicrotasks();
    expect(sent).toHaveLength(1);
    loop.prepare();
    expect(sent).toHaveLength(1);
    expect(log).toEqual([]);
  });

  it('until every view is drawn, a frame leaves the views after FIRST_FRAME_MS of drawing to the next frame', () => {
    let now = 1000;
    vi.spyOn(performance, 'now').mockImplementation(() => now);
    const store = createStore(initialState());
    const frames: ((time: number) => void)[] = [];
    const log: string[] = [];
    // Each view takes 10 ms to draw.
    const views: View[] = ['editor', 'controls', 'toolbar', 'designer', 'modes'].map((name) => ({ render: () => (log.push(name), (now += 10)) }));
    const client: ComputeClient = { request: () => 1, supersede: () => 1, recycle() {}, crash() {}, dispose() {} };
    const loop = createFrameLoop({
      store, client, local: createLocalCompute(), views, panels: [], view: () => ({ pixelsPerUnit: 300 }), latency: nothing,
      predictor: createFramePredictor(), onFirstDrawn: () => log.push('first drawn'),
    requestAnimationFrame: (callback) => frames.push(callback), whenIdle: () => {},
    });
    const runFrame = (time: number) => frames.splice(0).forEach((callback) => callback(time));
    loop.schedule();
    runFrame(16);
    // 20 ms drawn after the second view: over FIRST_FRAME_MS, the third waits for the next frame, which is asked for.
    expect(FIRST_FRAME_MS).toBeGreaterThanOrEqual(10);
    expect(FIRST_FRAME_MS).toBeLessThan(20);
    expect(log).toEqual(['editor', 'controls']);
    expect(frames).toHaveLength(1);
    // The next frames draw only the views not drawn yet, two at a time, from the same state.
    runFrame(32);
    expect(log).toEqual(['editor', 'controls', 'toolbar', 'designer']);
    expect(frames).toHaveLength(1);
    runFrame(48);
    expect(log).toEqual(['editor', 'controls', 'toolbar', 'designer', 'modes', 'first drawn']);
    expect(frames).toHaveLength(0);
    // Once every view has been drawn, a frame draws them all in order, however long it takes, and is told of once only.
    store.dispatch(moveH(0.25));
    runFrame(64);
    expect(log.slice(6)).toEqual(['editor', 'controls', 'toolbar', 'designer', 'modes']);
  });
});

describe('createFrameLoop with views that may wait a frame', () => {
  /** Editor, φ and mask views that take `costs` ms to draw, on a clock that moves only when one draws. */
  function timed(costs: { editor: number; phi: number; mask: number }, touching: 'mask' | null = null) {
    let now = 1000;
    vi.spyOn(performance, 'now').mockImplementation(() => now);
    const store = createStore(initialState());
    const frames: ((time: number) => void)[] = [];
    const log: string[] = [];
    const drawTimes: number[] = [];
    const view = (name: keyof typeof costs): View => ({ render: () => (log.push(name), (now += costs[name])) });
    const [editor, phi, mask, after] = [view('editor'), view('phi'), view('mask'), { render: () => log.push('after') }];
    const client: ComputeClient = { request: () => 1, supersede: () => 1, recycle() {}, crash() {}, dispose() {} };
    const local: LocalCompute = { rate: () => null, warm: () => false, compute: createLocalCompute().compute, learn() {}, recycle: () => true };
    const loop = createFrameLoop({
      store, client, local, views: [editor, phi, mask, after], deferrable: [phi, mask], touched: () => (touching === 'mask' ? mask : null),
      panels: [], view: () => ({ pixelsPerUnit: 300 }), onDrawn: (ms) => drawTimes.push(ms),
      latency: nothing, predictor: createFramePredictor(), requestAnimationFrame: (callback) => frames.push(callback), whenIdle: () => {},
    });
    const runFrame = async (time: number) => {
      frames.splice(0).forEach((callback) => callback(time));
      // The frame for the views that wait is asked for after the frame's microtasks.
      await flushMicrotasks();
    };
    return { store, log, frames, runFrame, loop, drawTimes };
  }

  it('on a fast machine draws every view in the frame after each input', async () => {
    const { store, log, frames, runFrame, loop } = timed({ editor: 1, phi: 1.5, mask: 1 });
    loop.schedule();
    await runFrame(16);
    for (const [i, h] of [0.25, 0.3, 0.35].entries()) {
      log.length = 0;
      store.dispatch(moveH(h));
      await runFrame(32 + 16 * i);
      expect(log).toEqual(['editor', 'phi', 'mask', 'after']);
      expect(frames).toHaveLength(0);
    }
  });

  it('on a slow one draws the editor first and φ and the mask in the very next frame, then the views after them again', async () => {
    const { store, log, frames, runFrame, loop } = timed({ editor: 6, phi: 4, mask: 3 });
    loop.schedule();
    await runFrame(16);
    // The first drawing times every view: 6 + 4 > FRAME_DRAW_MS.
    log.length = 0;
    store.dispatch(moveH(0.25));
    await runFrame(32);
    expect(log).toEqual(['editor', 'after']);
    expect(frames).toHaveLength(1);
    log.length = 0;
    await runFrame(48);
    expect(log).toEqual(['phi', 'mask', 'after']);
    expect(frames).toHaveLength(0);
  });

  it("reports an input's drawing time as that of its frame and of the next one that drew the views that waited", async () => {
    const { store, runFrame, loop, drawTimes } = timed({ editor: 6, phi: 4, mask: 3 });
    loop.schedule();
    await runFrame(16);
    store.dispatch(moveH(0.25));
    await runFrame(32);
    await runFrame(48);
    store.dispatch(moveH(0.3));
    await runFrame(64);
    expect(drawTimes.slice(1)).toEqual([6, 6 + 4 + 3, 6]);
  });

  it('under inputs in every frame, a view that waited one frame is drawn in the next whatever it costs', async () => {
    const { store, log, runFrame, loop } = timed({ editor: 6, phi: 4, mask: 3 });
    loop.schedule();
    await runFrame(16);
    store.dispatch(moveH(0.25));
    await runFrame(32);
    log.length = 0;
    store.dispatch(moveH(0.3));
    await runFrame(48);
    expect(log).toEqual(['editor', 'phi', 'mask', 'after']);
  });

  it('draws the chart the input came from in its frame, however full: a mask bar dragged follows the pointer', async () => {
    const { store, log, runFrame, loop } = timed({ editor: 6, phi: 4, mask: 3 }, 'mask');
    loop.schedule();
    await runFrame(16);
    log.length = 0;
    store.dispatch(moveH(0.25));
    await runFrame(32);
    expect(log).toEqual(['editor', 'mask', 'after']);
    log.length = 0;
    await runFrame(48);
    expect(log).toEqual(['phi', 'mask', 'after']);
  });
});
