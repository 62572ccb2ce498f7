// The exact overlay of the primary-resonance view: periodicResponse over the FRC's Ω window
// at the excitation's mode, λ and ξ, with H and the sweep's load selector ("rollers" / "mode");
// its traces on the FRC (modal amplitude of mode m at Ω) and on the P8/A2/B1/C figure (peak
// e2 displacements, nondimensional as the asymptotic outputs), the special points, the Ω
// ranges where eq. (33) is off the exact stable branch by more than the tolerance, and the
// stable states at the excitation Ω (framesAt) for the Fig. 6e–f cards.
import { fmt } from './util.js';
import { textField } from './controls.js';
import { numberInput } from './url-state.js';
import { ExactOverlay, exactTraces, exactSpecialTraces, exactCurves, comparisonBands, comparisonMarks, rangesText, largestDifference, intField, numField, EXACT_COLOR } from './exact.js';
import { engineering, kmhFromOmega } from './units.js';

const LOAD_TEXT = { rollers: 'load at the rollers', mode: 'load on mode m only' };
const pct = (v) => `${fmt(100 * v, 3)} %`;

/** `last()`: the view's last asymptotic result ({ r, state, opts }); `load`: the sweep's load
 * select; `redraw()`: redraws the figures and the configuration cards. */
export function createPrimaryExact(ctx, { last, load, redraw }) {
  let fields;
  const overlay = new ExactOverlay(ctx, {
    prefix: 'pr',
    title: 'Exact periodic responses (harmonic balance, in a Web Worker)',
    fields: (box, s) => (fields = {
      wmin: textField(box, { id: 'pr-exact-wmin', label: 'Ω min', placeholder: 'FRC window', size: 7, onInput: s }),
      wmax: textField(box, { id: 'pr-exact-wmax', label: 'Ω max', placeholder: 'FRC window', size: 7, onInput: s }),
    }),
    build(state) {
      const { exc, params } = state;
      const r = last()?.r;
      const ws = r ? r.branches.flatMap((b) => Array.from(b.bigOmega)) : [0.3, 0.4];
      const H = intField(overlay.h, 'pr.exactH', 7);
      const w0 = numField(fields.wmin, 'pr.exactWmin', { positive: true }) ?? Math.min(...ws);
      const w1 = numField(fields.wmax, 'pr.exactWmax', { positive: true }) ?? Math.max(...ws);
      if (!(w1 > w0)) {
        fields.wmax.setError('pr.exactWmax: must be above Ω min');
        throw Object.assign(new Error('pr.exactWmax: must be above Ω min'), { local: true });
      }
      const options = { mode: exc.mode, lambda: exc.lambda, xi: exc.xi, omega: [w0, w1], harmonics: H, load: load.value, multipliers: false };
      // the states at the excitation Ω, for Fig. 6e–f
      if (exc.omega >= w0 && exc.omega <= w1) options.framesAt = exc.omega;
      return { options, key: JSON.stringify([params, options]), meta: { load: load.value } };
    },
    markError(m) {
      if (!/^options\.(omega|framesAt)/.test(m)) return false;
      fields.wmin.setError(m);
      return true;
    },
    onChange: () => redraw(),
    describe(v) {
      const r = v.result;
      const o = v.options;
      const sp = r.specialPoints;
      const kinds = ['LP', 'PD', 'NS', 'BP'].map((k) => [k, sp.filter((s) => s.kind === k)]).filter(([, l]) => l.length);
      const c = r.comparison;
      const cv = r.convergence;
      const parts = [
        `Exact (harmonic balance, H = ${r.harmonics}, ${LOAD_TEXT[o.load] ?? o.load} (the sweep's load selector), Ω ∈ [${fmt(o.omega[0], 4)}, ${fmt(o.omega[1], 4)}]${v.fresh ? '' : ', for the previous inputs'}): ` +
          `${r.branches.map((b) => `${b.kind === 'periodic' ? 'Ω-periodic' : 'Ω/2'} branch ${b.bigOmega.length} points`).join(', ')}` +
          (kinds.length ? `; ${kinds.map(([k, l]) => `${k} at Ω = ${l.map((s) => s.bigOmega).sort((a, b) => a - b).map((w) => fmt(w, 4)).join(', ')}`).join('; ')}.` : '; no special point.'),
      ];
      if (c) {
        // in engineering units the Ω values also as cable speeds; the largest difference with its place
        const st = ctx.state?.();
        const kmh = engineering() && st ? (w) => kmhFromOmega(w, st.exc.lper, st.modal.tc) : null;
        const big = largestDifference(c);
        const where = big ? ` at Ω = ${fmt(big.bigOmega, 5)}${kmh ? ` (${fmt(kmh(big.bigOmega), 4)} km/h)` : ''}` : '';
        const largest = `largest difference ${pct(c.maxAbsDifference)}${where}`;
        parts.push(c.exceeds.length
          ? `Asymptotic (eq. 33, full basis) against the exact stable branch: ${largest}; off by more than ${pct(c.tolerance)} (or no stable counterpart) on Ω ∈ ${rangesText(c.exceeds, 4, kmh)}.`
          : `Asymptotic (eq. 33, full basis) against the exact stable branch: within ${pct(c.tolerance)} everywhere (${largest}).`);
      }
      if (cv) {
        parts.push(cv.relativeChange === null || cv.relativeChange === undefined
          ? `Truncation check H = ${cv.harmonics} → ${cv.checkHarmonics}: Newton did not converge.`
          : `Truncation check H = ${cv.harmonics} → ${cv.checkHarmonics} at a = ${fmt(cv.amplitude, 4)}: relative change ${fmt(cv.relativeChange, 2)} (largest top-harmonic share ${fmt(cv.topShareMax, 2)}).`);
      }
      if (r.notes.length) parts.push(`Notes: ${r.notes.join('; ')}.`);
      return parts.join(' ');
    },
  });
  ctx.url.add('pr.exactWmin', numberInput(fields.wmin.input, { def: '', allowEmpty: true }));
  ctx.url.add('pr.exactWmax', numberInput(fields.wmax.input, { def: '', allowEmpty: true }));
  // the load selector is the sweep's: a change recomputes the overlay
  load.addEventListener('change', () => overlay.enabled && ctx.schedule());

  const yOf = (key) => (key === 'a' ? (b) => b.amplitude : (b) => (b.outputs ? b.outputs[key] : null));

  return {
    overlay,
    element: overlay.element,

    /** Traces and export curves for figure `key` ('a' or an output), on axes xa / ya. */
    traces(key, xa, ya, showlegend) {
      const v = overlay.visible();
      if (!v) return { tr: [], under: [], curves: [] };
      const r = v.result;
      const y = yOf(key);
      const name = `exact, H = ${r.harmonics}${v.meta.load === 'mode' ? ' (load on mode m only)' : ''}${v.fresh ? '' : ' (previous inputs)'}`;
      const tr = [];
      // drawn under the asymptotic curve it marks
      const under = key === 'a' ? comparisonMarks(r.comparison, { showlegend }).map((t) => ({ ...t, xaxis: xa, yaxis: ya })) : [];
      tr.push(...exactTraces(r, { x: (b) => b.bigOmega, y, name, color: EXACT_COLOR, xa, ya, showlegend }));
      tr.push(...exactSpecialTraces(r, { x: (b, i) => b.bigOmega[i], y: (b, i) => y(b)?.[i], xa, ya, showlegend }));
      const curves = exactCurves(r, key, (b) => ({ bigOmega: b.bigOmega, lambda: b.lambda, [key]: y(b), ...(key === 'a' ? { maxAngle: b.maxAngle, topShare: b.topShare } : {}) }),
        (sp) => ({ [key]: sp.map((s) => y(r.branches[s.branch])?.[s.index] ?? null) }));
      if (key === 'a' && r.comparison) {
        const c = r.comparison;
        curves.push({ name: 'exact comparison (stable exact points)', columns: { bigOmega: c.bigOmega, exact: c.exact, asymptotic: c.asymptotic, relativeDifference: c.relativeDifference } });
        curves.push({ name: 'exact comparison: Omega ranges beyond the tolerance', columns: { omegaFrom: c.exceeds.map((e) => e[0]), omegaTo: c.exceeds.map((e) => e[1]) } });
      }
      return { tr, under, curves };
    },

    /** Shaded Ω bands of the comparison on the subplot xref / yref. */
    shapes(xref, yref, legend = false) {
      const v = overlay.visible();
      return v ? comparisonBands(v.result.comparison, { xref, yref, legend }) : [];
    },

    note(outputs = false) {
      const v = overlay.visible();
      if (!v) return '';
      const rollers = outputs && v.meta.load === 'rollers' ? ' Under the load at the rollers the exact displacements include the forced response of modes 2 and 3 (README); the load “on mode m only” forces mode m as the theory does.' : '';
      return `Purple: exact periodic responses (harmonic balance, H = ${v.result.harmonics}), solid stable, dashed unstable, special points labelled; orange: where the asymptotic curve is off the exact stable branch by more than ${pct(v.result.comparison?.tolerance ?? 0.05)}.` +
        rollers + (v.fresh ? '' : ' The exact curves are for the previous inputs (see the overlay status).');
    },

    /** Stable exact states at the excitation Ω (for the Fig. 6e–f cards), current inputs only. */
    states(omega) {
      const v = overlay.visible();
      if (!v || !v.fresh || v.options.framesAt !== omega) return [];
      return v.result.states.filter((s) => s.stable === true).map((s) => ({ ...s, load: v.meta.load, harmonics: v.result.harmonics }));
    },

    exportInfo: () => overlay.exportInfo(),
  };
}
