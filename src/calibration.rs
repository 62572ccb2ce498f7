//! Calibration targets of the case study (SPEC §3–4) and the residual report of a parameter set.
//!
//! The fit itself (weighted least squares over plausible bounds, Levenberg–Marquardt) is the
//! rerunnable tool `examples/calibrate.rs`; this module holds what it fits against and what
//! anyone can evaluate: the paper's Table 1 and the scale constraint L_hb/t_c ∈ [280, 320] m/s.

use crate::modal::{modal_analysis, Symmetry};
use crate::model::{Linear, ParamError, Params, System};
use serde::Serialize;

/// Table 1 of the paper: the lowest eight nondimensional circular frequencies.
pub const TABLE1: [f64; 8] = [0.376, 0.581, 0.734, 0.96, 1.02, 1.109, 1.163, 1.757];

/// Band of the velocity scale L_hb/t_c [m/s] implied by "28 km/h ↔ 2.8e−2" (SPEC §3).
pub const VELOCITY_SCALE_BAND: [f64; 2] = [280.0, 320.0];

/// How a parameter set compares with Table 1.
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Table1Report {
    /// Model ω1..ω8.
    pub omega: Vec<f64>,
    /// Relative errors (ω − ω_paper)/ω_paper.
    pub rel_error: Vec<f64>,
    /// Largest |relative error|.
    pub max_rel_error: f64,
    /// σ2 = ω3 − 2ω1 of the model (paper: −0.018).
    pub sigma2: f64,
    /// Mode 1 is skew-symmetric.
    pub mode1_skew: bool,
    /// Mode 2 is the lowest symmetric mode.
    pub mode2_lowest_symmetric: bool,
    /// L_hb / t_c [m/s].
    pub velocity_scale: f64,
}

/// Evaluate a parameter set against Table 1.
pub fn table1_report(p: &Params) -> Result<Table1Report, ParamError> {
    let sys = System::new(p)?;
    let lin = Linear::new(&sys);
    let modal = modal_analysis(&sys, &lin)?;
    let omega: Vec<f64> = modal.omega[..8].to_vec();
    let rel_error: Vec<f64> = omega.iter().zip(TABLE1).map(|(w, t)| (w - t) / t).collect();
    let max_rel_error = rel_error.iter().fold(0.0f64, |a, e| a.max(e.abs()));
    let mode1_skew = modal.symmetry[0] == Symmetry::SkewSymmetric;
    let mode2_lowest_symmetric = modal.symmetry[1] == Symmetry::Symmetric;
    Ok(Table1Report {
        sigma2: omega[2] - 2.0 * omega[0],
        omega,
        rel_error,
        max_rel_error,
        mode1_skew,
        mode2_lowest_symmetric,
        velocity_scale: sys.scales.length / sys.scales.tc,
    })
}

/// One fitted quantity of the symmetric case-study family, with its plausible bounds.
pub struct FitVariable {
    /// Name (for reports).
    pub name: &'static str,
    /// Unit.
    pub unit: &'static str,
    /// Lower bound.
    pub lo: f64,
    /// Upper bound.
    pub hi: f64,
    /// Read the quantity from a parameter set.
    pub get: fn(&Params) -> f64,
    /// Write the quantity into a parameter set (symmetric: all elements alike).
    pub set: fn(&mut Params, f64),
}

/// The variables of the identification (SPEC §3) with plausible bounds for an 8-roller
/// compression battery on a ~2.5 m steel box hoisting beam. Geometry is parameterized so that
/// the roller order P1 < … < P8 holds by construction (dA = dP + eA, dB = dA + dP + eB).
pub fn fit_variables() -> Vec<FitVariable> {
    vec![
        FitVariable { name: "dP", unit: "m", lo: 0.12, hi: 0.35, get: |p| p.d_p[0], set: |p, v| {
            let ea = p.d_a[0] - p.d_p[0];
            let eb = p.d_b[0] - p.d_a[0] - p.d_p[0];
            let r = p.d_p[2] / p.d_p[0];
            p.d_p = [v, v, r * v, r * v, r * v, r * v, v, v];
            p.d_a = [v + ea; 4];
            p.d_b = [2.0 * v + ea + eb; 2];
        } },
        FitVariable { name: "dA-dP", unit: "m", lo: 0.02, hi: 0.5, get: |p| p.d_a[0] - p.d_p[0], set: |p, v| {
            let eb = p.d_b[0] - p.d_a[0] - p.d_p[0];
            p.d_a = [p.d_p[0] + v; 4];
            p.d_b = [p.d_a[0] + p.d_p[0] + eb; 2];
        } },
        FitVariable { name: "dB-dA-dP", unit: "m", lo: 0.02, hi: 0.8, get: |p| p.d_b[0] - p.d_a[0] - p.d_p[0], set: |p, v| {
            p.d_b = [p.d_a[0] + p.d_p[0] + v; 2];
        } },
        FitVariable { name: "hB", unit: "m", lo: -0.5, hi: 0.5, get: |p| p.h_b[0], set: |p, v| p.h_b = [v; 2] },
        FitVariable { name: "hA", unit: "m", lo: -0.5, hi: 0.5, get: |p| p.h_a[0], set: |p, v| p.h_a = [v; 4] },
        // hB + hA + hP is the drop of the contact points below C: for a rigid rocking of the
        // battery the quadratic e2 displacement of P is ½(hB + hA + hP)θ², which the one-mode Γ
        // of stiff contacts amplifies by K (SPEC §3), hence this variable and its narrow range.
        FitVariable { name: "hB+hA+hP", unit: "m", lo: -0.15, hi: 0.15, get: |p| p.h_b[0] + p.h_a[0] + p.h_p[0], set: |p, v| p.h_p = [v - p.h_b[0] - p.h_a[0]; 8] },
        FitVariable { name: "phiR", unit: "rad", lo: 0.0, hi: 0.6, get: |p| p.phi_r, set: |p, v| p.phi_r = v },
        FitVariable { name: "mP", unit: "kg", lo: 8.0, hi: 60.0, get: |p| p.m_p[1], set: |p, v| {
            let r = p.m_p[0] / p.m_p[1];
            p.m_p = [r * v, v, v, v, v, v, v, r * v];
        } },
        FitVariable { name: "mA", unit: "kg", lo: 5.0, hi: 120.0, get: |p| p.m_a[0], set: |p, v| {
            let r = p.m_a[1] / p.m_a[0];
            p.m_a = [v, r * v, r * v, v];
        } },
        FitVariable { name: "mB", unit: "kg", lo: 10.0, hi: 250.0, get: |p| p.m_b[0], set: |p, v| p.m_b = [v; 2] },
        FitVariable { name: "mTb", unit: "kg", lo: 20.0, hi: 1000.0, get: |p| p.m_tb, set: |p, v| p.m_tb = v },
        FitVariable { name: "cableTension", unit: "N", lo: 5e4, hi: 6e5, get: |p| p.cable_tension, set: |p, v| p.cable_tension = v },
        FitVariable { name: "cableMass", unit: "kg/m", lo: 2.0, hi: 12.0, get: |p| p.cable_mass, set: |p, v| p.cable_mass = v },
        FitVariable { name: "span (L1 = L2)", unit: "m", lo: 1.0, hi: 15.0, get: |p| p.span_left, set: |p, v| { p.span_left = v; p.span_right = v } },
        FitVariable { name: "beamEi", unit: "N m^2", lo: 3e7, hi: 5e8, get: |p| p.beam_ei, set: |p, v| p.beam_ei = v },
        FitVariable { name: "beamMass", unit: "kg/m", lo: 80.0, hi: 300.0, get: |p| p.beam_mass, set: |p, v| p.beam_mass = v },
        FitVariable { name: "beamLength", unit: "m", lo: 2.0, hi: 3.2, get: |p| p.beam_length, set: |p, v| p.beam_length = v },
        FitVariable { name: "contactStiffness", unit: "N/m", lo: 1e8, hi: 1e10, get: |p| p.contact_stiffness[0], set: |p, v| p.contact_stiffness = [v; 8] },
    ]
}

/// The symmetric family with per-group values (still symmetric about the battery centre):
/// [`fit_variables`] plus the inner balancers A2, A3 (their dP and mA) and the outer rollers
/// P1, P8 (mP) as separate unknowns, and all drops confined to |h| ≤ `hmax`.
pub fn fit_variables_grouped(hmax: f64) -> Vec<FitVariable> {
    let mut v: Vec<FitVariable> = fit_variables()
        .into_iter()
        .map(|mut f| {
            if f.name == "hB" || f.name == "hA" {
                f.lo = -hmax;
                f.hi = hmax;
            }
            if f.name == "hB+hA+hP" {
                f.lo = -hmax;
                f.hi = hmax;
            }
            f
        })
        .collect();
    v.push(FitVariable { name: "dP(A2,A3)/dP", unit: "-", lo: 0.6, hi: 1.4, get: |p| p.d_p[2] / p.d_p[0], set: |p, r| {
        let d = p.d_p[0];
        for i in 2..6 {
            p.d_p[i] = r * d;
        }
    } });
    v.push(FitVariable { name: "mA(A2,A3)/mA", unit: "-", lo: 0.5, hi: 2.0, get: |p| p.m_a[1] / p.m_a[0], set: |p, r| {
        let m = p.m_a[0];
        p.m_a[1] = r * m;
        p.m_a[2] = r * m;
    } });
    v.push(FitVariable { name: "mP(P1,P8)/mP", unit: "-", lo: 0.5, hi: 2.0, get: |p| p.m_p[0] / p.m_p[1], set: |p, r| {
        let m = p.m_p[1];
        p.m_p[0] = r * m;
        p.m_p[7] = r * m;
    } });
    v
}
