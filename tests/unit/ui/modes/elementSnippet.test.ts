import { describe, expect, it } from 'vitest';
import { initialState } from '../../../../src/state/defaults';
import { readPatch } from '../../../../src/state/embed/designPatch';
import { elementAttributes, elementSnippetFor } from '../../../../src/ui/modes/elementSnippet';

describe('the element snippet (Element, beside Embed)', () => {
  const site = { href: 'https://course.example/sub/ripplet/#family=pitolli&h=0.5' };

  it('loads element.js from the app’s own folder and writes the design as attributes', () => {
    const snippet = elementSnippetFor(site, initialState());
    expect(snippet.split('\n')[0]).toBe('<script type="module" src="https://course.example/sub/ripplet/element.js"></script>');
    expect(snippet).toMatch(/^<ripplet-editor scheme="pitolli" h="0\.5" n="2" m="3" points="[^"]+" closed="true" level="[^"]+"><\/ripplet-editor>$/m);
  });

  it('gives back the same design when its attributes are read as an element reads them', () => {
    const state = initialState();
    const open = { ...state, design: { ...state.design, closed: false, ends: 'interpolate' as const, points: [[0, 0], [1, 2], [2, -1], [3, 0.5], [4, 0]] as const } };
    for (const s of [state, open]) {
      const read = readPatch(initialState(), Object.fromEntries(elementAttributes(s)));
      expect(read.ok && read.design).toEqual(s.design);
    }
  });

  it('escapes what would end an attribute', () => {
    expect(elementSnippetFor({ href: 'https://x.example/a"b/' }, initialState())).toContain('src="https://x.example/a%22b/element.js"');
  });
});
