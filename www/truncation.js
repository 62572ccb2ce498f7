// Which modes depend on where the cable model ends (issue 25, SPEC §11): modal() reports per
// mode the span sensitivity S = d ln ω / d ln L of the side spans L1, L2 (≈ 0 for a mode of the
// battery, ≈ −1 for a mode of the free cable beyond P1, P8) and flags |S| ≥ 0.05; with
// radiating ends also the radiation damping and the exact damped ζ. The modes table and the
// speed map say it next to their results, in the same words.
import { fmt } from './util.js';

/** Modes (1-based) among the first `count` that depend on the truncation. */
export function truncationModes(modal, count) {
  const out = [];
  for (let s = 0; s < Math.min(count, modal.omega.length); s++) if (modal.truncationDependent[s]) out.push(s + 1);
  return out;
}

/** The note for the first `count` modes: which depend on L1, L2 and what that means. */
export function truncationNote(modal, count) {
  const ms = truncationModes(modal, count);
  const item = (m) => {
    const s = m - 1;
    const z = modal.dampingRatioExact[s];
    const zeta = modal.cableEnds === 'radiating' ? `, ζ ${z === null || z === undefined ? '—' : `${fmt(100 * z, 3)} %`}` : '';
    return `${m} (${fmt(modal.freqHz[s], 4)} Hz, S = ${fmt(modal.spanSensitivity[s], 2)}${zeta})`;
  };
  const list = ms.length ? ms.map(item).join(', ') : 'none';
  if (modal.cableEnds === 'radiating') {
    return `Cable ends radiating (the rope goes on beyond L1, L2 as a semi-infinite string): the battery's response does not depend on L1, L2. Modes of the first ${count} whose undamped frequency still moves with L1, L2 (|S| ≥ 0.05, S = d ln ω / d ln L): ${list}; radiation through the ends damps them (ζ: the exact damped ratio).`;
  }
  return `Cable ends fixed at L1, L2 (the paper's supports). Modes of the first ${count} that depend on this truncation (|S| ≥ 0.05, S = d ln ω / d ln L: a 10 % longer side span moves them by 0.5 % or more): ${list}. On a real line the rope goes on: their frequencies are artefacts of where the model ends; choose "radiating" for the line beyond L1, L2 (Cable group).`;
}
