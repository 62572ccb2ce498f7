//! Shooting for the periodic orbits of a forced piecewise-smooth system (the time-domain
//! reference of harmonic balance on the one-sided-spring samples).
//!
//! Find x₀ with `φ_T(x₀) = x₀`, T the forcing period, by Newton:
//! `(Φ(T) − I) δ = −(φ_T(x₀) − x₀)`, `x₀ ← x₀ + δ`, Φ the state-transition matrix of the
//! event-located RK4 integration ([`super::piecewise_rk`]; Nayfeh & Balachandran, *Applied
//! Nonlinear Dynamics*, 1995, §6.1.3; Seydel 2010, §7.3). At the solution Φ(T) is the
//! monodromy matrix: its eigenvalues are the Floquet multipliers (the saltation matrices are
//! the identity for a continuous force, [`super::piecewise_rk`]). Stopped when
//! `‖δ‖∞ ≤ tol·max(1, ‖x₀‖∞)`, at most `max_iter` iterations.

use super::piecewise_rk::{integrate, Piecewise, Trajectory};
use nalgebra::DMatrix;

/// A periodic orbit found by shooting.
#[derive(Clone, Debug)]
pub struct Shot {
    /// x(0).
    pub x0: Vec<f64>,
    /// The last period's trajectory (grid of `steps` states, Φ, switches).
    pub traj: Trajectory,
    /// Monodromy matrix (n × n).
    pub monodromy: DMatrix<f64>,
    /// Newton iterations.
    pub iterations: usize,
    /// ‖φ_T(x₀) − x₀‖∞ at the end.
    pub defect: f64,
}

/// Shooting from `x0` over the period `period` with `steps` RK4 steps (module doc); None if
/// Newton fails to converge or (Φ − I) is singular.
pub fn shoot<P: Piecewise + ?Sized>(p: &P, x0: &[f64], period: f64, steps: usize, tol: f64, max_iter: usize) -> Option<Shot> {
    let n = p.dim();
    let h = period / steps.max(1) as f64;
    let mut x = x0.to_vec();
    for it in 1..=max_iter.max(1) {
        let tr = integrate(p, 0.0, &x, h, steps.max(1), true);
        let phi = DMatrix::from_row_slice(n, n, &tr.phi);
        let r = nalgebra::DVector::from_iterator(n, tr.x.iter().zip(&x).map(|(a, b)| a - b));
        let defect = r.amax();
        let a = &phi - DMatrix::identity(n, n);
        let d = a.lu().solve(&(-&r))?;
        if !d.iter().all(|v| v.is_finite()) {
            return None;
        }
        let scale = x.iter().fold(1.0f64, |m, v| m.max(v.abs()));
        if d.amax() <= tol * scale || defect <= 1e-3 * tol * scale {
            return Some(Shot { x0: x, traj: tr, monodromy: phi, iterations: it, defect });
        }
        for (xi, di) in x.iter_mut().zip(d.iter()) {
            *xi += di;
        }
    }
    None
}

/// Cosine and sine coefficients (a_k, b_k) of harmonic k of component i of the grid of a
/// trajectory over one period (trapezoid rule on the uniform grid: exact for trigonometric
/// polynomials, O(h⁴) for a C² signal with a jump in its third derivative).
pub fn grid_harmonic(tr: &Trajectory, i: usize, k: usize) -> (f64, f64) {
    let n = tr.grid.len();
    let (mut a, mut b) = (0.0, 0.0);
    for (s, x) in tr.grid.iter().enumerate() {
        let ph = 2.0 * std::f64::consts::PI * (k * s) as f64 / n as f64;
        a += x[i] * ph.cos();
        b += x[i] * ph.sin();
    }
    let f = if k == 0 { 1.0 } else { 2.0 } / n as f64;
    (a * f, b * f)
}
