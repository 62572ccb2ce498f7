//! What the unilateral battery with end stops does beyond lift-off at Ω = 0.35 (issue 26): the
//! periodicity verdict of the time sweep (Poincaré sections), the gap and landing force of the
//! event report against an independent computation from the trajectory, and the steady state
//! just past lift-off against the harmonic balance. Numbers in docs/VALIDATION.md
//! (`cargo run --release --example stops_steady_state`).

use roller_battery::integrator::poincare::PERIODIC_TOL;
use roller_battery::integrator::sweep::{time_sweep, ContactReport, Direction, SweepOptions};
use roller_battery::integrator::{GenAlpha, GenAlphaOptions};
use roller_battery::modal::modal_analysis;
use roller_battery::model::params::{ContactLaw, Stops};
use roller_battery::model::{Linear, Params, System};

const TAU: f64 = 2.0 * std::f64::consts::PI;

fn sweep_at(p: &Params, w: f64, lambda: f64, periods: usize, spp: usize) -> roller_battery::integrator::sweep::SweepPoint {
    let sys = System::new(p).unwrap();
    let lin = Linear::new(&sys);
    let psi = modal_analysis(&sys, &lin).unwrap().shape(0);
    let o = SweepOptions { omega: [w, w], n: 1, direction: Direction::Up, periods, steps_per_period: spp, lambda, rho_inf: 0.8, measure_periods: 10, early_stop: None, mode: 0, frames_at: None, frame_samples: 0, modal_load: false };
    time_sweep(&sys, &lin, &psi, &o, &mut |_| true).expect("bounded").up.remove(0)
}

/// Beyond lift-off (λ = 1.1e−2, 10 % above the lift-off load 9.967e−3 at T/40 and 4 % above
/// the harmonic balance's 1.0563e−2) the battery with the default stops stays bounded for 500
/// periods but does not settle: the sweep point says "not periodic" with its Poincaré
/// differences, while a bilateral point below lift-off is T-periodic and carries no note (from
/// rest its transient still leaves d_1 = 4.9e−3 after 500 periods, inside the 1 % tolerance).
#[test]
fn irregular_bouncing_beyond_lift_off_is_reported_as_not_periodic() {
    let uni = Params { contact: ContactLaw::Unilateral, stops: Stops::on(), ..Params::default() };
    let q = sweep_at(&uni, 0.35, 1.1e-2, 500, 512);
    assert_eq!(q.periodicity.multiple, None, "{:?}", q.periodicity);
    assert_eq!(q.periodicity.differences.len(), 8);
    assert!(q.periodicity.differences.iter().all(|&d| d > PERIODIC_TOL), "{:?}", q.periodicity);
    let note = q.note.as_deref().expect("a note");
    assert!(note.starts_with("not periodic after 500 periods: Poincaré differences"), "{note}");
    assert!(note.ends_with("the rope excites a roller only through its lining (profileMm)"), "{note}");
    assert!(q.events.liftoffs_per_period.iter().any(|&c| c > 1.0), "{:?}", q.events);
    let bil = sweep_at(&Params::default(), 0.35, 1e-3, 500, 40);
    assert_eq!(bil.periodicity.multiple, Some(1), "{:?}", bil.periodicity);
    assert_eq!(bil.note, None);
}

/// The separation gap `w_i − u_Pi·e2` beyond the unloaded lining and the landing force of the
/// event report, recomputed from the exact positions of the rollers (`System::positions`, not
/// the contact kernel) and the rope's nodes at the step ends: the report, which also samples
/// the located switching instants, is at least the step-end value and within 1 % of it.
#[test]
fn gap_and_landing_force_equal_an_independent_computation() {
    let w = 0.35;
    let lambda = 1.1e-2;
    let spp = 512;
    let h = TAU / w / spp as f64;
    let go = GenAlphaOptions { rho_inf: 0.8, h, tol: 1e-10, atol: 1e-14, max_iter: 30, refresh_after: 5 };
    let sb = System::new(&Params::default()).unwrap();
    let lb = Linear::new(&sb);
    let mut ib = GenAlpha::new(&sb, &lb, go, lambda, w);
    for _ in 0..300 * spp {
        ib.step().unwrap();
    }
    let p = Params { contact: ContactLaw::Unilateral, stops: Stops::on(), ..Params::default() };
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    let mut ig = GenAlpha::new(&sys, &lin, go, lambda, w);
    ig.set_state(ib.t, &ib.x, &ib.v).unwrap();
    for _ in 0..40 * spp {
        ig.step().unwrap();
    }
    ig.events = Some(Default::default());
    let (l, fc) = (sys.scales.length, sys.scales.force);
    let refp = sys.reference_positions();
    let (mut gap, mut land) = ([0.0f64; 8], [0.0f64; 8]);
    let mut landed = [false; 8];
    let mut prev: Option<[f64; 8]> = None;
    for _ in 0..20 * spp {
        ig.step().unwrap();
        let r = sys.positions(&ig.x);
        let mut n_now = [0.0; 8];
        for i in 0..8 {
            // compression of the lining = roller's rise minus the rope node's rise + the static one
            let compression = (r[i][1] - refp[i][1]) - ig.x[sys.contact_dof[i]] + sys.preload[i] / sys.contact_k[i];
            gap[i] = gap[i].max(-compression * l * 1e3);
            n_now[i] = sys.contact_k[i] * compression * fc * 1e-3; // kN
            if let Some(p0) = prev {
                if p0[i] < 0.0 && n_now[i] >= 0.0 {
                    landed[i] = true;
                }
                if p0[i] >= 0.0 && n_now[i] < 0.0 {
                    landed[i] = false;
                }
            }
            if landed[i] && n_now[i] >= 0.0 {
                land[i] = land[i].max(n_now[i]);
            }
        }
        prev = Some(n_now);
    }
    let rep = ContactReport::of(&sys, &ig.events.unwrap(), 20);
    for i in 0..8 {
        assert!(gap[i] > 1.0, "P{}: gap {} mm", i + 1, gap[i]);
        assert!(rep.max_gap_mm[i] >= gap[i] * (1.0 - 1e-12) && rep.max_gap_mm[i] <= 1.01 * gap[i], "P{}: gap report {} mm, independent {} mm", i + 1, rep.max_gap_mm[i], gap[i]);
        assert!(land[i] > 0.0, "P{} never lands", i + 1);
        assert!(rep.landing_force_kn[i] >= land[i] * (1.0 - 1e-12) && rep.landing_force_kn[i] <= 1.01 * land[i], "P{}: landing force report {} kN, independent {} kN", i + 1, rep.landing_force_kn[i], land[i]);
    }
}

/// The unilateral harmonic balance at the paper's load past the lower branch's lift-off
/// (Ω from 0.30 up, H = 7, N = 64, no stability): the branch folds back with growing lift-off
/// and ends before its range; the note names the rollers and the balancers (issue 26): with
/// stops off the largest angle against the runaway bound maxAngle, with the default stops the
/// balancers at their stops (or none), and every drawn amplitude is finite and inside maxAngle.
#[test]
fn lost_rope_note_names_rollers_and_balancers() {
    use roller_battery::api::{periodic_response, PeriodicOptions};
    let o = PeriodicOptions { harmonics: Some(7), samples: Some(64), omega: [0.30, 0.40], subharmonic: 1, stability: false, convergence: false, compare: false, ..PeriodicOptions::default() };
    for stops in [Stops::off(), Stops::on()] {
        let on = stops.enabled;
        let p = Params { contact: ContactLaw::Unilateral, stops, ..Params::default() };
        let t = std::time::Instant::now();
        let r = periodic_response(&p, &o, &mut |_| true).expect("periodic response");
        let b = &r.branches[0];
        println!("stops {on}: {} points, stop {:?}, {:.1} s; notes {:?}", b.big_omega.len(), b.stop, t.elapsed().as_secs_f64(), r.notes);
        assert_ne!(b.stop, roller_battery::continuation::problem::ArcStop::RangeEnd);
        assert!(b.amplitude.iter().chain(&b.max_angle).all(|v| v.is_finite()));
        assert!(b.max_angle.iter().all(|&a| a <= o.max_angle), "{:?}", b.max_angle);
        let lost = r.notes.iter().find(|n| n.contains("the battery loses the rope here")).expect("lost-rope note");
        assert!(lost.contains("roller"), "{lost}");
        if on {
            assert!(lost.contains("its stop"), "{lost}");
            let s = b.stops.as_ref().expect("stop series with stops on");
            assert_eq!(s.impacts_per_period.len(), b.big_omega.len());
        } else {
            assert!(lost.contains("swings to") && lost.contains("runaway bound maxAngle"), "{lost}");
            assert!(b.stops.is_none());
        }
        assert!(r.notes.iter().any(|n| n.starts_with("the roller loads (lambda, forceKn) are external forces")), "{:?}", r.notes);
    }
}
