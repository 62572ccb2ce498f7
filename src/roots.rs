//! The Illinois method (modified regula falsi) for a sign change of a scalar function on a
//! bracket: the switching instants of the time integrator, the piecewise RK4 reference and
//! the harmonic-balance orbits all locate a root of a continuous switching function this way.
//!
//! Regula falsi `c = (a f(b) − b f(a)) / (f(b) − f(a))`, keeping the sub-bracket with the sign
//! change; when the same end is kept twice in a row, the function value at the other end is
//! halved (the Illinois modification), which restores superlinear convergence (order ≈ 1.44)
//! where plain regula falsi stalls at one end (Dowell & Jarratt, BIT 11 (1971) 168). A
//! secant point outside the open bracket (or not finite) is replaced by the midpoint, so the
//! bracket always shrinks.

/// The bracket at the end of [`illinois`]: `f(a)` and `f(b)` (as the method keeps them,
/// possibly halved) of opposite signs, and the last point evaluated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bracket {
    pub a: f64,
    pub fa: f64,
    pub b: f64,
    pub fb: f64,
    /// The last point at which `f` was evaluated (`(a + b)/2` if none was).
    pub last: f64,
    /// Stopped at an exact zero or on `x_tol` (not on equal end values or the cap).
    pub converged: bool,
}

/// Illinois on `[a, b]` (either order) with `f(a) = fa`, `f(b) = fb` of opposite signs:
/// stops at an exact zero, when the bracket is not wider than `x_tol` (tested before and after
/// each update) or after `max_iter` evaluations.
pub fn illinois(mut f: impl FnMut(f64) -> f64, a: f64, b: f64, fa: f64, fb: f64, x_tol: f64, max_iter: usize) -> Bracket {
    let mut br = Bracket { a, fa, b, fb, last: 0.5 * (a + b), converged: false };
    let mut side = 0i32;
    for _ in 0..max_iter {
        let Bracket { a, fa, b, fb, .. } = br;
        if fa == fb {
            break;
        }
        let c = (a * fb - b * fa) / (fb - fa);
        let c = if c > a.min(b) && c < a.max(b) { c } else { 0.5 * (a + b) };
        let fc = f(c);
        br.last = c;
        if fc == 0.0 || (b - a).abs() <= x_tol {
            br.converged = true;
            break;
        }
        if (fc > 0.0) == (fb > 0.0) {
            br.b = c;
            br.fb = fc;
            if side == -1 {
                br.fa *= 0.5;
            }
            side = -1;
        } else {
            br.a = c;
            br.fa = fc;
            if side == 1 {
                br.fb *= 0.5;
            }
            side = 1;
        }
        if (br.b - br.a).abs() <= x_tol {
            br.converged = true;
            break;
        }
    }
    br
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_a_root_superlinearly_and_keeps_the_bracket() {
        let mut calls = 0;
        let br = illinois(
            |x| {
                calls += 1;
                x * x * x - 2.0
            },
            0.0,
            2.0,
            -2.0,
            6.0,
            1e-14,
            100,
        );
        assert!((br.last - 2f64.cbrt()).abs() < 1e-13, "{br:?}");
        assert!(br.fa * br.fb <= 0.0 && br.a.min(br.b) <= 2f64.cbrt() + 1e-14 && br.a.max(br.b) >= 2f64.cbrt() - 1e-14);
        // plain regula falsi needs hundreds here; Illinois a few dozen at most
        assert!(calls < 30, "{calls} evaluations");
    }

    #[test]
    fn a_reversed_bracket_and_a_cap() {
        let br = illinois(|x| x - 0.25, 1.0, 0.0, 0.75, -0.25, 0.0, 3);
        assert!((br.last - 0.25).abs() < 1e-12, "{br:?}");
        let mut calls = 0;
        illinois(
            |x| {
                calls += 1;
                (x - 0.3).signum()
            },
            0.0,
            1.0,
            -1.0,
            1.0,
            0.0,
            7,
        );
        assert_eq!(calls, 7);
    }
}
