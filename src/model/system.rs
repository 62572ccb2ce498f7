//! The nondimensional roller battery system and its exact equations of motion (paper §2.2–2.3).
//!
//! DOF order (SPEC §2): `x = [θA1..θA4, θB1, θB2, θC, p2..p_ne, q1..q_Nb]`, N_s = 7 + (ne−1) + N_b.
//! With radiating cable ends ([`crate::model::params::CableEnds::Radiating`], issue 25) the end
//! nodes are DOFs too: `x = [θ…, p1..p_{ne+1}, q…]`, N_s = 7 + (ne+1) + N_b, and each end node
//! carries the dashpot `√(N0 ρA_c)` of the semi-infinite string beyond it in the per-DOF
//! damping `D` (so `D ẋ` stays diagonal; it is no longer proportional to M or K).
//! Lengths are scaled by L_hb, time by `t_c = sqrt(ρA_hb L_hb⁴ / EI_hb)`, forces by
//! `f_c = ρA_hb L_hb² / t_c²`, energies by `f_c L_hb`.
//!
//! Exact kinematics in the battery frame (e1, e2), with `ĝ = e2⁰ = (sin φ_R, cos φ_R)`:
//! `r_C = v_C ĝ`, `v_C = Σ φ_b(1) q_b`, `r_B = r_C + R(θ_C) b`, `r_A = r_B + R(θ_B) a`,
//! `r_P = r_A + R(θ_A) p`, where b, a, p are the reference offsets of SPEC §2. Each point is a
//! chain `r = v_C ĝ + Σ_k R(θ_k) d_k`, hence exactly
//! `ṙ = v̇_C ĝ + Σ θ̇_k R(θ_k) S d_k` and `r̈ = v̈_C ĝ + Σ (θ̈_k R(θ_k) S d_k − θ̇_k² R(θ_k) d_k)`
//! with S the rotation by +90°.
//!
//! Lagrange's equations (paper eq. 6) for point masses are `Σ m (∂r/∂x)ᵀ r̈` (holonomic chain), so
//! the exact equations of motion read
//! `I(x, ẍ) + V(x, ẋ) + D ẋ + G(x) − λ cos(Ωt) B(x) = 0` with
//! - `I = Σ m Jᵀ (ĝ v̈ + Σ θ̈_k R S d_k) + M_c p̈ + (I + m_tb φ(1)φ(1)ᵀ) q̈` (eqs. 3, 4),
//! - `V = Σ m Jᵀ (−Σ θ̇_k² R d_k)`,
//! - `G = Σ K_i Δ_i ∂Δ_i/∂x + K_c p + diag(β_b⁴) q` with `Δ_i = u_Pi·e2 − w_i` (eqs. 1, 2),
//! - `B = Σ_i J_Pi(x)ᵀ e2`: generalized force of unit loads e2 at the rollers (§2.2).
//!
//! Two piecewise-smooth laws beyond the paper (both off or inactive by default, and then
//! bit-identical to the equations above):
//! - unilateral contact (SPEC §10, issue 23, [`crate::model::params::ContactLaw`]): the spring
//!   force `K_i Δ_i` becomes `F_i = max(K_i Δ_i, −n_i)`, n_i = N_i,static / f_c the static
//!   preload, i.e. the physical `N_i = max(0, N_i,static + K_i f_c Δ_i)`; its potential is
//!   `½ K_i Δ_i²` above lift-off and `−n_i Δ_i − n_i²/(2K_i)` below;
//! - balancer end stops (issue 26, [`crate::model::params::Stops`]): on each angle θ_k a
//!   moment `k_s (θ_k ∓ θ_s) + c_s θ̇_k` while |θ_k| > θ_s (potential `½ k_s (|θ_k| − θ_s)²`).
//!
//! - rope-profile excitation (issue 25, SPEC §11, [`System::set_profile_excitation`]): the roller
//!   values of the kernels are the offsets `K_i δ̂_i(t)` of the spring forces,
//!   `F_i = K_i (Δ_i + δ̂_i(t))` (then clipped as a whole, `max(F_i, −n_i)`), acting on roller
//!   and rope node as the spring itself does, instead of external loads `f_i e2` at P_i.
//!
//! The residual and tangent kernels use the exact piecewise derivatives (the branch is chosen
//! by the state; at the switch the force is continuous, its slope jumps).
//!
//! All four are generic over [`Scalar`], so the same code is the exact model (f64) and its
//! Taylor expansion (jets, [`crate::scalar::Jet`]).

use super::beam::cantilever_basis;
use super::mesh::CableMesh;
use super::params::{ParamError, Params};
use crate::scalar::Scalar;

/// Names of the 14 physical points, in the order used by [`System::points`].
pub const POINT_NAMES: [&str; 15] =
    ["P1", "P2", "P3", "P4", "P5", "P6", "P7", "P8", "A1", "A2", "A3", "A4", "B1", "B2", "C"];

/// A point of the battery as a chain of rotating offsets `r = v_C ĝ + Σ R(θ_k) d_k`.
#[derive(Clone, Debug)]
pub struct Chain {
    /// Number of links (3 for P, 2 for A, 1 for B, 0 for C).
    pub len: usize,
    /// (angle DOF index, nondimensional reference offset in the battery frame).
    pub links: [(usize, [f64; 2]); 3],
}

impl Chain {
    /// Reference position relative to C (nondimensional, battery frame).
    pub fn reference(&self) -> [f64; 2] {
        let mut r = [0.0; 2];
        for &(_, d) in &self.links[..self.len] {
            r[0] += d[0];
            r[1] += d[1];
        }
        r
    }
}

/// Characteristic scales of paper §2.3.
#[derive(Clone, Copy, Debug)]
pub struct Scales {
    /// Characteristic time t_c [s].
    pub tc: f64,
    /// Characteristic length L_hb [m].
    pub length: f64,
    /// Characteristic force f_c [N].
    pub force: f64,
}

/// Number of angle DOFs (θA1..θA4, θB1, θB2, θC), the first DOFs: M(x), V(x, ẋ) and B(x)
/// depend on the configuration only through them and V only on their rates.
pub const N_ANGLES: usize = 7;

/// Number of interface coordinates of [`AngleTangent`]: the 8 contact nodes and the beam tip.
pub const N_INTERFACE: usize = 9;

/// The configuration-dependent blocks of the generalized-α iteration matrix
/// `S = ∂r/∂ẍ + γ' ∂r/∂ẋ + β' ∂r/∂x` (exact residual r of [`System::residual_into`]).
///
/// With the angles first, `S = [[A, B], [C, D]]`: the block D of the other DOFs (cable, beam) is
/// constant, `D = (M0 + γ' C + β' K)` restricted to them (consistent cable mass and tension,
/// beam modal mass and stiffness, the tip mass and the contact springs, which are linear in the
/// cable and beam coordinates). The angle rows depend on the other DOFs only through the 8
/// contact nodes p_c(i) and the beam tip `v_C = φ(1)ᵀ q` (v and v̈), and the other rows depend
/// on the angles only in the contact-node rows (−K_i Δ_i) and through the tip (the beam rows are
/// `φ_b(1) Σ m ĝᵀ r̈ + …`). So `B = B̂ Pᵀ` and `C = P Ĉ` with the 9 interface columns
/// `P = [e_c(1) … e_c(8), φ(1)]` (beam part of the last one): A (7×7), B̂ (7×9) and Ĉ (9×7)
/// are all that changes with the state.
#[derive(Clone, Debug, Default)]
pub struct AngleTangent {
    /// β' = h² β (1 − α_f)/(1 − α_m) (factor of ∂/∂x).
    pub bp: f64,
    /// γ' = h γ (1 − α_f)/(1 − α_m) (factor of ∂/∂ẋ).
    pub gp: f64,
    /// A[i][j] = S(angle i, angle j).
    pub a: [[f64; N_ANGLES]; N_ANGLES],
    /// B̂[i][j]: angle row i, interface column j (S(θ_i, p_c(j)) for j < 8; the tip column:
    /// S(θ_i, q_b) = φ_b(1) B̂[i][8]).
    pub b: [[f64; N_INTERFACE]; N_ANGLES],
    /// Ĉ[i][j]: interface row i, angle column j (S(p_c(i), θ_j) for i < 8; the tip row:
    /// S(q_b, θ_j) = φ_b(1) Ĉ[8][j]).
    pub c: [[f64; N_ANGLES]; N_INTERFACE],
    /// Rollers lifted off (unilateral contact, `K_i Δ_i < −n_i`): their contact force is the
    /// constant −n_i, so the constant block D (built with every contact spring) is too stiff
    /// by `β' K_i u_i u_iᵀ` in the interface coordinates, `u_i = e_c(i) − ĝ₂ e_tip`
    /// (`∂Δ_i/∂(p_c, v) = (−1, ĝ₂)`): the integrator corrects D on the interface.
    pub lifted: [bool; 8],
}

impl AngleTangent {
    fn clear(&mut self) {
        self.lifted = [false; 8];
        self.a = [[0.0; N_ANGLES]; N_ANGLES];
        self.b = [[0.0; N_INTERFACE]; N_ANGLES];
        self.c = [[0.0; N_ANGLES]; N_INTERFACE];
    }
}

/// The branches of the piecewise laws (unilateral contact, end stops), given to the kernels
/// to hold them fixed over a time step: the event-driven integrator keeps each law smooth
/// within a step and switches only at located instants. Without them the kernels choose the
/// branch from the state.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Branches {
    /// Roller i lifted off (force −n_i) rather than in contact (force K_i Δ_i); always false
    /// with bilateral contact.
    pub lifted: [bool; 8],
    /// End stop of angle k: 0 free, +1 engaged at +θ_s, −1 engaged at −θ_s (0 without stops).
    pub stop: [i8; N_ANGLES],
}

/// The assembled nondimensional system.
#[derive(Clone, Debug)]
pub struct System {
    /// Number of DOFs N_s.
    pub n: usize,
    /// Number of cable elements.
    pub ne: usize,
    /// Number of beam modes.
    pub nb: usize,
    /// Scales.
    pub scales: Scales,
    /// Points P1..P8, A1..A4, B1, B2 (C is the chain of length 0).
    pub chains: Vec<Chain>,
    /// Nondimensional point masses of [`Self::chains`] (mP, mA, mB).
    pub masses: Vec<f64>,
    /// Nondimensional contact stiffnesses K_i.
    pub contact_k: [f64; 8],
    /// DOF index of the cable node under P_i.
    pub contact_dof: [usize; 8],
    /// e2⁰ in the battery frame: (sin φ_R, cos φ_R).
    pub g: [f64; 2],
    /// φ_b(1) for b = 1..N_b.
    pub tip: Vec<f64>,
    /// β_b⁴ (nondimensional beam modal stiffnesses).
    pub beta4: Vec<f64>,
    /// Nondimensional tip mass m_tb.
    pub m_tb: f64,
    /// Cable elements: (left DOF or None at a support, right DOF or None, nondimensional length).
    pub cable_elements: Vec<(Option<usize>, Option<usize>, f64)>,
    /// Nondimensional pretension N0/f_c.
    pub tension: f64,
    /// Nondimensional cable mass ρA_c/ρA_hb.
    pub cable_mu: f64,
    /// Nondimensional per-DOF damping d_l.
    pub damping: Vec<f64>,
    /// Cable mesh (dimensional abscissae in m).
    pub mesh: CableMesh,
    /// Unilateral contact ([`crate::model::params::ContactLaw::Unilateral`]).
    pub unilateral: bool,
    /// Nondimensional static preloads n_i = N_i,static / f_c of the rollers (staticLoads).
    pub preload: [f64; 8],
    /// End stops on.
    pub stops_on: bool,
    /// Stop travel θ_s per angle DOF [rad].
    pub stop_angle: [f64; N_ANGLES],
    /// Nondimensional stop stiffness k_s / (f_c L_hb) per angle DOF.
    pub stop_k: [f64; N_ANGLES],
    /// Nondimensional stop damping c_s / (t_c f_c L_hb) per angle DOF.
    pub stop_c: [f64; N_ANGLES],
    /// Phases φ_i = 2π s_i / L_per of the travelling-wave roller loads `λ cos(Ωt − φ_i)` at
    /// P1..P8 ([`crate::model::load`]); `None`: the paper's in-phase loads `λ cos Ωt`.
    pub phases: Option<[f64; 8]>,
    /// Rope-profile excitation (issue 25, [`Self::set_profile_excitation`]): the roller
    /// values `f_i` of the kernels are then the offsets `K_i δ̂_i(t)` of the contact springs,
    /// `F_i = K_i (Δ_i + δ̂_i(t))` (clipped as a whole under the unilateral law), not external
    /// loads at P_i. false (the default): external loads `f_i e2` at P_i (the paper's).
    pub profile: bool,
    /// Radiating cable ends ([`crate::model::params::CableEnds::Radiating`]): the end nodes are
    /// DOFs with the dashpot [`Self::end_dashpot`] each; false: fixed supports (the paper's).
    pub radiating: bool,
    /// Nondimensional end dashpot `√(N0 ρA_c) L_hb² / (t_c f_c L_hb)` of a semi-infinite string
    /// (0 with fixed ends).
    pub end_dashpot: f64,
}

/// DOF names in SPEC order.
pub fn dof_names(ne: usize, nb: usize) -> Vec<String> {
    dof_names_ends(ne, nb, false)
}

/// DOF names in SPEC order, with the end nodes p1 and p_{ne+1} among them when `radiating`.
pub fn dof_names_ends(ne: usize, nb: usize, radiating: bool) -> Vec<String> {
    let mut v: Vec<String> = ["θA1", "θA2", "θA3", "θA4", "θB1", "θB2", "θC"].iter().map(|s| s.to_string()).collect();
    let (first, last) = if radiating { (1, ne + 1) } else { (2, ne) };
    for i in first..=last {
        v.push(format!("p{i}"));
    }
    for b in 1..=nb {
        v.push(format!("q{b}"));
    }
    v
}

/// DOF of cable node `node` of `ne` elements: the fixed supports (nodes 0 and ne) have none
/// unless the ends radiate; the interior node i is DOF `7 + i − 1` (fixed) or `7 + i`.
fn node_dof_of(node: usize, ne: usize, radiating: bool) -> Option<usize> {
    if radiating {
        Some(7 + node)
    } else if node == 0 || node == ne {
        None
    } else {
        Some(7 + node - 1)
    }
}

impl System {
    /// Validate `p` and assemble the nondimensional system.
    pub fn new(p: &Params) -> Result<System, ParamError> {
        p.validate()?;
        let l = p.beam_length;
        let tc = (p.beam_mass * l.powi(4) / p.beam_ei).sqrt();
        let fc = p.beam_ei / (l * l);
        let e0 = fc * l; // energy scale
        let mscale = p.beam_mass * l; // mass scale
        let scales = Scales { tc, length: l, force: fc };

        let mut chains = Vec::with_capacity(14);
        let mut masses = Vec::with_capacity(14);
        let sgn = |left: bool| if left { -1.0 } else { 1.0 };
        let off_b = |k: usize| [sgn(k == 0) * p.d_b[k] / l, -p.h_b[k] / l];
        let off_a = |j: usize| [sgn(j % 2 == 0) * p.d_a[j] / l, -p.h_a[j] / l];
        let off_p = |i: usize| [sgn(i % 2 == 0) * p.d_p[i] / l, -p.h_p[i] / l];
        for i in 0..8 {
            let j = i / 2;
            let k = j / 2;
            chains.push(Chain { len: 3, links: [(6, off_b(k)), (4 + k, off_a(j)), (j, off_p(i))] });
            masses.push(p.m_p[i] / mscale);
        }
        for j in 0..4 {
            let k = j / 2;
            chains.push(Chain { len: 2, links: [(6, off_b(k)), (4 + k, off_a(j)), (0, [0.0; 2])] });
            masses.push(p.m_a[j] / mscale);
        }
        for k in 0..2 {
            chains.push(Chain { len: 1, links: [(6, off_b(k)), (0, [0.0; 2]), (0, [0.0; 2])] });
            masses.push(p.m_b[k] / mscale);
        }

        let xp = p.contact_abscissae();
        let mesh = CableMesh::new(&xp, p.span_left, p.span_right, p.ne);
        let ne = p.ne;
        let nb = p.nb;
        let radiating = p.cable_ends == super::params::CableEnds::Radiating;
        let n_cable = if radiating { ne + 1 } else { ne - 1 };
        let n = 7 + n_cable + nb;
        let node_dof = |node: usize| node_dof_of(node, ne, radiating);
        let mut cable_elements = Vec::with_capacity(ne);
        for e in 0..ne {
            cable_elements.push((node_dof(e), node_dof(e + 1), (mesh.node_x[e + 1] - mesh.node_x[e]) / l));
        }
        let mut contact_dof = [0usize; 8];
        for i in 0..8 {
            contact_dof[i] = node_dof(mesh.contact_node[i]).expect("contact nodes are interior");
        }
        let (tip, beta4) = cantilever_basis(nb);
        let mut contact_k = [0.0; 8];
        for i in 0..8 {
            contact_k[i] = p.contact_stiffness[i] * l / fc;
        }
        // Rayleigh coefficients: angles d/(t_c E0), translations d L²/(t_c E0).
        let mut damping = vec![0.0; n];
        for j in 0..4 {
            damping[j] = p.damping.theta_a[j] / (tc * e0);
        }
        for k in 0..2 {
            damping[4 + k] = p.damping.theta_b[k] / (tc * e0);
        }
        damping[6] = p.damping.theta_c / (tc * e0);
        for d in damping.iter_mut().take(7 + n_cable).skip(7) {
            *d = p.damping.cable * l * l / (tc * e0);
        }
        for d in damping.iter_mut().skip(7 + n_cable) {
            *d = p.damping.beam * l * l / (tc * e0);
        }
        // Radiating ends (issue 25): the semi-infinite string's impedance c = √(N0 ρA_c)
        // [N s/m] as a dashpot to ground at each end node, scaled as the translational damping.
        let end_dashpot = if radiating {
            super::params::CableEnds::string_impedance(p.cable_tension, p.cable_mass) * l * l / (tc * e0)
        } else {
            0.0
        };
        if radiating {
            damping[7] += end_dashpot;
            damping[7 + ne] += end_dashpot;
        }
        let sys = System {
            n,
            ne,
            nb,
            scales,
            chains,
            masses,
            contact_k,
            contact_dof,
            g: [p.phi_r.sin(), p.phi_r.cos()],
            tip,
            beta4,
            m_tb: p.m_tb / mscale,
            cable_elements,
            tension: p.cable_tension / fc,
            cable_mu: p.cable_mass / p.beam_mass,
            damping,
            mesh,
            phases: roller_phases(p),
            profile: false,
            radiating,
            end_dashpot,
            unilateral: p.contact == super::params::ContactLaw::Unilateral,
            preload: p.static_loads.per_roller_loads(p.cable_tension, &xp).map(|n| n / fc),
            stops_on: p.stops.enabled,
            stop_angle: p.stops.angle,
            stop_k: p.stops.stiffness.map(|k| k / e0),
            stop_c: p.stops.damping.map(|c| c / (tc * e0)),
        };
        Ok(sys)
    }

    /// First beam DOF index.
    #[inline]
    pub fn beam_dof(&self) -> usize {
        if self.radiating {
            7 + self.ne + 1
        } else {
            7 + self.ne - 1
        }
    }

    /// DOF of cable node `node` (0 = left end, ne = right end); `None` for a fixed support.
    #[inline]
    pub fn node_dof(&self, node: usize) -> Option<usize> {
        node_dof_of(node, self.ne, self.radiating)
    }

    /// DOF names in SPEC order (with p1, p_{ne+1} under radiating ends).
    pub fn dof_names(&self) -> Vec<String> {
        dof_names_ends(self.ne, self.nb, self.radiating)
    }

    /// Beam tip displacement `v_C = Σ φ_b(1) q_b`.
    #[inline]
    fn tip_of<T: Scalar>(&self, x: &[T]) -> T {
        let b0 = self.beam_dof();
        let mut v = T::cst(0.0);
        for b in 0..self.nb {
            v += x[b0 + b].scale(self.tip[b]);
        }
        v
    }

    /// sin and cos of the seven angles.
    #[inline]
    fn trig<T: Scalar>(x: &[T]) -> [(T, T); 7] {
        let mut sc = [(T::cst(0.0), T::cst(1.0)); 7];
        for (k, item) in sc.iter_mut().enumerate() {
            *item = x[k].sin_cos();
        }
        sc
    }

    /// Adds `I(x, ẍ)`: the inertial generalized forces (configuration-dependent mass matrix
    /// times ẍ) to `out`.
    pub fn add_inertia<T: Scalar>(&self, x: &[T], xdd: &[T], out: &mut [T]) {
        let sc = Self::trig(x);
        let vdd = self.tip_of(xdd);
        let b0 = self.beam_dof();
        for (ch, &m) in self.chains.iter().zip(&self.masses) {
            if m == 0.0 {
                continue;
            }
            let mut e = [[T::cst(0.0); 2]; 3];
            let mut acc = [vdd.scale(self.g[0]), vdd.scale(self.g[1])];
            for (l, &(k, d)) in ch.links[..ch.len].iter().enumerate() {
                let (s, c) = sc[k];
                // R(θ) S d = (−c d1 − s d0, c d0 − s d1)
                e[l] = [-(c.scale(d[1]) + s.scale(d[0])), c.scale(d[0]) - s.scale(d[1])];
                acc[0] += e[l][0] * xdd[k];
                acc[1] += e[l][1] * xdd[k];
            }
            self.project(ch, &e, &acc, m, out, b0);
        }
        // Linear parts: cable mass matrix, beam modal masses and the tip mass m_tb.
        for &(a, b, le) in &self.cable_elements {
            let w = self.cable_mu * le / 6.0;
            let pa = a.map(|i| xdd[i]).unwrap_or(T::cst(0.0));
            let pb = b.map(|i| xdd[i]).unwrap_or(T::cst(0.0));
            if let Some(i) = a {
                out[i] += (pa.scale(2.0) + pb).scale(w);
            }
            if let Some(i) = b {
                out[i] += (pa + pb.scale(2.0)).scale(w);
            }
        }
        for bb in 0..self.nb {
            out[b0 + bb] += xdd[b0 + bb] + vdd.scale(self.m_tb * self.tip[bb]);
        }
    }

    /// Adds `m Jᵀ acc` of one point to `out`.
    #[inline]
    fn project<T: Scalar>(&self, ch: &Chain, e: &[[T; 2]; 3], acc: &[T; 2], m: f64, out: &mut [T], b0: usize) {
        for (l, &(k, _)) in ch.links[..ch.len].iter().enumerate() {
            out[k] += (e[l][0] * acc[0] + e[l][1] * acc[1]).scale(m);
        }
        let ga = (acc[0].scale(self.g[0]) + acc[1].scale(self.g[1])).scale(m);
        for bb in 0..self.nb {
            out[b0 + bb] += ga.scale(self.tip[bb]);
        }
    }

    /// Adds `V(x, ẋ)`: the velocity-quadratic (centripetal) generalized forces.
    pub fn add_velocity<T: Scalar>(&self, x: &[T], xd: &[T], out: &mut [T]) {
        let sc = Self::trig(x);
        let b0 = self.beam_dof();
        for (ch, &m) in self.chains.iter().zip(&self.masses) {
            if m == 0.0 {
                continue;
            }
            let mut e = [[T::cst(0.0); 2]; 3];
            let mut acc = [T::cst(0.0); 2];
            for (l, &(k, d)) in ch.links[..ch.len].iter().enumerate() {
                let (s, c) = sc[k];
                e[l] = [-(c.scale(d[1]) + s.scale(d[0])), c.scale(d[0]) - s.scale(d[1])];
                let w2 = xd[k] * xd[k];
                // −θ̇² R(θ) d, R d = (c d0 − s d1, s d0 + c d1)
                acc[0] += -(w2 * (c.scale(d[0]) - s.scale(d[1])));
                acc[1] += -(w2 * (s.scale(d[0]) + c.scale(d[1])));
            }
            self.project(ch, &e, &acc, m, out, b0);
        }
    }

    /// Adds `G(x) = ∂U/∂x`: contact springs (exact), cable and beam (linear).
    pub fn add_stiffness<T: Scalar>(&self, x: &[T], out: &mut [T]) {
        let sc = Self::trig(x);
        let v = self.tip_of(x);
        let b0 = self.beam_dof();
        for i in 0..8 {
            let ch = &self.chains[i];
            // Δ = (r_P − r_P0)·e2 − w_i
            let mut delta = v.scale(self.g[1]) - x[self.contact_dof[i]];
            let mut e2 = [T::cst(0.0); 3];
            for (l, &(k, d)) in ch.links[..3].iter().enumerate() {
                let (s, c) = sc[k];
                delta += s.scale(d[0]) + c.scale(d[1]) - T::cst(d[1]);
                e2[l] = c.scale(d[0]) - s.scale(d[1]);
            }
            let mut f = delta.scale(self.contact_k[i]);
            if self.unilateral && f.value() < -self.preload[i] {
                f = T::cst(-self.preload[i]);
            }
            for (l, &(k, _)) in ch.links[..3].iter().enumerate() {
                out[k] += f * e2[l];
            }
            out[self.contact_dof[i]] += -f;
            let fg = f.scale(self.g[1]);
            for bb in 0..self.nb {
                out[b0 + bb] += fg.scale(self.tip[bb]);
            }
        }
        for &(a, b, le) in &self.cable_elements {
            let k = self.tension / le;
            let pa = a.map(|i| x[i]).unwrap_or(T::cst(0.0));
            let pb = b.map(|i| x[i]).unwrap_or(T::cst(0.0));
            let d = (pa - pb).scale(k);
            if let Some(i) = a {
                out[i] += d;
            }
            if let Some(i) = b {
                out[i] += -d;
            }
        }
        for bb in 0..self.nb {
            out[b0 + bb] += x[b0 + bb].scale(self.beta4[bb]);
        }
        if self.stops_on {
            for k in 0..N_ANGLES {
                let (th, s) = (x[k].value(), self.stop_angle[k]);
                if th > s {
                    out[k] += (x[k] - T::cst(s)).scale(self.stop_k[k]);
                } else if th < -s {
                    out[k] += (x[k] + T::cst(s)).scale(self.stop_k[k]);
                }
            }
        }
    }

    /// Adds the dampers of the engaged end stops, `c_s θ̇_k` while |θ_k| > θ_s (the
    /// non-conservative part of the stop law; its springs are in [`Self::add_stiffness`]).
    pub fn add_stop_damping<T: Scalar>(&self, x: &[T], xd: &[T], out: &mut [T]) {
        if !self.stops_on {
            return;
        }
        for k in 0..N_ANGLES {
            if self.stop_c[k] != 0.0 && x[k].value().abs() > self.stop_angle[k] {
                out[k] += xd[k].scale(self.stop_c[k]);
            }
        }
    }

    /// Nondimensional total contact forces `K_i Δ_i + n_i` of the rollers (N_i / f_c before
    /// the unilateral clipping; < 0: the rope has left roller i), whatever the contact law.
    pub fn contact_margins(&self, x: &[f64]) -> [f64; 8] {
        self.contact_margins_at(x, &[0.0; 8])
    }

    /// [`Self::contact_margins`] with the roller values `f` of the kernels at that instant
    /// ([`Self::roller_loads`]): under the profile excitation `K_i (Δ_i + δ̂_i) + n_i`; `f` is
    /// ignored otherwise (external loads do not enter the contact force).
    pub fn contact_margins_at(&self, x: &[f64], f: &[f64; 8]) -> [f64; 8] {
        let d = self.contact_deflections(x);
        core::array::from_fn(|i| self.contact_k[i] * d[i] + self.preload[i] + if self.profile { f[i] } else { 0.0 })
    }

    /// The branches of the piecewise laws at the state x (those the kernels choose without
    /// [`Branches`]).
    pub fn branches(&self, x: &[f64]) -> Branches {
        self.branches_at(x, &[0.0; 8])
    }

    /// [`Self::branches`] with the kernels' roller values `f` (the profile offsets).
    pub fn branches_at(&self, x: &[f64], f: &[f64; 8]) -> Branches {
        let s = self.switching_functions_at(x, f);
        Branches {
            lifted: core::array::from_fn(|i| self.unilateral && s[i] < 0.0),
            stop: core::array::from_fn(|k| if self.stops_on && s[8 + k] < 0.0 { if x[k] > 0.0 { 1 } else { -1 } } else { 0 }),
        }
    }

    /// [`Self::residual_loads_into`] on fixed branches of the piecewise laws.
    pub fn residual_branches_into(&self, x: &[f64], xd: &[f64], xdd: &[f64], f: &[f64; 8], br: &Branches, out: &mut [f64]) {
        self.residual_kernel(x, xd, xdd, f, out, None, Some(br));
    }

    /// [`Self::residual_tangent_loads_into`] on fixed branches of the piecewise laws.
    #[allow(clippy::too_many_arguments)]
    pub fn residual_tangent_branches_into(&self, x: &[f64], xd: &[f64], xdd: &[f64], f: &[f64; 8], bp: f64, gp: f64, br: &Branches, out: &mut [f64], tan: &mut AngleTangent) {
        tan.bp = bp;
        tan.gp = gp;
        self.residual_kernel(x, xd, xdd, f, out, Some(tan), Some(br));
    }

    /// Signed switching functions of the piecewise laws at the state x (positive: the first
    /// branch): per roller `K_i Δ_i + n_i` (≥ 0 in contact; only with unilateral contact, else
    /// +1), per angle `θ_s − |θ_k|` (≥ 0 inside the stops; +1 without stops). Used to locate the
    /// switching instants inside a time step.
    pub fn switching_functions(&self, x: &[f64]) -> [f64; 8 + N_ANGLES] {
        self.switching_functions_at(x, &[0.0; 8])
    }

    /// [`Self::switching_functions`] with the kernels' roller values `f` at that instant: under
    /// the profile excitation the roller functions are `K_i (Δ_i + δ̂_i) + n_i`.
    pub fn switching_functions_at(&self, x: &[f64], f: &[f64; 8]) -> [f64; 8 + N_ANGLES] {
        let mut s = [1.0; 8 + N_ANGLES];
        if self.unilateral {
            let m = self.contact_margins_at(x, f);
            s[..8].copy_from_slice(&m);
        }
        if self.stops_on {
            for k in 0..N_ANGLES {
                s[8 + k] = self.stop_angle[k] - x[k].abs();
            }
        }
        s
    }

    /// Adds `B(x) = Σ_i J_Pi(x)ᵀ e2`, the generalized force of unit loads `e2` at P1..P8.
    pub fn add_load<T: Scalar>(&self, x: &[T], out: &mut [T]) {
        let sc = Self::trig(x);
        let b0 = self.beam_dof();
        for ch in &self.chains[..8] {
            for &(k, d) in &ch.links[..3] {
                let (s, c) = sc[k];
                out[k] += c.scale(d[0]) - s.scale(d[1]);
            }
            for bb in 0..self.nb {
                out[b0 + bb] += T::cst(self.g[1] * self.tip[bb]);
            }
        }
    }

    /// Exact deflections of the eight contact springs, `Δ_i = (r_Pi − r_Pi0)·e2 − w_i`
    /// (eqs. 1–2, the same kinematics as [`Self::add_stiffness`]): positive when the roller
    /// moves along e2 towards the rope more than the rope node does, i.e. the contact spring
    /// is compressed further. Nondimensional (lengths in L_hb); the spring force is `K_i Δ_i`.
    pub fn contact_deflections(&self, x: &[f64]) -> [f64; 8] {
        let v = self.tip_of(x);
        let sc = Self::trig(x);
        let mut out = [0.0; 8];
        for (i, o) in out.iter_mut().enumerate() {
            let mut delta = v * self.g[1] - x[self.contact_dof[i]];
            for &(k, d) in &self.chains[i].links[..3] {
                let (s, c) = sc[k];
                delta += s * d[0] + c * d[1] - d[1];
            }
            *o = delta;
        }
        out
    }

    /// The generalized forces `b_i = J_Pi(0)ᵀ e2` of a unit load e2 at each roller P_{i+1} in
    /// the reference configuration (full DOF order; `Σ_i b_i = B(0)`, the columns of
    /// [`Self::add_load`] one roller at a time).
    pub fn roller_columns_at_rest(&self) -> Vec<Vec<f64>> {
        let b0 = self.beam_dof();
        self.chains[..8]
            .iter()
            .map(|ch| {
                let mut col = vec![0.0; self.n];
                for &(k, d) in &ch.links[..3] {
                    col[k] += d[0];
                }
                for bb in 0..self.nb {
                    col[b0 + bb] += self.g[1] * self.tip[bb];
                }
                col
            })
            .collect()
    }

    /// The roller loads `f_i = λ cos(Ωt − φ_i)` at time t (all `λ cos Ωt` without
    /// [`Self::phases`]); under the profile excitation ([`Self::profile`], λ = δ̂ = δ/L_hb) the
    /// spring offsets `K_i λ cos(Ωt − φ_i)`.
    #[inline]
    pub fn roller_loads(&self, lambda: f64, big_omega: f64, t: f64) -> [f64; 8] {
        let w = |i: usize| if self.profile { self.contact_k[i] } else { 1.0 };
        match &self.phases {
            None => core::array::from_fn(|i| w(i) * lambda * (big_omega * t).cos()),
            Some(ph) => core::array::from_fn(|i| w(i) * lambda * (big_omega * t - ph[i]).cos()),
        }
    }

    /// The roller values per unit λ as `[α_i, β_i]`, `f_i(t) = λ (α_i cos Ωt + β_i sin Ωt)`:
    /// `[1, 0]` in phase, `[cos φ_i, sin φ_i]` for the travelling wave, times K_i under the
    /// profile excitation (as [`Self::roller_loads`]).
    pub fn roller_load_weights(&self) -> [[f64; 2]; 8] {
        core::array::from_fn(|i| {
            let w = if self.profile { self.contact_k[i] } else { 1.0 };
            match &self.phases {
                None => [w, 0.0],
                Some(ph) => [w * ph[i].cos(), w * ph[i].sin()],
            }
        })
    }

    /// Switch the roller excitation to the rope profile (issue 25, SPEC §11): an amplitude
    /// δ_i(t) = δ cos(Ωt − φ_i) of the rope's surface imposed through each roller's lining,
    /// `N_i = N_i,static + K_i f_c (Δ_i + δ_i(t))` (inside the max of the unilateral law). λ then
    /// stands for δ̂ = δ / L_hb, and the kernels' roller values are `f_i = K_i δ̂_i(t)`
    /// ([`Self::roller_loads`]). Under the bilateral law this is exactly a pair of harmonic
    /// forces `K_i f_c δ` between rope and roller (−e2 on the roller's side, +e2 on the rope's
    /// node), so stiffer linings take larger forces.
    pub fn set_profile_excitation(&mut self) {
        self.profile = true;
    }

    /// The nondimensional deflections whose multiple `K_i f_c (·)` is the dynamic contact
    /// force: Δ_i of `x`, plus the profile offset δ̂_i(t) = λ cos(Ωt − φ_i) under the profile
    /// excitation (`theta` = Ωt); Δ_i alone otherwise.
    pub fn contact_deflections_at(&self, x: &[f64], lambda: f64, theta: f64) -> [f64; 8] {
        let mut d = self.contact_deflections(x);
        if self.profile {
            for (i, di) in d.iter_mut().enumerate() {
                let ph = self.phases.map_or(0.0, |p| p[i]);
                *di += lambda * (theta - ph).cos();
            }
        }
        d
    }

    /// Exact positions (nondimensional, battery frame, relative to the reference position of
    /// C) of P1..P8, A1..A4, B1, B2, C for the state `x`.
    pub fn positions(&self, x: &[f64]) -> [[f64; 2]; 15] {
        let v = self.tip_of(x);
        let sc = Self::trig(x);
        let mut r = [[0.0; 2]; 15];
        for (pi, ch) in self.chains.iter().enumerate() {
            let mut p = [v * self.g[0], v * self.g[1]];
            for &(k, d) in &ch.links[..ch.len] {
                let (s, c) = sc[k];
                p[0] += c * d[0] - s * d[1];
                p[1] += s * d[0] + c * d[1];
            }
            r[pi] = p;
        }
        r[14] = [v * self.g[0], v * self.g[1]];
        r
    }

    /// Reference positions (x = 0) of the 15 points.
    pub fn reference_positions(&self) -> [[f64; 2]; 15] {
        self.positions(&vec![0.0; self.n])
    }

    /// Exact configuration-dependent mass matrix M(x), column j = I(x, e_j).
    pub fn mass_matrix(&self, x: &[f64]) -> nalgebra::DMatrix<f64> {
        let n = self.n;
        let mut m = nalgebra::DMatrix::zeros(n, n);
        let mut e = vec![0.0; n];
        let mut col = vec![0.0; n];
        for j in 0..n {
            e[j] = 1.0;
            col.iter_mut().for_each(|c| *c = 0.0);
            self.add_inertia(x, &e, &mut col);
            m.set_column(j, &nalgebra::DVector::from_column_slice(&col));
            e[j] = 0.0;
        }
        m
    }

    /// Exact kinetic energy `T = ½ Σ m |ṙ|² + ½ ṗᵀ M_c ṗ + ½ Σ q̇_b² + ½ m_tb v̇_C²` (eqs. 3–4).
    pub fn kinetic_energy(&self, x: &[f64], xd: &[f64]) -> f64 {
        let vd = self.tip_of(xd);
        let mut t = 0.0;
        for (ch, &m) in self.chains.iter().zip(&self.masses) {
            let mut v = [vd * self.g[0], vd * self.g[1]];
            for &(k, d) in &ch.links[..ch.len] {
                let (s, c) = x[k].sin_cos();
                v[0] += xd[k] * (-(c * d[1] + s * d[0]));
                v[1] += xd[k] * (c * d[0] - s * d[1]);
            }
            t += 0.5 * m * (v[0] * v[0] + v[1] * v[1]);
        }
        for &(a, b, le) in &self.cable_elements {
            let pa = a.map(|i| xd[i]).unwrap_or(0.0);
            let pb = b.map(|i| xd[i]).unwrap_or(0.0);
            t += 0.5 * self.cable_mu * le / 6.0 * (2.0 * pa * pa + 2.0 * pa * pb + 2.0 * pb * pb);
        }
        let b0 = self.beam_dof();
        for bb in 0..self.nb {
            t += 0.5 * xd[b0 + bb] * xd[b0 + bb];
        }
        t + 0.5 * self.m_tb * vd * vd
    }

    /// Exact potential energy `U = ½ Σ K_i Δ_i² + ½ pᵀ K_c p + ½ Σ β_b⁴ q_b²` (eqs. 1–2).
    pub fn potential_energy(&self, x: &[f64]) -> f64 {
        let v = self.tip_of(x);
        let mut u = 0.0;
        for i in 0..8 {
            let mut delta = v * self.g[1] - x[self.contact_dof[i]];
            for &(k, d) in &self.chains[i].links[..3] {
                let (s, c) = x[k].sin_cos();
                delta += s * d[0] + c * d[1] - d[1];
            }
            let k = self.contact_k[i];
            let n = self.preload[i];
            u += if self.unilateral && k * delta < -n { -n * delta - 0.5 * n * n / k } else { 0.5 * k * delta * delta };
        }
        if self.stops_on {
            for k in 0..N_ANGLES {
                let g = x[k].abs() - self.stop_angle[k];
                if g > 0.0 {
                    u += 0.5 * self.stop_k[k] * g * g;
                }
            }
        }
        for &(a, b, le) in &self.cable_elements {
            let pa = a.map(|i| x[i]).unwrap_or(0.0);
            let pb = b.map(|i| x[i]).unwrap_or(0.0);
            u += 0.5 * self.tension / le * (pa - pb) * (pa - pb);
        }
        let b0 = self.beam_dof();
        for bb in 0..self.nb {
            u += 0.5 * self.beta4[bb] * x[b0 + bb] * x[b0 + bb];
        }
        u
    }

    /// The exact residual `r = I(x, ẍ) + V(x, ẋ) + D ẋ + G(x) − f B(x)` in one pass (f64 only,
    /// no allocation; sin and cos of each angle evaluated once): the time integrator's kernel.
    /// Same equations as the generic `add_*` functions (checked against them in tests).
    pub fn residual_into(&self, x: &[f64], xd: &[f64], xdd: &[f64], f: f64, out: &mut [f64]) {
        self.residual_kernel(x, xd, xdd, &[f; 8], out, None, None);
    }

    /// [`Self::residual_into`] with a load of its own at every roller: `f[i]` e2 at P_{i+1}
    /// (the exact generalized force `Σ_i f_i J_Piᵀ e2`), e.g. the phased roller loads of a
    /// travelling wave or the harmonic balance's samples.
    pub fn residual_loads_into(&self, x: &[f64], xd: &[f64], xdd: &[f64], f: &[f64; 8], out: &mut [f64]) {
        self.residual_kernel(x, xd, xdd, f, out, None, None);
    }

    /// The residual of [`Self::residual_into`] and, in the same pass over the 15 points (one
    /// sin/cos per angle, each point's offsets `R d` and Jacobian columns `R S d` computed
    /// once), the variable blocks of the generalized-α iteration matrix
    /// `S = ∂r/∂ẍ + γ' ∂r/∂ẋ + β' ∂r/∂x` at (x, ẋ, ẍ), where `x = x̂ + β' ẍ`, `ẋ = v̂ + γ' ẍ`
    /// along a step (see [`AngleTangent`] for the block structure). Exact (no differencing).
    pub fn residual_tangent_into(&self, x: &[f64], xd: &[f64], xdd: &[f64], f: f64, bp: f64, gp: f64, out: &mut [f64], tan: &mut AngleTangent) {
        self.residual_tangent_loads_into(x, xd, xdd, &[f; 8], bp, gp, out, tan);
    }

    /// [`Self::residual_tangent_into`] with per-roller loads (as [`Self::residual_loads_into`]).
    #[allow(clippy::too_many_arguments)]
    pub fn residual_tangent_loads_into(&self, x: &[f64], xd: &[f64], xdd: &[f64], f: &[f64; 8], bp: f64, gp: f64, out: &mut [f64], tan: &mut AngleTangent) {
        tan.bp = bp;
        tan.gp = gp;
        self.residual_kernel(x, xd, xdd, f, out, Some(tan), None);
    }

    /// The angle components of `J_Piᵀ e2` for each roller i (column i): the generalized force
    /// on θA, θB, θC of a unit load e2 at P_{i+1} in the configuration `x`; its beam
    /// components are the constant `ĝ₂ φ(1)` and it has none on the cable.
    pub fn roller_load_columns(&self, x: &[f64]) -> [[f64; 8]; N_ANGLES] {
        let mut out = [[0.0; 8]; N_ANGLES];
        for (i, ch) in self.chains[..8].iter().enumerate() {
            for &(k, d) in &ch.links[..3] {
                let (s, c) = x[k].sin_cos();
                out[k][i] += c * d[0] - s * d[1];
            }
        }
        out
    }

    /// Index of the i-th interface coordinate of [`AngleTangent`] among the non-angle DOFs
    /// (`None` for the tip coordinate, i = 8).
    pub fn interface_dof(&self, i: usize) -> Option<usize> {
        if i < 8 {
            Some(self.contact_dof[i])
        } else {
            None
        }
    }

    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn residual_kernel(&self, x: &[f64], xd: &[f64], xdd: &[f64], f: &[f64; 8], out: &mut [f64], mut tan: Option<&mut AngleTangent>, br: Option<&Branches>) {
        let n = self.n;
        let b0 = self.beam_dof();
        let mut sc = [(0.0f64, 1.0f64); 7];
        for (k, item) in sc.iter_mut().enumerate() {
            *item = x[k].sin_cos();
        }
        let (mut v, mut vdd) = (0.0, 0.0);
        for b in 0..self.nb {
            v += self.tip[b] * x[b0 + b];
            vdd += self.tip[b] * xdd[b0 + b];
        }
        for i in 0..n {
            out[i] = self.damping[i] * xd[i];
        }
        if let Some(t) = tan.as_deref_mut() {
            t.clear();
            // γ' D on the angle diagonal (the other DOFs' damping is in the constant block)
            for k in 0..N_ANGLES {
                t.a[k][k] = t.gp * self.damping[k];
            }
        }
        let g = self.g;
        let mut gsum = 0.0; // Σ over points of m ĝ·acc (+ contact terms), projected on the beam
        for (pi, (ch, &m)) in self.chains.iter().zip(&self.masses).enumerate() {
            let mut e = [[0.0f64; 2]; 3];
            let mut rds = [[0.0f64; 2]; 3];
            let mut acc = [vdd * g[0], vdd * g[1]];
            for (l, &(k, d)) in ch.links[..ch.len].iter().enumerate() {
                let (s, c) = sc[k];
                let rd = [c * d[0] - s * d[1], s * d[0] + c * d[1]];
                e[l] = [-rd[1], rd[0]]; // R S d = S R d
                rds[l] = rd;
                let w2 = xd[k] * xd[k];
                acc[0] += e[l][0] * xdd[k] - w2 * rd[0];
                acc[1] += e[l][1] * xdd[k] - w2 * rd[1];
            }
            if m != 0.0 {
                for l in 0..ch.len {
                    out[ch.links[l].0] += m * (e[l][0] * acc[0] + e[l][1] * acc[1]);
                }
                gsum += m * (acc[0] * g[0] + acc[1] * g[1]);
            }
            let contact = pi < 8;
            let mut fk = 0.0;
            let mut lifted = false;
            if contact {
                // contact spring i and load at P_i
                let mut delta = v * g[1] - x[self.contact_dof[pi]];
                for l in 0..3 {
                    delta += rds[l][1] - ch.links[l].1[1];
                }
                // the profile offset K_i δ̂_i(t) sits inside the clip (issue 25)
                let mut fs = self.contact_k[pi] * delta + if self.profile { f[pi] } else { 0.0 };
                if self.unilateral {
                    lifted = match br {
                        Some(b) => b.lifted[pi],
                        None => fs < -self.preload[pi],
                    };
                    if lifted {
                        fs = -self.preload[pi];
                    }
                }
                fk = if self.profile { fs } else { fs - f[pi] };
                for l in 0..3 {
                    out[ch.links[l].0] += fk * e[l][1];
                }
                out[self.contact_dof[pi]] -= fs;
                gsum += fk * g[1];
            }
            let Some(t) = tan.as_deref_mut() else { continue };
            let (bp, gp) = (t.bp, t.gp);
            let len = ch.len;
            // gl = d acc / d θ̈_k along the step: ∂/∂θ̈ (e_l), γ' ∂/∂θ̇ (−2θ̇ R d) and
            // β' ∂/∂θ (θ̈ R S d − θ̇² R d) = β' (−θ̈ R d − θ̇² R S d), since ∂(R d)/∂θ = R S d and
            // ∂(R S d)/∂θ = −R d.
            let mut gl = [[0.0f64; 2]; 3];
            for l in 0..len {
                let k = ch.links[l].0;
                let (w, a) = (xd[k], xdd[k]);
                let (rd, el) = (rds[l], e[l]);
                gl[l] = [
                    el[0] - gp * 2.0 * w * rd[0] - bp * (a * rd[0] + w * w * el[0]),
                    el[1] - gp * 2.0 * w * rd[1] - bp * (a * rd[1] + w * w * el[1]),
                ];
            }
            if m != 0.0 {
                // rows m e_lᵀ acc: m e_lᵀ gl' + β' m (∂e_l/∂θ)ᵀ acc = … − β' m (R d_l)ᵀ acc;
                // tip column m e_lᵀ ĝ (from v̈); tip row m ĝᵀ gl'.
                for l in 0..len {
                    let kl = ch.links[l].0;
                    for l2 in 0..len {
                        t.a[kl][ch.links[l2].0] += m * (e[l][0] * gl[l2][0] + e[l][1] * gl[l2][1]);
                    }
                    t.a[kl][kl] -= bp * m * (rds[l][0] * acc[0] + rds[l][1] * acc[1]);
                    t.b[kl][8] += m * (e[l][0] * g[0] + e[l][1] * g[1]);
                }
                for l2 in 0..len {
                    t.c[8][ch.links[l2].0] += m * (g[0] * gl[l2][0] + g[1] * gl[l2][1]);
                }
            }
            if contact {
                // Δ_i = v ĝ₂ − p_c + Σ (R d_l)₂ − d_l₂: ∂Δ/∂θ_l = (e_l)₂, ∂Δ/∂p_c = −1,
                // ∂Δ/∂v = ĝ₂; rows f_k (e_l)₂ with ∂(e_l)₂/∂θ_l = −(R d_l)₂, row p_c −K Δ,
                // tip row f_k ĝ₂ (all through x, factor β').
                // lifted off: the force is the constant −n_i, slope 0 (only f_k's rows remain)
                t.lifted[pi] = lifted;
                let kb = if lifted { 0.0 } else { bp * self.contact_k[pi] };
                for l in 0..3 {
                    let kl = ch.links[l].0;
                    for l2 in 0..3 {
                        t.a[kl][ch.links[l2].0] += kb * e[l][1] * e[l2][1];
                    }
                    t.a[kl][kl] -= bp * fk * rds[l][1];
                    t.b[kl][pi] -= kb * e[l][1];
                    t.b[kl][8] += kb * g[1] * e[l][1];
                    t.c[pi][kl] -= kb * e[l][1];
                    t.c[8][kl] += kb * g[1] * e[l][1];
                }
            }
        }
        for &(a, b, le) in &self.cable_elements {
            let w = self.cable_mu * le / 6.0;
            let k = self.tension / le;
            let (pa, aa) = a.map(|i| (x[i], xdd[i])).unwrap_or((0.0, 0.0));
            let (pb, ab) = b.map(|i| (x[i], xdd[i])).unwrap_or((0.0, 0.0));
            if let Some(i) = a {
                out[i] += w * (2.0 * aa + ab) + k * (pa - pb);
            }
            if let Some(i) = b {
                out[i] += w * (aa + 2.0 * ab) - k * (pa - pb);
            }
        }
        for bb in 0..self.nb {
            out[b0 + bb] += xdd[b0 + bb] + self.m_tb * self.tip[bb] * vdd + self.beta4[bb] * x[b0 + bb] + self.tip[bb] * gsum;
        }
        if self.stops_on {
            // engaged end stops: k_s (θ ∓ θ_s) + c_s θ̇, slope β' k_s + γ' c_s on the diagonal
            for k in 0..N_ANGLES {
                let (th, s) = (x[k], self.stop_angle[k]);
                let side = match br {
                    Some(b) => b.stop[k],
                    None => (th > s) as i8 - (th < -s) as i8,
                };
                let gap = match side {
                    1 => th - s,
                    -1 => th + s,
                    _ => continue,
                };
                out[k] += self.stop_k[k] * gap + self.stop_c[k] * xd[k];
                if let Some(t) = tan.as_deref_mut() {
                    t.a[k][k] += t.bp * self.stop_k[k] + t.gp * self.stop_c[k];
                }
            }
        }
    }

    /// Full exact residual `I + V + D ẋ + G − λ cos(Ωt) B` (for tests and the integrator).
    pub fn residual(&self, x: &[f64], xd: &[f64], xdd: &[f64], load: f64) -> Vec<f64> {
        let mut r = vec![0.0; self.n];
        self.add_inertia(x, xdd, &mut r);
        self.add_velocity(x, xd, &mut r);
        self.add_stiffness(x, &mut r);
        for i in 0..self.n {
            r[i] += self.damping[i] * xd[i];
        }
        self.add_stop_damping(x, xd, &mut r);
        if load != 0.0 {
            let mut b = vec![0.0; self.n];
            self.add_load(x, &mut b);
            for i in 0..self.n {
                r[i] -= load * b[i];
            }
        }
        r
    }
}

/// The phases `φ_i = 2π s_i / L_per` of the rollers P1..P8 (s_i: the reference e1 abscissae
/// relative to C [m]); `None` for `l_per = 0` (the in-phase loads): the travelling-wave load of
/// [`crate::model::load`].
pub fn roller_phases(p: &Params) -> Option<[f64; 8]> {
    if p.l_per == 0.0 {
        return None;
    }
    let s = p.contact_abscissae();
    Some(core::array::from_fn(|i| 2.0 * std::f64::consts::PI * s[i] / p.l_per))
}
