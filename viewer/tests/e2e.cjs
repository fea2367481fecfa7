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

// Where the particles are drawn: the count of non-background pixels and their bounding box
// (canvas pixels), read from the canvas itself.
const drawnBox = page => page.evaluate(() => {
  const src = document.getElementById('gl-canvas');
  const c = document.createElement('canvas');
  c.width = src.width; c.height = src.height;
  const ctx = c.getContext('2d');
  ctx.drawImage(src, 0, 0);
  const d = ctx.getImageData(0, 0, c.width, c.height).data;
  let drawn = 0, x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
  for (let y = 0; y < c.height; ++y)
    for (let x = 0; x < c.width; ++x) {
      const k = 4 * (y * c.width + x);
      if (Math.abs(d[k] - 23) + Math.abs(d[k + 1] - 23) + Math.abs(d[k + 2] - 28) <= 30) continue;
      ++drawn; x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y);
    }
  return { drawn, x0, x1, y0, y1, width: c.width, height: c.height };
});

// Rows (canvas pixels) of the overlay's column x whose colour is within 40 (sum of RGB) of rgb;
// and the fraction of rows y0..y1 of column x that are.
const overlayRows = (page, x, rgb) => page.evaluate(([x, rgb]) => {
  const o = document.getElementById('overlay');
  const d = o.getContext('2d').getImageData(Math.round(x), 0, 1, o.height).data;
  const rows = [];
  for (let y = 0; y < o.height; ++y)
    if (d[4 * y + 3] > 128 && Math.abs(d[4 * y] - rgb[0]) + Math.abs(d[4 * y + 1] - rgb[1]) + Math.abs(d[4 * y + 2] - rgb[2]) < 40) rows.push(y);
  return rows;
}, [x, rgb]);

// Waits until the view rests (no camera move, scrub or play pending) and has drawn everything.
async function rest(page) {
  await page.waitForFunction(() => !window.__macromd.moving && window.__macromd.lastDraw && window.__macromd.lastDraw.full, null, { timeout: 10000 });
  await page.evaluate(() => new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r))));
}

const near = (a, b, tol) => Math.abs(a - b) <= tol;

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

  // Step forward and back, then play and pause.
  await page.click('#step-fwd');
  await page.waitForFunction(() => window.__macromd.loadedFrame === 1, null, { timeout: 5000 }).catch(() => {});
  check('> steps to the next frame', (await page.evaluate(() => window.__macromd.loadedFrame)) === 1 &&
    (await page.textContent('#frame-label')).includes(`frame 2 / ${file.length}, step 50`));
  await page.click('#step-back');
  await page.waitForFunction(() => window.__macromd.loadedFrame === 0, null, { timeout: 5000 }).catch(() => {});
  check('< steps back', (await page.evaluate(() => window.__macromd.loadedFrame)) === 0);
  await page.click('#play');
  const seen = await page.evaluate(() => new Promise(resolve => {
    const frames = new Set(), t0 = performance.now();
    const look = () => {
      frames.add(window.__macromd.loadedFrame);
      if (frames.size >= 4 || performance.now() - t0 > 8000) resolve([...frames]); else setTimeout(look, 10);
    };
    look();
  }));
  check('Play runs through the frames', seen.length >= 4 && (await page.textContent('#play')) === 'Pause', JSON.stringify(seen));
  await page.click('#play');
  await page.waitForFunction(() => !window.__macromd.playing && !window.__macromd.loading);
  const paused = await page.evaluate(() => window.__macromd.loadedFrame);
  await page.waitForTimeout(400);
  check('Pause stops on a frame', (await page.evaluate(() => window.__macromd.loadedFrame)) === paused &&
    (await page.textContent('#play')) === 'Play');
  await rest(page);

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

  // Colour by body: the slab and the tool in the palette's first two colours.
  await page.selectOption('#color-by', 'body');
  await page.waitForFunction(() => window.__macromd.colorBy === 'body');
  const byBody = await page.evaluate(() => {
    const c = window.__macromd.view.colors, b = window.__macromd.frame.data.body;
    const expect = [[31, 120, 181], [255, 128, 13]];
    let wrong = 0;
    for (let i = 0; i < b.length; ++i) if (c[3 * i] !== expect[b[i]][0] || c[3 * i + 1] !== expect[b[i]][1] || c[3 * i + 2] !== expect[b[i]][2]) ++wrong;
    return { wrong, legend: document.getElementById('colorbar').textContent };
  });
  check('colour by body', byBody.wrong === 0 && byBody.legend.includes('slab') && byBody.legend.includes('tool'), JSON.stringify(byBody));
  await page.selectOption('#color-by', 'column:potential_energy');
  await page.waitForFunction(() => window.__macromd.colorBy === 'column:potential_energy');

  // A fixed colour range: typed in, shown by the colour bar, and used: a range above every
  // value colours every particle with the map's bottom colour.
  const peMax = Math.max(...file[last].atoms.map((_, i) => Number(file[last].column('potential_energy', i)[0])));
  const fixed = [Math.ceil(peMax) + 1.25, Math.ceil(peMax) + 3.75];
  await page.uncheck('#auto-range');
  await page.fill('#range-min', String(fixed[0]));
  await page.fill('#range-max', String(fixed[1]));
  await page.press('#range-max', 'Enter');
  await page.$eval('#range-max', el => el.dispatchEvent(new Event('change')));
  const bar = await page.textContent('#colorbar');
  check('the colour bar shows the typed range', bar.includes(String(fixed[0])) && bar.includes(String(fixed[1])), bar);
  const uniform = await page.evaluate(() => {
    const c = window.__macromd.view.colors;
    for (let i = 0; i < c.length; i += 3) if (c[i] !== c[0] || c[i + 1] !== c[1] || c[i + 2] !== c[2]) return false;
    return [c[0], c[1], c[2]];
  });
  check('a range above every value gives every particle the bottom colour', uniform && uniform[0] === 68 && uniform[1] === 1 && uniform[2] === 83, JSON.stringify(uniform));
  await page.screenshot({ path: path.join(out, '03b-fixed-range.png') });
  await page.check('#auto-range');
  await page.waitForFunction(() => document.getElementById('range-min').disabled);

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

  // The analytic wall and the tool, drawn where they are: the lid as an orange line across the
  // box where the engine had it at the frame's step (thermo.csv's wall.lid.position; it moves
  // only in the stage that moves tools), and the tool's outline around its particles in the file.
  const thermoRows = fs.readFileSync(path.join(work, 'run', 'thermo.csv'), 'utf8').trim().split('\n').filter(l => !l.startsWith('#'));
  const thermoHead = thermoRows[0].split(',');
  const lastStep = await page.evaluate(() => window.__macromd.frame.step);
  const thermoAt = step => thermoRows.slice(1).map(l => l.split(',').map(Number)).find(r => r[thermoHead.indexOf('step')] === step);
  const wallY = thermoAt(lastStep)[thermoHead.indexOf('wall.lid.position')];
  const geo = await page.evaluate(([wallY, toolBox]) => {
    const v = window.__macromd.view, p = v.projector();
    // The tool's right edge: its label sits over the left one.
    return { wall: p(16.8, wallY, 0), wallAtStart: p(16.8, 27, 0), toolEdge: p(toolBox[1], 0.5 * (toolBox[2] + toolBox[3]), 0),
      toolTop: p(toolBox[1], toolBox[3], 0), toolBottom: p(toolBox[1], toolBox[2], 0) };
  }, [wallY, (() => {
    const rows = lastFrame.atoms.map((_, i) => i).filter(i => lastFrame.column('group', i)[0] === 'tool');
    const xs = rows.map(i => Number(lastFrame.column('pos', i)[0])), ys = rows.map(i => Number(lastFrame.column('pos', i)[1]));
    return [Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)];
  })()]);
  const orange = await overlayRows(page, geo.wall[0], [245, 166, 35]);
  check('the moving wall is drawn at its position at the frame\'s time', orange.some(y => near(y, geo.wall[1], 2)) &&
    !orange.some(y => near(y, geo.wallAtStart[1], 1)), `rows ${orange} expected ${geo.wall[1].toFixed(1)}, not ${geo.wallAtStart[1].toFixed(1)}`);
  const blue = await overlayRows(page, geo.toolEdge[0], [153, 187, 238]);
  const along = blue.filter(y => y >= geo.toolTop[1] - 1 && y <= geo.toolBottom[1] + 1).length;
  check('the tool\'s outline is drawn around its particles', along >= 0.3 * (geo.toolBottom[1] - geo.toolTop[1]) &&
    !blue.some(y => y < geo.toolTop[1] - 3 || y > geo.toolBottom[1] + 3), `${along} rows of ${(geo.toolBottom[1] - geo.toolTop[1]).toFixed(0)}`);

  // Zoom about the cursor: the wheel scales the picture about the point under it.
  await rest(page);
  const box0 = await drawnBox(page);
  const vp = await page.locator('#gl-canvas').boundingBox();
  const cursor = { x: vp.x + 0.5 * vp.width, y: vp.y + 0.4 * vp.height };
  const scale0 = await page.evaluate(() => window.__macromd.view.camera.scale);
  await page.mouse.move(cursor.x, cursor.y);
  await page.mouse.wheel(0, -200);
  await page.waitForFunction(s0 => window.__macromd.view.camera.scale > s0, scale0);
  await rest(page);
  const zoomFactor = (await page.evaluate(() => window.__macromd.view.camera.scale)) / scale0;
  const box1 = await drawnBox(page);
  const cx = cursor.x - vp.x, cy = cursor.y - vp.y;
  const expectY0 = cy + zoomFactor * (box0.y0 - cy), expectY1 = cy + zoomFactor * (box0.y1 - cy);
  check('the wheel zooms in', near(zoomFactor, Math.exp(0.3), 0.05), String(zoomFactor));
  check('zooming keeps the point under the cursor', near(box1.y0, expectY0, 4 * zoomFactor) && near(box1.y1, Math.min(expectY1, box1.height - 1), 4 * zoomFactor),
    `${JSON.stringify(box1)} expected y ${expectY0.toFixed(0)}..${expectY1.toFixed(0)}`);
  await page.screenshot({ path: path.join(out, '04b-zoomed.png') });

  // Pan: dragging moves the picture with the mouse.
  await page.mouse.move(cursor.x, cursor.y);
  await page.mouse.down();
  await page.mouse.move(cursor.x + 20, cursor.y - 30, { steps: 4 });
  await page.mouse.move(cursor.x + 40, cursor.y - 60, { steps: 4 });
  await page.mouse.up();
  await rest(page);
  const box2 = await drawnBox(page);
  check('dragging pans the picture', near(box2.y0, box1.y0 - 60, 2) && (box1.y1 < box1.height - 1 ? near(box2.y1, box1.y1 - 60, 2) : true) &&
    (box1.x0 > 0 ? near(box2.x0, box1.x0 + 40, 2) : true), `${JSON.stringify(box1)} -> ${JSON.stringify(box2)}`);
  check('a drag is not a pick', await page.evaluate(() => window.__macromd.pickedInfo !== null));
  await page.screenshot({ path: path.join(out, '04c-panned.png') });

  // PNG: the download is a PNG of the canvas's size, and shows the particles and the wall.
  await page.click('#reset-view');
  await rest(page);
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#screenshot')]);
  const png = fs.readFileSync(await download.path());
  fs.writeFileSync(path.join(out, '04d-download.png'), png);
  const size = await page.evaluate(() => [document.getElementById('gl-canvas').width, document.getElementById('gl-canvas').height]);
  const isPng = png.subarray(0, 8).equals(Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a])) && png.toString('latin1', 12, 16) === 'IHDR';
  check('PNG saves a PNG file of the canvas size', isPng && png.readUInt32BE(16) === size[0] && png.readUInt32BE(20) === size[1] &&
    download.suggestedFilename() === `macromd-frame-${lastStep}.png`, `${download.suggestedFilename()} ${png.readUInt32BE(16)}x${png.readUInt32BE(20)} vs ${size}`);
  const pngDrawn = await page.evaluate(async src => {
    const i = new Image(); await new Promise(r => { i.onload = r; i.src = src; });
    const c = document.createElement('canvas'); c.width = i.width; c.height = i.height;
    const x = c.getContext('2d'); x.drawImage(i, 0, 0);
    const d = x.getImageData(0, 0, c.width, c.height).data;
    let n = 0, orange = 0;
    for (let k = 0; k < d.length; k += 4) {
      if (Math.abs(d[k] - 23) + Math.abs(d[k + 1] - 23) + Math.abs(d[k + 2] - 28) > 30) ++n;
      if (Math.abs(d[k] - 245) + Math.abs(d[k + 1] - 166) + Math.abs(d[k + 2] - 35) < 40) ++orange;
    }
    return { fraction: n / (d.length / 4), orange };
  }, 'data:image/png;base64,' + png.toString('base64'));
  check('the PNG shows the particles and the overlay', pngDrawn.fraction > 0.05 && pngDrawn.orange > 100, JSON.stringify(pngDrawn));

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
  // Velocity arrows: white strokes over the map (viridis has no white), gone when unticked.
  const white = () => page.evaluate(() => {
    const c = document.getElementById('field-canvas'), d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let k = 0; k < d.length; k += 4) if (d[k] > 240 && d[k + 1] > 240 && d[k + 2] > 240) ++n;
    return n;
  });
  const withArrows = await white();
  await page.uncheck('#field-arrows');
  const withoutArrows = await white();
  check('velocity arrows drawn on the field map', withArrows > 200 && withoutArrows === 0, `${withArrows} white pixels with, ${withoutArrows} without`);
  await page.check('#field-arrows');
  // Another window: the first one (the slab still at rest) is loaded and drawn differently.
  const mapPixels = () => page.evaluate(() => document.getElementById('field-canvas').toDataURL());
  const lastMap = await mapPixels();
  const firstWindow = await page.$eval('#field-window', el => el.options[0].value);
  await page.selectOption('#field-window', firstWindow);
  await page.waitForFunction(s => window.__macromd.fields.window && String(window.__macromd.fields.window.step) === s, firstWindow, { timeout: 5000 }).catch(() => {});
  check('another field window is loaded and drawn', (await page.evaluate(() => String(window.__macromd.fields.window.step))) === firstWindow &&
    (await mapPixels()) !== lastMap);

  // Thermo: every row, two columns chosen, stages marked.
  await page.click('#tabs button[data-tab=thermo]');
  await page.waitForSelector('#thermo-plot .uplot');
  const rows = await page.getAttribute('#thermo-plot', 'data-rows');
  check('thermo rows plotted', rows === '16', rows);
  await page.check('#thermo-columns input[value=temperature]');
  const series = await page.getAttribute('#thermo-plot', 'data-series');
  check('several columns on one plot', series.split(',').length >= 2 && series.includes('temperature'), series);
  // Stage boundaries: a dashed grey line down the plot at the start of 'press' (t = 0.5).
  const marks = await page.evaluate(() => {
    const u = window.__macromd.thermo.uplot, b = u.bbox;
    const greyRows = t => {
      const x = Math.round(u.valToPos(t, 'x', true));
      const d = u.ctx.getImageData(x, b.top, 1, b.height).data;
      let n = 0;
      for (let k = 0; k < d.length; k += 4) if (Math.abs(d[k] - 170) + Math.abs(d[k + 1] - 170) + Math.abs(d[k + 2] - 170) < 30) ++n;
      return n / b.height;
    };
    return { at: Math.max(greyRows(0.5), greyRows(0.5 + 1e-9)), away: greyRows(0.9) };
  });
  check('stage boundaries marked on the plot', marks.at > 0.3 && marks.away < 0.1, JSON.stringify(marks));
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

  // A small 3D run: rotation by dragging, the slab slice, and the level of detail (a fixed
  // subset of 100 particles, `?lod=100`, while the view moves; all of them once it rests).
  execFileSync(binary, ['run', path.join(source, 'tests/app/data/view/small-3d.toml'), '--out', path.join(work, 'run3d'), '--quiet']);
  const file3 = readExtxyz(path.join(work, 'run3d', 'trajectory.extxyz'));
  const url3 = await serve(path.join(work, 'run3d'));
  const page4 = page;  // the main page is done with: a new tab would cost a new renderer
  await page4.goto(url3 + (url3.includes('?') ? '&' : '?') + 'lod=100');
  await page4.waitForFunction(() => window.__macromd.ready && window.__macromd.loadedFrame === 0, null, { timeout: 20000 });
  await rest(page4);
  const n3 = file3[0].n;
  check('3D run drawn', (await drawnBox(page4)).drawn > 1000 && (await page4.evaluate(() => window.__macromd.lastDraw.count)) === n3);
  // The drawn picture must be where the camera projects the particles, before and after a turn.
  const projectedBox = () => page4.evaluate(() => {
    const v = window.__macromd.view, p = v.projector(), pos = window.__macromd.frame.data.position;
    let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
    for (let i = 0; i < window.__macromd.frame.n; ++i) {
      const q = p(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]);
      x0 = Math.min(x0, q[0]); x1 = Math.max(x1, q[0]); y0 = Math.min(y0, q[1]); y1 = Math.max(y1, q[1]);
    }
    return { x0, x1, y0, y1, r: v.pointSize() / 2 };
  });
  const fits = (d, p) => near(d.x0, p.x0, p.r + 2) && near(d.x1, p.x1, p.r + 2) && near(d.y0, p.y0, p.r + 2) && near(d.y1, p.y1, p.r + 2);
  const before3 = await drawnBox(page4), proj0 = await projectedBox();
  const image0 = await page4.evaluate(() => window.__macromd.view.screenshot());
  check('3D picture is where the camera puts the particles', fits(before3, proj0), `${JSON.stringify(before3)} vs ${JSON.stringify(proj0)}`);
  const yaw0 = await page4.evaluate(() => window.__macromd.view.camera.yaw);
  const vp3 = await page4.locator('#gl-canvas').boundingBox();
  await page4.mouse.move(vp3.x + 300, vp3.y + 300);
  await page4.mouse.down();
  for (let k = 1; k <= 8; ++k) await page4.mouse.move(vp3.x + 300 + 10 * k, vp3.y + 300);
  // Still holding the button: the view is moving and its last draw was the subset.
  const during = await page4.waitForFunction(() => window.__macromd.moving && window.__macromd.lastDraw.count === 100, null, { timeout: 5000 })
    .then(() => true, () => false);
  const lastWhileMoving = await page4.evaluate(() => window.__macromd.lastDraw);
  await page4.mouse.up();
  check('a moving view draws the level-of-detail subset', during && !lastWhileMoving.full, JSON.stringify(lastWhileMoving));
  await rest(page4);
  const yaw1 = await page4.evaluate(() => window.__macromd.view.camera.yaw);
  const after3 = await drawnBox(page4), proj1 = await projectedBox();
  check('dragging rotates the 3D view', near(yaw1 - yaw0, 0.8, 1e-6), String(yaw1 - yaw0));
  check('the rotated picture is where the camera puts the particles', fits(after3, proj1) &&
    (await page4.evaluate(() => window.__macromd.view.screenshot())) !== image0, `${JSON.stringify(after3)} vs ${JSON.stringify(proj1)}`);
  check('the view at rest draws every particle', await page4.evaluate(n => window.__macromd.lastDraw.full && window.__macromd.lastDraw.count === n, n3));
  await page4.screenshot({ path: path.join(out, '11-3d-rotated.png') });
  // Slab: looking down z (no turn), a slab normal to x (centre 0.5, width 0.2 of the box: x in
  // [5.6, 8.4]) leaves only the particles in it, drawn where they are.
  await page4.evaluate(() => { const c = window.__macromd.view.camera; c.yaw = 0; c.pitch = 0; });
  await page4.selectOption('#slab-axis', '0');
  await page4.$eval('#slab-width', el => { el.value = '0.2'; el.dispatchEvent(new Event('input')); });
  await page4.check('#slab-on');
  await page4.$eval('#slab-on', el => el.dispatchEvent(new Event('input')));
  await rest(page4);
  const slabBox = await drawnBox(page4);
  const expected = await page4.evaluate(rows => {
    const v = window.__macromd.view, p = v.projector();
    const xs = rows.filter(x => x >= 5.6 && x <= 8.4);
    return { x0: p(Math.min(...xs), 0, 0)[0], x1: p(Math.max(...xs), 0, 0)[0], r: v.pointSize() / 2, inside: xs.length };
  }, file3[0].atoms.map((_, i) => Number(file3[0].column('pos', i)[0])));
  check('the slab shows only the particles inside it', expected.inside > 0 && expected.inside < n3 &&
    near(slabBox.x0, expected.x0, expected.r + 2) && near(slabBox.x1, expected.x1, expected.r + 2) && slabBox.drawn < after3.drawn,
    `${JSON.stringify(slabBox)} vs ${JSON.stringify(expected)}`);
  await page4.screenshot({ path: path.join(out, '12-3d-slab.png') });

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
  const previewDrawn = await page3.evaluate(() => {
    const c = document.getElementById('preview-canvas'), d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let k = 0; k < d.length; k += 4) if (d[k + 3] > 0 && d[k] + d[k + 1] + d[k + 2] > 120) ++n;
    return n / (d.length / 4);
  });
  check('preview draws the configuration', previewDrawn > 0.05, String(previewDrawn));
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
