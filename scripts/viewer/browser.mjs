// Headless Debian Chromium for Duet's player (tests/view/player_test.mjs, scripts/snapshots.mjs):
// no network, no first-run or background services, WebGL on SwiftShader (no GPU here).
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { createRequire } from 'node:module';

const require = createRequire(import.meta.url);
const { chromium } = require('playwright-core');

export async function launch() {
  const profile = mkdtempSync(join(tmpdir(), 'duet-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: process.env.DUET_CHROMIUM || '/usr/bin/chromium',
    headless: true,
    viewport: { width: 1280, height: 720 },
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync',
      '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
  });
  return {
    context,
    async close() {
      await context.close();
      rmSync(profile, { recursive: true, force: true });
    },
  };
}

// Opens `url` in a new page, collecting console errors and uncaught exceptions into `errors`,
// and waits until the player has drawn its first frame.
export async function openPlayer(context, url, errors) {
  const page = await context.newPage();
  page.on('console', (m) => { if (m.type() === 'error') errors.push('console: ' + m.text()); });
  page.on('pageerror', (e) => errors.push('exception: ' + e.message));
  await page.goto(url);
  await page.waitForFunction(() => window.duetPlayer && window.duetPlayer.ready, null, { timeout: 30000 });
  return page;
}
