// The page's player (written by `facestyler web`): loads avatar.glb with
// three.js, plays line.wav and sets the avatar's morph targets from
// line.json (our visemes, blinks and head motion, frame by frame, at the
// audio's clock), and speaks typed text with the browser's speech synthesis,
// lip-synced by TalkingHead's English lip-sync module. window.avatar is its
// state, for tests and for scripts that drive the page.
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { LipsyncEn } from './vendor/talkinghead/lipsync-en.mjs';

const $ = (id) => document.getElementById(id);
const avatar = { ready: false, error: null, frames: 0, time: 0, playing: false, weights: {}, track: null };
window.avatar = avatar;

function fail(message) {
  avatar.error = message;
  $('loading').style.display = 'none';
  $('message').style.display = 'block';
  $('message').textContent = message;
}

// The WebGL 2 renderer's name ('' without WebGL 2): software ones (SwiftShader,
// llvmpipe) draw without multisampling, which costs them 40% of the frame rate.
function webgl2Renderer() {
  try {
    const gl = document.createElement('canvas').getContext('webgl2');
    if (!gl) return '';
    const info = gl.getExtension('WEBGL_debug_renderer_info');
    const name = info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER);
    gl.getExtension('WEBGL_lose_context')?.loseContext();
    return String(name || 'WebGL 2');
  } catch (e) {
    return '';
  }
}

// The track's weights at `t` seconds: the two frames either side, blended.
function trackWeights(track, t) {
  const out = {};
  const n = track.frames.length;
  if (!n) return out;
  const f = Math.min(Math.max(t * track.fps, 0), n - 1);
  const i = Math.floor(f), j = Math.min(i + 1, n - 1), a = f - i;
  track.names.forEach((name, k) => { out[name] = track.frames[i][k] * (1 - a) + track.frames[j][k] * a; });
  return out;
}

function trackHead(track, t) {
  const n = track.head ? track.head.length : 0;
  if (!n) return [0, 0, 0];
  const f = Math.min(Math.max(t * track.fps, 0), n - 1);
  const i = Math.floor(f), j = Math.min(i + 1, n - 1), a = f - i;
  return [0, 1, 2].map((k) => track.head[i][k] * (1 - a) + track.head[j][k] * a);
}

async function main() {
  const rendererName = webgl2Renderer();
  avatar.renderer = rendererName;
  if (!rendererName) {
    fail('This browser cannot show the avatar: it has no WebGL 2. Try a current Chrome, Firefox or Safari, ' +
         'with hardware acceleration on.');
    return;
  }
  const canvas = $('view');
  const software = /SwiftShader|llvmpipe|softpipe|Software/i.test(rendererName);
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: !software, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.outputColorSpace = THREE.SRGBColorSpace;
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x202226);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x404040, 2.0));
  const key = new THREE.DirectionalLight(0xffffff, 1.2);
  key.position.set(0.5, 1.5, 2.0);
  scene.add(key);
  const camera = new THREE.PerspectiveCamera(24, 1, 0.05, 50);
  const controls = new OrbitControls(camera, canvas);
  controls.enableDamping = true;

  const track = await (await fetch('line.json')).json();
  avatar.track = track;
  const gltf = await new GLTFLoader().loadAsync('avatar.glb', (e) => {
    if (e.lengthComputable) $('progress').value = e.loaded / e.total;
  });
  scene.add(gltf.scene);
  const morphs = [];
  gltf.scene.traverse((o) => {
    if (o.isMesh && o.morphTargetDictionary) morphs.push(o);
    if (!o.isMesh) return;
    o.frustumCulled = false;
    // The maps carry the photograph's own light: shown unlit, as baked (and
    // cheaper to draw than a PBR material in software WebGL); the body's plain
    // colours under a soft light, which gives them their shape.
    const m = o.material;
    const Material = m.map ? THREE.MeshBasicMaterial : THREE.MeshLambertMaterial;
    o.material = new Material({ map: m.map, color: m.color, vertexColors: m.vertexColors,
                                               transparent: m.transparent, alphaTest: m.alphaTest, side: m.side,
                                               depthWrite: m.depthWrite, name: m.name });
    m.dispose();
  });
  // The head turns as its Head joint (the body) or as head_1..8, each a share of the turn (the head alone).
  const headJoints = [];
  const whole = gltf.scene.getObjectByName('Head');
  if (whole) headJoints.push([whole, 1]);
  else for (let k = 1; k <= 8; ++k) { const j = gltf.scene.getObjectByName('head_' + k); if (j) headJoints.push([j, k / 8]); }
  gltf.scene.updateMatrixWorld(true);
  const headAt = new THREE.Vector3();
  (whole || gltf.scene.getObjectByName('head_0') || gltf.scene).getWorldPosition(headAt);
  const target = headAt.clone().add(new THREE.Vector3(0, -0.02, 0));
  controls.target.copy(target);
  camera.position.copy(target).add(new THREE.Vector3(0, 0.02, 1.05));
  controls.update();

  function setWeights(weights) {
    for (const m of morphs)
      for (const [name, value] of Object.entries(weights)) {
        const i = m.morphTargetDictionary[name];
        if (i !== undefined) m.morphTargetInfluences[i] = value;
      }
    avatar.weights = weights;
  }
  const euler = new THREE.Euler();
  function setHead([pitch, yaw, roll]) {
    for (const [joint, share] of headJoints) {
      euler.set(pitch * share, yaw * share, roll * share, 'ZYX');  // Rz Ry Rx, as the engine turns it
      joint.quaternion.setFromEuler(euler);
    }
  }

  // Where the mouth is on screen: the skin's vertices jawOpen moves, projected.
  avatar.mouthRect = () => {
    const skin = morphs.find((m) => m.name === 'skin' || (m.geometry && m.geometry.name === 'skin')) || morphs[0];
    const i = skin.morphTargetDictionary.jawOpen;
    const pos = skin.geometry.attributes.position, d = skin.geometry.morphAttributes.position[i];
    const box = new THREE.Box3(), p = new THREE.Vector3();
    for (let v = 0; v < pos.count; ++v)
      if (Math.hypot(d.getX(v), d.getY(v), d.getZ(v)) > 0.004) box.expandByPoint(p.fromBufferAttribute(pos, v).applyMatrix4(skin.matrixWorld));
    const r = canvas.getBoundingClientRect(), corners = [];
    for (const x of [box.min.x, box.max.x]) for (const y of [box.min.y, box.max.y]) for (const z of [box.min.z, box.max.z])
      corners.push(new THREE.Vector3(x, y, z).project(camera));
    const xs = corners.map((c) => (c.x + 1) / 2 * r.width), ys = corners.map((c) => (1 - c.y) / 2 * r.height);
    return { x: Math.min(...xs), y: Math.min(...ys), width: Math.max(...xs) - Math.min(...xs), height: Math.max(...ys) - Math.min(...ys) };
  };

  function resize() {
    const w = canvas.clientWidth, h = canvas.clientHeight;
    if (canvas.width !== Math.floor(w * renderer.getPixelRatio()) || canvas.height !== Math.floor(h * renderer.getPixelRatio())) {
      renderer.setSize(w, h, false);
      camera.aspect = w / h;
      camera.updateProjectionMatrix();
    }
  }

  // Our line: its audio and its track, on the audio's clock.
  const audio = new Audio(track.frames.length ? 'line.wav' : undefined);
  let spoken = null;  // typed text: { start, keys: [{t, viseme, d}] }
  const lipsync = new LipsyncEn();
  function spokenWeights(now) {
    const w = {};
    for (const name of track.names) w[name] = 0;
    if (!spoken) return w;
    const t = (now - spoken.start) / 1000;
    for (const k of spoken.keys) {
      const into = (t - k.t) / k.d;
      if (into > -0.5 && into < 1.5) {
        const name = 'viseme_' + k.viseme;
        w[name] = Math.max(w[name] || 0, Math.max(0, 1 - Math.abs(into - 0.5) * 1.2));
      }
    }
    return w;
  }
  // A manual clock: the line's frame at t, drawn now (options.head: false
  // holds the head still; options.line: false shows the neutral face).
  avatar.seek = (t, options = {}) => {
    avatar.time = t;
    const weights = trackWeights(track, t);
    if (options.line === false) for (const name of Object.keys(weights)) weights[name] = 0;
    setWeights(weights);
    setHead(options.head === false ? [0, 0, 0] : trackHead(track, t));
    resize();
    renderer.render(scene, camera);
  };
  avatar.play = () => audio.play();
  avatar.pause = () => audio.pause();
  $('play').onclick = () => { if (audio.paused) audio.play(); else audio.pause(); };
  audio.onplay = () => { avatar.playing = true; $('play').textContent = 'Pause'; };
  audio.onpause = audio.onended = () => { avatar.playing = false; $('play').textContent = 'Play'; };
  $('line').textContent = track.text || '';

  const synth = window.speechSynthesis;
  $('say').onclick = () => {
    const text = $('text').value.trim();
    if (!text) return;
    if (!synth || typeof SpeechSynthesisUtterance === 'undefined') {
      $('line').textContent = 'This browser has no speech synthesis: it cannot say typed text.';
      return;
    }
    // TalkingHead's lip sync: each word's visemes in relative time, placed at the
    // word's boundary event (or, before any, at ~0.33 s a word).
    const words = text.split(/\s+/);
    const utter = new SpeechSynthesisUtterance(text);
    const plan = words.map((word) => lipsync.wordsToVisemes(lipsync.preProcessText(word)));
    const keysFor = (i, at) => {
      const v = plan[i];
      const units = v.times.length ? v.times[v.times.length - 1] + v.durations[v.durations.length - 1] : 1;
      const seconds = 0.33 * Math.max(units / 4, 0.5);
      return v.visemes.map((viseme, k) => ({ t: at + v.times[k] / units * seconds, d: v.durations[k] / units * seconds, viseme }));
    };
    utter.onstart = () => {
      spoken = { start: performance.now(), keys: [] };
      let at = 0;
      plan.forEach((_, i) => { spoken.keys.push(...keysFor(i, at)); at += 0.33 * Math.max(plan[i].times.length / 4, 0.5); });
    };
    utter.onboundary = (e) => {
      if (!spoken || e.name !== 'word') return;
      const i = text.slice(0, e.charIndex).split(/\s+/).filter(Boolean).length;
      if (i < plan.length) {
        const at = (performance.now() - spoken.start) / 1000;
        spoken.keys = spoken.keys.filter((k) => k.t < at).concat(keysFor(i, at));
      }
    };
    utter.onend = () => { spoken = null; };
    synth.cancel();
    synth.speak(utter);
    $('line').textContent = text;
  };
  $('say').disabled = false;
  $('play').disabled = !track.frames.length;
  $('loading').style.display = 'none';

  renderer.setAnimationLoop(() => {
    resize();
    controls.update();
    if (avatar.playing) {
      avatar.time = audio.currentTime;
      setWeights(trackWeights(track, avatar.time));
      setHead(trackHead(track, avatar.time));
    } else if (spoken) {
      setWeights(spokenWeights(performance.now()));
    }
    renderer.render(scene, camera);
    avatar.frames += 1;
  });
  avatar.stop = () => renderer.setAnimationLoop(null);  // a manual clock alone (seek), for tests
  avatar.ready = true;
}

main().catch((e) => fail('The avatar could not be shown: ' + (e && e.message ? e.message : e)));
