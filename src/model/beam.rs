//! Galerkin trial functions of the hoisting beam: the clamped-free (cantilever) Euler–Bernoulli
//! modes (paper §2.1, `v(s,t) ≈ Σ φ_b(s) q_b(t)`).
//!
//! On ξ = s/L ∈ [0, 1]: `φ_b(ξ) = cosh βξ − cos βξ − σ_b (sinh βξ − sin βξ)`,
//! `σ_b = (cosh β + cos β)/(sinh β + sin β)`, β = β_b the b-th root of `1 + cos β cosh β = 0`
//! (Blevins, *Formulas for Natural Frequency and Mode Shape*, Table 8-1). These are orthonormal,
//! `∫₀¹ φ_a φ_b dξ = δ_ab`, and `∫₀¹ φ_a'' φ_b'' dξ = β_b⁴ δ_ab`, so with lengths scaled by L
//! and time by t_c the beam contributes `q̈_b + β_b⁴ q_b` (paper eqs. 1, 3).

/// Root β_b (b = 1, 2, …) of the cantilever frequency equation `cos β + 1/cosh β = 0`.
pub fn cantilever_root(b: usize) -> f64 {
    assert!(b >= 1);
    // Initial guess: (2b − 1)π/2 (exact asymptotically), refined by Newton.
    let mut x = if b == 1 { 1.875 } else { (2 * b - 1) as f64 * std::f64::consts::FRAC_PI_2 };
    for _ in 0..50 {
        let f = x.cos() + 1.0 / x.cosh();
        let df = -x.sin() - x.sinh() / (x.cosh() * x.cosh());
        let dx = f / df;
        x -= dx;
        if dx.abs() < 1e-15 * x {
            break;
        }
    }
    x
}

/// Shape value φ_b(ξ) for ξ ∈ [0, 1], evaluated in a cancellation-free form.
pub fn cantilever_shape(beta: f64, xi: f64) -> f64 {
    let sigma = (beta.cosh() + beta.cos()) / (beta.sinh() + beta.sin());
    let z = beta * xi;
    // cosh z − σ sinh z = e^{−z}(1+σ)/2 + e^{z}(1−σ)/2, with 1 − σ computed stably.
    // 1 − σ = (sin β − cos β + sinh β − cosh β)/(sinh β + sin β), with sinh β − cosh β = −e^{−β}
    let one_minus_sigma = (beta.sin() - beta.cos() - (-beta).exp()) / (beta.sinh() + beta.sin());
    let hyper = 0.5 * (-z).exp() * (1.0 + sigma) + 0.5 * z.exp() * one_minus_sigma;
    hyper - z.cos() + sigma * z.sin()
}

/// Tip values φ_b(1) for b = 1..nb and the stiffness factors β_b⁴.
pub fn cantilever_basis(nb: usize) -> (Vec<f64>, Vec<f64>) {
    let mut tip = Vec::with_capacity(nb);
    let mut b4 = Vec::with_capacity(nb);
    for b in 1..=nb {
        let beta = cantilever_root(b);
        tip.push(cantilever_shape(beta, 1.0));
        b4.push(beta.powi(4));
    }
    (tip, b4)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn roots_and_orthonormality() {
        let known = [1.875104068711961, 4.694091132974175, 7.854757438237613, 10.99554073487547];
        for (b, k) in known.iter().enumerate() {
            assert!((cantilever_root(b + 1) - k).abs() < 1e-12);
        }
        // Simpson quadrature of φ_a φ_b on [0,1].
        let n = 4000;
        for a in 1..=6 {
            for b in 1..=6 {
                let (ba, bb) = (cantilever_root(a), cantilever_root(b));
                let mut s = 0.0;
                for k in 0..=n {
                    let x = k as f64 / n as f64;
                    let w = if k == 0 || k == n { 1.0 } else if k % 2 == 1 { 4.0 } else { 2.0 };
                    s += w * cantilever_shape(ba, x) * cantilever_shape(bb, x);
                }
                s /= 3.0 * n as f64;
                let expect = if a == b { 1.0 } else { 0.0 };
                assert!((s - expect).abs() < 1e-9, "<phi{a},phi{b}> = {s}");
            }
        }
        // Clamped end and the classical tip value |φ_b(1)| = 2.
        for b in 1..=8 {
            let beta = cantilever_root(b);
            assert!(cantilever_shape(beta, 0.0).abs() < 1e-9);
            assert!((cantilever_shape(beta, 1.0).abs() - 2.0).abs() < 1e-9);
        }
    }
}
