//! Helpers shared by the integration tests (`mod common;` in the test file).
#![allow(dead_code)]

use nalgebra::{Complex, DMatrix, DVector};
use roller_battery::model::Linear;

/// Exact linear response X (complex amplitude, `x = Re(X e^{iΩt})`) of eq. (7) under the
/// linearization's roller loads `λ (f0 cos Ωt + f0s sin Ωt)` (in phase: f0s = 0; the
/// travelling wave of `crate::model::load` otherwise): `(K − Ω²M + iΩC) X = −λ (f0 − i f0s)`.
pub fn linear_response(lin: &Linear, w: f64, l: f64) -> Vec<Complex<f64>> {
    let n = lin.m.nrows();
    let z = DMatrix::from_fn(n, n, |i, j| Complex::new(lin.k[(i, j)] - w * w * lin.m[(i, j)], w * lin.c[(i, j)]));
    let rhs = DVector::from_fn(n, |i, _| Complex::new(-l * lin.f0[i], l * lin.f0s[i]));
    z.lu().solve(&rhs).unwrap().iter().copied().collect()
}
