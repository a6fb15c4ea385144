"use strict";
// VRM files through three_sample.js (three.js + @pixiv/three-vrm): the humanoid bone -> node map
// three-vrm reports against the file's own VRM extension JSON, and the bones' world matrices
// against lib/reference.js (the tests' own reading of the node hierarchy).

const { test } = require("node:test");
const assert = require("node:assert/strict");
const { spawnSync } = require("node:child_process");
const fs = require("node:fs");
const path = require("node:path");
const ref = require("../lib/reference.js");

const gltfDir = path.resolve(__dirname, "..");
const repoRoot = path.resolve(gltfDir, "../..");
const cli = path.join(gltfDir, "three_sample.js");
const models = path.resolve(repoRoot, "../shared/models/external-gltf");
const NO_MODELS = `${models} is absent (the shared model corpus); skipped`;

function sample(...args) {
  const r = spawnSync(process.execPath, [cli, ...args], { encoding: "utf8", maxBuffer: 1 << 28 });
  assert.equal(r.status, 0, r.stderr);
  return JSON.parse(r.stdout);
}

// VRM 0.x names the thumb bones Proximal / Intermediate / Distal; VRM 1.0 (and three-vrm, for
// both versions) Metacarpal / Proximal / Distal.
const VRM0_THUMBS = {
  leftThumbProximal: "leftThumbMetacarpal",
  leftThumbIntermediate: "leftThumbProximal",
  rightThumbProximal: "rightThumbMetacarpal",
  rightThumbIntermediate: "rightThumbProximal",
};

// {version, humanBones} from the file's JSON: VRMC_vrm.humanoid.humanBones {name: {node}} (1.0)
// or VRM.humanoid.humanBones [{bone, node}] (0.x, thumbs renamed as above).
function humanoidFromJson(json) {
  const ext = json.extensions || {};
  const bones = {};
  if (ext.VRMC_vrm) {
    for (const [name, b] of Object.entries(ext.VRMC_vrm.humanoid.humanBones)) bones[name] = b.node;
    return { version: "1", humanBones: bones };
  }
  for (const b of ext.VRM.humanoid.humanBones) bones[VRM0_THUMBS[b.bone] || b.bone] = b.node;
  return { version: "0", humanBones: bones };
}

const FILES = [
  { file: "debug_robot.vrm", version: "1", bones: 53 },
  { file: "VRMC_vrm_expressions_isBinary_Overrides.vrm", version: "1", bones: 22 },
  { file: "cool_loops.vrm", version: "0", bones: 50 },
  { file: "Godette_vrm_v4.vrm", version: "0", bones: 45 },
];

for (const c of FILES) {
  test(`${c.file}: VRM ${c.version}, ${c.bones} human bones as in its JSON, bone matrices as the hierarchy gives`, (t) => {
    const file = path.join(models, c.file);
    if (!fs.existsSync(file)) return t.skip(NO_MODELS);
    const gltf = ref.readGltf(file);
    const expected = humanoidFromJson(gltf.json);
    assert.equal(expected.version, c.version);
    assert.equal(Object.keys(expected.humanBones).length, c.bones);
    const out = sample(file, "--vertices");
    assert.deepEqual(out.vrm, expected);
    assert.deepEqual(out.clips, []);
    assert.equal(out.clip, null);
    assert.deepEqual(out.jointsNotInScene, []);
    // Every humanoid bone (and every skin joint) is reported, at its rest pose.
    const [pose] = out.times;
    const reported = new Set(pose.joints.map((j) => j.node));
    for (const [name, node] of Object.entries(expected.humanBones)) assert.ok(reported.has(node), `${name} (node ${node}) reported`);
    const world = ref.worldMatrices(gltf, ref.localPoses(gltf, -1, 0));
    for (const j of pose.joints) assert.ok(ref.maxAbsDiff(j.matrix, world[j.node]) < 1e-5, `node ${j.node} ${j.name}`);
    for (const m of pose.meshes) {
      assert.ok(ref.maxAbsDiff(m.positions, ref.skinnedPositions(gltf, world, m.node, m.primitive)) < 1e-5, `mesh ${m.mesh}/${m.primitive}`);
    }
  });
}

test("VRM 0.x: three-vrm does not turn the model (no VRMUtils.rotateVRM0): hips as in the file", (t) => {
  // VRM 0.x avatars face -Z, VRM 1.0 ones +Z; three-vrm's examples rotate 0.x models by 180°
  // themselves. three_sample.js reports the glTF nodes as the file has them.
  const file = path.join(models, "cool_loops.vrm");
  if (!fs.existsSync(file)) return t.skip(NO_MODELS);
  const gltf = ref.readGltf(file);
  const hips = humanoidFromJson(gltf.json).humanBones.hips;
  const out = sample(file);
  const joint = out.times[0].joints.find((j) => j.node === hips);
  assert.equal(joint.name, gltf.json.nodes[hips].name);
  assert.ok(joint.position[1] > 0.5, `hips above the ground: ${joint.position}`);
  const world = ref.worldMatrices(gltf, ref.localPoses(gltf, -1, 0));
  assert.deepEqual(joint.position.map((v) => Math.round(v * 1e6)), world[hips].slice(12, 15).map((v) => Math.round(v * 1e6)));
});
