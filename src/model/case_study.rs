//! The default case study (SPEC §3).
//!
//! Ref. [13] of the paper holds the real data and is not available, so the defaults are
//! *identified*: SI values for an 8-roller compression battery, found by the calibration tool
//! `examples/calibrate.rs` as a joint fit of Table 1 and Table 2 (Levenberg–Marquardt on
//! `crate::calibration::joint_residuals` over the bounds of
//! `crate::calibration::fit_variables_joint` with `--relaxed`: multi-start, then the Pareto
//! ladder `--polish` and basin hopping `--hop`, Table 1 dead band 1.8 %, Table 2 band ×1.73).
//! Residuals: Table 1 within 1.82 % (σ2 = ω3 − 2ω1 = −0.01800); one-mode Γ1..Γ4 (eq. 27) at
//! 1.27, 0.51, 1.75, 0.61 times Table 2 (all softening, stiffness-dominated, the paper's split
//! signs). `cargo run
//! --release --example case_study` prints them; the README lists what the fit gives up
//! (values at their bounds, the 0.30 m pitch of P4–P5, three Fig. 5 signs).
//! [`case_study_recalibrated`] (issue 14) keeps this geometry under the travelling-wave roller
//! load with a fitted L_per and damping: every figure claim of `crate::claims` holds for it
//! (docs/CASE_STUDY.md); the default stays the joint fit because the Fig. 5 signs and the
//! exact-FRC agreement do not.
//! The damping is not from the paper: half the previous release's per-DOF values, chosen
//! (`examples/fig6_damping.rs`) so that the mode-1 FRC at the paper's λ = 8.27e−3 is
//! multistable at Ω = 0.3623 (folds at Ω = 0.3558 and 0.3674), ζ1 = 0.076 %.

use super::params::{Damping, Params};

/// A named parameter set of the paper's battery, with what it reproduces and what it gives up.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseStudy {
    /// Stable identifier (`joint-fit`, `table1-exact`, `recalibrated`).
    pub id: &'static str,
    /// Short name for a selector.
    pub name: &'static str,
    /// What it reproduces of the paper, measured.
    pub reproduces: &'static str,
    /// What it gives up, measured.
    pub gives_up: &'static str,
    pub params: Params,
    /// Service conditions of a worked case (None: a calibration of the paper's case, studied
    /// with the paper's excitation).
    pub service: Option<ServiceConditions>,
}

/// The operating point of a worked case at service conditions (issue 25): a physical force per
/// roller and a cable speed, every assumed input listed with its source or marked as an
/// assumption.
#[derive(Debug, Clone, PartialEq)]
pub struct ServiceConditions {
    /// Force amplitude F per roller [kN] (λ = F / f_c).
    pub force_kn: f64,
    /// Cable speed V_c [m/s] (Ω = 2π V_c t_c / L_per with `params.lPer`).
    pub speed_ms: f64,
    /// Every input beyond the paper's case: what it is and where it comes from.
    pub assumptions: &'static [&'static str],
}

/// The worked case's inputs beyond the joint fit, with their sources (issue 25).
pub const SERVICE_ASSUMPTIONS: &[&str] = &[
    "battery: the joint fit of Tables 1 and 2 (the default case; geometry, masses, stiffnesses identified from the paper, SPEC §3)",
    "cable ends radiating: the rope goes on beyond L1 = L2 = 1 m as a semi-infinite string of the same N0 = 455 kN, ρAc = 11.7 kg/m (SPEC §11); a real line's next support, its sag and its other batteries are not modelled",
    "cable speed 6 m/s (21.6 km/h): a typical service speed of a detachable gondola or chair lift (assumption; the paper's largest speed, 28 km/h, is 7.8 m/s)",
    "travelling-wave roller load with L_per = 75.1 mm, the interwire distance implied by the paper's data (2π·0.028/7.5 L_hb, SPEC §3): at 6 m/s the rollers are excited at 80 Hz",
    "force per roller F = 1 kN: an assumption, no published value exists; it is the order of K_i f_c δ for a rope-profile amplitude δ ≈ 0.1–0.3 mm (3.07 kN/mm at P1, P2, P7, P8 and 15.3 kN/mm at P3–P6; plausible δ 0.01–0.5 mm, README 'Excitation in physical units'), against static roller loads of 13.65 kN",
    "damping: the joint fit's dashpots (ζ 0.07–0.2 % with fixed ends), plus the radiation of the ends",
    "contact bilateral and no end stops (the paper's law): lift-off is reported by the roller loads, not simulated",
];

/// The worked case at service conditions (issue 25): the joint fit with radiating cable ends
/// and the paper's interwire distance; its excitation in [`SERVICE_ASSUMPTIONS`].
pub fn case_study_service() -> Params {
    let mut p = case_study_joint_fit();
    p.cable_ends = super::params::CableEnds::Radiating;
    p.l_per = 0.0751;
    p
}

/// The case studies, the default first. One list: a new calibration is one more entry.
pub fn case_studies() -> Vec<CaseStudy> {
    vec![
        CaseStudy {
            id: "joint-fit",
            name: "Joint fit of Table 1 and Table 2 (default)",
            reproduces: "Table 1 within 1.82 % (σ2 = ω3 − 2ω1 = −0.0180); one-mode Γ1..Γ4 softening and stiffness-dominated at 1.27, 0.51, 1.75, 0.61 times Table 2, with the paper's split signs; Fig. 6 multistable at Ω = 0.3623 (λ = 8.27e−3)",
            gives_up: "Table 1 to 1.8 % instead of exactly; several values at their bounds (the 0.30 m pitch of P4–P5); three Fig. 5 coefficient signs",
            params: case_study(),
            service: None,
        },
        CaseStudy {
            id: "table1-exact",
            name: "Table 1 exact (earlier defaults)",
            reproduces: "Table 1: all eight ω within 1.3e−8 relative (worst ω7, 1.23e−8), σ2 = ω3 − 2ω1 = −0.0180 (symmetric family, contact stiffness ≥ 1e8 N/m)",
            gives_up: "Table 2: the one-mode Γ is hardening (the paper's is softening), the full-basis Γ softening; the damping was set for ζ1 ≈ 0.3 %, not for Fig. 6 at the paper's λ: at λ = 8.27e−3 the exact model has no periodic response connected to rest on the mode-1 window (the force response at Ω = 0.3 folds back 36 times below λ = 4.4e−3, and a time integration from rest runs away within two periods), so its exact responses need λ below 2.5e−3 (the first fold at Ω = 0.3)",
            params: table1_exact(),
            service: None,
        },
        CaseStudy {
            id: "recalibrated",
            name: "Recalibrated to the paper's figures (travelling-wave load)",
            reproduces: "the joint fit's Table 1 (1.8 %) and Table 2 (factor 1.96) under the travelling-wave roller load (L_per = 0.0776 m) with damping ×6.2 (ζ1..ζ4 0.47–0.89 %): Fig. 6 multistable at Ω = 0.3623 (exact model too), Fig. 7b nested fold loci, Fig. 9b a_m/a_n > 10, Fig. 11c λ* = 0.0189 above 8.27e−3, Figs. 11b/12b D, A, C, B inside σ1 ∈ [−0.1, 0.1]",
            gives_up: "the Fig. 5 signs (21 of 24, the joint fit's geometry); the exact FRC within 5 % of eq. (33) on 63 % of the stable range only (eq. 33's detuning below Ω = 0.33); the claims need roller positions within about ±0.2 mm (docs/CASE_STUDY.md)",
            params: case_study_recalibrated(),
            service: None,
        },
        CaseStudy {
            id: "service-6ms",
            name: "Worked case: the joint fit at 6 m/s, radiating cable ends, 1 kN per roller",
            reproduces: "nothing of the paper beyond the joint fit's battery: a service-condition question (is this battery safe from 0 to 6 m/s?) with every assumed input listed under its excitation",
            gives_up: "the paper's figures (radiating ends damp modes 1, 2 and 4 to 5–13 % and move mode 1 from 5.9 to 3.6 Hz); the 1 kN force and the 6 m/s speed are assumptions",
            params: case_study_service(),
            service: Some(ServiceConditions { force_kn: 1.0, speed_ms: 6.0, assumptions: SERVICE_ASSUMPTIONS }),
        },
    ]
}

/// The earlier defaults (commit 0743129, "Case study polished to Table 1 within 1.2e-8"): the best
/// Table-1-only optimum of the calibration tool's multi-start in the symmetric family, contact
/// stiffness ≥ 1e8 N/m; Table 2 not fitted. Damping chosen for ζ1 ≈ 0.3 %.
pub fn table1_exact() -> Params {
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
        static_loads: crate::loads::StaticLoads::default(),
        l_per: 0.0,
        contact: super::params::ContactLaw::Bilateral,
        stops: super::params::Stops::default(),
        cable_ends: super::params::CableEnds::Fixed,
    }
}

impl Default for Params {
    fn default() -> Self {
        case_study()
    }
}

/// The identified case study.
pub fn case_study() -> Params {
    case_study_joint_fit()
}

/// The joint fit of Table 1 and Table 2 with the paper's in-phase roller loads (module doc; the
/// default case study).
pub fn case_study_joint_fit() -> Params {
    Params {
        d_b: [1.4533551073903843; 2],
        h_b: [0.1316694658745918; 2],
        d_a: [0.8341258085635614; 4],
        h_a: [0.14846664952398267, 0.12099215953396043, 0.12099215953396043, 0.14846664952398267],
        d_p: [0.3345644234404018, 0.3345644234404018, 0.4673516211552371, 0.4673516211552371, 0.4673516211552371, 0.4673516211552371, 0.3345644234404018, 0.3345644234404018],
        h_p: [-0.19670637993904486, -0.19670637993904486, -0.23193326305604756, -0.23193326305604756, -0.23193326305604756, -0.23193326305604756, -0.19670637993904486, -0.19670637993904486],
        phi_r: 0.10000042529926989,
        m_p: [79.83603869159376, 72.67185566667655, 72.67185566667655, 72.67185566667655, 72.67185566667655, 72.67185566667655, 72.67185566667655, 79.83603869159376],
        m_a: [8.303360231775207, 16.450470441519975, 16.450470441519975, 8.303360231775207],
        m_b: [459.83484573469525; 2],
        m_tb: 20.000000000017366,
        cable_tension: 455069.89593223954,
        cable_mass: 11.682697641717201,
        span_left: 1.0000005136051178,
        span_right: 1.0000005136051178,
        beam_ei: 64895582.727995016,
        beam_mass: 62.20240391971508,
        beam_length: 3.199995696132275,
        contact_stiffness: [3067735.9971175203, 3067735.9971175203, 15337845.375427267, 15337845.375427267, 15337845.375427267, 15337845.375427267, 3067735.9971175203, 3067735.9971175203],
        damping: Damping { theta_a: [10.0; 4], theta_b: [10.0; 2], theta_c: 10.0, cable: 4.0, beam: 500.0 },
        ne: 20,
        nb: 4,
        static_loads: crate::loads::StaticLoads::default(),
        l_per: 0.0,
        contact: super::params::ContactLaw::Bilateral,
        stops: super::params::Stops::default(),
        cable_ends: super::params::CableEnds::Fixed,
    }
}

/// The recalibrated case study (issue 14): the joint fit's geometry, masses and stiffnesses
/// (so Table 1, Table 2 and the Fig. 5 signs are those of [`case_study_joint_fit`]) under the
/// travelling-wave roller load, with the damping and the load model fitted to the paper's
/// figures by `cargo run --release --example recalibrate` (a grid over L_per within ±5 % of the
/// paper's 0.02346 L_hb and a damping scale ξ within modal damping ratios of 0.2–2 %; every claim
/// of `crate::claims` evaluated on the best of the grid):
/// - L_per = 0.0776 m = 0.02425 L_hb (+3.4 % on the paper's data), which puts |f1| = 0.072 per
///   unit λ on the rocking mode (6× the in-phase loads' 0.0122) and |f3| = 0.096 on mode 3 (14×
///   less than in phase: 1.36), |f2| = 2.24, |f4| = 1.63;
/// - every damping coefficient 6.2 times the joint fit's: ζ1..ζ4 = 0.47 %, 0.63 %, 0.57 %, 0.89 %.
///
/// What holds and what it gives up (`cargo run --release --example claims -- recal exact`,
/// docs/CASE_STUDY.md): Table 1 (1.8 %), Table 2 (factor 1.96), Figs. 6, 7b, 9b, 11b, 11c, 12b
/// hold; the Fig. 5 signs do not (21 of 24, the joint fit's geometry), and the exact FRC agrees
/// with eq. (33) within 5 % on 64 % of the stable range only (the first-order detuning of eq. 33
/// below Ω = 0.33, the method's own error). The exact model is multistable at Ω = 0.3623 too
/// (harmonic balance: folds at 0.35791 and 0.36338). The claims hang on the phases: all figure
/// claims hold for independent roller position errors up to ±0.2 mm (40 of 40 samples), 27 of 40
/// at ±0.5 mm, 20 of 40 at ±1 mm (`examples/claims_tolerance.rs`, `modal_force_range`).
pub fn case_study_recalibrated() -> Params {
    let mut p = case_study_joint_fit();
    p.l_per = 0.0776;
    p.damping = Damping { theta_a: [62.0; 4], theta_b: [62.0; 2], theta_c: 62.0, cable: 24.8, beam: 3100.0 };
    p
}
