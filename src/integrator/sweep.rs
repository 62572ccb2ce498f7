//! Frequency sweeps by time integration of the exact equations (paper §5.1, Fig. 6 dots).
//!
//! Protocol of the paper: at each excitation frequency Ω the exact equations (eq. 6) are
//! integrated for `t_max = periods · 2π/Ω` with `Δt = (2π/Ω)/steps_per_period`, and the final
//! state (x, ẋ) is the initial condition at the next Ω; the sweep runs upward, downward or
//! both. Integrator: generalized-α ([`super::GenAlpha`]) with ρ∞ < 1 to damp the unresolved
//! contact and cable modes (SPEC §7).
//!
//! Steady-state measures over the last `measure_periods` periods (an integer number of
//! periods, so the discrete Fourier sums are exact for the harmonics of Ω):
//! - modal amplitude a_m: first-harmonic amplitude of `q_m = ψ_mᵀ M0 x` (the paper's a_m),
//! - P8, A2, B1, C: peak |u·e2| (nondimensional) of the exact positions.
//!
//! - per roller and per hinge over the same window ([`ContactReport`], from the integrator's
//!   [`super::generalized_alpha::EventStats`]): contact fraction, largest separation gap,
//!   largest landing force, lift-offs, end-stop impacts and peak stop moment.
//!
//! - the periodicity of the final motion ([`super::poincare`]): the Poincaré differences of the
//!   last period-end states and a note when the motion is not T-periodic (issue 26: beyond
//!   lift-off the battery with end stops can bounce irregularly; its amplitudes are then not a
//!   steady state and the point says so).
//!
//! A runaway (a balancer beyond [`super::generalized_alpha::RUNAWAY_ANGLE`], issue 26) ends the
//! sweep with [`SweepError::Integration`] carrying [`IntegrationError::Runaway`]: the verdict,
//! never a drawn point.
//!
//! Optional early stop: after each block of `measure_periods` periods the block's a_m is
//! compared with the previous block's; the run at that Ω stops when the relative change is
//! below `early_stop` (e.g. 1e-4) — with `None` the paper protocol (all periods) is used.

use super::generalized_alpha::{GenAlpha, GenAlphaOptions, IntegrationError};
use super::poincare::{Periodicity, PoincareRecorder};
use crate::model::{Linear, System};
use nalgebra::DVector;
use serde::{Deserialize, Serialize};

/// Sweep direction.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Direction {
    /// Increasing Ω.
    Up,
    /// Decreasing Ω.
    Down,
    /// Up, then down from the final state of the up sweep.
    Both,
}

/// Options of a sweep (nondimensional).
#[derive(Clone, Debug)]
pub struct SweepOptions {
    /// Ω range [min, max].
    pub omega: [f64; 2],
    /// Number of frequencies (≥ 1).
    pub n: usize,
    /// Direction.
    pub direction: Direction,
    /// Periods per frequency (paper: 500).
    pub periods: usize,
    /// Steps per period (paper: 40).
    pub steps_per_period: usize,
    /// Load amplitude λ per roller.
    pub lambda: f64,
    /// ρ∞ of generalized-α.
    pub rho_inf: f64,
    /// Periods of the measurement window.
    pub measure_periods: usize,
    /// Early-stop tolerance on the block-to-block change of a_m (None: full protocol).
    pub early_stop: Option<f64>,
    /// Mode (0-based) whose modal amplitude is reported.
    pub mode: usize,
    /// Record the states over the last period at the frequency of the grid nearest to this Ω
    /// (in each direction), e.g. the multistable Ω of Fig. 6e–f; `None`: no frames.
    pub frames_at: Option<f64>,
    /// Number of states recorded over that period (evenly spaced, the last at the end).
    pub frame_samples: usize,
    /// Force the reported mode only: the load is the generalized force
    /// `λ cos Ωt M0 ψ (ψᵀ B(0))` (B(0) = −f0, the roller loads at rest), whose modal components
    /// vanish for every other mode (ΨᵀM0Ψ = I) and equal the roller loads' for this one, instead
    /// of the roller loads
    /// `λ cos Ωt B(x)`: the forcing the single-mode modulation equations (31)–(32) assume. Under
    /// the travelling-wave load ψᵀB(0) is replaced by the modulus of the complex modal force
    /// ([`crate::model::load::ModalForce::effective`]; its phase is a time shift).
    pub modal_load: bool,
}

/// Steady state at one frequency.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct SweepPoint {
    /// Ω.
    pub big_omega: f64,
    /// First-harmonic amplitude of the modal coordinate of the chosen mode.
    pub modal_amplitude: f64,
    /// Peak |u·e2| of P8, A2, B1, C over the window (nondimensional).
    pub p8: f64,
    /// A2.
    pub a2: f64,
    /// B1.
    pub b1: f64,
    /// C.
    pub c: f64,
    /// Periods integrated at this Ω.
    pub periods: usize,
    /// Steps taken at this Ω.
    pub steps: usize,
    /// Newton iterations at this Ω.
    pub newton_iterations: usize,
    /// Half steps taken at this Ω where a full step's Newton iteration failed (0 when every
    /// step converged at Δt).
    pub substeps: usize,
    /// States x (nondimensional, DOF order) over the last period at the frequency nearest to
    /// [`SweepOptions::frames_at`], evenly spaced in time; empty elsewhere. Positions for
    /// drawing: `api::configuration` with `xs` = these states.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub frames: Vec<Vec<f64>>,
    /// Smallest contact deflection Δ_i of each roller over the measurement window
    /// (nondimensional; [`crate::model::System::contact_deflections`], local extremes refined by
    /// a parabola): the contact forces follow as N_i,static + K_i f_c Δ_i
    /// ([`crate::loads::contact`]).
    pub contact_min: [f64; 8],
    /// Largest Δ_i over the window.
    pub contact_max: [f64; 8],
    /// Contact and end-stop events over the window, in physical units ([`ContactReport`]).
    pub events: ContactReport,
    /// Periodicity of the final motion at this Ω from its Poincaré sections (issue 26,
    /// [`super::poincare`]): the relative differences of the last period-end state from the
    /// 1st … 8th before it and the smallest period multiple within 1 %.
    pub periodicity: Periodicity,
    /// Set when the final motion is not T-periodic: "not periodic after 500 periods: Poincaré
    /// differences …" (an irregular motion: its amplitudes are not a steady state) or
    /// "period-2 response …" ([`Periodicity::note`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
}

/// Per roller and per hinge events over a sweep point's measurement window (the last
/// `measure_periods` periods), counted at the step ends and at the located switching instants
/// ([`super::generalized_alpha::EventStats`]). With the bilateral law the same quantities are
/// those of the unclipped force `N_i = N_i,static + K_i f_c Δ_i` (the gap and the lift-offs
/// are then the states the bilateral springs cannot represent).
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct ContactReport {
    /// Fraction of the window each roller P1..P8 is in contact (N_i ≥ 0), in [0, 1].
    pub contact_fraction: [f64; 8],
    /// Largest separation gap of each roller from the rope beyond the unloaded lining [mm]:
    /// the negative part of `N_i,static/k_i + L Δ_i` (`k_i` = contactStiffness), i.e. of the
    /// lining's total compression; 0 while in contact.
    pub max_gap_mm: [f64; 8],
    /// Largest contact force N_i [kN] in the contact phases that began with a landing inside
    /// the window (0: no landing).
    pub landing_force_kn: [f64; 8],
    /// Lift-offs per period of each roller.
    pub liftoffs_per_period: [f64; 8],
    /// End-stop impacts per period of each hinge A1..A4, B1, B2, C.
    pub stop_impacts_per_period: [f64; 7],
    /// Largest end-stop moment of each hinge [kN m] (0: never engaged).
    pub stop_peak_moment_knm: [f64; 7],
}

impl ContactReport {
    /// The report of `e` over `periods` periods on `sys` (physical units).
    pub fn of(sys: &System, e: &super::generalized_alpha::EventStats, periods: usize) -> Self {
        let (l, f) = (sys.scales.length, sys.scales.force);
        let per = periods.max(1) as f64;
        ContactReport {
            contact_fraction: core::array::from_fn(|i| if e.time > 0.0 { (e.contact_time[i] / e.time).clamp(0.0, 1.0) } else { 1.0 }),
            max_gap_mm: e.max_gap.map(|g| g.max(0.0) * l * 1e3),
            landing_force_kn: e.landing_peak.map(|n| n * f * 1e-3),
            liftoffs_per_period: e.liftoffs.map(|c| c as f64 / per),
            stop_impacts_per_period: e.stop_hits.map(|c| c as f64 / per),
            stop_peak_moment_knm: e.stop_peak.map(|m| m * f * l * 1e-3),
        }
    }
}

/// Progress report.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Progress {
    /// Frequencies done so far (all directions).
    pub done: usize,
    /// Total frequencies.
    pub total: usize,
    /// Ω being (or just) integrated.
    pub big_omega: f64,
    /// "up" or "down".
    pub direction: String,
    /// Steps taken at this Ω so far (all of them when `point` is set).
    pub steps_done: usize,
    /// Steps of the full protocol at this Ω (periods × stepsPerPeriod; an early stop ends sooner).
    pub steps_planned: usize,
    /// The point just finished, if any.
    pub point: Option<SweepPoint>,
}

/// Steps between two partial progress reports for a system of `n` DOFs: about 1 ms of work
/// natively (a step costs about 2 µs + n²/2000 µs on the reference machine: 2.2 µs at n = 30,
/// 87 µs at n = 416), 2–3 ms in wasm, so that a cancel is seen within a few ms at any size.
pub fn report_every(n: usize) -> usize {
    let cost = 1.0 + (n * n) as f64 / 4000.0; // in units of ~2 µs
    ((500.0 / cost) as usize).max(1)
}

/// Failure of a sweep.
#[derive(Clone, Debug, PartialEq)]
pub enum SweepError {
    /// Integration failure at Ω.
    Integration { big_omega: f64, error: IntegrationError },
    /// Cancelled by the progress callback.
    Cancelled { done: usize },
}

impl std::fmt::Display for SweepError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SweepError::Integration { big_omega, error } => write!(f, "time sweep stopped at Ω = {}: {error}", crate::text::num(*big_omega)),
            SweepError::Cancelled { done } => write!(f, "time sweep cancelled after {done} frequencies"),
        }
    }
}

/// Result of a sweep.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct SweepResult {
    /// Points of the upward sweep, in the order integrated.
    pub up: Vec<SweepPoint>,
    /// Points of the downward sweep, in the order integrated.
    pub down: Vec<SweepPoint>,
    /// Total steps.
    pub steps: usize,
    /// Total Newton iterations.
    pub newton_iterations: usize,
    /// Iteration-matrix rebuilds.
    pub refreshes: usize,
    /// Half steps after Newton failures, in total.
    pub substeps: usize,
}

/// Run a sweep. `progress` is called after every frequency (with `point`) and every
/// [`report_every`] steps in between (`point: None`, about 1 ms of work); returning `false`
/// cancels, on any call including the last one.
pub fn time_sweep(
    sys: &System,
    lin: &Linear,
    psi: &DVector<f64>,
    o: &SweepOptions,
    progress: &mut dyn FnMut(&Progress) -> bool,
) -> Result<SweepResult, SweepError> {
    let n = sys.n;
    let freqs: Vec<f64> =
        (0..o.n).map(|i| if o.n == 1 { o.omega[0] } else { o.omega[0] + (o.omega[1] - o.omega[0]) * i as f64 / (o.n - 1) as f64 }).collect();
    let mut plan: Vec<(f64, bool)> = Vec::new();
    match o.direction {
        Direction::Up => plan.extend(freqs.iter().map(|&w| (w, true))),
        Direction::Down => plan.extend(freqs.iter().rev().map(|&w| (w, false))),
        Direction::Both => {
            plan.extend(freqs.iter().map(|&w| (w, true)));
            plan.extend(freqs.iter().rev().map(|&w| (w, false)));
        }
    }
    let mpsi = &lin.m * psi;
    // λ M0 ψ (ψᵀ B(0)) = −λ M0 ψ (ψᵀ f0) for `modal_load`: in the residual `r − cos Ωt g` it has
    // the roller loads' component on ψ at rest, with their sign (−λ cos Ωt ψᵀB(0))
    let modal_force: Vec<f64> = if o.modal_load { (&mpsi * (-o.lambda * crate::model::load::modal_force(lin, psi).effective())).iter().copied().collect() } else { vec![] };
    let mut x = vec![0.0; n];
    let mut v = vec![0.0; n];
    let mut res = SweepResult { up: vec![], down: vec![], steps: 0, newton_iterations: 0, refreshes: 0, substeps: 0 };
    let total = plan.len();
    let refp = sys.reference_positions();
    // The grid frequency nearest to frames_at (recorded once per direction).
    let every = report_every(n);
    let frames_w = o.frames_at.map(|wa| freqs.iter().copied().fold(f64::NAN, |b, w| if b.is_nan() || (w - wa).abs() < (b - wa).abs() { w } else { b }));
    for (k, &(w, up)) in plan.iter().enumerate() {
        let period = 2.0 * std::f64::consts::PI / w;
        let h = period / o.steps_per_period as f64;
        let opt = GenAlphaOptions { rho_inf: o.rho_inf, h, tol: 1e-9, atol: 1e-13, max_iter: 30, refresh_after: 5 };
        let mut ig = GenAlpha::new(sys, lin, opt, if o.modal_load { 0.0 } else { o.lambda }, w);
        if o.modal_load {
            ig.extra_load = modal_force.clone();
        }
        ig.set_state(0.0, &x, &v).map_err(|e| SweepError::Integration { big_omega: w, error: e })?;
        let spp = o.steps_per_period;
        let mp = o.measure_periods.max(1).min(o.periods);
        let mut prev_block: Option<f64> = None;
        let mut periods_done = 0;
        let mut last = (0.0, [0.0f64; 4]);
        let mut last_contact = crate::loads::DeflectionRange { min: [0.0; 8], max: [0.0; 8] };
        let mut last_events = ContactReport::default();
        let mut steps_here = 0usize;
        // Ring of the states of the last period, at the recorded frequency only.
        let record = frames_w == Some(w) && o.frame_samples > 0;
        let mut ring: std::collections::VecDeque<Vec<f64>> = std::collections::VecDeque::with_capacity(if record { spp } else { 0 });
        let mut sections = PoincareRecorder::new(&ig.x);
        while periods_done < o.periods {
            let block = mp.min(o.periods - periods_done);
            let measuring = o.early_stop.is_some() || periods_done + block >= o.periods;
            let (mut sc, mut ss) = (0.0, 0.0);
            let mut peak = [0.0f64; 4];
            let mut contact = crate::loads::contact::ExtremeTracker::default();
            ig.events = if measuring { Some(Default::default()) } else { None };
            for _ in 0..block * spp {
                ig.step().map_err(|e| SweepError::Integration { big_omega: w, error: e })?;
                steps_here += 1;
                if steps_here % spp == 0 {
                    sections.section(&ig.x);
                } else {
                    sections.sample(&ig.x);
                }
                if record {
                    // reuse the oldest buffer once the ring is full: no allocation per step
                    let mut b = if ring.len() == spp { ring.pop_front().unwrap() } else { vec![0.0; n] };
                    b.copy_from_slice(&ig.x);
                    ring.push_back(b);
                }
                if steps_here % every == 0 {
                    let pr = Progress { done: k, total, big_omega: w, direction: if up { "up" } else { "down" }.into(), steps_done: steps_here, steps_planned: o.periods * spp, point: None };
                    if !progress(&pr) {
                        return Err(SweepError::Cancelled { done: k });
                    }
                }
                if measuring {
                    let q: f64 = mpsi.iter().zip(&ig.x).map(|(a, b)| a * b).sum();
                    let ph = w * ig.t;
                    sc += q * ph.cos();
                    ss += q * ph.sin();
                    let r = sys.positions(&ig.x);
                    for (j, &i) in [7usize, 9, 12, 14].iter().enumerate() {
                        peak[j] = peak[j].max((r[i][1] - refp[i][1]).abs());
                    }
                    contact.push(&sys.contact_deflections_at(&ig.x, o.lambda, ph));
                }
            }
            periods_done += block;
            if measuring {
                let amp = 2.0 * (sc * sc + ss * ss).sqrt() / (block * spp) as f64;
                last = (amp, peak);
                last_contact = contact.range;
                last_events = ContactReport::of(sys, &ig.events.unwrap_or_default(), block);
                if let (Some(tol), Some(p)) = (o.early_stop, prev_block) {
                    if (amp - p).abs() <= tol * amp.max(1e-300) {
                        break;
                    }
                }
                prev_block = Some(amp);
            }
        }
        let periodicity = sections.verdict();
        // the roller loads act on a released roller too (issue 26): a short warning
        let lifted = sys.unilateral && !sys.profile && !o.modal_load && last_events.liftoffs_per_period.iter().any(|&c| c > 0.0);
        let warn = "the roller loads (lambda) keep acting on a released roller; the rope excites a roller only through its lining (profileMm)";
        let note = match (periodicity.note(periods_done), lifted) {
            (Some(n), true) => Some(format!("{n}; {warn}")),
            (None, true) => Some(warn.to_string()),
            (n, false) => n,
        };
        let point = SweepPoint {
            big_omega: w,
            modal_amplitude: last.0,
            p8: last.1[0],
            a2: last.1[1],
            b1: last.1[2],
            c: last.1[3],
            periods: periods_done,
            steps: ig.stats.steps,
            newton_iterations: ig.stats.iterations,
            substeps: ig.stats.substeps,
            // samples j = 1..=frame_samples at steps round(j·len/samples) of the last period
            frames: if record {
                let (len, m) = (ring.len(), o.frame_samples);
                (1..=m).map(|j| ring[((j * len + m / 2) / m).clamp(1, len) - 1].clone()).collect()
            } else {
                vec![]
            },
            contact_min: last_contact.min,
            contact_max: last_contact.max,
            events: last_events,
            note,
            periodicity,
        };
        res.steps += ig.stats.steps;
        res.newton_iterations += ig.stats.iterations;
        res.refreshes += ig.stats.refreshes;
        res.substeps += ig.stats.substeps;
        x.copy_from_slice(&ig.x);
        v.copy_from_slice(&ig.v);
        let pr = Progress {
            done: k + 1,
            total,
            big_omega: w,
            direction: if up { "up" } else { "down" }.into(),
            steps_done: steps_here,
            steps_planned: o.periods * o.steps_per_period,
            point: Some(point.clone()),
        };
        if up {
            res.up.push(point);
        } else {
            res.down.push(point);
        }
        // a cancel on the last call counts too: the rule is the same on every call
        if !progress(&pr) {
            return Err(SweepError::Cancelled { done: k + 1 });
        }
    }
    Ok(res)
}

impl SweepResult {
    /// The result of two one-direction sweeps run separately (e.g. concurrently): the up points
    /// of `up`, the down points of `down`, counters summed.
    pub fn join(up: SweepResult, down: SweepResult) -> SweepResult {
        SweepResult {
            steps: up.steps + down.steps,
            newton_iterations: up.newton_iterations + down.newton_iterations,
            refreshes: up.refreshes + down.refreshes,
            substeps: up.substeps + down.substeps,
            up: up.up,
            down: down.down,
        }
    }
}

/// Up and down sweeps at the same time on two threads (native builds; in the browser or Node
/// the same is done with two workers, each calling `timeSweep` with one direction). Each sweep
/// starts from rest, so the down sweep begins from rest at Ω_max instead of the up sweep's final
/// state as with [`Direction::Both`]: the up points are those of the serial sweep, the down
/// points those of a [`Direction::Down`] sweep (tested), which differ from the serial sweep's by
/// the decaying transient of that first state. `o.direction` is ignored; no progress is
/// reported.
#[cfg(not(target_arch = "wasm32"))]
pub fn time_sweep_parallel(sys: &System, lin: &Linear, psi: &DVector<f64>, o: &SweepOptions) -> Result<SweepResult, SweepError> {
    let run = |direction| time_sweep(sys, lin, psi, &SweepOptions { direction, ..o.clone() }, &mut |_| true);
    let (up, down) = std::thread::scope(|s| {
        let d = s.spawn(|| run(Direction::Down));
        let u = run(Direction::Up);
        (u, d.join().expect("the down-sweep thread panicked"))
    });
    Ok(SweepResult::join(up?, down?))
}
