//! Undamped linear modes: the generalized symmetric eigenproblem `K ψ = ω² M ψ` (paper eq. 8).
//!
//! Solved by the Cholesky reduction (Golub & Van Loan, *Matrix Computations*, 4th ed., §8.7.2):
//! `M = L Lᵀ`, `A = L⁻¹ K L⁻ᵀ`, `A y = ω² y` by nalgebra's symmetric QR eigensolver, then
//! `ψ = L⁻ᵀ y`, so that `ΨᵀMΨ = I` and `ΨᵀKΨ = diag(ω²)` (mass normalization, paper §3).
//! Each mode's sign is fixed so that its largest-magnitude component is positive.

use crate::model::{Linear, ParamError, System};
use crate::text::num;
use nalgebra::{DMatrix, DVector};

/// Largest accepted spread of the per-DOF stiffness-to-mass ratios `K_ii / M_ii` (a lower bound
/// of the spread of ω², whose smallest values the eigensolver resolves to about
/// `ε · spread`): ten orders of magnitude.
pub const MAX_RATIO_SPREAD: f64 = 1e10;

/// Iteration cap of the symmetric QR eigensolver (it converges in a few sweeps per eigenvalue:
/// about 2 N iterations; the cap only stops non-finite or pathological input).
const EIGEN_MAX_ITER: usize = 100_000;

/// Symmetry of a mode about the battery's centre (mirror e1 → −e1).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Symmetry {
    /// e2 displacements of mirrored points are equal.
    Symmetric,
    /// e2 displacements of mirrored points are opposite.
    SkewSymmetric,
    /// Neither (asymmetric battery or cable-dominated mode).
    Mixed,
}

impl Symmetry {
    /// Short label.
    pub fn label(&self) -> &'static str {
        match self {
            Symmetry::Symmetric => "symmetric",
            Symmetry::SkewSymmetric => "skew-symmetric",
            Symmetry::Mixed => "mixed",
        }
    }
}

/// Result of the modal analysis.
#[derive(Clone, Debug)]
pub struct Modal {
    /// Nondimensional circular frequencies ω_s, ascending.
    pub omega: Vec<f64>,
    /// Mass-normalized mode shapes, column s = ψ_s.
    pub shapes: DMatrix<f64>,
    /// Mirror correlation of the battery points' e2 displacements, in [−1, 1]
    /// (+1 symmetric, −1 skew-symmetric).
    pub symmetry_index: Vec<f64>,
    /// Classification of [`Self::symmetry_index`] (|index| ≥ 0.9).
    pub symmetry: Vec<Symmetry>,
    /// Largest |ΨᵀMΨ − I| entry (diagnostic).
    pub orthonormality_error: f64,
    /// Largest |ΨᵀKΨ − diag ω²| entry relative to max ω² (diagnostic).
    pub stiffness_error: f64,
}

impl Modal {
    /// Mode s (0-based) as a vector.
    pub fn shape(&self, s: usize) -> DVector<f64> {
        self.shapes.column(s).into_owned()
    }
}

/// Solve `K ψ = ω² M ψ` for symmetric `K` and symmetric positive definite `M`: ω ascending,
/// ΨᵀMΨ = I, each ψ signed so that its largest-magnitude entry is positive.
/// Errors: `Err(None)` if M is not positive definite, `Err(Some(λ))` for a non-positive
/// eigenvalue λ of K (NaN: non-finite matrices or no convergence within the iteration cap).
pub fn generalized_eigen(mmat: &DMatrix<f64>, kmat: &DMatrix<f64>) -> Result<(Vec<f64>, DMatrix<f64>), Option<f64>> {
    let n = mmat.nrows();
    let chol = mmat.clone().cholesky().ok_or(None)?;
    let l = chol.l();
    // A = L⁻¹ K L⁻ᵀ
    let linv_k = l.solve_lower_triangular(kmat).ok_or(None)?;
    let a = l.solve_lower_triangular(&linv_k.transpose()).ok_or(None)?;
    let a = (&a + a.transpose()) * 0.5;
    if a.iter().any(|v| !v.is_finite()) {
        return Err(Some(f64::NAN));
    }
    let eig = a.try_symmetric_eigen(f64::EPSILON, EIGEN_MAX_ITER).ok_or(Some(f64::NAN))?;
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
    let lt = l.transpose();
    let mut shapes = DMatrix::zeros(n, n);
    let mut omega = Vec::with_capacity(n);
    for (s, &i) in order.iter().enumerate() {
        let lam = eig.eigenvalues[i];
        if !(lam > 0.0) || !lam.is_finite() {
            return Err(Some(lam));
        }
        omega.push(lam.sqrt());
        let y = eig.eigenvectors.column(i).into_owned();
        let mut psi = lt.solve_upper_triangular(&y).ok_or(None)?;
        let imax = psi.iamax();
        if psi[imax] < 0.0 {
            psi = -psi;
        }
        shapes.set_column(s, &psi);
    }
    Ok((omega, shapes))
}

/// Modal analysis of the linearized system. Before the eigensolver, the per-DOF stiffness-to-
/// mass ratios are checked ([`check_conditioning`]); a factorization that fails anyway is
/// reported with the fields of the two extreme DOFs (a combination, not one field).
pub fn modal_analysis(sys: &System, lin: &Linear) -> Result<Modal, ParamError> {
    let n = sys.n;
    check_conditioning(sys, lin)?;
    let (omega, shapes) = generalized_eigen(&lin.m, &lin.k).map_err(|e| {
        let (stiff, soft, spread) = extreme_dofs(sys, lin);
        let what = match e {
            None => "the mass matrix is not positive definite".to_string(),
            Some(lam) if lam.is_nan() => "the eigensolver did not converge".to_string(),
            Some(lam) => format!("the stiffness matrix is not positive definite (eigenvalue {})", num(lam)),
        };
        ParamError::Invalid {
            field: dof_fields(sys, stiff).0,
            detail: format!(
                "{what} for this combination of parameters: {} (DOF {}: {}) against {} (DOF {}: {}), stiffness-to-mass ratios {} apart",
                dof_fields(sys, stiff).0,
                dof_name(sys, stiff),
                dof_fields(sys, stiff).1,
                dof_fields(sys, soft).0,
                dof_name(sys, soft),
                dof_fields(sys, soft).1,
                num(spread)
            ),
        }
    })?;
    let mm = shapes.transpose() * &lin.m * &shapes;
    let kk = shapes.transpose() * &lin.k * &shapes;
    let mut orth: f64 = 0.0;
    let mut kerr: f64 = 0.0;
    let wmax = omega[n - 1] * omega[n - 1];
    for i in 0..n {
        for j in 0..n {
            let id = if i == j { 1.0 } else { 0.0 };
            orth = orth.max((mm[(i, j)] - id).abs());
            let kd = if i == j { omega[i] * omega[i] } else { 0.0 };
            kerr = kerr.max((kk[(i, j)] - kd).abs() / wmax);
        }
    }
    let mut symmetry_index = Vec::with_capacity(n);
    let mut symmetry = Vec::with_capacity(n);
    for s in 0..n {
        let idx = mirror_index(sys, shapes.column(s).as_slice());
        symmetry_index.push(idx);
        symmetry.push(if idx >= 0.9 {
            Symmetry::Symmetric
        } else if idx <= -0.9 {
            Symmetry::SkewSymmetric
        } else {
            Symmetry::Mixed
        });
    }
    Ok(Modal { omega, shapes, symmetry_index, symmetry, orthonormality_error: orth, stiffness_error: kerr })
}

/// Mirror correlation `Σ u_i u_mirror(i) / Σ u_i²` of the linearized e2 displacements of
/// P1..P8, A1..A4, B1, B2 and C (C is its own mirror).
pub fn mirror_index(sys: &System, psi: &[f64]) -> f64 {
    // Linearized e2 displacement of each point: Σ_k (d_k)_0 ψ_k + g2 v_C.
    let b0 = sys.beam_dof();
    let mut v = 0.0;
    for b in 0..sys.nb {
        v += sys.tip[b] * psi[b0 + b];
    }
    let mut u = [0.0; 15];
    for (i, ch) in sys.chains.iter().enumerate() {
        let mut w = v * sys.g[1];
        for &(k, d) in &ch.links[..ch.len] {
            w += d[0] * psi[k];
        }
        u[i] = w;
    }
    u[14] = v * sys.g[1];
    let mirror = |i: usize| -> usize {
        match i {
            0..=7 => 7 - i,
            8..=11 => 19 - i,
            12 | 13 => 25 - i,
            _ => 14,
        }
    };
    let mut num = 0.0;
    let mut den = 0.0;
    for i in 0..15 {
        num += u[i] * u[mirror(i)];
        den += u[i] * u[i];
    }
    if den <= 0.0 {
        0.0
    } else {
        num / den
    }
}

/// (stiffest DOF, softest DOF, spread) of the ratios `K_ii / M_ii`.
fn extreme_dofs(sys: &System, lin: &Linear) -> (usize, usize, f64) {
    let (mut hi, mut lo) = (0usize, 0usize);
    let ratio = |i: usize| lin.k[(i, i)] / lin.m[(i, i)];
    for i in 1..sys.n {
        if ratio(i) > ratio(hi) {
            hi = i;
        }
        if ratio(i) < ratio(lo) {
            lo = i;
        }
    }
    (hi, lo, ratio(hi) / ratio(lo))
}

/// The DOF's name (`θA1`, `p5`, `q2`).
fn dof_name(sys: &System, i: usize) -> String {
    sys.dof_names().swap_remove(i)
}

/// The parameter that sets DOF i's stiffness first, and every field that enters its
/// stiffness-to-mass ratio, for messages.
fn dof_fields(sys: &System, i: usize) -> (String, String) {
    let pair = |j: usize| {
        let (a, b) = (2 * j, 2 * j + 1);
        (format!("contactStiffness[{a}]"), format!("contactStiffness[{a}], contactStiffness[{b}], mP[{a}], mP[{b}], dP[{a}], dP[{b}], hP[{a}], hP[{b}]"))
    };
    match i {
        0..=3 => pair(i),
        4 => ("contactStiffness[0]".into(), "contactStiffness[0] to [3], dA[0], dA[1], hA[0], hA[1], mA[0], mA[1], mP[0] to [3]".into()),
        5 => ("contactStiffness[4]".into(), "contactStiffness[4] to [7], dA[2], dA[3], hA[2], hA[3], mA[2], mA[3], mP[4] to [7]".into()),
        6 => ("contactStiffness[0]".into(), "contactStiffness, dB, hB, mB, mA, mP".into()),
        _ if i < sys.beam_dof() => match sys.contact_dof.iter().position(|&d| d == i) {
            Some(c) => (format!("contactStiffness[{c}]"), format!("contactStiffness[{c}], cableTension, cableMass, the cable elements beside P{} (ne, spans, roller gaps)", c + 1)),
            None => ("cableTension".into(), "cableTension, cableMass, the cable element lengths (ne, spanLeft, spanRight, the roller gaps)".into()),
        },
        _ => ("beamEi".into(), "beamEi, beamMass, beamLength, mTb".into()),
    }
}

/// Reject a combination of parameters whose per-DOF stiffness-to-mass ratios `K_ii / M_ii`
/// spread over more than [`MAX_RATIO_SPREAD`] (the lowest modes would be lost in round-off),
/// naming the fields of the stiffest and the softest DOF; also a DOF without mass or with a
/// non-positive or non-finite diagonal stiffness.
pub fn check_conditioning(sys: &System, lin: &Linear) -> Result<(), ParamError> {
    for i in 0..sys.n {
        let (m, k) = (lin.m[(i, i)], lin.k[(i, i)]);
        if !(m > 0.0 && m.is_finite()) {
            return Err(ParamError::SingularMass {
                field: "mP".into(),
                detail: format!("the mass matrix is not positive definite: DOF {} has no mass ({}); every balancer needs a moving mass", dof_name(sys, i), dof_fields(sys, i).1),
            });
        }
        if !(k > 0.0 && k.is_finite()) {
            return Err(ParamError::Invalid {
                field: dof_fields(sys, i).0,
                detail: format!("DOF {} has no positive stiffness ({})", dof_name(sys, i), dof_fields(sys, i).1),
            });
        }
    }
    let (stiff, soft, spread) = extreme_dofs(sys, lin);
    if !(spread <= MAX_RATIO_SPREAD) {
        let (f_hi, all_hi) = dof_fields(sys, stiff);
        let (f_lo, all_lo) = dof_fields(sys, soft);
        return Err(ParamError::Invalid {
            field: f_hi.clone(),
            detail: format!(
                "this combination of parameters is too far from a battery's proportions: {f_hi} with DOF {} ({all_hi}) is {} times stiffer for its mass than {f_lo} with DOF {} ({all_lo}); the modal analysis needs ratios within {} (soften {f_hi} or stiffen {f_lo})",
                dof_name(sys, stiff),
                num(spread),
                dof_name(sys, soft),
                num(MAX_RATIO_SPREAD)
            ),
        });
    }
    Ok(())
}
