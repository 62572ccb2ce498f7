//! Cross-check of the 2:1 internal resonance (paper §5.2.2) with the exact model: time
//! integration (generalized-α) of the full equations of motion at Ω = ω3 + σ1 and λ = k·λ*,
//! from rest plus a small seed in mode 1, against the closed-form / continuation amplitudes.
//! `cargo run --release --example internal_check -- [sigma1=0.018] [k=2] [xi=1] [periods=1600] [spp=40]`
//! (ξ scales every damping coefficient of the model.) Prints the modal amplitudes a_1 (at Ω/2)
//! and a_3 (at Ω) per block of 40 periods.
use roller_battery::integrator::generalized_alpha::{GenAlpha, GenAlphaOptions};
use roller_battery::modal::modal_analysis;
use roller_battery::model::{Linear, Params, System};
use roller_battery::operators::Operators;
use roller_battery::perturbation::two_to_one::{Excited, PairData, TwoToOne};
use std::time::Instant;

fn main() {
    let a: Vec<f64> = std::env::args().skip(1).map(|s| s.parse().expect("number")).collect();
    let sigma1 = a.first().copied().unwrap_or(0.018);
    let k = a.get(1).copied().unwrap_or(2.0);
    let xi = a.get(2).copied().unwrap_or(1.0);
    let periods = a.get(3).copied().unwrap_or(1600.0) as usize;
    let spp = a.get(4).copied().unwrap_or(40.0) as usize;
    let mut p = Params::default();
    let d = &mut p.damping;
    d.theta_a.iter_mut().for_each(|v| *v *= xi);
    d.theta_b.iter_mut().for_each(|v| *v *= xi);
    d.theta_c *= xi;
    d.cable *= xi;
    d.beam *= xi;
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    let modal = modal_analysis(&sys, &lin).unwrap();
    let ops = Operators::new(&sys);
    let (m, n) = (0, 2);
    let sigma2 = modal.omega[n] - 2.0 * modal.omega[m];
    let pair = PairData::new(&ops, &modal.omega, &modal.shapes, &lin.c, &lin.f0, m, n, sigma2);
    let (pm, pn) = (modal.shape(m), modal.shape(n));
    let t0 = TwoToOne { pair, excited: Excited::N, lambda: 1.0, sigma1, xi: 1.0 };
    let lam_star = t0.saturation().unwrap().lambda_star;
    let lambda = k * lam_star;
    let sat = TwoToOne { lambda, ..t0 }.saturation().unwrap();
    let big_omega = modal.omega[n] + sigma1;
    println!("σ2 = {sigma2:.5}, σ1 = {sigma1}, Ω = {big_omega:.5}, ξ = {xi}: λ* = {lam_star:.4e}, λ = {lambda:.4e}");
    println!("asymptotics: single-mode a3 = {:.4e}; two-mode a3* = {:.4e}, a1 = {:?}", sat.an_single_mode, sat.an_saturated, sat.am_two_mode);
    let nl = roller_battery::api::nonlinearity(&p, &roller_battery::api::NonlinearityOptions { modes: vec![1, 3] }).unwrap();
    println!("full-basis Γ1 = {:.4e}, Γ3 = {:.4e}: cubic shifts Γ3 a3*² = {:.3e}, Γ1 a1² = {:.3e} vs damping ½C = {:.3e}, {:.3e}",
        nl.modes[0].gamma_full, nl.modes[1].gamma_full,
        nl.modes[1].gamma_full * sat.an_saturated.powi(2), nl.modes[0].gamma_full * sat.am_two_mode.last().copied().unwrap_or(0.0).powi(2),
        0.5 * pair.damping_m, 0.5 * pair.damping_n);
    let h = 2.0 * std::f64::consts::PI / big_omega / spp as f64;
    let opt = GenAlphaOptions { rho_inf: 0.8, h, tol: 1e-9, atol: 1e-13, max_iter: 30, refresh_after: 5 };
    let mut ig = GenAlpha::new(&sys, &lin, opt, lambda, big_omega);
    let seed = 1e-3 * sat.an_saturated;
    let x0: Vec<f64> = pm.iter().map(|v| v * seed).collect();
    ig.set_state(0.0, &x0, &vec![0.0; sys.n]).unwrap();
    let (mpm, mpn) = (&lin.m * &pm, &lin.m * &pn);
    let block = std::env::var("BLOCK").ok().and_then(|s| s.parse().ok()).unwrap_or(40);
    let start = Instant::now();
    let mut done = 0;
    while done < periods {
        let (mut c1, mut s1, mut c3, mut s3) = (0.0, 0.0, 0.0, 0.0);
        for _ in 0..block * spp {
            if let Err(e) = ig.step() {
                println!("integration stopped at period {done}: {e:?}");
                return;
            }
            let q1: f64 = mpm.iter().zip(&ig.x).map(|(a, b)| a * b).sum();
            let q3: f64 = mpn.iter().zip(&ig.x).map(|(a, b)| a * b).sum();
            let (sh, ch) = (0.5 * big_omega * ig.t).sin_cos();
            let (sf, cf) = (big_omega * ig.t).sin_cos();
            c1 += q1 * ch;
            s1 += q1 * sh;
            c3 += q3 * cf;
            s3 += q3 * sf;
        }
        done += block;
        let nn = (block * spp) as f64;
        let (a1, a3) = (2.0 * c1.hypot(s1) / nn, 2.0 * c3.hypot(s3) / nn);
        println!("periods {done:5}: a1 = {a1:.4e}, a3 = {a3:.4e}");
    }
    let s = start.elapsed().as_secs_f64();
    println!("{} steps in {s:.1} s ({:.0} steps/s), {} Newton iterations", ig.stats.steps, ig.stats.steps as f64 / s, ig.stats.iterations);
}
