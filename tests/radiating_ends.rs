//! Radiating cable ends (issue 25, SPEC §11, `params.cableEnds = "radiating"`): beyond each end
//! node a semi-infinite taut string, i.e. the dashpot `c = √(N0 ρA_c)` at the end node.
//!
//! - In a long side span, the steady response to the roller loads is, between the nodes, a sum
//!   of two waves of the discretized string, `W_j = A e^{ikx_j} + B e^{−ikx_j}` (k from the
//!   consistent-mass FE dispersion relation). With fixed ends the wave coming back has the size
//!   of the outgoing one (|B/A| = 1); with the dashpot it is absorbed: |B/A| is the discrete
//!   string's small reflection, checked against its closed form (the dashpot is exact for the
//!   continuous string, the discretization leaves `O((kh)²)`).
//! - So the battery's response no longer depends on where the model's cable ends: the
//!   frequency response at a roller with 1 m and 6 m side spans agree, where fixed ends shift
//!   every resonance of the span modes.
//! - `fixed` is the paper's model (the DOF count and every matrix as before).
#![cfg(not(target_arch = "wasm32"))]

use nalgebra::DVector;
use roller_battery::model::params::CableEnds;
use roller_battery::model::{Linear, Params, System};
use std::f64::consts::PI;

type C = nalgebra::Complex<f64>;

fn params(ends: CableEnds, span: f64, ne: usize) -> Params {
    let mut p = Params::default();
    p.cable_ends = ends;
    p.span_left = span;
    p.span_right = span;
    p.ne = ne;
    // a lossless side span: only the end dashpot may absorb
    p.damping.cable = 0.0;
    p
}

/// Complex amplitudes X (x(t) = Re X e^{iΩt}) of the linear response to the roller loads at
/// f [Hz].
fn response(sys: &System, lin: &Linear, f_hz: f64) -> Vec<C> {
    let w = 2.0 * PI * f_hz * sys.scales.tc;
    let (xc, xs) = lin.harmonic_response(w, &lin.f0, &DVector::zeros(sys.n)).unwrap();
    (0..sys.n).map(|i| C::new(xc[i], -xs[i])).collect()
}

/// (|B/A| fitted to the left span's nodes, worst relative misfit of the two-wave form, the
/// discrete string's wavenumber times element length kh).
fn left_span_reflection(p: &Params, f_hz: f64) -> (f64, f64, f64) {
    let sys = System::new(p).unwrap();
    let lin = Linear::new(&sys);
    let x = response(&sys, &lin, f_hz);
    let c = sys.mesh.contact_node[0];
    let xs: Vec<f64> = sys.mesh.node_x[..=c].to_vec();
    let h = xs[1] - xs[0];
    let w: Vec<C> = (0..=c).map(|j| sys.node_dof(j).map_or(C::new(0.0, 0.0), |d| x[d])).collect();
    // consistent-mass FE string: (T/h)(2W_j − W_{j−1} − W_{j+1}) = ω² μ h/6 (4W_j + W_{j−1} + W_{j+1})
    let (t, mu, om) = (p.cable_tension, p.cable_mass, 2.0 * PI * f_hz);
    let coskh = (t / h - om * om * mu * h / 3.0) / (t / h + om * om * mu * h / 6.0);
    let k = coskh.acos() / h;
    // least squares for (A, B): e^{ikx} travels to −x (outgoing on the left), e^{−ikx} comes back
    let (mut g11, mut g12, mut g22, mut r1, mut r2) = (0.0, C::new(0.0, 0.0), 0.0, C::new(0.0, 0.0), C::new(0.0, 0.0));
    let x0 = xs[0];
    for (j, &xj) in xs.iter().enumerate() {
        let (a, b) = (C::from_polar(1.0, k * (xj - x0)), C::from_polar(1.0, -k * (xj - x0)));
        g11 += a.norm_sqr();
        g22 += b.norm_sqr();
        g12 += a.conj() * b;
        r1 += a.conj() * w[j];
        r2 += b.conj() * w[j];
    }
    let det = g11 * g22 - g12.norm_sqr();
    let aa = (r1 * g22 - g12 * r2) / det;
    let bb = (r2 * g11 - g12.conj() * r1) / det;
    let scale = w.iter().map(|v| v.norm()).fold(0.0, f64::max);
    let misfit = xs
        .iter()
        .enumerate()
        .map(|(j, &xj)| (aa * C::from_polar(1.0, k * (xj - x0)) + bb * C::from_polar(1.0, -k * (xj - x0)) - w[j]).norm() / scale)
        .fold(0.0, f64::max);
    (bb.norm() / aa.norm(), misfit, k * h)
}

/// Reflection coefficient B/A of the discrete string's end node 0 (x = 0) with the dashpot c:
/// `(T/h)(W0 − W1) − ω² μh/6 (2W0 + W1) + iωc W0 = 0` with `W = A e^{ikx} + B e^{−ikx}`.
fn discrete_reflection(p: &Params, f_hz: f64, h: f64) -> f64 {
    let (t, mu, om) = (p.cable_tension, p.cable_mass, 2.0 * PI * f_hz);
    let coskh = (t / h - om * om * mu * h / 3.0) / (t / h + om * om * mu * h / 6.0);
    let kh = coskh.acos();
    let c = CableEnds::string_impedance(t, mu);
    let (a0, a1, d) = (t / h - om * om * mu * h / 3.0, -t / h - om * om * mu * h / 6.0, C::new(0.0, om * c));
    // row: (a0 + iωc) W0 + a1 W1 = 0
    let ea = C::from_polar(1.0, kh);
    let eb = C::from_polar(1.0, -kh);
    let ca = a0 + d + a1 * ea;
    let cb = a0 + d + a1 * eb;
    (ca / cb).norm()
}

#[test]
fn the_end_dashpot_absorbs_the_wave_leaving_the_battery() {
    // 6 m side spans, elements of about 0.3 m: the left span holds 20 elements.
    let pr = params(CableEnds::Radiating, 6.0, 60);
    let pf = params(CableEnds::Fixed, 6.0, 60);
    let sys = System::new(&pr).unwrap();
    let h = sys.mesh.node_x[1] - sys.mesh.node_x[0];
    assert!(sys.mesh.contact_node[0] >= 15, "left span elements {}", sys.mesh.contact_node[0]);
    for f in [5.0, 20.0, 60.0, 100.0] {
        let (rr, mr, kh) = left_span_reflection(&pr, f);
        let (rf, mf, _) = left_span_reflection(&pf, f);
        let theory = discrete_reflection(&pr, f, h);
        eprintln!("f = {f} Hz, kh = {kh:.3}: |R| radiating {rr:.3e} (discrete theory {theory:.3e}), fixed {rf:.6}; misfit {mr:.1e} {mf:.1e}");
        // the two-wave form holds in the uniform span (the response is a string's)
        assert!(mr < 1e-8 && mf < 1e-8, "misfit {mr:e} {mf:e}");
        // fixed: total reflection; radiating: the discrete string's small reflection only
        assert!((rf - 1.0).abs() < 1e-8, "fixed |R| = {rf}");
        assert!((rr - theory).abs() < 1e-6 * (1.0 + theory), "radiating |R| = {rr}, theory {theory}");
        // O((kh)²) of the discretization, small at the resolved frequencies
        assert!(rr < 0.1 * kh * kh + 1e-12, "radiating |R| = {rr} at kh = {kh}");
    }
}

/// |X| of the roller P1's node over a frequency grid [Hz].
fn p1_frf(p: &Params, freqs: &[f64]) -> Vec<f64> {
    let sys = System::new(p).unwrap();
    let lin = Linear::new(&sys);
    freqs.iter().map(|&f| response(&sys, &lin, f)[sys.contact_dof[0]].norm()).collect()
}

#[test]
fn with_radiating_ends_the_battery_does_not_see_where_the_cable_model_ends() {
    // elements of about 0.1 m in both models
    let freqs: Vec<f64> = (1..=60).map(|i| 1.5 * i as f64).collect();
    let short_r = p1_frf(&params(CableEnds::Radiating, 1.0, 75), &freqs);
    let long_r = p1_frf(&params(CableEnds::Radiating, 6.0, 175), &freqs);
    let short_f = p1_frf(&params(CableEnds::Fixed, 1.0, 75), &freqs);
    let long_f = p1_frf(&params(CableEnds::Fixed, 6.0, 175), &freqs);
    let rel = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| (x - y).abs() / x.max(*y)).fold(0.0, f64::max);
    let (dr, df) = (rel(&short_r, &long_r), rel(&short_f, &long_f));
    eprintln!("P1 FRF 1.5–90 Hz, 1 m against 6 m side spans: radiating worst {dr:.3e}, fixed worst {df:.3e}");
    assert!(dr < 0.03, "radiating ends: the response depends on the span length by {dr}");
    assert!(df > 0.5, "fixed ends: the span modes should move the response (got {df})");
}

#[test]
fn radiating_ends_add_the_end_nodes_and_only_the_dashpot() {
    let pf = Params::default();
    let mut pr = pf.clone();
    pr.cable_ends = CableEnds::Radiating;
    let (sf, sr) = (System::new(&pf).unwrap(), System::new(&pr).unwrap());
    assert_eq!(sr.n, sf.n + 2);
    assert!(!sf.radiating && sf.end_dashpot == 0.0);
    // the dashpot, nondimensional: √(N0 ρA_c) L_hb / (t_c f_c)
    let c = (pf.cable_tension * pf.cable_mass).sqrt();
    let want = c * sr.scales.length / (sr.scales.tc * sr.scales.force);
    assert!((sr.end_dashpot - want).abs() <= 1e-12 * want);
    // equivalently √(tension' μ') in the model's units
    assert!((sr.end_dashpot - (sr.tension * sr.cable_mu).sqrt()).abs() <= 1e-12 * want);
    let (lf, lr) = (Linear::new(&sf), Linear::new(&sr));
    // interior DOFs: the same matrices, shifted by one (p1 is the new DOF 7)
    let map = |i: usize| if i < 7 { i } else { i + 1 };
    let ends = [7, 7 + pf.ne];
    for i in 0..sf.n {
        for j in 0..sf.n {
            let (a, b) = (map(i), map(j));
            if i >= sf.beam_dof() || j >= sf.beam_dof() {
                // beam DOFs: shifted by two
                let a = if i >= sf.beam_dof() { i + 2 } else { a };
                let b = if j >= sf.beam_dof() { j + 2 } else { b };
                assert_eq!(lf.m[(i, j)], lr.m[(a, b)]);
                assert_eq!(lf.k[(i, j)], lr.k[(a, b)]);
                continue;
            }
            assert_eq!(lf.m[(i, j)], lr.m[(a, b)], "M {i} {j}");
            if !(ends.contains(&a) || ends.contains(&b)) {
                assert_eq!(lf.k[(i, j)], lr.k[(a, b)], "K {i} {j}");
            }
        }
    }
    for &e in &ends {
        assert_eq!(lr.c[(e, e)], sr.end_dashpot + sf.damping[7]);
    }
    assert_eq!(sr.dof_names()[7], "p1");
    assert_eq!(sr.dof_names()[7 + pf.ne], format!("p{}", pf.ne + 1));
}

/// The exact paths take the end dashpot: at small λ the harmonic-balance solution of the exact
/// equations equals the linear response (K − Ω²M + iΩC)⁻¹ λ B(0) with the dashpot in C, and the
/// time integrator started on that orbit stays on it.
#[test]
fn harmonic_balance_and_integrator_carry_the_radiation_damping() {
    use roller_battery::harmonic::model::{BatteryLoad, BatteryModel};
    use roller_battery::harmonic::outputs::{full_coefficients, initial_state, state_at};
    use roller_battery::harmonic::problem::solve_fixed;
    use roller_battery::harmonic::residual::Hb;
    use roller_battery::integrator::{GenAlpha, GenAlphaOptions};
    let mut p = Params::default();
    p.cable_ends = CableEnds::Radiating;
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    let n = sys.n;
    let lambda = 1e-7;
    let m = BatteryModel::new(&sys, &lin, BatteryLoad::rollers(&sys));
    for w in [0.25, 0.55, 1.3] {
        // in-phase loads: eq. (7) reads … + λ f0 cos Ωt = 0, so the forcing is −λ f0
        let (xc, xs) = lin.harmonic_response(w, &(-&lin.f0 * lambda), &DVector::zeros(n)).unwrap();
        let hb = Hb::new(&m, 5, 32, 1);
        let z = solve_fixed(&hb, &vec![0.0; hb.dim()], w, lambda, 1e-11, 1e-14, 40).expect("converges").z;
        let x = full_coefficients(&hb, &z, w, lambda).unwrap();
        let scale = xc.amax().max(xs.amax());
        let mut diff: f64 = 0.0;
        for i in 0..n {
            diff = diff.max((x[n + i] - xc[i]).abs()).max((x[2 * n + i] - xs[i]).abs());
        }
        // and the dashpot matters: without it the response differs
        let mut lf = lin.clone();
        for e in [7, 7 + p.ne] {
            lf.c[(e, e)] -= sys.end_dashpot;
        }
        let (xc0, xs0) = lf.harmonic_response(w, &(-&lin.f0 * lambda), &DVector::zeros(n)).unwrap();
        let effect = (0..n).map(|i| (xc0[i] - xc[i]).abs().max((xs0[i] - xs[i]).abs())).fold(0.0, f64::max);
        eprintln!("Ω {w}: HB against linear {:.2e}, the dashpot's effect {:.2e} (relative)", diff / scale, effect / scale);
        assert!(scale > 0.0 && diff < 1e-6 * scale, "Ω {w}: {:e}", diff / scale);
        assert!(effect > 1e-3 * scale, "Ω {w}: the dashpot changes the response by {:e} only", effect / scale);
        if w == 0.55 {
            let h = 5;
            let (x0, v0) = initial_state(h, &x, n, w);
            let spp = 400;
            let per = 2.0 * PI / w;
            let go = GenAlphaOptions { rho_inf: 0.9, h: per / spp as f64, tol: 1e-12, atol: 1e-18, max_iter: 30, refresh_after: 5 };
            let mut ig = GenAlpha::new(&sys, &lin, go, lambda, w);
            ig.set_state(0.0, &x0, &v0).unwrap();
            let (mut dev, mut xmax) = (0.0f64, 0.0f64);
            for _ in 0..2 * spp {
                ig.step().unwrap();
                let xr = state_at(h, &x, n, (w * ig.t).rem_euclid(2.0 * PI));
                for i in 0..n {
                    dev = dev.max((ig.x[i] - xr[i]).abs());
                    xmax = xmax.max(xr[i].abs());
                }
            }
            eprintln!("integrator on the orbit over 2 periods: deviation {:.2e} relative", dev / xmax);
            assert!(dev < 1e-3 * xmax, "{:e}", dev / xmax);
        }
    }
}
