// Small DOM and number helpers. Text goes into the DOM through textContent only: nothing that
// comes from the URL, an input or the library is ever parsed as HTML.

/** Create an element: el('button', { class: 'x', type: 'button', text: 'Go' }, [children]). */
export function el(tag, attrs = {}, children = []) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === undefined || v === null || v === false) continue;
    if (k === 'text') e.textContent = String(v);
    else if (k === 'class') e.className = v;
    else if (k.startsWith('on') && typeof v === 'function') e.addEventListener(k.slice(2), v);
    else e.setAttribute(k, v === true ? '' : String(v));
  }
  for (const c of [].concat(children)) {
    if (c === null || c === undefined || c === false) continue;
    e.appendChild(typeof c === 'string' ? document.createTextNode(c) : c);
  }
  return e;
}

export const $ = (id) => document.getElementById(id);

/** A strict decimal number: "12", "-1.5", ".5", "2e-3". No hex, no blanks, no "Infinity". */
const NUMBER_RE = /^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/;
export function parseNumber(s) {
  const t = String(s).trim();
  if (!NUMBER_RE.test(t)) return null;
  const v = Number(t);
  return Number.isFinite(v) ? v : null;
}

/**
 * A decimal comma read as a point ("0,005" → "0.005", "2,5 kN" → "2.5 kN"), or { error } when
 * it is ambiguous: a non-zero integer part and exactly three digits after the comma ("1,000"
 * could be a thousands separator). Text without a comma is returned as it is.
 */
export function decimalPoint(text) {
  const t = String(text).trim();
  const m = /^([+-]?)(\d+),(\d+)((?:[eE][+-]?\d+)?(?:\s*\S.*)?)$/.exec(t);
  if (!m || t.indexOf(',') !== t.lastIndexOf(',')) return t;
  if (!/^0+$/.test(m[2]) && m[3].length === 3) return { error: `${quote(t)}: a decimal comma or a thousands separator? Write ${m[1]}${m[2]}.${m[3]} or ${m[1]}${m[2]}${m[3]}` };
  return `${m[1]}${m[2]}.${m[3]}${m[4]}`;
}

/** Comma-separated list of strict numbers, or null. */
export function parseList(s) {
  const parts = String(s).split(',');
  const out = [];
  for (const p of parts) {
    const v = parseNumber(p);
    if (v === null) return null;
    out.push(v);
  }
  return out;
}

/** Shortest round-tripping text of a number (for the URL and exports). */
export function numText(v) {
  return String(v);
}

/** A number as an input shows it: 6 significant digits (the full value is kept beside it). */
export function inputText(v) {
  if (typeof v !== 'number' || !Number.isFinite(v)) return String(v);
  if (Number.isInteger(v) && Math.abs(v) < 1e15) return String(v);
  const s = Number(v.toPrecision(6)).toString();
  return s.length <= String(v).length ? s : String(v);
}

/** Display format with `d` significant digits. */
export function fmt(v, d = 4) {
  if (v === null || v === undefined || Number.isNaN(v)) return '—';
  if (v === 0) return '0';
  const a = Math.abs(v);
  if (a >= 1e-3 && a < 1e5) return Number(v.toPrecision(d)).toString();
  return v.toExponential(d - 1);
}

/** Longest message the page shows (the library caps its own at 400 characters). */
export const MAX_MESSAGE = 400;

/** `text` cut to `n` characters, ending in "…" when cut. */
export function cap(text, n = MAX_MESSAGE) {
  const s = String(text);
  return s.length > n ? `${s.slice(0, n - 1)}…` : s;
}

/** What the user typed, quoted and cut to `n` characters (never echoed whole). */
export function quote(text, n = 40) {
  return `"${cap(text, n)}"`;
}

/**
 * A message in the page's words: capped, and any deserializer wording that might still reach
 * the page ("invalid type: floating point `9.5`, expected usize") turned into a plain rule.
 */
export function plainMessage(text) {
  let s = String(text);
  s = s.replace(/invalid type: ([^,`]*?)\s*`([^`]*)`, expected (?:usize|u32|u64|an? integer)/g, 'must be a whole number >= 0 (got $2)');
  s = s.replace(/invalid type: ([^,]*?), expected ([^()\n]+)/g, 'must be $2 (got $1)');
  s = s.replace(/\b(?:usize|u32|u64)\b/g, 'whole number');
  s = s.replace(/\bf64\b/g, 'number');
  return cap(s);
}

export function errorMessage(e) {
  return plainMessage(e && e.message ? e.message : String(e));
}

/** Debounce to the next animation frame (coalesces bursts of input events). */
export function rafDebounce(fn) {
  let pending = false;
  return () => {
    if (pending) return;
    pending = true;
    requestAnimationFrame(() => {
      pending = false;
      fn();
    });
  };
}
