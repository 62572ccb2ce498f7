//! Roller loads in the API results (issue 13): the per-point contact forces of every response
//! family ([`RollerSeries`]), the summary of a result ([`RollerSummary`]: static loads, the
//! smallest margin, where a roller first lifts off or is overloaded), and
//! `rollerLoads(params, { x | xs | states })` for any state.
//!
//! The law and its formulas are in [`crate::loads`]; this file only gathers and shapes.

use super::checks::{check_state, check_states, MAX_STATES};
use super::error::ApiError;
use crate::loads::{crossings, first, ContactLaw, DeflectionRange, Failure, FailureKind, RollerStats};
use crate::model::{Params, System};
use crate::text::num;
use serde::{Deserialize, Serialize};

/// Contact forces along one branch, per point.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Default, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct RollerSeries {
    /// Smallest N_i over the period per point [N] (8 per point, P1..P8).
    #[cfg_attr(test, ts(type = "(Float64Array | number[])[]"))]
    pub min: Vec<[f64; 8]>,
    /// Largest N_i per point [N].
    #[cfg_attr(test, ts(type = "(Float64Array | number[])[]"))]
    pub max: Vec<[f64; 8]>,
    /// Smallest lift-off margin min N_i / N_i,static over the rollers, per point
    /// (Float64Array in `primaryResonance`, an Array elsewhere).
    #[cfg_attr(test, ts(type = "Float64Array | number[]"))]
    pub margin: Vec<f64>,
    /// Its roller (1-based), per point.
    pub critical_roller: Vec<usize>,
    /// Largest max N_i / allowable load, per point.
    #[cfg_attr(test, ts(type = "Float64Array | number[]"))]
    pub load_ratio: Vec<f64>,
    /// Within the model (no roller lifts off), per point.
    pub valid: Vec<bool>,
}

impl RollerSeries {
    /// The series of per-point stats.
    pub fn of(stats: &[RollerStats]) -> Self {
        RollerSeries {
            min: stats.iter().map(|s| s.min).collect(),
            max: stats.iter().map(|s| s.max).collect(),
            margin: stats.iter().map(|s| s.min_margin).collect(),
            critical_roller: stats.iter().map(|s| s.critical_roller).collect(),
            load_ratio: stats.iter().map(|s| s.max_load_ratio).collect(),
            valid: stats.iter().map(|s| !s.lifts_off).collect(),
        }
    }
}

/// The extreme point of a result.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Extreme {
    /// The value (margin or load ratio).
    pub value: f64,
    /// Roller (1-based).
    pub roller: usize,
    /// Branch index.
    pub branch: usize,
    /// Point index.
    pub index: usize,
    /// Parameter (Ω or λ) of the point.
    pub param: f64,
    /// Stability of the point (null where not known).
    pub stable: Option<bool>,
}

/// Roller loads of a whole result.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct RollerSummary {
    /// What `param` is: "bigOmega" or "lambda".
    pub parameter: &'static str,
    /// N_i,static [N].
    pub static_loads: [f64; 8],
    /// Allowable roller load [N].
    pub allowable_load: f64,
    /// K_i f_c [N]: contact force per unit nondimensional deflection.
    pub stiffness: [f64; 8],
    /// Smallest margin over every point (null for a result without points).
    pub min_margin: Option<Extreme>,
    /// Smallest margin over the stable points.
    pub min_margin_stable: Option<Extreme>,
    /// Largest load ratio over every point.
    pub max_load_ratio: Option<Extreme>,
    /// Every crossing of margin 0 or load ratio 1 along the branches.
    pub failures: Vec<Failure>,
    /// The lift-off met first as the parameter rises.
    pub first_lift_off: Option<Failure>,
    /// The overload met first as the parameter rises.
    pub first_overload: Option<Failure>,
    /// Points outside the model (a roller lifts off).
    pub invalid_points: usize,
    /// Stable points outside the model.
    pub invalid_stable_points: usize,
}

/// One branch's input to [`summarize`].
pub struct BranchLoads<'a> {
    /// Branch index.
    pub branch: usize,
    /// Parameter per point.
    pub param: &'a [f64],
    /// Stats per point.
    pub stats: &'a [RollerStats],
    /// Stability per point.
    pub stable: Vec<Option<bool>>,
}

/// The summary of a result's branches.
pub fn summarize(law: &ContactLaw, parameter: &'static str, branches: &[BranchLoads]) -> RollerSummary {
    let mut s = RollerSummary {
        parameter,
        static_loads: law.statics,
        allowable_load: law.allowable,
        stiffness: law.stiffness,
        min_margin: None,
        min_margin_stable: None,
        max_load_ratio: None,
        failures: vec![],
        first_lift_off: None,
        first_overload: None,
        invalid_points: 0,
        invalid_stable_points: 0,
    };
    for b in branches {
        for (j, st) in b.stats.iter().enumerate() {
            let stable = b.stable.get(j).copied().flatten();
            let ex = |value: f64, roller: usize| Extreme { value, roller, branch: b.branch, index: j, param: b.param[j], stable };
            if s.min_margin.as_ref().is_none_or(|e| st.min_margin < e.value) {
                s.min_margin = Some(ex(st.min_margin, st.critical_roller));
            }
            if stable == Some(true) && s.min_margin_stable.as_ref().is_none_or(|e| st.min_margin < e.value) {
                s.min_margin_stable = Some(ex(st.min_margin, st.critical_roller));
            }
            if s.max_load_ratio.as_ref().is_none_or(|e| st.max_load_ratio > e.value) {
                s.max_load_ratio = Some(ex(st.max_load_ratio, st.most_loaded_roller));
            }
            if st.lifts_off {
                s.invalid_points += 1;
                if stable == Some(true) {
                    s.invalid_stable_points += 1;
                }
            }
        }
        s.failures.extend(crossings(b.branch, b.param, b.stats, &b.stable));
    }
    s.first_lift_off = first(&s.failures, FailureKind::LiftOff);
    s.first_overload = first(&s.failures, FailureKind::Overload);
    s
}

/// Options of [`roller_loads`]: one state, several states, or several motions.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct RollerLoadOptions {
    /// One state x (DOF order of `modal().dofs`, nondimensional; an Array or a Float64Array).
    #[serde(default)]
    #[cfg_attr(test, ts(type = "ArrayLike<number> | null"))]
    pub x: Option<Vec<f64>>,
    /// Several states: their forces, and the stats over all of them (as samples of one motion,
    /// e.g. the frames of a period).
    #[serde(default)]
    #[cfg_attr(test, ts(type = "ArrayLike<number>[]"))]
    pub xs: Option<Vec<Vec<f64>>>,
    /// Several motions, each a list of states: the stats of each.
    #[serde(default)]
    #[cfg_attr(test, ts(type = "ArrayLike<number>[][]"))]
    pub states: Option<Vec<Vec<Vec<f64>>>>,
}

/// Result of [`roller_loads`].
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct RollerLoadResult {
    /// N_i,static [N].
    pub static_loads: [f64; 8],
    /// Allowable roller load [N].
    pub allowable_load: f64,
    /// K_i f_c [N] per unit nondimensional deflection.
    pub stiffness: [f64; 8],
    /// Index in x (0-based, DOF order) of the cable node under each roller: Δ_i = u_Pi·e2 − x[j].
    pub contact_dofs: [usize; 8],
    /// N_i of `x` [N].
    pub forces: Option<[f64; 8]>,
    /// Δ_i of `x` (nondimensional).
    pub deflections: Option<[f64; 8]>,
    /// N_i of each state of `xs` [N].
    pub forces_xs: Vec<[f64; 8]>,
    /// Stats over the states of `xs` (null without `xs`).
    pub stats: Option<RollerStats>,
    /// Stats of each motion of `states`.
    pub motions: Vec<RollerStats>,
}

/// `rollerLoads(params, { x | xs | states })`: contact forces N_i = N_i,static + K_i f_c Δ_i of
/// any state, with the lift-off margins and load ratios. Only the system is assembled.
pub fn roller_loads(p: &Params, o: &RollerLoadOptions) -> Result<RollerLoadResult, ApiError> {
    let sys = System::new(p)?;
    let n = sys.n;
    if o.x.is_none() && o.xs.is_none() && o.states.is_none() {
        return Err(ApiError::option("options.x", "give x (one state), xs (states) or states (motions, each a list of states)"));
    }
    // the field the caller gave, when it holds nothing
    for (field, empty) in [("options.xs", o.xs.as_ref().is_some_and(|v| v.is_empty())), ("options.states", o.states.as_ref().is_some_and(|v| v.is_empty()))] {
        if empty {
            return Err(ApiError::option(field, "must hold at least one state (got an empty list)"));
        }
    }
    let no_xs = Vec::new();
    let no_states = Vec::new();
    let xs = o.xs.as_ref().unwrap_or(&no_xs);
    let states = o.states.as_ref().unwrap_or(&no_states);
    if let Some(x) = &o.x {
        check_state("options.x", x, n)?;
    }
    check_states("options.xs", xs, n)?;
    let total: usize = states.iter().map(|m| m.len()).sum();
    if states.len() > MAX_STATES || total > 20 * MAX_STATES {
        return Err(ApiError::option("options.states", format!("must hold at most {MAX_STATES} motions and {} states in all (got {} and {})", 20 * MAX_STATES, num(states.len() as f64), num(total as f64))));
    }
    for (m, xs) in states.iter().enumerate() {
        if xs.is_empty() {
            return Err(ApiError::option(&format!("options.states[{m}]"), "must hold at least one state"));
        }
        check_states(&format!("options.states[{m}]"), xs, n)?;
    }
    let law = ContactLaw::new(p, &sys);
    let deflections = o.x.as_ref().map(|x| sys.contact_deflections(x));
    let stats = (!xs.is_empty()).then(|| law.stats(&DeflectionRange::of_states(&sys, xs.iter().map(|x| x.as_slice()))));
    Ok(RollerLoadResult {
        static_loads: law.statics,
        allowable_load: law.allowable,
        stiffness: law.stiffness,
        contact_dofs: sys.contact_dof,
        forces: deflections.map(|d| law.forces(&d)),
        deflections,
        forces_xs: xs.iter().map(|x| law.forces(&sys.contact_deflections(x))).collect(),
        stats,
        motions: states.iter().map(|xs| law.stats(&DeflectionRange::of_states(&sys, xs.iter().map(|x| x.as_slice())))).collect(),
    })
}

/// Samples per period of the asymptotic primary-resonance states (parabola-refined extremes).
pub const PRIMARY_SAMPLES: usize = 48;

/// Deflection range of the asymptotic primary-resonance state of amplitude a over one period:
/// x(τ) = aψ cos τ + ½a² X21 cos 2τ + ¼a² X22 (x1 + x2, as `primaryConfigurations` draws it).
pub fn primary_range(sys: &System, psi: &nalgebra::DVector<f64>, fb: &crate::perturbation::FullBasisGamma, a: f64) -> DeflectionRange {
    let n = sys.n;
    DeflectionRange::of_periodic(sys, PRIMARY_SAMPLES, |tau| (0..n).map(|i| a * psi[i] * tau.cos() + 0.5 * a * a * fb.x21[i] * (2.0 * tau).cos() + 0.25 * a * a * fb.x22[i]).collect())
}

/// Deflection range of a first-order 2:1 state `(p_m, q_m, p_n, q_n)` over the period of the
/// slower mode: x(τ) = Re(z_m e^{iτ}) ψ_m + Re(z_n e^{2iτ}) ψ_n (z_k = p_k + i q_k, module doc
/// of `perturbation::two_to_one`: x1 = A_m ψ_m e^{iω_m t} + A_n ψ_n e^{iω_n t} + cc with
/// A_k = ½ z_k e^{iν_k t1}, mode m at half the frequency of mode n).
pub fn two_mode_range(sys: &System, psi_m: &nalgebra::DVector<f64>, psi_n: &nalgebra::DVector<f64>, z: &[f64; 4]) -> DeflectionRange {
    let n = sys.n;
    DeflectionRange::of_periodic(sys, 64, |tau| {
        let cm = z[0] * tau.cos() - z[1] * tau.sin();
        let cn = z[2] * (2.0 * tau).cos() - z[3] * (2.0 * tau).sin();
        (0..n).map(|i| cm * psi_m[i] + cn * psi_n[i]).collect()
    })
}

/// Result of `timeSweep`: the sweep (its fields at the top level, as before) and the roller
/// loads of its points (over each point's measurement window).
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct TimeSweepResult {
    /// The sweep.
    #[serde(flatten)]
    pub sweep: crate::integrator::sweep::SweepResult,
    /// Roller loads of the up points (branch 0) and down points (branch 1).
    pub roller_loads: SweepRollerLoads,
}

/// Roller loads of a sweep.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct SweepRollerLoads {
    /// Per up point.
    pub up: RollerSeries,
    /// Per down point.
    pub down: RollerSeries,
    /// Summary (branch 0 = up, 1 = down; parameter Ω; stability unknown: null).
    pub summary: RollerSummary,
}

impl std::ops::Deref for TimeSweepResult {
    type Target = crate::integrator::sweep::SweepResult;
    fn deref(&self) -> &Self::Target {
        &self.sweep
    }
}

/// The roller loads of a finished sweep.
pub fn sweep_loads(p: &Params, sys: &System, sweep: crate::integrator::sweep::SweepResult) -> TimeSweepResult {
    let law = ContactLaw::new(p, sys);
    let stats = |pts: &[crate::integrator::sweep::SweepPoint]| -> Vec<RollerStats> {
        pts.iter().map(|q| law.stats(&DeflectionRange { min: q.contact_min, max: q.contact_max })).collect()
    };
    let (su, sd) = (stats(&sweep.up), stats(&sweep.down));
    let (wu, wd): (Vec<f64>, Vec<f64>) = (sweep.up.iter().map(|q| q.big_omega).collect(), sweep.down.iter().map(|q| q.big_omega).collect());
    let summary = summarize(
        &law,
        "bigOmega",
        &[
            BranchLoads { branch: 0, param: &wu, stats: &su, stable: vec![] },
            BranchLoads { branch: 1, param: &wd, stats: &sd, stable: vec![] },
        ],
    );
    TimeSweepResult { roller_loads: SweepRollerLoads { up: RollerSeries::of(&su), down: RollerSeries::of(&sd), summary }, sweep }
}
