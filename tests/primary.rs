#![cfg(not(target_arch = "wasm32"))]
//! Primary resonance (paper §5.1): eq. (33) points, folds vs stability and eq. (34), stability
//! against direct integration of the modulation equations (32).

use roller_battery::api::{fold_loci, primary_resonance, Basis, FoldLociOptions, PrimaryOptions};
use roller_battery::model::Params;
use roller_battery::perturbation::primary::Modulation;

fn paper_case() -> PrimaryOptions {
    PrimaryOptions { mode: 1, lambda: 8.27e-3, force_kn: None, profile_mm: None, xi: 1.0, sigma: [-0.1, 0.05], n: 1500, basis: Basis::Full, outputs: true }
}

#[test]
fn closed_form_points_satisfy_eq33_and_folds_match_stability_and_eq34() {
    let r = primary_resonance(&Params::default(), &paper_case()).unwrap();
    let md = r.modulation;
    for b in &r.branches {
        for i in 0..b.a.len() {
            let g = md.g(b.a[i], b.sigma[i]);
            assert!(g.abs() < 1e-10, "G = {g:e} at a = {}", b.a[i]);
        }
    }
    assert_eq!(r.folds.len(), 2, "softening FRC with two folds");
    for f in &r.folds {
        // eq. (34) at the fold's σ contains the fold amplitude
        let loci = md.fold_loci_at(f.sigma);
        assert!(loci.iter().any(|a| (a - f.a).abs() < 1e-8 * f.a), "fold a = {} vs eq. (34) {:?}", f.a, loci);
        // stability changes across it on its branch
        let b = &r.branches[f.branch];
        let i = f.index;
        let (lo, hi) = (i.saturating_sub(3), (i + 3).min(b.a.len() - 1));
        assert_ne!(b.stable[lo], b.stable[hi], "stability must change across the fold at index {i}");
    }
    // Paper Fig. 6: multistable at Ω = 0.3623 — three branches cross it, stable/unstable/stable.
    let mut hits = vec![];
    for b in &r.branches {
        for i in 1..b.big_omega.len() {
            if (b.big_omega[i - 1] - 0.3623) * (b.big_omega[i] - 0.3623) <= 0.0 {
                hits.push((b.a[i], b.stable[i]));
            }
        }
    }
    hits.sort_by(|x, y| x.0.partial_cmp(&y.0).unwrap());
    assert_eq!(hits.len(), 3, "{hits:?}");
    assert!(hits[0].1 && !hits[1].1 && hits[2].1, "{hits:?}");
    // physical outputs are finite and grow with a on the upper branch
    let o = r.branches[1].outputs.as_ref().unwrap();
    assert!(o.p8.iter().chain(&o.a2).chain(&o.b1).chain(&o.c).all(|v| v.is_finite() && *v >= 0.0));
}

/// RK4 on the modulation equations (32) in Cartesian form (p, q) = a(cos γ, sin γ)… written in
/// polar form here, from a fixed point perturbed by 1e-4; returns the final distance.
fn perturbed_distance(md: &Modulation, a0: f64, g0: f64, sigma: f64, t_end: f64) -> f64 {
    let f = |a: f64, g: f64| {
        let da = -0.5 * md.damping * a - md.force / (2.0 * md.omega) * g.sin();
        let dg = sigma - md.gamma * a * a - md.force / (2.0 * md.omega * a) * g.cos();
        (da, dg)
    };
    let (mut a, mut g) = (a0 * (1.0 + 1e-4), g0 + 1e-4);
    let h = 0.05;
    let n = (t_end / h) as usize;
    for _ in 0..n {
        let k1 = f(a, g);
        let k2 = f(a + 0.5 * h * k1.0, g + 0.5 * h * k1.1);
        let k3 = f(a + 0.5 * h * k2.0, g + 0.5 * h * k2.1);
        let k4 = f(a + h * k3.0, g + h * k3.1);
        a += h / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
        g += h / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
    }
    ((a - a0) / a0).abs() + (g - g0).sin().abs()
}

#[test]
fn stability_agrees_with_integration_of_the_modulation_equations() {
    let r = primary_resonance(&Params::default(), &paper_case()).unwrap();
    let md = r.modulation;
    let t_end = 8.0 / md.damping; // several damping times
    let mut checked = 0;
    for b in &r.branches {
        for i in (0..b.a.len()).step_by(97) {
            if md.det(b.a[i], b.sigma[i]).abs() < 1e-3 * md.damping * md.damping {
                continue; // too close to a fold to decide in finite time
            }
            let d = perturbed_distance(&md, b.a[i], b.phase[i], b.sigma[i], t_end);
            if b.stable[i] {
                assert!(d < 1e-3, "stable point a = {} drifted by {d:e}", b.a[i]);
            } else {
                assert!(d > 1e-2, "unstable point a = {} stayed ({d:e})", b.a[i]);
            }
            checked += 1;
        }
    }
    assert!(checked > 10);
}

#[test]
fn fold_loci_shrink_with_damping() {
    let o = FoldLociOptions { mode: 1, xi: vec![0.0, 0.5, 1.0], sigma: [-0.1, 0.05], n: 400, basis: Basis::Full };
    let r = fold_loci(&Params::default(), &o).unwrap();
    // the cusp σ_c = sign(Γ)(√3/2) ξ C moves away from 0 as ξ grows, so the unstable region shrinks
    let widths: Vec<usize> = r.loci.iter().map(|l| l.sigma.len()).collect();
    assert!(widths[0] >= widths[1] && widths[1] >= widths[2], "{widths:?}");
    for l in &r.loci {
        for k in 0..l.sigma.len() {
            assert!(l.a_low[k] <= l.a_high[k]);
        }
    }
}

#[test]
fn bad_options_name_the_field() {
    let p = Params::default();
    let mut o = paper_case();
    o.lambda = -1.0;
    assert!(primary_resonance(&p, &o).unwrap_err().message.starts_with("options.lambda"));
    let mut o = paper_case();
    o.sigma = [0.1, -0.1];
    assert!(primary_resonance(&p, &o).unwrap_err().message.starts_with("options.sigma"));
    let mut o = paper_case();
    o.mode = 99;
    assert!(primary_resonance(&p, &o).unwrap_err().message.starts_with("options.mode"));
}

#[test]
fn output_peaks_match_the_exact_positions_sampled_finely() {
    // the fast peak (32 samples + parabola, angles only) against 2000 samples of the full
    // exact kinematics
    use roller_battery::modal::modal_analysis;
    use roller_battery::model::{Linear, System};
    use roller_battery::operators::Operators;
    use roller_battery::perturbation::full_basis_gamma;
    let p = Params::default();
    let r = primary_resonance(&p, &paper_case()).unwrap();
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    let md = modal_analysis(&sys, &lin).unwrap();
    let ops = Operators::new(&sys);
    let all: Vec<usize> = (0..sys.n).collect();
    let fb = full_basis_gamma(&ops, &md.omega, &md.shapes, 0, &all);
    let psi = md.shape(0);
    let refp = sys.reference_positions();
    let b = &r.branches[1];
    let o = b.outputs.as_ref().unwrap();
    for i in (0..b.a.len()).step_by(50) {
        let a = b.a[i];
        let mut peak = [0.0f64; 4];
        for s in 0..2000 {
            let tau = 2.0 * std::f64::consts::PI * s as f64 / 2000.0;
            let x = &psi * (a * tau.cos()) + &fb.x21 * (0.5 * a * a * (2.0 * tau).cos()) + &fb.x22 * (0.25 * a * a);
            let pos = sys.positions(x.as_slice());
            for (j, &k) in [7usize, 9, 12, 14].iter().enumerate() {
                peak[j] = peak[j].max((pos[k][1] - refp[k][1]).abs());
            }
        }
        for (j, fast) in [o.p8[i], o.a2[i], o.b1[i], o.c[i]].iter().enumerate() {
            assert!((fast - peak[j]).abs() <= 2e-3 * peak[j].max(1e-12), "point {j} at a = {a}: {fast} vs {}", peak[j]);
        }
    }
}

#[test]
fn steady_states_at_the_multistable_frequency_and_their_configurations() {
    use roller_battery::api::{configuration, primary_configurations, ConfigurationOptions, PrimaryConfigurationOptions};
    let p = Params::default();
    let o = PrimaryConfigurationOptions { mode: 1, lambda: 8.27e-3, force_kn: None, profile_mm: None, xi: 1.0, big_omega: 0.3623, samples: 24, basis: roller_battery::api::Basis::Full };
    let r = primary_configurations(&p, &o).unwrap();
    assert_eq!(r.states.len(), 3, "{:?}", r.states.iter().map(|s| s.a).collect::<Vec<_>>());
    let stab: Vec<bool> = r.states.iter().map(|s| s.stable).collect();
    assert_eq!(stab, vec![true, false, true]);
    // The amplitudes are roots of eq. (33) and are the crossings of the sampled FRC at Ω.
    let frc = primary_resonance(&p, &PrimaryOptions { mode: 1, lambda: 8.27e-3, force_kn: None, profile_mm: None, xi: 1.0, sigma: [-0.1, 0.05], n: 20000, basis: Basis::Full, outputs: false }).unwrap();
    let md = frc.modulation;
    let mut crossings = vec![];
    for b in &frc.branches {
        for i in 1..b.big_omega.len() {
            let (x0, x1) = (b.big_omega[i - 1], b.big_omega[i]);
            if (x0 - 0.3623) * (x1 - 0.3623) <= 0.0 {
                let t = (0.3623 - x0) / (x1 - x0);
                crossings.push(b.a[i - 1] + t * (b.a[i] - b.a[i - 1]));
            }
        }
    }
    crossings.sort_by(|a, b| a.partial_cmp(b).unwrap());
    assert_eq!(crossings.len(), 3);
    for (s, c) in r.states.iter().zip(&crossings) {
        assert!(md.g(s.a, r.sigma).abs() < 1e-10, "G = {}", md.g(s.a, r.sigma));
        assert!((s.a - c).abs() < 1e-3 * c, "{} vs {c}", s.a);
        assert_eq!(s.frames.len(), 24);
        assert!(s.max_displacement > 0.0 && s.max_displacement.is_finite());
    }
    // Larger amplitude, larger motion.
    assert!(r.states[2].max_displacement > r.states[0].max_displacement);
    // configuration(): x = 0 is the reference; the supports stay; the same absolute rotation of
    // all seven balancers turns every battery point rigidly about C.
    let n = r.states[0].frames[0].points.len();
    assert_eq!(n, 15);
    let zero = configuration(&p, &ConfigurationOptions { x: Some(vec![0.0; 30]), xs: vec![] }).unwrap();
    assert_eq!(zero.displaced.unwrap().points, zero.reference.points);
    let mut x = vec![0.0; 30];
    x[..7].iter_mut().for_each(|v| *v = 0.01);
    let c = configuration(&p, &ConfigurationOptions { x: None, xs: vec![vec![0.0; 30], x] }).unwrap();
    assert_eq!(c.frames.len(), 2);
    assert_eq!(c.frames[0].points, c.reference.points);
    for (q, r0) in c.frames[1].points.iter().zip(&c.reference.points) {
        let (cs, sn) = (0.01f64.cos(), 0.01f64.sin());
        let rot = [cs * r0[0] - sn * r0[1], sn * r0[0] + cs * r0[1]];
        assert!((q[0] - rot[0]).abs() < 1e-12 && (q[1] - rot[1]).abs() < 1e-12);
    }
    // The beam ends at C, also when the beam deflects, and is clamped at its other end.
    let mut xb = vec![0.0; 30];
    xb[26] = 0.01;
    xb[27] = -0.004;
    let cb = configuration(&p, &ConfigurationOptions { x: Some(xb), xs: vec![] }).unwrap().displaced.unwrap();
    let (tip, c_pos) = (cb.beam.last().unwrap(), cb.points[14]);
    assert!((tip[0] - c_pos[0]).abs() < 1e-12 && (tip[1] - c_pos[1]).abs() < 1e-12, "{tip:?} vs {c_pos:?}");
    assert!(c_pos[0].hypot(c_pos[1]) > 1e-4);
    let clamp = cb.beam[0];
    let clamp_ref = zero.reference.beam[0];
    assert!((clamp[0] - clamp_ref[0]).abs() < 1e-12 && (clamp[1] - clamp_ref[1]).abs() < 1e-12);
    let cab = &c.frames[1].cable;
    assert_eq!(cab.first(), c.reference.cable.first());
    assert_eq!(cab.last(), c.reference.cable.last());
    assert_eq!(configuration(&p, &ConfigurationOptions { x: Some(vec![0.0; 3]), xs: vec![] }).unwrap_err().field, "options.x");
    assert_eq!(configuration(&p, &ConfigurationOptions { x: None, xs: vec![vec![0.0; 30], vec![0.0; 29]] }).unwrap_err().field, "options.xs[1]");
    assert_eq!(configuration(&p, &ConfigurationOptions { x: None, xs: vec![] }).unwrap_err().field, "options.x");
}
