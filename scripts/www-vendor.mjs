// Copy the plotting library from node_modules (installed from the npm registry by `npm ci`)
// into www/vendor/ so that the page serves it itself (no CDN). The page draws scatter and bar
// traces only (with shapes, annotations, log axes and image export, all in Plotly's core), so
// it ships the partial bundle plotly.js-basic-dist-min (scatter, bar, pie): 1.2 MB instead of
// the full bundle's 4.8 MB. plotly-basic.min.js is a UMD bundle;
// it is wrapped as an ES module (`module.exports` in scope) so that the page imports it
// without a global. Usage: node scripts/www-vendor.mjs
import { readFileSync, writeFileSync, mkdirSync, copyFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const pkgDir = join(root, 'node_modules', 'plotly.js-basic-dist-min');
let src;
try {
  src = readFileSync(join(pkgDir, 'plotly-basic.min.js'), 'utf8');
} catch (e) {
  console.error('www-vendor: node_modules/plotly.js-basic-dist-min is missing; run `npm ci` first');
  process.exit(1);
}
const version = JSON.parse(readFileSync(join(pkgDir, 'package.json'), 'utf8')).version;
const out = join(root, 'www', 'vendor');
mkdirSync(out, { recursive: true });
writeFileSync(
  join(out, 'plotly.mjs'),
  `// plotly.js-basic-dist-min ${version} (MIT, see plotly.LICENSE), wrapped as an ES module by scripts/www-vendor.mjs\n` +
    'const module = { exports: {} };\n' +
    src +
    '\nconst Plotly = module.exports;\nexport default Plotly;\n',
);
copyFileSync(join(pkgDir, 'LICENSE'), join(out, 'plotly.LICENSE'));
console.log(`www-vendor: www/vendor/plotly.mjs (plotly.js ${version})`);
