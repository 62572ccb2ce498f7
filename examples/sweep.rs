//! Paper-protocol frequency sweep of mode 1 (λ = 8.27e-3): up and down, against the closed-form
//! FRC; prints timings (native).
//! `cargo run --release --example sweep -- [n] [periods] [early] [lambda] [rho_inf] [steps_per_period]`
//!
//! For timing and regression comparisons on a fixed parameter set (the defaults may change):
//! `SWEEP_PARAMS=file.json` reads the parameters from a JSON file (the `Params` serde form, as in
//! JS), `SWEEP_SAVE_PARAMS=file.json` writes the parameters used, and `SWEEP_OUT=file.json`
//! writes every sweep point (round-trip precision) for a comparison between code versions.
//! `SWEEP_FRAMES_AT=0.3623` records the states over the last period at the grid Ω nearest to it
//! in both sweeps (Fig. 6e–f from the time integration) and prints what they show.
//! `SWEEP_RANGE=0.354,0.372` sets the Ω range (default 0.30,0.40) and `SWEEP_DIRECTION=up|down`
//! one direction (default both).
//! `SWEEP_MODAL_LOAD=1` applies the load to mode 1 only (`λ cos Ωt M0 ψ1 ψ1ᵀ f0`), the forcing
//! of the single-mode theory, instead of at the rollers.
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
    let range: [f64; 2] = std::env::var("SWEEP_RANGE").ok().map_or([0.30, 0.40], |s| {
        let v: Vec<f64> = s.split(',').map(|t| t.trim().parse().expect("SWEEP_RANGE: two numbers, e.g. 0.354,0.372")).collect();
        [v[0], v[1]]
    });
    let direction = match std::env::var("SWEEP_DIRECTION").as_deref() {
        Ok("up") => Direction::Up,
        Ok("down") => Direction::Down,
        _ => Direction::Both,
    };
    let o = SweepOptions { omega: range, n, direction, periods, steps_per_period: args.get(6).and_then(|s| s.parse().ok()).unwrap_or(40), lambda: lam, rho_inf: args.get(5).and_then(|s| s.parse().ok()).unwrap_or(0.8), measure_periods: 10, early_stop: early, mode: 0,
        frames_at: std::env::var("SWEEP_FRAMES_AT").ok().and_then(|s| s.parse().ok()), frame_samples: 24,
        modal_load: std::env::var("SWEEP_MODAL_LOAD").is_ok_and(|s| s == "1") };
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
    let frc = primary_resonance(&p, &PrimaryOptions { mode: 1, lambda: lam, force_kn: None, profile_mm: None, xi: 1.0, sigma: [-0.08, 0.03], n: 4000, basis: Basis::Full, outputs: false }).unwrap();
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
    // the linear single-mode oscillator q̈ + C q̇ + ω² q = F cos Ωt exactly (no detuning
    // approximation): what the sweep should give at small amplitude, off resonance
    let md1 = &frc.modulation;
    let linear = |w: f64| md1.force / ((md1.omega * md1.omega - w * w).powi(2) + (md1.damping * w).powi(2)).sqrt();
    println!("   Omega      a_up     a_down    linear a  asymptotic stable a");
    let mut rows = vec![];
    for i in 0..r.up.len().max(r.down.len()) {
        let u = r.up.get(i);
        let d = r.down.len().checked_sub(1 + i).and_then(|j| r.down.get(j));
        let w = u.or(d).unwrap().big_omega;
        let f = |q: Option<&roller_battery::integrator::sweep::SweepPoint>| q.map_or("         -".into(), |q| format!("{:10.4e}", q.modal_amplitude));
        println!("{w:8.5} {} {} {:10.4e}  {:?}", f(u), f(d), linear(w), stable_at(w).iter().map(|a| format!("{a:.4e}")).collect::<Vec<_>>());
        rows.push((w, u.map(|q| q.modal_amplitude), d.map(|q| q.modal_amplitude), stable_at(w)));
    }
    // Agreement with the stable asymptotic branch nearest (in ln a) to each numerical amplitude,
    // largest relative difference over the points at least `m` from every fold, and over those
    // also within |σ| ≤ 0.02 of ω (near resonance, where first-order multiple scales applies).
    let folds: Vec<f64> = frc.folds.iter().map(|f| f.big_omega).collect();
    println!("folds at Omega = {folds:?}; omega_m = {:.5}", md1.omega);
    for m in [0.0, 0.002, 0.005] {
        for band in [f64::INFINITY, 0.02] {
            let mut worst = (0.0f64, 0.0, "");
            for (w, au, ad, st) in &rows {
                if folds.iter().any(|f| (w - f).abs() < m) || (w - md1.omega).abs() > band || st.is_empty() {
                    continue;
                }
                for (a, dir) in [(au, "up"), (ad, "down")] {
                    let Some(a) = *a else { continue };
                    let near = st.iter().copied().fold(f64::NAN, |b, x| if b.is_nan() || (a / x).ln().abs() < (a / b).ln().abs() { x } else { b });
                    let rel = (a - near) / near;
                    if rel.abs() > worst.0.abs() {
                        worst = (rel, *w, dir);
                    }
                }
            }
            println!("largest difference to the stable asymptotic branch, |Omega - fold| >= {m}, |Omega - omega_m| <= {band}: {:+.1} % (Omega = {:.5}, {})", 100.0 * worst.0, worst.1, worst.2);
        }
    }
}
