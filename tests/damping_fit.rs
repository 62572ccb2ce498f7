//! Damping as engineers give it (issue 25): `fitDamping` fits the nine dashpot groups to modal
//! damping ratios ζ_1..ζ_k [%] (non-negative least squares on the projection ψᵀCψ/(2ω),
//! `crate::modal::damping_fit`). The fitted dashpots, put back into the parameters, give
//! `modal()` the ratios asked for; what cannot be met (below the radiation of radiating ends) is
//! reported as a misfit, not hidden.
#![cfg(not(target_arch = "wasm32"))]

use roller_battery::api::{fit_damping, modal, FitDampingOptions};
use roller_battery::modal::damping_fit::nnls;
use roller_battery::model::params::CableEnds;
use roller_battery::model::Params;
use nalgebra::{DMatrix, DVector};

#[test]
fn the_fitted_dashpots_give_modal_the_ratios_asked_for() {
    let p = Params::default();
    let want = [0.5, 0.8, 1.0, 2.0];
    let r = fit_damping(&p, &FitDampingOptions { ratios_pct: want.to_vec() }).unwrap();
    eprintln!("fixed ends: target {:?}, achieved {:?}, exact {:?}, damping {:?}", r.target_pct, r.achieved_pct, r.exact_pct, r.damping);
    let mut q = p.clone();
    q.damping = r.damping.clone();
    let m = modal(&q).unwrap();
    for (s, w) in want.iter().enumerate() {
        // modal() computes the same projection independently of the fit
        assert!((100.0 * m.damping_ratio[s] - r.achieved_pct[s]).abs() < 1e-9 * w);
        assert!((r.achieved_pct[s] - w).abs() < 1e-6 * w, "mode {}: {} % for {w} %", s + 1, r.achieved_pct[s]);
        let ex = r.exact_pct[s].unwrap();
        assert!((ex - 100.0 * m.damping_ratio_exact[s].unwrap()).abs() < 1e-9);
    }
    assert!(r.worst_relative < 1e-6);
}

#[test]
fn radiating_ends_set_a_floor_the_fit_reports() {
    let mut p = Params::default();
    p.cable_ends = CableEnds::Radiating;
    let m0 = modal(&p).unwrap();
    // mode 1 radiates about 13 %: 1 % cannot be met with non-negative dashpots
    assert!(m0.radiation_damping_ratio[0] > 0.05);
    let r = fit_damping(&p, &FitDampingOptions { ratios_pct: vec![1.0, 12.0] }).unwrap();
    eprintln!("radiating: target {:?}, achieved {:?}, exact {:?}, worst {:.3}", r.target_pct, r.achieved_pct, r.exact_pct, r.worst_relative);
    assert!(r.achieved_pct[0] >= 100.0 * m0.radiation_damping_ratio[0] - 1e-9);
    assert!(r.worst_relative > 1.0, "the misfit is reported");
    assert!(r.note.contains("Radiating ends"));
}

#[test]
fn nnls_matches_a_known_solution_with_an_active_bound() {
    // min ‖A x − b‖, x ≥ 0: the unconstrained optimum has x1 < 0, the constrained one x1 = 0
    let a = DMatrix::from_row_slice(3, 2, &[1.0, 0.0, 0.0, 1.0, 1.0, 1.0]);
    let b = DVector::from_vec(vec![-1.0, 2.0, 1.0]);
    let (x, _) = nnls(&a, &b, 10).unwrap();
    // with x1 = 0: min (x2 − 2)² + (x2 − 1)² → x2 = 1.5
    assert!(x[0] == 0.0 && (x[1] - 1.5).abs() < 1e-12, "{x}");
}
