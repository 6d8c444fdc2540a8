import type { AppState } from '../../state/types';
import { setAttr, setFlag } from '../draw/domWrites';
import { textButton } from '../dom';
import { t } from '../../i18n/catalog';

/** Below this frame size two drawings side by side are too small to drag in: an embed shows one at a time. */
export const TWO_DRAWINGS_MIN = { width: 640, height: 400 } as const;

type EmbedSide = 'left' | 'right';

/**
 * Side by side in a small embed (embed.css, under TWO_DRAWINGS_MIN): one panel at a time, with a Left / Right
 * switch above it. Which panel is shown is this frame's own choice, like a scroll position: not part of the link.
 */
export function createEmbedSides(app: HTMLElement, main: HTMLElement): { render(state: AppState): void } {
  const doc = app.ownerDocument;
  const group = doc.createElement('div');
  group.className = 'embed-sides';
  group.setAttribute('role', 'group');
  group.setAttribute('aria-label', t('modes.panelShown'));
  group.hidden = true;
  main.prepend(group);
  let side: EmbedSide = 'left';
  const choose = (next: EmbedSide): void => {
    side = next;
    draw();
  };
  const buttons = { left: textButton(group, t('modes.left'), 'embed-side', () => choose('left')), right: textButton(group, t('modes.right'), 'embed-side', () => choose('right')) };
  const draw = (): void => {
    setAttr(app, 'data-embed-side', side);
    for (const [name, button] of Object.entries(buttons)) setAttr(button, 'aria-pressed', String(name === side));
  };
  draw();
  return {
    render(state) {
      setFlag(group, 'hidden', !(state.view.embed && state.design.compare !== undefined));
    },
  };
}
