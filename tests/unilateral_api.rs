//! periodicResponse under `params.contact: "unilateral"` (issue 23): the unilateral harmonic
//! balance (src/harmonic/battery_unilateral.rs) behind the same export; below lift-off it
//! returns the bilateral branch.
#![cfg(not(target_arch = "wasm32"))]

use roller_battery::api::{periodic_response, PeriodicOptions};
use roller_battery::model::params::ContactLaw;
use roller_battery::model::Params;

#[test]
fn unilateral_below_lift_off_equals_bilateral() {
    // λ = 4e−4: below the first lift-off (λ = 6.6e−4 at the mode-1 peak), the rope stays on
    // every roller over the whole window; the same discretization for both laws
    let o = PeriodicOptions { lambda: 4e-4, omega: [0.33, 0.37], harmonics: Some(5), samples: Some(32), max_steps: 400, subharmonic: 1, frames_at: Some(0.35), frame_samples: 4, convergence: false, compare: false, ..PeriodicOptions::default() };
    let run = |law: ContactLaw| {
        let mut p = Params::default();
        p.contact = law;
        let t = std::time::Instant::now();
        let r = periodic_response(&p, &o, &mut |_| true).expect("periodic response");
        println!("{law:?}: {} points, stop {:?}, {:.2} s, specials {:?}", r.branches[0].big_omega.len(), r.branches[0].stop, t.elapsed().as_secs_f64(), r.special_points.iter().map(|s| (s.kind, s.big_omega)).collect::<Vec<_>>());
        r
    };
    let (bi, un) = (run(ContactLaw::Bilateral), run(ContactLaw::Unilateral));
    let (b, u) = (&bi.branches[0], &un.branches[0]);
    // the two models have different unknowns (7 angles, or 19 coordinates), so their
    // continuations take different steps: compared where both solve at the same Ω, the ends
    // of the window and the states at Ω = 0.35 (Newton at fixed Ω)
    assert_eq!((b.stop, u.stop), (roller_battery::continuation::problem::ArcStop::RangeEnd, roller_battery::continuation::problem::ArcStop::RangeEnd));
    let amax = b.amplitude.iter().copied().fold(0.0, f64::max);
    let rel = |x: f64, y: f64| (x - y).abs() / amax;
    let ends = [rel(b.amplitude[0], u.amplitude[0]), rel(*b.amplitude.last().unwrap(), *u.amplitude.last().unwrap())];
    assert_eq!((b.big_omega[0], *b.big_omega.last().unwrap()), (u.big_omega[0], *u.big_omega.last().unwrap()));
    assert_eq!(bi.states.len(), un.states.len());
    assert!(!bi.states.is_empty());
    let mut worst = ends[0].max(ends[1]);
    for (x, y) in bi.states.iter().zip(&un.states) {
        worst = worst.max(rel(x.amplitude, y.amplitude));
        assert_eq!(x.stable, y.stable);
    }
    println!("largest amplitude difference / max amplitude: {worst:.1e} (ends {ends:?}, {} states at Ω 0.35)", bi.states.len());
    assert!(worst < 1e-10, "{worst:e}");
    assert_eq!(b.stable.first(), u.stable.first());
    // no grazing point: the rope stays on the rollers
    assert!(un.special_points.iter().all(|s| s.roller.is_none()));
    assert_eq!(bi.special_points.len(), un.special_points.len());
}

#[test]
fn lift_off_and_landing_points_carry_their_roller() {
    // the paper's load on the lower branch: the contact force of roller P7 dips below zero over
    // Ω ∈ (0.333239, 0.333704) (docs/VALIDATION.md, the bilateral orbit's margin located by
    // locate_lift_off at H = 7 and H = 21 alike)
    let o = PeriodicOptions { harmonics: Some(7), samples: Some(64), omega: [0.330, 0.337], subharmonic: 1, convergence: false, compare: false, ..PeriodicOptions::default() };
    let mut p = Params::default();
    p.contact = ContactLaw::Unilateral;
    let t = std::time::Instant::now();
    let r = periodic_response(&p, &o, &mut |_| true).expect("periodic response");
    let b = &r.branches[0];
    println!("{} points, stop {:?}, {:.2} s; special {:?}; notes {:?}", b.big_omega.len(), b.stop, t.elapsed().as_secs_f64(), r.special_points.iter().map(|s| (s.kind, s.big_omega, s.roller)).collect::<Vec<_>>(), r.notes);
    assert_eq!(b.stop, roller_battery::continuation::problem::ArcStop::RangeEnd);
    let of = |k: &str| r.special_points.iter().filter(|s| format!("{:?}", s.kind) == k).map(|s| (s.big_omega, s.roller)).collect::<Vec<_>>();
    let (lift, land) = (of("LiftOff"), of("Landing"));
    assert_eq!(lift.len(), 1, "{lift:?}");
    assert_eq!(land.len(), 1, "{land:?}");
    assert_eq!((lift[0].1, land[0].1), (Some(7), Some(7)));
    assert!((lift[0].0 - 0.333239).abs() < 2e-6 && (land[0].0 - 0.333704).abs() < 2e-6, "{lift:?} {land:?}");
    // the verdicts there: decided points on both sides
    assert!(b.stable.iter().filter(|s| s.is_some()).count() >= 3);
}
