// Drawing the battery (beam tip C, balancers B and A, rollers P, cable) for a DOF vector.
//
// The library's configuration(params, { x }) gives the same points and cable nodes (the browser
// tests check they agree to 1e-12 m), but it rebuilds the model per call (~3 ms); the page draws
// eight mode shapes per edit and animates them, so it evaluates the same exact kinematics (src/model/system.rs, `positions`) from
// the parameters: r = v_C e2⁰ + Σ R(θ_k) d_k along the chain C → B → A → P, with
// B_k − C = (∓dB, −hB), A_j − B = (∓dA, −hA), P_i − A = (∓dP, −hP) in the battery frame,
// e2⁰ = (sin φR, cos φR) in that frame, v_C = Σ φ_b(1) q_b (clamped-free beam modes), and the
// cable nodes of the mesh of src/model/mesh.rs (one element per span, the rest to the span
// with the longest elements). DOFs: [θA1..θA4, θB1, θB2, θC, p2..p_ne, q1..q_Nb].
// Everything here is in metres, battery frame, relative to C.

/** Roots β_b of 1 + cos β cosh β = 0 (clamped-free), by Newton from (2b − 1)π/2. */
function cantileverRoot(b) {
  let x = ((2 * b - 1) * Math.PI) / 2 + (b === 1 ? 0.3 : 0);
  for (let it = 0; it < 60; it++) {
    // f = cos x + 1/cosh x (same roots, bounded)
    const f = Math.cos(x) + 1 / Math.cosh(x);
    const df = -Math.sin(x) - Math.tanh(x) / Math.cosh(x);
    const dx = f / df;
    x -= dx;
    if (Math.abs(dx) < 1e-14) break;
  }
  return x;
}

/** Orthonormal clamped-free mode φ_b(ξ) (as src/model/beam.rs: cantilever_shape). */
export function cantileverShape(beta, xi) {
  const sigma = (Math.cosh(beta) + Math.cos(beta)) / (Math.sinh(beta) + Math.sin(beta));
  const z = beta * xi;
  const oneMinusSigma = (Math.sin(beta) - Math.cos(beta) - Math.exp(-beta)) / (Math.sinh(beta) + Math.sin(beta));
  const hyper = 0.5 * Math.exp(-z) * (1 + sigma) + 0.5 * Math.exp(z) * oneMinusSigma;
  return hyper - Math.cos(z) + sigma * Math.sin(z);
}

/** Geometry of a parameter set: chains, cable mesh, beam basis. */
export function batteryGeometry(p) {
  const sgn = (left) => (left ? -1 : 1);
  const offB = (k) => [sgn(k === 0) * p.dB[k], -p.hB[k]];
  const offA = (j) => [sgn(j % 2 === 0) * p.dA[j], -p.hA[j]];
  const offP = (i) => [sgn(i % 2 === 0) * p.dP[i], -p.hP[i]];
  const chains = [];
  for (let i = 0; i < 8; i++) {
    const j = i >> 1;
    const k = j >> 1;
    chains.push([[6, offB(k)], [4 + k, offA(j)], [j, offP(i)]]);
  }
  for (let j = 0; j < 4; j++) chains.push([[6, offB(j >> 1)], [4 + (j >> 1), offA(j)]]);
  for (let k = 0; k < 2; k++) chains.push([[6, offB(k)]]);
  chains.push([]); // C
  const ref = chains.map((ch) => ch.reduce((r, [, d]) => [r[0] + d[0], r[1] + d[1]], [0, 0]));
  // cable mesh
  const xp = ref.slice(0, 8).map((r) => r[0]);
  const len = [p.spanLeft, ...xp.slice(1).map((x, i) => x - xp[i]), p.spanRight];
  const per = new Array(9).fill(1);
  for (let e = 9; e < p.ne; e++) {
    let best = 0;
    for (let s = 1; s < 9; s++) if (len[s] / per[s] > (len[best] / per[best]) * (1 + 1e-12)) best = s;
    per[best] += 1;
  }
  const nodeX = [xp[0] - p.spanLeft];
  const contactNode = [];
  let x = nodeX[0];
  for (let s = 0; s < 9; s++) {
    const h = len[s] / per[s];
    for (let e = 0; e < per[s]; e++) {
      x = e + 1 === per[s] ? (s < 8 ? xp[s] : xp[7] + p.spanRight) : x + h;
      nodeX.push(x);
    }
    if (s < 8) contactNode.push(nodeX.length - 1);
  }
  const tip = [];
  const betas = [];
  for (let b = 1; b <= p.nb; b++) {
    const beta = cantileverRoot(b);
    betas.push(beta);
    tip.push(cantileverShape(beta, 1));
  }
  const g = [Math.sin(p.phiR), Math.cos(p.phiR)];
  // cable reference line: through the contact points' reference heights (linear between them,
  // constant beyond P1 and P8), as the library's configuration()
  const yp = ref.slice(0, 8).map((r) => r[1]);
  const cableRef = nodeX.map((xn) => {
    if (xn <= xp[0]) return yp[0];
    for (let i = 0; i < 7; i++) if (xn <= xp[i + 1]) return yp[i] + ((xn - xp[i]) / (xp[i + 1] - xp[i])) * (yp[i + 1] - yp[i]);
    return yp[7];
  });
  const cableY = yp.reduce((s, y) => s + y, 0) / 8;
  return { chains, ref, nodeX, cableRef, contactNode, tip, betas, g, cableY, L: p.beamLength, ne: p.ne, nb: p.nb };
}

/**
 * Positions for DOF vector x (nondimensional, as modal() shapes, scaled by `scale`).
 * Returns { points: 15×[x, y] (P1..P8, A1..A4, B1, B2, C), cable: [[x, y]...], beam: [[x, y]...] }.
 */
export function configuration(geo, x, scale = 1) {
  const L = geo.L;
  const q0 = 7 + (geo.ne - 1);
  let v = 0;
  for (let b = 0; b < geo.nb; b++) v += geo.tip[b] * x[q0 + b] * scale;
  v *= L; // metres
  const points = geo.chains.map((ch) => {
    let px = v * geo.g[0];
    let py = v * geo.g[1];
    for (const [k, d] of ch) {
      const t = x[k] * scale;
      const s = Math.sin(t);
      const c = Math.cos(t);
      px += c * d[0] - s * d[1];
      py += s * d[0] + c * d[1];
    }
    return [px, py];
  });
  // cable: node k (0-based) has DOF p_{k+1} at index 7 + (k − 1); nodes 0 and ne are fixed
  const cable = geo.nodeX.map((nx, k) => {
    const w = k === 0 || k === geo.ne ? 0 : x[7 + k - 1] * scale * L;
    return [nx, geo.cableRef[k] + w];
  });
  // beam: horizontal (global e1⁰ = (cos φR, −sin φR) in the battery frame) from the clamp to C
  const e1g = [geo.g[1], -geo.g[0]];
  const beam = [];
  for (let i = 0; i <= 24; i++) {
    const xi = i / 24;
    let w = 0;
    for (let b = 0; b < geo.nb; b++) w += cantileverShape(geo.betas[b], xi) * x[q0 + b] * scale;
    w *= L;
    const along = -(1 - xi) * L; // clamp at −L along e1⁰, tip at C
    beam.push([along * e1g[0] + w * geo.g[0], along * e1g[1] + w * geo.g[1]]);
  }
  return { points, cable, beam };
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
