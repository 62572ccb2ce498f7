//! Profiling loop: repeated monodromy matrices (development probe).
use roller_battery::harmonic::model::{BatteryLoad, BatteryModel};
use roller_battery::harmonic::residual::{Hb, Want};
use roller_battery::harmonic::stability::{monodromy, MonodromyOptions, OrbitView};
use roller_battery::model::{Linear, Params, System};
fn main() {
    let p = Params::default();
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    let model = BatteryModel::new(&sys, &lin, BatteryLoad::rollers_in_phase());
    let hb = Hb::new(&model, 7, 32, 1);
    let z: Vec<f64> = (0..hb.dim()).map(|i| 0.05 * ((i as f64 * 0.7).sin()) / (1.0 + (i / 7) as f64)).collect();
    let e = hb.eval(&z, 0.362, 8.27e-3, Want::default()).unwrap();
    let orb = OrbitView { h: 7, q: &z, u: &e.u, big_omega: 0.362, lambda: 8.27e-3, nu: 1 };
    let mut s = 0.0;
    for _ in 0..100 {
        s += monodromy(&model, &orb, &MonodromyOptions { steps: 128, rho_inf: 0.8 }).unwrap()[(0, 0)];
    }
    println!("{s}");
}
