//! Contact force of every roller over a response, and the lift-off margin (issue 13).
//!
//! The model's contact law (paper eqs. 1–2): roller i is tied to its cable node by a linear
//! spring of stiffness k_i, compressed by `Δ_i = u_Pi·e2 − w_i` (exact kinematics,
//! [`crate::model::System::contact_deflections`]). About the static state, where it already
//! carries `N_i,static` ([`super::static_loads`]), the rope pushes on roller i with
//!
//! `N_i(t) = N_i,static + k_i L Δ_i(t) = N_i,static + K_i f_c Δ_i(t)` (K_i = k_i L / f_c),
//!
//! so a state's contact forces follow from its Δ alone, and over a response the extremes of N_i
//! are those of Δ_i (k_i > 0). Per roller:
//! - min, max and amplitude (max − min)/2 of N_i;
//! - the lift-off margin `min_t N_i / N_i,static`: 1 at rest, ≤ 0 when the rope leaves the
//!   roller (a state the bilateral springs cannot represent: outside the model);
//! - the load ratio `max_t N_i / N_allow` against the allowable roller load (> 1: overloaded).
//!
//! Extremes of a periodic response sampled at K instants are refined by the parabola through
//! the extreme sample and its two neighbours (as the output peaks of the FRC are), which
//! leaves an error of order (2π/K)⁴ of the amplitude for a harmonic signal.

use crate::model::{Params, System};
use serde::Serialize;

/// The contact law of the eight rollers: static loads, spring constants in N per unit of the
/// nondimensional Δ, and the allowable load.
#[derive(Clone, Debug)]
pub struct ContactLaw {
    /// N_i,static [N].
    pub statics: [f64; 8],
    /// K_i f_c [N]: the force of a unit nondimensional Δ_i.
    pub stiffness: [f64; 8],
    /// Allowable roller load [N].
    pub allowable: f64,
    /// Unilateral contact ([`crate::model::params::ContactLaw`]): the forces are clipped at 0,
    /// `N_i = max(0, N_i,static + K_i f_c Δ_i)` (the margin of a lifted roller is then 0).
    pub unilateral: bool,
}

/// Range of the contact deflections of each roller over a response (nondimensional Δ).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DeflectionRange {
    /// Smallest Δ_i.
    pub min: [f64; 8],
    /// Largest Δ_i.
    pub max: [f64; 8],
}

/// Contact forces of the eight rollers over one response.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct RollerStats {
    /// Smallest N_i over the response [N].
    pub min: [f64; 8],
    /// Largest N_i [N].
    pub max: [f64; 8],
    /// (max − min)/2 [N].
    pub amplitude: [f64; 8],
    /// Lift-off margin min N_i / N_i,static per roller (≤ 0: the rope leaves the roller).
    pub margin: [f64; 8],
    /// max N_i / allowable load per roller (> 1: overloaded).
    pub load_ratio: [f64; 8],
    /// Smallest margin over the rollers.
    pub min_margin: f64,
    /// Roller (1-based, P1..P8) of the smallest margin.
    pub critical_roller: usize,
    /// Largest load ratio over the rollers.
    pub max_load_ratio: f64,
    /// Roller (1-based) of the largest load ratio.
    pub most_loaded_roller: usize,
    /// Some roller's force reaches zero: the state is outside the model (bilateral springs).
    pub lifts_off: bool,
    /// Some roller's force exceeds the allowable load.
    pub overloaded: bool,
}

impl Default for DeflectionRange {
    fn default() -> Self {
        DeflectionRange { min: [f64::INFINITY; 8], max: [f64::NEG_INFINITY; 8] }
    }
}

impl DeflectionRange {
    /// Widens the range by one state's deflections.
    pub fn add(&mut self, d: &[f64; 8]) {
        for i in 0..8 {
            self.min[i] = self.min[i].min(d[i]);
            self.max[i] = self.max[i].max(d[i]);
        }
    }

    /// The range over a set of states x (DOF order).
    pub fn of_states<'a>(sys: &System, xs: impl IntoIterator<Item = &'a [f64]>) -> Self {
        let mut r = DeflectionRange::default();
        for x in xs {
            r.add(&sys.contact_deflections(x));
        }
        r
    }

    /// The range over one period of a periodic motion given by `state(τ)`, τ ∈ [0, 2π),
    /// sampled at `samples` ≥ 8 instants, each extreme refined by a parabola (module doc).
    pub fn of_periodic(sys: &System, samples: usize, state: impl FnMut(f64) -> Vec<f64>) -> Self {
        Self::of_periodic_excited(sys, samples, state, 0.0, 1)
    }

    /// [`Self::of_periodic`] of a motion at load factor `lambda` whose τ is the phase of the base
    /// period Ω/`nu`: under the rope-profile excitation the deflections include the profile
    /// offset at Ωt = ν τ ([`System::contact_deflections_at`]).
    pub fn of_periodic_excited(sys: &System, samples: usize, mut state: impl FnMut(f64) -> Vec<f64>, lambda: f64, nu: usize) -> Self {
        let k = samples.max(8);
        let mut d = vec![[0.0f64; 8]; k];
        for (s, ds) in d.iter_mut().enumerate() {
            let tau = 2.0 * std::f64::consts::PI * s as f64 / k as f64;
            *ds = sys.contact_deflections_at(&state(tau), lambda, nu as f64 * tau);
        }
        let mut r = DeflectionRange::default();
        let mut col = vec![0.0; k];
        for i in 0..8 {
            for s in 0..k {
                col[s] = d[s][i];
            }
            let (lo, hi) = periodic_extremes(&col);
            r.min[i] = lo;
            r.max[i] = hi;
        }
        r
    }
}

/// The top of the parabola through three evenly spaced samples around a largest one y0:
/// `y0 − (y₊ − y₋)² / (8 (y₋ − 2y0 + y₊))` when it opens downwards, else y0 itself.
pub fn parabola_peak(ym: f64, y0: f64, yp: f64) -> f64 {
    let den = ym - 2.0 * y0 + yp;
    if den < 0.0 {
        y0 - 0.125 * (yp - ym) * (yp - ym) / den
    } else {
        y0
    }
}

/// Min and max of a periodic signal sampled evenly over one period, each refined by the
/// parabola through the extreme sample and its neighbours (never beyond a sample's value in
/// the wrong direction).
pub fn periodic_extremes(u: &[f64]) -> (f64, f64) {
    let k = u.len();
    if k < 3 {
        let lo = u.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = u.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        return (lo, hi);
    }
    let refine = |i: usize, sign: f64| -> f64 { sign * parabola_peak(sign * u[(i + k - 1) % k], sign * u[i], sign * u[(i + 1) % k]) };
    let imax = (0..k).fold(0, |b, i| if u[i] > u[b] { i } else { b });
    let imin = (0..k).fold(0, |b, i| if u[i] < u[b] { i } else { b });
    (refine(imin, -1.0), refine(imax, 1.0))
}

/// Largest |u| of a periodic signal sampled evenly over one period (the first of equal ones),
/// refined by [`parabola_peak`] through |u| at it and its two neighbours: the peak displacements
/// of the asymptotic and the harmonic-balance outputs (P8, A2, B1, C).
pub fn periodic_abs_peak(u: &[f64]) -> f64 {
    let k = u.len();
    let (imax, y0) = u.iter().enumerate().fold((0, 0.0f64), |acc, (i, v)| if v.abs() > acc.1 { (i, v.abs()) } else { acc });
    if k < 3 {
        return y0;
    }
    parabola_peak(u[(imax + k - 1) % k].abs(), y0, u[(imax + 1) % k].abs())
}

impl ContactLaw {
    /// The law of the battery `p` (its static loads and allowable load) on the system `sys`
    /// built from it.
    pub fn new(p: &Params, sys: &System) -> Self {
        let statics = p.static_loads.per_roller_loads(p.cable_tension, &p.contact_abscissae());
        let stiffness = sys.contact_k.map(|k| k * sys.scales.force);
        ContactLaw { statics, stiffness, allowable: p.static_loads.allowable_load, unilateral: sys.unilateral }
    }

    /// N_i [N] for contact deflections Δ.
    pub fn forces(&self, d: &[f64; 8]) -> [f64; 8] {
        std::array::from_fn(|i| {
            let n = self.statics[i] + self.stiffness[i] * d[i];
            if self.unilateral {
                n.max(0.0)
            } else {
                n
            }
        })
    }

    /// The contact forces over a response whose deflections span `r`.
    pub fn stats(&self, r: &DeflectionRange) -> RollerStats {
        let min = self.forces(&r.min);
        let max = self.forces(&r.max);
        let amplitude = std::array::from_fn(|i| 0.5 * (max[i] - min[i]));
        let margin: [f64; 8] = std::array::from_fn(|i| min[i] / self.statics[i]);
        let load_ratio: [f64; 8] = std::array::from_fn(|i| max[i] / self.allowable);
        let crit = (0..8).fold(0, |b, i| if margin[i] < margin[b] { i } else { b });
        let most = (0..8).fold(0, |b, i| if load_ratio[i] > load_ratio[b] { i } else { b });
        RollerStats {
            min,
            max,
            amplitude,
            margin,
            load_ratio,
            min_margin: margin[crit],
            critical_roller: crit + 1,
            max_load_ratio: load_ratio[most],
            most_loaded_roller: most + 1,
            lifts_off: margin[crit] <= 0.0,
            overloaded: load_ratio[most] > 1.0,
        }
    }
}

/// Running extremes of the deflections of a time history sampled at equal steps (a time
/// integration): every local extreme is refined by the parabola through it and its two
/// neighbours, as [`periodic_extremes`] does for one period.
#[derive(Clone, Debug, Default)]
pub struct ExtremeTracker {
    prev: [[f64; 8]; 2],
    count: usize,
    /// The range so far.
    pub range: DeflectionRange,
}

impl ExtremeTracker {
    /// Adds the next sample.
    pub fn push(&mut self, d: &[f64; 8]) {
        self.range.add(d);
        if self.count >= 2 {
            for i in 0..8 {
                let (ym, y0, yp) = (self.prev[0][i], self.prev[1][i], d[i]);
                if y0 >= ym && y0 >= yp {
                    self.range.max[i] = self.range.max[i].max(parabola_peak(ym, y0, yp));
                }
                if y0 <= ym && y0 <= yp {
                    self.range.min[i] = self.range.min[i].min(-parabola_peak(-ym, -y0, -yp));
                }
            }
        }
        self.prev[0] = self.prev[1];
        self.prev[1] = *d;
        self.count += 1;
    }
}
