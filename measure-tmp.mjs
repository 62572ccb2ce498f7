import { chromium } from 'playwright-core';
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: ['--headless','--no-sandbox','--disable-gpu'] });
const ctx = await browser.newContext({ viewport: { width: 1400, height: 900 } });
const page = await ctx.newPage();
const cdp = await ctx.newCDPSession(page);
await cdp.send('Network.enable');
const url = {}; const size = {};
cdp.on('Network.requestWillBeSent', (e) => { url[e.requestId] = e.request.url; });
cdp.on('Network.loadingFinished', (e) => { size[e.requestId] = e.encodedDataLength; });
await page.goto(process.argv[2]);
await page.waitForFunction(() => window.__rb && window.__rb.ready, null, { timeout: 60000 });
await page.waitForTimeout(1500);
let t=0; for (const k in size) { t+=size[k]; console.log(size[k], url[k]); }
console.log('total', t);
await browser.close();
