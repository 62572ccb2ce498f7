//! Records the special points of the paper's 2:1 internal-resonance cases (every preset of
//! `internal_resonance_presets()`, Figs. 8–12) and of the default harmonic-balance frequency
//! response (`periodic_response` defaults: mode 1, Ω ∈ [0.30, 0.40]) and three period-doubling
//! thresholds of `instability_tongue` to full precision, as the
//! reference of `tests/engine_regression.rs` (recorded with the two continuation engines that
//! preceded the unified one, issue 21).
//!
//! `cargo run --release --example engine_regression > tests/data/engine_regression.json`

use roller_battery::api::{instability_tongue, internal_resonance, internal_resonance_presets, periodic_response, PeriodicOptions, TongueOptions};
use roller_battery::model::Params;
use serde_json::{json, Value};

fn main() {
    let p = Params::default();
    let mut internal = Vec::new();
    for pr in internal_resonance_presets() {
        let r = internal_resonance(&p, &pr.options).unwrap_or_else(|e| panic!("{}: {e}", pr.id));
        let special: Vec<Value> = r
            .special_points
            .iter()
            .map(|s| json!({ "kind": format!("{:?}", s.kind), "branch": s.branch, "param": s.param, "am": s.am, "an": s.an, "state": r.branches[s.branch].state[s.index] }))
            .collect();
        let branches: Vec<Value> = r.branches.iter().map(|b| json!({ "points": b.param.len(), "steps": b.steps, "stop": format!("{:?}", b.stop) })).collect();
        internal.push(json!({ "id": pr.id, "special": special, "branches": branches }));
    }
    let o = PeriodicOptions { compare: false, convergence: false, ..PeriodicOptions::default() };
    let r = periodic_response(&p, &o, &mut |_| true).expect("default periodic response");
    let special: Vec<Value> = r
        .special_points
        .iter()
        .map(|s| json!({ "kind": format!("{:?}", s.kind), "branch": s.branch, "bigOmega": s.big_omega, "lambda": s.lambda, "amplitude": s.amplitude }))
        .collect();
    let branches: Vec<Value> = r.branches.iter().map(|b| json!({ "points": b.big_omega.len(), "stop": format!("{:?}", b.stop) })).collect();
    // the period-doubling thresholds λ_PD(Ω) of the exact model on three frequencies (the first
    // PD of each force response, refined by the engine's Illinois)
    let to: TongueOptions = serde_json::from_str(r#"{"points": 3, "refine": 0}"#).unwrap();
    let tg = instability_tongue(&p, &to, &mut |_, _| true).expect("tongue");
    let tongue = json!({ "bigOmega": tg.big_omega, "lambda": tg.lambda });
    let out = json!({ "internal": internal, "periodic": { "special": special, "branches": branches }, "tongue": tongue });
    println!("{}", serde_json::to_string_pretty(&out).unwrap());
}
