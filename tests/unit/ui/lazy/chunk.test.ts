import { describe, expect, it } from 'vitest';
import { initialState } from '../../../../src/state/defaults';
import type { AppState } from '../../../../src/state/types';
import { createChunk, preload } from '../../../../src/ui/lazy/chunk';
import { lazyView } from '../../../../src/ui/lazy/lazyView';
import { loadErrorText } from '../../../../src/ui/lazy/loadError';
import { withChunk } from '../../../../src/ui/lazy/withChunk';
import type { View } from '../../../../src/ui/view';

const settle = () => new Promise<void>((resolve) => setTimeout(resolve, 0));

/** An import() whose answer the test gives: resolve or reject each call in turn. */
function fakeImport<M>() {
  const calls: { resolve: (m: M) => void; reject: (e: unknown) => void }[] = [];
  const importer = () => new Promise<M>((resolve, reject) => calls.push({ resolve, reject }));
  return { importer, calls };
}

describe('createChunk', () => {
  it('imports once however often it is asked, and keeps the module for synchronous use', async () => {
    const fake = fakeImport<{ name: string }>();
    const chunk = createChunk(fake.importer);
    expect(chunk.loaded()).toBeNull();
    const first = chunk.load();
    const second = chunk.load();
    expect(fake.calls).toHaveLength(1);
    fake.calls[0]!.resolve({ name: 'x' });
    expect(await first).toEqual({ name: 'x' });
    expect(await second).toBe(await first);
    expect(chunk.loaded()).toEqual({ name: 'x' });
    await chunk.load();
    expect(fake.calls).toHaveLength(1);
  });

  it('gives the module to whenLoaded callbacks in the order they were registered, at once once loaded', async () => {
    const fake = fakeImport<number>();
    const chunk = createChunk(fake.importer);
    const seen: string[] = [];
    chunk.whenLoaded((m) => seen.push(`a${m}`));
    chunk.whenLoaded((m) => seen.push(`b${m}`));
    const loading = chunk.load();
    expect(seen).toEqual([]);
    fake.calls[0]!.resolve(7);
    await loading;
    expect(seen).toEqual(['a7', 'b7']);
    chunk.whenLoaded((m) => seen.push(`c${m}`));
    expect(seen).toEqual(['a7', 'b7', 'c7']);
  });

  it('tries the import again after a failure', async () => {
    const fake = fakeImport<number>();
    const chunk = createChunk(fake.importer);
    const failed = chunk.load();
    fake.calls[0]!.reject(new Error('offline'));
    await expect(failed).rejects.toThrow('offline');
    expect(chunk.loaded()).toBeNull();
    const again = chunk.load();
    expect(fake.calls).toHaveLength(2);
    fake.calls[1]!.resolve(3);
    expect(await again).toBe(3);
  });

  it('preload loads the chunks one after another and never rejects', async () => {
    const a = fakeImport<number>();
    const b = fakeImport<number>();
    const done = preload([createChunk(a.importer), createChunk(b.importer)]);
    await settle();
    expect([a.calls.length, b.calls.length]).toEqual([1, 0]);
    a.calls[0]!.reject(new Error('gone'));
    await settle();
    expect(b.calls).toHaveLength(1);
    b.calls[0]!.resolve(1);
    await expect(done).resolves.toBeUndefined();
  });
});

describe('lazyView', () => {
  function setup(needed?: (state: AppState) => boolean) {
    const fake = fakeImport<{ make: () => View }>();
    const chunk = createChunk(fake.importer);
    const drawn: AppState[] = [];
    const notices: string[] = [];
    const idle: (() => void)[] = [];
    const runIdle = () => idle.splice(0).forEach((run) => run());
    const view = lazyView({
      chunk,
      what: 'The Figures panel',
      needed,
      whenIdle: (build) => idle.push(build),
      notify: (text) => notices.push(text),
      build: (module) => module.make(),
    });
    const module = { make: (): View => ({ render: (state) => drawn.push(state) }) };
    return { fake, chunk, view, drawn, notices, module, runIdle };
  }

  it('asks for its chunk on its first render, and draws the newest state it was given in the idle period after the chunk arrives', async () => {
    const { fake, view, drawn, module, runIdle } = setup();
    const [a, b] = [initialState(), initialState()];
    view.render(a, null);
    view.render(b, null);
    expect(fake.calls).toHaveLength(1);
    expect(drawn).toEqual([]);
    fake.calls[0]!.resolve(module);
    await settle();
    // Built in a task of its own, not in the one that brought the chunk.
    expect(drawn).toEqual([]);
    runIdle();
    expect(drawn).toEqual([b]);
    view.render(a, null);
    expect(drawn).toEqual([b, a]);
  });

  it('waits for the chunk while the state does not need it, and is built as soon as the chunk is loaded by anyone', async () => {
    const { fake, chunk, view, drawn, module, runIdle } = setup((state) => state.design.compare !== undefined);
    const state = initialState();
    view.render(state, null);
    expect(fake.calls).toHaveLength(0);
    const loading = chunk.load();
    fake.calls[0]!.resolve(module);
    await loading;
    runIdle();
    expect(drawn).toEqual([state]);
  });

  it('is built in the task that brings the chunk when the page waits for it (atOnce)', async () => {
    const fake = fakeImport<{ make: () => View }>();
    const drawn: AppState[] = [];
    const view = lazyView({ chunk: createChunk(fake.importer), what: 'Side by side', atOnce: true, whenIdle: () => {}, build: (module) => module.make() });
    const state = initialState();
    view.render(state, null);
    fake.calls[0]!.resolve({ make: (): View => ({ render: (s) => drawn.push(s) }) });
    await settle();
    expect(drawn).toEqual([state]);
  });

  it('is built by a render that comes after the chunk, before its idle period, and drawn once', async () => {
    const { fake, view, drawn, module, runIdle } = setup();
    view.render(initialState(), null);
    fake.calls[0]!.resolve(module);
    await settle();
    const state = initialState();
    view.render(state, null);
    expect(drawn).toEqual([state]);
    runIdle();
    expect(drawn).toEqual([state]);
  });

  it('tells a failed load once, with what could not be loaded and why, not again in every frame', async () => {
    const { fake, view, notices } = setup();
    view.render(initialState(), null);
    fake.calls[0]!.reject(new Error('Failed to fetch dynamically imported module'));
    await settle();
    view.render(initialState(), null);
    view.render(initialState(), null);
    await settle();
    expect(fake.calls).toHaveLength(1);
    expect(notices).toEqual([loadErrorText('The Figures panel', new Error('Failed to fetch dynamically imported module'))]);
    expect(notices[0]).toBe('The Figures panel could not be loaded (Failed to fetch dynamically imported module). Check the connection and reload the page.');
  });

  it('asks again after a failure when the state needs it anew', async () => {
    let need = true;
    const { fake, view, notices, drawn, module, runIdle } = setup(() => need);
    view.render(initialState(), null);
    fake.calls[0]!.reject(new Error('offline'));
    await settle();
    need = false;
    view.render(initialState(), null);
    need = true;
    const state = initialState();
    view.render(state, null);
    expect(fake.calls).toHaveLength(2);
    fake.calls[1]!.resolve(module);
    await settle();
    runIdle();
    expect(notices).toHaveLength(1);
    expect(drawn).toEqual([state]);
  });
});

describe('withChunk', () => {
  it('runs at once, in the same task, when the chunk has loaded', async () => {
    const chunk = createChunk(() => Promise.resolve(5));
    await chunk.load();
    let got: number | null = null;
    withChunk(chunk, 'The SVG export', () => {}, (m) => (got = m));
    expect(got).toBe(5);
  });

  it('runs once the chunk arrives, or says what could not be done', async () => {
    const ok = fakeImport<number>();
    const got: number[] = [];
    withChunk(createChunk(ok.importer), 'The SVG export', () => {}, (m) => got.push(m));
    expect(got).toEqual([]);
    ok.calls[0]!.resolve(2);
    await settle();
    expect(got).toEqual([2]);

    const bad = fakeImport<number>();
    const failures: string[] = [];
    withChunk(createChunk(bad.importer), 'The SVG export', (text) => failures.push(text), () => got.push(-1));
    bad.calls[0]!.reject(new Error('offline'));
    await settle();
    expect(got).toEqual([2]);
    expect(failures).toEqual(['The SVG export could not be loaded (offline). Check the connection and reload the page.']);
  });
});
