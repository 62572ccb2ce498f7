//! Dashpots from modal damping ratios (issue 25: damping as engineers give it).
//!
//! The model's damping is per DOF (paper eq. 6, `C = diag(d_l)`, plus the end dashpots of
//! radiating ends), so a modal damping matrix `C = M Ψ diag(2ζω) Ψᵀ M` (full) is not used: the
//! given ratios ζ_1..ζ_k are met by fitting the nine dashpot groups of [`crate::model::Damping`]
//! (θA1..θA4, θB1, θB2, θC [N m s/rad], cable, beam [N s/m]) so that the modal projection
//! (the classical one, as in the calibration of the case study)
//!
//! `ζ_s = ψ_sᵀ C ψ_s / (2 ω_s) = ζ_rad,s + Σ_g d_g a_{s,g}`,  `a_{s,g} = Σ_{l∈g} f_l ψ_{s,l}² / (2 ω_s)`
//!
//! (f_l the nondimensionalization of DOF l's coefficient: `1/(t_c E0)` for angles,
//! `L_hb²/(t_c E0)` for translations) matches them. ζ is linear in d, so this is a linear least
//! squares problem with d ≥ 0, solved in the scale factors `x_g = d_g / d⁰_g` of the given
//! dashpots d⁰ (a group at 0 starts from the default case's value), relative residuals
//! `(ζ_s − ζ_s,target)/ζ_s,target`, and a small ridge `μ Σ_g (x_g − x̄)²` (μ = 1e−12, so it biases a fit that can be met by about 1e−9 only) that, where k
//! ratios leave the nine groups free, keeps the given pattern scaled as a whole (so one ratio
//! scales every dashpot alike). Non-negative least squares by the active-set method of Lawson &
//! Hanson (*Solving Least Squares Problems*, 1974, ch. 23, algorithm NNLS), capped at 3·9
//! outer iterations. The ratios met are reported back: the projection only, the exact damped
//! ζ differs where C is far from proportional (radiating ends, [`super::damped`]).

use crate::model::{Damping, Linear, System};
use nalgebra::{DMatrix, DVector};

/// Ridge weight μ towards a uniform scaling of the given dashpots.
const RIDGE: f64 = 1e-12;

/// Number of dashpot groups.
pub const GROUPS: usize = 9;

/// The nine coefficients of `d` in group order (θA1..θA4, θB1, θB2, θC, cable, beam).
pub fn groups_of(d: &Damping) -> [f64; GROUPS] {
    [d.theta_a[0], d.theta_a[1], d.theta_a[2], d.theta_a[3], d.theta_b[0], d.theta_b[1], d.theta_c, d.cable, d.beam]
}

/// The damping of nine group coefficients.
pub fn damping_of(g: &[f64; GROUPS]) -> Damping {
    Damping { theta_a: [g[0], g[1], g[2], g[3]], theta_b: [g[4], g[5]], theta_c: g[6], cable: g[7], beam: g[8] }
}

/// The result of [`fit_dashpots`].
#[derive(Clone, Debug)]
pub struct DashpotFit {
    /// The fitted dashpots (SI).
    pub damping: Damping,
    /// The projected ratios ζ_1..ζ_k they give (fractions, not %).
    pub achieved: Vec<f64>,
    /// Largest relative misfit |ζ_s − target_s| / target_s.
    pub worst_relative: f64,
    /// Outer iterations of the NNLS.
    pub iterations: usize,
}

/// Fit the dashpots of `sys` (built from parameters with dashpots `d0`) to the target ratios
/// `targets[s]` (fractions) of modes 1..k, with undamped modes `omega`, shapes `psi` (mass
/// normalized columns). None if the problem is degenerate (no mode moves any group).
pub fn fit_dashpots(sys: &System, lin: &Linear, omega: &[f64], psi: &DMatrix<f64>, d0: &Damping, reference: &Damping, targets: &[f64]) -> Option<DashpotFit> {
    let k = targets.len();
    let (tc, fc, l) = (sys.scales.tc, sys.scales.force, sys.scales.length);
    let e0 = fc * l;
    let (fa, ft) = (1.0 / (tc * e0), l * l / (tc * e0));
    let b0 = sys.beam_dof();
    // group of DOF l and its factor
    let group = |dof: usize| -> (usize, f64) {
        match dof {
            0..=3 => (dof, fa),
            4 | 5 => (dof, fa),
            6 => (6, fa),
            _ if dof < b0 => (7, ft),
            _ => (8, ft),
        }
    };
    let start = groups_of(d0);
    let refg = groups_of(reference);
    let base: Vec<f64> = (0..GROUPS).map(|g| if start[g] > 0.0 { start[g] } else { refg[g] }).collect();
    if base.iter().any(|b| !(*b > 0.0)) {
        return None;
    }
    // the part of C that is not fitted: the end dashpots (sys.damping minus the groups)
    let mut a = DMatrix::zeros(k + GROUPS, GROUPS);
    let mut rhs = DVector::zeros(k + GROUPS);
    for s in 0..k {
        let mut fixed = 0.0;
        for dof in 0..sys.n {
            let p2 = psi[(dof, s)] * psi[(dof, s)];
            let (g, f) = group(dof);
            a[(s, g)] += f * base[g] * p2 / (2.0 * omega[s]);
            let fitted = f * start[g];
            fixed += (lin.c[(dof, dof)] - fitted) * p2;
        }
        let zeta_fixed = fixed / (2.0 * omega[s]);
        // relative residual rows
        for g in 0..GROUPS {
            a[(s, g)] /= targets[s];
        }
        rhs[s] = (targets[s] - zeta_fixed) / targets[s];
    }
    let w = RIDGE.sqrt();
    for g in 0..GROUPS {
        for h in 0..GROUPS {
            a[(k + g, h)] = w * (if g == h { 1.0 } else { 0.0 } - 1.0 / GROUPS as f64);
        }
    }
    let (x, iterations) = nnls(&a, &rhs, 3 * GROUPS)?;
    let mut fitted = [0.0; GROUPS];
    for g in 0..GROUPS {
        fitted[g] = x[g] * base[g];
    }
    let damping = damping_of(&fitted);
    let achieved: Vec<f64> = (0..k)
        .map(|s| {
            let mut z = 0.0;
            for dof in 0..sys.n {
                let (g, f) = group(dof);
                let c = lin.c[(dof, dof)] - f * start[g] + f * fitted[g];
                z += c * psi[(dof, s)] * psi[(dof, s)];
            }
            z / (2.0 * omega[s])
        })
        .collect();
    let worst_relative = achieved.iter().zip(targets).map(|(z, t)| ((z - t) / t).abs()).fold(0.0, f64::max);
    Some(DashpotFit { damping, achieved, worst_relative, iterations })
}

/// Lawson–Hanson NNLS: `min ‖A x − b‖` subject to x ≥ 0; (x, outer iterations), None if a
/// subproblem is singular or the iteration cap is reached without convergence.
pub fn nnls(a: &DMatrix<f64>, b: &DVector<f64>, max_outer: usize) -> Option<(DVector<f64>, usize)> {
    let n = a.ncols();
    let mut x = DVector::zeros(n);
    let mut passive = vec![false; n];
    let tol = 1e-12 * a.norm().max(1.0) * b.norm().max(1.0);
    for it in 0..=max_outer {
        let wgrad = a.transpose() * (b - a * &x);
        // the most positive gradient among the active (zero) variables
        let cand = (0..n).filter(|&j| !passive[j] && wgrad[j] > tol).max_by(|&i, &j| wgrad[i].total_cmp(&wgrad[j]));
        let Some(j) = cand else { return Some((x, it)) };
        if it == max_outer {
            return None;
        }
        passive[j] = true;
        // inner loop: least squares on the passive set, step back into the feasible region
        for _ in 0..=n {
            let idx: Vec<usize> = (0..n).filter(|&i| passive[i]).collect();
            let ap = DMatrix::from_fn(a.nrows(), idx.len(), |r, c| a[(r, idx[c])]);
            let z = ap.clone().svd(true, true).solve(b, 1e-14).ok()?;
            if z.iter().all(|v| *v > 0.0) {
                for (c, &i) in idx.iter().enumerate() {
                    x[i] = z[c];
                }
                break;
            }
            let mut alpha = f64::INFINITY;
            for (c, &i) in idx.iter().enumerate() {
                if z[c] <= 0.0 {
                    alpha = alpha.min(x[i] / (x[i] - z[c]));
                }
            }
            for (c, &i) in idx.iter().enumerate() {
                x[i] += alpha * (z[c] - x[i]);
                if x[i] <= 1e-15 {
                    x[i] = 0.0;
                    passive[i] = false;
                }
            }
        }
    }
    None
}
