/*
 * The controls attribute of <ripplet-editor>: which of the editor's controls it shows, as words separated by
 * spaces or commas. A parameter's name shows its slider (h, n, m, l; n is N), scheme the Scheme selector,
 * coefficients a custom mask's box, curve the Level, Closed and Ends, levels "Show level polygons", fit "Fit view";
 * "none" shows none. Without the attribute, all of them. The filter is a style sheet of whitelisted selectors.
 */

const PARAMS = ['h', 'N', 'M', 'm', 'l'] as const;
const WORDS = ['scheme', 'coefficients', 'curve', 'levels', 'fit'] as const;
type Word = (typeof WORDS)[number];

export interface ControlsChoice {
  readonly words: ReadonlySet<Word>;
  /** Parameter names in lower case: n shows N, m shows M or GPP's m. */
  readonly params: ReadonlySet<string>;
}

const ALL: ControlsChoice = { words: new Set(WORDS), params: new Set(PARAMS.map((name) => name.toLowerCase())) };

/** The controls named by the attribute's value (null: the attribute is absent, so all); unknown words are left out. */
export function readControls(value: string | null): ControlsChoice {
  if (value === null) return ALL;
  const names = value.toLowerCase().split(/[\s,]+/).filter((name) => name !== '');
  return {
    words: new Set(WORDS.filter((word) => names.includes(word))),
    params: new Set(PARAMS.map((name) => name.toLowerCase()).filter((name) => names.includes(name))),
  };
}

/** Whether the choice shows anything at all: without, the controls panel is hidden. */
export const showsAny = (choice: ControlsChoice): boolean => choice.words.size > 0 || choice.params.size > 0;

/** The rules that hide what the choice leaves out (controls/controls.ts builds the groups and their order). */
export function controlsCss(choice: ControlsChoice): string {
  const hidden: string[] = [];
  const hide = (word: Word, selector: string): void => {
    if (!choice.words.has(word)) hidden.push(selector);
  };
  hide('scheme', '.control-group[data-group="subdivision"] > .field');
  hide('coefficients', '.custom-mask');
  hide('curve', '.control-group[data-group="curve"]');
  hide('levels', '.control-group[data-group="display"] > .check:nth-child(2)');
  hide('fit', '.fit-view');
  for (const name of PARAMS) if (!choice.params.has(name.toLowerCase())) hidden.push(`.param[data-param="${name}"]`);
  // The hover readout's speed belongs to the full app's Details column, which an element does not have.
  hidden.push('.control-group[data-group="display"] > .check:nth-child(3)');
  if (!choice.words.has('levels') && !choice.words.has('fit')) hidden.push('.control-group[data-group="display"]');
  if (!choice.words.has('scheme') && !choice.words.has('coefficients') && choice.params.size === 0) hidden.push('.control-group[data-group="subdivision"]');
  return `${hidden.join(',\n')} { display: none !important; }\n`;
}
