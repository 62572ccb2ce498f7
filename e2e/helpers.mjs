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
