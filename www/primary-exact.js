// The exact overlay of the primary-resonance view: periodicResponse over the FRC's Ω window
// at the excitation's mode, λ and ξ, with H and the sweep's load selector ("rollers" / "mode");
// its traces on the FRC (modal amplitude of mode m at Ω) and on the P8/A2/B1/C figure (peak
// e2 displacements, nondimensional as the asymptotic outputs), the special points, the Ω
// ranges where eq. (33) is off the exact stable branch by more than the tolerance, and the
// stable states at the excitation Ω (framesAt) for the Fig. 6e–f cards. Under
// `params.contact = "unilateral"` (issues 23, 26) the exact curve is the clipped law's response:
// its grazing points labelled with their roller ("lift-off P7"), a branch that ends because the
// battery loses the rope annotated at its end, and on request the bilateral (paper) response
// beside it (a second run in a parallel worker).
import { fmt } from './util.js';
import { textField, checkbox } from './controls.js';
import { numberInput, checkboxInput } from './url-state.js';
import { ExactOverlay, exactTraces, exactSpecialTraces, exactCurves, comparisonBands, comparisonMarks, rangesText, largestDifference, intField, numField, specialLabel, LOST_ROPE, EXACT_COLOR } from './exact.js';
import { engineering, kmhFromOmega } from './units.js';

const LOAD_TEXT = { rollers: 'load at the rollers', mode: 'load on mode m only' };
const pct = (v) => `${fmt(100 * v, 3)} %`;
/** Colour of the bilateral (paper) exact curve drawn beside the unilateral one. */
export const BILATERAL_COLOR = '#5d6d7e';

/** The branch-end annotations of the notes "… at Omega = w, lambda = l with …: the battery loses
 * the rope here …": { note, branch, index, bigOmega, rollers } at the last point of the branch
 * that ends there. */
export function lostRope(result) {
  const out = [];
  for (const note of result.notes) {
    if (!LOST_ROPE.test(note)) continue;
    const w = Number(/at Omega = ([-+0-9.eE]+)/.exec(note)?.[1]);
    let best = null;
    result.branches.forEach((b, bi) => {
      const n = b.bigOmega.length;
      if (!n || b.stop === 'rangeEnd' || b.stop === 'cancelled') return;
      const d = Number.isFinite(w) ? Math.abs(b.bigOmega[n - 1] - w) : 0;
      if (!best || d < best.d) best = { d, branch: bi, index: n - 1 };
    });
    if (!best) continue;
    const rollers = /with (roller .*?): the battery loses the rope/.exec(note)?.[1] ?? '';
    out.push({ note, branch: best.branch, index: best.index, bigOmega: result.branches[best.branch].bigOmega[best.index], rollers });
  }
  return out;
}

/** `last()`: the view's last asymptotic result ({ r, state, opts }); `load`: the sweep's load
 * select; `redraw()`: redraws the figures and the configuration cards. */
export function createPrimaryExact(ctx, { last, load, redraw }) {
  let fields;
  let bilateral;
  const overlay = new ExactOverlay(ctx, {
    prefix: 'pr',
    title: 'Exact periodic responses (harmonic balance, in a Web Worker)',
    // the unilateral response and its bilateral comparison run at once
    parallel: 2,
    fields: (box, s) => {
      fields = {
        wmin: textField(box, { id: 'pr-exact-wmin', label: 'Ω min', placeholder: 'FRC window', size: 7, onInput: s }),
        wmax: textField(box, { id: 'pr-exact-wmax', label: 'Ω max', placeholder: 'FRC window', size: 7, onInput: s }),
      };
      bilateral = checkbox(box, { id: 'pr-exact-bilateral', label: 'also bilateral (paper), under unilateral contact', onChange: s });
      return fields;
    },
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
      const contact = params.contact ?? 'bilateral';
      const meta = { load: load.value, contact };
      if (contact === 'unilateral' && bilateral.box.checked) {
        // the bilateral (paper) response as the comparison: a second run in its own worker
        const both = [params, { ...params, contact: 'bilateral' }];
        const { framesAt, ...rest } = options;
        return { options: [options, { ...rest, convergence: false }], params: both, key: JSON.stringify([both, options]), meta: { ...meta, parts: [meta, { ...meta, contact: 'bilateral' }] } };
      }
      return { options, key: JSON.stringify([params, options]), meta };
    },
    markError(m) {
      if (!/^options\.(omega|framesAt)/.test(m)) return false;
      fields.wmin.setError(m);
      return true;
    },
    onChange: () => redraw(),
    describe(v0) {
      const v = main(v0);
      const r = v.result;
      const o = v.options;
      const sp = r.specialPoints;
      const kinds = ['LP', 'PD', 'NS', 'BP'].map((k) => [k, sp.filter((s) => s.kind === k)]).filter(([, l]) => l.length);
      const grazing = sp.filter((s) => s.roller).sort((a, b) => a.bigOmega - b.bigOmega);
      const c = r.comparison;
      const cv = r.convergence;
      const parts = [
        `Exact (harmonic balance, H = ${r.harmonics}, ${LOAD_TEXT[o.load] ?? o.load} (the sweep's load selector), Ω ∈ [${fmt(o.omega[0], 4)}, ${fmt(o.omega[1], 4)}]${v.fresh ? '' : ', for the previous inputs'}): ` +
          `${r.branches.map((b) => `${b.kind === 'periodic' ? 'Ω-periodic' : 'Ω/2'} branch ${b.bigOmega.length} points`).join(', ')}` +
          (kinds.length ? `; ${kinds.map(([k, l]) => `${k} at Ω = ${l.map((s) => s.bigOmega).sort((a, b) => a - b).map((w) => fmt(w, 4)).join(', ')}`).join('; ')}.` : '; no special point.'),
      ];
      if (v.meta.contact === 'unilateral') {
        parts.push(`Unilateral contact (the rope can leave a roller): ${grazing.length ? grazing.map((s) => `${specialLabel(s)} at Ω = ${fmt(s.bigOmega, 5)}`).join(', ') : 'no roller lifts off on this window'}.`);
        for (const l of lostRope(r)) parts.push(`The battery loses the rope here: Ω = ${fmt(l.bigOmega, 5)}, ${l.rollers}.`);
        if (v.bilateral) parts.push(`Grey: the bilateral (paper) exact response, ${v.bilateral.branches.map((b) => `${b.bigOmega.length} points`).join(', ')}.`);
      }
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
  ctx.url.add('pr.exactBilateral', checkboxInput(bilateral.box, false));
  // the load selector is the sweep's: a change recomputes the overlay
  load.addEventListener('change', () => overlay.enabled && ctx.schedule());

  const yOf = (key) => (key === 'a' ? (b) => b.amplitude : (b) => (b.outputs ? b.outputs[key] : null));

  /** The visible result with a list of runs unpacked: `result` the response under the
   * selected law, `bilateral` the comparison run (or null); `meta` of the first run. */
  function main(v) {
    if (!v || !Array.isArray(v.result)) return v && { ...v, bilateral: null };
    return { ...v, result: v.result[0], bilateral: v.result[1] ?? null, options: v.options[0], meta: v.meta.parts?.[0] ?? v.meta };
  }
  const visible = () => main(overlay.visible());

  return {
    overlay,
    element: overlay.element,
    visible,

    /** Traces and export curves for figure `key` ('a' or an output), on axes xa / ya;
     * `annotations`: the "loses the rope" marks at the branch ends. */
    traces(key, xa, ya, showlegend) {
      const v = visible();
      if (!v) return { tr: [], under: [], curves: [], annotations: [] };
      const r = v.result;
      const y = yOf(key);
      const uni = v.meta.contact === 'unilateral';
      const name = `exact${uni ? ' unilateral' : ''}, H = ${r.harmonics}${v.meta.load === 'mode' ? ' (load on mode m only)' : ''}${v.fresh ? '' : ' (previous inputs)'}`;
      const tr = [];
      if (v.bilateral) {
        // the paper's law under the same inputs: grey, thinner, under the unilateral curve
        tr.push(...exactTraces(v.bilateral, { x: (b) => b.bigOmega, y, name: `exact bilateral (paper), H = ${v.bilateral.harmonics}`, color: BILATERAL_COLOR, width: 1.4, legendgroup: 'exact-bilateral', xa, ya, showlegend }));
      }
      // drawn under the asymptotic curve it marks
      const under = key === 'a' ? comparisonMarks(r.comparison, { showlegend }).map((t) => ({ ...t, xaxis: xa, yaxis: ya })) : [];
      tr.push(...exactTraces(r, { x: (b) => b.bigOmega, y, name, color: EXACT_COLOR, xa, ya, showlegend }));
      tr.push(...exactSpecialTraces(r, { x: (b, i) => b.bigOmega[i], y: (b, i) => y(b)?.[i], xa, ya, showlegend }));
      const annotations = [];
      for (const l of uni ? lostRope(r) : []) {
        const yv = y(r.branches[l.branch])?.[l.index];
        if (!Number.isFinite(yv)) continue;
        annotations.push({ xref: xa, yref: ya, x: l.bigOmega, y: yv, text: 'the battery loses the rope here', hovertext: l.rollers, showarrow: true, arrowhead: 2, arrowcolor: '#c0392b', ax: 0, ay: -34, font: { size: 10, color: '#c0392b' }, bgcolor: 'rgba(255,255,255,0.85)' });
      }
      const curves = exactCurves(r, key, (b) => ({ bigOmega: b.bigOmega, lambda: b.lambda, [key]: y(b), ...(key === 'a' ? { maxAngle: b.maxAngle, topShare: b.topShare } : {}) }),
        (sp) => ({ [key]: sp.map((s) => y(r.branches[s.branch])?.[s.index] ?? null), roller: sp.map((s) => s.roller ?? null) }));
      if (v.bilateral) curves.push(...exactCurves(v.bilateral, `${key} bilateral (paper)`, (b) => ({ bigOmega: b.bigOmega, [key]: y(b) })));
      if (key === 'a' && r.comparison) {
        const c = r.comparison;
        curves.push({ name: 'exact comparison (stable exact points)', columns: { bigOmega: c.bigOmega, exact: c.exact, asymptotic: c.asymptotic, relativeDifference: c.relativeDifference } });
        curves.push({ name: 'exact comparison: Omega ranges beyond the tolerance', columns: { omegaFrom: c.exceeds.map((e) => e[0]), omegaTo: c.exceeds.map((e) => e[1]) } });
      }
      return { tr, under, curves, annotations };
    },

    /** Shaded Ω bands of the comparison on the subplot xref / yref. */
    shapes(xref, yref, legend = false) {
      const v = visible();
      return v ? comparisonBands(v.result.comparison, { xref, yref, legend }) : [];
    },

    note(outputs = false) {
      const v = visible();
      if (!v) return '';
      const rollers = outputs && v.meta.load === 'rollers' ? ' Under the load at the rollers the exact displacements include the forced response of modes 2 and 3 (README); the load “on mode m only” forces mode m as the theory does.' : '';
      return `Purple: exact periodic responses (harmonic balance, H = ${v.result.harmonics}), solid stable, dashed unstable, special points labelled; orange: where the asymptotic curve is off the exact stable branch by more than ${pct(v.result.comparison?.tolerance ?? 0.05)}.` +
        rollers + (v.meta.contact === 'unilateral' ? ` Unilateral contact: the purple curve is the exact response with the rope free to leave the rollers (lift-off / landing points labelled with their roller; no “outside the model” marks on it, it is the model there)${v.bilateral ? '; grey: the bilateral (paper) exact response' : ''}.` : '') +
        (v.fresh ? '' : ' The exact curves are for the previous inputs (see the overlay status).');
    },

    /** Stable exact states at the excitation Ω (for the Fig. 6e–f cards), current inputs only. */
    states(omega) {
      const v = visible();
      if (!v || !v.fresh || v.options.framesAt !== omega) return [];
      return v.result.states.filter((s) => s.stable === true).map((s) => ({ ...s, load: v.meta.load, harmonics: v.result.harmonics }));
    },

    exportInfo: () => overlay.exportInfo(),
  };
}
