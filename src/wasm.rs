//! WebAssembly bindings (wasm32 only): the JS API of SPEC §5.
//!
//! This module only converts and forwards: JS values in → [`crate::api`] → JS values out.
//! Inputs are read with `serde_wasm_bindgen`, outputs are plain JS objects (not `Map`s) built
//! with [`serde_wasm_bindgen::Serializer::json_compatible`]. Every failure is a thrown `Error`
//! whose message starts with the offending field (`params.cableTension: must be > 0 ...`).
//!
//! Pattern for a new function (e.g. `nonlinearity(params, options)`):
//! ```ignore
//! #[wasm_bindgen]
//! pub fn nonlinearity(params: JsValue, options: JsValue) -> Result<JsValue, JsError> {
//!     let p = params_from(params)?;
//!     let o: NonlinearityOptions = from_js(options, "options", &NonlinearityOptions::default())?;
//!     to_js(&api::nonlinearity(&p, &o).map_err(api_error)?)
//! }
//! ```

use crate::api::{self, ApiError};
use crate::model::Params;
use js_sys::{Array, Float64Array, Object, Reflect};
use serde::de::DeserializeOwned;
use serde::Serialize;
use std::sync::Once;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

#[wasm_bindgen]
extern "C" {
    #[wasm_bindgen(js_namespace = console, js_name = error)]
    fn console_error(message: &str);
}

static INIT: Once = Once::new();

/// Optional one-time setup: installs a panic hook that forwards Rust panic messages to
/// `console.error` (without it a panic only shows as "unreachable"). Safe to call any number
/// of times; every other function works without it.
#[wasm_bindgen]
pub fn init() {
    INIT.call_once(|| {
        // `set_hook` refuses to run while a panic is in flight; on wasm32 (panic = abort, no
        // unwinding) a trapped earlier panic leaves that state set, so skip the hook then.
        if std::thread::panicking() {
            return;
        }
        // Chain to the previous hook (e.g. wasm-bindgen-test's) instead of replacing it.
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            console_error(&format!("roller-battery panicked: {info}"));
            previous(info);
        }));
    });
}

/// `defaultParams()`: the built-in case study (SI units) as a plain JS object.
#[wasm_bindgen(js_name = defaultParams)]
pub fn default_params() -> Result<JsValue, JsError> {
    to_js(&Params::default())
}

/// `modal(params)`: linear modes `{ omega, freqHz, tc, shapes, dofs, ratios, ... }`;
/// `shapes` is an Array of Float64Array (one per mode, over the DOFs of `dofs`).
#[wasm_bindgen]
pub fn modal(params: JsValue) -> Result<JsValue, JsError> {
    let p = params_from(params)?;
    let mut r = api::modal(&p).map_err(api_error)?;
    let shapes = std::mem::take(&mut r.shapes);
    let out = to_js(&r)?;
    set(&out, "shapes", &float64_arrays(&shapes))?;
    Ok(out)
}

/// `nonlinearity(params, { modes })`: Γ in the full basis and the one-mode projection, the
/// Table 2 split and the coefficients of eq. (24) per mode.
#[wasm_bindgen]
pub fn nonlinearity(params: JsValue, options: JsValue) -> Result<JsValue, JsError> {
    let p = params_from(params)?;
    let o: api::NonlinearityOptions = options_from(options, &["modes"])?;
    to_js(&api::nonlinearity(&p, &o).map_err(api_error)?)
}

/// `backbone(params, { mode, basis, aMax, n, shapeSigma })`: ω_nl(a) = ω + Γ a² (Fig. 4a) and
/// the nonlinear mode shape at σ = shapeSigma (Fig. 4b–c); `a`, `sigma`, `omegaNl` are
/// Float64Array.
#[wasm_bindgen]
pub fn backbone(params: JsValue, options: JsValue) -> Result<JsValue, JsError> {
    let p = params_from(params)?;
    let o: api::BackboneOptions = options_from(options, &["mode", "basis", "aMax", "n", "shapeSigma"])?;
    let mut r = api::backbone(&p, &o).map_err(api_error)?;
    let a = std::mem::take(&mut r.a);
    let sigma = std::mem::take(&mut r.sigma);
    let omega_nl = std::mem::take(&mut r.omega_nl);
    let out = to_js(&r)?;
    set(&out, "a", &Float64Array::from(&a[..]))?;
    set(&out, "sigma", &Float64Array::from(&sigma[..]))?;
    set(&out, "omegaNl", &Float64Array::from(&omega_nl[..]))?;
    Ok(out)
}

/// `primaryResonance(params, { mode, lambda, xi, sigma: [min, max], n, basis, outputs })`:
/// the closed-form FRC of eq. (33) on both sides of the backbone with stability per point
/// (Jacobian of eq. 32), the fold points, the backbone, and the peak e2 displacements of
/// P8, A2, B1, C along the curve. Arrays are Float64Array (stability: Array of booleans).
#[wasm_bindgen(js_name = primaryResonance)]
pub fn primary_resonance(params: JsValue, options: JsValue) -> Result<JsValue, JsError> {
    let p = params_from(params)?;
    let o: api::PrimaryOptions = options_from(options, &["mode", "lambda", "xi", "sigma", "n", "basis", "outputs"])?;
    let mut r = api::primary_resonance(&p, &o).map_err(api_error)?;
    let branches = std::mem::take(&mut r.branches);
    let out = to_js(&r)?;
    let arr = Array::new();
    for b in &branches {
        let o = Object::new();
        set(&o, "index", &JsValue::from_f64(b.index as f64))?;
        set(&o, "sigma", &Float64Array::from(&b.sigma[..]))?;
        set(&o, "bigOmega", &Float64Array::from(&b.big_omega[..]))?;
        set(&o, "a", &Float64Array::from(&b.a[..]))?;
        set(&o, "phase", &Float64Array::from(&b.phase[..]))?;
        set(&o, "stable", &to_js(&b.stable)?)?;
        if let Some(po) = &b.outputs {
            let q = Object::new();
            set(&q, "p8", &Float64Array::from(&po.p8[..]))?;
            set(&q, "a2", &Float64Array::from(&po.a2[..]))?;
            set(&q, "b1", &Float64Array::from(&po.b1[..]))?;
            set(&q, "c", &Float64Array::from(&po.c[..]))?;
            set(&o, "outputs", &q)?;
        }
        arr.push(&o);
    }
    set(&out, "branches", &arr)?;
    Ok(out)
}

/// `foldLoci(params, { mode, xi: [...], sigma: [min, max], n, basis })`: eq. (34) per ξ, the
/// boundaries of the unstable region (Fig. 7).
#[wasm_bindgen(js_name = foldLoci)]
pub fn fold_loci(params: JsValue, options: JsValue) -> Result<JsValue, JsError> {
    let p = params_from(params)?;
    let o: api::FoldLociOptions = options_from(options, &["mode", "xi", "sigma", "n", "basis"])?;
    to_js(&api::fold_loci(&p, &o).map_err(api_error)?)
}

/// `internalResonance(params, { m, n, excited, sigma2, xi, lambda | sigma1, lambdaRange,
/// sigma1Range, maxSteps })`: 2:1 internal resonance (paper §5.2). Per branch, `param`,
/// `bigOmega`, `am`, `an`, `ratio` (or null), `maxRealEigenvalue` are Float64Array, `state` a
/// Float64Array of 4 values (p_m, q_m, p_n, q_n) per point, `stable` an Array of booleans.
#[wasm_bindgen(js_name = internalResonance)]
pub fn internal_resonance(params: JsValue, options: JsValue) -> Result<JsValue, JsError> {
    let p = params_from(params)?;
    let o: api::InternalOptions = options_from(
        options,
        &["m", "n", "excited", "sigma2", "xi", "lambda", "sigma1", "lambdaRange", "sigma1Range", "maxSteps"],
    )?;
    let mut r = api::internal_resonance(&p, &o).map_err(api_error)?;
    let branches = std::mem::take(&mut r.branches);
    let out = to_js(&r)?;
    let arr = Array::new();
    for b in branches {
        let mut b = b;
        let (param, big_omega, am, an, ratio, mre, state) = (
            std::mem::take(&mut b.param),
            std::mem::take(&mut b.big_omega),
            std::mem::take(&mut b.am),
            std::mem::take(&mut b.an),
            b.ratio.take(),
            std::mem::take(&mut b.max_real_eigenvalue),
            std::mem::take(&mut b.state),
        );
        let o = to_js(&b)?;
        set(&o, "param", &Float64Array::from(&param[..]))?;
        set(&o, "bigOmega", &Float64Array::from(&big_omega[..]))?;
        set(&o, "am", &Float64Array::from(&am[..]))?;
        set(&o, "an", &Float64Array::from(&an[..]))?;
        match ratio {
            Some(v) => set(&o, "ratio", &Float64Array::from(&v[..]))?,
            None => set(&o, "ratio", &JsValue::NULL)?,
        }
        set(&o, "maxRealEigenvalue", &Float64Array::from(&mre[..]))?;
        let flat: Vec<f64> = state.iter().flat_map(|s| s.iter().copied()).collect();
        set(&o, "state", &Float64Array::from(&flat[..]))?;
        arr.push(&o);
    }
    set(&out, "branches", &arr)?;
    Ok(out)
}

/// `internalResonancePresets()`: the paper's cases (Figs. 8–12) as `{ id, title, options }`,
/// the options ready for `internalResonance`.
#[wasm_bindgen(js_name = internalResonancePresets)]
pub fn internal_resonance_presets() -> Result<JsValue, JsError> {
    to_js(&api::internal_resonance_presets())
}

/// `configuration(params, { x, xs })`: positions of P1..P8, A1..A4, B1, B2, C and of the cable
/// nodes (metres, battery frame, relative to C) for the generalized coordinates `x` (Array or
/// Float64Array, DOF order of `modal().dofs`) → `displaced`, and for each state of `xs` →
/// `frames`, through the exact kinematics; with the reference configuration, for drawing.
#[wasm_bindgen]
pub fn configuration(params: JsValue, options: JsValue) -> Result<JsValue, JsError> {
    let p = params_from(params)?;
    let options = typed_to_array(options, "x")?;
    let options = typed_list_to_arrays(options, "xs")?;
    let o: api::ConfigurationOptions = options_from(options, &["x", "xs"])?;
    to_js(&api::configuration(&p, &o).map_err(api_error)?)
}

/// `primaryConfigurations(params, { mode, lambda, xi, bigOmega, samples, basis })`: every
/// steady state of the primary resonance at Ω (three in the multistable range of Fig. 6e–f)
/// with its stability and the battery's configuration at `samples` instants of one period.
#[wasm_bindgen(js_name = primaryConfigurations)]
pub fn primary_configurations(params: JsValue, options: JsValue) -> Result<JsValue, JsError> {
    let p = params_from(params)?;
    let o: api::PrimaryConfigurationOptions = options_from(options, &["mode", "lambda", "xi", "bigOmega", "samples", "basis"])?;
    to_js(&api::primary_configurations(&p, &o).map_err(api_error)?)
}

/// `timeSweep(params, options, onProgress)`: frequency sweep by time integration of the exact
/// equations (paper protocol: 500 periods, Δt = T/40, state carried over, up and down).
/// `onProgress(progress)` (optional) is called after every frequency and every ~5000 steps
/// with `{ done, total, bigOmega, direction, point }`; returning `false` cancels (the call then
/// throws "timeSweep: time sweep cancelled after k frequencies"). Divergence throws an Error
/// naming Ω and t. With `framesAt: Ω`, the points nearest to Ω carry `frames`: the states over
/// their last period (`frameSamples`, default 24), for `configuration(params, { xs: frames })`.
/// `load: "mode"` replaces the roller loads by the generalized force that drives the reported
/// mode only (the single-mode theory's forcing); default `"rollers"`.
#[wasm_bindgen(js_name = timeSweep)]
pub fn time_sweep(params: JsValue, options: JsValue, on_progress: JsValue) -> Result<JsValue, JsError> {
    let p = params_from(params)?;
    let o: api::TimeSweepOptions = options_from(
        options,
        &["omega", "n", "direction", "periods", "stepsPerPeriod", "lambda", "rhoInf", "measurePeriods", "earlyStop", "mode", "framesAt", "frameSamples", "load"],
    )?;
    let cb = if on_progress.is_undefined() || on_progress.is_null() {
        None
    } else {
        Some(on_progress.dyn_into::<js_sys::Function>().map_err(|_| JsError::new("onProgress: must be a function"))?)
    };
    let mut callback_error: Option<String> = None;
    let mut progress = |pr: &crate::integrator::sweep::Progress| -> bool {
        let Some(f) = &cb else { return true };
        let Ok(arg) = to_js(pr) else { return true };
        match f.call1(&JsValue::NULL, &arg) {
            Ok(v) => v.as_bool() != Some(false),
            Err(e) => {
                callback_error = Some(js_message(e));
                false
            }
        }
    };
    let r = api::time_sweep(&p, &o, &mut progress);
    if let Some(m) = callback_error {
        return Err(JsError::new(&format!("onProgress: threw {m}")));
    }
    to_js(&r.map_err(api_error)?)
}

/// `periodicResponse(params, options, onProgress)`: the exact model's periodic responses by
/// harmonic balance (continuation in Ω or λ, Floquet stability, LP/BP/PD/NS, the Ω/2 branches
/// from period doublings, outputs, the truncation check and the asymptotic comparison).
/// Per branch, `bigOmega`, `lambda`, `amplitude`, `maxAngle`, `topShare`, `residual` and the
/// `outputs` are Float64Array, `amplitudes`, `subAmplitudes`, `harmonicContent` Arrays of
/// Float64Array, `multipliers` an Array (per point) of Float64Array [re0, im0, re1, im1, …],
/// `stable` and `maxMultiplier` Arrays (null without stability). `onProgress(progress)`
/// (optional) is called after every point with `{ branch, points, bigOmega, lambda }`;
/// returning `false` stops the continuation (the branch ends with stop "cancelled").
#[wasm_bindgen(js_name = periodicResponse)]
pub fn periodic_response(params: JsValue, options: JsValue, on_progress: JsValue) -> Result<JsValue, JsError> {
    let p = params_from(params)?;
    let o: api::PeriodicOptions = options_from(
        options,
        &[
            "mode", "modes", "lambda", "xi", "omega", "harmonics", "samples", "subharmonic", "load", "continuation", "bigOmega", "lambdaRange", "maxSteps", "maxStep", "stability",
            "stabilitySteps", "outputs", "multipliers", "framesAt", "frameSamples", "compare", "tolerance", "maxAngle", "convergence",
        ],
    )?;
    let cb = if on_progress.is_undefined() || on_progress.is_null() {
        None
    } else {
        Some(on_progress.dyn_into::<js_sys::Function>().map_err(|_| JsError::new("onProgress: must be a function"))?)
    };
    let mut callback_error: Option<String> = None;
    let mut progress = |pr: &api::PeriodicProgress| -> bool {
        let Some(f) = &cb else { return true };
        let Ok(arg) = to_js(pr) else { return true };
        match f.call1(&JsValue::NULL, &arg) {
            Ok(v) => v.as_bool() != Some(false),
            Err(e) => {
                callback_error = Some(js_message(e));
                false
            }
        }
    };
    let r = api::periodic_response(&p, &o, &mut progress);
    if let Some(m) = callback_error {
        return Err(JsError::new(&format!("onProgress: threw {m}")));
    }
    let mut r = r.map_err(api_error)?;
    let branches = std::mem::take(&mut r.branches);
    let out = to_js(&r)?;
    let arr = Array::new();
    for b in branches {
        let mut b = b;
        let (w, l, a, ma, ts, res) = (
            std::mem::take(&mut b.big_omega),
            std::mem::take(&mut b.lambda),
            std::mem::take(&mut b.amplitude),
            std::mem::take(&mut b.max_angle),
            std::mem::take(&mut b.top_share),
            std::mem::take(&mut b.residual),
        );
        let (amps, subs, hc) = (std::mem::take(&mut b.amplitudes), std::mem::take(&mut b.sub_amplitudes), std::mem::take(&mut b.harmonic_content));
        let outs = b.outputs.take();
        let mults = b.multipliers.take();
        let o = to_js(&b)?;
        set(&o, "bigOmega", &Float64Array::from(&w[..]))?;
        set(&o, "lambda", &Float64Array::from(&l[..]))?;
        set(&o, "amplitude", &Float64Array::from(&a[..]))?;
        set(&o, "maxAngle", &Float64Array::from(&ma[..]))?;
        set(&o, "topShare", &Float64Array::from(&ts[..]))?;
        set(&o, "residual", &Float64Array::from(&res[..]))?;
        set(&o, "amplitudes", &float64_arrays(&amps))?;
        set(&o, "subAmplitudes", &float64_arrays(&subs))?;
        set(&o, "harmonicContent", &float64_arrays(&hc))?;
        match outs {
            Some(po) => {
                let q = Object::new();
                set(&q, "p8", &Float64Array::from(&po.p8[..]))?;
                set(&q, "a2", &Float64Array::from(&po.a2[..]))?;
                set(&q, "b1", &Float64Array::from(&po.b1[..]))?;
                set(&q, "c", &Float64Array::from(&po.c[..]))?;
                set(&o, "outputs", &q)?;
            }
            None => set(&o, "outputs", &JsValue::NULL)?,
        }
        match mults {
            Some(ml) => {
                let flat: Vec<Vec<f64>> = ml.iter().map(|pt| pt.iter().flat_map(|c| [c[0], c[1]]).collect()).collect();
                set(&o, "multipliers", &float64_arrays(&flat))?;
            }
            None => set(&o, "multipliers", &JsValue::NULL)?,
        }
        arr.push(&o);
    }
    set(&out, "branches", &arr)?;
    Ok(out)
}

/// `instabilityTongue(params, options, onProgress)`: the exact period-doubling threshold of the
/// Ω-periodic response near Ω ≈ 2ω_m ≈ ω_n (first PD of the force response at each Ω of a
/// grid, the tip refined in Ω) against the asymptotic λ*(Ω). `onProgress({ done, total })`
/// returning `false` stops the scan (the result holds what was done).
#[wasm_bindgen(js_name = instabilityTongue)]
pub fn instability_tongue(params: JsValue, options: JsValue, on_progress: JsValue) -> Result<JsValue, JsError> {
    let p = params_from(params)?;
    let o: api::TongueOptions = options_from(options, &["m", "n", "omega", "points", "refine", "lambdaRange", "harmonics", "xi", "load", "maxSteps"])?;
    let cb = if on_progress.is_undefined() || on_progress.is_null() {
        None
    } else {
        Some(on_progress.dyn_into::<js_sys::Function>().map_err(|_| JsError::new("onProgress: must be a function"))?)
    };
    let mut callback_error: Option<String> = None;
    let mut progress = |done: usize, total: usize| -> bool {
        let Some(f) = &cb else { return true };
        let arg = Object::new();
        let _ = Reflect::set(&arg, &"done".into(), &JsValue::from_f64(done as f64));
        let _ = Reflect::set(&arg, &"total".into(), &JsValue::from_f64(total as f64));
        match f.call1(&JsValue::NULL, &arg) {
            Ok(v) => v.as_bool() != Some(false),
            Err(e) => {
                callback_error = Some(js_message(e));
                false
            }
        }
    };
    let r = api::instability_tongue(&p, &o, &mut progress);
    if let Some(m) = callback_error {
        return Err(JsError::new(&format!("onProgress: threw {m}")));
    }
    to_js(&r.map_err(api_error)?)
}

// ---------------------------------------------------------------------------------------------
// Conversion helpers (private; reuse them for every new binding).

/// A copy of the options object with the typed array under `key` (if any) as a plain Array,
/// so that serde reads it as a sequence.
fn typed_to_array(options: JsValue, key: &str) -> Result<JsValue, JsError> {
    if !is_plain_object(&options) {
        return Ok(options);
    }
    let v = Reflect::get(&options, &JsValue::from_str(key)).unwrap_or(JsValue::UNDEFINED);
    if let Some(t) = v.dyn_ref::<Float64Array>() {
        let copy = Object::assign(&Object::new(), options.unchecked_ref::<Object>());
        let arr: Array = t.to_vec().into_iter().map(JsValue::from_f64).collect();
        set(&copy, key, &arr)?;
        return Ok(copy.into());
    }
    Ok(options)
}

/// As [`typed_to_array`] for an Array of typed arrays under `key`.
fn typed_list_to_arrays(options: JsValue, key: &str) -> Result<JsValue, JsError> {
    if !is_plain_object(&options) {
        return Ok(options);
    }
    let v = Reflect::get(&options, &JsValue::from_str(key)).unwrap_or(JsValue::UNDEFINED);
    if !Array::is_array(&v) {
        return Ok(options);
    }
    let list = Array::from(&v);
    let out = Array::new();
    for item in list.iter() {
        match item.dyn_ref::<Float64Array>() {
            Some(t) => out.push(&t.to_vec().into_iter().map(JsValue::from_f64).collect::<Array>()),
            None => out.push(&item),
        };
    }
    let copy = Object::assign(&Object::new(), options.unchecked_ref::<Object>());
    set(&copy, key, &out)?;
    Ok(copy.into())
}

/// Rust → plain JS value (objects, arrays, numbers; no `Map`, no `BigInt`).
fn to_js<T: Serialize + ?Sized>(v: &T) -> Result<JsValue, JsError> {
    v.serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(|e| {
            JsError::new(&format!(
                "internal: cannot convert the result to JS: {}",
                js_message(e.into())
            ))
        })
}

/// An [`ApiError`] as a thrown JS `Error` (its message already starts with the field).
fn api_error(e: ApiError) -> JsError {
    JsError::new(&e.message)
}

/// Options object (or `undefined` for all defaults) → `T`: only the listed keys are allowed;
/// errors start with `options` and name the key. Value rules are checked by `crate::api`.
fn options_from<T: DeserializeOwned>(v: JsValue, known: &[&str]) -> Result<T, JsError> {
    let v = if v.is_undefined() || v.is_null() { Object::new().into() } else { v };
    if !is_plain_object(&v) {
        return Err(JsError::new(&format!("options: must be a plain object (got {})", describe(&v))));
    }
    for key in Object::keys(v.unchecked_ref::<Object>()).iter() {
        let k = key.as_string().unwrap_or_default();
        if !known.contains(&k.as_str()) {
            return Err(JsError::new(&format!("options.{k}: unknown option (expected one of: {})", known.join(", "))));
        }
    }
    serde_wasm_bindgen::from_value::<T>(v.clone()).map_err(|e| {
        let msg = js_message(e.into());
        // serde names the field in backticks for a missing field; for a wrong value, find the key
        // whose removal makes the error go away (or turn into "missing field `key`").
        let mut field = msg.split('`').nth(1).filter(|f| known.contains(f)).map(|f| f.to_string());
        if field.is_none() {
            for key in Object::keys(v.unchecked_ref::<Object>()).iter() {
                let k = key.as_string().unwrap_or_default();
                let copy = Object::assign(&Object::new(), v.unchecked_ref::<Object>());
                let _ = Reflect::delete_property(&copy, &key);
                match serde_wasm_bindgen::from_value::<T>(copy.into()) {
                    Ok(_) => field = Some(k),
                    Err(e2) => {
                        if js_message(e2.into()).contains(&format!("`{k}`")) {
                            field = Some(k);
                        }
                    }
                }
                if field.is_some() {
                    break;
                }
            }
        }
        let field = field.map(|f| format!("options.{f}")).unwrap_or_else(|| "options".into());
        JsError::new(&format!("{field}: {msg}"))
    })
}

/// JS object → [`Params`], with errors naming the field (`params.hP[3]: invalid type ...`).
fn params_from(v: JsValue) -> Result<Params, JsError> {
    from_js(v, "params", &Params::default())
}

/// JS value → `T`, checked against `template` (a complete value of `T`, e.g. its default):
/// - `v` must be a plain object;
/// - no key that `template` lacks (serde_wasm_bindgen reads only the declared fields, so
///   `deny_unknown_fields` alone would never fire), recursively in nested objects;
/// - arrays must have the template's length (serde_wasm_bindgen ignores extra elements);
/// - a serde error is located by substituting the user's values into the template one field
///   at a time, so that the message names the field even for "invalid type" errors.
fn from_js<T: DeserializeOwned + Serialize>(
    v: JsValue,
    name: &str,
    template: &T,
) -> Result<T, JsError> {
    if !is_plain_object(&v) {
        return Err(JsError::new(&format!(
            "{name}: must be a plain object (got {})",
            describe(&v)
        )));
    }
    let tmpl = to_js(template)?;
    check_shape(&v, &tmpl, name)?;
    match serde_wasm_bindgen::from_value::<T>(v.clone()) {
        Ok(t) => Ok(t),
        Err(e) => {
            let msg = js_message(e.into());
            let mut path = Vec::new();
            let field = if locate::<T>(&tmpl, &mut path, &v, &tmpl) {
                format_path(name, &path)
            } else {
                name.to_string()
            };
            Err(JsError::new(&format!("{field}: {msg}")))
        }
    }
}

/// Unknown keys and array lengths, recursively.
fn check_shape(v: &JsValue, tmpl: &JsValue, path: &str) -> Result<(), JsError> {
    if Array::is_array(tmpl) {
        if let Some(a) = v.dyn_ref::<Array>() {
            let want = tmpl.unchecked_ref::<Array>().length();
            if a.length() != want {
                return Err(JsError::new(&format!(
                    "{path}: must be an array of length {want} (got length {})",
                    a.length()
                )));
            }
        }
        return Ok(());
    }
    if !is_plain_object(tmpl) || !is_plain_object(v) {
        return Ok(());
    }
    for key in Object::keys(v.unchecked_ref::<Object>()).iter() {
        let k = key.as_string().unwrap_or_default();
        let child = format!("{path}.{k}");
        let has = Reflect::has(tmpl, &key).unwrap_or(false);
        if !has {
            let known: Vec<String> = Object::keys(tmpl.unchecked_ref::<Object>())
                .iter()
                .filter_map(|k| k.as_string())
                .collect();
            return Err(JsError::new(&format!(
                "{child}: unknown field (expected one of: {})",
                known.join(", ")
            )));
        }
        let tv = Reflect::get(tmpl, &key).unwrap_or(JsValue::UNDEFINED);
        let uv = Reflect::get(v, &key).unwrap_or(JsValue::UNDEFINED);
        check_shape(&uv, &tv, &child)?;
    }
    Ok(())
}

/// Find the first field of `user` (at `path` below `root`) whose value, put into the template,
/// makes deserialization fail; descend into objects and arrays. Returns false if none does.
fn locate<T: DeserializeOwned>(
    root: &JsValue,
    path: &mut Vec<String>,
    user: &JsValue,
    tmpl: &JsValue,
) -> bool {
    if !tmpl.is_object() || !user.is_object() {
        return false;
    }
    for key in Object::keys(tmpl.unchecked_ref::<Object>()).iter() {
        let k = key.as_string().unwrap_or_default();
        let uv = Reflect::get(user, &key).unwrap_or(JsValue::UNDEFINED);
        path.push(k);
        let candidate = set_path(root, path, &uv);
        if serde_wasm_bindgen::from_value::<T>(candidate).is_err() {
            let tv = Reflect::get(tmpl, &key).unwrap_or(JsValue::UNDEFINED);
            locate::<T>(root, path, &uv, &tv);
            return true;
        }
        path.pop();
    }
    false
}

/// Copy of `root` with the value at `path` replaced (shallow copies along the path only).
fn set_path(root: &JsValue, path: &[String], value: &JsValue) -> JsValue {
    let Some((head, rest)) = path.split_first() else {
        return value.clone();
    };
    let copy: JsValue = if Array::is_array(root) {
        Array::from(root).slice(0, u32::MAX).into()
    } else {
        Object::assign(&Object::new(), root.unchecked_ref::<Object>()).into()
    };
    let key = JsValue::from_str(head);
    let inner = Reflect::get(root, &key).unwrap_or(JsValue::UNDEFINED);
    let _ = Reflect::set(&copy, &key, &set_path(&inner, rest, value));
    copy
}

/// `params`, `["hP", "3"]` → `params.hP[3]`.
fn format_path(name: &str, path: &[String]) -> String {
    let mut s = name.to_string();
    for p in path {
        if !p.is_empty() && p.bytes().all(|b| b.is_ascii_digit()) {
            s.push_str(&format!("[{p}]"));
        } else {
            s.push('.');
            s.push_str(p);
        }
    }
    s
}

fn is_plain_object(v: &JsValue) -> bool {
    v.is_object() && !Array::is_array(v) && !v.is_function()
}

fn describe(v: &JsValue) -> String {
    if v.is_undefined() {
        "undefined".into()
    } else if v.is_null() {
        "null".into()
    } else if Array::is_array(v) {
        "an array".into()
    } else {
        v.js_typeof().as_string().unwrap_or_else(|| "?".into())
    }
}

/// Message of a JS `Error` (without the "Error: " prefix of `String(err)`).
fn js_message(e: JsValue) -> String {
    match e.dyn_ref::<js_sys::Error>() {
        Some(err) => String::from(err.message()),
        None => e.as_string().unwrap_or_else(|| format!("{e:?}")),
    }
}

fn set(obj: &JsValue, key: &str, value: &JsValue) -> Result<(), JsError> {
    Reflect::set(obj, &JsValue::from_str(key), value)
        .map(|_| ())
        .map_err(|e| JsError::new(&format!("internal: cannot set {key}: {}", js_message(e))))
}

/// `Vec<Vec<f64>>` → JS Array of Float64Array.
fn float64_arrays(rows: &[Vec<f64>]) -> JsValue {
    let arr = Array::new_with_length(rows.len() as u32);
    for (i, row) in rows.iter().enumerate() {
        arr.set(i as u32, Float64Array::from(&row[..]).into());
    }
    arr.into()
}
