// The scenario editor (the paper's XEDS): TOML with highlighting, the binary's own validator's
// first error shown at its line and column as the user types, a preview of the built initial
// configuration, save next to the original, and run.
import { EditorView, basicSetup } from 'codemirror';
import { StreamLanguage } from '@codemirror/language';
import { toml } from '@codemirror/legacy-modes/mode/toml';
import { linter, lintGutter } from '@codemirror/lint';
import { getJson, post, parsePacket } from './api.js';
import { palette } from './colors.js';

export class ScenarioEditorView {
  constructor(els, onRun) {
    this.els = els;
    this.onRun = onRun;
    this.lastErrors = [];
  }

  async open() {
    const s = await getJson('/api/scenario');
    this.els.file.textContent = s.folder + '/';
    this.els.saveName.value = s.name;
    const validate = linter(async view => {
      const text = view.state.doc.toString();
      const result = await (await post('/api/validate', text)).json();
      this.lastErrors = result.errors;
      this.showStatus(result);
      const doc = view.state.doc;
      return result.errors.map(e => {
        const line = doc.line(Math.min(Math.max(1, e.line || 1), doc.lines));
        const from = Math.min(line.from + Math.max(0, (e.column || 1) - 1), line.to);
        return { from, to: Math.min(line.to, from + 1),
          severity: 'error', message: e.message + (e.hint ? ` (${e.hint})` : '') };
      });
    }, { delay: 300 });
    this.view = new EditorView({
      doc: s.text,
      extensions: [basicSetup, StreamLanguage.define(toml), lintGutter(), validate],
      parent: this.els.editor,
    });
    this.els.save.addEventListener('click', () => this.save());
    this.els.preview.addEventListener('click', () => this.preview());
    this.els.run.addEventListener('click', () => this.run());
    window.__macromd.editor = this.view;
  }

  showStatus(result) {
    const st = this.els.status;
    if (result.ok) {
      st.textContent = 'ok: the scenario is valid';
      st.dataset.line = '';
      st.dataset.column = '';
    } else {
      const e = result.errors[0];
      st.textContent = e.formatted || e.message;
      st.dataset.line = e.line;
      st.dataset.column = e.column;
    }
  }

  text() { return this.view.state.doc.toString(); }

  async save() {
    try {
      const res = await (await post('/api/save?name=' + encodeURIComponent(this.els.saveName.value), this.text())).json();
      this.els.runState.textContent = 'saved ' + res.saved;
    } catch (e) {
      this.els.runState.textContent = 'not saved: ' + e.message;
    }
  }

  async preview() {
    const res = await post('/api/preview', this.text());
    const type = res.headers.get('Content-Type') || '';
    if (type.startsWith('application/json')) {
      this.showStatus(await res.json());
      return;
    }
    const p = parsePacket(await res.arrayBuffer());
    this.els.bodies.innerHTML = '<tr><th>body</th><th>role</th><th>particles</th></tr>' +
      p.bodies.map(b => `<tr><td>${b.name}</td><td>${b.role}</td><td>${b.particles}</td></tr>`).join('') +
      `<tr><td><b>total</b></td><td></td><td id="preview-total">${p.n}</td></tr>`;
    const c = this.els.canvas, ctx = c.getContext('2d');
    ctx.fillStyle = '#111'; ctx.fillRect(0, 0, c.width, c.height);
    const lo = p.box.lo, hi = p.box.hi;
    const s = Math.min(c.width / (hi[0] - lo[0]), c.height / (hi[1] - lo[1]));
    const pos = p.data.position, body = p.data.body;
    for (let i = 0; i < p.n; ++i) {
      const col = palette[body[i] % palette.length];
      ctx.fillStyle = `rgb(${col.map(x => Math.round(x * 255)).join(',')})`;
      ctx.fillRect((pos[3 * i] - lo[0]) * s, c.height - (pos[3 * i + 1] - lo[1]) * s, Math.max(1, s), Math.max(1, s));
    }
  }

  async run() {
    await this.save();
    try {
      const r = await (await post('/api/run', '')).json();
      this.els.runState.textContent = 'running into ' + r.run_dir;
      this.onRun(r.run_dir);
    } catch (e) {
      this.els.runState.textContent = 'not started: ' + e.message;
    }
  }
}
