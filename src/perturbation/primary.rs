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
    /// G(a, σ) of eq. (33).
    pub fn g(&self, a: f64, sigma: f64) -> f64 {
        let (w, c, f, gm) = (self.omega, self.damping, self.force, self.gamma);
        w * w * a * a / (f * f) * (c * c + 4.0 * (gm * a * a - sigma).powi(2)) - 1.0
    }

    /// Largest amplitude of the curve, a_max = F/(ωC) (infinite without damping).
    pub fn a_max(&self) -> f64 {
        if self.damping > 0.0 {
            self.force / (self.omega * self.damping)
        } else {
            f64::INFINITY
        }
    }

    /// σ on branch `b` (0: minus, 1: plus) at amplitude a ≤ a_max.
    pub fn sigma_of(&self, b: usize, a: f64) -> f64 {
        let r = (self.force * self.force / (self.omega * self.omega * a * a) - self.damping * self.damping).max(0.0);
        let s = 0.5 * r.sqrt();
        self.gamma * a * a + if b == 0 { -s } else { s }
    }

    /// Every amplitude a > 0 on the curve at detuning σ: the positive real roots u = a² of the
    /// cubic form of eq. (33), `4ω²Γ² u³ − 8ω²Γσ u² + ω²(C² + 4σ²) u − F² = 0` (companion-matrix
    /// eigenvalues, polished by Newton), ascending.
    pub fn amplitudes_at(&self, sigma: f64) -> Vec<f64> {
        let (w, c, f, g) = (self.omega, self.damping, self.force, self.gamma);
        let (c3, c2, c1, c0) = (4.0 * w * w * g * g, -8.0 * w * w * g * sigma, w * w * (c * c + 4.0 * sigma * sigma), -f * f);
        let poly = |u: f64| ((c3 * u + c2) * u + c1) * u + c0;
        let dpoly = |u: f64| (3.0 * c3 * u + 2.0 * c2) * u + c1;
        let mut roots: Vec<f64> = Vec::new();
        if c3 == 0.0 {
            if c1 > 0.0 {
                roots.push(-c0 / c1);
            }
        } else {
            let comp = nalgebra::Matrix3::new(-c2 / c3, -c1 / c3, -c0 / c3, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0);
            for z in comp.complex_eigenvalues().iter() {
                if z.im.abs() <= 1e-7 * (1.0 + z.re.abs()) && z.re > 0.0 {
                    let mut u = z.re;
                    for _ in 0..20 {
                        let d = dpoly(u);
                        if d == 0.0 {
                            break;
                        }
                        let du = poly(u) / d;
                        u -= du;
                        if du.abs() <= 1e-15 * u.abs() {
                            break;
                        }
                    }
                    if u > 0.0 && poly(u).abs() <= 1e-8 * (c0.abs() + c1.abs() * u) {
                        roots.push(u);
                    }
                }
            }
        }
        let mut a: Vec<f64> = roots.into_iter().map(f64::sqrt).collect();
        a.sort_by(|x, y| x.partial_cmp(y).unwrap());
        a.dedup_by(|x, y| (*x - *y).abs() <= 1e-9 * y.abs());
        a
    }

    /// Jacobian determinant of eq. (32) at (a, σ).
    pub fn det(&self, a: f64, sigma: f64) -> f64 {
        let g = self.gamma;
        0.25 * self.damping * self.damping + (sigma - g * a * a) * (sigma - 3.0 * g * a * a)
    }

    /// Phase γ at a fixed point.
    pub fn phase(&self, a: f64, sigma: f64) -> f64 {
        let s = -self.damping * self.omega * a / self.force;
        let c = 2.0 * self.omega * a * (sigma - self.gamma * a * a) / self.force;
        s.atan2(c)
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
