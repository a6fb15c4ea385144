"use strict";
// Minimal stand-in for the native `skia-canvas` module. x_ite-node uses it only for 2D canvases
// (text and image textures); loading and inspecting scenes needs nothing from it but the shape.
// Every drawing call is a no-op; toURLSync() returns a 1x1 transparent PNG.

const EMPTY_PNG =
  "data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAQAAAC1HAwCAAAAC0lEQVR42mNkYAAAAAYAAjCB0C8AAAAASUVORK5CYII=";

function makeContext2D(canvas) {
  const target = {
    canvas,
    getImageData(x, y, w, h) {
      return { width: w, height: h, data: new Uint8ClampedArray(Math.max(0, w * h * 4)) };
    },
    createImageData(w, h) {
      return { width: w, height: h, data: new Uint8ClampedArray(Math.max(0, w * h * 4)) };
    },
    measureText(text) {
      return { width: String(text).length, actualBoundingBoxAscent: 0, actualBoundingBoxDescent: 0 };
    },
    createLinearGradient() { return { addColorStop() {} }; },
    createRadialGradient() { return { addColorStop() {} }; },
    createPattern() { return {}; },
    getTransform() { return { a: 1, b: 0, c: 0, d: 1, e: 0, f: 0 }; },
  };
  // Any other method (fillRect, drawImage, ...) is a no-op; unknown properties can be set freely.
  return new Proxy(target, {
    get(t, prop) {
      if (prop in t) return t[prop];
      if (typeof prop === "symbol") return undefined;
      return function () {};
    },
  });
}

class Canvas {
  constructor(width = 300, height = 150) {
    this.width = width;
    this.height = height;
    this._ctx = null;
  }
  getContext(type) {
    if (type !== "2d") return null;
    if (!this._ctx) this._ctx = makeContext2D(this);
    return this._ctx;
  }
  toURLSync() { return EMPTY_PNG; }
  toDataURL() { return EMPTY_PNG; }
  toBufferSync() { return Buffer.from(EMPTY_PNG.split(",")[1], "base64"); }
}

class Image {
  constructor() { this.width = 0; this.height = 0; this.complete = false; this.src = ""; }
}

class Path2D {}

module.exports = { Canvas, Image, Path2D, loadImage: async () => new Image(), FontLibrary: { use() {} } };
