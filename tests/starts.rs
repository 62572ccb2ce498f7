//! Starts that succeed (issue 20 item 3): the exact frequency response of every shipped case
//! study reaches its first point on every window of width 0.1 sliding over [0.2, 2.0], and
//! where no periodic response connected to rest reaches the load, the failure says why and
//! what to try.
#![cfg(not(target_arch = "wasm32"))]

use roller_battery::api::{periodic_response, PeriodicOptions};
use roller_battery::model::case_study::case_studies;

/// The load each case is started at: the paper's λ = 8.27e−3, except `table1-exact`, whose
/// damping was set for ζ1 ≈ 0.3 % and not for the paper's load: there the force response at
/// Ω = 0.3 folds back dozens of times below λ = 4.4e−3 and a time integration from rest runs
/// away (examples/poincare_probe), so its windows start at 2e−3, below the first fold.
fn load(id: &str) -> f64 {
    if id == "table1-exact" {
        2e-3
    } else {
        8.27e-3
    }
}

#[test]
fn every_case_starts_on_every_window_over_0_2_to_2() {
    let mut failed = Vec::new();
    let mut tried = 0;
    for c in case_studies() {
        for k in 0..18 {
            let a = 0.2 + 0.1 * k as f64;
            let o = PeriodicOptions { omega: [a, a + 0.1], lambda: load(c.id), stability: false, compare: false, max_steps: 3, ..Default::default() };
            tried += 1;
            match periodic_response(&c.params, &o, &mut |_| true) {
                Ok(r) => {
                    let b = &r.branches[0];
                    // the first point lies in the window (at its start, or inside it for a
                    // window start continued back)
                    if b.big_omega.is_empty() || !(b.big_omega[0] >= a - 1e-12 && b.big_omega[0] <= a + 0.1 + 1e-12) {
                        failed.push(format!("{} [{a:.1}, {:.1}]: first point {:?}", c.id, a + 0.1, b.big_omega.first()));
                    }
                }
                Err(e) => failed.push(format!("{} [{a:.1}, {:.1}]: {}", c.id, a + 0.1, e.message)),
            }
        }
    }
    assert!(failed.is_empty(), "{} of {tried} windows did not start:\n{}", failed.len(), failed.join("\n"));
}

#[test]
fn a_load_no_periodic_response_reaches_is_named_with_what_to_try() {
    let c = case_studies().into_iter().find(|c| c.id == "table1-exact").unwrap();
    let o = PeriodicOptions { omega: [0.3, 0.4], stability: false, compare: false, ..Default::default() };
    let e = periodic_response(&c.params, &o, &mut |_| true).expect_err("table1-exact at the paper's load");
    assert_eq!(e.field, "options.lambda", "{}", e.message);
    assert!(e.message.contains("folds back") && e.message.contains("try lambda below"), "{}", e.message);
    // the suggested load starts
    let below: f64 = e.message.rsplit("try lambda below ").next().unwrap().split(|ch: char| ch == ',' || ch == ' ').next().unwrap().parse().unwrap();
    assert!(below > 1e-3 && below < 8.27e-3, "{below}");
    let o2 = PeriodicOptions { lambda: 0.9 * below, max_steps: 3, ..o };
    periodic_response(&c.params, &o2, &mut |_| true).expect("below the first fold");
}

/// The instability tongue (bilateral harmonic balance only) refuses `params.contact:
/// "unilateral"` before any computation, naming the field and the exports that take it
/// (periodicResponse solves it since issue 23, tests/unilateral_api.rs).
#[test]
fn tongue_under_the_unilateral_law_is_refused_by_name() {
    let mut p = roller_battery::model::Params::default();
    p.contact = roller_battery::model::params::ContactLaw::Unilateral;
    let mut calls = 0;
    let o: roller_battery::api::TongueOptions = serde_json::from_str("{}").unwrap();
    let e = roller_battery::api::instability_tongue(&p, &o, &mut |_, _| {
        calls += 1;
        true
    })
    .unwrap_err();
    assert_eq!(e.field, "params.contact", "{}", e.message);
    assert!(e.message.contains("timeSweep") && e.message.contains("periodicResponse"), "{}", e.message);
    // before any computation: not even the start reported progress
    assert_eq!(calls, 0);
}
