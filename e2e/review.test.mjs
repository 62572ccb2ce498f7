// Browser tests of the page for a design review (issue 22): an error only at a field the user
// touched and no verdict from invalid inputs (item 2), the exports' excitation, version and
// units (item 10). Run by scripts/test-browser.sh.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync, readFileSync } from 'node:fs';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { launch, openPage, settled } from './helpers.mjs';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');
const DOWNLOADS = join(ROOT, 'artifacts', 'downloads', 'review');
mkdirSync(DOWNLOADS, { recursive: true });

let browser;
before(async () => {
  browser = await launch();
});
after(async () => {
  await browser?.close();
});

async function edit(page, sel, value) {
  const n = await page.evaluate(() => window.__rb.recomputes.length);
  await page.fill(sel, value);
  await page.waitForFunction((k) => window.__rb.recomputes.length > k, n, { timeout: 60000 });
  await settled(page);
}
const visibleErrors = (page) => page.$$eval('.field-error', (es) => es.filter((e) => !e.hidden).map((e) => `${e.id}: ${e.textContent}`));
const frcOmega = (page) => page.evaluate(() => {
  const d = document.querySelector('[data-plot-id="pr.frc"] .plot');
  const xs = d.data.filter((t) => /^asymptotic \(eq\. 33\)/.test(t.name ?? '')).flatMap((t) => Array.from(t.x));
  return [Math.min(...xs), Math.max(...xs)];
});

test('item 2: a heavy roller moves the default σ window with ω1; no verdict from invalid inputs', async () => {
  const { page, context, errors } = await openPage(browser, 'view=primary');
  const w0 = await frcOmega(page);
  assert.match(await page.getAttribute('#pr-smin', 'placeholder'), /^−?-?0\.06 \(default\)$/);
  await edit(page, '#in-mP-0', '80 t');
  // no error anywhere (the user touched only P1's mass), results fresh, the FRC around the new ω1
  assert.deepEqual(await visibleErrors(page), []);
  assert.equal(await page.isVisible('#stale'), false);
  const st = await page.evaluate(() => ({ ok: window.__rb.lastRecompute.ok, danger: window.__rb.danger.level }));
  assert.equal(st.ok, true);
  assert.notEqual(st.danger, 'stale');
  const w1 = await page.evaluate(async () => {
    const l = await import('./pkg/roller_battery.js');
    const p = l.defaultParams();
    p.mP[0] = 80000;
    return l.modal(p).omega[0];
  });
  const [a, b] = await frcOmega(page);
  assert.ok(w1 < 0.06, `ω1 = ${w1} with 80 t: the library's ±0.06 would be outside [−ω, ω]`);
  assert.ok(a > 0 && a < w1 && b > w1 && b < 2 * w1, `FRC window [${a}, ${b}] around ω1 = ${w1} (was [${w0}])`);
  assert.ok(Math.abs((b - w1) / w1 - (w0[1] - 0.3623) / 0.3623) < 0.2, 'the same relative width');
  const ph = await page.getAttribute('#pr-smin', 'placeholder');
  assert.match(ph, /\(default\)$/);
  assert.ok(Math.abs(Number(ph.split(' ')[0].replace('−', '-')) - (a - w1)) < 0.02 * w1, `placeholder ${ph}`);
  // an explicit window outside [−ω, ω]: the rule at σ min in the page's words; no verdict
  await edit(page, '#pr-smin', '-1');
  await edit(page, '#pr-smax', '1');
  const err = await page.textContent('#pr-smin-err');
  assert.match(err, /^σ min, σ max: must lie within \[/);
  assert.doesNotMatch(err, /options\./);
  assert.equal(await page.isVisible('#stale'), true);
  assert.equal(await page.getAttribute('#danger-top', 'data-level'), 'stale');
  assert.match(await page.textContent('#danger-top'), /^No verdict: an input is invalid/);
  assert.equal(await page.getAttribute('#danger', 'data-level'), 'stale');
  assert.equal(await page.inputValue('#pr-smin'), '-1', 'what was typed stays');
  await edit(page, '#pr-smin', '');
  await edit(page, '#pr-smax', '');
  assert.notEqual(await page.getAttribute('#danger-top', 'data-level'), 'stale');
  // an invalid parameter: no verdict either
  await edit(page, '#in-mP-3', '0');
  assert.equal(await page.getAttribute('#danger-top', 'data-level'), 'stale');
  assert.equal(await page.evaluate(() => window.__rb.danger.level), 'stale');
  await edit(page, '#in-mP-3', '72.6719');
  assert.notEqual(await page.getAttribute('#danger-top', 'data-level'), 'stale');
  assert.deepEqual(errors, []);
  await context.close();
});

async function grab(page, id, kind, tag) {
  const [dl] = await Promise.all([page.waitForEvent('download', { timeout: 30000 }), page.click(`[data-plot-id="${id}"] .plot-tools button:text-is("${kind}")`)]);
  const path = join(DOWNLOADS, `${tag}-${dl.suggestedFilename()}`);
  await dl.saveAs(path);
  return readFileSync(path, 'utf8');
}
const parseCsv = (text) => {
  const lines = text.trim().split('\n');
  const meta = Object.fromEntries(lines.filter((l) => l.startsWith('# ') && l.includes('=')).map((l) => [l.slice(2, l.indexOf('=')), l.slice(l.indexOf('=') + 1)]));
  const rows = lines.filter((l) => !l.startsWith('#'));
  return { meta, header: rows[0].split(','), rows: rows.slice(1).map((r) => r.split(',')) };
};

test('item 10: CSV and JSON carry the excitation (Ω, Vc), the version and the column units; CSV in engineering units', async () => {
  const { page, context, errors } = await openPage(browser, 'view=primary');
  const version = await page.evaluate(async () => (await import('./pkg/roller_battery.js')).version());
  const model = parseCsv(await grab(page, 'pr.outputs', 'CSV', 'model'));
  assert.equal(model.meta.version, version);
  const x = JSON.parse(model.meta.excitation);
  assert.equal(x.bigOmega, 0.3623);
  assert.ok(x.vc_kmh > 0 && Math.abs(x.vc_kmh - Number(await page.inputValue('#x-vc'))) < 1e-3 * x.vc_kmh, `Vc ${x.vc_kmh}`);
  assert.match(model.meta.units, /^model/);
  for (const h of ['bigOmega [1/tc]', 'p8 [Lhb]', 'sigma [1/tc]']) assert.ok(model.header.includes(h), `${h} in ${model.header}`);
  const json = JSON.parse(await grab(page, 'pr.frc', 'JSON', 'model'));
  assert.equal(json.version, version);
  assert.equal(json.excitation.bigOmega, 0.3623);
  assert.equal(json.units.bigOmega, '1/tc');
  assert.equal(json.units.a, '–');
  // engineering units: Ω as Vc [km/h], displacements in mm, the same rows
  const n = await page.evaluate(() => window.__rb.recomputes.length);
  await page.selectOption('#units', 'eng');
  await page.waitForFunction((k) => window.__rb.recomputes.length > k, n);
  await settled(page);
  const eng = parseCsv(await grab(page, 'pr.outputs', 'CSV', 'eng'));
  assert.match(eng.meta.units, /^engineering/);
  assert.ok(eng.header.includes('Vc [km/h]') && eng.header.includes('p8 [mm]'), String(eng.header));
  assert.ok(!eng.header.includes('bigOmega [1/tc]'));
  const col = (t, h) => t.header.indexOf(h);
  const r0 = model.rows.find((r) => r[col(model, 'p8 [Lhb]')] !== '');
  const e0 = eng.rows.find((r) => r[col(eng, 'p8 [mm]')] !== '');
  const k = x.vc_kmh / x.bigOmega;
  assert.ok(Math.abs(Number(e0[col(eng, 'Vc [km/h]')]) - k * Number(r0[col(model, 'bigOmega [1/tc]')])) < 1e-9 * k, 'Ω × km/h per unit Ω');
  assert.ok(Math.abs(Number(e0[col(eng, 'p8 [mm]')]) - 1e3 * x.lengthScale_m * Number(r0[col(model, 'p8 [Lhb]')])) < 1e-9, 'Lhb → mm');
  assert.deepEqual(errors, []);
  await context.close();
});

test('item 6: on a phone a jump link leads to the parameters, the danger line to the cable-speed field; the state stays in the URL', async () => {
  const { page, context, errors } = await openPage(browser, 'view=primary&x.lambda=0.005', { viewport: { width: 390, height: 844 } });
  const hash = await page.evaluate(() => location.hash);
  assert.equal(await page.isVisible('#jump-params'), true);
  const before = await page.evaluate(() => document.getElementById('editor').getBoundingClientRect().top);
  assert.ok(before > 2000, `the parameters start ${before} px down`);
  await page.click('#jump-params');
  await page.waitForTimeout(200);
  const top = await page.evaluate(() => document.getElementById('editor').getBoundingClientRect().top);
  assert.ok(top >= -2 && top < 400, `the parameters on screen (${top}; the page ends below them)`);
  assert.equal(await page.evaluate(() => location.hash), hash, 'the fragment keeps the state');
  assert.equal(await page.isVisible('#url-message'), false);
  await page.evaluate(() => window.scrollTo(0, 0));
  await page.click('#danger-top a.jump-field');
  await page.waitForTimeout(200);
  assert.equal(await page.evaluate(() => document.activeElement.id), 'x-vc');
  assert.equal(await page.isVisible('#x-vc'), true, 'the folded Excitation group is opened');
  const r = await page.evaluate(() => document.getElementById('x-vc').getBoundingClientRect().top);
  assert.ok(r >= 0 && r < 844, `the field on screen (${r})`);
  assert.equal(await page.evaluate(() => location.hash), hash);
  // hidden on a laptop
  await page.setViewportSize({ width: 1400, height: 900 });
  assert.equal(await page.isVisible('#jump-params'), false);
  assert.deepEqual(errors, []);
  await context.close();
});

test('item 5: the speed map labels every row, one distinct colour per kind, labels inside, a usable width on a phone', async () => {
  for (const viewport of [{ width: 390, height: 844 }, { width: 1400, height: 900 }]) {
    const { page, context, errors } = await openPage(browser, 'view=speedmap', { viewport });
    const r = await page.evaluate(() => {
      const d = document.querySelector('[data-plot-id="sm.map"] .plot');
      const ticks = [...d.querySelectorAll('.yaxislayer-above .ytick text, .yaxislayer-above text')].map((t) => t.textContent);
      const rows = new Set(d.data.flatMap((t) => t.y));
      const svg = d.querySelector('.main-svg').getBoundingClientRect();
      const ann = [...d.querySelectorAll('.annotation')].map((a) => a.getBoundingClientRect()).map((b) => [b.left, b.top, b.right, b.bottom]);
      const panel = d.querySelector('.draglayer .nsewdrag').getBoundingClientRect();
      return { ticks, rows: [...rows], colors: d.data.map((t) => t.marker.color), names: d.data.map((t) => t.name), svg: [svg.left, svg.top, svg.right, svg.bottom], ann, panelWidth: panel.width, table: document.querySelectorAll('#speed-table tbody tr').length };
    });
    assert.deepEqual([...r.ticks].sort(), [...r.rows].sort(), 'every row labelled');
    assert.ok(r.rows.length >= 8 && r.rows.every((y) => /^mode \d+ · /.test(y)), String(r.rows));
    assert.ok(r.table > r.rows.length, 'the table lists every range');
    assert.equal(new Set(r.colors).size, r.colors.length, `one colour per kind: ${r.colors}`);
    const hex = (c) => c.match(/\w\w/g).map((h) => parseInt(h, 16));
    const far = (a, b) => Math.hypot(...hex(a).map((v, i) => v - hex(b)[i]));
    for (let i = 0; i < r.colors.length; i++) for (let j = i + 1; j < r.colors.length; j++) assert.ok(far(r.colors[i], r.colors[j]) > 90, `${r.names[i]} vs ${r.names[j]}: ${r.colors[i]} ${r.colors[j]}`);
    for (const a of r.ann) assert.ok(a[0] >= r.svg[0] - 1 && a[2] <= r.svg[2] + 1 && a[1] >= r.svg[1] - 1, `label inside the figure: ${a} in ${r.svg}`);
    for (let i = 0; i < r.ann.length; i++) for (let j = i + 1; j < r.ann.length; j++) {
      const [a, b] = [r.ann[i], r.ann[j]];
      assert.ok(Math.min(a[2], b[2]) - Math.max(a[0], b[0]) <= 1 || Math.min(a[3], b[3]) - Math.max(a[1], b[1]) <= 1, `labels apart: ${a} / ${b}`);
    }
    assert.ok(r.panelWidth >= 0.6 * viewport.width - 40, `plot ${r.panelWidth} px wide at ${viewport.width}`);
    assert.deepEqual(errors, []);
    await context.close();
  }
});

test('item 8: the report\'s page 1 holds the case, the verdict and the key numbers; the default report is at most 4 A4 pages', async () => {
  const { page, context, errors } = await openPage(browser, '');
  await page.evaluate(() => { window.print = () => {}; });
  await page.click('#print-report');
  await page.waitForFunction(() => window.__rb.report && window.__rb.report.ready, null, { timeout: 30000 });
  assert.equal(await page.evaluate(() => window.__rb.report.error), undefined);
  // A4 at 96 px/in with the 12 mm margins of @page: 703 × 1032 px of content per page
  const A4 = { width: 703, height: 1032 };
  await page.setViewportSize(A4);
  await page.emulateMedia({ media: 'print' });
  await page.waitForTimeout(300);
  const r = await page.evaluate(() => {
    const rep = document.getElementById('report');
    const y0 = rep.getBoundingClientRect().top;
    const bottom = (sel) => { const e = rep.querySelector(sel); return e ? e.getBoundingClientRect().bottom - y0 : null; };
    const key = [...rep.querySelectorAll('table')].find((t) => /Key numbers/.test(t.caption?.textContent ?? ''));
    return {
      h1: rep.querySelector('h1')?.textContent, kase: rep.querySelector('.report-case')?.textContent,
      verdict: rep.querySelector('.report-verdict')?.textContent, level: rep.querySelector('.report-verdict')?.dataset.level,
      keyRows: key ? [...key.tBodies[0].rows].map((tr) => tr.cells[0].textContent) : [],
      keyBottom: key ? key.getBoundingClientRect().bottom - y0 : null, verdictBottom: bottom('.report-verdict'), height: rep.scrollHeight,
    };
  });
  assert.match(r.h1, /report/);
  assert.match(r.kase, /^Case: Joint fit/);
  assert.match(r.verdict, /^DANGER at the operating speed Vc = 1\.554 km\/h/);
  assert.equal(r.level, 'danger');
  for (const k of ['Excitation', 'Natural frequencies f1–f8', 'Folds / multistable band', 'Largest stable P8 displacement', 'Roller loads', 'Validity']) assert.ok(r.keyRows.includes(k), `${k} in ${r.keyRows}`);
  assert.ok(r.keyBottom !== null && r.keyBottom <= A4.height, `the key numbers end on page 1 (${r.keyBottom} px of ${A4.height})`);
  // the pages as images (slices of the print layout), and the real pagination of the PDF
  const pagesShown = Math.ceil(r.height / A4.height);
  for (let i = 0; i < pagesShown; i++) await page.screenshot({ path: join(DOWNLOADS, `report-page-${i + 1}.png`), fullPage: true, clip: { x: 0, y: i * A4.height, width: A4.width, height: A4.height } });
  const pdf = await page.pdf({ format: 'A4', printBackground: true });
  const pages = (pdf.toString('latin1').match(/\/Type\s*\/Page[^s]/g) ?? []).length;
  console.log(`report: ${pages} A4 pages, page-1 key numbers end at ${Math.round(r.keyBottom)} px of ${A4.height}`);
  assert.ok(pages >= 2 && pages <= 4, `${pages} A4 pages`);
  // with a pinned baseline and a modified case: the comparison on page 1, the modified name
  await page.emulateMedia({ media: 'screen' });
  await page.setViewportSize({ width: 1400, height: 900 });
  await page.click('#report-close');
  await page.click('#tab-cases');
  await settled(page);
  await page.click('#pin-baseline');
  await settled(page);
  await edit(page, '#in-cableTension', '500 kN');
  await page.click('#print-report');
  await page.waitForFunction(() => window.__rb.report && window.__rb.report.ready, null, { timeout: 30000 });
  const cmp = await page.evaluate(() => {
    const t = [...document.querySelectorAll('#report table')].find((x) => /pinned baseline/.test(x.caption?.textContent ?? ''));
    return { kase: document.querySelector('#report .report-case').textContent, rows: t ? [...t.tBodies[0].rows].map((r) => [...r.cells].map((c) => c.textContent)) : null };
  });
  assert.match(cmp.kase, /\(modified\)$/);
  assert.ok(cmp.rows && cmp.rows.length >= 8, JSON.stringify(cmp.rows));
  assert.match(cmp.rows[0][3], /%$/);
  assert.notEqual(cmp.rows[0][1], cmp.rows[0][2], 'f1 differs from the baseline');
  assert.deepEqual(errors, []);
  await context.close();
});

test('item 4: where the closed form is off by > 5 %: sorted, merged ranges, in km/h in engineering units, the largest difference with its place', async () => {
  const { page, context, errors } = await openPage(browser, 'view=primary&pr.exactH=5&pr.exactWmin=0.34&pr.exactWmax=0.38&units=eng');
  await page.check('#pr-exact');
  await page.waitForFunction(() => (window.__rb.exact?.pr?.runs.length ?? 0) > 0, null, { timeout: 120000 });
  await settled(page);
  const text = await page.textContent('#pr-exact-summary');
  const m = /largest difference ([\d.]+) % at Ω = ([\d.]+) \(([\d.]+) km\/h\); off by more than 5 % \(or no stable counterpart\) on Ω ∈ (.*?)\.( |$)/.exec(text);
  assert.ok(m, text);
  const ranges = m[4].split(/, (?=\d)/).map((r) => {
    const q = /^([\d.]+)(?:–([\d.]+))? \(([\d.]+)(?:–([\d.]+))? km\/h\)$/.exec(r);
    assert.ok(q, `range "${r}" with its speeds`);
    return [Number(q[1]), Number(q[2] ?? q[1]), Number(q[3]), Number(q[4] ?? q[3])];
  });
  for (let i = 1; i < ranges.length; i++) assert.ok(ranges[i][0] > ranges[i - 1][1], `sorted and disjoint: ${m[4]}`);
  for (const [a, , v] of ranges) assert.ok(Math.abs(v / a - Number(m[3]) / Number(m[2])) < 0.01 * (v / a), 'km/h per unit Ω as at the largest difference');
  const at = Number(m[2]);
  assert.ok(at >= 0.34 && at <= 0.38, `the largest difference inside the window (${at})`);
  assert.deepEqual(errors, []);
  await context.close();
});

test('item 7: a decimal comma is read ("0,005"), an ambiguous one named; 500 km/h is said to be above the service range', async () => {
  const { page, context, errors } = await openPage(browser, 'view=primary');
  await edit(page, '#x-lambda', '0,005');
  assert.deepEqual(await visibleErrors(page), []);
  assert.equal(await page.evaluate(() => window.__rb.lastRecompute.ok), true);
  assert.match(await page.evaluate(() => location.hash), /x\.lambda=0\.005(&|$)/, 'the link carries a point');
  assert.equal(await page.inputValue('#x-lambda'), '0,005', 'what was typed stays');
  await edit(page, '#in-mP-3', '72,5');
  assert.deepEqual(await visibleErrors(page), []);
  assert.match(await page.evaluate(() => location.hash), /p\.mP=[^&]*,72\.5,/, 'an array value with a decimal comma keeps the list');
  await edit(page, '#in-cableTension', '455,000 kN');
  assert.match(await page.textContent('#err-cableTension'), /a decimal comma or a thousands separator\? Write 455\.000 or 455000/);
  await edit(page, '#in-cableTension', '455 kN');
  assert.equal(await page.isVisible('#x-vc-note'), false);
  await edit(page, '#x-vc', '500 km/h');
  assert.equal(await page.isVisible('#x-vc-note'), true);
  assert.match(await page.textContent('#x-vc-note'), /^500 km\/h is above the service range \(up to 30 km\/h.*ropeways run at most about 12 m\/s = 43\.2 km\/h/);
  await edit(page, '#x-vc', '20 km/h');
  assert.equal(await page.isVisible('#x-vc-note'), false);
  assert.deepEqual(errors, []);
  await context.close();
});

test('item 11 and 7: a glossary of the symbols; every figure has a text alternative (axes, ranges, curves)', async () => {
  const { page, context, errors } = await openPage(browser, 'view=primary');
  const terms = await page.$$eval('#glossary dt', (ds) => ds.map((d) => d.textContent));
  for (const t of ['λ', 'ξ', 'Ω', 'σ, σ1, σ2', 'a, a_m, a_n', 'Γ', 'saturation, λ*']) assert.ok(terms.includes(t), `${t} in ${terms}`);
  await page.click('#glossary > summary');
  assert.equal(await page.isVisible('#glossary dd'), true);
  const alts = await page.$$eval('#view-primary .plot[aria-describedby]', (ds) => ds.map((d) => [d.closest('[data-plot-id]').dataset.plotId, document.getElementById(d.getAttribute('aria-describedby'))?.textContent ?? '']));
  assert.ok(alts.length >= 4, JSON.stringify(alts));
  for (const [id, t] of alts) assert.match(t, /Axes: .*Ω from 0\.3\d* to 0\.[34]\d*.* \d+ curves?: /, `${id}: ${t}`);
  assert.deepEqual(errors, []);
  await context.close();
});

test('item 9: against a pinned baseline the Cases view lists what differs, the fold and lift-off speeds, and flags a Γ driven by a near-2:1 pair', async () => {
  const { page, context, errors } = await openPage(browser, 'view=cases');
  await page.click('#pin-baseline');
  await settled(page);
  // a 20 % stiffer lining is one edit: "scale all by" 1,2 (a bad factor is named, nothing changes)
  const k0 = await page.evaluate(() => window.__rb && document.getElementById('in-contactStiffness-0').value);
  await page.fill('#scale-contactStiffness', 'x2');
  await page.click('#scale-contactStiffness-apply');
  assert.match(await page.textContent('#err-contactStiffness'), /scale factor "x2" must be a number > 0/);
  assert.equal(await page.inputValue('#in-contactStiffness-0'), k0);
  const n = await page.evaluate(() => window.__rb.recomputes.length);
  await page.fill('#scale-contactStiffness', '1,2');
  await page.click('#scale-contactStiffness-apply');
  await page.waitForFunction((k) => window.__rb.recomputes.length > k, n);
  await settled(page);
  const ks = await page.evaluate(async () => {
    const l = await import('./pkg/roller_battery.js');
    return [l.defaultParams().contactStiffness, window.__rb.lastRecompute.ok];
  });
  assert.equal(ks[1], true);
  for (let i = 0; i < 8; i++) assert.ok(Math.abs(Number(await page.inputValue(`#in-contactStiffness-${i}`)) / (1.2 * ks[0][i]) - 1) < 1e-5, `P${i + 1} ×1.2`);
  await edit(page, '#in-cableTension', '500 kN');
  const items = await page.$$eval('#baseline-diff li', (ls) => ls.map((l) => l.textContent));
  assert.match(items[0], /^What differs from the baseline \(2\):/);
  assert.ok(items.some((t) => /^K\b.*contact stiffness.*: every value ×1\.2$/.test(t)), JSON.stringify(items));
  assert.ok(items.some((t) => /^N0 \(cable tension\): 455070 → 500000 \(9\.87\d* %\)$/.test(t)), JSON.stringify(items));
  const rows = await page.$$eval('#compare-table tbody tr', (rs) => rs.map((r) => [...r.cells].map((c) => c.textContent)));
  const row = (q) => rows.find((r) => r[0] === q);
  for (const q of ['fold 1: Vc [km/h]', 'fold 2: Vc [km/h]', 'first lift-off: Vc [km/h]']) {
    assert.ok(row(q), `${q} in ${rows.map((r) => r[0])}`);
    assert.match(row(q)[4], /%$/);
  }
  const flag = await page.isVisible('#baseline-flags') ? await page.textContent('#baseline-flags') : '';
  const g = rows.filter((r) => /^Γ\d full basis$/.test(r[0])).map((r) => [r[0], Number(r[4].replace(' %', ''))]);
  const big = g.filter(([, p]) => Math.abs(p) > 50);
  if (big.length) assert.match(flag, /near-2:1 pair/, `${JSON.stringify(big)} flagged: ${flag}`);
  else assert.equal(flag, '');
  assert.deepEqual(errors, []);
  await context.close();
});

test('item 7: the Γ table is not clipped at 1400 px', async () => {
  const { page, context, errors } = await openPage(browser, 'view=nonlinearity', { viewport: { width: 1400, height: 900 } });
  const [sw, cw] = await page.evaluate(() => { const t = document.getElementById('gamma-table'); return [t.scrollWidth, t.parentElement.clientWidth]; });
  assert.ok(sw <= cw, `Γ table ${sw} px in ${cw} px`);
  assert.deepEqual(errors, []);
  await context.close();
});
