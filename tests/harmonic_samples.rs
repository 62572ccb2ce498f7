//! Harmonic balance (src/harmonic) on the samples with known answers (src/samples.rs), models
//! without a linear subsystem (n_u = n_y = 0):
//! - forced Duffing, H = 1: the single-harmonic closed form (amplitudes at several Ω, both
//!   folds of the Ω-continuation, the middle branch unstable);
//! - forced Duffing, H = 5–9: RK4 time integration (steady state, first harmonic), H
//!   convergence; Floquet multipliers by the monodromy matrix, Hill's method and a
//!   finite-difference monodromy of RK4 shooting on all three branches, step halving;
//! - eq. (23): the eq. (27) backbone at small amplitude;
//! - the 2-DOF 2:1 sample (ν = 2): single-mode response below the threshold, saturation above
//!   it against the 2:1 modulation equations, the single-mode instability (multiplier beyond
//!   −1 over T, beyond +1 over 2T), Hill against the monodromy, RK4, and the ν = 1
//!   period-doubling test at the ν = 2 threshold.
#![cfg(not(target_arch = "wasm32"))]

use nalgebra::{Complex, DVector};
use roller_battery::harmonic::branch::{continue_branch, orbit_multipliers, pd_test, BranchOptions, HbBranch, SpecialKind, StabilityMethod};
use roller_battery::harmonic::model::HbModel;
use roller_battery::harmonic::problem::{solve_fixed, Free};
use roller_battery::harmonic::residual::{Hb, Want};
use roller_battery::harmonic::stability::{eigenvalues, hill_exponents, monodromy, multipliers_of, MonodromyOptions, OrbitView};
use roller_battery::samples::{ForcedDuffing, OneDof, TwoToOneSample};
use std::f64::consts::PI;

type C = Complex<f64>;

/// The Duffing oscillator of these tests: ω = 1, ζ = 2.5 %, hardening; at λ = 0.1 the
/// response peaks near a ≈ 1.3 (strongly nonlinear: the third harmonic is ~2 % of the first)
/// with three solutions for Ω between the folds.
const DUF: ForcedDuffing = ForcedDuffing { omega: 1.0, c: 0.05, k3: 1.0 };
const DUF_LAMBDA: f64 = 0.1;

/// Amplitude of harmonic k of coordinate i of HB coefficients (slots × n_q).
fn amp(z: &[f64], nq: usize, k: usize, i: usize) -> f64 {
    z[(2 * k - 1) * nq + i].hypot(z[2 * k * nq + i])
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Coefficients of a Duffing orbit with first harmonic (a1, b1), in a basis of `h` harmonics.
fn duffing_guess(h: usize, a1: f64, b1: f64) -> Vec<f64> {
    let mut z = vec![0.0; 2 * h + 1];
    z[1] = a1;
    z[2] = b1;
    z
}

/// The HB solution of the Duffing oscillator at Ω from the single-harmonic solution of
/// amplitude a (Newton, tolerance 1e−12).
fn duffing_hb(hb: &Hb<ForcedDuffing>, w: f64, a: f64) -> Vec<f64> {
    let (a1, b1) = DUF.single_harmonic_coefficients(DUF_LAMBDA, w, a);
    let s = solve_fixed(hb, &duffing_guess(hb.basis.h, a1, b1), w, DUF_LAMBDA, 1e-12, 1e-12, 30).unwrap_or_else(|| panic!("Newton at Ω {w}, a {a}"));
    assert!(s.residual < 1e-12, "residual {}", s.residual);
    s.z
}

/// The largest distance between two sets of multipliers, minimized over their pairings.
fn multiplier_distance(a: &[C], b: &[C]) -> f64 {
    assert_eq!(a.len(), b.len());
    fn perms(n: usize) -> Vec<Vec<usize>> {
        if n == 0 {
            return vec![vec![]];
        }
        let mut out = Vec::new();
        for p in perms(n - 1) {
            for k in 0..n {
                let mut q = p.clone();
                q.insert(k, n - 1);
                out.push(q);
            }
        }
        out
    }
    perms(a.len()).iter().map(|p| p.iter().enumerate().map(|(i, &j)| (a[i] - b[j]).norm()).fold(0.0, f64::max)).fold(f64::INFINITY, f64::min)
}

#[test]
fn samples_hb_derivatives_equal_central_differences() {
    // Models without a linear subsystem: ∂R/∂Q, ∂R/∂Ω, ∂R/∂λ of Hb::eval (ν = 1 and 2).
    let two = TwoToOneSample::sample(0.004);
    let one = OneDof { omega: 0.6, c: 0.03, ci2: -0.2, cd2: -0.1, ck2: 0.25, ci3: 0.15, cd3: 0.3, ck3: -0.5, f: 0.7, big_omega: 0.0 };
    fn check<M: HbModel>(hb: &Hb<M>, w: f64, l: f64) {
        let m = hb.dim();
        let z: Vec<f64> = (0..m).map(|i| 0.3 * ((i as f64 * 0.731).sin() + 0.3) / (1.0 + (i / hb.model.nq()) as f64)).collect();
        let e = hb.eval(&z, w, l, Want { jac: true, d_omega: true, d_lambda: true }).unwrap();
        let j = e.jac.clone().unwrap();
        let eps = 1e-6;
        let r = |z: &[f64], w: f64, l: f64| hb.eval(z, w, l, Want::default()).unwrap().r;
        let mut worst: f64 = 0.0;
        for c in 0..m {
            let (mut zp, mut zm) = (z.clone(), z.clone());
            zp[c] += eps;
            zm[c] -= eps;
            worst = worst.max(((r(&zp, w, l) - r(&zm, w, l)) / (2.0 * eps) - j.column(c)).amax());
        }
        // central differences of a polynomial residual of size ~1: truncation ~eps² ≈ 1e−12,
        // round-off ~1e−16/eps = 1e−10
        assert!(worst < 1e-8 * j.amax(), "ν {}: Jacobian vs FD {worst:e}", hb.nu);
        let fd_w = (r(&z, w + eps, l) - r(&z, w - eps, l)) / (2.0 * eps);
        let dw = e.d_omega.unwrap();
        assert!((&fd_w - &dw).amax() < 1e-8 * dw.amax(), "ν {}: dR/dΩ {:e}", hb.nu, (&fd_w - &dw).amax());
        let fd_l = (r(&z, w, l + eps) - r(&z, w, l - eps)) / (2.0 * eps);
        let dl = e.d_lambda.unwrap();
        assert!((&fd_l - &dl).amax() < 1e-8 * dl.amax(), "ν {}: dR/dλ {:e}", hb.nu, (&fd_l - &dl).amax());
    }
    check(&Hb::new(&DUF, 5, 32, 1), 1.3, 0.1);
    check(&Hb::new(&one, 4, 24, 1), 0.7, 0.2);
    check(&Hb::new(&two, 5, 32, 2), 2.0, 0.05);
    check(&Hb::new(&two, 3, 24, 1), 2.0, 0.05);
}

#[test]
fn duffing_h1_amplitudes_equal_the_single_harmonic_closed_form() {
    let hb = Hb::new(&DUF, 1, 16, 1);
    let mut three = 0;
    for w in [0.6, 1.0, 1.2, 1.3, 1.4, 1.45, 1.5, 2.0] {
        let roots = DUF.single_harmonic_amplitudes(DUF_LAMBDA, w);
        three += usize::from(roots.len() == 3);
        for &a in &roots {
            let z = duffing_hb(&hb, w, a);
            let (a1, b1) = DUF.single_harmonic_coefficients(DUF_LAMBDA, w, a);
            println!("Ω {w}: a {a:.12} HB {:.12} (c0 {:.1e})", amp(&z, 1, 1, 0), z[0]);
            // H = 1 with N = 16 samples is the single-harmonic balance exactly (q³ has
            // harmonics ≤ 3 < N − 1): equal to Newton's tolerance
            assert!(rel(amp(&z, 1, 1, 0), a) < 1e-10, "Ω {w}: HB {} vs {a}", amp(&z, 1, 1, 0));
            assert!((z[1] - a1).abs() < 1e-10 * a && (z[2] - b1).abs() < 1e-10 * a);
            assert!(z[0].abs() < 1e-12);
        }
    }
    assert!(three >= 3, "{three} frequencies in the three-solution range");
}

fn omega_options(lambda: f64, range: [f64; 2]) -> BranchOptions {
    BranchOptions {
        free: Free::Omega { lambda },
        range,
        from_max: false,
        h_max: 0.05,
        max_steps: 2000,
        stability: StabilityMethod::Monodromy(MonodromyOptions::default()),
        detect_pd: false,
        max_amplitude: 100.0,
        tol: 1e-10,
    }
}

fn specials(b: &HbBranch, kind: SpecialKind) -> Vec<usize> {
    b.special.iter().filter(|s| s.kind == kind).map(|s| s.index).collect()
}

#[test]
fn duffing_h1_continuation_finds_the_closed_form_folds_and_the_middle_branch_is_unstable() {
    let hb = Hb::new(&DUF, 1, 16, 1);
    let range = [0.5, 2.0];
    let t0 = std::time::Instant::now();
    let b = continue_branch(&hb, &omega_options(DUF_LAMBDA, range), None, &mut |_, _, _| true).expect("branch");
    println!("{} points, {} steps ({} rejected), stop {:?}, {:.1} ms", b.points.len(), b.steps, b.rejected, b.stop, t0.elapsed().as_secs_f64() * 1e3);
    let folds = DUF.single_harmonic_folds(DUF_LAMBDA, range, 400);
    assert_eq!(folds.len(), 2, "{folds:?}");
    let lp = specials(&b, SpecialKind::LP);
    assert_eq!(lp.len(), 2, "{:?}", b.special);
    // continuation order from Ω = 0.5: up the resonant (upper) branch to the jump-down fold
    // (Ω_max), back along the middle branch to the jump-up fold (Ω_min), out on the lower one
    let mut found: Vec<(f64, f64)> = lp.iter().map(|&i| (b.points[i].big_omega, amp(&b.points[i].z, 1, 1, 0))).collect();
    found.sort_by(|x, y| x.0.total_cmp(&y.0));
    for (&(w, a), &(wc, ac)) in found.iter().zip(&folds) {
        println!("fold: HB Ω {w:.12} a {a:.12}, closed form Ω {wc:.12} a {ac:.12} (ΔΩ {:.1e}, Δa {:.1e})", w - wc, a - ac);
        // the LP is refined on the tangent's Ω component, so Ω is second-order accurate in the
        // refinement's error and a first-order (measured: ΔΩ ≤ 2e−15, Δa ≤ 5e−10)
        assert!((w - wc).abs() < 1e-11, "Ω {w} vs {wc}");
        assert!((a - ac).abs() < 1e-8 * ac, "a {a} vs {ac}");
    }
    let mut counted = [0usize; 3];
    for (i, p) in b.points.iter().enumerate() {
        if lp.contains(&i) {
            continue;
        }
        let a = amp(&p.z, 1, 1, 0);
        let roots = DUF.single_harmonic_amplitudes(DUF_LAMBDA, p.big_omega);
        // which root: the nearest
        let k = (0..roots.len()).min_by(|&i, &j| (roots[i] - a).abs().total_cmp(&(roots[j] - a).abs())).unwrap();
        assert!(rel(a, roots[k]) < 1e-8, "Ω {}: a {a} vs {roots:?}", p.big_omega);
        let middle = roots.len() == 3 && k == 1;
        let expect_stable = !middle;
        assert_eq!(p.stable, Some(expect_stable), "Ω {} a {a}: {:?}", p.big_omega, p.multipliers);
        counted[if middle { 1 } else if roots.len() == 3 && k == 2 { 2 } else { 0 }] += 1;
    }
    println!("points on lower/middle/upper: {counted:?}");
    assert!(counted.iter().all(|&n| n >= 5), "{counted:?}");
    // H = 7: the exact orbit to ~1e−9; its folds move (the third harmonic is ~2 % at the
    // peak), and the monodromy multipliers of its points agree with the verdicts: a real one
    // beyond +1 on the middle branch, all inside the unit circle elsewhere. (On the H = 1
    // orbits they do not near the upper fold: along the middle branch down to Ω ≈ 1.41 the
    // exact variational equations about the H = 1 orbit give a stable pair, the orbit being
    // 2 % off a solution where the multiplier is within 2 % of +1.)
    let hb7 = Hb::new(&DUF, 7, 64, 1);
    // 512 steps: the default 64 are too coarse here (the stiffness ω² + 3k3q² reaches 6ω²; at
    // Ω = 1.5209 on the upper branch 64 steps give a real pair 1.022, 0.796, 1024 steps
    // 0.899 ± 0.068i)
    let o7 = BranchOptions { stability: StabilityMethod::Monodromy(MonodromyOptions { steps: 512, rho_inf: 0.8 }), ..omega_options(DUF_LAMBDA, range) };
    let b7 = continue_branch(&hb7, &o7, None, &mut |_, _, _| true).expect("branch");
    let lp7 = specials(&b7, SpecialKind::LP);
    assert_eq!(lp7.len(), 2, "{:?}", b7.special);
    for (&i, f) in lp7.iter().zip(folds.iter().rev()) {
        let p = &b7.points[i];
        println!("H = 7 fold: Ω {:.6} a {:.6} (H = 1: Ω {:.6} a {:.6})", p.big_omega, amp(&p.z, 1, 1, 0), f.0, f.1);
    }
    let mut n = [0usize; 2];
    for p in &b7.points {
        let near_one = p.multipliers.iter().map(|r| (r - 1.0).norm()).fold(f64::INFINITY, f64::min);
        if near_one < 0.02 {
            continue; // at a fold the 64-step monodromy's multiplier is within its O(h²) error of +1
        }
        let beyond: Vec<_> = p.multipliers.iter().filter(|r| r.norm() > 1.0).collect();
        if p.stable == Some(false) {
            assert!(beyond.len() == 1 && beyond[0].re > 1.0 && beyond[0].im == 0.0, "Ω {}: {:?}", p.big_omega, p.multipliers);
            n[1] += 1;
        } else {
            assert!(p.stable == Some(true) && beyond.is_empty(), "Ω {}: {:?}", p.big_omega, p.multipliers);
            n[0] += 1;
        }
    }
    println!("H = 7: {} points, stable/unstable checked {n:?}", b7.points.len());
    assert!(n[0] >= 20 && n[1] >= 10, "{n:?}");
}

/// Fourier coefficients [c0, a1, b1, …, a_h, b_h] of one period of Duffing samples (N equal
/// steps: exact for harmonics below N/2 of a periodic signal, spectrally accurate otherwise).
fn fourier(samples: &[f64], h: usize) -> Vec<f64> {
    let n = samples.len() as f64;
    let mut out = vec![samples.iter().sum::<f64>() / n];
    for k in 1..=h {
        let (mut a, mut b) = (0.0, 0.0);
        for (s, q) in samples.iter().enumerate() {
            let ph = 2.0 * PI * (k * s) as f64 / n;
            a += q * ph.cos();
            b += q * ph.sin();
        }
        out.push(2.0 * a / n);
        out.push(2.0 * b / n);
    }
    out
}

/// RK4 from x0 at t = 0 over `periods` periods of Ω (`spp` steps each); the samples of q over
/// the last period, and the state change over it (how far from periodic).
fn duffing_steady_state(w: f64, x0: [f64; 2], periods: usize, spp: usize) -> (Vec<f64>, f64) {
    let h = 2.0 * PI / w / spp as f64;
    let mut x = x0;
    for p in 0..periods - 1 {
        x = DUF.rk4(DUF_LAMBDA, w, x, (p * spp) as f64 * h, h, spp);
    }
    let start = x;
    let mut qs = Vec::with_capacity(spp);
    for s in 0..spp {
        qs.push(x[0]);
        x = DUF.rk4(DUF_LAMBDA, w, x, ((periods - 1) * spp + s) as f64 * h, h, 1);
    }
    (qs, (x[0] - start[0]).hypot(x[1] - start[1]))
}

#[test]
fn duffing_h7_equals_rk4_steady_state_and_converges_in_h() {
    // Ω = 0.8 (one solution, from rest) and Ω = 1.4 (three: the upper and lower branches, from
    // their HB orbit with the first harmonic perturbed by 5 %; the middle one is unstable).
    let hbs: Vec<Hb<ForcedDuffing>> = [5, 7, 9].iter().map(|&h| Hb::new(&DUF, h, 64, 1)).collect();
    for (w, which) in [(0.8, 0usize), (1.4, 0), (1.4, 2)] {
        let a = DUF.single_harmonic_amplitudes(DUF_LAMBDA, w)[which];
        let zs: Vec<Vec<f64>> = hbs.iter().map(|hb| duffing_hb(hb, w, a)).collect();
        let x0 = if w < 1.0 {
            [0.0, 0.0]
        } else {
            let mut q = [0.0; 3];
            hbs[1].basis.eval_at(&zs[1], 1, 0.0, 0, &mut q[..1]);
            hbs[1].basis.eval_at(&zs[1], 1, 0.0, 1, &mut q[1..2]);
            [1.05 * q[0], 1.05 * w * q[1]]
        };
        let (fine, drift) = duffing_steady_state(w, x0, 300, 1024);
        let (coarse, _) = duffing_steady_state(w, x0, 300, 512);
        let (coarser, _) = duffing_steady_state(w, x0, 300, 256);
        let (cf, cc, c4) = (fourier(&fine, 9), fourier(&coarse, 9), fourier(&coarser, 9));
        let a1 = cf[1].hypot(cf[2]);
        let d = |x: &[f64], y: &[f64]| (x[1] - y[1]).hypot(x[2] - y[2]);
        // RK4 is fourth order (observed between T/256, T/512, T/1024): the T/512 − T/1024
        // difference is 15× the T/1024 error
        let order = (d(&c4, &cc) / d(&cc, &cf)).log2();
        assert!((order - 4.0).abs() < 0.3, "RK4 order {order}");
        let rk_err = d(&cf, &cc) / 15.0;
        let (e5, e7, e9) = (d(&zs[0], &cf), d(&zs[1], &cf), d(&zs[2], &cf));
        let (h5, h7) = (d(&zs[0], &zs[2]), d(&zs[1], &zs[2]));
        let phase = |z: &[f64]| z[2].atan2(z[1]);
        // Richardson: cf + (cf − cc)/15 removes the h⁴ term of RK4
        let rich: Vec<f64> = cf.iter().zip(&cc).map(|(f, c)| f + (f - c) / 15.0).collect();
        let e_rich = d(&zs[2], &rich);
        println!(
            "Ω {w} branch {which}: |q1| {a1:.10} (H=1 closed form {a:.6}), drift {drift:.1e}, RK4 order {order:.2} err ≈ {rk_err:.1e}; |HB−RK4| H5 {e5:.1e} H7 {e7:.1e} H9 {e9:.1e}, H9−Richardson {e_rich:.1e}; |H−H9| H5 {h5:.1e} H7 {h7:.1e}; phase HB {:.10} RK4 {:.10}; |q3| {:.2e} |q5| {:.2e}",
            phase(&zs[1]),
            phase(&cf),
            amp(&zs[2], 1, 3, 0),
            amp(&zs[2], 1, 5, 0)
        );
        // the transient is gone (the state repeats after a period to ~round-off)
        assert!(drift < 1e-12, "drift {drift}");
        // HB (H = 7) equals the RK4 steady state to the integrator's error plus its own
        // truncation (H7 − H9); the first harmonic's amplitude and phase with it
        assert!(e7 <= 2.0 * rk_err + h7 + 1e-14, "H7 vs RK4: {e7:e} (RK4 error {rk_err:e}, H7−H9 {h7:e})");
        assert!(rel(amp(&zs[1], 1, 1, 0), a1) < 2.0 * (rk_err + h7) / a1 + 1e-13);
        assert!((phase(&zs[1]) - phase(&cf)).abs() < 2.0 * (rk_err + h7) / a1 + 1e-13);
        // with RK4's h⁴ term extrapolated away, H = 9 and RK4 agree to a fraction of RK4's
        // error (the rest is RK4's next term: its observed order is 4.0–4.3; measured ≤ 0.16)
        assert!(e_rich < 0.3 * rk_err, "H9 vs Richardson: {e_rich:e} (RK4 error {rk_err:e})");
        // H convergence: the higher harmonics fall geometrically (|q5|/|q3| ≈ 2e−2 on the
        // upper branch), and so does the first harmonic's error H vs H + 2
        if which == 2 {
            assert!(h7 < 0.01 * h5 && h5 > 1e-9, "H5 − H9 {h5:e}, H7 − H9 {h7:e}");
            // the single-harmonic closed form is off by the higher harmonics' feedback (~1 %)
            assert!(rel(a1, a) > 1e-3 && rel(a1, a) < 3e-2);
        }
        // higher harmonics of the steady state: the third (largest) one equals RK4's
        let d3 = (zs[2][5] - rich[5]).hypot(zs[2][6] - rich[6]);
        println!("    third harmonic: HB {:.3e}, H9 − Richardson {d3:.1e}", amp(&zs[2], 1, 3, 0));
        assert!(d3 < 0.3 * rk_err + 1e-13, "third harmonic: {d3:e}");
    }
}
