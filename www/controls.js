// Labelled form controls for the views (every input has a <label>; errors appear at the field).
import { el, plainMessage } from './util.js';

let seq = 0;
const nextId = (base) => `${base}-${++seq}`;

/** A labelled text input. Returns { input, wrap, setError(msg|null) }. */
export function textField(parent, { id, label, unit, value = '', placeholder, onInput, size, hint }) {
  const inputId = id ?? nextId('f');
  const msg = el('p', { class: 'field-error', id: `${inputId}-err`, role: 'alert', hidden: true });
  const input = el('input', { id: inputId, type: 'text', inputmode: 'decimal', autocomplete: 'off', spellcheck: 'false', placeholder, size: size ?? 9, 'aria-describedby': msg.id, title: hint });
  input.value = value;
  if (onInput) input.addEventListener('input', onInput);
  const wrap = el('div', { class: 'ctl' }, [el('label', { for: inputId, text: unit ? `${label} [${unit}]` : label }), input, msg]);
  parent.appendChild(wrap);
  // a message shown at the field names it as the page labels it: a leading URL key or option
  // path ("pr.smin:", "options.harmonics:") becomes the label ("σ min:", "harmonics H:")
  const relabel = (m) => plainMessage(m).replace(/^(?:[a-z]{1,3}|options)\.[A-Za-z0-9]+(?:\[\d+\])?:\s*/, `${label}: `);
  const setError = (m) => {
    msg.textContent = m ? relabel(m) : '';
    msg.hidden = !m;
    wrap.classList.toggle('invalid', !!m);
    if (m) input.setAttribute('aria-invalid', 'true');
    else input.removeAttribute('aria-invalid');
  };
  return { input, wrap, setError };
}

/** A labelled select. options: [[value, text], ...]. */
export function selectField(parent, { id, label, options, value, onChange }) {
  const selId = id ?? nextId('s');
  const select = el('select', { id: selId }, options.map(([v, t]) => el('option', { value: v, text: t })));
  if (value !== undefined) select.value = value;
  if (onChange) select.addEventListener('change', onChange);
  const wrap = el('div', { class: 'ctl' }, [el('label', { for: selId, text: label }), select]);
  parent.appendChild(wrap);
  return { select, wrap };
}

export function checkbox(parent, { id, label, checked = false, onChange }) {
  const boxId = id ?? nextId('c');
  const box = el('input', { id: boxId, type: 'checkbox' });
  box.checked = checked;
  if (onChange) box.addEventListener('change', onChange);
  const wrap = el('div', { class: 'ctl check' }, [box, el('label', { for: boxId, text: label })]);
  parent.appendChild(wrap);
  return { box, wrap };
}
