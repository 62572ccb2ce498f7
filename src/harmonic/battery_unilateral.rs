//! The roller battery under the unilateral contact law as an [`HbModel`] (SPEC §10, issue 23):
//! the clipped contact forces are nonlinear rows of the harmonic balance, never interface
//! forces (the pattern of [`crate::samples::UnilateralTwoDofCondensed`]).
//!
//! Equations (nondimensional, [`crate::model::system`]): the exact residual
//! `I(x, ẍ) + V(x, ẋ) + D ẋ + G(x) − Σ_i f_i(t) J_Piᵀ e2 = 0` with the contact forces
//! `F_i = max(K_i Δ_i, −n_i)` in G (`Δ_i = v_C ĝ₂ − p_c(i) + Σ_l ((R(θ_l) d_l)₂ − d_l₂)`, n_i the
//! static preload: the physical roller force is `N_i = f_c max(0, n_i + K_i Δ_i)`), and the end
//! stops if on. F_i acts on the angle rows, on the contact-node row p_c(i) and on the beam rows
//! (through v_C = φ(1)ᵀ q_b), so all of these coordinates are nonlinear here:
//! - q (n_q = 15 + N_b): the 7 angles, the 8 contact nodes p_c(1..8), the N_b beam modal
//!   coordinates (the beam could be condensed only if the clipped force did not act on it; its
//!   rows carry `φ_b(1) ĝ₂ Σ F_i`, so it stays in q: N_b = 2 by default, n_q = 17);
//! - y: the other cable nodes, a linear chain (consistent mass, tension, diagonal damping, no
//!   contact spring, no load): `M_yy ÿ + C_yy ẏ + K_yy y + P n = λ cos(Ωt) g_y` with
//!   `n = M_uq q̈ + C_uq q̇ + K_uq q` (the cable coupling of the interface nodes to the contact
//!   nodes; linear in q, independent of y and u, as [`HbModel::interface_forces`] requires);
//! - u = Pᵀ y: the y nodes with a nonzero entry of M0, C or K with a q coordinate, i.e. the
//!   cable nodes adjacent to the contact nodes (their neighbours along the cable that are not
//!   contact nodes themselves; 8–10 with the default mesh).
//!
//! `local` evaluates r (the q rows of the exact residual) with the exact kernel
//! [`System::residual_tangent_loads_into`] on the state assembled from (q, u) (other cable
//! nodes zero: the q rows do not see them), so the kinematics, the configuration-dependent
//! mass, the clipping and the stops are the System's own. Its exact piecewise derivatives:
//! - angle rows and columns: the kernel's variable blocks [`AngleTangent`] A, B̂, Ĉ (lifted
//!   rollers already without their spring; ∂/∂x, ∂/∂ẋ, ∂/∂ẍ from the kernel at
//!   (β', γ') = (1, 0), (0, 1), (0, 0));
//! - the other q rows against the non-angle q columns and u: the constant blocks of the
//!   linearization ([`Linear`] M0, C, K: exact there, the cable and beam being linear and Δ_i
//!   linear in p_c and v_C), minus `K_i w_i w_iᵀ` for each lifted roller (`F_i = −n_i`
//!   constant), `w_i = ∂Δ_i/∂(p_c, q_b) = (−e_c(i), ĝ₂ φ(1))` — the integrator's correction of
//!   D ([`AngleTangent::lifted`]).
//!
//! At a kink (`n_i + K_i Δ_i = 0`) the contact side's slope is taken (as
//! [`super::unilateral::clipped`]). [`HbModel::contact_arguments`] gives the unclipped `n_i + K_i Δ_i`
//! ([`System::contact_margins`]) for the lift-off margin, the switching instants and the
//! located monodromy. With bilateral contact, or unilateral without lift-off, the model is the
//! same system as [`super::model::BatteryModel`] condensed differently: both harmonic
//! balances have the same solution (tests/battery_unilateral.rs).

use super::model::{BatteryLoad, HbModel, LinearSub, LocalIn, LocalOut};
use super::residual::{Hb, SingularSubsystem, Want};
use crate::model::system::{AngleTangent, N_ANGLES};
use crate::model::{Linear, System};
use nalgebra::{DMatrix, DVector};
use std::cell::RefCell;

struct Work {
    x: [Vec<f64>; 3],
    res: Vec<f64>,
    tan: [AngleTangent; 3],
}

/// The battery with clipped contacts as an [`HbModel`] (module doc).
pub struct UnilateralBatteryModel<'s> {
    /// The assembled system (its `unilateral` and `stops_on` choose the laws).
    pub sys: &'s System,
    /// The load.
    pub load: BatteryLoad,
    /// DOF index of each q coordinate (angles, contact nodes, beam).
    pub q_dof: Vec<usize>,
    /// DOF index of each y coordinate (the other cable nodes).
    pub y_dof: Vec<usize>,
    /// DOF index of each interface coordinate u (a subset of y).
    pub u_dof: Vec<usize>,
    lin: LinearSub,
    /// Constant blocks (M0, C, K) of the q rows on the q columns (n_q × n_q) and on u (n_q × n_u).
    qq: [DMatrix<f64>; 3],
    qu: [DMatrix<f64>; 3],
    /// (M0, C, K) of the u rows on the q columns (n_u × n_q): n = K q + C q̇ + M q̈.
    uq: [DMatrix<f64>; 3],
    work: RefCell<Work>,
}

impl<'s> UnilateralBatteryModel<'s> {
    /// The model of `sys` (its linearization `lin`, from [`Linear::new`]) under `load`.
    pub fn new(sys: &'s System, lin: &Linear, load: BatteryLoad) -> Self {
        let n = sys.n;
        let b0 = sys.beam_dof();
        let mut q_dof: Vec<usize> = (0..N_ANGLES).collect();
        q_dof.extend_from_slice(&sys.contact_dof);
        q_dof.extend(b0..b0 + sys.nb);
        let y_dof: Vec<usize> = (N_ANGLES..b0).filter(|d| !sys.contact_dof.contains(d)).collect();
        let mats = [&lin.k, &lin.c, &lin.m];
        let couples = |a: usize, b: usize| mats.iter().any(|m| m[(a, b)] != 0.0 || m[(b, a)] != 0.0);
        let u_dof: Vec<usize> = y_dof.iter().copied().filter(|&j| q_dof.iter().any(|&c| couples(j, c))).collect();
        let (ny, nu) = (y_dof.len(), u_dof.len());
        let block = |m: &DMatrix<f64>, r: &[usize], c: &[usize]| DMatrix::from_fn(r.len(), c.len(), |i, j| m[(r[i], c[j])]);
        let mut p = DMatrix::zeros(ny, nu);
        for (j, d) in u_dof.iter().enumerate() {
            if let Some(i) = y_dof.iter().position(|e| e == d) {
                p[(i, j)] = 1.0;
            }
        }
        let gen = &load.generalized;
        let g = if gen.len() == n { DVector::from_iterator(ny, y_dof.iter().map(|&d| gen[d])) } else { DVector::zeros(ny) };
        let sub = LinearSub { m: block(&lin.m, &y_dof, &y_dof), c: block(&lin.c, &y_dof, &y_dof), k: block(&lin.k, &y_dof, &y_dof), p, g };
        let qq = mats.map(|m| block(m, &q_dof, &q_dof));
        let qu = mats.map(|m| block(m, &q_dof, &u_dof));
        let uq = mats.map(|m| block(m, &u_dof, &q_dof));
        let work = Work { x: [vec![0.0; n], vec![0.0; n], vec![0.0; n]], res: vec![0.0; n], tan: Default::default() };
        UnilateralBatteryModel { sys, load, q_dof, y_dof, u_dof, lin: sub, qq, qu, uq, work: RefCell::new(work) }
    }

    fn roller_loads(&self, s: &LocalIn) -> [f64; 8] {
        core::array::from_fn(|i| s.lambda * (self.load.rollers[i][0] * s.cos + self.load.rollers[i][1] * s.sin))
    }

    /// The full states x, ẋ, ẍ of the sample (q and u placed, the other cable nodes zero).
    fn assemble(&self, w: &mut Work, s: &LocalIn) {
        let src = [(s.q, s.u), (s.qd, s.ud), (s.qdd, s.udd)];
        for (x, (q, u)) in w.x.iter_mut().zip(src) {
            x.iter_mut().for_each(|v| *v = 0.0);
            for (&d, &v) in self.q_dof.iter().zip(q) {
                x[d] = v;
            }
            for (&d, &v) in self.u_dof.iter().zip(u) {
                x[d] = v;
            }
        }
    }

    /// The full state (DOF order) of a sample's q alone (y = 0): the contact deflections
    /// depend only on q.
    fn state_of_q(&self, q: &[f64]) -> Vec<f64> {
        let mut x = vec![0.0; self.sys.n];
        for (&d, &v) in self.q_dof.iter().zip(q) {
            x[d] = v;
        }
        x
    }

    /// The coefficients (slots × n_q) of this model's q from full coefficients (slots × n, DOF
    /// order; e.g. [`super::outputs::full_coefficients`] of a [`super::model::BatteryModel`]
    /// solution): the start of a solve from another condensation of the same system.
    pub fn q_from_full(&self, x: &[f64]) -> Vec<f64> {
        let n = self.sys.n;
        let slots = x.len() / n.max(1);
        let mut z = Vec::with_capacity(slots * self.q_dof.len());
        for s in 0..slots {
            z.extend(self.q_dof.iter().map(|&d| x[s * n + d]));
        }
        z
    }

    /// The full coefficients (slots × n, DOF order) of the solution z of `hb` at (Ω, λ).
    pub fn full_coefficients(&self, hb: &Hb<Self>, z: &[f64], big_omega: f64, lambda: f64) -> Result<Vec<f64>, SingularSubsystem> {
        let e = hb.eval(z, big_omega, lambda, Want::default())?;
        let y = hb.y_coefficients(&e, lambda);
        let (n, nq, ny) = (self.sys.n, self.q_dof.len(), self.y_dof.len());
        let nh = hb.basis.nh();
        let mut x = vec![0.0; nh * n];
        for s in 0..nh {
            for (i, &d) in self.q_dof.iter().enumerate() {
                x[s * n + d] = z[s * nq + i];
            }
            for (i, &d) in self.y_dof.iter().enumerate() {
                x[s * n + d] = y[s * ny + i];
            }
        }
        Ok(x)
    }
}

impl HbModel for UnilateralBatteryModel<'_> {
    fn nq(&self) -> usize {
        self.q_dof.len()
    }

    fn linear(&self) -> &LinearSub {
        &self.lin
    }

    fn interface_forces(&self, s: &LocalIn, n: &mut [f64], dn_dl: &mut [f64]) {
        let nq = self.q_dof.len();
        for j in 0..self.u_dof.len() {
            let mut v = 0.0;
            for c in 0..nq {
                v += self.uq[0][(j, c)] * s.q[c] + self.uq[1][(j, c)] * s.qd[c] + self.uq[2][(j, c)] * s.qdd[c];
            }
            n[j] = v;
            dn_dl[j] = 0.0;
        }
    }

    fn local(&self, s: &LocalIn, out: &mut LocalOut, jac: bool) {
        let sys = self.sys;
        let mut w = self.work.borrow_mut();
        let w = &mut *w;
        self.assemble(w, s);
        let loads = self.roller_loads(s);
        let gen = &self.load.generalized;
        let has_gen = gen.len() == sys.n;
        let (nq, nu, na) = (self.q_dof.len(), self.u_dof.len(), N_ANGLES);
        if !jac {
            sys.residual_loads_into(&w.x[0], &w.x[1], &w.x[2], &loads, &mut w.res);
        } else {
            for (t, (bp, gp)) in w.tan.iter_mut().zip([(0.0, 0.0), (1.0, 0.0), (0.0, 1.0)]) {
                sys.residual_tangent_loads_into(&w.x[0], &w.x[1], &w.x[2], &loads, bp, gp, &mut w.res, t);
            }
            let [t0, t1, t2] = &w.tan;
            // derivative order d = 0 (x), 1 (ẋ), 2 (ẍ) of the kernel's blocks
            let pick = |d: usize, a: f64, b: f64, c: f64| match d {
                0 => b - a,
                1 => c - a,
                _ => a,
            };
            let nb = sys.nb;
            for d in 0..3 {
                let dq = &mut out.dr_dq[d];
                let du = &mut out.dr_du[d];
                dq.iter_mut().for_each(|v| *v = 0.0);
                du.iter_mut().for_each(|v| *v = 0.0);
                // constant blocks: the non-angle rows on the non-angle q columns and on u
                // (qq, qu hold K, C, M0 for d = 0, 1, 2)
                let cm = &self.qq[d];
                let cu = &self.qu[d];
                for i in na..nq {
                    for j in na..nq {
                        dq[i * nq + j] = cm[(i, j)];
                    }
                    for j in 0..nu {
                        du[i * nu + j] = cu[(i, j)];
                    }
                }
                // the kernel's variable blocks: A (angles), B̂ (angle rows on contact nodes and
                // the tip), Ĉ (contact-node and tip rows on the angles)
                for i in 0..na {
                    for j in 0..na {
                        dq[i * nq + j] = pick(d, t0.a[i][j], t1.a[i][j], t2.a[i][j]);
                    }
                    for c in 0..8 {
                        dq[i * nq + na + c] = pick(d, t0.b[i][c], t1.b[i][c], t2.b[i][c]);
                    }
                    let bt = pick(d, t0.b[i][8], t1.b[i][8], t2.b[i][8]);
                    for b in 0..nb {
                        dq[i * nq + na + 8 + b] = sys.tip[b] * bt;
                    }
                }
                for j in 0..na {
                    for c in 0..8 {
                        dq[(na + c) * nq + j] = pick(d, t0.c[c][j], t1.c[c][j], t2.c[c][j]);
                    }
                    let ct = pick(d, t0.c[8][j], t1.c[8][j], t2.c[8][j]);
                    for b in 0..nb {
                        dq[(na + 8 + b) * nq + j] = sys.tip[b] * ct;
                    }
                }
            }
            // lifted rollers: the constant K block holds their spring K_i w_i w_iᵀ; remove it
            let g2 = sys.g[1];
            for i in 0..8 {
                if !t0.lifted[i] {
                    continue;
                }
                let mut wv = vec![0.0; nq];
                wv[na + i] = -1.0;
                for b in 0..nb {
                    wv[na + 8 + b] = g2 * sys.tip[b];
                }
                let k = sys.contact_k[i];
                for r in na..nq {
                    for c in na..nq {
                        out.dr_dq[0][r * nq + c] -= k * wv[r] * wv[c];
                    }
                }
            }
            // n is linear in q: its constant blocks
            for d in 0..3 {
                for j in 0..nu {
                    for c in 0..nq {
                        out.dn_dq[d][j * nq + c] = self.uq[d][(j, c)];
                    }
                }
            }
            // ∂r/∂λ: −Σ_i f̂_i J_Piᵀ e2 (angles: the configuration's columns; beam: ĝ₂ φ(1);
            // cable: none) − cos Ωt g
            let fhat: [f64; 8] = core::array::from_fn(|i| self.load.rollers[i][0] * s.cos + self.load.rollers[i][1] * s.sin);
            let cols = sys.roller_load_columns(&w.x[0]);
            out.dr_dl.iter_mut().for_each(|v| *v = 0.0);
            for k in 0..na {
                out.dr_dl[k] = -(0..8).map(|i| fhat[i] * cols[k][i]).sum::<f64>();
            }
            let fs: f64 = fhat.iter().sum();
            for b in 0..nb {
                out.dr_dl[na + 8 + b] = -g2 * sys.tip[b] * fs;
            }
            if has_gen {
                for (k, &dof) in self.q_dof.iter().enumerate() {
                    out.dr_dl[k] -= s.cos * gen[dof];
                }
            }
        }
        for (k, &dof) in self.q_dof.iter().enumerate() {
            out.r[k] = w.res[dof] - if has_gen { s.lambda * s.cos * gen[dof] } else { 0.0 };
        }
    }

    fn full_state(&self, q: &[f64], y: &[f64]) -> Vec<f64> {
        let mut x = vec![0.0; self.sys.n];
        for (&d, &v) in self.q_dof.iter().zip(q) {
            x[d] = v;
        }
        for (&d, &v) in self.y_dof.iter().zip(y) {
            x[d] = v;
        }
        x
    }

    fn n_contacts(&self) -> usize {
        8
    }

    fn contact_arguments(&self, s: &LocalIn, out: &mut [f64]) {
        let m = self.sys.contact_margins(&self.state_of_q(s.q));
        out[..8].copy_from_slice(&m);
    }
}
