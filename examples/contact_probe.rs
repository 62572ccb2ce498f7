//! Probe of the piecewise laws (issues 23, 26): largest balancer angles and the smallest
//! contact margin of the bilateral model on a sweep window, the lift-off load at one Ω, and a
//! unilateral run. `cargo run --release --example contact_probe -- <mode> [args]`
//! - `W LAMBDA PERIODS STOPS(0/1) UNILATERAL(0/1) [SPP]`: from the bilateral steady state
//!   (1500 periods), the given law for PERIODS periods: max |θ_k| and min N_i/N_i,static over
//!   the last 10 periods, or the runaway verdict (`LOCATE=0`: switching instants not located);
//! - `liftoff W [SPP]`: the lift-off load at Ω = W by bisection (bilateral, 1500 periods);
//! - `transient W LAMBDA`: smallest N_i/N_i,static of a start from rest;
//! - `order RHO REL PERIODS BASE`: free mode-1 vibration at REL × the lift-off amplitude,
//!   convergence and energy drift at T1/BASE … T1/(16 BASE), bilateral / located / straddled;
//! - `stopsenergy UNILATERAL(0/1) AMP`: the same with stops at 0.02 rad.
use roller_battery::integrator::{GenAlpha, GenAlphaOptions};
use roller_battery::model::params::{ContactLaw, Stops};
use roller_battery::model::{Linear, Params, System};

/// An integrator at (λ, Ω): the roller loads, or with `MODAL=1` the load on mode 1 only
/// (`λ cos Ωt M0 ψ ψᵀB(0)`, the sweep's `load: "mode"`).
fn integrator<'a>(sys: &'a System, lin: &Linear, opt: GenAlphaOptions, lambda: f64, w: f64) -> GenAlpha<'a> {
    if std::env::var("MODAL").map_or(false, |v| v == "1") {
        let md = roller_battery::modal::modal_analysis(sys, lin).unwrap();
        let psi = md.shape(0);
        let g = &lin.m * &psi * (-lambda * roller_battery::model::load::modal_force(lin, &psi).effective());
        let mut ig = GenAlpha::new(sys, lin, opt, 0.0, w);
        ig.extra_load = g.iter().copied().collect();
        ig
    } else {
        GenAlpha::new(sys, lin, opt, lambda, w)
    }
}

/// Smallest N_i/N_i,static over the last 10 of `periods` periods from rest (bilateral).
fn margin(p: &Params, w: f64, lambda: f64, periods: usize, spp: usize) -> f64 {
    let sys = System::new(p).unwrap();
    let lin = Linear::new(&sys);
    let h = 2.0 * std::f64::consts::PI / w / spp as f64;
    let opt = GenAlphaOptions { rho_inf: 0.8, h, tol: 1e-9, atol: 1e-13, max_iter: 30, refresh_after: 5 };
    let mut ig = integrator(&sys, &lin, opt, lambda, w);
    let mut m = f64::INFINITY;
    for k in 0..periods * spp {
        if ig.step().is_err() {
            return f64::NEG_INFINITY;
        }
        if k >= (periods - 10) * spp {
            let d = sys.contact_deflections(&ig.x);
            for i in 0..8 {
                m = m.min((sys.contact_k[i] * d[i] + sys.preload[i]) / sys.preload[i]);
            }
        }
    }
    m
}

fn run(p: &Params, w: f64, lambda: f64, periods: usize, spp: usize) {
    let sys = System::new(p).unwrap();
    let lin = Linear::new(&sys);
    let h = 2.0 * std::f64::consts::PI / w / spp as f64;
    let opt = GenAlphaOptions { rho_inf: 0.8, h, tol: 1e-9, atol: 1e-13, max_iter: 30, refresh_after: 5 };
    // start from the bilateral steady state (1500 periods from rest)
    let pb = Params { contact: ContactLaw::Bilateral, stops: Stops::off(), ..p.clone() };
    let sb = System::new(&pb).unwrap();
    let mut ib = integrator(&sb, &lin, opt, lambda, w);
    for _ in 0..1500 * spp {
        ib.step().unwrap();
    }
    let mut ig = integrator(&sys, &lin, opt, lambda, w);
    ig.locate_events = std::env::var("LOCATE").map_or(true, |v| v != "0");
    ig.set_state(ib.t, &ib.x, &ib.v).unwrap();
    let mut th = [0.0f64; 7];
    let mut smin = [f64::INFINITY; 8];
    for k in 0..periods * spp {
        if let Err(e) = ig.step() {
            println!("stopped: {e}  (period {})", k / spp);
            break;
        }
        if k >= (periods.saturating_sub(10)) * spp {
            for j in 0..7 {
                th[j] = th[j].max(ig.x[j].abs());
            }
            let d = sys.contact_deflections(&ig.x);
            for i in 0..8 {
                smin[i] = smin[i].min(sys.contact_k[i] * d[i] + sys.preload[i]);
            }
        }
    }
    println!("max|θ| = {:?}", th.map(|v| (v * 1e5).round() / 1e5));
    println!("min N/N_static = {:?}", core::array::from_fn::<f64, 8, _>(|i| ((smin[i] / sys.preload[i]) * 1e4).round() / 1e4));
    println!("stats {:?}", ig.stats);
}

fn main() {
    let a: Vec<String> = std::env::args().collect();
    if a.get(1).map(|s| s.as_str()) == Some("transient") {
        // bilateral from rest: smallest margin over the whole run and the period where it occurs
        let w: f64 = a[2].parse().unwrap();
        let lambda: f64 = a[3].parse().unwrap();
        let p = Params::default();
        let sys = System::new(&p).unwrap();
        let lin = Linear::new(&sys);
        let opt = GenAlphaOptions { rho_inf: 0.8, h: 2.0 * std::f64::consts::PI / w / 40.0, tol: 1e-9, atol: 1e-13, max_iter: 30, refresh_after: 5 };
        let mut ig = GenAlpha::new(&sys, &lin, opt, lambda, w);
        let (mut m, mut at) = (f64::INFINITY, 0);
        for k in 0..300 * 40 {
            ig.step().unwrap();
            let c = sys.contact_margins(&ig.x);
            for i in 0..8 {
                if c[i] / sys.preload[i] < m {
                    m = c[i] / sys.preload[i];
                    at = k / 40;
                }
            }
        }
        println!("smallest N/N_static from rest: {m:.4} in period {at}");
        return;
    }
    if a.get(1).map(|s| s.as_str()) == Some("stopsenergy") {
        // undamped free mode-1 vibration with stops at 0.02 rad, unilateral, ρ∞ = 1
        let mut p = Params::default();
        p.damping = roller_battery::model::Damping::zero();
        p.stops = Stops { angle: [0.02; 7], ..Stops::on() };
        let uni = a.get(2).map_or(false, |s| s == "1");
        p.contact = if uni { ContactLaw::Unilateral } else { ContactLaw::Bilateral };
        let amp: f64 = a.get(3).map_or(0.02, |s| s.parse().unwrap());
        for locate in [true, false] {
            for k in 0..5 {
                let spp = 160 << k;
                let (x, drift, sw) = free_run(&p, amp, spp, 5.0, locate, 1.0);
                println!("locate {locate} spp {spp}: drift {drift:.3e} switches {sw} q {:.6e}", x[0]);
            }
        }
        return;
    }
    if a.get(1).map(|s| s.as_str()) == Some("order") {
        order_probe();
        return;
    }
    if a.get(1).map(|s| s.as_str()) == Some("liftoff") {
        // bisection of the lift-off load at Ω (bilateral, from rest, 1500 periods, T/40)
        let w: f64 = a.get(2).map_or(0.35, |s| s.parse().unwrap());
        let spp: usize = a.get(3).map_or(40, |s| s.parse().unwrap());
        let p = Params::default();
        let (mut lo, mut hi): (f64, f64) = (5e-3, std::env::var("HI").map_or(2e-2, |v| v.parse().unwrap()));
        for _ in 0..30 {
            let mid = 0.5 * (lo + hi);
            if margin(&p, w, mid, 1500, spp) > 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
            if hi - lo < 1e-7 {
                break;
            }
        }
        println!("lift-off load at Ω = {w}, T/{spp}: λ = {:.6e} (margin at λ = 8.27e-3: {:.4})", 0.5 * (lo + hi), margin(&p, w, 8.27e-3, 1500, spp));
        return;
    }
    let w: f64 = a.get(1).map_or(0.36, |s| s.parse().unwrap());
    let lambda: f64 = a.get(2).map_or(8.27e-3, |s| s.parse().unwrap());
    let periods: usize = a.get(3).map_or(300, |s| s.parse().unwrap());
    let stops: bool = a.get(4).map_or(false, |s| s == "1");
    let uni: bool = a.get(5).map_or(false, |s| s == "1");
    let spp: usize = a.get(6).map_or(40, |s| s.parse().unwrap());
    let mut p = Params::default();
    p.stops = if stops { Stops::on() } else { Stops::off() };
    p.contact = if uni { ContactLaw::Unilateral } else { ContactLaw::Bilateral };
    run(&p, w, lambda, periods, spp);
}

/// Free vibration from a mode-1 displacement large enough that rollers lift off: final angles
/// at h = T1/base·2^-k (located / straddled switches, bilateral), undamped, ρ∞ = 1, energy drift.
pub fn free_run(p: &Params, amp: f64, spp: usize, periods: f64, locate: bool, rho: f64) -> (Vec<f64>, f64, usize) {
    let sys = System::new(p).unwrap();
    let lin = Linear::new(&sys);
    let md = roller_battery::modal::modal_analysis(&sys, &lin).unwrap();
    let w1 = md.omega[0];
    let psi = md.shape(0);
    let h = 2.0 * std::f64::consts::PI / w1 / spp as f64;
    let opt = GenAlphaOptions { rho_inf: rho, h, tol: 1e-12, atol: 1e-14, max_iter: 40, refresh_after: 5 };
    let mut ig = GenAlpha::new(&sys, &lin, opt, 0.0, 1.0);
    ig.locate_events = locate;
    let x0: Vec<f64> = psi.iter().map(|v| amp * v).collect();
    ig.set_state(0.0, &x0, &vec![0.0; sys.n]).unwrap();
    if spp < 100 {
        println!("margins at t=0: {:?}", sys.contact_margins(&x0).iter().zip(&sys.preload).map(|(m, n)| format!("{:.3}", m / n)).collect::<Vec<_>>());
    }
    let mpsi = &lin.m * &psi;
    let e0 = sys.kinetic_energy(&ig.x, &ig.v) + sys.potential_energy(&ig.x);
    let mut drift: f64 = 0.0;
    let steps = (periods * spp as f64).round() as usize;
    for _ in 0..steps {
        ig.step().unwrap();
        let e = sys.kinetic_energy(&ig.x, &ig.v) + sys.potential_energy(&ig.x);
        drift = drift.max((e - e0).abs() / e0);
    }
    let q: f64 = mpsi.iter().zip(&ig.x).map(|(a, b)| a * b).sum();
    let qd: f64 = mpsi.iter().zip(&ig.v).map(|(a, b)| a * b).sum();
    (vec![q, qd / w1], drift, ig.stats.switches)
}

fn order_probe() {
    let rho: f64 = std::env::args().nth(2).map_or(0.8, |s| s.parse().unwrap());
    let mut p = Params::default();
    p.damping = roller_battery::model::Damping::zero();
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    let md = roller_battery::modal::modal_analysis(&sys, &lin).unwrap();
    let psi = md.shape(0);
    // amplitude at which the margins reach -0.3 (linear estimate)
    let m = sys.contact_margins(&psi.iter().map(|v| 1e-6 * v).collect::<Vec<_>>());
    let worst = (0..8).map(|i| ((m[i] - sys.preload[i]) / sys.preload[i]).abs()).fold(0.0, f64::max) / 1e-6;
    let amp: f64 = std::env::args().nth(3).map_or(1.3, |s| s.parse().unwrap()) / worst;
    let periods: f64 = std::env::args().nth(4).map_or(3.0, |s| s.parse().unwrap());
    let base: usize = std::env::args().nth(5).map_or(80, |s| s.parse().unwrap());
    println!("mode-1 amplitude {amp:e}");
    for (name, law, locate) in [("bilateral", ContactLaw::Bilateral, true), ("unilateral located", ContactLaw::Unilateral, true), ("unilateral straddled", ContactLaw::Unilateral, false)] {
        let q = Params { contact: law, ..p.clone() };
        let mut xs = vec![];
        for k in 0..5 {
            let spp = base << k;
            let (x, drift, sw) = free_run(&q, amp, spp, periods, locate, rho);
            println!("{name} spp {spp}: drift {drift:.3e} switches {sw}");
            xs.push(x);
        }
        let d: Vec<f64> = (0..4).map(|k| (0..2).map(|j| (xs[k][j] - xs[k + 1][j]).abs()).fold(0.0, f64::max)).collect();
        println!("{name}: differences {:?} orders {:?}", d.iter().map(|v| format!("{v:.3e}")).collect::<Vec<_>>(), (0..3).map(|k| format!("{:.2}", (d[k] / d[k + 1]).log2())).collect::<Vec<_>>());
    }
}
