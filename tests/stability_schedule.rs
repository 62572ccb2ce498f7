//! The stability schedule (`harmonic::schedule`, issue 24) against the multipliers of every
//! point computed before it: `tests/data/frc_default_multipliers.json` is the output of
//! `examples/multipliers_reference.rs` (the monodromy at every point, `stabilitySkip` 0; written
//! on main 5fcd30c, regenerated on branch speed2 with the determinant count, which made the two
//! points before the lower fold and that fold undecided) for the default exact FRC. With the schedule (default `stabilitySkip` 6) the points, the special
//! points and every point's verdict (carried or computed) must be the same, the multipliers of
//! every computed point the same to 1e−6, and a third of the points at least skipped; with
//! `stabilitySkip: 0` every point is computed and agrees.
use roller_battery::api::{periodic_response, PeriodicOptions};
use roller_battery::harmonic::stability::Verdict;
use roller_battery::model::Params;
use serde_json::Value;

fn reference() -> Value {
    serde_json::from_str(include_str!("data/frc_default_multipliers.json")).unwrap()
}

fn verdict_name(v: Option<Verdict>) -> Value {
    serde_json::to_value(v).unwrap()
}

/// Checks against the reference; returns the points whose monodromy was skipped.
fn compare(skip: usize) -> usize {
    let want = reference();
    let pts = want["points"].as_array().unwrap();
    let o: PeriodicOptions = serde_json::from_str(&format!(r#"{{"multipliers": true, "stabilitySkip": {skip}}}"#)).unwrap();
    let r = periodic_response(&Params::default(), &o, &mut |_| true).unwrap();
    let b = &r.branches[0];
    assert_eq!(b.big_omega.len(), pts.len(), "points");
    let ml = b.multipliers.as_ref().unwrap();
    let mut skipped = 0;
    for (i, p) in pts.iter().enumerate() {
        let w = p["bigOmega"].as_f64().unwrap();
        assert!((b.big_omega[i] - w).abs() < 1e-9, "point {i}: Ω {} against {w}", b.big_omega[i]);
        assert_eq!(verdict_name(b.verdict[i]), p["verdict"], "point {i} (Ω {w}): verdict");
        if b.stability_steps[i] == 0 {
            assert!(ml[i].is_empty() && b.max_multiplier[i].is_none(), "point {i}: a skipped point has no multipliers");
            skipped += 1;
            continue;
        }
        assert_eq!(b.stability_steps[i] as u64, p["steps"].as_u64().unwrap(), "point {i}: steps");
        let mut m: Vec<f64> = ml[i].iter().map(|z| z[0].hypot(z[1])).collect();
        m.sort_by(|a, b| b.total_cmp(a));
        for (k, v) in p["moduli"].as_array().unwrap().iter().enumerate() {
            let v = v.as_f64().unwrap();
            assert!((m[k] - v).abs() <= 1e-6, "point {i} (Ω {w}): modulus {k} {} against {v}", m[k]);
        }
    }
    let sp = want["special"].as_array().unwrap();
    assert_eq!(r.special_points.len(), sp.len(), "special points");
    for (s, e) in r.special_points.iter().zip(sp) {
        assert_eq!(format!("{:?}", s.kind), e["kind"].as_str().unwrap());
        assert!((s.big_omega - e["bigOmega"].as_f64().unwrap()).abs() < 1e-9, "{:?} at {}", s.kind, s.big_omega);
    }
    println!("stabilitySkip {skip}: {skipped} of {} points skipped", pts.len());
    skipped
}

#[test]
fn schedule_keeps_verdicts_and_multipliers() {
    let skipped = compare(6);
    let n = reference()["points"].as_array().unwrap().len();
    assert!(3 * skipped >= n, "only {skipped} of {n} points skipped");
}

#[test]
fn every_point_without_schedule() {
    assert_eq!(compare(0), 0);
}

#[test]
fn skip_checked() {
    let o: PeriodicOptions = serde_json::from_str(r#"{"stabilitySkip": 65}"#).unwrap();
    let e = periodic_response(&Params::default(), &o, &mut |_| true).unwrap_err();
    assert_eq!(e.field, "options.stabilitySkip", "{}", e.message);
}
