// The particle view: point sprites through WebGL (regl), or Canvas 2D where WebGL is not to be
// had. An orthographic camera: pan and zoom in 2D, and rotation in 3D; a slab along one axis;
// the box, analytic walls and tool outlines drawn on an overlay; CPU picking.
//
// Level of detail: while the camera moves, a frame is scrubbed or the run plays (`moving`), only
// a fixed random subset of the particles is drawn, sized so that one draw takes about
// `targetMs`; the whole set is drawn when the view rests. The subset's size comes from the
// measured time of the last full draw, so a GPU that draws everything fast enough never
// subsets. Positions and colours are uploaded once per frame and colouring, never per camera move.
import createREGL from 'regl';
import { palette, viridisTable, finiteRange } from './colors.js';

const vert = `
precision highp float;
attribute vec3 position;
attribute vec3 color;
uniform mat4 mvp;
uniform float pointSize;
uniform vec3 slabAxis;
uniform vec2 slab;
uniform float useSlab;
varying vec3 vColor;
void main() {
  vColor = color;
  float s = dot(position, slabAxis);
  gl_Position = mvp * vec4(position, 1.0);
  if (useSlab > 0.5 && (s < slab.x || s > slab.y)) gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
  gl_PointSize = pointSize;
}`;
const frag = `
precision mediump float;
varying vec3 vColor;
void main() {
  vec2 c = gl_PointCoord * 2.0 - 1.0;
  float r2 = dot(c, c);
  if (r2 > 1.0) discard;
  gl_FragColor = vec4(vColor * (1.0 - 0.3 * r2), 1.0);
}`;

export const background = [0.09, 0.09, 0.11];

export class ParticleView {
  constructor(canvas, overlay, { forceCanvas = false } = {}) {
    this.canvas = canvas;
    this.overlay = overlay;
    this.frame = null;
    this.colors = null;
    this.camera = { center: [0, 0, 0], scale: 1, yaw: 0, pitch: 0 };
    this.slab = { on: false, axis: 2, center: 0.5, width: 0.2 };
    this.picked = null;
    // Level of detail (see the top): `budget` fixes the subset's size (tests, `?lod=N`), else it
    // follows from `fullMs`, the last full draw's time.
    this.moving = false;
    this.lod = { targetMs: 50, minCount: 20000, budget: null, fullMs: null, subset: null, subsetN: 0 };
    this.lastDraw = null;
    this.renderer = 'canvas2d';
    this.rendererNote = '';
    if (!forceCanvas) {
      try {
        this.regl = createREGL({ canvas, attributes: { preserveDrawingBuffer: true, antialias: false },
          optionalExtensions: ['OES_element_index_uint'] });
        this.renderer = 'webgl';
        this.positionBuffer = this.regl.buffer({ usage: 'dynamic', type: 'float', length: 12 });
        this.colorBuffer = this.regl.buffer({ usage: 'dynamic', type: 'uint8', length: 3 });
        this.subsetElements = this.regl.elements({ primitive: 'points', type: 'uint32', length: 4, usage: 'static' });
        const drawSpec = {
          vert, frag,
          attributes: {
            position: { buffer: this.positionBuffer, size: 3 },
            color: { buffer: this.colorBuffer, size: 3, normalized: true },
          },
          uniforms: {
            mvp: this.regl.prop('mvp'), pointSize: this.regl.prop('pointSize'),
            slabAxis: this.regl.prop('slabAxis'), slab: this.regl.prop('slab'),
            useSlab: this.regl.prop('useSlab'),
          },
          count: this.regl.prop('count'),
          primitive: 'points',
          depth: { enable: this.regl.prop('depth') },
        };
        this.draw = this.regl(drawSpec);
        if (this.regl.hasExtension('OES_element_index_uint'))
          this.drawSubset = this.regl({ ...drawSpec, elements: this.subsetElements });
        const range = this.regl._gl.getParameter(this.regl._gl.ALIASED_POINT_SIZE_RANGE);
        this.maxPointSize = range ? range[1] : 64;
      } catch (e) {
        this.regl = null;
        this.renderer = 'canvas2d';
        this.rendererNote = 'WebGL is not available here (' + e.message.split('\n')[0] + '): drawing with Canvas 2D, which is slower';
      }
    } else {
      this.rendererNote = 'Canvas 2D renderer (asked for)';
    }
    if (!this.regl) this.ctx = canvas.getContext('2d');
  }

  setScene(scene) {
    this.scene = scene;
    this.dimension = scene.dimension;
    this.resetView();
  }

  resize() {
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(this.canvas.clientWidth * dpr));
    const h = Math.max(1, Math.round(this.canvas.clientHeight * dpr));
    const changed = this.canvas.width !== w || this.canvas.height !== h;
    for (const c of [this.canvas, this.overlay])
      if (c.width !== w || c.height !== h) { c.width = w; c.height = h; }
    this.dpr = dpr;
    // Until the user moves the camera, the view keeps the box fitted to the canvas.
    if (changed && this.scene && !this.userMoved) this.fit();
  }

  resetView() {
    this.userMoved = false;
    this.resize();
    this.fit();
  }

  fit() {
    const lo = this.scene.box.lo, hi = this.scene.box.hi;
    const c = [0, 0, 0], len = [1, 1, 1];
    for (let d = 0; d < this.dimension; ++d) { c[d] = 0.5 * (lo[d] + hi[d]); len[d] = hi[d] - lo[d]; }
    this.camera.center = c;
    const w = this.canvas.width, h = this.canvas.height;
    const extent = this.dimension === 3 ? Math.hypot(len[0], len[1], len[2]) : Math.max(len[0] / w * h, len[1]);
    this.camera.scale = 0.92 * (this.dimension === 3 ? Math.min(w, h) / extent : Math.min(w / len[0], h / len[1]));
    this.camera.yaw = this.dimension === 3 ? -0.5 : 0;
    this.camera.pitch = this.dimension === 3 ? 0.35 : 0;
    this.zRange = Math.hypot(len[0], len[1], len[2]) + 1;
  }

  // Rows of the rotation R = Rx(pitch) Ry(yaw).
  rotation() {
    const { yaw, pitch } = this.camera;
    const cy = Math.cos(yaw), sy = Math.sin(yaw), cp = Math.cos(pitch), sp = Math.sin(pitch);
    return [[cy, 0, sy], [sp * sy, cp, -sp * cy], [-cp * sy, sp, cp * cy]];
  }

  mvp() {
    const R = this.rotation(), c = this.camera.center;
    const sx = 2 * this.camera.scale / this.canvas.width, sy = 2 * this.camera.scale / this.canvas.height;
    const zr = this.zRange;
    const dot = (r) => r[0] * c[0] + r[1] * c[1] + r[2] * c[2];
    return [
      sx * R[0][0], sy * R[1][0], -R[2][0] / zr, 0,
      sx * R[0][1], sy * R[1][1], -R[2][1] / zr, 0,
      sx * R[0][2], sy * R[1][2], -R[2][2] / zr, 0,
      -sx * dot(R[0]), -sy * dot(R[1]), dot(R[2]) / zr, 1];
  }

  // World -> canvas pixels (device pixels) and view depth (larger is nearer).
  projector() {
    const R = this.rotation(), c = this.camera.center, s = this.camera.scale;
    const w2 = this.canvas.width / 2, h2 = this.canvas.height / 2;
    return (x, y, z) => {
      const dx = x - c[0], dy = y - c[1], dz = z - c[2];
      return [w2 + s * (R[0][0] * dx + R[0][1] * dy + R[0][2] * dz),
        h2 - s * (R[1][0] * dx + R[1][1] * dy + R[1][2] * dz),
        R[2][0] * dx + R[2][1] * dy + R[2][2] * dz];
    };
  }

  slabBounds() {
    const a = this.slab.axis, lo = this.scene.box.lo[a], hi = this.scene.box.hi[a];
    const mid = lo + this.slab.center * (hi - lo), half = 0.5 * this.slab.width * (hi - lo);
    return [mid - half, mid + half];
  }
  slabActive() { return this.dimension === 3 && this.slab.on; }

  setFrame(frame) {
    if (!this.frame || this.frame.n !== frame.n) this.measureNext = true;
    this.frame = frame;
    this.toolBoxes = null;
    if (this.regl) this.positionBuffer({ data: frame.data.position, usage: 'dynamic' });
  }

  // How many particles a moving view draws: all, unless a full draw is too slow.
  lodCount() {
    const n = this.frame.n, lod = this.lod;
    if (lod.budget !== null) return Math.min(n, lod.budget);
    if (!lod.fullMs || lod.fullMs <= lod.targetMs) return n;
    return Math.min(n, Math.max(lod.minCount, Math.round(n * lod.targetMs / lod.fullMs)));
  }

  // A fixed random subset of `count` of the n particles, in index order (selection sampling,
  // Knuth's algorithm S, with a seeded generator: the same subset every time).
  subset(count) {
    const n = this.frame.n, lod = this.lod;
    // The subset is kept while its size is within 25 % of the wanted one, so that the timing's
    // jitter does not make a new one on every rest.
    if (lod.subset && lod.subsetN === n && Math.abs(lod.subset.length - count) <= 0.25 * count) return lod.subset;
    const out = new Uint32Array(count);
    let seed = 12345, chosen = 0;
    for (let i = 0; i < n && chosen < count; ++i) {
      seed = (Math.imul(seed, 1664525) + 1013904223) >>> 0;
      if ((seed / 4294967296) * (n - i) < count - chosen) out[chosen++] = i;
    }
    lod.subset = out;
    lod.subsetN = n;
    if (this.regl) this.subsetElements({ data: out, type: 'uint32', primitive: 'points', usage: 'static' });
    return out;
  }

  // The particles this draw shows: null for all of them, else the subset's indices.
  drawnSubset() {
    if (!this.moving) return null;
    const count = this.lodCount();
    if (count >= this.frame.n || (this.regl && !this.drawSubset)) return null;
    return this.subset(count);
  }

  // Colours by `by`: "species", "body" or "column:<name>"; range null for automatic.
  setColoring(by, range) {
    const f = this.frame;
    if (!f) return null;
    const n = f.n, rgb = new Uint8Array(3 * n);
    let spec;
    if (by === 'species' || by === 'body') {
      const idx = by === 'species' ? f.data.species : (f.data.body || f.data.species);
      const names = by === 'species' ? this.scene.species.map(s => s.name) : this.scene.bodies.map(b => b.name);
      const table = palette.map(c => c.map(x => Math.round(x * 255)));
      for (let i = 0; i < n; ++i) {
        const c = table[idx[i] % table.length];
        rgb[3 * i] = c[0]; rgb[3 * i + 1] = c[1]; rgb[3 * i + 2] = c[2];
      }
      spec = { categories: names };
    } else {
      const values = f.data[by];
      const r = range || finiteRange(values);
      const scale = 255 / (r[1] - r[0]);
      for (let i = 0; i < n; ++i) {
        let k = Math.round((values[i] - r[0]) * scale);
        if (!(k >= 0)) k = 0; else if (k > 255) k = 255;
        rgb[3 * i] = viridisTable[3 * k]; rgb[3 * i + 1] = viridisTable[3 * k + 1]; rgb[3 * i + 2] = viridisTable[3 * k + 2];
      }
      spec = { range: r, label: by.replace(/^column:/, '') };
    }
    this.colors = rgb;
    if (this.regl) this.colorBuffer({ data: rgb, usage: 'dynamic' });
    return spec;
  }

  pointSize() {
    const sigma = this.scene.species.length ? this.scene.species[0].sigma : 1;
    return Math.max(1, Math.min(this.maxPointSize || 64, sigma * this.camera.scale));
  }

  render() {
    this.resize();
    if (this.frame && this.colors) {
      if (this.regl) this.renderGL(); else this.render2D();
    } else if (this.regl) {
      this.regl.clear({ color: [...background, 1], depth: 1 });
    } else {
      this.ctx.fillStyle = `rgb(${background.map(x => x * 255).join(',')})`;
      this.ctx.fillRect(0, 0, this.canvas.width, this.canvas.height);
    }
    this.drawOverlay();
  }

  renderGL() {
    const regl = this.regl;
    const subset = this.drawnSubset();
    // A full draw is timed when its time decides the level of detail: while it is unknown or
    // above the target (a fast GPU pays this once per particle count). Reading one pixel back
    // waits until the GPU has drawn; gl.finish() does not in Chromium.
    const timed = !subset && (this.lod.fullMs === null || this.lod.fullMs > this.lod.targetMs || this.measureNext);
    if (timed) this.waitForGpu();
    const t0 = performance.now();
    regl.poll();
    regl.clear({ color: [...background, 1], depth: 1 });
    const axis = [0, 0, 0];
    axis[this.slab.axis] = 1;
    const props = {
      mvp: this.mvp(), pointSize: this.pointSize(), count: subset ? subset.length : this.frame.n,
      depth: this.dimension === 3, slabAxis: axis, slab: this.slabBounds(), useSlab: this.slabActive() ? 1 : 0,
    };
    if (subset) this.drawSubset(props); else this.draw(props);
    if (timed) {
      this.waitForGpu();
      this.lod.fullMs = performance.now() - t0;
      this.measureNext = false;
    }
    this.lastDraw = { count: props.count, full: !subset, ms: timed ? this.lod.fullMs : null };
  }

  // Blocks until the GPU has finished what it was given (a one-pixel read back).
  waitForGpu() {
    const gl = this.regl._gl;
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, this.onePixel || (this.onePixel = new Uint8Array(4)));
  }

  render2D() {
    const ctx = this.ctx, w = this.canvas.width, h = this.canvas.height;
    const image = ctx.createImageData(w, h);
    const px = image.data;
    const bg = background.map(x => Math.round(x * 255));
    for (let k = 0; k < w * h; ++k) { px[4 * k] = bg[0]; px[4 * k + 1] = bg[1]; px[4 * k + 2] = bg[2]; px[4 * k + 3] = 255; }
    const f = this.frame, pos = f.data.position, rgb = this.colors, project = this.projector();
    const r = Math.max(0, Math.floor(this.pointSize() / 2));
    const useSlab = this.slabActive(), [s0, s1] = this.slabBounds(), a = this.slab.axis;
    const t0 = performance.now();
    const subset = this.drawnSubset();
    const count = subset ? subset.length : f.n;
    let order = subset;
    if (this.dimension === 3) {  // painter's order, far first
      const depth = new Float32Array(f.n);
      for (let k = 0; k < count; ++k) { const i = subset ? subset[k] : k; depth[i] = project(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2])[2]; }
      order = (subset ? Uint32Array.from(subset) : new Uint32Array(f.n).map((_, i) => i)).sort((i, j) => depth[i] - depth[j]);
    }
    for (let k = 0; k < count; ++k) {
      const i = order ? order[k] : k;
      if (useSlab) { const s = pos[3 * i + a]; if (s < s0 || s > s1) continue; }
      const [x, y] = project(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]);
      const cx = Math.round(x), cy = Math.round(y);
      for (let dy = -r; dy <= r; ++dy) {
        const yy = cy + dy;
        if (yy < 0 || yy >= h) continue;
        for (let dx = -r; dx <= r; ++dx) {
          const xx = cx + dx;
          if (xx < 0 || xx >= w || dx * dx + dy * dy > r * r + r) continue;
          const o = 4 * (yy * w + xx);
          px[o] = rgb[3 * i]; px[o + 1] = rgb[3 * i + 1]; px[o + 2] = rgb[3 * i + 2];
        }
      }
    }
    ctx.putImageData(image, 0, 0);
    if (!subset) this.lod.fullMs = performance.now() - t0;
    this.lastDraw = { count, full: !subset, ms: subset ? null : this.lod.fullMs };
  }

  // Box edges, analytic walls where they stand at the frame, tool outlines and the picked
  // particle.
  drawOverlay() {
    const ctx = this.overlay.getContext('2d');
    ctx.clearRect(0, 0, this.overlay.width, this.overlay.height);
    if (!this.scene) return;
    const project = this.projector(), D = this.dimension;
    const lo = [...this.scene.box.lo, 0].slice(0, 3), hi = [...this.scene.box.hi, 0].slice(0, 3);
    const segment = (p, q) => {
      const a = project(...p), b = project(...q);
      ctx.beginPath(); ctx.moveTo(a[0], a[1]); ctx.lineTo(b[0], b[1]); ctx.stroke();
    };
    const boxEdges = (l, h) => {
      const corners = [];
      for (let k = 0; k < (D === 3 ? 8 : 4); ++k)
        corners.push([k & 1 ? h[0] : l[0], k & 2 ? h[1] : l[1], D === 3 ? (k & 4 ? h[2] : l[2]) : 0]);
      for (let i = 0; i < corners.length; ++i)
        for (let j = i + 1; j < corners.length; ++j) {
          const diff = (i ^ j);
          if (diff === 1 || diff === 2 || diff === 4) segment(corners[i], corners[j]);
        }
    };
    ctx.lineWidth = this.dpr;
    ctx.strokeStyle = 'rgba(200,200,200,0.5)';
    boxEdges(lo, hi);
    ctx.lineWidth = 3 * this.dpr;
    ctx.strokeStyle = '#f5a623';
    ctx.fillStyle = '#f5a623';
    ctx.font = `${12 * this.dpr}px sans-serif`;
    (this.scene.walls || []).forEach((w, k) => {
      // Where the server says the wall stands at this frame (app/wall_position: it moves only
      // in stages that move tools), else where it starts.
      const pos = this.frame && this.frame.walls ? this.frame.walls[k] : w.position;
      const l = [...lo], h = [...hi];
      l[w.axis] = pos; h[w.axis] = pos;
      if (D === 2) segment(l, h); else boxEdges(l, h);
      const p = project(...l);
      ctx.fillText(`${w.name} (${w.kind})`, p[0] + 4, p[1] - 4);
    });
    if (this.frame && this.frame.data.body) {
      const bodies = this.scene.bodies, boxes = this.toolBounds();
      ctx.lineWidth = 2 * this.dpr;
      ctx.strokeStyle = '#9be';
      ctx.fillStyle = '#9be';
      ctx.setLineDash([6 * this.dpr, 4 * this.dpr]);
      for (const [b, bb] of boxes) {
        boxEdges(bb.l, bb.h);
        const p = project(bb.l[0], bb.h[1], bb.h[2]);
        ctx.fillText(`tool ${bodies[b].name}`, p[0], p[1] - 6);
      }
      ctx.setLineDash([]);
    }
    if (this.picked !== null && this.frame && this.picked < this.frame.n) {
      const p = this.frame.data.position, i = this.picked;
      const [x, y] = project(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
      ctx.strokeStyle = '#fff'; ctx.lineWidth = 2 * this.dpr;
      ctx.beginPath(); ctx.arc(x, y, Math.max(6 * this.dpr, this.pointSize() / 2 + 3), 0, 2 * Math.PI); ctx.stroke();
    }
  }

  // The bounding box of each tool body in the current frame (computed once per frame).
  toolBounds() {
    if (this.toolBoxes) return this.toolBoxes;
    const bodies = this.scene.bodies, boxes = new Map();
    const pos = this.frame.data.position, body = this.frame.data.body;
    if (bodies.some(b => b.role === 'tool'))
      for (let i = 0; i < this.frame.n; ++i) {
        const b = body[i];
        if (bodies[b] && bodies[b].role === 'tool') {
          let bb = boxes.get(b);
          if (!bb) { bb = { l: [Infinity, Infinity, Infinity], h: [-Infinity, -Infinity, -Infinity] }; boxes.set(b, bb); }
          for (let d = 0; d < 3; ++d) { bb.l[d] = Math.min(bb.l[d], pos[3 * i + d]); bb.h[d] = Math.max(bb.h[d], pos[3 * i + d]); }
        }
      }
    this.toolBoxes = boxes;
    return boxes;
  }

  // The particle under canvas pixel (x, y) in CSS pixels: the nearest on screen within its
  // radius, the front one in 3D; null when none.
  pick(cssX, cssY) {
    if (!this.frame) return null;
    const x = cssX * this.dpr, y = cssY * this.dpr;
    const project = this.projector(), pos = this.frame.data.position;
    const radius = Math.max(5 * this.dpr, this.pointSize() / 2);
    const useSlab = this.slabActive(), [s0, s1] = this.slabBounds(), a = this.slab.axis;
    let best = null, bestScore = Infinity;
    for (let i = 0; i < this.frame.n; ++i) {
      if (useSlab) { const s = pos[3 * i + a]; if (s < s0 || s > s1) continue; }
      const q = project(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]);
      const d2 = (q[0] - x) ** 2 + (q[1] - y) ** 2;
      if (d2 > radius * radius) continue;
      const score = this.dimension === 3 ? -q[2] : d2;
      if (score < bestScore) { bestScore = score; best = i; }
    }
    this.picked = best;
    return best;
  }

  zoom(factor, cssX, cssY) {
    this.userMoved = true;
    // Keep the world point under the cursor in place (in the view plane).
    const x = cssX * this.dpr - this.canvas.width / 2, y = this.canvas.height / 2 - cssY * this.dpr;
    const R = this.rotation(), s = this.camera.scale, k = (1 - 1 / factor) / s;
    for (let d = 0; d < 3; ++d) this.camera.center[d] += k * (x * R[0][d] + y * R[1][d]);
    this.camera.scale *= factor;
  }
  pan(dxCss, dyCss) {
    this.userMoved = true;
    const R = this.rotation(), s = this.camera.scale / this.dpr;
    for (let d = 0; d < 3; ++d) this.camera.center[d] -= (dxCss * R[0][d] - dyCss * R[1][d]) / s;
  }
  rotate(dxCss, dyCss) {
    if (this.dimension !== 3) return;
    this.userMoved = true;
    this.camera.yaw += dxCss * 0.01;
    this.camera.pitch = Math.max(-1.55, Math.min(1.55, this.camera.pitch + dyCss * 0.01));
  }

  // The view as a PNG data URL: particles and overlay together.
  screenshot() {
    const out = document.createElement('canvas');
    out.width = this.canvas.width; out.height = this.canvas.height;
    const ctx = out.getContext('2d');
    ctx.drawImage(this.canvas, 0, 0);
    ctx.drawImage(this.overlay, 0, 0);
    return out.toDataURL('image/png');
  }
}
