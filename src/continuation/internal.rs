//! Force- and frequency-response curves of the 2:1 internal resonance (paper §5.2, Figs. 8–12):
//! pseudo-arclength continuation ([`super::equilibria`] on the engine [`super::arclength`]) of
//! the fixed points of the Cartesian modulation equations of
//! [`crate::perturbation::two_to_one`], with branch switching.
//!
//! - Ω ≈ ω_n: the single-mode branch (`z_m = 0`, closed form at the start) is continued over the
//!   range; at each branch point (where `k_m² a_n² = ν_m² + ¼C_m²`, the onset of saturation) the
//!   two-mode branch is followed along the null direction of the extended Jacobian orthogonal
//!   to the single-mode tangent, until it returns to the single-mode branch (a second branch
//!   point) or leaves the range. The equations are invariant under `z_m → −z_m`, so one
//!   direction gives the whole physical branch (the other is its mirror image, same a_m, a_n).
//! - Ω ≈ ω_m: one coupled branch (`z_n` is driven by `z_m²`, so `a_n ≠ 0` whenever `a_m ≠ 0`),
//!   started from the linear response at the start of the range.
//!
//! Continuation variable: `ln λ` for force-response curves (log axis, λ over decades), σ1 for
//! frequency-response curves. Isolated branches (isolas) not connected to the start are not found.

use super::arclength::ArcSettings;
use super::equilibria::{branch_direction, continue_branch, continue_from_branch_point, Branch, ContinuationError, Problem, Settings, SpecialKind, Stop};
use crate::perturbation::two_to_one::{Excited, Parameter, PairData, Saturation, TwoToOne};
use nalgebra::{DMatrix, DVector, Vector4};
use serde::Serialize;

/// The modulation equations as a continuation problem in one parameter.
pub struct IrProblem {
    /// Equations at the fixed values of the other parameters.
    pub base: TwoToOne,
    /// Continued parameter.
    pub which: Parameter,
}

impl IrProblem {
    fn at(&self, p: f64) -> TwoToOne {
        self.base.with_parameter(self.which, p)
    }
}

fn v4(u: &DVector<f64>) -> Vector4<f64> {
    Vector4::new(u[0], u[1], u[2], u[3])
}

impl Problem for IrProblem {
    fn dim(&self) -> usize {
        4
    }
    fn residual(&self, u: &DVector<f64>, p: f64) -> DVector<f64> {
        let r = self.at(p).rhs(&v4(u));
        DVector::from_column_slice(r.as_slice())
    }
    fn jacobian(&self, u: &DVector<f64>, p: f64) -> DMatrix<f64> {
        let j = self.at(p).jacobian(&v4(u));
        DMatrix::from_column_slice(4, 4, j.as_slice())
    }
    fn dp(&self, u: &DVector<f64>, p: f64) -> DVector<f64> {
        let d = self.at(p).d_parameter(self.which, &v4(u));
        DVector::from_column_slice(d.as_slice())
    }
    fn relative_residual(&self, u: &DVector<f64>, p: f64) -> f64 {
        let s = self.at(p);
        let x = v4(u);
        let r = s.rhs(&x).amax();
        let scale = s.term_scale(&x);
        if scale > 0.0 {
            r / scale
        } else {
            r
        }
    }
}

/// Which curve to compute.
#[derive(Clone, Copy, Debug)]
pub enum Curve {
    /// Force-response: λ over `[min, max]` at fixed σ1.
    ForceResponse { sigma1: f64, lambda_min: f64, lambda_max: f64 },
    /// Frequency-response: σ1 over `[min, max]` at fixed λ.
    FrequencyResponse { lambda: f64, sigma1_min: f64, sigma1_max: f64 },
}

/// Kind of branch.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "camelCase")]
pub enum BranchKind {
    /// Ω ≈ ω_n, `a_m = 0`.
    SingleMode,
    /// Ω ≈ ω_n, `a_m ≠ 0` (bifurcated from the single-mode branch).
    TwoMode,
    /// Ω ≈ ω_m, both modes respond.
    Coupled,
}

/// A branch with its kind and, for two-mode branches, where it comes from.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct IrBranch {
    /// Kind.
    pub kind: BranchKind,
    /// Index of the parent branch and of the special point it bifurcates from.
    pub parent: Option<(usize, usize)>,
    /// The continued branch (parameter = ln λ or σ1).
    pub branch: Branch,
}

/// Everything computed for one curve.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct IrCurves {
    /// Which parameter was continued.
    pub parameter: Parameter,
    /// Branches (the first is the primary one).
    pub branches: Vec<IrBranch>,
    /// Closed-form saturation at the fixed σ1 (force response, Ω ≈ ω_n).
    pub saturation: Option<Saturation>,
}

/// Errors of the driver.
#[derive(Clone, Debug, PartialEq)]
pub enum IrError {
    /// The start point could not be converged.
    Start(ContinuationError),
    /// A branch stopped on its step cap or step floor before the end of the range.
    Incomplete { branch: usize, stop: Stop, steps: usize, parameter: f64 },
}

/// Continuation settings for the curve with amplitude scale `su`: ranges, steps, caps.
fn settings_for(curve: &Curve, su: f64, max_steps: usize) -> (Settings, Parameter) {
    let (which, p_min, p_max) = match *curve {
        Curve::ForceResponse { lambda_min, lambda_max, .. } => (Parameter::LogLambda, lambda_min.ln(), lambda_max.ln()),
        Curve::FrequencyResponse { sigma1_min, sigma1_max, .. } => (Parameter::Sigma1, sigma1_min, sigma1_max),
    };
    let s = Settings {
        scale_u: vec![su.max(1e-300); 4],
        scale_p: (p_max - p_min).abs().max(1e-300),
        p_min,
        p_max,
        arc: ArcSettings { h0: 0.002, h_min: 1e-10, h_max: 0.02, max_steps, ..Settings::default().arc },
        ..Settings::default()
    };
    (s, which)
}

/// Largest |z_m|, |z_n| over the branches.
fn max_amplitude(branches: &[IrBranch]) -> f64 {
    let mut m = 0.0f64;
    for b in branches {
        for p in &b.branch.points {
            m = m.max(p.u[0].hypot(p.u[1])).max(p.u[2].hypot(p.u[3]));
        }
    }
    m
}

/// Compute the curve. `max_steps` caps each branch.
///
/// The amplitude scale of the arclength is the largest amplitude on the curve: a first pass
/// uses the linear response at the end of the range, and the curve is recomputed (at most
/// twice) with the measured largest amplitude until the two agree within a factor 3.
pub fn curves(pair: &PairData, excited: Excited, xi: f64, curve: &Curve, max_steps: usize) -> Result<IrCurves, IrError> {
    let (lambda, sigma1) = match *curve {
        Curve::ForceResponse { sigma1, lambda_max, .. } => (lambda_max, sigma1),
        Curve::FrequencyResponse { lambda, .. } => (lambda, 0.0),
    };
    let probe = TwoToOne { pair: *pair, excited, lambda, sigma1, xi };
    let g = probe.linear_guess();
    let linear = g[0].hypot(g[1]).max(g[2].hypot(g[3]));
    let mut su = linear;
    if let Some(sat) = probe.saturation() {
        su = su.min(sat.an_saturated.max(sat.am_two_mode.last().copied().unwrap_or(0.0))).max(su.min(1e-3));
    }
    let mut out = match curves_scaled(pair, excited, xi, curve, max_steps, su) {
        Ok(o) => o,
        // The saturated scale can be orders of magnitude below the single-mode response at the
        // end of the range (λ ≫ λ*): steps bounded by it never get there. Retry at the
        // linear scale before reporting the step cap.
        Err(IrError::Incomplete { .. }) if su < linear => {
            su = linear;
            curves_scaled(pair, excited, xi, curve, max_steps, su)?
        }
        Err(e) => return Err(e),
    };
    for _ in 0..2 {
        let m = max_amplitude(&out.branches);
        if m > 0.0 && (m / su > 3.0 || su / m > 3.0) {
            su = m;
            out = curves_scaled(pair, excited, xi, curve, max_steps, su)?;
        } else {
            break;
        }
    }
    Ok(out)
}

fn curves_scaled(pair: &PairData, excited: Excited, xi: f64, curve: &Curve, max_steps: usize, su: f64) -> Result<IrCurves, IrError> {
    let (lambda, sigma1) = match *curve {
        Curve::ForceResponse { sigma1, lambda_min, .. } => (lambda_min, sigma1),
        Curve::FrequencyResponse { lambda, sigma1_min, .. } => (lambda, sigma1_min),
    };
    let base = TwoToOne { pair: *pair, excited, lambda, sigma1, xi };
    let (s, which) = settings_for(curve, su, max_steps);
    let p_min = s.p_min;
    let prob = IrProblem { base, which };
    let start = DVector::from_column_slice(base.linear_guess().as_slice());
    let primary = continue_branch(&prob, &start, p_min, None, &s).map_err(IrError::Start)?;
    check_complete(&primary, 0)?;
    let kind = if excited == Excited::N { BranchKind::SingleMode } else { BranchKind::Coupled };
    let reached_end = primary.points.last().map_or(false, |q| q.p >= s.p_max - 1e-9 * s.scale_p);
    let mut branches = vec![IrBranch { kind, parent: None, branch: primary }];
    // A branch that folds back to the start of the range (e.g. the Ω ≈ ω_m frequency
    // response) leaves the rest of the curve unvisited: start again from the other end.
    if !reached_end {
        let other = base.with_parameter(which, s.p_max);
        let start2 = DVector::from_column_slice(other.linear_guess().as_slice());
        let mut back = DVector::zeros(5);
        back[4] = -1.0;
        if let Ok(br) = continue_branch(&prob, &start2, s.p_max, Some(&back), &s) {
            check_complete(&br, 1)?;
            branches.push(IrBranch { kind, parent: None, branch: br });
        }
    }
    if excited == Excited::N {
        let bps: Vec<usize> = branches[0].branch.special.iter().enumerate().filter(|(_, sp)| sp.kind == SpecialKind::BP).map(|(i, _)| i).collect();
        let mut covered = vec![false; bps.len()];
        for (k, &ib) in bps.iter().enumerate() {
            if covered[k] {
                continue;
            }
            let bp = branches[0].branch.special[ib].clone();
            let Some(mut dir) = branch_direction(&prob, &bp, &s, p_min) else { continue };
            // Orientation: a_m grows along p_m (the choice is immaterial by the z_m → −z_m symmetry).
            if dir[0] + dir[1] < 0.0 {
                dir = -dir;
            }
            let mut s2 = s.clone();
            s2.stop_at_branch_point = true;
            s2.return_components = vec![0, 1];
            let mut br = continue_from_branch_point(&prob, &bp, &dir, p_min, &s2).map_err(IrError::Start)?;
            let idx = branches.len();
            check_complete(&br, idx)?;
            // A two-mode branch that ends on the single-mode branch ends at one of its branch
            // points: snap the end to that (refined) point and mark it covered.
            if br.stop == Stop::BranchPoint {
                if let Some(end) = br.special.iter().rposition(|sp| sp.kind == SpecialKind::BP) {
                    let pe = br.special[end].p;
                    let nearest = bps.iter().enumerate().filter(|(k2, _)| *k2 != k).min_by(|a, b| {
                        let da = (branches[0].branch.special[*a.1].p - pe).abs();
                        let db = (branches[0].branch.special[*b.1].p - pe).abs();
                        da.partial_cmp(&db).unwrap()
                    });
                    if let Some((k2, &ib2)) = nearest {
                        let other = branches[0].branch.special[ib2].clone();
                        if (other.p - pe).abs() <= 1e-2 * s.scale_p {
                            covered[k2] = true;
                            let at = br.special[end].index + 1;
                            let pt = &mut br.points[at];
                            pt.u = other.u.clone();
                            pt.p = other.p;
                            pt.residual = other.residual;
                            br.special[end].u = other.u;
                            br.special[end].p = other.p;
                            br.special[end].residual = other.residual;
                            br.points.truncate(at + 1);
                        }
                    }
                }
            }
            branches.push(IrBranch { kind: BranchKind::TwoMode, parent: Some((0, ib)), branch: br });
        }
    }
    let saturation = match *curve {
        Curve::ForceResponse { .. } => base.saturation().map(|mut sat| {
            // λ*, a_n* do not depend on λ; the two-mode a_m are reported at λ_max.
            if let Curve::ForceResponse { lambda_max, .. } = *curve {
                sat = TwoToOne { lambda: lambda_max, ..base }.saturation().unwrap_or(sat);
            }
            sat
        }),
        Curve::FrequencyResponse { .. } => None,
    };
    Ok(IrCurves { parameter: which, branches, saturation })
}

fn check_complete(b: &Branch, idx: usize) -> Result<(), IrError> {
    match b.stop {
        Stop::MaxSteps | Stop::StepTooSmall => Err(IrError::Incomplete { branch: idx, stop: b.stop, steps: b.steps, parameter: b.points.last().map_or(f64::NAN, |p| p.p) }),
        _ => Ok(()),
    }
}
