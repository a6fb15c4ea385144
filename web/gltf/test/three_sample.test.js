"use strict";
// Tests of web/gltf/three_sample.js (node --test web/gltf/test/): three.js's joints and skinned
// vertices against numbers derived by hand (SimpleSkin) and against lib/reference.js, the tests'
// own spec-based reading of the files (CesiumMan, Fox, RiggedFigure, RiggedSimple).

const { test, before, after } = require("node:test");
const assert = require("node:assert/strict");
const { spawnSync } = require("node:child_process");
const fs = require("node:fs");
const os = require("node:os");
const path = require("node:path");
const ref = require("../lib/reference.js");

const gltfDir = path.resolve(__dirname, "..");
const repoRoot = path.resolve(gltfDir, "../..");
const cli = path.join(gltfDir, "three_sample.js");
const models = path.resolve(repoRoot, "../shared/models/external-gltf");
const haveModels = fs.existsSync(path.join(models, "SimpleSkin.gltf"));
const NO_MODELS = `${models} is absent (the shared model corpus); skipped`;
const haveModules = fs.existsSync(path.join(gltfDir, "node_modules/three"));

function run(...args) {
  const r = spawnSync(process.execPath, [cli, ...args], { encoding: "utf8", maxBuffer: 1 << 28 });
  return { status: r.status, out: r.status === 0 ? JSON.parse(r.stdout) : null, stdout: r.stdout, stderr: r.stderr };
}

function sample(...args) {
  const r = run(...args);
  assert.equal(r.status, 0, r.stderr);
  return r.out;
}

function assertClose(actual, expected, tol, what) {
  const d = ref.maxAbsDiff(actual, expected);
  assert.ok(d <= tol, `${what}: max |difference| ${d} > ${tol}\nactual   ${JSON.stringify(actual)}\nexpected ${JSON.stringify(expected)}`);
}

let tmp;
before(() => { tmp = fs.mkdtempSync(path.join(os.tmpdir(), "hanim-gltf-three-")); });
after(() => { if (tmp) fs.rmSync(tmp, { recursive: true, force: true }); });

test("node_modules are installed (scripts/setup-web)", () => {
  assert.ok(haveModules, "web/gltf/node_modules/three missing: run scripts/setup-web");
});

test("usage and load errors exit 2 with a message", () => {
  assert.equal(run().status, 2);
  assert.equal(run("a.gltf", "b.gltf").status, 2);
  assert.equal(run("a.gltf", "--times", "-1").status, 2);
  assert.equal(run("a.gltf", "--times", "1,,2").status, 2);
  const missing = run(path.join(tmp, "missing.gltf"));
  assert.equal(missing.status, 2);
  assert.match(missing.stderr, /missing\.gltf/);
  const garbage = path.join(tmp, "garbage.glb");
  fs.writeFileSync(garbage, "glTF but not really");
  assert.equal(run(garbage).status, 2);
});

test("an unknown --clip exits 2 and lists the clips", (t) => {
  if (!haveModels) return t.skip(NO_MODELS);
  const noClip = run(path.join(models, "Fox.glb"), "--clip", "Gallop");
  assert.equal(noClip.status, 2);
  assert.match(noClip.stderr, /Survey/, "the message lists the clips there are");
});

// ---- a hand-made skinned glTF (needs no model corpus) -------------------------------------------
//
// Node 0 "Rig": translation (10,0,0), child 1. Node 1 "hip" (joint 0): translation (0,1,0), child
// 2. Node 2 "knee" (joint 1): translation (0,0,2). Node 3 "Body": mesh 0 with skin 0, and a
// translation (100,100,100) that glTF says a skinned mesh ignores. Inverse bind matrices: the
// inverses of the joints' rest world matrices, T(-10,-1,0) and T(-10,-1,-2). Animation "Bend":
// hip translation LINEAR (0,1,0) at 0 s -> (0,3,0) at 2 s; knee rotation STEP: identity at 0 s,
// 90° about +X at 1 s. Vertices (10,1,0) on the hip, (10,1,3) on the knee, (10,1,1) half each.
//
// At 1.5 s: hip at (10,2.5,0); knee at (10,2.5,2), turned by Rx90: (x,y,z) -> (x,-z,y).
//   v0 = (10,1,0) + (0,1.5,0) = (10,2.5,0)
//   v1: (10,1,3) - (10,1,2) = (0,0,1) -> Rx90 (0,-1,0) -> + (10,2.5,2) = (10,1.5,2)
//   v2: hip (10,2.5,1); knee (0,0,-1) -> (0,1,0) -> (10,3.5,2); half each (10,3,1.5)
// At 0.5 s: hip at (10,1.5,0), no turn yet (STEP): every vertex moves by (0,0.5,0).
function handMadeSkin() {
  const chunks = [];
  const accessors = [];
  const bufferViews = [];
  let length = 0;
  const add = (typed, type, componentType, extra = {}) => {
    const bytes = Buffer.from(typed.buffer, typed.byteOffset, typed.byteLength);
    bufferViews.push({ buffer: 0, byteOffset: length, byteLength: bytes.length });
    chunks.push(bytes, Buffer.alloc((4 - (bytes.length % 4)) % 4));
    length += bytes.length + ((4 - (bytes.length % 4)) % 4);
    const n = { SCALAR: 1, VEC3: 3, VEC4: 4, MAT4: 16 }[type];
    accessors.push({ bufferView: bufferViews.length - 1, componentType, count: typed.length / n, type, ...extra });
    return accessors.length - 1;
  };
  const r = Math.SQRT1_2;
  const position = add(new Float32Array([10, 1, 0, 10, 1, 3, 10, 1, 1]), "VEC3", 5126, { min: [10, 1, 0], max: [10, 1, 3] });
  const joints = add(new Uint16Array([0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0]), "VEC4", 5123);
  const weights = add(new Float32Array([1, 0, 0, 0, 1, 0, 0, 0, 0.5, 0.5, 0, 0]), "VEC4", 5126);
  const ibm = add(new Float32Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -10, -1, 0, 1, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -10, -1, -2, 1]), "MAT4", 5126);
  const tTimes = add(new Float32Array([0, 2]), "SCALAR", 5126, { min: [0], max: [2] });
  const tValues = add(new Float32Array([0, 1, 0, 0, 3, 0]), "VEC3", 5126);
  const rTimes = add(new Float32Array([0, 1]), "SCALAR", 5126, { min: [0], max: [1] });
  const rValues = add(new Float32Array([0, 0, 0, 1, r, 0, 0, r]), "VEC4", 5126);
  const bin = Buffer.concat(chunks);
  return {
    asset: { version: "2.0" },
    scene: 0,
    scenes: [{ nodes: [0, 3] }],
    nodes: [
      { name: "Rig", translation: [10, 0, 0], children: [1] },
      { name: "hip", translation: [0, 1, 0], children: [2] },
      { name: "knee", translation: [0, 0, 2] },
      { name: "Body", mesh: 0, skin: 0, translation: [100, 100, 100] },
    ],
    meshes: [{ primitives: [{ attributes: { POSITION: position, JOINTS_0: joints, WEIGHTS_0: weights } }] }],
    skins: [{ joints: [1, 2], inverseBindMatrices: ibm }],
    animations: [{
      name: "Bend",
      channels: [{ sampler: 0, target: { node: 1, path: "translation" } }, { sampler: 1, target: { node: 2, path: "rotation" } }],
      samplers: [{ input: tTimes, output: tValues, interpolation: "LINEAR" }, { input: rTimes, output: rValues, interpolation: "STEP" }],
    }],
    buffers: [{ byteLength: bin.length, uri: "data:application/octet-stream;base64," + bin.toString("base64") }],
    bufferViews,
    accessors,
  };
}

test("hand-made skin: joints and vertices at 0.5 s and 1.5 s (LINEAR + STEP, mesh node transform ignored)", () => {
  const file = path.join(tmp, "hand_made_skin.gltf");
  fs.writeFileSync(file, JSON.stringify(handMadeSkin()));
  const out = sample(file, "--times", "0.5,1.5", "--vertices");
  assert.deepEqual(out.clips, [{ name: "Bend", duration: 2 }]);
  assert.deepEqual(out.clip, { index: 0, name: "Bend", loop: "repeat" });
  const [early, late] = out.times;
  assert.deepEqual(late.joints.map((j) => [j.node, j.name]), [[1, "hip"], [2, "knee"]]);
  assertClose(early.joints.map((j) => j.position), [[10, 1.5, 0], [10, 1.5, 2]], 1e-6, "0.5 s joints");
  assertClose(late.joints.map((j) => j.position), [[10, 2.5, 0], [10, 2.5, 2]], 1e-6, "1.5 s joints");
  // knee world matrix at 1.5 s: T(10,2.5,2)·Rx90, column-major; columns x, y -> z, z -> -y
  assertClose(late.joints[1].matrix, [1, 0, 0, 0, 0, 0, 1, 0, 0, -1, 0, 0, 10, 2.5, 2, 1], 1e-6, "knee matrix");
  assert.deepEqual(late.meshes.map((m) => [m.mesh, m.primitive, m.node]), [[0, 0, 3]]);
  assertClose(early.meshes[0].positions, [[10, 1.5, 0], [10, 1.5, 3], [10, 1.5, 1]], 1e-6, "0.5 s vertices");
  assertClose(late.meshes[0].positions, [[10, 2.5, 0], [10, 1.5, 2], [10, 3, 1.5]], 1e-6, "1.5 s vertices");
});

// ---- SimpleSkin.gltf, by hand ------------------------------------------------------------------
//
// Its JSON: node 0 has the mesh and skin 0; skin 0's joints are [1, 2]; node 1 (a scene root) has
// translation (0,1,0) and child node 2; node 2 has only a rotation, identity, so it sits at
// (0,1,0) too. Both inverse bind matrices are translate(0,-1,0), so at rest both skinning
// matrices are the identity. The one animation turns node 2 about +Z. A vertex v with weights
// (w0, w1) goes to  w0·v + w1·(c + Rz(phi)·(v - c)),  c = (0,1,0).

function simpleSkinJson() {
  return JSON.parse(fs.readFileSync(path.join(models, "SimpleSkin.gltf"), "utf8"));
}

// Accessor `index` of the embedded SimpleSkin, decoded with Buffer (float or ushort components).
function decode(json, index) {
  const a = json.accessors[index];
  const n = { SCALAR: 1, VEC3: 3, VEC4: 4, MAT4: 16 }[a.type];
  const [size, read] = a.componentType === 5126 ? [4, "readFloatLE"] : [2, "readUInt16LE"];
  const view = json.bufferViews[a.bufferView];
  const buf = Buffer.from(json.buffers[view.buffer].uri.split(",")[1], "base64");
  const stride = view.byteStride || n * size;
  const out = [];
  for (let i = 0; i < a.count; i++) {
    const at = (view.byteOffset || 0) + (a.byteOffset || 0) + i * stride;
    out.push(Array.from({ length: n }, (_, c) => buf[read](at + c * size)));
  }
  return out;
}

// The rotation of node 2 at time t: the keyframes are all about +Z, (0, 0, sin(a/2), cos(a/2)),
// so slerp between two of them is linear in the angle a = 2·atan2(z, w).
function simpleSkinAngle(json, t) {
  const sampler = json.animations[0].samplers[0];
  const times = decode(json, sampler.input).map((e) => e[0]);
  const quats = decode(json, sampler.output);
  for (const q of quats) assert.ok(q[0] === 0 && q[1] === 0, "all keys about +Z");
  const angle = (q) => 2 * Math.atan2(q[2], q[3]);
  let k = 0;
  while (k + 2 < times.length && times[k + 1] <= t) k++;
  const u = Math.min(1, Math.max(0, (t - times[k]) / (times[k + 1] - times[k])));
  return (1 - u) * angle(quats[k]) + u * angle(quats[k + 1]);
}

function simpleSkinVertices(json, phi) {
  const prim = json.meshes[0].primitives[0];
  const positions = decode(json, prim.attributes.POSITION);
  const joints = decode(json, prim.attributes.JOINTS_0);
  const weights = decode(json, prim.attributes.WEIGHTS_0);
  const [c, s] = [Math.cos(phi), Math.sin(phi)];
  return positions.map(([x, y, z], i) => {
    assert.deepEqual(joints[i].slice(0, 2), [0, 1]);
    const [w0, w1] = weights[i];
    const turned = [-s * (y - 1), 1 + c * (y - 1)].map((v, k) => v + (k === 0 ? c * x : s * x));
    return [w0 * x + w1 * turned[0], w0 * y + w1 * turned[1], z];
  });
}

const T010 = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 1, 0, 1];

test("SimpleSkin: the JSON is what the hand derivation assumes", (t) => {
  if (!haveModels) return t.skip(NO_MODELS);
  const json = simpleSkinJson();
  assert.deepEqual(json.skins[0].joints, [1, 2]);
  assert.deepEqual(json.nodes[1], { children: [2], translation: [0, 1, 0] });
  assert.deepEqual(json.nodes[2], { rotation: [0, 0, 0, 1] });
  for (const m of decode(json, json.skins[0].inverseBindMatrices)) assert.deepEqual(m, [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1]);
  assert.deepEqual(json.animations[0].channels[0].target, { node: 2, path: "rotation" });
});

test("SimpleSkin t=0: both joints at (0,1,0), vertices at their rest positions", (t) => {
  if (!haveModels) return t.skip(NO_MODELS);
  const out = sample(path.join(models, "SimpleSkin.gltf"), "--vertices");
  assert.deepEqual(out.clips, [{ name: "animation_0", duration: 5.5 }]);
  assert.equal(out.vrm, null);
  const [pose] = out.times;
  assert.equal(pose.t, 0);
  assert.deepEqual(pose.joints.map((j) => [j.node, j.name]), [[1, null], [2, null]]);
  for (const j of pose.joints) {
    assertClose(j.position, [0, 1, 0], 1e-12, `node ${j.node} position`);
    assertClose(j.matrix, T010, 1e-12, `node ${j.node} matrix`);
  }
  assert.deepEqual(pose.meshes.map((m) => [m.mesh, m.primitive, m.node]), [[0, 0, 0]]);
  assertClose(pose.meshes[0].positions, decode(simpleSkinJson(), 1), 1e-12, "rest positions");
});

// Tolerance 1e-3: the file's keyframe quaternions are unit only to 3 decimals ((0,0,0.383,0.924)
// has norm 1.00023, (0,0,0.707,0.707) 0.99985) and three uses them as they are, without
// normalizing, which moves the vertices by up to 4.6e-4 from the exact rotations derived here.
// The next test pins that down exactly.
test("SimpleSkin t=0.25 and t=1.25: joints and skinned vertices match the hand-made rotation", (t) => {
  if (!haveModels) return t.skip(NO_MODELS);
  const json = simpleSkinJson();
  const out = sample(path.join(models, "SimpleSkin.gltf"), "--times", "0.25,1.25", "--vertices");
  const phis = [simpleSkinAngle(json, 0.25), simpleSkinAngle(json, 1.25)];
  assertClose(phis.map((p) => (p * 180) / Math.PI), [22.52, 90], 0.01, "angles in degrees"); // 45.03°/2; 2·atan2(.707,.707) = 90°
  out.times.forEach((pose, i) => {
    const [c, s] = [Math.cos(phis[i]), Math.sin(phis[i])];
    const joint2 = pose.joints.find((j) => j.node === 2);
    assertClose(joint2.matrix, [c, s, 0, 0, -s, c, 0, 0, 0, 0, 1, 0, 0, 1, 0, 1], 1e-3, `t=${pose.t} node 2 matrix`);
    assertClose(pose.joints.find((j) => j.node === 1).matrix, T010, 1e-12, `t=${pose.t} node 1 (not animated)`);
    assertClose(pose.meshes[0].positions, simpleSkinVertices(json, phis[i]), 1e-3, `t=${pose.t} vertices`);
  });
  // The top vertices really moved (a no-op skinning would fail above too, but say it plainly).
  assert.ok(out.times[1].meshes[0].positions[8][0] < -0.99, "top-left vertex turned 90° to x≈-1");
});

test("SimpleSkin: three uses keyframe quaternions unnormalized (1.25 s: equal keys (0,0,.707,.707))", (t) => {
  if (!haveModels) return t.skip(NO_MODELS);
  const out = sample(path.join(models, "SimpleSkin.gltf"), "--times", "1.25");
  const z = Math.fround(0.707); // the float32 in the file, also w
  // The glTF rotation-matrix formula applied to the raw quaternion, not normalized:
  const m00 = 1 - 2 * z * z;
  const m10 = 2 * z * z;
  const joint2 = out.times[0].joints.find((j) => j.node === 2);
  assertClose(joint2.matrix, [m00, m10, 0, 0, -m10, m00, 0, 0, 0, 0, 1, 0, 0, 1, 0, 1], 1e-12, "node 2 matrix");
  assert.ok(Math.abs(m00) > 3e-4, "the unnormalized result is measurably off the exact 90°");
});

test("SimpleSkin: LoopRepeat wraps, --once holds the last key", (t) => {
  if (!haveModels) return t.skip(NO_MODELS);
  const json = simpleSkinJson();
  const file = path.join(models, "SimpleSkin.gltf");
  const repeat = sample(file, "--times", "6.75", "--vertices"); // 6.75 - 5.5 = 1.25
  assertClose(repeat.times[0].meshes[0].positions, simpleSkinVertices(json, simpleSkinAngle(json, 1.25)), 1e-3, "wrapped");
  const once = sample(file, "--times", "6.75", "--vertices", "--once"); // last key: identity
  assert.equal(once.clip.loop, "once");
  assertClose(once.times[0].meshes[0].positions, decode(json, 1), 1e-9, "held at the last key");
});

// ---- external buffers -----------------------------------------------------------------------------

function writeExternal(dir, names) {
  const json = simpleSkinJson();
  json.buffers.forEach((b, i) => {
    if (!names[i]) return;
    const file = path.resolve(dir, decodeURIComponent(names[i]));
    fs.mkdirSync(path.dirname(file), { recursive: true });
    fs.writeFileSync(file, Buffer.from(b.uri.split(",")[1], "base64"));
    b.uri = names[i];
  });
  return json;
}

test("external .bin files beside the model load (subfolder, percent-encoded name)", (t) => {
  if (!haveModels) return t.skip(NO_MODELS);
  const dir = path.join(tmp, "external");
  const json = writeExternal(dir, ["indices.bin", "bin/positions%20and%20joints.bin", "ibm.bin", "anim.bin"]);
  const file = path.join(dir, "SimpleSkin.gltf");
  fs.writeFileSync(file, JSON.stringify(json));
  const out = sample(file, "--times", "0.25", "--vertices");
  const embedded = simpleSkinJson();
  assertClose(out.times[0].meshes[0].positions, simpleSkinVertices(embedded, simpleSkinAngle(embedded, 0.25)), 1e-3, "vertices");
});

test("buffer URIs leaving the model's folder are refused, even when the file exists", (t) => {
  if (!haveModels) return t.skip(NO_MODELS);
  const dir = path.join(tmp, "escape", "model");
  fs.mkdirSync(dir, { recursive: true });
  const outside = path.join(tmp, "escape", "outside.bin");
  fs.writeFileSync(outside, Buffer.from(simpleSkinJson().buffers[0].uri.split(",")[1], "base64"));
  fs.symlinkSync(outside, path.join(dir, "link.bin"));
  for (const [name, uri] of [["dotdot", "../outside.bin"], ["absolute", "file://" + outside], ["symlink", "link.bin"]]) {
    const json = simpleSkinJson();
    json.buffers[0].uri = uri;
    const file = path.join(dir, `${name}.gltf`);
    fs.writeFileSync(file, JSON.stringify(json));
    const r = run(file);
    assert.equal(r.status, 2, `${name}: ${r.stdout.slice(0, 200)}`);
    assert.match(r.stderr, /refused/, name);
  }
});

test("images are never read: a texture whose file is missing does not stop the load", (t) => {
  if (!haveModels) return t.skip(NO_MODELS);
  const dir = path.join(tmp, "texture");
  fs.mkdirSync(dir);
  const json = simpleSkinJson();
  json.images = [{ uri: "no_such_image.png" }];
  json.textures = [{ source: 0 }];
  json.materials = [{ pbrMetallicRoughness: { baseColorTexture: { index: 0 } } }];
  json.meshes[0].primitives[0].material = 0;
  const file = path.join(dir, "textured.gltf");
  fs.writeFileSync(file, JSON.stringify(json));
  const out = sample(file, "--vertices");
  assertClose(out.times[0].meshes[0].positions, decode(json, 1), 1e-12, "rest positions");
});

// ---- real files against lib/reference.js ------------------------------------------------------------
//
// Tolerances: the reference normalizes keyframe quaternions and three does not (see above);
// these files' keys are unit to about 1e-7, measured differences were <= 1e-6 (CesiumMan,
// RiggedSimple, RiggedFigure: about 1 m tall) and <= 8e-6 (Fox: about 100 units long).

// The largest input time of every sampler of animation `a`, as float32 (what three reads).
function clipDuration(gltf, a) {
  const anim = gltf.json.animations[a];
  return Math.max(...anim.samplers.map((s) => Math.max(...ref.accessor(gltf, s.input).map((e) => e[0]))));
}

const CASES = [
  { file: "CesiumMan.gltf", clip: "0", anim: 0, times: [0, 0.37, 1.2], tol: 1e-5 },
  { file: "RiggedSimple.glb", clip: "0", anim: 0, times: [0, 0.02, 1.0], tol: 1e-5 },
  { file: "RiggedFigure.gltf", clip: "0", anim: 0, times: [0.1, 0.5, 1.1], tol: 1e-5 },
  { file: "Fox.glb", clip: "Walk", anim: 1, times: [0, 0.3, 0.7], tol: 1e-4 },
  { file: "Fox.glb", clip: "2", anim: 2, times: [0.55], tol: 1e-4 },
];

for (const c of CASES) {
  test(`${c.file} clip ${c.clip}: joints and skinned vertices match the reference at ${c.times}`, (t) => {
    if (!haveModels) return t.skip(NO_MODELS);
    const file = path.join(models, c.file);
    const gltf = ref.readGltf(file);
    const out = sample(file, "--clip", c.clip, "--times", c.times.join(","), "--vertices");
    assert.equal(out.clip.index, c.anim);
    assert.deepEqual(out.clips.map((k) => k.name), gltf.json.animations.map((a, i) => a.name ?? `animation_${i}`));
    out.clips.forEach((k, i) => assert.equal(k.duration, clipDuration(gltf, i), `clip ${i} duration`));
    const jointNodes = [...new Set(gltf.json.skins.flatMap((s) => s.joints))].sort((a, b) => a - b);
    const skinnedPrims = gltf.json.nodes.flatMap((n, i) => (n.skin === undefined ? [] : gltf.json.meshes[n.mesh].primitives.map((_, p) => [n.mesh, p, i])));
    out.times.forEach((pose, k) => {
      assert.equal(pose.t, c.times[k]);
      const world = ref.worldMatrices(gltf, ref.localPoses(gltf, c.anim, pose.t));
      assert.deepEqual(pose.joints.map((j) => j.node), jointNodes);
      for (const j of pose.joints) {
        assert.equal(j.name, gltf.json.nodes[j.node].name ?? null);
        assertClose(j.matrix, world[j.node], c.tol, `t=${pose.t} node ${j.node} matrix`);
        assert.deepEqual(j.position, j.matrix.slice(12, 15));
      }
      assert.deepEqual(pose.meshes.map((m) => [m.mesh, m.primitive, m.node]), skinnedPrims);
      for (const m of pose.meshes) {
        assertClose(m.positions, ref.skinnedPositions(gltf, world, m.node, m.primitive), c.tol, `t=${pose.t} mesh ${m.mesh}/${m.primitive}`);
      }
    });
  });
}

test("Fox.glb: --clip by name and by index pick the same clip; LoopRepeat wraps at the duration", (t) => {
  if (!haveModels) return t.skip(NO_MODELS);
  const file = path.join(models, "Fox.glb");
  const gltf = ref.readGltf(file);
  const duration = clipDuration(gltf, 1);
  const late = 0.3 + duration;
  const byName = sample(file, "--clip", "Walk", "--times", String(late));
  const byIndex = sample(file, "--clip", "1", "--times", String(late));
  assert.deepEqual(byName.times, byIndex.times);
  const world = ref.worldMatrices(gltf, ref.localPoses(gltf, 1, late - duration));
  for (const j of byName.times[0].joints) assertClose(j.matrix, world[j.node], 1e-4, `node ${j.node}`);
});

test("CesiumMan.gltf: three rescales skin weights that do not sum to 1", (t) => {
  // The validator reports 210 ACCESSOR_WEIGHTS_NON_NORMALIZED errors on this file (sums down to
  // 0.57); three's GLTFLoader calls normalizeSkinWeights(), and so does the reference. Skinning
  // with the raw weights instead would be far off: show that the difference is real.
  if (!haveModels) return t.skip(NO_MODELS);
  const file = path.join(models, "CesiumMan.gltf");
  const gltf = ref.readGltf(file);
  const weights = ref.accessor(gltf, gltf.json.meshes[0].primitives[0].attributes.WEIGHTS_0);
  const sums = weights.map((w) => w.reduce((a, b) => a + b, 0));
  const worst = sums.reduce((m, s) => Math.min(m, s), 1);
  assert.ok(worst < 0.6, `lowest weight sum ${worst}`);
  const out = sample(file, "--times", "0", "--vertices");
  const i = sums.indexOf(worst);
  const p = out.times[0].meshes[0].positions[i];
  const world = ref.worldMatrices(gltf, ref.localPoses(gltf, 0, 0));
  const meshNode = gltf.json.nodes.findIndex((n) => n.skin !== undefined);
  const normalized = ref.skinnedPositions(gltf, world, meshNode, 0)[i];
  assertClose(p, normalized, 1e-5, `vertex ${i}`);
  const raw = normalized.map((v) => v * worst); // every term scaled by the same missing sum
  assert.ok(ref.maxAbsDiff(p, raw) > 0.01, "unnormalized skinning would differ by more than 1 cm");
});
