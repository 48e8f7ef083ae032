// The 3-D scene both Motive viewers draw (the replay, replay.js, and the live
// view, live.js): lights, the bodies as groups of their shapes, the static
// ground shapes, the terrain's height field coloured by its sinkage and the
// driver's path, from the scene description replay_html.cpp writes
// ("bodies", "ground", "terrain", "path").  World axes are ISO 8855 (x
// forward, y left, z up).
window.motiveScene = (function () {
  'use strict';
  // base64 to typed arrays: the browser's own decoder where it has one
  // (Uint8Array.fromBase64, TC39 "Uint8Array to/from base64", Chromium 140+,
  // Firefox 133+, Safari 18.2+), else atob and a loop
  function bytes(b64) {
    if (typeof Uint8Array.fromBase64 === 'function') return Uint8Array.fromBase64(b64).buffer;
    const s = atob(b64);
    const u = new Uint8Array(s.length);
    for (let i = 0; i < s.length; ++i) u[i] = s.charCodeAt(i);
    return u.buffer;
  }
  const f32 = (b64) => new Float32Array(bytes(b64));
  const u32 = (b64) => new Uint32Array(bytes(b64));

  // the scene of a description: { scene, groups (one per body, in order),
  // chassisIndex, the terrain's mesh and arrays }
  function build(THREE, data) {
    const scene = new THREE.Scene();
    scene.background = new THREE.Color(0xcfe3f2);
    scene.add(new THREE.HemisphereLight(0xffffff, 0x667755, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.8);
    sun.position.set(30, 40, 80);
    scene.add(sun);

    const materials = {
      chassis: new THREE.MeshStandardMaterial({ color: 0x3f6fa8, transparent: true, opacity: 0.45, roughness: 0.6 }),
      part: new THREE.MeshStandardMaterial({ color: 0xd9822b, roughness: 0.5 }),
      tire: new THREE.MeshStandardMaterial({ color: 0x262626, roughness: 0.9 }),
      track: new THREE.MeshStandardMaterial({ color: 0x5a5a5a, roughness: 0.7 }),
      // polygon offset: a patch's top face lies on the terrain grid's surface
      contact: new THREE.MeshStandardMaterial({ color: 0x8f9a7a, roughness: 0.9, polygonOffset: true, polygonOffsetFactor: 2, polygonOffsetUnits: 8 }),
      spoke: new THREE.MeshStandardMaterial({ color: 0xbbbbbb, roughness: 0.5 }),
    };

    // one shape in its body's frame; cylinders and capsules along z_S
    function shapeMesh(s) {
      let g;
      if (s.kind === 'box') g = new THREE.BoxGeometry(2 * s.half[0], 2 * s.half[1], 2 * s.half[2]);
      else if (s.kind === 'sphere') g = new THREE.SphereGeometry(s.radius, 24, 16);
      else if (s.kind === 'cylinder') g = new THREE.CylinderGeometry(s.radius, s.radius, 2 * s.half_length, 40).rotateX(Math.PI / 2);
      else if (s.kind === 'capsule') g = new THREE.CapsuleGeometry(s.radius, 2 * s.half_length, 8, 20).rotateX(Math.PI / 2);
      else {
        g = new THREE.BufferGeometry();
        g.setAttribute('position', new THREE.BufferAttribute(f32(s.vertices), 3));
        g.setIndex(new THREE.BufferAttribute(u32(s.triangles), 1));
        g.computeVertexNormals();
      }
      const m = new THREE.Mesh(g, materials[s.role] || materials.part);
      if (s.kind === 'cylinder' && s.role === 'tire') {
        // a bar across the tire's face, so its spin shows
        const bar = new THREE.Mesh(new THREE.BoxGeometry(1.7 * s.radius, 0.12 * s.radius, 2.04 * s.half_length), materials.spoke);
        m.add(bar);
      }
      m.position.set(s.p[0], s.p[1], s.p[2]);
      m.quaternion.set(s.q[0], s.q[1], s.q[2], s.q[3]);
      return m;
    }

    const groups = data.bodies.map((b) => {
      const g = new THREE.Group();
      g.name = b.name;
      for (const s of b.shapes) g.add(shapeMesh(s));
      scene.add(g);
      return g;
    });
    for (const s of data.ground) scene.add(shapeMesh(s));
    const chassisIndex = Math.max(0, data.bodies.findIndex((b) => b.shapes.some((s) => s.role === 'chassis')));

    // ---- terrain: a height field coloured by its sinkage -------------------
    const T = data.terrain;
    const h0 = f32(T.heights);
    let terrainMesh = null, terrainPos = null, terrainColor = null;
    if (T.nx > 1 && T.ny > 1) {
      let finiteMin = Infinity;
      for (const h of h0) if (Number.isFinite(h)) finiteMin = Math.min(finiteMin, h);
      if (!Number.isFinite(finiteMin)) finiteMin = 0;
      for (let i = 0; i < h0.length; ++i) if (!Number.isFinite(h0[i])) h0[i] = finiteMin;
      const n = T.nx * T.ny;
      terrainPos = new Float32Array(3 * n);
      terrainColor = new Float32Array(3 * n);
      for (let iy = 0; iy < T.ny; ++iy)
        for (let ix = 0; ix < T.nx; ++ix) {
          const k = iy * T.nx + ix;
          terrainPos[3 * k] = T.x0 + ix * T.dx;
          terrainPos[3 * k + 1] = T.y0 + iy * T.dy;
          terrainPos[3 * k + 2] = h0[k];
        }
      const index = new Uint32Array(6 * (T.nx - 1) * (T.ny - 1));
      let j = 0;
      for (let iy = 0; iy + 1 < T.ny; ++iy)
        for (let ix = 0; ix + 1 < T.nx; ++ix) {
          const k = iy * T.nx + ix;
          index.set([k, k + 1, k + T.nx + 1, k, k + T.nx + 1, k + T.nx], j);
          j += 6;
        }
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.BufferAttribute(terrainPos, 3));
      g.setAttribute('color', new THREE.BufferAttribute(terrainColor, 3));
      g.setIndex(new THREE.BufferAttribute(index, 1));
      terrainMesh = new THREE.Mesh(g, new THREE.MeshStandardMaterial({ vertexColors: true, roughness: 0.95 }));
      scene.add(terrainMesh);
      colourTerrain(0, n);
      g.computeVertexNormals();
      // a grid of 1 m checks, so motion over flat ground shows
      const grid = new THREE.GridHelper(Math.max(T.nx * T.dx, T.ny * T.dy), Math.round(Math.max(T.nx * T.dx, T.ny * T.dy) / 2), 0x9a9077, 0xa69c82);
      grid.rotateX(Math.PI / 2);
      grid.position.set(T.x0 + 0.5 * (T.nx - 1) * T.dx, T.y0 + 0.5 * (T.ny - 1) * T.dy, finiteMin + 0.01);
      scene.add(grid);
    }
    // sinkage colour map: sand at rest, through orange to dark red at 0.1 m
    // and more; a rise (a rut's side) lighter
    function colourTerrain(from, to) {
      for (let k = from; k < to; ++k) {
        const sink = h0[k] - terrainPos[3 * k + 2];
        const s = Math.max(0, Math.min(1, sink / 0.1));
        const rise = Math.max(0, Math.min(1, -sink / 0.05));
        terrainColor[3 * k] = 0.78 - 0.3 * s + 0.15 * rise;
        terrainColor[3 * k + 1] = 0.72 - 0.55 * s + 0.15 * rise;
        terrainColor[3 * k + 2] = 0.55 - 0.45 * s + 0.15 * rise;
      }
    }

    // new heights for some of the grid's nodes (the replay's soil changes,
    // the live view's soil messages; a NaN puts a node back at its start),
    // then terrainChanged() once to upload them and re-shade the surface
    function setHeights(nodes, heights) {
      if (!terrainMesh) return;
      for (let i = 0; i < nodes.length; ++i) {
        const k = nodes[i];
        terrainPos[3 * k + 2] = Number.isFinite(heights[i]) ? heights[i] : h0[k];
        colourTerrain(k, k + 1);
      }
    }
    function resetHeights() {
      if (!terrainMesh) return;
      for (let k = 0; k < h0.length; ++k) terrainPos[3 * k + 2] = h0[k];
      colourTerrain(0, h0.length);
    }
    function terrainChanged() {
      if (!terrainMesh) return;
      const g = terrainMesh.geometry;
      g.attributes.position.needsUpdate = true;
      g.attributes.color.needsUpdate = true;
      g.computeVertexNormals();
    }

    // the driver's path, just above the ground
    const path = f32(data.path);
    if (path.length >= 6) {
      const p = new Float32Array(path);
      for (let i = 2; i < p.length; i += 3) p[i] += 0.03;
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.BufferAttribute(p, 3));
      scene.add(new THREE.Line(g, new THREE.LineBasicMaterial({ color: 0xc02020 })));
    }
    return { scene, groups, chassisIndex, terrainMesh, terrainPos, terrainColor, h0, colourTerrain, setHeights,
      resetHeights, terrainChanged };
  }
  // The viewers' cameras, about the chassis group `g` (null before the first
  // pose): 'chase' 11 m behind and 4 m above along its heading, 'top' 30 m
  // above with the heading up, 'side' 14 m to the right, 'orbit' free
  // (orbit: azimuth and elevation in rad, distance in m; with `follow` it
  // turns about the chassis, otherwise about the `target` it had when
  // follow was turned off).  Dragging on the canvas turns the orbit, the
  // wheel zooms it; both call changed().
  function cameraRig(THREE, camera, canvas, mode, changed) {
    const orbit = { azimuth: -2.4, elevation: 0.35, distance: 14, follow: true, target: new THREE.Vector3() };
    function place(g) {
      const c = g ? g.position : new THREE.Vector3();
      const heading = new THREE.Vector3(1, 0, 0).applyQuaternion(g ? g.quaternion : new THREE.Quaternion());
      heading.z = 0;
      if (heading.lengthSq() < 1e-9) heading.set(1, 0, 0);
      heading.normalize();
      const m = mode();
      camera.up.set(0, 0, 1);
      let look = c;
      if (m === 'chase') {
        camera.position.copy(c).addScaledVector(heading, -11).add(new THREE.Vector3(0, 0, 4));
      } else if (m === 'top') {
        camera.up.set(heading.x, heading.y, 0);
        camera.position.set(c.x, c.y, c.z + 30);
      } else if (m === 'side') {
        camera.position.set(c.x, c.y - 14, c.z + 1.5);
      } else {
        if (orbit.follow) orbit.target.copy(c);
        look = orbit.target;
        const ce = Math.cos(orbit.elevation);
        camera.position.set(look.x + orbit.distance * ce * Math.cos(orbit.azimuth),
          look.y + orbit.distance * ce * Math.sin(orbit.azimuth), look.z + orbit.distance * Math.sin(orbit.elevation));
      }
      camera.lookAt(look);
    }
    let drag = null;
    canvas.addEventListener('pointerdown', (e) => { drag = { x: e.clientX, y: e.clientY }; });
    window.addEventListener('pointerup', () => { drag = null; });
    window.addEventListener('pointermove', (e) => {
      if (!drag || mode() !== 'orbit') return;
      orbit.azimuth -= 0.008 * (e.clientX - drag.x);
      orbit.elevation = Math.max(-0.1, Math.min(1.5, orbit.elevation + 0.008 * (e.clientY - drag.y)));
      drag = { x: e.clientX, y: e.clientY };
      changed();
    });
    canvas.addEventListener('wheel', (e) => {
      if (mode() !== 'orbit') return;
      e.preventDefault();
      orbit.distance = Math.max(1, Math.min(500, orbit.distance * Math.exp(0.001 * e.deltaY)));
      changed();
    }, { passive: false });
    return { orbit, place };
  }

  return { f32, u32, build, cameraRig };
})();
