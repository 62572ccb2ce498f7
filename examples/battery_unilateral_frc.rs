//! The frequency response of the roller battery under the unilateral contact law by harmonic
//! balance (src/harmonic/battery_unilateral.rs) against the bilateral one, by the existing
//! continuation (src/harmonic/branch.rs): points, time, the lift-off onsets located on the
//! branch (φ = 0, `locate_lift_off`), peak and folds of both.
//! `cargo run --release --example battery_unilateral_frc -- [lambda] [H] [N] [stops 0|1] [h_max]`
use roller_battery::harmonic::battery_unilateral::UnilateralBatteryModel;
use roller_battery::harmonic::branch::{continue_branch, BranchOptions, HbBranch, SpecialKind, StabilityMethod, Start};
use roller_battery::harmonic::convergence::harmonic_amplitude;
use roller_battery::harmonic::model::{BatteryLoad, HbModel};
use roller_battery::harmonic::problem::Free;
use roller_battery::harmonic::residual::Hb;
use roller_battery::harmonic::unilateral::{lift_off_margin, locate_lift_off};
use roller_battery::model::params::{ContactLaw, Stops};
use roller_battery::model::{Linear, Params, System};

fn branch(hb: &Hb<UnilateralBatteryModel>, lambda: f64, h_max: f64) -> (HbBranch, f64) {
    let o = BranchOptions {
        free: Free::Omega { lambda },
        range: [0.30, 0.40],
        from_max: false,
        h_max,
        max_steps: 2000,
        stability: StabilityMethod::Off,
        detect_pd: false,
        max_amplitude: 1.5,
        tol: 1e-6,
        stop_at_pd: false,
    };
    let t = std::time::Instant::now();
    let b = continue_branch(hb, &o, Start::Rest, &mut |_| true).expect("branch");
    (b, t.elapsed().as_secs_f64())
}

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let lambda: f64 = a.get(1).and_then(|s| s.parse().ok()).unwrap_or(8.27e-3);
    let h: usize = a.get(2).and_then(|s| s.parse().ok()).unwrap_or(21);
    let n: usize = a.get(3).and_then(|s| s.parse().ok()).unwrap_or(512);
    let stops = a.get(4).map(|s| s == "1").unwrap_or(false);
    let h_max: f64 = a.get(5).and_then(|s| s.parse().ok()).unwrap_or(0.05);
    for law in [ContactLaw::Bilateral, ContactLaw::Unilateral] {
        let mut p = Params::default();
        p.contact = law;
        if stops {
            p.stops = Stops::on();
        }
        let sys = System::new(&p).unwrap();
        let lin = Linear::new(&sys);
        let model = UnilateralBatteryModel::new(&sys, &lin, BatteryLoad::rollers_in_phase());
        let hb = Hb::new(&model, h, n, 1);
        let nq = model.nq();
        let (b, secs) = branch(&hb, lambda, h_max);
        println!("== {law:?} λ {lambda} H {h} N {n} stops {stops}: {} points, {} steps ({} rejected), {:.1} s, stop {:?}", b.points.len(), b.steps, b.rejected, secs, b.stop);
        let amp = |z: &[f64]| harmonic_amplitude(z, nq, 1, 6);
        let mut prev: Option<(f64, Vec<f64>, f64)> = None;
        let mut peak = (0.0, 0.0);
        for pt in &b.points {
            let m = lift_off_margin(&hb, &pt.z, pt.big_omega, lambda).map(|m| m.0).unwrap_or(f64::NAN);
            let a1 = amp(&pt.z);
            if a1 > peak.1 {
                peak = (pt.big_omega, a1);
            }
            println!("  Ω {:.5} a1(θC) {:.5e} φ {:+.4e} it {}", pt.big_omega, a1, m, pt.iterations);
            if let Some((w0, z0, m0)) = &prev {
                if (m0 > &0.0) != (m > 0.0) && (pt.big_omega - w0).abs() > 0.0 {
                    match locate_lift_off(&hb, (*w0, z0), (pt.big_omega, &pt.z), lambda, 1e-10, 40) {
                        Some(l) => println!("  -- φ = 0 at Ω {:.8} ({} iterations, φ {:.1e})", l.big_omega, l.iterations, l.margin),
                        None => println!("  -- φ = 0 between Ω {w0:.5} and {:.5}: not located", pt.big_omega),
                    }
                }
            }
            prev = Some((pt.big_omega, pt.z.clone(), m));
        }
        for s in &b.special {
            if s.kind == SpecialKind::LP {
                println!("  fold at Ω {:.5}, a1 {:.5e}", b.points[s.index].big_omega, amp(&b.points[s.index].z));
            }
        }
        println!("  peak a1(θC) {:.5e} at Ω {:.5}", peak.1, peak.0);
    }
}
