//! Floquet stability of a periodic orbit: the monodromy matrix by the generalized-α
//! discretization of the variational equations, and Hill's method with the selection of the
//! physically meaningful exponents.
//!
//! **Variational equations.** About the orbit x*(t) of period T_b, a perturbation obeys
//! `M(t) δẍ + C(t) δẋ + K(t) δx = 0` with `M = ∂r/∂ẍ`, `C = ∂r/∂ẋ`, `K = ∂r/∂x` of the exact
//! equations, here `x = (q, y)`:
//! `M = [[A_a, B_a Pᵀ], [P C_a, M_y]]`, `C = [[A_v, B_v Pᵀ], [P C_v, C_y]]`,
//! `K = [[A_x, B_x Pᵀ], [P C_x, K_y]]` (the blocks of [`super::model::LocalOut`] at the orbit).
//! Floquet: the monodromy matrix Φ maps (δx, δẋ)(0) to (δx, δẋ)(T_b); the orbit is
//! asymptotically stable if every multiplier (eigenvalue of Φ) has |ρ| < 1 (Nayfeh &
//! Balachandran, *Applied Nonlinear Dynamics*, 1995, §3.3; Seydel 2010, §7.1).
//!
//! **Monodromy** ([`monodromy`]): the 2N columns of Φ are integrated over one period with the
//! generalized-α scheme of [`crate::integrator::generalized_alpha`] (Chung & Hulbert 1993, in
//! the Arnold–Brüls form), linear here: per step
//! `(M + γ'C + β'K)(t_{n+1}) δẍ_{n+1} = −(C δv̂ + K δx̂)(t_{n+1})` with the predictors
//! `δx̂ = x_n + h v_n + h²(½−β) a_n + h²β â`, `δv̂ = v_n + h(1−γ) a_n + hγ â`,
//! `â = (α_f δẍ_n − α_m a_n)/(1 − α_m)`. No eigenvalue selection is needed; the
//! discretization's period error is O((ωh)²) (8.5e−4 at 64 steps per period of a mode, its
//! amplitude error 6e−7 for ρ∞ = 0.8) and the high contact and cable modes are damped to
//! multipliers ≈ 0: check by step halving (tested).
//!
//! **Accuracy and the verdict** ([`floquet`]): the multipliers of the resolved modes converge
//! as O(h²) (measured near 2ω1: max|ρ| off by 7.5e−2 at 64 steps, 1.8e−2 at 128, 4.6e−3 at
//! 256, 1.1e−3 at 512), but the critical multiplier of a nearby bifurcation only from about
//! 256 steps per period of Ω (at the period doubling Ω = 0.7488 it lies below 0.9948 at 128
//! steps, at 0.9984 at 256 and 0.99998 at 2048), so the default levels are 128 and 256 per
//! period of Ω. Each orbit's monodromy is computed at two resolutions n and 2n; the
//! multipliers reported are the finer ones, and the error of max|ρ| is `e = 3 |Δ|`, Δ the
//! largest difference between the k-th largest moduli of the two levels among those ≥ 0.95 at
//! either level (the critical multiplier of a nearby bifurcation may sit under the largest and
//! converge more slowly): if the errors of successive levels
//! shrink by a ratio r (4 for O(h²) once asymptotic), the finer one's is Δ/(r − 1), so 3|Δ|
//! covers r ≥ 4/3 (measured between 64 and 128 steps: r ≥ 1.4 at Ω = 0.7448, 4 elsewhere);
//! it is conservative by 9 in the asymptotic range. The verdict is *unstable* if
//! max|ρ| > 1 + e, *stable* if max|ρ| < 1 − e, *undecided* otherwise; while undecided at a
//! distance d = |max|ρ| − 1|, the steps are doubled again if the O(h²) error e/4^j can fall
//! below d within the cap (at a bifurcation point itself, d ≈ 0, it cannot, and the point is
//! not refined in vain).
//!
//! What the verdict covers: the moduli are compared level to level largest first (moduli, not
//! positions: the phases of partly resolved modes move by O(1) between levels). The stiff
//! contact and cable modes with more than about n/16 oscillations per base period are damped
//! by the scheme (|R(ωh)| < 1), not resolved: their moduli grow with the steps toward the
//! physical ones (at Ω = 0.735 the 60th modulus is 0.003 at 64 steps, 0.16 at 512, 0.86 at
//! 2048, while the largest, 0.99450, a low mode's, is converged to 1e−6 at 128). Their count
//! (moduli ≥ 1/2 at either level that moved by more than 0.05) is reported as `unresolved`;
//! the verdict is that of the resolved modes. Richardson extrapolation of Φ itself is not used:
//! the partly resolved modes come out of `(4Φ₂ₙ − Φₙ)/3` with spurious multipliers up to 5/3
//! larger (measured: +0.3 on max|ρ| near Ω = 0.72).
//!
//! **The determinant count** ([`count_conflict`]): `det(I − Φ) = Π (1 − ρ)` has the sign
//! `(−1)^r`, r the number of real multipliers beyond +1 (a complex pair gives |1 − ρ|² > 0, a
//! real multiplier below +1 a positive factor). The harmonic-balance Jacobian ∂R/∂Q is the
//! Hill matrix of the truncated variational equations, and its determinant has the sign of
//! det(I − Φ): both vanish where a real multiplier passes +1 (a fold, a branch point; a
//! multiplier through −1 changes neither), and both are positive at small amplitude (each
//! harmonic block k ≥ 1 of a damped linear system has the determinant
//! |det(K − k²Ω²M + ikΩC)|² > 0, the mean block det K > 0, and the condensed subsystem's
//! blocks divide out with the same signs). Measured: the signs agree at every point with no
//! multiplier within 0.05 of +1 on the default exact FRC (109 points) and on the Duffing
//! branches at H = 1 and 7 (`examples/count_sign_probe.rs`). The two counts are of different
//! approximations, though: the monodromy is that of the exact variational equations about the
//! harmonic-balance orbit, the determinant that of the truncated ones at the same orbit, and
//! near a fold they can disagree: there the critical real multiplier has just split off a
//! complex pair (the pair's modulus is √(ρ₁ρ₂)), and near that collision the multipliers
//! move as the square root of a perturbation of the orbit, so the orbit's truncation error
//! moves the monodromy's fold off the harmonic balance's. Measured on the default exact FRC
//! (H = 7, `examples/fold_verdict_probe.rs`): the two points before the lower fold (LP test
//! −0.067, −0.015) have a complex pair of modulus 0.9925 as their largest multipliers at 256
//! to 16384 steps (converged in the steps: no refinement changes it), while the determinant
//! says one real multiplier beyond +1 (Hill's method at H = 7: 1.0174, 1.0060). With H = 15
//! the harmonic-balance fold moves from Ω = 0.3490637 to 0.3490319 (0.3490319 at H = 11), and
//! the monodromy about the H = 15 orbit has a real multiplier 1.0131 at LP test −0.045 and
//! 0.99971 at the fold: the two points are on the unstable middle branch, which the monodromy
//! about their H = 7 orbits does not show. So along a branch, where the multipliers' count
//! contradicts the sign of the determinant, they are refined to the step cap (`max_steps`),
//! and if they still contradict it the point is *undecided* ([`Floquet::conflict`]): neither
//! count is trustworthy there without more harmonics. (Unless a complex or negative
//! multiplier lies beyond 1 + e: the point is unstable whatever its real positive ones.)
//!
//! **Hill's method** ([`hill_exponents`]): with `δx = e^{μt} Σ_{k=−H..H} p_k e^{ikω_b t}` and the
//! complex Fourier coefficients M̂_m, Ĉ_m, K̂_m of the matrices, the harmonic rows give the
//! quadratic eigenproblem `Σ_k [(μ + ikω)² M̂_{j−k} + (μ + ikω) Ĉ_{j−k} + K̂_{j−k}] p_k = 0`
//! (Lazarus & Thomas, C. R. Mécanique 338 (2010) 510; Krack & Gross 2019, §5.2), linearized to
//! size 2N(2H+1). Each exponent appears with its copies μ + imω_b (same multiplier
//! `e^{μT}`); of the 2N(2H+1) eigenvalues the 2N physical ones are taken as those whose
//! eigenvector is most centred on harmonic 0: weighted mean harmonic `k̄ = Σ k |p_k|²/Σ |p_k|²`
//! smallest in |k̄| (the symmetry criterion of Lazarus & Thomas; the truncation's spurious
//! eigenvalues sit at the edges k = ±H, and |Im μ| alone misassigns near the strip's edges,
//! BifurcationKit.jl issues 176, 343). Dense and O((N(2H+1))³): for tests and small systems.

use super::basis::eval_coefficients;
use super::model::{HbModel, LocalIn, LocalOut};
use nalgebra::{Complex, DMatrix};

/// Linearized matrices of the full system at one instant of the orbit.
pub struct Linearized {
    /// M, C, K (N × N, N = n_q + n_y).
    pub m: DMatrix<f64>,
    /// C.
    pub c: DMatrix<f64>,
    /// K.
    pub k: DMatrix<f64>,
}

/// A periodic orbit in the form the stability methods need: the coefficients of q and u, the
/// harmonic basis they refer to, Ω, λ and ν.
pub struct OrbitView<'a> {
    /// Harmonics of ω_b: coefficient slots [c0, a1, b1, …].
    pub h: usize,
    /// Coefficients of q (slots × n_q).
    pub q: &'a [f64],
    /// Coefficients of u (slots × n_u).
    pub u: &'a [f64],
    /// Ω.
    pub big_omega: f64,
    /// λ.
    pub lambda: f64,
    /// ν (ω_b = Ω/ν).
    pub nu: usize,
}

/// The model's local blocks (into `out`) at time t on the orbit.
pub fn local_at<M: HbModel + ?Sized>(model: &M, orb: &OrbitView, t: f64, out: &mut LocalOut) {
    let (nq, ni) = (model.nq(), model.nu());
    let w = orb.big_omega / orb.nu as f64;
    let tau = w * t;
    let mut q = [vec![0.0; nq], vec![0.0; nq], vec![0.0; nq]];
    let mut u = [vec![0.0; ni], vec![0.0; ni], vec![0.0; ni]];
    for d in 0..3 {
        eval_coefficients(orb.h, orb.q, nq, tau, d, &mut q[d]);
        eval_coefficients(orb.h, orb.u, ni, tau, d, &mut u[d]);
        let f = w.powi(d as i32);
        q[d].iter_mut().for_each(|v| *v *= f);
        u[d].iter_mut().for_each(|v| *v *= f);
    }
    let ph = orb.big_omega * t;
    let inp = LocalIn { q: &q[0], qd: &q[1], qdd: &q[2], u: &u[0], ud: &u[1], udd: &u[2], cos: ph.cos(), sin: ph.sin(), lambda: orb.lambda };
    model.local(&inp, out, true);
}

/// The full linearized M, C, K at time t on the orbit.
pub fn linearized<M: HbModel + ?Sized>(model: &M, orb: &OrbitView, t: f64, out: &mut LocalOut) -> Linearized {
    let (nq, ni) = (model.nq(), model.nu());
    let lin = model.linear();
    let ny = lin.ny();
    let nf = nq + ny;
    local_at(model, orb, t, out);
    let mut mats = [DMatrix::zeros(nf, nf), DMatrix::zeros(nf, nf), DMatrix::zeros(nf, nf)];
    // derivative order d: 0 → K, 1 → C, 2 → M
    for d in 0..3 {
        let mt = &mut mats[d];
        for i in 0..nq {
            for j in 0..nq {
                mt[(i, j)] = out.dr_dq[d][i * nq + j];
            }
        }
        if ny > 0 {
            // B Pᵀ (n_q × n_y) and P C (n_y × n_q)
            let b = DMatrix::from_row_slice(nq, ni, &out.dr_du[d]);
            let c = DMatrix::from_row_slice(ni, nq, &out.dn_dq[d]);
            let bp = &b * lin.p.transpose();
            let pc = &lin.p * &c;
            mt.view_mut((0, nq), (nq, ny)).copy_from(&bp);
            mt.view_mut((nq, 0), (ny, nq)).copy_from(&pc);
            let yy = match d {
                0 => &lin.k,
                1 => &lin.c,
                _ => &lin.m,
            };
            mt.view_mut((nq, nq), (ny, ny)).copy_from(yy);
        }
    }
    let [k, c, m] = mats;
    Linearized { m, c, k }
}

/// Settings of the monodromy integration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MonodromyOptions {
    /// Steps per base period of one monodromy ([`monodromy`]); for [`floquet`], of the coarser
    /// of its two levels.
    pub steps: usize,
    /// ρ∞ of generalized-α.
    pub rho_inf: f64,
    /// [`floquet`]: largest steps per base period of the finest level while a multiplier is
    /// within its error of the unit circle (at least 2 `steps`).
    pub max_steps: usize,
    /// Along a branch ([`super::branch::continue_branch`]): the most consecutive accepted
    /// points whose monodromy may be skipped where the verdict cannot change
    /// ([`super::schedule`]); 0 (default): every point computed.
    pub skip: usize,
}

impl Default for MonodromyOptions {
    fn default() -> Self {
        MonodromyOptions { steps: 128, rho_inf: 0.8, max_steps: 1024, skip: 0 }
    }
}

/// Floquet multipliers with their error estimate and verdict (module doc, "Accuracy").
#[derive(Clone, Debug, PartialEq)]
pub struct Floquet {
    /// Multipliers of the finest level.
    pub multipliers: Vec<Complex<f64>>,
    /// Largest |ρ| of the finest level.
    pub max_abs: f64,
    /// Estimated error of `max_abs` (and of every modulus ≥ 0.95): 3 × the largest difference
    /// of the k-th largest moduli ≥ 0.95 of the two finest levels (module doc).
    pub error: f64,
    /// Moduli ≥ 1/2 (at either of the two finest levels) that moved by more than 0.05 between
    /// them: modes the time discretization damps, not resolved (module doc).
    pub unresolved: usize,
    /// Steps per base period of the finest level.
    pub steps: usize,
    /// Monodromy integrations made (levels).
    pub levels: usize,
    /// Multipliers of the second level (2 `steps` of the options), the same resolution at every
    /// point of a branch, for test functions that must be continuous along it (NS).
    pub base: Vec<Complex<f64>>,
    /// The determinant count disagrees with these multipliers, or they are those of a located
    /// fold or branch point (module doc, "The determinant count"; set along a branch by
    /// [`super::branch::continue_branch`], false elsewhere): the verdict is undecided unless a
    /// complex or negative multiplier lies beyond 1 + `error`.
    pub conflict: bool,
}

/// Stability verdict of a periodic orbit from its multipliers and their error.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "camelCase")]
pub enum Verdict {
    /// max|ρ| < 1 − error.
    Stable,
    /// max|ρ| > 1 + error.
    Unstable,
    /// max|ρ| within its error of 1 (a bifurcation point, or the step cap), or the
    /// multipliers' count of real ones beyond +1 contradicts the harmonic-balance determinant
    /// (module doc, "The determinant count").
    Undecided,
}

impl Floquet {
    /// The verdict (module doc). Where the determinant count disagrees (`conflict`), the real
    /// multipliers beyond 0 are in doubt: unstable if another multiplier (complex or negative)
    /// lies beyond 1 + error, else undecided.
    pub fn verdict(&self) -> Verdict {
        if self.conflict {
            let other = self.multipliers.iter().any(|r| !(r.im == 0.0 && r.re > 0.0) && r.norm() > 1.0 + self.error);
            if other {
                Verdict::Unstable
            } else {
                Verdict::Undecided
            }
        } else if self.max_abs > 1.0 + self.error {
            Verdict::Unstable
        } else if self.max_abs < 1.0 - self.error {
            Verdict::Stable
        } else {
            Verdict::Undecided
        }
    }
}

/// Whether the multipliers have an odd number of real ones beyond +1 (`det(I − Φ) < 0`,
/// module doc, "The determinant count").
pub fn odd_beyond_one(mult: &[Complex<f64>]) -> bool {
    mult.iter().filter(|r| r.im == 0.0 && r.re > 1.0).count() % 2 == 1
}

/// Whether the sign `det_sign` of det ∂R/∂Q of the harmonic balance at the orbit contradicts
/// the count of the multipliers' real ones beyond +1 (module doc, "The determinant count");
/// a zero or non-finite `det_sign` (no determinant, or a singular Jacobian: a fold itself)
/// contradicts nothing.
pub fn count_conflict(mult: &[Complex<f64>], det_sign: f64) -> bool {
    det_sign != 0.0 && det_sign.is_finite() && (det_sign < 0.0) != odd_beyond_one(mult)
}

/// Compare two levels (module doc): the largest modulus of `fine`, the largest difference of
/// the k-th largest moduli ≥ 0.95 (at either level), and the number of moduli ≥ 1/2 (at either
/// level) that moved by more than 0.05.
fn compare_levels(fine: &[Complex<f64>], coarse: &[Complex<f64>]) -> (f64, f64, usize) {
    let sorted = |v: &[Complex<f64>]| {
        let mut m: Vec<f64> = v.iter().map(|r| r.norm()).collect();
        m.sort_by(|a, b| b.total_cmp(a));
        m
    };
    let (f, c) = (sorted(fine), sorted(coarse));
    let delta = f.iter().zip(&c).take_while(|(a, b)| a.max(**b) >= 0.95).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    let unresolved = f.iter().zip(&c).take_while(|(a, b)| a.max(**b) >= 0.5).filter(|(a, b)| (*a - *b).abs() > 0.05).count();
    (f.first().copied().unwrap_or(0.0), delta, unresolved)
}

/// The multipliers of one monodromy level: `steps` per base period, the rest of `o`.
pub fn level_multipliers<M: HbModel + ?Sized>(model: &M, orb: &OrbitView, o: &MonodromyOptions, steps: usize) -> Option<Vec<Complex<f64>>> {
    eigenvalues(&monodromy(model, orb, &MonodromyOptions { steps, ..*o })?)
}

/// Multipliers of the orbit with their error (module doc, "Accuracy"): monodromies at
/// `o.steps` and `2 o.steps` steps per base period, then, while a multiplier lies within the
/// error e of the unit circle at a distance d, doubled again if the O(h²) error `e/4^k` falls
/// below d within the cap `o.max_steps` (so a point on a bifurcation, d ≈ 0, is not refined in
/// vain). `tick()` is called after each level (progress; returning false stops the
/// refinement). None if an integration or an eigenvalue computation fails.
pub fn floquet<M: HbModel + ?Sized>(model: &M, orb: &OrbitView, o: &MonodromyOptions, tick: &mut dyn FnMut() -> bool) -> Option<Floquet> {
    floquet_to(model, orb, o, 0, tick)
}

/// [`floquet`], refined at least until the finest level has `min_steps` steps (within the cap):
/// to confirm a crossing of the unit circle found at the base level.
pub fn floquet_to<M: HbModel + ?Sized>(model: &M, orb: &OrbitView, o: &MonodromyOptions, min_steps: usize, tick: &mut dyn FnMut() -> bool) -> Option<Floquet> {
    floquet_with_breaks(model, orb, o, min_steps, &[], tick)
}

/// [`floquet_to`] with every level's step grid cut at the instants `breaks`
/// ([`monodromy_with_breaks`]: the switching instants of a one-sided contact,
/// [`super::unilateral::switching_instants`]); `breaks` empty: [`floquet_to`] itself.
pub fn floquet_with_breaks<M: HbModel + ?Sized>(model: &M, orb: &OrbitView, o: &MonodromyOptions, min_steps: usize, breaks: &[f64], tick: &mut dyn FnMut() -> bool) -> Option<Floquet> {
    let n0 = o.steps.max(4);
    let cap = o.max_steps.max(2 * n0);
    let level = |n: usize| eigenvalues(&monodromy_with_breaks(model, orb, &MonodromyOptions { steps: n, ..*o }, breaks)?);
    let mut coarse = level(n0)?;
    let mut go = tick();
    let mut n = 2 * n0;
    let mut fine = level(n)?;
    let base = fine.clone();
    let mut levels = 2;
    loop {
        let (max_abs, delta, unresolved) = compare_levels(&fine, &coarse);
        let error = 3.0 * delta;
        let f = Floquet { multipliers: fine, max_abs, error, unresolved, steps: n, levels, base: base.clone(), conflict: false };
        go = go && tick();
        // levels k that would bring the error e/4^k below d (the cap bounds the loop: n doubles)
        let d = (max_abs - 1.0).abs();
        let worth = (n < min_steps && 2 * n <= cap)
            || f.verdict() == Verdict::Undecided && {
                let k = if d > 0.0 { (error / d).log(4.0).ceil().max(1.0) } else { f64::INFINITY };
                k <= 12.0 && n.saturating_mul(1usize << k as usize) <= cap
            };
        if !go || !worth {
            return Some(f);
        }
        n *= 2;
        coarse = f.multipliers;
        fine = level(n)?;
        levels += 1;
    }
}

/// The monodromy matrix Φ (2N × 2N, state (δx, δẋ)) of the orbit over its base period, by the
/// linear generalized-α scheme (module doc). None if an iteration matrix is singular.
///
/// Each step solves `S δẍ = r` for the 2N columns at once through the structure of S: its
/// subsystem block `D = M_y + γ'C_y + β'K_y` is constant (D⁻¹, `D⁻¹P` and `Z = PᵀD⁻¹P` are
/// formed once), so with the time-varying blocks `A_S`, `B_S`, `C_S` of the nonlinear rows and
/// interface, `Σ = A_S − B_S Z C_S` (n_q × n_q) and
/// `Y = D⁻¹ r₂`, `δ₁ = Σ⁻¹ (r₁ − B_S Pᵀ Y)`, `δ₂ = Y − D⁻¹P (C_S δ₁)` (matrix products).
pub fn monodromy<M: HbModel + ?Sized>(model: &M, orb: &OrbitView, o: &MonodromyOptions) -> Option<DMatrix<f64>> {
    monodromy_with_breaks(model, orb, o, &[])
}

/// The step constants of generalized-α for a step h, and the subsystem products that depend
/// on it ([`monodromy`]).
struct StepConsts {
    h: f64,
    bp: f64,
    gp: f64,
    c: [f64; 6],
    g: DMatrix<f64>,
    dinv_p: DMatrix<f64>,
    ptg: DMatrix<f64>,
    zs: DMatrix<f64>,
}

/// [`monodromy`] on a step grid cut at the instants `breaks` ∈ (0, T_b) (at most 64 are used):
/// the uniform steps that contain a break are split there, the step ending at a break takes
/// the blocks' left limit (at `t − 1e−9 h`), and the scheme restarts after it from the
/// consistent acceleration of the right limit, `M₊ δẍ = −(C₊ δẋ + K₊ δx)`, as at t = 0. For
/// blocks that jump at the breaks (the slope of a clipped force at lift-off and landing) no
/// step then integrates across a jump: the O(h) error of a step across it (the jump of K
/// times the fraction of the step on the wrong side) becomes the O(h²) of the scheme. The
/// state (δx, δẋ) is carried through unchanged: the saltation matrix is the identity for a
/// force continuous at the switch ([`super::piecewise_rk`]). With no breaks it is
/// [`monodromy`] operation for operation.
pub fn monodromy_with_breaks<M: HbModel + ?Sized>(model: &M, orb: &OrbitView, o: &MonodromyOptions, breaks: &[f64]) -> Option<DMatrix<f64>> {
    let lin = model.linear();
    let (nq, ny, ni) = (model.nq(), lin.ny(), model.nu());
    let nf = nq + ny;
    let nc = 2 * nf;
    let w = orb.big_omega / orb.nu as f64;
    let period = 2.0 * std::f64::consts::PI / w;
    let steps = o.steps.max(4);
    let h = period / steps as f64;
    let rho = o.rho_inf.clamp(0.0, 1.0);
    let am = (2.0 * rho - 1.0) / (rho + 1.0);
    let af = rho / (rho + 1.0);
    let gamma = 0.5 + af - am;
    let beta = 0.25 * (gamma + 0.5) * (gamma + 0.5);
    let cf = (1.0 - af) / (1.0 - am);
    // constant subsystem block D and the products the steps need (module doc):
    // G = D⁻¹[K_y, C_y], D⁻¹P, PᵀG, Z = PᵀD⁻¹P
    let consts = |h: f64| -> Option<StepConsts> {
        let (bp, gp) = (h * h * beta * cf, h * gamma * cf);
        let (g, dinv_p, ptg, zs) = if ny > 0 {
            let d = &lin.m + &lin.c * gp + &lin.k * bp;
            let dinv = d.lu().try_inverse()?;
            let mut kc = DMatrix::zeros(ny, 2 * ny);
            kc.columns_mut(0, ny).copy_from(&lin.k);
            kc.columns_mut(ny, ny).copy_from(&lin.c);
            let g = &dinv * kc;
            let dinv_p = &dinv * &lin.p;
            let ptg = lin.p.transpose() * &g;
            let zs = lin.p.transpose() * &dinv_p;
            (g, dinv_p, ptg, zs)
        } else {
            (DMatrix::zeros(0, 0), DMatrix::zeros(0, ni), DMatrix::zeros(ni, 0), DMatrix::zeros(ni, ni))
        };
        let (c_aux_x, c_acc_x) = (h * h * (0.5 - beta) - h * h * beta * am / (1.0 - am), h * h * beta * af / (1.0 - am));
        let (c_aux_v, c_acc_v) = (h * (1.0 - gamma) - h * gamma * am / (1.0 - am), h * gamma * af / (1.0 - am));
        let (c_aux_a, c_acc_a) = (-am / (1.0 - am), af / (1.0 - am));
        Some(StepConsts { h, bp, gp, c: [c_aux_x, c_acc_x, c_aux_v, c_acc_v, c_aux_a, c_acc_a], g, dinv_p, ptg, zs })
    };
    let uniform = consts(h)?;
    // the step grid: (t_{n+1}, step length, ends at a break)
    let mut cuts: Vec<f64> = breaks.iter().copied().filter(|t| *t > 0.0 && *t < period && t.is_finite()).take(64).collect();
    cuts.sort_by(|a, b| a.total_cmp(b));
    let mut grid: Vec<(f64, Option<f64>, bool)> = Vec::with_capacity(steps + 2 * cuts.len());
    let eps = 1e-9 * h;
    let mut ci = 0;
    for n in 0..steps {
        let (ta, tb) = (n as f64 * h, (n + 1) as f64 * h);
        let mut t = ta;
        // breaks inside the step split it; one within eps of the last grid point marks it
        while ci < cuts.len() && cuts[ci] <= tb - eps {
            let c = cuts[ci];
            ci += 1;
            if c > t + eps {
                grid.push((c, Some(c - t), true));
                t = c;
            } else if let Some(last) = grid.last_mut() {
                last.2 = true;
            }
        }
        let at_end = ci < cuts.len() && cuts[ci] < tb + eps;
        if at_end {
            ci += 1;
        }
        grid.push((tb, if t == ta { None } else { Some(tb - t) }, at_end));
    }
    let mut out = LocalOut::new(nq, ni);
    let mut x = DMatrix::zeros(nf, nc);
    let mut v = DMatrix::zeros(nf, nc);
    for i in 0..nf {
        x[(i, i)] = 1.0;
        v[(i, nf + i)] = 1.0;
    }
    // consistent initial accelerations: M δẍ = −(C δẋ + K δx)
    let l0 = linearized(model, orb, 0.0, &mut out);
    let rhs0 = -(&l0.c * &v + &l0.k * &x);
    let mut acc = l0.m.lu().solve(&rhs0)?;
    let mut aux = acc.clone();
    let mut ab = DMatrix::zeros(nf, nc);
    let mut xh = DMatrix::zeros(nf, nc);
    let mut vh = DMatrix::zeros(nf, nc);
    // predicted state reordered as [x_q; v_q; x_y; v_y]
    let mut wst = DMatrix::zeros(2 * nf, nc);
    let mut acc1 = DMatrix::zeros(nf, nc);
    let mut yv = DMatrix::zeros(ny, nc);
    let mut pty = DMatrix::zeros(ni, nc);
    let mut r1 = DMatrix::zeros(nq, nc);
    let mut cd = DMatrix::zeros(ni, nc);
    let mut cq = DMatrix::zeros(ni, nc);
    let mut abig = DMatrix::zeros(nq, 2 * nq);
    let mut bbig = DMatrix::zeros(nq, 2 * ni);
    let mut cbig = DMatrix::zeros(ni, 2 * nq);
    let mut pw = DMatrix::zeros(2 * ni, nc);
    for (n, &(t1, len, at_break)) in grid.iter().enumerate() {
        // a heartbeat every 8 steps (crate::heartbeat): a cancelled computation has no monodromy
        if n % 8 == 0 && !crate::heartbeat::beat() {
            return None;
        }
        let cut;
        let k = match len {
            None => &uniform,
            Some(hs) => {
                cut = consts(hs)?;
                &cut
            }
        };
        let (h, bp, gp) = (k.h, k.bp, k.gp);
        let [c_aux_x, c_acc_x, c_aux_v, c_acc_v, c_aux_a, c_acc_a] = k.c;
        let (g, dinv_p, ptg, zs) = (&k.g, &k.dinv_p, &k.ptg, &k.zs);
        // the left limit of the blocks at a break
        local_at(model, orb, if at_break { t1 - 1e-9 * uniform.h } else { t1 }, &mut out);
        // predictors at δẍ_{n+1} = 0 (one fused pass):
        // â = (α_f δẍ − α_m a)/(1 − α_m), x̂ = x + h v + h²(½ − β) a + h²β â, v̂ = v + h(1 − γ) a + hγ â
        for (((((abv, xv), vv), xs), vs), (ac, au)) in ab
            .as_mut_slice()
            .iter_mut()
            .zip(xh.as_mut_slice().iter_mut())
            .zip(vh.as_mut_slice().iter_mut())
            .zip(x.as_slice())
            .zip(v.as_slice())
            .zip(acc.as_slice().iter().zip(aux.as_slice()))
        {
            *abv = c_acc_a * ac + c_aux_a * au;
            *xv = xs + h * vs + c_aux_x * au + c_acc_x * ac;
            *vv = vs + c_aux_v * au + c_acc_v * ac;
        }
        wst.rows_mut(0, nq).copy_from(&xh.rows(0, nq));
        wst.rows_mut(nq, nq).copy_from(&vh.rows(0, nq));
        if ny > 0 {
            wst.rows_mut(2 * nq, ny).copy_from(&xh.rows(nq, ny));
            wst.rows_mut(2 * nq + ny, ny).copy_from(&vh.rows(nq, ny));
        }
        // time-varying blocks: [A_x, A_v], [B_x, B_v], [C_x, C_v] and those of S = M + γ'C + β'K
        for i in 0..nq {
            for j in 0..nq {
                abig[(i, j)] = out.dr_dq[0][i * nq + j];
                abig[(i, nq + j)] = out.dr_dq[1][i * nq + j];
            }
            for j in 0..ni {
                bbig[(i, j)] = out.dr_du[0][i * ni + j];
                bbig[(i, ni + j)] = out.dr_du[1][i * ni + j];
            }
        }
        for i in 0..ni {
            for j in 0..nq {
                cbig[(i, j)] = out.dn_dq[0][i * nq + j];
                cbig[(i, nq + j)] = out.dn_dq[1][i * nq + j];
            }
        }
        let comb = |a: &[Vec<f64>; 3], e: usize| bp * a[0][e] + gp * a[1][e] + a[2][e];
        let a_s = DMatrix::from_fn(nq, nq, |i, j| comb(&out.dr_dq, i * nq + j));
        let b_s = DMatrix::from_fn(nq, ni, |i, j| comb(&out.dr_du, i * ni + j));
        let c_s = DMatrix::from_fn(ni, nq, |i, j| comb(&out.dn_dq, i * nq + j));
        // r_q = −(A_x x̂_q + A_v v̂_q + B_x Pᵀx̂_y + B_v Pᵀv̂_y)
        r1.gemm(-1.0, &abig, &wst.rows(0, 2 * nq), 0.0);
        if ny == 0 {
            acc1.copy_from(&a_s.lu().solve(&r1)?);
        } else {
            let wy = wst.rows(2 * nq, 2 * ny);
            pw.rows_mut(0, ni).gemm(1.0, &lin.p.transpose(), &wy.rows(0, ny), 0.0);
            pw.rows_mut(ni, ni).gemm(1.0, &lin.p.transpose(), &wy.rows(ny, ny), 0.0);
            r1.gemm(-1.0, &bbig, &pw, 1.0);
            // r_y = −([K_y, C_y] ŵ_y + P c_q), c_q = C_x x̂_q + C_v v̂_q; Y = D⁻¹ r_y = −G ŵ_y − D⁻¹P c_q
            cq.gemm(1.0, &cbig, &wst.rows(0, 2 * nq), 0.0);
            yv.gemm(-1.0, g, &wy, 0.0);
            yv.gemm(-1.0, dinv_p, &cq, 1.0);
            // PᵀY = −PᵀG ŵ_y − Z c_q
            pty.gemm(-1.0, ptg, &wy, 0.0);
            pty.gemm(-1.0, zs, &cq, 1.0);
            // δ₁ = Σ⁻¹ (r_q − B_S PᵀY), Σ = A_S − B_S Z C_S; δ₂ = Y − D⁻¹P (C_S δ₁)
            let sigma = &a_s - &b_s * (zs * &c_s);
            r1.gemm(-1.0, &b_s, &pty, 1.0);
            let d1 = sigma.lu().solve(&r1)?;
            cd.gemm(1.0, &c_s, &d1, 0.0);
            acc1.rows_mut(0, nq).copy_from(&d1);
            let mut d2 = acc1.rows_mut(nq, ny);
            d2.copy_from(&yv);
            d2.gemm(-1.0, dinv_p, &cd, 1.0);
        }
        // a_{n+1} = c δẍ_{n+1} + â, x = x̂ + β' δẍ, v = v̂ + γ' δẍ
        for ((((au, abv), xv), vv), (xs, (vs, a1))) in aux
            .as_mut_slice()
            .iter_mut()
            .zip(ab.as_slice())
            .zip(x.as_mut_slice().iter_mut())
            .zip(v.as_mut_slice().iter_mut())
            .zip(xh.as_slice().iter().zip(vh.as_slice().iter().zip(acc1.as_slice())))
        {
            *au = abv + cf * a1;
            *xv = xs + bp * a1;
            *vv = vs + gp * a1;
        }
        std::mem::swap(&mut acc, &mut acc1);
        if at_break {
            // restart from the right limit's consistent acceleration
            let l = linearized(model, orb, t1 + 1e-9 * uniform.h, &mut out);
            let rhs = -(&l.c * &v + &l.k * &x);
            acc = l.m.lu().solve(&rhs)?;
            aux.copy_from(&acc);
        }
    }
    let mut phi = DMatrix::zeros(nc, nc);
    phi.view_mut((0, 0), (nf, nc)).copy_from(&x);
    phi.view_mut((nf, 0), (nf, nc)).copy_from(&v);
    if phi.iter().all(|v| v.is_finite()) {
        Some(phi)
    } else {
        None
    }
}

/// Eigenvalues of a real matrix (real Schur form, capped iterations); None if the QR iteration
/// does not converge.
pub fn eigenvalues(a: &DMatrix<f64>) -> Option<Vec<Complex<f64>>> {
    let s = nalgebra::linalg::Schur::try_new(a.clone(), f64::EPSILON, 200 * a.nrows().max(1))?;
    Some(s.complex_eigenvalues().iter().cloned().collect())
}

/// Floquet exponents by Hill's method with `hh` harmonics (module doc), from `samples` time
/// samples of the linearized matrices over the base period; the 2N selected exponents (real
/// part = growth rate, imaginary part in (−ω_b/2, ω_b/2]). None if the complex eigenproblem
/// does not converge.
pub fn hill_exponents<M: HbModel + ?Sized>(model: &M, orb: &OrbitView, hh: usize, samples: usize) -> Option<Vec<Complex<f64>>> {
    type C = Complex<f64>;
    let nf = model.nq() + model.linear().ny();
    let w = orb.big_omega / orb.nu as f64;
    let period = 2.0 * std::f64::consts::PI / w;
    let ns = samples.max(4 * hh + 2);
    let mut out = LocalOut::new(model.nq(), model.nu());
    let lins: Vec<Linearized> = (0..ns).map(|s| linearized(model, orb, period * s as f64 / ns as f64, &mut out)).collect();
    // complex Fourier coefficients X̂_m = (1/N) Σ X(t_s) e^{−imωt_s}, m = −2H..2H
    let coef = |sel: &dyn Fn(&Linearized) -> &DMatrix<f64>, m: i64| -> DMatrix<C> {
        let mut acc = DMatrix::<C>::zeros(nf, nf);
        for (s, l) in lins.iter().enumerate() {
            let ph = -2.0 * std::f64::consts::PI * (m as f64) * (s as f64) / ns as f64;
            let e = C::new(ph.cos(), ph.sin()) / ns as f64;
            let x = sel(l);
            for j in 0..nf {
                for i in 0..nf {
                    acc[(i, j)] += e * x[(i, j)];
                }
            }
        }
        acc
    };
    let hi = hh as i64;
    let mh: Vec<DMatrix<C>> = (-2 * hi..=2 * hi).map(|m| coef(&|l| &l.m, m)).collect();
    let ch: Vec<DMatrix<C>> = (-2 * hi..=2 * hi).map(|m| coef(&|l| &l.c, m)).collect();
    let kh: Vec<DMatrix<C>> = (-2 * hi..=2 * hi).map(|m| coef(&|l| &l.k, m)).collect();
    let nb = 2 * hh + 1;
    let dim = nf * nb;
    // μ² 𝕄 + μ 𝔾 + 𝕂 with 𝕄_jk = M̂_{j−k}, 𝔾_jk = Ĉ_{j−k} + 2ikω M̂_{j−k},
    // 𝕂_jk = K̂_{j−k} + ikω Ĉ_{j−k} − k²ω² M̂_{j−k}
    let mut mm = DMatrix::<C>::zeros(dim, dim);
    let mut gg = DMatrix::<C>::zeros(dim, dim);
    let mut kk = DMatrix::<C>::zeros(dim, dim);
    for jb in 0..nb {
        for kb in 0..nb {
            let (j, k) = (jb as i64 - hi, kb as i64 - hi);
            let idx = (j - k + 2 * hi) as usize;
            let ikw = C::new(0.0, k as f64 * w);
            for r in 0..nf {
                for c in 0..nf {
                    let (m_, c_, k_) = (mh[idx][(r, c)], ch[idx][(r, c)], kh[idx][(r, c)]);
                    mm[(jb * nf + r, kb * nf + c)] = m_;
                    gg[(jb * nf + r, kb * nf + c)] = c_ + ikw * m_ * 2.0;
                    kk[(jb * nf + r, kb * nf + c)] = k_ + ikw * c_ + ikw * ikw * m_;
                }
            }
        }
    }
    let lu = mm.lu();
    let mk = lu.solve(&kk)?;
    let mg = lu.solve(&gg)?;
    let mut a = DMatrix::<C>::zeros(2 * dim, 2 * dim);
    for i in 0..dim {
        a[(i, dim + i)] = C::new(1.0, 0.0);
    }
    a.view_mut((dim, 0), (dim, dim)).copy_from(&(-mk));
    a.view_mut((dim, dim), (dim, dim)).copy_from(&(-mg));
    let schur = nalgebra::linalg::Schur::try_new(a.clone(), f64::EPSILON, 200 * 2 * dim)?;
    let (qm, tm) = schur.unpack();
    // eigenvectors of the triangular factor by back substitution, then v = Q y
    let n2 = 2 * dim;
    let mut scored: Vec<(f64, C)> = Vec::with_capacity(n2);
    for e in 0..n2 {
        let lam = tm[(e, e)];
        let mut y = vec![C::new(0.0, 0.0); n2];
        y[e] = C::new(1.0, 0.0);
        for i in (0..e).rev() {
            let mut s = C::new(0.0, 0.0);
            for j in i + 1..=e {
                s += tm[(i, j)] * y[j];
            }
            let mut d = tm[(i, i)] - lam;
            if d.norm() < 1e-14 * (1.0 + lam.norm()) {
                d = C::new(1e-14 * (1.0 + lam.norm()), 0.0);
            }
            y[i] = -s / d;
        }
        // displacement part of v = Q y, weighted mean harmonic
        let (mut num, mut den) = (0.0, 0.0);
        for jb in 0..nb {
            let mut en = 0.0;
            for r in 0..nf {
                let row = jb * nf + r;
                let mut v = C::new(0.0, 0.0);
                for j in 0..=e {
                    v += qm[(row, j)] * y[j];
                }
                en += v.norm_sqr();
            }
            num += (jb as f64 - hi as f64) * en;
            den += en;
        }
        let kbar = if den > 0.0 { num / den } else { f64::INFINITY };
        scored.push((kbar.abs(), lam));
    }
    scored.sort_by(|a, b| a.0.total_cmp(&b.0));
    // one exponent per class μ mod iω_b: an exponent on the strip's edge (Im μ = ±ω_b/2, a real
    // negative multiplier) has two equally centred copies μ and μ − iω_b (|k̄| = ½ for both),
    // so the centred ones are taken in order, skipping copies of those already taken
    let tol = 1e-6 * w;
    let mut chosen: Vec<C> = Vec::with_capacity(2 * nf);
    for (_, mu) in scored {
        if chosen.len() == 2 * nf {
            break;
        }
        let copy = chosen.iter().any(|c| {
            let d = mu - c;
            let m = (d.im / w).round();
            m != 0.0 && d.re.abs() <= tol * (1.0 + mu.re.abs() / w) && (d.im - m * w).abs() <= tol
        });
        if !copy {
            chosen.push(mu);
        }
    }
    Some(
        chosen
            .into_iter()
            .map(|mu| {
                // representative in the fundamental strip
                let shift = (mu.im / w).round();
                C::new(mu.re, mu.im - shift * w)
            })
            .collect(),
    )
}

/// Multipliers `e^{μ T_b}` of Floquet exponents.
pub fn multipliers_of(exponents: &[Complex<f64>], period: f64) -> Vec<Complex<f64>> {
    exponents.iter().map(|mu| (mu * period).exp()).collect()
}
