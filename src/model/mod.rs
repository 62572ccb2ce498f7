//! The roller battery model: parameters, exact kinematics and equations of motion, and their
//! linearization (paper §2, SPEC §2–3).

pub mod beam;
pub mod case_study;
pub mod error;
pub mod linear;
pub mod load;
pub mod mesh;
pub mod params;
pub mod system;

pub use linear::Linear;
pub use params::{Damping, ParamError, Params};
pub use system::{dof_names, Scales, System, POINT_NAMES};
