//! The default case study (SPEC §3).
//!
//! Ref. [13] of the paper holds the real data and is not available, so the defaults are
//! *identified*: SI values for an 8-roller compression battery, found by the calibration tool
//! `examples/calibrate.rs` as a joint fit of Table 1 and Table 2 (Levenberg–Marquardt on
//! `crate::calibration::joint_residuals` over the bounds of
//! `crate::calibration::fit_variables_joint` with `--relaxed`: multi-start, then the Pareto
//! ladder `--polish` and basin hopping `--hop`, Table 1 dead band 1.8 %, Table 2 band ×1.73).
//! Residuals: Table 1 within 1.81 % (σ2 = ω3 − 2ω1 = −0.01800); one-mode Γ1..Γ4 (eq. 27) at
//! 1.20, 0.51, 1.69, 0.61 times Table 2 (all softening, stiffness-dominated). `cargo run
//! --release --example case_study` prints them; the README lists what the fit gives up
//! (values at their bounds, the 0.30 m pitch of P4–P5, one Table 2 split sign, three Fig. 5 signs).
//! The damping is not from the paper: half the previous release's per-DOF values, chosen
//! (`examples/fig6_damping.rs`) so that the mode-1 FRC at the paper's λ = 8.27e−3 is
//! multistable at Ω = 0.3623 (folds at Ω = 0.3560 and 0.3675), ζ1 = 0.076 %.

use super::params::{Damping, Params};

impl Default for Params {
    fn default() -> Self {
        case_study()
    }
}

/// The identified case study.
pub fn case_study() -> Params {
    Params {
        d_b: [1.455115417650397; 2],
        h_b: [0.13176800052534546; 2],
        d_a: [0.8347856210784084; 4],
        h_a: [0.14856671743608305, 0.1210311847532539, 0.1210311847532539, 0.14856671743608305],
        d_p: [0.3353909536619196, 0.3353909536619196, 0.46844818026844226, 0.46844818026844226, 0.46844818026844226, 0.46844818026844226, 0.3353909536619196, 0.3353909536619196],
        h_p: [-0.1970090217961162, -0.1970090217961162, -0.23302292459376578, -0.23302292459376578, -0.23302292459376578, -0.23302292459376578, -0.1970090217961162, -0.1970090217961162],
        phi_r: 0.10000002403958613,
        m_p: [79.78555718970794, 72.67699558639333, 72.67699558639333, 72.67699558639333, 72.67699558639333, 72.67699558639333, 72.67699558639333, 79.78555718970794],
        m_a: [8.301104109369495, 16.502430578807502, 16.502430578807502, 8.301104109369495],
        m_b: [459.8793369312268; 2],
        m_tb: 20.403055491202934,
        cable_tension: 455139.3961005243,
        cable_mass: 11.999573762252883,
        span_left: 1.0000000434399579,
        span_right: 1.0000000434399579,
        beam_ei: 64901823.37818879,
        beam_mass: 62.329461980564325,
        beam_length: 3.199999628464681,
        contact_stiffness: [3067219.5083822086, 3067219.5083822086, 15335182.924779814, 15335182.924779814, 15335182.924779814, 15335182.924779814, 3067219.5083822086, 3067219.5083822086],
        damping: Damping { theta_a: [10.0; 4], theta_b: [10.0; 2], theta_c: 10.0, cable: 4.0, beam: 500.0 },
        ne: 20,
        nb: 4,
    }
}
