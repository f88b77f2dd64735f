// Reads a COPC file with npm `copc` (the reader of the COPC format's authors, decoding with
// laz-perf): header, info VLR, the whole hierarchy (child pages followed), and every node's
// points. Writes the decoded records of all nodes (hierarchy order) to OUT_FILE and prints, as
// JSON: header fields, info, WKT, the nodes (key, point count, decoded count, and whether each of
// its points lies inside the node's cube).
// Usage: node tests/js/check_copc.mjs COPC_FILE OUT_FILE
import fs from 'node:fs';
import copc from 'copc';
import { createLazPerf } from 'laz-perf';

const { Copc } = copc;

async function main() {
  const [file, out] = process.argv.slice(2);
  if (!file || !out) throw new Error('usage: check_copc.mjs COPC_FILE OUT_FILE');
  const bytes = new Uint8Array(fs.readFileSync(file));
  const get = async (begin, end) => bytes.subarray(begin, end);
  const lazPerf = await createLazPerf();
  const file_ = await Copc.create(get);
  const { header, info } = file_;

  const nodes = {};
  const pending = [info.rootHierarchyPage];
  while (pending.length) {
    const page = await Copc.loadHierarchyPage(get, pending.pop());
    Object.assign(nodes, page.nodes);
    for (const child of Object.values(page.pages)) pending.push(child);
  }

  const [cx, cy, cz] = info.cube.slice(0, 3);
  const length = header.pointDataRecordLength;
  const chunks = [];
  const report = [];
  for (const [key, node] of Object.entries(nodes)) {
    if (!node || node.pointCount === 0) continue;
    const buffer = await Copc.loadPointDataBuffer(get, header, node, lazPerf);
    chunks.push(buffer);
    const view = await Copc.loadPointDataView(get, file_, node, { lazPerf, include: ['X', 'Y', 'Z'] });
    const [level, x, y, z] = key.split('-').map(Number);
    const size = (info.cube[3] - info.cube[0]) / 2 ** level;
    const min = [info.cube[0] + x * size, info.cube[1] + y * size, info.cube[2] + z * size];
    const getters = ['X', 'Y', 'Z'].map((name) => view.getter(name));
    let inside = true;
    for (let i = 0; i < view.pointCount; ++i)
      for (let a = 0; a < 3; ++a) {
        const v = getters[a](i);
        if (v < min[a] - 1e-6 || v > min[a] + size + 1e-6) inside = false;
      }
    report.push({ key, pointCount: node.pointCount, decoded: buffer.length / length, inside });
  }
  const all = new Uint8Array(chunks.reduce((n, c) => n + c.length, 0));
  let at = 0;
  for (const c of chunks) {
    all.set(c, at);
    at += c.length;
  }
  fs.writeFileSync(out, all);
  console.log(JSON.stringify({
    header: {
      pointCount: header.pointCount, pointDataRecordFormat: header.pointDataRecordFormat,
      pointDataRecordLength: length, evlrCount: header.evlrCount, min: header.min, max: header.max,
    },
    info: { cube: info.cube, spacing: info.spacing, rootHierarchyPage: info.rootHierarchyPage },
    wkt: file_.wkt ?? null,
    extraBytes: file_.eb.map((e) => e.name),
    nodes: report,
  }));
}

main().catch((error) => {
  console.error(error.message || String(error));
  process.exit(1);
});
