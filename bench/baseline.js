// The least an editor can do per input: move one point and redraw the control polygon as one SVG path,
// once per animation frame. Timed as the app times itself (src/ui/latency.ts): from the event's timeStamp
// to the next animation frame after the draw, with the frames the input waited.
const SVG = 'http://www.w3.org/2000/svg';
const svg = document.querySelector('svg');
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

let frames = 0;
let lastFrame = -1;
let waiting = [];
let scheduled = false;
const tick = (time) => {
  if (time !== lastFrame) frames++;
  lastFrame = time;
};

function draw(time) {
  scheduled = false;
  tick(time);
  path.setAttribute('d', `M${points.map((p) => p.join(',')).join('L')}Z`);
  points.forEach((p, i) => {
    handles[i].setAttribute('cx', String(p[0]));
    handles[i].setAttribute('cy', String(p[1]));
  });
  const drawn = waiting.map((input) => ({ ...input, framesWaited: Math.max(0, frames - input.frames - 1) }));
  waiting = [];
  requestAnimationFrame(() => {
    const end = performance.now();
    for (const input of drawn) performance.measure('ripplet:input-to-paint', { start: input.start, end, detail: { framesWaited: input.framesWaited } });
  });
}

// Frames are counted while an input waits, as the app's probe counts them.
function count(time) {
  tick(time);
  if (waiting.length > 0) requestAnimationFrame(count);
}

// As the app does (src/ui/inputOrigin.ts): a slider's input event or a selector's change is timed from the
// pointer or key event it came from.
let source = null;
for (const type of ['pointerdown', 'pointermove', 'pointerup', 'keydown']) {
  window.addEventListener(type, (event) => (source = event.timeStamp), { capture: true, passive: true });
}
function origin(event) {
  const from = source;
  source = null;
  if (['pointerdown', 'pointermove', 'pointerup', 'keydown'].includes(event.type)) return event.timeStamp;
  return from !== null && from <= event.timeStamp && event.timeStamp - from <= 100 ? from : event.timeStamp;
}

function input(event, change) {
  change();
  if (waiting.length === 0) requestAnimationFrame(count);
  waiting.push({ start: origin(event), frames });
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
  input(event, () => (points[dragged] = [event.clientX - box.left, event.clientY - box.top]));
});
svg.addEventListener('pointerup', () => {
  dragged = -1;
});
for (const [label, index] of [['h', 0], ['N', 1]]) {
  const slider = document.querySelector(`input[aria-label="${label}"]`);
  slider.addEventListener('input', (event) => input(event, () => (points[index] = [200 + 100 * Number(slider.value), 200])));
}
const scheme = document.querySelector('select');
scheme.addEventListener('change', (event) => input(event, () => (points[2] = [scheme.value === 'pitolli' ? 520 : 480, 380])));
requestAnimationFrame(draw);
