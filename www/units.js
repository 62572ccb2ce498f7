// Physical units: the unit suffixes an input accepts ("455 kN", "28 km/h", "30 mm"; the
// field's dimension only), and the unit toggle of the results (nondimensional model units or
// engineering units: mm, m/s², kN, Hz, Ω also as cable speed in km/h).
import { parseNumber, quote, decimalPoint } from './util.js';

/**
 * Dimensions: each a map unit → factor to the dimension's SI unit (the first entry), a number
 * or a ratio [numerator, denominator] (so that 8 m/s is 28.8 km/h exactly). Every field unit
 * of the page belongs to one of them.
 */
const DIMENSIONS = {
  length: { m: 1, mm: 1e-3, cm: 1e-2, km: 1e3 },
  force: { N: 1, kN: 1e3, MN: 1e6 },
  mass: { kg: 1, g: 1e-3, t: 1e3 },
  speed: { 'm/s': 1, 'km/h': [1, 3.6] },
  angle: { rad: 1, mrad: 1e-3, deg: [Math.PI, 180], '°': [Math.PI, 180] },
  stiffness: { 'N/m': 1, 'kN/m': 1e3, 'MN/m': 1e6, 'kN/mm': 1e6, 'N/mm': 1e3 },
  massPerLength: { 'kg/m': 1, 't/m': 1e3 },
  flexural: { 'N·m²': 1, 'kN·m²': 1e3, 'MN·m²': 1e6 },
  rotDamping: { 'N·m·s/rad': 1, 'kN·m·s/rad': 1e3 },
  linDamping: { 'N·s/m': 1, 'kN·s/m': 1e3 },
  time: { s: 1, ms: 1e-3 },
  frequency: { Hz: 1 },
  acceleration: { 'm/s²': 1 },
};

/** Spellings accepted for a unit (ASCII forms of the page's symbols). */
const normalize = (u) =>
  u
    .replace(/\s+/g, '')
    .replace(/\*/g, '·')
    .replace(/\^2|2$/g, '²')
    .replace(/^Nm·s\/rad$/, 'N·m·s/rad')
    .replace(/^Nm²$/, 'N·m²')
    .replace(/^kNm²$/, 'kN·m²')
    .replace(/^MNm²$/, 'MN·m²')
    .replace(/^Ns\/m$/, 'N·s/m')
    .replace(/^kph$|^kmh$/, 'km/h');

/** The dimension of a unit symbol, or null. */
export function dimensionOf(unit) {
  for (const [d, units] of Object.entries(DIMENSIONS)) if (Object.hasOwn(units, unit)) return d;
  return null;
}

const QTY_RE = /^\s*([+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)\s*([^\d\s+-.][^]*)?$/;

/**
 * Parse a number with an optional unit suffix of the field's dimension, into the field's unit:
 * `parseQuantity("455 kN", "N")` → { value: 455000 }; `parseQuantity("30 kg", "m")` →
 * { error: '"30 kg": kg is not a unit of length (use m, mm, cm, km)' }. A bare number is in
 * the field's unit. Fields without a unit (nondimensional) take bare numbers only. A decimal
 * comma is read as a point (util.js decimalPoint).
 */
export function parseQuantity(text, fieldUnit) {
  // a decimal comma ("0,005") is read as a point; an ambiguous one ("1,000") is an error
  const dp = decimalPoint(text);
  if (typeof dp !== 'string') return dp;
  const t = dp;
  const bare = parseNumber(t);
  if (bare !== null) return { value: bare };
  const m = QTY_RE.exec(t);
  if (!m || !m[2]) return { error: `${quote(t)} is not a number` };
  const v = parseNumber(m[1]);
  if (v === null) return { error: `${quote(t)} is not a number` };
  const unit = normalize(m[2]);
  const dim = dimensionOf(fieldUnit);
  if (!dim) return { error: dimensionOf(unit) ? `${quote(t)}: this field is nondimensional, give a number without a unit` : `${quote(t)} is not a number` };
  const units = DIMENSIONS[dim];
  const dimName = dim.replace(/([A-Z])/g, ' $1').toLowerCase();
  if (!dimensionOf(unit)) return { error: `${quote(t)} is not a number (nor a number with a unit of ${dimName}: ${Object.keys(units).join(', ')})` };
  if (!Object.hasOwn(units, unit)) {
    return { error: `${quote(t)}: ${quote(m[2], 12)} is not a unit of ${dim.replace(/([A-Z])/g, ' $1').toLowerCase()} (use ${Object.keys(units).join(', ')})` };
  }
  const [nu, du] = [].concat(units[unit], 1);
  const [nf, df] = [].concat(units[fieldUnit], 1);
  const value = unit === fieldUnit ? v : (v * nu * df) / (du * nf);
  return Number.isFinite(value) ? { value } : { error: `${quote(t)} is out of range` };
}

/** A parser for one field unit: text → number or null (for inputs that only need the value). */
export const quantityParser = (fieldUnit) => (text) => {
  const r = parseQuantity(text, fieldUnit);
  return r.error ? null : r.value;
};

// The result unit toggle ('model' or 'eng'); views read it when they draw.
let system = 'model';
const listeners = new Set();
export const unitSystem = () => system;
export function setUnitSystem(s) {
  const next = s === 'eng' ? 'eng' : 'model';
  if (next === system) return;
  system = next;
  for (const f of listeners) f(system);
}
export const onUnitSystem = (f) => listeners.add(f);
export const engineering = () => system === 'eng';

/**
 * Cable speed V_c [km/h] ↔ excitation Ω (nondimensional, time unit tc [s]) for the interwire
 * distance L_per [m]: Ω = 2π V_c tc / L_per (paper §2).
 */
export const kmhFromOmega = (omega, lper, tc) => ((omega * lper) / (2 * Math.PI * tc)) * 3.6;
export const omegaFromKmh = (kmh, lper, tc) => (2 * Math.PI * (kmh / 3.6) * tc) / lper;
