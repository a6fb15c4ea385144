"use strict";
// The tests' own reading of glTF files, written from the glTF 2.0 specification and sharing no
// code with three.js or the validator: the JSON of .gltf / .glb / .vrm, accessors, node
// hierarchies, LINEAR / STEP animation sampling and linear-blend skinning. The tests compare
// three_sample.js's output with what this computes; it is deliberately small and plain.
//
// Matrices are 16 numbers, column-major (the glTF and three.js layout): element (row r, col c)
// is m[c * 4 + r], the translation is m[12..14].

const fs = require("node:fs");
const path = require("node:path");

// ---- files -------------------------------------------------------------------------------

// {json, buffers: [Buffer]} of a .gltf (data: URIs or files beside it) or a GLB (.glb, .vrm,
// .vrma): 12-byte header "glTF", version, length, then chunks of (length, type, bytes).
function readGltf(file) {
  const bytes = fs.readFileSync(file);
  let json;
  let bin = null;
  if (bytes.readUInt32LE(0) === 0x46546c67) {
    let at = 12;
    while (at + 8 <= bytes.length) {
      const length = bytes.readUInt32LE(at);
      const type = bytes.readUInt32LE(at + 4);
      const chunk = bytes.subarray(at + 8, at + 8 + length);
      if (type === 0x4e4f534a) json = JSON.parse(chunk.toString("utf8"));
      else if (type === 0x004e4942) bin = chunk;
      at += 8 + length;
    }
  } else {
    json = JSON.parse(bytes.toString("utf8"));
  }
  const buffers = (json.buffers || []).map((b, i) => {
    if (b.uri === undefined) {
      if (i !== 0 || bin === null) throw new Error(`buffer ${i} has no uri and there is no GLB BIN chunk`);
      return bin;
    }
    const m = /^data:[^,]*;base64,(.*)$/s.exec(b.uri);
    if (m) return Buffer.from(m[1], "base64");
    return fs.readFileSync(path.join(path.dirname(file), decodeURIComponent(b.uri)));
  });
  return { json, buffers };
}

const COMPONENTS = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4, MAT2: 4, MAT3: 9, MAT4: 16 };
// componentType -> [byte size, DataView getter, normalisation divisor]
const COMPONENT = {
  5120: [1, "getInt8", 127],
  5121: [1, "getUint8", 255],
  5122: [2, "getInt16", 32767],
  5123: [2, "getUint16", 65535],
  5125: [4, "getUint32", 0],
  5126: [4, "getFloat32", 0],
};

// Accessor `index` as an array of elements, each an array of numbers (normalized integers
// turned into floats as the spec says: max(c / divisor, -1)). Sparse accessors are not handled.
function accessor(gltf, index) {
  const a = gltf.json.accessors[index];
  if (a.sparse) throw new Error(`accessor ${index}: sparse accessors are not handled by the test reader`);
  const n = COMPONENTS[a.type];
  const [size, getter, divisor] = COMPONENT[a.componentType];
  const out = [];
  if (a.bufferView === undefined) {
    for (let i = 0; i < a.count; i++) out.push(new Array(n).fill(0));
    return out;
  }
  const view = gltf.json.bufferViews[a.bufferView];
  const buf = gltf.buffers[view.buffer];
  const dv = new DataView(buf.buffer, buf.byteOffset, buf.byteLength);
  const stride = view.byteStride || n * size;
  const start = (view.byteOffset || 0) + (a.byteOffset || 0);
  for (let i = 0; i < a.count; i++) {
    const element = [];
    for (let c = 0; c < n; c++) {
      const v = dv[getter](start + i * stride + c * size, true);
      element.push(a.normalized && divisor ? Math.max(v / divisor, -1) : v);
    }
    out.push(element);
  }
  return out;
}

// ---- matrices and quaternions (quaternions are [x, y, z, w], as glTF stores them) ----------

function multiply(a, b) {
  const m = new Array(16).fill(0);
  for (let c = 0; c < 4; c++)
    for (let r = 0; r < 4; r++)
      for (let k = 0; k < 4; k++) m[c * 4 + r] += a[k * 4 + r] * b[c * 4 + k];
  return m;
}

function transformPoint(m, p) {
  return [0, 1, 2].map((r) => m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r]);
}

function normalize(q) {
  const len = Math.hypot(...q);
  return q.map((v) => v / len);
}

// The rotation matrix of the unit quaternion q (glTF spec, "Transformations").
function rotationMatrix(q) {
  const [x, y, z, w] = q;
  return [
    1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w), 0,
    2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w), 0,
    2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y), 0,
    0, 0, 0, 1,
  ];
}

// T · R · S
function composeTRS(t, q, s) {
  const m = rotationMatrix(q);
  for (let c = 0; c < 3; c++) for (let r = 0; r < 3; r++) m[c * 4 + r] *= s[c];
  m[12] = t[0];
  m[13] = t[1];
  m[14] = t[2];
  return m;
}

// Spherical linear interpolation, shortest path (glTF spec, Appendix "Interpolation").
function slerp(a, b, u) {
  let d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  let bb = b;
  if (d < 0) {
    d = -d;
    bb = b.map((v) => -v);
  }
  if (d > 1 - 1e-12) return a.map((v, i) => v + u * (bb[i] - v));
  const theta = Math.acos(Math.min(1, d));
  const s = Math.sin(theta);
  const ka = Math.sin((1 - u) * theta) / s;
  const kb = Math.sin(u * theta) / s;
  return a.map((v, i) => ka * v + kb * bb[i]);
}

// ---- animation and hierarchy -----------------------------------------------------------------

// The local T, R, S of every node, with animation `animIndex` (or none: -1) sampled at time t.
// Rotations come out normalized: the spec requires unit quaternions, files are often a few 1e-4
// off, and a viewer normalizing them or not is the difference the tests' tolerances allow for.
// Times outside the keyframes clamp to the first / last key. CUBICSPLINE and weights channels
// are not handled.
function localPoses(gltf, animIndex, t) {
  const poses = gltf.json.nodes.map((n) => ({
    matrix: n.matrix || null,
    t: n.translation || [0, 0, 0],
    r: n.rotation || [0, 0, 0, 1],
    s: n.scale || [1, 1, 1],
  }));
  if (animIndex >= 0) {
    const anim = gltf.json.animations[animIndex];
    for (const channel of anim.channels) {
      const sampler = anim.samplers[channel.sampler];
      const pathName = channel.target.path;
      if (pathName === "weights") throw new Error("weights channels are not handled by the test reader");
      if (sampler.interpolation === "CUBICSPLINE") throw new Error("CUBICSPLINE is not handled by the test reader");
      const value = sampleChannel(accessor(gltf, sampler.input).map((e) => e[0]), accessor(gltf, sampler.output),
        sampler.interpolation || "LINEAR", pathName === "rotation", t);
      poses[channel.target.node][{ translation: "t", rotation: "r", scale: "s" }[pathName]] = value;
    }
  }
  for (const p of poses) p.r = normalize(p.r);
  return poses;
}

function sampleChannel(times, values, interpolation, isRotation, t) {
  if (t <= times[0]) return values[0];
  const last = times.length - 1;
  if (t >= times[last]) return values[last];
  let k = 0;
  while (times[k + 1] <= t) k++;
  if (interpolation === "STEP") return values[k];
  const u = (t - times[k]) / (times[k + 1] - times[k]);
  if (isRotation) return slerp(values[k], values[k + 1], u);
  return values[k].map((v, i) => v + u * (values[k + 1][i] - v));
}

// World matrices of all nodes of the default scene (nodes outside it: undefined).
function worldMatrices(gltf, poses) {
  const json = gltf.json;
  const world = new Array(json.nodes.length);
  const visit = (index, parent) => {
    const p = poses[index];
    const local = p.matrix || composeTRS(p.t, p.r, p.s);
    world[index] = parent ? multiply(parent, local) : local;
    for (const child of json.nodes[index].children || []) visit(child, world[index]);
  };
  const scene = json.scenes[json.scene || 0];
  for (const root of scene.nodes) visit(root, null);
  return world;
}

// Linear-blend skinning of primitive `primIndex` of node `nodeIndex`'s mesh by its skin: world
// position = sum_k w_k · world(joint_k) · IBM_k · p, weights rescaled to sum 1 (JOINTS_0 /
// WEIGHTS_0 only). The mesh node's own transform does not apply (spec: "Skins"). Static morph
// target weights (node.weights, else mesh.weights) are applied first.
function skinnedPositions(gltf, world, nodeIndex, primIndex) {
  const json = gltf.json;
  const node = json.nodes[nodeIndex];
  const skin = json.skins[node.skin];
  const prim = json.meshes[node.mesh].primitives[primIndex];
  const ibm = skin.inverseBindMatrices === undefined
    ? skin.joints.map(() => composeTRS([0, 0, 0], [0, 0, 0, 1], [1, 1, 1]))
    : accessor(gltf, skin.inverseBindMatrices);
  const jointMatrices = skin.joints.map((j, k) => multiply(world[j], ibm[k]));
  const positions = morphed(gltf, node, prim);
  const joints = accessor(gltf, prim.attributes.JOINTS_0);
  const weights = accessor(gltf, prim.attributes.WEIGHTS_0);
  return positions.map((p, i) => {
    const sum = weights[i].reduce((a, b) => a + b, 0);
    const out = [0, 0, 0];
    for (let k = 0; k < 4; k++) {
      const w = weights[i][k] / sum;
      if (w === 0) continue;
      const q = transformPoint(jointMatrices[joints[i][k]], p);
      for (let c = 0; c < 3; c++) out[c] += w * q[c];
    }
    return out;
  });
}

function morphed(gltf, node, prim) {
  const positions = accessor(gltf, prim.attributes.POSITION);
  const weights = node.weights || gltf.json.meshes[node.mesh].weights || [];
  (prim.targets || []).forEach((target, k) => {
    if (!weights[k] || target.POSITION === undefined) return;
    accessor(gltf, target.POSITION).forEach((d, i) => {
      for (let c = 0; c < 3; c++) positions[i][c] += weights[k] * d[c];
    });
  });
  return positions;
}

// Largest absolute difference between two equally shaped (nested) number arrays.
function maxAbsDiff(a, b) {
  if (Array.isArray(a)) {
    if (!Array.isArray(b) || a.length !== b.length) throw new Error(`shape differs: ${a.length} vs ${b && b.length}`);
    return a.reduce((m, v, i) => Math.max(m, maxAbsDiff(v, b[i])), 0);
  }
  return Math.abs(a - b);
}

module.exports = {
  readGltf, accessor, multiply, transformPoint, normalize, rotationMatrix, composeTRS, slerp,
  localPoses, worldMatrices, skinnedPositions, maxAbsDiff,
};
