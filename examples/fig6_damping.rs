//! Default damping for Fig. 6 (SPEC §3: the paper's softening FRC of mode 1 at λ = 8.27e−3,
//! multistable at Ω = 0.3623, is a calibration target for the damping, which the paper does
//! not give). For a parameter set (JSON, default: the case study) and damping scale factors s
//! (every per-DOF d_l multiplied by s), prints ζ1 and the folds of the mode-1 FRC at the
//! paper's λ with ξ = 1, and whether Ω = 0.3623 lies between them.
//! `cargo run --release --example fig6_damping -- [params.json] [s1 s2 ...]`
use roller_battery::api::{modal, primary_resonance, Basis, PrimaryOptions};
use roller_battery::model::Params;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (p, scales): (Params, Vec<f64>) = match args.first() {
        Some(f) if f.ends_with(".json") => (
            serde_json::from_str(&std::fs::read_to_string(f).expect("read params")).expect("Params JSON"),
            args[1..].iter().filter_map(|s| s.parse().ok()).collect(),
        ),
        _ => (Params::default(), args.iter().filter_map(|s| s.parse().ok()).collect()),
    };
    let scales = if scales.is_empty() { vec![0.25, 0.5, 1.0, 2.0, 4.0] } else { scales };
    for s in scales {
        let mut q = p.clone();
        let d = &mut q.damping;
        d.theta_a.iter_mut().for_each(|v| *v *= s);
        d.theta_b.iter_mut().for_each(|v| *v *= s);
        d.theta_c *= s;
        d.cable *= s;
        d.beam *= s;
        let m = modal(&q).unwrap();
        let o = PrimaryOptions { mode: 1, lambda: 8.27e-3, force_kn: None, profile_mm: None, xi: 1.0, sigma: [-0.1, 0.05], n: 2000, basis: Basis::Full, outputs: false };
        let r = primary_resonance(&q, &o).unwrap();
        let folds: Vec<f64> = r.folds.iter().map(|f| f.big_omega).collect();
        let inside = folds.len() == 2 && folds[0].min(folds[1]) < 0.3623 && 0.3623 < folds[0].max(folds[1]);
        println!(
            "s = {s:7.3}: zeta1 {:.3e}, omega1 {:.5}, F {:.3e}, C1 {:.3e}, folds at Omega {:?} (a {:?}), 0.3623 multistable: {inside}",
            m.damping_ratio[0], m.omega[0], r.modulation.force, r.modulation.damping,
            folds.iter().map(|w| format!("{w:.4}")).collect::<Vec<_>>(),
            r.folds.iter().map(|f| format!("{:.4}", f.a)).collect::<Vec<_>>()
        );
    }
}
