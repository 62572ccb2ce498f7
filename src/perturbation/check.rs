//! Independent check of a backbone ω_nl = ω + Γ a² on the exact (untruncated) equations:
//! free oscillation started on the asymptotic nonlinear mode `x = aψ + a²/2 X21 + a²/4 X22`,
//! `ẋ = 0`, integrated by generalized-α with ρ∞ = 1 (no numerical dissipation; Chung & Hulbert
//! 1993) at `h = T/steps_per_period`; the frequency comes from the zero crossings of the modal
//! coordinate `q = ψᵀ M0 x` and the amplitude from its first harmonic
//! ([`crate::samples::measure_periodic`]).

use super::full_basis::FullBasisGamma;
use crate::integrator::{GenAlpha, GenAlphaOptions, IntegrationError, StepStats};
use crate::model::{Linear, System};
use crate::samples::{measure_periodic, FreeOscillation};
use nalgebra::DVector;

/// A mode of a system with its full-basis second-order solution: what a backbone check needs.
pub struct BackboneCheck<'a> {
    /// The exact model.
    pub sys: &'a System,
    /// Its linearization (M0 for the modal coordinate, the iteration matrix of the integrator).
    pub lin: &'a Linear,
    /// Mass-normalized mode shape ψ.
    pub psi: &'a DVector<f64>,
    /// Linear frequency ω.
    pub omega: f64,
    /// Second-order solution (X21, X22) and Γ of the mode.
    pub fb: &'a FullBasisGamma,
}

impl BackboneCheck<'_> {
    /// Free oscillation of the exact model on the asymptotic nonlinear mode of amplitude `a`.
    pub fn free_oscillation(&self, a: f64, periods: usize, steps_per_period: usize) -> Result<(FreeOscillation, StepStats), IntegrationError> {
        let (sys, psi) = (self.sys, self.psi);
        let h = 2.0 * std::f64::consts::PI / self.omega / steps_per_period as f64;
        let x0 = psi * a + &self.fb.x21 * (a * a / 2.0) + &self.fb.x22 * (a * a / 4.0);
        let opt = GenAlphaOptions { rho_inf: 1.0, h, tol: 1e-12, atol: 1e-12, max_iter: 60, refresh_after: 4 };
        let mut ig = GenAlpha::new(sys, self.lin, opt, 0.0, 0.0);
        ig.set_state(0.0, x0.as_slice(), &vec![0.0; sys.n])?;
        let mpsi = &self.lin.m * psi;
        let mut q = Vec::with_capacity(periods * steps_per_period + 1);
        q.push(mpsi.dot(&x0));
        for _ in 0..periods * steps_per_period {
            ig.step()?;
            q.push(mpsi.iter().zip(&ig.x).map(|(m, x)| m * x).sum());
        }
        Ok((measure_periodic(&q, h), ig.stats))
    }

    /// Measured Γ = (ω_meas − ω − bias)/a_meas², with the numerical frequency bias of the
    /// scheme taken from a reference run at a = 1e−5.
    pub fn measured_gamma(&self, a: f64, periods: usize, steps_per_period: usize) -> Result<(f64, FreeOscillation, StepStats), IntegrationError> {
        let (r0, _) = self.free_oscillation(1e-5, periods, steps_per_period)?;
        let bias = r0.frequency - self.omega;
        let (r, st) = self.free_oscillation(a, periods, steps_per_period)?;
        Ok(((r.frequency - self.omega - bias) / (r.amplitude * r.amplitude), r, st))
    }
}
