import { customScheme, isCustom, type CustomScheme } from '../../schemes/index';
import { defaultDesign } from '../../state/defaults';
import { customMaskError, formatCoefficients, parseCoefficients } from '../../state/custom/coefficients';
import { customFrom, CUSTOM_PRESETS } from '../../state/custom/presets';
import type { Scheme } from '../../state/types';
import { block, labelledSelect, uniqueId } from '../dom';
import { schemeName, schemeParamsText } from '../format/scheme';
import type { Dispatch, View } from '../view';
import { setFlag } from '../draw/domWrites';
import { t } from '../../i18n/catalog';

type Custom = CustomScheme;

const FAMILY_PRESET = 'family';

/**
 * The custom mask's own controls, shown while the scheme is a custom mask: the coefficients as text (fractions
 * such as 9/16 and constant expressions such as (1+sqrt(3))/4), a Presets menu (the 4-point scheme, a ternary
 * interpolatory scheme, Daubechies' D4 scaled to the sum rule, and the last family's mask as a starting point).
 * The bars of the mask chart can be dragged too (maskBarDrag.ts). A text that is not a mask keeps its message beside it,
 * the phase sums included, and changes nothing; Enter or leaving the box applies a good one.
 */
export function createCustomMaskEditor(parent: HTMLElement, dispatch: Dispatch): View {
  const doc = parent.ownerDocument;
  const root = block(parent, 'custom-mask');
  const field = block(root, 'field custom-coefficients');
  const input = doc.createElement('textarea');
  input.id = uniqueId('coefficients');
  input.rows = 2;
  input.spellcheck = false;
  input.autocomplete = 'off';
  const label = doc.createElement('label');
  label.htmlFor = input.id;
  label.textContent = t('controls.coefficients');
  const hint = block(field, 'field-hint', 'p');
  hint.id = uniqueId('coefficients-hint');
  hint.textContent = t('controls.coefficients.hint');
  const message = block(field, 'field-error', 'p');
  message.id = uniqueId('coefficients-error');
  message.setAttribute('role', 'alert');
  input.setAttribute('aria-describedby', `${hint.id} ${message.id}`);
  field.prepend(label, input);

  const presetOptions = [
    { value: '', label: t('controls.presets.choose') },
    ...CUSTOM_PRESETS.map((preset) => ({ value: preset.id, label: t(`change.preset.${preset.id}`) })),
    { value: FAMILY_PRESET, label: t('controls.presets.family') },
  ];
  const presets = labelledSelect(root, t('controls.presets'), presetOptions);
  const familyOption = presets.querySelector<HTMLOptionElement>(`option[value="${FAMILY_PRESET}"]`)!;

  let lastFamily: Scheme = defaultDesign.scheme;
  let current: Custom | null = null;
  let shown = '';
  let dirty = false;

  const showError = (text: string) => {
    message.textContent = text;
    input.setAttribute('aria-invalid', text === '' ? 'false' : 'true');
  };

  const apply = (event: Event) => {
    if (current === null) return;
    const read = parseCoefficients(input.value);
    if (!read.ok) return showError(read.error);
    const error = customMaskError(read.value, current.M);
    if (error !== null) return showError(error);
    showError('');
    dirty = false;
    dispatch({ type: 'design/setScheme', scheme: customScheme(current.M, read.value) }, event);
  };
  input.addEventListener('input', () => {
    dirty = true;
  });
  input.addEventListener('change', apply);
  input.addEventListener('keydown', (event) => {
    if (event.key !== 'Enter' || event.shiftKey) return;
    event.preventDefault();
    apply(event);
  });
  presets.addEventListener('change', (event) => {
    const id = presets.value;
    presets.value = '';
    const scheme = id === FAMILY_PRESET ? customFrom(lastFamily) : CUSTOM_PRESETS.find((preset) => preset.id === id)?.scheme;
    if (scheme === undefined) return;
    dirty = false;
    showError('');
    dispatch({ type: 'design/setScheme', scheme }, event);
  });

  return {
    render(state) {
      const { scheme } = state.design;
      if (!isCustom(scheme)) {
        lastFamily = scheme;
        current = null;
        setFlag(root, 'hidden', true);
        return;
      }
      setFlag(root, 'hidden', false);
      current = scheme;
      familyOption.textContent = t('controls.presets.from', { scheme: schemeName(lastFamily), params: schemeParamsText(lastFamily) });
      const text = formatCoefficients(scheme.a);
      // A half-typed or refused text stays while its box has focus; the state's mask shows otherwise.
      if (text !== shown && (!dirty || doc.activeElement !== input)) {
        if (input.value !== text) input.value = text;
        dirty = false;
        showError('');
      }
      shown = text;
    },
  };
}
