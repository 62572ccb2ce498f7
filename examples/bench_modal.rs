//! Native timing of the modal analysis of the default case study.
//! `cargo run --release --example bench_modal`
use roller_battery::modal::modal_analysis;
use roller_battery::model::{Linear, Params, System};
use std::time::Instant;

fn main() {
    let p = Params::default();
    let n = 200;
    let t = Instant::now();
    for _ in 0..n {
        let _ = System::new(&p).unwrap();
    }
    let ts = t.elapsed().as_secs_f64() / n as f64;
    let sys = System::new(&p).unwrap();
    let t = Instant::now();
    for _ in 0..n {
        let _ = Linear::new(&sys);
    }
    let tl = t.elapsed().as_secs_f64() / n as f64;
    let lin = Linear::new(&sys);
    let t = Instant::now();
    for _ in 0..n {
        let _ = modal_analysis(&sys, &lin).unwrap();
    }
    let te = t.elapsed().as_secs_f64() / n as f64;
    let t = Instant::now();
    for _ in 0..n {
        let _ = roller_battery::api::modal(&p).unwrap();
    }
    let ta = t.elapsed().as_secs_f64() / n as f64;
    println!("System::new {:.1} us, Linear::new {:.1} us, modal_analysis {:.1} us, api::modal {:.1} us", ts * 1e6, tl * 1e6, te * 1e6, ta * 1e6);
}
