//! The case studies (`case_studies()`): ids unique, the default first, and each reproduces what
//! its `reproduces` line says, measured here (Table 1 of the paper, Table 2 signs).
use roller_battery::calibration::{table1_report, table2_report, TABLE1};
use roller_battery::model::case_study::{case_studies, case_study, table1_exact};
use roller_battery::model::Params;

#[test]
fn the_list_starts_with_the_default_and_ids_are_unique() {
    let cs = case_studies();
    assert_eq!(cs[0].id, "joint-fit");
    assert_eq!(cs[0].params, Params::default());
    let mut ids: Vec<_> = cs.iter().map(|c| c.id).collect();
    ids.sort();
    ids.dedup();
    assert_eq!(ids.len(), cs.len());
    for c in &cs {
        assert!(!c.name.is_empty() && !c.reproduces.is_empty() && !c.gives_up.is_empty(), "{}", c.id);
        c.params.validate().unwrap_or_else(|e| panic!("{}: {e:?}", c.id));
    }
}

#[test]
fn table1_exact_reproduces_table1_within_1_3e8() {
    let r = table1_report(&table1_exact()).unwrap();
    for s in 0..8 {
        assert!(r.rel_error[s].abs() <= 1.3e-8, "omega{} = {} vs {} (rel {:e})", s + 1, r.omega[s], TABLE1[s], r.rel_error[s]);
    }
    // σ2 = ω3 − 2ω1 of the paper's 2:1 pair (SPEC §4: −0.018)
    assert!((r.omega[2] - 2.0 * r.omega[0] + 0.018).abs() < 1e-4, "sigma2 = {}", r.omega[2] - 2.0 * r.omega[0]);
    // and what it gives up: the one-mode Γ of mode 1 is hardening (Table 2: −8.58e−3)
    let t2 = table2_report(&table1_exact()).unwrap();
    assert!(t2.gamma[0].all > 0.0, "one-mode Gamma1 = {}", t2.gamma[0].all);
    assert!(t2.gamma_full[0] < 0.0, "full-basis Gamma1 = {}", t2.gamma_full[0]);
}

#[test]
fn joint_fit_is_within_its_stated_residuals() {
    let r = table1_report(&case_study()).unwrap();
    let worst = r.rel_error.iter().fold(0.0f64, |m, e| m.max(e.abs()));
    assert!(worst <= 0.0183, "Table 1 worst {worst}");
    assert!(worst > 1e-3, "the joint fit is not Table-1 exact ({worst})");
    let t2 = table2_report(&case_study()).unwrap();
    for k in 0..4 {
        assert!(t2.gamma[k].all < 0.0, "Gamma{} softening", k + 1);
    }
}

#[test]
fn the_worked_case_gives_up_what_its_line_says() {
    // "radiating ends damp modes 1, 2 and 4 to 5–13 % and move mode 1 from 5.9 to 3.6 Hz"
    let c = case_studies().into_iter().find(|c| c.id == "service-6ms").unwrap();
    let m = roller_battery::api::modal(&c.params).unwrap();
    let m0 = roller_battery::api::modal(&case_study()).unwrap();
    assert!((m0.freq_hz[0] - 5.9).abs() < 0.05, "fixed f1 = {}", m0.freq_hz[0]);
    assert!((m.freq_hz_damped[0].unwrap() - 3.6).abs() < 0.05, "radiating f1 = {:?}", m.freq_hz_damped[0]);
    for s in [0, 1, 3] {
        let z = m.damping_ratio_exact[s].unwrap();
        assert!((0.045..=0.135).contains(&z), "mode {}: ζ = {z}", s + 1);
    }
    let sv = c.service.unwrap();
    assert_eq!((sv.force_kn, sv.speed_ms), (1.0, 6.0));
}
