//! Small problems with known answers, reused by unit tests, benches and the page's self-check.
//!
//! - [`OneDof`]: the single-DOF modal equation (23) with all six nonlinear coefficients; its
//!   backbone is eq. (27), and [`OneDof::free_oscillation`] measures it independently by
//!   time integration (classical RK4, Hairer–Nørsett–Wanner I, §II.1).
//! - [`OneDof::duffing`]: the quadratic–cubic Duffing oscillator, whose backbone is Nayfeh's
//!   `ω_nl = ω + (9 c_k3 ω² − 10 c_k2²)/(24 ω³) a²` (Nayfeh & Mook 1979, eq. 4.2.28).
//! - [`Chain2`]: a 2-DOF spring–mass chain with quadratic and cubic springs: closed-form linear
//!   modes, and a genuinely multi-mode second-order solution for the full-basis Γ.
//! - [`TwoToOneSample`]: a 2-DOF Lagrangian system with a 2:1 internal resonance and coupling
//!   coefficients known by hand, integrated by RK4 to check the 2:1 modulation equations and
//!   the saturation solution.
//! - [`ForcedDuffing`]: the forced, damped Duffing oscillator, whose single-harmonic balance
//!   has a closed form (amplitudes and folds, [`ForcedDuffing::single_harmonic_amplitudes`],
//!   [`ForcedDuffing::single_harmonic_folds`]).
//!
//! - One-sided (clipped) springs (SPEC §10), at the end of the file: [`PreloadedContact`]
//!   (1 DOF, free period in closed form, lift-off onset in closed form), [`UnilateralTwoDof`]
//!   (NLvib's example 03) and [`UnilateralTwoDofCondensed`] (the same with DOF 2 condensed),
//!   with [`Driven`] for the event-located time-domain reference (`tests/unilateral_samples.rs`).
//!
//! [`ForcedDuffing`], [`OneDof`] and [`TwoToOneSample`] are also [`HbModel`]s (nonlinear
//! coordinates only, no linear subsystem: n_u = n_y = 0), with exact derivatives, for the
//! harmonic-balance tests (`tests/harmonic_samples.rs`).

use crate::harmonic::model::{HbModel, LinearSub, LocalIn, LocalOut};
use crate::operators::NonlinearOps;
use nalgebra::{DMatrix, DVector};
use std::sync::OnceLock;

/// The empty linear subsystem of the samples' [`HbModel`]s (shared, built once).
fn no_subsystem() -> &'static LinearSub {
    static EMPTY: OnceLock<LinearSub> = OnceLock::new();
    EMPTY.get_or_init(LinearSub::empty)
}

/// Single-DOF equation (23):
/// `q̈ + c q̇ + ω² q + c_i2 q q̈ + c_d2 q̇² + c_k2 q² + c_i3 q² q̈ + c_d3 q q̇² + c_k3 q³ + f cos Ωt = 0`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OneDof {
    pub omega: f64,
    pub c: f64,
    pub ci2: f64,
    pub cd2: f64,
    pub ck2: f64,
    pub ci3: f64,
    pub cd3: f64,
    pub ck3: f64,
    pub f: f64,
    pub big_omega: f64,
}

/// Measured free oscillation.
#[derive(Clone, Copy, Debug)]
pub struct FreeOscillation {
    /// Mean circular frequency from the first and last upward zero crossings of q − mean(q).
    pub frequency: f64,
    /// Amplitude of the first harmonic of q over the measured periods.
    pub amplitude: f64,
    /// Periods measured.
    pub periods: usize,
}

impl OneDof {
    /// Quadratic–cubic Duffing oscillator `q̈ + ω² q + c_k2 q² + c_k3 q³ = 0`.
    pub fn duffing(omega: f64, ck2: f64, ck3: f64) -> Self {
        OneDof { omega, c: 0.0, ci2: 0.0, cd2: 0.0, ck2, ci3: 0.0, cd3: 0.0, ck3, f: 0.0, big_omega: 0.0 }
    }

    /// The coefficients of eq. (24) as a [`crate::perturbation::ModalCoefficients`].
    pub fn coefficients(&self) -> crate::perturbation::ModalCoefficients {
        crate::perturbation::ModalCoefficients { ci2: self.ci2, cd2: self.cd2, ck2: self.ck2, ci3: self.ci3, cd3: self.cd3, ck3: self.ck3 }
    }

    /// Acceleration from eq. (23) solved for q̈.
    pub fn accel(&self, t: f64, q: f64, v: f64) -> f64 {
        let rest = self.c * v + self.omega * self.omega * q + self.cd2 * v * v + self.ck2 * q * q
            + self.cd3 * q * v * v + self.ck3 * q * q * q + self.f * (self.big_omega * t).cos();
        -rest / (1.0 + self.ci2 * q + self.ci3 * q * q)
    }

    /// Integrate from `(q0, v0)` for `periods` linear periods with `steps_per_period` RK4 steps
    /// and measure frequency and first-harmonic amplitude (after discarding nothing: the
    /// undamped free oscillation is periodic from the start).
    pub fn free_oscillation(&self, q0: f64, v0: f64, periods: usize, steps_per_period: usize) -> FreeOscillation {
        let t_lin = 2.0 * std::f64::consts::PI / self.omega;
        let h = t_lin / steps_per_period as f64;
        let nsteps = periods * steps_per_period;
        let (mut q, mut v, mut t) = (q0, v0, 0.0);
        let mut qs = Vec::with_capacity(nsteps + 1);
        qs.push(q);
        for _ in 0..nsteps {
            let (k1q, k1v) = (v, self.accel(t, q, v));
            let (k2q, k2v) = (v + 0.5 * h * k1v, self.accel(t + 0.5 * h, q + 0.5 * h * k1q, v + 0.5 * h * k1v));
            let (k3q, k3v) = (v + 0.5 * h * k2v, self.accel(t + 0.5 * h, q + 0.5 * h * k2q, v + 0.5 * h * k2v));
            let (k4q, k4v) = (v + h * k3v, self.accel(t + h, q + h * k3q, v + h * k3v));
            q += h / 6.0 * (k1q + 2.0 * k2q + 2.0 * k3q + k4q);
            v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
            t += h;
            qs.push(q);
        }
        measure_periodic(&qs, h)
    }
}

/// Frequency (from upward zero crossings of the signal minus its mean, linearly interpolated)
/// and first-harmonic amplitude of a sampled periodic signal.
pub fn measure_periodic(x: &[f64], h: f64) -> FreeOscillation {
    let mean = x.iter().sum::<f64>() / x.len() as f64;
    let mut crossings = Vec::new();
    for i in 1..x.len() {
        let (a, b) = (x[i - 1] - mean, x[i] - mean);
        if a < 0.0 && b >= 0.0 {
            crossings.push((i as f64 - 1.0 + a / (a - b)) * h);
        }
    }
    if crossings.len() < 2 {
        return FreeOscillation { frequency: f64::NAN, amplitude: f64::NAN, periods: 0 };
    }
    // Refine the mean over whole periods and redo the crossings.
    let (i0, i1) = ((crossings[0] / h).ceil() as usize, (crossings[crossings.len() - 1] / h).floor() as usize);
    let mean2 = x[i0..=i1].iter().sum::<f64>() / (i1 - i0 + 1) as f64;
    let mut cr = Vec::new();
    for i in 1..x.len() {
        let (a, b) = (x[i - 1] - mean2, x[i] - mean2);
        if a < 0.0 && b >= 0.0 {
            cr.push((i as f64 - 1.0 + a / (a - b)) * h);
        }
    }
    let periods = cr.len() - 1;
    let period = (cr[periods] - cr[0]) / periods as f64;
    let w = 2.0 * std::f64::consts::PI / period;
    // First-harmonic amplitude by trapezoidal Fourier integral over the measured periods.
    let (t0, t1) = (cr[0], cr[periods]);
    let (mut sc, mut ss, mut tot) = (0.0, 0.0, 0.0);
    for i in 0..x.len() {
        let t = i as f64 * h;
        if t < t0 || t > t1 {
            continue;
        }
        sc += x[i] * (w * t).cos();
        ss += x[i] * (w * t).sin();
        tot += 1.0;
    }
    let amplitude = 2.0 * (sc * sc + ss * ss).sqrt() / tot;
    FreeOscillation { frequency: w, amplitude, periods }
}

/// 2-DOF chain: ground —k1— m1 —k2— m2, spring forces `k δ + a δ² + b δ³` of the elongation δ.
#[derive(Clone, Copy, Debug)]
pub struct Chain2 {
    pub m1: f64,
    pub m2: f64,
    pub k1: f64,
    pub k2: f64,
    /// Quadratic and cubic coefficients of spring 1.
    pub a1: f64,
    pub b1: f64,
    /// Quadratic and cubic coefficients of spring 2.
    pub a2: f64,
    pub b2: f64,
}

impl Chain2 {
    /// A default chain with well-separated, non-resonant modes (ω2/ω1 ≈ 2.6).
    pub fn sample() -> Self {
        Chain2 { m1: 1.0, m2: 0.5, k1: 1.0, k2: 2.0, a1: -0.3, b1: 0.5, a2: 0.4, b2: -0.8 }
    }
    /// Mass matrix.
    pub fn mass(&self) -> DMatrix<f64> {
        DMatrix::from_row_slice(2, 2, &[self.m1, 0.0, 0.0, self.m2])
    }
    /// Linear stiffness matrix.
    pub fn stiffness(&self) -> DMatrix<f64> {
        DMatrix::from_row_slice(2, 2, &[self.k1 + self.k2, -self.k2, -self.k2, self.k2])
    }
    /// Closed-form ω1 < ω2: roots of `m1 m2 ω⁴ − (m1 k2 + m2 (k1 + k2)) ω² + k1 k2 = 0`.
    pub fn omega_closed_form(&self) -> [f64; 2] {
        let a = self.m1 * self.m2;
        let b = -(self.m1 * self.k2 + self.m2 * (self.k1 + self.k2));
        let c = self.k1 * self.k2;
        let d = (b * b - 4.0 * a * c).sqrt();
        [((-b - d) / (2.0 * a)).sqrt(), ((-b + d) / (2.0 * a)).sqrt()]
    }
    /// Full nonlinear restoring force.
    pub fn force(&self, x: &[f64; 2]) -> [f64; 2] {
        let d1 = x[0];
        let d2 = x[1] - x[0];
        let f1 = self.k1 * d1 + self.a1 * d1 * d1 + self.b1 * d1 * d1 * d1;
        let f2 = self.k2 * d2 + self.a2 * d2 * d2 + self.b2 * d2 * d2 * d2;
        [f1 - f2, f2]
    }
    /// Integrate the free oscillation (RK4) and measure the frequency of coordinate `dof`.
    pub fn free_oscillation(&self, x0: [f64; 2], v0: [f64; 2], dt: f64, steps: usize, dof: usize) -> FreeOscillation {
        let acc = |x: &[f64; 2]| {
            let f = self.force(x);
            [-f[0] / self.m1, -f[1] / self.m2]
        };
        let (mut x, mut v) = (x0, v0);
        let mut rec = Vec::with_capacity(steps + 1);
        rec.push(x[dof]);
        for _ in 0..steps {
            let add = |a: &[f64; 2], b: &[f64; 2], s: f64| [a[0] + s * b[0], a[1] + s * b[1]];
            let k1x = v;
            let k1v = acc(&x);
            let k2x = add(&v, &k1v, 0.5 * dt);
            let k2v = acc(&add(&x, &k1x, 0.5 * dt));
            let k3x = add(&v, &k2v, 0.5 * dt);
            let k3v = acc(&add(&x, &k2x, 0.5 * dt));
            let k4x = add(&v, &k3v, dt);
            let k4v = acc(&add(&x, &k3x, dt));
            for i in 0..2 {
                x[i] += dt / 6.0 * (k1x[i] + 2.0 * k2x[i] + 2.0 * k3x[i] + k4x[i]);
                v[i] += dt / 6.0 * (k1v[i] + 2.0 * k2v[i] + 2.0 * k3v[i] + k4v[i]);
            }
            rec.push(x[dof]);
        }
        measure_periodic(&rec, dt)
    }
}

impl NonlinearOps for Chain2 {
    fn dim(&self) -> usize {
        2
    }
    fn g2(&self, u: &DVector<f64>) -> DVector<f64> {
        let (d1, d2) = (u[0], u[1] - u[0]);
        let (f1, f2) = (self.a1 * d1 * d1, self.a2 * d2 * d2);
        DVector::from_vec(vec![f1 - f2, f2])
    }
    fn g3(&self, u: &DVector<f64>) -> DVector<f64> {
        let (d1, d2) = (u[0], u[1] - u[0]);
        let (f1, f2) = (self.b1 * d1 * d1 * d1, self.b2 * d2 * d2 * d2);
        DVector::from_vec(vec![f1 - f2, f2])
    }
    fn i2(&self, _u: &DVector<f64>, _w: &DVector<f64>) -> DVector<f64> {
        DVector::zeros(2)
    }
    fn i3(&self, _u: &DVector<f64>, _w: &DVector<f64>) -> DVector<f64> {
        DVector::zeros(2)
    }
    fn d2(&self, _v: &DVector<f64>) -> DVector<f64> {
        DVector::zeros(2)
    }
    fn d3(&self, _u: &DVector<f64>, _v: &DVector<f64>) -> DVector<f64> {
        DVector::zeros(2)
    }
}

/// A 1-DOF system seen through [`NonlinearOps`] (mass 1): the operators of eq. (23).
impl NonlinearOps for OneDof {
    fn dim(&self) -> usize {
        1
    }
    fn g2(&self, u: &DVector<f64>) -> DVector<f64> {
        DVector::from_element(1, self.ck2 * u[0] * u[0])
    }
    fn g3(&self, u: &DVector<f64>) -> DVector<f64> {
        DVector::from_element(1, self.ck3 * u[0].powi(3))
    }
    fn i2(&self, u: &DVector<f64>, w: &DVector<f64>) -> DVector<f64> {
        DVector::from_element(1, self.ci2 * u[0] * w[0])
    }
    fn i3(&self, u: &DVector<f64>, w: &DVector<f64>) -> DVector<f64> {
        DVector::from_element(1, self.ci3 * u[0] * u[0] * w[0])
    }
    fn d2(&self, v: &DVector<f64>) -> DVector<f64> {
        DVector::from_element(1, self.cd2 * v[0] * v[0])
    }
    fn d3(&self, u: &DVector<f64>, v: &DVector<f64>) -> DVector<f64> {
        DVector::from_element(1, self.cd3 * u[0] * v[0] * v[0])
    }
}

/// 2-DOF Lagrangian system with a 2:1 internal resonance (Nayfeh & Mook 1979, §6.5 type), in
/// modal coordinates (M = I, K = diag(ω1², ω2²)):
/// `L = ½(1 + 2β q2) q̇1² + ½ q̇2² − ½ω1² q1² − ½ω2² q2² − c q1² q2`, with modal damping and a
/// load `λ cos Ωt` on q2. Equations of motion (sign convention of eq. 7, `… + λ f0 cos Ωt = 0`):
/// - `(1 + 2β q2) q̈1 + 2β q̇1 q̇2 + c1 q̇1 + ω1² q1 + 2c q1 q2 = 0`,
/// - `q̈2 − β q̇1² + c2 q̇2 + ω2² q2 + c q1² + λ cos Ωt = 0`,
///
/// so `i2(u,w) = (2β u2 w1, 0)`, `d2(v,v) = (2β v1 v2, −β v1²)`, `g2(u,u) = (2c u1 u2, c u1²)`,
/// no cubic terms. By hand: `Λ_m = 2c + 2βω1²`, `Λ_n = c + βω1²` (at ω2 = 2ω1).
#[derive(Clone, Copy, Debug)]
pub struct TwoToOneSample {
    /// ω1.
    pub w1: f64,
    /// ω2 (≈ 2ω1).
    pub w2: f64,
    /// Kinetic coupling β.
    pub beta: f64,
    /// Potential coupling c.
    pub c: f64,
    /// Damping ratios of the two modes.
    pub zeta: [f64; 2],
}

impl TwoToOneSample {
    /// A sample with ω1 = 1, ω2 = 2 + σ2.
    pub fn sample(sigma2: f64) -> Self {
        TwoToOneSample { w1: 1.0, w2: 2.0 + sigma2, beta: 0.3, c: 0.5, zeta: [0.002, 0.002] }
    }
    /// Damping coefficients c1 = 2ζ1ω1, c2 = 2ζ2ω2.
    pub fn damping(&self) -> [f64; 2] {
        [2.0 * self.zeta[0] * self.w1, 2.0 * self.zeta[1] * self.w2]
    }
    /// Accelerations of the exact equations.
    pub fn accel(&self, t: f64, q: &[f64; 2], v: &[f64; 2], lambda: f64, big_omega: f64) -> [f64; 2] {
        let [c1, c2] = self.damping();
        let a2 = self.beta * v[0] * v[0] - c2 * v[1] - self.w2 * self.w2 * q[1] - self.c * q[0] * q[0] - lambda * (big_omega * t).cos();
        let a1 = -(2.0 * self.beta * v[0] * v[1] + c1 * v[0] + self.w1 * self.w1 * q[0] + 2.0 * self.c * q[0] * q[1]) / (1.0 + 2.0 * self.beta * q[1]);
        [a1, a2]
    }
    /// RK4 integration from (q0, v0) over `periods` periods of Ω with `spp` steps per period;
    /// returns the harmonic amplitudes |q1| at Ω/2 and |q2| at Ω over the last `last` periods.
    pub fn forced_response(&self, lambda: f64, big_omega: f64, q0: [f64; 2], v0: [f64; 2], periods: usize, spp: usize, last: usize) -> (f64, f64) {
        let h = 2.0 * std::f64::consts::PI / big_omega / spp as f64;
        let (mut q, mut v, mut t) = (q0, v0, 0.0);
        let (mut s1, mut c1s, mut s2, mut c2s, mut cnt) = (0.0, 0.0, 0.0, 0.0, 0.0);
        let f = |t: f64, q: &[f64; 2], v: &[f64; 2]| self.accel(t, q, v, lambda, big_omega);
        for k in 0..periods * spp {
            let add = |a: &[f64; 2], b: &[f64; 2], s: f64| [a[0] + s * b[0], a[1] + s * b[1]];
            let k1q = v;
            let k1v = f(t, &q, &v);
            let k2q = add(&v, &k1v, 0.5 * h);
            let k2v = f(t + 0.5 * h, &add(&q, &k1q, 0.5 * h), &k2q);
            let k3q = add(&v, &k2v, 0.5 * h);
            let k3v = f(t + 0.5 * h, &add(&q, &k2q, 0.5 * h), &k3q);
            let k4q = add(&v, &k3v, h);
            let k4v = f(t + h, &add(&q, &k3q, h), &k4q);
            for i in 0..2 {
                q[i] += h / 6.0 * (k1q[i] + 2.0 * k2q[i] + 2.0 * k3q[i] + k4q[i]);
                v[i] += h / 6.0 * (k1v[i] + 2.0 * k2v[i] + 2.0 * k3v[i] + k4v[i]);
            }
            t += h;
            // Last periods (an even number of Ω-periods covers whole periods of Ω/2).
            if k >= (periods - last) * spp {
                let (sh, ch) = (0.5 * big_omega * t).sin_cos();
                let (sf, cf) = (big_omega * t).sin_cos();
                s1 += q[0] * sh;
                c1s += q[0] * ch;
                s2 += q[1] * sf;
                c2s += q[1] * cf;
                cnt += 1.0;
            }
        }
        (2.0 * (s1 * s1 + c1s * c1s).sqrt() / cnt, 2.0 * (s2 * s2 + c2s * c2s).sqrt() / cnt)
    }
    /// Mode shapes (identity: the coordinates are modal) and frequencies.
    pub fn modes(&self) -> (Vec<f64>, DMatrix<f64>) {
        (vec![self.w1, self.w2], DMatrix::identity(2, 2))
    }
    /// The data of the pair (1, 2) for the 2:1 modulation equations
    /// ([`crate::perturbation::two_to_one`]): the hand-derived coefficients (through the
    /// operators), modal damping c1, c2, the load vector f0 = (0, 1) of `… + λ f0 cos Ωt = 0`,
    /// σ2 = ω2 − 2ω1.
    pub fn pair(&self) -> crate::perturbation::two_to_one::PairData {
        let (w, shapes) = self.modes();
        let coeffs = crate::perturbation::two_to_one::interaction_coefficients(self, &w, &shapes, 0, 1);
        let [c1, c2] = self.damping();
        crate::perturbation::two_to_one::PairData {
            omega_m: self.w1,
            omega_n: self.w2,
            sigma2: self.w2 - 2.0 * self.w1,
            coeffs,
            damping_m: c1,
            damping_n: c2,
            force_m: 0.0,
            force_n: 1.0,
        }
    }
}

impl NonlinearOps for TwoToOneSample {
    fn dim(&self) -> usize {
        2
    }
    fn g2(&self, u: &DVector<f64>) -> DVector<f64> {
        DVector::from_vec(vec![2.0 * self.c * u[0] * u[1], self.c * u[0] * u[0]])
    }
    fn g3(&self, _u: &DVector<f64>) -> DVector<f64> {
        DVector::zeros(2)
    }
    fn i2(&self, u: &DVector<f64>, w: &DVector<f64>) -> DVector<f64> {
        DVector::from_vec(vec![2.0 * self.beta * u[1] * w[0], 0.0])
    }
    fn i3(&self, _u: &DVector<f64>, _w: &DVector<f64>) -> DVector<f64> {
        DVector::zeros(2)
    }
    fn d2(&self, v: &DVector<f64>) -> DVector<f64> {
        DVector::from_vec(vec![2.0 * self.beta * v[0] * v[1], -self.beta * v[0] * v[0]])
    }
    fn d3(&self, _u: &DVector<f64>, _v: &DVector<f64>) -> DVector<f64> {
        DVector::zeros(2)
    }
}

/// One-DOF equation (23) as an [`HbModel`]: the residual is the left-hand side of eq. (23) with
/// the load `λ f cos Ωt` (f per unit λ; Ω and λ come from the harmonic balance, the field
/// `big_omega` is not used), `r = (1 + c_i2 q + c_i3 q²) q̈ + c q̇ + ω² q + c_d2 q̇² + c_k2 q² +
/// c_d3 q q̇² + c_k3 q³ + λ f cos Ωt`. Its backbone at small amplitude is eq. (27),
/// `ω_nl = ω + Γ a²` ([`crate::perturbation::one_mode::gamma_eq27`]).
impl HbModel for OneDof {
    fn nq(&self) -> usize {
        1
    }

    fn linear(&self) -> &LinearSub {
        no_subsystem()
    }

    fn interface_forces(&self, _s: &LocalIn, _n: &mut [f64], _dn_dl: &mut [f64]) {}

    fn local(&self, s: &LocalIn, out: &mut LocalOut, jac: bool) {
        let (q, v, a) = (s.q[0], s.qd[0], s.qdd[0]);
        let mass = 1.0 + self.ci2 * q + self.ci3 * q * q;
        out.r[0] = mass * a + self.c * v + self.omega * self.omega * q + self.cd2 * v * v + self.ck2 * q * q + self.cd3 * q * v * v + self.ck3 * q * q * q
            + s.lambda * self.f * s.cos;
        if jac {
            out.dr_dq[0][0] = (self.ci2 + 2.0 * self.ci3 * q) * a + self.omega * self.omega + 2.0 * self.ck2 * q + self.cd3 * v * v + 3.0 * self.ck3 * q * q;
            out.dr_dq[1][0] = self.c + 2.0 * self.cd2 * v + 2.0 * self.cd3 * q * v;
            out.dr_dq[2][0] = mass;
            out.dr_dl[0] = self.f * s.cos;
        }
    }
}

/// Forced, damped Duffing oscillator `q̈ + c q̇ + ω² q + k3 q³ = λ cos Ωt` (as an [`HbModel`]:
/// `r = q̈ + c q̇ + ω² q + k3 q³ − λ cos Ωt`, `∂r/∂λ = −cos Ωt`).
///
/// Closed form of the single-harmonic balance `q = a₁ cos Ωt + b₁ sin Ωt` (the first harmonic
/// of `q³` is `¾ a² q` with `a² = a₁² + b₁²`; Nayfeh & Mook 1979, §4.1.1, whose multiple-scales
/// frequency-response equation for the primary resonance is its expansion to first order in
/// Ω − ω): `[(ω² − Ω²) a + ¾ k3 a³]² + (c Ω a)² = λ²`, a cubic in a²
/// ([`Self::single_harmonic_amplitudes`]), with `a₁ = λκ/(κ² + c²Ω²)`, `b₁ = λcΩ/(κ² + c²Ω²)`,
/// `κ = ω² − Ω² + ¾ k3 a²` ([`Self::single_harmonic_coefficients`]). Where it has three roots
/// (k3 > 0: to the right of the backbone `Ω² = ω² + ¾ k3 a²`) the middle one is unstable; the
/// folds `dΩ/da = 0` bound that range ([`Self::single_harmonic_folds`]; N&M §4.1.1, the jump
/// phenomenon).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ForcedDuffing {
    /// ω.
    pub omega: f64,
    /// Damping coefficient c.
    pub c: f64,
    /// Cubic stiffness k3.
    pub k3: f64,
}

/// Real roots in (0, ∞) of `p(x) = c₀ + c₁ x + c₂ x² + c₃ x³` (ascending): bisection to round-off
/// on the intervals between the critical points of p (close roots are separated), up to the
/// Cauchy bound of the roots.
fn positive_cubic_roots(c: [f64; 4]) -> Vec<f64> {
    let Some(deg) = (1..4).rev().find(|&i| c[i] != 0.0) else {
        return Vec::new();
    };
    let p = |x: f64| ((c[3] * x + c[2]) * x + c[1]) * x + c[0];
    let bound = 1.0 + (0..deg).map(|i| (c[i] / c[deg]).abs()).fold(0.0, f64::max);
    // p′ = 3c₃ x² + 2c₂ x + c₁
    let (qa, qb, qc) = (3.0 * c[3], 2.0 * c[2], c[1]);
    let mut knots = vec![0.0, bound];
    if qa != 0.0 {
        let disc = qb * qb - 4.0 * qa * qc;
        if disc > 0.0 {
            knots.push((-qb + disc.sqrt()) / (2.0 * qa));
            knots.push((-qb - disc.sqrt()) / (2.0 * qa));
        }
    } else if qb != 0.0 {
        knots.push(-qc / qb);
    }
    knots.retain(|x| (0.0..=bound).contains(x));
    knots.sort_by(f64::total_cmp);
    let mut roots: Vec<f64> = Vec::new();
    for w in knots.windows(2) {
        let (mut lo, mut hi) = (w[0], w[1]);
        let (plo, phi) = (p(lo), p(hi));
        if plo == 0.0 {
            if lo > 0.0 {
                roots.push(lo);
            }
            continue;
        }
        if plo.signum() == phi.signum() {
            continue;
        }
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                break;
            }
            if p(mid).signum() == plo.signum() {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        roots.push(0.5 * (lo + hi));
    }
    roots.dedup();
    roots
}

impl ForcedDuffing {
    /// Acceleration of the equation at (t, q, q̇).
    pub fn accel(&self, t: f64, q: f64, v: f64, lambda: f64, big_omega: f64) -> f64 {
        lambda * (big_omega * t).cos() - self.c * v - self.omega * self.omega * q - self.k3 * q * q * q
    }

    /// `steps` classical RK4 steps of size h from the state x = (q, q̇) at time t0.
    pub fn rk4(&self, lambda: f64, big_omega: f64, x: [f64; 2], t0: f64, h: f64, steps: usize) -> [f64; 2] {
        let f = |t: f64, q: f64, v: f64| (v, self.accel(t, q, v, lambda, big_omega));
        let [mut q, mut v] = x;
        for n in 0..steps {
            let t = t0 + n as f64 * h;
            let (k1q, k1v) = f(t, q, v);
            let (k2q, k2v) = f(t + 0.5 * h, q + 0.5 * h * k1q, v + 0.5 * h * k1v);
            let (k3q, k3v) = f(t + 0.5 * h, q + 0.5 * h * k2q, v + 0.5 * h * k2v);
            let (k4q, k4v) = f(t + h, q + h * k3q, v + h * k3v);
            q += h / 6.0 * (k1q + 2.0 * k2q + 2.0 * k3q + k4q);
            v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        }
        [q, v]
    }

    /// The closed form (struct doc) as a cubic in A = a²:
    /// `(9/16) k3² A³ + (3/2) k3 d A² + (d² + c²Ω²) A − λ² = 0`, d = ω² − Ω² (coefficients
    /// ascending).
    fn single_harmonic_cubic(&self, lambda: f64, big_omega: f64) -> [f64; 4] {
        let d = self.omega * self.omega - big_omega * big_omega;
        let k = self.k3;
        [-lambda * lambda, d * d + (self.c * big_omega).powi(2), 1.5 * k * d, 9.0 / 16.0 * k * k]
    }

    /// The amplitudes a > 0 of the single-harmonic balance at (λ, Ω) (struct doc), ascending:
    /// one or three.
    pub fn single_harmonic_amplitudes(&self, lambda: f64, big_omega: f64) -> Vec<f64> {
        positive_cubic_roots(self.single_harmonic_cubic(lambda, big_omega)).into_iter().map(f64::sqrt).collect()
    }

    /// The coefficients (a₁, b₁) of the single-harmonic solution of amplitude a (struct doc).
    pub fn single_harmonic_coefficients(&self, lambda: f64, big_omega: f64, a: f64) -> (f64, f64) {
        let kappa = self.omega * self.omega - big_omega * big_omega + 0.75 * self.k3 * a * a;
        let cw = self.c * big_omega;
        let den = kappa * kappa + cw * cw;
        (lambda * kappa / den, lambda * cw / den)
    }

    /// The folds (Ω, a) of the single-harmonic frequency response at λ in the Ω range: where
    /// the number of amplitudes changes between the `grid` + 1 equally spaced Ω (a fold pair
    /// closer than the spacing is missed), bisected to round-off; a is the double root there.
    pub fn single_harmonic_folds(&self, lambda: f64, range: [f64; 2], grid: usize) -> Vec<(f64, f64)> {
        let count = |w: f64| self.single_harmonic_amplitudes(lambda, w).len();
        let at = |i: usize| range[0] + (range[1] - range[0]) * i as f64 / grid as f64;
        let mut folds = Vec::new();
        for i in 0..grid {
            let (mut lo, mut hi) = (at(i), at(i + 1));
            let (nlo, nhi) = (count(lo), count(hi));
            if nlo == nhi {
                continue;
            }
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if mid <= lo || mid >= hi {
                    break;
                }
                if count(mid) == nlo {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            // on the three-root side the two closest roots are the merging pair: their mean
            // is the double root to O(δΩ)
            let w3 = if nlo > nhi { lo } else { hi };
            let r = positive_cubic_roots(self.single_harmonic_cubic(lambda, w3));
            let pair = (0..r.len() - 1).min_by(|&i, &j| (r[i + 1] - r[i]).total_cmp(&(r[j + 1] - r[j]))).unwrap_or(0);
            let a2 = if r.len() >= 2 { 0.5 * (r[pair] + r[pair + 1]) } else { r[0] };
            folds.push((0.5 * (lo + hi), a2.sqrt()));
        }
        folds
    }
}

impl HbModel for ForcedDuffing {
    fn nq(&self) -> usize {
        1
    }

    fn linear(&self) -> &LinearSub {
        no_subsystem()
    }

    fn interface_forces(&self, _s: &LocalIn, _n: &mut [f64], _dn_dl: &mut [f64]) {}

    fn local(&self, s: &LocalIn, out: &mut LocalOut, jac: bool) {
        let (q, v, a) = (s.q[0], s.qd[0], s.qdd[0]);
        out.r[0] = a + self.c * v + self.omega * self.omega * q + self.k3 * q * q * q - s.lambda * s.cos;
        if jac {
            out.dr_dq[0][0] = self.omega * self.omega + 3.0 * self.k3 * q * q;
            out.dr_dq[1][0] = self.c;
            out.dr_dq[2][0] = 1.0;
            out.dr_dl[0] = -s.cos;
        }
    }
}

/// The exact equations of [`TwoToOneSample`] (its doc) as an [`HbModel`], q = (q1, q2):
/// `r1 = (1 + 2β q2) q̈1 + 2β q̇1 q̇2 + c1 q̇1 + ω1² q1 + 2c q1 q2`,
/// `r2 = q̈2 − β q̇1² + c2 q̇2 + ω2² q2 + c q1² + λ cos Ωt`, with every derivative exact.
/// With ν = 2 (base Ω/2, load at harmonic 2) it holds the two-mode (subharmonic) responses;
/// its single-mode response q1 = 0 is the linear response of q2. The 2:1 modulation
/// equations of this sample are [`TwoToOneSample::pair`].
impl HbModel for TwoToOneSample {
    fn nq(&self) -> usize {
        2
    }

    fn linear(&self) -> &LinearSub {
        no_subsystem()
    }

    fn interface_forces(&self, _s: &LocalIn, _n: &mut [f64], _dn_dl: &mut [f64]) {}

    fn local(&self, s: &LocalIn, out: &mut LocalOut, jac: bool) {
        let [c1, c2] = self.damping();
        let (b, c) = (self.beta, self.c);
        let (q, v, a) = (s.q, s.qd, s.qdd);
        let (w1s, w2s) = (self.w1 * self.w1, self.w2 * self.w2);
        out.r[0] = (1.0 + 2.0 * b * q[1]) * a[0] + 2.0 * b * v[0] * v[1] + c1 * v[0] + w1s * q[0] + 2.0 * c * q[0] * q[1];
        out.r[1] = a[1] - b * v[0] * v[0] + c2 * v[1] + w2s * q[1] + c * q[0] * q[0] + s.lambda * s.cos;
        if jac {
            // row-major 2 × 2: [∂r1/∂x1, ∂r1/∂x2, ∂r2/∂x1, ∂r2/∂x2]
            out.dr_dq[0].copy_from_slice(&[w1s + 2.0 * c * q[1], 2.0 * b * a[0] + 2.0 * c * q[0], 2.0 * c * q[0], w2s]);
            out.dr_dq[1].copy_from_slice(&[2.0 * b * v[1] + c1, 2.0 * b * v[0], -2.0 * b * v[0], c2]);
            out.dr_dq[2].copy_from_slice(&[1.0 + 2.0 * b * q[1], 0.0, 0.0, 1.0]);
            out.dr_dl[0] = 0.0;
            out.dr_dl[1] = s.cos;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Central differences of `local` in every input against its exact derivatives.
    fn check_local_derivatives<M: HbModel>(m: &M, q: &[f64], qd: &[f64], qdd: &[f64], phase: f64, lambda: f64) {
        let nq = m.nq();
        let (cos, sin) = (phase.cos(), phase.sin());
        let eval = |x: [&[f64]; 3], l: f64| {
            let mut out = LocalOut::new(nq, 0);
            m.local(&LocalIn { q: x[0], qd: x[1], qdd: x[2], u: &[], ud: &[], udd: &[], cos, sin, lambda: l }, &mut out, false);
            out.r
        };
        let mut out = LocalOut::new(nq, 0);
        m.local(&LocalIn { q, qd, qdd, u: &[], ud: &[], udd: &[], cos, sin, lambda }, &mut out, true);
        assert_eq!(out.r, eval([q, qd, qdd], lambda), "r with and without the Jacobian");
        let e = 1e-6;
        // |r| ~ 1 at these states: the central difference is good to ~1e−9
        for d in 0..3 {
            for j in 0..nq {
                let mut xp = [q.to_vec(), qd.to_vec(), qdd.to_vec()];
                let mut xm = xp.clone();
                xp[d][j] += e;
                xm[d][j] -= e;
                let rp = eval([&xp[0], &xp[1], &xp[2]], lambda);
                let rm = eval([&xm[0], &xm[1], &xm[2]], lambda);
                for i in 0..nq {
                    let fd = (rp[i] - rm[i]) / (2.0 * e);
                    assert!((fd - out.dr_dq[d][i * nq + j]).abs() < 1e-8, "d{d} r{i}/x{j}: {} vs {fd}", out.dr_dq[d][i * nq + j]);
                }
            }
        }
        let (rp, rm) = (eval([q, qd, qdd], lambda + e), eval([q, qd, qdd], lambda - e));
        for i in 0..nq {
            assert!(((rp[i] - rm[i]) / (2.0 * e) - out.dr_dl[i]).abs() < 1e-8, "dr{i}/dλ");
        }
    }

    #[test]
    fn samples_local_derivatives_equal_central_differences() {
        let one = OneDof { omega: 0.6, c: 0.03, ci2: -0.2, cd2: -0.1, ck2: 0.25, ci3: 0.15, cd3: 0.3, ck3: -0.5, f: 0.7, big_omega: 0.0 };
        check_local_derivatives(&one, &[0.4], &[-0.3], &[0.8], 0.9, 0.2);
        let duf = ForcedDuffing { omega: 1.0, c: 0.05, k3: 0.8 };
        check_local_derivatives(&duf, &[0.7], &[-0.4], &[0.5], 2.1, 0.3);
        let two = TwoToOneSample::sample(0.01);
        check_local_derivatives(&two, &[0.3, -0.2], &[0.5, 0.4], &[-0.6, 0.7], -0.4, 0.1);
    }

    #[test]
    fn samples_local_residuals_are_the_equations_of_the_integrators() {
        // r(q, q̇, q̈(q, q̇)) = 0 with the accelerations the RK4 integrators use
        let duf = ForcedDuffing { omega: 1.1, c: 0.05, k3: 0.8 };
        let (t, w, l) = (0.7, 1.3, 0.2);
        let a = duf.accel(t, 0.4, -0.2, l, w);
        let mut out = LocalOut::new(1, 0);
        duf.local(&LocalIn { q: &[0.4], qd: &[-0.2], qdd: &[a], u: &[], ud: &[], udd: &[], cos: (w * t).cos(), sin: (w * t).sin(), lambda: l }, &mut out, false);
        assert!(out.r[0].abs() < 1e-15);
        let one = OneDof { omega: 0.6, c: 0.03, ci2: -0.2, cd2: -0.1, ck2: 0.25, ci3: 0.15, cd3: 0.3, ck3: -0.5, f: 0.7, big_omega: w };
        let a = one.accel(t, 0.4, -0.2);
        one.local(&LocalIn { q: &[0.4], qd: &[-0.2], qdd: &[a], u: &[], ud: &[], udd: &[], cos: (w * t).cos(), sin: (w * t).sin(), lambda: 1.0 }, &mut out, false);
        assert!(out.r[0].abs() < 1e-15);
        let two = TwoToOneSample::sample(0.01);
        let (q, v) = ([0.3, -0.2], [0.5, 0.4]);
        let a = two.accel(t, &q, &v, l, w);
        let mut out = LocalOut::new(2, 0);
        two.local(&LocalIn { q: &q, qd: &v, qdd: &a, u: &[], ud: &[], udd: &[], cos: (w * t).cos(), sin: (w * t).sin(), lambda: l }, &mut out, false);
        assert!(out.r[0].abs() < 1e-15 && out.r[1].abs() < 1e-15, "{:?}", out.r);
    }

    #[test]
    fn samples_cubic_roots_and_the_duffing_closed_form() {
        // (x − 1)(x − 2)(x − 3), a double root (x − 1)²(x − 4), and one positive root
        let r = positive_cubic_roots([-6.0, 11.0, -6.0, 1.0]);
        assert_eq!(r.len(), 3);
        for (x, y) in r.iter().zip([1.0, 2.0, 3.0]) {
            assert!((x - y).abs() < 1e-14);
        }
        let r = positive_cubic_roots([-4.0, 9.0, -6.0, 1.0]);
        assert!((r.last().unwrap() - 4.0).abs() < 1e-14 && (r[0] - 1.0).abs() < 1e-7, "{r:?}");
        assert_eq!(positive_cubic_roots([-1.0, 0.0, 0.0, 1.0]).len(), 1);
        let d = ForcedDuffing { omega: 1.0, c: 0.05, k3: 1.0 };
        let l = 0.1;
        let residual = |w: f64, a: f64| ((d.omega * d.omega - w * w) * a + 0.75 * d.k3 * a.powi(3)).powi(2) + (d.c * w * a).powi(2) - l * l;
        let mut three = 0;
        for i in 0..=60 {
            let w = 0.5 + 1.5 * i as f64 / 60.0;
            let am = d.single_harmonic_amplitudes(l, w);
            assert!(am.len() == 1 || am.len() == 3, "Ω {w}: {am:?}");
            three += usize::from(am.len() == 3);
            for &a in &am {
                // relative to the size of the terms, λ²
                assert!(residual(w, a).abs() < 1e-12 * l * l, "Ω {w} a {a}: {}", residual(w, a));
                let (a1, b1) = d.single_harmonic_coefficients(l, w, a);
                assert!(((a1 * a1 + b1 * b1).sqrt() - a).abs() < 1e-12 * a);
            }
        }
        assert!(three > 3, "{three} frequencies with three amplitudes");
        let folds = d.single_harmonic_folds(l, [0.5, 2.0], 300);
        assert_eq!(folds.len(), 2, "{folds:?}");
        for &(w, a) in &folds {
            // a double root: ∂G/∂A = 0 there (G the cubic in A = a², scale λ²/A)
            let c = d.single_harmonic_cubic(l, w);
            let aa = a * a;
            let dg = 3.0 * c[3] * aa * aa + 2.0 * c[2] * aa + c[1];
            assert!(dg.abs() < 1e-6 * l * l / aa, "Ω {w}: G′ {dg}");
            assert!(residual(w, a).abs() < 1e-10 * l * l);
        }
    }

    #[test]
    fn samples_two_to_one_pair_data() {
        let s = TwoToOneSample::sample(0.004);
        let p = s.pair();
        assert!((p.coeffs.lambda_m - (2.0 * s.c + 2.0 * s.beta * s.w1 * s.w1)).abs() < 1e-14);
        assert!((p.coeffs.lambda_n - (s.c + s.beta * s.w1 * s.w1)).abs() < 1e-14);
        assert!((p.sigma2 - 0.004).abs() < 1e-15 && p.force_n == 1.0 && p.force_m == 0.0);
        assert_eq!([p.damping_m, p.damping_n], s.damping());
    }
}

// ---------------------------------------------------------------------------------------------
// One-sided (clipped) springs: harmonic balance of nonsmooth contact (SPEC §10).
// ---------------------------------------------------------------------------------------------

use crate::harmonic::piecewise_rk::Piecewise;
use crate::harmonic::unilateral::clipped;

/// A preloaded one-sided spring oscillator (a mass pressed onto a compliant lining):
/// `ẍ + c ẋ + k₁ x + max(0, N₀ + k_c x) − N₀ = λ cos Ωt` (as an [`HbModel`]:
/// `r = ẍ + c ẋ + k₁ x + N(x) − N₀ − λ cos Ωt`). x = 0 is the static equilibrium in contact
/// (N = N₀); the contact opens at `x_s = −N₀/k_c`.
///
/// **Free period in closed form** (c = λ = 0): two linear oscillators joined at x_s. In contact
/// (x > x_s) the motion is `x = A cos ω_c t` about 0, `ω_c = √(k₁ + k_c)`, A the largest
/// displacement (on the contact side); off contact (x < x_s) it is `x = x_e + B cos ω_f t`
/// about `x_e = N₀/k₁`, `ω_f = √k₁`, joined at x_s with the speed `v_s² = ω_c²(A² − x_s²)`,
/// so `B² = (x_s − x_e)² + v_s²/ω_f²`. The time spent on each side of x_s gives
/// `T(A) = 2 arccos(x_s/A)/ω_c + 2 arccos((x_e − x_s)/B)/ω_f` for A > |x_s| (lift-off), and
/// `T = 2π/ω_c` for A ≤ |x_s|; for k₁ = 0 the flight is the parabola `ẍ = N₀`, of duration
/// `2|v_s|/N₀` ([`Self::free_period`]; the classical piecewise-linear oscillator,
/// e.g. Shaw & Holmes, J. Sound Vib. 90 (1983) 129, for the bilinear spring).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PreloadedContact {
    /// Stiffness k₁ of the structure (≥ 0).
    pub k1: f64,
    /// Contact stiffness k_c (> 0).
    pub kc: f64,
    /// Preload N₀ (> 0).
    pub n0: f64,
    /// Damping c.
    pub c: f64,
}

impl PreloadedContact {
    /// The clipped contact force N(x) and its slope.
    pub fn force(&self, x: f64) -> (f64, f64) {
        clipped(self.n0, self.kc, x)
    }

    /// The lift-off level x_s = −N₀/k_c.
    pub fn lift_off_level(&self) -> f64 {
        -self.n0 / self.kc
    }

    /// The free period T(A) of the undamped oscillation of largest displacement A > 0
    /// (type doc); NaN for invalid parameters.
    pub fn free_period(&self, a: f64) -> f64 {
        let wc = (self.k1 + self.kc).sqrt();
        let xs = self.lift_off_level();
        if !(a > 0.0 && wc > 0.0 && self.n0 > 0.0 && self.k1 >= 0.0) {
            return f64::NAN;
        }
        if a <= -xs {
            return 2.0 * std::f64::consts::PI / wc;
        }
        let contact = 2.0 * (xs / a).acos() / wc;
        let vs = wc * (a * a - xs * xs).sqrt();
        if self.k1 == 0.0 {
            return contact + 2.0 * vs / self.n0;
        }
        let wf = self.k1.sqrt();
        let xe = self.n0 / self.k1;
        let b = ((xs - xe).powi(2) + (vs / wf).powi(2)).sqrt();
        contact + 2.0 * ((xe - xs) / b).acos() / wf
    }

    /// The acceleration at (t, x, v) under λ cos Ωt.
    pub fn accel(&self, t: f64, x: f64, v: f64, lambda: f64, big_omega: f64) -> f64 {
        lambda * (big_omega * t).cos() - self.c * v - self.k1 * x - self.force(x).0 + self.n0
    }
}

impl HbModel for PreloadedContact {
    fn nq(&self) -> usize {
        1
    }

    fn linear(&self) -> &LinearSub {
        no_subsystem()
    }

    fn interface_forces(&self, _s: &LocalIn, _n: &mut [f64], _dn_dl: &mut [f64]) {}

    fn local(&self, s: &LocalIn, out: &mut LocalOut, jac: bool) {
        let (x, v, a) = (s.q[0], s.qd[0], s.qdd[0]);
        let (nf, slope) = self.force(x);
        out.r[0] = a + self.c * v + self.k1 * x + nf - self.n0 - s.lambda * s.cos;
        if jac {
            out.dr_dq[0][0] = self.k1 + slope;
            out.dr_dq[1][0] = self.c;
            out.dr_dq[2][0] = 1.0;
            out.dr_dl[0] = -s.cos;
        }
    }

    fn n_contacts(&self) -> usize {
        1
    }

    fn contact_arguments(&self, s: &LocalIn, out: &mut [f64]) {
        out[0] = self.n0 + self.kc * s.q[0];
    }
}

/// The two-DOF chain of NLvib's example 03 (`EXAMPLES/03_twoDOFoscillator_unilateralSpring`,
/// Krack & Gross 2019): masses m, springs k = (k₀, k₁, k₂) to ground–m₁–m₂–ground, dampers
/// d = 0.03 k, a unilateral spring `k_n max(0, q₁ − gap)` on DOF 1 and the load
/// `λ f cos Ωt`: `M q̈ + D q̇ + K q + e₁ k_n max(0, q₁ − gap) = λ f cos Ωt`, with
/// `K = [[k₀ + k₁, −k₁], [−k₁, k₁ + k₂]]` (D alike). NLvib's case ([`Self::nlvib`]):
/// m = (1, 1), k = (0, 1, 1), k_n = 100, gap = 1, f = (0, 0.1), λ = 1, H = 21, N = 2¹⁰,
/// Ω from 0.8 down to 0.5, amplitude = that of the first harmonic of q₂. As an [`HbModel`]
/// (n_q = 2, no subsystem): `r = M q̈ + D q̇ + K q + e₁ N − λ f cos Ωt`, N = max(0, N₀ + k_n q₁),
/// N₀ = −k_n·gap (a clearance).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UnilateralTwoDof {
    /// Masses.
    pub m: [f64; 2],
    /// Springs ground–1, 1–2, 2–ground.
    pub k: [f64; 3],
    /// Dampers, likewise.
    pub d: [f64; 3],
    /// Unilateral stiffness k_n.
    pub kn: f64,
    /// Gap.
    pub gap: f64,
    /// Load per unit λ (in phase with cos Ωt).
    pub f: [f64; 2],
}

impl UnilateralTwoDof {
    /// NLvib's example 03 (type doc).
    pub fn nlvib() -> Self {
        let k = [0.0, 1.0, 1.0];
        UnilateralTwoDof { m: [1.0, 1.0], k, d: k.map(|v| 0.03 * v), kn: 100.0, gap: 1.0, f: [0.0, 0.1] }
    }

    fn chain(v: &[f64; 3]) -> [[f64; 2]; 2] {
        [[v[0] + v[1], -v[1]], [-v[1], v[1] + v[2]]]
    }

    /// The contact force and its slope at q₁.
    pub fn force(&self, q1: f64) -> (f64, f64) {
        clipped(-self.kn * self.gap, self.kn, q1)
    }

    /// Accelerations at (t, q, q̇) under λ f cos Ωt.
    pub fn accel(&self, t: f64, q: &[f64], v: &[f64], lambda: f64, big_omega: f64) -> [f64; 2] {
        let (kk, dd) = (Self::chain(&self.k), Self::chain(&self.d));
        let c = (big_omega * t).cos();
        let nf = self.force(q[0]).0;
        core::array::from_fn(|i| (lambda * self.f[i] * c - kk[i][0] * q[0] - kk[i][1] * q[1] - dd[i][0] * v[0] - dd[i][1] * v[1] - if i == 0 { nf } else { 0.0 }) / self.m[i])
    }
}

impl HbModel for UnilateralTwoDof {
    fn nq(&self) -> usize {
        2
    }

    fn linear(&self) -> &LinearSub {
        no_subsystem()
    }

    fn interface_forces(&self, _s: &LocalIn, _n: &mut [f64], _dn_dl: &mut [f64]) {}

    fn local(&self, s: &LocalIn, out: &mut LocalOut, jac: bool) {
        let (kk, dd) = (Self::chain(&self.k), Self::chain(&self.d));
        let (nf, slope) = self.force(s.q[0]);
        for i in 0..2 {
            out.r[i] = self.m[i] * s.qdd[i] + dd[i][0] * s.qd[0] + dd[i][1] * s.qd[1] + kk[i][0] * s.q[0] + kk[i][1] * s.q[1] - s.lambda * self.f[i] * s.cos;
        }
        out.r[0] += nf;
        if jac {
            for i in 0..2 {
                for j in 0..2 {
                    out.dr_dq[0][i * 2 + j] = kk[i][j];
                    out.dr_dq[1][i * 2 + j] = dd[i][j];
                    out.dr_dq[2][i * 2 + j] = if i == j { self.m[i] } else { 0.0 };
                }
                out.dr_dl[i] = -self.f[i] * s.cos;
            }
            out.dr_dq[0][0] += slope;
        }
    }

    fn n_contacts(&self) -> usize {
        1
    }

    fn contact_arguments(&self, s: &LocalIn, out: &mut [f64]) {
        out[0] = self.kn * (s.q[0] - self.gap);
    }
}

/// A one-sided-spring sample under `λ cos Ωt` as a first-order piecewise-smooth system
/// (state (q, q̇); the contact is on while its unclipped force is > 0), for the event-located
/// time-domain reference ([`crate::harmonic::piecewise_rk`], [`crate::harmonic::shooting`]).
#[derive(Clone, Copy, Debug)]
pub struct Driven<'a, S> {
    /// The sample.
    pub sample: &'a S,
    /// λ.
    pub lambda: f64,
    /// Ω.
    pub big_omega: f64,
}

impl Piecewise for Driven<'_, PreloadedContact> {
    fn dim(&self) -> usize {
        2
    }
    fn switches(&self) -> usize {
        1
    }
    fn switch_fn(&self, _t: f64, x: &[f64], g: &mut [f64]) {
        g[0] = self.sample.n0 + self.sample.kc * x[0];
    }
    fn rhs(&self, t: f64, x: &[f64], mode: &[bool], dx: &mut [f64]) {
        let p = self.sample;
        let nf = if mode[0] { p.n0 + p.kc * x[0] } else { 0.0 };
        dx[0] = x[1];
        dx[1] = self.lambda * (self.big_omega * t).cos() - p.c * x[1] - p.k1 * x[0] - nf + p.n0;
    }
    fn jac(&self, _t: f64, _x: &[f64], mode: &[bool], j: &mut [f64]) {
        let p = self.sample;
        j.copy_from_slice(&[0.0, 1.0, -p.k1 - if mode[0] { p.kc } else { 0.0 }, -p.c]);
    }
}

impl Piecewise for Driven<'_, UnilateralTwoDof> {
    fn dim(&self) -> usize {
        4
    }
    fn switches(&self) -> usize {
        1
    }
    fn switch_fn(&self, _t: f64, x: &[f64], g: &mut [f64]) {
        g[0] = self.sample.kn * (x[0] - self.sample.gap);
    }
    fn rhs(&self, t: f64, x: &[f64], mode: &[bool], dx: &mut [f64]) {
        let p = self.sample;
        let (kk, dd) = (UnilateralTwoDof::chain(&p.k), UnilateralTwoDof::chain(&p.d));
        let c = (self.big_omega * t).cos();
        let nf = if mode[0] { p.kn * (x[0] - p.gap) } else { 0.0 };
        for i in 0..2 {
            dx[i] = x[2 + i];
            let mut f = self.lambda * p.f[i] * c - kk[i][0] * x[0] - kk[i][1] * x[1] - dd[i][0] * x[2] - dd[i][1] * x[3];
            if i == 0 {
                f -= nf;
            }
            dx[2 + i] = f / p.m[i];
        }
    }
    fn jac(&self, _t: f64, _x: &[f64], mode: &[bool], j: &mut [f64]) {
        let p = self.sample;
        let (kk, dd) = (UnilateralTwoDof::chain(&p.k), UnilateralTwoDof::chain(&p.d));
        j.iter_mut().for_each(|v| *v = 0.0);
        j[2] = 1.0;
        j[4 + 3] = 1.0;
        for i in 0..2 {
            for c in 0..2 {
                let kn = if i == 0 && c == 0 && mode[0] { p.kn } else { 0.0 };
                j[(2 + i) * 4 + c] = -(kk[i][c] + kn) / p.m[i];
                j[(2 + i) * 4 + 2 + c] = -dd[i][c] / p.m[i];
            }
        }
    }
}

/// [`UnilateralTwoDof`] with DOF 2 condensed (the wiring of a clipped contact with a linear
/// subsystem, as the roller battery needs): the nonlinear coordinate is the DOF that carries
/// the one-sided spring, q = q₁; the linear subsystem y = q₂ (`m₂ ÿ + D₂₂ ẏ + K₂₂ y + n = λ f₂
/// cos Ωt`, P = 1, so u = y) sees q only through `n = K₂₁ q₁ + D₂₁ q̇₁`; the nonlinear row is
/// `r = m₁ q̈₁ + D₁₁ q̇₁ + K₁₁ q₁ + D₁₂ u̇ + K₁₂ u + max(0, k_n (q₁ − gap)) − λ f₁ cos Ωt`.
/// The clipped force sits in r (a function of q and u), never in n: the condensation needs
/// the subsystem's rows linear in y and n independent of u.
#[derive(Clone, Debug)]
pub struct UnilateralTwoDofCondensed {
    /// The full sample.
    pub full: UnilateralTwoDof,
    sub: LinearSub,
}

impl UnilateralTwoDofCondensed {
    /// The condensed form of `full`.
    pub fn new(full: UnilateralTwoDof) -> Self {
        let (kk, dd) = (UnilateralTwoDof::chain(&full.k), UnilateralTwoDof::chain(&full.d));
        let one = |v: f64| DMatrix::from_element(1, 1, v);
        let sub = LinearSub { m: one(full.m[1]), c: one(dd[1][1]), k: one(kk[1][1]), p: one(1.0), g: DVector::from_element(1, full.f[1]) };
        UnilateralTwoDofCondensed { full, sub }
    }
}

impl HbModel for UnilateralTwoDofCondensed {
    fn nq(&self) -> usize {
        1
    }

    fn linear(&self) -> &LinearSub {
        &self.sub
    }

    fn interface_forces(&self, s: &LocalIn, n: &mut [f64], dn_dl: &mut [f64]) {
        let (kk, dd) = (UnilateralTwoDof::chain(&self.full.k), UnilateralTwoDof::chain(&self.full.d));
        n[0] = kk[1][0] * s.q[0] + dd[1][0] * s.qd[0];
        dn_dl[0] = 0.0;
    }

    fn local(&self, s: &LocalIn, out: &mut LocalOut, jac: bool) {
        let p = &self.full;
        let (kk, dd) = (UnilateralTwoDof::chain(&p.k), UnilateralTwoDof::chain(&p.d));
        let (nf, slope) = p.force(s.q[0]);
        out.r[0] = p.m[0] * s.qdd[0] + dd[0][0] * s.qd[0] + kk[0][0] * s.q[0] + dd[0][1] * s.ud[0] + kk[0][1] * s.u[0] + nf - s.lambda * p.f[0] * s.cos;
        if jac {
            out.dr_dq[0][0] = kk[0][0] + slope;
            out.dr_dq[1][0] = dd[0][0];
            out.dr_dq[2][0] = p.m[0];
            out.dr_du[0][0] = kk[0][1];
            out.dr_du[1][0] = dd[0][1];
            out.dr_du[2][0] = 0.0;
            out.dn_dq[0][0] = kk[1][0];
            out.dn_dq[1][0] = dd[1][0];
            out.dn_dq[2][0] = 0.0;
            out.dr_dl[0] = -p.f[0] * s.cos;
        }
    }

    fn n_contacts(&self) -> usize {
        1
    }

    fn contact_arguments(&self, s: &LocalIn, out: &mut [f64]) {
        out[0] = self.full.kn * (s.q[0] - self.full.gap);
    }
}
