//! The problem side of a continuation (as BifurcationKit separates problem, settings and
//! algorithm): the curve `F(y) = 0` ([`ArcProblem`]), the settings ([`ArcSettings`],
//! [`ArcMethod`]), the observer of its points ([`Observer`], [`Observation`]), and what a run
//! returns ([`ArcPoint`], [`ArcSpecial`], [`ArcCurve`], [`ArcStop`]). The algorithm that uses
//! them is [`super::arclength`] (with [`super::corrector`] and [`super::events`]); these types
//! import nothing from it, so the engine's files form no circle.

use nalgebra::{DMatrix, DVector};

/// A curve `F(y) = 0` with `m` equations in `m + 1` unknowns.
pub trait ArcProblem {
    /// m.
    fn dim(&self) -> usize;
    /// `F(y)` and, with `jac`, `∂F/∂y` (m × (m+1)); None if the evaluation failed.
    fn eval(&self, y: &DVector<f64>, jac: bool) -> Option<(DVector<f64>, Option<DMatrix<f64>>)>;
    /// True once the computation is cancelled from outside (a heartbeat, [`crate::heartbeat`]):
    /// the curve then ends at once with [`ArcStop::Cancelled`] instead of halving its step
    /// down to `h_min` on evaluations that fail. Default: never.
    fn cancelled(&self) -> bool {
        false
    }
    /// A unit of work is about to run (a factorization of the bordered Jacobian): the
    /// problem's heartbeat ([`crate::heartbeat`]); false once cancelled. Default: nothing.
    fn beat(&self) -> bool {
        true
    }
}

/// Settings.
#[derive(Clone, Debug)]
pub struct ArcSettings {
    /// Scale of each unknown (m + 1).
    pub scale: DVector<f64>,
    /// Initial step (scaled arclength).
    pub h0: f64,
    /// Smallest step.
    pub h_min: f64,
    /// Largest step.
    pub h_max: f64,
    /// Step cap.
    pub max_steps: usize,
    /// Newton iterations per corrector.
    pub max_newton: usize,
    /// Convergence: scaled correction ‖δ/s‖∞ below this (relative to `1 + ‖ŷ‖∞` with
    /// [`ArcMethod::relative_tol`]).
    pub tol: f64,
    /// Largest tangent turn per step (rad).
    pub max_turn: f64,
    /// The watched parameter: index in y and its range.
    pub param: usize,
    /// Range of the watched parameter.
    pub range: [f64; 2],
    /// Illinois trials per special point.
    pub refine_iterations: usize,
    /// Chord corrector: the first iterate's Jacobian serves the later iterations (rebuilt when
    /// the contraction is slower than 0.3); the tangent then comes from that Jacobian too.
    pub chord: bool,
    /// Per observer test: refine its sign changes (true) or report them at the second point of
    /// the step (false, e.g. tests that cost a stability computation per trial); missing
    /// entries refine.
    pub refine: Vec<bool>,
    /// End the curve at the first special point of this test (observer index or [`TEST_BP`];
    /// e.g. the first period doubling of a force response: its threshold); None: never.
    pub stop_on_test: Option<usize>,
    /// Unknowns sharing one scale that grows with them: after each point their scale becomes
    /// `max(scale, ‖y_group‖₂)` (e.g. the harmonic coefficients, whose size changes by orders
    /// of magnitude through a resonance: a traverse of the amplitude range then costs a scaled
    /// arclength of order 1; the tangent is rescaled with it). Empty: fixed scales.
    pub adapt: Vec<usize>,
    /// Damped fallback of the corrector ([`super::corrector`]): when the Newton or chord
    /// corrector fails, the same bordered system is solved again by Newton with an Armijo
    /// backtracking line search (Jacobian at every iterate, up to `4 max_newton` iterations)
    /// before the step is halved; for piecewise-smooth problems (clipped contacts) whose
    /// undamped corrector cycles near a kink. False: the undamped correctors only.
    pub damped: bool,
}

impl Default for ArcSettings {
    /// Unit scales, h0 = 0.01 in [1e−9, 0.05], 5000 steps, 12 Newton iterations to 1e−13,
    /// turns ≤ 0.15 rad, y[0] unbounded, 30 Illinois trials, Newton corrector, every test
    /// refined, no stop test, fixed scales, no damped fallback.
    fn default() -> Self {
        ArcSettings {
            scale: DVector::zeros(0),
            h0: 0.01,
            h_min: 1e-9,
            h_max: 0.05,
            max_steps: 5000,
            max_newton: 12,
            tol: 1e-13,
            max_turn: 0.15,
            param: 0,
            range: [f64::NEG_INFINITY, f64::INFINITY],
            refine_iterations: 30,
            chord: false,
            refine: Vec::new(),
            stop_on_test: None,
            adapt: Vec::new(),
            damped: false,
        }
    }
}

/// The form of the branch-point test `det [F_y S; tᵀ]`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BpTest {
    /// `sign(det) |det|^{1/(m+1)}` from the factorization that gives the tangent (continuous,
    /// of order one whatever m).
    Root,
    /// The determinant itself, from a factorization of `[F_y S; tᵀ]`.
    Determinant,
}

/// Numerical choices of the engine (the defaults are the harmonic-balance branches'; the
/// equilibria of [`super::equilibria`] use [`ArcMethod::equilibria`]).
#[derive(Clone, Debug)]
pub struct ArcMethod {
    /// Origin o of the scaled variables `ŷ = (y − o) ./ s` (empty: zero).
    pub origin: Vec<f64>,
    /// Corrector tolerance relative to `1 + ‖ŷ‖∞` (else absolute).
    pub relative_tol: bool,
    /// Branch-point test.
    pub bp_test: BpTest,
    /// Illinois stops when the bracket is below `refine_tol[0]` × the step or the test below
    /// `refine_tol[1]` × its larger value at the step's ends.
    pub refine_tol: [f64; 2],
    /// A sign change whose refinement never converged is reported at the step's end point
    /// (else dropped).
    pub unrefined_at_end: bool,
}

impl Default for ArcMethod {
    fn default() -> Self {
        ArcMethod { origin: Vec::new(), relative_tol: false, bp_test: BpTest::Root, refine_tol: [1e-10, 1e-12], unrefined_at_end: false }
    }
}

impl ArcMethod {
    /// Equilibria with the parameter last, its origin at `p0`: relative tolerance, raw
    /// determinant, Illinois to round-off.
    pub fn equilibria(n: usize, p0: f64) -> Self {
        let mut origin = vec![0.0; n + 1];
        origin[n] = p0;
        ArcMethod { origin, relative_tol: true, bp_test: BpTest::Determinant, refine_tol: [1e-14, 1e-13], unrefined_at_end: true }
    }
}

/// Why a curve ended.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "camelCase")]
pub enum ArcStop {
    /// The watched parameter reached the end of its range.
    RangeEnd,
    /// Step cap.
    MaxSteps,
    /// The corrector kept failing down to the smallest step.
    StepTooSmall,
    /// The state left the model's range (observer's runaway test).
    Runaway,
    /// Back at the first point.
    Loop,
    /// The observer asked to stop (e.g. a branch point with stop-at-branch-point).
    Observer,
    /// The progress callback returned false.
    Cancelled,
}

/// What the observer says of a point.
#[derive(Clone, Debug)]
pub struct Observation<O> {
    /// Test functions (sign changes are special points).
    pub tests: Vec<f64>,
    /// Problem-specific payload (stability, multipliers …).
    pub payload: O,
    /// The state is out of range: end the curve here (kept as its last point).
    pub runaway: bool,
    /// End the curve after this point.
    pub stop: bool,
}

/// One point of a curve.
#[derive(Clone, Debug)]
pub struct ArcPoint<O> {
    /// Unknowns (unscaled).
    pub y: DVector<f64>,
    /// Unit tangent in scaled variables.
    pub t: DVector<f64>,
    /// `det [F_y S; tᵀ]` in the form of [`ArcMethod::bp_test`] (branch-point test; its sign is
    /// what matters).
    pub det_sign: f64,
    /// Newton iterations of its corrector.
    pub iterations: usize,
    /// ‖F‖∞ at the point.
    pub residual: f64,
    /// The observer's tests and payload.
    pub obs: Observation<O>,
    /// Scaled unknowns ŷ (the corrector's own values).
    pub(crate) yh: DVector<f64>,
}

/// A refined special point: test `test` changed sign between `points[index]` and
/// `points[index + 1]`; `point` lies between them (it is also inserted there).
#[derive(Clone, Debug)]
pub struct ArcSpecial<O> {
    /// Index of the test function (observer's order; [`TEST_BP`] is the driver's own).
    pub test: usize,
    /// Index of the point on the curve.
    pub index: usize,
    /// The point.
    pub point: ArcPoint<O>,
}

/// A special point of one step before it is inserted ([`Observer::events`]).
#[derive(Clone, Debug)]
pub struct Event<O> {
    /// Step length from the step's first point (the events are in its order).
    pub h: f64,
    /// Test index (observer's order or [`TEST_BP`]).
    pub test: usize,
    /// The point.
    pub point: ArcPoint<O>,
}

/// Test index used by the driver for its own branch-point test (after the observer's tests).
pub const TEST_BP: usize = usize::MAX;

/// A continued curve.
#[derive(Clone, Debug)]
pub struct ArcCurve<O> {
    /// Points in order (special points included).
    pub points: Vec<ArcPoint<O>>,
    /// Special points.
    pub special: Vec<ArcSpecial<O>>,
    /// Why it ended.
    pub stop: ArcStop,
    /// Accepted steps.
    pub steps: usize,
    /// Rejected steps.
    pub rejected: usize,
    /// Residual evaluations with the Jacobian (the cost unit).
    pub jacobians: usize,
}

/// The observer of a curve's points.
pub trait Observer<O> {
    /// Tests and payload of the point y with tangent t; `which = Some(k)` at refinement trials
    /// of test k (only that test is needed).
    fn observe(&mut self, y: &DVector<f64>, t: &DVector<f64>, which: Option<usize>) -> Observation<O>;
    /// Whether the sign change of test k between a and b is a special point (checked before
    /// its refinement; default: yes).
    fn crossing(&mut self, _k: usize, _a: &ArcPoint<O>, _b: &ArcPoint<O>) -> bool {
        true
    }
    /// Edit the refined events of the step from a to b (sorted by h; `steps` accepted so far)
    /// before they are inserted: relabel, drop or add (default: none).
    fn events(&mut self, _a: &ArcPoint<O>, _b: &ArcPoint<O>, _steps: usize, _events: &mut Vec<Event<O>>) {}
    /// After each accepted point; false cancels.
    fn progress(&mut self, _steps: usize, _y: &DVector<f64>) -> bool {
        true
    }
}

/// How a curve starts (directions in scaled variables, unit length).
#[derive(Clone, Copy, Debug)]
pub enum ArcStart<'a> {
    /// From a near-solution y0, refined by Newton at fixed `y0[param]`; tangent oriented by
    /// `seed`.
    Fixed { y0: &'a DVector<f64>, seed: &'a DVector<f64> },
    /// From a solution y0 as it is; tangent oriented by `seed`.
    At { y0: &'a DVector<f64>, seed: &'a DVector<f64> },
    /// From a known point and direction (a branch point and the bifurcating direction): the
    /// first point solves `F = 0`, `t·(ŷ − ŷ₀) = h` for the largest h = h0/2^k ≥ h_min that
    /// converges.
    Along { y0: &'a DVector<f64>, t0: &'a DVector<f64> },
}

/// The observation closure of [`trace`]: `observe(y, t, which)`.
pub type ObserveFn<'a, O> = &'a mut dyn FnMut(&DVector<f64>, &DVector<f64>, Option<usize>) -> Observation<O>;
/// The progress closure of [`trace`]: `progress(steps, y)`, false cancels.
pub type ProgressFn<'a> = &'a mut dyn FnMut(usize, &DVector<f64>) -> bool;

