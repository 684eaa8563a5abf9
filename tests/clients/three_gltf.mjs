// Opens a .glb with three.js's GLTFLoader, as a Y-up viewer does, and prints what a test needs to know of it as
// JSON: each node's name, world matrix (column-major, three.js's Matrix4.elements) and world bounding box with its
// children (Box3.setFromObject, precise: over every vertex), and, per value of the points' _LABEL attribute, the
// count, mean and covariance (xx xy xz yy yz zz) of the points in world coordinates.
//   node three_gltf.mjs NODE_MODULES FILE.glb
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const [modules, file] = process.argv.slice(2);
if (!modules || !file) {
  console.error('usage: node three_gltf.mjs NODE_MODULES FILE.glb');
  process.exit(2);
}
const load = (p) => import(pathToFileURL(path.join(modules, p)).href);
const THREE = await load('three/build/three.module.js');
const { GLTFLoader } = await load('three/examples/jsm/loaders/GLTFLoader.js');

const bytes = fs.readFileSync(file);
const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
const gltf = await new Promise((resolve, reject) => new GLTFLoader().parse(buffer, '', resolve, reject));
gltf.scene.updateMatrixWorld(true);

const nodes = [];
const labels = {};
const p = new THREE.Vector3();
gltf.scene.traverse((o) => {
  if (o !== gltf.scene) {
    const box = new THREE.Box3().setFromObject(o, true);  // precise: every vertex, not the local box's corners
    nodes.push({ name: o.name, type: o.type, matrixWorld: Array.from(o.matrixWorld.elements),
                 min: box.min.toArray(), max: box.max.toArray() });
  }
  if (!o.isPoints) return;
  const pos = o.geometry.getAttribute('position');
  const lab = o.geometry.getAttribute('_label');
  for (let i = 0; i < pos.count; ++i) {
    p.fromBufferAttribute(pos, i).applyMatrix4(o.matrixWorld);
    const key = lab ? String(Math.round(lab.getX(i))) : '0';
    const s = (labels[key] ??= { count: 0, sum: [0, 0, 0], outer: [0, 0, 0, 0, 0, 0] });
    s.count += 1;
    s.sum[0] += p.x; s.sum[1] += p.y; s.sum[2] += p.z;
    s.outer[0] += p.x * p.x; s.outer[1] += p.x * p.y; s.outer[2] += p.x * p.z;
    s.outer[3] += p.y * p.y; s.outer[4] += p.y * p.z; s.outer[5] += p.z * p.z;
  }
});
const out = {};
for (const [key, s] of Object.entries(labels)) {
  const m = s.sum.map((v) => v / s.count);
  const c = [m[0] * m[0], m[0] * m[1], m[0] * m[2], m[1] * m[1], m[1] * m[2], m[2] * m[2]];
  out[key] = { count: s.count, mean: m, covariance: s.outer.map((v, k) => v / s.count - c[k]) };
}
console.log(JSON.stringify({ nodes, labels: out }));
