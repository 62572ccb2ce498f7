// Copy the README's screenshots from the browser tests' artifacts (e2e/daily.test.mjs writes
// artifacts/screenshots/readme/*.jpg) into docs/screenshots/: every view at the laptop viewport
// and two at the phone viewport. Usage: bash scripts/test-browser.sh && node scripts/readme-screenshots.mjs
import { copyFileSync, mkdirSync, existsSync } from 'node:fs';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const from = join(root, 'artifacts', 'screenshots', 'readme');
const to = join(root, 'docs', 'screenshots');
const files = [...['modes', 'nonlinearity', 'primary', 'internal', 'loads', 'speedmap', 'cases'].map((v) => `laptop-${v}.jpg`), 'phone-primary.jpg', 'phone-internal.jpg'];
mkdirSync(to, { recursive: true });
let missing = 0;
for (const f of files) {
  if (!existsSync(join(from, f))) {
    console.error(`readme-screenshots: ${join(from, f)} is missing (run the browser tests first)`);
    missing += 1;
    continue;
  }
  copyFileSync(join(from, f), join(to, f));
}
console.log(`readme-screenshots: ${files.length - missing} screenshots copied to docs/screenshots/`);
process.exit(missing ? 1 : 0);
