//! The paper's claims about its own case study, evaluated live for a parameter set (issue 14).
//!
//! Each claim is computed from the library (never typed in) and returned as
//! `{ id, figure, paper, ours, value, margin, holds }`; `margin` is a signed, dimensionless
//! distance to the claim's boundary (≥ 0 iff it holds; mostly a log ratio), which the
//! calibration tool uses as a hinge residual ([`claim_residuals`], `examples/calibrate.rs --claims`).
//!
//! | id | figure | claim (paper) | ours: how it is measured |
//! | --- | --- | --- | --- |
//! | `table1` | Table 1 | ω1..ω8 | max relative error; holds ≤ 2 % (issue 14's target); margin ln(0.02/e) |
//! | `table2` | Table 2 | one-mode Γ1..Γ4 | worst factor max(r, 1/r); holds ≤ 2; margin ln(2/f) |
//! | `table2Split` | Table 2 | inertia < 0, velocity > 0, stiffness < 0 dominating | modes meeting all four |
//! | `fig5` | Fig. 5 | c_i2, c_d2, c_k2 < 0; c_i3, c_d3 > 0; c_k3 < 0 | of the 24 signs of modes 1–4, how many |
//! | `fig6` | Fig. 6 | mode 1, λ = 8.27e−3, ξ = 1 multistable at Ω = 0.3623 | eq. (33) has three amplitudes at σ = 0.3623 − ω1: folds on both sides; margin = min(ln(p_max/q), ln(q/p_min)) of `p(a) = a√(C² + 4(Γa² − σ)²)` at its turning points against q = F/ω (no turning points: ln(2|σ|/(√3 C)) − 1 < 0) |
//! | `fig7` | Fig. 7b | fold loci for ξ = 0.2 … 1 nested | eq. (34) on σ ∈ [−0.06, 0.06]: every ξ has folds there and each unstable interval [a_low, a_high] lies in the previous (smaller ξ) one |
//! | `fig9b` | Fig. 9b | a_m/a_n > 10 at λ = 8.27e−3 (Ω ≈ ω1, σ1 = 0, σ2 = −0.018) | the coupled force response (eqs. 43–44) at λ; margin ln(ratio/10) |
//! | `fig11c` | Fig. 11c | λ = 8.27e−3 < λ* (Ω ≈ ω3, σ1 = σ2 = 0: single-mode response) | closed-form λ* of the saturation; margin ln(λ*/8.27e−3) |
//! | `fig11b`, `fig12b` | Figs. 11b, 12b | D, A, C, B inside σ1 ∈ [−0.1, 0.1] at λ = 0.21 (σ2 = 0, −0.018) | the frequency response on [−0.4, 0.4] (eqs. 45–46), the letters' σ1; margin ln(0.1/max|σ1|) (a missing letter: −1) |
//! | `fig6Exact` | Fig. 6 | "very good agreement in most of the range of stable solutions" | on demand: the exact stable FRC (harmonic balance) against eq. (33), share of the stable Ω range within 5 %; holds ≥ 80 % |
//!
//! All asymptotic claims use the full-basis Γ (paper §5) and the modal force of the parameters'
//! load model (`params.lPer`, [`crate::model::load`]).

use crate::api::{internal_resonance, ExcitedMode, InternalOptions};
use crate::api::{fold_loci, primary_resonance, ApiError, Basis, FoldLociOptions, PrimaryOptions};
use crate::calibration::{table1_report, table2_report};
use crate::model::Params;
use crate::perturbation::primary::Modulation;
use serde::Serialize;

/// The paper's load of §5.1 and Figs. 9, 11c.
pub const LAMBDA_PAPER: f64 = 8.27e-3;
/// Ω of Fig. 6e–f (multistable).
pub const OMEGA_MULTISTABLE: f64 = 0.3623;
/// λ of Figs. 11b, 12b.
pub const LAMBDA_HIGH: f64 = 0.21;

/// One claim.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Claim {
    /// Identifier (module table).
    pub id: &'static str,
    /// The paper's table or figure.
    pub figure: &'static str,
    /// The paper's value or statement.
    pub paper: String,
    /// Ours, in words and numbers.
    pub ours: String,
    /// The measured number the claim is judged on (module table); `None` where it could not be
    /// measured (e.g. no branch through λ) or is infinite (a wrong sign of Γ).
    pub value: Option<f64>,
    /// Signed distance to the boundary, ≥ 0 iff it holds (clamped to [−50, 50]; −1 where the
    /// value could not be measured).
    pub margin: f64,
    /// The claim holds for these parameters.
    pub holds: bool,
}

fn claim(id: &'static str, figure: &'static str, paper: impl Into<String>, ours: String, value: f64, margin: f64) -> Claim {
    let margin = if margin.is_nan() || value.is_nan() { -1.0 } else { margin.clamp(-50.0, 50.0) };
    Claim { id, figure, paper: paper.into(), ours, value: Some(value).filter(|v| v.is_finite()), margin, holds: margin >= 0.0 }
}

fn g(v: f64) -> String {
    crate::text::num(v)
}

/// The Fig. 6 multistability margin of eq. (33) at detuning σ (module table).
pub fn multistability_margin(md: &Modulation, sigma: f64) -> f64 {
    let (w, c, f, gm) = (md.omega, md.damping, md.force, md.gamma);
    let disc = 4.0 * sigma * sigma - 3.0 * c * c;
    // turning points u = a² of p(a)² = u(C² + 4(Γu − σ)²) (eq. 34), both positive iff σΓ > 0
    if gm == 0.0 || disc <= 0.0 || sigma * gm <= 0.0 {
        return if c > 0.0 && sigma != 0.0 { (2.0 * sigma.abs() / (3f64.sqrt() * c)).ln().min(0.0) - 1.0 } else { -1.0 };
    }
    let p = |u: f64| (u * (c * c + 4.0 * (gm * u - sigma).powi(2))).sqrt();
    let (u1, u2) = ((4.0 * sigma - disc.sqrt()) / (6.0 * gm), (4.0 * sigma + disc.sqrt()) / (6.0 * gm));
    let (pa, pb) = (p(u1), p(u2));
    let (pmax, pmin) = (pa.max(pb), pa.min(pb));
    let q = f / w;
    (pmax / q).ln().min((q / pmin).ln())
}

/// Evaluates every claim of the module table for `p` (`exact`: also `fig6Exact`, the harmonic
/// balance FRC of mode 1 under the roller loads and under `load: "mode"`, about 0.8 s natively).
pub fn paper_claims(p: &Params, exact: bool) -> Result<Vec<Claim>, ApiError> {
    let mut out = Vec::new();
    let t1 = table1_report(p).map_err(ApiError::from)?;
    out.push(claim(
        "table1",
        "Table 1",
        "ω1..ω8 = 0.376, 0.581, 0.734, 0.96, 1.02, 1.109, 1.163, 1.757 (target: within 2 %)",
        format!("{} (max error {} %)", t1.omega.iter().map(|w| format!("{w:.4}")).collect::<Vec<_>>().join(", "), g(100.0 * t1.max_rel_error)),
        t1.max_rel_error,
        (0.02 / t1.max_rel_error.max(1e-300)).ln(),
    ));
    let t2 = table2_report(p).map_err(ApiError::from)?;
    out.push(claim(
        "table2",
        "Table 2",
        "one-mode Γ1..Γ4 = −8.58e−3, −6.19e−2, −1.08e−1, −8.46e−1 (target: within a factor 2)",
        format!(
            "{} (worst factor {})",
            t2.gamma.iter().map(|s| format!("{:.3e}", s.all)).collect::<Vec<_>>().join(", "),
            if t2.worst_factor.is_finite() { format!("{:.2}", t2.worst_factor) } else { "∞: a wrong sign".into() }
        ),
        t2.worst_factor,
        (2.0 / t2.worst_factor).ln(),
    ));
    let split = t2.split_signs_ok.iter().filter(|&&b| b).count();
    out.push(claim(
        "table2Split",
        "Table 2",
        "inertia < 0, velocity > 0, stiffness < 0 and dominating, modes 1–4",
        format!("{split} of 4 modes"),
        split as f64,
        split as f64 - 4.0,
    ));
    let mut signs = 0;
    let mut wrong = Vec::new();
    for (k, c) in t2.coeffs.iter().enumerate() {
        for (name, v, neg) in [("c_i2", c.ci2, true), ("c_d2", c.cd2, true), ("c_k2", c.ck2, true), ("c_i3", c.ci3, false), ("c_d3", c.cd3, false), ("c_k3", c.ck3, true)] {
            if (v < 0.0) == neg && v != 0.0 {
                signs += 1;
            } else {
                wrong.push(format!("{name} of mode {}", k + 1));
            }
        }
    }
    out.push(claim(
        "fig5",
        "Fig. 5",
        "c_i2, c_d2, c_k2 < 0; c_i3, c_d3 > 0; c_k3 < 0 (modes 1–4)",
        format!("{signs} of 24{}", if wrong.is_empty() { String::new() } else { format!(" (not: {})", wrong.join(", ")) }),
        signs as f64,
        signs as f64 - 24.0,
    ));
    // Fig. 6: eq. (33) at σ = 0.3623 − ω1
    // windows within ±ω1 (the APIs' rule), the paper's otherwise
    let w1 = t1.omega[0];
    let (sw6, sw7) = (0.1f64.min(0.9 * w1), 0.06f64.min(0.9 * w1));
    const P6: &str = "mode 1 at λ = 8.27e−3, ξ = 1: softening, multistable at Ω = 0.3623";
    let pr = primary_resonance(p, &PrimaryOptions { mode: 1, lambda: LAMBDA_PAPER, force_kn: None, profile_mm: None, xi: 1.0, sigma: [-sw6, sw6], n: 400, basis: Basis::Full, outputs: false });
    let pr = match pr {
        Ok(pr) => pr,
        Err(e) => {
            out.push(unevaluated("fig6", "Fig. 6", P6, e));
            return rest(p, out, exact, sw7);
        }
    };
    let md = pr.modulation;
    let s6 = OMEGA_MULTISTABLE - md.omega;
    let m6 = multistability_margin(&md, s6);
    let folds: Vec<String> = pr.folds.iter().map(|f| format!("{:.4}", f.big_omega)).collect();
    out.push(claim(
        "fig6",
        "Fig. 6",
        P6,
        format!(
            "Γ1 = {:.3e}, folds at Ω = {}; {} at 0.3623 (|f1| = {:.3e} per unit λ, C1 = {:.3e})",
            md.gamma,
            if folds.is_empty() { "none".into() } else { folds.join(", ") },
            if m6 >= 0.0 { "multistable" } else { "single-valued" },
            pr.modal_force_per_lambda.abs(),
            md.damping
        ),
        m6,
        m6,
    ));
    rest(p, out, exact, sw7)
}

/// A claim that cannot be evaluated for these parameters (e.g. no 2:1 pair of modes 1 and 3):
/// it does not hold, and `ours` says why (the library's message for the call it needed).
fn unevaluated(id: &'static str, figure: &'static str, paper: impl Into<String>, e: ApiError) -> Claim {
    claim(id, figure, paper, format!("cannot be evaluated for these parameters (the library: {e})"), f64::NAN, -1.0)
}

/// The claims after Fig. 6 (Figs. 7b, 9b, 11b/c, 12b and, with `exact`, the exact FRC).
fn rest(p: &Params, mut out: Vec<Claim>, exact: bool, sw7: f64) -> Result<Vec<Claim>, ApiError> {
    // Fig. 7b: nested fold loci
    let xis = vec![0.2, 0.4, 0.6, 0.8, 1.0];
    const P7: &str = "fold loci for ξ = 0.2, 0.4, …, 1 nested (the unstable region shrinks with damping)";
    match fold_loci(p, &FoldLociOptions { mode: 1, xi: xis.clone(), sigma: [-sw7, sw7], n: 400, basis: Basis::Full }) {
        Ok(fl) => out.push(fig7(&fl, &xis, sw7)),
        Err(e) => out.push(unevaluated("fig7", "Fig. 7b", P7, e)),
    }
    // Fig. 9b: Ω ≈ ω1, σ1 = 0, σ2 = −0.018, force response
    const P9: &str = "a_m/a_n > 10 at λ = 8.27e−3 (Ω ≈ ω1, σ1 = 0, σ2 = −0.018)";
    let f9 = internal_resonance(
        p,
        &InternalOptions { excited: ExcitedMode::M, sigma2: Some(-0.018), sigma1: Some(0.0), lambda: None, lambda_range: [1e-4, 0.1], ..InternalOptions::default() },
    );
    match f9 {
        Ok(f9) => out.push(fig9(&f9)),
        Err(e) => out.push(unevaluated("fig9b", "Fig. 9b", P9, e)),
    }
    // Fig. 11c: λ* at σ1 = σ2 = 0
    const P11: &str = "λ = 8.27e−3 below λ* (Ω ≈ ω3, σ1 = σ2 = 0): single-mode response only";
    let f11 = internal_resonance(
        p,
        &InternalOptions { excited: ExcitedMode::N, sigma2: Some(0.0), sigma1: Some(0.0), lambda: None, lambda_range: [1e-6, 1.0], max_steps: 20000, ..InternalOptions::default() },
    );
    match f11 {
        Ok(f11) => {
            let ls = f11.saturation.as_ref().map_or(f64::NAN, |s| s.lambda_star);
            out.push(claim("fig11c", "Fig. 11c", P11, format!("λ* = {} ({} × 8.27e−3)", g(ls), g(ls / LAMBDA_PAPER)), ls, (ls / LAMBDA_PAPER).ln()));
        }
        Err(e) => out.push(unevaluated("fig11c", "Fig. 11c", P11, e)),
    }
    for (id, fig, s2) in [("fig11b", "Fig. 11b", 0.0), ("fig12b", "Fig. 12b", -0.018)] {
        let paper = format!("D, A, C, B inside σ1 ∈ [−0.1, 0.1] at λ = 0.21 (σ2 = {})", if s2 == 0.0 { "0" } else { "−0.018" });
        let r = internal_resonance(
            p,
            &InternalOptions { excited: ExcitedMode::N, sigma2: Some(s2), sigma1: None, lambda: Some(LAMBDA_HIGH), sigma1_range: [-0.4, 0.4], max_steps: 20000, ..InternalOptions::default() },
        );
        let r = match r {
            Ok(r) => r,
            Err(e) => {
                out.push(unevaluated(id, fig, paper, e));
                continue;
            }
        };
        let prime = if s2 != 0.0 { "′" } else { "" };
        let mut found = Vec::new();
        let mut worst: f64 = 0.0;
        let mut missing = Vec::new();
        for l in ["D", "A", "C", "B"] {
            let name = format!("{l}{prime}");
            match r.special_points.iter().find(|sp| sp.paper_label.as_deref() == Some(name.as_str())) {
                Some(sp) => {
                    worst = worst.max(sp.param.abs());
                    found.push(format!("{name} {:+.4}", sp.param));
                }
                None => missing.push(name),
            }
        }
        let margin = if missing.is_empty() { (0.1 / worst.max(1e-300)).ln() } else { -1.0 };
        out.push(claim(
            id,
            fig,
            paper,
            format!("σ1: {}{}", found.join(", "), if missing.is_empty() { String::new() } else { format!("; not found on [−0.4, 0.4]: {}", missing.join(", ")) }),
            worst,
            margin,
        ));
    }
    if exact {
        out.push(match exact_agreement(p) {
            Ok(c) => c,
            Err(e) => unevaluated("fig6Exact", "Fig. 6", "time integration and the asymptotics in very good agreement in most of the range of stable solutions", e),
        });
    }
    Ok(out)
}

fn fig7(fl: &crate::api::FoldLociResult, xis: &[f64], sw7: f64) -> Claim {
    let mut nested = true;
    let mut empty = Vec::new();
    for (k, l) in fl.loci.iter().enumerate() {
        if l.sigma.is_empty() {
            empty.push(format!("{}", xis[k]));
            nested = false;
        }
        if k > 0 {
            let prev = &fl.loci[k - 1];
            for (i, s) in l.sigma.iter().enumerate() {
                match prev.sigma.iter().position(|t| t == s) {
                    Some(j) if prev.a_low[j] <= l.a_low[i] * (1.0 + 1e-12) && l.a_high[i] <= prev.a_high[j] * (1.0 + 1e-12) => {}
                    _ => nested = false,
                }
            }
        }
    }
    let cusp = fl.loci.last().map_or(f64::NAN, |l| l.cusp_sigma);
    claim(
        "fig7",
        "Fig. 7b",
        "fold loci for ξ = 0.2, 0.4, …, 1 nested (the unstable region shrinks with damping)",
        format!(
            "{}{}; cusp of ξ = 1 at σ = {:.3e}",
            if nested { "nested" } else { "not nested" },
            if empty.is_empty() { String::new() } else { format!(" (no folds within σ ∈ [−{sw7}, {sw7}] for ξ = {})", empty.join(", ")) },
            cusp
        ),
        if nested { 1.0 } else { 0.0 },
        if nested { 0.0 } else { -1.0 },
    )
}

fn fig9(f9: &crate::api::InternalResult) -> Claim {
    let ratio = f9
        .branches
        .iter()
        .find_map(|b| {
            let k = b.param.windows(2).position(|w| (w[0] - LAMBDA_PAPER) * (w[1] - LAMBDA_PAPER) <= 0.0)?;
            let (l0, l1) = (b.param[k].ln(), b.param[k + 1].ln());
            let t = if l1 != l0 { (LAMBDA_PAPER.ln() - l0) / (l1 - l0) } else { 0.0 };
            let am = b.am[k] + t * (b.am[k + 1] - b.am[k]);
            let an = b.an[k] + t * (b.an[k + 1] - b.an[k]);
            Some(am / an)
        })
        .unwrap_or(f64::NAN);
    claim("fig9b", "Fig. 9b", "a_m/a_n > 10 at λ = 8.27e−3 (Ω ≈ ω1, σ1 = 0, σ2 = −0.018)", format!("a_m/a_n = {}", g(ratio)), ratio, (ratio / 10.0).ln())
}

/// `fig6Exact`: the exact stable FRC of mode 1 (harmonic balance, λ = 8.27e−3, Ω ∈ [0.30, 0.40],
/// the parameters' roller loads) against eq. (33): the share of the stable exact branch's Ω
/// range where they agree within 5 %.
pub fn exact_agreement(p: &Params) -> Result<Claim, ApiError> {
    use crate::api::SweepLoad;
    let (share, c) = agreement(p, SweepLoad::Rollers)?;
    // the same with mode 1 forced alone (`load: "mode"`): what the perturbation method itself misses
    let (share_mode, _) = agreement(p, SweepLoad::Mode)?;
    let ex: Vec<String> = c.exceeds.iter().map(|e| format!("[{:.4}, {:.4}]", e[0], e[1])).collect();
    Ok(claim(
        "fig6Exact",
        "Fig. 6",
        "time integration and the asymptotics in very good agreement in most of the range of stable solutions (our bar: within 5 % on 80 % of the stable range, Ω ∈ [0.30, 0.40])",
        format!(
            "exact stable FRC within 5 % of eq. (33) on {:.0} % of its Ω range (max {:.1} %){}; with mode 1 forced alone (load \"mode\") {:.0} %",
            100.0 * share,
            100.0 * c.max_abs_difference,
            if ex.is_empty() { String::new() } else { format!("; beyond 5 % on {}", ex.join(", ")) },
            100.0 * share_mode
        ),
        share,
        (share / 0.8).ln(),
    ))
}

/// Share of the exact stable Ω range of mode 1's FRC (λ = 8.27e−3, Ω ∈ [0.30, 0.40]) where eq.
/// (33) is within 5 % of it, under `load`: each compared point counts for half the Ω distance to
/// its neighbours, at most 0.002 each side (a step across an unstable stretch counts no more).
///
/// The claim is about the paper's equations, whose asymptotics (eq. 33) are bilateral and know
/// no end stops: the exact FRC is computed under the bilateral law without stops whatever
/// `params.contact` and `params.stops` say (another law would compare a different model with
/// eq. 33, at many times the cost: fuzz cases 4071 and 3328 of seed 20251215 took 197 s and
/// over 30 s).
fn agreement(p: &Params, load: crate::api::SweepLoad) -> Result<(f64, crate::api::Comparison), ApiError> {
    use crate::api::{periodic_response, PeriodicOptions};
    let p = &Params { contact: crate::model::params::ContactLaw::Bilateral, stops: crate::model::params::Stops::off(), ..p.clone() };
    // the stable stretches only (undecided points are left out of the comparison): the coarser
    // monodromy levels 64/128 with refinement to 256 suffice and keep the check at the cost it
    // had before the two-level verdicts (issue 20)
    let o = PeriodicOptions { subharmonic: 1, outputs: false, multipliers: false, convergence: false, compare: true, tolerance: 0.05, load, stability_steps: 64, stability_max_steps: 256, ..PeriodicOptions::default() };
    let r = periodic_response(p, &o, &mut |_| true)?;
    let c = r.comparison.ok_or_else(|| ApiError::option("options", "no comparison"))?;
    let w = &c.big_omega;
    let (mut total, mut bad) = (0.0, 0.0);
    for i in 0..w.len() {
        let lo = if i > 0 { 0.5 * (w[i] - w[i - 1]).abs() } else { 0.0 };
        let hi = if i + 1 < w.len() { 0.5 * (w[i + 1] - w[i]).abs() } else { 0.0 };
        let len = lo.min(0.002) + hi.min(0.002);
        total += len;
        if c.relative_difference[i].is_none_or(|d| d.abs() > 0.05) {
            bad += len;
        }
    }
    Ok((if total > 0.0 { 1.0 - bad / total } else { 0.0 }, c))
}

/// Number of residuals of [`claim_residuals`].
pub const CLAIM_RESIDUALS: usize = 5;

/// The figure claims of issue 14 (this module) as hinge residuals for the fit, weight `w`:
/// `w · max(0, t − margin)` for Fig. 6 (multistable at Ω = 0.3623), Fig. 9b (a_m/a_n > 10),
/// Fig. 11c (λ* > 8.27e−3 with the margin t = ln 1.5), Figs. 11b and 12b (the letters inside
/// σ1 ∈ [−0.1, 0.1]); t = 0 for the others. A claim that cannot be evaluated counts −1.
pub fn claim_residuals(p: &Params, w: f64) -> Vec<f64> {
    let targets = [("fig6", 0.0), ("fig9b", 0.0), ("fig11c", 1.5f64.ln()), ("fig11b", 0.0), ("fig12b", 0.0)];
    match paper_claims(p, false) {
        Ok(c) => targets
            .iter()
            .map(|(id, t)| {
                let m = c.iter().find(|c| c.id == *id).map_or(-1.0, |c| c.margin);
                w * (t - m).max(0.0)
            })
            .collect(),
        Err(_) => vec![w * 2.0; CLAIM_RESIDUALS],
    }
}
