//! Probe (issue 20 item 5): the time to the first progress call and the longest gap between
//! two calls of the long exports, natively, with the heartbeat installed as the wasm binding
//! does (`roller_battery::heartbeat`; every beat is counted here, the binding forwards one per
//! 10 ms). `NO_BEAT=1`: without the heartbeat (progress reports only).
//! `cargo run --release --example progress_gaps`
use roller_battery::api::{instability_tongue, periodic_response, time_sweep, PeriodicOptions, TimeSweepOptions, TongueOptions};
use roller_battery::model::Params;
use std::cell::RefCell;
use std::rc::Rc;
use std::time::Instant;

/// Run `f` with a heartbeat that ticks `g` (unless NO_BEAT is set).
fn with_beat<R>(g: &Rc<RefCell<Gaps>>, f: impl FnOnce() -> R) -> R {
    let _s = if std::env::var("NO_BEAT").is_ok() {
        None
    } else {
        let g = g.clone();
        Some(roller_battery::heartbeat::Scope::install(Box::new(move || g.borrow_mut().tick())))
    };
    f()
}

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
        let g = Rc::new(RefCell::new(Gaps::new()));
        let _ = with_beat(&g, || periodic_response(&p, &PeriodicOptions::default(), &mut |_| g.borrow_mut().tick()));
        g.borrow().print("periodicResponse default");
    }
    if on("h25") {
        let g = Rc::new(RefCell::new(Gaps::new()));
        let _ = with_beat(&g, || periodic_response(&p, &PeriodicOptions { harmonics: Some(25), omega: [0.30, 0.34], ..Default::default() }, &mut |_| g.borrow_mut().tick()));
        g.borrow().print("periodicResponse H = 25, [0.30, 0.34]");
    }
    if on("tongue") {
        let g = Rc::new(RefCell::new(Gaps::new()));
        let _ = with_beat(&g, || instability_tongue(&p, &serde_json::from_str::<TongueOptions>("{}").unwrap(), &mut |_, _| g.borrow_mut().tick()));
        g.borrow().print("instabilityTongue default");
    }
    if on("sweep") {
        let g = Rc::new(RefCell::new(Gaps::new()));
        let mut q = p.clone();
        q.ne = 400;
        let o: TimeSweepOptions = serde_json::from_str(r#"{"n": 4, "periods": 20}"#).unwrap();
        let _ = with_beat(&g, || time_sweep(&q, &o, &mut |_| g.borrow_mut().tick()));
        g.borrow().print("timeSweep ne = 400, n = 4, 20 periods");
    }
    if on("cancel") {
        // cancel from the heartbeat at 300 ms (the first beat after it returns false) and
        // measure how long the call takes to return after that
        for (what, run) in [
            ("periodicResponse default", 0usize),
            ("periodicResponse H = 25", 1),
            ("instabilityTongue default", 2),
        ] {
            let t0 = Instant::now();
            let at = Rc::new(RefCell::new(None::<Instant>));
            let a = at.clone();
            let s = roller_battery::heartbeat::Scope::install(Box::new(move || {
                if t0.elapsed().as_secs_f64() > 0.3 {
                    a.borrow_mut().get_or_insert(Instant::now());
                    false
                } else {
                    true
                }
            }));
            let ok = match run {
                0 => periodic_response(&p, &PeriodicOptions::default(), &mut |_| true).map(|r| r.branches.len()).map_err(|e| e.message),
                1 => periodic_response(&p, &PeriodicOptions { harmonics: Some(25), ..Default::default() }, &mut |_| true).map(|r| r.branches.len()).map_err(|e| e.message),
                _ => instability_tongue(&p, &serde_json::from_str::<TongueOptions>("{}").unwrap(), &mut |_, _| true).map(|r| r.evaluations).map_err(|e| e.message),
            };
            drop(s);
            let after = at.borrow().map(|t| t.elapsed().as_secs_f64() * 1e3);
            println!("{what}: cancelled at 300 ms, returned {:.1} ms after the cancel ({:?})", after.unwrap_or(f64::NAN), ok);
        }
    }
}
