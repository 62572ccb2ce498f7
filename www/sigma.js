// The detuning window of the primary-resonance FRC when σ min / σ max are left empty. The
// library's default is a fixed ±0.06 (absolute, nondimensional) and it refuses a window outside
// [−ω, ω]: a heavy roller (`80 t`) or a soft battery lowers ω_m below 0.06 and the default
// becomes invalid. The page's default follows the frequency instead: ±0.06 · ω_m / ω_m,case,
// the library's window at the case study's own ω_m (so the case study keeps ±0.06 exactly) and
// the same relative width |σ|/ω for any other parameters.

/** The library's default half-width (PrimaryOptions / FoldLociOptions `sigma`). */
export const LIBRARY_SIGMA = 0.06;

/**
 * [σ_min, σ_max] for a mode of natural frequency `omega` whose case-study frequency is
 * `omegaCase` (nondimensional). Without a case-study value (another DOF count), the library's
 * width at ω_m = 0.36 (the case study's ω1) is used.
 */
export function defaultSigma(omega, omegaCase) {
  const ref = omegaCase > 0 ? omegaCase : 0.36;
  const s = (LIBRARY_SIGMA * omega) / ref;
  return [-s, s];
}
