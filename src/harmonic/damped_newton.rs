//! Newton with a backtracking line search at fixed (Ω, λ), for harmonic balances with stiff
//! one-sided contacts.
//!
//! With a clipped penalty contact the AFT residual R(Q) is piecewise smooth and its Jacobian
//! jumps by ≈ K_i/N each time a sample crosses a kink; when K_i is much stiffer than the
//! structure (the battery's quasi-rigid contact springs) the full Newton step
//! `ΔQ = −J⁻¹R` near grazing overshoots and cycles ([`super::problem::solve_fixed`] then gives
//! up). Here the step is `Q ← Q + t ΔQ` with the largest `t = 2^−j` (j ≤ 30) for which the merit
//! `f = ½‖R‖²` satisfies Armijo's condition `f(Q + tΔQ) ≤ (1 − 2·10⁻⁴ t) f(Q)` (ΔQ is a
//! descent direction of f wherever R is differentiable: ∇f·ΔQ = −‖R‖²); Nocedal & Wright,
//! Numerical Optimization (2006), Algorithm 3.1 with backtracking, on the semismooth Newton
//! step of Qi & Sun (1993). Converged when the full step is ≤ tol·max(‖Q‖∞, q_ref) and
//! ‖R‖∞ ≤ r_tol; at most `max_iter` iterations.

use super::model::HbModel;
use super::problem::Solved;
use super::residual::{Hb, Want};
use nalgebra::DVector;

/// Damped Newton (module doc) from `z0`; None if it fails (singular Jacobian, no descent, or
/// not converged within `max_iter`).
#[allow(clippy::too_many_arguments)]
pub fn solve_damped<M: HbModel + ?Sized>(hb: &Hb<M>, z0: &[f64], big_omega: f64, lambda: f64, tol: f64, r_tol: f64, q_ref: f64, max_iter: usize) -> Option<Solved> {
    let mut z = DVector::from_column_slice(z0);
    let merit = |z: &DVector<f64>| -> Option<(f64, f64)> {
        let r = hb.eval(z.as_slice(), big_omega, lambda, Want::default()).ok()?.r;
        Some((0.5 * r.norm_squared(), r.amax()))
    };
    for it in 1..=max_iter.max(1) {
        if !crate::heartbeat::beat() {
            return None;
        }
        let e = hb.eval(z.as_slice(), big_omega, lambda, Want { jac: true, ..Default::default() }).ok()?;
        let f0 = 0.5 * e.r.norm_squared();
        let r0 = e.r.amax();
        let d = e.jac?.lu().solve(&e.r)?;
        let dn = d.amax();
        if !dn.is_finite() {
            return None;
        }
        let scale = z.amax().max(q_ref);
        if dn <= tol * scale && r0 <= r_tol {
            return Some(Solved { z: z.iter().copied().collect(), iterations: it - 1, residual: r0 });
        }
        let mut t = 1.0;
        let mut accepted = None;
        for _ in 0..30 {
            let zt = &z - &d * t;
            let (ft, rt) = merit(&zt)?;
            if ft <= (1.0 - 2e-4 * t) * f0 || rt <= r_tol {
                accepted = Some(zt);
                break;
            }
            t *= 0.5;
        }
        z = accepted?;
    }
    None
}
