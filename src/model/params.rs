//! Physical parameters of the roller battery system, in SI units (SPEC §2, paper §2).
//!
//! Geometry follows SPEC §2: battery frame (e1 along battery and cable, e2 normal to it),
//! origin at the main hinge C. Reference offsets in the battery frame:
//! `B_k − C = (∓dB[k], −hB[k])`, `A_j − B = (∓dA[j], −hA[j])`, `P_i − A = (∓dP[i], −hP[i])`,
//! with the minus sign for the left element of each pair (B1, A1, A3, P1, P3, P5, P7).
//! Every field is validated by [`Params::validate`], which names the offending field.
//!
//! # Allowed ranges
//!
//! Every magnitude has a documented range (constants in [`ranges`]), not only a sign: a value
//! far below a physical battery's (a roller of 1e−300 kg, a beam of 5e−324 m) makes the
//! nondimensional matrices singular in floating point, and a failed factorization would then
//! be reported under another field's name. Within the ranges, what is left is a combination of
//! fields whose stiffness-to-mass ratios differ by too many orders of magnitude; that is checked
//! on the assembled matrices (`crate::modal::eigen::check_conditioning`) and reported with the
//! fields of the two extreme DOFs.
//!
//! | field | unit | range | why |
//! | --- | --- | --- | --- |
//! | `dB`, `dA`, `dP` (half distances) | m | [0.001, 20] | 1 mm to a 40 m battery; contact points at least 1 mm apart ([`MIN_GAP`]), in order P1 < … < P8 |
//! | `hB`, `hA`, `hP` (drops) | m | [−5, 5] | 0 allowed (hinge and contact at the same height) |
//! | `phiR` | rad | [−π/3, π/3] | inclination of a ropeway battery |
//! | `mP` | kg | [0.1, 1e5] | a roller (150 mm rollers weigh several kg); every balancer needs a moving mass |
//! | `mA`, `mB` | kg | 0 or [0.001, 1e5] | 0: a massless hinge |
//! | `mTb` | kg | 0 or [0.001, 1e6] | battery mass acting at C |
//! | `cableTension` | N | [10, 1e8] | a rope under tension |
//! | `cableMass` | kg/m | [0.001, 1000] | a rope |
//! | `spanLeft`, `spanRight` | m | [0.01, 1e4] | free cable beyond P1, P8 |
//! | `beamEi` | N m² | [100, 1e14] | a hoisting beam (the case study: 6.5e7) |
//! | `beamMass` | kg/m | [0.01, 1e6] | |
//! | `beamLength` | m | [0.1, 1000] | the length scale of the model |
//! | `contactStiffness` | N/m | [1, 1e15] | rubber-lined (1e6) to quasi-rigid (1e10) contacts |
//! | `damping.thetaA`, `thetaB`, `thetaC` | N m s/rad | 0 or [1e−9, 1e9] | 0: undamped |
//! | `damping.cable`, `damping.beam` | N s/m | 0 or [1e−9, 1e9] | 0: undamped |
//! | `ne` | – | [9, 400] | one element per side span and per gap at least |
//! | `nb` | – | [1, 10] | cantilever modes |
//! | `staticLoads.*` | rad, N | see [`crate::loads::static_loads`] | static roller loads, allowable load |
//! | `lPer` | m | 0 or [0.001, 100] | interwire distance L_per of the travelling-wave roller load ([`crate::model::load`]); 0: the paper's equal, in-phase loads |
//! | `contact` | – | `"bilateral"` or `"unilateral"` | contact law of the rollers ([`ContactLaw`]); default `"bilateral"` (the paper's springs) |
//! | `stops.enabled` | – | bool | balancer end stops on (default false for now, see [`Stops`]; they act only beyond `stops.angle`) |
//! | `stops.angle` | rad | [0.001, 1.5] | travel of each hinge A1..A4, B1, B2, C before its buffer touches (default 5° = 0.0873) |
//! | `stops.stiffness` | N m/rad | [1, 1e12] | buffer stiffness per hinge (default 5e6 for A, 5e7 for B, 5e8 for C) |
//! | `stops.damping` | N m s/rad | 0 or [1e−9, 1e9] | buffer damping per hinge, acting only while engaged (default 0) |
//! | `cableEnds` | – | `"fixed"` or `"radiating"` | the line beyond the battery ([`CableEnds`]); default `"fixed"` (the paper's supports) |

pub use super::error::ParamError;
use serde::{Deserialize, Serialize};
use crate::text::num;

/// Viscous damping coefficients `d_l` of paper eq. (6), per DOF group, SI units.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct Damping {
    /// Rotational damping of the balancers A1..A4 [N·m·s/rad], each 0 or in [1e−9, 1e9].
    pub theta_a: [f64; 4],
    /// Rotational damping of the balancers B1, B2 [N·m·s/rad], each 0 or in [1e−9, 1e9].
    pub theta_b: [f64; 2],
    /// Rotational damping of the main balancer about C [N·m·s/rad], 0 or in [1e−9, 1e9].
    pub theta_c: f64,
    /// Damping of every free cable node p2..p_ne [N·s/m], 0 or in [1e−9, 1e9].
    pub cable: f64,
    /// Damping of every beam Galerkin coordinate q_b [N·s/m], 0 or in [1e−9, 1e9].
    pub beam: f64,
}

impl Damping {
    /// No damping at all (undamped free oscillations, energy checks).
    pub fn zero() -> Self {
        Damping { theta_a: [0.0; 4], theta_b: [0.0; 2], theta_c: 0.0, cable: 0.0, beam: 0.0 }
    }
}

/// Contact law of the rollers on the rope (SPEC §10, issue 23).
///
/// - `bilateral` (the paper's eqs. 1–2): the contact spring of roller i pushes and pulls,
///   `N_i = N_i,static + K_i f_c Δ_i` may become negative (then the state is outside a real
///   battery's, see [`crate::loads::contact`]).
/// - `unilateral`: the lining can only push, `N_i = max(0, N_i,static + K_i f_c Δ_i)`: in the
///   nondimensional equations the spring force `K_i Δ_i` becomes `max(K_i Δ_i, −n_i)` with the
///   static preload `n_i = N_i,static / f_c` of `staticLoads`. Below lift-off both laws give
///   bit-identical equations.
///
/// The default stays `bilateral` for now: the time integrator handles both laws, the harmonic
/// balance only the angle rows of the unilateral one (its condensed cable block is linear).
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum ContactLaw {
    /// Linear springs that push and pull (paper eqs. 1–2).
    #[default]
    Bilateral,
    /// Springs that only push: `N_i = max(0, N_i,static + K_i f_c Δ_i)`.
    Unilateral,
}

/// What the cable model ends in, at L1 before P1 and L2 after P8 (SPEC §11, issue 25).
///
/// - `fixed` (the paper's §2.1): the end nodes are fixed supports, `p_1 = p_{ne+1} = 0`; the
///   modes above the eighth then depend on the truncation L1, L2.
/// - `radiating`: beyond each end node a semi-infinite taut string (tension N0, mass ρA_c)
///   continues the line. Its exact impedance (d'Alembert: an outgoing wave `w = f(t ∓ x/c_w)`,
///   `c_w = √(N0/ρA_c)`, so the string's force on the end node `N0 ∂w/∂x = ∓(N0/c_w) ẇ`) is a
///   dashpot to ground `c = √(N0 ρA_c)` [N s/m] at the end node, nondimensionalized as the
///   translational damping `c L_hb² / (t_c f_c L_hb)`. The two end nodes become DOFs (N_s grows
///   by 2: `p_1 … p_{ne+1}`), with no static stiffness of their own (the semi-infinite string
///   has none). Waves reaching the ends leave and do not come back: the dashpot adds radiation
///   damping to every mode that moves the end nodes. The dashpot is exact for the continuous
///   string; on the discretized side span it absorbs up to the mesh's cut-off (measured in
///   `tests/radiating_ends.rs`).
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum CableEnds {
    /// Fixed supports at the end nodes (the paper's).
    #[default]
    Fixed,
    /// A semi-infinite string beyond each end node: the dashpot `√(N0 ρA_c)` there.
    Radiating,
}

impl CableEnds {
    /// The impedance `c = √(N0 ρA_c)` [N s/m] of a semi-infinite taut string.
    pub fn string_impedance(tension: f64, mass_per_length: f64) -> f64 {
        (tension * mass_per_length).sqrt()
    }
}

/// Balancer end stops (rubber buffers, issue 26): a one-sided spring, with an optional damper
/// active only while engaged, on each balancer angle θ_k (k = A1..A4, B1, B2, C, the DOF order
/// of SPEC §2) beyond ±`angle[k]`:
/// `M_k = k_s (θ_k − θ_s) + c_s θ̇_k` for θ_k > θ_s, `k_s (θ_k + θ_s) + c_s θ̇_k` for
/// θ_k < −θ_s (restoring moment, clipped so that the buffer never pulls), 0 in between. So
/// inside the stops nothing changes (bit-identical to a model without them).
///
/// Defaults (stated assumptions, no data of a real battery): a travel of 5° (0.0873 rad) about
/// the static position; stiffnesses 5e6 N m/rad at the A hinges, 5e7 at B, 5e8
/// at C, which with the case study's inertia about each hinge (about 20, 300 and 5000 kg m²)
/// put the stop frequencies √(k_s/J) near 70–80 Hz, well above the battery's eight modes
/// (≤ 28 Hz) and next to the roller-on-lining modes; no damping (the integrator's numerical
/// dissipation damps the buffer's own oscillation, ρ∞ < 1). While engaged the buffer is a
/// Kelvin–Voigt element (its damper may briefly pull as the balancer leaves the stop).
///
/// `enabled` defaults to false for now: with the default bilateral contact (the paper's model)
/// the balancers of the paper's sweep at λ = 8.27e−3 already reach 0.075 rad at Ω = 0.36
/// (`cargo run --release --example contact_probe -- 0.36 8.27e-3 300 0 0`), so stops with a
/// few degrees of travel would change the paper's results. Turn them on with the unilateral
/// law, where a released balancer is otherwise free (SPEC §11); the lead decides the page's
/// default together with the contact default.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct Stops {
    /// Stops on (default false, see above); false: the balancers rotate freely beyond any
    /// angle.
    #[serde(default)]
    pub enabled: bool,
    /// Travel θ_s of the hinges A1..A4, B1, B2, C before the buffer touches [rad], each in
    /// [0.001, 1.5].
    #[serde(default = "default_stop_angle")]
    pub angle: [f64; 7],
    /// Buffer stiffness k_s per hinge [N·m/rad], each in [1, 1e12].
    #[serde(default = "default_stop_stiffness")]
    pub stiffness: [f64; 7],
    /// Buffer damping c_s per hinge, active only while engaged [N·m·s/rad], each 0 or in
    /// [1e−9, 1e9] (default 0).
    #[serde(default)]
    pub damping: [f64; 7],
}

/// Default travel of every hinge before its stop: 5° [rad].
pub const DEFAULT_STOP_ANGLE: f64 = 5.0 * std::f64::consts::PI / 180.0;
fn default_stop_angle() -> [f64; 7] {
    [DEFAULT_STOP_ANGLE; 7]
}
fn default_stop_stiffness() -> [f64; 7] {
    [5e6, 5e6, 5e6, 5e6, 5e7, 5e7, 5e8]
}

impl Default for Stops {
    fn default() -> Self {
        Stops { enabled: false, angle: default_stop_angle(), stiffness: default_stop_stiffness(), damping: [0.0; 7] }
    }
}

impl Stops {
    /// No stops (the balancers rotate freely): the default.
    pub fn off() -> Self {
        Stops::default()
    }

    /// The default stops, switched on.
    pub fn on() -> Self {
        Stops { enabled: true, ..Stops::default() }
    }

    fn validate(&self) -> Result<(), ParamError> {
        for k in 0..7 {
            range(&format!("stops.angle[{k}]"), self.angle[k], ranges::STOP_ANGLE)?;
            positive(&format!("stops.stiffness[{k}]"), self.stiffness[k], ranges::STOP_STIFFNESS)?;
            zero_or(&format!("stops.damping[{k}]"), self.damping[k], ranges::ROTATIONAL_DAMPING)?;
        }
        Ok(())
    }
}

/// Parameters of the 30-DOF roller battery model (default: the identified case study, see
/// [`crate::model::case_study`]). All lengths in m, masses in kg, forces in N, angles in rad.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct Params {
    /// Half distance B1–B2 along e1, per B hinge [m], in [0.001, 20].
    pub d_b: [f64; 2],
    /// Drop of B1, B2 below C along −e2 [m], in [−5, 5].
    pub h_b: [f64; 2],
    /// Half distance between the A hinges of one B balancer, per A hinge [m], in [0.001, 20].
    pub d_a: [f64; 4],
    /// Drop of A1..A4 below their B hinge [m], in [−5, 5].
    pub h_a: [f64; 4],
    /// Half distance between the two contact points of one A balancer, per contact point [m],
    /// in [0.001, 20].
    pub d_p: [f64; 8],
    /// Drop of the contact points P1..P8 below their A hinge [m], in [−5, 5].
    pub h_p: [f64; 8],
    /// Inclination φ_R of the battery frame with respect to the horizontal [rad], in [−π/3, π/3].
    pub phi_r: f64,
    /// Equivalent roller masses lumped at P1..P8 [kg], each in [0.1, 1e5].
    pub m_p: [f64; 8],
    /// Masses lumped at the hinges A1..A4 [kg], each 0 or in [0.001, 1e5].
    pub m_a: [f64; 4],
    /// Masses lumped at the hinges B1, B2 [kg], each 0 or in [0.001, 1e5].
    pub m_b: [f64; 2],
    /// Part of the battery mass acting at C (vertical motion of the beam tip) [kg], 0 or in [0.001, 1e6].
    pub m_tb: f64,
    /// Cable pretension N0 [N], in [10, 1e8].
    pub cable_tension: f64,
    /// Cable mass per unit length ρA_c [kg/m], in [0.001, 1000].
    pub cable_mass: f64,
    /// Free cable length L1 from the left support to P1 [m], in [0.01, 1e4].
    pub span_left: f64,
    /// Free cable length L2 from P8 to the right support [m], in [0.01, 1e4].
    pub span_right: f64,
    /// Flexural stiffness EI_hb of the hoisting beam [N·m²], in [100, 1e14].
    pub beam_ei: f64,
    /// Mass per unit length ρA_hb of the hoisting beam [kg/m], in [0.01, 1e6].
    pub beam_mass: f64,
    /// Length L_hb of the cantilever hoisting beam [m], in [0.1, 1000].
    pub beam_length: f64,
    /// Stiffness K_i of the quasi-rigid contact springs at P1..P8 [N/m], each in [1, 1e15].
    pub contact_stiffness: [f64; 8],
    /// Per-DOF viscous damping d_l (paper eq. 6).
    pub damping: Damping,
    /// Number of cable finite elements ne, in [9, 400]; every P_i must fall on a node, which
    /// needs at least one element per span (2 side spans + 7 gaps).
    pub ne: usize,
    /// Number of cantilever Galerkin modes N_b, in [1, 10].
    pub nb: usize,
    /// Static roller loads and the allowable roller load (not in the paper: SPEC §9, issue 13;
    /// ranges and defaults in [`crate::loads::static_loads`]). They do not enter the equations
    /// of motion (the contact springs are linear about the static state), only the contact
    /// forces N_i = N_i,static + K_i f_c Δ_i.
    #[serde(default)]
    pub static_loads: crate::loads::StaticLoads,
    /// Load model: the interwire distance L_per of the rope's outer layer [m], 0 or in
    /// [0.001, 100]. With L_per > 0 roller i, at the arc position s_i (its e1 abscissa), sees the
    /// strands with the phase φ_i = 2π s_i / L_per: `F cos(Ωt − φ_i) e2` (the travelling-wave
    /// load of [`crate::model::load`]); 0 (the default when absent) is the paper's eq. (7) load,
    /// `F cos Ωt e2` at every roller in phase (L_per → ∞). The paper's data give
    /// L_per = 2π·0.028/7.5 L_hb = 0.02346 L_hb ([`crate::model::load::paper_l_per`]).
    #[serde(default)]
    pub l_per: f64,
    /// Contact law of the rollers, `"bilateral"` (default, the paper's) or `"unilateral"`
    /// ([`ContactLaw`]; SPEC §10, issue 23).
    #[serde(default)]
    pub contact: ContactLaw,
    /// Balancer end stops ([`Stops`]; issue 26); absent: the defaults (5° travel).
    #[serde(default)]
    pub stops: Stops,
    /// The line beyond the battery, `"fixed"` (default, the paper's supports) or `"radiating"`
    /// (a semi-infinite string beyond each end node, [`CableEnds`]; SPEC §11, issue 25).
    #[serde(default)]
    pub cable_ends: CableEnds,
}

fn finite(field: &str, v: f64) -> Result<(), ParamError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(ParamError::NotFinite { field: field.to_string() })
    }
}

/// A strictly positive magnitude in `[min, max]` (`min > 0`): "must be > 0" for v ≤ 0.
fn positive(field: &str, v: f64, (min, max, unit): Range) -> Result<(), ParamError> {
    finite(field, v)?;
    if v <= 0.0 {
        return Err(ParamError::NotPositive { field: field.to_string(), value: v });
    }
    if v < min || v > max {
        return Err(ParamError::OutOfRange { field: field.to_string(), value: v, min, max, unit, zero: false });
    }
    Ok(())
}

/// 0 (absent: a massless hinge, no damping) or a magnitude in `[min, max]`.
fn zero_or(field: &str, v: f64, (min, max, unit): Range) -> Result<(), ParamError> {
    finite(field, v)?;
    if v < 0.0 {
        return Err(ParamError::Negative { field: field.to_string(), value: v });
    }
    if v != 0.0 && (v < min || v > max) {
        return Err(ParamError::OutOfRange { field: field.to_string(), value: v, min, max, unit, zero: true });
    }
    Ok(())
}

fn range(field: &str, v: f64, (min, max, unit): Range) -> Result<(), ParamError> {
    finite(field, v)?;
    if v < min || v > max {
        return Err(ParamError::OutOfRange { field: field.to_string(), value: v, min, max, unit, zero: false });
    }
    Ok(())
}

/// Smallest distance between neighbouring contact points along e1 [m] (1 mm): below, the
/// cable element between them is stiffer than the model's scales allow.
pub const MIN_GAP: f64 = 1e-3;

/// `(min, max, unit)` of a field.
pub type Range = (f64, f64, &'static str);

/// The allowed ranges of [`Params`] (see the module documentation for why).
pub mod ranges {
    use super::Range;
    /// dB, dA, dP: half distances [m].
    pub const HALF_DISTANCE: Range = (1e-3, 20.0, "m");
    /// hB, hA, hP: drops [m].
    pub const DROP: Range = (-5.0, 5.0, "m");
    /// phiR [rad].
    pub const PHI_R: Range = (-std::f64::consts::FRAC_PI_3, std::f64::consts::FRAC_PI_3, "rad");
    /// mP [kg].
    pub const ROLLER_MASS: Range = (0.1, 1e5, "kg");
    /// mA, mB (or 0) [kg].
    pub const HINGE_MASS: Range = (1e-3, 1e5, "kg");
    /// mTb (or 0) [kg].
    pub const TIP_MASS: Range = (1e-3, 1e6, "kg");
    /// cableTension [N].
    pub const TENSION: Range = (10.0, 1e8, "N");
    /// cableMass [kg/m].
    pub const CABLE_MASS: Range = (1e-3, 1e3, "kg/m");
    /// spanLeft, spanRight [m].
    pub const SPAN: Range = (1e-2, 1e4, "m");
    /// beamEi [N m²].
    pub const BEAM_EI: Range = (1e2, 1e14, "N m²");
    /// beamMass [kg/m].
    pub const BEAM_MASS: Range = (1e-2, 1e6, "kg/m");
    /// beamLength [m].
    pub const BEAM_LENGTH: Range = (0.1, 1e3, "m");
    /// contactStiffness [N/m].
    pub const CONTACT_STIFFNESS: Range = (1.0, 1e15, "N/m");
    /// damping.thetaA, thetaB, thetaC (or 0) [N m s/rad].
    pub const ROTATIONAL_DAMPING: Range = (1e-9, 1e9, "N m s/rad");
    /// damping.cable, damping.beam (or 0) [N s/m].
    pub const DAMPING: Range = (1e-9, 1e9, "N s/m");
    /// lPer (or 0: in-phase loads) [m]: from 1 mm (a wire) to 100 m.
    pub const L_PER: Range = (1e-3, 100.0, "m");
    /// stops.angle [rad]: from 0.06° to 86°.
    pub const STOP_ANGLE: Range = (1e-3, 1.5, "rad");
    /// stops.stiffness [N m/rad].
    pub const STOP_STIFFNESS: Range = (1.0, 1e12, "N m/rad");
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

    /// Check every field against its range (module documentation); the first broken rule is
    /// returned with the field's JSON name.
    pub fn validate(&self) -> Result<(), ParamError> {
        self.validate_model()?;
        self.stops.validate()?;
        self.static_loads.validate()
    }

    fn validate_model(&self) -> Result<(), ParamError> {
        use ranges::*;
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
                    positive(&f, v, HALF_DISTANCE)?;
                } else {
                    range(&f, v, DROP)?;
                }
            }
        }
        range("phiR", self.phi_r, PHI_R)?;
        for (i, &v) in self.m_p.iter().enumerate() {
            positive(&format!("mP[{i}]"), v, ROLLER_MASS)?;
        }
        for (i, &v) in self.m_a.iter().enumerate() {
            zero_or(&format!("mA[{i}]"), v, HINGE_MASS)?;
        }
        for (i, &v) in self.m_b.iter().enumerate() {
            zero_or(&format!("mB[{i}]"), v, HINGE_MASS)?;
        }
        zero_or("mTb", self.m_tb, TIP_MASS)?;
        positive("cableTension", self.cable_tension, TENSION)?;
        positive("cableMass", self.cable_mass, CABLE_MASS)?;
        positive("spanLeft", self.span_left, SPAN)?;
        positive("spanRight", self.span_right, SPAN)?;
        positive("beamEi", self.beam_ei, BEAM_EI)?;
        positive("beamMass", self.beam_mass, BEAM_MASS)?;
        positive("beamLength", self.beam_length, BEAM_LENGTH)?;
        for (i, &v) in self.contact_stiffness.iter().enumerate() {
            positive(&format!("contactStiffness[{i}]"), v, CONTACT_STIFFNESS)?;
        }
        for (i, &v) in self.damping.theta_a.iter().enumerate() {
            zero_or(&format!("damping.thetaA[{i}]"), v, ROTATIONAL_DAMPING)?;
        }
        for (i, &v) in self.damping.theta_b.iter().enumerate() {
            zero_or(&format!("damping.thetaB[{i}]"), v, ROTATIONAL_DAMPING)?;
        }
        zero_or("damping.thetaC", self.damping.theta_c, ROTATIONAL_DAMPING)?;
        zero_or("damping.cable", self.damping.cable, DAMPING)?;
        zero_or("damping.beam", self.damping.beam, DAMPING)?;
        zero_or("lPer", self.l_per, L_PER)?;
        if self.nb < 1 || self.nb > 10 {
            return Err(ParamError::OutOfRange { field: "nb".into(), value: self.nb as f64, min: 1.0, max: 10.0, unit: "", zero: false });
        }
        if self.ne < 9 || self.ne > 400 {
            return Err(ParamError::Mesh {
                field: "ne".into(),
                detail: format!(
                    "must lie in [9, 400] so that every contact point P1..P8 is a cable node \
                     (at least one element per side span and per gap) (got {})",
                    num(self.ne as f64)
                ),
            });
        }
        // Roller order along e1 (SPEC §2: needs dB ≥ dA + dP for the symmetric layout).
        let x = self.contact_abscissae();
        for i in 0..7 {
            let gap = x[i + 1] - x[i];
            if !(gap >= MIN_GAP) {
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
                        "contact points must be ordered P1 < … < P8 along e1 at least 1 mm \
                         apart, but P{} is at {} m and P{} at {} m (the symmetric \
                         layout needs dB >= dA + dP and dA >= dP)",
                        i + 1,
                        num(x[i]),
                        i + 2,
                        num(x[i + 1])
                    ),
                });
            }
        }
        Ok(())
    }
}
