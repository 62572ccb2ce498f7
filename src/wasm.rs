//! WebAssembly bindings (wasm32 only): the JS API of SPEC §5.
//!
//! This module only converts and forwards: JS values in → [`crate::api`] → JS values out.
//! Outputs are plain JS objects (not `Map`s) built with
//! [`serde_wasm_bindgen::Serializer::json_compatible`]. Every failure is a thrown `Error`
//! whose message starts with the offending field (`params.cableTension: must be > 0 ...`).
//!
//! # How a binding reads its inputs (every new binding must do the same)
//!
//! A caller's value may have getters, be a `Proxy`, or be a class instance; a JS exception
//! raised while wasm code reads it (through serde-wasm-bindgen or a js-sys import declared
//! without `catch`, e.g. `Object::keys`, `Reflect::get`, `instanceof`) unwinds through the wasm
//! frames without restoring wasm-bindgen's shadow stack pointer, and after a few hundred such
//! calls the instance is corrupted for good (`RuntimeError: memory access out of bounds` from
//! every export). Therefore:
//!
//! 1. **Never touch a caller's value from Rust** (no `Reflect::get`, `Object::keys`,
//!    `dyn_into`/`instanceof`, `serde_wasm_bindgen::from_value` on it). Read it once with
//!    [`params_in`] / [`options_in`] (or [`plain_in`] for another shape). They call
//!    `rb_snapshot` (`src/snapshot.js`), one JS function that copies the value into plain data
//!    (finite numbers, strings, booleans, null, arrays and typed arrays, plain objects; anything
//!    else becomes a described marker) inside try/catch, with a depth, size and string-length
//!    cap, and returns it as text. A getter, `Proxy` trap or anything else that throws becomes
//!    `params.mTb: could not be read (threw Error: boom)`. Only inert data reaches Rust.
//! 2. The text is read into the API struct by [`crate::api::input::read`], which names every
//!    field in plain words (`options.mode: must be a whole number >= 0 (got 1.5)`) and rejects
//!    every unknown key, whatever its name. Value ranges are checked by `crate::api`.
//! 3. A callback (`onProgress`) goes through [`ProgressCallback`]: checked with `is_function()`
//!    (typeof, never `instanceof`), called only through `Function::call1` (which catches), its
//!    result read only with `as_bool` (only a literal `false` cancels), what it threw described
//!    by `rb_describe_thrown` (which catches too).
//! 4. Results go out through [`out`] (or [`check_finite`] before moving arrays out), which
//!    turns a NaN or ±Infinity anywhere in a result into an error instead of returning it.
//!
//! Pattern for a new function (e.g. `periodicResponse(params, options, onProgress)`):
//! ```ignore
//! #[wasm_bindgen(js_name = periodicResponse)]
//! pub fn periodic_response(params: JsValue, options: JsValue, on_progress: JsValue) -> Result<JsValue, JsError> {
//!     let p = params_in(&params)?;
//!     let o: api::PeriodicOptions = options_in(&options)?;
//!     let mut cb = ProgressCallback::new(&on_progress)?; // throttled; only `false` cancels
//!     let r = api::periodic_response(&p, &o, &mut |pr| cb.call(pr));
//!     cb.finish()?; // "onProgress: threw …" if the callback threw
//!     out(&r.map_err(api_error)?, "options")
//! }
//! ```
//! (its progress type implements [`HasPoint`]; the fuzz suite, `tests/fuzz/exports.mjs`,
//! needs one entry for it.)

use crate::api::input::{self, Plain, Segment};
use crate::api::{self, ApiError};
use crate::model::Params;
use crate::text::{truncate, MAX_MESSAGE_CHARS};
use js_sys::{Array, Float64Array, Object, Reflect};
use serde::de::DeserializeOwned;
use serde::Serialize;
use std::cell::{Cell, RefCell};
use std::rc::Rc;
use std::sync::Once;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

/// Deepest nesting a snapshot copies (params.damping.thetaA[i] is 3 deep).
const MAX_DEPTH: u32 = 12;
/// Most values (array elements and object keys, all levels) in one snapshot.
const MAX_VALUES: u32 = 500_000;
/// Longest string or key in a snapshot.
const MAX_STRING: u32 = 1000;
/// Shortest time between two partial progress calls of a long computation [ms].
const PROGRESS_INTERVAL_MS: f64 = 10.0;

#[wasm_bindgen(module = "/src/snapshot.js")]
extern "C" {
    #[wasm_bindgen(catch)]
    fn rb_snapshot(value: &JsValue, max_depth: u32, max_values: u32, max_string: u32) -> Result<String, JsValue>;
    #[wasm_bindgen(catch)]
    fn rb_describe_thrown(e: &JsValue) -> Result<String, JsValue>;
}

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

// TypeScript declarations of every input and output type, generated from the Rust structs
// (src/api/typescript.rs, checked up to date by its unit test); the bindings below name them.
#[wasm_bindgen(typescript_custom_section)]
const API_TYPES: &'static str = include_str!("api/generated/typescript.d.ts");

/// `defaultParams()`: the built-in case study (SI units) as a plain JS object.
#[wasm_bindgen(js_name = defaultParams, unchecked_return_type = "Params")]
pub fn default_params() -> Result<JsValue, JsError> {
    to_js(&Params::default())
}

/// `version()`: the crate version of this build (for reports and exports).
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}

/// `caseStudies()`: the named parameter sets `{ id, name, reproduces, givesUp, params }`, the
/// default (`joint-fit`, = `defaultParams()`) first.
#[wasm_bindgen(js_name = caseStudies, unchecked_return_type = "CaseStudy[]")]
pub fn case_studies() -> Result<JsValue, JsError> {
    to_js(&api::cases::case_studies())
}

/// `memoryBytes()`: the size of this instance's wasm linear memory in bytes (a diagnostic:
/// the fuzz suite checks that it stays bounded; wasm memory never shrinks).
#[wasm_bindgen(js_name = memoryBytes)]
pub fn memory_bytes() -> f64 {
    wasm_bindgen::memory().unchecked_into::<js_sys::WebAssembly::Memory>().buffer().unchecked_into::<js_sys::ArrayBuffer>().byte_length() as f64
}

/// `modal(params)`: linear modes `{ omega, freqHz, tc, shapes, dofs, ratios, ... }`;
/// `shapes` is an Array of Float64Array (one per mode, over the DOFs of `dofs`).
#[wasm_bindgen(unchecked_return_type = "ModalResult")]
pub fn modal(#[wasm_bindgen(unchecked_param_type = "Params")] params: JsValue) -> Result<JsValue, JsError> {
    let p = params_in(&params)?;
    let mut r = api::modal(&p).map_err(api_error)?;
    check_finite(&r, "params")?;
    let shapes = std::mem::take(&mut r.shapes);
    let out = to_js(&r)?;
    set(&out, "shapes", &float64_arrays(&shapes))?;
    Ok(out)
}

/// `nonlinearity(params, { modes })`: Γ in the full basis and the one-mode projection, the
/// Table 2 split and the coefficients of eq. (24) per mode.
#[wasm_bindgen(unchecked_return_type = "NonlinearityResult")]
pub fn nonlinearity(#[wasm_bindgen(unchecked_param_type = "Params")] params: JsValue, #[wasm_bindgen(unchecked_param_type = "Partial<NonlinearityOptions>")] options: JsValue) -> Result<JsValue, JsError> {
    let p = params_in(&params)?;
    let o: api::NonlinearityOptions = options_in(&options)?;
    out(&api::nonlinearity(&p, &o).map_err(api_error)?, "options")
}

/// `backbone(params, { mode, basis, aMax, n, shapeSigma })`: ω_nl(a) = ω + Γ a² (Fig. 4a) and
/// the nonlinear mode shape at σ = shapeSigma (Fig. 4b–c); `a`, `sigma`, `omegaNl` are
/// Float64Array.
#[wasm_bindgen(unchecked_return_type = "BackboneResult")]
pub fn backbone(#[wasm_bindgen(unchecked_param_type = "Params")] params: JsValue, #[wasm_bindgen(unchecked_param_type = "Partial<BackboneOptions>")] options: JsValue) -> Result<JsValue, JsError> {
    let p = params_in(&params)?;
    let o: api::BackboneOptions = options_in(&options)?;
    let mut r = api::backbone(&p, &o).map_err(api_error)?;
    check_finite(&r, "options")?;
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
#[wasm_bindgen(js_name = primaryResonance, unchecked_return_type = "PrimaryResult")]
pub fn primary_resonance(#[wasm_bindgen(unchecked_param_type = "Params")] params: JsValue, #[wasm_bindgen(unchecked_param_type = "Partial<PrimaryOptions>")] options: JsValue) -> Result<JsValue, JsError> {
    let p = params_in(&params)?;
    let o: api::PrimaryOptions = options_in(&options)?;
    let mut r = api::primary_resonance(&p, &o).map_err(api_error)?;
    check_finite(&r, "options")?;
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
        if let Some(rs) = &b.rollers {
            set(&o, "rollers", &roller_series(rs)?)?;
        }
        arr.push(&o);
    }
    set(&out, "branches", &arr)?;
    Ok(out)
}

/// A branch's roller loads: margins and load ratios as Float64Array, min and max forces as
/// Arrays of Float64Array (8 per point).
fn roller_series(rs: &api::RollerSeries) -> Result<JsValue, JsError> {
    let q = Object::new();
    let rows = |v: &[[f64; 8]]| float64_arrays(&v.iter().map(|r| r.to_vec()).collect::<Vec<_>>());
    set(&q, "min", &rows(&rs.min))?;
    set(&q, "max", &rows(&rs.max))?;
    set(&q, "margin", &Float64Array::from(&rs.margin[..]))?;
    set(&q, "loadRatio", &Float64Array::from(&rs.load_ratio[..]))?;
    set(&q, "criticalRoller", &to_js(&rs.critical_roller)?)?;
    set(&q, "valid", &to_js(&rs.valid)?)?;
    Ok(q.into())
}

/// `foldLoci(params, { mode, xi: [...], sigma: [min, max], n, basis })`: eq. (34) per ξ, the
/// boundaries of the unstable region (Fig. 7).
#[wasm_bindgen(js_name = foldLoci, unchecked_return_type = "FoldLociResult")]
pub fn fold_loci(#[wasm_bindgen(unchecked_param_type = "Params")] params: JsValue, #[wasm_bindgen(unchecked_param_type = "Partial<FoldLociOptions>")] options: JsValue) -> Result<JsValue, JsError> {
    let p = params_in(&params)?;
    let o: api::FoldLociOptions = options_in(&options)?;
    out(&api::fold_loci(&p, &o).map_err(api_error)?, "options")
}

/// `paperClaims(params, { exact })`: the paper's claims about its case for these parameters,
/// `{ claims: [{ id, figure, paper, ours, value, margin, holds }], holding }` (issue 14).
#[wasm_bindgen(js_name = paperClaims, unchecked_return_type = "PaperClaimsResult")]
pub fn paper_claims(#[wasm_bindgen(unchecked_param_type = "Params")] params: JsValue, #[wasm_bindgen(unchecked_param_type = "Partial<PaperClaimsOptions>")] options: JsValue) -> Result<JsValue, JsError> {
    let p = params_in(&params)?;
    let o: api::PaperClaimsOptions = options_in(&options)?;
    out(&api::paper_claims(&p, &o).map_err(api_error)?, "options")
}

/// `fitDamping(params, { ratiosPct })`: the dashpots that give modes 1..k the modal damping
/// ratios ζ [%] (issue 25): `{ damping, targetPct, achievedPct, exactPct, worstRelative, note }`.
#[wasm_bindgen(js_name = fitDamping, unchecked_return_type = "FitDampingResult")]
pub fn fit_damping(#[wasm_bindgen(unchecked_param_type = "Params")] params: JsValue, #[wasm_bindgen(unchecked_param_type = "FitDampingOptions")] options: JsValue) -> Result<JsValue, JsError> {
    let p = params_in(&params)?;
    let o: api::FitDampingOptions = options_in(&options)?;
    out(&api::fit_damping(&p, &o).map_err(api_error)?, "options")
}

/// `modalForces(params, { modes, tolerance })`: the complex modal forces of the roller loads
/// per mode and their range over a ± position tolerance [m] of every roller (issue 14).
#[wasm_bindgen(js_name = modalForces, unchecked_return_type = "ModalForcesResult")]
pub fn modal_forces(#[wasm_bindgen(unchecked_param_type = "Params")] params: JsValue, #[wasm_bindgen(unchecked_param_type = "Partial<ModalForcesOptions>")] options: JsValue) -> Result<JsValue, JsError> {
    let p = params_in(&params)?;
    let o: api::ModalForcesOptions = options_in(&options)?;
    out(&api::modal_forces(&p, &o).map_err(api_error)?, "options")
}

/// `internalResonance(params, { m, n, excited, sigma2, xi, lambda | sigma1, lambdaRange,
/// sigma1Range, maxSteps })`: 2:1 internal resonance (paper §5.2). Per branch, `param`,
/// `bigOmega`, `am`, `an`, `ratio` (or null), `maxRealEigenvalue` are Float64Array, `state` a
/// Float64Array of 4 values (p_m, q_m, p_n, q_n) per point, `stable` an Array of booleans.
#[wasm_bindgen(js_name = internalResonance, unchecked_return_type = "InternalResult")]
pub fn internal_resonance(#[wasm_bindgen(unchecked_param_type = "Params")] params: JsValue, #[wasm_bindgen(unchecked_param_type = "Partial<InternalOptions>")] options: JsValue) -> Result<JsValue, JsError> {
    let p = params_in(&params)?;
    let o: api::InternalOptions = options_in(&options)?;
    let mut r = api::internal_resonance(&p, &o).map_err(api_error)?;
    check_finite(&r, "options")?;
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
#[wasm_bindgen(js_name = internalResonancePresets, unchecked_return_type = "InternalPreset[]")]
pub fn internal_resonance_presets() -> Result<JsValue, JsError> {
    to_js(&api::internal_resonance_presets())
}

/// `configuration(params, { x, xs })`: positions of P1..P8, A1..A4, B1, B2, C and of the cable
/// nodes (metres, battery frame, relative to C) for the generalized coordinates `x` (Array or
/// Float64Array, DOF order of `modal().dofs`) → `displaced`, and for each state of `xs` →
/// `frames`, through the exact kinematics; with the reference configuration, for drawing.
#[wasm_bindgen(unchecked_return_type = "ConfigurationResult")]
pub fn configuration(#[wasm_bindgen(unchecked_param_type = "Params")] params: JsValue, #[wasm_bindgen(unchecked_param_type = "Partial<ConfigurationOptions>")] options: JsValue) -> Result<JsValue, JsError> {
    let p = params_in(&params)?;
    let o: api::ConfigurationOptions = options_in(&options)?;
    out(&api::configuration(&p, &o).map_err(api_error)?, "options")
}

/// `rollerLoads(params, { x | xs | states })`: contact forces N_i = N_i,static + K_i f_c Δ_i [N]
/// of the rollers P1..P8 for one state `x` (→ `forces`, `deflections`), for each state of `xs`
/// (→ `forcesXs`, and `stats` over them as samples of one motion: min, max, amplitude, lift-off
/// margin min N/N_static, load ratio max N/allowable) and for each motion of `states` (a list of
/// lists of states → `motions`). The static loads come from `params.staticLoads`.
#[wasm_bindgen(js_name = rollerLoads, unchecked_return_type = "RollerLoadResult")]
pub fn roller_loads(#[wasm_bindgen(unchecked_param_type = "Params")] params: JsValue, #[wasm_bindgen(unchecked_param_type = "Partial<RollerLoadOptions>")] options: JsValue) -> Result<JsValue, JsError> {
    let p = params_in(&params)?;
    let o: api::RollerLoadOptions = options_in(&options)?;
    out(&api::roller_loads(&p, &o).map_err(api_error)?, "options")
}

/// `primaryConfigurations(params, { mode, lambda, xi, bigOmega, samples, basis })`: every
/// steady state of the primary resonance at Ω (three in the multistable range of Fig. 6e–f)
/// with its stability and the battery's configuration at `samples` instants of one period.
#[wasm_bindgen(js_name = primaryConfigurations, unchecked_return_type = "PrimaryConfigurationResult")]
pub fn primary_configurations(#[wasm_bindgen(unchecked_param_type = "Params")] params: JsValue, #[wasm_bindgen(unchecked_param_type = "Partial<PrimaryConfigurationOptions>")] options: JsValue) -> Result<JsValue, JsError> {
    let p = params_in(&params)?;
    let o: api::PrimaryConfigurationOptions = options_in(&options)?;
    out(&api::primary_configurations(&p, &o).map_err(api_error)?, "options")
}

/// `timeSweep(params, options, onProgress)`: frequency sweep by time integration of the exact
/// equations (paper protocol: 500 periods, Δt = T/40, state carried over, up and down).
/// `onProgress(progress)` (optional) is called after every frequency (`point` set) and, in
/// between, about every 10 ms of work (`point: null`), with `{ done, total, bigOmega,
/// direction, stepsDone, stepsPlanned, point }`. Returning exactly `false` cancels, on any
/// call including the last one (the call then throws "onProgress: returned false: the time
/// sweep was cancelled after k of n frequencies"); any other value (`undefined`, `true`, …)
/// continues. If it throws, the sweep stops with "onProgress: threw …". An integration
/// failure names `options.stepsPerPeriod`, with Ω and t. With `framesAt: Ω`, the points
/// nearest to Ω carry `frames`: the states over their last period (`frameSamples`, default
/// 24), for `configuration(params, { xs: frames })`. `load: "mode"` replaces the roller loads
/// by the generalized force that drives the reported mode only (the single-mode theory's
/// forcing); default `"rollers"`.
#[wasm_bindgen(js_name = timeSweep, unchecked_return_type = "TimeSweepResult")]
pub fn time_sweep(#[wasm_bindgen(unchecked_param_type = "Params")] params: JsValue, #[wasm_bindgen(unchecked_param_type = "Partial<TimeSweepOptions>")] options: JsValue, #[wasm_bindgen(unchecked_param_type = "((progress: Progress) => unknown) | undefined")] on_progress: JsValue) -> Result<JsValue, JsError> {
    let p = params_in(&params)?;
    let o: api::TimeSweepOptions = options_in(&options)?;
    let mut cb = ProgressCallback::new(&on_progress)?;
    let r = api::time_sweep(&p, &o, &mut |pr| cb.call(pr));
    cb.finish()?;
    out(&r.map_err(api_error)?, "options")
}

/// `periodicResponse(params, options, onProgress)`: the exact model's periodic responses by
/// harmonic balance (continuation in Ω or λ, Floquet stability, LP/BP/PD/NS, the Ω/2 branches
/// from period doublings, outputs, the truncation check and the asymptotic comparison).
/// Per branch, `bigOmega`, `lambda`, `amplitude`, `maxAngle`, `topShare`, `residual` and the
/// `outputs` are Float64Array, `amplitudes`, `subAmplitudes`, `harmonicContent` Arrays of
/// Float64Array, `multipliers` an Array (per point) of Float64Array [re0, im0, re1, im1, …],
/// `stable` and `maxMultiplier` Arrays (null without stability), `contact` (per point and
/// roller: `contactFraction`, `maxGapMm`, `landingForceKn` Arrays of Float64Array(8),
/// `minForceKn` a Float64Array, `minForceRoller` an Array). `onProgress(progress)`
/// (optional) is called after every point with `{ branch, points, bigOmega, lambda, stage,
/// stabilitySteps, harmonics }` and, in between (before the first point, inside a point's
/// Newton iterations and monodromy), about every 10 ms of work with the last report
/// ([`crate::heartbeat`]); returning exactly `false` from any call stops the computation
/// within one factorization (the branch ends with stop "cancelled"; measured natively at
/// H = 25: 3–4 ms after the `false`).
#[wasm_bindgen(js_name = periodicResponse, unchecked_return_type = "PeriodicResult")]
pub fn periodic_response(#[wasm_bindgen(unchecked_param_type = "Params")] params: JsValue, #[wasm_bindgen(unchecked_param_type = "Partial<PeriodicOptions>")] options: JsValue, #[wasm_bindgen(unchecked_param_type = "((progress: PeriodicProgress) => unknown) | undefined")] on_progress: JsValue) -> Result<JsValue, JsError> {
    let p = params_in(&params)?;
    let o: api::PeriodicOptions = options_in(&options)?;
    let mut cb = ProgressCallback::new(&on_progress)?;
    let beat = cb.heartbeat(&api::PeriodicProgress::starting(&o));
    let r = api::periodic_response(&p, &o, &mut |pr| cb.call(pr));
    drop(beat);
    cb.finish()?;
    let mut r = r.map_err(api_error)?;
    check_finite(&r, "options")?;
    let branches = std::mem::take(&mut r.branches);
    let res = to_js(&r)?;
    let arr = Array::new();
    for b in branches {
        let mut b = b;
        let (w, l, a, ma, ts, rs) = (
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
        let contact = std::mem::take(&mut b.contact);
        let o = to_js(&b)?;
        {
            let q = Object::new();
            let rows = |v: &[[f64; 8]]| float64_arrays(&v.iter().map(|r| r.to_vec()).collect::<Vec<_>>());
            set(&q, "contactFraction", &rows(&contact.contact_fraction))?;
            set(&q, "maxGapMm", &rows(&contact.max_gap_mm))?;
            set(&q, "landingForceKn", &rows(&contact.landing_force_kn))?;
            set(&q, "minForceKn", &Float64Array::from(&contact.min_force_kn[..]))?;
            set(&q, "minForceRoller", &to_js(&contact.min_force_roller)?)?;
            set(&o, "contact", &q)?;
        }
        set(&o, "bigOmega", &Float64Array::from(&w[..]))?;
        set(&o, "lambda", &Float64Array::from(&l[..]))?;
        set(&o, "amplitude", &Float64Array::from(&a[..]))?;
        set(&o, "maxAngle", &Float64Array::from(&ma[..]))?;
        set(&o, "topShare", &Float64Array::from(&ts[..]))?;
        set(&o, "residual", &Float64Array::from(&rs[..]))?;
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
    set(&res, "branches", &arr)?;
    Ok(res)
}

/// `instabilityTongue(params, options, onProgress)`: the exact period-doubling threshold of the
/// Ω-periodic response near Ω ≈ 2ω_m ≈ ω_n (first PD of the force response at each Ω of a
/// grid, the tip refined in Ω) against the asymptotic λ*(Ω). `onProgress({ done, total })`
/// after each force response and, inside one, about every 10 ms of work (the last report
/// again, `{ done: 0, total }` before the first); returning exactly `false` stops the scan
/// (the result holds what was done).
#[wasm_bindgen(js_name = instabilityTongue, unchecked_return_type = "TongueResult")]
pub fn instability_tongue(#[wasm_bindgen(unchecked_param_type = "Params")] params: JsValue, #[wasm_bindgen(unchecked_param_type = "Partial<TongueOptions>")] options: JsValue, #[wasm_bindgen(unchecked_param_type = "((progress: TongueProgress) => unknown) | undefined")] on_progress: JsValue) -> Result<JsValue, JsError> {
    let p = params_in(&params)?;
    let o: api::TongueOptions = options_in(&options)?;
    let mut cb = ProgressCallback::new(&on_progress)?;
    let beat = cb.heartbeat(&api::TongueProgress { done: 0, total: o.points + o.refine });
    let r = api::instability_tongue(&p, &o, &mut |done, total| cb.call(&api::TongueProgress { done, total }));
    drop(beat);
    cb.finish()?;
    out(&r.map_err(api_error)?, "options")
}

impl HasPoint for api::PeriodicProgress {
    fn has_point(&self) -> bool {
        self.is_point()
    }
}

impl HasPoint for api::TongueProgress {
    fn has_point(&self) -> bool {
        true
    }
}

// ---------------------------------------------------------------------------------------------
// Boundary helpers (reuse them for every new binding: see the module documentation).

/// Inert plain data from a caller's value (module documentation, rule 1): the snapshot, or an
/// Error naming the part that could not be read (`params.mTb: could not be read (threw …)`).
pub fn plain_in(v: &JsValue, root: &str) -> Result<Plain, JsError> {
    let text = rb_snapshot(v, MAX_DEPTH, MAX_VALUES, MAX_STRING).map_err(|e| error(&format!("{root}: could not be read ({})", thrown(&e))))?;
    if let Some(json) = text.strip_prefix('J') {
        return Plain::from_snapshot(json).map_err(|m| error(&m));
    }
    let rest = text.strip_prefix('E').unwrap_or("");
    let (path, reason): (Vec<serde_json::Value>, String) =
        serde_json::from_str(rest).unwrap_or_else(|_| (Vec::new(), "could not be read".to_string()));
    let segs: Vec<Segment> = path
        .into_iter()
        .map(|s| match s {
            serde_json::Value::Number(n) => Segment::Index(n.as_u64().unwrap_or(0) as usize),
            serde_json::Value::String(k) => Segment::Key(k),
            other => Segment::Key(other.to_string()),
        })
        .collect();
    Err(error(&format!("{}: {reason}", input::path_string(root, &segs))))
}

/// `params` → [`Params`] (snapshot, then [`input::read`]; the value rules are
/// `Params::validate`'s, applied by every API call).
pub fn params_in(v: &JsValue) -> Result<Params, JsError> {
    input::read(&plain_in(v, "params")?, "params", false).map_err(|e| error(&e.to_string()))
}

/// `options` (`undefined` or `null`: all defaults) → `T`: every unknown key is rejected, every
/// error names the option. The value rules are checked by `crate::api`.
pub fn options_in<T: DeserializeOwned>(v: &JsValue) -> Result<T, JsError> {
    input::read(&plain_in(v, "options")?, "options", true).map_err(|e| error(&e.to_string()))
}

/// A progress callback (`onProgress`): `undefined` or `null` for none, else a function, called
/// through `Function::call1` (which catches) at most every [`PROGRESS_INTERVAL_MS`] for
/// partial reports and always for finished points; only a returned `false` cancels.
///
/// Its [`ProgressCallback::heartbeat`] also serves [`crate::heartbeat`]: while installed, the
/// numerical loops' beats call the function again with the last report (or a first one)
/// whenever [`PROGRESS_INTERVAL_MS`] have passed, so a caller hears from a long point (H = 25,
/// a refined monodromy, a force response of the tongue) and can cancel inside it.
pub struct ProgressCallback {
    inner: Rc<CallbackState>,
}

struct CallbackState {
    f: Option<js_sys::Function>,
    last: Cell<f64>,
    last_arg: RefCell<Option<JsValue>>,
    threw: RefCell<Option<String>>,
    cancelled: Cell<bool>,
}

impl CallbackState {
    /// Call f with `arg`; false to cancel (and remember it).
    fn send(&self, f: &js_sys::Function, arg: &JsValue) -> bool {
        match f.call1(&JsValue::NULL, arg) {
            Ok(v) => {
                let go = v.as_bool() != Some(false);
                if !go {
                    self.cancelled.set(true);
                }
                go
            }
            Err(e) => {
                *self.threw.borrow_mut() = Some(thrown(&e));
                false
            }
        }
    }
}

impl ProgressCallback {
    /// Check the argument (typeof only: no caller code runs).
    pub fn new(v: &JsValue) -> Result<Self, JsError> {
        let f = if v.is_undefined() || v.is_null() {
            None
        } else if v.is_function() {
            Some(v.clone().unchecked_into::<js_sys::Function>())
        } else {
            let t = v.js_typeof().as_string().unwrap_or_default();
            let got = match t.as_str() {
                "object" => "an object".to_string(),
                "string" => "a string".to_string(),
                other => format!("a {other}"),
            };
            return Err(error(&format!("onProgress: must be a function or undefined (got {got})")));
        };
        let inner = CallbackState { f, last: Cell::new(f64::NEG_INFINITY), last_arg: RefCell::new(None), threw: RefCell::new(None), cancelled: Cell::new(false) };
        Ok(ProgressCallback { inner: Rc::new(inner) })
    }

    /// Report `pr`; false to cancel (the callback returned `false` or threw, now or before).
    pub fn call<T: Serialize + HasPoint>(&mut self, pr: &T) -> bool {
        let st = &self.inner;
        let Some(f) = &st.f else { return true };
        if st.threw.borrow().is_some() || st.cancelled.get() {
            return false;
        }
        let now = js_sys::Date::now();
        if !pr.has_point() && now - st.last.get() < PROGRESS_INTERVAL_MS {
            return true;
        }
        st.last.set(now);
        let Ok(arg) = to_js(pr) else { return true };
        let go = st.send(f, &arg);
        *st.last_arg.borrow_mut() = Some(arg);
        go
    }

    /// Install the heartbeat ([`crate::heartbeat`]) for the computation about to run; `first`:
    /// the report sent by a beat before any other (e.g. "start, 0 points"). Keep the returned
    /// scope alive while the computation runs.
    pub fn heartbeat<T: Serialize>(&self, first: &T) -> crate::heartbeat::Scope {
        let st = self.inner.clone();
        let first = to_js(first).unwrap_or(JsValue::NULL);
        crate::heartbeat::Scope::install(Box::new(move || {
            let Some(f) = &st.f else { return true };
            if st.threw.borrow().is_some() || st.cancelled.get() {
                return false;
            }
            let now = js_sys::Date::now();
            if now - st.last.get() < PROGRESS_INTERVAL_MS {
                return true;
            }
            st.last.set(now);
            let arg = st.last_arg.borrow().clone().unwrap_or_else(|| first.clone());
            st.send(f, &arg)
        }))
    }

    /// The error to throw if the callback threw.
    pub fn finish(self) -> Result<(), JsError> {
        match self.inner.threw.borrow_mut().take() {
            Some(m) => Err(error(&format!("onProgress: {m}"))),
            None => Ok(()),
        }
    }
}

/// A progress report that may carry a finished point (always forwarded to the callback).
pub trait HasPoint {
    /// True for a report after a finished step of the computation (a frequency).
    fn has_point(&self) -> bool;
}

impl HasPoint for crate::integrator::sweep::Progress {
    fn has_point(&self) -> bool {
        self.point.is_some()
    }
}

/// What a JS exception was, in words ("threw Error: boom"), without running code that throws.
fn thrown(e: &JsValue) -> String {
    rb_describe_thrown(e).unwrap_or_else(|_| "threw a value that cannot be described".into())
}

/// A thrown JS `Error` with a message cut to [`MAX_MESSAGE_CHARS`].
fn error(msg: &str) -> JsError {
    JsError::new(&truncate(msg, MAX_MESSAGE_CHARS))
}

/// A result with a NaN or ±Infinity anywhere is an error (module documentation, rule 4). The
/// API's rules are meant to make this unreachable; the fuzz suite counts it as a failure.
pub fn check_finite<T: Serialize>(r: &T, root: &str) -> Result<(), JsError> {
    match api::finite::first_non_finite(r) {
        None => Ok(()),
        Some(at) => Err(error(&format!(
            "{root}: these inputs give a non-finite result ({at} is NaN or infinite): they lie outside the range where the model is meaningful"
        ))),
    }
}

/// [`check_finite`], then [`to_js`].
pub fn out<T: Serialize>(r: &T, root: &str) -> Result<JsValue, JsError> {
    check_finite(r, root)?;
    to_js(r)
}

/// Rust → plain JS value (objects, arrays, numbers; no `Map`, no `BigInt`).
fn to_js<T: Serialize + ?Sized>(v: &T) -> Result<JsValue, JsError> {
    v.serialize(&serde_wasm_bindgen::Serializer::json_compatible()).map_err(|_| error("internal: cannot convert the result to JS"))
}

/// An [`ApiError`] as a thrown JS `Error` (its message already starts with the field).
fn api_error(e: ApiError) -> JsError {
    error(&e.message)
}

/// Set a key of an object this module created (never a caller's).
fn set(obj: &JsValue, key: &str, value: &JsValue) -> Result<(), JsError> {
    Reflect::set(obj, &JsValue::from_str(key), value).map(|_| ()).map_err(|_| error(&format!("internal: cannot set {key}")))
}

/// `Vec<Vec<f64>>` → JS Array of Float64Array.
fn float64_arrays(rows: &[Vec<f64>]) -> JsValue {
    let arr = Array::new_with_length(rows.len() as u32);
    for (i, row) in rows.iter().enumerate() {
        arr.set(i as u32, Float64Array::from(&row[..]).into());
    }
    arr.into()
}
