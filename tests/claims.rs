#![cfg(not(target_arch = "wasm32"))]
//! The paper-claims table (issue 14, `src/claims.rs`): each claim against the library function
//! it summarizes, the Fig. 6 margin against a root count of eq. (33), and the recalibrated case.

use roller_battery::api::{self, internal_resonance, primary_resonance, Basis, ExcitedMode, InternalOptions, ModalForcesOptions, PrimaryOptions};
use roller_battery::claims::{multistability_margin, paper_claims, Claim, LAMBDA_PAPER, OMEGA_MULTISTABLE};
use roller_battery::model::case_study::{case_study, case_study_joint_fit, case_study_recalibrated};
use roller_battery::perturbation::primary::Modulation;

fn get<'a>(c: &'a [Claim], id: &str) -> &'a Claim {
    c.iter().find(|c| c.id == id).unwrap_or_else(|| panic!("claim {id}"))
}

/// The margin's sign is multistability: three roots of eq. (33) at σ (bisection, independent).
#[test]
fn fig6_margin_sign_is_the_root_count_of_eq_33() {
    let mut agree = 0;
    for i in 0..30 {
        for j in 0..30 {
            for &sigma in &[-0.02, -0.007, -0.002, 0.004] {
                let md = Modulation { omega: 0.37, gamma: -0.057, damping: 1e-4 * 1.3f64.powi(i), force: 1e-6 * 1.45f64.powi(j) };
                let three = md.amplitudes_at(sigma).len() == 3;
                let m = multistability_margin(&md, sigma);
                assert_eq!(m >= 0.0, three, "C {:e} F {:e} σ {sigma}: margin {m}, roots {:?}", md.damping, md.force, md.amplitudes_at(sigma));
                agree += 1;
            }
        }
    }
    assert_eq!(agree, 3600);
}

#[test]
fn claims_of_the_joint_fit_are_the_library_s_numbers() {
    let p = case_study_joint_fit();
    assert_eq!(p, case_study(), "the default is the joint fit");
    let c = paper_claims(&p, false).unwrap();
    // Fig. 6: the folds of primaryResonance bracket 0.3623
    let pr = primary_resonance(&p, &PrimaryOptions { mode: 1, lambda: LAMBDA_PAPER, force_kn: None, profile_mm: None, xi: 1.0, sigma: [-0.1, 0.1], n: 400, basis: Basis::Full, outputs: false }).unwrap();
    let f: Vec<f64> = pr.folds.iter().map(|f| f.big_omega).collect();
    let inside = f.len() == 2 && f[0].min(f[1]) < OMEGA_MULTISTABLE && OMEGA_MULTISTABLE < f[0].max(f[1]);
    assert_eq!(get(&c, "fig6").holds, inside);
    assert!(inside);
    // Fig. 11c: λ* of the saturation closed form, as internalResonance reports it
    let r = internal_resonance(&p, &InternalOptions { excited: ExcitedMode::N, sigma2: Some(0.0), sigma1: Some(0.0), lambda: None, lambda_range: [1e-6, 1.0], ..InternalOptions::default() }).unwrap();
    let ls = r.saturation.unwrap().lambda_star;
    assert_eq!(get(&c, "fig11c").value, Some(ls));
    assert!(!get(&c, "fig11c").holds && ls < 1e-4, "the issue's λ* = 3.47e−5: {ls:e}");
    // Figs. 11b/12b: D and B outside (not found) for the joint fit
    assert!(!get(&c, "fig11b").holds && !get(&c, "fig12b").holds);
    // Table 1 and 2 as the calibration reports them
    let t1 = roller_battery::calibration::table1_report(&p).unwrap();
    assert_eq!(get(&c, "table1").value, Some(t1.max_rel_error));
    assert!(get(&c, "table1").holds && get(&c, "table2").holds && !get(&c, "fig5").holds);
    assert_eq!(get(&c, "fig5").value, Some(21.0));
    for c in &c {
        assert_eq!(c.holds, c.margin >= 0.0, "{}", c.id);
    }
}

/// The recalibrated case (travelling load, L_per = 0.0776 m, damping ×6.2): every claim but the
/// Fig. 5 signs holds; the in-phase load on the same set loses Figs. 11b, 11c, 12b.
#[test]
fn recalibrated_case_holds_every_figure_claim() {
    let p = case_study_recalibrated();
    let c = paper_claims(&p, false).unwrap();
    let failing: Vec<&str> = c.iter().filter(|c| !c.holds).map(|c| c.id).collect();
    println!("{:#?}", c.iter().map(|c| (c.id, c.margin, &c.ours)).collect::<Vec<_>>());
    assert_eq!(failing, vec!["fig5"]);
    assert!(get(&c, "fig11c").value.unwrap() > 1.5 * LAMBDA_PAPER, "λ* with a margin");
    let mut q = p.clone();
    q.l_per = 0.0;
    let c0 = paper_claims(&q, false).unwrap();
    for id in ["fig11c", "fig11b", "fig12b"] {
        assert!(!get(&c0, id).holds, "{id} in phase");
    }
}

#[test]
fn modal_forces_api_ranges_and_errors() {
    let p = case_study_recalibrated();
    let r = api::modal_forces(&p, &ModalForcesOptions { modes: Some(vec![1, 2, 3]), tolerance: 2e-4 }).unwrap();
    assert_eq!(r.load, "travelling");
    for m in &r.modes {
        assert!(m.range[0] <= m.modulus && m.modulus <= m.range[1] && m.range[1] <= m.aligned);
    }
    // the rocking mode's force hangs on tenths of a millimetre
    let f1 = &r.modes[0];
    assert!(f1.range[1] / f1.range[0] > 1.5, "{:?}", f1.range);
    let z = api::modal_forces(&p, &ModalForcesOptions { modes: Some(vec![1]), tolerance: 0.0 }).unwrap();
    // zero tolerance: the nominal |Σ c_i e^{−iφ_i}| (a sum over rollers, equal to ψᵀf0's modulus to round-off)
    let m0 = &z.modes[0];
    assert!(m0.range[0] == m0.range[1] && (m0.range[0] - m0.modulus).abs() < 1e-13 * m0.modulus, "{:?} vs {}", m0.range, m0.modulus);
    let e = api::modal_forces(&p, &ModalForcesOptions { modes: None, tolerance: 0.5 }).err().unwrap().to_string();
    assert!(e.starts_with("options.tolerance: must lie in [0, 0.1] m"), "{e}");
    let inphase = api::modal_forces(&case_study(), &ModalForcesOptions::default()).unwrap();
    assert_eq!(inphase.load, "inPhase");
    assert!((inphase.modes[0].re - -1.2168e-2).abs() < 1e-5 && inphase.modes[0].im == 0.0);
}

/// The exact-FRC claim is about the paper's equations (bilateral, no end stops): under `contact:
/// "unilateral"` or with the stops on it is the paper's one (fuzz cases 4071 and 3328 of seed
/// 20251215 ran the other laws here for 197 s and over 30 s before).
#[test]
fn exact_claim_is_evaluated_under_the_bilateral_law() {
    let p = roller_battery::model::Params::default();
    let t = std::time::Instant::now();
    let a = paper_claims(&p, true).unwrap();
    let ca = get(&a, "fig6Exact");
    assert!(ca.value.is_some(), "{}", ca.ours);
    for q in [
        roller_battery::model::Params { contact: roller_battery::model::params::ContactLaw::Unilateral, ..p.clone() },
        roller_battery::model::Params { stops: roller_battery::model::params::Stops::on(), ..p.clone() },
    ] {
        let b = paper_claims(&q, true).unwrap();
        let cb = get(&b, "fig6Exact");
        assert_eq!(ca.ours, cb.ours);
        assert_eq!(ca.value, cb.value);
    }
    eprintln!("both exact claims in {:.1} s", t.elapsed().as_secs_f64());
}
