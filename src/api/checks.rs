//! The argument checks and the shared starting point of the API calls: [`prepare`] (system,
//! linearization, modes), the option rules every feature shares (mode numbers, λ, ξ, σ windows,
//! finite numbers, states), the serde defaults of shared options, [`Basis`] and [`ModeData`]
//! (what the modulation equations of one mode need). Error messages name the option and the
//! rule ([`ApiError::option`]).

use super::error::ApiError;
use crate::modal::modal_analysis;
use crate::model::{Linear, Params, System};
use crate::operators::Operators;
use crate::perturbation::full_basis_gamma;
use crate::perturbation::primary::Modulation;
use crate::text::{num, pair};
use serde::{Deserialize, Serialize};

/// A 1-based mode number of `field` in [1, n]: its 0-based index.
pub(super) fn check_mode(field: &str, mode: usize, n: usize) -> Result<usize, ApiError> {
    if mode < 1 || mode > n {
        return Err(ApiError::option(field, format!("must be a mode number in [1, {n}] (got {})", num(mode as f64))));
    }
    Ok(mode - 1)
}

/// A validated system with its linearization and modes: what every API call starts from.
pub(super) struct Prepared {
    pub(super) sys: System,
    pub(super) lin: Linear,
    pub(super) modal: crate::modal::Modal,
}

/// [`Prepared`] from the parameters (a `params.…` error if they are invalid or the modal
/// analysis fails).
pub(super) fn prepare(p: &Params) -> Result<Prepared, ApiError> {
    let sys = System::new(p)?;
    let lin = Linear::new(&sys);
    let modal = modal_analysis(&sys, &lin)?;
    Ok(Prepared { sys, lin, modal })
}

/// Modal basis of the second-order solution.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Basis {
    /// All N_s modes (paper §4, solid lines of Fig. 4).
    Full,
    /// The one-mode projection (eq. 27, dashed lines of Fig. 4).
    OneMode,
}

// serde defaults of options shared by several calls
pub(super) fn default_basis() -> Basis {
    Basis::Full
}
pub(super) fn one() -> usize {
    1
}
pub(super) fn one_f() -> f64 {
    1.0
}
pub(super) fn yes() -> bool {
    true
}
pub(super) fn default_lambda() -> f64 {
    8.27e-3
}
pub(super) fn default_window() -> [f64; 2] {
    [-0.06, 0.06]
}
pub(super) fn default_frc_n() -> usize {
    400
}

/// Range of the load λ of the asymptotic calls (primaryResonance, primaryConfigurations):
/// below 1e−300 the modal force underflows, above 1000 the load is 1000 times the beam's force
/// scale, far beyond the asymptotics.
pub const LAMBDA_RANGE: (f64, f64) = (1e-300, 1e3);

/// Range of a damping scale ξ ≠ 0 (0 is allowed: undamped).
pub const XI_RANGE: (f64, f64) = (1e-6, 100.0);

/// `options.lambda` in [`LAMBDA_RANGE`] and `options.xi`: 0 or in [`XI_RANGE`].
pub(super) fn check_load(lambda: f64, xi: f64) -> Result<(f64, f64), ApiError> {
    let lambda = finite_opt("options.lambda", lambda)?;
    if !(lambda > 0.0) {
        return Err(ApiError::option("options.lambda", format!("must be > 0 (got {})", num(lambda))));
    }
    if lambda < LAMBDA_RANGE.0 || lambda > LAMBDA_RANGE.1 {
        return Err(ApiError::option("options.lambda", format!("must lie in {} (got {})", pair(LAMBDA_RANGE.0, LAMBDA_RANGE.1), crate::text::num_beside(lambda, &[LAMBDA_RANGE.0, LAMBDA_RANGE.1]))));
    }
    let xi = check_xi("options.xi", xi)?;
    Ok((lambda, xi))
}

/// A damping scale ξ: 0 or in [`XI_RANGE`].
pub(super) fn check_xi(field: &str, xi: f64) -> Result<f64, ApiError> {
    let xi = finite_opt(field, xi)?;
    if xi < 0.0 {
        return Err(ApiError::option(field, format!("must be >= 0 (got {})", num(xi))));
    }
    if xi != 0.0 && (xi < XI_RANGE.0 || xi > XI_RANGE.1) {
        return Err(ApiError::option(field, format!("must be 0 (undamped) or in {} (got {})", pair(XI_RANGE.0, XI_RANGE.1), crate::text::num_beside(xi, &[XI_RANGE.0, XI_RANGE.1]))));
    }
    Ok(xi)
}

/// `options.sigma` = [min, max] (finite, max > min, within [−ω, ω]) and `options.n` in
/// [8, 20000].
pub(super) fn sigma_window(sigma: &[f64; 2], n: usize, omega: f64) -> Result<(f64, f64), ApiError> {
    let (s0, s1) = (finite_opt("options.sigma[0]", sigma[0])?, finite_opt("options.sigma[1]", sigma[1])?);
    if !(s1 > s0) {
        return Err(ApiError::option("options.sigma", format!("must be [min, max] with max > min (got {})", pair(s0, s1))));
    }
    if s0 < -omega || s1 > omega {
        return Err(ApiError::option(
            "options.sigma",
            format!("must lie within [−ω, ω] = {} (Ω = ω + σ between 0 and 2ω, a primary resonance) (got {})", pair(-omega, omega), pair(s0, s1)),
        ));
    }
    if !(8..=20_000).contains(&n) {
        return Err(ApiError::option("options.n", format!("must lie in [8, 20000] (got {})", num(n as f64))));
    }
    Ok((s0, s1))
}

/// `v` of `field` if finite.
pub(super) fn finite_opt(field: &str, v: f64) -> Result<f64, ApiError> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(ApiError::option(field, format!("must be a finite number (got {})", num(v))))
    }
}

/// The modal force F = λ|ψᵀf0| must be a normal number (not 0, not below 2.2e−308).
pub(super) fn check_force(md: &Modulation, fm: f64, lambda: f64) -> Result<(), ApiError> {
    if md.force == 0.0 || fm == 0.0 {
        return Err(ApiError::option("options.mode", "the load has no component on this mode (ψᵀf0 = 0): nothing to plot"));
    }
    if !(md.force >= f64::MIN_POSITIVE) {
        return Err(ApiError::option(
            "options.lambda",
            format!("is too small for this mode: the modal force λ|ψᵀf0| = {} · {} underflows (raise lambda)", num(lambda), num(fm.abs())),
        ));
    }
    Ok(())
}

/// What the modulation equations of mode m (0-based) need, independent of ξ and λ: Γ with
/// its second-order solution in the given basis, the modal damping ψᵀCψ and force ψᵀf0.
pub(super) struct ModeData {
    pub(super) omega: f64,
    pub(super) fb: crate::perturbation::FullBasisGamma,
    pub(super) cm: f64,
    pub(super) fm: f64,
    /// Phase ε of the complex modal force (0 in phase): x1 = aψ cos(Ωt + ε − γ).
    pub(super) shift: f64,
}

impl ModeData {
    pub(super) fn new(pr: &Prepared, m: usize, basis: Basis) -> Self {
        let ops = Operators::new(&pr.sys);
        let b: Vec<usize> = match basis {
            Basis::Full => (0..pr.sys.n).collect(),
            Basis::OneMode => vec![m],
        };
        let fb = full_basis_gamma(&ops, &pr.modal.omega, &pr.modal.shapes, m, &b);
        let psi = pr.modal.shape(m);
        let cm = (psi.transpose() * &pr.lin.c * &psi)[(0, 0)];
        let mf = crate::model::load::modal_force(&pr.lin, &psi);
        ModeData { omega: pr.modal.omega[m], fb, cm, fm: mf.effective(), shift: mf.shift() }
    }

    /// Modulation data with damping scale ξ and load λ.
    pub(super) fn modulation(&self, xi: f64, lambda: f64) -> Modulation {
        Modulation { omega: self.omega, gamma: self.fb.gamma, damping: xi * self.cm, force: (lambda * self.fm).abs() }
    }
}

/// Largest |x_i| of a state (nondimensional: angles in rad, displacements in beam lengths).
pub const MAX_COORDINATE: f64 = 1e6;

/// Most states in `xs`.
pub const MAX_STATES: usize = 1000;

/// One state `x` under `field`: one finite value per DOF, each within ±[`MAX_COORDINATE`].
pub(super) fn check_state(field: &str, x: &[f64], n: usize) -> Result<(), ApiError> {
    if x.len() != n {
        return Err(ApiError::option(field, format!("must have one value per DOF ({n}, see modal().dofs; got {})", num(x.len() as f64))));
    }
    for (i, v) in x.iter().enumerate() {
        let f = format!("{field}[{i}]");
        finite_opt(&f, *v)?;
        if v.abs() > MAX_COORDINATE {
            return Err(ApiError::option(&f, format!("must lie in [−1e6, 1e6] (angles in rad, displacements in beam lengths) (got {})", num(*v))));
        }
    }
    Ok(())
}

/// A list of states `xs` under `field`: at most [`MAX_STATES`], each checked by [`check_state`]
/// as `field[k]`.
pub(super) fn check_states(field: &str, xs: &[Vec<f64>], n: usize) -> Result<(), ApiError> {
    if xs.len() > MAX_STATES {
        return Err(ApiError::option(field, format!("must hold at most {MAX_STATES} states (got {})", num(xs.len() as f64))));
    }
    for (k, x) in xs.iter().enumerate() {
        check_state(&format!("{field}[{k}]"), x, n)?;
    }
    Ok(())
}

/// The instability tongue solves the bilateral contact law (the paper's equations) only: its
/// harmonic balance runs on the bilateral [`crate::harmonic::model::BatteryModel`], whose
/// condensed cable block would keep pulling the rope back onto a roller it has left. Under
/// `params.contact: "unilateral"` such a call is refused before any computation, naming the
/// field and what answers instead (`periodicResponse` and `timeSweep` take the unilateral law).
pub fn check_bilateral(p: &Params) -> Result<(), ApiError> {
    if p.contact == crate::model::params::ContactLaw::Unilateral {
        return Err(ApiError::option(
            "params.contact",
            "the instability tongue solves the bilateral law (the paper's equations) only so far: \"unilateral\" is solved by periodicResponse and integrated in time by timeSweep (set contact to \"bilateral\" here)",
        ));
    }
    Ok(())
}
