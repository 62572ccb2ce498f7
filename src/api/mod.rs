//! The JS API contract (SPEC §5) as plain Rust: serde structs in camelCase and functions that
//! return `Result<_, ApiError>`. The wasm binding module only converts and forwards.
//!
//! One file per JS call (its options, its result and the function); this file only declares
//! and re-exports, so `crate::api::…` names every call and type. Where a change belongs:
//!
//! - a call's options, result or rules: its file — `modal.rs`, `nonlinearity.rs`,
//!   `backbone.rs`, `primary.rs` (primaryResonance), `fold_loci.rs`, `sweep.rs` (timeSweep),
//!   `configuration.rs` (configuration, primaryConfigurations), `internal.rs`
//!   (internalResonance), `periodic.rs` (periodicResponse), `tongue.rs` (instabilityTongue), `loads.rs`
//!   (rollerLoads and the roller loads of every result), `load.rs` (modalForces), `claims/`
//!   (paperClaims; `claims/evaluate.rs` the claims themselves), `cases.rs` (caseStudies),
//!   `damping_fit.rs` (fitDamping);
//! - a rule shared by several calls (mode numbers, λ, ξ, σ windows, finite numbers, states,
//!   shared defaults, [`Basis`]): `checks.rs`; the error type: `error.rs`;
//! - reading JS values (unknown keys, types): `input.rs`; the NaN guard of results:
//!   `finite.rs`; the TypeScript declarations: `typescript.rs` (it writes
//!   `generated/typescript.d.ts`, never edited by hand).
//!
//! The files import from `checks.rs`/`error.rs` and from each other only downwards (no
//! circles); the numerical core never imports this module (`scripts/check-imports.mjs`).

mod checks;
mod error;

mod backbone;
pub mod cases;
pub mod claims;
mod configuration;
pub mod damping_fit;
mod fold_loci;
pub mod finite;
pub mod input;
mod internal;
pub mod load;
pub mod loads;
mod modal;
mod nonlinearity;
mod periodic;
mod tongue;
mod primary;
mod sweep;
pub mod excitation;
pub mod typescript;

pub use backbone::{backbone, BackboneOptions, BackboneResult, NonlinearShape};
pub use checks::{Basis, LAMBDA_RANGE, XI_RANGE};
pub use claims::{paper_claims, PaperClaimsOptions, PaperClaimsResult};
pub use configuration::{configuration, primary_configurations, Configuration, ConfigurationOptions, ConfigurationResult, PrimaryConfigurationOptions, PrimaryConfigurationResult, SteadyState};
pub use damping_fit::{fit_damping, FitDampingOptions, FitDampingResult};
pub use error::ApiError;
pub use fold_loci::{fold_loci, FoldLociOptions, FoldLocus, FoldLociResult};
pub use internal::{internal_resonance, internal_resonance_presets, ExcitedMode, InternalBranch, InternalOptions, InternalPreset, InternalResult, InternalSpecialPoint};
pub use load::{modal_forces, ModalForcesOptions, ModalForcesResult, ModeForce};
pub use loads::{roller_loads, RollerLoadOptions, RollerLoadResult, RollerSeries, RollerSummary};
pub use modal::{modal, ModalResult};
pub use nonlinearity::{nonlinearity, ModeNonlinearity, NonlinearityOptions, NonlinearityResult};
pub use tongue::{instability_tongue, TongueOptions, TongueProgress, TongueResult, TongueTip};
pub use periodic::{periodic_response, BILATERAL_HARMONICS, Comparison, Continuation, Convergence, PeriodicBranch, PeriodicOptions, PeriodicParent, PeriodicProgress, PeriodicResult, PeriodicSpecialPoint, PeriodicState};
pub use primary::{primary_resonance, FoldPoint, FrcBranch, PointOutputs, PrimaryOptions, PrimaryResult};
pub use sweep::{time_sweep, SweepLoad, TimeSweepOptions, SWEEP_OMEGA_RANGE};

// The shared checks under their former paths `super::…` (periodic.rs imports them so).
use checks::{check_mode, finite_opt, one, one_f, prepare};
