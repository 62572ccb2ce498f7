//! One-mode projection of the nonlinear equations of motion (paper eqs. 23–24) and the
//! effective nonlinearity coefficient Γ_m of eq. (27).
//!
//! With `x = ψ_m q`, premultiplying eq. (7) by ψ_mᵀ gives (eq. 23, with the cubic inertial term
//! written `c_i3 q² q̈` as its definition in eq. 24 implies)
//! `q̈ + c_m q̇ + ω² q + c_i2 q q̈ + c_d2 q̇² + c_k2 q² + c_i3 q² q̈ + c_d3 q q̇² + c_k3 q³ + f_m cos Ωt = 0`
//! with `c_i2 = ψᵀ i2(ψ,ψ)`, `c_d2 = ψᵀ d2(ψ,ψ)`, `c_k2 = ψᵀ g2(ψ,ψ)`, `c_i3 = ψᵀ i3(ψ,ψ,ψ)`,
//! `c_d3 = ψᵀ d3(ψ,ψ,ψ)`, `c_k3 = ψᵀ g3(ψ,ψ,ψ)` (eq. 24). Multiple scales to third order give
//! `ω_nl = ω + Γ a²` with (eq. 27)
//! `Γ = −[10 c_k2² + ((10 c_d2 − 11 c_i2) c_k2 − 9 c_k3) ω² + (4 c_d2² − 3 c_d3 − 7 c_d2 c_i2 + c_i2² + 9 c_i3) ω⁴] / (24 ω³)`.
//! Eq. (27) was re-derived independently by the Lindstedt–Poincaré method (sympy) and agrees
//! term by term; with only c_k2, c_k3 it is Nayfeh's quadratic–cubic Duffing result
//! (Nayfeh & Mook, *Nonlinear Oscillations*, 1979, §4.2). The Table 2 split sets the other
//! families of coefficients to zero.

use crate::operators::NonlinearOps;
use nalgebra::DVector;
use serde::{Deserialize, Serialize};

/// The six modal coefficients of eq. (24).
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, Default)]
#[serde(rename_all = "camelCase")]
pub struct ModalCoefficients {
    /// Quadratic inertial c_i2.
    pub ci2: f64,
    /// Quadratic velocity c_d2.
    pub cd2: f64,
    /// Quadratic stiffness c_k2.
    pub ck2: f64,
    /// Cubic inertial c_i3.
    pub ci3: f64,
    /// Cubic velocity c_d3.
    pub cd3: f64,
    /// Cubic stiffness c_k3.
    pub ck3: f64,
}

/// Γ by eq. (27) with its Table 2 split.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct GammaSplit {
    /// All terms.
    pub all: f64,
    /// Inertia only (c_d·, c_k· = 0).
    pub inertia: f64,
    /// Velocity only (c_i·, c_k· = 0).
    pub velocity: f64,
    /// Stiffness only (c_i·, c_d· = 0).
    pub stiffness: f64,
}

/// Eq. (27).
pub fn gamma_eq27(c: &ModalCoefficients, w: f64) -> f64 {
    let w2 = w * w;
    -(10.0 * c.ck2 * c.ck2
        + ((10.0 * c.cd2 - 11.0 * c.ci2) * c.ck2 - 9.0 * c.ck3) * w2
        + (4.0 * c.cd2 * c.cd2 - 3.0 * c.cd3 - 7.0 * c.cd2 * c.ci2 + c.ci2 * c.ci2 + 9.0 * c.ci3) * w2 * w2)
        / (24.0 * w2 * w)
}

impl ModalCoefficients {
    /// Γ by eq. (27) and the split of Table 2.
    pub fn gamma(&self, w: f64) -> GammaSplit {
        let z = 0.0;
        GammaSplit {
            all: gamma_eq27(self, w),
            inertia: gamma_eq27(&ModalCoefficients { ci2: self.ci2, ci3: self.ci3, cd2: z, cd3: z, ck2: z, ck3: z }, w),
            velocity: gamma_eq27(&ModalCoefficients { cd2: self.cd2, cd3: self.cd3, ci2: z, ci3: z, ck2: z, ck3: z }, w),
            stiffness: gamma_eq27(&ModalCoefficients { ck2: self.ck2, ck3: self.ck3, ci2: z, ci3: z, cd2: z, cd3: z }, w),
        }
    }

    /// Eq. (29): amplitude of the third harmonic in the one-mode solution.
    pub fn q3_hat(&self, w: f64) -> f64 {
        let c = self;
        let w2 = w * w;
        (2.0 * c.ck2 * c.ck2 - ((6.0 * c.cd2 + 7.0 * c.ci2) * c.ck2 - 3.0 * c.ck3) * w2
            + (4.0 * c.cd2 * c.cd2 - 3.0 * c.cd3 + 9.0 * c.cd2 * c.ci2 + 5.0 * c.ci2 * c.ci2 - 3.0 * c.ci3) * w2 * w2)
            / (24.0 * w2 * w2)
    }
}

/// Eq. (24) for the mass-normalized mode ψ.
pub fn one_mode_coefficients(ops: &dyn NonlinearOps, psi: &DVector<f64>) -> ModalCoefficients {
    ModalCoefficients {
        ci2: psi.dot(&ops.i2(psi, psi)),
        cd2: psi.dot(&ops.d2(psi)),
        ck2: psi.dot(&ops.g2(psi)),
        ci3: psi.dot(&ops.i3(psi, psi)),
        cd3: psi.dot(&ops.d3(psi, psi)),
        ck3: psi.dot(&ops.g3(psi)),
    }
}
