//! Probe: the largest natural frequency of the linearized battery over mode 1 (development).
use roller_battery::model::{Linear, Params, System};
fn main() {
    let p = Params::default();
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    let m = &lin.m;
    let k = &lin.k;
    let a = m.clone().try_inverse().unwrap() * k;
    let ev = a.complex_eigenvalues();
    let mut w: Vec<f64> = ev.iter().map(|e| e.re.max(0.0).sqrt()).collect();
    w.sort_by(|a, b| a.total_cmp(b));
    println!("omega: {:?}", w);
}
