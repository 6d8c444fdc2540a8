/**
 * Marks a box that scrolls on its own with data-scroll-above / data-scroll-below while there is more of it above
 * or below what is shown; layout.css draws a fade at that edge. Overlay scrollbars are invisible until used, and
 * a card cut at the fold would otherwise look like the end of the column. Content that grows (a panel whose code
 * arrives later, a card opened) is seen through its children's sizes.
 */
export function watchScrollEdges(boxes: readonly HTMLElement[]): void {
  const mark = (box: HTMLElement): void => {
    // A box that does not scroll (the one-column layout lets it grow) has no edge to show.
    const scrolls = getComputedStyle(box).overflowY !== 'visible';
    const hiddenAbove = scrolls && box.scrollTop > 1;
    const hiddenBelow = scrolls && box.scrollTop + box.clientHeight < box.scrollHeight - 1;
    if (box.hasAttribute('data-scroll-above') !== hiddenAbove) box.toggleAttribute('data-scroll-above', hiddenAbove);
    if (box.hasAttribute('data-scroll-below') !== hiddenBelow) box.toggleAttribute('data-scroll-below', hiddenBelow);
  };
  const resized = new ResizeObserver((entries) => {
    const seen = new Set<HTMLElement>();
    for (const entry of entries) {
      const box = boxes.find((candidate) => candidate === entry.target || candidate.contains(entry.target));
      if (box !== undefined) seen.add(box);
    }
    for (const box of seen) mark(box);
  });
  for (const box of boxes) {
    box.addEventListener('scroll', () => mark(box), { passive: true });
    resized.observe(box);
    // The children a view builds later are observed as they come.
    new MutationObserver(() => {
      for (const child of box.children) resized.observe(child);
    }).observe(box, { childList: true });
    for (const child of box.children) resized.observe(child);
  }
}
