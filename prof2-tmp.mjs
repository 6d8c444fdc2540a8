import { chromium } from '@playwright/test';
const [url, mode] = [process.argv[2], process.argv[3] || 'slider'];
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: ['--headless','--no-sandbox','--disable-gpu','--disable-background-networking','--disable-component-update','--no-first-run','--disable-sync'] });
const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
await page.goto(url);
await page.waitForTimeout(1000);
await browser.startTracing(page, { categories: ['devtools.timeline', 'disabled-by-default-devtools.timeline'] });
if (mode === 'slider') {
  const slider = page.getByRole('slider', { name: 'h', exact: true });
  await slider.focus();
  for (let i = 0; i < 40; i++) { await page.keyboard.press(i % 2 ? 'ArrowRight' : 'ArrowLeft'); await page.evaluate(() => new Promise(requestAnimationFrame)); }
} else {
  const h = page.locator('[aria-label="Control point 1"]'); const b = await h.boundingBox();
  await page.mouse.move(b.x + b.width/2, b.y + b.height/2); await page.mouse.down();
  for (let i = 0; i < 60; i++) { await page.mouse.move(b.x + b.width/2 + i, b.y + b.height/2 + i/2); }
  await page.mouse.up();
}
await page.waitForTimeout(300);
const buf = await browser.stopTracing();
const trace = JSON.parse(buf.toString());
const sum = new Map();
for (const e of trace.traceEvents) { if (e.ph === 'X' && e.dur) { sum.set(e.name, (sum.get(e.name)||0) + e.dur); } }
[...sum.entries()].sort((a,b)=>b[1]-a[1]).slice(0,22).forEach(([k,v]) => console.log((v/1000).toFixed(1).padStart(8), k));
const m = await page.evaluate(() => performance.getEntriesByName('ripplet:input-to-paint').map(e => e.duration)); m.sort((a,b)=>a-b);
console.log('n', m.length, 'p50', m[Math.floor(m.length/2)]?.toFixed(1), 'p95', m[Math.floor(m.length*0.95)]?.toFixed(1));
await browser.close();
