// Screenshots of a dodgebench report in headless Chromium (the pictures in docs/report/).
//   node web/tools/screenshot.mjs REPORT_DIR OUT.png [--select CSS] [--episode K] [--time T|contact]
//     [--height PX]
// --select: the element to capture (default: the whole page); --episode: click recording K in
// the list first; --time: put the replay at T seconds, or at the recorded contact.
import { chromium } from 'playwright-core';
import path from 'node:path';

const [dir, out, ...rest] = process.argv.slice(2);
if (!dir || !out) {
  console.error('usage: node screenshot.mjs REPORT_DIR OUT.png [--select CSS] [--episode K] [--time T|contact] [--height PX]');
  process.exit(2);
}
const opt = (name) => { const i = rest.indexOf(name); return i < 0 ? null : rest[i + 1]; };
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium', headless: true,
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--no-first-run'],
});
const page = await browser.newPage();
page.on('pageerror', (e) => { console.error(`page error: ${e.message}`); process.exitCode = 1; });
await page.setViewportSize({ width: 1300, height: Number(opt('--height') || 900) });
await page.goto('file://' + path.resolve(dir, 'index.html'));
await page.waitForFunction(() => document.body.dataset.ready === '1');
if (opt('--episode') != null) {
  await page.click(`#episodes-table tbody tr[data-index="${opt('--episode')}"]`);
  await page.waitForTimeout(300);
}
if (opt('--time') != null) {
  await page.waitForFunction(() => window.dodgeReplay);
  await page.evaluate((t) => { const r = window.dodgeReplay; r.setTime(t === 'contact' ? r.contactTime : Number(t)); }, opt('--time'));
}
await page.waitForTimeout(800);
const sel = opt('--select');
if (sel) await page.locator(sel).first().screenshot({ path: out });
else await page.screenshot({ path: out, fullPage: true });
await browser.close();
console.log(out);
