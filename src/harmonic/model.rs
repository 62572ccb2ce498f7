//! The systems harmonic balance solves: nonlinear coordinates q coupled to a linear,
//! time-invariant subsystem y through a few interface coordinates (exact condensation).
//!
//! Equations (nondimensional time t, excitation frequency Ω, load factor λ):
//! - nonlinear rows: `r(q, q̇, q̈, u, u̇, ü, t; λ) = 0` with `u = Pᵀ y` (n_u interface
//!   coordinates);
//! - linear rows: `M ÿ + C ẏ + K y + P n(q, q̇, q̈, t; λ) = λ cos(Ωt) g`, constant M, C, K,
//!   P (n_y × n_u), where n collects every term of the y-rows that depends on q or on the load.
//!
//! Per harmonic k of the base frequency ω_b the linear rows are solved exactly,
//! `Y_k = Z_k⁻¹ (λ G_k − P N_k)` with `Z_k = K − (kω_b)² M + i kω_b C`, so that
//! `U_k = λ U⁰_k − H_k N_k`, `H_k = Pᵀ Z_k⁻¹ P` (the interface receptance; NLvib's exact
//! condensation, Krack & Gross 2019 §4.2.3 and NLvib example 12): harmonic balance needs only q.
//!
//! For the roller battery ([`BatteryModel`]): q = the 7 balancer angles, y = the cable nodes
//! and beam coordinates, u = the 8 contact nodes and the beam tip `v_C = φ(1)ᵀ q_beam`, P the
//! interface columns of [`crate::model::system::AngleTangent`]. The angle rows depend on y only
//! through (u, ü) and affinely; the y rows are linear in y with the constant blocks of the
//! linearized model (the cable and beam enter the contact gaps linearly) plus
//! `P n(θ, θ̇, θ̈, t)`: n_i = −K_i (gap of contact i at y = 0) for the contact nodes and n_9 the
//! angle and load part of the beam rows (`Σ m ĝ·r̈ + Σ_i ĝ₂ (K_i·gap_i − f_i)` at y = 0). Every
//! value and derivative comes from the exact residual kernel of
//! [`crate::model::System::residual_tangent_loads_into`] (exact kinematics, configuration-
//! dependent mass, exact roller loads `Σ f_i J_Piᵀ e2`): no small-angle shortcut.

use crate::model::system::{AngleTangent, N_ANGLES, N_INTERFACE};
use crate::model::{Linear, System};
use nalgebra::{DMatrix, DVector};
use std::cell::RefCell;

/// The constant linear subsystem `M ÿ + C ẏ + K y + P n = λ cos(Ωt) g`.
#[derive(Clone, Debug)]
pub struct LinearSub {
    /// Mass M (n_y × n_y).
    pub m: DMatrix<f64>,
    /// Damping C.
    pub c: DMatrix<f64>,
    /// Stiffness K.
    pub k: DMatrix<f64>,
    /// Interface matrix P (n_y × n_u): u = Pᵀ y.
    pub p: DMatrix<f64>,
    /// Load on y per unit λ, in phase with cos Ωt (zero: none).
    pub g: DVector<f64>,
}

impl LinearSub {
    /// No linear subsystem.
    pub fn empty() -> Self {
        LinearSub { m: DMatrix::zeros(0, 0), c: DMatrix::zeros(0, 0), k: DMatrix::zeros(0, 0), p: DMatrix::zeros(0, 0), g: DVector::zeros(0) }
    }
    /// n_y.
    pub fn ny(&self) -> usize {
        self.m.nrows()
    }
}

/// One time sample given to a model: q, q̇, q̈ (n_q), u, u̇, ü (n_u), the excitation phase
/// (cos Ωt, sin Ωt) and λ.
#[derive(Clone, Copy, Debug)]
pub struct LocalIn<'a> {
    pub q: &'a [f64],
    pub qd: &'a [f64],
    pub qdd: &'a [f64],
    pub u: &'a [f64],
    pub ud: &'a [f64],
    pub udd: &'a [f64],
    /// cos Ωt.
    pub cos: f64,
    /// sin Ωt.
    pub sin: f64,
    /// λ.
    pub lambda: f64,
}

/// What a model returns for one sample. Matrices are row-major: `dr_dq[i·n_q + j]`.
#[derive(Clone, Debug, Default)]
pub struct LocalOut {
    /// r (n_q).
    pub r: Vec<f64>,
    /// ∂r/∂q, ∂r/∂q̇, ∂r/∂q̈ (n_q × n_q).
    pub dr_dq: [Vec<f64>; 3],
    /// ∂r/∂u, ∂r/∂u̇, ∂r/∂ü (n_q × n_u).
    pub dr_du: [Vec<f64>; 3],
    /// ∂n/∂q, ∂n/∂q̇, ∂n/∂q̈ (n_u × n_q).
    pub dn_dq: [Vec<f64>; 3],
    /// ∂r/∂λ (n_q).
    pub dr_dl: Vec<f64>,
}

impl LocalOut {
    /// Buffers sized for (n_q, n_u).
    pub fn new(nq: usize, nu: usize) -> Self {
        let z = |k: usize| [vec![0.0; k], vec![0.0; k], vec![0.0; k]];
        LocalOut { r: vec![0.0; nq], dr_dq: z(nq * nq), dr_du: z(nq * nu), dn_dq: z(nu * nq), dr_dl: vec![0.0; nq] }
    }
}

/// A system for harmonic balance (module doc).
pub trait HbModel {
    /// Number of nonlinear coordinates n_q.
    fn nq(&self) -> usize;
    /// The linear subsystem (empty for none); n_u = its P's column count.
    fn linear(&self) -> &LinearSub;
    /// n_u.
    fn nu(&self) -> usize {
        self.linear().p.ncols()
    }
    /// `n` and `∂n/∂λ` (n_u each) at the sample (u is not used: n does not depend on it).
    fn interface_forces(&self, s: &LocalIn, n: &mut [f64], dn_dl: &mut [f64]);
    /// r (and with `jac` every derivative of [`LocalOut`]) at the sample.
    fn local(&self, s: &LocalIn, out: &mut LocalOut, jac: bool);
    /// The full state `x` (model DOF order) of (q, y), for outputs and drawing.
    fn full_state(&self, q: &[f64], y: &[f64]) -> Vec<f64> {
        q.iter().chain(y).copied().collect()
    }
    /// Number of one-sided (clipped) contacts of the model ([`super::unilateral`]); 0 (the
    /// default) for a smooth model. With contacts a branch ([`super::branch`]) resolves their
    /// switching instants in the monodromy, reports the grazing points (lift-off, landing,
    /// touch, release) as special points and corrects with the damped fallback.
    fn n_contacts(&self) -> usize {
        0
    }
    /// The unclipped contact forces `N₀ + k g` at the sample (n_contacts; the contact is
    /// closed where > 0); nothing without contacts.
    fn contact_arguments(&self, _s: &LocalIn, _out: &mut [f64]) {}
}

/// The load of the roller battery for harmonic balance.
#[derive(Clone, Debug)]
pub struct BatteryLoad {
    /// Per roller i, `f_i(t) = λ (α_i cos Ωt + β_i sin Ωt)` e2 at P_{i+1}: `[α_i, β_i]`
    /// (all `[1, 0]`: the paper's equal, in-phase roller loads).
    pub rollers: [[f64; 2]; 8],
    /// A constant-shape generalized force `λ cos(Ωt) g` (model DOF order; empty: none), e.g.
    /// `M0 ψ ψᵀ B(0)` to force one mode only (the single-mode theory's loading).
    pub generalized: Vec<f64>,
}

impl BatteryLoad {
    /// The paper's loads: F cos Ωt e2 at every roller.
    pub fn rollers_in_phase() -> Self {
        BatteryLoad { rollers: [[1.0, 0.0]; 8], generalized: Vec::new() }
    }
    /// The roller loads of `sys`: in phase, or the travelling wave `λ cos(Ωt − φ_i)` =
    /// `λ (cos φ_i cos Ωt + sin φ_i sin Ωt)` at P_{i+1} ([`crate::model::load`]).
    pub fn rollers(sys: &System) -> Self {
        match &sys.phases {
            None => Self::rollers_in_phase(),
            Some(ph) => BatteryLoad { rollers: core::array::from_fn(|i| [ph[i].cos(), ph[i].sin()]), generalized: Vec::new() },
        }
    }
    /// The generalized force `λ cos Ωt M0 ψ (ψᵀ B(0))`: the roller loads' component on mode ψ
    /// at rest, and nothing on the other modes (ΨᵀM0Ψ = I). Under the travelling-wave load
    /// ψᵀB(0) is the modulus of the complex modal force (its phase is a time shift).
    pub fn single_mode(lin: &Linear, psi: &DVector<f64>) -> Self {
        // B(0) = −f0
        let g = &lin.m * psi * (-crate::model::load::modal_force(lin, psi).effective());
        BatteryLoad { rollers: [[0.0; 2]; 8], generalized: g.iter().copied().collect() }
    }
}

struct BatteryWork {
    x: Vec<f64>,
    xd: Vec<f64>,
    xdd: Vec<f64>,
    res: Vec<f64>,
    tan: [AngleTangent; 3],
}

/// The roller battery as an [`HbModel`] (module doc).
pub struct BatteryModel<'s> {
    /// The assembled system.
    pub sys: &'s System,
    lin: LinearSub,
    /// The load.
    pub load: BatteryLoad,
    tip2: f64,
    work: RefCell<BatteryWork>,
}

impl<'s> BatteryModel<'s> {
    /// The model of `sys` (linearization `lin`) under `load`.
    pub fn new(sys: &'s System, lin: &Linear, load: BatteryLoad) -> Self {
        let n = sys.n;
        let ny = n - N_ANGLES;
        let b0 = sys.beam_dof();
        let sub = |m: &DMatrix<f64>| m.view((N_ANGLES, N_ANGLES), (ny, ny)).into_owned();
        let mut p = DMatrix::zeros(ny, N_INTERFACE);
        for j in 0..N_INTERFACE {
            match sys.interface_dof(j) {
                Some(c) => p[(c - N_ANGLES, j)] = 1.0,
                None => {
                    for b in 0..sys.nb {
                        p[(b0 + b - N_ANGLES, j)] = sys.tip[b];
                    }
                }
            }
        }
        let g = if load.generalized.len() == n { DVector::from_iterator(ny, load.generalized[N_ANGLES..].iter().copied()) } else { DVector::zeros(ny) };
        let lin_sub = LinearSub { m: sub(&lin.m), c: sub(&lin.c), k: sub(&lin.k), p, g };
        let tip2 = sys.tip.iter().map(|t| t * t).sum();
        let work = BatteryWork { x: vec![0.0; n], xd: vec![0.0; n], xdd: vec![0.0; n], res: vec![0.0; n], tan: Default::default() };
        BatteryModel { sys, lin: lin_sub, load, tip2, work: RefCell::new(work) }
    }

    fn roller_loads(&self, s: &LocalIn) -> [f64; 8] {
        core::array::from_fn(|i| s.lambda * (self.load.rollers[i][0] * s.cos + self.load.rollers[i][1] * s.sin))
    }

    /// Writes q (and zero y) into the work vectors.
    fn set_angles(w: &mut BatteryWork, s: &LocalIn) {
        w.x.iter_mut().for_each(|v| *v = 0.0);
        w.xd.iter_mut().for_each(|v| *v = 0.0);
        w.xdd.iter_mut().for_each(|v| *v = 0.0);
        w.x[..N_ANGLES].copy_from_slice(s.q);
        w.xd[..N_ANGLES].copy_from_slice(s.qd);
        w.xdd[..N_ANGLES].copy_from_slice(s.qdd);
    }

    /// Embeds the interface values: contact nodes directly, the tip as `q_beam = v φ(1)/|φ(1)|²`
    /// (the angle rows see the beam only through v).
    fn set_interface(&self, w: &mut BatteryWork, s: &LocalIn) {
        let b0 = self.sys.beam_dof();
        for i in 0..8 {
            let c = self.sys.contact_dof[i];
            w.x[c] = s.u[i];
            w.xd[c] = s.ud[i];
            w.xdd[c] = s.udd[i];
        }
        for b in 0..self.sys.nb {
            let t = self.sys.tip[b] / self.tip2;
            w.x[b0 + b] = s.u[8] * t;
            w.xd[b0 + b] = s.ud[8] * t;
            w.xdd[b0 + b] = s.udd[8] * t;
        }
    }
}

impl HbModel for BatteryModel<'_> {
    fn nq(&self) -> usize {
        N_ANGLES
    }

    fn linear(&self) -> &LinearSub {
        &self.lin
    }

    fn interface_forces(&self, s: &LocalIn, n: &mut [f64], dn_dl: &mut [f64]) {
        let mut w = self.work.borrow_mut();
        let w = &mut *w;
        Self::set_angles(w, s);
        let loads = self.roller_loads(s);
        self.sys.residual_loads_into(&w.x, &w.xd, &w.xdd, &loads, &mut w.res);
        let b0 = self.sys.beam_dof();
        for i in 0..8 {
            n[i] = w.res[self.sys.contact_dof[i]];
            dn_dl[i] = 0.0;
        }
        // beam rows at y = 0: φ_b(1) n_9
        n[8] = (0..self.sys.nb).map(|b| self.sys.tip[b] * w.res[b0 + b]).sum::<f64>() / self.tip2;
        // ∂n_9/∂λ = −ĝ₂ Σ_i f̂_i (the load part of the beam rows)
        let fhat: f64 = (0..8).map(|i| self.load.rollers[i][0] * s.cos + self.load.rollers[i][1] * s.sin).sum();
        dn_dl[8] = -self.sys.g[1] * fhat;
    }

    fn local(&self, s: &LocalIn, out: &mut LocalOut, jac: bool) {
        let mut w = self.work.borrow_mut();
        let w = &mut *w;
        Self::set_angles(w, s);
        self.set_interface(w, s);
        let loads = self.roller_loads(s);
        let gen = &self.load.generalized;
        if !jac {
            self.sys.residual_loads_into(&w.x, &w.xd, &w.xdd, &loads, &mut w.res);
        } else {
            // ∂/∂ẍ, +∂/∂x, +∂/∂ẋ: the kernel's iteration-matrix blocks at (β', γ') = (0,0), (1,0), (0,1)
            for (t, (bp, gp)) in w.tan.iter_mut().zip([(0.0, 0.0), (1.0, 0.0), (0.0, 1.0)]) {
                self.sys.residual_tangent_loads_into(&w.x, &w.xd, &w.xdd, &loads, bp, gp, &mut w.res, t);
            }
            let [t0, t1, t2] = &w.tan;
            let (na, ni) = (N_ANGLES, N_INTERFACE);
            for i in 0..na {
                for j in 0..na {
                    out.dr_dq[2][i * na + j] = t0.a[i][j];
                    out.dr_dq[0][i * na + j] = t1.a[i][j] - t0.a[i][j];
                    out.dr_dq[1][i * na + j] = t2.a[i][j] - t0.a[i][j];
                }
                for j in 0..ni {
                    out.dr_du[2][i * ni + j] = t0.b[i][j];
                    out.dr_du[0][i * ni + j] = t1.b[i][j] - t0.b[i][j];
                    out.dr_du[1][i * ni + j] = t2.b[i][j] - t0.b[i][j];
                }
            }
            for i in 0..ni {
                for j in 0..na {
                    out.dn_dq[2][i * na + j] = t0.c[i][j];
                    out.dn_dq[0][i * na + j] = t1.c[i][j] - t0.c[i][j];
                    out.dn_dq[1][i * na + j] = t2.c[i][j] - t0.c[i][j];
                }
            }
            // ∂r/∂λ = −Σ_i f̂_i (J_Piᵀ e2)_θ − cos Ωt g_θ
            let cols = self.sys.roller_load_columns(&w.x);
            for k in 0..na {
                let mut v = 0.0;
                for i in 0..8 {
                    v -= (self.load.rollers[i][0] * s.cos + self.load.rollers[i][1] * s.sin) * cols[k][i];
                }
                if gen.len() == self.sys.n {
                    v -= s.cos * gen[k];
                }
                out.dr_dl[k] = v;
            }
        }
        out.r.copy_from_slice(&w.res[..N_ANGLES]);
        if gen.len() == self.sys.n {
            for k in 0..N_ANGLES {
                out.r[k] -= s.lambda * s.cos * gen[k];
            }
        }
    }

    fn full_state(&self, q: &[f64], y: &[f64]) -> Vec<f64> {
        q.iter().chain(y).copied().collect()
    }
}
