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

use crate::operators::NonlinearOps;
use nalgebra::{DMatrix, DVector};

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
