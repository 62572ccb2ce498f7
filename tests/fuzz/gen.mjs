// Random inputs for the fuzz suite: a seeded PRNG (every case is a pure function of the seed
// and its index, so any case can be replayed alone), special values, wrong types and shapes,
// hostile objects (throwing getters, Proxy traps, revoked proxies), unknown keys, huge sizes.

/** mulberry32: a small, well-mixed 32-bit PRNG. */
export function rng(seed) {
  let a = seed >>> 0;
  const next = () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
  const r = {
    next,
    int: (lo, hi) => lo + Math.floor(next() * (hi - lo + 1)),
    pick: (arr) => arr[Math.floor(next() * arr.length)],
    chance: (p) => next() < p,
    real: (lo, hi) => lo + (hi - lo) * next(),
    log: (lo, hi) => Math.exp(Math.log(lo) + (Math.log(hi) - Math.log(lo)) * next()),
  };
  return r;
}

/** The seed of case `i` of a run with seed `seed`. */
export function caseSeed(seed, i) {
  let h = (Math.imul(seed >>> 0, 0x9e3779b1) ^ Math.imul(i >>> 0, 0x85ebca6b)) >>> 0;
  h ^= h >>> 16;
  h = Math.imul(h, 0x7feb352d) >>> 0;
  h ^= h >>> 15;
  return h >>> 0;
}

export const SPECIAL_NUMBERS = [
  0, -0, 1, -1, 0.5, 1.5, 2, 2.5, 3, 4, 7, 8, 9, 10, 20, 30, 31, 400, 401, -3,
  NaN, Infinity, -Infinity, 1e-300, -1e-300, 5e-324, -5e-324, 2.2250738585072014e-308, 1e-200, 1e-160, 1e-150,
  1e-12, 1e-6, 1e6, 1e12, 1e100, 1e200, 1e300, -1e300, Number.MAX_VALUE, -Number.MAX_VALUE, Number.MAX_SAFE_INTEGER,
  2 ** 53 + 2, 2 ** 32, 2 ** 32 - 1, 2 ** 31, 1e9, 1e21, Number.EPSILON, Math.PI, -Math.PI,
];

/** Values of the wrong type (fresh on every call). */
export const WRONG_TYPES = [
  () => null, () => undefined, () => 'x', () => '1e8', () => '', () => ' 3 ', () => 'NaN', () => true, () => false,
  () => [], () => ({}), () => [1, 2], () => [[]], () => function f() {}, () => () => 1, () => Symbol('s'), () => 10n,
  () => new Date(0), () => new Map([[1, 2]]), () => new Set(), () => /x/, () => new Float32Array(3), () => new BigInt64Array(2),
  () => new (class Foo { constructor() { this.a = 1; } })(), () => Object.create(null), () => new Number(3), () => new String('up'),
  () => new Boolean(false), () => new ArrayBuffer(8), () => new DataView(new ArrayBuffer(8)), () => Promise.resolve(1),
  () => new Error('value'), () => 'a'.repeat(2000), () => '\ud800', () => ({ valueOf: () => 3 }), () => ({ toString: () => '3' }),
];

/** What a getter, trap or callback throws (fresh on every call). */
export const THROWN = [
  () => new Error('boom'), () => new TypeError('type'), () => new RangeError('range'), () => undefined, () => null,
  () => 42, () => 'a string', () => ({ message: 5 }), () => ({ message: 'not an Error' }), () => Symbol('t'), () => 12n,
  () => { const e = new Error('x'); Object.defineProperty(e, 'message', { get() { throw new Error('meta'); } }); return e; },
  () => new Proxy({}, { get() { throw new Error('proxy thrown'); } }),
  () => { const e = new Error('m'.repeat(5000)); return e; },
];

/** Unknown keys: typos, Object.prototype names, odd strings. */
export const UNKNOWN_KEYS = [
  'constructor', 'toString', 'valueOf', 'hasOwnProperty', 'isPrototypeOf', 'propertyIsEnumerable', 'toLocaleString',
  '__proto__', '__defineGetter__', '__lookupSetter__', 'toJSON', 'then', 'length', 'bogus', 'cableTensionn', 'Mode', 'MODE',
  '', ' ', '0', '-1', 'a.b', 'a b', 'x'.repeat(300), 'ü', '\u{1F600}', 'params', 'options',
];

/** `obj[key]` becomes a getter that throws. */
export function throwingGetter(obj, key, thrown) {
  Object.defineProperty(obj, key, { enumerable: true, configurable: true, get() { throw thrown(); } });
}

/** A Proxy around `target` whose `trap` throws. */
export function throwingProxy(target, trap, thrown) {
  return new Proxy(target, { [trap]() { throw thrown(); } });
}

export const TRAPS = ['get', 'ownKeys', 'getOwnPropertyDescriptor', 'getPrototypeOf', 'has'];

export function revokedProxy(target = {}) {
  const r = Proxy.revocable(target, {});
  r.revoke();
  return r.proxy;
}

/** A deep copy of plain data (arrays, typed arrays as plain arrays, plain objects). */
export function clone(v) {
  if (ArrayBuffer.isView(v)) return Array.from(v);
  if (Array.isArray(v)) return v.map(clone);
  if (v && typeof v === 'object') return Object.fromEntries(Object.entries(v).map(([k, x]) => [k, clone(x)]));
  return v;
}

/** Every path to a leaf or an inner node of plain data: [['mP'], ['mP', 3], ['damping'], …]. */
export function paths(v, prefix = []) {
  const out = [];
  if (Array.isArray(v)) v.forEach((x, i) => { out.push([...prefix, i]); out.push(...paths(x, [...prefix, i])); });
  else if (v && typeof v === 'object') for (const [k, x] of Object.entries(v)) { out.push([...prefix, k]); out.push(...paths(x, [...prefix, k])); }
  return out;
}

export function getAt(v, path) {
  return path.reduce((o, k) => (o === null || o === undefined ? undefined : o[k]), v);
}

/** The parent of `path` in `root` (created as objects where missing) and the last key. */
export function parentOf(root, path) {
  let o = root;
  for (const k of path.slice(0, -1)) {
    if (o[k] === null || typeof o[k] !== 'object') o[k] = {};
    o = o[k];
  }
  return [o, path[path.length - 1]];
}

/** A number near `v`: scaled by up to 10^±k. */
export function perturbNumber(r, v) {
  const k = r.pick([0.3, 1, 3, 8, 30, 300]);
  const base = typeof v === 'number' && Number.isFinite(v) && v !== 0 ? v : r.pick([1, 0.3, 1e-3]);
  const s = base * 10 ** r.real(-k, k);
  return r.chance(0.2) ? -s : r.chance(0.1) ? Math.round(s) : s;
}

/**
 * Mutate `root` (plain data, changed in place; a hostile replacement of the root itself is
 * returned). Returns { root, what, terminal }: after a terminal mutation (hostile objects,
 * huge sizes) the value must not be walked again, not even by the fuzzer.
 */
export function mutate(r, root, opts = {}) {
  try {
    return mutateIn(r, root, opts);
  } catch (e) {
    // the value became one the fuzzer itself cannot walk (e.g. after a wrong type in a typed
    // array): leave it as it is
    return { root, terminal: true, what: `none (${String(e && e.message).slice(0, 40)})` };
  }
}

function mutateIn(r, root, { allowHostile = true } = {}) {
  const ps = paths(root);
  const kind = r.pick(['scale', 'scale', 'scale', 'special', 'special', 'wrongType', 'shape', 'delete', 'unknownKey', 'hostile', 'hostile', 'huge']);
  if (!ps.length || (kind === 'hostile' && !allowHostile)) return { root, what: 'none' };
  const path = r.pick(ps);
  let [parent, key] = parentOf(root, path);
  if (ArrayBuffer.isView(parent) && path.length > 1) {
    // typed array elements cannot hold other types nor getters: mutate a plain copy
    const [gp, gk] = parentOf(root, path.slice(0, -1));
    gp[gk] = Array.from(parent);
    parent = gp[gk];
  }
  const cur = parent[key];
  const at = path.join('.');
  switch (kind) {
    case 'scale':
      if (typeof cur === 'number') { parent[key] = perturbNumber(r, cur); return { root, what: `${at} scaled` }; }
      parent[key] = r.pick(SPECIAL_NUMBERS);
      return { root, what: `${at} special` };
    case 'special':
      parent[key] = r.pick(SPECIAL_NUMBERS);
      return { root, what: `${at} = special` };
    case 'wrongType':
      parent[key] = r.pick(WRONG_TYPES)();
      return { root, what: `${at} wrong type` };
    case 'shape':
      if (ArrayBuffer.isView(cur)) {
        parent[key] = Array.from(cur).slice(0, Math.max(0, cur.length - 1));
        return { root, what: `${at} length` };
      }
      if (Array.isArray(cur)) {
        if (r.chance(0.5)) cur.push(r.chance(0.5) ? cur[0] : 1); else cur.pop();
        return { root, what: `${at} length` };
      }
      parent[key] = r.chance(0.5) ? [cur] : { value: cur };
      return { root, what: `${at} reshaped` };
    case 'delete':
      if (ArrayBuffer.isView(parent)) return { root, what: 'none' };
      if (Array.isArray(parent)) parent.length = Math.max(0, parent.length - 1); else delete parent[key];
      return { root, what: `${at} deleted` };
    case 'unknownKey': {
      const obj = cur && typeof cur === 'object' && !Array.isArray(cur) && r.chance(0.5) ? cur : Array.isArray(parent) ? root : parent;
      const k = r.pick(UNKNOWN_KEYS);
      Object.defineProperty(obj, k, { value: r.chance(0.5) ? 1 : r.pick(WRONG_TYPES)(), enumerable: true, writable: true, configurable: true });
      return { root, what: `unknown key ${JSON.stringify(k.slice(0, 20))}` };
    }
    case 'hostile': {
      const how = r.pick(['getter', 'getter', 'proxy', 'revoked', 'toJSON', 'rootProxy']);
      const thrown = r.pick(THROWN);
      if (how === 'getter') { throwingGetter(parent, key, thrown); return { root, terminal: true, what: `${at} throwing getter` }; }
      if (how === 'proxy' && cur && typeof cur === 'object') { parent[key] = throwingProxy(cur, r.pick(TRAPS), thrown); return { root, terminal: true, what: `${at} throwing proxy` }; }
      if (how === 'revoked') { parent[key] = revokedProxy(cur && typeof cur === 'object' ? cur : {}); return { root, terminal: true, what: `${at} revoked proxy` }; }
      if (how === 'toJSON') {
        Object.defineProperty(cur && typeof cur === 'object' ? cur : root, 'toJSON', { enumerable: r.chance(0.5), configurable: true, get() { throw thrown(); } });
        return { root, terminal: true, what: `${at} toJSON getter` };
      }
      return { root: throwingProxy(root, r.pick(TRAPS), thrown), terminal: true, what: 'root throwing proxy' };
    }
    case 'huge': {
      const how = r.pick(['array', 'string', 'sparse', 'deep', 'keys']);
      if (how === 'array') parent[key] = new Array(r.pick([1e3, 1e5, 6e5])).fill(r.chance(0.5) ? 1 : 0.5);
      else if (how === 'string') parent[key] = 'x'.repeat(r.pick([1e3, 1e5, 1e6]));
      else if (how === 'sparse') { const a = []; a.length = r.pick([2 ** 32 - 1, 1e7]); parent[key] = a; }
      else if (how === 'deep') { let d = 1; for (let i = 0; i < 40; i++) d = [d]; parent[key] = d; }
      else parent[key] = Object.fromEntries(Array.from({ length: r.pick([100, 6e5]) }, (_, i) => [`k${i}`, i]));
      return { root, terminal: true, what: `${at} huge ${how}` };
    }
    default:
      return { root, what: 'none' };
  }
}
