#!/usr/bin/env node
"use strict";
// three_sample.js FILE [--times t1,t2,...] [--clip NAME_OR_INDEX] [--vertices] [--once]
//
// Loads FILE in three.js (GLTFLoader; .vrm also @pixiv/three-vrm) under plain Node and prints ONE
// JSON object: the clips, the VRM humanoid (or null), and for each time the world matrices of
// every skin joint (and VRM humanoid bone) and, with --vertices, the skinned vertex positions in
// world space. Exit 0 ok, 2 on any error (message on stderr). See README.md.

const { importThree, loadGltf } = require("./lib/three_load.js");

const USAGE =
  "usage: node web/gltf/three_sample.js FILE [--times t1,t2,...] [--clip NAME_OR_INDEX] [--vertices] [--once]";

class UsageError extends Error {}

function parseArgs(argv) {
  const opts = { file: null, times: [0], clip: null, vertices: false, once: false };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    const value = () => {
      if (i + 1 >= argv.length) throw new UsageError(`${a} needs a value`);
      return argv[++i];
    };
    if (a === "--times") opts.times = parseTimes(value());
    else if (a === "--clip") opts.clip = value();
    else if (a === "--vertices") opts.vertices = true;
    else if (a === "--once") opts.once = true;
    else if (a.startsWith("-")) throw new UsageError(`unknown option ${a}`);
    else if (opts.file === null) opts.file = a;
    else throw new UsageError("only one FILE");
  }
  if (opts.file === null) throw new UsageError("no FILE");
  return opts;
}

function parseTimes(text) {
  return text.split(",").map((s) => {
    const t = Number(s);
    if (s.trim() === "" || !Number.isFinite(t) || t < 0) throw new UsageError(`bad time "${s}" (want seconds >= 0)`);
    return t;
  });
}

// The clip --clip names: an exact clip name first, else a 0-based index. Default: the first clip,
// or none when the file has no animation.
function chooseClip(clips, wanted) {
  if (wanted === null) return clips.length ? 0 : -1;
  const byName = clips.findIndex((c) => c.name === wanted);
  if (byName >= 0) return byName;
  if (/^\d+$/.test(wanted) && Number(wanted) < clips.length) return Number(wanted);
  throw new Error(`no clip "${wanted}" (clips: ${clips.map((c, i) => `${i}:${c.name}`).join(", ") || "none"})`);
}

// glTF node index -> the Object3D three made for it, through parser.associations. Only nodes
// of the loaded scene are there (three drops the associations of everything else).
function nodeObjects(gltf) {
  const byNode = new Map();
  gltf.scene.traverse((obj) => {
    const assoc = gltf.parser.associations.get(obj);
    if (assoc && assoc.nodes !== undefined && !byNode.has(assoc.nodes)) byNode.set(assoc.nodes, obj);
  });
  return byNode;
}

// {version, humanBones: {boneName: nodeIndex}} from three-vrm, or null. three-vrm names the
// bones the VRM 1.0 way, also for VRM 0.x files (whose thumb bones it renames).
function vrmSummary(gltf) {
  const vrm = gltf.userData.vrm;
  if (!vrm) return null;
  const humanBones = {};
  for (const [name, bone] of Object.entries(vrm.humanoid.rawHumanBones)) {
    const assoc = bone && bone.node ? gltf.parser.associations.get(bone.node) : undefined;
    humanBones[name] = assoc && assoc.nodes !== undefined ? assoc.nodes : null;
  }
  return { version: vrm.meta ? String(vrm.meta.metaVersion) : null, humanBones };
}

// The glTF nodes reported: every joint of every skin, and every VRM humanoid bone.
function reportedNodes(json, vrm) {
  const nodes = new Set();
  for (const skin of json.skins || []) for (const j of skin.joints || []) nodes.add(j);
  if (vrm) for (const n of Object.values(vrm.humanBones)) if (n !== null) nodes.add(n);
  return [...nodes].sort((a, b) => a - b);
}

// Every SkinnedMesh with its glTF mesh / primitive / node, in mesh, primitive, node order. A
// mesh with several primitives is a Group of meshes: the node is the Group's.
function skinnedMeshes(gltf) {
  const list = [];
  gltf.scene.traverse((obj) => {
    if (!obj.isSkinnedMesh) return;
    const assoc = gltf.parser.associations.get(obj) || {};
    const owner = assoc.nodes !== undefined ? assoc : gltf.parser.associations.get(obj.parent) || {};
    list.push({ obj, mesh: assoc.meshes ?? null, primitive: assoc.primitives ?? null, node: owner.nodes ?? null });
  });
  const key = (m) => [m.mesh ?? -1, m.primitive ?? -1, m.node ?? -1];
  return list.sort((a, b) => {
    const ka = key(a), kb = key(b);
    return ka[0] - kb[0] || ka[1] - kb[1] || ka[2] - kb[2];
  });
}

// The positions three's renderer would draw: SkinnedMesh.getVertexPosition applies the morph
// targets and then applyBoneTransform, which ends in bindMatrixInverse (object space); the vertex
// shader then applies modelMatrix = matrixWorld. GLTFLoader binds with bindMatrix = identity in
// AttachedBindMode, so bindMatrixInverse = inverse(matrixWorld) (refreshed by updateMatrixWorld)
// and the mesh node's own transform cancels out, as glTF wants. DetachedBindMode keeps
// inverse(bindMatrix), and the same matrixWorld product is again what three draws.
function worldPositions(THREE, mesh) {
  const v = new THREE.Vector3();
  const count = mesh.geometry.attributes.position.count;
  const out = new Array(count);
  for (let i = 0; i < count; i++) {
    mesh.getVertexPosition(i, v);
    v.applyMatrix4(mesh.matrixWorld);
    out[i] = [v.x, v.y, v.z];
  }
  return out;
}

function jointRecord(json, index, obj) {
  const m = obj.matrixWorld.elements; // column-major; translation in 12..14
  const name = json.nodes[index] && json.nodes[index].name !== undefined ? json.nodes[index].name : null;
  return { node: index, name, position: [m[12], m[13], m[14]], matrix: Array.from(m) };
}

// The pose at clip time t: the action restarted and the mixer set exactly to t. three's default
// loop (LoopRepeat) wraps t >= duration; --once plays the clip once and holds its last pose.
function poseAt(gltf, action, mixer, t) {
  if (action) {
    action.reset();
    action.play();
    mixer.setTime(t);
  }
  gltf.scene.updateMatrixWorld(true);
}

async function sample(opts) {
  const { THREE } = await importThree();
  const gltf = await loadGltf(opts.file);
  const json = gltf.parser.json;
  const clips = gltf.animations.map((c) => ({ name: c.name, duration: c.duration }));
  const clipIndex = chooseClip(gltf.animations, opts.clip);
  const vrm = vrmSummary(gltf);
  const byNode = nodeObjects(gltf);
  const wanted = reportedNodes(json, vrm);
  const meshes = opts.vertices ? skinnedMeshes(gltf) : [];

  const mixer = new THREE.AnimationMixer(gltf.scene);
  let action = null;
  if (clipIndex >= 0) {
    action = mixer.clipAction(gltf.animations[clipIndex]);
    if (opts.once) {
      action.setLoop(THREE.LoopOnce, 1);
      action.clampWhenFinished = true;
    }
  }

  const times = opts.times.map((t) => {
    poseAt(gltf, action, mixer, t);
    const record = { t, joints: wanted.filter((n) => byNode.has(n)).map((n) => jointRecord(json, n, byNode.get(n))) };
    if (opts.vertices) {
      record.meshes = meshes.map((m) => ({ mesh: m.mesh, primitive: m.primitive, node: m.node, positions: worldPositions(THREE, m.obj) }));
    }
    return record;
  });

  return {
    file: opts.file,
    clips,
    clip: clipIndex >= 0 ? { index: clipIndex, name: clips[clipIndex].name, loop: opts.once ? "once" : "repeat" } : null,
    vrm,
    jointsNotInScene: wanted.filter((n) => !byNode.has(n)),
    times,
  };
}

async function main() {
  let opts;
  try {
    opts = parseArgs(process.argv.slice(2));
  } catch (e) {
    console.error(`three_sample.js: ${e.message}\n${USAGE}`);
    return 2;
  }
  // three and three-vrm report with console.log/info too: keep stdout for our JSON alone.
  console.log = console.info = console.debug = (...a) => console.error(...a);
  try {
    const result = await sample(opts);
    await new Promise((resolve) => process.stdout.write(JSON.stringify(result) + "\n", resolve));
    return 0;
  } catch (e) {
    console.error(`three_sample.js: ${opts.file}: ${e && e.message ? e.message : e}`);
    return 2;
  }
}

main().then((status) => { process.exitCode = status; });
