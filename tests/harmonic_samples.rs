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

use nalgebra::{Complex, Vector4};
use roller_battery::harmonic::branch::{continue_branch, pd_test, BranchOptions, HbBranch, SpecialKind, StabilityMethod, Start};
use roller_battery::harmonic::model::HbModel;
use roller_battery::harmonic::problem::{solve_fixed, Free};
use roller_battery::harmonic::residual::{Hb, Want};
use roller_battery::harmonic::stability::{eigenvalues, hill_exponents, monodromy, multipliers_of, MonodromyOptions, OrbitView};
use roller_battery::perturbation::two_to_one::{Excited, TwoToOne};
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

/// The HB solution of the Duffing oscillator at Ω on the basis of `hb` from the single-harmonic
/// solution of amplitude a, raising H by 2 at a time (each solution, padded with zeros, is the
/// next one's first guess; Newton, tolerance 1e−12).
fn duffing_hb(hb: &Hb<ForcedDuffing>, w: f64, a: f64) -> Vec<f64> {
    let (a1, b1) = DUF.single_harmonic_coefficients(DUF_LAMBDA, w, a);
    let mut z = vec![0.0, a1, b1];
    let mut hs: Vec<usize> = (1..hb.basis.h).step_by(2).collect();
    hs.push(hb.basis.h);
    for h in hs {
        z.resize(2 * h + 1, 0.0);
        let step = Hb::new(hb.model, h, hb.basis.n, 1);
        let s = solve_fixed(&step, &z, w, DUF_LAMBDA, 1e-12, 1e-12, 30).unwrap_or_else(|| panic!("Newton at Ω {w}, a {a}, H {h}"));
        assert!(s.residual < 1e-12, "residual {}", s.residual);
        z = s.z;
    }
    z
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
            println!("Ω {w}: a {a:.12} HB {:.12} (rel {:.1e}, c0 {:.1e})", amp(&z, 1, 1, 0), rel(amp(&z, 1, 1, 0), a), z[0]);
            // H = 1 with N = 16 samples is the single-harmonic balance exactly (q³ has
            // harmonics ≤ 3, aliased onto harmonic 1 only for N ≤ 4): equal to Newton's
            // tolerance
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
        stop_at_pd: false,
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
    let b = continue_branch(&hb, &omega_options(DUF_LAMBDA, range), Start::Rest, &mut |_| true).expect("branch");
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
        // the verdict is the monodromy's of the exact equations about the H = 1 orbit (issue
        // 20): on the middle branch that orbit is ~2 % off an exact one, and the variational
        // equations about it give two real multipliers inside the unit circle down to Ω = 1.404
        // at least (0.824, 0.970 there), so the middle branch's instability is checked on the
        // H = 7 orbits below, and the H = 1 verdicts on the lower and upper branches only
        if middle {
            counted[1] += 1;
            continue;
        }
        assert_eq!(p.stable, Some(expect_stable), "Ω {} a {a}: {:?}", p.big_omega, p.multipliers);
        counted[if middle { 1 } else if roots.len() == 3 && k == 2 { 2 } else { 0 }] += 1;
    }
    println!("points on the single or lower / middle / upper branch: {counted:?}");
    assert!(counted.iter().all(|&n| n >= 5), "{counted:?}");
    // H = 7: the exact orbit to ~1e−9; its folds move (the third harmonic is ~2 % at the
    // peak), and the monodromy multipliers of its points agree with the verdicts: a real one
    // beyond +1 on the middle branch, all inside the unit circle elsewhere. (On the H = 1
    // orbits they do not near the upper fold: along the middle branch down to Ω ≈ 1.41 the
    // exact variational equations about the H = 1 orbit give a stable pair, the orbit being
    // ~2 % off the exact one where the real multiplier is within a few % of +1.)
    let hb7 = Hb::new(&DUF, 7, 64, 1);
    // 512 steps: the default 64 are too coarse here (the stiffness ω² + 3k3q² reaches 6ω²; at
    // Ω = 1.5209 on the upper branch 64 steps give a real pair 1.022, 0.796, 1024 steps
    // 0.899 ± 0.068i)
    let o7 = BranchOptions { stability: StabilityMethod::Monodromy(MonodromyOptions { steps: 512, rho_inf: 0.8, ..Default::default() }), ..omega_options(DUF_LAMBDA, range) };
    let b7 = continue_branch(&hb7, &o7, Start::Rest, &mut |_| true).expect("branch");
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
            continue; // at a fold: within the 512-step monodromy's O(h²) error of +1
        }
        let beyond: Vec<_> = p.multipliers.iter().filter(|r| r.norm() > 1.0).collect();
        if p.stable.is_none() {
            continue; // undecided: max|ρ| within its error of 1
        }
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
    // their HB state at t = 0 scaled by 1.05; the middle one is unstable), 300 periods (the
    // transient decays as e^{−ct/2}, e^{−100} at Ω = 0.8), the first harmonic over the last.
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

/// RK4 shooting for the exact periodic orbit of the Duffing oscillator at Ω from x0 (Newton on
/// `φ_T(x0) − x0`, the monodromy by central differences of φ_T in each initial condition):
/// the fixed point and the finite-difference monodromy matrix there (row-major 2 × 2).
fn duffing_shooting(w: f64, mut x0: [f64; 2], spp: usize) -> ([f64; 2], [[f64; 2]; 2]) {
    let h = 2.0 * PI / w / spp as f64;
    let flow = |x: [f64; 2]| DUF.rk4(DUF_LAMBDA, w, x, 0.0, h, spp);
    for _ in 0..20 {
        let fx = flow(x0);
        let mut phi = [[0.0; 2]; 2];
        let eps = 1e-5;
        for j in 0..2 {
            let (mut xp, mut xm) = (x0, x0);
            xp[j] += eps;
            xm[j] -= eps;
            let (fp, fm) = (flow(xp), flow(xm));
            for i in 0..2 {
                phi[i][j] = (fp[i] - fm[i]) / (2.0 * eps);
            }
        }
        let r = [fx[0] - x0[0], fx[1] - x0[1]];
        if r[0].hypot(r[1]) < 1e-13 {
            return (x0, phi);
        }
        // (Φ − I) δ = −r
        let (a, b, c, d) = (phi[0][0] - 1.0, phi[0][1], phi[1][0], phi[1][1] - 1.0);
        let det = a * d - b * c;
        x0[0] -= (d * r[0] - b * r[1]) / det;
        x0[1] -= (-c * r[0] + a * r[1]) / det;
    }
    panic!("shooting did not converge at Ω {w}");
}

/// Eigenvalues of a real 2 × 2 matrix.
fn eig2(m: [[f64; 2]; 2]) -> Vec<C> {
    let (tr, det) = (m[0][0] + m[1][1], m[0][0] * m[1][1] - m[0][1] * m[1][0]);
    let disc = C::new(0.25 * tr * tr - det, 0.0).sqrt();
    vec![C::new(0.5 * tr, 0.0) + disc, C::new(0.5 * tr, 0.0) - disc]
}

#[test]
fn duffing_monodromy_hill_and_rk4_shooting_agree_on_all_three_branches() {
    // Ω = 1.3, λ = 0.1: three orbits (H = 9, the exact orbit to ~1e−10). Reference: RK4
    // shooting at T/2048 (fourth order: ~1e−12) with the finite-difference monodromy
    // (central, δ = 1e−5: truncation ~δ²·φ‴ and round-off ~1e−16/δ meet near 1e−10; δ = 1e−6
    // and 1e−4 are 10× worse).
    // (At Ω = 1.4 the middle orbit is within 6 % of the upper one and plain Newton from its
    // single-harmonic guess leaves for the lower branch once the third harmonic is added.)
    let w = 1.3;
    let period = 2.0 * PI / w;
    let hb = Hb::new(&DUF, 9, 64, 1);
    let roots = DUF.single_harmonic_amplitudes(DUF_LAMBDA, w);
    assert_eq!(roots.len(), 3);
    let liouville = (-DUF.c * period).exp();
    for (k, &a) in roots.iter().enumerate() {
        let z = duffing_hb(&hb, w, a);
        let orb = OrbitView { h: hb.basis.h, q: &z, u: &[], big_omega: w, lambda: DUF_LAMBDA, nu: 1 };
        let mut x = [0.0; 2];
        hb.basis.eval_at(&z, 1, 0.0, 0, &mut x[..1]);
        hb.basis.eval_at(&z, 1, 0.0, 1, &mut x[1..]);
        let x_hb = [x[0], w * x[1]];
        let (x_sh, phi_fd) = duffing_shooting(w, x_hb, 2048);
        let ref_mult = eig2(phi_fd);
        let dx = (x_sh[0] - x_hb[0]).hypot(x_sh[1] - x_hb[1]);
        // Hill's method (complex quadratic eigenproblem of size 2(2hh + 1))
        let hill: Vec<Vec<C>> = [4, 8, 16].iter().map(|&hh| multipliers_of(&hill_exponents(&DUF, &orb, hh, 128).unwrap(), period)).collect();
        let e_hill: Vec<f64> = hill.iter().map(|m| multiplier_distance(m, &ref_mult)).collect();
        // monodromy by generalized-α, 64 … 1024 steps
        let steps = [64, 128, 256, 512, 1024];
        let mono: Vec<(Vec<C>, f64)> = steps
            .iter()
            .map(|&n| {
                let phi = monodromy(&DUF, &orb, &MonodromyOptions { steps: n, rho_inf: 0.8, ..Default::default() }).unwrap();
                let err = (0..2).flat_map(|i| (0..2).map(move |j| (i, j))).map(|(i, j)| (phi[(i, j)] - phi_fd[i][j]).abs()).fold(0.0, f64::max);
                (eigenvalues(&phi).unwrap(), err)
            })
            .collect();
        let e_mono: Vec<f64> = mono.iter().map(|(m, _)| multiplier_distance(m, &ref_mult)).collect();
        let orders: Vec<f64> = mono.windows(2).map(|p| (p[0].1 / p[1].1).log2()).collect();
        println!("branch {k}: a {a:.6}, shooting vs HB x0 {dx:.1e}; RK4-FD multipliers {ref_mult:?} (product {:.3e}, e^(-cT) {liouville:.3e})", (ref_mult[0] * ref_mult[1]).re);
        println!("  Hill hh 4/8/16 vs RK4: {:.1e} {:.1e} {:.1e}; Hill 16 vs monodromy 1024 {:.1e}", e_hill[0], e_hill[1], e_hill[2], multiplier_distance(&hill[2], &mono[4].0));
        println!("  monodromy 64…1024 multipliers vs RK4: {:?}; |Φ − Φ_FD| {:?}; orders {:?}", e_mono.iter().map(|e| format!("{e:.1e}")).collect::<Vec<_>>(), mono.iter().map(|m| format!("{:.1e}", m.1)).collect::<Vec<_>>(), orders.iter().map(|o| format!("{o:.2}")).collect::<Vec<_>>());
        let prod = |m: &[C]| (m[0] * m[1]).re;
        println!("  product of the multipliers − e^(−cT): RK4-FD {:.1e}, Hill {:.1e}, monodromy 1024 {:.1e}", prod(&ref_mult) - liouville, prod(&hill[2]) - liouville, prod(&mono[4].0) - liouville);
        // the HB orbit is the exact one (H = 9: the 11th harmonic, ~5e−9 on the upper branch,
        // times 11Ω in the velocity)
        assert!(dx < 1e-7, "branch {k}: shooting vs HB {dx:e}");
        // Liouville: ρ1ρ2 = exp(−∫c dt) = e^{−cT} (FD: measured ≤ 3e−10; Hill: ≤ 3e−14, the
        // trace of its linearization holds −c exactly; generalized-α: O(h²), 2.5e−6)
        assert!((prod(&ref_mult) - liouville).abs() < 2e-9 && (prod(&hill[2]) - liouville).abs() < 1e-10);
        assert!((prod(&mono[4].0) - liouville).abs() < 1e-5);
        // Hill's method: converged at hh = 8 to the reference's accuracy (measured ≤ 9e−10:
        // the FD's ~1e−10 and the H = 9 orbit's); hh = 4 is truncated on the large orbits
        // (2–5e−4)
        assert!(e_hill[1] < 1e-8 && e_hill[2] < 1e-8, "branch {k}: Hill {e_hill:?}");
        // the monodromy: second order in the step (generalized-α), 6e−5 at 1024 steps
        for o in &orders {
            assert!((o - 2.0).abs() < 0.1, "branch {k}: orders {orders:?}");
        }
        assert!(e_mono[4] < 1e-4, "branch {k}: {e_mono:?}");
        assert!(multiplier_distance(&hill[2], &mono[4].0) < 1e-4);
        // stability: the middle orbit has a real multiplier beyond +1, the outer ones none
        for m in [&ref_mult, &hill[2], &mono[4].0] {
            let beyond: Vec<_> = m.iter().filter(|r| r.norm() > 1.0).collect();
            if k == 1 {
                assert!(beyond.len() == 1 && beyond[0].re > 1.2 && beyond[0].im.abs() < 1e-9, "{m:?}");
            } else {
                assert!(beyond.is_empty() && m.iter().all(|r| r.norm() < 0.95), "{m:?}");
            }
        }
    }
}

#[test]
fn one_dof_hb_backbone_is_eq27_at_small_amplitude() {
    // Eq. (23) with all six coefficients, undamped, at a vanishing load (λ = 1e−13, which
    // only fixes the phase; it moves the orbit off the backbone by δΩ ≈ λ/(2ωa), 2e−7 of
    // Γa² at a = 0.01, while λ = 1e−10 spoils the order at a = 0.01): at Ω = ω + Γ a₀²
    // (eq. 27) the HB orbit's first harmonic a gives Γ_HB = (Ω − ω)/a², equal to Γ up to the
    // next order of the backbone, O(a²) relatively. (Newton's tolerance 1e−8: the phase
    // direction's pivot is ~λ/a, so the sine coefficients carry round-off ~1e−8·a, which
    // changes a only at second order.)
    use roller_battery::perturbation::one_mode::gamma_eq27;
    let sys = OneDof { omega: 0.6, c: 0.0, ci2: -0.2, cd2: -0.1, ck2: 0.25, ci3: 0.15, cd3: 0.3, ck3: -0.5, f: 1.0, big_omega: 0.0 };
    let gamma = gamma_eq27(&sys.coefficients(), sys.omega);
    let hb = Hb::new(&sys, 5, 32, 1);
    let mut errs = Vec::new();
    for a0 in [0.01, 0.02, 0.04] {
        let w = sys.omega + gamma * a0 * a0;
        let mut z0 = vec![0.0; hb.dim()];
        z0[1] = a0;
        let s = solve_fixed(&hb, &z0, w, 1e-13, 1e-8, 1e-12, 30).expect("Newton");
        let a = amp(&s.z, 1, 1, 0);
        let g = (w - sys.omega) / (a * a);
        errs.push(rel(g, gamma));
        assert!(s.residual < 1e-15, "residual {}", s.residual);
        println!("a0 {a0}: a {a:.6e}, Γ_HB {g:.8} vs eq. 27 {gamma:.8} (rel {:.2e}), |q2|/a {:.2e}", rel(g, gamma), amp(&s.z, 1, 2, 0) / a);
    }
    // second order in a: the error falls 4× per halving (measured: 1.07e−4, 4.29e−4, 1.72e−3,
    // orders 2.00, 2.00)
    for p in errs.windows(2) {
        let order = (p[1] / p[0]).log2();
        println!("order {order:.3}");
        assert!((order - 2.0).abs() < 0.2, "order {order} ({errs:?})");
    }
    assert!(errs[0] < 2e-4, "{errs:?}");
}

/// The 2:1 sample of these tests at scale s: ζ = 0.002 s, σ2 = ω2 − 2ω1 = 0.004 s, forced at
/// Ω = ω2 − 0.002 s (amplitudes ∝ s).
fn two_to_one(s: f64) -> (TwoToOneSample, f64) {
    let mut t = TwoToOneSample::sample(0.004 * s);
    t.zeta = [0.002 * s, 0.002 * s];
    (t, t.w2 - 0.002 * s)
}

/// The modulation equations of the sample at (λ, Ω) (Ω ≈ ω2).
fn modulation(t: &TwoToOneSample, lambda: f64, w: f64) -> TwoToOne {
    TwoToOne { pair: t.pair(), excited: Excited::N, lambda, sigma1: w - t.w2, xi: 1.0 }
}

/// The closed-form two-mode solution (p_m, q_m, p_n, q_n) of the modulation equations at
/// (λ, Ω), the larger a_m (two_to_one.rs: z_n = w z_m/z̄_m, e^{2iθ}(c + i k_n a_m²) = −i f_n).
fn two_mode_state(t: &TwoToOneSample, lambda: f64, w: f64) -> Vector4<f64> {
    let m = modulation(t, lambda, w);
    let sat = m.saturation().unwrap();
    let am = *sat.am_two_mode.last().expect("above the threshold");
    let p = t.pair();
    let (nu_m, nu_n) = (0.5 * (m.sigma1 + p.sigma2), m.sigma1);
    let [c1, c2] = t.damping();
    let (hm, hn) = (0.5 * c1, 0.5 * c2);
    let (km, kn) = (p.coeffs.lambda_m / (4.0 * p.omega_m), p.coeffs.lambda_n / (4.0 * p.omega_n));
    let f_n = lambda * p.force_n / (2.0 * p.omega_n);
    let i = C::new(0.0, 1.0);
    let wv = (i * nu_m + hm) / (i * km);
    let c = -(i * nu_n + hn) * wv;
    let e2 = -i * f_n / (c + i * kn * am * am);
    let zm = am * e2.sqrt();
    let zn = wv * e2;
    Vector4::new(zm.re, zm.im, zn.re, zn.im)
}

/// HB coefficients (ν = 2, harmonics of Ω/2, slots × 2) of a modulation state: q1 at Ω/2,
/// q2 at Ω, `q_k = Re(z_k e^{i k Ω t/2})`.
fn two_mode_guess(h: usize, u: &Vector4<f64>) -> Vec<f64> {
    let mut z = vec![0.0; 2 * (2 * h + 1)];
    z[2] = u[0]; // a1 of q1
    z[2 * 2] = -u[1]; // b1 of q1
    z[3 * 2 + 1] = u[2]; // a2 of q2
    z[4 * 2 + 1] = -u[3]; // b2 of q2
    z
}


/// HB at (λ, Ω) from a first guess; panics if Newton fails.
fn solve<M: HbModel>(hb: &Hb<M>, z0: &[f64], w: f64, lambda: f64) -> Vec<f64> {
    let s = solve_fixed(hb, z0, w, lambda, 1e-12, 1e-12, 30).unwrap_or_else(|| panic!("Newton at Ω {w}, λ {lambda:e}"));
    assert!(s.residual < 1e-14, "residual {}", s.residual);
    s.z
}

/// Monodromy multipliers of an orbit (n_u = 0) with `steps` per base period.
fn multipliers<M: HbModel>(hb: &Hb<M>, z: &[f64], w: f64, lambda: f64, steps: usize) -> Vec<C> {
    let orb = OrbitView { h: hb.basis.h, q: z, u: &[], big_omega: w, lambda, nu: hb.nu };
    eigenvalues(&monodromy(hb.model, &orb, &MonodromyOptions { steps, rho_inf: 0.8, ..Default::default() }).unwrap()).unwrap()
}

/// Multipliers by Hill's method with `hh` harmonics.
fn hill<M: HbModel>(hb: &Hb<M>, z: &[f64], w: f64, lambda: f64, hh: usize) -> Vec<C> {
    let orb = OrbitView { h: hb.basis.h, q: z, u: &[], big_omega: w, lambda, nu: hb.nu };
    multipliers_of(&hill_exponents(hb.model, &orb, hh, 8 * hh + 8).unwrap(), 2.0 * PI * hb.nu as f64 / w)
}

/// The real multipliers (|Im| below 1e−9 of the modulus) of a set.
fn real_ones(m: &[C]) -> Vec<f64> {
    m.iter().filter(|r| r.im.abs() <= 1e-9 * r.norm()).map(|r| r.re).collect()
}

#[test]
fn two_to_one_single_mode_below_the_threshold_is_the_linear_response_and_stable() {
    let (t, w) = two_to_one(1.0);
    let ls = modulation(&t, 1.0, w).saturation().unwrap().lambda_star;
    let lambda = 0.5 * ls;
    let hb = Hb::new(&t, 5, 32, 2);
    let z = solve(&hb, &vec![0.0; hb.dim()], w, lambda);
    // q1 = 0 identically; q2 = Re(X e^{iΩt}), X = −λ/(ω2² − Ω² + i c2 Ω), nothing else
    let c2 = t.damping()[1];
    let x = -lambda / C::new(t.w2 * t.w2 - w * w, c2 * w);
    let xmax = x.norm();
    for (slot, v) in z.iter().enumerate() {
        let expect = match slot {
            7 => x.re,  // a2 of q2
            9 => -x.im, // b2 of q2
            _ => 0.0,
        };
        assert!((v - expect).abs() < 1e-12 * xmax, "slot {slot}: {v:e} vs {expect:e}");
    }
    // stable: every multiplier inside the unit circle, over 2T (ν = 2) and T (ν = 1)
    let m2 = multipliers(&hb, &z, w, lambda, 512);
    let hb1 = Hb::new(&t, 2, 16, 1);
    let z1 = solve(&hb1, &vec![0.0; hb1.dim()], w, lambda);
    let m1 = multipliers(&hb1, &z1, w, lambda, 256);
    println!("λ = λ*/2: |q2| {xmax:.5e}; multipliers over 2T {m2:?}; over T {m1:?}");
    assert!(m2.iter().chain(&m1).all(|r| r.norm() < 0.999), "{m2:?} {m1:?}");
}

#[test]
fn two_to_one_two_mode_response_saturates_at_the_closed_form() {
    // ν = 2 (base Ω/2, the load at harmonic 2), above the threshold λ*: the two-mode response
    // from the closed-form modulation solution (Newton), at two scales s of damping and
    // detunings (amplitudes ∝ s).
    let mut errs = Vec::new();
    for s in [1.0, 2.0] {
        let (t, w) = two_to_one(s);
        let ls = modulation(&t, 1.0, w).saturation().unwrap().lambda_star;
        let hb = Hb::new(&t, 5, 32, 2);
        let hb1 = Hb::new(&t, 2, 16, 1);
        let mut q2s = Vec::new();
        for k in [1.5, 3.0, 6.0] {
            let lambda = k * ls;
            let m = modulation(&t, lambda, w);
            let sat = m.saturation().unwrap();
            let u = two_mode_state(&t, lambda, w);
            // the state is an equilibrium of the modulation equations (round-off of its terms)
            assert!(m.rhs(&u).amax() < 1e-14 * m.term_scale(&u));
            let am = *sat.am_two_mode.last().unwrap();
            let z = solve(&hb, &two_mode_guess(5, &u), w, lambda);
            let (a1, a2) = (amp(&z, 2, 1, 0), amp(&z, 2, 2, 1));
            // the single-mode response at this λ, for comparison: q2 grows with λ there
            let single = solve(&hb, &vec![0.0; hb.dim()], w, lambda);
            let a2_single = amp(&single, 2, 2, 1);
            let (e1, e2) = (rel(a1, am), rel(a2, sat.an_saturated));
            println!("s {s} λ/λ* {k}: |q1| {a1:.6e} vs a_m {am:.6e} ({e1:.2e}); |q2| {a2:.6e} vs a_n* {:.6e} ({e2:.2e}); single-mode |q2| {a2_single:.4e}; |q1(3Ω/2)|/|q1| {:.1e}", sat.an_saturated, amp(&z, 2, 3, 0) / a1);
            // the multiple-scales solution is the leading order: its relative error is O(ε),
            // ε ~ the largest amplitude a_m (measured: ≤ 0.04 a_m at both scales, and linear
            // in s: below)
            assert!(e1 < 0.1 * am && e2 < 0.1 * am, "s {s} λ/λ* {k}: {e1:e} {e2:e} (a_m {am:e})");
            errs.push((e1, e2));
            q2s.push((a2, a2_single));
            // q1 ≠ 0: the subharmonic at Ω/2
            assert!(a1 > 1.5 * a2);
            // the two-mode response is stable (multipliers over 2T inside the unit circle)
            let m2 = multipliers(&hb, &z, w, lambda, 512);
            assert!(m2.iter().all(|r| r.norm() < 1.0), "two-mode {m2:?}");
            // the single-mode response there is unstable: over T (ν = 1) a real multiplier
            // beyond −1 (period doubling: the subharmonic grows), over 2T (ν = 2) its square,
            // real beyond +1; the other multipliers inside the unit circle
            let z1 = solve(&hb1, &vec![0.0; hb1.dim()], w, lambda);
            let m1 = multipliers(&hb1, &z1, w, lambda, 256);
            let ms = multipliers(&hb, &single, w, lambda, 512);
            let (r1, rs) = (real_ones(&m1), real_ones(&ms));
            let out1: Vec<f64> = r1.iter().copied().filter(|r| *r < -1.0).collect();
            let out2: Vec<f64> = rs.iter().copied().filter(|r| *r > 1.0).collect();
            println!("    single mode: over T {m1:?}, over 2T {ms:?}");
            assert!(out1.len() == 1 && m1.iter().filter(|r| r.norm() >= 1.0).count() == 1, "over T: {m1:?}");
            assert!(out2.len() == 1 && ms.iter().filter(|r| r.norm() >= 1.0).count() == 1, "over 2T: {ms:?}");
            // Φ(2T) = Φ(T)²: the multipliers over 2T are the squares (to the monodromy's O(h²))
            let sq: Vec<C> = m1.iter().map(|r| r * r).collect();
            assert!(multiplier_distance(&sq, &ms) < 1e-4, "{sq:?} vs {ms:?}");
        }
        // saturation: λ ×4 moves |q2| by the O(ε) correction only (measured 1.1e−3 at s = 1,
        // 2.2e−3 at s = 2, i.e. 0.2 a_n*), where the single-mode response grows ×4
        let (first, last) = (q2s[0], q2s[2]);
        let an_sat = modulation(&t, ls, w).saturation().unwrap().an_saturated;
        println!("s {s}: |q2| from 1.5λ* to 6λ*: ×{:.5} (single mode ×{:.4})", last.0 / first.0, last.1 / first.1);
        assert!(rel(last.0, first.0) < 0.5 * an_sat && (last.1 / first.1 - 4.0).abs() < 1e-9);
    }
    // first order in ε: doubling the amplitudes doubles the relative errors (measured 1.98–2.00)
    for i in 0..3 {
        let (r1, r2) = (errs[3 + i].0 / errs[i].0, errs[3 + i].1 / errs[i].1);
        println!("error ratio s = 2 / s = 1 at λ/λ* {}: q1 {r1:.3}, q2 {r2:.3}", [1.5, 3.0, 6.0][i]);
        assert!((r1 - 2.0).abs() < 0.15 && (r2 - 2.0).abs() < 0.15, "{r1} {r2}");
    }
}

#[test]
fn two_to_one_hill_equals_the_monodromy() {
    // At 3λ*, ν = 2 (base period 2T): the single-mode orbit (unstable: a real multiplier
    // beyond +1) and the two-mode orbit (stable). Hill (hh = 12, converged: hh = 8 agrees to
    // ~1e−14) against the monodromy at 128 … 1024 steps per 2T, which converges to it at second
    // order. (With ν = 1 see `hill_nu1_selects_each_negative_real_multiplier_once`.)
    let (t, w) = two_to_one(1.0);
    let ls = modulation(&t, 1.0, w).saturation().unwrap().lambda_star;
    let lambda = 3.0 * ls;
    let hb = Hb::new(&t, 5, 32, 2);
    let single = solve(&hb, &vec![0.0; hb.dim()], w, lambda);
    let two = solve(&hb, &two_mode_guess(5, &two_mode_state(&t, lambda, w)), w, lambda);
    for (name, z) in [("single-mode", &single), ("two-mode", &two)] {
        let steps = [128, 256, 512, 1024];
        let mono: Vec<Vec<C>> = steps.iter().map(|&n| multipliers(&hb, z, w, lambda, n)).collect();
        let hl: Vec<Vec<C>> = [4, 8, 12].iter().map(|&hh| hill(&hb, z, w, lambda, hh)).collect();
        let d: Vec<f64> = mono.iter().map(|m| multiplier_distance(m, &hl[2])).collect();
        println!("{name}: Hill 4/8 vs 12: {:.1e} {:.1e}; monodromy 128…1024 vs Hill 12: {:?}", multiplier_distance(&hl[0], &hl[2]), multiplier_distance(&hl[1], &hl[2]), d.iter().map(|e| format!("{e:.1e}")).collect::<Vec<_>>());
        println!("    Hill {:?}", hl[2]);
        assert!(multiplier_distance(&hl[1], &hl[2]) < 1e-10);
        // second order (measured 1.0e−2 → 1.6e−4 single-mode, ratios 3.9–4.0; two-mode
        // 1.9e−3 → 6.8e−5, ratios 2.1, 3.5, 3.8: approaching 4)
        let last = d[2] / d[3];
        assert!((3.0..5.0).contains(&last) && d[3] < 3e-4, "{d:?}");
        let beyond: Vec<&C> = hl[2].iter().filter(|r| r.norm() > 1.0).collect();
        if name == "single-mode" {
            assert!(beyond.len() == 1 && beyond[0].re > 1.0 && beyond[0].im.abs() < 1e-12, "{:?}", hl[2]);
        } else {
            assert!(beyond.is_empty(), "{:?}", hl[2]);
        }
    }
}

#[test]
fn hill_nu1_selects_each_negative_real_multiplier_once() {
    // The single-mode orbit with ν = 1 (period T) has two real negative multipliers (the q1
    // sector: −0.992, −0.995 at λ*/2; −0.973, −1.015 at 3λ*). Their Floquet exponents lie on
    // the edge of the strip, Im μ = ±Ω/2, where the two copies μ and μ − iΩ of each one are
    // equally centred (|k̄| = ½); `hill_exponents` then takes, for some hh, both copies of one
    // exponent and drops the other: at 3λ*, hh = 2 gives {−0.973, −0.973} (the unstable
    // −1.015 is missed), hh = 6, 7, 8 give {−1.015, −1.015}; at λ*/2, hh = 2, 10, 11, 12.
    let (t, w) = two_to_one(1.0);
    let ls = modulation(&t, 1.0, w).saturation().unwrap().lambda_star;
    let hb1 = Hb::new(&t, 2, 16, 1);
    let mut bad = Vec::new();
    for k in [0.5, 3.0] {
        let lambda = k * ls;
        let z = solve(&hb1, &vec![0.0; hb1.dim()], w, lambda);
        let mono = multipliers(&hb1, &z, w, lambda, 1024);
        for hh in 2..=12 {
            let h = hill(&hb1, &z, w, lambda, hh);
            // the monodromy at 1024 steps is within 2.1e−5 of the correct set
            if multiplier_distance(&h, &mono) > 1e-4 {
                bad.push((k, hh, real_ones(&h)));
            }
        }
    }
    assert!(bad.is_empty(), "(λ/λ*, hh, real multipliers) with a wrong set: {bad:?}");
}

fn lambda_options(big_omega: f64, range: [f64; 2], detect_pd: bool) -> BranchOptions {
    BranchOptions {
        free: Free::Lambda { big_omega },
        range,
        from_max: false,
        h_max: 0.05,
        max_steps: 500,
        stability: StabilityMethod::Monodromy(MonodromyOptions { steps: 256, rho_inf: 0.8, ..Default::default() }),
        detect_pd,
        max_amplitude: 1.0,
        tol: 1e-10,
        stop_at_pd: false,
    }
}

#[test]
fn two_to_one_pd_test_of_the_nu1_branch_is_the_nu2_threshold() {
    let (t, w) = two_to_one(1.0);
    let ls = modulation(&t, 1.0, w).saturation().unwrap().lambda_star;
    let range = [0.25 * ls, 4.0 * ls];
    // ν = 1, H = 3 (harmonics of Ω): the odd-harmonic block has the harmonics 1, 3, 5, 7 of
    // Ω/2, as the ν = 2, H = 7 basis (on twice the samples) has
    let hb1 = Hb::new(&t, 3, 16, 1);
    let b1 = continue_branch(&hb1, &lambda_options(w, range, true), Start::Rest, &mut |_| true).expect("ν = 1 branch");
    let pd = specials(&b1, SpecialKind::PD);
    assert_eq!(pd.len(), 1, "{:?}", b1.special);
    let lambda_pd = b1.points[pd[0]].lambda;
    // the PD test along the branch: one sign change, at the PD point
    let tests: Vec<(f64, f64)> = b1
        .points
        .iter()
        .map(|p| {
            let e = hb1.eval(&p.z, w, p.lambda, Want { jac: true, ..Default::default() }).unwrap();
            (p.lambda, pd_test(&hb1, &e, w))
        })
        .collect();
    let changes: Vec<usize> = (1..tests.len()).filter(|&i| tests[i].1.signum() != tests[i - 1].1.signum() && tests[i].1 != 0.0).collect();
    println!("ν = 1: {} points, PD at λ {lambda_pd:.10e} (λ* closed form {ls:.10e}, rel {:.2e}); test sign changes at {:?}", b1.points.len(), rel(lambda_pd, ls), changes.iter().map(|&i| (tests[i - 1].0, tests[i].0)).collect::<Vec<_>>());
    assert!(changes.len() == 1 || (changes.len() == 2 && tests[changes[0]].1.abs() < 1e-6), "{tests:?}");
    assert!(tests[changes[0] - 1].0 <= lambda_pd && lambda_pd <= tests[*changes.last().unwrap()].0);
    // …where the monodromy has a real multiplier through −1: inside the unit circle below,
    // a real one beyond −1 above, and −1 at the PD point (to the 1024-step monodromy's
    // accuracy, ~2e−5)
    for p in &b1.points {
        if p.multipliers.is_empty() || (p.lambda - lambda_pd).abs() < 0.02 * ls {
            continue;
        }
        let beyond: Vec<&C> = p.multipliers.iter().filter(|r| r.norm() > 1.0).collect();
        if p.lambda < lambda_pd {
            assert!(beyond.is_empty() && p.stable == Some(true), "λ {}: {:?}", p.lambda, p.multipliers);
        } else {
            assert!(beyond.len() == 1 && beyond[0].re < -1.0 && beyond[0].im.abs() < 1e-12 && p.stable == Some(false), "λ {}: {:?}", p.lambda, p.multipliers);
        }
    }
    let at = multipliers(&hb1, &b1.points[pd[0]].z, w, lambda_pd, 1024);
    let nearest = at.iter().map(|r| (r + 1.0).norm()).fold(f64::INFINITY, f64::min);
    println!("    multipliers at the PD point {at:?}: |ρ + 1| {nearest:.1e}");
    assert!(nearest < 1e-4, "{at:?}");
    // ν = 2, H = 7: the single-mode branch in λ has its branch point (the two-mode branch)
    // at the same λ: the q1 block of its Jacobian at odd harmonics of Ω/2 is the ν = 1 odd
    // block, so the two differ by the refinements only
    let hb2 = Hb::new(&t, 7, 32, 2);
    let b2 = continue_branch(&hb2, &lambda_options(w, range, false), Start::Rest, &mut |_| true).expect("ν = 2 branch");
    let bp = specials(&b2, SpecialKind::BP);
    assert_eq!(bp.len(), 1, "{:?}", b2.special);
    let lambda_bp = b2.points[bp[0]].lambda;
    println!("ν = 2: BP at λ {lambda_bp:.10e}: rel to PD {:.1e}", rel(lambda_bp, lambda_pd));
    assert!(rel(lambda_bp, lambda_pd) < 1e-8);
    // its verdicts: stable below, unstable above, with a real multiplier beyond +1 over 2T
    for p in &b2.points {
        if (p.lambda - lambda_bp).abs() < 0.02 * ls {
            continue;
        }
        let beyond: Vec<&C> = p.multipliers.iter().filter(|r| r.norm() > 1.0).collect();
        if p.lambda < lambda_bp {
            assert!(beyond.is_empty() && p.stable == Some(true), "ν = 2, λ {}: {:?}", p.lambda, p.multipliers);
        } else {
            assert!(beyond.len() == 1 && beyond[0].re > 1.0 && beyond[0].im.abs() < 1e-12 && p.stable == Some(false), "ν = 2, λ {}: {:?}", p.lambda, p.multipliers);
        }
    }
    // the closed form's λ* is the leading order (relative O(ε), like the amplitudes:
    // measured 8.1e−4 = 0.15 a_n*)
    assert!(rel(lambda_pd, ls) < 0.5 * modulation(&t, ls, w).saturation().unwrap().an_saturated);
    // the two-mode branch starts there: |q1|² grows linearly from λ_BP (supercritical)
    let a1sq: Vec<(f64, f64)> = [1.05, 1.1, 1.2]
        .iter()
        .map(|&k| {
            let lambda = k * lambda_bp;
            let z = solve(&hb2, &two_mode_guess(7, &two_mode_state(&t, lambda, w)), w, lambda);
            (lambda, amp(&z, 2, 1, 0).powi(2))
        })
        .collect();
    // the line through the first two points meets |q1|² = 0 at λ0
    let slope = (a1sq[1].1 - a1sq[0].1) / (a1sq[1].0 - a1sq[0].0);
    let lambda0 = a1sq[0].0 - a1sq[0].1 / slope;
    let curv = (a1sq[2].1 - a1sq[0].1) / (a1sq[2].0 - a1sq[0].0) / slope - 1.0;
    println!("    |q1|² at 1.05, 1.1, 1.2 λ_BP: {:?}; zero of the line at λ {lambda0:.8e} (rel to BP {:.1e}), slope change {curv:.1e}", a1sq.iter().map(|p| p.1).collect::<Vec<_>>(), rel(lambda0, lambda_bp));
    // measured: 7.5e−10 and −1.6e−8 (|q1|² is linear in λ over 20 % above the threshold)
    assert!(rel(lambda0, lambda_bp) < 1e-6 && curv.abs() < 1e-3);
}

#[test]
fn two_to_one_two_mode_point_equals_rk4() {
    // Exact equations by RK4 (TwoToOneSample::forced_response) at 3λ* from a tiny seed of
    // mode 1 over 8000 periods of Ω (the modulation transients decay as e^{−ζω t}, e^{−50}
    // here): the amplitudes over the last 400 periods against the HB (ν = 2, H = 5).
    let (t, w) = two_to_one(1.0);
    let ls = modulation(&t, 1.0, w).saturation().unwrap().lambda_star;
    let lambda = 3.0 * ls;
    let hb = Hb::new(&t, 5, 32, 2);
    let z = solve(&hb, &two_mode_guess(5, &two_mode_state(&t, lambda, w)), w, lambda);
    let (h1, h2) = (amp(&z, 2, 1, 0), amp(&z, 2, 2, 1));
    let t0 = std::time::Instant::now();
    let runs: Vec<(f64, f64)> = [64, 128].iter().map(|&spp| t.forced_response(lambda, w, [1e-4, 0.0], [0.0, 0.0], 8000, spp, 400)).collect();
    let (a1, a2) = runs[1];
    // RK4 error at T/128: 1/15 of the T/64 − T/128 difference
    let (e1, e2) = ((runs[0].0 - a1).abs() / 15.0, (runs[0].1 - a2).abs() / 15.0);
    // with the h⁴ term extrapolated away
    let (r1, r2) = (a1 + (a1 - runs[0].0) / 15.0, a2 + (a2 - runs[0].1) / 15.0);
    println!(
        "RK4 ({:.0} ms): |q1| {a1:.8e} (HB {h1:.8e}, rel {:.1e}; RK4 error ≈ {:.1e}; Richardson rel {:.1e}), |q2| {a2:.8e} (HB {h2:.8e}, rel {:.1e}; RK4 error ≈ {:.1e}; Richardson rel {:.1e})",
        t0.elapsed().as_secs_f64() * 1e3,
        rel(h1, a1),
        e1 / a1,
        rel(h1, r1),
        rel(h2, a2),
        e2 / a2,
        rel(h2, r2)
    );
    // HB and RK4 agree to RK4's error (measured 2.1e−6 and 6.8e−7 at T/128), and better
    // once its h⁴ term is extrapolated away
    assert!(rel(h1, a1) < 2.0 * e1 / a1 && rel(h2, a2) < 2.0 * e2 / a2);
    assert!(rel(h1, r1) < 0.3 * e1 / a1 && rel(h2, r2) < 0.3 * e2 / a2);
}
