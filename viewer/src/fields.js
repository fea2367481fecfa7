// The field view (the paper's PICASSO): one window of a grid field output as a heat map, with
// velocity arrows, a probe at the cursor and a profile along a drawn line (uPlot).
import uPlot from 'uplot';
import { getJson, getPacket } from './api.js';
import { viridis, finiteRange, drawColorbar, fmt } from './colors.js';

export class FieldView {
  constructor(els) {
    this.els = els;
    this.window = null;
    this.slice = 0;
    this.line = null;
    els.canvas.addEventListener('mousemove', e => this.probe(e));
    els.canvas.addEventListener('mousedown', e => {
      if (!els.line.checked || !this.window) return;
      this.line = { a: this.world(e), b: this.world(e) };
      this.dragging = true;
    });
    els.canvas.addEventListener('mouseup', e => {
      if (!this.dragging) return;
      this.dragging = false;
      this.line.b = this.world(e);
      this.draw();
      this.profile();
    });
    for (const el of [els.name, els.arrows]) el.addEventListener('change', () => { this.draw(); this.profile(); });
    els.output.addEventListener('change', () => this.fillWindows());
    els.window.addEventListener('change', () => this.load());
  }

  async refresh() {
    const index = await getJson('/api/fields');
    this.index = index.outputs;
    const names = Object.keys(this.index);
    const current = this.els.output.value;
    this.els.output.innerHTML = names.map(n => `<option>${n}</option>`).join('');
    if (names.includes(current)) this.els.output.value = current;
    if (!names.length) {
      this.els.probe.textContent = 'this run has no [[output.field]] windows (yet)';
      return;
    }
    await this.fillWindows(true);
  }

  async fillWindows(keep) {
    const windows = this.index[this.els.output.value] || [];
    const current = this.els.window.value;
    this.els.window.innerHTML = windows.map(w => `<option value="${w.step}">step ${w.step} (t = ${fmt(w.time)})</option>`).join('');
    if (keep && windows.some(w => String(w.step) === current)) this.els.window.value = current;
    else if (windows.length) this.els.window.value = windows[windows.length - 1].step;
    if (!keep || !this.window || String(this.window.step) !== this.els.window.value) await this.load();
  }

  async load() {
    if (!this.els.window.value) return;
    this.window = await getPacket(`/api/field/${encodeURIComponent(this.els.output.value)}/${this.els.window.value}`);
    const fields = this.window.fields.slice();
    if (this.window.data.velocity_x) fields.push('speed');
    const current = this.els.name.value;
    this.els.name.innerHTML = fields.map(f => `<option>${f}</option>`).join('');
    this.els.name.value = fields.includes(current) ? current : (fields.includes('number_density') ? 'number_density' : fields[0]);
    const w = this.window;
    if (w.dimension === 3) {
      this.els.slice.innerHTML = `z layer <input type="range" min="0" max="${w.cells[2] - 1}" value="${Math.floor(w.cells[2] / 2)}">`;
      const input = this.els.slice.querySelector('input');
      this.slice = Number(input.value);
      input.addEventListener('input', () => { this.slice = Number(input.value); this.draw(); });
    } else {
      this.els.slice.innerHTML = '';
      this.slice = 0;
    }
    this.draw();
    this.profile();
  }

  values(name) {
    const d = this.window.data;
    if (name !== 'speed') return d[name];
    const out = new Float32Array(d.velocity_x.length);
    for (let k = 0; k < out.length; ++k) out[k] = Math.hypot(d.velocity_x[k], d.velocity_y[k], d.velocity_z ? d.velocity_z[k] : 0);
    return out;
  }

  // Map geometry: the box fitted into the canvas with y up.
  geometry() {
    const w = this.window, c = this.els.canvas;
    const len = [w.hi[0] - w.lo[0], w.hi[1] - w.lo[1]];
    const s = Math.min(c.width / len[0], c.height / len[1]);
    return { s, ox: (c.width - s * len[0]) / 2, oy: (c.height + s * len[1]) / 2 };
  }
  world(e) {
    const r = this.els.canvas.getBoundingClientRect();
    const x = (e.clientX - r.left) * this.els.canvas.width / r.width, y = (e.clientY - r.top) * this.els.canvas.height / r.height;
    const g = this.geometry();
    return [this.window.lo[0] + (x - g.ox) / g.s, this.window.lo[1] + (g.oy - y) / g.s];
  }
  cellAt(p) {
    const w = this.window;
    const i = Math.floor((p[0] - w.lo[0]) / w.cell_size[0]), j = Math.floor((p[1] - w.lo[1]) / w.cell_size[1]);
    if (i < 0 || j < 0 || i >= w.cells[0] || j >= w.cells[1]) return -1;
    return i + w.cells[0] * (j + w.cells[1] * this.slice);
  }

  draw() {
    const w = this.window;
    if (!w) return;
    const ctx = this.els.canvas.getContext('2d');
    const c = this.els.canvas;
    ctx.fillStyle = '#111'; ctx.fillRect(0, 0, c.width, c.height);
    const name = this.els.name.value, values = this.values(name);
    const [nx, ny] = w.cells, base = nx * ny * this.slice;
    const layer = values.subarray ? values.subarray(base, base + nx * ny) : values;
    const range = finiteRange(layer);
    const g = this.geometry();
    const cw = w.cell_size[0] * g.s, ch = w.cell_size[1] * g.s;
    for (let j = 0; j < ny; ++j)
      for (let i = 0; i < nx; ++i) {
        const v = layer[i + nx * j];
        if (Number.isNaN(v)) continue;
        const col = viridis((v - range[0]) / (range[1] - range[0]));
        ctx.fillStyle = `rgb(${Math.round(col[0] * 255)},${Math.round(col[1] * 255)},${Math.round(col[2] * 255)})`;
        ctx.fillRect(g.ox + i * cw, g.oy - (j + 1) * ch, Math.ceil(cw), Math.ceil(ch));
      }
    if (this.els.arrows.checked && w.data.velocity_x) {
      const vx = w.data.velocity_x, vy = w.data.velocity_y;
      let vmax = 0;
      for (let k = base; k < base + nx * ny; ++k) if (Number.isFinite(vx[k])) vmax = Math.max(vmax, Math.hypot(vx[k], vy[k]));
      const step = Math.max(1, Math.round(Math.max(nx, ny) / 30));
      ctx.strokeStyle = '#fff'; ctx.lineWidth = 1;
      const L = step * Math.min(cw, ch) * 0.9;
      for (let j = 0; j < ny; j += step)
        for (let i = 0; i < nx; i += step) {
          const k = base + i + nx * j;
          if (!Number.isFinite(vx[k]) || vmax === 0) continue;
          const x0 = g.ox + (i + 0.5) * cw, y0 = g.oy - (j + 0.5) * ch;
          const dx = vx[k] / vmax * L, dy = -vy[k] / vmax * L;
          ctx.beginPath(); ctx.moveTo(x0, y0); ctx.lineTo(x0 + dx, y0 + dy);
          const a = Math.atan2(dy, dx), hl = Math.min(6, 0.35 * Math.hypot(dx, dy));
          ctx.lineTo(x0 + dx - hl * Math.cos(a - 0.4), y0 + dy - hl * Math.sin(a - 0.4));
          ctx.moveTo(x0 + dx, y0 + dy);
          ctx.lineTo(x0 + dx - hl * Math.cos(a + 0.4), y0 + dy - hl * Math.sin(a + 0.4));
          ctx.stroke();
        }
    }
    if (this.line) {
      const toCanvas = p => [g.ox + (p[0] - w.lo[0]) * g.s, g.oy - (p[1] - w.lo[1]) * g.s];
      const a = toCanvas(this.line.a), b = toCanvas(this.line.b);
      ctx.strokeStyle = '#f33'; ctx.lineWidth = 2;
      ctx.beginPath(); ctx.moveTo(a[0], a[1]); ctx.lineTo(b[0], b[1]); ctx.stroke();
    }
    drawColorbar(this.els.colorbar, { range, label: name });
  }

  probe(e) {
    if (!this.window) return;
    const p = this.world(e);
    if (this.dragging) { this.line.b = p; this.draw(); }
    const k = this.cellAt(p);
    if (k < 0) { this.els.probe.textContent = 'outside the box'; return; }
    const lines = [`x = ${fmt(p[0])}, y = ${fmt(p[1])} (cell ${k})`];
    for (const name of this.window.fields) lines.push(`${name} = ${fmt(this.window.data[name][k])}`);
    this.els.probe.textContent = lines.join('\n');
  }

  profile() {
    if (!this.line || !this.window) return;
    const name = this.els.name.value, values = this.values(name);
    const n = 200, xs = [], ys = [];
    const [a, b] = [this.line.a, this.line.b], len = Math.hypot(b[0] - a[0], b[1] - a[1]);
    for (let k = 0; k < n; ++k) {
      const t = k / (n - 1);
      const cell = this.cellAt([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]);
      xs.push(t * len);
      ys.push(cell < 0 || Number.isNaN(values[cell]) ? null : values[cell]);
    }
    this.els.profile.innerHTML = '';
    this.profilePlot = new uPlot({
      width: 420, height: 260, title: `${name} along the line`,
      scales: { x: { time: false } },
      series: [{ label: 'distance' }, { label: name, stroke: '#6cf' }],
    }, [xs, ys], this.els.profile);
    this.lastProfile = { xs, ys };
  }
}
