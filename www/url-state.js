// The page state in the URL fragment: `#view=primary&p.cableTension=3e5&x.lambda=0.001`.
// Every control registers a key with get / set / default / check; only values that differ from
// the default are written. Parsing is strict: an unknown key, a repeated key or a malformed
// value gives a message (and is not applied). Values only ever reach inputs' `.value` and
// numbers; they are never inserted as HTML.

import { decimalPoint } from './util.js';

const KEY_RE = /^[a-z][A-Za-z0-9]*(\.[A-Za-z0-9]+)*$/;

export class UrlState {
  constructor() {
    this.controls = new Map();
  }

  /** key → { get(): string, set(string), def(): string, check(string): string|null } */
  add(key, c) {
    if (this.controls.has(key)) throw new Error(`duplicate URL key ${key}`);
    this.controls.set(key, c);
  }

  serialize() {
    const parts = [];
    for (const [k, c] of this.controls) {
      const v = c.get();
      if (v !== c.def()) parts.push(`${k}=${encodeURIComponent(v).replace(/%2C/g, ',')}`);
    }
    return parts.join('&');
  }

  /** Apply a fragment; returns a list of problems (strings), empty when all was applied. */
  apply(fragment) {
    const problems = [];
    const text = fragment.replace(/^#/, '');
    const seen = new Set(); // keys given (for duplicates)
    const applied = new Set(); // keys with a valid value (the others go back to the default)
    const pending = [];
    for (const part of text.split('&')) {
      if (!part) continue;
      const eq = part.indexOf('=');
      let key;
      let value;
      try {
        key = decodeURIComponent(eq < 0 ? part : part.slice(0, eq));
        value = eq < 0 ? null : decodeURIComponent(part.slice(eq + 1).replace(/\+/g, ' '));
      } catch {
        problems.push(`URL: cannot decode "${part.slice(0, 80)}"`);
        continue;
      }
      const shown = key.length > 60 ? `${key.slice(0, 60)}…` : key;
      if (!KEY_RE.test(key) || !this.controls.has(key)) {
        problems.push(`URL: unknown key "${shown}"`);
        continue;
      }
      if (value === null) {
        problems.push(`URL: ${key} has no value`);
        continue;
      }
      if (seen.has(key)) {
        problems.push(`URL: ${key} is given twice`);
        continue;
      }
      seen.add(key);
      const c = this.controls.get(key);
      const err = c.check(value);
      if (err) {
        const v = value.length > 60 ? `${value.slice(0, 60)}…` : value;
        problems.push(`URL: ${key}="${v}": ${err}`);
        continue;
      }
      applied.add(key);
      pending.push([c, value]);
    }
    // controls marked `first` (the case study, which sets the other fields' defaults) are set
    // before the rest; then the controls not in the URL go back to their defaults, so a link
    // reproduces the page
    for (const [k, c] of this.controls) if (c.first) c.set(applied.has(k) ? pending.find(([q]) => q === c)[1] : c.def());
    for (const [k, c] of this.controls) if (!applied.has(k) && !c.first) c.set(c.def());
    for (const [c, v] of pending) if (!c.first) c.set(v);
    return problems;
  }

  resetAll() {
    for (const c of this.controls.values()) c.set(c.def());
  }
}

/** A control for a text input holding a number (or a comma list when `count` > 1 or "any"). */
export function numberInput(input, { def, integer = false, count = 1, min, allowEmpty = false }) {
  const check = (v) => {
    if (allowEmpty && v.trim() === '') return null;
    const parts = v.split(',');
    if (count !== 'any' && parts.length !== count) return count === 1 ? 'must be one number' : `must list ${count} numbers separated by commas`;
    if (count === 'any' && (parts.length < 1 || parts.length > 50)) return 'must list 1 to 50 numbers';
    for (const s of parts) {
      const t = s.trim();
      if (!/^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/.test(t) || !Number.isFinite(Number(t))) return `"${s.slice(0, 40)}" is not a number`;
      if (integer && !Number.isInteger(Number(t))) return `"${t.length > 40 ? `${t.slice(0, 39)}…` : t}" is not an integer`;
      if (min !== undefined && Number(t) < min) return `${Number(t)} is below ${min}`;
    }
    return null;
  };
  // one number: a decimal comma goes into the link as a point ("0,005" → x.lambda=0.005)
  const get = () => {
    const t = input.value.trim();
    const dp = count === 1 ? decimalPoint(t) : t;
    return typeof dp === 'string' ? dp : t;
  };
  return { get, set: (v) => (input.value = v), def: typeof def === 'function' ? def : () => def, check };
}

/** A control for a <select>: the value must be one of its options. */
export function selectInput(select, def) {
  return {
    get: () => select.value,
    set: (v) => (select.value = v),
    def: () => def,
    check: (v) => ([...select.options].some((o) => o.value === v) ? null : `must be one of ${[...select.options].map((o) => o.value || '(empty)').join(', ').slice(0, 300)}`),
  };
}

/** A checkbox: "1" / "0". */
export function checkboxInput(box, def) {
  return {
    get: () => (box.checked ? '1' : '0'),
    set: (v) => (box.checked = v === '1'),
    def: () => (def ? '1' : '0'),
    check: (v) => (v === '1' || v === '0' ? null : 'must be 1 or 0'),
  };
}
