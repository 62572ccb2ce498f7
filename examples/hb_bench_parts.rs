//! Timing of the harmonic-balance building blocks per point (scripts/bench-periodic.sh prints
//! it as the per-part breakdown): Jacobian, LU, PD test, one monodromy at each default level
//! (128 and 256 steps per period), the 60×60 eigenvalues. `cargo run --release --example
//! hb_bench_parts -- [H=7]`
use roller_battery::harmonic::branch::pd_test;
use roller_battery::harmonic::model::{BatteryLoad, BatteryModel};
use roller_battery::harmonic::residual::{Hb, Want};
use roller_battery::harmonic::stability::{eigenvalues, monodromy, MonodromyOptions, OrbitView};
use roller_battery::model::{Linear, Params, System};
use std::time::Instant;

fn time<F: FnMut()>(name: &str, reps: usize, mut f: F) {
    let t = Instant::now();
    for _ in 0..reps {
        f();
    }
    println!("{name:30} {:9.1} us", t.elapsed().as_secs_f64() * 1e6 / reps as f64);
}

fn main() {
    let h: usize = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(7);
    let p = Params::default();
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    let model = BatteryModel::new(&sys, &lin, BatteryLoad::rollers_in_phase());
    let hb = Hb::new(&model, h, 4 * h + 4, 1);
    let z: Vec<f64> = (0..hb.dim()).map(|i| 0.05 * ((i as f64 * 0.7).sin()) / (1.0 + (i / 7) as f64)).collect();
    let (w, l) = (0.362, 8.27e-3);
    time("receptances", 200, || { hb.receptances(w).unwrap(); });
    time("eval residual", 200, || { hb.eval(&z, w, l, Want::default()).unwrap(); });
    time("eval jac", 100, || { hb.eval(&z, w, l, Want { jac: true, ..Default::default() }).unwrap(); });
    time("eval jac+dw", 100, || { hb.eval(&z, w, l, Want { jac: true, d_omega: true, ..Default::default() }).unwrap(); });
    let e = hb.eval(&z, w, l, Want { jac: true, ..Default::default() }).unwrap();
    let j = e.jac.clone().unwrap();
    time("lu solve", 100, || { j.clone().lu().solve(&e.r).unwrap(); });
    time("pd test", 50, || { pd_test(&hb, &e, w); });
    let orb = OrbitView { h, q: &z, u: &e.u, big_omega: w, lambda: l, nu: 1 };
    // the two default levels of the stability of a point (floquet: 128 and 256 steps)
    for steps in [128, 256] {
        time(&format!("monodromy {steps}"), 5, || { monodromy(&model, &orb, &MonodromyOptions { steps, rho_inf: 0.8, ..Default::default() }).unwrap(); });
    }
    let phi = monodromy(&model, &orb, &MonodromyOptions { steps: 32, rho_inf: 0.8, ..Default::default() }).unwrap();
    time("eigenvalues 60", 20, || { eigenvalues(&phi).unwrap(); });
}
