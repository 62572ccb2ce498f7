//! Benchmark (issue 23, Performance): the frequency response of mode 1 over Ω ∈ [0.30, 0.40] at
//! the paper's λ = 8.27e−3 with stability, by `periodicResponse` under the bilateral and the
//! unilateral law (params.stops on or off), printed side by side: points, time, special points
//! (grazing points with their roller), notes, and where the time goes (the wall time between
//! progress reports, by the stage of the report that ends it: continuation = corrector and
//! tests of a point, stability = one monodromy level, start = the first point).
//! `cargo run --release --example bench_unilateral -- [H] [N] [stops 0|1] [maxStep] [laws: b|u|bu]`
use roller_battery::api::{periodic_response, PeriodicOptions};
use roller_battery::model::params::{ContactLaw, Stops};
use roller_battery::model::Params;
use std::collections::BTreeMap;
use std::time::Instant;

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let h: usize = a.get(1).and_then(|s| s.parse().ok()).unwrap_or(7);
    let n: usize = a.get(2).and_then(|s| s.parse().ok()).unwrap_or(64);
    let stops = a.get(3).map(|s| s == "1").unwrap_or(true);
    let max_step: f64 = a.get(4).and_then(|s| s.parse().ok()).unwrap_or(0.05);
    let laws = a.get(5).cloned().unwrap_or_else(|| "bu".into());
    for (c, law) in [('b', ContactLaw::Bilateral), ('u', ContactLaw::Unilateral)] {
        if !laws.contains(c) {
            continue;
        }
        let mut p = Params::default();
        p.contact = law;
        if stops {
            p.stops = Stops::on();
        }
        let o = PeriodicOptions { lambda: 8.27e-3, omega: [0.30, 0.40], harmonics: Some(h), samples: Some(n), max_step, subharmonic: 1, convergence: false, compare: false, ..PeriodicOptions::default() };
        let t0 = Instant::now();
        let mut last = Instant::now();
        let mut by_stage: BTreeMap<&'static str, (f64, usize)> = BTreeMap::new();
        let r = periodic_response(&p, &o, &mut |pr| {
            let e = by_stage.entry(pr.stage).or_default();
            e.0 += last.elapsed().as_secs_f64();
            e.1 += 1;
            last = Instant::now();
            true
        });
        let secs = t0.elapsed().as_secs_f64();
        match r {
            Err(e) => println!("== {law:?} (H {h}, N {n}, stops {stops}): error {} ({secs:.1} s)", e.message),
            Ok(r) => {
                let b = &r.branches[0];
                println!("== {law:?} (H {h}, N {n}, stops {stops}, maxStep {max_step}): {} points, {} steps ({} rejected), {} Jacobians, stop {:?}, {secs:.2} s", b.big_omega.len(), b.steps, b.rejected, b.jacobians, b.stop);
                for (k, (t, c)) in &by_stage {
                    println!("   {k:>12}: {t:7.2} s over {c} reports");
                }
                let stable = b.stable.iter().filter(|s| **s == Some(true)).count();
                let unstable = b.stable.iter().filter(|s| **s == Some(false)).count();
                let peak = b.amplitude.iter().copied().enumerate().fold((0, 0.0), |m, (i, v)| if v > m.1 { (i, v) } else { m });
                println!("   stable {stable}, unstable {unstable}, undecided {}; peak amplitude {:.5e} at Ω {:.5}", b.stable.len() - stable - unstable, peak.1, b.big_omega[peak.0]);
                for s in &r.special_points {
                    println!("   {:?} at Ω {:.6} amplitude {:.4e}{}", s.kind, s.big_omega, s.amplitude, s.roller.map(|r| format!(" roller P{r}")).unwrap_or_default());
                }
                for note in &r.notes {
                    println!("   note: {note}");
                }
            }
        }
    }
}
