//! Frequency-ratio analysis (paper §3, Fig. 3): ratios ω_s/ω_1 and ω_s/ω_2 of the lowest modes,
//! with near-integer ratios 2:1 and 3:1 flagged and their detunings
//! `σ = ω_n − k ω_m` (e.g. σ2 = ω3 − 2ω1 of paper §5.2).

use serde::Serialize;

/// A near-integer frequency ratio between two modes (1-based mode numbers).
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize, PartialEq)]
#[serde(rename_all = "camelCase")]
pub struct Resonance {
    /// Lower mode m.
    pub m: usize,
    /// Higher mode n.
    pub n: usize,
    /// Integer k of the k:1 ratio (2 or 3).
    pub order: u32,
    /// ω_n / ω_m.
    pub ratio: f64,
    /// Detuning σ = ω_n − k ω_m.
    pub detuning: f64,
}

/// Ratios and flagged pairs.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct RatioReport {
    /// ω_s/ω_1 for s = 1..count.
    pub to_first: Vec<f64>,
    /// ω_s/ω_2 for s = 1..count.
    pub to_second: Vec<f64>,
    /// Relative tolerance used for flagging, |ratio/k − 1| ≤ tol.
    pub tolerance: f64,
    /// Flagged pairs with m ∈ {1, 2}.
    pub pairs: Vec<Resonance>,
}

/// Ratios of the lowest `count` frequencies to ω1 and ω2; pairs flagged when
/// |ω_n/ω_m − k| ≤ tol·k for k = 2, 3.
pub fn frequency_ratios(omega: &[f64], count: usize, tol: f64) -> RatioReport {
    let count = count.min(omega.len());
    let to_first = omega[..count].iter().map(|w| w / omega[0]).collect();
    let to_second = if count > 1 { omega[..count].iter().map(|w| w / omega[1]).collect() } else { vec![] };
    let mut pairs = Vec::new();
    for m in 0..count.min(2) {
        for n in m + 1..count {
            let r = omega[n] / omega[m];
            for k in [2u32, 3] {
                if (r / k as f64 - 1.0).abs() <= tol {
                    pairs.push(Resonance { m: m + 1, n: n + 1, order: k, ratio: r, detuning: omega[n] - k as f64 * omega[m] });
                }
            }
        }
    }
    RatioReport { to_first, to_second, tolerance: tol, pairs }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn paper_table1_ratios() {
        // Table 1 of the paper: ω3 ≈ 2ω1 (σ2 = −0.018), ω6, ω7 ≈ 3ω1, ω7 ≈ 2ω2, ω8 ≈ 3ω2 (Fig. 3).
        let w = [0.376, 0.581, 0.734, 0.96, 1.02, 1.109, 1.163, 1.757];
        let r = frequency_ratios(&w, 8, 0.05);
        let has = |m, n, k| r.pairs.iter().any(|p| p.m == m && p.n == n && p.order == k);
        assert!(has(1, 3, 2) && has(1, 6, 3) && has(1, 7, 3) && has(2, 7, 2) && has(2, 8, 3));
        let p13 = r.pairs.iter().find(|p| p.m == 1 && p.n == 3).unwrap();
        assert!((p13.detuning + 0.018).abs() < 1e-12);
    }
}
