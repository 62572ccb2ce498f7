//! The excitation in physical terms (issue 25): besides the paper's nondimensional `lambda`
//! (kept for the paper's figures), every call that takes λ accepts
//!
//! - `forceKn`: the force amplitude F per roller [kN], `λ = F / f_c` with the force scale
//!   `f_c = EI_hb / L_hb²` of paper §2.3 (the same load, in engineering units);
//! - `profileMm`: the amplitude δ [mm] of the rope's surface pattern imposed through each
//!   roller's lining, `N_i = N_i,static + K_i f_c (Δ_i + δ cos(Ωt − φ_i))` with the phases
//!   `φ_i = 2π s_i / L_per` of `params.lPer` (in phase for lPer = 0), inside the clip of the
//!   unilateral law ([`crate::model::System::set_profile_excitation`]); λ then stands for
//!   `δ / L_hb`. Under the bilateral law this is the harmonic force pair `K_i f_c δ` between
//!   the rope's node and roller i (`tests/excitation.rs`), so stiffer linings take more.
//!
//! Calls whose theory needs the roller loads as external forces (the asymptotic
//! primaryResonance, primaryConfigurations, internalResonance, instabilityTongue; the
//! "mode" load and the asymptotic comparison of periodicResponse) refuse `profileMm` by name.
//!
//! Where δ comes from (SPEC §9, §11; no measured value for the paper's rope is published, and
//! none is invented here): the rope's surface under a roller is not a cylinder. Seen along the
//! roller's contact line, a layer of n outer elements (strands of a stranded rope, or the outer
//! wires of a strand), whose centres lie on a circle of pitch radius R_p, offers the support
//! distance `R_p cos(θ − θ_j) + r` to a tangent line at angle θ: between `R_p + r` (an element
//! on the line) and `R_p cos(π/n) + r` (two straddling it). As the rope runs, the pattern turns
//! under the roller with the period L_per, so the geometric amplitude is
//! `δ_geo = R_p (1 − cos(π/n)) / 2` (an estimate derived here from the geometry, not a
//! published formula). Examples: the outer wires of a strand of a 40 mm rope (n ≈ 12–16,
//! R_p ≈ 5–6 mm): δ_geo ≈ 0.05–0.1 mm; six strands of a 40 mm rope (R_p ≈ 13 mm):
//! δ_geo ≈ 0.9 mm. It is an upper bound of what the lining feels: the groove wraps the rope
//! over several elements, the rubber's contact patch (10–30 mm long, a sizeable part of
//! L_per ≈ 75 mm) averages the corrugation, and compacted or plastic-coated strands are
//! smoother (a worn or damaged rope rougher). A designer measures δ (a laser or dial-gauge
//! profile of the running rope, or the roller's displacement on a stiff test rig) or takes the
//! documented plausible range 0.01–0.5 mm ([`PROFILE_PLAUSIBLE_MM`]). The product picks no
//! value inside it: below lift-off the response is linear in δ, so results scale with δ
//! (README: the sensitivity).

use super::error::ApiError;
use crate::model::Params;
use crate::text::num;

/// Allowed `forceKn` [kN]: from 1 mN to 100 MN.
pub const FORCE_KN_RANGE: (f64, f64) = (1e-6, 1e5);
/// Allowed `profileMm` [mm]: from 1 nm to 100 mm.
pub const PROFILE_MM_RANGE: (f64, f64) = (1e-6, 100.0);
/// Documented plausible rope-profile amplitudes δ [mm] (module doc; not a published value).
pub const PROFILE_PLAUSIBLE_MM: (f64, f64) = (0.01, 0.5);

/// The excitation of a call: the load factor the solvers take and whether it is a profile.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Excitation {
    /// λ: the paper's λ, F/f_c for forceKn, δ/L_hb for profileMm.
    pub lambda: f64,
    /// Rope-profile excitation (profileMm).
    pub profile: bool,
}

/// The force scale f_c = EI_hb / L_hb² [N] and the length L_hb [m] of `p` (paper §2.3).
fn scales(p: &Params) -> (f64, f64) {
    (p.beam_ei / (p.beam_length * p.beam_length), p.beam_length)
}

fn in_range(field: &str, v: f64, (lo, hi): (f64, f64), unit: &str) -> Result<f64, ApiError> {
    if !v.is_finite() {
        return Err(ApiError::option(field, format!("must be a finite number (got {})", num(v))));
    }
    if !(v > 0.0) {
        return Err(ApiError::option(field, format!("must be > 0 {unit} (got {})", num(v))));
    }
    if v < lo || v > hi {
        return Err(ApiError::option(field, format!("must lie in [{}, {}] {unit} (got {})", num(lo), num(hi), num(v))));
    }
    Ok(v)
}

/// The excitation of options `lambda`, `forceKn`, `profileMm` (at most one of the last two;
/// either replaces `lambda`). `profile_refused`: why this call cannot take `profileMm`
/// (None: it can).
pub fn resolve(p: &Params, lambda: f64, force_kn: Option<f64>, profile_mm: Option<f64>, profile_refused: Option<&str>) -> Result<Excitation, ApiError> {
    let (fc, l) = scales(p);
    match (force_kn, profile_mm) {
        (Some(_), Some(_)) => Err(ApiError::option("options.profileMm", "give at most one of options.forceKn and options.profileMm (each replaces options.lambda)")),
        (Some(f), None) => {
            let f = in_range("options.forceKn", f, FORCE_KN_RANGE, "kN")?;
            Ok(Excitation { lambda: f * 1e3 / fc, profile: false })
        }
        (None, Some(d)) => {
            if let Some(why) = profile_refused {
                return Err(ApiError::option("options.profileMm", format!("is not available here: {why}; give options.forceKn or options.lambda, or use periodicResponse or timeSweep")));
            }
            let d = in_range("options.profileMm", d, PROFILE_MM_RANGE, "mm")?;
            Ok(Excitation { lambda: d * 1e-3 / l, profile: true })
        }
        (None, None) => Ok(Excitation { lambda, profile: false }),
    }
}

/// The force amplitude per roller [kN] of a load factor λ (forceKn of `lambda`).
pub fn force_kn(p: &Params, lambda: f64) -> f64 {
    lambda * scales(p).0 * 1e-3
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conversions_and_rules() {
        let p = Params::default();
        let e = resolve(&p, 8.27e-3, Some(force_kn(&p, 8.27e-3)), None, None).unwrap();
        assert!((e.lambda - 8.27e-3).abs() < 1e-15 && !e.profile);
        let d = resolve(&p, 1.0, None, Some(0.1), None).unwrap();
        assert!((d.lambda - 1e-4 / p.beam_length).abs() < 1e-18 && d.profile);
        assert_eq!(resolve(&p, 0.5, None, None, None).unwrap().lambda, 0.5);
        let msg = |r: Result<Excitation, ApiError>| r.unwrap_err().to_string();
        assert!(msg(resolve(&p, 1.0, Some(1.0), Some(0.1), None)).contains("options.profileMm"));
        assert!(msg(resolve(&p, 1.0, Some(-1.0), None, None)).contains("options.forceKn: must be > 0"));
        assert!(msg(resolve(&p, 1.0, None, Some(f64::NAN), None)).contains("options.profileMm: must be a finite"));
        assert!(msg(resolve(&p, 1.0, None, Some(1e3), None)).contains("must lie in"));
        assert!(msg(resolve(&p, 1.0, None, Some(0.1), Some("the asymptotic theory takes external roller loads"))).contains("not available here"));
    }
}
