// The parameter editor, grouped as the model is. Built from defaultParams() (so it follows the
// library's fields); the metadata below only gives groups, labels and units. Inputs are text
// fields: what the user typed is never rewritten; invalid values are marked at the field with
// the library's message.
import { el, parseNumber, numText } from './util.js';

/** Field metadata: group, label (plain text), unit, element names for arrays. */
const P8 = ['P1', 'P2', 'P3', 'P4', 'P5', 'P6', 'P7', 'P8'];
const A4 = ['A1', 'A2', 'A3', 'A4'];
const B2 = ['B1', 'B2'];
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
  lPer: { group: 'other', label: 'Lper: interwire distance of the roller loads (0: in phase)', unit: 'm' },
};

export const GROUPS = [
  ['geometry', 'Battery geometry'],
  ['masses', 'Masses'],
  ['cable', 'Cable'],
  ['beam', 'Hoisting beam'],
  ['contacts', 'Contacts'],
  ['damping', 'Damping'],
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

/** A fieldset inside <details open>, so groups can be folded on a small screen. */
export function collapsible(fs, title) {
  const legend = fs.querySelector('legend');
  if (legend) legend.classList.add('visually-hidden');
  return el('details', { open: true, class: 'group-box', 'data-group': fs.dataset.group }, [el('summary', { text: title }), fs]);
}

const safeId = (s) => s.replace(/[^A-Za-z0-9]/g, '-');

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
      const array = Array.isArray(value);
      const values = array ? value : [value];
      const row = el('div', { class: array ? 'field array' : 'field', 'data-path': path });
      const labelId = `lbl-${safeId(path)}`;
      const msg = el('p', { class: 'field-error', id: `err-${safeId(path)}`, role: 'alert', hidden: true });
      const inputs = values.map((v, i) => {
        const id = `in-${safeId(path)}${array ? `-${i}` : ''}`;
        const itemName = array ? (meta.items?.[i] ?? String(i + 1)) : '';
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
        input.value = numText(v);
        input.addEventListener('input', () => this.onChange());
        if (array) return el('label', { class: 'item', for: id }, [el('span', { text: itemName }), input]);
        return input;
      });
      const head = array
        ? el('span', { class: 'label', id: labelId, text: `${meta.label} [${meta.unit}]` })
        : el('label', { class: 'label', id: labelId, for: inputs[0].id, text: `${meta.label} [${meta.unit}]` });
      row.append(head, el('div', { class: 'inputs' }, inputs), msg);
      fs.appendChild(row);
      this.fields.set(path, {
        array,
        row,
        msg,
        inputs: array ? inputs.map((l) => l.querySelector('input')) : inputs,
        length: values.length,
        integer: !!meta.integer,
      });
    }
    for (const [g, fs] of groupBoxes) if (fs.children.length > 1) form.appendChild(collapsible(fs, GROUPS.find((x) => x[0] === g)[1]));
  }

  /** Current text of a field, arrays as comma lists (for the URL). */
  text(path) {
    return this.fields.get(path).inputs.map((i) => i.value.trim()).join(',');
  }
  defaultText(path) {
    const v = path.split('.').reduce((o, k) => o[k], this.defaults);
    return (Array.isArray(v) ? v : [v]).map(numText).join(',');
  }
  setText(path, text) {
    const f = this.fields.get(path);
    const parts = f.array ? text.split(',') : [text];
    f.inputs.forEach((inp, i) => (inp.value = parts[i] ?? ''));
  }
  /** Check a URL value: right count of strict numbers. Returns an error text or null. */
  checkText(path, text) {
    const f = this.fields.get(path);
    const parts = text.split(',');
    if (parts.length !== f.length) return f.array ? `must list ${f.length} numbers separated by commas` : 'must be one number';
    for (const s of parts) if (parseNumber(s) === null) return `"${s}" is not a number`;
    return null;
  }
  reset() {
    for (const path of this.fields.keys()) this.setText(path, this.defaultText(path));
  }
  setAll(params) {
    for (const [path, v] of flatFields(params)) if (this.fields.has(path)) this.setText(path, (Array.isArray(v) ? v : [v]).map(numText).join(','));
  }

  /** Parse the inputs. Returns { params } or { errors: [{ path, index, message }] }. */
  read() {
    const params = structuredClone(this.defaults);
    const errors = [];
    for (const [path, f] of this.fields) {
      const vals = f.inputs.map((inp, i) => {
        const v = parseNumber(inp.value);
        if (v === null) errors.push({ path, index: f.array ? i : null, message: `${path}${f.array ? `[${i}]` : ''}: "${inp.value}" is not a number` });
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
    return this.mark(m[1], m[2] === undefined ? null : Number(m[2]), message);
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
