//! Static roller loads of a compression battery (SPEC §9; issue 13).
//!
//! The battery deflects the rope by a total angle β. Each roller i turns the rope by its share
//! δ_i = s_i β (Σ s_i = 1), so the rope pushes on it with the resultant of the two rope forces
//! on either side, `N_i,static = 2 N0 sin(δ_i / 2)` (≈ N0 δ_i), N0 the rope tension
//! (`cableTension`). The shares:
//! - `equal` (default): s_i = 1/8, the design rule of a battery whose rollers lie on a circular
//!   arc at equal deflection per roller;
//! - `pitch`: the rollers lie on a circular arc of radius R = (Σ ℓ_i)/β and each turns the rope
//!   over its tributary length ℓ_i, half the distance to each neighbour along e1 (the end
//!   rollers P1, P8 take the half gap to their neighbour twice): s_i = ℓ_i / Σ ℓ.
//! Or the eight static loads are given directly (`perRoller`, in N), e.g. from a line
//! calculation.
//!
//! Default β = 0.24 rad: 0.03 rad (1.7°) per roller, between the minimum empty-rope deflection
//! of 0.02 rad per roller of Austrian practice (SPEC §9) and the 4.5° (0.079 rad) per roller
//! or sheave that design codes commonly quote as an upper bound; with the case study's
//! N0 = 455 kN it gives 13.65 kN per roller. The default allowable roller load, 25 kN, is an
//! assumed lining / bearing rating (about twice the static load, the usual reserve for the
//! loaded rope): put the manufacturer's value for a real battery.
//!
//! | field | unit | range | default |
//! | --- | --- | --- | --- |
//! | `deflectionAngle` | rad | [1e−4, 1.5] | 0.24 |
//! | `shares` | – | `"equal"` or `"pitch"` | `"equal"` |
//! | `perRoller` | N | null or 8 values in [1, 1e8] | null |
//! | `allowableLoad` | N | [1, 1e9] | 25 000 |

use crate::model::error::ParamError;
use crate::text::num;
use serde::{Deserialize, Serialize};

/// Range of the total deflection angle β [rad].
pub const DEFLECTION_RANGE: (f64, f64) = (1e-4, 1.5);
/// Range of a static roller load given directly [N].
pub const STATIC_LOAD_RANGE: (f64, f64) = (1.0, 1e8);
/// Range of the allowable roller load [N].
pub const ALLOWABLE_RANGE: (f64, f64) = (1.0, 1e9);

/// How the total deflection is shared among the rollers (module doc).
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Shares {
    /// s_i = 1/8.
    #[default]
    Equal,
    /// s_i proportional to the tributary length along e1.
    Pitch,
}

/// Static loads and the allowable load of the rollers (module doc for ranges and defaults).
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct StaticLoads {
    /// Total deflection angle β of the rope over the battery [rad], in [1e−4, 1.5].
    #[serde(default = "default_deflection")]
    pub deflection_angle: f64,
    /// Shares of β per roller (default equal).
    #[serde(default)]
    pub shares: Shares,
    /// Static load of each roller P1..P8 [N], each in [1, 1e8]; when given it replaces β.
    #[serde(default)]
    pub per_roller: Option<[f64; 8]>,
    /// Allowable load of one roller (lining / bearing) [N], in [1, 1e9].
    #[serde(default = "default_allowable")]
    pub allowable_load: f64,
}

fn default_deflection() -> f64 {
    0.24
}
fn default_allowable() -> f64 {
    25_000.0
}

impl Default for StaticLoads {
    fn default() -> Self {
        StaticLoads { deflection_angle: default_deflection(), shares: Shares::Equal, per_roller: None, allowable_load: default_allowable() }
    }
}

fn in_range(field: &str, v: f64, (min, max): (f64, f64), unit: &'static str) -> Result<(), ParamError> {
    if !v.is_finite() {
        return Err(ParamError::NotFinite { field: field.into() });
    }
    if v <= 0.0 {
        return Err(ParamError::NotPositive { field: field.into(), value: v });
    }
    if v < min || v > max {
        return Err(ParamError::OutOfRange { field: field.into(), value: v, min, max, unit, zero: false });
    }
    Ok(())
}

impl StaticLoads {
    /// Checks every field against its range; the field is named as in JSON under `staticLoads`.
    pub fn validate(&self) -> Result<(), ParamError> {
        in_range("staticLoads.deflectionAngle", self.deflection_angle, DEFLECTION_RANGE, "rad")?;
        if let Some(p) = &self.per_roller {
            for (i, &v) in p.iter().enumerate() {
                in_range(&format!("staticLoads.perRoller[{i}]"), v, STATIC_LOAD_RANGE, "N")?;
            }
        }
        in_range("staticLoads.allowableLoad", self.allowable_load, ALLOWABLE_RANGE, "N")?;
        Ok(())
    }

    /// The shares s_i (Σ = 1) for contact abscissae `x` (along e1, ascending).
    pub fn shares_of(&self, x: &[f64; 8]) -> [f64; 8] {
        match self.shares {
            Shares::Equal => [0.125; 8],
            Shares::Pitch => {
                let mut l = [0.0; 8];
                for i in 0..8 {
                    let left = if i == 0 { x[1] - x[0] } else { x[i] - x[i - 1] };
                    let right = if i == 7 { x[7] - x[6] } else { x[i + 1] - x[i] };
                    l[i] = 0.5 * (left + right);
                }
                let s: f64 = l.iter().sum();
                l.map(|v| v / s)
            }
        }
    }

    /// N_i,static [N] for rope tension `n0` [N] and contact abscissae `x` [m]:
    /// `2 N0 sin(s_i β / 2)`, or `perRoller`.
    pub fn per_roller_loads(&self, n0: f64, x: &[f64; 8]) -> [f64; 8] {
        if let Some(p) = self.per_roller {
            return p;
        }
        self.shares_of(x).map(|s| 2.0 * n0 * (0.5 * s * self.deflection_angle).sin())
    }

    /// A one-line description for messages and reports.
    pub fn describe(&self) -> String {
        match self.per_roller {
            Some(_) => "static loads given per roller".into(),
            None => format!("deflection {} rad, {} shares", num(self.deflection_angle), if self.shares == Shares::Equal { "equal" } else { "pitch" }),
        }
    }
}
