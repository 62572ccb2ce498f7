// Generated from the Rust structs by src/api/typescript.rs (ts-rs); do not edit.
// `UPDATE_TS=1 cargo test --lib typescript` rewrites it.
export type ArcStop = "rangeEnd" | "maxSteps" | "stepTooSmall" | "runaway" | "loop" | "observer" | "cancelled";
export type BackboneOptions = { 
/**
 * 1-based mode number.
 */
mode: number, 
/**
 * "full" (default) or "oneMode".
 */
basis: Basis, 
/**
 * Largest modal amplitude a (default: where |Γ| a² = 0.1 ω).
 */
aMax: number | null, 
/**
 * Number of points, in [2, 10000] (default 101).
 */
n: number, 
/**
 * Detuning σ at which the nonlinear mode shape (Fig. 4b–c) is returned (default −0.01).
 */
shapeSigma: number, };
export type BackboneResult = { 
/**
 * 1-based mode.
 */
mode: number, 
/**
 * Basis used.
 */
basis: Basis, 
/**
 * ω_m.
 */
omega: number, 
/**
 * Γ_m in that basis.
 */
gamma: number, 
/**
 * Amplitudes a (Float64Array in JS).
 */
a: Float64Array, 
/**
 * σ = Γ a² (eq. 22).
 */
sigma: Float64Array, 
/**
 * ω_nl = ω + Γ a².
 */
omegaNl: Float64Array, 
/**
 * Nonlinear mode shape at `shapeSigma`, if Γ and σ have the same sign.
 */
shape: NonlinearShape | null, };
export type Basis = "full" | "oneMode";
export type BranchKind = "singleMode" | "twoMode" | "coupled";
export type CableEnds = "fixed" | "radiating";
export type CaseStudy = { id: string, name: string, reproduces: string, givesUp: string, params: Params, service: ServiceExcitation | null, };
export type Claim = { 
/**
 * Identifier (module table).
 */
id: string, 
/**
 * The paper's table or figure.
 */
figure: string, 
/**
 * The paper's value or statement.
 */
paper: string, 
/**
 * Ours, in words and numbers.
 */
ours: string, 
/**
 * The measured number the claim is judged on (module table); `None` where it could not be
 * measured (e.g. no branch through λ) or is infinite (a wrong sign of Γ).
 */
value: number | null, 
/**
 * Signed distance to the boundary, ≥ 0 iff it holds (clamped to [−50, 50]; −1 where the
 * value could not be measured).
 */
margin: number, 
/**
 * The claim holds for these parameters.
 */
holds: boolean, };
export type Comparison = { 
/**
 * Tolerance.
 */
tolerance: number, 
/**
 * Exact stable points compared: Ω.
 */
bigOmega: Array<number>, 
/**
 * Exact amplitude.
 */
exact: Array<number>, 
/**
 * Nearest stable asymptotic amplitude at that Ω within a factor 2 (null: none — eq. 33
 * has no stable state of that kind there).
 */
asymptotic: Array<number | null>, 
/**
 * (asymptotic − exact)/exact (null where no counterpart).
 */
relativeDifference: Array<number | null>, 
/**
 * Ω intervals (per stable stretch of the exact branch) where |difference| > tolerance or
 * no stable asymptotic counterpart exists.
 */
exceeds: Array<[number, number]>, 
/**
 * Largest |relative difference| where a counterpart exists.
 */
maxAbsDifference: number, };
export type Configuration = { 
/**
 * P1..P8, A1..A4, B1, B2, C (names in [`ConfigurationResult::names`]).
 */
points: Array<[number, number]>, 
/**
 * Cable nodes from the left support to the right support (supports fixed).
 */
cable: Array<[number, number]>, 
/**
 * The hoisting beam, 25 points from the clamp (a beam length from C along the global
 * horizontal −e1⁰) to the tip C: deflection `L Σ φ_b(ξ) q_b` along e2⁰.
 */
beam: Array<[number, number]>, };
export type ConfigurationOptions = { 
/**
 * Generalized coordinates in the DOF order of `modal().dofs` (nondimensional).
 */
x: Array<number> | null, 
/**
 * Several states (e.g. the frames of an animation).
 */
xs: Array<Array<number>>, };
export type ConfigurationResult = { 
/**
 * Point names.
 */
names: Array<string>, 
/**
 * Reference configuration (x = 0).
 */
reference: Configuration, 
/**
 * The configuration of `x` (absent when only `xs` is given).
 */
displaced: Configuration | null, 
/**
 * The configurations of `xs`, in order.
 */
frames: Array<Configuration>, 
/**
 * e2⁰ (global vertical) in the battery frame: the beam tip C moves along it.
 */
vertical: [number, number], 
/**
 * Length scale L_hb [m] (x is nondimensional: lengths in L_hb, angles in rad).
 */
lengthScale: number, };
export type ContactLaw = "bilateral" | "unilateral";
export type ContactReport = { 
/**
 * Fraction of the window each roller P1..P8 is in contact (N_i ≥ 0), in [0, 1].
 */
contactFraction: [number, number, number, number, number, number, number, number], 
/**
 * Largest separation gap of each roller from the rope beyond the unloaded lining [mm]:
 * the negative part of `N_i,static/k_i + L Δ_i` (`k_i` = contactStiffness), i.e. of the
 * lining's total compression; 0 while in contact.
 */
maxGapMm: [number, number, number, number, number, number, number, number], 
/**
 * Largest contact force N_i [kN] in the contact phases that began with a landing inside
 * the window (0: no landing).
 */
landingForceKn: [number, number, number, number, number, number, number, number], 
/**
 * Lift-offs per period of each roller.
 */
liftoffsPerPeriod: [number, number, number, number, number, number, number, number], 
/**
 * End-stop impacts per period of each hinge A1..A4, B1, B2, C.
 */
stopImpactsPerPeriod: [number, number, number, number, number, number, number], 
/**
 * Largest end-stop moment of each hinge [kN m] (0: never engaged).
 */
stopPeakMomentKnm: [number, number, number, number, number, number, number], };
export type ContactSeries = { 
/**
 * Fraction of the period each roller is in contact (N_i ≥ 0), in [0, 1] (8 per point).
 */
contactFraction: Float64Array[], 
/**
 * Largest separation gap of each roller from the rope beyond the unloaded lining [mm]
 * (the negative part of `N_i,static/k_i + L Δ_i`; 0 while in contact).
 */
maxGapMm: Float64Array[], 
/**
 * Largest contact force N_i [kN] in the contact phases that begin with a landing (0: the
 * roller does not leave the rope).
 */
landingForceKn: Float64Array[], 
/**
 * Smallest contact force over the period and the rollers [kN] (the law's: 0 where a
 * roller is lifted under the unilateral law, the unclipped value under the bilateral one).
 */
minForceKn: Float64Array, 
/**
 * Its roller (1–8).
 */
minForceRoller: Array<number>, };
export type Continuation = "omega" | "lambda";
export type Convergence = { 
/**
 * H used.
 */
harmonics: number, 
/**
 * H + 2 of the check.
 */
checkHarmonics: number, 
/**
 * Branch and point checked: the largest amplitude of branch 0 farther than 2 % of the
 * range from its special points (the next candidates if Newton with H + 2 fails there).
 */
branch: number, 
/**
 * Point index.
 */
index: number, 
/**
 * Amplitude with H.
 */
amplitude: number, 
/**
 * Amplitude with H + 2 (null if Newton did not converge).
 */
amplitudeCheck: number | null, 
/**
 * Relative change.
 */
relativeChange: number | null, 
/**
 * Largest top-harmonic share over all points.
 */
topShareMax: number, 
/**
 * Under `params.contact: "unilateral"`: H against H + ΔH and N against 2N on the
 * amplitude and on the smallest contact force (absent under the bilateral law).
 */
unilateral?: UnilateralConvergence, };
export type Damping = { 
/**
 * Rotational damping of the balancers A1..A4 [N·m·s/rad], each 0 or in [1e−9, 1e9].
 */
thetaA: [number, number, number, number], 
/**
 * Rotational damping of the balancers B1, B2 [N·m·s/rad], each 0 or in [1e−9, 1e9].
 */
thetaB: [number, number], 
/**
 * Rotational damping of the main balancer about C [N·m·s/rad], 0 or in [1e−9, 1e9].
 */
thetaC: number, 
/**
 * Damping of every free cable node p2..p_ne [N·s/m], 0 or in [1e−9, 1e9].
 */
cable: number, 
/**
 * Damping of every beam Galerkin coordinate q_b [N·s/m], 0 or in [1e−9, 1e9].
 */
beam: number, };
export type Direction = "up" | "down" | "both";
export type DiscretizationCheck = { 
/**
 * "largestAmplitude" or "contactLoss".
 */
point: string, 
/**
 * Branch (0) and point index.
 */
branch: number, 
/**
 * Point index.
 */
index: number, 
/**
 * Ω.
 */
bigOmega: number, 
/**
 * λ.
 */
lambda: number, 
/**
 * H of the three runs: H, H + ΔH, H.
 */
harmonics: [number, number, number], 
/**
 * N of the three runs: N, N (4(H + ΔH) + 4 if N ≤ 2(H + ΔH)), 2N.
 */
samples: [number, number, number], 
/**
 * Amplitude at Ω of `mode` in the three runs (null where a re-solve did not converge).
 */
amplitude: [number | null, number | null, number | null], 
/**
 * The smallest unclipped contact force over the period and the rollers [kN]
 * (N_i,static + K_i f_c Δ_i; < 0: the roller is lifted off over part of the period) in the
 * three runs (null where a re-solve did not converge).
 */
minForceKn: [number | null, number | null, number | null], 
/**
 * The roller (1–8) of that smallest force at (H, N).
 */
roller: number, 
/**
 * |a(H + ΔH, N) − a(H, N)| / a(H, N).
 */
amplitudeChangeH: number | null, 
/**
 * |a(H, 2N) − a(H, N)| / a(H, N).
 */
amplitudeChangeN: number | null, 
/**
 * |min N(H + ΔH, N) − min N(H, N)| / N_static of the roller (the static load is the
 * scale: near grazing the smallest force itself is ≈ 0).
 */
minForceChangeH: number | null, 
/**
 * |min N(H, 2N) − min N(H, N)| / N_static of the roller.
 */
minForceChangeN: number | null, 
/**
 * All four changes ≤ `tolerance` (false also when a re-solve did not converge).
 */
converged: boolean, };
export type ExcitedMode = "m" | "n";
export type Extreme = { 
/**
 * The value (margin or load ratio).
 */
value: number, 
/**
 * Roller (1-based).
 */
roller: number, 
/**
 * Branch index.
 */
branch: number, 
/**
 * Point index.
 */
index: number, 
/**
 * Parameter (Ω or λ) of the point.
 */
param: number, 
/**
 * Stability of the point (null where not known).
 */
stable: boolean | null, };
export type Failure = { 
/**
 * Lift-off or overload.
 */
kind: FailureKind, 
/**
 * True where the branch enters the failed region (margin from > 0 to ≤ 0), false where it
 * leaves it.
 */
entering: boolean, 
/**
 * Branch index.
 */
branch: number, 
/**
 * Index of the first point beyond the crossing (0: the branch starts failed).
 */
index: number, 
/**
 * The interpolated parameter (Ω or λ).
 */
param: number, 
/**
 * Roller (1-based) that fails.
 */
roller: number, 
/**
 * Stability of the point beyond the crossing (null where not known).
 */
stable: boolean | null, };
export type FailureKind = "liftOff" | "overload";
export type FitDampingOptions = { 
/**
 * Modal damping ratios ζ_1..ζ_k of modes 1..k [%], 1 to 8 values, each in [0.01, 30].
 */
ratiosPct: Array<number>, };
export type FitDampingResult = { 
/**
 * The fitted dashpots (SI, as `params.damping`).
 */
damping: Damping, 
/**
 * The ratios asked for [%].
 */
targetPct: Array<number>, 
/**
 * The projected ratios ψᵀCψ/(2ω) the fitted dashpots give modes 1..k [%].
 */
achievedPct: Array<number>, 
/**
 * The exact damped ratios of modes 1..k with the fitted dashpots [%] (null where not
 * computed, see `modal().dampingRatioExact`).
 */
exactPct: Array<number | null>, 
/**
 * Largest relative misfit of the projected ratios.
 */
worstRelative: number, 
/**
 * What was fitted and what it cannot do, in words.
 */
note: string, };
export type FoldLociOptions = { 
/**
 * 1-based mode (default 1).
 */
mode: number, 
/**
 * Damping scales ξ (default 0, 0.2, …, 1 as in Fig. 7b).
 */
xi: Array<number>, 
/**
 * Detuning window (default ±0.06).
 */
sigma: [number, number], 
/**
 * Points, in [8, 20000] (default 400).
 */
n: number, 
/**
 * Basis of Γ.
 */
basis: Basis, };
export type FoldLociResult = { 
/**
 * Mode.
 */
mode: number, 
/**
 * ω, Γ.
 */
omega: number, 
/**
 * Γ.
 */
gamma: number, 
/**
 * One locus per ξ.
 */
loci: Array<FoldLocus>, };
export type FoldLocus = { 
/**
 * ξ.
 */
xi: number, 
/**
 * Scaled modal damping ξ C_m.
 */
damping: number, 
/**
 * σ values.
 */
sigma: Array<number>, 
/**
 * Ω = ω + σ.
 */
bigOmega: Array<number>, 
/**
 * Lower fold amplitude.
 */
aLow: Array<number>, 
/**
 * Upper fold amplitude.
 */
aHigh: Array<number>, 
/**
 * Cusp: the σ where the two folds are born, σ_c = sign(Γ)·(√3/2)C.
 */
cuspSigma: number, };
export type FoldPoint = { 
/**
 * "fold".
 */
kind: string, 
/**
 * Branch index and nearest point index on it.
 */
branch: number, 
/**
 * Point index.
 */
index: number, 
/**
 * σ, Ω and a at the fold.
 */
sigma: number, 
/**
 * Ω.
 */
bigOmega: number, 
/**
 * Amplitude.
 */
a: number, 
/**
 * |G(a, σ)| of eq. (33) at the fold.
 */
residual: number, };
export type FrcBranch = { 
/**
 * Branch index.
 */
index: number, 
/**
 * Detuning σ per point.
 */
sigma: Float64Array, 
/**
 * Excitation frequency Ω = ω + σ.
 */
bigOmega: Float64Array, 
/**
 * Modal amplitude a.
 */
a: Float64Array, 
/**
 * Phase γ.
 */
phase: Float64Array, 
/**
 * Stability per point (Jacobian of eq. 32).
 */
stable: Array<boolean>, 
/**
 * Peak |u·e2| over a period (nondimensional) of P8, A2, B1, C, per point: x1 + x2
 * reconstruction through the exact kinematics.
 */
outputs: PointOutputs | null, 
/**
 * Contact forces of the rollers per point (with `outputs`), from the same x1 + x2 states.
 */
rollers: RollerSeries | null, };
export type InteractionCoefficients = { 
/**
 * Λ_m (all terms).
 */
lambdaM: number, 
/**
 * Λ_n (all terms).
 */
lambdaN: number, 
/**
 * Stiffness (g2) part of Λ_m.
 */
lambdaMStiffness: number, 
/**
 * Velocity (d2) part of Λ_m.
 */
lambdaMVelocity: number, 
/**
 * Inertia (i2) part of Λ_m.
 */
lambdaMInertia: number, 
/**
 * Stiffness (g2) part of Λ_n.
 */
lambdaNStiffness: number, 
/**
 * Velocity (d2) part of Λ_n.
 */
lambdaNVelocity: number, 
/**
 * Inertia (i2) part of Λ_n.
 */
lambdaNInertia: number, };
export type InternalBranch = { 
/**
 * Index in `branches`.
 */
index: number, 
/**
 * "singleMode" (Ω ≈ ω_n, a_m = 0), "twoMode" (bifurcated from it) or "coupled" (Ω ≈ ω_m).
 */
kind: BranchKind, 
/**
 * For a two-mode branch: the branch and the special point (index in `specialPoints`) it
 * bifurcates from.
 */
parent: ParentRef | null, 
/**
 * Continued parameter per point: λ (force response) or σ1 (frequency response).
 */
param: Float64Array, 
/**
 * Forcing frequency Ω = ω_excited + σ1 per point.
 */
bigOmega: Float64Array, 
/**
 * Modal amplitude a_m per point.
 */
am: Float64Array, 
/**
 * Modal amplitude a_n per point.
 */
an: Float64Array, 
/**
 * a_m / a_n per point (Fig. 9b); absent on the single-mode branch (a_m = a_n·0).
 */
ratio: Float64Array | null, 
/**
 * Cartesian unknowns (p_m, q_m, p_n, q_n) per point, z = p + iq.
 */
state: Float64Array, 
/**
 * Stability per point (eigenvalues of the Jacobian of the modulation equations).
 */
stable: Array<boolean>, 
/**
 * Largest real part of the Jacobian's eigenvalues per point.
 */
maxRealEigenvalue: Float64Array, 
/**
 * Why the branch ended: "rangeEnd", "branchPoint" (back on the single-mode branch),
 * "loop", "runaway".
 */
stop: Stop, 
/**
 * Accepted continuation steps.
 */
steps: number, 
/**
 * Rejected steps.
 */
rejected: number, 
/**
 * Largest relative residual of the modulation equations over the points.
 */
maxResidual: number, 
/**
 * Contact forces of the rollers per point, from the first-order state
 * x = Re(z_m e^{iτ})ψ_m + Re(z_n e^{2iτ})ψ_n through the exact kinematics.
 */
rollers: RollerSeries, };
export type InternalOptions = { 
/**
 * Lower mode m (1-based, default 1).
 */
m: number, 
/**
 * Upper mode n with ω_n ≈ 2ω_m (1-based, default 3).
 */
n: number, 
/**
 * Excited mode, "m" or "n" (default "n").
 */
excited: ExcitedMode, 
/**
 * Internal detuning σ2 = ω_n − 2ω_m; default (absent or null) the model's own.
 */
sigma2: number | null, 
/**
 * Damping scale ξ in (0, 100] (C → ξC, default 1).
 */
xi: number, 
/**
 * Fixed load λ > 0: frequency-response curve in σ1.
 */
lambda: number | null, 
/**
 * Force amplitude per roller F [kN] instead of `lambda` (issue 25: λ = F/f_c with
 * f_c = EI_hb/L_hb², `src/api/excitation.rs`), in [1e−6, 1e5]; a frequency response as with `lambda`; absent: `lambda`.
 */
forceKn: number | null, 
/**
 * Rope-profile amplitude δ [mm]: refused by this call (the asymptotic theory takes the
 * roller loads as external forces; `src/api/excitation.rs`); use periodicResponse or
 * timeSweep.
 */
profileMm: number | null, 
/**
 * Fixed external detuning σ1 = Ω − ω_excited: force-response curve in λ (the default, σ1 = 0).
 */
sigma1: number | null, 
/**
 * λ range of a force-response curve, 0 < min < max ≤ 1e3 (default [1e-4, 10]).
 */
lambdaRange: [number, number], 
/**
 * σ1 range of a frequency-response curve, min < max, |σ1| ≤ 1 (default [−0.02, 0.02]).
 */
sigma1Range: [number, number], 
/**
 * Step cap per branch, in [10, 100000] (default 20000).
 */
maxSteps: number, };
export type InternalPreset = { 
/**
 * Identifier ("fig8a", …).
 */
id: string, 
/**
 * What it shows.
 */
title: string, 
/**
 * Options for [`internal_resonance`].
 */
options: InternalOptions, };
export type InternalResult = { 
/**
 * Modes (1-based).
 */
m: number, 
/**
 * Upper mode.
 */
n: number, 
/**
 * Excited mode.
 */
excited: ExcitedMode, 
/**
 * "lambda" (force response) or "sigma1" (frequency response).
 */
parameter: string, 
/**
 * The fixed value of the other one (σ1 or λ).
 */
fixed: number, 
/**
 * ω_m.
 */
omegaM: number, 
/**
 * ω_n of the model.
 */
omegaNModel: number, 
/**
 * σ2 used.
 */
sigma2: number, 
/**
 * The model's own σ2 = ω_n − 2ω_m.
 */
sigma2Model: number, 
/**
 * ξ.
 */
xi: number, 
/**
 * Interaction coefficients Λ_m, Λ_n with their stiffness / velocity / inertia parts.
 */
coefficients: InteractionCoefficients, 
/**
 * Modal damping ξψ_mᵀCψ_m and ξψ_nᵀCψ_n.
 */
damping: [number, number], 
/**
 * Modal forces per unit λ, ψ_mᵀf0 and ψ_nᵀf0.
 */
forcePerLambda: [number, number], 
/**
 * Branches.
 */
branches: Array<InternalBranch>, 
/**
 * Special points of all branches.
 */
specialPoints: Array<InternalSpecialPoint>, 
/**
 * Closed-form saturation (Ω ≈ ω_n, force response): λ*, a_n* and the two-mode a_m at λ_max.
 */
saturation: Saturation | null, 
/**
 * Roller loads along the branches (parameter λ of a force response, Ω of a frequency
 * response): where a roller first lifts off or is overloaded.
 */
rollerLoads: RollerSummary, };
export type InternalSpecialPoint = { 
/**
 * "LP" (fold), "BP" (branch point) or "HB" (Hopf).
 */
kind: SpecialKind, 
/**
 * Label, numbered per kind in order of the parameter: "BP1", "LP2", …
 */
label: string, 
/**
 * The paper's letter (Figs. 11–12, Ω ≈ ω_n): see the README.
 */
paperLabel: string | null, 
/**
 * Branch index.
 */
branch: number, 
/**
 * Index of the point on its branch (the special point is that point).
 */
index: number, 
/**
 * λ or σ1.
 */
param: number, 
/**
 * Ω.
 */
bigOmega: number, 
/**
 * a_m.
 */
am: number, 
/**
 * a_n.
 */
an: number, 
/**
 * Relative residual of the equations at the refined point.
 */
residual: number, };
export type ModalCoefficients = { 
/**
 * Quadratic inertial c_i2.
 */
ci2: number, 
/**
 * Quadratic velocity c_d2.
 */
cd2: number, 
/**
 * Quadratic stiffness c_k2.
 */
ck2: number, 
/**
 * Cubic inertial c_i3.
 */
ci3: number, 
/**
 * Cubic velocity c_d3.
 */
cd3: number, 
/**
 * Cubic stiffness c_k3.
 */
ck3: number, };
export type ModalForcesOptions = { 
/**
 * 1-based modes (default 1..8), at most 30.
 */
modes: Array<number> | null, 
/**
 * Position tolerance of every roller along the rope [m], in [0, 0.1] (default 0.001).
 */
tolerance: number, };
export type ModalForcesResult = { 
/**
 * "inPhase" (params.lPer = 0) or "travelling".
 */
load: string, 
/**
 * L_per [m] (0 in phase).
 */
lPer: number, 
/**
 * Roller phases φ_i = 2π s_i/L_per [rad] (zeros in phase).
 */
phases: [number, number, number, number, number, number, number, number], 
/**
 * Tolerance used [m].
 */
tolerance: number, 
/**
 * Per mode.
 */
modes: Array<ModeForce>, };
export type ModalResult = { 
/**
 * Nondimensional ω_s, ascending (all N_s modes).
 */
omega: Array<number>, 
/**
 * Dimensional frequencies ω_s/(2π t_c) [Hz].
 */
freqHz: Array<number>, 
/**
 * Characteristic time t_c [s].
 */
tc: number, 
/**
 * Characteristic length L_hb [m].
 */
lengthScale: number, 
/**
 * Characteristic force f_c [N].
 */
forceScale: number, 
/**
 * Mass-normalized shapes: `shapes[s]` is ψ_{s+1} over the DOFs (Float64Array in JS).
 */
shapes: Float64Array[], 
/**
 * DOF names in SPEC order.
 */
dofs: Array<string>, 
/**
 * "symmetric" | "skew-symmetric" | "mixed" per mode.
 */
symmetry: Array<string>, 
/**
 * Mirror correlation per mode (+1 symmetric, −1 skew).
 */
symmetryIndex: Array<number>, 
/**
 * Frequency ratios of the lowest eight modes to ω1 and ω2 with 2:1 / 3:1 flags.
 */
ratios: RatioReport, 
/**
 * Modal damping ratios ζ_s = ψ_sᵀ C ψ_s / (2 ω_s) (the modal projection: exact for
 * proportional damping only; what the multiple-scales solutions take).
 */
dampingRatio: Array<number>, 
/**
 * Radiation part of [`Self::damping_ratio`]: ψ_sᵀ C_rad ψ_s / (2 ω_s), C_rad the end
 * dashpots √(N0 ρA_c) of radiating cable ends (`params.cableEnds`); all 0 with fixed ends.
 */
radiationDampingRatio: Array<number>, 
/**
 * Exact damping ratio per mode from the complex eigenvalue s of the damped linear system
 * assigned to it (ζ = −Re s/|s|, `crate::modal::damped`); null where no underdamped
 * eigenvalue was assigned, all null for models above 64 DOFs (not computed).
 */
dampingRatioExact: Array<number | null>, 
/**
 * Damped frequency Im s/(2π t_c) [Hz] of that eigenvalue (null as above).
 */
freqHzDamped: Array<number | null>, 
/**
 * How cleanly the damped eigenvector matches the mode: |ψᵀMu|²/(uᴴMu) in [0, 1] (1: the
 * same shape; low: the damping mixes modes and the assignment is loose); 0 where null.
 */
dampedParticipation: Array<number>, 
/**
 * Span sensitivity S_s = d ln ω_s / d ln L of both side spans L1, L2: ≈ 0 for a mode of the
 * battery, ≈ −1 for a mode of the free cable beyond P1, P8 (`crate::modal::damped`).
 */
spanSensitivity: Array<number>, 
/**
 * Per mode: |S_s| ≥ 0.05 (a 10 % longer side span moves ω_s by 0.5 % or more): the mode
 * depends on where the cable model ends (with fixed ends an artefact of the truncation).
 */
truncationDependent: Array<boolean>, 
/**
 * `"fixed"` or `"radiating"`: the cable ends of the parameters.
 */
cableEnds: string, 
/**
 * Modal forcing per unit λ: ψ_sᵀ f0 (signed) for the in-phase loads; under the
 * travelling-wave load (`params.lPer > 0`) the modulus of the complex modal force
 * ψ_sᵀ f0 − i ψ_sᵀ f0s (`crate::model::load`).
 */
modalForce: Array<number>, 
/**
 * Phase ε_s [rad] of the complex modal force (the mode's load is |f| cos(Ωt + ε_s)); 0 for
 * in-phase loads.
 */
modalForcePhase: Array<number>, 
/**
 * max |ΨᵀMΨ − I|.
 */
orthonormalityError: number, };
export type ModeForce = { 
/**
 * 1-based mode.
 */
mode: number, 
/**
 * ψᵀ f0 (the cos Ωt part).
 */
re: number, 
/**
 * −ψᵀ f0s (minus the sin Ωt part).
 */
im: number, 
/**
 * |f|.
 */
modulus: number, 
/**
 * arg f [rad].
 */
phase: number, 
/**
 * Per roller P1..P8: c_i = −ψᵀ J_Pi(0)ᵀ e2 (f = Σ c_i e^{−iφ_i}).
 */
rollers: [number, number, number, number, number, number, number, number], 
/**
 * Σ|c_i|: the largest |f| any phases could give.
 */
aligned: number, 
/**
 * Smallest and largest |f| over the position tolerance (travelling load; the modulus itself
 * for in-phase loads, which do not depend on the positions' phases).
 */
range: [number, number], };
export type ModeNonlinearity = { 
/**
 * 1-based mode number.
 */
mode: number, 
/**
 * Linear ω_m.
 */
omega: number, 
/**
 * Γ_m with the full modal basis (eqs. 9–22).
 */
gammaFull: number, 
/**
 * Γ_m of the one-mode projection, eq. (27), all terms (Table 2 "All").
 */
gammaOneMode: number, 
/**
 * Eq. (27) with inertial terms only (Table 2 "Inertia").
 */
gammaInertia: number, 
/**
 * Eq. (27) with velocity terms only.
 */
gammaVelocity: number, 
/**
 * Eq. (27) with stiffness terms only.
 */
gammaStiffness: number, 
/**
 * Modal coefficients of eq. (24) (Fig. 5).
 */
coeffs: ModalCoefficients, 
/**
 * Mode (1-based) with the smallest second-harmonic divisor |ω_s² − 4ω_m²| in the full basis.
 */
smallDivisorMode: number, 
/**
 * That divisor (a small value flags a near 2:1 internal resonance).
 */
smallDivisor: number, };
export type Modulation = { 
/**
 * Linear frequency ω_m.
 */
omega: number, 
/**
 * Effective nonlinearity Γ_m.
 */
gamma: number, 
/**
 * Modal damping C_m (already scaled by ξ).
 */
damping: number, 
/**
 * Modal forcing amplitude F = |λ ψᵀ f0|.
 */
force: number, };
export type NonlinearShape = { 
/**
 * Detuning σ of the shape.
 */
sigma: number, 
/**
 * Amplitude a with Γ a² = σ (NaN-free: absent when σ and Γ have opposite signs).
 */
a: number, 
/**
 * Generalized coordinates (nondimensional), DOF order of `modal().dofs`.
 */
x: Array<number>, 
/**
 * Linear part a ψ alone.
 */
linear: Array<number>, 
/**
 * Displaced positions of P1..P8, A1..A4, B1, B2, C in the battery frame [m], relative to C's
 * reference position.
 */
points: Array<[number, number]>, 
/**
 * Reference positions of the same points [m].
 */
reference: Array<[number, number]>, };
export type NonlinearityOptions = { 
/**
 * 1-based mode numbers (default [1, 2, 3, 4]).
 */
modes: Array<number>, };
export type NonlinearityResult = { 
/**
 * One entry per requested mode.
 */
modes: Array<ModeNonlinearity>, };
export type PaperClaimsOptions = { 
/**
 * Also the exact-FRC agreement of Fig. 6 (`fig6Exact`: a harmonic-balance FRC of mode 1,
 * twice — under the roller loads and under `load: "mode"` —, about 0.8 s natively and a few
 * seconds in wasm); default false.
 */
exact: boolean, };
export type PaperClaimsResult = { 
/**
 * One entry per claim: `{ id, figure, paper, ours, value, margin, holds }`.
 */
claims: Array<Claim>, 
/**
 * How many hold.
 */
holding: number, };
export type Params = { 
/**
 * Half distance B1–B2 along e1, per B hinge [m], in [0.001, 20].
 */
dB: [number, number], 
/**
 * Drop of B1, B2 below C along −e2 [m], in [−5, 5].
 */
hB: [number, number], 
/**
 * Half distance between the A hinges of one B balancer, per A hinge [m], in [0.001, 20].
 */
dA: [number, number, number, number], 
/**
 * Drop of A1..A4 below their B hinge [m], in [−5, 5].
 */
hA: [number, number, number, number], 
/**
 * Half distance between the two contact points of one A balancer, per contact point [m],
 * in [0.001, 20].
 */
dP: [number, number, number, number, number, number, number, number], 
/**
 * Drop of the contact points P1..P8 below their A hinge [m], in [−5, 5].
 */
hP: [number, number, number, number, number, number, number, number], 
/**
 * Inclination φ_R of the battery frame with respect to the horizontal [rad], in [−π/3, π/3].
 */
phiR: number, 
/**
 * Equivalent roller masses lumped at P1..P8 [kg], each in [0.1, 1e5].
 */
mP: [number, number, number, number, number, number, number, number], 
/**
 * Masses lumped at the hinges A1..A4 [kg], each 0 or in [0.001, 1e5].
 */
mA: [number, number, number, number], 
/**
 * Masses lumped at the hinges B1, B2 [kg], each 0 or in [0.001, 1e5].
 */
mB: [number, number], 
/**
 * Part of the battery mass acting at C (vertical motion of the beam tip) [kg], 0 or in [0.001, 1e6].
 */
mTb: number, 
/**
 * Cable pretension N0 [N], in [10, 1e8].
 */
cableTension: number, 
/**
 * Cable mass per unit length ρA_c [kg/m], in [0.001, 1000].
 */
cableMass: number, 
/**
 * Free cable length L1 from the left support to P1 [m], in [0.01, 1e4].
 */
spanLeft: number, 
/**
 * Free cable length L2 from P8 to the right support [m], in [0.01, 1e4].
 */
spanRight: number, 
/**
 * Flexural stiffness EI_hb of the hoisting beam [N·m²], in [100, 1e14].
 */
beamEi: number, 
/**
 * Mass per unit length ρA_hb of the hoisting beam [kg/m], in [0.01, 1e6].
 */
beamMass: number, 
/**
 * Length L_hb of the cantilever hoisting beam [m], in [0.1, 1000].
 */
beamLength: number, 
/**
 * Stiffness K_i of the quasi-rigid contact springs at P1..P8 [N/m], each in [1, 1e15].
 */
contactStiffness: [number, number, number, number, number, number, number, number], 
/**
 * Per-DOF viscous damping d_l (paper eq. 6).
 */
damping: Damping, 
/**
 * Number of cable finite elements ne, in [9, 400]; every P_i must fall on a node, which
 * needs at least one element per span (2 side spans + 7 gaps).
 */
ne: number, 
/**
 * Number of cantilever Galerkin modes N_b, in [1, 10].
 */
nb: number, 
/**
 * Static roller loads and the allowable roller load (not in the paper: SPEC §9, issue 13;
 * ranges and defaults in [`crate::loads::static_loads`]). They do not enter the equations
 * of motion (the contact springs are linear about the static state), only the contact
 * forces N_i = N_i,static + K_i f_c Δ_i.
 */
staticLoads: StaticLoads, 
/**
 * Load model: the interwire distance L_per of the rope's outer layer [m], 0 or in
 * [0.001, 100]. With L_per > 0 roller i, at the arc position s_i (its e1 abscissa), sees the
 * strands with the phase φ_i = 2π s_i / L_per: `F cos(Ωt − φ_i) e2` (the travelling-wave
 * load of [`crate::model::load`]); 0 (the default when absent) is the paper's eq. (7) load,
 * `F cos Ωt e2` at every roller in phase (L_per → ∞). The paper's data give
 * L_per = 2π·0.028/7.5 L_hb = 0.02346 L_hb ([`crate::model::load::paper_l_per`]).
 */
lPer: number, 
/**
 * Contact law of the rollers, `"bilateral"` (default, the paper's) or `"unilateral"`
 * ([`ContactLaw`]; SPEC §10, issue 23).
 */
contact: ContactLaw, 
/**
 * Balancer end stops ([`Stops`]; issue 26); absent: the defaults (5° travel).
 */
stops: Stops, 
/**
 * The line beyond the battery, `"fixed"` (default, the paper's supports) or `"radiating"`
 * (a semi-infinite string beyond each end node, [`CableEnds`]; SPEC §11, issue 25).
 */
cableEnds: CableEnds, };
export type ParentRef = { 
/**
 * Parent branch index.
 */
branch: number, 
/**
 * Index in `specialPoints`.
 */
special: number, };
export type PeriodicBranch = { 
/**
 * "periodic" (period of Ω) or "subharmonic" (period of Ω/2).
 */
kind: string, 
/**
 * ν: base frequency Ω/ν of its harmonics.
 */
nu: number, 
/**
 * The period doubling it starts from (subharmonic branches).
 */
parent: PeriodicParent | null, 
/**
 * Ω per point.
 */
bigOmega: Float64Array, 
/**
 * λ per point.
 */
lambda: Float64Array, 
/**
 * Amplitude at Ω of the modal coordinate of `mode` (ψᵀM0x; the sweep's a_m).
 */
amplitude: Float64Array, 
/**
 * Per reported mode (order of `modes`): its amplitude at Ω.
 */
amplitudes: Float64Array[], 
/**
 * Per reported mode: its amplitude at Ω/2 (zero on Ω-periodic branches).
 */
subAmplitudes: Float64Array[], 
/**
 * Harmonic content of `mode` per point: amplitude at each harmonic k = 0..=H_b of Ω/ν.
 */
harmonicContent: Float64Array[], 
/**
 * Peak |u·e2| over the period (nondimensional) of P8, A2, B1, C (with `outputs`).
 */
outputs: PointOutputs | null, 
/**
 * Largest |balancer angle| over the period (rad).
 */
maxAngle: Float64Array, 
/**
 * Top-harmonic share of the angles (truncation indicator, module doc of
 * `harmonic::outputs`).
 */
topShare: Float64Array, 
/**
 * Contact forces of the rollers per point (exact state over the period).
 */
rollers: RollerSeries, 
/**
 * End-stop engagement per point from the solution's time samples (issue 26; only with
 * `params.stops.enabled`, null otherwise): per hinge A1..A4, B1, B2, C the impacts per
 * period and the peak stop moment [kN m] (`harmonic::stop_events`).
 */
stops: StopSeries | null, 
/**
 * Contact events per point and roller over the period (the definitions of timeSweep's
 * `events`; under the bilateral law those of the unclipped force).
 */
contact: ContactSeries, 
/**
 * Stable per point: true if every |ρ| < 1 − error, false if one |ρ| > 1 + error, null
 * when undecided (a multiplier within its error of the unit circle: a bifurcation point,
 * or the step cap; or `verdictConflict`) or without stability. At a point whose monodromy
 * was skipped (`stabilitySteps` 0 there, see `stabilitySkip`), the last computed point's.
 */
stable: Array<boolean | null>, 
/**
 * Verdict per point: "stable", "unstable" or "undecided" (null without stability); the
 * same as `stable` in words.
 */
verdict: Array<Verdict | null>, 
/**
 * Per point: the monodromy's count of real multipliers beyond +1 contradicts the sign of
 * the harmonic-balance determinant det ∂R/∂Q even at `stabilityMaxSteps`, or the point is
 * a located fold or branch point (`harmonic::stability`, "The determinant count"): its
 * verdict is "undecided" unless a complex or negative multiplier lies beyond 1 + error
 * (false without stability and where the monodromy was skipped).
 */
verdictConflict: Array<boolean>, 
/**
 * Largest |ρ| of the monodromy multipliers per point (null without stability, and where
 * the monodromy was skipped: `stabilitySkip`).
 */
maxMultiplier: Array<number | null>, 
/**
 * Estimated error of the multipliers near the unit circle (and of `maxMultiplier`) per
 * point: the difference between two monodromy resolutions (null without stability).
 */
multiplierError: Array<number | null>, 
/**
 * Steps per base period of the finest monodromy level per point (0 without stability, and
 * where the monodromy was skipped: `stabilitySkip`).
 */
stabilitySteps: Array<number>, 
/**
 * How the first point was reached: "rest" (Newton from rest), "loadRamp", "loadPath"
 * (the force response at the first Ω), "harmonics" (from H = 1, 3, … up), "window" (from inside the window back to its first Ω), "switch" (a
 * branch from a period doubling).
 */
start: StartKind, 
/**
 * Multipliers per point as [re, im] pairs (with `multipliers`).
 */
multipliers: Float64Array[] | null, 
/**
 * Newton iterations of each point's corrector.
 */
iterations: Array<number>, 
/**
 * ‖R‖∞ per point.
 */
residual: Float64Array, 
/**
 * Why the branch ended: rangeEnd, maxSteps, stepTooSmall, runaway, loop, observer
 * (returned to the Ω-periodic branch), cancelled.
 */
stop: ArcStop, 
/**
 * Accepted steps.
 */
steps: number, 
/**
 * Rejected steps.
 */
rejected: number, 
/**
 * Jacobian evaluations.
 */
jacobians: number, };
export type PeriodicOptions = { 
/**
 * 1-based mode whose modal amplitude is the main output (and the mode forced by
 * `load: "mode"`); default 1.
 */
mode: number, 
/**
 * 1-based modes whose modal amplitudes are reported (default: `[mode]`), at most 30.
 */
modes: Array<number> | null, 
/**
 * Load amplitude λ per roller for `continuation: "omega"` (default 8.27e−3), > 0; with
 * `compare` (the default) also within the asymptotic calls' [1e−300, 1000] (checked
 * before any computation).
 */
lambda: number, 
/**
 * Force amplitude per roller F [kN] instead of `lambda` (issue 25: λ = F/f_c with
 * f_c = EI_hb/L_hb², `src/api/excitation.rs`), in [1e−6, 1e5]; absent: `lambda`.
 */
forceKn: number | null, 
/**
 * Rope-profile amplitude δ [mm] instead of `lambda` (issue 25, `src/api/excitation.rs`):
 * `N_i = N_i,static + K_i f_c (Δ_i + δ cos(Ωt − φ_i))` inside the unilateral clip, in
 * [1e−6, 100] (plausible 0.01–0.5); λ then stands for δ/L_hb. Absent: `lambda`.
 */
profileMm: number | null, 
/**
 * Damping scale ξ: 0 or in [1e−6, 100] (every Rayleigh coefficient d_l → ξ d_l; C_m → ξ C_m
 * as in Fig. 7); default 1.
 */
xi: number, 
/**
 * Ω window [min, max] for `continuation: "omega"` (default [0.30, 0.40]).
 */
omega: [number, number], 
/**
 * Highest harmonic H of Ω: in [1, 25] under `params.contact: "bilateral"` (default 7:
 * converged to 0.1 % in amplitude on the default case, README), in [1, 40] under
 * "unilateral" (default [`UNILATERAL_HARMONICS`] = 7, the best affordable by measurement
 * and not converged beyond lift-off, docs/VALIDATION.md "Convergence in H and N under
 * unilateral contact"); the Ω/2 branches use 2H harmonics of
 * Ω/2 (the same resolution).
 */
harmonics: number | null, 
/**
 * AFT time samples per period of Ω: in [2H + 2, 512] under the bilateral law (default
 * 4H + 4), in [2H + 2, 4096] under the unilateral one (default
 * max([`UNILATERAL_SAMPLES`], 4H + 4)).
 */
samples: number | null, 
/**
 * 1: Ω-periodic responses only; 2 (default): also the Ω/2 subharmonic branches that
 * bifurcate at period doublings (base frequency Ω/2).
 */
subharmonic: number, 
/**
 * "rollers" (default): the parameters' roller loads (λ cos Ωt e2 at each roller for
 * `params.lPer = 0`, the travelling wave λ cos(Ωt − 2π s_i/L_per) e2 otherwise) through the
 * exact kinematics; "inPhase", "travelling": that load whatever `params.lPer` (see
 * [`SweepLoad`]); "mode": the generalized force λ cos Ωt M0 ψ_m |ψ_mᵀ B(0)|, which forces
 * mode m only.
 */
load: SweepLoad, 
/**
 * "omega" (default) or "lambda".
 */
continuation: Continuation, 
/**
 * Ω of a λ continuation (default ω of `mode`).
 */
bigOmega: number | null, 
/**
 * λ range of a λ continuation (default [1e−4, 3e−2]: beyond, the Ω ≈ ω3 response reaches
 * balancer rotations of 0.5 rad and its branch folds many times), 0 < min < max.
 */
lambdaRange: [number, number], 
/**
 * Step cap per branch, in [2, 5000] (default 400).
 */
maxSteps: number, 
/**
 * Largest step (scaled arclength: amplitudes by their largest value so far, the parameter
 * by its range), in (0, 1] (default 0.1).
 */
maxStep: number, 
/**
 * Compute Floquet stability (default true).
 */
stability: boolean, 
/**
 * Time steps per period of Ω of the coarser of the two monodromy levels, in [16, 4096]
 * (default 128; the finer has twice as many; the error of the multipliers is three times
 * their difference, `harmonic::stability`).
 */
stabilitySteps: number, 
/**
 * Largest steps per period of Ω of the finest monodromy level while a multiplier lies
 * within its error of the unit circle, in [2 stabilitySteps, 8192] (default 1024).
 */
stabilityMaxSteps: number, 
/**
 * Most consecutive points of an Ω-periodic branch whose monodromy is skipped where the
 * verdict cannot change (`harmonic::schedule`: no fold or period doubling since the last
 * computed point, a decided verdict there, the complex pairs drifting too slowly to reach
 * the unit circle); such a point carries that verdict, with `maxMultiplier` null and
 * `stabilitySteps` 0. In [0, 64] (default 6; 0: the monodromy at every point).
 */
stabilitySkip: number, 
/**
 * Peak e2 displacements of P8, A2, B1, C per point (default true).
 */
outputs: boolean, 
/**
 * Return every point's Floquet multipliers (default true).
 */
multipliers: boolean, 
/**
 * Ω at which every solution on every branch is returned with its states over one period
 * (`frames`, for `configuration()`); absent: none. Only with `continuation: "omega"`.
 */
framesAt: number | null, 
/**
 * States per period in `frames`, in [1, 1000] (default 24).
 */
frameSamples: number, 
/**
 * Compare the asymptotic FRC (eq. 33, full basis) with the exact stable branch (default
 * true; Ω continuation only).
 */
compare: boolean, 
/**
 * Relative difference above which the asymptotic curve is marked (default 0.05), in (0, 1).
 */
tolerance: number, 
/**
 * Runaway bound on the balancer angles over the period, rad, in (0, 3.14] (default 1.5).
 */
maxAngle: number, 
/**
 * Re-solve the largest-amplitude point with H + 2 harmonics and report the change
 * (default true); under the unilateral law also the report of H against H + ΔH and N
 * against 2N on the amplitude and the smallest contact force at that point and at the
 * point with the most contact loss (`convergence.unilateral`).
 */
convergence: boolean, };
export type PeriodicParent = { 
/**
 * Branch index.
 */
branch: number, 
/**
 * Point index on it.
 */
index: number, };
export type PeriodicProgress = { 
/**
 * Branch being continued.
 */
branch: number, 
/**
 * Points on it so far.
 */
points: number, 
/**
 * Current Ω.
 */
bigOmega: number, 
/**
 * Current λ.
 */
lambda: number, 
/**
 * What is being computed: "start" (reaching the first point: Newton, load ramp, load
 * path, harmonic homotopy), "continuation" (a point was added) or "stability" (a monodromy
 * level of the current point; `stabilitySteps` its steps per base period).
 */
stage: string, 
/**
 * Steps per base period of the monodromy level just computed (stage "stability"), else 0.
 */
stabilitySteps: number, 
/**
 * Harmonics H of the branch's basis.
 */
harmonics: number, };
export type PeriodicResult = { 
/**
 * H.
 */
harmonics: number, 
/**
 * AFT samples per period of Ω.
 */
samples: number, 
/**
 * Mode of `amplitude`.
 */
mode: number, 
/**
 * Reported modes.
 */
modes: Array<number>, 
/**
 * Linear ω of `mode`.
 */
omegaMode: number, 
/**
 * The branches: 0 the Ω-periodic one, then the subharmonic ones.
 */
branches: Array<PeriodicBranch>, 
/**
 * Special points of every branch.
 */
specialPoints: Array<PeriodicSpecialPoint>, 
/**
 * Truncation check.
 */
convergence: Convergence | null, 
/**
 * Asymptotic vs exact.
 */
comparison: Comparison | null, 
/**
 * Solutions at `framesAt`.
 */
states: Array<PeriodicState>, 
/**
 * Subharmonic branches that could not be started (PD index and reason).
 */
notes: Array<string>, 
/**
 * Roller loads along the branches (parameter Ω or λ, that of the continuation).
 */
rollerLoads: RollerSummary, };
export type PeriodicSpecialKind = "LP" | "BP" | "PD" | "NS" | "LiftOff" | "Landing" | "Touch" | "Release";
export type PeriodicSpecialPoint = { 
/**
 * "LP" (fold), "BP" (branch point), "PD" (period doubling), "NS" (Neimark–Sacker);
 * under the unilateral law also "LiftOff" (the smallest contact force of `roller` over
 * the period reaches 0: contact lost over part of the period beyond it, in the
 * continuation's direction), "Landing" (the reverse), "Touch"/"Release" (its largest
 * force reaches 0: the roller released over the whole period on the side where it is < 0).
 */
kind: PeriodicSpecialKind, 
/**
 * Branch index.
 */
branch: number, 
/**
 * Point index on the branch (the special point is a point of the branch).
 */
index: number, 
/**
 * Ω.
 */
bigOmega: number, 
/**
 * λ.
 */
lambda: number, 
/**
 * Amplitude at Ω of `mode`.
 */
amplitude: number, 
/**
 * Amplitude at Ω/2 of `mode`.
 */
subAmplitude: number, 
/**
 * The roller (1–8, P1–P8) of a grazing point ("LiftOff", "Landing", "Touch",
 * "Release"; under `params.contact: "unilateral"`); absent for the others.
 */
roller?: number, };
export type PeriodicState = { 
/**
 * Branch it lies on.
 */
branch: number, 
/**
 * Ω (= framesAt).
 */
bigOmega: number, 
/**
 * λ.
 */
lambda: number, 
/**
 * Amplitude at Ω of `mode`.
 */
amplitude: number, 
/**
 * Stability of the nearest branch point.
 */
stable: boolean | null, 
/**
 * States x (DOF order) over one period of the branch's base frequency.
 */
frames: Array<Array<number>>, 
/**
 * Contact forces of the rollers over the period.
 */
rollers: RollerStats, };
export type Periodicity = { 
/**
 * d_m for m = 1 … (up to [`MAX_MULTIPLE`], fewer when fewer periods were run).
 */
differences: Array<number>, 
/**
 * The smallest period multiple m with d_m ≤ [`PERIODIC_TOL`] (1: T-periodic; 2: period
 * doubled); `None`: not periodic within the sections recorded.
 */
multiple: number | null, };
export type PointOutputs = { 
/**
 * P8.
 */
p8: Float64Array, 
/**
 * A2.
 */
a2: Float64Array, 
/**
 * B1.
 */
b1: Float64Array, 
/**
 * C.
 */
c: Float64Array, };
export type PrimaryConfigurationOptions = { 
/**
 * 1-based mode (default 1).
 */
mode: number, 
/**
 * Load λ (default 8.27e−3).
 */
lambda: number, 
/**
 * Force amplitude per roller F [kN] instead of `lambda` (issue 25: λ = F/f_c with
 * f_c = EI_hb/L_hb², `src/api/excitation.rs`), in [1e−6, 1e5]; absent: `lambda`.
 */
forceKn: number | null, 
/**
 * Rope-profile amplitude δ [mm]: refused by this call (the asymptotic theory takes the
 * roller loads as external forces; `src/api/excitation.rs`); use periodicResponse or
 * timeSweep.
 */
profileMm: number | null, 
/**
 * Damping scale ξ (default 1).
 */
xi: number, 
/**
 * Forcing frequency Ω (default 0.3623, Fig. 6e–f).
 */
bigOmega: number, 
/**
 * Samples over one period, in [4, 720] (default 48).
 */
samples: number, 
/**
 * Basis of Γ and of the second-order solution (default "full").
 */
basis: Basis, };
export type PrimaryConfigurationResult = { 
/**
 * Mode.
 */
mode: number, 
/**
 * Ω and σ = Ω − ω.
 */
bigOmega: number, 
/**
 * Detuning.
 */
sigma: number, 
/**
 * Point names.
 */
names: Array<string>, 
/**
 * Reference configuration.
 */
reference: Configuration, 
/**
 * Every steady state at Ω, ascending amplitude (three in the multistable range).
 */
states: Array<SteadyState>, };
export type PrimaryOptions = { 
/**
 * 1-based mode (default 1).
 */
mode: number, 
/**
 * Nondimensional load amplitude λ = F/f_c per roller (default 8.27e−3, paper §5.1).
 */
lambda: number, 
/**
 * Force amplitude per roller F [kN] instead of `lambda` (issue 25: λ = F/f_c with
 * f_c = EI_hb/L_hb², `src/api/excitation.rs`), in [1e−6, 1e5]; absent: `lambda`.
 */
forceKn: number | null, 
/**
 * Rope-profile amplitude δ [mm]: refused by this call (the asymptotic theory takes the
 * roller loads as external forces; `src/api/excitation.rs`); use periodicResponse or
 * timeSweep.
 */
profileMm: number | null, 
/**
 * Damping scale ξ ≥ 0 (C_m → ξ C_m, Fig. 7; default 1).
 */
xi: number, 
/**
 * Detuning window [σ_min, σ_max] (default ±0.06).
 */
sigma: [number, number], 
/**
 * Points per branch, in [8, 20000] (default 400).
 */
n: number, 
/**
 * Basis of Γ: "full" (default, paper §5) or "oneMode".
 */
basis: Basis, 
/**
 * Return the physical output amplitudes of P8, A2, B1, C (default true).
 */
outputs: boolean, };
export type PrimaryResult = { 
/**
 * Mode.
 */
mode: number, 
/**
 * Modulation data (ω, Γ, C_m, F).
 */
modulation: Modulation, 
/**
 * Modal force per unit λ: ψᵀ f0 for in-phase loads, the modulus of the complex modal
 * force under the travelling-wave load (`params.lPer > 0`).
 */
modalForcePerLambda: number, 
/**
 * Phase ε of the complex modal force [rad] (0 in phase): the response is
 * x1 = aψ cos(Ωt + ε − γ) with γ of `branches[].phase`.
 */
modalForcePhase: number, 
/**
 * Peak amplitude F/(ωC); `null` without damping (ξ = 0 or no damping in the parameters),
 * where the curve has no peak.
 */
aMax: number | null, 
/**
 * The branches.
 */
branches: Array<FrcBranch>, 
/**
 * Fold points.
 */
folds: Array<FoldPoint>, 
/**
 * Backbone σ = Γ a² over the plotted amplitudes.
 */
backboneSigma: Array<number>, 
/**
 * Backbone amplitudes.
 */
backboneA: Array<number>, 
/**
 * Roller loads along the FRC (with `outputs`): margins, where a roller first lifts off or
 * is overloaded (parameter Ω).
 */
rollerLoads: RollerSummary | null, };
export type Progress = { 
/**
 * Frequencies done so far (all directions).
 */
done: number, 
/**
 * Total frequencies.
 */
total: number, 
/**
 * Ω being (or just) integrated.
 */
bigOmega: number, 
/**
 * "up" or "down".
 */
direction: string, 
/**
 * Steps taken at this Ω so far (all of them when `point` is set).
 */
stepsDone: number, 
/**
 * Steps of the full protocol at this Ω (periods × stepsPerPeriod; an early stop ends sooner).
 */
stepsPlanned: number, 
/**
 * The point just finished, if any.
 */
point: SweepPoint | null, };
export type RatioReport = { 
/**
 * ω_s/ω_1 for s = 1..count.
 */
toFirst: Array<number>, 
/**
 * ω_s/ω_2 for s = 1..count.
 */
toSecond: Array<number>, 
/**
 * Relative tolerance used for flagging, |ratio/k − 1| ≤ tol.
 */
tolerance: number, 
/**
 * Flagged pairs with m ∈ {1, 2}.
 */
pairs: Array<Resonance>, };
export type Resonance = { 
/**
 * Lower mode m.
 */
m: number, 
/**
 * Higher mode n.
 */
n: number, 
/**
 * Integer k of the k:1 ratio (2 or 3).
 */
order: number, 
/**
 * ω_n / ω_m.
 */
ratio: number, 
/**
 * Detuning σ = ω_n − k ω_m.
 */
detuning: number, };
export type RollerLoadOptions = { 
/**
 * One state x (DOF order of `modal().dofs`, nondimensional; an Array or a Float64Array).
 */
x: ArrayLike<number> | null, 
/**
 * Several states: their forces, and the stats over all of them (as samples of one motion,
 * e.g. the frames of a period).
 */
xs: ArrayLike<number>[], 
/**
 * Several motions, each a list of states: the stats of each.
 */
states: ArrayLike<number>[][], };
export type RollerLoadResult = { 
/**
 * N_i,static [N].
 */
staticLoads: [number, number, number, number, number, number, number, number], 
/**
 * Allowable roller load [N].
 */
allowableLoad: number, 
/**
 * K_i f_c [N] per unit nondimensional deflection.
 */
stiffness: [number, number, number, number, number, number, number, number], 
/**
 * Index in x (0-based, DOF order) of the cable node under each roller: Δ_i = u_Pi·e2 − x[j].
 */
contactDofs: [number, number, number, number, number, number, number, number], 
/**
 * N_i of `x` [N].
 */
forces: [number, number, number, number, number, number, number, number] | null, 
/**
 * Δ_i of `x` (nondimensional).
 */
deflections: [number, number, number, number, number, number, number, number] | null, 
/**
 * N_i of each state of `xs` [N].
 */
forcesXs: Array<[number, number, number, number, number, number, number, number]>, 
/**
 * Stats over the states of `xs` (null without `xs`).
 */
stats: RollerStats | null, 
/**
 * Stats of each motion of `states`.
 */
motions: Array<RollerStats>, };
export type RollerSeries = { 
/**
 * Smallest N_i over the period per point [N] (8 per point, P1..P8).
 */
min: (Float64Array | number[])[], 
/**
 * Largest N_i per point [N].
 */
max: (Float64Array | number[])[], 
/**
 * Smallest lift-off margin min N_i / N_i,static over the rollers, per point
 * (Float64Array in `primaryResonance`, an Array elsewhere).
 */
margin: Float64Array | number[], 
/**
 * Its roller (1-based), per point.
 */
criticalRoller: Array<number>, 
/**
 * Largest max N_i / allowable load, per point.
 */
loadRatio: Float64Array | number[], 
/**
 * Within the model (no roller lifts off), per point.
 */
valid: Array<boolean>, };
export type RollerStats = { 
/**
 * Smallest N_i over the response [N].
 */
min: [number, number, number, number, number, number, number, number], 
/**
 * Largest N_i [N].
 */
max: [number, number, number, number, number, number, number, number], 
/**
 * (max − min)/2 [N].
 */
amplitude: [number, number, number, number, number, number, number, number], 
/**
 * Lift-off margin min N_i / N_i,static per roller (≤ 0: the rope leaves the roller).
 */
margin: [number, number, number, number, number, number, number, number], 
/**
 * max N_i / allowable load per roller (> 1: overloaded).
 */
loadRatio: [number, number, number, number, number, number, number, number], 
/**
 * Smallest margin over the rollers.
 */
minMargin: number, 
/**
 * Roller (1-based, P1..P8) of the smallest margin.
 */
criticalRoller: number, 
/**
 * Largest load ratio over the rollers.
 */
maxLoadRatio: number, 
/**
 * Roller (1-based) of the largest load ratio.
 */
mostLoadedRoller: number, 
/**
 * Some roller's force reaches zero: the state is outside the model (bilateral springs).
 */
liftsOff: boolean, 
/**
 * Some roller's force exceeds the allowable load.
 */
overloaded: boolean, };
export type RollerSummary = { 
/**
 * What `param` is: "bigOmega" or "lambda".
 */
parameter: string, 
/**
 * N_i,static [N].
 */
staticLoads: [number, number, number, number, number, number, number, number], 
/**
 * Allowable roller load [N].
 */
allowableLoad: number, 
/**
 * K_i f_c [N]: contact force per unit nondimensional deflection.
 */
stiffness: [number, number, number, number, number, number, number, number], 
/**
 * Smallest margin over every point (null for a result without points).
 */
minMargin: Extreme | null, 
/**
 * Smallest margin over the stable points.
 */
minMarginStable: Extreme | null, 
/**
 * Largest load ratio over every point.
 */
maxLoadRatio: Extreme | null, 
/**
 * Every crossing of margin 0 or load ratio 1 along the branches.
 */
failures: Array<Failure>, 
/**
 * The lift-off met first as the parameter rises.
 */
firstLiftOff: Failure | null, 
/**
 * The overload met first as the parameter rises.
 */
firstOverload: Failure | null, 
/**
 * Points outside the model (a roller lifts off).
 */
invalidPoints: number, 
/**
 * Stable points outside the model.
 */
invalidStablePoints: number, };
export type Saturation = { 
/**
 * Saturated amplitude of the excited mode n on the two-mode branch, `sqrt(ν_m² + ¼C_m²)/|k_m|`.
 */
anSaturated: number, 
/**
 * Load at which the single-mode response reaches it (loses stability) at this σ1.
 */
lambdaStar: number, 
/**
 * Amplitudes a_m of the two-mode solutions at this λ (0, 1 or 2 of them), ascending.
 */
amTwoMode: Array<number>, 
/**
 * Amplitude a_n of the single-mode solution at this λ.
 */
anSingleMode: number, };
export type ServiceExcitation = { 
/**
 * Force amplitude per roller [kN].
 */
forceKn: number, 
/**
 * λ = F / f_c.
 */
lambda: number, 
/**
 * Cable speed [m/s].
 */
speedMs: number, 
/**
 * The same in km/h.
 */
speedKmh: number, 
/**
 * Interwire distance L_per [m] (`params.lPer`).
 */
lPer: number, 
/**
 * Ω = 2π V_c t_c / L_per.
 */
omega: number, 
/**
 * Excitation frequency V_c / L_per [Hz].
 */
freqHz: number, 
/**
 * The mode (1-based) whose natural frequency is nearest to Ω (for the views that study one
 * mode).
 */
nearestMode: number, 
/**
 * Every assumed input, with its source or marked as an assumption.
 */
assumptions: Array<string>, };
export type Shares = "equal" | "pitch";
export type SpecialKind = "LP" | "BP" | "HB";
export type StartKind = "rest" | "loadRamp" | "loadPath" | "harmonics" | "given" | "window" | "switch";
export type StaticLoads = { 
/**
 * Total deflection angle β of the rope over the battery [rad], in [1e−4, 1.5].
 */
deflectionAngle: number, 
/**
 * Shares of β per roller (default equal).
 */
shares: Shares, 
/**
 * Static load of each roller P1..P8 [N], each in [1, 1e8]; when given it replaces β.
 */
perRoller: [number, number, number, number, number, number, number, number] | null, 
/**
 * Allowable load of one roller (lining / bearing) [N], in [1, 1e9].
 */
allowableLoad: number, };
export type SteadyState = { 
/**
 * Modal amplitude a.
 */
a: number, 
/**
 * Phase γ of eq. (32) (response lags the load by −γ).
 */
phase: number, 
/**
 * Phase ε of the complex modal force (`crate::model::load`; 0 for in-phase loads): the
 * frames' τ is `Ωt + ε − γ`, i.e. x1 = aψ cos(Ωt + ε − γ) in the time of the roller loads.
 */
forcePhase: number, 
/**
 * Stability (Jacobian of eq. 32).
 */
stable: boolean, 
/**
 * Configurations at τ = 2πk/samples over one period, x(τ) = aψ cos τ + ½a² X21 cos 2τ + ¼a² X22.
 */
frames: Array<Configuration>, 
/**
 * Largest displacement of any point over the period [m].
 */
maxDisplacement: number, 
/**
 * Contact forces of the rollers over the period (x1 + x2, parabola-refined extremes).
 */
rollers: RollerStats, };
export type Stop = "rangeEnd" | "branchPoint" | "loop" | "runaway" | "maxSteps" | "stepTooSmall";
export type StopSeries = { 
/**
 * Stop engagements per period, per point and hinge.
 */
impactsPerPeriod: Array<[number, number, number, number, number, number, number]>, 
/**
 * Largest stop moment [kN m] over the period, per point and hinge (0: not engaged).
 */
peakMomentKnm: Array<[number, number, number, number, number, number, number]>, };
export type Stops = { 
/**
 * Stops on (default false, see above); false: the balancers rotate freely beyond any
 * angle.
 */
enabled: boolean, 
/**
 * Travel θ_s of the hinges A1..A4, B1, B2, C before the buffer touches [rad], each in
 * [0.001, 1.5].
 */
angle: [number, number, number, number, number, number, number], 
/**
 * Buffer stiffness k_s per hinge [N·m/rad], each in [1, 1e12].
 */
stiffness: [number, number, number, number, number, number, number], 
/**
 * Buffer damping c_s per hinge, active only while engaged [N·m·s/rad], each 0 or in
 * [1e−9, 1e9] (default 0).
 */
damping: [number, number, number, number, number, number, number], };
export type SweepLoad = "rollers" | "inPhase" | "travelling" | "mode";
export type SweepPoint = { 
/**
 * Ω.
 */
bigOmega: number, 
/**
 * First-harmonic amplitude of the modal coordinate of the chosen mode.
 */
modalAmplitude: number, 
/**
 * Peak |u·e2| of P8, A2, B1, C over the window (nondimensional).
 */
p8: number, 
/**
 * A2.
 */
a2: number, 
/**
 * B1.
 */
b1: number, 
/**
 * C.
 */
c: number, 
/**
 * Periods integrated at this Ω.
 */
periods: number, 
/**
 * Steps taken at this Ω.
 */
steps: number, 
/**
 * Newton iterations at this Ω.
 */
newtonIterations: number, 
/**
 * Half steps taken at this Ω where a full step's Newton iteration failed (0 when every
 * step converged at Δt).
 */
substeps: number, 
/**
 * States x (nondimensional, DOF order) over the last period at the frequency nearest to
 * [`SweepOptions::frames_at`], evenly spaced in time; empty elsewhere. Positions for
 * drawing: `api::configuration` with `xs` = these states.
 */
frames: Array<Array<number>>, 
/**
 * Smallest contact deflection Δ_i of each roller over the measurement window
 * (nondimensional; [`crate::model::System::contact_deflections`], local extremes refined by
 * a parabola): the contact forces follow as N_i,static + K_i f_c Δ_i
 * ([`crate::loads::contact`]).
 */
contactMin: [number, number, number, number, number, number, number, number], 
/**
 * Largest Δ_i over the window.
 */
contactMax: [number, number, number, number, number, number, number, number], 
/**
 * Contact and end-stop events over the window, in physical units ([`ContactReport`]).
 */
events: ContactReport, 
/**
 * Periodicity of the final motion at this Ω from its Poincaré sections (issue 26,
 * [`super::poincare`]): the relative differences of the last period-end state from the
 * 1st … 8th before it and the smallest period multiple within 1 %.
 */
periodicity: Periodicity, 
/**
 * Set when the final motion is not T-periodic: "not periodic after 500 periods: Poincaré
 * differences …" (an irregular motion: its amplitudes are not a steady state) or
 * "period-2 response …" ([`Periodicity::note`]).
 */
note: string | null, };
export type SweepRollerLoads = { 
/**
 * Per up point.
 */
up: RollerSeries, 
/**
 * Per down point.
 */
down: RollerSeries, 
/**
 * Summary (branch 0 = up, 1 = down; parameter Ω; stability unknown: null).
 */
summary: RollerSummary, };
export type TimeSweepOptions = { 
/**
 * Ω range [min, max] (default [0.30, 0.40], around ω1).
 */
omega: [number, number], 
/**
 * Number of frequencies, in [1, 2000] (default 60).
 */
n: number, 
/**
 * "up", "down" or "both" (default "both").
 */
direction: Direction, 
/**
 * Periods per frequency, in [1, 100000] (paper: 500).
 */
periods: number, 
/**
 * Steps per period, in [8, 10000] (paper: 40).
 */
stepsPerPeriod: number, 
/**
 * Load amplitude λ (default 8.27e−3).
 */
lambda: number, 
/**
 * Force amplitude per roller F [kN] instead of `lambda` (issue 25: λ = F/f_c with
 * f_c = EI_hb/L_hb², `src/api/excitation.rs`), in [1e−6, 1e5]; absent: `lambda`.
 */
forceKn: number | null, 
/**
 * Rope-profile amplitude δ [mm] instead of `lambda` (issue 25, `src/api/excitation.rs`):
 * `N_i = N_i,static + K_i f_c (Δ_i + δ cos(Ωt − φ_i))` inside the unilateral clip, in
 * [1e−6, 100] (plausible 0.01–0.5); λ then stands for δ/L_hb. Absent: `lambda`.
 */
profileMm: number | null, 
/**
 * ρ∞ of generalized-α, in [0, 1] (default 0.8).
 */
rhoInf: number, 
/**
 * Periods of the steady-state window (default 10).
 */
measurePeriods: number, 
/**
 * Early stop on the block-to-block change of the modal amplitude (e.g. 1e−4); absent or
 * null: the paper protocol (all periods).
 */
earlyStop: number | null, 
/**
 * 1-based mode whose modal amplitude is reported (default 1).
 */
mode: number, 
/**
 * Ω inside `omega` at which (at the nearest grid frequency, in each direction) the states
 * over the last period are returned as `frames` (Fig. 6e–f from the sweeps; positions by
 * `configuration(params, { xs: frames })`); absent: none.
 */
framesAt: number | null, 
/**
 * Number of frames over that period, in [1, 1000] (default 24).
 */
frameSamples: number, 
/**
 * Where the load acts: "rollers" (default), "inPhase", "travelling" or "mode" (see
 * [`SweepLoad`]).
 */
load: SweepLoad, };
export type TimeSweepResult = { 
/**
 * Roller loads of the up points (branch 0) and down points (branch 1).
 */
rollerLoads: SweepRollerLoads, 
/**
 * Points of the upward sweep, in the order integrated.
 */
up: Array<SweepPoint>, 
/**
 * Points of the downward sweep, in the order integrated.
 */
down: Array<SweepPoint>, 
/**
 * Total steps.
 */
steps: number, 
/**
 * Total Newton iterations.
 */
newtonIterations: number, 
/**
 * Iteration-matrix rebuilds.
 */
refreshes: number, 
/**
 * Half steps after Newton failures, in total.
 */
substeps: number, };
export type TongueOptions = { 
/**
 * 1-based lower mode m of the 2:1 pair (default 1).
 */
m: number, 
/**
 * 1-based upper mode n ≈ 2m (default 3).
 */
n: number, 
/**
 * Ω window (default: from min(ω_n, 2ω_m) − 0.02 to max(ω_n, 2ω_m) + 0.02).
 */
omega: [number, number] | null, 
/**
 * Frequencies of the scan, in [2, 200] (default 13).
 */
points: number, 
/**
 * Golden-section steps refining the tip, in [0, 40] (default 8).
 */
refine: number, 
/**
 * λ range searched (default [1e−5, 0.05]), 0 < min < max.
 */
lambdaRange: [number, number], 
/**
 * Highest harmonic H of Ω, in [1, 25] (default 7).
 */
harmonics: number, 
/**
 * Damping scale ξ: 0 or in [1e−6, 100] (default 1).
 */
xi: number, 
/**
 * "rollers" (default) or "mode" (the generalized force on mode n only).
 */
load: SweepLoad, 
/**
 * Step cap of each force-response continuation, in [2, 5000] (default 150).
 */
maxSteps: number, };
export type TongueProgress = { 
/**
 * Done.
 */
done: number, 
/**
 * Total (grid and refinement).
 */
total: number, };
export type TongueResult = { 
/**
 * ω_m, ω_n and σ2 = ω_n − 2ω_m of the model.
 */
omegaM: number, 
/**
 * ω_n.
 */
omegaN: number, 
/**
 * σ2.
 */
sigma2: number, 
/**
 * Scan frequencies.
 */
bigOmega: Array<number>, 
/**
 * Exact threshold: λ of the first period doubling of the force response at each Ω (null:
 * none in the range).
 */
lambda: Array<number | null>, 
/**
 * Modal amplitude of n at Ω at each threshold.
 */
amplitudeN: Array<number | null>, 
/**
 * Exact tip (refined).
 */
tip: TongueTip | null, 
/**
 * Asymptotic threshold λ*(σ1 = Ω − ω_n) of the 2:1 modulation equations at the same Ω
 * (the single-mode solution's loss of stability, `TwoToOne::saturation`; null where the
 * coefficients give none).
 */
lambdaStar: Array<number | null>, 
/**
 * Asymptotic tip: the smallest λ* on a 2001-point grid of the window.
 */
asymptoticTip: TongueTip, 
/**
 * Exact tip λ over the asymptotic tip λ.
 */
ratio: number | null, 
/**
 * Force-response continuations run.
 */
evaluations: number, };
export type TongueTip = { 
/**
 * Ω.
 */
bigOmega: number, 
/**
 * λ.
 */
lambda: number, 
/**
 * Modal amplitude of n at Ω there (exact tip; the single-mode amplitude for the
 * asymptotic one).
 */
amplitudeN: number, };
export type UnilateralConvergence = { 
/**
 * ΔH of the harmonics check ([`UNILATERAL_HARMONICS_STEP`]).
 */
harmonicsStep: number, 
/**
 * Relative change below which a point is converged (0.005).
 */
tolerance: number, 
/**
 * The points checked: the largest amplitude (the same point as the H + 2 check), and the
 * point of branch 0 with the most contact loss (the most negative smallest unclipped
 * contact force) farther than 2 % of the range from its special points, if any point
 * loses contact.
 */
points: Array<DiscretizationCheck>, 
/**
 * Every point converged (false if one is not, or could not be re-solved).
 */
converged: boolean, };
export type Verdict = "stable" | "unstable" | "undecided";
