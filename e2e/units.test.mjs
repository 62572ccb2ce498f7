// Unit tests of the page's pure modules, in Node (no browser): unit suffixes (www/units.js),
// number display and message capping (www/util.js), validity checks (www/validity.js).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { parseQuantity } from '../www/units.js';
import { inputText, cap, quote, plainMessage } from '../www/util.js';
import { validityWarnings, ROTATION_BOUND, CHECKS } from '../www/validity.js';

/** Equal to within the rounding of one multiplication (unit factors are binary fractions). */
const close = (r, v) => assert.ok(r.value !== undefined && Math.abs(r.value / v - 1) <= 2.3e-16, `${JSON.stringify(r)} vs ${v}`);

test('a number with a unit of the field\'s dimension is read in the field\'s unit', () => {
  assert.deepEqual(parseQuantity('455 kN', 'N'), { value: 455000 });
  assert.deepEqual(parseQuantity('455kN', 'N'), { value: 455000 });
  assert.deepEqual(parseQuantity('30 mm', 'm'), { value: 0.03 });
  assert.deepEqual(parseQuantity('8 m/s', 'km/h'), { value: 28.8 });
  assert.equal(parseQuantity('28 km/h', 'km/h').value, 28);
  close(parseQuantity('15 MN/m', 'N/m'), 15e6);
  assert.ok(Math.abs(parseQuantity('6 deg', 'rad').value - (6 * Math.PI) / 180) < 1e-15);
  close(parseQuantity('64.9 MN·m²', 'N·m²'), 64.9e6);
  close(parseQuantity('64.9 MNm2', 'N·m²'), 64.9e6);
  close(parseQuantity('28 km/h', 'm/s'), 28 / 3.6);
  assert.equal(parseQuantity('2.5e-3', 'N').value, 2.5e-3);
  assert.match(parseQuantity('30 kg', 'N').error, /^"30 kg": "kg" is not a unit of force \(use N, kN, MN\)$/);
  assert.match(parseQuantity('2.8x', 'm').error, /^"2\.8x" is not a number \(nor a number with a unit of length: m, mm, cm, km\)$/);
  assert.match(parseQuantity('abc', 'm').error, /^"abc" is not a number$/);
  assert.match(parseQuantity('3 kN', '–').error, /nondimensional/);
  assert.match(parseQuantity('1e400 kN', 'N').error, /not a number|out of range/);
  assert.ok(parseQuantity('x'.repeat(100000), 'N').error.length < 80, 'what was typed is quoted, capped');
});

test('inputs show 6 significant digits, integers whole; messages are capped and in plain words', () => {
  assert.equal(inputText(455069.89593223954), '455070');
  assert.equal(inputText(0.10000042529926989), '0.1');
  assert.equal(inputText(20), '20');
  assert.equal(inputText(-0.19670637993904486), '-0.196706');
  assert.equal(inputText(3067735.9971175203), '3067740');
  assert.equal(cap('a'.repeat(1000)).length, 400);
  assert.equal(quote('b'.repeat(100), 10), `"${'b'.repeat(9)}…"`);
  assert.equal(plainMessage('params.ne: invalid type: floating point `9.5`, expected usize'), 'params.ne: must be a whole number >= 0 (got 9.5)');
});

test('validity: rotations, amplitudes and loads beyond their bounds are flagged, small ones not', () => {
  const modal = { dofs: ['θA1', 'θB1', 'θC', 'p2'], shapes: [[0.5, 1.0, 0.2, 9]], forceScale: 6.3e6 };
  const state = { params: { cableTension: 4.55e5 }, modal };
  const result = (a) => ({ mode: 1, branches: [{ a: [0.1, a, 0.2], stable: [true, true, false], bigOmega: [0.3, 0.35, 0.4] }] });
  assert.deepEqual(validityWarnings({ kind: 'primary', result: result(0.5), state, lambda: 8e-3 }), []);
  const w = validityWarnings({ kind: 'primary', result: result(2), state, lambda: 50 });
  assert.equal(w.length, 3);
  assert.match(w[0].text, /Rotations up to 2 rad/);
  assert.ok(2 > ROTATION_BOUND);
  assert.match(w[1].text, /Modal amplitude 2 \(mode 1\) > 1/);
  assert.match(w[2].text, /692\.3 times the cable tension/);
  // an unstable point never triggers a warning (it is not a state the battery takes)
  const unstable = { mode: 1, branches: [{ a: [0.1, 50], stable: [true, false], bigOmega: [0.3, 0.35] }] };
  assert.deepEqual(validityWarnings({ kind: 'primary', result: unstable, state, lambda: 8e-3 }), []);
  assert.equal(typeof CHECKS.push, 'function', 'checks are a list to append to (lift-off)');
});

test('danger summary with the library (Node): near modes, pairs, band and service range', async () => {
  const { readFileSync, existsSync } = await import('node:fs');
  const pkg = new URL('../www/pkg/', import.meta.url);
  if (!existsSync(new URL('roller_battery_bg.wasm', pkg))) {
    console.log('danger summary: www/pkg not built, skipped (scripts/test-browser.sh builds it)');
    return;
  }
  const lib = await import(new URL('roller_battery.js', pkg).href);
  lib.initSync({ module: readFileSync(new URL('roller_battery_bg.wasm', pkg)) });
  const { dangerSummary } = await import('../www/danger.js');
  const params = lib.defaultParams();
  const modal = lib.modal(params);
  const lper = 0.075063;
  const kmh = (w) => ((w * lper) / (2 * Math.PI * modal.tc)) * 3.6;
  const exc = (omega, vmax = 30) => ({ mode: 1, lambda: 8.27e-3, xi: 1, omega, lper, vmax });
  // at the paper's Ω = 0.3623: near mode 1 (−1.9 %), in the 2:1 pair (1, 3), inside the band
  const d = dangerSummary(lib, { params, modal, exc: exc(0.3623) });
  assert.equal(d.level, 'danger');
  assert.equal(d.near[0].mode, 1);
  assert.ok(Math.abs(d.near[0].detuning - (0.3623 / modal.omega[0] - 1)) < 1e-12);
  assert.ok(Math.abs(d.near[0].dkmh - (kmh(0.3623) - kmh(modal.omega[0]))) < 1e-12);
  assert.ok(d.pairs.some((p) => p.m === 1 && p.n === 3 && p.mode === 1));
  assert.equal(d.band?.mode, 1);
  const r = lib.primaryResonance(params, { mode: 1, lambda: 8.27e-3, xi: 1, sigma: [-0.5 * modal.omega[0], 0.5 * modal.omega[0]], outputs: false, n: 200 });
  const folds = r.folds.map((f) => f.bigOmega).sort((a, b) => a - b);
  assert.ok(folds[0] < 0.3623 && 0.3623 < folds[folds.length - 1], 'the library says Ω = 0.3623 is between the folds');
  assert.equal(d.crossed.length, Array.from(modal.omega).filter((w) => kmh(w) <= 30).length);
  // between ω8 and ω9: nothing near, no band
  const far = dangerSummary(lib, { params, modal, exc: exc((modal.omega[7] + modal.omega[8]) / 2) });
  assert.equal(far.level, 'ok');
  assert.deepEqual(far.near, []);
  // a 2 km/h range crosses only the modes below 2 km/h
  const slow = dangerSummary(lib, { params, modal, exc: exc(0.3623, 2) });
  assert.deepEqual(slow.crossed.map((c) => c.mode), Array.from(modal.omega).map((w, i) => [w, i + 1]).filter(([w]) => kmh(w) <= 2).map(([, m]) => m));
});
