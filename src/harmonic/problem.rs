//! Harmonic balance as a continuation problem: the AFT residual `R(Q; Ω, λ) = 0`
//! ([`super::residual`]) with Ω or λ free (`y = (Q, Ω)` or `(Q, λ)`), and Newton at fixed
//! parameters (the starting point of a branch).
//!
//! Newton at fixed (Ω, λ): `Q ← Q − (∂R/∂Q)⁻¹ R`, stopped when `‖δQ‖∞ ≤ tol·max(‖Q‖∞, q_ref)`,
//! at most `max_iter` iterations; from the rest state it gives the linear response in one
//! step and converges quadratically after (the Jacobian is exact); a correction that stops
//! contracting within 1e3·tol of the solution is the round-off floor (near a lightly damped
//! resonance the Jacobian's condition number is ~1/ζ) and ends it too.

use crate::continuation::arclength::ArcProblem;
use super::model::HbModel;
use super::residual::{Hb, HbEval, Want};
use nalgebra::{DMatrix, DVector};

/// The free parameter of a branch.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Free {
    /// Ω free at fixed λ.
    Omega { lambda: f64 },
    /// λ free at fixed Ω.
    Lambda { big_omega: f64 },
}

/// A branch of periodic solutions `R(Q; p) = 0` with the free parameter p last in y.
pub struct HbArc<'a, 'm, M: HbModel + ?Sized> {
    /// The harmonic balance.
    pub hb: &'a Hb<'m, M>,
    /// Which parameter is free.
    pub free: Free,
    /// The last evaluation with the Jacobian and its y (the corrector's last iterate, within
    /// its tolerance of the converged point): reused for the per-point tests.
    pub last: std::cell::RefCell<Option<(DVector<f64>, HbEval)>>,
}

impl<'a, 'm, M: HbModel + ?Sized> HbArc<'a, 'm, M> {
    /// The problem on `hb` with `free`.
    pub fn new(hb: &'a Hb<'m, M>, free: Free) -> Self {
        HbArc { hb, free, last: std::cell::RefCell::new(None) }
    }

    /// (Ω, λ) of y.
    pub fn params(&self, y: &DVector<f64>) -> (f64, f64) {
        let p = y[y.len() - 1];
        match self.free {
            Free::Omega { lambda } => (p, lambda),
            Free::Lambda { big_omega } => (big_omega, p),
        }
    }

    /// `f` of the evaluation with the Jacobian at y: the cached one if its y is within `rel`
    /// (scaled by `scale`) of y, else a new one (None if it fails).
    pub fn with_eval_at<R>(&self, y: &DVector<f64>, scale: &DVector<f64>, rel: f64, f: impl FnOnce(Option<&HbEval>) -> R) -> R {
        if let Some((yc, e)) = self.last.borrow().as_ref() {
            if (y - yc).component_div(scale).amax() <= rel {
                return f(Some(e));
            }
        }
        let (w, l) = self.params(y);
        let m = self.hb.dim();
        let e = self.hb.eval(&y.as_slice()[..m], w, l, Want { jac: true, ..Default::default() }).ok();
        f(e.as_ref())
    }
}

impl<M: HbModel + ?Sized> ArcProblem for HbArc<'_, '_, M> {
    fn dim(&self) -> usize {
        self.hb.dim()
    }

    fn cancelled(&self) -> bool {
        crate::heartbeat::cancelled()
    }

    fn beat(&self) -> bool {
        crate::heartbeat::beat()
    }

    fn eval(&self, y: &DVector<f64>, jac: bool) -> Option<(DVector<f64>, Option<DMatrix<f64>>)> {
        let m = self.hb.dim();
        let (w, l) = self.params(y);
        // a cancelled computation fails every evaluation (crate::heartbeat)
        if !(w > 0.0 && w.is_finite() && l.is_finite()) || !crate::heartbeat::beat() {
            return None;
        }
        let z = &y.as_slice()[..m];
        let want = Want { jac, d_omega: jac && matches!(self.free, Free::Omega { .. }), d_lambda: jac && matches!(self.free, Free::Lambda { .. }) };
        let e = self.hb.eval(z, w, l, want).ok()?;
        // and one after it: an evaluation with the Jacobian is one of the longest pieces
        if jac && !crate::heartbeat::beat() {
            return None;
        }
        if !jac {
            return Some((e.r, None));
        }
        let jz = e.jac.clone()?;
        let dp = match self.free {
            Free::Omega { .. } => e.d_omega.clone()?,
            Free::Lambda { .. } => e.d_lambda.clone()?,
        };
        let mut j = DMatrix::zeros(m, m + 1);
        j.view_mut((0, 0), (m, m)).copy_from(&jz);
        j.set_column(m, &dp);
        let r = e.r.clone();
        *self.last.borrow_mut() = Some((y.clone(), e));
        Some((r, Some(j)))
    }
}

/// Outcome of Newton at fixed parameters.
#[derive(Clone, Debug)]
pub struct Solved {
    /// Coefficients Q.
    pub z: Vec<f64>,
    /// Newton iterations.
    pub iterations: usize,
    /// ‖R‖∞ at the solution.
    pub residual: f64,
}

/// Newton at fixed (Ω, λ) from `z0` (module doc); None if it does not converge.
pub fn solve_fixed<M: HbModel + ?Sized>(hb: &Hb<M>, z0: &[f64], big_omega: f64, lambda: f64, tol: f64, q_ref: f64, max_iter: usize) -> Option<Solved> {
    let mut z = DVector::from_column_slice(z0);
    let mut prev = f64::INFINITY;
    for it in 1..=max_iter {
        if !crate::heartbeat::beat() {
            return None;
        }
        let e = hb.eval(z.as_slice(), big_omega, lambda, Want { jac: true, ..Default::default() }).ok()?;
        if !crate::heartbeat::beat() {
            return None;
        }
        let d = e.jac?.lu().solve(&e.r)?;
        let dn = d.amax();
        if !dn.is_finite() {
            return None;
        }
        z -= &d;
        let scale = z.amax().max(q_ref);
        // converged, or stagnating at the round-off floor (≤ 1e3 tol, no longer contracting)
        let floor = it >= 2 && dn > 0.5 * prev && dn <= 1e3 * tol * scale;
        if dn <= tol * scale || floor {
            let r = hb.eval(z.as_slice(), big_omega, lambda, Want::default()).ok()?.r.amax();
            return Some(Solved { z: z.iter().copied().collect(), iterations: it, residual: r });
        }
        if it > 3 && dn > 0.9 * prev {
            return None;
        }
        prev = dn;
    }
    None
}
