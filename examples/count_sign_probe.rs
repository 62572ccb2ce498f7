//! The determinant count along branches (`harmonic::stability`, "The determinant count"): per
//! point the sign of det ∂R/∂Q times (−1)^r, r the real multipliers beyond +1 (`+`/`-`; `p`/`m`
//! where a multiplier lies within 0.05 of +1), and the verdict below it (S, U, ? undecided), on
//! the default exact FRC and the forced Duffing branches at H = 1 and H = 7.
//! `cargo run --release --example count_sign_probe`
use roller_battery::api::{PeriodicOptions, BILATERAL_HARMONICS};
use roller_battery::harmonic::branch::{continue_branch, normalized_det, BranchOptions, StabilityMethod, Start, HbBranch};
use roller_battery::harmonic::model::{BatteryLoad, BatteryModel, HbModel};
use roller_battery::harmonic::problem::Free;
use roller_battery::harmonic::residual::{Hb, Want};
use roller_battery::harmonic::stability::MonodromyOptions;
use roller_battery::model::{Linear, Params, System};
use roller_battery::samples::ForcedDuffing;

fn report<M: HbModel + ?Sized>(name: &str, hb: &Hb<M>, b: &HbBranch) {
    let mut s = String::new();
    for p in &b.points {
        let e = hb.eval(&p.z, p.big_omega, p.lambda, Want { jac: true, ..Default::default() }).unwrap();
        let d = normalized_det(e.jac.unwrap());
        let odd = p.multipliers.iter().filter(|r| r.im == 0.0 && r.re > 1.0).count() % 2 == 1;
        let near = p.multipliers.iter().map(|r| (r - 1.0).norm()).fold(f64::INFINITY, f64::min);
        let sig = d.signum() * if odd { -1.0 } else { 1.0 };
        s += if near < 0.05 { if sig > 0.0 { "p" } else { "m" } } else if sig > 0.0 { "+" } else { "-" };
    }
    println!("{name}: {s}");
    let v: String = b.points.iter().map(|p| match p.verdict { Some(roller_battery::harmonic::stability::Verdict::Stable) => 'S', Some(roller_battery::harmonic::stability::Verdict::Unstable) => 'U', Some(_) => '?', None => '.' }).collect();
    println!("{:w$}  {v}", "", w = name.len());
}

fn main() {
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
    report("battery H7", &hb, &b);
    let duf = ForcedDuffing { omega: 1.0, c: 0.05, k3: 1.0 };
    for (h, steps) in [(1usize, 128usize), (7, 512)] {
        let hb = Hb::new(&duf, h, 64, 1);
        let bo = BranchOptions { free: Free::Omega { lambda: 0.1 }, range: [0.5, 2.0], from_max: false, h_max: 0.05, max_steps: 2000,
            stability: StabilityMethod::Monodromy(MonodromyOptions { steps, ..Default::default() }), detect_pd: false, max_amplitude: 100.0, tol: 1e-10, stop_at_pd: false };
        let b = continue_branch(&hb, &bo, Start::Rest, &mut |_| true).expect("branch");
        report(&format!("duffing H{h}"), &hb, &b);
    }
}
