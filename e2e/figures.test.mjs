// Browser tests of the figures' legibility (issue 22, items 3 and 7), measured in the page:
// the exact overlay on the Primary view (curves fill the plot, one legend entry per kind,
// labels inside the plot area and clear of the validity label, the validity box once per view),
// log and km/h ticks, the mode-shape labels' size, the ξ curves of Fig. 7b. Run by
// scripts/test-browser.sh.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync } from 'node:fs';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { launch, openPage, settled, figureOverlaps } from './helpers.mjs';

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

test('item 3: the exact overlay on the Primary view: curves fill the plot, one legend entry per kind, labels inside and clear, the validity box once', async () => {
  const { page, context, errors } = await openPage(browser, 'view=primary&pr.exact=1&pr.exactH=5');
  await page.waitForFunction(() => (window.__rb.exact?.pr?.runs.length ?? 0) > 0, null, { timeout: 300000 });
  await settled(page);
  await page.locator('[data-plot-id="pr.frc"]').screenshot({ path: join(SHOTS, 'item3-frc.png') });
  await page.locator('[data-plot-id="pr.outputs"]').screenshot({ path: join(SHOTS, 'item3-outputs.png') });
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
  // the validity box above the figures once per view (each figure keeps its label)
  const boxes = await page.$$eval('#view-primary .plot-warning', (ws) => ws.filter((w) => !w.hidden && w.offsetParent !== null).length);
  assert.equal(boxes, 1, 'one validity box in the Primary view');
  assert.deepEqual(errors, []);
  await context.close();
});
