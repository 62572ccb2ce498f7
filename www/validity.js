// Validity warnings: a result outside the model's assumptions is drawn with a visible warning
// on its figure and in its view's summary, not as if it were valid.
//
// The asymptotic results (primary resonance eq. 33, the 2:1 modulation equations) rest on
//  - small rotations: the equations of motion are expanded to third order about the reference
//    configuration (eq. 7); the first neglected terms of sin / cos are θ²/20 and θ²/30 of the
//    kept cubic ones, so beyond ROTATION_BOUND = 1 rad they exceed 5 % of them, and a balancer
//    turned by a radian is far from the geometry the model describes;
//  - the multiple-scales ordering: modal amplitudes a = O(ε) ≪ 1 (AMPLITUDE_BOUND = 1 in units
//    of L_hb) and the load a perturbation of the prestressed cable (load per roller below
//    LOAD_BOUND = 10 times the cable tension N0; the paper's own λ = 2.5 of Fig. 8 is about 35 N0
//    on the case study and is flagged).
// Each check is one function of the same input; validityWarnings() runs them all, so further
// checks (the lift-off of a roller, issue 13) are added by appending to CHECKS.

/** Largest balancer rotation [rad] the results are drawn without a warning. */
export const ROTATION_BOUND = 1;
/** Largest load per roller, in units of the cable tension N0, taken as a perturbation. */
export const LOAD_BOUND = 10;
/** Largest modal amplitude (units of L_hb) the asymptotic ordering is taken to hold for. */
export const AMPLITUDE_BOUND = 1;

/** Largest |ψ| over the rotation DOFs (θA, θB, θC) of a mode (1-based), per unit amplitude. */
export function rotationPerAmplitude(modal, mode) {
  const psi = modal.shapes[mode - 1];
  let r = 0;
  modal.dofs.forEach((d, k) => {
    if (/^θ|^theta/.test(d)) r = Math.max(r, Math.abs(psi[k]));
  });
  return r;
}

/**
 * The largest stable amplitudes of a result, per mode: [{ mode, a, at }] where `at` says where
 * (Ω or λ). `input.kind` is 'primary' (result of primaryResonance) or 'internal' (result of
 * internalResonance).
 */
function peaks(input) {
  const { kind, result: r } = input;
  const out = [];
  if (kind === 'primary') {
    let best = { a: 0, at: null };
    for (const b of r.branches) for (let j = 0; j < b.a.length; j++) if (b.stable[j] && b.a[j] > best.a) best = { a: b.a[j], at: `Ω = ${fmtShort(b.bigOmega[j])}` };
    out.push({ mode: r.mode ?? input.mode, ...best });
  } else if (kind === 'internal') {
    for (const [key, mode] of [['am', r.m], ['an', r.n]]) {
      let best = { a: 0, at: null };
      for (const b of r.branches) for (let j = 0; j < b[key].length; j++) if (b.stable[j] && b[key][j] > best.a) best = { a: b[key][j], at: `${r.parameter === 'lambda' ? 'λ' : 'σ1'} = ${fmtShort(b.param[j])}` };
      out.push({ mode, ...best });
    }
  }
  return out;
}

const fmtShort = (v) => (Math.abs(v) >= 1e-3 && Math.abs(v) < 1e5 ? String(Number(v.toPrecision(4))) : v.toExponential(2));

/** Rotations beyond ROTATION_BOUND on a stable branch. */
function rotationCheck(input) {
  const { modal } = input.state;
  const ps = peaks(input);
  const rot = ps.reduce((s, p) => s + p.a * rotationPerAmplitude(modal, p.mode), 0);
  if (!(rot > ROTATION_BOUND)) return [];
  const where = ps.filter((p) => p.at).map((p) => `a${ps.length > 1 ? `(mode ${p.mode})` : ''} = ${fmtShort(p.a)} at ${p.at}`).join(', ');
  return [{ level: rot > 10 * ROTATION_BOUND ? 'error' : 'warning', scope: 'asymptotic', short: `rotations up to ${fmtShort(rot)} rad (bound ${ROTATION_BOUND} rad)`, text: `Rotations up to ${fmtShort(rot)} rad on a stable branch (${where}): beyond the small-rotation bound of ${ROTATION_BOUND} rad of the third-order model; the curves are drawn as computed but are outside the model's assumptions.` }];
}

/** Modal amplitudes that are not small (the multiple-scales ordering a = O(ε)). */
function orderingCheck(input) {
  const ps = peaks(input).filter((p) => p.a > AMPLITUDE_BOUND);
  if (!ps.length) return [];
  return [{ level: 'warning', scope: 'asymptotic', short: `modal amplitude ${fmtShort(Math.max(...ps.map((p) => p.a)))} (bound ${AMPLITUDE_BOUND})`, text: `Modal amplitude ${ps.map((p) => `${fmtShort(p.a)} (mode ${p.mode})`).join(', ')} > ${AMPLITUDE_BOUND}: far above the asymptotic ordering a ≪ 1 of the multiple-scales solution.` }];
}

/** A load per roller above the cable tension: not a perturbation of the prestressed cable. */
function loadCheck(input) {
  const { params, modal } = input.state;
  const lambda = input.lambda;
  if (!(lambda > 0)) return [];
  const F = lambda * modal.forceScale;
  if (!(F > LOAD_BOUND * params.cableTension)) return [];
  return [{ level: 'warning', scope: 'asymptotic', short: `load per roller ${fmtShort(F / params.cableTension)} N0 (bound ${LOAD_BOUND} N0)`, text: `Load per roller F = λ fc = ${fmtShort(F / 1e3)} kN is ${fmtShort(F / params.cableTension)} times the cable tension N0 = ${fmtShort(params.cableTension / 1e3)} kN (λ = ${fmtShort(lambda)}; bound ${LOAD_BOUND} N0): far above the asymptotic ordering of the load.` }];
}

/**
 * A roller whose contact force reaches zero on a stable branch (issue 13, the library's
 * `rollerLoads` of the result): the rope lifts off, which the model's bilateral contact springs
 * cannot represent.
 */
function liftOffCheck(input) {
  const s = input.result && input.result.rollerLoads;
  if (!s || !s.invalidStablePoints) return [];
  const f = s.firstLiftOff;
  const at = f ? `${s.parameter === 'lambda' ? 'λ' : 'Ω'} = ${fmtShort(f.param)}, P${f.roller}` : '';
  const m = s.minMarginStable;
  const where = `${at ? `, first at ${at}` : ''}${m ? `; smallest margin min N/N_static = ${fmtShort(m.value)} at P${m.roller}` : ''}`;
  // under unilateral contact the model follows the rope off the roller: only the asymptotic
  // (bilateral, smooth) curve is outside its validity there, not the exact response
  if (input.state?.params?.contact === 'unilateral') {
    return [{
      level: 'warning',
      scope: 'asymptotic',
      short: `the rope lifts off a roller on the asymptotic (bilateral) curve${at ? ` (first at ${at})` : ''}`,
      text: `On the asymptotic curve (a bilateral, smooth theory) a roller's contact force reaches zero on ${s.invalidStablePoints} stable point(s)${where}: the asymptotic curve is outside its validity there (orange ×). The exact response under the selected unilateral contact (Compute exact) follows the rope off the roller and back.`,
    }];
  }
  return [{
    level: 'warning',
    short: `the rope lifts off a roller${at ? ` (first at ${at})` : ''}`,
    text: `A roller's contact force reaches zero on ${s.invalidStablePoints} stable point(s)${where}: the rope lifts off there, outside the model (bilateral contact springs; orange ×, Roller loads view).`,
  }];
}

/** The checks, in order; append one to add a warning. */
export const CHECKS = [rotationCheck, orderingCheck, loadCheck, liftOffCheck];

/** One line for a view's summary: "outside the model's validity: rotations up to …; …". */
export function validitySummary(list) {
  return list.length ? `${asymptoticOnly(list) ? 'asymptotic curve ' : ''}outside the model's validity: ${list.map((w) => w.short ?? w.text).join('; ')} (details on the figure).` : '';
}

/**
 * True when every warning concerns the asymptotic theory alone (scope 'asymptotic': the
 * third-order expansion, the multiple-scales ordering, lift-off under the unilateral law whose
 * exact response follows the rope) and the list says so under the unilateral law: the banner
 * then names the asymptotic curve instead of reading as if about the exact response.
 */
export function asymptoticOnly(list) {
  return list.length > 0 && list.some((w) => w.short && /asymptotic \(bilateral\) curve/.test(w.short)) && list.every((w) => w.scope === 'asymptotic');
}

/**
 * Warnings of a result: a list of { level: 'warning' | 'error', text, short }.
 * `input` = { kind: 'primary' | 'internal', result, state: { params, modal, exc }, lambda }.
 */
export function validityWarnings(input) {
  const out = [];
  for (const check of CHECKS) {
    try {
      out.push(...check(input));
    } catch (e) {
      out.push({ level: 'warning', text: `validity check failed: ${e && e.message ? e.message : e}` });
    }
  }
  return out;
}
