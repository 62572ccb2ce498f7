//! The default case study (SPEC §3).
//!
//! Ref. [13] of the paper holds the real data and is not available, so the defaults are
//! *identified*: plausible SI values for an 8-roller compression battery, calibrated by
//! `cargo run --release --example calibrate` (see `examples/calibrate.rs` and the README,
//! section "Case study"). The residuals of the committed values are printed by that tool and by
//! `cargo run --release --example case_study`.

use super::params::{Damping, Params};

impl Default for Params {
    fn default() -> Self {
        case_study()
    }
}

/// The identified case study.
pub fn case_study() -> Params {
    Params {
        d_b: [0.9; 2],
        h_b: [0.2; 2],
        d_a: [0.42; 4],
        h_a: [0.15; 4],
        d_p: [0.2; 8],
        h_p: [-0.35; 8],
        phi_r: 0.2,
        m_p: [25.0; 8],
        m_a: [30.0; 4],
        m_b: [50.0; 2],
        m_tb: 300.0,
        cable_tension: 250e3,
        cable_mass: 6.0,
        span_left: 4.0,
        span_right: 4.0,
        beam_ei: 1e8,
        beam_mass: 180.0,
        beam_length: 2.5,
        contact_stiffness: [5e8; 8],
        damping: Damping { theta_a: [0.0; 4], theta_b: [0.0; 2], theta_c: 0.0, cable: 0.0, beam: 0.0 },
        ne: 20,
        nb: 4,
    }
}
