//! `nonlinearity(params, { modes })`: Γ per mode in both bases, the Table 2 split and the
//! coefficients of eq. (24) (Fig. 5).

use super::checks::{check_mode, prepare};
use super::error::ApiError;
use crate::model::Params;
use crate::operators::Operators;
use crate::perturbation::{full_basis_gamma, one_mode_coefficients, ModalCoefficients};
use crate::text::num;
use serde::{Deserialize, Serialize};

/// Options of [`nonlinearity`].
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct NonlinearityOptions {
    /// 1-based mode numbers (default [1, 2, 3, 4]).
    #[serde(default = "default_modes")]
    pub modes: Vec<usize>,
}

fn default_modes() -> Vec<usize> {
    vec![1, 2, 3, 4]
}

impl Default for NonlinearityOptions {
    fn default() -> Self {
        NonlinearityOptions { modes: default_modes() }
    }
}

/// Nonlinearity of one mode (paper §4, Table 2, Fig. 5).
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct ModeNonlinearity {
    /// 1-based mode number.
    pub mode: usize,
    /// Linear ω_m.
    pub omega: f64,
    /// Γ_m with the full modal basis (eqs. 9–22).
    pub gamma_full: f64,
    /// Γ_m of the one-mode projection, eq. (27), all terms (Table 2 "All").
    pub gamma_one_mode: f64,
    /// Eq. (27) with inertial terms only (Table 2 "Inertia").
    pub gamma_inertia: f64,
    /// Eq. (27) with velocity terms only.
    pub gamma_velocity: f64,
    /// Eq. (27) with stiffness terms only.
    pub gamma_stiffness: f64,
    /// Modal coefficients of eq. (24) (Fig. 5).
    pub coeffs: ModalCoefficients,
    /// Mode (1-based) with the smallest second-harmonic divisor |ω_s² − 4ω_m²| in the full basis.
    pub small_divisor_mode: usize,
    /// That divisor (a small value flags a near 2:1 internal resonance).
    pub small_divisor: f64,
}

/// Result of [`nonlinearity`].
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct NonlinearityResult {
    /// One entry per requested mode.
    pub modes: Vec<ModeNonlinearity>,
}

/// `nonlinearity(params, { modes })`: Γ in both bases, the Table 2 split and the coefficients.
pub fn nonlinearity(p: &Params, o: &NonlinearityOptions) -> Result<NonlinearityResult, ApiError> {
    let pr = prepare(p)?;
    if o.modes.is_empty() || o.modes.len() > pr.sys.n {
        return Err(ApiError::option("options.modes", format!("must list 1 to {} mode numbers (got {})", pr.sys.n, num(o.modes.len() as f64))));
    }
    let ops = Operators::new(&pr.sys);
    let all: Vec<usize> = (0..pr.sys.n).collect();
    let mut modes = Vec::with_capacity(o.modes.len());
    for (k, &mode) in o.modes.iter().enumerate() {
        let m = check_mode(&format!("options.modes[{k}]"), mode, pr.sys.n)?;
        let w = pr.modal.omega[m];
        let c = one_mode_coefficients(&ops, &pr.modal.shape(m));
        let g = c.gamma(w);
        let fb = full_basis_gamma(&ops, &pr.modal.omega, &pr.modal.shapes, m, &all);
        modes.push(ModeNonlinearity {
            mode,
            omega: w,
            gamma_full: fb.gamma,
            gamma_one_mode: g.all,
            gamma_inertia: g.inertia,
            gamma_velocity: g.velocity,
            gamma_stiffness: g.stiffness,
            coeffs: c,
            small_divisor_mode: fb.min_divisor_mode,
            small_divisor: fb.min_divisor,
        });
    }
    Ok(NonlinearityResult { modes })
}
