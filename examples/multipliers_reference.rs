//! Reference multipliers of the default exact FRC (`periodicResponse` defaults, every point's
//! monodromy): per point Ω, λ, the verdict, the finest steps, the 8 largest moduli; the special
//! points. Written as JSON to stdout; `tests/data/frc_default_multipliers.json` is this
//! example's output (first on main 5fcd30c, before the stability schedule; regenerated on
//! branch speed2 with the determinant count of `harmonic::stability`, which makes the two
//! points before the lower fold and the two located folds undecided and refines the first
//! two to the step cap), which `tests/stability_schedule.rs` compares against.
//! `cargo run --release --example multipliers_reference > tests/data/frc_default_multipliers.json`
use roller_battery::api::{periodic_response, PeriodicOptions};
use roller_battery::model::Params;
use serde_json::json;

fn main() {
    let o: PeriodicOptions = serde_json::from_str(r#"{"multipliers": true, "stabilitySkip": 0}"#).unwrap();
    let r = periodic_response(&Params::default(), &o, &mut |_| true).expect("periodicResponse");
    let b = &r.branches[0];
    let ml = b.multipliers.as_ref().unwrap();
    let points: Vec<_> = (0..b.big_omega.len())
        .map(|i| {
            let mut m: Vec<f64> = ml[i].iter().map(|z| z[0].hypot(z[1])).collect();
            m.sort_by(|a, b| b.total_cmp(a));
            m.truncate(8);
            json!({ "bigOmega": b.big_omega[i], "lambda": b.lambda[i], "verdict": b.verdict[i], "steps": b.stability_steps[i], "moduli": m })
        })
        .collect();
    let special: Vec<_> = r.special_points.iter().map(|s| json!({ "kind": format!("{:?}", s.kind), "bigOmega": s.big_omega, "branch": s.branch })).collect();
    println!("{}", serde_json::to_string_pretty(&json!({
        "note": "examples/multipliers_reference.rs (every point's monodromy: stabilitySkip 0; with the determinant count of harmonic::stability, branch speed2); default periodicResponse options",
        "points": points,
        "special": special,
    })).unwrap());
}
