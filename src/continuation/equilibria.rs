//! Equilibria of `u' = R(u, p)` on the pseudo-arclength engine ([`super::arclength`]): the
//! adapter from a problem `R(u, p)` with its derivatives to the engine's curve
//! `F(y) = R(u, p)`, `y = (u, p) ∈ ℝ^{n+1}`, `F_y = [R_u R_p]`, and its observer (Keller 1977;
//! Allgower & Georg 2003, ch. 2; Seydel 2010, §4.5–4.7 for the test functions).
//!
//! Scaled variables `ŷ = (u/s_u, (p − p0)/s_p)` (the engine's origin at p0,
//! [`ArcMethod::equilibria`]: corrector tolerance relative to `1 + ‖ŷ‖∞`, raw bordered
//! determinant, Illinois to round-off). Stability: eigenvalues of `R_u` (real Schur form) at
//! every point; stable iff every real part < 0. Special points (test sign changes between
//! consecutive points, refined by the engine's Illinois on the step length):
//! - fold (limit point, `LP`): the parameter component of the tangent, `t_p` (observer test 0);
//! - branch point (`BP`): the engine's `det [R_u R_p; tᵀ]`, which changes sign at a simple
//!   bifurcation but not at a fold;
//! - Hopf (`HB`): `∏_{i<j} (μ_i + μ_j)` over the eigenvalues μ of `R_u` (observer test 1),
//!   kept only if the pair crossing is complex and the count of unstable real eigenvalues does
//!   not change (a neutral saddle, μ_i = −μ_j real, also zeroes it).
//!
//! On a secondary branch ([`Settings::return_components`]) the observer's event hook turns a
//! fold or branch point where those components vanish into the branch's return (a BP), and
//! [`Settings::stop_at_branch_point`] ends the curve there
//! ([`super::arclength::ArcSettings::stop_on_test`]).
//! Branch switching at a BP: [`branch_direction`] ([`super::bifurcation::bp_direction`]) and
//! [`continue_from_branch_point`] ([`super::arclength::ArcStart::Along`]).
//!
//! Step control, caps and stop reasons are the engine's: ×1.5 after ≤ 3 Newton iterations,
//! ×0.5 after a failed corrector or a turn above `max_turn`, [`Stop::StepTooSmall`] below
//! `h_min`, [`Stop::MaxSteps`] after `max_steps` steps; never hangs.

use super::arclength::trace_with;
use super::problem::{ArcCurve, ArcMethod, ArcPoint, ArcProblem, ArcSettings, ArcStart, ArcStop, Event, Observation, Observer, TEST_BP};
use super::bifurcation::bp_direction;
use nalgebra::{Complex, DMatrix, DVector};
use serde::Serialize;

/// A problem `R(u, p) = 0` with its derivatives.
pub trait Problem {
    /// Number of unknowns n (without the parameter).
    fn dim(&self) -> usize;
    /// `R(u, p)`.
    fn residual(&self, u: &DVector<f64>, p: f64) -> DVector<f64>;
    /// `∂R/∂u` (n × n).
    fn jacobian(&self, u: &DVector<f64>, p: f64) -> DMatrix<f64>;
    /// `∂R/∂p`.
    fn dp(&self, u: &DVector<f64>, p: f64) -> DVector<f64>;
    /// Relative residual of a point: `|R|∞` over the size of the terms of R (default: `|R|∞`).
    fn relative_residual(&self, u: &DVector<f64>, p: f64) -> f64 {
        self.residual(u, p).amax()
    }
}

/// Continuation settings.
#[derive(Clone, Debug)]
pub struct Settings {
    /// Scale of each unknown (the step is measured in u/s_u).
    pub scale_u: Vec<f64>,
    /// Scale of the parameter.
    pub scale_p: f64,
    /// Parameter range; the branch stops (with a last point exactly on the bound) when it leaves it.
    pub p_min: f64,
    /// Upper bound of the parameter.
    pub p_max: f64,
    /// Steps, caps and tolerances of the engine (its `scale`, `param`, `range` and
    /// `stop_on_test` are set from the fields here; [`ArcSettings::default`] but 60 Illinois
    /// trials).
    pub arc: ArcSettings,
    /// Stop when a branch point is met (secondary branches that return to the primary one).
    pub stop_at_branch_point: bool,
    /// Stop when the scaled unknowns exceed this norm (runaway amplitude).
    pub max_norm: f64,
    /// Components spanning an invariant subspace the branch bifurcated from (e.g. the
    /// (p_m, q_m) of the 2:1 equations): a fold or branch point where their scaled norm is
    /// below 1e-6 is the branch's return onto the primary branch; it is reported as a BP and,
    /// with `stop_at_branch_point`, ends the branch. (At a symmetric pitchfork the secondary
    /// branch turns in p there, so its fold test also changes sign.)
    pub return_components: Vec<usize>,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            scale_u: Vec::new(),
            scale_p: 1.0,
            p_min: f64::NEG_INFINITY,
            p_max: f64::INFINITY,
            arc: ArcSettings { refine_iterations: 60, ..ArcSettings::default() },
            stop_at_branch_point: false,
            max_norm: 1e6,
            return_components: Vec::new(),
        }
    }
}

/// One continued point.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Point {
    /// Unknowns u.
    pub u: Vec<f64>,
    /// Parameter p.
    pub p: f64,
    /// Stable (every eigenvalue of R_u has a negative real part).
    pub stable: bool,
    /// Eigenvalues of R_u (re, im).
    pub eigenvalues: Vec<[f64; 2]>,
    /// Relative residual of R at the point.
    pub residual: f64,
    /// Newton iterations of its corrector.
    pub iterations: usize,
}

/// Kind of special point.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum SpecialKind {
    /// Fold (limit point, saddle-node).
    LP,
    /// Branch point (simple bifurcation).
    BP,
    /// Hopf bifurcation of the modulation equations.
    HB,
}

/// A refined special point.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct SpecialPoint {
    /// Kind.
    pub kind: SpecialKind,
    /// Index on the branch of the point just before it (the special point lies between
    /// `points[index]` and `points[index + 1]`; it is also inserted as `points[index + 1]`).
    pub index: usize,
    /// Unknowns.
    pub u: Vec<f64>,
    /// Parameter.
    pub p: f64,
    /// Value of the test function after refinement (≈ 0).
    pub test: f64,
    /// Relative residual of R.
    pub residual: f64,
    /// Unit tangent (scaled variables) at the point.
    #[serde(skip)]
    pub tangent: Vec<f64>,
}

/// Why a branch ended.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "camelCase")]
pub enum Stop {
    /// The parameter left its range (normal end).
    RangeEnd,
    /// A branch point was met with `stop_at_branch_point`.
    BranchPoint,
    /// The branch closed on its first point.
    Loop,
    /// Unknowns beyond `max_norm`.
    Runaway,
    /// Step cap reached.
    MaxSteps,
    /// Step below `h_min` (corrector keeps failing).
    StepTooSmall,
}

/// A continued branch.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Branch {
    /// Points in continuation order (special points included).
    pub points: Vec<Point>,
    /// Special points.
    pub special: Vec<SpecialPoint>,
    /// Why it ended.
    pub stop: Stop,
    /// Accepted steps.
    pub steps: usize,
    /// Rejected steps (failed corrector or too sharp a turn).
    pub rejected: usize,
    /// Largest relative residual over the points.
    pub max_residual: f64,
}

/// Error before any continuation step.
#[derive(Clone, Debug, PartialEq)]
pub enum ContinuationError {
    /// Newton did not converge at the starting point.
    Start { residual: f64 },
    /// The tangent could not be computed (singular extended Jacobian at the start).
    SingularStart,
}

/// Index of the Hopf test among the observer's tests (the fold test is 0).
const TEST_HB: usize = 1;

/// `F(y) = R(u, p)` with `F_y = [R_u R_p]`.
struct Curve<'a, P: Problem>(&'a P);

fn split(y: &DVector<f64>) -> (DVector<f64>, f64) {
    let n = y.len() - 1;
    (y.rows(0, n).into_owned(), y[n])
}

impl<P: Problem> ArcProblem for Curve<'_, P> {
    fn dim(&self) -> usize {
        self.0.dim()
    }
    fn eval(&self, y: &DVector<f64>, jac: bool) -> Option<(DVector<f64>, Option<DMatrix<f64>>)> {
        let n = self.0.dim();
        let (u, p) = split(y);
        let r = self.0.residual(&u, p);
        if !jac {
            return Some((r, None));
        }
        let ju = self.0.jacobian(&u, p);
        let jp = self.0.dp(&u, p);
        let mut j = DMatrix::zeros(n, n + 1);
        j.view_mut((0, 0), (n, n)).copy_from(&ju);
        j.set_column(n, &jp);
        Some((r, Some(j)))
    }
}

/// What the observer keeps of a point: the eigenvalues of R_u and the relative residual.
#[derive(Clone, Debug)]
struct Payload {
    ev: Vec<Complex<f64>>,
    residual: f64,
}

fn eigen(j: &DMatrix<f64>) -> Vec<Complex<f64>> {
    match nalgebra::linalg::Schur::try_new(j.clone(), f64::EPSILON, 10_000) {
        Some(s) => s.complex_eigenvalues().iter().cloned().collect(),
        None => vec![Complex::new(f64::NAN, 0.0); j.nrows()],
    }
}

fn hopf_test(ev: &[Complex<f64>]) -> f64 {
    let mut prod = Complex::new(1.0, 0.0);
    for i in 0..ev.len() {
        for k in i + 1..ev.len() {
            prod *= ev[i] + ev[k];
        }
    }
    prod.re
}

/// The observer of equilibria (module doc).
struct Watch<'a, P: Problem> {
    prob: &'a P,
    s: &'a Settings,
    su: DVector<f64>,
}

impl<P: Problem> Watch<'_, P> {
    /// Scaled norm of the return components.
    fn rc(&self, pt: &ArcPoint<Payload>) -> f64 {
        self.s.return_components.iter().map(|&i| pt.yh[i] * pt.yh[i]).sum::<f64>().sqrt()
    }
}

impl<P: Problem> Observer<Payload> for Watch<'_, P> {
    fn observe(&mut self, y: &DVector<f64>, t: &DVector<f64>, which: Option<usize>) -> Observation<Payload> {
        let n = self.prob.dim();
        let (u, p) = split(y);
        let ev = if which == Some(0) { Vec::new() } else { eigen(&self.prob.jacobian(&u, p)) };
        let tests = vec![t[n], if ev.is_empty() { f64::NAN } else { hopf_test(&ev) }];
        let norm = (0..n).map(|i| (u[i] / self.su[i]).powi(2)).sum::<f64>().sqrt();
        let runaway = norm > self.s.max_norm || !u.iter().all(|v| v.is_finite());
        let residual = if which.is_none() { self.prob.relative_residual(&u, p) } else { f64::NAN };
        Observation { tests, payload: Payload { ev, residual }, runaway, stop: false }
    }
    fn crossing(&mut self, k: usize, a: &ArcPoint<Payload>, b: &ArcPoint<Payload>) -> bool {
        if k != TEST_HB {
            return true;
        }
        // a complex pair crossing: the eigenvalue of smallest |re| at b is complex
        let crossing = b.obs.payload.ev.iter().min_by(|x, y| x.re.abs().total_cmp(&y.re.abs()));
        if crossing.map_or(true, |z| z.im.abs() <= 1e-9 * (1.0 + z.re.abs())) {
            return false;
        }
        // and the number of unstable real eigenvalues does not change (else it is a BP/LP)
        let count = |e: &ArcPoint<Payload>| e.obs.payload.ev.iter().filter(|z| z.re > 0.0 && z.im == 0.0).count();
        count(a) == count(b)
    }
    fn events(&mut self, a: &ArcPoint<Payload>, b: &ArcPoint<Payload>, steps: usize, events: &mut Vec<Event<Payload>>) {
        if self.s.return_components.is_empty() {
            return;
        }
        let n = self.prob.dim();
        // Return onto the primary branch (secondary branches): the fold or branch-point test
        // changes sign while the return components pass near zero. The corrector is singular
        // at the branch point itself, so when the refinement fails the nearer of the two
        // points stands for it (the caller can snap it to the primary branch's refined BP).
        if steps > 1 {
            let changed = a.t[n].signum() != b.t[n].signum() || a.det_sign.signum() != b.det_sign.signum();
            let refined = events.iter().any(|e| e.test != TEST_HB && self.rc(&e.point) <= 1e-6);
            if changed && !refined && self.rc(a).min(self.rc(b)) < 0.05 {
                let e = if self.rc(a) <= self.rc(b) { a } else { b };
                let h = events.iter().map(|e| e.h).fold(0.0, f64::max);
                events.retain(|e| e.test == TEST_HB);
                events.push(Event { h, test: TEST_BP, point: e.clone() });
            }
        }
        // (At a symmetric pitchfork the secondary branch turns in p there, so its fold test
        // changes sign too: a fold on the invariant subspace is the return, a BP.)
        for e in events.iter_mut() {
            if e.test != TEST_HB && self.rc(&e.point) <= 1e-6 {
                e.test = TEST_BP;
            }
        }
    }
}

/// The engine's settings and method for `s` with the parameter origin `p0`.
fn engine_settings(n: usize, s: &Settings, p0: f64) -> (ArcSettings, ArcMethod) {
    let mut scale = DVector::from_element(n + 1, 1.0);
    if s.scale_u.len() == n {
        scale.rows_mut(0, n).copy_from_slice(&s.scale_u);
    }
    scale[n] = s.scale_p;
    let st = ArcSettings { scale, param: n, range: [s.p_min, s.p_max], stop_on_test: if s.stop_at_branch_point { Some(TEST_BP) } else { None }, ..s.arc.clone() };
    (st, ArcMethod::equilibria(n, p0))
}

fn y_of(u: &[f64], p: f64) -> DVector<f64> {
    let mut y = DVector::zeros(u.len() + 1);
    y.rows_mut(0, u.len()).copy_from_slice(u);
    y[u.len()] = p;
    y
}

fn point_of(pt: &ArcPoint<Payload>, n: usize) -> Point {
    let ev = &pt.obs.payload.ev;
    Point {
        u: pt.y.as_slice()[..n].to_vec(),
        p: pt.y[n],
        stable: ev.iter().all(|z| z.re < 0.0),
        eigenvalues: ev.iter().map(|z| [z.re, z.im]).collect(),
        residual: pt.obs.payload.residual,
        iterations: pt.iterations,
    }
}

/// The engine's curve as a branch.
fn branch_of(c: ArcCurve<Payload>, n: usize) -> Branch {
    let points: Vec<Point> = c.points.iter().map(|p| point_of(p, n)).collect();
    let special = c
        .special
        .iter()
        .map(|sp| {
            let pt = &sp.point;
            let (kind, test) = match sp.test {
                0 => (SpecialKind::LP, pt.t[n]),
                TEST_HB => (SpecialKind::HB, hopf_test(&pt.obs.payload.ev)),
                _ => (SpecialKind::BP, pt.det_sign),
            };
            SpecialPoint { kind, index: sp.index, u: pt.y.as_slice()[..n].to_vec(), p: pt.y[n], test, residual: pt.obs.payload.residual, tangent: pt.t.iter().cloned().collect() }
        })
        .collect();
    let stop = match c.stop {
        ArcStop::RangeEnd => Stop::RangeEnd,
        ArcStop::Observer => Stop::BranchPoint,
        ArcStop::Loop => Stop::Loop,
        ArcStop::Runaway => Stop::Runaway,
        ArcStop::StepTooSmall => Stop::StepTooSmall,
        ArcStop::MaxSteps | ArcStop::Cancelled => Stop::MaxSteps,
    };
    let max_residual = points.iter().map(|p| p.residual).fold(0.0, f64::max);
    Branch { points, special, stop, steps: c.steps, rejected: c.rejected, max_residual }
}

/// Continue the branch through the equilibrium (u0, p0) (refined first by Newton at fixed p0),
/// starting in the direction `dir` (scaled variables; default: increasing p).
pub fn continue_branch<P: Problem>(prob: &P, u0: &DVector<f64>, p0: f64, dir: Option<&DVector<f64>>, s: &Settings) -> Result<Branch, ContinuationError> {
    let n = prob.dim();
    // Newton at fixed p0 (at most 50 iterations).
    let mut u = u0.clone();
    for _ in 0..50 {
        let r = prob.residual(&u, p0);
        let j = prob.jacobian(&u, p0);
        let du = match j.lu().solve(&(-&r)) {
            Some(d) => d,
            None => break,
        };
        u += &du;
        if du.amax() <= 1e-14 * (1.0 + u.amax()) {
            break;
        }
    }
    let r0 = prob.relative_residual(&u, p0);
    if !(r0 <= 1e-9) {
        return Err(ContinuationError::Start { residual: r0 });
    }
    let mut seed = DVector::zeros(n + 1);
    match dir {
        Some(d) if d.len() == n + 1 => seed.copy_from(d),
        _ => seed[n] = 1.0,
    }
    let (st, me) = engine_settings(n, s, p0);
    let mut watch = Watch { prob, s, su: st.scale.rows(0, n).into_owned() };
    let y0 = y_of(u.as_slice(), p0);
    let c = trace_with(&Curve(prob), ArcStart::At { y0: &y0, seed: &seed }, &st, &me, &mut watch).map_err(|_| ContinuationError::SingularStart)?;
    Ok(branch_of(c, n))
}

/// Continue the branch that bifurcates at the branch point `bp` (found on a branch continued
/// with the same settings and `p0`) in the direction `dir` from [`branch_direction`]: the first
/// point solves `R = 0`, `dir·(y − y_bp) = h0` (scaled), then the run goes on as usual. The
/// branch point itself is the branch's first point.
pub fn continue_from_branch_point<P: Problem>(prob: &P, bp: &SpecialPoint, dir: &DVector<f64>, p0: f64, s: &Settings) -> Result<Branch, ContinuationError> {
    let n = prob.dim();
    if bp.u.len() != n || dir.len() != n + 1 {
        return Err(ContinuationError::SingularStart);
    }
    let (st, me) = engine_settings(n, s, p0);
    let mut watch = Watch { prob, s, su: st.scale.rows(0, n).into_owned() };
    let ybp = y_of(&bp.u, bp.p);
    let c = trace_with(&Curve(prob), ArcStart::Along { y0: &ybp, t0: dir }, &st, &me, &mut watch).map_err(|_| ContinuationError::SingularStart)?;
    let mut br = branch_of(c, n);
    // Prepend the branch point itself.
    let ub = DVector::from_vec(bp.u.clone());
    let ev = eigen(&prob.jacobian(&ub, bp.p));
    br.points.insert(0, Point {
        stable: ev.iter().all(|z| z.re < 0.0),
        eigenvalues: ev.iter().map(|z| [z.re, z.im]).collect(),
        residual: prob.relative_residual(&ub, bp.p),
        iterations: 0,
        u: bp.u.clone(),
        p: bp.p,
    });
    for sp in br.special.iter_mut() {
        sp.index += 1;
    }
    br.max_residual = br.max_residual.max(br.points[0].residual);
    Ok(br)
}

/// Direction of the bifurcating branch at a branch point (scaled variables): the unit null
/// vector of the extended Jacobian `[R_u R_p]` orthogonal to the tangent of the branch through
/// it ([`bp_direction`]).
pub fn branch_direction<P: Problem>(prob: &P, bp: &SpecialPoint, s: &Settings, p0: f64) -> Option<DVector<f64>> {
    let n = prob.dim();
    if bp.u.len() != n || bp.tangent.len() != n + 1 {
        return None;
    }
    let (st, me) = engine_settings(n, s, p0);
    bp_direction(&Curve(prob), &y_of(&bp.u, bp.p), &DVector::from_vec(bp.tangent.clone()), &st, &me)
}
