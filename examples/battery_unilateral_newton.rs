//! Newton trace of the unilateral battery HB at one Ω from the lower branch, and the HB
//! Jacobian against central differences there.
//! `cargo run --release --example battery_unilateral_newton -- [omega] [H] [N]`
use roller_battery::harmonic::battery_unilateral::UnilateralBatteryModel;
use roller_battery::harmonic::model::BatteryLoad;
use roller_battery::harmonic::problem::solve_fixed;
use roller_battery::harmonic::residual::{Hb, Want};
use roller_battery::harmonic::unilateral::lift_off_margin;
use roller_battery::model::params::ContactLaw;
use roller_battery::model::{Linear, Params, System};

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let w: f64 = a.get(1).and_then(|s| s.parse().ok()).unwrap_or(0.3335);
    let h: usize = a.get(2).and_then(|s| s.parse().ok()).unwrap_or(21);
    let n: usize = a.get(3).and_then(|s| s.parse().ok()).unwrap_or(512);
    let l = 8.27e-3;
    let mut p = Params::default();
    p.contact = ContactLaw::Unilateral;
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    let m = UnilateralBatteryModel::new(&sys, &lin, BatteryLoad::rollers_in_phase());
    let hb = Hb::new(&m, h, n, 1);
    let mut z = vec![0.0; hb.dim()];
    let mut ww = 0.30;
    while ww < w - 0.005 {
        ww += 0.005;
        z = solve_fixed(&hb, &z, ww, l, 1e-12, 1e-12, 60).unwrap().z;
    }
    println!("from Ω {ww}: margin {:?}", lift_off_margin(&hb, &z, ww, l));
    let t0 = std::time::Instant::now();
    match roller_battery::harmonic::damped_newton::solve_damped(&hb, &z, w, l, 1e-11, 1e-10, 1e-12, 100) {
        Some(s) => println!("damped Newton: {} iterations, |R| {:.2e}, margin {:?}, {:.2} s", s.iterations, s.residual, lift_off_margin(&hb, &s.z, w, l), t0.elapsed().as_secs_f64()),
        None => println!("damped Newton fails ({:.2} s)", t0.elapsed().as_secs_f64()),
    }
    let mut prev = f64::INFINITY;
    for it in 0..30 {
        let e = hb.eval(&z, w, l, Want { jac: true, ..Default::default() }).unwrap();
        let j = e.jac.unwrap();
        let d = j.clone().lu().solve(&e.r).unwrap();
        let mg = lift_off_margin(&hb, &z, w, l).unwrap();
        println!("it {it}: |R| {:.3e} |dz| {:.3e} margin {:.4e} roller {}", e.r.amax(), d.amax(), mg.0, mg.1);
        if it == 0 {
            // FD of the HB Jacobian on a few columns
            let eps = 1e-8;
            let mut worst: f64 = 0.0;
            for c in (0..z.len()).step_by(37) {
                let (mut zp, mut zm) = (z.clone(), z.clone());
                zp[c] += eps;
                zm[c] -= eps;
                let fd = (hb.eval(&zp, w, l, Want::default()).unwrap().r - hb.eval(&zm, w, l, Want::default()).unwrap().r) / (2.0 * eps);
                worst = worst.max((fd - j.column(c)).amax());
            }
            println!("  Jacobian vs FD: worst {worst:.3e} of {:.3e}", j.amax());
        }
        for i in 0..z.len() {
            z[i] -= d[i];
        }
        if d.amax() < 1e-13 || d.amax() > 10.0 * prev {
            break;
        }
        prev = d.amax();
    }
}
