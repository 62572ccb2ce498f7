//! Pseudo-arclength continuation of the solution curve of `F(y) = 0`, `F: ℝ^{m+1} → ℝ^m`
//! (Keller 1977; Allgower & Georg, *Introduction to Numerical Continuation Methods*, SIAM 2003,
//! ch. 2; Seydel, *Practical Bifurcation and Stability Analysis*, 3rd ed., 2010, §4.5–4.7), as
//! the harmonic-balance branches need it (Krack & Gross 2019, §4.1; NLvib's
//! `solve_and_continue.m`): y = (harmonic coefficients, Ω) or (…, λ) for one branch, and
//! (…, Ω, λ) with a bifurcation condition for a two-parameter curve.
//!
//! In scaled variables `ŷ = y ./ s` (s: [`ArcSettings::scale`]), from a point ŷ_k with unit
//! tangent t_k the predictor is `ŷ_k + h t_k` and the corrector is Newton on
//! `F(y) = 0`, `t_k·(ŷ − ŷ_k) = h` (bordered Jacobian `[F_y S; t_kᵀ]`). The tangent at the new
//! point solves `[F_y S; t_kᵀ] t = e_{m+1}`, normalized (this keeps the orientation through
//! folds); `det [F_y S; tᵀ]` is the branch-point test (sign change at a simple bifurcation, not
//! at a fold).
//!
//! Step control: ×1.5 after a corrector of ≤ 3 iterations, ×0.5 after a failed corrector or a
//! tangent turn above `max_turn`; the run ends (never hangs) with one of the [`ArcStop`]
//! reasons: the watched parameter leaves its range (the last point then lies exactly on the
//! bound), a step below `h_min`, `max_steps` steps, a runaway state, a closed loop, a stop
//! requested by the observer or a cancel from the progress callback.
//!
//! Special points: the observer returns test-function values per point; a sign change between
//! two consecutive points is refined by the Illinois (modified regula falsi) method on the step
//! length from the first of them, each trial being a corrected point of the curve, at most
//! `refine_iterations` trials.

use nalgebra::{DMatrix, DVector};

/// A curve `F(y) = 0` with `m` equations in `m + 1` unknowns.
pub trait ArcProblem {
    /// m.
    fn dim(&self) -> usize;
    /// `F(y)` and, with `jac`, `∂F/∂y` (m × (m+1)); None if the evaluation failed.
    fn eval(&self, y: &DVector<f64>, jac: bool) -> Option<(DVector<f64>, Option<DMatrix<f64>>)>;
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
    /// Convergence: scaled correction ‖δ/s‖∞ below this.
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
    /// End the curve at the first special point of this observer test (e.g. the first period
    /// doubling of a force response: its threshold); None: never.
    pub stop_on_test: Option<usize>,
    /// Unknowns sharing one scale that grows with them: after each point their scale becomes
    /// `max(scale, ‖y_group‖₂)` (e.g. the harmonic coefficients, whose size changes by orders
    /// of magnitude through a resonance: a traverse of the amplitude range then costs a scaled
    /// arclength of order 1; the tangent is rescaled with it). Empty: fixed scales.
    pub adapt: Vec<usize>,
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
    /// Normalized `det [F_y S; tᵀ]` (branch-point test; its sign is what matters).
    pub det_sign: f64,
    /// Newton iterations of its corrector.
    pub iterations: usize,
    /// ‖F‖∞ at the point.
    pub residual: f64,
    /// The observer's tests and payload.
    pub obs: Observation<O>,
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

struct Scaled<'a, P: ArcProblem> {
    p: &'a P,
    s: DVector<f64>,
    jacobians: std::cell::Cell<usize>,
    /// The scaled Jacobian at the last converged point (chord corrector).
    chord_j: std::cell::RefCell<Option<(DVector<f64>, DMatrix<f64>)>>,
}

impl<P: ArcProblem> Scaled<'_, P> {
    fn m(&self) -> usize {
        self.p.dim()
    }
    /// F and F_y S at y (unscaled y).
    fn eval(&self, y: &DVector<f64>) -> Option<(DVector<f64>, DMatrix<f64>)> {
        self.jacobians.set(self.jacobians.get() + 1);
        let (f, j) = self.p.eval(y, true)?;
        let mut j = j?;
        for c in 0..j.ncols() {
            let sc = self.s[c];
            j.column_mut(c).iter_mut().for_each(|v| *v *= sc);
        }
        if f.iter().all(|v| v.is_finite()) && j.iter().all(|v| v.is_finite()) {
            Some((f, j))
        } else {
            None
        }
    }
    /// Tangent from the scaled Jacobian, oriented by `t_prev`; (t, the normalized
    /// `sign(det) |det|^{1/(m+1)}` of `[F_y S; tᵀ]`, continuous along the curve and changing sign
    /// at a simple branch point).
    fn tangent(&self, js: &DMatrix<f64>, t_prev: &DVector<f64>) -> Option<(DVector<f64>, f64)> {
        let m = self.m();
        let mut a = DMatrix::zeros(m + 1, m + 1);
        a.view_mut((0, 0), (m, m + 1)).copy_from(js);
        a.row_mut(m).copy_from(&t_prev.transpose());
        let mut e = DVector::zeros(m + 1);
        e[m] = 1.0;
        let lu = a.lu();
        let t = lu.solve(&e)?;
        let nt = t.norm();
        if !(nt.is_finite() && nt > 0.0) {
            return None;
        }
        // det [J; tᵀ] from the factorization of A = [J; t_prevᵀ] (no second one): the last rows
        // differ by (t − t_prev)ᵀ and A t̃ = e_{m+1}, so det [J; tᵀ] = det A (1 + (t − t_prev)ᵀ t̃)
        // = det A · tᵀt̃ = det A · |t̃| (t = t̃/|t̃|, t_prevᵀ t̃ = 1)
        let t = t / nt;
        let (sign, logs) = lu_sign_log(&lu);
        Some((t, sign * ((logs + nt.ln()) / (m + 1) as f64).exp()))
    }
    /// Newton corrector from y_k + h t_k (scaled) with the arclength constraint.
    /// Newton corrector from y_k + h t_k (scaled) with the arclength constraint; returns the
    /// point, the Jacobian at it, the iterations and ‖F‖∞. With `st.chord` the iteration
    /// matrix is the Jacobian at y_k (kept from the point's own correction) bordered by t_k, a
    /// residual per iteration, rebuilt at the iterate when the contraction is slower than 0.3;
    /// the Jacobian at the converged point is then evaluated once (it gives the tangent, the
    /// next step's iteration matrix and the observer's evaluation, all exact at the point).
    fn correct(&self, yk: &DVector<f64>, tk: &DVector<f64>, h: f64, st: &ArcSettings) -> Option<(DVector<f64>, DMatrix<f64>, usize, f64)> {
        let m = self.m();
        let mut y = yk + self.s.component_mul(tk) * h;
        let mut prev = f64::INFINITY;
        let bordered = |js: &DMatrix<f64>| {
            let mut a = DMatrix::zeros(m + 1, m + 1);
            a.view_mut((0, 0), (m, m + 1)).copy_from(js);
            a.row_mut(m).copy_from(&tk.transpose());
            a.lu()
        };
        let mut lu = None;
        if st.chord {
            if let Some((yc, jc)) = self.chord_j.borrow().as_ref() {
                if yc == yk {
                    lu = Some(bordered(jc));
                }
            }
        }
        let mut last_js: Option<DMatrix<f64>> = None;
        let mut rebuilds = 0;
        for it in 1..=st.max_newton {
            let f = if lu.is_some() && st.chord {
                let (f, _) = self.p.eval(&y, false)?;
                if !f.iter().all(|v| v.is_finite()) {
                    return None;
                }
                f
            } else {
                let (f, js) = self.eval(&y)?;
                lu = Some(bordered(&js));
                last_js = Some(js);
                rebuilds += 1;
                f
            };
            let mut rhs = DVector::zeros(m + 1);
            rhs.rows_mut(0, m).copy_from(&(-&f));
            let dyh = (&y - yk).component_div(&self.s);
            rhs[m] = h - tk.dot(&dyh);
            let d = lu.as_ref()?.solve(&rhs)?;
            let dn = d.amax();
            if !dn.is_finite() || (it > 2 && dn > 0.5 * prev && (!st.chord || rebuilds > 1)) {
                return None;
            }
            y += self.s.component_mul(&d);
            if dn <= st.tol {
                let js = if st.chord {
                    // the Jacobian at the converged point, and one Newton update with it (the
                    // chord's linear convergence leaves an error of the order of tol; this
                    // brings it to the order of tol²)
                    let (f1, js) = self.eval(&y)?;
                    let a = {
                        let mut a = DMatrix::zeros(m + 1, m + 1);
                        a.view_mut((0, 0), (m, m + 1)).copy_from(&js);
                        a.row_mut(m).copy_from(&tk.transpose());
                        a
                    };
                    let mut rhs = DVector::zeros(m + 1);
                    rhs.rows_mut(0, m).copy_from(&(-&f1));
                    rhs[m] = h - tk.dot(&(&y - yk).component_div(&self.s));
                    if let Some(d1) = a.lu().solve(&rhs) {
                        if d1.amax().is_finite() && d1.amax() <= 10.0 * st.tol {
                            y += self.s.component_mul(&d1);
                        }
                    }
                    *self.chord_j.borrow_mut() = Some((y.clone(), js.clone()));
                    js
                } else {
                    last_js?
                };
                return Some((y, js, it, f.amax()));
            }
            // chord: rebuild at the next iterate when the contraction is slow
            if st.chord && it > 1 && dn > 0.3 * prev {
                lu = None;
            }
            prev = dn;
        }
        None
    }
    /// Grow the shared scale of `st.adapt` to the point's size, rescaling its tangent.
    fn adapt<O>(&mut self, pt: &mut ArcPoint<O>, st: &ArcSettings) {
        if st.adapt.is_empty() {
            return;
        }
        let big = st.adapt.iter().map(|&i| pt.y[i] * pt.y[i]).sum::<f64>().sqrt();
        let old = self.s[st.adapt[0]];
        if big > old && big.is_finite() {
            // unscaled tangent s·t is kept: t_i ← t_i s_old/s_new on the group
            for &i in &st.adapt {
                self.s[i] = big;
                pt.t[i] *= old / big;
            }
            let nt = pt.t.norm();
            pt.t /= nt;
        }
    }

    /// Newton at fixed y[param] = value, from y0.
    fn correct_fixed(&self, y0: &DVector<f64>, param: usize, value: f64, st: &ArcSettings) -> Option<(DVector<f64>, DMatrix<f64>, usize, f64)> {
        let m = self.m();
        let mut y = y0.clone();
        y[param] = value;
        for it in 1..=st.max_newton {
            let (f, js) = self.eval(&y)?;
            let mut a = DMatrix::zeros(m + 1, m + 1);
            a.view_mut((0, 0), (m, m + 1)).copy_from(&js);
            a[(m, param)] = 1.0;
            let mut rhs = DVector::zeros(m + 1);
            rhs.rows_mut(0, m).copy_from(&(-&f));
            let d = a.lu().solve(&rhs)?;
            let dn = d.amax();
            if !dn.is_finite() {
                return None;
            }
            y += self.s.component_mul(&d);
            y[param] = value;
            if dn <= st.tol {
                return Some((y, js, it, f.amax()));
            }
        }
        None
    }
}

/// Sign and log |det| of an LU factorization.
fn lu_sign_log(lu: &nalgebra::linalg::LU<f64, nalgebra::Dyn, nalgebra::Dyn>) -> (f64, f64) {
    let u = lu.u();
    let mut sign = if lu.p().determinant::<f64>() < 0.0 { -1.0 } else { 1.0 };
    let mut logs = 0.0;
    for i in 0..u.nrows() {
        let d = u[(i, i)];
        if d < 0.0 {
            sign = -sign;
        }
        logs += d.abs().max(1e-300).ln();
    }
    (sign, logs)
}

/// Continue the curve through `y0` (a solution, refined by Newton at fixed `y0[param]`) in the
/// direction `dir0` (unscaled; its sign orients the curve). `observe(y, t, which)` returns the
/// tests and payload of a point (`which = Some(k)` at refinement trials: only test k is
/// needed); `progress(steps, y)` returning false cancels.
pub fn trace<P: ArcProblem, O: Clone>(
    prob: &P,
    y0: &DVector<f64>,
    dir0: &DVector<f64>,
    st: &ArcSettings,
    observe: &mut dyn FnMut(&DVector<f64>, &DVector<f64>, Option<usize>) -> Observation<O>,
    progress: &mut dyn FnMut(usize, &DVector<f64>) -> bool,
) -> Result<ArcCurve<O>, &'static str> {
    let mut sc = Scaled { p: prob, s: st.scale.clone(), jacobians: std::cell::Cell::new(0), chord_j: std::cell::RefCell::new(None) };
    let first = sc.correct_fixed(y0, st.param, y0[st.param], st).ok_or("the starting point did not converge")?;
    let t_seed = dir0.component_div(&st.scale).normalize();
    begin(&mut sc, first, &t_seed, st, observe, progress)
}

/// Continue from a known point and tangent (e.g. a branch point and the bifurcating direction):
/// the first point solves `F = 0`, `t·(ŷ − ŷ₀) = h` for the largest h ≤ h0 that converges.
pub fn trace_from<P: ArcProblem, O: Clone>(
    prob: &P,
    y0: &DVector<f64>,
    dir0: &DVector<f64>,
    st: &ArcSettings,
    observe: &mut dyn FnMut(&DVector<f64>, &DVector<f64>, Option<usize>) -> Observation<O>,
    progress: &mut dyn FnMut(usize, &DVector<f64>) -> bool,
) -> Result<ArcCurve<O>, &'static str> {
    let mut sc = Scaled { p: prob, s: st.scale.clone(), jacobians: std::cell::Cell::new(0), chord_j: std::cell::RefCell::new(None) };
    let t0 = dir0.component_div(&st.scale).normalize();
    let mut h = st.h0;
    while h >= st.h_min {
        if let Some(first) = sc.correct(y0, &t0, h, st) {
            return begin(&mut sc, first, &t0, st, observe, progress);
        }
        h *= 0.5;
    }
    Err("no point converged next to the starting point")
}

/// The first point (corrected y, its Jacobian, iterations, residual) with its tangent oriented
/// by `t_seed`, observed, then the run.
#[allow(clippy::type_complexity)]
fn begin<P: ArcProblem, O: Clone>(
    sc: &mut Scaled<P>,
    first: (DVector<f64>, DMatrix<f64>, usize, f64),
    t_seed: &DVector<f64>,
    st: &ArcSettings,
    observe: &mut dyn FnMut(&DVector<f64>, &DVector<f64>, Option<usize>) -> Observation<O>,
    progress: &mut dyn FnMut(usize, &DVector<f64>) -> bool,
) -> Result<ArcCurve<O>, &'static str> {
    let (y, js, it, res) = first;
    let (t, det_sign) = sc.tangent(&js, t_seed).ok_or("singular Jacobian at the first point")?;
    let obs = observe(&y, &t, None);
    let mut start = ArcPoint { y, t, det_sign, iterations: it, residual: res, obs };
    sc.adapt(&mut start, st);
    Ok(run(sc, start, st, observe, progress))
}

fn run<P: ArcProblem, O: Clone>(
    sc: &mut Scaled<P>,
    start: ArcPoint<O>,
    st: &ArcSettings,
    observe: &mut dyn FnMut(&DVector<f64>, &DVector<f64>, Option<usize>) -> Observation<O>,
    progress: &mut dyn FnMut(usize, &DVector<f64>) -> bool,
) -> ArcCurve<O> {
    let y_first = start.y.clone();
    let t_first = start.t.clone();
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
    loop {
        if curve.steps >= st.max_steps {
            curve.stop = ArcStop::MaxSteps;
            break;
        }
        if h < st.h_min {
            curve.stop = ArcStop::StepTooSmall;
            break;
        }
        let next = sc.correct(&cur.y, &cur.t, h, st).and_then(|(y, js, it, res)| {
            let (t, det_sign) = sc.tangent(&js, &cur.t)?;
            Some((y, t, det_sign, it, res))
        });
        let (y, t, det_sign, it, res) = match next {
            Some(v) if v.1.dot(&cur.t).clamp(-1.0, 1.0).acos() <= st.max_turn || h <= 2.0 * st.h_min => v,
            _ => {
                curve.rejected += 1;
                h *= 0.5;
                continue;
            }
        };
        // Leaving the range: end exactly on the bound (no observation beyond it).
        let (lo, hi) = (st.range[0], st.range[1]);
        if y[p] > hi || y[p] < lo {
            let bound = if y[p] > hi { hi } else { lo };
            let th = (bound - cur.y[p]) / (y[p] - cur.y[p]);
            let guess = &cur.y + (&y - &cur.y) * th;
            if let Some((yb, js, itb, resb)) = sc.correct_fixed(&guess, p, bound, st) {
                if let Some((tb, ds)) = sc.tangent(&js, &cur.t) {
                    let obs = observe(&yb, &tb, None);
                    let pt = ArcPoint { y: yb, t: tb, det_sign: ds, iterations: itb, residual: resb, obs };
                    detect(sc, &mut curve, &cur, &pt, st, observe);
                    curve.points.push(pt);
                }
            }
            curve.steps += 1;
            curve.stop = ArcStop::RangeEnd;
            break;
        }
        curve.steps += 1;
        let obs = observe(&y, &t, None);
        let pt = ArcPoint { y, t, det_sign, iterations: it, residual: res, obs };
        let before = curve.special.len();
        detect(sc, &mut curve, &cur, &pt, st, observe);
        if st.stop_on_test.is_some() && curve.special[before..].iter().any(|s| Some(s.test) == st.stop_on_test) {
            curve.stop = ArcStop::Observer;
            break;
        }
        let (runaway, stop) = (pt.obs.runaway, pt.obs.stop);
        let closed = curve.steps > 3 && (&pt.y - &y_first).component_div(&sc.s).norm() < 0.5 * h && pt.t.dot(&t_first) > 0.0;
        let mut pt = pt;
        sc.adapt(&mut pt, st);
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
        if !progress(curve.steps, &pt.y) {
            curve.stop = ArcStop::Cancelled;
            break;
        }
        if it <= if st.chord { 5 } else { 3 } {
            h = (h * 1.5).min(st.h_max);
        }
        cur = pt;
    }
    curve.jacobians = sc.jacobians.get();
    curve
}

/// Sign changes of the tests (and of the branch-point determinant) between `a` and `b`,
/// refined and inserted before `b` is pushed.
fn detect<P: ArcProblem, O: Clone>(
    sc: &Scaled<P>,
    curve: &mut ArcCurve<O>,
    a: &ArcPoint<O>,
    b: &ArcPoint<O>,
    st: &ArcSettings,
    observe: &mut dyn FnMut(&DVector<f64>, &DVector<f64>, Option<usize>) -> Observation<O>,
) {
    let mut found: Vec<(f64, usize, ArcPoint<O>)> = Vec::new();
    let h = (&b.y - &a.y).component_div(&sc.s).dot(&a.t);
    let nt = a.obs.tests.len().min(b.obs.tests.len());
    for k in 0..nt {
        let (fa, fb) = (a.obs.tests[k], b.obs.tests[k]);
        if !(fa.is_finite() && fb.is_finite()) || fa == 0.0 || fa.signum() == fb.signum() {
            continue;
        }
        if !st.refine.get(k).copied().unwrap_or(true) {
            // reported at b itself (inserted as a copy of b just before it)
            found.push((h, k, b.clone()));
            continue;
        }
        let pt = refine(sc, a, h, fa, fb, st, &mut |y, t| observe(y, t, Some(k)).tests.get(k).copied().unwrap_or(f64::NAN)).map(|(hm, y, t, ds, it, res)| {
            let obs = observe(&y, &t, None);
            (hm, ArcPoint { y, t, det_sign: ds, iterations: it, residual: res, obs })
        });
        if let Some((hm, pt)) = pt {
            found.push((hm, k, pt));
        }
    }
    if a.det_sign.signum() != b.det_sign.signum() {
        let pt = refine(sc, a, h, a.det_sign, b.det_sign, st, &mut |_, _| f64::NAN).map(|(hm, y, t, ds, it, res)| {
            let obs = observe(&y, &t, None);
            (hm, ArcPoint { y, t, det_sign: ds, iterations: it, residual: res, obs })
        });
        if let Some((hm, pt)) = pt {
            found.push((hm, TEST_BP, pt));
        }
    }
    found.sort_by(|x, y| x.0.total_cmp(&y.0));
    for (_, k, pt) in found {
        curve.special.push(ArcSpecial { test: k, index: curve.points.len() - 1, point: pt.clone() });
        curve.points.push(pt);
    }
}

/// Illinois refinement of a sign change on the step length from `a`; `test(y, t)` gives the
/// test value at a trial point (NaN: use the normalized branch-point determinant).
#[allow(clippy::type_complexity)]
fn refine<P: ArcProblem, O>(
    sc: &Scaled<P>,
    a: &ArcPoint<O>,
    h: f64,
    fa0: f64,
    fb0: f64,
    st: &ArcSettings,
    test: &mut dyn FnMut(&DVector<f64>, &DVector<f64>) -> f64,
) -> Option<(f64, DVector<f64>, DVector<f64>, f64, usize, f64)> {
    let (mut ha, mut fa, mut hb, mut fb) = (0.0, fa0, h, fb0);
    let det_mode = test(&a.y, &a.t).is_nan();
    let mut best = None;
    let mut side = 0i32;
    for _ in 0..st.refine_iterations {
        let hm = (ha * fb - hb * fa) / (fb - fa);
        let hm = if hm.is_finite() && hm > ha && hm < hb { hm } else { 0.5 * (ha + hb) };
        let Some((y, js, it, res)) = sc.correct(&a.y, &a.t, hm, st) else { break };
        let Some((t, ds)) = sc.tangent(&js, &a.t) else { break };
        let fm = if det_mode { ds } else { test(&y, &t) };
        if !fm.is_finite() {
            break;
        }
        let done = fm == 0.0 || (hb - ha) <= 1e-10 * h.abs().max(1e-300) || fm.abs() <= 1e-12 * fa0.abs().max(fb0.abs());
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
        best = Some((hm, y, t, ds, it, res));
        if done {
            break;
        }
    }
    best
}
