//! Benchmark: the default exact FRC (mode 1, Ω ∈ [0.30, 0.40], λ = 8.27e−3, H = 7, with
//! stability), natively: total time, points, undecided points, and the same without stability.
//! `cargo run --release --example frc_default [repeats]`
use roller_battery::api::{periodic_response, PeriodicOptions};
use roller_battery::model::Params;
fn main() {
    let reps: usize = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(3);
    let p = Params::default();
    for (what, o) in [("with stability", PeriodicOptions::default()), ("without stability", PeriodicOptions { stability: false, ..Default::default() })] {
        let mut best = f64::INFINITY;
        let mut pts = 0;
        let mut und = 0;
        for _ in 0..reps {
            let t = std::time::Instant::now();
            let r = periodic_response(&p, &o, &mut |_| true).unwrap();
            best = best.min(t.elapsed().as_secs_f64());
            pts = r.branches.iter().map(|b| b.big_omega.len()).sum();
            und = r.branches.iter().flat_map(|b| b.verdict.iter()).filter(|v| matches!(v, Some(roller_battery::harmonic::stability::Verdict::Undecided))).count();
        }
        println!("default FRC {what}: {:.3} s (best of {reps}), {pts} points, {und} undecided", best);
    }
}
