import { afterEach, describe, expect, it } from 'vitest';
import { defaultDesign } from '../../../src/state/defaults';
import { planFrame } from '../../../src/state/planFrame';
import { createProperties } from '../../../src/ui/properties';
import { frameOf } from './frames';
import { mount, unmount } from './mount';

afterEach(unmount);

describe('Properties: the level-lowered line', () => {
  it('follows the plan of the frame asked for, not the worker, which never lowers a level', () => {
    const mounted = mount((root) => createProperties(root), { ...defaultDesign, level: 12 });
    const note = () => mounted.root.querySelector<HTMLElement>('.capped')!;
    mounted.show(frameOf(mounted.store.getState().design));
    expect(note().hidden).toBe(true);

    // The default closed Pitolli M = 3 design at level 12 is over the 2^18-point cap: the planner lowers it.
    const plan = planFrame(mounted.store.getState(), { pixelsPerUnit: 300 }, null)!;
    expect(plan.capped).toBe(true);
    mounted.store.dispatch({ type: 'frame/requested', id: 1, plan });
    mounted.show(frameOf(plan.design, 1, plan.level));
    expect(note().hidden).toBe(false);
    expect(note().textContent).toContain(String(plan.level));
    expect(plan.level).toBeLessThan(12);
  });
});
