//! Probe: stability of NLvib 03 orbits, HB at several (H, N) against shooting (development).
use roller_battery::harmonic::branch::{continue_branch, BranchOptions, StabilityMethod, Start};
use roller_battery::harmonic::problem::{solve_fixed, Free};
use roller_battery::harmonic::residual::Hb;
use roller_battery::harmonic::shooting::{grid_harmonic, shoot};
use roller_battery::harmonic::stability::{eigenvalues, monodromy_with_breaks, MonodromyOptions, OrbitView};
use roller_battery::harmonic::unilateral::switching_instants;
use roller_battery::samples::{Driven, UnilateralTwoDof};
use std::f64::consts::PI;

fn main() {
    let s2 = UnilateralTwoDof::nlvib();
    let w: f64 = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(0.75);
    // start: shooting from a large-amplitude guess on the upper branch
    let amin: f64 = std::env::args().nth(2).and_then(|s| s.parse().ok()).unwrap_or(0.9);
    let hb0 = Hb::new(&s2, 21, 1024, 1);
    let o = BranchOptions { free: Free::Omega { lambda: 1.0 }, range: [0.5, 0.8], from_max: true, h_max: 0.05, max_steps: 3000, stability: StabilityMethod::Off, detect_pd: false, max_amplitude: 100.0, tol: 1e-10, stop_at_pd: false };
    let b = continue_branch(&hb0, &o, Start::Rest, &mut |_| true).unwrap();
    let p = b.points.iter().filter(|p| p.z[3].hypot(p.z[5]) > amin).min_by(|x, y| (x.big_omega - w).abs().total_cmp(&(y.big_omega - w).abs())).unwrap();
    let w = p.big_omega;
    let sys = Driven { sample: &s2, lambda: 1.0, big_omega: w };
    let mut x0 = [0.0; 4];
    for i in 0..2 {
        x0[i] = p.z[i] + (1..=21).map(|k| p.z[(2 * k - 1) * 2 + i]).sum::<f64>();
        x0[2 + i] = w * (1..=21).map(|k| k as f64 * p.z[2 * k * 2 + i]).sum::<f64>();
    }
    let Some(shot) = shoot(&sys, &x0, 2.0 * PI / w, 8192, 1e-12, 60) else { println!("no shot"); return; };
    let rho: Vec<f64> = eigenvalues(&shot.monodromy).unwrap().iter().map(|r| r.norm()).collect();
    let (ac, bc) = grid_harmonic(&shot.traj, 1, 1);
    println!("shooting Ω {w}: a {:.6}, |ρ| {rho:?}", ac.hypot(bc));
    for &(h, n) in &[(21usize, 1024usize), (35, 1024), (60, 4096), (120, 8192)] {
        let hb = Hb::new(&s2, h, n, 1);
        // initial guess: the shooting grid's harmonics
        let mut z = vec![0.0; hb.dim()];
        for k in 0..=h {
            for i in 0..2 {
                let (a, b) = grid_harmonic(&shot.traj, i, k);
                if k == 0 { z[i] = a; } else { z[(2 * k - 1) * 2 + i] = a; z[2 * k * 2 + i] = b; }
            }
        }
        let Some(s) = solve_fixed(&hb, &z, w, 1.0, 1e-12, 1.0, 40) else { println!("H {h}: no HB"); continue; };
        let a = s.z[3].hypot(s.z[5]);
        let orb = OrbitView { h, q: &s.z, u: &[], big_omega: w, lambda: 1.0, nu: 1 };
        let br = switching_instants(&s2, &orb, 8192);
        let m: Vec<f64> = [512, 2048, 8192].iter().map(|&st| eigenvalues(&monodromy_with_breaks(&s2, &orb, &MonodromyOptions { steps: st, ..Default::default() }, &br).unwrap()).unwrap().iter().map(|r| r.norm()).fold(0.0, f64::max)).collect();
        // the shooting grid's own orbit (H harmonics of the true orbit)
        let orb2 = OrbitView { h, q: &z, u: &[], big_omega: w, lambda: 1.0, nu: 1 };
        let br2 = switching_instants(&s2, &orb2, 8192);
        let m2 = eigenvalues(&monodromy_with_breaks(&s2, &orb2, &MonodromyOptions { steps: 8192, ..Default::default() }, &br2).unwrap()).unwrap().iter().map(|r| r.norm()).fold(0.0, f64::max);
        println!("H {h} N {n}: a {a:.6} (rel {:.1e}), switches {:?} vs shooting {:?}; located monodromy max|ρ| 512/2048/8192: {m:?}; on the shooting orbit's H harmonics: {m2:.5}", (a - ac.hypot(bc)).abs() / ac.hypot(bc), br, shot.traj.switch_times);
    }
}
