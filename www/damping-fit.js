// Damping as engineers give it (issue 25): modal damping ratios ζ [%] of modes 1..k typed in
// the Damping group; "Fit dashpots" asks the library's fitDamping() for the nine dashpot groups
// that give them (non-negative least squares on the projection ψᵀCψ/(2ω),
// src/modal/damping_fit.rs) and puts them into the dashpot fields, which stay the model's input.
import { el, fmt, parseNumber, errorMessage, plainMessage } from './util.js';
import { textField } from './controls.js';

/** The ζ field, its button and the line that reports the fit, in the Damping group of `form`. */
export function addDampingFit(form, lib, editor, schedule) {
  const fs = form.querySelector('fieldset[data-group="damping"]');
  if (!fs || typeof lib.fitDamping !== 'function') return null;
  const box = el('div', { class: 'damping-fit' });
  const field = textField(box, { id: 'in-zeta-fit', label: 'ζ: modal damping ratios of modes 1..k, comma-separated', unit: '%', placeholder: '0.5, 0.8, 1', size: 16 });
  const btn = el('button', { type: 'button', class: 'small', id: 'btn-zeta-fit', text: 'Fit dashpots' });
  const out = el('p', { class: 'hint', id: 'zeta-fit-result', 'aria-live': 'polite' });
  box.append(btn, out);
  fs.appendChild(box);
  btn.addEventListener('click', () => {
    field.setError(null);
    out.textContent = '';
    const parts = field.input.value.split(/[;,\s]+/).filter((t) => t !== '');
    const ratiosPct = parts.map((t) => parseNumber(t));
    const bad = ratiosPct.findIndex((v) => v === null);
    if (!parts.length || bad >= 0) {
      field.setError(parts.length ? `options.ratiosPct[${bad}]: is not a number (got "${parts[bad]}")` : 'options.ratiosPct: give the ratios of modes 1..k in %');
      return;
    }
    const r = editor.read();
    if (r.errors) {
      field.setError('the parameters have invalid fields: correct them first');
      return;
    }
    let fit;
    try {
      fit = lib.fitDamping(r.params, { ratiosPct });
    } catch (e) {
      field.setError(plainMessage(errorMessage(e)));
      return;
    }
    editor.setAll({ damping: fit.damping });
    const list = (a) => a.map((v) => (v === null || v === undefined ? '—' : fmt(v, 3))).join(', ');
    out.textContent = `Fitted: ζ = ${list(fit.achievedPct)} % (asked ${list(fit.targetPct)} %; exact damped ${list(fit.exactPct)} %). ${fit.note}`;
    schedule();
  });
  return { field, btn, out };
}
