"use strict";
// The 8-bit RGB/RGBA PNGs Chromium writes (screenshots), decoded with zlib: enough to count and
// compare the pixels a viewer drew.
const zlib = require("zlib");

// { width, height, channels, rows: [Buffer per row] }
function decodePng(png) {
  let pos = 8, width = 0, height = 0, channels = 0;
  const idat = [];
  while (pos < png.length) {
    const len = png.readUInt32BE(pos), type = png.toString("ascii", pos + 4, pos + 8);
    const data = png.subarray(pos + 8, pos + 8 + len);
    if (type === "IHDR") {
      width = data.readUInt32BE(0);
      height = data.readUInt32BE(4);
      channels = { 2: 3, 6: 4 }[data[9]];
      if (data[8] !== 8 || !channels || data[12] !== 0) throw new Error("unexpected PNG format");
    } else if (type === "IDAT") idat.push(data);
    pos += 12 + len;
  }
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const stride = width * channels;
  const rows = [];
  let prev = Buffer.alloc(stride);
  for (let y = 0; y < height; ++y) {
    const filter = raw[y * (stride + 1)];
    const line = Buffer.from(raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1)));
    for (let i = 0; i < stride; ++i) {
      const a = i >= channels ? line[i - channels] : 0, b = prev[i], c = i >= channels ? prev[i - channels] : 0;
      const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
      const pred = [0, a, b, Math.floor((a + b) / 2), pa <= pb && pa <= pc ? a : pb <= pc ? b : c][filter];
      line[i] = (line[i] + pred) & 255;
    }
    rows.push(line);
    prev = line;
  }
  return { width, height, channels, rows };
}

// Pixels that differ from the top-left one (the background) by more than 30 in R+G+B: a
// Uint8Array mask, row by row, and its count.
function foregroundMask(png) {
  const { width, height, channels, rows } = decodePng(png);
  const bg = rows[0].subarray(0, 3);
  const mask = new Uint8Array(width * height);
  let count = 0;
  rows.forEach((line, y) => {
    for (let x = 0; x < width; ++x) {
      const d = Math.abs(line[x * channels] - bg[0]) + Math.abs(line[x * channels + 1] - bg[1]) +
        Math.abs(line[x * channels + 2] - bg[2]);
      if (d > 30) {
        mask[y * width + x] = 1;
        count++;
      }
    }
  });
  return { mask, count, width, height, total: width * height };
}

module.exports = { decodePng, foregroundMask };
