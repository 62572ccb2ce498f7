//! Events of the engine ([`super::arclength`]): sign changes of the test functions between two
//! consecutive points, refined by the Illinois method (modified regula falsi; Dowell & Jarratt,
//! BIT 11, 1971; Seydel 2010, §5.1 for test functions on a branch).
//!
//! A test τ (the observer's, or the bordered determinant [`super::arclength::TEST_BP`])
//! changing sign between a (τ_a) and b (τ_b ≠ sign) is a special point unless the observer
//! vetoes it. On the step length h' ∈ (0, h) from a, each trial is a corrected point of the
//! curve (`F = 0`, `t_a·(ŷ − ŷ_a) = h'`):
//! `h_m = (h_a τ_b − h_b τ_a)/(τ_b − τ_a)` (bisection if outside the bracket), the bracket end
//! of the same sign moves to h_m, and the value kept at the other end is halved when the same
//! end moved twice in a row (Illinois). It stops at τ = 0, a bracket below `refine_tol[0]·h`,
//! |τ| below `refine_tol[1]·max(|τ_a|, |τ_b|)`, after `refine_iterations` trials or at a trial
//! whose corrector fails (near a branch point the bordered system is singular): the last
//! trial stands for the point. With no trial at all the point is b (or dropped, per
//! [`super::arclength::ArcMethod::unrefined_at_end`]); tests with `refine = false` are
//! reported at b.

use super::problem::{ArcPoint, ArcProblem, ArcSettings, Event, Observer, TEST_BP};
use super::corrector::{Corrected, Scaled};
use nalgebra::DVector;

/// The refined events between a and b (step length h from a), sorted by h.
pub fn detect<P: ArcProblem, O: Clone>(sc: &Scaled<P>, a: &ArcPoint<O>, b: &ArcPoint<O>, h: f64, st: &ArcSettings, obs: &mut dyn Observer<O>) -> Vec<Event<O>> {
    let mut found: Vec<Event<O>> = Vec::new();
    let nt = a.obs.tests.len().min(b.obs.tests.len());
    let tests = (0..nt).map(|k| (k, a.obs.tests[k], b.obs.tests[k])).chain(std::iter::once((TEST_BP, a.det_sign, b.det_sign)));
    for (k, fa, fb) in tests.collect::<Vec<_>>() {
        if !(fa.is_finite() && fb.is_finite()) || fa == 0.0 || fa.signum() == fb.signum() || !obs.crossing(k, a, b) {
            continue;
        }
        let wanted = k == TEST_BP || st.refine.get(k).copied().unwrap_or(true);
        match if wanted { refine(sc, a, h, fa, fb, k, st, obs) } else { None } {
            Some((hm, point)) => found.push(Event { h: hm, test: k, point }),
            None if !wanted || sc.unrefined_at_end => found.push(Event { h, test: k, point: b.clone() }),
            None => {}
        }
    }
    found.sort_by(|x, y| x.h.total_cmp(&y.h));
    found
}

/// Illinois refinement of test k's sign change on the step length from `a` (module doc).
#[allow(clippy::too_many_arguments)]
fn refine<P: ArcProblem, O: Clone>(sc: &Scaled<P>, a: &ArcPoint<O>, h: f64, fa0: f64, fb0: f64, k: usize, st: &ArcSettings, obs: &mut dyn Observer<O>) -> Option<(f64, ArcPoint<O>)> {
    let (mut ha, mut fa, mut hb, mut fb) = (0.0, fa0, h, fb0);
    let mut best: Option<(f64, Corrected, DVector<f64>, f64)> = None;
    let mut side = 0i32;
    for _ in 0..st.refine_iterations {
        let hm = (ha * fb - hb * fa) / (fb - fa);
        let hm = if hm.is_finite() && hm > ha && hm < hb { hm } else { 0.5 * (ha + hb) };
        let Some(c) = sc.correct(&a.yh, &a.t, hm, st) else { break };
        let Some((t, ds)) = sc.tangent(&c.js, &a.t) else { break };
        let y = sc.unscale(&c.yh);
        let fm = if k == TEST_BP { ds } else { obs.observe(&y, &t, Some(k)).tests.get(k).copied().unwrap_or(f64::NAN) };
        if !fm.is_finite() {
            break;
        }
        let done = fm == 0.0 || (hb - ha) <= sc.refine_tol[0] * h.abs().max(1e-300) || fm.abs() <= sc.refine_tol[1] * fa0.abs().max(fb0.abs());
        if fm.signum() == fa.signum() {
            ha = hm;
            fa = fm;
            if side == -1 {
                fb *= 0.5;
            }
            side = -1;
        } else {
            hb = hm;
            fb = fm;
            if side == 1 {
                fa *= 0.5;
            }
            side = 1;
        }
        best = Some((hm, c, t, ds));
        if done {
            break;
        }
    }
    let (hm, c, t, ds) = best?;
    let y = sc.unscale(&c.yh);
    let o = obs.observe(&y, &t, None);
    Some((hm, ArcPoint { y, t, det_sign: ds, iterations: c.iterations, residual: c.residual, obs: o, yh: c.yh }))
}
