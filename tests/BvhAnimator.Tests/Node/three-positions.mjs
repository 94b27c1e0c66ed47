// Loads a .glb with three.js's GLTFLoader (parse, under Node: no DOM), plays one animation clip (the first, or
// --clip N) with an AnimationMixer, and prints as JSON the clips' names and durations and every glTF node's world
// position at each time given:
// {"clips": [{"name", "duration"}], "nodes": [names by glTF node index], "samples": [{"time", "positions": [[x, y, z] or null, ...]}]}.
// Usage: node three-positions.mjs FILE.glb [--clip N] T1 [T2 ...]
import { readFile } from 'node:fs/promises';
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';

let [file, ...timeArgs] = process.argv.slice(2);
let clip = 0;
if (timeArgs[0] === '--clip') {
  clip = Number(timeArgs[1]);
  timeArgs = timeArgs.slice(2);
}

const bytes = await readFile(file);
const arrayBuffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
const gltf = await new Promise((resolve, reject) => new GLTFLoader().parse(arrayBuffer, '', resolve, reject));

const nodeCount = gltf.parser.json.nodes.length;
const byIndex = new Array(nodeCount).fill(null);
gltf.scene.traverse((object) => {
  const association = gltf.parser.associations.get(object);
  if (association && association.nodes !== undefined && byIndex[association.nodes] === null) {
    byIndex[association.nodes] = object;
  }
});

const mixer = new THREE.AnimationMixer(gltf.scene);
if (clip >= gltf.animations.length && gltf.animations.length > 0) {
  throw new Error(`no clip ${clip}: the file has ${gltf.animations.length}`);
}

if (gltf.animations.length > 0) {
  // Played once and held at the end, so that the last frame's time shows the last frame (not a wrap to the first).
  const action = mixer.clipAction(gltf.animations[clip]);
  action.setLoop(THREE.LoopOnce, 1);
  action.clampWhenFinished = true;
  action.play();
}

const samples = [];
const position = new THREE.Vector3();
for (const time of timeArgs.map(Number)) {
  mixer.setTime(time);
  gltf.scene.updateMatrixWorld(true);
  samples.push({
    time,
    positions: byIndex.map((o) => (o === null ? null : o.getWorldPosition(position).toArray())),
  });
}

console.log(JSON.stringify({ clips: gltf.animations.map((a) => ({ name: a.name, duration: a.duration })), nodes: gltf.parser.json.nodes.map((n) => n.name ?? null), samples }));
