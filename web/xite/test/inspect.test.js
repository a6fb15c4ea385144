"use strict";
// Tests of web/xite/inspect.js (node --test web/xite/test/). X_ITE costs seconds of start-up per
// process, so all files are loaded by ONE run of the CLI in before(); the tests check its JSON.

const { test, before, after } = require("node:test");
const assert = require("node:assert/strict");
const { spawnSync } = require("node:child_process");
const fs = require("node:fs");
const os = require("node:os");
const path = require("node:path");

const here = __dirname;
const xiteDir = path.resolve(here, "..");
const repoRoot = path.resolve(xiteDir, "../..");
const cli = path.join(xiteDir, "inspect.js");
const humanoid1 = path.resolve(repoRoot, "../shared/models/external/hier2x3d/Humanoid1.x3d");

const EPS = 1e-6;
const HALF_PI = Math.PI / 2;

function header(body) {
  return `<?xml version="1.0" encoding="UTF-8"?>
<X3D profile='Interchange' version='4.0'>
<head><component name='HAnim' level='1'/></head>
<Scene>
${body}
</Scene>
</X3D>
`;
}

// Three joints. By hand (column vectors, p' = M·p):
//   J0 humanoid_root: centre (0,0,0), rotation 90° about +Z           (x,y,z) -> (-y, x, z)
//   J1 sacroiliac:    centre (0,1,0), rotation 90° about +X about (0,1,0)
//   J2 vl5:           centre (0,2,0)
// J1's centre (0,1,0) is moved only by J0: Rz90·(0,1,0) = (-1,0,0).
// J2's centre (0,2,0): J1 gives (0,1,0) + Rx90·(0,1,0) = (0,1,0) + (0,0,1) = (0,1,1); J0 gives (-1,0,1).
// The humanoid itself is translated by (0,0,3) and sits in a Transform translated by (2,0,0):
// world = humanoid-relative + (2,0,3). Humanoid-relative excludes the humanoid's own transform.
// J1's humanoid-relative matrix is Rz90 · T(c)·Rx90·T(−c); its translation column is
// Rz90·(c − Rx90·c) = Rz90·(0,1,−1) = (−1,0,−1).
const staticFile = header(`
<Transform translation='2 0 0'>
  <HAnimHumanoid DEF='H' name='hand_made' version='2.0' translation='0 0 3'>
    <HAnimJoint DEF='J0' name='humanoid_root' containerField='skeleton' center='0 0 0' rotation='0 0 1 ${HALF_PI}'>
      <HAnimJoint DEF='J1' name='sacroiliac' center='0 1 0' rotation='1 0 0 ${HALF_PI}'>
        <HAnimJoint DEF='J2' name='vl5' center='0 2 0'/>
      </HAnimJoint>
    </HAnimJoint>
    <HAnimJoint USE='J0' containerField='joints'/>
    <HAnimJoint USE='J1' containerField='joints'/>
    <HAnimJoint USE='J2' containerField='joints'/>
  </HAnimHumanoid>
</Transform>`);

const unknownNodeFile = header(`
<Transform>
  <NoSuchNodeType DEF='X'/>
</Transform>`);

// J0 turns about +Z from 0 to 90° over a 2 s looping cycle (keys 0 and 1), so at time T the angle
// is 90°·fract(T/2): T = 0.5 -> 22.5°, T = 1.5 -> 67.5°. J1's centre (0,1,0) then sits at
// (−sin a, cos a, 0). Slerp between two rotations about the same axis is linear in the angle.
const animFile = header(`
<HAnimHumanoid DEF='H' name='animated' version='2.0'>
  <HAnimJoint DEF='J0' name='humanoid_root' containerField='skeleton'>
    <HAnimJoint DEF='J1' name='sacroiliac' center='0 1 0'/>
  </HAnimJoint>
  <HAnimJoint USE='J0' containerField='joints'/>
  <HAnimJoint USE='J1' containerField='joints'/>
</HAnimHumanoid>
<TimeSensor DEF='Clock' cycleInterval='2' loop='true'/>
<OrientationInterpolator DEF='Turn' key='0 1' keyValue='0 0 1 0  0 0 1 ${HALF_PI}'/>
<ROUTE fromNode='Clock' fromField='fraction_changed' toNode='Turn' toField='set_fraction'/>
<ROUTE fromNode='Turn' fromField='value_changed' toNode='J0' toField='set_rotation'/>`);

// The same turn, but its TimeSensor waits for a TouchSensor (startTime and stopTime in 1970):
// without --start it never runs; `--start Touched` sets startTime to now, the stopTime 0, now
// before the start, is ignored, and the loop runs: J0's angle is again 90°·fract(T/2).
const touchFile = header(`
<Transform DEF='Turned'/>
<TimeSensor DEF='Touched' cycleInterval='2' loop='true' startTime='-1' stopTime='0'/>
<OrientationInterpolator DEF='Turn' key='0 1' keyValue='0 0 1 0  0 0 1 ${HALF_PI}'/>
<ROUTE fromNode='Touched' fromField='fraction_changed' toNode='Turn' toField='set_fraction'/>
<ROUTE fromNode='Turn' fromField='value_changed' toNode='Turned' toField='set_rotation'/>`);

const TIMES = [1.5, 0.5];

let tmp;
let results; // file path -> JSON object
let run;
const files = {};

function assertVecClose(actual, expected, what) {
  assert.equal(actual.length, expected.length, what);
  for (let i = 0; i < expected.length; ++i)
    assert.ok(Math.abs(actual[i] - expected[i]) <= EPS, `${what}: [${actual}] differs from [${expected}] at ${i}`);
}

function jointByName(list, name) {
  const j = list.find((x) => x.name === name);
  assert.ok(j, `joint ${name} reported`);
  return j;
}

before(() => {
  assert.ok(
    fs.existsSync(path.join(xiteDir, "node_modules", "x_ite-node")),
    "web/xite/node_modules is missing: run scripts/setup (or scripts/setup-web) first",
  );
  tmp = fs.mkdtempSync(path.join(os.tmpdir(), "hanim-xite-test-"));
  for (const [name, text] of Object.entries({ static: staticFile, unknown: unknownNodeFile, anim: animFile, touch: touchFile })) {
    files[name] = path.join(tmp, `${name}.x3d`);
    fs.writeFileSync(files[name], text);
  }
  const args = [cli, "--xml", ...TIMES.flatMap((t) => ["--time", String(t)])];
  args.push("--start", "Touched", "--field", "Turned.rotation", "--field", "Nobody.rotation");
  args.push(files.static, files.unknown, files.anim, files.touch);
  if (fs.existsSync(humanoid1)) args.push(humanoid1);
  run = spawnSync(process.execPath, args, { encoding: "utf8", maxBuffer: 256 << 20, timeout: 300_000 });
  assert.equal(run.error, undefined, `inspect.js did not run: ${run.error}`);
  const lines = run.stdout.split("\n").filter((l) => l.trim());
  results = {};
  for (const line of lines) {
    const r = JSON.parse(line);
    results[r.file] = r;
  }
});

after(() => {
  if (tmp) fs.rmSync(tmp, { recursive: true, force: true });
});

test("one JSON object per file, all loaded", () => {
  const expected = 4 + (fs.existsSync(humanoid1) ? 1 : 0);
  assert.equal(Object.keys(results).length, expected, `stdout: ${run.stdout.slice(0, 500)}\nstderr: ${run.stderr}`);
  assert.equal(run.status, 0, run.stderr);
  for (const r of Object.values(results)) assert.equal(r.ok, true, r.file);
});

test("hand-made humanoid: joint centres and matrices", () => {
  const r = results[files.static];
  assert.deepEqual(r.errors, []);
  assert.deepEqual(r.warnings, []);
  assert.equal(r.nodeCounts.HAnimJoint, 3);
  assert.equal(r.nodeCounts.HAnimHumanoid, 1);
  assert.equal(r.humanoids.length, 1);
  const h = r.humanoids[0];
  assert.equal(h.name, "hand_made");
  assert.equal(h.jointsFieldCount, 3);
  assert.deepEqual(h.joints.map((j) => j.name), ["humanoid_root", "sacroiliac", "vl5"]);
  assert.deepEqual(h.skeleton.map((j) => [j.name, j.parent, j.depth]), [
    ["humanoid_root", null, 0],
    ["sacroiliac", "humanoid_root", 1],
    ["vl5", "sacroiliac", 2],
  ]);
  const expectHumanoid = { humanoid_root: [0, 0, 0], sacroiliac: [-1, 0, 0], vl5: [-1, 0, 1] };
  for (const list of [h.joints, h.skeleton]) {
    for (const [name, c] of Object.entries(expectHumanoid)) {
      const j = jointByName(list, name);
      assertVecClose(j.centerHumanoid, c, `${name} centre (humanoid)`);
      assertVecClose(j.centerWorld, [c[0] + 2, c[1], c[2] + 3], `${name} centre (world)`);
    }
  }
  // Column-vector form: rotation Rz90 in the upper-left block, translation in the last column.
  const root = jointByName(h.joints, "humanoid_root");
  const rz90 = [
    [0, -1, 0, 0],
    [1, 0, 0, 0],
    [0, 0, 1, 0],
    [0, 0, 0, 1],
  ];
  rz90.forEach((row, i) => assertVecClose(root.matrixHumanoid[i], row, `humanoid_root matrixHumanoid row ${i}`));
  rz90.forEach((row, i) =>
    assertVecClose(root.matrixWorld[i], [row[0], row[1], row[2], [2, 0, 3, 1][i]], `humanoid_root matrixWorld row ${i}`),
  );
  const sacro = jointByName(h.joints, "sacroiliac");
  assertVecClose(sacro.matrixHumanoid.map((row) => row[3]), [-1, 0, -1, 1], "sacroiliac translation column");
  assertVecClose(h.matrixWorld.map((row) => row[3]), [2, 0, 3, 1], "humanoid world translation");
  assert.match(r.xml, /<HAnimHumanoid DEF='H'/);
});

test("unknown node is reported", () => {
  const r = results[files.unknown];
  const all = [...r.errors, ...r.warnings];
  assert.ok(all.some((m) => m.includes("NoSuchNodeType")), `messages: ${JSON.stringify(all)}`);
});

test("animation: authored pose, then the interpolated pose at each --time", () => {
  const r = results[files.anim];
  assert.deepEqual(r.errors, []);
  assert.equal(r.routeCount, 2);
  // Before time runs: the authored pose (J0 not rotated).
  assertVecClose(jointByName(r.humanoids[0].skeleton, "sacroiliac").centerWorld, [0, 1, 0], "authored sacroiliac");
  assert.equal(r.poses.length, TIMES.length);
  const seen = [];
  TIMES.forEach((T, i) => {
    const pose = r.poses[i];
    assert.equal(pose.time, T, "poses are in the order of --time");
    const clock = pose.timeSensors.find((s) => s.DEF === "Clock");
    assert.ok(clock && clock.isActive, "Clock runs");
    assert.ok(Math.abs(clock.fraction - (T / 2 - Math.floor(T / 2))) <= EPS, `fraction at ${T}: ${clock.fraction}`);
    const a = HALF_PI * (T / 2 - Math.floor(T / 2));
    const p = jointByName(pose.humanoids[0].joints, "sacroiliac").centerWorld;
    assertVecClose(p, [-Math.sin(a), Math.cos(a), 0], `sacroiliac at T=${T}`);
    seen.push(p);
  });
  assert.ok(Math.abs(seen[0][0] - seen[1][0]) > 0.1, "the two times give different positions");
});

test("--start starts a TimeSensor as a TouchSensor would; --field reports a field", () => {
  const r = results[files.touch];
  assert.deepEqual(r.errors, []);
  assert.equal(r.notStarted, undefined);
  assert.deepEqual(results[files.anim].notStarted, ["Touched"], "a file without it says so");
  TIMES.forEach((T, i) => {
    const pose = r.poses[i];
    const clock = pose.timeSensors.find((s) => s.DEF === "Touched");
    assert.ok(clock && clock.isActive, `Touched runs at ${T} (its stopTime 0 is ignored)`);
    const a = HALF_PI * (T / 2 - Math.floor(T / 2));
    const rot = pose.fields["Turned.rotation"];
    assert.ok(Math.abs(rot[3] - a) <= EPS, `angle at T=${T}: ${rot}`);
    assertVecClose(rot.slice(0, 3), [0, 0, 1], `axis at T=${T}`);
    assert.equal(pose.fields["Nobody.rotation"], null);
  });
});

test("corpus: hier2x3d/Humanoid1.x3d has 18 joints and no errors", (t) => {
  if (!fs.existsSync(humanoid1)) return t.skip(`${humanoid1} not present`);
  const r = results[humanoid1];
  assert.deepEqual(r.errors, []);
  assert.equal(r.humanoids.length, 1);
  const h = r.humanoids[0];
  assert.equal(h.jointsFieldCount, 18);
  assert.equal(h.skeleton.length, 18);
  assert.deepEqual(h.jointsNotInSkeleton, []);
  for (const j of h.joints) assert.equal(j.centerWorld.length, 3, j.name);
});
