//! periodicResponse's harmonics H and samples N under the unilateral law (issue 23, branch
//! `hbconv`): their ranges per contact law, and the convergence report (H against H + ΔH, N
//! against 2N, on the amplitude and the smallest contact force).
#![cfg(not(target_arch = "wasm32"))]

use roller_battery::api::{periodic_response, PeriodicOptions};
use roller_battery::model::params::ContactLaw;
use roller_battery::model::Params;

fn params(law: ContactLaw) -> Params {
    let mut p = Params::default();
    p.contact = law;
    p
}

#[test]
fn harmonics_and_samples_ranges_follow_the_law() {
    let err = |law: ContactLaw, h: Option<usize>, n: Option<usize>| {
        let o = PeriodicOptions { harmonics: h, samples: n, ..PeriodicOptions::default() };
        match periodic_response(&params(law), &o, &mut |_| true) {
            Err(e) => (e.field.clone(), e.message.clone()),
            Ok(_) => panic!("accepted H {h:?} N {n:?} under {law:?}"),
        }
    };
    let (f, m) = err(ContactLaw::Unilateral, Some(41), None);
    assert_eq!(f, "options.harmonics");
    assert!(m.contains("[1, 40]") && m.contains("unilateral") && m.contains("41"), "{m}");
    let (f, m) = err(ContactLaw::Bilateral, Some(26), None);
    assert_eq!(f, "options.harmonics");
    assert!(m.contains("[1, 25]") && m.contains("bilateral"), "{m}");
    let (f, m) = err(ContactLaw::Unilateral, Some(0), None);
    assert_eq!(f, "options.harmonics", "{m}");
    let (f, m) = err(ContactLaw::Unilateral, Some(21), Some(4097));
    assert_eq!(f, "options.samples");
    assert!(m.contains("[44, 4096]") && m.contains("4097"), "{m}");
    let (f, m) = err(ContactLaw::Unilateral, Some(40), Some(81));
    assert_eq!(f, "options.samples");
    assert!(m.contains("[82, 4096]"), "{m}");
    let (f, m) = err(ContactLaw::Bilateral, Some(7), Some(1024));
    assert_eq!(f, "options.samples");
    assert!(m.contains("[16, 512]") && m.contains("bilateral"), "{m}");
}

#[test]
fn unilateral_convergence_report_on_the_lift_off_dip() {
    // the paper's load on the lower branch, where roller P7 lifts off over Ω ∈ (0.333239,
    // 0.333704) (tests/unilateral_api.rs); a coarse discretization so that the test is fast
    let o = PeriodicOptions { harmonics: Some(7), samples: Some(128), omega: [0.330, 0.337], subharmonic: 1, stability: false, compare: false, ..PeriodicOptions::default() };
    let t = std::time::Instant::now();
    let r = periodic_response(&params(ContactLaw::Unilateral), &o, &mut |_| true).expect("periodic response");
    let c = r.convergence.as_ref().expect("convergence report");
    let u = c.unilateral.as_ref().expect("the unilateral report");
    println!("{:.1} s, {} points; {u:#?}", t.elapsed().as_secs_f64(), r.branches[0].big_omega.len());
    assert_eq!(u.harmonics_step, 10);
    assert_eq!(u.tolerance, 5e-3);
    assert_eq!(u.points[0].point, "largestAmplitude");
    assert_eq!(u.points[0].index, c.index);
    let b = &r.branches[0];
    for pc in &u.points {
        assert_eq!(pc.harmonics, [7, 17, 7]);
        assert_eq!(pc.samples, [128, 128, 256]);
        let a = pc.amplitude.map(|v| v.expect("re-solved"));
        let f = pc.min_force_kn.map(|v| v.expect("re-solved"));
        // the first run is the branch's own discretization: the branch's point again
        assert!((a[0] - b.amplitude[pc.index]).abs() <= 1e-6 * a[0], "{a:?} against {}", b.amplitude[pc.index]);
        assert!(a.iter().chain(&f).all(|v| v.is_finite()));
        let changes = [pc.amplitude_change_h, pc.amplitude_change_n, pc.min_force_change_h, pc.min_force_change_n].map(|v| v.expect("a change"));
        assert!(((a[1] - a[0]).abs() / a[0] - changes[0]).abs() < 1e-12);
        assert_eq!(pc.converged, changes.iter().all(|&v| v <= 5e-3));
        assert!((1..=8).contains(&pc.roller));
    }
    // a point with contact loss lies inside the dip (its smallest unclipped force < 0)
    let loss: Vec<_> = u.points.iter().filter(|p| p.point == "contactLoss").collect();
    assert_eq!(loss.len(), 1, "{u:#?}");
    assert!(loss[0].min_force_kn[0].unwrap() < 0.0 && loss[0].roller == 7, "{:?}", loss[0]);
    assert!((0.333239..0.333704).contains(&loss[0].big_omega), "{}", loss[0].big_omega);
    assert_eq!(u.converged, u.points.iter().all(|p| p.converged));
    // the per-point contact events: at the contact-loss point roller P7 leaves the rope over
    // part of the period; its largest gap is the unclipped smallest force over the lining's
    // stiffness (-N/k_7), sampled at 512 instants against the AFT's 128 refined by a parabola
    let c7 = &b.contact;
    let i = loss[0].index;
    let k7 = Params::default().contact_stiffness[6];
    let gap = -loss[0].min_force_kn[0].unwrap() * 1e3 / k7 * 1e3;
    println!("point {i}: fraction {:?}, gap {:?} mm (from the smallest force {gap:.4e}), landing {:?} kN, min {} kN at P{}", c7.contact_fraction[i], c7.max_gap_mm[i], c7.landing_force_kn[i], c7.min_force_kn[i], c7.min_force_roller[i]);
    assert!(c7.contact_fraction[i][6] < 1.0 && c7.contact_fraction[i][6] > 0.5);
    assert!((c7.max_gap_mm[i][6] - gap).abs() < 0.02 * gap, "{} against {gap}", c7.max_gap_mm[i][6]);
    assert!(c7.landing_force_kn[i][6] > 0.0);
    assert_eq!((c7.min_force_kn[i], c7.min_force_roller[i]), (0.0, 7));
    // every point: in contact (fraction 1, no gap, no landing) exactly where the smallest force is > 0
    for j in 0..b.big_omega.len() {
        let lifted = c7.max_gap_mm[j].iter().any(|&g| g > 0.0);
        assert_eq!(lifted, c7.contact_fraction[j].iter().any(|&f| f < 1.0), "point {j}");
        if c7.min_force_kn[j] > 1e-9 {
            assert!(!lifted && c7.landing_force_kn[j].iter().all(|&f| f == 0.0), "point {j}");
        }
        assert!(c7.contact_fraction[j].iter().chain(&c7.max_gap_mm[j]).chain(&c7.landing_force_kn[j]).all(|v| v.is_finite()));
    }
    // the bilateral law: the H + 2 check only
    let rb = periodic_response(&params(ContactLaw::Bilateral), &o, &mut |_| true).expect("bilateral");
    assert!(rb.convergence.expect("check").unilateral.is_none());
}
