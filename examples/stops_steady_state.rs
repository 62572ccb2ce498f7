//! What the steady state of the unilateral battery with end stops is beyond lift-off (issue 26
//! item "steady state equals HB or is reported as non-periodic"): from the bilateral steady
//! state (1500 periods at the same step), the unilateral law with the default stops for PERIODS
//! periods at T/SPP; per period the Poincaré difference |x(kT) − x((k−m)T)|∞ / max|x| for
//! m = 1..8 and the first-harmonic amplitude of θC; over the last 64 periods the spectrum of θC
//! at the frequencies jΩ/64 (the share of power off the harmonics of Ω, and the largest lines).
//! With PROFILE = 1 the excitation is the rope profile (issue 25) at the δ equivalent to the
//! roller force, δ̂ = λ/K_i (K_i f_c δ = λ f_c).
//! `cargo run --release --example stops_steady_state -- [lambda] [omega] [spp] [periods] [profile] [liftoff|-] [H] [N]`
use roller_battery::harmonic::battery_unilateral::UnilateralBatteryModel;
use roller_battery::harmonic::convergence::harmonic_amplitude;
use roller_battery::harmonic::damped_newton::solve_damped;
use roller_battery::harmonic::model::{BatteryLoad, HbModel};
use roller_battery::harmonic::residual::Hb;
use roller_battery::harmonic::unilateral::lift_off_margin;
use roller_battery::integrator::{GenAlpha, GenAlphaOptions};
use roller_battery::model::params::{ContactLaw, Stops};
use roller_battery::model::{Linear, Params, System};

fn system(p: &Params, profile: bool) -> System {
    let mut s = System::new(p).unwrap();
    if profile {
        s.set_profile_excitation();
    }
    s
}

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let arg = |i: usize, d: f64| a.get(i).and_then(|s| s.parse().ok()).unwrap_or(d);
    let (lambda, w, spp, periods, profile) = (arg(1, 1.056836e-2), arg(2, 0.35), arg(3, 512.0) as usize, arg(4, 500.0) as usize, arg(5, 0.0) == 1.0);
    let pb = Params::default();
    let sb = system(&pb, profile);
    // the profile amplitude δ̂ whose lining forces K_i f_c δ add up to the roller forces' 8 λ f_c
    // (the linings differ: 3.07e6 N/m at P1, P2, P7, P8, 1.53e7 at P3–P6, so no single δ gives
    // every roller λ f_c)
    let load = if profile { 8.0 * lambda / sb.contact_k.iter().sum::<f64>() } else { lambda };
    if a.get(6).map_or(false, |s| s == "liftoff") {
        // bisection of the lift-off load of the bilateral steady state (1500 periods from rest)
        let (mut lo, mut hi) = (0.2 * load, 3.0 * load);
        let top = hi;
        for _ in 0..40 {
            let mid = 0.5 * (lo + hi);
            let mut ig = GenAlpha::new(&sb, &Linear::new(&sb), GenAlphaOptions { rho_inf: 0.8, h: 2.0 * std::f64::consts::PI / w / spp as f64, tol: 1e-10, atol: 1e-14, max_iter: 30, refresh_after: 5 }, mid, w);
            let mut m = f64::INFINITY;
            for k in 0..1500 * spp {
                ig.step().unwrap();
                if k >= 1490 * spp {
                    let c = sb.contact_margins_at(&ig.x, &sb.roller_loads(mid, w, ig.t));
                    m = (0..8).fold(m, |m, i| m.min(c[i] / sb.preload[i]));
                }
            }
            if m > 0.0 { lo = mid } else { hi = mid }
            if hi - lo < 1e-6 * hi {
                break;
            }
        }
        let l = sb.scales.length;
        if hi == top {
            println!("no lift-off at Ω {w}, T/{spp}, profile {profile} up to {top:.6e}{} (the bracket's top)", if profile { format!(", δ = {:.4} mm", top * l * 1e3) } else { String::new() });
            return;
        }
        println!("lift-off load at Ω {w}, T/{spp}, profile {profile}: {:.6e} (λ-equivalent {:.6e}{})", 0.5 * (lo + hi), 0.5 * (lo + hi) * load.recip() * lambda, if profile { format!(", δ = {:.4} mm", 0.5 * (lo + hi) * l * 1e3) } else { String::new() });
        return;
    }
    let lin_b = Linear::new(&sb);
    let per = 2.0 * std::f64::consts::PI / w;
    let go = GenAlphaOptions { rho_inf: 0.8, h: per / spp as f64, tol: 1e-10, atol: 1e-14, max_iter: 30, refresh_after: 5 };
    let t0 = std::time::Instant::now();
    let mut ib = GenAlpha::new(&sb, &lin_b, go.clone(), load, w);
    let mut mb = f64::INFINITY;
    let settle = if std::env::var("START").map_or(false, |v| v == "rest") { 0 } else { 1500 };
    for k in 0..settle * spp {
        ib.step().unwrap();
        if k >= 1490 * spp {
            let c = sb.contact_margins_at(&ib.x, &sb.roller_loads(load, w, ib.t));
            for i in 0..8 {
                mb = mb.min(c[i] / sb.preload[i]);
            }
        }
    }
    println!("λ {lambda:.6e} Ω {w} T/{spp} profile {profile} (load {load:.6e}): bilateral steady state after 1500 periods, smallest N/N_static {mb:.4} ({:.1} s)", t0.elapsed().as_secs_f64());
    let mut p = Params::default();
    p.contact = ContactLaw::Unilateral;
    p.stops = Stops::on();
    let sys = system(&p, profile);
    let lin = Linear::new(&sys);
    let mut ig = GenAlpha::new(&sys, &lin, go, load, w);
    ig.set_state(ib.t, &ib.x, &ib.v).unwrap();
    let n = sys.n;
    let mut sec: Vec<Vec<f64>> = vec![ib.x.iter().chain(&ib.v).copied().collect()];
    let mut amps = vec![];
    let mut theta_c = vec![]; // θC over the last 64 periods
    let hh = arg(7, 0.0) as usize; // harmonics of the fitted last period (0: no HB)
    let mut fitted = vec![0.0; (2 * hh + 1) * n];
    let t1 = std::time::Instant::now();
    for k in 0..periods {
        ig.events = if k + 10 >= periods { Some(ig.events.unwrap_or_default()) } else { None };
        let (mut sc, mut ss, mut xmax) = (0.0, 0.0, 0.0f64);
        for _ in 0..spp {
            if let Err(e) = ig.step() {
                println!("period {}: {e}", k + 1);
                return;
            }
            let ph = w * ig.t;
            sc += ig.x[6] * ph.cos();
            ss += ig.x[6] * ph.sin();
            xmax = ig.x.iter().fold(xmax, |m, v| m.max(v.abs()));
            if k + 64 >= periods {
                theta_c.push(ig.x[6]);
            }
            if k + 1 == periods && hh > 0 {
                for i in 0..n {
                    fitted[i] += ig.x[i] / spp as f64;
                }
                for j in 1..=hh {
                    let (s, c) = (j as f64 * ph).sin_cos();
                    for i in 0..n {
                        fitted[(2 * j - 1) * n + i] += 2.0 * ig.x[i] * c / spp as f64;
                        fitted[2 * j * n + i] += 2.0 * ig.x[i] * s / spp as f64;
                    }
                }
            }
        }
        amps.push(2.0 * (sc * sc + ss * ss).sqrt() / spp as f64);
        sec.push(ig.x.iter().chain(&ig.v).copied().collect());
        let last = sec.len() - 1;
        let d: Vec<f64> = (1..=8).filter(|&m| m <= last).map(|m| (0..n).map(|i| (sec[last][i] - sec[last - m][i]).abs()).fold(0.0, f64::max) / xmax).collect();
        if k < 5 || (k + 1) % 50 == 0 || k + 5 >= periods {
            let th = (0..7).map(|j| ig.x[j].abs()).fold(0.0, f64::max);
            println!("period {}: a1(θC) {:.5e}, max|θ| {th:.4}, Poincaré |Δx|/max|x| for m = 1..8: {}", k + 1, amps[k], d.iter().map(|v| format!("{v:.1e}")).collect::<Vec<_>>().join(" "));
        }
    }
    let last10 = &amps[amps.len().saturating_sub(10)..];
    let (lo, hi) = last10.iter().fold((f64::INFINITY, 0.0f64), |(l, h), &v| (l.min(v), h.max(v)));
    println!("unilateral + stops, {periods} periods ({:.1} s, {} located switches): a1(θC) over the last 10 periods {lo:.5e} … {hi:.5e}", t1.elapsed().as_secs_f64(), ig.stats.switches);
    // spectrum of θC over the last 64 periods at jΩ/64
    let m = theta_c.len();
    let q = 64usize;
    let mut lines: Vec<(usize, f64)> = (1..=q * 6)
        .map(|j| {
            let (mut c, mut s) = (0.0, 0.0);
            for (i, v) in theta_c.iter().enumerate() {
                let ph = 2.0 * std::f64::consts::PI * j as f64 * i as f64 / m as f64;
                c += v * ph.cos();
                s += v * ph.sin();
            }
            (j, 2.0 * (c * c + s * s).sqrt() / m as f64)
        })
        .collect();
    let total: f64 = lines.iter().map(|l| l.1 * l.1).sum();
    let off: f64 = lines.iter().filter(|l| l.0 % q != 0).map(|l| l.1 * l.1).sum();
    println!("θC spectrum over the last {q} periods (to 6Ω): power off the harmonics of Ω {:.3} of the total", off / total);
    lines.sort_by(|a, b| b.1.partial_cmp(&a.1).unwrap());
    println!("largest lines (frequency/Ω: amplitude): {}", lines.iter().take(10).map(|l| format!("{:.4}: {:.2e}", l.0 as f64 / q as f64, l.1)).collect::<Vec<_>>().join(", "));
    if let Some(e) = ig.events {
        let r = roller_battery::integrator::sweep::ContactReport::of(&sys, &e, 10);
        println!("last 10 periods: {r:?}");
    }
    if hh > 0 {
        // the harmonic balance of the same law from the integrated last period (damped Newton)
        let nn = arg(8, 512.0) as usize;
        let model = UnilateralBatteryModel::new(&sys, &lin, BatteryLoad::rollers_in_phase());
        let hb = Hb::new(&model, hh, nn, 1);
        let zi = model.q_from_full(&fitted);
        let a_int = harmonic_amplitude(&zi, model.nq(), 1, 6);
        let t2 = std::time::Instant::now();
        let tol: f64 = std::env::var("TOL").map_or(1e-11, |v| v.parse().unwrap());
        match solve_damped(&hb, &zi, w, load, tol, 10.0 * tol, 1e-12, 100) {
            Some(s) => {
                let a_hb = harmonic_amplitude(&s.z, model.nq(), 1, 6);
                println!("HB (H {hh}, N {nn}) from the last period: {} iterations, {:.1} s, a1(θC) {a_hb:.5e} against the integration's {a_int:.5e} (relative {:.2e}), margin φ {:?}", s.iterations, t2.elapsed().as_secs_f64(), (a_hb - a_int).abs() / a_int, lift_off_margin(&hb, &s.z, w, load));
            }
            None => println!("HB (H {hh}, N {nn}) from the last period: the damped Newton fails ({:.1} s)", t2.elapsed().as_secs_f64()),
        }
    }
}
