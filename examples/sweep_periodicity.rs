//! How many points of the paper's sweep protocol (mode 1, Ω ∈ [0.30, 0.40], 60 points both
//! ways, 500 periods at T/40, λ = 8.27e−3, bilateral) the Poincaré verdict flags as not
//! T-periodic within 1 % (issue 26), and their largest d_1.
//! `cargo run --release --example sweep_periodicity -- [lambda] [periods]`
use roller_battery::integrator::sweep::{time_sweep, Direction, SweepOptions};
use roller_battery::modal::modal_analysis;
use roller_battery::model::{Linear, Params, System};

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let lambda: f64 = a.get(1).and_then(|s| s.parse().ok()).unwrap_or(8.27e-3);
    let periods: usize = a.get(2).and_then(|s| s.parse().ok()).unwrap_or(500);
    let sys = System::new(&Params::default()).unwrap();
    let lin = Linear::new(&sys);
    let psi = modal_analysis(&sys, &lin).unwrap().shape(0);
    let o = SweepOptions { omega: [0.30, 0.40], n: 60, direction: Direction::Both, periods, steps_per_period: 40, lambda, rho_inf: 0.8, measure_periods: 10, early_stop: None, mode: 0, frames_at: None, frame_samples: 0, modal_load: false };
    let r = time_sweep(&sys, &lin, &psi, &o, &mut |_| true).unwrap();
    for (name, pts) in [("up", &r.up), ("down", &r.down)] {
        let flagged: Vec<(f64, f64)> = pts.iter().filter(|q| q.periodicity.multiple != Some(1)).map(|q| (q.big_omega, q.periodicity.differences[0])).collect();
        let d1max = pts.iter().map(|q| q.periodicity.differences[0]).fold(0.0, f64::max);
        println!("{name}: {} of {} points not T-periodic within 1 % (largest d1 {d1max:.2e}): {:?}", flagged.len(), pts.len(), flagged.iter().map(|(w, d)| format!("{w:.4}: {d:.1e}")).collect::<Vec<_>>());
    }
}
