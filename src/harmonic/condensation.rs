//! Exact condensation of the linear subsystem per harmonic: the interface receptance
//! `H_k = Pᵀ Z_k⁻¹ P`, `Z_k = K − (kω)² M + i kω C`, its ω-derivative and the subsystem's
//! forced response (Krack & Gross 2019, §4.2.3; NLvib example 12).
//!
//! `∂H_k/∂ω = −(Z_k⁻¹P)ᵀ ∂Z_k (Z_k⁻¹P)` with `∂Z_k = −2k²ω M + i k C` (Z is complex symmetric,
//! so `Z⁻ᵀ = Z⁻¹`); `U⁰_k = Pᵀ Z_k⁻¹ G`, `∂U⁰_k = −(Z_k⁻¹P)ᵀ ∂Z_k Z_k⁻¹ G`.
//!
//! **Solver.** For the roller battery Z has the pattern of a cable on supports with a beam
//! attached at the contact nodes: with the cable nodes first it is tridiagonal except for the
//! last few (beam) rows and columns. [`Pattern::detect`] finds the smallest such border; the
//! solve is then the block elimination `Z = [[A, B], [Bᵀ, D]]` with A tridiagonal (Thomas
//! algorithm, O(n)), `S = D − Bᵀ A⁻¹ B` dense (border²), 30 times fewer operations than a
//! dense complex LU at n_y = 23. A pivot of A smaller than 1e−8 of its row (a subsystem near a
//! resonance of the cable segments at kω, far above the harmonics used here) falls back to
//! nalgebra's dense LU with partial pivoting, as does any other pattern.

use super::model::{HbModel, LinearSub};
use nalgebra::{Complex, DMatrix, DVector};

type C64 = Complex<f64>;

/// The interface receptance at one harmonic.
#[derive(Clone, Debug)]
pub struct Receptance {
    /// Harmonic number k (in units of ω_b).
    pub k: usize,
    /// H_k = Pᵀ Z_k⁻¹ P (n_u × n_u).
    pub h: DMatrix<C64>,
    /// ∂H_k/∂ω_b.
    pub dh: DMatrix<C64>,
    /// Z_k⁻¹ P (n_y × n_u): the subsystem's motion per unit interface force.
    pub zp: DMatrix<C64>,
    /// U⁰_k = Pᵀ Z_k⁻¹ G_k per unit λ (zero unless k is the load's harmonic and g ≠ 0).
    pub u0: DVector<C64>,
    /// ∂U⁰_k/∂ω_b.
    pub du0: DVector<C64>,
    /// Z_k⁻¹ G_k per unit λ (n_y).
    pub zg: DVector<C64>,
}

/// A singular subsystem at some harmonic frequency (an undamped subsystem resonance exactly at
/// kω).
#[derive(Clone, Debug, PartialEq)]
pub struct SingularSubsystem {
    /// Harmonic number.
    pub k: usize,
    /// Frequency kω.
    pub frequency: f64,
}

/// Sparsity pattern of the subsystem matrices: the leading `n1` DOFs tridiagonal, the last
/// `ny − n1` a dense border.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Pattern {
    /// Size of the tridiagonal block (0: dense).
    pub n1: usize,
}

impl Pattern {
    /// The largest leading block of M, C, K (together) that is tridiagonal, if it leaves a
    /// border of at most a third of the DOFs; else dense.
    pub fn detect(lin: &LinearSub) -> Pattern {
        let ny = lin.ny();
        let nz = |i: usize, j: usize| lin.m[(i, j)] != 0.0 || lin.c[(i, j)] != 0.0 || lin.k[(i, j)] != 0.0;
        // n1 valid iff no entry (i, j) with i, j < n1 and |i − j| > 1
        let mut n1 = 0;
        'grow: for cand in 1..=ny {
            let i = cand - 1;
            for j in 0..i.saturating_sub(1) {
                if nz(i, j) || nz(j, i) {
                    break 'grow;
                }
            }
            n1 = cand;
        }
        if n1 < 3 || ny - n1 > ny / 3 {
            Pattern { n1: 0 }
        } else {
            Pattern { n1 }
        }
    }
}

/// Z = K − w²M + i w C entry.
#[inline]
fn zentry(lin: &LinearSub, w: f64, i: usize, j: usize) -> C64 {
    C64::new(lin.k[(i, j)] - w * w * lin.m[(i, j)], w * lin.c[(i, j)])
}

/// `Z⁻¹ R` for the pattern (module doc); None if singular.
fn solve(lin: &LinearSub, pat: Pattern, w: f64, rhs: &DMatrix<C64>) -> Option<DMatrix<C64>> {
    let ny = lin.ny();
    let n1 = pat.n1;
    if n1 > 0 {
        if let Some(x) = solve_bordered(lin, n1, w, rhs) {
            return Some(x);
        }
    }
    let z = DMatrix::from_fn(ny, ny, |i, j| zentry(lin, w, i, j));
    z.lu().solve(rhs).filter(|m| m.iter().all(|v| v.re.is_finite() && v.im.is_finite()))
}

/// Block elimination with a tridiagonal leading block (Thomas algorithm without pivoting,
/// refused below the pivot threshold).
fn solve_bordered(lin: &LinearSub, n1: usize, w: f64, rhs: &DMatrix<C64>) -> Option<DMatrix<C64>> {
    let ny = lin.ny();
    let nb = ny - n1;
    let nr = rhs.ncols();
    // Thomas factorization of A: l[i] (sub-diagonal multipliers), d[i] (pivots), u[i] = A[i][i+1]
    let mut d = vec![C64::new(0.0, 0.0); n1];
    let mut l = vec![C64::new(0.0, 0.0); n1];
    let up: Vec<C64> = (0..n1).map(|i| if i + 1 < n1 { zentry(lin, w, i, i + 1) } else { C64::new(0.0, 0.0) }).collect();
    for i in 0..n1 {
        let mut di = zentry(lin, w, i, i);
        if i > 0 {
            l[i] = zentry(lin, w, i, i - 1) / d[i - 1];
            di -= l[i] * up[i - 1];
        }
        let row = zentry(lin, w, i, i).norm() + up[i].norm() + if i > 0 { zentry(lin, w, i, i - 1).norm() } else { 0.0 };
        if !(di.norm() > 1e-8 * row) {
            return None;
        }
        d[i] = di;
    }
    let tri_solve = |b: &mut [C64]| {
        for i in 1..n1 {
            let v = l[i] * b[i - 1];
            b[i] -= v;
        }
        for i in (0..n1).rev() {
            let mut v = b[i];
            if i + 1 < n1 {
                v -= up[i] * b[i + 1];
            }
            b[i] = v / d[i];
        }
    };
    // the border's coupling B (n1 × nb, sparse: the contact rows) and X = A⁻¹ B
    let bmat = DMatrix::<C64>::from_fn(n1, nb, |i, j| zentry(lin, w, i, n1 + j));
    let brows: Vec<usize> = (0..n1).filter(|&i| (0..nb).any(|j| bmat[(i, j)] != C64::new(0.0, 0.0))).collect();
    let mut x = DMatrix::<C64>::zeros(n1, nb);
    for j in 0..nb {
        let mut col: Vec<C64> = (0..n1).map(|i| bmat[(i, j)]).collect();
        tri_solve(&mut col);
        for i in 0..n1 {
            x[(i, j)] = col[i];
        }
    }
    // S = D − Bᵀ X (Z symmetric: the border rows' leading part is Bᵀ)
    let mut s = DMatrix::<C64>::from_fn(nb, nb, |i, j| zentry(lin, w, n1 + i, n1 + j));
    for &k in &brows {
        for i in 0..nb {
            let b = bmat[(k, i)];
            for j in 0..nb {
                s[(i, j)] -= b * x[(k, j)];
            }
        }
    }
    // no border (all tridiagonal, e.g. cable segments between condensed-out contact nodes):
    // the tridiagonal solve alone
    let slu = (nb > 0).then(|| s.lu());
    let mut out = DMatrix::<C64>::zeros(ny, nr);
    let mut y1 = vec![C64::new(0.0, 0.0); n1];
    for c in 0..nr {
        for i in 0..n1 {
            y1[i] = rhs[(i, c)];
        }
        tri_solve(&mut y1);
        let mut r2 = DVector::<C64>::from_fn(nb, |i, _| rhs[(n1 + i, c)]);
        for &k in &brows {
            for i in 0..nb {
                r2[i] -= bmat[(k, i)] * y1[k];
            }
        }
        let x2 = match &slu {
            Some(lu) => lu.solve(&r2)?,
            None => DVector::zeros(0),
        };
        for i in 0..n1 {
            let mut v = y1[i];
            for j in 0..nb {
                v -= x[(i, j)] * x2[j];
            }
            out[(i, c)] = v;
        }
        for j in 0..nb {
            out[(n1 + j, c)] = x2[j];
        }
    }
    if out.iter().all(|v| v.re.is_finite() && v.im.is_finite()) {
        Some(out)
    } else {
        None
    }
}

/// Receptances of the linear subsystem of `model` at the harmonics `ks` of ω, with the load at
/// harmonic `load_k` (module doc).
pub fn receptances<M: HbModel + ?Sized>(model: &M, ks: &[usize], w: f64, load_k: usize) -> Result<Vec<Receptance>, SingularSubsystem> {
    let lin = model.linear();
    let ny = lin.ny();
    let c = |v: f64| C64::new(v, 0.0);
    let pat = Pattern::detect(lin);
    let nonzeros = |m: &DMatrix<f64>| -> Vec<(usize, usize, f64)> {
        let mut v = Vec::new();
        for j in 0..m.ncols() {
            for i in 0..m.nrows() {
                if m[(i, j)] != 0.0 {
                    v.push((i, j, m[(i, j)]));
                }
            }
        }
        v
    };
    let (pnz, mnz, cnz) = (nonzeros(&lin.p), nonzeros(&lin.m), nonzeros(&lin.c));
    let mut out = Vec::with_capacity(ks.len());
    for &k in ks {
        if ny == 0 {
            let z = DMatrix::zeros(0, 0);
            out.push(Receptance { k, h: z.clone(), dh: z.clone(), zp: z, u0: DVector::zeros(0), du0: DVector::zeros(0), zg: DVector::zeros(0) });
            continue;
        }
        let wk = k as f64 * w;
        let with_load = k == load_k && lin.g.amax() > 0.0;
        let ni = lin.p.ncols();
        let mut rhs = DMatrix::<C64>::zeros(ny, ni + usize::from(with_load));
        for j in 0..ni {
            for i in 0..ny {
                rhs[(i, j)] = c(lin.p[(i, j)]);
            }
        }
        if with_load {
            for i in 0..ny {
                rhs[(i, ni)] = c(lin.g[i]);
            }
        }
        let sol = solve(lin, pat, wk, &rhs).ok_or(SingularSubsystem { k, frequency: wk })?;
        let zp = sol.columns(0, ni).into_owned();
        let zg = if with_load { sol.column(ni).into_owned() } else { DVector::zeros(ny) };
        // Pᵀ v over the nonzeros of P
        let pt = |v: &DMatrix<C64>| -> DMatrix<C64> {
            let mut o = DMatrix::<C64>::zeros(ni, v.ncols());
            for &(r, i, pv) in &pnz {
                for j in 0..v.ncols() {
                    o[(i, j)] += v[(r, j)] * pv;
                }
            }
            o
        };
        // ∂Z v = (−2k²ω M + i k C) v over the nonzeros of M and C
        let (a, b) = (-2.0 * (k * k) as f64 * w, k as f64);
        let dz = |v: &DMatrix<C64>| -> DMatrix<C64> {
            let mut o = DMatrix::<C64>::zeros(ny, v.ncols());
            for &(r, cc, mv) in &mnz {
                for j in 0..v.ncols() {
                    o[(r, j)] += v[(cc, j)] * (a * mv);
                }
            }
            for &(r, cc, cv) in &cnz {
                for j in 0..v.ncols() {
                    o[(r, j)] += v[(cc, j)] * C64::new(0.0, b * cv);
                }
            }
            o
        };
        // −(Z⁻¹P)ᵀ W
        let neg_zpt = |wm: &DMatrix<C64>| -> DMatrix<C64> {
            let mut o = DMatrix::<C64>::zeros(ni, wm.ncols());
            for i in 0..ni {
                for j in 0..wm.ncols() {
                    let mut acc = C64::new(0.0, 0.0);
                    for r in 0..ny {
                        acc += zp[(r, i)] * wm[(r, j)];
                    }
                    o[(i, j)] = -acc;
                }
            }
            o
        };
        let h = pt(&zp);
        let dh = neg_zpt(&dz(&zp));
        let zgm = DMatrix::from_column_slice(ny, 1, zg.as_slice());
        let u0 = pt(&zgm).column(0).into_owned();
        let du0 = if with_load { neg_zpt(&dz(&zgm)).column(0).into_owned() } else { DVector::zeros(ni) };
        out.push(Receptance { k, h, dh, zp, u0, du0, zg });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bordered_solve_equals_dense_lu() {
        // a tridiagonal 6-block with a 2-DOF border coupled to rows 1 and 4
        let n = 8;
        let mut k = DMatrix::zeros(n, n);
        let mut m = DMatrix::zeros(n, n);
        for i in 0..6 {
            k[(i, i)] = 3.0 + i as f64 * 0.1;
            m[(i, i)] = 0.5;
            if i + 1 < 6 {
                k[(i, i + 1)] = -1.0;
                k[(i + 1, i)] = -1.0;
                m[(i, i + 1)] = 0.1;
                m[(i + 1, i)] = 0.1;
            }
        }
        for (a, b) in [(1usize, 6usize), (4, 7)] {
            k[(a, b)] = -0.7;
            k[(b, a)] = -0.7;
        }
        k[(6, 6)] = 2.0;
        k[(7, 7)] = 2.5;
        k[(6, 7)] = 0.3;
        k[(7, 6)] = 0.3;
        m[(6, 6)] = 1.0;
        m[(7, 7)] = 1.0;
        let c = DMatrix::from_diagonal(&DVector::from_element(n, 0.02));
        let lin = LinearSub { m, c, k, p: DMatrix::identity(n, n), g: DVector::zeros(n) };
        let pat = Pattern::detect(&lin);
        assert_eq!(pat.n1, 6);
        let rhs = DMatrix::from_fn(n, 3, |i, j| C64::new((i + j) as f64 * 0.3 - 1.0, 0.2 * j as f64));
        let w = 0.9;
        let a = solve_bordered(&lin, pat.n1, w, &rhs).unwrap();
        let z = DMatrix::from_fn(n, n, |i, j| zentry(&lin, w, i, j));
        let b = z.lu().solve(&rhs).unwrap();
        assert!((a - b).iter().map(|v| v.norm()).fold(0.0, f64::max) < 1e-12);
    }
}
