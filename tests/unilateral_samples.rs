//! Harmonic balance of one-sided (clipped) springs on samples with known answers
//! (src/samples.rs), against closed forms and the event-located time-domain reference
//! (src/harmonic/piecewise_rk.rs, src/harmonic/shooting.rs):
//! - the preloaded contact oscillator: its free period in closed form against the
//!   event-located RK4 (fourth order restored) and against the HB backbone (H, N convergence);
//!   the lift-off onset (grazing) by the secant on the lift-off margin against its closed form;
//!   the forced response with lift-off against shooting, with the convergence report;
//! - the exact piecewise Jacobian of the clipped force against central differences;
//! - NLvib's 2-DOF unilateral-spring example (H = 21, N = 2¹⁰): the FRC with its folds and
//!   bifurcations, HB against shooting at several Ω, the convergence report in H and N, the
//!   identity saltation, and the monodromy of stability.rs against the shooting monodromy;
//!   its condensed form (DOF 2 as the linear subsystem) against the full one;
//! - the FFT transforms against the dense ones on a clipped force at H = 21, N = 1024.
#![cfg(not(target_arch = "wasm32"))]

use nalgebra::{Complex, DMatrix};
use roller_battery::harmonic::basis::Transform;
use roller_battery::harmonic::branch::{continue_branch, BranchOptions, SpecialKind, StabilityMethod, Start};
use roller_battery::harmonic::convergence::{convergence_report, harmonic_amplitude};
use roller_battery::harmonic::model::HbModel;
use roller_battery::harmonic::options::{HbOptionError, HbOptions};
use roller_battery::harmonic::piecewise_rk::{integrate, Piecewise};
use roller_battery::harmonic::problem::{solve_fixed, Free};
use roller_battery::harmonic::residual::{Hb, Want};
use roller_battery::harmonic::shooting::{grid_harmonic, shoot};
use roller_battery::harmonic::stability::{eigenvalues, level_multipliers, monodromy_with_breaks, MonodromyOptions, OrbitView, Verdict};
use roller_battery::harmonic::unilateral::{contact_extremes, floquet_located, lift_off_margin, locate_lift_off, switching_instants};
use roller_battery::continuation::problem::ArcStop;
use roller_battery::samples::{Driven, PreloadedContact, UnilateralTwoDof};
use std::f64::consts::PI;

/// The preloaded contact of these tests: contact 50× stiffer than the structure, lift-off at
/// x_s = −0.02.
const PC: PreloadedContact = PreloadedContact { k1: 1.0, kc: 50.0, n0: 1.0, c: 0.0 };

#[test]
fn options_validate_samples_separately_from_harmonics() {
    assert_eq!(HbOptions::harmonics(7).resolve(), Ok((7, 32)));
    assert_eq!(HbOptions::with_samples(21, 1024).resolve(), Ok((21, 1024)));
    assert_eq!(HbOptions::with_samples(21, 43).resolve(), Ok((21, 43)));
    assert_eq!(HbOptions::with_samples(21, 42).resolve(), Err(HbOptionError::TooFewSamples { got: 42, min: 43 }));
    assert_eq!(HbOptions::with_samples(0, 8).resolve(), Err(HbOptionError::Harmonics { got: 0 }));
    assert!(matches!(HbOptions::with_samples(3, 1 << 20).resolve(), Err(HbOptionError::TooManySamples { .. })));
    let e = HbOptions::with_samples(5, 4).resolve().unwrap_err().to_string();
    assert!(e.contains("samples") && e.contains("11"), "{e}");
    let hb = HbOptions::with_samples(21, 1024).build(&PC, 1).unwrap();
    assert_eq!((hb.basis.h, hb.basis.n, hb.basis.transform()), (21, 1024, Transform::Fft));
    // the default discretization keeps the dense transforms (existing results bit for bit)
    let hb = HbOptions::harmonics(7).build(&PC, 1).unwrap();
    assert_eq!(hb.basis.transform(), Transform::Plain);
}

#[test]
fn free_period_closed_form_against_event_located_integration() {
    for pc in [PC, PreloadedContact { k1: 0.0, ..PC }] {
        for a in [0.01, 0.05, 0.3, 1.0] {
            let t = pc.free_period(a);
            let sys = Driven { sample: &pc, lambda: 0.0, big_omega: 1.0 };
            // one closed-form period from the largest displacement returns to (A, 0)
            let err = |steps: usize| {
                let tr = integrate(&sys, 0.0, &[a, 0.0], t / steps as f64, steps, false);
                let wc = (pc.k1 + pc.kc).sqrt();
                ((tr.x[0] - a).abs() / a).max(tr.x[1].abs() / (wc * a))
            };
            let (e1, e2) = (err(2000), err(4000));
            println!("k1 {} A {a}: T {t:.10}, return error {e1:.2e} (2000 steps), {e2:.2e} (4000), ratio {:.1}", pc.k1, e1 / e2);
            assert!(e2 < 1e-9, "A {a}: {e2:e}");
            if e2 > 1e-13 {
                // fourth order with the switches located
                assert!(e1 / e2 > 10.0, "A {a}: order lost ({e1:e} → {e2:e})");
            }
            // a wrong period does not return: 1e-4 T off leaves an O(1e-4·ω T) error
            let sys_t = integrate(&sys, 0.0, &[a, 0.0], t * (1.0 + 1e-4) / 4000.0, 4000, false);
            assert!((sys_t.x[1]).abs() > 100.0 * e2 * a, "the return check is not sensitive");
        }
    }
    // no lift-off below |x_s|: the contact oscillator's period
    assert!((PC.free_period(0.01) - 2.0 * PI / 51f64.sqrt()).abs() < 1e-15);
}

/// The HB backbone of the conservative oscillator: even solutions (cosine slots only) with Ω
/// free and a₁ fixed, Newton on `(R_cos, a₁ − A₁) = 0`; returns (Ω, coefficients).
fn backbone_point<M: HbModel>(hb: &Hb<M>, a1: f64, z0: &[f64], w0: f64) -> Option<(f64, Vec<f64>)> {
    let h = hb.basis.h;
    let cos_slots: Vec<usize> = std::iter::once(0).chain((1..=h).map(|k| 2 * k - 1)).collect();
    let m = cos_slots.len();
    let mut z = z0.to_vec();
    z.resize(hb.dim(), 0.0);
    let mut w = w0;
    for _ in 0..60 {
        z[1] = a1;
        let e = hb.eval(&z, w, 0.0, Want { jac: true, d_omega: true, ..Default::default() }).ok()?;
        let (j, dw) = (e.jac?, e.d_omega?);
        // unknowns: the cosine slots except a₁, and Ω
        let unk: Vec<usize> = cos_slots.iter().copied().filter(|&s| s != 1).collect();
        let mut a = DMatrix::zeros(m, m);
        let mut r = nalgebra::DVector::zeros(m);
        for (ri, &rs) in cos_slots.iter().enumerate() {
            r[ri] = e.r[rs];
            for (ci, &cs) in unk.iter().enumerate() {
                a[(ri, ci)] = j[(rs, cs)];
            }
            a[(ri, m - 1)] = dw[rs];
        }
        let d = a.lu().solve(&r)?;
        for (ci, &cs) in unk.iter().enumerate() {
            z[cs] -= d[ci];
        }
        w -= d[m - 1];
        if d.amax() < 1e-13 * (1.0 + a1.abs()) {
            return Some((w, z));
        }
    }
    None
}

#[test]
fn hb_backbone_against_the_closed_form_period() {
    // from the linear contact oscillation up to a strong lift-off (A = 0.1 = 5 |x_s|)
    let targets = [0.05, 0.1];
    for &(h, n) in &[(10usize, 256usize), (20, 512), (40, 1024), (40, 2048)] {
        let hb = Hb::new(&PC, h, n, 1);
        let (mut z, mut w) = (vec![0.0, 0.01], 51f64.sqrt());
        let mut a1: f64 = 0.01;
        let mut out = Vec::new();
        for &target in &targets {
            while a1 < target {
                a1 = (a1 * 1.15).min(target);
                let (ww, zz) = backbone_point(&hb, a1, &z, w).unwrap_or_else(|| panic!("backbone at a1 {a1}, H {h}"));
                w = ww;
                z = zz;
            }
            // largest displacement x(0) = Σ cosine coefficients (even solution)
            let xmax: f64 = z[0] + (1..=h).map(|k| z[2 * k - 1]).sum::<f64>();
            let wc = 2.0 * PI / PC.free_period(xmax);
            out.push((target, xmax, w, (w - wc).abs() / wc));
        }
        for (a1, xmax, w, e) in &out {
            println!("H {h:2} N {n:4}: a1 {a1}: x_max {xmax:.6}, Ω_HB {w:.8}, closed form error {e:.2e}");
        }
        // measured: 1.5e-5–5e-5 at H 10, ≤ 1.6e-6 at H 40 (N 1024 and 2048)
        let cap = if h >= 40 { 1e-5 } else { 2e-4 };
        assert!(out.iter().all(|o| o.3 < cap), "{out:?}");
    }
}

#[test]
fn clipped_jacobian_is_exact_away_from_the_kinks() {
    let s2 = UnilateralTwoDof::nlvib();
    let hb = Hb::new(&s2, 7, 64, 1);
    // an orbit that crosses the gap twice per period: q1 = 1.2 cos τ + harmonics
    let mut z: Vec<f64> = (0..hb.dim()).map(|i| 0.01 * ((i as f64 * 1.3).sin())).collect();
    z[2] = 1.2;
    let (w, l) = (0.63, 1.0);
    let e = hb.eval(&z, w, l, Want { jac: true, d_omega: true, d_lambda: true }).unwrap();
    let j = e.jac.unwrap();
    let [q, _, _] = hb.q_samples(&z, w / 1.0);
    let dist = (0..hb.basis.n).map(|s| (q[2 * s] - s2.gap).abs()).fold(f64::INFINITY, f64::min);
    let opens = (0..hb.basis.n).filter(|&s| q[2 * s] > s2.gap).count();
    assert!(opens > 4 && opens < 60, "the orbit should be in contact over part of the period ({opens})");
    let eps = 1e-7;
    // every perturbation of size eps moves q1 at a sample by at most ~eps Σ|basis| ≤ 15 eps
    assert!(dist > 30.0 * eps, "a sample sits on a kink ({dist:e})");
    let mut worst: f64 = 0.0;
    for c in 0..hb.dim() {
        let mut zp = z.clone();
        let mut zm = z.clone();
        zp[c] += eps;
        zm[c] -= eps;
        let rp = hb.eval(&zp, w, l, Want::default()).unwrap().r;
        let rm = hb.eval(&zm, w, l, Want::default()).unwrap().r;
        let fd = (rp - rm) / (2.0 * eps);
        worst = worst.max((&fd - j.column(c)).amax() / j.amax());
    }
    println!("clipped Jacobian against central differences: max rel error {worst:.2e} (nearest sample {dist:.2e} from the kink)");
    assert!(worst < 1e-7, "{worst:e}");
    // Ω and λ derivatives
    let rd = |ww: f64, ll: f64| hb.eval(&z, ww, ll, Want::default()).unwrap().r;
    let fdw = (rd(w + 1e-6, l) - rd(w - 1e-6, l)) / 2e-6;
    let fdl = (rd(w, l + 1e-6) - rd(w, l - 1e-6)) / 2e-6;
    assert!((&fdw - e.d_omega.unwrap()).amax() < 1e-7 * fdw.amax().max(1.0));
    assert!((&fdl - e.d_lambda.unwrap()).amax() < 1e-7 * fdl.amax().max(1.0));
    // the slope per sample is 0 or k_n (and the value continuous at the kink)
    assert_eq!(s2.force(1.0 + 1e-9).1, 100.0);
    assert_eq!(s2.force(1.0 - 1e-9).1, 0.0);
    assert!(s2.force(1.0 + 1e-12).0 < 1e-9 && s2.force(1.0 - 1e-12).0 == 0.0);
}

#[test]
fn fft_and_dense_transforms_agree_on_a_clipped_force() {
    let s2 = UnilateralTwoDof::nlvib();
    let (w, l) = (0.63, 1.0);
    let plain = Hb::with_transform(&s2, 21, 1024, 1, Transform::Plain);
    let fft = Hb::with_transform(&s2, 21, 1024, 1, Transform::Fft);
    let mut z: Vec<f64> = (0..plain.dim()).map(|i| 0.02 * ((i as f64 * 0.9).cos()) / (1.0 + (i / 2) as f64)).collect();
    z[2] = 1.3;
    let want = Want { jac: true, d_omega: true, d_lambda: true };
    let (a, b) = (plain.eval(&z, w, l, want).unwrap(), fft.eval(&z, w, l, want).unwrap());
    let d = |x: &nalgebra::DVector<f64>, y: &nalgebra::DVector<f64>| (x - y).amax() / x.amax();
    let dj = (a.jac.as_ref().unwrap() - b.jac.as_ref().unwrap()).amax() / a.jac.as_ref().unwrap().amax();
    println!("FFT vs dense at H 21, N 1024: R {:.1e}, J {dj:.1e}, dR/dΩ {:.1e}, dR/dλ {:.1e}", d(&a.r, &b.r), d(a.d_omega.as_ref().unwrap(), b.d_omega.as_ref().unwrap()), d(a.d_lambda.as_ref().unwrap(), b.d_lambda.as_ref().unwrap()));
    assert!(d(&a.r, &b.r) < 1e-12 && dj < 1e-12);
    assert!(d(a.d_omega.as_ref().unwrap(), b.d_omega.as_ref().unwrap()) < 1e-12);
    assert!(d(a.d_lambda.as_ref().unwrap(), b.d_lambda.as_ref().unwrap()) < 1e-12);
}

/// The grazing frequency of the forced preloaded contact in closed form: at grazing the contact
/// never opens, the response is the linear one `X = λ/|ω_c² − Ω² + icΩ|` and `N₀ = k_c X`.
fn grazing_closed_form(pc: &PreloadedContact, lambda: f64, lo: f64, hi: f64) -> f64 {
    let wc2 = pc.k1 + pc.kc;
    let g = |w: f64| pc.n0 - pc.kc * lambda / ((wc2 - w * w).powi(2) + (pc.c * w).powi(2)).sqrt();
    let (mut a, mut b) = (lo, hi);
    assert!((g(a) > 0.0) != (g(b) > 0.0));
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if (g(m) > 0.0) == (g(a) > 0.0) {
            a = m;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

#[test]
fn lift_off_onset_located_by_secant_between_two_solved_points() {
    let pc = PreloadedContact { c: 0.2, ..PC };
    let lambda = 0.2;
    // above resonance (ω_c = 7.14): permanent contact at Ω = 9, lift-off below Ω ≈ 7.81, where
    // the softening branch (the flight is 51× softer) bends toward lower Ω, the way the
    // continuation goes (below resonance the lift-off branch folds back at once)
    let exact = grazing_closed_form(&pc, lambda, 7.2, 9.0);
    let hb = Hb::new(&pc, 15, 256, 1);
    let solve = |w: f64, z0: &[f64]| solve_fixed(&hb, z0, w, lambda, 1e-12, 1e-3, 40).unwrap_or_else(|| panic!("Newton at Ω {w}")).z;
    let mut z0 = vec![0.0; hb.dim()];
    let mut pts = Vec::new();
    for w in [9.0, 8.5, 8.1, 7.9, 7.75] {
        z0 = solve(w, &z0);
        pts.push((w, z0.clone(), lift_off_margin(&hb, &z0, w, lambda).unwrap().0));
    }
    println!("margins: {:?}", pts.iter().map(|p| (p.0, p.2)).collect::<Vec<_>>());
    let i = pts.windows(2).position(|p| (p[0].2 > 0.0) != (p[1].2 > 0.0)).expect("a sign change of the margin");
    let (a, b) = (&pts[i], &pts[i + 1]);
    let lo = locate_lift_off(&hb, (a.0, &a.1), (b.0, &b.1), lambda, 1e-10, 60).expect("located");
    println!("lift-off onset: Ω {:.12} (closed form {exact:.12}, error {:.1e}) in {} secant steps, margin {:.1e}", lo.big_omega, (lo.big_omega - exact).abs(), lo.iterations, lo.margin);
    assert!((lo.big_omega - exact).abs() < 1e-8, "{} vs {exact}", lo.big_omega);
    assert!(lo.margin.abs() < 1e-6 * pc.n0);
}

fn nlvib_options(h_max: f64, stability: StabilityMethod) -> BranchOptions {
    BranchOptions {
        free: Free::Omega { lambda: 1.0 },
        range: [0.5, 0.8],
        from_max: true,
        h_max,
        max_steps: 3000,
        stability,
        detect_pd: true,
        max_amplitude: 100.0,
        tol: 1e-10,
        stop_at_pd: false,
    }
}

/// (x, ẋ)(0) of HB coefficients (slots × n_q) at ω.
fn hb_state(z: &[f64], nq: usize, h: usize, w: f64) -> Vec<f64> {
    let mut x = vec![0.0; 2 * nq];
    for i in 0..nq {
        x[i] = z[i] + (1..=h).map(|k| z[(2 * k - 1) * nq + i]).sum::<f64>();
        x[nq + i] = w * (1..=h).map(|k| k as f64 * z[2 * k * nq + i]).sum::<f64>();
    }
    x
}

#[test]
fn nlvib_unilateral_frc_against_shooting() {
    let s2 = UnilateralTwoDof::nlvib();
    let hb = HbOptions::with_samples(21, 1024).build(&s2, 1).unwrap();
    let t0 = std::time::Instant::now();
    let b = continue_branch(&hb, &nlvib_options(0.05, StabilityMethod::Off), Start::Rest, &mut |_| true).expect("branch");
    println!("NLvib 03 FRC (H 21, N 1024): {} points, {} steps, stop {:?}, {:.2} s", b.points.len(), b.steps, b.stop, t0.elapsed().as_secs_f64());
    let a2 = |z: &[f64]| harmonic_amplitude(z, 2, 1, 1);
    let peak = b.points.iter().max_by(|x, y| a2(&x.z).total_cmp(&a2(&y.z))).unwrap();
    println!("peak: Ω {:.5} a {:.5}", peak.big_omega, a2(&peak.z));
    for s in &b.special {
        let p = &b.points[s.index];
        println!("{:?} at Ω {:.6}, a {:.6}", s.kind, p.big_omega, a2(&p.z));
    }
    let lp: Vec<_> = b.special.iter().filter(|s| s.kind == SpecialKind::LP).collect();
    assert!(lp.len() >= 2, "the FRC bends over: two folds ({:?})", b.special);
    // HB against shooting at points spread over the branch (every ~10th, with contact)
    let mut worst: f64 = 0.0;
    let mut checked = 0;
    for p in b.points.iter().step_by((b.points.len() / 12).max(1)) {
        let w = p.big_omega;
        let x0 = hb_state(&p.z, 2, 21, w);
        let sys = Driven { sample: &s2, lambda: 1.0, big_omega: w };
        let Some(shot) = shoot(&sys, &x0, 2.0 * PI / w, 4096, 1e-11, 30) else {
            panic!("shooting at Ω {w} did not converge");
        };
        let (ac, bc) = grid_harmonic(&shot.traj, 1, 1);
        let a_sh = ac.hypot(bc);
        let e = (a2(&p.z) - a_sh).abs() / a_sh;
        let q1max = shot.traj.grid.iter().map(|x| x[0]).fold(f64::NEG_INFINITY, f64::max);
        println!("Ω {w:.5}: a HB {:.6}, shooting {a_sh:.6}, rel {e:.1e}, max q1 {q1max:.4}, switches {}, |x0 HB − x0 shoot| {:.1e}", a2(&p.z), shot.traj.switch_times.len(), x0.iter().zip(&shot.x0).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max));
        worst = worst.max(e);
        checked += 1;
    }
    println!("HB vs shooting: worst amplitude error {worst:.2e} over {checked} points");
    assert!(worst < 5e-3, "{worst:e}");
}

/// Largest modulus of a set of multipliers.
fn max_abs(m: &[Complex<f64>]) -> f64 {
    m.iter().map(|r| r.norm()).fold(0.0, f64::max)
}

#[test]
fn nlvib_stability_convergence_and_saltation() {
    let s2 = UnilateralTwoDof::nlvib();
    let hb = HbOptions::with_samples(21, 1024).build(&s2, 1).unwrap();
    let b = continue_branch(&hb, &nlvib_options(0.05, StabilityMethod::Monodromy(MonodromyOptions::default())), Start::Rest, &mut |_| true).expect("branch");
    let a2 = |z: &[f64]| harmonic_amplitude(z, 2, 1, 1);
    let (mut disagree, mut compared, mut disagree_located, mut compared_located) = (0, 0, 0, 0);
    let (mut worst_plain, mut worst_located) = (0.0f64, 0.0f64);
    for p in b.points.iter().step_by((b.points.len() / 16).max(1)) {
        let w = p.big_omega;
        let sys = Driven { sample: &s2, lambda: 1.0, big_omega: w };
        let shot = shoot(&sys, &hb_state(&p.z, 2, 21, w), 2.0 * PI / w, 4096, 1e-11, 30).expect("shooting");
        let rho_sh = max_abs(&eigenvalues(&shot.monodromy).unwrap());
        let rho_hb = max_abs(&p.multipliers);
        let err = p.multiplier_error.unwrap_or(f64::NAN);
        let contact = !shot.traj.switch_times.is_empty();
        // the monodromy of stability.rs at one level, finer and finer (no switch location)
        let orb = OrbitView { h: 21, q: &p.z, u: &[], big_omega: w, lambda: 1.0, nu: 1 };
        let breaks = switching_instants(&s2, &orb, 4096);
        let lv: Vec<f64> = [128, 512, 2048].iter().map(|&n| max_abs(&level_multipliers(&s2, &orb, &MonodromyOptions::default(), n).unwrap())).collect();
        let lb: Vec<f64> = [128, 512, 2048].iter().map(|&n| max_abs(&eigenvalues(&monodromy_with_breaks(&s2, &orb, &MonodromyOptions { steps: n, ..Default::default() }, &breaks).unwrap()).unwrap())).collect();
        let fl = floquet_located(&s2, &orb, &MonodromyOptions::default(), &mut || true).unwrap();
        println!(
            "Ω {w:.5} a {:.4} switches {}: max|ρ| shooting {rho_sh:.6} | floquet {rho_hb:.6} ± {err:.1e} ({:?}, {} steps), one level 128/512/2048: {:.5} {:.5} {:.5} | located: floquet {:.6} ± {:.1e} ({:?}, {} steps), one level {:.5} {:.5} {:.5}",
            a2(&p.z), breaks.len(), p.verdict, p.stability_steps, lv[0], lv[1], lv[2], fl.max_abs, fl.error, fl.verdict(), fl.steps, lb[0], lb[1], lb[2]
        );
        assert_eq!(contact, !breaks.is_empty());
        // decided verdicts against shooting's where shooting is clear of 1
        if (rho_sh - 1.0).abs() > 1e-3 {
            if let Some(st) = p.stable {
                compared += 1;
                disagree += (st != (rho_sh < 1.0)) as usize;
            }
            if fl.verdict() != Verdict::Undecided {
                compared_located += 1;
                disagree_located += ((fl.verdict() == Verdict::Stable) != (rho_sh < 1.0)) as usize;
            }
        }
        if contact {
            // the same monodromies on the true orbit: the shooting trajectory's first 120
            // harmonics (the H = 21 orbit's contact time is off by up to 4 %, and the
            // multipliers of the stiff contact are very sensitive to it)
            let h = 120;
            let mut zt = vec![0.0; 2 * (2 * h + 1)];
            for k in 0..=h {
                for i in 0..2 {
                    let (ca, cb) = grid_harmonic(&shot.traj, i, k);
                    if k == 0 {
                        zt[i] = ca;
                    } else {
                        zt[(2 * k - 1) * 2 + i] = ca;
                        zt[2 * k * 2 + i] = cb;
                    }
                }
            }
            let orb_t = OrbitView { h, q: &zt, u: &[], big_omega: w, lambda: 1.0, nu: 1 };
            let br_t = switching_instants(&s2, &orb_t, 8192);
            let mo = MonodromyOptions { steps: 4096, ..Default::default() };
            let located = max_abs(&eigenvalues(&monodromy_with_breaks(&s2, &orb_t, &mo, &br_t).unwrap()).unwrap());
            let plain = max_abs(&level_multipliers(&s2, &orb_t, &mo, 4096).unwrap());
            let (el, ep) = ((located - rho_sh).abs() / rho_sh, (plain - rho_sh).abs() / rho_sh);
            println!("    on the shooting orbit (H 120), 4096 steps: located {located:.5} (rel {el:.1e}), plain {ep:.1e}");
            worst_located = worst_located.max(el);
            worst_plain = worst_plain.max(ep);
        }
    }
    println!("verdicts of the H = 21 orbits against shooting: floquet {disagree} of {compared} decided disagree, located {disagree_located} of {compared_located}");
    println!("max|ρ| on the true orbits with contact, 4096 steps: located off by up to {worst_located:.1e}, plain {worst_plain:.1e} (relative)");
    assert!(compared_located >= 8);
    assert!(worst_located < 1e-2, "{worst_located:e}");
    assert!(worst_located < 0.5 * worst_plain, "{worst_located:e} vs {worst_plain:e}");

    // the saltation matrix is the identity: at a located switch of an orbit with contact the two
    // modes' fields coincide (the force is continuous), and the transition across the switch is
    // I + O(ε)
    let p = b.points.iter().find(|p| (p.big_omega - 0.70).abs() < 0.01 && a2(&p.z) > 0.6).expect("a point with contact near Ω 0.70");
    let w = p.big_omega;
    let sys = Driven { sample: &s2, lambda: 1.0, big_omega: w };
    let shot = shoot(&sys, &hb_state(&p.z, 2, 21, w), 2.0 * PI / w, 4096, 1e-12, 30).unwrap();
    let (ts, _) = shot.traj.switch_times[0];
    let hstep = 2.0 * PI / w / 4096.0;
    let to_switch = integrate(&sys, 0.0, &shot.x0, ts / 4096.0, 4096, false).x;
    let (mut fm, mut fp) = (vec![0.0; 4], vec![0.0; 4]);
    sys.rhs(ts, &to_switch, &[false], &mut fm);
    sys.rhs(ts, &to_switch, &[true], &mut fp);
    let jump = fm.iter().zip(&fp).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    println!("at the switch t = {ts:.6}: q1 − gap = {:.1e}, |f₊ − f₋| = {jump:.1e} (saltation I + (f₊ − f₋)∇gᵀ/∇gᵀf₋ = I)", to_switch[0] - s2.gap);
    assert!(jump < 1e-8, "{jump:e}");
    let mut prev = f64::NAN;
    for eps in [1e-2, 1e-3, 1e-4] {
        // finite-difference transition of the event-located flow over [t_s − ε, t_s + ε]
        let start = integrate(&sys, 0.0, &shot.x0, (ts - eps) / 2048.0, 2048, false).x;
        let flow = |x: &[f64]| integrate(&sys, ts - eps, x, eps / 64.0, 128, false).x;
        let mut dev: f64 = 0.0;
        for c in 0..4 {
            let d = 1e-7;
            let (mut xp, mut xm) = (start.clone(), start.clone());
            xp[c] += d;
            xm[c] -= d;
            let (yp, ym) = (flow(&xp), flow(&xm));
            for r in 0..4 {
                let phi = (yp[r] - ym[r]) / (2.0 * d);
                dev = dev.max((phi - if r == c { 1.0 } else { 0.0 }).abs());
            }
        }
        println!("‖Φ(t_s + ε, t_s − ε) − I‖max = {dev:.2e} at ε = {eps:.0e}");
        if prev.is_finite() {
            // O(ε): no jump survives ε → 0
            assert!(dev < 0.2 * prev, "{dev:e} after {prev:e}");
        }
        prev = dev;
    }
    // the variational monodromy (identity saltation) against central differences of the flow
    let flow = |x: &[f64]| integrate(&sys, 0.0, x, hstep, 4096, false).x;
    let mut dev: f64 = 0.0;
    for c in 0..4 {
        let d = 1e-6;
        let (mut xp, mut xm) = (shot.x0.clone(), shot.x0.clone());
        xp[c] += d;
        xm[c] -= d;
        let (yp, ym) = (flow(&xp), flow(&xm));
        for r in 0..4 {
            dev = dev.max(((yp[r] - ym[r]) / (2.0 * d) - shot.monodromy[(r, c)]).abs());
        }
    }
    println!("monodromy with identity saltation vs finite differences of the flow: {dev:.1e} (‖Φ‖ {:.2})", shot.monodromy.amax());
    assert!(dev < 1e-6 * shot.monodromy.amax().max(1.0), "{dev:e}");

    // convergence in H and N at three points with contact, against the shooting error
    for target in [0.66, 0.70, 0.74] {
        let Some(p) = b.points.iter().filter(|p| (p.big_omega - target).abs() < 0.01 && a2(&p.z) > 0.55).min_by(|x, y| (x.big_omega - target).abs().total_cmp(&(y.big_omega - target).abs())) else {
            continue;
        };
        let w = p.big_omega;
        let rep = convergence_report(&hb, &p.z, w, 1.0, 14, 1, 1).expect("report");
        let sys = Driven { sample: &s2, lambda: 1.0, big_omega: w };
        let shot = shoot(&sys, &hb_state(&p.z, 2, 21, w), 2.0 * PI / w, 4096, 1e-11, 30).unwrap();
        let (ac, bc) = grid_harmonic(&shot.traj, 1, 1);
        let a_sh = ac.hypot(bc);
        let e = |a: f64| (a - a_sh).abs() / a_sh;
        println!(
            "Ω {w:.4}: a(21, 1024) {:.6} (vs shooting {:.1e}), a(35, 1024) {:.6} ({:.1e}), a(21, 2048) {:.6} ({:.1e}); δa_H {:.1e}, δa_N {:.1e}; φ {:.4} δφ_H {:.1e} δφ_N {:.1e}",
            rep.runs[0].amplitude, e(rep.runs[0].amplitude), rep.runs[1].amplitude, e(rep.runs[1].amplitude), rep.runs[2].amplitude, e(rep.runs[2].amplitude),
            rep.amplitude_h, rep.amplitude_n, rep.runs[0].margin, rep.margin_h, rep.margin_n
        );
        // more harmonics move HB toward shooting, and the H change bounds the error's order
        assert!(e(rep.runs[1].amplitude) < e(rep.runs[0].amplitude), "H + 14 should be closer to shooting");
        assert!(rep.amplitude_h > 0.3 * e(rep.runs[0].amplitude) && rep.amplitude_h < 3.0 * e(rep.runs[0].amplitude));
        // N = 1024 is converged against H = 21's truncation
        assert!(rep.amplitude_n < 0.1 * rep.amplitude_h);
    }
}

#[test]
fn condensed_clipped_model_equals_the_full_one() {
    use roller_battery::samples::UnilateralTwoDofCondensed;
    let full = UnilateralTwoDof::nlvib();
    let cond = UnilateralTwoDofCondensed::new(full);
    let (h, n) = (21, 1024);
    let hf = Hb::new(&full, h, n, 1);
    let hc = Hb::new(&cond, h, n, 1);
    // points of the full FRC, with and without contact; the condensed solution from the q1 part
    let b = continue_branch(&hf, &nlvib_options(0.05, StabilityMethod::Off), Start::Rest, &mut |_| true).expect("branch");
    let mut worst: f64 = 0.0;
    let mut with_contact = 0;
    for p in b.points.iter().step_by(b.points.len() / 9) {
        let (w, zf) = (p.big_omega, &p.z);
        let zc0: Vec<f64> = zf.iter().step_by(2).copied().collect();
        let sc = solve_fixed(&hc, &zc0, w, 1.0, 1e-12, 1.0, 60).expect("condensed");
        let e = hc.eval(&sc.z, w, 1.0, Want::default()).unwrap();
        let y = hc.y_coefficients(&e, 1.0);
        let d = (0..hc.basis.nh()).map(|s| (sc.z[s] - zf[2 * s]).abs().max((y[s] - zf[2 * s + 1]).abs())).fold(0.0, f64::max);
        // largest unclipped contact force over the period (> 0: in contact over part of it)
        let [qs, _, _] = hf.q_samples(zf, w);
        let contact = (0..n).map(|i| full.kn * (qs[2 * i] - full.gap)).fold(f64::NEG_INFINITY, f64::max);
        with_contact += (contact > 0.0) as usize;
        // the stability of both forms (the same variational equations, one condensed)
        let of = OrbitView { h, q: zf, u: &[], big_omega: w, lambda: 1.0, nu: 1 };
        let oc = OrbitView { h, q: &sc.z, u: &e.u, big_omega: w, lambda: 1.0, nu: 1 };
        let mo = MonodromyOptions { steps: 512, ..Default::default() };
        let rf = max_abs(&eigenvalues(&monodromy_with_breaks(&full, &of, &mo, &switching_instants(&full, &of, 4096)).unwrap()).unwrap());
        let rc = max_abs(&eigenvalues(&monodromy_with_breaks(&cond, &oc, &mo, &switching_instants(&cond, &oc, 4096)).unwrap()).unwrap());
        println!("Ω {w}: condensed vs full coefficients {d:.1e} (max k_n (q1 − gap) over the period {contact:.2}), max|ρ| {rc:.8} vs {rf:.8}");
        worst = worst.max(d);
        assert!((rf - rc).abs() < 1e-8 * rf, "{rf} vs {rc}");
    }
    assert!(with_contact >= 4, "{with_contact}");
    assert!(worst < 1e-10, "{worst:e}");
}

#[test]
fn preloaded_contact_forced_lift_off_against_shooting_and_convergence() {
    let pc = PreloadedContact { c: 0.2, ..PC };
    let lambda = 0.2;
    let hb = HbOptions::with_samples(21, 1024).build(&pc, 1).unwrap();
    // from permanent contact at Ω = 9 down into lift-off (the softening side)
    let mut z = vec![0.0; hb.dim()];
    let mut w = 9.0;
    let mut worst: f64 = 0.0;
    while w > 7.35 {
        w -= 0.05;
        z = solve_fixed(&hb, &z, w, lambda, 1e-12, 1e-3, 40).unwrap_or_else(|| panic!("Newton at Ω {w}")).z;
        let m = lift_off_margin(&hb, &z, w, lambda).unwrap().0;
        if m > 0.0 || ((w - 7.4) * 20.0).round() as i64 % 4 != 0 {
            continue;
        }
        let x0 = hb_state(&z, 1, 21, w);
        let sys = Driven { sample: &pc, lambda, big_omega: w };
        let shot = shoot(&sys, &x0, 2.0 * PI / w, 4096, 1e-12, 30).expect("shooting");
        let (ac, bc) = grid_harmonic(&shot.traj, 0, 1);
        let a_sh = ac.hypot(bc);
        let a_hb = harmonic_amplitude(&z, 1, 1, 0);
        let rep = convergence_report(&hb, &z, w, lambda, 14, 1, 0).expect("report");
        let e = (a_hb - a_sh).abs() / a_sh;
        println!(
            "Ω {w:.2}: margin {m:.4} (lift-off over part of the period), a HB {a_hb:.6}, shooting {a_sh:.6}, rel {e:.1e}; δa_H {:.1e} δa_N {:.1e}, δφ_H {:.1e} δφ_N {:.1e}; a(35) vs shooting {:.1e}",
            rep.amplitude_h, rep.amplitude_n, rep.margin_h, rep.margin_n, (rep.runs[1].amplitude - a_sh).abs() / a_sh
        );
        assert!(e < 5e-3, "{e:e}");
        // the larger of the two changes (H or N) is the error's order
        let est = rep.amplitude_h.max(rep.amplitude_n);
        assert!(est > 0.3 * e && est < 3.0 * e, "{est:e} vs {e:e}");
        worst = worst.max(e);
    }
    assert!(worst > 0.0, "no point with lift-off was checked");
}

/// The contact's special point of `b` of the given kind (exactly one), with its point.
fn grazing_points(b: &roller_battery::harmonic::branch::HbBranch, kind: SpecialKind) -> Vec<(usize, Option<usize>)> {
    b.special.iter().filter(|s| s.kind == kind).map(|s| (s.index, s.contact)).collect()
}

#[test]
fn branch_passes_lift_off_and_landing_of_the_preloaded_contact() {
    // the forced preloaded contact of the test above: permanent contact at Ω = 9, lift-off below
    // the closed-form grazing Ω ≈ 7.81; the branch in both directions through it
    let pc = PreloadedContact { c: 0.2, ..PC };
    let lambda = 0.2;
    let exact = grazing_closed_form(&pc, lambda, 7.2, 9.0);
    let hb = HbOptions::with_samples(21, 1024).build(&pc, 1).unwrap();
    for from_max in [true, false] {
        let o = BranchOptions {
            free: Free::Omega { lambda },
            range: [7.4, 9.0],
            from_max,
            h_max: 0.05,
            max_steps: 2000,
            stability: StabilityMethod::Monodromy(MonodromyOptions::default()),
            detect_pd: true,
            max_amplitude: 100.0,
            tol: 1e-10,
            stop_at_pd: false,
        };
        let t0 = std::time::Instant::now();
        let b = continue_branch(&hb, &o, Start::Rest, &mut |_| true).expect("branch");
        let (want, other) = if from_max { (SpecialKind::LiftOff, SpecialKind::Landing) } else { (SpecialKind::Landing, SpecialKind::LiftOff) };
        let found = grazing_points(&b, want);
        println!("from_max {from_max}: {} points, {} steps ({} rejected), stop {:?}, {:.2} s, specials {:?}", b.points.len(), b.steps, b.rejected, b.stop, t0.elapsed().as_secs_f64(), b.special.iter().map(|s| (s.kind, b.points[s.index].big_omega)).collect::<Vec<_>>());
        assert_eq!(b.stop, ArcStop::RangeEnd, "the branch ends on its range bound, through the grazing");
        assert_eq!(found.len(), 1, "one {want:?} point: {:?}", b.special);
        assert!(grazing_points(&b, other).is_empty());
        let (i, contact) = found[0];
        let p = &b.points[i];
        let phi = lift_off_margin(&hb, &p.z, p.big_omega, lambda).unwrap().0;
        println!("  {want:?} at Ω {:.12} (closed form {exact:.12}, error {:.1e}), φ {phi:.1e}, contact {contact:?}", p.big_omega, (p.big_omega - exact).abs());
        assert_eq!(contact, Some(0));
        assert!((p.big_omega - exact).abs() < 1e-8, "{} vs {exact}", p.big_omega);
        assert!(phi.abs() < 1e-6 * pc.n0, "{phi:e}");
        // the margin has one sign on each side of it
        let before = lift_off_margin(&hb, &b.points[i - 1].z, b.points[i - 1].big_omega, lambda).unwrap().0;
        let after = lift_off_margin(&hb, &b.points[i + 1].z, b.points[i + 1].big_omega, lambda).unwrap().0;
        assert!((before > 0.0) == from_max && (after > 0.0) != from_max, "{before:e} {after:e}");
        if from_max {
            // the located multipliers of the branch against the event-located shooting monodromy,
            // at points with and without lift-off
            let (mut compared, mut lifted, mut worst) = (0, 0, 0.0f64);
            for p in &b.points {
                let w = p.big_omega;
                let sys = Driven { sample: &pc, lambda, big_omega: w };
                let shot = shoot(&sys, &hb_state(&p.z, 1, 21, w), 2.0 * PI / w, 4096, 1e-12, 30).expect("shooting");
                let rho_sh = max_abs(&eigenvalues(&shot.monodromy).unwrap());
                let rho = max_abs(&p.multipliers);
                let e = (rho - rho_sh).abs() / rho_sh;
                println!("  Ω {w:.4}: max|ρ| branch {rho:.6} ± {:.1e} ({:?}), shooting {rho_sh:.6}, rel {e:.1e}, switches {}", p.multiplier_error.unwrap(), p.verdict, shot.traj.switch_times.len());
                if p.verdict != Some(Verdict::Undecided) && (rho_sh - 1.0).abs() > 1e-3 {
                    assert_eq!(p.stable, Some(rho_sh < 1.0), "Ω {w}: verdict against shooting");
                    compared += 1;
                }
                lifted += !shot.traj.switch_times.is_empty() as usize;
                worst = worst.max(e);
            }
            println!("  verdicts compared {compared}, with lift-off {lifted}, worst max|ρ| {worst:.1e}");
            assert!(compared >= 6 && lifted >= 3, "{compared} {lifted}");
        }
    }
}

#[test]
fn nlvib_branch_reports_touch_and_release_where_shooting_grazes() {
    // NLvib's clearance contact: open at Ω = 0.8; the FRC touches the gap on the way to its peak
    // and releases it below
    let s2 = UnilateralTwoDof::nlvib();
    let hb = HbOptions::with_samples(21, 1024).build(&s2, 1).unwrap();
    let t0 = std::time::Instant::now();
    let b = continue_branch(&hb, &nlvib_options(0.05, StabilityMethod::Off), Start::Rest, &mut |_| true).expect("branch");
    println!("{} points, {} steps ({} rejected), stop {:?}, {:.2} s", b.points.len(), b.steps, b.rejected, b.stop, t0.elapsed().as_secs_f64());
    assert_eq!(b.stop, ArcStop::RangeEnd);
    let touch = grazing_points(&b, SpecialKind::Touch);
    let release = grazing_points(&b, SpecialKind::Release);
    println!("touch at {:?}, release at {:?}", touch.iter().map(|t| b.points[t.0].big_omega).collect::<Vec<_>>(), release.iter().map(|t| b.points[t.0].big_omega).collect::<Vec<_>>());
    assert!(!touch.is_empty() && !release.is_empty());
    // every sign change of the largest contact force between two points is one of them
    let phi_max: Vec<f64> = b.points.iter().map(|p| contact_extremes(&hb, &p.z, &[], p.big_omega, 1.0).unwrap().max.0).collect();
    let changes = phi_max.windows(2).filter(|w| (w[0] > 0.0) != (w[1] > 0.0) && w[0] != 0.0 && w[1] != 0.0).count();
    // each special point sits between the two points that bracket it (φ ≈ 0 counts once)
    assert!(changes <= touch.len() + release.len() && touch.len() + release.len() <= 2 * changes.max(1), "{changes} sign changes, {} points", touch.len() + release.len());
    // a clearance never closes for the whole period: no lift-off onset or landing
    assert!(grazing_points(&b, SpecialKind::LiftOff).is_empty() && grazing_points(&b, SpecialKind::Landing).is_empty());
    for &(i, contact) in touch.iter().chain(&release) {
        let p = &b.points[i];
        let w = p.big_omega;
        assert_eq!(contact, Some(0));
        // the shooting orbit from the HB state just reaches the gap
        let sys = Driven { sample: &s2, lambda: 1.0, big_omega: w };
        let shot = shoot(&sys, &hb_state(&p.z, 2, 21, w), 2.0 * PI / w, 4096, 1e-12, 30).expect("shooting");
        let q1max = shot.traj.grid.iter().map(|x| x[0]).fold(f64::NEG_INFINITY, f64::max);
        println!("Ω {w:.8}: max q1 of the shooting orbit − gap = {:.1e}", q1max - s2.gap);
        assert!((q1max - s2.gap).abs() < 1e-6, "{q1max}");
    }
}
