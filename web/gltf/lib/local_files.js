"use strict";
// The files a glTF refers to (buffers, images) are read from the folder of the glTF itself and
// from nowhere else: no network, no absolute paths, no "../" (or symlink) out of that folder.
// validate.js and three_sample.js both read through here, so both refuse the same URIs.

const fs = require("node:fs");
const path = require("node:path");

const SCHEME = /^[A-Za-z][A-Za-z0-9+.-]*:/;

// The absolute path of `uri` (a relative URI reference as written in the glTF, percent-encoded)
// inside `dir`. Throws an Error saying why when the URI is not a relative path inside `dir`.
function resolveInside(dir, uri) {
  if (typeof uri !== "string" || uri === "") throw new Error("refused: empty URI");
  if (SCHEME.test(uri)) throw new Error(`refused: ${uri}: not a relative path (only files beside the model are read)`);
  const pathPart = uri.split(/[?#]/)[0];
  let decoded;
  try {
    decoded = decodeURIComponent(pathPart);
  } catch {
    throw new Error(`refused: ${uri}: malformed percent-encoding`);
  }
  if (decoded.startsWith("/") || decoded.startsWith("\\") || path.isAbsolute(decoded)) {
    throw new Error(`refused: ${uri}: absolute path`);
  }
  const base = path.resolve(dir);
  const full = path.resolve(base, decoded);
  if (!isInside(base, full)) throw new Error(`refused: ${uri}: leaves the model's folder`);
  // A symlink inside the folder may still point out of it: compare the real paths too.
  let real;
  try {
    real = fs.realpathSync(full);
  } catch (e) {
    throw new Error(`${uri}: ${e.code === "ENOENT" ? "no such file" : e.message}`);
  }
  if (!isInside(fs.realpathSync(base), real)) throw new Error(`refused: ${uri}: links out of the model's folder`);
  return full;
}

function isInside(base, full) {
  const rel = path.relative(base, full);
  return rel !== "" && rel !== ".." && !rel.startsWith(".." + path.sep) && !path.isAbsolute(rel);
}

// Bytes of a file beside the model (see resolveInside), as a Uint8Array.
async function readInside(dir, uri) {
  const buf = await fs.promises.readFile(resolveInside(dir, uri));
  return new Uint8Array(buf.buffer, buf.byteOffset, buf.byteLength);
}

// The ArrayBuffer of exactly these bytes (a Node Buffer may be a view into a larger shared pool).
function toArrayBuffer(bytes) {
  return bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
}

module.exports = { resolveInside, readInside, toArrayBuffer };
