// Browser tests of the roller loads (issue 13): the Roller loads view, its exports and URL state,
// the lift-off markers on the FRC, a bad static load at its field, the exact responses in the
// view, the speed map's lift-off and rope-passing rows, and the print report (print media, PDF).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync, writeFileSync, statSync } from 'node:fs';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { BASE, launch, openPage, settled } from './helpers.mjs';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');
const ART = join(ROOT, 'artifacts');
const SHOTS = join(ART, 'screenshots');
const DOWNLOADS = join(ART, 'downloads');
mkdirSync(SHOTS, { recursive: true });
mkdirSync(DOWNLOADS, { recursive: true });

let browser;
before(async () => {
  browser = await launch();
});
after(async () => browser?.close());

const open = (hash = '', viewport = { width: 1400, height: 1000 }) => openPage(browser, hash, { viewport });

const traces = (page, id) => page.evaluate((id) => {
  const d = document.querySelector(`[data-plot-id="${id}"] .plot`);
  return d && d.data ? d.data.map((t) => ({ name: t.name, type: t.type, x: Array.from(t.x ?? []), y: Array.from(t.y ?? []), base: t.base ? Array.from(t.base) : null })) : null;
}, id);

test('roller loads view: bars at Ω against static and allowable, margin and load ratio along the FRC, exports, URL', async () => {
  const { page, context, errors } = await open('view=loads');
  assert.equal(await page.getAttribute('#tab-loads', 'aria-selected'), 'true');
  const bars = await traces(page, 'rl.bars');
  // three asymptotic states at the paper's Ω = 0.3623 and the static-load marks
  const states = bars.filter((t) => t.type === 'bar');
  assert.equal(states.length, 3, JSON.stringify(bars.map((t) => t.name)));
  const st = bars.find((t) => t.name === 'static load');
  assert.equal(st.y.length, 8);
  assert.ok(st.y.every((v) => Math.abs(v - 2 * 455.06989593223954 * Math.sin(0.24 / 16)) < 1e-6), JSON.stringify(st.y));
  // every bar spans its static load (min ≤ static ≤ max)
  for (const b of states) b.base.forEach((lo, i) => assert.ok(lo <= st.y[i] + 1e-9 && lo + b.y[i] >= st.y[i] - 1e-9, `${b.name} P${i + 1}`));
  const margin = await traces(page, 'rl.margin');
  assert.ok(margin.some((t) => /asymptotic branch 1/.test(t.name ?? '') && t.y.some((v) => v < 0)), 'the margin goes below zero at the paper’s λ');
  const summary = await page.textContent('#rl-summary');
  assert.match(summary, /Static loads 13\.65, 13\.65/);
  assert.match(summary, /the rope first lifts off P\d at Ω = 0\.3\d+ \(\d+(\.\d+)? km\/h\)/);
  assert.match(await page.textContent('[data-plot-id="rl.bars"] .plot-note'), /lifts off/);
  await page.screenshot({ path: join(SHOTS, 'loads.png'), fullPage: true });
  // exports
  for (const [btn, ext] of [['PNG', 'png'], ['SVG', 'svg'], ['CSV', 'csv'], ['JSON', 'json']]) {
    const [dl] = await Promise.all([page.waitForEvent('download'), page.click(`[data-plot-id="rl.margin"] button:has-text("${btn}")`)]);
    assert.match(dl.suggestedFilename(), new RegExp(`rl-margin.*\\.${ext}$`));
    const path = join(DOWNLOADS, `loads-${dl.suggestedFilename()}`);
    await dl.saveAs(path);
    assert.ok(statSync(path).size > 200, `${ext} export not empty`);
  }
  // a smaller load: no lift-off; the URL keeps the view and the static-load parameter
  await page.goto(`${BASE}index.html#view=loads&x.lambda=1e-5&p.staticLoads.deflectionAngle=0.4`);
  await page.reload();
  await page.waitForFunction(() => window.__rb && window.__rb.ready, null, { timeout: 60000 });
  await settled(page);
  assert.equal(await page.inputValue('#in-staticLoads-deflectionAngle'), '0.4');
  const s2 = await page.textContent('#rl-summary');
  assert.match(s2, /no lift-off/);
  assert.match(s2, /Static loads 22\.7/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('lift-off is marked on the FRC; a bad static load is named at its field', async () => {
  const { page, context, errors } = await open('view=primary');
  const frc = await traces(page, 'pr.frc');
  const lo = frc.find((t) => /lifts off/.test(t.name ?? ''));
  assert.ok(lo && lo.x.length > 0, 'lift-off markers at the paper’s λ');
  assert.match(await page.textContent('#pr-summary'), /outside the model's validity: the rope lifts off a roller \(first at Ω = 0\.3\d+, P\d\)/);
  await page.fill('#x-lambda', '1e-5');
  await page.waitForFunction(() => !/lifts off/.test(document.getElementById('pr-summary').textContent));
  await settled(page);
  assert.ok(!(await traces(page, 'pr.frc')).some((t) => /lifts off/.test(t.name ?? '')), 'no marker without lift-off');
  await page.fill('#in-staticLoads-deflectionAngle', '-1');
  await page.waitForFunction(() => !document.getElementById('stale').hidden);
  const msg = await page.textContent('#err-staticLoads-deflectionAngle');
  assert.match(msg, /^β \(rope deflection by the battery \(total\)\): must be > 0/);
  assert.equal(await page.inputValue('#in-staticLoads-deflectionAngle'), '-1', 'what the user typed is kept');
  // per-roller loads: all or none
  await page.fill('#in-staticLoads-deflectionAngle', '0.24');
  await page.fill('#in-staticLoads-perRoller-2', '5000');
  await page.waitForFunction(() => !document.getElementById('err-staticLoads-perRoller').hidden);
  assert.match(await page.textContent('#err-staticLoads-perRoller'), /give all 8 values or leave all blank/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('the exact responses and the speed map carry roller loads', async () => {
  const { page, context, errors } = await open('view=primary&pr.exactH=5&pr.exactWmin=0.34&pr.exactWmax=0.38');
  await page.check('#pr-exact');
  await page.waitForFunction(() => (window.__rb.exact?.pr?.runs.length ?? 0) > 0, null, { timeout: 120000 });
  await page.click('#tab-loads');
  await page.waitForFunction(() => /Exact periodic responses \(harmonic balance/.test(document.getElementById('rl-summary').textContent), null, { timeout: 30000 });
  await settled(page);
  assert.ok((await traces(page, 'rl.margin')).some((t) => /exact/.test(t.name ?? '')), 'exact margin curve');
  await page.click('#tab-speedmap');
  await page.waitForFunction(() => /lift-off, mode 1/.test(document.getElementById('speed-table').textContent), null, { timeout: 30000 });
  const table = await page.textContent('#speed-table');
  assert.match(table, /strand passing = f1/);
  assert.match(table, /rope lay = f1/);
  assert.match(await page.textContent('#sm-summary'), /strand passing f = Vc \/ 0\.045 m/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('print report: parameters, Table 1, Table 2, FRC, margins and speed map; print media renders, PDF', async () => {
  const { page, context, errors } = await open();
  await page.evaluate(() => { window.print = () => { window.__printed = (window.__printed ?? 0) + 1; }; });
  await page.click('#print-report');
  await page.waitForFunction(() => window.__rb.report && window.__rb.report.ready, null, { timeout: 30000 });
  const rep = await page.evaluate(() => ({ ...window.__rb.report, printed: window.__printed ?? 0 }));
  assert.equal(rep.error, undefined, rep.error);
  assert.equal(rep.figures, 3);
  assert.equal(rep.printed, 1);
  const info = await page.evaluate(() => {
    const r = document.getElementById('report');
    return {
      tables: [...r.querySelectorAll('table')].map((t) => [t.caption?.textContent ?? '', t.tBodies[0].rows.length]),
      plots: [...r.querySelectorAll('.report-figure')].map((d) => (d.data ? d.data.length : 0)),
      text: r.textContent,
    };
  });
  assert.ok(info.tables.some(([c, n]) => /Natural frequencies/.test(c) && n === 8), JSON.stringify(info.tables));
  assert.ok(info.tables.some(([c, n]) => /Nonlinearity coefficients/.test(c) && n === 4));
  assert.ok(info.tables.filter(([c]) => /Model parameters/.test(c)).reduce((s, [, n]) => s + n, 0) > 20, 'the parameters (in two tables side by side)');
  assert.ok(info.plots.every((n) => n > 0), JSON.stringify(info.plots));
  assert.match(info.text, /roller-battery \d+\.\d+\.\d+/);
  assert.match(info.text, /Folds at Ω = 0\.3/);
  await page.emulateMedia({ media: 'print' });
  const vis = await page.evaluate(() => ({ layout: getComputedStyle(document.querySelector('.layout')).display, report: getComputedStyle(document.getElementById('report')).display, header: getComputedStyle(document.querySelector('body > header')).display }));
  assert.deepEqual(vis, { layout: 'none', report: 'block', header: 'none' });
  await page.screenshot({ path: join(SHOTS, 'report-print.png'), fullPage: true });
  const pdf = await page.pdf({ format: 'A4', printBackground: true });
  writeFileSync(join(ART, 'report.pdf'), pdf);
  const pages = (pdf.toString('latin1').match(/\/Type\s*\/Page[^s]/g) ?? []).length;
  assert.ok(pdf.length > 20000 && pages >= 3 && pages <= 10, `PDF ${pdf.length} bytes, ${pages} pages`);
  console.log(`report PDF: ${pdf.length} bytes, ${pages} A4 pages`);
  assert.deepEqual(errors, []);
  await context.close();
});

test('the recalibrated case: its travelling-wave Lper against the speed conversion is pointed out', async () => {
  const { page, context, errors } = await open('case=recalibrated&view=loads');
  assert.equal(await page.isVisible('#x-lper-note'), true);
  assert.match(await page.textContent('#x-lper-note'), /uses Lper = 0\.0776 m/);
  // the roller loads are computed under that load: the summary names the static loads
  assert.match(await page.textContent('#rl-summary'), /Static loads 13\.65/);
  await page.fill('#x-lper', '0.0776');
  await page.waitForFunction(() => document.getElementById('x-lper-note').hidden);
  assert.deepEqual(errors, []);
  await context.close();
});
