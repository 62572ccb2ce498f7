//! Primary resonance of mode m (paper §5.1): modulation equations (31)–(32), the closed-form
//! frequency-response curve (33), stability, and the fold loci (34).
//!
//! With `Ω = ω + ε²σ`, damping at ε² and forcing at ε³, the third-order solvability condition
//! (eq. 30) gives eq. (31): `2iω A' + iω C A + 8ωΓ A²Ā + ½ F0 e^{iσt2} = 0`, where
//! `C = ξ ψᵀ C ψ` (modal damping, scaled by ξ as in Fig. 7), `F0 = λ ψᵀ f0` (modal force) and Γ
//! the full-basis (or one-mode) nonlinearity coefficient. With `A = ½ a e^{iθ}`, `γ = σt2 − θ`
//! (eq. 32): `a' = −½ C a − F/(2ω) sin γ`, `a γ' = (σ − Γa²) a − F/(2ω) cos γ`, with F = |F0|.
//! Fixed points: `sin γ = −Cωa/F`, `cos γ = 2ωa(σ − Γa²)/F`, hence eq. (33)
//! `G(a, σ) = ω²a²/F² [C² + 4(Γa² − σ)²] − 1 = 0`, i.e. on the two sides of the backbone
//! `σ±(a) = Γa² ± ½ sqrt(F²/(ω²a²) − C²)`, for `0 < a ≤ a_max = F/(ωC)`.
//! Jacobian of (32) in (a, γ) at a fixed point: `[[−C/2, −a(σ−Γa²)], [(σ−3Γa²)/a, −C/2]]`;
//! trace −C, determinant `Δ = C²/4 + (σ − Γa²)(σ − 3Γa²)`. A point is stable iff Δ > 0 (and
//! C > 0); Δ = 0 is the fold condition, `3Γ²a⁴ − 4σΓa² + σ² + C²/4 = 0`, i.e. eq. (34)
//! `a_F² = (4σ ± sqrt(4σ² − 3C²))/(6Γ)` (Nayfeh & Mook 1979, §4.1.4).

use serde::Serialize;

/// Data of the modulation equations of one mode.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Copy, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Modulation {
    /// Linear frequency ω_m.
    pub omega: f64,
    /// Effective nonlinearity Γ_m.
    pub gamma: f64,
    /// Modal damping C_m (already scaled by ξ).
    pub damping: f64,
    /// Modal forcing amplitude F = |λ ψᵀ f0|.
    pub force: f64,
}

/// One point of the frequency-response curve.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Copy, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct FrcPoint {
    /// Detuning σ.
    pub sigma: f64,
    /// Modal amplitude a.
    pub a: f64,
    /// Phase γ (rad) of eq. (32).
    pub phase: f64,
    /// Determinant Δ of the Jacobian (stable iff > 0).
    pub det: f64,
    /// Stability.
    pub stable: bool,
}

/// A fold (saddle-node) point on the curve.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Copy, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Fold {
    /// Branch index (0: σ−, left of the backbone; 1: σ+, right of it).
    pub branch: usize,
    /// Index of the nearest sampled point on that branch.
    pub index: usize,
    /// σ and a of the fold (refined).
    pub sigma: f64,
    /// Amplitude.
    pub a: f64,
    /// Residual of eq. (33) at the fold.
    pub residual: f64,
}

impl Modulation {
    /// G(a, σ) of eq. (33), as `s² − 1` with `s = a·sqrt(C² + 4(Γa² − σ)²)/(F/ω)`: no square
    /// of F or a alone (which underflow below 1e−154) and no product of an overflowing ωa/F with
    /// a vanishing factor (NaN at tiny loads).
    pub fn g(&self, a: f64, sigma: f64) -> f64 {
        let (w, c, f, gm) = (self.omega, self.damping, self.force, self.gamma);
        let s = a * c.hypot(2.0 * (gm * a * a - sigma)) / (f / w);
        (s - 1.0) * (s + 1.0)
    }

    /// Largest amplitude of the curve, a_max = F/(ωC) (infinite without damping, or when the
    /// damping is so small that the quotient overflows).
    pub fn a_max(&self) -> f64 {
        if self.damping > 0.0 {
            self.force / (self.omega * self.damping)
        } else {
            f64::INFINITY
        }
    }

    /// σ on branch `b` (0: minus, 1: plus) at amplitude a ≤ a_max.
    pub fn sigma_of(&self, b: usize, a: f64) -> f64 {
        let q = self.force / (self.omega * a);
        let r = (q * q - self.damping * self.damping).max(0.0);
        let s = 0.5 * r.sqrt();
        self.gamma * a * a + if b == 0 { -s } else { s }
    }

    /// `h(a) = a·sqrt(C² + 4(Γa² − σ)²) − F/ω`: eq. (33) as a difference of amplitudes, with the
    /// sign of G(a, σ) and no square of F, so that it stays exact down to the smallest loads.
    fn h(&self, a: f64, sigma: f64) -> f64 {
        a * self.damping.hypot(2.0 * (self.gamma * a * a - sigma)) - self.force / self.omega
    }

    /// Every amplitude a > 0 on the curve at detuning σ, ascending: the positive roots of eq. (33)
    /// (a cubic in u = a², at most three), each bracketed and bisected (at most 700 halvings
    /// per bracket, no eigenvalue iteration). The brackets are 0 < a_lo ≤ … ≤ a_hi, split at the
    /// cubic's turning points, which are the fold amplitudes of eq. (34),
    /// `u = (4σ ± sqrt(4σ² − 3C²))/(6Γ)`; between two of them the cubic is monotone, so each
    /// bracket holds at most one root. Degenerate inputs (no load, no damping, Γ = 0, σ = 0,
    /// denormal magnitudes) need no special case beyond an empty answer for F = 0.
    pub fn amplitudes_at(&self, sigma: f64) -> Vec<f64> {
        let (w, c, f, g) = (self.omega, self.damping, self.force, self.gamma);
        if !(f > 0.0 && f.is_finite() && w > 0.0 && w.is_finite() && c >= 0.0 && c.is_finite() && g.is_finite() && sigma.is_finite()) {
            return vec![];
        }
        let q = f / w;
        // Upper bracket: h(a) ≥ aC − q, and for a ≥ max(sqrt(2|σ|/|Γ|), (q/|Γ|)^⅓) also
        // h(a) ≥ |Γ|a³ − q.
        let mut hi = f64::INFINITY;
        if c > 0.0 {
            hi = q / c;
        }
        if g != 0.0 {
            hi = hi.min((2.0 * sigma.abs() / g.abs()).sqrt().max((q / g.abs()).cbrt()));
        }
        if hi.is_infinite() {
            // C = 0 and Γ = 0: h(a) = 2|σ|a − q
            return if sigma != 0.0 { vec![q / (2.0 * sigma.abs())] } else { vec![] };
        }
        // Lower bracket: h(a) ≤ a (C + 2|σ| + 2|Γ| hi²) − q < 0 below q / (…).
        let lo = q / (c + 2.0 * sigma.abs() + 2.0 * g.abs() * hi * hi) * (1.0 - 1e-12);
        if !(lo > 0.0 && lo.is_finite() && hi.is_finite() && hi >= lo) {
            return vec![];
        }
        let mut cuts = vec![lo];
        if g != 0.0 {
            // turning points of the cubic in u (fold amplitudes), scaled against underflow
            let s = sigma.abs().max(c);
            let (sr, cr) = (sigma / s, c / s);
            let disc = 4.0 * sr * sr - 3.0 * cr * cr;
            if disc >= 0.0 {
                let mut us: Vec<f64> = [-1.0, 1.0].iter().map(|k| s * (4.0 * sr + k * disc.sqrt()) / (6.0 * g)).filter(|u| *u > 0.0).collect();
                us.sort_by(f64::total_cmp);
                for u in us {
                    let a = u.sqrt();
                    if a > lo && a < hi {
                        cuts.push(a);
                    }
                }
            }
        }
        cuts.push(hi);
        let mut roots: Vec<f64> = Vec::new();
        for k in 0..cuts.len() - 1 {
            let (mut a0, mut a1) = (cuts[k], cuts[k + 1]);
            let (h0, h1) = (self.h(a0, sigma), self.h(a1, sigma));
            if h1 == 0.0 {
                roots.push(a1);
                continue;
            }
            if h0 == 0.0 {
                roots.push(a0);
                continue;
            }
            if (h0 < 0.0) == (h1 < 0.0) {
                continue;
            }
            for _ in 0..700 {
                // geometric midpoint while the bracket spans orders of magnitude
                let mid = if a1 > 4.0 * a0 { (a0 * a1).sqrt() } else { 0.5 * (a0 + a1) };
                if !(mid > a0 && mid < a1) {
                    break;
                }
                if (self.h(mid, sigma) < 0.0) == (h0 < 0.0) {
                    a0 = mid;
                } else {
                    a1 = mid;
                }
            }
            roots.push(if self.h(a0, sigma).abs() <= self.h(a1, sigma).abs() { a0 } else { a1 });
        }
        roots.sort_by(f64::total_cmp);
        roots.dedup_by(|x, y| (*x - *y).abs() <= 1e-12 * y.abs());
        roots
    }

    /// Jacobian determinant of eq. (32) at (a, σ).
    pub fn det(&self, a: f64, sigma: f64) -> f64 {
        let g = self.gamma;
        0.25 * self.damping * self.damping + (sigma - g * a * a) * (sigma - 3.0 * g * a * a)
    }

    /// Phase γ at a fixed point: `sin γ = −Cωa/F`, `cos γ = 2ωa(σ − Γa²)/F`; atan2 is
    /// invariant under the common factor ωa/F, which is left out (it overflows at tiny loads).
    pub fn phase(&self, a: f64, sigma: f64) -> f64 {
        (-self.damping).atan2(2.0 * (sigma - self.gamma * a * a))
    }

    fn point(&self, b: usize, a: f64) -> FrcPoint {
        let sigma = self.sigma_of(b, a);
        let det = self.det(a, sigma);
        FrcPoint { sigma, a, phase: self.phase(a, sigma), det, stable: det > 0.0 && self.damping > 0.0 }
    }

    /// The two branches sampled with `n` points each over a ∈ [a_min, a_top], where a_top is
    /// a_max (the peak, where the branches join) or `a_cap` if smaller. Points are spaced
    /// uniformly in a mapped variable that clusters them near the peak.
    pub fn branches(&self, n: usize, a_min: f64, a_cap: f64) -> [Vec<FrcPoint>; 2] {
        let top = self.a_max().min(a_cap);
        let mut out = [Vec::with_capacity(n), Vec::with_capacity(n)];
        for (b, branch) in out.iter_mut().enumerate() {
            for i in 0..n {
                let s = i as f64 / (n - 1) as f64;
                // a = top − (top − a_min)(1 − s)²: dense near the peak.
                let a = top - (top - a_min) * (1.0 - s) * (1.0 - s);
                branch.push(self.point(b, a));
            }
        }
        out
    }

    /// Fold points on both branches: sign changes of Δ along the branch, refined by bisection
    /// in a.
    pub fn folds(&self, branches: &[Vec<FrcPoint>; 2]) -> Vec<Fold> {
        let mut folds = Vec::new();
        for (b, br) in branches.iter().enumerate() {
            for i in 1..br.len() {
                let (p, q) = (br[i - 1], br[i]);
                if (p.det > 0.0) != (q.det > 0.0) {
                    let (mut lo, mut hi) = (p.a, q.a);
                    let f = |a: f64| self.det(a, self.sigma_of(b, a));
                    let flo = f(lo);
                    for _ in 0..200 {
                        let mid = 0.5 * (lo + hi);
                        if (f(mid) > 0.0) == (flo > 0.0) {
                            lo = mid;
                        } else {
                            hi = mid;
                        }
                        if hi - lo <= 1e-15 * hi {
                            break;
                        }
                    }
                    let a = 0.5 * (lo + hi);
                    let sigma = self.sigma_of(b, a);
                    folds.push(Fold { branch: b, index: if (a - p.a).abs() < (a - q.a).abs() { i - 1 } else { i }, sigma, a, residual: self.g(a, sigma) });
                }
            }
        }
        folds
    }

    /// Fold loci of eq. (34) at detuning σ: the real non-negative a_F (0, 1 or 2 values).
    pub fn fold_loci_at(&self, sigma: f64) -> Vec<f64> {
        let c = self.damping;
        let disc = 4.0 * sigma * sigma - 3.0 * c * c;
        if disc < 0.0 || self.gamma == 0.0 {
            return vec![];
        }
        let mut v = Vec::new();
        for sgn in [-1.0, 1.0] {
            let a2 = (4.0 * sigma + sgn * disc.sqrt()) / (6.0 * self.gamma);
            if a2 >= 0.0 {
                v.push(a2.sqrt());
            }
        }
        v
    }
}
