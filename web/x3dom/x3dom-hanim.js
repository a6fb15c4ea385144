/*
 * x3dom-hanim.js: an H-Anim component (X3D 4.0 HAnim nodes) for X3DOM's core build, written for
 * hanim (https://…/hanim, MIT). npm's x3dom 1.8.3 ships without HAnim nodes; load this file after
 * x3dom.js and before the page's <x3d> element is set up:
 *
 *   <script src="x3dom.js"></script>
 *   <script src="x3dom-hanim.js"></script>
 *
 * What it does (docs/x3dom.md says it for users):
 * - HAnimHumanoid, HAnimJoint, HAnimSite transform like Transform (center, rotation, scale,
 *   scaleOrientation, translation: T·C·R·SR·S·SR⁻¹·C⁻¹, X3DOM's own Transform matrix), so ROUTEs
 *   from interpolators into joint rotation/translation/scale (set_… or plain) play.
 * - HAnimHumanoid draws `skeleton` and `skin` (and `viewpoints`) only: `joints`, `segments`,
 *   `sites` are USE lists and `skinCoord`, `skinNormal`, `motions` are data, none drawn again.
 * - Skinning on the CPU, once per frame in which a joint moved (the hanim-semantics.md formulas,
 *   as hanim's own hanim/skin.h): K_i = G_i·B_i with G_i the joint's matrix relative to the
 *   humanoid and B_i = T·R·S of jointBindingPositions/Rotations/Scales (one value applies to all
 *   joints); p' = p + Σ_d W_d·K3·δ_d + Σ w·(K_i·p − p), n' = n + Σ w·(N_i·n − n), weights not
 *   normalised; missing weights repeat the last one (1 when a joint gives none).
 * - HAnimSegment draws its children; its displacers move its own `coord` points
 *   (p' = p + Σ W·δ, in the segment's space). Joint displacers move the skin (K3·W·δ).
 * - HAnimMotion plays: channels/values replace the joints' fields, frames interpolated (linear
 *   translation and scale, shortest-path slerp for rotation), cycle (frames − 1)·frameDuration,
 *   startFrame/endFrame, frameIncrement (sign = direction, 0 holds frameIndex), loop, enabled,
 *   channelsEnabled, HAnimHumanoid.motionsEnabled; elapsedTime, cycleTime, frameCount are sent.
 *   A motion starts when it is first enabled in a frame (its time 0 = that frame's time).
 * Not done: joint limits and stiffness are stored only; skinBindingCoords/Normals unused; `next`
 * and `previous` step frameIndex and hold it; picking is X3DOM's (through skeleton and skin).
 */
(function () {
  "use strict";
  if (typeof x3dom === "undefined" || typeof defineClass !== "function") {
    console.error("x3dom-hanim.js: load x3dom.js first");
    return;
  }
  const T = x3dom.nodeTypes;
  const F = x3dom.fields;
  const isa = (node, type) => !!node && x3dom.isa(node, type);
  const nodesOf = (node, field) => (node && node._cf[field] ? node._cf[field].nodes || [] : []);
  const nodeOf = (node, field) => (node && node._cf[field] ? node._cf[field].node : null);
  const NORMAL = T.X3DNormalNode || T.Normal; // X3DOM has no abstract normal node type

  // ---- shared traversal -------------------------------------------------------------------

  // X3DOM's grouping traversal (cache, bbox display, culling, clip planes), over `list` only.
  function collectFrom(node, list, transform, drawables, singlePath, invalidateCache, planeMask, clipPlanes) {
    if (singlePath && node._parentNodes.length > 1) singlePath = false;
    if (singlePath && (invalidateCache = invalidateCache || node.cacheInvalid())) node.invalidateCache();
    let childTransform;
    if (singlePath) {
      if (!node._graph.globalMatrix) node._graph.globalMatrix = node.transformMatrix(transform);
      childTransform = node._graph.globalMatrix;
    } else {
      childTransform = node.transformMatrix(transform);
    }
    if (node.collectBbox) node.collectBbox(transform, drawables, singlePath, invalidateCache, planeMask, clipPlanes);
    planeMask = drawables.cull(transform, node.graphState(), singlePath, planeMask);
    if (planeMask < 0) return;
    if (T.ClipPlane && T.ClipPlane.count > 0) {
      const local = [];
      for (const c of list)
        if (isa(c, T.ClipPlane) && c._vf.on && c._vf.enabled) local.push({ plane: c, trafo: childTransform });
      clipPlanes = local.concat(clipPlanes || []);
    }
    for (const c of list)
      if (c) c.collectDrawableObjects(childTransform, drawables, singlePath, invalidateCache, planeMask, clipPlanes);
  }

  // The bounding box of `list` in the parent's space (X3DOM's transform-node rule).
  function volumeFrom(node, list) {
    const vol = node._graph.volume;
    if (!node.volumeValid() && (node._vf.bboxDisplay || (node.renderFlag && node.renderFlag()))) {
      node._graph.localMatrix = node._trafo;
      for (const c of list) {
        if (!c || (c.renderFlag && c.renderFlag() !== true && !c._vf.bboxDisplay)) continue;
        const v = c.getVolume();
        if (v && v.isValid()) vol.extendBounds(v.min, v.max);
      }
      if (vol.isValid()) vol.transform(node._trafo);
    }
    return vol;
  }

  // Ray picking through `list` only.
  function intersectFrom(node, list, line) {
    const inv = node._trafo.inverse();
    const pos = new F.SFVec3f(line.pos.x, line.pos.y, line.pos.z);
    const dir = new F.SFVec3f(line.dir.x, line.dir.y, line.dir.z);
    line.pos = inv.multMatrixPnt(line.pos);
    line.dir = inv.multMatrixVec(line.dir);
    if (line.hitObject) line.dist *= line.dir.length();
    let hit = false;
    for (const c of list) if (c) hit = c.doIntersect(line) || hit;
    line.pos.setValues(pos);
    line.dir.setValues(dir);
    if (hit) {
      line.hitPoint = node._trafo.multMatrixPnt(line.hitPoint);
      line.dist *= line.dir.length();
    }
    return hit;
  }

  // The joints below `roots`, each with its matrix relative to the humanoid (the product of
  // every transform between the humanoid and the joint, the joint's own included), in tree order.
  function jointMatrices(roots) {
    const order = [];
    const matrix = new Map();
    const stack = roots.map((n) => [n, F.SFMatrix4f.identity()]).reverse();
    while (stack.length) {
      const [node, parent] = stack.pop();
      if (!node || matrix.has(node)) continue;
      const m = node._trafo ? parent.mult(node._trafo) : parent;
      if (isa(node, T.HAnimJoint)) {
        order.push(node);
        matrix.set(node, m);
      }
      const kids = nodesOf(node, "children");
      for (let i = kids.length - 1; i >= 0; i--) stack.push([kids[i], m]);
    }
    return { order, matrix };
  }

  // ---- HAnimHumanoid ------------------------------------------------------------------------

  x3dom.registerNodeType("HAnimHumanoid", "HAnim", defineClass(T.Transform,
    function (ctx) {
      T.HAnimHumanoid.superClass.call(this, ctx);
      this.addField_SFString(ctx, "name", "");
      this.addField_SFString(ctx, "description", "");
      this.addField_SFString(ctx, "version", "2.0");
      this.addField_SFInt32(ctx, "loa", -1);
      this.addField_MFString(ctx, "info", []);
      this.addField_SFString(ctx, "skeletalConfiguration", "BASIC");
      this.addField_MFVec3f(ctx, "jointBindingPositions", []);
      this.addField_MFRotation(ctx, "jointBindingRotations", []);
      this.addField_MFVec3f(ctx, "jointBindingScales", []);
      this.addField_MFBoolean(ctx, "motionsEnabled", []);
      this.addField_MFNode("skeleton", T.X3DChildNode);
      this.addField_MFNode("joints", T.HAnimJoint);
      this.addField_MFNode("segments", T.HAnimSegment);
      this.addField_MFNode("sites", T.HAnimSite);
      this.addField_MFNode("viewpoints", T.HAnimSite);
      this.addField_MFNode("skin", T.X3DChildNode);
      this.addField_SFNode("skinCoord", T.X3DCoordinateNode);
      this.addField_SFNode("skinNormal", NORMAL);
      this.addField_SFNode("skinBindingCoords", T.X3DCoordinateNode);
      this.addField_SFNode("skinBindingNormals", NORMAL);
      this.addField_MFNode("motions", T.X3DChildNode);
      this._skin = null; // the binding, built on first use
      if (ctx && ctx.doc) (ctx.doc._hanimHumanoids = ctx.doc._hanimHumanoids || []).push(this);
    },
    {
      // A joint or site written without containerField belongs to the skeleton (the spec's
      // default containerField "children" means nothing in a humanoid).
      addChild: function (node, containerField) {
        if ((!containerField || containerField === "children") && (isa(node, T.HAnimJoint) || isa(node, T.HAnimSite)))
          containerField = "skeleton";
        else if (!containerField && isa(node, T.HAnimMotion)) containerField = "motions";
        T.HAnimHumanoid.superClass.prototype.addChild.call(this, node, containerField);
      },
      drawnChildren: function () {
        return [...nodesOf(this, "skeleton"), ...nodesOf(this, "skin"), ...nodesOf(this, "viewpoints"),
          ...nodesOf(this, "children")];
      },
      // The `joints` list, or the skeleton's joints in tree order when it is empty.
      jointList: function () {
        const listed = nodesOf(this, "joints").filter((j) => isa(j, T.HAnimJoint));
        return listed.length ? listed : jointMatrices(nodesOf(this, "skeleton")).order;
      },
      findJoint: function (name) {
        const joints = this.jointList();
        const byName = (n) => joints.find((j) => j._vf.name === n) || null;
        return byName(name) || (name === "HumanoidRoot" ? byName("humanoid_root") : name === "humanoid_root" ? byName("HumanoidRoot") : null);
      },
      nodeChanged: function () {
        T.HAnimHumanoid.superClass.prototype.nodeChanged.call(this);
        this._skin = null;
        nodesOf(this, "motions").forEach((m, i) => {
          m._humanoid = this;
          m._motionIndex = i;
        });
      },
      fieldChanged: function (name) {
        T.HAnimHumanoid.superClass.prototype.fieldChanged.call(this, name);
        if (name.startsWith("jointBinding")) this._skin = null;
      },
      collectDrawableObjects: function (transform, drawables, singlePath, invalidateCache, planeMask, clipPlanes) {
        this.updateSkin();
        collectFrom(this, this.drawnChildren(), transform, drawables, singlePath, invalidateCache, planeMask, clipPlanes);
      },
      getVolume: function () {
        return volumeFrom(this, this.drawnChildren());
      },
      doIntersect: function (line) {
        return intersectFrom(this, this.drawnChildren(), line);
      },

      // Influences per vertex, binding matrices and rest points, built once.
      bindSkin: function () {
        const coord = nodeOf(this, "skinCoord");
        if (!coord || !coord._vf.point) return null;
        const n = coord._vf.point.length;
        const joints = this.jointList();
        const rest = new Float64Array(3 * n);
        coord._vf.point.forEach((p, v) => rest.set([p.x, p.y, p.z], 3 * v));
        const normal = nodeOf(this, "skinNormal");
        const restNormals = normal && normal._vf.vector ? new Float64Array(3 * normal._vf.vector.length) : null;
        if (restNormals) normal._vf.vector.forEach((p, v) => restNormals.set([p.x, p.y, p.z], 3 * v));
        const lists = Array.from({ length: n }, () => []);
        joints.forEach((j, ji) => {
          const index = j._vf.skinCoordIndex || [], weight = j._vf.skinCoordWeight || [];
          index.forEach((v, k) => {
            const w = weight.length ? weight[Math.min(k, weight.length - 1)] : 1;
            if (v >= 0 && v < n && w !== 0 && Number.isFinite(w)) lists[v].push([ji, w]);
          });
        });
        const pick = (arr, i) => (arr.length === 1 ? arr[0] : i < arr.length ? arr[i] : null);
        const P = this._vf.jointBindingPositions, R = this._vf.jointBindingRotations, S = this._vf.jointBindingScales;
        const bindings = joints.map((j, i) => {
          const p = pick(P, i), r = pick(R, i), s = pick(S, i);
          let b = p ? F.SFMatrix4f.translation(p) : F.SFMatrix4f.identity();
          if (r) b = b.mult(r.toMatrix());
          if (s) b = b.mult(F.SFMatrix4f.scale(s));
          return b;
        });
        return { coord, normal, joints, rest, restNormals, lists, bindings, last: null };
      },

      // Deforms skinCoord (and skinNormal) for the joints' current matrices.
      updateSkin: function () {
        if (!nodeOf(this, "skinCoord")) return;
        if (!this._skin) this._skin = this.bindSkin();
        const skin = this._skin;
        if (!skin) return;
        const { matrix } = jointMatrices(nodesOf(this, "skeleton"));
        const humanoidInverse = this.getCurrentTransform().inverse();
        const K = skin.joints.map((j, i) => {
          const g = matrix.get(j) || humanoidInverse.mult(j.getCurrentTransform());
          return g.mult(skin.bindings[i]);
        });
        // The displacers' weights belong to the state too (ROUTEs animate them).
        const displacers = skin.joints.map((j) => nodesOf(j, "displacers"));
        const key = K.map((k) => k.toGL().join(",")).join(";") + "|" +
          displacers.map((ds) => ds.map((d) => d._vf.weight).join(",")).join(";");
        if (key === skin.last) return;
        skin.last = key;
        const n = skin.lists.length, rest = skin.rest, pts = skin.coord._vf.point;
        const out = new Float64Array(rest);
        for (let v = 0; v < n; v++) {
          const x = rest[3 * v], y = rest[3 * v + 1], z = rest[3 * v + 2];
          for (const [ji, w] of skin.lists[v]) {
            const k = K[ji];
            out[3 * v] += w * (k._00 * x + k._01 * y + k._02 * z + k._03 - x);
            out[3 * v + 1] += w * (k._10 * x + k._11 * y + k._12 * z + k._13 - y);
            out[3 * v + 2] += w * (k._20 * x + k._21 * y + k._22 * z + k._23 - z);
          }
        }
        displacers.forEach((ds, ji) => {
          const k = K[ji];
          for (const d of ds) {
            const W = d._vf.weight, δ = d._vf.displacements || [], idx = d._vf.coordIndex || [];
            if (!W || !δ.length) continue;
            idx.forEach((v, i) => {
              if (v < 0 || v >= n) return;
              const e = δ[i % δ.length];
              out[3 * v] += W * (k._00 * e.x + k._01 * e.y + k._02 * e.z);
              out[3 * v + 1] += W * (k._10 * e.x + k._11 * e.y + k._12 * e.z);
              out[3 * v + 2] += W * (k._20 * e.x + k._21 * e.y + k._22 * e.z);
            });
          }
        });
        for (let v = 0; v < n; v++) {
          const p = pts[v];
          p.x = out[3 * v];
          p.y = out[3 * v + 1];
          p.z = out[3 * v + 2];
        }
        skin.coord.fieldChanged("point");
        if (skin.normal && skin.restNormals) {
          const rn = skin.restNormals, vec = skin.normal._vf.vector, m = rn.length / 3;
          const N = K.map((k) => k.inverse().transpose());
          const o = new Float64Array(rn);
          for (let v = 0; v < Math.min(m, n); v++) {
            const x = rn[3 * v], y = rn[3 * v + 1], z = rn[3 * v + 2];
            for (const [ji, w] of skin.lists[v]) {
              const k = N[ji];
              o[3 * v] += w * (k._00 * x + k._01 * y + k._02 * z - x);
              o[3 * v + 1] += w * (k._10 * x + k._11 * y + k._12 * z - y);
              o[3 * v + 2] += w * (k._20 * x + k._21 * y + k._22 * z - z);
            }
          }
          for (let v = 0; v < m; v++) {
            vec[v].x = o[3 * v];
            vec[v].y = o[3 * v + 1];
            vec[v].z = o[3 * v + 2];
          }
          skin.normal.fieldChanged("vector");
        }
      },
    }));

  // ---- HAnimJoint ---------------------------------------------------------------------------

  x3dom.registerNodeType("HAnimJoint", "HAnim", defineClass(T.Transform,
    function (ctx) {
      T.HAnimJoint.superClass.call(this, ctx);
      this.addField_SFString(ctx, "name", "");
      this.addField_SFString(ctx, "description", "");
      this.addField_MFNode("displacers", T.HAnimDisplacer);
      this.addField_SFRotation(ctx, "limitOrientation", 0, 0, 1, 0);
      this.addField_MFFloat(ctx, "llimit", []);
      this.addField_MFFloat(ctx, "ulimit", []);
      this.addField_MFInt32(ctx, "skinCoordIndex", []);
      this.addField_MFFloat(ctx, "skinCoordWeight", []);
      this.addField_MFFloat(ctx, "stiffness", [0, 0, 0]);
    },
    {
      drawnChildren: function () {
        return nodesOf(this, "children");
      },
      collectDrawableObjects: function (transform, drawables, singlePath, invalidateCache, planeMask, clipPlanes) {
        collectFrom(this, this.drawnChildren(), transform, drawables, singlePath, invalidateCache, planeMask, clipPlanes);
      },
      getVolume: function () {
        return volumeFrom(this, this.drawnChildren());
      },
      doIntersect: function (line) {
        return intersectFrom(this, this.drawnChildren(), line);
      },
    }));

  // ---- HAnimSegment -------------------------------------------------------------------------

  x3dom.registerNodeType("HAnimSegment", "HAnim", defineClass(T.Group,
    function (ctx) {
      T.HAnimSegment.superClass.call(this, ctx);
      this.addField_SFString(ctx, "name", "");
      this.addField_SFString(ctx, "description", "");
      this.addField_SFFloat(ctx, "mass", 0);
      this.addField_SFVec3f(ctx, "centerOfMass", 0, 0, 0);
      this.addField_MFFloat(ctx, "momentsOfInertia", [0, 0, 0, 0, 0, 0, 0, 0, 0]);
      this.addField_SFNode("coord", T.X3DCoordinateNode);
      this.addField_MFNode("displacers", T.HAnimDisplacer);
      this._restCoord = null;
      this._displaced = null;
    },
    {
      // Segment displacers move the segment's own coord points, in its space.
      displace: function () {
        const coord = nodeOf(this, "coord");
        const ds = nodesOf(this, "displacers");
        if (!coord || !coord._vf.point || !ds.length) return;
        const key = ds.map((d) => d._vf.weight).join(",");
        if (key === this._displaced) return;
        this._displaced = key;
        const pts = coord._vf.point;
        if (!this._restCoord) this._restCoord = pts.map((p) => [p.x, p.y, p.z]);
        const out = this._restCoord.map((p) => p.slice());
        for (const d of ds) {
          const W = d._vf.weight, δ = d._vf.displacements || [];
          if (!W || !δ.length) continue;
          (d._vf.coordIndex || []).forEach((v, i) => {
            if (v < 0 || v >= out.length) return;
            const e = δ[i % δ.length];
            out[v][0] += W * e.x;
            out[v][1] += W * e.y;
            out[v][2] += W * e.z;
          });
        }
        out.forEach((p, v) => {
          pts[v].x = p[0];
          pts[v].y = p[1];
          pts[v].z = p[2];
        });
        coord.fieldChanged("point");
      },
      collectDrawableObjects: function (transform, drawables, singlePath, invalidateCache, planeMask, clipPlanes) {
        this.displace();
        collectFrom(this, nodesOf(this, "children"), transform, drawables, singlePath, invalidateCache, planeMask, clipPlanes);
      },
      getVolume: function () {
        const vol = this._graph.volume;
        if (!this.volumeValid() && (this._vf.bboxDisplay || (this.renderFlag && this.renderFlag()))) {
          for (const c of nodesOf(this, "children")) {
            if (!c || (c.renderFlag && c.renderFlag() !== true && !c._vf.bboxDisplay)) continue;
            const v = c.getVolume();
            if (v && v.isValid()) vol.extendBounds(v.min, v.max);
          }
        }
        return vol;
      },
    }));

  // ---- HAnimSite ----------------------------------------------------------------------------

  x3dom.registerNodeType("HAnimSite", "HAnim", defineClass(T.Transform,
    function (ctx) {
      T.HAnimSite.superClass.call(this, ctx);
      this.addField_SFString(ctx, "name", "");
      this.addField_SFString(ctx, "description", "");
    }));

  // ---- HAnimDisplacer -----------------------------------------------------------------------

  x3dom.registerNodeType("HAnimDisplacer", "HAnim", defineClass(T.X3DGeometricPropertyNode,
    function (ctx) {
      T.HAnimDisplacer.superClass.call(this, ctx);
      this.addField_SFString(ctx, "name", "");
      this.addField_SFString(ctx, "description", "");
      this.addField_MFInt32(ctx, "coordIndex", []);
      this.addField_MFVec3f(ctx, "displacements", []);
      this.addField_SFFloat(ctx, "weight", 0);
    },
    {
      fieldChanged: function () {
        // The skin or segment reads the weight when it draws: ask for a frame.
        const doc = this.findX3DDoc();
        if (doc) doc.needRender = true;
      },
    }));

  // ---- HAnimMotion --------------------------------------------------------------------------

  const CHANNELS = ["xposition", "yposition", "zposition", "xrotation", "yrotation", "zrotation", "xscale", "yscale", "zscale"];
  const tokens = (s) => String(s || "").split(/[\s,]+/).filter(Boolean);

  // "N name … N name …" → groups of channel kinds (0–8, -1 unknown); the names decide.
  function parseChannels(text) {
    const groups = [];
    let current = null;
    for (const t of tokens(text)) {
      if (/^[+-]?\d+$/.test(t)) {
        current = [];
        groups.push(current);
        continue;
      }
      if (!current) {
        current = [];
        groups.push(current);
      }
      current.push(CHANNELS.indexOf(t.toLowerCase()));
    }
    return groups;
  }

  // Quaternions as [x, y, z, w] (Hamilton).
  const qmul = (a, b) => [
    a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1],
    a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
    a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3],
    a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2],
  ];
  function qaxis(axis, degrees) {
    const h = (degrees * Math.PI) / 360, q = [0, 0, 0, Math.cos(h)];
    q[axis] = Math.sin(h);
    return q;
  }
  function qslerp(a, b, u) {
    let d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
    if (d < 0) {
      b = b.map((x) => -x);
      d = -d;
    }
    let s0 = 1 - u, s1 = u;
    if (d < 0.9999995) {
      const th = Math.acos(Math.min(1, d)), sn = Math.sin(th);
      s0 = Math.sin((1 - u) * th) / sn;
      s1 = Math.sin(u * th) / sn;
    }
    const q = a.map((x, i) => s0 * x + s1 * b[i]);
    const len = Math.hypot(...q);
    return q.map((x) => x / len);
  }
  const lerp = (a, b, u) => a.map((x, i) => x + (b[i] - x) * u);

  x3dom.registerNodeType("HAnimMotion", "HAnim", defineClass(T.X3DChildNode,
    function (ctx) {
      T.HAnimMotion.superClass.call(this, ctx);
      this.addField_SFString(ctx, "name", "");
      this.addField_SFString(ctx, "description", "");
      this.addField_SFString(ctx, "joints", "");
      this.addField_SFString(ctx, "channels", "");
      this.addField_MFBoolean(ctx, "channelsEnabled", []);
      this.addField_MFFloat(ctx, "values", []);
      this.addField_SFBool(ctx, "enabled", true);
      this.addField_SFBool(ctx, "loop", false);
      this.addField_SFTime(ctx, "frameDuration", 0.1);
      this.addField_SFInt32(ctx, "frameIncrement", 1);
      this.addField_SFInt32(ctx, "frameIndex", 0);
      this.addField_SFInt32(ctx, "startFrame", 0);
      this.addField_SFInt32(ctx, "endFrame", 0);
      this.addField_SFInt32(ctx, "loa", -1);
      this.addField_SFBool(ctx, "next", false);
      this.addField_SFBool(ctx, "previous", false);
      this.addField_SFTime(ctx, "cycleTime", 0);
      this.addField_SFTime(ctx, "elapsedTime", 0);
      this.addField_SFInt32(ctx, "frameCount", 0);
      this._humanoid = null;
      this._motionIndex = -1;
      this._tracks = null; // built on the first tick
      this._startTime = null; // the frame time the motion started at
      this._held = null; // frame index held by next/previous
      this._finished = false;
      if (ctx && ctx.doc) ctx.doc._nodeBag.timer.push(this);
    },
    {
      humanoid: function () {
        if (!this._humanoid) {
          const doc = this.findX3DDoc();
          const all = (doc && doc._hanimHumanoids) || [];
          this._humanoid = all.find((h) => !nodesOf(h, "motions").length) || all[0] || null;
        }
        return this._humanoid;
      },
      // The frames played (in playing order) and per group the joint and its per-frame fields.
      build: function () {
        const h = this.humanoid();
        if (!h) return null;
        const groups = parseChannels(this._vf.channels);
        const names = tokens(this._vf.joints);
        const total = groups.reduce((s, g) => s + g.length, 0);
        const frames = total ? Math.floor(this._vf.values.length / total) : 0;
        const order = [];
        if (frames > 0) {
          const first = Math.min(Math.max(this._vf.startFrame, 0), frames - 1);
          const end = this._vf.endFrame;
          const last = end > first && end < frames ? end : frames - 1;
          if (this._vf.frameIncrement === 0) order.push(Math.min(Math.max(this._vf.frameIndex, 0), frames - 1));
          else for (let f = first; f <= last; f++) order.push(f);
          if (this._vf.frameIncrement < 0) order.reverse();
        }
        const step = Math.abs(this._vf.frameIncrement) || 1;
        const cycle = order.length > 1 ? ((order.length - 1) * this._vf.frameDuration) / step : this._vf.frameDuration;
        const tracks = [];
        let offset = 0;
        groups.forEach((g, gi) => {
          const base = offset;
          offset += g.length;
          const name = names[gi];
          if (!name || name === "IGNORED") return;
          if (gi < this._vf.channelsEnabled.length && !this._vf.channelsEnabled[gi]) return;
          const joint = h.findJoint(name);
          if (!joint) {
            x3dom.debug.logWarning(`HAnimMotion: '${name}' is not a joint of the humanoid`);
            return;
          }
          const has = (lo, hi) => g.some((c) => c >= lo && c < hi);
          const t = { joint, pos: has(0, 3) ? [] : null, rot: has(3, 6) ? [] : null, scale: has(6, 9) ? [] : null };
          for (const f of order) {
            const p = [0, 0, 0], s = [1, 1, 1];
            let q = [0, 0, 0, 1];
            g.forEach((c, ci) => {
              const v = this._vf.values[f * total + base + ci];
              if (c >= 0 && c < 3) p[c] = v;
              else if (c >= 3 && c < 6) q = qmul(q, qaxis(c - 3, v));
              else if (c >= 6) s[c - 6] = v;
            });
            if (t.pos) t.pos.push(p);
            if (t.rot) t.rot.push(q);
            if (t.scale) t.scale.push(s);
          }
          tracks.push(t);
        });
        this.postMessage("frameCount", frames);
        return { order, cycle, tracks };
      },
      // Sets the joints to the pose at `u` ∈ [0, 1] of the played frames.
      apply: function (u) {
        const { order, tracks } = this._tracks;
        if (!order.length) return;
        const k = u * (order.length - 1);
        const i = Math.min(Math.floor(k), Math.max(order.length - 2, 0));
        const j = Math.min(i + 1, order.length - 1), w = order.length > 1 ? k - i : 0;
        for (const t of tracks) {
          const joint = t.joint;
          if (t.pos) joint._vf.translation = new F.SFVec3f(...lerp(t.pos[i], t.pos[j], w));
          if (t.rot) joint._vf.rotation = new F.Quaternion(...qslerp(t.rot[i], t.rot[j], w));
          if (t.scale) joint._vf.scale = new F.SFVec3f(...lerp(t.scale[i], t.scale[j], w));
          joint.fieldChanged(t.pos ? "translation" : t.rot ? "rotation" : "scale");
        }
      },
      active: function () {
        const h = this.humanoid();
        const byHumanoid = !h || this._motionIndex < 0 || this._motionIndex >= h._vf.motionsEnabled.length ||
          h._vf.motionsEnabled[this._motionIndex];
        return this._vf.enabled && byHumanoid;
      },
      tick: function (time) {
        this._time = time; // the frame's time, for read-outs
        if (!this._tracks) {
          this._tracks = this.build();
          if (!this._tracks) return false;
        }
        if (this._held !== null) return false;
        if (!this.active()) {
          this._startTime = null;
          return false;
        }
        if (this._startTime === null) {
          this._startTime = time;
          this._finished = false;
          this._cycleIndex = 0;
          this.postMessage("cycleTime", time);
        }
        if (this._finished) return false;
        const elapsed = time - this._startTime, cycle = this._tracks.cycle;
        this.postMessage("elapsedTime", elapsed);
        let u;
        if (!(cycle > 0) || this._tracks.order.length < 2) u = 0;
        else if (this._vf.loop) {
          const n = Math.floor(elapsed / cycle);
          if (n !== this._cycleIndex) {
            this._cycleIndex = n;
            this.postMessage("cycleTime", time);
          }
          u = elapsed / cycle - n;
        } else {
          u = Math.min(elapsed / cycle, 1);
          if (u >= 1) this._finished = true;
        }
        this.apply(u);
        return true;
      },
      fieldChanged: function (name) {
        if (name === "next" || name === "previous") {
          const tr = this._tracks;
          if (!tr || !tr.order.length) return;
          const step = (name === "next" ? 1 : -1) * (Math.abs(this._vf.frameIncrement) || 1);
          let at = (this._held !== null ? this._held : 0) + step;
          if (this._vf.loop) at = ((at % tr.order.length) + tr.order.length) % tr.order.length;
          if (at < 0 || at >= tr.order.length) return;
          this._held = at;
          this.apply(tr.order.length > 1 ? at / (tr.order.length - 1) : 0);
        } else if (["channels", "values", "joints", "channelsEnabled", "startFrame", "endFrame", "frameIncrement",
          "frameIndex", "frameDuration"].includes(name)) {
          this._tracks = null;
          this._held = null;
        } else if (name === "enabled" && this._vf.enabled) {
          this._startTime = null;
          this._held = null;
        }
      },
    }));
})();
