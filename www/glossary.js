// Plain words for the page's symbols (issue 25): a short help text per term, shown as the
// hover title of the fields that use them and, for touch screens, in a "Terms" list that opens
// on tap below the Excitation group. One list, so the two say the same.
import { el } from './util.js';

/** [term, plain-words help]. */
export const TERMS = [
  ['λ', 'Load factor: the force amplitude per roller F divided by the model\'s force unit fc = EI/L² of the hoisting beam (λ = F/fc). The paper\'s λ = 8.27e−3 is about 52 kN per roller on the default case; the worked case\'s 1 kN is λ = 1.6e−4.'],
  ['ξ', 'Damping scale: every dashpot multiplied by ξ (1: the parameters\' damping; the paper\'s Fig. 7 varies it).'],
  ['Ω', 'Excitation frequency in the model\'s time unit tc: Ω = 2π Vc tc / Lper for a cable speed Vc and an interwire distance Lper (f = Vc / Lper in Hz).'],
  ['a', 'Amplitude of the excited mode\'s coordinate (mass-normalized mode shape): the response is about a ψ cos(Ωt − φ).'],
  ['Γ', 'Nonlinearity coefficient of a mode: the frequency of a free oscillation of amplitude a is ω + Γ a² (Γ < 0 softening: the resonance leans to lower Ω).'],
  ['σ', 'Detuning: how far the excitation is from the natural frequency, Ω = ω + σ (for 2:1 resonance also σ2 = ω_n − 2ω_m between two modes).'],
  ['saturation', 'In a 2:1 internal resonance, the directly excited mode stops growing beyond a load and the extra energy goes into the other mode.'],
  ['margin', 'Lift-off margin: the smallest contact force over a period divided by the static roller load (1: the dynamics add nothing; 0: the rope just lifts off a roller; below 0 the bilateral springs would pull).'],
  ['load ratio', 'The largest contact force over a period divided by the allowable roller load (above 1: the roller is overloaded).'],
  ['outside the model', 'A response in which some roller\'s contact force reaches zero: a real rope would lift off there, which the bilateral springs of the paper cannot describe (orange × on the figures). Numbers beyond it are the linear springs\' answer, not a real battery\'s.'],
];

/** The help text of a term (null if none). */
export function help(term) {
  const t = TERMS.find(([k]) => k === term);
  return t ? t[1] : null;
}

/** The "Terms" list (a <details>, tap to open) after `anchor`. */
export function glossaryBox() {
  return el('details', { class: 'glossary', id: 'glossary' }, [
    el('summary', { text: 'Terms (λ, ξ, Ω, a, Γ, σ, saturation, margin, load ratio, outside the model)' }),
    el('dl', {}, TERMS.flatMap(([k, v]) => [el('dt', { text: k }), el('dd', { text: v })])),
  ]);
}
