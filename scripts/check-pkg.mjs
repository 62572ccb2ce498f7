// Smoke test of a built wasm-pack package: loads it in Node and calls defaultParams() and
// modal(). Catches a broken post-processing step (e.g. an old wasm-opt that rewrites the
// externref table export, which makes the module fail at instantiation).
// Usage: node scripts/check-pkg.mjs <out-dir> <web|nodejs>
import { createRequire } from 'node:module';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

const [dir, target] = process.argv.slice(2);
if (!dir || !target) {
  console.error('usage: node scripts/check-pkg.mjs <out-dir> <web|nodejs>');
  process.exit(2);
}
const js = resolve(dir, 'roller_battery.js');
let lib;
if (target === 'nodejs') {
  lib = createRequire(import.meta.url)(js);
} else if (target === 'web') {
  lib = await import(pathToFileURL(js).href);
  lib.initSync({ module: readFileSync(resolve(dir, 'roller_battery_bg.wasm')) });
} else {
  console.error(`check-pkg: unsupported target ${target}`);
  process.exit(2);
}
lib.init();
const p = lib.defaultParams();
if (typeof p !== 'object' || p === null) throw new Error('defaultParams() did not return an object');
try {
  const r = lib.modal(p);
  console.log(`[check] ${dir} (${target}) loads; modal(defaultParams()) gives ${r.omega.length} modes`);
} catch (e) {
  // The package itself works if the error is a proper library Error (e.g. defaults rejected).
  if (!(e instanceof Error) || !/^params/.test(e.message)) throw e;
  console.log(`[check] ${dir} (${target}) loads; modal(defaultParams()) threw: ${e.message}`);
}
