//! The calibration's targets and residuals (src/calibration.rs), used by `examples/calibrate.rs`.
#![cfg(not(target_arch = "wasm32"))]

use roller_battery::calibration::*;
use roller_battery::model::Params;

#[test]
fn log_distance_is_a_signed_log_ratio() {
    let t = -8.58e-3;
    assert_eq!(log_distance(t, t), 0.0);
    // on the target's side it is sign(Γ_p) ln(Γ/Γ_p), to 2e-3 from a factor 1/2 on
    for f in [0.5, 0.8, 1.25, 2.0, 10.0] {
        for t in [t, -t] {
            let l = log_distance(f * t, t);
            assert!((l - t.signum() * f64::ln(f)).abs() < 2e-3, "factor {f}: {l} vs {}", f64::ln(f));
        }
    }
    // the wrong sign is a finite distance, larger than any factor below 100 on the right side
    let wrong = log_distance(-t, t);
    assert!(wrong.is_finite() && wrong.abs() > log_distance(100.0 * t, t).abs() * 0.9);
    // monotone in Γ through zero
    let mut prev = f64::INFINITY;
    for k in -50..=50 {
        let l = log_distance(t * f64::from(k) / 10.0, t);
        assert!(l < prev);
        prev = l;
    }
}

#[test]
fn joint_residuals_follow_their_definition() {
    let p = Params::default();
    let t1 = table1_report(&p).unwrap();
    let t2 = table2_report(&p).unwrap();
    let w = JointWeights { table1: 3.0, table1_band: 0.0, table2: 2.0, table2_band: 0.0, signs: 0.3 };
    let r = joint_residuals(&p, &w).unwrap();
    assert_eq!(r.len(), JOINT_RESIDUALS);
    for s in 0..8 {
        assert!((r[s] - 3.0 * t1.rel_error[s]).abs() < 1e-15);
    }
    assert!((r[8] - 3.0 * (t1.sigma2 - SIGMA2) / TABLE1[0]).abs() < 1e-12);
    for k in 0..4 {
        let g = t2.gamma[k].all;
        assert!((r[13 + 4 * k] - 2.0 * log_distance(g, TABLE2_ALL[k])).abs() < 1e-9 * r[13 + 4 * k].abs().max(1.0));
    }
    // Table 1 only: the Table 2 entries are zero, the Table 1 entries unchanged by w2
    let r0 = joint_residuals(&p, &JointWeights { table2: 0.0, ..w }).unwrap();
    assert_eq!(r0.len(), JOINT_RESIDUALS);
    assert!(r0[13..].iter().all(|&x| x == 0.0));
    assert_eq!(r0[..13], r[..13]);
    // a dead band removes every Table 1 error smaller than itself, and only those
    let band = 1.5e-2;
    let rb = joint_residuals(&p, &JointWeights { table1_band: band, ..w }).unwrap();
    for s in 0..8 {
        let e = t1.rel_error[s];
        assert!((rb[s] - 3.0 * e.signum() * (e.abs() - band).max(0.0)).abs() < 1e-15);
    }
    assert!(rb[..8].iter().any(|&x| x == 0.0) && rb[..8].iter().any(|&x| x != 0.0));
    // bad parameters are an error naming the field, not a panic
    let mut bad = p.clone();
    bad.m_p[3] = 0.0;
    assert!(joint_residuals(&bad, &w).is_err());
}

#[test]
fn table2_report_is_consistent() {
    let t2 = table2_report(&Params::default()).unwrap();
    for k in 0..4 {
        assert!((t2.ratio[k] - t2.gamma[k].all / TABLE2_ALL[k]).abs() < 1e-12 * t2.ratio[k].abs());
        // the paper's split sums to its total within the cross terms of eq. (27)
        let sum = TABLE2_INERTIA[k] + TABLE2_VELOCITY[k] + TABLE2_STIFFNESS[k];
        assert!((sum - TABLE2_ALL[k]).abs() < 0.03 * TABLE2_ALL[k].abs());
    }
    // issue 3's bar for the committed joint fit: each one-mode Γ softening and within a factor
    // 2 of Table 2, the stiffness part dominant (≥ 10 × inertia); Table 1 within 2 %
    assert!(t2.worst_factor <= 2.0, "worst factor {}", t2.worst_factor);
    assert!(t2.split_signs_ok.iter().all(|&ok| ok), "{:?}", t2.gamma);
    for k in 0..4 {
        let g = &t2.gamma[k];
        assert!(g.all < 0.0 && g.stiffness < 0.0 && g.stiffness.abs() >= 10.0 * g.inertia.abs(), "mode {}: {g:?}", k + 1);
    }
    let t1 = table1_report(&Params::default()).unwrap();
    assert!(t1.max_rel_error <= 0.02 && (t1.sigma2 - SIGMA2).abs() < 1e-3, "{t1:?}");
    assert!(t1.min_roller_pitch >= MIN_ROLLER_PITCH - 1e-3, "{}", t1.min_roller_pitch);
}

#[test]
fn fit_variable_setters_round_trip() {
    let p = Params::default();
    for (k, family) in [fit_variables_joint(0.15), fit_variables_grouped(0.15), fit_variables()].into_iter().enumerate() {
        // writing back what is read changes nothing (the joint family holds the defaults;
        // the smaller families cannot represent their inner/outer contact stiffness ratio)
        let mut q = p.clone();
        if k > 0 {
            q.contact_stiffness = [q.contact_stiffness[0]; 8];
            q.h_p = [q.h_p[0]; 8];
            q.h_a = [q.h_a[0]; 4];
        }
        let p = q.clone();
        // read every variable first (later ones are ratios to what earlier ones write), then
        // write them back in order, as the calibration does
        let values: Vec<f64> = family.iter().map(|v| (v.get)(&q)).collect();
        for (v, &x) in family.iter().zip(&values) {
            (v.set)(&mut q, x);
        }
        for (a, b) in serde_json::to_value(&p).unwrap().as_object().unwrap().iter().zip(serde_json::to_value(&q).unwrap().as_object().unwrap()) {
            let (x, y) = (a.1.to_string(), b.1.to_string());
            if x != y {
                // equal up to rounding of the reconstructed sums
                let fx: Vec<f64> = serde_json::from_str(&format!("[{}]", x.trim_matches(|c| c == '[' || c == ']'))).unwrap_or_default();
                let fy: Vec<f64> = serde_json::from_str(&format!("[{}]", y.trim_matches(|c| c == '[' || c == ']'))).unwrap_or_default();
                assert!(fx.iter().zip(&fy).all(|(u, w)| (u - w).abs() <= 1e-12 * u.abs().max(1.0)), "{}: {x} vs {y}", a.0);
            }
        }
        // applied in order, each variable reads back the value written (inside its bounds)
        let mut q = p.clone();
        for v in &family {
            let x = v.lo + 0.37 * (v.hi - v.lo);
            (v.set)(&mut q, x);
            assert!(((v.get)(&q) - x).abs() <= 1e-12 * x.abs().max(1.0), "{}", v.name);
        }
    }
}
