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

// Labels over doors and windows: small sprites drawn from a canvas.
function label(text, color) {
  const canvas = document.createElement('canvas');
  canvas.width = 256;
  canvas.height = 64;
  const g = canvas.getContext('2d');
  g.fillStyle = 'rgba(255,255,255,0.85)';
  g.fillRect(0, 0, 256, 64);
  g.fillStyle = color;
  g.font = 'bold 40px sans-serif';
  g.textAlign = 'center';
  g.textBaseline = 'middle';
  g.fillText(text, 128, 32);
  const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: new THREE.CanvasTexture(canvas), depthTest: false }));
  sprite.scale.set(0.8, 0.2, 1);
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

  const state = { model: null, ceiling: null, parts: [], box: null, walking: false, walkAngle: 0 };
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
          const sprite = label(`${m[1]} ${nth}`, m[1] === 'door' ? '#1b6e1b' : '#8a6d00');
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
    camera.position.set(c.x, state.box.max.y + d, c.z + 0.001);
    controls.target.copy(c);
    controls.update();
  }
  function walkView() {
    state.walking = true;
    state.walkAngle = 0;
    lens(50);
  }
  function toggleCeiling() {
    if (state.ceiling) state.ceiling.visible = !state.ceiling.visible;
  }
  document.getElementById('btn-perspective').addEventListener('click', perspectiveView);
  document.getElementById('btn-top').addEventListener('click', topView);
  document.getElementById('btn-walk').addEventListener('click', walkView);
  document.getElementById('btn-ceiling').addEventListener('click', toggleCeiling);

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
      // Round the room at eye height, looking at its centre.
      const c = center(), s = size();
      state.walkAngle += 0.004;
      camera.position.set(c.x + 0.3 * s.x * Math.cos(state.walkAngle), 1.6, c.z + 0.3 * s.z * Math.sin(state.walkAngle));
      controls.target.set(c.x, 1.2, c.z);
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
