//! `periodicResponse(params, options, onProgress)`: the exact model's periodic responses by
//! harmonic balance ([`crate::harmonic`]) — branches in Ω or λ with Floquet stability and
//! bifurcations, the Ω/2 subharmonic branches born at period doublings, the physical outputs,
//! the truncation's convergence, and the asymptotic primary-resonance curve (eq. 33) against
//! the exact stable branches. (The instability tongue, which runs on the same branches, is
//! [`super::tongue`].)

use super::{check_mode, finite_opt, one, one_f, prepare, ApiError, SweepLoad};
use crate::harmonic::branch::{continue_branch, BranchError, BranchOptions, HbBranch, LoadPathEnd, SpecialKind, StabilityMethod, Start};
use crate::harmonic::battery_unilateral::UnilateralBatteryModel;
use crate::harmonic::model::{BatteryLoad, BatteryModel, HbModel};
use crate::harmonic::convergence::{discretization_runs, samples_for, Discretized};
use crate::harmonic::unilateral::{contact_samples, lift_off_margin};
use crate::harmonic::outputs::{frames, full_coefficients, solution_outputs};
use crate::harmonic::problem::{solve_fixed, Free};
use crate::harmonic::residual::Hb;
use crate::continuation::problem::ArcStop;
use crate::harmonic::stability::MonodromyOptions;
use crate::harmonic::switching::{follow_subharmonic, SwitchError};
use crate::model::Params;
use nalgebra::DVector;
use crate::text::{num, pair};
use serde::{Deserialize, Serialize};

/// Which parameter a branch follows.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "camelCase")]
pub enum Continuation {
    /// Ω over `omega` at fixed λ (frequency response).
    #[default]
    Omega,
    /// λ over `lambdaRange` at fixed Ω = `bigOmega` (force response).
    Lambda,
}

/// Options of [`periodic_response`] (nondimensional Ω and λ).
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct PeriodicOptions {
    /// 1-based mode whose modal amplitude is the main output (and the mode forced by
    /// `load: "mode"`); default 1.
    #[serde(default = "one")]
    pub mode: usize,
    /// 1-based modes whose modal amplitudes are reported (default: `[mode]`), at most 30.
    #[serde(default)]
    pub modes: Option<Vec<usize>>,
    /// Load amplitude λ per roller for `continuation: "omega"` (default 8.27e−3), > 0; with
    /// `compare` (the default) also within the asymptotic calls' [1e−300, 1000] (checked
    /// before any computation).
    #[serde(default = "default_lambda")]
    pub lambda: f64,
    /// Force amplitude per roller F [kN] instead of `lambda` (issue 25: λ = F/f_c with
    /// f_c = EI_hb/L_hb², `src/api/excitation.rs`), in [1e−6, 1e5]; absent: `lambda`.
    #[serde(default)]
    pub force_kn: Option<f64>,
    /// Rope-profile amplitude δ [mm] instead of `lambda` (issue 25, `src/api/excitation.rs`):
    /// `N_i = N_i,static + K_i f_c (Δ_i + δ cos(Ωt − φ_i))` inside the unilateral clip, in
    /// [1e−6, 100] (plausible 0.01–0.5); λ then stands for δ/L_hb. Absent: `lambda`.
    #[serde(default)]
    pub profile_mm: Option<f64>,
    /// Damping scale ξ: 0 or in [1e−6, 100] (every Rayleigh coefficient d_l → ξ d_l; C_m → ξ C_m
    /// as in Fig. 7); default 1.
    #[serde(default = "one_f")]
    pub xi: f64,
    /// Ω window [min, max] for `continuation: "omega"` (default [0.30, 0.40]).
    #[serde(default = "default_omega")]
    pub omega: [f64; 2],
    /// Highest harmonic H of Ω: in [1, 25] under `params.contact: "bilateral"` (default 7:
    /// converged to 0.1 % in amplitude on the default case, README), in [1, 40] under
    /// "unilateral" (default [`UNILATERAL_HARMONICS`] = 7, the best affordable by measurement
    /// and not converged beyond lift-off, docs/VALIDATION.md "Convergence in H and N under
    /// unilateral contact"); the Ω/2 branches use 2H harmonics of
    /// Ω/2 (the same resolution).
    #[serde(default)]
    pub harmonics: Option<usize>,
    /// AFT time samples per period of Ω: in [2H + 2, 512] under the bilateral law (default
    /// 4H + 4), in [2H + 2, 4096] under the unilateral one (default
    /// max([`UNILATERAL_SAMPLES`], 4H + 4)).
    #[serde(default)]
    pub samples: Option<usize>,
    /// 1: Ω-periodic responses only; 2 (default): also the Ω/2 subharmonic branches that
    /// bifurcate at period doublings (base frequency Ω/2).
    #[serde(default = "two")]
    pub subharmonic: usize,
    /// "rollers" (default): the parameters' roller loads (λ cos Ωt e2 at each roller for
    /// `params.lPer = 0`, the travelling wave λ cos(Ωt − 2π s_i/L_per) e2 otherwise) through the
    /// exact kinematics; "inPhase", "travelling": that load whatever `params.lPer` (see
    /// [`SweepLoad`]); "mode": the generalized force λ cos Ωt M0 ψ_m |ψ_mᵀ B(0)|, which forces
    /// mode m only.
    #[serde(default)]
    pub load: SweepLoad,
    /// "omega" (default) or "lambda".
    #[serde(default)]
    pub continuation: Continuation,
    /// Ω of a λ continuation (default ω of `mode`).
    #[serde(default)]
    pub big_omega: Option<f64>,
    /// λ range of a λ continuation (default [1e−4, 3e−2]: beyond, the Ω ≈ ω3 response reaches
    /// balancer rotations of 0.5 rad and its branch folds many times), 0 < min < max.
    #[serde(default = "default_lambda_range")]
    pub lambda_range: [f64; 2],
    /// Step cap per branch, in [2, 5000] (default 400).
    #[serde(default = "default_max_steps")]
    pub max_steps: usize,
    /// Largest step (scaled arclength: amplitudes by their largest value so far, the parameter
    /// by its range), in (0, 1] (default 0.1).
    #[serde(default = "default_max_step")]
    pub max_step: f64,
    /// Compute Floquet stability (default true).
    #[serde(default = "yes")]
    pub stability: bool,
    /// Time steps per period of Ω of the coarser of the two monodromy levels, in [16, 4096]
    /// (default 128; the finer has twice as many; the error of the multipliers is three times
    /// their difference, `harmonic::stability`).
    #[serde(default = "default_stab_steps")]
    pub stability_steps: usize,
    /// Largest steps per period of Ω of the finest monodromy level while a multiplier lies
    /// within its error of the unit circle, in [2 stabilitySteps, 8192] (default 1024).
    #[serde(default = "default_stab_max_steps")]
    pub stability_max_steps: usize,
    /// Most consecutive points of an Ω-periodic branch whose monodromy is skipped where the
    /// verdict cannot change (`harmonic::schedule`: no fold or period doubling since the last
    /// computed point, a decided verdict there, the complex pairs drifting too slowly to reach
    /// the unit circle); such a point carries that verdict, with `maxMultiplier` null and
    /// `stabilitySteps` 0. In [0, 64] (default 6; 0: the monodromy at every point).
    #[serde(default = "default_stab_skip")]
    pub stability_skip: usize,
    /// Peak e2 displacements of P8, A2, B1, C per point (default true).
    #[serde(default = "yes")]
    pub outputs: bool,
    /// Return every point's Floquet multipliers (default true).
    #[serde(default = "yes")]
    pub multipliers: bool,
    /// Ω at which every solution on every branch is returned with its states over one period
    /// (`frames`, for `configuration()`); absent: none. Only with `continuation: "omega"`.
    #[serde(default)]
    pub frames_at: Option<f64>,
    /// States per period in `frames`, in [1, 1000] (default 24).
    #[serde(default = "default_frame_samples")]
    pub frame_samples: usize,
    /// Compare the asymptotic FRC (eq. 33, full basis) with the exact stable branch (default
    /// true; Ω continuation only).
    #[serde(default = "yes")]
    pub compare: bool,
    /// Relative difference above which the asymptotic curve is marked (default 0.05), in (0, 1).
    #[serde(default = "default_tolerance")]
    pub tolerance: f64,
    /// Runaway bound on the balancer angles over the period, rad, in (0, 3.14] (default 1.5).
    #[serde(default = "default_max_angle")]
    pub max_angle: f64,
    /// Re-solve the largest-amplitude point with H + 2 harmonics and report the change
    /// (default true); under the unilateral law also the report of H against H + ΔH and N
    /// against 2N on the amplitude and the smallest contact force at that point and at the
    /// point with the most contact loss (`convergence.unilateral`).
    #[serde(default = "yes")]
    pub convergence: bool,
}

fn two() -> usize {
    2
}
fn yes() -> bool {
    true
}
fn default_lambda() -> f64 {
    8.27e-3
}
fn default_omega() -> [f64; 2] {
    [0.30, 0.40]
}
/// The default H of the bilateral law (7: converged to 0.1 % in amplitude on the default case).
pub const BILATERAL_HARMONICS: usize = 7;

pub(super) fn default_h() -> usize {
    BILATERAL_HARMONICS
}
fn default_lambda_range() -> [f64; 2] {
    [1e-4, 3e-2]
}
fn default_max_steps() -> usize {
    400
}
fn default_max_step() -> f64 {
    0.1
}
fn default_stab_steps() -> usize {
    128
}
fn default_stab_max_steps() -> usize {
    1024
}
fn default_stab_skip() -> usize {
    6
}
fn default_frame_samples() -> usize {
    24
}
fn default_tolerance() -> f64 {
    0.05
}
fn default_max_angle() -> f64 {
    1.5
}

impl Default for PeriodicOptions {
    /// The defaults of every field (as an empty options object gets them).
    fn default() -> Self {
        PeriodicOptions {
        mode: 1,
        modes: None,
        lambda: default_lambda(),
        force_kn: None,
        profile_mm: None,
        xi: 1.0,
        omega: default_omega(),
        harmonics: None,
        samples: None,
        subharmonic: 2,
        load: SweepLoad::Rollers,
        continuation: Continuation::Omega,
        big_omega: None,
        lambda_range: default_lambda_range(),
        max_steps: default_max_steps(),
        max_step: default_max_step(),
        stability: true,
        stability_steps: default_stab_steps(),
        stability_max_steps: default_stab_max_steps(),
        stability_skip: default_stab_skip(),
        outputs: true,
        multipliers: true,
        frames_at: None,
        frame_samples: default_frame_samples(),
        compare: true,
        tolerance: default_tolerance(),
        max_angle: default_max_angle(),
        convergence: true,
        }
    }
}

/// A parent reference: the special point a branch bifurcated from.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct PeriodicParent {
    /// Branch index.
    pub branch: usize,
    /// Point index on it.
    pub index: usize,
}

/// One branch of periodic solutions.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct PeriodicBranch {
    /// "periodic" (period of Ω) or "subharmonic" (period of Ω/2).
    pub kind: String,
    /// ν: base frequency Ω/ν of its harmonics.
    pub nu: usize,
    /// The period doubling it starts from (subharmonic branches).
    pub parent: Option<PeriodicParent>,
    /// Ω per point.
    #[cfg_attr(test, ts(type = "Float64Array"))]
    pub big_omega: Vec<f64>,
    /// λ per point.
    #[cfg_attr(test, ts(type = "Float64Array"))]
    pub lambda: Vec<f64>,
    /// Amplitude at Ω of the modal coordinate of `mode` (ψᵀM0x; the sweep's a_m).
    #[cfg_attr(test, ts(type = "Float64Array"))]
    pub amplitude: Vec<f64>,
    /// Per reported mode (order of `modes`): its amplitude at Ω.
    #[cfg_attr(test, ts(type = "Float64Array[]"))]
    pub amplitudes: Vec<Vec<f64>>,
    /// Per reported mode: its amplitude at Ω/2 (zero on Ω-periodic branches).
    #[cfg_attr(test, ts(type = "Float64Array[]"))]
    pub sub_amplitudes: Vec<Vec<f64>>,
    /// Harmonic content of `mode` per point: amplitude at each harmonic k = 0..=H_b of Ω/ν.
    #[cfg_attr(test, ts(type = "Float64Array[]"))]
    pub harmonic_content: Vec<Vec<f64>>,
    /// Peak |u·e2| over the period (nondimensional) of P8, A2, B1, C (with `outputs`).
    pub outputs: Option<super::PointOutputs>,
    /// Largest |balancer angle| over the period (rad).
    #[cfg_attr(test, ts(type = "Float64Array"))]
    pub max_angle: Vec<f64>,
    /// Top-harmonic share of the angles (truncation indicator, module doc of
    /// `harmonic::outputs`).
    #[cfg_attr(test, ts(type = "Float64Array"))]
    pub top_share: Vec<f64>,
    /// Contact forces of the rollers per point (exact state over the period).
    pub rollers: super::loads::RollerSeries,
    /// End-stop engagement per point from the solution's time samples (issue 26; only with
    /// `params.stops.enabled`, null otherwise): per hinge A1..A4, B1, B2, C the impacts per
    /// period and the peak stop moment [kN m] (`harmonic::stop_events`).
    pub stops: Option<StopSeries>,
    /// Contact events per point and roller over the period (the definitions of timeSweep's
    /// `events`; under the bilateral law those of the unclipped force).
    pub contact: ContactSeries,
    /// Stable per point: true if every |ρ| < 1 − error, false if one |ρ| > 1 + error, null
    /// when undecided (a multiplier within its error of the unit circle: a bifurcation point,
    /// or the step cap; or `verdictConflict`) or without stability. At a point whose monodromy
    /// was skipped (`stabilitySteps` 0 there, see `stabilitySkip`), the last computed point's.
    pub stable: Vec<Option<bool>>,
    /// Verdict per point: "stable", "unstable" or "undecided" (null without stability); the
    /// same as `stable` in words.
    pub verdict: Vec<Option<crate::harmonic::stability::Verdict>>,
    /// Per point: the monodromy's count of real multipliers beyond +1 contradicts the sign of
    /// the harmonic-balance determinant det ∂R/∂Q even at `stabilityMaxSteps`, or the point is
    /// a located fold or branch point (`harmonic::stability`, "The determinant count"): its
    /// verdict is "undecided" unless a complex or negative multiplier lies beyond 1 + error
    /// (false without stability and where the monodromy was skipped).
    pub verdict_conflict: Vec<bool>,
    /// Largest |ρ| of the monodromy multipliers per point (null without stability, and where
    /// the monodromy was skipped: `stabilitySkip`).
    pub max_multiplier: Vec<Option<f64>>,
    /// Estimated error of the multipliers near the unit circle (and of `maxMultiplier`) per
    /// point: the difference between two monodromy resolutions (null without stability).
    pub multiplier_error: Vec<Option<f64>>,
    /// Steps per base period of the finest monodromy level per point (0 without stability, and
    /// where the monodromy was skipped: `stabilitySkip`).
    pub stability_steps: Vec<usize>,
    /// How the first point was reached: "rest" (Newton from rest), "loadRamp", "loadPath"
    /// (the force response at the first Ω), "harmonics" (from H = 1, 3, … up), "window" (from inside the window back to its first Ω), "switch" (a
    /// branch from a period doubling).
    pub start: crate::harmonic::branch::StartKind,
    /// Multipliers per point as [re, im] pairs (with `multipliers`).
    #[cfg_attr(test, ts(type = "Float64Array[] | null"))]
    pub multipliers: Option<Vec<Vec<[f64; 2]>>>,
    /// Newton iterations of each point's corrector.
    pub iterations: Vec<usize>,
    /// ‖R‖∞ per point.
    #[cfg_attr(test, ts(type = "Float64Array"))]
    pub residual: Vec<f64>,
    /// Why the branch ended: rangeEnd, maxSteps, stepTooSmall, runaway, loop, observer
    /// (returned to the Ω-periodic branch), cancelled.
    pub stop: crate::continuation::arclength::ArcStop,
    /// Accepted steps.
    pub steps: usize,
    /// Rejected steps.
    pub rejected: usize,
    /// Jacobian evaluations.
    pub jacobians: usize,
}

/// End-stop engagement along a branch (per point, per hinge A1..A4, B1, B2, C).
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Default, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct StopSeries {
    /// Stop engagements per period, per point and hinge.
    pub impacts_per_period: Vec<[usize; 7]>,
    /// Largest stop moment [kN m] over the period, per point and hinge (0: not engaged).
    pub peak_moment_knm: Vec<[f64; 7]>,
}

/// Per point of a branch, per roller P1..P8: the contact over the period of the exact
/// periodic state, from [`CONTACT_SAMPLES`]·ν instants per base period with the definitions of
/// timeSweep's `events` ([`crate::integrator::generalized_alpha::EventStats::of_periodic`],
/// [`crate::integrator::sweep::ContactReport`]).
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Default, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct ContactSeries {
    /// Fraction of the period each roller is in contact (N_i ≥ 0), in [0, 1] (8 per point).
    #[cfg_attr(test, ts(type = "Float64Array[]"))]
    pub contact_fraction: Vec<[f64; 8]>,
    /// Largest separation gap of each roller from the rope beyond the unloaded lining [mm]
    /// (the negative part of `N_i,static/k_i + L Δ_i`; 0 while in contact).
    #[cfg_attr(test, ts(type = "Float64Array[]"))]
    pub max_gap_mm: Vec<[f64; 8]>,
    /// Largest contact force N_i [kN] in the contact phases that begin with a landing (0: the
    /// roller does not leave the rope).
    #[cfg_attr(test, ts(type = "Float64Array[]"))]
    pub landing_force_kn: Vec<[f64; 8]>,
    /// Smallest contact force over the period and the rollers [kN] (the law's: 0 where a
    /// roller is lifted under the unilateral law, the unclipped value under the bilateral one).
    #[cfg_attr(test, ts(type = "Float64Array"))]
    pub min_force_kn: Vec<f64>,
    /// Its roller (1–8).
    pub min_force_roller: Vec<usize>,
}

/// Instants per base period of the per-point contact events ([`ContactSeries`]).
pub const CONTACT_SAMPLES: usize = 512;

impl ContactSeries {
    /// Appends the point with full coefficients `x` (H harmonics of Ω/ν) at (Ω, λ), and its
    /// roller stats `st` (for the smallest force).
    #[allow(clippy::too_many_arguments)]
    fn push(&mut self, sys: &crate::model::System, h: usize, x: &[f64], big_omega: f64, lambda: f64, nu: usize, st: &crate::loads::RollerStats) {
        let n = sys.n;
        let k = CONTACT_SAMPLES * nu;
        let wb = big_omega / nu as f64;
        let samples: Vec<(Vec<f64>, Vec<f64>, [f64; 8])> = (0..k)
            .map(|j| {
                let tau = 2.0 * std::f64::consts::PI * j as f64 / k as f64;
                let (mut xs, mut vs) = (vec![0.0; n], vec![0.0; n]);
                crate::harmonic::basis::eval_coefficients(h, x, n, tau, 0, &mut xs);
                crate::harmonic::basis::eval_coefficients(h, x, n, tau, 1, &mut vs);
                vs.iter_mut().for_each(|v| *v *= wb);
                // t = τ/ω_b: the roller values (profile offsets) at Ωt = ν τ
                let f = sys.roller_loads(lambda, big_omega, tau / wb);
                (xs, vs, f)
            })
            .collect();
        let e = crate::integrator::generalized_alpha::EventStats::of_periodic(sys, 2.0 * std::f64::consts::PI / wb, &samples);
        let r = crate::integrator::sweep::ContactReport::of(sys, &e, 1);
        self.contact_fraction.push(r.contact_fraction);
        self.max_gap_mm.push(r.max_gap_mm);
        self.landing_force_kn.push(r.landing_force_kn);
        let (i, v) = st.min.iter().enumerate().fold((0, f64::INFINITY), |b, (i, &v)| if v < b.1 { (i, v) } else { b });
        self.min_force_kn.push(v * 1e-3);
        self.min_force_roller.push(i + 1);
    }
}

/// A special point.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct PeriodicSpecialPoint {
    /// "LP" (fold), "BP" (branch point), "PD" (period doubling), "NS" (Neimark–Sacker);
    /// under the unilateral law also "LiftOff" (the smallest contact force of `roller` over
    /// the period reaches 0: contact lost over part of the period beyond it, in the
    /// continuation's direction), "Landing" (the reverse), "Touch"/"Release" (its largest
    /// force reaches 0: the roller released over the whole period on the side where it is < 0).
    pub kind: SpecialKind,
    /// Branch index.
    pub branch: usize,
    /// Point index on the branch (the special point is a point of the branch).
    pub index: usize,
    /// Ω.
    pub big_omega: f64,
    /// λ.
    pub lambda: f64,
    /// Amplitude at Ω of `mode`.
    pub amplitude: f64,
    /// Amplitude at Ω/2 of `mode`.
    pub sub_amplitude: f64,
    /// The roller (1–8, P1–P8) of a grazing point ("LiftOff", "Landing", "Touch",
    /// "Release"; under `params.contact: "unilateral"`); absent for the others.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[cfg_attr(test, ts(optional))]
    pub roller: Option<usize>,
}

/// The truncation check.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Convergence {
    /// H used.
    pub harmonics: usize,
    /// H + 2 of the check.
    pub check_harmonics: usize,
    /// Branch and point checked: the largest amplitude of branch 0 farther than 2 % of the
    /// range from its special points (the next candidates if Newton with H + 2 fails there).
    pub branch: usize,
    /// Point index.
    pub index: usize,
    /// Amplitude with H.
    pub amplitude: f64,
    /// Amplitude with H + 2 (null if Newton did not converge).
    pub amplitude_check: Option<f64>,
    /// Relative change.
    pub relative_change: Option<f64>,
    /// Largest top-harmonic share over all points.
    pub top_share_max: f64,
    /// Under `params.contact: "unilateral"`: H against H + ΔH and N against 2N on the
    /// amplitude and on the smallest contact force (absent under the bilateral law).
    #[serde(skip_serializing_if = "Option::is_none")]
    #[cfg_attr(test, ts(optional))]
    pub unilateral: Option<UnilateralConvergence>,
}

/// The discretization report under the unilateral law ([`crate::harmonic::convergence`]): at
/// each point checked, the solution re-solved by Newton at fixed (Ω, λ) with (H + ΔH, N) and
/// with (H, 2N).
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct UnilateralConvergence {
    /// ΔH of the harmonics check ([`UNILATERAL_HARMONICS_STEP`]).
    pub harmonics_step: usize,
    /// Relative change below which a point is converged (0.005).
    pub tolerance: f64,
    /// The points checked: the largest amplitude (the same point as the H + 2 check), and the
    /// point of branch 0 with the most contact loss (the most negative smallest unclipped
    /// contact force) farther than 2 % of the range from its special points, if any point
    /// loses contact.
    pub points: Vec<DiscretizationCheck>,
    /// Every point converged (false if one is not, or could not be re-solved).
    pub converged: bool,
}

/// One point of [`UnilateralConvergence`].
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct DiscretizationCheck {
    /// "largestAmplitude" or "contactLoss".
    pub point: String,
    /// Branch (0) and point index.
    pub branch: usize,
    /// Point index.
    pub index: usize,
    /// Ω.
    pub big_omega: f64,
    /// λ.
    pub lambda: f64,
    /// H of the three runs: H, H + ΔH, H.
    pub harmonics: [usize; 3],
    /// N of the three runs: N, N (4(H + ΔH) + 4 if N ≤ 2(H + ΔH)), 2N.
    pub samples: [usize; 3],
    /// Amplitude at Ω of `mode` in the three runs (null where a re-solve did not converge).
    pub amplitude: [Option<f64>; 3],
    /// The smallest unclipped contact force over the period and the rollers [kN]
    /// (N_i,static + K_i f_c Δ_i; < 0: the roller is lifted off over part of the period) in the
    /// three runs (null where a re-solve did not converge).
    pub min_force_kn: [Option<f64>; 3],
    /// The roller (1–8) of that smallest force at (H, N).
    pub roller: usize,
    /// |a(H + ΔH, N) − a(H, N)| / a(H, N).
    pub amplitude_change_h: Option<f64>,
    /// |a(H, 2N) − a(H, N)| / a(H, N).
    pub amplitude_change_n: Option<f64>,
    /// |min N(H + ΔH, N) − min N(H, N)| / N_static of the roller (the static load is the
    /// scale: near grazing the smallest force itself is ≈ 0).
    pub min_force_change_h: Option<f64>,
    /// |min N(H, 2N) − min N(H, N)| / N_static of the roller.
    pub min_force_change_n: Option<f64>,
    /// All four changes ≤ `tolerance` (false also when a re-solve did not converge).
    pub converged: bool,
}

/// The asymptotic FRC against the exact stable branch.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Comparison {
    /// Tolerance.
    pub tolerance: f64,
    /// Exact stable points compared: Ω.
    pub big_omega: Vec<f64>,
    /// Exact amplitude.
    pub exact: Vec<f64>,
    /// Nearest stable asymptotic amplitude at that Ω within a factor 2 (null: none — eq. 33
    /// has no stable state of that kind there).
    pub asymptotic: Vec<Option<f64>>,
    /// (asymptotic − exact)/exact (null where no counterpart).
    pub relative_difference: Vec<Option<f64>>,
    /// Ω intervals (per stable stretch of the exact branch) where |difference| > tolerance or
    /// no stable asymptotic counterpart exists.
    pub exceeds: Vec<[f64; 2]>,
    /// Largest |relative difference| where a counterpart exists.
    pub max_abs_difference: f64,
}

/// The solutions at `framesAt`.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct PeriodicState {
    /// Branch it lies on.
    pub branch: usize,
    /// Ω (= framesAt).
    pub big_omega: f64,
    /// λ.
    pub lambda: f64,
    /// Amplitude at Ω of `mode`.
    pub amplitude: f64,
    /// Stability of the nearest branch point.
    pub stable: Option<bool>,
    /// States x (DOF order) over one period of the branch's base frequency.
    pub frames: Vec<Vec<f64>>,
    /// Contact forces of the rollers over the period.
    pub rollers: crate::loads::RollerStats,
}

/// Result of [`periodic_response`].
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct PeriodicResult {
    /// H.
    pub harmonics: usize,
    /// AFT samples per period of Ω.
    pub samples: usize,
    /// Mode of `amplitude`.
    pub mode: usize,
    /// Reported modes.
    pub modes: Vec<usize>,
    /// Linear ω of `mode`.
    pub omega_mode: f64,
    /// The branches: 0 the Ω-periodic one, then the subharmonic ones.
    pub branches: Vec<PeriodicBranch>,
    /// Special points of every branch.
    pub special_points: Vec<PeriodicSpecialPoint>,
    /// Truncation check.
    pub convergence: Option<Convergence>,
    /// Asymptotic vs exact.
    pub comparison: Option<Comparison>,
    /// Solutions at `framesAt`.
    pub states: Vec<PeriodicState>,
    /// Subharmonic branches that could not be started (PD index and reason).
    pub notes: Vec<String>,
    /// Roller loads along the branches (parameter Ω or λ, that of the continuation).
    pub roller_loads: super::loads::RollerSummary,
}

/// Progress report.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct PeriodicProgress {
    /// Branch being continued.
    pub branch: usize,
    /// Points on it so far.
    pub points: usize,
    /// Current Ω.
    pub big_omega: f64,
    /// Current λ.
    pub lambda: f64,
    /// What is being computed: "start" (reaching the first point: Newton, load ramp, load
    /// path, harmonic homotopy), "continuation" (a point was added) or "stability" (a monodromy
    /// level of the current point; `stabilitySteps` its steps per base period).
    pub stage: &'static str,
    /// Steps per base period of the monodromy level just computed (stage "stability"), else 0.
    pub stability_steps: usize,
    /// Harmonics H of the branch's basis.
    pub harmonics: usize,
}

impl PeriodicProgress {
    fn of(branch: usize, h: usize, pr: &crate::harmonic::branch::BranchProgress) -> Self {
        use crate::harmonic::branch::Stage;
        PeriodicProgress {
            branch,
            points: pr.points,
            big_omega: pr.big_omega,
            lambda: pr.lambda,
            stage: match pr.stage {
                Stage::Start => "start",
                Stage::Continuation => "continuation",
                Stage::Stability => "stability",
            },
            stability_steps: pr.stability_steps,
            harmonics: h,
        }
    }

    /// The report before anything is computed (stage "start", no point), for a heartbeat
    /// that beats before the first point ([`crate::heartbeat`]).
    pub fn starting(o: &PeriodicOptions) -> Self {
        let (big_omega, lambda) = match o.continuation {
            Continuation::Omega => (o.omega[0], o.lambda),
            Continuation::Lambda => (o.big_omega.unwrap_or(o.omega[0]), o.lambda_range[0]),
        };
        PeriodicProgress { branch: 0, points: 0, big_omega, lambda, stage: "start", stability_steps: 0, harmonics: o.harmonics.unwrap_or_else(default_h) }
    }

    /// Whether it reports an added point (always forwarded; the others may be throttled).
    pub fn is_point(&self) -> bool {
        self.stage == "continuation"
    }
}

struct Checked {
    modes: Vec<usize>,
    h: usize,
    n: usize,
}

fn check(o: &PeriodicOptions, nmodes: usize, unilateral: bool) -> Result<Checked, ApiError> {
    check_mode("options.mode", o.mode, nmodes)?;
    let modes = o.modes.clone().unwrap_or_else(|| vec![o.mode]);
    if modes.is_empty() || modes.len() > nmodes {
        return Err(ApiError::option("options.modes", format!("must list 1 to {nmodes} mode numbers")));
    }
    for (i, &m) in modes.iter().enumerate() {
        check_mode(&format!("options.modes[{i}]"), m, nmodes)?;
    }
    // the ranges and defaults of H and N by contact law (issue 23: the kinks of the clipped
    // force need more harmonics and samples once contact is lost; docs/VALIDATION.md)
    let (h_max, n_max, h_default) = if unilateral { (40, 4096, UNILATERAL_HARMONICS) } else { (25, 512, default_h()) };
    let law = if unilateral { "under params.contact \"unilateral\"" } else { "under params.contact \"bilateral\"" };
    let h = o.harmonics.unwrap_or(h_default);
    if h < 1 || h > h_max {
        return Err(ApiError::option("options.harmonics", format!("must be an integer in [1, {h_max}] {law} (got {})", num(h as f64))));
    }
    let n = o.samples.unwrap_or(if unilateral { UNILATERAL_SAMPLES.max(4 * h + 4) } else { 4 * h + 4 });
    if n < 2 * h + 2 || n > n_max {
        return Err(ApiError::option("options.samples", format!("must lie in [2H + 2, {n_max}] = [{}, {n_max}] {law} (got {})", 2 * h + 2, num(n as f64))));
    }
    if o.subharmonic != 1 && o.subharmonic != 2 {
        return Err(ApiError::option("options.subharmonic", format!("must be 1 or 2 (got {})", num(o.subharmonic as f64))));
    }
    let l = finite_opt("options.lambda", o.lambda)?;
    if !(l > 0.0) {
        return Err(ApiError::option("options.lambda", format!("must be > 0 (got {})", num(l))));
    }
    // ξ as for every call (0 or [1e−6, 100]: a smaller scale would reach the parameters'
    // damping bounds, named as such); with the comparison, λ within the asymptotic calls'
    // range too — both checked here, before any computation
    if o.compare && o.continuation == Continuation::Omega {
        super::checks::check_load(l, o.xi)?;
    }
    let _ = super::checks::check_xi("options.xi", o.xi)?;
    let (w0, w1) = (finite_opt("options.omega[0]", o.omega[0])?, finite_opt("options.omega[1]", o.omega[1])?);
    if !(w0 > 0.0 && w1 > w0) {
        return Err(ApiError::option("options.omega", format!("must be [min, max] with 0 < min < max (got {})", pair(w0, w1))));
    }
    let (l0, l1) = (finite_opt("options.lambdaRange[0]", o.lambda_range[0])?, finite_opt("options.lambdaRange[1]", o.lambda_range[1])?);
    if !(l0 > 0.0 && l1 > l0) {
        return Err(ApiError::option("options.lambdaRange", format!("must be [min, max] with 0 < min < max (got {})", pair(l0, l1))));
    }
    if let Some(w) = o.big_omega {
        let w = finite_opt("options.bigOmega", w)?;
        if o.continuation != Continuation::Lambda {
            return Err(ApiError::option("options.bigOmega", "is only used with continuation \"lambda\" (the frequency response takes options.omega)"));
        }
        if !(1e-4..=1000.0).contains(&w) {
            return Err(ApiError::option("options.bigOmega", format!("must lie in [0.0001, 1000] (got {})", crate::text::num_beside(w, &[1e-4, 1000.0]))));
        }
    }
    if o.max_steps < 2 || o.max_steps > 5000 {
        return Err(ApiError::option("options.maxSteps", format!("must be an integer in [2, 5000] (got {})", num(o.max_steps as f64))));
    }
    let ms = finite_opt("options.maxStep", o.max_step)?;
    if !(ms > 0.0 && ms <= 1.0) {
        return Err(ApiError::option("options.maxStep", format!("must lie in (0, 1] (got {})", num(ms))));
    }
    if o.stability_steps < 16 || o.stability_steps > 4096 {
        return Err(ApiError::option("options.stabilitySteps", format!("must be an integer in [16, 4096] (got {})", num(o.stability_steps as f64))));
    }
    if o.stability_max_steps < 2 * o.stability_steps || o.stability_max_steps > 8192 {
        return Err(ApiError::option("options.stabilityMaxSteps", format!("must be an integer in [2 stabilitySteps, 8192] = [{}, 8192] (got {})", num(2.0 * o.stability_steps as f64), num(o.stability_max_steps as f64))));
    }
    if o.stability_skip > 64 {
        return Err(ApiError::option("options.stabilitySkip", format!("must be an integer in [0, 64] (got {})", num(o.stability_skip as f64))));
    }
    if let Some(wa) = o.frames_at {
        let wa = finite_opt("options.framesAt", wa)?;
        if o.continuation != Continuation::Omega {
            return Err(ApiError::option("options.framesAt", "is only available with continuation \"omega\""));
        }
        if !(w0..=w1).contains(&wa) {
            return Err(ApiError::option("options.framesAt", format!("must lie in the window {} (got {})", pair(w0, w1), num(wa))));
        }
    }
    if o.frame_samples < 1 || o.frame_samples > 1000 {
        return Err(ApiError::option("options.frameSamples", format!("must be an integer in [1, 1000] (got {})", num(o.frame_samples as f64))));
    }
    let t = finite_opt("options.tolerance", o.tolerance)?;
    if !(t > 0.0 && t < 1.0) {
        return Err(ApiError::option("options.tolerance", format!("must lie in (0, 1) (got {})", num(t))));
    }
    let ma = finite_opt("options.maxAngle", o.max_angle)?;
    if !(ma > 0.0 && ma <= 3.14) {
        return Err(ApiError::option("options.maxAngle", format!("must lie in (0, 3.14] rad (got {})", num(ma))));
    }
    Ok(Checked { modes: modes.iter().map(|m| m - 1).collect(), h, n })
}

/// The parameters with every Rayleigh coefficient d_l scaled by ξ (C → ξ C, so C_m → ξ C_m for
/// every mode, as ξ acts in the modulation equations).
pub(super) fn damping_scaled(p: &Params, xi: f64) -> Params {
    let mut ps = p.clone();
    ps.damping.theta_a.iter_mut().for_each(|d| *d *= xi);
    ps.damping.theta_b.iter_mut().for_each(|d| *d *= xi);
    ps.damping.theta_c *= xi;
    ps.damping.cable *= xi;
    ps.damping.beam *= xi;
    ps
}

/// Ω of a branch's first point.
fn raw_first_omega(b: &HbBranch) -> Option<f64> {
    b.points.first().map(|p| p.big_omega)
}

fn branch_error(e: BranchError, o: &PeriodicOptions) -> ApiError {
    let field = match (o.continuation, &e) {
        (_, BranchError::Cancelled) => "onProgress",
        // the force response at the first Ω left the model before reaching λ: the load's fault
        (Continuation::Omega, BranchError::NoStart { load_path: Some(LoadPathEnd { stop: ArcStop::Runaway, .. } | LoadPathEnd { folds: 4.., .. }), .. }) => "options.lambda",
        (Continuation::Omega, _) => "options.omega",
        (Continuation::Lambda, _) => "options.lambdaRange",
    };
    let hint = match &e {
        BranchError::NoStart { load_path: Some(LoadPathEnd { stop: ArcStop::Runaway, .. }), .. } => " (try a smaller lambda, or a larger maxAngle if the angles may be larger)".to_string(),
        BranchError::NoStart { load_path: Some(LoadPathEnd { folds: 4.., first_fold, lambda_max, .. }), .. } => {
            format!(" (try lambda below {}, or another first value of the window)", crate::text::num(first_fold.unwrap_or(*lambda_max)))
        }
        BranchError::NoStart { .. } => " (try another first value of the window, a smaller load or fewer harmonics)".to_string(),
        _ => String::new(),
    };
    ApiError::option(field, format!("{e}{hint}"))
}

/// `periodicResponse(params, options, onProgress)` (module doc). `progress` is called after
/// every point; returning false stops the branch being continued (stop "cancelled") and skips
/// the rest.
pub fn periodic_response(p: &Params, o: &PeriodicOptions, progress: &mut dyn FnMut(&PeriodicProgress) -> bool) -> Result<PeriodicResult, ApiError> {
    // forceKn, profileMm (issue 25): the fixed amplitude of continuation "omega"; under the
    // profile no asymptotic comparison (its theory takes external roller loads)
    let ex = super::excitation::resolve(p, o.lambda, o.force_kn, o.profile_mm, (o.load == SweepLoad::Mode).then_some("load \"mode\" is a generalized force on one mode, not an excitation through the linings"))?;
    if (o.force_kn.is_some() || o.profile_mm.is_some()) && o.continuation == Continuation::Lambda {
        let f = if o.force_kn.is_some() { "options.forceKn" } else { "options.profileMm" };
        return Err(ApiError::option(f, "sets the fixed amplitude of continuation \"omega\"; continuation \"lambda\" takes options.lambdaRange (in λ)"));
    }
    let o = &PeriodicOptions { lambda: ex.lambda, force_kn: None, profile_mm: None, compare: o.compare && !ex.profile, ..o.clone() };
    let p = &o.load.params(p);
    let c0 = prepare(p)?;
    let nmodes = c0.sys.n;
    let unilateral = p.contact == crate::model::params::ContactLaw::Unilateral;
    let ck = check(o, nmodes, unilateral)?;
    let mut pr = if o.xi == 1.0 { c0 } else { prepare(&damping_scaled(p, o.xi))? };
    if ex.profile {
        pr.sys.set_profile_excitation();
    }
    let (sys, lin, modal) = (&pr.sys, &pr.lin, &pr.modal);
    let m = o.mode - 1;
    let psi = modal.shape(m);
    let load = match o.load {
        SweepLoad::Rollers | SweepLoad::InPhase | SweepLoad::Travelling => BatteryLoad::rollers(sys),
        SweepLoad::Mode => BatteryLoad::single_mode(lin, &psi),
    };
    if unilateral {
        respond(p, o, &ck, &pr, &UnilateralBatteryModel::new(sys, lin, load), progress)
    } else {
        respond(p, o, &ck, &pr, &BatteryModel::new(sys, lin, load), progress)
    }
}

/// AFT samples per period under `params.contact: "unilateral"` when `options.samples` is not
/// given (the kinks of the clipped force need N ≫ 4H + 4; issue 23: ≥ 2⁹ with contact loss;
/// measured in docs/VALIDATION.md "Convergence in H and N under unilateral contact").
pub const UNILATERAL_SAMPLES: usize = 512;

/// Harmonics H under `params.contact: "unilateral"` when `options.harmonics` is not given:
/// the best affordable, not a converged one (docs/VALIDATION.md "Convergence in H and N under
/// unilateral contact": at the paper's load H = 7 is 0.8–1.6 % off H = 21–40 in amplitude where
/// the rope lifts off, but its continuation crosses the window, while at H = 15 and 21 (N = 512)
/// the continuation stalls at Ω ≈ 0.327 and at the first grazing 0.33324; the convergence report
/// `convergence.unilateral` says so in every result).
pub const UNILATERAL_HARMONICS: usize = 7;

/// ΔH of the unilateral convergence report (H against H + ΔH).
pub const UNILATERAL_HARMONICS_STEP: usize = 10;

/// Relative change below which the unilateral convergence report calls a point converged.
pub const UNILATERAL_TOLERANCE: f64 = 5e-3;

/// [`periodic_response`] on the harmonic-balance model `model` (the bilateral
/// [`BatteryModel`], or [`UnilateralBatteryModel`] under the unilateral law).
fn respond<M: HbModel>(p: &Params, o: &PeriodicOptions, ck: &Checked, pr: &super::checks::Prepared, model: &M, progress: &mut dyn FnMut(&PeriodicProgress) -> bool) -> Result<PeriodicResult, ApiError> {
    let (sys, lin, modal) = (&pr.sys, &pr.lin, &pr.modal);
    let m = o.mode - 1;
    let hb = Hb::new(model, ck.h, ck.n, 1);
    let (free, range) = match o.continuation {
        Continuation::Omega => (Free::Omega { lambda: o.lambda }, o.omega),
        Continuation::Lambda => (Free::Lambda { big_omega: o.big_omega.unwrap_or(modal.omega[m]) }, o.lambda_range),
    };
    let bo = BranchOptions {
        free,
        range,
        from_max: false,
        h_max: o.max_step,
        max_steps: o.max_steps,
        stability: if o.stability { StabilityMethod::Monodromy(MonodromyOptions { steps: o.stability_steps, rho_inf: 0.8, max_steps: o.stability_max_steps, skip: o.stability_skip }) } else { StabilityMethod::Off },
        detect_pd: true,
        max_amplitude: o.max_angle,
        tol: 1e-6,
        stop_at_pd: false,
    };
    let mut cancelled = false;
    let b0 = {
        let mut prog = |pr: &crate::harmonic::branch::BranchProgress| {
            let go = progress(&PeriodicProgress::of(0, ck.h, pr));
            if !go {
                cancelled = true;
            }
            go
        };
        continue_branch(&hb, &bo, Start::Rest, &mut prog).map_err(|e| branch_error(e, o))?
    };
    let mpsi: Vec<DVector<f64>> = ck.modes.iter().chain(std::iter::once(&m)).map(|&k| &lin.m * modal.shape(k)).collect();
    let mut raw: Vec<(HbBranch, Option<PeriodicParent>)> = vec![(b0, None)];
    let mut notes = Vec::new();
    if let (Some(first), Continuation::Omega) = (raw_first_omega(&raw[0].0), o.continuation) {
        if raw[0].0.start == crate::harmonic::branch::StartKind::Window && first > o.omega[0] {
            notes.push(format!("no periodic solution was reached at Omega = {} (the first value of the window): the branch starts inside it, at Omega = {}", num(o.omega[0]), num(first)));
        }
    }
    // Ω/2 branches from the period doublings of branch 0
    let hb2 = Hb::new(model, 2 * ck.h, 2 * ck.n, 2);
    cancelled |= crate::heartbeat::cancelled();
    if o.subharmonic == 2 && !cancelled {
        let pds: Vec<usize> = raw[0].0.special.iter().filter(|s| s.kind == SpecialKind::PD).map(|s| s.index).collect();
        for (bi, &idx) in pds.iter().enumerate().take(4) {
            // steps per base period 2T: twice those per T
            let bo2 = BranchOptions {
                stability: match bo.stability {
                    StabilityMethod::Monodromy(mo) => StabilityMethod::Monodromy(MonodromyOptions { steps: 2 * mo.steps, max_steps: 2 * mo.max_steps, ..mo }),
                    s => s,
                },
                detect_pd: false,
                ..bo.clone()
            };
            let mut prog = |pr: &crate::harmonic::branch::BranchProgress| {
                let go = progress(&PeriodicProgress::of(bi + 1, 2 * ck.h, pr));
                if !go {
                    cancelled = true;
                }
                go
            };
            match follow_subharmonic(&hb, &hb2, &raw[0].0.points[idx], &bo2, &mut prog) {
                Ok(b) => raw.push((b, Some(PeriodicParent { branch: 0, index: idx }))),
                Err(SwitchError(msg)) => notes.push(format!("period doubling at point {idx}: {msg}")),
            }
            if cancelled || crate::heartbeat::cancelled() {
                break;
            }
        }
    }
    // outputs of every point
    let mut branches = Vec::new();
    let mut special_points = Vec::new();
    let nm = ck.modes.len();
    let law = crate::loads::ContactLaw::new(p, sys);
    let mut branch_stats: Vec<Vec<crate::loads::RollerStats>> = Vec::new();
    for (bi, (br, parent)) in raw.iter().enumerate() {
        let h_b = if br.nu == 1 { &hb } else { &hb2 };
        let hh = h_b.basis.h;
        let nu = br.nu;
        let mut out = PeriodicBranch {
            kind: if nu == 1 { "periodic".into() } else { "subharmonic".into() },
            nu,
            parent: parent.clone(),
            big_omega: vec![],
            lambda: vec![],
            amplitude: vec![],
            amplitudes: vec![vec![]; nm],
            sub_amplitudes: vec![vec![]; nm],
            harmonic_content: vec![],
            outputs: if o.outputs { Some(super::PointOutputs { p8: vec![], a2: vec![], b1: vec![], c: vec![] }) } else { None },
            max_angle: vec![],
            top_share: vec![],
            rollers: Default::default(),
            stops: if sys.stops_on { Some(StopSeries::default()) } else { None },
            contact: Default::default(),
            stable: vec![],
            verdict: vec![],
            verdict_conflict: vec![],
            max_multiplier: vec![],
            multiplier_error: vec![],
            stability_steps: vec![],
            start: br.start,
            multipliers: if o.multipliers { Some(vec![]) } else { None },
            iterations: vec![],
            residual: vec![],
            stop: br.stop,
            steps: br.steps,
            rejected: br.rejected,
            jacobians: br.jacobians,
        };
        let mut stats = Vec::with_capacity(br.points.len());
        for pt in &br.points {
            // a heartbeat per point's outputs (progress only: the outputs of the points
            // computed are returned also after a cancel)
            crate::heartbeat::beat();
            let x = full_coefficients(h_b, &pt.z, pt.big_omega, pt.lambda).map_err(|e| ApiError::option("options.omega", format!("the cable–beam subsystem is singular at harmonic {} (frequency {})", e.k, num(e.frequency))))?;
            let so = crate::harmonic::outputs::solution_outputs_excited(sys, hh, &x, &mpsi, 64 * nu, pt.lambda, nu);
            out.big_omega.push(pt.big_omega);
            out.lambda.push(pt.lambda);
            let at = |v: &Vec<f64>, k: usize| v.get(k).copied().unwrap_or(0.0);
            for j in 0..nm {
                out.amplitudes[j].push(at(&so.modal_harmonics[j], nu));
                out.sub_amplitudes[j].push(if nu == 2 { at(&so.modal_harmonics[j], 1) } else { 0.0 });
            }
            let main = &so.modal_harmonics[nm];
            out.amplitude.push(at(main, nu));
            out.harmonic_content.push(main.clone());
            if let Some(po) = out.outputs.as_mut() {
                po.p8.push(so.peaks[0]);
                po.a2.push(so.peaks[1]);
                po.b1.push(so.peaks[2]);
                po.c.push(so.peaks[3]);
            }
            out.max_angle.push(so.max_angle);
            out.top_share.push(so.top_share);
            stats.push(law.stats(&so.contact));
            if let Some(ss) = out.stops.as_mut() {
                let ev = crate::harmonic::stop_events::stop_events(sys, hh, &x, pt.big_omega / nu as f64, h_b.basis.n.max(512));
                let knm = sys.scales.force * sys.scales.length * 1e-3;
                ss.impacts_per_period.push(ev.impacts);
                ss.peak_moment_knm.push(ev.peak_moment.map(|m| m * knm));
            }
            out.contact.push(sys, hh, &x, pt.big_omega, pt.lambda, nu, stats.last().expect("pushed"));
            out.stable.push(pt.stable);
            out.verdict.push(pt.verdict);
            out.verdict_conflict.push(pt.conflict);
            out.multiplier_error.push(pt.multiplier_error);
            out.stability_steps.push(pt.stability_steps);
            out.max_multiplier.push(if pt.multipliers.is_empty() { None } else { Some(pt.multipliers.iter().map(|r| r.norm()).fold(0.0, f64::max)) });
            if let Some(ml) = out.multipliers.as_mut() {
                ml.push(pt.multipliers.iter().map(|r| [r.re, r.im]).collect());
            }
            out.iterations.push(pt.iterations);
            out.residual.push(pt.residual);
        }
        out.rollers = super::loads::RollerSeries::of(&stats);
        branch_stats.push(stats);
        for s in &br.special {
            special_points.push(PeriodicSpecialPoint {
                kind: s.kind,
                branch: bi,
                index: s.index,
                big_omega: out.big_omega[s.index],
                lambda: out.lambda[s.index],
                amplitude: out.amplitude[s.index],
                sub_amplitude: if nu == 2 { out.harmonic_content[s.index].get(1).copied().unwrap_or(0.0) } else { 0.0 },
                roller: s.contact.map(|c| c + 1),
            });
        }
        if let Some(why) = lost_rope(sys, h_b, br, o.max_angle) {
            notes.push(format!("branch {bi}: {why}"));
        }
        branches.push(out);
    }
    // the roller loads act on a released roller too (issue 26, docs/VALIDATION.md): a warning
    // where the rope leaves a roller under them
    if p.contact == crate::model::params::ContactLaw::Unilateral && !sys.profile && special_points.iter().any(|s| matches!(s.kind, SpecialKind::LiftOff | SpecialKind::Touch | SpecialKind::Release | SpecialKind::Landing)) {
        notes.push("the roller loads (lambda, forceKn) are external forces that keep acting on a released roller, which drives it far from the rope; physically the rope excites a roller only through its lining: options.profileMm models that (a lifted roller no longer feels it)".to_string());
    }
    // truncation check at the largest amplitude of branch 0 away from its special points:
    // Newton at fixed parameters is singular at a fold, and next to one the H + 2 solution may
    // lie beyond it; so points within 2 % of the range (in the free parameter) of a special
    // point are skipped, and up to five candidates are tried, largest amplitude first
    // a cancelled call returns its points as they are: no check, no comparison
    let cancelled = cancelled || crate::heartbeat::cancelled();
    let convergence = if o.convergence && !cancelled && !branches[0].amplitude.is_empty() {
        let b = &branches[0];
        let par = |i: usize| match o.continuation {
            Continuation::Omega => b.big_omega[i],
            Continuation::Lambda => b.lambda[i],
        };
        let width = (range[1] - range[0]).abs();
        let specials: Vec<f64> = raw[0].0.special.iter().map(|s| par(s.index)).collect();
        let mut cands: Vec<usize> = (0..b.amplitude.len()).filter(|&i| specials.iter().all(|&q| (par(i) - q).abs() > 0.02 * width)).collect();
        cands.sort_by(|&i, &j| b.amplitude[j].total_cmp(&b.amplitude[i]));
        let h2 = ck.h + 2;
        let hbc = Hb::new(model, h2, if model.n_contacts() > 0 { ck.n } else { 4 * h2 + 4 }, 1);
        let mut found = None;
        for &idx in cands.iter().take(5) {
            let pt = &raw[0].0.points[idx];
            let mut z2 = vec![0.0; hbc.dim()];
            z2[..pt.z.len()].copy_from_slice(&pt.z);
            let check = solve_fixed(&hbc, &z2, pt.big_omega, pt.lambda, 1e-10, 1e-12, 30).and_then(|s| {
                let x = full_coefficients(&hbc, &s.z, pt.big_omega, pt.lambda).ok()?;
                let so = solution_outputs(sys, h2, &x, &mpsi[nm..], 64);
                Some(so.modal_harmonics[0][1])
            });
            if check.is_some() || found.is_none() {
                found = Some((idx, check));
            }
            if check.is_some() {
                break;
            }
        }
        found.map(|(idx, check)| {
            let amp = b.amplitude[idx];
            let unilateral = (model.n_contacts() > 0).then(|| {
                // the point with the most contact loss among those away from special points
                let loss = cands
                    .iter()
                    .filter_map(|&i| {
                        let pt = &raw[0].0.points[i];
                        lift_off_margin(&hb, &pt.z, pt.big_omega, pt.lambda).map(|m| (i, m.0))
                    })
                    .filter(|&(_, m)| m < 0.0)
                    .min_by(|a, b| a.1.total_cmp(&b.1))
                    .map(|(i, _)| i);
                let mut points = vec![discretization_check(sys, &hb, &raw[0].0.points[idx], idx, "largestAmplitude", &mpsi[nm])];
                if let Some(i) = loss.filter(|&i| i != idx) {
                    points.push(discretization_check(sys, &hb, &raw[0].0.points[i], i, "contactLoss", &mpsi[nm]));
                }
                UnilateralConvergence { harmonics_step: UNILATERAL_HARMONICS_STEP, tolerance: UNILATERAL_TOLERANCE, converged: points.iter().all(|c| c.converged), points }
            });
            Convergence {
                unilateral,
                harmonics: ck.h,
                check_harmonics: h2,
                branch: 0,
                index: idx,
                amplitude: amp,
                amplitude_check: check,
                relative_change: check.map(|c| (c - amp) / amp),
                top_share_max: branches.iter().flat_map(|b| b.top_share.iter().copied()).fold(0.0, f64::max),
            }
        })
    } else {
        None
    };
    let comparison = if o.compare && !cancelled && o.continuation == Continuation::Omega {
        Some(compare(p, o, &branches[0])?)
    } else {
        None
    };
    let states = match o.frames_at {
        Some(wa) => states_at(sys, &law, &hb, &hb2, &raw, wa, o.frame_samples, &mpsi[nm]),
        None => vec![],
    };
    let roller_loads = {
        let (name, params): (&'static str, Vec<&Vec<f64>>) = match o.continuation {
            Continuation::Omega => ("bigOmega", branches.iter().map(|b| &b.big_omega).collect()),
            Continuation::Lambda => ("lambda", branches.iter().map(|b| &b.lambda).collect()),
        };
        let bl: Vec<super::loads::BranchLoads> = branches
            .iter()
            .enumerate()
            .map(|(i, b)| super::loads::BranchLoads { branch: i, param: params[i], stats: &branch_stats[i], stable: b.stable.clone() })
            .collect();
        super::loads::summarize(&law, name, &bl)
    };
    Ok(PeriodicResult {
        roller_loads,
        harmonics: ck.h,
        samples: ck.n,
        mode: o.mode,
        modes: ck.modes.iter().map(|m| m + 1).collect(),
        omega_mode: modal.omega[m],
        branches,
        special_points,
        convergence,
        comparison,
        states,
        notes,
    })
}

/// The asymptotic FRC (eq. 33, full basis, same λ and ξ) against the exact stable points of
/// `b`: at each exact stable point, the stable root of eq. (33) at σ = Ω − ω nearest to it, if
/// one lies within a factor 2 (else none: eq. 33 has no stable state of that kind there, e.g.
/// on the exact upper branch beyond the asymptotic fold). The Ω ranges are formed per stable
/// stretch of the branch (in continuation order), so the lower and upper branches' ranges stay
/// apart; a missing counterpart counts as exceeding.
fn compare(p: &Params, o: &PeriodicOptions, b: &PeriodicBranch) -> Result<Comparison, ApiError> {
    let po = super::PrimaryOptions { mode: o.mode, lambda: o.lambda, force_kn: None, profile_mm: None, xi: o.xi, sigma: [-0.06, 0.06], n: 8, basis: super::Basis::Full, outputs: false };
    let pr = super::primary_resonance(p, &po)?;
    let md = pr.modulation;
    let mut c = Comparison { tolerance: o.tolerance, big_omega: vec![], exact: vec![], asymptotic: vec![], relative_difference: vec![], exceeds: vec![], max_abs_difference: 0.0 };
    let n = b.big_omega.len();
    let mut i = 0;
    while i < n {
        if b.stable[i] != Some(true) {
            i += 1;
            continue;
        }
        // one stable stretch [i, j)
        let mut j = i;
        while j < n && b.stable[j] == Some(true) {
            j += 1;
        }
        let mut open: Option<f64> = None;
        let mut last_w = b.big_omega[i];
        for k in i..j {
            let (w, a) = (b.big_omega[k], b.amplitude[k]);
            let sigma = w - md.omega;
            let best = md
                .amplitudes_at(sigma)
                .into_iter()
                .filter(|&r| md.det(r, sigma) > 0.0 && r <= 2.0 * a && r >= 0.5 * a)
                .min_by(|x, y| (x - a).abs().total_cmp(&(y - a).abs()));
            let rel = best.map(|r| (r - a) / a);
            c.big_omega.push(w);
            c.exact.push(a);
            c.asymptotic.push(best);
            c.relative_difference.push(rel);
            if let Some(r) = rel {
                c.max_abs_difference = c.max_abs_difference.max(r.abs());
            }
            let bad = rel.map_or(true, |r| r.abs() > o.tolerance);
            match (bad, open) {
                (true, None) => open = Some(w),
                (false, Some(s0)) => {
                    c.exceeds.push([s0.min(last_w), s0.max(last_w)]);
                    open = None;
                }
                _ => {}
            }
            last_w = w;
        }
        if let Some(s0) = open {
            c.exceeds.push([s0.min(last_w), s0.max(last_w)]);
        }
        i = j;
    }
    Ok(c)
}

/// Every solution at Ω = wa: on each branch, each crossing of wa between consecutive points
/// is solved by Newton at fixed Ω from the interpolated coefficients.
#[allow(clippy::too_many_arguments)]
fn states_at<M: HbModel>(sys: &crate::model::System, law: &crate::loads::ContactLaw, hb: &Hb<M>, hb2: &Hb<M>, raw: &[(HbBranch, Option<PeriodicParent>)], wa: f64, count: usize, mpsi: &DVector<f64>) -> Vec<PeriodicState> {
    let n = sys.n;
    let mut out = Vec::new();
    for (bi, (br, _)) in raw.iter().enumerate() {
        let h_b = if br.nu == 1 { hb } else { hb2 };
        for k in 0..br.points.len().saturating_sub(1) {
            let (a, b) = (&br.points[k], &br.points[k + 1]);
            if (a.big_omega - wa) * (b.big_omega - wa) > 0.0 || a.big_omega == b.big_omega {
                continue;
            }
            if b.big_omega == wa && k + 2 < br.points.len() {
                continue; // counted at the next interval
            }
            let th = (wa - a.big_omega) / (b.big_omega - a.big_omega);
            let z0: Vec<f64> = a.z.iter().zip(&b.z).map(|(p, q)| p + th * (q - p)).collect();
            let Some(s) = solve_fixed(h_b, &z0, wa, a.lambda, 1e-10, 1e-12, 20) else { continue };
            let Ok(x) = full_coefficients(h_b, &s.z, wa, a.lambda) else { continue };
            let hh = h_b.basis.h;
            let amp = {
                let proj = |sl: usize| (0..n).map(|i| mpsi[i] * x[sl * n + i]).sum::<f64>();
                proj(2 * br.nu - 1).hypot(proj(2 * br.nu))
            };
            let stable = if th < 0.5 { a.stable } else { b.stable };
            let rollers = law.stats(&crate::loads::DeflectionRange::of_periodic_excited(sys, 64 * br.nu, |tau| crate::harmonic::outputs::state_at(hh, &x, n, tau), a.lambda, br.nu));
            out.push(PeriodicState { branch: bi, big_omega: wa, lambda: a.lambda, amplitude: amp, stable, frames: frames(hh, &x, n, count), rollers });
        }
    }
    out
}

/// The unilateral convergence report at the point `pt` (index `idx`) of branch 0
/// ([`crate::harmonic::convergence::discretization_runs`] with ΔH =
/// [`UNILATERAL_HARMONICS_STEP`] on the amplitude at Ω of the mode of `mpsi` = M0 ψ).
fn discretization_check<M: HbModel>(sys: &crate::model::System, hb: &Hb<M>, pt: &crate::harmonic::branch::HbPoint, idx: usize, what: &str, mpsi: &DVector<f64>) -> DiscretizationCheck {
    let (w, l) = (pt.big_omega, pt.lambda);
    let n = sys.n;
    let amplitude = |b: &Hb<M>, z: &[f64]| -> Option<f64> {
        let x = full_coefficients(b, z, w, l).ok()?;
        let proj = |sl: usize| (0..n).map(|i| mpsi[i] * x[sl * n + i]).sum::<f64>();
        Some(proj(1).hypot(proj(2)))
    };
    let roller = lift_off_margin(hb, &pt.z, w, l).map_or(0, |m| m.1);
    let runs = discretization_runs(hb, &pt.z, w, l, UNILATERAL_HARMONICS_STEP, true, &amplitude);
    let (h, nn) = (hb.basis.h, hb.basis.n);
    let h2 = h + UNILATERAL_HARMONICS_STEP;
    let kn = sys.scales.force * 1e-3;
    let n_static = sys.preload[roller].abs().max(1e-300);
    let change = |k: usize, f: &dyn Fn(&Discretized, &Discretized) -> f64| Some(f(runs[k].as_ref()?, runs[0].as_ref()?));
    let amp_rel = |x: &Discretized, b: &Discretized| (x.amplitude - b.amplitude).abs() / b.amplitude.abs();
    let force_rel = |x: &Discretized, b: &Discretized| (x.margin - b.margin).abs() / n_static;
    let (amplitude_change_h, amplitude_change_n) = (change(1, &amp_rel), change(2, &amp_rel));
    let (min_force_change_h, min_force_change_n) = (change(1, &force_rel), change(2, &force_rel));
    let converged = [amplitude_change_h, amplitude_change_n, min_force_change_h, min_force_change_n].iter().all(|c| c.is_some_and(|v| v <= UNILATERAL_TOLERANCE));
    DiscretizationCheck {
        point: what.into(),
        branch: 0,
        index: idx,
        big_omega: w,
        lambda: l,
        harmonics: [h, h2, h],
        samples: [nn, samples_for(h, nn, UNILATERAL_HARMONICS_STEP), 2 * nn],
        amplitude: runs.map(|r| r.map(|r| r.amplitude)),
        min_force_kn: runs.map(|r| r.map(|r| r.margin * kn)),
        roller: roller + 1,
        amplitude_change_h,
        amplitude_change_n,
        min_force_change_h,
        min_force_change_n,
        converged,
    }
}

/// Why a branch of a model with contacts ended before its range (a named reason, issue 26):
/// at its last point, the rollers released over the whole period (largest unclipped contact
/// force < 0) and those lifted over part of it, with the stop reason; None for a branch that
/// reached its range or of a model without contacts.
fn lost_rope<M: HbModel>(sys: &crate::model::System, hb: &Hb<M>, br: &HbBranch, max_angle: f64) -> Option<String> {
    let nc = hb.model.n_contacts();
    if nc == 0 || matches!(br.stop, ArcStop::RangeEnd | ArcStop::Cancelled) {
        return None;
    }
    let last = br.points.last()?;
    let v = contact_samples(hb, &last.z, last.big_omega, last.lambda)?;
    let n = hb.basis.n;
    let (mut released, mut lifted) = (Vec::new(), Vec::new());
    for i in 0..nc {
        let (lo, hi) = (0..n).map(|s| v[s * nc + i]).fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| (a.min(x), b.max(x)));
        if hi < 0.0 {
            released.push(format!("P{}", i + 1));
        } else if lo < 0.0 {
            lifted.push(format!("P{}", i + 1));
        }
    }
    let join = |v: &[String]| match v.len() {
        0 => String::new(),
        1 => v[0].clone(),
        k => format!("{} and {}", v[..k - 1].join(", "), v[k - 1]),
    };
    let rollers = |v: &[String]| format!("{} {}", if v.len() == 1 { "roller" } else { "rollers" }, join(v));
    let what = match (released.is_empty(), lifted.is_empty()) {
        (true, true) => return None,
        (false, true) => format!("{} released over the whole period", rollers(&released)),
        (true, false) => format!("{} lifted off over part of the period", rollers(&lifted)),
        (false, false) => format!("{} released over the whole period, {} lifted off over part of it", rollers(&released), join(&lifted)),
    };
    // the balancers at the last point (issue 26: the one that reaches its stop, or the
    // largest angle against the runaway bound maxAngle)
    let x = full_coefficients(hb, &last.z, last.big_omega, last.lambda).ok()?;
    let ev = crate::harmonic::stop_events::stop_events(sys, hb.basis.h, &x, last.big_omega / br.nu as f64, hb.basis.n.max(512));
    let names = crate::integrator::generalized_alpha::HINGE_NAMES;
    let top = (0..7).fold(0, |b, k| if ev.max_angle[k] > ev.max_angle[b] { k } else { b });
    let balancers = if sys.stops_on {
        let hit: Vec<usize> = (0..7).filter(|&k| ev.impacts[k] > 0).collect();
        let knm = sys.scales.force * sys.scales.length * 1e-3;
        if hit.is_empty() {
            format!("no balancer reaches its stop (largest angle {} rad at {}, travel {} rad)", num(ev.max_angle[top]), names[top], num(sys.stop_angle[top]))
        } else {
            let each: Vec<String> = hit.iter().map(|&k| format!("{} ({} rad against the {} rad travel, {} impact{} per period, peak stop moment {} kN m)", names[k], num(ev.max_angle[k]), num(sys.stop_angle[k]), ev.impacts[k], if ev.impacts[k] == 1 { "" } else { "s" }, num(ev.peak_moment[k] * knm))).collect();
            format!("balancer {} {} its stop", join(&each), if hit.len() == 1 { "reaches" } else { "reach" })
        }
    } else {
        format!("balancer {} swings to {} rad (runaway bound maxAngle = {} rad)", names[top], num(ev.max_angle[top]), num(max_angle))
    };
    let held = if sys.stops_on {
        "the end stops hold the balancers, but the motion beyond need not be periodic: timeSweep integrates it and says whether it is"
    } else {
        "with params.stops off a balancer whose rollers are released is a free mechanism"
    };
    Some(format!(
        "the continuation ended ({:?}) at Omega = {}, lambda = {} with {what}; {balancers}: the battery loses the rope here (no periodic response was found beyond this point; {held})",
        br.stop,
        num(last.big_omega),
        num(last.lambda)
    ))
}
