//! Probe: the load path of a case study at one Ω (issue 20 item 3): amplitude and max angle
//! against λ, to see why a start fails.
use roller_battery::api::{periodic_response, Continuation, PeriodicOptions};
use roller_battery::model::case_study::case_studies;
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let id = args.get(1).map(|s| s.as_str()).unwrap_or("table1-exact");
    let w: f64 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(0.3);
    let h: usize = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(7);
    let ns: Option<usize> = args.get(4).and_then(|s| s.parse().ok());
    let c = case_studies().into_iter().find(|c| c.id == id).unwrap();
    let o = PeriodicOptions { continuation: Continuation::Lambda, big_omega: Some(w), lambda_range: [1e-5, 8.27e-3], harmonics: Some(h), samples: ns, max_steps: std::env::var("MS").ok().and_then(|s| s.parse().ok()).unwrap_or(500), stability: false, compare: false, ..Default::default() };
    let t = std::time::Instant::now();
    match periodic_response(&c.params, &o, &mut |_| true) {
        Ok(r) => {
            for b in &r.branches {
                println!("branch {} start {:?} points {}", b.kind, b.start, b.lambda.len());
                let n = b.lambda.len();
                for i in (0..n).step_by((n / 40).max(1)) {
                    println!("  lambda {:.4e} amp {:.4e} maxAngle {:.4e}", b.lambda[i], b.amplitude[i], b.max_angle[i]);
                }
            }
            for s in &r.special_points { println!("special {:?} at lambda {:.4e}", s.kind, s.lambda); }
            for n in &r.notes { println!("note: {n}"); }
        }
        Err(e) => println!("error {}", e.message),
    }
    println!("{:.2} s", t.elapsed().as_secs_f64());
}
