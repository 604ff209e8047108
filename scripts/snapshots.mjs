// Snapshots of the shipped experiments at the moments of the paper's Figs. 4 (b-d) and 5 (b-d),
// taken from the HTML player in headless Chromium, for docs/experiments.md and the README:
//   node scripts/snapshots.mjs [DUET_BINARY] [OUT_DIR]   (defaults: build/bin/duet, docs/img)
// Each moment is found in the plan JSON from the arms' phases (approaching, holding, carrying).
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { launch, openPlayer } from './viewer/browser.mjs';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const duet = resolve(process.argv[2] || join(root, 'build/bin/duet'));
const out = resolve(process.argv[3] || join(root, 'docs/img'));
const work = mkdtempSync(join(tmpdir(), 'duet-snapshots-'));

const mid = (a, b) => (a + b) / 2;
const end = (a) => a.trajectory.points[a.trajectory.points.length - 1].t;
// The paper's captions, and the moment of the plan each one shows.
const MOMENTS = {
  experiment1: [
    ['fig4b', 'R1 going to grasp O7, R2 moving O4', (p) => {
      const { R1, R2 } = p.steps[0];
      return R2.grasp_t < R1.grasp_t ? mid(R2.grasp_t, R1.grasp_t) : R1.grasp_t - 0.3;
    }],
    ['fig4c', 'R1 grasping O3, R2 grasping O5', (p) => mid(p.steps[1].R1.grasp_t, p.steps[1].R2.grasp_t)],
    ['fig4d', 'R1 grasping O2, R2 going to grasp O1', (p) => p.steps[2].R1.grasp_t],
  ],
  experiment2: [
    ['fig5b', 'R1 going to grasp O6, R2 grasping O4', (p) => p.steps[0].R2.grasp_t],
    ['fig5c', 'R2 moving O1, R1 holding O2', (p) => mid(p.steps[1].R2.grasp_t, end(p.steps[1].R2))],
    ['fig5d', 'both arms in their final configuration', (p) => p.makespan],
  ],
};

const browser = await launch();
const errors = [];
try {
  for (const [name, moments] of Object.entries(MOMENTS)) {
    const json = join(work, name + '.json'), html = join(work, name + '.html');
    execFileSync(duet, ['plan', join(root, 'data/scenes', name + '.yaml'), '--json', json,
      '--html', html, '-q'], { stdio: 'inherit' });
    const plan = JSON.parse(readFileSync(json, 'utf8'));
    for (const [tag, caption, when] of moments) {
      const t = Math.round(when(plan) * 100) / 100;
      const page = await openPlayer(browser.context, pathToFileURL(html).href + '#t=' + t, errors);
      const file = join(out, `${name}_${tag}.png`);
      await page.locator('#duet-view').screenshot({ path: file });
      console.log(`${file}: t = ${t.toFixed(2)} s (${caption})`);
      await page.close();
    }
  }
} finally {
  await browser.close();
  rmSync(work, { recursive: true, force: true });
}
if (errors.length) {
  console.error(errors.join('\n'));
  process.exit(1);
}
