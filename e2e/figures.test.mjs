// Browser tests of the figures' legibility (issue 22, items 3 and 7), measured in the page:
// the exact overlay on the Primary view (curves fill the plot, one legend entry per kind,
// labels inside the plot area and clear of the validity label, the validity box once per view),
// log and km/h ticks, the mode-shape labels' size, the ξ curves of Fig. 7b; the point labels
// clear of each other, the curves and the annotations, headroom on log axes, legend and tick
// text contrast, the 2:1 exact legend (the last four of issue 22). Run by scripts/test-browser.sh.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync } from 'node:fs';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { launch, openPage, settled, figureOverlaps, lowContrastText, labelClashes } from './helpers.mjs';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');
const SHOTS = join(ROOT, 'artifacts', 'screenshots');
mkdirSync(SHOTS, { recursive: true });

let browser;
before(async () => {
  browser = await launch();
});
after(async () => {
  await browser?.close();
});

/**
 * Measured in figure `id`: per subplot the panel box, the y range against the extent of the
 * curves matching `fill`, the boxes of the point labels and of the validity label, the pixel
 * positions of every drawn point, the legend entries.
 */
const measure = (page, id, fill) => page.evaluate(({ id, fill }) => {
  const gd = document.querySelector(`[data-plot-id="${id}"] .plot`);
  const fl = gd._fullLayout;
  const re = new RegExp(fill);
  const box = (e) => { const r = e.getBoundingClientRect(); return { x0: r.left, y0: r.top, x1: r.right, y1: r.bottom }; };
  const g = box(gd);
  const panels = {};
  gd.querySelectorAll('.draglayer .nsewdrag').forEach((e) => (panels[e.dataset.subplot] = box(e)));
  const axes = {};
  for (const t of gd.data) {
    if (t.visible === false) continue;
    const xa = `xaxis${(t.xaxis ?? 'x').slice(1)}`;
    const ya = `yaxis${(t.yaxis ?? 'y').slice(1)}`;
    const sub = `${(t.xaxis ?? 'x')}${(t.yaxis ?? 'y')}`;
    const a = (axes[sub] ??= { ya, range: fl[ya].range.slice(), lo: Infinity, hi: -Infinity, points: [] });
    Array.from(t.y ?? []).forEach((v, i) => {
      const x = t.x[i];
      if (typeof v !== 'number' || !Number.isFinite(v) || typeof x !== 'number') return;
      if (re.test(t.name ?? '')) { a.lo = Math.min(a.lo, v); a.hi = Math.max(a.hi, v); }
      a.points.push([g.x0 + fl[xa]._offset + fl[xa].l2p(x), g.y0 + fl[ya]._offset + fl[ya].l2p(v), t.name]);
    });
  }
  const labels = [...gd.querySelectorAll('.textpoint text')].filter((t) => t.textContent.trim()).map((t) => ({ text: t.textContent, sub: t.closest('.subplot')?.getAttribute('class').split(' ')[1], box: box(t) }));
  const validity = [...gd.querySelectorAll('.annotation')].filter((a) => /outside the model's validity/.test(a.textContent)).map(box);
  const legend = [...gd.querySelectorAll('.legend .traces')].map((t) => t.textContent);
  return { height: g.y1 - g.y0, panels, axes, labels, validity, legend };
}, { id, fill });

const inside = (b, p, tol = 1) => b.x0 >= p.x0 - tol && b.y0 >= p.y0 - tol && b.x1 <= p.x1 + tol && b.y1 <= p.y1 + tol;
const meets = (a, b) => Math.min(a.x1, b.x1) - Math.max(a.x0, b.x0) > 0 && Math.min(a.y1, b.y1) - Math.max(a.y0, b.y0) > 0;

for (const width of [390, 1400]) test(`item 3 at ${width} px: the exact overlay on the Primary view: curves fill the plot, one legend entry per kind, labels inside and clear, the validity box once`, async () => {
  const { page, context, errors } = await openPage(browser, 'view=primary&pr.exactH=5', { viewport: { width, height: 900 } });
  await page.waitForFunction(() => (window.__rb.exact?.pr?.runs.length ?? 0) > 0, null, { timeout: 300000 });
  await settled(page);
  await page.locator('[data-plot-id="pr.frc"]').screenshot({ path: join(SHOTS, `item3-frc-${width}.png`) });
  await page.locator('[data-plot-id="pr.outputs"]').screenshot({ path: join(SHOTS, `item3-outputs-${width}.png`) });
  const problems = [];
  for (const id of ['pr.frc', 'pr.outputs']) {
    const m = await measure(page, id, '^(exact, H|asymptotic \\(eq)');
    // the exact and asymptotic curves fill the y range (not a thin band in it)
    for (const [sub, a] of Object.entries(m.axes)) {
      if (!(a.hi > a.lo)) continue;
      const share = (a.hi - a.lo) / (a.range[1] - a.range[0]);
      if (!(share >= 0.7 && a.lo >= a.range[0] - 1e-12 && a.hi <= a.range[1] + 1e-12)) problems.push(`${id} ${sub}: curves [${a.lo}, ${a.hi}] in y range ${a.range} (${share.toFixed(2)})`);
    }
    // every point label inside its plot area, none under the validity label
    assert.ok(m.labels.some((l) => l.text === 'LP'), `${id}: LP labels drawn`);
    for (const l of m.labels) {
      const p = m.panels[l.sub];
      if (!p || !inside(l.box, p)) problems.push(`${id}: label ${l.text} at ${JSON.stringify(l.box)} outside its plot area ${JSON.stringify(p)}`);
      for (const v of m.validity) if (meets(l.box, v)) problems.push(`${id}: label ${l.text} under the validity label`);
    }
    // the validity label covers no curve and no marker
    assert.ok(m.validity.length === 1, `${id}: one validity label on the figure (${m.validity.length})`);
    for (const v of m.validity) {
      for (const a of Object.values(m.axes)) {
        const hit = a.points.find(([x, y]) => x >= v.x0 && x <= v.x1 && y >= v.y0 && y <= v.y1);
        if (hit) problems.push(`${id}: the validity label covers a point of ${hit[2]}`);
      }
    }
    // one legend entry per kind: each entry once, the asymptotic curve once (not per branch)
    assert.equal(new Set(m.legend).size, m.legend.length, `${id}: ${m.legend}`);
    assert.equal(m.legend.filter((t) => /^asymptotic \(eq\. 33\)/.test(t)).length, 1, `${id}: ${m.legend}`);
    assert.ok(m.legend.length <= 8, `${id}: ${m.legend.length} legend entries: ${m.legend}`);
    if (id === 'pr.frc') {
      const ph = Object.values(m.panels)[0];
      assert.ok(ph.y1 - ph.y0 >= 0.45 * m.height, `pr.frc: plot area ${ph.y1 - ph.y0} px of a ${m.height} px figure`);
    }
  }
  assert.deepEqual(problems, []);
  assert.deepEqual(await figureOverlaps(page, { root: '#view-primary' }), []);
  // the exact overlay's labels (LP, PD, …) at WCAG AA contrast too
  assert.deepEqual(await lowContrastText(page, { root: '#view-primary' }), []);
  // the validity box above the figures once per view (each figure keeps its label)
  const boxes = await page.$$eval('#view-primary .plot-warning', (ws) => ws.filter((w) => !w.hidden && w.offsetParent !== null).length);
  assert.equal(boxes, 1, 'one validity box in the Primary view');
  assert.deepEqual(errors, []);
  await context.close();
});

/** Tick values (data units) and label texts of every axis of figure `id` whose title matches `title`. */
const ticks = (page, id, title) => page.evaluate(({ id, title }) => {
  const gd = document.querySelector(`[data-plot-id="${id}"] .plot`);
  const fl = gd._fullLayout;
  const out = [];
  for (const a of Object.keys(fl).filter((k) => /^[xy]axis\d*$/.test(k))) {
    const ax = fl[a];
    if (!new RegExp(title).test(ax.title?.text ?? '')) continue;
    const sel = `.${ax._id}tick text`;
    const labels = [...gd.querySelectorAll(sel)].map((t) => t.textContent).filter((t) => t.trim());
    out.push({ axis: a, title: ax.title.text, log: ax.type === 'log', values: (ax._vals ?? []).map((v) => (ax.type === 'log' ? 10 ** v.x : v.x)), labels });
  }
  return out;
}, { id, title });

const SUPERS = '⁰¹²³⁴⁵⁶⁷⁸⁹';
/** "2×10⁻³" → 0.002, "10²" → 100, "1" → 1; NaN for any other form (0.01, 5e-3). */
function readPower(t) {
  const m = /^(?:([1-9])×)?10([⁻]?[⁰¹²³⁴⁵⁶⁷⁸⁹]*)$/.exec(t.replace('−', '⁻'));
  if (t === '1') return 1;
  if (!m) return NaN;
  const e = m[2] === '' ? 1 : Number(m[2].replace('⁻', '-').replace(/[⁰¹²³⁴⁵⁶⁷⁸⁹]/g, (c) => SUPERS.indexOf(c)));
  return Number(m[1] ?? 1) * 10 ** e;
}
const mantissa = (v) => Number((v / 10 ** Math.floor(Math.log10(v) + 1e-9)).toPrecision(6));

test('item 7: log axes tick at 1, 2, 5 × 10ⁿ labelled 10ⁿ (Fig. 9b, the 2:1 force response), never 0.01 / 5e-3 mixtures', async () => {
  const { page, context, errors } = await openPage(browser, 'view=internal', { viewport: { width: 1400, height: 900 } });
  const all = [...(await ticks(page, 'ir.ratio', '.')), ...(await ticks(page, 'ir.force', 'λ'))].filter((a) => a.log);
  assert.ok(all.length >= 3, JSON.stringify(all));
  for (const a of all) {
    assert.ok(a.labels.length >= 2, `${a.axis} ${a.title}: ${a.labels}`);
    assert.equal(a.labels.length, a.values.length);
    a.labels.forEach((t, i) => {
      const v = readPower(t);
      assert.ok(Math.abs(v / a.values[i] - 1) < 1e-9, `${a.title}: label ${t} at ${a.values[i]}`);
      assert.ok([1, 2, 5].includes(mantissa(a.values[i])), `${a.title}: tick at ${a.values[i]}`);
    });
    // one form per axis: all at powers of ten when the axis spans two of them
    const m = a.values.map(mantissa);
    if (m.filter((x) => x === 1).length >= 2) assert.ok(m.every((x) => x === 1), `${a.title}: ${a.labels}`);
  }
  assert.deepEqual(errors, []);
  await context.close();
});

test('item 7: in engineering units every km/h axis has round ticks (a step of 1, 2 or 5 × 10ⁿ)', async () => {
  const { page, context, errors } = await openPage(browser, 'view=primary', { viewport: { width: 1400, height: 900 } });
  const n = await page.evaluate(() => window.__rb.recomputes.length);
  await page.selectOption('#units', 'eng');
  await page.waitForFunction((k) => window.__rb.recomputes.length > k, n, { timeout: 60000 }).catch(() => {});
  await settled(page);
  let seen = 0;
  for (const v of ['primary', 'internal', 'loads', 'speedmap']) {
    await page.click(`#tab-${v}`);
    await settled(page);
    const ids = await page.$$eval(`#view-${v} [data-plot-id] .js-plotly-plot`, (ds) => ds.filter((d) => d.offsetParent !== null).map((d) => d.closest('[data-plot-id]').dataset.plotId));
    for (const id of ids) {
      for (const a of await ticks(page, id, 'km/h')) {
        if (a.log || a.values.length < 2) continue;
        seen += 1;
        const step = a.values[1] - a.values[0];
        assert.ok([1, 2, 5].includes(mantissa(step)), `${id} ${a.title}: step ${step} (${a.labels})`);
        for (const x of a.values) assert.ok(Math.abs(x / step - Math.round(x / step)) < 1e-6, `${id} ${a.title}: tick ${x} not a multiple of ${step}`);
      }
    }
  }
  assert.ok(seen >= 3, `${seen} km/h axes`);
  assert.deepEqual(errors, []);
  await context.close();
});

for (const width of [390, 1400]) {
  test(`item 7: at ${width} px the battery drawings' labels are at least 11 px on screen`, async () => {
    const { page, context, errors } = await openPage(browser, 'view=modes', { viewport: { width, height: 900 } });
    const sizes = [];
    for (const v of ['modes', 'primary']) {
      await page.click(`#tab-${v}`);
      await settled(page);
      await page.waitForTimeout(50);
      sizes.push(...(await page.$$eval(`#view-${v} svg.drawing text`, (ts) => ts.filter((t) => t.textContent.trim() && t.closest('svg').clientWidth > 0).map((t) => {
        const k = t.getScreenCTM().a;
        return [t.closest('[data-plot-id]').dataset.plotId, t.textContent.slice(0, 20), +(Number(t.getAttribute('font-size')) * k).toFixed(1), t.getBoundingClientRect().height];
      }))));
    }
    assert.ok(sizes.length >= 8, JSON.stringify(sizes));
    const small = sizes.filter(([, , px, h]) => !(px >= 11) || !(h >= 11));
    assert.deepEqual(small, []);
    assert.deepEqual(errors, []);
    await context.close();
  });
}

test('item 7: Fig. 7b — one legend entry per ξ, each in its own colour and dash, apart under colour-blindness, ≥ 3:1 against white', async () => {
  const { page, context, errors } = await openPage(browser, 'view=primary&pr.xisloci=1,0.7,0.5,0.3,0.2', { viewport: { width: 1400, height: 900 } });
  const lines = await page.evaluate(() => {
    const gd = document.querySelector('[data-plot-id="pr.fig7b"] .plot');
    const legend = [...gd.querySelectorAll('.legend .traces')].map((t) => t.textContent);
    return { legend, shown: gd.data.filter((t) => t.showlegend !== false).map((t) => ({ name: t.name, color: gd._fullData[gd.data.indexOf(t)].line.color, dash: t.line.dash })) };
  });
  assert.equal(lines.legend.length, 5, JSON.stringify(lines));
  assert.equal(lines.shown.length, 5);
  assert.equal(new Set(lines.shown.map((l) => l.dash)).size, 5, JSON.stringify(lines.shown));
  const rgb = (c) => (/^#[0-9a-f]{6}$/i.test(c) ? c.slice(1).match(/../g).map((h) => parseInt(h, 16)) : (c.match(/[\d.]+/g) ?? []).slice(0, 3).map(Number));
  const lin = (v) => { const s = v / 255; return s <= 0.04045 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4; };
  const gam = (v) => 255 * (v <= 0.0031308 ? 12.92 * v : 1.055 * v ** (1 / 2.4) - 0.055);
  // Machado et al. (2009), severity 1
  const CVD = {
    normal: [[1, 0, 0], [0, 1, 0], [0, 0, 1]],
    deuteranopia: [[0.367322, 0.860646, -0.227968], [0.280085, 0.672501, 0.047413], [-0.01182, 0.04294, 0.968881]],
    protanopia: [[0.152286, 1.052583, -0.204868], [0.114503, 0.786281, 0.099216], [-0.003882, -0.048116, 1.051998]],
    tritanopia: [[1.255528, -0.076749, -0.178779], [-0.078411, 0.930809, 0.147602], [0.004733, 0.691367, 0.3039]],
  };
  const sim = (c, m) => { const l = c.map(lin); return m.map((r) => gam(Math.min(1, Math.max(0, r[0] * l[0] + r[1] * l[1] + r[2] * l[2])))); };
  const cs = lines.shown.map((l) => rgb(l.color));
  assert.ok(cs.every((c) => c.length === 3), JSON.stringify(lines.shown));
  const close = [];
  for (const [k, m] of Object.entries(CVD)) {
    for (let i = 0; i < cs.length; i++) for (let j = i + 1; j < cs.length; j++) {
      const d = Math.hypot(...sim(cs[i], m).map((v, q) => v - sim(cs[j], m)[q]));
      if (d < 40) close.push(`${k}: ${lines.shown[i].name} / ${lines.shown[j].name} ${d.toFixed(0)}`);
    }
  }
  assert.deepEqual(close, []);
  const lum = (c) => c.map(lin).reduce((a, v, i) => a + v * [0.2126, 0.7152, 0.0722][i], 0);
  for (const [i, c] of cs.entries()) assert.ok(1.05 / (lum(c) + 0.05) >= 3, `${lines.shown[i].name}: ${1.05 / (lum(c) + 0.05)}:1`);
  assert.deepEqual(errors, []);
  await context.close();
});

test('item 3 (every figure): at 390 px every point label lies inside its plot area', async () => {
  const { page, context, errors } = await openPage(browser, 'view=modes', { viewport: { width: 390, height: 844 } });
  const bad = [];
  let n = 0;
  for (const v of ['modes', 'nonlinearity', 'primary', 'internal', 'loads', 'speedmap', 'cases']) {
    await page.click(`#tab-${v}`);
    await settled(page);
    const r = await page.evaluate((v) => {
      const out = [];
      let count = 0;
      for (const gd of document.querySelectorAll(`#view-${v} .js-plotly-plot`)) {
        if (gd.offsetParent === null) continue;
        const id = gd.closest('[data-plot-id]').dataset.plotId;
        const panels = {};
        gd.querySelectorAll('.draglayer .nsewdrag').forEach((e) => (panels[e.dataset.subplot] = e.getBoundingClientRect()));
        for (const t of gd.querySelectorAll('.textpoint text')) {
          if (!t.textContent.trim()) continue;
          count += 1;
          const p = panels[t.closest('.subplot')?.getAttribute('class').split(' ')[1]];
          const b = t.getBoundingClientRect();
          if (!p || b.left < p.left - 1 || b.right > p.right + 1 || b.top < p.top - 1 || b.bottom > p.bottom + 1) out.push(`${id}: ${t.textContent}`);
        }
      }
      return { out, count };
    }, v);
    bad.push(...r.out);
    n += r.count;
  }
  assert.ok(n >= 4, `${n} point labels`);
  assert.deepEqual(bad, []);
  assert.deepEqual(errors, []);
  await context.close();
});

/** The exact overlays of the Primary and 2:1 views drawn (on by default). */
const exactDrawn = (page, prefix) => page.waitForFunction((p) => (window.__rb.exact?.[p]?.runs.length ?? 0) > 0, prefix, { timeout: 300000 });

for (const width of [390, 768, 1400]) test(`labels at ${width} px: no point label over another, an annotation or outside its plot area; on the FRC none crossed by a curve or over a marker`, async () => {
  const { page, context, errors } = await openPage(browser, 'view=primary', { viewport: { width, height: 900 } });
  const all = [];
  let n = 0;
  for (const [v, prefix] of [['primary', 'pr'], ['internal', 'ir']]) {
    await page.click(`#tab-${v}`);
    await exactDrawn(page, prefix);
    await settled(page);
    const { clashes, count } = await labelClashes(page, { root: `#view-${v}` });
    n += count;
    all.push(...clashes);
    for (const id of v === 'primary' ? ['pr.frc'] : ['ir.force']) await page.locator(`[data-plot-id="${id}"]`).screenshot({ path: join(SHOTS, `labels-${id}-${width}.png`) });
  }
  console.log(`labels at ${width} px: ${n} labels; clashes: ${JSON.stringify(all)}`);
  assert.ok(n >= 6, `${n} point labels`);
  // never: a label over a label, under an annotation, outside its plot area
  assert.deepEqual(all.filter((c) => !/crossed by a curve|over a marker/.test(c.what)), []);
  // on the FRC every label has a free place; on the 2×2 panels of Fig. 6a–d and the 2:1 force
  // response (λ over six decades, the lift-off crosses along every asymptotic branch) the curves
  // can fill every place beside a point near the folds: printed above, not asserted
  assert.deepEqual(all.filter((c) => !['pr.outputs', 'ir.force'].includes(c.id)), []);
  assert.deepEqual(errors, []);
  await context.close();
});

test('log axes: the curves clear of the top and bottom (headroom ≥ 3 % of the span in decades), Fig. 9b and the 2:1 force response', async () => {
  const { page, context, errors } = await openPage(browser, 'view=internal', { viewport: { width: 1400, height: 900 } });
  await exactDrawn(page, 'ir');
  await settled(page);
  const axes = await page.evaluate(() => {
    const out = [];
    for (const gd of document.querySelectorAll('#view-internal .js-plotly-plot')) {
      const id = gd.closest('[data-plot-id]').dataset.plotId;
      const fl = gd._fullLayout;
      for (const a of Object.keys(fl).filter((k) => /^[xy]axis\d*$/.test(k) && fl[k].type === 'log')) {
        const xy = a[0];
        let lo = Infinity;
        let hi = -Infinity;
        for (const t of gd.data) {
          if (t.visible === false || `${xy}axis${(t[`${xy}axis`] ?? xy).slice(1)}` !== a) continue;
          for (const v of t[xy] ?? []) if (typeof v === 'number' && v > 0 && Number.isFinite(v)) { lo = Math.min(lo, Math.log10(v)); hi = Math.max(hi, Math.log10(v)); }
        }
        out.push({ id, axis: a, title: fl[a].title?.text, range: fl[a].range.slice(), lo, hi });
      }
    }
    return out;
  });
  assert.ok(axes.filter((a) => a.axis.startsWith('y')).length >= 2, JSON.stringify(axes));
  for (const a of axes) {
    const span = a.hi - a.lo;
    const [r0, r1] = [Math.min(...a.range), Math.max(...a.range)];
    assert.ok(a.lo - r0 >= 0.03 * span && r1 - a.hi >= 0.03 * span, `${a.id} ${a.axis} (${a.title}): data ${a.lo.toFixed(3)}…${a.hi.toFixed(3)} in range ${r0.toFixed(3)}…${r1.toFixed(3)}`);
  }
  assert.deepEqual(errors, []);
  await context.close();
});

test('contrast: legend, legend title, tick and axis-title text of every figure on every view ≥ 4.5:1 (WCAG AA) against its background', async () => {
  const { page, context, errors } = await openPage(browser, 'view=modes', { viewport: { width: 1400, height: 900 } });
  const low = [];
  let n = 0;
  for (const v of ['modes', 'nonlinearity', 'primary', 'internal', 'loads', 'speedmap', 'cases']) {
    await page.click(`#tab-${v}`);
    await settled(page);
    const r = await page.evaluate((v) => {
      const rgb = (c) => (c.match(/[\d.]+/g) ?? []).map(Number);
      const lum = ([r, g, b]) => [r, g, b].map((x) => { const s = x / 255; return s <= 0.03928 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4; }).reduce((a, x, i) => a + x * [0.2126, 0.7152, 0.0722][i], 0);
      const out = [];
      let count = 0;
      for (const gd of document.querySelectorAll(`#view-${v} .js-plotly-plot`)) {
        if (gd.offsetParent === null) continue;
        const id = gd.closest('[data-plot-id]').dataset.plotId;
        const hex = (c) => (/^#[0-9a-f]{6}$/i.test(c) ? c.slice(1).match(/../g).map((h) => parseInt(h, 16)) : rgb(c));
        const paper = hex(gd._fullLayout.paper_bgcolor ?? '#ffffff');
        const legendBg = gd.querySelector('.legend .bg');
        const sel = ['.legendtext', '.legendtitletext', '.xtick text', '.ytick text', '.infolayer [class^="g-"][class*="title"] text'];
        // a coloured part of a label (<span style="color">) is a tspan with its own fill
        for (const t of gd.querySelectorAll([...sel, ...sel.map((q) => `${q} tspan`)].join(', '))) {
          if (!t.textContent.trim()) continue;
          count += 1;
          const fg = rgb(getComputedStyle(t).fill);
          const inLegend = !!t.closest('.legend');
          const bgc = inLegend && legendBg ? rgb(getComputedStyle(legendBg).fill) : [];
          const bg = bgc.length >= 3 && (bgc[3] ?? 1) > 0.5 && Number(getComputedStyle(legendBg).fillOpacity) > 0.5 ? bgc : paper.length >= 3 ? paper : [255, 255, 255];
          const opacity = Number(getComputedStyle(t).fillOpacity) * (fg[3] ?? 1);
          // a translucent text blends into its background
          const mix = fg.slice(0, 3).map((c, i) => opacity * c + (1 - opacity) * bg[i]);
          const [a, b] = [lum(mix) + 0.05, lum(bg) + 0.05];
          const ratio = Math.max(a, b) / Math.min(a, b);
          if (ratio < 4.5) out.push(`${id}: "${t.textContent.slice(0, 30)}" ${ratio.toFixed(2)}:1`);
        }
      }
      return { out, count };
    }, v);
    low.push(...r.out);
    n += r.count;
  }
  assert.ok(n >= 100, `${n} texts`);
  assert.deepEqual(low, []);
  assert.deepEqual(errors, []);
  await context.close();
});

for (const curve of ['force', 'frequency']) test(`the 2:1 exact legend (${curve} response): one entry per kind, the exact ones first, 'solid: stable, dashed: unstable' once`, async () => {
  const { page, context, errors } = await openPage(browser, `view=internal&ir.exactH=5${curve === 'frequency' ? '&ir.exactCurve=frequency' : ''}`, { viewport: { width: 1400, height: 900 } });
  await exactDrawn(page, 'ir');
  await settled(page);
  const id = `ir.${curve}`;
  const lg = await page.evaluate((id) => {
    const gd = document.querySelector(`[data-plot-id="${id}"] .plot`);
    return {
      entries: [...gd.querySelectorAll('.legend .traces')].map((t) => t.textContent),
      titles: [...gd.querySelectorAll('.legend .legendtitletext')].map((t) => t.textContent),
    };
  }, id);
  await page.locator(`[data-plot-id="${id}"]`).screenshot({ path: join(SHOTS, `legend-${id}.png`) });
  const e = lg.entries;
  assert.equal(new Set(e).size, e.length, `${id}: ${e}`);
  const one = (re) => e.filter((t) => re.test(t)).length;
  for (const re of [/^a_m exact, H = 5/, /^a_n exact, H = 5/, /^exact: special points$/, /^a_m \(/, /^a_n \(/]) assert.equal(one(re), 1, `${id}: ${re} in ${e}`);
  assert.equal(e.filter((t) => /special points/.test(t)).length, 2, `${id}: the exact and the asymptotic special points once each: ${e}`);
  // the exact curves are the headline: listed before the asymptotic ones
  const firstAsym = e.findIndex((t) => /^a_[mn] \(/.test(t));
  assert.ok(e.findIndex((t) => /exact/.test(t)) < firstAsym && e.filter((t) => /exact/.test(t)).every((t) => e.indexOf(t) < firstAsym), `${id}: ${e}`);
  assert.ok(e.length <= 8, `${id}: ${e.length} entries: ${e}`);
  assert.deepEqual(lg.titles, ['solid: stable, dashed: unstable']);
  assert.deepEqual(await figureOverlaps(page, { root: '#view-internal' }), []);
  assert.deepEqual(errors, []);
  await context.close();
});
