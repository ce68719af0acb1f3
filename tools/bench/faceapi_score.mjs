// Scores bench-reenact's pairs with a detector other than the tracker's:
// @vladmandic/face-api's 68-point landmark net and its 128-D face
// descriptors (models bundled with the package), in Node on tfjs's wasm
// backend. For each DIR/pairs/NNNNN_real.png and NNNNN_ours.png: landmark NME
// (the mean distance of the 68 points, ours against the real frame's, over the
// real frame's inter-ocular distance) and the identity distance (descriptors,
// Euclidean; a render with no face found counts as 1). Writes DIR/faceapi.json.
// Usage: node tools/bench/faceapi_score.mjs MODULES_DIR DIR
import fs from 'fs';
import path from 'path';
import { createRequire } from 'module';

const [modules, dir] = process.argv.slice(2);
const require = createRequire(path.join(modules, 'node_modules', 'x.js'));
const tf = require('@tensorflow/tfjs');
const wasm = require('@tensorflow/tfjs-backend-wasm');
const faceapi = require('@vladmandic/face-api/dist/face-api.node-wasm.js');
const { PNG } = require('pngjs');

wasm.setWasmPaths(path.join(modules, 'node_modules', '@tensorflow', 'tfjs-backend-wasm', 'dist') + '/');
await tf.setBackend('wasm');
await tf.ready();
const models = path.join(modules, 'node_modules', '@vladmandic', 'face-api', 'model');
await faceapi.nets.ssdMobilenetv1.loadFromDisk(models);
await faceapi.nets.faceLandmark68Net.loadFromDisk(models);
await faceapi.nets.faceRecognitionNet.loadFromDisk(models);

function tensorOf(file) {
  const png = PNG.sync.read(fs.readFileSync(file));
  const rgb = new Uint8Array(png.width * png.height * 3);
  for (let i = 0, j = 0; i < png.data.length; i += 4, j += 3) {
    rgb[j] = png.data[i]; rgb[j + 1] = png.data[i + 1]; rgb[j + 2] = png.data[i + 2];
  }
  return tf.tensor3d(rgb, [png.height, png.width, 3], 'int32');
}

async function face(file) {
  const t = tensorOf(file);
  try {
    return await faceapi.detectSingleFace(t, new faceapi.SsdMobilenetv1Options({ minConfidence: 0.3 }))
      .withFaceLandmarks().withFaceDescriptor();
  } finally {
    t.dispose();
  }
}

const centre = (pts, a, b) => {
  let x = 0, y = 0;
  for (let i = a; i < b; ++i) { x += pts[i].x; y += pts[i].y; }
  return { x: x / (b - a), y: y / (b - a) };
};
const stats = (v) => {
  if (!v.length) return null;
  const s = [...v].sort((a, b) => a - b);
  return { mean: v.reduce((a, b) => a + b, 0) / v.length, median: s[Math.floor(s.length / 2)], worst: s[s.length - 1] };
};

const pairs = fs.readdirSync(path.join(dir, 'pairs')).filter((f) => f.endsWith('_real.png')).sort();
const frames = [];
let noFaceReal = 0, noFaceOurs = 0;
for (const f of pairs) {
  const frame = parseInt(f, 10);
  const real = await face(path.join(dir, 'pairs', f));
  if (!real) { ++noFaceReal; continue; }  // the video's own frame: nothing to compare with
  const ours = await face(path.join(dir, 'pairs', f.replace('_real', '_ours')));
  if (!ours) { ++noFaceOurs; frames.push({ frame, nme: null, identity: 1 }); continue; }
  const r = real.landmarks.positions, o = ours.landmarks.positions;
  const l = centre(r, 36, 42), e = centre(r, 42, 48);
  const iod = Math.hypot(l.x - e.x, l.y - e.y);
  let sum = 0;
  for (let i = 0; i < 68; ++i) sum += Math.hypot(r[i].x - o[i].x, r[i].y - o[i].y);
  frames.push({ frame, nme: sum / 68 / iod, identity: faceapi.euclideanDistance(real.descriptor, ours.descriptor) });
}
const report = {
  scorer: '@vladmandic/face-api (ssdMobilenetv1, faceLandmark68Net, faceRecognitionNet) on tfjs wasm',
  pairs: pairs.length,
  no_face_real: noFaceReal,
  no_face_ours: noFaceOurs,
  nme: stats(frames.filter((x) => x.nme !== null).map((x) => x.nme)),
  identity: stats(frames.map((x) => x.identity)),
  frames,
};
fs.writeFileSync(path.join(dir, 'faceapi.json'), JSON.stringify(report, null, 1) + '\n');
console.log(JSON.stringify({ pairs: report.pairs, nme: report.nme, identity: report.identity, no_face_ours: noFaceOurs }));
