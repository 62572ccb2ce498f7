//! `primaryResonance(params, options)`: the FRC of one mode from the modulation equations
//! (31)–(33) with folds and stability, the output amplitudes of P8, A2, B1, C (Fig. 6a–d) and
//! the roller loads along it.

use super::checks::{check_force, check_load, check_mode, default_basis, default_frc_n, default_lambda, default_window, one, one_f, prepare, sigma_window, yes, Basis, ModeData};
use super::error::ApiError;
use super::loads;
use crate::model::{Params, System};
use crate::perturbation::primary::{FrcPoint, Modulation};
use serde::{Deserialize, Serialize};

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
    /// Force amplitude per roller F [kN] instead of `lambda` (issue 25: λ = F/f_c with
    /// f_c = EI_hb/L_hb², `src/api/excitation.rs`), in [1e−6, 1e5]; absent: `lambda`.
    #[serde(default)]
    pub force_kn: Option<f64>,
    /// Rope-profile amplitude δ [mm]: refused by this call (the asymptotic theory takes the
    /// roller loads as external forces; `src/api/excitation.rs`); use periodicResponse or
    /// timeSweep.
    #[serde(default)]
    pub profile_mm: Option<f64>,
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

/// Peak |u·e2| over one period of P8, A2, B1, C for x(τ) = aψ cos τ + a²/2 X21 cos 2τ + a²/4 X22,
/// through the exact kinematics (only the seven angles and the beam tip enter): 32 samples per
/// period, the largest refined by a parabola through it and its neighbours
/// ([`crate::loads::periodic_abs_peak`]).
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
    u.each_ref().map(|u| crate::loads::periodic_abs_peak(u))
}

/// `primaryResonance(params, { mode, lambda, xi, sigma, n, basis, outputs })`.
pub fn primary_resonance(p: &Params, o: &PrimaryOptions) -> Result<PrimaryResult, ApiError> {
    let ex = super::excitation::resolve(p, o.lambda, o.force_kn, o.profile_mm, Some("the asymptotic theory takes the roller loads as external forces"))?;
    let o = &PrimaryOptions { lambda: ex.lambda, force_kn: None, profile_mm: None, ..o.clone() };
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
