"use strict";
// Loading a glTF / GLB / VRM file in three.js under plain Node (no DOM, no WebGL).
//
// GLTFLoader.parse is given the file's bytes. Two of its browser dependencies are replaced, on
// the GLTFParser instance only (no global is touched), by a loader plugin:
//  - parser.fileLoader (a FileLoader: fetch() + ProgressEvent, and Node's fetch cannot read
//    file: URLs) becomes a reader of data: URIs and of files beside the model
//    (lib/local_files.js: nothing outside the model's folder, no network);
//  - parser.loadImageSource (Blob + URL.createObjectURL + an <img> or createImageBitmap) returns
//    an empty THREE.Texture without reading the image at all. Textures are irrelevant to joints
//    and skinned positions, and Node cannot decode images without a DOM.
// Everything else (accessors, sparse, skins, animations, morph targets, materials, the VRM
// plugins) is three's own code, unchanged.
//
// three and @pixiv/three-vrm are ES modules; both are loaded with import() so that they share
// ONE copy of three (require() would pick three's separate CommonJS build for three-vrm).

const fs = require("node:fs");
const path = require("node:path");
const { readInside, toArrayBuffer } = require("./local_files.js");

let modules = null;

async function importThree() {
  if (modules === null) {
    const THREE = await import("three");
    const { GLTFLoader } = await import("three/examples/jsm/loaders/GLTFLoader.js");
    const { VRMLoaderPlugin } = await import("@pixiv/three-vrm");
    modules = { THREE, GLTFLoader, VRMLoaderPlugin };
  }
  return modules;
}

function isVrmFile(file) {
  return path.extname(file).toLowerCase() === ".vrm";
}

// What GLTFParser.loadBuffer needs of parser.fileLoader: load(url, onLoad, onProgress, onError)
// with an ArrayBuffer. GLTFLoader is given the path "" so `url` is the buffer's URI as written.
// GLTFLoader replaces the reason of a failed load by "Failed to load buffer"; `failures`
// keeps ours for the error message.
function localFileLoader(dir, failures) {
  return {
    setRequestHeader() { return this; },
    setResponseType() { return this; },
    setWithCredentials() { return this; },
    setPath() { return this; },
    load(url, onLoad, onProgress, onError) {
      readUri(dir, url).then(
        (bytes) => onLoad(bytes),
        (e) => {
          failures.push(`${url.startsWith("data:") ? url.slice(0, 40) + "…" : url}: ${e.message}`);
          if (onError) onError(e);
        },
      );
    },
  };
}

async function readUri(dir, uri) {
  if (/^data:/i.test(uri)) {
    // Node's fetch implements the data: URL standard (base64 and percent-encoded bodies).
    const response = await fetch(uri);
    return response.arrayBuffer();
  }
  return toArrayBuffer(await readInside(dir, uri));
}

// The loader plugin that installs both replacements on each new GLTFParser.
function nodeIoPlugin(THREE, dir, failures) {
  return (parser) => {
    parser.fileLoader = localFileLoader(dir, failures);
    parser.loadImageSource = (sourceIndex) => {
      const def = parser.json.images[sourceIndex] || {};
      const texture = new THREE.Texture();
      texture.userData.mimeType = def.mimeType;
      texture.userData.hanimImageNotLoaded = true;
      return Promise.resolve(texture);
    };
    return { name: "HANIM_node_io" };
  };
}

// Loads FILE; resolves to three's glTF result ({scene, animations, parser, userData: {vrm}}).
// A .vrm gets @pixiv/three-vrm's VRMLoaderPlugin (humanoid, meta, MToon, spring bones …).
async function loadGltf(file) {
  const { THREE, GLTFLoader, VRMLoaderPlugin } = await importThree();
  const dir = path.dirname(path.resolve(file));
  const failures = [];
  const loader = new GLTFLoader();
  loader.register(nodeIoPlugin(THREE, dir, failures));
  if (isVrmFile(file)) loader.register((parser) => new VRMLoaderPlugin(parser));
  const data = toArrayBuffer(fs.readFileSync(file));
  try {
    return await loader.parseAsync(data, "");
  } catch (e) {
    const why = failures.length ? ` (${failures.join("; ")})` : "";
    throw new Error(`${e && e.message ? e.message : e}${why}`);
  }
}

module.exports = { importThree, loadGltf, isVrmFile };
