import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { endsFromOption, endsOptions, LEVEL_OPTIONS, levelFromOption, optionForLevel } from '../../../../src/ui/controls/options';
import { mayReplaceNumberText, sliderValue, SLIDER_KEYS } from '../../../../src/ui/controls/fieldSync';
import { noteText } from '../../../../src/ui/controls/paramSliders';

describe('the Level selector', () => {
  it('offers auto and then the levels 0 to 10', () => {
    expect(LEVEL_OPTIONS).toEqual(['auto', '0', '1', '2', '3', '4', '5', '6', '7', '8', '9', '10']);
  });

  it('levelFromOption reads every offered option and optionForLevel writes it back', () => {
    for (const option of LEVEL_OPTIONS) {
      const level = levelFromOption(option);
      expect(level).not.toBeNull();
      expect(optionForLevel(level!)).toBe(option);
    }
    expect(levelFromOption('auto')).toBe('auto');
    expect(levelFromOption('7')).toBe(7);
  });

  it('levelFromOption rejects values the selector does not offer', () => {
    for (const bad of ['', '11', '-1', '2.5', '1e1', ' 3', 'Auto', 'NaN']) expect(levelFromOption(bad)).toBeNull();
  });

  it('optionForLevel shows a level above 10 as 10 and never an option that does not exist', () => {
    expect(optionForLevel(12)).toBe('10');
    fc.assert(fc.property(fc.integer({ min: -5, max: 50 }), (level) => {
      expect(LEVEL_OPTIONS).toContain(optionForLevel(level));
    }));
  });
});

describe('the Ends selector', () => {
  it('offers free and interpolate, and reads nothing else', () => {
    expect(endsOptions().map((o) => o.value)).toEqual(['free', 'interpolate']);
    expect(endsFromOption('free')).toBe('free');
    expect(endsFromOption('interpolate')).toBe('interpolate');
    expect(endsFromOption('clamped')).toBeNull();
  });
});

describe('number box synchronisation', () => {
  it('an untouched number box always shows the state’s value', () => {
    expect(mayReplaceNumberText({ dirty: false, shown: 1 }, 2, true)).toBe(true);
    expect(mayReplaceNumberText({ dirty: false, shown: 1 }, 1, false)).toBe(true);
  });

  it('typed text is kept while the box has focus, even when the state changes', () => {
    expect(mayReplaceNumberText({ dirty: true, shown: 1 }, 2, true)).toBe(false);
  });

  it('typed text (an invalid entry and its message) is kept after blur until the state’s value changes', () => {
    expect(mayReplaceNumberText({ dirty: true, shown: 1 }, 1, false)).toBe(false);
    expect(mayReplaceNumberText({ dirty: true, shown: 1 }, 0.5, false)).toBe(true);
  });
});

describe('slider values', () => {
  it('sliderValue rounds whole-number parameters and keeps real ones', () => {
    expect(sliderValue('3', true)).toBe(3);
    expect(sliderValue('2.9999999', true)).toBe(3);
    expect(sliderValue('0.37', false)).toBe(0.37);
  });

  it('sliderValue rejects empty and non-numeric text', () => {
    expect(sliderValue('', false)).toBeNull();
    expect(sliderValue('abc', false)).toBeNull();
    expect(sliderValue('Infinity', false)).toBeNull();
  });

  it('the arrow, page, Home and End keys start a slider gesture; Tab does not', () => {
    expect(SLIDER_KEYS.has('ArrowRight')).toBe(true);
    expect(SLIDER_KEYS.has('PageDown')).toBe(true);
    expect(SLIDER_KEYS.has('Home')).toBe(true);
    expect(SLIDER_KEYS.has('Tab')).toBe(false);
  });
});

describe('slider notes', () => {
  it('noteText uses the spec’s note, else the whole-number or real range', () => {
    const base = { step: 1, integer: true } as const;
    expect(noteText({ ...base, name: 'M', min: 2, max: 3, note: 'M = 2 or 3 only' })).toBe('M = 2 or 3 only');
    expect(noteText({ ...base, name: 'N', min: 0, max: 12 })).toBe('whole number, 0 to 12');
    expect(noteText({ name: 'l', min: -2, max: 6, step: 0.1, integer: false })).toBe('−2 to 6');
  });
});
