// Reads a glTF file with three.js's GLTFLoader (as a web page or engine would) and prints, as
// JSON, what three.js makes of it: the skinned meshes' vertex and bone counts, the animations,
// and every bone's world position at the given times after playing the first animation.
//   node gltf-joints.mjs FILE.glb t0,t1,...
import { readFileSync } from "node:fs";
import * as THREE from "three";
import { GLTFLoader } from "three/addons/loaders/GLTFLoader.js";

// Node has no ProgressEvent, which three.js's FileLoader fires while it reads a .gltf's embedded
// (data: URI) buffer as a browser would.
globalThis.ProgressEvent ??= class ProgressEvent extends Event {
  constructor(type, init = {}) { super(type); Object.assign(this, init); }
};

const [file, timesArg] = process.argv.slice(2);
const bytes = readFileSync(file);
const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
const times = (timesArg || "0").split(",").map(Number);

new GLTFLoader().parse(buffer, "", (gltf) => {
  const scene = gltf.scene;
  const skinned = [];
  scene.traverse((o) => { if (o.isSkinnedMesh) skinned.push(o); });
  if (!skinned.length) throw new Error("no skinned mesh");
  const mesh = skinned[0];
  const bones = mesh.skeleton.bones;
  const mixer = new THREE.AnimationMixer(scene);
  const clip = gltf.animations[0];
  mixer.clipAction(clip).play();
  const frames = [];
  const v = new THREE.Vector3();
  for (const t of times) {
    mixer.setTime(t);
    scene.updateMatrixWorld(true);
    frames.push(bones.map((b) => b.getWorldPosition(v).toArray()));
  }
  const out = {
    skinned_meshes: skinned.length,
    vertices: mesh.geometry.attributes.position.count,
    primitives: skinned.length,
    bones: bones.map((b) => b.name),
    animations: gltf.animations.map((a) => ({ name: a.name, duration: a.duration, tracks: a.tracks.length })),
    materials: skinned.map((m) => m.material.name),
    frames,
  };
  process.stdout.write(JSON.stringify(out));
}, (err) => { console.error(String(err)); process.exit(1); });
