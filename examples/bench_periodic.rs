//! Benchmark of the exact periodic responses (issue 16): one exact FRC of mode 1 over
//! Ω ∈ [0.30, 0.40] at λ = 8.27e−3 with stability (`periodicResponse` defaults: H = 7, Floquet
//! multipliers at every point), then, in the same run, the converged time sweep on a grid of as
//! many frequencies (T/320, 2000 periods per frequency: e^−10 of each transient left; up and
//! down at once on two threads), and the largest difference of the sweep's amplitudes to the
//! exact stable branch they lie on.
//! `cargo run --release --example bench_periodic -- [repeats=3] [sweep_points=0: as many as the
//! FRC] [periods=2000] [steps_per_period=320]`
use roller_battery::api::{periodic_response, PeriodicOptions};
use roller_battery::integrator::sweep::{time_sweep_parallel, Direction, SweepOptions};
use roller_battery::modal::modal_analysis;
use roller_battery::model::{Linear, Params, System};
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let reps: usize = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(3);
    let p = Params::default();
    let o = PeriodicOptions::default();
    let mut times = Vec::new();
    let mut r = None;
    for _ in 0..reps.max(1) {
        let t0 = Instant::now();
        r = Some(periodic_response(&p, &o, &mut |_| true).expect("periodicResponse"));
        times.push(t0.elapsed().as_secs_f64());
    }
    let r = r.unwrap();
    times.sort_by(|a, b| a.total_cmp(b));
    let b = &r.branches[0];
    let npts = b.big_omega.len();
    println!(
        "exact FRC (H = {}, {} points, stability at every point, {} special points, {} Jacobians): min {:.3} s, median {:.3} s over {} runs",
        r.harmonics,
        npts,
        r.special_points.len(),
        b.jacobians,
        times[0],
        times[times.len() / 2],
        times.len()
    );
    let ns: usize = args.get(2).and_then(|s| s.parse().ok()).filter(|&n: &usize| n > 0).unwrap_or(npts);
    let periods: usize = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(2000);
    let spp: usize = args.get(4).and_then(|s| s.parse().ok()).unwrap_or(320);
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    let md = modal_analysis(&sys, &lin).unwrap();
    let so = SweepOptions { omega: [0.30, 0.40], n: ns, direction: Direction::Both, periods, steps_per_period: spp, lambda: o.lambda, rho_inf: 0.8, measure_periods: 10, early_stop: None, mode: 0, frames_at: None, frame_samples: 0, modal_load: false };
    let t0 = Instant::now();
    let sw = time_sweep_parallel(&sys, &lin, &md.shape(0), &so).expect("sweep");
    let ts = t0.elapsed().as_secs_f64();
    println!("converged sweep ({ns} + {ns} frequencies, {periods} periods, T/{spp}, up and down on two threads): {:.1} s, {} steps", ts, sw.steps);
    // each sweep point against the nearest exact stable amplitude at its Ω (interpolated on the
    // stable stretches of the exact branch)
    let mut worst: f64 = 0.0;
    let mut n_cmp = 0;
    for pt in sw.up.iter().chain(&sw.down) {
        let w = pt.big_omega;
        let mut best: Option<f64> = None;
        for i in 0..npts - 1 {
            let (w0, w1) = (b.big_omega[i], b.big_omega[i + 1]);
            if (w0 - w) * (w1 - w) <= 0.0 && w0 != w1 && b.stable[i] == Some(true) && b.stable[i + 1] == Some(true) {
                let a = b.amplitude[i] + (w - w0) / (w1 - w0) * (b.amplitude[i + 1] - b.amplitude[i]);
                if best.map_or(true, |x| (x - pt.modal_amplitude).abs() > (a - pt.modal_amplitude).abs()) {
                    best = Some(a);
                }
            }
        }
        if let Some(a) = best {
            worst = worst.max(((pt.modal_amplitude - a) / a).abs());
            n_cmp += 1;
        }
    }
    println!("sweep vs exact stable branch: {n_cmp} points, largest difference {:.3} % (interpolated between exact points)", 100.0 * worst);
    println!("speed-up: {:.0}x (sweep time / exact FRC time, scaled to the same number of frequencies: {:.0}x)", ts / times[0], ts / times[0] * npts as f64 / ns as f64);
}
