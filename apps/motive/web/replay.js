// Motive's replay viewer: the run's bodies and terrain in 3-D (three.js) with
// a timeline and the channel plots (uPlot) under it.  The data come from the
// page's "motive-data" element (replay_html.cpp writes it): shapes as JSON,
// poses, forces, channels and soil changes as base64 float32 / uint32.
// World axes are ISO 8855 (x forward, y left, z up), the camera's up is z.
(async function () {
  'use strict';
  const mark = {start: performance.now()};
  const data = JSON.parse(document.getElementById('motive-data').textContent);
  // three.js is an ES module: imported from a blob URL, as a page opened from
  // disk has no server to name it by
  const threeSource = document.getElementById('three-src').textContent;
  const THREE = await import(URL.createObjectURL(new Blob([threeSource], { type: 'text/javascript' })));

  mark.imported = performance.now();
  const { f32, u32 } = window.motiveScene;

  // ---- page layout ------------------------------------------------------
  document.body.innerHTML =
    '<div id="view"></div>' +
    '<div id="bar">' +
    '<button id="play" title="play / pause (space)">&#9654;</button>' +
    '<button id="back" title="one frame back">&#9664;&#9646;</button>' +
    '<button id="fwd" title="one frame forward">&#9646;&#9654;</button>' +
    '<input id="slider" type="range" min="0" step="any">' +
    '<span id="clock"></span>' +
    '<label>speed <select id="speed"></select></label>' +
    '<label>camera <select id="camera"><option>chase</option><option>top</option>' +
    '<option>side</option><option>orbit</option></select></label>' +
    '<label><input id="arrows" type="checkbox"> tire forces</label>' +
    '<span id="fps"></span></div>' +
    '<div id="title"></div><div id="plots"></div>';
  const $ = (id) => document.getElementById(id);
  $('title').textContent = data.title + ' (' + data.scenario + '): ' + data.outcome;

  // ---- the recording ----------------------------------------------------
  const times = f32(data.times);
  const poses = f32(data.poses);
  const forces = f32(data.forces);
  const nb = data.bodies.length, frames = data.frames;
  const t0 = frames ? times[0] : 0, t1 = frames ? times[frames - 1] : 0;

  // ---- renderer, scene, lights -------------------------------------------
  const view = $('view');
  // no preserveDrawingBuffer: it costs a copy of the frame on every draw; a
  // reader of the pixels (the browser test) draws and reads in one task
  // (motiveReplay.render, then drawImage / toDataURL)
  const renderer = new THREE.WebGLRenderer({ antialias: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  view.appendChild(renderer.domElement);
  mark.renderer = performance.now();
  const built = window.motiveScene.build(THREE, data);
  const { scene, groups, chassisIndex, terrainMesh } = built;
  const camera = new THREE.PerspectiveCamera(45, 1, 0.05, 5000);
  camera.up.set(0, 0, 1);

  mark.bodies = performance.now();
  // the soil's changes, applied up to a frame (from the start when going back)
  const soilFrames = u32(data.soil.frames), soilCounts = u32(data.soil.counts);
  const soilNodes = u32(data.soil.nodes), soilHeights = f32(data.soil.heights);
  const soilStart = new Uint32Array(soilFrames.length + 1);
  for (let i = 0; i < soilFrames.length; ++i) soilStart[i + 1] = soilStart[i] + soilCounts[i];
  let soilApplied = 0;
  function applySoil(frame) {
    if (!terrainMesh || !soilFrames.length) return;
    let target = 0;
    while (target < soilFrames.length && soilFrames[target] <= frame) ++target;
    if (target === soilApplied) return;
    if (target < soilApplied) {
      built.resetHeights();
      soilApplied = 0;
    }
    for (let c = soilApplied; c < target; ++c)
      built.setHeights(soilNodes.subarray(soilStart[c], soilStart[c + 1]), soilHeights.subarray(soilStart[c], soilStart[c + 1]));
    soilApplied = target;
    built.terrainChanged();
  }

  mark.terrain = performance.now();
  // ---- the tire forces ----------------------------------------------------
  const arrows = [];
  for (let k = 0; k < data.num_tires; ++k) {
    const a = new THREE.ArrowHelper(new THREE.Vector3(0, 0, 1), new THREE.Vector3(), 1, 0x11aa33, 0.2, 0.1);
    a.visible = false;
    // drawn over the tire that hides the arrow's foot
    for (const m of [a.line.material, a.cone.material]) m.depthTest = false;
    a.renderOrder = 10;
    scene.add(a);
    arrows.push(a);
  }
  const kArrowScale = 2e-4;  // m of arrow per N: 5 kN shows as 1 m

  // ---- posing the bodies at a time (between frames: lerp and slerp) --------
  const qa = new THREE.Quaternion(), qb = new THREE.Quaternion();
  let current = 0;  // the time shown, s
  function frameAt(t) {
    let lo = 0, hi = frames - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (times[mid] <= t) lo = mid; else hi = mid - 1;
    }
    return lo;
  }
  function pose(t) {
    if (!frames) return;
    const i = frameAt(t), j = Math.min(i + 1, frames - 1);
    const span = times[j] - times[i];
    const a = span > 0 ? Math.max(0, Math.min(1, (t - times[i]) / span)) : 0;
    for (let b = 0; b < nb; ++b) {
      const P = poses, u = 7 * (i * nb + b), v = 7 * (j * nb + b);
      groups[b].position.set(P[u] + a * (P[v] - P[u]), P[u + 1] + a * (P[v + 1] - P[u + 1]), P[u + 2] + a * (P[v + 2] - P[u + 2]));
      qa.set(P[u + 3], P[u + 4], P[u + 5], P[u + 6]);
      qb.set(P[v + 3], P[v + 4], P[v + 5], P[v + 6]);
      groups[b].quaternion.slerpQuaternions(qa, qb, a);
    }
    const show = $('arrows').checked;
    for (let k = 0; k < arrows.length; ++k) {
      const o = 6 * (i * data.num_tires + k);
      const F = new THREE.Vector3(forces[o + 3], forces[o + 4], forces[o + 5]);
      const len = F.length() * kArrowScale;
      arrows[k].visible = show && len > 1e-3;
      if (arrows[k].visible) {
        arrows[k].position.set(forces[o], forces[o + 1], forces[o + 2]);
        arrows[k].setDirection(F.normalize());
        arrows[k].setLength(len, Math.min(0.2, 0.3 * len), Math.min(0.1, 0.15 * len));
      }
    }
    applySoil(i);
  }

  // ---- cameras -------------------------------------------------------------
  const cameras = window.motiveScene.cameraRig(THREE, camera, renderer.domElement, () => $('camera').value,
    () => { needsRender = true; });
  const orbit = cameras.orbit;
  const placeCamera = () => cameras.place(groups.length ? groups[chassisIndex] : null);

  // ---- plots: uPlot, one cursor line at the replay's time ------------------
  // built after the first frame (buildPlots, from a timeout), so the 3-D view
  // shows first; until then there are none to size or move
  const plots = [];
  function buildPlots() {
    const channels = data.channels.map((c) => ({ name: c.name, data: f32(c.data) }));
    const byName = Object.fromEntries(channels.map((c) => [c.name, c]));
    const wanted = [['forward_speed'], ['steering', 'throttle', 'braking'], ['lateral_acceleration', 'yaw_rate', 'yaw'],
      ['Fz_0L', 'Fz_0R', 'Fz_1L', 'Fz_1R']];
    const palette = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e'];
    const tColumn = byName.t ? byName.t.data : times;
    for (const set of wanted) {
      const present = set.filter((n) => byName[n]);
      if (!present.length || !window.uPlot) continue;
      const div = document.createElement('div');
      div.className = 'plot';
      $('plots').appendChild(div);
      const opts = {
        width: 600, height: 170,
        scales: { x: { time: false } },
        series: [{ label: 't [s]' }].concat(present.map((n, i) => ({ label: n, stroke: palette[i % palette.length], width: 1.5 }))),
        cursor: { drag: { x: false, y: false } },
        legend: { live: true },
      };
      const u = new uPlot(opts, [Array.from(tColumn.subarray(0, data.rows))].concat(present.map((n) => Array.from(byName[n].data))), div);
      u.over.addEventListener('click', (e) => seek(u.posToVal(e.offsetX, 'x')));
      plots.push(u);
    }
    mark.plots = performance.now();
  }
  function layout() {
    const w = Math.max(300, window.innerWidth - 20);
    const h = Math.max(240, Math.round(window.innerHeight * 0.55));
    renderer.setSize(w, h);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    const pw = Math.max(280, Math.floor((w - 70) / Math.min(2, Math.max(1, plots.length))));
    for (const u of plots) u.setSize({ width: pw, height: 170 });
    needsRender = true;
  }
  function moveCursors() {
    for (const u of plots) {
      const left = u.valToPos(current, 'x');
      if (Number.isFinite(left)) u.setCursor({ left, top: 10 });
    }
  }

  // ---- timeline ------------------------------------------------------------
  const slider = $('slider');
  slider.min = t0;
  slider.max = t1;
  slider.value = t0;
  const speeds = [0.1, 0.25, 0.5, 1, 2, 5, 10];
  for (const s of speeds) {
    const o = document.createElement('option');
    o.value = s;
    o.textContent = s + 'x';
    if (s === 1) o.selected = true;
    $('speed').appendChild(o);
  }
  let playing = false, needsRender = true, last = null, shown = null;
  function seek(t) {
    current = Math.max(t0, Math.min(t1, Number(t)));
    slider.value = current;
    needsRender = true;
  }
  function frameStep(d) {
    if (!frames) return;
    playing = false;
    $('play').innerHTML = '&#9654;';
    const i = frameAt(current);
    seek(times[Math.max(0, Math.min(frames - 1, i + d))]);
  }
  $('play').onclick = () => {
    if (current >= t1) current = t0;
    playing = !playing;
    $('play').innerHTML = playing ? '&#10074;&#10074;' : '&#9654;';
    last = null;
  };
  $('back').onclick = () => frameStep(-1);
  $('fwd').onclick = () => frameStep(1);
  slider.oninput = () => seek(slider.value);
  $('camera').onchange = () => { needsRender = true; };
  $('arrows').onchange = () => { needsRender = true; };
  window.addEventListener('keydown', (e) => {
    if (e.key === ' ') { e.preventDefault(); $('play').onclick(); }
    else if (e.key === 'ArrowLeft') frameStep(-1);
    else if (e.key === 'ArrowRight') frameStep(1);
  });
  window.addEventListener('resize', layout);

  // frames drawn a second, over the last second
  const drawn = [];
  // a playback bounded in wall-clock time (motiveReplay.playFor): it stops by
  // itself, so a caller never has to reach a page that is busy drawing
  let stopAt = null, played = { frames: 0, ms: 0 };
  function tick(now) {
    if (playing && stopAt !== null && now >= stopAt) {
      playing = false; stopAt = null; $('play').innerHTML = '&#9654;';
    }
    if (playing && last !== null) {
      played.ms += now - last;
      current += ((now - last) / 1000) * Number($('speed').value);
      if (current >= t1) { current = t1; playing = false; $('play').innerHTML = '&#9654;'; }
      slider.value = current;
      needsRender = true;
    }
    last = now;
    if (needsRender) {
      pose(current);
      placeCamera();
      renderer.render(scene, camera);
      moveCursors();
      $('clock').textContent = 't = ' + current.toFixed(2) + ' / ' + t1.toFixed(2) + ' s';
      needsRender = false;
      shown = current;
      drawn.push(now);
      if (playing) ++played.frames;
    }
    while (drawn.length && drawn[0] < now - 1000) drawn.shift();
    $('fps').textContent = playing ? drawn.length + ' fps' : '';
    requestAnimationFrame(tick);
  }
  mark.built = performance.now();
  layout();
  pose(current);
  placeCamera();
  renderer.render(scene, camera);
  mark.drawn = performance.now();
  requestAnimationFrame(tick);
  // the plots once the first frame is on screen
  setTimeout(() => {
    buildPlots();
    layout();
    moveCursors();
    window.motiveReplay.plotted = true;
  }, 0);

  // for tests and the console: seek, play, the camera, the frame rate
  window.motiveReplay = {
    ready: true,  // the first frame is drawn
    plotted: false,  // the plots are built (just after the first frame)
    marks: mark,
    three: { THREE, scene, renderer, camera },  // for the console  // ms since the navigation's start: script start, three.js imported, scene built, first frame
    duration: t1,
    frames,
    bodies: nb,
    time: () => current,
    shown: () => shown,  // the time of the last frame drawn
    openedMs: performance.now(),  // ms from the navigation's start to the first frame
    seek: (t) => { seek(t); pose(current); placeCamera(); renderer.render(scene, camera); moveCursors(); shown = current; },
    // draws the time shown again: a reader of the canvas calls it in the task
    // that reads (the drawing buffer is not preserved between frames)
    render: () => { pose(current); placeCamera(); renderer.render(scene, camera); },
    play: (speed) => { if (speed) $('speed').value = String(speed); if (!playing) $('play').onclick(); },
    pause: () => { if (playing) $('play').onclick(); },
    setCamera: (mode, follow) => { $('camera').value = mode; if (follow !== undefined) orbit.follow = follow; needsRender = true; },
    fps: () => drawn.length,
    // plays at the speed for ms of wall-clock time, then pauses; played()
    // then gives the frames drawn and the ms they took
    playFor: (speed, ms) => {
      played = { frames: 0, ms: 0 };
      window.motiveReplay.play(speed);
      stopAt = performance.now() + ms;
    },
    played: () => ({ frames: played.frames, ms: played.ms, playing }),
    cursorLeft: (k) => (plots[k] ? plots[k].cursor.left : null),
  };
})().catch((e) => {
  console.error('motive replay: ' + (e && e.stack ? e.stack : e));
  document.body.textContent = 'This replay could not be shown: ' + e;
});
