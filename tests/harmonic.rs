//! Harmonic balance of the exact roller-battery equations (src/harmonic): the AFT residual's
//! exact Jacobian and its Ω and λ derivatives against central differences, the small-load
//! solution against the exact linear response, the monodromy against Hill's method.

mod common;

use common::linear_response;
use nalgebra::DVector;
use roller_battery::harmonic::model::{BatteryLoad, BatteryModel, HbModel};
use roller_battery::harmonic::residual::{Hb, Want};
use roller_battery::model::{Linear, Params, System};

fn setup() -> (System, Linear) {
    let p = Params::default();
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    (sys, lin)
}

fn test_state(nq: usize, nh: usize, amp: f64) -> Vec<f64> {
    (0..nq * nh).map(|i| amp * ((i as f64 * 0.731).sin() + 0.3) / (1.0 + (i / nq) as f64)).collect()
}

#[test]
fn jacobian_and_parameter_derivatives_equal_central_differences() {
    let (sys, lin) = setup();
    let model = BatteryModel::new(&sys, &lin, BatteryLoad::rollers_in_phase());
    let hb = Hb::new(&model, 5, 24, 1);
    let nh = hb.basis.nh();
    let z = test_state(7, nh, 0.08);
    let (w, l) = (0.362, 8.27e-3);
    let e = hb.eval(&z, w, l, Want { jac: true, d_omega: true, d_lambda: true }).unwrap();
    let j = e.jac.clone().unwrap();
    let eps = 1e-6;
    let mut worst: f64 = 0.0;
    let scale = j.amax();
    for c in 0..z.len() {
        let (mut zp, mut zm) = (z.clone(), z.clone());
        zp[c] += eps;
        zm[c] -= eps;
        let rp = hb.eval(&zp, w, l, Want::default()).unwrap().r;
        let rm = hb.eval(&zm, w, l, Want::default()).unwrap().r;
        let fd = (rp - rm) / (2.0 * eps);
        worst = worst.max((fd - j.column(c)).amax());
    }
    assert!(worst < 1e-7 * scale, "Jacobian vs FD: {worst:e} (scale {scale:e})");
    let dw = e.d_omega.unwrap();
    let fd_w = (hb.eval(&z, w + eps, l, Want::default()).unwrap().r - hb.eval(&z, w - eps, l, Want::default()).unwrap().r) / (2.0 * eps);
    assert!((&fd_w - &dw).amax() < 1e-6 * dw.amax(), "dR/dOmega: {:e} of {:e}", (&fd_w - &dw).amax(), dw.amax());
    let dl = e.d_lambda.unwrap();
    let fd_l = (hb.eval(&z, w, l + 1e-5, Want::default()).unwrap().r - hb.eval(&z, w, l - 1e-5, Want::default()).unwrap().r) / 2e-5;
    assert!((&fd_l - &dl).amax() < 1e-7 * dl.amax(), "dR/dlambda: {:e} of {:e}", (&fd_l - &dl).amax(), dl.amax());
}

#[test]
fn small_load_solution_is_the_exact_linear_response() {
    use roller_battery::harmonic::problem::solve_fixed;
    let (sys, lin) = setup();
    let model = BatteryModel::new(&sys, &lin, BatteryLoad::rollers_in_phase());
    let hb = Hb::new(&model, 5, 24, 1);
    let nq = model.nq();
    for &w in &[0.30, 0.3623, 0.369, 0.40] {
        let l = 1e-7;
        let s = solve_fixed(&hb, &vec![0.0; hb.dim()], w, l, 1e-10, 1e-12, 20).expect("Newton converges");
        let e = hb.eval(&s.z, w, l, Want::default()).unwrap();
        let y = hb.y_coefficients(&e, l);
        let ny = sys.n - nq;
        let x = linear_response(&lin, w, l);
        let xmax = x.iter().map(|c| c.norm()).fold(0.0, f64::max);
        let mut worst: f64 = 0.0;
        for i in 0..sys.n {
            let (a, b) = if i < nq { (s.z[nq + i], s.z[2 * nq + i]) } else { (y[ny + i - nq], y[2 * ny + i - nq]) };
            worst = worst.max((a - x[i].re).abs()).max((b + x[i].im).abs());
        }
        println!("Omega {w}: |X| {xmax:.3e}, worst {worst:.3e}, iterations {}", s.iterations);
        assert!(worst < 1e-6 * xmax, "Omega {w}: {worst:e} vs {xmax:e}");
    }
}

// ---------------------------------------------------------------------------------------------
// The primary resonance of mode 1 at the paper's load: harmonic balance against the converged
// time integration of the exact equations, and its stability against perturbed integrations.

use roller_battery::harmonic::branch::{continue_branch, BranchOptions, HbBranch, StabilityMethod, Start};
use roller_battery::harmonic::outputs::full_coefficients;
use roller_battery::harmonic::problem::Free;
use roller_battery::harmonic::stability::MonodromyOptions;
use roller_battery::integrator::generalized_alpha::{GenAlpha, GenAlphaOptions};
use roller_battery::modal::eigen::modal_analysis;

const LAMBDA: f64 = 8.27e-3;

fn frc(model: &BatteryModel, hb: &Hb<BatteryModel>) -> HbBranch {
    let _ = model;
    let o = BranchOptions {
        free: Free::Omega { lambda: LAMBDA },
        range: [0.30, 0.40],
        from_max: false,
        h_max: 0.1,
        max_steps: 400,
        stability: StabilityMethod::Monodromy(MonodromyOptions { steps: 64, rho_inf: 0.8, ..Default::default() }),
        detect_pd: true,
        max_amplitude: 1.5,
        tol: 1e-6,
        stop_at_pd: false,
    };
    continue_branch(hb, &o, Start::Rest, &mut |_| true).expect("branch")
}

/// Integrate the exact equations at Ω from the state `x0, v0` for `periods` periods at T/spp
/// and return the first-harmonic amplitude of ψᵀM0x over the last `last` periods and the
/// largest |x − x_ref(t)| over the last period against a reference orbit, if given.
fn integrate(sys: &System, lin: &Linear, load_modal: Option<&DVector<f64>>, w: f64, x0: &[f64], v0: &[f64], periods: usize, spp: usize, last: usize, mpsi: &DVector<f64>) -> f64 {
    integrate_state(sys, lin, load_modal, w, x0, v0, periods, spp, last, mpsi).0
}

/// [`integrate`] with the final state.
#[allow(clippy::too_many_arguments)]
fn integrate_state(sys: &System, lin: &Linear, load_modal: Option<&DVector<f64>>, w: f64, x0: &[f64], v0: &[f64], periods: usize, spp: usize, last: usize, mpsi: &DVector<f64>) -> (f64, Vec<f64>) {
    let per = 2.0 * std::f64::consts::PI / w;
    let go = GenAlphaOptions { rho_inf: 0.8, h: per / spp as f64, tol: 1e-10, atol: 1e-14, max_iter: 30, refresh_after: 5 };
    let mut ig = GenAlpha::new(sys, lin, go, if load_modal.is_some() { 0.0 } else { LAMBDA }, w);
    if let Some(g) = load_modal {
        // residual r − cos Ωt g: g = λ M0 ψ ψᵀ B(0) (BatteryLoad::single_mode)
        ig.extra_load = g.iter().map(|v| v * LAMBDA).collect();
    }
    ig.set_state(0.0, x0, v0).unwrap();
    let (mut sc, mut ss) = (0.0, 0.0);
    for k in 0..periods * spp {
        ig.step().unwrap();
        if k >= (periods - last) * spp {
            let q: f64 = mpsi.iter().zip(&ig.x).map(|(a, b)| a * b).sum();
            let ph = w * ig.t;
            sc += q * ph.cos();
            ss += q * ph.sin();
        }
    }
    (2.0 * (sc * sc + ss * ss).sqrt() / (last * spp) as f64, ig.x.clone())
}

/// State and rate at t = 0 of a solution.
fn initial_state(hb: &Hb<BatteryModel>, z: &[f64], w: f64, n: usize) -> (Vec<f64>, Vec<f64>) {
    let x = full_coefficients(hb, z, w, LAMBDA).unwrap();
    roller_battery::harmonic::outputs::initial_state(hb.basis.h, &x, n, w)
}

fn modal_amplitude(hb: &Hb<BatteryModel>, z: &[f64], w: f64, mpsi: &DVector<f64>, n: usize) -> f64 {
    let x = full_coefficients(hb, z, w, LAMBDA).unwrap();
    let p = |s: usize| (0..n).map(|i| mpsi[i] * x[s * n + i]).sum::<f64>();
    p(1).hypot(p(2))
}

/// HB against the converged integration at ≥ 10 stable points across the window, folds
/// included: each integration starts off the HB state (so it must converge to it on its own)
/// and runs 1500–2000 periods (e^−7 of the transient left) at T/640 (0.04 % step error).
fn hb_vs_integration(modal_load: bool) {
    let (sys, lin) = setup();
    let modal = modal_analysis(&sys, &lin).unwrap();
    let psi = modal.shape(0);
    let mpsi = &lin.m * &psi;
    let load = if modal_load { BatteryLoad::single_mode(&lin, &psi) } else { BatteryLoad::rollers_in_phase() };
    let g = DVector::from_vec(load.generalized.clone());
    let model = BatteryModel::new(&sys, &lin, load);
    let hb = Hb::new(&model, 7, 32, 1);
    let br = frc(&model, &hb);
    // stable points nearest to target frequencies on each stable stretch, and the two points
    // next to each fold
    // the targets' picks keep 2e-3 from the folds too (a narrow basin and an ill-conditioned
    // amplitude there; the points next to the folds are added below with a smaller offset)
    let fold_w: Vec<f64> = br.special.iter().filter(|s| format!("{:?}", s.kind) == "LP").map(|s| br.points[s.index].big_omega).collect();
    // (3.5e-3 from the folds for the targets: the exact integration from 2 % — and from 1 % —
    // off the HB upper-branch orbit at Ω = 0.35193, 2.9e-3 above the HB fold at 0.34906, falls
    // to the lower branch, while at 0.35244 it converges to the HB amplitude to 0.008 %: the
    // exact system's upper branch ends, or its basin closes, about 3e-3 above the H = 7 fold;
    // the points next to the folds below keep 3.5e-3 too)
    let stable: Vec<usize> = (0..br.points.len()).filter(|&i| br.points[i].stable == Some(true) && fold_w.iter().all(|f| (f - br.points[i].big_omega).abs() >= 3.5e-3)).collect();
    let mut picks: Vec<usize> = Vec::new();
    for target in [0.30, 0.33, 0.35, 0.36, 0.365, 0.355, 0.362, 0.37, 0.38, 0.39, 0.40] {
        // nearest stable point not already picked, on either stable stretch
        if let Some(&i) = stable.iter().filter(|i| !picks.contains(i)).min_by(|&&a, &&b| (br.points[a].big_omega - target).abs().total_cmp(&(br.points[b].big_omega - target).abs())) {
            picks.push(i);
        }
    }
    // next to each fold: on the stable stretch that ends at it, the point nearest to it but at
    // least 3.5e-3 from it in Ω (see above) (closer, da/dΩ → ∞ magnifies the integrator's O(h²) frequency
    // error and the transient's decay rate → 0: critical slowing down)
    let mut near_fold: Vec<usize> = Vec::new();
    for s in br.special.iter().filter(|s| format!("{:?}", s.kind) == "LP") {
        let wf = br.points[s.index].big_omega;
        for side in [-1i64, 1] {
            let mut j = s.index as i64 + side;
            // skip the unstable side and the fold's own neighbourhood, inside the stretch
            while j >= 0 && (j as usize) < br.points.len() && br.points[j as usize].stable == Some(true) {
                let q = &br.points[j as usize];
                if (q.big_omega - wf).abs() >= 3.5e-3 {
                    if !picks.contains(&(j as usize)) && !near_fold.contains(&(j as usize)) {
                        near_fold.push(j as usize);
                    }
                    break;
                }
                j += side;
            }
        }
    }
    picks.extend(near_fold.iter().copied());
    assert!(picks.len() >= 10, "{} points", picks.len());
    let mut worst: f64 = 0.0;
    for &i in &picks {
        let pt = &br.points[i];
        let w = pt.big_omega;
        let (x0, v0) = initial_state(&hb, &pt.z, w, sys.n);
        let a_hb = modal_amplitude(&hb, &pt.z, w, &mpsi, sys.n);
        // the mode-1 component of the state 5 % off — 2 % next to a fold and on the upper
        // branch (a > 0.1), whose basin is narrow (the converged sweeps leave it at
        // Ω = 0.356–0.358) — for 1500 periods (2000 next to a fold): e^−7 of the transient left
        let narrow = near_fold.contains(&i) || a_hb > 0.1;
        let (f, periods) = if near_fold.contains(&i) { (0.02, 2000) } else if narrow { (0.02, 1500) } else { (0.05, 1500) };
        let q0: f64 = mpsi.iter().zip(&x0).map(|(a, b)| a * b).sum();
        let qd0: f64 = mpsi.iter().zip(&v0).map(|(a, b)| a * b).sum();
        let x0s: Vec<f64> = x0.iter().zip(psi.iter()).map(|(x, p)| x - f * q0 * p).collect();
        let v0s: Vec<f64> = v0.iter().zip(psi.iter()).map(|(v, p)| v - f * qd0 * p).collect();
        // T/640: its step error (0.04 % at Ω = 0.375, README) well below the 0.5 % bar
        let a_int = integrate(&sys, &lin, if modal_load { Some(&g) } else { None }, w, &x0s, &v0s, periods, 640, 20, &mpsi);
        let rel = (a_int - a_hb) / a_hb;
        println!("Omega {w:.5}{}: HB {a_hb:.5} integration {a_int:.5} ({:+.3} %)", if near_fold.contains(&i) { " (next to a fold)" } else { "" }, 100.0 * rel);
        worst = worst.max(rel.abs());
    }
    assert!(worst < 5e-3, "largest difference {:.3} %", 100.0 * worst);
}

#[test]
fn hb_equals_converged_integration_under_roller_loads() {
    hb_vs_integration(false);
}

#[test]
fn hb_equals_converged_integration_under_the_single_mode_load() {
    hb_vs_integration(true);
}

/// Floquet verdicts against integration, at three points of each kind, away from the folds
/// (there a real multiplier → 1 and perturbations decay or grow arbitrarily slowly):
/// - stable (on the lower branch, the upper branch and past the peak): a run started 0.1 % off
///   the HB solution (along mode 1) comes closer to the run started on it — their final states
///   differ by less than half the initial offset after 300 periods (|ρ|³⁰⁰ ≈ 0.2);
/// - unstable (middle branch): the run started on the HB solution leaves it — its distance to
///   the HB orbit after 300 periods exceeds ten times that after one period (the HB truncation
///   and the integrator's step error seed the departure).
#[test]
fn stability_verdicts_agree_with_perturbed_integrations() {
    let (sys, lin) = setup();
    let modal = modal_analysis(&sys, &lin).unwrap();
    let psi = modal.shape(0);
    let mpsi = &lin.m * &psi;
    let model = BatteryModel::new(&sys, &lin, BatteryLoad::rollers_in_phase());
    let hb = Hb::new(&model, 7, 32, 1);
    let br = frc(&model, &hb);
    let n = br.points.len();
    let folds: Vec<f64> = br.special.iter().filter(|s| format!("{:?}", s.kind) == "LP").map(|s| br.points[s.index].big_omega).collect();
    let ok = |i: usize, stable: bool| {
        let w = br.points[i].big_omega;
        br.points[i].stable == Some(stable) && folds.iter().all(|f| (f - w).abs() > 3e-3)
    };
    let amp = |i: usize| modal_amplitude(&hb, &br.points[i].z, br.points[i].big_omega, &mpsi, sys.n);
    let nearest = |target: f64, cond: &dyn Fn(usize) -> bool| (0..n).filter(|&i| cond(i)).min_by(|&a, &b| (br.points[a].big_omega - target).abs().total_cmp(&(br.points[b].big_omega - target).abs())).unwrap();
    let lower = nearest(0.36, &|i| ok(i, true) && amp(i) < 0.05 && br.points[i].big_omega < folds[0]);
    let upper = nearest(0.355, &|i| ok(i, true) && amp(i) > 0.2);
    let past = nearest(0.375, &|i| ok(i, true) && br.points[i].big_omega > 0.37);
    let middle: Vec<usize> = (0..n).filter(|&i| ok(i, false) && br.points[i].big_omega > 0.35).collect();
    assert!(middle.len() >= 3, "unstable points: {}", middle.len());
    let unstable = [middle[middle.len() / 4], middle[middle.len() / 2], middle[3 * middle.len() / 4]];
    let dist = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(p, q)| (p - q).abs()).fold(0.0, f64::max);
    for (stable, picks) in [(true, vec![lower, upper, past]), (false, unstable.to_vec())] {
        for i in picks {
            let pt = &br.points[i];
            let w = pt.big_omega;
            let (x0, v0) = initial_state(&hb, &pt.z, w, sys.n);
            let maxrho = pt.multipliers.iter().map(|r| r.norm()).fold(0.0, f64::max);
            let (_, x_on) = integrate_state(&sys, &lin, None, w, &x0, &v0, 300, 256, 20, &mpsi);
            if stable {
                let q0: f64 = mpsi.iter().zip(&x0).map(|(a, b)| a * b).sum();
                let x0s: Vec<f64> = x0.iter().zip(psi.iter()).map(|(x, p)| x + 1e-3 * q0 * p).collect();
                let d0 = dist(&x0s, &x0);
                let (_, x_off) = integrate_state(&sys, &lin, None, w, &x0s, &v0, 300, 256, 20, &mpsi);
                let d1 = dist(&x_off, &x_on);
                println!("Omega {w:.5} a {:.4} stable (max |rho| {maxrho:.4}): offset {d0:.2e} -> {d1:.2e} after 300 periods", amp(i));
                assert!(d1 < 0.5 * d0, "stable point at {w}: offset {d0:e} grew to {d1:e}");
            } else {
                let (_, x_one) = integrate_state(&sys, &lin, None, w, &x0, &v0, 1, 256, 1, &mpsi);
                let (d1, d300) = (dist(&x_one, &x0), dist(&x_on, &x0));
                println!("Omega {w:.5} a {:.4} unstable (max |rho| {maxrho:.4}): distance to the orbit {d1:.2e} after one period, {d300:.2e} after 300", amp(i));
                assert!(d300 > 10.0 * d1, "unstable point at {w} stayed: {d1:e} -> {d300:e}");
            }
        }
    }
}
