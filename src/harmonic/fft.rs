//! The AFT transforms of [`super::basis`] by the real fast Fourier transform, for the large
//! sample counts of nonsmooth (contact) forces: cost O(N log N) per signal instead of the
//! dense tables' O(N·H).
//!
//! With the real DFT `X_m = Σ_{s<N} x_s e^{−2πi ms/N}` (Cooley & Tukey, Math. Comp. 19 (1965)
//! 297; the real-input half spectrum m = 0..=⌊N/2⌋, Sorensen et al., IEEE TASSP 35 (1987) 849;
//! here the `realfft` crate on `rustfft`):
//! - analysis (the discrete Fourier sums of [`super::basis`]): `c₀ = X_0/N`,
//!   `a_k = (2/N) Re X_k`, `b_k = −(2/N) Im X_k` (k ≤ H < N/2);
//! - the sums of the Jacobian assembly: `S_c(m) = Re X_{m'}/N`, `S_s(m) = ±Im X_{m'}/N` with m
//!   reduced to `m' = m mod N` and folded to `N − m'` when `m' > N/2` (cos is even and sin odd
//!   in m on the grid, so every index, also beyond N/2, is exact);
//! - synthesis of the d-th τ-derivative: `x_s = Σ_{m<N} Y_m e^{2πi ms/N}` (the inverse real
//!   transform, unnormalized) with the half spectrum `Y_0 = c₀` (d = 0), and for 1 ≤ k ≤ H
//!   `Y_k = (ik)^d (a_k − i b_k)/2`, since `a cos kτ + b sin kτ = Re((a − ib) e^{ikτ})`;
//!   requires H < N/2 (then the Nyquist bin is zero).
//!
//! The results equal the dense sums to round-off (a few ulps times log N; tested against
//! them in `tests/unilateral_samples.rs` and the unit tests of [`super::basis`]).

use realfft::num_complex::Complex;
use realfft::{ComplexToReal, RealFftPlanner, RealToComplex};
use std::sync::Arc;

/// Forward and inverse real FFTs of one length N.
#[derive(Clone)]
pub struct RealFft {
    n: usize,
    fwd: Arc<dyn RealToComplex<f64>>,
    inv: Arc<dyn ComplexToReal<f64>>,
}

impl std::fmt::Debug for RealFft {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "RealFft({})", self.n)
    }
}

/// Work buffers of one call.
struct Work {
    time: Vec<f64>,
    spec: Vec<Complex<f64>>,
    scratch: Vec<Complex<f64>>,
}

impl RealFft {
    /// The transforms of length `n` (≥ 1).
    pub fn new(n: usize) -> RealFft {
        let n = n.max(1);
        let mut planner = RealFftPlanner::<f64>::new();
        RealFft { n, fwd: planner.plan_fft_forward(n), inv: planner.plan_fft_inverse(n) }
    }

    /// N.
    pub fn len(&self) -> usize {
        self.n
    }

    /// Always false (N ≥ 1).
    pub fn is_empty(&self) -> bool {
        false
    }

    fn work(&self) -> Work {
        let scratch = self.fwd.get_scratch_len().max(self.inv.get_scratch_len());
        Work { time: vec![0.0; self.n], spec: vec![Complex::new(0.0, 0.0); self.n / 2 + 1], scratch: vec![Complex::new(0.0, 0.0); scratch] }
    }

    /// Half spectrum of signal i of m sample-major signals into `w.spec`.
    fn forward(&self, w: &mut Work, val: &[f64], m: usize, i: usize) {
        for (s, t) in w.time.iter_mut().enumerate() {
            *t = val[s * m + i];
        }
        // lengths are those of the plan: the transform cannot fail
        let _ = self.fwd.process_with_scratch(&mut w.time, &mut w.spec, &mut w.scratch);
    }

    /// Coefficients (slots of 0..=h, `(2h+1) × m`) of m sampled signals (`N × m`); h < N/2.
    pub fn analyze(&self, h: usize, val: &[f64], m: usize, out: &mut [f64]) {
        let mut w = self.work();
        let inv = 1.0 / self.n as f64;
        for i in 0..m {
            self.forward(&mut w, val, m, i);
            out[i] = w.spec[0].re * inv;
            for k in 1..=h.min(self.n / 2) {
                out[(2 * k - 1) * m + i] = 2.0 * inv * w.spec[k].re;
                out[2 * k * m + i] = -2.0 * inv * w.spec[k].im;
            }
        }
    }

    /// Samples (`N × m`) of the d-th τ-derivative (d ≤ 2) of m signals with coefficients `coef`
    /// (slots of 0..=h); h < N/2 (module doc).
    pub fn synth(&self, h: usize, coef: &[f64], m: usize, d: usize, out: &mut [f64]) {
        let mut w = self.work();
        let n = self.n;
        let h = h.min((n - 1) / 2);
        for i in 0..m {
            w.spec.iter_mut().for_each(|v| *v = Complex::new(0.0, 0.0));
            if d == 0 {
                w.spec[0] = Complex::new(coef[i], 0.0);
            }
            for k in 1..=h {
                let (a, b) = (coef[(2 * k - 1) * m + i], coef[2 * k * m + i]);
                let kf = k as f64;
                // (ik)^d (a − ib)/2
                w.spec[k] = match d {
                    0 => Complex::new(0.5 * a, -0.5 * b),
                    1 => Complex::new(0.5 * kf * b, 0.5 * kf * a),
                    _ => Complex::new(-0.5 * kf * kf * a, 0.5 * kf * kf * b),
                };
            }
            let _ = self.inv.process_with_scratch(&mut w.spec, &mut w.time, &mut w.scratch);
            for (s, t) in w.time.iter().enumerate() {
                out[s * m + i] = *t;
            }
        }
    }

    /// The sums `S_c(m)`, `S_s(m)`, m = 0..=mmax, of `len` sampled entries (`N × len`), each
    /// `(mmax+1) × len` (module doc).
    pub fn sums(&self, val: &[f64], len: usize, mmax: usize) -> (Vec<f64>, Vec<f64>) {
        let mut w = self.work();
        let n = self.n;
        let inv = 1.0 / n as f64;
        let mut c = vec![0.0; (mmax + 1) * len];
        let mut s = vec![0.0; (mmax + 1) * len];
        for e in 0..len {
            self.forward(&mut w, val, len, e);
            for m in 0..=mmax {
                let r = m % n;
                let (idx, sign) = if r <= n / 2 { (r, 1.0) } else { (n - r, -1.0) };
                let x = w.spec[idx];
                c[m * len + e] = x.re * inv;
                // S_s(m) = (1/N) Σ x sin(mτ) = −Im X_m / N
                s[m * len + e] = -sign * x.im * inv;
            }
        }
        (c, s)
    }
}
