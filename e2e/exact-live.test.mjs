// Browser test of issue 24's page half: the exact overlay (harmonic balance in the page's
// worker) is on by default on the Primary and 2:1 views and is the headline of the figure (the
// asymptotic curve listed after it, thinner); an edit recomputes it (debounced), a second edit
// while a run goes stops that run; the time from an edit to the exact curves drawn is printed
// and written to artifacts/exact-live.json (not asserted: the machine is shared). Run by
// scripts/test-browser.sh.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync, writeFileSync } from 'node:fs';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { launch, openPage, settled } from './helpers.mjs';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');
const ART = join(ROOT, 'artifacts');
mkdirSync(ART, { recursive: true });

let browser;
before(async () => {
  browser = await launch();
});
after(async () => {
  await browser?.close();
});

const EXACT = /^exact, H = \d+ \((stable|unstable|stability not computed)\)$/;

/**
 * Type `value` into `selector` and return the time [ms] from that input to the exact curves for
 * the new inputs drawn on pr.frc (more finished runs than `runs`, and the figure's exact traces
 * no longer marked "previous inputs"), polled every 5 ms in the page; null after `timeout` ms.
 */
async function editAndTimeDrawn(page, selector, value, { runs, timeout = 240000 }) {
  await page.evaluate(() => {
    window.__editAt = null;
  });
  await page.locator(selector).evaluate((e) => e.addEventListener('input', () => (window.__editAt = performance.now()), { once: true }));
  await page.fill(selector, value);
  return page.evaluate(async ({ runs, timeout, src }) => {
    const re = new RegExp(src);
    const gd = document.querySelector('[data-plot-id="pr.frc"] .plot');
    const t0 = performance.now();
    while (performance.now() - t0 < timeout) {
      const done = window.__rb.exact.pr.runs.length > runs;
      if (done && gd.data?.some((t) => re.test(t.name ?? ''))) return performance.now() - window.__editAt;
      await new Promise((r) => setTimeout(r, 5));
    }
    return null;
  }, { runs, timeout, src: EXACT.source });
}

const stats = (page) => page.evaluate(() => {
  const s = window.__rb.exact.pr;
  return { runs: s.runs.map((r) => ({ ms: r.ms, lambda: r.options.lambda })), restarts: s.restarts.length, starts: s.starts, cancels: s.cancels.length, errors: s.errors };
});

test('exact overlay live: on by default and the headline; an edit redraws it; a second quick edit stops the first run; the 2:1 view on by default', async () => {
  const { page, context, errors } = await openPage(browser, 'view=primary', { viewport: { width: 1400, height: 900 } });
  assert.equal(await page.isChecked('#pr-exact'), true, 'on by default');
  const tLoad = Date.now();
  await page.waitForFunction(() => (window.__rb.exact?.pr?.runs.length ?? 0) > 0, null, { timeout: 240000 });
  await settled(page);
  const first = await stats(page);
  const loadMs = Date.now() - tLoad;
  // the headline: the exact curves first in the legend, the asymptotic one after them, thinner
  const fig = await page.evaluate(() => {
    const gd = document.querySelector('[data-plot-id="pr.frc"] .plot');
    return {
      legend: [...gd.querySelectorAll('.legend .traces')].map((t) => t.textContent),
      widths: gd._fullData.filter((t) => /^(exact, H|asymptotic \(eq\. 33\))/.test(t.name)).map((t) => [t.name, t.line.width]),
    };
  });
  const iExact = fig.legend.findIndex((t) => EXACT.test(t));
  const iAsym = fig.legend.findIndex((t) => /^asymptotic \(eq\. 33\)/.test(t));
  assert.ok(iExact >= 0 && iAsym > iExact, `legend order: ${fig.legend}`);
  const w = (re) => Math.min(...fig.widths.filter(([n]) => re.test(n)).map(([, x]) => x));
  assert.ok(w(/^asymptotic/) < w(/^exact/), JSON.stringify(fig.widths));
  // the URL keeps its meaning: the default (on) is not written; off is written as pr.exact=0
  assert.doesNotMatch(page.url(), /pr\.exact=/);

  // one edit: λ 0.00827 → 0.008
  const ms1 = await editAndTimeDrawn(page, '#x-lambda', '0.008', { runs: first.runs.length });
  const s1 = await stats(page);
  assert.ok(ms1 !== null, 'the exact overlay is drawn for the edited λ');
  assert.equal(s1.runs.at(-1).lambda, 0.008);
  await settled(page);

  // two quick edits: the second one while the run for the first goes stops that run
  await page.fill('#x-lambda', '0.0075');
  await page.waitForFunction((k) => window.__rb.exact.pr.starts > k, s1.starts, { timeout: 60000 });
  const ms2 = await editAndTimeDrawn(page, '#x-lambda', '0.007', { runs: s1.runs.length });
  const s2 = await stats(page);
  assert.ok(ms2 !== null, 'the exact overlay is drawn for the second edit');
  assert.ok(s2.restarts > s1.restarts, `the first run was stopped (${s1.restarts} → ${s2.restarts} restarts)`);
  assert.deepEqual(s2.runs.slice(s1.runs.length).map((r) => r.lambda), [0.007], 'only the run for the last inputs finished');
  assert.deepEqual(s2.errors, []);
  await settled(page);
  const names = await page.evaluate(() => document.querySelector('[data-plot-id="pr.frc"] .plot').data.map((t) => t.name ?? ''));
  assert.ok(!names.some((n) => /previous inputs/.test(n)), names.join(', '));

  // the 2:1 view: on by default too
  await page.click('#tab-internal');
  assert.equal(await page.isChecked('#ir-exact'), true);
  const t2 = Date.now();
  await page.waitForFunction(() => (window.__rb.exact?.ir?.runs.length ?? 0) > 0, null, { timeout: 300000 });
  const irWall = Date.now() - t2;
  const ir = await page.evaluate(() => window.__rb.exact.ir.runs.map((r) => ({ ms: r.ms, curve: r.options.continuation })));
  await settled(page);
  assert.ok((await page.evaluate(() => document.querySelector('[data-plot-id="ir.force"] .plot').data.some((t) => /^a_n exact/.test(t.name ?? '')))), 'the 2:1 exact force response drawn');

  // off is written to the link and read back
  await page.click('#tab-primary');
  await page.uncheck('#pr-exact');
  await page.waitForFunction(() => /pr\.exact=0/.test(location.hash), null, { timeout: 10000 });

  const m = {
    cores: (await import('node:os')).cpus().length,
    loadavg: (await import('node:os')).loadavg().map((x) => +x.toFixed(2)),
    firstRunWorkerMs: Math.round(first.runs[0].ms), firstDrawnAfterLoadMs: loadMs,
    editToDrawnMs: Math.round(ms1), editWorkerMs: Math.round(s1.runs.at(-1).ms),
    secondEditToDrawnMs: Math.round(ms2), secondEditWorkerMs: Math.round(s2.runs.at(-1).ms),
    internalForceWorkerMs: Math.round(ir[0].ms), internalForceWallMs: irWall,
  };
  writeFileSync(join(ART, 'exact-live.json'), JSON.stringify(m, null, 2));
  console.log('exact-live:', JSON.stringify(m));
  assert.deepEqual(errors, []);
  await context.close();
});

test('the 2:1 exact force and frequency responses in two workers at once ("both"): both drawn, each its own worker; the wall time against the two runs one after the other (printed)', async () => {
  const { page, context, errors } = await openPage(browser, 'view=internal&ir.exactCurve=both&ir.exactH=5', { viewport: { width: 1400, height: 900 } });
  let workers = 0;
  const poll = setInterval(() => (workers = Math.max(workers, page.workers().filter((w) => /\/worker\.js$/.test(w.url())).length)), 100);
  const t0 = Date.now();
  await page.waitForFunction(() => (window.__rb.exact?.ir?.runs.length ?? 0) > 0, null, { timeout: 300000 });
  const bothWall = Date.now() - t0;
  clearInterval(poll);
  await settled(page);
  assert.ok(workers >= 2, `${workers} module workers at once`);
  const both = await page.evaluate(() => window.__rb.exact.ir.runs[0]);
  assert.equal(both.parts.length, 2);
  assert.deepEqual(both.options.map((o) => o.continuation), ['lambda', 'omega']);
  for (const id of ['ir.force', 'ir.frequency']) {
    const n = await page.evaluate((id) => document.querySelector(`[data-plot-id="${id}"] .plot`).data.filter((t) => /^a_[mn] exact, H = 5/.test(t.name ?? '')).length, id);
    assert.ok(n >= 2, `${id}: exact a_m and a_n drawn (${n} traces)`);
  }
  assert.match(await page.textContent('#ir-exact-status'), /2 runs in parallel workers/);
  // the same two runs one after the other, on the same page
  const one = [];
  for (const curve of ['force', 'frequency']) {
    const k = await page.evaluate(() => window.__rb.exact.ir.runs.length);
    await page.selectOption('#ir-exact-curve', curve);
    await page.waitForFunction((k) => window.__rb.exact.ir.runs.length > k, k, { timeout: 300000 });
    one.push(await page.evaluate(() => window.__rb.exact.ir.runs.at(-1).ms));
  }
  const m = { bothWallMs: bothWall, bothWorkerMs: Math.round(both.ms), bothParts: both.parts.map(Math.round), sequentialMs: one.map(Math.round), sequentialSumMs: Math.round(one[0] + one[1]), loadavg: (await import('node:os')).loadavg().map((x) => +x.toFixed(2)) };
  writeFileSync(join(ART, 'exact-parallel.json'), JSON.stringify(m, null, 2));
  console.log('exact-parallel:', JSON.stringify(m));
  assert.deepEqual(errors, []);
  await context.close();
});
