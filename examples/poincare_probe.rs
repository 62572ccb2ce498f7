//! Probe: is the steady state at (Ω, λ) periodic? Generalized-α from rest, the period-T
//! Poincaré map's step ‖x(nT) − x((n−1)T)‖∞ and ‖x(nT) − x((n−2)T)‖∞ over the last periods
//! (issue 20: a case whose load path never reaches λ).
//! `cargo run --release --example poincare_probe -- <case> <Omega> <lambda> [periods] [steps]`
use roller_battery::integrator::generalized_alpha::{GenAlpha, GenAlphaOptions};
use roller_battery::model::case_study::case_studies;
use roller_battery::model::{Linear, System};
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let id = a.get(1).map(|s| s.as_str()).unwrap_or("table1-exact");
    let w: f64 = a.get(2).and_then(|s| s.parse().ok()).unwrap_or(0.3);
    let lam: f64 = a.get(3).and_then(|s| s.parse().ok()).unwrap_or(8.27e-3);
    let periods: usize = a.get(4).and_then(|s| s.parse().ok()).unwrap_or(600);
    let spp: usize = a.get(5).and_then(|s| s.parse().ok()).unwrap_or(256);
    let c = case_studies().into_iter().find(|c| c.id == id).unwrap();
    let sys = System::new(&c.params).unwrap();
    let lin = Linear::new(&sys);
    let t = 2.0 * std::f64::consts::PI / w;
    let opt = GenAlphaOptions { h: t / spp as f64, ..Default::default() };
    let mut g = GenAlpha::new(&sys, &lin, opt, lam, w);
    let n = g.x.len();
    g.set_state(0.0, &vec![0.0; n], &vec![0.0; n]).unwrap();
    let mut hist: Vec<Vec<f64>> = vec![];
    for p in 0..periods {
        for _ in 0..spp {
            if let Err(e) = g.step() {
                println!("period {p}: {e:?}");
                return;
            }
        }
        hist.push(g.x.clone());
        let k = hist.len();
        if k >= 3 && (p % 50 == 0 || p + 10 >= periods) {
            let d1 = hist[k - 1].iter().zip(&hist[k - 2]).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
            let d2 = hist[k - 1].iter().zip(&hist[k - 3]).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
            let mx = hist[k - 1].iter().take(7).map(|v| v.abs()).fold(0.0, f64::max);
            println!("period {p}: |x(nT)-x((n-1)T)| {d1:.3e}  |x(nT)-x((n-2)T)| {d2:.3e}  max angle at nT {mx:.3e}");
        }
    }
}
