// Roller loads on the page: the contact law N_i = N_i,static + K_i f_c Δ_i (src/loads/contact.rs)
// applied to the time-sweep points' deflection ranges, and the markers that flag responses
// outside the model (a roller's force reaches zero: the rope lifts off, which the bilateral
// contact springs cannot represent).
import { fmt } from './util.js';

export const LIFTOFF_COLOR = '#e67e22';
/** The same orange dark enough for text on white (5.2:1, WCAG AA; the marker orange is 2.8:1). */
export const LIFTOFF_TEXT = '#a54b00';

/** Min / max force per roller and the smallest margin of a sweep point, from the library's
 * static loads and stiffnesses (`rollerLoads.staticLoads`, `.stiffness` of any result). */
export function sweepPointLoads(law, p) {
  if (!p.contactMin || !p.contactMax) return null;
  const min = p.contactMin.map((d, i) => law.staticLoads[i] + law.stiffness[i] * d);
  const max = p.contactMax.map((d, i) => law.staticLoads[i] + law.stiffness[i] * d);
  const margins = min.map((v, i) => v / law.staticLoads[i]);
  let crit = 0;
  margins.forEach((m, i) => { if (m < margins[crit]) crit = i; });
  const ratio = Math.max(...max) / law.allowableLoad;
  return { min, max, margin: margins[crit], criticalRoller: crit + 1, loadRatio: ratio, valid: margins[crit] > 0 };
}

/** A marker trace at the points of (x, y) that are outside the model (valid[i] false). */
export function liftOffTrace(x, y, valid, { xa = 'x', ya = 'y', showlegend = true, name = 'rope lifts off a roller: outside the model' } = {}) {
  const xs = [];
  const ys = [];
  for (let i = 0; i < x.length; i++) {
    if (valid[i] === false && y[i] !== null && y[i] !== undefined) {
      xs.push(x[i]);
      ys.push(y[i]);
    }
  }
  if (!xs.length) return null;
  return {
    type: 'scatter', mode: 'markers', name, legendgroup: 'liftoff', showlegend, x: xs, y: ys, xaxis: xa, yaxis: ya,
    marker: { symbol: 'x-thin-open', size: 6, color: LIFTOFF_COLOR, line: { width: 1.2, color: LIFTOFF_COLOR } },
    hovertemplate: 'lift-off (outside the model)<br>%{x:.5g}, %{y:.4g}<extra></extra>',
  };
}

/** One sentence on a library roller-load summary (`rollerLoads` of a result). */
export function summaryText(s, { what, kmh, param = 'Ω' }) {
  if (!s) return '';
  const at = (v) => (s.parameter === 'lambda' ? `λ = ${fmt(v, 4)}` : `${param} = ${fmt(v, 5)}${kmh ? ` (${fmt(kmh(v), 4)} km/h)` : ''}`);
  const parts = [];
  if (s.minMargin) parts.push(`smallest lift-off margin ${fmt(s.minMargin.value, 3)} (P${s.minMargin.roller}, ${at(s.minMargin.param)}${s.minMargin.stable === false ? ', unstable' : ''})`);
  parts.push(s.firstLiftOff ? `the rope first lifts off P${s.firstLiftOff.roller} at ${at(s.firstLiftOff.param)}` : 'no lift-off');
  parts.push(s.firstOverload ? `P${s.firstOverload.roller} first exceeds the allowable load at ${at(s.firstOverload.param)}` : 'no overload');
  if (s.invalidPoints) parts.push(`${s.invalidPoints} points outside the model (${s.invalidStablePoints} of them stable)`);
  return `${what}: ${parts.join('; ')}.`;
}
