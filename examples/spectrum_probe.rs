//! Probe: sorted multiplier moduli against the monodromy steps (development; issue 20).
use roller_battery::harmonic::branch::{continue_branch, BranchOptions, StabilityMethod, Start};
use roller_battery::harmonic::model::{BatteryLoad, BatteryModel};
use roller_battery::harmonic::problem::Free;
use roller_battery::harmonic::residual::{Hb, Want};
use roller_battery::harmonic::stability::{eigenvalues, monodromy, MonodromyOptions, OrbitView};
use roller_battery::model::{Linear, Params, System};

fn main() {
    let a: Vec<f64> = std::env::args().skip(1).filter_map(|s| s.parse().ok()).collect();
    let w = a.first().copied().unwrap_or(0.735);
    let p = Params::default();
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    let model = BatteryModel::new(&sys, &lin, BatteryLoad::rollers(&sys));
    let h = 7;
    let hb = Hb::new(&model, h, 4 * h + 4, 1);
    let lambda = 8.27e-3;
    let o = BranchOptions { free: Free::Omega { lambda }, range: [w, w + 0.001], from_max: false, h_max: 0.1, max_steps: 3, stability: StabilityMethod::Off, detect_pd: false, max_amplitude: 1.5, tol: 1e-6, stop_at_pd: false };
    let br = continue_branch(&hb, &o, Start::Rest, &mut |_| true).unwrap();
    let pt = &br.points[0];
    let e = hb.eval(&pt.z, pt.big_omega, lambda, Want::default()).unwrap();
    let orb = OrbitView { h, q: &pt.z, u: &e.u, big_omega: pt.big_omega, lambda, nu: 1 };
    for s in [64usize, 128, 256, 512, 1024, 2048] {
        let mut m: Vec<f64> = eigenvalues(&monodromy(&model, &orb, &MonodromyOptions { steps: s, ..Default::default() }).unwrap()).unwrap().iter().map(|r| r.norm()).collect();
        m.sort_by(|a, b| b.total_cmp(a));
        let t: Vec<String> = m.iter().take(60).map(|v| format!("{v:.4}")).collect();
        println!("{s:5}: {}", t.join(" "));
    }
}
