//! The unilateral battery with end stops beyond the lower branch's fold: the generalized-α
//! integration (event-located, stops on) from the bilateral lower-branch orbit, its last period
//! fitted by H harmonics, then refined by the harmonic balance of `UnilateralBatteryModel` (the
//! same stops) with the damped Newton; amplitudes compared.
//! `cargo run --release --example battery_unilateral_stops -- [omega] [periods] [H] [N] [spp]`
use roller_battery::harmonic::battery_unilateral::UnilateralBatteryModel;
use roller_battery::harmonic::convergence::harmonic_amplitude;
use roller_battery::harmonic::damped_newton::solve_damped;
use roller_battery::harmonic::model::{BatteryLoad, HbModel};
use roller_battery::harmonic::outputs::initial_state;
use roller_battery::harmonic::residual::Hb;
use roller_battery::harmonic::unilateral::lift_off_margin;
use roller_battery::integrator::{GenAlpha, GenAlphaOptions};
use roller_battery::model::params::{ContactLaw, Stops};
use roller_battery::model::{Linear, Params, System};

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let arg = |i: usize, d: f64| a.get(i).and_then(|s| s.parse().ok()).unwrap_or(d);
    let (w, periods, h, n, spp) = (arg(1, 0.36), arg(2, 400.0) as usize, arg(3, 35.0) as usize, arg(4, 1024.0) as usize, arg(5, 1024.0) as usize);
    let lambda = 8.27e-3;
    let mut p = Params::default();
    p.contact = ContactLaw::Unilateral;
    p.stops = Stops::on();
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    let model = UnilateralBatteryModel::new(&sys, &lin, BatteryLoad::rollers_in_phase());
    let hb = Hb::new(&model, h, n, 1);
    // start: the bilateral linear-ish orbit at Ω from rest (damped Newton, bilateral contact)
    let mut pb = Params::default();
    pb.stops = Stops::on();
    let sysb = System::new(&pb).unwrap();
    let linb = Linear::new(&sysb);
    let mb = UnilateralBatteryModel::new(&sysb, &linb, BatteryLoad::rollers_in_phase());
    let hbb = Hb::new(&mb, h, n, 1);
    let mut z = vec![0.0; hbb.dim()];
    let mut ww = 0.30;
    while ww < w - 1e-12 {
        ww = (ww + 0.005).min(w);
        z = solve_damped(&hbb, &z, ww, lambda, 1e-11, 1e-10, 1e-12, 100).expect("bilateral").z;
    }
    let x = mb.full_coefficients(&hbb, &z, w, lambda).unwrap();
    println!("bilateral HB at Ω {w}: a1(θC) {:.5e}, φ {:?}", harmonic_amplitude(&z, model.nq(), 1, 6), lift_off_margin(&hbb, &z, w, lambda));
    let (x0, v0) = initial_state(h, &x, sys.n, w);
    let per = 2.0 * std::f64::consts::PI / w;
    let go = GenAlphaOptions { rho_inf: 0.8, h: per / spp as f64, tol: 1e-10, atol: 1e-14, max_iter: 30, refresh_after: 5 };
    let mut ig = GenAlpha::new(&sys, &lin, go, lambda, w);
    ig.set_state(0.0, &x0, &v0).unwrap();
    let t0 = std::time::Instant::now();
    let nn = sys.n;
    let mut last = vec![0.0; (2 * h + 1) * nn];
    let mut prev_end: Vec<f64> = x0.clone();
    for per_i in 0..periods {
        let fit = per_i + 1 == periods;
        if fit {
            last.iter_mut().for_each(|v| *v = 0.0);
        }
        for _ in 0..spp {
            if let Err(e) = ig.step() {
                println!("integration: {e}");
                return;
            }
            if fit {
                let tau = w * ig.t;
                for i in 0..nn {
                    last[i] += ig.x[i] / spp as f64;
                }
                for k in 1..=h {
                    let (s, c) = (k as f64 * tau).sin_cos();
                    for i in 0..nn {
                        last[(2 * k - 1) * nn + i] += 2.0 * ig.x[i] * c / spp as f64;
                        last[2 * k * nn + i] += 2.0 * ig.x[i] * s / spp as f64;
                    }
                }
            }
        }
        if per_i % 50 == 49 || fit {
            let d = ig.x.iter().zip(&prev_end).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
            let amax = (0..7).map(|k| ig.x[k].abs()).fold(0.0, f64::max);
            println!("period {}: |x(T) − x(0)| over the last period {d:.3e}, max|θ| now {amax:.4}", per_i + 1);
        }
        prev_end = ig.x.clone();
    }
    let zi = model.q_from_full(&last);
    let a_int = harmonic_amplitude(&zi, model.nq(), 1, 6);
    println!("integration {:.1} s: a1(θC) {a_int:.5e}, events {:?}", t0.elapsed().as_secs_f64(), ig.stats);
    let t1 = std::time::Instant::now();
    match solve_damped(&hb, &zi, w, lambda, 1e-11, 1e-10, 1e-12, 100) {
        Some(s) => {
            let a_hb = harmonic_amplitude(&s.z, model.nq(), 1, 6);
            let maxang = (0..7).map(|k| harmonic_amplitude(&s.z, model.nq(), 1, k)).fold(0.0, f64::max);
            println!("HB (H {h}, N {n}) from the fitted period: {} iterations, {:.1} s, a1(θC) {a_hb:.5e} (rel to integration {:.2e}), largest a1(θ) {maxang:.4}, φ {:?}", s.iterations, t1.elapsed().as_secs_f64(), (a_hb - a_int).abs() / a_int, lift_off_margin(&hb, &s.z, w, lambda));
        }
        None => println!("HB from the fitted period: damped Newton fails ({:.1} s)", t1.elapsed().as_secs_f64()),
    }
}
