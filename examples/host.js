// The host's side of Ripplet's message API, protocol version 1 (docs/embed.md).
const app = new URL(new URLSearchParams(location.search).get('app') ?? 'http://localhost:4173/', location.href);
const frame = document.getElementById('ripplet');
const design = '#family=pitolli&h=0.5&N=2&M=3&closed=1&pts=0,0;1,0;0.5,0.6667;1,1;0,1';
// origin= tells the embed to hear this page only.
frame.src = `${app.href}${design}&embed=1&origin=${encodeURIComponent(location.origin)}`;

const log = (text) => {
  const item = document.createElement('li');
  item.textContent = text;
  document.getElementById('log').append(item);
};
const send = (message) => frame.contentWindow.postMessage({ version: 1, ...message }, app.origin);

addEventListener('message', (event) => {
  // Only the frame's own messages, from the app's origin.
  if (event.source !== frame.contentWindow || event.origin !== app.origin) return;
  const message = event.data;
  if (typeof message?.type !== 'string' || !message.type.startsWith('ripplet:')) return;
  log(`${message.type}${message.id === undefined ? '' : ` (${message.id})`}${message.reason ? `: ${message.reason}` : ''}`);
  if (message.type === 'ripplet:ready') send({ type: 'ripplet:get', id: 'first' });
  if (message.design) document.getElementById('h').textContent = String(message.design.h ?? '(none)');
});

const on = (id, message) => document.getElementById(id).addEventListener('click', () => send({ id, ...message }));
on('flatter', { type: 'ripplet:set', design: { h: 0.25 } });
on('rounder', { type: 'ripplet:set', design: { h: 0.75 } });
on('square', { type: 'ripplet:set', design: { scheme: 'bspline', N: 3, M: 2, points: [[0, 0], [2, 0], [2, 2], [0, 2]] } });
on('bad', { type: 'ripplet:set', design: { h: 9 } });
on('get', { type: 'ripplet:get' });
