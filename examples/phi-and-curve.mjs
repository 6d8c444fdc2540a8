// Run with `node examples/phi-and-curve.mjs` after `npm install ripplet` (or in this repository after `npm run build:lib`).
// Prints φ for Pitolli's mask h = 1/2, N = 2, M = 3 at the points i/9, what maskInfo says of it, and the exact
// limit curve of the closed polygon Π_c at the parameters i/3.
import { customMask, limitPoints, maskInfo, pitolliMask, refinableValues } from 'ripplet';

const mask = pitolliMask(0.5, 2, 3);
const { x, y } = refinableValues(mask, 2);
console.log('φ(x) for Pitolli h = 1/2, N = 2, M = 3:');
for (let i = 0; i < x.length; i += 3) console.log(`  φ(${x[i].toFixed(4)}) = ${y[i].toFixed(6)}`);

const info = maskInfo(mask);
console.log(`support [${info.support.join(', ')}], smoothness C^${info.smoothness}: ${info.test}`);

const polygon = new Float64Array([0, 0, 1, 0, 0.5, 2 / 3, 1, 1, 0, 1]);
const curve = limitPoints(polygon, mask, 1, { closed: true });
console.log(`limit curve of Π_c, ${curve.length / 2} exact points γ(i/3):`);
for (let i = 0; i < curve.length; i += 2) console.log(`  (${curve[i].toFixed(6)}, ${curve[i + 1].toFixed(6)})`);

const fourPoint = customMask([-1 / 16, 0, 9 / 16, 1, 9 / 16, 0, -1 / 16], 2);
console.log(`the 4-point scheme: ${maskInfo(fourPoint).test}`);
