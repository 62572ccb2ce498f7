#![cfg(not(target_arch = "wasm32"))]
//! The travelling-wave roller load (issue 14, `src/model/load.rs`): the complex modal force
//! against a direct sum of the phased roller forces, the reduction to the in-phase load when all
//! phases are equal, and the exact time integrator and the harmonic balance under the
//! travelling load against the exact linear response of eq. (7) at small λ.

mod common;

use common::linear_response;
use roller_battery::harmonic::model::{BatteryLoad, BatteryModel, HbModel};
use roller_battery::harmonic::residual::{Hb, Want};
use roller_battery::integrator::sweep::{time_sweep, Direction, SweepOptions};
use roller_battery::integrator::{GenAlpha, GenAlphaOptions};
use roller_battery::modal::modal_analysis;
use roller_battery::model::load::{modal_force, paper_l_per, roller_contributions};
use roller_battery::model::{Linear, Params, System};
use std::f64::consts::PI;

fn travelling() -> (Params, System, Linear) {
    let mut p = Params::default();
    p.l_per = paper_l_per(p.beam_length);
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    (p, sys, lin)
}

/// The generalized force of a unit load e2 at roller i alone, from the exact residual kernel at
/// rest: `r(0; f = e_i) − r(0; f = 0) = −J_Pi(0)ᵀ e2`.
fn roller_column(sys: &System, i: usize) -> Vec<f64> {
    let n = sys.n;
    let z = vec![0.0; n];
    let (mut r1, mut r0) = (vec![0.0; n], vec![0.0; n]);
    let mut f = [0.0; 8];
    sys.residual_loads_into(&z, &z, &z, &f, &mut r0);
    f[i] = 1.0;
    sys.residual_loads_into(&z, &z, &z, &f, &mut r1);
    r0.iter().zip(&r1).map(|(a, b)| a - b).collect()
}

#[test]
fn travelling_modal_force_equals_the_direct_sum_of_phased_roller_forces() {
    let (p, sys, lin) = travelling();
    let md = modal_analysis(&sys, &lin).unwrap();
    // phases from the exact reference positions of P1..P8 (nondimensional × L_hb)
    let refp = sys.reference_positions();
    let phases: Vec<f64> = (0..8).map(|i| 2.0 * PI * refp[i][0] * p.beam_length / p.l_per).collect();
    for (a, b) in phases.iter().zip(sys.phases.unwrap()) {
        assert!((a - b).abs() < 1e-9 * a.abs().max(1.0), "phase {a} vs {b}");
    }
    let cols: Vec<Vec<f64>> = (0..8).map(|i| roller_column(&sys, i)).collect();
    for k in 0..6 {
        let psi = md.shape(k);
        let f = modal_force(&lin, &psi);
        let proj = |c: &Vec<f64>| c.iter().zip(psi.iter()).map(|(a, b)| a * b).sum::<f64>();
        let scale: f64 = cols.iter().map(|c| proj(c).abs()).sum();
        // at several times: ψᵀ Σ_i cos(Ωt − φ_i) b_i = −Re(f e^{iΩt}) (eq. 7 sign: f0 = −B(0))
        for s in 0..12 {
            let wt = 2.0 * PI * s as f64 / 12.0 + 0.1;
            let direct: f64 = (0..8).map(|i| (wt - phases[i]).cos() * proj(&cols[i])).sum();
            let model = -(f.re * wt.cos() - f.im * wt.sin());
            assert!((direct - model).abs() < 1e-12 * scale, "mode {}: Ωt = {wt}: direct {direct:e}, modal force {model:e}", k + 1);
        }
        // per-roller contributions c_i = −ψᵀb_i against the kernel's columns
        let c = roller_contributions(&sys, &psi);
        for i in 0..8 {
            assert!((c[i] + proj(&cols[i])).abs() < 1e-12 * scale);
        }
        assert!(!f.in_phase && f.effective() == f.modulus());
    }
    // the lever of issue 14: the rocking mode is forced far harder than by in-phase loads
    let mut q = p.clone();
    q.l_per = 0.0;
    let sys0 = System::new(&q).unwrap();
    let lin0 = Linear::new(&sys0);
    let f_in = modal_force(&lin0, &md.shape(0)).modulus();
    let f_tr = modal_force(&lin, &md.shape(0)).modulus();
    println!("mode 1: |f| in phase {f_in:e}, travelling {f_tr:e}");
    assert!(f_tr > 5.0 * f_in);
}

#[test]
fn equal_phases_reduce_to_the_in_phase_load() {
    let p = Params::default();
    let sys0 = System::new(&p).unwrap();
    let lin0 = Linear::new(&sys0);
    let mut sys = System::new(&p).unwrap();
    let phi = 0.7;
    sys.phases = Some([phi; 8]);
    let lin = Linear::new(&sys);
    let md = modal_analysis(&sys0, &lin0).unwrap();
    // f0 → cos φ f0, f0s → sin φ f0: the modal force is e^{−iφ} times today's
    for j in 0..sys.n {
        assert!((lin.f0[j] - phi.cos() * lin0.f0[j]).abs() < 1e-14 * lin0.f0.amax());
        assert!((lin.f0s[j] - phi.sin() * lin0.f0[j]).abs() < 1e-14 * lin0.f0.amax());
    }
    for k in 0..4 {
        let (f, f0) = (modal_force(&lin, &md.shape(k)), modal_force(&lin0, &md.shape(k)));
        assert!((f.modulus() - f0.re.abs()).abs() < 1e-13 * f0.re.abs());
        assert_eq!(f0.effective(), md.shape(k).dot(&lin0.f0));
    }
    // zero phases: the same integrator trajectory and harmonic-balance load as the in-phase one
    sys.phases = Some([0.0; 8]);
    let lin_z = Linear::new(&sys);
    assert!((&lin_z.f0 - &lin0.f0).amax() == 0.0 && lin_z.f0s.amax() == 0.0);
    let opt = GenAlphaOptions { rho_inf: 0.8, h: 2.0 * PI / 0.36 / 80.0, tol: 1e-10, atol: 1e-14, max_iter: 30, refresh_after: 5 };
    let (mut a, mut b) = (GenAlpha::new(&sys0, &lin0, opt, 2e-3, 0.36), GenAlpha::new(&sys, &lin_z, opt, 2e-3, 0.36));
    for _ in 0..400 {
        a.step().unwrap();
        b.step().unwrap();
    }
    let d = a.x.iter().zip(&b.x).map(|(u, v)| (u - v).abs()).fold(0.0, f64::max);
    let xm = a.x.iter().map(|u| u.abs()).fold(0.0, f64::max);
    assert!(d <= 1e-12 * xm, "trajectories differ by {d:e} (|x| {xm:e})");
    assert_eq!(BatteryLoad::rollers(&sys).rollers, BatteryLoad::rollers_in_phase().rollers);
}

/// Started on the linear steady state, the exact equations under the travelling load at
/// λ = 1e−6 stay on it: after 4 periods at T/400 every DOF is within 1e−3 max|X| of
/// Re(X e^{iΩt}) (step error; the nonlinear terms are 1e−6 relative).
#[test]
fn exact_integrator_under_the_travelling_load_follows_the_linear_response() {
    let (_, sys, lin) = travelling();
    let l = 1e-6;
    for w in [0.33, 0.3623, 0.55] {
        let x = linear_response(&lin, w, l);
        let xmax = x.iter().map(|c| c.norm()).fold(0.0, f64::max);
        let spp = 400;
        let opt = GenAlphaOptions { rho_inf: 0.9, h: 2.0 * PI / w / spp as f64, tol: 1e-12, atol: 1e-20, max_iter: 30, refresh_after: 5 };
        let mut ig = GenAlpha::new(&sys, &lin, opt, l, w);
        let x0: Vec<f64> = x.iter().map(|c| c.re).collect();
        let v0: Vec<f64> = x.iter().map(|c| -w * c.im).collect();
        ig.set_state(0.0, &x0, &v0).unwrap();
        for _ in 0..4 * spp {
            ig.step().unwrap();
        }
        let t = ig.t;
        let (c, s) = ((w * t).cos(), (w * t).sin());
        // the low-frequency content (the angles and the beam) is what the step resolves; the
        // contact and cable modes are damped by ρ∞ — compare the 7 angles and the beam DOFs
        let b0 = sys.beam_dof();
        let mut worst: f64 = 0.0;
        for i in (0..7).chain(b0..sys.n) {
            let exact = x[i].re * c - x[i].im * s;
            worst = worst.max((ig.x[i] - exact).abs());
        }
        println!("Ω = {w}: max|X| {xmax:.3e}, worst {worst:.3e}");
        assert!(worst < 1e-3 * xmax, "Ω = {w}: {worst:e} vs {xmax:e}");
    }
}

/// The paper's sweep protocol under the travelling load at λ = 1e−4: the steady modal amplitude
/// of mode 1 equals the linear modal oscillator's `λ|f1| / √((ω² − Ω²)² + (CΩ)²)`.
#[test]
fn small_load_sweep_under_the_travelling_load_equals_the_linear_modal_response() {
    let (_, sys, lin) = travelling();
    let md = modal_analysis(&sys, &lin).unwrap();
    let psi = md.shape(0);
    let (om, cm, f1) = (md.omega[0], (psi.transpose() * &lin.c * &psi)[(0, 0)], modal_force(&lin, &psi).modulus());
    let lambda = 1e-4;
    for w in [0.30, 0.39] {
        let o = SweepOptions { omega: [w, w], n: 1, direction: Direction::Up, periods: 1200, steps_per_period: 160, lambda, rho_inf: 0.8, measure_periods: 10, early_stop: None, mode: 0, frames_at: None, frame_samples: 0, modal_load: false };
        let a = time_sweep(&sys, &lin, &psi, &o, &mut |_| true).unwrap().up[0].modal_amplitude;
        let exact = lambda * f1 / ((om * om - w * w).powi(2) + (cm * w).powi(2)).sqrt();
        println!("Ω = {w}: sweep {a:e}, linear {exact:e}");
        assert!(((a - exact) / exact).abs() < 5e-3, "Ω = {w}: sweep {a:e}, linear {exact:e}");
    }
}

#[test]
fn harmonic_balance_under_the_travelling_load_equals_the_linear_response() {
    use roller_battery::harmonic::problem::solve_fixed;
    let (_, sys, lin) = travelling();
    let model = BatteryModel::new(&sys, &lin, BatteryLoad::rollers(&sys));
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
        println!("Omega {w}: |X| {xmax:.3e}, worst {worst:.3e}");
        assert!(worst < 1e-6 * xmax, "Omega {w}: {worst:e} vs {xmax:e}");
    }
}

#[test]
fn l_per_out_of_range_is_a_named_error() {
    let mut p = Params::default();
    for (v, rule) in [(-0.01, "lPer: must be >= 0"), (1e-5, "lPer: must be 0 or in [0.001, 100] m"), (f64::NAN, "lPer: must be a finite number")] {
        p.l_per = v;
        let e = System::new(&p).err().expect("rejected").to_string();
        assert!(e.starts_with(rule), "{v}: {e}");
        let e = roller_battery::api::modal(&p).err().expect("rejected").to_string();
        assert!(e.contains("params.lPer"), "{v}: {e}");
    }
    // absent from a JSON parameter set: the in-phase loads
    let mut v = serde_json::to_value(Params::default()).unwrap();
    v.as_object_mut().unwrap().remove("lPer");
    let q: Params = serde_json::from_value(v).unwrap();
    assert_eq!(q.l_per, 0.0);
}

/// `load: "travelling"` / `"inPhase"` of the exact periodic responses: the same as setting
/// `params.lPer` (the paper's 0.02346 L_hb when it is 0) and 0.
#[test]
fn load_options_set_the_load_model() {
    use roller_battery::api::{periodic_response, PeriodicOptions, SweepLoad};
    let p = Params::default();
    let mut q = p.clone();
    q.l_per = paper_l_per(p.beam_length);
    let o = |load| PeriodicOptions { load, omega: [0.30, 0.31], subharmonic: 1, stability: false, outputs: false, multipliers: false, convergence: false, compare: false, max_steps: 20, ..PeriodicOptions::default() };
    let amp = |p: &Params, load| periodic_response(p, &o(load), &mut |_| true).unwrap().branches[0].amplitude.clone();
    let (a, b) = (amp(&p, SweepLoad::Travelling), amp(&q, SweepLoad::Rollers));
    assert_eq!(a, b);
    let (c, d) = (amp(&q, SweepLoad::InPhase), amp(&p, SweepLoad::Rollers));
    assert_eq!(c, d);
    assert!((a[0] - c[0]).abs() > 1e-3 * c[0], "travelling {} vs in phase {}", a[0], c[0]);
}
