// The report's interactive 3-D view: the model mesh and the contact points, orbit with the
// mouse. Bundled with three.js by esbuild into one classic script (host/CMakeLists.txt) and
// written into report.html, so the page needs no network and no server.
//
// Input: the JSON in <script id="model-data" type="application/json">:
//   {"vertices": [x, y, z, ...] (mm), "faces": [i, j, k, ...], "points": [x, y, z, ...] (mm)}
// Output: <p id="view-status" data-pixels="N">: how many pixels of the canvas the first
// frame drew (the report's browser test reads it).
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

function start() {
  const status = document.getElementById('view-status');
  const canvas = document.getElementById('view');
  let data;
  try {
    data = JSON.parse(document.getElementById('model-data').textContent);
  } catch (e) {
    status.textContent = `3-D view: no model data (${e.message})`;
    return;
  }
  let renderer;
  try {
    renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  } catch (e) {
    status.textContent = `3-D view: this browser has no WebGL (${e.message})`;
    status.dataset.pixels = '0';
    return;
  }
  const background = new THREE.Color(0xf4f4f4);
  renderer.setClearColor(background);
  const scene = new THREE.Scene();
  const group = new THREE.Group();
  scene.add(group);

  let triangles = 0;
  if (data.vertices && data.vertices.length > 0) {
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.Float32BufferAttribute(data.vertices, 3));
    geometry.setIndex(data.faces);
    geometry.computeVertexNormals();
    triangles = data.faces.length / 3;
    const mesh = new THREE.Mesh(geometry, new THREE.MeshStandardMaterial({
      color: 0x4a90c2, roughness: 0.6, metalness: 0.0, transparent: true, opacity: 0.85,
      side: THREE.DoubleSide,
    }));
    group.add(mesh);
  }
  const points = data.points ? data.points.length / 3 : 0;
  if (points > 0) {
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.Float32BufferAttribute(data.points, 3));
    group.add(new THREE.Points(geometry, new THREE.PointsMaterial({ color: 0xc0392b, size: 1.5 })));
  }
  // Frame the object: centre it, camera at 2.2 bounding radii, looking from the side and above.
  const box = new THREE.Box3().setFromObject(group);
  const centre = box.getCenter(new THREE.Vector3());
  const radius = Math.max(box.getSize(new THREE.Vector3()).length() / 2, 1);
  group.position.sub(centre);
  const camera = new THREE.PerspectiveCamera(40, canvas.clientWidth / canvas.clientHeight, radius / 100, radius * 20);
  camera.up.set(0, 0, 1);  // z up, as the robot's world
  // Far enough that the bounding sphere fits the vertical field of view.
  const distance = 1.15 * radius / Math.sin((camera.fov * Math.PI) / 360);
  camera.position.set(1, -1, 0.6).normalize().multiplyScalar(distance);
  camera.lookAt(0, 0, 0);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x445566, 2.0));
  const sun = new THREE.DirectionalLight(0xffffff, 1.5);
  sun.position.set(radius, -radius, 2 * radius);
  scene.add(sun);
  const controls = new OrbitControls(camera, canvas);

  function resize() {
    const w = canvas.clientWidth, h = canvas.clientHeight;
    renderer.setSize(w, h, false);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  }
  resize();
  window.addEventListener('resize', resize);
  // The first frame, and what it drew: every pixel that differs from a frame of the
  // background alone (colour management makes the clear colour's pixels hard to predict).
  const gl = renderer.getContext();
  const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
  const read = () => {
    const pixels = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
    return pixels;
  };
  group.visible = false;
  renderer.render(scene, camera);
  const empty = read();
  group.visible = true;
  renderer.render(scene, camera);
  const frame = read();
  let drawn = 0;
  for (let i = 0; i < frame.length; i += 4) {
    if (Math.abs(frame[i] - empty[i]) + Math.abs(frame[i + 1] - empty[i + 1]) +
        Math.abs(frame[i + 2] - empty[i + 2]) > 24) ++drawn;
  }
  status.dataset.pixels = String(drawn);
  status.textContent = `3-D view: ${triangles} triangles, ${points} contact points; drag to turn, ` +
    `scroll to zoom (first frame: ${drawn} of ${w * h} pixels drawn)`;

  controls.addEventListener('change', () => renderer.render(scene, camera));
}

if (document.readyState === 'loading') {
  document.addEventListener('DOMContentLoaded', start);
} else {
  start();
}
