//! Independent check of the full-basis Γ (issue: nonlinearity): free oscillation of the exact
//! (untruncated) model, started on the asymptotic nonlinear mode x = aψ + a²/2 X21 + a²/4 X22,
//! integrated with generalized-α (ρ∞ = 1, no numerical dissipation, h = T/400); the modal
//! coordinate q = ψᵀ M0 x gives the frequency (zero crossings) and first-harmonic amplitude.
//! The numerical period error is removed by a reference run at a tiny amplitude.
//! `cargo run --release --example gamma_check`
use roller_battery::integrator::{GenAlpha, GenAlphaOptions};
use roller_battery::modal::modal_analysis;
use roller_battery::model::{Linear, Params, System};
use roller_battery::operators::Operators;
use roller_battery::perturbation::{full_basis_gamma, one_mode_coefficients};
use roller_battery::samples::measure_periodic;

fn main() {
    let mut p = Params::default();
    p.damping = roller_battery::model::Damping { theta_a: [0.0; 4], theta_b: [0.0; 2], theta_c: 0.0, cable: 0.0, beam: 0.0 };
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    let md = modal_analysis(&sys, &lin).unwrap();
    let ops = Operators::new(&sys);
    let all: Vec<usize> = (0..sys.n).collect();
    let periods: usize = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(60);
    for m in 0..2 {
        let fb = full_basis_gamma(&ops, &md.omega, &md.shapes, m, &all);
        let g1 = one_mode_coefficients(&ops, &md.shape(m)).gamma(md.omega[m]).all;
        let psi = md.shape(m);
        let w = md.omega[m];
        let t = 2.0 * std::f64::consts::PI / w;
        let spp = 400;
        let h = t / spp as f64;
        let run = |a: f64| {
            let x0 = &psi * a + &fb.x21 * (a * a / 2.0) + &fb.x22 * (a * a / 4.0);
            let mut ig = GenAlpha::new(&sys, &lin, GenAlphaOptions { rho_inf: 1.0, h, tol: 1e-12, atol: 1e-12, max_iter: 60, refresh_after: 4 }, 0.0, 0.0);
            ig.set_state(0.0, x0.as_slice(), &vec![0.0; sys.n]).unwrap();
            let mpsi = &lin.m * &psi;
            let mut q = Vec::with_capacity(periods * spp + 1);
            q.push(mpsi.dot(&x0));
            let t0 = std::time::Instant::now();
            for _ in 0..periods * spp {
                ig.step().unwrap();
                q.push(mpsi.as_slice().iter().zip(&ig.x).map(|(a, b)| a * b).sum());
            }
            let r = measure_periodic(&q, h);
            (r, ig.stats, t0.elapsed().as_secs_f64())
        };
        let (r0, _, _) = run(1e-5);
        let bias = r0.frequency - w;
        println!("mode {}: omega {:.6}, Gamma full {:+.4e}, one-mode {:+.4e}; numerical frequency bias {:+.2e}", m + 1, w, fb.gamma, g1, bias);
        // Amplitudes: small enough that the near-2:1 partners (ω3 ≈ 2ω1, ω7 ≈ 2ω2 in the case
        // study) stay detuned (coupling·a ≪ |ω_n − 2ω_m|), large enough to measure Γa².
        let amps: Vec<f64> = std::env::args().nth(2 + m).map(|s| s.split(',').map(|x| x.parse().unwrap()).collect()).unwrap_or(if m == 0 { vec![0.005, 0.01] } else { vec![0.0005, 0.001] });
        for a in amps {
            let (r, st, secs) = run(a);
            let meas = (r.frequency - w - bias) / (r.amplitude * r.amplitude);
            println!("  a = {:.4} (measured {:.4}): omega_nl {:.7}, (omega_nl - omega)/a^2 = {:+.4e} vs Gamma_full {:+.4e} ({:+.1}%), one-mode {:+.4e}; {} steps, {:.2} Newton it/step, {} refreshes, {:.2} s",
                a, r.amplitude, r.frequency - bias, meas, fb.gamma, 100.0 * (meas - fb.gamma) / fb.gamma.abs(), g1, st.steps, st.iterations as f64 / st.steps as f64, st.refreshes, secs);
        }
    }
}
