// Browser test of `duet plan --html` on experiment1 (ctest view.player):
//   node player_test.mjs DUET SOURCE_DIR WORK_DIR
// Opens the player in headless Chromium at #t=0, at the middle of step 2 and at the end; fails
// on any console error or uncaught exception; checks window.duetPlayer against the plan JSON
// (time, visible objects, joint values) and that the pictures differ where the arms moved; then
// a relocated plan's objects: carried from the grasp, at their place_pose from release_t on.
import { execFileSync } from 'node:child_process';
import { mkdirSync, readFileSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';

const [duet, source, work] = process.argv.slice(2);
mkdirSync(work, { recursive: true });
const { launch, openPlayer } = await import(pathToFileURL(join(source, 'scripts/viewer/browser.mjs')));

let failures = 0;
function check(ok, what) {
  console.log((ok ? 'ok   ' : 'FAIL ') + what);
  if (!ok) failures += 1;
}

const jsonPath = join(work, 'experiment1_plan.json'), htmlPath = join(work, 'experiment1.html');
execFileSync(duet, ['plan', join(source, 'data/scenes/experiment1.yaml'), '--json', jsonPath,
  '--html', htmlPath, '-q'], { stdio: 'inherit' });
const plan = JSON.parse(readFileSync(jsonPath, 'utf8'));
const html = readFileSync(htmlPath, 'utf8');
const sizeMb = statSync(htmlPath).size / 1e6;
check(sizeMb < 3, `HTML size ${sizeMb.toFixed(2)} MB < 3 MB`);

// The joint values of an arm at time t from the JSON (linear between points; home before its
// first action, the end of its last one after it).
function jointsAt(arm, t, home) {
  let q = home;
  for (const step of plan.steps) {
    const a = step[arm];
    if (!a || !a.trajectory) continue;
    const pts = a.trajectory.points;
    if (t < pts[0].t) continue;
    if (t >= pts[pts.length - 1].t) { q = pts[pts.length - 1].q; continue; }
    let i = 1;
    while (pts[i].t <= t) i += 1;
    const u = (t - pts[i - 1].t) / (pts[i].t - pts[i - 1].t);
    return pts[i].q.map((v, k) => pts[i - 1].q[k] + u * (v - pts[i - 1].q[k]));
  }
  return q;
}

// Every action starts from home (docs/formats.md).
const home = (arm) => plan.steps.find((s) => s[arm])[arm].trajectory.points[0].q;

const step1 = plan.steps[0], step2 = plan.steps[1];
const removedInStep1 = ['R1', 'R2'].map((r) => step1[r]).filter((a) => a && a.action === 'remove')
  .map((a) => a.object);
check(removedInStep1.length > 0, `step 1 removes ${removedInStep1.join(', ')}`);
const times = { start: 0, mid2: step2.start_t + step2.duration / 2, end: plan.makespan };

const browser = await launch();
const errors = [];
const shots = {};
try {
  for (const [name, t] of Object.entries(times)) {
    const started = Date.now();
    const page = await openPlayer(browser.context, pathToFileURL(htmlPath).href + '#t=' + t, errors);
    const state = await page.evaluate(() => ({
      time: duetPlayer.time, visible: duetPlayer.visibleObjects, joints: duetPlayer.joints,
      webgl: duetPlayer.webgl, firstFrameMs: duetPlayer.firstFrameMs, tcp: duetPlayer.tcpScreen(),
    }));
    check(state.webgl, `${name}: WebGL available`);
    check(Math.abs(state.time - t) < 1e-9, `${name}: player time ${state.time} = ${t}`);
    for (const arm of ['R1', 'R2']) {
      const want = jointsAt(arm, t, home(arm));
      const diff = Math.max(...want.map((v, k) => Math.abs(v - state.joints[arm][k])));
      check(diff < 1e-6, `${name}: ${arm} joints equal the JSON's (max diff ${diff.toExponential(1)})`);
    }
    for (const o of removedInStep1) {
      const shown = state.visible.includes(o);
      check(name === 'start' ? shown : !shown, `${name}: ${o} ${name === 'start' ? 'drawn' : 'gone'}`);
    }
    console.log(`     ${name}: first frame at ${state.firstFrameMs.toFixed(0)} ms after navigation ` +
      `(${Date.now() - started} ms wall, page load included)`);
    if (name === 'start') check(state.firstFrameMs < 2000, `first frame ${state.firstFrameMs.toFixed(0)} ms < 2000 ms`);
    await page.screenshot({ path: join(work, `experiment1_${name}.png`) });
    shots[name] = { tcp: state.tcp, page };
  }
  // Pixel regions: around each arm's TCP at the middle of step 2 the picture differs from the
  // one at t = 0 (the arm moved there), while the top-left corner (background) stays the same.
  const box = 48;
  const region = (page, x, y) => page.evaluate(([x, y, w]) => duetPlayer.region(x - w / 2, y - w / 2, w, w), [x, y, box]);
  const meanDiff = (a, b) => a.reduce((s, v, i) => s + Math.abs(v - b[i]), 0) / a.length;
  for (const later of ['mid2', 'end']) {
    let moved = 0;
    for (let arm = 0; arm < 2; ++arm) {
      const [x0, y0] = shots.start.tcp[arm], [x1, y1] = shots[later].tcp[arm];
      if (Math.hypot(x1 - x0, y1 - y0) < box) continue;
      moved += 1;
      const d = meanDiff(await region(shots.start.page, x1, y1), await region(shots[later].page, x1, y1));
      check(d > 8, `${later}: R${arm + 1}'s TCP region differs from t=0 (mean |diff| ${d.toFixed(1)})`);
    }
    check(moved > 0 || later === 'end', `${later}: an arm moved on screen`);
    const corner = meanDiff(await region(shots.start.page, 30, 60), await region(shots[later].page, 30, 60));
    check(corner < 1, `${later}: background region unchanged (mean |diff| ${corner.toFixed(2)})`);
  }
  const frame = await shots.mid2.page.evaluate(() => duetPlayer.benchmark(120));
  console.log(`     frame time (pose + draw, SwiftShader): ${frame.toFixed(2)} ms`);
  check(frame < 16, `frame time ${frame.toFixed(2)} ms < 16 ms`);
  await shots.mid2.page.bringToFront();
  const playback = await shots.mid2.page.evaluate(async () => {
    duetPlayer.setTime(0);
    duetPlayer.frameMs.length = 0;
    duetPlayer.play();
    await new Promise((resolve) => setTimeout(resolve, 2000));
    duetPlayer.pause();
    const f = duetPlayer.frameMs;
    return { frames: f.length, mean: f.reduce((a, b) => a + b, 0) / Math.max(f.length, 1), time: duetPlayer.time };
  });
  // Frames delivered depend on SwiftShader's rasterising on this machine's shared cores; the
  // player's own cost per frame is `mean`. A frame later than 0.25 s advances the clock 0.25 s.
  console.log(`     playback: ${playback.frames} frames in 2 s, ${playback.mean.toFixed(2)} ms each to pose and draw`);
  check(playback.time > 0.3 && playback.time < 2.5 && playback.frames >= 2, `playback advances the clock (t = ${playback.time.toFixed(2)} s after 2 s)`);
  // Relocation (--dispose relocate): each removed object is carried from its grasp and stands at
  // its place_pose from release_t on, to the end, instead of vanishing at the drop.
  const relJson = join(work, 'experiment1_relocated.json'), relHtml = join(work, 'experiment1_relocated.html');
  execFileSync(duet, ['plan', join(source, 'data/scenes/experiment1.yaml'), '--dispose', 'relocate',
    '--json', relJson, '--html', relHtml, '-q'], { stdio: 'inherit' });
  const rel = JSON.parse(readFileSync(relJson, 'utf8'));
  const placed = rel.steps.flatMap((st) => ['R1', 'R2'].map((r) => st[r])).filter((a) => a && a.place_pose);
  check(placed.length === rel.stats.relocations && placed.length > 0, `relocated plan sets ${placed.length} objects down`);
  const at = (page, t) => page.evaluate((t) => {
    duetPlayer.setTime(t);
    return { visible: duetPlayer.visibleObjects, positions: duetPlayer.objectPositions };
  }, t);
  const relPage = await openPlayer(browser.context, pathToFileURL(relHtml).href + '#t=0', errors);
  const dist = (p, q) => Math.hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
  for (const a of placed) {
    const o = a.object;
    const before = await at(relPage, a.grasp_t - 0.5);
    check(before.visible.includes(o) && dist(before.positions[o], a.object_pose.xyz) < 1e-4,
      `relocated: ${o} stands where the scene has it before its grasp`);
    const moving = await at(relPage, (a.grasp_t + a.release_t) / 2);
    check(moving.visible.includes(o) && dist(moving.positions[o], a.object_pose.xyz) > 1e-3,
      `relocated: ${o} carried between grasp_t and release_t`);
    for (const [what, t] of [['after release_t', a.release_t + 0.01], ['at the end', rel.makespan]]) {
      const s = await at(relPage, t);
      const d = s.visible.includes(o) ? dist(s.positions[o], a.place_pose.xyz) : Infinity;
      check(d < 1e-4, `relocated: ${o} at its place_pose ${what} (${d.toExponential(1)} m)`);
    }
  }
} finally {
  await browser.close();
}
check(errors.length === 0, 'no console errors or exceptions' + (errors.length ? ': ' + errors.join(' | ') : ''));
const urls = html.match(/https?:\/\/[^\s"'<>)\\]*/g) || [];
const allowed = new Set(['http://www.w3.org/2000/svg', 'http://www.w3.org/1999/xlink',
  'http://www.w3.org/1999/xhtml', 'https://graphics.stanford.edu/papers/envmap/envmap.pdf']);
const references = urls.filter((u) => !allowed.has(u));
check(references.length === 0, 'no http(s) resource references' + (references.length ? ': ' + references.slice(0, 5).join(' ') : ''));
process.exit(failures ? 1 : 0);
