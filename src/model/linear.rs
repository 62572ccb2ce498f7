//! Linear part of paper eq. (7): `M ẍ + C ẋ + K x + f0 cos Ωt`, read off the exact equations.
//!
//! - `M[:, j] = I(0, e_j)` (the inertial forces are linear in ẍ at x = 0),
//! - `K[:, j] = ∂G/∂x_j (0)`, the ε¹ coefficient of `G(ε e_j)` computed with jets (exact),
//! - `C = diag(d_l)` (paper eq. 6),
//! - `f0 = −B(0)` per unit λ, so that eq. (7) reads `… + λ f0 cos Ωt = 0`.

use super::system::System;
use crate::scalar::Jet;
use nalgebra::{DMatrix, DVector};

/// The linearized system of paper eq. (7), nondimensional.
#[derive(Clone, Debug)]
pub struct Linear {
    /// Mass matrix M (symmetric positive definite).
    pub m: DMatrix<f64>,
    /// Stiffness matrix K (symmetric).
    pub k: DMatrix<f64>,
    /// Damping matrix C = diag(d_l).
    pub c: DMatrix<f64>,
    /// Forcing vector f0 per unit λ (eq. 7 sign convention).
    pub f0: DVector<f64>,
}

impl Linear {
    /// Linearize `sys` about the reference configuration.
    pub fn new(sys: &System) -> Linear {
        let n = sys.n;
        let zero = vec![0.0; n];
        let mut m = DMatrix::zeros(n, n);
        let mut k = DMatrix::zeros(n, n);
        let mut col = vec![0.0; n];
        let mut e = vec![0.0; n];
        let mut xj = vec![Jet::default(); n];
        let mut out = vec![Jet::default(); n];
        for j in 0..n {
            e[j] = 1.0;
            col.iter_mut().for_each(|v| *v = 0.0);
            sys.add_inertia(&zero, &e, &mut col);
            for i in 0..n {
                m[(i, j)] = col[i];
            }
            xj[j] = Jet::line(0.0, 1.0);
            out.iter_mut().for_each(|v| *v = Jet::default());
            sys.add_stiffness(&xj, &mut out);
            for i in 0..n {
                k[(i, j)] = out[i].c[1];
            }
            xj[j] = Jet::default();
            e[j] = 0.0;
        }
        // Symmetrize round-off (both are symmetric analytically).
        let m = (&m + m.transpose()) * 0.5;
        let k = (&k + k.transpose()) * 0.5;
        let c = DMatrix::from_diagonal(&DVector::from_vec(sys.damping.clone()));
        let mut b = vec![0.0; n];
        sys.add_load(&zero, &mut b);
        let f0 = -DVector::from_vec(b);
        Linear { m, k, c, f0 }
    }
}
