//! [`ParamError`]: a parameter rejected by the validation of [`crate::model::Params`] or of its
//! parts ([`crate::loads::StaticLoads`]), in plain words.

use crate::text::num;
use std::fmt;

/// A parameter rejected by [`crate::model::Params::validate`]: names the field and the rule it broke.
#[derive(Clone, Debug, PartialEq)]
pub enum ParamError {
    /// The value is NaN or infinite.
    NotFinite { field: String },
    /// The value must be strictly positive.
    NotPositive { field: String, value: f64 },
    /// The value must be ≥ 0.
    Negative { field: String, value: f64 },
    /// The value lies outside its allowed range `[min, max]` (in `unit`; with `zero`, 0 is
    /// allowed too: "0 or in [min, max]").
    OutOfRange { field: String, value: f64, min: f64, max: f64, unit: &'static str, zero: bool },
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
            ParamError::NotPositive { field, value } => write!(f, "{field}: must be > 0 (got {})", num(*value)),
            ParamError::Negative { field, value } => write!(f, "{field}: must be >= 0 (got {})", num(*value)),
            ParamError::OutOfRange { field, value, min, max, unit, zero } => {
                let unit = if unit.is_empty() { String::new() } else { format!(" {unit}") };
                let zero = if *zero { "0 or " } else { "" };
                write!(f, "{field}: must be {zero}in [{}, {}]{unit} (got {})", num(*min), num(*max), crate::text::num_beside(*value, &[*min, *max]))
            }
            ParamError::RollerOrder { field, detail }
            | ParamError::Mesh { field, detail }
            | ParamError::SingularMass { field, detail }
            | ParamError::Invalid { field, detail } => write!(f, "{field}: {detail}"),
        }
    }
}

impl std::error::Error for ParamError {}
