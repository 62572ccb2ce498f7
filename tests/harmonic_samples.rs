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
                let phi = monodromy(&DUF, &orb, &MonodromyOptions { steps: n, rho_inf: 0.8 }).unwrap();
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
