// Point labels that read (issue 22): after a figure is drawn, each labelled point's text (fold
// F1, LP, PD, NS, BP …, drawn by Plotly beside its marker) is moved to the position of a small
// candidate set (top left, top right, bottom left, … of its marker) that overlaps nothing:
// not another label, not a curve, not a marker, not an annotation (the validity label), and
// stays inside its plot area. Greedy, in the order of the traces and points; the boxes are
// measured in the drawn SVG (screen pixels), the candidates' boxes predicted from Plotly's rule
// (the text stands r = marker radius / 0.8 + 1 px from the marker centre). A moved label is
// translated in the SVG (`transform`, `data-moved` = its position): no second draw of the
// figure (a restyle redrew the four Fig. 6a–d panels, 0.5 s on the main thread); called again
// after every draw (plotly_afterplot: zoom, resize, new data).

/** Plotly's text positions, the drawn one tried first. */
export const CANDIDATES = ['top left', 'top right', 'bottom left', 'bottom right', 'middle right', 'middle left', 'top center', 'bottom center'];

/** Clearance kept around a label [px] (its box grown by this much when tested). */
const PAD = 1.5;

/** The box { x0, y0, x1, y1 } of a `w` × `h` label at `pos` of a marker at (mx, my) with offset r. */
export function candidateBox(pos, mx, my, r, w, h) {
  const [v, hz] = pos.split(' ');
  const x0 = hz === 'left' ? mx - r - w : hz === 'right' ? mx + r : mx - w / 2;
  const y0 = v === 'top' ? my - r - h : v === 'bottom' ? my + r : my - h / 2;
  return { x0, y0, x1: x0 + w, y1: y0 + h };
}

const area = (a, b) => Math.max(0, Math.min(a.x1, b.x1) - Math.max(a.x0, b.x0)) * Math.max(0, Math.min(a.y1, b.y1) - Math.max(a.y0, b.y0));

/** Whether the segment (x0, y0)–(x1, y1) crosses box `b` (Liang–Barsky clipping). */
export function segmentHits(b, x0, y0, x1, y1) {
  let t0 = 0;
  let t1 = 1;
  const dx = x1 - x0;
  const dy = y1 - y0;
  for (const [p, q] of [[-dx, x0 - b.x0], [dx, b.x1 - x0], [-dy, y0 - b.y0], [dy, b.y1 - y0]]) {
    if (p === 0) {
      if (q < 0) return false;
    } else {
      const t = q / p;
      if (p < 0) { if (t > t1) return false; if (t > t0) t0 = t; } else { if (t < t0) return false; if (t < t1) t1 = t; }
    }
  }
  return true;
}

const grow = (b, d) => ({ x0: b.x0 - d, y0: b.y0 - d, x1: b.x1 + d, y1: b.y1 + d });
const rect = (e) => { const r = e.getBoundingClientRect(); return { x0: r.left, y0: r.top, x1: r.right, y1: r.bottom }; };

/**
 * What a figure's point labels would cover: per subplot its panel box, the curves as screen
 * segments (with their half line width), the markers as boxes; the annotations' boxes.
 */
function obstacles(gd) {
  const g = gd.getBoundingClientRect();
  const subs = new Map();
  const sub = (t) => {
    const k = `${t.xaxis ?? 'x'}${t.yaxis ?? 'y'}`;
    if (!subs.has(k)) {
      const xa = gd._fullLayout[`xaxis${(t.xaxis ?? 'x').slice(1)}`];
      const ya = gd._fullLayout[`yaxis${(t.yaxis ?? 'y').slice(1)}`];
      if (!xa || !ya) return null;
      const X = (v) => g.left + xa._offset + xa.c2p(v);
      const Y = (v) => g.top + ya._offset + ya.c2p(v);
      subs.set(k, { X, Y, panel: { x0: g.left + xa._offset, x1: g.left + xa._offset + xa._length, y0: g.top + ya._offset, y1: g.top + ya._offset + ya._length }, segs: [], marks: [] });
    }
    return subs.get(k);
  };
  (gd.calcdata ?? []).forEach((cd) => {
    const t = cd?.[0]?.trace;
    if (!t || t.visible !== true) return;
    const s = sub(t);
    if (!s) return;
    const mode = t.mode ?? '';
    if (/lines/.test(mode)) {
      const hw = (t.line?.width ?? 2) / 2;
      let prev = null;
      for (const p of cd) {
        const x = s.X(p.x);
        const y = s.Y(p.y);
        const ok = Number.isFinite(x) && Number.isFinite(y);
        if (ok && prev) s.segs.push([prev[0], prev[1], x, y, hw, t.index]);
        prev = ok ? [x, y] : null;
      }
    }
    if (/markers/.test(mode)) {
      for (const p of cd) {
        const x = s.X(p.x);
        const y = s.Y(p.y);
        const r = (p.mrc ?? (t.marker?.size ?? 6) / 2) * 0.9;
        if (Number.isFinite(x) && Number.isFinite(y)) s.marks.push({ x0: x - r, y0: y - r, x1: x + r, y1: y + r });
      }
    }
  });
  const notes = [...gd.querySelectorAll('.infolayer .annotation')].map(rect).filter((b) => b.x1 > b.x0);
  return { sub, notes };
}

/**
 * Move the labels of figure `gd` (a drawn Plotly div) to free positions; returns how many moved
 * (0 also when the figure is not on screen).
 */
export function placeLabels(gd) {
  if (!gd || gd.offsetParent === null || !gd._fullLayout || !gd.calcdata) return 0;
  const layers = [...gd.querySelectorAll('.scatterlayer .trace')].filter((e) => e.querySelector('.textpoint text'));
  if (!layers.length) return 0;
  const { sub, notes } = obstacles(gd);
  const placed = [];
  let moved = 0;
  for (const layer of layers) {
    const t = layer.__data__?.[0]?.trace;
    if (!t || t.visible !== true) continue;
    const s = sub(t);
    if (!s) continue;
    const given = t.textposition;
    for (const tp of layer.querySelectorAll('.textpoint')) {
      const d = tp.__data__;
      const text = tp.querySelector('text');
      if (!d || !text || !text.textContent.trim()) continue;
      // measured where Plotly put it
      if (text.dataset.moved) {
        text.removeAttribute('transform');
        delete text.dataset.moved;
      }
      const b = rect(text);
      const w = b.x1 - b.x0;
      const h = b.y1 - b.y0;
      const mx = s.X(d.x);
      const my = s.Y(d.y);
      if (!(w > 0) || !Number.isFinite(mx) || !Number.isFinite(my)) continue;
      const r = (d.mrc ?? 0) / 0.8 + 1;
      const cur = (Array.isArray(given) ? given[d.i] : given) ?? 'top center';
      // the curves and markers near the point (every candidate lies within this box)
      const near = { x0: mx - r - w - 2 * PAD, x1: mx + r + w + 2 * PAD, y0: my - r - h - 2 * PAD, y1: my + r + h + 2 * PAD };
      const segs = s.segs.filter(([x0, y0, x1, y1, hw]) => !(Math.max(x0, x1) < near.x0 - hw || Math.min(x0, x1) > near.x1 + hw || Math.max(y0, y1) < near.y0 - hw || Math.min(y0, y1) > near.y1 + hw));
      const marks = s.marks.filter((m) => area(m, near) > 0);
      let best = null;
      for (const pos of [cur, ...CANDIDATES.filter((c) => c !== cur)]) {
        const box = pos === cur ? b : candidateBox(pos, mx, my, r, w, h);
        const g2 = grow(box, PAD);
        const p = s.panel;
        let cost = pos === cur ? 0 : 0.5;
        if (box.x0 < p.x0 - 1 || box.x1 > p.x1 + 1 || box.y0 < p.y0 - 1 || box.y1 > p.y1 + 1) cost += 1000;
        // over another label or an annotation: never while a place is free; a curve (counted
        // once however many of its segments cross) or a marker: avoided where possible
        for (const o of placed) { const a = area(g2, o); if (a > 0) cost += 400 + (100 * a) / (w * h); }
        for (const o of notes) if (area(g2, o) > 0) cost += 200;
        for (const m of marks) if (area(box, m) > 0) cost += 3;
        const crossed = new Set();
        for (const [x0, y0, x1, y1, hw, ti] of segs) {
          if (crossed.has(ti) || Math.max(x0, x1) < g2.x0 - hw || Math.min(x0, x1) > g2.x1 + hw || Math.max(y0, y1) < g2.y0 - hw || Math.min(y0, y1) > g2.y1 + hw) continue;
          if (segmentHits(grow(g2, hw), x0, y0, x1, y1)) crossed.add(ti);
        }
        cost += 10 * crossed.size;
        if (!best || cost < best.cost) best = { pos, box, cost };
        if (cost === 0) break;
      }
      placed.push(best.box);
      if (best.pos !== cur) {
        text.setAttribute('transform', `translate(${(best.box.x0 - b.x0).toFixed(1)} ${(best.box.y0 - b.y0).toFixed(1)})`);
        text.dataset.moved = best.pos;
        moved += 1;
      }
    }
  }
  return moved;
}

/**
 * The labels' positions as placed on screen, as Plotly text positions: trace index → array
 * (for the PNG / SVG export, which Plotly draws afresh from the data).
 */
export function placedPositions(gd) {
  const out = new Map();
  for (const layer of gd?.querySelectorAll?.('.scatterlayer .trace') ?? []) {
    const t = layer.__data__?.[0]?.trace;
    if (!t) continue;
    const moved = [...layer.querySelectorAll('.textpoint')].filter((tp) => tp.querySelector('text')?.dataset.moved);
    if (!moved.length) continue;
    const n = t.x?.length ?? 0;
    const arr = Array.isArray(t.textposition) ? t.textposition.slice() : Array(n).fill(t.textposition ?? 'top center');
    for (const tp of moved) arr[tp.__data__.i] = tp.querySelector('text').dataset.moved;
    out.set(t.index, arr);
  }
  return out;
}
