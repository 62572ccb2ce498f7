//! Primary resonance of mode 1 at the paper's λ = 8.27e-3: folds and the branches at Ω = 0.3623.
//! `cargo run --release --example primary_probe`
use roller_battery::api::{modal, primary_resonance, Basis, PrimaryOptions};
use roller_battery::model::Params;
fn main() {
    let p = Params::default();
    let m = modal(&p).unwrap();
    println!("zeta1..4 = {:?}", &m.damping_ratio[..4]);
    for basis in [Basis::Full, Basis::OneMode] {
        let o = PrimaryOptions { mode: 1, lambda: 8.27e-3, force_kn: None, profile_mm: None, xi: 1.0, sigma: [-0.1, 0.05], n: 2000, basis, outputs: false };
        let r = primary_resonance(&p, &o).unwrap();
        println!("{:?}: {:?}, aMax {:?}", basis, r.modulation, r.a_max);
        for f in &r.folds {
            println!("  fold on branch {} at Omega {:.5} a {:.5e} (|G| {:.1e})", f.branch, f.big_omega, f.a, f.residual);
        }
        let target = 0.3623;
        let mut hits = vec![];
        for b in &r.branches {
            for i in 1..b.big_omega.len() {
                let (x0, x1) = (b.big_omega[i - 1], b.big_omega[i]);
                if (x0 - target) * (x1 - target) <= 0.0 {
                    hits.push((b.index, b.a[i], b.stable[i]));
                }
            }
        }
        println!("  crossings of Omega = 0.3623: {:?}", hits);
    }
}
