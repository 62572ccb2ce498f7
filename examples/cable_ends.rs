//! The line beyond the battery (issue 25): the modes of the default case with fixed and with
//! radiating cable ends, and with 1 m and 2 m side spans: frequency, span sensitivity
//! S = d ln ω / d ln L, projected damping ζ (its radiation part) and the exact damped ζ.
//!
//! `cargo run --release --example cable_ends [modes]` (default 16 modes)

use roller_battery::api::modal;
use roller_battery::model::params::CableEnds;
use roller_battery::model::Params;

fn main() {
    let count: usize = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(16);
    for (ends, span) in [(CableEnds::Fixed, 1.0), (CableEnds::Fixed, 2.0), (CableEnds::Radiating, 1.0), (CableEnds::Radiating, 2.0)] {
        let mut p = Params::default();
        p.cable_ends = ends;
        p.span_left *= span;
        p.span_right *= span;
        let t = std::time::Instant::now();
        let m = modal(&p).expect("modal");
        let ms = t.elapsed().as_secs_f64() * 1e3;
        println!("{ends:?} ends, side spans ×{span} ({} DOFs, modal() {ms:.1} ms):", m.omega.len());
        println!("  mode   f [Hz]   S=dlnω/dlnL  trunc  ζ proj [%]  ζ rad [%]  ζ exact [%]  f damped [Hz]  particip.");
        for s in 0..count.min(m.omega.len()) {
            let ex = m.damping_ratio_exact[s].map_or("—".to_string(), |z| format!("{:.4}", 100.0 * z));
            let fd = m.freq_hz_damped[s].map_or("—".to_string(), |f| format!("{f:.3}"));
            println!(
                "  {:>4} {:>9.3} {:>11.4} {:>6} {:>11.4} {:>10.4} {:>12} {:>14} {:>10.3}",
                s + 1,
                m.freq_hz[s],
                m.span_sensitivity[s],
                if m.truncation_dependent[s] { "yes" } else { "no" },
                100.0 * m.damping_ratio[s],
                100.0 * m.radiation_damping_ratio[s],
                ex,
                fd,
                m.damped_participation[s]
            );
        }
    }
}
