//! Probe: the verdicts of an exact FRC against a fine monodromy (2048 steps per base period),
//! on the Ω-periodic branch and its Ω/2 branches (issue 20).
//!
//! `cargo run --release --example stability_probe -- 0.70 0.76` (window; default [0.70, 0.76]).
use roller_battery::harmonic::branch::{continue_branch, BranchOptions, SpecialKind, StabilityMethod, Start};
use roller_battery::harmonic::model::{BatteryLoad, BatteryModel};
use roller_battery::harmonic::problem::Free;
use roller_battery::harmonic::residual::{Hb, Want};
use roller_battery::harmonic::stability::{eigenvalues, monodromy, MonodromyOptions, OrbitView};
use roller_battery::harmonic::switching::follow_subharmonic;
use roller_battery::model::{Linear, Params, System};

fn main() {
    let a: Vec<f64> = std::env::args().skip(1).filter_map(|s| s.parse().ok()).collect();
    let (w0, w1) = (a.first().copied().unwrap_or(0.70), a.get(1).copied().unwrap_or(0.76));
    let p = Params::default();
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    let model = BatteryModel::new(&sys, &lin, BatteryLoad::rollers(&sys));
    let h = 7;
    let hb = Hb::new(&model, h, 4 * h + 4, 1);
    let hb2 = Hb::new(&model, 2 * h, 8 * h + 8, 2);
    let lambda = 8.27e-3;
    let mo = MonodromyOptions::default();
    let o = BranchOptions { free: Free::Omega { lambda }, range: [w0, w1], from_max: false, h_max: 0.1, max_steps: 2000, stability: StabilityMethod::Monodromy(mo), detect_pd: true, max_amplitude: 1.5, tol: 1e-6, stop_at_pd: false };
    let t = std::time::Instant::now();
    let br = continue_branch(&hb, &o, Start::Rest, &mut |_| true).unwrap();
    println!("branch 0: {} points in {:.2} s, start {:?}", br.points.len(), t.elapsed().as_secs_f64(), br.start);
    let mut all = vec![(1usize, br.clone())];
    for pd in br.special.iter().filter(|s| s.kind == SpecialKind::PD) {
        let o2 = BranchOptions { detect_pd: false, stability: StabilityMethod::Monodromy(MonodromyOptions { steps: 2 * mo.steps, max_steps: 2 * mo.max_steps, ..mo }), ..o.clone() };
        let t = std::time::Instant::now();
        if let Ok(b2) = follow_subharmonic(&hb, &hb2, &br.points[pd.index], &o2, &mut |_| true) {
            println!("Ω/2 branch from PD at point {}: {} points in {:.2} s", pd.index, b2.points.len(), t.elapsed().as_secs_f64());
            all.push((2, b2));
        }
    }
    let (mut agree, mut total, mut worst) = (0usize, 0usize, 0.0f64);
    for (nu, b) in &all {
        let hh = if *nu == 1 { &hb } else { &hb2 };
        let sp: Vec<String> = b.special.iter().map(|s| format!("{:?}@{}", s.kind, s.index)).collect();
        println!("nu = {nu}: special {}", sp.join(" "));
        for (i, pt) in b.points.iter().enumerate() {
            let e = hh.eval(&pt.z, pt.big_omega, lambda, Want::default()).unwrap();
            let orb = OrbitView { h: hh.basis.h, q: &pt.z, u: &e.u, big_omega: pt.big_omega, lambda, nu: *nu };
            let fine = eigenvalues(&monodromy(&model, &orb, &MonodromyOptions { steps: 2048 * nu, ..mo }).unwrap()).unwrap().iter().map(|r| r.norm()).fold(0.0, f64::max);
            let mx = pt.multipliers.iter().map(|r| r.norm()).fold(0.0, f64::max);
            let err = pt.multiplier_error.unwrap_or(f64::NAN);
            let ok = (fine - mx).abs() <= err;
            total += 1;
            agree += usize::from(ok);
            worst = worst.max((fine - mx).abs() / err);
            let fine_verdict = if fine > 1.0 { "unstable" } else { "stable" };
            if !ok {
                for st in [64usize, 128, 256, 512, 1024, 2048] {
                    let mut m: Vec<f64> = eigenvalues(&monodromy(&model, &orb, &MonodromyOptions { steps: st * nu, ..mo }).unwrap()).unwrap().iter().map(|r| r.norm()).collect();
                    m.sort_by(|a, b| b.total_cmp(a));
                    println!("      {:5}: {}", st * nu, m.iter().take(14).map(|v| format!("{v:.5}")).collect::<Vec<_>>().join(" "));
                }
            }
            println!("{i:3} Ω {:.6} {:>9} max|μ| {mx:.6} ± {err:.1e} ({:4} steps)  2048: {fine:.6} {fine_verdict}{}", pt.big_omega, format!("{:?}", pt.verdict.unwrap()), pt.stability_steps, if ok { "" } else { "  <-- outside the error" });
        }
    }
    println!("{agree} of {total} points: the 2048-step max|μ| within the reported error (largest |difference|/error {worst:.2})");
}
