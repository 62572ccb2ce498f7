// The import graph between source files: fails on a circle of imports between files and on
// an import from the numerical core into the API layer (or from either into the wasm binding).
//
//   node scripts/check-imports.mjs               the Rust crate (src/**/*.rs): fails on a problem
//   node scripts/check-imports.mjs --www         also the page (www/**/*.js): its circles are
//                                                printed as warnings
//   node scripts/check-imports.mjs --www-strict  the page's circles fail too
//   node scripts/check-imports.mjs --graph       also print every edge
//
// Rust: every `use` declaration and every inline `crate::…`/`super::…`/`self::…` path outside
// comments and strings is resolved to the file that defines the item, through `pub use`
// re-exports (a `mod.rs` that only declares and re-exports is no hub); `mod x;` declarations are
// not imports. Inline `mod tests { … }` blocks belong to their file. Layers: `src/lib.rs` (the
// root), the core (every other file outside `src/api/` and `src/wasm.rs`), `src/api/**`,
// `src/wasm.rs`: the core never imports the API or the binding, the API never the binding.
// www: static `import … from './x.js'` and `export … from './x.js'` (workers and dynamic
// `import()` are not circles of module evaluation and are left out).
import { readFileSync, readdirSync, statSync, existsSync } from 'node:fs';
import { join, relative, dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const args = new Set(process.argv.slice(2));
const wwwStrict = args.has('--www-strict');
const www = wwwStrict || args.has('--www');
const graph = args.has('--graph');

function walk(dir, keep, skip = new Set()) {
  const out = [];
  for (const name of readdirSync(dir).sort()) {
    const p = join(dir, name);
    if (skip.has(relative(root, p))) continue;
    if (statSync(p).isDirectory()) out.push(...walk(p, keep, skip));
    else if (keep(name)) out.push(p);
  }
  return out;
}

// ------------------------------------------------------------------------------------------
// Rust

/// The text with comments, strings and char literals blanked (same length, same lines).
function stripRust(s) {
  let out = '';
  let i = 0;
  const blank = (t) => t.replace(/[^\n]/g, ' ');
  while (i < s.length) {
    const c = s[i];
    const n = s[i + 1];
    if (c === '/' && n === '/') {
      const j = s.indexOf('\n', i);
      const e = j < 0 ? s.length : j;
      out += blank(s.slice(i, e));
      i = e;
    } else if (c === '/' && n === '*') {
      let depth = 1;
      let j = i + 2;
      while (j < s.length && depth > 0) {
        if (s[j] === '/' && s[j + 1] === '*') (depth++, (j += 2));
        else if (s[j] === '*' && s[j + 1] === '/') (depth--, (j += 2));
        else j++;
      }
      out += blank(s.slice(i, j));
      i = j;
    } else if (c === 'r' && (n === '"' || n === '#') && !/\w/.test(s[i - 1] ?? '')) {
      const m = /^r(#*)"/.exec(s.slice(i));
      if (!m) {
        out += c;
        i++;
        continue;
      }
      const end = s.indexOf('"' + m[1], i + m[0].length);
      const e = end < 0 ? s.length : end + 1 + m[1].length;
      out += blank(s.slice(i, e));
      i = e;
    } else if (c === '"') {
      let j = i + 1;
      while (j < s.length && s[j] !== '"') j += s[j] === '\\' ? 2 : 1;
      out += blank(s.slice(i, j + 1));
      i = j + 1;
    } else if (c === "'") {
      // a char literal ('x', '\n', '\u{..}') or a lifetime ('a)
      const m = /^'(\\(u\{[0-9a-fA-F]+\}|x[0-9a-fA-F]{2}|.)|[^\\'])'/u.exec(s.slice(i));
      if (m) {
        out += blank(m[0]);
        i += m[0].length;
      } else {
        out += c;
        i++;
      }
    } else {
      out += c;
      i++;
    }
  }
  return out;
}

/// The paths of a use tree (`a::{b, c::{self, d as e}, f::*}`): [{ segs, alias, glob }].
function useTree(text, prefix = []) {
  text = text.trim();
  const out = [];
  const brace = text.indexOf('{');
  if (brace < 0) {
    const m = /^(.*?)(?:\s+as\s+(\w+))?$/s.exec(text);
    const segs = [...prefix, ...m[1].split('::').map((x) => x.trim()).filter(Boolean)];
    if (segs[segs.length - 1] === '*') return [{ segs: segs.slice(0, -1), alias: null, glob: true }];
    if (segs[segs.length - 1] === 'self') segs.pop();
    return [{ segs, alias: m[2] ?? segs[segs.length - 1], glob: false }];
  }
  const head = text.slice(0, brace).replace(/::\s*$/, '');
  const inner = text.slice(brace + 1, text.lastIndexOf('}'));
  const pre = [...prefix, ...head.split('::').map((x) => x.trim()).filter(Boolean)];
  let depth = 0;
  let start = 0;
  for (let i = 0; i <= inner.length; i++) {
    const ch = inner[i];
    if (ch === '{') depth++;
    else if (ch === '}') depth--;
    if ((ch === ',' && depth === 0) || i === inner.length) {
      const part = inner.slice(start, i).trim();
      if (part) out.push(...useTree(part, pre));
      start = i + 1;
    }
  }
  return out;
}

function lineOf(s, pos) {
  let n = 1;
  for (let i = 0; i < pos; i++) if (s.charCodeAt(i) === 10) n++;
  return n;
}

function parseRust(file) {
  const src = readFileSync(file, 'utf8');
  const text = stripRust(src);
  const rel = relative(join(root, 'src'), file).replace(/\\/g, '/');
  let mod = rel.replace(/\.rs$/, '').split('/');
  if (rel === 'lib.rs') mod = [];
  else if (mod[mod.length - 1] === 'mod') mod.pop();
  // inline modules: [start, end, name] at brace depth
  const inline = [];
  const re = /\bmod\s+(\w+)\s*\{/g;
  let m;
  while ((m = re.exec(text))) {
    let depth = 0;
    let j = m.index + m[0].length - 1;
    for (; j < text.length; j++) {
      if (text[j] === '{') depth++;
      else if (text[j] === '}' && --depth === 0) break;
    }
    inline.push({ start: m.index + m[0].length, end: j, name: m[1] });
  }
  const modAt = (pos) => [...mod, ...inline.filter((b) => b.start <= pos && pos < b.end).map((b) => b.name)];
  const uses = [];
  const useRe = /(^|[;{}\s])(pub(?:\s*\([^)]*\))?\s+)?use\s+([^;]+);/g;
  const spans = [];
  while ((m = useRe.exec(text))) {
    const at = m.index + m[1].length;
    spans.push([at, m.index + m[0].length]);
    for (const u of useTree(m[3])) uses.push({ ...u, pub: Boolean(m[2]), mod: modAt(at), line: lineOf(text, at) });
  }
  const refs = [];
  const pathRe = /(?<![\w:])(crate|super|self)((?:\s*::\s*\w+)+)/g;
  while ((m = pathRe.exec(text))) {
    if (spans.some(([a, b]) => a <= m.index && m.index < b)) continue;
    const segs = [m[1], ...m[2].split('::').map((x) => x.trim()).filter(Boolean)];
    refs.push({ segs, mod: modAt(m.index), line: lineOf(text, m.index) });
  }
  const inlineNames = new Set(inline.map((b) => [...mod, b.name].join('::')));
  return { file, rel: 'src/' + rel, mod, text, uses, refs, inlineNames };
}

function checkRust() {
  const files = walk(join(root, 'src'), (n) => n.endsWith('.rs')).map(parseRust);
  const byMod = new Map(files.map((f) => [f.mod.join('::'), f]));
  const inlineMods = new Map();
  for (const f of files) for (const n of f.inlineNames) inlineMods.set(n, f);
  const isMod = (segs) => byMod.has(segs.join('::')) || inlineMods.has(segs.join('::'));
  const fileOfMod = (segs) => byMod.get(segs.join('::')) ?? inlineMods.get(segs.join('::'));
  const defines = (f, name) => new RegExp(`\\b(fn|struct|enum|union|const|static|type|trait|mod)\\s+${name}\\b|macro_rules!\\s*${name}\\b`).test(f.text);

  /// The file defining `segs` (absolute module path + item), or null for an external path.
  function target(segs, seen = new Set()) {
    let i = 0;
    while (i < segs.length && isMod(segs.slice(0, i + 1))) i++;
    const modSegs = segs.slice(0, i);
    const f = fileOfMod(modSegs);
    if (!f) return null;
    if (i === segs.length) return f; // a module
    const name = segs[i];
    const key = segs.slice(0, i + 1).join('::');
    if (seen.has(key)) return f;
    seen.add(key);
    // a re-export or a private import of that module (visible to its children)
    const u = f.uses.find((u) => !u.glob && u.alias === name && u.mod.join('::') === modSegs.join('::'));
    if (u) {
      const abs = absolute(u.segs, u.mod);
      if (abs) return target([...abs, ...segs.slice(i + 1)], seen) ?? f;
      return f; // an external item (serde, nalgebra, std) brought in here
    }
    if (!defines(f, name)) {
      for (const g of f.uses.filter((u) => u.glob && u.mod.join('::') === modSegs.join('::'))) {
        const abs = absolute(g.segs, g.mod);
        const gf = abs && fileOfMod(abs);
        if (gf && defines(gf, name)) return target([...abs, ...segs.slice(i)], seen) ?? gf;
      }
    }
    return f;
  }

  /// An absolute module path from a path written in module `mod` (null if external).
  function absolute(segs, mod) {
    if (!segs.length) return null;
    let base;
    let k = 0;
    if (segs[0] === 'crate') (base = []), (k = 1);
    else if (segs[0] === 'self') (base = [...mod]), (k = 1);
    else if (segs[0] === 'super') {
      base = [...mod];
      while (segs[k] === 'super') (base.pop(), k++);
    } else if (isMod([...mod, segs[0]])) base = [...mod];
    else return null; // an external crate, std, or a local name (a use of it is counted there)
    return [...base, ...segs.slice(k)];
  }

  const edges = new Map(); // from rel -> Map(to rel -> [line])
  for (const f of files) {
    const add = (segs, mod, line) => {
      const abs = absolute(segs, mod);
      if (!abs) return;
      const t = abs.length && (segs.length > 1 || segs[0] !== 'self') ? target(abs) : null;
      if (!t || t === f) return;
      if (!edges.has(f.rel)) edges.set(f.rel, new Map());
      const m = edges.get(f.rel);
      if (!m.has(t.rel)) m.set(t.rel, []);
      m.get(t.rel).push(line);
    };
    for (const u of f.uses) add(u.glob ? u.segs : u.segs, u.mod, u.line);
    for (const r of f.refs) add(r.segs, r.mod, r.line);
  }

  const layer = (rel) => (rel === 'src/lib.rs' ? 'root' : rel === 'src/wasm.rs' ? 'wasm' : rel.startsWith('src/api/') ? 'api' : 'core');
  const forbidden = { core: ['api', 'wasm'], api: ['wasm'] };
  const problems = [];
  for (const [from, tos] of edges) {
    for (const [to, lines] of tos) {
      if (graph) console.log(`  ${from} -> ${to} (line ${lines.join(', ')})`);
      if ((forbidden[layer(from)] ?? []).includes(layer(to))) problems.push(`layer: ${from}:${lines[0]} (${layer(from)}) imports ${to} (${layer(to)})`);
    }
  }
  const cycles = circles([...new Set([...files.map((f) => f.rel)])], edges);
  for (const c of cycles) problems.push(`circle: ${c}`);
  const n = [...edges.values()].reduce((a, m) => a + m.size, 0);
  console.log(`check-imports: ${files.length} Rust files, ${n} file-to-file imports`);
  return problems;
}

// ------------------------------------------------------------------------------------------
// www

function checkWww() {
  const dir = join(root, 'www');
  const skip = new Set(['www/pkg', 'www/vendor', 'www/node_modules']);
  const files = walk(dir, (n) => n.endsWith('.js') || n.endsWith('.mjs'), skip);
  const rels = files.map((f) => relative(root, f));
  const edges = new Map();
  for (const f of files) {
    const text = readFileSync(f, 'utf8').replace(/\/\*[\s\S]*?\*\//g, (t) => t.replace(/[^\n]/g, ' ')).replace(/(^|[^:'"`\\])\/\/.*$/gm, '$1');
    const re = /(^|[;\s])(?:import|export)\s+(?:[\w*\s{},$]*?\s+from\s+)?['"](\.{1,2}\/[^'"]+)['"]/g;
    let m;
    while ((m = re.exec(text))) {
      const to = relative(root, resolve(dirname(f), m[2]));
      if (!existsSync(join(root, to))) continue;
      const from = relative(root, f);
      if (!edges.has(from)) edges.set(from, new Map());
      const e = edges.get(from);
      if (!e.has(to)) e.set(to, []);
      e.get(to).push(lineOf(text, m.index + m[1].length));
      if (graph) console.log(`  ${from} -> ${to}`);
    }
  }
  console.log(`check-imports: ${files.length} www files, ${[...edges.values()].reduce((a, m) => a + m.size, 0)} file-to-file imports`);
  return circles(rels, edges).map((c) => `www circle: ${c}`);
}

// ------------------------------------------------------------------------------------------

/// Each strongly connected component of more than one file, as one circle through it.
function circles(nodes, edges) {
  const index = new Map();
  const low = new Map();
  const stack = [];
  const on = new Set();
  const out = [];
  let k = 0;
  const succ = (v) => [...(edges.get(v)?.keys() ?? [])];
  function strong(v) {
    index.set(v, k);
    low.set(v, k++);
    stack.push(v);
    on.add(v);
    for (const w of succ(v)) {
      if (!index.has(w)) {
        strong(w);
        low.set(v, Math.min(low.get(v), low.get(w)));
      } else if (on.has(w)) low.set(v, Math.min(low.get(v), index.get(w)));
    }
    if (low.get(v) === index.get(v)) {
      const comp = [];
      let w;
      do {
        w = stack.pop();
        on.delete(w);
        comp.push(w);
      } while (w !== v);
      if (comp.length > 1) out.push(describe(comp.sort()));
    }
  }
  // a shortest way back to the start inside the component, with the import lines
  function describe(comp) {
    const inComp = new Set(comp);
    const start = comp[0];
    const prev = new Map([[start, null]]);
    const queue = [start];
    let end = null;
    while (queue.length && !end) {
      const v = queue.shift();
      for (const w of succ(v)) {
        if (!inComp.has(w)) continue;
        if (w === start) {
          end = v;
          break;
        }
        if (!prev.has(w)) (prev.set(w, v), queue.push(w));
      }
    }
    const path = [start];
    for (let v = end; v !== start; v = prev.get(v)) path.splice(1, 0, v);
    path.push(start);
    const hops = path.slice(1).map((w, i) => `${path[i]}:${edges.get(path[i]).get(w)[0]} -> ${w}`);
    return `${hops.join(', ')}${comp.length > path.length - 1 ? ` (${comp.length} files in the circle: ${comp.join(', ')})` : ''}`;
  }
  for (const v of nodes) if (!index.has(v)) strong(v);
  return out;
}

const problems = checkRust();
for (const p of problems) console.log(`  ${p}`);
let failed = problems.length > 0;
if (www) {
  const w = checkWww();
  for (const p of w) console.log(`  ${wwwStrict ? '' : 'warning: '}${p}`);
  if (wwwStrict && w.length) failed = true;
  if (!wwwStrict && w.length) console.log(`check-imports: ${w.length} www circle(s), a warning only (--www-strict fails on them)`);
}
console.log(failed ? 'check-imports: FAILED' : 'check-imports: no circles between files, no import from the core into the API');
process.exit(failed ? 1 : 0);
