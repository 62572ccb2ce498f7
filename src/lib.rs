//! # roller-battery
//!
//! Nonlinear dynamics of ropeway roller batteries, after *Nonlinear Dynamic Response of Ropeway
//! Roller Batteries via an Asymptotic Approach* (Appl. Sci. 2021, 11, 9486).
//!
//! The numerical core (`model`, `modal`, `operators`, `perturbation`, `continuation`,
//! `harmonic`, `integrator`, `loads`, `calibration`, `samples`) is free of wasm-bindgen and never
//! imports [`api`]; [`api`] is the JS contract in plain Rust on top of it, and [`wasm`] (wasm32
//! only) the thin binding layer that converts and forwards (`scripts/check-imports.mjs` checks
//! the layers).

pub mod api;
pub mod calibration;
/// The paper's claims evaluated for a parameter set: [`api::claims::evaluate`] (in the API layer,
/// as the claims are judged on the API's results), also here for the tools and tests.
pub use api::claims::evaluate as claims;
pub mod harmonic;
pub mod heartbeat;
pub mod continuation;
pub mod integrator;
pub mod loads;
pub mod modal;
pub mod model;
pub mod operators;
pub mod perturbation;
pub mod roots;
pub mod samples;
pub mod scalar;
pub mod text;

#[cfg(target_arch = "wasm32")]
pub mod wasm;
