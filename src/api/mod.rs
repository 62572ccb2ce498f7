//! The JS API contract (SPEC §5) as plain Rust: serde structs in camelCase and functions that
//! return `Result<_, ApiError>`. The wasm binding module only converts and forwards.

pub mod cases;
pub mod typescript;
pub mod finite;
pub mod input;

use crate::modal::{frequency_ratios, modal_analysis, RatioReport};
use crate::model::{dof_names, Linear, ParamError, Params, System};
use crate::text::{num, pair};
use serde::Serialize;

/// Error of an API call: the message names the field and the rule.
#[derive(Clone, Debug, PartialEq)]
pub struct ApiError {
    /// Offending field (JSON path).
    pub field: String,
    /// Full message, starting with the field.
    pub message: String,
}

impl From<ParamError> for ApiError {
    fn from(e: ParamError) -> Self {
        ApiError { field: format!("params.{}", e.field()), message: format!("params.{e}") }
    }
}

impl ApiError {
    /// Error for an option field.
    pub fn option(field: &str, rule: impl std::fmt::Display) -> Self {
        ApiError { field: field.to_string(), message: format!("{field}: {rule}") }
    }
}

impl std::fmt::Display for ApiError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

/// Result of [`modal`].
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct ModalResult {
    /// Nondimensional ω_s, ascending (all N_s modes).
    pub omega: Vec<f64>,
    /// Dimensional frequencies ω_s/(2π t_c) [Hz].
    pub freq_hz: Vec<f64>,
    /// Characteristic time t_c [s].
    pub tc: f64,
    /// Characteristic length L_hb [m].
    pub length_scale: f64,
    /// Characteristic force f_c [N].
    pub force_scale: f64,
    /// Mass-normalized shapes: `shapes[s]` is ψ_{s+1} over the DOFs (Float64Array in JS).
    #[cfg_attr(test, ts(type = "Float64Array[]"))]
    pub shapes: Vec<Vec<f64>>,
    /// DOF names in SPEC order.
    pub dofs: Vec<String>,
    /// "symmetric" | "skew-symmetric" | "mixed" per mode.
    pub symmetry: Vec<String>,
    /// Mirror correlation per mode (+1 symmetric, −1 skew).
    pub symmetry_index: Vec<f64>,
    /// Frequency ratios of the lowest eight modes to ω1 and ω2 with 2:1 / 3:1 flags.
    pub ratios: RatioReport,
    /// Modal damping ratios ζ_s = ψ_sᵀ C ψ_s / (2 ω_s).
    pub damping_ratio: Vec<f64>,
    /// Modal forcing per unit λ: ψ_sᵀ f0 (signed) for the in-phase loads; under the
    /// travelling-wave load (`params.lPer > 0`) the modulus of the complex modal force
    /// ψ_sᵀ f0 − i ψ_sᵀ f0s (`crate::model::load`).
    pub modal_force: Vec<f64>,
    /// Phase ε_s [rad] of the complex modal force (the mode's load is |f| cos(Ωt + ε_s)); 0 for
    /// in-phase loads.
    pub modal_force_phase: Vec<f64>,
    /// max |ΨᵀMΨ − I|.
    pub orthonormality_error: f64,
}

/// `modal(params)`: linear modes of the model.
pub fn modal(p: &Params) -> Result<ModalResult, ApiError> {
    let Prepared { sys, lin, modal: m } = prepare(p)?;
    let n = sys.n;
    let tc = sys.scales.tc;
    let mut shapes = Vec::with_capacity(n);
    let mut damping_ratio = Vec::with_capacity(n);
    let mut modal_force = Vec::with_capacity(n);
    let mut modal_force_phase = Vec::with_capacity(n);
    for s in 0..n {
        let psi = m.shape(s);
        damping_ratio.push((psi.transpose() * &lin.c * &psi)[(0, 0)] / (2.0 * m.omega[s]));
        let mf = crate::model::load::modal_force(&lin, &psi);
        modal_force.push(mf.effective());
        modal_force_phase.push(mf.shift());
        shapes.push(psi.as_slice().to_vec());
    }
    Ok(ModalResult {
        freq_hz: m.omega.iter().map(|w| w / (2.0 * std::f64::consts::PI * tc)).collect(),
        tc,
        length_scale: sys.scales.length,
        force_scale: sys.scales.force,
        shapes,
        dofs: dof_names(sys.ne, sys.nb),
        symmetry: m.symmetry.iter().map(|s| s.label().to_string()).collect(),
        symmetry_index: m.symmetry_index.clone(),
        ratios: frequency_ratios(&m.omega, 8, 0.05),
        damping_ratio,
        modal_force,
        modal_force_phase,
        orthonormality_error: m.orthonormality_error,
        omega: m.omega,
    })
}

use crate::operators::Operators;
use crate::perturbation::{full_basis_gamma, one_mode_coefficients, ModalCoefficients};
use serde::Deserialize;

/// Options of [`nonlinearity`].
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct NonlinearityOptions {
    /// 1-based mode numbers (default [1, 2, 3, 4]).
    #[serde(default = "default_modes")]
    pub modes: Vec<usize>,
}

fn default_modes() -> Vec<usize> {
    vec![1, 2, 3, 4]
}

impl Default for NonlinearityOptions {
    fn default() -> Self {
        NonlinearityOptions { modes: default_modes() }
    }
}

/// Nonlinearity of one mode (paper §4, Table 2, Fig. 5).
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct ModeNonlinearity {
    /// 1-based mode number.
    pub mode: usize,
    /// Linear ω_m.
    pub omega: f64,
    /// Γ_m with the full modal basis (eqs. 9–22).
    pub gamma_full: f64,
    /// Γ_m of the one-mode projection, eq. (27), all terms (Table 2 "All").
    pub gamma_one_mode: f64,
    /// Eq. (27) with inertial terms only (Table 2 "Inertia").
    pub gamma_inertia: f64,
    /// Eq. (27) with velocity terms only.
    pub gamma_velocity: f64,
    /// Eq. (27) with stiffness terms only.
    pub gamma_stiffness: f64,
    /// Modal coefficients of eq. (24) (Fig. 5).
    pub coeffs: ModalCoefficients,
    /// Mode (1-based) with the smallest second-harmonic divisor |ω_s² − 4ω_m²| in the full basis.
    pub small_divisor_mode: usize,
    /// That divisor (a small value flags a near 2:1 internal resonance).
    pub small_divisor: f64,
}

/// Result of [`nonlinearity`].
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct NonlinearityResult {
    /// One entry per requested mode.
    pub modes: Vec<ModeNonlinearity>,
}

fn check_mode(field: &str, mode: usize, n: usize) -> Result<usize, ApiError> {
    if mode < 1 || mode > n {
        return Err(ApiError::option(field, format!("must be a mode number in [1, {n}] (got {})", num(mode as f64))));
    }
    Ok(mode - 1)
}

/// A validated system with its linearization and modes: what every API call starts from.
struct Prepared {
    sys: System,
    lin: Linear,
    modal: crate::modal::Modal,
}

fn prepare(p: &Params) -> Result<Prepared, ApiError> {
    let sys = System::new(p)?;
    let lin = Linear::new(&sys);
    let modal = modal_analysis(&sys, &lin)?;
    Ok(Prepared { sys, lin, modal })
}

/// `nonlinearity(params, { modes })`: Γ in both bases, the Table 2 split and the coefficients.
pub fn nonlinearity(p: &Params, o: &NonlinearityOptions) -> Result<NonlinearityResult, ApiError> {
    let pr = prepare(p)?;
    if o.modes.is_empty() || o.modes.len() > pr.sys.n {
        return Err(ApiError::option("options.modes", format!("must list 1 to {} mode numbers (got {})", pr.sys.n, num(o.modes.len() as f64))));
    }
    let ops = Operators::new(&pr.sys);
    let all: Vec<usize> = (0..pr.sys.n).collect();
    let mut modes = Vec::with_capacity(o.modes.len());
    for (k, &mode) in o.modes.iter().enumerate() {
        let m = check_mode(&format!("options.modes[{k}]"), mode, pr.sys.n)?;
        let w = pr.modal.omega[m];
        let c = one_mode_coefficients(&ops, &pr.modal.shape(m));
        let g = c.gamma(w);
        let fb = full_basis_gamma(&ops, &pr.modal.omega, &pr.modal.shapes, m, &all);
        modes.push(ModeNonlinearity {
            mode,
            omega: w,
            gamma_full: fb.gamma,
            gamma_one_mode: g.all,
            gamma_inertia: g.inertia,
            gamma_velocity: g.velocity,
            gamma_stiffness: g.stiffness,
            coeffs: c,
            small_divisor_mode: fb.min_divisor_mode,
            small_divisor: fb.min_divisor,
        });
    }
    Ok(NonlinearityResult { modes })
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

/// Options of [`backbone`].
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct BackboneOptions {
    /// 1-based mode number.
    pub mode: usize,
    /// "full" (default) or "oneMode".
    #[serde(default = "default_basis")]
    pub basis: Basis,
    /// Largest modal amplitude a (default: where |Γ| a² = 0.1 ω).
    #[serde(default)]
    pub a_max: Option<f64>,
    /// Number of points, in [2, 10000] (default 101).
    #[serde(default = "default_n")]
    pub n: usize,
    /// Detuning σ at which the nonlinear mode shape (Fig. 4b–c) is returned (default −0.01).
    #[serde(default = "default_shape_sigma")]
    pub shape_sigma: f64,
}

fn default_basis() -> Basis {
    Basis::Full
}
fn default_n() -> usize {
    101
}
fn default_shape_sigma() -> f64 {
    -0.01
}

/// Nonlinear mode shape at one point of the backbone (x1 + x2 at the phase of maximum
/// displacement: `x = aψ + a²/2 X21 + a²/4 X22`).
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct NonlinearShape {
    /// Detuning σ of the shape.
    pub sigma: f64,
    /// Amplitude a with Γ a² = σ (NaN-free: absent when σ and Γ have opposite signs).
    pub a: f64,
    /// Generalized coordinates (nondimensional), DOF order of `modal().dofs`.
    pub x: Vec<f64>,
    /// Linear part a ψ alone.
    pub linear: Vec<f64>,
    /// Displaced positions of P1..P8, A1..A4, B1, B2, C in the battery frame [m], relative to C's
    /// reference position.
    pub points: Vec<[f64; 2]>,
    /// Reference positions of the same points [m].
    pub reference: Vec<[f64; 2]>,
}

/// Result of [`backbone`].
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct BackboneResult {
    /// 1-based mode.
    pub mode: usize,
    /// Basis used.
    pub basis: Basis,
    /// ω_m.
    pub omega: f64,
    /// Γ_m in that basis.
    pub gamma: f64,
    /// Amplitudes a (Float64Array in JS).
    #[cfg_attr(test, ts(type = "Float64Array"))]
    pub a: Vec<f64>,
    /// σ = Γ a² (eq. 22).
    #[cfg_attr(test, ts(type = "Float64Array"))]
    pub sigma: Vec<f64>,
    /// ω_nl = ω + Γ a².
    #[cfg_attr(test, ts(type = "Float64Array"))]
    pub omega_nl: Vec<f64>,
    /// Nonlinear mode shape at `shapeSigma`, if Γ and σ have the same sign.
    pub shape: Option<NonlinearShape>,
}

/// `backbone(params, { mode, basis, aMax, n })`: ω_nl(a) = ω + Γ a² (eq. 22, Fig. 4a).
pub fn backbone(p: &Params, o: &BackboneOptions) -> Result<BackboneResult, ApiError> {
    let pr = prepare(p)?;
    let m = check_mode("options.mode", o.mode, pr.sys.n)?;
    if o.n < 2 || o.n > 10_000 {
        return Err(ApiError::option("options.n", format!("must lie in [2, 10000] (got {})", num(o.n as f64))));
    }
    let w = pr.modal.omega[m];
    let ss = finite_opt("options.shapeSigma", o.shape_sigma)?;
    if ss.abs() > w {
        return Err(ApiError::option("options.shapeSigma", format!("must lie in [−ω, ω] = {} for mode {} (a detuning beyond ω is not near this mode) (got {})", pair(-w, w), o.mode, num(ss))));
    }
    let ops = Operators::new(&pr.sys);
    let basis: Vec<usize> = match o.basis {
        Basis::Full => (0..pr.sys.n).collect(),
        Basis::OneMode => vec![m],
    };
    let fb = full_basis_gamma(&ops, &pr.modal.omega, &pr.modal.shapes, m, &basis);
    let gamma = fb.gamma;
    // the backbone is drawn up to |Γ| a² = 10 ω at most (beyond, ω_nl would be 11 ω or negative)
    let a_top = if gamma != 0.0 { (10.0 * w / gamma.abs()).sqrt().min(1e6) } else { 1e6 };
    let a_max = match o.a_max {
        Some(v) if v.is_finite() && v > 0.0 && v <= a_top => v,
        Some(v) => {
            return Err(ApiError::option(
                "options.aMax",
                format!("must be a number in (0, {}] for mode {} (the backbone up to |Γ| aMax² = 10 ω) (got {})", num(a_top), o.mode, num(v)),
            ))
        }
        None => {
            if gamma != 0.0 {
                (0.1 * w / gamma.abs()).sqrt().min(a_top)
            } else {
                1.0
            }
        }
    };
    let a: Vec<f64> = (0..o.n).map(|i| a_max * i as f64 / (o.n - 1) as f64).collect();
    let sigma: Vec<f64> = a.iter().map(|a| gamma * a * a).collect();
    let omega_nl = sigma.iter().map(|s| w + s).collect();
    let shape = if gamma != 0.0 && ss / gamma > 0.0 && (ss / gamma).sqrt() <= a_top {
        let amp = (ss / gamma).sqrt();
        let psi = pr.modal.shape(m);
        let lin = &psi * amp;
        let x = &lin + &fb.x21 * (amp * amp / 2.0) + &fb.x22 * (amp * amp / 4.0);
        let l = pr.sys.scales.length;
        let to_m = |r: [[f64; 2]; 15]| r.iter().map(|q| [q[0] * l, q[1] * l]).collect::<Vec<_>>();
        Some(NonlinearShape {
            sigma: ss,
            a: amp,
            points: to_m(pr.sys.positions(x.as_slice())),
            reference: to_m(pr.sys.reference_positions()),
            x: x.as_slice().to_vec(),
            linear: lin.as_slice().to_vec(),
        })
    } else {
        None
    };
    Ok(BackboneResult { mode: o.mode, basis: o.basis, omega: w, gamma, a, sigma, omega_nl, shape })
}

use crate::perturbation::primary::{FrcPoint, Modulation};

/// Options of [`primary_resonance`].
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct PrimaryOptions {
    /// 1-based mode (default 1).
    #[serde(default = "one")]
    pub mode: usize,
    /// Nondimensional load amplitude λ = F/f_c per roller (default 8.27e−3, paper §5.1).
    #[serde(default = "default_lambda")]
    pub lambda: f64,
    /// Damping scale ξ ≥ 0 (C_m → ξ C_m, Fig. 7; default 1).
    #[serde(default = "one_f")]
    pub xi: f64,
    /// Detuning window [σ_min, σ_max] (default ±0.06).
    #[serde(default = "default_window")]
    pub sigma: [f64; 2],
    /// Points per branch, in [8, 20000] (default 400).
    #[serde(default = "default_frc_n")]
    pub n: usize,
    /// Basis of Γ: "full" (default, paper §5) or "oneMode".
    #[serde(default = "default_basis")]
    pub basis: Basis,
    /// Return the physical output amplitudes of P8, A2, B1, C (default true).
    #[serde(default = "yes")]
    pub outputs: bool,
}

fn one() -> usize {
    1
}
fn one_f() -> f64 {
    1.0
}
fn yes() -> bool {
    true
}
fn default_lambda() -> f64 {
    8.27e-3
}
fn default_window() -> [f64; 2] {
    [-0.06, 0.06]
}
fn default_frc_n() -> usize {
    400
}

/// One branch of the FRC (0: left of the backbone, 1: right).
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct FrcBranch {
    /// Branch index.
    pub index: usize,
    /// Detuning σ per point.
    #[cfg_attr(test, ts(type = "Float64Array"))]
    pub sigma: Vec<f64>,
    /// Excitation frequency Ω = ω + σ.
    #[cfg_attr(test, ts(type = "Float64Array"))]
    pub big_omega: Vec<f64>,
    /// Modal amplitude a.
    #[cfg_attr(test, ts(type = "Float64Array"))]
    pub a: Vec<f64>,
    /// Phase γ.
    #[cfg_attr(test, ts(type = "Float64Array"))]
    pub phase: Vec<f64>,
    /// Stability per point (Jacobian of eq. 32).
    pub stable: Vec<bool>,
    /// Peak |u·e2| over a period (nondimensional) of P8, A2, B1, C, per point: x1 + x2
    /// reconstruction through the exact kinematics.
    pub outputs: Option<PointOutputs>,
    /// Contact forces of the rollers per point (with `outputs`), from the same x1 + x2 states.
    pub rollers: Option<loads::RollerSeries>,
}

/// Output amplitudes at the paper's points (Fig. 6a–d).
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct PointOutputs {
    /// P8.
    #[cfg_attr(test, ts(type = "Float64Array"))]
    pub p8: Vec<f64>,
    /// A2.
    #[cfg_attr(test, ts(type = "Float64Array"))]
    pub a2: Vec<f64>,
    /// B1.
    #[cfg_attr(test, ts(type = "Float64Array"))]
    pub b1: Vec<f64>,
    /// C.
    #[cfg_attr(test, ts(type = "Float64Array"))]
    pub c: Vec<f64>,
}

/// A labelled fold point.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct FoldPoint {
    /// "fold".
    pub kind: String,
    /// Branch index and nearest point index on it.
    pub branch: usize,
    /// Point index.
    pub index: usize,
    /// σ, Ω and a at the fold.
    pub sigma: f64,
    /// Ω.
    pub big_omega: f64,
    /// Amplitude.
    pub a: f64,
    /// |G(a, σ)| of eq. (33) at the fold.
    pub residual: f64,
}

/// Result of [`primary_resonance`].
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct PrimaryResult {
    /// Mode.
    pub mode: usize,
    /// Modulation data (ω, Γ, C_m, F).
    pub modulation: Modulation,
    /// Modal force per unit λ: ψᵀ f0 for in-phase loads, the modulus of the complex modal
    /// force under the travelling-wave load (`params.lPer > 0`).
    pub modal_force_per_lambda: f64,
    /// Phase ε of the complex modal force [rad] (0 in phase): the response is
    /// x1 = aψ cos(Ωt + ε − γ) with γ of `branches[].phase`.
    pub modal_force_phase: f64,
    /// Peak amplitude F/(ωC); `null` without damping (ξ = 0 or no damping in the parameters),
    /// where the curve has no peak.
    pub a_max: Option<f64>,
    /// The branches.
    pub branches: Vec<FrcBranch>,
    /// Fold points.
    pub folds: Vec<FoldPoint>,
    /// Backbone σ = Γ a² over the plotted amplitudes.
    pub backbone_sigma: Vec<f64>,
    /// Backbone amplitudes.
    pub backbone_a: Vec<f64>,
    /// Roller loads along the FRC (with `outputs`): margins, where a roller first lifts off or
    /// is overloaded (parameter Ω).
    pub roller_loads: Option<loads::RollerSummary>,
}

/// Range of the load λ of the asymptotic calls (primaryResonance, primaryConfigurations):
/// below 1e−300 the modal force underflows, above 1000 the load is 1000 times the beam's force
/// scale, far beyond the asymptotics.
pub const LAMBDA_RANGE: (f64, f64) = (1e-300, 1e3);

/// Range of a damping scale ξ ≠ 0 (0 is allowed: undamped).
pub const XI_RANGE: (f64, f64) = (1e-6, 100.0);

/// `options.lambda` in [`LAMBDA_RANGE`] and `options.xi`: 0 or in [`XI_RANGE`].
fn check_load(lambda: f64, xi: f64) -> Result<(f64, f64), ApiError> {
    let lambda = finite_opt("options.lambda", lambda)?;
    if !(lambda > 0.0) {
        return Err(ApiError::option("options.lambda", format!("must be > 0 (got {})", num(lambda))));
    }
    if lambda < LAMBDA_RANGE.0 || lambda > LAMBDA_RANGE.1 {
        return Err(ApiError::option("options.lambda", format!("must lie in {} (got {})", pair(LAMBDA_RANGE.0, LAMBDA_RANGE.1), num(lambda))));
    }
    let xi = check_xi("options.xi", xi)?;
    Ok((lambda, xi))
}

/// A damping scale ξ: 0 or in [`XI_RANGE`].
fn check_xi(field: &str, xi: f64) -> Result<f64, ApiError> {
    let xi = finite_opt(field, xi)?;
    if xi < 0.0 {
        return Err(ApiError::option(field, format!("must be >= 0 (got {})", num(xi))));
    }
    if xi != 0.0 && (xi < XI_RANGE.0 || xi > XI_RANGE.1) {
        return Err(ApiError::option(field, format!("must be 0 (undamped) or in {} (got {})", pair(XI_RANGE.0, XI_RANGE.1), num(xi))));
    }
    Ok(xi)
}

/// `options.sigma` = [min, max] (finite, max > min, within [−ω, ω]) and `options.n` in
/// [8, 20000].
fn sigma_window(sigma: &[f64; 2], n: usize, omega: f64) -> Result<(f64, f64), ApiError> {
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

fn finite_opt(field: &str, v: f64) -> Result<f64, ApiError> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(ApiError::option(field, format!("must be a finite number (got {})", num(v))))
    }
}

/// The modal force F = λ|ψᵀf0| must be a normal number (not 0, not below 2.2e−308).
fn check_force(md: &Modulation, fm: f64, lambda: f64) -> Result<(), ApiError> {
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
struct ModeData {
    omega: f64,
    fb: crate::perturbation::FullBasisGamma,
    cm: f64,
    fm: f64,
    /// Phase ε of the complex modal force (0 in phase): x1 = aψ cos(Ωt + ε − γ).
    shift: f64,
}

impl ModeData {
    fn new(pr: &Prepared, m: usize, basis: Basis) -> Self {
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
    fn modulation(&self, xi: f64, lambda: f64) -> Modulation {
        Modulation { omega: self.omega, gamma: self.fb.gamma, damping: xi * self.cm, force: (lambda * self.fm).abs() }
    }
}

/// Peak |u·e2| over one period of P8, A2, B1, C for x(τ) = aψ cos τ + a²/2 X21 cos 2τ + a²/4 X22,
/// through the exact kinematics (only the seven angles and the beam tip enter): 32 samples per
/// period, the largest refined by a parabola through it and its neighbours.
fn output_peaks(sys: &System, psi: &nalgebra::DVector<f64>, fb: &crate::perturbation::FullBasisGamma, a: f64) -> [f64; 4] {
    const IDX: [usize; 4] = [7, 9, 12, 14]; // P8, A2, B1, C in POINT_NAMES
    const K: usize = 32;
    let b0 = sys.beam_dof();
    let tipc = |x: &nalgebra::DVector<f64>| (0..sys.nb).map(|b| sys.tip[b] * x[b0 + b]).sum::<f64>();
    let (v1, v2, v0) = (tipc(psi) * a, tipc(&fb.x21) * 0.5 * a * a, tipc(&fb.x22) * 0.25 * a * a);
    let mut th = [[0.0f64; 3]; 7]; // θ_k(τ) = c1 cos τ + c2 cos 2τ + c0
    for (k, t) in th.iter_mut().enumerate() {
        *t = [psi[k] * a, fb.x21[k] * 0.5 * a * a, fb.x22[k] * 0.25 * a * a];
    }
    let mut u = [[0.0f64; K]; 4];
    for s in 0..K {
        let tau = 2.0 * std::f64::consts::PI * s as f64 / K as f64;
        let (c1, c2) = (tau.cos(), (2.0 * tau).cos());
        let v = v1 * c1 + v2 * c2 + v0;
        for (j, &pi) in IDX.iter().enumerate() {
            let mut w = v * sys.g[1];
            if pi < 14 {
                let ch = &sys.chains[pi];
                for &(k, d) in &ch.links[..ch.len] {
                    let t = th[k][0] * c1 + th[k][1] * c2 + th[k][2];
                    let (sn, cs) = t.sin_cos();
                    w += sn * d[0] + cs * d[1] - d[1];
                }
            }
            u[j][s] = w;
        }
    }
    let mut peak = [0.0f64; 4];
    for j in 0..4 {
        let (imax, _) = u[j].iter().enumerate().fold((0, 0.0f64), |acc, (i, v)| if v.abs() > acc.1 { (i, v.abs()) } else { acc });
        let (ym, y0, yp) = (u[j][(imax + K - 1) % K].abs(), u[j][imax].abs(), u[j][(imax + 1) % K].abs());
        let den = ym - 2.0 * y0 + yp;
        peak[j] = if den < 0.0 { y0 - 0.125 * (yp - ym) * (yp - ym) / den } else { y0 };
    }
    peak
}

/// `primaryResonance(params, { mode, lambda, xi, sigma, n, basis, outputs })`.
pub fn primary_resonance(p: &Params, o: &PrimaryOptions) -> Result<PrimaryResult, ApiError> {
    let pr = prepare(p)?;
    let m = check_mode("options.mode", o.mode, pr.sys.n)?;
    let (lambda, xi) = check_load(o.lambda, o.xi)?;
    let (s0, s1) = sigma_window(&o.sigma, o.n, pr.modal.omega[m])?;
    let data = ModeData::new(&pr, m, o.basis);
    let (md, fm, fb) = (data.modulation(xi, lambda), data.fm, &data.fb);
    check_force(&md, fm, lambda)?;
    // Amplitudes: from where the branches leave the σ window (a ≈ F/(2ω|σ|)) up to the peak
    // (or, without damping, up to the backbone's reach of the window).
    let smax = s0.abs().max(s1.abs());
    let a_lo = md.force / (2.0 * md.omega * (smax + md.gamma.abs() * 1.0)) * 0.5;
    let a_cap = if md.gamma != 0.0 { (2.0 * smax / md.gamma.abs()).sqrt() } else { 10.0 };
    let raw = md.branches(4 * o.n, a_lo.min(0.5 * md.a_max()), a_cap);
    let folds_raw = md.folds(&raw);
    let psi = pr.modal.shape(m);
    let law = crate::loads::ContactLaw::new(p, &pr.sys);
    let mut branch_stats: Vec<Vec<crate::loads::RollerStats>> = Vec::new();
    let mut branches = Vec::new();
    let mut keep_idx: Vec<Vec<usize>> = Vec::new();
    for (b, br) in raw.iter().enumerate() {
        let pts: Vec<(usize, &FrcPoint)> = br.iter().enumerate().filter(|(_, q)| q.sigma >= s0 && q.sigma <= s1).collect();
        // thin to at most n points
        let stride = (pts.len() + o.n - 1) / o.n.max(1);
        let pts: Vec<(usize, &FrcPoint)> = pts.into_iter().step_by(stride.max(1)).collect();
        keep_idx.push(pts.iter().map(|(i, _)| *i).collect());
        let outputs = if o.outputs {
            let mut po = PointOutputs { p8: vec![], a2: vec![], b1: vec![], c: vec![] };
            for (_, q) in &pts {
                let pk = output_peaks(&pr.sys, &psi, fb, q.a);
                po.p8.push(pk[0]);
                po.a2.push(pk[1]);
                po.b1.push(pk[2]);
                po.c.push(pk[3]);
            }
            Some(po)
        } else {
            None
        };
        let stats: Vec<crate::loads::RollerStats> =
            if o.outputs { pts.iter().map(|(_, q)| law.stats(&loads::primary_range(&pr.sys, &psi, fb, q.a))).collect() } else { vec![] };
        let rollers = o.outputs.then(|| loads::RollerSeries::of(&stats));
        branch_stats.push(stats);
        branches.push(FrcBranch {
            index: b,
            sigma: pts.iter().map(|(_, q)| q.sigma).collect(),
            big_omega: pts.iter().map(|(_, q)| md.omega + q.sigma).collect(),
            a: pts.iter().map(|(_, q)| q.a).collect(),
            phase: pts.iter().map(|(_, q)| q.phase).collect(),
            stable: pts.iter().map(|(_, q)| q.stable).collect(),
            outputs,
            rollers,
        });
    }
    let folds = folds_raw
        .iter()
        .filter(|f| f.sigma >= s0 && f.sigma <= s1)
        .map(|f| {
            // index of the nearest kept point on its branch
            let ks = &keep_idx[f.branch];
            let index = ks.iter().enumerate().min_by_key(|(_, &i)| (i as i64 - f.index as i64).abs()).map(|(j, _)| j).unwrap_or(0);
            FoldPoint { kind: "fold".into(), branch: f.branch, index, sigma: f.sigma, big_omega: md.omega + f.sigma, a: f.a, residual: f.residual.abs() }
        })
        .collect();
    let roller_loads = o.outputs.then(|| {
        let bl: Vec<loads::BranchLoads> = branches
            .iter()
            .zip(&branch_stats)
            .map(|(b, st)| loads::BranchLoads { branch: b.index, param: &b.big_omega, stats: st, stable: b.stable.iter().map(|&s| Some(s)).collect() })
            .collect();
        loads::summarize(&law, "bigOmega", &bl)
    });
    let top = md.a_max().min(a_cap);
    let backbone_a: Vec<f64> = (0..101).map(|i| top * i as f64 / 100.0).collect();
    Ok(PrimaryResult {
        mode: o.mode,
        modulation: md,
        modal_force_per_lambda: fm,
        modal_force_phase: data.shift,
        a_max: Some(md.a_max()).filter(|a| a.is_finite()),
        branches,
        folds,
        backbone_sigma: backbone_a.iter().map(|a| md.gamma * a * a).collect(),
        backbone_a,
        roller_loads,
    })
}

/// Options of [`fold_loci`].
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct FoldLociOptions {
    /// 1-based mode (default 1).
    #[serde(default = "one")]
    pub mode: usize,
    /// Damping scales ξ (default 0, 0.2, …, 1 as in Fig. 7b).
    #[serde(default = "default_xis")]
    pub xi: Vec<f64>,
    /// Detuning window (default ±0.06).
    #[serde(default = "default_window")]
    pub sigma: [f64; 2],
    /// Points, in [8, 20000] (default 400).
    #[serde(default = "default_frc_n")]
    pub n: usize,
    /// Basis of Γ.
    #[serde(default = "default_basis")]
    pub basis: Basis,
}

fn default_xis() -> Vec<f64> {
    vec![0.0, 0.2, 0.4, 0.6, 0.8, 1.0]
}

/// Fold locus (eq. 34) for one ξ: for each σ with 4σ² ≥ 3C², the two amplitudes bounding the
/// unstable region (Fig. 7a); NaN-free (σ values without real folds are omitted).
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct FoldLocus {
    /// ξ.
    pub xi: f64,
    /// Scaled modal damping ξ C_m.
    pub damping: f64,
    /// σ values.
    pub sigma: Vec<f64>,
    /// Ω = ω + σ.
    pub big_omega: Vec<f64>,
    /// Lower fold amplitude.
    pub a_low: Vec<f64>,
    /// Upper fold amplitude.
    pub a_high: Vec<f64>,
    /// Cusp: the σ where the two folds are born, σ_c = sign(Γ)·(√3/2)C.
    pub cusp_sigma: f64,
}

/// Result of [`fold_loci`].
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct FoldLociResult {
    /// Mode.
    pub mode: usize,
    /// ω, Γ.
    pub omega: f64,
    /// Γ.
    pub gamma: f64,
    /// One locus per ξ.
    pub loci: Vec<FoldLocus>,
}

/// `foldLoci(params, { mode, xi: [...], sigma, n })`: eq. (34) for several damping scales.
pub fn fold_loci(p: &Params, o: &FoldLociOptions) -> Result<FoldLociResult, ApiError> {
    let pr = prepare(p)?;
    let m = check_mode("options.mode", o.mode, pr.sys.n)?;
    if o.xi.is_empty() || o.xi.len() > 50 {
        return Err(ApiError::option("options.xi", format!("must list 1 to 50 values (got {})", num(o.xi.len() as f64))));
    }
    let (s0, s1) = sigma_window(&o.sigma, o.n, pr.modal.omega[m])?;
    let data = ModeData::new(&pr, m, o.basis);
    let mut loci = Vec::new();
    for (k, &xi) in o.xi.iter().enumerate() {
        let xi = check_xi(&format!("options.xi[{k}]"), xi)?;
        let md = data.modulation(xi, 1.0);
        let mut l = FoldLocus { xi, damping: md.damping, sigma: vec![], big_omega: vec![], a_low: vec![], a_high: vec![], cusp_sigma: md.gamma.signum() * 0.75f64.sqrt() * md.damping };
        for i in 0..o.n {
            let s = s0 + (s1 - s0) * i as f64 / (o.n - 1) as f64;
            let f = md.fold_loci_at(s);
            if f.len() == 2 {
                l.sigma.push(s);
                l.big_omega.push(md.omega + s);
                l.a_low.push(f[0].min(f[1]));
                l.a_high.push(f[0].max(f[1]));
            }
        }
        loci.push(l);
    }
    Ok(FoldLociResult { mode: o.mode, omega: data.omega, gamma: data.fb.gamma, loci })
}

use crate::integrator::sweep::{self, Direction, Progress, SweepError, SweepOptions};

/// Options of [`time_sweep`] (nondimensional Ω).
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct TimeSweepOptions {
    /// Ω range [min, max] (default [0.30, 0.40], around ω1).
    #[serde(default = "default_sweep_omega")]
    pub omega: [f64; 2],
    /// Number of frequencies, in [1, 2000] (default 60).
    #[serde(default = "default_sweep_n")]
    pub n: usize,
    /// "up", "down" or "both" (default "both").
    #[serde(default = "default_direction")]
    pub direction: Direction,
    /// Periods per frequency, in [1, 100000] (paper: 500).
    #[serde(default = "default_periods")]
    pub periods: usize,
    /// Steps per period, in [8, 10000] (paper: 40).
    #[serde(default = "default_spp")]
    pub steps_per_period: usize,
    /// Load amplitude λ (default 8.27e−3).
    #[serde(default = "default_lambda")]
    pub lambda: f64,
    /// ρ∞ of generalized-α, in [0, 1] (default 0.8).
    #[serde(default = "default_rho")]
    pub rho_inf: f64,
    /// Periods of the steady-state window (default 10).
    #[serde(default = "default_measure")]
    pub measure_periods: usize,
    /// Early stop on the block-to-block change of the modal amplitude (e.g. 1e−4); absent or
    /// null: the paper protocol (all periods).
    #[serde(default)]
    pub early_stop: Option<f64>,
    /// 1-based mode whose modal amplitude is reported (default 1).
    #[serde(default = "one")]
    pub mode: usize,
    /// Ω inside `omega` at which (at the nearest grid frequency, in each direction) the states
    /// over the last period are returned as `frames` (Fig. 6e–f from the sweeps; positions by
    /// `configuration(params, { xs: frames })`); absent: none.
    #[serde(default)]
    pub frames_at: Option<f64>,
    /// Number of frames over that period, in [1, 1000] (default 24).
    #[serde(default = "default_frame_samples")]
    pub frame_samples: usize,
    /// Where the load acts: "rollers" (default), "inPhase", "travelling" or "mode" (see
    /// [`SweepLoad`]).
    #[serde(default)]
    pub load: SweepLoad,
}

/// Where the load of a time sweep acts.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "camelCase")]
pub enum SweepLoad {
    /// The parameters' roller loads along e2 through the exact J_Pᵀe2 (paper eq. 6): λ cos Ωt at
    /// every roller for `params.lPer = 0`, the travelling wave λ cos(Ωt − 2π s_i/L_per) otherwise
    /// (`crate::model::load`).
    #[default]
    Rollers,
    /// λ cos Ωt at every roller, in phase, whatever `params.lPer` (the paper's eq. 7 load).
    InPhase,
    /// The travelling wave λ cos(Ωt − 2π s_i/L_per) with L_per = `params.lPer`, or the paper's
    /// 0.02346 L_hb when `params.lPer` is 0.
    Travelling,
    /// The generalized force λ cos Ωt M0 ψ_m ψ_mᵀ f0, which forces the reported mode m only:
    /// the loading of the single-mode modulation equations (31)–(32), to separate their
    /// approximation from the response of the other modes to the roller loads.
    Mode,
}

impl SweepLoad {
    /// The parameters with the load model this option asks for ("inPhase": lPer = 0;
    /// "travelling": lPer, or the paper's value if it is 0; "rollers", "mode": as given).
    pub fn params(&self, p: &Params) -> Params {
        let mut q = p.clone();
        match self {
            SweepLoad::InPhase => q.l_per = 0.0,
            SweepLoad::Travelling if q.l_per == 0.0 && q.beam_length.is_finite() => q.l_per = crate::model::load::paper_l_per(q.beam_length),
            _ => {}
        }
        q
    }
}

fn default_frame_samples() -> usize {
    24
}
fn default_sweep_omega() -> [f64; 2] {
    [0.30, 0.40]
}
fn default_sweep_n() -> usize {
    60
}
fn default_direction() -> Direction {
    Direction::Both
}
fn default_periods() -> usize {
    500
}
fn default_spp() -> usize {
    40
}
fn default_rho() -> f64 {
    0.8
}
fn default_measure() -> usize {
    10
}

/// Range of the sweep frequencies Ω (nondimensional): from 1e−4 (periods of 6e4 time units)
/// to 1000 (above every mode of the model's meshes by far).
pub const SWEEP_OMEGA_RANGE: (f64, f64) = (1e-4, 1e3);

/// `timeSweep(params, options, onProgress)`: the paper's sweep protocol on the exact equations.
/// `progress` is called after every frequency and at least every few thousand steps' worth of
/// work in between (see [`crate::integrator::sweep`]); returning false cancels, also on the
/// last call. An integration failure names `options.stepsPerPeriod`; a cancel names
/// `onProgress`.
pub fn time_sweep(p: &Params, o: &TimeSweepOptions, progress: &mut dyn FnMut(&Progress) -> bool) -> Result<loads::TimeSweepResult, ApiError> {
    let p = &o.load.params(p);
    let pr = prepare(p)?;
    let m = check_mode("options.mode", o.mode, pr.sys.n)?;
    let (w0, w1) = (finite_opt("options.omega[0]", o.omega[0])?, finite_opt("options.omega[1]", o.omega[1])?);
    let (wlo, whi) = SWEEP_OMEGA_RANGE;
    if !(w0 > 0.0 && w1 >= w0) {
        return Err(ApiError::option("options.omega", format!("must be [min, max] with 0 < min <= max (got {})", pair(w0, w1))));
    }
    if w0 < wlo || w1 > whi {
        return Err(ApiError::option("options.omega", format!("must lie within {} (got {})", pair(wlo, whi), pair(w0, w1))));
    }
    if o.n < 1 || o.n > 2000 {
        return Err(ApiError::option("options.n", format!("must lie in [1, 2000] (got {})", num(o.n as f64))));
    }
    if o.periods < 1 || o.periods > 100_000 {
        return Err(ApiError::option("options.periods", format!("must lie in [1, 100000] (got {})", num(o.periods as f64))));
    }
    if o.steps_per_period < 8 || o.steps_per_period > 10_000 {
        return Err(ApiError::option("options.stepsPerPeriod", format!("must lie in [8, 10000] (got {})", num(o.steps_per_period as f64))));
    }
    let lambda = finite_opt("options.lambda", o.lambda)?;
    if lambda.abs() > 1e3 {
        return Err(ApiError::option("options.lambda", format!("must lie in [−1000, 1000] (got {})", num(lambda))));
    }
    let rho = finite_opt("options.rhoInf", o.rho_inf)?;
    if !(0.0..=1.0).contains(&rho) {
        return Err(ApiError::option("options.rhoInf", format!("must lie in [0, 1] (got {})", num(rho))));
    }
    if o.measure_periods < 1 || o.measure_periods > 100_000 {
        return Err(ApiError::option("options.measurePeriods", format!("must lie in [1, 100000] (got {})", num(o.measure_periods as f64))));
    }
    if let Some(e) = o.early_stop {
        if !(e.is_finite() && e > 0.0 && e <= 1.0) {
            return Err(ApiError::option("options.earlyStop", format!("must be a number in (0, 1] or null (got {})", num(e))));
        }
    }
    if let Some(wa) = o.frames_at {
        let wa = finite_opt("options.framesAt", wa)?;
        if !(w0..=w1).contains(&wa) {
            return Err(ApiError::option("options.framesAt", format!("must lie in the sweep range {} (got {})", pair(w0, w1), num(wa))));
        }
    }
    if o.frame_samples < 1 || o.frame_samples > 1000 {
        return Err(ApiError::option("options.frameSamples", format!("must lie in [1, 1000] (got {})", num(o.frame_samples as f64))));
    }
    let so = SweepOptions {
        omega: [w0, w1],
        n: o.n,
        direction: o.direction,
        periods: o.periods,
        steps_per_period: o.steps_per_period,
        lambda,
        rho_inf: rho,
        measure_periods: o.measure_periods,
        early_stop: o.early_stop,
        mode: m,
        frames_at: o.frames_at,
        frame_samples: o.frame_samples,
        modal_load: o.load == SweepLoad::Mode,
    };
    let total = match o.direction {
        Direction::Both => 2 * o.n,
        _ => o.n,
    };
    let r = sweep::time_sweep(&pr.sys, &pr.lin, &pr.modal.shape(m), &so, progress).map_err(|e| match e {
        SweepError::Cancelled { done } => ApiError::option("onProgress", format!("returned false: the time sweep was cancelled after {done} of {total} frequencies")),
        SweepError::Integration { big_omega, error } => ApiError::option(
            "options.stepsPerPeriod",
            format!("the time integration failed at Ω = {}: {error}; raise stepsPerPeriod, lower lambda or change omega", num(big_omega)),
        ),
    })?;
    Ok(loads::sweep_loads(p, &pr.sys, r))
}

mod configuration;
pub use configuration::{configuration, primary_configurations, Configuration, ConfigurationOptions, ConfigurationResult, PrimaryConfigurationOptions, PrimaryConfigurationResult, SteadyState};
pub mod claims;
mod internal;
pub mod load;
pub mod loads;
mod periodic;
pub use claims::{paper_claims, PaperClaimsOptions, PaperClaimsResult};
pub use load::{modal_forces, ModalForcesOptions, ModalForcesResult, ModeForce};
pub use periodic::{instability_tongue, periodic_response, TongueOptions, TongueProgress, TongueResult, TongueTip, Comparison, Continuation, Convergence, PeriodicBranch, PeriodicOptions, PeriodicParent, PeriodicProgress, PeriodicResult, PeriodicSpecialPoint, PeriodicState};
pub use loads::{roller_loads, RollerLoadOptions, RollerLoadResult, RollerSeries, RollerSummary};
pub use internal::{internal_resonance, internal_resonance_presets, ExcitedMode, InternalBranch, InternalOptions, InternalPreset, InternalResult, InternalSpecialPoint};
