//! `caseStudies()`: the named parameter sets of [`crate::model::case_study::case_studies`], each
//! with what it reproduces of the paper and what it gives up, for a selector and for a user
//! who checks Table 1 as well as one who studies Table 2.
use crate::model::case_study;
use crate::model::Params;
use serde::Serialize;

/// One case study: `{ id, name, reproduces, givesUp, params, service }` (params as
/// `defaultParams()`; `service` null except for a worked case at service conditions).
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Debug, Clone, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct CaseStudy {
    pub id: String,
    pub name: String,
    pub reproduces: String,
    pub gives_up: String,
    pub params: Params,
    pub service: Option<ServiceExcitation>,
}

/// The excitation of a worked case at service conditions, physical and in the model's terms.
#[cfg_attr(test, derive(ts_rs::TS))]
#[derive(Debug, Clone, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct ServiceExcitation {
    /// Force amplitude per roller [kN].
    pub force_kn: f64,
    /// λ = F / f_c.
    pub lambda: f64,
    /// Cable speed [m/s].
    pub speed_ms: f64,
    /// The same in km/h.
    pub speed_kmh: f64,
    /// Interwire distance L_per [m] (`params.lPer`).
    pub l_per: f64,
    /// Ω = 2π V_c t_c / L_per.
    pub omega: f64,
    /// Excitation frequency V_c / L_per [Hz].
    pub freq_hz: f64,
    /// The mode (1-based) whose natural frequency is nearest to Ω (for the views that study one
    /// mode).
    pub nearest_mode: usize,
    /// Every assumed input, with its source or marked as an assumption.
    pub assumptions: Vec<String>,
}

/// Every case study, the default (`joint-fit`) first.
pub fn case_studies() -> Vec<CaseStudy> {
    case_study::case_studies()
        .into_iter()
        .map(|c| {
            let service = c.service.as_ref().and_then(|s| service_excitation(&c.params, s));
            CaseStudy { id: c.id.into(), name: c.name.into(), reproduces: c.reproduces.into(), gives_up: c.gives_up.into(), params: c.params, service }
        })
        .collect()
}

/// λ, Ω and the nearest mode of a worked case (None if its parameters fail, which a test
/// excludes).
fn service_excitation(p: &Params, s: &case_study::ServiceConditions) -> Option<ServiceExcitation> {
    let sys = crate::model::System::new(p).ok()?;
    let lin = crate::model::Linear::new(&sys);
    let m = crate::modal::modal_analysis(&sys, &lin).ok()?;
    let tc = sys.scales.tc;
    let omega = 2.0 * std::f64::consts::PI * s.speed_ms * tc / p.l_per;
    let nearest = (0..m.omega.len()).min_by(|&a, &b| (m.omega[a] - omega).abs().total_cmp(&(m.omega[b] - omega).abs()))?;
    Some(ServiceExcitation {
        force_kn: s.force_kn,
        lambda: s.force_kn * 1e3 / sys.scales.force,
        speed_ms: s.speed_ms,
        speed_kmh: s.speed_ms * 3.6,
        l_per: p.l_per,
        omega,
        freq_hz: s.speed_ms / p.l_per,
        nearest_mode: nearest + 1,
        assumptions: s.assumptions.iter().map(|a| a.to_string()).collect(),
    })
}

#[cfg(test)]
mod tests {
    #[test]
    fn serializes_in_camel_case() {
        let v = serde_json::to_value(super::case_studies()).unwrap();
        assert_eq!(v[0]["id"], "joint-fit");
        assert!(v[1]["givesUp"].is_string());
        assert!(v[1]["params"]["cableTension"].as_f64().unwrap() > 0.0);
        assert!(v[0]["service"].is_null());
    }

    #[test]
    fn the_worked_case_is_at_6_m_s_with_radiating_ends_and_its_sources() {
        let c = super::case_studies().into_iter().find(|c| c.id == "service-6ms").unwrap();
        let s = c.service.unwrap();
        assert_eq!(c.params.cable_ends, crate::model::params::CableEnds::Radiating);
        assert!((s.speed_kmh - 21.6).abs() < 1e-12);
        assert!((s.freq_hz - 6.0 / 0.0751).abs() < 1e-9);
        // λ = F / f_c with f_c = EI / L² of the case
        let fc = c.params.beam_ei / (c.params.beam_length * c.params.beam_length);
        assert!((s.lambda - 1e3 / fc).abs() < 1e-15);
        assert!(s.assumptions.len() >= 5 && s.assumptions.iter().any(|a| a.contains("assumption")));
    }
}
