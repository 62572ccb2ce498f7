//! NLvib example 03 (2-DOF, unilateral spring 100× the structure): the FRC by harmonic balance
//! with its special points at several (H, N), with the monodromy's stability
//! (`cargo run --release --example unilateral_frc [H N]...`, default 21 1024 and 35 2048).
use roller_battery::harmonic::branch::{continue_branch, BranchOptions, StabilityMethod, Start};
use roller_battery::harmonic::convergence::harmonic_amplitude;
use roller_battery::harmonic::options::HbOptions;
use roller_battery::harmonic::problem::Free;
use roller_battery::harmonic::stability::MonodromyOptions;
use roller_battery::samples::UnilateralTwoDof;

fn main() {
    let args: Vec<usize> = std::env::args().skip(1).filter_map(|s| s.parse().ok()).collect();
    let cases: Vec<(usize, usize)> = if args.len() >= 2 { args.chunks(2).filter(|c| c.len() == 2).map(|c| (c[0], c[1])).collect() } else { vec![(21, 1024), (35, 2048)] };
    let s2 = UnilateralTwoDof::nlvib();
    for (h, n) in cases {
        let hb = match HbOptions::with_samples(h, n).build(&s2, 1) {
            Ok(hb) => hb,
            Err(e) => {
                println!("H {h} N {n}: {e}");
                continue;
            }
        };
        let o = BranchOptions { free: Free::Omega { lambda: 1.0 }, range: [0.5, 0.8], from_max: true, h_max: 0.05, max_steps: 3000, stability: StabilityMethod::Monodromy(MonodromyOptions::default()), detect_pd: true, max_amplitude: 100.0, tol: 1e-10, stop_at_pd: false };
        let t0 = std::time::Instant::now();
        let b = continue_branch(&hb, &o, Start::Rest, &mut |_| true).expect("branch");
        let a2 = |z: &[f64]| harmonic_amplitude(z, 2, 1, 1);
        let peak = b.points.iter().map(|p| (p.big_omega, a2(&p.z))).fold((0.0, 0.0), |m, x| if x.1 > m.1 { x } else { m });
        println!("H {h} N {n}: {} points, {:.2} s, peak Ω {:.5} a {:.5}", b.points.len(), t0.elapsed().as_secs_f64(), peak.0, peak.1);
        let mut kinds = std::collections::BTreeMap::new();
        for s in &b.special {
            *kinds.entry(format!("{:?}", s.kind)).or_insert(0) += 1;
        }
        println!("  special points: {kinds:?}");
        for s in &b.special {
            let p = &b.points[s.index];
            println!("  {:?} Ω {:.6} a {:.6}", s.kind, p.big_omega, a2(&p.z));
        }
        // every crossing of the branch with Ω* = 0.7554 (inside the fold cascade), each shot
        // by the event-located shooting from the interpolated HB state: distinct orbits at one
        // Ω mean the folds are those of the true FRC
        let ws = 0.7554;
        for (i, pair) in b.points.windows(2).enumerate() {
            let (p0, p1) = (&pair[0], &pair[1]);
            if (p0.big_omega - ws) * (p1.big_omega - ws) > 0.0 {
                continue;
            }
            let t = (ws - p0.big_omega) / (p1.big_omega - p0.big_omega);
            let z0: Vec<f64> = p0.z.iter().zip(&p1.z).map(|(a, b)| a + t * (b - a)).collect();
            let Some(s) = roller_battery::harmonic::problem::solve_fixed(&hb, &z0, ws, 1.0, 1e-12, 1.0, 40) else { continue };
            let mut x0 = [0.0; 4];
            for c in 0..2 {
                x0[c] = s.z[c] + (1..=h).map(|k| s.z[(2 * k - 1) * 2 + c]).sum::<f64>();
                x0[2 + c] = ws * (1..=h).map(|k| k as f64 * s.z[2 * k * 2 + c]).sum::<f64>();
            }
            let sys = roller_battery::samples::Driven { sample: &s2, lambda: 1.0, big_omega: ws };
            match roller_battery::harmonic::shooting::shoot(&sys, &x0, 2.0 * std::f64::consts::PI / ws, 4096, 1e-11, 30) {
                Some(sh) => {
                    let (ac, bc) = roller_battery::harmonic::shooting::grid_harmonic(&sh.traj, 1, 1);
                    println!("  Ω* {ws}: branch segment {i}: a HB {:.6}, shooting {:.6}", a2(&s.z), ac.hypot(bc));
                }
                None => println!("  Ω* {ws}: branch segment {i}: a HB {:.6}, shooting did not converge", a2(&s.z)),
            }
        }
    }
}
