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
use roller_battery::harmonic::unilateral::lift_off_margin;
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

// ---------------------------------------------------------------------------------------------
// Beyond lift-off at the paper's load.

use roller_battery::harmonic::convergence::{convergence_report, harmonic_amplitude};
use roller_battery::harmonic::damped_newton::solve_damped;
use roller_battery::harmonic::outputs::{initial_state, state_at};
use roller_battery::integrator::{GenAlpha, GenAlphaOptions};

const LAMBDA: f64 = 8.27e-3;

/// The unilateral solution at each of `targets` (ascending), followed by damped Newton from rest at
/// 0.30 in steps of at most 0.005 (the lower branch), with the bilateral model's solution at
/// the same Ω (same H, N) for the lift-off margin of the bilateral orbit.
fn lower_branch<'a>(hb: &Hb<'a, UnilateralBatteryModel<'a>>, hb_bil: &Hb<'a, UnilateralBatteryModel<'a>>, targets: &[f64]) -> Vec<(f64, Vec<f64>, Vec<f64>)> {
    let (mut z, mut zb) = (vec![0.0; hb.dim()], vec![0.0; hb.dim()]);
    let mut w = 0.30;
    let mut out = Vec::new();
    for &t in targets {
        for _ in 0..200 {
            let next = if t - w > 0.005 { w + 0.005 } else { t };
            z = solve_damped(hb, &z, next, LAMBDA, 1e-11, 1e-10, 1e-12, 100).unwrap_or_else(|| panic!("unilateral Newton at Ω {next}")).z;
            zb = solve_fixed(hb_bil, &zb, next, LAMBDA, 1e-12, 1e-12, 60).unwrap_or_else(|| panic!("bilateral Newton at Ω {next}")).z;
            w = next;
            if w == t {
                break;
            }
        }
        out.push((w, z.clone(), zb.clone()));
    }
    out
}

/// Integration of the exact unilateral equations (event-located generalized-α) from the HB
/// state at t = 0 for `periods` periods at T/spp: the first-harmonic amplitude of angle `k`
/// over the last `last` periods, the largest |x(t) − x_HB(t)| over the last period relative to
/// max |x_HB|, and the smallest unclipped contact force over the last period.
fn integrate_from(sys: &System, lin: &Linear, x_hb: &[f64], h: usize, w: f64, periods: usize, spp: usize, last: usize, k: usize) -> (f64, f64, f64) {
    let n = sys.n;
    let (x0, v0) = initial_state(h, x_hb, n, w);
    let per = 2.0 * std::f64::consts::PI / w;
    let go = GenAlphaOptions { rho_inf: 0.8, h: per / spp as f64, tol: 1e-10, atol: 1e-14, max_iter: 30, refresh_after: 5 };
    let mut ig = GenAlpha::new(sys, lin, go, LAMBDA, w);
    ig.set_state(0.0, &x0, &v0).unwrap();
    let (mut sc, mut ss) = (0.0, 0.0);
    let (mut dev, mut xmax, mut nmin) = (0.0f64, 0.0f64, f64::INFINITY);
    for step in 0..periods * spp {
        ig.step().unwrap_or_else(|e| panic!("integration at Ω {w}: {e}"));
        if step >= (periods - last) * spp {
            let ph = w * ig.t;
            sc += ig.x[k] * ph.cos();
            ss += ig.x[k] * ph.sin();
        }
        if step >= (periods - 1) * spp {
            let xr = state_at(h, x_hb, n, (w * ig.t).rem_euclid(2.0 * std::f64::consts::PI));
            for i in 0..n {
                dev = dev.max((ig.x[i] - xr[i]).abs());
                xmax = xmax.max(xr[i].abs());
            }
            nmin = sys.contact_margins(&ig.x).iter().fold(nmin, |m, v| m.min(*v));
        }
    }
    (2.0 * sc.hypot(ss) / (last * spp) as f64, dev / xmax, nmin)
}

#[test]
fn lift_off_solution_is_clipped_and_equals_the_integration() {
    let (sys, lin) = system(ContactLaw::Unilateral, false);
    let (sys_b, lin_b) = system(ContactLaw::Bilateral, false);
    let model = UnilateralBatteryModel::new(&sys, &lin, BatteryLoad::rollers_in_phase());
    let model_b = UnilateralBatteryModel::new(&sys_b, &lin_b, BatteryLoad::rollers_in_phase());
    let (h, n) = (21, 512);
    let (hb, hb_b) = (Hb::new(&model, h, n, 1), Hb::new(&model_b, h, n, 1));
    let nq = model.nq();
    // the lift-off stretches of the lower branch (the bilateral orbit's margin < 0 there)
    let targets = [0.3336, 0.3568];
    for (w, z, zb) in lower_branch(&hb, &hb_b, &targets) {
        let mb = lift_off_margin(&hb_b, &zb, w, LAMBDA).unwrap();
        let mu = lift_off_margin(&hb, &z, w, LAMBDA).unwrap();
        assert!(mb.0 < 0.0, "Ω {w}: the bilateral orbit does not lift off ({:e})", mb.0);
        assert!(mu.0 < 0.0, "Ω {w}: the unilateral orbit does not lift off ({:e})", mu.0);
        // the contact forces the model applies are the clipped ones: ≥ 0 at every sample
        // (N_i/f_c = max(0, n_i + K_i Δ_i)), zero exactly where the argument is negative
        let x = model.full_coefficients(&hb, &z, w, LAMBDA).unwrap();
        let mut worst_clip: f64 = 0.0;
        let mut open = 0;
        for s in 0..n {
            let xs = state_at(h, &x, sys.n, 2.0 * std::f64::consts::PI * s as f64 / n as f64);
            // the kernel's force on p_c(i) is −F_i, F_i = max(K_i Δ_i, −n_i): N_i = F_i + n_i
            let mut r = vec![0.0; sys.n];
            let zero = vec![0.0; sys.n];
            sys.residual_loads_into(&xs, &zero, &zero, &[0.0; 8], &mut r);
            let margins = sys.contact_margins(&xs);
            for i in 0..8 {
                let cable = {
                    let mut rc = vec![0.0; sys.n];
                    sys_b.residual_loads_into(&xs, &zero, &zero, &[0.0; 8], &mut rc);
                    // bilateral row: cable − K_iΔ_i; unilateral row: cable − F_i
                    rc[sys.contact_dof[i]] + sys.contact_k[i] * sys.contact_deflections(&xs)[i]
                };
                let f = cable - r[sys.contact_dof[i]];
                let nforce = f + sys.preload[i];
                assert!(nforce >= -1e-15, "Ω {w}: N_{i} = {nforce:e} < 0");
                worst_clip = worst_clip.max((nforce - margins[i].max(0.0)).abs());
                open += (margins[i] < 0.0) as usize;
            }
        }
        assert!(worst_clip < 1e-12 * sys.preload[0], "Ω {w}: clipping {worst_clip:e}");
        let a_hb = harmonic_amplitude(&z, nq, 1, 6);
        let a_bil = harmonic_amplitude(&zb, nq, 1, 6);
        println!("Ω {w}: φ bilateral {:.3e}, unilateral {:.3e} (roller {}), open samples {open}/{}; a1(θC) unilateral HB {a_hb:.6e}, bilateral HB {a_bil:.6e} (rel {:.2e})", mb.0, mu.0, mu.1, 8 * n, (a_bil - a_hb).abs() / a_hb);
        if w > 0.35 {
            // next to the fold that ends the lower branch at ≈ 0.3569: the integration from this
            // orbit leaves it (without stops a released balancer runs away after ≈ 420 periods;
            // measured, see docs/VALIDATION.md): no comparison here
            continue;
        }
        // the integration from the HB state stays on it (600 periods at T/1024)
        let t0 = std::time::Instant::now();
        let (a_int, dev, nmin) = integrate_from(&sys, &lin, &x, h, w, 600, 1024, 20, 6);
        println!("Ω {w}: integration a1(θC) {a_int:.6e} (rel to HB {:.2e}), orbit deviation {dev:.2e}, integrated min margin {nmin:.3e}; {:.1} s", (a_int - a_hb).abs() / a_hb, t0.elapsed().as_secs_f64());
        assert!((a_int - a_hb).abs() < 1e-2 * a_hb, "Ω {w}: amplitude {a_int:e} vs HB {a_hb:e}");
        assert!(dev < 1e-2, "Ω {w}: orbit deviation {dev:e}");
        assert!(nmin < 0.0, "Ω {w}: the integrated orbit does not lift off");
    }
}

#[test]
fn convergence_in_harmonics_and_samples_at_a_lift_off_point() {
    let (sys, lin) = system(ContactLaw::Unilateral, false);
    let (sys_b, lin_b) = system(ContactLaw::Bilateral, false);
    let model = UnilateralBatteryModel::new(&sys, &lin, BatteryLoad::rollers_in_phase());
    let model_b = UnilateralBatteryModel::new(&sys_b, &lin_b, BatteryLoad::rollers_in_phase());
    let w = 0.3336;
    let mut rows = Vec::new();
    for (h, n) in [(15, 256), (21, 512), (35, 1024)] {
        let (hb, hb_b) = (Hb::new(&model, h, n, 1), Hb::new(&model_b, h, n, 1));
        let (_, z, _) = lower_branch(&hb, &hb_b, &[w]).pop().unwrap();
        let t0 = std::time::Instant::now();
        let r = convergence_report(&hb, &z, w, LAMBDA, 10, 1, 6).expect("re-solves converge");
        println!(
            "H {h} N {n}: a1(θC) {:.8e} φ {:.5e}; H+10: δa {:.2e} δφ {:.2e}; 2N: δa {:.2e} δφ {:.2e} ({:.1} s)",
            r.runs[0].amplitude, r.runs[0].margin, r.amplitude_h, r.margin_h, r.amplitude_n, r.margin_n, t0.elapsed().as_secs_f64()
        );
        rows.push(r);
    }
    // the amplitude has converged to 1e-4 at (21, 512) and beyond; the changes fall as the
    // discretization grows
    for r in &rows[1..] {
        assert!(r.amplitude_h < 1e-4 && r.amplitude_n < 1e-4, "{r:?}");
    }
    assert!(rows[2].amplitude_h <= rows[0].amplitude_h && rows[2].amplitude_n <= rows[0].amplitude_n, "{rows:?}");
}

#[test]
fn harmonic_balance_jacobian_equals_central_differences_with_lift_off() {
    use roller_battery::harmonic::residual::Want;
    let (sys, lin) = system(ContactLaw::Unilateral, true);
    let model = UnilateralBatteryModel::new(&sys, &lin, BatteryLoad::rollers_in_phase());
    let hb = Hb::new(&model, 5, 64, 1);
    let nq = model.nq();
    let nh = hb.basis.nh();
    // a state whose contacts open over part of the period (margin < 0) with stops engaged
    let z: Vec<f64> = (0..nq * nh).map(|i| 0.004 * ((i as f64 * 0.731).sin() + 0.3) / (1.0 + (i / nq) as f64) * if i % nq < 7 { 20.0 } else { 1.0 }).collect();
    let (w, l) = (0.3336, LAMBDA);
    let m = lift_off_margin(&hb, &z, w, l).unwrap();
    assert!(m.0 < 0.0, "no lift-off in the test state ({:e})", m.0);
    let e = hb.eval(&z, w, l, Want { jac: true, d_omega: true, d_lambda: true }).unwrap();
    let j = e.jac.clone().unwrap();
    let scale = j.amax();
    let eps = 1e-7;
    let mut worst: f64 = 0.0;
    for c in 0..z.len() {
        let (mut zp, mut zm) = (z.clone(), z.clone());
        zp[c] += eps;
        zm[c] -= eps;
        let fd = (hb.eval(&zp, w, l, Want::default()).unwrap().r - hb.eval(&zm, w, l, Want::default()).unwrap().r) / (2.0 * eps);
        worst = worst.max((fd - j.column(c)).amax());
    }
    let dl = e.d_lambda.unwrap();
    let fd_l = (hb.eval(&z, w, l + 1e-6, Want::default()).unwrap().r - hb.eval(&z, w, l - 1e-6, Want::default()).unwrap().r) / 2e-6;
    println!("margin {:.3e}: Jacobian vs FD {worst:.2e} of {scale:.2e}; dR/dλ {:.2e} of {:.2e}", m.0, (&fd_l - &dl).amax(), dl.amax());
    assert!(worst < 1e-6 * scale, "Jacobian vs FD: {worst:e} (scale {scale:e})");
    assert!((&fd_l - &dl).amax() < 1e-6 * dl.amax());
}
