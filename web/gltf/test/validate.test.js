"use strict";
// Tests of web/gltf/validate.js (node --test web/gltf/test/). Expected issues are derived from
// the files themselves (decoded here with Buffer), not from an earlier run of the script.

const { test, before, after } = require("node:test");
const assert = require("node:assert/strict");
const { spawnSync } = require("node:child_process");
const fs = require("node:fs");
const os = require("node:os");
const path = require("node:path");

const gltfDir = path.resolve(__dirname, "..");
const repoRoot = path.resolve(gltfDir, "../..");
const cli = path.join(gltfDir, "validate.js");
const models = path.resolve(repoRoot, "../shared/models/external-gltf");
const haveModels = fs.existsSync(path.join(models, "SimpleSkin.gltf"));
const NO_MODELS = `${models} is absent (the shared model corpus); skipped`;
const haveModules = fs.existsSync(path.join(gltfDir, "node_modules/gltf-validator"));

function run(...files) {
  const r = spawnSync(process.execPath, [cli, ...files], { encoding: "utf8", maxBuffer: 1 << 28 });
  const lines = r.stdout.split("\n").filter((l) => l !== "").map((l) => JSON.parse(l));
  return { status: r.status, lines, stderr: r.stderr };
}

// A one-triangle glTF with one data: URI buffer; `edit` changes its JSON before it is written.
function triangle(edit = () => {}) {
  const positions = Buffer.from(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]).buffer);
  const json = {
    asset: { version: "2.0" },
    scene: 0,
    scenes: [{ nodes: [0] }],
    nodes: [{ mesh: 0 }],
    meshes: [{ primitives: [{ attributes: { POSITION: 0 } }] }],
    buffers: [{ byteLength: 36, uri: "data:application/octet-stream;base64," + positions.toString("base64") }],
    bufferViews: [{ buffer: 0, byteLength: 36, target: 34962 }],
    accessors: [{ bufferView: 0, componentType: 5126, count: 3, type: "VEC3", min: [0, 0, 0], max: [1, 1, 0] }],
  };
  edit(json);
  return JSON.stringify(json);
}

// SimpleSkin.gltf with its data: URI buffers written out as files: buffer i goes to names[i]
// (a relative URI as written in the glTF; null keeps the data: URI), in folder `dir`.
function externalSimpleSkin(dir, names) {
  const json = JSON.parse(fs.readFileSync(path.join(models, "SimpleSkin.gltf"), "utf8"));
  json.buffers.forEach((b, i) => {
    if (!names[i]) return;
    const bytes = Buffer.from(b.uri.split(",")[1], "base64");
    const file = path.resolve(dir, decodeURIComponent(names[i]));
    fs.mkdirSync(path.dirname(file), { recursive: true });
    fs.writeFileSync(file, bytes);
    b.uri = names[i];
  });
  return json;
}

let tmp;
before(() => { tmp = fs.mkdtempSync(path.join(os.tmpdir(), "hanim-gltf-validate-")); });
after(() => { if (tmp) fs.rmSync(tmp, { recursive: true, force: true }); });

test("node_modules are installed (scripts/setup-web)", () => {
  assert.ok(haveModules, "web/gltf/node_modules/gltf-validator missing: run scripts/setup-web");
});

test("usage errors and unreadable files exit 2", () => {
  assert.equal(run().status, 2);
  assert.equal(run("--bogus", "x.gltf").status, 2);
  const missing = path.join(tmp, "missing.gltf");
  const good = path.join(tmp, "tri_ok.gltf");
  fs.writeFileSync(good, triangle());
  const r = run(good, missing);
  assert.equal(r.status, 2);
  assert.equal(r.lines.length, 2, "one line per file, also for the unreadable one");
  assert.equal(r.lines[0].errors, 0);
  assert.equal(r.lines[1].file, missing);
  assert.match(r.lines[1].error, /ENOENT/);
});

test("a clean one-triangle glTF: no issues, exit 0", () => {
  const file = path.join(tmp, "tri.gltf");
  fs.writeFileSync(file, triangle());
  const r = run(file);
  assert.equal(r.status, 0, r.stderr);
  assert.deepEqual(r.lines, [{ file, errors: 0, warnings: 0, infos: 0, hints: 0, messages: [] }]);
});

test("an accessor longer than its bufferView: an error at /accessors/0, exit 1", () => {
  // 1000 VEC3 floats = 12000 bytes, but the bufferView has 36.
  const file = path.join(tmp, "too_long.gltf");
  fs.writeFileSync(file, triangle((j) => { j.accessors[0].count = 1000; }));
  const r = run(file);
  assert.equal(r.status, 1);
  const [line] = r.lines;
  assert.ok(line.errors >= 1);
  const error = line.messages.find((m) => m.severity === "error");
  assert.equal(error.pointer, "/accessors/0");
  assert.equal(error.code, "ACCESSOR_TOO_LONG");
  assert.match(error.message, /12000/);
  // The counts are the messages, by severity: nothing is filtered.
  for (const [key, sev] of [["errors", "error"], ["warnings", "warning"], ["infos", "info"], ["hints", "hint"]]) {
    assert.equal(line[key], line.messages.filter((m) => m.severity === sev).length, key);
  }
});

test("a .glb that is JSON inside is an error (format from the extension)", () => {
  const file = path.join(tmp, "json_inside.glb");
  fs.writeFileSync(file, triangle());
  const r = run(file);
  assert.equal(r.status, 1);
  assert.ok(r.lines[0].errors >= 1);
  assert.ok(r.lines[0].messages.some((m) => m.severity === "error" && m.code.startsWith("GLB_")), JSON.stringify(r.lines[0]));
});

// JOINTS_0 / WEIGHTS_0 of SimpleSkin, decoded here: the validator warns about every joint
// component that is non-zero while its weight is 0 (ACCESSOR_JOINTS_USED_ZERO_WEIGHT), by
// element index vertex*4 + component.
function zeroWeightJointIndices() {
  const json = JSON.parse(fs.readFileSync(path.join(models, "SimpleSkin.gltf"), "utf8"));
  const prim = json.meshes[0].primitives[0];
  const read = (accIndex, size, getter) => {
    const a = json.accessors[accIndex];
    const view = json.bufferViews[a.bufferView];
    const buf = Buffer.from(json.buffers[view.buffer].uri.split(",")[1], "base64");
    const stride = view.byteStride || 4 * size;
    const out = [];
    for (let i = 0; i < a.count; i++) {
      const at = (view.byteOffset || 0) + (a.byteOffset || 0) + i * stride;
      out.push([0, 1, 2, 3].map((c) => buf[getter](at + c * size)));
    }
    return out;
  };
  const joints = read(prim.attributes.JOINTS_0, 2, "readUInt16LE");
  const weights = read(prim.attributes.WEIGHTS_0, 4, "readFloatLE");
  const indices = [];
  joints.forEach((j, v) => j.forEach((jc, c) => { if (jc !== 0 && weights[v][c] === 0) indices.push(v * 4 + c); }));
  return indices;
}

test("SimpleSkin.gltf: 0 errors, the zero-weight joint warnings the data implies", (t) => {
  if (!haveModels) return t.skip(NO_MODELS);
  const file = path.join(models, "SimpleSkin.gltf");
  const r = run(file);
  const [line] = r.lines;
  assert.equal(line.errors, 0);
  const expected = zeroWeightJointIndices(); // vertices 0 and 1: joints (0,1,..), weights (1,0,..)
  assert.deepEqual(expected, [1, 5]);
  const zeroWeight = line.messages.filter((m) => m.code === "ACCESSOR_JOINTS_USED_ZERO_WEIGHT");
  assert.deepEqual(zeroWeight.map((m) => Number(/index (\d+)/.exec(m.message)[1])), expected);
  for (const m of zeroWeight) {
    assert.equal(m.severity, "warning");
    assert.equal(m.pointer, "/meshes/0/primitives/0/attributes/JOINTS_0");
  }
  // What 2.0.0-dev.3.10 reports besides: one hint (bufferView 2, shared by JOINTS_0 and
  // WEIGHTS_0, has no target). Warnings make the exit status 1.
  assert.deepEqual([line.warnings, line.infos, line.hints], [expected.length, 0, 1]);
  assert.equal(r.status, 1);
});

test("external .bin files beside the model are read, also in a subfolder and percent-encoded", (t) => {
  if (!haveModels) return t.skip(NO_MODELS);
  const dir = path.join(tmp, "external");
  fs.mkdirSync(dir);
  const json = externalSimpleSkin(dir, ["indices.bin", "bin/positions%20and%20joints.bin", "ibm.bin", null]);
  const file = path.join(dir, "SimpleSkin.gltf");
  fs.writeFileSync(file, JSON.stringify(json));
  assert.ok(fs.existsSync(path.join(dir, "bin/positions and joints.bin")));
  const [line] = run(file).lines;
  assert.deepEqual(line.messages.filter((m) => m.code === "IO_ERROR"), []);
  // The data are the same bytes as the embedded file: the same findings.
  assert.deepEqual([line.errors, line.warnings, line.infos, line.hints], [0, 2, 0, 1]);
  // A missing one is an IO_ERROR at its URI.
  fs.rmSync(path.join(dir, "ibm.bin"));
  const [missing] = run(file).lines;
  const io = missing.messages.filter((m) => m.code === "IO_ERROR");
  assert.deepEqual(io.map((m) => [m.severity, m.pointer]), [["error", "/buffers/2/uri"]]);
});

test("URIs leaving the model's folder are refused (IO_ERROR), even when the file exists", (t) => {
  if (!haveModels) return t.skip(NO_MODELS);
  const dir = path.join(tmp, "escape", "model");
  fs.mkdirSync(dir, { recursive: true });
  const json = externalSimpleSkin(dir, ["../outside.bin", null, null, null]);
  const outside = path.join(tmp, "escape", "outside.bin");
  assert.ok(fs.existsSync(outside), "the escaping buffer was written, so only the refusal stops it");
  json.buffers[2].uri = "file://" + path.join(tmp, "escape", "outside.bin");
  fs.symlinkSync(outside, path.join(dir, "link.bin"));
  json.buffers[3].uri = "link.bin";
  const file = path.join(dir, "escape.gltf");
  fs.writeFileSync(file, JSON.stringify(json));
  const r = run(file);
  assert.equal(r.status, 1);
  const io = r.lines[0].messages.filter((m) => m.code === "IO_ERROR");
  assert.deepEqual(io.map((m) => m.pointer).sort(), ["/buffers/0/uri", "/buffers/2/uri", "/buffers/3/uri"]);
  for (const m of io) {
    assert.equal(m.severity, "error");
    assert.match(m.message, /refused/);
  }
});

// The index of the VRM extension in the file's own extensionsUsed, read from the GLB JSON chunk.
function extensionsUsed(file) {
  const bytes = fs.readFileSync(file);
  const jsonLength = bytes.readUInt32LE(12);
  return JSON.parse(bytes.subarray(20, 20 + jsonLength).toString("utf8")).extensionsUsed || [];
}

for (const [name, extension] of [["debug_robot.vrm", "VRMC_vrm"], ["cool_loops.vrm", "VRM"]]) {
  test(`${name}: read as GLB, no errors, ${extension} reported as an unsupported extension`, (t) => {
    if (!haveModels) return t.skip(NO_MODELS);
    const file = path.join(models, name);
    const [line] = run(file).lines;
    assert.equal(line.errors, 0, JSON.stringify(line.messages.filter((m) => m.severity === "error")));
    const index = extensionsUsed(file).indexOf(extension);
    assert.ok(index >= 0);
    const unsupported = line.messages.filter((m) => m.code === "UNSUPPORTED_EXTENSION" && m.pointer === `/extensionsUsed/${index}`);
    assert.equal(unsupported.length, 1, JSON.stringify(line.messages.slice(0, 5)));
    assert.equal(unsupported[0].severity, "info");
    assert.match(unsupported[0].message, new RegExp(`'${extension}'`));
  });
}

test("cool_loops.vrm (VRM 0.x): the extension name \"VRM\" has no vendor prefix: a warning", (t) => {
  if (!haveModels) return t.skip(NO_MODELS);
  const r = run(path.join(models, "cool_loops.vrm"));
  const bad = r.lines[0].messages.filter((m) => m.code === "INVALID_EXTENSION_NAME_FORMAT");
  assert.deepEqual(bad.map((m) => [m.severity, m.pointer]), [["warning", "/extensionsUsed/0"]]);
  assert.equal(r.status, 1);
});
