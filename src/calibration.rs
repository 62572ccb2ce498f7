//! Calibration targets of the case study (SPEC §3–4) and the residual report of a parameter set.
//!
//! The fit itself (weighted least squares over plausible bounds, Levenberg–Marquardt) is the
//! rerunnable tool `examples/calibrate.rs`; this module holds what it fits against and what
//! anyone can evaluate: the paper's Table 1, Table 2 with the Fig. 5 signs, the scale
//! constraint L_hb/t_c ∈ [280, 320] m/s, and the joint residual vector [`joint_residuals`].
//!
//! Joint residual (Table 1 and Table 2 together, SPEC §3), for weights `w1 > 0` (Table 1,
//! priority), `w2 ≥ 0` (Table 2) and dead bands `b1`, `b2` (free tolerance):
//! - Table 1, s = 1..8: `w1 · dz_{b1}((ω_s − ω_s^p)/ω_s^p)`, with `dz_b(e) = sign(e) max(|e| − b, 0)`,
//! - σ2 = ω3 − 2ω1 against −0.018: `w1 (σ2 + 0.018)/ω1^p` (the 2:1 analysis depends on it),
//! - L_hb/t_c outside [280, 320] m/s: `w1 · excess/300`,
//! - mode classes: `0.1 (1 + ι1)`, `0.1 (1 − ι2)` (mirror index: mode 1 skew, mode 2 symmetric),
//! - roller pitch: `w1 Σ_i max(0, g_min − g_i)/g_min` over the seven gaps g_i = x_{P_{i+1}} − x_{P_i},
//!   g_min = [`MIN_ROLLER_PITCH`] (rollers of up to 0.3 m diameter must not overlap),
//! - Table 2, m = 1..4: `w2 · dz_{b2}(ℓ(Γ_m, Γ_m^p))` with the signed log distance
//!   `ℓ(Γ, Γ^p) = asinh(Γ/s) − asinh(Γ^p/s)`, `s = 0.05|Γ^p|` — equal to sign(Γ^p) ln(Γ/Γ^p)
//!   when Γ has the sign of Γ^p and |Γ| ≫ s, linear through zero, so a wrong sign is a finite,
//!   large residual (one-mode Γ of stiff contacts can be 1e5 times the paper's and hardening),
//! - the Table 2 split signs (inertia < 0, velocity > 0, |stiffness| ≥ 10 |inertia|) and
//!   c_k3 < 0 (Fig. 5) as hinge terms `w_s w2 asinh(violation/scale)` (scale 1e−3 |Γ^p|, the
//!   split signs with a margin of 1e−4 |Γ^p|).

use crate::modal::{modal_analysis, Modal, Symmetry};
use crate::model::{Linear, ParamError, Params, System};
use crate::operators::Operators;
use crate::perturbation::{full_basis_gamma, one_mode_coefficients, GammaSplit, ModalCoefficients};
use serde::Serialize;

/// Table 2 of the paper, one-mode Γ1..Γ4 with all nonlinearity types.
pub const TABLE2_ALL: [f64; 4] = [-8.58e-3, -6.19e-2, -1.08e-1, -8.46e-1];
/// Table 2, inertia-only column.
pub const TABLE2_INERTIA: [f64; 4] = [-2.12e-4, -1.52e-3, -1.36e-3, -2.29e-2];
/// Table 2, velocity-only column.
pub const TABLE2_VELOCITY: [f64; 4] = [7.00e-5, 5.04e-4, 4.52e-4, 7.55e-3];
/// Table 2, stiffness-only column.
pub const TABLE2_STIFFNESS: [f64; 4] = [-8.44e-3, -6.09e-2, -1.07e-1, -8.31e-1];
/// Smallest distance between neighbouring contact points the fit accepts [m] (roller
/// diameter of the smaller compression rollers, 0.3 m).
pub const MIN_ROLLER_PITCH: f64 = 0.3;

/// The seven distances between neighbouring contact points along e1 [m].
pub fn roller_gaps(sys: &System) -> [f64; 7] {
    let r = sys.reference_positions();
    std::array::from_fn(|i| (r[i + 1][0] - r[i][0]) * sys.scales.length)
}

/// Smallest distance between neighbouring contact points along e1 [m].
pub fn min_roller_pitch(sys: &System) -> f64 {
    roller_gaps(sys).into_iter().fold(f64::INFINITY, f64::min)
}

/// σ2 = ω3 − 2ω1 of the paper (§5.2).
pub const SIGMA2: f64 = -0.018;

/// Table 1 of the paper: the lowest eight nondimensional circular frequencies.
pub const TABLE1: [f64; 8] = [0.376, 0.581, 0.734, 0.96, 1.02, 1.109, 1.163, 1.757];

/// Band of the velocity scale L_hb/t_c [m/s] implied by "28 km/h ↔ 2.8e−2" (SPEC §3).
pub const VELOCITY_SCALE_BAND: [f64; 2] = [280.0, 320.0];

/// How a parameter set compares with Table 1.
#[cfg_attr(test, derive(ts_rs::TS))]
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
    /// Smallest distance between neighbouring contact points [m].
    pub min_roller_pitch: f64,
}

/// The system and its modes, for the reports and residuals of this module.
fn analyse(p: &Params) -> Result<(System, Modal), ParamError> {
    let sys = System::new(p)?;
    let modal = modal_analysis(&sys, &Linear::new(&sys))?;
    Ok((sys, modal))
}

/// Evaluate a parameter set against Table 1.
pub fn table1_report(p: &Params) -> Result<Table1Report, ParamError> {
    let (sys, modal) = analyse(p)?;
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
        min_roller_pitch: min_roller_pitch(&sys),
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

/// The family of the joint fit: [`fit_variables_grouped`] plus three group ratios that act on
/// the nonlinearity more than on the frequencies: the stiffness of the inner contacts P3..P6
/// relative to the outer ones, and the drops of the inner balancers' contact points (hP) and
/// hinges (hA) relative to the outer ones. Still symmetric about the battery centre.
pub fn fit_variables_joint(hmax: f64) -> Vec<FitVariable> {
    let mut v = fit_variables_grouped(hmax);
    v.push(FitVariable { name: "K(P3..P6)/K", unit: "-", lo: 0.2, hi: 5.0, get: |p| p.contact_stiffness[2] / p.contact_stiffness[0], set: |p, r| {
        let k = p.contact_stiffness[0];
        for c in &mut p.contact_stiffness[2..6] {
            *c = r * k;
        }
    } });
    v.push(FitVariable { name: "hP(A2,A3)-hP", unit: "m", lo: -0.15, hi: 0.15, get: |p| p.h_p[2] - p.h_p[0], set: |p, d| {
        let h = p.h_p[0];
        for c in &mut p.h_p[2..6] {
            *c = h + d;
        }
    } });
    v.push(FitVariable { name: "hA(A2,A3)-hA", unit: "m", lo: -0.15, hi: 0.15, get: |p| p.h_a[1] - p.h_a[0], set: |p, d| {
        let h = p.h_a[0];
        p.h_a[1] = h + d;
        p.h_a[2] = h + d;
    } });
    v
}

/// How a parameter set compares with Table 2 (one-mode Γ of eq. 27, modes 1..4) and Fig. 5.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Table2Report {
    /// The coefficients of eq. (24) per mode.
    pub coeffs: Vec<ModalCoefficients>,
    /// Γ and its split per mode.
    pub gamma: Vec<GammaSplit>,
    /// Full-basis Γ per mode (a prediction, not a target).
    pub gamma_full: Vec<f64>,
    /// Γ_m / Γ_m^paper (all types).
    pub ratio: Vec<f64>,
    /// Largest factor between Γ_m and the paper's, max(r, 1/r) over modes (∞ for a wrong sign).
    pub worst_factor: f64,
    /// Per mode: inertia Γ < 0, velocity Γ > 0, stiffness Γ < 0, |stiffness| ≥ 10 |inertia|.
    pub split_signs_ok: Vec<bool>,
    /// Per mode: the Fig. 5 signs c_i2, c_d2, c_k2 < 0 and c_i3, c_d3 > 0, c_k3 < 0.
    pub fig5_signs_ok: Vec<bool>,
}

fn table2_of(sys: &System, modal: &Modal) -> Table2Report {
    let ops = Operators::new(sys);
    let all: Vec<usize> = (0..sys.n).collect();
    let mut r = Table2Report { coeffs: vec![], gamma: vec![], gamma_full: vec![], ratio: vec![], worst_factor: 1.0, split_signs_ok: vec![], fig5_signs_ok: vec![] };
    for k in 0..4 {
        let c = one_mode_coefficients(&ops, &modal.shape(k));
        let g = c.gamma(modal.omega[k]);
        let ratio = g.all / TABLE2_ALL[k];
        r.worst_factor = r.worst_factor.max(if ratio > 0.0 { ratio.max(1.0 / ratio) } else { f64::INFINITY });
        r.split_signs_ok.push(g.inertia < 0.0 && g.velocity > 0.0 && g.stiffness < 0.0 && g.stiffness.abs() >= 10.0 * g.inertia.abs());
        r.fig5_signs_ok.push(c.ci2 < 0.0 && c.cd2 < 0.0 && c.ck2 < 0.0 && c.ci3 > 0.0 && c.cd3 > 0.0 && c.ck3 < 0.0);
        r.gamma_full.push(full_basis_gamma(&ops, &modal.omega, &modal.shapes, k, &all).gamma);
        r.coeffs.push(c);
        r.gamma.push(g);
        r.ratio.push(ratio);
    }
    r
}

/// Evaluate a parameter set against Table 2 and the Fig. 5 signs.
pub fn table2_report(p: &Params) -> Result<Table2Report, ParamError> {
    let (sys, modal) = analyse(p)?;
    Ok(table2_of(&sys, &modal))
}

/// Weights and dead bands of [`joint_residuals`] (see the module documentation).
#[derive(Clone, Copy, Debug)]
pub struct JointWeights {
    /// Weight of Table 1, σ2 and the velocity band (> 0; priority).
    pub table1: f64,
    /// Free relative tolerance on each ω (dead band), ≥ 0.
    pub table1_band: f64,
    /// Weight of Table 2 and the sign hinges (0 = Table 1 only).
    pub table2: f64,
    /// Free tolerance on the log distance of each Γ (ln 2 = within a factor 2), ≥ 0.
    pub table2_band: f64,
    /// Weight of the sign hinges relative to `table2`.
    pub signs: f64,
}

impl Default for JointWeights {
    fn default() -> Self {
        JointWeights { table1: 10.0, table1_band: 0.0, table2: 1.0, table2_band: 0.0, signs: 0.3 }
    }
}

/// Number of entries of [`joint_residuals`].
pub const JOINT_RESIDUALS: usize = 8 + 2 + 2 + 1 + 4 * 4;

/// Signed log distance ℓ(Γ, Γ^p) of the module documentation.
pub fn log_distance(g: f64, target: f64) -> f64 {
    let s = 0.05 * target.abs();
    (g / s).asinh() - (target / s).asinh()
}

fn dead_zone(e: f64, band: f64) -> f64 {
    e.signum() * (e.abs() - band).max(0.0)
}

/// The joint residual vector of the module documentation ([`JOINT_RESIDUALS`] entries; Table 2
/// entries are zero and not computed when `w.table2 == 0`).
pub fn joint_residuals(p: &Params, w: &JointWeights) -> Result<Vec<f64>, ParamError> {
    let (sys, m) = analyse(p)?;
    let mut r = Vec::with_capacity(JOINT_RESIDUALS);
    for s in 0..8 {
        r.push(w.table1 * dead_zone((m.omega[s] - TABLE1[s]) / TABLE1[s], w.table1_band));
    }
    r.push(w.table1 * (m.omega[2] - 2.0 * m.omega[0] - SIGMA2) / TABLE1[0]);
    let vs = sys.scales.length / sys.scales.tc;
    let [lo, hi] = VELOCITY_SCALE_BAND;
    r.push(w.table1 * if vs < lo { (lo - vs) / 300.0 } else if vs > hi { (vs - hi) / 300.0 } else { 0.0 });
    r.push(0.1 * (1.0 + m.symmetry_index[0]));
    r.push(0.1 * (1.0 - m.symmetry_index[1]));
    r.push(w.table1 * roller_gaps(&sys).iter().map(|g| (MIN_ROLLER_PITCH - g).max(0.0) / MIN_ROLLER_PITCH).sum::<f64>());
    if w.table2 == 0.0 {
        r.resize(JOINT_RESIDUALS, 0.0);
        return Ok(r);
    }
    let ops = Operators::new(&sys);
    let hinge = |v: f64, scale: f64| if v > 0.0 { (v / scale).asinh() } else { 0.0 };
    for k in 0..4 {
        let c = one_mode_coefficients(&ops, &m.shape(k));
        let g = c.gamma(m.omega[k]);
        // the paper's inertia share is 2.5 % of Γ: hinges act from 0.1 % of it
        let s = 1e-3 * TABLE2_ALL[k].abs();
        let ws = w.signs * w.table2;
        r.push(w.table2 * dead_zone(log_distance(g.all, TABLE2_ALL[k]), w.table2_band));
        // with a margin of 1e−4 |Γ^p|, so that the fit does not stop on the boundary (a part
        // of −1e−10 is a sign by rounding only)
        let margin = 0.1 * s;
        r.push(ws * (hinge(g.inertia + margin, s) + hinge(margin - g.velocity, s)));
        r.push(ws * hinge(10.0 * g.inertia.abs() - g.stiffness.abs(), s));
        r.push(ws * hinge(c.ck3, TABLE2_ALL[k].abs()));
    }
    Ok(r)
}

/// Fit variables of the load model and the damping (issue 14): L_per relative to the paper's
/// 0.02346 L_hb within ±5 % (its data are given to two digits), and one scale on every
/// damping coefficient relative to the joint fit's (θ 10 N m s/rad, cable 4 N s/m, beam
/// 500 N s/m) within [2.6, 13.9], i.e. modal damping ratios ζ1..ζ4 of 0.2–2 % on the joint fit's
/// modes (steel structures with rubber-lined rollers).
pub fn fit_variables_load() -> Vec<FitVariable> {
    use crate::model::load::paper_l_per;
    vec![
        FitVariable { name: "lPer/paper", unit: "-", lo: 0.95, hi: 1.05, get: |p| if p.l_per > 0.0 { p.l_per / paper_l_per(p.beam_length) } else { 1.0 }, set: |p, v| p.l_per = v * paper_l_per(p.beam_length) },
        FitVariable { name: "dampingScale", unit: "-", lo: 2.6, hi: 13.9, get: |p| p.damping.theta_c / 10.0, set: |p, v| {
            p.damping = crate::model::Damping { theta_a: [10.0 * v; 4], theta_b: [10.0 * v; 2], theta_c: 10.0 * v, cable: 4.0 * v, beam: 500.0 * v };
        } },
    ]
}

/// Number of residuals of [`fig5_residuals`].
pub const FIG5_RESIDUALS: usize = 24;

/// The 24 Fig. 5 signs (modes 1–4: c_i2, c_d2, c_k2 < 0; c_i3, c_d3 > 0; c_k3 < 0) as hinge
/// residuals `w asinh(violation / s)`, s = 1e−3 of the mode's largest |c|: zero where a sign is
/// the paper's, growing like a log with the wrong-signed value.
pub fn fig5_residuals(p: &Params, w: f64) -> Vec<f64> {
    let Ok(t2) = table2_report(p) else { return vec![w * 10.0; FIG5_RESIDUALS] };
    let mut r = Vec::with_capacity(FIG5_RESIDUALS);
    for c in &t2.coeffs {
        let v = [(c.ci2, -1.0), (c.cd2, -1.0), (c.ck2, -1.0), (c.ci3, 1.0), (c.cd3, 1.0), (c.ck3, -1.0)];
        let s = 1e-3 * v.iter().fold(0.0f64, |m, (x, _)| m.max(x.abs())).max(1e-300);
        for (x, sign) in v {
            r.push(w * ((-sign * x).max(0.0) / s).asinh());
        }
    }
    r
}
