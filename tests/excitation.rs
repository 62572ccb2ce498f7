//! The rope-profile excitation (issue 25, SPEC §11): an amplitude δ of the rope's surface
//! imposed through each roller's lining, `N_i = N_i,static + K_i f_c (Δ_i + δ cos(Ωt − φ_i))`
//! ([`System::set_profile_excitation`]):
//! - in the exact residual it is a pair of harmonic forces `K_i f_c δ` between the rope's node
//!   and the roller (bilateral law, and unilateral below lift-off), and inside the clip of the
//!   unilateral law beyond;
//! - at small amplitude its periodic response (harmonic balance, both contact laws) equals the
//!   linear response to that force pair, `(K − Ω²M + iΩC)⁻¹ Σ_i K_i δ̂ e^{−iφ_i} (e_ci − b_i)`;
//! - the time integrator, started on the harmonic-balance orbit, stays on it.
#![cfg(not(target_arch = "wasm32"))]

use nalgebra::DVector;
use roller_battery::harmonic::battery_unilateral::UnilateralBatteryModel;
use roller_battery::harmonic::model::{BatteryLoad, BatteryModel};
use roller_battery::harmonic::outputs::{full_coefficients, initial_state, state_at};
use roller_battery::harmonic::problem::solve_fixed;
use roller_battery::harmonic::residual::Hb;
use roller_battery::integrator::{GenAlpha, GenAlphaOptions};
use roller_battery::model::load::paper_l_per;
use roller_battery::model::params::ContactLaw;
use roller_battery::model::{Linear, Params, System};

fn system(contact: ContactLaw, profile: bool) -> (System, Linear) {
    let mut p = Params::default();
    p.contact = contact;
    p.l_per = paper_l_per(p.beam_length);
    let mut sys = System::new(&p).unwrap();
    if profile {
        sys.set_profile_excitation();
    }
    let lin = Linear::new(&sys);
    (sys, lin)
}

fn rnd(i: usize) -> f64 {
    ((i as f64 * 12.9898 + 0.5).sin() * 43758.5453).fract() * 2.0 - 1.0
}

#[test]
fn profile_is_a_force_pair_between_rope_and_roller_in_the_exact_residual() {
    for contact in [ContactLaw::Bilateral, ContactLaw::Unilateral] {
        let (sp, _) = system(contact, true);
        let (sf, _) = system(contact, false);
        let n = sp.n;
        let (lambda, w) = (1e-6, 2.3);
        for trial in 0..10 {
            let mk = |o: usize, a: f64| -> Vec<f64> { (0..n).map(|i| a * rnd(1000 * trial + o + i)).collect() };
            // small states: every roller in contact (K_i(Δ_i + δ̂_i) + n_i > 0)
            let (x, xd, xdd) = (mk(0, 1e-6), mk(100, 1e-3), mk(200, 1e-3));
            let t = 0.37 * trial as f64;
            let offsets = sp.roller_loads(lambda, w, t);
            let mut rp = vec![0.0; n];
            sp.residual_loads_into(&x, &xd, &xdd, &offsets, &mut rp);
            assert!(sp.contact_margins_at(&x, &offsets).iter().all(|m| *m > 0.0));
            // the pair: −K_i δ̂_i on the roller (an external load e2 of that size) and +K_i δ̂_i on
            // the rope's node under it
            let pair: [f64; 8] = core::array::from_fn(|i| -offsets[i]);
            let mut rf = vec![0.0; n];
            sf.residual_loads_into(&x, &xd, &xdd, &pair, &mut rf);
            for i in 0..8 {
                rf[sf.contact_dof[i]] -= offsets[i];
            }
            let scale = rp.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            let diff = rp.iter().zip(&rf).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
            assert!(diff <= 1e-13 * scale, "{contact:?} trial {trial}: {diff:e} of {scale:e}");
            // and the offsets are K_i δ̂ cos(Ωt − φ_i): stiffer linings take more
            let ph = sp.phases.unwrap();
            for i in 0..8 {
                assert!((offsets[i] - sp.contact_k[i] * lambda * (w * t - ph[i]).cos()).abs() <= 1e-15 * sp.contact_k[i] * lambda);
            }
        }
    }
    // beyond lift-off the offset sits inside the clip: a roller whose K_i(Δ_i + δ̂_i) < −n_i
    // carries the constant −n_i on its rope node, whatever δ̂
    let (sp, _) = system(ContactLaw::Unilateral, true);
    let x = vec![0.0; sp.n];
    let big = -2.0 * sp.preload[0] / sp.contact_k[0];
    let mut offsets = [0.0; 8];
    offsets[0] = big * sp.contact_k[0];
    let mut r = vec![0.0; sp.n];
    sp.residual_loads_into(&x, &x, &x, &offsets, &mut r);
    assert!((r[sp.contact_dof[0]] - sp.preload[0]).abs() <= 1e-15 * sp.preload[0], "{} vs {}", r[sp.contact_dof[0]], sp.preload[0]);
    assert!(sp.contact_margins_at(&x, &offsets)[0] < 0.0);
}

/// The linear response to the force pair of amplitude K_i δ̂ at Ω: first-harmonic (cos, sin)
/// coefficients in DOF order.
fn linear_pair_response(sys: &System, lin: &Linear, delta: f64, w: f64) -> (DVector<f64>, DVector<f64>) {
    let n = sys.n;
    let cols = sys.roller_columns_at_rest();
    let ph = sys.phases.unwrap_or([0.0; 8]);
    // g(t) = Re(G e^{iΩt}), G = Σ_i K_i δ̂ e^{−iφ_i} (e_ci − b_i)
    let (mut gr, mut gi) = (DVector::zeros(n), DVector::zeros(n));
    for i in 0..8 {
        let a = sys.contact_k[i] * delta;
        let mut v = DVector::from_iterator(n, cols[i].iter().map(|b| -b));
        v[sys.contact_dof[i]] += 1.0;
        gr += &v * (a * ph[i].cos());
        gi -= &v * (a * ph[i].sin());
    }
    lin.harmonic_response(w, &gr, &gi).unwrap()
}

#[test]
fn profile_response_equals_the_force_pair_response_at_small_amplitude() {
    // δ = 1 µm (δ̂ = δ/L_hb): forces K_i f_c δ of a few hundred N, far below lift-off
    let p = Params::default();
    let delta = 1e-6 / p.beam_length;
    for contact in [ContactLaw::Bilateral, ContactLaw::Unilateral] {
        let (sys, lin) = system(contact, true);
        let n = sys.n;
        for w in [0.3, 0.55, 1.3] {
            let (xc, xs) = linear_pair_response(&sys, &lin, delta, w);
            let x = if contact == ContactLaw::Bilateral {
                let m = BatteryModel::new(&sys, &lin, BatteryLoad::rollers(&sys));
                let hb = Hb::new(&m, 5, 32, 1);
                let z = solve_fixed(&hb, &vec![0.0; hb.dim()], w, delta, 1e-11, 1e-14, 40).expect("converges").z;
                full_coefficients(&hb, &z, w, delta).unwrap()
            } else {
                let m = UnilateralBatteryModel::new(&sys, &lin, BatteryLoad::rollers(&sys));
                let hb = Hb::new(&m, 5, 32, 1);
                let z = solve_fixed(&hb, &vec![0.0; hb.dim()], w, delta, 1e-11, 1e-14, 40).expect("converges").z;
                m.full_coefficients(&hb, &z, w, delta).unwrap()
            };
            let scale = xc.amax().max(xs.amax());
            let mut diff: f64 = 0.0;
            for i in 0..n {
                diff = diff.max((x[n + i] - xc[i]).abs()).max((x[2 * n + i] - xs[i]).abs());
            }
            println!("{contact:?} Ω {w}: max first harmonic {scale:.3e}, difference {:.2e} relative", diff / scale);
            assert!(scale > 0.0 && diff < 1e-6 * scale, "{contact:?} Ω {w}: {:e}", diff / scale);
        }
    }
}

#[test]
fn integrator_under_the_profile_stays_on_the_harmonic_balance_orbit() {
    let p = Params::default();
    // 20 µm: a linear-range orbit, integrated with the event-located unilateral law
    let delta = 2e-5 / p.beam_length;
    let (sys, lin) = system(ContactLaw::Unilateral, true);
    let n = sys.n;
    let w = 0.55;
    let m = UnilateralBatteryModel::new(&sys, &lin, BatteryLoad::rollers(&sys));
    let (h, ns) = (7, 64);
    let hb = Hb::new(&m, h, ns, 1);
    let z = solve_fixed(&hb, &vec![0.0; hb.dim()], w, delta, 1e-11, 1e-14, 40).expect("converges").z;
    let x = m.full_coefficients(&hb, &z, w, delta).unwrap();
    let (x0, v0) = initial_state(h, &x, n, w);
    let spp = 400;
    let per = 2.0 * std::f64::consts::PI / w;
    let go = GenAlphaOptions { rho_inf: 0.9, h: per / spp as f64, tol: 1e-12, atol: 1e-16, max_iter: 30, refresh_after: 5 };
    let mut ig = GenAlpha::new(&sys, &lin, go, delta, w);
    ig.set_state(0.0, &x0, &v0).unwrap();
    let (mut dev, mut xmax) = (0.0f64, 0.0f64);
    for _ in 0..2 * spp {
        ig.step().unwrap();
        let xr = state_at(h, &x, n, (w * ig.t).rem_euclid(2.0 * std::f64::consts::PI));
        for i in 0..7 {
            dev = dev.max((ig.x[i] - xr[i]).abs());
            xmax = xmax.max(xr[i].abs());
        }
    }
    println!("angles: max {xmax:.3e}, deviation {:.2e} relative over 2 periods", dev / xmax);
    assert!(dev < 1e-3 * xmax, "{:e}", dev / xmax);
}

#[test]
fn load_derivatives_under_the_profile_equal_central_differences() {
    use roller_battery::harmonic::model::{HbModel, LocalIn, LocalOut};
    for contact in [ContactLaw::Bilateral, ContactLaw::Unilateral] {
        let (sys, lin) = system(contact, true);
        let bm = BatteryModel::new(&sys, &lin, BatteryLoad::rollers(&sys));
        let um = UnilateralBatteryModel::new(&sys, &lin, BatteryLoad::rollers(&sys));
        let models: Vec<&dyn HbModel> = if contact == ContactLaw::Bilateral { vec![&bm, &um] } else { vec![&um] };
        let mut lifted = 0;
        for model in models {
            let (nq, nu) = (model.nq(), model.nu());
            for trial in 0..10 {
                let mk = |o: usize, len: usize, a: f64| -> Vec<f64> { (0..len).map(|i| a * rnd(1000 * trial + o + i)).collect() };
                let (q, qd, qdd) = (mk(0, nq, 1e-4), mk(100, nq, 1e-3), mk(200, nq, 1e-3));
                let (u, ud, udd) = (mk(300, nu, 1e-4), mk(350, nu, 1e-3), mk(400, nu, 1e-3));
                // δ̂ large enough for some rollers to lift off under the unilateral law
                let lambda = 3.0 * sys.preload[0] / sys.contact_k[0] * (0.5 + 0.5 * rnd(7 * trial + 1).abs());
                let th = 0.7 * trial as f64;
                let s = |l: f64| LocalIn { q: &q, qd: &qd, qdd: &qdd, u: &u, ud: &ud, udd: &udd, cos: th.cos(), sin: th.sin(), lambda: l };
                let mut out = LocalOut::new(nq, nu);
                model.local(&s(lambda), &mut out, true);
                let r = |l: f64| {
                    let mut o = LocalOut::new(nq, nu);
                    model.local(&s(l), &mut o, false);
                    o.r
                };
                let nf = |l: f64| {
                    let (mut n, mut dl) = (vec![0.0; nu], vec![0.0; nu]);
                    model.interface_forces(&s(l), &mut n, &mut dl);
                    (n, dl)
                };
                let e = 1e-6 * lambda;
                let (rp, rm) = (r(lambda + e), r(lambda - e));
                let ((np, _), (nm, _), (_, dl)) = (nf(lambda + e), nf(lambda - e), nf(lambda));
                let scale = out.dr_dl.iter().chain(&dl).fold(0.0f64, |m, v| m.max(v.abs()));
                let mut worst: f64 = 0.0;
                for i in 0..nq {
                    worst = worst.max(((rp[i] - rm[i]) / (2.0 * e) - out.dr_dl[i]).abs());
                }
                for i in 0..nu {
                    worst = worst.max(((np[i] - nm[i]) / (2.0 * e) - dl[i]).abs());
                }
                assert!(scale > 0.0 && worst < 1e-6 * scale, "{contact:?} trial {trial}: {worst:e} of {scale:e}");
                if nq > 7 {
                    let mut a = vec![0.0; 8];
                    um.contact_arguments(&s(lambda), &mut a);
                    lifted += a.iter().filter(|v| **v < 0.0).count();
                }
            }
        }
        if contact == ContactLaw::Unilateral {
            assert!(lifted >= 5, "only {lifted} lifted rollers in the samples");
        }
    }
}

/// The API: forceKn is λ in kN (the same solution), profileMm runs the profile excitation
/// (linear in δ at small δ, its contact forces include the profile term), and the calls whose
/// theory takes external roller loads refuse profileMm by name.
#[test]
fn api_takes_force_in_kn_and_the_profile_in_mm() {
    use roller_battery::api::{excitation::force_kn, periodic_response, primary_resonance, time_sweep, PeriodicOptions, PrimaryOptions, TimeSweepOptions};
    let mut p = Params::default();
    p.l_per = paper_l_per(p.beam_length);
    let base = PeriodicOptions { omega: [0.30, 0.31], subharmonic: 1, stability: false, outputs: false, multipliers: false, convergence: false, compare: false, max_steps: 20, ..PeriodicOptions::default() };
    let run = |o: &PeriodicOptions| periodic_response(&p, o, &mut |_| true).unwrap();
    let a = run(&base);
    let f = run(&PeriodicOptions { force_kn: Some(force_kn(&p, base.lambda)), ..base.clone() });
    assert_eq!(a.branches[0].big_omega.len(), f.branches[0].big_omega.len());
    for (x, y) in a.branches[0].amplitude.iter().zip(&f.branches[0].amplitude) {
        assert!((x - y).abs() <= 1e-9 * x.abs(), "{x} vs {y}");
    }
    // the profile: δ = 1 µm and 2 µm, amplitudes in ratio 2 (linear range), and the dynamic
    // range of every roller's force equals 2 K_i f_c |Δ̂_i + δ̂ e^{−iφ_i}| of the linear response
    let d1 = run(&PeriodicOptions { profile_mm: Some(1e-3), ..base.clone() });
    let d2 = run(&PeriodicOptions { profile_mm: Some(2e-3), ..base.clone() });
    let (b1, b2) = (&d1.branches[0], &d2.branches[0]);
    assert!((b2.amplitude[0] / b1.amplitude[0] - 2.0).abs() < 1e-4, "{} {}", b1.amplitude[0], b2.amplitude[0]);
    assert!(d1.comparison.is_none());
    let (sys, lin) = system(ContactLaw::Bilateral, true);
    let delta = 1e-6 / p.beam_length;
    let w = b1.big_omega[0];
    let (xc, xs) = linear_pair_response(&sys, &lin, delta, w);
    let (dc, ds) = (sys.contact_deflections(xc.as_slice()), sys.contact_deflections(xs.as_slice()));
    let ph = sys.phases.unwrap();
    for i in 0..8 {
        let amp = (dc[i] + delta * ph[i].cos()).hypot(ds[i] + delta * ph[i].sin());
        let expect = 2.0 * sys.contact_k[i] * sys.scales.force * amp;
        let got = b1.rollers.max[0][i] - b1.rollers.min[0][i];
        assert!((got - expect).abs() < 1e-3 * expect, "roller {}: range {got} N, linear {expect} N", i + 1);
        // the profile term itself is most of it (a quasi-rigid lining on a stiff battery)
        let without = 2.0 * sys.contact_k[i] * sys.scales.force * dc[i].hypot(ds[i]);
        assert!((without - expect).abs() > 1e-3 * expect, "roller {}: the profile term is missing", i + 1);
    }
    // refusals by name
    let e = primary_resonance(&p, &PrimaryOptions { mode: 1, lambda: 8.27e-3, force_kn: None, profile_mm: Some(0.1), xi: 1.0, sigma: [-0.05, 0.05], n: 50, basis: roller_battery::api::Basis::Full, outputs: false }).unwrap_err().to_string();
    assert!(e.starts_with("options.profileMm: is not available here"), "{e}");
    let e = periodic_response(&p, &PeriodicOptions { profile_mm: Some(0.1), force_kn: Some(1.0), ..base.clone() }, &mut |_| true).unwrap_err().to_string();
    assert!(e.contains("options.profileMm: give at most one"), "{e}");
    let e = periodic_response(&p, &PeriodicOptions { force_kn: Some(1.0), continuation: roller_battery::api::Continuation::Lambda, ..base.clone() }, &mut |_| true).unwrap_err().to_string();
    assert!(e.starts_with("options.forceKn"), "{e}");
    let e = time_sweep(&p, &TimeSweepOptions { profile_mm: Some(0.1), load: roller_battery::api::SweepLoad::Mode, ..serde_json::from_str("{}").unwrap() }, &mut |_| true).unwrap_err().to_string();
    assert!(e.starts_with("options.profileMm"), "{e}");
    // a profile time sweep runs (one frequency, a few periods) and reports the profile's forces
    let o: TimeSweepOptions = serde_json::from_str(r#"{"omega":[0.3,0.3],"n":1,"direction":"up","periods":6,"measurePeriods":2,"profileMm":0.001}"#).unwrap();
    let r = time_sweep(&p, &o, &mut |_| true).unwrap();
    let s = &r.roller_loads.up;
    for i in 0..8 {
        let got = s.max[0][i] - s.min[0][i];
        let steady = b1.rollers.max[0][i] - b1.rollers.min[0][i];
        // 6 periods from rest: the start transient (the full offset applied to a battery at
        // rest) still dominates the steady range, so only that it ran and is finite
        println!("roller {}: sweep range {got:.4} N, steady {steady:.4} N", i + 1);
        assert!(got.is_finite() && got > 0.0, "roller {}: {got}", i + 1);
    }
}
