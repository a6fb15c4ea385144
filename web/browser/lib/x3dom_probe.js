"use strict";
// Read-outs of X3DOM's runtime for the browser checks, run inside the page with page.evaluate.
// Joint positions are X3DOM's own: each joint's accumulated matrix (getCurrentTransform, the
// chain of _trafo matrices up to the scene root that X3DOM draws with) applied to its centre.
// The clocks (TimeSensors and HAnimMotions) are read in the same call, so positions and times
// belong to the same frame.

// page.evaluate(x3domState): { humanoids: [{ name, joints: [{ name, centerWorld }] }], clocks, bbox }
function x3domState() {
  const canvas = x3dom.canvases && x3dom.canvases[0];
  const doc = canvas && canvas.doc;
  if (!doc) return { error: "no X3DOM document" };
  const T = x3dom.nodeTypes;
  const isa = (n, t) => !!t && !!n && x3dom.isa(n, t);
  // Every node below the scene (fields and children), each once, in document order.
  const nodes = [];
  const seen = new Set();
  const walk = (n) => {
    if (!n || seen.has(n)) return;
    seen.add(n);
    nodes.push(n);
    for (const f of Object.values(n._cf || {})) {
      if (f.nodes) f.nodes.forEach(walk);
      else if (f.node) walk(f.node);
    }
    (n._childNodes || []).forEach(walk);
  };
  walk(doc._scene);
  const humanoids = nodes.filter((n) => isa(n, T.HAnimHumanoid)).map((h) => {
    const joints = [];
    const tree = (n, depth) => {
      if (!n || depth > 10000) return;
      if (isa(n, T.HAnimJoint)) {
        const c = n._vf.center;
        const w = n.getCurrentTransform().multMatrixPnt(new x3dom.fields.SFVec3f(c.x, c.y, c.z));
        joints.push({ name: n._vf.name, centerWorld: [w.x, w.y, w.z] });
      }
      for (const k of n._cf.children ? n._cf.children.nodes : []) tree(k, depth + 1);
    };
    for (const r of h._cf.skeleton ? h._cf.skeleton.nodes : []) tree(r, 0);
    return { name: h._vf.name, joints };
  });
  const clocks = doc._nodeBag.timer.map((t) => ({
    type: t.typeName(),
    DEF: t._DEF,
    name: t._vf.name ?? null,
    time: isa(t, T.TimeSensor) ? t._vf.time : t._time ?? null,
    startTime: isa(t, T.TimeSensor) ? t._vf.startTime : t._startTime ?? null,
    fraction: t._vf.fraction_changed ?? null,
    cycleInterval: t._vf.cycleInterval ?? null,
    isActive: t._vf.isActive ?? null,
    elapsedTime: t._vf.elapsedTime ?? null,
  }));
  const vol = doc._scene.getVolume();
  const bbox = vol && vol.isValid() ? { min: [vol.min.x, vol.min.y, vol.min.z], max: [vol.max.x, vol.max.y, vol.max.z] } : null;
  return { humanoids, clocks, bbox, now: Date.now() / 1000 };
}

module.exports = { x3domState };
