//! `foldLoci(params, { mode, xi: [...], sigma, n, basis })`: the fold loci of eq. (34) for
//! several damping scales (Fig. 7).

use super::checks::{check_mode, check_xi, default_basis, default_frc_n, default_window, one, prepare, sigma_window, Basis, ModeData};
use super::error::ApiError;
use crate::model::Params;
use crate::text::num;
use serde::{Deserialize, Serialize};

/// Options of [`fold_loci`].
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct FoldLociOptions {
    /// 1-based mode (default 1).
    #[serde(default = "one")]
    pub mode: usize,
    /// Damping scales ξ (default 0, 0.2, …, 1 as in Fig. 7b).
    #[serde(default = "default_xis")]
    pub xi: Vec<f64>,
    /// Detuning window (default ±0.06).
    #[serde(default = "default_window")]
    pub sigma: [f64; 2],
    /// Points, in [8, 20000] (default 400).
    #[serde(default = "default_frc_n")]
    pub n: usize,
    /// Basis of Γ.
    #[serde(default = "default_basis")]
    pub basis: Basis,
}

fn default_xis() -> Vec<f64> {
    vec![0.0, 0.2, 0.4, 0.6, 0.8, 1.0]
}

/// Fold locus (eq. 34) for one ξ: for each σ with 4σ² ≥ 3C², the two amplitudes bounding the
/// unstable region (Fig. 7a); NaN-free (σ values without real folds are omitted).
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct FoldLocus {
    /// ξ.
    pub xi: f64,
    /// Scaled modal damping ξ C_m.
    pub damping: f64,
    /// σ values.
    pub sigma: Vec<f64>,
    /// Ω = ω + σ.
    pub big_omega: Vec<f64>,
    /// Lower fold amplitude.
    pub a_low: Vec<f64>,
    /// Upper fold amplitude.
    pub a_high: Vec<f64>,
    /// Cusp: the σ where the two folds are born, σ_c = sign(Γ)·(√3/2)C.
    pub cusp_sigma: f64,
}

/// Result of [`fold_loci`].
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct FoldLociResult {
    /// Mode.
    pub mode: usize,
    /// ω, Γ.
    pub omega: f64,
    /// Γ.
    pub gamma: f64,
    /// One locus per ξ.
    pub loci: Vec<FoldLocus>,
}

/// `foldLoci(params, { mode, xi: [...], sigma, n })`: eq. (34) for several damping scales.
pub fn fold_loci(p: &Params, o: &FoldLociOptions) -> Result<FoldLociResult, ApiError> {
    let pr = prepare(p)?;
    let m = check_mode("options.mode", o.mode, pr.sys.n)?;
    if o.xi.is_empty() || o.xi.len() > 50 {
        return Err(ApiError::option("options.xi", format!("must list 1 to 50 values (got {})", num(o.xi.len() as f64))));
    }
    let (s0, s1) = sigma_window(&o.sigma, o.n, pr.modal.omega[m])?;
    let data = ModeData::new(&pr, m, o.basis);
    let mut loci = Vec::new();
    for (k, &xi) in o.xi.iter().enumerate() {
        let xi = check_xi(&format!("options.xi[{k}]"), xi)?;
        let md = data.modulation(xi, 1.0);
        let mut l = FoldLocus { xi, damping: md.damping, sigma: vec![], big_omega: vec![], a_low: vec![], a_high: vec![], cusp_sigma: md.gamma.signum() * 0.75f64.sqrt() * md.damping };
        for i in 0..o.n {
            let s = s0 + (s1 - s0) * i as f64 / (o.n - 1) as f64;
            let f = md.fold_loci_at(s);
            if f.len() == 2 {
                l.sigma.push(s);
                l.big_omega.push(md.omega + s);
                l.a_low.push(f[0].min(f[1]));
                l.a_high.push(f[0].max(f[1]));
            }
        }
        loci.push(l);
    }
    Ok(FoldLociResult { mode: o.mode, omega: data.omega, gamma: data.fb.gamma, loci })
}
