// Shared set-up of the browser tests (not a test file: node --test runs *.test.mjs only):
// headless Debian Chromium through playwright-core, a fresh page that collects console errors,
// page errors, CSP violations and dialogs, and the waits for the page's recomputations.
import { chromium } from 'playwright-core';

export const BASE = process.env.BASE_URL ?? 'http://127.0.0.1:8080/';

/** Headless Chromium with the flags this machine's closed network needs. */
export function launch() {
  return chromium.launch({
    executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--no-first-run', '--disable-sync'],
  });
}

/** A fresh page on `hash`, collecting console errors, page errors, CSP violations and dialogs. */
export async function openPage(browser, hash = '', { viewport = { width: 1400, height: 1000 }, path = 'index.html' } = {}) {
  const context = await browser.newContext({ viewport, acceptDownloads: true });
  const page = await context.newPage();
  const errors = [];
  const dialogs = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(`console: ${m.text()}`);
  });
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  page.on('dialog', async (d) => {
    dialogs.push(d.message());
    await d.dismiss();
  });
  await page.addInitScript(() => {
    document.addEventListener('securitypolicyviolation', (e) => console.error(`CSP violation: ${e.violatedDirective} ${e.blockedURI}`));
  });
  await page.goto(`${BASE}${path}${hash ? `#${hash}` : ''}`);
  if (path === 'index.html') await ready(page);
  return { page, context, errors, dialogs };
}

/** The page is ready and every figure drawn. */
export async function ready(page) {
  await page.waitForFunction(() => window.__rb && window.__rb.ready, null, { timeout: 60000 });
  await settled(page);
}

/** Wait until no recomputation is pending and every figure is drawn. */
export async function settled(page) {
  await page.evaluate(async () => {
    const { pendingCount } = await import('./plot.js');
    const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
    await sleep(30);
    for (let i = 0; i < 3000 && pendingCount().all > 0; i++) await sleep(10);
  });
}
