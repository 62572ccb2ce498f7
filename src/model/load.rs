//! The roller loads as the rope applies them: the travelling wave of the strands (issue 14).
//!
//! The paper's excitation comes from the interwire spacing L_per of the rope's outer layer
//! (paper §2.2, its ref. [13]): the rope passes every roller at the same speed V_c, so every
//! roller sees the same frequency Ω = 2π V_c / L_per, but roller i, at the arc position s_i
//! along the rope (its reference e1 abscissa, [`crate::model::Params::contact_abscissae`]: the cable is a
//! straight string along e1), sees the strand pattern `g(s − V_c t)` with the phase
//! `φ_i = 2π s_i / L_per`:
//!
//! `F_i(t) = F cos(Ωt − φ_i) e2`, generalized through the exact `J_Pi(x)ᵀ e2` as the in-phase
//! loads are. The generalized force is `λ (cos Ωt Σ cos φ_i b_i(x) + sin Ωt Σ sin φ_i b_i(x))`;
//! linearized (eq. 7), `… + λ (f0 cos Ωt + f0s sin Ωt) = 0` with `f0 = −Σ cos φ_i b_i`,
//! `f0s = −Σ sin φ_i b_i`, `b_i = J_Pi(0)ᵀ e2` ([`crate::model::Linear`]), i.e. the load is
//! `λ Re[(f0 − i f0s) e^{iΩt}]` and the modal force of mode m is the complex number
//! `f_m = ψ_mᵀ f0 − i ψ_mᵀ f0s = Σ_i c_mi e^{−iφ_i}`, `c_mi = −ψ_mᵀ b_i` = `|f_m| e^{iε_m}`.
//!
//! Where only one mode is forced near resonance (eqs. 31–33, the excited mode of eqs. 43–46)
//! the phase ε_m is a shift of the time origin, `t → t + ε_m/Ω`: the modulation equations take
//! `|f_m|`, and the reconstructed states x1, x2 (and the configurations drawn from them) lag
//! the load by ε_m besides the phase γ of eq. (32). [`ModalForce::effective`] is the real
//! modal force the perturbation code uses: `ψᵀ f0` with its sign for the in-phase loads (the
//! paper's value, unchanged), `|f_m|` for the travelling wave.
//!
//! The direction of travel changes every φ_i into −φ_i, i.e. f_m into its conjugate: the same
//! modulus. A common shift of all s_i changes only ε_m. Because the relative phases turn by 2π
//! per L_per of roller position (L_per is a few centimetres, the roller gaps decimetres),
//! |f_m| is sensitive to millimetres of roller position: [`modal_force_range`] gives its range
//! over a ± position tolerance of every roller (independently), for design.
//!
//! L_per is not given in the paper; its data fix it in units of L_hb: the largest cable speed
//! is 2.8e−2 (nondimensional, §3) and corresponds to Ω = 7.5, so
//! L_per = 2π·0.028/7.5 L_hb = 0.02346 L_hb ([`paper_l_per`], SPEC §3), 75 mm for L_hb = 3.2 m.

pub use super::system::roller_phases;
use super::{Linear, System};
use nalgebra::DVector;
use serde::Serialize;
use std::f64::consts::PI;

/// L_per / L_hb from the paper's data (§3): Ω = 2π V/L_per with V = 2.8e−2 at Ω = 7.5.
pub const PAPER_L_PER_RATIO: f64 = 2.0 * PI * 2.8e-2 / 7.5;

/// The interwire distance the paper's data imply for a beam of length `beam_length` [m]:
/// `0.02346 L_hb` [m].
pub fn paper_l_per(beam_length: f64) -> f64 {
    PAPER_L_PER_RATIO * beam_length
}

/// The complex modal force per unit λ, `f = ψᵀ f0 − i ψᵀ f0s` (module doc).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct ModalForce {
    /// ψᵀ f0 (the cos Ωt part).
    pub re: f64,
    /// −ψᵀ f0s (minus the sin Ωt part).
    pub im: f64,
    /// The loads are in phase (im = 0 by construction).
    pub in_phase: bool,
}

impl ModalForce {
    /// |f|.
    pub fn modulus(&self) -> f64 {
        self.re.hypot(self.im)
    }
    /// arg f = ε (rad): the load on the mode is `|f| cos(Ωt + ε)` per unit λ.
    pub fn phase(&self) -> f64 {
        self.im.atan2(self.re)
    }
    /// The real modal force of the perturbation equations: ψᵀf0 (signed) for in-phase loads,
    /// |f| for the travelling wave.
    pub fn effective(&self) -> f64 {
        if self.in_phase {
            self.re
        } else {
            self.modulus()
        }
    }
    /// The time shift of the reconstruction: the phase (rad of Ωt) by which the effective
    /// load `effective() cos(Ωt + shift)` leads cos Ωt: 0 in phase, ε for the travelling wave.
    pub fn shift(&self) -> f64 {
        if self.in_phase {
            0.0
        } else {
            self.phase()
        }
    }
}

/// The modal force of mode shape ψ under the loads of `lin` (module doc).
pub fn modal_force(lin: &Linear, psi: &DVector<f64>) -> ModalForce {
    ModalForce { re: psi.dot(&lin.f0), im: -psi.dot(&lin.f0s), in_phase: lin.in_phase }
}

/// Per-roller modal contributions `c_i = −ψᵀ b_i` (per unit λ): `f = Σ c_i e^{−iφ_i}`.
pub fn roller_contributions(sys: &System, psi: &DVector<f64>) -> [f64; 8] {
    let cols = sys.roller_columns_at_rest();
    core::array::from_fn(|i| -cols[i].iter().zip(psi.iter()).map(|(b, p)| b * p).sum::<f64>())
}

/// Range of |f| over a ± `tol` [m] tolerance of every roller's position along the rope.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct ForceRange {
    /// Smallest |f| found.
    pub min: f64,
    /// Largest |f| found.
    pub max: f64,
    /// |f| at the nominal positions.
    pub nominal: f64,
    /// Σ|c_i|: the largest |f| any phases can give (all rollers aligned).
    pub aligned: f64,
}

/// The range of the modal force modulus `|Σ c_i e^{−i(φ_i + 2π δ_i/L_per)}|` over independent
/// roller position errors `|δ_i| ≤ tol` (c_i from [`roller_contributions`], φ_i the nominal
/// phases, `l_per` and `tol` in the same unit).
///
/// Method: coordinate ascent (descent) from the nominal phases and from the 256 corners of the
/// box. For one roller the others' sum R is fixed and `|R + c_j e^{−iθ}|` is unimodal on the
/// circle (extreme at `θ = arg c_j − arg R`, resp. + π), so each coordinate step is exact (the
/// optimum, or the arc end nearest to it). The result is a local optimum of each start: the
/// reported min/max are an inner estimate of the true range; for `tol ≥ L_per/2` every phase is
/// free and the range is exact, `[max(0, 2 max|c_i| − Σ|c_i|), Σ|c_i|]` (used directly).
pub fn modal_force_range(c: &[f64; 8], phases: &[f64; 8], l_per: f64, tol: f64) -> ForceRange {
    let aligned: f64 = c.iter().map(|v| v.abs()).sum();
    let sum = |th: &[f64; 8]| -> (f64, f64) { (0..8).fold((0.0, 0.0), |(r, i), j| (r + c[j] * th[j].cos(), i - c[j] * th[j].sin())) };
    let modulus = |th: &[f64; 8]| {
        let (r, i) = sum(th);
        r.hypot(i)
    };
    let nominal = modulus(phases);
    let e = 2.0 * PI * tol / l_per;
    if e == 0.0 {
        return ForceRange { min: nominal, max: nominal, nominal, aligned };
    }
    if e >= PI {
        let cmax = c.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        return ForceRange { min: (2.0 * cmax - aligned).max(0.0), max: aligned, nominal, aligned };
    }
    // nearest point of [φ − e, φ + e] to θ on the circle
    let clamp = |phi: f64, theta: f64| {
        let d = (theta - phi + PI).rem_euclid(2.0 * PI) - PI;
        phi + d.clamp(-e, e)
    };
    let optimize = |start: [f64; 8], maximize: bool| -> f64 {
        let mut th = start;
        let mut val = modulus(&th);
        for _ in 0..200 {
            for j in 0..8 {
                if c[j] == 0.0 {
                    continue;
                }
                let (r, i) = sum(&th);
                // R = total − c_j e^{−iθ_j}
                let (rr, ri) = (r - c[j] * th[j].cos(), i + c[j] * th[j].sin());
                // c_j e^{−iθ} parallel to R: −θ + arg c_j = arg R
                let arg_c = if c[j] > 0.0 { 0.0 } else { PI };
                let mut best = arg_c - ri.atan2(rr);
                if !maximize {
                    best += PI;
                }
                th[j] = clamp(phases[j], best);
            }
            let v = modulus(&th);
            if (v - val).abs() <= 1e-15 * aligned.max(1e-300) {
                val = v;
                break;
            }
            val = v;
        }
        val
    };
    let (mut lo, mut hi) = (nominal, nominal);
    let mut starts = vec![*phases];
    for k in 0..256u32 {
        starts.push(core::array::from_fn(|j| phases[j] + if k >> j & 1 == 1 { e } else { -e }));
    }
    for s in starts {
        hi = hi.max(optimize(s, true));
        lo = lo.min(optimize(s, false));
    }
    ForceRange { min: lo, max: hi, nominal, aligned }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn range_brackets_brute_force_samples() {
        let c = [0.3, -0.2, 0.5, 0.1, -0.4, 0.25, 0.05, -0.15];
        let ph: [f64; 8] = core::array::from_fn(|i| 1.7 * i as f64 + 0.3);
        let (l, tol) = (1.0, 0.03);
        let r = modal_force_range(&c, &ph, l, tol);
        let mut seed = 12345u64;
        let mut rnd = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        };
        let e = 2.0 * PI * tol / l;
        let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
        for _ in 0..20000 {
            let th: [f64; 8] = core::array::from_fn(|j| ph[j] + e * rnd());
            let (a, b) = (0..8).fold((0.0, 0.0), |(a, b), j| (a + c[j] * th[j].cos(), b - c[j] * th[j].sin()));
            let m = a.hypot(b);
            lo = lo.min(m);
            hi = hi.max(m);
        }
        // the optimizer reaches at least as far as random sampling of the box
        assert!(r.max >= hi - 1e-12 && r.min <= lo + 1e-12, "{r:?} vs sampled [{lo}, {hi}]");
        assert!(r.min <= r.nominal && r.nominal <= r.max && r.max <= r.aligned);
        // free phases: exact bounds
        let f = modal_force_range(&c, &ph, l, 0.6);
        assert_eq!(f.max, c.iter().map(|v: &f64| v.abs()).sum::<f64>());
        assert_eq!(f.min, 0.0);
    }
}
