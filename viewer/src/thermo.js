// The thermo view: every thermo.csv column against time, several on one plot, stage
// boundaries as dashed vertical lines.
import uPlot from 'uplot';
import { getJson } from './api.js';
import { palette } from './colors.js';

export class ThermoView {
  constructor(els) {
    this.els = els;
    this.selected = new Set();
  }

  async refresh() {
    const t = await getJson('/api/thermo');
    this.data = t;
    const cols = t.columns;
    if (!cols.length) { this.els.plot.textContent = t.error || 'no thermo rows yet'; return; }
    if (!this.selected.size)
      for (const c of ['total_energy', 'kinetic_energy', 'potential_energy', 'temperature'])
        if (cols.includes(c) && this.selected.size < 2) this.selected.add(c);
    if (!this.selected.size && cols.length > 2) this.selected.add(cols[2]);
    if (this.els.columns.dataset.columns !== cols.join(',')) {
      this.els.columns.dataset.columns = cols.join(',');
      this.els.columns.innerHTML = cols.filter(c => c !== 'time').map(c =>
        `<label><input type="checkbox" value="${c}" ${this.selected.has(c) ? 'checked' : ''}>${c}</label>`).join('');
      for (const box of this.els.columns.querySelectorAll('input'))
        box.addEventListener('change', () => {
          if (box.checked) this.selected.add(box.value); else this.selected.delete(box.value);
          this.plot();
        });
    }
    this.plot();
  }

  plot() {
    const t = this.data, cols = t.columns;
    const time = t.values[cols.indexOf('time')] || t.values[0];
    const chosen = [...this.selected].filter(c => cols.includes(c));
    const stages = t.stages || [];
    const series = [{ label: 'time' }, ...chosen.map((c, k) => ({
      label: c, stroke: `rgb(${palette[k % palette.length].map(x => Math.round(x * 255)).join(',')})`, width: 1.5 }))];
    const data = [time, ...chosen.map(c => t.values[cols.indexOf(c)])];
    this.els.plot.innerHTML = '';
    const width = Math.max(400, this.els.plot.clientWidth - 20);
    this.uplot = new uPlot({
      width, height: Math.max(300, this.els.plot.clientHeight - 80),
      scales: { x: { time: false } },
      axes: [{ stroke: '#ccc', label: 'time (tau)' }, { stroke: '#ccc' }],
      series,
      hooks: {
        draw: [u => {
          const ctx = u.ctx;
          ctx.save();
          ctx.strokeStyle = '#aaa'; ctx.fillStyle = '#ccc'; ctx.setLineDash([5, 5]);
          ctx.font = `${11 * devicePixelRatio}px sans-serif`;
          for (const s of stages) {
            const x = u.valToPos(s.time, 'x', true);
            ctx.beginPath(); ctx.moveTo(x, u.bbox.top); ctx.lineTo(x, u.bbox.top + u.bbox.height); ctx.stroke();
            ctx.fillText(s.name, x + 4, u.bbox.top + 12 * devicePixelRatio);
          }
          ctx.restore();
        }],
      },
    }, data, this.els.plot);
    this.els.plot.dataset.series = chosen.join(',');
    this.els.plot.dataset.rows = String(time ? time.length : 0);
  }
}
