// The one place where the wasm module reads a caller's value (src/wasm.rs, "How a binding reads
// its inputs"). Everything that can run the caller's code (getters, Proxy traps, lengths, keys)
// happens here inside try/catch, so that no JS exception ever unwinds through wasm frames; the
// result is inert text that src/api/input.rs decodes. Imported by src/wasm.rs with
// #[wasm_bindgen(module = "/src/snapshot.js")] and copied into the package's snippets/.

// Built-ins captured at load, so that a later change to them cannot reach the reads below.
const isArray = Array.isArray;
const isView = ArrayBuffer.isView;
const keysOf = Object.keys;
const protoOf = Object.getPrototypeOf;
const toText = Object.prototype.toString;
const stringify = JSON.stringify;
const fnCall = Function.prototype.call;

// A count in a message: exact up to 1e6, then 3 significant digits (4.29e9).
function count3(n) {
  if (n < 1e6) return String(n);
  const e = Math.floor(Math.log10(n));
  return `${Number((n / 10 ** e).toPrecision(3))}e${e}`;
}

function cut(s, n) {
  return s.length > n ? `${s.slice(0, n - 1)}\u2026` : s;
}

// Lone surrogates (not valid UTF-8) as U+FFFD, so that the text always decodes.
function wellFormed(s) {
  return s.replace(/[\uD800-\uDBFF](?![\uDC00-\uDFFF])|(^|[^\uD800-\uDBFF])[\uDC00-\uDFFF]/g, (m) => (m.length === 2 ? `${m[0]}\uFFFD` : '\uFFFD'));
}

/** What a callback, getter or trap threw, in words: "threw Error: boom", "threw undefined". */
export function rb_describe_thrown(e) {
  try {
    if (e === null) return 'threw null';
    const t = typeof e;
    if (t === 'object' || t === 'function') {
      let msg;
      let name;
      try { msg = e.message; } catch (_) { msg = undefined; }
      try { name = e.name; } catch (_) { name = undefined; }
      if (typeof msg === 'string') return `threw ${cut(wellFormed((typeof name === 'string' && name ? `${name}: ` : '') + msg), 160)}`;
      return t === 'function' ? 'threw a function' : 'threw an object that is not an Error';
    }
    if (t === 'string') return `threw the string ${cut(stringify(wellFormed(e)), 160)}`;
    if (t === 'symbol') return 'threw a symbol';
    return `threw ${String(e)}`;
  } catch (_) {
    return 'threw a value that cannot be described';
  }
}

/**
 * A plain-data copy of `value` as text (format: src/api/input.rs): "J" + JSON, or
 * "E" + JSON [path, reason] for the first part that cannot be read or breaks a cap
 * (nesting deeper than maxDepth, more than maxValues array elements and keys in all, a string
 * or key longer than maxString).
 */
export function rb_snapshot(value, maxDepth, maxValues, maxString) {
  const path = [];
  let count = 0;
  const FAIL = {};
  let reason = '';
  const fail = (r) => {
    reason = r;
    return FAIL;
  };
  const quote = (s) => stringify(wellFormed(s));
  const unreadable = (e) => fail(`could not be read (${rb_describe_thrown(e)})`);
  const describeObject = (v) => {
    let tag;
    try { tag = String(fnCall.call(toText, v)).slice(8, -1); } catch (_) { tag = 'Object'; }
    if (tag === 'Object') return 'an object of a class (not a plain object)';
    return `${/^[AEIOU]/.test(tag) ? 'an' : 'a'} ${cut(tag, 40)}`;
  };
  const tooLarge = (n) => fail(`is too large (${count3(n)} values; at most ${count3(maxValues)} values in all)`);
  function one(v, depth) {
    switch (typeof v) {
      case 'number':
        if (v !== v) return '{"x":"NaN"}';
        if (v === Infinity) return '{"x":"Infinity"}';
        if (v === -Infinity) return '{"x":"-Infinity"}';
        return v === 0 && 1 / v < 0 ? '-0.0' : String(v);
      case 'string':
        if (v.length > maxString) throw fail(`is too long (${count3(v.length)} characters; at most ${maxString})`);
        return quote(v);
      case 'boolean':
        return v ? 'true' : 'false';
      case 'undefined':
        return '{"x":"undefined"}';
      case 'bigint':
        return '{"x":"a BigInt"}';
      case 'symbol':
        return '{"x":"a symbol"}';
      case 'function':
        return '{"x":"a function"}';
      default:
        break;
    }
    if (v === null) return 'null';
    if (depth >= maxDepth) throw fail(`is nested too deeply (more than ${maxDepth} levels)`);
    let kind;
    try {
      if ((isView(v) && fnCall.call(toText, v) !== '[object DataView]') || isArray(v)) kind = 'list';
      else {
        const p = protoOf(v);
        kind = p === null || protoOf(p) === null ? 'object' : 'other';
      }
    } catch (e) {
      throw unreadable(e);
    }
    if (kind === 'other') return `{"x":${stringify(describeObject(v))}}`;
    if (kind === 'list') {
      let n;
      try { n = v.length; } catch (e) { throw unreadable(e); }
      if (typeof n !== 'number' || !(n >= 0) || n !== Math.floor(n)) throw fail('has an invalid length');
      if (n > maxValues - count) throw tooLarge(n);
      count += n;
      let out = '{"a":[';
      for (let i = 0; i < n; i++) {
        path.push(i);
        let x;
        try { x = v[i]; } catch (e) { throw unreadable(e); }
        out += (i ? ',' : '') + one(x, depth + 1);
        path.pop();
      }
      return `${out}]}`;
    }
    let ks;
    try { ks = keysOf(v); } catch (e) { throw unreadable(e); }
    if (ks.length > maxValues - count) throw tooLarge(ks.length);
    count += ks.length;
    let out = '{"o":[';
    let first = true;
    for (let i = 0; i < ks.length; i++) {
      const k = ks[i];
      path.push(k);
      if (k.length > maxString) throw fail(`is a key that is too long (${count3(k.length)} characters; at most ${maxString})`);
      let x;
      try { x = v[k]; } catch (e) { throw unreadable(e); }
      // a key whose value is undefined is absent (as in JSON)
      if (x !== undefined) {
        out += `${first ? '' : ','}${quote(k)},${one(x, depth + 1)}`;
        first = false;
      }
      path.pop();
    }
    return `${out}]}`;
  }
  try {
    return `J${one(value, 0)}`;
  } catch (e) {
    const r = e === FAIL ? reason : `could not be read (${rb_describe_thrown(e)})`;
    const p = path.map((k) => (typeof k === 'number' ? k : cut(wellFormed(String(k)), 1000)));
    return `E${stringify([p, r])}`;
  }
}
