// Frame rate of `macromd view` for a run of ~1e6 particles in headless Chromium (software GL,
// SwiftShader), with the camera turning. Usage: node fps.cjs URL [SECONDS]; prints JSON.
// bench/viewer/fps makes the run and starts the server.
'use strict';
const { chromium } = require('playwright-core');
const fs = require('fs');
const os = require('os');
const path = require('path');

(async () => {
  const url = process.argv[2], seconds = Number(process.argv[3] || 5);
  const context = await chromium.launchPersistentContext(fs.mkdtempSync(path.join(os.tmpdir(), 'macromd-fps-')), {
    executablePath: process.env.MACROMD_CHROMIUM || '/usr/bin/chromium', headless: true,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync',
      '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
    viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 });
  const page = context.pages()[0] || await context.newPage();
  const t0 = Date.now();
  await page.goto(url);
  await page.waitForFunction(() => window.__macromd.ready && window.__macromd.loadedFrame === 0, null, { timeout: 300000 });
  const load = (Date.now() - t0) / 1000;
  const gl = await page.evaluate(() => {
    const g = window.__macromd.view.regl && window.__macromd.view.regl._gl;
    if (!g) return 'none';
    const ext = g.getExtension('WEBGL_debug_renderer_info');
    return ext ? g.getParameter(ext.UNMASKED_RENDERER_WEBGL) : g.getParameter(g.RENDERER);
  });
  const result = await page.evaluate(ms => window.__macromd.benchmark(ms), seconds * 1000);
  // Scrubbing: time to fetch, decode and draw the next frame.
  const t1 = Date.now();
  await page.$eval('#frame-slider', el => { el.value = 1; el.dispatchEvent(new Event('input')); });
  await page.waitForFunction(() => window.__macromd.loadedFrame === 1, null, { timeout: 300000 });
  const scrub = (Date.now() - t1) / 1000;
  await page.screenshot({ path: process.env.FPS_SCREENSHOT || path.join(os.tmpdir(), 'macromd-fps.png') });
  console.log(JSON.stringify({ ...result, gl, first_load_s: load, next_frame_s: scrub }));
  await context.close();
})();
