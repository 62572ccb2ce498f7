//! Path following of equilibria (pseudo-arclength continuation with stability and special
//! points) and its use on the 2:1 internal-resonance modulation equations (paper §5.2).

pub mod internal;
pub mod arclength;
pub mod equilibria;

pub use equilibria::{branch_direction, continue_branch, continue_from_branch_point, Branch, ContinuationError, Point, Problem, Settings, SpecialKind, SpecialPoint, Stop};
