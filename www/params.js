// The parameter editor, grouped as the model is. Built from defaultParams() (so it follows the
// library's fields); the metadata below only gives groups, labels and units. Inputs are text
// fields: what the user typed is never rewritten; invalid values are marked at the field with
// the library's message.
import { el, parseNumber, numText, inputText, plainMessage, decimalPoint } from './util.js';
import { parseQuantity } from './units.js';

/** Field metadata: group, label (plain text), unit, element names for arrays. */
const P8 = ['P1', 'P2', 'P3', 'P4', 'P5', 'P6', 'P7', 'P8'];
const A4 = ['A1', 'A2', 'A3', 'A4'];
const B2 = ['B1', 'B2'];
const HINGES = ['A1', 'A2', 'A3', 'A4', 'B1', 'B2', 'C'];
export const FIELD_META = {
  dB: { group: 'geometry', label: 'dB: half distance B1–B2', unit: 'm', items: B2 },
  hB: { group: 'geometry', label: 'hB: drop of B below C', unit: 'm', items: B2 },
  dA: { group: 'geometry', label: 'dA: half distance of the A hinges', unit: 'm', items: A4 },
  hA: { group: 'geometry', label: 'hA: drop of A below B', unit: 'm', items: A4 },
  dP: { group: 'geometry', label: 'dP: half distance of the contact points', unit: 'm', items: P8 },
  hP: { group: 'geometry', label: 'hP: drop of P below A', unit: 'm', items: P8 },
  phiR: { group: 'geometry', label: 'φR: battery inclination', unit: 'rad' },
  mP: { group: 'masses', label: 'mP: roller masses', unit: 'kg', items: P8 },
  mA: { group: 'masses', label: 'mA: masses at the A hinges', unit: 'kg', items: A4 },
  mB: { group: 'masses', label: 'mB: masses at the B hinges', unit: 'kg', items: B2 },
  mTb: { group: 'masses', label: 'mtb: mass at C (beam tip)', unit: 'kg' },
  cableTension: { group: 'cable', label: 'N0: cable tension', unit: 'N' },
  cableMass: { group: 'cable', label: 'ρAc: cable mass per length', unit: 'kg/m' },
  spanLeft: { group: 'cable', label: 'L1: free span to P1', unit: 'm' },
  spanRight: { group: 'cable', label: 'L2: free span from P8', unit: 'm' },
  ne: { group: 'cable', label: 'ne: cable elements', unit: '–', integer: true },
  cableEnds: {
    group: 'cable',
    label: 'the line beyond L1, L2',
    unit: '–',
    choice: [['fixed', 'fixed supports (the paper; modes of the side spans depend on L1, L2)'], ['radiating', 'radiating: the rope goes on (a semi-infinite string, dashpot √(N0 ρAc) at each end)']],
  },
  beamEi: { group: 'beam', label: 'EIhb: flexural stiffness', unit: 'N·m²' },
  beamMass: { group: 'beam', label: 'ρAhb: mass per length', unit: 'kg/m' },
  beamLength: { group: 'beam', label: 'Lhb: length', unit: 'm' },
  nb: { group: 'beam', label: 'Nb: Galerkin modes', unit: '–', integer: true },
  contactStiffness: { group: 'contacts', label: 'K: contact stiffness', unit: 'N/m', items: P8 },
  'damping.thetaA': { group: 'damping', label: 'dθA: balancers A', unit: 'N·m·s/rad', items: A4 },
  'damping.thetaB': { group: 'damping', label: 'dθB: balancers B', unit: 'N·m·s/rad', items: B2 },
  'damping.thetaC': { group: 'damping', label: 'dθC: main balancer', unit: 'N·m·s/rad' },
  'damping.cable': { group: 'damping', label: 'dp: cable nodes', unit: 'N·s/m' },
  'damping.beam': { group: 'damping', label: 'dq: beam coordinates', unit: 'N·s/m' },
  'staticLoads.deflectionAngle': { group: 'rollers', label: 'β: rope deflection by the battery (total)', unit: 'rad' },
  'staticLoads.shares': { group: 'rollers', label: 'shares of β per roller', unit: '–', choice: [['equal', 'equal per roller'], ['pitch', 'by roller pitch (rollers on an arc)']] },
  'staticLoads.perRoller': { group: 'rollers', label: 'N static: static loads per roller (all blank: from β)', unit: 'N', items: P8, optionalArray: 8 },
  'staticLoads.allowableLoad': { group: 'rollers', label: 'N allow: allowable roller load', unit: 'N' },
  lPer: { group: 'other', label: 'Lper: interwire distance of the roller loads (0: in phase)', unit: 'm' },
  contact: {
    group: 'contacts',
    label: 'contact law of the linings',
    unit: '–',
    choice: [['bilateral', 'bilateral: the paper\'s springs, push and pull'], ['unilateral', 'unilateral: the rope can lift off (time sweeps, exact responses)']],
  },
  'stops.enabled': { group: 'stops', label: 'end stops of the balancers', unit: '–', choice: [['false', 'off (the paper)'], ['true', 'on']], boolean: true },
  'stops.angle': { group: 'stops', label: 'θs: travel to the stop', unit: 'rad', items: HINGES },
  'stops.stiffness': { group: 'stops', label: 'ks: stop stiffness', unit: 'N·m/rad', items: HINGES },
  'stops.damping': { group: 'stops', label: 'cs: stop damping', unit: 'N·m·s/rad', items: HINGES },
};

export const GROUPS = [
  ['geometry', 'Battery geometry'],
  ['masses', 'Masses'],
  ['cable', 'Cable'],
  ['beam', 'Hoisting beam'],
  ['contacts', 'Contacts'],
  ['damping', 'Damping'],
  ['rollers', 'Roller loads (static, allowable)'],
  ['stops', 'Balancer end stops'],
  ['other', 'Other'],
];

/** Flatten defaultParams() into [path, value] with paths like "mP" or "damping.thetaA". */
export function flatFields(params, prefix = '') {
  const out = [];
  for (const [k, v] of Object.entries(params)) {
    const path = prefix ? `${prefix}.${k}` : k;
    if (v && typeof v === 'object' && !Array.isArray(v)) out.push(...flatFields(v, path));
    else out.push([path, v]);
  }
  return out;
}

function setPath(obj, path, value) {
  const ks = path.split('.');
  let o = obj;
  for (const k of ks.slice(0, -1)) o = o[k];
  o[ks[ks.length - 1]] = value;
}

/** The text of a value for a field: a choice as is, an absent optional array as blanks. */
function valueText(f, v) {
  if (f && f.choice) return String(v);
  if (v === null || v === undefined) return f && f.optional ? new Array(f.length).fill('').join(',') : '';
  return (Array.isArray(v) ? v : [v]).map(numText).join(',');
}

/** A narrow screen (a phone): results first, parameter groups folded at load. */
export const narrowScreen = () => typeof matchMedia === 'function' && matchMedia('(max-width: 700px)').matches;

/** A fieldset inside <details>, open except on a narrow screen (where groups start folded). */
export function collapsible(fs, title, { open } = {}) {
  const legend = fs.querySelector('legend');
  if (legend) legend.classList.add('visually-hidden');
  return el('details', { open: open ?? !narrowScreen(), class: 'group-box', 'data-group': fs.dataset.group }, [el('summary', { text: title }), fs]);
}

const safeId = (s) => s.replace(/[^A-Za-z0-9]/g, '-');

/**
 * Show `v` in an input with a few significant digits and keep the full value beside it: the
 * input reads back as the full value while its text is unchanged (so a default of 17 digits
 * is shown as 455070, and still computes and links as 455069.89593223954).
 */
export function setNumber(input, v) {
  input.value = inputText(v);
  input.__full = { shown: input.value, value: v };
  input.title = input.value === String(v) ? '' : `full value ${numText(v)}`;
}

/** The value of an input: its kept full value while its text is as shown, else the text parsed. */
export function inputValue(input, parse = parseNumber) {
  const t = input.value.trim();
  if (input.__full && t === input.__full.shown) return input.__full.value;
  return parse(t);
}

/** The text of an input for the URL: its full value while unchanged, else what was typed. */
function inputUrlText(input) {
  // (a decimal comma becomes a point: commas separate an array's values in the link)
  const dp = decimalPoint(input.value.trim());
  const t = typeof dp === 'string' ? dp : input.value.trim();
  if (input.__full && t === input.__full.shown) return numText(input.__full.value);
  return t;
}

/**
 * The page's name of a parameter (as the editor labels it, elements counted from 1):
 * `mP` [3] → "mP of P4 (roller masses)", `cableTension` → "N0 (cable tension)".
 */
export function fieldLabel(path, index = null) {
  const meta = FIELD_META[path];
  if (!meta) return index === null ? path : `${path}[${index + 1}]`;
  const i = meta.label.indexOf(':');
  const sym = i > 0 ? meta.label.slice(0, i) : meta.label;
  const what = i > 0 ? meta.label.slice(i + 1).trim() : '';
  const item = index === null ? '' : ` of ${meta.items?.[index] ?? `element ${index + 1}`}`;
  return `${sym}${item}${what ? ` (${what})` : ''}`;
}

/**
 * A library message about a parameter in the page's words: "params.mP[3]: must be > 0 (got 0)"
 * → "mP of P4 (roller masses): must be > 0 (got 0)". Other messages pass (capped, plain).
 */
export function pageMessage(message) {
  const text = plainMessage(message);
  const m = /^params\.([A-Za-z0-9_.]+?)(?:\[(\d+)\])?:\s*/.exec(text);
  if (!m || !FIELD_META[m[1]]) return text;
  return `${fieldLabel(m[1], m[2] === undefined ? null : Number(m[2]))}: ${text.slice(m[0].length)}`;
}

/**
 * The editor. `onChange()` is called on every edit. Fields: path → { inputs: [input], array }.
 */
export class ParamEditor {
  constructor(form, defaults, onChange) {
    this.form = form;
    this.defaults = structuredClone(defaults);
    this.onChange = onChange;
    this.fields = new Map();
    const groupBoxes = new Map();
    for (const [g, title] of GROUPS) {
      const fs = el('fieldset', { class: 'group', 'data-group': g }, [el('legend', { text: title })]);
      groupBoxes.set(g, fs);
    }
    for (const [path, value] of flatFields(defaults)) {
      const meta = FIELD_META[path] ?? { group: 'other', label: path, unit: '' };
      const fs = groupBoxes.get(meta.group) ?? groupBoxes.get('other');
      // an optional array (null: not given) is edited as that many blank inputs
      const array = Array.isArray(value) || !!meta.optionalArray;
      const values = Array.isArray(value) ? value : meta.optionalArray ? (value ?? new Array(meta.optionalArray).fill(null)) : [value];
      const row = el('div', { class: array ? 'field array' : 'field', 'data-path': path });
      const labelId = `lbl-${safeId(path)}`;
      const msg = el('p', { class: 'field-error', id: `err-${safeId(path)}`, role: 'alert', hidden: true });
      const inputs = values.map((v, i) => {
        const id = `in-${safeId(path)}${array ? `-${i}` : ''}`;
        const itemName = array ? (meta.items?.[i] ?? String(i + 1)) : '';
        if (meta.choice) {
          const sel = el('select', { id, 'data-path': path, 'aria-describedby': msg.id }, meta.choice.map(([cv, t]) => el('option', { value: cv, text: t })));
          sel.value = v;
          sel.addEventListener('change', () => this.onChange());
          return sel;
        }
        const input = el('input', {
          id,
          type: 'text',
          inputmode: 'decimal',
          autocomplete: 'off',
          spellcheck: 'false',
          'data-path': path,
          'data-index': array ? i : undefined,
          'aria-describedby': msg.id,
          'aria-label': array ? `${meta.label} [${meta.unit}], ${itemName}` : undefined,
        });
        if (v === null) input.value = '';
        else setNumber(input, v);
        input.addEventListener('input', () => this.onChange());
        if (array) return el('label', { class: 'item', for: id }, [el('span', { text: itemName }), input]);
        return input;
      });
      const head = array
        ? el('span', { class: 'label', id: labelId, text: `${meta.label} [${meta.unit}]` })
        : el('label', { class: 'label', id: labelId, for: inputs[0].id, text: `${meta.label} [${meta.unit}]` });
      row.append(head, el('div', { class: 'inputs' }, inputs));
      // an array of numbers can be scaled as a whole ("20 % stiffer lining": × 1.2 on P1..P8)
      if (array && !meta.choice && !meta.optionalArray && !meta.integer) row.append(this.scaleAll(path, meta, msg));
      row.append(msg);
      fs.appendChild(row);
      this.fields.set(path, {
        array,
        row,
        msg,
        inputs: array ? inputs.map((l) => l.querySelector('input')) : inputs,
        length: values.length,
        integer: !!meta.integer,
        choice: meta.choice ? meta.choice.map((c) => c[0]) : null,
        optional: !!meta.optionalArray,
      });
    }
    for (const [g, fs] of groupBoxes) if (fs.children.length > 1) form.appendChild(collapsible(fs, GROUPS.find((x) => x[0] === g)[1]));
  }

  /** The "scale all" control of an array field: a factor (decimal comma accepted) applied to
   * every element's full value; a bad factor is named at the field, nothing is changed. */
  scaleAll(path, meta, msg) {
    const sid = `scale-${safeId(path)}`;
    const factor = el('input', { type: 'text', id: sid, inputmode: 'decimal', size: 5, placeholder: '× 1.2', 'aria-label': `factor on every value of ${meta.label}` });
    const apply = () => {
      const dp = decimalPoint(factor.value);
      const k = typeof dp === 'string' ? parseNumber(dp) : null;
      if (k === null || !(k > 0)) {
        msg.textContent = `${meta.label}: scale factor ${JSON.stringify(factor.value.slice(0, 20))} must be a number > 0 (e.g. 1.2 for +20 %)`;
        msg.hidden = false;
        factor.setAttribute('aria-invalid', 'true');
        return;
      }
      factor.removeAttribute('aria-invalid');
      for (const input of this.fields.get(path).inputs) {
        const v = inputValue(input, (t) => { const d = decimalPoint(t); return typeof d === 'string' ? parseQuantity(d, meta.unit).value ?? null : null; });
        if (v !== null && v !== undefined) setNumber(input, v * k);
      }
      this.onChange();
    };
    factor.addEventListener('keydown', (e) => { if (e.key === 'Enter') { e.preventDefault(); apply(); } });
    const btn = el('button', { type: 'button', class: 'small', id: `${sid}-apply`, text: 'Scale all', onclick: apply });
    return el('div', { class: 'scale-all' }, [el('label', { for: sid, text: 'scale all by' }), factor, btn]);
  }

  /** Current text of a field, arrays as comma lists (for the URL). */
  text(path) {
    return this.fields.get(path).inputs.map(inputUrlText).join(',');
  }
  defaultText(path) {
    const v = path.split('.').reduce((o, k) => o[k], this.defaults);
    return valueText(this.fields.get(path), v);
  }
  setText(path, text) {
    const f = this.fields.get(path);
    if (f.choice) {
      f.inputs[0].value = text;
      return;
    }
    const parts = f.array ? text.split(',') : [text];
    f.inputs.forEach((inp, i) => {
      const t = parts[i] ?? '';
      const v = parseNumber(t);
      if (v !== null) setNumber(inp, v);
      else {
        inp.value = t;
        inp.__full = null;
        inp.title = '';
      }
    });
  }
  /** Check a URL value: right count of strict numbers. Returns an error text or null. */
  checkText(path, text) {
    const f = this.fields.get(path);
    if (f.choice) return f.choice.includes(text) ? null : `must be one of ${f.choice.join(', ')}`;
    if (f.optional && text.split(',').every((t) => t.trim() === '')) return null;
    const parts = text.split(',');
    if (parts.length !== f.length) return f.array ? `must list ${f.length} numbers separated by commas` : 'must be one number';
    const unit = (FIELD_META[path] ?? {}).unit;
    for (const s of parts) {
      const r = parseQuantity(s, unit);
      if (r.error) return r.error;
    }
    return null;
  }
  /** Make `params` the defaults (a case study): reset and URL defaults follow them. */
  setDefaults(params) {
    this.defaults = structuredClone(params);
  }
  /** True when some field differs from the defaults. */
  modified() {
    for (const path of this.fields.keys()) if (this.text(path) !== this.defaultText(path)) return true;
    return false;
  }
  reset() {
    for (const path of this.fields.keys()) this.setText(path, this.defaultText(path));
  }
  setAll(params) {
    for (const [path, v] of flatFields(params)) if (this.fields.has(path)) this.setText(path, valueText(this.fields.get(path), v));
  }

  /** Parse the inputs. Returns { params } or { errors: [{ path, index, message }] }. */
  read() {
    const params = structuredClone(this.defaults);
    const errors = [];
    for (const [path, f] of this.fields) {
      if (f.choice) {
        const v = f.inputs[0].value;
        setPath(params, path, (FIELD_META[path] ?? {}).boolean ? v === 'true' : v);
        continue;
      }
      if (f.optional && f.inputs.every((inp) => inp.value.trim() === '')) {
        setPath(params, path, null);
        continue;
      }
      const some = f.optional && f.inputs.some((inp) => inp.value.trim() === '');
      const unit = (FIELD_META[path] ?? {}).unit;
      const vals = f.inputs.map((inp, i) => {
        if (some && inp.value.trim() === '') {
          errors.push({ path, index: i, message: `${fieldLabel(path, i)}: give all ${f.length} values or leave all blank` });
          return null;
        }
        let why = null;
        const v = inputValue(inp, (t) => {
          const r = parseQuantity(t, unit);
          why = r.error ?? null;
          return r.error ? null : r.value;
        });
        if (v === null) errors.push({ path, index: f.array ? i : null, message: `${fieldLabel(path, f.array ? i : null)}: ${why ?? 'is not a number'}` });
        return v;
      });
      setPath(params, path, f.array ? vals : vals[0]);
    }
    return errors.length ? { errors } : { params };
  }

  clearErrors() {
    for (const f of this.fields.values()) {
      f.msg.hidden = true;
      f.msg.textContent = '';
      f.row.classList.remove('invalid');
      f.inputs.forEach((i) => i.removeAttribute('aria-invalid'));
    }
  }

  /**
   * Mark the field named by a library message ("params.mP[3]: must be > 0 (got 0)").
   * Returns true if a field was found.
   */
  markMessage(message) {
    const m = /^params\.([A-Za-z0-9_.]+?)(?:\[(\d+)\])?:/.exec(message);
    if (!m) return false;
    return this.mark(m[1], m[2] === undefined ? null : Number(m[2]), pageMessage(message));
  }

  mark(path, index, message) {
    const f = this.fields.get(path);
    if (!f) return false;
    const box = f.row.closest('details');
    if (box) box.open = true;
    f.row.classList.add('invalid');
    f.msg.textContent = f.msg.textContent ? `${f.msg.textContent}\n${message}` : message;
    f.msg.hidden = false;
    const targets = index === null ? f.inputs : [f.inputs[index]].filter(Boolean);
    targets.forEach((i) => i.setAttribute('aria-invalid', 'true'));
    return true;
  }
}
