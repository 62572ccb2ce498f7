//! The points next to the lower fold of the default exact FRC: the largest multipliers (modulus
//! and angle) by Hill's method with `hh` harmonics (the harmonic balance's own count at hh = H)
//! against the generalized-α monodromy at 256 to 16384 steps per period (`harmonic::stability`,
//! "The determinant count"). Slow (Hill's method is dense: ~25 s a point at hh = 7).
//! `cargo run --release --example fold_hill_probe -- [first=83] [last=87] [hh=7]`
use roller_battery::api::{PeriodicOptions, BILATERAL_HARMONICS};
use roller_battery::harmonic::branch::{continue_branch, BranchOptions, StabilityMethod, Start};
use roller_battery::harmonic::model::{BatteryLoad, BatteryModel};
use roller_battery::harmonic::problem::Free;
use roller_battery::harmonic::residual::{Hb, Want};
use roller_battery::harmonic::stability::{hill_exponents, level_multipliers, multipliers_of, MonodromyOptions, OrbitView};
use roller_battery::model::{Linear, Params, System};
use nalgebra::Complex;

fn top(v: &[Complex<f64>]) -> String {
    let mut m: Vec<Complex<f64>> = v.to_vec();
    m.sort_by(|a, b| b.norm().total_cmp(&a.norm()));
    m.iter().take(4).map(|r| format!("{:.5}∠{:.4}", r.norm(), r.arg())).collect::<Vec<_>>().join(" ")
}

fn main() {
    let args: Vec<usize> = std::env::args().skip(1).filter_map(|s| s.parse().ok()).collect();
    let (i0, i1) = (args.first().copied().unwrap_or(83), args.get(1).copied().unwrap_or(87));
    let hh = args.get(2).copied().unwrap_or(7);
    let p = Params::default();
    let o = PeriodicOptions::default();
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    let model = BatteryModel::new(&sys, &lin, BatteryLoad::rollers_in_phase());
    let hb = Hb::new(&model, o.harmonics.unwrap_or(BILATERAL_HARMONICS), 4 * o.harmonics.unwrap_or(BILATERAL_HARMONICS) + 4, 1);
    let mo = MonodromyOptions { steps: o.stability_steps, rho_inf: 0.8, ..Default::default() };
    let bo = BranchOptions { free: Free::Omega { lambda: o.lambda }, range: o.omega, from_max: false, h_max: o.max_step, max_steps: o.max_steps,
        stability: StabilityMethod::Off, detect_pd: true, max_amplitude: o.max_angle, tol: 1e-6, stop_at_pd: false };
    let b = continue_branch(&hb, &bo, Start::Rest, &mut |_| true).expect("branch");
    for i in i0..=i1.min(b.points.len() - 1) {
        let pt = &b.points[i];
        let e = hb.eval(&pt.z, pt.big_omega, pt.lambda, Want::default()).unwrap();
        let orb = OrbitView { h: hb.basis.h, q: &pt.z, u: &e.u, big_omega: pt.big_omega, lambda: pt.lambda, nu: 1 };
        println!("{i:3} Ω {:.7} lp {:+.3e}", pt.big_omega, pt.tangent[pt.tangent.len() - 1]);
        let t = std::time::Instant::now();
        let ex = hill_exponents(&model, &orb, hh, 8 * hh + 8).unwrap();
        let period = 2.0 * std::f64::consts::PI / pt.big_omega;
        println!("   hill H={hh}: {}  ({:.1} s)", top(&multipliers_of(&ex, period)), t.elapsed().as_secs_f64());
        for n in [256usize, 1024, 4096, 16384] {
            let m = level_multipliers(&model, &orb, &mo, n).unwrap();
            println!("   {n:6}: {}", top(&m));
        }
    }
}
