//! The default case study (SPEC §3).
//!
//! Ref. [13] of the paper holds the real data and is not available, so the defaults are
//! *identified*: plausible SI values for an 8-roller compression battery, found by the
//! calibration tool `examples/calibrate.rs` (Levenberg–Marquardt over the bounds of
//! `crate::calibration::fit_variables`; this set is the best Table-1-only optimum of its
//! multi-start, symmetric family, contact stiffness ≥ 1e8 N/m). Residuals against Table 1:
//! at most 1.2e−8 relative, σ2 = ω3 − 2ω1 = −0.01800; `cargo run --release --example
//! case_study` prints them, and `cargo run --release --example calibrate -- --starts=1 --w2=0`
//! refits Table 1 from these values and moves no parameter by more than 1.3e−4 (relative). Table 2 is not fitted (see the README):
//! the one-mode Γ of this set is hardening, the full-basis Γ softening. The damping is not from
//! the paper: chosen for ζ1 ≈ 0.3 %, which puts the multistability of Fig. 6 at Ω = 0.3623.

use super::params::{Damping, Params};

impl Default for Params {
    fn default() -> Self {
        case_study()
    }
}

/// The identified case study.
pub fn case_study() -> Params {
    Params {
        d_b: [1.131199451012004; 2],
        h_b: [0.24258204305612163; 2],
        d_a: [0.4648393821194194; 4],
        h_a: [0.42112787720406497; 4],
        d_p: [0.18771108573346895; 8],
        h_p: [-0.6574256233830875; 8],
        phi_r: 0.5550929544990097,
        m_p: [10.36200931929736; 8],
        m_a: [103.69261082584082; 4],
        m_b: [19.41364232896816; 2],
        m_tb: 65.3680757462349,
        cable_tension: 290108.4738321597,
        cable_mass: 3.869069824168939,
        span_left: 1.8356505486286367,
        span_right: 1.8356505486286367,
        beam_ei: 208594780.2238918,
        beam_mass: 245.76353179953975,
        beam_length: 2.8805070233156833,
        contact_stiffness: [1413561164.077212; 8],
        damping: Damping { theta_a: [20.0; 4], theta_b: [20.0; 2], theta_c: 20.0, cable: 8.0, beam: 1000.0 },
        ne: 20,
        nb: 4,
    }

}
