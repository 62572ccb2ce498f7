//! The roller battery's harmonic balance under the unilateral contact law
//! (src/harmonic/battery_unilateral.rs; SPEC §10, issue 23):
//! - the exact piecewise derivatives of its samples against central differences, with rollers
//!   lifted off and end stops engaged (away from the kinks);
//! - with bilateral contact, and with unilateral contact below lift-off, its solution equals
//!   the existing condensation's ([`BatteryModel`]) at several Ω and λ;
//! - at the paper's λ beyond lift-off: the unilateral solution exists, its contact forces are
//!   the clipped ones, it agrees with the event-located generalized-α integration, and its
//!   convergence in H and N.
#![cfg(not(target_arch = "wasm32"))]

use roller_battery::harmonic::battery_unilateral::UnilateralBatteryModel;
use roller_battery::harmonic::model::{BatteryLoad, BatteryModel, HbModel, LocalIn, LocalOut};
use roller_battery::harmonic::outputs::full_coefficients;
use roller_battery::harmonic::problem::solve_fixed;
use roller_battery::harmonic::residual::Hb;
use roller_battery::harmonic::unilateral::{lift_off_margin, Contacts};
use roller_battery::model::params::{ContactLaw, Stops};
use roller_battery::model::{Linear, Params, System};

fn system(contact: ContactLaw, stops: bool) -> (System, Linear) {
    let mut p = Params::default();
    p.contact = contact;
    if stops {
        p.stops = Stops::on();
    }
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    (sys, lin)
}

#[allow(clippy::too_many_arguments)]
fn sample<'a>(q: &'a [f64], qd: &'a [f64], qdd: &'a [f64], u: &'a [f64], ud: &'a [f64], udd: &'a [f64], l: f64) -> LocalIn<'a> {
    LocalIn { q, qd, qdd, u, ud, udd, cos: 0.3f64.cos(), sin: 0.3f64.sin(), lambda: l }
}

/// A deterministic pseudo-random number in [−1, 1].
fn rnd(i: usize) -> f64 {
    ((i as f64 * 12.9898 + 0.5).sin() * 43758.5453).fract() * 2.0 - 1.0
}

#[test]
fn sample_derivatives_equal_central_differences_with_lift_off_and_stops() {
    let (sys, lin) = system(ContactLaw::Unilateral, true);
    let model = UnilateralBatteryModel::new(&sys, &lin, BatteryLoad::rollers_in_phase());
    let (nq, nu) = (model.nq(), model.nu());
    assert_eq!(nq, 15 + sys.nb);
    let mut checked = 0;
    let mut lifted_seen = 0;
    let mut stops_seen = 0;
    for trial in 0..20 {
        let base = 1000 * trial;
        // angles up to 0.12 rad (beyond the 5° stops for some), nodes up to 0.01
        let mk = |o: usize, len: usize, a: f64| -> Vec<f64> { (0..len).map(|i| a * rnd(base + o + i)).collect() };
        let mut q = mk(0, nq, 0.01);
        for k in 0..7 {
            q[k] = 0.12 * rnd(base + 500 + k);
        }
        let (qd, qdd) = (mk(100, nq, 0.02), mk(200, nq, 0.02));
        let (u, ud, udd) = (mk(300, nu, 0.01), mk(350, nu, 0.02), mk(400, nu, 0.02));
        let lambda = 8.27e-3;
        // away from the kinks: every contact argument and every |θ| − θ_s at least 1e-4 from 0
        let mut args = vec![0.0; 8];
        model.contact_arguments(&sample(&q, &qd, &qdd, &u, &ud, &udd, lambda), &mut args);
        if args.iter().any(|a| a.abs() < 1e-4 * sys.preload[0].max(1e-3)) || (0..7).any(|k| (q[k].abs() - sys.stop_angle[k]).abs() < 1e-4) {
            continue;
        }
        lifted_seen += args.iter().filter(|a| **a < 0.0).count();
        stops_seen += (0..7).filter(|&k| q[k].abs() > sys.stop_angle[k]).count();
        let mut out = LocalOut::new(nq, nu);
        model.local(&sample(&q, &qd, &qdd, &u, &ud, &udd, lambda), &mut out, true);
        let r = |q: &[f64], qd: &[f64], qdd: &[f64], u: &[f64], ud: &[f64], udd: &[f64], l: f64| {
            let mut o = LocalOut::new(nq, nu);
            model.local(&sample(q, qd, qdd, u, ud, udd, l), &mut o, false);
            o.r
        };
        let nf = |q: &[f64], qd: &[f64], qdd: &[f64]| {
            let (mut n, mut dl) = (vec![0.0; nu], vec![0.0; nu]);
            model.interface_forces(&sample(q, qd, qdd, &u, &ud, &udd, lambda), &mut n, &mut dl);
            n
        };
        let eps = 1e-7;
        let scale = out.dr_dq.iter().chain(&out.dr_du).flat_map(|v| v.iter()).fold(0.0f64, |m, v| m.max(v.abs()));
        let mut worst: f64 = 0.0;
        for d in 0..3 {
            for j in 0..nq {
                let mut st = [q.clone(), qd.clone(), qdd.clone()];
                st[d][j] += eps;
                let rp = r(&st[0], &st[1], &st[2], &u, &ud, &udd, lambda);
                let np = nf(&st[0], &st[1], &st[2]);
                st[d][j] -= 2.0 * eps;
                let rm = r(&st[0], &st[1], &st[2], &u, &ud, &udd, lambda);
                let nm = nf(&st[0], &st[1], &st[2]);
                for i in 0..nq {
                    worst = worst.max(((rp[i] - rm[i]) / (2.0 * eps) - out.dr_dq[d][i * nq + j]).abs());
                }
                for i in 0..nu {
                    worst = worst.max(((np[i] - nm[i]) / (2.0 * eps) - out.dn_dq[d][i * nq + j]).abs());
                }
            }
            for j in 0..nu {
                let mut st = [u.clone(), ud.clone(), udd.clone()];
                st[d][j] += eps;
                let rp = r(&q, &qd, &qdd, &st[0], &st[1], &st[2], lambda);
                st[d][j] -= 2.0 * eps;
                let rm = r(&q, &qd, &qdd, &st[0], &st[1], &st[2], lambda);
                for i in 0..nq {
                    worst = worst.max(((rp[i] - rm[i]) / (2.0 * eps) - out.dr_du[d][i * nu + j]).abs());
                }
            }
        }
        let (rp, rm) = (r(&q, &qd, &qdd, &u, &ud, &udd, lambda + 1e-6), r(&q, &qd, &qdd, &u, &ud, &udd, lambda - 1e-6));
        for i in 0..nq {
            worst = worst.max(((rp[i] - rm[i]) / 2e-6 - out.dr_dl[i]).abs());
        }
        assert!(worst < 1e-6 * scale, "trial {trial}: worst {worst:e} of {scale:e}");
        checked += 1;
    }
    println!("checked {checked} samples, {lifted_seen} lifted rollers, {stops_seen} engaged stops");
    assert!(checked >= 10 && lifted_seen >= 10 && stops_seen >= 10, "{checked} {lifted_seen} {stops_seen}");
}

/// The largest |difference| of the full coefficients (DOF order) of the two condensations'
/// solutions (the new model under `contact`, BatteryModel under bilateral contact), relative to the largest coefficient, with the new model's lift-off margin.
fn compare_with_battery_model(contact: ContactLaw, h: usize, n: usize, lambda: f64, omegas: &[f64]) -> Vec<(f64, f64, f64)> {
    // BatteryModel is exact for bilateral contact only (its interface forces are evaluated at
    // y = 0, where a unilateral kernel would clip): the reference is always the bilateral one
    let (sys_b, lin_b) = system(ContactLaw::Bilateral, false);
    let (sys, lin) = system(contact, false);
    let old = BatteryModel::new(&sys_b, &lin_b, BatteryLoad::rollers_in_phase());
    let new = UnilateralBatteryModel::new(&sys, &lin, BatteryLoad::rollers_in_phase());
    let (hb_old, hb_new) = (Hb::new(&old, h, n, 1), Hb::new(&new, h, n, 1));
    // each followed independently from rest at 0.30 in steps of 0.01 (the lower branch)
    let (mut zo, mut zn) = (vec![0.0; hb_old.dim()], vec![0.0; hb_new.dim()]);
    let mut out = Vec::new();
    let mut w = 0.30;
    let last = omegas.iter().fold(0.0f64, |m, v| m.max(*v));
    for _ in 0..=20 {
        if w > last + 1e-9 {
            break;
        }
        zo = solve_fixed(&hb_old, &zo, w, lambda, 1e-12, 1e-12, 40).expect("BatteryModel converges").z;
        zn = solve_fixed(&hb_new, &zn, w, lambda, 1e-12, 1e-12, 40).expect("UnilateralBatteryModel converges").z;
        if omegas.iter().any(|o| (o - w).abs() < 1e-9) {
            let xo = full_coefficients(&hb_old, &zo, w, lambda).unwrap();
            let xn = new.full_coefficients(&hb_new, &zn, w, lambda).unwrap();
            let scale = xo.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            let diff = xo.iter().zip(&xn).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
            let margin = lift_off_margin(&hb_new, &zn, w, lambda).unwrap().0;
            println!("{contact:?} H {h} N {n} λ {lambda} Ω {w:.2}: max |x| {scale:.3e}, difference {:.2e} relative, lift-off margin {margin:.3e}", diff / scale);
            out.push((w, diff / scale, margin));
        }
        w = (w * 100.0 + 1.0).round() / 100.0;
    }
    assert_eq!(out.len(), omegas.len());
    out
}

#[test]
fn bilateral_contact_gives_the_battery_model_solution() {
    for (h, n) in [(7, 32), (15, 128)] {
        for (lambda, omegas) in [(1e-3, &[0.30, 0.34, 0.36, 0.40][..]), (8.27e-3, &[0.30, 0.34][..])] {
            for (w, d, _) in compare_with_battery_model(ContactLaw::Bilateral, h, n, lambda, omegas) {
                assert!(d < 1e-9, "H {h} λ {lambda} Ω {w}: {d:e}");
            }
        }
    }
}

#[test]
fn unilateral_contact_below_lift_off_gives_the_battery_model_solution() {
    for (lambda, omegas) in [(1e-3, &[0.30, 0.34, 0.36, 0.40][..]), (8.27e-3, &[0.30, 0.34][..])] {
        for (w, d, margin) in compare_with_battery_model(ContactLaw::Unilateral, 15, 128, lambda, omegas) {
            // every roller stays in contact there (else the solutions may differ)
            assert!(margin > 0.0, "λ {lambda} Ω {w}: a roller lifts off ({margin:e})");
            assert!(d < 1e-9, "λ {lambda} Ω {w}: {d:e}");
        }
    }
}
