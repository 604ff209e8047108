// Duet's plan player: the scene, the arms' collision geometry posed by forward kinematics
// from the plan's joint values, playback on the plan's clock, the task graph beside it.
(function () {
  'use strict';
  const D = JSON.parse(document.getElementById('duet-data').textContent);
  const plan = D.plan && D.plan.actions.length ? D.plan : null;
  const ROLE = { target: 0x43a047, R1: 0x1e88e5, R2: 0xfb8c00, untouched: 0xb0b0b0 };
  const ROLE_TEXT = { target: 'target', R1: 'removed by R1', R2: 'removed by R2', untouched: 'untouched' };
  const ARM = [0x7986cb, 0xe57373];
  const objectName = (i) => D.objects[i].id;

  function el(tag, attrs, parent, text) {
    const e = document.createElement(tag);
    for (const k in attrs || {}) e.setAttribute(k, attrs[k]);
    if (text !== undefined) e.textContent = text;
    if (parent) parent.appendChild(e);
    return e;
  }

  // ---- page layout ----
  const main = el('div', { id: 'duet-main' }, document.body);
  const view = el('div', { id: 'duet-view' }, main);
  el('div', { id: 'duet-title' }, view, D.name + ' (' + D.robot + ')');
  const cams = el('div', { id: 'duet-cams' }, view);
  const legend = el('div', { id: 'duet-legend' }, view);
  for (const role of ['target', 'R1', 'R2', 'untouched']) {
    el('span', { style: 'background:#' + ROLE[role].toString(16).padStart(6, '0') }, legend);
    legend.appendChild(document.createTextNode(ROLE_TEXT[role]));
  }
  const side = el('aside', { id: 'duet-side' }, main);
  el('h3', {}, side, plan ? 'Task graph' : 'Scene at rest (no plan)');
  const graphBox = el('div', { id: 'duet-graph' }, side);
  if (D.graph_svg) graphBox.innerHTML = D.graph_svg;
  const graphNodes = {};
  for (const g of graphBox.querySelectorAll('g.node')) {
    const title = g.querySelector('title');
    if (title) graphNodes[title.textContent] = g;
  }
  const stepItems = [];
  if (plan) {
    el('h3', {}, side, 'Steps (blocking set of each action)');
    const list = el('ol', { id: 'duet-steps' }, side);
    for (const s of plan.steps) {
      const li = el('li', {}, list);
      el('div', {}, li, s.label + '  at ' + s.start_t.toFixed(2) + ' s');
      for (const ai of s.actions) {
        const a = plan.actions[ai];
        const set = a.blocking_set.map(objectName);
        const row = el('div', {}, li, 'R' + (a.arm + 1) + ' ' + (a.remove ? 'remove ' : 'grasp ') +
          objectName(a.object) + ': ');
        el('span', set.length ? {} : { class: 'free' }, row, set.length ? '{' + set.join(', ') + '}' : 'free');
      }
      stepItems.push(li);
    }
  }
  const controls = el('div', { id: 'duet-controls' }, document.body);
  const playButton = el('button', { id: 'duet-play' }, controls, 'Play');
  const timeline = el('div', { id: 'duet-timeline' }, controls);
  const bands = el('div', { id: 'duet-bands' }, timeline);
  const makespan = plan ? Math.max(plan.makespan, 1e-6) : 0;
  const slider = el('input', { id: 'duet-slider', type: 'range', min: '0', max: String(makespan), step: '0.01', value: '0' }, timeline);
  const bandItems = [];
  if (plan) {
    plan.steps.forEach((s, i) => {
      const b = el('div', { title: 'step ' + (i + 1) + ' ' + s.label }, bands, (i + 1) + ' ' + s.label);
      b.style.left = (100 * s.start_t / makespan) + '%';
      b.style.width = (100 * s.duration / makespan) + '%';
      b.addEventListener('click', () => { pause(); setTime(s.start_t + 1e-3); });
      bandItems.push(b);
    });
  } else {
    playButton.disabled = true;
    slider.disabled = true;
  }
  const speed = el('select', { id: 'duet-speed' }, controls);
  for (const v of [0.25, 0.5, 1, 2, 4]) {
    const o = el('option', { value: String(v) }, speed, v + 'x');
    if (v === 1) o.selected = true;
  }
  const timeLabel = el('span', { id: 'duet-time' }, controls);

  // ---- three.js scene ----
  const M4 = THREE.Matrix4;
  const poseMatrix = (p) => new M4().compose(new THREE.Vector3(p[0], p[1], p[2]),
    new THREE.Quaternion(p[3], p[4], p[5], p[6]), new THREE.Vector3(1, 1, 1));
  function capsuleGeometry(r, l) {
    const pts = [];
    for (let i = 0; i <= 8; ++i) {
      const a = -Math.PI / 2 + (i / 8) * (Math.PI / 2);
      pts.push(new THREE.Vector2(r * Math.cos(a), -l / 2 + r * Math.sin(a)));
    }
    for (let i = 0; i <= 8; ++i) {
      const a = (i / 8) * (Math.PI / 2);
      pts.push(new THREE.Vector2(r * Math.cos(a), l / 2 + r * Math.sin(a)));
    }
    return new THREE.LatheBufferGeometry(pts, 20).rotateX(Math.PI / 2);
  }
  function geometry(s) {
    const d = s.dims;
    if (s.type === 'box') return new THREE.BoxBufferGeometry(d[0], d[1], d[2]);
    if (s.type === 'cylinder') return new THREE.CylinderBufferGeometry(d[0], d[0], d[1], 28).rotateX(Math.PI / 2);
    if (s.type === 'capsule') return capsuleGeometry(d[0], d[1]);
    if (s.type === 'hull') {
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.Float32BufferAttribute(s.vertices, 3));
      g.setIndex(s.triangles);
      g.computeVertexNormals();
      return g;
    }
    return new THREE.SphereBufferGeometry(d[0], 20, 14);
  }
  function mesh(shape, colour, opacity) {
    const material = new THREE.MeshLambertMaterial({ color: colour, transparent: opacity < 1, opacity: opacity });
    const m = new THREE.Mesh(geometry(shape), material);
    m.matrixAutoUpdate = false;
    return m;
  }

  let renderer = null;
  try {
    renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  } catch (e) {
    el('p', { id: 'duet-nowebgl' }, view, 'WebGL is not available in this browser: the 3D view is off.');
  }
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xf4f6f8);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 0.75));
  const sun = new THREE.DirectionalLight(0xffffff, 0.55);
  sun.position.set(1.5, 1.0, 3.0);
  scene.add(sun);
  // Framed: the table, widened to hold each arm's drop (it may lie beside the table).
  const T = { ...D.table };
  for (const a of D.arms) {
    T.y_min = Math.min(T.y_min, a.drop_tcp[1] - 0.1);
    T.y_max = Math.max(T.y_max, a.drop_tcp[1] + 0.1);
  }
  const centre = new THREE.Vector3((T.x_min + T.x_max) / 2 - 0.15, (T.y_min + T.y_max) / 2, 0.15);
  const extent = Math.max(T.x_max - T.x_min + 0.6, T.y_max - T.y_min);
  const camera = new THREE.PerspectiveCamera(40, 1, 0.01, 50);
  camera.up.set(0, 0, 1);

  for (const b of D.cell) {
    const m = mesh(b.shape, 0xd7ccc8, 1);
    m.matrix.copy(poseMatrix(b.pose));
    scene.add(m);
  }
  for (const o of D.fixed) {
    const m = mesh(o.shape, 0x546e7a, 1);
    m.matrix.copy(poseMatrix(o.pose));
    scene.add(m);
  }
  const objects = D.objects.map((o) => {
    const m = mesh(o.shape, ROLE[o.role], 1);
    m.matrix.copy(poseMatrix(o.pose));
    scene.add(m);
    return { data: o, mesh: m, rest: poseMatrix(o.pose) };
  });
  const arms = D.arms.map((a, i) => {
    const arm = {
      data: a, base: poseMatrix(a.base), tipToTcp: poseMatrix(a.tip_to_tcp),
      origins: a.joints.map((j) => poseMatrix(j.origin)),
      axes: a.joints.map((j) => new THREE.Vector3(j.axis[0], j.axis[1], j.axis[2])),
      offsets: a.links.map((l) => poseMatrix(l.offset)),
      frames: a.joints.map(() => new M4()), linkPoses: a.links.map(() => new M4()),
      bodies: a.bodies.map((b) => ({ data: b, origin: poseMatrix(b.origin), mesh: mesh(b.shape, ARM[i], 1) })),
      q: a.home.slice(), rot: new M4(),
    };
    for (const b of arm.bodies) scene.add(b.mesh);
    const drop = mesh({ type: 'sphere', dims: [0.025, 0, 0] }, ARM[i], 0.45);
    drop.matrix.copy(poseMatrix(a.drop_tcp));
    scene.add(drop);
    return arm;
  });

  function forward(arm, q) {
    let previous = arm.base;
    for (let j = 0; j < q.length; ++j) {
      arm.frames[j].multiplyMatrices(previous, arm.origins[j]);
      arm.rot.makeRotationAxis(arm.axes[j], q[j]);
      arm.frames[j].multiply(arm.rot);
      previous = arm.frames[j];
    }
    arm.data.links.forEach((l, k) => {
      arm.linkPoses[k].multiplyMatrices(l.joint < 0 ? arm.base : arm.frames[l.joint], arm.offsets[k]);
    });
  }
  function tcpMatrix(arm, q, out) {
    forward(arm, q);
    return out.multiplyMatrices(arm.linkPoses[arm.data.tip], arm.tipToTcp);
  }

  // ---- the plan's clock ----
  function jointsAt(armIndex, t) {
    let q = D.arms[armIndex].home;
    if (!plan) return q.slice();
    const n = D.arms[armIndex].home.length;
    for (const a of plan.actions) {
      if (a.arm !== armIndex || !a.t.length || t < a.t[0]) continue;
      const last = a.t.length - 1;
      if (t >= a.t[last]) { q = a.q.slice(last * n, last * n + n); continue; }
      let lo = 0, hi = last;
      while (hi - lo > 1) { const mid = (lo + hi) >> 1; if (a.t[mid] <= t) lo = mid; else hi = mid; }
      const u = (t - a.t[lo]) / (a.t[hi] - a.t[lo]);
      const out = new Array(n);
      for (let k = 0; k < n; ++k) out[k] = a.q[lo * n + k] + u * (a.q[hi * n + k] - a.q[lo * n + k]);
      return out;
    }
    return q.slice();
  }
  // A carried object keeps its pose relative to the TCP from the grasp on; a relocated one
  // stands at its place_pose from release_t (and may be grasped again from there).
  const order = plan ? plan.actions.map((a, k) => k).filter((k) => plan.actions[k].t.length)
    .sort((x, y) => plan.actions[x].grasp_t - plan.actions[y].grasp_t) : [];
  const placed = plan ? plan.actions.map((a) => (a.place_pose ? poseMatrix(a.place_pose) : null)) : [];
  const carried = plan ? plan.actions.map(() => null) : [];
  const standing = objects.map((o) => o.rest);
  for (const k of order) {
    const a = plan.actions[k];
    const tcpAt = tcpMatrix(arms[a.arm], jointsAt(a.arm, a.grasp_t), new M4());
    carried[k] = new M4().getInverse(tcpAt).multiply(standing[a.object]);
    if (placed[k]) standing[a.object] = placed[k];
  }
  function handClosed(armIndex, t) {
    if (!plan) return false;
    return plan.actions.some((a) => a.arm === armIndex && a.t.length && t >= a.close_t &&
      (a.open_t === null || t < a.open_t));
  }

  const player = {
    time: 0, makespan: makespan, playing: false, speed: 1, view: 'iso',
    visibleObjects: [], objectPositions: {}, joints: {}, step: -1, frames: 0, firstFrameMs: null, frameMs: [],
    webgl: !!renderer,
  };
  window.duetPlayer = player;
  const tcp = new M4();

  function setTime(t) {
    t = Math.min(Math.max(t, 0), makespan);
    player.time = t;
    arms.forEach((arm, i) => {
      arm.q = jointsAt(i, t);
      forward(arm, arm.q);
      const closed = handClosed(i, t);
      for (const b of arm.bodies) {
        b.mesh.matrix.multiplyMatrices(arm.linkPoses[b.data.link], b.origin);
        b.mesh.visible = b.data.show === 'always' || (b.data.show === 'closed') === closed;
      }
      player.joints[arm.data.name] = arm.q.slice();
    });
    for (const o of objects) { o.mesh.visible = true; o.mesh.matrix.copy(o.rest); }
    if (plan) {
      for (const k of order) {
        const a = plan.actions[k];
        if (t < a.grasp_t) continue;
        const o = objects[a.object];
        if (a.release_t !== null && t >= a.release_t) {
          if (placed[k]) { o.mesh.visible = true; o.mesh.matrix.copy(placed[k]); } else o.mesh.visible = false;
          continue;
        }
        o.mesh.visible = true;
        o.mesh.matrix.multiplyMatrices(tcpMatrix(arms[a.arm], jointsAt(a.arm, t), tcp), carried[k]);
      }
      arms.forEach((arm) => forward(arm, arm.q));
    }
    player.visibleObjects = objects.filter((o) => o.mesh.visible).map((o) => o.data.id);
    player.objectPositions = {};
    for (const o of objects) {
      const e = o.mesh.matrix.elements;
      if (o.mesh.visible) player.objectPositions[o.data.id] = [e[12], e[13], e[14]];
    }
    let step = -1;
    if (plan) plan.steps.forEach((s, i) => { if (t >= s.start_t - 1e-9) step = i; });
    if (step !== player.step) showStep(step);
    slider.value = String(t);
    timeLabel.textContent = t.toFixed(2) + ' / ' + makespan.toFixed(2) + ' s';
    draw();
  }
  function showStep(step) {
    player.step = step;
    stepItems.forEach((li, i) => li.classList.toggle('current', i === step));
    bandItems.forEach((b, i) => b.classList.toggle('current', i === step));
    for (const g of Object.values(graphNodes)) g.classList.remove('duet-current');
    if (step < 0) return;
    for (const ai of plan.steps[step].actions) {
      const g = graphNodes['n' + plan.actions[ai].object];
      if (g) g.classList.add('duet-current');
    }
  }

  // ---- camera: orbit (drag), pan (right or shift drag), zoom (wheel), presets ----
  const orbit = { target: centre.clone(), radius: 2.6 * extent / 1.6, theta: 0.6, phi: 1.0 };
  const PRESETS = {
    iso: { theta: 0.55, phi: 0.95, radius: 1.0 },
    front: { theta: 0.0, phi: 1.2, radius: 1.0 },
    top: { theta: Math.PI, phi: 0.0005, radius: 1.0 },
    r1: { theta: Math.PI / 2, phi: 1.25, radius: 1.0 },
  };
  function setView(name) {
    const p = PRESETS[name] || PRESETS.iso;
    player.view = PRESETS[name] ? name : 'iso';
    orbit.target.copy(centre);
    orbit.theta = p.theta;
    orbit.phi = p.phi;
    orbit.radius = 1.45 * extent * p.radius;
    draw();
  }
  function placeCamera() {
    const s = Math.sin(orbit.phi);
    camera.position.set(orbit.target.x + orbit.radius * s * Math.cos(orbit.theta),
      orbit.target.y + orbit.radius * s * Math.sin(orbit.theta),
      orbit.target.z + orbit.radius * Math.cos(orbit.phi));
    camera.lookAt(orbit.target);
  }
  for (const [name, text] of [['front', 'Front'], ['top', 'Top'], ['r1', "R1's side"], ['iso', 'Oblique']]) {
    const b = el('button', { 'data-view': name }, cams, text);
    b.addEventListener('click', () => setView(name));
  }
  let drag = null;
  view.addEventListener('contextmenu', (e) => e.preventDefault());
  view.addEventListener('pointerdown', (e) => {
    if (e.target.tagName !== 'CANVAS') return;
    drag = { x: e.clientX, y: e.clientY, pan: e.button === 2 || e.shiftKey };
    e.target.setPointerCapture(e.pointerId);
  });
  view.addEventListener('pointermove', (e) => {
    if (!drag) return;
    const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
    drag.x = e.clientX;
    drag.y = e.clientY;
    if (drag.pan) {
      const k = orbit.radius / view.clientHeight;
      const right = new THREE.Vector3().setFromMatrixColumn(camera.matrix, 0);
      const up = new THREE.Vector3().setFromMatrixColumn(camera.matrix, 1);
      orbit.target.addScaledVector(right, -dx * k).addScaledVector(up, dy * k);
    } else {
      orbit.theta -= dx * 0.008;
      orbit.phi = Math.min(Math.max(orbit.phi - dy * 0.008, 0.0005), Math.PI - 0.01);
    }
    draw();
  });
  view.addEventListener('pointerup', () => { drag = null; });
  view.addEventListener('wheel', (e) => {
    e.preventDefault();
    orbit.radius *= Math.exp(e.deltaY * 0.001);
    draw();
  }, { passive: false });

  // ---- drawing and playback ----
  function resize() {
    if (!renderer) return;
    const w = Math.max(view.clientWidth, 1), h = Math.max(view.clientHeight, 1);
    renderer.setSize(w, h);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  }
  function draw() {
    if (!renderer) return;
    placeCamera();
    renderer.render(scene, camera);
    player.frames += 1;
    if (player.firstFrameMs === null) player.firstFrameMs = performance.now();
  }
  let last = null;
  function tick(now) {
    if (!player.playing) return;
    if (last !== null) {
      const start = performance.now();
      setTime(player.time + Math.min((now - last) / 1000, 0.25) * player.speed);
      player.frameMs.push(performance.now() - start);
      if (player.frameMs.length > 600) player.frameMs.shift();
      if (player.time >= makespan) pause();
    }
    last = now;
    if (player.playing) requestAnimationFrame(tick);
  }
  function play() {
    if (!plan) return;
    if (player.time >= makespan) setTime(0);
    player.playing = true;
    playButton.textContent = 'Pause';
    last = null;
    requestAnimationFrame(tick);
  }
  function pause() {
    player.playing = false;
    playButton.textContent = 'Play';
  }
  playButton.addEventListener('click', () => (player.playing ? pause() : play()));
  slider.addEventListener('input', () => { pause(); setTime(parseFloat(slider.value)); });
  speed.addEventListener('change', () => { player.speed = parseFloat(speed.value); });
  function applyFragment() {
    const params = new URLSearchParams(location.hash.replace(/^#/, ''));
    pause();
    if (params.has('view')) setView(params.get('view'));
    setTime(params.has('t') ? parseFloat(params.get('t')) || 0 : 0);
  }
  // Screen position (CSS pixels in the 3D view) of each arm's TCP, and the mean colour of a
  // region of the drawing, for tests that compare pictures where the arms are.
  player.tcpScreen = function () {
    return arms.map((arm) => {
      const p = new THREE.Vector3().setFromMatrixPosition(tcpMatrix(arm, arm.q, new M4()));
      p.project(camera);
      return [(p.x + 1) / 2 * view.clientWidth, (1 - p.y) / 2 * view.clientHeight];
    });
  };
  player.region = function (x, y, w, h) {
    if (!renderer) return null;
    const canvas = document.createElement('canvas');
    canvas.width = view.clientWidth;
    canvas.height = view.clientHeight;
    const g = canvas.getContext('2d');
    g.drawImage(renderer.domElement, 0, 0, canvas.width, canvas.height);
    return Array.from(g.getImageData(Math.round(x), Math.round(y), Math.round(w), Math.round(h)).data);
  };
  player.setTime = setTime;
  player.setView = setView;
  player.play = play;
  player.pause = pause;
  // Mean time (ms) to pose and draw one frame, over n frames across the plan.
  player.benchmark = function (n) {
    const start = performance.now();
    for (let i = 0; i < n; ++i) setTime((i / n) * makespan);
    if (renderer) renderer.getContext().finish();
    return (performance.now() - start) / n;
  };

  if (renderer) view.appendChild(renderer.domElement);
  window.addEventListener('resize', () => { resize(); draw(); });
  window.addEventListener('hashchange', applyFragment);
  resize();
  setView('iso');
  applyFragment();
  player.ready = true;
})();
