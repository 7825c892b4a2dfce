// SPDX-License-Identifier: MIT
// The 3-D viewer of report.html: house.glb (inlined by the report as base64) in a three.js scene
// with orbit/pan/zoom, a top view and a walk-around view, the ceiling on and off, and a click on a
// wall, door or window showing its dimensions from layout.json (inlined as JSON). Built by
// esbuild into one script (viewer/package.json); no network.
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

function base64ToArrayBuffer(text) {
  const bytes = atob(text.trim());
  const out = new Uint8Array(bytes.length);
  for (let i = 0; i < bytes.length; ++i) out[i] = bytes.charCodeAt(i);
  return out.buffer;
}

function cm(x) { return x === null || x === undefined ? '—' : `${x.toFixed(1)} cm`; }
function pm(x, s) { return s === null || s === undefined ? cm(x) : `${x.toFixed(1)} ± ${s.toFixed(1)} cm`; }

// What a click on a part shows: its name and dimensions from layout.json.
function describe(name, layout) {
  let m = /^wall_(\d+)$/.exec(name);
  if (m) {
    const k = Number(m[1]);
    const w = layout.walls[k];
    return `Wall ${k + 1}: length ${pm(w.length, w.sigma)}, ${w.points} points, RMS ${w.rms.toFixed(2)} cm`;
  }
  m = /^(door|window)_(\d+)$/.exec(name);
  if (m) {
    const o = layout.openings[Number(m[2])];
    const s = o.sigma || {};
    return `${m[1] === 'door' ? 'Door' : 'Window'} on wall ${o.wall + 1}: offset ${pm(o.offset, s.offset)}, ` +
           `width ${pm(o.width, s.width)}, bottom ${pm(o.bottom, s.bottom)}, top ${pm(o.top, s.top)}`;
  }
  m = /^mopboard_(\d+)$/.exec(name);
  if (m) return `Mopboard of wall ${Number(m[1]) + 1}: height ${cm(layout.mopboard_height)}`;
  if (name === 'floor') return `Floor: area ${(layout.area / 1e4).toFixed(2)} m², perimeter ${cm(layout.perimeter)}`;
  if (name === 'ceiling') return `Ceiling: height ${pm(layout.ceiling_height, layout.ceiling_sigma)}`;
  return name;
}

// The model's frame (glTF, metres, +Y up) from the survey's GCS (cm, +z up): (x, y, z) cm is
// (x / 100, z / 100, -y / 100) m (docs/formats.md, "house.glb").
function modelPoint(p, heightM) { return new THREE.Vector3(p[0] / 100, heightM, -p[1] / 100); }

function segmentDistance(p, a, b) {
  const dx = b[0] - a[0], dy = b[1] - a[1];
  const t = Math.max(0, Math.min(1, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / (dx * dx + dy * dy || 1)));
  return Math.hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy);
}

function segmentsCross(a, b, c, d) {
  const side = (p, q, r) => Math.sign((q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]));
  return side(a, b, c) * side(a, b, d) < 0 && side(c, d, a) * side(c, d, b) < 0;
}

// The floor polygon (counter-clockwise, cm) moved `d` cm in from every wall: each corner where its
// two walls' inward-shifted lines meet. Null when that loop is not the room's shape any more (a
// passage narrower than 2d, an edge turned round, the loop crossing itself).
function insetLoop(corners, d) {
  const n = corners.length;
  const dir = (k) => {
    const a = corners[k], b = corners[(k + 1) % n];
    const l = Math.hypot(b[0] - a[0], b[1] - a[1]);
    return [(b[0] - a[0]) / l, (b[1] - a[1]) / l];
  };
  const loop = [];
  for (let k = 0; k < n; ++k) {
    const u = dir((k + n - 1) % n), v = dir(k);  // the walls into and out of corner k
    const nu = [-u[1], u[0]], nv = [-v[1], v[0]];  // their inward normals (left of a counter-clockwise walk)
    const cross = u[0] * v[1] - u[1] * v[0];
    const c = corners[k];
    if (Math.abs(cross) < 1e-6) { loop.push([c[0] + d * nv[0], c[1] + d * nv[1]]); continue; }
    // c + d nu + s u = c + d nv + t v  ->  s = d ((nv - nu) x v) / (u x v)
    const w = [d * (nv[0] - nu[0]), d * (nv[1] - nu[1])];
    const s = (w[0] * v[1] - w[1] * v[0]) / cross;
    loop.push([c[0] + d * nu[0] + s * u[0], c[1] + d * nu[1] + s * u[1]]);
  }
  for (let k = 0; k < n; ++k) {
    const a = loop[k], b = loop[(k + 1) % n], v = dir(k);
    if ((b[0] - a[0]) * v[0] + (b[1] - a[1]) * v[1] <= 0) return null;  // the edge turned round
    for (let j = 0; j < n; ++j) {
      if (segmentDistance(a, corners[j], corners[(j + 1) % n]) < 0.99 * d) return null;  // too near a wall
      if (j !== k && segmentsCross(a, b, loop[j], loop[(j + 1) % n])) return null;
    }
  }
  return loop;
}

// The turn that puts wall 0 square to the screen: its direction modulo 90 degrees, in [-45, 45)
// (as report::FloorplanTurnRad turns floorplan.svg).
function planTurn(corners) {
  if (corners.length < 2) return 0;
  const quarter = Math.PI / 2;
  const a = Math.atan2(corners[1][1] - corners[0][1], corners[1][0] - corners[0][0]);
  return a - quarter * Math.floor((a + quarter / 2) / quarter);
}

// How far a ray from p along the unit vector u runs before it meets a wall (cm; Infinity if none).
function rayToWall(corners, p, u) {
  let best = Infinity;
  for (let k = 0; k < corners.length; ++k) {
    const a = corners[k], b = corners[(k + 1) % corners.length];
    const e = [b[0] - a[0], b[1] - a[1]], w = [a[0] - p[0], a[1] - p[1]];
    const den = u[0] * e[1] - u[1] * e[0];
    if (Math.abs(den) < 1e-9) continue;
    const t = (w[0] * e[1] - w[1] * e[0]) / den;      // along the ray
    const s = (w[0] * u[1] - w[1] * u[0]) / den;      // along the wall
    if (t > 1e-6 && s >= 0 && s <= 1) best = Math.min(best, t);
  }
  return best;
}

// Where to look from p walking along dir: of the directions 10 to 110 degrees to the left of the
// way (into the room; the loop runs counter-clockwise), the one that sees farthest across the room,
// so that the view takes in the room rather than the nearest wall.
function gaze(corners, p, dir) {
  let best = null, far = -1;
  for (let deg = 10; deg <= 110; deg += 10) {
    const a = (deg * Math.PI) / 180;
    const u = [dir[0] * Math.cos(a) - dir[1] * Math.sin(a), dir[0] * Math.sin(a) + dir[1] * Math.cos(a)];
    const d = rayToWall(corners, p, u);
    if (d > far + 1) { far = d; best = u; }
  }
  return best;
}

// The walk-around path: the floor polygon inset as far as the room allows, up to 80 cm from the
// walls, so that the walk stays inside the room whatever its shape.
function walkLoop(corners) {
  if (corners.length < 3) return null;
  for (const d of [80, 60, 45, 30, 20, 12]) {
    const loop = insetLoop(corners, d);
    if (loop) return { loop, inset: d };
  }
  return null;
}

// Labels over doors and windows: small sprites drawn from a canvas, the text on the part's colour.
function label(text, background, color) {
  const canvas = document.createElement('canvas');
  canvas.width = 256;
  canvas.height = 64;
  const g = canvas.getContext('2d');
  g.fillStyle = background;
  g.fillRect(0, 0, 256, 64);
  g.fillStyle = color;
  g.font = 'bold 40px sans-serif';
  g.textAlign = 'center';
  g.textBaseline = 'middle';
  g.fillText(text, 128, 32);
  const texture = new THREE.CanvasTexture(canvas);
  texture.colorSpace = THREE.SRGBColorSpace;  // the canvas' colours as drawn, not washed out
  const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: texture, depthTest: false }));
  sprite.scale.set(1.0, 0.25, 1);
  sprite.renderOrder = 10;
  return sprite;
}

function start() {
  const host = document.getElementById('view3d');
  const layout = JSON.parse(document.getElementById('omnihouse-layout').textContent);
  const glb = base64ToArrayBuffer(document.getElementById('omnihouse-glb').textContent);
  const info = document.getElementById('view3d-info');

  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setSize(host.clientWidth, host.clientHeight);
  host.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xf2f2f2);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x888888, 2.2));
  const sun = new THREE.DirectionalLight(0xffffff, 1.2);
  sun.position.set(3, 6, 2);
  scene.add(sun);
  const camera = new THREE.PerspectiveCamera(50, host.clientWidth / host.clientHeight, 0.05, 200);
  // The top view looks through a narrow lens from far up, so that walls read as lines, as on a plan.
  function lens(fov_deg) {
    camera.fov = fov_deg;
    camera.updateProjectionMatrix();
  }
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.enableDamping = false;

  const state = { model: null, ceiling: null, parts: [], box: null, walking: false, walked: 0, look: null, last: 0 };
  const walk = walkLoop(layout.corners);
  const walkLength = walk ? walk.loop.reduce((sum, p, k, l) => {
    const q = l[(k + 1) % l.length];
    return sum + Math.hypot(q[0] - p[0], q[1] - p[1]);
  }, 0) : 0;
  // The point `s` cm along the walk from its start (inset corner 0), and the unit direction there.
  function walkAt(s) {
    const l = walk.loop;
    s = ((s % walkLength) + walkLength) % walkLength;
    for (let k = 0; ; k = (k + 1) % l.length) {
      const p = l[k], q = l[(k + 1) % l.length];
      const len = Math.hypot(q[0] - p[0], q[1] - p[1]);
      if (s <= len || k === l.length - 1) {
        const t = Math.min(1, s / len);
        return { at: [p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])], dir: [(q[0] - p[0]) / len, (q[1] - p[1]) / len] };
      }
      s -= len;
    }
  }
  const ready = new Promise((resolve, reject) => {
    new GLTFLoader().parse(glb, '', (gltf) => {
      state.model = gltf.scene;
      scene.add(gltf.scene);
      gltf.scene.traverse((o) => {
        if (!o.isMesh) return;
        const name = o.name || (o.parent && o.parent.name) || '';
        o.userData.part = name;
        state.parts.push(o);
        if (name === 'ceiling') state.ceiling = o;
        const m = /^(door|window)_(\d+)$/.exec(name);
        if (m) {
          o.geometry.computeBoundingBox();
          const c = o.geometry.boundingBox.getCenter(new THREE.Vector3());
          // Numbered among its own kind ("door 1", "window 1"), not among all openings.
          const nth = layout.openings.slice(0, Number(m[2])).filter((p) => p.type === m[1]).length + 1;
          const sprite = m[1] === 'door' ? label(`door ${nth}`, '#1b6e1b', '#ffffff') : label(`window ${nth}`, '#e0b400', '#222222');
          sprite.position.copy(c).add(new THREE.Vector3(0, 0.25, 0));
          o.parent.add(sprite);
        }
      });
      state.box = new THREE.Box3().setFromObject(gltf.scene);
      perspectiveView();
      resolve(state);
    }, reject);
  });

  function center() { return state.box.getCenter(new THREE.Vector3()); }
  function size() { return state.box.getSize(new THREE.Vector3()); }
  function perspectiveView() {
    state.walking = false;
    lens(50);
    const c = center(), s = size();
    // From about 60 degrees up, so that the near walls hide little of the floor behind them.
    camera.position.set(c.x + s.x * 0.45, c.y + Math.max(s.x, s.z) * 1.2, c.z + s.z * 0.7);
    controls.target.copy(c);
    controls.update();
  }
  function topView() {
    state.walking = false;
    const c = center(), s = size();
    if (state.ceiling) state.ceiling.visible = false;
    lens(15);
    // High enough that the walls' tops fill the view with a margin (x across the screen, z up it).
    const t = Math.tan(THREE.MathUtils.degToRad(camera.fov) / 2);
    const d = 1.15 * Math.max(s.z / 2 / t, s.x / 2 / (t * camera.aspect));
    // Turned as floorplan.svg is (wall 0 square to the screen): the screen's up is the GCS direction
    // turn + 90 degrees, which a camera a hair off the vertical, on the other side, gives.
    const turn = planTurn(layout.corners);
    camera.position.set(c.x + 0.001 * Math.sin(turn), state.box.max.y + d, c.z + 0.001 * Math.cos(turn));
    controls.target.copy(c);
    controls.update();
  }
  function walkView() {
    if (!walk) return;
    state.walking = true;
    state.walked = 0;
    state.look = null;
    state.last = performance.now();
    if (state.ceiling) state.ceiling.visible = true;  // inside a room, as one sees it
    lens(55);
  }
  function toggleCeiling() {
    if (state.ceiling) state.ceiling.visible = !state.ceiling.visible;
  }
  document.getElementById('btn-perspective').addEventListener('click', perspectiveView);
  document.getElementById('btn-top').addEventListener('click', topView);
  document.getElementById('btn-walk').addEventListener('click', walkView);
  document.getElementById('btn-ceiling').addEventListener('click', toggleCeiling);

  // Dragging or zooming takes over from the walk (a click, to read a part's dimensions, does not).
  let pressedAt = null;
  renderer.domElement.addEventListener('pointerdown', (e) => { pressedAt = [e.clientX, e.clientY]; });
  renderer.domElement.addEventListener('pointerup', () => { pressedAt = null; });
  renderer.domElement.addEventListener('pointermove', (e) => {
    if (pressedAt && Math.hypot(e.clientX - pressedAt[0], e.clientY - pressedAt[1]) > 4) state.walking = false;
  });
  renderer.domElement.addEventListener('wheel', () => { state.walking = false; }, { passive: true });

  const raycaster = new THREE.Raycaster();
  renderer.domElement.addEventListener('click', (event) => {
    const r = renderer.domElement.getBoundingClientRect();
    const p = new THREE.Vector2(((event.clientX - r.left) / r.width) * 2 - 1, -((event.clientY - r.top) / r.height) * 2 + 1);
    raycaster.setFromCamera(p, camera);
    const hit = raycaster.intersectObjects(state.parts.filter((o) => o.visible), false)[0];
    info.textContent = hit ? describe(hit.object.userData.part, layout) : 'Click a wall, a door or a window to see its dimensions.';
  });

  function frame() {
    if (state.walking && state.box) {
      // Round the room along the walk loop at eye height and 40 cm/s, looking across the room.
      const now = performance.now();
      const dt = Math.min(0.1, (now - state.last) / 1000);
      state.walked += 40 * dt;
      state.last = now;
      const { at, dir } = walkAt(state.walked);
      const want = gaze(layout.corners, at, dir);
      if (!state.look) state.look = want;
      const f = 1 - Math.exp(-dt / 1.5);  // the gaze turns smoothly, with a 1.5 s lag
      const look = [state.look[0] + f * (want[0] - state.look[0]), state.look[1] + f * (want[1] - state.look[1])];
      const l = Math.hypot(look[0], look[1]) || 1;
      state.look = [look[0] / l, look[1] / l];
      camera.position.copy(modelPoint(at, 1.6));
      controls.target.copy(modelPoint([at[0] + 300 * state.look[0], at[1] + 300 * state.look[1]], 1.4));
    }
    controls.update();
    renderer.render(scene, camera);
    requestAnimationFrame(frame);
  }
  requestAnimationFrame(frame);
  window.addEventListener('resize', () => {
    camera.aspect = host.clientWidth / host.clientHeight;
    camera.updateProjectionMatrix();
    renderer.setSize(host.clientWidth, host.clientHeight);
  });

  // For tests and for people poking at the page from the console.
  window.omnihouseViewer = {
    ready,
    counts() {
      const n = { wall: 0, door: 0, window: 0, mopboard: 0, floor: 0, ceiling: 0 };
      for (const o of state.parts) {
        const kind = o.userData.part.split('_')[0];
        if (kind in n) n[kind] += 1;
      }
      return n;
    },
    ceilingVisible() { return state.ceiling ? state.ceiling.visible : null; },
    // The walk-around loop in the survey's GCS (cm) and how far in from the walls it runs.
    walkLoop() { return walk; },
    walking() { return state.walking; },
    // The camera's position in the survey's GCS (cm): [x, y, height].
    cameraPosition() { return [camera.position.x * 100, -camera.position.z * 100, camera.position.y * 100]; },
    // Where a part's centre (e.g. 'wall_2') is in the current view, in page pixels (for clicking
    // on it), or null when there is no such part or the centre is behind the camera or off-screen.
    screenPoint(part) {
      const o = state.parts.find((p) => p.userData.part === part);
      if (!o) return null;
      camera.updateMatrixWorld();
      const p = new THREE.Box3().setFromObject(o).getCenter(new THREE.Vector3()).project(camera);
      if (p.z > 1 || Math.abs(p.x) > 1 || Math.abs(p.y) > 1) return null;
      const r = renderer.domElement.getBoundingClientRect();
      return { x: r.left + ((p.x + 1) / 2) * r.width, y: r.top + ((1 - p.y) / 2) * r.height };
    },
  };
}

if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', start);
else start();
