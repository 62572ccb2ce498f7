//! Step-size convergence of the time-integrated steady amplitude (issue: halving Δt changes it
//! by less than 0.5 % at a resonant Ω). Mode 1, one frequency, from rest, paper protocol length.
//! `cargo run --release --example step_convergence -- [Omega=0.37] [lambda=1e-3] [periods=500]`
//! (`STEPCONV_SPP=40,80,160,320,640` sets the steps per period; default 40, 80, 160).
use roller_battery::integrator::sweep::{time_sweep, Direction, SweepOptions};
use roller_battery::modal::modal_analysis;
use roller_battery::model::{Linear, Params, System};
use std::time::Instant;

fn main() {
    let a: Vec<f64> = std::env::args().skip(1).map(|s| s.parse().expect("number")).collect();
    let w = a.first().copied().unwrap_or(0.37);
    let lambda = a.get(1).copied().unwrap_or(1e-3);
    let periods = a.get(2).copied().unwrap_or(500.0) as usize;
    let p = Params::default();
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    let md = modal_analysis(&sys, &lin).unwrap();
    if let Ok(spp) = std::env::var("STEPCONV_TRACE") {
        trace(w, lambda, periods, spp.parse().unwrap());
        return;
    }
    let spps: Vec<usize> = std::env::var("STEPCONV_SPP")
        .map(|s| s.split(',').map(|v| v.trim().parse().expect("STEPCONV_SPP: integers")).collect())
        .unwrap_or_else(|_| vec![40, 80, 160]);
    let mut prev: Option<f64> = None;
    for spp in spps {
        let o = SweepOptions { omega: [w, w], n: 1, direction: Direction::Up, periods, steps_per_period: spp, lambda, rho_inf: 0.8, measure_periods: 10, early_stop: None, mode: 0, frames_at: None, frame_samples: 0, modal_load: false };
        let t0 = Instant::now();
        let r = time_sweep(&sys, &lin, &md.shape(0), &o, &mut |_| true).unwrap();
        let amp = r.up[0].modal_amplitude;
        let change = prev.map(|q| format!("{:+.3} % vs Δt·2", 100.0 * (amp - q) / q)).unwrap_or_default();
        println!("Ω = {w}, λ = {lambda}, Δt = T/{spp}: steady modal amplitude {amp:.6e} (P8 {:.4e} m) {change}  [{:.1} s]", r.up[0].p8, t0.elapsed().as_secs_f64());
        prev = Some(amp);
    }
}

/// Block amplitudes over time (debug aid): `STEPCONV_TRACE=spp`.
#[allow(dead_code)]
pub fn trace(w: f64, lambda: f64, periods: usize, spp: usize) {
    use roller_battery::integrator::generalized_alpha::{GenAlpha, GenAlphaOptions};
    let p = Params::default();
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    let md = modal_analysis(&sys, &lin).unwrap();
    let psi = md.shape(0);
    let mpsi = &lin.m * &psi;
    let h = 2.0 * std::f64::consts::PI / w / spp as f64;
    let opt = GenAlphaOptions { rho_inf: 0.8, h, tol: 1e-9, atol: 1e-13, max_iter: 30, refresh_after: 5 };
    let mut ig = GenAlpha::new(&sys, &lin, opt, lambda, w);
    for blk in 0..periods / 20 {
        let (mut c, mut s) = (0.0, 0.0);
        let mut qmax: f64 = 0.0;
        for _ in 0..20 * spp {
            ig.step().unwrap();
            let q: f64 = mpsi.iter().zip(&ig.x).map(|(a, b)| a * b).sum();
            c += q * (w * ig.t).cos();
            s += q * (w * ig.t).sin();
            qmax = qmax.max(q.abs());
        }
        let n = (20 * spp) as f64;
        println!("  spp {spp} periods {:4}: a = {:.4e}, max|q| = {:.4e}", (blk + 1) * 20, 2.0 * c.hypot(s) / n, qmax);
    }
}
