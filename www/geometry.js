// Drawing the battery (beam, balancers B and A, rollers P, cable) for a DOF vector.
//
// Positions come from the library's configuration(params, { x }) (the exact kinematics of
// src/model/system.rs, the cable mesh of src/model/mesh.rs and the cantilever basis of
// src/model/beam.rs; about 0.3 ms a call): the page does not re-implement the model.
// DOFs: [θA1..θA4, θB1, θB2, θC, p2..p_ne, q1..q_Nb] (p1..p_ne+1 with radiating ends). Everything is in metres, battery frame,
// relative to C. main.js hands the loaded wasm module over with setLibrary().

let lib = null;

/** The loaded wasm module (its configuration() is used for every drawing). */
export function setLibrary(module) {
  lib = module;
}

/** Reference geometry of a (valid) parameter set. */
export function batteryGeometry(p) {
  // radiating cable ends (params.cableEnds) make the two end nodes DOFs too (issue 25)
  const n = 7 + (p.cableEnds === "radiating" ? p.ne + 1 : p.ne - 1) + p.nb;
  const r = lib.configuration(p, { x: new Float64Array(n) });
  return { p, n, ref: r.reference.points, cableRef: r.reference.cable.map((c) => c[1]), reference: r.reference };
}

/**
 * Positions for DOF vector x (nondimensional, as modal() shapes, scaled by `scale`).
 * Returns { points: 15×[x, y] (P1..P8, A1..A4, B1, B2, C), cable: [[x, y]...], beam: [[x, y]...] }.
 */
export function configuration(geo, x, scale = 1) {
  if (scale === 0) return geo.reference;
  const xs = scale === 1 ? x : Array.from(x, (v) => v * scale);
  return lib.configuration(geo.p, { x: xs }).displaced;
}

/** Largest point displacement (m) of a configuration against the reference. */
export function maxDisplacement(geo, conf) {
  let m = 0;
  conf.points.forEach((r, i) => (m = Math.max(m, Math.hypot(r[0] - geo.ref[i][0], r[1] - geo.ref[i][1]))));
  conf.cable.forEach((r, k) => (m = Math.max(m, Math.abs(r[1] - geo.cableRef[k]))));
  return m;
}

/** Battery span (m), for choosing a drawing amplification. */
export function span(geo) {
  const xs = geo.ref.map((r) => r[0]);
  return Math.max(...xs) - Math.min(...xs);
}

/** ref + k (conf − ref) for points, cable and beam of two configurations. */
export function amplifyConf(ref, conf, k) {
  const f = (a, b) => a.map((r, i) => [r[0] + k * (b[i][0] - r[0]), r[1] + k * (b[i][1] - r[1])]);
  return { points: f(ref.points, conf.points), cable: f(ref.cable, conf.cable), beam: f(ref.beam, conf.beam) };
}
