//! Pseudo-arclength continuation of the equilibria of `u' = R(u, p)` (Keller 1977; Allgower &
//! Georg, *Introduction to Numerical Continuation Methods*, 2003, ch. 2; Seydel, *Practical
//! Bifurcation and Stability Analysis*, 3rd ed., 2010, §4.5–4.7 for the test functions).
//!
//! Unknowns `y = (u, p) ∈ ℝ^{n+1}` in scaled variables `ŷ = (u/s_u, (p − p0)/s_p)`. From a point
//! `y_k` with unit tangent `t_k` (in scaled variables), the predictor is `y_k + h t_k` and the
//! Newton corrector solves
//! `R(u, p) = 0`, `t_k·(ŷ − ŷ_k) − h = 0` (the pseudo-arclength condition).
//! The tangent at the new point solves `[R_u R_p; t_kᵀ] t = e_{n+1}` (normalized), which keeps
//! the orientation through folds.
//!
//! Step control: the step h grows by 1.5 after an easy corrector (≤ 3 iterations) and is halved
//! after a failed corrector or when the tangent turns by more than `max_turn` rad; the run stops
//! with [`Stop::StepTooSmall`] below `h_min` and [`Stop::MaxSteps`] after `max_steps` steps, so
//! it never hangs.
//!
//! Stability: eigenvalues of `R_u` (real Schur form); stable iff every real part < 0.
//! Special points, detected by a sign change between consecutive points and refined by the
//! Illinois (regula falsi) method on the step length h from the previous point:
//! - fold (limit point, `LP`): the parameter component of the tangent, `t_p`;
//! - branch point (`BP`): `det [R_u R_p; tᵀ]`, which changes sign at a simple bifurcation but
//!   not at a fold;
//! - Hopf (`HB`): `∏_{i<j} (μ_i + μ_j)` over the eigenvalues μ of `R_u`, kept only if the pair
//!   crossing is complex (a neutral saddle, μ_i = −μ_j real, also zeroes it).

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
    /// Initial, smallest and largest step (scaled arclength).
    pub h0: f64,
    /// Smallest step.
    pub h_min: f64,
    /// Largest step.
    pub h_max: f64,
    /// Step cap.
    pub max_steps: usize,
    /// Newton iteration cap per corrector.
    pub max_newton: usize,
    /// Newton tolerance on the scaled correction.
    pub tol: f64,
    /// Largest tangent turn per step (rad).
    pub max_turn: f64,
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
            h0: 0.01,
            h_min: 1e-9,
            h_max: 0.05,
            max_steps: 5000,
            max_newton: 12,
            tol: 1e-13,
            max_turn: 0.15,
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

struct Scaled<'a, P: Problem> {
    prob: &'a P,
    su: DVector<f64>,
    sp: f64,
    p0: f64,
}

impl<'a, P: Problem> Scaled<'a, P> {
    fn n(&self) -> usize {
        self.prob.dim()
    }
    fn unscale(&self, y: &DVector<f64>) -> (DVector<f64>, f64) {
        let n = self.n();
        let u = DVector::from_fn(n, |i, _| y[i] * self.su[i]);
        (u, self.p0 + y[n] * self.sp)
    }
    fn scale(&self, u: &DVector<f64>, p: f64) -> DVector<f64> {
        let n = self.n();
        let mut y = DVector::zeros(n + 1);
        for i in 0..n {
            y[i] = u[i] / self.su[i];
        }
        y[n] = (p - self.p0) / self.sp;
        y
    }
    /// Residual and extended Jacobian `[R_u·S_u  R_p·s_p]` in scaled variables.
    fn eval(&self, y: &DVector<f64>) -> (DVector<f64>, DMatrix<f64>) {
        let n = self.n();
        let (u, p) = self.unscale(y);
        let r = self.prob.residual(&u, p);
        let ju = self.prob.jacobian(&u, p);
        let jp = self.prob.dp(&u, p);
        let mut j = DMatrix::zeros(n, n + 1);
        for c in 0..n {
            for r_ in 0..n {
                j[(r_, c)] = ju[(r_, c)] * self.su[c];
            }
        }
        for r_ in 0..n {
            j[(r_, n)] = jp[r_] * self.sp;
        }
        (r, j)
    }
    /// Tangent at y oriented by `t_prev`: solve `[J; t_prevᵀ] t = e_{n+1}`; returns (t, det [J; tᵀ]).
    fn tangent(&self, y: &DVector<f64>, t_prev: &DVector<f64>) -> Option<(DVector<f64>, f64)> {
        let n = self.n();
        let (_, j) = self.eval(y);
        let mut a = DMatrix::zeros(n + 1, n + 1);
        a.view_mut((0, 0), (n, n + 1)).copy_from(&j);
        for c in 0..=n {
            a[(n, c)] = t_prev[c];
        }
        let mut e = DVector::zeros(n + 1);
        e[n] = 1.0;
        let t = a.clone().lu().solve(&e)?;
        let norm = t.norm();
        if !norm.is_finite() || norm == 0.0 {
            return None;
        }
        let t = t / norm;
        for c in 0..=n {
            a[(n, c)] = t[c];
        }
        Some((t, a.lu().determinant()))
    }
    /// Newton corrector from the predictor `y_k + h t_k` on `R = 0`, `t_k·(y − y_k) = h`.
    fn correct(&self, yk: &DVector<f64>, tk: &DVector<f64>, h: f64, max_newton: usize, tol: f64) -> Option<(DVector<f64>, usize)> {
        let n = self.n();
        let mut y = yk + tk * h;
        for it in 1..=max_newton {
            let (r, j) = self.eval(&y);
            if !r.iter().all(|v| v.is_finite()) {
                return None;
            }
            let mut a = DMatrix::zeros(n + 1, n + 1);
            a.view_mut((0, 0), (n, n + 1)).copy_from(&j);
            for c in 0..=n {
                a[(n, c)] = tk[c];
            }
            let mut rhs = DVector::zeros(n + 1);
            for i in 0..n {
                rhs[i] = -r[i];
            }
            rhs[n] = -(tk.dot(&(&y - yk)) - h);
            let dy = a.lu().solve(&rhs)?;
            y += &dy;
            if dy.amax() <= tol * (1.0 + y.amax()) {
                // One more residual evaluation is implicit in the next use; the step is at
                // round-off level, so R(y) is at round-off level too (quadratic convergence).
                return Some((y, it));
            }
        }
        None
    }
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

struct Eval {
    y: DVector<f64>,
    t: DVector<f64>,
    det: f64,
    ev: Vec<Complex<f64>>,
    iterations: usize,
}

impl Eval {
    fn test(&self, kind: SpecialKind, n: usize) -> f64 {
        match kind {
            SpecialKind::LP => self.t[n],
            SpecialKind::BP => self.det,
            SpecialKind::HB => hopf_test(&self.ev),
        }
    }
}

fn scaled<'a, P: Problem>(prob: &'a P, s: &Settings, p0: f64) -> Scaled<'a, P> {
    let n = prob.dim();
    let su = if s.scale_u.len() == n { DVector::from_vec(s.scale_u.clone()) } else { DVector::from_element(n, 1.0) };
    Scaled { prob, su, sp: s.scale_p, p0 }
}

fn eval_at<P: Problem>(sc: &Scaled<P>, y: DVector<f64>, t_prev: &DVector<f64>, iterations: usize) -> Option<Eval> {
    let (t, det) = sc.tangent(&y, t_prev)?;
    let (u, p) = sc.unscale(&y);
    let ev = eigen(&sc.prob.jacobian(&u, p));
    Some(Eval { y, t, det, ev, iterations })
}

fn mk_point<P: Problem>(sc: &Scaled<P>, e: &Eval) -> Point {
    let (u, p) = sc.unscale(&e.y);
    Point {
        stable: e.ev.iter().all(|z| z.re < 0.0),
        eigenvalues: e.ev.iter().map(|z| [z.re, z.im]).collect(),
        residual: sc.prob.relative_residual(&u, p),
        iterations: e.iterations,
        u: u.iter().cloned().collect(),
        p,
    }
}

/// Continue the branch through the equilibrium (u0, p0) (refined first by Newton at fixed p0),
/// starting in the direction `dir` (scaled variables; default: increasing p).
pub fn continue_branch<P: Problem>(prob: &P, u0: &DVector<f64>, p0: f64, dir: Option<&DVector<f64>>, s: &Settings) -> Result<Branch, ContinuationError> {
    let n = prob.dim();
    let sc = scaled(prob, s, p0);
    // Newton at fixed p0.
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
    let y0 = sc.scale(&u, p0);
    let mut seed = DVector::zeros(n + 1);
    match dir {
        Some(d) => seed.copy_from(d),
        None => seed[n] = 1.0,
    }
    let start = eval_at(&sc, y0, &seed, 0).ok_or(ContinuationError::SingularStart)?;
    Ok(run(&sc, start, s))
}

/// Continue the branch that bifurcates at the branch point `bp` (found on a branch continued
/// with the same settings and `p0`) in the direction `dir` from [`branch_direction`]: the first
/// point solves `R = 0`, `dir·(y − y_bp) = h0` (scaled), then the run goes on as usual.
pub fn continue_from_branch_point<P: Problem>(prob: &P, bp: &SpecialPoint, dir: &DVector<f64>, p0: f64, s: &Settings) -> Result<Branch, ContinuationError> {
    let sc = scaled(prob, s, p0);
    let ybp = sc.scale(&DVector::from_vec(bp.u.clone()), bp.p);
    let mut h = s.h0;
    while h >= s.h_min {
        if let Some(e) = sc.correct(&ybp, dir, h, s.max_newton, s.tol).and_then(|(y, it)| eval_at(&sc, y, dir, it)) {
            let mut br = run(&sc, e, s);
            // Prepend the branch point itself.
            let (u, p) = (bp.u.clone(), bp.p);
            let ub = DVector::from_vec(u.clone());
            let ev = eigen(&prob.jacobian(&ub, p));
            br.points.insert(0, Point {
                stable: ev.iter().all(|z| z.re < 0.0),
                eigenvalues: ev.iter().map(|z| [z.re, z.im]).collect(),
                residual: prob.relative_residual(&ub, p),
                iterations: 0,
                u,
                p,
            });
            for sp in br.special.iter_mut() {
                sp.index += 1;
            }
            br.max_residual = br.max_residual.max(br.points[0].residual);
            return Ok(br);
        }
        h *= 0.5;
    }
    Err(ContinuationError::SingularStart)
}

fn run<P: Problem>(sc: &Scaled<P>, start: Eval, s: &Settings) -> Branch {
    let n = sc.n();
    let y0 = start.y.clone();
    let t0 = start.t.clone();
    let mut cur = start;
    let mut br = Branch { points: vec![mk_point(sc, &cur)], special: Vec::new(), stop: Stop::MaxSteps, steps: 0, rejected: 0, max_residual: 0.0 };
    let mut h = s.h0.min(s.h_max);
    loop {
        // accepted steps are capped by max_steps; accepted and rejected ones together by
        // 8 × max_steps (each rejection halves h, so a run of them ends at h_min anyway)
        if br.steps >= s.max_steps || br.steps + br.rejected >= s.max_steps.saturating_mul(8).max(64) {
            br.stop = Stop::MaxSteps;
            break;
        }
        if h < s.h_min {
            br.stop = Stop::StepTooSmall;
            break;
        }
        let next = sc.correct(&cur.y, &cur.t, h, s.max_newton, s.tol).and_then(|(y, it)| eval_at(sc, y, &cur.t, it));
        let next = match next {
            Some(e) if e.t.dot(&cur.t).clamp(-1.0, 1.0).acos() <= s.max_turn || h <= 2.0 * s.h_min => e,
            _ => {
                br.rejected += 1;
                h *= 0.5;
                continue;
            }
        };
        br.steps += 1;
        // Special points between cur and next.
        let mut found: Vec<(f64, SpecialKind, Eval)> = Vec::new();
        for kind in [SpecialKind::LP, SpecialKind::BP, SpecialKind::HB] {
            let (a, b) = (cur.test(kind, n), next.test(kind, n));
            if !(a.is_finite() && b.is_finite()) || a == 0.0 || a.signum() == b.signum() {
                continue;
            }
            if kind == SpecialKind::HB {
                // Keep only a complex pair crossing: the eigenvalue of smallest |re| at next is complex.
                let crossing = next.ev.iter().min_by(|x, y| x.re.abs().partial_cmp(&y.re.abs()).unwrap());
                if crossing.map_or(true, |z| z.im.abs() <= 1e-9 * (1.0 + z.re.abs())) {
                    continue;
                }
                // and the number of unstable real eigenvalues does not change (else it is a BP/LP).
                let count = |e: &Eval| e.ev.iter().filter(|z| z.re > 0.0 && z.im == 0.0).count();
                if count(&cur) != count(&next) {
                    continue;
                }
            }
            if let Some((hm, e)) = refine(sc, &cur, kind, a, b, h, s) {
                found.push((hm, kind, e));
            }
        }
        found.sort_by(|x, y| x.0.partial_cmp(&y.0).unwrap());
        // Special points beyond the parameter range are not reported (the branch ends there).
        found.retain(|(_, _, e)| {
            let p = sc.unscale(&e.y).1;
            p >= s.p_min && p <= s.p_max
        });
        // Return onto the primary branch (secondary branches): the fold or branch-point test
        // changes sign while the return components pass near zero. The corrector is singular
        // at the branch point itself, so when the refinement fails the nearer of the two
        // points stands for it (the caller can snap it to the primary branch's refined BP).
        if !s.return_components.is_empty() && br.steps > 1 {
            let rc = |e: &Eval| s.return_components.iter().map(|&i| e.y[i] * e.y[i]).sum::<f64>().sqrt();
            let changed = cur.t[n].signum() != next.t[n].signum() || cur.det.signum() != next.det.signum();
            let refined = found.iter().any(|(_, k, e)| *k != SpecialKind::HB && rc(e) <= 1e-6);
            if changed && !refined && rc(&cur).min(rc(&next)) < 0.05 {
                let e = if rc(&cur) <= rc(&next) { &cur } else { &next };
                let (u, p) = sc.unscale(&e.y);
                let ev = eigen(&sc.prob.jacobian(&u, p));
                let e2 = Eval { y: e.y.clone(), t: e.t.clone(), det: e.det, ev, iterations: e.iterations };
                found.retain(|(_, k, _)| *k == SpecialKind::HB);
                found.push((h, SpecialKind::BP, e2));
            }
        }
        let mut stop_bp = false;
        for (_, mut kind, e) in found {
            if !s.return_components.is_empty() && kind != SpecialKind::HB {
                let r: f64 = s.return_components.iter().map(|&i| e.y[i] * e.y[i]).sum::<f64>().sqrt();
                if r <= 1e-6 {
                    kind = SpecialKind::BP;
                }
            }
            let pt = mk_point(sc, &e);
            br.special.push(SpecialPoint {
                kind,
                index: br.points.len() - 1,
                u: pt.u.clone(),
                p: pt.p,
                test: e.test(kind, n),
                residual: pt.residual,
                tangent: e.t.iter().cloned().collect(),
            });
            br.points.push(pt);
            let returned = !s.return_components.is_empty() && kind == SpecialKind::BP;
            if kind == SpecialKind::BP && s.stop_at_branch_point && (returned || s.return_components.is_empty()) {
                stop_bp = true;
                break;
            }
        }
        if stop_bp {
            br.stop = Stop::BranchPoint;
            break;
        }
        let (un, pn) = sc.unscale(&next.y);
        // Leaving the parameter range: end exactly on the bound.
        if pn > s.p_max || pn < s.p_min {
            let bound = if pn > s.p_max { s.p_max } else { s.p_min };
            if let Some(e) = end_on_bound(sc, &cur, &next, bound, s) {
                br.points.push(mk_point(sc, &e));
            }
            br.stop = Stop::RangeEnd;
            break;
        }
        if next.y.iter().take(n).map(|v| v * v).sum::<f64>().sqrt() > s.max_norm || !un.iter().all(|v| v.is_finite()) {
            br.points.push(mk_point(sc, &next));
            br.stop = Stop::Runaway;
            break;
        }
        // Closed loop: back within one step of the start, heading the same way.
        if br.steps > 3 && (&next.y - &y0).norm() < 0.5 * h && next.t.dot(&t0) > 0.0 {
            br.points.push(mk_point(sc, &next));
            br.stop = Stop::Loop;
            break;
        }
        br.points.push(mk_point(sc, &next));
        if next.iterations <= 3 {
            h = (h * 1.5).min(s.h_max);
        }
        cur = next;
    }
    br.max_residual = br.points.iter().map(|p| p.residual).fold(0.0, f64::max);
    br
}

/// Illinois (modified regula falsi) refinement of a test function's zero on the step length
/// h' ∈ (0, h) from `cur`; every trial point is a corrected point of the branch.
fn refine<P: Problem>(sc: &Scaled<P>, cur: &Eval, kind: SpecialKind, a: f64, b: f64, h: f64, s: &Settings) -> Option<(f64, Eval)> {
    let n = sc.n();
    let (mut ha, mut fa, mut hb, mut fb) = (0.0, a, h, b);
    let mut best: Option<(f64, Eval)> = None;
    let mut side = 0i32;
    for _ in 0..60 {
        let hm = (ha * fb - hb * fa) / (fb - fa);
        let hm = if hm.is_finite() && hm > ha && hm < hb { hm } else { 0.5 * (ha + hb) };
        // The bordered system is singular at a branch point itself: when the corrector fails
        // that close to it, keep the best bracketed point found so far.
        let Some(e) = sc.correct(&cur.y, &cur.t, hm, s.max_newton, s.tol).and_then(|(y, it)| eval_at(sc, y, &cur.t, it)) else { break };
        let fm = e.test(kind, n);
        let done = fm == 0.0 || (hb - ha) <= 1e-14 * h || fm.abs() <= 1e-13 * a.abs().max(b.abs());
        if fm.signum() == fa.signum() {
            ha = hm;
            fa = fm;
            if side == -1 {
                fb *= 0.5;
            }
            side = -1;
        } else {
            hb = hm;
            fb = fm;
            if side == 1 {
                fa *= 0.5;
            }
            side = 1;
        }
        best = Some((hm, e));
        if done {
            break;
        }
    }
    // No trial converged: the end of the step with the smaller test value stands for it.
    best.or_else(|| {
        sc.correct(&cur.y, &cur.t, h, s.max_newton, s.tol).and_then(|(y, it)| eval_at(sc, y, &cur.t, it)).map(|e| (h, e))
    })
}

/// Newton at fixed p = bound from the secant interpolation between cur and next.
fn end_on_bound<P: Problem>(sc: &Scaled<P>, cur: &Eval, next: &Eval, bound: f64, s: &Settings) -> Option<Eval> {
    let n = sc.n();
    let (_, pc) = sc.unscale(&cur.y);
    let (_, pn) = sc.unscale(&next.y);
    let th = (bound - pc) / (pn - pc);
    let mut y = &cur.y + (&next.y - &cur.y) * th;
    y[n] = (bound - sc.p0) / sc.sp;
    let mut it = 0;
    for k in 1..=s.max_newton {
        let (r, j) = sc.eval(&y);
        let ju = j.view((0, 0), (n, n)).into_owned();
        let dy = ju.lu().solve(&(-r))?;
        for i in 0..n {
            y[i] += dy[i];
        }
        it = k;
        if dy.amax() <= s.tol * (1.0 + y.amax()) {
            break;
        }
    }
    let (t, det) = sc.tangent(&y, &cur.t)?;
    let (u, p) = sc.unscale(&y);
    let ev = eigen(&sc.prob.jacobian(&u, p));
    Some(Eval { y, t, det, ev, iterations: it })
}

/// Direction of the bifurcating branch at a branch point: the unit null vector of the extended
/// Jacobian `[R_u R_p]` (scaled) orthogonal to the tangent of the branch through it (the
/// two-dimensional null space at a simple bifurcation, from the SVD).
pub fn branch_direction<P: Problem>(prob: &P, bp: &SpecialPoint, s: &Settings, p0: f64) -> Option<DVector<f64>> {
    let n = prob.dim();
    let sc = scaled(prob, s, p0);
    let y = sc.scale(&DVector::from_vec(bp.u.clone()), bp.p);
    let (_, j) = sc.eval(&y);
    // Square it up with a zero row so that the SVD returns all n+1 right singular vectors.
    let mut a = DMatrix::zeros(n + 1, n + 1);
    a.view_mut((0, 0), (n, n + 1)).copy_from(&j);
    let svd = a.svd(false, true);
    let vt = svd.v_t?;
    let sv = &svd.singular_values;
    let mut idx: Vec<usize> = (0..=n).collect();
    idx.sort_by(|&x, &y| sv[x].partial_cmp(&sv[y]).unwrap());
    let t = DVector::from_vec(bp.tangent.clone());
    // The two smallest singular vectors span the null space; remove the old tangent.
    let v1 = vt.row(idx[0]).transpose();
    let v2 = vt.row(idx[1]).transpose();
    let mut best: Option<DVector<f64>> = None;
    for v in [v1, v2] {
        let w = &v - &t * t.dot(&v);
        if best.as_ref().map_or(true, |b| w.norm() > b.norm()) {
            best = Some(w);
        }
    }
    let w = best?;
    let nw = w.norm();
    if nw < 1e-6 {
        return None;
    }
    Some(w / nw)
}
