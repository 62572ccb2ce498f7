// The fuzz suite's table: one entry per export of the wasm package, with its arguments, its
// option keys and a generator of typical values for each (mutations are applied on top, see
// gen.mjs), and checks of an OK result beyond "finite". A new export is fuzzed by adding one
// entry here (e.g. periodicResponse: args ['params', 'options', 'onProgress'], its options).

const mode = (r) => (r.chance(0.8) ? r.int(1, 4) : r.int(1, 30));
const basis = (r) => r.pick(['full', 'oneMode']);
const window = (r) => { const a = r.real(-0.1, 0.05); return [a, a + r.log(1e-4, 0.15)]; };
const ascending = (a) => a.every((x, i) => i === 0 || a[i - 1] <= x);

export const EXPORTS = [
  { name: 'defaultParams', args: [] },
  { name: 'version', args: [] },
  { name: 'internalResonancePresets', args: [] },
  { name: 'caseStudies', args: [] },
  {
    name: 'modal',
    args: ['params'],
    check: (r) => (ascending(r.omega) && r.omega[0] > 0 ? null : 'omega not positive ascending'),
  },
  {
    name: 'nonlinearity',
    args: ['params', 'options'],
    options: { modes: (r) => Array.from({ length: r.int(1, 5) }, () => mode(r)) },
  },
  {
    name: 'backbone',
    args: ['params', 'options'],
    required: ['mode'],
    options: { mode, basis, aMax: (r) => r.log(1e-3, 3), n: (r) => r.int(2, 400), shapeSigma: (r) => r.real(-0.1, 0.1) },
    check: (r) => (ascending(Array.from(r.a)) ? null : 'a not ascending'),
  },
  {
    name: 'primaryResonance',
    args: ['params', 'options'],
    options: {
      mode, basis, lambda: (r) => r.log(1e-6, 1), xi: (r) => (r.chance(0.2) ? 0 : r.log(1e-3, 10)), sigma: window,
      n: (r) => r.int(8, 600), outputs: (r) => r.chance(0.5),
    },
  },
  {
    name: 'foldLoci',
    args: ['params', 'options'],
    options: { mode, basis, xi: (r) => Array.from({ length: r.int(1, 6) }, () => (r.chance(0.2) ? 0 : r.log(1e-3, 5))), sigma: window, n: (r) => r.int(8, 600) },
  },
  {
    name: 'paperClaims',
    args: ['params', 'options'],
    // exact (a harmonic-balance FRC) is seconds: rarely
    options: { exact: (r) => r.chance(0.05) },
    check: (r) => (Array.isArray(r.claims) && r.claims.every((c) => typeof c.holds === 'boolean' && (c.margin >= 0) === c.holds) ? null : 'holds disagrees with margin'),
  },
  {
    name: 'modalForces',
    args: ['params', 'options'],
    options: { modes: (r) => Array.from({ length: r.int(1, 8) }, () => mode(r)), tolerance: (r) => (r.chance(0.2) ? 0 : r.log(1e-5, 0.1)) },
    check: (r) => (r.modes.every((m) => m.range[0] <= m.modulus * (1 + 1e-12) && m.modulus <= m.range[1] * (1 + 1e-12) && m.range[1] <= m.aligned * (1 + 1e-12)) ? null : 'modulus outside its range'),
  },
  {
    name: 'internalResonance',
    args: ['params', 'options'],
    options: {
      m: (r) => (r.chance(0.9) ? 1 : r.int(1, 6)), n: (r) => (r.chance(0.9) ? 3 : r.int(2, 8)), excited: (r) => r.pick(['m', 'n']),
      sigma2: (r) => (r.chance(0.3) ? null : r.real(-0.05, 0.05)), xi: (r) => r.log(0.1, 10), lambda: (r) => r.log(1e-4, 3),
      sigma1: (r) => r.real(-0.05, 0.05), lambdaRange: (r) => { const a = r.log(1e-6, 0.1); return [a, a * r.log(2, 1e4)]; },
      sigma1Range: (r) => { const a = r.real(-0.1, 0.05); return [a, a + r.log(1e-3, 0.15)]; }, maxSteps: (r) => r.int(10, 3000),
      // issue 25: the force per roller in kN (instead of λ); the rope profile is refused by name
      // (the asymptotic theory takes external roller loads); both keys are in the presets
      forceKn: (r) => r.log(0.01, 200), profileMm: (r) => r.log(0.005, 1),
    },
    // lambda and sigma1 together are an error; presets are the realistic cases
    preset: (r, api) => r.pick(api.internalResonancePresets()).options,
  },
  {
    name: 'configuration',
    args: ['params', 'options'],
    options: {
      x: (r, n) => (r.chance(0.5) ? new Float64Array(n).map(() => r.real(-0.3, 0.3)) : Array.from({ length: n }, () => r.real(-0.3, 0.3))),
      xs: (r, n) => Array.from({ length: r.int(0, 6) }, () => new Float64Array(n).map(() => r.real(-0.3, 0.3))),
    },
    atLeastOne: ['x', 'xs'],
  },
  {
    name: 'rollerLoads',
    args: ['params', 'options'],
    options: {
      x: (r, n) => (r.chance(0.5) ? new Float64Array(n).map(() => r.real(-0.3, 0.3)) : Array.from({ length: n }, () => r.real(-0.3, 0.3))),
      xs: (r, n) => Array.from({ length: r.int(0, 6) }, () => new Float64Array(n).map(() => r.real(-0.3, 0.3))),
      states: (r, n) => Array.from({ length: r.int(0, 3) }, () => Array.from({ length: r.int(1, 4) }, () => new Float64Array(n).map(() => r.real(-0.3, 0.3)))),
    },
    atLeastOne: ['x', 'xs', 'states'],
    check: (r) => (r.staticLoads.every((v) => v > 0) && (!r.stats || r.stats.min.every((v, i) => v <= r.stats.max[i])) ? null : 'static loads > 0, min <= max'),
  },
  {
    name: 'primaryConfigurations',
    args: ['params', 'options'],
    options: {
      mode, basis, lambda: (r) => r.log(1e-6, 1), xi: (r) => (r.chance(0.2) ? 0 : r.log(1e-3, 10)),
      bigOmega: (r) => r.real(0.2, 1.2), samples: (r) => r.int(4, 60),
    },
  },
  {
    name: 'timeSweep',
    args: ['params', 'options', 'onProgress'],
    // kept small: a sweep without a cancelling callback must end by itself within the budget
    options: {
      omega: (r) => { const a = r.real(0.3, 0.4); return [a, a + r.real(0, 0.05)]; }, n: (r) => r.int(1, 3),
      direction: (r) => r.pick(['up', 'down', 'both']), periods: (r) => r.int(1, 4), stepsPerPeriod: (r) => r.int(8, 60),
      lambda: (r) => r.log(1e-5, 1e-2), rhoInf: (r) => r.real(0, 1), measurePeriods: (r) => r.int(1, 4),
      earlyStop: (r) => (r.chance(0.5) ? null : r.log(1e-6, 0.1)), mode, framesAt: (r) => r.real(0.3, 0.45),
      frameSamples: (r) => r.int(1, 30), load: (r) => r.pick(['rollers', 'mode', 'inPhase', 'travelling']),
    },
    check: (r) => (ascending(r.up.map((p) => p.bigOmega)) && ascending(r.down.map((p) => -p.bigOmega)) ? null : 'sweep order'),
  },
  {
    name: 'periodicResponse',
    args: ['params', 'options', 'onProgress'],
    // kept small (few harmonics, few steps): every branch has a step cap and ends by itself
    options: {
      mode, modes: (r) => Array.from({ length: r.int(1, 3) }, () => mode(r)), lambda: (r) => r.log(1e-6, 3e-2), xi: (r) => (r.chance(0.2) ? 0 : r.log(1e-2, 10)),
      omega: (r) => { const a = r.real(0.3, 0.8); return [a, a + r.log(1e-3, 0.1)]; }, harmonics: (r) => r.int(1, 4), samples: (r) => r.int(4, 40),
      subharmonic: (r) => r.pick([1, 2]), load: (r) => r.pick(['rollers', 'mode', 'inPhase', 'travelling']), continuation: (r) => r.pick(['omega', 'lambda']),
      bigOmega: (r) => r.real(0.3, 0.8), lambdaRange: (r) => { const a = r.log(1e-6, 1e-2); return [a, a * r.log(2, 100)]; },
      maxSteps: (r) => r.int(2, 30), maxStep: (r) => r.log(1e-3, 1), stability: (r) => r.chance(0.7), stabilitySteps: (r) => r.int(16, 48),
      outputs: (r) => r.chance(0.5), multipliers: (r) => r.chance(0.5), framesAt: (r) => r.real(0.3, 0.8), frameSamples: (r) => r.int(1, 12),
      compare: (r) => r.chance(0.5), tolerance: (r) => r.real(0.001, 0.5), maxAngle: (r) => r.real(0.1, 3), convergence: (r) => r.chance(0.3),
    },
    check: (r) => {
      if (!(r.branches.length >= 1 && r.branches.every((b) => b.bigOmega.length === b.stable.length))) return 'branch arrays';
      // physical consistency (issue 20): the verdict is read off the reported multipliers
      for (const b of r.branches) {
        for (let i = 0; i < b.stable.length; i++) {
          const [s, m, e, v] = [b.stable[i], b.maxMultiplier[i], b.multiplierError[i], b.verdict[i]];
          if (v === null) {
            if (s !== null || m !== null) return `point ${i}: a verdict without stability`;
            continue;
          }
          if (v === 'stable' && !(s === true && m < 1 - e)) return `point ${i}: stable with max|ρ| ${m} ± ${e}`;
          if (v === 'unstable' && !(s === false && m > 1 + e)) return `point ${i}: unstable with max|ρ| ${m} ± ${e}`;
          if (v === 'undecided' && !(s === null && Math.abs(m - 1) <= e)) return `point ${i}: undecided with max|ρ| ${m} ± ${e}`;
        }
      }
      return null;
    },
  },
  {
    name: 'instabilityTongue',
    args: ['params', 'options', 'onProgress'],
    options: {
      m: (r) => (r.chance(0.9) ? 1 : r.int(1, 4)), n: (r) => (r.chance(0.9) ? 3 : r.int(2, 8)), omega: (r) => { const a = r.real(0.65, 0.78); return [a, a + r.log(1e-3, 0.05)]; },
      points: (r) => r.int(2, 4), refine: (r) => r.int(0, 2), lambdaRange: (r) => { const a = r.log(1e-6, 1e-3); return [a, a * r.log(2, 1e3)]; },
      harmonics: (r) => r.int(1, 3), xi: (r) => r.log(0.1, 10), load: (r) => r.pick(['rollers', 'mode', 'inPhase', 'travelling']), maxSteps: (r) => r.int(2, 30),
    },
    check: (r) => (r.bigOmega.length === r.lambda.length ? null : 'tongue arrays'),
  },
];

/** Keys of the caller's objects that an error may name, per root, for an export. */
export function knownKeys(entry, defaults) {
  return {
    params: new Set(Object.keys(defaults)),
    options: new Set(Object.keys(entry.options ?? {})),
    onProgress: new Set(),
  };
}
