//! `internalResonance(params, options)` and `internalResonancePresets()` (SPEC §5, paper §5.2).

use super::checks::{check_mode, finite_opt, one, one_f, prepare};
use super::error::ApiError;
use crate::continuation::ContinuationError;
use crate::text::{num, pair};
use crate::continuation::internal::{curves, BranchKind, Curve, IrError};
use crate::continuation::{SpecialKind, Stop};
use crate::operators::Operators;
use crate::perturbation::two_to_one::{Excited, InteractionCoefficients, PairData, Parameter, Saturation};
use serde::{Deserialize, Serialize};

/// Which mode of the pair the load excites.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "camelCase")]
pub enum ExcitedMode {
    /// Ω ≈ ω_m (paper §5.2.1, Figs. 8–10).
    M,
    /// Ω ≈ ω_n (paper §5.2.2, Figs. 11–12, saturation).
    N,
}

/// Options of [`internal_resonance`]. Give at most one of `lambda` (→ frequency-response
/// curve over `sigma1Range`) and `sigma1` (→ force-response curve over `lambdaRange`; the
/// default, with σ1 = 0).
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct InternalOptions {
    /// Lower mode m (1-based, default 1).
    #[serde(default = "one")]
    pub m: usize,
    /// Upper mode n with ω_n ≈ 2ω_m (1-based, default 3).
    #[serde(default = "n_default")]
    pub n: usize,
    /// Excited mode, "m" or "n" (default "n").
    #[serde(default = "excited_default")]
    pub excited: ExcitedMode,
    /// Internal detuning σ2 = ω_n − 2ω_m; default (absent or null) the model's own.
    #[serde(default)]
    pub sigma2: Option<f64>,
    /// Damping scale ξ in (0, 100] (C → ξC, default 1).
    #[serde(default = "one_f")]
    pub xi: f64,
    /// Fixed load λ > 0: frequency-response curve in σ1.
    #[serde(default)]
    pub lambda: Option<f64>,
    /// Force amplitude per roller F [kN] instead of `lambda` (issue 25: λ = F/f_c with
    /// f_c = EI_hb/L_hb², `src/api/excitation.rs`), in [1e−6, 1e5]; a frequency response as with `lambda`; absent: `lambda`.
    #[serde(default)]
    pub force_kn: Option<f64>,
    /// Rope-profile amplitude δ [mm]: refused by this call (the asymptotic theory takes the
    /// roller loads as external forces; `src/api/excitation.rs`); use periodicResponse or
    /// timeSweep.
    #[serde(default)]
    pub profile_mm: Option<f64>,
    /// Fixed external detuning σ1 = Ω − ω_excited: force-response curve in λ (the default, σ1 = 0).
    #[serde(default)]
    pub sigma1: Option<f64>,
    /// λ range of a force-response curve, 0 < min < max ≤ 1e3 (default [1e-4, 10]).
    #[serde(default = "lambda_range_default")]
    pub lambda_range: [f64; 2],
    /// σ1 range of a frequency-response curve, min < max, |σ1| ≤ 1 (default [−0.02, 0.02]).
    #[serde(default = "sigma1_range_default")]
    pub sigma1_range: [f64; 2],
    /// Step cap per branch, in [10, 100000] (default 20000).
    #[serde(default = "max_steps_default")]
    pub max_steps: usize,
}

fn n_default() -> usize {
    3
}
fn excited_default() -> ExcitedMode {
    ExcitedMode::N
}
fn lambda_range_default() -> [f64; 2] {
    [1e-4, 10.0]
}
fn sigma1_range_default() -> [f64; 2] {
    [-0.02, 0.02]
}
fn max_steps_default() -> usize {
    20000
}

impl Default for InternalOptions {
    fn default() -> Self {
        InternalOptions {
            m: 1,
            n: 3,
            excited: ExcitedMode::N,
            sigma2: None,
            xi: 1.0,
            lambda: None,
            force_kn: None,
            profile_mm: None,
            sigma1: Some(0.0),
            lambda_range: lambda_range_default(),
            sigma1_range: sigma1_range_default(),
            max_steps: max_steps_default(),
        }
    }
}

/// One branch, in physical terms.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct InternalBranch {
    /// Index in `branches`.
    pub index: usize,
    /// "singleMode" (Ω ≈ ω_n, a_m = 0), "twoMode" (bifurcated from it) or "coupled" (Ω ≈ ω_m).
    pub kind: BranchKind,
    /// For a two-mode branch: the branch and the special point (index in `specialPoints`) it
    /// bifurcates from.
    pub parent: Option<ParentRef>,
    /// Continued parameter per point: λ (force response) or σ1 (frequency response).
    #[cfg_attr(test, ts(type = "Float64Array"))]
    pub param: Vec<f64>,
    /// Forcing frequency Ω = ω_excited + σ1 per point.
    #[cfg_attr(test, ts(type = "Float64Array"))]
    pub big_omega: Vec<f64>,
    /// Modal amplitude a_m per point.
    #[cfg_attr(test, ts(type = "Float64Array"))]
    pub am: Vec<f64>,
    /// Modal amplitude a_n per point.
    #[cfg_attr(test, ts(type = "Float64Array"))]
    pub an: Vec<f64>,
    /// a_m / a_n per point (Fig. 9b); absent on the single-mode branch (a_m = a_n·0).
    #[cfg_attr(test, ts(type = "Float64Array | null"))]
    pub ratio: Option<Vec<f64>>,
    /// Cartesian unknowns (p_m, q_m, p_n, q_n) per point, z = p + iq.
    #[cfg_attr(test, ts(type = "Float64Array"))]
    pub state: Vec<[f64; 4]>,
    /// Stability per point (eigenvalues of the Jacobian of the modulation equations).
    pub stable: Vec<bool>,
    /// Largest real part of the Jacobian's eigenvalues per point.
    #[cfg_attr(test, ts(type = "Float64Array"))]
    pub max_real_eigenvalue: Vec<f64>,
    /// Why the branch ended: "rangeEnd", "branchPoint" (back on the single-mode branch),
    /// "loop", "runaway".
    pub stop: Stop,
    /// Accepted continuation steps.
    pub steps: usize,
    /// Rejected steps.
    pub rejected: usize,
    /// Largest relative residual of the modulation equations over the points.
    pub max_residual: f64,
    /// Contact forces of the rollers per point, from the first-order state
    /// x = Re(z_m e^{iτ})ψ_m + Re(z_n e^{2iτ})ψ_n through the exact kinematics.
    pub rollers: super::loads::RollerSeries,
}

/// Link to a parent branch's special point.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Copy, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct ParentRef {
    /// Parent branch index.
    pub branch: usize,
    /// Index in `specialPoints`.
    pub special: usize,
}

/// A labelled special point.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct InternalSpecialPoint {
    /// "LP" (fold), "BP" (branch point) or "HB" (Hopf).
    pub kind: SpecialKind,
    /// Label, numbered per kind in order of the parameter: "BP1", "LP2", …
    pub label: String,
    /// The paper's letter (Figs. 11–12, Ω ≈ ω_n): see the README.
    pub paper_label: Option<String>,
    /// Branch index.
    pub branch: usize,
    /// Index of the point on its branch (the special point is that point).
    pub index: usize,
    /// λ or σ1.
    pub param: f64,
    /// Ω.
    pub big_omega: f64,
    /// a_m.
    pub am: f64,
    /// a_n.
    pub an: f64,
    /// Relative residual of the equations at the refined point.
    pub residual: f64,
}

/// Result of [`internal_resonance`].
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct InternalResult {
    /// Modes (1-based).
    pub m: usize,
    /// Upper mode.
    pub n: usize,
    /// Excited mode.
    pub excited: ExcitedMode,
    /// "lambda" (force response) or "sigma1" (frequency response).
    pub parameter: &'static str,
    /// The fixed value of the other one (σ1 or λ).
    pub fixed: f64,
    /// ω_m.
    pub omega_m: f64,
    /// ω_n of the model.
    pub omega_n_model: f64,
    /// σ2 used.
    pub sigma2: f64,
    /// The model's own σ2 = ω_n − 2ω_m.
    pub sigma2_model: f64,
    /// ξ.
    pub xi: f64,
    /// Interaction coefficients Λ_m, Λ_n with their stiffness / velocity / inertia parts.
    pub coefficients: InteractionCoefficients,
    /// Modal damping ξψ_mᵀCψ_m and ξψ_nᵀCψ_n.
    pub damping: [f64; 2],
    /// Modal forces per unit λ, ψ_mᵀf0 and ψ_nᵀf0.
    pub force_per_lambda: [f64; 2],
    /// Branches.
    pub branches: Vec<InternalBranch>,
    /// Special points of all branches.
    pub special_points: Vec<InternalSpecialPoint>,
    /// Closed-form saturation (Ω ≈ ω_n, force response): λ*, a_n* and the two-mode a_m at λ_max.
    pub saturation: Option<Saturation>,
    /// Roller loads along the branches (parameter λ of a force response, Ω of a frequency
    /// response): where a roller first lifts off or is overloaded.
    pub roller_loads: super::loads::RollerSummary,
}

/// A named paper case.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct InternalPreset {
    /// Identifier ("fig8a", …).
    pub id: &'static str,
    /// What it shows.
    pub title: &'static str,
    /// Options for [`internal_resonance`].
    pub options: InternalOptions,
}

/// The paper's cases (Figs. 8–12), modes 1 and 3.
pub fn internal_resonance_presets() -> Vec<InternalPreset> {
    let fr = |excited, sigma2: f64, lambda_range: [f64; 2]| InternalOptions { excited, sigma2: Some(sigma2), sigma1: Some(0.0), lambda: None, lambda_range, ..InternalOptions::default() };
    let fq = |excited, sigma2: f64, lambda: f64, sigma1_range: [f64; 2]| InternalOptions { excited, sigma2: Some(sigma2), sigma1: None, lambda: Some(lambda), sigma1_range, ..InternalOptions::default() };
    use ExcitedMode::{M, N};
    vec![
        InternalPreset { id: "fig8a", title: "Fig. 8a: force response, Ω ≈ ω1, σ1 = σ2 = 0", options: fr(M, 0.0, [1e-3, 10.0]) },
        InternalPreset { id: "fig8b", title: "Fig. 8b: frequency response, Ω ≈ ω1, σ2 = 0, λ = 2.5", options: fq(M, 0.0, 2.5, [-0.1, 0.1]) },
        InternalPreset { id: "fig9", title: "Fig. 9: force response at low λ and a_m/a_n, Ω ≈ ω1, σ1 = 0, σ2 = −0.018", options: fr(M, -0.018, [1e-4, 0.1]) },
        InternalPreset { id: "fig10a", title: "Fig. 10a: force response, Ω ≈ ω1, σ1 = 0, σ2 = −0.018", options: fr(M, -0.018, [1e-3, 10.0]) },
        InternalPreset { id: "fig10b", title: "Fig. 10b: frequency response, Ω ≈ ω1, σ2 = −0.018, λ = 2.5", options: fq(M, -0.018, 2.5, [-0.1, 0.1]) },
        InternalPreset { id: "fig11a", title: "Fig. 11a: force response (saturation), Ω ≈ ω3, σ1 = σ2 = 0", options: fr(N, 0.0, [1e-4, 1.0]) },
        InternalPreset { id: "fig11b", title: "Fig. 11b: frequency response, Ω ≈ ω3, σ2 = 0, λ = 0.21", options: fq(N, 0.0, 0.21, [-0.1, 0.1]) },
        InternalPreset { id: "fig11c", title: "Fig. 11c: frequency response, Ω ≈ ω3, σ2 = 0, λ = 8.27e-3", options: fq(N, 0.0, 8.27e-3, [-0.01, 0.01]) },
        InternalPreset { id: "fig12a", title: "Fig. 12a: force response (saturation), Ω ≈ ω3, σ1 = 0, σ2 = −0.018", options: fr(N, -0.018, [1e-4, 1.0]) },
        InternalPreset { id: "fig12b", title: "Fig. 12b: frequency response, Ω ≈ ω3, σ2 = −0.018, λ = 0.21", options: fq(N, -0.018, 0.21, [-0.1, 0.12]) },
    ]
}

fn ir_error(e: IrError, o: &InternalOptions) -> ApiError {
    match e {
        IrError::Start(c) => ApiError::option(
            if o.lambda.is_some() { "options.sigma1Range" } else { "options.lambdaRange" },
            format!(
                "no converged fixed point of the modulation equations at the start of the range ({}); start the range farther from resonance",
                match c {
                    ContinuationError::Start { residual } if residual.is_finite() => format!("Newton stopped at a relative residual of {}", num(residual)),
                    ContinuationError::Start { .. } => "Newton did not converge".to_string(),
                    ContinuationError::SingularStart => "the Jacobian is singular there".to_string(),
                }
            ),
        ),
        IrError::Incomplete { branch, stop, steps, parameter } => {
            let what = if o.lambda.is_some() { format!("σ1 = {}", num(parameter)) } else { format!("λ = {}", num(parameter.exp())) };
            if stop == Stop::StepTooSmall {
                let field = if o.lambda.is_some() { "options.sigma1Range" } else { "options.lambdaRange" };
                ApiError::option(
                    field,
                    format!("branch {branch}: the corrector failed at every step size at {what} after {steps} steps (a singular point of the modulation equations); narrow the range or change the load"),
                )
            } else {
                ApiError::option(
                    "options.maxSteps",
                    format!("branch {branch} stopped after {steps} steps at {what} before the end of the range; raise maxSteps (≤ 100000) or narrow the range"),
                )
            }
        }
    }
}

/// `internalResonance(params, options)`: 2:1 internal resonance between modes m and n (paper
/// §5.2) — branches of fixed points of the modulation equations with stability per point and
/// labelled special points (folds, branch points, Hopf points), and the closed-form saturation.
pub fn internal_resonance(p: &crate::model::Params, o: &InternalOptions) -> Result<InternalResult, ApiError> {
    // forceKn: the fixed load of a frequency response, as options.lambda
    let ex = super::excitation::resolve(p, 0.0, o.force_kn, o.profile_mm, Some("the asymptotic theory takes the roller loads as external forces"))?;
    if o.force_kn.is_some() && o.lambda.is_some() {
        return Err(ApiError::option("options.forceKn", "give at most one of options.lambda and options.forceKn"));
    }
    let o = &InternalOptions { lambda: if o.force_kn.is_some() { Some(ex.lambda) } else { o.lambda }, force_kn: None, profile_mm: None, ..o.clone() };
    let pr = prepare(p)?;
    let m = check_mode("options.m", o.m, pr.sys.n)?;
    let n = check_mode("options.n", o.n, pr.sys.n)?;
    if n <= m {
        return Err(ApiError::option("options.n", format!("must be above options.m (got m = {}, n = {})", o.m, o.n)));
    }
    let (wm, wn) = (pr.modal.omega[m], pr.modal.omega[n]);
    let ratio = wn / wm;
    if (ratio - 2.0).abs() > 0.25 {
        return Err(ApiError::option("options.n", format!("ω_n/ω_m must be near 2 for a 2:1 internal resonance (got ω{}/ω{} = {}, allowed [1.75, 2.25])", o.n, o.m, num(ratio))));
    }
    let sigma2_model = wn - 2.0 * wm;
    let sigma2 = match o.sigma2 {
        Some(v) => {
            finite_opt("options.sigma2", v)?;
            if v.abs() > 0.5 * wm {
                return Err(ApiError::option("options.sigma2", format!("|σ2| must be at most ω_m/2 = {} (got {})", num(0.5 * wm), num(v))));
            }
            v
        }
        None => sigma2_model,
    };
    let xi = finite_opt("options.xi", o.xi)?;
    if !(xi > 0.0 && xi <= 100.0) {
        return Err(ApiError::option(
            "options.xi",
            format!("must be in (0, 100] (got {}): without damping the fixed points are centres and the response at exact resonance is unbounded", num(xi)),
        ));
    }
    if !(10..=100_000).contains(&o.max_steps) {
        return Err(ApiError::option("options.maxSteps", format!("must be in [10, 100000] (got {})", num(o.max_steps as f64))));
    }
    let curve = match (o.lambda, o.sigma1) {
        (Some(_), Some(_)) => {
            return Err(ApiError::option("options.lambda", "give at most one of options.lambda (frequency response over sigma1Range) and options.sigma1 (force response over lambdaRange)"));
        }
        (Some(l), None) => {
            finite_opt("options.lambda", l)?;
            if !(l > 0.0 && l <= 1e3) {
                return Err(ApiError::option("options.lambda", format!("must be in (0, 1000] (got {})", num(l))));
            }
            let [a, b] = o.sigma1_range;
            finite_opt("options.sigma1Range[0]", a)?;
            finite_opt("options.sigma1Range[1]", b)?;
            if !(a < b) || a.abs() > 1.0 || b.abs() > 1.0 {
                return Err(ApiError::option("options.sigma1Range", format!("must be [min, max] with min < max and |σ1| ≤ 1 (got {})", pair(a, b))));
            }
            Curve::FrequencyResponse { lambda: l, sigma1_min: a, sigma1_max: b }
        }
        (None, s1) => {
            let s1 = s1.unwrap_or(0.0);
            finite_opt("options.sigma1", s1)?;
            if s1.abs() > 1.0 {
                return Err(ApiError::option("options.sigma1", format!("|σ1| must be at most 1 (got {})", num(s1))));
            }
            let [a, b] = o.lambda_range;
            finite_opt("options.lambdaRange[0]", a)?;
            finite_opt("options.lambdaRange[1]", b)?;
            if !(a > 0.0 && a < b && b <= 1e3) {
                return Err(ApiError::option("options.lambdaRange", format!("must be [min, max] with 0 < min < max ≤ 1000 (got {})", pair(a, b))));
            }
            Curve::ForceResponse { sigma1: s1, lambda_min: a, lambda_max: b }
        }
    };
    let ops = Operators::new(&pr.sys);
    let pair = PairData::new(&ops, &pr.modal.omega, &pr.modal.shapes, &pr.lin.c, &pr.lin.f0, m, n, sigma2).with_load(&pr.lin, &pr.modal.shapes, m, n);
    let (coeffs, cm, cn) = (pair.coeffs, pair.damping_m, pair.damping_n);
    let excited = match o.excited {
        ExcitedMode::M => Excited::M,
        ExcitedMode::N => Excited::N,
    };
    let (fmod, name) = match excited {
        Excited::M => (pair.force_m, "m"),
        Excited::N => (pair.force_n, "n"),
    };
    if fmod == 0.0 {
        return Err(ApiError::option("options.excited", format!("the load has no component on mode {name} (ψᵀf0 = 0)")));
    }
    if coeffs.lambda_m == 0.0 || coeffs.lambda_n == 0.0 {
        return Err(ApiError::option("options.n", format!("modes {} and {} have no quadratic interaction (Λ_m = {}, Λ_n = {}): no 2:1 internal resonance", o.m, o.n, num(coeffs.lambda_m), num(coeffs.lambda_n))));
    }
    let res = curves(&pair, excited, xi, &curve, o.max_steps).map_err(|e| ir_error(e, o))?;
    let w_exc = match excited {
        Excited::M => pair.omega_m,
        Excited::N => pair.omega_n,
    };
    let (fixed, lambda_axis) = match curve {
        Curve::ForceResponse { sigma1, .. } => (sigma1, true),
        Curve::FrequencyResponse { lambda, .. } => (lambda, false),
    };
    let to_param = |p: f64| if res.parameter == Parameter::LogLambda { p.exp() } else { p };
    let omega_of = |p: f64| if lambda_axis { w_exc + fixed } else { w_exc + p };
    let mut branches = Vec::new();
    let mut specials: Vec<(usize, usize, SpecialKind)> = Vec::new(); // (branch, point index, kind)
    let law = crate::loads::ContactLaw::new(p, &pr.sys);
    let (psi_m, psi_n) = (pr.modal.shape(m), pr.modal.shape(n));
    let mut branch_stats = Vec::new();
    for (bi, b) in res.branches.iter().enumerate() {
        let pts = &b.branch.points;
        let stats: Vec<crate::loads::RollerStats> =
            pts.iter().map(|q| law.stats(&super::loads::two_mode_range(&pr.sys, &psi_m, &psi_n, &[q.u[0], q.u[1], q.u[2], q.u[3]]))).collect();
        let am: Vec<f64> = pts.iter().map(|q| q.u[0].hypot(q.u[1])).collect();
        let an: Vec<f64> = pts.iter().map(|q| q.u[2].hypot(q.u[3])).collect();
        branches.push(InternalBranch {
            index: bi,
            kind: b.kind,
            parent: None,
            param: pts.iter().map(|q| to_param(q.p)).collect(),
            big_omega: pts.iter().map(|q| omega_of(q.p)).collect(),
            ratio: if b.kind == BranchKind::SingleMode || an.iter().any(|v| *v <= 0.0) { None } else { Some(am.iter().zip(&an).map(|(a, b)| a / b).collect()) },
            am,
            an,
            state: pts.iter().map(|q| [q.u[0], q.u[1], q.u[2], q.u[3]]).collect(),
            stable: pts.iter().map(|q| q.stable).collect(),
            max_real_eigenvalue: pts.iter().map(|q| q.eigenvalues.iter().map(|e| e[0]).fold(f64::NEG_INFINITY, f64::max)).collect(),
            stop: b.branch.stop,
            steps: b.branch.steps,
            rejected: b.branch.rejected,
            max_residual: b.branch.max_residual,
            rollers: super::loads::RollerSeries::of(&stats),
        });
        branch_stats.push(stats);
        for sp in &b.branch.special {
            specials.push((bi, sp.index + 1, sp.kind));
        }
    }
    // A two-mode branch starts at (and may end on) a branch point of the single-mode branch;
    // the bifurcation point is listed once, on the single-mode branch. The end point of a
    // two-mode branch on the single-mode branch is also not repeated.
    let mut list: Vec<InternalSpecialPoint> = Vec::new();
    for &(bi, idx, kind) in &specials {
        if bi > 0 && kind == SpecialKind::BP && res.branches[bi].kind == BranchKind::TwoMode {
            continue;
        }
        let b = &branches[bi];
        let sp = res.branches[bi].branch.points[idx].clone();
        list.push(InternalSpecialPoint {
            kind,
            label: String::new(),
            paper_label: None,
            branch: bi,
            index: idx,
            param: b.param[idx],
            big_omega: b.big_omega[idx],
            am: b.am[idx],
            an: b.an[idx],
            residual: sp.residual,
        });
    }
    list.sort_by(|a, b| (a.param, a.branch).partial_cmp(&(b.param, b.branch)).unwrap());
    for kind in [SpecialKind::LP, SpecialKind::BP, SpecialKind::HB] {
        let mut k = 0;
        for sp in list.iter_mut().filter(|s| s.kind == kind) {
            k += 1;
            sp.label = format!("{kind:?}{k}");
        }
    }
    paper_labels(&mut list, &res, o.excited, lambda_axis, sigma2);
    // Parents of two-mode branches: the single-mode branch point they start from.
    for (bi, b) in res.branches.iter().enumerate() {
        if let Some((pb, _)) = b.parent {
            let p0 = b.branch.points[0].p;
            let pos = list.iter().position(|s| s.branch == pb && s.kind == SpecialKind::BP && (to_param(p0) - s.param).abs() <= 1e-9 * (1.0 + s.param.abs()));
            if let Some(si) = pos {
                branches[bi].parent = Some(ParentRef { branch: pb, special: si });
            }
        }
    }
    let roller_loads = {
        let bl: Vec<super::loads::BranchLoads> = branches
            .iter()
            .zip(&branch_stats)
            .map(|(b, st)| super::loads::BranchLoads {
                branch: b.index,
                param: if lambda_axis { &b.param } else { &b.big_omega },
                stats: st,
                stable: b.stable.iter().map(|&s| Some(s)).collect(),
            })
            .collect();
        super::loads::summarize(&law, if lambda_axis { "lambda" } else { "bigOmega" }, &bl)
    };
    Ok(InternalResult {
        roller_loads,
        m: o.m,
        n: o.n,
        excited: o.excited,
        parameter: if lambda_axis { "lambda" } else { "sigma1" },
        fixed,
        omega_m: wm,
        omega_n_model: wn,
        sigma2,
        sigma2_model,
        xi,
        coefficients: coeffs,
        damping: [xi * cm, xi * cn],
        force_per_lambda: [pair.force_m, pair.force_n],
        branches,
        special_points: list,
        saturation: res.saturation,
    })
}

/// The paper's letters (Figs. 11b, 12b; primes for σ2 ≠ 0): on the frequency-response curve for
/// Ω ≈ ω_n, the single-mode response loses stability at the branch points A and C (ascending
/// σ1); the two-mode branch joining them turns at a fold beyond each: D below A and B above C,
/// outside which only the single-mode response exists. On the force-response curve the branch
/// point is λ*. Other special points keep only their numbered label.
fn paper_labels(list: &mut [InternalSpecialPoint], res: &crate::continuation::internal::IrCurves, excited: ExcitedMode, lambda_axis: bool, sigma2: f64) {
    if excited != ExcitedMode::N {
        return;
    }
    let prime = if sigma2 != 0.0 { "′" } else { "" };
    let bps: Vec<usize> = (0..list.len()).filter(|&i| list[i].kind == SpecialKind::BP && list[i].branch == 0).collect();
    if lambda_axis {
        for &i in &bps {
            list[i].paper_label = Some("λ*".to_string());
        }
        return;
    }
    if bps.len() != 2 {
        return;
    }
    let (pa, pc) = (list[bps[0]].param, list[bps[1]].param);
    list[bps[0]].paper_label = Some(format!("A{prime}"));
    list[bps[1]].paper_label = Some(format!("C{prime}"));
    let two_mode = |b: usize| res.branches[b].kind == BranchKind::TwoMode;
    let lps: Vec<usize> = (0..list.len()).filter(|&i| list[i].kind == SpecialKind::LP && two_mode(list[i].branch)).collect();
    let below: Vec<usize> = lps.iter().copied().filter(|&i| list[i].param < pa).collect();
    let above: Vec<usize> = lps.iter().copied().filter(|&i| list[i].param > pc).collect();
    if below.len() == 1 {
        list[below[0]].paper_label = Some(format!("D{prime}"));
    }
    if above.len() == 1 {
        list[above[0]].paper_label = Some(format!("B{prime}"));
    }
}
