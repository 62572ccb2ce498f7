//! What a periodic solution of the roller battery means physically: the full state over a
//! period, the modal amplitudes, the harmonic content, the peak e2 displacements of the
//! paper's output points (Fig. 6), and the convergence indicator of the truncation.
//!
//! - Full state: `x = (q, y)` with the subsystem's coefficients `Y_k = λ Z_k⁻¹G − Z_k⁻¹P N_k`
//!   ([`super::residual::Hb::y_coefficients`]).
//! - Modal coordinate of mode m: `η_m(t) = ψ_mᵀ M0 x(t)` (exact projection, ΨᵀM0Ψ = I); its
//!   amplitude at the harmonic k of ω_b is `√(a_k² + b_k²)` of its coefficients — at the
//!   excitation Ω (k = ν) this is the time sweep's first-harmonic amplitude
//!   ([`crate::integrator::sweep`]) and the paper's a_m.
//! - Peak |u·e2| of P8, A2, B1, C over the period (nondimensional; exact positions
//!   [`crate::model::System::positions`] at `samples` instants, the largest refined by a parabola
//!   through it and its neighbours), as the sweep measures them.
//! - Top-harmonic share: `√(Σ_{k > H−2} |Q_k|²) / √(Σ_{k ≥ 1} |Q_k|²)` over the seven angles —
//!   the energy the truncation leaves at its edge (small when H suffices).
//! - Contact deflections Δ_i of the rollers over the period, for the roller forces
//!   ([`crate::loads::contact`]).

use super::model::HbModel;
use super::residual::{Hb, SingularSubsystem, Want};
use crate::model::System;
use nalgebra::DVector;

/// Physical outputs of one periodic solution.
#[derive(Clone, Debug)]
pub struct SolutionOutputs {
    /// Per requested mode: amplitude of η_m at each harmonic k = 0..=H_b of ω_b.
    pub modal_harmonics: Vec<Vec<f64>>,
    /// Peak |u·e2| of P8, A2, B1, C.
    pub peaks: [f64; 4],
    /// Largest |angle| over the period (rad).
    pub max_angle: f64,
    /// Top-harmonic share of the angles.
    pub top_share: f64,
    /// Range of the contact deflections Δ_i over the period (parabola-refined extremes of the
    /// same samples; the roller forces follow by [`crate::loads::ContactLaw`]).
    pub contact: crate::loads::DeflectionRange,
}

/// Coefficients of the full state (slots × n, DOF order of the system, [`HbModel::full_state`]
/// per slot) of a solution.
pub fn full_coefficients<M: HbModel + ?Sized>(hb: &Hb<M>, z: &[f64], big_omega: f64, lambda: f64) -> Result<Vec<f64>, SingularSubsystem> {
    let e = hb.eval(z, big_omega, lambda, Want::default())?;
    let y = hb.y_coefficients(&e, lambda);
    let nq = hb.model.nq();
    let ny = hb.model.linear().ny();
    let nh = hb.basis.nh();
    let n = nq + ny;
    let mut x = vec![0.0; nh * n];
    // per slot the model's own DOF order ([`HbModel::full_state`]; q then y by default)
    for s in 0..nh {
        x[s * n..(s + 1) * n].copy_from_slice(&hb.model.full_state(&z[s * nq..(s + 1) * nq], &y[s * ny..(s + 1) * ny]));
    }
    Ok(x)
}

/// The state and its rate at t = 0, `(x(0), ẋ(0))`, from full coefficients of base frequency
/// ω_b (the start of an integration on the orbit).
pub fn initial_state(h: usize, x: &[f64], n: usize, omega_b: f64) -> (Vec<f64>, Vec<f64>) {
    let mut x0 = vec![0.0; n];
    let mut v0 = vec![0.0; n];
    super::basis::eval_coefficients(h, x, n, 0.0, 0, &mut x0);
    super::basis::eval_coefficients(h, x, n, 0.0, 1, &mut v0);
    v0.iter_mut().for_each(|v| *v *= omega_b);
    (x0, v0)
}

/// The state x(τ) at phase τ of the base period from full coefficients.
pub fn state_at(h: usize, x: &[f64], n: usize, tau: f64) -> Vec<f64> {
    let mut out = vec![0.0; n];
    super::basis::eval_coefficients(h, x, n, tau, 0, &mut out);
    out
}

/// States at `count` instants evenly spaced over one base period (the first at t = 0).
pub fn frames(h: usize, x: &[f64], n: usize, count: usize) -> Vec<Vec<f64>> {
    (0..count).map(|j| state_at(h, x, n, 2.0 * std::f64::consts::PI * j as f64 / count as f64)).collect()
}

/// Outputs of a solution with full coefficients `x` (module doc); `mpsi[m] = M0 ψ_m`.
pub fn solution_outputs(sys: &System, h: usize, x: &[f64], mpsi: &[DVector<f64>], samples: usize) -> SolutionOutputs {
    let n = sys.n;
    let modal_harmonics = mpsi
        .iter()
        .map(|mp| {
            (0..=h)
                .map(|k| {
                    let proj = |s: usize| (0..n).map(|i| mp[i] * x[s * n + i]).sum::<f64>();
                    if k == 0 {
                        proj(0).abs()
                    } else {
                        proj(2 * k - 1).hypot(proj(2 * k))
                    }
                })
                .collect()
        })
        .collect();
    const IDX: [usize; 4] = [7, 9, 12, 14];
    let refp = sys.reference_positions();
    let k = samples.max(8);
    let mut u = [vec![0.0; k], vec![0.0; k], vec![0.0; k], vec![0.0; k]];
    let mut max_angle: f64 = 0.0;
    let mut delta = [vec![0.0; k], vec![0.0; k], vec![0.0; k], vec![0.0; k], vec![0.0; k], vec![0.0; k], vec![0.0; k], vec![0.0; k]];
    for s in 0..k {
        let st = state_at(h, x, n, 2.0 * std::f64::consts::PI * s as f64 / k as f64);
        for (i, d) in sys.contact_deflections(&st).iter().enumerate() {
            delta[i][s] = *d;
        }
        for a in &st[..7] {
            max_angle = max_angle.max(a.abs());
        }
        let r = sys.positions(&st);
        for (j, &pi) in IDX.iter().enumerate() {
            u[j][s] = (r[pi][1] - refp[pi][1]).abs();
        }
    }
    let peaks = u.each_ref().map(|u| crate::loads::periodic_abs_peak(u));
    // top-harmonic share over the angles
    let energy = |k: usize| (0..7).map(|i| x[(2 * k - 1) * n + i].powi(2) + x[2 * k * n + i].powi(2)).sum::<f64>();
    let total: f64 = (1..=h).map(energy).sum();
    let top: f64 = (h.saturating_sub(1).max(1)..=h).map(energy).sum();
    let top_share = if total > 0.0 { (top / total).sqrt() } else { 0.0 };
    let mut contact = crate::loads::DeflectionRange::default();
    for i in 0..8 {
        (contact.min[i], contact.max[i]) = crate::loads::periodic_extremes(&delta[i]);
    }
    SolutionOutputs { modal_harmonics, peaks, max_angle, top_share, contact }
}
