// Danger at a glance: what the chosen excitation Ω (cable speed V_c) is near — the modes and the
// 2:1 pairs, with the detuning in % and in km/h —, whether it lies inside a multistable band of
// the primary resonance at the chosen λ and ξ, and, for a service speed range (default up to
// 30 km/h), the resonances the cable crosses on its way up to the top speed.
import { el, fmt } from './util.js';
import { kmhFromOmega } from './units.js';

/** Detuning up to which a mode or pair is reported as "near" (|Ω/ω − 1|). */
export const NEAR = 0.1;
/** Default top of the service speed range [km/h] (SPEC §9: up to ~8 m/s on detachable lines). */
export const SERVICE_KMH = 30;

/**
 * The danger summary of an excitation: { near: [...], pairs: [...], band, crossed, lines }.
 * `state` = { params, modal, exc }; `lib` is the wasm API (primaryResonance for the folds); the
 * service range runs up to `vmax` [km/h] (default: `exc.vmax`, else 30).
 */
export function dangerSummary(lib, state, vmax = state.exc.vmax ?? SERVICE_KMH, { lostRope = [] } = {}) {
  const { params, modal, exc } = state;
  const kmh = (w) => kmhFromOmega(w, exc.lper, modal.tc);
  const W = exc.omega;
  const vc = kmh(W);
  const near = [];
  modal.omega.forEach((w, s) => {
    const d = W / w - 1;
    if (Math.abs(d) <= NEAR) near.push({ mode: s + 1, omega: w, hz: modal.freqHz[s], detuning: d, dkmh: vc - kmh(w) });
  });
  near.sort((a, b) => Math.abs(a.detuning) - Math.abs(b.detuning));
  const pairs = [];
  for (const p of modal.ratios.pairs.filter((q) => q.order === 2)) {
    for (const [s, role] of [[p.m, 'm'], [p.n, 'n']]) {
      const w = modal.omega[s - 1];
      const d = W / w - 1;
      if (Math.abs(d) <= NEAR) pairs.push({ m: p.m, n: p.n, role, mode: s, detuning: d, dkmh: vc - kmh(w), sigma2: p.detuning });
    }
  }
  // multistable bands of the primary resonance of the modes Ω is near (and the excited mode)
  const bands = [];
  const modes = [...new Set([exc.mode, ...near.map((x) => x.mode)])].filter((m) => m >= 1 && m <= modal.omega.length).slice(0, 4);
  for (const m of modes) {
    const w = modal.omega[m - 1];
    try {
      const r = lib.primaryResonance(params, { mode: m, lambda: exc.lambda, xi: exc.xi, sigma: [-0.5 * w, 0.5 * w], outputs: false, n: 200 });
      const f = r.folds.map((x) => x.bigOmega).sort((a, b) => a - b);
      if (f.length >= 2) bands.push({ mode: m, lo: f[0], hi: f[f.length - 1], inside: W >= f[0] && W <= f[f.length - 1] });
    } catch {
      // no modal force on this mode, or the excitation's λ / ξ are invalid (marked at the field)
    }
  }
  // service range 0 … vmax: the natural frequencies and 2:1 pairs the cable speed passes
  const crossed = [];
  modal.omega.forEach((w, s) => {
    const v = kmh(w);
    if (v <= vmax) crossed.push({ mode: s + 1, kmh: v, hz: modal.freqHz[s] });
  });
  const pairsCrossed = modal.ratios.pairs.filter((q) => q.order === 2).flatMap((p) => [p.m, p.n].map((s) => ({ m: p.m, n: p.n, mode: s, kmh: kmh(modal.omega[s - 1]) }))).filter((x) => x.kmh <= vmax);
  const pct = (d) => `${d >= 0 ? '+' : '−'}${fmt(Math.abs(100 * d), 2)} %`;
  const dk = (v) => `${v >= 0 ? '+' : '−'}${fmt(Math.abs(v), 3)} km/h`;
  const lines = [];
  const band = bands.find((b) => b.inside);
  const level = lostRope.length || band || (near[0] && Math.abs(near[0].detuning) <= 0.02) ? 'danger' : near.length || pairs.length ? 'warn' : 'ok';
  lines.push(`Vc = ${fmt(vc, 4)} km/h (Ω = ${fmt(W, 5)}, excitation ${fmt(W / (2 * Math.PI * modal.tc), 4)} Hz).`);
  // the exact response under unilateral contact ended because the rollers release the rope
  for (const l of lostRope) lines.push(`The battery loses the rope here: the exact response (unilateral contact) ends at Ω = ${fmt(l.bigOmega, 5)} (${fmt(kmh(l.bigOmega), 4)} km/h), ${l.rollers}.`);
  lines.push(near.length
    ? `Near modes (|Ω/ω − 1| ≤ ${100 * NEAR} %): ${near.slice(0, 5).map((x) => `mode ${x.mode} (${fmt(x.hz, 4)} Hz): Ω ${pct(x.detuning)}, ${dk(x.dkmh)}`).join('; ')}.`
    : `No mode within ${100 * NEAR} % of Ω.`);
  if (pairs.length) lines.push(`2:1 pairs: ${pairs.map((p) => `(${p.m}, ${p.n}) with Ω ≈ ω${p.mode}: ${pct(p.detuning)}, ${dk(p.dkmh)} (σ2 = ${fmt(p.sigma2, 3)})`).join('; ')}.`);
  lines.push(band
    ? `Inside the multistable band of mode ${band.mode} (${fmt(kmh(band.lo), 4)}–${fmt(kmh(band.hi), 4)} km/h, Ω ${fmt(band.lo, 5)}–${fmt(band.hi, 5)}) at λ = ${fmt(exc.lambda, 3)}, ξ = ${fmt(exc.xi, 3)}: two stable states, a jump is possible.`
    : bands.length
      ? `Outside the multistable band${bands.length > 1 ? 's' : ''} (${bands.map((b) => `mode ${b.mode}: ${fmt(kmh(b.lo), 4)}–${fmt(kmh(b.hi), 4)} km/h`).join('; ')}).`
      : 'No multistable band of the nearby modes at this λ and ξ.');
  lines.push(`Service range 0–${fmt(vmax, 3)} km/h crosses ${crossed.length} natural frequenc${crossed.length === 1 ? 'y' : 'ies'}${crossed.length ? `: ${crossed.slice(0, 10).map((c) => `mode ${c.mode} at ${fmt(c.kmh, 3)} km/h`).join(', ')}${crossed.length > 10 ? `, … (${crossed.length - 10} more)` : ''}` : ''}` +
    (pairsCrossed.length ? `; 2:1 pairs ${[...new Set(pairsCrossed.map((p) => `(${p.m}, ${p.n})`))].join(', ')} at ${pairsCrossed.map((p) => `${fmt(p.kmh, 3)}`).join(', ')} km/h` : '') +
    `${vc > vmax ? `; Vc = ${fmt(vc, 3)} km/h is above the range` : ''}.`);
  return { level, near, pairs, bands, band: band ?? null, crossed, pairsCrossed, vc, lines, lostRope };
}

/** The danger box of the Excitation group. */
export function dangerBox() {
  const box = el('div', { class: 'danger', id: 'danger', role: 'status', 'aria-live': 'polite' });
  return {
    element: box,
    show(summary) {
      box.dataset.level = summary.level;
      box.replaceChildren(
        el('strong', { text: { danger: 'Danger: ', warn: 'Caution: ', ok: 'Clear: ' }[summary.level] }),
        ...summary.lines.map((l) => el('span', { class: 'danger-line', text: l })),
      );
    },
    clear(text = '') {
      box.dataset.level = 'stale';
      box.textContent = text;
    },
  };
}
