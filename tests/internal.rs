//! 2:1 internal resonance (paper §5.2): interaction coefficients, Cartesian modulation
//! equations, continuation, stability, saturation, and the time-integration check on a sample.
#![cfg(not(target_arch = "wasm32"))]

use nalgebra::{DVector, Vector4};
use roller_battery::api::{internal_resonance, internal_resonance_presets, InternalOptions, ExcitedMode};
use roller_battery::continuation::SpecialKind;
use roller_battery::model::{Linear, Params, System};
use roller_battery::modal::modal_analysis;
use roller_battery::operators::Operators;
use roller_battery::perturbation::two_to_one::{interaction_coefficients, Excited, PairData, TwoToOne};
use roller_battery::samples::TwoToOneSample;

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

#[test]
fn sample_coefficients_match_hand_derivation() {
    let s = TwoToOneSample::sample(0.01);
    let (w, shapes) = s.modes();
    let c = interaction_coefficients(&s, &w, &shapes, 0, 1);
    let (lm, ln) = (2.0 * s.c + 2.0 * s.beta * s.w1 * s.w1, s.c + s.beta * s.w1 * s.w1);
    assert!(rel(c.lambda_m, lm) < 1e-12, "{} vs {lm}", c.lambda_m);
    assert!(rel(c.lambda_n, ln) < 1e-12, "{} vs {ln}", c.lambda_n);
}

#[test]
fn model_coefficients_have_the_lagrangian_structure() {
    // A cubic potential c q_m² q_n gives Λ_m^stiff = 2 Λ_n^stiff; a Lagrangian system at exact
    // tuning conserves ω_m² a_m² + ω_n² a_n², i.e. ω_m Λ_m = ω_n Λ_n (Λ_m = 2Λ_n).
    let p = Params::default();
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    let modal = modal_analysis(&sys, &lin).unwrap();
    let ops = Operators::new(&sys);
    let c = interaction_coefficients(&ops, &modal.omega, &modal.shapes, 0, 2);
    assert!(c.lambda_m != 0.0 && c.lambda_n != 0.0);
    assert!(rel(c.lambda_m_stiffness, 2.0 * c.lambda_n_stiffness) < 1e-8, "{c:?}");
    assert!(rel(c.lambda_m, 2.0 * c.lambda_n) < 1e-8, "{c:?}");
    // Not a trivial identity: the kinetic parts differ term by term.
    assert!(rel(c.lambda_m_velocity, 2.0 * c.lambda_n_velocity) > 1e-2);
    // Mode 1 (skew) with mode 2 (symmetric): no interaction by symmetry... and with itself
    // mode 1 has no quadratic self-coupling into mode 3 other than through ψ3ᵀg2(ψ1,ψ1).
}

fn pair_sample(sigma2: f64) -> (TwoToOneSample, PairData) {
    let s = TwoToOneSample::sample(sigma2);
    let (w, shapes) = s.modes();
    let coeffs = interaction_coefficients(&s, &w, &shapes, 0, 1);
    let [c1, c2] = s.damping();
    (s, PairData { omega_m: s.w1, omega_n: s.w2, sigma2, coeffs, damping_m: c1, damping_n: c2, force_m: 0.0, force_n: 1.0 })
}

#[test]
fn jacobian_and_parameter_derivatives_match_finite_differences() {
    let (_, pair) = pair_sample(0.02);
    for excited in [Excited::M, Excited::N] {
        let mut pr = pair;
        pr.force_m = 0.7;
        let t = TwoToOne { pair: pr, excited, lambda: 0.003, sigma1: 0.004, xi: 1.3 };
        let u = Vector4::new(0.011, -0.007, 0.004, 0.009);
        let j = t.jacobian(&u);
        let h = 1e-7;
        for k in 0..4 {
            let mut up = u;
            let mut um = u;
            up[k] += h;
            um[k] -= h;
            let fd = (t.rhs(&up) - t.rhs(&um)) / (2.0 * h);
            for i in 0..4 {
                assert!((fd[i] - j[(i, k)]).abs() < 1e-9, "{excited:?} J[{i},{k}] {} vs {}", j[(i, k)], fd[i]);
            }
        }
        let tp = TwoToOne { sigma1: t.sigma1 + h, ..t };
        let tm = TwoToOne { sigma1: t.sigma1 - h, ..t };
        let fd = (tp.rhs(&u) - tm.rhs(&u)) / (2.0 * h);
        assert!((fd - t.d_sigma1(&u)).amax() < 1e-9);
        let lp = TwoToOne { lambda: t.lambda * (1.0 + h), ..t };
        let lm = TwoToOne { lambda: t.lambda * (1.0 - h), ..t };
        let fd = (lp.rhs(&u) - lm.rhs(&u)) / (2.0 * h);
        assert!((fd - t.d_log_lambda()).amax() < 1e-9);
    }
}

#[test]
fn undamped_unforced_modulation_conserves_energy_at_exact_tuning() {
    // With ν = 0, C = 0, f = 0: d/dt(ω_m² a_m² + ω_n² a_n²) = 0 (from ω_mΛ_m = ω_nΛ_n).
    let (_, pair) = pair_sample(0.0);
    let t = TwoToOne { pair, excited: Excited::N, lambda: 0.0, sigma1: 0.0, xi: 0.0 };
    let u = Vector4::new(0.013, 0.004, -0.006, 0.011);
    let r = t.rhs(&u);
    let de = 2.0 * pair.omega_m.powi(2) * (u[0] * r[0] + u[1] * r[1]) + 2.0 * pair.omega_n.powi(2) * (u[2] * r[2] + u[3] * r[3]);
    let scale = pair.omega_m.powi(2) * (u[0] * r[0]).abs() + pair.omega_n.powi(2) * (u[2] * r[2]).abs();
    assert!(de.abs() < 1e-12 * scale.max(1e-300), "dE/dt = {de}");
}

/// RK4 integration of the Cartesian modulation equations.
fn integrate(t: &TwoToOne, u0: Vector4<f64>, dt: f64, steps: usize) -> Vector4<f64> {
    let mut u = u0;
    for _ in 0..steps {
        let k1 = t.rhs(&u);
        let k2 = t.rhs(&(u + k1 * (0.5 * dt)));
        let k3 = t.rhs(&(u + k2 * (0.5 * dt)));
        let k4 = t.rhs(&(u + k3 * dt));
        u += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (dt / 6.0);
    }
    u
}

fn model_pair(sigma2: f64) -> PairData {
    let p = Params::default();
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    let modal = modal_analysis(&sys, &lin).unwrap();
    PairData::new(&Operators::new(&sys), &modal.omega, &modal.shapes, &lin.c, &lin.f0, 0, 2, sigma2)
}

#[test]
fn every_preset_point_satisfies_its_equations_and_the_special_points_are_refined() {
    let p = Params::default();
    for pr in internal_resonance_presets() {
        let r = internal_resonance(&p, &pr.options).unwrap_or_else(|e| panic!("{}: {e}", pr.id));
        assert!(!r.branches.is_empty());
        for b in &r.branches {
            assert!(b.max_residual <= 1e-10, "{} branch {}: residual {}", pr.id, b.index, b.max_residual);
            assert!(b.param.len() >= 10, "{} branch {} has {} points", pr.id, b.index, b.param.len());
            assert!(b.am.iter().chain(&b.an).all(|v| v.is_finite()));
        }
        for s in &r.special_points {
            assert!(s.residual <= 1e-10, "{} {}: residual {}", pr.id, s.label, s.residual);
        }
    }
}

#[test]
fn continued_points_equal_the_vector_field_zeros_and_stability_agrees_with_integration() {
    // Frequency response for Ω ≈ ω3 at λ = 0.21, σ2 = −0.018 (Fig. 12b): integrate the
    // modulation equations from a perturbed stable point (must return) and a perturbed unstable
    // one (must leave).
    let o = internal_resonance_presets().into_iter().find(|p| p.id == "fig12b").unwrap().options;
    let p = Params::default();
    let r = internal_resonance(&p, &o).unwrap();
    let pair = model_pair(r.sigma2);
    let mut checked = [0usize; 2];
    for b in &r.branches {
        for i in (3..b.param.len() - 3).step_by(7) {
            let t = TwoToOne { pair, excited: Excited::N, lambda: 0.21, sigma1: b.param[i], xi: 1.0 };
            let u = Vector4::from_column_slice(&b.state[i]);
            assert!(t.rhs(&u).amax() <= 1e-10 * t.term_scale(&u));
            // Skip points whose largest real part is too close to 0 to decide in a finite run.
            let mu = b.max_real_eigenvalue[i];
            if mu.abs() < 2e-4 {
                continue;
            }
            let scale = u.amax();
            let mut du = Vector4::new(0.3, -0.5, 0.2, 0.4) * (1e-4 * scale);
            if b.kind == roller_battery::continuation::internal::BranchKind::SingleMode {
                du[0] = 1e-4 * scale; // perturb mode m too
            }
            let tend = 10.0 / mu.abs();
            let dt = 0.5f64.min(0.2 / b.param[i].abs().max(1e-3));
            let steps = (tend / dt) as usize;
            let end = integrate(&t, u + du, dt, steps);
            let d0 = du.norm();
            let d1 = (end - u).norm();
            if b.stable[i] {
                assert!(d1 < 0.05 * d0, "branch {} point {i}: stable but distance {d0:.2e} -> {d1:.2e}", b.index);
                checked[0] += 1;
            } else {
                assert!(d1 > 20.0 * d0, "branch {} point {i}: unstable but distance {d0:.2e} -> {d1:.2e}", b.index);
                checked[1] += 1;
            }
        }
    }
    assert!(checked[0] >= 5 && checked[1] >= 5, "checked stable/unstable: {checked:?}");
}

/// λ* of the case study at (σ2, σ1) (closed form; the loads of these tests are set relative to
/// it, so that they test the structure of the curves, not the size of the model's coefficients).
fn lambda_star(sigma2: f64, sigma1: f64) -> f64 {
    let o = InternalOptions { excited: ExcitedMode::N, sigma2: Some(sigma2), sigma1: Some(sigma1), lambda: None, lambda_range: [1e-6, 1e-5], ..InternalOptions::default() };
    internal_resonance(&Params::default(), &o).unwrap().saturation.unwrap().lambda_star
}

#[test]
fn saturation_and_threshold_match_the_closed_form() {
    for (sigma2, sigma1) in [(0.0, 0.0), (-0.018, 0.0), (-0.018, 0.01)] {
        let ls = lambda_star(sigma2, sigma1);
        let lmax = 400.0 * ls;
        let o = InternalOptions { excited: ExcitedMode::N, sigma2: Some(sigma2), sigma1: Some(sigma1), lambda: None, lambda_range: [ls / 25.0, lmax], ..InternalOptions::default() };
        let r = internal_resonance(&Params::default(), &o).unwrap();
        let sat = r.saturation.clone().unwrap();
        // λ*: the branch point on the single-mode branch.
        let bp: Vec<_> = r.special_points.iter().filter(|s| s.kind == SpecialKind::BP && s.branch == 0).collect();
        assert_eq!(bp.len(), 1, "σ2 {sigma2} σ1 {sigma1}: {:?}", r.special_points);
        assert!(rel(bp[0].param, sat.lambda_star) < 1e-8, "λ* {} vs {}", bp[0].param, sat.lambda_star);
        assert_eq!(bp[0].paper_label.as_deref(), Some("λ*"));
        // a_n constant (saturated) along the two-mode branch, equal to the closed form.
        let two = r.branches.iter().find(|b| b.kind == roller_battery::continuation::internal::BranchKind::TwoMode).unwrap();
        let mut nstable = 0;
        for (i, an) in two.an.iter().enumerate() {
            assert!(rel(*an, sat.an_saturated) < 1e-8, "point {i}: a_n {an} vs {}", sat.an_saturated);
            nstable += two.stable[i] as usize;
        }
        assert!(nstable > two.an.len() / 2);
        // a_m at λ_max equals the closed-form two-mode amplitude.
        let last = two.am.len() - 1;
        assert!(rel(two.param[last], lmax) < 1e-12);
        assert!(sat.am_two_mode.iter().any(|a| rel(two.am[last], *a) < 1e-8), "a_m {} vs {:?}", two.am[last], sat.am_two_mode);
        // The single-mode branch is stable below λ* and unstable above it.
        let single = &r.branches[0];
        for i in 0..single.param.len() {
            if single.param[i] < 0.99 * sat.lambda_star {
                assert!(single.stable[i]);
            } else if single.param[i] > 1.01 * sat.lambda_star {
                assert!(!single.stable[i]);
            }
        }
    }
}

#[test]
fn sample_time_integration_reaches_the_saturated_two_mode_state() {
    // Exact 2-DOF equations, RK4: forced at Ω = ω2 + σ1 above λ*, mode 1 grows from a tiny seed
    // and the steady amplitudes agree with the closed-form two-mode solution.
    let sigma2 = 0.004;
    let (s, pair) = pair_sample(sigma2);
    let sigma1 = -0.002;
    let t = TwoToOne { pair, excited: Excited::N, lambda: 1.0, sigma1, xi: 1.0 };
    let lam_star = t.saturation().unwrap().lambda_star;
    let lambda = 3.0 * lam_star;
    let t = TwoToOne { lambda, ..t };
    let sat = t.saturation().unwrap();
    let am = *sat.am_two_mode.last().unwrap();
    let big_omega = s.w2 + sigma1;
    let (a1, a2) = s.forced_response(lambda, big_omega, [1e-4, 0.0], [0.0, 0.0], 8000, 64, 400);
    println!("λ* {lam_star:.4e}: a_n* {:.5e} vs {a2:.5e}, a_m {am:.5e} vs {a1:.5e}", sat.an_saturated);
    assert!(rel(a2, sat.an_saturated) < 0.01, "a_n {a2} vs {}", sat.an_saturated);
    assert!(rel(a1, am) < 0.01, "a_m {a1} vs {am}");
    // Below λ*: mode 1 stays at the seed level (decays), mode 2 on the single-mode response.
    let lambda = 0.5 * lam_star;
    let t = TwoToOne { lambda, ..t };
    let single = t.saturation().unwrap().an_single_mode;
    let (a1, a2) = s.forced_response(lambda, big_omega, [1e-4, 0.0], [0.0, 0.0], 8000, 64, 400);
    assert!(a1 < 1e-5, "a_m {a1}");
    assert!(rel(a2, single) < 0.02, "a_n {a2} vs {single}");
}

#[test]
fn continuation_caps_give_a_clear_error() {
    let o = InternalOptions { excited: ExcitedMode::N, sigma1: None, lambda: Some(0.21), sigma1_range: [-0.1, 0.1], max_steps: 10, ..InternalOptions::default() };
    let e = internal_resonance(&Params::default(), &o).unwrap_err();
    assert_eq!(e.field, "options.maxSteps", "{e}");
    assert!(e.message.contains("raise maxSteps"), "{e}");
}

#[test]
fn options_are_validated_with_the_field_named() {
    let p = Params::default();
    let cases: Vec<(InternalOptions, &str)> = vec![
        (InternalOptions { n: 2, ..InternalOptions::default() }, "options.n"),
        (InternalOptions { m: 3, n: 1, ..InternalOptions::default() }, "options.n"),
        (InternalOptions { m: 0, ..InternalOptions::default() }, "options.m"),
        (InternalOptions { lambda: Some(0.1), sigma1: Some(0.0), ..InternalOptions::default() }, "options.lambda"),
        (InternalOptions { lambda: None, sigma1: Some(f64::INFINITY), ..InternalOptions::default() }, "options.sigma1"),
        (InternalOptions { lambda_range: [1.0, 0.1], ..InternalOptions::default() }, "options.lambdaRange"),
        (InternalOptions { lambda_range: [0.0, 0.1], ..InternalOptions::default() }, "options.lambdaRange"),
        (InternalOptions { sigma2: Some(f64::NAN), ..InternalOptions::default() }, "options.sigma2"),
        (InternalOptions { xi: -1.0, ..InternalOptions::default() }, "options.xi"),
        (InternalOptions { xi: 0.0, ..InternalOptions::default() }, "options.xi"),
        (InternalOptions { lambda: Some(0.1), sigma1: None, sigma1_range: [0.1, 0.1], ..InternalOptions::default() }, "options.sigma1Range"),
    ];
    for (o, field) in cases {
        let e = internal_resonance(&p, &o).unwrap_err();
        assert_eq!(e.field, field, "{e}");
    }
}

#[test]
fn frequency_response_special_points_carry_the_paper_letters() {
    let p = Params::default();
    // the paper's cases at the paper's load relative to its threshold (λ/λ* of the presets for
    // the model of the previous release: 82, 3.2 and 11), on a σ1 range that holds the folds
    for (id, prime, k, range) in [("fig11b", "", 82.0, 0.05), ("fig11c", "", 3.2, 0.05), ("fig12b", "′", 11.0, 0.15)] {
        let mut o = internal_resonance_presets().into_iter().find(|q| q.id == id).unwrap().options;
        o.lambda = Some(k * lambda_star(o.sigma2.unwrap(), 0.0));
        o.sigma1_range = [-range, range];
        let r = internal_resonance(&p, &o).unwrap();
        for l in ["A", "B", "C", "D"] {
            let name = format!("{l}{prime}");
            let s = r.special_points.iter().find(|s| s.paper_label.as_deref() == Some(name.as_str()));
            let s = s.unwrap_or_else(|| panic!("{id}: no {name} in {:?}", r.special_points));
            let expect = if l == "A" || l == "C" { SpecialKind::BP } else { SpecialKind::LP };
            assert_eq!(s.kind, expect);
            // The label points at the branch point / fold on its branch.
            let b = &r.branches[s.branch];
            assert_eq!(b.param[s.index], s.param);
        }
        // A < C, D < A, B > C; the two-mode branch starts at A and ends at C.
        let get = |l: &str| r.special_points.iter().find(|s| s.paper_label.as_deref() == Some(&format!("{l}{prime}")[..])).unwrap().param;
        assert!(get("D") < get("A") && get("A") < get("C") && get("C") < get("B"));
        let two = r.branches.iter().find(|b| b.kind == roller_battery::continuation::internal::BranchKind::TwoMode).unwrap();
        assert!(rel(two.param[0], get("A")) < 1e-12 && rel(*two.param.last().unwrap(), get("C")) < 1e-12);
        assert_eq!(r.branches.len(), 2, "{id}: {} branches", r.branches.len());
    }
}

#[test]
fn excited_m_force_response_gives_the_ratio_of_fig_9b() {
    let o = internal_resonance_presets().into_iter().find(|q| q.id == "fig9").unwrap().options;
    let r = internal_resonance(&Params::default(), &o).unwrap();
    let b = &r.branches[0];
    // At small λ, a_n ∝ a_m² (z_n driven by z_m²): a_m/a_n ∝ 1/λ.
    let (i0, i1) = (0, 5);
    let ratio = b.ratio.as_ref().unwrap();
    let slope = (ratio[i1] / ratio[i0]).ln() / (b.param[i1] / b.param[i0]).ln();
    assert!((slope + 1.0).abs() < 0.01, "slope {slope}");
    for i in 0..b.param.len() {
        assert!(rel(ratio[i], b.am[i] / b.an[i]) < 1e-14);
    }
    let _ = DVector::<f64>::zeros(1);
}

#[test]
fn default_options_find_the_saturation_branch_point() {
    // Regression: with the model's own σ2 and λ up to 10 the branch point was dropped when the
    // corrector failed next to it during the refinement.
    let r = internal_resonance(&Params::default(), &InternalOptions::default()).unwrap();
    let sat = r.saturation.clone().unwrap();
    let bp: Vec<_> = r.special_points.iter().filter(|s| s.kind == SpecialKind::BP && s.branch == 0).collect();
    assert_eq!(bp.len(), 1, "{:?}", r.special_points);
    assert!(rel(bp[0].param, sat.lambda_star) < 1e-8, "λ* {} vs {}", bp[0].param, sat.lambda_star);
    assert_eq!(r.branches.len(), 2);
    let ls = sat.lambda_star;
    for o in [
        InternalOptions { lambda_range: [ls / 3.0, 3e4 * ls], ..InternalOptions::default() },
        InternalOptions { lambda_range: [ls / 30.0, 3e5 * ls], ..InternalOptions::default() },
        InternalOptions { lambda_range: [ls / 2.0, 2e3 * ls], sigma2: Some(-0.018), ..InternalOptions::default() },
    ] {
        let r = internal_resonance(&Params::default(), &o).unwrap();
        assert_eq!(r.branches.len(), 2, "{:?}", o.lambda_range);
    }
}

#[test]
fn the_threshold_is_found_over_a_grid_of_detunings() {
    let p = Params::default();
    let mut checked = 0;
    for sigma2 in [None, Some(0.0), Some(-0.018), Some(0.01)] {
        for sigma1 in [-0.02, 0.0, 0.01, 0.03] {
            let o = InternalOptions { sigma2, sigma1: Some(sigma1), lambda_range: [1e-5, 10.0], ..InternalOptions::default() };
            let r = internal_resonance(&p, &o).unwrap();
            let sat = r.saturation.clone().unwrap();
            let bp: Vec<_> = r.special_points.iter().filter(|s| s.kind == SpecialKind::BP && s.branch == 0).collect();
            if sat.lambda_star > 1e-5 && sat.lambda_star < 10.0 {
                assert_eq!(bp.len(), 1, "σ2 {sigma2:?} σ1 {sigma1}: {:?}", r.special_points);
                assert!(rel(bp[0].param, sat.lambda_star) < 1e-8, "σ2 {sigma2:?} σ1 {sigma1}: λ* {} vs {}", bp[0].param, sat.lambda_star);
                checked += 1;
            }
            for b in &r.branches {
                assert!(b.max_residual <= 1e-10);
            }
        }
    }
    assert!(checked >= 12, "{checked}");
}
