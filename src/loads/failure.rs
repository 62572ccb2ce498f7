//! Where a family of responses first fails (issue 13): along a branch ordered by its
//! continuation parameter p (Ω of a frequency response, λ of a force response), the places
//! where the smallest lift-off margin crosses 0 or the largest load ratio crosses 1
//! ([`super::contact::RollerStats`]), located by linear interpolation of the margin (load
//! ratio) between the two neighbouring points: `p* = p_j + (p_{j+1} − p_j) m_j / (m_j − m_{j+1})`.
//! The roller named is the critical one at the first point beyond the crossing.

use super::contact::RollerStats;
use serde::Serialize;

/// What fails.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "camelCase")]
pub enum FailureKind {
    /// The smallest contact force reaches zero (the rope leaves a roller).
    LiftOff,
    /// The largest contact force reaches the allowable roller load.
    Overload,
}

/// One crossing along a branch.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Failure {
    /// Lift-off or overload.
    pub kind: FailureKind,
    /// True where the branch enters the failed region (margin from > 0 to ≤ 0), false where it
    /// leaves it.
    pub entering: bool,
    /// Branch index.
    pub branch: usize,
    /// Index of the first point beyond the crossing (0: the branch starts failed).
    pub index: usize,
    /// The interpolated parameter (Ω or λ).
    pub param: f64,
    /// Roller (1-based) that fails.
    pub roller: usize,
    /// Stability of the point beyond the crossing (null where not known).
    pub stable: Option<bool>,
}

/// Every crossing of one branch with parameter values `param`, per-point stats and stability.
pub fn crossings(branch: usize, param: &[f64], stats: &[RollerStats], stable: &[Option<bool>]) -> Vec<Failure> {
    let n = param.len().min(stats.len());
    let mut out = Vec::new();
    // g > 0: safe; g ≤ 0: failed
    let kinds: [(FailureKind, fn(&RollerStats) -> (f64, usize)); 2] = [
        (FailureKind::LiftOff, |s| (s.min_margin, s.critical_roller)),
        (FailureKind::Overload, |s| (1.0 - s.max_load_ratio, s.most_loaded_roller)),
    ];
    for (kind, g) in kinds {
        for j in 0..n {
            let (gj, roller) = g(&stats[j]);
            let st = stable.get(j).copied().flatten();
            if j == 0 {
                if gj <= 0.0 {
                    out.push(Failure { kind, entering: true, branch, index: 0, param: param[0], roller, stable: st });
                }
                continue;
            }
            let (gp, _) = g(&stats[j - 1]);
            if (gp > 0.0) != (gj > 0.0) && gp.is_finite() && gj.is_finite() {
                let t = if gp != gj { gp / (gp - gj) } else { 0.0 };
                let p = param[j - 1] + (param[j] - param[j - 1]) * t.clamp(0.0, 1.0);
                out.push(Failure { kind, entering: gj <= 0.0, branch, index: j, param: p, roller, stable: st });
            }
        }
    }
    out
}

/// The entering crossing of `kind` at the smallest parameter (the first met when Ω or λ rises).
pub fn first(fails: &[Failure], kind: FailureKind) -> Option<Failure> {
    fails.iter().filter(|f| f.kind == kind && f.entering).min_by(|a, b| a.param.total_cmp(&b.param)).cloned()
}
