// Frame rate of `macromd view` for a run of ~1e6 particles in headless Chromium (software GL,
// SwiftShader). Usage: node fps.cjs URL [SECONDS]; prints JSON. bench/viewer/fps makes the run
// and starts the server.
//
// The loop runs in the page, one draw per animation frame, and waits after each draw until the
// GPU has drawn it (a one-pixel readPixels: gl.finish() does not wait in Chromium), so a frame
// counts only when it is drawn. Two figures:
//   full      the view at rest (every particle) while the camera creeps: frame_ms is the
//             full-frame time;
//   interact  zooming in and out and panning (rotating in 3D) as under the mouse, with the view
//             marked as moving, so that it draws its level-of-detail subset (docs/viewer.md).
// A page from before the level of detail ignores `moving` and draws everything in both.
'use strict';
const { chromium } = require('playwright-core');
const fs = require('fs');
const os = require('os');
const path = require('path');

function measure({ ms, mode }) {
  const view = window.__macromd.view, gl = view.regl && view.regl._gl, pixel = new Uint8Array(4);
  return new Promise(resolve => {
    let frames = 0, drawn = 0;
    const start = performance.now();
    const step = () => {
      const cx = view.canvas.clientWidth / 2, cy = view.canvas.clientHeight / 2, phase = frames % 40;
      view.moving = mode === 'interact';
      if (mode === 'full') view.pan(0.2, 0);
      else if (phase < 10) view.zoom(1.03, cx, cy);
      else if (phase < 20) view.zoom(1 / 1.03, cx, cy);
      else if (view.dimension === 3) view.rotate(phase < 30 ? 4 : -4, 1);
      else view.pan(phase < 30 ? 4 : -4, 2);
      view.render();
      if (gl) gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
      ++frames;
      drawn += view.lastDraw ? view.lastDraw.count : window.__macromd.frame.n;
      const t = performance.now() - start;
      if (t < ms) requestAnimationFrame(step);
      else {
        view.moving = false;
        resolve({ fps: frames / (t / 1000), frame_ms: t / frames, frames, drawn_per_frame: Math.round(drawn / frames) });
      }
    };
    requestAnimationFrame(step);
  });
}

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
  const info = await page.evaluate(() => {
    const g = window.__macromd.view.regl && window.__macromd.view.regl._gl;
    const ext = g && g.getExtension('WEBGL_debug_renderer_info');
    return { renderer: window.__macromd.renderer, n: window.__macromd.frame.n,
      gl: !g ? 'none' : ext ? g.getParameter(ext.UNMASKED_RENDERER_WEBGL) : g.getParameter(g.RENDERER) };
  });
  const full = await page.evaluate(measure, { ms: seconds * 1000, mode: 'full' });
  const interact = await page.evaluate(measure, { ms: seconds * 1000, mode: 'interact' });
  // Scrubbing: time to fetch, decode and draw the next frame.
  const t1 = Date.now();
  await page.$eval('#frame-slider', el => { el.value = 1; el.dispatchEvent(new Event('input')); });
  await page.waitForFunction(() => window.__macromd.loadedFrame === 1, null, { timeout: 300000 });
  const scrub = (Date.now() - t1) / 1000;
  // Playing, on a run of at least 5 frames (more than the server caches): seconds per frame
  // over the frames after the first two.
  let play = null;
  if (await page.evaluate(() => window.__macromd.frames.length) >= 5) {
    await page.$eval('#frame-slider', el => { el.value = 0; el.dispatchEvent(new Event('input')); });
    await page.waitForFunction(() => window.__macromd.loadedFrame === 0 && !window.__macromd.loading, null, { timeout: 300000 });
    await page.click('#play');
    play = await page.evaluate(() => new Promise(resolve => {
      const seen = [];
      const look = () => {
        const k = window.__macromd.loadedFrame;
        if (!seen.length || seen[seen.length - 1].k !== k) seen.push({ k, t: performance.now() });
        if (seen.length >= 5) resolve((seen[4].t - seen[2].t) / 2000); else setTimeout(look, 20);
      };
      look();
    }));
    await page.click('#play');
  }
  await page.screenshot({ path: process.env.FPS_SCREENSHOT || path.join(os.tmpdir(), 'macromd-fps.png') });
  console.log(JSON.stringify({ ...info, full, interact, first_load_s: load, next_frame_s: scrub, play_s_per_frame: play }));
  await context.close();
})();
