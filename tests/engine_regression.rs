//! The unified continuation engine (issue 21) against the numbers of the two engines it
//! replaced, recorded before the change by `examples/engine_regression.rs` in
//! `tests/data/engine_regression.json`:
//!
//! - the special points (kind, parameter, a_m, a_n, state) of every 2:1 internal-resonance
//!   preset (Figs. 8–12), to 1e−9 relative (the state relative to its largest component), and
//!   the branches' point and step counts and stop reasons exactly;
//! - the folds of the default harmonic-balance frequency response (mode 1, Ω ∈ [0.30, 0.40])
//!   and three period-doubling thresholds λ_PD(Ω) of the instability tongue, within the
//!   corrector tolerance of those branches (1e−6 of the scaled unknowns: the parameter's
//!   range, the harmonic coefficients' norm), which bounds how well a refined point is defined.

use roller_battery::api::{instability_tongue, internal_resonance, internal_resonance_presets, periodic_response, PeriodicOptions, TongueOptions};
use roller_battery::model::Params;
use serde_json::Value;

fn reference() -> Value {
    serde_json::from_str(include_str!("data/engine_regression.json")).expect("reference JSON")
}

fn f(v: &Value) -> f64 {
    v.as_f64().expect("number")
}

fn rel(a: f64, b: f64) -> f64 {
    let s = a.abs().max(b.abs());
    if s > 0.0 {
        (a - b).abs() / s
    } else {
        0.0
    }
}

#[test]
fn internal_resonance_special_points_agree_with_the_old_engine() {
    let r0 = reference();
    let p = Params::default();
    let presets = internal_resonance_presets();
    let cases = r0["internal"].as_array().unwrap();
    assert_eq!(cases.len(), presets.len());
    let mut worst = 0.0f64;
    for (pr, c) in presets.iter().zip(cases) {
        assert_eq!(c["id"], pr.id);
        let r = internal_resonance(&p, &pr.options).unwrap_or_else(|e| panic!("{}: {e}", pr.id));
        let old = c["special"].as_array().unwrap();
        assert_eq!(r.special_points.len(), old.len(), "{}: number of special points", pr.id);
        for (s, o) in r.special_points.iter().zip(old) {
            assert_eq!(format!("{:?}", s.kind), o["kind"].as_str().unwrap(), "{}", pr.id);
            assert_eq!(s.branch as u64, o["branch"].as_u64().unwrap(), "{}", pr.id);
            let state = r.branches[s.branch].state[s.index];
            let st0: Vec<f64> = o["state"].as_array().unwrap().iter().map(f).collect();
            let big = st0.iter().fold(0.0f64, |m, v| m.max(v.abs())).max(1e-300);
            let d_state = state.iter().zip(&st0).map(|(a, b)| (a - b).abs() / big).fold(0.0, f64::max);
            let d = rel(s.param, f(&o["param"])).max(rel(s.am, f(&o["am"]))).max(rel(s.an, f(&o["an"]))).max(d_state);
            assert!(d <= 1e-9, "{} {:?} at {}: relative difference {d:e}", pr.id, s.kind, s.param);
            worst = worst.max(d);
        }
        let old_b = c["branches"].as_array().unwrap();
        assert_eq!(r.branches.len(), old_b.len(), "{}: number of branches", pr.id);
        for (b, o) in r.branches.iter().zip(old_b) {
            assert_eq!(b.param.len() as u64, o["points"].as_u64().unwrap(), "{}: points", pr.id);
            assert_eq!(b.steps as u64, o["steps"].as_u64().unwrap(), "{}: steps", pr.id);
            assert_eq!(format!("{:?}", b.stop), o["stop"].as_str().unwrap(), "{}: stop", pr.id);
        }
    }
    println!("2:1 special points: largest relative difference {worst:e}");
}

#[test]
fn harmonic_balance_folds_and_period_doublings_agree_with_the_old_engine() {
    let r0 = reference();
    let p = Params::default();
    let tol = 1e-6; // the branches' corrector tolerance (scaled)
    let o = PeriodicOptions { compare: false, convergence: false, ..PeriodicOptions::default() };
    let r = periodic_response(&p, &o, &mut |_| true).unwrap();
    let old = r0["periodic"]["special"].as_array().unwrap();
    assert_eq!(r.special_points.len(), old.len());
    let width = o.omega[1] - o.omega[0];
    let (mut d_omega, mut d_amp) = (0.0f64, 0.0f64);
    for (s, o) in r.special_points.iter().zip(old) {
        assert_eq!(format!("{:?}", s.kind), o["kind"].as_str().unwrap());
        assert_eq!(s.branch as u64, o["branch"].as_u64().unwrap());
        d_omega = d_omega.max((s.big_omega - f(&o["bigOmega"])).abs() / width);
        d_amp = d_amp.max(rel(s.amplitude, f(&o["amplitude"])));
        assert_eq!(s.lambda, f(&o["lambda"]));
    }
    assert!(d_omega <= tol && d_amp <= tol, "folds: ΔΩ/width {d_omega:e}, relative Δamplitude {d_amp:e}");
    let old_b = r0["periodic"]["branches"].as_array().unwrap();
    assert_eq!(r.branches.len(), old_b.len());
    for (b, o) in r.branches.iter().zip(old_b) {
        assert_eq!(format!("{:?}", b.stop), o["stop"].as_str().unwrap());
    }
    let to: TongueOptions = serde_json::from_str(r#"{"points": 3, "refine": 0}"#).unwrap();
    let tg = instability_tongue(&p, &to, &mut |_, _| true).unwrap();
    let lam0 = r0["tongue"]["lambda"].as_array().unwrap();
    let span = to.lambda_range[1] - to.lambda_range[0];
    let mut d_pd = 0.0f64;
    for (l, o) in tg.lambda.iter().zip(lam0) {
        let (l, o) = (l.expect("a period doubling"), f(o));
        d_pd = d_pd.max((l - o).abs() / span);
    }
    assert!(d_pd <= tol, "period doublings: Δλ/range {d_pd:e}");
    println!("HB folds: ΔΩ/width {d_omega:e}, relative Δamplitude {d_amp:e}; PD thresholds: Δλ/range {d_pd:e}");
}
