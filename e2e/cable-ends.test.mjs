// Browser tests of the line beyond the battery (issue 25): the cable-ends choice in the Cable
// group, the Modes table's damping columns (projected, exact, radiation) and span sensitivity,
// and the line beside the modes table and the speed map that names the modes depending on the
// truncation, for fixed and for radiating ends.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage, settled } from './helpers.mjs';

let browser;
before(async () => {
  browser = await launch();
});
after(async () => browser?.close());

const open = (hash = '') => openPage(browser, hash);

const row = (page, s) => page.evaluate((s) => {
  const tr = document.querySelectorAll('#modes-table tbody tr')[s];
  return { exact: tr.querySelector('td.zeta-exact').textContent, rad: tr.querySelector('td.zeta-rad').textContent, span: tr.querySelector('td.span').textContent };
}, s);

test('modes table and speed map say which modes depend on the truncation; radiating ends from the Cable group', async () => {
  const { page, context, errors } = await open('view=modes');
  // fixed (the paper's default): the note names the truncated modes, mode 9 among them
  const m = await page.evaluate(async () => {
    const lib = await import('./pkg/roller_battery.js');
    const r = lib.modal(lib.defaultParams());
    return { dep: r.truncationDependent.slice(0, 16), s: r.spanSensitivity.slice(0, 8), ends: r.cableEnds };
  });
  assert.equal(m.ends, 'fixed');
  assert.equal(await page.inputValue('#in-cableEnds'), 'fixed');
  const note = await page.textContent('#modes-truncation');
  assert.match(note, /Cable ends fixed/);
  const listed = (s) => new RegExp(`[:,] ${s + 1} \\(`).test(note);
  m.dep.forEach((d, s) => assert.equal(listed(s), d, `mode ${s + 1} listed ${listed(s)}, flagged ${d}`));
  assert.ok(m.dep[8], 'mode 9 depends on the 1 m spans');
  const r0 = await row(page, 0);
  assert.equal(r0.rad, '0.000 %');
  assert.equal(Number(r0.span), Number(m.s[0].toFixed(3)));
  await page.click('#tab-speedmap');
  await settled(page);
  assert.match(await page.textContent('#sm-truncation'), /Cable ends fixed.*: 1 \(/);

  // radiating: the table's radiation column and the exact ζ follow, the notes say so
  await page.click('#tab-modes');
  await page.selectOption('#in-cableEnds', 'radiating');
  await settled(page);
  const mr = await page.evaluate(async () => {
    const lib = await import('./pkg/roller_battery.js');
    const p = lib.defaultParams();
    p.cableEnds = 'radiating';
    const r = lib.modal(p);
    return { z: r.dampingRatioExact[0], rad: r.radiationDampingRatio[0], n: r.dofs.length };
  });
  assert.equal(mr.n, 32);
  const r1 = await row(page, 0);
  assert.equal(r1.exact, `${(100 * mr.z).toFixed(3)} %`);
  assert.equal(r1.rad, `${(100 * mr.rad).toFixed(3)} %`);
  assert.ok(mr.rad > 0.05, `mode 1 radiates (ζ_rad ${mr.rad})`);
  assert.match(await page.textContent('#modes-truncation'), /Cable ends radiating/);
  assert.match(await page.textContent('#modes-scales'), /32 DOFs/);
  await page.click('#tab-speedmap');
  await settled(page);
  assert.match(await page.textContent('#sm-truncation'), /Cable ends radiating/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('modal damping ratios in %: "Fit dashpots" fills the Damping group, the modes table shows them', async () => {
  const { page, context, errors } = await open('view=modes');
  await page.fill('#in-zeta-fit', '0.5, 1');
  await page.click('#btn-zeta-fit');
  await settled(page);
  assert.match(await page.textContent('#zeta-fit-result'), /^Fitted: ζ = 0\.5, 1 % \(asked 0\.5, 1 %/);
  const zetas = await page.evaluate(() => [...document.querySelectorAll('#modes-table tbody tr')].slice(0, 2).map((tr) => tr.children[6].textContent));
  assert.deepEqual(zetas, ['0.500 %', '1.000 %']);
  assert.notEqual(await page.inputValue('#in-damping-thetaC'), '10', 'the dashpot fields hold the fitted values');
  // a bad ratio is named at the field, nothing changes
  const before = await page.inputValue('#in-damping-thetaC');
  await page.fill('#in-zeta-fit', '1, 50');
  await page.click('#btn-zeta-fit');
  assert.match(await page.textContent('#in-zeta-fit-err'), /ζ: modal damping ratios.*: must be a damping ratio in \[0\.01, 30\] % \(got 50\)/);
  assert.equal(await page.inputValue('#in-damping-thetaC'), before);
  assert.deepEqual(errors, []);
  await context.close();
});

test('the worked case at service conditions is one selector entry away: its excitation, its assumptions, its link', async () => {
  const { page, context, errors } = await open('view=modes');
  const sv = await page.evaluate(async () => {
    const lib = await import('./pkg/roller_battery.js');
    return lib.caseStudies().find((c) => c.id === 'service-6ms').service;
  });
  await page.selectOption('#case', 'service-6ms');
  await settled(page);
  assert.equal(Number(await page.inputValue('#x-lambda')), sv.lambda);
  assert.equal(Number(await page.inputValue('#x-omega')), sv.omega);
  assert.ok(Math.abs(Number(await page.inputValue('#x-vc')) - 21.6) < 1e-3, await page.inputValue('#x-vc'));
  assert.equal(await page.inputValue('#x-mode'), String(sv.nearestMode));
  const info = await page.textContent('#case-info');
  assert.match(info, /F = 1 kN per roller .* at 6 m\/s \(21\.6 km\/h/);
  assert.match(info, /Assumed inputs: \(1\) battery: the joint fit/);
  assert.match(await page.textContent('#modes-truncation'), /Cable ends radiating/);
  // the link holds the case only (its excitation is the case's default) and comes back whole
  await page.click('#tab-speedmap');
  await settled(page);
  const hash = await page.evaluate(() => location.hash);
  assert.match(hash, /case=service-6ms/);
  assert.doesNotMatch(hash, /x\.lambda/);
  const again = await open(hash.slice(1));
  assert.equal(Number(await again.page.inputValue('#x-lambda')), sv.lambda);
  assert.equal(await again.page.inputValue('#in-cableEnds'), 'radiating');
  // back to the default case: the paper's excitation again
  await page.selectOption('#case', 'joint-fit');
  await settled(page);
  assert.equal(await page.inputValue('#x-lambda'), '0.00827');
  assert.deepEqual(errors, []);
  assert.deepEqual(again.errors, []);
  await again.context.close();
  await context.close();
});

test('plain words: the glossary covers every term of issue 25 (tap), and the Excitation fields show their entry on hover', async () => {
  const { page, context, errors } = await open();
  const terms = await page.evaluate(() => [...document.querySelectorAll('#glossary dt')].map((d) => d.textContent.split(',').map((t) => t.trim())).flat());
  for (const t of ['λ', 'ξ', 'Ω', 'a', 'Γ', 'σ', 'saturation', 'lift-off margin', 'load ratio', 'outside the model']) assert.ok(terms.includes(t), `${t} in the glossary`);
  const gl = (t) => page.evaluate((t) => { const dt = [...document.querySelectorAll('#glossary dt')].find((d) => d.textContent.split(',').map((x) => x.trim()).includes(t)); return `${dt.textContent}: ${dt.nextElementSibling.textContent}`; }, t);
  assert.equal(await page.getAttribute('#x-lambda', 'title'), await gl('λ'));
  assert.equal(await page.getAttribute('#x-xi', 'title'), await gl('ξ'));
  assert.equal(await page.getAttribute('#x-omega', 'title'), await gl('Ω'));
  await page.click('#glossary summary');
  assert.ok(await page.isVisible('#glossary dd'));
  assert.deepEqual(errors, []);
  await context.close();
});
