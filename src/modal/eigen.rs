//! Undamped linear modes: the generalized symmetric eigenproblem `K ψ = ω² M ψ` (paper eq. 8).
//!
//! Solved by the Cholesky reduction (Golub & Van Loan, *Matrix Computations*, 4th ed., §8.7.2):
//! `M = L Lᵀ`, `A = L⁻¹ K L⁻ᵀ`, `A y = ω² y` by nalgebra's symmetric QR eigensolver, then
//! `ψ = L⁻ᵀ y`, so that `ΨᵀMΨ = I` and `ΨᵀKΨ = diag(ω²)` (mass normalization, paper §3).
//! Each mode's sign is fixed so that its largest-magnitude component is positive.

use crate::model::{Linear, ParamError, System};
use nalgebra::{DMatrix, DVector};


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
/// eigenvalue λ of K.
pub fn generalized_eigen(mmat: &DMatrix<f64>, kmat: &DMatrix<f64>) -> Result<(Vec<f64>, DMatrix<f64>), Option<f64>> {
    let n = mmat.nrows();
    let chol = mmat.clone().cholesky().ok_or(None)?;
    let l = chol.l();
    // A = L⁻¹ K L⁻ᵀ
    let linv_k = l.solve_lower_triangular(kmat).ok_or(None)?;
    let a = l.solve_lower_triangular(&linv_k.transpose()).ok_or(None)?;
    let a = (&a + a.transpose()) * 0.5;
    let eig = a.symmetric_eigen();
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

/// Modal analysis of the linearized system.
pub fn modal_analysis(sys: &System, lin: &Linear) -> Result<Modal, ParamError> {
    let n = sys.n;
    let (omega, shapes) = generalized_eigen(&lin.m, &lin.k).map_err(|e| match e {
        None => ParamError::SingularMass {
            field: "mP".into(),
            detail: "the mass matrix is not positive definite: every balancer needs a moving mass".into(),
        },
        Some(lam) => ParamError::Invalid {
            field: "contactStiffness".into(),
            detail: format!("the stiffness matrix is not positive definite (eigenvalue {lam:e})"),
        },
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
