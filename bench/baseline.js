// The least an editor can do per input: move one point and redraw the control polygon as one SVG path,
// once per animation frame, timed exactly as the app times itself (src/ui/latency.ts).
const SVG = 'http://www.w3.org/2000/svg';
const svg = document.querySelector('svg');
const slider = document.querySelector('input');
const points = [[200, 200], [700, 180], [520, 380], [760, 560], [220, 540]];
const path = document.createElementNS(SVG, 'path');
path.setAttribute('fill', 'none');
path.setAttribute('stroke', 'black');
svg.append(path);
const handles = points.map((_, i) => {
  const circle = document.createElementNS(SVG, 'circle');
  circle.setAttribute('r', '8');
  circle.setAttribute('aria-label', `Control point ${i + 1}`);
  svg.append(circle);
  return circle;
});

let pending = [];
let scheduled = false;
const channel = new MessageChannel();
let toMeasure = [];
// A message posted from inside requestAnimationFrame runs after that frame is painted.
channel.port1.onmessage = () => {
  const end = performance.now();
  for (const start of toMeasure) performance.measure('ripplet:input-to-paint', { start, end });
  toMeasure = [];
};

function draw() {
  scheduled = false;
  path.setAttribute('d', `M${points.map((p) => p.join(',')).join('L')}Z`);
  points.forEach((p, i) => {
    handles[i].setAttribute('cx', String(p[0]));
    handles[i].setAttribute('cy', String(p[1]));
  });
  toMeasure.push(...pending);
  pending = [];
  channel.port2.postMessage(0);
}

function input(event) {
  pending.push(event.timeStamp);
  if (!scheduled) {
    scheduled = true;
    requestAnimationFrame(draw);
  }
}

let dragged = -1;
handles.forEach((circle, i) => circle.addEventListener('pointerdown', (event) => {
  dragged = i;
  svg.setPointerCapture(event.pointerId);
}));
svg.addEventListener('pointermove', (event) => {
  if (dragged < 0) return;
  const box = svg.getBoundingClientRect();
  points[dragged] = [event.clientX - box.left, event.clientY - box.top];
  input(event);
});
svg.addEventListener('pointerup', () => {
  dragged = -1;
});
slider.addEventListener('input', (event) => {
  points[0] = [200 + 100 * Number(slider.value), 200];
  input(event);
});
draw();
