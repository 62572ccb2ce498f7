//! The unilateral battery with end stops at Ω = 0.35 beyond the lower branch's lift-off load
//! (λ ≈ 9.967e−3, issue 26): the force response by the unilateral harmonic balance
//! (`continue_branch` on `UnilateralBatteryModel`, located-monodromy stability, lift-off special
//! points), then the generalized-α integration (event-located, the same stops) from the HB
//! orbit at the last λ, its last period's first harmonic of θC against HB's.
//! `cargo run --release --example unilateral_stops_hb -- [lambda] [H] [N] [periods] [spp] [omega]`
use roller_battery::harmonic::battery_unilateral::UnilateralBatteryModel;
use roller_battery::harmonic::branch::{continue_branch, BranchOptions, StabilityMethod, Start};
use roller_battery::harmonic::convergence::harmonic_amplitude;
use roller_battery::harmonic::model::{BatteryLoad, HbModel};
use roller_battery::harmonic::outputs::initial_state;
use roller_battery::harmonic::problem::Free;
use roller_battery::harmonic::residual::Hb;
use roller_battery::harmonic::stability::MonodromyOptions;
use roller_battery::harmonic::unilateral::lift_off_margin;
use roller_battery::integrator::{GenAlpha, GenAlphaOptions};
use roller_battery::model::params::{ContactLaw, Stops};
use roller_battery::model::{Linear, Params, System};

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let arg = |i: usize, d: f64| a.get(i).and_then(|s| s.parse().ok()).unwrap_or(d);
    let (lambda, h, n, periods, spp, w) = (arg(1, 1.01 * 9.967e-3), arg(2, 21.0) as usize, arg(3, 512.0) as usize, arg(4, 300.0) as usize, arg(5, 512.0) as usize, arg(6, 0.35));
    let mut p = Params::default();
    p.contact = ContactLaw::Unilateral;
    p.stops = Stops::on();
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    let model = UnilateralBatteryModel::new(&sys, &lin, BatteryLoad::rollers_in_phase());
    let hb = Hb::new(&model, h, n, 1);
    let o = BranchOptions {
        free: Free::Lambda { big_omega: w },
        range: [1e-4, lambda],
        from_max: false,
        h_max: 0.05,
        max_steps: 400,
        stability: StabilityMethod::Monodromy(MonodromyOptions::default()),
        detect_pd: true,
        max_amplitude: 1.5,
        tol: 1e-6,
        stop_at_pd: false,
    };
    let t0 = std::time::Instant::now();
    let b = continue_branch(&hb, &o, Start::Rest, &mut |_| true).expect("branch");
    println!("force response at Ω {w} (H {h}, N {n}, stops on): {} points, {} steps ({} rejected), stop {:?}, {:.1} s", b.points.len(), b.steps, b.rejected, b.stop, t0.elapsed().as_secs_f64());
    for s in &b.special {
        let q = &b.points[s.index];
        println!("  {:?} at λ {:.6e} (roller {:?}) a1(θC) {:.5e}", s.kind, q.lambda, s.contact.map(|c| c + 1), harmonic_amplitude(&q.z, model.nq(), 1, 6));
    }
    let last = b.points.last().unwrap();
    for q in b.points.iter().rev().take(4) {
        println!("  λ {:.6e}: a1(θC) {:.5e}, φ {:.3e}, max|ρ| {:.5} ± {:.1e} {:?}", q.lambda, harmonic_amplitude(&q.z, model.nq(), 1, 6), lift_off_margin(&hb, &q.z, w, q.lambda).map_or(f64::NAN, |m| m.0), q.multipliers.iter().map(|r| r.norm()).fold(0.0, f64::max), q.multiplier_error.unwrap_or(f64::NAN), q.verdict);
    }
    let l = last.lambda;
    let a_hb = harmonic_amplitude(&last.z, model.nq(), 1, 6);
    let x = model.full_coefficients(&hb, &last.z, w, l).unwrap();
    let (x0, v0) = initial_state(h, &x, sys.n, w);
    let per = 2.0 * std::f64::consts::PI / w;
    let go = GenAlphaOptions { rho_inf: 0.8, h: per / spp as f64, tol: 1e-10, atol: 1e-14, max_iter: 30, refresh_after: 5 };
    let mut ig = GenAlpha::new(&sys, &lin, go, l, w);
    ig.set_state(0.0, &x0, &v0).unwrap();
    let t1 = std::time::Instant::now();
    let nn = sys.n;
    let mut fitted = vec![0.0; (2 * h + 1) * nn];
    for per_i in 0..periods {
        let fit = per_i + 1 == periods;
        for _ in 0..spp {
            if let Err(e) = ig.step() {
                println!("integration: {e}");
                return;
            }
            if fit {
                let tau = w * ig.t;
                for k in 1..=h {
                    let (s, c) = (k as f64 * tau).sin_cos();
                    for i in 0..nn {
                        fitted[(2 * k - 1) * nn + i] += 2.0 * ig.x[i] * c / spp as f64;
                        fitted[2 * k * nn + i] += 2.0 * ig.x[i] * s / spp as f64;
                    }
                }
            }
        }
        if per_i % 100 == 99 || fit {
            let amax = (0..7).map(|k| ig.x[k].abs()).fold(0.0, f64::max);
            println!("period {}: max|θ| now {amax:.4}", per_i + 1);
        }
    }
    let zi = model.q_from_full(&fitted);
    let a_int = harmonic_amplitude(&zi, model.nq(), 1, 6);
    println!("integration {periods} periods at T/{spp} ({:.1} s): a1(θC) {a_int:.5e} against HB {a_hb:.5e} at λ {l:.6e}: relative {:.2e}; events {:?}", t1.elapsed().as_secs_f64(), (a_hb - a_int).abs() / a_int, ig.stats);
}
