// Runs inside the page (added with page.addInitScript before X_ITE loads): a clock that can be
// stopped, and H-Anim joint positions computed from X_ITE's own node matrices, at chosen times
// of the scene's TimeSensors. The same method as web/xite/lib/xite.js, in the browser build.
(() => {
  "use strict";
  const realDateNow = Date.now.bind(Date);
  let frozenMs = null;
  Date.now = () => (frozenMs === null ? realDateNow() : frozenMs);
  const PROCESS_EVENTS = Symbol.for("X_ITE.X3DRoutingContext.processEvents");
  const X = () => window[Symbol.for("X_ITE.X3D-15.0.1")];

  function hasType(node, typeName) {
    const c = X().X3DConstants[typeName];
    return c !== undefined && node.getType().includes(c);
  }
  function fieldOf(node, name) {
    try {
      return node.getField(name);
    } catch {
      return null;
    }
  }
  function nodesOfField(field) {
    if (!field) return [];
    const C = X().X3DConstants;
    if (field.getType() === C.SFNode) {
      const n = field.getValue();
      return n ? [n] : [];
    }
    if (field.getType() === C.MFNode) return Array.from(field).map((sf) => sf?.getValue?.()).filter(Boolean);
    return [];
  }
  function childNodes(node) {
    if (hasType(node, "HAnimHumanoid")) return nodesOfField(fieldOf(node, "skeleton"));
    if (hasType(node, "Switch")) {
      const kids = nodesOfField(fieldOf(node, "children"));
      const which = fieldOf(node, "whichChoice")?.getValue() ?? -1;
      return which >= 0 && which < kids.length ? [kids[which]] : [];
    }
    return ["children", "level"].flatMap((n) => nodesOfField(fieldOf(node, n)));
  }
  function protoRoots(node) {
    if (!hasType(node, "X3DPrototypeInstance")) return null;
    const body = node.getBody?.();
    return body ? Array.from(body.getRootNodes()).map((sf) => sf?.getValue?.()).filter(Boolean) : [];
  }
  function local(node) {
    const m = typeof node.getMatrix === "function" ? node.getMatrix() : null;
    return m && m.length === 16 ? m : null;
  }
  // Every joint's world centre, per humanoid, in skeleton order (row-vector matrices as X_ITE
  // keeps them: world = local · parent).
  function jointCentres(scene) {
    const out = [];
    const walk = (node, world, humanoid, depth) => {
      if (depth > 10000) return;
      const l = local(node);
      const here = l ? world.copy().multLeft(l) : world;
      if (hasType(node, "HAnimHumanoid")) {
        const h = { name: node.getField("name").getValue(), DEF: node.getName() || null, joints: [] };
        out.push(h);
        for (const k of childNodes(node)) walk(k, here, h, depth + 1);
        return;
      }
      if (humanoid && hasType(node, "HAnimJoint")) {
        const c = node.getField("center").getValue();
        const w = here.multVecMatrix(new (X().Vector3)(c.x, c.y, c.z));
        humanoid.joints.push({ name: node.getField("name").getValue(), DEF: node.getName() || null, centerWorld: [w.x, w.y, w.z] });
      }
      for (const k of protoRoots(node) ?? childNodes(node)) walk(k, here, humanoid, depth + 1);
    };
    for (const sf of scene.getRootNodes()) {
      const n = sf?.getValue?.();
      if (n) walk(n, new (X().Matrix4)(), null, 0);
    }
    return out;
  }
  function timeSensors(scene) {
    const found = new Set();
    const stack = Array.from(scene.getRootNodes()).map((sf) => sf?.getValue?.()).filter(Boolean);
    const seen = new Set();
    const C = X().X3DConstants;
    while (stack.length) {
      const node = stack.pop();
      if (seen.has(node)) continue;
      seen.add(node);
      if (hasType(node, "TimeSensor")) found.add(node);
      if (hasType(node, "HAnimMotion") && node.timeSensor) found.add(node.timeSensor);
      for (const f of node.getFields()) {
        if (f.getType() === C.SFNode || f.getType() === C.MFNode) stack.push(...nodesOfField(f));
      }
      const roots = protoRoots(node);
      if (roots) stack.push(...roots);
    }
    return [...found];
  }
  // Restarts every running TimeSensor at t0 and reads the pose T seconds later, for each T in
  // ascending order, with X_ITE's own time, routing and interpolation code.
  window.hanimPosesAt = (browser, times) => {
    const scene = browser.currentScene;
    // All of this runs in one task: no rendered frame can come in between.
    const t0 = Math.round(realDateNow());
    frozenMs = t0;
    browser.advanceOnlyTime();
    const sensors = timeSensors(scene);
    const running = sensors.filter((s) => s.getField("isActive").getValue());
    for (const s of running) s.getField("stopTime").setValue(t0 / 1000);
    browser[PROCESS_EVENTS]();
    for (const s of running) s.getField("startTime").setValue(t0 / 1000);
    browser[PROCESS_EVENTS]();
    const poses = [];
    for (const T of [...times].sort((a, b) => a - b)) {
      frozenMs = t0 + T * 1000;
      browser.advanceOnlyTime();
      browser.addTaintedField(browser.timeEvents());
      browser[PROCESS_EVENTS]();
      browser[PROCESS_EVENTS]();
      poses.push({ time: T, running: running.length, humanoids: jointCentres(scene) });
    }
    frozenMs = null;
    return poses;
  };
})();
