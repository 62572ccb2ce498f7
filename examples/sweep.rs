//! Paper-protocol frequency sweep of mode 1 (λ = 8.27e-3): up and down, against the closed-form
//! FRC; prints timings (native).
//! `cargo run --release --example sweep -- [n] [periods] [early] [lambda] [rho_inf]`
//!
//! For timing and regression comparisons on a fixed parameter set (the defaults may change):
//! `SWEEP_PARAMS=file.json` reads the parameters from a JSON file (the `Params` serde form, as in
//! JS), `SWEEP_SAVE_PARAMS=file.json` writes the parameters used, and `SWEEP_OUT=file.json`
//! writes every sweep point (round-trip precision) for a comparison between code versions.
//! `SWEEP_FRAMES_AT=0.3623` records the states over the last period at the grid Ω nearest to it
//! in both sweeps (Fig. 6e–f from the time integration) and prints what they show.
//! `SWEEP_PARALLEL=1` runs the up and the down sweep at the same time on two threads (the down
//! sweep then starts from rest at Ω_max), as the page and `bench/sweep.mjs` do with two workers.
use roller_battery::api::{primary_resonance, Basis, PrimaryOptions};
use roller_battery::integrator::sweep::{time_sweep, time_sweep_parallel, Direction, SweepOptions};
use roller_battery::modal::modal_analysis;
use roller_battery::model::{Linear, Params, System};
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let n: usize = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(60);
    let periods: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(500);
    let early: Option<f64> = args.get(3).and_then(|s| s.parse().ok()).filter(|v: &f64| *v > 0.0);
    let lam: f64 = args.get(4).and_then(|s| s.parse().ok()).unwrap_or(8.27e-3);
    let p: Params = match std::env::var("SWEEP_PARAMS") {
        Ok(f) => serde_json::from_str(&std::fs::read_to_string(&f).expect("SWEEP_PARAMS: read")).expect("SWEEP_PARAMS: parse"),
        Err(_) => Params::default(),
    };
    if let Ok(f) = std::env::var("SWEEP_SAVE_PARAMS") {
        std::fs::write(&f, serde_json::to_string_pretty(&p).unwrap()).expect("SWEEP_SAVE_PARAMS: write");
    }
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    let md = modal_analysis(&sys, &lin).unwrap();
    let o = SweepOptions { omega: [0.30, 0.40], n, direction: Direction::Both, periods, steps_per_period: 40, lambda: lam, rho_inf: args.get(5).and_then(|s| s.parse().ok()).unwrap_or(0.8), measure_periods: 10, early_stop: early, mode: 0,
        frames_at: std::env::var("SWEEP_FRAMES_AT").ok().and_then(|s| s.parse().ok()), frame_samples: 24 };
    let t0 = Instant::now();
    let parallel = std::env::var("SWEEP_PARALLEL").is_ok_and(|s| s == "1");
    let r = if parallel { time_sweep_parallel(&sys, &lin, &md.shape(0), &o) } else { time_sweep(&sys, &lin, &md.shape(0), &o, &mut |_| true) }.unwrap();
    let secs = t0.elapsed().as_secs_f64();
    println!("sweep{}: {} + {} frequencies, {} periods each, {} steps, {:.2} Newton it/step, {} refreshes, {} half steps, {:.2} s, {:.0} steps/s",
        if parallel { " (up and down on two threads)" } else { "" },
        r.up.len(), r.down.len(), periods, r.steps, r.newton_iterations as f64 / r.steps as f64, r.refreshes, r.substeps, secs, r.steps as f64 / secs);
    let l = sys.scales.length;
    let refp = sys.reference_positions();
    for (dir, pts) in [("up", &r.up), ("down", &r.down)] {
        for q in pts.iter().filter(|q| !q.frames.is_empty()) {
            // e2 displacement range of P8 and the largest balancer rotation over the period
            let (mut lo, mut hi, mut th) = (f64::INFINITY, f64::NEG_INFINITY, 0.0f64);
            for x in &q.frames {
                let u = (sys.positions(x)[7][1] - refp[7][1]) * l;
                lo = lo.min(u);
                hi = hi.max(u);
                th = x[..7].iter().fold(th, |a, t| a.max(t.abs()));
            }
            println!("frames ({dir}) at Omega = {:.5}: a = {:.5}, {} states over the last period, P8 e2 in [{:.4e}, {:.4e}] m, max |theta| = {:.4} rad",
                q.big_omega, q.modal_amplitude, q.frames.len(), lo, hi, th);
        }
    }
    if let Ok(f) = std::env::var("SWEEP_OUT") {
        std::fs::write(&f, serde_json::to_string(&r).unwrap()).expect("SWEEP_OUT: write");
    }
    let frc = primary_resonance(&p, &PrimaryOptions { mode: 1, lambda: lam, xi: 1.0, sigma: [-0.08, 0.03], n: 4000, basis: Basis::Full, outputs: false }).unwrap();
    // closed-form stable amplitudes at Ω
    let stable_at = |w: f64| -> Vec<f64> {
        let mut v = vec![];
        for b in &frc.branches {
            for i in 1..b.big_omega.len() {
                if (b.big_omega[i - 1] - w) * (b.big_omega[i] - w) <= 0.0 && b.stable[i] {
                    let t = (w - b.big_omega[i - 1]) / (b.big_omega[i] - b.big_omega[i - 1]);
                    v.push(b.a[i - 1] + t * (b.a[i] - b.a[i - 1]));
                }
            }
        }
        v
    };
    println!("   Omega     a_up      a_down    asymptotic stable a");
    for i in 0..r.up.len() {
        let u = &r.up[i];
        let d = &r.down[r.down.len() - 1 - i];
        println!("{:8.5} {:9.5} {:9.5}  {:?}", u.big_omega, u.modal_amplitude, d.modal_amplitude, stable_at(u.big_omega).iter().map(|a| format!("{a:.5}")).collect::<Vec<_>>());
    }
}
