//! Roller loads and lift-off (issue 13): static loads, the contact law against independent
//! kinematics and the linear response, lift-off detection, and named errors.
mod common;

use roller_battery::api::{self, loads::RollerLoadOptions};
use roller_battery::loads::{periodic_extremes, ContactLaw, Shares};
use roller_battery::model::{Linear, Params, System};

fn loads_of(p: &Params, o: RollerLoadOptions) -> api::RollerLoadResult {
    api::roller_loads(p, &o).unwrap_or_else(|e| panic!("{}", e.message))
}

fn opts(x: Option<Vec<f64>>, xs: Vec<Vec<f64>>) -> RollerLoadOptions {
    RollerLoadOptions { x, xs: Some(xs).filter(|v| !v.is_empty()), states: None }
}

#[test]
fn static_state_carries_the_static_loads() {
    let mut p = Params::default();
    let n = System::new(&p).unwrap().n;
    let r = loads_of(&p, opts(Some(vec![0.0; n]), vec![vec![0.0; n]]));
    // equal shares: 2 N0 sin(β/16) per roller
    let expect = 2.0 * p.cable_tension * (p.static_loads.deflection_angle / 16.0).sin();
    for i in 0..8 {
        assert_eq!(r.forces.unwrap()[i], r.static_loads[i]);
        assert!((r.static_loads[i] - expect).abs() <= 1e-12 * expect);
    }
    let st = r.stats.unwrap();
    assert_eq!(st.min_margin, 1.0);
    assert!(!st.lifts_off);
    // pitch shares: proportional to the tributary lengths, summing to the small-angle total N0 β
    p.static_loads.shares = Shares::Pitch;
    let r = loads_of(&p, opts(Some(vec![0.0; n]), vec![]));
    let total: f64 = r.static_loads.iter().sum();
    assert!((total - p.cable_tension * p.static_loads.deflection_angle).abs() < 1e-3 * total, "{total}");
    assert!(r.static_loads[3] < r.static_loads[2], "P4 has the shorter pitch: {:?}", r.static_loads);
    // given directly
    p.static_loads.per_roller = Some([1e3, 2e3, 3e3, 4e3, 5e3, 6e3, 7e3, 8e3]);
    let r = loads_of(&p, opts(Some(vec![0.0; n]), vec![]));
    assert_eq!(r.forces.unwrap(), [1e3, 2e3, 3e3, 4e3, 5e3, 6e3, 7e3, 8e3]);
}

/// Δ_i from the point positions (a second code path: `System::positions`) and the cable node.
fn delta_from_positions(sys: &System, x: &[f64]) -> [f64; 8] {
    let r = sys.positions(x);
    let r0 = sys.reference_positions();
    std::array::from_fn(|i| (r[i][1] - r0[i][1]) - x[sys.contact_dof[i]])
}

#[test]
fn contact_deflections_match_the_positions() {
    let p = Params::default();
    let sys = System::new(&p).unwrap();
    let x: Vec<f64> = (0..sys.n).map(|i| 0.05 * ((i as f64) * 0.7).sin()).collect();
    let a = sys.contact_deflections(&x);
    let b = delta_from_positions(&sys, &x);
    for i in 0..8 {
        assert!((a[i] - b[i]).abs() < 1e-14, "{i}: {} vs {}", a[i], b[i]);
    }
}

#[test]
fn linear_response_force_amplitude_is_k_times_the_relative_displacement() {
    // HB at λ = 1e−7 (linear regime) against the complex linear response of eq. (7),
    // (K − Ω²M + iΩC) X = −λ B(0), and the force amplitude K_i f_c |J_i X| with J_i the
    // central-difference Jacobian of Δ_i through the positions
    let p = Params::default();
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    let n = sys.n;
    let (w, lambda) = (0.25, 1e-7);
    let x = common::linear_response(&lin, w, lambda);
    let h = 1e-6;
    let law = ContactLaw::new(&p, &sys);
    let o: api::PeriodicOptions = serde_json::from_value(serde_json::json!({ "lambda": lambda, "omega": [0.24, 0.26], "framesAt": w, "subharmonic": 1, "stability": false, "convergence": false, "compare": false })).unwrap();
    let r = api::periodic_response(&p, &o, &mut |_| true).unwrap();
    let st = &r.states[0].rollers;
    for i in 0..8 {
        let mut jr = 0.0;
        let mut ji = 0.0;
        for j in 0..n {
            let mut xp = vec![0.0; n];
            xp[j] = h;
            let mut xm = vec![0.0; n];
            xm[j] = -h;
            let dj = (delta_from_positions(&sys, &xp)[i] - delta_from_positions(&sys, &xm)[i]) / (2.0 * h);
            jr += dj * x[j].re;
            ji += dj * x[j].im;
        }
        let amp = law.stiffness[i] * jr.hypot(ji);
        let rel = (st.amplitude[i] - amp).abs() / amp;
        assert!(rel < 1e-4, "roller {}: HB amplitude {} N vs K|JX| {} N ({rel:e})", i + 1, st.amplitude[i], amp);
        // and the mean stays the static load (no static offset at first order)
        let mean = 0.5 * (st.min[i] + st.max[i]);
        assert!((mean - law.statics[i]).abs() < 1e-3 * amp, "roller {}: mean {mean} vs static {}", i + 1, law.statics[i]);
    }
}

#[test]
fn parabola_refines_sampled_extremes() {
    for &phase in &[0.0, 0.3, 1.1, 2.9] {
        let u: Vec<f64> = (0..40).map(|k| 2.0 + 3.0 * (2.0 * std::f64::consts::PI * k as f64 / 40.0 + phase).cos()).collect();
        let (lo, hi) = periodic_extremes(&u);
        assert!((hi - 5.0).abs() < 2e-4 && (lo + 1.0).abs() < 2e-4, "phase {phase}: {lo} {hi}");
    }
}

#[test]
fn lift_off_is_flagged() {
    let p = Params::default();
    let sys = System::new(&p).unwrap();
    // the cable node of P4 pushed away along e2 by more than the static load over K_4
    let law = ContactLaw::new(&p, &sys);
    let mut x = vec![0.0; sys.n];
    x[sys.contact_dof[3]] = 1.5 * law.statics[3] / law.stiffness[3];
    let r = loads_of(&p, opts(None, vec![vec![0.0; sys.n], x]));
    let st = r.stats.unwrap();
    assert!(st.lifts_off && st.critical_roller == 4 && (st.min_margin + 0.5).abs() < 1e-9, "{st:?}");
    // the default case at the paper's λ lifts off near resonance, at λ = 1e−5 it does not
    let mut o: api::PrimaryOptions = serde_json::from_value(serde_json::json!({})).unwrap();
    let big = api::primary_resonance(&p, &o).unwrap().roller_loads.unwrap();
    let f = big.first_lift_off.clone().expect("lift-off at λ = 8.27e−3");
    assert!(big.invalid_points > 0 && f.param > 0.3 && f.param < 0.4 && (1..=8).contains(&f.roller), "{f:?}");
    assert!(big.min_margin.as_ref().unwrap().value <= 0.0);
    o.lambda = 1e-5;
    let small = api::primary_resonance(&p, &o).unwrap().roller_loads.unwrap();
    assert!(small.first_lift_off.is_none() && small.invalid_points == 0);
    assert!(small.min_margin.unwrap().value > 0.9);
    // a small allowable load is reported as overload, with its roller
    let mut q = p.clone();
    q.static_loads.allowable_load = 0.5 * law.statics[0];
    let r = api::primary_resonance(&q, &o).unwrap().roller_loads.unwrap();
    assert!(r.first_overload.is_some() || r.failures.iter().any(|f| f.kind == roller_battery::loads::FailureKind::Overload), "statically overloaded");
    assert!(r.max_load_ratio.unwrap().value > 1.9);
}

#[test]
fn sweep_contact_range_covers_its_last_period() {
    let p = Params::default();
    let so: api::TimeSweepOptions = serde_json::from_value(serde_json::json!({ "omega": [0.33, 0.33], "n": 1, "direction": "up", "periods": 40, "stepsPerPeriod": 80, "measurePeriods": 1, "lambda": 1e-4, "framesAt": 0.33, "frameSamples": 80 })).unwrap();
    let r = api::time_sweep(&p, &so, &mut |_| true).unwrap();
    let sys = System::new(&p).unwrap();
    let pt = &r.up[0];
    assert_eq!(pt.frames.len(), 80);
    for i in 0..8 {
        let d: Vec<f64> = pt.frames.iter().map(|x| sys.contact_deflections(x)[i]).collect();
        let (lo, hi) = (d.iter().copied().fold(f64::INFINITY, f64::min), d.iter().copied().fold(f64::NEG_INFINITY, f64::max));
        // the window is the last period, sampled at every step (= the frames): its samples lie
        // inside, and a parabola's vertex through three samples exceeds the middle one by at
        // most a quarter of the larger step change, (a−b)²/(8(a+b)) ≤ max(a, b)/4
        assert!(pt.contact_min[i] <= lo + 1e-15 && pt.contact_max[i] >= hi - 1e-15, "roller {i}");
        let step = (0..d.len()).map(|k| (d[(k + 1) % d.len()] - d[k]).abs()).fold(0.0, f64::max);
        assert!(lo - pt.contact_min[i] <= 0.25 * step + 1e-18 && pt.contact_max[i] - hi <= 0.25 * step + 1e-18, "roller {i}: {lo} {hi} vs {:?}, step {step}", (pt.contact_min[i], pt.contact_max[i]));
    }
    let rl = &r.roller_loads;
    assert_eq!(rl.up.margin.len(), 1);
    assert!(rl.down.margin.is_empty());
}

#[test]
fn internal_resonance_carries_roller_loads() {
    let p = Params::default();
    let o: api::InternalOptions = serde_json::from_value(serde_json::json!({ "m": 1, "n": 3, "excited": "n", "lambdaRange": [1e-6, 1e-2] })).unwrap();
    let r = api::internal_resonance(&p, &o).unwrap();
    assert_eq!(r.roller_loads.parameter, "lambda");
    for b in &r.branches {
        assert_eq!(b.rollers.margin.len(), b.am.len());
    }
    // on the single-mode branch at small λ the force amplitude is linear in a_n: the margin
    // deficit 1 − margin per unit a_n is the same at the first two points
    let b = &r.branches[0];
    let k0 = (1.0 - b.rollers.margin[0]) / b.an[0];
    let k1 = (1.0 - b.rollers.margin[1]) / b.an[1];
    assert!(b.an[1] > b.an[0] && ((k1 - k0) / k0).abs() < 1e-3, "{k0} {k1}");
    // the force response reaches lift-off below λ = 1e−2, at a λ inside the range
    let f = r.roller_loads.first_lift_off.as_ref().expect("lift-off");
    assert!(f.param > 1e-6 && f.param < 1e-2, "{f:?}");
}

#[test]
fn bad_static_loads_are_named() {
    let base = Params::default();
    let cases: Vec<(Box<dyn Fn(&mut Params)>, &str)> = vec![
        (Box::new(|p| p.static_loads.deflection_angle = 0.0), "params.staticLoads.deflectionAngle"),
        (Box::new(|p| p.static_loads.deflection_angle = f64::NAN), "params.staticLoads.deflectionAngle"),
        (Box::new(|p| p.static_loads.deflection_angle = 2.0), "params.staticLoads.deflectionAngle"),
        (Box::new(|p| p.static_loads.per_roller = Some([1e4, 1e4, 1e4, -1.0, 1e4, 1e4, 1e4, 1e4])), "params.staticLoads.perRoller[3]"),
        (Box::new(|p| p.static_loads.per_roller = Some([1e4, 1e4, 1e4, 1e4, 1e4, 1e4, 1e4, 1e300])), "params.staticLoads.perRoller[7]"),
        (Box::new(|p| p.static_loads.allowable_load = 0.0), "params.staticLoads.allowableLoad"),
        (Box::new(|p| p.static_loads.allowable_load = 5e-324), "params.staticLoads.allowableLoad"),
    ];
    for (f, field) in cases {
        let mut p = base.clone();
        f(&mut p);
        let e = api::modal(&p).err().expect(field);
        assert_eq!(e.field, field, "{}", e.message);
        assert!(e.message.starts_with(field), "{}", e.message);
    }
}

/// Issue 20 item 4: an empty list names the field the caller gave, not `options.x`.
#[test]
fn an_empty_list_names_its_own_field() {
    let p = Params::default();
    let e = api::roller_loads(&p, &RollerLoadOptions { x: None, xs: Some(vec![]), states: None }).unwrap_err();
    assert_eq!(e.field, "options.xs", "{}", e.message);
    let e = api::roller_loads(&p, &RollerLoadOptions { x: None, xs: None, states: Some(vec![]) }).unwrap_err();
    assert_eq!(e.field, "options.states", "{}", e.message);
    let e = api::roller_loads(&p, &RollerLoadOptions { x: None, xs: None, states: None }).unwrap_err();
    assert_eq!(e.field, "options.x", "{}", e.message);
}
