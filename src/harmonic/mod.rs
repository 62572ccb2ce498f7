//! Exact periodic responses by harmonic balance (beyond the paper; SPEC §8).
//!
//! - [`basis`]: Fourier basis, AFT transforms, exact harmonic Jacobians of sampled operators;
//! - [`model`]: the systems solved (nonlinear coordinates + a condensed linear subsystem), the
//!   roller battery's exact equations as one;
//! - [`residual`]: the AFT residual with the exact per-harmonic condensation, its Jacobian and
//!   its Ω and λ derivatives;
//! - [`crate::continuation::arclength`]: pseudo-arclength continuation with step control, caps
//!   and special points;
//! - [`stability`]: Floquet multipliers by the monodromy matrix and by Hill's method.

pub mod basis;
pub mod branch;
pub mod condensation;
pub mod model;
pub mod outputs;
pub mod problem;
pub mod residual;
pub mod stability;
pub mod switching;
pub mod tongue;

/// The continuation engine under the path the branch code names it by (`continuation::ArcPoint`).
pub(crate) use crate::continuation::arclength as continuation;
