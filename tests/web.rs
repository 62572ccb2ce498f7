//! Headless tests of the JS API (SPEC §5) through the wasm bindings: `wasm-pack test --node`.
#![cfg(target_arch = "wasm32")]

use js_sys::{Array, Float64Array, Object, Reflect};
use roller_battery::model::Params;
use roller_battery::wasm::{backbone, case_studies, fit_damping, configuration, default_params, roller_loads, fold_loci, init, internal_resonance, internal_resonance_presets, instability_tongue, modal, modal_forces, nonlinearity, paper_claims, periodic_response, primary_configurations, primary_resonance, time_sweep};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use wasm_bindgen_test::*;

/// Paper Table 1, ω1..ω8 (nondimensional).
const TABLE1: [f64; 8] = [0.376, 0.581, 0.734, 0.96, 1.02, 1.109, 1.163, 1.757];

fn get(v: &JsValue, key: &str) -> JsValue {
    Reflect::get(v, &JsValue::from_str(key)).expect("Reflect.get")
}

fn set(v: &JsValue, key: &str, value: JsValue) {
    assert!(Reflect::set(v, &JsValue::from_str(key), &value).expect("Reflect.set"));
}

fn numbers(v: &JsValue) -> Vec<f64> {
    Array::from(v)
        .iter()
        .map(|x| x.as_f64().expect("number"))
        .collect()
}

/// The message of the Error thrown by a binding (panics if the call succeeded).
fn error_message(r: Result<JsValue, JsError>) -> String {
    let e: JsValue = match r {
        Ok(_) => panic!("expected an error"),
        Err(e) => e.into(),
    };
    let e = e.dyn_into::<js_sys::Error>().expect("a JS Error");
    String::from(e.message())
}

fn defaults() -> JsValue {
    default_params().expect("defaultParams")
}

#[wasm_bindgen_test]
fn init_twice_is_fine() {
    init();
    init();
    assert!(modal(defaults()).is_ok());
}

#[wasm_bindgen_test]
fn default_params_round_trip() {
    let js = defaults();
    assert!(js.is_object() && !Array::is_array(&js));
    assert!(
        !js.is_instance_of::<js_sys::Map>(),
        "plain object, not a Map"
    );
    assert_eq!(get(&js, "ne").as_f64(), Some(20.0));
    assert_eq!(get(&js, "nb").as_f64(), Some(4.0));
    assert!(get(&js, "cableTension").as_f64().unwrap() > 0.0);
    assert!(Array::is_array(&get(&js, "mP")));
    assert!(get(&get(&js, "damping"), "thetaA").is_object());
    let back: Params = serde_wasm_bindgen::from_value(js.clone()).expect("deserialize");
    assert_eq!(back, Params::default());
    // Through JSON too (what a user storing parameters would do).
    let json = js_sys::JSON::stringify(&js).unwrap();
    let parsed = js_sys::JSON::parse(&String::from(json)).unwrap();
    assert!(modal(parsed).is_ok());
}

#[wasm_bindgen_test]
fn case_studies_list_the_default_first_and_each_runs() {
    let cs = case_studies().expect("caseStudies");
    assert!(Array::is_array(&cs));
    let cs = Array::from(&cs);
    assert!(cs.length() >= 2);
    let first = cs.get(0);
    assert_eq!(get(&first, "id").as_string().as_deref(), Some("joint-fit"));
    // the default's params are defaultParams()
    let a = String::from(js_sys::JSON::stringify(&get(&first, "params")).unwrap());
    let b = String::from(js_sys::JSON::stringify(&defaults()).unwrap());
    assert_eq!(a, b);
    let mut ids = vec![];
    for c in cs.iter() {
        for k in ["id", "name", "reproduces", "givesUp"] {
            assert!(get(&c, k).as_string().is_some_and(|s| !s.is_empty()), "{k}");
        }
        ids.push(get(&c, "id").as_string().unwrap());
        let m = modal(get(&c, "params")).expect("modal of a case study");
        assert!(get(&m, "omega").is_object());
    }
    assert!(ids.iter().any(|i| i == "table1-exact"));
    // the Table-1-exact set gives ω1 = 0.376 to 1e-7
    let t1 = &cs.iter().find(|c| get(c, "id").as_string().as_deref() == Some("table1-exact")).unwrap();
    let w1 = numbers(&get(&modal(get(t1, "params")).unwrap(), "omega"))[0];
    assert!((w1 / 0.376 - 1.0).abs() < 1e-7, "omega1 = {w1}");
}

#[wasm_bindgen_test]
fn modal_default_structure() {
    let r = modal(defaults()).expect("modal(defaultParams())");
    let omega = numbers(&get(&r, "omega"));
    assert_eq!(omega.len(), 30, "7 + (ne-1) + nb = 7 + 19 + 4");
    assert!(omega[0] > 0.0);
    assert!(
        omega.windows(2).all(|w| w[0] <= w[1]),
        "omega ascending: {omega:?}"
    );
    let hz = numbers(&get(&r, "freqHz"));
    assert_eq!(hz.len(), 30);
    let tc = get(&r, "tc").as_f64().unwrap();
    assert!(tc > 0.0 && tc.is_finite());
    assert!((hz[0] - omega[0] / (2.0 * std::f64::consts::PI * tc)).abs() <= 1e-9 * hz[0]);
    let dofs: Vec<String> = Array::from(&get(&r, "dofs"))
        .iter()
        .map(|d| d.as_string().unwrap())
        .collect();
    assert_eq!(dofs.len(), 30);
    assert_eq!(dofs[0], "θA1");
    assert_eq!(dofs[6], "θC");
    assert_eq!(dofs[7], "p2");
    assert_eq!(dofs[29], "q4");
    let shapes = get(&r, "shapes");
    assert!(Array::is_array(&shapes));
    let shapes = Array::from(&shapes);
    assert_eq!(shapes.length(), 30);
    for s in shapes.iter() {
        let f = s
            .dyn_into::<Float64Array>()
            .expect("shapes[s] is a Float64Array");
        assert_eq!(f.length(), 30);
        assert!(f.to_vec().iter().all(|x| x.is_finite()));
    }
    let ratios = get(&r, "ratios");
    assert!(ratios.is_object() && !ratios.is_instance_of::<js_sys::Map>());
    assert!(Array::is_array(&get(&ratios, "toFirst")));
    assert!(Array::is_array(&get(&ratios, "pairs")));
    assert_eq!(Array::from(&get(&r, "symmetry")).length(), 30);
}

/// Acceptance criterion (issue 3, joint fit): the default case study reproduces Table 1 within 2 %.
#[wasm_bindgen_test]
fn modal_default_matches_table1() {
    let r = modal(defaults()).unwrap();
    let omega = numbers(&get(&r, "omega"));
    let errs: Vec<f64> = TABLE1
        .iter()
        .zip(&omega)
        .map(|(t, w)| (w - t) / t)
        .collect();
    assert!(
        errs.iter().all(|e| e.abs() <= 0.02),
        "omega[0..8] = {:?}, relative errors vs Table 1 = {:?}",
        &omega[..8],
        errs
    );
}

#[wasm_bindgen_test]
fn negative_cable_tension_is_rejected() {
    let p = defaults();
    set(&p, "cableTension", JsValue::from_f64(-1.0));
    let msg = error_message(modal(p));
    assert!(msg.contains("cableTension"), "{msg}");
    assert!(msg.starts_with("params"), "{msg}");
}

#[wasm_bindgen_test]
fn unknown_field_is_rejected() {
    let p = defaults();
    set(&p, "cableTensionn", JsValue::from_f64(1.0));
    let msg = error_message(modal(p));
    assert!(msg.starts_with("params"), "{msg}");
    assert!(msg.contains("cableTensionn"), "{msg}");

    let p = defaults();
    set(&get(&p, "damping"), "bogus", JsValue::from_f64(1.0));
    let msg = error_message(modal(p));
    assert!(msg.contains("damping.bogus"), "{msg}");
}

#[wasm_bindgen_test]
fn nan_is_rejected_naming_the_field() {
    let p = defaults();
    set(&p, "cableTension", JsValue::from_f64(f64::NAN));
    let msg = error_message(modal(p));
    assert!(msg.contains("cableTension"), "{msg}");

    let p = defaults();
    Reflect::set_u32(&get(&p, "hP"), 3, &JsValue::from_f64(f64::NAN)).unwrap();
    let msg = error_message(modal(p));
    assert!(msg.contains("hP[3]"), "{msg}");

    let p = defaults();
    set(&p, "ne", JsValue::from_f64(f64::NAN));
    let msg = error_message(modal(p));
    assert!(msg.starts_with("params.ne"), "{msg}");
}

#[wasm_bindgen_test]
fn malformed_input_names_the_field() {
    // Wrong type.
    let p = defaults();
    set(&p, "beamEi", JsValue::from_str("1e8"));
    let msg = error_message(modal(p));
    assert!(msg.starts_with("params.beamEi"), "{msg}");

    // Wrong type inside a nested object / array element.
    let p = defaults();
    Reflect::set_u32(&get(&get(&p, "damping"), "thetaB"), 1, &JsValue::NULL).unwrap();
    let msg = error_message(modal(p));
    assert!(msg.starts_with("params.damping.thetaB[1]"), "{msg}");

    // Missing field.
    let p = defaults();
    Reflect::delete_property(p.unchecked_ref::<Object>(), &JsValue::from_str("spanLeft")).unwrap();
    let msg = error_message(modal(p));
    assert!(msg.starts_with("params.spanLeft"), "{msg}");

    // Wrong array length (serde_wasm_bindgen alone would ignore extra elements).
    let p = defaults();
    get(&p, "mP")
        .unchecked_into::<Array>()
        .push(&JsValue::from_f64(1.0));
    let msg = error_message(modal(p));
    assert!(msg.starts_with("params.mP"), "{msg}");

    // Not an object at all.
    for bad in [
        JsValue::UNDEFINED,
        JsValue::NULL,
        JsValue::from_f64(3.0),
        Array::new().into(),
    ] {
        let msg = error_message(modal(bad));
        assert!(msg.starts_with("params"), "{msg}");
    }
}

fn obj(pairs: &[(&str, JsValue)]) -> JsValue {
    let o = Object::new();
    for (k, v) in pairs {
        set(&o, k, v.clone());
    }
    o.into()
}

/// Eq. (27) recomputed in the test from the returned coefficients.
fn eq27(c: &JsValue, w: f64) -> f64 {
    let g = |k: &str| get(c, k).as_f64().unwrap();
    let (ci2, cd2, ck2, ci3, cd3, ck3) = (g("ci2"), g("cd2"), g("ck2"), g("ci3"), g("cd3"), g("ck3"));
    let w2 = w * w;
    -(10.0 * ck2 * ck2 + ((10.0 * cd2 - 11.0 * ci2) * ck2 - 9.0 * ck3) * w2
        + (4.0 * cd2 * cd2 - 3.0 * cd3 - 7.0 * cd2 * ci2 + ci2 * ci2 + 9.0 * ci3) * w2 * w2)
        / (24.0 * w2 * w)
}

#[wasm_bindgen_test]
fn nonlinearity_of_the_case_study() {
    let modes = Array::of4(&1.into(), &2.into(), &3.into(), &4.into());
    let r = nonlinearity(defaults(), obj(&[("modes", modes.into())])).expect("nonlinearity");
    let list = Array::from(&get(&r, "modes"));
    assert_eq!(list.length(), 4);
    for m in list.iter() {
        let w = get(&m, "omega").as_f64().unwrap();
        let g = get(&m, "gammaOneMode").as_f64().unwrap();
        let gi = get(&m, "gammaInertia").as_f64().unwrap();
        let gv = get(&m, "gammaVelocity").as_f64().unwrap();
        let gs = get(&m, "gammaStiffness").as_f64().unwrap();
        assert!(get(&m, "gammaFull").as_f64().unwrap().is_finite());
        // eq. (27) recomputed from the returned coefficients equals the returned Γ
        let c = get(&m, "coeffs");
        assert!((eq27(&c, w) - g).abs() <= 1e-12 * g.abs().max(1e-300));
        // the split adds up where the families do not mix: Γ_i + Γ_v + Γ_s differs from Γ only
        // by the cross terms of eq. (27); check the pure families against eq. (27) directly
        let k = |key: &str| get(&c, key).as_f64().unwrap();
        let (ci2, cd2, ci3, cd3) = (k("ci2"), k("cd2"), k("ci3"), k("cd3"));
        assert!((gi + (ci2 * ci2 + 9.0 * ci3) * w / 24.0).abs() <= 1e-12 * gi.abs().max(1e-300));
        assert!((gv + (4.0 * cd2 * cd2 - 3.0 * cd3) * w / 24.0).abs() <= 1e-12 * gv.abs().max(1e-300));
        assert!(gs.is_finite());
        // Point masses on rotating chains: T = ½ ẋᵀM(x)ẋ gives c_i2 = 2 c_d2 and c_i3 = c_d3
        // exactly (one-mode T = ½ m(q) q̇²); an independent structural check of i2, d2, i3, d3.
        assert!((ci2 - 2.0 * cd2).abs() <= 1e-9 * ci2.abs().max(1e-12), "ci2 {ci2} vs 2 cd2 {}", 2.0 * cd2);
        assert!((ci3 - cd3).abs() <= 1e-9 * ci3.abs().max(1e-12), "ci3 {ci3} vs cd3 {cd3}");
        // Issue 3 (joint fit): softening, the paper's split signs, stiffness ≥ 10 × inertia,
        // and each one-mode Γ within a factor 2 of Table 2.
        let mode = get(&m, "mode").as_f64().unwrap() as usize;
        let paper = [-8.58e-3, -6.19e-2, -1.08e-1, -8.46e-1][mode - 1];
        assert!(g < 0.0 && gi < 0.0 && gv > 0.0 && gs < 0.0 && gs.abs() >= 10.0 * gi.abs(), "mode {mode}: {g} {gi} {gv} {gs}");
        assert!(g / paper <= 2.0 && paper / g <= 2.0, "mode {mode}: Γ {g} vs Table 2 {paper}");
    }
}

#[wasm_bindgen_test]
fn nonlinearity_and_backbone_reject_bad_options() {
    let bad = Array::of1(&0.into());
    let msg = error_message(nonlinearity(defaults(), obj(&[("modes", bad.into())])));
    assert!(msg.contains("options.modes[0]"), "{msg}");
    let msg = error_message(nonlinearity(defaults(), obj(&[("mods", Array::new().into())])));
    assert!(msg.contains("options.mods"), "{msg}");
    let msg = error_message(backbone(defaults(), obj(&[("mode", 1.into()), ("aMax", (-1.0).into())])));
    assert!(msg.contains("options.aMax"), "{msg}");
    let msg = error_message(backbone(defaults(), obj(&[("mode", 1.into()), ("basis", "half".into())])));
    assert!(msg.contains("options.basis"), "{msg}");
    let msg = error_message(backbone(defaults(), obj(&[("mode", "one".into())])));
    assert!(msg.contains("options.mode"), "{msg}");
}

#[wasm_bindgen_test]
fn backbone_is_eq22() {
    for basis in ["full", "oneMode"] {
        let r = backbone(defaults(), obj(&[("mode", 1.into()), ("basis", basis.into()), ("n", 11.into())])).expect("backbone");
        let a = get(&r, "a").dyn_into::<Float64Array>().expect("Float64Array").to_vec();
        let wnl = get(&r, "omegaNl").dyn_into::<Float64Array>().unwrap().to_vec();
        let (w, g) = (get(&r, "omega").as_f64().unwrap(), get(&r, "gamma").as_f64().unwrap());
        assert_eq!(a.len(), 11);
        for i in 0..11 {
            assert!((wnl[i] - (w + g * a[i] * a[i])).abs() < 1e-14);
        }
    }
}

#[wasm_bindgen_test]
fn primary_resonance_and_fold_loci_from_js() {
    let r = primary_resonance(defaults(), obj(&[("lambda", 8.27e-3.into()), ("n", 300.into())])).expect("primaryResonance");
    let branches = Array::from(&get(&r, "branches"));
    assert_eq!(branches.length(), 2);
    let folds = Array::from(&get(&r, "folds"));
    assert_eq!(folds.length(), 2, "two folds");
    // Ω = 0.3623 is crossed three times (stable, unstable, stable): multistability (Fig. 6)
    let mut hits = vec![];
    for b in branches.iter() {
        let w = get(&b, "bigOmega").dyn_into::<Float64Array>().unwrap().to_vec();
        let a = get(&b, "a").dyn_into::<Float64Array>().unwrap().to_vec();
        let st: Vec<bool> = Array::from(&get(&b, "stable")).iter().map(|v| v.as_bool().unwrap()).collect();
        for i in 1..w.len() {
            if (w[i - 1] - 0.3623) * (w[i] - 0.3623) <= 0.0 {
                hits.push((a[i], st[i]));
            }
        }
        let out = get(&b, "outputs");
        assert!(get(&out, "p8").dyn_into::<Float64Array>().is_ok());
    }
    hits.sort_by(|x, y| x.0.partial_cmp(&y.0).unwrap());
    assert_eq!(hits.len(), 3, "{hits:?}");
    assert!(hits[0].1 && !hits[1].1 && hits[2].1);
    let loci = fold_loci(defaults(), obj(&[])).expect("foldLoci");
    assert_eq!(Array::from(&get(&loci, "loci")).length(), 6);
    let msg = error_message(primary_resonance(defaults(), obj(&[("xi", (-1.0).into())])));
    assert!(msg.starts_with("options.xi"), "{msg}");
}

#[wasm_bindgen_test]
fn time_sweep_runs_reports_progress_and_cancels() {
    let omega = Array::of2(&0.36.into(), &0.38.into());
    let opts = || obj(&[("omega", omega.clone().into()), ("n", 2.into()), ("periods", 4.into()), ("lambda", 1e-3.into()), ("measurePeriods", 2.into())]);
    let calls = std::rc::Rc::new(std::cell::Cell::new(0u32));
    let c2 = calls.clone();
    let cb = Closure::<dyn FnMut(JsValue) -> JsValue>::new(move |_p: JsValue| {
        c2.set(c2.get() + 1);
        JsValue::TRUE
    });
    let r = time_sweep(defaults(), opts(), cb.as_ref().clone()).expect("timeSweep");
    assert_eq!(Array::from(&get(&r, "up")).length(), 2);
    assert_eq!(Array::from(&get(&r, "down")).length(), 2);
    assert!(calls.get() >= 4, "progress called {} times", calls.get());
    for p in Array::from(&get(&r, "up")).iter() {
        let a = get(&p, "modalAmplitude").as_f64().unwrap();
        assert!(a.is_finite() && a > 0.0);
        // diagnostics per point: steps, Newton iterations, half steps after Newton failures
        assert_eq!(get(&p, "steps").as_f64(), Some(4.0 * 40.0));
        assert!(get(&p, "newtonIterations").as_f64().unwrap() >= 4.0 * 40.0);
        assert_eq!(get(&p, "substeps").as_f64(), Some(0.0));
    }
    assert_eq!(get(&r, "substeps").as_f64(), Some(0.0));
    // returning false cancels with an Error
    let stop = Closure::<dyn FnMut(JsValue) -> JsValue>::new(|_p: JsValue| JsValue::FALSE);
    let msg = error_message(time_sweep(defaults(), opts(), stop.as_ref().clone()));
    assert!(msg.contains("cancelled"), "{msg}");
    let msg = error_message(time_sweep(defaults(), obj(&[("periods", 0.into())]), JsValue::UNDEFINED));
    assert!(msg.starts_with("options.periods"), "{msg}");
    let msg = error_message(time_sweep(defaults(), obj(&[("framesAt", 0.5.into())]), JsValue::UNDEFINED));
    assert!(msg.starts_with("options.framesAt") && msg.contains("sweep range"), "{msg}");
    // frames from JS: the states over the last period at the grid Ω nearest to framesAt
    let o = obj(&[("n", 2.into()), ("periods", 2.into()), ("omega", Array::of2(&0.35.into(), &0.36.into()).into()), ("framesAt", 0.351.into()), ("frameSamples", 6.into())]);
    let r = time_sweep(defaults(), o.into(), JsValue::UNDEFINED).expect("timeSweep with frames");
    let up = Array::from(&get(&r, "up"));
    let frames = Array::from(&get(&up.get(0), "frames"));
    assert_eq!(frames.length(), 6);
    assert_eq!(Array::from(&frames.get(0)).length(), 30);
    assert!(get(&up.get(1), "frames").is_undefined());
    // load on mode 1 only: the same linear modal force, a different response (the other modes
    // are not driven); a wrong value names the option
    let sweep_at = |load: &str| {
        let o = obj(&[("n", 1.into()), ("periods", 30.into()), ("omega", Array::of2(&0.33.into(), &0.33.into()).into()), ("direction", "up".into()), ("load", load.into())]);
        let r = time_sweep(defaults(), o.into(), JsValue::UNDEFINED).expect("timeSweep load");
        get(&Array::from(&get(&r, "up")).get(0), "p8").as_f64().unwrap()
    };
    let (rollers, mode) = (sweep_at("rollers"), sweep_at("mode"));
    assert!(rollers.is_finite() && mode.is_finite() && mode > 0.0 && (rollers - mode).abs() > 1e-3 * rollers, "P8: rollers {rollers}, mode {mode}");
    let msg = error_message(time_sweep(defaults(), obj(&[("load", "beam".into())]), JsValue::UNDEFINED));
    assert!(msg.starts_with("options.load"), "{msg}");
}

fn f64s(v: &JsValue) -> Vec<f64> {
    v.clone().dyn_into::<Float64Array>().expect("Float64Array").to_vec()
}

#[wasm_bindgen_test]
fn internal_resonance_saturation_from_js() {
    // Ω ≈ ω3 force response at σ1 = σ2 = 0 (Fig. 11a): the excited mode saturates.
    let o = Object::new();
    set(&o, "m", JsValue::from_f64(1.0));
    set(&o, "n", JsValue::from_f64(3.0));
    set(&o, "excited", JsValue::from_str("n"));
    set(&o, "sigma2", JsValue::from_f64(0.0));
    set(&o, "sigma1", JsValue::from_f64(0.0));
    let range = Array::new();
    range.push(&JsValue::from_f64(1e-6));
    range.push(&JsValue::from_f64(1e-2));
    set(&o, "lambdaRange", range.into());
    let r = internal_resonance(defaults(), o.into()).expect("internalResonance");
    assert_eq!(get(&r, "parameter").as_string().unwrap(), "lambda");
    let sat = get(&r, "saturation");
    let lam_star = get(&sat, "lambdaStar").as_f64().unwrap();
    let an_sat = get(&sat, "anSaturated").as_f64().unwrap();
    assert!(lam_star > 1e-6 && lam_star < 1e-2, "λ* = {lam_star}");
    let branches = Array::from(&get(&r, "branches"));
    let mut found = false;
    for b in branches.iter() {
        if get(&b, "kind").as_string().unwrap() != "twoMode" {
            continue;
        }
        found = true;
        let an = f64s(&get(&b, "an"));
        let stable: Vec<bool> = Array::from(&get(&b, "stable")).iter().map(|x| x.as_bool().unwrap()).collect();
        let mut n = 0;
        for (i, a) in an.iter().enumerate() {
            if stable[i] {
                assert!((a - an_sat).abs() <= 1e-6 * an_sat, "a_n {a} vs {an_sat}");
                n += 1;
            }
        }
        assert!(n > 10);
        let param = f64s(&get(&b, "param"));
        assert!((param[0] - lam_star).abs() <= 1e-8 * lam_star);
        assert_eq!(f64s(&get(&b, "state")).len(), 4 * an.len());
    }
    assert!(found);
    let sp = Array::from(&get(&r, "specialPoints"));
    let star = sp.iter().find(|s| get(s, "paperLabel").as_string().as_deref() == Some("λ*")).expect("λ* point");
    assert!((get(&star, "param").as_f64().unwrap() - lam_star).abs() <= 1e-8 * lam_star);
}

#[wasm_bindgen_test]
fn internal_resonance_presets_run_and_bad_options_name_the_field() {
    let presets = Array::from(&internal_resonance_presets().expect("presets"));
    assert!(presets.length() >= 10);
    for pr in presets.iter() {
        let r = internal_resonance(defaults(), get(&pr, "options")).expect("preset runs");
        assert!(Array::from(&get(&r, "branches")).length() >= 1);
    }
    let o = Object::new();
    set(&o, "lambda", JsValue::from_f64(0.1));
    set(&o, "sigma1", JsValue::from_f64(0.0));
    let msg = error_message(internal_resonance(defaults(), o.into()));
    assert!(msg.starts_with("options.lambda"), "{msg}");
    let o = Object::new();
    set(&o, "lamda", JsValue::from_f64(0.1));
    let msg = error_message(internal_resonance(defaults(), o.into()));
    assert!(msg.starts_with("options.lamda: unknown option"), "{msg}");
    let o = Object::new();
    set(&o, "excited", JsValue::from_str("k"));
    let msg = error_message(internal_resonance(defaults(), o.into()));
    assert!(msg.starts_with("options.excited"), "{msg}");
}

#[wasm_bindgen_test]
fn configurations_from_js() {
    // Fig. 6e-f: three steady states at Ω = 0.3623 (stable, unstable, stable), each with frames.
    let o = Object::new();
    set(&o, "bigOmega", JsValue::from_f64(0.3623));
    set(&o, "samples", JsValue::from_f64(12.0));
    let r = primary_configurations(defaults(), o.into()).expect("primaryConfigurations");
    let states = Array::from(&get(&r, "states"));
    let stable: Vec<bool> = states.iter().map(|s| get(&s, "stable").as_bool().unwrap()).collect();
    assert_eq!(stable, vec![true, false, true]);
    for s in states.iter() {
        let frames = Array::from(&get(&s, "frames"));
        assert_eq!(frames.length(), 12);
        assert_eq!(Array::from(&get(&frames.get(0), "points")).length(), 15);
    }
    // configuration() takes a Float64Array and checks its length.
    let m = modal(defaults()).expect("modal");
    let shape = Array::from(&get(&m, "shapes")).get(0);
    let o = Object::new();
    set(&o, "x", shape);
    let c = configuration(defaults(), o.into()).expect("configuration");
    assert_eq!(Array::from(&get(&c, "names")).length(), 15);
    let cable = Array::from(&get(&get(&c, "displaced"), "cable"));
    assert_eq!(cable.length(), 21); // ne + 1 nodes
    // A batch of Float64Array states.
    let xs = Array::new();
    xs.push(&Array::from(&get(&m, "shapes")).get(0));
    xs.push(&Array::from(&get(&m, "shapes")).get(1));
    let o = Object::new();
    set(&o, "xs", xs.into());
    let c = configuration(defaults(), o.into()).expect("configuration xs");
    assert_eq!(Array::from(&get(&c, "frames")).length(), 2);
    let o = Object::new();
    set(&o, "x", Float64Array::from(&[0.0, 1.0][..]).into());
    let msg = error_message(configuration(defaults(), o.into()));
    assert!(msg.starts_with("options.x: must have one value per DOF"), "{msg}");
}

/// `periodicResponse` from JS: the small-load response is the linear modal response, the
/// paper's load gives the two folds with an unstable stretch between them, the arrays are
/// typed, the comparison and the truncation check are there, bad options name the field, and
/// a progress callback returning false stops the continuation.
#[wasm_bindgen_test]
fn periodic_response_from_js() {
    let m = modal(defaults()).expect("modal");
    let w1 = numbers(&get(&m, "omega"))[0];
    // ψ1ᵀf0 and the modal damping from the library's own modal data
    let f1 = numbers(&get(&m, "modalForce"))[0];
    let zeta1 = numbers(&get(&m, "dampingRatio"))[0];
    // small load: |a| = |F| / |ω² − Ω² + 2iζωΩ| at a few Ω (H = 3, no stability)
    let o = obj(&[("lambda", 1e-6.into()), ("harmonics", 3.into()), ("stability", false.into()), ("omega", Array::of2(&0.33.into(), &0.34.into()).into()), ("compare", false.into())]);
    let r = periodic_response(defaults(), o, JsValue::UNDEFINED).expect("periodicResponse small load");
    let b0 = Array::from(&get(&r, "branches")).get(0);
    let (w, a) = (f64s(&get(&b0, "bigOmega")), f64s(&get(&b0, "amplitude")));
    assert!(w.len() >= 3);
    for (wi, ai) in w.iter().zip(&a) {
        let lin = 1e-6 * f1.abs() / ((w1 * w1 - wi * wi).powi(2) + (2.0 * zeta1 * w1 * wi).powi(2)).sqrt();
        assert!((ai - lin).abs() < 0.02 * lin, "Omega {wi}: HB {ai} vs linear modal {lin}");
    }
    // the paper's load near the resonance: two folds, stable → unstable → stable
    let o = obj(&[("harmonics", 5.into()), ("omega", Array::of2(&0.345.into(), &0.375.into()).into()), ("stabilitySteps", 48.into())]);
    let r = periodic_response(defaults(), o, JsValue::UNDEFINED).expect("periodicResponse");
    let sp = Array::from(&get(&r, "specialPoints"));
    let folds: Vec<f64> = sp.iter().filter(|s| get(s, "kind").as_string().as_deref() == Some("LP")).map(|s| get(&s, "bigOmega").as_f64().unwrap()).collect();
    assert_eq!(folds.len(), 2, "folds {folds:?}");
    assert!(folds.iter().any(|&f| (0.365..0.37).contains(&f)) && folds.iter().any(|&f| (0.345..0.352).contains(&f)), "{folds:?}");
    let b0 = Array::from(&get(&r, "branches")).get(0);
    // stable: true / false when decided, null when undecided (a multiplier within its error of
    // 1, as at the folds themselves), with the verdict in words beside it
    let stable: Vec<Option<bool>> = Array::from(&get(&b0, "stable")).iter().map(|v| v.as_bool()).collect();
    let verdict: Vec<String> = Array::from(&get(&b0, "verdict")).iter().map(|v| v.as_string().expect("verdict")).collect();
    for (s, v) in stable.iter().zip(&verdict) {
        assert_eq!(v.as_str(), match s { Some(true) => "stable", Some(false) => "unstable", None => "undecided" });
    }
    assert!(stable[0] == Some(true) && *stable.last().unwrap() == Some(true) && stable.iter().any(|s| *s == Some(false)));
    // undecided by the determinant count (verdictConflict: the monodromy about the H = 5 orbit
    // misses the real multiplier beyond +1 there, measured natively at 4 points before the
    // lower fold) and at the located folds: within 2.5e−3 of a fold; the others at most 4
    let conflict: Vec<bool> = Array::from(&get(&b0, "verdictConflict")).iter().map(|v| v.as_bool().expect("verdictConflict")).collect();
    let wb = f64s(&get(&b0, "bigOmega"));
    assert_eq!(conflict.len(), stable.len());
    for (i, c) in conflict.iter().enumerate() {
        assert!(!c || (stable[i].is_none() && folds.iter().any(|f| (wb[i] - f).abs() < 2.5e-3)), "point {i} (Omega {}): verdictConflict away from the folds", wb[i]);
    }
    assert!(stable.iter().zip(&conflict).filter(|(s, c)| s.is_none() && !**c).count() <= 4, "undecided only next to the folds");
    // the error where the monodromy was computed (stabilitySteps > 0), null where the schedule
    // skipped it (the point carries the last computed verdict: stabilitySkip)
    let steps: Vec<f64> = Array::from(&get(&b0, "stabilitySteps")).iter().map(|v| v.as_f64().expect("stabilitySteps")).collect();
    let err: Vec<Option<f64>> = Array::from(&get(&b0, "multiplierError")).iter().map(|v| v.as_f64()).collect();
    assert!(err.len() == stable.len() && steps.len() == stable.len() && steps[0] > 0.0);
    assert!(err.iter().zip(&steps).all(|(e, n)| if *n > 0.0 { e.is_some_and(|e| e >= 0.0 && e.is_finite()) } else { e.is_none() }), "{err:?} {steps:?}");
    assert_eq!(Array::from(&get(&b0, "amplitudes")).length(), 1);
    let p8 = f64s(&get(&get(&b0, "outputs"), "p8"));
    assert_eq!(p8.len(), stable.len());
    let mults = Array::from(&get(&b0, "multipliers"));
    assert_eq!(f64s(&mults.get(0)).len(), 2 * 2 * 30);
    let cmp = get(&r, "comparison");
    assert!(get(&cmp, "maxAbsDifference").as_f64().unwrap() > 0.0);
    let conv = get(&r, "convergence");
    assert!(get(&conv, "relativeChange").as_f64().unwrap().abs() < 1e-2);
    // bad options name the field
    for (k, v, field) in [("harmonics", JsValue::from(0), "options.harmonics"), ("subharmonic", 3.into(), "options.subharmonic"), ("omega", Array::of2(&0.4.into(), &0.3.into()).into(), "options.omega"), ("stabilitySteps", 4.into(), "options.stabilitySteps")] {
        let msg = error_message(periodic_response(defaults(), obj(&[(k, v)]), JsValue::UNDEFINED));
        assert!(msg.starts_with(field), "{msg}");
    }
    let msg = error_message(periodic_response(defaults(), obj(&[("bogus", 1.into())]), JsValue::UNDEFINED));
    assert!(msg.starts_with("options.bogus"), "{msg}");
    // cancel from the progress callback after 3 points
    let calls = std::rc::Rc::new(std::cell::Cell::new(0u32));
    let c2 = calls.clone();
    let cb = Closure::<dyn FnMut(JsValue) -> JsValue>::new(move |_p: JsValue| {
        c2.set(c2.get() + 1);
        JsValue::from_bool(c2.get() < 3)
    });
    let o = obj(&[("harmonics", 3.into()), ("stability", false.into())]);
    let r = periodic_response(defaults(), o, cb.as_ref().clone()).expect("cancelled run returns");
    let b0 = Array::from(&get(&r, "branches")).get(0);
    assert_eq!(get(&b0, "stop").as_string().as_deref(), Some("cancelled"));
    assert_eq!(calls.get(), 3);
}

/// `instabilityTongue` from JS: a short scan around 2ω1 (H = 5) finds period doublings with a
/// tip, the asymptotic λ* per Ω is positive, and bad options name the field.
#[wasm_bindgen_test]
fn instability_tongue_from_js() {
    let o = obj(&[("harmonics", 5.into()), ("points", 3.into()), ("refine", 0.into()), ("omega", Array::of2(&0.73.into(), &0.74.into()).into()), ("maxSteps", 80.into())]);
    let r = instability_tongue(defaults(), o, JsValue::UNDEFINED).expect("instabilityTongue");
    let w = numbers(&get(&r, "bigOmega"));
    assert_eq!(w.len(), 3);
    let star = Array::from(&get(&r, "lambdaStar"));
    assert!(star.iter().all(|v| v.as_f64().is_some_and(|l| l > 0.0)));
    let tip = get(&r, "tip");
    assert!(get(&tip, "lambda").as_f64().is_some_and(|l| l > 0.0 && l < 0.05), "{tip:?}");
    for (k, v, field) in [("n", JsValue::from(1), "options.n"), ("points", 1.into(), "options.points"), ("m", 0.into(), "options.m")] {
        let msg = error_message(instability_tongue(defaults(), obj(&[(k, v)]), JsValue::UNDEFINED));
        assert!(msg.starts_with(field), "{msg}");
    }
}

// ---------------------------------------------------------------------------------------------
// Issue 12 (hardening): regression tests of the JS-boundary defects, written with the exports
// that exist before and after the fix (wasm memory read through wasm_bindgen::memory()).

/// Run JS source (the body of a function) and return its value.
fn js(body: &str) -> JsValue {
    js_sys::Function::new_no_args(body).call0(&JsValue::NULL).expect("test JS runs")
}

fn call(f: &JsValue, args: &[JsValue]) -> JsValue {
    let f = f.unchecked_ref::<js_sys::Function>();
    let a: Array = args.iter().cloned().collect();
    f.apply(&JsValue::NULL, &a).expect("test JS runs")
}

fn wasm_memory_bytes() -> f64 {
    wasm_bindgen::memory().unchecked_into::<js_sys::WebAssembly::Memory>().buffer().unchecked_into::<js_sys::ArrayBuffer>().byte_length() as f64
}

/// No serde or Rust wording, no long digit runs, a capped length.
fn plain_words(msg: &str) {
    for bad in ["invalid type", "expected usize", "expected f64", "unit value", "JsValue", "enum ", "struct ", "Some(", "None", "{ ", "Reflect.get", "floating point"] {
        assert!(!msg.contains(bad), "{bad:?} in: {msg}");
    }
    // significant digits of the longest number (leading zeros of 0.00107831 do not count)
    let longest = msg.split(|c: char| !c.is_ascii_digit() && c != '.').map(|t| t.replace('.', "").trim_start_matches('0').len()).max().unwrap_or(0);
    assert!(longest <= 7, "a number with {longest} digits: {msg}");
    assert!(msg.chars().count() <= 400, "{} characters: {msg}", msg.chars().count());
}

/// Defect 1: a throwing getter, Proxy trap or option getter never breaks the instance; each
/// call throws an Error naming the field; 10,000 such calls leave the module working, its
/// results bit-identical and its memory where it was.
#[wasm_bindgen_test]
fn defect1_throwing_getters_and_traps_leave_the_module_working() {
    let omega0 = numbers(&get(&modal(defaults()).unwrap(), "omega"));
    let getter = js("return (p, key, what) => { const q = JSON.parse(JSON.stringify(p)); Object.defineProperty(q, key, { enumerable: true, get() { throw what; } }); return q; }");
    let proxy_get = js("return (p) => new Proxy(JSON.parse(JSON.stringify(p)), { get() { throw new TypeError('trap'); } })");
    let proxy_keys = js("return (p) => new Proxy(JSON.parse(JSON.stringify(p)), { ownKeys() { throw new Error('keys'); } })");
    let revoked = js("return () => { const r = Proxy.revocable({}, {}); r.revoke(); return r.proxy; }");
    let opt = |key: &str, base: &str| call(&getter, &[js(&format!("return {base}")), key.into(), js("return new Error('boom')")]);
    let x3 = js("return () => { const x = new Array(30).fill(0); Object.defineProperty(x, 3, { get() { throw new Error('x3'); } }); return { x }; }");
    let boom = js("return new Error('boom')");
    let mem0 = wasm_memory_bytes();
    let mut seen = std::collections::BTreeSet::new();
    for k in 0..10_000 {
        let msg = match k % 10 {
            0 => error_message(modal(call(&getter, &[defaults(), "mTb".into(), boom.clone()]))),
            1 => error_message(modal(call(&getter, &[defaults(), "damping".into(), JsValue::UNDEFINED]))),
            2 => error_message(modal(call(&proxy_get, &[defaults()]))),
            3 => error_message(modal(call(&proxy_keys, &[defaults()]))),
            4 => error_message(internal_resonance(defaults(), opt("m", "{ n: 3 }"))),
            5 => error_message(time_sweep(defaults(), opt("periods", "{ n: 1 }"), JsValue::UNDEFINED)),
            6 => error_message(backbone(defaults(), opt("mode", "{}"))),
            7 => error_message(configuration(defaults(), call(&x3, &[]))),
            8 => error_message(primary_resonance(call(&revoked, &[]), JsValue::UNDEFINED)),
            _ => error_message(nonlinearity(defaults(), call(&getter, &[js("return {}"), "modes".into(), 42.into()]))),
        };
        if k < 10 {
            plain_words(&msg);
            seen.insert(msg);
        }
    }
    let seen: Vec<String> = seen.into_iter().collect();
    for want in [
        "params.mTb: could not be read (threw Error: boom)",
        "params.damping: could not be read (threw undefined)",
        "params.dB: could not be read (threw TypeError: trap)",
        "params: could not be read (threw Error: keys)",
        "options.m: could not be read (threw Error: boom)",
        "options.periods: could not be read (threw Error: boom)",
        "options.mode: could not be read (threw Error: boom)",
        "options.x[3]: could not be read (threw Error: x3)",
        "options.modes: could not be read (threw 42)",
    ] {
        assert!(seen.iter().any(|m| m == want), "missing {want:?} in {seen:#?}");
    }
    assert!(seen.iter().any(|m| m.starts_with("params: could not be read (threw TypeError: ")), "revoked proxy: {seen:#?}");
    // the module works, its results are bit-identical, its memory did not grow
    let omega1 = numbers(&get(&modal(defaults()).unwrap(), "omega"));
    assert_eq!(omega0.iter().map(|w| w.to_bits()).collect::<Vec<_>>(), omega1.iter().map(|w| w.to_bits()).collect::<Vec<_>>());
    let grown = wasm_memory_bytes() - mem0;
    assert!(grown <= 1048576.0, "wasm memory grew by {grown} bytes over 10,000 throwing calls");
}

/// Defect 3: bad option values name the option.
#[wasm_bindgen_test]
fn defect3_bad_option_values_name_the_option() {
    let m = error_message(backbone(defaults(), js("return { mode: 1.5, n: 1.5 }")));
    assert_eq!(m, "options.mode: must be a whole number >= 0 (got 1.5)");
    let m = error_message(time_sweep(defaults(), js("return { direction: 'Up', stepsPerPeriod: -1 }"), JsValue::UNDEFINED));
    assert_eq!(m, "options.direction: must be one of \"up\", \"down\", \"both\" (got the string \"Up\")");
    let m = error_message(configuration(defaults(), js("return { x: 'x', xs: null }")));
    assert_eq!(m, "options.x: must be an array (got the string \"x\")");
    let m = error_message(configuration(defaults(), js("return { xs: [[1, 2], 'a'] }")));
    assert_eq!(m, "options.xs[1]: must be an array (got the string \"a\")");
    let m = error_message(nonlinearity(defaults(), js("return { modes: [1, -2] }")));
    assert_eq!(m, "options.modes[1]: must be a whole number >= 0 (got -2)");
}

/// Defect 4: unknown fields named like Object.prototype members are rejected, at the top level
/// and in `damping`, own `__proto__` included.
#[wasm_bindgen_test]
fn defect4_prototype_named_fields_are_unknown() {
    let add = js("return (p, path, key) => { const q = JSON.parse(JSON.stringify(p)); const o = path ? q[path] : q; Object.defineProperty(o, key, { value: 1, enumerable: true, writable: true, configurable: true }); return q; }");
    for key in ["constructor", "toString", "valueOf", "hasOwnProperty", "isPrototypeOf", "__proto__", "__defineGetter__"] {
        for path in ["", "damping"] {
            let p = call(&add, &[defaults(), path.into(), key.into()]);
            let m = error_message(modal(p));
            let field = if path.is_empty() { format!("params.{key}") } else { format!("params.{path}.{key}") };
            assert!(m.starts_with(&format!("{field}: unknown field (expected one of: ")), "{m}");
        }
    }
    // own __proto__ from JSON.parse, as a stored parameter file could carry it
    let p = js("return (p) => JSON.parse(JSON.stringify(p).replace('{', '{\"__proto__\":{\"x\":1},'))");
    let m = error_message(modal(call(&p, &[defaults()])));
    assert!(m.starts_with("params.__proto__: unknown field"), "{m}");
    let m = error_message(backbone(defaults(), js("return { mode: 1, toString: 1 }")));
    assert!(m.starts_with("options.toString: unknown option"), "{m}");
}

/// Defect 7: messages in the page's words.
#[wasm_bindgen_test]
fn defect7_messages_in_plain_words() {
    let with = js("return (p, key, v) => { const q = JSON.parse(JSON.stringify(p)); q[key] = v; return q; }");
    let m = error_message(modal(call(&with, &[defaults(), "mTb".into(), JsValue::NULL])));
    assert_eq!(m, "params.mTb: must be a number (got null)");
    let m = error_message(modal(call(&with, &[defaults(), "nb".into(), 2.5.into()])));
    assert_eq!(m, "params.nb: must be a whole number >= 0 (got 2.5)");
    let m = error_message(internal_resonance(defaults(), js("return { excited: 'k' }")));
    assert_eq!(m, "options.excited: must be one of \"m\", \"n\" (got the string \"k\")");
    let m = error_message(modal(js("return new Map()")));
    assert_eq!(m, "params: must be a plain object (got a Map)");
    let m = error_message(time_sweep(defaults(), js("return { omega: [1e300, 1e300] }"), JsValue::UNDEFINED));
    assert_eq!(m, "options.omega: must lie within [1e-4, 1000] (got [1e300, 1e300])");
    let opts = || js("return { n: 1, periods: 2, omega: [0.36, 0.36], direction: 'up' }");
    for (body, want) in [
        ("throw undefined", "onProgress: threw undefined"),
        ("throw 'stop'", "onProgress: threw the string \"stop\""),
        ("throw { code: 3 }", "onProgress: threw an object that is not an Error"),
        ("throw new RangeError('too far')", "onProgress: threw RangeError: too far"),
    ] {
        let f = js(&format!("return () => {{ {body}; }}"));
        let m = error_message(time_sweep(defaults(), opts(), f));
        assert_eq!(m, want);
    }
    let m = error_message(time_sweep(defaults(), opts(), js("return {}")));
    assert_eq!(m, "onProgress: must be a function or undefined (got an object)");
    for m in [
        error_message(backbone(defaults(), js("return { mode: 'one' }"))),
        error_message(primary_resonance(defaults(), js("return { sigma: [-1e300, 1e300] }"))),
        error_message(modal(call(&with, &[defaults(), "cableTension".into(), 1e300.into()]))),
        error_message(primary_resonance(defaults(), js("return { basis: null }"))),
    ] {
        plain_words(&m);
    }
}

/// Defect 8 (from JS, at the large size): partial progress about every 10 ms, a cancel
/// returns within 50 ms, only `false` cancels, also on the last call.
#[wasm_bindgen_test]
fn defect8_progress_and_cancellation_from_js() {
    let big = js("return (p) => Object.assign(JSON.parse(JSON.stringify(p)), { ne: 400, nb: 10 })");
    let p = call(&big, &[defaults()]);
    let stamps = std::rc::Rc::new(std::cell::RefCell::new(Vec::<f64>::new()));
    let requested = std::rc::Rc::new(std::cell::Cell::new(f64::NAN));
    let (s2, r2) = (stamps.clone(), requested.clone());
    let cb = Closure::<dyn FnMut(JsValue) -> JsValue>::new(move |_p: JsValue| {
        let now = js_sys::Date::now();
        let mut s = s2.borrow_mut();
        s.push(now);
        if now - s[0] >= 1500.0 {
            r2.set(now);
            return JsValue::FALSE;
        }
        JsValue::UNDEFINED // anything but false continues
    });
    let o = js("return { n: 2, periods: 100, stepsPerPeriod: 10000, omega: [0.36, 0.37] }");
    let m = error_message(time_sweep(p, o, cb.as_ref().clone()));
    let latency = js_sys::Date::now() - requested.get();
    assert!(m.contains("cancelled"), "{m}");
    let s = stamps.borrow();
    let mut gaps: Vec<f64> = s.windows(2).map(|w| w[1] - w[0]).collect();
    gaps.sort_by(f64::total_cmp);
    assert!(gaps.len() >= 40, "only {} progress calls in 1.5 s", s.len());
    let (median, p99) = (gaps[gaps.len() / 2], gaps[gaps.len() * 99 / 100]);
    assert!(median <= 20.0 && p99 <= 40.0, "progress calls {median} ms (median), {p99} ms (99th percentile) apart");
    assert!(latency <= 50.0, "the cancel took {latency} ms");
    // false on the last call cancels; true and undefined continue
    let one = || js("return { n: 1, periods: 2, omega: [0.36, 0.36], direction: 'up' }");
    let last_false = js("return (pr) => pr.point === null");
    assert!(error_message(time_sweep(defaults(), one(), last_false)).contains("cancelled"));
    for keep in ["return () => true", "return () => undefined", "return () => 0", "return () => null"] {
        assert!(time_sweep(defaults(), one(), js(keep)).is_ok(), "{keep} must not cancel");
    }
}

/// Issue 20 item 5 (from JS): the heartbeat ([`roller_battery::heartbeat`]) calls back before
/// the first point and inside long points — `periodicResponse` at H = 25 and the tongue, whose
/// points (a Jacobian at H = 25, a whole force response) take far longer than the 100 ms the
/// issue allows between calls — and a `false` from such a call stops the computation within
/// 50 ms.
#[wasm_bindgen_test]
fn heartbeat_progress_and_cancel_inside_long_points() {
    type Stamps = std::rc::Rc<std::cell::RefCell<Vec<(f64, JsValue)>>>;
    let run = |what: &str, f: &dyn Fn(JsValue) -> Result<JsValue, JsError>| -> (Vec<f64>, f64, f64, JsValue) {
        let stamps: Stamps = Default::default();
        let requested = std::rc::Rc::new(std::cell::Cell::new(f64::NAN));
        let (s2, r2) = (stamps.clone(), requested.clone());
        let t0 = js_sys::Date::now();
        let cb = Closure::<dyn FnMut(JsValue) -> JsValue>::new(move |p: JsValue| {
            let now = js_sys::Date::now();
            s2.borrow_mut().push((now, p));
            if now - t0 >= 1200.0 {
                if r2.get().is_nan() {
                    r2.set(now);
                }
                return JsValue::FALSE;
            }
            JsValue::UNDEFINED
        });
        let r = f(cb.as_ref().clone()).unwrap_or_else(|e| panic!("{what}: {:?}", JsValue::from(e)));
        let latency = js_sys::Date::now() - requested.get();
        let s = stamps.borrow();
        let first = s.first().map_or(f64::INFINITY, |x| x.0 - t0);
        let mut gaps: Vec<f64> = s.windows(2).map(|w| w[1].0 - w[0].0).collect();
        gaps.sort_by(f64::total_cmp);
        let firstp = s.first().map(|x| x.1.clone()).unwrap_or(JsValue::NULL);
        drop(r);
        (gaps, first, latency, firstp)
    };
    let o = js("return { harmonics: 25, omega: [0.30, 0.34] }");
    let (gaps, first, latency, firstp) = run("periodicResponse H = 25", &|cb| periodic_response(defaults(), o.clone(), cb));
    assert!(first <= 100.0, "first call after {first} ms");
    assert_eq!(get(&firstp, "stage").as_string().as_deref(), Some("start"), "{firstp:?}");
    let p99 = gaps[gaps.len() * 99 / 100];
    assert!(gaps.len() >= 10 && p99 <= 100.0, "{} calls, {p99} ms apart (99th percentile)", gaps.len());
    assert!(latency <= 50.0, "the cancel took {latency} ms");
    let o = js("return { harmonics: 5, points: 8, refine: 4 }");
    let (gaps, first, latency, firstp) = run("instabilityTongue", &|cb| instability_tongue(defaults(), o.clone(), cb));
    assert!(first <= 100.0, "first call after {first} ms");
    assert_eq!(get(&firstp, "done").as_f64(), Some(0.0), "{firstp:?}");
    let p99 = gaps[gaps.len() * 99 / 100];
    assert!(gaps.len() >= 10 && p99 <= 100.0, "{} calls, {p99} ms apart (99th percentile)", gaps.len());
    assert!(latency <= 50.0, "the cancel took {latency} ms");
}

/// `rollerLoads` from JS: the static state carries the static loads, a state that pulls a cable
/// node off its roller is flagged, the FRC and the configurations carry roller loads, and a
/// bad static load names its field.
#[wasm_bindgen_test]
fn roller_loads_from_js() {
    let p = defaults();
    let statics = get(&p, "staticLoads");
    assert_eq!(get(&statics, "deflectionAngle").as_f64(), Some(0.24));
    let m = modal(defaults()).expect("modal");
    let n = Array::from(&get(&m, "dofs")).length() as usize;
    let o = Object::new();
    set(&o, "x", Float64Array::from(&vec![0.0; n][..]).into());
    let r = roller_loads(defaults(), o.into()).expect("rollerLoads");
    let st = numbers(&get(&r, "staticLoads"));
    assert_eq!(numbers(&get(&r, "forces")), st);
    assert!(st.iter().all(|v| (v - 2.0 * 455069.89593223954 * (0.24f64 / 16.0).sin()).abs() < 1e-6));
    // P4's cable node pushed off by twice the static load over its stiffness: margin −1
    let k = numbers(&get(&r, "stiffness"));
    let mut x = vec![0.0; n];
    let xs = Array::new();
    xs.push(&Float64Array::from(&x[..]));
    let j = numbers(&get(&r, "contactDofs"))[3] as usize;
    x[j] = 2.0 * st[3] / k[3];
    xs.push(&Float64Array::from(&x[..]));
    let o = Object::new();
    set(&o, "xs", xs.into());
    let r = roller_loads(defaults(), o.into()).expect("rollerLoads xs");
    let stats = get(&r, "stats");
    assert_eq!(get(&stats, "liftsOff").as_bool(), Some(true));
    assert_eq!(get(&stats, "criticalRoller").as_f64(), Some(4.0));
    assert!((get(&stats, "minMargin").as_f64().unwrap() + 1.0).abs() < 1e-9);
    // the FRC carries per-point roller loads and a summary
    let f = primary_resonance(defaults(), Object::new().into()).expect("primaryResonance");
    let rl = get(&f, "rollerLoads");
    assert!(get(&rl, "firstLiftOff").is_object(), "lift-off at the paper's λ");
    let b0 = Array::from(&get(&f, "branches")).get(0);
    let margins = Array::from(&get(&get(&b0, "rollers"), "margin"));
    assert_eq!(margins.length(), Array::from(&get(&b0, "a")).length());
    // a bad static load is named
    let p = defaults();
    set(&get(&p, "staticLoads"), "allowableLoad", JsValue::from_f64(-3.0));
    let msg = error_message(roller_loads(p, Object::new().into()));
    assert!(msg.starts_with("params.staticLoads.allowableLoad: must be > 0"), "{msg}");
    let p = defaults();
    set(&get(&p, "staticLoads"), "shares", JsValue::from_str("sideways"));
    let msg = error_message(modal(p));
    assert!(msg.starts_with("params.staticLoads.shares"), "{msg}");
    let msg = error_message(roller_loads(defaults(), Object::new().into()));
    assert!(msg.starts_with("options.x: give x"), "{msg}");
}

/// `paperClaims` and `modalForces` from JS (issue 14): the claims of the default (joint-fit)
/// case and of the recalibrated one as the library computes them; named errors.
#[wasm_bindgen_test]
fn paper_claims_and_modal_forces_from_js() {
    let r = paper_claims(defaults(), obj(&[])).expect("paperClaims");
    let claims = Array::from(&get(&r, "claims"));
    let by_id = |c: &Array, id: &str| c.iter().find(|x| get(x, "id").as_string().as_deref() == Some(id)).unwrap_or_else(|| panic!("{id}"));
    assert!(claims.length() >= 10);
    for c in claims.iter() {
        assert_eq!(get(&c, "holds").as_bool().unwrap(), get(&c, "margin").as_f64().unwrap() >= 0.0);
        assert!(get(&c, "paper").as_string().is_some() && get(&c, "ours").as_string().is_some());
    }
    // the measurements of the default: λ* = 3.47e−5 (Fig. 11c fails), Fig. 6 holds
    assert!(!get(&by_id(&claims, "fig11c"), "holds").as_bool().unwrap());
    assert!((get(&by_id(&claims, "fig11c"), "value").as_f64().unwrap() - 3.47e-5).abs() < 1e-7);
    assert!(get(&by_id(&claims, "fig6"), "holds").as_bool().unwrap());
    // the recalibrated case, built through the params object: every figure claim but Fig. 5
    let p = serde_wasm_bindgen::to_value(&roller_battery::model::case_study::case_study_recalibrated()).unwrap();
    let r = paper_claims(p.clone(), obj(&[])).expect("paperClaims");
    let claims = Array::from(&get(&r, "claims"));
    let failing: Vec<String> = claims.iter().filter(|c| !get(c, "holds").as_bool().unwrap()).map(|c| get(&c, "id").as_string().unwrap()).collect();
    assert_eq!(failing, vec!["fig5".to_string()]);
    let m = error_message(paper_claims(defaults(), obj(&[("exact", JsValue::from_str("yes"))])));
    assert!(m.starts_with("options.exact"), "{m}");
    let f = modal_forces(p.clone(), obj(&[("tolerance", 2e-4.into())])).expect("modalForces");
    assert_eq!(get(&f, "load").as_string().unwrap(), "travelling");
    let modes = Array::from(&get(&f, "modes"));
    let m1 = modes.get(0);
    let range = numbers(&get(&m1, "range"));
    let modulus = get(&m1, "modulus").as_f64().unwrap();
    assert!(range[0] <= modulus && modulus <= range[1] && range[1] > 1.5 * range[0], "{range:?} {modulus}");
    let m = error_message(modal_forces(p, obj(&[("tolerance", (-1.0).into())])));
    assert!(m.starts_with("options.tolerance: must lie in [0, 0.1] m"), "{m}");
    let bad = defaults();
    set(&bad, "lPer", 1e-5.into());
    let m = error_message(paper_claims(bad, obj(&[])));
    assert!(m.starts_with("params.lPer: must be 0 or in [0.001, 100] m"), "{m}");
}

/// Unilateral contact from JS (issues 23, 26): without stops a sweep above the lift-off load
/// runs away and throws the named verdict (params.stops), with the stops it returns a point
/// with its per-roller contact report.
#[wasm_bindgen_test]
fn time_sweep_unilateral_runaway_and_stops_from_js() {
    let params = |stops: bool| {
        let p = defaults();
        set(&p, "contact", "unilateral".into());
        let s = get(&p, "stops");
        set(&s, "enabled", stops.into());
        p
    };
    let o = || obj(&[("n", 1.into()), ("periods", 20.into()), ("omega", Array::of2(&0.35.into(), &0.35.into()).into()), ("direction", "up".into()), ("lambda", 0.010067.into())]);
    let msg = error_message(time_sweep(params(false), o(), JsValue::UNDEFINED));
    assert!(msg.starts_with("params.stops") && msg.contains("ran away") && msg.contains("released"), "{msg}");
    let r = time_sweep(params(true), o(), JsValue::UNDEFINED).expect("timeSweep with stops");
    let p = Array::from(&get(&r, "up")).get(0);
    let ev = get(&p, "events");
    let frac = numbers(&get(&ev, "contactFraction"));
    assert_eq!(frac.len(), 8);
    assert!(frac.iter().all(|f| (0.0..=1.0).contains(f)) && frac.iter().any(|&f| f < 1.0), "{frac:?}");
    assert_eq!(numbers(&get(&ev, "stopImpactsPerPeriod")).len(), 7);
}

/// `periodicResponse` under `params.contact: "unilateral"` from JS (issue 23): at the paper's
/// load the rope leaves roller P7 over a narrow dip of the lower branch; the branch passes it
/// with a LiftOff and a Landing point carrying `roller: 7`.
#[wasm_bindgen_test]
fn periodic_response_unilateral_lift_off_from_js() {
    let p = defaults();
    set(&p, "contact", "unilateral".into());
    // H = 7, N = 64 as natively (tests/unilateral_api.rs); at H = 5 the two points lie at
    // 0.333222 and 0.333732 (measured), 2–3e−5 off: the truncation
    let o = obj(&[("harmonics", 7.into()), ("samples", 64.into()), ("stability", false.into()), ("omega", Array::of2(&0.331.into(), &0.3355.into()).into()), ("compare", false.into()), ("convergence", false.into()), ("subharmonic", 1.into())]);
    let r = periodic_response(p, o, JsValue::UNDEFINED).expect("periodicResponse unilateral");
    let b0 = Array::from(&get(&r, "branches")).get(0);
    assert_eq!(get(&b0, "stop").as_string().as_deref(), Some("rangeEnd"));
    let sp = Array::from(&get(&r, "specialPoints"));
    let of = |k: &str| sp.iter().filter(|s| get(s, "kind").as_string().as_deref() == Some(k)).map(|s| (get(&s, "bigOmega").as_f64().unwrap(), get(&s, "roller").as_f64())).collect::<Vec<_>>();
    let (lift, land) = (of("LiftOff"), of("Landing"));
    assert_eq!((lift.len(), land.len()), (1, 1), "{lift:?} {land:?}");
    assert_eq!((lift[0].1, land[0].1), (Some(7.0), Some(7.0)));
    assert!((lift[0].0 - 0.333239).abs() < 2e-6 && (land[0].0 - 0.333704).abs() < 2e-6, "{lift:?} {land:?}");
    // the other special points carry no roller
    assert!(sp.iter().filter(|s| get(s, "kind").as_string().as_deref() == Some("LP")).all(|s| get(&s, "roller").is_undefined()));
}

#[wasm_bindgen_test]
fn radiating_ends_and_fitted_damping_through_the_binding() {
    // issue 25: cableEnds adds the two end nodes and their radiation damping; fitDamping's
    // dashpots give modal() the ratios asked for; a bad ratio is named
    let p = defaults();
    assert_eq!(get(&p, "cableEnds").as_string().as_deref(), Some("fixed"));
    set(&p, "cableEnds", JsValue::from_str("radiating"));
    let m = modal(p.clone()).expect("modal, radiating ends");
    assert_eq!(numbers(&get(&m, "omega")).len(), 32);
    assert!(numbers(&get(&m, "radiationDampingRatio"))[0] > 0.05);
    let q = defaults();
    let r = fit_damping(q.clone(), obj(&[("ratiosPct", Array::of2(&JsValue::from_f64(0.5), &JsValue::from_f64(1.0)).into())])).expect("fitDamping");
    set(&q, "damping", get(&r, "damping"));
    let z = numbers(&get(&modal(q.clone()).unwrap(), "dampingRatio"));
    assert!((z[0] - 0.005).abs() < 1e-9 && (z[1] - 0.01).abs() < 1e-9, "{z:?}");
    let e = error_message(fit_damping(q, obj(&[("ratiosPct", Array::of1(&JsValue::from_f64(50.0)).into())])));
    assert!(e.starts_with("options.ratiosPct[0]: must be a damping ratio in [0.01, 30] %"), "{e}");
    let cs = Array::from(&case_studies().unwrap());
    let sv = cs.iter().find(|c| get(c, "id").as_string().as_deref() == Some("service-6ms")).expect("the worked case");
    assert_eq!(get(&get(&sv, "service"), "speedMs").as_f64(), Some(6.0));
}

/// `periodicResponse` under the unilateral law from JS (branch `hbconv`): the per-point
/// contact events as Float64Arrays (roller P7 leaves the rope inside the lower-branch dip), the
/// convergence report of H against H + 10 and N against 2N, and H beyond the bilateral cap
/// refused by name with the unilateral range.
#[wasm_bindgen_test]
fn periodic_response_unilateral_contact_outputs_from_js() {
    let p = defaults();
    set(&p, "contact", "unilateral".into());
    let o = obj(&[("harmonics", 7.into()), ("samples", 128.into()), ("stability", false.into()), ("omega", Array::of2(&0.330.into(), &0.337.into()).into()), ("compare", false.into()), ("subharmonic", 1.into())]);
    let r = periodic_response(p.clone(), o, JsValue::UNDEFINED).expect("periodicResponse unilateral");
    let b0 = Array::from(&get(&r, "branches")).get(0);
    let n = f64s(&get(&b0, "bigOmega")).len();
    let c = get(&b0, "contact");
    let rows = |k: &str| Array::from(&get(&c, k)).iter().map(|v| f64s(&v)).collect::<Vec<_>>();
    let (frac, gap, land) = (rows("contactFraction"), rows("maxGapMm"), rows("landingForceKn"));
    let minf = f64s(&get(&c, "minForceKn"));
    assert_eq!((frac.len(), gap.len(), land.len(), minf.len()), (n, n, n, n));
    assert!(frac.iter().chain(&gap).chain(&land).all(|r| r.len() == 8));
    // some point of the dip: P7 off the rope over part of the period, a gap and a landing
    let lifted: Vec<usize> = (0..n).filter(|&i| frac[i][6] < 1.0).collect();
    assert!(!lifted.is_empty());
    for &i in &lifted {
        assert!(gap[i][6] > 0.0 && land[i][6] > 0.0 && minf[i] == 0.0, "point {i}: {:?} {:?} {}", gap[i], land[i], minf[i]);
    }
    assert!((0..n).filter(|i| !lifted.contains(i)).all(|i| gap[i].iter().all(|&g| g == 0.0) && minf[i] > 0.0));
    let u = get(&get(&r, "convergence"), "unilateral");
    assert_eq!(get(&u, "harmonicsStep").as_f64(), Some(10.0));
    let pts = Array::from(&get(&u, "points"));
    assert_eq!(get(&pts.get(0), "point").as_string().as_deref(), Some("largestAmplitude"));
    assert!(pts.iter().any(|q| get(&q, "point").as_string().as_deref() == Some("contactLoss")));
    assert!(get(&u, "converged").as_bool().is_some());
    let m = error_message(periodic_response(p, obj(&[("harmonics", 41.into())]), JsValue::UNDEFINED));
    assert!(m.starts_with("options.harmonics: must be an integer in [1, 40] under params.contact \"unilateral\""), "{m}");
}
