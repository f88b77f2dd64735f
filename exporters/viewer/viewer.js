// The aerial_lift viewer's script: loads data/manifest.json, streams the point tiles in order of
// their nearness to the camera, draws a prefix of each tile within the point budget (a tile's
// points are shuffled, so a prefix is a uniform sample: the level of detail), and shows the
// buildings, footprints, base layer and survey cameras. window.alViewer reports what is drawn (for
// the tests and for measuring frame rate and load time).
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';

const $ = (id) => document.getElementById(id);
const started = performance.now();
const stats = { ready: false, error: null, pointsTotal: 0, pointsLoaded: 0, pointsDrawn: 0, tilesTotal: 0,
                tilesLoaded: 0, buildings: 0, fps: 0, frames: 0, colorMode: 'class', rawLabels: false, loadMs: null,
                selected: null };

const renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
renderer.setSize(window.innerWidth, window.innerHeight);
$('scene').appendChild(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0x1d2127);
const camera = new THREE.PerspectiveCamera(50, window.innerWidth / window.innerHeight, 0.5, 20000);
camera.up.set(0, 0, 1);
const controls = new OrbitControls(camera, renderer.domElement);
scene.add(new THREE.HemisphereLight(0xffffff, 0x444444, 2.2));
const sun = new THREE.DirectionalLight(0xffffff, 1.6);
sun.position.set(0.4, -0.6, 1.0);
scene.add(sun);

const layers = { points: new THREE.Group(), buildings: new THREE.Group(), footprints: new THREE.Group(), cameras: new THREE.Group(),
                 base: new THREE.Group() };
for (const group of Object.values(layers)) scene.add(group);

let manifest = null;
let inventory = {};
const tiles = [];          // {entry, state: 'waiting'|'loading'|'loaded', points, ids, rgb, classes, raw, confidence, geometry}
let classColors = new Map();
const material = new THREE.PointsMaterial({ size: 2, sizeAttenuation: false, vertexColors: true });

function hashColor(id) {
  if (id === 0) return [90, 90, 90];
  let h = Math.imul(id ^ 0x9e3779b9, 0x85ebca6b);
  h ^= h >>> 13; h = Math.imul(h, 0xc2b2ae35); h ^= h >>> 16;
  const c = new THREE.Color().setHSL(((h >>> 0) % 360) / 360, 0.75, 0.55);
  return [c.r * 255, c.g * 255, c.b * 255];
}

// A perceptual ramp (blue - green - yellow - red) for height and confidence, t in [0, 1].
function ramp(t) {
  const stops = [[48, 18, 130], [33, 145, 140], [120, 200, 60], [253, 231, 37], [220, 50, 30]];
  const x = Math.min(Math.max(t, 0), 1) * (stops.length - 1);
  const i = Math.min(Math.floor(x), stops.length - 2), f = x - i;
  return stops[i].map((v, k) => v + (stops[i + 1][k] - v) * f);
}

function colorTile(tile) {
  const n = tile.entry.count, out = tile.colors, mode = stats.colorMode;
  const zMin = manifest.bounds.min[2], zSpan = Math.max(manifest.bounds.max[2] - zMin, 1e-6);
  const labels = stats.rawLabels && tile.raw ? tile.raw : tile.classes;
  for (let i = 0; i < n; ++i) {
    let c;
    if (mode === 'rgb') { out[3 * i] = tile.rgb[3 * i]; out[3 * i + 1] = tile.rgb[3 * i + 1]; out[3 * i + 2] = tile.rgb[3 * i + 2]; continue; }
    if (mode === 'class') c = classColors.get(labels[i]) || [255, 0, 255];
    else if (mode === 'building') c = hashColor(tile.ids[i]);
    else if (mode === 'confidence') c = ramp(tile.confidence[i] / 255);
    else c = ramp((tile.points[3 * i + 2] - zMin) / zSpan);
    out[3 * i] = c[0]; out[3 * i + 1] = c[1]; out[3 * i + 2] = c[2];
  }
  tile.geometry.attributes.color.needsUpdate = true;
  redraw();
}

function recolorAll() {
  for (const tile of tiles) if (tile.state === 'loaded') colorTile(tile);
  updateLegend();
}

function updateLegend() {
  const legend = $('legend');
  legend.innerHTML = '';
  if (stats.colorMode !== 'class') return;
  for (const c of manifest.classes) {
    if (c.id === 0) continue;
    const row = document.createElement('div');
    row.innerHTML = `<span style="background: rgb(${c.color.join(',')})"></span>${c.name}`;
    legend.appendChild(row);
  }
}

async function loadTile(tile) {
  tile.state = 'loading';
  const response = await fetch('data/' + tile.entry.file);
  if (!response.ok) throw new Error(`${tile.entry.file}: HTTP ${response.status}`);
  const buffer = await response.arrayBuffer();
  const n = tile.entry.count;
  let offset = 0;
  const take = (Type, length) => { const view = new Type(buffer, offset, length); offset += length * Type.BYTES_PER_ELEMENT; return view; };
  tile.points = take(Float32Array, 3 * n);
  tile.ids = take(Uint32Array, n);
  tile.rgb = take(Uint8Array, 3 * n);
  tile.classes = take(Uint8Array, n);
  tile.raw = manifest.points.raw_classes ? take(Uint8Array, n) : null;
  tile.confidence = take(Uint8Array, n);
  if (offset !== buffer.byteLength) throw new Error(`${tile.entry.file}: ${buffer.byteLength} bytes, ${offset} expected`);
  tile.colors = new Uint8Array(3 * n);
  tile.geometry = new THREE.BufferGeometry();
  tile.geometry.setAttribute('position', new THREE.BufferAttribute(tile.points, 3));
  tile.geometry.setAttribute('color', new THREE.BufferAttribute(tile.colors, 3, true));
  tile.geometry.setDrawRange(0, 0);
  tile.geometry.boundingBox = tile.box.clone();
  tile.geometry.boundingSphere = tile.geometry.boundingBox.getBoundingSphere(new THREE.Sphere());
  colorTile(tile);
  const points = new THREE.Points(tile.geometry, material);
  points.frustumCulled = true;
  layers.points.add(points);
  tile.state = 'loaded';
  stats.tilesLoaded += 1;
  stats.pointsLoaded += n;
  budgetDirty = true;
  redraw();
}

// Nearer tiles first; a tile's weight is its point count over its squared distance to the camera.
function tileWeight(tile) {
  const distance = Math.max(tile.box.distanceToPoint(camera.position), 1);
  return tile.entry.count / (distance * distance);
}

let loading = 0;
function loadNextTiles() {
  const waiting = tiles.filter((t) => t.state === 'waiting').sort((a, b) => tileWeight(b) - tileWeight(a));
  while (loading < 4 && waiting.length > 0) {
    const tile = waiting.shift();
    loading += 1;
    loadTile(tile).catch(fail).finally(() => { loading -= 1; loadNextTiles(); });
  }
}

// Shares the point budget among the loaded tiles by weight (a tile never draws more than it has).
let budgetDirty = true;
function applyBudget() {
  const loaded = tiles.filter((t) => t.state === 'loaded');
  const draw = new Map(loaded.map((t) => [t, 0]));
  let remaining = Math.min(Number($('budget').value), drawLimit);
  let open = loaded.map((t) => ({ tile: t, weight: tileWeight(t) }));
  while (remaining > 0 && open.length > 0) {
    const total = open.reduce((sum, o) => sum + o.weight, 0);
    let given = 0;
    for (const o of open) {
      const share = Math.max(1, Math.floor(remaining * o.weight / total));
      const take = Math.min(share, o.tile.entry.count - draw.get(o.tile), remaining - given);
      draw.set(o.tile, draw.get(o.tile) + take);
      given += take;
    }
    open = open.filter((o) => draw.get(o.tile) < o.tile.entry.count);
    if (given === 0) break;
    remaining -= given;
  }
  let drawn = 0;
  for (const t of loaded) {
    t.geometry.setDrawRange(0, draw.get(t));
    drawn += draw.get(t);
  }
  stats.pointsDrawn = drawn;
  budgetDirty = false;
}

async function loadBuildings() {
  if (!manifest.buildings) return;
  const gltf = await new GLTFLoader().loadAsync('data/' + manifest.buildings.mesh);
  gltf.scene.rotation.x = Math.PI / 2;  // glTF's y-up back to the data's z-up
  layers.buildings.add(gltf.scene);
  gltf.scene.traverse((o) => { if (o.isMesh) o.material = o.material.clone(); });
  stats.buildings = manifest.buildings.count;
  redraw();
}

async function loadFootprints() {
  const footprints = await (await fetch('data/' + manifest.footprints)).json();
  const material = new THREE.LineBasicMaterial({ color: 0xffd24a });
  for (const footprint of footprints) {
    for (const ring of footprint.rings) {
      const points = ring.map((p) => new THREE.Vector3(p[0], p[1], p[2] + 0.2));
      const line = new THREE.LineLoop(new THREE.BufferGeometry().setFromPoints(points), material);
      layers.footprints.add(line);
    }
  }
  redraw();
}

// A frustum per photo, its depth a fiftieth of the scene's extent.
function drawCameras() {
  const size = new THREE.Vector3(...manifest.bounds.max).sub(new THREE.Vector3(...manifest.bounds.min));
  const depth = Math.max(size.x, size.y) / 50;
  const vertices = [];
  for (const c of manifest.cameras) {
    const center = new THREE.Vector3(...c.center);
    const corner = (u, v) => new THREE.Vector3(...c.ahead).multiplyScalar(depth)
      .addScaledVector(new THREE.Vector3(...c.right), depth * (u - c.width / 2) / c.fx)
      .addScaledVector(new THREE.Vector3(...c.down), depth * (v - c.height / 2) / c.fy).add(center);
    const corners = [corner(0, 0), corner(c.width, 0), corner(c.width, c.height), corner(0, c.height)];
    for (let k = 0; k < 4; ++k) vertices.push(center, corners[k], corners[k], corners[(k + 1) % 4]);
  }
  if (vertices.length === 0) return;
  const geometry = new THREE.BufferGeometry().setFromPoints(vertices);
  layers.cameras.add(new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ color: 0x6fc3ff })));
}

function drawBaseLayer() {
  const min = manifest.bounds.min, max = manifest.bounds.max;
  const size = Math.max(max[0] - min[0], max[1] - min[1]) * 1.1;
  const grid = new THREE.GridHelper(size, 20, 0x556070, 0x38404a);
  grid.rotation.x = Math.PI / 2;
  grid.position.set((min[0] + max[0]) / 2, (min[1] + max[1]) / 2, min[2]);
  scene.add(grid);
  // The points seen from above (data/ground.png) on a plane just under the lowest point.
  const base = manifest.base_layer;
  if (!base) return;
  new THREE.TextureLoader().load('data/' + base.image, (texture) => {
    texture.colorSpace = THREE.SRGBColorSpace;
    const width = base.max[0] - base.min[0], height = base.max[1] - base.min[1];
    const plane = new THREE.Mesh(new THREE.PlaneGeometry(width, height),
                                 new THREE.MeshBasicMaterial({ map: texture, transparent: true, depthWrite: false }));
    plane.position.set(base.min[0] + width / 2, base.min[1] + height / 2, base.z - 0.05);
    layers.base.add(plane);
    redraw();
  }, undefined, fail);
}

function frameScene() {
  const min = new THREE.Vector3(...manifest.bounds.min), max = new THREE.Vector3(...manifest.bounds.max);
  const center = min.clone().add(max).multiplyScalar(0.5);
  const extent = Math.max(max.x - min.x, max.y - min.y, 10);
  controls.target.copy(center);
  camera.position.set(center.x + 0.35 * extent, center.y - 0.75 * extent, center.z + 0.65 * extent);
  camera.far = extent * 20;
  camera.updateProjectionMatrix();
  controls.update();
}

function buildingOf(object) {
  for (let o = object; o; o = o.parent) {
    const match = /^building_(\d+)$/.exec(o.name || '');
    if (match) return { id: Number(match[1]), object: o };
  }
  return null;
}

let highlighted = null;
function select(id, object) {
  if (highlighted) highlighted.traverse((o) => { if (o.isMesh) o.material.emissive.setHex(0x000000); });
  highlighted = object;
  if (object) object.traverse((o) => { if (o.isMesh) o.material.emissive.setHex(0x2a4a8a); });
  redraw();
  const row = inventory[String(id)];
  stats.selected = row ? id : null;
  if (!row) { $('info').style.display = 'none'; return; }
  $('info-title').textContent = `Building ${id}`;
  $('info-table').innerHTML = '';
  for (const [key, value] of Object.entries(row)) {
    const tr = document.createElement('tr');
    const digits = /_lat$|_lon$/.test(key) ? 7 : 2;
    const text = value === null ? '—' : (typeof value === 'number' && !Number.isInteger(value) ? value.toFixed(digits) : String(value));
    tr.innerHTML = `<td>${key}</td><td></td>`;
    tr.children[1].textContent = text;
    tr.dataset.attribute = key;
    $('info-table').appendChild(tr);
  }
  $('info').style.display = 'block';
}

const raycaster = new THREE.Raycaster();
let pressed = null;
renderer.domElement.addEventListener('pointerdown', (e) => { pressed = [e.clientX, e.clientY]; });
renderer.domElement.addEventListener('pointerup', (e) => {
  if (!pressed || Math.hypot(e.clientX - pressed[0], e.clientY - pressed[1]) > 4) return;  // a drag, not a click
  const pointer = new THREE.Vector2((e.clientX / window.innerWidth) * 2 - 1, -(e.clientY / window.innerHeight) * 2 + 1);
  raycaster.setFromCamera(pointer, camera);
  const hit = layers.buildings.visible ? raycaster.intersectObject(layers.buildings, true)[0] : null;
  const building = hit ? buildingOf(hit.object) : null;
  select(building ? building.id : null, building ? building.object : null);
});
$('close').addEventListener('click', () => select(null, null));

function fail(error) {
  stats.error = String(error && error.message || error);
  $('status').textContent = 'error: ' + stats.error;
  console.error(error);
}

function updateStatus() {
  const fmt = (n) => n.toLocaleString('en-US');
  $('status').textContent = `${fmt(stats.pointsDrawn)} of ${fmt(stats.pointsTotal)} points drawn · ` +
    `${stats.tilesLoaded}/${stats.tilesTotal} tiles · ${stats.buildings} buildings · ${stats.fps.toFixed(0)} fps`;
  $('budget-value').textContent = fmt(Number($('budget').value));
}

// The scene is drawn only when something changed. While the camera moves, the number of points
// drawn adapts so that a frame takes about 1/30 s (at least 50 000 points); once it stops, one frame
// draws the whole budget.
let needsRender = true, moving = false, lastFrame = null;
let drawLimit = Infinity;
const frameTimes = [];
let cameraChanged = true;
controls.addEventListener('change', () => { cameraChanged = true; });
const kFrameMs = 1000 / 30, kMinimumDrawn = 50000;
function redraw() { needsRender = true; }

function adapt(now, cameraMoved) {
  if (!$('adaptive').checked) { drawLimit = Infinity; return; }
  if (cameraMoved && moving && lastFrame !== null) {
    const frameMs = now - lastFrame;
    const current = Math.min(stats.pointsDrawn || kMinimumDrawn, drawLimit);
    if (frameMs > 1000 / 24) drawLimit = Math.max(kMinimumDrawn, Math.floor(current * kFrameMs / frameMs));
    else if (frameMs < 1000 / 45 && drawLimit !== Infinity) drawLimit = Math.ceil(drawLimit * 1.3);
    budgetDirty = true;
  } else if (!cameraMoved && moving && drawLimit !== Infinity) {
    drawLimit = Infinity;  // still again: the whole budget
    budgetDirty = true;
    needsRender = true;
  }
  moving = cameraMoved;
}

function animate(now) {
  requestAnimationFrame(animate);
  controls.update();
  const cameraMoved = cameraChanged;
  cameraChanged = false;
  if (cameraMoved) { budgetDirty = true; needsRender = true; }
  adapt(now, cameraMoved);
  if (!needsRender) { lastFrame = null; return; }
  if (budgetDirty && manifest) applyBudget();
  renderer.render(scene, camera);
  needsRender = false;
  lastFrame = now;
  stats.frames += 1;
  frameTimes.push(now);
  while (frameTimes.length > 0 && now - frameTimes[0] > 1000) frameTimes.shift();
  stats.fps = frameTimes.length;
  stats.drawLimit = drawLimit === Infinity ? null : drawLimit;
  if (stats.frames % 10 === 0) updateStatus();
  if (!stats.ready && manifest && stats.tilesLoaded === stats.tilesTotal && stats.buildingsLoaded) {
    stats.ready = true;
    stats.loadMs = performance.now() - started;
    updateStatus();
  }
}

function bindControls() {
  $('color-mode').addEventListener('change', (e) => { stats.colorMode = e.target.value; recolorAll(); });
  $('raw-labels').addEventListener('change', (e) => { stats.rawLabels = e.target.checked; recolorAll(); });
  $('budget').addEventListener('input', () => { budgetDirty = true; redraw(); updateStatus(); });
  $('point-size').addEventListener('input', (e) => { material.size = Number(e.target.value); redraw(); });
  $('adaptive').addEventListener('change', () => { drawLimit = Infinity; budgetDirty = true; redraw(); });
  for (const name of Object.keys(layers))
    $('show-' + name).addEventListener('change', (e) => { layers[name].visible = e.target.checked; redraw(); });
  window.addEventListener('resize', () => {
    camera.aspect = window.innerWidth / window.innerHeight;
    camera.updateProjectionMatrix();
    renderer.setSize(window.innerWidth, window.innerHeight);
    redraw();
  });
}

// For the tests and for measurements: where a building's roof centre is on the screen.
function buildingScreenPosition(id) {
  let target = null;
  layers.buildings.traverse((o) => { const b = buildingOf(o); if (!target && b && b.id === id) target = b.object; });
  if (!target) return null;
  const box = new THREE.Box3().setFromObject(target);
  const top = new THREE.Vector3((box.min.x + box.max.x) / 2, (box.min.y + box.max.y) / 2, box.max.z - 0.01);
  raycaster.set(new THREE.Vector3(top.x, top.y, box.max.z + 1000), new THREE.Vector3(0, 0, -1));
  const roof = raycaster.intersectObject(target, true)[0];
  const p = (roof ? roof.point : top).clone().project(camera);
  return { x: (p.x + 1) / 2 * window.innerWidth, y: (1 - p.y) / 2 * window.innerHeight };
}

window.alViewer = {
  stats,
  setColorMode(mode) { $('color-mode').value = mode; stats.colorMode = mode; recolorAll(); },
  setBudget(points) { $('budget').value = String(points); budgetDirty = true; redraw(); updateStatus(); },
  setAdaptive(on) { $('adaptive').checked = on; drawLimit = Infinity; budgetDirty = true; redraw(); },
  setRawLabels(on) { $('raw-labels').checked = on; stats.rawLabels = on; recolorAll(); },
  buildingScreenPosition,
  // Turns the camera about the vertical through its target by `angle` radians.
  orbit(angle) {
    const offset = camera.position.clone().sub(controls.target).applyAxisAngle(new THREE.Vector3(0, 0, 1), angle);
    camera.position.copy(controls.target).add(offset);
    controls.update();
  },
  largestBuilding() {
    let best = null;
    for (const [id, row] of Object.entries(inventory))
      if (best === null || row.footprint_area_m2 > inventory[best].footprint_area_m2) best = id;
    return best === null ? null : Number(best);
  },
  lookFromAbove() {
    const min = new THREE.Vector3(...manifest.bounds.min), max = new THREE.Vector3(...manifest.bounds.max);
    const center = min.clone().add(max).multiplyScalar(0.5);
    controls.target.copy(center);
    camera.position.set(center.x, center.y - 1, center.z + 1.2 * Math.max(max.x - min.x, max.y - min.y));
    controls.update();
  },
};

async function main() {
  manifest = await (await fetch('data/manifest.json')).json();
  document.title = `aerial_lift · ${manifest.title}`;
  $('title').textContent = manifest.title || 'aerial_lift';
  classColors = new Map(manifest.classes.map((c) => [c.id, c.color]));
  stats.pointsTotal = manifest.points.count;
  stats.tilesTotal = manifest.points.tiles.length;
  $('raw-toggle').hidden = !manifest.points.raw_classes;
  $('show-cameras').parentElement.hidden = manifest.cameras.length === 0;
  for (const entry of manifest.points.tiles)
    tiles.push({ entry, state: 'waiting', box: new THREE.Box3(new THREE.Vector3(...entry.min), new THREE.Vector3(...entry.max)) });
  bindControls();
  updateLegend();
  drawBaseLayer();
  drawCameras();
  frameScene();
  inventory = await (await fetch('data/' + manifest.inventory)).json();
  requestAnimationFrame(animate);
  loadNextTiles();
  await Promise.all([loadBuildings(), loadFootprints()]);
  stats.buildingsLoaded = true;
}

main().catch(fail);
