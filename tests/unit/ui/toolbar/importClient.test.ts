import { describe, expect, it } from 'vitest';
import { defaultDesign } from '../../../../src/state/defaults';
import { createImportClient, type ImportProgress } from '../../../../src/ui/toolbar/importClient';
import type { ImportRequest, ImportResponse } from '../../../../src/ui/toolbar/importProtocol';

/** A stand-in worker: it keeps the requests, and the test answers them. */
function fakeWorker() {
  const requests: ImportRequest[] = [];
  const worker = {
    onmessage: null as ((event: MessageEvent<ImportResponse>) => void) | null,
    onerror: null as ((event: { preventDefault(): void }) => void) | null,
    postMessage: (request: ImportRequest) => void requests.push(request),
    terminate: () => {},
  };
  const reply = (response: ImportResponse) => worker.onmessage?.({ data: response } as MessageEvent<ImportResponse>);
  return { worker, requests, reply };
}

const file = (text: string, name = 'a.json') => new File([text], name, { type: 'application/json' });

describe('createImportClient', () => {
  it('passes progress on and resolves with the worker’s result', async () => {
    const fake = fakeWorker();
    const client = createImportClient(() => fake.worker as unknown as Worker);
    const steps: ImportProgress[] = [];
    const read = client.read(file('{}'), (step) => steps.push(step));
    const { id } = fake.requests[0]!;
    fake.reply({ id, type: 'progress', phase: 'reading', loaded: 1, total: 2 });
    fake.reply({ id, type: 'progress', phase: 'checking' });
    fake.reply({ id, type: 'done', result: { ok: true, design: defaultDesign } });
    expect(await read).toEqual({ ok: true, design: defaultDesign });
    expect(steps.map((s) => s.phase)).toEqual(['reading', 'checking']);
  });

  it('lets the newest file win: an older file’s late replies are dropped', async () => {
    const fake = fakeWorker();
    const client = createImportClient(() => fake.worker as unknown as Worker);
    const first = client.read(file('{}'), () => {});
    const second = client.read(file('{}'), () => {});
    const [old, young] = fake.requests;
    expect(await first).toEqual({ ok: false, error: 'a newer file was chosen' });
    fake.reply({ id: old!.id, type: 'done', result: { ok: true, design: defaultDesign } });
    fake.reply({ id: young!.id, type: 'done', result: { ok: false, error: 'format is missing' } });
    expect(await second).toEqual({ ok: false, error: 'format is missing' });
  });

  it('reads the file on the page when no worker can start', async () => {
    const client = createImportClient(() => {
      throw new Error('no workers here');
    });
    expect(await client.read(file('[1]'), () => {})).toEqual({ ok: false, error: 'the file must hold a JSON object' });
  });

  it('answers a waiting import when the worker fails, and starts a new worker next time', async () => {
    const fakes = [fakeWorker(), fakeWorker()];
    let spawned = 0;
    const client = createImportClient(() => fakes[spawned++]!.worker as unknown as Worker);
    const read = client.read(file('{}'), () => {});
    fakes[0]!.worker.onerror?.({ preventDefault() {} });
    expect(await read).toEqual({ ok: false, error: 'the import worker failed; try again' });
    void client.read(file('{}'), () => {});
    expect(spawned).toBe(2);
    expect(fakes[1]!.requests).toHaveLength(1);
  });
});
