/** The Fullscreen API where the browser allows it (not in a frame without allow="fullscreen", not on an iPhone). */
export interface Fullscreen {
  readonly available: boolean;
  isOn(): boolean;
  /** Asks for fullscreen; needs a user's click or key press, and a refusal is silent: the mode works without it. */
  enter(): void;
  exit(): void;
  /** Calls listener whenever fullscreen starts or ends. */
  onChange(listener: () => void): void;
}

export function fullscreenOf(doc: Document): Fullscreen {
  const root = doc.documentElement;
  const available = doc.fullscreenEnabled === true && typeof root.requestFullscreen === 'function';
  return {
    available,
    isOn: () => doc.fullscreenElement != null,
    enter() {
      if (available && doc.fullscreenElement == null) root.requestFullscreen().catch(() => {});
    },
    exit() {
      if (doc.fullscreenElement != null) doc.exitFullscreen().catch(() => {});
    },
    onChange(listener) {
      doc.addEventListener('fullscreenchange', listener);
    },
  };
}
