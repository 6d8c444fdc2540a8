// An input-to-paint probe that knows nothing of the page it times, the same for the bare page and the app:
// from the pointer or key event's timeStamp to the next animation frame after the curve's `d` changed
// (a MutationObserver on the app's limit curve, or on the bare page's one path). Installed before load.
export const PROBE = `
  window.__probe = []; window.__probeStarts = [];
  for (const type of ['pointermove', 'keydown']) addEventListener(type, (e) => window.__probeStarts.push(e.timeStamp), { capture: true, passive: true });
  const curve = () => document.querySelector('svg[aria-label="Curve editor"] path.curve') ?? (document.querySelector('svg[aria-label="Curve editor"] circle') ? document.querySelector('svg[aria-label="Curve editor"] path') : null);
  const watch = () => {
    const path = curve();
    if (!path) return void requestAnimationFrame(watch);
    new MutationObserver(() => {
      const starts = window.__probeStarts;
      window.__probeStarts = [];
      if (starts.length === 0) return;
      requestAnimationFrame(() => { const end = performance.now(); for (const start of starts) window.__probe.push(end - start); });
    }).observe(path, { attributes: true, attributeFilter: ['d'] });
  };
  addEventListener('DOMContentLoaded', watch);
`;
