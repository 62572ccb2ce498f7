//! The points the determinant count makes undecided (`harmonic::stability`, "The determinant
//! count") on a window of the exact FRC with its Ω/2 branches (as `tests/stability.rs`): Ω, ν,
//! the largest multipliers, the sign of det ∂R/∂Q, whether the point is a located fold.
//! `cargo run --release --example count_window_probe -- [w0=0.68] [w1=0.78]`
use roller_battery::harmonic::branch::{continue_branch, jacobian_det_sign, BranchOptions, SpecialKind, StabilityMethod, Start};
use roller_battery::harmonic::model::{BatteryLoad, BatteryModel};
use roller_battery::harmonic::problem::Free;
use roller_battery::harmonic::residual::{Hb, Want};
use roller_battery::harmonic::stability::MonodromyOptions;
use roller_battery::harmonic::switching::follow_subharmonic;
use roller_battery::model::{Linear, Params, System};

fn main() {
    let a: Vec<f64> = std::env::args().skip(1).filter_map(|s| s.parse().ok()).collect();
    let window = [a.first().copied().unwrap_or(0.68), a.get(1).copied().unwrap_or(0.78)];
    let sys = System::new(&Params::default()).unwrap();
    let lin = Linear::new(&sys);
    let model = BatteryModel::new(&sys, &lin, BatteryLoad::rollers(&sys));
    let h = 7;
    let hb = Hb::new(&model, h, 4 * h + 4, 1);
    let hb2 = Hb::new(&model, 2 * h, 8 * h + 8, 2);
    let mo = MonodromyOptions::default();
    let o = BranchOptions { free: Free::Omega { lambda: 8.27e-3 }, range: window, from_max: false, h_max: 0.1, max_steps: 2000, stability: StabilityMethod::Monodromy(mo), detect_pd: true, max_amplitude: 1.5, tol: 1e-6, stop_at_pd: false };
    let b0 = continue_branch(&hb, &o, Start::Rest, &mut |_| true).unwrap();
    let mut brs = vec![b0.clone()];
    let o2 = BranchOptions { detect_pd: false, stability: StabilityMethod::Monodromy(MonodromyOptions { steps: 2 * mo.steps, max_steps: 2 * mo.max_steps, ..mo }), ..o };
    for pd in b0.special.iter().filter(|s| s.kind == SpecialKind::PD) {
        if let Ok(b) = follow_subharmonic(&hb, &hb2, &b0.points[pd.index], &o2, &mut |_| true) {
            brs.push(b);
        }
    }
    for b in &brs {
        let hh = if b.nu == 1 { &hb } else { &hb2 };
        let specials: Vec<(usize, SpecialKind)> = b.special.iter().map(|s| (s.index, s.kind)).collect();
        println!("branch ν {}: {} points, specials {:?}", b.nu, b.points.len(), specials);
        for (i, p) in b.points.iter().enumerate().filter(|(_, p)| p.conflict) {
            let e = hh.eval(&p.z, p.big_omega, p.lambda, Want { jac: true, ..Default::default() }).unwrap();
            let mut m = p.multipliers.clone();
            m.sort_by(|a, b| b.norm().total_cmp(&a.norm()));
            let top: Vec<String> = m.iter().take(3).map(|r| format!("{:.5}∠{:.3}", r.norm(), r.arg())).collect();
            println!("  {i:3} Ω {:.6} det {:+} steps {} ± {:.1e}: {}", p.big_omega, jacobian_det_sign(&e), p.stability_steps, p.multiplier_error.unwrap_or(0.0), top.join(" "));
        }
    }
}
