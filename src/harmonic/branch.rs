//! A branch of periodic responses: its start, its continuation in Ω or λ, the Floquet
//! multipliers of every point and its bifurcations (Seydel 2010, ch. 7; Kuznetsov, *Elements
//! of Applied Bifurcation Theory*, 3rd ed., 2004, §4–5 for maps).
//!
//! - **Start** (which one worked is reported, [`StartKind`]), each tried when the one before
//!   fails: Newton at the first parameter value from rest (one step gives the linear
//!   response); the load raised from 1e−3 λ in ≤ 40 geometric stages; (a frequency response)
//!   the force response at the first Ω continued from 1e−3 λ to λ through its folds; the
//!   harmonic homotopy (the same with H = 1, padded to H = 3, 5, … as Newton's start); and
//!   (a frequency response) a start inside the window continued back to its first Ω.
//! - **Continuation**: [`crate::continuation::arclength::trace`] on `R(Q; p) = 0`, the harmonic
//!   coefficients sharing one adaptive scale, the parameter scaled by its range.
//! - **Stability** of each point: the multipliers ρ of the monodromy matrix at two or more
//!   resolutions with their error e ([`super::stability::floquet`]): *stable* iff every
//!   |ρ| < 1 − e, *unstable* iff one |ρ| > 1 + e, *undecided* otherwise (a bifurcation point
//!   itself, or a multiplier the step cap cannot separate from the unit circle). The
//!   determinant count checks it ([`super::stability::count_conflict`]): the sign of
//!   det ∂R/∂Q (from the point's own Jacobian) is `(−1)^r`, r the number of real multipliers
//!   beyond +1; where the multipliers contradict it they are refined to the step cap, and if
//!   they still do the point is *undecided* too (`Floquet::conflict`; measured next to the
//!   lower fold of the default exact FRC, where the monodromy about the H = 7 orbit misses
//!   the real multiplier beyond +1 that the converged harmonic balance has). A located fold
//!   or branch point (LP, BP: the zero of the determinant, a multiplier +1 of the harmonic
//!   balance) is undecided too. Either way a complex or negative multiplier beyond 1 + e
//!   still makes the point unstable. Otherwise the verdict is read off the reported
//!   multipliers, so the two never contradict each other.
//! - **Special points** (test functions, refined where they change sign):
//!   - LP, fold: the parameter component of the tangent (a real multiplier through +1);
//!   - BP, branch point: `det [R_Q R_p; tᵀ]` (the continuation's own test);
//!   - PD, period doubling (a real multiplier through −1), ν = 1 only: the determinant of the
//!     odd-harmonic block of Ω/2 ([`super::residual::Hb::odd_jacobian`]), exact for the
//!     harmonic balance (no time discretization), normalized as `sign · |det|^{1/m}`;
//!   - NS, Neimark–Sacker (a complex pair through the unit circle):
//!     `Π_{complex pairs, Im ρ > 0} (1 − |ρ|)` from the multipliers of one fixed monodromy
//!     resolution (the second level of [`super::stability::floquet`], so the function is
//!     continuous along the branch whatever the refinement of each point), refined like the
//!     others (each trial one monodromy); a crossing is kept only if the multipliers of the
//!     located point, refined one level beyond the base (4 × steps), have a complex pair within
//!     their error of the unit circle (else the crossing was the discretization's: the point
//!     stays on the branch, unlabelled).
//!   Every special point is a corrected point of the curve between its two neighbours (none
//!   is a copy of a branch point).
//! - **Progress**: the callback gets the stage (start, continuation, stability) after every
//!   point, every start stage and every monodromy level, so a caller hears from a long branch
//!   at least once per monodromy; returning false cancels at the next of them.

use crate::continuation::arclength::{trace, trace_from};
use crate::continuation::problem::{ArcCurve, ArcSettings, ArcSpecial, ArcStop, Observation, TEST_BP};
use super::model::HbModel;
use super::problem::{solve_fixed, Free, HbArc};
use super::residual::{Hb, HbEval, Want};
use super::schedule::Schedule;
use super::stability::{count_conflict, eigenvalues, floquet_to, level_multipliers, monodromy_with_breaks, Floquet, MonodromyOptions, OrbitView, Verdict};
use super::unilateral::{contact_extremes, floquet_located, floquet_located_to, located_breaks, ContactExtremes};
use nalgebra::{Complex, DVector};
use std::cell::{Cell, RefCell};

/// How stability is computed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum StabilityMethod {
    /// Monodromy matrix (default).
    Monodromy(MonodromyOptions),
    /// Not computed.
    Off,
}

/// Options of a branch.
#[derive(Clone, Debug)]
pub struct BranchOptions {
    /// The free parameter and the fixed one.
    pub free: Free,
    /// Range of the free parameter.
    pub range: [f64; 2],
    /// Start at the upper end of the range and continue downward.
    pub from_max: bool,
    /// Largest step (scaled arclength; the parameter is scaled by its range).
    pub h_max: f64,
    /// Step cap.
    pub max_steps: usize,
    /// Stability.
    pub stability: StabilityMethod,
    /// Period-doubling test (ν = 1).
    pub detect_pd: bool,
    /// Runaway bound on the nonlinear coordinates (|q| over the period).
    pub max_amplitude: f64,
    /// Newton tolerance (scaled correction).
    pub tol: f64,
    /// End the branch at its first period doubling (a threshold search).
    pub stop_at_pd: bool,
}

/// Stage of a branch computation, for progress reports.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stage {
    /// Reaching the first point (Newton, load ramp, load path, harmonics).
    Start,
    /// Continuation (after a point).
    Continuation,
    /// A monodromy level of a point's stability.
    Stability,
}

/// A progress report of a branch.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BranchProgress {
    /// Points so far.
    pub points: usize,
    /// Ω of the current point.
    pub big_omega: f64,
    /// λ of the current point.
    pub lambda: f64,
    /// What is being computed.
    pub stage: Stage,
    /// Steps per base period of the monodromy level just computed (stage Stability).
    pub stability_steps: usize,
}

/// How the first point of a branch was reached.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "camelCase")]
pub enum StartKind {
    /// Newton from rest (the linear response after one step).
    Rest,
    /// Newton through a geometric ramp of the load from 1e−3 λ.
    LoadRamp,
    /// The force response at the first Ω, continued from 1e−3 λ through its folds.
    LoadPath,
    /// The solution with fewer harmonics (H = 1, 3, …) as the start of the next.
    Harmonics,
    /// Given coefficients (refined by Newton).
    Given,
    /// From inside the window: a start at an interior Ω, continued back to the first Ω.
    Window,
    /// A branch switch.
    Switch,
}

/// Kind of special point.
#[cfg_attr(test, derive(ts_rs::TS))]
#[cfg_attr(test, ts(rename = "PeriodicSpecialKind"))]
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum SpecialKind {
    /// Fold.
    LP,
    /// Branch point.
    BP,
    /// Period doubling.
    PD,
    /// Neimark–Sacker.
    NS,
    /// Lift-off onset (a contact model): the smallest contact force over the period reaches 0,
    /// from permanent contact (φ > 0) before the point to contact lost over part of the
    /// period after it, in the continuation's direction; with its contact.
    LiftOff,
    /// Landing: the reverse crossing of φ (contact lost before, permanent after).
    Landing,
    /// Touch: the largest unclipped contact force over the period reaches 0 from below, a
    /// contact open over the whole period before it touches after it (a clearance closing).
    Touch,
    /// Release: the reverse of Touch, every sample of the contact open after the point.
    Release,
}

/// One periodic solution.
#[derive(Clone, Debug)]
pub struct HbPoint {
    /// Ω.
    pub big_omega: f64,
    /// λ.
    pub lambda: f64,
    /// Harmonic coefficients of q (slots × n_q).
    pub z: Vec<f64>,
    /// Floquet multipliers (empty without stability).
    pub multipliers: Vec<Complex<f64>>,
    /// Estimated error of the multipliers near the unit circle (None without stability).
    pub multiplier_error: Option<f64>,
    /// Steps per base period of the finest monodromy level (0 without stability).
    pub stability_steps: usize,
    /// Verdict (None without stability).
    pub verdict: Option<Verdict>,
    /// Stable: Some(true) or Some(false) when decided, None when undecided or without stability.
    pub stable: Option<bool>,
    /// The multipliers contradict the determinant count after refinement, or this is a located
    /// fold or branch point (module doc, "Stability"; false without stability): undecided
    /// unless a complex or negative multiplier lies beyond 1 + error.
    pub conflict: bool,
    /// Newton iterations of its corrector.
    pub iterations: usize,
    /// ‖R‖∞.
    pub residual: f64,
    /// Unit tangent (scaled), for branch switching.
    pub tangent: Vec<f64>,
}

/// A refined special point.
#[derive(Clone, Debug)]
pub struct HbSpecial {
    /// Kind.
    pub kind: SpecialKind,
    /// Index of the point on the branch.
    pub index: usize,
    /// The contact of a grazing point (LiftOff, Landing: the one whose force reaches 0 first;
    /// Touch, Release: the one that comes closest to closing); None for the others.
    pub contact: Option<usize>,
}

/// A branch.
#[derive(Clone, Debug)]
pub struct HbBranch {
    /// ν of the basis (ω_b = Ω/ν).
    pub nu: usize,
    /// Points in continuation order (special points included).
    pub points: Vec<HbPoint>,
    /// Special points.
    pub special: Vec<HbSpecial>,
    /// Why it ended.
    pub stop: ArcStop,
    /// Accepted and rejected steps.
    pub steps: usize,
    /// Rejected steps.
    pub rejected: usize,
    /// Jacobian evaluations of the continuation (correctors and tangents).
    pub jacobians: usize,
    /// How the first point was reached.
    pub start: StartKind,
}

/// Where the force response at the first Ω of a window (the load path of the start) ended
/// when it did not reach λ: what a caller needs to choose another load.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LoadPathEnd {
    /// λ of its last point.
    pub lambda: f64,
    /// Largest λ it reached.
    pub lambda_max: f64,
    /// Folds (turns of λ) along it.
    pub folds: usize,
    /// λ of the first fold (below it the response at this Ω is unique), if any.
    pub first_fold: Option<f64>,
    /// Points it took.
    pub points: usize,
    /// Why it ended.
    pub stop: ArcStop,
}

impl LoadPathEnd {
    /// From the λ values of the path's points, in order.
    pub fn of(lambdas: &[f64], stop: ArcStop) -> LoadPathEnd {
        let mut folds = 0;
        let mut first_fold = None;
        let mut dir = 0.0;
        for w in lambdas.windows(2) {
            let d = w[1] - w[0];
            if d == 0.0 {
                continue;
            }
            if dir != 0.0 && d.signum() != dir {
                folds += 1;
                first_fold.get_or_insert(w[0]);
            }
            dir = d.signum();
        }
        LoadPathEnd {
            lambda: lambdas.last().copied().unwrap_or(0.0),
            lambda_max: lambdas.iter().copied().fold(0.0, f64::max),
            folds,
            first_fold,
            points: lambdas.len(),
            stop,
        }
    }
}

/// The cancel state of a branch computation: its progress callback returned false, or the
/// heartbeat's did ([`crate::heartbeat`]).
struct Cancelled<'a>(&'a Cell<bool>);

impl Cancelled<'_> {
    fn get(&self) -> bool {
        self.0.get() || crate::heartbeat::cancelled()
    }
    fn set(&self, v: bool) {
        self.0.set(v)
    }
}

/// Failure before the first point.
#[derive(Clone, Debug, PartialEq)]
pub enum BranchError {
    /// No start converged at the first parameter value (rest, load ramp, load path, harmonic
    /// homotopy); `load_path`: where the force response at the first Ω ended and why, if it
    /// was tried and did not reach λ.
    NoStart { big_omega: f64, lambda: f64, load_path: Option<LoadPathEnd> },
    /// The continuation could not start (singular Jacobian).
    Singular,
    /// Cancelled by the progress callback before the first point.
    Cancelled,
}

impl std::fmt::Display for BranchError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            BranchError::NoStart { big_omega, lambda, load_path } => {
                write!(f, "no periodic solution converged at Omega = {}, lambda = {} (tried: Newton from rest, a load ramp from 1e-3 lambda, the force response at this Omega, and fewer harmonics first)", crate::text::num(*big_omega), crate::text::num(*lambda))?;
                use crate::text::num;
                match load_path {
                    Some(e) if e.stop == ArcStop::Runaway => write!(f, "; the force response at this Omega leaves the model (a balancer angle beyond maxAngle) at lambda = {}", num(e.lambda)),
                    Some(e) if e.folds >= 4 => write!(
                        f,
                        "; the force response at this Omega folds back {} times (the first fold at lambda = {}) and reaches at most lambda = {} in {} points ({:?}): no periodic response connected to rest reaches this load at this Omega (below lambda = {} the path has no fold)",
                        e.folds,
                        num(e.first_fold.unwrap_or(e.lambda_max)),
                        num(e.lambda_max),
                        e.points,
                        e.stop,
                        num(e.first_fold.unwrap_or(e.lambda_max))
                    ),
                    Some(e) => write!(f, "; the force response at this Omega ended at lambda = {} ({:?}, largest lambda reached {})", num(e.lambda), e.stop, num(e.lambda_max)),
                    None => Ok(()),
                }
            }
            BranchError::Singular => write!(f, "the harmonic-balance Jacobian is singular at the starting point"),
            BranchError::Cancelled => write!(f, "cancelled before the first point"),
        }
    }
}

/// `sign(det A) · |det A|^{1/m}` from an LU factorization (a continuous, sign-changing
/// normalized determinant).
pub fn normalized_det(a: nalgebra::DMatrix<f64>) -> f64 {
    let m = a.nrows();
    if m == 0 {
        return 1.0;
    }
    let lu = a.lu();
    let u = lu.u();
    let mut sign = if lu.p().determinant::<f64>() < 0.0 { -1.0 } else { 1.0 };
    let mut logs = 0.0;
    for i in 0..m {
        let d = u[(i, i)];
        if d == 0.0 {
            return 0.0;
        }
        if d < 0.0 {
            sign = -sign;
        }
        logs += d.abs().ln();
    }
    sign * (logs / m as f64).exp()
}

/// The orbit Q = z at (Ω, λ) with its interface motion `u` in the basis of `hb`.
fn orbit_view<'a, M: HbModel + ?Sized>(hb: &Hb<M>, z: &'a [f64], u: &'a [f64], big_omega: f64, lambda: f64) -> OrbitView<'a> {
    OrbitView { h: hb.basis.h, q: z, u, big_omega, lambda, nu: hb.nu }
}

/// Multipliers of the orbit (Q = z at Ω, λ) with its interface motion `u` (from its
/// evaluation) and their error ([`floquet`]; for a model with contacts
/// [`super::unilateral::floquet_located`], the step grids cut at the switching instants);
/// `tick` after each monodromy level.
pub fn orbit_floquet<M: HbModel + ?Sized>(hb: &Hb<M>, z: &[f64], u: &[f64], big_omega: f64, lambda: f64, o: &MonodromyOptions, tick: &mut dyn FnMut(usize) -> bool) -> Option<Floquet> {
    orbit_floquet_to(hb, z, u, big_omega, lambda, o, 0, tick)
}

/// [`orbit_floquet`] refined at least until the finest level has `min_steps` steps (within
/// the cap `o.max_steps`; [`floquet_to`], [`floquet_located_to`]).
#[allow(clippy::too_many_arguments)]
pub fn orbit_floquet_to<M: HbModel + ?Sized>(hb: &Hb<M>, z: &[f64], u: &[f64], big_omega: f64, lambda: f64, o: &MonodromyOptions, min_steps: usize, tick: &mut dyn FnMut(usize) -> bool) -> Option<Floquet> {
    let orb = orbit_view(hb, z, u, big_omega, lambda);
    let mut n = o.steps / 2;
    let mut t = || {
        n *= 2;
        tick(n)
    };
    match (hb.model.n_contacts() > 0, min_steps) {
        (true, 0) => floquet_located(hb.model, &orb, o, &mut t),
        (true, _) => floquet_located_to(hb.model, &orb, o, min_steps, &mut t),
        (false, _) => floquet_to(hb.model, &orb, o, min_steps, &mut t),
    }
}

/// The sign of det ∂R/∂Q of an evaluation with the Jacobian (0 without one, or singular):
/// the determinant count of [`super::stability::count_conflict`].
pub fn jacobian_det_sign(e: &HbEval) -> f64 {
    e.jac.as_ref().map_or(0.0, |j| {
        let d = normalized_det(j.clone());
        if d.is_finite() { d.signum() * (d != 0.0) as u8 as f64 } else { 0.0 }
    })
}

/// The determinant count of a point's multipliers (module doc, "Stability"): where the
/// count of real multipliers beyond +1 contradicts `det_sign`, the multipliers refined to the
/// step cap by `refine` (None: cancelled or failed, the first ones kept), and the point
/// marked `conflict` (undecided) if they still contradict it.
pub fn settle_count(f: &mut Floquet, det_sign: f64, refine: impl FnOnce() -> Option<Floquet>) {
    if !count_conflict(&f.multipliers, det_sign) {
        return;
    }
    if let Some(g) = refine() {
        *f = g;
    }
    f.conflict = count_conflict(&f.multipliers, det_sign);
}

/// The multipliers of one monodromy level of `steps` per base period (the NS test's base
/// level): [`level_multipliers`], for a model with contacts on the grid cut at the switching
/// instants.
fn base_multipliers<M: HbModel + ?Sized>(hb: &Hb<M>, orb: &OrbitView, o: &MonodromyOptions, steps: usize) -> Option<Vec<Complex<f64>>> {
    if hb.model.n_contacts() > 0 {
        eigenvalues(&monodromy_with_breaks(hb.model, orb, &MonodromyOptions { steps, ..*o }, &located_breaks(hb.model, orb, o))?)
    } else {
        level_multipliers(hb.model, orb, o, steps)
    }
}

/// Neimark–Sacker test of a set of multipliers (genuinely complex pairs only).
pub fn ns_test(mult: &[Complex<f64>]) -> f64 {
    mult.iter().filter(|r| r.im > 0.0 && genuinely_complex(r)).map(|r| 1.0 - r.norm()).product()
}

/// The period-doubling test at a point of an Ω-periodic branch, from its evaluation with the
/// Jacobian.
pub fn pd_test<M: HbModel + ?Sized>(hb: &Hb<M>, e: &HbEval, big_omega: f64) -> f64 {
    if !crate::heartbeat::beat() {
        return f64::NAN;
    }
    match hb.odd_jacobian(e, big_omega) {
        Some(j) if crate::heartbeat::beat() => normalized_det(j),
        _ => f64::NAN,
    }
}

/// What the observer keeps of a point.
#[derive(Clone, Debug)]
struct Payload {
    /// Multipliers with their error (None without stability, or skipped).
    floquet: Option<Floquet>,
    /// The verdict carried from the last computed point where the monodromy was skipped
    /// ([`super::schedule`]).
    carried: Option<Verdict>,
    /// The grazing test functions of a model with contacts.
    extremes: Option<ContactExtremes>,
}

/// Angle below which a complex pair counts as a real pair split by the time discretization
/// (module doc).
pub const SPLIT_ANGLE: f64 = 0.1;

/// Whether a multiplier is a "genuinely complex" one for the verdict and the NS test.
pub fn genuinely_complex(r: &Complex<f64>) -> bool {
    r.im.abs() > SPLIT_ANGLE.sin() * r.norm()
}

/// Newton at fixed (Ω, λ) from `z0` (None: rest), then, if it fails, through a geometric
/// ramp of the load from 1e−3 λ (10, 20, then 40 stages); which of the two worked.
pub fn start_point<M: HbModel + ?Sized>(hb: &Hb<M>, z0: Option<&[f64]>, big_omega: f64, lambda: f64, tol: f64) -> Option<(Vec<f64>, StartKind)> {
    let zero = vec![0.0; hb.dim()];
    let first = z0.unwrap_or(&zero);
    if let Some(s) = solve_fixed(hb, first, big_omega, lambda, tol, 1e-12, 30) {
        return Some((s.z, StartKind::Rest));
    }
    // ramp: λ_k = λ (1e−3)^{1 − k/K}, doubling the stages when a stage fails
    for stages in [10usize, 20, 40] {
        let mut z = zero.clone();
        let mut ok = true;
        for k in 0..=stages {
            let lk = lambda * 1e-3f64.powf(1.0 - k as f64 / stages as f64);
            match solve_fixed(hb, &z, big_omega, lk, tol, 1e-12, 30) {
                Some(s) => z = s.z,
                None => {
                    ok = false;
                    break;
                }
            }
        }
        if ok {
            return Some((z, StartKind::LoadRamp));
        }
    }
    None
}

/// How a branch starts.
#[derive(Clone, Debug)]
pub enum Start {
    /// From rest at the first parameter value ([`start_point`]).
    Rest,
    /// From coefficients solving R = 0 (refined by Newton) at the first parameter value.
    At(Vec<f64>),
    /// From a point (coefficients, parameter value) in a direction (coefficients' part; the
    /// parameter's component zero): a branch switch at a pitchfork, whose first point solves
    /// R = 0 at a step h0 along the direction.
    Switch { z: Vec<f64>, p: f64, dir: Vec<f64> },
}

/// Step cap of the load path of a start ([`load_path_start`]): measured, a path that has not
/// reached λ after 400 points has folded back dozens of times and does not reach it after
/// 4,000 either (`table1-exact` at Ω = 0.3: at most λ = 4.74e−3 of 8.27e−3 in 4,889 points).
pub const LOAD_PATH_STEPS: usize = 400;

/// A start at (Ω, λ) reached along the force response at fixed Ω from 1e−3 λ (pseudo-arclength
/// through its folds): for windows whose first Ω has a strongly nonlinear response, where
/// Newton and the load ramp of [`start_point`] fail. Frequency responses only.
fn load_path_start<M: HbModel + ?Sized>(hb: &Hb<M>, o: &BranchOptions, big_omega: f64, lambda: f64, progress: &mut dyn FnMut(&BranchProgress) -> bool) -> Result<Vec<f64>, Option<LoadPathEnd>> {
    if !matches!(o.free, Free::Omega { .. }) {
        return Err(None);
    }
    // its own step cap: a caller's small maxSteps is for the branch, not for its start
    let lo = BranchOptions { free: Free::Lambda { big_omega }, range: [1e-3 * lambda, lambda], from_max: false, stability: StabilityMethod::Off, detect_pd: false, stop_at_pd: false, max_steps: LOAD_PATH_STEPS, ..o.clone() };
    let br = continue_branch(hb, &lo, Start::Rest, &mut |pr| progress(&BranchProgress { stage: Stage::Start, ..*pr })).map_err(|_| None)?;
    let last = br.points.last().ok_or(None)?;
    if br.stop == ArcStop::RangeEnd && (last.lambda - lambda).abs() <= 1e-9 * lambda {
        Ok(last.z.clone())
    } else {
        Err(Some(LoadPathEnd::of(&br.points.iter().map(|p| p.lambda).collect::<Vec<_>>(), br.stop)))
    }
}

/// The first point of a branch at (Ω, λ) (module doc, "Start"): Newton from rest, the load
/// ramp, the load path, and then the harmonic homotopy: the same start with H = 1, its
/// solution padded with zeros as Newton's start for H = 3, 5, … up to H (each level with the
/// samples per harmonic of `hb`). None if every start fails.
fn reach_start<M: HbModel + ?Sized>(hb: &Hb<M>, o: &BranchOptions, big_omega: f64, lambda: f64, homotopy: bool, progress: &mut dyn FnMut(&BranchProgress) -> bool) -> Result<(Vec<f64>, StartKind), Option<LoadPathEnd>> {
    let report = |progress: &mut dyn FnMut(&BranchProgress) -> bool| progress(&BranchProgress { points: 0, big_omega, lambda, stage: Stage::Start, stability_steps: 0 });
    if let Some(r) = start_point(hb, None, big_omega, lambda, o.tol) {
        return Ok(r);
    }
    if !report(progress) {
        return Err(None);
    }
    let path_end = match load_path_start(hb, o, big_omega, lambda, progress) {
        Ok(z) => return Ok((z, StartKind::LoadPath)),
        Err(e) => e,
    };
    let h = hb.basis.h;
    // a load path that runs away does not come back with more harmonics
    if !homotopy || h < 2 || matches!(path_end, Some(LoadPathEnd { stop: ArcStop::Runaway, .. })) || !report(progress) {
        return Err(path_end);
    }
    let nq = hb.model.nq();
    let per = (hb.basis.n as f64 / (2 * h + 1) as f64).max(1.0);
    let lower = |k: usize| Hb::new(hb.model, k, ((per * (2 * k + 1) as f64).ceil() as usize).max(2 * k + 2), hb.nu);
    let (mut z, _) = reach_start(&lower(1), o, big_omega, lambda, false, progress).map_err(|_| path_end)?;
    let mut k = 1;
    while k < h {
        // pad the coefficients of H = k to the next level (slots [c0, a1, b1, …] × n_q)
        let next = (k + 2).min(h);
        let hk = if next == h { None } else { Some(lower(next)) };
        let target = hk.as_ref().unwrap_or(hb);
        let mut zn = vec![0.0; target.dim()];
        zn[..z.len()].copy_from_slice(&z);
        debug_assert_eq!(zn.len(), nq * (2 * next + 1));
        z = solve_fixed(target, &zn, big_omega, lambda, o.tol, 1e-12, 30).ok_or(path_end)?.z;
        if !report(progress) {
            return Err(path_end);
        }
        k = next;
    }
    Ok((z, StartKind::Harmonics))
}

/// A start of a frequency response reached from inside the window (module doc, "Start"): the
/// first of Ω = Ω₀ + f (Ω₁ − Ω₀), f = 1/8, 1/4, 1/2, where [`reach_start`] succeeds, then the
/// frequency response from there back to Ω₀ (no stability): its solution at Ω₀ if it gets
/// there, else the interior start itself (the branch then begins inside the window, at the
/// returned Ω).
fn window_start<M: HbModel + ?Sized>(hb: &Hb<M>, o: &BranchOptions, progress: &mut dyn FnMut(&BranchProgress) -> bool) -> Option<(Vec<f64>, f64)> {
    let Free::Omega { lambda } = o.free else { return None };
    let [w0, w1] = o.range;
    for f in [0.125, 0.25, 0.5] {
        let wf = if o.from_max { w1 - f * (w1 - w0) } else { w0 + f * (w1 - w0) };
        let Ok((z, _)) = reach_start(hb, o, wf, lambda, true, progress) else { continue };
        // back to the window's first Ω
        let back = BranchOptions { range: if o.from_max { [wf, w1] } else { [w0, wf] }, from_max: !o.from_max, stability: StabilityMethod::Off, detect_pd: false, stop_at_pd: false, ..o.clone() };
        let target = if o.from_max { w1 } else { w0 };
        if let Ok(br) = continue_branch(hb, &back, Start::At(z.clone()), &mut |pr| progress(&BranchProgress { stage: Stage::Start, ..*pr })) {
            if let Some(last) = br.points.last() {
                if br.stop == ArcStop::RangeEnd && (last.big_omega - target).abs() <= 1e-12 * target.abs().max(1.0) {
                    return Some((last.z.clone(), target));
                }
            }
        }
        return Some((z, wf));
    }
    None
}

/// Continue a branch (module doc). `progress` returning false cancels.
pub fn continue_branch<M: HbModel + ?Sized>(hb: &Hb<M>, o: &BranchOptions, start: Start, progress: &mut dyn FnMut(&BranchProgress) -> bool) -> Result<HbBranch, BranchError> {
    let m = hb.dim();
    let mut p0 = match &start {
        Start::Switch { p, .. } => *p,
        _ => {
            if o.from_max {
                o.range[1]
            } else {
                o.range[0]
            }
        }
    };
    let (w0, l0) = match o.free {
        Free::Omega { lambda } => (p0, lambda),
        Free::Lambda { big_omega } => (big_omega, p0),
    };
    // cancelled by the progress callback, or through the heartbeat (crate::heartbeat)
    let cancelled_flag = Cell::new(false);
    let cancelled = Cancelled(&cancelled_flag);
    let progress = RefCell::new(progress);
    let report = |pr: &BranchProgress| -> bool {
        if cancelled.get() {
            return false;
        }
        let go = (progress.borrow_mut())(pr);
        if !go {
            cancelled.set(true);
        }
        go
    };
    let (z0, switch_dir, start_kind) = match &start {
        Start::At(z) => (z.clone(), None, StartKind::Given),
        Start::Rest => match reach_start(hb, o, w0, l0, true, &mut |pr| report(pr)) {
            Ok((z, k)) => (z, None, k),
            Err(_) if cancelled.get() => return Err(BranchError::Cancelled),
            Err(load_path) => match window_start(hb, o, &mut |pr| report(pr)) {
                Some((z, wf)) => {
                    p0 = wf;
                    (z, None, StartKind::Window)
                }
                None if cancelled.get() => return Err(BranchError::Cancelled),
                None => return Err(BranchError::NoStart { big_omega: w0, lambda: l0, load_path }),
            },
        },
        Start::Switch { z, dir, .. } => (z.clone(), Some(dir.clone()), StartKind::Switch),
    };
    let prob = HbArc::new(hb, o.free);
    // a model with contacts: the grazing tests (module doc)
    let contacts = hb.model.n_contacts() > 0;
    let n_tests = if contacts { 5 } else { 3 };
    let mut y0 = DVector::zeros(m + 1);
    y0.rows_mut(0, m).copy_from_slice(&z0);
    y0[m] = p0;
    let zs = z0.iter().map(|v| v * v).sum::<f64>().sqrt().max(1e-9);
    let mut scale = DVector::from_element(m + 1, zs);
    scale[m] = (o.range[1] - o.range[0]).abs().max(1e-12);
    let mut dir = DVector::zeros(m + 1);
    match &switch_dir {
        Some(d) => {
            // the direction's size in the coefficients' scale
            let nd = d.iter().map(|v| v * v).sum::<f64>().sqrt().max(1e-300);
            for i in 0..m {
                dir[i] = d[i] / nd * zs;
            }
        }
        None => dir[m] = if o.from_max { -1.0 } else { 1.0 },
    }
    let st = ArcSettings {
        scale,
        h0: 0.2 * o.h_max,
        h_min: 1e-7,
        h_max: o.h_max,
        max_steps: o.max_steps,
        max_newton: 12,
        tol: o.tol,
        max_turn: 1.0,
        param: m,
        range: o.range,
        refine_iterations: 30,
        chord: true,
        // LP, PD and NS refined to the crossing (NS: each trial a monodromy)
        // with contacts, the grazing tests too (φ_min, φ_max: one evaluation per trial)
        refine: vec![true; n_tests],
        stop_on_test: if o.stop_at_pd { Some(1) } else { None },
        adapt: (0..m).collect(),
        // the damped fallback of the corrector across the kinks of a clipped force
        damped: contacts,
    };
    // subharmonic branches (ν = 2) end when they return to the Ω-periodic one: the odd
    // harmonics of Ω/2 vanish again
    let odd_norm = |y: &DVector<f64>| -> f64 {
        let nq = hb.model.nq();
        (0..=hb.basis.h).filter(|k| k % 2 == 1).map(|k| (0..nq).map(|i| y[(2 * k - 1) * nq + i].powi(2) + y[2 * k * nq + i].powi(2)).sum::<f64>()).sum::<f64>().sqrt()
    };
    let max_odd = Cell::new(0.0f64);
    let last_pd = Cell::new(f64::NAN);
    let points_seen = Cell::new(0usize);
    // the monodromy only where the verdict can change (super::schedule): Ω-periodic branches
    // with the PD test of a smooth model (with contacts a grazing can change the multipliers
    // between two points without any of the schedule's tests seeing it: every point computed)
    let sched = RefCell::new(Schedule::new(match o.stability {
        StabilityMethod::Monodromy(mo) if o.detect_pd && hb.nu == 1 && !contacts => mo.skip,
        _ => 0,
    }));
    let scale_ref = st.scale.clone();
    let mut observe = |y: &DVector<f64>, t: &DVector<f64>, which: Option<usize>| -> Observation<Payload> {
        // cancelled: no tests (their LU factorizations are the longest uninterrupted work of
        // a point), and the curve ends here
        if cancelled.get() {
            return Observation { tests: vec![f64::NAN; n_tests], payload: Payload { floquet: None, carried: None, extremes: None }, runaway: false, stop: true };
        }
        let z = &y.as_slice()[..m];
        let (w, l) = prob.params(y);
        let lp = t[m];
        // the corrector's last evaluation (within 1e3 tol of y in the starting scale)
        let (fl, carried, ns, pd, ex) = prob.with_eval_at(y, &scale_ref, 1e3 * o.tol, |e| {
            let mut fl = None;
            let mut ns = 1.0;
            let mut skip = false;
            let pts = points_seen.get();
            let point_floquet = |e: &HbEval, mo: &MonodromyOptions| orbit_floquet(hb, z, &e.u, w, l, mo, &mut |n| report(&BranchProgress { points: pts, big_omega: w, lambda: l, stage: Stage::Stability, stability_steps: n }));
            if let (StabilityMethod::Monodromy(mo), Some(e)) = (o.stability, e) {
                if which.is_none() && !cancelled.get() {
                    skip = sched.borrow().may_skip(lp);
                    if !skip {
                        fl = point_floquet(e, &mo);
                        if let Some(f) = &fl {
                            ns = ns_test(&f.base);
                        }
                    }
                } else if which == Some(2) && !cancelled.get() {
                    // a trial of the NS refinement: the base level only
                    if let Some(mu) = base_multipliers(hb, &orbit_view(hb, z, &e.u, w, l), &mo, 2 * mo.steps) {
                        ns = ns_test(&mu);
                    }
                    report(&BranchProgress { points: pts, big_omega: w, lambda: l, stage: Stage::Stability, stability_steps: 2 * mo.steps });
                }
            }
            // The PD test at accepted points only where a multiplier lies near −1
            // (|ρ + 1| < 0.3): det J_odd changes sign only when a real multiplier passes −1, and
            // multipliers move continuously, so elsewhere its last value is carried (always
            // computed at refinement trials, at the first point and without stability).
            let want_pd = o.detect_pd && hb.nu == 1 && (which.is_none() || which == Some(1));
            let sc = sched.borrow();
            let near_minus_one = fl.as_ref().or(if skip { sc.last() } else { None }).is_none_or(|f| f.multipliers.iter().any(|r| (r + 1.0).norm() < 0.3 + f.error));
            let pd = match (e, want_pd) {
                (Some(e), true) if !cancelled.get() && (which.is_some() || near_minus_one || last_pd.get().is_nan()) => {
                    let v = pd_test(hb, e, w);
                    if which.is_none() {
                        last_pd.set(v);
                    }
                    v
                }
                (Some(_), true) => last_pd.get(),
                (None, true) => f64::NAN,
                _ => 1.0,
            };
            drop(sc);
            let mut carried = None;
            if let (StabilityMethod::Monodromy(mo), Some(e), true) = (o.stability, e, which.is_none()) {
                // a PD test that changed sign: the monodromy after all (schedule rule 2)
                if skip && sched.borrow().pd_changed(pd) && !cancelled.get() {
                    skip = false;
                    fl = point_floquet(e, &mo);
                    ns = fl.as_ref().map_or(1.0, |f| ns_test(&f.base));
                }
                // the determinant count (module doc, "Stability"): a contradiction refined to
                // the step cap, and undecided if it stays (the NS test keeps the base level)
                if let Some(f) = fl.as_mut() {
                    let pts = points_seen.get();
                    settle_count(f, jacobian_det_sign(e), || {
                        if cancelled.get() {
                            return None;
                        }
                        orbit_floquet_to(hb, z, &e.u, w, l, &mo, mo.max_steps, &mut |n| report(&BranchProgress { points: pts, big_omega: w, lambda: l, stage: Stage::Stability, stability_steps: n }))
                    });
                }
                let mut sc = sched.borrow_mut();
                if let Some(f) = &fl {
                    sc.computed(f, [lp, pd, ns], &genuinely_complex);
                } else if skip {
                    let (v, n) = sc.skipped();
                    carried = Some(v);
                    ns = n;
                }
            }
            // the grazing tests, from the same evaluation (or one of their own)
            let ex = if !contacts || cancelled.get() {
                None
            } else {
                match e {
                    Some(e) => contact_extremes(hb, z, &e.u, w, l),
                    None => hb.eval(z, w, l, Want::default()).ok().and_then(|e| contact_extremes(hb, z, &e.u, w, l)),
                }
            };
            (fl, carried, ns, pd, ex)
        });
        let runaway = {
            let qs = hb.q_samples(z, w / hb.nu as f64);
            qs[0].iter().fold(0.0f64, |a, v| a.max(v.abs())) > o.max_amplitude
        };
        let mut stop = false;
        if which.is_none() {
            points_seen.set(points_seen.get() + 1);
        }
        if hb.nu == 2 && which.is_none() {
            let on = odd_norm(y);
            max_odd.set(max_odd.get().max(on));
            stop = points_seen.get() > 4 && on < 1e-3 * max_odd.get();
        }
        let mut tests = vec![lp, pd, ns];
        if contacts {
            tests.push(ex.map_or(f64::NAN, |x| x.min.0));
            tests.push(ex.map_or(f64::NAN, |x| x.max.0));
        }
        Observation { tests, payload: Payload { floquet: fl, carried, extremes: ex }, runaway, stop }
    };
    let mut prog = |steps: usize, y: &DVector<f64>| {
        let (w, l) = prob.params(y);
        report(&BranchProgress { points: steps, big_omega: w, lambda: l, stage: Stage::Continuation, stability_steps: 0 })
    };
    let mut curve: ArcCurve<Payload> = match switch_dir {
        None => trace(&prob, &y0, &dir, &st, &mut observe, &mut prog),
        Some(_) => trace_from(&prob, &y0, &dir, &st, &mut observe, &mut prog),
    }
    .map_err(|_| if cancelled.get() { BranchError::Cancelled } else { BranchError::Singular })?;
    if cancelled.get() {
        curve.stop = ArcStop::Cancelled;
    }
    // NS points: their multipliers refined one level beyond the base (4 × steps), to confirm
    // the crossing (module doc)
    if let StabilityMethod::Monodromy(mo) = o.stability {
        for s in curve.special.iter_mut().filter(|s| s.test == 2) {
            if cancelled.get() {
                break;
            }
            let (w, l) = prob.params(&s.point.y);
            let z = &s.point.y.as_slice()[..m];
            let Ok(e) = hb.eval(z, w, l, Want { jac: true, ..Default::default() }) else { continue };
            let orb = orbit_view(hb, z, &e.u, w, l);
            let pts = s.index;
            let mut tick = || report(&BranchProgress { points: pts, big_omega: w, lambda: l, stage: Stage::Stability, stability_steps: 0 });
            let refined = if contacts { floquet_located_to(hb.model, &orb, &mo, 4 * mo.steps, &mut tick) } else { floquet_to(hb.model, &orb, &mo, 4 * mo.steps, &mut tick) };
            if let Some(mut f) = refined {
                // the determinant count at this level (no further refinement)
                f.conflict = count_conflict(&f.multipliers, jacobian_det_sign(&e));
                let idx = s.index + 1;
                if let Some(p) = curve.points.get_mut(idx) {
                    p.obs.payload.floquet = Some(f.clone());
                }
                s.point.obs.payload.floquet = Some(f);
            }
        }
    }
    // a fold or a branch point itself: the located zero of the determinant, where the harmonic
    // balance has a multiplier +1; undecided whatever the monodromy's (module doc, "Stability")
    for s in curve.special.iter_mut().filter(|s| s.test == 0 || s.test == TEST_BP) {
        if let Some(f) = s.point.obs.payload.floquet.as_mut() {
            f.conflict = true;
        }
        if let Some(f) = curve.points.get_mut(s.index + 1).and_then(|p| p.obs.payload.floquet.as_mut()) {
            f.conflict = true;
        }
    }
    let with_stability = o.stability != StabilityMethod::Off;
    let points: Vec<HbPoint> = curve
        .points
        .iter()
        .map(|p| {
            let (w, l) = prob.params(&p.y);
            let fl = p.obs.payload.floquet.as_ref().filter(|_| with_stability);
            let verdict = fl.map(|f| f.verdict()).or(p.obs.payload.carried.filter(|_| with_stability));
            HbPoint {
                big_omega: w,
                lambda: l,
                z: p.y.as_slice()[..m].to_vec(),
                multipliers: fl.map(|f| f.multipliers.clone()).unwrap_or_default(),
                multiplier_error: fl.map(|f| f.error),
                stability_steps: fl.map_or(0, |f| f.steps),
                verdict,
                conflict: fl.is_some_and(|f| f.conflict),
                stable: match verdict {
                    Some(Verdict::Stable) => Some(true),
                    Some(Verdict::Unstable) => Some(false),
                    _ => None,
                },
                iterations: p.iterations,
                residual: p.residual,
                tangent: p.t.iter().copied().collect(),
            }
        })
        .collect();
    // NS crossings of the base level that the refined multipliers do not confirm (module doc)
    let confirmed = |s: &&ArcSpecial<Payload>| {
        s.test != 2
            || s.point.obs.payload.floquet.as_ref().is_none_or(|f| f.multipliers.iter().any(|r| r.im > 0.0 && genuinely_complex(r) && (r.norm() - 1.0).abs() <= f.error.max(1e-6)))
    };
    let special = curve
        .special
        .iter()
        .filter(confirmed)
        .map(|s| {
            // a grazing test's direction: its sign at the point before (curve order)
            let before = curve.points.get(s.index).and_then(|p| p.obs.tests.get(s.test).copied()).unwrap_or(f64::NAN);
            let ex = s.point.obs.payload.extremes;
            let (kind, contact) = match s.test {
                TEST_BP => (SpecialKind::BP, None),
                0 => (SpecialKind::LP, None),
                1 => (SpecialKind::PD, None),
                2 => (SpecialKind::NS, None),
                3 => (if before > 0.0 { SpecialKind::LiftOff } else { SpecialKind::Landing }, ex.map(|x| x.min.1)),
                _ => (if before < 0.0 { SpecialKind::Touch } else { SpecialKind::Release }, ex.map(|x| x.max.1)),
            };
            HbSpecial { kind, index: s.index + 1, contact }
        })
        .collect();
    Ok(HbBranch { nu: hb.nu, points, special, stop: curve.stop, steps: curve.steps, rejected: curve.rejected, jacobians: curve.jacobians, start: start_kind })
}
