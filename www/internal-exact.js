// The exact overlay of the 2:1 internal-resonance view: periodicResponse with modes [m, n]
// (`mode: n`), the load at the rollers and the curve's ξ.
// - force response (continuation "lambda") at Ω = ω_excited + σ1, ω from the model;
// - frequency response (continuation "omega") over Ω = ω_excited + σ1 for σ1 in the curve's
//   range, at its λ; drawn against σ1 = Ω − ω_excited.
// Amplitudes as the asymptotic a_m, a_n: with n excited (Ω ≈ ω_n), a_n is mode n at Ω
// (`amplitudes[1]`) and a_m mode m at Ω/2 (`subAmplitudes[0]`, zero on the Ω-periodic branch,
// nonzero on the Ω/2 branches born at period doublings); with m excited (Ω ≈ ω_m), a_m is
// mode m at Ω (`amplitudes[0]`) and a_n mode n at 2Ω (`harmonicContent`, harmonic 2ν).
// The exact model has its own σ2 = ω_n − 2ω_m: a curve's σ2 different from it is not applied.
// "both": the force and the frequency response at once, each in its own worker (PeriodicPool).
import { fmt } from './util.js';
import { textField, selectField } from './controls.js';
import { numberInput, selectInput } from './url-state.js';
import { ExactOverlay, exactTraces, exactSpecialTraces, exactCurves, intField, numField, EXACT_COLOR, EXACT_COLOR_2, EXACT_TEXT_2 } from './exact.js';

/** λ max of the exact force response when the field is empty: beyond about 1e−2 the exact
 * branch at Ω ≈ ω3 of the case study folds many times and runs away near λ = 2e−2 (tens of
 * seconds of continuation). */
export const EXACT_LAMBDA_CAP = 1e-2;

export function createInternalExact(ctx, { redraw }) {
  let fields;
  const overlay = new ExactOverlay(ctx, {
    prefix: 'ir',
    title: 'Exact periodic responses of the 2:1 curves (harmonic balance, in a Web Worker)',
    fields: (box, s) => (fields = {
      curve: selectField(box, { id: 'ir-exact-curve', label: 'exact curve', options: [['force', 'force response (λ)'], ['frequency', 'frequency response (σ1)'], ['both', 'both (two workers in parallel)']], value: 'force', onChange: s }),
      lmin: textField(box, { id: 'ir-exact-lmin', label: 'λ min', placeholder: 'curve’s', size: 7, onInput: s }),
      lmax: textField(box, { id: 'ir-exact-lmax', label: 'λ max', placeholder: `≤ ${EXACT_LAMBDA_CAP}`, size: 7, onInput: s, hint: `empty: the curve's λ max, at most ${EXACT_LAMBDA_CAP}` }),
    }),
    build(state, extra = {}) {
      // both curves: one run each, in two workers at once (issue 24)
      if (fields.curve.select.value === 'both') {
        const f = buildOne(state, extra, 'force');
        const q = buildOne(state, extra, 'frequency');
        const options = [f.options, q.options];
        return { options, key: JSON.stringify([state.params, options]), meta: { curve: 'both', parts: [f.meta, q.meta] } };
      }
      return buildOne(state, extra, fields.curve.select.value);
    },
    markError(m) {
      // the frequency response's window is the curve's σ1 range (no field of the overlay)
      if (!/^options\.lambdaRange/.test(m)) return false;
      fields.lmin.setError(m);
      return true;
    },
    onChange: () => redraw(),
    describe(v) {
      return Array.isArray(v.result) ? v.result.map((_, i) => describeOne(ExactOverlay.part(v, i))).join(' ') : describeOne(v);
    },
    parallel: 2,
  });

  function buildOne(state, { fo, rf, qo, rq } = {}, curve) {
    const H = intField(overlay.h, 'ir.exactH', 7);
    const r = curve === 'force' ? rf : rq;
    if (!r) throw Object.assign(new Error(`The asymptotic ${curve} response has no result (see its message): no exact overlay.`), { local: true });
    const excited = r.excited === 'm' ? 'm' : 'n';
    const wExc = excited === 'n' ? r.omegaNModel : r.omegaM;
    const base = { mode: r.n, modes: [r.m, r.n], xi: r.xi, harmonics: H, load: 'rollers', subharmonic: 2, compare: false, multipliers: false };
    const ps = r.branches.flatMap((b) => Array.from(b.param));
    let options;
    if (curve === 'force') {
      const l0 = numField(fields.lmin, 'ir.exactLmin', { positive: true }) ?? (fo.lambdaRange?.[0] ?? Math.min(...ps));
      const l1 = numField(fields.lmax, 'ir.exactLmax', { positive: true }) ?? Math.min(fo.lambdaRange?.[1] ?? Math.max(...ps), EXACT_LAMBDA_CAP);
      if (!(l1 > l0)) {
        fields.lmax.setError('ir.exactLmax: must be above λ min');
        throw Object.assign(new Error('ir.exactLmax: must be above λ min'), { local: true });
      }
      options = { ...base, continuation: 'lambda', bigOmega: wExc + r.fixed, lambdaRange: [l0, l1] };
    } else {
      for (const f of [fields.lmin, fields.lmax]) f.setError(null);
      const s = qo.sigma1Range ?? [Math.min(...ps), Math.max(...ps)];
      options = { ...base, continuation: 'omega', lambda: r.fixed, omega: [wExc + s[0], wExc + s[1]] };
    }
    const meta = { curve, m: r.m, n: r.n, excited, wExc, sigma1: curve === 'force' ? r.fixed : null, sigma2: r.sigma2, sigma2Model: r.sigma2Model };
    return { options, key: JSON.stringify([state.params, options]), meta };
  }

  function describeOne(v) {
    const r = v.result;
    const o = v.options;
    const mt = v.meta;
    const sp = r.specialPoints;
    const count = ['LP', 'BP', 'PD', 'NS'].map((k) => [k, sp.filter((s) => s.kind === k).length]).filter(([, n]) => n).map(([k, n]) => `${n} ${k}`).join(', ');
    const pd = sp.filter((s) => s.kind === 'PD' && s.branch === 0);
    const where = o.continuation === 'lambda'
      ? `at Ω = ω${mt.excited === 'n' ? mt.n : mt.m} + σ1 = ${fmt(o.bigOmega, 5)}, λ ∈ [${fmt(o.lambdaRange[0], 3)}, ${fmt(o.lambdaRange[1], 3)}]`
      : `at λ = ${fmt(o.lambda, 4)}, Ω ∈ [${fmt(o.omega[0], 5)}, ${fmt(o.omega[1], 5)}]`;
    const parts = [
      `Exact (harmonic balance, H = ${r.harmonics}, modes ${mt.m} and ${mt.n}, load at the rollers, ${where}${v.fresh ? '' : ', for the previous inputs'}): ` +
        r.branches.map((b) => `${b.kind === 'periodic' ? 'Ω-periodic' : 'Ω/2'} branch ${b.bigOmega.length} points (${b.stop})`).join(', ') +
        (count ? `; special points: ${count}` : '') + '.',
    ];
    if (pd.length && mt.excited === 'n') {
      const p = pd[0];
      parts.push(`First period doubling of the Ω-periodic branch at ${o.continuation === 'lambda' ? `λ = ${fmt(p.lambda, 4)}` : `σ1 = ${fmt(p.bigOmega - mt.wExc, 4)}`} (a_n = ${fmt(p.amplitude, 4)}): the Ω/2 response of mode ${mt.m} (a_m) starts there.`);
    }
    if (Math.abs(mt.sigma2 - mt.sigma2Model) > 1e-12) parts.push(`The curve's σ2 = ${fmt(mt.sigma2, 4)} is not applied to the exact model (its own σ2 = ω_n − 2ω_m = ${fmt(mt.sigma2Model, 4)}).`);
    const cv = r.convergence;
    if (cv) parts.push(cv.relativeChange === null || cv.relativeChange === undefined ? `Truncation check H = ${cv.harmonics} → ${cv.checkHarmonics}: Newton did not converge.` : `Truncation check H = ${cv.harmonics} → ${cv.checkHarmonics}: relative change ${fmt(cv.relativeChange, 2)}.`);
    if (r.notes.length) parts.push(`Notes: ${r.notes.join('; ')}.`);
    return parts.join(' ');
  }
  ctx.url.add('ir.exactCurve', selectInput(fields.curve.select, 'force'));
  ctx.url.add('ir.exactLmin', numberInput(fields.lmin.input, { def: '', allowEmpty: true }));
  ctx.url.add('ir.exactLmax', numberInput(fields.lmax.input, { def: '', allowEmpty: true }));

  /** The shown result for `curve` ('force' / 'frequency'), one part of a 'both' run; or null. */
  const ofCurve = (curve) => {
    const v = overlay.visible();
    if (!v) return null;
    if (v.meta.curve === 'both') return ExactOverlay.part(v, curve === 'force' ? 0 : 1);
    return v.meta.curve === curve ? v : null;
  };

  // a_m and a_n of a branch, as the asymptotic curves
  const am = (mt) => (mt.excited === 'n' ? (b) => b.subAmplitudes[0] : (b) => b.amplitudes[0]);
  const an = (mt) => (mt.excited === 'n' ? (b) => b.amplitudes[1] : (b) => b.harmonicContent.map((h) => h[2 * b.nu] ?? 0));

  return {
    overlay,
    element: overlay.element,

    /** Traces and export curves on the 'force' or 'frequency' figure. */
    traces(curve) {
      const v = ofCurve(curve);
      if (!v) return { tr: [], curves: [] };
      const r = v.result;
      const mt = v.meta;
      const x = curve === 'force' ? (b) => b.lambda : (b) => Array.from(b.bigOmega, (w) => w - mt.wExc);
      const tag = `exact, H = ${r.harmonics}${v.fresh ? '' : ' (previous inputs)'}`;
      const [fm, fn] = [am(mt), an(mt)];
      const tr = [
        ...exactTraces(r, { x, y: fm, name: `a_m ${tag}`, color: EXACT_COLOR, legendgroup: 'exact-am' }),
        ...exactTraces(r, { x, y: fn, name: `a_n ${tag}`, color: EXACT_COLOR_2, legendgroup: 'exact-an' }),
        // one legend entry for the special points of a_m and a_n (as the Primary view's)
        ...exactSpecialTraces(r, { x: (b, i) => x(b)[i], y: (b, i) => fm(b)[i], name: 'exact: special points', legendgroup: 'exact-sp' }),
        ...exactSpecialTraces(r, { x: (b, i) => x(b)[i], y: (b, i) => fn(b)[i], name: 'exact: special points', color: EXACT_COLOR_2, textColor: EXACT_TEXT_2, legendgroup: 'exact-sp', showlegend: false }),
      ];
      const xname = curve === 'force' ? 'lambda' : 'sigma1';
      const curves = exactCurves(r, curve, (b) => ({ [xname]: x(b), bigOmega: b.bigOmega, lambda: b.lambda, am: fm(b), an: fn(b) }),
        (sp) => ({ am: sp.map((s) => fm(r.branches[s.branch])[s.index]), an: sp.map((s) => fn(r.branches[s.branch])[s.index]) }));
      return { tr, curves };
    },

    note(curve) {
      const v0 = overlay.visible();
      if (!v0) return '';
      const v = ofCurve(curve);
      if (!v) return `The exact overlay is on the ${v0.meta.curve} response (option “exact curve”).`;
      return `Purple / orange: exact a_m / a_n (harmonic balance, H = ${v.result.harmonics}), solid stable, dashed unstable, special points labelled.${v.fresh ? '' : ' For the previous inputs (see the overlay status).'}`;
    },

    exportInfo: (curve) => {
      const v = overlay.visible();
      if (!v) return null;
      if (v.meta.curve !== 'both') return overlay.exportInfo();
      return overlay.exportInfo(curve === 'frequency' ? 1 : 0);
    },
  };
}
