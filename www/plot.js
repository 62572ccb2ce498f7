// Plot cards: a Plotly figure (vendored from npm, see scripts/www-vendor.mjs) with a caption
// and PNG / SVG / CSV / JSON export buttons. Every plot registers itself by id, so the embed
// mode and the tests can find it.
import Plotly from './vendor/plotly.mjs';
import { el } from './util.js';
import { engineering } from './units.js';
import { download, exportTools, toCSV, toJSON, exportInfo, exportName, dataUrlBlob } from './export.js';
import { placeLabels, placedPositions } from './labels.js';
import { asymptoticOnly } from './validity.js';

export { Plotly };

/** id → PlotCard, every plot of the page. */
export const registry = new Map();

// Everything is computed and kept locally: no Plotly logo, no "Share chart" / cloud upload,
// no "Edit in Chart Studio" link, no server URL (the card's own buttons export).
const CONFIG = {
  responsive: true,
  displaylogo: false,
  showSendToCloud: false,
  showEditInChartStudio: false,
  showLink: false,
  sendData: false,
  plotlyServerURL: '',
  modeBarButtonsToRemove: ['select2d', 'lasso2d', 'toImage', 'sendChartToCloud', 'sendDataToCloud', 'editInChartStudio'],
};

/** Drawing statistics (read by the tests). */
export const stats = { draws: 0, drawMs: 0, lastVisibleDrawn: null };
/** Number of figures waiting to be drawn, and those of them on screen. */
export const pendingCount = () => ({ all: queue.size + inflight.size, visible: [...queue].filter((c) => c.visible).length });
/** Cards whose resize (Plotly's, deferred) and label placement has not finished. */
const inflight = new Set();

const observer = new IntersectionObserver(
  (entries) => {
    for (const e of entries) {
      const card = e.target.__plotCard;
      if (!card) continue;
      card.visible = e.isIntersecting;
      if (card.visible && card.pending) enqueue(card);
    }
  },
  { rootMargin: '100px' },
);

const queue = new Set();
let queued = false;
function enqueue(card) {
  queue.add(card);
  if (queued) return;
  queued = true;
  setTimeout(drain, 0);
}
/**
 * Draw one card per task, cards on screen first, so that input and animation frames stay
 * responsive while a view's figures are redrawn.
 */
function drain() {
  let card = null;
  for (const c of queue) {
    if (c.visible) {
      card = c;
      break;
    }
  }
  card = card ?? queue.values().next().value;
  if (!card) {
    queued = false;
    return;
  }
  queue.delete(card);
  if (card.pending) {
    const since = card.pendingSince;
    card.flush();
    if (card.visible) stats.lastVisibleDrawn = { at: performance.now(), since };
  }
  setTimeout(drain, 0);
}
/** True when every card has been drawn. */
export const settled = () => queue.size === 0;

export const COLORS = ['#c0392b', '#1f5fbf', '#2e8b57', '#8e44ad', '#d68910', '#17a2b8', '#6d4c41', '#7f8c8d'];

const BASE_LAYOUT = {
  margin: { l: 64, r: 16, t: 36, b: 48 },
  font: { family: 'system-ui, sans-serif', size: 12 },
  legend: { orientation: 'h', y: -0.3, yanchor: 'top' },
  paper_bgcolor: '#ffffff',
  plot_bgcolor: '#ffffff',
};

/**
 * Factors from the model's nondimensional quantities to engineering units, for the unit toggle
 * (main.js sets them from the last valid state): Ω → cable speed [km/h], a displacement in
 * units of L_hb → [mm], λ → load per roller [kN].
 */
export const unitScales = { omega: null, length: null, lambda: null, hz: null };
const UNIT_TITLE = {
  omega: () => 'Vc [km/h]',
  length: (t) => `${t.replace(/ \[Lhb\]$/, '')} [mm]`,
  lambda: () => 'load per roller F = λ fc [kN]',
  hz: () => 'f [Hz]',
};

/**
 * The figure in engineering units: every trace, shape, annotation and range on an axis named
 * in `units` ({ xaxis: 'omega', yaxis2: 'length', ... }) scaled by its factor, the axis title
 * replaced. The exported CSV / JSON stay in model units (their columns say so).
 */
export function toEngineering(traces, layout, units) {
  const f = {};
  for (const [axis, kind] of Object.entries(units)) if (unitScales[kind] > 0) f[axis] = { k: unitScales[kind], kind };
  if (!Object.keys(f).length) return { traces, layout };
  const ax = (ref, xy) => (ref && ref !== 'paper' && !/domain/.test(ref) ? `${xy}axis${ref.slice(1)}` : null);
  const isLog = (a) => layout[a]?.type === 'log';
  const scale = (a, v) => (v === null || v === undefined || typeof v !== 'number' ? v : v * f[a].k);
  const out = traces.map((t) => {
    const c = { ...t };
    for (const xy of ['x', 'y']) {
      const a = ax(t[`${xy}axis`] ?? xy, xy);
      if (a && f[a] && t[xy]) c[xy] = Array.from(t[xy], (v) => scale(a, v));
    }
    return c;
  });
  const L = { ...layout };
  for (const [a, { k, kind }] of Object.entries(f)) {
    const old = L[a] ?? {};
    const title = typeof old.title === 'object' ? old.title.text ?? '' : old.title ?? '';
    L[a] = { ...old, title: { ...(typeof old.title === 'object' ? old.title : {}), text: UNIT_TITLE[kind](title) } };
    if (Array.isArray(old.range)) L[a].range = old.range.map((v) => (isLog(a) ? v + Math.log10(k) : v * k));
  }
  L.shapes = (layout.shapes ?? []).map((sh) => {
    const c = { ...sh };
    const xa = ax(sh.xref, 'x');
    const ya = ax(sh.yref, 'y');
    if (xa && f[xa]) [c.x0, c.x1] = [scale(xa, sh.x0), scale(xa, sh.x1)];
    if (ya && f[ya]) [c.y0, c.y1] = [scale(ya, sh.y0), scale(ya, sh.y1)];
    return c;
  });
  L.annotations = (layout.annotations ?? []).map((an) => {
    const c = { ...an };
    const xa = ax(an.xref, 'x');
    const ya = ax(an.yref, 'y');
    if (xa && f[xa] && typeof an.x === 'number') c.x = isLog(xa) ? an.x + Math.log10(f[xa].k) : an.x * f[xa].k;
    if (ya && f[ya] && typeof an.y === 'number') c.y = isLog(ya) ? an.y + Math.log10(f[ya].k) : an.y * f[ya].k;
    return c;
  });
  return { traces: out, layout: L };
}

/** Width [px] of a figure below which a card's `narrow` layout applies (phones). */
export const NARROW_PX = 520;

/**
 * The layout as drawn: a horizontal legend below the axes goes to the bottom of the figure
 * (`yref: 'container'`: Plotly reserves its height below the margins, so it never runs into the
 * x-axis title however small the figure), and every axis grows the margins to hold its tick
 * labels and title (`automargin`) instead of drawing them over the legend or a neighbouring panel.
 */
export function placeLegendAndAxes(layout) {
  const L = { ...layout };
  const lg = L.legend;
  if (lg && lg.orientation === 'h' && lg.y < 0) L.legend = { ...lg, yref: 'container', y: 0, yanchor: 'bottom' };
  // no 10 px gap after every legend group (one entry each here): a legend of a few entries
  // took half the figure's height from the axes
  if (L.legend && L.legend.tracegroupgap === undefined) L.legend = { ...L.legend, tracegroupgap: 0 };
  for (const k of Object.keys(L)) if (/^[xy]axis\d*$/.test(k) && L[k].automargin === undefined) L[k] = { ...L[k], automargin: true };
  // an axis drawn over another (km/h over Ω) gets its own round ticks, not the other's ticks
  // relabelled (Plotly's 'sync': 1.373, 1.459, … km/h)
  for (const k of Object.keys(L)) if (/^[xy]axis\d*$/.test(k) && L[k].overlaying && L[k].tickmode === undefined) L[k] = { ...L[k], tickmode: 'auto' };
  if (!L.xaxis) L.xaxis = { automargin: true };
  if (!L.yaxis) L.yaxis = { automargin: true };
  return L;
}

export class PlotCard {
  /**
   * @param {HTMLElement} parent
   * @param {{id: string, title: string, height?: number, narrow?: (layout: object) => { layout: object, height?: number }}} o
   * `narrow`: the layout (and height) below NARROW_PX of width, e.g. stacked panels on a phone;
   * `span: 2`: two grid columns on a wide screen.
   */
  constructor(parent, { id, title, height = 320, wide = false, span = 1, units = null, narrow = null }) {
    this.id = id;
    this.units = units;
    this.narrow = narrow;
    this.wasNarrow = null;
    this.title = title;
    this.data = null;
    this.plotDiv = el('div', { class: 'plot', role: 'img', 'aria-label': title, style: undefined });
    this.plotDiv.style.height = `${height}px`;
    this.baseHeight = height;
    this.note = el('p', { class: 'plot-note', hidden: true });
    // a text alternative of the figure (screen readers; the image itself is role=img)
    this.alt = el('p', { class: 'visually-hidden', id: `alt-${id.replace(/[^A-Za-z0-9]/g, '-')}` });
    this.plotDiv.setAttribute('aria-describedby', this.alt.id);
    // the validity warnings: one line (the short forms), the details on request (the same
    // warnings stand above several cards of a view; folded they do not push the figures down)
    this.warningLine = el('summary');
    this.warningText = el('p');
    this.warning = el('details', { class: 'plot-warning', role: 'alert', hidden: true }, [this.warningLine, this.warningText]);
    this.warnings = [];
    this.tools = exportTools(this, title);
    this.card = el('figure', { class: `plot-card${wide ? ' wide' : ''}${span === 2 ? ' span2' : ''}`, 'data-plot-id': id }, [
      el('figcaption', { text: title }),
      this.warning,
      this.plotDiv,
      this.alt,
      this.note,
      this.tools,
    ]);
    parent.appendChild(this.card);
    registry.set(id, this);
    this.visible = false;
    this.pending = null;
    this.card.__plotCard = this;
    observer.observe(this.card);
  }

  /**
   * Set the figure. `data` is what CSV/JSON export. A Plotly redraw costs tens of ms, so only
   * cards on screen are drawn at once; the others are drawn from an idle queue (or as soon as
   * they scroll into view).
   */
  render(traces, layout, data) {
    this.data = data ? { id: this.id, title: this.title, ...data } : null;
    this.pending = { traces, layout: { ...BASE_LAYOUT, ...layout } };
    this.pendingSince = performance.now();
    enqueue(this);
    return Promise.resolve();
  }

  /** True when the figure is narrower than NARROW_PX (a phone). */
  isNarrow() {
    const w = this.plotDiv.clientWidth || this.card.clientWidth;
    return w > 0 && w < NARROW_PX;
  }

  flush() {
    if (!this.pending) return Promise.resolve();
    this.lastRaw = this.pending;
    let { traces, layout } = this.pending;
    this.wasNarrow = this.isNarrow();
    if (this.narrow && this.wasNarrow) {
      const n = this.narrow(layout);
      layout = n.layout;
      this.applyHeight(n.height ?? this.baseHeight);
    } else if (this.narrow) this.applyHeight(this.baseHeight);
    if (this.units && engineering()) ({ traces, layout } = toEngineering(traces, layout, this.units));
    layout = logTicks(traces, roomForLabels(traces, layout));
    if (this.warnings.length) {
      // above the axes, at the left, in a top margin grown for it: never over a curve or a fold
      const err = this.warnings.some((w) => w.level === 'error');
      const m = layout.margin ?? BASE_LAYOUT.margin;
      // a label of the figure's own standing on top of the axes (λ = 8.27×10⁻³ (§5.1), λ*):
      // the validity label goes a line above it, not over it
      const onTop = (layout.annotations ?? []).some((a) => a.yanchor === 'bottom' && (a.yref === 'paper' || /domain$/.test(a.yref ?? '')) && a.y >= 1);
      const lift = onTop ? 16 : 0;
      layout = {
        ...layout,
        margin: { ...m, t: Math.max(m.t ?? 0, 16) + 22 + lift },
        annotations: [...(layout.annotations ?? []), { name: 'validity', xref: 'paper', yref: 'paper', x: 0, y: 1, xanchor: 'left', yanchor: 'bottom', yshift: 4 + lift, showarrow: false, text: `⚠ ${asymptoticOnly(this.warnings) ? 'asymptotic curve ' : ''}${err ? 'far ' : ''}outside the model's validity`, font: { color: '#8a1c12', size: 12 }, bgcolor: 'rgba(253,236,234,0.95)', bordercolor: '#8a1c12', borderwidth: 1 }],
      };
    }
    this.pending = null;
    this.rendered = true;
    const t0 = performance.now();
    this.alt.textContent = describeFigure(this.title, traces, layout);
    // stable solid / unstable dashed said once, as the legend's title, for the one entry per branch
    if (traces.some((t) => / \(unstable\)$/.test(t.name ?? '')) && !layout.legend?.title) {
      layout = { ...layout, legend: { ...(layout.legend ?? BASE_LAYOUT.legend), title: { text: 'solid: stable, dashed: unstable', side: 'top', font: { size: 10, color: '#444' } } } };
    }
    let p = Plotly.react(this.plotDiv, traces, placeLegendAndAxes(layout), CONFIG);
    stats.draws += 1;
    stats.drawMs += performance.now() - t0;
    if (this.resizeOnFlush) {
      this.resizeOnFlush = false;
      p = Promise.resolve(p).then(() => this.resize());
    }
    // the point labels placed after every draw of this figure (zoom and resize included)
    if (!this.labelHook && this.plotDiv.on) {
      this.labelHook = true;
      this.plotDiv.on('plotly_afterplot', () => this.placeLabels());
      this.placeLabels();
    }
    return p;
  }

  /**
   * Point labels moved off each other, the curves and the annotations (labels.js), in a task of
   * their own after the draw (the draw's long task is not made longer; several draws of one
   * figure in a row are placed once).
   */
  placeLabels() {
    if (this.labelTimer) return;
    inflight.add(this);
    this.labelTimer = setTimeout(() => {
      this.labelTimer = null;
      const t0 = performance.now();
      const n = placeLabels(this.plotDiv);
      stats.labelMoves = (stats.labelMoves ?? 0) + n;
      stats.labelMs = (stats.labelMs ?? 0) + performance.now() - t0;
      stats.labelRuns = (stats.labelRuns ?? 0) + 1;
      inflight.delete(this);
    }, 0);
  }

  /** Set the figure's height (px); applied at its next draw (the embed mode's CSS overrides it). */
  setHeight(px) {
    this.baseHeight = px;
    this.applyHeight(px);
  }

  applyHeight(px) {
    const h = `${px}px`;
    if (this.plotDiv.style.height === h) return;
    this.plotDiv.style.height = h;
    this.resizeOnFlush = true;
  }

  /**
   * Validity warnings of the figure's result ([{ level, text }], validity.js): shown above it
   * and on it. `box: false`: on the figure only (the same warnings stand above another card of
   * the view, said once per view).
   */
  setWarnings(list, { box = true } = {}) {
    this.warnings = list ?? [];
    this.warningLine.textContent = `⚠ Outside the model's validity: ${this.warnings.map((w) => w.short ?? w.text).join('; ')}`;
    this.warningText.textContent = this.warnings.map((w) => w.text).join('\n');
    this.warning.hidden = this.warnings.length === 0 || !box;
    this.card.classList.toggle('warned', this.warnings.length > 0);
  }

  setNote(text) {
    this.note.textContent = text || '';
    this.note.hidden = !text;
  }

  filename() {
    return exportName(this.id);
  }

  /**
   * The figure as PNG / SVG with its title, its note and a caption of the case (name,
   * parameters, units) under the axes; the legend moves to the right so the caption has room.
   */
  imageFigure() {
    const lines = [...exportInfo.caption(), ...(this.note.hidden ? [] : [this.note.textContent])].flatMap((l) => wrap(String(l), 150)).slice(0, 14);
    const base = this.plotDiv.layout ?? {};
    const m = base.margin ?? BASE_LAYOUT.margin;
    const captionPx = 14 * lines.length + 12;
    const layout = {
      ...base,
      title: { text: plain(this.title), x: 0.01, xanchor: 'left', font: { size: 14 } },
      legend: { orientation: 'v', x: 1.02, xanchor: 'left', y: 1, yanchor: 'top', font: { size: 10 } },
      margin: { ...m, t: 56, r: 230, b: 64 + captionPx },
      annotations: [
        ...(base.annotations ?? []),
        { xref: 'paper', yref: 'paper', x: 0, y: 0, xanchor: 'left', yanchor: 'top', yshift: -52, align: 'left', showarrow: false, font: { size: 10, color: '#333' }, text: lines.map(plain).join('<br>') },
      ],
    };
    // the labels where they were placed on screen (Plotly draws the image afresh from the data)
    const pos = placedPositions(this.plotDiv);
    const data = (this.plotDiv.data ?? []).map((t, i) => (pos.has(i) ? { ...t, textposition: pos.get(i) } : t));
    return { data, layout, height: 560 + captionPx };
  }

  async exportImage(format) {
    await this.flush();
    const fig = this.imageFigure();
    const url = await Plotly.toImage({ data: fig.data, layout: fig.layout }, { format, width: 1100, height: fig.height });
    download(`${this.filename()}.${format}`, format === 'svg' ? 'image/svg+xml' : 'image/png', dataUrlBlob(url));
  }

  exportData(kind) {
    if (!this.data) return;
    if (kind === 'csv') download(`${this.filename()}.csv`, 'text/csv', toCSV(this.data));
    else download(`${this.filename()}.json`, 'application/json', toJSON(this.data));
  }

  resize() {
    if (!this.rendered || this.plotDiv.offsetParent === null) return;
    // across the phone width: the other layout (e.g. Fig. 6a–d stacked or 2×2)
    if (this.narrow && this.lastRaw && this.isNarrow() !== this.wasNarrow) {
      this.pending = this.lastRaw;
      this.flush();
      return;
    }
    // the labels placed again (a figure drawn while its tab was hidden had no boxes to measure)
    inflight.add(this);
    return Promise.resolve(Plotly.Plots.resize(this.plotDiv)).finally(() => {
      inflight.delete(this);
      this.placeLabels();
    });
  }
}

const SUP = { '-': '⁻', 0: '⁰', 1: '¹', 2: '²', 3: '³', 4: '⁴', 5: '⁵', 6: '⁶', 7: '⁷', 8: '⁸', 9: '⁹' };
/** 10ⁿ as text: 1, 10, 10², 10⁻³. */
export const powerOfTen = (n) => (n === 0 ? '1' : n === 1 ? '10' : `10${String(n).replace(/./g, (c) => SUP[c])}`);

/** Room above and below the data on a log axis, as a share of its span in decades. */
export const LOG_HEADROOM = 0.06;

/**
 * Range and ticks of every log axis with none of its own: the data's extent with
 * LOG_HEADROOM above and below (curves clear of the frame), ticks at the powers of ten (1, 10, 100 … labelled 1,
 * 10, 10², 10⁻³) when the axis spans two of them, else at 1, 2, 5 × 10ⁿ (labelled 2×10⁻³):
 * never Plotly's mixture of 0.01, 0.02 and 5e-3 on one axis.
 */
export function logTicks(traces, layout) {
  let L = layout;
  for (const a of Object.keys(layout)) {
    const o = layout[a];
    if (!/^[xy]axis\d*$/.test(a) || o?.type !== 'log' || o.tickvals || o.dtick !== undefined) continue;
    const xy = a[0];
    let lo = Infinity;
    let hi = -Infinity;
    if (Array.isArray(o.range)) [lo, hi] = [Math.min(...o.range), Math.max(...o.range)];
    else {
      for (const t of traces) {
        if (t.visible === false || `${xy}axis${(t[`${xy}axis`] ?? xy).slice(1)}` !== a) continue;
        for (const v of t[xy] ?? []) if (typeof v === 'number' && v > 0 && Number.isFinite(v)) { const l = Math.log10(v); if (l < lo) lo = l; if (l > hi) hi = l; }
      }
    }
    if (!(hi >= lo)) continue;
    // headroom: a curve never touches the top or bottom of a log axis (Plotly pads a log axis
    // of lines by nothing: Fig. 9b's ratio ran from corner to corner)
    let range = null;
    if (!Array.isArray(o.range) && o.autorange === undefined) {
      const pad = LOG_HEADROOM * Math.max(hi - lo, 0.5);
      range = [lo - pad, hi + pad];
      [lo, hi] = range;
    }
    const vals = [];
    const text = [];
    const decades = Math.floor(hi + 1e-9) - Math.ceil(lo - 1e-9) >= 1;
    // at most about 7 labels (every second or third power of ten on a long axis)
    const step = decades ? Math.max(1, Math.ceil((Math.floor(hi + 1e-9) - Math.ceil(lo - 1e-9) + 1) / 7)) : 1;
    for (let n = Math.floor(lo) - 1; n <= Math.ceil(hi) + 1; n++) {
      if (n % step !== 0) continue;
      for (const m of decades ? [1] : [1, 2, 5]) {
        const v = m * 10 ** n;
        const l = Math.log10(v);
        if (l < lo - 0.02 * (hi - lo || 1) || l > hi + 0.02 * (hi - lo || 1)) continue;
        vals.push(v);
        text.push(m === 1 ? powerOfTen(n) : `${m}×${powerOfTen(n)}`);
      }
    }
    if (vals.length < 2) {
      if (range) L = { ...L, [a]: { ...o, range } };
      continue;
    }
    L = { ...L, [a]: { ...o, tickmode: 'array', tickvals: vals, ticktext: text, ...(range ? { range } : {}) } };
  }
  return L;
}

/**
 * Room for the labels of labelled points (traces drawn with `mode: '…text'`) inside the plot
 * area: on each linear axis of such a trace with no range of its own, a range that fits every
 * curve of that axis (so the curves fill the plot) with a margin above the highest point for a
 * label drawn on top, and at the left / right where a label stands near the edge. Plotly's
 * autorange pads for markers, not for text: a label at the top of the data was drawn over the
 * axes' frame, cut off or under the validity label.
 */
export function roomForLabels(traces, layout) {
  const axesOf = (t) => [`xaxis${(t.xaxis ?? 'x').slice(1)}`, `yaxis${(t.yaxis ?? 'y').slice(1)}`];
  const labelled = traces.filter((t) => t.visible !== false && /text/.test(t.mode ?? '') && Array.isArray(t.text) && t.text.some((s) => s));
  if (!labelled.length) return layout;
  const L = { ...layout };
  const free = (a) => { const o = L[a] ?? {}; return !Array.isArray(o.range) && o.autorange === undefined && (o.type ?? 'linear') === 'linear'; };
  const extent = (a, xy, list) => {
    let lo = Infinity;
    let hi = -Infinity;
    for (const t of list) {
      if (axesOf(t)[xy === 'x' ? 0 : 1] !== a) continue;
      for (const v of t[xy] ?? []) if (typeof v === 'number' && Number.isFinite(v)) { if (v < lo) lo = v; if (v > hi) hi = v; }
    }
    return hi >= lo ? [lo, hi] : null;
  };
  const done = new Set();
  for (const t of labelled) {
    const [xa, ya] = axesOf(t);
    const curves = traces.filter((q) => q.visible !== false);
    if (free(ya) && !done.has(ya)) {
      const e = extent(ya, 'y', curves);
      if (e) {
        const span = e[1] - e[0] || Math.abs(e[1]) || 1;
        const tozero = (L[ya]?.rangemode ?? '') === 'tozero';
        // a label beside a point at the bottom needs room below it too (half its height)
        const p = extent(ya, 'y', labelled);
        const low = p && p[0] < e[0] + 0.08 * span ? 0.1 : 0.04;
        const lo = tozero && !(low > 0.04) ? Math.min(0, e[0]) : Math.min(tozero ? 0 : e[0], e[0]) - low * span;
        L[ya] = { ...(L[ya] ?? {}), range: [lo, e[1] + 0.22 * span] };
      }
      done.add(ya);
    }
    if (free(xa) && !done.has(xa)) {
      const e = extent(xa, 'x', curves);
      const p = extent(xa, 'x', labelled);
      if (e && p) {
        const span = e[1] - e[0] || Math.abs(e[1]) || 1;
        const near = 0.1 * span;
        L[xa] = { ...(L[xa] ?? {}), range: [e[0] - (p[0] < e[0] + near ? 0.07 : 0.02) * span, e[1] + (p[1] > e[1] - near ? 0.07 : 0.02) * span] };
      }
      done.add(xa);
    }
  }
  return L;
}

/**
 * Split a branch into runs of equal stability, for solid (stable) / dashed (unstable) lines.
 * Consecutive runs share their boundary point so the curve stays connected.
 */
export function stabilityRuns(x, y, stable) {
  const runs = [];
  let start = 0;
  for (let i = 1; i <= x.length; i++) {
    if (i === x.length || stable[i] !== stable[start]) {
      const end = Math.min(i + 1, x.length);
      runs.push({ stable: !!stable[start], x: Array.from(x.slice(start, end)), y: Array.from(y.slice(start, end)) });
      start = i;
    }
  }
  return runs;
}

/** Traces of a branch with stability: solid stable, dashed unstable, one legend entry each. */
export function branchTraces(x, y, stable, { name, color, legendgroup, showlegend = true, width = 2, hover }) {
  // one legend entry per branch (its stable part, else its first run): the dash says the
  // stability, which the legend's title explains (plot.js flush), instead of two entries each
  const runs = stabilityRuns(x, y, stable);
  const lead = Math.max(0, runs.findIndex((r) => r.stable));
  return runs.map((r, i) => {
    const first = i === lead;
    return {
      type: 'scatter',
      mode: 'lines',
      x: r.x,
      y: r.y,
      name: `${name} (${r.stable ? 'stable' : 'unstable'})`,
      legendgroup: legendgroup ?? name,
      showlegend: showlegend && first,
      line: { color, width, dash: r.stable ? 'solid' : 'dash' },
      hovertemplate: `${hover ?? name}<br>%{x:.5g}, %{y:.5g}<extra>${r.stable ? 'stable' : 'unstable'}</extra>`,
    };
  });
}

/**
 * A text alternative of a figure: its axes (title and range of the data) and its named curves,
 * e.g. "Modal amplitude a (FRC). x: Ω from 0.3126 to 0.4261; y: modal amplitude a from 0 to
 * 0.4856. 7 curves: asymptotic (eq. 33) (stable), …".
 */
export function describeFigure(title, traces, layout) {
  const axes = {};
  for (const t of traces) {
    for (const xy of ['x', 'y']) {
      const ref = t[`${xy}axis`] ?? xy;
      const name = `${xy}axis${ref.slice(1)}`;
      const vals = Array.from(t[xy] ?? []).filter((v) => typeof v === 'number' && Number.isFinite(v));
      if (!vals.length) continue;
      const a = (axes[name] ??= { lo: Infinity, hi: -Infinity });
      for (const v of vals) { if (v < a.lo) a.lo = v; if (v > a.hi) a.hi = v; }
    }
  }
  const titleOf = (n) => { const t = layout[n]?.title; return (typeof t === 'object' ? t?.text : t) || n.replace('axis', ''); };
  const r = (v) => Number(v.toPrecision(4));
  const ax = Object.entries(axes).map(([n, a]) => `${titleOf(n)} from ${r(a.lo)} to ${r(a.hi)}`);
  const names = [...new Set(traces.filter((t) => t.name && t.showlegend !== false).map((t) => t.name))];
  return `${title}. ${ax.length ? `Axes: ${ax.join('; ')}.` : 'No data.'} ${names.length} curve${names.length === 1 ? '' : 's'}${names.length ? `: ${names.slice(0, 12).join(', ')}${names.length > 12 ? ', …' : ''}` : ''}.`;
}

/** `text` broken into lines of at most `n` characters at spaces. */
function wrap(text, n) {
  const out = [];
  let line = '';
  for (const w of text.split(/\s+/)) {
    if (line && line.length + 1 + w.length > n) {
      out.push(line);
      line = w;
    } else line = line ? `${line} ${w}` : w;
  }
  if (line) out.push(line);
  return out;
}

/** Plotly renders a subset of HTML in names and annotations: escape any text that is not ours. */
export function plain(s) {
  return String(s).replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;');
}
