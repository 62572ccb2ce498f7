//! `caseStudies()`: the named parameter sets of [`crate::model::case_study::case_studies`], each
//! with what it reproduces of the paper and what it gives up, for a selector and for a user
//! who checks Table 1 as well as one who studies Table 2.
use crate::model::case_study;
use crate::model::Params;
use serde::Serialize;

/// One case study: `{ id, name, reproduces, givesUp, params }` (params as `defaultParams()`).
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Debug, Clone, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct CaseStudy {
    pub id: String,
    pub name: String,
    pub reproduces: String,
    pub gives_up: String,
    pub params: Params,
}

/// Every case study, the default (`joint-fit`) first.
pub fn case_studies() -> Vec<CaseStudy> {
    case_study::case_studies()
        .into_iter()
        .map(|c| CaseStudy { id: c.id.into(), name: c.name.into(), reproduces: c.reproduces.into(), gives_up: c.gives_up.into(), params: c.params })
        .collect()
}

#[cfg(test)]
mod tests {
    #[test]
    fn serializes_in_camel_case() {
        let v = serde_json::to_value(super::case_studies()).unwrap();
        assert_eq!(v[0]["id"], "joint-fit");
        assert!(v[1]["givesUp"].is_string());
        assert!(v[1]["params"]["cableTension"].as_f64().unwrap() > 0.0);
    }
}
