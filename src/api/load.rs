//! `modalForces(params, { modes, tolerance })`: the complex modal forces of the roller loads and,
//! under the travelling-wave load, their range over a ± position tolerance of every roller
//! (issue 14; equations in [`crate::model::load`]).

use super::checks::{check_mode, finite_opt, prepare};
use super::error::ApiError;
use crate::model::load::{modal_force, modal_force_range, roller_contributions};
use crate::text::num;
use serde::{Deserialize, Serialize};

/// Options of [`modal_forces`].
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct ModalForcesOptions {
    /// 1-based modes (default 1..8), at most 30.
    #[serde(default)]
    pub modes: Option<Vec<usize>>,
    /// Position tolerance of every roller along the rope [m], in [0, 0.1] (default 0.001).
    #[serde(default = "default_tolerance")]
    pub tolerance: f64,
}

fn default_tolerance() -> f64 {
    1e-3
}

impl Default for ModalForcesOptions {
    fn default() -> Self {
        ModalForcesOptions { modes: None, tolerance: default_tolerance() }
    }
}

/// One mode's modal force per unit λ.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct ModeForce {
    /// 1-based mode.
    pub mode: usize,
    /// ψᵀ f0 (the cos Ωt part).
    pub re: f64,
    /// −ψᵀ f0s (minus the sin Ωt part).
    pub im: f64,
    /// |f|.
    pub modulus: f64,
    /// arg f [rad].
    pub phase: f64,
    /// Per roller P1..P8: c_i = −ψᵀ J_Pi(0)ᵀ e2 (f = Σ c_i e^{−iφ_i}).
    pub rollers: [f64; 8],
    /// Σ|c_i|: the largest |f| any phases could give.
    pub aligned: f64,
    /// Smallest and largest |f| over the position tolerance (travelling load; the modulus itself
    /// for in-phase loads, which do not depend on the positions' phases).
    pub range: [f64; 2],
}

/// Result of [`modal_forces`].
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct ModalForcesResult {
    /// "inPhase" (params.lPer = 0) or "travelling".
    pub load: &'static str,
    /// L_per [m] (0 in phase).
    pub l_per: f64,
    /// Roller phases φ_i = 2π s_i/L_per [rad] (zeros in phase).
    pub phases: [f64; 8],
    /// Tolerance used [m].
    pub tolerance: f64,
    /// Per mode.
    pub modes: Vec<ModeForce>,
}

/// `modalForces(params, { modes, tolerance })`.
pub fn modal_forces(p: &crate::model::Params, o: &ModalForcesOptions) -> Result<ModalForcesResult, ApiError> {
    let pr = prepare(p)?;
    let tol = finite_opt("options.tolerance", o.tolerance)?;
    if !(0.0..=0.1).contains(&tol) {
        return Err(ApiError::option("options.tolerance", format!("must lie in [0, 0.1] m (got {})", num(tol))));
    }
    let modes: Vec<usize> = match &o.modes {
        Some(v) => {
            if v.is_empty() || v.len() > 30 {
                return Err(ApiError::option("options.modes", format!("must list 1 to 30 modes (got {})", v.len())));
            }
            v.clone()
        }
        None => (1..=8.min(pr.sys.n)).collect(),
    };
    let phases = pr.sys.phases.unwrap_or([0.0; 8]);
    let mut out = Vec::with_capacity(modes.len());
    for (k, &mode) in modes.iter().enumerate() {
        let m = check_mode(&format!("options.modes[{k}]"), mode, pr.sys.n)?;
        let psi = pr.modal.shape(m);
        let f = modal_force(&pr.lin, &psi);
        let c = roller_contributions(&pr.sys, &psi);
        let aligned = c.iter().map(|v| v.abs()).sum();
        let range = if pr.sys.phases.is_some() {
            let r = modal_force_range(&c, &phases, p.l_per, tol);
            [r.min, r.max]
        } else {
            [f.modulus(); 2]
        };
        out.push(ModeForce { mode, re: f.re, im: f.im, modulus: f.modulus(), phase: f.phase(), rollers: c, aligned, range });
    }
    Ok(ModalForcesResult { load: if pr.sys.phases.is_some() { "travelling" } else { "inPhase" }, l_per: p.l_per, phases, tolerance: tol, modes: out })
}
