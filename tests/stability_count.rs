//! The determinant count of the stability verdict (`harmonic::stability`, module doc "The
//! determinant count"): the sign of det ∂R/∂Q of the harmonic balance is (−1)^r, r the number
//! of real multipliers beyond +1; where the monodromy contradicts it after refinement, the
//! point is undecided, never a confident verdict.
//! - default exact FRC (H = 7): the two points before the lower fold, whose monodromy about the
//!   H = 7 orbit has a complex pair of modulus 0.9925 as its largest multipliers while the
//!   determinant says one real multiplier beyond +1, are undecided (they were reported stable);
//!   with H = 15 the monodromy there has the real multiplier beyond +1 (the middle branch is
//!   unstable: the determinant was right);
//! - forced Duffing: at H = 1 the middle branch near the upper fold (the H = 1 orbit ~2 % off
//!   the exact one, a real pair inside the unit circle) is undecided, never stable; at H = 7
//!   every decided point agrees with its determinant.
use nalgebra::Complex;
use roller_battery::api::{PeriodicOptions, BILATERAL_HARMONICS};
use roller_battery::harmonic::branch::{continue_branch, jacobian_det_sign, BranchOptions, HbBranch, SpecialKind, StabilityMethod, Start};
use roller_battery::harmonic::model::{BatteryLoad, BatteryModel, HbModel};
use roller_battery::harmonic::problem::Free;
use roller_battery::harmonic::residual::{Hb, Want};
use roller_battery::harmonic::stability::{count_conflict, level_multipliers, odd_beyond_one, MonodromyOptions, OrbitView, Verdict};
use roller_battery::model::{Linear, Params, System};
use roller_battery::samples::ForcedDuffing;

fn det_sign<M: HbModel + ?Sized>(hb: &Hb<M>, z: &[f64], w: f64, l: f64) -> f64 {
    jacobian_det_sign(&hb.eval(z, w, l, Want { jac: true, ..Default::default() }).unwrap())
}

fn lps(b: &HbBranch) -> Vec<usize> {
    b.special.iter().filter(|s| s.kind == SpecialKind::LP).map(|s| s.index).collect()
}

/// Every point with a decided verdict agrees with its determinant; the located folds are
/// undecided. Returns the undecided points other than the folds whose multipliers contradict
/// their determinant (at a located fold its sign is that of a round-off residue).
fn check_counts<M: HbModel + ?Sized>(hb: &Hb<M>, b: &HbBranch) -> Vec<usize> {
    let mut conflicts = vec![];
    let folds = lps(b);
    for (i, p) in b.points.iter().enumerate() {
        if p.multipliers.is_empty() || folds.contains(&i) {
            continue;
        }
        let c = count_conflict(&p.multipliers, det_sign(hb, &p.z, p.big_omega, p.lambda));
        if c {
            assert_eq!(p.verdict, Some(Verdict::Undecided), "point {i} (Ω {}): the monodromy contradicts the determinant, verdict {:?}", p.big_omega, p.verdict);
            conflicts.push(i);
        }
    }
    for i in lps(b) {
        assert_eq!(b.points[i].verdict, Some(Verdict::Undecided), "the fold at Ω {}", b.points[i].big_omega);
    }
    conflicts
}

fn battery() -> (System, PeriodicOptions) {
    (System::new(&Params::default()).unwrap(), PeriodicOptions::default())
}

fn frc_options(o: &PeriodicOptions, stability: StabilityMethod) -> BranchOptions {
    BranchOptions { free: Free::Omega { lambda: o.lambda }, range: o.omega, from_max: false, h_max: o.max_step, max_steps: o.max_steps, stability, detect_pd: true, max_amplitude: o.max_angle, tol: 1e-6, stop_at_pd: false }
}

#[test]
fn default_frc_is_undecided_where_the_monodromy_misses_the_fold() {
    let (sys, o) = battery();
    let lin = Linear::new(&sys);
    let model = BatteryModel::new(&sys, &lin, BatteryLoad::rollers_in_phase());
    let hb = Hb::new(&model, o.harmonics.unwrap_or(BILATERAL_HARMONICS), 4 * o.harmonics.unwrap_or(BILATERAL_HARMONICS) + 4, 1);
    // the periodicResponse defaults, every point's monodromy (no schedule)
    let mo = MonodromyOptions { steps: o.stability_steps, rho_inf: 0.8, ..Default::default() };
    let b = continue_branch(&hb, &frc_options(&o, StabilityMethod::Monodromy(mo)), Start::Rest, &mut |_| true).expect("branch");
    let folds = lps(&b);
    assert_eq!(folds.len(), 2, "{:?}", b.special);
    let conflicts = check_counts(&hb, &b);
    println!("{} points, folds at {:?}, undecided by the count: {:?}", b.points.len(), folds, conflicts);
    // the middle branch (between the folds) is never reported stable, and its points next to
    // the lower fold are the contradicted ones
    for i in folds[0] + 1..folds[1] {
        let p = &b.points[i];
        assert_ne!(p.verdict, Some(Verdict::Stable), "middle branch point {i} (Ω {}, LP test {:+.3e})", p.big_omega, p.tangent[p.tangent.len() - 1]);
    }
    assert!(conflicts.len() >= 2 && conflicts.iter().all(|&i| i > folds[0] && i < folds[1]), "{conflicts:?}");
    // with H = 15 the monodromy about the orbits before the lower fold (LP test in (−0.1, 0))
    // has the real multiplier beyond +1 that the determinant counts: the contradiction at H = 7
    // is the truncated orbit's
    let hb15 = Hb::new(&model, 15, 64, 1);
    let b15 = continue_branch(&hb15, &frc_options(&o, StabilityMethod::Off), Start::Rest, &mut |_| true).expect("branch H = 15");
    let f15 = lps(&b15);
    assert_eq!(f15.len(), 2);
    let lower = b15.points[f15[1]].big_omega;
    assert!((lower - 0.3490319).abs() < 1e-6, "H = 15 lower fold at {lower}");
    // (measured: 1.01746 at LP test −0.068, 1.00595 at −0.016; Hill's method about the H = 7
    // orbits at the same LP tests: 1.0174, 1.0060)
    let before: Vec<usize> = (f15[0] + 1..f15[1]).filter(|&i| (-0.1..0.0).contains(&b15.points[i].tangent[hb15.dim()]) && b15.points[i].big_omega - lower < 5e-4).collect();
    assert!(!before.is_empty());
    for i in before {
        let p = &b15.points[i];
        let e = hb15.eval(&p.z, p.big_omega, p.lambda, Want::default()).unwrap();
        let orb = OrbitView { h: 15, q: &p.z, u: &e.u, big_omega: p.big_omega, lambda: p.lambda, nu: 1 };
        let m = level_multipliers(&model, &orb, &mo, 4096).unwrap();
        let top = m.iter().map(|r| r.norm()).fold(0.0, f64::max);
        println!("H = 15, Ω {:.7} (LP test {:+.3e}): max|ρ| {top:.5} at 4096 steps", p.big_omega, p.tangent[hb15.dim()]);
        assert!(odd_beyond_one(&m) && top > 1.005, "H = 15 at Ω {}: {:?}", p.big_omega, largest(&m));
        assert!(!count_conflict(&m, det_sign(&hb15, &p.z, p.big_omega, p.lambda)));
    }
}

fn largest(m: &[Complex<f64>]) -> Vec<Complex<f64>> {
    let mut v = m.to_vec();
    v.sort_by(|a, b| b.norm().total_cmp(&a.norm()));
    v.truncate(4);
    v
}

const DUF: ForcedDuffing = ForcedDuffing { omega: 1.0, c: 0.05, k3: 1.0 };
const DUF_LAMBDA: f64 = 0.1;

fn duffing_options(steps: usize) -> BranchOptions {
    BranchOptions {
        free: Free::Omega { lambda: DUF_LAMBDA },
        range: [0.5, 2.0],
        from_max: false,
        h_max: 0.05,
        max_steps: 2000,
        stability: StabilityMethod::Monodromy(MonodromyOptions { steps, ..Default::default() }),
        detect_pd: false,
        max_amplitude: 100.0,
        tol: 1e-10,
        stop_at_pd: false,
    }
}

#[test]
fn duffing_middle_branch_is_never_stable() {
    // H = 1: the points on the middle root of the single-harmonic cubic
    let hb = Hb::new(&DUF, 1, 16, 1);
    let b = continue_branch(&hb, &duffing_options(128), Start::Rest, &mut |_| true).expect("branch");
    let conflicts = check_counts(&hb, &b);
    let mut middle = [0usize; 3];
    for p in &b.points {
        let a = p.z[1].hypot(p.z[2]);
        let roots = DUF.single_harmonic_amplitudes(DUF_LAMBDA, p.big_omega);
        let k = (0..roots.len()).min_by(|&i, &j| (roots[i] - a).abs().total_cmp(&(roots[j] - a).abs())).unwrap();
        if roots.len() == 3 && k == 1 {
            assert_ne!(p.verdict, Some(Verdict::Stable), "H = 1 middle branch at Ω {}: {:?}", p.big_omega, p.multipliers);
            middle[if p.verdict == Some(Verdict::Unstable) { 0 } else { 1 }] += 1;
        }
    }
    println!("H = 1: {} points, middle branch unstable / undecided {:?}, contradicted {:?}", b.points.len(), &middle[..2], conflicts);
    assert!(middle[0] >= 5 && middle[1] >= 5 && conflicts.len() >= 5, "{middle:?} {conflicts:?}");
    // H = 7 (the exact orbit to ~1e−9), 512 steps (as in tests/harmonic_samples.rs): the
    // counts agree wherever decided, and the points between the folds are never stable
    let hb7 = Hb::new(&DUF, 7, 64, 1);
    let b7 = continue_branch(&hb7, &duffing_options(512), Start::Rest, &mut |_| true).expect("branch");
    let c7 = check_counts(&hb7, &b7);
    let f7 = lps(&b7);
    assert_eq!(f7.len(), 2);
    let mut n = 0;
    for p in &b7.points[f7[0] + 1..f7[1]] {
        assert_ne!(p.verdict, Some(Verdict::Stable), "H = 7 middle branch at Ω {}", p.big_omega);
        n += 1;
    }
    println!("H = 7: {} points, {n} between the folds, contradicted {c7:?}", b7.points.len());
    assert!(n >= 10 && c7.is_empty(), "{n} {c7:?}");
}
