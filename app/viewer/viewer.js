// The report's 3-D view of a run (`grove report`, app/report_viewer.cc): the grove's glTF, the
// LADAR returns coloured by what they hit, the reconstructed points beside their true positions,
// and the sensors' paths, each a layer with a checkbox.
//
// Chromium runs no ES module and allows no fetch() from a file:// page, so this file is bundled
// with three.js by esbuild into one classic script (an IIFE; app/CMakeLists.txt) that the report
// copies to viewer/grove-viewer.js, and each run's data is a classic script too,
// viewer/run-N.data.js, added to the page when its view comes into sight. It sets
//   window.groveViewerData[key] = {
//     title, glb: the glb's bytes in base64 (or null),
//     layers: [{id, label, kind: 'points' | 'path', visible, size (m), colour,
//               positions: [x, y, z, ...] (the world frame, m),
//               groups: [{label, colour}], group: [the group of each point]}]}
// The world is Z-up (x east, y north, z up); glTF and three.js are Y-up. Every layer sits under one
// group turned −90° about x, world (x, y, z) → three.js (x, z, −y). The glb is loaded as it is: its
// root node makes the same turn (a glb from before that root node, Z-up, goes under the group).
//
// A view that has loaded its glb and drawn its first frame gets data-ready="true" (the browser
// test waits for it); one that failed gets data-error and says why.

import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const kSky = 0xd6e6f2;

const kStyle = `
.grove-viewer { max-width: 72em; margin: .5em 0; }
.grove-viewer .gv-stage { position: relative; aspect-ratio: 16 / 9; background: #d6e6f2;
  border: 1px solid #ccc; }
.grove-viewer canvas { display: block; width: 100%; height: 100%; }
.grove-viewer .gv-status { position: absolute; left: .4em; bottom: .4em; margin: 0; padding: 0 .3em;
  font-size: .85em; color: #333; background: rgba(255, 255, 255, .7); }
.grove-viewer .gv-panel { columns: 2 24em; column-gap: 2em; padding: .3em .2em; font-size: .85em;
  line-height: 1.5; }
.grove-viewer .gv-panel label { display: block; cursor: pointer; break-inside: avoid; }
.grove-viewer .gv-swatch { display: inline-block; width: .8em; height: .8em; margin: 0 .3em 0 .2em;
  border: 1px solid #666; vertical-align: -.05em; }
.grove-viewer .gv-groups { margin: 0 0 .2em 1.6em; break-inside: avoid; }
.grove-viewer .gv-groups span { white-space: nowrap; margin-right: .6em; }
.grove-viewer button { font-size: .85em; margin-top: .3em; }
.grove-viewer[data-ready="true"] .gv-poster { display: none !important; }
@media print {
  .grove-viewer .gv-stage, .grove-viewer .gv-panel, .grove-viewer button { display: none !important; }
  .grove-viewer .gv-poster { display: block !important; }
}
`;

function addStyle() {
  const style = document.createElement('style');
  style.textContent = kStyle;
  document.head.appendChild(style);
}

function base64Bytes(text) {
  const binary = atob(text);
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; ++i) bytes[i] = binary.charCodeAt(i);
  return bytes.buffer;
}

// The run's data: its script added to the page, then read from the global it sets.
function loadData(element) {
  const key = element.dataset.key;
  const data = window.groveViewerData && window.groveViewerData[key];
  if (data) return Promise.resolve(data);
  return new Promise((resolve, reject) => {
    const script = document.createElement('script');
    script.src = element.dataset.src;
    script.onload = () => {
      const loaded = window.groveViewerData && window.groveViewerData[key];
      if (loaded) resolve(loaded);
      else reject(new Error(`${element.dataset.src} holds no data for ${key}`));
    };
    script.onerror = () => reject(new Error(`could not load ${element.dataset.src}`));
    document.head.appendChild(script);
  });
}

function parseGlb(base64) {
  return new Promise((resolve, reject) => {
    new GLTFLoader().parse(base64Bytes(base64), '', resolve, reject);
  });
}

// Whether a root node of the glTF turns the world −90° about x (the Y-up export).
function isYUp(gltf) {
  return gltf.scene.children.some((node) => {
    const q = node.quaternion;
    return Math.abs(q.x + Math.SQRT1_2) < 1e-3 && Math.abs(q.y) < 1e-3 && Math.abs(q.z) < 1e-3 &&
           Math.abs(q.w - Math.SQRT1_2) < 1e-3;
  });
}

function pointsObject(layer) {
  const n = layer.positions.length / 3;
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(layer.positions, 3));
  const material = new THREE.PointsMaterial({ size: layer.size || 0.03, sizeAttenuation: true });
  // Drawn a few centimetres toward the eye, so that a return is not hidden by the leaf it lies on.
  material.onBeforeCompile = (shader) => {
    shader.vertexShader = shader.vertexShader.replace('#include <project_vertex>', `#include <project_vertex>
      mvPosition.xyz -= normalize(mvPosition.xyz) * ${(0.8 * (layer.size || 0.03)).toFixed(4)};
      gl_Position = projectionMatrix * mvPosition;`);
  };
  if (layer.groups && layer.group) {
    const palette = layer.groups.map((g) => new THREE.Color(g.colour));
    const colours = new Float32Array(3 * n);
    for (let i = 0; i < n; ++i) palette[layer.group[i]].toArray(colours, 3 * i);
    geometry.setAttribute('color', new THREE.BufferAttribute(colours, 3));
    material.vertexColors = true;
  } else {
    material.color = new THREE.Color(layer.colour);
  }
  return new THREE.Points(geometry, material);
}

// A path: the line through its poses and a dot at each.
function pathObject(layer) {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(layer.positions, 3));
  const colour = new THREE.Color(layer.colour);
  const group = new THREE.Group();
  group.add(new THREE.Line(geometry, new THREE.LineBasicMaterial({ color: colour })));
  group.add(new THREE.Points(geometry, new THREE.PointsMaterial({ color: colour, size: layer.size || 0.05 })));
  return group;
}

// The box of the middle 96 % of a layer's points along each axis, so that a few far outliers (a
// reconstruction gone wrong) do not frame the view.
function robustBox(layers) {
  const axes = [[], [], []];
  for (const layer of layers) {
    for (let i = 0; i < layer.positions.length; ++i) axes[i % 3].push(layer.positions[i]);
  }
  if (axes[0].length === 0) return null;
  const lo = [], hi = [];
  for (const values of axes) {
    values.sort((a, b) => a - b);
    lo.push(values[Math.floor(0.02 * (values.length - 1))]);
    hi.push(values[Math.ceil(0.98 * (values.length - 1))]);
  }
  // world (x, y, z) → three.js (x, z, −y)
  return new THREE.Box3(new THREE.Vector3(lo[0], lo[2], -hi[1]), new THREE.Vector3(hi[0], hi[2], -lo[1]));
}

function swatch(colour) {
  const span = document.createElement('span');
  span.className = 'gv-swatch';
  span.style.background = colour;
  return span;
}

class View {
  constructor(element, data) {
    this.element = element;
    this.status = element.querySelector('.gv-status');
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(kSky);
    this.scene.add(new THREE.HemisphereLight(0xeef4ff, 0x6b5a45, 1.6));
    this.sun = new THREE.DirectionalLight(0xffffff, 2.2);
    // the scenarios' sun: from the south-east, 50° up (world (1, −1, 1.7) → three.js (1, 1.7, 1))
    this.sun.position.set(1, 1.7, 1);
    this.scene.add(this.sun);
    this.world = new THREE.Group();  // the Z-up world
    this.world.rotation.x = -Math.PI / 2;
    this.scene.add(this.world);

    // the canvas with the status line over it, and the layers' toggles below
    this.stage = document.createElement('div');
    this.stage.className = 'gv-stage';
    element.insertBefore(this.stage, element.firstChild);
    this.renderer = new THREE.WebGLRenderer({ antialias: true });
    this.renderer.setPixelRatio(window.devicePixelRatio);
    this.stage.append(this.renderer.domElement, this.status);
    this.camera = new THREE.PerspectiveCamera(40, 16 / 9, 0.05, 5000);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.addEventListener('change', () => this.render());
    new ResizeObserver(() => this.resize()).observe(this.stage);

    this.panel = document.createElement('div');
    this.panel.className = 'gv-panel';
    element.appendChild(this.panel);
    this.layers = [];
    for (const layer of data.layers) {
      const object = layer.kind === 'path' ? pathObject(layer) : pointsObject(layer);
      object.visible = layer.visible;
      this.world.add(object);
      this.addToggle(layer, object);
    }
    this.data = data;
  }

  addToggle(layer, object) {
    const label = document.createElement('label');
    const box = document.createElement('input');
    box.type = 'checkbox';
    box.checked = layer.visible;
    box.dataset.layer = layer.id;
    box.addEventListener('change', () => {
      object.visible = box.checked;
      this.render();
    });
    label.append(box, swatch(layer.groups ? layer.groups[0].colour : layer.colour), layer.label);
    this.panel.appendChild(label);
    if (layer.groups && layer.groups.length > 1) {
      const groups = document.createElement('div');
      groups.className = 'gv-groups';
      for (const g of layer.groups) {
        const span = document.createElement('span');
        span.append(swatch(g.colour), g.label);
        groups.appendChild(span);
      }
      this.panel.appendChild(groups);
    }
  }

  async loadGrove() {
    if (!this.data.glb) return null;
    const gltf = await parseGlb(this.data.glb);
    const grove = gltf.scene;
    if (isYUp(gltf)) {
      this.scene.add(grove);
    } else {
      console.info('grove viewer: a Z-up glb (made before its Y-up root node); turned with the world');
      this.world.add(grove);
    }
    const layer = { id: 'grove', label: 'grove (truth/grove.glb)', visible: true, colour: '#3d6b22' };
    this.addToggle(layer, grove);
    // its toggle first, above the data's layers
    this.panel.insertBefore(this.panel.lastChild, this.panel.firstChild);
    return grove;
  }

  // An oblique view from the south-south-east and above, filled by the trees and the paths (not
  // the ground's margin), or else by the layers.
  frame(grove) {
    this.scene.updateMatrixWorld(true);
    const box = new THREE.Box3();
    if (grove) {
      grove.traverse((object) => {
        if (object.isMesh && !/ground/i.test(object.name)) box.expandByObject(object, true);
      });
    }
    const paths = this.data.layers.filter((layer) => layer.kind === 'path');
    const others = robustBox(box.isEmpty() && paths.length === 0 ? this.data.layers : paths);
    if (others) box.union(others);
    if (box.isEmpty()) box.set(new THREE.Vector3(-5, 0, -5), new THREE.Vector3(5, 3, 5));
    const centre = box.getCenter(new THREE.Vector3());
    centre.y = box.min.y + 0.4 * (box.max.y - box.min.y);
    const radius = Math.max(1, 0.5 * box.getSize(new THREE.Vector3()).length());
    const direction = new THREE.Vector3(0.35, 0.5, 1).normalize();  // world (0.35, −1, 0.5)
    const distance = radius / Math.sin(THREE.MathUtils.degToRad(this.camera.fov / 2)) * 0.62;
    this.camera.position.copy(centre).addScaledVector(direction, distance);
    this.camera.near = Math.max(0.01, distance / 500);
    this.camera.far = distance * 50;
    this.camera.updateProjectionMatrix();
    this.controls.target.copy(centre);
    this.controls.update();
    this.home = { position: this.camera.position.clone(), target: centre.clone() };
  }

  addResetButton() {
    const button = document.createElement('button');
    button.type = 'button';
    button.textContent = 'reset view';
    button.addEventListener('click', () => {
      this.camera.position.copy(this.home.position);
      this.controls.target.copy(this.home.target);
      this.controls.update();
    });
    this.panel.appendChild(button);
  }

  resize() {
    const width = Math.max(1, this.stage.clientWidth), height = Math.max(1, this.stage.clientHeight);
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  render() {
    this.renderer.render(this.scene, this.camera);
  }
}

async function start(element) {
  const status = element.querySelector('.gv-status');
  try {
    status.textContent = 'loading the 3-D view…';
    const data = await loadData(element);
    const view = new View(element, data);
    const grove = await view.loadGrove();
    view.frame(grove);
    view.addResetButton();
    view.resize();
    status.textContent = 'drag: turn · right-drag: move · wheel: zoom';
    requestAnimationFrame(() => {
      view.render();
      requestAnimationFrame(() => { element.dataset.ready = 'true'; });
    });
  } catch (error) {
    element.dataset.error = String(error && error.message || error);
    status.textContent = `The 3-D view failed: ${element.dataset.error}`;
    console.error('grove viewer:', error);
  }
}

// Each view starts when it comes near the window (the page may hold many runs; each view is one
// WebGL context and its glb).
function main() {
  addStyle();
  const elements = document.querySelectorAll('.grove-viewer[data-src]');
  const observer = new IntersectionObserver((entries) => {
    for (const entry of entries) {
      if (!entry.isIntersecting) continue;
      observer.unobserve(entry.target);
      start(entry.target);
    }
  }, { rootMargin: '300px' });
  for (const element of elements) {
    element.querySelector('.gv-status').textContent = 'the 3-D view loads when it is in sight';
    observer.observe(element);
  }
}

if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', main);
else main();
