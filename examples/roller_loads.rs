//! Roller loads and lift-off of the default case (issue 13): the numbers of the README.
//!
//! `cargo run --release --example roller_loads -- [lambda=8.27e-3] [sweep=60] [periods=500] [spp=40]`
//!
//! Prints, for mode 1 at λ: the static loads, and for the asymptotic FRC (eq. 33, x1 + x2), the
//! exact periodic responses (harmonic balance, roller loads) and a time sweep (paper protocol by
//! default): the smallest lift-off margin with its Ω and roller, the first lift-off and overload
//! as Ω rises (Ω, km/h with the paper's interwire distance, roller), and the invalid points.
use roller_battery::api::loads::RollerSummary;
use roller_battery::api::{periodic_response, primary_resonance, time_sweep, PeriodicOptions, PrimaryOptions, TimeSweepOptions};
use roller_battery::model::{Params, System};

fn main() {
    let (mut lambda, mut n, mut periods, mut spp) = (8.27e-3, 60usize, 500usize, 40usize);
    for a in std::env::args().skip(1) {
        let (k, v) = a.split_once('=').expect("key=value");
        match k {
            "lambda" => lambda = v.parse().unwrap(),
            "sweep" => n = v.parse().unwrap(),
            "periods" => periods = v.parse().unwrap(),
            "spp" => spp = v.parse().unwrap(),
            _ => panic!("unknown key {k}"),
        }
    }
    let p = Params::default();
    let sys = System::new(&p).unwrap();
    // Ω = 2π V t_c / L_per with the paper's L_per (V = 2.8e−2 ↔ Ω = 7.5, nondimensional; SPEC §4)
    let lper = 2.0 * std::f64::consts::PI * 2.8e-2 / 7.5 * sys.scales.length;
    let kmh = |w: f64| w * lper / (2.0 * std::f64::consts::PI * sys.scales.tc) * 3.6;
    println!("L_per = {lper:.5} m, t_c = {:.6e} s: Ω = 1 ↔ {:.3} km/h", sys.scales.tc, kmh(1.0));
    let report = |name: &str, s: &RollerSummary, secs: f64| {
        println!("\n{name} ({secs:.2} s)");
        println!("  static loads [kN]: {:?}", s.static_loads.map(|v| (v / 10.0).round() / 100.0));
        println!("  K_i f_c per unit Δ [N]: {:?}, allowable {} kN", s.stiffness.map(|v| v.round()), s.allowable_load / 1e3);
        if let Some(e) = &s.min_margin {
            println!("  smallest margin {:.4} at {} = {:.5} ({:.2} km/h), roller P{}, stable {:?}", e.value, s.parameter, e.param, kmh(e.param), e.roller, e.stable);
        }
        if let Some(e) = &s.min_margin_stable {
            println!("  smallest margin on stable points {:.4} at {:.5} ({:.2} km/h), roller P{}", e.value, e.param, kmh(e.param), e.roller);
        }
        if let Some(e) = &s.max_load_ratio {
            println!("  largest load ratio {:.4} at {:.5}, roller P{}", e.value, e.param, e.roller);
        }
        match &s.first_lift_off {
            Some(f) => println!("  first lift-off: Ω = {:.5} ({:.2} km/h), roller P{}, branch {}, stable {:?}", f.param, kmh(f.param), f.roller, f.branch, f.stable),
            None => println!("  no lift-off"),
        }
        match &s.first_overload {
            Some(f) => println!("  first overload: Ω = {:.5} ({:.2} km/h), roller P{}", f.param, kmh(f.param), f.roller),
            None => println!("  no overload"),
        }
        println!("  points outside the model: {} ({} stable); crossings {}", s.invalid_points, s.invalid_stable_points, s.failures.len());
    };
    let t = std::time::Instant::now();
    let po = PrimaryOptions { mode: 1, lambda, force_kn: None, profile_mm: None, xi: 1.0, sigma: [-0.06, 0.06], n: 400, basis: roller_battery::api::Basis::Full, outputs: true };
    let r = primary_resonance(&p, &po).unwrap();
    report("asymptotic FRC (eq. 33, x1 + x2), mode 1", r.roller_loads.as_ref().unwrap(), t.elapsed().as_secs_f64());
    let t = std::time::Instant::now();
    let o = PeriodicOptions { lambda, omega: [0.30, 0.40], ..Default::default() };
    let h = periodic_response(&p, &o, &mut |_| true).unwrap();
    report("exact periodic responses (harmonic balance, roller loads)", &h.roller_loads, t.elapsed().as_secs_f64());
    // the smallest λ with lift-off along each FRC: a scan up from 1e−5 by factors 1.25 to the
    // first λ whose smallest margin is ≤ 0 (the margin need not be monotonic in λ over the
    // whole range once the FRC folds), then bisection in log λ inside that bracket
    let bisect = |name: &str, margin: &dyn Fn(f64) -> f64| {
        let t = std::time::Instant::now();
        let mut lo = 1e-5f64;
        let mut hi = lo;
        while margin(hi) > 0.0 {
            lo = hi;
            hi *= 1.25;
            if hi > lambda {
                println!("\n{name}: no lift-off up to λ = {lambda:.3e}");
                return;
            }
        }
        for _ in 0..30 {
            let mid = (lo * hi).sqrt();
            if margin(mid) > 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
            if hi / lo < 1.001 {
                break;
            }
        }
        println!("\n{name}: lift-off from λ = {:.4e} ({:.3} kN per roller; {:.1}× below the paper's λ) ({:.1} s)", hi, hi * sys.scales.force / 1e3, lambda / hi, t.elapsed().as_secs_f64());
    };
    bisect("asymptotic FRC", &|l| {
        let po = PrimaryOptions { lambda: l, ..po.clone() };
        primary_resonance(&p, &po).unwrap().roller_loads.unwrap().min_margin.unwrap().value
    });
    bisect("exact periodic responses (stable points)", &|l| {
        let o = PeriodicOptions { lambda: l, subharmonic: 1, convergence: false, compare: false, ..o.clone() };
        let h = periodic_response(&p, &o, &mut |_| true).unwrap();
        h.roller_loads.min_margin_stable.map(|e| e.value).unwrap_or(1.0)
    });
    let t = std::time::Instant::now();
    let so: TimeSweepOptions = serde_json::from_value(serde_json::json!({ "omega": [0.30, 0.40], "n": n, "periods": periods, "stepsPerPeriod": spp, "lambda": lambda })).unwrap();
    let s = time_sweep(&p, &so, &mut |_| true).unwrap();
    report(&format!("time sweep ({n} frequencies up and down, {periods} periods, T/{spp})"), &s.roller_loads.summary, t.elapsed().as_secs_f64());
}
