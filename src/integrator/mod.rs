//! Time integration of the exact equations of motion (paper eq. 6).

pub mod generalized_alpha;
pub mod poincare;
pub mod sweep;

pub use generalized_alpha::{EventStats, GenAlpha, GenAlphaOptions, IntegrationError, StepStats};
