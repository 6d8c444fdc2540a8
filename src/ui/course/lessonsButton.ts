import { t } from '../../i18n/catalog';
import { textButton } from '../dom';

/** The toolbar's Lessons group: one button that opens the list of lessons; under More on a narrow screen. */
export function createLessonsButton(toolbar: HTMLElement, open: () => void): HTMLButtonElement {
  const group = toolbar.ownerDocument.createElement('div');
  group.className = 'toolbar-group';
  group.dataset.fold = 'narrow';
  group.setAttribute('role', 'group');
  group.setAttribute('aria-label', t('course.button'));
  toolbar.append(group);
  const button = textButton(group, t('course.button'), 'lessons-button', () => open());
  button.title = t('course.button.title');
  button.setAttribute('aria-haspopup', 'dialog');
  return button;
}
