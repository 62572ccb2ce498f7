#!/usr/bin/env node
// Fuzz suite of the wasm package (issue 12): random perturbations of every parameter and
// option of every export (tests/fuzz/exports.mjs), special values, wrong types and shapes,
// throwing getters and Proxies, unknown keys, huge sizes, hostile callbacks. Each call runs in
// a child process under a watchdog (a call over --timeout ms is a hang: the child is killed
// and replaced) with a heap cap; every outcome is judged:
//   - no trap, no hang, nothing but an Error thrown;
//   - an OK result has no NaN / ±Infinity (typed arrays included) and passes its checks;
//   - an error names a field of the input (params.…, options.…, onProgress) in plain words,
//     numbers with a few digits, at most 400 characters;
//   - the same case again gives the same result bit for bit (every 4th deterministic case);
//   - the module still works afterwards (modal(defaultParams()) unchanged), wasm memory bounded.
// Before the cases, a storm of 10,000 calls whose inputs throw while being read, with the wasm
// memory before and after.
//
//   node tests/fuzz/run.mjs                  # CI budget: 5,000 cases (about a minute on 2 cores)
//   node tests/fuzz/run.mjs --mode long      # 120,000 cases (benchmark-like run)
//   node tests/fuzz/run.mjs --calls 500 --seed 7 --jobs 2 --timeout 30000 --pkg pkg-node
//   node tests/fuzz/run.mjs --case 1234      # replay one case, printed
// Exit code 1 if any case failed. The summary is also written to artifacts/fuzz-<mode>.json.
import { fork } from 'node:child_process';
import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { createRequire } from 'node:module';

const HERE = dirname(fileURLToPath(import.meta.url));
const ROOT = resolve(HERE, '..', '..');
const args = process.argv.slice(2);
const opt = (name, def) => {
  const i = args.indexOf(`--${name}`);
  return i >= 0 ? args[i + 1] : def;
};
const mode = opt('mode', 'ci');
const calls = Number(opt('calls', mode === 'long' ? 120000 : 5000));
const seed = Number(opt('seed', 20251215));
const jobs = Number(opt('jobs', 2));
const timeout = Number(opt('timeout', 30000));
const stormN = Number(opt('storm', 10000));
const pkg = resolve(ROOT, opt('pkg', 'pkg-node'));
const memCapBytes = Number(opt('mem-cap', 512 * 1024 * 1024));
const env = { ...process.env, FUZZ_PKG: pkg };

if (args.includes('--case')) {
  // replay one case in this process, verbosely
  const i = Number(opt('case'));
  process.env.FUZZ_PKG = pkg;
  const { buildCase, judgeError, nonFinite, errorKind } = await import('./cases.mjs');
  const api = createRequire(import.meta.url)(join(pkg, 'roller_battery.js'));
  const c = buildCase(api, seed, i);
  console.log(`case ${i} (seed ${seed}): ${c.entry.name}(${c.entry.args.join(', ')}) — ${c.what}`);
  const t0 = performance.now();
  try {
    const r = api[c.entry.name](...c.args);
    console.log(`OK in ${(performance.now() - t0).toFixed(1)} ms; non-finite at: ${nonFinite(r) ?? 'none'}`);
  } catch (e) {
    console.log(`threw in ${(performance.now() - t0).toFixed(1)} ms: ${e && e.message}`);
    console.log(`kind: ${errorKind(String(e && e.message))}; failure: ${JSON.stringify(judgeError(c.entry, e, api.defaultParams()))}`);
  }
  process.exit(0);
}

const t0 = performance.now();
const stats = { mode, seed, calls: 0, ok: 0, errors: 0, failures: 0, perExport: {}, errorKinds: {}, errorExamples: {}, failureKinds: {}, slowest: [], peakWasmBytes: 0, storm: null };
const examples = {};
function record(m) {
  if (!m.fail && m.mem > memCapBytes) [m.fail, m.detail] = ['wasm memory over the cap', `${m.mem} bytes`];
  stats.calls++;
  const e = (stats.perExport[m.name] ??= { calls: 0, ok: 0, errors: 0, failures: 0, maxMs: 0 });
  e.calls++;
  e.maxMs = Math.max(e.maxMs, m.ms ?? 0);
  if (m.fail) {
    stats.failures++;
    e.failures++;
    stats.failureKinds[m.fail] = (stats.failureKinds[m.fail] ?? 0) + 1;
    (examples[m.fail] ??= []).length < 5 && examples[m.fail].push({ case: m.i, export: m.name, what: m.what, detail: String(m.detail).slice(0, 300) });
  } else if (m.ok) {
    stats.ok++;
    e.ok++;
  } else {
    stats.errors++;
    e.errors++;
    stats.errorKinds[m.kind] = (stats.errorKinds[m.kind] ?? 0) + 1;
    (stats.errorExamples[m.kind] ??= []).length < 3 && stats.errorExamples[m.kind].push(m.message);
  }
  if (m.mem) stats.peakWasmBytes = Math.max(stats.peakWasmBytes, m.mem);
  if (stats.calls % 10000 === 0) console.log(`  … ${stats.calls} calls, ${stats.failures} failures, ${((performance.now() - t0) / 1000).toFixed(0)} s`);
  stats.slowest.push({ case: m.i, export: m.name, ms: m.ms, what: m.what });
  stats.slowest.sort((a, b) => b.ms - a.ms);
  stats.slowest.length = Math.min(stats.slowest.length, 5);
}

// a queue of batches; each child takes the next batch when idle
const BATCH = 40;
const queue = [];
for (let i = 0; i < calls; i += BATCH) queue.push(Array.from({ length: Math.min(BATCH, calls - i) }, (_, k) => i + k));

function spawn() {
  const child = fork(join(HERE, 'child.mjs'), [], { env, execArgv: ['--max-old-space-size=1024'], stdio: ['ignore', 'ignore', 'inherit', 'ipc'] });
  const s = { child, batch: null, left: [], current: null, started: 0, dead: false };
  child.on('message', (m) => {
    if (m.t === 'start') {
      s.current = m.i;
      s.started = performance.now();
    } else if (m.t === 'end') {
      s.current = null;
      s.left = s.left.filter((i) => i !== m.i);
      record(m);
    } else if (m.t === 'storm') stats.storm = m;
    else if (m.t === 'done') next(s);
  });
  child.on('exit', (code, signal) => {
    if (s.dead) return;
    s.dead = true;
    if (s.current !== null) record({ i: s.current, name: '?', ms: performance.now() - s.started, fail: signal ? `killed (${signal})` : `child exited (${code})`, detail: 'the process ended during this call' });
    const rest = s.left.filter((i) => i !== s.current);
    if (rest.length) queue.unshift(rest);
    children.delete(s);
    if (queue.length) next(spawn());
    else if (!children.size) finish();
  });
  children.add(s);
  return s;
}

function next(s) {
  if (s.dead) return;
  const batch = queue.shift();
  if (!batch) {
    s.dead = true;
    s.child.kill();
    children.delete(s);
    if (!children.size) finish();
    return;
  }
  s.left = [...batch];
  s.child.send({ cmd: 'run', seed, cases: batch, huge: true });
}

const children = new Set();
const watchdog = setInterval(() => {
  for (const s of children) {
    if (s.current !== null && performance.now() - s.started > timeout) {
      const i = s.current;
      s.current = null;
      s.dead = true;
      record({ i, name: '?', ms: performance.now() - s.started, fail: 'hang (watchdog)', detail: `over ${timeout} ms` });
      s.left = s.left.filter((k) => k !== i);
      if (s.left.length) queue.unshift(s.left);
      children.delete(s);
      s.child.kill('SIGKILL');
      if (queue.length) next(spawn());
      else if (!children.size) finish();
    }
  }
}, 200);

let finished = false;
function finish() {
  if (finished) return;
  finished = true;
  clearInterval(watchdog);
  stats.seconds = (performance.now() - t0) / 1000;
  stats.failureExamples = examples;
  const mb = (b) => `${(b / 1048576).toFixed(1)} MiB`;
  console.log(`fuzz (${mode}, seed ${seed}): ${stats.calls} calls in ${stats.seconds.toFixed(1)} s on ${jobs} processes: ${stats.ok} OK, ${stats.errors} errors, ${stats.failures} failures`);
  if (stats.storm) {
    const st = stats.storm;
    console.log(`  storm: ${st.calls} calls with inputs that throw while read, in ${(st.ms / 1000).toFixed(2)} s: wasm memory ${mb(st.mem0)} -> ${mb(st.mem1)}, module ${st.healthy ? 'healthy' : 'BROKEN'}, ${st.failures} not reported as "could not be read"`);
  }
  console.log('  per export (calls / OK / errors / failures / slowest ms):');
  for (const [k, e] of Object.entries(stats.perExport).sort()) console.log(`    ${k.padEnd(26)} ${String(e.calls).padStart(7)} ${String(e.ok).padStart(7)} ${String(e.errors).padStart(7)} ${String(e.failures).padStart(5)} ${e.maxMs.toFixed(1).padStart(9)}`);
  console.log('  errors by kind:');
  for (const [k, n] of Object.entries(stats.errorKinds).sort((a, b) => b[1] - a[1])) console.log(`    ${String(n).padStart(7)}  ${k.padEnd(22)} e.g. ${stats.errorExamples[k][0]}`);
  console.log(`  slowest calls: ${stats.slowest.map((s) => `${s.export} ${s.ms.toFixed(0)} ms (case ${s.case}: ${s.what})`).join('; ')}`);
  console.log(`  peak wasm memory of a child: ${mb(stats.peakWasmBytes)}`);
  if (stats.failures) {
    console.log('  FAILURES by kind:');
    for (const [k, n] of Object.entries(stats.failureKinds)) {
      console.log(`    ${n}  ${k}`);
      for (const x of examples[k] ?? []) console.log(`       case ${x.case} ${x.export} [${x.what}]: ${x.detail}`);
    }
    console.log(`  replay a case: node tests/fuzz/run.mjs --seed ${seed} --case <i>`);
  }
  try {
    mkdirSync(join(ROOT, 'artifacts'), { recursive: true });
    writeFileSync(join(ROOT, 'artifacts', `fuzz-${mode}.json`), JSON.stringify(stats, null, 2));
  } catch { /* the summary above is what counts */ }
  const stormBad = stats.storm && (!stats.storm.healthy || stats.storm.failures || stats.storm.mem1 - stats.storm.mem0 > 4 * 1048576);
  process.exit(stats.failures || stormBad ? 1 : 0);
}

// the storm first (one child), then the cases on `jobs` children
const first = spawn();
first.child.send({ cmd: 'storm', n: stormN });
first.left = [];
const origNext = next;
let stormDone = false;
first.child.once('message', function wait(m) {
  if (m.t !== 'storm' && !stormDone) return first.child.once('message', wait);
  stormDone = true;
  for (let k = 1; k < jobs; k++) origNext(spawn());
});
