//! Path following: one pseudo-arclength engine and the curves that run on it.
//!
//! - [`arclength`]: the engine — a curve `F(y) = 0`, `F: ℝ^{m+1} → ℝ^m`, with its observer
//!   (tests, payload, runaway/stop), step control, tangents, events refined by Illinois, caps
//!   and stop reasons; how a codimension-one curve in two parameters plugs in is in its doc;
//! - [`corrector`]: its scaled variables, tangent, bordered determinant, Newton and chord
//!   correctors;
//! - [`events`]: sign changes of the tests between consecutive points and their Illinois
//!   refinement;
//! - [`bifurcation`]: the bifurcating direction at a simple branch point;
//! - [`equilibria`]: equilibria of `u' = R(u, p)` on the engine (eigenvalue stability, LP, BP,
//!   Hopf, branch switching);
//! - [`internal`]: the 2:1 internal-resonance modulation curves (paper §5.2) on it.
//!
//! The harmonic-balance branches ([`crate::harmonic::branch`]) run on the same engine.

pub mod arclength;
pub mod bifurcation;
pub mod corrector;
pub mod equilibria;
pub mod events;
pub mod internal;
pub mod problem;

pub use equilibria::{branch_direction, continue_branch, continue_from_branch_point, Branch, ContinuationError, Point, Problem, Settings, SpecialKind, SpecialPoint, Stop};
