//! Damping of the linear modes: the modal projection, the exact damped eigenvalues, and the
//! sensitivity of each frequency to the cable model's side spans (issue 25, SPEC §11).
//!
//! 1. Modal projection (the classical approximation, exact only for proportional damping):
//!    `ζ_s ≈ ψ_sᵀ C ψ_s / (2 ω_s)`, and its radiation part `ζ_rad,s = ψ_sᵀ C_rad ψ_s / (2 ω_s)`
//!    with `C_rad = c_end (e_p1 e_p1ᵀ + e_p(ne+1) e_p(ne+1)ᵀ)` the end dashpots of radiating
//!    ends ([`crate::model::params::CableEnds`]). The multiple-scales solutions
//!    ([`crate::perturbation`]) take this projected damping; with radiating ends C is far from
//!    proportional and that is an approximation (the exact value is item 2).
//! 2. Exact damped modes: the eigenvalues s of `(s² M + s C + K) u = 0`, from the real
//!    state-space matrix `A = [[0, I], [−M⁻¹K, −M⁻¹C]]` (2N × 2N, non-symmetric) by its real
//!    Schur form (Francis double-shift QR, nalgebra `Schur`; Golub & Van Loan, *Matrix
//!    Computations*, 4th ed., §7.5; Tisseur & Meerbergen, SIAM Rev. 43 (2001) for the
//!    quadratic eigenproblem). For an underdamped pair `s = −ζ ω_n ± i ω_n √(1 − ζ²)`:
//!    `ω_n = |s|`, `ζ = −Re s / |s|`. Each eigenvalue (Im s > 0) gets its displacement vector u
//!    by one step of inverse iteration, `u ← Q(s̃)⁻¹ M u`, `s̃ = s (1 + 1e−9)`, and is assigned
//!    to the undamped mode m with the largest participation `|ψ_mᵀ M u|² / (uᴴ M u)` (greedy over
//!    all pairs, largest first). A mode left without a pair (overdamped: real eigenvalues) gets
//!    none. Computed for N ≤ [`MAX_EXACT_DOFS`] only (cost O(N³) per eigenvalue).
//! 3. Span sensitivity `S_s = d ln ω_s / d ln L` when both side spans L1, L2 (and their
//!    elements) stretch by the same factor: an element of length h has stiffness ∝ 1/h and mass
//!    ∝ h, so by the Rayleigh quotient (first-order eigenvalue perturbation)
//!    `dω² = −ε (ψᵀ K_span ψ + ω² ψᵀ M_span ψ)` and `S = −(ψᵀK_spanψ / ω² + ψᵀM_spanψ) / 2`,
//!    with K_span, M_span the side-span elements' tension and consistent-mass matrices. A mode
//!    of the battery alone has S ≈ 0, a mode of the free cable beyond P1, P8 has S ≈ −1
//!    (ω ∝ 1/L): those depend on where the model's line ends (the truncation).

use crate::model::{Linear, System};
use nalgebra::{Complex, DMatrix, DVector};

type C64 = Complex<f64>;

/// Largest model (DOFs) for which the exact damped eigenvalues are computed: the cost grows as
/// N³ (about 3 ms native, 12–17 ms in wasm at N = 32; N = 64 is 8 times that), and modal()
/// runs on every edit of the page.
pub const MAX_EXACT_DOFS: usize = 64;

/// |S| from which a mode is said to depend on the truncation of the cable model (a 10 %
/// longer span moves its frequency by 0.5 % or more).
pub const TRUNCATION_SENSITIVITY: f64 = 0.05;

/// Iteration cap of the Schur decomposition.
const SCHUR_MAX_ITER: usize = 100_000;

/// Exact damped modes, per undamped mode.
#[derive(Clone, Debug)]
pub struct DampedModes {
    /// ζ from the damped eigenvalue assigned to the mode (None: no underdamped pair assigned).
    pub zeta: Vec<Option<f64>>,
    /// Damped natural frequency Im s (nondimensional).
    pub omega_damped: Vec<Option<f64>>,
    /// Participation `|ψ_mᵀ M u|² / (uᴴ M u)` of the assignment (1: the damped mode is ψ_m).
    pub participation: Vec<f64>,
}

/// `ψ_sᵀ C_rad ψ_s / (2 ω_s)` per mode: the radiation damping of the end dashpots (0 with fixed
/// ends).
pub fn radiation_ratios(sys: &System, omega: &[f64], shape: impl Fn(usize) -> DVector<f64>) -> Vec<f64> {
    (0..omega.len())
        .map(|s| {
            if !sys.radiating {
                return 0.0;
            }
            let psi = shape(s);
            let ends = [sys.node_dof(0), sys.node_dof(sys.ne)];
            let q: f64 = ends.iter().flatten().map(|&d| psi[d] * psi[d]).sum();
            sys.end_dashpot * q / (2.0 * omega[s])
        })
        .collect()
}

/// `S_s = d ln ω_s / d ln L` of both side spans (module doc, item 3).
pub fn span_sensitivity(sys: &System, omega: &[f64], shape: impl Fn(usize) -> DVector<f64>) -> Vec<f64> {
    let (c1, c8) = (sys.mesh.contact_node[0], sys.mesh.contact_node[7]);
    let side: Vec<usize> = (0..sys.ne).filter(|&e| e < c1 || e >= c8).collect();
    (0..omega.len())
        .map(|s| {
            let psi = shape(s);
            let (mut ek, mut em) = (0.0, 0.0);
            for &e in &side {
                let (a, b, le) = sys.cable_elements[e];
                let pa = a.map_or(0.0, |i| psi[i]);
                let pb = b.map_or(0.0, |i| psi[i]);
                ek += sys.tension / le * (pa - pb) * (pa - pb);
                em += sys.cable_mu * le / 6.0 * (2.0 * pa * pa + 2.0 * pa * pb + 2.0 * pb * pb);
            }
            -(ek / (omega[s] * omega[s]) + em) / 2.0
        })
        .collect()
}

/// The exact damped modes of `lin` assigned to the undamped shapes `psi` (columns, mass
/// normalized); None if N > [`MAX_EXACT_DOFS`] or a factorization fails.
pub fn damped_modes(lin: &Linear, psi: &DMatrix<f64>) -> Option<DampedModes> {
    let n = lin.m.nrows();
    if n > MAX_EXACT_DOFS || psi.nrows() != n {
        return None;
    }
    let minv = lin.m.clone().cholesky()?.inverse();
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    a.view_mut((0, n), (n, n)).fill_with_identity();
    a.view_mut((n, 0), (n, n)).copy_from(&(-(&minv * &lin.k)));
    a.view_mut((n, n), (n, n)).copy_from(&(-(&minv * &lin.c)));
    let ev = nalgebra::linalg::Schur::try_new(a, f64::EPSILON, SCHUR_MAX_ITER)?.complex_eigenvalues();
    let scale = ev.iter().map(|s| s.norm()).fold(0.0, f64::max);
    let pairs: Vec<C64> = ev.iter().copied().filter(|s| s.im > 1e-10 * scale).collect();
    let mc = lin.m.map(|v| C64::new(v, 0.0));
    let (cc, kc) = (lin.c.map(|v| C64::new(v, 0.0)), lin.k.map(|v| C64::new(v, 0.0)));
    let nm = psi.ncols();
    // participation[e][m]
    let mut part = vec![vec![0.0; nm]; pairs.len()];
    for (e, &s) in pairs.iter().enumerate() {
        let st = s * (1.0 + 1e-9);
        let q = &mc * (st * st) + &cc * st + &kc;
        let lu = q.lu();
        let mut u = DVector::from_fn(n, |i, _| C64::new(1.0 + 0.01 * i as f64, 0.0));
        // one step: the shift 1e−9 amplifies the eigenvector ~1e9 over the others
        u = lu.solve(&(&mc * &u))?;
        let nrm = u.norm();
        if !(nrm.is_finite() && nrm > 0.0) {
            return None;
        }
        u /= C64::new(nrm, 0.0);
        let mu = &mc * &u;
        let umu = u.iter().zip(mu.iter()).map(|(a, b)| (a.conj() * b).re).sum::<f64>();
        for m in 0..nm {
            let p: C64 = (0..n).map(|i| mu[i] * psi[(i, m)]).sum();
            part[e][m] = p.norm_sqr() / umu;
        }
    }
    let mut cand: Vec<(f64, usize, usize)> = Vec::with_capacity(pairs.len() * nm);
    for (e, row) in part.iter().enumerate() {
        for (m, &p) in row.iter().enumerate() {
            cand.push((p, e, m));
        }
    }
    cand.sort_by(|x, y| y.0.total_cmp(&x.0));
    let (mut used_e, mut used_m) = (vec![false; pairs.len()], vec![false; nm]);
    let mut out = DampedModes { zeta: vec![None; nm], omega_damped: vec![None; nm], participation: vec![0.0; nm] };
    for (p, e, m) in cand {
        if used_e[e] || used_m[m] {
            continue;
        }
        used_e[e] = true;
        used_m[m] = true;
        let s = pairs[e];
        out.zeta[m] = Some(-s.re / s.norm());
        out.omega_damped[m] = Some(s.im);
        out.participation[m] = p;
    }
    Some(out)
}
