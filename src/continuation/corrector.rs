//! The engine's scaled variables, tangent and correctors ([`super::arclength`]; Allgower &
//! Georg 2003, §2.2–2.3 and §3.4 for the chord method; Seydel 2010, §4.4–4.5).
//!
//! Scaled unknowns `ŷ = (y − o) ./ s`, Jacobian `F_y S` (column j times s_j).
//!
//! - Tangent at ŷ, oriented by t_prev: `[F_y S; t_prevᵀ] t̃ = e_{m+1}`, `t = t̃/|t̃|`; with it
//!   the bordered determinant `det [F_y S; tᵀ]`, either from a second factorization or, from
//!   the first one, `det [F_y S; tᵀ] = det A · |t̃|` (the last rows differ by `(t − t_prev)ᵀ`
//!   and `A t̃ = e_{m+1}`, so the determinant is `det A (1 + (t − t_prev)ᵀ t̃) = det A · tᵀt̃`),
//!   normalized as `sign · |det|^{1/(m+1)}`.
//! - Corrector from the predictor `ŷ_k + h t_k`: Newton on `F(y) = 0`, `t_k·(ŷ − ŷ_k) = h`,
//!   `[F_y S; t_kᵀ] δ = −(F, t_k·(ŷ − ŷ_k) − h)`, converged when `‖δ‖∞ ≤ tol` (or
//!   `tol (1 + ‖ŷ‖∞)`); the Jacobian at the converged point then gives its tangent. Chord: the
//!   Jacobian at ŷ_k (kept from the point's own correction) serves every iteration, rebuilt at
//!   the iterate when the contraction is slower than 0.3, a failure when the correction stops
//!   contracting (> 0.5) after a rebuild; at convergence the Jacobian at the point is evaluated
//!   once and one Newton update with it brings the chord's error of order tol to order tol².
//! - Damped fallback ([`ArcSettings::damped`]): after a failed corrector, Newton with an
//!   Armijo line search on `½‖(F, t_k·(ŷ − ŷ_k) − h)‖²`, the Jacobian at every iterate (for
//!   piecewise-smooth F, whose full steps cycle across a kink).
//! - Newton at fixed `y[param] = value` (a start, the end on a range bound): the bordered row
//!   is `e_paramᵀ`.

use super::problem::{ArcMethod, ArcPoint, ArcProblem, ArcSettings, BpTest};
use nalgebra::{DMatrix, DVector};
use std::cell::{Cell, RefCell};

/// The problem in scaled variables, with the chord corrector's memory and the cost count.
pub struct Scaled<'a, P: ArcProblem> {
    p: &'a P,
    /// Scale s (the adaptive group changes it).
    pub s: DVector<f64>,
    o: DVector<f64>,
    relative_tol: bool,
    bp_test: BpTest,
    /// Illinois tolerances ([`ArcMethod::refine_tol`]).
    pub refine_tol: [f64; 2],
    /// [`ArcMethod::unrefined_at_end`].
    pub unrefined_at_end: bool,
    /// Evaluations with the Jacobian.
    pub jacobians: Cell<usize>,
    /// The scaled Jacobian at the last converged point (chord corrector).
    chord_j: RefCell<Option<(DVector<f64>, DMatrix<f64>)>>,
}

/// A corrected point: scaled unknowns, the scaled Jacobian for its tangent, iterations, ‖F‖∞,
/// and the unknown held fixed (index, value) if any.
pub struct Corrected {
    pub yh: DVector<f64>,
    pub js: DMatrix<f64>,
    pub iterations: usize,
    pub residual: f64,
    pub fixed: Option<(usize, f64)>,
}

/// LU of `[js; rowᵀ]`.
fn bordered(js: &DMatrix<f64>, row: &DVector<f64>) -> DMatrix<f64> {
    let m = js.nrows();
    let mut a = DMatrix::zeros(m + 1, m + 1);
    a.view_mut((0, 0), (m, m + 1)).copy_from(js);
    a.row_mut(m).copy_from(&row.transpose());
    a
}

/// Right-hand side `−(F, t_k·(ŷ − ŷ_k) − h)`.
fn arc_rhs(f: &DVector<f64>, tk: &DVector<f64>, y: &DVector<f64>, yk: &DVector<f64>, h: f64) -> DVector<f64> {
    let m = f.len();
    let mut rhs = DVector::zeros(m + 1);
    for i in 0..m {
        rhs[i] = -f[i];
    }
    rhs[m] = -(tk.dot(&(y - yk)) - h);
    rhs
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

impl<'a, P: ArcProblem> Scaled<'a, P> {
    /// The problem itself.
    pub fn problem(&self) -> &P {
        self.p
    }
    /// The problem with the settings' scale and the method's origin.
    pub fn new(p: &'a P, st: &ArcSettings, me: &ArcMethod) -> Self {
        let n = st.scale.len();
        let o = if me.origin.len() == n { DVector::from_vec(me.origin.clone()) } else { DVector::zeros(n) };
        Scaled { p, s: st.scale.clone(), o, relative_tol: me.relative_tol, bp_test: me.bp_test, refine_tol: me.refine_tol, unrefined_at_end: me.unrefined_at_end, jacobians: Cell::new(0), chord_j: RefCell::new(None) }
    }
    fn m(&self) -> usize {
        self.p.dim()
    }
    /// y of ŷ.
    pub fn unscale(&self, yh: &DVector<f64>) -> DVector<f64> {
        DVector::from_fn(yh.len(), |i, _| if self.o[i] == 0.0 { yh[i] * self.s[i] } else { self.o[i] + yh[i] * self.s[i] })
    }
    /// y of ŷ with the fixed unknown exactly at its value.
    pub fn unscale_fixed(&self, yh: &DVector<f64>, fixed: Option<(usize, f64)>) -> DVector<f64> {
        let mut y = self.unscale(yh);
        if let Some((i, v)) = fixed {
            y[i] = v;
        }
        y
    }
    /// ŷ of y.
    pub fn scale(&self, y: &DVector<f64>) -> DVector<f64> {
        DVector::from_fn(y.len(), |i, _| if self.o[i] == 0.0 { y[i] / self.s[i] } else { (y[i] - self.o[i]) / self.s[i] })
    }
    /// F and F_y S at ŷ.
    pub fn eval(&self, yh: &DVector<f64>) -> Option<(DVector<f64>, DMatrix<f64>)> {
        self.jacobians.set(self.jacobians.get() + 1);
        let (f, j) = self.p.eval(&self.unscale(yh), true)?;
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
    fn converged(&self, dn: f64, yh: &DVector<f64>, tol: f64) -> bool {
        if self.relative_tol {
            dn <= tol * (1.0 + yh.amax())
        } else {
            dn <= tol
        }
    }
    /// A point as it is (no correction).
    pub fn at(&self, yh: &DVector<f64>) -> Option<Corrected> {
        let (f, js) = self.eval(yh)?;
        Some(Corrected { yh: yh.clone(), js, iterations: 0, residual: f.amax(), fixed: None })
    }
    /// Tangent from the scaled Jacobian, oriented by `t_prev`, and the bordered determinant
    /// (module doc).
    pub fn tangent(&self, js: &DMatrix<f64>, t_prev: &DVector<f64>) -> Option<(DVector<f64>, f64)> {
        let m = self.m();
        let mut a = bordered(js, t_prev);
        let mut e = DVector::zeros(m + 1);
        e[m] = 1.0;
        if !self.p.beat() {
            return None;
        }
        let lu = a.clone().lu();
        let t = lu.solve(&e)?;
        let nt = t.norm();
        if !(nt.is_finite() && nt > 0.0) {
            return None;
        }
        let t = t / nt;
        let det = match self.bp_test {
            BpTest::Root => {
                let (sign, logs) = lu_sign_log(&lu);
                sign * ((logs + nt.ln()) / (m + 1) as f64).exp()
            }
            BpTest::Determinant => {
                a.row_mut(m).copy_from(&t.transpose());
                a.lu().determinant()
            }
        };
        Some((t, det))
    }
    /// The corrector from `ŷ_k + h t_k` (module doc).
    pub fn correct(&self, yk: &DVector<f64>, tk: &DVector<f64>, h: f64, st: &ArcSettings) -> Option<Corrected> {
        let plain = if st.chord { self.correct_chord(yk, tk, h, st) } else { self.correct_newton(yk, tk, h, st) };
        if plain.is_some() || !st.damped || self.p.cancelled() {
            return plain;
        }
        self.correct_damped(yk, tk, h, st)
    }
    /// The damped fallback ([`ArcSettings::damped`], module doc): Newton on
    /// `G(ŷ) = (F, t_k·(ŷ − ŷ_k) − h) = 0` with the step `ŷ ← ŷ + s δ`, s the largest `2^−j`
    /// (j < 30) with `‖G(ŷ + s δ)‖² ≤ (1 − 2·10⁻⁴ s) ‖G(ŷ)‖²` (Armijo; δ is a descent direction
    /// of ½‖G‖² wherever G is differentiable: ∇(½‖G‖²)·δ = −‖G‖²; Nocedal & Wright 2006,
    /// Algorithm 3.1, on the semismooth Newton step of Qi & Sun 1993), converged as the others
    /// when the full step is below tol; at most `4 max_newton` iterations.
    fn correct_damped(&self, yk: &DVector<f64>, tk: &DVector<f64>, h: f64, st: &ArcSettings) -> Option<Corrected> {
        let mut y = yk + tk * h;
        let merit = |y: &DVector<f64>| -> Option<f64> {
            let (f, _) = self.p.eval(&self.unscale(y), false)?;
            if !f.iter().all(|v| v.is_finite()) {
                return None;
            }
            let g = tk.dot(&(y - yk)) - h;
            Some(f.norm_squared() + g * g)
        };
        for it in 1..=4 * st.max_newton {
            let (f, js) = self.eval(&y)?;
            if !self.p.beat() {
                return None;
            }
            let rhs = arc_rhs(&f, tk, &y, yk, h);
            let d = bordered(&js, tk).lu().solve(&rhs)?;
            let dn = d.amax();
            if !dn.is_finite() {
                return None;
            }
            if self.converged(dn, &y, st.tol) {
                y += &d;
                let (f1, js1) = self.eval(&y)?;
                return Some(Corrected { yh: y, js: js1, iterations: it, residual: f1.amax(), fixed: None });
            }
            let g0 = rhs.norm_squared();
            let mut s = 1.0;
            let mut accepted = false;
            for _ in 0..30 {
                let yt = &y + &d * s;
                if merit(&yt)? <= (1.0 - 2e-4 * s) * g0 {
                    y = yt;
                    accepted = true;
                    break;
                }
                s *= 0.5;
            }
            if !accepted {
                return None;
            }
        }
        None
    }
    fn correct_newton(&self, yk: &DVector<f64>, tk: &DVector<f64>, h: f64, st: &ArcSettings) -> Option<Corrected> {
        let mut y = yk + tk * h;
        for it in 1..=st.max_newton {
            let (f, js) = self.eval(&y)?;
            if !self.p.beat() {
                return None;
            }
            let dy = bordered(&js, tk).lu().solve(&arc_rhs(&f, tk, &y, yk, h))?;
            y += &dy;
            if self.converged(dy.amax(), &y, st.tol) {
                // the Jacobian at the converged point (its tangent)
                let (f1, js1) = self.eval(&y)?;
                return Some(Corrected { yh: y, js: js1, iterations: it, residual: f1.amax(), fixed: None });
            }
        }
        None
    }
    fn correct_chord(&self, yk: &DVector<f64>, tk: &DVector<f64>, h: f64, st: &ArcSettings) -> Option<Corrected> {
        let mut y = yk + tk * h;
        let mut prev = f64::INFINITY;
        let mut lu = None;
        if let Some((yc, jc)) = self.chord_j.borrow().as_ref() {
            if yc == yk && self.p.beat() {
                lu = Some(bordered(jc, tk).lu());
            }
        }
        let mut rebuilds = 0;
        for it in 1..=st.max_newton {
            let f = if lu.is_some() {
                let (f, _) = self.p.eval(&self.unscale(&y), false)?;
                if !f.iter().all(|v| v.is_finite()) {
                    return None;
                }
                f
            } else {
                let (f, js) = self.eval(&y)?;
                if !self.p.beat() {
                    return None;
                }
                lu = Some(bordered(&js, tk).lu());
                rebuilds += 1;
                f
            };
            let d = lu.as_ref()?.solve(&arc_rhs(&f, tk, &y, yk, h))?;
            let dn = d.amax();
            if !dn.is_finite() || (it > 2 && dn > 0.5 * prev && rebuilds > 1) {
                return None;
            }
            y += &d;
            if self.converged(dn, &y, st.tol) {
                // the Jacobian at the converged point, and one Newton update with it
                let (f1, js) = self.eval(&y)?;
                if let Some(d1) = bordered(&js, tk).lu().solve(&arc_rhs(&f1, tk, &y, yk, h)) {
                    if d1.amax().is_finite() && d1.amax() <= 10.0 * st.tol {
                        y += &d1;
                    }
                }
                *self.chord_j.borrow_mut() = Some((y.clone(), js.clone()));
                return Some(Corrected { yh: y, js, iterations: it, residual: f.amax(), fixed: None });
            }
            // rebuild at the next iterate when the contraction is slow
            if it > 1 && dn > 0.3 * prev {
                lu = None;
            }
            prev = dn;
        }
        None
    }
    /// Newton at fixed `y[param] = value` from ŷ0 (module doc); without the chord the
    /// Jacobian at the converged point gives its tangent.
    pub fn correct_fixed(&self, y0: &DVector<f64>, param: usize, value: f64, st: &ArcSettings) -> Option<Corrected> {
        let m = self.m();
        let mut y = y0.clone();
        let vh = if self.o[param] == 0.0 { value / self.s[param] } else { (value - self.o[param]) / self.s[param] };
        y[param] = vh;
        let mut row = DVector::zeros(m + 1);
        row[param] = 1.0;
        for it in 1..=st.max_newton {
            let (f, js) = self.eval(&y)?;
            let mut rhs = DVector::zeros(m + 1);
            rhs.rows_mut(0, m).copy_from(&(-&f));
            let d = bordered(&js, &row).lu().solve(&rhs)?;
            let dn = d.amax();
            if !dn.is_finite() {
                return None;
            }
            y += &d;
            y[param] = vh;
            if self.converged(dn, &y, st.tol) {
                let (js, residual) = if st.chord {
                    (js, f.amax())
                } else {
                    let (f1, js1) = self.eval(&y)?;
                    (js1, f1.amax())
                };
                return Some(Corrected { yh: y, js, iterations: it, residual, fixed: Some((param, value)) });
            }
        }
        None
    }
    /// Grow the shared scale of `st.adapt` to the point's size, rescaling its tangent and
    /// scaled unknowns (and the chord's key); true if the scale changed.
    pub fn adapt<O>(&mut self, pt: &mut ArcPoint<O>, st: &ArcSettings) -> bool {
        if st.adapt.is_empty() {
            return false;
        }
        let big = st.adapt.iter().map(|&i| pt.y[i] * pt.y[i]).sum::<f64>().sqrt();
        let old = self.s[st.adapt[0]];
        if !(big > old && big.is_finite()) {
            return false;
        }
        // unscaled tangent s·t is kept: t_i ← t_i s_old/s_new on the group
        for &i in &st.adapt {
            self.s[i] = big;
            pt.t[i] *= old / big;
        }
        let nt = pt.t.norm();
        pt.t /= nt;
        let yh = self.scale(&pt.y);
        if let Some((yc, _)) = self.chord_j.borrow_mut().as_mut() {
            if *yc == pt.yh {
                *yc = yh.clone();
            }
        }
        pt.yh = yh;
        true
    }
}
