//! Unilateral contact (issue 23) and balancer end stops (issue 26) in the exact model and the
//! time integrator: bit-identity below lift-off and inside the stops, the exact piecewise
//! tangent (with the Woodbury correction of lifted rollers), energy balance and convergence
//! across lift-off, the lift-off load at Ω = 0.35, bounded runs with stops and the runaway
//! verdict without them. Numbers in docs/VALIDATION.md (`cargo run --release --example
//! contact_probe`).

use roller_battery::integrator::sweep::{time_sweep, Direction, SweepOptions};
use roller_battery::integrator::{GenAlpha, GenAlphaOptions, IntegrationError};
use roller_battery::modal::modal_analysis;
use roller_battery::model::params::{ContactLaw, Stops};
use roller_battery::model::system::AngleTangent;
use roller_battery::model::{Damping, Linear, Params, System};

const TAU: f64 = 2.0 * std::f64::consts::PI;

/// The lift-off load at Ω = 0.35 on the lower branch (bilateral = unilateral below it),
/// T/40, from rest, smallest N_i over the last 10 of 1500 periods: measured by bisection with
/// `cargo run --release --example contact_probe -- liftoff 0.35`.
const LIFT_OFF_LAMBDA: f64 = 9.967e-3;

fn sweep_options(omega: [f64; 2], n: usize, periods: usize, lambda: f64) -> SweepOptions {
    SweepOptions { omega, n, direction: Direction::Up, periods, steps_per_period: 40, lambda, rho_inf: 0.8, measure_periods: 10, early_stop: None, mode: 0, frames_at: None, frame_samples: 0, modal_load: false }
}

fn with(contact: ContactLaw, stops: Stops) -> Params {
    Params { contact, stops, ..Params::default() }
}

/// A pseudo-random state of small amplitude (every roller in contact, inside any stops).
fn small_state(n: usize, seed: u64, scale: f64) -> Vec<f64> {
    let mut s = seed;
    (0..n)
        .map(|_| {
            s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            scale * (((s >> 11) as f64 / (1u64 << 53) as f64) - 0.5)
        })
        .collect()
}

fn kernel(sys: &System, x: &[f64], v: &[f64], a: &[f64]) -> (Vec<f64>, AngleTangent) {
    let mut r = vec![0.0; sys.n];
    let mut t = AngleTangent::default();
    let f = [3e-3, -2e-3, 1e-3, 0.0, 4e-3, -1e-3, 2e-3, 5e-3];
    sys.residual_tangent_loads_into(x, v, a, &f, 0.01, 0.1, &mut r, &mut t);
    (r, t)
}

/// Below lift-off and inside the stops every kernel is bit-identical to the bilateral model
/// without stops: residuals and the angle tangent blocks.
#[test]
fn kernels_are_bit_identical_in_contact_and_inside_the_stops() {
    let base = System::new(&with(ContactLaw::Bilateral, Stops::off())).unwrap();
    let uni = System::new(&with(ContactLaw::Unilateral, Stops::off())).unwrap();
    let stops = System::new(&with(ContactLaw::Unilateral, Stops { angle: [1.5; 7], damping: [5.0; 7], ..Stops::on() })).unwrap();
    for seed in 1..20 {
        let x = small_state(base.n, seed, 1e-5);
        let v = small_state(base.n, seed + 100, 1e-3);
        let a = small_state(base.n, seed + 200, 1e-2);
        assert!(uni.contact_margins(&x).iter().all(|&m| m > 0.0));
        let (r0, t0) = kernel(&base, &x, &v, &a);
        for sys in [&uni, &stops] {
            let (r1, t1) = kernel(sys, &x, &v, &a);
            assert_eq!(r0, r1);
            assert_eq!((t0.a, t0.b, t0.c, t0.lifted), (t1.a, t1.b, t1.c, t1.lifted));
            assert_eq!(base.residual(&x, &v, &a, 2e-3), sys.residual(&x, &v, &a, 2e-3));
            assert_eq!(base.potential_energy(&x), sys.potential_energy(&x));
        }
    }
}

/// A sweep from rest that never lifts off (λ = 1e−3, below the transient's lift-off: from
/// rest the start transient overshoots the steady state, so 0.99 λ_lift-off would lift off
/// and run away) is bit-identical with unilateral contact and with stops that are never
/// reached, although both go through the integrator's switching-instant path.
#[test]
fn sweep_below_lift_off_is_bit_identical() {
    let run = |p: &Params| {
        let sys = System::new(p).unwrap();
        let lin = Linear::new(&sys);
        let md = modal_analysis(&sys, &lin).unwrap();
        time_sweep(&sys, &lin, &md.shape(0), &sweep_options([0.34, 0.35], 2, 300, 1e-3), &mut |_| true).unwrap()
    };
    let r0 = run(&with(ContactLaw::Bilateral, Stops::off()));
    for p in [with(ContactLaw::Unilateral, Stops::off()), with(ContactLaw::Unilateral, Stops { angle: [1.5; 7], ..Stops::on() })] {
        let r1 = run(&p);
        for (a, b) in r0.up.iter().zip(&r1.up) {
            assert_eq!((a.modal_amplitude, a.p8, a.a2, a.b1, a.c, a.steps), (b.modal_amplitude, b.p8, b.a2, b.b1, b.c, b.steps));
            assert_eq!((a.contact_min, a.contact_max), (b.contact_min, b.contact_max));
            assert_eq!(a.events, b.events);
            assert_eq!(a.events.contact_fraction, [1.0; 8]);
            assert_eq!(a.events.liftoffs_per_period, [0.0; 8]);
        }
    }
}

/// The lift-off load: at 0.99 λ every roller keeps its contact, at 1.01 λ one loses it
/// (bilateral model, lower branch, Ω = 0.35).
#[test]
fn lift_off_load_at_omega_0_35() {
    let p = with(ContactLaw::Bilateral, Stops::off());
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    let md = modal_analysis(&sys, &lin).unwrap();
    let frac = |l: f64| {
        let r = time_sweep(&sys, &lin, &md.shape(0), &sweep_options([0.35, 0.35], 1, 1500, l), &mut |_| true).unwrap();
        r.up[0].events.contact_fraction.iter().copied().fold(1.0, f64::min)
    };
    assert_eq!(frac(0.99 * LIFT_OFF_LAMBDA), 1.0);
    assert!(frac(1.01 * LIFT_OFF_LAMBDA) < 1.0);
}

/// The integrator's iteration matrix with lifted rollers and engaged stops is the exact
/// Jacobian of the step residual (the structured one with the interface correction against
/// every column by jets), and accepted steps solve the step equations (the Woodbury solve).
#[test]
fn lifted_rollers_and_engaged_stops_keep_the_exact_iteration_matrix() {
    let p = with(ContactLaw::Unilateral, Stops { angle: [0.02; 7], ..Stops::on() });
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    let opt = GenAlphaOptions { rho_inf: 0.8, h: 0.05, tol: 1e-12, atol: 1e-14, max_iter: 40, refresh_after: 5 };
    let mut ig = GenAlpha::new(&sys, &lin, opt, 8e-3, 0.35);
    let mut x = small_state(sys.n, 7, 1e-4);
    // lift rollers P4 and P7 off (the node moves away by 30 times the static compression) and
    // push θA1 beyond its stop
    for i in [3usize, 6] {
        x[sys.contact_dof[i]] += 30.0 * sys.preload[i] / sys.contact_k[i];
    }
    x[0] = 0.025;
    let v = small_state(sys.n, 8, 1e-3);
    let a = small_state(sys.n, 9, 1e-2);
    let m = sys.contact_margins(&x);
    assert!(m[3] < 0.0 && m[6] < 0.0 && m.iter().any(|&v| v > 0.0), "{m:?}");
    let s = ig.tangent(&x, &v, &a, 0.3);
    let sf = ig.tangent_full(&x, &v, &a, 0.3);
    let err = (&s - &sf).amax() / sf.amax();
    assert!(err < 1e-12, "structured vs jets: {err:e}");
    // steps from that state solve the step equations
    ig.set_state(0.0, &x, &v).unwrap();
    let mut saved = GenAlpha::new(&sys, &lin, opt, 8e-3, 0.35);
    let mut lifted_steps = 0;
    let mut its = vec![];
    for _ in 0..40 {
        (saved.t, saved.x, saved.v, saved.acc, saved.aux) = (ig.t, ig.x.clone(), ig.v.clone(), ig.acc.clone(), ig.aux.clone());
        let (before, it0) = (ig.stats.switches, ig.stats.iterations);
        ig.step().unwrap();
        if ig.stats.switches > before || ig.stats.substeps > 0 {
            continue; // a split step is not one step of size h from the saved state
        }
        if sys.contact_margins(&ig.x).iter().any(|&m| m < 0.0) {
            lifted_steps += 1;
            // the exact (corrected) matrix: Newton converges in a few updates at tol 1e−12
            // (measured 4–5; with the correction switched off, D too stiff by β' K_i: 20–26)
            its.push(ig.stats.iterations - it0);
        }
        let (r, _, _) = saved.step_residual(&ig.acc);
        let scale = sys.mass_matrix(&ig.x) * nalgebra::DVector::from_column_slice(&ig.acc);
        let rel = r.iter().fold(0.0f64, |m, v| m.max(v.abs())) / scale.amax();
        assert!(rel < 1e-9, "relative step residual {rel:e}");
    }
    assert!(lifted_steps >= 5, "{lifted_steps} whole steps with a lifted roller");
    assert!(its.iter().all(|&k| k <= 6), "Newton updates per lifted step: {its:?}");
}

/// Free vibration of the undamped battery from a mode-1 displacement at which rollers P1–P3
/// start lifted off (margins −0.05…−0.3 of the static load): returns (q1, q̇1/ω1) at the end,
/// the largest relative energy drift and the located switches.
fn free_run(law: ContactLaw, spp: usize, periods: usize, locate: bool, rho: f64) -> ([f64; 2], f64, usize) {
    let mut p = with(law, Stops::off());
    p.damping = Damping::zero();
    free_run_params(&p, None, spp, periods, locate, rho)
}

/// [`free_run`] for any parameters and a mode-1 amplitude (None: 1.05 times the one at which
/// the first roller reaches lift-off, linear estimate).
fn free_run_params(p: &Params, amp: Option<f64>, spp: usize, periods: usize, locate: bool, rho: f64) -> ([f64; 2], f64, usize) {
    let sys = System::new(p).unwrap();
    let lin = Linear::new(&sys);
    let md = modal_analysis(&sys, &lin).unwrap();
    let (w1, psi) = (md.omega[0], md.shape(0));
    let m = sys.contact_margins(&psi.iter().map(|v| 1e-6 * v).collect::<Vec<_>>());
    let worst = (0..8).map(|i| ((m[i] - sys.preload[i]) / sys.preload[i]).abs()).fold(0.0, f64::max) / 1e-6;
    let amp = amp.unwrap_or(1.05 / worst);
    let h = TAU / w1 / spp as f64;
    let opt = GenAlphaOptions { rho_inf: rho, h, tol: 1e-12, atol: 1e-14, max_iter: 40, refresh_after: 5 };
    let mut ig = GenAlpha::new(&sys, &lin, opt, 0.0, 1.0);
    ig.locate_events = locate;
    let x0: Vec<f64> = psi.iter().map(|v| amp * v).collect();
    ig.set_state(0.0, &x0, &vec![0.0; sys.n]).unwrap();
    let e0 = sys.kinetic_energy(&ig.x, &ig.v) + sys.potential_energy(&ig.x);
    let mut drift: f64 = 0.0;
    for _ in 0..periods * spp {
        ig.step().unwrap();
        let e = sys.kinetic_energy(&ig.x, &ig.v) + sys.potential_energy(&ig.x);
        drift = drift.max((e - e0).abs() / e0);
    }
    let mpsi = &lin.m * &psi;
    let q: f64 = mpsi.iter().zip(&ig.x).map(|(a, b)| a * b).sum();
    let qd: f64 = mpsi.iter().zip(&ig.v).map(|(a, b)| a * b).sum();
    ([q, qd / w1], drift, ig.stats.switches)
}

/// Convergence over one mode-1 period with lift-offs and landings, ρ∞ = 0.5, h = T1/160 …
/// T1/2560: the mean order of (q1, q̇1/ω1) over the four halvings is second order with the
/// switching instants located, as without lift-off (bilateral). Measured: bilateral 1.97,
/// unilateral located 2.56, straddled 2.46 (the force is continuous, so a straddled switch
/// costs O(h²) too; docs/VALIDATION.md).
#[test]
fn convergence_order_across_lift_off() {
    let order = |law, locate| {
        let ends: Vec<[f64; 2]> = (0..5).map(|k| free_run(law, 160 << k, 1, locate, 0.5).0).collect();
        let d: Vec<f64> = (0..4).map(|k| (0..2).map(|j| (ends[k][j] - ends[k + 1][j]).abs()).fold(0.0, f64::max)).collect();
        (d[0] / d[3]).log2() / 3.0
    };
    let ob = order(ContactLaw::Bilateral, true);
    let ou = order(ContactLaw::Unilateral, true);
    assert!((1.8..2.3).contains(&ob), "bilateral order {ob:.2}");
    assert!(ou >= 1.8, "unilateral order {ou:.2}");
    // the window does contain switches
    assert!(free_run(ContactLaw::Unilateral, 160, 1, true, 0.5).2 >= 5);
}

/// Energy balance with the stops engaged (undamped free mode-1 vibration, amplitude 0.02, stops
/// at 0.02 rad, bilateral contact, ρ∞ = 1, 5 periods, 64 stop contacts): located, the drift
/// falls as 1.7e−4, 1.8e−5, 1.1e−6 at T1/160, T1/320, T1/640; straddled 9.9e−3, 1.9e−3,
/// 4.3e−4 (`contact_probe -- stopsenergy 0 0.02`).
#[test]
fn energy_is_conserved_across_stop_impacts() {
    let mut p = with(ContactLaw::Bilateral, Stops { angle: [0.02; 7], ..Stops::on() });
    p.damping = Damping::zero();
    let run = |spp: usize, locate: bool| free_run_params(&p, Some(0.02), spp, 5, locate, 1.0);
    let (_, d320, sw) = run(320, true);
    let (_, d640, _) = run(640, true);
    let (_, s640, _) = run(640, false);
    assert!(sw > 30, "{sw} stop switches");
    assert!(d320 < 3e-5 && d640 < 2e-6, "located drift {d320:e}, {d640:e}");
    assert!(s640 > 100.0 * d640, "straddled {s640:e} vs located {d640:e}");
}

/// Energy balance over 10 undamped mode-1 periods with repeated contact loss (ρ∞ = 1: no
/// numerical dissipation): with the switching instants located the drift falls with the step
/// (measured 1.0e−6 at T1/1280, 1.9e−7 at T1/2560) while straddled switches leave 1.6e−5 and
/// 2.0e−5.
#[test]
fn energy_is_conserved_across_contact_loss() {
    let (_, d1280, sw) = free_run(ContactLaw::Unilateral, 1280, 10, true, 1.0);
    let (_, d2560, _) = free_run(ContactLaw::Unilateral, 2560, 10, true, 1.0);
    let (_, s1280, _) = free_run(ContactLaw::Unilateral, 1280, 10, false, 1.0);
    assert!(sw > 100, "{sw} switches");
    assert!(d1280 < 2e-6, "drift at T/1280: {d1280:e}");
    assert!(d2560 < 4e-7, "drift at T/2560: {d2560:e}");
    assert!(s1280 > 5.0 * d1280, "straddled {s1280:e} vs located {d1280:e}");
}

/// The bilateral steady state at Ω = 0.35, λ = 1.01 λ_lift-off (1500 periods from rest), then
/// continued with the unilateral law for up to 500 periods.
fn unilateral_after_bilateral(stops: Stops) -> (Result<(), IntegrationError>, f64, usize) {
    let (w, lambda) = (0.35, 1.01 * LIFT_OFF_LAMBDA);
    let pb = with(ContactLaw::Bilateral, Stops::off());
    let sb = System::new(&pb).unwrap();
    let lin = Linear::new(&sb);
    let opt = GenAlphaOptions { rho_inf: 0.8, h: TAU / w / 40.0, tol: 1e-9, atol: 1e-13, max_iter: 30, refresh_after: 5 };
    let mut ib = GenAlpha::new(&sb, &lin, opt, lambda, w);
    for _ in 0..1500 * 40 {
        ib.step().unwrap();
    }
    let su = System::new(&with(ContactLaw::Unilateral, stops)).unwrap();
    let mut ig = GenAlpha::new(&su, &lin, opt, lambda, w);
    ig.set_state(ib.t, &ib.x, &ib.v).unwrap();
    let mut th: f64 = 0.0;
    for _ in 0..500 * 40 {
        if let Err(e) = ig.step() {
            return (Err(e), th, ig.stats.switches);
        }
        th = th.max(ig.x[..7].iter().fold(0.0f64, |m, v| m.max(v.abs())));
    }
    (Ok(()), th, ig.stats.switches)
}

/// With the default stops on, the unilateral battery slightly above the lift-off load stays
/// bounded for 500 periods, with contact loss and switches: the balancers hit their stops
/// (largest angle measured 0.28 rad, against the 0.087 rad travel: at T/40 an A stop's
/// half period, π/√(k_s/J) ≈ 0.66, is 1.5 steps, so the impacts are not resolved and the
/// penetration is not converged in the step; the bound 1 rad is a third of the runaway limit).
#[test]
fn unilateral_with_stops_stays_bounded_above_lift_off() {
    let (r, th, sw) = unilateral_after_bilateral(Stops::on());
    assert!(r.is_ok(), "{}", r.unwrap_err());
    assert!(th > roller_battery::model::params::DEFAULT_STOP_ANGLE && th < 1.0, "largest angle {th}");
    assert!(sw > 1000, "{sw} switches");
}

/// Without stops the same run ends with the runaway verdict naming the released rollers, the
/// balancer and the time (measured: in period 72).
#[test]
fn unilateral_without_stops_runs_away_with_a_named_verdict() {
    let (r, _, _) = unilateral_after_bilateral(Stops::off());
    let e = r.expect_err("the battery must run away");
    let IntegrationError::Runaway { angle, released, t, .. } = e else { panic!("{e}") };
    assert!(angle.abs() > 3.0 && released.iter().any(|&r| r) && t.is_finite());
    let msg = e.to_string();
    assert!(msg.contains("released; balancer ") && msg.contains(" rad at t = "), "{msg}");
}

/// Through the API: a unilateral time sweep from rest above the lift-off load runs away and
/// is a named error (params.stops), never a point.
#[test]
fn api_time_sweep_reports_the_runaway() {
    use roller_battery::api::{time_sweep, TimeSweepOptions};
    let p = with(ContactLaw::Unilateral, Stops::off());
    let o: TimeSweepOptions = serde_json::from_str(r#"{"omega":[0.35,0.35],"n":1,"direction":"up","periods":100,"lambda":0.010067}"#).unwrap();
    let e = time_sweep(&p, &o, &mut |_| true).expect_err("runaway");
    assert_eq!(e.field, "params.stops");
    assert!(e.message.contains("ran away") && e.message.contains("released"), "{}", e.message);
    // with the stops the same sweep returns a point with its contact report
    let p = with(ContactLaw::Unilateral, Stops::on());
    let r = time_sweep(&p, &o, &mut |_| true).unwrap();
    let q = &r.sweep.up[0];
    assert!(q.modal_amplitude.is_finite());
    assert!(q.events.contact_fraction.iter().any(|&f| f < 1.0));
    assert!(q.events.max_gap_mm.iter().any(|&g| g > 0.0));
    assert!(q.events.stop_impacts_per_period.iter().any(|&c| c > 0.0));
}

/// Old JSON without `contact` and `stops` stays valid (bilateral, stops off), and the new
/// fields are validated by name.
#[test]
fn parameters_default_and_validate_by_name() {
    let mut v = serde_json::to_value(Params::default()).unwrap();
    let obj = v.as_object_mut().unwrap();
    obj.remove("contact");
    obj.remove("stops");
    let p: Params = serde_json::from_value(v).unwrap();
    assert_eq!((p.contact, p.stops.enabled), (ContactLaw::Bilateral, false));
    let mut q = Params::default();
    q.stops.angle[3] = 0.0;
    assert!(q.validate().unwrap_err().to_string().contains("stops.angle[3]"));
    let mut q = Params::default();
    q.stops.stiffness[6] = -1.0;
    assert!(q.validate().unwrap_err().to_string().contains("stops.stiffness[6]"));
    let p: Params = serde_json::from_str(&serde_json::to_string(&Params { contact: ContactLaw::Unilateral, ..Params::default() }).unwrap()).unwrap();
    assert_eq!(p.contact, ContactLaw::Unilateral);
    assert!(serde_json::to_string(&p).unwrap().contains(r#""contact":"unilateral""#));
}

/// The paper's load from rest (λ = 8.27e−3, Ω = 0.35, the sweep protocol's 500 periods at
/// T/40) with unilateral contact: at this load the bilateral steady state keeps every contact
/// (margin 0.238), but the start transient lifts rollers off. With the stops the integration
/// stays bounded for the 500 periods, and it does not settle back into contact: the battery
/// keeps bouncing between rope and stops (measured over the last 10 periods: contact fractions
/// 0.13–0.29, 8.5–10.3 lift-offs per period per roller, stop impacts up to 10 per period; the
/// roller loads λ cos Ωt keep acting on released rollers, see docs/VALIDATION.md). Without the
/// stops the start transient runs away with the verdict.
#[test]
fn paper_load_from_rest_unilateral() {
    let run = |p: &Params| {
        let sys = System::new(p).unwrap();
        let lin = Linear::new(&sys);
        let md = modal_analysis(&sys, &lin).unwrap();
        time_sweep(&sys, &lin, &md.shape(0), &sweep_options([0.35, 0.35], 1, 500, 8.27e-3), &mut |_| true)
    };
    let u = run(&with(ContactLaw::Unilateral, Stops::on())).expect("bounded with the stops");
    let q = &u.up[0];
    assert_eq!(q.periods, 500);
    assert!(q.modal_amplitude.is_finite() && q.p8.is_finite());
    assert!(q.events.contact_fraction.iter().all(|&f| f < 0.5), "{:?}", q.events);
    assert!(q.events.stop_impacts_per_period[..4].iter().all(|&c| c > 1.0), "{:?}", q.events);
    let e = run(&with(ContactLaw::Unilateral, Stops::off())).expect_err("runaway from rest");
    assert!(e.to_string().contains("released; balancer "), "{e}");
}

/// Bad values of the new fields are named by the API's reader: an unknown contact law, a stop
/// array of the wrong length, a stop angle out of its range.
#[test]
fn bad_contact_and_stop_values_are_named() {
    use roller_battery::api::input::{read, Plain};
    let mut v = serde_json::to_value(Params::default()).unwrap();
    v["contact"] = serde_json::json!("sideways");
    let e = read::<Params>(&Plain::from_json(&v), "params", false).unwrap_err();
    assert_eq!(e.path, "params.contact", "{e}");
    let mut v = serde_json::to_value(Params::default()).unwrap();
    v["stops"]["angle"] = serde_json::json!([0.1, 0.1]);
    let e = read::<Params>(&Plain::from_json(&v), "params", false).unwrap_err();
    assert!(e.path.starts_with("params.stops.angle"), "{e}");
    let mut v = serde_json::to_value(Params::default()).unwrap();
    v["stops"]["angle"][2] = serde_json::json!(2.0);
    let p = read::<Params>(&Plain::from_json(&v), "params", false).unwrap();
    let e = roller_battery::api::ApiError::from(p.validate().unwrap_err());
    assert_eq!(e.field, "params.stops.angle[2]", "{}", e.message);
    assert!(e.message.contains("1.5"), "{}", e.message);
}
