//! Benchmark of the exact answers natively (issue 24), the cases of `bench/exact.mjs`: the
//! default exact FRC (`periodicResponse` defaults) with and without stability, the instability
//! tongue (`instabilityTongue` defaults) and the 2:1 exact force response of the page's default
//! 2:1 view (its options as JSON, from `node bench/exact.mjs --options`). One line per case:
//! "<case>: min <s> s, median <s> s over <n> runs".
//! `cargo run --release --example bench_exact -- [repeats=3] [2:1 options JSON] [only: cases
//! whose name contains it]` (`only` with `perf stat -e instructions`: a load-independent count)
use roller_battery::api::{instability_tongue, periodic_response, PeriodicOptions, TongueOptions};
use roller_battery::model::Params;
use std::time::Instant;

fn time<R>(name: &str, reps: usize, mut f: impl FnMut() -> R) -> Option<R> {
    let only = std::env::args().nth(3).unwrap_or_default();
    if !name.contains(only.as_str()) {
        return None;
    }
    let mut ts = Vec::new();
    let mut r = None;
    for _ in 0..reps.max(1) {
        let t0 = Instant::now();
        r = Some(f());
        ts.push(t0.elapsed().as_secs_f64());
    }
    ts.sort_by(|a, b| a.total_cmp(b));
    println!("{name}: min {:.3} s, median {:.3} s over {} runs", ts[0], ts[ts.len() / 2], ts.len());
    r
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let reps: usize = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(3);
    let p = Params::default();
    let o: PeriodicOptions = serde_json::from_str("{}").unwrap();
    let frc = time("exact FRC with stability", reps, || periodic_response(&p, &o, &mut |_| true).expect("periodicResponse"));
    let off: PeriodicOptions = serde_json::from_str(r#"{"stability": false}"#).unwrap();
    time("exact FRC without stability", reps, || periodic_response(&p, &off, &mut |_| true).expect("periodicResponse"));
    let to: TongueOptions = serde_json::from_str("{}").unwrap();
    time("instability tongue", reps, || instability_tongue(&p, &to, &mut |_, _| true).unwrap_or_else(|e| panic!("{}", e.message)));
    let Some(json) = args.get(2).filter(|s| !s.is_empty()) else {
        return;
    };
    let ir: PeriodicOptions = serde_json::from_str(json).expect("2:1 options");
    let f21 = time("2:1 exact force response", reps, || periodic_response(&p, &ir, &mut |_| true).expect("periodicResponse 2:1"));
    let kinds = |r: &roller_battery::api::PeriodicResult| r.special_points.iter().map(|s| format!("{:?}", s.kind)).collect::<Vec<_>>().join(" ");
    let (Some(frc), Some(f21)) = (frc, f21) else { return };
    println!(
        "  (FRC: {} points, {}; 2:1: {} points, {})",
        frc.branches[0].big_omega.len(),
        kinds(&frc),
        f21.branches.iter().map(|b| b.big_omega.len().to_string()).collect::<Vec<_>>().join("+"),
        kinds(&f21)
    );
}
