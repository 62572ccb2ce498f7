//! `paperClaims(params, { exact })`: the paper's claims about its case, evaluated for the given
//! parameters (issue 14; the method and the claims are documented in [`evaluate`], which the
//! crate also exports as `crate::claims`). The claims sit in the API layer because they are
//! judged on the API's own results (primaryResonance, foldLoci, internalResonance,
//! periodicResponse) and quote its messages when a call fails.

pub mod evaluate;

use super::error::ApiError;
use crate::model::Params;
use evaluate::Claim;
use serde::{Deserialize, Serialize};

/// Options of [`paper_claims`].
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct PaperClaimsOptions {
    /// Also the exact-FRC agreement of Fig. 6 (`fig6Exact`: a harmonic-balance FRC of mode 1,
    /// twice — under the roller loads and under `load: "mode"` —, about 0.8 s natively and a few
    /// seconds in wasm); default false.
    #[serde(default)]
    pub exact: bool,
}

/// Result of [`paper_claims`].
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Clone, Debug, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct PaperClaimsResult {
    /// One entry per claim: `{ id, figure, paper, ours, value, margin, holds }`.
    pub claims: Vec<Claim>,
    /// How many hold.
    pub holding: usize,
}

/// `paperClaims(params, { exact })`.
pub fn paper_claims(p: &Params, o: &PaperClaimsOptions) -> Result<PaperClaimsResult, ApiError> {
    let claims = evaluate::paper_claims(p, o.exact)?;
    let holding = claims.iter().filter(|c| c.holds).count();
    Ok(PaperClaimsResult { claims, holding })
}
