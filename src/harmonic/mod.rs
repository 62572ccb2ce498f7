//! Exact periodic responses by harmonic balance (beyond the paper; SPEC §8).
//!
//! - [`basis`]: Fourier basis, AFT transforms, exact harmonic Jacobians of sampled operators;
//! - [`model`]: the systems solved (nonlinear coordinates + a condensed linear subsystem), the
//!   roller battery's exact equations as one;
//! - [`residual`]: the AFT residual with the exact per-harmonic condensation, its Jacobian and
//!   its Ω and λ derivatives;
//! - [`problem`]: the residual as a curve of the continuation engine
//!   ([`crate::continuation::arclength`]: step control, caps, special points), Newton at fixed
//!   parameters;
//! - [`branch`]: a branch in Ω or λ on that engine, with Floquet stability and LP/BP/PD/NS;
//!   [`switching`]: the switch to the Ω/2 branch at a period doubling; [`tongue`]: the
//!   period-doubling threshold over Ω;
//! - [`options`]: H and the number of AFT samples N (its own option), checked;
//!   [`fft`]: the AFT transforms by the real FFT for large N;
//! - [`battery_unilateral`]: the roller battery with the clipped contacts in the nonlinear rows
//!   (unilateral contact law); [`damped_newton`]: Newton with a line search for stiff contacts;
//! - [`unilateral`]: one-sided (clipped) springs in the AFT samples, the lift-off test
//!   function; [`convergence`]: the (H + ΔH, N) and (H, 2N) check of a solution; [`piecewise_rk`] and [`shooting`]: the event-located time-domain reference;
//! - [`stability`]: Floquet multipliers by the monodromy matrix and by Hill's method.

pub mod basis;
pub mod battery_unilateral;
pub mod branch;
pub mod condensation;
pub mod convergence;
pub mod damped_newton;
pub mod fft;
pub mod model;
pub mod options;
pub mod outputs;
pub mod problem;
pub mod piecewise_rk;
pub mod residual;
pub mod schedule;
pub mod shooting;
pub mod stability;
pub mod stop_events;
pub mod switching;
pub mod tongue;
pub mod unilateral;

