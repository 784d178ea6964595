// Opens a report.html from file:// in headless Chromium (playwright-core) and screenshots its
// first 3-D view: as it opens (view.png) and with every layer but the grove switched off
// (grove.png). Prints one JSON line:
//   {"ready":true,"error":"","console_errors":[...],"layers":[...],"ready_s":N}
//   node report_viewer.mjs REPORT_HTML OUT_DIR
// PLAYWRIGHT_CORE: the playwright-core package (default: resolved as usual); CHROMIUM: the browser
// (default /usr/bin/chromium). WebGL runs on SwiftShader, Chromium's software GL.
import { createRequire } from 'node:module';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const require = createRequire(import.meta.url);
const { chromium } = require(process.env.PLAYWRIGHT_CORE || 'playwright-core');

const [report, out] = process.argv.slice(2);
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  args: ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist', '--no-sandbox'],
});
const result = { ready: false, error: '', console_errors: [], layers: [], ready_s: 0 };
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 900 }, deviceScaleFactor: 1 });
  page.on('console', (message) => {
    if (message.type() === 'error') result.console_errors.push(message.text());
  });
  page.on('pageerror', (error) => result.console_errors.push(String(error)));
  const start = Date.now();
  await page.goto(pathToFileURL(path.resolve(report)).href);
  const viewer = page.locator('.grove-viewer[data-src]').first();
  await viewer.scrollIntoViewIfNeeded();
  await page.waitForSelector('.grove-viewer[data-ready], .grove-viewer[data-error]', { timeout: 120000 });
  result.ready_s = (Date.now() - start) / 1000;
  result.ready = (await viewer.getAttribute('data-ready')) === 'true';
  result.error = (await viewer.getAttribute('data-error')) || '';
  result.layers = await viewer.locator('input[data-layer]').evaluateAll((boxes) => boxes.map((b) => b.dataset.layer));
  const canvas = viewer.locator('canvas');
  await canvas.screenshot({ path: path.join(out, 'view.png') });
  for (const layer of result.layers) {
    if (layer !== 'grove') await viewer.locator(`input[data-layer="${layer}"]`).uncheck();
  }
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
  await canvas.screenshot({ path: path.join(out, 'grove.png') });
} catch (error) {
  result.error = result.error || String(error);
} finally {
  await browser.close();
}
console.log(JSON.stringify(result));
