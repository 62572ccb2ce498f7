//! Convergence of the battery's harmonic balance under unilateral contact in the harmonics H
//! and the AFT samples N (issue 23, branch `hbconv`): the default case's mode-1 FRC
//! (Ω ∈ [0.30, 0.40], rollers in phase) at the paper's load, continued at (H_b, N_b) without
//! stability; then at its largest-amplitude point and at its point with the most contact loss
//! (the most negative lift-off margin φ, the smallest unclipped contact force) the solution is
//! re-solved by Newton at fixed Ω (from the previous resolution's coefficients, zero-padded)
//! for each H of the list at N = `n_ref`, and for each N of the list at H = `h_ref`. Printed:
//! the mode-1 modal amplitude (periodicResponse's `amplitude`), φ as a force [kN] and its
//! roller, and the number of (sample, roller) pairs out of contact.
//! `cargo run --release --example hb_convergence -- [profile 0|1] [stops 0|1] [H_b] [N_b]
//!  [H list, comma] [n_ref] [N list, comma] [h_ref]`
//! profile 1: the rope-profile excitation at the force-equivalent δ (K_i f_c δ/L_hb = λ f_c).
use roller_battery::harmonic::battery_unilateral::UnilateralBatteryModel;
use roller_battery::harmonic::branch::{continue_branch, BranchOptions, StabilityMethod, Start};
use roller_battery::harmonic::damped_newton::solve_damped;
use roller_battery::harmonic::model::BatteryLoad;
use roller_battery::harmonic::outputs::full_coefficients;
use roller_battery::harmonic::problem::{solve_fixed, Free};
use roller_battery::harmonic::residual::Hb;
use roller_battery::harmonic::unilateral::{contact_samples, lift_off_margin};
use roller_battery::model::params::{ContactLaw, Stops};
use roller_battery::model::{Linear, Params, System};

fn list(s: Option<&String>, d: &[usize]) -> Vec<usize> {
    s.map(|s| s.split(',').filter_map(|v| v.parse().ok()).collect()).unwrap_or_else(|| d.to_vec())
}

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let profile = a.get(1).map(|s| s == "1").unwrap_or(false);
    let stops = a.get(2).map(|s| s == "1").unwrap_or(false);
    let hb_h: usize = a.get(3).and_then(|s| s.parse().ok()).unwrap_or(7);
    let hb_n: usize = a.get(4).and_then(|s| s.parse().ok()).unwrap_or(512);
    let hs = list(a.get(5), &[7, 11, 15, 21, 25, 30, 35, 40]);
    let n_ref: usize = a.get(6).and_then(|s| s.parse().ok()).unwrap_or(1024);
    let ns = list(a.get(7), &[256, 512, 1024, 2048, 4096]);
    let h_ref: usize = a.get(8).and_then(|s| s.parse().ok()).unwrap_or(21);
    let mut p = Params::default();
    p.contact = ContactLaw::Unilateral;
    if stops {
        p.stops = Stops::on();
    }
    let mut sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    let modal = roller_battery::modal::modal_analysis(&sys, &lin).unwrap();
    let mpsi = &lin.m * modal.shape(0);
    let lambda = if profile {
        sys.set_profile_excitation();
        8.27e-3 / sys.contact_k[0]
    } else {
        8.27e-3
    };
    let fc = sys.scales.force;
    let model = UnilateralBatteryModel::new(&sys, &lin, BatteryLoad::rollers(&sys));
    let n = sys.n;
    println!("profile {profile} (λ {lambda:.6e}, δ = {:.4} mm), stops {stops}, branch at H {hb_h} N {hb_n}", lambda * sys.scales.length * 1e3);
    let hb = Hb::new(&model, hb_h, hb_n, 1);
    let bo = BranchOptions {
        free: Free::Omega { lambda },
        range: [0.30, 0.40],
        from_max: false,
        h_max: 0.1,
        max_steps: 400,
        stability: StabilityMethod::Off,
        detect_pd: false,
        max_amplitude: 1.5,
        tol: 1e-6,
        stop_at_pd: false,
    };
    let t = std::time::Instant::now();
    let b = continue_branch(&hb, &bo, Start::Rest, &mut |_| true).expect("branch");
    println!("branch: {} points, stop {:?}, {:.1} s", b.points.len(), b.stop, t.elapsed().as_secs_f64());
    // amplitude at Ω of the mode-1 coordinate ψᵀM0x, φ [kN] with roller, open (sample, roller) pairs
    let measure = |hb: &Hb<UnilateralBatteryModel>, z: &[f64], w: f64| -> Option<(f64, f64, usize, usize)> {
        let x = full_coefficients(hb, z, w, lambda).ok()?;
        let proj = |sl: usize| (0..n).map(|i| mpsi[i] * x[sl * n + i]).sum::<f64>();
        let amp = proj(1).hypot(proj(2));
        let (phi, roller, _) = lift_off_margin(hb, z, w, lambda)?;
        let open = contact_samples(hb, z, w, lambda)?.iter().filter(|&&v| v < 0.0).count();
        Some((amp, phi * fc * 1e-3, roller + 1, open))
    };
    let mut info: Vec<(f64, f64, f64)> = Vec::new();
    for pt in &b.points {
        let m = measure(&hb, &pt.z, pt.big_omega).unwrap();
        info.push((pt.big_omega, m.0, m.1));
    }
    let peak = (0..info.len()).max_by(|&i, &j| info[i].1.total_cmp(&info[j].1)).unwrap();
    let loss = (0..info.len()).min_by(|&i, &j| info[i].2.total_cmp(&info[j].2)).unwrap();
    let lifted = info.iter().filter(|v| v.2 < 0.0).count();
    // the median contact loss: the median φ among the points with φ < 0
    let mut lossy: Vec<usize> = (0..info.len()).filter(|&i| info[i].2 < 0.0).collect();
    lossy.sort_by(|&i, &j| info[i].2.total_cmp(&info[j].2));
    let median = lossy.get(lossy.len() / 2).copied().unwrap_or(peak);
    println!("points with contact loss (φ < 0): {lifted} of {}", info.len());
    for (name, idx) in [("largest amplitude", peak), ("median contact loss", median), ("most contact loss", loss)] {
        let pt = &b.points[idx];
        let w = pt.big_omega;
        println!("== {name}: point {idx}, Ω {w:.6}, a {:.6e}, φ {:+.4} kN", info[idx].1, info[idx].2);
        let solve = |hb: &Hb<UnilateralBatteryModel>, z0: &[f64]| -> Option<Vec<f64>> {
            let mut z = z0.to_vec();
            z.resize(hb.dim(), 0.0);
            z.truncate(hb.dim());
            let scale = z.iter().fold(0.0f64, |m, v| m.max(v.abs())).max(1e-12);
            solve_fixed(hb, &z, w, lambda, 1e-11, scale, 40).or_else(|| solve_damped(hb, &z, w, lambda, 1e-11, 1e-13, scale, 80)).map(|s| s.z)
        };
        // each sequence continues from the previous resolution's solution; the N sequence from
        // the H sequence's solution at h_ref (or the branch point's)
        let run = |label: &str, seq: Vec<(usize, usize)>, from: Vec<f64>| -> Option<Vec<f64>> {
            println!("  -- {label}");
            let mut at_href = None;
            let mut z = from;
            let mut prev: Option<(f64, f64)> = None;
            for (h, nn) in seq {
                let hbx = Hb::new(&model, h, nn, 1);
                let t = std::time::Instant::now();
                match solve(&hbx, &z).and_then(|s| measure(&hbx, &s, w).map(|m| (s, m))) {
                    Some((s, (amp, phi, roller, open))) => {
                        let d = prev.map(|(a0, f0)| format!("δa {:.2e}  δφ {:.2e} kN ({:.2e} of N_static)", (amp - a0).abs() / a0, (phi - f0).abs(), (phi - f0).abs() / (sys.preload[roller - 1] * fc * 1e-3)));
                        println!("  H {h:3} N {nn:5}: a {amp:.7e}  φ {phi:+.5} kN (P{roller})  open {open:5}  {:.1} s  {}", t.elapsed().as_secs_f64(), d.unwrap_or_default());
                        prev = Some((amp, phi));
                        if h == h_ref {
                            at_href = Some(s.clone());
                        }
                        z = s;
                    }
                    None => {
                        println!("  H {h:3} N {nn:5}: Newton failed ({:.1} s); the rest of the sequence skipped", t.elapsed().as_secs_f64());
                        break;
                    }
                }
            }
            at_href
        };
        let at_href = run(&format!("H at N = {n_ref}"), hs.iter().map(|&h| (h, n_ref)).collect(), pt.z.clone());
        let from = at_href.unwrap_or_else(|| pt.z.clone());
        run(&format!("N at H = {h_ref}"), ns.iter().map(|&nn| (h_ref, nn)).collect(), from);
    }
}
