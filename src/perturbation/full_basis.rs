//! Full-modal-basis multiple scales for the nonlinearity of mode m (paper eqs. 9–22).
//!
//! First order (eq. 13): `x1 = A ψ e^{iωt0} + cc`. With `G = g2(ψ,ψ)`, `D = d2(ψ,ψ)`,
//! `I = i2(ψ,ψ)`, the second-order problem (eq. 11) has the non-resonant right-hand side
//! `r2 = −A² e^{2iωt0}(G − ω²D − ω²I) − 2AĀ(G + ω²D − ω²I) + cc`, so (eq. 14)
//! `x2 = A² X21 e^{2iωt0} + AĀ X22 + cc(first term)`, with the modal sums over the basis 𝔅
//! `X21 = −Σ_{s∈𝔅} ψ_s ψ_sᵀ(G − ω²D − ω²I)/(ω_s² − 4ω²)`, `X22 = −2 Σ_{s∈𝔅} ψ_s ψ_sᵀ(G + ω²D − ω²I)/ω_s²`
//! (eq. 15; 𝔅 = all N_s modes is the full basis, 𝔅 = {m} the one-mode projection).
//!
//! Third order (eq. 12, D̂ = 2M from d²/dt² = ∂0² + 2ε²∂0∂2): the e^{iωt0} part of ψᵀ r3
//! vanishes (eq. 17) iff `2iω ∂2A + κ A²Ā = 0` with
//! `κ = ψᵀ[2g2(ψ,X21) + 2g2(ψ,X22) + 3g3(ψ,ψ,ψ) + 4ω² d2(ψ,X21) + ω² d3(ψ,ψ,ψ)
//!        − 4ω² i2(ψ,X21) − ω² i2(X21,ψ) − ω² i2(X22,ψ) − 3ω² i3(ψ,ψ,ψ)]`,
//! i.e. eq. (19) with `Γ_m = κ / (8ω)`. With 𝔅 = {m} this reduces exactly to eq. (27).

use crate::operators::NonlinearOps;
use nalgebra::{DMatrix, DVector};

/// Full-basis nonlinearity of one mode.
#[derive(Clone, Debug)]
pub struct FullBasisGamma {
    /// Γ_m.
    pub gamma: f64,
    /// Second-harmonic vector X21 of eq. (14).
    pub x21: DVector<f64>,
    /// Drift vector X22 of eq. (14).
    pub x22: DVector<f64>,
    /// Smallest |ω_s² − 4ω_m²| over the basis (small-divisor diagnostic: 2:1 internal resonance).
    pub min_divisor: f64,
    /// Mode (1-based) attaining [`Self::min_divisor`].
    pub min_divisor_mode: usize,
}

/// Γ_m of mode `m` (0-based) with the modes `basis` (0-based) in the second-order solution;
/// `omega`, `shapes` are the mass-normalized linear modes.
pub fn full_basis_gamma(ops: &dyn NonlinearOps, omega: &[f64], shapes: &DMatrix<f64>, m: usize, basis: &[usize]) -> FullBasisGamma {
    let psi = shapes.column(m).into_owned();
    let w = omega[m];
    let w2 = w * w;
    let g = ops.g2(&psi);
    let d = ops.d2(&psi);
    let i = ops.i2(&psi, &psi);
    let r21 = -(&g - &d * w2 - &i * w2);
    let r22 = -(&g + &d * w2 - &i * w2) * 2.0;
    let n = psi.len();
    let mut x21 = DVector::zeros(n);
    let mut x22 = DVector::zeros(n);
    let mut min_divisor = f64::INFINITY;
    let mut min_divisor_mode = 0;
    for &s in basis {
        let ps = shapes.column(s).into_owned();
        let ws2 = omega[s] * omega[s];
        let div = ws2 - 4.0 * w2;
        if div.abs() < min_divisor {
            min_divisor = div.abs();
            min_divisor_mode = s + 1;
        }
        x21 += &ps * (ps.dot(&r21) / div);
        x22 += &ps * (ps.dot(&r22) / ws2);
    }
    let kappa = psi.dot(
        &(ops.g2_uv(&psi, &x21) * 2.0 + ops.g2_uv(&psi, &x22) * 2.0 + ops.g3(&psi) * 3.0
            + ops.d2_vw(&psi, &x21) * (4.0 * w2)
            + ops.d3(&psi, &psi) * w2
            - ops.i2(&psi, &x21) * (4.0 * w2)
            - ops.i2(&x21, &psi) * w2
            - ops.i2(&x22, &psi) * w2
            - ops.i3(&psi, &psi) * (3.0 * w2)),
    );
    FullBasisGamma { gamma: kappa / (8.0 * w), x21, x22, min_divisor, min_divisor_mode }
}
