//! Where a branch needs the monodromy: stability only where it can change (issue 24).
//!
//! Along a branch the verdict of [`super::stability::Floquet`] changes only where a multiplier
//! crosses the unit circle (Seydel 2010, §7.4; Kuznetsov 2004, §4.1): a real one through +1 (a
//! fold, where the parameter component of the tangent changes sign: the LP test, computed at
//! every point), a real one through −1 (a period doubling: the determinant of the odd-harmonic
//! block, exact and computed wherever a multiplier lies near −1), or a complex pair (a
//! Neimark–Sacker point: only the monodromy sees it). The two monodromy levels (128 and 256
//! steps per period by default) are 85 % of a point's cost, so on an Ω-periodic branch with the
//! PD test on they are computed at a point unless all of these hold:
//! 1. at least two points have been computed, and the last computed one's verdict is decided
//!    at the first two levels (stable or unstable without a refinement: max|ρ| farther from 1
//!    than its error 3|Δ| at 128 and 256 steps);
//! 2. the LP test has the sign it had at the last computed point, and so has the PD test
//!    (checked after the PD test of the point: a change computes the monodromy after all);
//!    and the LP test is more than twice its linear extrapolation from the last two computed
//!    points away from zero (as in rule 4: a fold is not approached between computed points);
//! 3. fewer than `max_skip` points in a row have been skipped;
//! 4. the genuinely complex pairs within 0.05 of the unit circle are as many at the last two
//!    computed points (the partly resolved contact modes further in split and merge from one
//!    point to the next, measured: 20–24 pairs of modulus ≥ 1/2 on the default FRC), and their
//!    distance to the unit circle `d = min |1 − |ρ||` at the last computed point is more than
//!    twice its linear extrapolation to this point: `d > 2 (j + 1) |d − d'| / g`, with `d'` at
//!    the computed point before, `g` the points between the two and `j` the points skipped
//!    since (a pair would have to move twice as fast as it did to reach the circle).
//!
//! Why rules 1 and 2 look ahead of the folds: the multipliers are those of the time-continuous
//! linearization about the harmonic-balance orbit, whose fold lies a little off the harmonic
//! balance's own (the LP test): measured on the default FRC, the two points before the lower
//! fold (LP at Ω = 0.34906) have a complex pair of modulus 0.9925 as their largest multipliers
//! while the point before them has 1.0247 (`examples/fold_verdict_probe.rs`). Their own
//! monodromy is computed, and contradicts their determinant count (one real multiplier beyond
//! +1, which the H = 15 orbits confirm): they are undecided (`super::stability`, "The
//! determinant count"), and an undecided point is never the last computed one of a skip.
//!
//! A skipped point carries the verdict of the last computed point and has no multipliers
//! (`stability_steps` 0); the NS test keeps its last value there. What the rules do not see:
//! a branch point (a real multiplier through +1 without a fold) between computed points; the
//! first computed point after it, at most `max_skip` points later, has the right verdict.
//! Branches without the PD test (subharmonic ones, ν = 2) compute every point (`max_skip` 0).

use super::stability::{Floquet, Verdict};
use nalgebra::Complex;

/// State of the schedule along one branch (module doc).
#[derive(Clone, Debug)]
pub struct Schedule {
    /// Largest number of consecutive points skipped (0: every point computed).
    max_skip: usize,
    /// The last computed point's multipliers.
    last: Option<Floquet>,
    /// LP, PD and NS tests at the last computed point.
    tests: [f64; 3],
    /// (pairs, d) of the last two computed points, latest first.
    pairs: [(usize, f64); 2],
    /// LP test of the computed point before the last.
    lp_before: f64,
    /// Points from the computed point before the last to the last.
    gap: usize,
    /// Points skipped since the last computed one.
    skipped: usize,
    /// Points computed.
    computed: usize,
}

/// Band about the unit circle of the complex pairs rule 4 follows (module doc).
const NEAR: f64 = 0.05;

fn same_sign(a: f64, b: f64) -> bool {
    a.is_finite() && b.is_finite() && a != 0.0 && b != 0.0 && (a > 0.0) == (b > 0.0)
}

impl Schedule {
    /// A schedule skipping at most `max_skip` consecutive points (0: none).
    pub fn new(max_skip: usize) -> Self {
        Schedule { max_skip, last: None, tests: [f64::NAN; 3], pairs: [(0, f64::INFINITY); 2], lp_before: f64::NAN, gap: 1, skipped: 0, computed: 0 }
    }

    /// Whether the monodromy of the next accepted point may be skipped, from its LP test
    /// (rules 1, 3, 4 and the LP half of 2).
    pub fn may_skip(&self, lp: f64) -> bool {
        let Some(last) = &self.last else { return false };
        if self.max_skip == 0 || self.computed < 2 || self.skipped >= self.max_skip || last.verdict() == Verdict::Undecided || last.levels > 2 || !same_sign(lp, self.tests[0]) {
            return false;
        }
        // rules 2 and 4: twice the drift per point since the last computed one must not reach 0
        let ahead = 2.0 * (self.skipped + 1) as f64 / self.gap as f64;
        if !(self.tests[0].abs() > ahead * (self.tests[0] - self.lp_before).abs()) {
            return false;
        }
        let [(n1, d1), (n0, d0)] = self.pairs;
        if n1 != n0 {
            return false;
        }
        if n1 == 0 {
            return true;
        }
        d1.is_finite() && d1 > ahead * (d1 - d0).abs()
    }

    /// Whether the PD test of a point that may be skipped changed sign since the last computed
    /// point (rule 2): then its monodromy is computed.
    pub fn pd_changed(&self, pd: f64) -> bool {
        !(same_sign(pd, self.tests[1]) || pd == self.tests[1])
    }

    /// The last computed point's multipliers (for the PD test's "near −1" at a skipped point).
    pub fn last(&self) -> Option<&Floquet> {
        self.last.as_ref()
    }

    /// Record a computed point: its multipliers, its LP, PD and NS tests, and which
    /// multipliers are genuinely complex pairs (`complex`, applied to those with Im ρ > 0).
    pub fn computed(&mut self, f: &Floquet, tests: [f64; 3], complex: &dyn Fn(&Complex<f64>) -> bool) {
        let pairs: Vec<f64> = f.base.iter().filter(|r| r.im > 0.0 && complex(r)).map(|r| (1.0 - r.norm()).abs()).filter(|d| *d < NEAR).collect();
        let d = pairs.iter().copied().fold(f64::INFINITY, f64::min);
        self.pairs = [(pairs.len(), d), self.pairs[0]];
        self.gap = self.skipped + 1;
        self.skipped = 0;
        self.computed += 1;
        self.lp_before = self.tests[0];
        self.tests = tests;
        self.last = Some(f.clone());
    }

    /// Record a skipped point: the verdict it carries and the NS test it keeps.
    pub fn skipped(&mut self) -> (Verdict, f64) {
        self.skipped += 1;
        (self.last.as_ref().map_or(Verdict::Undecided, |f| f.verdict()), self.tests[2])
    }
}
