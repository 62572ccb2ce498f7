//! A branch of periodic responses: its start, its continuation in Ω or λ, the Floquet
//! multipliers of every point and its bifurcations (Seydel 2010, ch. 7; Kuznetsov, *Elements
//! of Applied Bifurcation Theory*, 3rd ed., 2004, §4–5 for maps).
//!
//! - **Start**: Newton at the first parameter value from rest (one step gives the linear
//!   response); if that fails, the load is raised from 1e−3 λ in ≤ 40 geometric stages, and
//!   if that fails too (a frequency response), the force response at the first Ω is continued
//!   from 1e−3 λ to λ through its folds.
//! - **Continuation**: [`super::continuation::trace`] on `R(Q; p) = 0`, the harmonic
//!   coefficients sharing one adaptive scale, the parameter scaled by its range.
//! - **Stability** of each point: the multipliers ρ of the monodromy matrix
//!   ([`super::stability::monodromy`]); stable iff every |ρ| < 1.
//! - **Special points** (test functions, refined where they change sign):
//!   - LP, fold: the parameter component of the tangent (a real multiplier through +1);
//!   - BP, branch point: `det [R_Q R_p; tᵀ]` (the continuation's own test);
//!   - PD, period doubling (a real multiplier through −1), ν = 1 only: the determinant of the
//!     odd-harmonic block of Ω/2 ([`super::residual::Hb::odd_jacobian`]), exact for the
//!     harmonic balance (no time discretization), normalized as `sign · |det|^{1/m}`;
//!   - NS, Neimark–Sacker (a complex pair through the unit circle):
//!     `Π_{complex pairs, Im ρ > 0} (1 − |ρ|)` from the monodromy multipliers (unchanged when
//!     a stable pair becomes real).

use crate::continuation::arclength::{trace, trace_from, ArcCurve, ArcSettings, ArcStop, Observation, TEST_BP};
use super::model::HbModel;
use super::problem::{solve_fixed, Free, HbArc};
use super::residual::{Hb, HbEval};
use super::stability::{eigenvalues, monodromy, MonodromyOptions, OrbitView};
use nalgebra::{Complex, DVector};

/// How stability is computed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum StabilityMethod {
    /// Monodromy matrix (default).
    Monodromy(MonodromyOptions),
    /// Not computed.
    Off,
}

/// Options of a branch.
#[derive(Clone, Debug)]
pub struct BranchOptions {
    /// The free parameter and the fixed one.
    pub free: Free,
    /// Range of the free parameter.
    pub range: [f64; 2],
    /// Start at the upper end of the range and continue downward.
    pub from_max: bool,
    /// Largest step (scaled arclength; the parameter is scaled by its range).
    pub h_max: f64,
    /// Step cap.
    pub max_steps: usize,
    /// Stability.
    pub stability: StabilityMethod,
    /// Period-doubling test (ν = 1).
    pub detect_pd: bool,
    /// Runaway bound on the nonlinear coordinates (|q| over the period).
    pub max_amplitude: f64,
    /// Newton tolerance (scaled correction).
    pub tol: f64,
    /// End the branch at its first period doubling (a threshold search).
    pub stop_at_pd: bool,
    /// For a branch born at a pitchfork of its parent (a period doubling, seen in the Ω/2
    /// basis): the side of the bifurcation value, +1 (parameter above it) or −1, on which the
    /// parent is stable. By exchange of stability (Seydel 2010, §2.6; Kuznetsov 2004, §4.4) the
    /// new branch then starts with one real multiplier beyond +1 if it heads to that side
    /// (subcritical) and none if it heads to the other (supercritical); this is its reference
    /// count for the verdicts instead of its first monodromy (whose multiplier at +1 the time
    /// discretization may put on either side). None: the first point's monodromy.
    pub parent_stable_side: Option<f64>,
}

/// Kind of special point.
#[cfg_attr(test, derive(ts_rs::TS))]
#[cfg_attr(test, ts(rename = "PeriodicSpecialKind"))]
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum SpecialKind {
    /// Fold.
    LP,
    /// Branch point.
    BP,
    /// Period doubling.
    PD,
    /// Neimark–Sacker.
    NS,
}

/// One periodic solution.
#[derive(Clone, Debug)]
pub struct HbPoint {
    /// Ω.
    pub big_omega: f64,
    /// λ.
    pub lambda: f64,
    /// Harmonic coefficients of q (slots × n_q).
    pub z: Vec<f64>,
    /// Floquet multipliers (empty without stability).
    pub multipliers: Vec<Complex<f64>>,
    /// Stable (None without stability).
    pub stable: Option<bool>,
    /// Newton iterations of its corrector.
    pub iterations: usize,
    /// ‖R‖∞.
    pub residual: f64,
    /// Unit tangent (scaled), for branch switching.
    pub tangent: Vec<f64>,
}

/// A refined special point.
#[derive(Clone, Debug)]
pub struct HbSpecial {
    /// Kind.
    pub kind: SpecialKind,
    /// Index of the point on the branch.
    pub index: usize,
}

/// A branch.
#[derive(Clone, Debug)]
pub struct HbBranch {
    /// ν of the basis (ω_b = Ω/ν).
    pub nu: usize,
    /// Points in continuation order (special points included).
    pub points: Vec<HbPoint>,
    /// Special points.
    pub special: Vec<HbSpecial>,
    /// Why it ended.
    pub stop: ArcStop,
    /// Accepted and rejected steps.
    pub steps: usize,
    /// Rejected steps.
    pub rejected: usize,
    /// Jacobian evaluations of the continuation (correctors and tangents).
    pub jacobians: usize,
}

/// Failure before the first point.
#[derive(Clone, Debug, PartialEq)]
pub enum BranchError {
    /// Newton did not converge at the first parameter value, even with the load ramp.
    NoStart { big_omega: f64, lambda: f64 },
    /// The continuation could not start (singular Jacobian).
    Singular,
}

impl std::fmt::Display for BranchError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            BranchError::NoStart { big_omega, lambda } => write!(f, "no periodic solution converged at Omega = {}, lambda = {}", crate::text::num(*big_omega), crate::text::num(*lambda)),
            BranchError::Singular => write!(f, "the harmonic-balance Jacobian is singular at the starting point"),
        }
    }
}

/// `sign(det A) · |det A|^{1/m}` from an LU factorization (a continuous, sign-changing
/// normalized determinant).
pub fn normalized_det(a: nalgebra::DMatrix<f64>) -> f64 {
    let m = a.nrows();
    if m == 0 {
        return 1.0;
    }
    let lu = a.lu();
    let u = lu.u();
    let mut sign = if lu.p().determinant::<f64>() < 0.0 { -1.0 } else { 1.0 };
    let mut logs = 0.0;
    for i in 0..m {
        let d = u[(i, i)];
        if d == 0.0 {
            return 0.0;
        }
        if d < 0.0 {
            sign = -sign;
        }
        logs += d.abs().ln();
    }
    sign * (logs / m as f64).exp()
}

/// Multipliers of the orbit (Q = z at Ω, λ) with its interface motion `u` (from its
/// evaluation).
pub fn orbit_multipliers<M: HbModel + ?Sized>(hb: &Hb<M>, z: &[f64], u: &[f64], big_omega: f64, lambda: f64, o: &MonodromyOptions) -> Option<Vec<Complex<f64>>> {
    let orb = OrbitView { h: hb.basis.h, q: z, u, big_omega, lambda, nu: hb.nu };
    eigenvalues(&monodromy(hb.model, &orb, o)?)
}

/// Neimark–Sacker test of a set of multipliers (genuinely complex pairs only).
pub fn ns_test(mult: &[Complex<f64>]) -> f64 {
    mult.iter().filter(|r| r.im > 0.0 && genuinely_complex(r)).map(|r| 1.0 - r.norm()).product()
}

/// The period-doubling test at a point of an Ω-periodic branch, from its evaluation with the
/// Jacobian.
pub fn pd_test<M: HbModel + ?Sized>(hb: &Hb<M>, e: &HbEval, big_omega: f64) -> f64 {
    match hb.odd_jacobian(e, big_omega) {
        Some(j) => normalized_det(j),
        None => f64::NAN,
    }
}

/// What the observer keeps of a point.
#[derive(Clone, Debug)]
struct Payload {
    /// Monodromy multipliers.
    mult: Vec<Complex<f64>>,
    /// Period-doubling test (sign: parity of the real multipliers beyond −1).
    pd: f64,
}

/// Angle below which a complex pair counts as a real pair split by the time discretization
/// (module doc).
pub const SPLIT_ANGLE: f64 = 0.1;

/// Whether a multiplier is a "genuinely complex" one for the verdict and the NS test.
pub fn genuinely_complex(r: &Complex<f64>) -> bool {
    r.im.abs() > SPLIT_ANGLE.sin() * r.norm()
}

/// Stability verdicts along a curve (module doc): the parity of the real multipliers beyond
/// +1 (and −1) from the signs of the exact harmonic-balance determinants, counted from the
/// first point's monodromy; complex pairs from the monodromy.
fn verdicts(curve: &ArcCurve<Payload>, with_stability: bool, with_pd: bool, parent_side: Option<f64>, param: usize) -> Vec<Option<bool>> {
    if !with_stability {
        return vec![None; curve.points.len()];
    }
    // reference: the first point whose real multipliers are all 0.01 away from ±1 (a branch
    // born at a bifurcation starts with one at ±1)
    let clear = |m: &[Complex<f64>]| !m.is_empty() && m.iter().all(|r| genuinely_complex(r) || ((r.re - 1.0).abs() > 0.01 && (r.re + 1.0).abs() > 0.01));
    let count = |m: &[Complex<f64>], plus: bool| m.iter().filter(|r| !genuinely_complex(r) && if plus { r.re > 1.0 } else { r.re < -1.0 }).count();
    let (r0, n_plus0, n_minus0) = match (parent_side, curve.points.len() >= 2) {
        (Some(side), true) => {
            // exchange of stability at the pitchfork the branch starts from
            let dir = (curve.points[1].y[param] - curve.points[0].y[param]).signum();
            (0, usize::from(dir == side), count(&curve.points[0].obs.payload.mult, false))
        }
        _ => {
            let r0 = curve.points.iter().position(|p| clear(&p.obs.payload.mult)).unwrap_or(0);
            let first = &curve.points[r0].obs.payload;
            (r0, count(&first.mult, true), count(&first.mult, false))
        }
    };
    let first = &curve.points[r0].obs.payload;
    // sign of det R_Q: for the unit tangent t of [R_Q R_p], det R_Q = t_p det [R_Q R_p; tᵀ]
    // (Schur complement: t_p − t_Qᵀ R_Q⁻¹ R_p = t_p + |t_Q|²/t_p = 1/t_p), the continuation's
    // tangent component and bordered determinant (scaling the columns keeps the signs)
    let detq = |p: &crate::harmonic::continuation::ArcPoint<Payload>| (p.t[param] * p.det_sign).signum();
    let (s_q0, s_pd0) = (detq(&curve.points[r0]), first.pd.signum());
    curve
        .points
        .iter()
        .map(|p| {
            let pl = &p.obs.payload;
            if pl.mult.is_empty() {
                return None;
            }
            let parity = |s: f64, s0: f64, n0: usize| (n0 + usize::from(s.is_finite() && s0.is_finite() && s != s0)) % 2;
            let plus_odd = parity(detq(p), s_q0, n_plus0) == 1;
            let minus_odd = with_pd && parity(pl.pd.signum(), s_pd0, n_minus0) == 1;
            // an even count can still be two or more: take the monodromy's count then
            let plus_many = count(&pl.mult, true) >= 2;
            let minus_many = count(&pl.mult, false) >= 2 || (!with_pd && count(&pl.mult, false) >= 1);
            let complex_out = pl.mult.iter().any(|r| genuinely_complex(r) && r.norm() > 1.0);
            Some(!(plus_odd || minus_odd || plus_many || minus_many || complex_out))
        })
        .collect()
}

/// Newton at fixed (Ω, λ) from rest, with a load ramp if needed.
pub fn start_point<M: HbModel + ?Sized>(hb: &Hb<M>, big_omega: f64, lambda: f64, tol: f64) -> Option<Vec<f64>> {
    let zero = vec![0.0; hb.dim()];
    if let Some(s) = solve_fixed(hb, &zero, big_omega, lambda, tol, 1e-12, 30) {
        return Some(s.z);
    }
    // ramp: λ_k = λ (1e−3)^{1 − k/K}, doubling the stages when a stage fails
    for stages in [10usize, 20, 40] {
        let mut z = zero.clone();
        let mut ok = true;
        for k in 0..=stages {
            let lk = lambda * 1e-3f64.powf(1.0 - k as f64 / stages as f64);
            match solve_fixed(hb, &z, big_omega, lk, tol, 1e-12, 30) {
                Some(s) => z = s.z,
                None => {
                    ok = false;
                    break;
                }
            }
        }
        if ok {
            return Some(z);
        }
    }
    None
}

/// How a branch starts.
#[derive(Clone, Debug)]
pub enum Start {
    /// From rest at the first parameter value ([`start_point`]).
    Rest,
    /// From coefficients solving R = 0 (refined by Newton) at the first parameter value.
    At(Vec<f64>),
    /// From a point (coefficients, parameter value) in a direction (coefficients' part; the
    /// parameter's component zero): a branch switch at a pitchfork, whose first point solves
    /// R = 0 at a step h0 along the direction.
    Switch { z: Vec<f64>, p: f64, dir: Vec<f64> },
}

/// A start at (Ω, λ) reached along the force response at fixed Ω from 1e−3 λ (pseudo-arclength
/// through its folds): for windows whose first Ω has a strongly nonlinear response, where
/// Newton and the load ramp of [`start_point`] fail. Frequency responses only.
fn load_path_start<M: HbModel + ?Sized>(hb: &Hb<M>, o: &BranchOptions, big_omega: f64, lambda: f64) -> Option<Vec<f64>> {
    if !matches!(o.free, Free::Omega { .. }) {
        return None;
    }
    let lo = BranchOptions { free: Free::Lambda { big_omega }, range: [1e-3 * lambda, lambda], from_max: false, stability: StabilityMethod::Off, detect_pd: false, stop_at_pd: false, parent_stable_side: None, ..o.clone() };
    let br = continue_branch(hb, &lo, Start::Rest, &mut |_, _, _| true).ok()?;
    let last = br.points.last()?;
    (br.stop == ArcStop::RangeEnd && (last.lambda - lambda).abs() <= 1e-9 * lambda).then(|| last.z.clone())
}

/// Continue a branch (module doc). `progress(points, Ω, λ)` returning false cancels.
pub fn continue_branch<M: HbModel + ?Sized>(hb: &Hb<M>, o: &BranchOptions, start: Start, progress: &mut dyn FnMut(usize, f64, f64) -> bool) -> Result<HbBranch, BranchError> {
    let m = hb.dim();
    let p0 = match &start {
        Start::Switch { p, .. } => *p,
        _ => {
            if o.from_max {
                o.range[1]
            } else {
                o.range[0]
            }
        }
    };
    let (w0, l0) = match o.free {
        Free::Omega { lambda } => (p0, lambda),
        Free::Lambda { big_omega } => (big_omega, p0),
    };
    let (z0, switch_dir) = match &start {
        Start::At(z) => (z.clone(), None),
        Start::Rest => (
            match start_point(hb, w0, l0, o.tol) {
                Some(z) => z,
                None => load_path_start(hb, o, w0, l0).ok_or(BranchError::NoStart { big_omega: w0, lambda: l0 })?,
            },
            None,
        ),
        Start::Switch { z, dir, .. } => (z.clone(), Some(dir.clone())),
    };
    let prob = HbArc::new(hb, o.free);
    let mut y0 = DVector::zeros(m + 1);
    y0.rows_mut(0, m).copy_from_slice(&z0);
    y0[m] = p0;
    let zs = z0.iter().map(|v| v * v).sum::<f64>().sqrt().max(1e-9);
    let mut scale = DVector::from_element(m + 1, zs);
    scale[m] = (o.range[1] - o.range[0]).abs().max(1e-12);
    let mut dir = DVector::zeros(m + 1);
    match &switch_dir {
        Some(d) => {
            // the direction's size in the coefficients' scale
            let nd = d.iter().map(|v| v * v).sum::<f64>().sqrt().max(1e-300);
            for i in 0..m {
                dir[i] = d[i] / nd * zs;
            }
        }
        None => dir[m] = if o.from_max { -1.0 } else { 1.0 },
    }
    let st = ArcSettings {
        scale,
        h0: 0.2 * o.h_max,
        h_min: 1e-7,
        h_max: o.h_max,
        max_steps: o.max_steps,
        max_newton: 12,
        tol: o.tol,
        max_turn: 1.0,
        param: m,
        range: o.range,
        refine_iterations: 30,
        chord: true,
        // LP and PD refined (exact harmonic-balance tests); NS reported at the point after
        // the crossing (each trial would cost a monodromy)
        refine: vec![true, true, false],
        stop_on_test: if o.stop_at_pd { Some(1) } else { None },
        adapt: (0..m).collect(),
    };
    // subharmonic branches (ν = 2) end when they return to the Ω-periodic one: the odd
    // harmonics of Ω/2 vanish again
    let odd_norm = |y: &DVector<f64>| -> f64 {
        let nq = hb.model.nq();
        (0..=hb.basis.h).filter(|k| k % 2 == 1).map(|k| (0..nq).map(|i| y[(2 * k - 1) * nq + i].powi(2) + y[2 * k * nq + i].powi(2)).sum::<f64>()).sum::<f64>().sqrt()
    };
    let max_odd = std::cell::Cell::new(0.0f64);
    let last_pd = std::cell::Cell::new(f64::NAN);
    let points_seen = std::cell::Cell::new(0usize);
    let scale_ref = st.scale.clone();
    let mut observe = |y: &DVector<f64>, t: &DVector<f64>, which: Option<usize>| -> Observation<Payload> {
        let z = &y.as_slice()[..m];
        let (w, l) = prob.params(y);
        let lp = t[m];
        // the corrector's last evaluation (within 1e3 tol of y in the starting scale)
        let (mult, ns, pd) = prob.with_eval_at(y, &scale_ref, 1e3 * o.tol, |e| {
            let mut mult = Vec::new();
            let mut ns = 1.0;
            if let (StabilityMethod::Monodromy(mo), Some(e)) = (o.stability, e) {
                if which.is_none() || which == Some(2) {
                    if let Some(mu) = orbit_multipliers(hb, z, &e.u, w, l, &mo) {
                        ns = ns_test(&mu);
                        mult = mu;
                    }
                }
            }
            // The PD test at accepted points only where a multiplier lies near −1
            // (|ρ + 1| < 0.3): det J_odd changes sign only when a real multiplier passes −1, and
            // multipliers move continuously, so elsewhere its last value is carried (always
            // computed at refinement trials, at the first point and without stability).
            let want_pd = o.detect_pd && hb.nu == 1 && (which.is_none() || which == Some(1));
            let near_minus_one = mult.is_empty() || mult.iter().any(|r| (r + 1.0).norm() < 0.3);
            let pd = match (e, want_pd) {
                (Some(e), true) if which.is_some() || near_minus_one || last_pd.get().is_nan() => {
                    let v = pd_test(hb, e, w);
                    if which.is_none() {
                        last_pd.set(v);
                    }
                    v
                }
                (Some(_), true) => last_pd.get(),
                (None, true) => f64::NAN,
                _ => 1.0,
            };
            (mult, ns, pd)
        });
        let runaway = {
            let qs = hb.q_samples(z, w / hb.nu as f64);
            qs[0].iter().fold(0.0f64, |a, v| a.max(v.abs())) > o.max_amplitude
        };
        let mut stop = false;
        if hb.nu == 2 && which.is_none() {
            let on = odd_norm(y);
            points_seen.set(points_seen.get() + 1);
            max_odd.set(max_odd.get().max(on));
            stop = points_seen.get() > 3 && on < 1e-3 * max_odd.get();
        }
        Observation { tests: vec![lp, pd, ns], payload: Payload { mult, pd }, runaway, stop }
    };
    let mut prog = |steps: usize, y: &DVector<f64>| {
        let (w, l) = prob.params(y);
        progress(steps, w, l)
    };
    let curve: ArcCurve<Payload> = match switch_dir {
        None => trace(&prob, &y0, &dir, &st, &mut observe, &mut prog),
        Some(_) => trace_from(&prob, &y0, &dir, &st, &mut observe, &mut prog),
    }
    .map_err(|_| BranchError::Singular)?;
    let verdicts = verdicts(&curve, o.stability != StabilityMethod::Off, o.detect_pd && hb.nu == 1, o.parent_stable_side, m);
    let points: Vec<HbPoint> = curve
        .points
        .iter()
        .zip(verdicts)
        .map(|(p, stable)| {
            let (w, l) = prob.params(&p.y);
            HbPoint {
                big_omega: w,
                lambda: l,
                z: p.y.as_slice()[..m].to_vec(),
                multipliers: p.obs.payload.mult.clone(),
                stable,
                iterations: p.iterations,
                residual: p.residual,
                tangent: p.t.iter().copied().collect(),
            }
        })
        .collect();
    let special = curve
        .special
        .iter()
        .map(|s| HbSpecial {
            kind: match s.test {
                TEST_BP => SpecialKind::BP,
                0 => SpecialKind::LP,
                1 => SpecialKind::PD,
                _ => SpecialKind::NS,
            },
            index: s.index + 1,
        })
        .collect();
    Ok(HbBranch { nu: hb.nu, points, special, stop: curve.stop, steps: curve.steps, rejected: curve.rejected, jacobians: curve.jacobians })
}
