//! [`ApiError`]: the error of every API call (the field and the rule, in plain words).

use crate::model::ParamError;

/// Error of an API call: the message names the field and the rule.
#[derive(Clone, Debug, PartialEq)]
pub struct ApiError {
    /// Offending field (JSON path).
    pub field: String,
    /// Full message, starting with the field.
    pub message: String,
}

impl From<ParamError> for ApiError {
    fn from(e: ParamError) -> Self {
        ApiError { field: format!("params.{}", e.field()), message: format!("params.{e}") }
    }
}

impl ApiError {
    /// Error for an option field.
    pub fn option(field: &str, rule: impl std::fmt::Display) -> Self {
        ApiError { field: field.to_string(), message: format!("{field}: {rule}") }
    }
}

impl std::fmt::Display for ApiError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}
