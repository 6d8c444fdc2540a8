/**
 * A printed page has another size than the screen, but the editor's drawing is placed in screen pixels. While
 * printing, the svg gets a viewBox of its screen size, so that the browser scales the drawing as framed on screen
 * into the printed box (print.css) instead of cutting it off.
 */
export function keepDrawingWhenPrinted(editor: HTMLElement): void {
  const win = editor.ownerDocument.defaultView;
  if (win === null) return;
  const svg = (): SVGSVGElement | null => editor.querySelector('svg');
  win.addEventListener('beforeprint', () => {
    const node = svg();
    if (node === null || node.hasAttribute('viewBox')) return;
    const box = node.getBoundingClientRect();
    if (box.width <= 0 || box.height <= 0) return;
    node.setAttribute('viewBox', `0 0 ${box.width} ${box.height}`);
    node.setAttribute('data-print-view', '');
  });
  win.addEventListener('afterprint', () => {
    const node = svg();
    if (node === null || !node.hasAttribute('data-print-view')) return;
    node.removeAttribute('viewBox');
    node.removeAttribute('data-print-view');
  });
}
