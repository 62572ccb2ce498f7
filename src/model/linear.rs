//! Linear part of paper eq. (7): `M ẍ + C ẋ + K x + f0 cos Ωt`, read off the exact equations.
//!
//! - `M[:, j] = I(0, e_j)` (the inertial forces are linear in ẍ at x = 0),
//! - `K[:, j] = ∂G/∂x_j (0)`, the ε¹ coefficient of `G(ε e_j)` computed with jets (exact),
//! - `C = diag(d_l)` (paper eq. 6),
//! - `f0 = −B(0)` per unit λ, so that eq. (7) reads `… + λ f0 cos Ωt = 0`; under the
//!   travelling-wave load ([`super::load`]) `λ (f0 cos Ωt + f0s sin Ωt)` with
//!   `f0 = −Σ_i cos φ_i b_i`, `f0s = −Σ_i sin φ_i b_i`, `b_i = J_Pi(0)ᵀ e2`.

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
    /// Forcing vector f0 per unit λ (eq. 7 sign convention): the cos Ωt part of the load.
    pub f0: DVector<f64>,
    /// The sin Ωt part f0s of the load per unit λ (zero for the in-phase loads).
    pub f0s: DVector<f64>,
    /// The loads are the paper's in-phase ones (`f0s = 0`; no [`System::phases`]).
    pub in_phase: bool,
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
        let (f0, f0s) = match &sys.phases {
            None => {
                let mut b = vec![0.0; n];
                sys.add_load(&zero, &mut b);
                (-DVector::from_vec(b), DVector::zeros(n))
            }
            Some(ph) => {
                let (mut fc, mut fs) = (DVector::zeros(n), DVector::zeros(n));
                for (bi, &p) in sys.roller_columns_at_rest().iter().zip(ph) {
                    let (sp, cp) = p.sin_cos();
                    for j in 0..n {
                        fc[j] -= cp * bi[j];
                        fs[j] -= sp * bi[j];
                    }
                }
                (fc, fs)
            }
        };
        Linear { m, k, c, f0, f0s, in_phase: sys.phases.is_none() }
    }

    /// The steady harmonic response of eq. (7)'s linear part to the load `Re(G e^{iΩt})`,
    /// `G = gr + i gi`: `x(t) = xc cos Ωt + xs sin Ωt` from the complex dynamic stiffness
    /// `(K − Ω² M + iΩ C) X = G` solved in real form `[D −ΩC; ΩC D] [Re X; Im X] = [gr; gi]`
    /// (`D = K − Ω² M`), so `xc = Re X`, `xs = −Im X`. None where the real form is singular
    /// (undamped, Ω at a natural frequency).
    pub fn harmonic_response(&self, big_omega: f64, gr: &DVector<f64>, gi: &DVector<f64>) -> Option<(DVector<f64>, DVector<f64>)> {
        let n = self.m.nrows();
        let d = &self.k - &self.m * (big_omega * big_omega);
        let c = &self.c * big_omega;
        let mut a = DMatrix::zeros(2 * n, 2 * n);
        a.view_mut((0, 0), (n, n)).copy_from(&d);
        a.view_mut((n, n), (n, n)).copy_from(&d);
        a.view_mut((0, n), (n, n)).copy_from(&(-&c));
        a.view_mut((n, 0), (n, n)).copy_from(&c);
        let mut rhs = DVector::zeros(2 * n);
        rhs.rows_mut(0, n).copy_from(gr);
        rhs.rows_mut(n, n).copy_from(gi);
        let s = a.lu().solve(&rhs)?;
        Some((s.rows(0, n).into_owned(), -s.rows(n, n).into_owned()))
    }
}
