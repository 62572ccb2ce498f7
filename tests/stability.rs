//! Stability verdicts that can be signed (issue 20): the reported multipliers of the exact
//! FRC near 2ω1 (the Ω-periodic branch and its Ω/2 branches) against an independent
//! monodromy — classical Runge–Kutta 4 on the first-order variational equations built from
//! the full linearized M(t), C(t), K(t), at four step sizes, extrapolated to zero step — and
//! the verdicts against the exact equations integrated from next to the orbit.
#![cfg(not(target_arch = "wasm32"))]

use nalgebra::DMatrix;
use roller_battery::harmonic::branch::{continue_branch, BranchOptions, HbBranch, SpecialKind, StabilityMethod, Start};
use roller_battery::harmonic::model::{BatteryLoad, BatteryModel, HbModel, LocalOut};
use roller_battery::harmonic::problem::Free;
use roller_battery::harmonic::residual::{Hb, Want};
use roller_battery::harmonic::stability::{eigenvalues, linearized, MonodromyOptions, OrbitView, Verdict};
use roller_battery::harmonic::switching::follow_subharmonic;
use roller_battery::model::{Linear, Params, System};
use std::f64::consts::PI;

const LAMBDA: f64 = 8.27e-3;

/// Largest |ρ| of the monodromy by RK4 on `ż = A(t) z`, `A = [[0, I], [−M⁻¹K, −M⁻¹C]]`, with
/// `steps` per base period.
fn rk4_max_multiplier<M: HbModel>(model: &M, orb: &OrbitView, steps: usize) -> f64 {
    let nf = model.nq() + model.linear().ny();
    let w = orb.big_omega / orb.nu as f64;
    let period = 2.0 * PI / w;
    let h = period / steps as f64;
    let mut out = LocalOut::new(model.nq(), model.nu());
    // f(t, Z) for the 2nf × 2nf block of columns Z = [X; V]
    let mut f = |t: f64, z: &DMatrix<f64>| -> DMatrix<f64> {
        let l = linearized(model, orb, t, &mut out);
        let x = z.rows(0, nf);
        let v = z.rows(nf, nf);
        let rhs = -(&l.k * x + &l.c * v);
        let acc = l.m.lu().solve(&rhs).expect("M(t) is regular");
        let mut d = DMatrix::zeros(2 * nf, 2 * nf);
        d.rows_mut(0, nf).copy_from(&v);
        d.rows_mut(nf, nf).copy_from(&acc);
        d
    };
    let mut z = DMatrix::<f64>::identity(2 * nf, 2 * nf);
    for n in 0..steps {
        let t = n as f64 * h;
        let k1 = f(t, &z);
        let k2 = f(t + 0.5 * h, &(&z + &k1 * (0.5 * h)));
        let k3 = f(t + 0.5 * h, &(&z + &k2 * (0.5 * h)));
        let k4 = f(t + h, &(&z + &k3 * h));
        z += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
    }
    eigenvalues(&z).unwrap().iter().map(|r| r.norm()).fold(0.0, f64::max)
}

/// Zero-step extrapolation of RK4 results at steps n, 2n, 4n, 8n (repeated Richardson with
/// ratios 2⁴, 2⁵, 2⁶), and the change of the last extrapolation step (its error estimate).
fn extrapolate(m: &[f64]) -> (f64, f64) {
    let mut t: Vec<f64> = m.to_vec();
    let mut change = 0.0;
    for p in 4..4 + m.len() - 1 {
        let r = 2f64.powi(p as i32);
        let next: Vec<f64> = t.windows(2).map(|w| w[1] + (w[1] - w[0]) / (r - 1.0)).collect();
        change = (next[next.len() - 1] - t[t.len() - 1]).abs();
        t = next;
    }
    (t[0], change)
}

struct Case {
    sys: System,
}

impl Case {
    fn new() -> Case {
        Case { sys: System::new(&Params::default()).unwrap() }
    }
}

fn branches<'a>(model: &'a BatteryModel, window: [f64; 2]) -> (Hb<'a, BatteryModel<'a>>, Hb<'a, BatteryModel<'a>>, Vec<HbBranch>) {
    let h = 7;
    let hb = Hb::new(model, h, 4 * h + 4, 1);
    let hb2 = Hb::new(model, 2 * h, 8 * h + 8, 2);
    let mo = MonodromyOptions::default();
    let o = BranchOptions { free: Free::Omega { lambda: LAMBDA }, range: window, from_max: false, h_max: 0.1, max_steps: 2000, stability: StabilityMethod::Monodromy(mo), detect_pd: true, max_amplitude: 1.5, tol: 1e-6, stop_at_pd: false };
    let b0 = continue_branch(&hb, &o, Start::Rest, &mut |_| true).unwrap();
    let mut out = vec![b0.clone()];
    let o2 = BranchOptions { detect_pd: false, stability: StabilityMethod::Monodromy(MonodromyOptions { steps: 2 * mo.steps, max_steps: 2 * mo.max_steps, ..mo }), ..o };
    for pd in b0.special.iter().filter(|s| s.kind == SpecialKind::PD) {
        if let Ok(b) = follow_subharmonic(&hb, &hb2, &b0.points[pd.index], &o2, &mut |_| true) {
            out.push(b);
        }
    }
    (hb, hb2, out)
}

/// The reported max|ρ| ± error against RK4 at four step sizes extrapolated to zero step, at
/// points of the Ω-periodic branch and of an Ω/2 branch on Ω ∈ [0.70, 0.76], decided ones
/// on both sides of 1 and undecided ones (which must be within their error of 1).
#[test]
fn multipliers_against_an_independent_integration() {
    let case = Case::new();
    let lin = Linear::new(&case.sys);
    let model = BatteryModel::new(&case.sys, &lin, BatteryLoad::rollers(&case.sys));
    let (hb, hb2, brs) = branches(&model, [0.70, 0.76]);
    assert!(brs.len() >= 2, "an Ω/2 branch exists near 2ω1");
    // points: Ω-periodic unstable, stable, next to a period doubling; Ω/2 unstable ones
    let b0 = &brs[0];
    let pick = |b: &HbBranch, v: Verdict| b.points.iter().enumerate().filter(|(_, p)| p.verdict == Some(v)).map(|(i, _)| i).collect::<Vec<_>>();
    let (s0, u0) = (pick(b0, Verdict::Stable), pick(b0, Verdict::Unstable));
    assert!(!s0.is_empty() && !u0.is_empty(), "both verdicts on the Ω-periodic branch");
    let b2 = brs.iter().skip(1).max_by_key(|b| b.points.len()).unwrap();
    let u2 = pick(b2, Verdict::Unstable);
    let mut chosen: Vec<(&HbBranch, usize)> = vec![(b0, s0[0]), (b0, s0[s0.len() - 1]), (b0, u0[0]), (b0, u0[u0.len() / 2])];
    chosen.push((b2, u2[0]));
    chosen.push((b2, u2[u2.len() / 2]));
    for (b, i) in chosen {
        let pt = &b.points[i];
        let hh = if b.nu == 1 { &hb } else { &hb2 };
        let e = hh.eval(&pt.z, pt.big_omega, pt.lambda, Want::default()).unwrap();
        let orb = OrbitView { h: hh.basis.h, q: &pt.z, u: &e.u, big_omega: pt.big_omega, lambda: pt.lambda, nu: b.nu };
        let base = 512 * b.nu;
        let m: Vec<f64> = (0..4).map(|k| rk4_max_multiplier(&model, &orb, base << k)).collect();
        let (reference, change) = extrapolate(&m);
        let mx = pt.multipliers.iter().map(|r| r.norm()).fold(0.0, f64::max);
        let err = pt.multiplier_error.unwrap();
        println!("nu {} Ω {:.6} {:?}: reported {mx:.7} ± {err:.1e} ({} steps), RK4 {m:?} → {reference:.7} (± {change:.1e})", b.nu, pt.big_omega, pt.verdict, pt.stability_steps);
        assert!(change < 0.1 * err, "the RK4 extrapolation is converged ({change:e}) well below the reported error ({err:e})");
        assert!((reference - mx).abs() <= err, "max|ρ| {mx} ± {err} against the independent {reference}");
        let truth = if reference > 1.0 { Verdict::Unstable } else { Verdict::Stable };
        assert_eq!(pt.verdict, Some(truth), "verdict against the independent multipliers");
    }
}

/// The verdict is read off the reported multipliers and their error at every point of every
/// branch, the Ω/2 ones included, on windows near 2ω1 and at the primary resonance.
#[test]
fn verdicts_follow_the_reported_multipliers() {
    let case = Case::new();
    let lin = Linear::new(&case.sys);
    let model = BatteryModel::new(&case.sys, &lin, BatteryLoad::rollers(&case.sys));
    let mut counts = [0usize; 3];
    let mut conflicts = 0;
    for window in [[0.30, 0.40], [0.68, 0.78]] {
        let (_, _, brs) = branches(&model, window);
        for b in &brs {
            for (i, p) in b.points.iter().enumerate() {
                let mx = p.multipliers.iter().map(|r| r.norm()).fold(0.0, f64::max);
                let e = p.multiplier_error.unwrap();
                let v = p.verdict.unwrap();
                match v {
                    Verdict::Stable => assert!(mx < 1.0 - e && p.stable == Some(true)),
                    Verdict::Unstable => assert!(mx > 1.0 + e && p.stable == Some(false) && (!p.conflict || p.multipliers.iter().any(|r| !(r.im == 0.0 && r.re > 0.0) && r.norm() > 1.0 + e))),
                    // or the determinant count contradicts the multipliers (harmonic::stability)
                    Verdict::Undecided => assert!(((mx - 1.0).abs() <= e || p.conflict) && p.stable.is_none()),
                }
                conflicts += p.conflict as usize;
                counts[v as usize] += 1;
                // no point is a copy of its predecessor (special points lie between)
                if i > 0 {
                    let q = &b.points[i - 1];
                    let d = p.z.iter().zip(&q.z).map(|(a, b)| (a - b).abs()).fold((p.big_omega - q.big_omega).abs(), f64::max);
                    assert!(d > 1e-12, "point {i} of the branch repeats point {}", i - 1);
                }
            }
            // every NS point has a complex pair within its error of the unit circle
            for s in b.special.iter().filter(|s| s.kind == SpecialKind::NS) {
                let p = &b.points[s.index];
                let e = p.multiplier_error.unwrap();
                assert!(p.multipliers.iter().any(|r| r.im.abs() > 0.1 * r.norm() && (r.norm() - 1.0).abs() <= e));
            }
        }
    }
    println!("stable {}, unstable {}, undecided {} ({conflicts} by the determinant count or at a fold)", counts[0], counts[1], counts[2]);
    assert!(counts[0] > 20 && counts[1] > 20, "both verdicts present");
    assert!(counts[2] * 10 < counts[0] + counts[1], "undecided points are few (bifurcation points)");
}

/// The exact equations integrated (generalized-α, 256 steps per period) from the orbit's state
/// at t = 0, once as it is and once with θC perturbed by 1e−4: the distance between the two
/// (the perturbation's own motion, free of the integrator's O(h²) offset from the HB orbit)
/// does not grow over 150 periods next to a stable orbit and grows tenfold next to an unstable
/// one.
#[test]
fn verdicts_against_integration_next_to_the_orbit() {
    use roller_battery::harmonic::outputs::{full_coefficients, initial_state};
    use roller_battery::integrator::generalized_alpha::{GenAlpha, GenAlphaOptions};
    let case = Case::new();
    let sys = &case.sys;
    let lin = Linear::new(sys);
    let model = BatteryModel::new(sys, &lin, BatteryLoad::rollers(sys));
    let (hb, _, brs) = branches(&model, [0.30, 0.40]);
    let b0 = &brs[0];
    let (mut stays, mut leaves) = (0, 0);
    let h = hb.basis.h;
    for pt in b0.points.iter().step_by(5) {
        let Some(v) = pt.verdict.filter(|v| *v != Verdict::Undecided) else { continue };
        let mx = pt.multipliers.iter().map(|r| r.norm()).fold(0.0, f64::max);
        // unstable ones that grow visibly within 150 periods (1.02^150 = 19)
        if (v == Verdict::Stable && stays >= 3) || (v == Verdict::Unstable && (leaves >= 3 || mx < 1.02)) {
            continue;
        }
        let w = pt.big_omega;
        let x = full_coefficients(&hb, &pt.z, w, pt.lambda).unwrap();
        let (x0, v0) = initial_state(h, &x, sys.n, w);
        let spp = 256;
        let per = 2.0 * PI / w;
        let go = GenAlphaOptions { rho_inf: 0.8, h: per / spp as f64, tol: 1e-10, atol: 1e-14, max_iter: 30, refresh_after: 5 };
        let mut ref_ig = GenAlpha::new(sys, &lin, go, pt.lambda, w);
        ref_ig.set_state(0.0, &x0, &v0).unwrap();
        let mut ig = GenAlpha::new(sys, &lin, go, pt.lambda, w);
        let mut x = x0.clone();
        x[6] += 1e-4;
        ig.set_state(0.0, &x, &v0).unwrap();
        let dev = |a: &GenAlpha, b: &GenAlpha| (0..sys.n).map(|i| (a.x[i] - b.x[i]).abs()).fold(0.0, f64::max);
        let (mut early, mut late) = (0.0, 0.0);
        'run: for k in 1..=150 {
            for _ in 0..spp {
                if ig.step().is_err() || ref_ig.step().is_err() {
                    late = f64::INFINITY;
                    break 'run;
                }
            }
            if k == 3 {
                early = dev(&ig, &ref_ig);
            }
            late = dev(&ig, &ref_ig);
        }
        println!("Ω {w:.5} {v:?} (max|ρ| {mx:.5}): perturbation after 3 periods {early:.2e}, after 150 {late:.2e}");
        match v {
            Verdict::Stable => {
                assert!(late < early, "a stable orbit keeps the perturbation");
                stays += 1;
            }
            _ => {
                assert!(!late.is_finite() || late > 10.0 * early, "an unstable orbit loses it");
                leaves += 1;
            }
        }
    }
    assert!(stays >= 3 && leaves >= 3, "{stays} that stay, {leaves} that leave");
}
