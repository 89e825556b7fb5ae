// Opens the twin's page in a real browser (Debian's chromium, driven by playwright-core) and
// records what the page applied to its model while a live session runs.
//
//   node test/follow.mjs URL SECONDS OUT.json SHOT.png
//
// OUT.json: {samples: [{at_unix_ms, applied}], history: [every pose the page applied], ...};
// the comparison with the twin's own stream is the Rust test's (tests/tests/live_viewers.rs).
import { chromium } from 'playwright-core';
import { writeFileSync } from 'node:fs';

const [url, seconds, out, shot] = process.argv.slice(2);
if (!url || !seconds || !out || !shot) {
  console.error('usage: node test/follow.mjs URL SECONDS OUT.json SHOT.png');
  process.exit(2);
}
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  args: [
    '--no-sandbox', '--disable-quic', '--no-first-run', '--disable-background-networking',
    '--disable-component-update', '--disable-sync',
    // WebGL without a GPU: SwiftShader through ANGLE
    '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist',
  ],
});
const problems = [];
try {
  const page = await browser.newPage({ viewport: { width: 1100, height: 700 } });
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console: ${m.text()}`); });
  await page.goto(url);
  await page.waitForFunction(() => window.twinsync && window.twinsync.robotLoaded && window.twinsync.applied,
    null, { timeout: 20000 });
  const samples = [];
  const end = Date.now() + Number(seconds) * 1000;
  while (Date.now() < end) {
    samples.push(await page.evaluate(() => ({ at_unix_ms: Date.now(), applied: window.twinsync.applied })));
    await page.waitForTimeout(25);
  }
  await page.screenshot({ path: shot });
  const state = await page.evaluate(() => ({
    history: window.twinsync.history,
    frames: window.twinsync.frames,
    messages: window.twinsync.messages,
    errors: window.twinsync.errors.length,
    loads: window.twinsync.loads.length,
    sessions: window.twinsync.sessions,
    webgl: !!document.createElement('canvas').getContext('webgl2'),
  }));
  writeFileSync(out, JSON.stringify({ samples, problems, ...state }));
} finally {
  await browser.close();
}
