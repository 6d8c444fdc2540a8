import { test } from '@playwright/test';

/**
 * A port for a server a spec starts itself, beside the app's: `RIPPLET_PORT + slot` for the first worker, ten
 * further on for each next one, so that two workers running host pages or offline servers never share a port.
 */
export function extraPort(baseURL: string, slot: number): number {
  return Number(new URL(baseURL).port) + slot + 10 * test.info().parallelIndex;
}
