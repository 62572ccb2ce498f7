//! # roller-battery
//!
//! Nonlinear dynamics of ropeway roller batteries, after *Nonlinear Dynamic Response of Ropeway
//! Roller Batteries via an Asymptotic Approach* (Appl. Sci. 2021, 11, 9486).
//!
//! The numerical core (`model`, `modal`, `operators`, `calibration`, `samples`) is free of
//! wasm-bindgen; [`wasm`] (wasm32 only) is the thin binding layer that converts and forwards.

pub mod api;
pub mod calibration;
pub mod claims;
pub mod harmonic;
pub mod continuation;
pub mod integrator;
pub mod loads;
pub mod modal;
pub mod model;
pub mod operators;
pub mod perturbation;
pub mod samples;
pub mod scalar;
pub mod text;

#[cfg(target_arch = "wasm32")]
pub mod wasm;
