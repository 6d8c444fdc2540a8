/** The middle value of a non-empty list (the mean of the two middle ones for an even count). */
export function median(values: readonly number[]): number {
  if (values.length === 0) throw new RangeError('values must not be empty.');
  const sorted = [...values].sort((a, b) => a - b);
  const mid = sorted.length >> 1;
  return sorted.length % 2 === 1 ? sorted[mid]! : (sorted[mid - 1]! + sorted[mid]!) / 2;
}

/** The value below which a fraction q ∈ [0, 1] of the samples lie (nearest rank). */
export function quantile(values: readonly number[], q: number): number {
  if (values.length === 0) return Number.NaN;
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.min(sorted.length - 1, Math.max(0, Math.ceil(q * sorted.length) - 1))]!;
}

/** A sink the optimiser cannot prove unused, so that benchmarked calls are not removed. */
export let blackhole = 0;

/** This process's CPU time in milliseconds: unlike the clock, it does not count the time other processes run. */
export function cpuMs(): number {
  const { user, system } = process.cpuUsage();
  return (user + system) / 1000;
}

/**
 * Median milliseconds of CPU time per call of each task, over `rounds` rounds; within a round the tasks
 * run alternately (each repeated to last at least `minMs`), so a ratio compares like with like. CPU time,
 * not the clock, so that other work on a shared machine slows neither side.
 */
export function timeTogether(tasks: readonly (() => number)[], rounds = 15, minMs = 40): number[] {
  for (const task of tasks) for (let i = 0; i < 3; i++) blackhole += task();
  const samples: number[][] = tasks.map(() => []);
  for (let round = 0; round < rounds; round++) {
    tasks.forEach((task, t) => {
      let calls = 0;
      const start = cpuMs();
      let elapsed: number;
      do {
        blackhole += task();
        calls++;
        elapsed = cpuMs() - start;
      } while (elapsed < minMs);
      samples[t]!.push(elapsed / calls);
    });
  }
  return samples.map(median);
}
