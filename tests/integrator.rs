#![cfg(not(target_arch = "wasm32"))]
//! Generalized-α integrator of the exact equations and the sweeps: energy, numerical dissipation,
//! divergence, the step equations, step-size convergence, the linear closed form, the loads.

use roller_battery::integrator::{GenAlpha, GenAlphaOptions, IntegrationError};
use roller_battery::integrator::sweep::{time_sweep, Direction, SweepOptions};
use roller_battery::modal::modal_analysis;
use roller_battery::model::{Linear, Params, System};

/// A sweep reporting mode 1 on `omega` (`n` frequencies, `periods` periods of `spp` steps, load
/// λ at the rollers; ρ∞ = 0.8, 10 measured periods, no early stop, no frames).
fn sweep_options(omega: [f64; 2], n: usize, direction: Direction, periods: usize, spp: usize, lambda: f64) -> SweepOptions {
    SweepOptions { omega, n, direction, periods, steps_per_period: spp, lambda, rho_inf: 0.8, measure_periods: 10, early_stop: None, mode: 0, frames_at: None, frame_samples: 0, modal_load: false }
}

fn undamped() -> (System, Linear) {
    let mut p = Params::default();
    p.damping = roller_battery::model::Damping::zero();
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    (sys, lin)
}

#[test]
fn energy_is_conserved_without_damping_and_forcing() {
    let (sys, lin) = undamped();
    let md = modal_analysis(&sys, &lin).unwrap();
    let t1 = 2.0 * std::f64::consts::PI / md.omega[0];
    let spp = 200.0;
    let opt = GenAlphaOptions { rho_inf: 1.0, h: t1 / spp, tol: 1e-12, atol: 1e-14, max_iter: 50, refresh_after: 4 };
    let mut ig = GenAlpha::new(&sys, &lin, opt, 0.0, 0.0);
    // Small amplitude in modes 1 and 2 (angles ~1e-4 rad). The trapezoidal rule (ρ∞ = 1)
    // conserves the energy of the linear part exactly; the nonlinear remainder gives an
    // O(a h²) error (measured: 1.0e-4 at a = 1e-3, T/100; 2.3e-5 at T/200).
    let amp = 1e-5;
    let x0 = md.shape(0) * amp + md.shape(1) * (amp / 2.0);
    ig.set_state(0.0, x0.as_slice(), &vec![0.0; sys.n]).unwrap();
    let e0 = sys.kinetic_energy(&ig.x, &ig.v) + sys.potential_energy(&ig.x);
    let mut worst: f64 = 0.0;
    for _ in 0..(100.0 * spp) as usize {
        ig.step().unwrap();
        let e = sys.kinetic_energy(&ig.x, &ig.v) + sys.potential_energy(&ig.x);
        worst = worst.max((e - e0).abs() / e0);
    }
    println!("max relative energy error over 100 periods: {worst:e}");
    assert!(worst < 1e-6, "energy drift {worst:e}");
}

#[test]
fn high_frequency_dissipation_leaves_low_modes_intact() {
    let (sys, lin) = undamped();
    let md = modal_analysis(&sys, &lin).unwrap();
    let w = md.omega[0];
    let t1 = 2.0 * std::f64::consts::PI / w;
    // Paper step Δt = T/40 with ρ∞ = 0.8; mode 1 at small amplitude for 50 periods.
    let opt = GenAlphaOptions { rho_inf: 0.8, h: t1 / 40.0, ..Default::default() };
    let mut ig = GenAlpha::new(&sys, &lin, opt, 0.0, 0.0);
    let a = 1e-3;
    let x0 = md.shape(0) * a;
    ig.set_state(0.0, x0.as_slice(), &vec![0.0; sys.n]).unwrap();
    let mpsi = &lin.m * md.shape(0);
    for _ in 0..50 * 40 {
        ig.step().unwrap();
    }
    // After exactly 50 periods the modal coordinate is back at its start: amplitude and phase.
    let q: f64 = mpsi.iter().zip(&ig.x).map(|(m, x)| m * x).sum();
    let qd: f64 = mpsi.iter().zip(&ig.v).map(|(m, x)| m * x).sum();
    let amp = (q * q + (qd / w).powi(2)).sqrt();
    let phase = (-qd / w).atan2(q);
    println!("after 50 periods: amplitude ratio {:.6}, phase error {:.3e} rad", amp / a, phase);
    assert!((amp / a - 1.0).abs() < 2e-3, "amplitude ratio {}", amp / a);
    // Period error of generalized-α at ωh = 2π/40 is O((ωh)²) ≈ 2e-3 (trapezoidal: (ωh)²/12):
    // the phase lag after 50 periods is 50·2π·2e-3 ≈ 0.65 rad, a frequency error of 0.2 %.
    let freq_err = phase.abs() / (50.0 * 2.0 * std::f64::consts::PI);
    println!("relative frequency error at T/40: {freq_err:.3e}");
    assert!(freq_err < 3e-3, "frequency error {freq_err}");
    // The highest modes are damped: start in the top mode and watch it decay.
    let top = sys.n - 1;
    let mut ig = GenAlpha::new(&sys, &lin, GenAlphaOptions { rho_inf: 0.8, h: t1 / 40.0, ..Default::default() }, 0.0, 0.0);
    let x0 = md.shape(top) * 1e-6;
    ig.set_state(0.0, x0.as_slice(), &vec![0.0; sys.n]).unwrap();
    let e0 = sys.kinetic_energy(&ig.x, &ig.v) + sys.potential_energy(&ig.x);
    for _ in 0..40 {
        ig.step().unwrap();
    }
    let e1 = sys.kinetic_energy(&ig.x, &ig.v) + sys.potential_energy(&ig.x);
    println!("top mode (omega {:.1}): energy ratio after one period of mode 1: {:.3e}", md.omega[top], e1 / e0);
    assert!(e1 / e0 < 1e-3);
}

#[test]
fn divergence_is_an_error_not_nan() {
    let (sys, lin) = undamped();
    let md = modal_analysis(&sys, &lin).unwrap();
    let w = md.omega[0];
    // Undamped, forced at resonance with a huge load: the response runs away.
    let opt = GenAlphaOptions { rho_inf: 0.8, h: 2.0 * std::f64::consts::PI / w / 40.0, ..Default::default() };
    let mut ig = GenAlpha::new(&sys, &lin, opt, 50.0, w);
    let mut err = None;
    for _ in 0..200_000 {
        if let Err(e) = ig.step() {
            err = Some(e);
            break;
        }
        assert!(ig.x.iter().all(|v| v.is_finite()));
    }
    let e = err.expect("the run must stop with an error");
    assert!(matches!(e, IntegrationError::Diverged { .. } | IntegrationError::NewtonFailed { .. } | IntegrationError::Runaway { .. }));
    assert!(e.to_string().contains("t = "), "{e}");
}

#[test]
fn iteration_matrix_is_the_exact_jacobian_of_the_step_residual() {
    let sys = System::new(&Params::default()).unwrap();
    let lin = Linear::new(&sys);
    let n = sys.n;
    let opt = GenAlphaOptions { rho_inf: 0.8, h: 0.5, ..Default::default() };
    let mut ig = GenAlpha::new(&sys, &lin, opt, 8.27e-3, 0.3);
    // a nonzero state
    let x: Vec<f64> = (0..n).map(|i| 0.01 * ((i * 7 % 11) as f64 - 5.0) / 5.0).collect();
    let v: Vec<f64> = (0..n).map(|i| 0.02 * ((i * 3 % 7) as f64 - 3.0) / 3.0).collect();
    ig.set_state(1.0, &x, &v).unwrap();
    let acc1: Vec<f64> = (0..n).map(|i| 0.05 * ((i * 5 % 13) as f64 - 6.0) / 6.0).collect();
    let (r0, x1, v1) = ig.step_residual(&acc1);
    let s = ig.tangent(&x1, &v1, &acc1, ig.t + 0.5);
    let mut worst: f64 = 0.0;
    for j in 0..n {
        let h = 1e-4;
        let mut ap = acc1.clone();
        ap[j] += h;
        let mut am = acc1.clone();
        am[j] -= h;
        let (rp, _, _) = ig.step_residual(&ap);
        let (rm, _, _) = ig.step_residual(&am);
        let colmax = (0..n).map(|i| s[(i, j)].abs()).fold(0.0, f64::max);
        for i in 0..n {
            let fd = (rp[i] - rm[i]) / (2.0 * h);
            worst = worst.max((fd - s[(i, j)]).abs() / colmax);
        }
    }
    let _ = r0;
    // The structured tangent (jets for the angle columns only) equals the all-jets one.
    let full = ig.tangent_full(&x1, &v1, &acc1, ig.t + 0.5);
    let scale = full.amax();
    let diff = (&s - &full).amax();
    assert!(diff <= 1e-12 * scale, "structured vs full tangent: {diff:e} (scale {scale:e})");
    // (FD step 1e-4: round-off dominates below it; measured 1.9e-6 at 1e-4, 3.1e-5 at 1e-5)
    assert!(worst < 1e-5, "tangent vs finite differences: {worst:e}");
}

/// The sweep returns the states over the last period at the grid frequency nearest to
/// `frames_at`, in both directions, and only there; the last frame is the carried state.
#[test]
fn sweep_records_the_last_period_at_the_requested_frequency() {
    let sys = System::new(&Params::default()).unwrap();
    let lin = Linear::new(&sys);
    let md = modal_analysis(&sys, &lin).unwrap();
    let o = SweepOptions { measure_periods: 2, frames_at: Some(0.352), frame_samples: 8, ..sweep_options([0.34, 0.36], 3, Direction::Both, 4, 40, 8.27e-3) };
    let r = time_sweep(&sys, &lin, &md.shape(0), &o, &mut |_| true).unwrap();
    for pts in [&r.up, &r.down] {
        let with: Vec<_> = pts.iter().filter(|q| !q.frames.is_empty()).collect();
        assert_eq!(with.len(), 1);
        assert!((with[0].big_omega - 0.35).abs() < 1e-12, "nearest grid Ω: {}", with[0].big_omega);
        assert_eq!(with[0].frames.len(), 8);
        assert!(with[0].frames.iter().all(|x| x.len() == sys.n && x.iter().all(|v| v.is_finite())));
        // the frames move: a forced oscillation over one period
        let spread = with[0].frames.iter().map(|x| (x[6] - with[0].frames[0][6]).abs()).fold(0.0, f64::max);
        assert!(spread > 0.0);
    }
    let none = SweepOptions { frames_at: None, ..o.clone() };
    let r0 = time_sweep(&sys, &lin, &md.shape(0), &none, &mut |_| true).unwrap();
    assert!(r0.up.iter().chain(&r0.down).all(|q| q.frames.is_empty()));
    // recording does not change the integration
    for (a, b) in r.up.iter().zip(&r0.up) {
        assert_eq!(a.modal_amplitude, b.modal_amplitude);
    }
}

/// Each converged step solves the step equations: the step residual at the accepted ẍ_{n+1}
/// (recomputed from the saved state at t_n), relative to the inertia forces M ẍ, is at the
/// level of the Newton tolerance 1e−9 with the contraction-rate stopping test (two updates, one
/// matrix build per step). Measured 1.5e−9 (6.8e−12 at tol 1e−11, 9.2e−13 at 1e−13); a test
/// that stopped after the first update would leave ~1e−7.
#[test]
fn accepted_steps_solve_the_step_equations() {
    let sys = System::new(&Params::default()).unwrap();
    let lin = Linear::new(&sys);
    let w = 0.36;
    let h = 2.0 * std::f64::consts::PI / w / 40.0;
    let opt = GenAlphaOptions { rho_inf: 0.8, h, tol: 1e-9, atol: 1e-13, max_iter: 30, refresh_after: 5 };
    let mut ig = GenAlpha::new(&sys, &lin, opt, 8.27e-3, w);
    let mut saved = GenAlpha::new(&sys, &lin, opt, 8.27e-3, w);
    let mut worst: f64 = 0.0;
    for k in 0..400 {
        (saved.t, saved.x, saved.v, saved.acc, saved.aux) = (ig.t, ig.x.clone(), ig.v.clone(), ig.acc.clone(), ig.aux.clone());
        ig.step().unwrap();
        if k % 20 == 19 {
            let (r, x1, _) = saved.step_residual(&ig.acc);
            assert!(x1.iter().zip(&ig.x).all(|(a, b)| (a - b).abs() <= 1e-14 * (1.0 + b.abs())));
            let scale = sys.mass_matrix(&ig.x) * nalgebra::DVector::from_column_slice(&ig.acc);
            let rel = r.iter().fold(0.0f64, |m, v| m.max(v.abs())) / scale.amax();
            worst = worst.max(rel);
        }
    }
    assert_eq!(ig.stats.substeps, 0);
    assert!(ig.stats.refreshes == ig.stats.steps, "one matrix build per step: {:?}", ig.stats);
    assert!(worst < 1e-8, "relative step residual {worst:e}");
}

/// Up and down at once on two threads give the one-direction sweeps exactly.
#[test]
fn parallel_sweep_equals_the_one_direction_sweeps() {
    use roller_battery::integrator::sweep::time_sweep_parallel;
    let sys = System::new(&Params::default()).unwrap();
    let lin = Linear::new(&sys);
    let md = modal_analysis(&sys, &lin).unwrap();
    let o = SweepOptions { measure_periods: 3, frames_at: Some(0.36), frame_samples: 6, ..sweep_options([0.35, 0.37], 3, Direction::Both, 6, 40, 8.27e-3) };
    let psi = md.shape(0);
    let par = time_sweep_parallel(&sys, &lin, &psi, &o).unwrap();
    let up = time_sweep(&sys, &lin, &psi, &SweepOptions { direction: Direction::Up, ..o.clone() }, &mut |_| true).unwrap();
    let down = time_sweep(&sys, &lin, &psi, &SweepOptions { direction: Direction::Down, ..o.clone() }, &mut |_| true).unwrap();
    assert_eq!((par.up.len(), par.down.len()), (3, 3));
    for (a, b) in par.up.iter().zip(&up.up).chain(par.down.iter().zip(&down.down)) {
        assert_eq!((a.big_omega, a.modal_amplitude, a.p8, a.steps, a.substeps), (b.big_omega, b.modal_amplitude, b.p8, b.steps, b.substeps));
        assert_eq!(a.frames, b.frames);
    }
    assert_eq!(par.steps, up.steps + down.steps);
    assert_eq!(par.newton_iterations, up.newton_iterations + down.newton_iterations);
    // the down sweep goes from Ω_max to Ω_min
    assert!(par.down[0].big_omega > par.down[2].big_omega);
}

/// Step-size convergence at a resonant Ω (issue: halving Δt changes the steady amplitude by
/// less than 0.5 %): mode 1 at Ω = 0.375 (lower branch next to the peak), λ = 8.27e−3, from rest,
/// 1500 periods (the free response has decayed by e^−7 with ζ1 = 0.076 %). Measured (3000
/// periods, `cargo run --release --example step_convergence -- 0.375 8.27e-3 3000` with
/// `STEPCONV_SPP=40,80,160,320,640`): 1.963e−2, 2.157e−2, 2.211e−2, 2.225e−2, 2.229e−2, i.e.
/// +9.9, +2.5, +0.63, +0.16 % per halving: the protocol's T/40 is 12 % low at this lightly
/// damped resonance, T/320 → T/640 is within the bar, and the changes fall by ~4 per halving
/// (second order).
#[test]
fn halving_the_step_at_a_resonant_frequency_converges_at_second_order() {
    let sys = System::new(&Params::default()).unwrap();
    let lin = Linear::new(&sys);
    let md = modal_analysis(&sys, &lin).unwrap();
    let amp = |spp: usize| {
        let o = sweep_options([0.375, 0.375], 1, Direction::Up, 1500, spp, 8.27e-3);
        time_sweep(&sys, &lin, &md.shape(0), &o, &mut |_| true).unwrap().up[0].modal_amplitude
    };
    let (a160, a320, a640) = (amp(160), amp(320), amp(640));
    let (c1, c2) = ((a320 - a160) / a160, (a640 - a320) / a320);
    assert!(c2.abs() < 5e-3, "T/320 → T/640 changes a by {:+.3} %", 100.0 * c2);
    let order = (c1 / c2).log2();
    assert!((1.7..2.3).contains(&order), "observed order {order:.2} ({:+.3} %, {:+.3} %)", 100.0 * c1, 100.0 * c2);
}

/// Time integration of the exact model against a closed form: at a small load (λ = 1e−4) the
/// sweep's steady modal amplitude equals the exact response of the linear modal oscillator
/// `q̈ + C q̇ + ω² q = F cos Ωt`, `a = F/√((ω² − Ω²)² + (CΩ)²)`, with ω, C = ψᵀCψ and
/// F = λ|ψᵀf0| from the linear model (not the first-order multiple-scales FRC (33), which is
/// 10 % off at Ω = 0.30 by its detuning 2ω(ω − Ω) ≈ ω² − Ω²). Measured with
/// `cargo run --release --example sweep -- 21 2000 0 1e-4 0.8 320`: 0.02–0.3 % on Ω ∈ [0.30, 0.40]
/// away from the peak.
#[test]
fn small_load_sweep_equals_the_linear_modal_response() {
    use roller_battery::api::{primary_resonance, Basis, PrimaryOptions};
    let p = Params::default();
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    let md = modal_analysis(&sys, &lin).unwrap();
    let lambda = 1e-4;
    let m = primary_resonance(&p, &PrimaryOptions { mode: 1, lambda, force_kn: None, profile_mm: None, xi: 1.0, sigma: [-0.01, 0.01], n: 50, basis: Basis::Full, outputs: false }).unwrap().modulation;
    for w in [0.30, 0.34, 0.39] {
        let o = sweep_options([w, w], 1, Direction::Up, 1200, 160, lambda);
        let a = time_sweep(&sys, &lin, &md.shape(0), &o, &mut |_| true).unwrap().up[0].modal_amplitude;
        let exact = m.force / ((m.omega * m.omega - w * w).powi(2) + (m.damping * w).powi(2)).sqrt();
        assert!(((a - exact) / exact).abs() < 5e-3, "Ω = {w}: sweep {a:e}, linear {exact:e}");
    }
}

/// `modal_load` forces the reported mode only: in the linear regime (λ = 1e−4) mode 1 responds
/// as under the roller loads (same modal force ψ1ᵀf0 λ, same transient), while mode 3, whose
/// modal force from the roller loads is 112 times mode 1's, stays at rest up to the nonlinear
/// coupling.
#[test]
fn modal_load_drives_the_reported_mode_only() {
    let sys = System::new(&Params::default()).unwrap();
    let lin = Linear::new(&sys);
    let md = modal_analysis(&sys, &lin).unwrap();
    let base = SweepOptions { frames_at: Some(0.33), frame_samples: 16, ..sweep_options([0.33, 0.33], 1, Direction::Up, 100, 80, 1e-4) };
    let run = |modal_load: bool| time_sweep(&sys, &lin, &md.shape(0), &SweepOptions { modal_load, ..base.clone() }, &mut |_| true).unwrap().up.remove(0);
    let (rollers, modal) = (run(false), run(true));
    let rel = (modal.modal_amplitude - rollers.modal_amplitude).abs() / rollers.modal_amplitude;
    assert!(rel < 1e-3, "mode 1: rollers {:e}, modal {:e}", rollers.modal_amplitude, modal.modal_amplitude);
    // mode-3 coordinate ψ3ᵀ M0 x over the last period
    let m3 = &lin.m * md.shape(2);
    let q3 = |p: &roller_battery::integrator::sweep::SweepPoint| p.frames.iter().map(|x| m3.iter().zip(x).map(|(a, b)| a * b).sum::<f64>().abs()).fold(0.0, f64::max);
    let (r3, m3max) = (q3(&rollers), q3(&modal));
    // quasi-static q3 = λψ3ᵀf0/(ω3² − Ω²) against a1 = λ|ψ1ᵀf0|/(ω1² − Ω²): 7.5 a1 at Ω = 0.33
    assert!(r3 > 5.0 * rollers.modal_amplitude, "mode 3 under the roller loads: {r3:e}");
    assert!(m3max < 1e-3 * r3, "mode 3 under the modal load: {m3max:e} (rollers {r3:e})");
}
