//! The pseudo-arclength engine: the solution curve of `F(y) = 0`, `F: ℝ^{m+1} → ℝ^m`, followed
//! with step control, tangents, events and caps (Keller 1977; Allgower & Georg, *Introduction to
//! Numerical Continuation Methods*, SIAM 2003, ch. 2; Seydel, *Practical Bifurcation and
//! Stability Analysis*, 3rd ed., 2010, §4.5–4.7; the split of BifurcationKit.jl: a problem, an
//! observer of its points, the driver). Every curve of the crate runs on it:
//!
//! - the harmonic-balance branches (Krack & Gross 2019, §4.1; NLvib's `solve_and_continue.m`):
//!   y = (harmonic coefficients, Ω) or (…, λ) ([`crate::harmonic::branch`]);
//! - the equilibria of `u' = R(u, p)` with eigenvalue stability ([`super::equilibria`]), e.g.
//!   the 2:1 modulation equations ([`super::internal`]);
//! - a codimension-one curve in two parameters (a fold, period-doubling or lift-off curve in
//!   (Ω, λ)), see below.
//!
//! **A codimension-one curve plugs in as any other problem.** Its unknowns are
//! y = (state Q, the extra unknowns of the defining system, Ω, λ) and F = (the state equations
//! `R(Q; Ω, λ) = 0`, the bifurcation condition, its normalization): e.g. a fold by the bordered
//! condition `g(Q, Ω, λ) = 0` (g from `[R_Q b; cᵀ 0] (v, g) = (0, 1)`), or by the minimally
//! extended `R_Q φ = 0`, `ℓᵀφ = 1` (φ among the unknowns); a period doubling with the odd-
//! harmonic block in place of R_Q; a lift-off curve with `min_t N_r(t) = 0` of the contact
//! force. Still m equations in m + 1 unknowns, with `eval` returning F and its full m × (m+1)
//! Jacobian (the Ω and λ columns included). Nothing here assumes that the last unknown is the
//! parameter or that the unknowns are a state and one parameter: [`ArcSettings::param`] only
//! names the unknown whose range ends the curve (Ω or λ, the other then free), `scale` and
//! [`ArcMethod::origin`] are per unknown, [`ArcSettings::adapt`] names the group sharing a
//! growing scale (the harmonic coefficients, not φ), the tangent and the bordered determinant
//! are those of the whole system, and the tests (codimension-two points: cusps,
//! Bogdanov–Takens, fold–flip) and the payload are the observer's. The start is a refined
//! special point of a one-parameter branch with its null vector ([`ArcStart::At`] or
//! [`ArcStart::Fixed`] at the fixed parameter's value).
//!
//! The problem ([`ArcProblem`]) gives F and its Jacobian `F_y` (m × (m+1): for `F(u, p)` the
//! columns `[F_u F_p]`, the parameter derivative last); the observer ([`Observer`]) gives per
//! point its test functions, a payload (stability …) and runaway/stop flags, may veto a sign
//! change before it is refined ([`Observer::crossing`]) and may edit the refined events of a
//! step ([`Observer::events`]). The engine owns the rest:
//!
//! - **Scaled variables** `ŷ = (y − o) ./ s` ([`ArcSettings::scale`], [`ArcMethod::origin`]);
//!   from ŷ_k with unit tangent t_k the predictor is `ŷ_k + h t_k` and the corrector solves
//!   `F(y) = 0`, `t_k·(ŷ − ŷ_k) = h` ([`super::corrector`]: Newton or chord).
//! - **Tangent** at the new point: `[F_y S; t_kᵀ] t = e_{m+1}`, normalized (orientation kept
//!   through folds); `det [F_y S; tᵀ]` is the branch-point test ([`TEST_BP`]; sign change at a
//!   simple bifurcation, not at a fold), raw or as `sign |det|^{1/(m+1)}` ([`BpTest`]).
//! - **Step control**: ×1.5 after an easy corrector (≤ 3 Newton or ≤ 5 chord iterations), ×0.5
//!   after a failed corrector, a tangent turn above `max_turn` or a jump onto the other leg
//!   of a hairpin fold (`leg_jump`: BP-test sign change with the corrector ending more than
//!   h/4 from the predictor). The run ends (never hangs)
//!   with one of the [`ArcStop`] reasons: the watched unknown `y[param]` leaves its range (the
//!   last point then lies exactly on the bound), a step below `h_min`, `max_steps` accepted
//!   steps or 8 × that many attempts, a runaway point, a closed loop, a stop asked by the
//!   observer (or at the first special point of `stop_on_test`) or a cancel from the progress
//!   callback.
//! - **Events**: a sign change of a test between two consecutive points is refined by the
//!   Illinois method on the step length from the first of them ([`super::events`]).
//!
//! The two engines this one replaces differed in a few numerical choices; they are settings
//! ([`ArcMethod`]), not code paths: the origin of the scaled variables, an absolute or relative
//! corrector tolerance, the raw or normalized bordered determinant, the Illinois tolerances and
//! what stands for a refinement that never converged.

use super::corrector::Scaled;
use super::events::detect;
pub use super::problem::*;
use nalgebra::DVector;

/// An observer from two closures (observation, progress).
struct Closures<'a, O> {
    observe: ObserveFn<'a, O>,
    progress: ProgressFn<'a>,
}

impl<O> Observer<O> for Closures<'_, O> {
    fn observe(&mut self, y: &DVector<f64>, t: &DVector<f64>, which: Option<usize>) -> Observation<O> {
        (self.observe)(y, t, which)
    }
    fn progress(&mut self, steps: usize, y: &DVector<f64>) -> bool {
        (self.progress)(steps, y)
    }
}

/// Continue the curve through `y0` (a solution, refined by Newton at fixed `y0[param]`) in the
/// direction `dir0` (unscaled; its sign orients the curve). `observe(y, t, which)` returns the
/// tests and payload of a point (`which = Some(k)` at refinement trials: only test k is
/// needed); `progress(steps, y)` returning false cancels.
pub fn trace<P: ArcProblem, O: Clone>(prob: &P, y0: &DVector<f64>, dir0: &DVector<f64>, st: &ArcSettings, observe: ObserveFn<O>, progress: ProgressFn) -> Result<ArcCurve<O>, &'static str> {
    trace_closures(prob, y0, dir0, false, st, Closures { observe, progress })
}

/// Continue from a known point and direction (unscaled; e.g. a branch point and the
/// bifurcating direction): [`ArcStart::Along`].
pub fn trace_from<P: ArcProblem, O: Clone>(prob: &P, y0: &DVector<f64>, dir0: &DVector<f64>, st: &ArcSettings, observe: ObserveFn<O>, progress: ProgressFn) -> Result<ArcCurve<O>, &'static str> {
    trace_closures(prob, y0, dir0, true, st, Closures { observe, progress })
}

/// [`trace`] (`along` false) or [`trace_from`] with the default method.
fn trace_closures<P: ArcProblem, O: Clone>(prob: &P, y0: &DVector<f64>, dir0: &DVector<f64>, along: bool, st: &ArcSettings, mut obs: Closures<O>) -> Result<ArcCurve<O>, &'static str> {
    let t = dir0.component_div(&st.scale).normalize();
    let start = if along { ArcStart::Along { y0, t0: &t } } else { ArcStart::Fixed { y0, seed: &t } };
    trace_with(prob, start, st, &ArcMethod::default(), &mut obs)
}

/// Continue a curve from `start` with the numerical choices `me` and the observer `obs`.
pub fn trace_with<P: ArcProblem, O: Clone>(prob: &P, start: ArcStart, st: &ArcSettings, me: &ArcMethod, obs: &mut dyn Observer<O>) -> Result<ArcCurve<O>, &'static str> {
    let mut sc = Scaled::new(prob, st, me);
    let (first, seed) = match start {
        ArcStart::Fixed { y0, seed } => (sc.correct_fixed(&sc.scale(y0), st.param, y0[st.param], st).ok_or("the starting point did not converge")?, seed),
        ArcStart::At { y0, seed } => (sc.at(&sc.scale(y0)).ok_or("the evaluation failed at the starting point")?, seed),
        ArcStart::Along { y0, t0 } => {
            let yh0 = sc.scale(y0);
            let mut h = st.h0;
            let mut first = None;
            // at most log2(h0/h_min) + 1 halvings
            while h >= st.h_min && first.is_none() {
                first = sc.correct(&yh0, t0, h, st).filter(|c| sc.tangent(&c.js, t0).is_some());
                h *= 0.5;
            }
            (first.ok_or("no point converged next to the starting point")?, t0)
        }
    };
    let (t, det_sign) = sc.tangent(&first.js, seed).ok_or("singular Jacobian at the first point")?;
    let y = sc.unscale_fixed(&first.yh, first.fixed);
    let o = obs.observe(&y, &t, None);
    let mut start = ArcPoint { y, t, det_sign, iterations: first.iterations, residual: first.residual, obs: o, yh: first.yh };
    sc.adapt(&mut start, st);
    Ok(run(&mut sc, start, st, obs))
}

fn run<P: ArcProblem, O: Clone>(sc: &mut Scaled<P>, start: ArcPoint<O>, st: &ArcSettings, obs: &mut dyn Observer<O>) -> ArcCurve<O> {
    let y_first = start.y.clone();
    let t_first = start.t.clone();
    let mut yh_first = start.yh.clone();
    let stop_now = start.obs.runaway || start.obs.stop;
    let mut cur = start;
    let mut curve = ArcCurve { points: vec![cur.clone()], special: Vec::new(), stop: ArcStop::MaxSteps, steps: 0, rejected: 0, jacobians: 0 };
    if stop_now {
        curve.stop = if cur.obs.runaway { ArcStop::Runaway } else { ArcStop::Observer };
        curve.jacobians = sc.jacobians.get();
        return curve;
    }
    let mut h = st.h0.min(st.h_max);
    let p = st.param;
    // accepted steps are capped by max_steps; accepted and rejected ones together by
    // 8 × max_steps (each rejection halves h, so a run of them ends at h_min anyway)
    let attempts = st.max_steps.saturating_mul(8).max(64);
    loop {
        if curve.steps >= st.max_steps || curve.steps + curve.rejected >= attempts {
            curve.stop = ArcStop::MaxSteps;
            break;
        }
        if h < st.h_min {
            curve.stop = ArcStop::StepTooSmall;
            break;
        }
        if sc.problem().cancelled() {
            curve.stop = ArcStop::Cancelled;
            break;
        }
        let next = sc.correct(&cur.yh, &cur.t, h, st).and_then(|c| sc.tangent(&c.js, &cur.t).map(|td| (c, td)));
        let (c, (t, det_sign)) = match next {
            Some(v) if ((v.1).0.dot(&cur.t).clamp(-1.0, 1.0).acos() <= st.max_turn && !leg_jump(&cur, &v.0.yh, (v.1).1, h)) || h <= 2.0 * st.h_min => v,
            _ => {
                curve.rejected += 1;
                h *= 0.5;
                continue;
            }
        };
        let y = sc.unscale(&c.yh);
        curve.steps += 1;
        // Leaving the range: end exactly on the bound (no observation beyond it).
        let (lo, hi) = (st.range[0], st.range[1]);
        if y[p] > hi || y[p] < lo {
            let bound = if y[p] > hi { hi } else { lo };
            let th = (bound - cur.y[p]) / (y[p] - cur.y[p]);
            let guess = &cur.yh + (&c.yh - &cur.yh) * th;
            curve.stop = ArcStop::RangeEnd;
            if let Some(cb) = sc.correct_fixed(&guess, p, bound, st) {
                if let Some((tb, ds)) = sc.tangent(&cb.js, &cur.t) {
                    let yb = sc.unscale_fixed(&cb.yh, cb.fixed);
                    let o = obs.observe(&yb, &tb, None);
                    let pt = ArcPoint { y: yb, t: tb, det_sign: ds, iterations: cb.iterations, residual: cb.residual, obs: o, yh: cb.yh };
                    let hb = (&pt.yh - &cur.yh).dot(&cur.t);
                    if !insert(sc, &mut curve, &cur, &pt, hb, st, obs) {
                        curve.points.push(pt);
                    } else {
                        curve.stop = ArcStop::Observer;
                    }
                }
            }
            break;
        }
        let o = obs.observe(&y, &t, None);
        let pt = ArcPoint { y, t, det_sign, iterations: c.iterations, residual: c.residual, obs: o, yh: c.yh };
        if insert(sc, &mut curve, &cur, &pt, h, st, obs) {
            curve.stop = ArcStop::Observer;
            break;
        }
        let (runaway, stop) = (pt.obs.runaway, pt.obs.stop);
        let closed = curve.steps > 3 && (&pt.yh - &yh_first).norm() < 0.5 * h && pt.t.dot(&t_first) > 0.0;
        let mut pt = pt;
        if sc.adapt(&mut pt, st) {
            yh_first = sc.scale(&y_first);
        }
        curve.points.push(pt.clone());
        if runaway {
            curve.stop = ArcStop::Runaway;
            break;
        }
        if stop {
            curve.stop = ArcStop::Observer;
            break;
        }
        if closed {
            curve.stop = ArcStop::Loop;
            break;
        }
        if !obs.progress(curve.steps, &pt.y) {
            curve.stop = ArcStop::Cancelled;
            break;
        }
        if c.iterations <= if st.chord { 5 } else { 3 } {
            h = (h * 1.5).min(st.h_max);
        }
        cur = pt;
    }
    curve.jacobians = sc.jacobians.get();
    curve
}

/// A corrector that converged onto the other leg of a hairpin fold instead of following the
/// curve round it: the bordered determinant changes sign (the orientation kept from `t_k`
/// points backward along the other leg) while the corrected point lies farther than `h/4`
/// from the predictor `ŷ_k + h t_k` (following the curve, the corrector moves it by about
/// `h·θ/2` for a tangent turn θ ≤ `max_turn`). The curve would then run back round the fold
/// and retrace itself (measured: the `table1-exact` load path at Ω = 0.3 retraced 20 special
/// points in reverse until `max_steps`). A simple branch point also changes the sign, but
/// there the corrector lands next to the predictor.
fn leg_jump<O>(cur: &ArcPoint<O>, yh: &DVector<f64>, det: f64, h: f64) -> bool {
    if !(det * cur.det_sign < 0.0) {
        return false;
    }
    let pred = &cur.yh + &cur.t * h;
    (yh - pred).norm() > 0.25 * h
}

/// The special points between `a` and `b` (step length h from a), inside the range, edited by
/// the observer, inserted before `b` is pushed; true if one of them ends the curve
/// (`stop_on_test`; the later ones are dropped).
fn insert<P: ArcProblem, O: Clone>(sc: &Scaled<P>, curve: &mut ArcCurve<O>, a: &ArcPoint<O>, b: &ArcPoint<O>, h: f64, st: &ArcSettings, obs: &mut dyn Observer<O>) -> bool {
    let mut found = detect(sc, a, b, h, st, obs);
    // special points beyond the range are not reported (the curve ends on its bound)
    found.retain(|e| e.point.y[st.param] >= st.range[0] && e.point.y[st.param] <= st.range[1]);
    obs.events(a, b, curve.steps, &mut found);
    for e in found {
        curve.special.push(ArcSpecial { test: e.test, index: curve.points.len() - 1, point: e.point.clone() });
        curve.points.push(e.point);
        if st.stop_on_test == Some(e.test) {
            return true;
        }
    }
    false
}
