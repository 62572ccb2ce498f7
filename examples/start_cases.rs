//! Probe: the default exact FRC of every shipped case study (its start, points, special points,
//! verdicts and time) (issue 20).
use roller_battery::api::{periodic_response, PeriodicOptions};
use roller_battery::model::case_study::case_studies;
fn main() {
    for c in case_studies() {
        for omega in [[0.30, 0.40], [0.68, 0.78], [0.2, 0.5]] {
            let o = PeriodicOptions { omega, ..Default::default() };
            let t = std::time::Instant::now();
            match periodic_response(&c.params, &o, &mut |_| true) {
                Ok(r) => {
                    let b = &r.branches[0];
                    let und = r.branches.iter().flat_map(|b| b.stable.iter()).filter(|s| s.is_none()).count();
                    let pts: usize = r.branches.iter().map(|b| b.stable.len()).sum();
                    println!("{} {:?}: start {:?}, {} branches, {pts} points ({und} undecided), special {}, {:.2} s", c.id, omega, b.start, r.branches.len(), r.special_points.iter().map(|s| format!("{:?}", s.kind)).collect::<Vec<_>>().join(""), t.elapsed().as_secs_f64());
                }
                Err(e) => println!("{} {:?}: error {} after {:.2} s", c.id, omega, e.message, t.elapsed().as_secs_f64()),
            }
        }
    }
}
