// Colour maps and palettes, shared by the particle, field and preview views.
const viridisStops = [
  [0.267, 0.005, 0.329], [0.283, 0.141, 0.458], [0.254, 0.265, 0.530], [0.207, 0.372, 0.553],
  [0.164, 0.471, 0.558], [0.128, 0.567, 0.551], [0.135, 0.659, 0.518], [0.267, 0.749, 0.441],
  [0.478, 0.821, 0.318], [0.741, 0.873, 0.150], [0.993, 0.906, 0.144]];

export const palette = [
  [0.12, 0.47, 0.71], [1.0, 0.5, 0.05], [0.17, 0.63, 0.17], [0.84, 0.15, 0.16],
  [0.58, 0.4, 0.74], [0.55, 0.34, 0.29], [0.89, 0.47, 0.76], [0.5, 0.5, 0.5],
  [0.74, 0.74, 0.13], [0.09, 0.75, 0.81]];

export function viridis(t) {
  if (!(t >= 0)) t = 0;
  if (t > 1) t = 1;
  const x = t * (viridisStops.length - 1);
  const i = Math.min(Math.floor(x), viridisStops.length - 2);
  const f = x - i, a = viridisStops[i], b = viridisStops[i + 1];
  return [a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2])];
}

// A 256-entry RGB lookup table of viridis.
export const viridisTable = (() => {
  const t = new Uint8Array(256 * 3);
  for (let k = 0; k < 256; ++k) {
    const c = viridis(k / 255);
    t[3 * k] = c[0] * 255; t[3 * k + 1] = c[1] * 255; t[3 * k + 2] = c[2] * 255;
  }
  return t;
})();

// Finite minimum and maximum of an array (NaN skipped); [0, 1] when none.
export function finiteRange(values) {
  let lo = Infinity, hi = -Infinity;
  for (let i = 0; i < values.length; ++i) {
    const v = values[i];
    if (v < lo) lo = v;
    if (v > hi) hi = v;
  }
  if (!(lo <= hi)) return [0, 1];
  if (lo === hi) return [lo - 0.5, hi + 0.5];
  return [lo, hi];
}

// A colour bar element: gradient with the range, or a legend of categories.
export function drawColorbar(el, spec) {
  el.innerHTML = '';
  if (spec.categories) {
    for (let k = 0; k < spec.categories.length; ++k) {
      const c = palette[k % palette.length];
      const row = document.createElement('div');
      row.innerHTML = `<span style="display:inline-block;width:12px;height:12px;margin-right:4px;background:rgb(${c.map(x => x * 255).join(',')})"></span>${spec.categories[k]}`;
      el.appendChild(row);
    }
    return;
  }
  const canvas = document.createElement('canvas');
  canvas.width = 16; canvas.height = 160;
  const ctx = canvas.getContext('2d');
  for (let y = 0; y < 160; ++y) {
    const c = viridis(1 - y / 159);
    ctx.fillStyle = `rgb(${c.map(x => Math.round(x * 255)).join(',')})`;
    ctx.fillRect(0, y, 16, 1);
  }
  const box = document.createElement('div');
  box.style.display = 'flex'; box.style.gap = '4px';
  const labels = document.createElement('div');
  labels.style.display = 'flex'; labels.style.flexDirection = 'column';
  labels.style.justifyContent = 'space-between';
  labels.innerHTML = `<span>${fmt(spec.range[1])}</span><span>${spec.label || ''}</span><span>${fmt(spec.range[0])}</span>`;
  box.append(canvas, labels);
  el.appendChild(box);
}

export function fmt(v) {
  if (v === null || v === undefined || Number.isNaN(v)) return 'nan';
  const a = Math.abs(v);
  return a !== 0 && (a < 1e-3 || a >= 1e5) ? v.toExponential(3) : Number(v.toPrecision(5)).toString();
}
