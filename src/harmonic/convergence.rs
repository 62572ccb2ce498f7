//! The discretization check of a harmonic-balance solution of a contact problem: the same
//! solution re-solved with more harmonics and with more samples, and the relative changes of
//! an amplitude and of the smallest contact force.
//!
//! For a solution Q at (H, N) (Ω, λ fixed), Newton ([`super::problem::solve_fixed`]) from Q
//! (padded with zero harmonics) at (H + ΔH, N) and at (H, 2N); reported:
//! `δa_H = |a(H+ΔH, N) − a(H, N)|/|a(H, N)|`, `δa_N = |a(H, 2N) − a(H, N)|/|a(H, N)|` for the
//! amplitude a of harmonic k of coordinate i, and the like for the lift-off margin φ (the
//! smallest unclipped contact force, [`super::unilateral::lift_off_margin`]; = min N while
//! every contact stays closed), relative to |φ(H, N)|. The truncation error of a solution
//! with a slope jump decays only algebraically in H (the force's harmonics fall as k⁻², the
//! response's as k⁻⁴; Krack & Gross 2019, §3.4 and §4.3 on non-smooth forces) and the AFT
//! error of a kink algebraically in N (O(N⁻²)): the two changes estimate the two errors
//! separately (Colonna et al., Appl. Sci. 2025: with intermittent contact the sampling limits
//! first). A pass is both below the caller's tolerance.

use super::problem::solve_fixed;
use super::residual::Hb;
use super::unilateral::{lift_off_margin, Contacts};

/// One discretization's values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Discretized {
    /// H.
    pub h: usize,
    /// N.
    pub n: usize,
    /// The amplitude a.
    pub amplitude: f64,
    /// The lift-off margin φ (min over the period of the unclipped contact force).
    pub margin: f64,
}

/// The convergence report (module doc).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConvergenceReport {
    /// At (H, N), (H + ΔH, N), (H, 2N).
    pub runs: [Discretized; 3],
    /// δa_H.
    pub amplitude_h: f64,
    /// δa_N.
    pub amplitude_n: f64,
    /// δφ_H.
    pub margin_h: f64,
    /// δφ_N.
    pub margin_n: f64,
}

/// Amplitude of harmonic k ≥ 1 of coordinate i of the coefficients z (slots × n_q).
pub fn harmonic_amplitude(z: &[f64], nq: usize, k: usize, i: usize) -> f64 {
    z[(2 * k - 1) * nq + i].hypot(z[2 * k * nq + i])
}

/// The report for the solution z of `hb` at (Ω, λ) with ΔH = `dh`, for the amplitude of
/// harmonic k of coordinate i (module doc); None if a re-solve fails (each: Newton to 1e−12,
/// at most 40 iterations).
pub fn convergence_report<M: Contacts + ?Sized>(hb: &Hb<M>, z: &[f64], big_omega: f64, lambda: f64, dh: usize, k: usize, i: usize) -> Option<ConvergenceReport> {
    let nq = hb.model.nq();
    convergence_report_by(hb, z, big_omega, lambda, dh, false, &|_, z| Some(harmonic_amplitude(z, nq, k, i)))
}

/// [`convergence_report`] for any amplitude `amplitude(hb, z)` of a solution z of `hb` (e.g. a
/// modal amplitude of the full coefficients; None: not available, the report is None).
/// `damped`: a re-solve whose undamped Newton fails is retried by the damped Newton of
/// [`super::damped_newton`] (at most 60 iterations; stiff contacts near grazing).
pub fn convergence_report_by<M: Contacts + ?Sized>(hb: &Hb<M>, z: &[f64], big_omega: f64, lambda: f64, dh: usize, damped: bool, amplitude: &dyn Fn(&Hb<M>, &[f64]) -> Option<f64>) -> Option<ConvergenceReport> {
    let [base, more_h, more_n] = discretization_runs(hb, z, big_omega, lambda, dh, damped, amplitude);
    let (base, more_h, more_n) = (base?, more_h?, more_n?);
    let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
    Some(ConvergenceReport {
        runs: [base, more_h, more_n],
        amplitude_h: rel(more_h.amplitude, base.amplitude),
        amplitude_n: rel(more_n.amplitude, base.amplitude),
        margin_h: rel(more_h.margin, base.margin),
        margin_n: rel(more_n.margin, base.margin),
    })
}

/// The three runs of the report at (H, N), (H + ΔH, N_h), (H, 2N) (N_h = N if N > 2(H + ΔH),
/// else the default rule's), each None if its Newton fails (the second and third start from
/// z, zero-padded).
pub fn discretization_runs<M: Contacts + ?Sized>(hb: &Hb<M>, z: &[f64], big_omega: f64, lambda: f64, dh: usize, damped: bool, amplitude: &dyn Fn(&Hb<M>, &[f64]) -> Option<f64>) -> [Option<Discretized>; 3] {
    let model = hb.model;
    let (h, n) = (hb.basis.h, hb.basis.n);
    let scale = z.iter().fold(0.0f64, |m, v| m.max(v.abs())).max(1e-12);
    let run = |b: &Hb<M>, z: &[f64]| -> Option<Discretized> {
        let mut zz = z.to_vec();
        zz.resize(b.dim(), 0.0);
        let s = solve_fixed(b, &zz, big_omega, lambda, 1e-12, scale, 40).or_else(|| if damped { super::damped_newton::solve_damped(b, &zz, big_omega, lambda, 1e-12, 1e-9, scale, 60) } else { None })?;
        let margin = lift_off_margin(b, &s.z, big_omega, lambda)?.0;
        Some(Discretized { h: b.basis.h, n: b.basis.n, amplitude: amplitude(b, &s.z)?, margin })
    };
    // more harmonics on the same N (the default rule's N if N is too small for H + ΔH)
    [run(hb, z), run(&Hb::new(model, h + dh, samples_for(h, n, dh), hb.nu), z), run(&Hb::new(model, h, 2 * n, hb.nu), z)]
}

/// N of the run with H + ΔH: N if N > 2(H + ΔH), else the default rule's for H + ΔH.
pub fn samples_for(h: usize, n: usize, dh: usize) -> usize {
    if n > 2 * (h + dh) {
        n
    } else {
        super::options::default_samples(h + dh)
    }
}
