import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';

const read = (path: string): string => readFileSync(new URL(`../../../${path}`, import.meta.url), 'utf8');
const metaPolicy = (): string => /http-equiv="Content-Security-Policy"\s+content="([^"]+)"/.exec(read('index.html'))![1]!;

describe('the headers a host should send', () => {
  it('public/_headers sends the page’s own policy, with frame-ancestors for embedding, and no X-Frame-Options', () => {
    const headers = read('public/_headers');
    const sent = /Content-Security-Policy: (.+)/.exec(headers)![1]!;
    expect(sent).toBe(`${metaPolicy()}; frame-ancestors *`);
    expect(headers).not.toMatch(/X-Frame-Options/i);
  });

  it('the README gives the same policy', () => {
    expect(read('README.md')).toContain(`Content-Security-Policy: ${metaPolicy()}; frame-ancestors *`);
  });
});
