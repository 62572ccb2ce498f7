//! Probe (issue 20 item 5): the time to the first progress call and the longest gap between
//! two calls of the long exports, natively (every call is seen: the wasm binding only
//! throttles partial reports to 10 ms).
//! `cargo run --release --example progress_gaps`
use roller_battery::api::{instability_tongue, periodic_response, time_sweep, PeriodicOptions, TimeSweepOptions, TongueOptions};
use roller_battery::model::Params;
use std::time::Instant;

struct Gaps {
    t0: Instant,
    last: Instant,
    first: Option<f64>,
    max: f64,
    calls: usize,
}
impl Gaps {
    fn new() -> Self {
        let t = Instant::now();
        Gaps { t0: t, last: t, first: None, max: 0.0, calls: 0 }
    }
    fn tick(&mut self) -> bool {
        let now = Instant::now();
        let d = (now - self.last).as_secs_f64() * 1e3;
        self.first.get_or_insert((now - self.t0).as_secs_f64() * 1e3);
        self.max = self.max.max(d);
        self.last = now;
        self.calls += 1;
        true
    }
    fn print(&self, what: &str) {
        let end = (Instant::now() - self.last).as_secs_f64() * 1e3;
        println!("{what}: total {:.0} ms, {} calls, first after {:.0} ms, longest gap {:.0} ms, last call to return {:.0} ms", (Instant::now() - self.t0).as_secs_f64() * 1e3, self.calls, self.first.unwrap_or(f64::NAN), self.max, end);
    }
}

fn main() {
    let p = Params::default();
    let which: Vec<String> = std::env::args().skip(1).collect();
    let on = |k: &str| which.is_empty() || which.iter().any(|w| w == k);
    if on("frc") {
        let mut g = Gaps::new();
        let _ = periodic_response(&p, &PeriodicOptions::default(), &mut |_| g.tick());
        g.print("periodicResponse default");
    }
    if on("h25") {
        let mut g = Gaps::new();
        let _ = periodic_response(&p, &PeriodicOptions { harmonics: 25, omega: [0.30, 0.34], ..Default::default() }, &mut |_| g.tick());
        g.print("periodicResponse H = 25, [0.30, 0.34]");
    }
    if on("tongue") {
        let mut g = Gaps::new();
        let _ = instability_tongue(&p, &TongueOptions::default(), &mut |_, _| g.tick());
        g.print("instabilityTongue default");
    }
    if on("sweep") {
        let mut g = Gaps::new();
        let mut q = p.clone();
        q.ne = 400;
        let o: TimeSweepOptions = serde_json::from_str(r#"{"n": 4, "periods": 20}"#).unwrap();
        let _ = time_sweep(&q, &o, &mut |_| g.tick());
        g.print("timeSweep ne = 400, n = 4, 20 periods");
    }
}
