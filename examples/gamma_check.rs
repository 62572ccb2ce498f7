//! Independent check of the full-basis Γ (nonlinearity issue): free oscillation of the exact
//! (untruncated) model started on the asymptotic nonlinear mode, generalized-α with ρ∞ = 1 and
//! h = T/400, numerical period error removed by a reference run at a tiny amplitude
//! (`roller_battery::perturbation::check::BackboneCheck`).
//! `cargo run --release --example gamma_check -- [periods] [amps mode 1] [amps mode 2]`
use roller_battery::modal::modal_analysis;
use roller_battery::model::{Damping, Linear, Params, System};
use roller_battery::operators::Operators;
use roller_battery::perturbation::check::BackboneCheck;
use roller_battery::perturbation::{full_basis_gamma, one_mode_coefficients};

fn main() {
    let mut p = Params::default();
    p.damping = Damping::zero();
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    let md = modal_analysis(&sys, &lin).unwrap();
    let ops = Operators::new(&sys);
    let all: Vec<usize> = (0..sys.n).collect();
    let periods: usize = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(60);
    for m in 0..2 {
        let fb = full_basis_gamma(&ops, &md.omega, &md.shapes, m, &all);
        let g1 = one_mode_coefficients(&ops, &md.shape(m)).gamma(md.omega[m]).all;
        println!("mode {}: omega {:.6}, Gamma full {:+.4e}, one-mode {:+.4e}", m + 1, md.omega[m], fb.gamma, g1);
        // Amplitudes: small enough that the near-2:1 partners (ω3 ≈ 2ω1, ω7 ≈ 2ω2 in the case
        // study) stay detuned (coupling·a ≪ |ω_n − 2ω_m|), large enough to measure Γa².
        let amps: Vec<f64> = std::env::args()
            .nth(2 + m)
            .map(|s| s.split(',').map(|x| x.parse().unwrap()).collect())
            .unwrap_or(if m == 0 { vec![0.005, 0.01] } else { vec![0.0005, 0.001] });
        let psi = md.shape(m);
        let check = BackboneCheck { sys: &sys, lin: &lin, psi: &psi, omega: md.omega[m], fb: &fb };
        for a in amps {
            let t0 = std::time::Instant::now();
            match check.measured_gamma(a, periods, 400) {
                Ok((g, r, st)) => println!(
                    "  a = {:.4} (measured {:.4}): (omega_nl - omega)/a^2 = {:+.4e} vs Gamma_full {:+.4e} ({:+.1}%), one-mode {:+.4e}; {} steps, {:.2} Newton it/step, {:.2} s",
                    a, r.amplitude, g, fb.gamma, 100.0 * (g - fb.gamma) / fb.gamma.abs(), g1, st.steps, st.iterations as f64 / st.steps as f64, t0.elapsed().as_secs_f64()
                ),
                Err(e) => println!("  a = {a}: {e}"),
            }
        }
    }
}
