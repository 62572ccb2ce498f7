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
        d_b: [1.133365316683843; 2],
        h_b: [0.24139966068521013; 2],
        d_a: [0.46664424573300467; 4],
        h_a: [0.42046655463127547; 4],
        d_p: [0.18833626850704685; 8],
        h_p: [-0.6561346361749079; 8],
        phi_r: 0.5550652942354495,
        m_p: [10.408599970234691; 8],
        m_a: [103.47610526214902; 4],
        m_b: [19.486373035485308; 2],
        m_tb: 65.35738195167478,
        cable_tension: 289851.1984645028,
        cable_mass: 3.86853229423991,
        span_left: 1.8334931950132884,
        span_right: 1.8334931950132884,
        beam_ei: 208801833.7361926,
        beam_mass: 245.7861848212199,
        beam_length: 2.8803038717333638,
        contact_stiffness: [1413612482.648886; 8],
        damping: Damping { theta_a: [20.0; 4], theta_b: [20.0; 2], theta_c: 20.0, cable: 8.0, beam: 1000.0 },
        ne: 20,
        nb: 4,
    }

}
