//! Roller loads and lift-off (SPEC §9; issue 13): what a ropeway engineer checks from every
//! response the calculator computes.
//!
//! - [`static_loads`]: the static load of each roller from the rope's deflection by the battery
//!   (or given directly), and the allowable roller load (part of [`crate::model::Params`]).
//! - [`contact`]: the contact force `N_i(t) = N_i,static + K_i f_c Δ_i(t)` of each roller over a
//!   response (the model's contact law, exact kinematics), its extremes, the lift-off margin
//!   and the load ratio.
//! - [`failure`]: where along a branch of responses a roller first lifts off or is overloaded.

pub mod contact;
pub mod failure;
pub mod static_loads;

pub use contact::{periodic_abs_peak, periodic_extremes, ContactLaw, DeflectionRange, RollerStats};
pub use failure::{crossings, first, Failure, FailureKind};
pub use static_loads::{Shares, StaticLoads};
