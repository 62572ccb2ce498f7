//! `timeSweep(params, options, onProgress)`: the paper's sweep protocol on the exact equations
//! (generalized-α, [`crate::integrator::sweep`]), with the roller loads of its points.

use super::checks::{check_mode, default_lambda, finite_opt, one, prepare};
use super::error::ApiError;
use super::loads;
use crate::integrator::sweep::{self, Direction, Progress, SweepError, SweepOptions};
use crate::model::Params;
use crate::text::{num, pair};
use serde::{Deserialize, Serialize};

/// Options of [`time_sweep`] (nondimensional Ω).
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct TimeSweepOptions {
    /// Ω range [min, max] (default [0.30, 0.40], around ω1).
    #[serde(default = "default_sweep_omega")]
    pub omega: [f64; 2],
    /// Number of frequencies, in [1, 2000] (default 60).
    #[serde(default = "default_sweep_n")]
    pub n: usize,
    /// "up", "down" or "both" (default "both").
    #[serde(default = "default_direction")]
    pub direction: Direction,
    /// Periods per frequency, in [1, 100000] (paper: 500).
    #[serde(default = "default_periods")]
    pub periods: usize,
    /// Steps per period, in [8, 10000] (paper: 40).
    #[serde(default = "default_spp")]
    pub steps_per_period: usize,
    /// Load amplitude λ (default 8.27e−3).
    #[serde(default = "default_lambda")]
    pub lambda: f64,
    /// Force amplitude per roller F [kN] instead of `lambda` (issue 25: λ = F/f_c with
    /// f_c = EI_hb/L_hb², `src/api/excitation.rs`), in [1e−6, 1e5]; absent: `lambda`.
    #[serde(default)]
    pub force_kn: Option<f64>,
    /// Rope-profile amplitude δ [mm] instead of `lambda` (issue 25, `src/api/excitation.rs`):
    /// `N_i = N_i,static + K_i f_c (Δ_i + δ cos(Ωt − φ_i))` inside the unilateral clip, in
    /// [1e−6, 100] (plausible 0.01–0.5); λ then stands for δ/L_hb. Absent: `lambda`.
    #[serde(default)]
    pub profile_mm: Option<f64>,
    /// ρ∞ of generalized-α, in [0, 1] (default 0.8).
    #[serde(default = "default_rho")]
    pub rho_inf: f64,
    /// Periods of the steady-state window (default 10).
    #[serde(default = "default_measure")]
    pub measure_periods: usize,
    /// Early stop on the block-to-block change of the modal amplitude (e.g. 1e−4); absent or
    /// null: the paper protocol (all periods).
    #[serde(default)]
    pub early_stop: Option<f64>,
    /// 1-based mode whose modal amplitude is reported (default 1).
    #[serde(default = "one")]
    pub mode: usize,
    /// Ω inside `omega` at which (at the nearest grid frequency, in each direction) the states
    /// over the last period are returned as `frames` (Fig. 6e–f from the sweeps; positions by
    /// `configuration(params, { xs: frames })`); absent: none.
    #[serde(default)]
    pub frames_at: Option<f64>,
    /// Number of frames over that period, in [1, 1000] (default 24).
    #[serde(default = "default_frame_samples")]
    pub frame_samples: usize,
    /// Where the load acts: "rollers" (default), "inPhase", "travelling" or "mode" (see
    /// [`SweepLoad`]).
    #[serde(default)]
    pub load: SweepLoad,
}

/// Where the load of a time sweep acts.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "camelCase")]
pub enum SweepLoad {
    /// The parameters' roller loads along e2 through the exact J_Pᵀe2 (paper eq. 6): λ cos Ωt at
    /// every roller for `params.lPer = 0`, the travelling wave λ cos(Ωt − 2π s_i/L_per) otherwise
    /// (`crate::model::load`).
    #[default]
    Rollers,
    /// λ cos Ωt at every roller, in phase, whatever `params.lPer` (the paper's eq. 7 load).
    InPhase,
    /// The travelling wave λ cos(Ωt − 2π s_i/L_per) with L_per = `params.lPer`, or the paper's
    /// 0.02346 L_hb when `params.lPer` is 0.
    Travelling,
    /// The generalized force λ cos Ωt M0 ψ_m ψ_mᵀ f0, which forces the reported mode m only:
    /// the loading of the single-mode modulation equations (31)–(32), to separate their
    /// approximation from the response of the other modes to the roller loads.
    Mode,
}

impl SweepLoad {
    /// The parameters with the load model this option asks for ("inPhase": lPer = 0;
    /// "travelling": lPer, or the paper's value if it is 0; "rollers", "mode": as given).
    pub fn params(&self, p: &Params) -> Params {
        let mut q = p.clone();
        match self {
            SweepLoad::InPhase => q.l_per = 0.0,
            SweepLoad::Travelling if q.l_per == 0.0 && q.beam_length.is_finite() => q.l_per = crate::model::load::paper_l_per(q.beam_length),
            _ => {}
        }
        q
    }
}

fn default_frame_samples() -> usize {
    24
}
fn default_sweep_omega() -> [f64; 2] {
    [0.30, 0.40]
}
fn default_sweep_n() -> usize {
    60
}
fn default_direction() -> Direction {
    Direction::Both
}
fn default_periods() -> usize {
    500
}
fn default_spp() -> usize {
    40
}
fn default_rho() -> f64 {
    0.8
}
fn default_measure() -> usize {
    10
}

/// Range of the sweep frequencies Ω (nondimensional): from 1e−4 (periods of 6e4 time units)
/// to 1000 (above every mode of the model's meshes by far).
pub const SWEEP_OMEGA_RANGE: (f64, f64) = (1e-4, 1e3);

/// `timeSweep(params, options, onProgress)`: the paper's sweep protocol on the exact equations.
/// `progress` is called after every frequency and at least every few thousand steps' worth of
/// work in between (see [`crate::integrator::sweep`]); returning false cancels, also on the
/// last call. An integration failure names `options.stepsPerPeriod`; a cancel names
/// `onProgress`.
pub fn time_sweep(p: &Params, o: &TimeSweepOptions, progress: &mut dyn FnMut(&Progress) -> bool) -> Result<loads::TimeSweepResult, ApiError> {
    let ex = super::excitation::resolve(p, o.lambda, o.force_kn, o.profile_mm, None)?;
    if ex.profile && o.load == SweepLoad::Mode {
        return Err(ApiError::option("options.profileMm", "cannot be combined with load \"mode\" (a generalized force on one mode, not an excitation through the linings); use load \"rollers\""));
    }
    let o = &TimeSweepOptions { lambda: ex.lambda, force_kn: None, profile_mm: None, ..o.clone() };
    let p = &o.load.params(p);
    let mut pr = prepare(p)?;
    if ex.profile {
        pr.sys.set_profile_excitation();
    }
    let m = check_mode("options.mode", o.mode, pr.sys.n)?;
    let (w0, w1) = (finite_opt("options.omega[0]", o.omega[0])?, finite_opt("options.omega[1]", o.omega[1])?);
    let (wlo, whi) = SWEEP_OMEGA_RANGE;
    if !(w0 > 0.0 && w1 >= w0) {
        return Err(ApiError::option("options.omega", format!("must be [min, max] with 0 < min <= max (got {})", pair(w0, w1))));
    }
    if w0 < wlo || w1 > whi {
        return Err(ApiError::option("options.omega", format!("must lie within {} (got {})", pair(wlo, whi), pair(w0, w1))));
    }
    if o.n < 1 || o.n > 2000 {
        return Err(ApiError::option("options.n", format!("must lie in [1, 2000] (got {})", num(o.n as f64))));
    }
    if o.periods < 1 || o.periods > 100_000 {
        return Err(ApiError::option("options.periods", format!("must lie in [1, 100000] (got {})", num(o.periods as f64))));
    }
    if o.steps_per_period < 8 || o.steps_per_period > 10_000 {
        return Err(ApiError::option("options.stepsPerPeriod", format!("must lie in [8, 10000] (got {})", num(o.steps_per_period as f64))));
    }
    let lambda = finite_opt("options.lambda", o.lambda)?;
    if lambda.abs() > 1e3 {
        return Err(ApiError::option("options.lambda", format!("must lie in [−1000, 1000] (got {})", num(lambda))));
    }
    let rho = finite_opt("options.rhoInf", o.rho_inf)?;
    if !(0.0..=1.0).contains(&rho) {
        return Err(ApiError::option("options.rhoInf", format!("must lie in [0, 1] (got {})", num(rho))));
    }
    if o.measure_periods < 1 || o.measure_periods > 100_000 {
        return Err(ApiError::option("options.measurePeriods", format!("must lie in [1, 100000] (got {})", num(o.measure_periods as f64))));
    }
    if let Some(e) = o.early_stop {
        if !(e.is_finite() && e > 0.0 && e <= 1.0) {
            return Err(ApiError::option("options.earlyStop", format!("must be a number in (0, 1] or null (got {})", num(e))));
        }
    }
    if let Some(wa) = o.frames_at {
        let wa = finite_opt("options.framesAt", wa)?;
        if !(w0..=w1).contains(&wa) {
            return Err(ApiError::option("options.framesAt", format!("must lie in the sweep range {} (got {})", pair(w0, w1), num(wa))));
        }
    }
    if o.frame_samples < 1 || o.frame_samples > 1000 {
        return Err(ApiError::option("options.frameSamples", format!("must lie in [1, 1000] (got {})", num(o.frame_samples as f64))));
    }
    let so = SweepOptions {
        omega: [w0, w1],
        n: o.n,
        direction: o.direction,
        periods: o.periods,
        steps_per_period: o.steps_per_period,
        lambda,
        rho_inf: rho,
        measure_periods: o.measure_periods,
        early_stop: o.early_stop,
        mode: m,
        frames_at: o.frames_at,
        frame_samples: o.frame_samples,
        modal_load: o.load == SweepLoad::Mode,
    };
    let total = match o.direction {
        Direction::Both => 2 * o.n,
        _ => o.n,
    };
    let r = sweep::time_sweep(&pr.sys, &pr.lin, &pr.modal.shape(m), &so, progress).map_err(|e| match e {
        SweepError::Cancelled { done } => ApiError::option("onProgress", format!("returned false: the time sweep was cancelled after {done} of {total} frequencies")),
        SweepError::Integration { big_omega, error: error @ crate::integrator::IntegrationError::Runaway { .. } } => ApiError::option(
            "params.stops",
            format!(
                "the battery ran away at Ω = {}: {error}; with unilateral contact a released balancer is held only by its end stops (params.stops.enabled), so switch them on or lower lambda",
                num(big_omega)
            ),
        ),
        SweepError::Integration { big_omega, error } => ApiError::option(
            "options.stepsPerPeriod",
            format!("the time integration failed at Ω = {}: {error}; raise stepsPerPeriod, lower lambda or change omega", num(big_omega)),
        ),
    })?;
    Ok(loads::sweep_loads(p, &pr.sys, r))
}
