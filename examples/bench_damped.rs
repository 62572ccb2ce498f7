//! Native timing of the exact damped modes (`crate::modal::damped`) of the default case study,
//! fixed and radiating ends. `cargo run --release --example bench_damped`
use roller_battery::modal::damped::damped_modes;
use roller_battery::modal::modal_analysis;
use roller_battery::model::params::CableEnds;
use roller_battery::model::{Linear, Params, System};
use std::time::Instant;

fn main() {
    schur_only();
    for ends in [CableEnds::Fixed, CableEnds::Radiating] {
        let mut p = Params::default();
        p.cable_ends = ends;
        let sys = System::new(&p).unwrap();
        let lin = Linear::new(&sys);
        let m = modal_analysis(&sys, &lin).unwrap();
        let n = 200;
        let t = Instant::now();
        for _ in 0..n {
            std::hint::black_box(damped_modes(&lin, &m.shapes));
        }
        println!("{ends:?}: damped_modes {:.1} us ({} DOFs)", t.elapsed().as_secs_f64() * 1e6 / n as f64, sys.n);
    }
}

#[allow(dead_code)]
fn schur_only() {
    let p = Params::default();
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    let n = sys.n;
    let minv = lin.m.clone().cholesky().unwrap().inverse();
    let mut a = nalgebra::DMatrix::zeros(2 * n, 2 * n);
    a.view_mut((0, n), (n, n)).fill_with_identity();
    a.view_mut((n, 0), (n, n)).copy_from(&(-(&minv * &lin.k)));
    a.view_mut((n, n), (n, n)).copy_from(&(-(&minv * &lin.c)));
    let t = Instant::now();
    for _ in 0..200 {
        std::hint::black_box(nalgebra::linalg::Schur::try_new(a.clone(), f64::EPSILON, 100_000).unwrap().complex_eigenvalues());
    }
    println!("Schur of the 2N state matrix: {:.1} us", t.elapsed().as_secs_f64() * 1e6 / 200.0);
}
