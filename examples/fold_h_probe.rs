//! The folds (LP) of the default exact FRC with H harmonics (no stability, Newton tolerance
//! 1e−9): the lower fold at Ω = 0.3490637 with H = 7, 0.3490319 with H = 11 and 15
//! (`harmonic::stability`, "The determinant count").
//! `cargo run --release --example fold_h_probe -- 7 9 11 15`
use roller_battery::api::PeriodicOptions;
use roller_battery::harmonic::branch::{continue_branch, BranchOptions, SpecialKind, StabilityMethod, Start};
use roller_battery::harmonic::model::{BatteryLoad, BatteryModel};
use roller_battery::harmonic::problem::Free;
use roller_battery::model::{Linear, Params, System};
use roller_battery::harmonic::residual::Hb;

fn main() {
    let hs: Vec<usize> = std::env::args().skip(1).filter_map(|s| s.parse().ok()).collect();
    let p = Params::default();
    let o = PeriodicOptions::default();
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    let model = BatteryModel::new(&sys, &lin, BatteryLoad::rollers_in_phase());
    for h in hs {
        let t = std::time::Instant::now();
        let hb = Hb::new(&model, h, 4 * h + 4, 1);
        let bo = BranchOptions { free: Free::Omega { lambda: o.lambda }, range: o.omega, from_max: false, h_max: o.max_step, max_steps: 4 * o.max_steps,
            stability: StabilityMethod::Off, detect_pd: false, max_amplitude: o.max_angle, tol: 1e-9, stop_at_pd: false };
        let b = continue_branch(&hb, &bo, Start::Rest, &mut |_| true).expect("branch");
        let lps: Vec<String> = b.special.iter().filter(|s| s.kind == SpecialKind::LP).map(|s| format!("{:.8}", b.points[s.index].big_omega)).collect();
        println!("H {h}: {} points, LP at Ω {:?} ({:.1} s)", b.points.len(), lps, t.elapsed().as_secs_f64());
    }
}
