// Browser test of the exact overlay under unilateral contact (issues 23, 26): with
// `params.contact = "unilateral"` the Primary view's exact curve is the clipped law's response,
// its grazing points labelled with their roller ("lift-off P7", "landing P7"), no "outside the
// model" marks on it, the bilateral (paper) exact curve beside it on request; a branch that ends
// because the rollers release the rope is annotated at its end and named in the danger summary.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync } from 'node:fs';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { launch, openPage, settled } from './helpers.mjs';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');
const SHOTS = join(ROOT, 'artifacts', 'screenshots');
mkdirSync(SHOTS, { recursive: true });

let browser;
before(async () => {
  browser = await launch();
});
after(async () => browser?.close());

const traces = (page, id) => page.evaluate((id) => {
  const d = document.querySelector(`[data-plot-id="${id}"] .plot`);
  return d.data.map((t) => ({ name: t.name, x: Array.from(t.x ?? []), y: Array.from(t.y ?? []), text: t.text ? Array.from(t.text) : null }));
}, id);

const exactDone = (page) => page.waitForFunction(() => (window.__rb.exact?.pr?.runs.length ?? 0) > 0 && /^Done/.test(document.getElementById('pr-exact-status').textContent), null, { timeout: 240000 });

test('unilateral contact: the exact curve with lift-off / landing of roller P7 labelled, no outside-the-model marks on it, the bilateral curve beside it', async () => {
  // the narrow dip of the lower branch where the rope leaves P7 at the paper's load (tests/web.rs)
  const { page, context, errors } = await openPage(browser, 'view=primary&p.contact=unilateral&pr.exactWmin=0.331&pr.exactWmax=0.3355&pr.exactBilateral=1');
  await exactDone(page);
  await settled(page);
  const run = await page.evaluate(() => window.__rb.exact.pr.runs.at(-1));
  console.log('unilateral + bilateral exact runs (ms):', JSON.stringify(run.parts));
  assert.equal(run.parts.length, 2, 'two runs: unilateral and bilateral');
  const tr = await traces(page, 'pr.frc');
  const names = tr.map((t) => t.name);
  assert.ok(names.some((n) => /^exact unilateral, H = 7/.test(n)), JSON.stringify(names));
  assert.ok(names.some((n) => /^exact bilateral \(paper\)/.test(n)), JSON.stringify(names));
  const sp = tr.find((t) => t.name === 'exact: special points');
  assert.ok(sp, JSON.stringify(names));
  const lift = sp.text.indexOf('lift-off P7');
  const land = sp.text.indexOf('landing P7');
  assert.ok(lift >= 0 && land >= 0, JSON.stringify(sp.text));
  assert.ok(Math.abs(sp.x[lift] - 0.333239) < 1e-4 && Math.abs(sp.x[land] - 0.333704) < 1e-4, JSON.stringify(sp.x));
  // the labels are drawn (and placed by labels.js) in the figure's SVG
  const drawn = await page.evaluate(() => Array.from(document.querySelectorAll('[data-plot-id="pr.frc"] svg text')).map((t) => t.textContent));
  assert.ok(drawn.includes('lift-off P7') && drawn.includes('landing P7'), JSON.stringify(drawn.filter((t) => /P\d/.test(t))));
  // the unilateral exact points between lift-off and landing carry no "outside the model" mark
  const uni = tr.filter((t) => /^exact unilateral/.test(t.name));
  const marks = tr.find((t) => /outside the model/.test(t.name));
  const inside = uni.flatMap((t) => t.x.map((x, i) => [x, t.y[i]])).filter(([x]) => x > sp.x[lift] + 1e-6 && x < sp.x[land] - 1e-6);
  assert.ok(inside.length >= 1, 'unilateral points between lift-off and landing');
  const marked = marks ? inside.filter(([x, y]) => marks.x.some((mx, i) => mx === x && marks.y[i] === y)) : [];
  assert.deepEqual(marked, [], 'no outside-the-model mark on the unilateral exact curve');
  // the summary and the figure note say what the curves are
  assert.match(await page.textContent('#pr-exact-summary'), /Unilateral contact .*lift-off P7 at Ω = 0\.3332.*landing P7 at Ω = 0\.3337/);
  assert.match(await page.textContent('[data-plot-id="pr.frc"] .plot-note'), /Unilateral contact: the purple curve is the exact response/);
  // the validity banner and the summary name the asymptotic curve, not the exact response
  const banner = await page.evaluate(() => Array.from(document.querySelectorAll('[data-plot-id="pr.frc"] .annotation')).map((a) => a.textContent).filter((t) => /validity/.test(t)));
  assert.deepEqual(banner, ["⚠ asymptotic curve outside the model's validity"], JSON.stringify(banner));
  assert.match(await page.textContent('#pr-summary'), /asymptotic curve outside the model's validity: the rope lifts off a roller on the asymptotic \(bilateral\) curve \(first at Ω = 0\.3\d+, P\d\)/);
  await page.screenshot({ path: join(SHOTS, 'primary-unilateral.png'), fullPage: true });
  // the Roller loads view: the exact response's separation gap and landing force per roller
  // (branch hbconv; P7 leaves the rope inside the dip)
  await page.click('#tab-loads');
  await settled(page);
  const rl = await page.textContent('#rl-summary');
  const mx = /Unilateral contact, exact periodic responses \(H = 7, (\d+) of (\d+) points with a roller off the rope\): largest separation gap per roller P1…P8 ([^m]+) mm; largest landing force ([^k]+) kN/.exec(rl);
  assert.ok(mx, rl.slice(0, 2000));
  const [gapX, landX] = [mx[3], mx[4]].map((t) => t.split(', ').map(Number));
  assert.equal(gapX.length, 8);
  assert.ok(Number(mx[1]) >= 1 && gapX[6] > 0 && landX[6] > 0 && gapX.every((g) => g >= 0), mx[0]);
  assert.deepEqual(errors, []);
  await context.close();
});

test('unilateral contact: the lost-rope verdict of the library note found at its branch end with its rollers (a synthetic result)', async () => {
  // where the figure's annotation and the danger line go (a note as the library words it,
  // src/api/periodic.rs lost_rope; no cheap real case found for a browser run): the last point
  // of the branch that ends there, not a branch that reached its range
  const { page, context, errors } = await openPage(browser, 'view=primary');
  const got = await page.evaluate(async () => {
    const { lostRope } = await import('./primary-exact.js');
    const note = 'the continuation ended (StepTooSmall) at Omega = 0.352, lambda = 0.0105 with roller P7 and P8 released over the whole period: the battery loses the rope here (no periodic response …)';
    const r = { notes: ['other note', note], branches: [{ bigOmega: [0.3, 0.4], stop: 'rangeEnd' }, { bigOmega: [0.34, 0.351, 0.352], stop: 'stepTooSmall' }] };
    return lostRope(r);
  });
  assert.equal(got.length, 1);
  assert.deepEqual([got[0].branch, got[0].index, got[0].bigOmega, got[0].rollers], [1, 2, 0.352, 'roller P7 and P8 released over the whole period']);
  assert.deepEqual(errors, []);
  await context.close();
});

test('unilateral contact: the Roller loads view gives the separation gap and landing force per roller from a time sweep', async () => {
  // beyond lift-off at Ω = 0.35 with the end stops (tests/web.rs time_sweep_unilateral_runaway_and_stops_from_js)
  const { page, context, errors } = await openPage(browser, 'view=primary&p.contact=unilateral&p.stops.enabled=true&pr.exact=0&sw.n=1&sw.periods=20&sw.lambda=0.010067&sw.wmin=0.35&sw.wmax=0.35&sw.dir=up');
  await page.click('#sweep-run');
  await page.waitForFunction(() => /^Done/.test(document.getElementById('sweep-status').textContent), null, { timeout: 240000 });
  await page.click('#tab-loads');
  await settled(page);
  const text = await page.textContent('#rl-summary');
  const m = /Unilateral contact, time sweep \(λ = 0\.0101, 1 point\): largest separation gap per roller P1…P8 ([^m]+) mm; largest landing force ([^k]+) kN/.exec(text);
  assert.ok(m, text.slice(0, 2000));
  const gaps = m[1].split(', ').map(Number);
  assert.equal(gaps.length, 8);
  assert.ok(gaps.every((g) => g >= 0) && gaps.some((g) => g > 0), m[1]);
  assert.deepEqual(errors, []);
  await context.close();
});
