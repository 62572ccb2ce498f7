//! `periodicResponse` from the command line: exact periodic responses by harmonic balance.
//!
//! `cargo run --release --example periodic -- [omega|lambda] [key=value ...]`, keys as the JS
//! options (`lambda`, `omega0`, `omega1`, `bigOmega`, `lambda0`, `lambda1`, `harmonics`, `mode`,
//! `modes=1,3`, `load=mode`, `subharmonic`, `stabilitySteps`, `maxStep`, `maxSteps`, `xi`).
//! Prints each branch (every `every`-th point), the special points, the truncation check and
//! the asymptotic comparison, and the time.
use roller_battery::api::{periodic_response, Continuation, PeriodicOptions, SweepLoad};
use roller_battery::model::Params;

fn main() {
    let mut o = PeriodicOptions::default();
    let mut every = 1usize;
    for a in std::env::args().skip(1) {
        if a == "lambda" {
            o.continuation = Continuation::Lambda;
            continue;
        }
        if a == "omega" {
            continue;
        }
        let (k, v) = a.split_once('=').expect("key=value");
        let f = || v.parse::<f64>().expect("number");
        match k {
            "lambda" => o.lambda = f(),
            "omega0" => o.omega[0] = f(),
            "omega1" => o.omega[1] = f(),
            "bigOmega" => o.big_omega = Some(f()),
            "lambda0" => o.lambda_range[0] = f(),
            "lambda1" => o.lambda_range[1] = f(),
            "harmonics" => o.harmonics = Some(v.parse().unwrap()),
            "mode" => o.mode = v.parse().unwrap(),
            "modes" => o.modes = Some(v.split(',').map(|s| s.parse().unwrap()).collect()),
            "load" => o.load = if v == "mode" { SweepLoad::Mode } else { SweepLoad::Rollers },
            "subharmonic" => o.subharmonic = v.parse().unwrap(),
            "stabilitySteps" => o.stability_steps = v.parse().unwrap(),
            "maxStep" => o.max_step = f(),
            "maxSteps" => o.max_steps = v.parse().unwrap(),
            "xi" => o.xi = f(),
            "every" => every = v.parse().unwrap(),
            "stability" => o.stability = v == "true",
            _ => panic!("unknown key {k}"),
        }
    }
    let p = Params::default();
    let t0 = std::time::Instant::now();
    let r = periodic_response(&p, &o, &mut |_| true).unwrap_or_else(|e| panic!("{}", e.message));
    let el = t0.elapsed().as_secs_f64();
    for (bi, b) in r.branches.iter().enumerate() {
        println!("branch {bi}: {} (nu {}) parent {:?}: {} points, stop {:?}, steps {}, rejected {}, jacobians {}", b.kind, b.nu, b.parent.as_ref().map(|p| (p.branch, p.index)), b.big_omega.len(), b.stop, b.steps, b.rejected, b.jacobians);
        for i in (0..b.big_omega.len()).step_by(every.max(1)) {
            let amps: Vec<String> = b.amplitudes.iter().zip(&b.sub_amplitudes).map(|(a, s)| format!("{:.5}/{:.5}", a[i], s[i])).collect();
            let sp: Vec<String> = r.special_points.iter().filter(|s| s.branch == bi && s.index == i).map(|s| format!("{:?}", s.kind)).collect();
            println!(
                "  {i:4} Omega {:.5} lambda {:.4e} a {:.5} [{}] stable {:?} |rho| {:.5} top {:.1e} {}",
                b.big_omega[i],
                b.lambda[i],
                b.amplitude[i],
                amps.join(" "),
                b.stable[i],
                b.max_multiplier[i].unwrap_or(f64::NAN),
                b.top_share[i],
                sp.join(",")
            );
        }
    }
    for s in &r.special_points {
        println!("special {:?} branch {} index {} Omega {:.5} lambda {:.5e} a {:.5} sub {:.5}", s.kind, s.branch, s.index, s.big_omega, s.lambda, s.amplitude, s.sub_amplitude);
    }
    if let Some(c) = &r.convergence {
        println!("convergence: H {} a {:.6} vs H {} {:?} change {:?}, top share max {:.2e}", c.harmonics, c.amplitude, c.check_harmonics, c.amplitude_check, c.relative_change, c.top_share_max);
    }
    if let Some(c) = &r.comparison {
        println!("comparison: max |diff| {:.3}, exceeds {:?}", c.max_abs_difference, c.exceeds);
    }
    for n in &r.notes {
        println!("note: {n}");
    }
    println!("time {el:.3} s");
}
