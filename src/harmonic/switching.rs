//! Branch switching at a period doubling: from the Ω-periodic branch to the branch of period
//! 2T (base frequency Ω/2) that bifurcates there (Seydel 2010, §7.6; Kuznetsov 2004, §4.5).
//!
//! In the basis of Ω/2 (harmonics 0..=2H), an Ω-periodic solution has only even harmonics, and
//! the harmonic-balance Jacobian splits into the even block (the Jacobian of the Ω basis) and
//! the odd block ([`super::residual::Hb::odd_jacobian`]). At a period doubling the odd block is
//! singular; its null vector φ (the right singular vector of the smallest singular value) is
//! the direction of the new branch, which is a pitchfork in the Ω/2 basis (x(t) and
//! x(t + T) are both solutions). The switch embeds the PD point (harmonic k of Ω → 2k of Ω/2)
//! and continues from it along φ ([`super::branch::Start::Switch`]); the branch ends when it
//! returns to the Ω-periodic branch (its odd harmonics vanish, at another period doubling) or
//! at the end of the range.

use super::branch::{continue_branch, BranchOptions, BranchProgress, HbBranch, HbPoint, Start};
use super::model::HbModel;
use super::residual::{Hb, Want};

/// Why a switch could not be made.
#[derive(Clone, Debug, PartialEq)]
pub struct SwitchError(pub String);

/// The coefficients of an Ω-periodic solution (basis 0..=H of Ω) in the basis 0..=2H of Ω/2.
pub fn embed_even(z1: &[f64], nq: usize, h: usize) -> Vec<f64> {
    let mut z2 = vec![0.0; nq * (4 * h + 1)];
    z2[..nq].copy_from_slice(&z1[..nq]);
    for k in 1..=h {
        for i in 0..nq {
            z2[(4 * k - 1) * nq + i] = z1[(2 * k - 1) * nq + i];
            z2[4 * k * nq + i] = z1[2 * k * nq + i];
        }
    }
    z2
}

/// The null direction of the odd block at a PD point, in the Ω/2 basis (harmonics ≤ 2H; the
/// block's harmonic 2H + 1 is dropped), with the smallest singular value relative to the
/// largest.
pub fn pd_direction<M: HbModel + ?Sized>(hb1: &Hb<M>, z1: &[f64], big_omega: f64, lambda: f64) -> Result<(Vec<f64>, f64), SwitchError> {
    let e = hb1.eval(z1, big_omega, lambda, Want { jac: true, ..Default::default() }).map_err(|s| SwitchError(format!("singular subsystem at harmonic {}", s.k)))?;
    let j = hb1.odd_jacobian(&e, big_omega).ok_or_else(|| SwitchError("no odd-harmonic block".into()))?;
    let svd = j.svd(false, true);
    let vt = svd.v_t.ok_or_else(|| SwitchError("singular value decomposition failed".into()))?;
    let sv = &svd.singular_values;
    let (imin, smin) = sv.iter().enumerate().fold((0, f64::INFINITY), |acc, (i, &v)| if v < acc.1 { (i, v) } else { acc });
    let smax = sv.iter().copied().fold(0.0, f64::max);
    let phi = vt.row(imin);
    let nq = hb1.model.nq();
    let h = hb1.basis.h;
    let mut d = vec![0.0; nq * (4 * h + 1)];
    // odd block slots: harmonic 2i+1 → cos at 2i, sin at 2i+1 (slot-major, nq each)
    for i in 0..h {
        let k = 2 * i + 1;
        for q in 0..nq {
            d[(2 * k - 1) * nq + q] = phi[2 * i * nq + q];
            d[2 * k * nq + q] = phi[(2 * i + 1) * nq + q];
        }
    }
    Ok((d, smin / smax.max(1e-300)))
}

/// Follow the Ω/2 branch from the PD point `pd` of the Ω-periodic branch computed with `hb1`
/// (H harmonics of Ω); `hb2` is the Ω/2 basis with 2H harmonics. `o` as for the parent branch
/// (its range and free parameter).
pub fn follow_subharmonic<M: HbModel + ?Sized>(hb1: &Hb<M>, hb2: &Hb<M>, pd: &HbPoint, o: &BranchOptions, progress: &mut dyn FnMut(&BranchProgress) -> bool) -> Result<HbBranch, SwitchError> {
    assert!(hb1.nu == 1 && hb2.nu == 2 && hb2.basis.h == 2 * hb1.basis.h);
    let nq = hb1.model.nq();
    let (dir, rel) = pd_direction(hb1, &pd.z, pd.big_omega, pd.lambda)?;
    if rel > 1e-2 {
        return Err(SwitchError(format!("the odd-harmonic block is not singular there (smallest singular value {} of the largest)", crate::text::num(rel))));
    }
    let z2 = embed_even(&pd.z, nq, hb1.basis.h);
    let p = match o.free {
        super::problem::Free::Omega { .. } => pd.big_omega,
        super::problem::Free::Lambda { .. } => pd.lambda,
    };
    continue_branch(hb2, o, Start::Switch { z: z2, p, dir }, progress).map_err(|e| SwitchError(e.to_string()))
}
