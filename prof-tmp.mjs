import { chromium } from '@playwright/test';
import fs from 'node:fs';
const [url, mode] = [process.argv[2], process.argv[3] || 'slider'];
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: ['--headless','--no-sandbox','--disable-gpu','--disable-background-networking','--disable-component-update','--no-first-run','--disable-sync'] });
const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
page.on('pageerror', (e) => console.log('pageerror', e.message));
await page.goto(url);
await page.waitForTimeout(1000);
const cdp = await page.context().newCDPSession(page);
await cdp.send('Profiler.enable'); await cdp.send('Profiler.start');
if (mode === 'slider') {
  const slider = page.getByRole('slider', { name: 'h', exact: true });
  await slider.focus();
  for (let i = 0; i < 60; i++) { await page.keyboard.press(i % 2 ? 'ArrowRight' : 'ArrowLeft'); await page.evaluate(() => new Promise(requestAnimationFrame)); }
} else {
  const h = page.locator('[aria-label="Control point 1"]'); const b = await h.boundingBox();
  await page.mouse.move(b.x + b.width/2, b.y + b.height/2); await page.mouse.down();
  for (let i = 0; i < 100; i++) { await page.mouse.move(b.x + b.width/2 + i, b.y + b.height/2 + i/2); }
  await page.mouse.up();
}
await page.waitForTimeout(300);
const { profile } = await cdp.send('Profiler.stop');
const m = await page.evaluate(() => performance.getEntriesByName('ripplet:input-to-paint').map(e => e.duration));
m.sort((a,b)=>a-b);
console.log('n', m.length, 'p50', m[Math.floor(m.length/2)]?.toFixed(1), 'p95', m[Math.floor(m.length*0.95)]?.toFixed(1));
console.log('frame pts', await page.evaluate(() => window.ripplet.frame()?.curve.length/2), 'level', await page.evaluate(() => window.ripplet.frame()?.level));
// self time per function
const self = new Map(); const byId = new Map(profile.nodes.map(n => [n.id, n]));
const dt = profile.timeDeltas; let total=0;
profile.samples.forEach((id, i) => { const n = byId.get(id); const k = `${n.callFrame.functionName||'(anon)'} ${n.callFrame.url.split('/').pop()}:${n.callFrame.lineNumber}`; self.set(k, (self.get(k)||0) + (dt[i]||0)); total += dt[i]||0; });
console.log('total ms', (total/1000).toFixed(0));
[...self.entries()].sort((a,b)=>b[1]-a[1]).slice(0,25).forEach(([k,v]) => console.log((v/1000).toFixed(1).padStart(7), k));
await browser.close();
