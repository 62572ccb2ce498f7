// A fuzz child process: loads the Node package, runs the cases it is given and reports each
// to the parent (run.mjs), which watches the time of every call and restarts a child that
// hangs or dies. Messages out: { t: 'start', i }, { t: 'end', i, name, ms, ok, kind, fail,
// detail, mem }, { t: 'storm', … }, { t: 'done' }.
import { createRequire } from 'node:module';
import { join } from 'node:path';
import { buildCase, judgeError, nonFinite, canon, errorKind } from './cases.mjs';
import { throwingGetter, throwingProxy, revokedProxy, THROWN, TRAPS } from './gen.mjs';

const require = createRequire(import.meta.url);
const api = require(join(process.env.FUZZ_PKG, 'roller_battery.js'));
api.init();
const defaults = api.defaultParams();
const baseline = canon(api.modal(defaults).omega);
const send = (m) => process.send(m);

function healthy() {
  try {
    return canon(api.modal(api.defaultParams()).omega) === baseline;
  } catch {
    return false;
  }
}

function run(c) {
  const t0 = performance.now();
  let res;
  let err = null;
  let threw = false;
  try {
    res = api[c.entry.name](...c.args);
  } catch (e) {
    threw = true;
    err = e;
  }
  return { ms: performance.now() - t0, res, err, threw };
}

function oneCase(seed, i, huge) {
  send({ t: 'start', i });
  let c;
  try {
    c = buildCase(api, seed, i, { huge });
  } catch (e) {
    send({ t: 'end', i, name: '?', ms: 0, ok: false, fail: 'fuzzer', detail: String(e && e.stack) });
    return;
  }
  const out = run(c);
  const m = { t: 'end', i, name: c.entry.name, what: c.what, ms: out.ms, ok: !out.threw };
  if (out.threw) {
    const f = judgeError(c.entry, out.err, defaults);
    if (f) [m.fail, m.detail] = f;
    else {
      m.kind = errorKind(out.err.message);
      m.message = out.err.message.slice(0, 200);
    }
  } else {
    const bad = nonFinite(out.res);
    if (bad) [m.fail, m.detail] = ['non-finite in OK result', bad];
    else if (c.entry.check && out.res) {
      const why = c.entry.check(out.res);
      if (why) [m.fail, m.detail] = ['check', why];
    }
  }
  // determinism: the same case again (rebuilt from the seed) gives the same result or message
  if (!m.fail && c.deterministic && i % 4 === 0) {
    const again = run(buildCase(api, seed, i, { huge }));
    const a = out.threw ? `E:${out.err && out.err.message}` : canon(out.res);
    const b = again.threw ? `E:${again.err && again.err.message}` : canon(again.res);
    if (a !== b) [m.fail, m.detail] = ['not deterministic', `${a.slice(0, 100)} vs ${b.slice(0, 100)}`];
  }
  if (!m.fail && (i % 50 === 0 || /hostile|getter|proxy|toJSON|replaced/.test(c.what)) && !healthy()) [m.fail, m.detail] = ['module broken afterwards', 'modal(defaultParams()) changed or threw'];
  m.mem = api.memoryBytes();
  send(m);
  if (m.fail === 'module broken afterwards' || m.fail === 'trap') process.exit(3);
}

/** 10,000 calls in a row whose inputs throw while being read, through every export. */
function storm(n) {
  const mem0 = api.memoryBytes();
  const t0 = performance.now();
  const named = new Map();
  const make = [
    () => { const p = api.defaultParams(); throwingGetter(p, 'mTb', THROWN[k % THROWN.length]); return [api.modal, [p]]; },
    () => [api.modal, [throwingProxy(api.defaultParams(), TRAPS[k % TRAPS.length], THROWN[k % THROWN.length])]],
    () => { const o = { n: 3 }; throwingGetter(o, 'm', THROWN[k % THROWN.length]); return [api.internalResonance, [defaults, o]]; },
    () => { const o = { n: 1 }; throwingGetter(o, 'periods', THROWN[k % THROWN.length]); return [api.timeSweep, [defaults, o, () => true]]; },
    () => { const o = {}; throwingGetter(o, 'mode', THROWN[k % THROWN.length]); return [api.backbone, [defaults, o]]; },
    () => { const x = new Array(30).fill(0); throwingGetter(x, 3, THROWN[k % THROWN.length]); return [api.configuration, [defaults, { x }]]; },
    () => [api.primaryResonance, [revokedProxy(api.defaultParams()), {}]],
    () => { const o = { mode: 1 }; Object.defineProperty(o, 'toJSON', { enumerable: true, get() { throw new Error('toJSON'); } }); return [api.primaryConfigurations, [defaults, o]]; },
    () => { const p = api.defaultParams(); throwingGetter(p.damping, 'thetaC', THROWN[k % THROWN.length]); return [api.foldLoci, [p, {}]]; },
    () => { const o = {}; throwingGetter(o, 'modes', THROWN[k % THROWN.length]); return [api.nonlinearity, [defaults, o]]; },
  ];
  let k = 0;
  let failures = 0;
  for (; k < n; k++) {
    const [f, args] = make[k % make.length]();
    try {
      f(...args);
      failures++;
    } catch (e) {
      if (!(e instanceof Error) || e instanceof WebAssembly.RuntimeError || !/^(params|options)[.\[:].*could not be read \(threw /.test(e.message)) failures++;
      const key = e && e.message ? e.message.replace(/ \(threw .*$/, '') : String(e);
      named.set(key, (named.get(key) ?? 0) + 1);
    }
  }
  const ms = performance.now() - t0;
  send({ t: 'storm', calls: n, ms, mem0, mem1: api.memoryBytes(), healthy: healthy(), failures, named: [...named.entries()] });
}

process.on('message', (msg) => {
  if (msg.cmd === 'storm') storm(msg.n);
  else if (msg.cmd === 'run') for (const i of msg.cases) oneCase(msg.seed, i, msg.huge);
  send({ t: 'done' });
});
