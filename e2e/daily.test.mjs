// Browser tests of the page as an engineer's daily tool (issue 15), at a phone viewport
// (390×844) and a laptop viewport (1400×900): no page-wide horizontal scroll, no cloud buttons,
// the unit toggle, unit-suffixed inputs, the danger summary, validity warnings, the Fig. 11a
// preset's two-mode branch, a baseline comparison, a save → load round trip, a capped message
// for a 100 kB URL value and the bytes transferred at load. Run by scripts/test-browser.sh.
// Screenshots of every view go to artifacts/screenshots/ (full page) and, viewport only, to
// artifacts/screenshots/readme/ (scripts/readme-screenshots.mjs copies those to docs/screenshots/).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync, writeFileSync, readFileSync, existsSync } from 'node:fs';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { BASE, launch, openPage, ready, settled } from './helpers.mjs';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');
const ART = join(ROOT, 'artifacts');
const SHOTS = join(ART, 'screenshots');
const DOCSHOTS = join(SHOTS, 'readme');
const DOWNLOADS = join(ART, 'downloads');
for (const d of [SHOTS, DOCSHOTS, DOWNLOADS]) mkdirSync(d, { recursive: true });
const VIEWS = ['modes', 'nonlinearity', 'primary', 'internal', 'loads', 'speedmap', 'cases'];
const VIEWPORTS = { phone: { width: 390, height: 844 }, laptop: { width: 1400, height: 900 } };
const metrics = {};

let browser;
before(async () => {
  browser = await launch();
});
after(async () => {
  await browser?.close();
  const file = join(ART, 'metrics-daily.json');
  writeFileSync(file, JSON.stringify(metrics, null, 2));
  console.log('metrics (daily):', JSON.stringify(metrics, null, 2));
});

const open = (hash = '', viewport = VIEWPORTS.laptop) => openPage(browser, hash, { viewport });

/** Run `action` and wait for the recomputation it triggers. */
async function recomputed(page, action) {
  const n = await page.evaluate(() => window.__rb.recomputes.length);
  await action();
  await page.waitForFunction((k) => window.__rb.recomputes.length > k, n, { timeout: 60000 });
  await settled(page);
}
const edit = (page, sel, value) => recomputed(page, () => page.fill(sel, value));

const overflow = (page) => page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
const traces = (page, id) => page.evaluate((id) => {
  const d = document.querySelector(`[data-plot-id="${id}"] .plot`);
  return d && d.data ? { layout: { x: d.layout.xaxis?.title?.text ?? null }, data: d.data.map((t) => ({ name: t.name, x: Array.from(t.x ?? []), y: Array.from(t.y ?? []) })) } : null;
}, id);
/** The library's linear modes of the default case, and of it with N0 = `tension` (in the page). */
const modalOf = (page, tension = null) => page.evaluate(async (t) => {
  const l = await import('./pkg/roller_battery.js');
  const p = l.defaultParams();
  if (t !== null) p.cableTension = t;
  const m = l.modal(p);
  return { tc: m.tc, omega: Array.from(m.omega) };
}, tension);

for (const [vpName, viewport] of Object.entries(VIEWPORTS)) {
  test(`${vpName}: every view fits the screen width, no cloud buttons, results first on a phone; screenshots`, async () => {
    const { page, context, errors } = await open('', viewport);
    const widths = {};
    for (const v of VIEWS) {
      await page.click(`#tab-${v}`);
      await page.waitForFunction((v) => window.__rb.lastRecompute && window.__rb.lastRecompute.view === v, v);
      await settled(page);
      // the exact overlay (on by default, issue 24) drawn before the screenshot
      if (v === 'primary' || v === 'internal') {
        await page.waitForFunction((p) => (window.__rb.exact?.[p]?.runs.length ?? 0) > 0, v === 'primary' ? 'pr' : 'ir', { timeout: 300000 });
        await settled(page);
      }
      widths[v] = await overflow(page);
      assert.ok(widths[v] <= 0, `${v}: the page is ${widths[v]} px wider than the ${viewport.width} px viewport`);
      await page.screenshot({ path: join(SHOTS, `${vpName}-${v}.png`), fullPage: true });
      await page.screenshot({ path: join(DOCSHOTS, `${vpName}-${v}.jpg`), type: 'jpeg', quality: 55 });
      // Plotly's cloud / share / Chart Studio buttons are gone, its own zoom tools stay
      const titles = await page.$$eval('.modebar-btn', (bs) => bs.map((b) => b.getAttribute('data-title') ?? ''));
      assert.ok(!titles.some((t) => /share|cloud|chart studio/i.test(t)), titles.join(', '));
      assert.equal(await page.locator('.modebar [data-title*="Share"], a.modebar-btn[href*="plot.ly"], .modebar-btn--logo').count(), 0);
    }
    if (vpName === 'phone') {
      const order = await page.evaluate(() => [document.getElementById('views').getBoundingClientRect().top, document.getElementById('editor').getBoundingClientRect().top]);
      assert.ok(order[0] < order[1], 'results above the parameters on a phone');
      const open = await page.$$eval('#params-form details.group-box', (ds) => ds.filter((d) => d.open).length);
      assert.equal(open, 0, 'parameter groups start folded on a phone');
    }
    // parameter values are shown whole (6 significant digits), not cut off by their box
    await page.$$eval('#params-form details.group-box', (ds) => ds.forEach((d) => (d.open = true)));
    const cut = await page.$$eval('#params-form input[type=text]', (is) => is.filter((i) => i.scrollWidth > i.clientWidth + 1).map((i) => `${i.id}=${i.value}`));
    assert.deepEqual(cut, [], 'inputs whose text is cut off');
    metrics[`${vpName}Overflow`] = widths;
    assert.deepEqual(errors, []);
    await context.close();
  });

  test(`${vpName}: a 100 kB URL value gives a capped message, the page keeps its width`, async () => {
    const big = 'x'.repeat(100000);
    const { page, context, errors } = await open(`p.cableTension=${big}&x.lambda=${'9'.repeat(50000)}e`, viewport);
    const msg = await page.textContent('#url-message');
    assert.ok(msg.length < 1200, `message of ${msg.length} characters`);
    assert.match(msg, /p\.cableTension="x{20,60}…": "x+…" is not a number/);
    assert.ok((await overflow(page)) <= 0, 'no page-wide scroll');
    assert.equal(await page.inputValue('#in-cableTension'), '455070', 'the default stays (full value kept)');
    metrics[`${vpName}UrlMessageChars`] = msg.length;
    assert.deepEqual(errors, []);
    await context.close();
  });
}

test('transferred bytes at load (≤ 2 MB)', async () => {
  const context = await browser.newContext({ viewport: VIEWPORTS.laptop });
  const page = await context.newPage();
  const cdp = await context.newCDPSession(page);
  await cdp.send('Network.enable');
  const size = new Map();
  const decoded = new Map();
  const urls = new Map();
  cdp.on('Network.requestWillBeSent', (e) => urls.set(e.requestId, e.request.url));
  cdp.on('Network.dataReceived', (e) => decoded.set(e.requestId, (decoded.get(e.requestId) ?? 0) + e.dataLength));
  cdp.on('Network.loadingFinished', (e) => size.set(e.requestId, e.encodedDataLength));
  await page.goto(`${BASE}index.html`);
  await ready(page);
  await page.waitForTimeout(500);
  const total = [...size.values()].reduce((a, b) => a + b, 0);
  const body = [...decoded.values()].reduce((a, b) => a + b, 0);
  const largest = [...size.entries()].sort((a, b) => b[1] - a[1]).slice(0, 4).map(([id, n]) => `${urls.get(id)?.replace(BASE, '')}: ${n}`);
  console.log(`transferred at load: ${total} bytes over the wire (${body} bytes decoded) in ${size.size} responses; largest: ${largest.join(', ')}`);
  metrics.loadBytes = { transferred: total, decoded: body, responses: size.size, largest };
  assert.ok(total <= 2e6, `${total} bytes transferred at load`);
  await context.close();
});

test('unit toggle and unit-suffixed inputs', async () => {
  const { page, context, errors } = await open('view=primary');
  const model = await traces(page, 'pr.frc');
  assert.equal(model.layout.x, 'Ω');
  await recomputed(page, () => page.selectOption('#units', 'eng'));
  const eng = await traces(page, 'pr.frc');
  assert.equal(eng.layout.x, 'Vc [km/h]');
  const { tc } = await modalOf(page);
  const lper = Number(await page.inputValue('#x-lper'));
  const k = (lper * 3.6) / (2 * Math.PI * tc);
  assert.ok(Math.abs(eng.data[0].x[0] / model.data[0].x[0] / k - 1) < 1e-9, 'Ω scaled to km/h');
  const outs = await page.evaluate(() => document.querySelector('[data-plot-id="pr.outputs"] .plot').layout.yaxis.title.text);
  assert.match(outs, /\[mm\]$/);
  assert.match(await page.textContent('#pr-summary'), /Largest stable P8 displacement [\d.]+ mm \(peak acceleration [\d.]+ m\/s²\)/);
  assert.match(page.url(), /units=eng/);
  // "455 kN" is 455000 N: the same frequencies; "30 kg" is not a force
  await page.click('#tab-modes');
  await settled(page);
  await edit(page, '#in-cableTension', '455000');
  const w1 = await page.textContent('#modes-table tbody tr td.omega');
  await edit(page, '#in-cableTension', '300000');
  assert.notEqual(await page.textContent('#modes-table tbody tr td.omega'), w1);
  await edit(page, '#in-cableTension', '455 kN');
  assert.equal(await page.textContent('#modes-table tbody tr td.omega'), w1);
  assert.equal(await page.inputValue('#in-cableTension'), '455 kN', 'what was typed is kept');
  await edit(page, '#in-beamLength', '3200 mm');
  assert.equal(await page.isVisible('#stale'), false);
  await edit(page, '#in-cableTension', '30 kg');
  assert.match(await page.textContent('#err-cableTension'), /^N0 \(cable tension\): "30 kg": "kg" is not a unit of force \(use N, kN, MN\)/);
  assert.equal(await page.isVisible('#stale'), true);
  // text in the cable-speed field that is not a speed is a named error, not ignored
  await edit(page, '#in-cableTension', '455 kN');
  await edit(page, '#x-vc', 'fast');
  assert.match(await page.textContent('#x-vc-err'), /^Vc \(cable speed\): "fast" is not a number/);
  assert.equal(await page.isVisible('#stale'), true);
  await edit(page, '#x-vc', '8 m/s');
  assert.ok(Math.abs(Number(await page.inputValue('#x-vc')) - 28.8) < 1e-3 || (await page.inputValue('#x-vc')) === '8 m/s');
  assert.equal(await page.isVisible('#stale'), false);
  // messages count from 1 as the page labels (P4), in plain words
  await edit(page, '#in-mP-3', '0');
  assert.match(await page.textContent('#err-mP'), /^mP of P4 \(roller masses\): must be > 0 \(got 0\)/);
  await edit(page, '#in-mP-3', '72.6719');
  await edit(page, '#in-ne', '9.5');
  const ne = await page.textContent('#err-ne');
  assert.match(ne, /^ne \(cable elements\): must be a whole number/);
  assert.doesNotMatch(ne, /invalid type|usize|expected/);
  await edit(page, '#in-ne', '20');
  // a view's option is named as labelled too, once (at its field, not again in the page's box)
  await page.click('#tab-primary');
  await settled(page);
  await edit(page, '#pr-smin', 'abc');
  assert.match(await page.textContent('#pr-smin-err'), /^σ min: "abc" is not a number/);
  assert.equal(await page.isVisible('#fatal'), false);
  await edit(page, '#pr-smin', '');
  assert.deepEqual(errors, []);
  await context.close();
});

test('danger summary for a cable speed: near modes, 2:1 pairs, multistable band, service range', async () => {
  const { page, context, errors } = await open('view=primary');
  const m = await modalOf(page);
  const lper = Number(await page.inputValue('#x-lper'));
  const kmh = (w) => ((w * lper) / (2 * Math.PI * m.tc)) * 3.6;
  // 1 % above ω1: near mode 1 and the 2:1 pair (1, 3) with Ω ≈ ω1
  const v = kmh(m.omega[0] * 1.01);
  await edit(page, '#x-vc', `${v.toFixed(4)} km/h`);
  const d = await page.textContent('#danger');
  assert.match(d, /Near modes[^.]*mode 1 \([\d.]+ Hz\): Ω \+1(\.0)? %/);
  assert.match(d, /2:1 pairs: \(1, 3\) with Ω ≈ ω1/);
  assert.match(d, /multistable band/);
  const crossed = m.omega.filter((w) => kmh(w) <= 30).length;
  assert.match(d, new RegExp(`Service range 0–30 km/h crosses ${crossed} natural frequenc`));
  assert.equal(await page.getAttribute('#danger', 'data-level'), 'danger');
  // inside the multistable band at the paper's Ω = 0.3623
  await edit(page, '#x-omega', '0.3623');
  assert.match(await page.textContent('#danger'), /Inside the multistable band of mode 1/);
  // far from every mode: clear
  await edit(page, '#x-omega', String(((m.omega[7] + m.omega[8]) / 2).toFixed(4)));
  assert.equal(await page.getAttribute('#danger', 'data-level'), 'ok');
  // a shorter service range crosses fewer
  await edit(page, '#x-vmax', '2 km/h');
  const c2 = m.omega.filter((w) => kmh(w) <= 2).length;
  assert.match(await page.textContent('#danger'), new RegExp(`0–2 km/h crosses ${c2} natural`));
  metrics.danger = { crossedTo30: crossed, crossedTo2: c2 };
  // the speed map covers the service range
  await page.fill('#x-vmax', '30');
  await recomputed(page, () => page.click('#tab-speedmap'));
  const range = await page.evaluate(() => document.querySelector('[data-plot-id="sm.map"] .plot').layout.xaxis.range);
  assert.ok(range[1] >= 30, `speed map to ${range[1]} km/h`);
  assert.deepEqual(errors, []);
  await context.close();
});

test('validity warning at a large λ; at the paper\'s λ only the lift-off of a roller, none at a small λ', async () => {
  const { page, context, errors } = await open('view=primary');
  // at the paper's λ = 8.27e−3 (52 kN per roller against 13.65 kN static) the rope lifts off
  // near the peak (issue 13): that is the only warning there
  assert.equal(await page.isVisible('[data-plot-id="pr.frc"] .plot-warning'), true);
  assert.match(await page.textContent('[data-plot-id="pr.frc"] .plot-warning'), /^[^]*lifts off there, outside the model[^]*$/);
  assert.doesNotMatch(await page.textContent('[data-plot-id="pr.frc"] .plot-warning'), /small-rotation|cable tension|ordering/);
  await edit(page, '#x-lambda', '1e-5');
  assert.equal(await page.isVisible('[data-plot-id="pr.frc"] .plot-warning'), false);
  await edit(page, '#x-lambda', '50');
  assert.equal(await page.isVisible('[data-plot-id="pr.frc"] .plot-warning'), true);
  const w = await page.textContent('[data-plot-id="pr.frc"] .plot-warning');
  assert.match(w, /beyond the small-rotation bound/);
  assert.match(w, /times the cable tension/);
  assert.match(await page.textContent('#pr-summary'), /⚠/);
  const ann = await page.evaluate(() => document.querySelector('[data-plot-id="pr.frc"] .plot').layout.annotations.map((a) => a.text));
  assert.ok(ann.some((t) => /outside the model's validity/.test(t)), 'a warning drawn on the figure');
  await page.screenshot({ path: join(SHOTS, 'validity-lambda50.png') });
  assert.deepEqual(errors, []);
  await context.close();
});

test('Fig. 11a preset shows the saturation: the stable two-mode branch beyond λ*', async () => {
  const { page, context, errors } = await open();
  const frag = await page.evaluate(() => [...document.querySelectorAll('#preset option')].find((o) => /ir\.case=fig11a/.test(o.value)).value);
  await recomputed(page, () => page.selectOption('#preset', frag));
  const ext = await page.evaluate(() => window.__rb.internalExtended);
  const t = await traces(page, 'ir.force');
  // a stable branch with a_m > 0 and a_n > 0 at the same λ: the two-mode (saturated) branch
  const am = t.data.filter((x) => x.name === 'a_m (stable)');
  const an = t.data.filter((x) => x.name === 'a_n (stable)');
  const twoMode = am.some((a, i) => an[i] && a.y.some((v, j) => v > 1e-6 && an[i].y[j] > 1e-6));
  assert.ok(twoMode, 'a stable two-mode branch is drawn');
  const lstar = await page.evaluate(() => document.querySelector('#ir-summary').textContent.match(/λ\* = ([\d.e+-]+)/)[1]);
  const xs = t.data.flatMap((x) => x.x);
  assert.ok(Math.min(...xs) < Number(lstar) && Math.max(...xs) > Number(lstar), 'the λ range spans λ*');
  if (ext) assert.match(await page.textContent('[data-plot-id="ir.force"] .plot-note'), /extended .* λ\* =/);
  assert.equal(await page.textContent('[data-plot-id="ir.ratio"] .plot-note'), '', 'Fig. 9b is not empty');
  await page.screenshot({ path: join(SHOTS, 'fig11a.png'), fullPage: true });
  assert.deepEqual(errors, []);
  await context.close();
});

test('baseline comparison: Δ and Δ% of every frequency, the baseline overlaid', async () => {
  const { page, context, errors } = await open('view=cases');
  await recomputed(page, () => page.click('#pin-baseline'));
  await edit(page, '#in-cableTension', '500000');
  const rows = await page.$$eval('#compare-table tbody tr', (rs) => rs.map((r) => [...r.children].map((c) => c.textContent)));
  const w = [(await modalOf(page)).omega[0], (await modalOf(page, 500000)).omega[0]];
  const r1 = rows.find((r) => r[0] === 'ω1');
  assert.ok(Math.abs(Number(r1[1]) / w[0] - 1) < 1e-5 && Math.abs(Number(r1[2]) / w[1] - 1) < 1e-5, r1.join(' | '));
  const pct = (100 * (w[1] - w[0])) / w[0];
  assert.ok(Math.abs(parseFloat(r1[4]) - pct) < 2e-3, `Δ% ${r1[4]} vs ${pct}`);
  assert.ok(rows.some((r) => /^Γ1 one-mode$/.test(r[0]) && r[3] !== '—'));
  assert.equal(rows.filter((r) => /^ω\d$/.test(r[0])).length, 8);
  const fig = await traces(page, 'cs.frc');
  assert.ok(fig.data.some((t) => /^baseline/.test(t.name)) && fig.data.some((t) => /^current/.test(t.name)));
  await page.click('#tab-primary');
  await settled(page);
  assert.ok((await traces(page, 'pr.frc')).data.some((t) => /^baseline/.test(t.name)), 'the baseline is overlaid on the primary FRC');
  assert.deepEqual(errors, []);
  await context.close();
});

test('save a case → load it back; a bad file is refused with a named field, nothing changed', async () => {
  const { page, context, errors } = await open('view=cases');
  await recomputed(page, () => page.selectOption('#case', 'table1-exact'));
  await edit(page, '#in-cableTension', '300 kN');
  await edit(page, '#x-lambda', '0.004');
  const url = page.url();
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click('#save-case')]);
  const path = join(DOWNLOADS, dl.suggestedFilename());
  await dl.saveAs(path);
  assert.match(dl.suggestedFilename(), /^roller-battery-table1-exact-modified\.case\.json$/);
  const saved = JSON.parse(readFileSync(path, 'utf8'));
  assert.equal(saved.params.cableTension, 300000);
  assert.equal(saved.excitation.lambda, 0.004);
  await page.click('#reset');
  await settled(page);
  assert.equal(await page.inputValue('#case'), 'joint-fit');
  await recomputed(page, () => page.setInputFiles('#load-case', path));
  assert.equal(await page.isVisible('#case-message'), false);
  assert.equal(await page.inputValue('#case'), 'table1-exact');
  assert.equal(await page.inputValue('#in-cableTension'), '300000');
  assert.equal(await page.inputValue('#x-lambda'), '0.004');
  assert.equal(page.url().replace('300%20kN', '300000'), url.replace('300%20kN', '300000'), 'the loaded case is the saved one');
  // a bad file: the field and the rule, nothing applied
  const bad = join(DOWNLOADS, 'bad.case.json');
  writeFileSync(bad, JSON.stringify({ ...saved, params: { ...saved.params, mP: saved.params.mP.map((v, i) => (i === 3 ? -1 : v)) } }));
  await page.setInputFiles('#load-case', bad);
  await page.waitForFunction(() => !document.getElementById('case-message').hidden);
  assert.match(await page.textContent('#case-message'), /^case file: mP of P4 \(roller masses\): must be > 0 \(got -1\)/);
  assert.equal(await page.inputValue('#in-cableTension'), '300000', 'nothing changed');
  const junk = join(DOWNLOADS, 'junk.case.json');
  writeFileSync(junk, '{"format":"roller-battery-case","version":1,"params":{},"excitation":{"lambda":"lots"}}');
  await page.setInputFiles('#load-case', junk);
  await page.waitForTimeout(200);
  assert.match(await page.textContent('#case-message'), /^case file: /);
  assert.ok(existsSync(path));
  assert.deepEqual(errors, []);
  await context.close();
});

test('exports carry a title, a caption and the case in the file name', async () => {
  const { page, context, errors } = await open('view=primary');
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click('[data-plot-id="pr.frc"] .plot-tools button:text-is("SVG")')]);
  assert.equal(dl.suggestedFilename(), 'roller-battery-joint-fit-pr-frc.svg');
  const path = join(DOWNLOADS, dl.suggestedFilename());
  await dl.saveAs(path);
  const svg = readFileSync(path, 'utf8');
  assert.match(svg, /Modal amplitude a \(FRC, eq\. 33\)/);
  assert.match(svg, /N0 = 455\.07 kN/);
  assert.match(svg, /Units: Ω, σ, λ and modal amplitudes nondimensional/);
  assert.deepEqual(errors, []);
  await context.close();
});
