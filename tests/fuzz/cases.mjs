// Building one fuzz case from (seed, index) and judging its outcome. Used by the child
// processes (child.mjs) and by `run.mjs --case i` to replay one case.
import { EXPORTS, knownKeys } from './exports.mjs';
import { rng, caseSeed, clone, mutate, WRONG_TYPES, THROWN, UNKNOWN_KEYS, throwingProxy, revokedProxy, TRAPS } from './gen.mjs';

const WEIGHTS = { defaultParams: 1, internalResonancePresets: 1, modal: 3, timeSweep: 3 };
const TABLE = EXPORTS.flatMap((e) => Array(WEIGHTS[e.name] ?? 3).fill(e));

/** Time budget of a sweep with a cancelling callback [ms]. */
export const SWEEP_BUDGET_MS = 120;

/**
 * Case `i` of the run `seed`: { entry, args, what, deterministic }. `api` is the package (for
 * defaults and presets); `huge` allows the largest mesh (ne = 400, nb = 10).
 */
export function buildCase(api, seed, i, { huge = true } = {}) {
  const r = rng(caseSeed(seed, i));
  const entry = r.pick(TABLE);
  const what = [];
  const args = [];
  let deterministic = true;
  // params
  let params = api.defaultParams();
  const size = r.next();
  if (size < 0.1) {
    params.ne = r.int(9, 60);
    params.nb = r.int(1, 10);
    what.push(`ne ${params.ne} nb ${params.nb}`);
  } else if (size < 0.103 && huge) {
    params.ne = 400;
    params.nb = 10;
    what.push('ne 400 nb 10');
  }
  // the contact law and the end stops (issues 23, 26): both laws, stops on and off
  if (r.chance(0.15)) {
    params.contact = 'unilateral';
    what.push('contact unilateral');
  }
  if (params.stops && r.chance(0.1)) {
    params.stops.enabled = true;
    what.push('stops on');
  }
  // (branch hbconv) contact law strings that are not a law, and the static preloads (which
  // enter the unilateral law) over and beyond their ranges
  if (r.chance(0.03)) {
    params.contact = r.pick(['Unilateral', 'unilateral ', '', 'none', 'one-sided', 'bilateral\u0000', 1, null, true, ['unilateral'], { law: 'unilateral' }]);
    what.push(`contact ${JSON.stringify(params.contact)}`);
  }
  if (params.staticLoads && typeof params.staticLoads === 'object' && r.chance(0.05)) {
    const k = r.next();
    if (k < 0.4) {
      params.staticLoads.perRoller = Array.from({ length: 8 }, () => r.pick([r.log(1e-3, 1e10), 1, 1e8, 0, -1, 13650]));
      what.push('staticLoads.perRoller');
    } else if (k < 0.7) {
      params.staticLoads.deflectionAngle = r.pick([r.log(1e-6, 10), 1e-4, 1.5, 0, -0.1]);
      what.push(`staticLoads.deflectionAngle ${params.staticLoads.deflectionAngle}`);
    } else {
      params.staticLoads.allowableLoad = r.pick([r.log(1e-2, 1e12), 1, 1e9, 0]);
      what.push(`staticLoads.allowableLoad ${params.staticLoads.allowableLoad}`);
    }
  }
  const dofs = 7 + params.ne - 1 + params.nb;
  const quiet = entry.name === 'timeSweep' && r.chance(0.1); // sweep without a cancelling callback
  if (!quiet) {
    const nm = r.chance(0.45) ? 0 : r.int(1, 3);
    for (let k = 0; k < nm; k++) {
      const m = mutate(r, params);
      params = m.root;
      what.push(`params.${m.what}`);
      if (m.terminal) break;
    }
    if (r.chance(0.02)) {
      params = r.chance(0.5) ? r.pick(WRONG_TYPES)() : r.chance(0.5) ? revokedProxy(params) : throwingProxy(params, r.pick(TRAPS), r.pick(THROWN));
      what.push('params replaced');
    }
  }
  // options
  let options;
  if (entry.options) {
    const o = r.next();
    if (o < 0.05 && !quiet) options = r.chance(0.5) ? undefined : null;
    else if (entry.preset && o < 0.3) options = clone(entry.preset(r, api));
    else {
      options = {};
      for (const [k, g] of Object.entries(entry.options)) if (r.chance(0.5) || entry.required?.includes(k)) options[k] = g(r, dofs);
      if (entry.atLeastOne && !entry.atLeastOne.some((k) => k in options)) options[entry.atLeastOne[0]] = entry.options[entry.atLeastOne[0]](r, dofs);
      if (quiet) Object.assign(options, { n: r.int(1, 2), periods: r.int(1, 3), stepsPerPeriod: r.int(8, 40), measurePeriods: 1 });
    }
    // (branch hbconv) H and N under the unilateral law: ranges [1, 40] and [2H + 2, 4096]; the
    // out-of-range values are refused by name at once; without a given H the unilateral default
    // (H = 7 with N = 512 samples) is too slow for a fuzz case, so a small H is always given
    // (params may be a hostile proxy by now: read it guarded)
    const unilateral = (() => { try { return params?.contact === 'unilateral'; } catch { return false; } })();
    if (entry.name === 'periodicResponse' && unilateral && options && typeof options === 'object' && !Array.isArray(options)) {
      const k = r.next();
      if (k < 0.25) {
        options.harmonics = r.pick([0, 41, 100, 26, 40.5, -1]);
        if (options.harmonics === 26) options.samples = r.pick([53, 4097, 1e6]); // H 26 is valid: a bad N
        what.push(`unilateral harmonics ${options.harmonics} samples ${options.samples}`);
      } else if (k < 0.4) {
        options.harmonics = r.int(1, 4);
        options.samples = r.pick([2 * options.harmonics + 1, 4097, 8192, 0]);
        what.push(`unilateral harmonics ${options.harmonics} samples ${options.samples}`);
      } else {
        options.harmonics ??= r.int(1, 4);
      }
    }
    if (!quiet && options && typeof options === 'object') {
      const nm = r.chance(0.4) ? 0 : r.int(1, 3);
      for (let k = 0; k < nm; k++) {
        const m = mutate(r, options);
        options = m.root;
        what.push(`options.${m.what}`);
        if (m.terminal) break;
      }
    }
    if (!quiet && r.chance(0.02)) {
      options = r.chance(0.5) ? r.pick(WRONG_TYPES)() : throwingProxy(options ?? {}, r.pick(TRAPS), r.pick(THROWN));
      what.push('options replaced');
    }
  }
  // onProgress
  let progress;
  if (entry.args.includes('onProgress')) {
    const c = r.next();
    const cr = rng(caseSeed(seed ^ 0x5bd1e995, i)); // return values, consumed while running
    if (quiet) {
      progress = r.chance(0.5) ? undefined : () => undefined;
      what.push('no cancelling callback');
    } else if (c < 0.08) {
      const k = r.int(0, 5);
      const thrown = r.pick(THROWN);
      let calls = 0;
      progress = () => { if (calls++ >= k) throw thrown(); return true; };
      deterministic = k === 0; // partial calls come by time, so call k > 0 falls at varying steps
      what.push(`onProgress throws at call ${k}`);
    } else if (c < 0.13) {
      const k = r.int(0, 8);
      let calls = 0;
      progress = () => calls++ < k;
      deterministic = k === 0;
      what.push(`onProgress false at call ${k}`);
    } else if (c < 0.17) {
      progress = r.pick(WRONG_TYPES)();
      if (typeof progress === 'function') progress = 'not a function';
      what.push('onProgress wrong type');
    } else if (c < 0.2) {
      progress = new Proxy(() => true, { apply() { throw new Error('apply trap'); } });
      what.push('onProgress proxy');
    } else {
      // cancels after the budget; any other value continues; sometimes re-enters the module
      const reenter = r.chance(0.1);
      let t0 = null;
      progress = () => {
        t0 ??= performance.now();
        if (reenter) api.modal(api.defaultParams());
        return performance.now() - t0 > SWEEP_BUDGET_MS ? false : cr.pick([true, undefined, 1, 'x', null, 0, {}, NaN]);
      };
      deterministic = false;
      if (reenter) what.push('onProgress re-enters');
    }
  }
  for (const a of entry.args) args.push(a === 'params' ? params : a === 'options' ? options : progress);
  // (a sweep without its callback runs the paper protocol unless its options are small)
  if (r.chance(0.01) && args.length && (entry.name !== 'timeSweep' || quiet)) {
    args.pop(); // a missing argument
    what.push('last argument missing');
  }
  return { entry, args, what: what.join('; ') || 'typical', deterministic };
}

// ---------------------------------------------------------------------------------------------
// Judging

/** Significant digits of the longest number in a message (leading zeros do not count). */
export function longestNumber(msg) {
  return Math.max(0, ...(msg.match(/\d+(?:\.\d+)?/g) ?? []).map((t) => t.replace('.', '').replace(/^0+/, '').length));
}

const WORDING = /invalid type|expected (usize|f64|u64|a |one of `)|unit value|JsValue|\benum [A-Z]|\bstruct [A-Z]|Some\(|\bNone\b|Reflect\.get|floating point|called on non-object|RuntimeError|unreachable|memory access|panicked/;
const PATH_RE = /^(params|options|onProgress)((?:\.[A-Za-z_$][\w$]*|\[\d+\]|\["(?:[^"\\]|\\.)*"\])*): (.+)$/s;

/** The error's kind, for the counts. */
export function errorKind(msg) {
  const rule = msg.replace(PATH_RE, '$3');
  const kinds = [
    ['could not be read', /could not be read/], ['unknown key', /unknown (field|option)/], ['required', /is required/],
    ['not a number', /must be a number/], ['not a whole number', /must be a whole number/], ['not a name', /must be one of/],
    ['not an array', /must be an array/], ['not an object', /must be a plain object/], ['not a boolean', /must be true or false/],
    ['not data', /must be data/], ['too large', /too large|too long|too deeply|key that is too long/], ['non-finite', /must be a finite number/],
    ['combination', /combination/], ['range', /must (lie|be) (in|within|0 or in)|must be (> 0|>= 0)|must be 0|at most|must list|must be \[/],
    ['order', /ordered/], ['cancelled', /cancelled/], ['callback threw', /^threw /], ['callback type', /must be a function/],
    ['integration', /time integration failed/], ['no load on mode', /no component/], ['continuation', /fixed point|corrector|stopped after/],
    ['2:1 pair', /2:1|quadratic interaction|must be above/], ['DOF count', /one value per DOF/], ['x or xs', /give x/],
    ['invalid length', /invalid length/], ['guard: non-finite result', /non-finite result/],
  ];
  for (const [k, re] of kinds) if (re.test(rule)) return k;
  return 'other';
}

/** A failure description, or null for a proper error. */
export function judgeError(entry, err, defaults) {
  if (!(err instanceof Error)) return ['non-Error thrown', String(err)];
  if (err instanceof WebAssembly.RuntimeError) return ['trap', err.message];
  const msg = err.message;
  if (WORDING.test(msg)) return [/RuntimeError|unreachable|memory access/.test(msg) ? 'trap' : 'wording', msg];
  if (longestNumber(msg) > 7) return ['long number', msg];
  if (msg.length > 400) return ['too long', msg.slice(0, 120)];
  if (/non-finite result/.test(msg)) return ['non-finite result (guard)', msg];
  const m = PATH_RE.exec(msg);
  if (!m) return ['no field', msg];
  const [, root, rest] = m;
  const first = /^\.([A-Za-z_$][\w$]*)|^\["((?:[^"\\]|\\.)*)"\]/.exec(rest);
  if (first) {
    const key = first[1] ?? JSON.parse(`"${first[2]}"`);
    const known = knownKeys(entry, defaults)[root];
    if (!known.has(key) && !UNKNOWN_KEYS.some((u) => u === key || (u.length > 40 && key.startsWith(u.slice(0, 30))))) return ['unknown field named', msg];
  }
  return null;
}

/** The first NaN / ±Infinity in an OK result (path), or null. */
export function nonFinite(v, path = '') {
  if (typeof v === 'number') return Number.isFinite(v) ? null : path || '(result)';
  if (ArrayBuffer.isView(v)) {
    for (let i = 0; i < v.length; i++) if (!Number.isFinite(v[i])) return `${path}[${i}]`;
    return null;
  }
  if (Array.isArray(v)) {
    for (let i = 0; i < v.length; i++) { const p = nonFinite(v[i], `${path}[${i}]`); if (p) return p; }
    return null;
  }
  if (v && typeof v === 'object') {
    for (const [k, x] of Object.entries(v)) { const p = nonFinite(x, `${path}.${k}`); if (p) return p; }
  }
  return null;
}

/** Canonical text of a result (numbers by their bits), for the determinism check. */
export function canon(v) {
  const f = new Float64Array(1);
  const u = new Uint32Array(f.buffer);
  const num = (x) => { f[0] = x; return `${u[1].toString(16)}:${u[0].toString(16)}`; };
  const go = (x) => {
    if (typeof x === 'number') return num(x);
    if (ArrayBuffer.isView(x)) return `F[${Array.from(x, num).join(',')}]`;
    if (Array.isArray(x)) return `[${x.map(go).join(',')}]`;
    if (x && typeof x === 'object') return `{${Object.keys(x).sort().map((k) => `${k}:${go(x[k])}`).join(',')}}`;
    return JSON.stringify(x);
  };
  return go(v);
}
