// Browser tests of embedding and of figure layout (issue 22, items 1, 4, 6): every plot id,
// from the link "Copy link" gives on its view plus `&embed=<id>` (the snippet of the figure's
// Embed button), loaded in a 640×440 iframe of a test page, is the only visible content and
// fits (no scroll; axis titles and legend inside the iframe; no overlapping boxes); and at
// 390, 768 and 1400 px the axis titles, legends and subplot panels of every figure on every
// view do not intersect. Numbers go to artifacts/metrics-embed.json.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync, writeFileSync } from 'node:fs';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { BASE, launch, openPage, settled, figureOverlaps, lowContrastText } from './helpers.mjs';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');
const ART = join(ROOT, 'artifacts');
const SHOTS = join(ART, 'screenshots', 'embed');
mkdirSync(SHOTS, { recursive: true });
const VIEWS = ['modes', 'nonlinearity', 'primary', 'internal', 'loads', 'speedmap', 'cases'];
const metrics = { embed: {}, overlaps: {} };
/** Plot id → the exact overlay drawn on it by default (its prefix in window.__rb.exact). */
const EXACT_FIGURES = { 'pr.frc': 'pr', 'pr.outputs': 'pr', 'ir.force': 'ir' };

let browser;
before(async () => {
  browser = await launch();
});
after(async () => {
  await browser?.close();
  writeFileSync(join(ART, 'metrics-embed.json'), JSON.stringify(metrics, null, 2));
  console.log('metrics (embed):', JSON.stringify(metrics));
});

/** Every plot id of a view and its Embed snippet (the button's), with the view's "Copy link". */
async function snippetsOf(page, view) {
  await page.click(`#tab-${view}`);
  await settled(page);
  await page.click('#copy-link');
  const link = await page.evaluate(() => location.href);
  const ids = await page.$$eval(`#view-${view} [data-plot-id]`, (cs) => cs.map((c) => c.dataset.plotId));
  const out = [];
  for (const id of ids) {
    await page.click(`[data-plot-id="${id}"] .plot-tools button:text-is("Embed")`);
    const snippet = await page.inputValue(`[data-plot-id="${id}"] .embed-code`);
    out.push({ id, link, snippet });
  }
  return out;
}

test('embedding: every plot id from its view\'s link fills a 640×440 iframe alone', async () => {
  const { page, context, errors } = await openPage(browser, '', { viewport: { width: 1400, height: 1000 } });
  const all = [];
  for (const v of VIEWS) all.push(...(await snippetsOf(page, v)));
  assert.ok(all.length >= 28, `plot ids found: ${all.map((x) => x.id).join(', ')}`);
  // the test page: one iframe of the snippet's size on a same-origin page
  const host = await context.newPage();
  const hostErrors = [];
  host.on('pageerror', (e) => hostErrors.push(e.message));
  host.on('console', (m) => m.type() === 'error' && hostErrors.push(m.text()));
  await host.goto(`${BASE}embed-example.html`);
  for (const { id, link, snippet } of all) {
    const m = /^<iframe src="([^"]+)" width="(\d+)" height="(\d+)" title="[^"]+" style="border:0" loading="lazy"><\/iframe>$/.exec(snippet);
    assert.ok(m, `snippet of ${id}: ${snippet}`);
    const src = m[1].replace(/&amp;/g, '&');
    assert.equal(src, `${link}${link.includes('#') ? '&' : '#'}embed=${id}`, 'the view\'s link plus &embed=');
    assert.deepEqual([m[2], m[3]], ['640', '440']);
    await host.evaluate(({ src }) => {
      document.body.replaceChildren();
      const f = document.createElement('iframe');
      Object.assign(f, { id: 'under-test', width: '640', height: '440', src });
      f.style.border = '0';
      document.body.style.margin = '0';
      document.body.appendChild(f);
    }, { src });
    const handle = await host.waitForSelector('#under-test');
    const frame = await handle.contentFrame();
    await frame.waitForFunction(() => window.__rb && window.__rb.ready, null, { timeout: 60000 });
    await settled(frame);
    // the figures that carry the exact overlay (on by default, issue 24): measured with it drawn
    const ex = EXACT_FIGURES[id];
    if (ex) {
      await frame.waitForFunction((p) => (window.__rb.exact?.[p]?.runs.length ?? 0) > 0, ex, { timeout: 300000 });
      await settled(frame);
    }
    const r = await frame.evaluate((id) => {
      const vis = (e) => {
        const s = getComputedStyle(e);
        const b = e.getBoundingClientRect();
        // (on screen: Plotly's text-measuring svg sits at −10000 px)
        return s.display !== 'none' && s.visibility !== 'hidden' && b.width > 0 && b.height > 0 && b.right > 0 && b.bottom > 0 && b.left < innerWidth && b.top < innerHeight;
      };
      const card = document.querySelector(`[data-plot-id="${id}"]`);
      const fig = card.querySelector('.plot, .drawing');
      const b = fig.getBoundingClientRect();
      const de = document.documentElement;
      return {
        shown: [...document.body.children].filter(vis).map((e) => e.dataset.plotId ?? e.tagName),
        cards: [...document.querySelectorAll('[data-plot-id]')].filter(vis).map((e) => e.dataset.plotId),
        inCard: [...card.children].filter(vis).map((e) => e.tagName.toLowerCase() + (e.className ? `.${String(e.className.baseVal ?? e.className).split(' ')[0]}` : '')),
        scroll: [de.scrollWidth, de.scrollHeight, de.clientWidth, de.clientHeight, document.body.scrollHeight],
        fig: [Math.round(b.top), Math.round(b.bottom), Math.round(b.width)],
        drawn: fig.tagName === 'svg' ? fig.childNodes.length > 0 : !!fig.querySelector('.main-svg'),
      };
    }, id);
    metrics.embed[id] = { figure: r.fig, scroll: r.scroll };
    assert.deepEqual(r.shown, [id], `${id}: only the card is shown (${r.shown})`);
    assert.deepEqual(r.cards, [id]);
    assert.ok(r.inCard.every((c) => /^(figcaption|a\.embed-open|div\.plot|svg\.drawing|p\.visually-hidden)$/.test(c)), `${id}: in the card only caption, link and figure: ${r.inCard}`);
    assert.ok(r.drawn, `${id}: drawn`);
    const [sw, sh, cw, ch, bh] = r.scroll;
    assert.ok(sh <= ch && sw <= cw && bh <= ch, `${id}: no scroll (${r.scroll})`);
    assert.ok(r.fig[1] <= 440 && r.fig[1] - r.fig[0] >= 0.85 * 440 - 30, `${id}: the figure fills the iframe (${r.fig})`);
    const bad = await figureOverlaps(frame, { inside: true });
    assert.deepEqual(bad, [], `${id}: axis titles, legend and panels inside and apart`);
    await host.screenshot({ path: join(SHOTS, `${id}.png`) });
  }
  assert.deepEqual(errors, []);
  assert.deepEqual(hostErrors, []);
  await context.close();
});

test('the embed example and the README snippet fit their iframes', async () => {
  const { page, context, errors } = await openPage(browser, '', { path: 'embed-example.html', viewport: { width: 900, height: 1200 } });
  for (const sel of ['#embed-frc', '#embed-ratios']) {
    const frame = await (await page.waitForSelector(sel)).contentFrame();
    await frame.waitForFunction(() => window.__rb && window.__rb.ready, null, { timeout: 60000 });
    await settled(frame);
    const [sh, ch] = await frame.evaluate(() => [document.documentElement.scrollHeight, document.documentElement.clientHeight]);
    assert.ok(sh <= ch, `${sel}: no scroll (${sh} > ${ch})`);
    assert.deepEqual(await figureOverlaps(frame, { inside: true }), [], sel);
  }
  // the snippet shown on the example page has the iframes' size
  const code = await page.textContent('pre code');
  assert.match(code, /width="640" height="440"/);
  await page.screenshot({ path: join(SHOTS, 'embed-example.png'), fullPage: true });
  assert.deepEqual(errors, []);
  await context.close();
});

for (const width of [390, 768, 1400]) {
  test(`figures at ${width} px: axis titles, legends and subplot panels do not overlap; labels at AA contrast`, async () => {
    const { page, context, errors } = await openPage(browser, '', { viewport: { width, height: 900 } });
    const found = {};
    for (const v of VIEWS) {
      await page.click(`#tab-${v}`);
      await settled(page);
      // the exact overlay (on by default, issue 24) drawn: its legend entries and labels too
      if (v === 'primary' || v === 'internal') {
        await page.waitForFunction((p) => (window.__rb.exact?.[p]?.runs.length ?? 0) > 0, v === 'primary' ? 'pr' : 'ir', { timeout: 300000 });
        await settled(page);
      }
      if (v === 'primary' && width === 1400) {
        // with sweep points drawn (their legend entries wrap the legend to more rows)
        for (const [sel, val] of [['#sw-n', '5'], ['#sw-periods', '60'], ['#sw-lambda', '0.001']]) await page.fill(sel, val);
        await page.selectOption('#sw-dir', 'both');
        await page.click('#sweep-run');
        await page.waitForFunction(() => /^Done/.test(document.getElementById('sweep-status').textContent), null, { timeout: 120000 });
        await page.waitForTimeout(100);
        await settled(page);
        const n = await page.evaluate(() => document.querySelector('[data-plot-id="pr.frc"] .plot').data.filter((t) => /time integration/.test(t.name)).length);
        assert.equal(n, 2, 'up and down sweep points drawn');
      }
      const bad = await figureOverlaps(page, { root: `#view-${v}` });
      // (item 7) every label drawn on a figure at WCAG AA contrast
      bad.push(...(await lowContrastText(page, { root: `#view-${v}` })));
      found[v] = bad;
      if (bad.length) await page.screenshot({ path: join(SHOTS, `overlap-${width}-${v}.png`), fullPage: true });
    }
    metrics.overlaps[width] = Object.fromEntries(Object.entries(found).map(([v, b]) => [v, b.length]));
    assert.deepEqual(Object.values(found).flat(), [], JSON.stringify(found));
    assert.deepEqual(errors, []);
    await context.close();
  });
}
