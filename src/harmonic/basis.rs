//! Truncated Fourier basis, the time grid of the alternating frequency–time (AFT) method, and
//! the exact harmonic Jacobian of a sampled time-varying linear operator.
//!
//! A signal of period `T_b = 2π/ω_b` is represented in the phase `τ = ω_b t` by
//! `x(τ) = c₀ + Σ_{k=1..H} (a_k cos kτ + b_k sin kτ)` (Krack & Gross, *Harmonic Balance for
//! Nonlinear Vibration Problems*, Springer 2019, eq. 2.4), its coefficients stored as the
//! "slots" `[c₀, a₁, b₁, …, a_H, b_H]` (slot 0, 2k−1, 2k), signal-minor: coefficient slot `h` of
//! signal `i` of `m` signals is `coef[h·m + i]`. Samples are stored sample-major,
//! `val[s·m + i]` at `τ_s = 2π s/N`.
//!
//! AFT (Cameron & Griffin, J. Appl. Mech. 56 (1989) 149; Krack & Gross §3.3): the nonlinear
//! forces are evaluated at the N samples and projected back by the discrete Fourier sums
//! `c₀ = (1/N) Σ f_s`, `a_k = (2/N) Σ f_s cos kτ_s`, `b_k = (2/N) Σ f_s sin kτ_s`, exact for
//! trigonometric polynomials of degree < N − k. Two paths compute the same sums
//! ([`Transform`]): the dense one costs N(2H+1) multiply-adds per signal from precomputed
//! tables (≈ 500 for H = 7, N = 32), less than one evaluation of the residual kernel per
//! sample; the real FFT of [`super::fft`] costs O(N log N) per signal and serves the large N of
//! contact forces (N = 2⁹–2¹⁰, H = 20–35; SPEC §10). [`Transform::Auto`] takes the FFT from
//! [`FFT_MIN_SAMPLES`] samples on (measured by `examples/hb_bench_parts.rs --aft`), so the
//! default sizes (N = 4H + 4 ≤ 64 for H ≤ 15) keep the dense path bit for bit.
//!
//! **Harmonic Jacobian.** For a sampled matrix function A(τ) (r × c), the linear map
//! `x ↦ D[A(τ) x(τ)]` from the coefficients of x (c signals) to those of the product (r
//! signals), where D is the discrete projection above, has the blocks
//! `D_j[A cos kτ]`, `D_j[A sin kτ]`. With the discrete sums
//! `S_c(m) = (1/N) Σ_s A_s cos mτ_s`, `S_s(m) = (1/N) Σ_s A_s sin mτ_s` (S_s(−m) = −S_s(m)), the
//! product-to-sum identities give exactly (no aliasing assumption: the sums are computed at
//! every index used):
//! - `D_0[A cos k] = S_c(k)`, `D_0[A sin k] = S_s(k)`,
//! - `D_{a_j}[A cos k] = S_c(j−k) + S_c(j+k)`, `D_{a_j}[A sin k] = S_s(k+j) + S_s(k−j)`,
//! - `D_{b_j}[A cos k] = S_s(j+k) + S_s(j−k)`, `D_{b_j}[A sin k] = S_c(j−k) − S_c(j+k)`.
//!
//! With derivatives, `D[A₀ x + ω A₁ x' + ω² A₂ x'']` (′ = d/dτ) has, for the column `cos kτ`,
//! `D[(A₀ − ω²k²A₂) cos k] − ωk D[A₁ sin k]` and for `sin kτ`,
//! `D[(A₀ − ω²k²A₂) sin k] + ωk D[A₁ cos k]`. This is the derivative of the AFT residual itself
//! (not an approximation of it), so Newton converges quadratically.
//!
//! Sub-bases: the rows and columns may use any list of harmonic numbers in units of ω_b (e.g.
//! the odd harmonics of Ω/2 for the period-doubling test), and A may have a shorter period
//! `T_b/ν` (sampled over it): its sums at an index m in units of ω_b are those at m/ν of its own
//! period when ν divides m, and zero otherwise.

use super::fft::RealFft;
use nalgebra::DMatrix;
use std::f64::consts::PI;

/// How the transforms of a [`Basis`] are computed (module doc).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Transform {
    /// The FFT from [`FFT_MIN_SAMPLES`] samples on (when H < N/2), the dense sums below.
    Auto,
    /// Dense sums from the tables.
    Plain,
    /// Real FFT (when H < N/2; else the dense sums).
    Fft,
}

/// Fewest samples for which [`Transform::Auto`] takes the FFT (module doc; measured).
pub const FFT_MIN_SAMPLES: usize = 96;

/// Kind of a coefficient slot.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Slot {
    /// The mean c₀.
    Mean,
    /// a_k (cos kτ).
    Cos(usize),
    /// b_k (sin kτ).
    Sin(usize),
}

/// The coefficient slots of a list of harmonic numbers (0 → one slot, k > 0 → two).
pub fn slots(harmonics: &[usize]) -> Vec<Slot> {
    let mut v = Vec::with_capacity(2 * harmonics.len());
    for &k in harmonics {
        if k == 0 {
            v.push(Slot::Mean);
        } else {
            v.push(Slot::Cos(k));
            v.push(Slot::Sin(k));
        }
    }
    v
}

/// The full basis 0..=H with its time grid and trigonometric tables.
#[derive(Clone, Debug)]
pub struct Basis {
    /// Highest harmonic H.
    pub h: usize,
    /// Number of time samples N over one period.
    pub n: usize,
    /// Highest index of the tables (sums of [`Self::sums`] may go up to it).
    pub kmax: usize,
    cos: Vec<f64>,
    sin: Vec<f64>,
    fft: Option<RealFft>,
}

/// Discrete Fourier sums `S_c(m)`, `S_s(m)`, m = 0..=mmax, of a sampled array of `len` values
/// per sample (normalized by 1/N).
#[derive(Clone, Debug)]
pub struct Sums {
    /// Entries per sample.
    pub len: usize,
    /// Highest index.
    pub mmax: usize,
    /// S_c, `(mmax+1) × len`.
    pub c: Vec<f64>,
    /// S_s, `(mmax+1) × len`.
    pub s: Vec<f64>,
}

impl Sums {
    /// `S_c(m)` and `S_s(m)` for a signed index in units of the basis frequency, for a function
    /// of period `T_b/ν` whose sums were taken over its own period: zero unless ν | m.
    #[inline]
    fn at(&self, m: i64, nu: usize) -> Option<(&[f64], &[f64], f64)> {
        let am = m.unsigned_abs() as usize;
        if am % nu != 0 {
            return None;
        }
        let idx = am / nu;
        if idx > self.mmax {
            return None;
        }
        let sign = if m < 0 { -1.0 } else { 1.0 };
        Some((&self.c[idx * self.len..(idx + 1) * self.len], &self.s[idx * self.len..(idx + 1) * self.len], sign))
    }

    /// `acc += w · S_c(m)`.
    #[inline]
    fn add_c(&self, acc: &mut [f64], m: i64, nu: usize, w: f64) {
        if let Some((c, _, _)) = self.at(m, nu) {
            for (a, v) in acc.iter_mut().zip(c) {
                *a += w * v;
            }
        }
    }

    /// `acc += w · S_s(m)` (odd in m).
    #[inline]
    fn add_s(&self, acc: &mut [f64], m: i64, nu: usize, w: f64) {
        if let Some((_, s, sign)) = self.at(m, nu) {
            let w = w * sign;
            for (a, v) in acc.iter_mut().zip(s) {
                *a += w * v;
            }
        }
    }

    /// `acc += w · D_row[A cos kτ]` (`cos = true`) or `w · D_row[A sin kτ]`.
    fn add_projection(&self, acc: &mut [f64], row: Slot, k: usize, cos: bool, nu: usize, w: f64) {
        let k = k as i64;
        match (row, cos) {
            (Slot::Mean, true) => self.add_c(acc, k, nu, w),
            (Slot::Mean, false) => self.add_s(acc, k, nu, w),
            (Slot::Cos(j), true) => {
                let j = j as i64;
                self.add_c(acc, j - k, nu, w);
                self.add_c(acc, j + k, nu, w);
            }
            (Slot::Cos(j), false) => {
                let j = j as i64;
                self.add_s(acc, k + j, nu, w);
                self.add_s(acc, k - j, nu, w);
            }
            (Slot::Sin(j), true) => {
                let j = j as i64;
                self.add_s(acc, j + k, nu, w);
                self.add_s(acc, j - k, nu, w);
            }
            (Slot::Sin(j), false) => {
                let j = j as i64;
                self.add_c(acc, j - k, nu, w);
                self.add_c(acc, j + k, nu, -w);
            }
        }
    }
}

impl Basis {
    /// Basis 0..=h on n samples, tables up to index `kmax` (≥ 2h; 2h + 1 also serves the
    /// odd-harmonic blocks of the period-doubling test).
    pub fn new(h: usize, n: usize, kmax: usize) -> Basis {
        Self::with_transform(h, n, kmax, Transform::Auto)
    }

    /// [`Self::new`] with the transforms computed as `t` says.
    pub fn with_transform(h: usize, n: usize, kmax: usize, t: Transform) -> Basis {
        let n = n.max(1);
        let kmax = kmax.max(h);
        let mut cos = vec![0.0; (kmax + 1) * n];
        let mut sin = vec![0.0; (kmax + 1) * n];
        for k in 0..=kmax {
            for s in 0..n {
                // reduce k·s mod n first: exact phases for every index
                let ph = 2.0 * PI * ((k * s) % n) as f64 / n as f64;
                cos[k * n + s] = ph.cos();
                sin[k * n + s] = ph.sin();
            }
        }
        let fast = 2 * h < n
            && match t {
                Transform::Auto => n >= FFT_MIN_SAMPLES,
                Transform::Plain => false,
                Transform::Fft => true,
            };
        let fft = if fast { Some(RealFft::new(n)) } else { None };
        Basis { h, n, kmax, cos, sin, fft }
    }

    /// The path the transforms take ([`Transform::Fft`] or [`Transform::Plain`]).
    pub fn transform(&self) -> Transform {
        if self.fft.is_some() {
            Transform::Fft
        } else {
            Transform::Plain
        }
    }

    /// Number of coefficient slots 2H + 1.
    #[inline]
    pub fn nh(&self) -> usize {
        2 * self.h + 1
    }

    /// Phase of sample s.
    #[inline]
    pub fn tau(&self, s: usize) -> f64 {
        2.0 * PI * s as f64 / self.n as f64
    }

    /// `cos kτ_s`.
    #[inline]
    pub fn cos(&self, k: usize, s: usize) -> f64 {
        self.cos[k * self.n + s]
    }

    /// `sin kτ_s`.
    #[inline]
    pub fn sin(&self, k: usize, s: usize) -> f64 {
        self.sin[k * self.n + s]
    }

    /// Samples of the `d`-th τ-derivative (d ≤ 2) of m signals with coefficients `coef`
    /// (`nh × m`), into `out` (`N × m`).
    pub fn synth(&self, coef: &[f64], m: usize, d: usize, out: &mut [f64]) {
        if let Some(f) = &self.fft {
            return f.synth(self.h, coef, m, d, out);
        }
        let n = self.n;
        out[..n * m].iter_mut().for_each(|v| *v = 0.0);
        if d == 0 {
            for s in 0..n {
                out[s * m..(s + 1) * m].copy_from_slice(&coef[..m]);
            }
        }
        for k in 1..=self.h {
            let (a, b) = (&coef[(2 * k - 1) * m..2 * k * m], &coef[2 * k * m..(2 * k + 1) * m]);
            let kf = k as f64;
            // d/dτ (a cos + b sin) = k (b cos − a sin); d²/dτ² = −k² (a cos + b sin)
            for s in 0..n {
                let (c, sn) = (self.cos(k, s), self.sin(k, s));
                let row = &mut out[s * m..(s + 1) * m];
                match d {
                    0 => row.iter_mut().zip(a.iter().zip(b)).for_each(|(o, (&ai, &bi))| *o += ai * c + bi * sn),
                    1 => row.iter_mut().zip(a.iter().zip(b)).for_each(|(o, (&ai, &bi))| *o += kf * (bi * c - ai * sn)),
                    _ => row.iter_mut().zip(a.iter().zip(b)).for_each(|(o, (&ai, &bi))| *o -= kf * kf * (ai * c + bi * sn)),
                }
            }
        }
    }

    /// Values at an arbitrary phase τ of the `d`-th τ-derivative (d ≤ 2) of m signals.
    pub fn eval_at(&self, coef: &[f64], m: usize, tau: f64, d: usize, out: &mut [f64]) {
        eval_coefficients(self.h, coef, m, tau, d, out);
    }

    /// Fourier coefficients (`nh × m`) of m sampled signals (`N × m`) by the discrete sums.
    pub fn analyze(&self, val: &[f64], m: usize, out: &mut [f64]) {
        if let Some(f) = &self.fft {
            return f.analyze(self.h, val, m, out);
        }
        let n = self.n;
        let inv = 1.0 / n as f64;
        out[..self.nh() * m].iter_mut().for_each(|v| *v = 0.0);
        for s in 0..n {
            let row = &val[s * m..(s + 1) * m];
            for (o, v) in out[..m].iter_mut().zip(row) {
                *o += inv * v;
            }
        }
        for k in 1..=self.h {
            let (lo, hi) = out.split_at_mut(2 * k * m);
            let a = &mut lo[(2 * k - 1) * m..];
            let b = &mut hi[..m];
            for s in 0..n {
                let (c, sn) = (2.0 * inv * self.cos(k, s), 2.0 * inv * self.sin(k, s));
                let row = &val[s * m..(s + 1) * m];
                for i in 0..m {
                    a[i] += c * row[i];
                    b[i] += sn * row[i];
                }
            }
        }
    }

    /// The sums `S_c(m)`, `S_s(m)`, m = 0..=mmax (≤ kmax), of sampled arrays (`N × len`): two
    /// matrix products `vals (len × N) · table (N × (mmax+1))` (sample-major values are the
    /// columns of a column-major len × N matrix).
    pub fn sums(&self, val: &[f64], len: usize, mmax: usize) -> Sums {
        let n = self.n;
        let mmax = mmax.min(self.kmax);
        if let Some(f) = &self.fft {
            let (c, s) = f.sums(val, len, mmax);
            return Sums { len, mmax, c, s };
        }
        let vals = nalgebra::DMatrixView::from_slice(&val[..n * len], len, n);
        let inv = 1.0 / n as f64;
        let ct = nalgebra::DMatrixView::from_slice(&self.cos[..n * (mmax + 1)], n, mmax + 1);
        let st = nalgebra::DMatrixView::from_slice(&self.sin[..n * (mmax + 1)], n, mmax + 1);
        let mut c = DMatrix::zeros(len, mmax + 1);
        c.gemm(inv, &vals, &ct, 0.0);
        let mut s_ = DMatrix::zeros(len, mmax + 1);
        s_.gemm(inv, &vals, &st, 0.0);
        Sums { len, mmax, c: c.data.into(), s: s_.data.into() }
    }
}

/// Values at phase τ of the `d`-th τ-derivative (d ≤ 2) of m signals with coefficients `coef`
/// (slots of 0..=h), into `out`.
pub fn eval_coefficients(h: usize, coef: &[f64], m: usize, tau: f64, d: usize, out: &mut [f64]) {
    out[..m].iter_mut().for_each(|v| *v = 0.0);
    if d == 0 {
        out[..m].copy_from_slice(&coef[..m]);
    }
    for k in 1..=h {
        let (sn, c) = (k as f64 * tau).sin_cos();
        let kf = k as f64;
        for i in 0..m {
            let (a, b) = (coef[(2 * k - 1) * m + i], coef[2 * k * m + i]);
            out[i] += match d {
                0 => a * c + b * sn,
                1 => kf * (b * c - a * sn),
                _ => -kf * kf * (a * c + b * sn),
            };
        }
    }
}

/// Harmonic Jacobian blocks of `x ↦ D[A₀ x + ω A₁ x' + ω² A₂ x'']` (module doc): rows are the
/// slots of `rows` × r signals, columns the slots of `cols` × c signals (slot-major:
/// `(slot·r + i, slot·c + j)`), added into `out` at (`r0`, `c0`) times `scale`. Each `A_d` is
/// given by its sums over a period `T_b/ν` (entries row-major r × c), or `None` for zero.
#[allow(clippy::too_many_arguments)]
pub fn assemble(rows: &[Slot], cols: &[Slot], r: usize, c: usize, w: f64, a: [Option<&Sums>; 3], nu: usize, scale: f64, out: &mut DMatrix<f64>, r0: usize, c0: usize) {
    let len = r * c;
    let mut blk = vec![0.0; len];
    for (ri, &rs) in rows.iter().enumerate() {
        for (ci, &cs) in cols.iter().enumerate() {
            blk.iter_mut().for_each(|v| *v = 0.0);
            let (k, is_cos) = match cs {
                Slot::Mean => (0, true),
                Slot::Cos(k) => (k, true),
                Slot::Sin(k) => (k, false),
            };
            let kf = k as f64;
            // value and second-derivative parts: (A₀ − ω²k² A₂) e_k
            if let Some(a0) = a[0] {
                a0.add_projection(&mut blk, rs, k, is_cos, nu, 1.0);
            }
            if let Some(a2) = a[2] {
                if k > 0 {
                    a2.add_projection(&mut blk, rs, k, is_cos, nu, -w * w * kf * kf);
                }
            }
            // first-derivative part: cos' = −k sin, sin' = k cos
            if let Some(a1) = a[1] {
                if k > 0 {
                    let wk = w * kf;
                    if is_cos {
                        a1.add_projection(&mut blk, rs, k, false, nu, -wk);
                    } else {
                        a1.add_projection(&mut blk, rs, k, true, nu, wk);
                    }
                }
            }
            // the mean row is the c₀ projection (1/N)Σ: add_projection already uses it
            for i in 0..r {
                for j in 0..c {
                    let v = blk[i * c + j];
                    if v != 0.0 {
                        out[(r0 + ri * r + i, c0 + ci * c + j)] += scale * v;
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn synth_analyze_round_trip_and_derivatives() {
        let b = Basis::new(4, 16, 9);
        let m = 2;
        let coef: Vec<f64> = (0..b.nh() * m).map(|i| (i as f64 * 0.37).sin()).collect();
        let mut val = vec![0.0; b.n * m];
        b.synth(&coef, m, 0, &mut val);
        let mut back = vec![0.0; b.nh() * m];
        b.analyze(&val, m, &mut back);
        for (x, y) in coef.iter().zip(&back) {
            assert!((x - y).abs() < 1e-13);
        }
        // derivatives against eval_at and a central difference
        let mut d1 = vec![0.0; b.n * m];
        b.synth(&coef, m, 1, &mut d1);
        let mut d2 = vec![0.0; b.n * m];
        b.synth(&coef, m, 2, &mut d2);
        let (mut p, mut q, mut c) = (vec![0.0; m], vec![0.0; m], vec![0.0; m]);
        let s = 3;
        let e = 1e-4;
        b.eval_at(&coef, m, b.tau(s) + e, 0, &mut p);
        b.eval_at(&coef, m, b.tau(s) - e, 0, &mut q);
        b.eval_at(&coef, m, b.tau(s), 0, &mut c);
        for i in 0..m {
            assert!(((p[i] - q[i]) / (2.0 * e) - d1[s * m + i]).abs() < 1e-6);
            assert!(((p[i] - 2.0 * c[i] + q[i]) / (e * e) - d2[s * m + i]).abs() < 1e-4);
            assert!((c[i] - val[s * m + i]).abs() < 1e-13);
        }
    }

    #[test]
    fn assembled_jacobian_equals_the_discrete_projection() {
        // D[A0 x + w A1 x' + w² A2 x''] by brute force against `assemble`.
        let b = Basis::new(3, 12, 7);
        let (r, c) = (2, 3);
        let w = 0.7;
        let mats: Vec<Vec<f64>> = (0..3)
            .map(|d| (0..b.n * r * c).map(|i| ((i * 7 + d * 13) as f64 * 0.11).cos() + 0.3 * (b.tau(i / (r * c)) * (1 + d) as f64).sin()).collect())
            .collect();
        let sums: Vec<Sums> = mats.iter().map(|m| b.sums(m, r * c, 2 * b.h)).collect();
        let sl = slots(&(0..=b.h).collect::<Vec<_>>());
        let mut jac = DMatrix::zeros(b.nh() * r, b.nh() * c);
        assemble(&sl, &sl, r, c, w, [Some(&sums[0]), Some(&sums[1]), Some(&sums[2])], 1, 1.0, &mut jac, 0, 0);
        for col in 0..b.nh() * c {
            let mut coef = vec![0.0; b.nh() * c];
            coef[col] = 1.0;
            let mut x = [vec![0.0; b.n * c], vec![0.0; b.n * c], vec![0.0; b.n * c]];
            for d in 0..3 {
                b.synth(&coef, c, d, &mut x[d]);
            }
            let mut y = vec![0.0; b.n * r];
            for s in 0..b.n {
                for i in 0..r {
                    for j in 0..c {
                        let e = s * r * c + i * c + j;
                        y[s * r + i] += mats[0][e] * x[0][s * c + j] + w * mats[1][e] * x[1][s * c + j] + w * w * mats[2][e] * x[2][s * c + j];
                    }
                }
            }
            let mut yc = vec![0.0; b.nh() * r];
            b.analyze(&y, r, &mut yc);
            for row in 0..b.nh() * r {
                assert!((jac[(row, col)] - yc[row]).abs() < 1e-12, "({row}, {col}): {} vs {}", jac[(row, col)], yc[row]);
            }
        }
    }

    #[test]
    fn half_frequency_blocks_of_a_periodic_matrix() {
        // A(τ) of period T: in the base Ω/2 its odd-harmonic block D_odd[A x] from the sums over T.
        let base = Basis::new(3, 16, 7); // period T, harmonics of Ω
        let fine = Basis::new(7, 32, 15); // period 2T, harmonics of Ω/2
        let a: Vec<f64> = (0..base.n).map(|s| 1.0 + 0.4 * base.cos(1, s) - 0.2 * base.sin(2, s)).collect();
        let a2: Vec<f64> = (0..fine.n).map(|s| 1.0 + 0.4 * fine.cos(2, s) - 0.2 * fine.sin(4, s)).collect();
        let sums_t = base.sums(&a, 1, 7);
        let sums_2t = fine.sums(&a2, 1, 14);
        let odd: Vec<usize> = vec![1, 3, 5];
        let sl = slots(&odd);
        let mut j1 = DMatrix::zeros(sl.len(), sl.len());
        let mut j2 = DMatrix::zeros(sl.len(), sl.len());
        assemble(&sl, &sl, 1, 1, 0.5, [Some(&sums_t), None, None], 2, 1.0, &mut j1, 0, 0);
        assemble(&sl, &sl, 1, 1, 0.5, [Some(&sums_2t), None, None], 1, 1.0, &mut j2, 0, 0);
        assert!((&j1 - &j2).amax() < 1e-13);
    }

    #[test]
    fn fft_path_equals_the_dense_sums() {
        // even and odd N, sums beyond N/2 (folded) and beyond N (reduced)
        for &(h, n, kmax) in &[(7usize, 40usize, 60usize), (7, 41, 17), (3, 8, 9), (10, 128, 23)] {
            let p = Basis::with_transform(h, n, kmax, Transform::Plain);
            let f = Basis::with_transform(h, n, kmax, Transform::Fft);
            assert_eq!((p.transform(), f.transform()), (Transform::Plain, Transform::Fft));
            let m = 3;
            let coef: Vec<f64> = (0..p.nh() * m).map(|i| (i as f64 * 0.61).cos() / (1.0 + i as f64 / 9.0)).collect();
            for d in 0..3 {
                let (mut a, mut b) = (vec![0.0; n * m], vec![0.0; n * m]);
                p.synth(&coef, m, d, &mut a);
                f.synth(&coef, m, d, &mut b);
                let scale = a.iter().fold(1.0f64, |x, v| x.max(v.abs()));
                assert!(a.iter().zip(&b).all(|(x, y)| (x - y).abs() <= 1e-13 * scale), "synth d {d}, (H, N) ({h}, {n})");
            }
            let val: Vec<f64> = (0..n * m).map(|i| ((i * i) as f64 * 0.013).sin().max(-0.2)).collect();
            let (mut a, mut b) = (vec![0.0; p.nh() * m], vec![0.0; p.nh() * m]);
            p.analyze(&val, m, &mut a);
            f.analyze(&val, m, &mut b);
            assert!(a.iter().zip(&b).all(|(x, y)| (x - y).abs() <= 1e-14), "analyze (H, N) ({h}, {n})");
            let (sp, sf) = (p.sums(&val, m, kmax), f.sums(&val, m, kmax));
            assert_eq!((sp.mmax, sf.mmax), (kmax, kmax));
            assert!(sp.c.iter().zip(&sf.c).chain(sp.s.iter().zip(&sf.s)).all(|(x, y)| (x - y).abs() <= 1e-14), "sums (H, N) ({h}, {n})");
        }
    }
}
