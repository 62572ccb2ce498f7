//! Probe: the force response at a fixed Ω used as a start (development; issue 20).
use roller_battery::harmonic::branch::{continue_branch, BranchOptions, StabilityMethod, Start};
use roller_battery::harmonic::model::{BatteryLoad, BatteryModel};
use roller_battery::harmonic::problem::Free;
use roller_battery::harmonic::residual::Hb;
use roller_battery::model::{Linear, Params, System};
fn main() {
    let a: Vec<f64> = std::env::args().skip(1).filter_map(|s| s.parse().ok()).collect();
    let w = a.first().copied().unwrap_or(0.68);
    let p = Params::default();
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    let model = BatteryModel::new(&sys, &lin, BatteryLoad::rollers(&sys));
    let hb = Hb::new(&model, 7, 32, 1);
    let l = 8.27e-3;
    let o = BranchOptions { free: Free::Lambda { big_omega: w }, range: [1e-3 * l, l], from_max: false, h_max: 0.1, max_steps: 2000, stability: StabilityMethod::Off, detect_pd: false, max_amplitude: 1.5, tol: 1e-6, stop_at_pd: false };
    match continue_branch(&hb, &o, Start::Rest, &mut |_| true) {
        Ok(b) => {
            println!("stop {:?}, {} points, steps {} rejected {}", b.stop, b.points.len(), b.steps, b.rejected);
            for p in b.points.iter().take(5).chain(b.points.iter().rev().take(3)) {
                println!("  λ {:.4e} |z| {:.3e} t_λ {:.3e}", p.lambda, p.z.iter().map(|v| v * v).sum::<f64>().sqrt(), p.tangent.last().unwrap());
            }
        }
        Err(e) => println!("error {e}"),
    }
}
