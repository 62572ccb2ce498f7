//! Physical parameters of the roller battery system, in SI units (SPEC §2, paper §2).
//!
//! Geometry follows SPEC §2: battery frame (e1 along battery and cable, e2 normal to it),
//! origin at the main hinge C. Reference offsets in the battery frame:
//! `B_k − C = (∓dB[k], −hB[k])`, `A_j − B = (∓dA[j], −hA[j])`, `P_i − A = (∓dP[i], −hP[i])`,
//! with the minus sign for the left element of each pair (B1, A1, A3, P1, P3, P5, P7).
//! Every field is validated by [`Params::validate`], which names the offending field.

use serde::{Deserialize, Serialize};
use std::fmt;

/// Viscous damping coefficients `d_l` of paper eq. (6), per DOF group, SI units.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct Damping {
    /// Rotational damping of the balancers A1..A4 [N·m·s/rad], each ≥ 0.
    pub theta_a: [f64; 4],
    /// Rotational damping of the balancers B1, B2 [N·m·s/rad], each ≥ 0.
    pub theta_b: [f64; 2],
    /// Rotational damping of the main balancer about C [N·m·s/rad], ≥ 0.
    pub theta_c: f64,
    /// Damping of every free cable node p2..p_ne [N·s/m], ≥ 0.
    pub cable: f64,
    /// Damping of every beam Galerkin coordinate q_b [N·s/m], ≥ 0.
    pub beam: f64,
}

impl Damping {
    /// No damping at all (undamped free oscillations, energy checks).
    pub fn zero() -> Self {
        Damping { theta_a: [0.0; 4], theta_b: [0.0; 2], theta_c: 0.0, cable: 0.0, beam: 0.0 }
    }
}

/// Parameters of the 30-DOF roller battery model (default: the identified case study, see
/// [`crate::model::case_study`]). All lengths in m, masses in kg, forces in N, angles in rad.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct Params {
    /// Half distance B1–B2 along e1, per B hinge [m], in (0, 20].
    pub d_b: [f64; 2],
    /// Drop of B1, B2 below C along −e2 [m], in [−5, 5].
    pub h_b: [f64; 2],
    /// Half distance between the A hinges of one B balancer, per A hinge [m], in (0, 20].
    pub d_a: [f64; 4],
    /// Drop of A1..A4 below their B hinge [m], in [−5, 5].
    pub h_a: [f64; 4],
    /// Half distance between the two contact points of one A balancer, per contact point [m],
    /// in (0, 20].
    pub d_p: [f64; 8],
    /// Drop of the contact points P1..P8 below their A hinge [m], in [−5, 5].
    pub h_p: [f64; 8],
    /// Inclination φ_R of the battery frame with respect to the horizontal [rad], in [−π/3, π/3].
    pub phi_r: f64,
    /// Equivalent roller masses lumped at P1..P8 [kg], each > 0 (≤ 1e5).
    pub m_p: [f64; 8],
    /// Masses lumped at the hinges A1..A4 [kg], each ≥ 0 (≤ 1e5).
    pub m_a: [f64; 4],
    /// Masses lumped at the hinges B1, B2 [kg], each ≥ 0 (≤ 1e5).
    pub m_b: [f64; 2],
    /// Part of the battery mass acting at C (vertical motion of the beam tip) [kg], ≥ 0.
    pub m_tb: f64,
    /// Cable pretension N0 [N], > 0 (≤ 1e8).
    pub cable_tension: f64,
    /// Cable mass per unit length ρA_c [kg/m], > 0 (≤ 1e3).
    pub cable_mass: f64,
    /// Free cable length L1 from the left support to P1 [m], > 0 (≤ 1e4).
    pub span_left: f64,
    /// Free cable length L2 from P8 to the right support [m], > 0 (≤ 1e4).
    pub span_right: f64,
    /// Flexural stiffness EI_hb of the hoisting beam [N·m²], > 0 (≤ 1e14).
    pub beam_ei: f64,
    /// Mass per unit length ρA_hb of the hoisting beam [kg/m], > 0 (≤ 1e6).
    pub beam_mass: f64,
    /// Length L_hb of the cantilever hoisting beam [m], > 0 (≤ 1e3).
    pub beam_length: f64,
    /// Stiffness K_i of the quasi-rigid contact springs at P1..P8 [N/m], each > 0 (≤ 1e15).
    pub contact_stiffness: [f64; 8],
    /// Per-DOF viscous damping d_l (paper eq. 6).
    pub damping: Damping,
    /// Number of cable finite elements ne, in [9, 400]; every P_i must fall on a node, which
    /// needs at least one element per span (2 side spans + 7 gaps).
    pub ne: usize,
    /// Number of cantilever Galerkin modes N_b, in [1, 10].
    pub nb: usize,
}

/// A parameter rejected by [`Params::validate`]: names the field and the rule it broke.
#[derive(Clone, Debug, PartialEq)]
pub enum ParamError {
    /// The value is NaN or infinite.
    NotFinite { field: String },
    /// The value must be strictly positive.
    NotPositive { field: String, value: f64 },
    /// The value must be ≥ 0.
    Negative { field: String, value: f64 },
    /// The value lies outside its allowed range.
    OutOfRange { field: String, value: f64, min: f64, max: f64 },
    /// The contact points are not ordered P1 < P2 < … < P8 along e1.
    RollerOrder { field: String, detail: String },
    /// The mesh cannot put every contact point on a cable node.
    Mesh { field: String, detail: String },
    /// The mass matrix is not positive definite (e.g. all masses zero on a balancer).
    SingularMass { field: String, detail: String },
    /// Any other rule.
    Invalid { field: String, detail: String },
}

impl ParamError {
    /// The offending field (JSON name, with index where applicable, e.g. `mP[3]`).
    pub fn field(&self) -> &str {
        match self {
            ParamError::NotFinite { field }
            | ParamError::NotPositive { field, .. }
            | ParamError::Negative { field, .. }
            | ParamError::OutOfRange { field, .. }
            | ParamError::RollerOrder { field, .. }
            | ParamError::Mesh { field, .. }
            | ParamError::SingularMass { field, .. }
            | ParamError::Invalid { field, .. } => field,
        }
    }
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ParamError::NotFinite { field } => write!(f, "{field}: must be a finite number"),
            ParamError::NotPositive { field, value } => write!(f, "{field}: must be > 0 (got {value})"),
            ParamError::Negative { field, value } => write!(f, "{field}: must be >= 0 (got {value})"),
            ParamError::OutOfRange { field, value, min, max } => {
                write!(f, "{field}: must lie in [{min}, {max}] (got {value})")
            }
            ParamError::RollerOrder { field, detail }
            | ParamError::Mesh { field, detail }
            | ParamError::SingularMass { field, detail }
            | ParamError::Invalid { field, detail } => write!(f, "{field}: {detail}"),
        }
    }
}

impl std::error::Error for ParamError {}

fn finite(field: &str, v: f64) -> Result<(), ParamError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(ParamError::NotFinite { field: field.to_string() })
    }
}

fn positive(field: &str, v: f64, max: f64) -> Result<(), ParamError> {
    finite(field, v)?;
    if v <= 0.0 {
        return Err(ParamError::NotPositive { field: field.to_string(), value: v });
    }
    if v > max {
        return Err(ParamError::OutOfRange { field: field.to_string(), value: v, min: 0.0, max });
    }
    Ok(())
}

fn nonneg(field: &str, v: f64, max: f64) -> Result<(), ParamError> {
    finite(field, v)?;
    if v < 0.0 {
        return Err(ParamError::Negative { field: field.to_string(), value: v });
    }
    if v > max {
        return Err(ParamError::OutOfRange { field: field.to_string(), value: v, min: 0.0, max });
    }
    Ok(())
}

fn range(field: &str, v: f64, min: f64, max: f64) -> Result<(), ParamError> {
    finite(field, v)?;
    if v < min || v > max {
        return Err(ParamError::OutOfRange { field: field.to_string(), value: v, min, max });
    }
    Ok(())
}

impl Params {
    /// Reference e1 coordinates of P1..P8 relative to C [m].
    pub fn contact_abscissae(&self) -> [f64; 8] {
        let mut x = [0.0; 8];
        for (i, xi) in x.iter_mut().enumerate() {
            let j = i / 2;
            let k = j / 2;
            let sb = if k == 0 { -1.0 } else { 1.0 };
            let sa = if j % 2 == 0 { -1.0 } else { 1.0 };
            let sp = if i % 2 == 0 { -1.0 } else { 1.0 };
            *xi = sb * self.d_b[k] + sa * self.d_a[j] + sp * self.d_p[i];
        }
        x
    }

    /// Check every field; the first broken rule is returned with the field's JSON name.
    pub fn validate(&self) -> Result<(), ParamError> {
        for (name, arr, pos) in [
            ("dB", &self.d_b[..], true),
            ("hB", &self.h_b[..], false),
            ("dA", &self.d_a[..], true),
            ("hA", &self.h_a[..], false),
            ("dP", &self.d_p[..], true),
            ("hP", &self.h_p[..], false),
        ] {
            for (i, &v) in arr.iter().enumerate() {
                let f = format!("{name}[{i}]");
                if pos {
                    positive(&f, v, 20.0)?;
                } else {
                    range(&f, v, -5.0, 5.0)?;
                }
            }
        }
        range("phiR", self.phi_r, -std::f64::consts::FRAC_PI_3, std::f64::consts::FRAC_PI_3)?;
        for (i, &v) in self.m_p.iter().enumerate() {
            positive(&format!("mP[{i}]"), v, 1e5)?;
        }
        for (i, &v) in self.m_a.iter().enumerate() {
            nonneg(&format!("mA[{i}]"), v, 1e5)?;
        }
        for (i, &v) in self.m_b.iter().enumerate() {
            nonneg(&format!("mB[{i}]"), v, 1e5)?;
        }
        nonneg("mTb", self.m_tb, 1e6)?;
        positive("cableTension", self.cable_tension, 1e8)?;
        positive("cableMass", self.cable_mass, 1e3)?;
        positive("spanLeft", self.span_left, 1e4)?;
        positive("spanRight", self.span_right, 1e4)?;
        positive("beamEi", self.beam_ei, 1e14)?;
        positive("beamMass", self.beam_mass, 1e6)?;
        positive("beamLength", self.beam_length, 1e3)?;
        for (i, &v) in self.contact_stiffness.iter().enumerate() {
            positive(&format!("contactStiffness[{i}]"), v, 1e15)?;
        }
        for (i, &v) in self.damping.theta_a.iter().enumerate() {
            nonneg(&format!("damping.thetaA[{i}]"), v, 1e9)?;
        }
        for (i, &v) in self.damping.theta_b.iter().enumerate() {
            nonneg(&format!("damping.thetaB[{i}]"), v, 1e9)?;
        }
        nonneg("damping.thetaC", self.damping.theta_c, 1e9)?;
        nonneg("damping.cable", self.damping.cable, 1e9)?;
        nonneg("damping.beam", self.damping.beam, 1e9)?;
        if self.nb < 1 || self.nb > 10 {
            return Err(ParamError::OutOfRange {
                field: "nb".into(),
                value: self.nb as f64,
                min: 1.0,
                max: 10.0,
            });
        }
        if self.ne < 9 || self.ne > 400 {
            return Err(ParamError::Mesh {
                field: "ne".into(),
                detail: format!(
                    "must lie in [9, 400] so that every contact point P1..P8 is a cable node \
                     (at least one element per side span and per gap) (got {})",
                    self.ne
                ),
            });
        }
        // Roller order along e1 (SPEC §2: needs dB ≥ dA + dP for the symmetric layout).
        let x = self.contact_abscissae();
        for i in 0..7 {
            let gap = x[i + 1] - x[i];
            if !(gap > 1e-6 * self.beam_length) {
                let field = if i == 3 {
                    "dB"
                } else if i % 2 == 1 {
                    "dA"
                } else {
                    "dP"
                };
                return Err(ParamError::RollerOrder {
                    field: field.into(),
                    detail: format!(
                        "contact points must be ordered P1 < … < P8 along e1 with distinct \
                         positions, but P{} is at {:.4} m and P{} at {:.4} m (the symmetric \
                         layout needs dB >= dA + dP and dA >= dP)",
                        i + 1,
                        x[i],
                        i + 2,
                        x[i + 1]
                    ),
                });
            }
        }
        Ok(())
    }
}
