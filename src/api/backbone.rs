//! `backbone(params, { mode, basis, aMax, n, shapeSigma })`: ω_nl(a) = ω + Γ a² (eq. 22,
//! Fig. 4a) and the nonlinear mode shape (Fig. 4b–c).

use super::checks::{check_mode, default_basis, finite_opt, prepare, Basis};
use super::error::ApiError;
use crate::model::Params;
use crate::operators::Operators;
use crate::perturbation::full_basis_gamma;
use crate::text::{num, pair};
use serde::{Deserialize, Serialize};

/// Options of [`backbone`].
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct BackboneOptions {
    /// 1-based mode number.
    pub mode: usize,
    /// "full" (default) or "oneMode".
    #[serde(default = "default_basis")]
    pub basis: Basis,
    /// Largest modal amplitude a (default: where |Γ| a² = 0.1 ω).
    #[serde(default)]
    pub a_max: Option<f64>,
    /// Number of points, in [2, 10000] (default 101).
    #[serde(default = "default_n")]
    pub n: usize,
    /// Detuning σ at which the nonlinear mode shape (Fig. 4b–c) is returned (default −0.01).
    #[serde(default = "default_shape_sigma")]
    pub shape_sigma: f64,
}

fn default_n() -> usize {
    101
}
fn default_shape_sigma() -> f64 {
    -0.01
}

/// Nonlinear mode shape at one point of the backbone (x1 + x2 at the phase of maximum
/// displacement: `x = aψ + a²/2 X21 + a²/4 X22`).
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct NonlinearShape {
    /// Detuning σ of the shape.
    pub sigma: f64,
    /// Amplitude a with Γ a² = σ (NaN-free: absent when σ and Γ have opposite signs).
    pub a: f64,
    /// Generalized coordinates (nondimensional), DOF order of `modal().dofs`.
    pub x: Vec<f64>,
    /// Linear part a ψ alone.
    pub linear: Vec<f64>,
    /// Displaced positions of P1..P8, A1..A4, B1, B2, C in the battery frame [m], relative to C's
    /// reference position.
    pub points: Vec<[f64; 2]>,
    /// Reference positions of the same points [m].
    pub reference: Vec<[f64; 2]>,
}

/// Result of [`backbone`].
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct BackboneResult {
    /// 1-based mode.
    pub mode: usize,
    /// Basis used.
    pub basis: Basis,
    /// ω_m.
    pub omega: f64,
    /// Γ_m in that basis.
    pub gamma: f64,
    /// Amplitudes a (Float64Array in JS).
    #[cfg_attr(test, ts(type = "Float64Array"))]
    pub a: Vec<f64>,
    /// σ = Γ a² (eq. 22).
    #[cfg_attr(test, ts(type = "Float64Array"))]
    pub sigma: Vec<f64>,
    /// ω_nl = ω + Γ a².
    #[cfg_attr(test, ts(type = "Float64Array"))]
    pub omega_nl: Vec<f64>,
    /// Nonlinear mode shape at `shapeSigma`, if Γ and σ have the same sign.
    pub shape: Option<NonlinearShape>,
}

/// `backbone(params, { mode, basis, aMax, n })`: ω_nl(a) = ω + Γ a² (eq. 22, Fig. 4a).
pub fn backbone(p: &Params, o: &BackboneOptions) -> Result<BackboneResult, ApiError> {
    let pr = prepare(p)?;
    let m = check_mode("options.mode", o.mode, pr.sys.n)?;
    if o.n < 2 || o.n > 10_000 {
        return Err(ApiError::option("options.n", format!("must lie in [2, 10000] (got {})", num(o.n as f64))));
    }
    let w = pr.modal.omega[m];
    let ss = finite_opt("options.shapeSigma", o.shape_sigma)?;
    if ss.abs() > w {
        return Err(ApiError::option("options.shapeSigma", format!("must lie in [−ω, ω] = {} for mode {} (a detuning beyond ω is not near this mode) (got {})", pair(-w, w), o.mode, num(ss))));
    }
    let ops = Operators::new(&pr.sys);
    let basis: Vec<usize> = match o.basis {
        Basis::Full => (0..pr.sys.n).collect(),
        Basis::OneMode => vec![m],
    };
    let fb = full_basis_gamma(&ops, &pr.modal.omega, &pr.modal.shapes, m, &basis);
    let gamma = fb.gamma;
    // the backbone is drawn up to |Γ| a² = 10 ω at most (beyond, ω_nl would be 11 ω or negative)
    let a_top = if gamma != 0.0 { (10.0 * w / gamma.abs()).sqrt().min(1e6) } else { 1e6 };
    let a_max = match o.a_max {
        Some(v) if v.is_finite() && v > 0.0 && v <= a_top => v,
        Some(v) => {
            return Err(ApiError::option(
                "options.aMax",
                format!("must be a number in (0, {}] for mode {} (the backbone up to |Γ| aMax² = 10 ω) (got {})", num(a_top), o.mode, num(v)),
            ))
        }
        None => {
            if gamma != 0.0 {
                (0.1 * w / gamma.abs()).sqrt().min(a_top)
            } else {
                1.0
            }
        }
    };
    let a: Vec<f64> = (0..o.n).map(|i| a_max * i as f64 / (o.n - 1) as f64).collect();
    let sigma: Vec<f64> = a.iter().map(|a| gamma * a * a).collect();
    let omega_nl = sigma.iter().map(|s| w + s).collect();
    let shape = if gamma != 0.0 && ss / gamma > 0.0 && (ss / gamma).sqrt() <= a_top {
        let amp = (ss / gamma).sqrt();
        let psi = pr.modal.shape(m);
        let lin = &psi * amp;
        let x = &lin + &fb.x21 * (amp * amp / 2.0) + &fb.x22 * (amp * amp / 4.0);
        let l = pr.sys.scales.length;
        let to_m = |r: [[f64; 2]; 15]| r.iter().map(|q| [q[0] * l, q[1] * l]).collect::<Vec<_>>();
        Some(NonlinearShape {
            sigma: ss,
            a: amp,
            points: to_m(pr.sys.positions(x.as_slice())),
            reference: to_m(pr.sys.reference_positions()),
            x: x.as_slice().to_vec(),
            linear: lin.as_slice().to_vec(),
        })
    } else {
        None
    };
    Ok(BackboneResult { mode: o.mode, basis: o.basis, omega: w, gamma, a, sigma, omega_nl, shape })
}
