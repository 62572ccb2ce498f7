//! Stability of the unilateral harmonic balance against integration (issue 23): the mode-1 FRC
//! at the paper's load under unilateral contact with the default stops (H, N, located-monodromy
//! stability, `continue_branch` on `UnilateralBatteryModel`), then from up to K decided points
//! with contact loss per verdict the event-located generalized-α integration from the HB orbit
//! perturbed by ε (relative, every coordinate), P periods at T/SPP: the distance
//! d = |x(kT) − x_HB(0)|∞ / max|x_HB| at the last period end and its largest value. A stable
//! orbit stays (d stays near the HB truncation error), an unstable one leaves (d grows).
//! `cargo run --release --example stability_vs_integration -- [H] [N] [K] [P] [SPP] [eps] [omega_min] [omega_max]`
use roller_battery::harmonic::battery_unilateral::UnilateralBatteryModel;
use roller_battery::harmonic::branch::{continue_branch, BranchOptions, StabilityMethod, Start};
use roller_battery::harmonic::model::BatteryLoad;
use roller_battery::harmonic::outputs::{initial_state, state_at};
use roller_battery::harmonic::problem::Free;
use roller_battery::harmonic::residual::Hb;
use roller_battery::harmonic::stability::{MonodromyOptions, Verdict};
use roller_battery::harmonic::unilateral::lift_off_margin;
use roller_battery::integrator::{GenAlpha, GenAlphaOptions};
use roller_battery::model::params::{ContactLaw, Stops};
use roller_battery::model::{Linear, Params, System};

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let arg = |i: usize, d: f64| a.get(i).and_then(|s| s.parse().ok()).unwrap_or(d);
    let (h, n, k, periods, spp, eps) = (arg(1, 7.0) as usize, arg(2, 64.0) as usize, arg(3, 3.0) as usize, arg(4, 200.0) as usize, arg(5, 1024.0) as usize, arg(6, 1e-3));
    let lambda = 8.27e-3;
    let p = Params { contact: ContactLaw::Unilateral, stops: Stops::on(), ..Params::default() };
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    let model = UnilateralBatteryModel::new(&sys, &lin, BatteryLoad::rollers_in_phase());
    let hb = Hb::new(&model, h, n, 1);
    let o = BranchOptions {
        free: Free::Omega { lambda },
        range: [arg(7, 0.30), arg(8, 0.40)],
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
    println!("unilateral FRC (H {h}, N {n}, stops on, λ {lambda}): {} points, stop {:?}, {:.1} s", b.points.len(), b.stop, t0.elapsed().as_secs_f64());
    // decided points with contact loss (margin φ < 0), spread along the branch
    let lifted: Vec<usize> = (0..b.points.len()).filter(|&i| lift_off_margin(&hb, &b.points[i].z, b.points[i].big_omega, lambda).map_or(false, |m| m.0 < 0.0)).collect();
    let pick = |v: Verdict| -> Vec<usize> {
        let c: Vec<usize> = lifted.iter().copied().filter(|&i| b.points[i].verdict == Some(v)).collect();
        if c.len() <= k {
            c
        } else {
            (0..k).map(|j| c[j * (c.len() - 1) / (k - 1).max(1)]).collect()
        }
    };
    let (st, un) = (pick(Verdict::Stable), pick(Verdict::Unstable));
    println!("{} points with contact loss: {} stable, {} unstable, {} undecided", lifted.len(), lifted.iter().filter(|&&i| b.points[i].verdict == Some(Verdict::Stable)).count(), lifted.iter().filter(|&&i| b.points[i].verdict == Some(Verdict::Unstable)).count(), lifted.iter().filter(|&&i| b.points[i].verdict == Some(Verdict::Undecided)).count());
    for &i in st.iter().chain(&un) {
        let q = &b.points[i];
        let w = q.big_omega;
        let x = model.full_coefficients(&hb, &q.z, w, lambda).unwrap();
        let (x0, v0) = initial_state(h, &x, sys.n, w);
        // the largest |x| over the HB period (not at t = 0, where a component may cross zero)
        let scale = (0..64).map(|j| state_at(h, &x, sys.n, std::f64::consts::TAU * j as f64 / 64.0)).fold(0.0f64, |m, s| s.iter().fold(m, |m, v| m.max(v.abs())));
        let xp: Vec<f64> = x0.iter().enumerate().map(|(j, v)| v + eps * scale * if j % 2 == 0 { 1.0 } else { -1.0 }).collect();
        let per = 2.0 * std::f64::consts::PI / w;
        let go = GenAlphaOptions { rho_inf: 0.8, h: per / spp as f64, tol: 1e-10, atol: 1e-14, max_iter: 30, refresh_after: 5 };
        let mut ig = GenAlpha::new(&sys, &lin, go, lambda, w);
        ig.set_state(0.0, &xp, &v0).unwrap();
        let (mut dmax, mut d, mut first, mut fail) = (0.0f64, 0.0, 0.0, String::new());
        'run: for kk in 0..periods {
            for _ in 0..spp {
                if let Err(e) = ig.step() {
                    fail = format!(" ({e})");
                    break 'run;
                }
            }
            d = ig.x.iter().zip(&x0).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max) / scale;
            if kk == 0 {
                first = d;
            }
            dmax = dmax.max(d);
        }
        let margin = lift_off_margin(&hb, &q.z, w, lambda).map_or(f64::NAN, |m| m.0);
        println!(
            "Ω {w:.6} {:?} (max|ρ| {:.4} ± {:.1e}, margin φ {margin:.3e}): d after 1 period {first:.2e}, after {periods} {d:.2e}, largest {dmax:.2e}{fail}; {} switches",
            q.verdict.unwrap(),
            q.multipliers.iter().map(|r| r.norm()).fold(0.0, f64::max),
            q.multiplier_error.unwrap_or(f64::NAN),
            ig.stats.switches
        );
    }
}
