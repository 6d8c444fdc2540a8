import { embedState } from '../../state/embed/protocol';
import { stateLink } from '../../state/link/link';
import { createChangeFeed } from '../embed/changeFeed';
import type { RippletEditorElement, RippletState } from './api';
import { controlsCss, readControls, showsAny } from './controlsFilter';
import { createElementApp, type ElementApp } from './elementApp';
import { elementSheets, replaceOwnSheet } from './elementSheets';

/** The attributes that are the design's: each change is applied as a partial design (state/embed/designPatch.ts). */
const DESIGN_ATTRIBUTES = ['scheme', 'h', 'n', 'm', 'l', 'a', 'points', 'closed', 'ends', 'level', 'figure'] as const;

const numberOr = (value: unknown): number | undefined => (typeof value === 'number' ? value : undefined);

/**
 * <ripplet-editor scheme="pitolli" h="0.5" n="2" m="3" points="0,0;1,0;1,1" controls="h">: a live editor in a
 * page, no iframe. Its attributes are read as a link's keys are, and each batch of attribute changes is one undo
 * step; its properties read the live design, and a change event carries it (docs/embed.md).
 */
export class RippletEditor extends HTMLElement implements RippletEditorElement {
  static readonly observedAttributes = [...DESIGN_ATTRIBUTES, 'controls', 'readonly'];

  #app: ElementApp | null = null;
  #sheets: CSSStyleSheet[] = [];
  #pending = new Map<string, string>();
  #flush = false;

  constructor() {
    super();
    // Built once the parser has given the attributes, or at the first property read, whichever comes first.
    queueMicrotask(() => this.#ensure());
  }

  connectedCallback(): void {
    this.#ensure();
  }

  #ensure(): ElementApp {
    if (this.#app !== null) return this.#app;
    const shadow = this.shadowRoot ?? this.attachShadow({ mode: 'open' });
    this.#sheets = elementSheets('');
    shadow.adoptedStyleSheets = this.#sheets;
    const initial: Record<string, string> = {};
    for (const name of DESIGN_ATTRIBUTES) {
      const value = this.getAttribute(name);
      if (value !== null) initial[name] = value;
    }
    const app = createElementApp(shadow, initial);
    this.#app = app;
    this.#showControls();
    app.setReadonly(this.readonly);
    const report = (state: Parameters<typeof embedState>[0]): void => {
      this.dispatchEvent(new CustomEvent<RippletState>('change', { detail: embedState(state) as unknown as RippletState, bubbles: true }));
    };
    createChangeFeed(app.store, report, stateLink);
    return app;
  }

  attributeChangedCallback(name: string, before: string | null, value: string | null): void {
    if (this.#app === null || before === value) return;
    if (name === 'controls' || name === 'readonly') {
      this.#showControls();
      this.#app.setReadonly(this.readonly);
      return;
    }
    // An attribute taken away leaves the design as it is; the changes of one task are one step.
    if (value === null) return;
    this.#pending.set(name, value);
    if (this.#flush) return;
    this.#flush = true;
    queueMicrotask(() => {
      this.#flush = false;
      const patch = Object.fromEntries(this.#pending);
      this.#pending.clear();
      this.#app?.apply(patch);
    });
  }

  #showControls(): void {
    const choice = readControls(this.readonly ? 'none' : this.getAttribute('controls'));
    replaceOwnSheet(this.#sheets, controlsCss(choice));
    if (this.#app !== null) this.#app.controls.hidden = !showsAny(choice);
  }

  get state(): RippletState {
    return embedState(this.#ensure().store.getState()) as unknown as RippletState;
  }

  set(design: Readonly<Record<string, unknown>>): string | null {
    return this.#ensure().apply(design);
  }

  get scheme(): string { return this.state.design.scheme; }
  set scheme(value: string) { this.set({ scheme: value }); }
  get h(): number | undefined { return numberOr(this.state.design.h); }
  set h(value: number | undefined) { if (value !== undefined) this.set({ h: value }); }
  get n(): number | undefined { return numberOr(this.state.design.N); }
  set n(value: number | undefined) { if (value !== undefined) this.set({ n: value }); }
  get m(): number | undefined { return numberOr(this.state.design.M ?? this.state.design.m); }
  set m(value: number | undefined) { if (value !== undefined) this.set({ m: value }); }
  get points(): readonly (readonly [number, number])[] { return this.state.design.points; }
  set points(value: readonly (readonly [number, number])[] | string) { this.set({ points: value }); }
  get closed(): boolean { return this.state.design.closed; }
  set closed(value: boolean) { this.set({ closed: value }); }
  get figure(): string | null { return this.state.view.figure; }
  set figure(value: string | null) { this.set({ figure: value }); }
  get controls(): string | null { return this.getAttribute('controls'); }
  set controls(value: string | null) {
    if (value === null) this.removeAttribute('controls');
    else this.setAttribute('controls', value);
  }
  get readonly(): boolean { return this.hasAttribute('readonly'); }
  set readonly(on: boolean) { this.toggleAttribute('readonly', on); }
}

/** Defines <ripplet-editor> once (under another name if given); a second call does nothing. */
export function defineRippletEditor(name = 'ripplet-editor'): void {
  if (customElements.get(name) === undefined) customElements.define(name, class extends RippletEditor {});
}
