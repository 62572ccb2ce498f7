//! One-sided (clipped) springs in the AFT samples, and the lift-off (grazing) test function of
//! a branch.
//!
//! **Clipped force** (SPEC §10; NLvib's `unilateralSpring` in `SRC/HB_residual.m`, pyHarm's
//! preloaded `PenaltyUnilateralGap`): `N = max(0, N₀ + k·g)` for a gap coordinate g (N₀ the
//! static preload, N₀ < 0 a clearance), evaluated at every AFT sample. It is continuous and
//! piecewise linear, so its exact AFT derivative per sample is `∂N/∂g = k` where
//! `N₀ + k g > 0` and 0 elsewhere ([`clipped`]; at the kink itself, a set of measure zero, the
//! one-sided value of the contact side is taken, as NLvib's `>= 0`). A model supplies it through
//! [`crate::harmonic::model::HbModel::local`] (value into r or n, slope into the blocks), and
//! its unclipped argument `N₀ + k g` through [`Contacts`].
//!
//! **Lift-off test function** ([`lift_off_margin`]): `φ = min_t min_i (N₀,i + k_i g_i(t))`,
//! the smallest unclipped contact force over the period (N of the contact that comes closest to
//! lifting off). φ > 0: permanent contact (the clipped model is linear there); φ = 0: grazing,
//! the onset of lift-off, a special point of the branch; φ < 0: a contact opens over part of
//! the period. φ is continuous along a branch. On the AFT grid the minimum is refined by the
//! parabola through the smallest sample and its two neighbours (error O(Δτ³) for a smooth
//! g instead of O(Δτ²)). [`locate_lift_off`] finds φ = 0 between two solved points by the
//! Illinois secant in the free parameter with a Newton solve at each iterate (the way an event
//! of the continuation is refined).
//!
//! **Stability of the nonsmooth orbit** ([`floquet_located`]): the monodromy of
//! [`super::stability`] with its step grid cut at the switching instants
//! ([`switching_instants`]: the sign changes of the unclipped forces along the orbit, sampled
//! at `4·steps` points and refined by the Illinois secant to round-off), so that no
//! generalized-α step integrates across the jump of the contact stiffness (which costs O(h)
//! instead of O(h²); measured on NLvib's example in `tests/unilateral_samples.rs`).

use super::basis::eval_coefficients;
use super::model::{HbModel, LocalIn};
use super::problem::solve_fixed;
use super::residual::Hb;
use super::stability::{floquet_with_breaks, Floquet, MonodromyOptions, OrbitView};

/// `(max(0, n0 + k g), slope)` with slope k on the contact side (`n0 + k g ≥ 0`), 0 off it.
#[inline]
pub fn clipped(n0: f64, k: f64, g: f64) -> (f64, f64) {
    let arg = n0 + k * g;
    if arg >= 0.0 {
        (arg, k)
    } else {
        (0.0, 0.0)
    }
}

/// A model read for its one-sided contacts: the unclipped argument `N₀ + k g` of each at a
/// sample, [`HbModel::n_contacts`] and [`HbModel::contact_arguments`] (every [`HbModel`] is
/// one; a smooth model has none, so the functions below see no contact and no switch).
pub trait Contacts: HbModel {}

impl<T: HbModel + ?Sized> Contacts for T {}

/// The unclipped contact forces at the AFT samples of the solution z at (Ω, λ) (`N × n_c`,
/// sample-major); None if the subsystem is singular at a harmonic.
pub fn contact_samples<M: Contacts + ?Sized>(hb: &Hb<M>, z: &[f64], big_omega: f64, lambda: f64) -> Option<Vec<f64>> {
    let e = hb.eval(z, big_omega, lambda, Default::default()).ok()?;
    Some(contact_samples_with(hb, z, &e.u, big_omega, lambda))
}

/// [`contact_samples`] with the interface coefficients `u` of the solution's evaluation (no
/// evaluation of its own).
pub fn contact_samples_with<M: Contacts + ?Sized>(hb: &Hb<M>, z: &[f64], u: &[f64], big_omega: f64, lambda: f64) -> Vec<f64> {
    let model = hb.model;
    let (nq, ni, n, nc) = (model.nq(), model.nu(), hb.basis.n, model.n_contacts());
    let w = big_omega / hb.nu as f64;
    let [qs, qd, qdd] = hb.q_samples(z, w);
    let mut us = [vec![0.0; n * ni], vec![0.0; n * ni], vec![0.0; n * ni]];
    for d in 0..3 {
        hb.basis.synth(u, ni, d, &mut us[d]);
        let f = w.powi(d as i32);
        us[d].iter_mut().for_each(|v| *v *= f);
    }
    let mut out = vec![0.0; n * nc];
    for s in 0..n {
        let inp = LocalIn {
            q: &qs[s * nq..(s + 1) * nq],
            qd: &qd[s * nq..(s + 1) * nq],
            qdd: &qdd[s * nq..(s + 1) * nq],
            u: &us[0][s * ni..(s + 1) * ni],
            ud: &us[1][s * ni..(s + 1) * ni],
            udd: &us[2][s * ni..(s + 1) * ni],
            cos: hb.basis.cos(hb.nu, s),
            sin: hb.basis.sin(hb.nu, s),
            lambda,
        };
        model.contact_arguments(&inp, &mut out[s * nc..(s + 1) * nc]);
    }
    out
}

/// The smallest value over the period of `sign ·` each contact's samples (sign = ±1), refined
/// by the parabola through the extreme sample and its neighbours (module doc), as
/// `(sign · value, contact, phase τ)` of the contact that reaches it; None without contacts.
fn extreme_of_samples(v: &[f64], n: usize, nc: usize, sign: f64) -> Option<(f64, usize, f64)> {
    if nc == 0 || n < 3 {
        return None;
    }
    let mut best: Option<(f64, usize, f64)> = None;
    for i in 0..nc {
        let at = |s: usize| sign * v[s * nc + i];
        let (mut sm, mut vm) = (0, f64::INFINITY);
        for s in 0..n {
            if at(s) < vm {
                vm = at(s);
                sm = s;
            }
        }
        // parabola through the minimum sample and its neighbours (periodic)
        let (f0, f1, f2) = (at((sm + n - 1) % n), vm, at((sm + 1) % n));
        let den = f0 - 2.0 * f1 + f2;
        let (val, off) = if den > 0.0 {
            let off = 0.5 * (f0 - f2) / den;
            (f1 - 0.25 * (f0 - f2) * off, off.clamp(-1.0, 1.0))
        } else {
            (f1, 0.0)
        };
        let tau = (2.0 * std::f64::consts::PI * (sm as f64 + off) / n as f64).rem_euclid(2.0 * std::f64::consts::PI);
        if best.is_none_or(|b| val < b.0) {
            best = Some((val, i, tau));
        }
    }
    best.map(|(val, i, tau)| (sign * val, i, tau))
}

/// The lift-off test function φ (module doc) of the solution z at (Ω, λ), with the contact
/// and phase τ ∈ [0, 2π) of its minimum; None if the subsystem is singular or there is no
/// contact.
pub fn lift_off_margin<M: Contacts + ?Sized>(hb: &Hb<M>, z: &[f64], big_omega: f64, lambda: f64) -> Option<(f64, usize, f64)> {
    if hb.model.n_contacts() == 0 || hb.basis.n < 3 {
        return None;
    }
    let v = contact_samples(hb, z, big_omega, lambda)?;
    extreme_of_samples(&v, hb.basis.n, hb.model.n_contacts(), 1.0)
}

/// The two grazing test functions of a solution (module doc): the smallest unclipped contact
/// force over the period (φ = 0: lift-off onset of a closed contact) and the largest (= 0: the
/// first touch of an open one, a clearance; < 0: every contact open all period), each with its
/// contact and phase.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactExtremes {
    /// (min_t min_i, contact, τ): the lift-off margin φ.
    pub min: (f64, usize, f64),
    /// (max_t of the contact with the largest, contact, τ).
    pub max: (f64, usize, f64),
}

/// [`ContactExtremes`] of the solution z with interface coefficients u at (Ω, λ); None
/// without contacts.
pub fn contact_extremes<M: Contacts + ?Sized>(hb: &Hb<M>, z: &[f64], u: &[f64], big_omega: f64, lambda: f64) -> Option<ContactExtremes> {
    let (n, nc) = (hb.basis.n, hb.model.n_contacts());
    if nc == 0 || n < 3 {
        return None;
    }
    let v = contact_samples_with(hb, z, u, big_omega, lambda);
    Some(ContactExtremes { min: extreme_of_samples(&v, n, nc, 1.0)?, max: extreme_of_samples(&v, n, nc, -1.0)? })
}

/// A located lift-off point: Ω, the solution and φ there.
#[derive(Clone, Debug)]
pub struct LiftOff {
    /// Ω of φ = 0.
    pub big_omega: f64,
    /// The solution there.
    pub z: Vec<f64>,
    /// φ at the returned point (≈ 0).
    pub margin: f64,
    /// Secant iterations.
    pub iterations: usize,
}

/// φ = 0 in Ω at fixed λ between two solved points (Ω_a, z_a), (Ω_b, z_b) of a branch with φ
/// of opposite signs: Illinois secant on Ω, each iterate solved by Newton from the linear
/// interpolation of the bracketing solutions (at most `max_iter`
/// iterations; converged when successive iterates differ by ≤ `tol`). None without a sign change or if a solve fails.
pub fn locate_lift_off<M: Contacts + ?Sized>(hb: &Hb<M>, a: (f64, &[f64]), b: (f64, &[f64]), lambda: f64, tol: f64, max_iter: usize) -> Option<LiftOff> {
    let phi = |w: f64, z: &[f64]| lift_off_margin(hb, z, w, lambda).map(|m| m.0);
    let (mut wa, mut za) = (a.0, a.1.to_vec());
    let (mut wb, mut zb) = (b.0, b.1.to_vec());
    let (mut fa, mut fb) = (phi(wa, &za)?, phi(wb, &zb)?);
    if (fa > 0.0) == (fb > 0.0) {
        return None;
    }
    let zscale = za.iter().chain(&zb).fold(0.0f64, |m, v| m.max(v.abs())).max(1e-12);
    let mut side = 0;
    let mut prev = f64::NAN;
    for it in 1..=max_iter.max(1) {
        let w = (wa * fb - wb * fa) / (fb - fa);
        let t = (w - wa) / (wb - wa);
        let z0: Vec<f64> = za.iter().zip(&zb).map(|(x, y)| x + t * (y - x)).collect();
        let s = solve_fixed(hb, &z0, w, lambda, 1e-12, zscale, 40)?;
        let f = phi(w, &s.z)?;
        if (wb - wa).abs() <= tol || f == 0.0 || (w - prev).abs() <= tol {
            return Some(LiftOff { big_omega: w, z: s.z, margin: f, iterations: it });
        }
        if (f > 0.0) == (fb > 0.0) {
            wb = w;
            zb = s.z;
            fb = f;
            if side == -1 {
                fa *= 0.5;
            }
            side = -1;
        } else {
            wa = w;
            za = s.z;
            fa = f;
            if side == 1 {
                fb *= 0.5;
            }
            side = 1;
        }
        prev = w;
    }
    None
}

/// The unclipped contact forces at time t of an orbit (n_c).
fn arguments_at<M: Contacts + ?Sized>(model: &M, orb: &OrbitView, t: f64, out: &mut [f64]) {
    let (nq, ni) = (model.nq(), model.nu());
    let w = orb.big_omega / orb.nu as f64;
    let mut q = [vec![0.0; nq], vec![0.0; nq], vec![0.0; nq]];
    let mut u = [vec![0.0; ni], vec![0.0; ni], vec![0.0; ni]];
    for d in 0..3 {
        eval_coefficients(orb.h, orb.q, nq, w * t, d, &mut q[d]);
        if ni > 0 {
            eval_coefficients(orb.h, orb.u, ni, w * t, d, &mut u[d]);
        }
        let f = w.powi(d as i32);
        q[d].iter_mut().for_each(|v| *v *= f);
        u[d].iter_mut().for_each(|v| *v *= f);
    }
    let ph = orb.big_omega * t;
    let inp = LocalIn { q: &q[0], qd: &q[1], qdd: &q[2], u: &u[0], ud: &u[1], udd: &u[2], cos: ph.cos(), sin: ph.sin(), lambda: orb.lambda };
    model.contact_arguments(&inp, out);
}

/// The instants in [0, T_b) where an unclipped contact force of the orbit changes sign (lift-off
/// and landing), sorted: sign changes between `samples` uniform instants, each refined by the
/// Illinois secant (at most 100 iterations) to round-off in t.
pub fn switching_instants<M: Contacts + ?Sized>(model: &M, orb: &OrbitView, samples: usize) -> Vec<f64> {
    let nc = model.n_contacts();
    let period = 2.0 * std::f64::consts::PI * orb.nu as f64 / orb.big_omega;
    let n = samples.max(8);
    let dt = period / n as f64;
    if nc == 0 || !(period.is_finite() && period > 0.0) {
        return Vec::new();
    }
    let mut vals = vec![0.0; n * nc];
    for s in 0..n {
        arguments_at(model, orb, s as f64 * dt, &mut vals[s * nc..(s + 1) * nc]);
    }
    let mut buf = vec![0.0; nc];
    let mut out = Vec::new();
    for i in 0..nc {
        for s in 0..n {
            let (fa0, fb0) = (vals[s * nc + i], vals[((s + 1) % n) * nc + i]);
            if (fa0 > 0.0) == (fb0 > 0.0) {
                continue;
            }
            let mut g = |t: f64| {
                arguments_at(model, orb, t, &mut buf);
                buf[i]
            };
            // the bracket to 4 ε of the period (at most 1e−15 of it)
            let tol = (4.0 * f64::EPSILON).max(1e-15) * period;
            let last = crate::roots::illinois(&mut g, s as f64 * dt, (s + 1) as f64 * dt, fa0, fb0, tol, 100).last;
            out.push(last.rem_euclid(period));
        }
    }
    out.sort_by(|a, b| a.total_cmp(b));
    out
}

/// Floquet multipliers of a nonsmooth orbit with the switching instants resolved (module
/// doc): [`super::stability::floquet`] on step grids cut at [`switching_instants`].
pub fn floquet_located<M: Contacts + ?Sized>(model: &M, orb: &OrbitView, o: &MonodromyOptions, tick: &mut dyn FnMut() -> bool) -> Option<Floquet> {
    floquet_located_to(model, orb, o, 0, tick)
}

/// [`floquet_located`] refined at least to `min_steps` (as [`super::stability::floquet_to`]).
pub fn floquet_located_to<M: Contacts + ?Sized>(model: &M, orb: &OrbitView, o: &MonodromyOptions, min_steps: usize, tick: &mut dyn FnMut() -> bool) -> Option<Floquet> {
    let breaks = located_breaks(model, orb, o);
    floquet_with_breaks(model, orb, o, min_steps, &breaks, tick)
}

/// The switching instants [`floquet_located`] cuts its grids at: sign changes among
/// `4 · max(max_steps, steps, 64)` uniform instants, refined.
pub fn located_breaks<M: Contacts + ?Sized>(model: &M, orb: &OrbitView, o: &MonodromyOptions) -> Vec<f64> {
    switching_instants(model, orb, 4 * o.max_steps.max(o.steps).max(64))
}
