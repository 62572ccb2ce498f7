//! Generalized-α time integration of the exact nonlinear equations of motion
//! `r(x, ẋ, ẍ, t) = I(x, ẍ) + V(x, ẋ) + D ẋ + G(x) − λ cos(Ωt) B(x) = 0` (paper eq. 6) — or,
//! under the travelling-wave load ([`crate::model::load`], [`System::phases`]),
//! `… − λ Σ_i cos(Ωt − φ_i) J_Pi(x)ᵀ e2 = 0` — with
//! optionally a constant-shape generalized force `cos(Ωt) g` added to the load
//! ([`GenAlpha::extra_load`]).
//!
//! Scheme of Chung & Hulbert (J. Appl. Mech. 60, 1993) in the form of Arnold & Brüls
//! (Multibody Syst. Dyn. 18, 2007, eqs. 11–13), which enforces the equations of motion exactly
//! at t_{n+1} and carries an auxiliary acceleration `a`:
//! - `(1 − α_m) a_{n+1} + α_m a_n = (1 − α_f) ẍ_{n+1} + α_f ẍ_n`,
//! - `x_{n+1} = x_n + h ẋ_n + h² (½ − β) a_n + h² β a_{n+1}`,
//! - `ẋ_{n+1} = ẋ_n + h (1 − γ) a_n + h γ a_{n+1}`,
//! - `r(x_{n+1}, ẋ_{n+1}, ẍ_{n+1}, t_{n+1}) = 0`,
//! with `α_m = (2ρ∞ − 1)/(ρ∞ + 1)`, `α_f = ρ∞/(ρ∞ + 1)`, `γ = ½ + α_f − α_m`,
//! `β = ¼ (γ + ½)²`: second order, unconditionally stable for linear problems, and damping the
//! unresolved high-frequency modes (contacts, cable elements; SPEC §7) to the spectral radius
//! ρ∞ ∈ [0, 1] while leaving the low modes nearly untouched. ρ∞ = 1 is the trapezoidal rule
//! (no numerical dissipation).
//!
//! The unknown is ẍ_{n+1}; with `β' = h² β (1 − α_f)/(1 − α_m)` and
//! `γ' = h γ (1 − α_f)/(1 − α_m)`, Newton's iteration matrix is the exact derivative of the step
//! residual, `S = M(x) + γ' (D + ∂V/∂ẋ) + β' ∂(I + V + G − λ cos Ωt B)/∂x`.
//!
//! Solution of the step equations (Newton with structured iteration matrices):
//! - predictor: ẍ_{n+1} from the quadratic extrapolation `3ẍ_n − 3ẍ_{n−1} + ẍ_{n−2}` of the
//!   last three converged accelerations (same h), else (first steps, after a change of h, or
//!   when the step fails from it) constant displacement `x_{n+1} = x_n`;
//! - the iteration matrix is rebuilt exactly at the first [`GenAlpha::newton_tangents`]
//!   iterates of every step (default 1: at the predictor) and then kept (modified Newton)
//!   until convergence; it is also rebuilt at the next iterate when the
//!   iteration stalls or grows (rate > 0.5), or every `refresh_after` iterations while it
//!   converges slowly (rate > 0.25);
//! - convergence: the error left after update k, estimated from the contraction rate
//!   `θ_k = ‖Δẍ_k‖∞ / ‖Δẍ_{k−1}‖∞` as `θ_k/(1 − θ_k) ‖Δẍ_k‖∞` (the stopping test
//!   `η_k ‖ΔZ_k‖ ≤ κ Tol`, `η_k = θ_k/(1 − θ_k)`, of Hairer & Wanner, Solving ODEs II, §IV.8;
//!   the update itself at k = 1), is `≤ tol ‖ẍ‖∞` or `≤ atol` (or the
//!   iteration stagnates at the round-off floor). On this model the predictor is off by
//!   1–10 % of ‖ẍ‖∞ (the stiff contact and cable accelerations), Newton's first update brings
//!   it to ~1e−7 and θ₂ ~ 1e−6, so a step takes two updates and one matrix build;
//! - on failure the step is retried from constant displacement, then as two half steps.
//!
//! S is cheap because the equations are nonlinear only in the seven angles
//! ([`crate::model::system::AngleTangent`]): `S = [[A, B̂ Pᵀ], [P Ĉ, D]]` with the block D of
//! the cable and beam DOFs constant (factorized once per step size, D⁻¹ stored), and the angle
//! rows and columns coupled to them only through the 8 contact nodes and the beam tip (the 9
//! columns of P). Each rebuild is one pass of the residual kernel that also returns A, B̂, Ĉ,
//! the 7×7 Schur complement `Σ = A − B̂ Z Ĉ` with the constant `Z = Pᵀ D⁻¹ P` (9×9) and its LU;
//! each Newton correction `S δ = r` is
//! `y = D⁻¹ r₂`, `δ₁ = Σ⁻¹ (r₁ − B̂ Pᵀ y)`, `δ₂ = y − (D⁻¹ P)(Ĉ δ₁)` (r₁, δ₁: angle rows).
//! No allocation per step or iteration.
//!
//! Piecewise laws (unilateral contact, end stops; [`crate::model::system`]):
//! - a lifted-off roller's contact force is constant, so the true cable–beam block is
//!   `D + P E Pᵀ` with `E = −β' Σ_lifted K_i u_i u_iᵀ` (9×9, `u_i = e_i − ĝ₂ e_tip`). D stays the
//!   constant, factorized block; the correction is exact by Woodbury in the 9 interface
//!   coordinates: with `q = (I + Z E)⁻¹ Pᵀ D⁻¹ r₂` and `Z_E = (I + Z E)⁻¹ Z`,
//!   `δ₁ = (A − B̂ Z_E Ĉ)⁻¹ (r₁ − B̂ q)`, `μ = q − Z_E Ĉ δ₁`, `δ₂ = D⁻¹ r₂ − Y (Ĉ δ₁ + E μ)`
//!   (one 9×9 inverse per rebuild with a lifted roller; nothing changes without one). This was
//!   chosen over refactoring the 23×23 block D at each switch (a Cholesky inverse and Y, Z per
//!   switch, and per Newton rebuild when the set changes within a step) and over moving the 8
//!   contact nodes into the nonlinear part (a 15×15 Schur complement at every rebuild, also
//!   when nothing is lifted): it costs nothing in contact and keeps the bilateral path
//!   bit-identical.
//! - event-driven steps: the branches of the piecewise laws ([`Branches`]: lifted rollers,
//!   engaged stops) are held fixed within a step, so that Newton solves a smooth law (choosing
//!   them from each iterate makes Newton cycle across the kinks). After each converged step the
//!   switching functions ([`System::switching_functions`]: `K_i Δ_i + n_i` per roller,
//!   `θ_s − |θ_k|` per stop) are checked against the held branches; the earliest disagreeing
//!   one is located on the cubic Hermite interpolant of (x, ẋ) over the step by the Illinois
//!   variant of regula falsi, the step is discarded and retaken up to that instant, and the
//!   rest is taken on the switched branch (each piece checked again, at most [`MAX_SPLITS`]
//!   pieces per step; the last is accepted with the branches of its end state), so that no
//!   step straddles a switch. The force is continuous at every switch (the saltation matrix is
//!   the identity, SPEC §10), so no state jump is applied. Event location in time stepping:
//!   Hairer, Nørsett & Wanner, Solving ODEs I, §II.6 (dense output and discontinuities);
//!   the Illinois method: Dowell & Jarratt, BIT 11 (1971).
//! - runaway: a balancer angle beyond [`RUNAWAY_ANGLE`] ends the integration with
//!   [`IntegrationError::Runaway`], naming the hinge, the time and the released rollers.

use crate::model::{Linear, System};
use crate::model::system::{AngleTangent, Branches, N_ANGLES as NA, N_INTERFACE as NI};
use nalgebra::DMatrix;

/// Options of the integrator.
#[derive(Clone, Copy, Debug)]
pub struct GenAlphaOptions {
    /// Spectral radius at infinite frequency ρ∞ ∈ [0, 1].
    pub rho_inf: f64,
    /// Step size h (nondimensional time).
    pub h: f64,
    /// Newton tolerance on ‖Δẍ‖∞ relative to ‖ẍ‖∞.
    pub tol: f64,
    /// Absolute Newton tolerance on ‖Δẍ‖∞ (for states near rest).
    pub atol: f64,
    /// Newton iteration cap per step.
    pub max_iter: usize,
    /// Rebuild the iteration matrix when a step needs more iterations than this.
    pub refresh_after: usize,
}

impl Default for GenAlphaOptions {
    fn default() -> Self {
        GenAlphaOptions { rho_inf: 0.8, h: 0.01, tol: 1e-10, atol: 1e-12, max_iter: 40, refresh_after: 6 }
    }
}

/// Largest balancer angle |θ_k| [rad] of an integration that has not run away: beyond it the
/// battery has lost the rope (issue 26; SPEC §11 measured escapes to |θ| ≥ 3 rad within ~37
/// periods without stops) and the integration stops with [`IntegrationError::Runaway`].
pub const RUNAWAY_ANGLE: f64 = 3.0;

/// Most pieces one step is split into at switching instants (the rest is taken whole).
pub const MAX_SPLITS: usize = 8;

/// Names of the hinges of the angle DOFs.
pub const HINGE_NAMES: [&str; NA] = ["A1", "A2", "A3", "A4", "B1", "B2", "C"];

/// Failure of a step.
#[derive(Clone, Debug, PartialEq)]
pub enum IntegrationError {
    /// Newton did not converge.
    NewtonFailed { t: f64, iterations: usize, residual: f64 },
    /// A state component became NaN or infinite, or exceeded the divergence bound.
    Diverged { t: f64, norm: f64 },
    /// A balancer angle passed [`RUNAWAY_ANGLE`]: the battery ran away (issue 26).
    Runaway {
        /// Time of the first step beyond the limit.
        t: f64,
        /// Angle DOF (0..7: A1..A4, B1, B2, C).
        hinge: usize,
        /// Its angle [rad].
        angle: f64,
        /// Rollers P1..P8 without contact at that instant (unilateral contact).
        released: [bool; 8],
    },
}

impl IntegrationError {
    /// A Newton failure because the iteration matrix could not be factored (no residual).
    fn singular(&self) -> bool {
        matches!(self, IntegrationError::NewtonFailed { residual, .. } if residual.is_nan())
    }
}

impl std::fmt::Display for IntegrationError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            IntegrationError::NewtonFailed { t, .. } if self.singular() => {
                write!(f, "the iteration matrix became singular at t = {}", crate::text::num(*t))
            }
            IntegrationError::NewtonFailed { t, iterations, residual } => {
                write!(f, "Newton iteration failed at t = {} after {iterations} iterations (residual {})", crate::text::num(*t), crate::text::num(*residual))
            }
            IntegrationError::Diverged { t, norm } => write!(f, "the response diverged at t = {} (|x| = {})", crate::text::num(*t), crate::text::num(*norm)),
            IntegrationError::Runaway { t, hinge, angle, released } => {
                let rollers: Vec<String> = (0..8).filter(|&i| released[i]).map(|i| format!("P{}", i + 1)).collect();
                let head = match rollers.len() {
                    0 => "the battery ran away".to_string(),
                    1 => format!("roller {} released", rollers[0]),
                    k => format!("rollers {} and {} released", rollers[..k - 1].join(", "), rollers[k - 1]),
                };
                write!(
                    f,
                    "{head}; balancer {} reached {} rad at t = {} (limit {} rad)",
                    HINGE_NAMES[*hinge],
                    crate::text::num(*angle),
                    crate::text::num(*t),
                    crate::text::num(RUNAWAY_ANGLE)
                )
            }
        }
    }
}

/// Contact and stop events over a stretch of an integration (a sweep's measurement window),
/// counted at the ends of the accepted steps and of the pieces of the steps split at located
/// switching instants ([`GenAlpha::events`]). Nondimensional (forces by f_c, moments by
/// f_c L_hb, lengths by L_hb).
#[derive(Clone, Copy, Debug, Default)]
pub struct EventStats {
    /// Time covered.
    pub time: f64,
    /// Time each roller is in contact, `K_i Δ_i + n_i ≥ 0` (a piece whose ends disagree counts
    /// half).
    pub contact_time: [f64; 8],
    /// Lift-offs (contact margin from ≥ 0 to < 0) per roller.
    pub liftoffs: [usize; 8],
    /// Landings (from < 0 to ≥ 0) per roller.
    pub landings: [usize; 8],
    /// Largest separation gap per roller, `max(0, −(n_i/K_i + Δ_i))` (the roller's distance from
    /// the rope beyond the unloaded lining).
    pub max_gap: [f64; 8],
    /// Largest contact force `K_i Δ_i + n_i` per roller during the contact phases that began
    /// with a landing inside the stretch (0: none).
    pub landing_peak: [f64; 8],
    /// Engagements of each end stop (|θ_k| from ≤ θ_s to > θ_s).
    pub stop_hits: [usize; NA],
    /// Largest stop moment `k_s (|θ_k| − θ_s) + c_s θ̇_k sgn θ_k` per hinge.
    pub stop_peak: [f64; NA],
    landed: [bool; 8],
    prev: Option<([f64; 8], [f64; NA])>,
}

impl EventStats {
    /// Adds the piece of duration `dt` ending at (x, ẋ).
    fn add(&mut self, sys: &System, dt: f64, x: &[f64], v: &[f64], f: &[f64; 8]) {
        let m1 = sys.contact_margins_at(x, f);
        let th: [f64; NA] = core::array::from_fn(|k| x[k]);
        let (m0, th0) = self.prev.unwrap_or((m1, th));
        self.time += dt;
        for i in 0..8 {
            let (a, b) = (m0[i] >= 0.0, m1[i] >= 0.0);
            self.contact_time[i] += dt * match (a, b) {
                (true, true) => 1.0,
                (false, false) => 0.0,
                _ => 0.5,
            };
            if a && !b {
                self.liftoffs[i] += 1;
                self.landed[i] = false;
            }
            if !a && b {
                self.landings[i] += 1;
                self.landed[i] = true;
            }
            if b && self.landed[i] {
                self.landing_peak[i] = self.landing_peak[i].max(m1[i]);
            }
            self.max_gap[i] = self.max_gap[i].max(-m1[i] / sys.contact_k[i]);
        }
        if sys.stops_on {
            for k in 0..NA {
                let s = sys.stop_angle[k];
                let (g0, g1) = (th0[k].abs() - s, th[k].abs() - s);
                if g0 <= 0.0 && g1 > 0.0 {
                    self.stop_hits[k] += 1;
                }
                if g1 > 0.0 {
                    let m = sys.stop_k[k] * g1 + sys.stop_c[k] * v[k] * th[k].signum();
                    self.stop_peak[k] = self.stop_peak[k].max(m);
                }
            }
        }
        self.prev = Some((m1, th));
    }
}

impl EventStats {
    /// The events of one period of a periodic motion (e.g. a harmonic-balance orbit) from
    /// `samples` = (x, ẋ, roller values f) at K evenly spaced instants over the period `period`,
    /// with the definitions of the integrator's pieces ([`Self::add`]): the samples are passed
    /// twice, the first pass only to set the contact phases at the start of the period (so a
    /// landing of the periodic motion counts wherever the period is cut); the counters are those
    /// of the second pass. The gap and forces are the samples' extremes (no refinement).
    pub fn of_periodic(sys: &System, period: f64, samples: &[(Vec<f64>, Vec<f64>, [f64; 8])]) -> EventStats {
        let dt = period / samples.len().max(1) as f64;
        let mut e = EventStats::default();
        for (x, v, f) in samples {
            e.add(sys, dt, x, v, f);
        }
        let mut e = EventStats { landed: e.landed, prev: e.prev, ..EventStats::default() };
        for (x, v, f) in samples {
            e.add(sys, dt, x, v, f);
        }
        e
    }
}

/// A state to go back to (a step retaken up to a switching instant).
struct Snapshot {
    t: f64,
    x: Vec<f64>,
    v: Vec<f64>,
    acc: Vec<f64>,
    aux: Vec<f64>,
    stats: StepStats,
}

/// Counters.
#[derive(Clone, Copy, Debug, Default)]
pub struct StepStats {
    /// Steps taken.
    pub steps: usize,
    /// Newton iterations in total.
    pub iterations: usize,
    /// Iteration-matrix rebuilds.
    pub refreshes: usize,
    /// Half steps taken after Newton failures.
    pub substeps: usize,
    /// Steps split at a located switching instant (contact or stop).
    pub switches: usize,
}

/// Constant part of the iteration matrix for one step size: the cable–beam block
/// `D = (M0 + γ' C + β' K)[o, o]` (o: the DOFs after the angles) and the Schur data
/// `D⁻¹`, `Y = D⁻¹ P` and `Z = Pᵀ D⁻¹ P` of [`AngleTangent`]'s interface columns P.
struct LinearBlock {
    /// D (for [`GenAlpha::tangent`]).
    d: DMatrix<f64>,
    /// D⁻¹, column-major (nd × nd).
    dinv: Vec<f64>,
    /// Y = D⁻¹ P, column-major (nd × 9).
    y: Vec<f64>,
    /// Z = Pᵀ D⁻¹ P.
    z: [[f64; NI]; NI],
    /// 1/(φ(1)ᵀ φ(1)).
    tip_inv: f64,
    /// The interface columns have disjoint supports (distinct contact nodes, φ(1) ≠ 0), so that
    /// ρ of `r₂ = P ρ` can be read off r₂ ([`GenAlpha::solve`]).
    disjoint: bool,
    /// Contact-node DOFs among the cable–beam DOFs (index in r₂).
    nodes: [usize; NI - 1],
}

impl LinearBlock {
    fn new(sys: &System, m: &DMatrix<f64>, k: &DMatrix<f64>, bp: f64, gp: f64) -> Self {
        let n = sys.n;
        let nd = n - NA;
        let d = DMatrix::from_fn(nd, nd, |i, j| {
            let (i, j) = (i + NA, j + NA);
            m[(i, j)] + bp * k[(i, j)] + if i == j { gp * sys.damping[i] } else { 0.0 }
        });
        // D is symmetric positive definite (mass plus stiffness); a failure leaves NaN, which
        // makes the first Newton correction fail (NewtonFailed) instead of panicking.
        let inv = d.clone().cholesky().map(|c| c.inverse()).unwrap_or_else(|| DMatrix::from_element(nd, nd, f64::NAN));
        let dinv = inv.as_slice().to_vec();
        let bo = sys.beam_dof() - NA;
        // P: e_c(i) (i < 8), φ(1) in the beam rows (i = 8)
        let mut y = vec![0.0; nd * NI];
        for j in 0..NI {
            for r in 0..nd {
                y[j * nd + r] = match sys.interface_dof(j) {
                    Some(c) => inv[(r, c - NA)],
                    None => (0..sys.nb).map(|b| sys.tip[b] * inv[(r, bo + b)]).sum(),
                };
            }
        }
        let mut z = [[0.0; NI]; NI];
        for (i, zi) in z.iter_mut().enumerate() {
            for (j, zij) in zi.iter_mut().enumerate() {
                *zij = match sys.interface_dof(i) {
                    Some(c) => y[j * nd + c - NA],
                    None => (0..sys.nb).map(|b| sys.tip[b] * y[j * nd + bo + b]).sum(),
                };
            }
        }
        let tip2: f64 = sys.tip.iter().map(|t| t * t).sum();
        let mut nodes: Vec<usize> = (0..NI).filter_map(|i| sys.interface_dof(i)).collect();
        nodes.sort_unstable();
        nodes.dedup();
        let disjoint = nodes.len() == NI - 1 && tip2 > 0.0;
        let nodes = core::array::from_fn(|i| sys.interface_dof(i).map_or(0, |c| c - NA));
        LinearBlock { d, dinv, y, z, tip_inv: 1.0 / tip2, disjoint, nodes }
    }
}

/// LU factorization with partial pivoting of the 7×7 Schur complement, in place (unit lower
/// factor below the diagonal); `perm[i]` is the original row of row i. False if singular.
fn lu_small(a: &mut [[f64; NA]; NA], perm: &mut [usize; NA]) -> bool {
    *perm = core::array::from_fn(|i| i);
    for k in 0..NA {
        let mut piv = k;
        let mut big = a[k][k].abs();
        for (i, row) in a.iter().enumerate().skip(k + 1) {
            if row[k].abs() > big {
                big = row[k].abs();
                piv = i;
            }
        }
        if !(big > 0.0 && big.is_finite()) {
            return false;
        }
        a.swap(k, piv);
        perm.swap(k, piv);
        let inv = 1.0 / a[k][k];
        let rk = a[k];
        for row in a.iter_mut().skip(k + 1) {
            let l = row[k] * inv;
            row[k] = l;
            for j in k + 1..NA {
                row[j] -= l * rk[j];
            }
        }
    }
    true
}

/// Solve with the factors of [`lu_small`]: `b ← Σ⁻¹ b`.
fn lu_small_solve(a: &[[f64; NA]; NA], perm: &[usize; NA], b: &mut [f64; NA]) {
    let mut y: [f64; NA] = core::array::from_fn(|i| b[perm[i]]);
    for i in 1..NA {
        for j in 0..i {
            y[i] -= a[i][j] * y[j];
        }
    }
    for i in (0..NA).rev() {
        for j in i + 1..NA {
            y[i] -= a[i][j] * y[j];
        }
        y[i] /= a[i][i];
    }
    *b = y;
}

/// Integrator state.
pub struct GenAlpha<'a> {
    sys: &'a System,
    opt: GenAlphaOptions,
    am: f64,
    af: f64,
    bp: f64,
    gp: f64,
    beta: f64,
    gamma: f64,
    /// Time.
    pub t: f64,
    /// Displacements.
    pub x: Vec<f64>,
    /// Velocities.
    pub v: Vec<f64>,
    /// Accelerations ẍ.
    pub acc: Vec<f64>,
    /// Auxiliary acceleration a.
    pub aux: Vec<f64>,
    /// Load amplitude λ per roller.
    pub lambda: f64,
    /// Excitation frequency Ω.
    pub big_omega: f64,
    /// Divergence bound on ‖x‖∞ (nondimensional; angles in rad).
    pub bound: f64,
    /// Number of leading Newton iterations of each step that rebuild the iteration matrix at
    /// the current iterate (default 1; 0: modified Newton, the matrix carried over from step to
    /// step and rebuilt only by the rate rule).
    pub newton_tangents: usize,
    /// Predict ẍ_{n+1} by quadratic extrapolation of the last accelerations (default true;
    /// false: constant displacement).
    pub extrapolate: bool,
    /// Additional generalized force `cos(Ωt) g` (nondimensional, DOF order; empty: none), e.g.
    /// a load that forces one mode only (`g = λ M0 ψ ψᵀ f0` with `lambda = 0`). Constant, so
    /// it leaves the iteration matrix unchanged.
    pub extra_load: Vec<f64>,
    /// Counters.
    pub stats: StepStats,
    /// Contact and stop events, tracked while Some (e.g. over a measurement window; set to
    /// `Some(EventStats::default())` to start a stretch).
    pub events: Option<EventStats>,
    /// Locate the switching instants of the piecewise laws inside the steps (default true;
    /// false: steps straddle them, for comparison).
    pub locate_events: bool,
    /// Woodbury correction of the lifted rollers ([`Self::factor`]): active, E, (I + Z E)⁻¹,
    /// Z_E = (I + Z E)⁻¹ Z.
    corr: bool,
    corr_e: [[f64; NI]; NI],
    corr_inv: [[f64; NI]; NI],
    corr_ze: [[f64; NI]; NI],
    /// The state before the current step (event location).
    snap: Snapshot,
    /// The branches of the piecewise laws held over the current step (event path; None: the
    /// kernels choose them from the state).
    branch: Option<Branches>,
    /// Linear stiffness K and mass M (for the constant block D of the iteration matrix).
    k_lin: DMatrix<f64>,
    m_lin: DMatrix<f64>,
    lin_block: LinearBlock,
    /// Variable blocks of the current iteration matrix and the LU of its Schur complement Σ.
    tan: AngleTangent,
    sigma: [[f64; NA]; NA],
    perm: [usize; NA],
    /// Rebuild the iteration matrix at the next iterate.
    stale: bool,
    /// Last converged accelerations ẍ_n, ẍ_{n−1}, ẍ_{n−2} (valid: `nhist` of them).
    hist: [Vec<f64>; 3],
    nhist: usize,
    // Workspaces (no allocation per step).
    res: Vec<f64>,
    delta: Vec<f64>,
    acc1: Vec<f64>,
    xn: Vec<f64>,
    vn: Vec<f64>,
    an: Vec<f64>,
    xb: Vec<f64>,
    vb: Vec<f64>,
    ab: Vec<f64>,
}

/// Columns of the configuration and rate derivatives of the exact equations by jets (one
/// truncated Taylor evaluation per column): for DOF j, `∂G/∂x_j`, `∂(I + V − f B)/∂x_j` and
/// `∂V/∂ẋ_j` at (x, ẋ, ẍ) with the load factor f = λ cos Ωt.
struct JetColumns<'s> {
    sys: &'s System,
    xj: Vec<crate::scalar::Jet>,
    vj: Vec<crate::scalar::Jet>,
    aj: Vec<crate::scalar::Jet>,
    f: f64,
}

impl<'s> JetColumns<'s> {
    fn new(sys: &'s System, x: &[f64], v: &[f64], a: &[f64], f: f64) -> Self {
        use crate::scalar::Jet;
        let jets = |u: &[f64]| u.iter().map(|&c| Jet::cst_f(c)).collect();
        JetColumns { sys, xj: jets(x), vj: jets(v), aj: jets(a), f }
    }

    fn column(&mut self, j: usize) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        use crate::scalar::Jet;
        let n = self.sys.n;
        let d1 = |o: &[Jet]| o.iter().map(|q| q.c[1]).collect::<Vec<f64>>();
        self.xj[j].c[1] = 1.0;
        let mut g = vec![Jet::default(); n];
        self.sys.add_stiffness(&self.xj, &mut g);
        let mut rest = vec![Jet::default(); n];
        self.sys.add_velocity(&self.xj, &self.vj, &mut rest);
        self.sys.add_inertia(&self.xj, &self.aj, &mut rest);
        let mut rest = d1(&rest);
        if self.f != 0.0 {
            let mut load = vec![Jet::default(); n];
            self.sys.add_load(&self.xj, &mut load);
            for (r, l) in rest.iter_mut().zip(&load) {
                *r -= self.f * l.c[1];
            }
        }
        self.xj[j].c[1] = 0.0;
        self.vj[j].c[1] = 1.0;
        let mut vel = vec![Jet::default(); n];
        self.sys.add_velocity(&self.xj, &self.vj, &mut vel);
        self.vj[j].c[1] = 0.0;
        (d1(&g), rest, d1(&vel))
    }
}

impl<'a> GenAlpha<'a> {
    /// New integrator at rest at t = 0 (natural initial conditions, paper §2.3); other initial
    /// states go through [`Self::set_state`]. The initial iteration matrix is that of the
    /// linearized model (eq. 7), `M0 + γ' C + β' K`.
    pub fn new(sys: &'a System, lin: &Linear, opt: GenAlphaOptions, lambda: f64, big_omega: f64) -> Self {
        let rho = opt.rho_inf.clamp(0.0, 1.0);
        let am = (2.0 * rho - 1.0) / (rho + 1.0);
        let af = rho / (rho + 1.0);
        let gamma = 0.5 + af - am;
        let beta = 0.25 * (gamma + 0.5) * (gamma + 0.5);
        let h = opt.h;
        let bp = h * h * beta * (1.0 - af) / (1.0 - am);
        let gp = h * gamma * (1.0 - af) / (1.0 - am);
        let n = sys.n;
        let mut ig = GenAlpha {
            sys,
            opt,
            am,
            af,
            bp,
            gp,
            beta,
            gamma,
            t: 0.0,
            x: vec![0.0; n],
            v: vec![0.0; n],
            acc: vec![0.0; n],
            aux: vec![0.0; n],
            lambda,
            big_omega,
            bound: 10.0,
            newton_tangents: 1,
            extrapolate: true,
            extra_load: Vec::new(),
            stats: StepStats::default(),
            locate_events: true,
            events: None,
            corr: false,
            corr_e: [[0.0; NI]; NI],
            corr_inv: [[0.0; NI]; NI],
            corr_ze: [[0.0; NI]; NI],
            branch: None,
            snap: Snapshot { t: 0.0, x: vec![0.0; n], v: vec![0.0; n], acc: vec![0.0; n], aux: vec![0.0; n], stats: StepStats::default() },
            lin_block: LinearBlock::new(sys, &lin.m, &lin.k, bp, gp),
            k_lin: lin.k.clone(),
            m_lin: lin.m.clone(),
            tan: AngleTangent::default(),
            sigma: [[0.0; NA]; NA],
            perm: [0; NA],
            stale: false,
            hist: [vec![0.0; n], vec![0.0; n], vec![0.0; n]],
            nhist: 0,
            res: vec![0.0; n],
            delta: vec![0.0; n],
            acc1: vec![0.0; n],
            xn: vec![0.0; n],
            vn: vec![0.0; n],
            an: vec![0.0; n],
            xb: vec![0.0; n],
            vb: vec![0.0; n],
            ab: vec![0.0; n],
        };
        // M0 + γ' C + β' K: the blocks at rest without load.
        let zero = vec![0.0; n];
        sys.residual_tangent_into(&zero, &zero, &zero, 0.0, bp, gp, &mut ig.res, &mut ig.tan);
        ig.stale = !ig.factor();
        ig
    }

    /// Set the state (x, ẋ) at time t with the consistent acceleration ẍ = −M(x)⁻¹ r(x, ẋ, 0, t)
    /// (the residual is linear in ẍ, with the exact configuration-dependent mass matrix M(x)).
    pub fn set_state(&mut self, t: f64, x: &[f64], v: &[f64]) -> Result<(), IntegrationError> {
        let n = self.sys.n;
        self.t = t;
        self.x.copy_from_slice(x);
        self.v.copy_from_slice(v);
        self.branch = None;
        let zero = vec![0.0; n];
        let (xs, vs) = (self.x.clone(), self.v.clone());
        self.residual_at(&xs, &vs, &zero, t);
        let r = nalgebra::DVector::from_column_slice(&self.res);
        let d = self.sys.mass_matrix(&xs).lu().solve(&r).ok_or(IntegrationError::NewtonFailed { t, iterations: 0, residual: f64::NAN })?;
        for i in 0..n {
            self.acc[i] = -d[i];
            self.aux[i] = -d[i];
        }
        self.nhist = 0;
        Ok(())
    }

    /// Iteration matrix at (x, ẋ, ẍ, t): the exact derivative of the step residual
    /// `r(x_{n+1}(ẍ), ẋ_{n+1}(ẍ), ẍ, t)` with respect to ẍ_{n+1}:
    /// `M(x) + γ'(D + ∂V/∂ẋ) + β' ∂(I + V + G − λ cos Ωt B)/∂x`, exact, using the structure of
    /// the model (`src/model/system.rs`, [`AngleTangent`]): M(x), V(x, ẋ) and B(x) depend on the
    /// configuration only through the seven balancer angles, V only on their rates, and G is
    /// the gradient of the potential, whose Hessian is constant outside the angle rows and
    /// columns (the cable and beam coordinates enter the contact gaps linearly). So the
    /// cable–beam block is the constant D of the linear model, and the angle rows and columns
    /// (A, B̂, Ĉ: the blocks the integrator factorizes) come from the analytic derivatives of
    /// the residual kernel. Assembled here as a dense matrix; equal to [`Self::tangent_full`]
    /// (all columns by jets) to round-off (tested).
    pub fn tangent(&self, x: &[f64], v: &[f64], a: &[f64], t: f64) -> DMatrix<f64> {
        let n = self.sys.n;
        let f = self.sys.roller_loads(self.lambda, self.big_omega, t);
        let mut tan = AngleTangent::default();
        let mut res = vec![0.0; n];
        self.sys.residual_tangent_loads_into(x, v, a, &f, self.bp, self.gp, &mut res, &mut tan);
        let b0 = self.sys.beam_dof();
        let mut s = DMatrix::zeros(n, n);
        s.view_mut((NA, NA), (n - NA, n - NA)).copy_from(&self.lin_block.d);
        for i in 0..NA {
            for j in 0..NA {
                s[(i, j)] = tan.a[i][j];
            }
        }
        for k in 0..NI {
            // interface column k of P: e_c(k) or φ(1) on the beam DOFs
            let mut put = |idx: usize, w: f64| {
                for i in 0..NA {
                    s[(i, idx)] += w * tan.b[i][k];
                    s[(idx, i)] += w * tan.c[k][i];
                }
            };
            match self.sys.interface_dof(k) {
                Some(c) => put(c, 1.0),
                None => (0..self.sys.nb).for_each(|b| put(b0 + b, self.sys.tip[b])),
            }
        }
        // lifted rollers: D − β' K_i (P u_i)(P u_i)ᵀ, P u_i = e_c(i) − ĝ₂ φ(1) on the beam
        for i in 0..NI - 1 {
            if tan.lifted[i] {
                let mut pu = vec![0.0; n];
                pu[self.sys.contact_dof[i]] = 1.0;
                for b in 0..self.sys.nb {
                    pu[b0 + b] = -self.sys.g[1] * self.sys.tip[b];
                }
                let k = self.bp * self.sys.contact_k[i];
                for r in NA..n {
                    for c in NA..n {
                        s[(r, c)] -= k * pu[r] * pu[c];
                    }
                }
            }
        }
        s
    }

    /// The iteration matrix with every column by jets (reference for [`Self::tangent`]; the
    /// in-phase load λ cos Ωt only).
    pub fn tangent_full(&self, x: &[f64], v: &[f64], a: &[f64], t: f64) -> DMatrix<f64> {
        let n = self.sys.n;
        let mut s = self.sys.mass_matrix(x);
        let f = self.lambda * (self.big_omega * t).cos();
        let mut cols = JetColumns::new(self.sys, x, v, a, f);
        for j in 0..n {
            let (gcol, rest, vel) = cols.column(j);
            for i in 0..n {
                s[(i, j)] += self.bp * (gcol[i] + rest[i]) + self.gp * vel[i];
            }
            s[(j, j)] += self.gp * self.sys.damping[j];
        }
        s
    }

    /// The step residual at a trial ẍ_{n+1} (for tests): `r(x_{n+1}, ẋ_{n+1}, ẍ_{n+1}, t_{n+1})`.
    pub fn step_residual(&mut self, acc1: &[f64]) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let n = self.sys.n;
        let h = self.opt.h;
        let (am, af, beta, gamma) = (self.am, self.af, self.beta, self.gamma);
        let c = (1.0 - af) / (1.0 - am);
        let mut x1 = vec![0.0; n];
        let mut v1 = vec![0.0; n];
        for i in 0..n {
            let a1 = c * acc1[i] + (af * self.acc[i] - am * self.aux[i]) / (1.0 - am);
            x1[i] = self.x[i] + h * self.v[i] + h * h * ((0.5 - beta) * self.aux[i] + beta * a1);
            v1[i] = self.v[i] + h * ((1.0 - gamma) * self.aux[i] + gamma * a1);
        }
        let t1 = self.t + h;
        self.residual_at(&x1, &v1, acc1, t1);
        (self.res.clone(), x1, v1)
    }

    /// The profile offsets `K_i δ̂_i(t)` at time t for the switching functions (issue 25);
    /// zeros under the load excitation (external loads do not enter the contact force).
    fn offsets(&self, t: f64) -> [f64; 8] {
        if self.sys.profile && self.lambda != 0.0 {
            self.sys.roller_loads(self.lambda, self.big_omega, t)
        } else {
            [0.0; 8]
        }
    }

    fn residual_at(&mut self, x: &[f64], v: &[f64], a: &[f64], t: f64) {
        if (self.sys.phases.is_some() || self.sys.profile) && self.lambda != 0.0 {
            let f = self.sys.roller_loads(self.lambda, self.big_omega, t);
            self.sys.residual_loads_into(x, v, a, &f, &mut self.res);
        } else {
            let f = if self.lambda != 0.0 { self.lambda * (self.big_omega * t).cos() } else { 0.0 };
            self.sys.residual_into(x, v, a, f, &mut self.res);
        }
        self.subtract_extra_load(t);
    }

    /// `r ← r − cos(Ωt) g` for [`Self::extra_load`] g.
    fn subtract_extra_load(&mut self, t: f64) {
        if !self.extra_load.is_empty() {
            let c = (self.big_omega * t).cos();
            for (r, g) in self.res.iter_mut().zip(&self.extra_load) {
                *r -= c * g;
            }
        }
    }

    /// Schur complement `Σ = A − B̂ (Z Ĉ)` of the current blocks and its LU; false if singular.
    /// The contact rows of Ĉ and columns of B̂ are sparse (contact i couples only the three
    /// angles of its chain θC, θB, θA); the skipped terms are exact zeros.
    fn factor(&mut self) -> bool {
        self.corr = self.tan.lifted.iter().any(|&l| l);
        if self.corr && !self.correction() {
            return false;
        }
        let t = &self.tan;
        let z = if self.corr { &self.corr_ze } else { &self.lin_block.z };
        let tip = NI - 1;
        // W = Z Ĉ (9×7)
        let mut w = [[0.0; NA]; NI];
        for k in 0..tip {
            for &(j, _) in &self.sys.chains[k].links {
                let ckj = t.c[k][j];
                for (wi, zi) in w.iter_mut().zip(z) {
                    wi[j] += zi[k] * ckj;
                }
            }
        }
        for (wi, zi) in w.iter_mut().zip(z) {
            for j in 0..NA {
                wi[j] += zi[tip] * t.c[tip][j];
            }
        }
        // Σ = A − B̂ W
        self.sigma = t.a;
        for (k, wk) in w.iter().enumerate().take(tip) {
            for &(i, _) in &self.sys.chains[k].links {
                let bik = t.b[i][k];
                for j in 0..NA {
                    self.sigma[i][j] -= bik * wk[j];
                }
            }
        }
        for (si, bi) in self.sigma.iter_mut().zip(&t.b) {
            for j in 0..NA {
                si[j] -= bi[tip] * w[tip][j];
            }
        }
        lu_small(&mut self.sigma, &mut self.perm)
    }

    /// The Woodbury data of the lifted rollers (module doc): E, (I + Z E)⁻¹ and Z_E; false if
    /// I + Z E is singular.
    fn correction(&mut self) -> bool {
        use nalgebra::SMatrix;
        let tip = NI - 1;
        let g1 = self.sys.g[1];
        let mut e = [[0.0; NI]; NI];
        for i in 0..tip {
            if self.tan.lifted[i] {
                let k = self.bp * self.sys.contact_k[i];
                e[i][i] -= k;
                e[i][tip] += k * g1;
                e[tip][i] += k * g1;
                e[tip][tip] -= k * g1 * g1;
            }
        }
        let z = SMatrix::<f64, NI, NI>::from_fn(|i, j| self.lin_block.z[i][j]);
        let em = SMatrix::<f64, NI, NI>::from_fn(|i, j| e[i][j]);
        let Some(inv) = (SMatrix::<f64, NI, NI>::identity() + z * em).try_inverse() else { return false };
        let ze = inv * z;
        if !ze.iter().all(|v| v.is_finite()) {
            return false;
        }
        self.corr_e = e;
        self.corr_inv = core::array::from_fn(|i| core::array::from_fn(|j| inv[(i, j)]));
        self.corr_ze = core::array::from_fn(|i| core::array::from_fn(|j| ze[(i, j)]));
        true
    }

    /// Newton correction `δ = S⁻¹ r` (r = `self.res`, δ → `self.delta`) by the Schur
    /// complement: `y = D⁻¹ r₂`, `δ₁ = Σ⁻¹ (r₁ − B̂ Pᵀ y)`, `δ₂ = y − Y (Ĉ δ₁)`.
    ///
    /// With `interface`, r₂ is taken to be `P ρ` (ρ: the contact-node rows of r and the
    /// least-squares tip factor of the beam rows), so that `y = Y ρ` and `Pᵀ y = Z ρ` (no D⁻¹
    /// product). That holds after any Newton update of the step: the cable–beam rows of the
    /// step residual are `D ẍ₂ + k + P g(ẍ₁)` (linear in ẍ₂ with the constant D; the angles
    /// enter only through the 9 interface terms g), and the update solved `Ĉ δ₁ + D δ₂ = r₂`
    /// with `C = P Ĉ`, so the new r₂ is `P (Ĉ δ₁ + g(ẍ₁ − δ₁) − g(ẍ₁))` exactly (the other rows
    /// are round-off).
    fn solve(&mut self, interface: bool) {
        let n = self.sys.n;
        let nd = n - NA;
        let lb = &self.lin_block;
        let (r1, r2) = self.res.split_at(NA);
        let (d1, y) = self.delta.split_at_mut(NA);
        let bo = self.sys.beam_dof() - NA;
        let tip = &self.sys.tip;
        let mut py = [0.0; NI];
        let mut rho = [0.0; NI];
        if interface {
            for (p, &c) in rho.iter_mut().zip(&lb.nodes) {
                *p = r2[c];
            }
            rho[NI - 1] = (0..self.sys.nb).map(|b| tip[b] * r2[bo + b]).sum::<f64>() * lb.tip_inv;
            // Pᵀ y = Z ρ
            for (pk, zk) in py.iter_mut().zip(&lb.z) {
                *pk = zk.iter().zip(&rho).map(|(a, b)| a * b).sum();
            }
        } else {
            // y = D⁻¹ r₂ (column sweeps: vectorizable axpys)
            y.iter_mut().for_each(|v| *v = 0.0);
            for (col, &rj) in lb.dinv.chunks_exact(nd).zip(r2) {
                for (yi, ci) in y.iter_mut().zip(col) {
                    *yi += ci * rj;
                }
            }
            // Pᵀ y: the contact-node entries and φ(1)ᵀ y on the beam
            for (p, &c) in py.iter_mut().zip(&lb.nodes) {
                *p = y[c];
            }
            py[NI - 1] = (0..self.sys.nb).map(|b| tip[b] * y[bo + b]).sum();
        }
        if self.corr {
            // lifted rollers (module doc): q = (I + Z E)⁻¹ Pᵀ y, δ₁ = Σ⁻¹ (r₁ − B̂ q),
            // μ = q − Z_E Ĉ δ₁, δ₂ = y − Y (Ĉ δ₁ + E μ)
            let q: [f64; NI] = core::array::from_fn(|i| (0..NI).map(|j| self.corr_inv[i][j] * py[j]).sum());
            let mut u: [f64; NA] = core::array::from_fn(|i| r1[i] - (0..NI).map(|k| self.tan.b[i][k] * q[k]).sum::<f64>());
            lu_small_solve(&self.sigma, &self.perm, &mut u);
            d1.copy_from_slice(&u);
            let cd: [f64; NI] = core::array::from_fn(|k| (0..NA).map(|j| self.tan.c[k][j] * u[j]).sum());
            let mu: [f64; NI] = core::array::from_fn(|i| q[i] - (0..NI).map(|j| self.corr_ze[i][j] * cd[j]).sum::<f64>());
            let w: [f64; NI] = core::array::from_fn(|k| cd[k] + (0..NI).map(|j| self.corr_e[k][j] * mu[j]).sum::<f64>());
            if interface {
                y.iter_mut().for_each(|v| *v = 0.0);
                for (k, col) in lb.y.chunks_exact(nd).enumerate() {
                    let ck = rho[k] - w[k];
                    for (yi, ci) in y.iter_mut().zip(col) {
                        *yi += ci * ck;
                    }
                }
            } else {
                for (k, col) in lb.y.chunks_exact(nd).enumerate() {
                    for (yi, ci) in y.iter_mut().zip(col) {
                        *yi -= ci * w[k];
                    }
                }
            }
            return;
        }
        // δ₁ = Σ⁻¹ (r₁ − B̂ Pᵀ y)
        let mut u: [f64; NA] = core::array::from_fn(|i| r1[i] - (0..NI).map(|k| self.tan.b[i][k] * py[k]).sum::<f64>());
        lu_small_solve(&self.sigma, &self.perm, &mut u);
        d1.copy_from_slice(&u);
        if interface {
            // δ₂ = Y (ρ − Ĉ δ₁)
            y.iter_mut().for_each(|v| *v = 0.0);
            for (k, col) in lb.y.chunks_exact(nd).enumerate() {
                let ck: f64 = rho[k] - (0..NA).map(|j| self.tan.c[k][j] * u[j]).sum::<f64>();
                for (yi, ci) in y.iter_mut().zip(col) {
                    *yi += ci * ck;
                }
            }
        } else {
            // δ₂ = y − Y (Ĉ δ₁)
            for (k, col) in lb.y.chunks_exact(nd).enumerate() {
                let ck: f64 = (0..NA).map(|j| self.tan.c[k][j] * u[j]).sum();
                for (yi, ci) in y.iter_mut().zip(col) {
                    *yi -= ci * ck;
                }
            }
        }
    }

    /// Advance one step of size h. If Newton fails from the extrapolated predictor, the step is
    /// retried from constant displacement; if that fails too, as two half steps (recursively,
    /// down to h/8); the error is returned only if that fails too. A failed attempt leaves the
    /// state unchanged.
    pub fn step(&mut self) -> Result<(), IntegrationError> {
        if !(self.locate_events && (self.sys.unilateral || self.sys.stops_on)) {
            let t0 = self.t;
            self.step_depth(0)?;
            self.record(self.t - t0);
            return self.runaway_check();
        }
        let h = self.opt.h;
        let target = self.t + h;
        if self.branch.is_none() {
            self.branch = Some(self.sys.branches_at(&self.x, &self.offsets(self.t)));
        }
        let mut main: Option<LinearBlock> = None;
        let mut result = Ok(());
        for piece in 0..MAX_SPLITS {
            let hr = target - self.t;
            if !(hr > 1e-9 * h) {
                break;
            }
            // the first piece is the whole step (bit-identical to the plain path when nothing
            // switches); after a split, the rest up to t_n + h
            if piece > 0 {
                self.use_h(hr, &mut main);
            }
            self.snapshot();
            let s0 = self.sys.switching_functions_at(&self.x, &self.offsets(self.t));
            if let Err(e) = self.step_depth(0) {
                result = Err(e);
                break;
            }
            let s1 = self.sys.switching_functions_at(&self.x, &self.offsets(self.t));
            let br = self.branch.unwrap_or_default();
            let bad: Vec<usize> = (0..8 + NA).filter(|&j| !self.consistent(&br, j, s1[j])).collect();
            if bad.is_empty() {
                self.record(self.t - self.snap.t);
                continue;
            }
            if piece + 1 == MAX_SPLITS {
                // cap: accept the piece and take the branches of its end
                self.branch = Some(self.sys.branches_at(&self.x, &self.offsets(self.t)));
                self.record(self.t - self.snap.t);
                break;
            }
            let (tau, j) = self.locate(&bad, &s0, &s1);
            if tau * hr < 1e-6 * h {
                // inconsistent from the start (a grazing switch, or one at the piece's start):
                // take the end's branch and retake the piece
                self.restore();
                for &j in &bad {
                    self.flip(j, s1[j]);
                }
                continue;
            }
            if tau > 1.0 - 1e-6 {
                self.branch = Some(self.sys.branches_at(&self.x, &self.offsets(self.t)));
                self.record(self.t - self.snap.t);
                continue;
            }
            // retake the piece up to the switch, then continue on the other branch of j
            self.restore();
            self.use_h(tau * hr, &mut main);
            if let Err(e) = self.step_depth(0) {
                result = Err(e);
                break;
            }
            self.stats.switches += 1;
            // the macro step counts once
            self.stats.steps -= 1;
            self.record(self.t - self.snap.t);
            self.flip(j, -s0[j]);
        }
        if let Some(b) = main.take() {
            self.lin_block = b;
            self.set_coefficients(h);
            self.stale = true;
            self.nhist = 0;
        }
        result?;
        if (self.t - target).abs() <= 1e-9 * h {
            self.t = target;
        }
        self.runaway_check()
    }

    /// Whether switching function j with value s agrees with the held branch.
    fn consistent(&self, br: &Branches, j: usize, s: f64) -> bool {
        if j < 8 {
            br.lifted[j] == (self.sys.unilateral && s < 0.0)
        } else {
            let k = j - 8;
            (br.stop[k] != 0) == (self.sys.stops_on && s < 0.0)
        }
    }

    /// Switches the held branch of switching function j to the side where it has the sign of
    /// `towards` (a stop engages on the side of its angle's sign at the current state).
    fn flip(&mut self, j: usize, towards: f64) {
        let x0 = if j >= 8 { self.x[j - 8] } else { 0.0 };
        if let Some(b) = self.branch.as_mut() {
            if j < 8 {
                b.lifted[j] = towards < 0.0;
            } else if towards < 0.0 {
                b.stop[j - 8] = if x0 > 0.0 { 1 } else { -1 };
            } else {
                b.stop[j - 8] = 0;
            }
        }
    }

    /// Adds the piece just taken to [`Self::events`].
    fn record(&mut self, dt: f64) {
        if let Some(mut e) = self.events.take() {
            e.add(self.sys, dt, &self.x, &self.v, &self.offsets(self.t));
            self.events = Some(e);
        }
    }

    /// The runaway verdict (module doc) on the current state.
    fn runaway_check(&self) -> Result<(), IntegrationError> {
        for k in 0..NA {
            let a = self.x[k];
            if !(a.abs() <= RUNAWAY_ANGLE) {
                let s = self.sys.switching_functions_at(&self.x, &self.offsets(self.t));
                let released = core::array::from_fn(|i| self.sys.unilateral && s[i] < 0.0);
                return Err(IntegrationError::Runaway { t: self.t, hinge: k, angle: a, released });
            }
        }
        Ok(())
    }

    /// β', γ' of the step size h.
    fn set_coefficients(&mut self, h: f64) {
        self.opt.h = h;
        let c = (1.0 - self.af) / (1.0 - self.am);
        self.bp = h * h * self.beta * c;
        self.gp = h * self.gamma * c;
    }

    /// Switch to the step size h for a piece of a split step, keeping the block of the main
    /// step size in `main` (restored by [`Self::step`]).
    fn use_h(&mut self, h: f64, main: &mut Option<LinearBlock>) {
        self.set_coefficients(h);
        let b = LinearBlock::new(self.sys, &self.m_lin, &self.k_lin, self.bp, self.gp);
        let old = std::mem::replace(&mut self.lin_block, b);
        if main.is_none() {
            *main = Some(old);
        }
        self.stale = true;
        self.nhist = 0;
    }

    /// Saves the state in [`Self::snap`] (no allocation).
    fn snapshot(&mut self) {
        let s = &mut self.snap;
        s.t = self.t;
        s.x.copy_from_slice(&self.x);
        s.v.copy_from_slice(&self.v);
        s.acc.copy_from_slice(&self.acc);
        s.aux.copy_from_slice(&self.aux);
        s.stats = self.stats;
    }

    /// Goes back to the state of [`Self::snapshot`].
    fn restore(&mut self) {
        let s = &self.snap;
        self.t = s.t;
        self.x.copy_from_slice(&s.x);
        self.v.copy_from_slice(&s.v);
        self.acc.copy_from_slice(&s.acc);
        self.aux.copy_from_slice(&s.aux);
        // keep the work counters, not the step count of the discarded step
        self.stats.steps = s.stats.steps;
        self.nhist = 0;
        self.stale = true;
    }

    /// The earliest switching instant inside the last step (from the snapshot to the current
    /// state) among the switching functions `js` whose end values disagree with the held
    /// branches, as a fraction τ ∈ [0, 1] of the step with its function: each by Illinois on
    /// the cubic Hermite interpolant of x (module doc); a function without a sign change over
    /// the step disagrees from the start (τ = 0).
    fn locate(&self, js: &[usize], s0: &[f64], s1: &[f64]) -> (f64, usize) {
        let s = &self.snap;
        let h = self.t - s.t;
        let n = self.sys.n;
        let mut xi = vec![0.0; n];
        let mut at = |tau: f64, j: usize| -> f64 {
            let (t2, t3) = (tau * tau, tau * tau * tau);
            let (h00, h10, h01, h11) = (2.0 * t3 - 3.0 * t2 + 1.0, t3 - 2.0 * t2 + tau, -2.0 * t3 + 3.0 * t2, t3 - t2);
            for i in 0..n {
                xi[i] = h00 * s.x[i] + h10 * h * s.v[i] + h01 * self.x[i] + h11 * h * self.v[i];
            }
            self.sys.switching_functions_at(&xi, &self.offsets(s.t + tau * h))[j]
        };
        let mut best = (f64::INFINITY, js[0]);
        for &j in js {
            if (s0[j] >= 0.0) == (s1[j] >= 0.0) {
                return (0.0, j);
            }
            let c = crate::roots::illinois(|tau| at(tau, j), 0.0, 1.0, s0[j], s1[j], 1e-12, 60).last;
            if c < best.0 {
                best = (c, j);
            }
        }
        best
    }

    fn set_h(&mut self, h: f64) {
        self.opt.h = h;
        let c = (1.0 - self.af) / (1.0 - self.am);
        self.bp = h * h * self.beta * c;
        self.gp = h * self.gamma * c;
        self.lin_block = LinearBlock::new(self.sys, &self.m_lin, &self.k_lin, self.bp, self.gp);
        self.stale = true;
        self.nhist = 0;
    }

    fn step_depth(&mut self, depth: usize) -> Result<(), IntegrationError> {
        let extrapolated = self.extrapolate && self.nhist >= 3;
        let mut r = self.try_step(extrapolated);
        if r.is_err() && extrapolated {
            r = self.try_step(false);
        }
        match r {
            Ok(()) => Ok(()),
            // Newton failure or a non-finite / runaway iterate: retry as two half steps.
            Err(_) if depth < 3 => {
                let h = self.opt.h;
                self.set_h(0.5 * h);
                let r = self.step_depth(depth + 1).and_then(|_| self.step_depth(depth + 1));
                self.stats.substeps += 2;
                self.set_h(h);
                // the macro step counts once
                if r.is_ok() {
                    self.stats.steps -= 1;
                }
                r
            }
            Err(e) => Err(e),
        }
    }

    fn try_step(&mut self, extrapolated: bool) -> Result<(), IntegrationError> {
        let n = self.sys.n;
        let h = self.opt.h;
        let (am, af, beta, gamma) = (self.am, self.af, self.beta, self.gamma);
        let t1 = self.t + h;
        let f = if self.lambda != 0.0 { self.lambda * (self.big_omega * t1).cos() } else { 0.0 };
        // per-roller loads λ cos(Ωt − φ_i) of the travelling wave (None: all f)
        let fr = if (self.sys.phases.is_some() || self.sys.profile) && self.lambda != 0.0 { Some(self.sys.roller_loads(self.lambda, self.big_omega, t1)) } else { None };
        // The step in the unknown ẍ_{n+1}: a_{n+1} = c ẍ_{n+1} + a_b,
        // x_{n+1} = x_b + h² β a_{n+1}, ẋ_{n+1} = v_b + h γ a_{n+1} (scheme equations above).
        let c = (1.0 - af) / (1.0 - am);
        let (hb, hg) = (h * h * beta, h * gamma);
        let inv_m = 1.0 / (1.0 - am);
        for i in 0..n {
            self.ab[i] = (af * self.acc[i] - am * self.aux[i]) * inv_m;
            self.xb[i] = self.x[i] + h * self.v[i] + h * h * (0.5 - beta) * self.aux[i];
            self.vb[i] = self.v[i] + h * (1.0 - gamma) * self.aux[i];
        }
        let mut acc1 = std::mem::take(&mut self.acc1);
        if extrapolated {
            // Quadratic extrapolation of the converged accelerations (error O(h³)).
            let [h0, h1, h2] = &self.hist;
            for i in 0..n {
                acc1[i] = 3.0 * (h0[i] - h1[i]) + h2[i];
            }
        } else {
            // Constant displacement, x_{n+1} = x_n. (The constant-acceleration predictor throws
            // stiff contact/cable modes far out, x1 ≈ x_n (1 − (ωh)²/2), into the nonlinear
            // range where Newton with the linear iteration matrix diverges.)
            for i in 0..n {
                let a1 = -(h * self.v[i] + h * h * (0.5 - beta) * self.aux[i]) / hb;
                acc1[i] = (a1 - self.ab[i]) / c;
            }
        }
        let mut it = 0;
        let mut prev = f64::INFINITY;
        // ‖δ‖∞ of the previous update (not reset at a rebuild: the rate of the convergence test)
        let mut last = f64::INFINITY;
        let mut xn = std::mem::take(&mut self.xn);
        let mut vn = std::mem::take(&mut self.vn);
        // The iterate's a_{n+1}, x_{n+1}, ẋ_{n+1} (kept current after every update below).
        for i in 0..n {
            let a1 = c * acc1[i] + self.ab[i];
            self.an[i] = a1;
            xn[i] = self.xb[i] + hb * a1;
            vn[i] = self.vb[i] + hg * a1;
        }
        let result = loop {
            if it < self.newton_tangents || self.stale {
                // residual and the exact iteration matrix at this iterate, one kernel pass
                match (&self.branch, &fr) {
                    (Some(b), _) => self.sys.residual_tangent_branches_into(&xn, &vn, &acc1, &fr.unwrap_or([f; 8]), self.bp, self.gp, b, &mut self.res, &mut self.tan),
                    (None, Some(fr)) => self.sys.residual_tangent_loads_into(&xn, &vn, &acc1, fr, self.bp, self.gp, &mut self.res, &mut self.tan),
                    (None, None) => self.sys.residual_tangent_into(&xn, &vn, &acc1, f, self.bp, self.gp, &mut self.res, &mut self.tan),
                }
                self.stats.refreshes += 1;
                prev = f64::INFINITY;
                self.stale = !self.factor();
                if self.stale {
                    break Err(IntegrationError::NewtonFailed { t: t1, iterations: it, residual: f64::NAN });
                }
            } else {
                match (&self.branch, &fr) {
                    (Some(b), _) => self.sys.residual_branches_into(&xn, &vn, &acc1, &fr.unwrap_or([f; 8]), b, &mut self.res),
                    (None, Some(fr)) => self.sys.residual_loads_into(&xn, &vn, &acc1, fr, &mut self.res),
                    (None, None) => self.sys.residual_into(&xn, &vn, &acc1, f, &mut self.res),
                }
            }
            self.subtract_extra_load(t1);
            // after the first update r₂ lies in the interface range (see `solve`)
            self.solve(it > 0 && self.lin_block.disjoint);
            let mut dmax: f64 = 0.0;
            let mut amax: f64 = 0.0;
            let mut dsum = 0.0; // NaN/∞ detector (the comparisons below skip NaN)
            {
                let (ab, xb, vb, delta) = (&self.ab[..n], &self.xb[..n], &self.vb[..n], &self.delta[..n]);
                let (an, acc1, xn, vn) = (&mut self.an[..n], &mut acc1[..n], &mut xn[..n], &mut vn[..n]);
                for i in 0..n {
                    let d = delta[i];
                    acc1[i] -= d;
                    dsum += d;
                    let (da, aa) = (d.abs(), acc1[i].abs());
                    dmax = if da > dmax { da } else { dmax };
                    amax = if aa > amax { aa } else { amax };
                    let a1 = c * acc1[i] + ab[i];
                    an[i] = a1;
                    xn[i] = xb[i] + hb * a1;
                    vn[i] = vb[i] + hg * a1;
                }
            }
            it += 1;
            if !dmax.is_finite() || !dsum.is_finite() {
                break Err(IntegrationError::Diverged { t: t1, norm: f64::INFINITY });
            }
            // Error left after this update, estimated from the contraction rate θ = ‖δ_k‖/‖δ_{k−1}‖
            // (Hairer & Wanner, Solving ODEs II, §IV.8): ‖ẍ* − ẍ_k‖ ≤ θ/(1 − θ) ‖δ_k‖
            // for a contraction; before a rate is known (first update), the update itself.
            let theta = dmax / last;
            let left = if last.is_finite() && theta < 1.0 { theta / (1.0 - theta) * dmax } else { dmax };
            last = dmax;
            // Converged, or stagnating at the round-off floor (no progress below 1e3·atol).
            if left <= self.opt.tol * amax || left <= self.opt.atol || (dmax > 0.5 * prev && dmax <= 1e3 * self.opt.atol) {
                break Ok(());
            }
            let rate = dmax / prev;
            prev = dmax;
            if it >= self.opt.max_iter {
                break Err(IntegrationError::NewtonFailed { t: t1, iterations: it, residual: dmax });
            }
            // Rebuild the iteration matrix (at the next iterate) when the iteration stalls or
            // grows (rate > 0.5), or every `refresh_after` iterations while it converges slowly
            // (rate > 0.25); a fast linear rate (small nonlinearity) keeps the matrix.
            if rate > 0.5 || (it % self.opt.refresh_after == 0 && rate > 0.25) {
                self.stale = true;
            }
        };
        if let Err(e) = result {
            self.xn = xn;
            self.vn = vn;
            self.acc1 = acc1;
            return Err(e);
        }
        // The converged state (x_{n+1}, ẋ_{n+1}, a_{n+1} of the final ẍ_{n+1}), committed only
        // within the divergence bound.
        let mut xmax: f64 = 0.0;
        for &xi in &xn {
            let xa = xi.abs();
            xmax = if xa > xmax || xa.is_nan() { xa } else { xmax };
        }
        if !xmax.is_finite() || xmax > self.bound {
            self.xn = xn;
            self.vn = vn;
            self.acc1 = acc1;
            return Err(IntegrationError::Diverged { t: t1, norm: xmax });
        }
        self.xn = std::mem::replace(&mut self.x, xn);
        self.vn = std::mem::replace(&mut self.v, vn);
        std::mem::swap(&mut self.aux, &mut self.an);
        self.acc1 = std::mem::replace(&mut self.acc, acc1);
        // predictor history ẍ_n, ẍ_{n−1}, ẍ_{n−2}
        self.hist.rotate_right(1);
        self.hist[0].copy_from_slice(&self.acc);
        self.nhist = (self.nhist + 1).min(3);
        self.t = t1;
        self.stats.steps += 1;
        self.stats.iterations += it;
        Ok(())
    }
}
