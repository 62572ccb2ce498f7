//! `configuration(params, { x, xs })` and `primaryConfigurations(params, { … })`: positions of the
//! battery for drawing, through the exact kinematics of `src/model/system.rs` (so the page does
//! not re-implement them), and the steady states of the primary resonance at one Ω over one
//! period (Fig. 6e–f, from the asymptotic solution x1 + x2).

use super::checks::{check_force, check_load, check_mode, check_state, check_states, default_basis, default_lambda, finite_opt, one, one_f, prepare, Basis, ModeData};
use super::error::ApiError;
use super::loads::primary_range;
use super::sweep::SWEEP_OMEGA_RANGE;
use crate::text::num;
use crate::model::beam::{cantilever_root, cantilever_shape};
use crate::model::{Params, System, POINT_NAMES};
use serde::{Deserialize, Serialize};

/// Positions of the battery for one state, in metres, battery frame, relative to C's reference.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Configuration {
    /// P1..P8, A1..A4, B1, B2, C (names in [`ConfigurationResult::names`]).
    pub points: Vec<[f64; 2]>,
    /// Cable nodes from the left support to the right support (supports fixed).
    pub cable: Vec<[f64; 2]>,
    /// The hoisting beam, 25 points from the clamp (a beam length from C along the global
    /// horizontal −e1⁰) to the tip C: deflection `L Σ φ_b(ξ) q_b` along e2⁰.
    pub beam: Vec<[f64; 2]>,
}

/// Result of [`configuration`].
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct ConfigurationResult {
    /// Point names.
    pub names: Vec<&'static str>,
    /// Reference configuration (x = 0).
    pub reference: Configuration,
    /// The configuration of `x` (absent when only `xs` is given).
    pub displaced: Option<Configuration>,
    /// The configurations of `xs`, in order.
    pub frames: Vec<Configuration>,
    /// e2⁰ (global vertical) in the battery frame: the beam tip C moves along it.
    pub vertical: [f64; 2],
    /// Length scale L_hb [m] (x is nondimensional: lengths in L_hb, angles in rad).
    pub length_scale: f64,
}

/// Options of [`configuration`]: one state `x`, or many `xs` (one model set-up for all).
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct ConfigurationOptions {
    /// Generalized coordinates in the DOF order of `modal().dofs` (nondimensional).
    #[serde(default)]
    pub x: Option<Vec<f64>>,
    /// Several states (e.g. the frames of an animation).
    #[serde(default)]
    pub xs: Vec<Vec<f64>>,
}

fn config_of(sys: &System, x: &[f64]) -> Configuration {
    let l = sys.scales.length;
    let pos = sys.positions(x);
    let refp = sys.reference_positions();
    let points = pos.iter().map(|r| [r[0] * l, r[1] * l]).collect();
    // Cable: straight along e1 through the contact points' reference heights (linear between
    // them, constant beyond P1 and P8); node i (0 = left end) has DOF `sys.node_dof(i)` (none
    // at a fixed support).
    let xp: Vec<f64> = (0..8).map(|i| refp[i][0] * l).collect();
    let yp: Vec<f64> = (0..8).map(|i| refp[i][1] * l).collect();
    let yref = |xn: f64| -> f64 {
        if xn <= xp[0] {
            return yp[0];
        }
        for i in 0..7 {
            if xn <= xp[i + 1] {
                let t = (xn - xp[i]) / (xp[i + 1] - xp[i]);
                return yp[i] + t * (yp[i + 1] - yp[i]);
            }
        }
        yp[7]
    };
    let cable = sys
        .mesh
        .node_x
        .iter()
        .enumerate()
        .map(|(i, &xn)| {
            let w = sys.node_dof(i).map_or(0.0, |d| x[d]);
            [xn, yref(xn) + w * l]
        })
        .collect();
    let b0 = sys.beam_dof();
    let (g, e1g) = (sys.g, [sys.g[1], -sys.g[0]]);
    let betas: Vec<f64> = (1..=sys.nb).map(cantilever_root).collect();
    let beam = (0..=24)
        .map(|i| {
            let xi = i as f64 / 24.0;
            let w: f64 = betas.iter().enumerate().map(|(b, &be)| cantilever_shape(be, xi) * x[b0 + b]).sum::<f64>() * l;
            let along = -(1.0 - xi) * l;
            [along * e1g[0] + w * g[0], along * e1g[1] + w * g[1]]
        })
        .collect();
    Configuration { points, cable, beam }
}

/// `configuration(params, { x, xs })`: only the system is assembled (no modal analysis), so a
/// call costs little more than the kinematics.
pub fn configuration(p: &Params, o: &ConfigurationOptions) -> Result<ConfigurationResult, ApiError> {
    let sys = System::new(p)?;
    let n = sys.n;
    if o.x.is_none() && o.xs.is_empty() {
        return Err(ApiError::option("options.x", "give x (one state) or xs (a list of states)"));
    }
    if let Some(x) = &o.x {
        check_state("options.x", x, n)?;
    }
    check_states("options.xs", &o.xs, n)?;
    Ok(ConfigurationResult {
        names: POINT_NAMES.to_vec(),
        reference: config_of(&sys, &vec![0.0; n]),
        displaced: o.x.as_ref().map(|x| config_of(&sys, x)),
        frames: o.xs.iter().map(|x| config_of(&sys, x)).collect(),
        vertical: sys.g,
        length_scale: sys.scales.length,
    })
}

/// Options of [`primary_configurations`].
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct PrimaryConfigurationOptions {
    /// 1-based mode (default 1).
    #[serde(default = "one")]
    pub mode: usize,
    /// Load λ (default 8.27e−3).
    #[serde(default = "default_lambda")]
    pub lambda: f64,
    /// Force amplitude per roller F [kN] instead of `lambda` (issue 25: λ = F/f_c with
    /// f_c = EI_hb/L_hb², `src/api/excitation.rs`), in [1e−6, 1e5]; absent: `lambda`.
    #[serde(default)]
    pub force_kn: Option<f64>,
    /// Rope-profile amplitude δ [mm]: refused by this call (the asymptotic theory takes the
    /// roller loads as external forces; `src/api/excitation.rs`); use periodicResponse or
    /// timeSweep.
    #[serde(default)]
    pub profile_mm: Option<f64>,
    /// Damping scale ξ (default 1).
    #[serde(default = "one_f")]
    pub xi: f64,
    /// Forcing frequency Ω (default 0.3623, Fig. 6e–f).
    #[serde(default = "omega_default")]
    pub big_omega: f64,
    /// Samples over one period, in [4, 720] (default 48).
    #[serde(default = "samples_default")]
    pub samples: usize,
    /// Basis of Γ and of the second-order solution (default "full").
    #[serde(default = "default_basis")]
    pub basis: Basis,
}

fn omega_default() -> f64 {
    0.3623
}
fn samples_default() -> usize {
    48
}

/// One steady state at Ω.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct SteadyState {
    /// Modal amplitude a.
    pub a: f64,
    /// Phase γ of eq. (32) (response lags the load by −γ).
    pub phase: f64,
    /// Phase ε of the complex modal force (`crate::model::load`; 0 for in-phase loads): the
    /// frames' τ is `Ωt + ε − γ`, i.e. x1 = aψ cos(Ωt + ε − γ) in the time of the roller loads.
    pub force_phase: f64,
    /// Stability (Jacobian of eq. 32).
    pub stable: bool,
    /// Configurations at τ = 2πk/samples over one period, x(τ) = aψ cos τ + ½a² X21 cos 2τ + ¼a² X22.
    pub frames: Vec<Configuration>,
    /// Largest displacement of any point over the period [m].
    pub max_displacement: f64,
    /// Contact forces of the rollers over the period (x1 + x2, parabola-refined extremes).
    pub rollers: crate::loads::RollerStats,
}

/// Result of [`primary_configurations`].
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct PrimaryConfigurationResult {
    /// Mode.
    pub mode: usize,
    /// Ω and σ = Ω − ω.
    pub big_omega: f64,
    /// Detuning.
    pub sigma: f64,
    /// Point names.
    pub names: Vec<&'static str>,
    /// Reference configuration.
    pub reference: Configuration,
    /// Every steady state at Ω, ascending amplitude (three in the multistable range).
    pub states: Vec<SteadyState>,
}

/// `primaryConfigurations(params, { mode, lambda, xi, bigOmega, samples, basis })`: every
/// steady state of the primary resonance at Ω (roots of eq. 33) with its stability and the
/// battery's configuration over one period from x1 + x2.
pub fn primary_configurations(p: &Params, o: &PrimaryConfigurationOptions) -> Result<PrimaryConfigurationResult, ApiError> {
    let ex = super::excitation::resolve(p, o.lambda, o.force_kn, o.profile_mm, Some("the asymptotic theory takes the roller loads as external forces"))?;
    let o = &PrimaryConfigurationOptions { lambda: ex.lambda, force_kn: None, profile_mm: None, ..o.clone() };
    let pr = prepare(p)?;
    let m = check_mode("options.mode", o.mode, pr.sys.n)?;
    let (lambda, xi) = check_load(o.lambda, o.xi)?;
    let w = finite_opt("options.bigOmega", o.big_omega)?;
    if !(w > 0.0 && w <= SWEEP_OMEGA_RANGE.1) {
        return Err(ApiError::option("options.bigOmega", format!("must lie in (0, 1000] (got {})", num(w))));
    }
    if !(4..=720).contains(&o.samples) {
        return Err(ApiError::option("options.samples", format!("must lie in [4, 720] (got {})", num(o.samples as f64))));
    }
    let data = ModeData::new(&pr, m, o.basis);
    let md = data.modulation(xi, lambda);
    check_force(&md, data.fm, lambda)?;
    let sigma = w - md.omega;
    let psi = pr.modal.shape(m);
    let n = pr.sys.n;
    let reference = config_of(&pr.sys, &vec![0.0; n]);
    let law = crate::loads::ContactLaw::new(p, &pr.sys);
    let mut states = Vec::new();
    for a in md.amplitudes_at(sigma) {
        let mut frames = Vec::with_capacity(o.samples);
        let mut dmax: f64 = 0.0;
        for k in 0..o.samples {
            let tau = 2.0 * std::f64::consts::PI * k as f64 / o.samples as f64;
            let x: Vec<f64> = (0..n).map(|i| a * psi[i] * tau.cos() + 0.5 * a * a * data.fb.x21[i] * (2.0 * tau).cos() + 0.25 * a * a * data.fb.x22[i]).collect();
            let c = config_of(&pr.sys, &x);
            for (q, r) in c.points.iter().zip(&reference.points) {
                dmax = dmax.max((q[0] - r[0]).hypot(q[1] - r[1]));
            }
            frames.push(c);
        }
        let rollers = law.stats(&primary_range(&pr.sys, &psi, &data.fb, a));
        states.push(SteadyState { a, phase: md.phase(a, sigma), force_phase: data.shift, stable: md.det(a, sigma) > 0.0 && md.damping > 0.0, frames, max_displacement: dmax, rollers });
    }
    Ok(PrimaryConfigurationResult { mode: o.mode, big_omega: w, sigma, names: POINT_NAMES.to_vec(), reference, states })
}
