//! `modal(params)`: the linear modes (Table 1), damping ratios, modal forces and ratios.

use super::checks::{prepare, Prepared};
use super::error::ApiError;
use crate::modal::{frequency_ratios, RatioReport};
use crate::model::Params;
use serde::Serialize;

/// Result of [`modal`].
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct ModalResult {
    /// Nondimensional ω_s, ascending (all N_s modes).
    pub omega: Vec<f64>,
    /// Dimensional frequencies ω_s/(2π t_c) [Hz].
    pub freq_hz: Vec<f64>,
    /// Characteristic time t_c [s].
    pub tc: f64,
    /// Characteristic length L_hb [m].
    pub length_scale: f64,
    /// Characteristic force f_c [N].
    pub force_scale: f64,
    /// Mass-normalized shapes: `shapes[s]` is ψ_{s+1} over the DOFs (Float64Array in JS).
    #[cfg_attr(test, ts(type = "Float64Array[]"))]
    pub shapes: Vec<Vec<f64>>,
    /// DOF names in SPEC order.
    pub dofs: Vec<String>,
    /// "symmetric" | "skew-symmetric" | "mixed" per mode.
    pub symmetry: Vec<String>,
    /// Mirror correlation per mode (+1 symmetric, −1 skew).
    pub symmetry_index: Vec<f64>,
    /// Frequency ratios of the lowest eight modes to ω1 and ω2 with 2:1 / 3:1 flags.
    pub ratios: RatioReport,
    /// Modal damping ratios ζ_s = ψ_sᵀ C ψ_s / (2 ω_s) (the modal projection: exact for
    /// proportional damping only; what the multiple-scales solutions take).
    pub damping_ratio: Vec<f64>,
    /// Radiation part of [`Self::damping_ratio`]: ψ_sᵀ C_rad ψ_s / (2 ω_s), C_rad the end
    /// dashpots √(N0 ρA_c) of radiating cable ends (`params.cableEnds`); all 0 with fixed ends.
    pub radiation_damping_ratio: Vec<f64>,
    /// Exact damping ratio per mode from the complex eigenvalue s of the damped linear system
    /// assigned to it (ζ = −Re s/|s|, `crate::modal::damped`); null where no underdamped
    /// eigenvalue was assigned, all null for models above 64 DOFs (not computed).
    pub damping_ratio_exact: Vec<Option<f64>>,
    /// Damped frequency Im s/(2π t_c) [Hz] of that eigenvalue (null as above).
    pub freq_hz_damped: Vec<Option<f64>>,
    /// How cleanly the damped eigenvector matches the mode: |ψᵀMu|²/(uᴴMu) in [0, 1] (1: the
    /// same shape; low: the damping mixes modes and the assignment is loose); 0 where null.
    pub damped_participation: Vec<f64>,
    /// Span sensitivity S_s = d ln ω_s / d ln L of both side spans L1, L2: ≈ 0 for a mode of the
    /// battery, ≈ −1 for a mode of the free cable beyond P1, P8 (`crate::modal::damped`).
    pub span_sensitivity: Vec<f64>,
    /// Per mode: |S_s| ≥ 0.05 (a 10 % longer side span moves ω_s by 0.5 % or more): the mode
    /// depends on where the cable model ends (with fixed ends an artefact of the truncation).
    pub truncation_dependent: Vec<bool>,
    /// `"fixed"` or `"radiating"`: the cable ends of the parameters.
    pub cable_ends: String,
    /// Modal forcing per unit λ: ψ_sᵀ f0 (signed) for the in-phase loads; under the
    /// travelling-wave load (`params.lPer > 0`) the modulus of the complex modal force
    /// ψ_sᵀ f0 − i ψ_sᵀ f0s (`crate::model::load`).
    pub modal_force: Vec<f64>,
    /// Phase ε_s [rad] of the complex modal force (the mode's load is |f| cos(Ωt + ε_s)); 0 for
    /// in-phase loads.
    pub modal_force_phase: Vec<f64>,
    /// max |ΨᵀMΨ − I|.
    pub orthonormality_error: f64,
}

/// `modal(params)`: linear modes of the model.
pub fn modal(p: &Params) -> Result<ModalResult, ApiError> {
    let Prepared { sys, lin, modal: m } = prepare(p)?;
    let n = sys.n;
    let tc = sys.scales.tc;
    let mut shapes = Vec::with_capacity(n);
    let mut damping_ratio = Vec::with_capacity(n);
    let mut modal_force = Vec::with_capacity(n);
    let mut modal_force_phase = Vec::with_capacity(n);
    for s in 0..n {
        let psi = m.shape(s);
        damping_ratio.push((psi.transpose() * &lin.c * &psi)[(0, 0)] / (2.0 * m.omega[s]));
        let mf = crate::model::load::modal_force(&lin, &psi);
        modal_force.push(mf.effective());
        modal_force_phase.push(mf.shift());
        shapes.push(psi.as_slice().to_vec());
    }
    let shape = |s: usize| m.shape(s);
    let radiation_damping_ratio = crate::modal::damped::radiation_ratios(&sys, &m.omega, shape);
    let span_sensitivity = crate::modal::damped::span_sensitivity(&sys, &m.omega, shape);
    let truncation_dependent = span_sensitivity.iter().map(|s| s.abs() >= crate::modal::damped::TRUNCATION_SENSITIVITY).collect();
    let exact = crate::modal::damped::damped_modes(&lin, &m.shapes);
    let (damping_ratio_exact, freq_hz_damped, damped_participation) = match exact {
        Some(d) => (d.zeta, d.omega_damped.iter().map(|w| w.map(|w| w / (2.0 * std::f64::consts::PI * tc))).collect(), d.participation),
        None => (vec![None; n], vec![None; n], vec![0.0; n]),
    };
    Ok(ModalResult {
        radiation_damping_ratio,
        damping_ratio_exact,
        freq_hz_damped,
        damped_participation,
        span_sensitivity,
        truncation_dependent,
        cable_ends: if sys.radiating { "radiating" } else { "fixed" }.to_string(),
        freq_hz: m.omega.iter().map(|w| w / (2.0 * std::f64::consts::PI * tc)).collect(),
        tc,
        length_scale: sys.scales.length,
        force_scale: sys.scales.force,
        shapes,
        dofs: sys.dof_names(),
        symmetry: m.symmetry.iter().map(|s| s.label().to_string()).collect(),
        symmetry_index: m.symmetry_index.clone(),
        ratios: frequency_ratios(&m.omega, 8, 0.05),
        damping_ratio,
        modal_force,
        modal_force_phase,
        orthonormality_error: m.orthonormality_error,
        omega: m.omega,
    })
}
