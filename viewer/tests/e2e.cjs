// End-to-end tests of `macromd view` in headless Chromium (Debian's /usr/bin/chromium, driven by
// playwright-core; no browser download). Runs a small scenario, serves it, and checks what a
// person would: the particle count and a drawn first frame (pixels that are not background, and
// a golden image within a tolerance), scrubbing to the last frame, recolouring, picking a
// particle (its id and values against the trajectory file), the fields and thermo views, and an
// error typed into the editor shown at its line. Screenshots of each state go to
// $MACROMD_E2E_OUT. UPDATE_GOLDEN=1 rewrites the golden image.
'use strict';
const { chromium } = require('playwright-core');
const { spawn, execFileSync } = require('child_process');
const fs = require('fs');
const os = require('os');
const path = require('path');

const binary = process.env.MACROMD_BINARY;
const source = process.env.MACROMD_SOURCE_DIR;
const out = process.env.MACROMD_E2E_OUT || fs.mkdtempSync(path.join(os.tmpdir(), 'macromd-e2e-out-'));
const golden = path.join(source, 'viewer/tests/golden/first-frame.png');
fs.mkdirSync(out, { recursive: true });
const work = fs.mkdtempSync(path.join(os.tmpdir(), 'macromd-e2e-'));

let passed = 0, failed = 0;
const started = Date.now();
const servers = [];
function check(name, ok, detail) {
  const t = ((Date.now() - started) / 1000).toFixed(1);
  if (ok) { ++passed; console.log(`ok   ${name} (${t} s)`); } else { ++failed; console.log(`FAIL ${name}${detail ? ': ' + detail : ''}`); }
}

// Starts `macromd view TARGET --port 0` and resolves with its URL.
function serve(target) {
  return new Promise((resolve, reject) => {
    const child = spawn(binary, ['view', target, '--port', '0'], { stdio: ['ignore', 'pipe', 'inherit'] });
    servers.push(child);
    let text = '';
    child.stdout.on('data', d => {
      text += d;
      const m = text.match(/macromd view: (http:\S+)/);
      if (m) resolve(m[1]);
    });
    child.on('exit', code => reject(new Error(`macromd view exited with ${code}: ${text}`)));
    setTimeout(() => reject(new Error('macromd view printed no URL')), 10000);
  });
}

// Reads an extended XYZ file's frames: count, and per atom the named columns.
function readExtxyz(file) {
  const lines = fs.readFileSync(file, 'utf8').split('\n');
  const frames = [];
  for (let at = 0; at < lines.length && lines[at].trim();) {
    const n = Number(lines[at]);
    const props = lines[at + 1].match(/Properties=(\S+)/)[1].split(':');
    const cols = [];
    let offset = 0;
    for (let k = 0; k < props.length; k += 3) { cols.push({ name: props[k], offset, width: Number(props[k + 2]) }); offset += Number(props[k + 2]); }
    const atoms = lines.slice(at + 2, at + 2 + n).map(l => l.trim().split(/\s+/));
    frames.push({ n, cols, atoms, column: (name, i) => { const c = cols.find(x => x.name === name); return atoms[i].slice(c.offset, c.offset + c.width); } });
    at += n + 2;
  }
  return frames;
}

// Pixels of the particle canvas that differ from the background colour.
const countDrawn = page => page.evaluate(() => {
  const src = document.getElementById('gl-canvas');
  const c = document.createElement('canvas');
  c.width = src.width; c.height = src.height;
  const ctx = c.getContext('2d');
  ctx.drawImage(src, 0, 0);
  const d = ctx.getImageData(0, 0, c.width, c.height).data;
  const bg = window.__macromd.view.constructor.name && [23, 23, 28];
  let drawn = 0;
  for (let k = 0; k < d.length; k += 4)
    if (Math.abs(d[k] - bg[0]) + Math.abs(d[k + 1] - bg[1]) + Math.abs(d[k + 2] - bg[2]) > 30) ++drawn;
  return { drawn, total: c.width * c.height };
});

async function main() {
  execFileSync(binary, ['run', path.join(source, 'tests/app/data/view/small-run.toml'), '--out', path.join(work, 'run'), '--quiet']);
  const file = readExtxyz(path.join(work, 'run', 'trajectory.extxyz'));
  const url = await serve(path.join(work, 'run'));

  const context = await chromium.launchPersistentContext(fs.mkdtempSync(path.join(os.tmpdir(), 'macromd-chromium-')), {
    executablePath: process.env.MACROMD_CHROMIUM || '/usr/bin/chromium',
    headless: true,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync',
      '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
    viewport: { width: 1200, height: 800 }, deviceScaleFactor: 1,
  });
  const page = context.pages()[0] || await context.newPage();
  page.on('pageerror', e => check('no page errors', false, e.message));
  await page.goto(url);
  await page.waitForFunction(() => window.__macromd.ready && window.__macromd.loadedFrame === 0, null, { timeout: 20000 });

  // First frame: the count, and particles drawn.
  const count = Number(await page.getAttribute('#particle-count', 'data-n'));
  check('particle count shown', count === file[0].n, `${count} vs ${file[0].n}`);
  check('count text', (await page.textContent('#particle-count')).includes(`${file[0].n} particles`));
  const renderer = await page.evaluate(() => window.__macromd.renderer);
  check('WebGL renderer in use', renderer === 'webgl', renderer);
  const first = await countDrawn(page);
  check('first frame drawn (non-background pixels)', first.drawn > 0.05 * first.total, JSON.stringify(first));
  await page.screenshot({ path: path.join(out, '01-first-frame.png') });

  // Against the golden image: at most 2 % of pixels may differ by more than 48 (sum of RGB).
  const canvasPng = await page.evaluate(() => window.__macromd.view.screenshot());
  fs.writeFileSync(path.join(out, 'first-frame-canvas.png'), Buffer.from(canvasPng.split(',')[1], 'base64'));
  if (process.env.UPDATE_GOLDEN) fs.copyFileSync(path.join(out, 'first-frame-canvas.png'), golden);
  const diff = await page.evaluate(async ([a, b]) => {
    const load = src => new Promise((res, rej) => { const i = new Image(); i.onload = () => res(i); i.onerror = rej; i.src = src; });
    const [ia, ib] = await Promise.all([load(a), load(b)]);
    if (ia.width !== ib.width || ia.height !== ib.height) return { size: false };
    const px = img => { const c = document.createElement('canvas'); c.width = img.width; c.height = img.height; const x = c.getContext('2d'); x.drawImage(img, 0, 0); return x.getImageData(0, 0, c.width, c.height).data; };
    const da = px(ia), db = px(ib);
    let differ = 0;
    for (let k = 0; k < da.length; k += 4)
      if (Math.abs(da[k] - db[k]) + Math.abs(da[k + 1] - db[k + 1]) + Math.abs(da[k + 2] - db[k + 2]) > 48) ++differ;
    return { size: true, fraction: differ / (da.length / 4) };
  }, [canvasPng, 'data:image/png;base64,' + fs.readFileSync(golden).toString('base64')]);
  check('first frame matches the golden image', diff.size && diff.fraction < 0.02, JSON.stringify(diff));

  // Scrub to the last frame.
  const last = file.length - 1;
  await page.$eval('#frame-slider', (el, v) => { el.value = v; el.dispatchEvent(new Event('input')); }, String(last));
  await page.waitForFunction(k => window.__macromd.loadedFrame === k, last);
  check('scrubbed to the last frame', (await page.textContent('#frame-label')).includes(`frame ${last + 1} / ${file.length}`));
  await page.screenshot({ path: path.join(out, '02-last-frame.png') });

  // Colour by potential energy: a colour bar with a range, and the picture changes.
  const before = await page.evaluate(() => window.__macromd.view.screenshot());
  await page.selectOption('#color-by', 'column:potential_energy');
  await page.waitForFunction(() => window.__macromd.colorBy === 'column:potential_energy');
  const after = await page.evaluate(() => window.__macromd.view.screenshot());
  check('recolouring changes the picture', before !== after);
  check('colour bar shows the quantity', (await page.textContent('#colorbar')).includes('potential_energy'));
  await page.screenshot({ path: path.join(out, '03-potential-energy.png') });

  // Pick particle 100 of the frame: click where it is drawn; the page shows its id and values,
  // which must be the file's for that id.
  const where = await page.evaluate(() => {
    const v = window.__macromd.view, f = window.__macromd.frame, p = f.data.position, i = 100;
    const q = v.projector()(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
    const r = document.getElementById('gl-canvas').getBoundingClientRect();
    return { x: r.left + q[0] / v.dpr, y: r.top + q[1] / v.dpr };
  });
  await page.mouse.click(where.x, where.y);
  const info = await page.evaluate(() => window.__macromd.pickedInfo);
  const text = await page.textContent('#pick-info');
  const lastFrame = file[last];
  const row = info ? lastFrame.atoms.findIndex((_, i) => Number(lastFrame.column('id', i)[0]) === info.id) : -1;
  check('a particle was picked', info !== null && row >= 0, JSON.stringify(info));
  if (row >= 0) {
    const pe = Number(lastFrame.column('potential_energy', row)[0]);
    const pos = lastFrame.column('pos', row).map(Number);
    check('picked id shown', text.includes(`id = ${info.id}`), text);
    check('picked values are the file\'s', Math.abs(info.potential_energy - pe) <= 1e-5 * Math.max(1, Math.abs(pe)) &&
      Math.abs(info.position[0] - pos[0]) < 1e-4 && Math.abs(info.position[1] - pos[1]) < 1e-4, `${JSON.stringify(info)} vs pe ${pe} pos ${pos}`);
    check('picked species and body shown', text.includes(`species = ${lastFrame.column('type_name', row)[0]}`) && text.includes(`body = ${lastFrame.column('group', row)[0]}`), text);
  }
  await page.screenshot({ path: path.join(out, '04-picked.png') });

  // Fields: a heat map, the probe and a line profile.
  await page.click('#tabs button[data-tab=fields]');
  await page.waitForFunction(() => document.querySelectorAll('#field-window option').length > 0 && window.__macromd.fields.window);
  const box = await page.locator('#field-canvas').boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height * 0.8);
  check('probe shows the cell values', (await page.textContent('#field-probe')).includes('number_density ='));
  await page.check('#field-line');
  await page.mouse.move(box.x + box.width * 0.5, box.y + box.height * 0.95);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.5, box.y + box.height * 0.2, { steps: 5 });
  await page.mouse.up();
  await page.waitForSelector('#field-profile .uplot');
  const profile = await page.evaluate(() => window.__macromd.fields.lastProfile.ys.filter(v => v !== null).length);
  check('line profile plotted', profile > 10, String(profile));
  await page.screenshot({ path: path.join(out, '05-fields.png') });

  // Thermo: every row, two columns chosen, stages marked.
  await page.click('#tabs button[data-tab=thermo]');
  await page.waitForSelector('#thermo-plot .uplot');
  const rows = await page.getAttribute('#thermo-plot', 'data-rows');
  check('thermo rows plotted', rows === '16', rows);
  await page.check('#thermo-columns input[value=temperature]');
  const series = await page.getAttribute('#thermo-plot', 'data-series');
  check('several columns on one plot', series.split(',').length >= 2 && series.includes('temperature'), series);
  await page.screenshot({ path: path.join(out, '06-thermo.png') });

  // Canvas 2D fallback says so and draws.
  const page2 = await context.newPage();
  await page2.goto(url + (url.includes('?') ? '&' : '?') + 'renderer=canvas');
  await page2.waitForFunction(() => window.__macromd.ready && window.__macromd.loadedFrame === 0);
  check('Canvas 2D fallback is announced', (await page2.textContent('#renderer-note')).includes('Canvas 2D'));
  const drawn2d = await countDrawn(page2);
  check('Canvas 2D fallback draws', drawn2d.drawn > 0.05 * drawn2d.total, JSON.stringify(drawn2d));
  await page2.screenshot({ path: path.join(out, '07-canvas2d.png') });
  await page2.close();

  // Where WebGL cannot be had at all (the browser gives no WebGL context), the page falls back
  // to Canvas 2D by itself, says why, and still draws.
  const noGl = await context.newPage();
  await noGl.addInitScript(() => {
    const original = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (type, ...rest) {
      return /webgl/i.test(type) ? null : original.call(this, type, ...rest);
    };
  });
  await noGl.goto(url);
  await noGl.waitForFunction(() => window.__macromd.ready && window.__macromd.loadedFrame === 0);
  const note = await noGl.textContent('#renderer-note');
  check('without WebGL the page falls back to Canvas 2D', (await noGl.evaluate(() => window.__macromd.renderer)) === 'canvas2d');
  check('the fallback says WebGL is not available', note.includes('WebGL is not available') && note.includes('Canvas 2D'), note);
  const drawnNoGl = await countDrawn(noGl);
  check('the fallback draws the frame', drawnNoGl.drawn > 0.05 * drawnNoGl.total, JSON.stringify(drawnNoGl));
  await noGl.screenshot({ path: path.join(out, '07b-no-webgl.png') });
  await noGl.close();

  // A corrupt frame (a word where a coordinate should be) and a trajectory cut inside its last
  // frame: the page shows the server's error in its banner, the cut frame is not offered, and the
  // other frames still load.
  const broken = path.join(work, 'broken');
  fs.cpSync(path.join(work, 'run'), broken, { recursive: true });
  const lines = fs.readFileSync(path.join(broken, 'trajectory.extxyz'), 'utf8').split('\n');
  const n = Number(lines[0]);
  const atom = 2 * (n + 2) + 2;  // frame 2's first atom line
  const words = lines[atom].trim().split(/\s+/);
  const pos = file[2].cols.find(c => c.name === 'pos').offset;
  words[pos] = 'oops';
  lines[atom] = words.join(' ');
  const cut = lines.slice(0, (file.length - 1) * (n + 2) + 2 + Math.floor(n / 2));
  fs.writeFileSync(path.join(broken, 'trajectory.extxyz'), cut.join('\n') + '\n');
  const brokenUrl = await serve(broken);
  const page5 = await context.newPage();
  await page5.goto(brokenUrl);
  await page5.waitForFunction(() => window.__macromd.ready && window.__macromd.loadedFrame === 0, null, { timeout: 20000 });
  check('the cut last frame is not offered', Number(await page5.getAttribute('#frame-slider', 'max')) === file.length - 2);
  await page5.$eval('#frame-slider', el => { el.value = '2'; el.dispatchEvent(new Event('input')); });
  await page5.waitForFunction(() => !document.getElementById('error-banner').hidden, null, { timeout: 5000 }).catch(() => {});
  const banner = await page5.textContent('#error-banner');
  check('a corrupt frame is an error in the page', (await page5.isVisible('#error-banner')) && banner.includes('trajectory.extxyz (frame 2)'), banner);
  await page5.screenshot({ path: path.join(out, '07c-corrupt-frame.png') });
  await page5.$eval('#frame-slider', el => { el.value = '1'; el.dispatchEvent(new Event('input')); });
  await page5.waitForFunction(() => window.__macromd.loadedFrame === 1 && document.getElementById('error-banner').hidden, null, { timeout: 5000 }).catch(() => {});
  check('the other frames still load after the error', await page5.evaluate(() => window.__macromd.loadedFrame === 1 && document.getElementById('error-banner').hidden));
  await page5.close();

  // Editor: type an unknown key into line 9 and see the validator's error there.
  fs.mkdirSync(path.join(work, 'scenarios'));
  const scenario = path.join(work, 'scenarios', 'small.toml');
  fs.copyFileSync(path.join(source, 'tests/app/data/view/small-run.toml'), scenario);
  const editorUrl = await serve(scenario);
  const page3 = await context.newPage();
  await page3.goto(editorUrl);
  await page3.waitForSelector('.cm-content');
  await page3.waitForFunction(() => document.getElementById('editor-status').textContent.startsWith('ok'));
  await page3.click('.cm-content');
  await page3.keyboard.press('Control+Home');
  for (let k = 0; k < 8; ++k) await page3.keyboard.press('ArrowDown');
  await page3.keyboard.press('Home');
  await page3.keyboard.type('timestpe = 0.01\n');
  await page3.waitForFunction(() => document.getElementById('editor-status').dataset.line === '9', null, { timeout: 5000 }).catch(() => {});
  const status = await page3.textContent('#editor-status');
  check('editor error at line 9', (await page3.getAttribute('#editor-status', 'data-line')) === '9' && status.includes('small.toml:9:1'), status);
  check('error marked in the editor', await page3.evaluate(() => document.querySelectorAll('.cm-lintRange-error, .cm-lint-marker-error').length > 0));
  await page3.screenshot({ path: path.join(out, '08-editor-error.png') });
  // Undo the typing; the preview then shows the built configuration.
  const original = fs.readFileSync(scenario, 'utf8');
  await page3.evaluate(text => { const v = window.__macromd.editor; v.dispatch({ changes: { from: 0, to: v.state.doc.length, insert: text } }); }, original);
  await page3.waitForFunction(() => document.getElementById('editor-status').textContent.startsWith('ok'), null, { timeout: 5000 }).catch(() => {});
  await page3.click('#preview-btn');
  await page3.waitForSelector('#preview-total');
  check('preview counts the particles', Number(await page3.textContent('#preview-total')) === file[0].n);
  await page3.screenshot({ path: path.join(out, '09-editor-preview.png') });

  // Run: saves, starts macromd run into runs/<name> beside the scenario, and switches to the
  // particle view, which follows the run until its last frame.
  await page3.click('#run-btn');
  await page3.waitForFunction(n => window.__macromd.frames.length === n && window.__macromd.loadedFrame >= 0,
    file.length, { timeout: 60000 }).catch(() => {});
  const runState = await page3.textContent('#run-state');
  check('Run starts the run beside the scenario', runState.includes(path.join(work, 'scenarios', 'runs', 'view-small')), runState);
  check('Run switches to the particle view of the new run',
    await page3.isVisible('#gl-canvas') && (await page3.evaluate(() => window.__macromd.frames.length)) === file.length &&
    Number(await page3.getAttribute('#particle-count', 'data-n')) === file[0].n);
  check('the run wrote its directory there', fs.existsSync(path.join(work, 'scenarios', 'runs', 'view-small', 'trajectory.extxyz')));
  await page3.screenshot({ path: path.join(out, '10-editor-run.png') });

  await context.close();
}

main().catch(e => { ++failed; console.log('FAIL ' + (e.stack || e)); }).finally(() => {
  for (const s of servers) s.kill('SIGTERM');
  fs.rmSync(work, { recursive: true, force: true });
  console.log(`screenshots in ${out}`);
  console.log(`${passed} passed, ${failed} failed`);
  process.exit(failed ? 1 : 0);
});
