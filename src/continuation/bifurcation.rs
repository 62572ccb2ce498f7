//! Branch switching at a simple branch point of the engine's curves ([`super::arclength`];
//! Keller 1977; Seydel 2010, §5.6; Allgower & Georg 2003, §8.1).
//!
//! At a simple bifurcation the scaled Jacobian `F_y S` (m × (m+1)) has rank m − 1: its null
//! space is two-dimensional, spanned by the tangent t of the branch through it and the
//! direction of the other branch. With the SVD of `F_y S` squared up by a zero row (so that all
//! m + 1 right singular vectors come back), the two right singular vectors of the smallest
//! singular values span the null space; of their components orthogonal to t, the longer one,
//! normalized, is the new direction `d` (scaled variables; its sign is the caller's choice).
//! The new branch then starts with [`super::arclength::ArcStart::Along`]: `F = 0`,
//! `d·(ŷ − ŷ_bp) = h`.

use super::problem::{ArcMethod, ArcProblem, ArcSettings};
use super::corrector::Scaled;
use nalgebra::{DMatrix, DVector};

/// The bifurcating direction (scaled, unit) at the branch point `y` (unscaled) of a curve with
/// unit tangent `t` (scaled) there; None if the null space is one-dimensional to 1e-6.
pub fn bp_direction<P: ArcProblem>(prob: &P, y: &DVector<f64>, t: &DVector<f64>, st: &ArcSettings, me: &ArcMethod) -> Option<DVector<f64>> {
    let sc = Scaled::new(prob, st, me);
    let m = prob.dim();
    let (_, j) = sc.eval(&sc.scale(y))?;
    let mut a = DMatrix::zeros(m + 1, m + 1);
    a.view_mut((0, 0), (m, m + 1)).copy_from(&j);
    let svd = a.svd(false, true);
    let vt = svd.v_t?;
    let sv = &svd.singular_values;
    let mut idx: Vec<usize> = (0..=m).collect();
    idx.sort_by(|&x, &y| sv[x].total_cmp(&sv[y]));
    let mut best: Option<DVector<f64>> = None;
    for &i in &idx[..2.min(idx.len())] {
        let v = vt.row(i).transpose();
        let w = &v - t * t.dot(&v);
        if best.as_ref().is_none_or(|b| w.norm() > b.norm()) {
            best = Some(w);
        }
    }
    let w = best?;
    let nw = w.norm();
    if nw.is_nan() || nw < 1e-6 {
        return None;
    }
    Some(w / nw)
}
