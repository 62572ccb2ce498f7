//! End-stop engagement of a periodic solution from its time samples (issue 26): per hinge the
//! impacts per period, the peak stop moment and the largest angle.
//!
//! With the full coefficients x = [x_0, a_1, b_1, …, a_H, b_H] (DOF order) of a solution with
//! fundamental frequency ω (ω = Ω/ν), the balancer angle θ_k and its rate are
//!
//! `θ_k(τ) = x_0,k + Σ_j (a_j,k cos jτ + b_j,k sin jτ)`,
//! `θ̇_k(τ) = ω Σ_j j (−a_j,k sin jτ + b_j,k cos jτ)`,  τ = ωt,
//!
//! sampled at N equally spaced τ over the period. The stop law is the model's
//! ([`crate::model::system`]): a moment `k_s (|θ_k| − θ_s) + c_s θ̇_k sgn θ_k` while
//! |θ_k| > θ_s. An impact is an engagement, a sample pair (cyclically: the period closes) with
//! |θ_k| ≤ θ_s before and > θ_s after; the peak moment is the largest sampled stop moment. The
//! samples resolve an engagement shorter than the sample spacing only if it straddles a sample
//! (the same sampling as the harmonic balance's AFT, whose clipped forces see no more).

use crate::model::system::N_ANGLES;
use crate::model::System;

/// End-stop engagement of a periodic solution (nondimensional moments, by f_c L_hb).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StopEvents {
    /// Engagements per period of each hinge A1..A4, B1, B2, C.
    pub impacts: [usize; N_ANGLES],
    /// Largest stop moment of each hinge over the period (0: never engaged).
    pub peak_moment: [f64; N_ANGLES],
    /// Largest |θ_k| over the period [rad].
    pub max_angle: [f64; N_ANGLES],
}

/// The stop events of the solution with full coefficients `x` (H harmonics `h` of ω =
/// `omega_fund`) on `sys` from `samples` samples per period (≥ 2; module doc).
pub fn stop_events(sys: &System, h: usize, x: &[f64], omega_fund: f64, samples: usize) -> StopEvents {
    let n = sys.n;
    let m = samples.max(2);
    let mut ev = StopEvents::default();
    let mut th = vec![[0.0f64; N_ANGLES]; m];
    let mut rate = vec![[0.0f64; N_ANGLES]; m];
    for s in 0..m {
        let tau = std::f64::consts::TAU * s as f64 / m as f64;
        for k in 0..N_ANGLES {
            th[s][k] = x[k];
        }
        for j in 1..=h {
            let (sn, cs) = (j as f64 * tau).sin_cos();
            for k in 0..N_ANGLES {
                let (a, b) = (x[(2 * j - 1) * n + k], x[2 * j * n + k]);
                th[s][k] += a * cs + b * sn;
                rate[s][k] += omega_fund * j as f64 * (-a * sn + b * cs);
            }
        }
    }
    for k in 0..N_ANGLES {
        for s in 0..m {
            let g = th[s][k].abs();
            ev.max_angle[k] = ev.max_angle[k].max(g);
            if !sys.stops_on {
                continue;
            }
            let over = g - sys.stop_angle[k];
            let before = th[(s + m - 1) % m][k].abs() - sys.stop_angle[k];
            if before <= 0.0 && over > 0.0 {
                ev.impacts[k] += 1;
            }
            if over > 0.0 {
                let mom = sys.stop_k[k] * over + sys.stop_c[k] * rate[s][k] * th[s][k].signum();
                ev.peak_moment[k] = ev.peak_moment[k].max(mom);
            }
        }
    }
    ev
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::params::Stops;
    use crate::model::Params;

    /// A single harmonic θ_A1 = A cos τ beyond a stop θ_s: two impacts per period (one per
    /// side), the peak moment k_s (A − θ_s), the largest angle A; nothing without stops.
    #[test]
    fn one_harmonic_against_the_closed_form() {
        let p = Params { stops: Stops::on(), ..Params::default() };
        let sys = System::new(&p).unwrap();
        let n = sys.n;
        let amp = 2.0 * sys.stop_angle[0];
        let mut x = vec![0.0; 3 * n];
        x[n] = amp; // a_1 of θ_A1
        let ev = stop_events(&sys, 1, &x, 0.35, 512);
        assert_eq!(ev.impacts[0], 2);
        assert!((ev.peak_moment[0] - sys.stop_k[0] * (amp - sys.stop_angle[0])).abs() <= 1e-12 * sys.stop_k[0] * amp);
        assert!((ev.max_angle[0] - amp).abs() < 1e-15);
        assert!(ev.impacts[1..].iter().all(|&c| c == 0));
        let off = System::new(&Params::default()).unwrap();
        let e0 = stop_events(&off, 1, &x, 0.35, 512);
        assert_eq!(e0.impacts, [0; N_ANGLES]);
        assert_eq!(e0.peak_moment, [0.0; N_ANGLES]);
        assert!((e0.max_angle[0] - amp).abs() < 1e-15);
    }
}
