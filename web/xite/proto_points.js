#!/usr/bin/env node
"use strict";
// node proto_points.js FILE [FILE ...]
// Where X_ITE puts the PROTO instances of each file: for every instance that has a `name`
// field, the world position of its `center` (or of its origin when it has no `center`), taken
// through the transform of the first node of its body as X_ITE built it (when that node is a
// Transform; instances without a body are left out). For H-Anim 1.1 PROTO
// joints that is the joint centre, for sites the site origin: an independent check of how the
// C++ side reads PROTO humanoids it recognises by their interface. One JSON line per file:
// {file, ok, errors, instances: [{proto, name, DEF, point}]}. Exit status 0, or 3 on a crash.

const path = require("path");
const x = require("./lib/xite.js");

function nodesOf(node, fieldName, X3D) {
  let f;
  try {
    f = node.getField(fieldName);
  } catch {
    return [];
  }
  if (f.getType() === X3D.X3DConstants.SFNode) return f.getValue() ? [f.getValue()] : [];
  if (f.getType() !== X3D.X3DConstants.MFNode) return [];
  return Array.from(f).map((sf) => sf?.getValue?.()).filter(Boolean);
}

function fieldValue(node, name) {
  try {
    return node.getField(name).getValue();
  } catch {
    return undefined;
  }
}

function localMatrix(node) {
  return typeof node.getMatrix === "function" ? node.getMatrix() : null;
}

function pointsOf(scene, X3D) {
  const out = [];
  const visit = (node, world, depth) => {
    if (depth > 10000) return;
    if (node.getType().includes(X3D.X3DConstants.X3DPrototypeInstance)) {
      // An EXTERNPROTO whose file X_ITE could not load has no body and draws nothing.
      const body = node.getBody?.();
      const roots = body
        ? Array.from(body.getRootNodes())
            .map((sf) => sf?.getValue?.())
            .filter(Boolean)
        : [];
      const name = fieldValue(node, "name");
      if (typeof name === "string" && body) {
        const first = roots[0];
        const m = first?.getType().includes(X3D.X3DConstants.X3DTransformNode) && localMatrix(first);
        const bodyWorld = m ? world.copy().multLeft(m) : world;
        const c = fieldValue(node, "center");
        const p = c ? new X3D.Vector3(c.x, c.y, c.z) : new X3D.Vector3(0, 0, 0);
        const w = bodyWorld.multVecMatrix(p);
        out.push({ proto: node.getTypeName(), name, DEF: node.getName() || null, point: [w.x, w.y, w.z] });
      }
      for (const r of roots) visit(r, world, depth + 1);
      return;
    }
    const m = localMatrix(node);
    const here = m ? world.copy().multLeft(m) : world;
    for (const f of ["children", "skeleton", "level", "choice"])
      for (const k of nodesOf(node, f, X3D)) visit(k, here, depth + 1);
  };
  for (const sf of scene.getRootNodes()) {
    const n = sf?.getValue?.();
    if (n) visit(n, new X3D.Matrix4(), 0);
  }
  return out;
}

async function main() {
  const files = process.argv.slice(2);
  if (files.length === 0) {
    process.stderr.write("usage: node proto_points.js FILE [FILE ...]\n");
    process.exit(2);
  }
  const { browser } = await x.createBrowser();
  const X3D = x.X3D;
  // x_ite-node loads no URL objects by default; EXTERNPROTO files are what is checked here.
  browser.setBrowserOption("LoadUrlObjects", true);
  for (const file of files) {
    const result = { file, ok: false, errors: [], instances: [] };
    try {
      const url = "file://" + path.resolve(file);
      const scene = await browser.createX3DFromURL(new X3D.MFString(url));
      // EXTERNPROTO files load asynchronously; the instances get their bodies once loaded.
      for (const ep of Array.from(scene.externprotos ?? []))
        await ep.requestImmediateLoad?.().catch((e) => result.errors.push(String(e?.message ?? e)));
      await new Promise((resolve) => setTimeout(resolve, 0));
      result.instances = pointsOf(scene, X3D);
      result.ok = true;
    } catch (e) {
      result.errors.push(String(e?.message ?? e));
    }
    process.stdout.write(JSON.stringify(result) + "\n");
  }
  process.exit(0);
}

main().catch((e) => {
  x.realConsole.error(e);
  process.exit(3);
});
