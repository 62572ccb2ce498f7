#![cfg(not(target_arch = "wasm32"))]
//! Regression tests of issue 12 (hardening) on the plain-Rust API, numbered as the issue's
//! defects; the JS-boundary ones (1, 3, 4, 7's serde wording, 8 from JS) are in `tests/web.rs`,
//! the random search in `tests/fuzz/`. Written against the API that exists before and after
//! the fix (results checked through `Debug` and messages), so that each can be run against the
//! original code: there, defect 2's cases time out, the others fail their assertions.

use roller_battery::api::{self, PrimaryConfigurationOptions, PrimaryOptions, TimeSweepOptions};
use roller_battery::model::Params;
use std::sync::mpsc;
use std::time::{Duration, Instant};

/// `f` on a thread; `None` if it does not return within `secs` (a hang).
fn within<T: Send + 'static>(secs: u64, f: impl FnOnce() -> T + Send + 'static) -> Option<T> {
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(f());
    });
    rx.recv_timeout(Duration::from_secs(secs)).ok()
}

/// A NaN or ±Infinity anywhere in a value's `Debug` text (`NaN`, `inf`, `-inf` as numbers).
fn has_non_finite(dbg: &str) -> bool {
    let b = dbg.as_bytes();
    let boundary = |c: Option<&u8>| c.map_or(true, |c| !c.is_ascii_alphanumeric() && *c != b'_');
    for (i, _) in dbg.match_indices("NaN").chain(dbg.match_indices("inf")) {
        let before = if i == 0 { None } else { b.get(i - 1) };
        let after = b.get(i + 3);
        if boundary(before) && boundary(after) {
            return true;
        }
    }
    false
}

fn options<T: serde::de::DeserializeOwned>(json: &str) -> T {
    serde_json::from_str(json).unwrap()
}

fn omega(p: &Params, mode: usize) -> f64 {
    api::modal(p).unwrap().omega[mode - 1]
}

// ---------------------------------------------------------------------------------------------
// Defect 2: primaryConfigurations never returned (uncapped eigenvalue iteration on an all-zero
// companion matrix) and missed states at tiny loads.

/// Relative residual of eq. (33) as `a·sqrt(C² + 4(Γa² − σ)²) = F/ω` (no squares of F).
fn eq33_residual(md: &roller_battery::perturbation::primary::Modulation, a: f64, sigma: f64) -> f64 {
    let lhs = a * md.damping.hypot(2.0 * (md.gamma * a * a - sigma));
    let rhs = md.force / md.omega;
    (lhs - rhs).abs() / rhs
}

#[test]
fn defect2_primary_configurations_terminate_and_find_the_state_at_tiny_loads_and_no_damping() {
    let mut undamped = Params::default();
    undamped.damping = roller_battery::model::Damping::zero();
    // (mode, λ, ξ, basis, params)
    let cases: Vec<(usize, f64, f64, &str, Params)> = vec![
        (1, 1e-300, 0.0, "full", Params::default()),
        (1, 1e-160, 0.0, "full", Params::default()),
        (1, 1e-150, 0.0, "full", Params::default()),
        (1, 1e-300, 1.0, "full", undamped.clone()),
        (1, 8.27e-3, 1.0, "full", undamped),
        (2, 1e-300, 0.0, "full", Params::default()),
        (4, 1e-300, 0.0, "oneMode", Params::default()),
    ];
    for (mode, lambda, xi, basis, p) in cases {
        let w = omega(&p, mode);
        let json = format!(r#"{{"mode":{mode},"lambda":{lambda:e},"xi":{xi},"bigOmega":{w:e},"samples":8,"basis":"{basis}"}}"#);
        let o: PrimaryConfigurationOptions = options(&json);
        let p2 = p.clone();
        let r = within(30, move || api::primary_configurations(&p2, &o).map(|r| r.states.iter().map(|s| s.a).collect::<Vec<f64>>()))
            .unwrap_or_else(|| panic!("primaryConfigurations({json}) did not return within 30 s"));
        let amps = r.unwrap_or_else(|e| panic!("{json}: {}", e.message));
        // at σ = 0 without damping eq. (33) is 4Γ²a⁶ = (F/ω)²: exactly one state
        assert_eq!(amps.len(), 1, "{json}: states {amps:?}");
        let po: PrimaryOptions = options(&format!(r#"{{"mode":{mode},"lambda":{lambda:e},"xi":{xi},"basis":"{basis}","outputs":false}}"#));
        let md = api::primary_resonance(&p, &po).unwrap().modulation;
        let a = amps[0];
        assert!(eq33_residual(&md, a, w - md.omega) < 1e-9, "{json}: a = {a:e}, residual {:e}", eq33_residual(&md, a, w - md.omega));
        let expect = (md.force / (2.0 * md.omega * md.gamma.abs())).cbrt();
        assert!((a - expect).abs() <= 1e-9 * expect, "{json}: a = {a:e}, closed form {expect:e}");
    }
}

#[test]
fn defect2_the_number_of_states_follows_the_folds() {
    let p = Params::default();
    let po: PrimaryOptions = options(r#"{"lambda":8.27e-3,"n":2000,"outputs":false}"#);
    let r = api::primary_resonance(&p, &po).unwrap();
    let md = r.modulation;
    let mut f: Vec<f64> = r.folds.iter().map(|f| f.big_omega).collect();
    f.sort_by(f64::total_cmp);
    assert_eq!(f.len(), 2);
    for k in 0..=140 {
        let w = 0.33 + 0.0005 * k as f64;
        if (w - f[0]).abs() < 1e-5 || (w - f[1]).abs() < 1e-5 {
            continue;
        }
        let o: PrimaryConfigurationOptions = options(&format!(r#"{{"bigOmega":{w},"samples":4}}"#));
        let pc = within(30, {
            let p = p.clone();
            move || api::primary_configurations(&p, &o).unwrap()
        })
        .expect("returns");
        let want = if w > f[0] && w < f[1] { 3 } else { 1 };
        assert_eq!(pc.states.len(), want, "Ω = {w}: {:?}", pc.states.iter().map(|s| s.a).collect::<Vec<_>>());
        for s in &pc.states {
            assert!(eq33_residual(&md, s.a, w - md.omega) < 1e-9, "Ω = {w}, a = {}", s.a);
        }
    }
}

#[test]
fn defect2_rejected_damping_scale_terminates_with_a_named_error() {
    let p = Params::default();
    let w = omega(&p, 1);
    let o: PrimaryConfigurationOptions = options(&format!(r#"{{"lambda":1e-160,"xi":1e-200,"bigOmega":{w:e}}}"#));
    let r = within(30, move || api::primary_configurations(&p, &o).map(|r| r.states.len())).expect("returns");
    // either a state or a rule naming ξ: never a hang
    if let Err(e) = r {
        assert!(e.message.starts_with("options.xi: "), "{}", e.message);
    }
}

// ---------------------------------------------------------------------------------------------
// Defect 5: tiny positive values passed validation and failed under another field's name.

#[test]
fn defect5_meaningless_magnitudes_are_rejected_under_their_own_name() {
    type Set = fn(&mut Params, f64);
    let fields: Vec<(&str, Set)> = vec![
        ("cableMass", |p, v| p.cable_mass = v),
        ("beamEi", |p, v| p.beam_ei = v),
        ("spanLeft", |p, v| p.span_left = v),
        ("spanRight", |p, v| p.span_right = v),
        ("beamLength", |p, v| p.beam_length = v),
        ("beamMass", |p, v| p.beam_mass = v),
        ("cableTension", |p, v| p.cable_tension = v),
        ("mP[3]", |p, v| p.m_p[3] = v),
        ("mA[1]", |p, v| p.m_a[1] = v),
        ("mB[0]", |p, v| p.m_b[0] = v),
        ("mTb", |p, v| p.m_tb = v),
        ("dP[2]", |p, v| p.d_p[2] = v),
        ("contactStiffness[5]", |p, v| p.contact_stiffness[5] = v),
        ("damping.beam", |p, v| p.damping.beam = v),
        ("damping.thetaA[0]", |p, v| p.damping.theta_a[0] = v),
    ];
    for (name, set) in fields {
        for v in [1e-300, 5e-324] {
            let mut p = Params::default();
            set(&mut p, v);
            let e = api::modal(&p).err().unwrap_or_else(|| panic!("{name} = {v:e} was accepted"));
            assert!(e.message.starts_with(&format!("params.{name}: ")), "{name} = {v:e}: {}", e.message);
            assert!(e.message.contains("must be") && e.message.contains(" in ["), "{name}: {}", e.message);
        }
    }
    let mut p = Params::default();
    p.cable_mass = 1e-300;
    let e = api::modal(&p).unwrap_err();
    assert_eq!(e.message, "params.cableMass: must be in [0.001, 1000] kg/m (got 1e-300)");
}

struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64) / ((1u64 << 53) as f64)
    }
    /// log-uniform in [lo, hi]
    fn log(&mut self, lo: f64, hi: f64) -> f64 {
        (lo.ln() + (hi.ln() - lo.ln()) * self.next()).exp()
    }
}

/// Every scalar field moved alone by up to ±6 orders of magnitude from the case study, and
/// sets with all of them moved by up to ±2 orders: the analysis either succeeds with finite,
/// ascending frequencies or fails naming a field, with a rule; a factorization failure or an
/// ill-conditioned combination is reported as a combination (two groups of fields).
#[test]
fn defect5_within_the_ranges_modal_succeeds_or_names_the_combination() {
    let mut rng = Lcg(12);
    let scale: Vec<fn(&mut Params, f64)> = vec![
        |p, k| p.m_p.iter_mut().for_each(|v| *v *= k),
        |p, k| p.m_a.iter_mut().for_each(|v| *v *= k),
        |p, k| p.m_b.iter_mut().for_each(|v| *v *= k),
        |p, k| p.m_tb *= k,
        |p, k| p.cable_tension *= k,
        |p, k| p.cable_mass *= k,
        |p, k| p.span_left *= k,
        |p, k| p.span_right *= k,
        |p, k| p.beam_ei *= k,
        |p, k| p.beam_mass *= k,
        |p, k| p.beam_length *= k,
        |p, k| p.contact_stiffness.iter_mut().for_each(|v| *v *= k),
        |p, k| p.contact_stiffness[3] *= k,
        |p, k| p.damping.beam *= k,
    ];
    let (mut ok, mut rules, mut combos) = (0, 0, 0);
    for trial in 0..1200 {
        let mut p = Params::default();
        if trial < 600 {
            let f = &scale[trial % scale.len()];
            f(&mut p, rng.log(1e-6, 1e6));
        } else {
            for f in &scale {
                f(&mut p, rng.log(1e-2, 1e2));
            }
        }
        p.ne = 9 + (rng.next() * 60.0) as usize;
        p.nb = 1 + (rng.next() * 10.0) as usize % 10;
        match api::modal(&p) {
            Ok(m) => {
                assert!(m.omega.iter().all(|w| w.is_finite() && *w > 0.0) && m.omega.windows(2).all(|w| w[0] <= w[1]), "{p:?}");
                assert!(!has_non_finite(&format!("{m:?}")), "{p:?}");
                ok += 1;
            }
            Err(e) => {
                assert!(e.message.starts_with("params.") && e.message.len() <= 400, "{}", e.message);
                if e.message.contains("combination") {
                    combos += 1;
                } else {
                    assert!(e.message.contains(" in [") || e.message.contains("must be > 0") || e.message.contains("ordered"), "{}", e.message);
                    rules += 1;
                }
            }
        }
    }
    assert!(ok > 600, "ok {ok}, rules {rules}, combinations {combos}");
}

// ---------------------------------------------------------------------------------------------
// Defect 6: NaN or ±Infinity in OK results.

/// OK and finite, or an error naming one of `fields`.
fn finite_or_named<T: std::fmt::Debug>(what: &str, r: Result<T, api::ApiError>, fields: &[&str]) {
    match r {
        Ok(v) => assert!(!has_non_finite(&format!("{v:?}")), "{what}: a NaN or Infinity in the OK result"),
        Err(e) => assert!(fields.iter().any(|f| e.message.starts_with(&format!("{f}: ")) || e.message.starts_with(&format!("{f}["))), "{what}: {}", e.message),
    }
}

#[test]
fn defect6_no_nan_or_infinity_in_ok_results() {
    let p = Params::default();
    finite_or_named("primaryResonance xi 0", api::primary_resonance(&p, &options(r#"{"xi":0}"#)), &["options.xi"]);
    finite_or_named("backbone aMax 1e200", api::backbone(&p, &options(r#"{"mode":1,"aMax":1e200}"#)), &["options.aMax"]);
    finite_or_named(
        "primaryResonance mode 3, λ 1e100, σ ±1e300",
        api::primary_resonance(&p, &options(r#"{"mode":3,"lambda":1e100,"sigma":[-1e300,1e300]}"#)),
        &["options.lambda", "options.sigma"],
    );
    let x = vec![-1e308; 30];
    finite_or_named("configuration x = -1e308", api::configuration(&p, &api::ConfigurationOptions { x: Some(x), xs: vec![] }), &["options.x"]);
    let mut tiny = Params::default();
    tiny.beam_length = 5e-324;
    let x = vec![0.01; 30];
    finite_or_named("configuration beamLength 5e-324", api::configuration(&tiny, &api::ConfigurationOptions { x: Some(x), xs: vec![] }), &["params.beamLength"]);
    finite_or_named("backbone shapeSigma -1e300", api::backbone(&p, &options(r#"{"mode":1,"shapeSigma":-1e300}"#)), &["options.shapeSigma"]);
    finite_or_named(
        "primaryConfigurations λ 1e3 at ω1",
        api::primary_configurations(&p, &options(&format!(r#"{{"lambda":1e3,"bigOmega":{}}}"#, omega(&p, 1)))),
        &["options.lambda"],
    );
}

/// Found by the fuzz suite's long run (case 108282): at a tiny load without damping the fold's
/// residual was NaN (ωa/F overflowed and met a vanishing factor); also the phases.
#[test]
fn defect6_tiny_load_without_damping_gives_finite_folds_and_phases() {
    let p = Params::default();
    for json in [
        r#"{"basis":"oneMode","lambda":3.798976540829374e-263,"xi":0,"n":586}"#,
        r#"{"lambda":1e-300,"xi":0}"#,
        r#"{"mode":2,"lambda":2.3e-308,"xi":0,"sigma":[-0.5,0.5]}"#,
    ] {
        let r = api::primary_resonance(&p, &options(json));
        finite_or_named(json, r, &["options.lambda"]);
    }
}

// ---------------------------------------------------------------------------------------------
// Defect 7 (plain-Rust part): numbers printed with a few significant digits.

#[test]
fn defect7_messages_print_numbers_with_a_few_digits() {
    let p = Params::default();
    let mut msgs: Vec<String> = vec![];
    let sweep: TimeSweepOptions = options(r#"{"omega":[1e300,1e300]}"#);
    msgs.extend(api::time_sweep(&p, &sweep, &mut |_| true).err().map(|e| e.message));
    msgs.extend(api::primary_resonance(&p, &options(r#"{"sigma":[-1e300,1e300]}"#)).err().map(|e| e.message));
    msgs.extend(api::primary_resonance(&p, &options(r#"{"lambda":1e300}"#)).err().map(|e| e.message));
    let mut q = Params::default();
    q.cable_tension = 1e300;
    msgs.extend(api::modal(&q).err().map(|e| e.message));
    let mut q = Params::default();
    q.phi_r = 3.0;
    msgs.extend(api::modal(&q).err().map(|e| e.message));
    assert_eq!(msgs.len(), 5, "every call must fail: {msgs:?}");
    for m in &msgs {
        // significant digits of the longest number (leading zeros of 0.00107831 do not count)
        let longest = m.split(|c: char| !c.is_ascii_digit() && c != '.').map(|t| t.replace('.', "").trim_start_matches('0').len()).max().unwrap_or(0);
        assert!(longest <= 7, "a number with {longest} digits: {m}");
        assert!(m.len() <= 400, "{m}");
    }
    assert!(msgs[0].contains("1e300"), "{}", msgs[0]);
    assert!(msgs[4].contains("1.0472"), "{}", msgs[4]);
}

// ---------------------------------------------------------------------------------------------
// Defect 8 (plain-Rust part): progress at least every ~20 ms of work; a cancel on the last
// call is honoured.

#[test]
fn defect8_progress_comes_often_at_the_largest_size_and_a_cancel_stops_within_50_ms() {
    let mut p = Params::default();
    p.ne = 400;
    p.nb = 10;
    let o: TimeSweepOptions = options(r#"{"n":2,"periods":100,"stepsPerPeriod":10000,"omega":[0.36,0.37]}"#);
    let mut last: Option<Instant> = None;
    let mut gaps: Vec<Duration> = Vec::new();
    let mut partial = 0;
    let mut requested: Option<Instant> = None;
    let mut first: Option<Instant> = None;
    let r = api::time_sweep(&p, &o, &mut |pr| {
        let now = Instant::now();
        if pr.point.is_none() {
            partial += 1;
        }
        let t0 = *first.get_or_insert(now);
        if let Some(l) = last {
            gaps.push(now - l);
        }
        last = Some(now);
        if now - t0 >= Duration::from_millis(800) {
            requested.get_or_insert(now);
            return false;
        }
        true
    });
    let latency = requested.map(|t| t.elapsed());
    assert!(r.is_err(), "cancelled");
    assert!(partial >= 20, "only {partial} partial progress calls in 0.8 s");
    // (percentiles, not the maximum: other tests share the two cores and may preempt this one)
    gaps.sort();
    let (median, p99) = (gaps[gaps.len() / 2], gaps[gaps.len() * 99 / 100]);
    assert!(median <= Duration::from_millis(5) && p99 <= Duration::from_millis(20), "progress calls {median:?} (median), {p99:?} (99th percentile) apart");
    assert!(latency.expect("a cancel was requested") <= Duration::from_millis(50), "cancel took {latency:?}");
}

#[test]
fn defect8_false_on_the_last_call_cancels_too() {
    let p = Params::default();
    let o: TimeSweepOptions = options(r#"{"n":1,"periods":2,"omega":[0.36,0.36],"direction":"up"}"#);
    let mut calls = 0;
    let r = api::time_sweep(&p, &o, &mut |pr| {
        calls += 1;
        pr.point.is_none() // false on the (only, last) point
    });
    let e = r.err().expect("a false on the last call cancels");
    assert!(e.message.contains("cancelled"), "{}", e.message);
    assert!(calls >= 1);
}
