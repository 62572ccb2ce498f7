// Browser end-to-end tests of the calculator page (www/): headless Debian Chromium driven by
// playwright-core. Run by scripts/test-browser.sh, which serves www/ and sets BASE_URL.
// Screenshots and exported files go to artifacts/, measured numbers to artifacts/metrics.json.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync, writeFileSync, readFileSync, statSync } from 'node:fs';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { BASE, launch, openPage, settled } from './helpers.mjs';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');
const ART = join(ROOT, 'artifacts');
const SHOTS = join(ART, 'screenshots');
const DOWNLOADS = join(ART, 'downloads');
mkdirSync(SHOTS, { recursive: true });
mkdirSync(DOWNLOADS, { recursive: true });
const VIEWS = ['modes', 'nonlinearity', 'primary', 'internal', 'loads', 'speedmap'];
const metrics = {};

let browser;
before(async () => {
  browser = await launch();
});
after(async () => {
  await browser?.close();
  writeFileSync(join(ART, 'metrics.json'), JSON.stringify(metrics, null, 2));
  console.log('metrics:', JSON.stringify(metrics, null, 2));
});

const open = (hash, o) => openPage(browser, hash, o);

/** Edit an input as a user would and wait for the recomputation it triggers. */
async function edit(page, selector, value) {
  const n = await page.evaluate(() => window.__rb.recomputes.length);
  await page.fill(selector, value);
  await page.waitForFunction((k) => window.__rb.recomputes.length > k, n);
  await settled(page);
}

const plotData = (page, id) => page.evaluate((id) => {
  const d = document.querySelector(`[data-plot-id="${id}"] .plot`);
  return d && d.data ? d.data.map((t) => ({ x: Array.from(t.x ?? []), y: Array.from(t.y ?? []) })) : null;
}, id);

test('the page loads every view with no console error; screenshots', async () => {
  const { page, context, errors } = await open();
  for (const v of VIEWS) {
    await page.click(`#tab-${v}`);
    await page.waitForFunction((v) => window.__rb.lastRecompute && window.__rb.lastRecompute.view === v, v);
    await settled(page);
    assert.equal(await page.getAttribute(`#tab-${v}`, 'aria-selected'), 'true');
    assert.equal(await page.isVisible(`#view-${v}`), true);
    await page.screenshot({ path: join(SHOTS, `${v}.png`), fullPage: true });
    if (v === 'primary') {
      // case study at the paper's Ω = 0.3623: two stable states (Fig. 6e–f)
      assert.match(await page.textContent('[data-plot-id="pr.confLow"] .plot-note'), /^Stable response at Ω = 0\.3623/);
      assert.match(await page.textContent('[data-plot-id="pr.confHigh"] .plot-note'), /^Stable response at Ω = 0\.3623/);
    }
  }
  assert.equal(await page.isVisible('#fatal'), false, await page.textContent('#fatal'));
  assert.deepEqual(errors, []);
  // a few animation frames of a mode shape
  await page.click('#tab-modes');
  await page.click('[data-plot-id="modes.shape1"] button.animate');
  await page.waitForTimeout(400);
  const pts1 = await page.getAttribute('[data-plot-id="modes.shape1"] g:nth-of-type(2) polyline:nth-of-type(3)', 'points');
  await page.waitForTimeout(300);
  const pts2 = await page.getAttribute('[data-plot-id="modes.shape1"] g:nth-of-type(2) polyline:nth-of-type(3)', 'points');
  assert.notEqual(pts1, pts2, 'the animation moves the shape');
  await page.click('[data-plot-id="modes.shape1"] button.animate');
  assert.deepEqual(errors, []);
  await context.close();
});

test('tablet viewport: no horizontal overflow, every control labelled', async () => {
  const { page, context, errors } = await open('', { viewport: { width: 820, height: 1180 } });
  for (const v of ['modes', 'primary']) {
    await page.click(`#tab-${v}`);
    await settled(page);
    await page.screenshot({ path: join(SHOTS, `tablet-${v}.png`), fullPage: true });
    const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
    assert.ok(overflow <= 1, `horizontal overflow of ${overflow}px in ${v}`);
  }
  const unlabelled = await page.evaluate(() => [...document.querySelectorAll('input, select, button')]
    .filter((e) => !(e.labels && e.labels.length) && !e.getAttribute('aria-label') && !(e.textContent || '').trim())
    .map((e) => e.id || e.outerHTML.slice(0, 80)));
  assert.deepEqual(unlabelled, []);
  // keyboard: the tabs are buttons, reachable and operable with the keyboard
  await page.focus('#tab-modes');
  await page.keyboard.press('ArrowRight');
  await page.waitForFunction(() => document.activeElement && document.activeElement.id === 'tab-nonlinearity');
  assert.equal(await page.getAttribute('#tab-nonlinearity', 'aria-selected'), 'true');
  assert.deepEqual(errors, []);
  await context.close();
});

test('the table shows the omegas of modal()', async () => {
  const { page, context, errors } = await open();
  const r = await page.evaluate(async () => {
    const lib = await import('./pkg/roller_battery.js');
    const m = lib.modal(lib.defaultParams());
    const shown = [...document.querySelectorAll('#modes-table tbody tr')].map((tr) => ({
      omega: Number(tr.querySelector('td.omega').textContent),
      hz: Number(tr.children[4].textContent),
    }));
    return { omega: m.omega.slice(0, shown.length), hz: m.freqHz.slice(0, shown.length), shown };
  });
  assert.equal(r.shown.length, 8);
  r.shown.forEach((s, i) => {
    assert.ok(Math.abs(s.omega - r.omega[i]) <= 5e-7, `ω${i + 1}: shown ${s.omega}, modal() ${r.omega[i]}`);
    assert.ok(Math.abs(s.hz - r.hz[i]) <= 5e-4, `f${i + 1}: shown ${s.hz}, modal() ${r.hz[i]}`);
  });
  // the drawings come from the library's configuration(): the page's geometry module delegates
  const dev = await page.evaluate(async () => {
    const lib = await import('./pkg/roller_battery.js');
    const { batteryGeometry, configuration } = await import('./geometry.js');
    const p = lib.defaultParams();
    const m = lib.modal(p);
    const geo = batteryGeometry(p);
    let e = 0;
    for (let s = 0; s < 8; s++) {
      const x = Array.from(m.shapes[s]).map((v) => 0.05 * v);
      const c = lib.configuration(p, { x });
      const mine = configuration(geo, m.shapes[s], 0.05);
      mine.points.forEach((q, i) => (e = Math.max(e, Math.hypot(q[0] - c.displaced.points[i][0], q[1] - c.displaced.points[i][1]))));
      mine.beam.forEach((q, i) => (e = Math.max(e, Math.hypot(q[0] - c.displaced.beam[i][0], q[1] - c.displaced.beam[i][1]))));
    }
    return e;
  });
  assert.ok(dev < 1e-15, `drawing positions differ from configuration() by ${dev} m`);
  assert.deepEqual(errors, []);
  await context.close();
});

test('editing a parameter updates the plots, within the time budget', async () => {
  const { page, context, errors } = await open();
  const ratios0 = await plotData(page, 'modes.ratios1');
  const shape0 = await page.getAttribute('[data-plot-id="modes.shape1"] g:nth-of-type(2) polyline:nth-of-type(3)', 'points');
  const w0 = await page.textContent('#modes-table tbody tr td.omega');
  await edit(page, '#in-beamEi', '250000000');
  const ratios1 = await plotData(page, 'modes.ratios1');
  const shape1 = await page.getAttribute('[data-plot-id="modes.shape1"] g:nth-of-type(2) polyline:nth-of-type(3)', 'points');
  assert.notEqual(await page.textContent('#modes-table tbody tr td.omega'), w0);
  assert.notDeepEqual(ratios1, ratios0, 'the ratio bars follow the edit');
  assert.notEqual(shape1, shape0, 'the mode shape follows the edit');

  // recompute time from the input event: synchronous part (wasm + tables + drawings, measured
  // by the page) and until every figure on screen, then every figure, is redrawn (Plotly, one
  // figure per task)
  const measure = async (view, selector, values) => {
    await page.click(`#tab-${view}`);
    await settled(page);
    const out = [];
    for (const v of values) {
      out.push(await page.evaluate(async ({ selector, v }) => {
        const { pendingCount } = await import('./plot.js');
        const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
        const n = window.__rb.recomputes.length;
        const input = document.querySelector(selector);
        const t0 = performance.now();
        input.value = v;
        input.dispatchEvent(new Event('input', { bubbles: true }));
        while (window.__rb.recomputes.length === n && performance.now() - t0 < 30000) await sleep(1);
        if (window.__rb.recomputes.length === n) throw new Error(`no recompute within 30 s of the input ${v}`);
        // the page's own measure: input event → wasm calls, tables and drawings done
        const sync = window.__rb.lastRecompute.ms;
        while (pendingCount().visible > 0 && performance.now() - t0 < 60000) await sleep(1);
        const visible = performance.now() - t0;
        while (pendingCount().all > 0 && performance.now() - t0 < 60000) await sleep(1);
        return { sync, visible, all: performance.now() - t0 };
      }, { selector, v }));
      await page.waitForTimeout(150);
    }
    const med = (k) => out.map((o) => o[k]).sort((a, b) => a - b)[Math.floor(out.length / 2)];
    return { sync: +med('sync').toFixed(1), visible: +med('visible').toFixed(1), all: +med('all').toFixed(1), runs: out.length };
  };
  const vals = ['300000', '290108.4738321597', '295000', '285000', '290108.4738321597'];
  metrics.recomputeMs = {};
  for (const v of VIEWS) metrics.recomputeMs[v] = await measure(v, '#in-cableTension', vals);
  console.log('recompute (median ms from the input event):', JSON.stringify(metrics.recomputeMs));
  assert.ok(metrics.recomputeMs.modes.sync < 100, `default view recomputes in ${metrics.recomputeMs.modes.sync} ms`);

  // the primary-resonance curves follow λ
  await page.click('#tab-primary');
  await settled(page);
  const frc0 = await plotData(page, 'pr.frc');
  await edit(page, '#x-lambda', '0.005');
  const frc1 = await plotData(page, 'pr.frc');
  assert.notDeepEqual(frc1, frc0);
  assert.deepEqual(errors, []);
  await context.close();
});

test('an invalid value shows the library message at its field; results stay, marked stale', async () => {
  const { page, context, errors } = await open();
  const expected = await page.evaluate(async () => {
    const lib = await import('./pkg/roller_battery.js');
    const p = lib.defaultParams();
    p.mP[3] = 0;
    try {
      lib.modal(p);
      return null;
    } catch (e) {
      return e.message;
    }
  });
  assert.match(expected, /^params\.mP\[3\]: /);
  const w0 = await page.textContent('#modes-table tbody tr td.omega');
  await edit(page, '#in-mP-3', '0');
  assert.equal(await page.isVisible('#err-mP'), true);
  // the page names the field as it labels it (P4, counting from 1), the rule is the library's
  assert.equal((await page.textContent('#err-mP')).trim(), `mP of P4 (roller masses): ${expected.replace(/^params\.mP\[3\]: /, '')}`);
  assert.equal(await page.getAttribute('#in-mP-3', 'aria-invalid'), 'true');
  assert.equal(await page.inputValue('#in-mP-3'), '0', 'what was typed is kept');
  assert.equal(await page.isVisible('#stale'), true);
  assert.equal(await page.textContent('#modes-table tbody tr td.omega'), w0, 'the last valid results stay');
  await page.screenshot({ path: join(SHOTS, 'invalid-field.png') });
  // a malformed number
  await edit(page, '#in-beamLength', '2.8x');
  assert.match(await page.textContent('#err-beamLength'), /not a number/);
  assert.equal(await page.inputValue('#in-beamLength'), '2.8x');
  // an option rule of the library, at the excitation field
  await page.click('#tab-primary');
  await edit(page, '#in-mP-3', '10.36200931929736');
  await edit(page, '#in-beamLength', '2.8805070233156833');
  assert.equal(await page.isVisible('#stale'), false);
  await edit(page, '#x-lambda', '-1');
  assert.match(await page.textContent('#x-lambda-err'), /^λ \(load per roller F\/fc\): must be > 0/);
  assert.equal(await page.isVisible('#stale'), true);
  await edit(page, '#x-lambda', '0.00827');
  assert.equal(await page.isVisible('#stale'), false);
  assert.deepEqual(errors, []);
  await context.close();
});

test('the time sweep runs in the worker: progress, frame rate, cancel', async () => {
  const { page, context, errors } = await open('view=primary&sw.n=6&sw.periods=150&sw.lambda=0.001&sw.dir=up');
  // the realistic sequence: the page opens, the default-on exact overlay computes in its worker
  // and is drawn, then the user starts a sweep (a sweep started during the overlay's run shares
  // the two cores with it: that is measured in exact-live.test.mjs, not here)
  await page.waitForFunction(() => (window.__rb.exact?.pr?.runs.length ?? 0) > 0 && /^Done/.test(document.getElementById('pr-exact-status').textContent), null, { timeout: 120000 });
  await settled(page);
  // frame rate without a sweep, for reference
  const fps = () => page.evaluate(() => new Promise((res) => {
    let n = 0;
    let t0 = null;
    const f = (t) => {
      if (t0 === null) t0 = t;
      n += 1;
      if (t - t0 < 1500) requestAnimationFrame(f);
      else res((1000 * (n - 1)) / (t - t0));
    };
    requestAnimationFrame(f);
  }));
  const idle = await fps();
  await page.click('#sweep-run');
  await page.waitForFunction(() => /frequencies/.test(document.getElementById('sweep-status').textContent), null, { timeout: 60000 });
  const during = await fps();
  // an input edit stays quick while the worker runs
  const t0 = Date.now();
  await page.fill('#pr-xis', '1,0.6');
  await page.waitForFunction(() => window.__rb.lastRecompute && window.__rb.lastRecompute.view === 'primary');
  const editMs = Date.now() - t0;
  await page.waitForFunction(() => /^Done/.test(document.getElementById('sweep-status').textContent), null, { timeout: 120000 });
  const status = await page.textContent('#sweep-status');
  assert.match(status, /^Done: 6 frequencies/);
  assert.equal(await page.evaluate(() => document.getElementById('sweep-progress').value), 1);
  // the sweep points are on the FRC plots
  await settled(page);
  const pts = await page.evaluate(() => document.querySelector('[data-plot-id="pr.frc"] .plot').data.filter((t) => /time integration/.test(t.name)).reduce((n, t) => n + t.x.length, 0));
  assert.equal(pts, 6);
  // this sweep ran at λ = 0.001, not the excitation's 0.00827: its states are not drawn on Fig. 6e–f
  assert.match(await page.textContent('[data-plot-id="pr.confLow"] .plot-note'), /not the excitation's: its states are not drawn/);
  assert.equal(await page.evaluate(() => document.querySelectorAll('[data-plot-id="pr.confLow"] svg g[data-label*="time integration"]').length), 0);
  await page.screenshot({ path: join(SHOTS, 'primary-sweep.png'), fullPage: true });
  metrics.frameRate = { idleFps: +idle.toFixed(1), duringSweepFps: +during.toFixed(1), editDuringSweepMs: editMs };
  console.log('frame rate:', JSON.stringify(metrics.frameRate));
  assert.ok(during >= 30, `main thread at ${during.toFixed(1)} fps during the sweep`);

  // cancel a long sweep
  await page.fill('#sw-n', '40');
  await page.fill('#sw-periods', '500');
  await page.click('#sweep-run');
  await page.waitForFunction(() => /Ω = /.test(document.getElementById('sweep-status').textContent) || /worker/.test(document.getElementById('sweep-status').textContent));
  await page.waitForTimeout(1500);
  const cancel = await page.evaluate(async () => {
    const t0 = performance.now();
    document.getElementById('sweep-cancel').click();
    // capped: a sweep that ended otherwise (an error) fails the test instead of hanging it
    while (!/^Cancelled/.test(document.getElementById('sweep-status').textContent) && performance.now() - t0 < 10000) await new Promise((r) => setTimeout(r, 1));
    return performance.now() - t0;
  });
  assert.match(await page.textContent('#sweep-status'), /^Cancelled/);
  const after1 = await page.textContent('#sweep-status');
  await page.waitForTimeout(1500);
  assert.equal(await page.textContent('#sweep-status'), after1, 'no progress after the cancel');
  assert.equal(await page.isEnabled('#sweep-run'), true);
  metrics.cancelLatencyMs = +cancel.toFixed(1);
  console.log('cancel latency (ms):', metrics.cancelLatencyMs);
  assert.ok(cancel < 1000);
  // a new sweep after the cancel works (fresh worker)
  await page.fill('#sw-n', '1');
  await page.fill('#sw-periods', '5');
  await page.click('#sweep-run');
  await page.waitForFunction(() => /^Done: 1 frequencies/.test(document.getElementById('sweep-status').textContent), null, { timeout: 60000 });
  assert.deepEqual(errors, []);
  await context.close();
});

test('a failed worker instance (injected trap) is replaced: the next sweep runs; the page is not stuck', async () => {
  const { page, context, errors } = await open('view=primary&sw.n=2&sw.periods=5&sw.lambda=0.001&sw.dir=up');
  await page.evaluate(() => { window.__rb.inject.workerTrap = true; });
  await page.click('#sweep-run');
  await page.waitForFunction(() => /^Sweep stopped: /.test(document.getElementById('sweep-status').textContent), null, { timeout: 60000 });
  assert.match(await page.textContent('#sweep-status'), /WebAssembly instance failed \(unreachable \(injected failure\)\); a fresh worker runs the next sweep/);
  assert.equal(await page.isEnabled('#sweep-run'), true, 'the run button is enabled again');
  assert.equal(await page.isEnabled('#sweep-cancel'), false);
  // the page still computes, and the next sweep runs in a fresh worker
  await edit(page, '#x-lambda', '0.005');
  assert.equal(await page.isVisible('#stale'), false);
  await page.click('#sweep-run');
  await page.waitForFunction(() => /^Done: 2 frequencies/.test(document.getElementById('sweep-status').textContent), null, { timeout: 60000 });
  assert.deepEqual(errors, []);
  await context.close();
});

test('a failed main-thread instance (injected trap) is restarted and the page recomputes', async () => {
  const { page, context, errors } = await open();
  const w0 = await page.textContent('#modes-table tbody tr td.omega');
  await page.evaluate(() => { window.__rb.inject.libraryTrap = true; });
  // the edit's recomputation meets the failure: a message, then a fresh instance recomputes
  await page.fill('#in-cableTension', '300000');
  await page.waitForFunction(() => window.__rb.libraryRestarts === 1, null, { timeout: 30000 });
  await page.waitForFunction(() => window.__rb.lastRecompute && window.__rb.lastRecompute.ok && window.__rb.recomputes.length >= 3, null, { timeout: 30000 });
  await settled(page);
  assert.equal(await page.isVisible('#stale'), false);
  const w1 = await page.textContent('#modes-table tbody tr td.omega');
  assert.notEqual(w1, w0, 'the table shows the edited parameters');
  const expected = await page.evaluate(async () => {
    const lib = await import('./pkg/roller_battery.js');
    const p = lib.defaultParams();
    p.cableTension = 300000;
    return lib.modal(p).omega[0];
  });
  assert.ok(Math.abs(Number(w1) - expected) <= 5e-7, `shown ${w1}, modal() ${expected}`);
  assert.ok((await page.evaluate(() => window.__rb.errors)).some((e) => /wasm instance failed: unreachable \(injected failure\)/.test(e)));
  // further edits work on the new instance
  await edit(page, '#in-cableTension', '455069.89593223954');
  assert.equal(await page.textContent('#modes-table tbody tr td.omega'), w0);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a parallel sweep (two workers) draws its states at the excitation Ω on Fig. 6e–f', async () => {
  // three frequencies around the excitation Ω = 0.3623 (default), a few periods each
  // (with the load on mode 1 only, the forcing of the single-mode theory)
  const { page, context, errors } = await open('view=primary&sw.n=3&sw.periods=20&sw.wmin=0.36&sw.wmax=0.365&sw.dir=parallel&sw.load=mode');
  assert.equal(await page.inputValue('#sw-dir'), 'parallel');
  assert.equal(await page.inputValue('#sw-load'), 'mode');
  const labels = (id) => page.evaluate((id) => [...document.querySelectorAll(`[data-plot-id="${id}"] svg g[data-label]`)].map((g) => g.dataset.label), id);
  assert.ok(!(await labels('pr.confLow')).some((l) => /time integration/.test(l)), 'no sweep state before the sweep');
  await page.click('#sweep-run');
  await page.waitForFunction(() => /^Done/.test(document.getElementById('sweep-status').textContent), null, { timeout: 120000 });
  // one 'both'-like result: 3 up + 3 down frequencies from the two workers
  assert.match(await page.textContent('#sweep-status'), /^Done: 6 frequencies/);
  await settled(page);
  const pts = await page.evaluate(() => document.querySelector('[data-plot-id="pr.frc"] .plot').data.filter((t) => /time integration/.test(t.name)).map((t) => [t.name, t.x.length]));
  assert.deepEqual(pts.sort(), [['time integration, down (load on mode m only)', 3], ['time integration, up (load on mode m only)', 3]]);
  // the states of the last period at the grid Ω nearest to 0.3623 (0.3625), one per direction
  const all = [...(await labels('pr.confLow')), ...(await labels('pr.confHigh'))].filter((l) => /time integration/.test(l));
  assert.equal(all.length, 2, JSON.stringify(all));
  assert.ok(all.some((l) => /up sweep \(load on mode m\)/.test(l)) && all.some((l) => /down sweep \(load on mode m\)/.test(l)), JSON.stringify(all));
  for (const l of all) {
    const a = Number(/a = ([-+0-9.e]+)/.exec(l)[1]);
    assert.ok(Number.isFinite(a) && a > 0, l);
  }
  await page.locator('[data-plot-id="pr.confLow"]').screenshot({ path: join(SHOTS, 'primary-sweep-frames-low.png') });
  await page.locator('[data-plot-id="pr.confHigh"]').screenshot({ path: join(SHOTS, 'primary-sweep-frames-high.png') });
  // animation moves the dashed layer too, and stops cleanly
  await page.click('[data-plot-id="pr.confLow"] button.animate');
  await page.waitForTimeout(300);
  await page.click('[data-plot-id="pr.confLow"] button.animate');
  // clearing the points removes the sweep states
  await page.click('#sweep-clear');
  await settled(page);
  assert.ok(![...(await labels('pr.confLow')), ...(await labels('pr.confHigh'))].some((l) => /time integration/.test(l)));
  assert.deepEqual(errors, []);
  await context.close();
});

test('the URL round-trips the state', async () => {
  const { page, context, errors } = await open('view=primary');
  const d = await page.inputValue('#in-damping-thetaA-0'); // the default, kept in the list
  await edit(page, '#in-cableTension', '300000');
  await edit(page, '#in-damping-thetaA-2', '25');
  await edit(page, '#x-lambda', '0.005');
  await page.selectOption('#pr-basis', 'oneMode');
  await settled(page);
  await page.waitForTimeout(100);
  const url = page.url();
  assert.match(url, /#.*view=primary/);
  assert.match(url, /p\.cableTension=300000/);
  assert.ok(url.includes(`p.damping.thetaA=${d},${d},25,${d}`), url);
  assert.match(url, /pr\.basis=oneMode/);
  const summary = await page.textContent('#pr-summary');
  const frc = await plotData(page, 'pr.frc');
  const b = await open(url.slice(url.indexOf('#') + 1));
  assert.equal(await b.page.getAttribute('#tab-primary', 'aria-selected'), 'true');
  assert.equal(await b.page.inputValue('#in-cableTension'), '300000');
  assert.equal(await b.page.inputValue('#in-damping-thetaA-2'), '25');
  assert.equal(await b.page.inputValue('#x-lambda'), '0.005');
  assert.equal(await b.page.inputValue('#pr-basis'), 'oneMode');
  assert.equal(await b.page.textContent('#pr-summary'), summary);
  assert.deepEqual(await plotData(b.page, 'pr.frc'), frc);
  assert.equal(b.page.url(), url, 'the reopened page writes the same URL');
  // strict parsing: unknown keys and malformed values give a message, the rest applies
  const c = await open('view=modes&p.nope=1&p.cableTension=abc&p.mP=1,2&x.lambda=0.004');
  const msg = await c.page.textContent('#url-message');
  assert.match(msg, /unknown key "p\.nope"/);
  assert.match(msg, /p\.cableTension="abc": "abc" is not a number/);
  assert.match(msg, /p\.mP="1,2": must list 8 numbers/);
  assert.equal(await c.page.inputValue('#x-lambda'), '0.004');
  assert.deepEqual([...errors, ...b.errors, ...c.errors], []);
  await Promise.all([context.close(), b.context.close(), c.context.close()]);
});

test('a script injected through the URL stays inert', async () => {
  const payloads = [
    ['view', '<img src=x onerror="window.__pwned=1">'],
    ['p.cableTension', '<script>window.__pwned=2</script>'],
    ['<svg onload="window.__pwned=3">', '1'],
    ['x.lambda', '1e-3"><img src=x onerror=alert(4)>'],
    ['embed', '<iframe src="javascript:alert(5)">'],
    ['ir.case', '"><script>alert(6)</script>'],
  ];
  const hash = payloads.map(([k, v]) => `${encodeURIComponent(k)}=${encodeURIComponent(v)}`).join('&');
  const { page, context, errors, dialogs } = await open(hash);
  await page.waitForTimeout(500);
  assert.equal(await page.evaluate(() => window.__pwned), undefined);
  assert.deepEqual(dialogs, []);
  const injected = await page.evaluate(() => ({
    imgs: document.querySelectorAll('img').length,
    scripts: [...document.querySelectorAll('script')].map((s) => s.getAttribute('src')),
    iframes: document.querySelectorAll('iframe').length,
    svgOnload: document.querySelectorAll('svg[onload]').length,
  }));
  assert.deepEqual(injected, { imgs: 0, scripts: ['main.js'], iframes: 0, svgOnload: 0 });
  const msg = await page.textContent('#url-message');
  assert.match(msg, /view="<img src=x onerror="window.__pwned=1">": must be one of/);
  assert.match(msg, /unknown key "<svg onload="window.__pwned=3">"/);
  // the page still works on the defaults
  assert.equal(await page.getAttribute('#tab-modes', 'aria-selected'), 'true');
  assert.equal(await page.isVisible('#fatal'), false);
  await page.screenshot({ path: join(SHOTS, 'url-injection.png') });
  assert.deepEqual(errors, []);
  await context.close();
});

test('exports produce PNG, SVG, CSV and JSON files', async () => {
  const { page, context, errors } = await open();
  const files = {};
  const grab = async (id, kind) => {
    const [dl] = await Promise.all([page.waitForEvent('download', { timeout: 30000 }), page.click(`[data-plot-id="${id}"] .plot-tools button:text-is("${kind}")`)]);
    const path = join(DOWNLOADS, dl.suggestedFilename());
    await dl.saveAs(path);
    files[`${id}.${kind}`] = { file: dl.suggestedFilename(), bytes: statSync(path).size };
    return readFileSync(path);
  };
  for (const id of ['modes.ratios1', 'modes.shape1']) {
    const png = await grab(id, 'PNG');
    assert.deepEqual([...png.subarray(0, 4)], [0x89, 0x50, 0x4e, 0x47], `${id} PNG signature`);
    assert.ok(png.length > 2000);
    const svg = (await grab(id, 'SVG')).toString('utf8');
    assert.match(svg, /<svg[\s\S]*<\/svg>\s*$/);
    const csv = (await grab(id, 'CSV')).toString('utf8');
    assert.match(csv, /^# roller-battery /);
    assert.match(csv, /# parameters=\{"dB":/);
    assert.ok(csv.trim().split('\n').length > 6);
    const json = JSON.parse((await grab(id, 'JSON')).toString('utf8'));
    assert.equal(json.id, id);
    assert.ok(json.parameters.cableTension > 0);
    assert.ok(json.curves.length >= 1);
  }
  await page.click('#tab-primary');
  await settled(page);
  const json = JSON.parse((await grab('pr.frc', 'JSON')).toString('utf8'));
  assert.equal(json.options.lambda, 0.00827);
  assert.ok(json.curves.some((c) => c.columns.stable));
  const png = await grab('pr.outputs', 'PNG');
  assert.deepEqual([...png.subarray(0, 4)], [0x89, 0x50, 0x4e, 0x47]);
  metrics.exports = files;
  assert.deepEqual(errors, []);
  await context.close();
});

test('embedding: one live plot in another page', async () => {
  const { page, context, errors } = await open('', { path: 'embed-example.html' });
  const frame = page.frameLocator('#embed-frc');
  await frame.locator('[data-plot-id="pr.frc"] .plot .main-svg').first().waitFor({ timeout: 60000 });
  const f = page.frames().find((x) => /embed=pr\.frc/.test(x.url()));
  await f.waitForFunction(() => window.__rb && window.__rb.ready);
  const visible = await f.evaluate(() => [...document.querySelectorAll('.plot-card')].filter((c) => c.offsetParent !== null).map((c) => c.dataset.plotId));
  assert.deepEqual(visible, ['pr.frc']);
  assert.equal(await f.evaluate(() => document.querySelector('#x-lambda').value), '0.005');
  await page.frameLocator('#embed-ratios').locator('[data-plot-id="modes.ratios1"] .plot .main-svg').first().waitFor({ timeout: 60000 });
  await page.waitForTimeout(500);
  await page.screenshot({ path: join(SHOTS, 'embed-example.png'), fullPage: true });
  assert.deepEqual(errors, []);
  await context.close();
});

test('2:1 internal resonance view', async () => {
  const { page, context, errors } = await open('view=internal');
  const has = await page.evaluate(async () => typeof (await import('./pkg/roller_battery.js')).internalResonance === 'function');
  if (!has) {
    assert.equal(await page.isVisible('#ir-unavailable'), true);
  } else {
    assert.equal(await page.isVisible('#ir-unavailable'), false);
    const d = await plotData(page, 'ir.force');
    assert.ok(d && d.some((t) => t.x.length > 1), 'force-response curves drawn');
    const layout = await page.evaluate(() => document.querySelector('[data-plot-id="ir.force"] .plot').layout.xaxis.type);
    assert.equal(layout, 'log');
    // the paper presets
    const presets = await page.evaluate(() => [...document.querySelectorAll('#ir-preset option')].map((o) => o.value).filter(Boolean));
    assert.ok(presets.length >= 4);
    for (const id of presets) {
      await page.selectOption('#ir-preset', id);
      await page.waitForFunction(() => window.__rb.lastRecompute.view === 'internal');
      await settled(page);
      await page.screenshot({ path: join(SHOTS, `internal-${id}.png`), fullPage: true });
    }
  }
  assert.deepEqual(errors, []);
  await context.close();
});

test('excitation: cable speed and interwire distance converted to Ω and back; presets', async () => {
  const { page, context, errors } = await open();
  const tc = await page.evaluate(async () => {
    const lib = await import('./pkg/roller_battery.js');
    return lib.modal(lib.defaultParams()).tc;
  });
  const lper = Number(await page.inputValue('#x-lper'));
  await edit(page, '#x-vc', '3');
  const omega = Number(await page.inputValue('#x-omega'));
  const expected = (2 * Math.PI * (3 / 3.6) * tc) / lper;
  assert.ok(Math.abs(omega - expected) <= 1e-5 * expected, `Ω = ${omega}, expected ${expected}`);
  await edit(page, '#x-omega', '0.5');
  const vc = Number(await page.inputValue('#x-vc'));
  const vcExpected = ((0.5 * lper) / (2 * Math.PI * tc)) * 3.6;
  assert.ok(Math.abs(vc - vcExpected) <= 1e-4 * vcExpected, `Vc = ${vc}, expected ${vcExpected}`);
  assert.match(page.url(), /x\.omega=0\.5/);
  // a paper preset sets the view and its options
  await page.selectOption('#preset', 'view=primary&pr.xis=1,0.5');
  await page.waitForFunction(() => window.__rb.lastRecompute.view === 'primary');
  await settled(page);
  assert.equal(await page.getAttribute('#tab-primary', 'aria-selected'), 'true');
  assert.equal(await page.inputValue('#pr-xis'), '1,0.5');
  assert.equal(await page.inputValue('#x-omega'), '0.3623', 'a preset starts from the case study');
  await page.click('#reset');
  await page.waitForTimeout(200);
  assert.equal(await page.getAttribute('#tab-primary', 'aria-selected'), 'true', 'reset keeps the view');
  assert.deepEqual(errors, []);
  await context.close();
});

/** A figure's traces with their names, line dash, text and axes (for the exact overlay). */
const traces = (page, id) => page.evaluate((id) => {
  const d = document.querySelector(`[data-plot-id="${id}"] .plot`);
  return d && d.data ? d.data.map((t) => ({ name: t.name, x: Array.from(t.x ?? []), y: Array.from(t.y ?? []), dash: t.line?.dash ?? null, text: t.text ? Array.from(t.text) : null, xaxis: t.xaxis ?? 'x' })) : null;
}, id);

/** Download one export of figure `id` into artifacts/downloads; returns its bytes. */
async function grabExport(page, id, kind) {
  const [dl] = await Promise.all([page.waitForEvent('download', { timeout: 30000 }), page.click(`[data-plot-id="${id}"] .plot-tools button:text-is("${kind}")`)]);
  const path = join(DOWNLOADS, `exact-${dl.suggestedFilename()}`);
  await dl.saveAs(path);
  return readFileSync(path);
}

const exactRuns = (page, prefix) => page.evaluate((p) => window.__rb.exact?.[p]?.runs.length ?? 0, prefix);

test('exact (harmonic balance) overlay on the primary resonance: worker, progress, folds, comparison, states, URL, exports', async () => {
  // H = 5 on a window around the folds keeps the run short (the default is H = 7 on the FRC window)
  const { page, context, errors } = await open('view=primary&pr.exact=0&pr.exactH=5&pr.exactWmin=0.34&pr.exactWmax=0.38');
  assert.equal(await page.isChecked('#pr-exact'), false);
  assert.equal(await page.textContent('#pr-exact-status'), 'Exact overlay off.');
  // the main thread's longest frame gap while the worker computes
  await page.evaluate(() => {
    window.__gaps = { max: 0, last: performance.now(), on: true };
    const f = (t) => {
      window.__gaps.max = Math.max(window.__gaps.max, t - window.__gaps.last);
      window.__gaps.last = t;
      if (window.__gaps.on) requestAnimationFrame(f);
    };
    requestAnimationFrame(f);
  });
  const t0 = Date.now();
  await page.check('#pr-exact');
  await page.waitForFunction(() => /points, Ω = /.test(document.getElementById('pr-exact-status').textContent) || (window.__rb.exact?.pr?.runs.length ?? 0) > 0, null, { timeout: 60000 });
  assert.ok(page.workers().some((w) => /\/worker\.js$/.test(w.url())), 'runs in the module worker');
  await page.waitForFunction(() => window.__rb.exact.pr.runs.length > 0, null, { timeout: 120000 });
  const wall = Date.now() - t0;
  await settled(page);
  const gap = await page.evaluate(() => { window.__gaps.on = false; return window.__gaps.max; });
  const st = await page.evaluate(() => ({ ...window.__rb.exact.pr, runs: window.__rb.exact.pr.runs.map((r) => ({ ms: r.ms, points: r.points })) }));
  assert.ok(st.progress > 0, 'progress reported');
  assert.equal(st.errors.length, 0, JSON.stringify(st.errors));
  assert.match(await page.textContent('#pr-exact-status'), /^Done: \d+ points on \d+ branch/);
  assert.equal(await page.evaluate(() => document.getElementById('pr-exact-progress').value), 1);
  metrics.exactPrimary = { workerMs: +st.runs[0].ms.toFixed(0), points: st.runs[0].points, wallMs: wall, progressReports: st.progress, longestFrameGapMs: +gap.toFixed(1), options: 'H = 5, Ω ∈ [0.34, 0.38]' };
  console.log('exact overlay (primary):', JSON.stringify(metrics.exactPrimary));
  assert.ok(gap < 1000, `main thread blocked for ${gap} ms`);

  // FRC: stable solid, unstable dashed, LP markers at the exact folds (≈ 0.3495 and 0.367)
  const frc = await traces(page, 'pr.frc');
  const ex = frc.filter((t) => /^exact, H = 5/.test(t.name));
  assert.ok(ex.some((t) => /\(stable\)$/.test(t.name) && t.dash === 'solid' && t.x.length > 5), JSON.stringify(ex.map((t) => t.name)));
  assert.ok(ex.some((t) => /\(unstable\)$/.test(t.name) && t.dash === 'dash' && t.x.length > 3));
  const sp = frc.find((t) => t.name === 'exact: special points');
  assert.ok(sp, 'special points drawn');
  const lp = sp.x.filter((_, i) => sp.text[i] === 'LP');
  assert.equal(lp.length, 2, JSON.stringify(sp));
  assert.ok(lp.some((w) => Math.abs(w - 0.349) < 0.003) && lp.some((w) => Math.abs(w - 0.367) < 0.002), `LP at ${lp}`);
  // the asymptotic curve marked where it is off the exact stable branch by more than 5 %
  assert.ok(frc.some((t) => /^asymptotic off the exact stable branch by > 5 %/.test(t.name)));
  const bands = await page.evaluate(() => document.querySelector('[data-plot-id="pr.frc"] .plot').layout.shapes.filter((s) => s.type === 'rect').length);
  assert.ok(bands >= 1);
  const summary = await page.textContent('#pr-exact-summary');
  assert.match(summary, /^Exact \(harmonic balance, H = 5, load at the rollers \(the sweep.s load selector\), Ω ∈ \[0\.34, 0\.38\]\)/);
  assert.match(summary, /LP at Ω = 0\.349\d*, 0\.36\d+/);
  assert.match(summary, /largest difference [\d.]+ % at Ω = 0\.3\d+; off by more than 5 % .* on Ω ∈ 0\.3/);
  assert.match(summary, /Truncation check H = 5 → 7 at a = [\d.]+: relative change /);
  // P8, A2, B1, C: the exact outputs on the four panels
  const outs = await traces(page, 'pr.outputs');
  assert.deepEqual([...new Set(outs.filter((t) => /^exact, H = 5 \(stable\)/.test(t.name)).map((t) => t.xaxis))].sort(), ['x', 'x2', 'x3', 'x4']);
  // Fig. 6e–f: the exact stable states at Ω = 0.3623, one on each card
  const labels = (id) => page.evaluate((id) => [...document.querySelectorAll(`[data-plot-id="${id}"] svg g[data-label]`)].map((g) => g.dataset.label), id);
  const low = (await labels('pr.confLow')).filter((l) => /^exact/.test(l));
  const high = (await labels('pr.confHigh')).filter((l) => /^exact/.test(l));
  assert.equal(low.length, 1, JSON.stringify(low));
  assert.equal(high.length, 1, JSON.stringify(high));
  const aOf = (l) => Number(/a = ([-+0-9.e]+)/.exec(l)[1]);
  assert.ok(aOf(low[0]) < 0.05 && aOf(high[0]) > 0.2, `${low} / ${high}`);
  await page.locator('#pr-exact-controls').scrollIntoViewIfNeeded();
  await page.screenshot({ path: join(SHOTS, 'primary-exact.png'), fullPage: true });
  await page.locator('[data-plot-id="pr.frc"]').screenshot({ path: join(SHOTS, 'primary-exact-frc.png') });
  await page.locator('[data-plot-id="pr.outputs"]').screenshot({ path: join(SHOTS, 'primary-exact-outputs.png') });
  await page.locator('[data-plot-id="pr.confHigh"]').screenshot({ path: join(SHOTS, 'primary-exact-state-high.png') });

  // exports: the figure files show the exact traces, CSV / JSON carry the branch data and options
  const json = JSON.parse((await grabExport(page, 'pr.frc', 'JSON')).toString('utf8'));
  assert.equal(json.options.exact.options.harmonics, 5);
  assert.deepEqual(json.options.exact.options.omega, [0.34, 0.38]);
  assert.equal(json.options.exact.forCurrentInputs, true);
  assert.ok(json.options.exact.specialPoints.filter((s) => s.kind === 'LP').length === 2);
  assert.ok(json.options.exact.comparison.exceeds.length >= 1);
  const b0 = json.curves.find((c) => c.name === 'a exact branch 0 (periodic)');
  assert.ok(b0 && b0.columns.a.length > 10 && b0.columns.stable.length === b0.columns.a.length, 'exact branch in the JSON');
  assert.ok(json.curves.some((c) => c.name === 'a exact special points' && c.columns.kind.includes('LP')));
  assert.ok(json.curves.some((c) => /^exact comparison/.test(c.name) && c.columns.relativeDifference.length > 0));
  const csv = (await grabExport(page, 'pr.outputs', 'CSV')).toString('utf8');
  assert.match(csv, /^p8 exact branch 0 \(periodic\),/m);
  assert.match(csv, /# options=.*"exact":\{"method":"periodicResponse/);
  const svg = (await grabExport(page, 'pr.frc', 'SVG')).toString('utf8');
  assert.match(svg, /exact, H = 5 \(stable\)/);
  const png = await grabExport(page, 'pr.frc', 'PNG');
  assert.deepEqual([...png.subarray(0, 4)], [0x89, 0x50, 0x4e, 0x47]);

  // the URL holds the overlay and its options; a reopened link computes the same curves
  await page.waitForTimeout(100);
  const url = page.url();
  // on is the default (issue 24): not written
  assert.doesNotMatch(url, /pr\.exact=/);
  assert.match(url, /pr\.exactH=5/);
  assert.match(url, /pr\.exactWmin=0\.34&pr\.exactWmax=0\.38/);
  const b = await open(url.slice(url.indexOf('#') + 1));
  assert.equal(await b.page.isChecked('#pr-exact'), true);
  assert.equal(await b.page.inputValue('#pr-exact-h'), '5');
  await b.page.waitForFunction(() => (window.__rb.exact?.pr?.runs.length ?? 0) > 0, null, { timeout: 120000 });
  await settled(b.page);
  const sp2 = (await traces(b.page, 'pr.frc')).find((t) => t.name === 'exact: special points');
  assert.deepEqual(sp2.x, sp.x);
  assert.equal(b.page.url(), url);
  // strict parsing of the overlay's keys
  const c = await open('view=primary&pr.exact=2&pr.exactH=5.5&pr.exactWmin=x');
  const msg = await c.page.textContent('#url-message');
  assert.match(msg, /pr\.exact="2": must be 1 or 0/);
  assert.match(msg, /pr\.exactH="5\.5": "5\.5" is not an integer/);
  assert.match(msg, /pr\.exactWmin="x": "x" is not a number/);
  assert.equal(await c.page.isChecked('#pr-exact'), true, 'a refused value leaves the default (on)');
  // toggled off: the overlay leaves the figures
  await page.uncheck('#pr-exact');
  await page.waitForFunction(() => window.__rb.lastRecompute.view === 'primary' && !document.querySelector('[data-plot-id="pr.frc"] .plot').data.some((t) => /^exact/.test(t.name)), null, { timeout: 30000 });
  assert.deepEqual([...errors, ...b.errors, ...c.errors], []);
  await Promise.all([context.close(), b.context.close(), c.context.close()]);
});

test('exact overlay on the 2:1 force response: a long run is cancelled, a short one draws a_m and a_n, library errors name the field', async () => {
  // λ up to 0.1 at H = 7: the exact branch folds many times before it runs away (tens of seconds)
  const { page, context, errors } = await open('view=internal&ir.exact=1&ir.exactLmax=0.1');
  await page.waitForFunction(() => /points, λ = /.test(document.getElementById('ir-exact-status').textContent), null, { timeout: 60000 });
  // an edit that leaves the exact inputs alone is redrawn at once while the worker computes
  const n = await page.evaluate(() => window.__rb.recomputes.length);
  const te = Date.now();
  await page.selectOption('#ir-yscale', 'log');
  await page.waitForFunction((k) => window.__rb.recomputes.length > k, n);
  const editMs = Date.now() - te;
  assert.equal(await page.isEnabled('#ir-exact-cancel'), true);
  await page.waitForTimeout(500);
  const latency = await page.evaluate(async () => {
    const t0 = performance.now();
    document.getElementById('ir-exact-cancel').click();
    // capped as the time sweep's: a run that ended otherwise fails the test instead of hanging it
    while (!/^Cancelled/.test(document.getElementById('ir-exact-status').textContent) && performance.now() - t0 < 10000) await new Promise((r) => setTimeout(r, 1));
    return performance.now() - t0;
  });
  const after1 = await page.textContent('#ir-exact-status');
  assert.match(after1, /^Cancelled after \d+ points \(stopped in [\d.]+ ms\)/);
  await page.waitForTimeout(1500);
  assert.equal(await page.textContent('#ir-exact-status'), after1, 'no progress after the cancel');
  assert.equal(await page.isEnabled('#ir-exact-run'), true);
  assert.equal(await page.isEnabled('#ir-exact-cancel'), false);
  metrics.exactCancel = { latencyMs: +latency.toFixed(1), editDuringRunMs: editMs };
  console.log('exact overlay cancel:', JSON.stringify(metrics.exactCancel));
  assert.ok(latency < 1000);
  // a short run in a fresh worker: up to the first period doubling and past it (H = 3)
  await page.fill('#ir-exact-h', '3');
  await page.fill('#ir-exact-lmax', '0.01');
  await page.waitForFunction(() => (window.__rb.exact?.ir?.runs.length ?? 0) > 0, null, { timeout: 120000 });
  await settled(page);
  const tr = await traces(page, 'ir.force');
  assert.ok(tr.some((t) => /^a_n exact, H = 3 \(stable\)/.test(t.name) && t.dash === 'solid' && t.x.length > 3));
  assert.ok(tr.some((t) => /^a_m exact, H = 3 \(unstable\)/.test(t.name) && t.dash === 'dash' && t.y.some((v) => v > 0)), 'a_m on the Ω/2 branch');
  const sp = tr.find((t) => t.name === 'exact: special points' && t.showlegend !== false);
  assert.ok(sp && sp.text.includes('PD'), JSON.stringify(sp?.text));
  assert.match(await page.textContent('#ir-exact-summary'), /First period doubling of the Ω-periodic branch at λ = 0\.009\d*/);
  await page.locator('#ir-exact-controls').scrollIntoViewIfNeeded();
  await page.screenshot({ path: join(SHOTS, 'internal-exact.png'), fullPage: true });
  await page.locator('[data-plot-id="ir.force"]').screenshot({ path: join(SHOTS, 'internal-exact-force.png') });
  const json = JSON.parse((await grabExport(page, 'ir.force', 'JSON')).toString('utf8'));
  assert.equal(json.options.exact.options.continuation, 'lambda');
  assert.deepEqual(json.options.exact.options.modes, [1, 3]);
  assert.ok(json.curves.some((c) => c.name === 'force exact branch 1 (subharmonic)' && c.columns.am.length > 3));
  assert.match(page.url(), /ir\.exactH=3.*ir\.exactLmax=0\.01/);
  assert.doesNotMatch(page.url(), /ir\.exact=/, 'on is the default (issue 24): not written');
  // the exact frequency response at the curve's λ = 8.27e−3: Newton from rest does not
  // converge at the window's first Ω, so the library enters it along the force response there;
  // it draws on the frequency-response figure
  const runs0 = await page.evaluate(() => window.__rb.exact.ir.runs.length);
  await page.selectOption('#ir-exact-curve', 'frequency');
  await page.waitForFunction((k) => window.__rb.exact.ir.runs.length > k, runs0, { timeout: 120000 });
  await settled(page);
  assert.ok((await traces(page, 'ir.frequency')).some((t) => /^a_n exact, H = 3/.test(t.name) && t.x.length > 3));
  // a bad H: the library's rule at the field; the last complete result stays, marked
  await page.fill('#ir-exact-h', '30');
  await page.waitForFunction(() => (window.__rb.exact?.ir?.errors.length ?? 0) > 0, null, { timeout: 60000 });
  await settled(page);
  assert.ok((await traces(page, 'ir.frequency')).some((t) => /previous inputs/.test(t.name)));
  // the library's rule, named as the page labels the field
  assert.match(await page.textContent('#ir-exact-h-err'), /^harmonics H: must be an integer in \[1, 25\] under params.contact "bilateral" \(got 30\)/);
  // the page stays usable
  await page.click('#tab-primary');
  await page.waitForFunction(() => window.__rb.lastRecompute.view === 'primary');
  assert.equal(await page.isVisible('#fatal'), false);
  assert.deepEqual(errors, []);
  await context.close();
});
