//! Benchmark of the exact periodic responses (issue 16): one exact FRC of mode 1 over
//! Ω ∈ [0.30, 0.40] at λ = 8.27e−3 with stability (`periodicResponse` defaults: H = 7, Floquet
//! multipliers at every point), then, in the same run, the converged time sweep on a grid of as
//! many frequencies (T/320, 2000 periods per frequency: e^−10 of each transient left; up and
//! down at once on two threads), and the largest difference of the sweep's amplitudes to the
//! exact stable branch they lie on.
//! `cargo run --release --example bench_periodic -- [repeats=3] [sweep_points=0: as many as the
//! FRC] [periods=2000] [steps_per_period=320]`
use roller_battery::api::{periodic_response, PeriodicOptions};
use roller_battery::harmonic::branch::{continue_branch, BranchOptions, StabilityMethod, Start};
use roller_battery::harmonic::model::{BatteryLoad, BatteryModel};
use roller_battery::harmonic::outputs::full_coefficients;
use roller_battery::harmonic::problem::{solve_fixed, Free};
use roller_battery::harmonic::residual::Hb;
use roller_battery::harmonic::stability::MonodromyOptions;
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
    let folds: Vec<f64> = r.special_points.iter().filter(|s| s.branch == 0 && format!("{:?}", s.kind) == "LP").map(|s| s.big_omega).collect();
    // the exact solution at each sweep Ω: Newton at that Ω from the stable branch interval that
    // brackets it, the one nearest to the sweep's amplitude (the core branch gives the
    // coefficients; its points are those of the timed call)
    let model = BatteryModel::new(&sys, &lin, BatteryLoad::rollers_in_phase());
    let hb = Hb::new(&model, r.harmonics, r.samples, 1);
    let bo = BranchOptions { free: Free::Omega { lambda: o.lambda }, range: o.omega, from_max: false, h_max: o.max_step, max_steps: o.max_steps,
        stability: StabilityMethod::Monodromy(MonodromyOptions { steps: o.stability_steps, rho_inf: 0.8, ..Default::default() }), detect_pd: true, max_amplitude: o.max_angle, tol: 1e-6,
        stop_at_pd: false };
    let core = continue_branch(&hb, &bo, Start::Rest, &mut |_| true).expect("branch");
    let mpsi = &lin.m * md.shape(0);
    let amp = |z: &[f64], w: f64| -> f64 {
        let x = full_coefficients(&hb, z, w, o.lambda).unwrap();
        let n = sys.n;
        let p = |s: usize| (0..n).map(|i| mpsi[i] * x[s * n + i]).sum::<f64>();
        p(1).hypot(p(2))
    };
    let mut rows: Vec<(f64, f64, f64, f64, &str)> = Vec::new();
    for (pt, dir) in sw.up.iter().map(|p| (p, "up")).chain(sw.down.iter().map(|p| (p, "down"))) {
        let w = pt.big_omega;
        let mut best: Option<f64> = None;
        let cp = &core.points;
        for i in 0..cp.len() - 1 {
            let (w0, w1) = (cp[i].big_omega, cp[i + 1].big_omega);
            if (w0 - w) * (w1 - w) <= 0.0 && w0 != w1 && cp[i].stable == Some(true) && cp[i + 1].stable == Some(true) {
                let th = (w - w0) / (w1 - w0);
                let z0: Vec<f64> = cp[i].z.iter().zip(&cp[i + 1].z).map(|(a, b)| a + th * (b - a)).collect();
                if let Some(sol) = solve_fixed(&hb, &z0, w, o.lambda, 1e-10, 1e-12, 20) {
                    let a = amp(&sol.z, w);
                    if best.map_or(true, |x| (x - pt.modal_amplitude).abs() > (a - pt.modal_amplitude).abs()) {
                        best = Some(a);
                    }
                }
            }
        }
        if let Some(a) = best {
            let dfold = folds.iter().map(|f| (f - w).abs()).fold(f64::INFINITY, f64::min);
            rows.push(((pt.modal_amplitude - a) / a, w, pt.modal_amplitude, dfold, dir));
        }
    }
    rows.sort_by(|x, y| y.0.abs().total_cmp(&x.0.abs()));
    let within = |tol: f64| rows.iter().filter(|r| r.0.abs() <= tol).count();
    let far: Vec<_> = rows.iter().filter(|r| r.3 >= 2e-3).collect();
    println!(
        "sweep vs the exact stable solution at its Ω: {} points, {} within 0.5 %, {} within 2 %; largest {:.2} %; at least 2e-3 from a fold: {} points, largest {:.2} %",
        rows.len(),
        within(5e-3),
        within(2e-2),
        100.0 * rows.first().map_or(0.0, |r| r.0.abs()),
        far.len(),
        100.0 * far.first().map_or(0.0, |r| r.0.abs())
    );
    for r in rows.iter().take(5) {
        println!("  Omega {:.5} ({}): sweep {:.5}, {:+.2} % off the exact branch, {:.1e} from a fold", r.1, r.4, r.2, 100.0 * r.0, r.3);
    }
    println!("speed-up: {:.0}x (sweep time / exact FRC time, scaled to the same number of frequencies: {:.0}x)", ts / times[0], ts / times[0] * npts as f64 / ns as f64);
}
