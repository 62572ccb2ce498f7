//! The largest multiplier moduli at the points next to the lower fold of the default exact FRC
//! at 256, 1024 and 4096 monodromy steps per period (whether the old per-point verdict there is
//! converged). `cargo run --release --example fold_verdict_probe -- [first=80] [last=88]`
use roller_battery::api::{PeriodicOptions, BILATERAL_HARMONICS};
use roller_battery::harmonic::branch::{continue_branch, BranchOptions, StabilityMethod, Start};
use roller_battery::harmonic::model::{BatteryLoad, BatteryModel};
use roller_battery::harmonic::problem::Free;
use roller_battery::harmonic::residual::{Hb, Want};
use roller_battery::harmonic::stability::{level_multipliers, MonodromyOptions, OrbitView};
use roller_battery::model::{Linear, Params, System};

fn main() {
    let args: Vec<usize> = std::env::args().skip(1).filter_map(|s| s.parse().ok()).collect();
    let (i0, i1) = (args.first().copied().unwrap_or(80), args.get(1).copied().unwrap_or(88));
    let p = Params::default();
    let o = PeriodicOptions::default();
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    let model = BatteryModel::new(&sys, &lin, BatteryLoad::rollers_in_phase());
    let hb = Hb::new(&model, o.harmonics.unwrap_or(BILATERAL_HARMONICS), 4 * o.harmonics.unwrap_or(BILATERAL_HARMONICS) + 4, 1);
    let mo = MonodromyOptions { steps: o.stability_steps, rho_inf: 0.8, ..Default::default() };
    let bo = BranchOptions { free: Free::Omega { lambda: o.lambda }, range: o.omega, from_max: false, h_max: o.max_step, max_steps: o.max_steps,
        stability: StabilityMethod::Monodromy(mo), detect_pd: true, max_amplitude: o.max_angle, tol: 1e-6, stop_at_pd: false };
    let b = continue_branch(&hb, &bo, Start::Rest, &mut |_| true).expect("branch");
    println!("{} points, samples {}", b.points.len(), hb.basis.h);
    for i in i0..=i1.min(b.points.len() - 1) {
        let pt = &b.points[i];
        let e = hb.eval(&pt.z, pt.big_omega, pt.lambda, Want::default()).unwrap();
        let orb = OrbitView { h: hb.basis.h, q: &pt.z, u: &e.u, big_omega: pt.big_omega, lambda: pt.lambda, nu: 1 };
        let mut line = format!("{i:3} Ω {:.6} lp {:+.3e} verdict {:?}:", pt.big_omega, pt.tangent[pt.tangent.len() - 1], pt.verdict);
        for n in [256, 1024, 4096] {
            let mut m: Vec<f64> = level_multipliers(&model, &orb, &mo, n).unwrap().iter().map(|r| r.norm()).collect();
            m.sort_by(|a, b| b.total_cmp(a));
            line += &format!("  {n}: {:.5} {:.5} {:.5}", m[0], m[1], m[2]);
        }
        println!("{line}");
    }
}
