"use strict";
// Headless X_ITE (x_ite-node) for inspecting X3D files: environment fixes, a controllable clock,
// console capture, loading, and H-Anim joint matrices computed from X_ITE's own node matrices.
//
// Matrices: X_ITE stores 4x4 matrices for row vectors (p' = p·M, translation in elements 12..14).
// Everything this module returns is in column-vector form (p' = M·p): 4 rows, translation in the
// last column. All composition is done with X_ITE's own Matrix4 in its row form and transposed
// only when written out.

const path = require("path");
const url = require("url");

// ---------------------------------------------------------------------------------------------
// Environment (must run before x_ite-node is required).

if (typeof globalThis.Float16Array === "undefined") {
  // X_ITE 15 only tests for the name; Node 20 has no Float16Array.
  globalThis.Float16Array = class Float16Array extends Uint16Array {};
}
if (typeof Promise.withResolvers !== "function") {
  // Used by X_ITE when loading an EXTERNPROTO or an Inline; missing in Node 20.
  Promise.withResolvers = function withResolvers() {
    let resolve, reject;
    const promise = new this((res, rej) => {
      resolve = res;
      reject = rej;
    });
    return { promise, resolve, reject };
  };
}

// A clock we can stop: X_ITE reads time only through Date.now() (X3DTimeContext). While
// `frozenMs` is set, Date.now() returns it, so every TimeSensor that starts during a load starts
// at exactly the same instant, and we can later put the browser at "start + T".
const realDateNow = Date.now.bind(Date);
let frozenMs = null;
Date.now = () => (frozenMs === null ? realDateNow() : frozenMs);

// Console capture. X_ITE reports parse problems, unknown nodes/fields, deprecated fields etc.
// through console.error / console.warn (and a few notes through console.log / console.info).
// Nothing X_ITE prints may reach our stdout, which carries the JSON.
const realConsole = {
  log: console.log.bind(console),
  info: console.info.bind(console),
  warn: console.warn.bind(console),
  error: console.error.bind(console),
  debug: console.debug.bind(console),
};
let sink = null; // { errors: [], warnings: [], messages: [] } while a file is being processed

function formatArgs(args) {
  return args
    .map((a) => {
      if (a instanceof Error) return a.message || String(a);
      if (typeof a === "string") return a;
      try {
        return String(a);
      } catch {
        return Object.prototype.toString.call(a);
      }
    })
    .join(" ");
}

function captureTo(kind) {
  return (...args) => {
    const text = formatArgs(args);
    if (sink) sink[kind].push(text);
    else realConsole.error(`[x_ite ${kind}] ${text}`);
  };
}
console.error = captureTo("errors");
console.warn = captureTo("warnings");
console.log = captureTo("messages");
console.info = captureTo("messages");
console.debug = captureTo("messages");

let X3D = null;
function loadX3D() {
  if (!X3D) X3D = require("x_ite-node");
  return X3D;
}

const PROCESS_EVENTS = Symbol.for("X_ITE.X3DRoutingContext.processEvents");

// ---------------------------------------------------------------------------------------------
// Browser

async function createBrowser() {
  const X = loadX3D();
  const previous = sink;
  sink = { errors: [], warnings: [], messages: [] };
  try {
    const canvas = X.createBrowser();
    const browser = canvas.browser;
    // Let the browser finish its own start-up (it initialises asynchronously).
    // (x_ite-node browsers are usable right away; nextFrame() would wait for a rendered frame.)
    return { X, browser, startupOutput: sink };
  } finally {
    sink = previous;
  }
}

function disposeBrowser(browser) {
  try {
    browser.dispose?.();
  } catch {
    /* ignore */
  }
}

// ---------------------------------------------------------------------------------------------
// Matrices

function toRows(m) {
  // X_ITE row-vector Matrix4 -> column-vector rows (transpose).
  const rows = [];
  for (let r = 0; r < 4; ++r) rows.push([m[r], m[4 + r], m[8 + r], m[12 + r]]);
  return rows;
}

function vec3(v) {
  return [v.x, v.y, v.z];
}

function hasType(node, typeName) {
  const c = X3D.X3DConstants[typeName];
  return c !== undefined && node.getType().includes(c);
}

function localMatrixOf(node) {
  // X_ITE's own local matrix for every transforming node that has one: Transform, HAnimJoint,
  // HAnimSite, HAnimHumanoid (its internal Transform), and anything else exposing getMatrix().
  if (typeof node.getMatrix === "function") {
    const m = node.getMatrix();
    if (m && m.length === 16) return m;
  }
  return null;
}

// Child node fields through which a render traversal descends, by node kind. We follow what
// X_ITE renders: Switch only the chosen child, LOD all levels (the LOD choice depends on the
// viewer), HAnimHumanoid its skeleton (the skin and viewpoints carry no joints).
function nodesOfField(field) {
  if (!field) return [];
  const type = field.getType();
  if (type === X3D.X3DConstants.SFNode) {
    const n = field.getValue();
    return n ? [n] : [];
  }
  if (type === X3D.X3DConstants.MFNode) {
    const out = [];
    for (const sf of field) {
      const n = sf?.getValue?.();
      if (n) out.push(n);
    }
    return out;
  }
  return [];
}

function fieldOf(node, name) {
  try {
    return node.getField(name);
  } catch {
    return null;
  }
}

function childNodes(node) {
  if (hasType(node, "HAnimHumanoid")) return nodesOfField(fieldOf(node, "skeleton"));
  if (hasType(node, "Switch")) {
    const children = nodesOfField(fieldOf(node, "children"));
    const which = fieldOf(node, "whichChoice")?.getValue() ?? -1;
    return which >= 0 && which < children.length ? [children[which]] : [];
  }
  return ["children", "level", "choice"].flatMap((name) => nodesOfField(fieldOf(node, name)));
}

function protoBodyRoots(node) {
  if (!hasType(node, "X3DPrototypeInstance")) return null;
  const body = node.getBody?.();
  if (!body) return [];
  return Array.from(body.getRootNodes()).map((sf) => sf?.getValue?.()).filter(Boolean);
}

// ---------------------------------------------------------------------------------------------
// Scene inspection

function countNodes(scene) {
  // Every distinct node reachable through SFNode/MFNode fields from the root nodes (and from
  // PROTO bodies, counted separately), by type name.
  const counts = {};
  const protoCounts = {};
  const seen = new Set();
  const stack = [];
  for (const sf of scene.getRootNodes()) {
    const n = sf?.getValue?.();
    if (n) stack.push([n, false]);
  }
  while (stack.length) {
    const [node, inProto] = stack.pop();
    if (seen.has(node)) continue;
    seen.add(node);
    const table = inProto ? protoCounts : counts;
    const name = node.getTypeName();
    table[name] = (table[name] ?? 0) + 1;
    for (const field of node.getFields()) {
      const type = field.getType();
      if (type === X3D.X3DConstants.SFNode) {
        const n = field.getValue();
        if (n) stack.push([n, inProto]);
      } else if (type === X3D.X3DConstants.MFNode) {
        for (const sf of field) {
          const n = sf?.getValue?.();
          if (n) stack.push([n, inProto]);
        }
      }
    }
    const roots = protoBodyRoots(node);
    if (roots) for (const n of roots) stack.push([n, true]);
  }
  const sort = (o) => Object.fromEntries(Object.entries(o).sort(([a], [b]) => a.localeCompare(b)));
  const total = Object.values(counts).reduce((a, b) => a + b, 0);
  return { nodeCounts: sort(counts), nodeTotal: total, protoBodyNodeCounts: sort(protoCounts) };
}

function findHumanoids(scene) {
  // Walk the render graph from the roots, keeping the world matrix (row form), and return every
  // HAnimHumanoid with the world matrix of its parent.
  const found = [];
  const visit = (node, parentWorld, depth) => {
    if (depth > 10000) return;
    if (hasType(node, "HAnimHumanoid")) {
      found.push({ node, parentWorld: parentWorld.copy() });
      return; // nested humanoids inside a skeleton are not a thing X_ITE supports
    }
    let world = parentWorld;
    const local = localMatrixOf(node);
    if (local) world = parentWorld.copy().multLeft(local);
    const roots = protoBodyRoots(node);
    const kids = roots ?? childNodes(node);
    for (const k of kids) visit(k, world, depth + 1);
  };
  for (const sf of scene.getRootNodes()) {
    const n = sf?.getValue?.();
    if (n) visit(n, new X3D.Matrix4(), 0);
  }
  return found;
}

function jointRecord(jointNode, relHumanoid, world, extra) {
  const center = jointNode.getField("center").getValue();
  const c = new X3D.Vector3(center.x, center.y, center.z);
  const cw = world.multVecMatrix(c.copy());
  const ch = relHumanoid.multVecMatrix(c.copy());
  return {
    name: jointNode.getField("name").getValue(),
    DEF: jointNode.getName() || null,
    ...extra,
    center: vec3(center),
    centerHumanoid: vec3(ch),
    centerWorld: vec3(cw),
    matrixHumanoid: toRows(relHumanoid),
    matrixWorld: toRows(world),
  };
}

function inspectHumanoid({ node: humanoid, parentWorld }) {
  const hLocal = humanoid.getMatrix();
  const hWorld = parentWorld.copy().multLeft(hLocal);

  // Walk the skeleton: everything between the humanoid's own transform and the joint counts
  // (plain Transforms between joints too), as X_ITE's traversal records it (§4.2).
  const skeleton = [];
  const firstByNode = new Map();
  const visit = (node, rel, parentJointName, jointDepth, depth) => {
    if (depth > 10000) return;
    const local = localMatrixOf(node);
    const relHere = local ? rel.copy().multLeft(local) : rel;
    let jointName = parentJointName;
    let childJointDepth = jointDepth;
    if (hasType(node, "HAnimJoint")) {
      // Row form: world = rel · hWorld (column form: hWorld · rel).
      const worldRow = relHere.copy().multRight(hWorld);
      const rec = jointRecord(node, relHere, worldRow, { parent: parentJointName, depth: jointDepth });
      skeleton.push(rec);
      if (!firstByNode.has(node)) firstByNode.set(node, rec);
      jointName = rec.name;
      childJointDepth = jointDepth + 1;
    }
    const roots = protoBodyRoots(node);
    const kids = roots ?? childNodes(node);
    for (const k of kids) visit(k, relHere, jointName, childJointDepth, depth + 1);
  };
  for (const k of childNodes(humanoid)) visit(k, new X3D.Matrix4(), null, 0, 0);

  const joints = [];
  const jointsField = humanoid.getField("joints");
  let index = 0;
  const notInSkeleton = [];
  for (const sf of jointsField) {
    const j = sf?.getValue?.();
    if (!j) {
      joints.push({ index: index++, name: null, DEF: null, missing: true });
      continue;
    }
    const rec = firstByNode.get(j);
    if (rec) joints.push({ index, ...rec });
    else {
      joints.push({ index, name: j.getField("name").getValue(), DEF: j.getName() || null, inSkeleton: false });
      notInSkeleton.push(j.getField("name").getValue() || j.getName());
    }
    ++index;
  }

  const str = (n) => {
    try {
      return humanoid.getField(n).getValue();
    } catch {
      return null;
    }
  };
  return {
    name: str("name"),
    DEF: humanoid.getName() || null,
    version: str("version"),
    loa: str("loa"),
    skeletalConfiguration: str("skeletalConfiguration"),
    matrix: toRows(hLocal),
    matrixWorld: toRows(hWorld),
    jointsFieldCount: jointsField.length,
    skeletonJointCount: skeleton.length,
    jointsNotInSkeleton: notInSkeleton,
    joints,
    skeleton,
  };
}

function collectTimeSensors(scene) {
  const out = [];
  const seen = new Set();
  const stack = [];
  for (const sf of scene.getRootNodes()) {
    const n = sf?.getValue?.();
    if (n) stack.push(n);
  }
  while (stack.length) {
    const node = stack.pop();
    if (seen.has(node)) continue;
    seen.add(node);
    if (hasType(node, "TimeSensor")) out.push(node);
    for (const field of node.getFields()) {
      const type = field.getType();
      if (type === X3D.X3DConstants.SFNode) {
        const n = field.getValue();
        if (n) stack.push(n);
      } else if (type === X3D.X3DConstants.MFNode) {
        for (const sf of field) {
          const n = sf?.getValue?.();
          if (n) stack.push(n);
        }
      }
    }
    const roots = protoBodyRoots(node);
    if (roots) for (const n of roots) stack.push(n);
  }
  // HAnimMotion nodes own a private TimeSensor that is not in any field.
  for (const node of seen) {
    if (hasType(node, "HAnimMotion") && node.timeSensor && hasType(node.timeSensor, "TimeSensor")) {
      motionOwner.set(node.timeSensor, `HAnimMotion ${node.getName() || node.getField("name")?.getValue() || ""}`.trim());
      out.push(node.timeSensor);
    }
  }
  return out;
}

const motionOwner = new WeakMap();

function timeSensorState(ts, t0) {
  const f = (n) => ts.getField(n).getValue();
  return {
    DEF: ts.getName() || null,
    ownedBy: motionOwner.get(ts) ?? null,
    isActive: f("isActive"),
    loop: f("loop"),
    cycleInterval: f("cycleInterval"),
    fraction: f("fraction_changed"),
    elapsedTime: f("elapsedTime"),
    startTimeRelative: f("startTime") - t0,
  };
}

function poseSnapshot(scene, humanoidsFound) {
  return humanoidsFound.map((h) => {
    const r = inspectHumanoid(h);
    return {
      name: r.name,
      DEF: r.DEF,
      joints: r.skeleton.map((j) => ({
        name: j.name,
        DEF: j.DEF,
        centerWorld: j.centerWorld,
        centerHumanoid: j.centerHumanoid,
        matrixHumanoid: j.matrixHumanoid,
        matrixWorld: j.matrixWorld,
      })),
    };
  });
}

// Restart every TimeSensor that is running after the load so that it (re)starts exactly at t0,
// through its own fields: stopTime = t0 stops it, startTime = t0 starts it again. X_ITE phases a
// looping sensor by its *absolute* startTime (startTime 0 = 1970), so without this "T seconds
// after start" would depend on the wall clock. Sensors that are not running (waiting for a
// TouchSensor, disabled, startTime in the future) are left alone and reported as they are.
function restartRunningSensors(browser, sensors, t0Ms) {
  const t0 = t0Ms / 1000;
  browser.advanceOnlyTime();
  const running = sensors.filter((s) => s.getField("isActive").getValue());
  for (const s of running) s.getField("stopTime").setValue(t0);
  browser[PROCESS_EVENTS]();
  for (const s of running) s.getField("startTime").setValue(t0);
  browser[PROCESS_EVENTS]();
  return running;
}

// Start the named TimeSensors at t0 the way a TouchSensor's touchTime ROUTEd to startTime, or a
// script, starts them: startTime = t0 (X_ITE then applies every TimeSensor rule itself, e.g. a
// stopTime at or before the new startTime is ignored). Returns the names not found or not
// TimeSensors.
function startSensorsByName(browser, scene, names, t0Ms) {
  const missing = [];
  const started = [];
  for (const name of names) {
    let node = null;
    try {
      node = scene.getNamedNode(name)?.getValue?.() ?? null;
    } catch {
      node = null;
    }
    if (node && hasType(node, "TimeSensor")) started.push(node);
    else missing.push(name);
  }
  browser.advanceOnlyTime();
  for (const s of started) s.getField("startTime").setValue(t0Ms / 1000);
  browser[PROCESS_EVENTS]();
  return missing;
}

// "DEF.field" of a named node (a PROTO instance's interface field too), as JSON: numbers and
// booleans as they are, vectors and rotations as arrays (SFRotation: x y z angle), MF fields as
// arrays of those. null when the node or field does not exist.
function fieldValue(scene, spec) {
  const dot = spec.lastIndexOf(".");
  if (dot <= 0) return null;
  let node = null;
  try {
    node = scene.getNamedNode(spec.slice(0, dot))?.getValue?.() ?? null;
  } catch {
    return null;
  }
  let field = null;
  try {
    field = node?.getField(spec.slice(dot + 1)) ?? null;
  } catch {
    return null;
  }
  return field ? fieldJSON(field) : null;
}

function fieldJSON(field) {
  const type = field.getTypeName();
  if (type === "SFRotation") return [field.x, field.y, field.z, field.angle];
  if (/^SFVec[234][fd]$|^SFColor/.test(type)) return Array.from(field);
  if (type.startsWith("MF")) return Array.from(field, (v) => (typeof v === "object" && v !== null ? fieldJSON(v) : v));
  const v = field.getValue();
  return typeof v === "object" ? String(field) : v;
}

// Put the browser clock at t0 + T seconds and let X_ITE run its own time and routing code:
// TimeSensor.set_time (cycle / loop / stop logic, fraction_changed), then the ROUTEs into the
// interpolators and on into the joints.
function advanceTo(browser, t0Ms, T) {
  frozenMs = t0Ms + T * 1000;
  browser.advanceOnlyTime();
  browser.addTaintedField(browser.timeEvents());
  browser[PROCESS_EVENTS]();
  // Interpolators forward their value_changed in the same cascade; run the router once more in
  // case anything was queued for the next round.
  browser[PROCESS_EVENTS]();
}

// ---------------------------------------------------------------------------------------------
// One file

// X3DBrowser.createX3DFromURL without its final scene.setLive(true): X_ITE's own FileLoader,
// called the way the browser calls it, hands us the scene before any animation has run.
//
// That alone is not enough: a TimeSensor that starts while the file is parsed (loop TRUE,
// startTime 0) sends fraction_changed at once from TimeSensor.set_start, and the ROUTEs carry it
// into the joints even though the scene is not live, so the "authored" pose would depend on the
// wall clock (X_ITE phases a looping sensor by its absolute startTime). While the file loads we
// therefore let set_start of a sensor in a scene that is not live do only its bookkeeping
// (setRange), without the three output events; X_ITE's original code runs again afterwards.
function loadScene(browser, fileUrl) {
  const proto = X3D.TimeSensor.prototype;
  const originalSetStart = proto.set_start;
  proto.set_start = function () {
    if (this.getLive().getValue()) return originalSetStart.call(this);
    this.setRange(this._range[0], this._range[1], this._range[2], true);
  };
  const restore = () => {
    proto.set_start = originalSetStart;
  };
  return loadSceneUnpatched(browser, fileUrl).finally(restore);
}

function loadSceneUnpatched(browser, fileUrl) {
  return new Promise((resolve, reject) => {
    const currentScene = browser.currentScene;
    const external = browser.isExternal();
    const fileLoader = new X3D.FileLoader(browser.getWorld());
    browser.addLoadingObject(fileLoader);
    fileLoader.createX3DFromURL(new X3D.MFString(fileUrl), null, (scene) => {
      browser.removeLoadingObject(fileLoader);
      if (!scene) return reject(new Error("Couldn't load X3D file."));
      if (!external) scene.setExecutionContext(currentScene);
      resolve(scene);
    });
  });
}

async function inspectFile(browser, file, options = {}) {
  const times = options.times ?? [];
  const result = { file, ok: false, errors: [], warnings: [], messages: [] };
  const previous = sink;
  sink = result;
  frozenMs = null;
  const started = realDateNow();
  // The clock must run during the load: X_ITE waits for rendered frames while it loads
  // components, and a frame needs time to advance (a stopped clock hangs the load).
  let scene = null;
  try {
    const fileUrl = /^[a-z][a-z0-9+.-]*:/i.test(file) && !/^[a-z]:[\\/]/i.test(file) ? file : url.pathToFileURL(path.resolve(file)).href;
    try {
      scene = await loadScene(browser, fileUrl);
    } catch (e) {
      result.errors.push(`load failed: ${e?.message ?? e}`);
    }
    result.loadMs = realDateNow() - started;
    if (!scene) return result;

    // From here on everything runs synchronously, so no background frame can interleave: stop
    // the clock. The scene is not live yet: no TimeSensor has run and no ROUTE has fired, so
    // what we read first is the authored pose.
    const t0Ms = Math.round(realDateNow());
    frozenMs = t0Ms;
    browser.advanceOnlyTime();

    result.ok = true;
    result.encoding = scene.getEncoding?.() ?? null;
    result.specificationVersion = scene.getSpecificationVersion?.() ?? null;
    result.profile = scene.getProfile?.()?.name ?? null;
    result.components = Array.from(scene.getComponents?.() ?? []).map((c) => `${c.name}:${c.level}`);
    Object.assign(result, countNodes(scene));
    result.routeCount = Array.from(scene.getRoutes?.() ?? scene.routes ?? []).length;

    // The authored pose, before any time passes (the clock has not moved since the load).
    const humanoidsFound = findHumanoids(scene);
    result.humanoids = humanoidsFound.map(inspectHumanoid);

    if (options.xml) result.xml = scene.toXMLString();
    if (options.vrml) result.vrml = scene.toVRMLString();

    // Now let it live (as X3DBrowser.createX3DFromURL would): TimeSensors start, events flow.
    scene.setLive(true);
    browser[PROCESS_EVENTS]();

    if (times.length) {
      const sensors = collectTimeSensors(scene);
      restartRunningSensors(browser, sensors, t0Ms);
      const notStarted = startSensorsByName(browser, scene, options.start ?? [], t0Ms);
      if (notStarted.length) result.notStarted = notStarted; // not in this file (or no TimeSensor)
      const fieldSpecs = options.fields ?? [];
      const order = times.map((t, i) => [t, i]).sort((a, b) => a[0] - b[0]);
      const poses = new Array(times.length);
      for (const [T, i] of order) {
        if (T < 0) {
          poses[i] = { time: T, error: "negative time" };
          continue;
        }
        advanceTo(browser, t0Ms, T);
        poses[i] = {
          time: T,
          timeSensors: sensors.map((s) => timeSensorState(s, t0Ms / 1000)),
          humanoids: poseSnapshot(scene, findHumanoids(scene)),
        };
        if (fieldSpecs.length) poses[i].fields = Object.fromEntries(fieldSpecs.map((f) => [f, fieldValue(scene, f)]));
      }
      result.poses = poses;
    }
    return result;
  } finally {
    try {
      scene?.setLive?.(false);
    } catch {
      /* ignore */
    }
    frozenMs = null;
    browser.advanceOnlyTime();
    result.totalMs = realDateNow() - started;
    sink = previous;
  }
}

// JSON with every array of numbers (vectors, matrix rows) on one line.
function prettyJSON(value) {
  const text = JSON.stringify(value, null, 2);
  return text.replace(/\[\s*(-?[\d.eE+-]+(?:,\s*-?[\d.eE+-]+)*)\s*\]/g, (m, inner) => `[${inner.split(/,\s*/).join(", ")}]`);
}

module.exports = {
  prettyJSON,
  createBrowser,
  disposeBrowser,
  inspectFile,
  toRows,
  realConsole,
  get X3D() {
    return loadX3D();
  },
};
