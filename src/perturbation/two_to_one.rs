//! Two-to-one internal resonance ω_n ≈ 2ω_m (paper §5.2, eqs. 35–46): the second-order
//! multiple-scales modulation equations computed from the model's quadratic operators, in
//! Cartesian form, and the closed-form saturation solution.
//!
//! With damping at ε and forcing at ε² (paper §5.2), `x = ε x1 + ε² x2`, the first order is
//! eq. (38): `x1 = A_m ψ_m e^{iω_m t0} + A_n ψ_n e^{iω_n t0} + cc`. The second-order right-hand
//! side (eq. 37, with the `−2M ∂0∂1 x1` term of `d²/dt²`) is
//! `r2 = −2M∂0∂1x1 − C∂0x1 − g2(x1,x1) − d2(∂0x1,∂0x1) − i2(x1,∂0²x1) − λ f0 cos Ωt`.
//! With `ω_n = 2ω_m + εσ2` the products `Ā_m A_n e^{i(ω_n−ω_m)t0}` and `A_m² e^{2iω_m t0}` are
//! resonant with modes m and n. The solvability conditions (41), i.e. `ψ_kᵀ r2` free of
//! `e^{iω_k t0}`, give (ψᵀMψ = 1)
//! - `2iω_m A_m' + iω_m C_m A_m + Λ_m Ā_m A_n e^{iσ2 t1} + ½F_m e^{iσ1 t1} [Ω ≈ ω_m] = 0`,
//! - `2iω_n A_n' + iω_n C_n A_n + Λ_n A_m² e^{−iσ2 t1} + ½F_n e^{iσ1 t1} [Ω ≈ ω_n] = 0`,
//!
//! with the quadratic interaction coefficients (bilinear, polarized operators)
//! - `Λ_m = ψ_mᵀ[2g2(ψ_m,ψ_n) + 2ω_mω_n d2(ψ_m,ψ_n) − ω_n² i2(ψ_m,ψ_n) − ω_m² i2(ψ_n,ψ_m)]`,
//! - `Λ_n = ψ_nᵀ[g2(ψ_m,ψ_m) − ω_m² d2(ψ_m,ψ_m) − ω_m² i2(ψ_m,ψ_m)]`,
//!
//! `C_k = ξ ψ_kᵀCψ_k` and `F_k = λ ψ_kᵀf0`. These are eqs. (43) and (45) with
//! `Λ_m = −(α1 + α2ω_m²)`, `Λ_n = −(½α1 + ⅛α2ω_n²)`, `F_k = −2𝓕_k` in the paper's notation
//! (the stiffness parts satisfy Λ_m = 2Λ_n exactly, as a cubic potential `c q_m² q_n` implies).
//!
//! Cartesian form (so that the single-mode solution `A_m = 0` is a regular point, unlike the
//! polar form of eqs. 44, 46): `A_k = ½ z_k e^{iν_k t1}` with `z_k = p_k + i q_k`, and
//! `ν_m = σ1, ν_n = 2σ1 − σ2` for Ω = ω_m + σ1, or `ν_n = σ1, ν_m = (σ1 + σ2)/2` for
//! Ω = ω_n + σ1; then the system is autonomous:
//! - `z_m' = −(iν_m + ½C_m) z_m + i k_m z̄_m z_n + i f_m`,
//! - `z_n' = −(iν_n + ½C_n) z_n + i k_n z_m² + i f_n`,
//!
//! `k_k = Λ_k/(4ω_k)`, `f_k = F_k/(2ω_k)` (only the excited mode's f is non-zero), and
//! `a_k = |z_k|` is the physical modal amplitude (`x ≈ a_k ψ_k cos(…)`, ε = 1).
//!
//! Saturation (Ω ≈ ω_n; Nayfeh & Mook, *Nonlinear Oscillations*, 1979, §6.5.1, written for these
//! coefficients): the single-mode solution `z_m = 0`, `z_n = i f_n/(iν_n + ½C_n)` is stable while
//! `k_m² a_n² < ν_m² + ¼C_m²`. On the two-mode branch the m equation fixes
//! `a_n* = sqrt(ν_m² + ¼C_m²)/|k_m|` whatever the load (saturation), and the n equation gives
//! `u = a_m²` from `|c + i k_n u| = |f_n|`, `c = −(iν_n + ½C_n) w`, `w = (iν_m + ½C_m)/(i k_m)`:
//! `u = [−Im c ± sqrt(f_n² − (Re c)²)]/k_n`. The threshold is `|f_n| = |c|`, i.e.
//! `λ* = a_n* sqrt(ν_n² + ¼C_n²)·2ω_n/|ψ_nᵀf0|`.

use crate::operators::NonlinearOps;
use nalgebra::{DMatrix, DVector, Matrix4, Vector4};
use serde::Serialize;

/// Which mode the load excites.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "camelCase")]
pub enum Excited {
    /// Ω ≈ ω_m (paper §5.2.1, eq. 43).
    M,
    /// Ω ≈ ω_n (paper §5.2.2, eq. 45).
    N,
}

/// Quadratic interaction coefficients of the pair (m, n), with their split by origin.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Copy, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct InteractionCoefficients {
    /// Λ_m (all terms).
    pub lambda_m: f64,
    /// Λ_n (all terms).
    pub lambda_n: f64,
    /// Stiffness (g2) part of Λ_m.
    pub lambda_m_stiffness: f64,
    /// Velocity (d2) part of Λ_m.
    pub lambda_m_velocity: f64,
    /// Inertia (i2) part of Λ_m.
    pub lambda_m_inertia: f64,
    /// Stiffness (g2) part of Λ_n.
    pub lambda_n_stiffness: f64,
    /// Velocity (d2) part of Λ_n.
    pub lambda_n_velocity: f64,
    /// Inertia (i2) part of Λ_n.
    pub lambda_n_inertia: f64,
}

/// Λ_m and Λ_n of the pair (m, n) (0-based modes) from the quadratic operators, with the
/// frequencies set to the exact tuning `ω_n = 2ω_m` inside the coefficients (the difference
/// εσ2 is of higher order; it is kept in the detunings ν). At exact tuning the coefficients of a
/// Lagrangian system satisfy `ω_m Λ_m = ω_n Λ_n` (the modulation equations then conserve the
/// energy `ω_m² a_m² + ω_n² a_n²` without damping and load; checked in the tests).
pub fn interaction_coefficients(ops: &dyn NonlinearOps, omega: &[f64], shapes: &DMatrix<f64>, m: usize, n: usize) -> InteractionCoefficients {
    interaction_coefficients_at(ops, omega[m], 2.0 * omega[m], &shapes.column(m).into_owned(), &shapes.column(n).into_owned())
}

/// Λ_m, Λ_n with given frequencies ω_m, ω_n in the coefficients.
pub fn interaction_coefficients_at(ops: &dyn NonlinearOps, wm: f64, wn: f64, pm: &DVector<f64>, pn: &DVector<f64>) -> InteractionCoefficients {
    let lambda_m_stiffness = 2.0 * pm.dot(&ops.g2_uv(pm, pn));
    let lambda_m_velocity = 2.0 * wm * wn * pm.dot(&ops.d2_vw(pm, pn));
    let lambda_m_inertia = -pm.dot(&(ops.i2(pm, pn) * (wn * wn) + ops.i2(pn, pm) * (wm * wm)));
    let lambda_n_stiffness = pn.dot(&ops.g2(pm));
    let lambda_n_velocity = -wm * wm * pn.dot(&ops.d2(pm));
    let lambda_n_inertia = -wm * wm * pn.dot(&ops.i2(pm, pm));
    InteractionCoefficients {
        lambda_m: lambda_m_stiffness + lambda_m_velocity + lambda_m_inertia,
        lambda_n: lambda_n_stiffness + lambda_n_velocity + lambda_n_inertia,
        lambda_m_stiffness,
        lambda_m_velocity,
        lambda_m_inertia,
        lambda_n_stiffness,
        lambda_n_velocity,
        lambda_n_inertia,
    }
}

/// Everything the modulation equations of the pair need, independent of λ, σ1 and ξ.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Copy, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct PairData {
    /// ω_m (linear).
    pub omega_m: f64,
    /// ω_n as used: 2ω_m + σ2.
    pub omega_n: f64,
    /// σ2 = ω_n − 2ω_m (the model's own or the one set by the user).
    pub sigma2: f64,
    /// Interaction coefficients.
    pub coeffs: InteractionCoefficients,
    /// Modal damping ψ_mᵀCψ_m (before ξ).
    pub damping_m: f64,
    /// Modal damping ψ_nᵀCψ_n (before ξ).
    pub damping_n: f64,
    /// Modal force per unit λ, ψ_mᵀf0.
    pub force_m: f64,
    /// Modal force per unit λ, ψ_nᵀf0.
    pub force_n: f64,
}

impl PairData {
    /// The pair (m, n) (0-based) of a system with mass-normalized modes `omega`, `shapes`,
    /// damping matrix `c` and load vector `f0` (per unit λ): ω_n is taken as 2ω_m + σ2.
    #[allow(clippy::too_many_arguments)]
    pub fn new(ops: &dyn NonlinearOps, omega: &[f64], shapes: &DMatrix<f64>, c: &DMatrix<f64>, f0: &DVector<f64>, m: usize, n: usize, sigma2: f64) -> PairData {
        let (pm, pn) = (shapes.column(m), shapes.column(n));
        PairData {
            omega_m: omega[m],
            omega_n: 2.0 * omega[m] + sigma2,
            sigma2,
            coeffs: interaction_coefficients(ops, omega, shapes, m, n),
            damping_m: (pm.transpose() * c * pm)[(0, 0)],
            damping_n: (pn.transpose() * c * pn)[(0, 0)],
            force_m: pm.dot(f0),
            force_n: pn.dot(f0),
        }
    }

    /// The pair with the modal forces of the loads of `lin` ([`crate::model::load::ModalForce::
    /// effective`]: ψᵀf0 for in-phase loads, the modulus of the complex modal force of the
    /// travelling wave; only the excited mode's force enters eqs. 43–46, so its phase is a time
    /// shift). `shapes` as in [`Self::new`].
    pub fn with_load(mut self, lin: &crate::model::Linear, shapes: &DMatrix<f64>, m: usize, n: usize) -> PairData {
        let f = |k: usize| crate::model::load::modal_force(lin, &shapes.column(k).into_owned()).effective();
        self.force_m = f(m);
        self.force_n = f(n);
        self
    }
}

/// Which quantity a continuation varies.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "camelCase")]
pub enum Parameter {
    /// ln λ (force-response curves; σ1 fixed).
    LogLambda,
    /// σ1 (frequency-response curves; λ fixed).
    Sigma1,
}

/// The autonomous Cartesian modulation equations at given (λ, σ1, ξ).
#[derive(Clone, Copy, Debug)]
pub struct TwoToOne {
    /// Pair data.
    pub pair: PairData,
    /// Excited mode.
    pub excited: Excited,
    /// Load amplitude λ.
    pub lambda: f64,
    /// External detuning σ1 = Ω − ω_excited.
    pub sigma1: f64,
    /// Damping scale ξ.
    pub xi: f64,
}

/// Coefficients of the Cartesian vector field, derived from [`TwoToOne`].
#[derive(Clone, Copy, Debug)]
struct Field {
    nu_m: f64,
    nu_n: f64,
    hc_m: f64,
    hc_n: f64,
    k_m: f64,
    k_n: f64,
    f_m: f64,
    f_n: f64,
    /// ∂ν_m/∂σ1, ∂ν_n/∂σ1.
    dnu_m: f64,
    dnu_n: f64,
}

impl TwoToOne {
    fn field(&self) -> Field {
        let p = &self.pair;
        let (nu_m, nu_n, dnu_m, dnu_n) = match self.excited {
            Excited::M => (self.sigma1, 2.0 * self.sigma1 - p.sigma2, 1.0, 2.0),
            Excited::N => (0.5 * (self.sigma1 + p.sigma2), self.sigma1, 0.5, 1.0),
        };
        let (f_m, f_n) = match self.excited {
            Excited::M => (self.lambda * p.force_m / (2.0 * p.omega_m), 0.0),
            Excited::N => (0.0, self.lambda * p.force_n / (2.0 * p.omega_n)),
        };
        Field {
            nu_m,
            nu_n,
            hc_m: 0.5 * self.xi * p.damping_m,
            hc_n: 0.5 * self.xi * p.damping_n,
            k_m: p.coeffs.lambda_m / (4.0 * p.omega_m),
            k_n: p.coeffs.lambda_n / (4.0 * p.omega_n),
            f_m,
            f_n,
            dnu_m,
            dnu_n,
        }
    }

    /// Physical forcing frequency Ω = ω_excited + σ1.
    pub fn omega_load(&self) -> f64 {
        match self.excited {
            Excited::M => self.pair.omega_m + self.sigma1,
            Excited::N => self.pair.omega_n + self.sigma1,
        }
    }

    /// Right-hand side `u' = R(u)`, `u = (p_m, q_m, p_n, q_n)`.
    pub fn rhs(&self, u: &Vector4<f64>) -> Vector4<f64> {
        let f = self.field();
        let (pm, qm, pn, qn) = (u[0], u[1], u[2], u[3]);
        // z_m' = −(iν_m + ½C_m) z_m + i k_m z̄_m z_n + i f_m
        let re_m = -f.hc_m * pm + f.nu_m * qm - f.k_m * (pm * qn - qm * pn);
        let im_m = -f.nu_m * pm - f.hc_m * qm + f.k_m * (pm * pn + qm * qn) + f.f_m;
        // z_n' = −(iν_n + ½C_n) z_n + i k_n z_m² + i f_n
        let re_n = -f.hc_n * pn + f.nu_n * qn - 2.0 * f.k_n * pm * qm;
        let im_n = -f.nu_n * pn - f.hc_n * qn + f.k_n * (pm * pm - qm * qm) + f.f_n;
        Vector4::new(re_m, im_m, re_n, im_n)
    }

    /// Sum of the magnitudes of the terms of each equation (scale for relative residuals).
    pub fn term_scale(&self, u: &Vector4<f64>) -> f64 {
        let f = self.field();
        let (pm, qm, pn, qn) = (u[0].abs(), u[1].abs(), u[2].abs(), u[3].abs());
        let s_m = (f.hc_m.abs() + f.nu_m.abs()) * (pm + qm) + 2.0 * f.k_m.abs() * (pm + qm) * (pn + qn) + f.f_m.abs();
        let s_n = (f.hc_n.abs() + f.nu_n.abs()) * (pn + qn) + f.k_n.abs() * (pm + qm) * (pm + qm) + f.f_n.abs();
        s_m.max(s_n)
    }

    /// Jacobian ∂R/∂u (analytic).
    pub fn jacobian(&self, u: &Vector4<f64>) -> Matrix4<f64> {
        let f = self.field();
        let (pm, qm, pn, qn) = (u[0], u[1], u[2], u[3]);
        let (km, kn) = (f.k_m, f.k_n);
        Matrix4::new(
            -f.hc_m - km * qn, f.nu_m + km * pn, km * qm, -km * pm,
            -f.nu_m + km * pn, -f.hc_m + km * qn, km * pm, km * qm,
            -2.0 * kn * qm, -2.0 * kn * pm, -f.hc_n, f.nu_n,
            2.0 * kn * pm, -2.0 * kn * qm, -f.nu_n, -f.hc_n,
        )
    }

    /// ∂R/∂(ln λ) (= ∂R/∂λ · λ: the forcing terms).
    pub fn d_log_lambda(&self) -> Vector4<f64> {
        let f = self.field();
        Vector4::new(0.0, f.f_m, 0.0, f.f_n)
    }

    /// ∂R/∂σ1.
    pub fn d_sigma1(&self, u: &Vector4<f64>) -> Vector4<f64> {
        let f = self.field();
        Vector4::new(f.dnu_m * u[1], -f.dnu_m * u[0], f.dnu_n * u[3], -f.dnu_n * u[2])
    }

    /// Set the continuation parameter.
    pub fn with_parameter(&self, which: Parameter, value: f64) -> TwoToOne {
        let mut s = *self;
        match which {
            Parameter::LogLambda => s.lambda = value.exp(),
            Parameter::Sigma1 => s.sigma1 = value,
        }
        s
    }

    /// Current value of the continuation parameter.
    pub fn parameter(&self, which: Parameter) -> f64 {
        match which {
            Parameter::LogLambda => self.lambda.ln(),
            Parameter::Sigma1 => self.sigma1,
        }
    }

    /// ∂R/∂(parameter).
    pub fn d_parameter(&self, which: Parameter, u: &Vector4<f64>) -> Vector4<f64> {
        match which {
            Parameter::LogLambda => self.d_log_lambda(),
            Parameter::Sigma1 => self.d_sigma1(u),
        }
    }

    /// The single-mode solution for Ω ≈ ω_n (`z_m = 0`): `z_n = i f_n/(iν_n + ½C_n)`.
    /// For Ω ≈ ω_m, the linear first guess `z_m = i f_m/(iν_m + ½C_m)`, `z_n = i k_n z_m²/(iν_n + ½C_n)`.
    pub fn linear_guess(&self) -> Vector4<f64> {
        let f = self.field();
        // i f / (iν + h) = i f (h − iν)/(h² + ν²) = (fν + i f h)/(h² + ν²)
        let lin = |ff: f64, nu: f64, h: f64| {
            let d = h * h + nu * nu;
            (ff * nu / d, ff * h / d)
        };
        match self.excited {
            Excited::N => {
                let (p, q) = lin(f.f_n, f.nu_n, f.hc_n);
                Vector4::new(0.0, 0.0, p, q)
            }
            Excited::M => {
                let (p, q) = lin(f.f_m, f.nu_m, f.hc_m);
                // i k_n z_m² = i k_n (p² − q² + 2ipq) = (−2k_n pq) + i k_n (p² − q²)
                let (sr, si) = (-2.0 * f.k_n * p * q, f.k_n * (p * p - q * q));
                // (sr + i si)/(iν_n + h_n)
                let d = f.hc_n * f.hc_n + f.nu_n * f.nu_n;
                let (zr, zi) = ((sr * f.hc_n + si * f.nu_n) / d, (si * f.hc_n - sr * f.nu_n) / d);
                Vector4::new(p, q, zr, zi)
            }
        }
    }

    /// Saturation data for Ω ≈ ω_n (closed form; `None` for Ω ≈ ω_m or k_m = 0).
    pub fn saturation(&self) -> Option<Saturation> {
        if self.excited != Excited::N {
            return None;
        }
        let f = self.field();
        if f.k_m == 0.0 || f.k_n == 0.0 || self.pair.force_n == 0.0 {
            return None;
        }
        let an_sat = (f.nu_m * f.nu_m + f.hc_m * f.hc_m).sqrt() / f.k_m.abs();
        let f_star = an_sat * (f.nu_n * f.nu_n + f.hc_n * f.hc_n).sqrt();
        let lambda_star = f_star * 2.0 * self.pair.omega_n / self.pair.force_n.abs();
        // w = (iν_m + h_m)/(i k_m) = (ν_m − i h_m)/k_m ; c = −(iν_n + h_n) w
        let (wr, wi) = (f.nu_m / f.k_m, -f.hc_m / f.k_m);
        let (cr, ci) = (-(f.hc_n * wr - f.nu_n * wi), -(f.hc_n * wi + f.nu_n * wr));
        let fn_abs = f.f_n.abs();
        let disc = fn_abs * fn_abs - cr * cr;
        let mut am = Vec::new();
        if disc >= 0.0 {
            for s in [1.0, -1.0] {
                let u = (-ci + s * disc.sqrt()) / f.k_n;
                if u > 0.0 {
                    am.push(u.sqrt());
                }
            }
        }
        am.sort_by(|a, b| a.partial_cmp(b).unwrap());
        am.dedup();
        let single_an = fn_abs / (f.nu_n * f.nu_n + f.hc_n * f.hc_n).sqrt();
        Some(Saturation { an_saturated: an_sat, lambda_star, am_two_mode: am, an_single_mode: single_an })
    }
}

/// Closed-form two-mode solution for Ω ≈ ω_n at the current (λ, σ1).
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Saturation {
    /// Saturated amplitude of the excited mode n on the two-mode branch, `sqrt(ν_m² + ¼C_m²)/|k_m|`.
    pub an_saturated: f64,
    /// Load at which the single-mode response reaches it (loses stability) at this σ1.
    pub lambda_star: f64,
    /// Amplitudes a_m of the two-mode solutions at this λ (0, 1 or 2 of them), ascending.
    pub am_two_mode: Vec<f64>,
    /// Amplitude a_n of the single-mode solution at this λ.
    pub an_single_mode: f64,
}
