//! The discretization of a harmonic balance: the number of harmonics H and, as its own option,
//! the number of AFT time samples N per base period (SPEC §10: contact forces need N ≫ 2H).
//!
//! Rules (Krack & Gross 2019, §3.3): the AFT projection of the product of two signals of
//! degree H is exact for N ≥ 3H + 1 (no aliasing of a quadratic term) and the synthesis–analysis
//! round trip for N ≥ 2H + 1, the least N accepted here; a one-sided (clipped) force has a
//! spectrum decaying only as k⁻² beyond H, so N = 2⁹–2¹⁰ at H = 15–35 is usual (NLvib's
//! unilateral example: H = 21, N = 2¹⁰). Default N = 4H + 4 (the rule of the JS API's
//! `options.samples`, so every existing result is unchanged).

use super::model::HbModel;
use super::residual::Hb;

/// Highest H accepted.
pub const MAX_HARMONICS: usize = 256;
/// Most samples accepted (2¹⁶).
pub const MAX_SAMPLES: usize = 1 << 16;

/// The discretization options (module doc).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct HbOptions {
    /// H (≥ 1).
    pub harmonics: usize,
    /// N per base period (None: [`default_samples`]).
    pub samples: Option<usize>,
}

/// A rejected discretization, naming the option and its rule.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum HbOptionError {
    /// H outside [1, MAX_HARMONICS].
    Harmonics { got: usize },
    /// N below 2H + 1.
    TooFewSamples { got: usize, min: usize },
    /// N above MAX_SAMPLES.
    TooManySamples { got: usize, max: usize },
}

impl std::fmt::Display for HbOptionError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            HbOptionError::Harmonics { got } => write!(f, "harmonics: must be an integer in [1, {MAX_HARMONICS}] (got {got})"),
            HbOptionError::TooFewSamples { got, min } => write!(f, "samples: must be at least 2H + 1 = {min} (got {got})"),
            HbOptionError::TooManySamples { got, max } => write!(f, "samples: must be at most {max} (got {got})"),
        }
    }
}

impl std::error::Error for HbOptionError {}

/// Today's rule N = 4H + 4.
pub fn default_samples(h: usize) -> usize {
    4 * h + 4
}

impl HbOptions {
    /// H harmonics with the default N.
    pub fn harmonics(h: usize) -> Self {
        HbOptions { harmonics: h, samples: None }
    }

    /// H harmonics on N samples.
    pub fn with_samples(h: usize, n: usize) -> Self {
        HbOptions { harmonics: h, samples: Some(n) }
    }

    /// The checked (H, N).
    pub fn resolve(&self) -> Result<(usize, usize), HbOptionError> {
        let h = self.harmonics;
        if !(1..=MAX_HARMONICS).contains(&h) {
            return Err(HbOptionError::Harmonics { got: h });
        }
        let n = self.samples.unwrap_or_else(|| default_samples(h));
        if n < 2 * h + 1 {
            return Err(HbOptionError::TooFewSamples { got: n, min: 2 * h + 1 });
        }
        if n > MAX_SAMPLES {
            return Err(HbOptionError::TooManySamples { got: n, max: MAX_SAMPLES });
        }
        Ok((h, n))
    }

    /// The harmonic balance of `model` with these options and base Ω/ν.
    pub fn build<'m, M: HbModel + ?Sized>(&self, model: &'m M, nu: usize) -> Result<Hb<'m, M>, HbOptionError> {
        let (h, n) = self.resolve()?;
        Ok(Hb::new(model, h, n, nu.max(1)))
    }
}
