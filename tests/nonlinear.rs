#![cfg(not(target_arch = "wasm32"))]
//! Multiple-scales nonlinearity (paper §4): eq. (27) against closed forms and time
//! integration, the full-basis Γ against its one-mode limit and against time integration.

use nalgebra::DVector;
use roller_battery::modal::{generalized_eigen, modal_analysis};
use roller_battery::model::{Linear, Params, System};
use roller_battery::operators::Operators;
use roller_battery::perturbation::{full_basis_gamma, gamma_eq27, one_mode_coefficients};
use roller_battery::samples::{Chain2, OneDof};

#[test]
fn eq27_reduces_to_nayfeh_duffing() {
    for &(w, ck2, ck3) in &[(1.0, 0.3, -0.2), (0.376, -0.05, 0.8), (2.0, 1.5, 0.0)] {
        let d = OneDof::duffing(w, ck2, ck3);
        let nayfeh = (9.0 * ck3 * w * w - 10.0 * ck2 * ck2) / (24.0 * w * w * w);
        assert!((gamma_eq27(&d.coefficients(), w) - nayfeh).abs() <= 1e-14 * nayfeh.abs().max(1.0));
    }
}

/// Γ measured by time integration: (ω_meas − ω)/a² at two amplitudes, extrapolated to a → 0
/// (the next correction is O(a²) relative).
fn measured_gamma(pairs: &[(f64, f64)], omega: f64) -> f64 {
    let (a1, w1) = pairs[0];
    let (a2, w2) = pairs[1];
    let (s1, s2) = ((w1 - omega) / (a1 * a1), (w2 - omega) / (a2 * a2));
    (s1 * a2 * a2 - s2 * a1 * a1) / (a2 * a2 - a1 * a1)
}

#[test]
fn one_dof_backbone_matches_time_integration() {
    // Duffing and the full equation (23) with inertial and velocity terms.
    let cases = [
        OneDof::duffing(0.8, 0.3, -0.4),
        OneDof { omega: 0.6, c: 0.0, ci2: -0.2, cd2: -0.1, ck2: 0.25, ci3: 0.15, cd3: 0.3, ck3: -0.5, f: 0.0, big_omega: 0.0 },
    ];
    for d in cases {
        let g = gamma_eq27(&d.coefficients(), d.omega);
        let mut pairs = Vec::new();
        for &q0 in &[0.02, 0.04] {
            let r = d.free_oscillation(q0, 0.0, 200, 400);
            // backbone at the measured first-harmonic amplitude
            let pred = d.omega + g * r.amplitude * r.amplitude;
            let shift = pred - d.omega;
            assert!((r.frequency - pred).abs() < 0.06 * shift.abs(), "a = {}: measured {} vs backbone {}", r.amplitude, r.frequency, pred);
            pairs.push((r.amplitude, r.frequency));
        }
        let gm = measured_gamma(&pairs, d.omega);
        assert!((gm - g).abs() < 5e-3 * g.abs(), "extrapolated Gamma {gm} vs eq. 27 {g}");
    }
}

#[test]
fn full_basis_with_one_mode_is_eq27_for_the_battery() {
    let sys = System::new(&Params::default()).unwrap();
    let lin = Linear::new(&sys);
    let md = modal_analysis(&sys, &lin).unwrap();
    let ops = Operators::new(&sys);
    for m in 0..4 {
        let c = one_mode_coefficients(&ops, &md.shape(m));
        let g27 = gamma_eq27(&c, md.omega[m]);
        let g1 = full_basis_gamma(&ops, &md.omega, &md.shapes, m, &[m]).gamma;
        assert!((g1 - g27).abs() <= 1e-10 * g27.abs(), "mode {}: {g1} vs {g27}", m + 1);
    }
}

#[test]
fn chain_modes_match_closed_form() {
    let ch = Chain2::sample();
    let (w, psi) = generalized_eigen(&ch.mass(), &ch.stiffness()).unwrap();
    let cf = ch.omega_closed_form();
    for s in 0..2 {
        assert!((w[s] - cf[s]).abs() < 1e-12);
    }
    let mm = psi.transpose() * ch.mass() * &psi;
    assert!((mm - nalgebra::DMatrix::<f64>::identity(2, 2)).amax() < 1e-12);
}

#[test]
fn full_basis_gamma_matches_time_integration_of_a_two_dof_chain() {
    let ch = Chain2::sample();
    let (w, psi) = generalized_eigen(&ch.mass(), &ch.stiffness()).unwrap();
    for mode in 0..2 {
        let fb = full_basis_gamma(&ch, &w, &psi, mode, &[0, 1]);
        let om = full_basis_gamma(&ch, &w, &psi, mode, &[mode]);
        let p = psi.column(mode).into_owned();
        let mut pairs = Vec::new();
        for &a in &[0.02, 0.04] {
            // Start on the asymptotic nonlinear mode: x(0) = aψ + a²/2 X21 + a²/4 X22, ẋ(0) = 0.
            let x0: DVector<f64> = &p * a + &fb.x21 * (a * a / 2.0) + &fb.x22 * (a * a / 4.0);
            let t = 2.0 * std::f64::consts::PI / w[mode];
            let dt = t / 400.0;
            let steps = 300 * 400;
            let rec = ch.free_oscillation([x0[0], x0[1]], [0.0, 0.0], dt, steps, 0);
            pairs.push((a, rec.frequency));
        }
        let gm = measured_gamma(&pairs, w[mode]);
        println!("mode {}: measured {gm:.6e}, full basis {:.6e}, one-mode {:.6e}", mode + 1, fb.gamma, om.gamma);
        assert!((gm - fb.gamma).abs() < 5e-3 * fb.gamma.abs(), "mode {}: measured Gamma {gm} vs full basis {}", mode + 1, fb.gamma);
        // For mode 1 the one-mode projection misses mode 2's second-order contribution
        // (ω2² − 4ω1² is small), so the check discriminates between the two bases.
        assert!(mode == 1 || (gm - om.gamma).abs() > 2e-2 * fb.gamma.abs(), "mode {}: one-mode {} should differ from measured {gm}", mode + 1, om.gamma);
    }
}

/// Independent check of the full-basis Γ1 on the exact (untruncated) model (see
/// `roller_battery::perturbation::check` and `examples/gamma_check.rs` for the report).
#[test]
fn full_basis_gamma1_matches_free_oscillation_of_the_exact_model() {
    use roller_battery::perturbation::check::BackboneCheck;
    let mut p = Params::default();
    p.damping = roller_battery::model::Damping::zero();
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    let md = modal_analysis(&sys, &lin).unwrap();
    let ops = Operators::new(&sys);
    let all: Vec<usize> = (0..sys.n).collect();
    let fb = full_basis_gamma(&ops, &md.omega, &md.shapes, 0, &all);
    let g1 = gamma_eq27(&one_mode_coefficients(&ops, &md.shape(0)), md.omega[0]);
    let psi = md.shape(0);
    let check = BackboneCheck { sys: &sys, lin: &lin, psi: &psi, omega: md.omega[0], fb: &fb };
    let (measured, _, _) = check.measured_gamma(0.005, 60, 400).unwrap();
    println!("Gamma1: measured {measured:.4e}, full basis {:.4e}, one-mode {g1:.4e}", fb.gamma);
    assert!((measured - fb.gamma).abs() < 0.03 * fb.gamma.abs(), "measured {measured} vs full basis {}", fb.gamma);
    // …and the one-mode projection is far from it: the second-order contribution of mode 3
    // through the near 2:1 resonance ω3 ≈ 2ω1 (small divisor) is what it leaves out, so the
    // check discriminates between the two bases.
    assert!((measured - g1).abs() > 5.0 * (measured - fb.gamma).abs(), "one-mode {g1} vs measured {measured}");
}
