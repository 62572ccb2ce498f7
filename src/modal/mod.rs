//! Linear modal analysis (paper §3, eq. 8) and the frequency-ratio analysis of Fig. 3.

pub mod damped;
pub mod damping_fit;
pub mod eigen;
pub mod ratios;

pub use eigen::{generalized_eigen, modal_analysis, Modal, Symmetry};
pub use ratios::{frequency_ratios, RatioReport, Resonance};
