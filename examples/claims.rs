//! The paper-claims table (issue 14, `src/claims.rs`) for a parameter set:
//! `cargo run --release --example claims -- [params.json | joint | recal] [lPer=<m>] [exact] [dump=FILE]`
//! (default: the default case study; `recal`: the recalibrated case).
use roller_battery::claims::paper_claims;
use roller_battery::model::case_study;
use roller_battery::model::Params;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut p: Params = match args.first().map(|s| s.as_str()) {
        Some(f) if f.ends_with(".json") => serde_json::from_str(&std::fs::read_to_string(f).expect("read params")).expect("Params JSON"),
        Some("recal") => case_study::case_study_recalibrated(),
        Some("joint") => case_study::case_study_joint_fit(),
        _ => Params::default(),
    };
    for a in &args {
        if let Some(v) = a.strip_prefix("lPer=") {
            p.l_per = v.parse().expect("lPer");
        }
    }
    if let Some(f) = args.iter().find_map(|a| a.strip_prefix("dump=")) {
        std::fs::write(f, serde_json::to_string_pretty(&p).unwrap()).expect("write dump");
    }
    let exact = args.iter().any(|a| a == "exact");
    let t = std::time::Instant::now();
    let c = paper_claims(&p, exact).expect("claims");
    let dt = t.elapsed().as_secs_f64();
    for c in &c {
        println!("{:12} {:9} {:5} margin {:+.3}  paper: {}\n{:28}ours: {}", c.id, c.figure, if c.holds { "holds" } else { "NOT" }, c.margin, c.paper, "", c.ours);
    }
    println!("{} of {} hold ({:.2} s)", c.iter().filter(|c| c.holds).count(), c.len(), dt);
}
