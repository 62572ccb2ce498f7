//! The JS API contract (SPEC §5) as plain Rust: serde structs in camelCase and functions that
//! return `Result<_, ApiError>`. The wasm binding module only converts and forwards.

use crate::modal::{frequency_ratios, modal_analysis, RatioReport};
use crate::model::{dof_names, Linear, ParamError, Params, System};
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
    /// Modal forcing per unit λ, ψ_sᵀ f0.
    pub modal_force: Vec<f64>,
    /// max |ΨᵀMΨ − I|.
    pub orthonormality_error: f64,
}

/// `modal(params)`: linear modes of the model.
pub fn modal(p: &Params) -> Result<ModalResult, ApiError> {
    let sys = System::new(p)?;
    let lin = Linear::new(&sys);
    let m = modal_analysis(&sys, &lin)?;
    let n = sys.n;
    let tc = sys.scales.tc;
    let mut shapes = Vec::with_capacity(n);
    let mut damping_ratio = Vec::with_capacity(n);
    let mut modal_force = Vec::with_capacity(n);
    for s in 0..n {
        let psi = m.shape(s);
        damping_ratio.push((psi.transpose() * &lin.c * &psi)[(0, 0)] / (2.0 * m.omega[s]));
        modal_force.push(psi.dot(&lin.f0));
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
        orthonormality_error: m.orthonormality_error,
        omega: m.omega,
    })
}

use crate::operators::Operators;
use crate::perturbation::{full_basis_gamma, one_mode_coefficients, ModalCoefficients};
use serde::Deserialize;

/// Options of [`nonlinearity`].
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
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct NonlinearityResult {
    /// One entry per requested mode.
    pub modes: Vec<ModeNonlinearity>,
}

fn check_mode(field: &str, mode: usize, n: usize) -> Result<usize, ApiError> {
    if mode < 1 || mode > n {
        return Err(ApiError::option(field, format!("must be a mode number in [1, {n}] (got {mode})")));
    }
    Ok(mode - 1)
}

struct Prepared {
    sys: System,
    modal: crate::modal::Modal,
}

fn prepare(p: &Params) -> Result<Prepared, ApiError> {
    let sys = System::new(p)?;
    let lin = Linear::new(&sys);
    let modal = modal_analysis(&sys, &lin)?;
    Ok(Prepared { sys, modal })
}

/// `nonlinearity(params, { modes })`: Γ in both bases, the Table 2 split and the coefficients.
pub fn nonlinearity(p: &Params, o: &NonlinearityOptions) -> Result<NonlinearityResult, ApiError> {
    let pr = prepare(p)?;
    if o.modes.is_empty() || o.modes.len() > pr.sys.n {
        return Err(ApiError::option("options.modes", format!("must list 1 to {} mode numbers", pr.sys.n)));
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
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Basis {
    /// All N_s modes (paper §4, solid lines of Fig. 4).
    Full,
    /// The one-mode projection (eq. 27, dashed lines of Fig. 4).
    OneMode,
}

/// Options of [`backbone`].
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
    pub a: Vec<f64>,
    /// σ = Γ a² (eq. 22).
    pub sigma: Vec<f64>,
    /// ω_nl = ω + Γ a².
    pub omega_nl: Vec<f64>,
    /// Nonlinear mode shape at `shapeSigma`, if Γ and σ have the same sign.
    pub shape: Option<NonlinearShape>,
}

/// `backbone(params, { mode, basis, aMax, n })`: ω_nl(a) = ω + Γ a² (eq. 22, Fig. 4a).
pub fn backbone(p: &Params, o: &BackboneOptions) -> Result<BackboneResult, ApiError> {
    let pr = prepare(p)?;
    let m = check_mode("options.mode", o.mode, pr.sys.n)?;
    if o.n < 2 || o.n > 10_000 {
        return Err(ApiError::option("options.n", format!("must lie in [2, 10000] (got {})", o.n)));
    }
    if !o.shape_sigma.is_finite() {
        return Err(ApiError::option("options.shapeSigma", "must be a finite number"));
    }
    let ops = Operators::new(&pr.sys);
    let basis: Vec<usize> = match o.basis {
        Basis::Full => (0..pr.sys.n).collect(),
        Basis::OneMode => vec![m],
    };
    let fb = full_basis_gamma(&ops, &pr.modal.omega, &pr.modal.shapes, m, &basis);
    let w = pr.modal.omega[m];
    let gamma = fb.gamma;
    let a_max = match o.a_max {
        Some(v) if v.is_finite() && v > 0.0 => v,
        Some(v) => return Err(ApiError::option("options.aMax", format!("must be a finite number > 0 (got {v})"))),
        None => {
            if gamma != 0.0 {
                (0.1 * w / gamma.abs()).sqrt()
            } else {
                1.0
            }
        }
    };
    let a: Vec<f64> = (0..o.n).map(|i| a_max * i as f64 / (o.n - 1) as f64).collect();
    let sigma: Vec<f64> = a.iter().map(|a| gamma * a * a).collect();
    let omega_nl = sigma.iter().map(|s| w + s).collect();
    let shape = if gamma != 0.0 && o.shape_sigma / gamma > 0.0 {
        let amp = (o.shape_sigma / gamma).sqrt();
        let psi = pr.modal.shape(m);
        let lin = &psi * amp;
        let x = &lin + &fb.x21 * (amp * amp / 2.0) + &fb.x22 * (amp * amp / 4.0);
        let l = pr.sys.scales.length;
        let to_m = |r: [[f64; 2]; 15]| r.iter().map(|q| [q[0] * l, q[1] * l]).collect::<Vec<_>>();
        Some(NonlinearShape {
            sigma: o.shape_sigma,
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
