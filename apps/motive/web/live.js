// Motive's live view (`motive run --live`): the running simulation in 3-D
// (three.js, the scene built as the replay builds it, scene.js), the channels
// as scrolling plots (uPlot), and the operator's inputs from the keyboard or
// a gamepad (the browser's Gamepad API) sent back over the WebSocket for the
// InteractiveDriver.  Protocol: apps/motive/live_protocol.h.
(async function () {
  'use strict';
  const THREE = await import(URL.createObjectURL(new Blob([document.getElementById('three-src').textContent],
    { type: 'text/javascript' })));
  const token = new URLSearchParams(location.search).get('token') || '';

  document.body.innerHTML =
    '<div id="view"></div>' +
    '<div id="bar">' +
    '<button id="pause" title="pause / resume (space)">&#10074;&#10074;</button>' +
    '<button id="reset" title="back to the start">reset</button>' +
    '<button id="stop" title="end the run">stop</button>' +
    '<label>camera <select id="camera"><option>chase</option><option>top</option>' +
    '<option>side</option><option>orbit</option></select></label>' +
    '<span id="status">connecting</span>' +
    '<span>steer <span class="gauge" id="g-steer"><span></span></span></span>' +
    '<span>throttle <span class="gauge" id="g-throttle"><span></span></span></span>' +
    '<span>brake <span class="gauge" id="g-brake"><span></span></span></span>' +
    '<span id="gear"></span><span id="note"></span></div>' +
    '<div id="keys">arrows / WASD: steer, throttle, brake; Q / E: gear down / up; shift: clutch; ' +
    'space: pause; V: camera; or a gamepad (left stick, triggers, bumpers, A: clutch)</div>' +
    '<div id="title"></div><div id="plots"></div>';
  const $ = (id) => document.getElementById(id);

  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  $('view').appendChild(renderer.domElement);
  const camera = new THREE.PerspectiveCamera(45, 1, 0.05, 5000);
  camera.up.set(0, 0, 1);

  const live = { ready: false, frames: 0, time: 0, rtf: 0, paused: false, notes: [], closed: null, soilMessages: 0,
    soilNodes: 0, pad: null };
  window.motiveLive = live;
  let built = null, desc = null, latest = null;
  let needsRender = true;  // drawn only when a frame came or the view moved
  let soilChanged = false;  // soil messages applied since the last drawing
  let channelIndex = {};
  const history = { t: [], series: {} };
  const kHistory = 20;  // s of channels the plots keep

  // ---- plots: the last kHistory seconds --------------------------------------
  const wanted = [['forward_speed'], ['steering', 'throttle', 'braking'], ['lateral_acceleration'],
    ['engine_speed_rpm']];
  const palette = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd'];
  const plots = [];
  function makePlots() {
    for (const set of wanted) {
      const present = set.filter((n) => n in channelIndex);
      if (!present.length || !window.uPlot) continue;
      for (const n of present) history.series[n] = [];
      const div = document.createElement('div');
      div.className = 'plot';
      $('plots').appendChild(div);
      const u = new uPlot({
        width: 600, height: 160, scales: { x: { time: false } },
        series: [{ label: 't [s]' }].concat(present.map((n, i) => ({ label: n, stroke: palette[i % palette.length], width: 1.5 }))),
        legend: { live: false },
      }, [[]].concat(present.map(() => [])), div);
      plots.push({ u, names: present });
    }
  }
  function layout() {
    const w = Math.max(300, window.innerWidth - 20), h = Math.max(240, Math.round(window.innerHeight * 0.55));
    renderer.setSize(w, h);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    const pw = Math.max(280, Math.floor((w - 70) / Math.min(2, Math.max(1, plots.length))));
    for (const p of plots) p.u.setSize({ width: pw, height: 160 });
    needsRender = true;
  }
  window.addEventListener('resize', layout);

  // ---- cameras: as the replay's, V cycles them ------------------------------
  const cameras = window.motiveScene.cameraRig(THREE, camera, renderer.domElement, () => $('camera').value,
    () => { needsRender = true; });
  const placeCamera = () => cameras.place(built ? built.groups[built.chassisIndex] : null);
  function cycleCamera() {
    const s = $('camera');
    s.selectedIndex = (s.selectedIndex + 1) % s.options.length;
    needsRender = true;
  }
  $('camera').onchange = () => { needsRender = true; };

  // ---- the connection ------------------------------------------------------------
  const ws = new WebSocket((location.protocol === 'https:' ? 'wss://' : 'ws://') + location.host + '/ws?token=' +
    encodeURIComponent(token));
  ws.binaryType = 'arraybuffer';
  const send = (m) => { if (ws.readyState === WebSocket.OPEN) ws.send(JSON.stringify(m)); };
  live.send = send;
  // a binary message whose first word is the soil tag (a NaN as a float,
  // never a frame's time) carries soil heights, any other is a frame
  const kSoilTag = 0x7fc05011;
  ws.onmessage = (e) => {
    if (typeof e.data !== 'string') {
      if (e.data.byteLength >= 8 && new Uint32Array(e.data, 0, 1)[0] === kSoilTag) return onSoil(e.data);
      return onFrame(new Float32Array(e.data));
    }
    const m = JSON.parse(e.data);
    if (m.type === 'scene') onScene(m);
    else if (m.type === 'status') {
      live.notes.push(m.message);
      $('note').textContent = m.message;
    }
  };
  ws.onclose = (e) => {
    live.closed = { code: e.code, reason: e.reason };
    $('status').textContent = 'disconnected' + (e.reason ? ': ' + e.reason : '');
  };

  function onScene(m) {
    desc = m;
    built = window.motiveScene.build(THREE, m);
    m.channels.forEach((n, i) => { channelIndex[n] = i; });
    $('title').textContent = m.title + ' (' + m.duration + ' s, live)';
    makePlots();
    layout();
    live.ready = true;
  }

  // the soil's changed nodes: [tag, n, n node indices, n float32 heights]
  function onSoil(buffer) {
    if (!built) return;
    const n = new Uint32Array(buffer, 4, 1)[0];
    if (buffer.byteLength !== 4 * (2 + 2 * n)) throw new Error('a soil message of ' + buffer.byteLength + ' bytes for ' + n + ' nodes');
    built.setHeights(new Uint32Array(buffer, 8, n), new Float32Array(buffer, 8 + 4 * n, n));
    live.soilMessages++;
    live.soilNodes += n;
    soilChanged = needsRender = true;
  }
  // the drawn terrain's height at grid node k (m), for the tests
  live.terrainHeight = (k) => (built && built.terrainPos ? built.terrainPos[3 * k + 2] : NaN);

  function onFrame(f) {
    if (!desc) return;
    latest = f;
    live.frames++;
    needsRender = true;
    const h = desc.header, nb = desc.bodies.length, c0 = h + 7 * nb;
    const t = f[0];
    if (t < live.time - 1e-6) {  // a reset: the plots start again
      history.t.length = 0;
      for (const n in history.series) history.series[n].length = 0;
    }
    live.time = t;
    live.rtf = f[1];
    live.paused = f[2] > 0.5;
    if (!live.paused || !history.t.length || history.t[history.t.length - 1] !== t) {
      history.t.push(t);
      for (const n in history.series) history.series[n].push(f[c0 + channelIndex[n]]);
      while (history.t.length && history.t[0] < t - kHistory) {
        history.t.shift();
        for (const n in history.series) history.series[n].shift();
      }
    }
    const slow = f[4] > 1.02;
    $('status').className = slow ? 'slow' : '';
    $('status').textContent = 't = ' + t.toFixed(2) + ' s, real-time factor ' + f[1].toFixed(2) +
      (slow ? ' (slower than real time: computing takes ' + f[4].toFixed(2) + ' s a simulated s)' : '') +
      (live.paused ? ', paused' : '') + ', ' + f[3] + ' operator' + (f[3] === 1 ? '' : 's');
    const ch = (n) => (n in channelIndex ? f[c0 + channelIndex[n]] : 0);
    const gauge = (id, v, centred) => {
      const s = $(id).firstChild;
      if (centred) { s.style.left = (50 + Math.min(0, v) * 50) + '%'; s.style.width = Math.abs(v) * 50 + '%'; }
      else { s.style.left = '0'; s.style.width = Math.max(0, Math.min(1, v)) * 100 + '%'; }
    };
    gauge('g-steer', -ch('steering'), true);  // drawn as seen: left on the left
    gauge('g-throttle', ch('throttle'));
    gauge('g-brake', ch('braking'));
    $('gear').textContent = 'gear ' + ch('gear');
    $('pause').innerHTML = live.paused ? '&#9654;' : '&#10074;&#10074;';
  }

  // ---- the operator's inputs ----------------------------------------------------
  const keys = new Set();
  let gearRequest = null, padButtons = [];
  // a gamepad that was driving and is gone (unplugged, out of range, its
  // battery flat): full brake and no throttle, as with nobody at the wheel,
  // until a key is pressed or a gamepad comes back
  let padLost = false;
  window.addEventListener('gamepadconnected', (e) => {
    padLost = false;
    $('note').textContent = 'gamepad: ' + (e.gamepad ? e.gamepad.id : 'connected');
  });
  window.addEventListener('gamepaddisconnected', () => {
    if (live.pad) padLost = true;
    live.pad = null;
    $('note').textContent = 'gamepad disconnected: braking';
  });
  const gearNow = () => (latest && desc && 'gear' in channelIndex ? latest[desc.header + 7 * desc.bodies.length + channelIndex.gear] : 0);
  window.addEventListener('keydown', (e) => {
    const k = e.key.toLowerCase();
    if (k === ' ') { e.preventDefault(); $('pause').onclick(); return; }
    if (k === 'v') return cycleCamera();
    if (k === 'e' && !e.repeat) gearRequest = gearNow() + 1;
    if (k === 'q' && !e.repeat) gearRequest = gearNow() - 1;
    if (k.startsWith('arrow')) e.preventDefault();
    keys.add(k);
    padLost = false;
  });
  window.addEventListener('keyup', (e) => keys.delete(e.key.toLowerCase()));
  window.addEventListener('blur', () => keys.clear());
  const held = (...names) => names.some((n) => keys.has(n));
  function command() {
    let steering = (held('arrowleft', 'a') ? 1 : 0) - (held('arrowright', 'd') ? 1 : 0);
    let throttle = held('arrowup', 'w') ? 1 : 0, braking = held('arrowdown', 's') ? 1 : 0;
    let clutch = held('shift') ? 1 : 0;
    const pads = navigator.getGamepads ? Array.from(navigator.getGamepads()).filter((p) => p && p.connected !== false) : [];
    // the W3C Gamepad API's "standard" layout (Gamepad, W3C Working Draft,
    // section "Remapping"): axes[0] the left stick's x (-1 left .. 1 right),
    // buttons[0] the bottom face button (A), [4] / [5] the left / right
    // bumpers, [6] / [7] the left / right triggers (value 0 .. 1); a pad
    // the browser cannot map ("" mapping) is read as if it were standard
    const p = pads.find((q) => q.mapping === 'standard') || pads[0];
    if (p) {
      live.pad = p.id || 'gamepad';
      padLost = false;
      const b = (i) => (p.buttons[i] ? Number(p.buttons[i].value) || 0 : 0);
      const x = p.axes.length ? Number(p.axes[0]) || 0 : 0;
      // a dead zone about the centre (a stick at rest reads a few %), the
      // rest of the travel rescaled so full deflection is full lock;
      // the stick left (negative) turns left (positive steering)
      const dead = 0.08;
      if (Math.abs(x) > dead) steering = -Math.sign(x) * Math.min(1, (Math.abs(x) - dead) / (1 - dead));
      throttle = Math.max(throttle, b(7));
      braking = Math.max(braking, b(6));
      clutch = Math.max(clutch, b(0));
      const pressed = Array.from(p.buttons, (q) => !!(q && q.pressed));
      if (pressed[5] && !padButtons[5]) gearRequest = gearNow() + 1;
      if (pressed[4] && !padButtons[4]) gearRequest = gearNow() - 1;
      padButtons = pressed;
    } else if (live.pad) {
      // gone without an event (some browsers only drop it from the list)
      padLost = true;
      live.pad = null;
    }
    if (padLost && !keys.size) {
      steering = 0, throttle = 0, braking = 1;
    }
    const clamp = (v, lo, hi) => Math.max(lo, Math.min(hi, v));
    const m = { type: 'input', steering: clamp(steering, -1, 1), throttle: clamp(throttle, 0, 1),
      braking: clamp(braking, 0, 1), clutch: clamp(clutch, 0, 1) };
    if (gearRequest !== null) { m.gear = Math.round(clamp(gearRequest, -1, 16)); gearRequest = null; }
    return m;
  }
  // 30 commands a second
  setInterval(() => send(command()), 33);

  $('pause').onclick = () => send({ type: live.paused ? 'resume' : 'pause' });
  $('reset').onclick = () => send({ type: 'reset' });
  $('stop').onclick = () => send({ type: 'stop' });

  // ---- drawing ------------------------------------------------------------------------
  // a slow renderer (software WebGL) draws less often rather than taking
  // the whole page's thread: at most half of the time goes to drawing
  let lastPlot = 0, lastDraw = 0, drawCost = 0;
  function tick(now) {
    if (built && latest && needsRender && now - lastDraw >= drawCost) {
      needsRender = false;
      lastDraw = now;
      if (soilChanged) {
        soilChanged = false;
        built.terrainChanged();
      }
      const h = desc.header;
      for (let b = 0; b < built.groups.length; ++b) {
        const o = h + 7 * b;
        built.groups[b].position.set(latest[o], latest[o + 1], latest[o + 2]);
        built.groups[b].quaternion.set(latest[o + 3], latest[o + 4], latest[o + 5], latest[o + 6]);
      }
      placeCamera();
      renderer.render(built.scene, camera);
      drawCost = 2 * (performance.now() - now);
      live.drawMs = drawCost / 2;
      if (now - lastPlot > 200) {
        lastPlot = now;
        for (const p of plots) p.u.setData([history.t.slice()].concat(p.names.map((n) => history.series[n].slice())));
      }
    }
    requestAnimationFrame(tick);
  }
  requestAnimationFrame(tick);
})().catch((e) => {
  console.error('motive live: ' + (e && e.stack ? e.stack : e));
  document.body.textContent = 'The live view could not be shown: ' + e;
});
