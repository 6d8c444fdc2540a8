// Loads <ripplet-editor> from the Ripplet site given as ?app=… and listens to both editors (docs/embed.md).
const app = new URL(new URLSearchParams(location.search).get('app') ?? 'http://localhost:4173/', location.href);
await import(new URL('element.js', app).href);

const ripplet = document.getElementById('ripplet');
const bspline = document.getElementById('bspline');
ripplet.addEventListener('change', (event) => { document.getElementById('h').textContent = String(event.detail.design.h); });
bspline.addEventListener('change', (event) => {
  document.getElementById('points').textContent = event.detail.design.points.map(([x, y]) => `(${x}, ${y})`).join(' ');
});
document.getElementById('points').textContent = bspline.points.map(([x, y]) => `(${x}, ${y})`).join(' ');
document.getElementById('flatter').addEventListener('click', () => { ripplet.h = 0.25; });
