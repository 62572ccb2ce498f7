//! Scalars for the exact equations of motion: plain `f64` and a truncated Taylor jet.
//!
//! The exact equations of motion (paper eq. 6) are written once, generic over [`Scalar`].
//! Evaluated with `f64` they are the exact model used by the time integrator; evaluated with
//! [`Jet`] along a line `x = ε u` they deliver the exact Taylor coefficients in ε up to third
//! order, from which the linear matrices and the operators `i2, d2, g2, i3, d3, g3` of paper
//! eq. (7) are read off (truncated-series automatic differentiation, no finite differences).
//!
//! A jet is `a = a0 + a1 ε + a2 ε² + a3 ε³ (mod ε⁴)`. Products are Cauchy products truncated at
//! ε³. For an analytic f, with `δ = a − a0` (nilpotent, δ⁴ = 0):
//! `f(a) = f(a0) + f'(a0) δ + f''(a0) δ²/2 + f'''(a0) δ³/6`, which gives sin and cos exactly.

use core::ops::{Add, AddAssign, Mul, Neg, Sub};

/// The operations the exact model needs.
pub trait Scalar:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Neg<Output = Self> + AddAssign
{
    /// A constant.
    fn cst(v: f64) -> Self;
    /// Multiplication by a real number.
    fn scale(self, k: f64) -> Self;
    /// Sine and cosine together.
    fn sin_cos(self) -> (Self, Self);
    /// The value (the constant term of a jet): selects the branch of a piecewise law
    /// (unilateral contact, end stops), whose pieces are each smooth.
    fn value(self) -> f64;
}

impl Scalar for f64 {
    #[inline]
    fn cst(v: f64) -> Self {
        v
    }
    #[inline]
    fn scale(self, k: f64) -> Self {
        self * k
    }
    #[inline]
    fn sin_cos(self) -> (Self, Self) {
        f64::sin_cos(self)
    }
    #[inline]
    fn value(self) -> f64 {
        self
    }
}

/// Univariate Taylor polynomial truncated after ε³: `c[0] + c[1] ε + c[2] ε² + c[3] ε³`.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Jet {
    pub c: [f64; 4],
}

impl Jet {
    /// The constant jet `v`.
    #[inline]
    pub fn cst_f(v: f64) -> Self {
        Jet { c: [v, 0.0, 0.0, 0.0] }
    }

    /// The jet `v0 + v1 ε` (a value moving linearly with ε).
    #[inline]
    pub fn line(v0: f64, v1: f64) -> Self {
        Jet { c: [v0, v1, 0.0, 0.0] }
    }
}

impl Add for Jet {
    type Output = Jet;
    #[inline]
    fn add(self, o: Jet) -> Jet {
        Jet { c: [self.c[0] + o.c[0], self.c[1] + o.c[1], self.c[2] + o.c[2], self.c[3] + o.c[3]] }
    }
}
impl AddAssign for Jet {
    #[inline]
    fn add_assign(&mut self, o: Jet) {
        *self = *self + o;
    }
}
impl Sub for Jet {
    type Output = Jet;
    #[inline]
    fn sub(self, o: Jet) -> Jet {
        Jet { c: [self.c[0] - o.c[0], self.c[1] - o.c[1], self.c[2] - o.c[2], self.c[3] - o.c[3]] }
    }
}
impl Neg for Jet {
    type Output = Jet;
    #[inline]
    fn neg(self) -> Jet {
        Jet { c: [-self.c[0], -self.c[1], -self.c[2], -self.c[3]] }
    }
}
impl Mul for Jet {
    type Output = Jet;
    #[inline]
    fn mul(self, o: Jet) -> Jet {
        let a = &self.c;
        let b = &o.c;
        Jet {
            c: [
                a[0] * b[0],
                a[0] * b[1] + a[1] * b[0],
                a[0] * b[2] + a[1] * b[1] + a[2] * b[0],
                a[0] * b[3] + a[1] * b[2] + a[2] * b[1] + a[3] * b[0],
            ],
        }
    }
}

impl Scalar for Jet {
    #[inline]
    fn cst(v: f64) -> Self {
        Jet { c: [v, 0.0, 0.0, 0.0] }
    }
    #[inline]
    fn scale(self, k: f64) -> Self {
        Jet { c: [self.c[0] * k, self.c[1] * k, self.c[2] * k, self.c[3] * k] }
    }
    #[inline]
    fn value(self) -> f64 {
        self.c[0]
    }
    fn sin_cos(self) -> (Self, Self) {
        let (s, c) = self.c[0].sin_cos();
        // δ, δ², δ³ of the nilpotent part.
        let d1 = [self.c[1], self.c[2], self.c[3]];
        let d2 = [0.0, d1[0] * d1[0], 2.0 * d1[0] * d1[1]];
        let d3 = [0.0, 0.0, d1[0] * d1[0] * d1[0]];
        // sin(a0+δ) = s + c δ − s δ²/2 − c δ³/6 ; cos(a0+δ) = c − s δ − c δ²/2 + s δ³/6
        let mut sj = Jet::cst(s);
        let mut cj = Jet::cst(c);
        for k in 0..3 {
            sj.c[k + 1] = c * d1[k] - 0.5 * s * d2[k] - c * d3[k] / 6.0;
            cj.c[k + 1] = -s * d1[k] - 0.5 * c * d2[k] + s * d3[k] / 6.0;
        }
        (sj, cj)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn jet_sin_cos_matches_series() {
        // x(ε) = 0.3 + 0.7 ε − 0.2 ε² + 0.1 ε³ ; compare with a high-order finite Taylor fit.
        let x = Jet { c: [0.3, 0.7, -0.2, 0.1] };
        let (s, c) = x.sin_cos();
        let f = |e: f64| (0.3 + 0.7 * e - 0.2 * e * e + 0.1 * e * e * e).sin();
        let g = |e: f64| (0.3 + 0.7 * e - 0.2 * e * e + 0.1 * e * e * e).cos();
        for (jet, fun) in [(s, &f as &dyn Fn(f64) -> f64), (c, &g)] {
            let e = 1e-3;
            let approx = jet.c[0] + jet.c[1] * e + jet.c[2] * e * e + jet.c[3] * e * e * e;
            // remainder is O(ε⁴) = 1e-12
            assert!((approx - fun(e)).abs() < 5e-12, "{} vs {}", approx, fun(e));
        }
    }
}
