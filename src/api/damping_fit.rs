//! `fitDamping(params, { ratiosPct })`: the dashpots that give modes 1..k the modal damping
//! ratios ζ_1..ζ_k [%] an engineer states (issue 25; method and its limits in
//! [`crate::modal::damping_fit`]). The result's `damping` replaces `params.damping`; the ratios
//! met are reported as the projection ψᵀCψ/(2ω) and as the exact damped ratios.

use super::checks::prepare;
use super::error::ApiError;
use crate::model::{Damping, Linear, Params, System};
use crate::text::num;
use serde::{Deserialize, Serialize};

/// Largest number of ratios (modes 1..8).
pub const MAX_RATIOS: usize = 8;
/// Range of each ratio [%].
pub const RATIO_RANGE_PCT: (f64, f64) = (0.01, 30.0);

/// Options of [`fit_damping`].
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct FitDampingOptions {
    /// Modal damping ratios ζ_1..ζ_k of modes 1..k [%], 1 to 8 values, each in [0.01, 30].
    pub ratios_pct: Vec<f64>,
}

/// Result of [`fit_damping`].
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct FitDampingResult {
    /// The fitted dashpots (SI, as `params.damping`).
    pub damping: Damping,
    /// The ratios asked for [%].
    pub target_pct: Vec<f64>,
    /// The projected ratios ψᵀCψ/(2ω) the fitted dashpots give modes 1..k [%].
    pub achieved_pct: Vec<f64>,
    /// The exact damped ratios of modes 1..k with the fitted dashpots [%] (null where not
    /// computed, see `modal().dampingRatioExact`).
    pub exact_pct: Vec<Option<f64>>,
    /// Largest relative misfit of the projected ratios.
    pub worst_relative: f64,
    /// What was fitted and what it cannot do, in words.
    pub note: String,
}

/// `fitDamping(params, options)`.
pub fn fit_damping(p: &Params, o: &FitDampingOptions) -> Result<FitDampingResult, ApiError> {
    let pr = prepare(p)?;
    let k = o.ratios_pct.len();
    if k == 0 || k > MAX_RATIOS.min(pr.sys.n) {
        return Err(ApiError::option("options.ratiosPct", format!("must list 1 to {} ratios, for modes 1..k (got {k})", MAX_RATIOS.min(pr.sys.n))));
    }
    let (lo, hi) = RATIO_RANGE_PCT;
    for (i, &z) in o.ratios_pct.iter().enumerate() {
        if !z.is_finite() || z < lo || z > hi {
            return Err(ApiError::option(&format!("options.ratiosPct[{i}]"), format!("must be a damping ratio in [{}, {}] % (got {})", num(lo), num(hi), num(z))));
        }
    }
    let targets: Vec<f64> = o.ratios_pct.iter().map(|z| z / 100.0).collect();
    let reference = crate::model::case_study::case_study().damping;
    let fit = crate::modal::damping_fit::fit_dashpots(&pr.sys, &pr.lin, &pr.modal.omega, &pr.modal.shapes, &p.damping, &reference, &targets)
        .ok_or_else(|| ApiError::option("options.ratiosPct", "cannot be met: no dashpot group moves these modes (the least-squares problem is degenerate)"))?;
    let mut q = p.clone();
    q.damping = fit.damping.clone();
    // the fitted coefficients must be valid parameters (0 or within their ranges)
    if let Err(e) = q.validate() {
        return Err(ApiError::option("options.ratiosPct", format!("cannot be met within the dashpot ranges ({e})")));
    }
    let sys = System::new(&q)?;
    let lin = Linear::new(&sys);
    let exact = crate::modal::damped::damped_modes(&lin, &pr.modal.shapes);
    let exact_pct = (0..k).map(|s| exact.as_ref().and_then(|d| d.zeta[s]).map(|z| 100.0 * z)).collect();
    let floor = if pr.sys.radiating { " Radiating ends add a radiation damping of their own that the fit cannot lower." } else { "" };
    let note = format!(
        "The nine dashpot groups (θA1..θA4, θB1, θB2, θC, cable, beam) fitted by non-negative least squares to the projected ratios ψᵀCψ/(2ω) of modes 1..{k}, relative misfit up to {:.2} %; where k < 9 leaves them free, the given dashpots are scaled alike. The exact damped ratios differ where the damping is far from proportional.{floor}",
        100.0 * fit.worst_relative
    );
    Ok(FitDampingResult {
        damping: fit.damping,
        target_pct: o.ratios_pct.clone(),
        achieved_pct: fit.achieved.iter().map(|z| 100.0 * z).collect(),
        exact_pct,
        worst_relative: fit.worst_relative,
        note,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_ratio_scales_every_dashpot_alike_and_is_met() {
        let p = Params::default();
        let r = fit_damping(&p, &FitDampingOptions { ratios_pct: vec![1.0] }).unwrap();
        assert!((r.achieved_pct[0] - 1.0).abs() < 1e-6, "{:?}", r.achieved_pct);
        let s = r.damping.theta_c / p.damping.theta_c;
        assert!(s > 1.0);
        for (a, b) in [(r.damping.cable, p.damping.cable), (r.damping.beam, p.damping.beam), (r.damping.theta_a[0], p.damping.theta_a[0])] {
            assert!((a / b / s - 1.0).abs() < 1e-3, "{a} {b} {s}");
        }
    }

    #[test]
    fn bad_ratios_name_the_field() {
        let p = Params::default();
        let e = fit_damping(&p, &FitDampingOptions { ratios_pct: vec![1.0, -2.0] }).unwrap_err().to_string();
        assert!(e.starts_with("options.ratiosPct[1]: must be a damping ratio in [0.01, 30] %"), "{e}");
        let e = fit_damping(&p, &FitDampingOptions { ratios_pct: vec![] }).unwrap_err().to_string();
        assert!(e.starts_with("options.ratiosPct: must list 1 to 8 ratios"), "{e}");
        let e = fit_damping(&p, &FitDampingOptions { ratios_pct: vec![f64::NAN] }).unwrap_err().to_string();
        assert!(e.starts_with("options.ratiosPct[0]"), "{e}");
    }
}
