//! Periodicity of an integrated steady state from its stroboscopic Poincaré section (issue 26).
//!
//! For a forcing of period T = 2π/Ω the Poincaré map samples the state once per period,
//! `P_k = x(t_0 + kT)`. A T-periodic steady state is a fixed point, `P_k = P_{k−1}`; a
//! period-m orbit (a subharmonic, e.g. after a period doubling, m = 2) is a fixed point of the
//! m-th iterate, `P_k = P_{k−m}`; a quasi-periodic or chaotic motion (after a Neimark–Sacker
//! point, or the irregular bouncing of a battery that loses the rope) returns to none of them.
//! Measured: the relative differences of the last section from the m-th before it,
//!
//! `d_m = |P_K − P_{K−m}|∞ / max_{t in the last period} |x(t)|∞`,  m = 1 … [`MAX_MULTIPLE`],
//!
//! and the period multiple is the smallest m with `d_m ≤` [`PERIODIC_TOL`] (none: the motion
//! is reported as not periodic, with the d_m). Source: Nayfeh & Balachandran, Applied
//! Nonlinear Dynamics (1995), §7.1 (Poincaré sections of periodically forced systems) and §5.4
//! (period-m orbits as fixed points of the m-th iterate).

use serde::Serialize;

/// Largest period multiple m tested.
pub const MAX_MULTIPLE: usize = 8;

/// Relative Poincaré difference below which a motion counts as (period-m) periodic: 1 % of the
/// largest displacement, the agreement issue 26 asks of the integration and the harmonic
/// balance. A decaying transient still above it at the end of the run counts as not periodic
/// (run longer).
pub const PERIODIC_TOL: f64 = 1e-2;

/// The periodicity verdict of the last sections of a run.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Periodicity {
    /// d_m for m = 1 … (up to [`MAX_MULTIPLE`], fewer when fewer periods were run).
    pub differences: Vec<f64>,
    /// The smallest period multiple m with d_m ≤ [`PERIODIC_TOL`] (1: T-periodic; 2: period
    /// doubled); `None`: not periodic within the sections recorded.
    pub multiple: Option<usize>,
}

impl Periodicity {
    /// A note for the result when the motion is not T-periodic: "not periodic after 500
    /// periods: Poincaré differences 3.0e−1 … (m = 1 … 8)" or "period 2 (T-periodic to 3.2e−4
    /// only)"; `None` when T-periodic.
    pub fn note(&self, periods: usize) -> Option<String> {
        let list = self.differences.iter().map(|d| format!("{d:.1e}")).collect::<Vec<_>>().join(", ");
        match self.multiple {
            Some(1) => None,
            Some(m) => Some(format!(
                "period-{m} response after {periods} periods (a subharmonic of the forcing): Poincaré differences {list} for m = 1 … {}; the amplitudes are those of the last period",
                self.differences.len()
            )),
            None if self.differences.is_empty() => None,
            None => Some(format!(
                "not periodic after {periods} periods: Poincaré differences {list} for m = 1 … {} (above {} of the largest displacement): the amplitudes are those of the last periods of an irregular motion, not a steady state",
                self.differences.len(),
                PERIODIC_TOL
            )),
        }
    }
}

/// Records the last [`MAX_MULTIPLE`] + 1 sections and the largest |x| over the last period.
#[derive(Clone, Debug, Default)]
pub struct PoincareRecorder {
    sections: std::collections::VecDeque<Vec<f64>>,
    scale: f64,
    running: f64,
}

impl PoincareRecorder {
    /// A recorder starting with the section `x` (the state at the start of the first period).
    pub fn new(x: &[f64]) -> Self {
        let mut r = PoincareRecorder::default();
        r.sections.push_back(x.to_vec());
        r
    }

    /// Takes a state inside the current period (for the displacement scale).
    pub fn sample(&mut self, x: &[f64]) {
        self.running = x.iter().fold(self.running, |m, v| m.max(v.abs()));
    }

    /// Ends a period with its last state `x`.
    pub fn section(&mut self, x: &[f64]) {
        self.sample(x);
        self.scale = self.running;
        self.running = 0.0;
        if self.sections.len() == MAX_MULTIPLE + 1 {
            let mut b = self.sections.pop_front().unwrap();
            b.copy_from_slice(x);
            self.sections.push_back(b);
        } else {
            self.sections.push_back(x.to_vec());
        }
    }

    /// The verdict of the sections recorded so far.
    pub fn verdict(&self) -> Periodicity {
        let k = self.sections.len() - 1;
        let last = &self.sections[k];
        let scale = if self.scale > 0.0 { self.scale } else { 1.0 };
        let differences: Vec<f64> = (1..=k).map(|m| last.iter().zip(&self.sections[k - m]).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max) / scale).collect();
        let multiple = differences.iter().position(|&d| d <= PERIODIC_TOL).map(|i| i + 1);
        Periodicity { differences, multiple }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A period-1 signal, a period-2 signal and an incommensurate (quasi-periodic) one.
    #[test]
    fn verdicts_of_known_signals() {
        let run = |f: &dyn Fn(f64) -> f64| {
            let mut r = PoincareRecorder::new(&[f(0.0)]);
            for k in 1..=40 {
                for j in 1..=16 {
                    r.sample(&[f(k as f64 - 1.0 + j as f64 / 16.0)]);
                }
                r.section(&[f(k as f64)]);
            }
            r.verdict()
        };
        let tau = 2.0 * std::f64::consts::PI;
        let p1 = run(&|t| (tau * t + 0.3).cos());
        assert_eq!(p1.multiple, Some(1));
        assert!(p1.differences[0] < 1e-12, "{p1:?}");
        assert_eq!(p1.note(40), None);
        let p2 = run(&|t| (tau * t + 0.3).cos() + 0.2 * (0.5 * tau * t + 0.1).cos());
        assert_eq!(p2.multiple, Some(2), "{p2:?}");
        assert!(p2.differences[0] > 0.1);
        assert!(p2.note(40).unwrap().starts_with("period-2 response after 40 periods"));
        let qp = run(&|t| (tau * t).cos() + 0.3 * (tau * t * 0.5_f64.sqrt() + 0.2).cos());
        assert_eq!(qp.multiple, None, "{qp:?}");
        assert_eq!(qp.differences.len(), MAX_MULTIPLE);
        assert!(qp.note(40).unwrap().starts_with("not periodic after 40 periods: Poincaré differences"));
    }
}
