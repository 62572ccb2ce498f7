// Browser test of the "paper claims" panel (www/claims.js, issue 14): shown under the
// Nonlinearity, Primary and 2:1 views, computed by the library for the current parameters,
// updated by an edit, the exact-FRC check on demand. Run by scripts/test-browser.sh.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { BASE, launch } from './helpers.mjs';

let browser;
before(async () => {
  browser = await launch();
});
after(async () => browser?.close());

const rows = (page) => page.$$eval('#claims-table tbody tr', (trs) => trs.map((tr) => ({ id: tr.dataset.claim, cells: [...tr.children].map((td) => td.textContent) })));

test('paper claims panel: live for the current parameters, hidden on the other views', async () => {
  const page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  await page.goto(`${BASE}index.html#view=nonlinearity`);
  await page.waitForFunction(() => window.__rb && window.__rb.ready, null, { timeout: 60000 });
  await page.waitForSelector('#claims-table tbody tr', { timeout: 30000 });
  assert.equal(await page.isVisible('#claims'), true);
  let r = await rows(page);
  assert.ok(r.length >= 10, `${r.length} rows`);
  const byId = (list, id) => list.find((x) => x.id === id);
  // the default (joint fit, in-phase loads): Fig. 11c fails (λ* = 3.47e−5), Fig. 6 holds
  assert.equal(byId(r, 'fig11c').cells[3], 'no');
  assert.equal(byId(r, 'fig6').cells[3], 'yes');
  assert.match(byId(r, 'fig11c').cells[2], /λ\* = 3\.47/);
  // an edit recomputes the table: the travelling load at L_per = 0.0776 m changes mode 1's force
  const before = byId(r, 'fig6').cells[2];
  // the editor's input of params.lPer (its group may be collapsed: set it as typing would)
  await page.evaluate(() => {
    const input = document.getElementById('in-lPer');
    input.value = '0.0776';
    input.dispatchEvent(new Event('input', { bubbles: true }));
  });
  await page.waitForFunction((b) => {
    const tr = document.querySelector('#claims-table tr[data-claim="fig6"]');
    return tr && tr.children[2].textContent !== b;
  }, before, { timeout: 30000 });
  r = await rows(page);
  assert.match(byId(r, 'fig6').cells[2], /\|f1\| = 7\.02/);
  // on demand: the exact-FRC agreement
  await page.click('#claims-exact');
  await page.waitForSelector('#claims-table tr[data-claim="fig6Exact"]', { timeout: 60000 });
  // hidden on the Modes view
  await page.click('#tab-modes');
  assert.equal(await page.isVisible('#claims'), false);
  assert.deepEqual(errors, []);
  await page.close();
});
