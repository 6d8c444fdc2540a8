import { afterEach, describe, expect, it } from 'vitest';
import { useCatalog } from '../../../src/i18n/catalog';
import it_ from '../../../src/i18n/it/index';
import { computeFrame } from '../../../src/worker/compute';
import { endsFallbackMessage } from '../../../src/worker/endsFallback';
import type { FrameRequest } from '../../../src/worker/protocol';
import { frameWarning } from '../../../src/state/frame';
import { frame, requestOf } from './computeFixtures';

describe('the interpolated ends’ fallback', () => {
  afterEach(() => useCatalog('en', {}));

  it('is warned of in Italian, with its reason said in Italian too', () => {
    const request: FrameRequest = { ...requestOf({ scheme: { family: 'pitolli', h: 0, N: 2, M: 2 }, closed: false, level: 3, levels: 0, extra: 2, coordinates: Array.from({ length: 32 }, (_, i) => i % 7) }), ends: 'interpolate' };
    const result = frame(computeFrame(request));
    expect(result.endsFallback).toMatch(/\S/);
    useCatalog('it', it_);
    const warning = frameWarning(result)!;
    expect(warning).toMatch(/^Gli estremi interpolati non sono disponibili qui \(.+\); si disegnano estremi liberi\.$/);
    // The reason inside is one of the catalog's Italian reasons, not the core's English.
    expect(warning).not.toContain(result.endsFallback!);
    expect(warning).not.toMatch(/\b(the|mask|must|needs)\b/);
  });

  it('knows the core’s refusals by their kind', () => {
    expect(endsFallbackMessage('mask: φ is the box, whose curve is piecewise constant and cannot run through both end points; use free ends')).toEqual({ key: 'errors.ends.box' });
    expect(endsFallbackMessage('points: an open curve with this mask needs at least 5 control points, got 3')).toEqual({ key: 'errors.ends.tooFew', params: { min: '5', n: '3' } });
    expect(endsFallbackMessage('mask end coefficients a_0 and a_K must be nonzero for the B-basis: otherwise a start function vanishes on [α, β]')).toEqual({ key: 'errors.ends.endCoefficients' });
    expect(endsFallbackMessage('something new')).toEqual({ key: 'errors.ends.other' });
    useCatalog('it', it_);
    expect(frameWarning({ warning: 'English', warningMessage: { key: 'errors.ends.fallback', params: { why: { key: 'errors.ends.tooFew', params: { min: '5', n: '3' } } } } })).toBe(
      'Gli estremi interpolati non sono disponibili qui (una curva aperta con questa maschera richiede almeno 5 punti di controllo, ne ha 3); si disegnano estremi liberi.',
    );
  });
});
