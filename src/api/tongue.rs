//! `instabilityTongue(params, options, onProgress)`: the lowest load λ at which the
//! Ω-periodic exact response near Ω ≈ 2ω_m ≈ ω_n period-doubles, scanned over Ω and refined
//! ([`crate::harmonic::tongue`]), against the asymptotic saturation load λ* of the 2:1
//! modulation equations.

use super::periodic::{damping_scaled, default_h};
use super::{check_mode, finite_opt, one, one_f, prepare, ApiError, SweepLoad};
use crate::harmonic::outputs::full_coefficients;
use crate::harmonic::model::{BatteryLoad, BatteryModel};
use crate::harmonic::residual::Hb;
use crate::model::Params;
use crate::text::{num, pair};
use serde::{Deserialize, Serialize};

/// Progress of [`instability_tongue`]: force responses done of the total.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Copy, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct TongueProgress {
    /// Done.
    pub done: usize,
    /// Total (grid and refinement).
    pub total: usize,
}

/// Options of [`instability_tongue`].
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct TongueOptions {
    /// 1-based lower mode m of the 2:1 pair (default 1).
    #[serde(default = "one")]
    pub m: usize,
    /// 1-based upper mode n ≈ 2m (default 3).
    #[serde(default = "three")]
    pub n: usize,
    /// Ω window (default: from min(ω_n, 2ω_m) − 0.02 to max(ω_n, 2ω_m) + 0.02).
    #[serde(default)]
    pub omega: Option<[f64; 2]>,
    /// Frequencies of the scan, in [2, 200] (default 13).
    #[serde(default = "thirteen")]
    pub points: usize,
    /// Golden-section steps refining the tip, in [0, 40] (default 8).
    #[serde(default = "eight")]
    pub refine: usize,
    /// λ range searched (default [1e−5, 0.05]), 0 < min < max.
    #[serde(default = "default_tongue_lambda")]
    pub lambda_range: [f64; 2],
    /// Highest harmonic H of Ω, in [1, 25] (default 7).
    #[serde(default = "default_h")]
    pub harmonics: usize,
    /// Damping scale ξ: 0 or in [1e−6, 100] (default 1).
    #[serde(default = "one_f")]
    pub xi: f64,
    /// "rollers" (default) or "mode" (the generalized force on mode n only).
    #[serde(default)]
    pub load: SweepLoad,
    /// Step cap of each force-response continuation, in [2, 5000] (default 150).
    #[serde(default = "default_tongue_steps")]
    pub max_steps: usize,
}

fn three() -> usize {
    3
}
fn thirteen() -> usize {
    13
}
fn eight() -> usize {
    8
}
fn default_tongue_lambda() -> [f64; 2] {
    [1e-5, 0.05]
}
fn default_tongue_steps() -> usize {
    150
}

/// A tip of a threshold curve.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct TongueTip {
    /// Ω.
    pub big_omega: f64,
    /// λ.
    pub lambda: f64,
    /// Modal amplitude of n at Ω there (exact tip; the single-mode amplitude for the
    /// asymptotic one).
    pub amplitude_n: f64,
}

/// Result of [`instability_tongue`].
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct TongueResult {
    /// ω_m, ω_n and σ2 = ω_n − 2ω_m of the model.
    pub omega_m: f64,
    /// ω_n.
    pub omega_n: f64,
    /// σ2.
    pub sigma2: f64,
    /// Scan frequencies.
    pub big_omega: Vec<f64>,
    /// Exact threshold: λ of the first period doubling of the force response at each Ω (null:
    /// none in the range).
    pub lambda: Vec<Option<f64>>,
    /// Modal amplitude of n at Ω at each threshold.
    pub amplitude_n: Vec<Option<f64>>,
    /// Exact tip (refined).
    pub tip: Option<TongueTip>,
    /// Asymptotic threshold λ*(σ1 = Ω − ω_n) of the 2:1 modulation equations at the same Ω
    /// (the single-mode solution's loss of stability, `TwoToOne::saturation`; null where the
    /// coefficients give none).
    pub lambda_star: Vec<Option<f64>>,
    /// Asymptotic tip: the smallest λ* on a 2001-point grid of the window.
    pub asymptotic_tip: TongueTip,
    /// Exact tip λ over the asymptotic tip λ.
    pub ratio: Option<f64>,
    /// Force-response continuations run.
    pub evaluations: usize,
}

/// `instabilityTongue(params, options, onProgress)`: the exact period-doubling threshold of the
/// Ω-periodic response near Ω ≈ 2ω_m ≈ ω_n against the asymptotic λ* ([`crate::harmonic::tongue`]).
pub fn instability_tongue(p: &Params, o: &TongueOptions, progress: &mut dyn FnMut(usize, usize) -> bool) -> Result<TongueResult, ApiError> {
    let p = &o.load.params(p);
    super::checks::check_bilateral(p)?;
    let c0 = prepare(p)?;
    let nm = c0.sys.n;
    let m = check_mode("options.m", o.m, nm)?;
    let n = check_mode("options.n", o.n, nm)?;
    if n <= m {
        return Err(ApiError::option("options.n", format!("must be above m (got m = {}, n = {})", o.m, o.n)));
    }
    if o.points < 2 || o.points > 200 {
        return Err(ApiError::option("options.points", format!("must be an integer in [2, 200] (got {})", num(o.points as f64))));
    }
    if o.refine > 40 {
        return Err(ApiError::option("options.refine", format!("must be an integer in [0, 40] (got {})", num(o.refine as f64))));
    }
    if o.harmonics < 1 || o.harmonics > 25 {
        return Err(ApiError::option("options.harmonics", format!("must be an integer in [1, 25] (got {})", num(o.harmonics as f64))));
    }
    if o.max_steps < 2 || o.max_steps > 5000 {
        return Err(ApiError::option("options.maxSteps", format!("must be an integer in [2, 5000] (got {})", num(o.max_steps as f64))));
    }
    let xi = super::checks::check_xi("options.xi", o.xi)?;
    let (l0, l1) = (finite_opt("options.lambdaRange[0]", o.lambda_range[0])?, finite_opt("options.lambdaRange[1]", o.lambda_range[1])?);
    if !(l0 > 0.0 && l1 > l0) {
        return Err(ApiError::option("options.lambdaRange", format!("must be [min, max] with 0 < min < max (got {})", pair(l0, l1))));
    }
    let (wm, wn) = (c0.modal.omega[m], c0.modal.omega[n]);
    let window = match o.omega {
        Some(w) => {
            let (a, b) = (finite_opt("options.omega[0]", w[0])?, finite_opt("options.omega[1]", w[1])?);
            if !(a > 0.0 && b > a) {
                return Err(ApiError::option("options.omega", format!("must be [min, max] with 0 < min < max (got {})", pair(a, b))));
            }
            [a, b]
        }
        None => [wn.min(2.0 * wm) - 0.02, wn.max(2.0 * wm) + 0.02],
    };
    let pr = if xi == 1.0 { c0 } else { prepare(&damping_scaled(p, xi))? };
    let (sys, lin, modal) = (&pr.sys, &pr.lin, &pr.modal);
    let psi_n = modal.shape(n);
    let load = match o.load {
        SweepLoad::Rollers | SweepLoad::InPhase | SweepLoad::Travelling => BatteryLoad::rollers(sys),
        SweepLoad::Mode => BatteryLoad::single_mode(lin, &psi_n),
    };
    let model = BatteryModel::new(sys, lin, load);
    let hb = Hb::new(&model, o.harmonics, 4 * o.harmonics + 4, 1);
    let t = crate::harmonic::tongue::tongue(&hb, window, o.points, [l0, l1], o.max_steps, 1.5, o.refine, progress);
    let mpsi = &lin.m * &psi_n;
    let amp_n = |z: &[f64], w: f64, l: f64| -> Option<f64> {
        let x = full_coefficients(&hb, z, w, l).ok()?;
        let nn = sys.n;
        let proj = |s: usize| (0..nn).map(|i| mpsi[i] * x[s * nn + i]).sum::<f64>();
        Some(proj(1).hypot(proj(2)))
    };
    let amplitude_n: Vec<Option<f64>> = t.z.iter().zip(&t.big_omega).zip(&t.lambda).map(|((z, &w), l)| match (z, l) {
        (Some(z), Some(l)) => amp_n(z, w, *l),
        _ => None,
    }).collect();
    let tip = t.tip.as_ref().map(|(w, l, z)| TongueTip { big_omega: *w, lambda: *l, amplitude_n: amp_n(z, *w, *l).unwrap_or(0.0) });
    // asymptotic λ*(σ1) (computed on the undamped-scaled system: ξ enters TwoToOne)
    let ops = crate::operators::Operators::new(&pr.sys);
    let sigma2 = wn - 2.0 * wm;
    let pair = crate::perturbation::two_to_one::PairData::new(&ops, &modal.omega, &modal.shapes, &lin.c, &lin.f0, m, n, sigma2).with_load(lin, &modal.shapes, m, n);
    let star = |w: f64| -> (f64, f64) {
        let tt = crate::perturbation::two_to_one::TwoToOne { pair, excited: crate::perturbation::two_to_one::Excited::N, lambda: 1.0, sigma1: w - wn, xi: 1.0 };
        tt.saturation().map_or((f64::INFINITY, 0.0), |s| (s.lambda_star, s.an_saturated))
    };
    let lambda_star: Vec<f64> = t.big_omega.iter().map(|&w| star(w).0).collect();
    let fine = 2000;
    let (mut aw, mut al, mut aa) = (window[0], f64::INFINITY, 0.0);
    for j in 0..=fine {
        let w = window[0] + (window[1] - window[0]) * j as f64 / fine as f64;
        let (l, a) = star(w);
        if l < al {
            (aw, al, aa) = (w, l, a);
        }
    }
    let ratio = tip.as_ref().map(|t| t.lambda / al);
    Ok(TongueResult {
        omega_m: wm,
        omega_n: wn,
        sigma2,
        big_omega: t.big_omega.clone(),
        lambda: t.lambda.clone(),
        amplitude_n,
        tip,
        lambda_star: lambda_star.iter().map(|&l| if l.is_finite() { Some(l) } else { None }).collect(),
        asymptotic_tip: TongueTip { big_omega: aw, lambda: al, amplitude_n: aa },
        ratio,
        evaluations: t.evaluations,
    })
}
