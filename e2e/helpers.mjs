// Shared set-up of the browser tests (not a test file: node --test runs *.test.mjs only):
// headless Debian Chromium through playwright-core, a fresh page that collects console errors,
// page errors, CSP violations and dialogs, and the waits for the page's recomputations.
import { chromium } from 'playwright-core';

export const BASE = process.env.BASE_URL ?? 'http://127.0.0.1:8080/';

/** Headless Chromium with the flags this machine's closed network needs. */
export function launch() {
  return chromium.launch({
    executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--no-first-run', '--disable-sync'],
  });
}

/** A fresh page on `hash`, collecting console errors, page errors, CSP violations and dialogs. */
export async function openPage(browser, hash = '', { viewport = { width: 1400, height: 1000 }, path = 'index.html' } = {}) {
  const context = await browser.newContext({ viewport, acceptDownloads: true });
  const page = await context.newPage();
  const errors = [];
  const dialogs = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(`console: ${m.text()}`);
  });
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  page.on('dialog', async (d) => {
    dialogs.push(d.message());
    await d.dismiss();
  });
  await page.addInitScript(() => {
    document.addEventListener('securitypolicyviolation', (e) => console.error(`CSP violation: ${e.violatedDirective} ${e.blockedURI}`));
  });
  await page.goto(`${BASE}${path}${hash ? `#${hash}` : ''}`);
  if (path === 'index.html') await ready(page);
  return { page, context, errors, dialogs };
}

/** The page is ready and every figure drawn. */
export async function ready(page) {
  await page.waitForFunction(() => window.__rb && window.__rb.ready, null, { timeout: 60000 });
  await settled(page);
}

/** Wait until no recomputation is pending and every figure is drawn. */
export async function settled(page) {
  await page.evaluate(async () => {
    const { pendingCount } = await import('./plot.js');
    const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
    await sleep(30);
    for (let i = 0; i < 3000 && pendingCount().all > 0; i++) await sleep(10);
  });
}

/**
 * The layout boxes of the Plotly figures under `root` (a selector; default the whole page) that
 * intersect where they must not: the subplot panels, the axis titles, the legend and the
 * validity label of each figure, pairwise (by more than `tol` px each way). Returns [{ id, a, b, overlap }] (empty when
 * the figures read), plus, with `inside`, the boxes that leave the viewport.
 */
export function figureOverlaps(frameOrPage, { root = 'body', tol = 1, inside = false } = {}) {
  return frameOrPage.evaluate(({ root, tol, inside }) => {
    const out = [];
    const vw = document.documentElement.clientWidth;
    const vh = document.documentElement.clientHeight;
    const box = (e) => {
      const r = e.getBoundingClientRect();
      return r.width > 0 && r.height > 0 ? { x0: r.left, y0: r.top, x1: r.right, y1: r.bottom } : null;
    };
    for (const div of document.querySelector(root).querySelectorAll('.js-plotly-plot')) {
      if (div.offsetParent === null) continue;
      const id = div.closest('[data-plot-id]')?.dataset.plotId ?? '?';
      const items = [];
      div.querySelectorAll('.draglayer .nsewdrag').forEach((e, i) => items.push([`panel ${i + 1}`, box(e)]));
      div.querySelectorAll('.infolayer [class*="title"] text, .infolayer [class*="title"]').forEach((e) => {
        const cls = e.getAttribute('class') ?? '';
        if (/^g-[xy]\d*title$/.test(cls) && e.textContent.trim()) items.push([cls.slice(2), box(e)]);
      });
      // the validity label: above the axes, never over a curve (issue 22, item 3)
      div.querySelectorAll('.annotation').forEach((a) => /outside the model's validity/.test(a.textContent) && items.push(['validity label', box(a)]));
      const lg = div.querySelector('.infolayer .legend');
      if (lg) items.push(['legend', box(lg.querySelector('.bg') ?? lg)]);
      const list = items.filter(([, b]) => b);
      for (let i = 0; i < list.length; i++) {
        const [n1, a] = list[i];
        if (inside && (a.x0 < -tol || a.y0 < -tol || a.x1 > vw + tol || a.y1 > vh + tol)) out.push({ id, a: n1, b: 'viewport', box: a, vw, vh });
        for (let j = i + 1; j < list.length; j++) {
          const [n2, b] = list[j];
          const w = Math.min(a.x1, b.x1) - Math.max(a.x0, b.x0);
          const h = Math.min(a.y1, b.y1) - Math.max(a.y0, b.y0);
          if (w > tol && h > tol) out.push({ id, a: n1, b: n2, overlap: [Math.round(w), Math.round(h)] });
        }
      }
    }
    return out;
  }, { root, tol, inside });
}

/**
 * Annotation texts of the Plotly figures under `root` whose contrast against their background
 * (the annotation's own box, else white) is below `min` (WCAG AA: 4.5). Returns [{ id, text, ratio }].
 */
export function lowContrastText(page, { root = 'body', min = 4.5 } = {}) {
  return page.evaluate(({ root, min }) => {
    const rgb = (c) => (c.match(/[\d.]+/g) ?? []).map(Number);
    const lum = ([r, g, b]) => [r, g, b].map((v) => { const s = v / 255; return s <= 0.03928 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4; }).reduce((a, v, i) => a + v * [0.2126, 0.7152, 0.0722][i], 0);
    const out = [];
    for (const t of document.querySelector(root).querySelectorAll('.js-plotly-plot .annotation-text, .js-plotly-plot .textpoint text')) {
      if (!t.textContent.trim() || t.closest('[data-plot-id]')?.offsetParent === null) continue;
      const fg = rgb(getComputedStyle(t).fill);
      const bgRect = t.closest('.annotation')?.querySelector('.bg');
      const bgc = bgRect ? rgb(getComputedStyle(bgRect).fill) : [];
      const opaque = bgRect && Number(getComputedStyle(bgRect).fillOpacity) * (bgc[3] ?? 1) > 0.5;
      const bg = opaque ? bgc : [255, 255, 255];
      const [a, b] = [lum(fg) + 0.05, lum(bg) + 0.05];
      const ratio = Math.max(a, b) / Math.min(a, b);
      if (ratio < min) out.push({ id: t.closest('[data-plot-id]')?.dataset.plotId, text: t.textContent.slice(0, 40), ratio: +ratio.toFixed(2) });
    }
    return out;
  }, { root, min });
}

/**
 * The point labels (fold F1, LP, PD, NS, BP …) of the Plotly figures under `root` that clash
 * (issue 22): two labels' boxes intersecting, a label crossed by a drawn curve (the SVG line
 * paths as drawn, grown by half their width), a label over a marker or an annotation (the
 * validity label), a label outside its plot area. Returns [{ id, label, what }] and the count
 * of labels looked at.
 */
export function labelClashes(page, { root = 'body', tol = 0.5 } = {}) {
  return page.evaluate(({ root, tol }) => {
    const out = [];
    let count = 0;
    const box = (e) => { const r = e.getBoundingClientRect(); return { x0: r.left, y0: r.top, x1: r.right, y1: r.bottom }; };
    const meets = (a, b, d = tol) => Math.min(a.x1, b.x1) - Math.max(a.x0, b.x0) > d && Math.min(a.y1, b.y1) - Math.max(a.y0, b.y0) > d;
    // a segment against a box: sample it finely (independent of the page's own clipping code)
    const crosses = (b, [x0, y0, x1, y1]) => {
      if (Math.max(x0, x1) < b.x0 || Math.min(x0, x1) > b.x1 || Math.max(y0, y1) < b.y0 || Math.min(y0, y1) > b.y1) return false;
      const n = Math.max(2, Math.ceil(Math.hypot(x1 - x0, y1 - y0) / 0.5));
      for (let k = 0; k <= n; k++) {
        const x = x0 + ((x1 - x0) * k) / n;
        const y = y0 + ((y1 - y0) * k) / n;
        if (x > b.x0 && x < b.x1 && y > b.y0 && y < b.y1) return true;
      }
      return false;
    };
    for (const gd of document.querySelector(root).querySelectorAll('.js-plotly-plot')) {
      if (gd.offsetParent === null) continue;
      const id = gd.closest('[data-plot-id]')?.dataset.plotId ?? '?';
      const panels = {};
      gd.querySelectorAll('.draglayer .nsewdrag').forEach((e) => (panels[e.dataset.subplot] = box(e)));
      const bySub = {};
      for (const sp of gd.querySelectorAll('.cartesianlayer .subplot')) {
        const name = sp.getAttribute('class').split(' ')[1];
        const segs = [];
        for (const path of sp.querySelectorAll('.scatterlayer .js-line')) {
          const m = path.getScreenCTM();
          const w = parseFloat(getComputedStyle(path).strokeWidth) || 1;
          const pts = (path.getAttribute('d') ?? '').match(/[ML][^ML]*/g) ?? [];
          let prev = null;
          for (const c of pts) {
            const [x, y] = c.slice(1).split(',').map(Number);
            const p = [m.a * x + m.c * y + m.e, m.b * x + m.d * y + m.f];
            if (c[0] === 'L' && prev) segs.push([...prev, ...p, w / 2]);
            prev = p;
          }
        }
        const marks = [...sp.querySelectorAll('.scatterlayer .point')].map(box).map((b) => ({ x0: b.x0 + 1, y0: b.y0 + 1, x1: b.x1 - 1, y1: b.y1 - 1 }));
        const labels = [...sp.querySelectorAll('.textpoint text')].filter((t) => t.textContent.trim()).map((t) => ({ text: t.textContent, box: box(t) }));
        bySub[name] = { segs, marks, labels };
      }
      const notes = [...gd.querySelectorAll('.infolayer .annotation')].map((a) => ({ text: a.textContent, box: box(a) }));
      const all = Object.entries(bySub).flatMap(([s, v]) => v.labels.map((l) => ({ ...l, sub: s })));
      count += all.length;
      all.forEach((l, i) => {
        const { segs, marks } = bySub[l.sub];
        const p = panels[l.sub];
        if (!p || l.box.x0 < p.x0 - 1 || l.box.x1 > p.x1 + 1 || l.box.y0 < p.y0 - 1 || l.box.y1 > p.y1 + 1) out.push({ id, label: l.text, what: 'outside its plot area' });
        for (const o of all.slice(i + 1)) if (meets(l.box, o.box)) out.push({ id, label: l.text, what: `over the label ${o.text}` });
        for (const n of notes) if (meets(l.box, n.box)) out.push({ id, label: l.text, what: `under the annotation "${n.text.slice(0, 30)}"` });
        const s = segs.find(([x0, y0, x1, y1, hw]) => crosses({ x0: l.box.x0 - hw + tol, y0: l.box.y0 - hw + tol, x1: l.box.x1 + hw - tol, y1: l.box.y1 + hw - tol }, [x0, y0, x1, y1]));
        if (s) out.push({ id, label: l.text, what: 'crossed by a curve' });
        if (marks.some((m) => meets(l.box, m))) out.push({ id, label: l.text, what: 'over a marker' });
      });
    }
    return { clashes: out, count };
  }, { root, tol });
}
