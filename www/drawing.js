// Battery drawings (mode shapes, nonlinear shapes, configurations) as plain SVG built here:
// each is a few polylines, so redrawing costs well under a millisecond (a Plotly figure costs
// tens of ms), which keeps the views within their recompute budget. Same card interface as
// PlotCard: caption, note, PNG / SVG / CSV / JSON export, registered by id.
import { el, fmt } from './util.js';
import { registry } from './plot.js';
import { download, exportTools, toCSV, toJSON, exportName, exportInfo } from './export.js';

const NS = 'http://www.w3.org/2000/svg';
const svgEl = (tag, attrs = {}) => {
  const e = document.createElementNS(NS, tag);
  for (const [k, v] of Object.entries(attrs)) if (v !== undefined && v !== null) e.setAttribute(k, String(v));
  return e;
};

/** Polyline segments of the battery: balancers A–P, B–A, C–B. */
function segments(P) {
  const s = [];
  for (let j = 0; j < 4; j++) s.push([P[8 + j], P[2 * j]], [P[8 + j], P[2 * j + 1]]);
  for (let k = 0; k < 2; k++) s.push([P[12 + k], P[8 + 2 * k]], [P[12 + k], P[9 + 2 * k]], [P[14], P[12 + k]]);
  return s;
}

export class DrawingCard {
  constructor(parent, { id, title, height = 220 }) {
    this.id = id;
    this.title = title;
    this.height = height;
    this.data = null;
    this.svg = svgEl('svg', { class: 'drawing', role: 'img', 'aria-label': title, preserveAspectRatio: 'xMidYMid meet', overflow: 'hidden' });
    this.svg.style.height = `${height}px`;
    this.svg.style.width = '100%';
    this.note = el('p', { class: 'plot-note', hidden: true });
    this.tools = exportTools(this, title);
    this.caption = el('figcaption', { text: title });
    this.card = el('figure', { class: 'plot-card drawing-card', 'data-plot-id': id }, [this.caption, this.svg, this.note, this.tools]);
    parent.appendChild(this.card);
    registry.set(id, this);
    this.layers = [];
    // the labels keep their size on screen when the drawing is resized or first shown
    // (the size comes from the observer: a render reads no layout, which would force a reflow
    // at every redraw of the configuration cards during a sweep)
    this.box = { w: 0, h: 0 };
    new ResizeObserver((entries) => {
      const r = entries[entries.length - 1].contentRect;
      this.box = { w: r.width, h: r.height };
      if (this.labels && Math.abs(this.pxScale() - (this.labelScale ?? 0)) > 1e-9 * this.pxScale()) this.drawLabels();
    }).observe(this.svg);
  }

  setTitle(t) {
    this.title = t;
    this.caption.textContent = t;
    this.svg.setAttribute('aria-label', t);
  }

  setNote(text) {
    this.note.textContent = text || '';
    this.note.hidden = !text;
  }

  /**
   * layers: [{ points: 15×[x,y], cable?: [[x,y]], beam?: [[x,y]], color, dash, label }];
   * info: text lines drawn in the corner (plain text). Bounds are fixed by the first call's
   * geometry unless `bounds` is given, so animation frames do not rescale.
   */
  render(layers, { info = [], data, bounds } = {}) {
    this.data = data ? { id: this.id, title: this.title, ...data } : null;
    // bounds: battery and cable (the beam runs out of the frame towards its clamp)
    const all = layers.flatMap((l) => [...l.points, ...(l.cable ?? [])]);
    const b = bounds ?? this.boundsOf(all);
    this.bounds = b;
    const { x0, x1, y0, y1 } = b;
    const w = x1 - x0;
    const h = y1 - y0;
    const sx = (x) => x;
    const sy = (y) => -y; // SVG y grows downwards
    this.svg.setAttribute('viewBox', `${x0} ${-y1} ${w} ${h}`);
    const stroke = Math.max(w, h) / 250;
    this.svg.replaceChildren();
    this.svg.appendChild(svgEl('rect', { x: x0, y: -y1, width: w, height: h, fill: '#ffffff' }));
    // axis through C
    this.svg.appendChild(svgEl('line', { x1: x0, x2: x1, y1: 0, y2: 0, stroke: '#e3e6ea', 'stroke-width': stroke }));
    this.layerNodes = layers.map((l) => {
      const g = svgEl('g', { 'data-label': l.label ?? '' });
      const dash = l.dash === 'dot' ? `${stroke * 1.5} ${stroke * 2}` : l.dash === 'dash' ? `${stroke * 6} ${stroke * 4}` : null;
      const line = (pts, color, width) => svgEl('polyline', { points: pts.map((q) => `${sx(q[0])},${sy(q[1])}`).join(' '), fill: 'none', stroke: color, 'stroke-width': width, 'stroke-dasharray': dash, 'stroke-linejoin': 'round', 'stroke-linecap': 'round' });
      const nodes = {};
      if (l.beam) g.appendChild((nodes.beam = line(l.beam, l.beamColor ?? '#8a6d3b', stroke * 3)));
      if (l.cable) g.appendChild((nodes.cable = line(l.cable, l.cableColor ?? '#444', stroke)));
      nodes.segs = segments(l.points).map((s) => g.appendChild(line(s, l.color, stroke * 1.8)));
      nodes.rollers = l.points.slice(0, 8).map((q) => g.appendChild(svgEl('circle', { cx: sx(q[0]), cy: sy(q[1]), r: stroke * 2.6, fill: '#fff', stroke: l.color, 'stroke-width': stroke, 'stroke-dasharray': dash })));
      nodes.hinges = l.points.slice(8).map((q) => g.appendChild(svgEl('circle', { cx: sx(q[0]), cy: sy(q[1]), r: stroke * 1.5, fill: l.color })));
      this.svg.appendChild(g);
      return nodes;
    });
    this.labels = { layers: layers.filter((l) => l.label).map((l) => ({ label: l.label, color: l.color, dash: l.dash })), info, b, stroke };
    this.labelGroup = null;
    this.drawLabels();
    return Promise.resolve();
  }

  /**
   * The legend and the info lines, at no less than 12 px (legend) and 11 px (info) on screen:
   * their size in the drawing's units follows its scale (viewBox to pixels), redrawn when the
   * drawing is resized (a small card scaled a font of a fixed share of the height to ~6 px).
   */
  /** Pixels per drawing unit on screen (0 while hidden). */
  pxScale() {
    const b = this.bounds;
    return b && this.box.w > 0 && this.box.h > 0 ? Math.min(this.box.w / (b.x1 - b.x0), this.box.h / (b.y1 - b.y0)) : 0;
  }

  drawLabels() {
    if (!this.labels) return;
    const { layers, info, b, stroke } = this.labels;
    const { x0, x1, y1 } = b;
    const h = b.y1 - b.y0;
    const px = this.pxScale();
    this.labelScale = px;
    const fs = Math.max(h / 14, px > 0 ? 15 / px : 0);
    this.labelGroup?.remove();
    const g = (this.labelGroup = svgEl('g', { class: 'drawing-labels' }));
    const dashOf = (d) => (d === 'dot' ? `${stroke * 1.5} ${stroke * 2}` : d === 'dash' ? `${stroke * 6} ${stroke * 4}` : null);
    let y = -y1 + fs * 1.1;
    for (const l of layers) {
      g.appendChild(svgEl('line', { x1: x0 + fs * 0.3, x2: x0 + fs * 1.6, y1: y - fs * 0.3, y2: y - fs * 0.3, stroke: l.color, 'stroke-width': stroke * 1.8, 'stroke-dasharray': dashOf(l.dash) }));
      const t = svgEl('text', { x: x0 + fs * 1.9, y, 'font-size': fs * 0.8, fill: '#333', 'font-family': 'sans-serif' });
      t.textContent = l.label;
      g.appendChild(t);
      y += fs;
    }
    info.forEach((line, i) => {
      const t = svgEl('text', { x: x1 - fs * 0.3, y: y1 * -1 + h - fs * (0.4 + (info.length - 1 - i)), 'font-size': fs * 0.75, fill: '#555', 'text-anchor': 'end', 'font-family': 'sans-serif' });
      t.textContent = line;
      g.appendChild(t);
    });
    this.svg.appendChild(g);
  }

  /** Move the nodes of layer `i` to new positions (animation), without rebuilding. */
  move(i, layer) {
    const nodes = this.layerNodes?.[i];
    if (!nodes) return;
    const pts = (arr) => arr.map((q) => `${q[0]},${-q[1]}`).join(' ');
    segments(layer.points).forEach((s, k) => nodes.segs[k].setAttribute('points', pts(s)));
    layer.points.slice(0, 8).forEach((q, k) => { nodes.rollers[k].setAttribute('cx', q[0]); nodes.rollers[k].setAttribute('cy', -q[1]); });
    layer.points.slice(8).forEach((q, k) => { nodes.hinges[k].setAttribute('cx', q[0]); nodes.hinges[k].setAttribute('cy', -q[1]); });
    if (nodes.cable && layer.cable) nodes.cable.setAttribute('points', pts(layer.cable));
    if (nodes.beam && layer.beam) nodes.beam.setAttribute('points', pts(layer.beam));
  }

  boundsOf(pts) {
    let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
    for (const [x, y] of pts) {
      if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
      x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y);
    }
    const pad = 0.08 * Math.max(x1 - x0, y1 - y0, 1e-9);
    // keep room for the legend at the top
    return { x0: x0 - pad, x1: x1 + pad, y0: y0 - pad, y1: y1 + 3 * pad };
  }

  /** The drawing as SVG text, with its title above and the case's caption (export.js) below. */
  svgText() {
    const clone = this.svg.cloneNode(true);
    const [, , w, h] = (this.svg.getAttribute('viewBox') || '0 0 1 1').split(' ').map(Number);
    const W = 900;
    const H = Math.round((W * h) / w);
    const title = this.card.querySelector('figcaption')?.textContent ?? this.id;
    const lines = exportInfo.caption().flatMap((l) => String(l).match(/.{1,150}(\s|$)/g) ?? []).slice(0, 12);
    const top = 30;
    const total = top + H + 16 * lines.length + 12;
    const outer = document.createElementNS(NS, 'svg');
    outer.setAttribute('xmlns', NS);
    outer.setAttribute('width', W);
    outer.setAttribute('height', total);
    outer.setAttribute('viewBox', `0 0 ${W} ${total}`);
    const text = (x, y, t, attrs = {}) => {
      const e = document.createElementNS(NS, 'text');
      e.setAttribute('x', x);
      e.setAttribute('y', y);
      e.setAttribute('font-family', 'system-ui, sans-serif');
      for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
      e.textContent = t;
      return e;
    };
    const bg = document.createElementNS(NS, 'rect');
    for (const [k, v] of Object.entries({ x: 0, y: 0, width: W, height: total, fill: '#ffffff' })) bg.setAttribute(k, v);
    outer.append(bg, text(8, 20, title, { 'font-size': 14, 'font-weight': 600 }));
    clone.setAttribute('x', 0);
    clone.setAttribute('y', top);
    clone.setAttribute('width', W);
    clone.setAttribute('height', H);
    clone.removeAttribute('style');
    outer.appendChild(clone);
    lines.forEach((l, i) => outer.appendChild(text(8, top + H + 16 * (i + 1), l.trim(), { 'font-size': 11, fill: '#333' })));
    return { text: new XMLSerializer().serializeToString(outer), width: W, height: total };
  }

  filename() {
    return exportName(this.id);
  }

  async exportImage(format) {
    const { text, width, height } = this.svgText();
    if (format === 'svg') return download(`${this.filename()}.svg`, 'image/svg+xml', text);
    const url = URL.createObjectURL(new Blob([text], { type: 'image/svg+xml' }));
    try {
      const img = new Image();
      await new Promise((ok, bad) => { img.onload = ok; img.onerror = () => bad(new Error('cannot rasterize the drawing')); img.src = url; });
      const canvas = document.createElement('canvas');
      canvas.width = width;
      canvas.height = height;
      canvas.getContext('2d').drawImage(img, 0, 0, width, height);
      const blob = await new Promise((ok) => canvas.toBlob(ok, 'image/png'));
      download(`${this.filename()}.png`, 'image/png', blob);
    } finally {
      URL.revokeObjectURL(url);
    }
  }

  exportData(kind) {
    if (!this.data) return;
    if (kind === 'csv') download(`${this.filename()}.csv`, 'text/csv', toCSV(this.data));
    else download(`${this.filename()}.json`, 'application/json', toJSON(this.data));
  }

  resize() {}
}

export { fmt };
